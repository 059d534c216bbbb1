"""The items of ACT-R's virtual experiment window and the visicon features each one shows.

ACT-R 7.27's virtual window (devices/virtual/device.lisp and uwi.lisp) holds text, buttons and
lines; when a model can see the window, each item becomes visicon features built as Lisp
builds them: a text item one `text` feature per word (the vision module's build-string-feats,
which chop-string's words, runs of other marks and spaces place), a button an `oval` with its
label's words over it, a line one `line` feature with its ends. Features are flat slot/value
lists in the engine's value encoding, ready for the vision module's add-visicon-features.

Sizes follow Lisp's integer arithmetic: `round` is Lisp's (halves to even), a text item's
height is its font size / 1.2 and each character font size / (12/7) pixels wide.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any, Callable

import numpy as np

from runtime.engine.visicon import string_features
from ruletables.codec import lisp_string, make_list

Feature = list[Any]


def lisp_round(x: Fraction | int | float) -> int:
    """Lisp's one-argument round: to the nearest integer, halves to the even one."""
    return round(Fraction(x))


def _text_height(font_size: int | float) -> int:
    return lisp_round(Fraction(font_size) / Fraction(12, 10))


def _char_width(font_size: int | float) -> int:
    return lisp_round(Fraction(font_size) / Fraction(12, 7))


def line_height(text_height: int) -> int:
    """(max (round height .8) (+ height 1)), the .8 a single float as Lisp reads it."""
    return max(lisp_round(float(np.float32(text_height) / np.float32(0.8))), text_height + 1)


# How an item's text becomes features: the vision module's build-string-feats (its
# Vision.string_features, in the model's location slots and with its word characters).
StringFeatures = Callable[..., list[Feature]]


@dataclass
class Item:
    """What every window item has: Lisp's virtual-view slots."""

    id: str
    x: int
    y: int
    width: int
    height: int
    color: Any
    window: Window | None = field(default=None, repr=False)

    handles_clicks = False

    def features(self, strings: StringFeatures = string_features) -> list[Feature]:
        raise NotImplementedError

    def contains(self, x: float, y: float) -> bool:
        """Lisp's point-in-vv-p, the point in the window's coordinates."""
        return self.x <= x <= self.x + self.width and self.y <= y <= self.y + self.height

    def _offset(self) -> tuple[int, int]:
        return (self.window.x, self.window.y) if self.window is not None else (0, 0)


@dataclass
class TextItem(Item):
    text: str = ""
    font_size: int | float = 12

    def width_of(self, text: str) -> int:
        return len(text) * _char_width(self.font_size)

    def features(self, strings: StringFeatures = string_features) -> list[Feature]:
        text_height = _text_height(self.font_size)
        step = line_height(text_height)
        x_off, y_off = self._offset()
        feats = strings(self.text, self.x + 1, self.y + lisp_round(Fraction(step, 2)), self.width_of, text_height,
                        step, x_off=x_off, y_off=y_off)
        return [f + ["COLOR", self.color] for f in feats]


# A button's action: a command's name, a model function's name, or either with arguments.
Action = Any


@dataclass
class ButtonItem(Item):
    text: str = "Ok"
    action: Action = None

    handles_clicks = True
    TEXT_HEIGHT = 10  # a dialog item's default, which buttons keep

    @staticmethod
    def width_of(text: str) -> int:
        return 7 * len(text)

    def features(self, strings: StringFeatures = string_features) -> list[Feature]:
        step = line_height(self.TEXT_HEIGHT)
        lines = self.text.count("\n") + 1
        cx = self.x + lisp_round(Fraction(self.width, 2))
        cy = self.y + lisp_round(Fraction(self.height, 2))
        x_off, y_off = self._offset()
        words = strings(self.text, cx, lisp_round(cy - Fraction(step * (lines - 1), 2)), self.width_of,
                        self.TEXT_HEIGHT, step, x_off=x_off, y_off=y_off,
                        x_of=lambda line, start: start - lisp_round(Fraction(self.width_of(line), 2)))
        oval = ["ISA", make_list(["VISUAL-LOCATION", "OVAL"]), "SCREEN-X", x_off + cx, "SCREEN-Y", y_off + cy,
                "WIDTH", self.width, "HEIGHT", self.height,
                "VALUE", make_list(["OVAL", lisp_string(self.text) if words else None]), "COLOR", self.color]
        return [oval] + [f + ["COLOR", "BLACK"] for f in words]


def orientation(x1: int, y1: int, x2: int, y2: int) -> int:
    """Lisp's pts-to-orientation: degrees from -89 to 90 of the line between two points, 0 vertical."""
    angle = 0.0 if (x1, y1) == (x2, y2) else math.atan2(y2 - y1, x2 - x1)
    degrees = lisp_round(angle * 180 / math.pi) - 90
    if degrees < -90:
        return degrees + 180
    if degrees > 90:
        return degrees - 180
    return 90 if degrees == -90 else degrees


@dataclass
class LineItem(Item):
    """Lisp keeps a line's start in x/y and its end in width/height."""

    def features(self, strings: StringFeatures = string_features) -> list[Feature]:
        x_off, y_off = self._offset()
        x1, y1, x2, y2 = self.x, self.y, self.width, self.height
        # ACT-R 7.27 offsets the line's screen-y by the window's x: kept, so the features are Lisp's
        return [["ISA", make_list(["VISUAL-LOCATION", "LINE"]), "COLOR", self.color,
                 "VALUE", orientation(x_off + x1, y_off + y1, x_off + x2, y_off + y2),
                 "SCREEN-X", x_off + (x1 + x2) // 2, "SCREEN-Y", x_off + (y1 + y2) // 2,
                 "WIDTH", abs(x1 - x2), "HEIGHT", abs(y1 - y2),
                 "END1-X", make_list([None, x_off + x1]), "END1-Y", make_list([None, y_off + y1]),
                 "END2-X", make_list([None, x_off + x2]), "END2-Y", make_list([None, y_off + y2])]]


@dataclass
class Window:
    """An experiment window (virtual: nothing is drawn), its items by id in the order added."""

    title: str
    x: int = 300
    y: int = 300
    width: int = 300
    height: int = 300
    created: dict[str, Item] = field(default_factory=dict)
    added: list[Item] = field(default_factory=list)

    def contains(self, x: float, y: float) -> bool:
        return self.x <= x <= self.x + self.width and self.y <= y <= self.y + self.height

    def sorted_items(self) -> list[Item]:
        """Lisp's subview-sort (the order :stable-loc-names shows items in): by x, then y, then
        the item's class name."""
        return sorted(self.added, key=lambda i: (i.x, i.y, _CLASS_NAMES[type(i)]))

    def button_at(self, x: float, y: float) -> ButtonItem | None:
        """The button a click at screen point (x, y) lands on, as vv-handle-click finds it."""
        if not self.contains(x, y):
            return None
        local_x, local_y = x - self.x, y - self.y
        return next((i for i in self.added if isinstance(i, ButtonItem) and i.contains(local_x, local_y)), None)


_CLASS_NAMES: dict[type[Item], str] = {TextItem: "STATIC-TEXT-VDI", ButtonItem: "BUTTON-VDI", LineItem: "V-LINER"}
