"""A session: one world and one mind across commands. Objects stay where the last command
put them, the robot's beliefs follow its own actions, and a conflict the partner resolved
is remembered (and, long unused, forgotten) through declarative memory."""
from __future__ import annotations

import math

import pytest

from runtime.partner import protocol_answers
from runtime.session import Session, setting_objects
from runtime.trial import LineKind

PLACE_ON = "Place the knife on the plate"
PLACE_RIGHT = "Place the knife at the right of the plate"


def _texts(result, kind=None):
    return [line.text for line in result.lines if kind is None or line.kind == kind]


def _questions(result):
    return [t for t in _texts(result, LineKind.OVERT) if t.endswith("?")]


@pytest.fixture
def session(runner):
    s = Session(runner, "I1")
    yield s
    s.close()


def test_the_world_and_the_mind_go_on(session):
    first = session.command(PLACE_ON, protocol_answers(("yes",)))
    assert first.success and _questions(first) == ["Sorry, do you desire that?"]
    plate = session.body.object_pose("plate")[0]
    knife = session.body.object_pose("knife")[0]
    assert math.dist(knife[:2], plate[:2]) < 0.03  # the knife stays on the plate

    second = session.command(PLACE_RIGHT, protocol_answers(()))
    assert second.success and not _questions(second)
    assert second.lines[0].t > first.end_s  # the same clock, going on
    assert second.actions[0]["object"] == "knife" and second.actions[0]["executed"]
    knife = session.body.object_pose("knife")[0]
    assert knife[1] > plate[1] + 0.05  # off the plate, to the diner's right (the robot's left, +y)

    third = session.command(PLACE_ON, protocol_answers(()))
    assert third.success, third.verdict
    assert not _questions(third)  # not asked again
    assert "Last time you wanted the knife on the plate" in _texts(third, LineKind.INNER)
    assert 0 < third.td_ms < first.td_ms  # a shorter conflict: remembered, not negotiated


def test_beliefs_follow_the_robots_own_actions(runner):
    """In I6 only the plate is on the table; once the robot has put the napkin there, "pick
    the napkin" is a discrepancy: it knows the napkin is on the table now."""
    s = Session(runner, "I6")
    try:
        put = s.command("Place the napkin on the plate", protocol_answers(()))
        assert put.success
        assert "napkin" in setting_objects(s.body, "main-table")
        where = s.mind.model.declarative.get("WHERE-NAPKIN")
        assert where is not None and where.get("ON-SETTING") is True
        pick = s.command("Pick the napkin", protocol_answers(("Give me the glass",)))
        assert "The object is already on the table" in _texts(pick, LineKind.INNER)
        assert pick.success, pick.verdict  # the new request, the glass handed over
    finally:
        s.close()


def test_an_old_wish_is_forgotten_and_asked_again(session):
    session.command(PLACE_ON, protocol_answers(("yes",)))
    session.command(PLACE_RIGHT, protocol_answers(()))
    # a quarter of an hour later the wish, heard and followed once, has decayed below the
    # retrieval threshold (two references, optimised learning: after some 870 s)
    later = session.command(PLACE_ON, protocol_answers(("yes",)), pause_s=900.0)
    assert _questions(later) == ["Sorry, do you desire that?"]
    assert not any(t.startswith("Last time") for t in _texts(later))
    assert later.success


def test_a_remembered_no_keeps_the_etiquette(session):
    first = session.command(PLACE_ON, protocol_answers(("No",)))
    assert first.success and _questions(first)
    again = session.command(PLACE_ON, protocol_answers(()))
    assert not _questions(again)
    assert "Last time you did not want the knife on the plate" in _texts(again, LineKind.INNER)
    assert again.success, again.verdict  # the knife stays at the right of the plate, by the rule


def test_without_inner_speech_nothing_is_kept(runner):
    s = Session(runner, "I1", inner_speech=False)
    try:
        for _ in range(2):
            result = s.command(PLACE_ON, protocol_answers(("yes",)))
            assert not _questions(result)
        assert s.mind.model.declarative._by_slot.get(("WISH-OF", "PARTNER")) is None
    finally:
        s.close()


def test_same_session_same_transcript(runner):
    def transcript():
        s = Session(runner, "I1")
        try:
            results = [s.command(PLACE_ON, protocol_answers(("yes",))), s.command(PLACE_RIGHT, protocol_answers(())),
                       s.command(PLACE_ON, protocol_answers(()))]
            return [(line.t, line.kind, line.text) for r in results for line in r.lines], \
                [r.firings for r in results]
        finally:
            s.close()
    assert transcript() == transcript()


