"""ACT-R 7.27's virtual mouse: the "cursor" device installed as `("motor" "cursor" "mouse")`.

The mouse sits at (28, 2) in keyboard units, right of the keyboard, where a hand goes to use
it; its cursor is on the screen at (x, y, z) pixels, starting at (0, 0, viewing distance). A
move-cursor's end moves the cursor and signals `move-cursor` (model, "mouse", (x y z)); a
finger's stroke on the mouse signals `click-mouse` (model, (x y z), finger) — what an
installed window (or any monitor) takes as a click at the cursor.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from runtime.engine.devices import DeviceList, DeviceType, Devices
from runtime.engine.keyboard import feature

MOUSE_POSITION = (28, 2)
# the finger a stroke at an offset from the mouse's position is (the right hand's; mirrored for the left)
_FINGER_AT = {(0, 0): "INDEX", (1, 0): "MIDDLE", (2, 0): "RING", (3, 0): "PINKIE", (-1, 2): "THUMB"}


@dataclass
class Cursor:
    name: str = "mouse"
    position: tuple[int, int] = MOUSE_POSITION  # where the hand holds it (keyboard units)
    loc: list[float] = field(default_factory=list)  # the cursor on the screen, x y z in pixels
    order: int = 0  # control order: 0 for a mouse


def as_list(loc: Any) -> tuple[str, tuple[Any, ...]]:
    """A location as the Lisp list devices pass and print."""
    return ("list", tuple(loc))


class MouseDevice:
    """The cursor device, for the mouse (the only cursor this engine has)."""

    def __init__(self, devices: Devices) -> None:
        self.devices = devices
        self.cursor: Cursor | None = None
        devices.define_device(DeviceType("cursor", init=self._init, remove=self._remove, notification=self._notified))

    def _distance(self) -> int:
        return round(self.devices.viewing_distance_pixels())

    def _init(self, installed: DeviceList) -> bool:
        kind = installed[2] if len(installed) > 2 else None
        if kind is None:
            self.devices.model.warn("Cannot install a cursor without specifying the type.")
            return False
        if kind.casefold() != "mouse":
            self.devices.model.warn(f"Invalid cursor type {installed} provided for installing a cursor.")
            return False
        self.cursor = Cursor(loc=[0, 0, self._distance()])
        self.devices.signal("move-cursor", self.devices.model.name, ("str", "mouse"), as_list(self.cursor.loc))
        return True

    def _remove(self, installed: DeviceList) -> bool:
        if self.cursor is not None:
            self.devices.signal("delete-cursor", self.devices.model.name, ("str", self.cursor.name))
            self.cursor = None
        return True

    def _notified(self, installed: DeviceList, features: Any) -> Any:
        cursor = self.cursor
        if cursor is None:
            self.devices.model.warn(f"Notice sent to cursor {installed} but no such cursor could be found for model "
                                    f"{self.devices.model.name}.")
            return None
        head = features[0] if features else None
        if head == "CURRENT-POSITION":
            return list(cursor.loc)
        if head == "DEVICE-LOCATION":
            return list(cursor.position)
        if head == "CONTROL-ORDER":
            return cursor.order
        if head == "SET-POSITION":
            x, y, z = features[1], features[2], features[3] if len(features) > 3 else None
            cursor.loc = [x, y, z if z is not None else self._distance()]
            self.devices.signal("move-cursor", self.devices.model.name, ("str", cursor.name), as_list(cursor.loc))
            return list(cursor.loc)
        model, style, hand, loc = (feature(features, name) for name in ("MODEL", "STYLE", "HAND", "LOC"))
        if not (model and style and hand and loc is not None):
            self.devices.model.warn(f"Cursor device can not process notification from device {installed} with "
                                    f"features {features}.")
        elif style == "MOVE-CURSOR":
            cursor.loc = list(loc) if len(loc) > 2 else [*loc, self._distance()]
            self.devices.announce("MOUSE", "move-cursor", model, ("str", cursor.name), as_list(cursor.loc))
        elif style in ("PUNCH", "PECK", "PECK-RECOIL"):
            side = -1 if hand == "LEFT" else 1
            offset = (side * (loc[0] - cursor.position[0]), loc[1] - cursor.position[1])
            finger = _FINGER_AT.get(offset)
            if finger is None:
                self.devices.model.warn(f"Invalid MOUSE cursor click finger position {as_list(loc)}.")
            else:
                self.devices.announce("MOUSE", "click-mouse", model, as_list(cursor.loc), finger)
        else:
            self.devices.model.warn(f"Cursor device can not process notification from device {installed} with "
                                    f"features {features}.")
        return None
