"""The protocol's (session ...) form, run with inner speech and without: the robot asks the
first time a request breaks a rule and, having kept the partner's answer, not again; the
routines never ask and never learn. Same session and seed, same transcript."""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from compiler.build import load_model
from runtime.scene_from_domain import scene_spec
from runtime.session import run_session
from runtime.session_report import run_sessions, sessions_json
from runtime.trial import TrialRunner

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def table_setting(runner):
    return run_sessions(runner)


def test_the_session_form_compiles_to_the_domain(tables):
    [session] = tables["DOMAIN"]["sessions"]
    assert session["context"] == "I1" and session["partner"] == "ANNA"
    assert [c["replies"] for c in session["commands"]][:2] == [("Yes, I do",), ()]
    assert [c["after"] for c in session["commands"]][6] == 30


def test_questions_fall_as_the_robot_internalises(table_setting):
    [run] = table_setting
    assert run.questions(True) == [1, 0, 0, 1, 0, 0, 0, 0]
    first, again = run.first_and_again(True)
    assert first == pytest.approx(2 / 3) and again == 0
    with_speech = run.block(True)
    assert with_speech.ts == with_speech.n == 8  # judged from the physics, as the experiment judges
    remembered = [line.text for r in with_speech.results for line in r.lines if line.text.startswith("Last time")]
    assert remembered == ["Last time you wanted the knife on the plate", "Last time you did not want the fork on "
                          "the plate", "Last time you wanted the knife on the plate", "Last time you did not want the "
                          "fork on the plate"]


def test_the_routines_do_not_learn(table_setting):
    [run] = table_setting
    assert run.questions(False) == [0] * 8
    without = run.block(False)
    # only the requests that break no rule are done right; the others, never asked about, are not
    assert [r.success for r in without.results] == [False, True, False, False, True, False, False, False]


def test_the_report_json_holds_the_session_measures(table_setting):
    data = sessions_json(table_setting)
    [session] = data["sessions"]
    with_speech, without = session["blocks"]
    assert with_speech["inner_speech"] and not without["inner_speech"]
    assert with_speech["questions"] == [1, 0, 0, 1, 0, 0, 0, 0]
    assert [c["td_ms"] > 0 for c in with_speech["commands"]] == [True, False, True, True, False, True, True, True]
    assert with_speech["questions_first_again"] == [0.667, 0.0]


def test_another_domain_session():
    tables = load_model(ROOT / "domains" / "household")
    runner = TrialRunner(tables, scene_spec(tables["DOMAIN"]))
    session = tables["DOMAIN"]["sessions"][0]
    results = run_session(runner, session)
    asked = [sum(line.kind == "overt" and line.text.endswith("?") for line in r.lines) for r in results]
    assert asked == [1, 0, 0, 0, 1, 0, 0]
    assert all(r.success for r in results), [r.verdict for r in results if not r.success]
    again = run_session(runner, session)
    assert [[(line.t, line.text) for line in r.lines] for r in again] == [[(line.t, line.text) for line in r.lines]
                                                                            for r in results]
    assert [r.firings for r in again] == [r.firings for r in results]


def test_a_session_where_the_partner_changes_their_mind():
    """Session 2 of the household: the partner contradicts the wish the robot says aloud;
    it asks again, follows the new answer, and the next time recalls that one."""
    tables = load_model(ROOT / "domains" / "household")
    runner = TrialRunner(tables, scene_spec(tables["DOMAIN"]))
    results = run_session(runner, tables["DOMAIN"]["sessions"][1])
    asked = [sum(line.kind == "overt" and line.text.endswith("?") for line in r.lines) for r in results]
    assert asked == [1, 0, 1, 0, 0]
    assert all(r.success for r in results), [r.verdict for r in results if not r.success]
    said = [[line.text for line in r.lines if line.kind == "overt"] for r in results]
    assert said[2][0] == "As last time, I place the phone on the mat\u2026"
    assert said[4][0] == "As last time, I do not place the phone on the mat\u2026"
    # the phone ends where the rules have it, not on the mat (judged from the physics above)
    assert [a["object"] for a in results[4].actions] == ["phone"]


def test_a_session_of_taught_facts():
    """Session 3 of the household: told whose the phone and the remote are (the remote after a
    question, the robot having known it as its own), the robot hands them over when asked to
    pick them; the same session and seed give the same transcript."""
    tables = load_model(ROOT / "domains" / "household")
    runner = TrialRunner(tables, scene_spec(tables["DOMAIN"]))
    session = tables["DOMAIN"]["sessions"][2]
    results = run_session(runner, session)
    asked = [sum(line.kind == "overt" and line.text.endswith("?") for line in r.lines) for r in results]
    assert asked == [0, 0, 1, 0]
    assert all(r.success for r in results), [r.verdict for r in results if not r.success]
    assert [r.verdict.reason for r in results[1::2]] == ["handed over", "handed over"]
    again = run_session(runner, session)
    assert [[(line.t, line.text) for line in r.lines] for r in again] == [[(line.t, line.text) for line in r.lines]
                                                                            for r in results]


def test_the_sessions_command_reports(tmp_path):
    done = subprocess.run([sys.executable, "-m", "runtime.cli", "sessions", "domains/household",
                           "--json", str(tmp_path / "s.json"), "--report", str(tmp_path / "report")],
                          cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert "session 1 with inner speech: N 7  Ts 7" in done.stdout
    report = (tmp_path / "report" / "sessions.md").read_text()
    assert "| with inner speech | 7 | 7 | 1.000 |" in report and "0.67 → 0.00" in report
    assert json.loads((tmp_path / "s.json").read_text())["sessions"][0]["blocks"][0]["questions"] == [1, 0, 0, 0, 1, 0, 0]


def test_a_domain_without_sessions_says_so():
    done = subprocess.run([sys.executable, "-m", "runtime.cli", "sessions", "tests/data/domains/bar_counter"],
                          cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert done.returncode == 1 and "no sessions" in done.stderr and "Traceback" not in done.stderr
