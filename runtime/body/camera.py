"""Pepper's head camera: what the robot sees of the objects on the surfaces, as plain data.

The camera is the top camera of Pepper's head, at the pose qibullet's URDF gives it on the
Head link (CameraTop_sensor_fixedjoint), with the field of view of Pepper's camera as
qibullet states it (56.3° × 43.7°). To look at a surface or a container the head turns
(HeadYaw, HeadPitch, within their URDF limits) so that the camera's axis meets its middle;
the picture is PyBullet's `getCameraImage` with its segmentation mask and depth buffer, so
what the field of view leaves out, or another body hides, is not seen.

An object is seen where its mask has at least `MIN_PIXELS` pixels; where it is comes from the
picture, not from the physics: the mask's pixels are turned back into points in the world
through the depth buffer, and their spread is its seen size. Its position is estimated from
those points and the object's known shape and size (the domain's :shape and :size, which the
robot knows as it knows the object's name): a cylinder stands upright, so the points of its
side wall lie at its radius from its axis, and the circle of that radius fitted to them gives
its centre even where part of it is hidden (a thing standing on a flat disc hides the disc's
middle and far rim, and a picture's edge may cut it: the middle of the points the camera sees
of it is then up to 1.3 cm off, the fitted centre about a millimetre); a box, and a cylinder of
which too little side wall is seen, is placed at the middle of its seen points, which is off by
up to half of what is hidden. Each sighting says whether it is partly seen: cut by the
picture's edge, or bordered by pixels of something nearer than itself (what hides part of it).
A look keeps, for each object, the picture that saw most of it. Which support it
stands on follows from its position (a container's floor, else a surface's top). Nothing here
knows the model that reads the result (runtime/vision_source.py).
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import pybullet as p

from .scene import World

if TYPE_CHECKING:
    from .interface import Body
from .spec import ContainerSpec, ObjectSpec, SurfaceSpec, Vec3
from .urdf import source_urdf

HFOV_DEG, VFOV_DEG = 56.3, 43.7  # Pepper's top camera (qibullet's CameraRgbTop)
WIDTH, HEIGHT = 320, 240  # QVGA, the resolution qibullet's camera defaults to
NEAR, FAR = 0.05, 5.0
MIN_PIXELS = 4  # fewer visible pixels than this is noise at the edge of an occluder
# A neighbouring pixel this much nearer than the object's own is something in front of it (a
# table's pixel just in front of an object's foot is a few millimetres nearer, no more).
OCCLUDER_GAP = 0.015
# Points this far below the highest seen point of a cylinder are on its side wall, not its top.
TOP_BAND = 0.003
MIN_WALL_POINTS = 8  # fewer side-wall points than this do not fix a circle
_HEAD_YAW, _HEAD_PITCH = "HeadYaw", "HeadPitch"


@dataclass(frozen=True)
class Sighting:
    """One object as one look saw it. `position` is where the camera estimates it (world
    metres: its centre in x and y, the middle of its seen points in z), `size` the extent of
    its seen points (x, y, z), `support` the surface or container it stands on (None if on
    neither), `pixels` how much of it was visible; `in_frame` is false when the picture's edge
    cuts it, `hidden` true when something nearer hides part of it."""

    name: str
    position: Vec3
    size: Vec3
    support: str | None
    pixels: int
    view: str
    in_frame: bool = True
    hidden: bool = False

    @property
    def partly(self) -> bool:
        """Only part of it was seen (cut by the frame or hidden in part)."""
        return self.hidden or not self.in_frame


def _camera_offset() -> tuple[float, float, float]:
    """The camera's origin in the Head link's frame, as the URDF states it."""
    m = re.search(r'<joint name="CameraTop_sensor_fixedjoint".*?<origin[^>]*xyz="([^"]+)"', source_urdf(), re.S)
    if m is None:
        raise ValueError("the Pepper URDF has no CameraTop_sensor_fixedjoint")
    x, y, z = (float(v) for v in m.group(1).split())
    return x, y, z


class HeadCamera:
    """The head camera of one body (its PyBullet client, its robot and its world)."""

    @classmethod
    def of(cls, body: "Body") -> "HeadCamera":
        robot = body.robot
        if body.client is None:
            raise ValueError("the body is closed")
        return cls(body.client, robot.body, robot.joint_index, robot.link_index, robot.limits, body.world)

    def __init__(self, client: int, robot_body: int, joints: dict[str, int], links: dict[str, int],
                 limits: dict[int, tuple[float, float]], world: World) -> None:
        self.client, self.robot, self.world = client, robot_body, world
        self.yaw_joint, self.pitch_joint = joints[_HEAD_YAW], joints[_HEAD_PITCH]
        self.head_link = links["Head"]
        self.limits = limits
        self.offset = _camera_offset()
        fy = (HEIGHT / 2) / math.tan(math.radians(VFOV_DEG) / 2)
        fx = (WIDTH / 2) / math.tan(math.radians(HFOV_DEG) / 2)
        self.focal = (fx, fy)
        # qibullet's projection: the frustum of the horizontal and vertical fields of view
        tx, ty = math.tan(math.radians(HFOV_DEG) / 2) * NEAR, math.tan(math.radians(VFOV_DEG) / 2) * NEAR
        self.projection = p.computeProjectionMatrix(-tx, tx, -ty, ty, NEAR, FAR, physicsClientId=client)

    # -- the head ----------------------------------------------------------------------------
    def _head(self) -> tuple[np.ndarray, np.ndarray]:
        state = p.getLinkState(self.robot, self.head_link, computeForwardKinematics=True, physicsClientId=self.client)
        rot = np.array(p.getMatrixFromQuaternion(state[5])).reshape(3, 3)
        return np.array(state[4]), rot

    def _set_head(self, yaw: float, pitch: float) -> None:
        for joint, value in ((self.yaw_joint, yaw), (self.pitch_joint, pitch)):
            low, high = self.limits[joint]
            p.resetJointState(self.robot, joint, float(np.clip(value, low, high)), physicsClientId=self.client)

    def _head_angles(self) -> tuple[float, float]:
        return (p.getJointState(self.robot, self.yaw_joint, physicsClientId=self.client)[0],
                p.getJointState(self.robot, self.pitch_joint, physicsClientId=self.client)[0])

    def look_at(self, point: Vec3) -> None:
        """Turn the head so that the camera's axis passes through `point` (two passes: the
        camera sits off the neck's axes, so the first turn moves it)."""
        for _ in range(2):
            eye, _ = self.eye()
            d = np.array(point) - eye
            yaw = math.atan2(d[1], d[0]) - self._base_yaw()
            pitch = math.atan2(-d[2], math.hypot(d[0], d[1]))
            self._set_head(yaw, pitch)

    def _base_yaw(self) -> float:
        orn = p.getBasePositionAndOrientation(self.robot, physicsClientId=self.client)[1]
        return p.getEulerFromQuaternion(orn)[2]

    def eye(self) -> tuple[np.ndarray, np.ndarray]:
        """The camera's position and its rotation (columns: forward, left, up) in the world."""
        head, rot = self._head()
        return head + rot @ np.array(self.offset), rot

    # -- pictures ----------------------------------------------------------------------------
    def picture(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(rgb, segmentation, depth in metres) of what the camera sees now."""
        eye, rot = self.eye()
        forward, up = rot[:, 0], rot[:, 2]
        view = p.computeViewMatrix(eye.tolist(), (eye + forward).tolist(), up.tolist(), physicsClientId=self.client)
        _, _, rgba, depth, seg = p.getCameraImage(WIDTH, HEIGHT, view, self.projection,
                                                  renderer=p.ER_TINY_RENDERER, physicsClientId=self.client)
        buffer = np.asarray(depth, dtype=float).reshape(HEIGHT, WIDTH)
        metres = FAR * NEAR / (FAR - (FAR - NEAR) * buffer)
        rgb = np.asarray(rgba, dtype=np.uint8).reshape(HEIGHT, WIDTH, 4)[:, :, :3]
        return rgb, np.asarray(seg, dtype=np.int64).reshape(HEIGHT, WIDTH), metres

    def _points(self, rows: np.ndarray, cols: np.ndarray, depth: np.ndarray) -> np.ndarray:
        """World points of pixels, from their depth along the camera's axis."""
        eye, rot = self.eye()
        fx, fy = self.focal
        z = depth[rows, cols]
        right = (cols + 0.5 - WIDTH / 2) / fx * z
        down = (rows + 0.5 - HEIGHT / 2) / fy * z
        # camera frame: forward = x, left = y, up = z
        local = np.stack([z, -right, -down])
        return (rot @ local).T + eye

    def sightings(self, view: str) -> list[Sighting]:
        """The objects the camera sees from where the head points now."""
        _, seg, depth = self.picture()
        bodies = seg & ((1 << 24) - 1)  # the low bits are the body, the rest the link
        found = []
        for name, body in self.world.objects.items():
            mask = (bodies == body) & (seg >= 0)
            rows, cols = np.nonzero(mask)
            if len(rows) < MIN_PIXELS:
                continue
            points = self._points(rows, cols, depth)
            low, high = points.min(axis=0), points.max(axis=0)
            x, y = centre(self.world.spec.known_object(name), points)
            in_frame = bool(rows.min() > 0 and cols.min() > 0 and rows.max() < HEIGHT - 1 and cols.max() < WIDTH - 1)
            # the mask's box and a pixel round it: all that the occlusion test needs to read
            box = (slice(max(rows.min() - 1, 0), rows.max() + 2), slice(max(cols.min() - 1, 0), cols.max() + 2))
            found.append(Sighting(name, (x, y, float(low[2] + high[2]) / 2),
                                  (float(high[0] - low[0]), float(high[1] - low[1]), float(high[2] - low[2])),
                                  support_at(self.world, x, y, float(low[2])),
                                  int(len(rows)), view, in_frame, _hidden(mask[box], depth[box])))
        return found

    def survey(self) -> list[Sighting]:
        """Looks at each surface and each container in turn (the head turned to its middle),
        keeping for each object the look that saw most of it; the head turns back after."""
        start = self._head_angles()
        best: dict[str, Sighting] = {}
        try:
            for where, point in self.world_views():
                self.look_at(point)
                for s in self.sightings(where):
                    if s.name not in best or s.pixels > best[s.name].pixels:
                        best[s.name] = s
        finally:
            self._set_head(*start)
        return sorted(best.values(), key=lambda s: s.name)

    def world_views(self) -> list[tuple[str, Vec3]]:
        """Where the head looks: the setting's anchor (where the table is laid out), each
        surface's middle and each container's."""
        spec = self.world.spec
        top = self.world.support_top(spec.main_surface)
        anchors = [t.pose for t in spec.layout.values() if t.pose is not None]
        views: list[tuple[str, Vec3]] = [(spec.main_surface, (a[0], a[1], top)) for a in anchors]
        views += [(s.name, (s.center[0], s.center[1], s.height)) for s in spec.surfaces]
        views += [(c.name, (c.center[0], c.center[1], self.world.support_top(c.name))) for c in spec.containers]
        return views


def _hidden(mask: np.ndarray, depth: np.ndarray) -> bool:
    """Whether a pixel next to the object's mask shows something nearer than the object there."""
    for axis in (0, 1):
        for step in (1, -1):
            neighbour = np.roll(mask, step, axis=axis)
            edge = neighbour & ~mask  # pixels just outside the mask, next to one inside
            if axis == 0:
                edge[0 if step == 1 else -1, :] = False
            else:
                edge[:, 0 if step == 1 else -1] = False
            own = np.roll(depth, step, axis=axis)  # the object's depth at the pixel inside
            if np.any(edge & (depth < own - OCCLUDER_GAP)):
                return True
    return False


def centre(obj: ObjectSpec, points: np.ndarray) -> tuple[float, float]:
    """Where an object's axis stands, from its seen points (N x 3, world metres) and its known
    shape: for a cylinder the circle of its radius through its side wall's points (least
    squares, Gauss-Newton from the points' middle), else the middle of the points."""
    low, high = points[:, :2].min(axis=0), points[:, :2].max(axis=0)
    middle = (low + high) / 2
    if obj.shape != "cylinder":
        return float(middle[0]), float(middle[1])
    radius = obj.size[0]
    wall = points[points[:, 2] < points[:, 2].max() - TOP_BAND][:, :2]
    if len(wall) < MIN_WALL_POINTS:
        return float(middle[0]), float(middle[1])
    c = middle.copy()
    for _ in range(20):
        d = wall - c
        n = np.maximum(np.hypot(d[:, 0], d[:, 1]), 1e-9)
        jac = -d / n[:, None]
        step, *_ = np.linalg.lstsq(jac, -(n - radius), rcond=None)
        c = c + step
        if np.hypot(*step) < 1e-6:
            break
    residual = np.hypot(*(wall - c).T) - radius
    # a fit that wanders off the points or does not fit them is not a cylinder standing there
    if np.hypot(*(c - middle)) > radius or np.sqrt(np.mean(residual ** 2)) > TOP_BAND:
        return float(middle[0]), float(middle[1])
    return float(c[0]), float(c[1])


def _inside(x: float, y: float, thing: SurfaceSpec | ContainerSpec) -> bool:
    return abs(x - thing.center[0]) <= thing.size[0] / 2 and abs(y - thing.center[1]) <= thing.size[1] / 2


def support_at(world: World, x: float, y: float, bottom: float) -> str | None:
    """The container whose floor, else the surface whose top, is under (x, y) just below
    `bottom` (an object's lowest visible point): what the object stands on."""
    for c in world.spec.containers:
        if _inside(x, y, c) and bottom >= world.support_top(c.name) - 0.02:
            return c.name
    for s in sorted(world.spec.surfaces, key=lambda s: s.name != world.spec.main_surface):
        if _inside(x, y, s) and bottom >= s.height - 0.02:
            return s.name
    return None
