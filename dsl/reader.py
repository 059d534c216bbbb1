"""Reader: text → s-expression data (dsl.sexpr), through a lark LALR parser.

Syntax errors are collected, not thrown one at a time: an unexpected character is skipped,
a stray `)` dropped, and forms left open at the end are closed, so that one read reports
every syntax error in the file.
"""
from __future__ import annotations

import math
import re
from sys import intern
from collections.abc import Callable, Sequence
from contextvars import ContextVar
from dataclasses import dataclass, field
from functools import lru_cache
from importlib import resources
from typing import Any

from lark import Lark, Token, Transformer
from lark.exceptions import UnexpectedCharacters, UnexpectedInput, UnexpectedToken

from dsl.errors import Diagnostic, DiagnosticError, Span
from dsl.source import MAX_DEPTH, MAX_SYNTAX_ERRORS
from dsl.sexpr import Char, Datum, FunctionRef, Number, Quote, SList, String, Symbol

_TOKEN_NAMES = {
    "RPAR": "')'",
    "LPAR": "'('",
    "QUOTE": "quote (')",
    "FUNCTION_QUOTE": "#'",
    "$END": "end of file",
}


@lru_cache(maxsize=1)
def grammar_text() -> str:
    return resources.files("dsl").joinpath("grammar.lark").read_text(encoding="utf-8")


def make_parser(**options: Any) -> Lark:
    """The reader's parser; `options` are lark's own (Lark takes them untyped). The data is
    built as the parser reduces (lark's inline transformer): no parse tree is made, and each
    datum's span comes from its own tokens."""
    return Lark(
        grammar_text(),
        parser="lalr",
        lexer="contextual",
        strict=True,
        maybe_placeholders=False,
        lexer_callbacks=_DEPTH_CALLBACKS,
        transformer=_Builder(),
        **options,
    )


class _TooDeep(Exception):
    def __init__(self, token: Token):
        super().__init__(token)
        self.token = token


class _TooMany(Exception):
    """Raised by the recovery at the first syntax error past MAX_SYNTAX_ERRORS: a file of junk
    says so in a screenful, not in a million lines."""

    def __init__(self, error: UnexpectedInput):
        super().__init__(error)
        line = getattr(error, "line", 1)
        column = getattr(error, "column", 1)
        self.line = line if isinstance(line, int) and line >= 1 else 1
        self.column = column if isinstance(column, int) and column >= 1 else 1


class _Depth:
    """What is open as the lexer goes: '(' and quotes waiting for their datum. Nesting beyond
    MAX_DEPTH stops the read at the token that opens one level too many, long before the
    recursive stages after the parser (and Python's parser, for the generated module) give up."""

    def __init__(self) -> None:
        self.open: list[str] = []

    def opening(self, token: Token) -> Token:
        if len(self.open) >= MAX_DEPTH:
            raise _TooDeep(token)
        self.open.append(token.type)
        return token

    def closing(self, token: Token) -> Token:
        self._datum_done()  # a quote before ')' quotes nothing; the recovery says so
        if self.open and self.open[-1] == "LPAR":
            self.open.pop()
            self._datum_done()
        return token

    def atom(self, token: Token) -> Token:
        self._datum_done()
        return token

    def flat_list(self, token: Token) -> Token:
        """A flat list opens and closes one level at once."""
        if len(self.open) >= MAX_DEPTH:
            raise _TooDeep(token)
        self._datum_done()
        return token

    def _datum_done(self) -> None:
        while self.open and self.open[-1] != "LPAR":
            self.open.pop()


_depth: ContextVar[_Depth] = ContextVar("reader_depth")


def _track(method: Callable[[_Depth, Token], Token]) -> Callable[[Token], Token]:
    def callback(token: Token) -> Token:
        tracker = _depth.get(None)
        return token if tracker is None else method(tracker, token)
    return callback


_DEPTH_CALLBACKS = {
    "LPAR": _track(_Depth.opening), "QUOTE": _track(_Depth.opening), "FUNCTION_QUOTE": _track(_Depth.opening),
    "RPAR": _track(_Depth.closing), "FLAT_LIST": _track(_Depth.flat_list),
    **{atom: _track(_Depth.atom) for atom in ("STRING", "NUMBER", "CHAR", "BAR_SYMBOL", "SYMBOL")},
}


def _at(file: str, token: Token) -> Span:
    # A token the recovery makes up (Token("RPAR", ")")) has no position: it names the file's start.
    return Span.point(file, token.line or 1, token.column or 1)


def _too_deep(file: str, token: Token) -> Diagnostic:
    what = "parentheses" if token.type in ("LPAR", "FLAT_LIST") else "parentheses and quotes"
    return Diagnostic(_at(file, token), f"nested deeper than {MAX_DEPTH} {what}")


def _data(items: Sequence[Token | Datum]) -> tuple[Datum, ...]:
    """A rule's children without its punctuation tokens."""
    return tuple(i for i in items if not isinstance(i, Token))


@dataclass
class _Reading:
    """The file being read, for the builder's spans and the diagnostics it finds."""

    file: str
    diagnostics: list[Diagnostic] = field(default_factory=list)


