"""The robot's eyes for ACT-R: Pepper's head camera as a device of the "vision" interface.

The body (runtime/body/camera.py) says, as plain data, which objects its camera sees and
where; this adapter turns each look into the vision module's `add-visicon-features`, the
features of the look before deleted, as Lisp ACT-R's own devices keep the visicon. It is
installed like any device (`("vision" "pepper-camera")`, devices.py).

A feature is `isa (visual-location visual-object)` with:
* `kind` and `value` — the object's name as the domain writes it;
* `color` — the domain's :color named (the nearest of a few basic colours);
* `screen-x`, `screen-y` — where the camera saw it on the table, in millimetres from the
  scene's anchor point, laid out as the robot looks at the table from above: x grows to the
  robot's right, y towards the robot. The head turns between looks, so coordinates of one
  picture would not compare with another's; millimetres on the table do, and they make
  ACT-R's comparisons (`:nearest`, `<`, `lowest`) mean what they say about the table;
* `distance` — millimetres from the camera, `width` and `height` the object's seen extent
  across and upwards in millimetres, so that ACT-R's size (degrees² of visual angle) is the
  angle the object subtends;
* `on` — the surface or container it stands on, and `on-setting` — t when that is the
  scene's setting surface, as the written inner-where facts say it.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Any

from runtime.body.camera import HeadCamera, Sighting
from runtime.body.spec import RGBA, SceneSpec
from runtime.engine.devices import DeviceType, Devices, Interface
from runtime.engine.model import Model
from runtime.engine.vision import Vision

DEVICE = ("vision", "pepper-camera")

# Basic colour names and their RGB: a domain's :color is named by the nearest.
COLOURS: dict[str, tuple[float, float, float]] = {
    "WHITE": (1.0, 1.0, 1.0), "BLACK": (0.0, 0.0, 0.0), "GRAY": (0.5, 0.5, 0.5), "RED": (0.85, 0.1, 0.1),
    "GREEN": (0.1, 0.55, 0.1), "BLUE": (0.1, 0.2, 0.85), "YELLOW": (0.95, 0.9, 0.1), "ORANGE": (1.0, 0.55, 0.0),
    "BROWN": (0.55, 0.35, 0.15), "PINK": (1.0, 0.6, 0.75), "PURPLE": (0.5, 0.1, 0.6), "BEIGE": (0.85, 0.75, 0.55),
}


def colour_name(rgba: RGBA) -> str:
    return min(COLOURS, key=lambda name: math.dist(COLOURS[name], rgba[:3]))


@dataclass
class RobotEyes:
    """The camera of one body as the model's vision device. `look` replaces the visicon's
    features with what the camera sees now; `looks_s` keeps how long each look took, from
    the first picture to the last feature added."""

    model: Model
    camera: HeadCamera
    scene: SceneSpec
    anchor: tuple[float, float]
    features: list[str] = field(default_factory=list)
    looks_s: list[float] = field(default_factory=list)
    installed: bool = False

    @classmethod
    def install(cls, model: Model, camera: HeadCamera, scene: SceneSpec, anchor: tuple[float, float]) -> RobotEyes:
        devices, vision = model.find(Devices), model.find(Vision)
        if devices is None or vision is None:
            raise ValueError("the robot's eyes need the model's device and vision modules")
        eyes = cls(model, camera, scene, anchor)
        if "vision" not in devices.interfaces:
            devices.define_interface(Interface("vision"))
        devices.define_device(DeviceType(DEVICE[1], init=eyes._installed, remove=eyes._removed))
        devices.install(DEVICE)
        return eyes

    def _vision(self) -> Vision:
        vision = self.model.find(Vision)
        assert vision is not None  # checked at install
        return vision

    def _installed(self, devices: tuple[str, ...]) -> bool:
        self.installed = True
        self.features = []
        return True

    def _removed(self, devices: tuple[str, ...]) -> bool:
        self._forget()
        self.installed = False
        return True

    def _forget(self) -> None:
        if self.features:
            self._vision().delete_visicon_features(list(self.features))
        self.features = []

    def look(self) -> list[Sighting]:
        """Survey the scene and put what is seen into the visicon (nothing while uninstalled)."""
        if not self.installed:
            return []
        start = time.perf_counter()
        seen = self.camera.survey()
        self._forget()
        self.features = [n for n in self._vision().add_visicon_features([self.feature(s) for s in seen]) if n]
        self.looks_s.append(time.perf_counter() - start)
        return seen

    def feature(self, seen: Sighting) -> list[Any]:
        """One sighting as add-visicon-features takes it (the engine's Lisp values)."""
        eye, _ = self.camera.eye()
        x, y, z = seen.position
        name = seen.name.upper()
        support = seen.support.upper() if seen.support else None
        on_setting = seen.support == self.scene.main_surface or None
        colour = colour_name(self.scene.known_object(seen.name).colour)
        return ["ISA", ("list", ("VISUAL-LOCATION", "VISUAL-OBJECT")),
                "SCREEN-X", _mm(self.anchor[1] - y), "SCREEN-Y", _mm(self.anchor[0] - x),
                "DISTANCE", _mm(math.dist(eye, (x, y, z))),
                "WIDTH", _mm(max(seen.size[0], seen.size[1])), "HEIGHT", _mm(seen.size[2]),
                "KIND", name, "VALUE", ("list", (name, name)), "COLOR", ("list", (colour, colour)),
                "ON", ("list", (support, support)), "ON-SETTING", ("list", (on_setting, on_setting))]


def _mm(metres: float) -> int:
    return round(1000 * metres)
