"""ACT-R's slot equality (`chunk-slot-equal`): what `=` means in conditions, retrievals and
searches of memory.

Two values are equal when they are the same chunk, when both are strings equal without regard
to case (`string-equal`), or when Lisp's `equalp` holds: numbers by value (1 equals 1.0),
characters without regard to case, lists item by item. Symbols are upper-case `str` already,
so for them equality is `==`. `T` (True) never equals the number 1, although Python says so.
"""
from __future__ import annotations

from typing import Any

_T = ("sym", "T")  # True's key: a tag no table value uses, so it meets neither 1 nor 1.0


def slot_key(value: Any) -> Any:
    """A hashable stand-in for `value` such that equal keys mean ACT-R-equal values."""
    kind = type(value)
    # numbers stay themselves: in Python 1 == 1.0 and hash(1) == hash(1.0), as equalp wants
    if kind is str or kind is int or kind is float or value is None:
        return value
    if value is True:
        return _T
    if kind is tuple and len(value) == 2:
        tag = value[0]
        if tag == "str" or tag == "char":
            return (tag, value[1].lower())
        if tag == "list":
            return ("list", tuple(slot_key(item) for item in value[1]))
    return value


def slot_equal(a: Any, b: Any) -> bool:
    if a is b:
        return True
    kind = type(a)
    # the same kind of value, and not a tagged one (strings compare without case): Python's ==
    if kind is type(b) and kind is not tuple:
        return a == b
    return slot_key(a) == slot_key(b)