_reading: ContextVar[_Reading] = ContextVar("reader_file")

_ATOM = re.compile(r"[^\s()]+")
# Symbol names are interned: a model names the same slots, types and chunks thousands of
# times, and the tables (and the chunks built from them) then hold each name once.


@lru_cache(maxsize=1)
def _number_pattern() -> re.Pattern[str]:
    """The NUMBER terminal's own regex: an atom of a flat list is a number exactly when the
    lexer would have read it as one."""
    return re.compile(_parser().get_terminal("NUMBER").pattern.to_regexp())


class _Builder(Transformer[Token, list[Datum]]):
    """Builds each datum as the parser reduces its rule (one builder serves every read; the
    file comes from `_reading`)."""

    def start(self, items: Sequence[Datum]) -> list[Datum]:
        return list(items)

    def list(self, items: Sequence[Token | Datum]) -> SList:
        first, last = items[0], items[-1]
        assert isinstance(first, Token) and isinstance(last, Token)
        if first.type == "FLAT_LIST":
            return _flat_list(_reading.get(), first)
        start, end = _token_span(first), _token_span(last)
        return SList(_data(items), Span(start.file, start.line, start.column, end.end_line, end.end_column))

    def quote(self, items: Sequence[Token | Datum]) -> Quote:
        return Quote(*_quoted(items))

    def function_ref(self, items: Sequence[Token | Datum]) -> FunctionRef:
        return FunctionRef(*_quoted(items))

    def string(self, items: Sequence[Token]) -> String:
        token = items[0]
        return String(_unescape(token.value[1:-1]), _token_span(token))

    def number(self, items: Sequence[Token]) -> Number:
        token = items[0]
        return _number_datum(_reading.get(), token.value, _token_span(token))

    def char(self, items: Sequence[Token]) -> Char:
        token = items[0]
        return Char(token.value[2:], _token_span(token))

    def bar_symbol(self, items: Sequence[Token]) -> Symbol:
        token = items[0]
        return Symbol(token.value[1:-1], token.value, _token_span(token))

    def symbol(self, items: Sequence[Token]) -> Symbol:
        token = items[0]
        return Symbol(intern(token.value.upper()), token.value, _token_span(token))


def _token_span(token: Token) -> Span:
    file = _reading.get().file
    line, column, end_line, end_column = token.line, token.column, token.end_line, token.end_column
    if line is None or column is None or end_line is None or end_column is None:
        return _at(file, token)
    return Span(file, line, column, end_line, end_column)


def _quoted(items: Sequence[Token | Datum]) -> tuple[Datum, Span]:
    mark, datum = items[0], items[-1]
    assert isinstance(mark, Token) and not isinstance(datum, Token)
    start = _token_span(mark)
    return datum, Span(start.file, start.line, start.column, datum.span.end_line, datum.span.end_column)


def _number_datum(reading: _Reading, text: str, span: Span) -> Number:
    try:
        value = _number(text)
    except ValueError:  # more digits than Python converts
        value = math.inf
    if not math.isfinite(value):
        shown = text if len(text) <= 24 else f"{text[:20]}... ({len(text)} characters)"
        reading.diagnostics.append(Diagnostic(span, f"number {shown} is out of range"))
        value = 0
    return Number(value, text, span)


def _flat_list(reading: _Reading, token: Token) -> SList:
    """The data of a FLAT_LIST token: each atom a number where the whole atom is one (as the
    NUMBER terminal decides) and a symbol otherwise, with the span it has in the file."""
    file, text = reading.file, token.value
    span = _token_span(token)
    line, line_start = span.line, 1 - span.column  # line_start: where the atom's line starts in `text`
    items: list[Datum] = []
    number = _number_pattern().fullmatch
    newline = text.find("\n")
    for match in _ATOM.finditer(text, 1, len(text) - 1):
        at = match.start()
        while 0 <= newline < at:
            line, line_start = line + 1, newline + 1
            newline = text.find("\n", newline + 1)
        atom = match.group()
        col = at - line_start + 1
        where = Span(file, line, col, line, col + len(atom))
        items.append(_number_datum(reading, atom, where) if number(atom)
                     else Symbol(intern(atom.upper()), atom, where))
    return SList(tuple(items), span)


_ESCAPE = re.compile(r"\\(.)", re.S)
_INTEGER = re.compile(r"[+-]?\d+\.?")


def _unescape(body: str) -> str:
    # Lisp strings escape by a backslash before any character; there are no \n codes.
    return _ESCAPE.sub(r"\1", body)


def _number(text: str) -> int | float:
    if _INTEGER.fullmatch(text):
        return int(text.rstrip("."))
    return float(text.replace("d", "e").replace("D", "e"))


_UNCLOSED = "unclosed '(':"