def test_run_with_several_commands_is_one_session(tmp_path):
    import json
    import subprocess
    import sys
    from pathlib import Path

    out = tmp_path / "session.json"
    done = subprocess.run([sys.executable, "-m", "runtime.cli", "run", "domains/table_setting", "--context", "I1",
                           "--mode", "kinematic", "--say", PLACE_ON, "--reply", "yes", "--say", PLACE_RIGHT,
                           "--say", PLACE_ON, "--json", str(out)],
                          cwd=Path(__file__).resolve().parents[2], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.count("success: place knife") == 3
    assert "(thinks) Last time you wanted the knife on the plate" in done.stdout
    session = json.loads(out.read_text())["session"]
    assert [r["say"] for r in session] == [PLACE_ON, PLACE_RIGHT, PLACE_ON]
    assert [sum(u["text"].endswith("?") and u["kind"] == "overt" for u in r["utterances"]) for r in session] == [1, 0, 0]


def test_a_persuasion_is_remembered_too():
    """Medication: the sedative on the dish is a risk the robot weighs (negotiable) and a place
    the rules do not give; both answers are kept, so the third command asks nothing."""
    from compiler.build import load_model
    from runtime.scene_from_domain import scene_spec
    from runtime.session import questions, run_session
    from runtime.trial import TrialRunner
    from pathlib import Path

    tables = load_model(Path(__file__).resolve().parents[2] / "domains" / "medication")
    [session] = tables["DOMAIN"]["sessions"]
    results = run_session(TrialRunner(tables, scene_spec(tables["DOMAIN"])), session)
    assert [questions(r) for r in results] == [2, 0, 0, 0]
    assert all(r.success for r in results), [r.verdict for r in results if not r.success]
    third = _texts(results[2], LineKind.INNER)
    assert "Last time you wanted me to place the sedative" in third
    assert "Last time you wanted the sedative on the dish" in third


def test_a_later_answer_replaces_a_forgotten_one(session):
    """Asked again once the old wish has decayed, the partner says no: from then on the robot
    remembers that, not the yes it had forgotten."""
    session.command(PLACE_ON, protocol_answers(("yes",)))
    again = session.command(PLACE_ON, protocol_answers(("No",)), pause_s=900.0)
    assert _questions(again) == ["Sorry, do you desire that?"] and again.success
    then = session.command(PLACE_ON, protocol_answers(()))
    assert not _questions(then)
    assert "Last time you did not want the knife on the plate" in _texts(then, LineKind.INNER)
    assert then.success, then.verdict


def test_the_partner_contradicts_a_remembered_wish(session):
    """Said aloud, a remembered wish can be contradicted: the robot stops, asks again, does
    what the partner answers now, and remembers that instead."""
    session.command(PLACE_ON, protocol_answers(("yes",)))
    session.command(PLACE_RIGHT, protocol_answers(()))
    plate = session.body.object_pose("plate")[0]
    knife_before = session.body.object_pose("knife")[0]
    contradicted = session.command(PLACE_ON, protocol_answers(("No", "No")))
    overt = _texts(contradicted, LineKind.OVERT)
    assert overt[0] == "As last time, I place the knife on the plate\u2026"
    assert _questions(contradicted) == ["Sorry, do you desire that?"]  # asked again
    assert "Ok, I will follow the etiquette" in _texts(contradicted, LineKind.INNER)
    assert contradicted.success, contradicted.verdict
    knife = session.body.object_pose("knife")[0]
    assert knife[1] > plate[1] + 0.05 and math.dist(knife[:2], knife_before[:2]) < 0.03  # not on the plate
    assert contradicted.td_ms > 0  # the contradiction is a conflict of its own
    wishes = [c.get("ANSWER") for c in session.mind.model.declarative.chunks
              if c.type == "PARTNER-WISH" and c.get("OBJ") == "KNIFE"]
    assert wishes and set(wishes) == {"NO"}  # the old wish replaced, not kept beside the new

    session.command(PLACE_RIGHT, protocol_answers(()))
    later = session.command(PLACE_ON, protocol_answers(()))
    assert "Last time you did not want the knife on the plate" in _texts(later, LineKind.INNER)
    assert _texts(later, LineKind.OVERT)[0] == "As last time, I do not place the knife on the plate\u2026"
    assert not _questions(later)
    assert later.success, later.verdict
    assert session.body.object_pose("knife")[0][1] > plate[1] + 0.05  # by the rule, as now wanted


def test_a_yes_to_a_remembered_wish_lets_it_go_on(session):
    session.command(PLACE_ON, protocol_answers(("yes",)))
    session.command(PLACE_RIGHT, protocol_answers(()))
    confirmed = session.command(PLACE_ON, protocol_answers(("Yes",)))
    assert not _questions(confirmed) and confirmed.success, confirmed.verdict
    assert "So I will do as you wish" in _texts(confirmed, LineKind.INNER)
    plate, knife = session.body.object_pose("plate")[0], session.body.object_pose("knife")[0]
    assert math.dist(knife[:2], plate[:2]) < 0.03
