"""The paper's threads 1-3 (trials 1, 16 and 30): the same order of turns and decisions as
its Tables 1-4, emerging from the model and the physics."""
from __future__ import annotations

import pytest


def _said(result, kinds=("inner", "overt", "partner")):
    return [(line.kind, line.text) for line in result.lines if line.kind in kinds]


def _in_order(sequence, expected):
    """Each expected item appears, in this order (other items may stand between them)."""
    position = 0
    for item in expected:
        try:
            position = sequence.index(item, position) + 1
        except ValueError:
            return False
    return True


@pytest.fixture(scope="module")
def thread1(runner, trials):
    return runner.run(trials[1], True), runner.run(trials[1], False)


@pytest.fixture(scope="module")
def thread2(runner, trials):
    return runner.run(trials[16], True), runner.run(trials[16], False)


@pytest.fixture(scope="module")
def thread3(runner, trials):
    return runner.run(trials[30], True), runner.run(trials[30], False)


def test_thread1_inner_speech_rehearses_then_hands_over(thread1):
    inner, _ = thread1
    said = _said(inner)
    assert said[0] == ("partner", "Give me the napkin")
    assert _in_order(said, [("inner", "I have to give the napkin"), ("inner", "Where is the napkin?"),
                            ("inner", "I did not pick it before. I can pick it now!"),
                            ("inner", "I'm using the right arm"), ("inner", "I'm trying to give the napkin ...")])
    assert [(a["verb"], a["object"], a["arm"], a["executed"], a["handed_over"]) for a in inner.actions] == [
        ("hand-over", "napkin", "right", True, True)]
    assert inner.success and inner.transparent and inner.td_ms == 0


def test_thread1_without_inner_speech_only_the_routine_runs(thread1):
    inner, off = thread1
    assert [line for line in off.lines if line.kind in ("inner", "overt")] == []
    assert off.success and off.transparent
    assert off.te_ms < inner.te_ms


def test_thread2_dilemma_is_asked_and_the_partner_decides(thread2):
    inner, _ = thread2
    assert _in_order(_said(inner), [
        ("partner", "Place the napkin on the fork"),
        ("inner", "I have to place the napkin on the fork"),
        ("inner", "What does the etiquette require?"),
        ("inner", "The napkin has to stay on the plate"),
        ("inner", "The position contravenes the etiquette!"),
        ("overt", "Sorry, do you desire that?"),
        ("partner", "Yes, I do"),
        ("inner", "Ok, I prefer to follow your desire ..."),
        ("inner", "I'm using the right arm")])
    assert [(a["verb"], a["object"], a["target"], a["executed"]) for a in inner.actions] == [
        ("pick-place", "napkin", "on the fork", True)]
    assert inner.success and inner.transparent
    assert inner.td_ms > 0


def test_thread2_without_inner_speech_the_rule_is_broken_silently(thread2):
    _, off = thread2
    assert ("log", "warning: the requested position contravenes the etiquette") in _said(off, ("log",))
    assert not off.success and not off.transparent
    assert off.td_ms == 0


def test_thread3_discrepancy_asks_what_the_partner_really_wants(thread3):
    inner, _ = thread3
    assert _in_order(_said(inner), [
        ("partner", "Pick the fork"),
        ("inner", "I have to pick the fork"),
        ("inner", "Where is the fork?"),
        ("inner", "The object is already on the table"),
        ("inner", "Mmmm, is my knowledge wrong?"),
        ("overt", "Sorry, I know the object is already on the table. What do you really want?"),
        ("partner", "Give me the glass"),
        ("inner", "I have to give the glass"),
        ("inner", "Where is the glass?")])
    assert [(a["verb"], a["object"], a["handed_over"]) for a in inner.actions] == [("hand-over", "glass", True)]
    assert inner.success and inner.transparent and inner.td_ms > 0


def test_thread3_without_inner_speech_stops_with_a_message(thread3):
    _, off = thread3
    assert ("log", "cannot pick: the object is already on the table") in _said(off, ("log",))
    assert off.actions == []
    assert not off.success and not off.transparent
