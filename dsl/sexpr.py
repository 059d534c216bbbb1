"""What the reader produces: s-expression data, each datum with the span it was read from."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Union

from dsl.errors import Span


@dataclass(frozen=True)
class Symbol:
    """A symbol; `name` is its Lisp print name (upper case unless written between bars)."""

    name: str
    text: str
    span: Span

    @property
    def is_variable(self) -> bool:
        return len(self.name) > 1 and self.name.startswith("=") and not self.name.endswith(">")

    @property
    def is_keyword(self) -> bool:
        return self.name.startswith(":") and len(self.name) > 1


@dataclass(frozen=True)
class String:
    value: str
    span: Span


@dataclass(frozen=True)
class Number:
    value: int | float
    text: str
    span: Span


@dataclass(frozen=True)
class Char:
    value: str
    span: Span


@dataclass(frozen=True)
class Quote:
    datum: "Datum"
    span: Span


@dataclass(frozen=True)
class FunctionRef:
    datum: "Datum"
    span: Span


@dataclass(frozen=True)
class SList:
    items: tuple["Datum", ...]
    span: Span

    def operator(self) -> Symbol | None:
        """The first item when it is a symbol: the form or operator the list names."""
        first = self.items[0] if self.items else None
        return first if isinstance(first, Symbol) else None

    def head(self) -> str | None:
        """The operator's name when the list starts with a symbol."""
        operator = self.operator()
        return operator.name if operator is not None else None


Datum = Union[Symbol, String, Number, Char, Quote, FunctionRef, SList]


def describe(datum: Datum) -> str:
    """How a diagnostic names a datum it did not expect."""
    if isinstance(datum, Symbol):
        return f"symbol {datum.text}"
    if isinstance(datum, String):
        return f"string {datum.value!r}"
    if isinstance(datum, Number):
        return f"number {datum.text}"
    if isinstance(datum, SList):
        return f"list ({datum.head() or '...'} ...)" if datum.items else "empty list ()"
    return type(datum).__name__.lower()
