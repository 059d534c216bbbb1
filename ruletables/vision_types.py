"""The chunk-types ACT-R 7.27's vision module defines, which the checker knows and the module
fills features from: each with its parent, its default slot values and the slots it adds."""
from __future__ import annotations

from typing import Any

ISA = "ISA"
LOC_SLOTS = ("SCREEN-X", "SCREEN-Y", "DISTANCE")

# name → (parent, default slot values, the slots it adds in order)
TYPES: dict[str, tuple[str | None, tuple[tuple[str, Any], ...], tuple[str, ...]]] = {
    "VISUAL-OBJECT": (None, (), ("SCREEN-POS", "VALUE", "STATUS", "COLOR", "HEIGHT", "WIDTH")),
    "TEXT": ("VISUAL-OBJECT", (("TEXT", True),), ("TEXT",)),
    "OVAL": ("VISUAL-OBJECT", (("OVAL", True),), ("OVAL",)),
    "LINE": ("VISUAL-OBJECT", (("LINE", True),), ("LINE", "END1-X", "END1-Y", "END2-X", "END2-Y")),
    "VISUAL-LOCATION": (None, (), ("SCREEN-X", "SCREEN-Y", "DISTANCE", "KIND", "COLOR", "VALUE", "HEIGHT", "WIDTH",
                                   "SIZE")),
    "LINE-LOCATION": ("VISUAL-LOCATION", (), ("END1-X", "END1-Y", "END2-X", "END2-Y")),
    "SET-VISLOC-DEFAULT": ("VISUAL-LOCATION", (("SET-VISLOC-DEFAULT", True),), ("SET-VISLOC-DEFAULT",)),
    "VISION-COMMAND": (None, (), ("CMD",)),
    "MOVE-ATTENTION": ("VISION-COMMAND", (("CMD", "MOVE-ATTENTION"),), ("SCREEN-POS", "SCALE")),
    "START-TRACKING": ("VISION-COMMAND", (("CMD", "START-TRACKING"),), ()),
    "ASSIGN-FINST": ("VISION-COMMAND", (("CMD", "ASSIGN-FINST"),), ("OBJECT", "LOCATION")),
    "CLEAR-SCENE-CHANGE": ("VISION-COMMAND", (("CMD", "CLEAR-SCENE-CHANGE"),), ()),
    "CLEAR-ALL-FINSTS": ("VISION-COMMAND", (("CMD", "CLEAR-ALL-FINSTS"),), ()),
    "COLOR": (None, (), ("COLOR",)),
    "PHRASE!": ("VISUAL-OBJECT", (("PHRASE!", True),), ("PHRASE!", "OBJECTS", "WORDS", "COLORS")),
    "CHAR-PRIMITIVE": ("VISUAL-LOCATION", (("KIND", "CHAR-PRIMITIVE"),), ("LEFT", "RIGHT")),
    "EMPTY-SPACE": ("VISUAL-OBJECT", (("EMPTY-SPACE", True),), ("EMPTY-SPACE",)),
}


def type_slots(name: str) -> tuple[str, ...]:
    """All the slots of one of vision's chunk-types, its parents' first."""
    parent, _, own = TYPES[name]
    return (type_slots(parent) if parent else ()) + own


def type_defaults(name: str) -> tuple[tuple[str, Any], ...]:
    parent, defaults, _ = TYPES[name]
    return (type_defaults(parent) if parent else ()) + defaults


