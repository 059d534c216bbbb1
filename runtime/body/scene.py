"""The PyBullet world built from a SceneSpec: tables, containers and the objects on them."""
from __future__ import annotations

from dataclasses import dataclass, field

import pybullet as p

from .spec import ContainerSpec, ObjectSpec, SceneSpec, SurfaceSpec, Vec3

_LEG = 0.04
# Objects are sponge-like: a high friction keeps them where they land instead of sliding.
_OBJECT_FRICTION = 0.9


@dataclass
class World:
    client: int
    spec: SceneSpec
    surfaces: dict[str, int] = field(default_factory=dict)
    containers: dict[str, int] = field(default_factory=dict)
    objects: dict[str, int] = field(default_factory=dict)

    @property
    def fixtures(self) -> list[int]:
        return list(self.surfaces.values()) + list(self.containers.values())

    def object_pose(self, name: str):
        """(position, quaternion), or None for an object no longer in the world."""
        body = self.objects.get(name)
        if body is None:
            return None
        return p.getBasePositionAndOrientation(body, physicsClientId=self.client)

    def object_position(self, name: str) -> Vec3 | None:
        pose = self.object_pose(name)
        return None if pose is None else tuple(pose[0])

    def object_yaw(self, name: str) -> float:
        """The object's turn about the vertical (0 for an object no longer in the world)."""
        pose = self.object_pose(name)
        return 0.0 if pose is None else p.getEulerFromQuaternion(pose[1])[2]

    def support_top(self, name: str) -> float:
        """Height of the top of the surface or container floor named `name`."""
        surface = self.spec.surface(name)
        if surface is not None:
            return surface.height
        container = self.spec.container(name)
        if container is None:
            raise ValueError(f"{name!r} is neither a surface nor a container")
        return self.support_top(container.surface) + container.wall_thickness

    def surface_under(self, x: float, y: float) -> SurfaceSpec | None:
        """The surface whose top covers (x, y), the main surface first where tables meet."""
        ordered = sorted(self.spec.surfaces, key=lambda s: s.name != self.spec.main_surface)
        for s in ordered:
            if abs(x - s.center[0]) <= s.size[0] / 2 and abs(y - s.center[1]) <= s.size[1] / 2:
                return s
        return None

    def place_object(self, name: str, position: Vec3, yaw: float) -> None:
        orn = p.getQuaternionFromEuler((0.0, 0.0, yaw))
        p.resetBasePositionAndOrientation(self.objects[name], position, orn,
                                          physicsClientId=self.client)
        self.wake(self.objects[name])

    def wake(self, body: int) -> None:
        """A moved object must settle under physics, however long it had been resting."""
        p.resetBaseVelocity(body, (0, 0, 0), (0, 0, 0), physicsClientId=self.client)
        p.changeDynamics(body, -1, activationState=p.ACTIVATION_STATE_WAKE_UP,
                         physicsClientId=self.client)

    def recreate(self, obj: ObjectSpec) -> int:
        return _object(self.client, obj)

    def remove_object(self, name: str) -> None:
        p.removeBody(self.objects.pop(name), physicsClientId=self.client)

    def start_position(self, obj: ObjectSpec) -> Vec3:
        return (obj.start[0], obj.start[1], self.support_top(obj.start_on) + obj.height / 2)


def _box(client: int, half: Vec3, rgba) -> tuple[int, int]:
    col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=client)
    vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=rgba, physicsClientId=client)
    return col, vis


def _static_compound(client: int, base: tuple[Vec3, Vec3], parts: list[tuple[Vec3, Vec3]],
                     rgba) -> int:
    """A massless body: a base box plus boxes rigidly attached, each (half extents, centre)."""
    base_half, base_pos = base
    col, vis = _box(client, base_half, rgba)
    shapes = [_box(client, half, rgba) for half, _ in parts]
    n = len(parts)
    return p.createMultiBody(
        baseMass=0.0, baseCollisionShapeIndex=col, baseVisualShapeIndex=vis, basePosition=base_pos,
        linkMasses=[0.0] * n, linkCollisionShapeIndices=[s[0] for s in shapes],
        linkVisualShapeIndices=[s[1] for s in shapes],
        linkPositions=[tuple(c - b for c, b in zip(pos, base_pos)) for _, pos in parts],
        linkOrientations=[(0, 0, 0, 1)] * n, linkInertialFramePositions=[(0, 0, 0)] * n,
        linkInertialFrameOrientations=[(0, 0, 0, 1)] * n, linkParentIndices=[0] * n,
        linkJointTypes=[p.JOINT_FIXED] * n, linkJointAxis=[(0, 0, 1)] * n, physicsClientId=client)


