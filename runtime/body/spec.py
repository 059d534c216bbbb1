"""Plain data describing a scene; a domain fills these in, the body only reads them.

Coordinates are world metres: the robot stands at the origin facing +x, z is up.
"""
from __future__ import annotations

from dataclasses import dataclass, field

Vec2 = tuple[float, float]
Vec3 = tuple[float, float, float]
RGBA = tuple[float, float, float, float]

SHAPES = ("box", "cylinder")


@dataclass(frozen=True)
class SurfaceSpec:
    """A table: a slab of `size` (x, y) whose top is at `height`, on four legs."""
    name: str
    center: Vec2
    size: Vec2
    height: float
    thickness: float = 0.03
    colour: RGBA = (0.62, 0.45, 0.30, 1.0)


@dataclass(frozen=True)
class ContainerSpec:
    """A low-walled tray standing on a surface; objects start inside it."""
    name: str
    surface: str
    center: Vec2
    size: Vec2
    wall_height: float = 0.03
    wall_thickness: float = 0.01
    colour: RGBA = (0.55, 0.40, 0.20, 1.0)


@dataclass(frozen=True)
class ObjectSpec:
    """A rigid object. `size` is (x, y, z) for a box and (radius, height) for a cylinder;
    `start` is where it waits, in the xy of the surface or container named `start_on`."""
    name: str
    shape: str
    size: tuple[float, ...]
    mass: float
    colour: RGBA
    start_on: str
    start: Vec2
    yaw: float = 0.0

    @property
    def height(self) -> float:
        return self.size[2] if self.shape == "box" else self.size[1]

    @property
    def footprint_radius(self) -> float:
        if self.shape == "box":
            return 0.5 * (self.size[0] ** 2 + self.size[1] ** 2) ** 0.5
        return self.size[0]


# How each relation word (and its synonyms) reads before its anchor.
_PHRASES = {"left": "at the left of the {}", "right": "at the right of the {}", "on": "on the {}",
            "top": "on top of the {}", "over": "over the {}", "up": "over the {}", "beyond": "beyond the {}",
            "under": "under the {}", "down": "under the {}", "below": "below the {}", "near": "near the {}"}


@dataclass(frozen=True)
class Target:
    """Where an object should go: `relation` of the object `anchor`, or an explicit `pose`
    (the object's centre). Relations are read in the diner's frame."""
    relation: str | None = None
    anchor: str | None = None
    pose: Vec3 | None = None

    def describe(self) -> str:
        """The place as words of a sentence: "at the left of the box", "on the box"."""
        if self.pose is not None:
            return "at (" + " ".join(f"{v:.3f}" for v in self.pose) + ")"
        relation = self.relation
        phrase = _PHRASES[relation] if relation in _PHRASES else f"{relation} the {{}}"
        return phrase.format(self.anchor)


@dataclass(frozen=True)
class HandSpec:
    """What the hand can hold: objects wider than `grip_width` (metres, across the narrower
    horizontal side) or heavier than `payload` (kg) are refused; None sets no limit. Pepper's
    wrist is weak: by default it lifts 0.15 kg."""
    grip_width: float | None = None
    payload: float | None = 0.15


@dataclass(frozen=True)
class SceneSpec:
    """Everything the body needs to build a world.

    `main_surface` is the table being set (where tables meet, relations land on it);
    `diner_yaw` is the direction the diner faces; `spacing` gives, per relation, the
    gap between the anchor's footprint and the object's along the relation's direction; `layout` is where each object stands
    when a reset puts it on the table (resolved in order, so anchors come first);
    `handover_point` is where the partner takes an object from the robot's hand, within
    `handover_tolerance` metres."""
    surfaces: tuple[SurfaceSpec, ...]
    containers: tuple[ContainerSpec, ...]
    objects: tuple[ObjectSpec, ...]
    main_surface: str
    diner_yaw: float
    spacing: dict[str, float]
    layout: dict[str, Target] = field(default_factory=dict)
    hand: HandSpec = field(default_factory=HandSpec)
    handover_point: Vec3 | None = None
    handover_tolerance: float = 0.02

    def object(self, name: str) -> ObjectSpec | None:
        return next((o for o in self.objects if o.name == name), None)

    def known_object(self, name: str) -> ObjectSpec:
        """The object of that name, for a caller that has already made sure it is in the scene."""
        spec = self.object(name)
        if spec is None:
            raise KeyError(f"no object {name!r} in the scene")
        return spec

    def surface(self, name: str) -> SurfaceSpec | None:
        return next((s for s in self.surfaces if s.name == name), None)

    def container(self, name: str) -> ContainerSpec | None:
        return next((c for c in self.containers if c.name == name), None)
