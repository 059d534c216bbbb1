"""Shape patterns for forms: each DSL form's shape is declared once, as data.

A pattern consumes items of an s-expression list from a position and returns what it
captured; a mismatch raises ShapeError with the span of the offending item and what was
expected there, so every form gets `file:line:col: expected ..., found ...` for free.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Generic, TypeVar

from dsl.errors import Span
from dsl.sexpr import Datum, Number, SList, String, Symbol, describe


T = TypeVar("T")
T_co = TypeVar("T_co", covariant=True)
D = TypeVar("D", bound=Datum)


class ShapeError(Exception):
    def __init__(self, span: Span, message: str):
        super().__init__(message)
        self.span = span
        self.message = message


@dataclass
class Cursor:
    """Items being matched and the span to blame when they run out."""

    items: tuple[Datum, ...]
    end: Span
    i: int = 0

    def peek(self) -> Datum | None:
        return self.items[self.i] if self.i < len(self.items) else None

    def take(self, expected: str) -> Datum:
        item = self.peek()
        if item is None:
            raise ShapeError(self.end, f"missing {expected}")
        self.i += 1
        return item


def _end_span(lst: SList) -> Span:
    # Blame the closing parenthesis when a list ends too early.
    return Span.point(lst.span.file, lst.span.end_line, max(1, lst.span.end_column - 1))


class Pattern(Generic[T_co]):
    """Matches items from the cursor and returns what it captured, a `T_co`."""

    expected = "a value"

    def match(self, cur: Cursor) -> T_co:
        raise NotImplementedError

    def can_start(self, item: Datum) -> bool:
        return True


@dataclass
class Sym(Pattern[Symbol]):
    """A symbol; `names` restricts it to those print names, `test` to a predicate."""

    expected: str = "a name"
    names: tuple[str, ...] = ()
    test: Callable[[Symbol], bool] | None = None

    def can_start(self, item: Datum) -> bool:
        return (isinstance(item, Symbol) and (not self.names or item.name in self.names)
                and (self.test is None or self.test(item)))

    def match(self, cur: Cursor) -> Symbol:
        item = cur.take(self.expected)
        if not isinstance(item, Symbol) or not self.can_start(item):
            raise ShapeError(item.span, f"expected {self.expected}, found {describe(item)}")
        return item


@dataclass
class Of(Pattern[D]):
    """One datum of the given node types (String, Number, ...)."""

    types: tuple[type[D], ...]
    expected: str = "a value"

    def can_start(self, item: Datum) -> bool:
        return isinstance(item, self.types)

    def match(self, cur: Cursor) -> D:
        item = cur.take(self.expected)
        if not isinstance(item, self.types):
            raise ShapeError(item.span, f"expected {self.expected}, found {describe(item)}")
        return item


@dataclass
class AnyDatum(Pattern[Datum]):
    expected: str = "a value"

    def match(self, cur: Cursor) -> Datum:
        return cur.take(self.expected)


@dataclass
class ListOf(Pattern[T_co]):
    """A nested list whose items match `inner` completely."""

    inner: Pattern[T_co]
    expected: str = "a list"

    def can_start(self, item: Datum) -> bool:
        return isinstance(item, SList)

    def match(self, cur: Cursor) -> T_co:
        item = cur.take(self.expected)
        if not isinstance(item, SList):
            raise ShapeError(item.span, f"expected {self.expected}, found {describe(item)}")
        return match_all(self.inner, item.items, _end_span(item), whole=item)


@dataclass
class Seq(Pattern[dict[str, Any]]):
    """Parts in order; each named part's capture under its name (the parts' types differ)."""

    parts: tuple[tuple[str | None, Pattern[Any]], ...]

    def can_start(self, item: Datum) -> bool:
        return self.parts[0][1].can_start(item) if self.parts else True

    def match(self, cur: Cursor) -> dict[str, Any]:
        out: dict[str, Any] = {}
        for name, part in self.parts:
            value = part.match(cur)
            if name is not None:
                out[name] = value
        return out


@dataclass
class Opt(Pattern[T_co | None]):
    inner: Pattern[T_co]

    def match(self, cur: Cursor) -> T_co | None:
        item = cur.peek()
        if item is not None and self.inner.can_start(item):
            return self.inner.match(cur)
        return None


@dataclass
class Many(Pattern[list[T_co]]):
    """Zero or more of `inner` up to the end of the list (or while `inner` can start)."""

    inner: Pattern[T_co]
    greedy_to_end: bool = True
    least: int = 0

    def match(self, cur: Cursor) -> list[T_co]:
        out = []
        while (item := cur.peek()) is not None:
            if not self.greedy_to_end and not self.inner.can_start(item):
                break
            out.append(self.inner.match(cur))
        if len(out) < self.least:
            item = cur.peek()
            raise ShapeError(item.span if item is not None else cur.end, f"missing {self.inner.expected}")
        return out


@dataclass
class Alt(Pattern[T_co]):
    options: tuple[Pattern[T_co], ...]
    expected: str = "a value"

    def can_start(self, item: Datum) -> bool:
        return any(o.can_start(item) for o in self.options)

    def match(self, cur: Cursor) -> T_co:
        item = cur.peek()
        if item is None:
            raise ShapeError(cur.end, f"missing {self.expected}")
        for option in self.options:
            if option.can_start(item):
                return option.match(cur)
        raise ShapeError(item.span, f"expected {self.expected}, found {describe(item)}")


@dataclass
class Keywords(Pattern[dict[str, tuple[Symbol, Any]]]):
    """`:key value` pairs; `allowed` maps each key to its value pattern, `required` must appear.

    Each key's value is what its own pattern captures, so the values have no one type."""

    allowed: dict[str, Pattern[Any]]
    required: tuple[str, ...] = ()
    expected: str = "a :keyword"

    def match(self, cur: Cursor) -> dict[str, tuple[Symbol, Any]]:
        out: dict[str, tuple[Symbol, Any]] = {}
        while cur.peek() is not None:
            key = cur.take(self.expected)
            if not (isinstance(key, Symbol) and key.is_keyword):
                raise ShapeError(key.span, f"expected {self.expected}, found {describe(key)}")
            name = key.name.lower()
            if name not in self.allowed:
                known = " ".join(sorted(self.allowed))
                raise ShapeError(key.span, f"unknown keyword {key.text} (known: {known})")
            if name in out:
                raise ShapeError(key.span, f"keyword {key.text} given twice")
            value_pattern = self.allowed[name]
            if cur.peek() is None:
                raise ShapeError(cur.end, f"missing a value after {key.text}")
            out[name] = (key, value_pattern.match(cur))
        for name in self.required:
            if name not in out:
                raise ShapeError(cur.end, f"missing {name}")
        return out


def match_all(pattern: Pattern[T], items: tuple[Datum, ...], end: Span, whole: SList | None = None) -> T:
    cur = Cursor(tuple(items), end)
    value = pattern.match(cur)
    extra = cur.peek()
    if extra is not None:
        raise ShapeError(extra.span, f"unexpected {describe(extra)}")
    if whole is not None and isinstance(value, dict):
        value.setdefault("_span", whole.span)
    return value


NAME = Sym("a name")
STRING = Of((String,), "a string")
NUMBER = Of((Number,), "a number")


def list_end(lst: SList) -> Span:
    return _end_span(lst)
