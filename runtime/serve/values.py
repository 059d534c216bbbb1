"""ACT-R's wire encoding of values (dispatcher.lisp's decode-string-names / encode-string).

A JSON string names a symbol (upper-cased; `:name` a keyword) unless it is in single quotes,
`'like this'`, which makes it a Lisp string. true is T; false and null are NIL; a list is a list.
Going back, names are their print names, and commands that return slot values quote strings
the same way so that a client can tell "bring" from BRING.
"""
from __future__ import annotations

from typing import Any

from runtime.engine.lisp import is_tagged, make_list


class BadValue(ValueError):
    pass


def decode(value: Any) -> Any:
    if value is None or value is False:
        return None
    if value is True or isinstance(value, (int, float)):
        return value
    if isinstance(value, str):
        if len(value) > 1 and value[0] == "'" and value[-1] == "'":
            return ("str", value[1:-1])
        if not value:
            raise BadValue("Empty string provided where value was required")
        name = value.upper()
        return None if name == "NIL" else True if name == "T" else name
    if isinstance(value, list):
        return make_list([decode(item) for item in value])
    raise BadValue(f"Invalid item {value!r} found when parsing strings into ACT-R elements.")


def name(value: Any) -> str:
    """A parameter that must name something (a chunk, a buffer, a slot, a production)."""
    decoded = decode(value)
    if not isinstance(decoded, str):
        raise BadValue(f"{value!r} is not a name")
    return decoded


def encode(value: Any, quote_strings: bool = False) -> Any:
    if value is None or value is True or isinstance(value, (int, float)):
        return value
    if isinstance(value, str):
        return value
    if is_tagged(value, "str") or is_tagged(value, "char"):
        return f"'{value[1]}'" if quote_strings else value[1]
    if is_tagged(value, "list"):
        return [encode(item, quote_strings) for item in value[1]]
    if is_tagged(value):
        return str(value[1])
    raise BadValue(f"cannot send {value!r}")


def from_json(value: Any) -> Any:
    """What a command's result is in Lisp when a model's `!eval! ("command" ...)` called it:
    JSON as cl-json reads it (strings stay strings, not names)."""
    if value is None or value is False:
        return None
    if value is True or isinstance(value, (int, float)):
        return value
    if isinstance(value, str):
        return ("str", value)
    if isinstance(value, list):
        return make_list([from_json(item) for item in value])
    raise BadValue(f"cannot read {value!r} as a Lisp value")
