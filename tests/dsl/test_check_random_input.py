"""Whatever the bytes of a file, `innerspeech check FILE` (the CLI entry point, in-process)
exits 0, 1 or 2, prints no traceback, and every diagnostic it prints is `FILE:line:col: `
at a line the file has."""
from __future__ import annotations

import contextlib
import io
import re
import string
import tempfile
from pathlib import Path

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from runtime import cli

SETTINGS = settings(max_examples=200, deadline=None, derandomize=True,
                    suppress_health_check=[HealthCheck.too_slow])

# Beginnings that steer random bytes to each branch of the decoding rule.
PREFIXES = st.sampled_from([b"", b"", b"\xef\xbb\xbf", b"\xff\xfe", b"\xfe\xff", b"(clear-all)\n",
                            b"(define-model m ", b'(a "caf\xe9")\n', b"a\x00b\x00", b"\x00a\x00b"])
BYTES = st.tuples(PREFIXES, st.binary(max_size=300)).map(b"".join)
# Printable text heavy in parentheses, quotes and comments, then in some encoding.
ALPHABET = string.printable + "(((())))''\"\"#|;é–\u00a0\ufeff"
TEXT = st.text(alphabet=ALPHABET, max_size=400)
ENCODED = st.tuples(TEXT, st.sampled_from(["utf-8", "utf-8-sig", "utf-16", "utf-16-be", "latin-1"])).map(
    lambda te: te[0].encode(te[1], errors="replace"))
NESTED = st.tuples(st.integers(0, 200), st.sampled_from(["(", "'", "(a '", "#'(", "(\n"]), TEXT).map(
    lambda t: (t[1] * t[0] + t[2]).encode())

_DIR = Path(tempfile.mkdtemp(prefix="innerspeech-random-"))


def check_bytes(data: bytes) -> None:
    path = _DIR / "random.lisp"
    path.write_bytes(data)
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            status = cli.main(["check", str(path)])
        except SystemExit as exit_:
            status = exit_.code
    stderr = err.getvalue()
    assert status in (0, 1, 2), stderr
    assert "Traceback" not in stderr
    lines = data.count(b"\n") + 1
    position = re.compile(re.escape(str(path)) + r":(\d+):(\d+): ")
    for line in stderr.splitlines():
        if line.startswith("    ") or re.fullmatch(r"\d+ errors?", line):
            continue  # an excerpt, or the count
        found = position.match(line)
        assert found, f"not file:line:col: {line!r}"
        assert 1 <= int(found.group(1)) <= lines and int(found.group(2)) >= 1, line
    if status == 0:
        assert out.getvalue() == f"{path}: ok (1 file)\n"


@SETTINGS
@given(data=BYTES)
def test_check_of_random_bytes(data):
    check_bytes(data)


@SETTINGS
@given(data=ENCODED)
def test_check_of_random_text_in_several_encodings(data):
    check_bytes(data)


@settings(SETTINGS, max_examples=60)
@given(data=NESTED)
def test_check_of_deep_random_nesting(data):
    check_bytes(data)
