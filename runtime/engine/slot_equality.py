"""ACT-R's slot equality (`chunk-slot-equal`): what `=` means in conditions, retrievals and
searches of memory.

Two values are equal when they are the same chunk, when both are strings equal without regard
to case (`string-equal`), or when Lisp's `equalp` holds: numbers by value (1 equals 1.0),
characters without regard to case, lists item by item. Symbols are upper-case `str` already,
so for them equality is `==`. `T` (True) never equals the number 1, although Python says so.
"""
from __future__ import annotations

from typing import Any

from runtime.engine.lisp import is_tagged

_T = ("sym", "T")  # True's key: a tag no table value uses, so it meets neither 1 nor 1.0


def slot_key(value: Any) -> Any:
    """A hashable stand-in for `value` such that equal keys mean ACT-R-equal values."""
    if type(value) is str or value is None:
        return value
    if value is True:
        return _T
    if is_tagged(value, "str") or is_tagged(value, "char"):
        return (value[0], value[1].lower())
    if is_tagged(value, "list"):
        return ("list", tuple(slot_key(item) for item in value[1]))
    return value  # numbers too: in Python 1 == 1.0 and hash(1) == hash(1.0), as equalp wants


def slot_equal(a: Any, b: Any) -> bool:
    if a is b:
        return True
    if type(a) is str and type(b) is str:
        return a == b
    return slot_key(a) == slot_key(b)
