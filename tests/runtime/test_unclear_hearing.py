"""A hearing the recogniser was not sure of: the robot says so to itself and asks the partner
to say it again, rather than acting on a guess; an answer not understood makes it put its
question again. The chain (not-understood) and the threshold (robot :hearing-threshold) are the
domain's to change."""
from __future__ import annotations

from pathlib import Path

import pytest

from compiler.build import load_model
from runtime.partner import Heard
from runtime.scaffold import scaffold
from runtime.scene_from_domain import scene_spec
from runtime.trial import TrialRunner, TrialSpec

ASK_AGAIN = "Sorry, I did not understand. Could you say it again?"


@pytest.fixture(scope="module")
def runner(tmp_path_factory) -> TrialRunner:
    domain = tmp_path_factory.mktemp("unclear") / "kitchen"
    scaffold("kitchen", domain)
    tables = load_model(domain)
    return TrialRunner(tables, scene_spec(tables["DOMAIN"]), mode="kinematic")


def _said(result, kind: str) -> list[str]:
    return [line.text for line in result.lines if line.speaker == "robot" and line.kind == kind]


def _answers(*replies):
    queue = list(replies)
    return lambda question: queue.pop(0) if queue else None


def test_an_unclear_command_is_asked_again_not_guessed(runner):
    # What the recogniser returned (wrongly, and unsure of it) is never acted on.
    spec = TrialSpec(0, "C1", "Pick the bowl", (), None, unclear=True)
    result = runner.run(spec, answer=_answers("Give me the lid"))
    inner, overt = _said(result, "inner"), _said(result, "overt")
    assert inner[0] == "I am not sure I heard it right"
    assert overt[0] == ASK_AGAIN
    assert "I have to give the lid" in inner and "I have to pick the bowl" not in inner
    assert [(a["verb"], a["object"]) for a in result.actions] == [("hand-over", "lid")]
    assert result.success and result.transparent


def test_the_same_words_heard_clearly_are_done_at_once(runner):
    result = runner.run(TrialSpec(0, "C1", "Give me the lid", (), None))
    assert ASK_AGAIN not in _said(result, "overt") and result.success


def test_an_unclear_answer_makes_the_robot_put_its_question_again(runner):
    spec = TrialSpec(0, "C1", "Place the lid at the left of the bowl", (), None)
    result = runner.run(spec, answer=_answers(Heard("Yes", unclear=True), "Yes"))
    overt = _said(result, "overt")
    question = overt[0]
    assert question.endswith("?") and overt[1] == question, overt
    assert result.actions and result.actions[-1]["target"] == "at the left of the bowl"
    assert result.success, result.verdict.reason


def test_no_answer_after_an_unclear_command_ends_without_acting(runner):
    result = runner.run(TrialSpec(0, "C1", "Give me the lid", (), None, unclear=True))
    assert _said(result, "overt") == [ASK_AGAIN]
    assert result.actions == []
    assert result.firings[-1][1] == "DISCREPANCY-UNRESOLVED"
