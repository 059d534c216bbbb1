"""What the tool reads as source: UTF-8 (a UTF-8 BOM accepted), anything else a positioned
diagnostic naming the byte and the encoding it looks like; NUL bytes, long lines, deep nesting,
huge and unreadable files diagnosed at their position, never a traceback."""
from __future__ import annotations

import argparse
import contextlib
import io
import os
import shutil
from pathlib import Path

import pytest

import compiler.commands
import dsl.source
from compiler.build import compile_sources, load_model, source_hash
from dsl.errors import DiagnosticError
from dsl.reader import read
from dsl.source import (MAX_DEPTH, MAX_FILE_BYTES, MAX_FILE_MIB, MAX_LINE_CHARS, MAX_SYNTAX_ERRORS,
                        decode_source, read_source)
from runtime import cli

DATA = Path(__file__).resolve().parents[1] / "data"
GOOD = DATA / "good" / "all_features.lisp"
GOOD_DOMAIN = DATA / "good" / "domain"
DOMAIN = Path(__file__).resolve().parents[2] / "domains" / "medication"
BAD = DATA / "bad"
ROOT_USER = hasattr(os, "geteuid") and os.geteuid() == 0


def headlines(error: DiagnosticError) -> list[str]:
    return [d.headline() for d in error.diagnostics]


def decode_error(data: bytes, file: str = "m.lisp") -> list[str]:
    with pytest.raises(DiagnosticError) as caught:
        decode_source(data, file)
    caught.value.render()  # rendering never raises
    return headlines(caught.value)


