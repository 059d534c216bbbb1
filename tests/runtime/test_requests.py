"""Requests richer than verb-object-place, in a session: two tasks in one sentence, "it" and
"there" for what the dialogue named last, and a request that names no place."""
from __future__ import annotations

import math

import pytest

from runtime.middleware import Middleware
from runtime.partner import protocol_answers
from runtime.requests import Referents, tasks
from runtime.session import Session


@pytest.fixture(scope="module")
def middleware(tables):
    return Middleware.for_domain(tables["DOMAIN"], lambda word: 0.1)


def test_two_tasks_in_one_sentence(middleware):
    known = Referents()
    assert tasks(middleware, "Put the fork at the left of the plate and the knife at the right of it", known) == [
        "Put the fork at the left of the plate", "Put the knife at the right of the plate"]
    assert (known.obj, known.noun, " ".join(known.place)) == ("knife", "plate", "at the right of the plate")


def test_the_papers_second_clause_stays_one_task(middleware):
    said = "Pick the knife and place it on the plate"
    assert tasks(middleware, said, Referents()) == [said]


def test_it_and_there_stand_for_what_was_named_last(middleware):
    known = Referents()
    tasks(middleware, "Place the knife at the right of the plate", known)
    assert tasks(middleware, "Move it on the plate", known) == ["Move the knife on the plate"]
    assert tasks(middleware, "Put the spoon there", known) == ["Put the spoon on the plate"]
    assert tasks(middleware, "Place the glass over it", known) == ["Place the glass over the plate"]


def test_a_pronoun_with_nothing_named_before_is_left_as_said(middleware):
    assert tasks(middleware, "Pick it", Referents()) == ["Pick it"]


def test_a_sentence_of_two_tasks_is_done_as_two(runner):
    s = Session(runner, "I6")
    try:
        results = s.say("Put the fork at the left of the plate and the knife at the right of it", protocol_answers(()))
        assert [r.verdict.task for r in results] == ["place fork left plate", "place knife right plate"]
        assert all(r.success for r in results), [r.verdict for r in results]
        plate = s.body.object_pose("plate")[0]
        fork, knife = (s.body.object_pose(o)[0] for o in ("fork", "knife"))
        assert fork[1] < plate[1] < knife[1]  # the diner's left and right of the plate
        # "it": the knife, the last object named; moved onto the plate, as asked (yes)
        [moved] = s.say("Place it on the plate", protocol_answers(("Yes",)))
        assert moved.verdict.task == "place knife on plate" and moved.success, moved.verdict
        assert math.dist(s.body.object_pose("knife")[0][:2], plate[:2]) < 0.03
    finally:
        s.close()


def test_a_request_without_a_place_gets_the_etiquettes(runner):
    s = Session(runner, "I6")
    try:
        [placed] = s.say("Place the napkin", protocol_answers(()))
        assert placed.success, placed.verdict
        assert "The napkin has to stay on the plate" in [line.text for line in placed.lines]
        napkin, plate = s.body.object_pose("napkin")[0], s.body.object_pose("plate")[0]
        assert math.dist(napkin[:2], plate[:2]) < 0.03 and napkin[2] > plate[2]
    finally:
        s.close()


def _plan_turns(result):
    return [line.text for line in result.lines if line.kind == "inner" and line.text.startswith("Now the ")]


def test_set_the_table_plans_from_the_etiquette(runner):
    s = Session(runner, "I6")  # only the plate on the table
    try:
        [result] = s.say("Set the table", protocol_answers(()))
        assert _plan_turns(result) == ["Now the napkin", "Now the fork", "Now the knife", "Now the spoon", "Now the glass"]
        assert [a["object"] for a in result.actions] == ["napkin", "fork", "knife", "spoon", "glass"]
        assert result.success, result.verdict  # every object where its rule has it, in the physics
        # what it placed it knows at once: the spoon's anchor, the knife, is not "not there yet"
        assert not any("is not there yet" in line.text for line in result.lines)
    finally:
        s.close()


def test_set_the_table_places_only_what_is_missing(runner):
    s = Session(runner, "I1")  # plate, knife and fork on the table
    try:
        [result] = s.say("Set the table", protocol_answers(()))
        assert _plan_turns(result) == ["Now the napkin", "Now the spoon", "Now the glass"]
        assert result.success, result.verdict
    finally:
        s.close()


def test_the_routines_cannot_plan(runner):
    s = Session(runner, "I6", inner_speech=False)
    try:
        [result] = s.say("Set the table", protocol_answers(()))
        assert not result.actions and not result.success
    finally:
        s.close()


def test_a_step_the_robot_cannot_do_is_said_and_skipped(runner):
    """The knife on the plate (as the partner wanted) leaves the napkin no place: the robot
    says so, goes on with the plan, and ends saying that not everything is in its place."""
    s = Session(runner, "I1")
    try:
        s.say("Place the knife on the plate", protocol_answers(("Yes",)))
        [result] = s.say("Set the table", protocol_answers(()))
        assert _plan_turns(result) == ["Now the napkin", "Now the spoon", "Now the glass"]
        overt = [line.text for line in result.lines if line.kind == "overt"]
        assert overt[-1] == "I could not put everything in its place"
        assert "Everything is in its place" not in overt
        assert not result.success and "napkin" in result.verdict.reason
    finally:
        s.close()
