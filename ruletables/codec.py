"""How values are written in the tables: symbols as upper-case `str`, NIL as `None`, T as
`True`, numbers as `int`/`float`, and everything else as a tagged 2-tuple (docs/tables.md).

A value the engine computes (a string from `!bind!`, a list) has the same shape as a literal
the compiler wrote, so chunk slots can hold either.
"""
from __future__ import annotations

from typing import Any, Final, TypeGuard

STR: Final = "str"
VAR: Final = "var"
LIST: Final = "list"
QUOTE: Final = "quote"
FN: Final = "fn"
CHAR: Final = "char"

# Lower case, so that no list of upper-case symbols is ever mistaken for a tagged value.
TAGS = frozenset({STR, VAR, LIST, QUOTE, FN, CHAR})


def is_tagged(value: Any, tag: str | None = None) -> TypeGuard[tuple[str, Any]]:
    return (
        isinstance(value, tuple)
        and len(value) == 2
        and value[0] in TAGS
        and (tag is None or value[0] == tag)
    )


def is_var(value: Any) -> bool:
    """A production variable `("var", NAME)`; faster than is_tagged on the matcher's path."""
    return type(value) is tuple and len(value) == 2 and value[0] == VAR


def slot_variable(slot: str) -> str | None:
    """The variable naming a slot written `=NAME` (ACT-R's dynamic pattern matching), or None for a slot's name."""
    return slot[1:] if slot.startswith("=") else None


def lisp_string(text: str) -> tuple[str, str]:
    return (STR, text)


def make_list(items: list[Any] | tuple[Any, ...]) -> Any:
    """Lisp has no empty list distinct from NIL."""
    return (LIST, tuple(items)) if items else None