def check(*args: str) -> tuple[int, str, str]:
    """`innerspeech ARGS` in-process: (status, stdout, stderr)."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            status = cli.main(list(args))
        except SystemExit as exit_:
            status = exit_.code
    return status, out.getvalue(), err.getvalue()


# ---- the decoding rule ----------------------------------------------------------------------

def test_utf8_text_is_read_as_is():
    assert decode_source('(a "café – ok")\n'.encode(), "m.lisp") == '(a "café – ok")\n'


def test_a_utf8_bom_is_accepted_and_dropped():
    assert decode_source(b"\xef\xbb\xbf(a)\n", "m.lisp") == "(a)\n"


def test_positions_after_a_bom_do_not_count_it():
    text = decode_source(b"\xef\xbb\xbf(a #b)\n", "m.lisp")
    with pytest.raises(DiagnosticError) as caught:
        read(text, "m.lisp")
    assert headlines(caught.value)[0].startswith("m.lisp:1:4: unexpected character '#'")
    assert decode_error(b"\xef\xbb\xbf(ab\xe9)") == [
        "m.lisp:1:4: byte 0xe9: the file looks like Latin-1 or Windows-1252, not UTF-8; save it as UTF-8"]


@pytest.mark.parametrize("data, expected", [
    # Latin-1 / Windows-1252: a byte that is not UTF-8 inside a word or a string
    ('(a)\n  (b "café")\n'.encode("latin-1"),
     "2:10: byte 0xe9: the file looks like Latin-1 or Windows-1252, not UTF-8; save it as UTF-8"),
    ('(a "é")'.encode("latin-1"),
     "1:5: byte 0xe9: the file looks like Latin-1 or Windows-1252, not UTF-8; save it as UTF-8"),
    ("(say “hello”)".encode("cp1252"),
     "1:6: byte 0x93: the file looks like Latin-1 or Windows-1252, not UTF-8; save it as UTF-8"),
    # UTF-16, with a byte-order mark or with a NUL beside every ASCII character
    (b"\xff\xfe" + "(a)\n(b)".encode("utf-16-le"),
     "1:1: byte 0xff: the file looks like UTF-16 (LE), not UTF-8; save it as UTF-8"),
    (b"\xfe\xff" + "(a)\n(b)".encode("utf-16-be"),
     "1:1: byte 0xfe: the file looks like UTF-16 (BE), not UTF-8; save it as UTF-8"),
    ("(a)\n(b c d)".encode("utf-16-le"),
     "1:2: byte 0x00: the file looks like UTF-16 (LE), not UTF-8; save it as UTF-8"),
    ("(a)\n(b c d)".encode("utf-16-be"),
     "1:1: byte 0x00: the file looks like UTF-16 (BE), not UTF-8; save it as UTF-8"),
    # anything else: stray bytes between forms, bytes no 8-bit code page uses, a cut sequence
    (b"(a)\n(b)\n\xff\xfe", "3:1: byte 0xff: the file is not UTF-8; save it as UTF-8"),
    (b"(a)\n(b)\xff\xfe", "2:4: byte 0xff: the file is not UTF-8; save it as UTF-8"),
    (b"(a \x81)", "1:4: byte 0x81: the file is not UTF-8; save it as UTF-8"),
    (b"(a \xe2\x82)", "1:4: byte 0xe2: the file is not UTF-8; save it as UTF-8"),
], ids=["latin1", "latin1-string", "cp1252-quotes", "utf16le-bom", "utf16be-bom", "utf16le", "utf16be",
        "stray", "stray-after-form", "undefined-byte", "cut-sequence"])
def test_other_encodings_are_a_diagnostic_at_the_first_bad_byte(data, expected):
    assert decode_error(data) == [f"m.lisp:{expected}"]


def test_the_column_counts_characters_of_the_valid_text_before_the_byte():
    data = '(a "éé" '.encode() + b"\xff)"
    assert decode_error(data)[0].startswith("m.lisp:1:9: byte 0xff:")


def test_the_source_line_of_an_encoding_error_is_shown_with_the_byte_replaced():
    with pytest.raises(DiagnosticError) as caught:
        decode_source('(a)\n(b "café")\n'.encode("latin-1"), "m.lisp")
    assert caught.value.render().splitlines()[1:] == ['    (b "caf\ufffd")', "           ^"]


def test_a_utf16_file_shows_what_it_says():
    with pytest.raises(DiagnosticError) as caught:
        decode_source("(clear-all)\n".encode("utf-16"), "m.lisp")
    assert caught.value.render().splitlines()[1] == "    (clear-all)"


def test_a_file_with_a_utf8_bom_compiles_clean_to_the_same_tables(tmp_path):
    plain, bom = tmp_path / "plain" / GOOD.name, tmp_path / "bom" / GOOD.name
    for path, prefix in ((plain, b""), (bom, b"\xef\xbb\xbf")):
        path.parent.mkdir()
        path.write_bytes(prefix + GOOD.read_bytes())
    with_bom, without = compile_sources([bom]), compile_sources([plain])
    assert with_bom.warnings == []
    ignore = {"SOURCES", "SOURCE_HASH"}
    assert {k: v for k, v in with_bom.tables.items() if k not in ignore} == \
           {k: v for k, v in without.tables.items() if k not in ignore}


def test_a_domain_whose_files_have_a_utf8_bom_checks_as_without(tmp_path):
    plain, bom = tmp_path / "plain" / DOMAIN.name, tmp_path / "bom" / DOMAIN.name
    shutil.copytree(DOMAIN, plain)
    shutil.copytree(DOMAIN, bom)
    for path in bom.iterdir():
        path.write_bytes(b"\xef\xbb\xbf" + path.read_bytes())
    status, out, err = check("check", str(bom))
    assert (status, out) == (0, f"{bom}: ok ({len(list(bom.iterdir()))} files)\n")
    assert "Traceback" not in err
    assert err.replace(str(bom), "D") == check("check", str(plain))[2].replace(str(plain), "D")


# ---- the limits -----------------------------------------------------------------------------

def test_the_limits_are_the_documented_numbers():
    assert (MAX_FILE_MIB, MAX_FILE_BYTES, MAX_LINE_CHARS, MAX_DEPTH, MAX_SYNTAX_ERRORS) == \
           (64, 64 << 20, 10_000, 64, 100)
    guide = (Path(__file__).resolve().parents[2] / "docs" / "authoring.md").read_text(encoding="utf-8")
    section = guide[guide.index("## Files the tool reads"):]
    for number in ("64 MiB", "10,000 characters", "64 parentheses", "100 syntax errors"):
        assert number in section


def test_a_nul_byte_is_a_diagnostic_at_the_nul():
    assert decode_error(b"(a)\n(b \x00c)") == ["m.lisp:2:4: NUL byte in the file: is it a binary file?"]


def test_a_line_of_the_limit_is_read_and_one_more_character_is_not():
    assert decode_source(b"(a)\n" + "é".encode() * MAX_LINE_CHARS, "m.lisp")  # characters, not bytes
    assert decode_error(b"(a)\n" + b"a" * (MAX_LINE_CHARS + 1) + b"\n(b)") == [
        f"m.lisp:2:{MAX_LINE_CHARS + 1}: line longer than {MAX_LINE_CHARS} characters"]


def test_a_long_line_is_shown_cut_around_the_caret():
    with pytest.raises(DiagnosticError) as caught:
        decode_source(b"a" * 20_000, "m.lisp")
    _, line, caret = caught.value.render().splitlines()
    assert len(line) < 200 and line.startswith("    ...") and line.endswith("...")
    assert len(caret) < 200 and caret.endswith("^")


def test_nesting_up_to_the_limit_is_read():
    assert read("(" * MAX_DEPTH + ")" * MAX_DEPTH)
    assert read("'" * (MAX_DEPTH - 1) + "x")


def test_one_open_parenthesis_too_many_is_a_diagnostic_at_it():
    with pytest.raises(DiagnosticError) as caught:
        read("(a\n" + "(" * MAX_DEPTH + ")" * (MAX_DEPTH + 1), "m.lisp")
    assert headlines(caught.value) == [f"m.lisp:2:{MAX_DEPTH}: nested deeper than {MAX_DEPTH} parentheses"]


@pytest.mark.parametrize("text, expected", [
    ("(\n" * 100_000 + ")\n" * 100_000, f"{MAX_DEPTH + 1}:1: nested deeper than {MAX_DEPTH} parentheses"),
    ("'\n" * 100_000 + "x", f"{MAX_DEPTH + 1}:1: nested deeper than {MAX_DEPTH} parentheses and quotes"),
    ("#'\n" * 100_000 + "x", f"{MAX_DEPTH + 1}:1: nested deeper than {MAX_DEPTH} parentheses and quotes"),
    ("(a '\n" * 100_000, f"{MAX_DEPTH // 2 + 1}:1: nested deeper than {MAX_DEPTH} parentheses"),
], ids=["parens", "quotes", "function-quotes", "quoted-lists"])
def test_100000_levels_stop_at_the_limit_before_any_recursion_error(text, expected):
    with pytest.raises(DiagnosticError) as caught:
        read(text, "m.lisp")
    assert headlines(caught.value) == [f"m.lisp:{expected}"]


def test_quotes_close_with_their_datum_and_parentheses_elsewhere_do_not_count():
    many = MAX_DEPTH * 3
    text = ("(a " + "'b " * many + ")\n" + '"' + "(" * many + '"\n' + "; " + "(" * many + "\n"
            + "#| " + "(" * many + " |#\n" + "#\\( " * many + "\n" + "'(x) " * many)
    assert read(text)


def test_a_file_of_junk_stops_after_the_syntax_error_limit():
    with pytest.raises(DiagnosticError) as caught:
        read(("#" * 50 + "\n") * 10_000, "m.lisp")
    shown = headlines(caught.value)
    assert len(shown) == MAX_SYNTAX_ERRORS + 1
    assert shown[-2].startswith("m.lisp:2:50: unexpected character '#'")
    assert shown[-1] == f"m.lisp:3:1: more than {MAX_SYNTAX_ERRORS} syntax errors: the rest of the file is not read"


def test_the_deepest_model_the_reader_accepts_compiles(tmp_path):
    """Python's parser gives up near 100 nested levels in the generated module: the limit
    keeps the deepest !eval! below it."""
    inner = MAX_DEPTH - 2  # define-model and p
    expr = "(+ 1 " * inner + "1" + ")" * inner
    path = tmp_path / "deep.lisp"
    path.write_text(f"(clear-all)\n(define-model m (chunk-type g s) (add-dm (x isa g s 1)) (goal-focus x)\n"
                    f"  (p a =goal> isa g ==> !eval! {expr} -goal>))\n", encoding="utf-8")
    assert compile_sources([path]).warnings == []
    path.write_text(path.read_text().replace("!eval! (", "!eval! (+ 1 (") + ")", encoding="utf-8")
    with pytest.raises(DiagnosticError) as caught:
        compile_sources([path])
    assert [d.message for d in caught.value.diagnostics] == [f"nested deeper than {MAX_DEPTH} parentheses"]


def test_a_huge_file_is_refused_from_its_size_without_reading_it(tmp_path, monkeypatch):
    path = tmp_path / "huge.lisp"
    with path.open("wb") as stream:
        stream.truncate(MAX_FILE_BYTES + 1)  # sparse: no disk used
    monkeypatch.setattr(dsl.source, "open", _no_open, raising=False)
    with pytest.raises(DiagnosticError) as caught:
        read_source(path)
    assert headlines(caught.value) == [f"{path}:1:1: file of {MAX_FILE_MIB + 1} MiB: the limit is {MAX_FILE_MIB} MiB"]
    caught.value.render()
    assert len(source_hash([path])) == 64  # the cache key does not read it either


def _no_open(*args, **kwargs):
    raise AssertionError("the file was opened")


def test_a_huge_file_through_the_cli_and_load_model(tmp_path):
    path = tmp_path / "huge.lisp"
    with path.open("wb") as stream:
        stream.truncate(100 << 20)
    status, out, err = check("check", str(path))
    assert (status, out) == (1, "")
    assert err == f"{path}:1:1: file of 100 MiB: the limit is {MAX_FILE_MIB} MiB\n1 error\n"
    with pytest.raises(DiagnosticError):
        load_model(path)


# ---- files that cannot be read --------------------------------------------------------------

def test_a_directory_where_a_file_is_expected(tmp_path):
    with pytest.raises(DiagnosticError) as caught:
        compile_sources([tmp_path])
    assert headlines(caught.value) == [f"{tmp_path}:1:1: this is a directory, not a file"]


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no named pipes")
def test_a_pipe_is_refused_without_waiting_for_it(tmp_path):
    pipe = tmp_path / "pipe.lisp"
    os.mkfifo(pipe)
    status, _, err = check("check", str(pipe))
    assert status == 1
    assert err == f"{pipe}:1:1: not a regular file (a device, a pipe or a socket?)\n1 error\n"


def _unreadable(tmp_path: Path, monkeypatch) -> Path:
    """A domain whose protocol may not be read: by its mode, or (as root, whom modes do not
    stop) by an open that says so."""
    domain = tmp_path / "domain"
    shutil.copytree(GOOD_DOMAIN, domain)
    protocol = domain / "protocol.actr"
    if ROOT_USER:
        real_open = open

        def refusing_open(file, *args, **kwargs):
            if Path(file) == protocol:
                raise PermissionError(13, "Permission denied", str(file))
            return real_open(file, *args, **kwargs)

        monkeypatch.setattr("builtins.open", refusing_open)
    else:
        protocol.chmod(0)
    return domain


def test_an_unreadable_file_in_a_domain_is_a_diagnostic(tmp_path, monkeypatch):
    domain = _unreadable(tmp_path, monkeypatch)
    status, out, err = check("check", str(domain))
    assert (status, out) == (1, "")
    assert err == f"{domain / 'protocol.actr'}:1:1: cannot read the file: permission denied\n1 error\n"


def test_a_directory_that_cannot_be_listed_is_a_message(tmp_path, monkeypatch):
    domain = tmp_path / "domain"
    shutil.copytree(GOOD_DOMAIN, domain)

    def refusing_iterdir(self):
        raise PermissionError(13, "Permission denied", str(self))

    monkeypatch.setattr(Path, "iterdir", refusing_iterdir)
    status, out, err = check("check", str(domain))
    assert (status, out, err) == (1, "", f"innerspeech: {domain}: cannot read: permission denied\n")


def commands(**args) -> tuple[int, str, str]:
    """compiler.commands on its own, past the command line's checks of the options."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        status = compiler.commands.main(argparse.Namespace(**args))
    return status, out.getvalue(), err.getvalue()


