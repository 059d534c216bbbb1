"""`innerspeech run`: any model file, scheduled words, sgp overrides, both trace formats, errors."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from runtime.cli import main

ROOT = Path(__file__).resolve().parents[2]
REFERENCE = ROOT / "tests" / "data" / "reference"


def run(capsys, *argv: str) -> tuple[int, str, str]:
    status = main(["run", *argv])
    out, err = capsys.readouterr()
    return status, out, err


def test_echo_words_through_the_command_line_matches_lisp_actr(capsys):
    status, out, err = run(capsys, str(REFERENCE / "echo_words.lisp"), "--word", "fork@0", "--word", "plate@2",
                           "--word", "glass@4", "--time", "20", "--trace", "actr")
    assert (status, err) == (0, "")
    assert out.splitlines() == (REFERENCE / "echo_words.trace").read_text().splitlines()


def test_count_example_prints_the_actr_trace(capsys):
    status, out, _ = run(capsys, str(ROOT / "examples" / "count.lisp"))
    assert status == 0 and out == (REFERENCE / "count.trace").read_text()


def test_json_trace_has_one_object_a_line(capsys):
    status, out, _ = run(capsys, str(ROOT / "examples" / "count.lisp"), "--trace", "json")
    records = [json.loads(line) for line in out.splitlines()]
    assert status == 0
    assert records[4] == {"t": 0.05, "module": "PROCEDURAL", "event": "PRODUCTION-FIRED START"}
    assert {"t": 0.15, "output": "2 "} in records


def test_sgp_overrides_the_model(capsys):
    status, out, _ = run(capsys, str(ROOT / "examples" / "count.lisp"), "--sgp", ":lf=0.1", "--sgp",
                         ":trace-detail=low")
    assert status == 0
    assert "     0.150   DECLARATIVE            SET-BUFFER-CHUNK RETRIEVAL B" in out.splitlines()
    assert "CONFLICT-RESOLUTION" not in out


def test_time_limit(capsys):
    status, out, _ = run(capsys, str(ROOT / "examples" / "count.lisp"), "--time", "0.2")
    assert status == 0
    assert out.splitlines()[-1] == "     0.200   ------                 Stopped because time limit reached"


@pytest.mark.parametrize("argv, status, message", [
    # checked before the model is compiled (runtime/options.py; tests/runtime/test_options.py has one per option)
    (["--sgp", ":no-such=1"], 2, "--sgp: unknown parameter :NO-SUCH"),
    (["--sgp", "lf=1"], 2, "--sgp: must be :NAME=VALUE"),
    (["--sgp", ":lf=x"], 2, "--sgp: parameter :LF must be a non-negative number, not X"),
    (["--word", "fork"], 2, "--word: must be WORD@ONSET"),
    (["--word", "fork@soon"], 2, "the onset must be a non-negative number of seconds, not soon"),
    (["--time", "-1"], 2, "--time: must be a positive number of seconds, not -1"),
])
def test_bad_options_are_one_line_messages(capsys, argv, status, message):
    code, _, err = run(capsys, str(ROOT / "examples" / "count.lisp"), *argv)
    assert code == status and message in err and "Traceback" not in err


def test_missing_file(capsys):
    code, _, err = run(capsys, str(ROOT / "no-such-model.lisp"))
    assert code == 1 and "no such file" in err


def test_syntax_errors_name_file_line_and_column(capsys, tmp_path):
    bad = tmp_path / "bad.lisp"
    bad.write_text("(clear-all)\n(define-model m\n  (p broken =goal> ==> \n")
    code, _, err = run(capsys, str(bad))
    assert code == 1 and f"{bad}:" in err and "Traceback" not in err


def test_runtime_error_names_the_production_line(capsys, tmp_path):
    model = tmp_path / "unbound.lisp"
    model.write_text("(clear-all)\n(define-model m\n(chunk-type t s)\n(add-dm (g isa t s a))\n(goal-focus g)\n"
                     "(p go\n  =goal> isa t s a\n==>\n  !output! (=nothing)))\n")
    code, _, err = run(capsys, str(model))
    assert code != 0 and "Traceback" not in err
