"""Diagnostics: `file:line:col: severity: message`, with the source line and a caret."""
from __future__ import annotations

import os
import re
import stat
from dataclasses import dataclass, field
from functools import lru_cache


@dataclass(frozen=True, order=True)
class Span:
    file: str
    line: int
    column: int
    end_line: int
    end_column: int

    def at(self) -> str:
        return f"{self.file}:{self.line}"

    @staticmethod
    def point(file: str, line: int, column: int) -> "Span":
        return Span(file, line, column, line, column + 1)


@dataclass(frozen=True)
class Diagnostic:
    span: Span
    message: str
    severity: str = "error"  # error | warning
    notes: tuple[tuple[Span, str], ...] = field(default=())

    @property
    def is_error(self) -> bool:
        return self.severity == "error"

    def headline(self) -> str:
        kind = "" if self.is_error else "warning: "
        return f"{self.span.file}:{self.span.line}:{self.span.column}: {kind}{self.message}"

    def render(self, source: str | None = None) -> str:
        """The headline, then the offending line with a caret, then each note the same way."""
        parts = [self.headline()]
        parts.extend(_excerpt(source, self.span))
        for span, note in self.notes:
            parts.append(f"{span.file}:{span.line}:{span.column}: note: {note}")
            parts.extend(_excerpt(source if span.file == self.span.file else None, span))
        return "\n".join(parts)


def _excerpt(source: str | None, span: Span) -> list[str]:
    lines = _lines(source, span.file)
    if not 1 <= span.line <= len(lines):
        return []
    text, column = _shown(lines[span.line - 1], span.column)
    return [f"    {text}", "    " + " " * (column - 1) + "^"]


_EXCERPT_LONG, _EXCERPT_CHARS = 200, 120  # a longer line: the part around the caret


def _shown(line: str, column: int) -> tuple[str, int]:
    """The line as printed (tabs as one space, control characters as U+FFFD, a long line cut
    around the column) and where the column falls in it."""
    line = _CONTROLS.sub("\ufffd", line.rstrip("\r").expandtabs(1))
    if len(line) <= _EXCERPT_LONG:
        return line, column
    start = max(0, min(column - 1 - _EXCERPT_CHARS // 2, len(line) - _EXCERPT_CHARS))
    part = line[start:start + _EXCERPT_CHARS]
    head = "..." if start > 0 else ""
    tail = "..." if start + _EXCERPT_CHARS < len(line) else ""
    return head + part + tail, column - start + len(head)


_CONTROLS = re.compile("[\x00-\x08\x0b-\x1f\x7f]")


def _lines(source: str | None, file: str) -> list[str]:
    """The file's lines as the reader counts them (split at newlines only)."""
    if source is None:
        from dsl.source import MAX_FILE_BYTES, display_text  # dsl.source builds on this module
        try:
            info = os.stat(file)
            if not stat.S_ISREG(info.st_mode) or info.st_size > MAX_FILE_BYTES:
                return []  # never block on a pipe, nor load what the reader refused
            with open(file, "rb") as stream:
                source = display_text(stream.read(MAX_FILE_BYTES))
        except (OSError, ValueError):
            return []
    return _split(source)


@lru_cache(maxsize=8)  # a render shows many lines of one text: split it once
def _split(source: str) -> list[str]:
    return source.split("\n")


class DiagnosticError(Exception):
    """The one exception the language stages raise: it carries every diagnostic found."""

    def __init__(self, diagnostics: list[Diagnostic], sources: dict[str, str] | None = None):
        self.diagnostics = sorted(diagnostics, key=lambda d: (d.span.file, d.span.line, d.span.column))
        self.sources = sources or {}
        super().__init__("\n".join(d.headline() for d in self.diagnostics))

    def render(self) -> str:
        return "\n".join(d.render(self.sources.get(d.span.file)) for d in self.diagnostics)