def test_a_name_too_long_is_a_message():
    name = "a" * 5000 + ".lisp"
    status, out, err = commands(command="check", files=[name])
    assert (status, out) == (1, "")
    assert err == f"innerspeech: {name}: cannot read: file name too long\n"


def test_compile_to_a_path_that_cannot_be_written_is_a_message(tmp_path):
    blocker = tmp_path / "file.txt"
    blocker.write_text("")
    out = blocker / "out.py"
    status, stdout, err = commands(command="compile", source=str(GOOD), output=str(out))
    assert (status, stdout) == (1, "")
    assert err == f"innerspeech: cannot write {out}: {blocker} is not a directory\n"


def test_the_library_is_read_by_the_same_rule(tmp_path, monkeypatch):
    library = tmp_path / "library"
    library.mkdir()
    (library / "old.lisp").write_bytes('(define-model old (chunk-type g s) ; café\n)\n'.encode("latin-1"))
    monkeypatch.setenv("INNERSPEECH_LIBRARY", str(library))
    model = tmp_path / "m.lisp"
    model.write_text("(define-model m (:extends old))\n", encoding="utf-8")
    with pytest.raises(DiagnosticError) as caught:
        compile_sources([model])
    assert headlines(caught.value) == [
        f"{library / 'old.lisp'}:1:41: byte 0xe9: the file looks like Latin-1 or Windows-1252, not UTF-8; "
        "save it as UTF-8"]
    assert "caf\ufffd" in caught.value.render()


# ---- the bad corpus through the command line ------------------------------------------------

INPUT_CASES = sorted(p.name for p in BAD.glob("input_*") if p.suffix != ".expected")


def test_the_input_corpus_is_there():
    assert {"input_latin1.actr", "input_utf16.lisp", "input_stray_bytes.actr", "input_nul.lisp",
            "input_long_line.lisp", "input_deep.lisp"} <= set(INPUT_CASES)


@pytest.mark.parametrize("name", INPUT_CASES)
def test_cli_check_of_the_input_corpus_prints_the_expected_line(name, monkeypatch):
    monkeypatch.chdir(BAD)
    status, out, err = check("check", name)
    expected = (BAD / name).with_suffix(".expected").read_text(encoding="utf-8").splitlines()
    assert (status, out) == (1, "")
    assert "Traceback" not in err
    assert [line for line in err.splitlines() if line.startswith(f"{name}:")] == [f"{name}:{e}" for e in expected]
    assert err.splitlines()[-1] == "1 error"