class _Recovery:
    """on_error callback for lark: records each error and repairs the input to go on."""

    def __init__(self, file: str, text: str = ""):
        self.file = file
        self.text = text
        self.diagnostics: list[Diagnostic] = []

    def __call__(self, error: UnexpectedInput) -> bool:
        if len(self.diagnostics) >= MAX_SYNTAX_ERRORS:
            raise _TooMany(error)
        return self._recover(error)

    def _recover(self, error: UnexpectedInput) -> bool:
        if isinstance(error, UnexpectedCharacters):
            char = error.char
            self.diagnostics.append(Diagnostic(
                Span.point(self.file, error.line, error.column),
                f"unexpected character {char!r}" + _char_hint(char)))
            return True
        assert isinstance(error, UnexpectedToken)
        token = error.token
        if token.type == "$END":
            return self._unclosed(error)
        if token.type == "RPAR":
            parser = error.interactive_parser
            stack = parser.parser_state.value_stack
            if stack and isinstance(stack[-1], Token) and stack[-1].type in ("QUOTE", "FUNCTION_QUOTE"):
                quote = stack[-1]
                self.diagnostics.append(Diagnostic(
                    _at(self.file, quote), f"nothing to quote: {quote.value} is followed by ')'"))
                parser.feed_token(Token.new_borrow_pos("SYMBOL", "nil", token))
                if any(isinstance(v, Token) and v.type == "LPAR" for v in stack):
                    parser.feed_token(token)
                    return True
            self.diagnostics.append(Diagnostic(_at(self.file, token), "unmatched ')'"))
            return True
        expected = ", ".join(sorted(_TOKEN_NAMES.get(e, e.lower()) for e in error.expected))
        self.diagnostics.append(Diagnostic(
            _at(self.file, token),
            f"unexpected {_TOKEN_NAMES.get(token.type, token.type.lower())}; expected {expected}"))
        return True

    def _unclosed(self, error: UnexpectedToken) -> bool:
        parser = error.interactive_parser
        # Open lists are not reduced yet, so their '(' tokens are still on the value stack.
        opened = [v for v in parser.parser_state.value_stack if isinstance(v, Token) and v.type == "LPAR"]
        if "RPAR" in error.expected and opened:
            opener = opened[-1]
            # lark places $END on the last token; name the real end of the text instead.
            end_line = self.text.count("\n") + 1
            end_column = len(self.text) - (self.text.rfind("\n") + 1) + 1
            where = f"line {end_line}, column {end_column}"
            self.diagnostics.append(Diagnostic(
                _at(self.file, opener),
                f"{_UNCLOSED} this form is still open at the end of the file ({where})"))
            for _ in opened:
                parser.feed_token(Token("RPAR", ")"))
            return True
        self.diagnostics.append(Diagnostic(_at(self.file, error.token), "end of file after a quote: nothing to quote"))
        return False


def _char_hint(char: str) -> str:
    if char == "#":
        return " (supported reader macros: #' #\\c #| |#)"
    if char == "|":
        return " (an unterminated |symbol|?)"
    if char == '"':
        return " (an unterminated string?)"
    return ""


def read(text: str, file: str = "<string>") -> list[Datum]:
    """Read every datum in `text`; raise DiagnosticError listing all syntax errors."""
    data, unclosed = read_recovering(text, file)
    if unclosed:
        raise DiagnosticError(unclosed, {file: text})
    return data


def read_recovering(text: str, file: str = "<string>") -> tuple[list[Datum], list[Diagnostic]]:
    """As `read`, except that forms left open at the end of the file (the only syntax errors
    whose repair, closing them there, leaves nothing of the text out) are reported beside the
    data, so that the forms can still be shaped and checked and the file's other errors found."""
    recovery = _Recovery(file, text)
    depth = _depth.set(_Depth())
    reading = _Reading(file)
    state = _reading.set(reading)
    try:
        data = _parser().parse(text, on_error=recovery)
    except _TooDeep as error:
        raise DiagnosticError(recovery.diagnostics + [_too_deep(file, error.token)], {file: text}) from error
    except _TooMany as error:
        stop = Diagnostic(Span.point(file, error.line, error.column),
                          f"more than {MAX_SYNTAX_ERRORS} syntax errors: the rest of the file is not read")
        raise DiagnosticError(recovery.diagnostics + [stop], {file: text}) from error
    except UnexpectedInput as error:
        if not recovery.diagnostics:
            line = getattr(error, "line", 1) or 1
            column = getattr(error, "column", 1) or 1
            recovery.diagnostics.append(Diagnostic(Span.point(file, line, column), "syntax error"))
        raise DiagnosticError(recovery.diagnostics, {file: text}) from error
    finally:
        _depth.reset(depth)
        _reading.reset(state)
    unclosed = [d for d in recovery.diagnostics if d.message.startswith(_UNCLOSED)]
    if len(unclosed) < len(recovery.diagnostics):
        raise DiagnosticError(recovery.diagnostics, {file: text})
    if reading.diagnostics:
        raise DiagnosticError(recovery.diagnostics + reading.diagnostics, {file: text})
    # lark types parse() as giving a tree; with the builder inline it gives what `start` built
    assert isinstance(data, list)
    return data, unclosed


@lru_cache(maxsize=1)
def _parser() -> Lark:
    return make_parser()
