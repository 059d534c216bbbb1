"""Reading a source file: the one way the tool turns a model or domain file into text.

The rule: a file is UTF-8, with or without a UTF-8 byte-order mark (which is dropped). Anything
else is a diagnostic at the first byte that is not UTF-8, naming the byte and the encoding the
file looks like. The limits below are checked on the way, each a diagnostic at its position;
their numbers live here and in docs/authoring.md ("Files the tool reads") only.
"""
from __future__ import annotations

import errno
import os
import re
import stat
from pathlib import Path
from typing import NoReturn

from dsl.errors import Diagnostic, DiagnosticError, Span

MAX_FILE_MIB = 64
MAX_FILE_BYTES = MAX_FILE_MIB * 1024 * 1024
MAX_LINE_CHARS = 10_000
# Parentheses and quotes open at once. The generated Python module holds an !eval! expression
# as nested tuples, and Python's own parser gives up near 100 levels: 64 leaves room.
MAX_DEPTH = 64
# Syntax errors reported of one file before the reader stops.
MAX_SYNTAX_ERRORS = 100

UTF8_BOM = b"\xef\xbb\xbf"
_UTF16_LE, _UTF16_BE = ("UTF-16 (LE)", "utf-16-le"), ("UTF-16 (BE)", "utf-16-be")
_UTF16_BOMS = {b"\xff\xfe": _UTF16_LE, b"\xfe\xff": _UTF16_BE}


