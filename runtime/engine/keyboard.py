"""ACT-R 7.27's virtual keyboard: where each key is, how a hand presses it, and the keyboard
device that turns a finger's stroke at a key position into `output-key`.

Positions are in key units on a 23 × 7 grid (column, row); the home row is row 4. A key a
press-key can reach has a stroke: a punch of a finger over it, or a peck-recoil of a finger by
(r, theta) from its home position. Every hand position a stroke assumes is one of the three
named ones (left home, right home, keypad).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from runtime.engine.devices import DeviceList, DeviceType, Devices

Point = tuple[float, float]
FINGERS = ("INDEX", "MIDDLE", "RING", "PINKIE", "THUMB")


@dataclass(frozen=True)
class HandPlace:
    """A named hand position: the hand's point and each finger's offset from it."""

    hand: Point
    fingers: dict[str, Point]


def _place(x: int, y: int, step: int, pinkie_y: int = 0, thumb: Point = (1, 2)) -> HandPlace:
    return HandPlace((x, y), {"INDEX": (0, 0), "MIDDLE": (step, 0), "RING": (2 * step, 0),
                              "PINKIE": (3 * step, pinkie_y), "THUMB": thumb})


PLACES = {
    "LEFT-HOME": _place(4, 4, -1),
    "RIGHT-HOME": _place(7, 4, 1, thumb=(-1, 2)),
    "KEYPAD": _place(19, 4, 1, pinkie_y=1, thumb=(0, 2)),
}


def standard_offsets(hand: str) -> dict[str, Point]:
    """The fingers' offsets of a hand placed on the keyboard's home row."""
    return dict(PLACES[f"{hand}-HOME"].fingers)


@dataclass(frozen=True)
class Stroke:
    """How press-key types a key: the style (PUNCH or PECK-RECOIL), hand, finger, and for a
    peck-recoil the direction (r, theta) from the finger's place; `place` the hand position
    it assumes."""

    style: str
    hand: str
    finger: str
    r: float = 0
    theta: float = 0
    place: str = ""


def _punch(hand: str, finger: str, place: str | None = None) -> Stroke:
    return Stroke("PUNCH", hand, finger, place=place or f"{hand}-HOME")


def _peck(hand: str, finger: str, r: float, theta: float, place: str | None = None) -> Stroke:
    return Stroke("PECK-RECOIL", hand, finger, r, theta, place or f"{hand}-HOME")


L, R = "LEFT", "RIGHT"
# (column, row, names, stroke): each key's own position
_KEYS: tuple[tuple[int, int, tuple[str, ...], Stroke | None], ...] = (
    # (the names as 7.27 spells them: a stroke at a key prints its first name)
    (0, 0, ("ESC", "ESCAPE"), None),
    *((x, 0, (name,), None) for x, name in ((2, "F1"), (3, "f2"), (4, "f3"), (5, "f4"), (7, "F5"), (8, "f6"),
                                            (9, "f7"), (10, "f8"), (12, "F9"), (13, "f10"), (14, "f11"), (15, "f12"))),
    (17, 0, ("f13", "print-screen"), None), (18, 0, ("f14", "scroll-lock"), None), (19, 0, ("f15", "pause"), None),
    # the number row
    (0, 2, ("`", "backquote"), _peck(L, "PINKIE", 2.24, -2.03)),
    (1, 2, ("1",), _peck(L, "PINKIE", 2, -1.57)), (2, 2, ("2",), _peck(L, "RING", 2, -1.57)),
    (3, 2, ("3",), _peck(L, "MIDDLE", 2, -1.57)), (4, 2, ("4",), _peck(L, "INDEX", 2, -1.57)),
    (5, 2, ("5",), _peck(L, "INDEX", 2.24, -1.11)), (6, 2, ("6",), _peck(R, "INDEX", 2.24, -2.03)),
    (7, 2, ("7",), _peck(R, "INDEX", 2, -1.57)), (8, 2, ("8",), _peck(R, "MIDDLE", 2, -1.57)),
    (9, 2, ("9",), _peck(R, "RING", 2, -1.57)), (10, 2, ("0",), _peck(R, "PINKIE", 2, -1.57)),
    (11, 2, ("-", "hyphen"), _peck(R, "PINKIE", 2.24, -1.11)), (12, 2, ("=", "equal"), _peck(R, "PINKIE", 2.83, -0.78)),
    (13, 2, ("delete",), _peck(R, "PINKIE", 3.6, -0.59)),
    (15, 2, ("help",), None), (16, 2, ("home",), None), (17, 2, ("pageup",), None),
    (19, 2, ("clear",), _peck(R, "INDEX", 2, -1.57, "KEYPAD")),
    (20, 2, ("keypad-=", "keypad-equal"), _peck(R, "MIDDLE", 2, -1.57, "KEYPAD")),
    (21, 2, ("keypad-/", "keypad-slash", "keypad-divide"), _peck(R, "RING", 2, -1.57, "KEYPAD")),
    (22, 2, ("keypad-*", "keypad-asterisk", "keypad-times"), _peck(R, "PINKIE", 3, -1.57, "KEYPAD")),
    # the qwerty row
    (0, 3, ("tab",), _peck(L, "PINKIE", 1.41, -2.36)),
    (1, 3, ("q",), _peck(L, "PINKIE", 1, -1.57)), (2, 3, ("w",), _peck(L, "RING", 1, -1.57)),
    (3, 3, ("e",), _peck(L, "MIDDLE", 1, -1.57)), (4, 3, ("r",), _peck(L, "INDEX", 1, -1.57)),
    (5, 3, ("t",), _peck(L, "INDEX", 1.41, -0.79)), (6, 3, ("y",), _peck(R, "INDEX", 1.41, -2.36)),
    (7, 3, ("u",), _peck(R, "INDEX", 1, -1.57)), (8, 3, ("i",), _peck(R, "MIDDLE", 1, -1.57)),
    (9, 3, ("o",), _peck(R, "RING", 1, -1.57)), (10, 3, ("p",), _peck(R, "PINKIE", 1, -1.57)),
    (11, 3, ("[", "left-bracket"), _peck(R, "PINKIE", 1.41, -0.78)),
    (12, 3, ("]", "right-bracket"), _peck(R, "PINKIE", 2.24, -0.46)),
    (13, 3, ("\\", "backslash"), _peck(R, "PINKIE", 3.16, -0.32)),
    (15, 3, ("forward-delete", "del"), None), (16, 3, ("end",), None), (17, 3, ("pagedown",), None),
    (19, 3, ("keypad-7",), _peck(R, "INDEX", 1, -1.57, "KEYPAD")),
    (20, 3, ("keypad-8",), _peck(R, "MIDDLE", 1, -1.57, "KEYPAD")),
    (21, 3, ("keypad-9",), _peck(R, "RING", 1, -1.57, "KEYPAD")),
    (22, 3, ("keypad--", "keypad-minus", "keypad-hyphen"), _peck(R, "PINKIE", 2, -1.57, "KEYPAD")),
    # the home row
    (0, 4, ("caps-lock",), _peck(L, "PINKIE", 1.0, 3.14)),
    (1, 4, ("a",), _punch(L, "PINKIE")), (2, 4, ("s",), _punch(L, "RING")),
    (3, 4, ("d",), _punch(L, "MIDDLE")), (4, 4, ("f",), _punch(L, "INDEX")),
    (5, 4, ("g",), _peck(L, "INDEX", 1, 0)), (6, 4, ("h",), _peck(R, "INDEX", 1, 3.14)),
    (7, 4, ("j",), _punch(R, "INDEX")), (8, 4, ("k",), _punch(R, "MIDDLE")), (9, 4, ("l",), _punch(R, "RING")),
    (10, 4, (";", "semicolon"), _punch(R, "PINKIE")), (11, 4, ("'", "quote"), _peck(R, "PINKIE", 1, 0)),
    (12, 4, ("return", "newline"), _peck(R, "PINKIE", 2, 0)),
    (19, 4, ("keypad-4",), _punch(R, "INDEX", "KEYPAD")), (20, 4, ("keypad-5",), _punch(R, "MIDDLE", "KEYPAD")),
    (21, 4, ("keypad-6",), _punch(R, "RING", "KEYPAD")),
    (22, 4, ("keypad-+", "keypad-plus"), _peck(R, "PINKIE", 1, -1.57, "KEYPAD")),
    # the bottom row
    (0, 5, ("shift", "left-shift"), _peck(L, "PINKIE", 1.41, 2.36)),
    (1, 5, ("z",), _peck(L, "PINKIE", 1, 1.57)), (2, 5, ("x",), _peck(L, "RING", 1, 1.57)),
    (3, 5, ("c",), _peck(L, "MIDDLE", 1, 1.57)), (4, 5, ("v",), _peck(L, "INDEX", 1, 1.57)),
    (5, 5, ("b",), _peck(L, "INDEX", 1.41, 0.79)), (6, 5, ("n",), _peck(R, "INDEX", 1.41, 2.36)),
    (7, 5, ("m",), _peck(R, "INDEX", 1, 1.57)), (8, 5, (",", "comma"), _peck(R, "MIDDLE", 1, 1.57)),
    (9, 5, (".", "period", "dot"), _peck(R, "RING", 1, 1.57)), (10, 5, ("/", "slash"), _peck(R, "PINKIE", 1, 1.57)),
    (11, 5, ("right-shift",), _peck(R, "PINKIE", 1.41, 0.78)), (16, 5, ("up-arrow",), None),
    (19, 5, ("keypad-1",), _peck(R, "INDEX", 1, 1.57, "KEYPAD")),
    (20, 5, ("keypad-2",), _peck(R, "MIDDLE", 1, 1.57, "KEYPAD")),
    (21, 5, ("keypad-3",), _peck(R, "RING", 1, 1.57, "KEYPAD")),
    (22, 5, ("enter", "keypad-enter"), _punch(R, "PINKIE", "KEYPAD")),
    # the space bar row
    (0, 6, ("control", "left-control"), _peck(L, "PINKIE", 2.24, 2.03)),
    (1, 6, ("option", "left-option"), _peck(L, "PINKIE", 2.0, 1.57)),
    (2, 6, ("command", "left-command"), _peck(L, "RING", 2.0, 1.57)),
    (5, 6, ("space",), _punch(L, "THUMB")),
    (11, 6, ("right-command",), _peck(R, "PINKIE", 2.24, 1.11)),
    (12, 6, ("right-option",), _peck(R, "PINKIE", 2.83, 0.78)),
    (13, 6, ("right-control",), _peck(R, "PINKIE", 3.6, 0.59)),
    (15, 6, ("left-arrow",), None), (16, 6, ("down-arrow",), None), (17, 6, ("right-arrow",), None),
    (19, 6, ("keypad-0",), _punch(R, "THUMB", "KEYPAD")),
    (21, 6, ("keypad-.", "keypad-dot", "keypad-period"), _peck(R, "RING", 2, 1.57, "KEYPAD")),
)
# the other cells of the wide keys: a stroke there presses the key, but the key is not there
_WIDE = ((13, 4, "return"), (12, 5, "right-shift"), (13, 5, "right-shift"), (20, 6, "keypad-0"), (22, 6, "enter"),
         *((x, 6, "space") for x in (3, 4, 6, 7, 8, 9, 10)))


class VirtualKeyboard:
    """The key tables of the layout above: name → position and stroke, position → name."""

    def __init__(self) -> None:
        self.positions: dict[str, Point] = {}
        self.strokes: dict[str, Stroke] = {}
        self.names: dict[tuple[int, int], str] = {}
        for x, y, names, stroke in _KEYS:
            self.names[(x, y)] = names[0]
            for name in names:
                self.positions[name.upper()] = (x, y)
                if stroke is not None:
                    self.strokes[name.upper()] = stroke
        for x, y, name in _WIDE:
            self.names[(x, y)] = name

    def position(self, key: str) -> Point | None:
        return self.positions.get(key.upper())

    def stroke(self, key: str) -> Stroke | None:
        return self.strokes.get(key.upper())

    def key_at(self, loc: Point) -> str | None:
        x, y = loc
        if x != int(x) or y != int(y):
            return None
        return self.names.get((int(x), int(y)))


KEYBOARD = VirtualKeyboard()


def feature(features: Any, name: str) -> Any:
    """The value of one (name value) pair of a motor notification."""
    return next((value for key, value in features if key == name), None)


class KeyboardDevice:
    """The "keyboard" device: installing it puts hands that are on no device on its home row;
    a punch or peck at a key's position signals `output-key` (model, key) at that moment."""

    def __init__(self, devices: Devices) -> None:
        self.devices = devices
        devices.define_device(DeviceType("keyboard", init=self._init, notification=self._notified))

    def _init(self, installed: DeviceList) -> bool:
        self.home_hands(installed, force=False)
        return True

    def home_hands(self, installed: DeviceList, force: bool) -> None:
        """Both hands on the home row: those on no device, or (force) both."""
        for hand in ("RIGHT", "LEFT"):
            if force or self.devices.notify_interface("motor", ["get-hand-device", hand]) is None:
                self.place_hand(installed, hand, PLACES[f"{hand}-HOME"])

    def place_hand(self, installed: DeviceList, hand: str, place: HandPlace) -> None:
        self.devices.notify_interface("motor", ["set-hand-device", hand, installed])
        self.devices.notify_interface("motor", ["set-hand-position", hand, *place.hand])
        self.devices.notify_interface("motor", ["set-finger-offset", hand, place.fingers])

    def _notified(self, installed: DeviceList, features: Any) -> None:
        model, loc, style = (feature(features, name) for name in ("MODEL", "LOC", "STYLE"))
        key = KEYBOARD.key_at(loc) if loc is not None else None
        if not (model and style in ("PUNCH", "PECK", "PECK-RECOIL")):
            self.devices.model.warn(f"keyboard device can not process notification from device "
                                    f"{installed} with features {features}.")
        elif key is None:
            self.devices.model.warn(f"Keyboard device did not get signaled with a valid keyboard location for "
                                    f"normal actions: {features}")
        else:
            self.devices.announce("KEYBOARD", "output-key", model, ("str", key))
