"""Teaching in a session: the partner states where something goes, in the domain's words
(a verb whose act is teach); the robot repeats it to itself, weighs it against the rule it
has, asks as for any request against the etiquette when they disagree, keeps it as a chunk
about this partner, and places by it later."""
from __future__ import annotations

import math

import pytest

from runtime.partner import protocol_answers
from runtime.session import Session, questions
from runtime.trial import LineKind

TEACH_GLASS = "The glass goes at the right of the plate"


def _inner(result):
    return [line.text for line in result.lines if line.kind == LineKind.INNER]


def _taught_chunks(session):
    return [c for c in session.mind.model.declarative.chunks if c.get("TAUGHT-BY")]


@pytest.fixture
def i6(runner):
    sessions = []

    def make(**kw):
        sessions.append(Session(runner, "I6", **kw))
        return sessions[-1]
    yield make
    for s in sessions:
        s.close()


def _glass_from_plate(session):
    glass, plate = session.body.object_pose("glass")[0], session.body.object_pose("plate")[0]
    return glass[0] - plate[0], glass[1] - plate[1]


def test_a_taught_rule_changes_a_later_placement(i6):
    untaught = i6()
    plain = untaught.command("Pick the glass", protocol_answers(()))
    assert plain.success
    before = _glass_from_plate(untaught)

    taught = i6()
    lesson = taught.command(TEACH_GLASS, protocol_answers(("Yes",)))
    # the usual dialogue: the rule the robot has, the etiquette's conflict, the question
    assert _inner(lesson)[:3] == [TEACH_GLASS, "The glass has to stay over the knife",
                                  "The position contravenes the etiquette!"]
    assert questions(lesson) == 1 and lesson.success and not lesson.actions
    later = taught.command("Pick the glass", protocol_answers(()))
    assert "The glass has to stay at the right of the plate" in _inner(later)
    assert later.success, later.verdict
    after = _glass_from_plate(taught)
    assert math.dist(before, after) > 0.05  # placed elsewhere than the fixed rule has it
    assert after[1] > 0.05  # to the diner's right of the plate (+y)


def test_a_rule_the_partner_does_not_stand_by_is_not_kept(i6):
    s = i6()
    lesson = s.command(TEACH_GLASS, protocol_answers(("No",)))
    assert questions(lesson) == 1 and lesson.success
    assert "Ok, I will follow the etiquette" in _inner(lesson)
    assert not _taught_chunks(s)
    later = s.command("Pick the glass", protocol_answers(()))
    assert "The glass has to stay at the right of the plate" not in _inner(later)
    assert later.success, later.verdict  # where the fixed rule puts it


def test_a_rule_that_agrees_is_kept_without_asking(runner):
    s = Session(runner, "I1")
    try:
        lesson = s.command("The spoon goes right of the knife", protocol_answers(()))
        assert questions(lesson) == 0 and lesson.success
        assert _inner(lesson)[0] == "The spoon goes at the right of the knife"
        assert "Ok, I will remember it" in [line.text for line in lesson.lines if line.kind == LineKind.OVERT]
        [rule] = _taught_chunks(s)
        assert (rule.get("OBJ1"), rule.get("POS"), rule.get("OBJ2"), rule.get("TAUGHT-BY")) == \
            ("SPOON", "RIGHT", "KNIFE", "PARTNER")
    finally:
        s.close()


def test_the_routines_are_not_taught(i6):
    s = i6(inner_speech=False)
    s.command(TEACH_GLASS, protocol_answers(("Yes",)))
    assert not _taught_chunks(s)


# ---- a fact: whose a thing is (the household's owner words and belongings) ----------------

@pytest.fixture(scope="module")
def desk():
    from compiler.build import load_model
    from runtime.scene_from_domain import scene_spec
    from runtime.trial import TrialRunner
    from tests.runtime.conftest import ROOT

    tables = load_model(ROOT / "domains" / "household")
    return TrialRunner(tables, scene_spec(tables["DOMAIN"]))


@pytest.fixture
def h1(desk):
    sessions = []

    def make(**kw):
        sessions.append(Session(desk, "H1", **kw))
        return sessions[-1]
    yield make
    for s in sessions:
        s.close()


def _on_desk(session, obj):
    from runtime.session import setting_objects
    return obj in setting_objects(session.body, session.setting)


def test_a_taught_fact_changes_a_later_action(h1):
    untold = h1()
    plain = untold.command("Pick the phone", protocol_answers(()))
    assert plain.success and _on_desk(untold, "phone") and "phone" not in untold.body.handed_over

    told = h1()
    fact = told.command("The phone is mine", protocol_answers(()))
    assert _inner(fact)[0] == "The phone belongs to the partner"
    assert questions(fact) == 0 and fact.success and not fact.actions
    later = told.command("Pick the phone", protocol_answers(()))
    assert "You told me the phone belongs to the partner" in _inner(later)
    assert later.success, later.verdict
    # handed to the partner, not put away on the desk: the physics says so
    assert "phone" in told.body.handed_over and not _on_desk(told, "phone")


def test_a_fact_against_what_the_robot_knows_raises_the_dialogue(h1):
    s = h1()
    fact = s.command("The remote is mine", protocol_answers(("Yes",)))
    assert _inner(fact)[:3] == ["The remote belongs to the partner", "I knew the remote belongs to the robot",
                                "What I know is not what I am told"]
    assert questions(fact) == 1 and fact.success, fact.verdict
    later = s.command("Pick the remote", protocol_answers(()))
    assert later.success and "remote" in s.body.handed_over


def test_a_fact_the_partner_does_not_stand_by_is_not_kept(h1):
    s = h1()
    fact = s.command("The remote is mine", protocol_answers(("No",)))
    assert questions(fact) == 1 and fact.success
    assert "Ok, I will keep what I know" in _inner(fact)
    later = s.command("Pick the remote", protocol_answers(()))
    assert not any(t.startswith("You told me") for t in _inner(later))
    assert later.success, later.verdict
    assert "remote" not in s.body.handed_over and _on_desk(s, "remote")


def test_whose_a_thing_is_is_not_where_it_is(h1):
    """A belonging chunk never answers the robot's question where a thing is: once it has put
    the remote on the desk, it knows the remote is there."""
    s = h1()
    assert s.command("Pick the remote", protocol_answers(())).success
    again = s.command("Pick the remote", protocol_answers(("Give me the pen",)))
    assert "The object is already on the table" in _inner(again)
