"""Headless pictures of the scene: a PNG of any moment, an animated GIF of a trial.

The camera frames the robot and the objects: it looks over the diner's shoulder at the
middle of what matters and stands just far enough back for all of it to fit, so the setting
fills the picture. Each object still in the scene carries its name."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pybullet as p
from PIL import Image, ImageDraw

from .spec import SceneSpec, Vec3

_ELEVATION, _SIDEWAYS = math.radians(40), math.radians(20)
_FOV = 50.0
# The framed points' bounding sphere fills this fraction of the narrower field of view.
_FILL = 0.85


@dataclass(frozen=True)
class View:
    eye: Vec3
    target: Vec3

    def matrices(self, client: int, width: int, height: int) -> tuple[list[float], list[float]]:
        view = p.computeViewMatrix(self.eye, self.target, (0.0, 0.0, 1.0), physicsClientId=client)
        proj = p.computeProjectionMatrixFOV(_FOV, width / height, 0.05, 10.0, physicsClientId=client)
        return view, proj


def frame(spec: SceneSpec, points: list[Vec3], aspect: float = 4 / 3) -> View:
    """Over the diner's shoulder: behind the diner, looking the way the diner faces (so the
    robot faces the camera), at the centre of `points`, far enough back that they all fit."""
    pts = np.array(points, dtype=float)
    centre = (pts.min(axis=0) + pts.max(axis=0)) / 2
    radius = max(float(np.max(np.linalg.norm(pts - centre, axis=1))), 0.1)
    half_fov = math.radians(_FOV / 2) * min(1.0, aspect)
    distance = radius / math.sin(half_fov * _FILL)
    heading = spec.diner_yaw + _SIDEWAYS
    flat = distance * math.cos(_ELEVATION)
    eye = (centre[0] - flat * math.cos(heading), centre[1] - flat * math.sin(heading),
           centre[2] + distance * math.sin(_ELEVATION))
    return View(eye, (float(centre[0]), float(centre[1]), float(centre[2])))


def _project(point: Vec3, view: list[float], proj: list[float], width: int, height: int) -> tuple[float, float] | None:
    """Pixel coordinates of a world point, or None if it is behind the camera."""
    v = np.array(view).reshape(4, 4).T
    pr = np.array(proj).reshape(4, 4).T
    clip = pr @ v @ np.array((*point, 1.0))
    if clip[3] <= 0:
        return None
    ndc = clip[:3] / clip[3]
    return (ndc[0] + 1) / 2 * width, (1 - ndc[1]) / 2 * height


def capture(client: int, view: View, labels: dict[str, Vec3] | None = None, width: int = 640,
            height: int = 480) -> tuple[Image.Image, np.ndarray]:
    """The picture, with each label written at its point, and the segmentation mask (the
    body id under each pixel, -1 for none)."""
    view_m, proj_m = view.matrices(client, width, height)
    _, _, rgba, _, seg = p.getCameraImage(width, height, view_m, proj_m, renderer=p.ER_TINY_RENDERER,
                                          physicsClientId=client)
    pixels = np.asarray(rgba, dtype=np.uint8).reshape(height, width, 4)
    image = Image.fromarray(pixels[:, :, :3], "RGB")
    draw = ImageDraw.Draw(image)
    for name, point in sorted((labels or {}).items()):
        at = _project(point, view_m, proj_m, width, height)
        if at is None:
            continue
        x, y = at
        left, top, right, bottom = draw.textbbox((x, y), name, anchor="mb")
        draw.rectangle((left - 2, top - 1, right + 2, bottom + 1), fill=(255, 255, 255))
        draw.text((x, y), name, fill=(20, 20, 20), anchor="mb")
    return image, np.asarray(seg, dtype=np.int64).reshape(height, width)


class Recorder:
    """Keeps a frame every 1/fps seconds of simulated time, all from one view; `hold` keeps
    the scene still on screen for the model seconds in which nothing moves (the robot
    talking), so that the GIF runs as long as the trial."""

    def __init__(self, client: int, view: View, labels, fps: float, width: int = 480,
                 height: int = 360) -> None:
        self.client, self.view, self.labels, self.period = client, view, labels, 1.0 / fps
        self.width, self.height = width, height
        self.frames: list[Image.Image] = []
        self._next: float | None = None

    def _capture(self) -> Image.Image:
        return capture(self.client, self.view, self.labels(), self.width, self.height)[0]

    def hold(self, seconds: float) -> None:
        if seconds < self.period:
            return
        still = self._capture()
        self.frames.extend([still] * int(seconds / self.period))

    def offer(self, sim_time: float) -> None:
        if self._next is None or sim_time >= self._next:
            self.frames.append(self._capture())
            self._next = sim_time + self.period

    def save_gif(self, path: str) -> int:
        if not self.frames:
            self.frames.append(self._capture())
        first, rest = self.frames[0], self.frames[1:]
        first.save(path, format="GIF", save_all=True, append_images=rest,
                   duration=int(self.period * 1000), loop=0)
        return len(self.frames)