def read_source(path: str | Path) -> str:
    """The text of a source file, or DiagnosticError (at `path`) saying why there is none."""
    name = str(path)
    try:
        info = os.stat(path)
    except OSError as error:
        _fail(name, 1, 1, f"cannot read the file: {os_reason(error)}")
    except ValueError:  # a NUL in the name
        _fail(name, 1, 1, "cannot read the file: its name holds a NUL character")
    if stat.S_ISDIR(info.st_mode):
        _fail(name, 1, 1, "this is a directory, not a file")
    if not stat.S_ISREG(info.st_mode):
        _fail(name, 1, 1, "not a regular file (a device, a pipe or a socket?)")
    if info.st_size > MAX_FILE_BYTES:
        mib = -(-info.st_size // (1024 * 1024))
        _fail(name, 1, 1, f"file of {mib} MiB: the limit is {MAX_FILE_MIB} MiB")
    try:
        with open(path, "rb") as stream:
            data = stream.read(MAX_FILE_BYTES + 1)
    except OSError as error:
        _fail(name, 1, 1, f"cannot read the file: {os_reason(error)}")
    if len(data) > MAX_FILE_BYTES:  # it grew since the stat
        _fail(name, 1, 1, f"file of more than {MAX_FILE_MIB} MiB: the limit is {MAX_FILE_MIB} MiB")
    return decode_source(data, name)


def decode_source(data: bytes, file: str) -> str:
    """`data` as text by the rule above; DiagnosticError carrying a displayable text otherwise."""
    body = data[len(UTF8_BOM):] if data.startswith(UTF8_BOM) else data
    problem = _encoding_problem(data, body)
    if problem is not None:
        offset, message, utf16 = problem
        line, column = _position(body, offset)
        shown = display_text(data) if utf16 is None else _utf16_text(data, utf16)
        raise DiagnosticError([Diagnostic(Span.point(file, line, column), message)], {file: shown})
    text = body.decode("utf-8")
    diagnostics = _limit_problems(text, file)
    if diagnostics:
        raise DiagnosticError(diagnostics, {file: text})
    return text


def display_text(data: bytes) -> str:
    """Text to show source lines from, whatever the bytes: never raises."""
    body = data[len(UTF8_BOM):] if data.startswith(UTF8_BOM) else data
    return body.decode("utf-8", errors="replace")


def os_reason(error: OSError) -> str:
    """An OSError as a short phrase: "permission denied", "no such file or directory"."""
    if error.errno == errno.EACCES or isinstance(error, PermissionError):
        return "permission denied"
    reason = error.strerror or (os.strerror(error.errno) if error.errno else str(error))
    return reason[:1].lower() + reason[1:]


def _fail(file: str, line: int, column: int, message: str) -> NoReturn:
    raise DiagnosticError([Diagnostic(Span.point(file, line, column), message)], {})


def _encoding_problem(data: bytes, body: bytes) -> tuple[int, str, str | None] | None:
    """(offset in `body` of the first offending byte, message, the UTF-16 codec the file looks
    written in or None), or None for UTF-8 text."""
    for bom, (encoding, codec) in _UTF16_BOMS.items():
        if data.startswith(bom):
            return 0, _not_utf8(data[0], f"looks like {encoding}, not UTF-8"), codec
    interleaved = _nul_interleaved(body)
    if interleaved is not None:
        encoding, codec = interleaved
        return body.index(0), _not_utf8(0, f"looks like {encoding}, not UTF-8"), codec
    try:
        body.decode("utf-8")
    except UnicodeDecodeError as error:
        offset = error.start
        if _looks_like_cp1252(body):
            return offset, _not_utf8(body[offset], "looks like Latin-1 or Windows-1252, not UTF-8"), None
        return offset, _not_utf8(body[offset], "is not UTF-8"), None
    return None


def _utf16_text(data: bytes, codec: str) -> str:
    """What a UTF-16 file says, to show its first line under the diagnostic."""
    return data.decode(codec, errors="replace").lstrip("\ufeff")


def _not_utf8(byte: int, what: str) -> str:
    return f"byte 0x{byte:02x}: the file {what}; save it as UTF-8"


def _nul_interleaved(body: bytes) -> tuple[str, str] | None:
    """UTF-16 without a byte-order mark: ASCII text with a NUL beside every character."""
    sample = body[:512]
    sample = sample[:len(sample) // 2 * 2]
    if len(sample) < 4:
        return None
    even, odd = sample[0::2], sample[1::2]
    for zeros, chars, encoding in ((odd, even, _UTF16_LE), (even, odd, _UTF16_BE)):
        if zeros.count(0) >= 0.9 * len(zeros) and chars.count(0) <= 0.1 * len(chars):
            return encoding
    return None


def _looks_like_cp1252(body: bytes) -> bool:
    """Windows-1252 (and so Latin-1) text: it decodes, and a byte that is not ASCII stands
    inside a word, as é does in café (stray bytes between forms say nothing of an encoding)."""
    try:
        body.decode("cp1252")
    except UnicodeDecodeError:
        return False
    escaped = body.decode("utf-8", errors="surrogateescape")  # a bad byte b becomes U+DC00+b
    return _BAD_BYTE_IN_A_WORD.search(escaped) is not None


# A word here: letters, digits, and the quotes of a string ("é" is a word of its own).
_BAD_BYTE_IN_A_WORD = re.compile('[A-Za-z0-9"][\udc80-\udcff]|[\udc80-\udcff][A-Za-z0-9"]')


def _position(body: bytes, offset: int) -> tuple[int, int]:
    """(line, column) of byte `offset`: lines counted by newlines, the column in characters of
    the valid text before it on its line."""
    start = body.rfind(b"\n", 0, offset) + 1
    line = body.count(b"\n", 0, offset) + 1
    return line, len(body[start:offset].decode("utf-8", errors="replace")) + 1


def _limit_problems(text: str, file: str) -> list[Diagnostic]:
    diagnostics = []
    nul = text.find("\0")
    if nul >= 0:
        line, column = _text_position(text, nul)
        diagnostics.append(Diagnostic(Span.point(file, line, column), "NUL byte in the file: is it a binary file?"))
    lengths = list(map(len, text.split("\n")))
    if max(lengths) > MAX_LINE_CHARS:
        line = next(i for i, length in enumerate(lengths, 1) if length > MAX_LINE_CHARS)
        diagnostics.append(Diagnostic(Span.point(file, line, MAX_LINE_CHARS + 1),
                                      f"line longer than {MAX_LINE_CHARS} characters"))
    return diagnostics


def _text_position(text: str, index: int) -> tuple[int, int]:
    start = text.rfind("\n", 0, index) + 1
    return text.count("\n", 0, index) + 1, index - start + 1
