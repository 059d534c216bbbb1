"""Headless pictures of the scene: a PNG of any moment, an animated GIF of a trial."""
from __future__ import annotations

import math

import numpy as np
import pybullet as p
from PIL import Image

from .spec import SceneSpec

_DISTANCE, _ELEVATION, _SIDEWAYS = 1.6, math.radians(40), math.radians(20)


def camera(spec: SceneSpec) -> tuple[list[float], list[float], list[float]]:
    """Over the diner's shoulder: behind the diner, looking the way the diner faces, at the
    middle of the surfaces, so the robot faces the camera across the table."""
    xs = [c for s in spec.surfaces for c in (s.center[0] - s.size[0] / 2, s.center[0] + s.size[0] / 2)]
    ys = [c for s in spec.surfaces for c in (s.center[1] - s.size[1] / 2, s.center[1] + s.size[1] / 2)]
    height = max(s.height for s in spec.surfaces)
    target = [(min(xs) + max(xs)) / 2 - 0.15, (min(ys) + max(ys)) / 2, height]
    heading = spec.diner_yaw + _SIDEWAYS
    flat = _DISTANCE * math.cos(_ELEVATION)
    eye = [target[0] - flat * math.cos(heading), target[1] - flat * math.sin(heading),
           target[2] + _DISTANCE * math.sin(_ELEVATION)]
    return eye, target, [0.0, 0.0, 1.0]


def capture(client: int, spec: SceneSpec, width: int = 640, height: int = 480) -> Image.Image:
    eye, target, up = camera(spec)
    view = p.computeViewMatrix(eye, target, up, physicsClientId=client)
    proj = p.computeProjectionMatrixFOV(50.0, width / height, 0.05, 10.0, physicsClientId=client)
    _, _, rgba, _, _ = p.getCameraImage(width, height, view, proj, renderer=p.ER_TINY_RENDERER,
                                        physicsClientId=client)
    pixels = np.asarray(rgba, dtype=np.uint8).reshape(height, width, 4)
    return Image.fromarray(pixels[:, :, :3], "RGB")


def save_png(client: int, spec: SceneSpec, path: str) -> None:
    capture(client, spec).save(path, format="PNG")


class Recorder:
    """Keeps a frame every 1/fps seconds of simulated time."""

    def __init__(self, client: int, spec: SceneSpec, fps: float, width: int = 320,
                 height: int = 240) -> None:
        self.client, self.spec, self.period = client, spec, 1.0 / fps
        self.width, self.height = width, height
        self.frames: list[Image.Image] = []
        self._next: float | None = None

    def offer(self, sim_time: float) -> None:
        if self._next is None or sim_time >= self._next:
            self.frames.append(capture(self.client, self.spec, self.width, self.height))
            self._next = sim_time + self.period

    def save_gif(self, path: str) -> int:
        if not self.frames:
            self.frames.append(capture(self.client, self.spec, self.width, self.height))
        first, rest = self.frames[0], self.frames[1:]
        first.save(path, format="GIF", save_all=True, append_images=rest,
                   duration=int(self.period * 1000), loop=0)
        return len(self.frames)