def _surface(client: int, s: SurfaceSpec) -> int:
    cx, cy = s.center
    top = (s.size[0] / 2, s.size[1] / 2, s.thickness / 2)
    leg_h = (s.height - s.thickness) / 2
    legs = []
    for sx in (-1, 1):
        for sy in (-1, 1):
            pos = (cx + sx * (s.size[0] / 2 - _LEG), cy + sy * (s.size[1] / 2 - _LEG), leg_h)
            legs.append(((_LEG / 2, _LEG / 2, leg_h), pos))
    return _static_compound(client, (top, (cx, cy, s.height - s.thickness / 2)), legs, s.colour)


def _container(client: int, c: ContainerSpec, floor_z: float) -> int:
    cx, cy = c.center
    t, hx, hy = c.wall_thickness, c.size[0] / 2, c.size[1] / 2
    wall_z = floor_z + c.wall_height / 2
    walls = [((t / 2, hy, c.wall_height / 2), (cx + sx * (hx - t / 2), cy, wall_z)) for sx in (-1, 1)]
    walls += [((hx, t / 2, c.wall_height / 2), (cx, cy + sy * (hy - t / 2), wall_z)) for sy in (-1, 1)]
    return _static_compound(client, ((hx, hy, t / 2), (cx, cy, floor_z + t / 2)), walls, c.colour)


def _object(client: int, o: ObjectSpec) -> int:
    if o.shape == "box":
        x, y, z = o.size
        col, vis = _box(client, (x / 2, y / 2, z / 2), o.colour)
    else:
        radius, height = o.size
        col = p.createCollisionShape(p.GEOM_CYLINDER, radius=radius, height=height,
                                     physicsClientId=client)
        vis = p.createVisualShape(p.GEOM_CYLINDER, radius=radius, length=height,
                                  rgbaColor=o.colour, physicsClientId=client)
    body = p.createMultiBody(baseMass=o.mass, baseCollisionShapeIndex=col,
                             baseVisualShapeIndex=vis, physicsClientId=client)
    # Resting objects fall asleep: six of them awake cost four times the robot's simulation.
    p.changeDynamics(body, -1, lateralFriction=_OBJECT_FRICTION, spinningFriction=0.01,
                     rollingFriction=0.001, activationState=p.ACTIVATION_STATE_ENABLE_SLEEPING,
                     physicsClientId=client)
    return body


def validate(spec: SceneSpec) -> list[str]:
    """Problems that would make the scene meaningless, as messages."""
    problems = []
    names = [o.name for o in spec.objects]
    supports = {s.name for s in spec.surfaces} | {c.name for c in spec.containers}
    if len(set(names)) != len(names):
        problems.append("object names are not unique")
    if spec.surface(spec.main_surface) is None:
        problems.append(f"main surface {spec.main_surface!r} is not a surface")
    for c in spec.containers:
        if spec.surface(c.surface) is None:
            problems.append(f"container {c.name!r} stands on unknown surface {c.surface!r}")
    for o in spec.objects:
        if o.shape not in ("box", "cylinder"):
            problems.append(f"object {o.name!r} has unknown shape {o.shape!r}")
        if o.start_on not in supports:
            problems.append(f"object {o.name!r} starts on unknown {o.start_on!r}")
        if not o.mass > 0.0:
            problems.append(f"object {o.name!r} needs a positive mass, not {o.mass} kg")
    return problems


def build_world(client: int, spec: SceneSpec) -> World:
    problems = validate(spec)
    if problems:
        raise ValueError("; ".join(problems))
    world = World(client=client, spec=spec)
    for s in spec.surfaces:
        world.surfaces[s.name] = _surface(client, s)
    for c in spec.containers:
        world.containers[c.name] = _container(client, c, world.support_top(c.surface))
    for o in spec.objects:
        world.objects[o.name] = _object(client, o)
        world.place_object(o.name, world.start_position(o), o.yaw)
    return world
