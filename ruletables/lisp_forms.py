"""The Lisp that a model may put in `!eval!`, `!bind!` and `!output!`.

One table serves both sides: the checker rejects any other operator at compile time, and
the runtime's interpreter implements exactly these. Arity is (least, most); most None = any.
"""
from __future__ import annotations

SAFE_FORMS: dict[str, tuple[int, int | None]] = {
    "SETQ": (2, None),
    "DEFVAR": (1, 2),
    "DEFPARAMETER": (2, 2),
    "CONCATENATE": (1, None),
    "STRING-EQUAL": (2, 2),
    "EQUAL": (2, 2),
    "EQ": (2, 2),
    "WRITE-TO-STRING": (1, 1),
    "FORMAT": (2, None),
    "+": (0, None),
    "-": (1, None),
    "*": (0, None),
    "/": (1, None),
    "1+": (1, 1),
    "1-": (1, 1),
    "MOD": (2, 2),
    "MIN": (1, None),
    "MAX": (1, None),
    "ABS": (1, 1),
    "=": (1, None),
    "/=": (1, None),
    "<": (1, None),
    ">": (1, None),
    "<=": (1, None),
    ">=": (1, None),
    "AND": (0, None),
    "OR": (0, None),
    "NOT": (1, 1),
    "NULL": (1, 1),
    "IF": (2, 3),
    "WHEN": (1, None),
    "UNLESS": (1, None),
    "PROGN": (0, None),
    "LIST": (0, None),
    "FIRST": (1, 1),
    "CAR": (1, 1),
    "REST": (1, 1),
    "CDR": (1, 1),
    "LENGTH": (1, 1),
    "RANDOM": (1, 1),
}

# Forms whose first argument names a global that is assigned rather than evaluated.
GLOBAL_DEFINERS = ("SETQ", "DEFVAR", "DEFPARAMETER")


def is_global_name(name: str) -> bool:
    """Globals follow the Lisp earmuff convention `*name*`; nothing else may be assigned."""
    return len(name) > 2 and name.startswith("*") and name.endswith("*")
