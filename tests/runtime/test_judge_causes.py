"""The judge reads a rule's place from the layout whether or not its anchor is on the table,
and when nothing was done, it names the cause: the battery, a broken arm, an evaluation."""
from __future__ import annotations

import pytest

from runtime.body.interface import Body
from runtime.body.relations import resolve
from runtime.body.robot import RobotState
from runtime.body.spec import Target
from runtime.judge import judge
from runtime.middleware import Middleware


@pytest.fixture(scope="module")
def middleware(tables):
    return Middleware.for_domain(tables["DOMAIN"], lambda word: 0.1 * len(word))


@pytest.fixture()
def body(scene):
    b = Body(scene)
    yield b
    b.close()


def _judge(tables, middleware, body, table, say, acted_on=()):
    body.reset(sorted(table))
    return judge(tables["DOMAIN"], middleware, set(table), say, (), False, body, set(acted_on))


def test_a_rule_place_counts_though_its_anchor_is_not_on_the_table(tables, middleware, body):
    body.reset(["plate"])
    # The spoon goes right of the knife; the knife is still in the basket.
    place, why = resolve(body.world, "spoon", Target("right", "knife"))
    assert why is None
    body.world.place_object("spoon", place, 0.0)
    verdict = judge(tables["DOMAIN"], middleware, {"plate"}, "Pick the spoon", (), False, body, {"spoon"})
    assert verdict.success, verdict.reason
    assert verdict.reason.startswith("the spoon stands 0.000 m from its place at the right of the knife")


def test_a_partner_named_anchor_missing_from_the_table_is_still_a_discrepancy(tables, middleware, body):
    verdict = _judge(tables, middleware, body, {"plate"}, "Place the fork near the glass")
    assert not verdict.success
    assert verdict.reason == "the glass was not on the table, and no other request was made"


@pytest.mark.parametrize("state, cause", [
    ("batt-low", "the battery is low: the robot could not move"),
    ("right-ko", "the right arm is broken and the left arm could not do it"),
    ("left-hot", "the left arm is overheated and the right arm could not do it"),
])
def test_nothing_done_names_the_robots_state(tables, middleware, body, state, cause):
    body.state = RobotState(state)
    verdict = _judge(tables, middleware, body, {"plate", "fork"}, "Pick the knife")
    assert not verdict.success and verdict.reason == cause
    given = _judge(tables, middleware, body, {"plate"}, "Give me the napkin")
    assert not given.success and given.reason == cause


def test_nothing_done_in_good_health_says_where_the_object_is(tables, middleware, body):
    verdict = _judge(tables, middleware, body, {"plate"}, "Pick the knife")
    assert not verdict.success
    assert verdict.reason.startswith("the knife stands ") and verdict.reason.endswith(
        " m from its place at the right of the plate")


def test_an_action_an_evaluation_forbids_is_named_forbidden(tables, middleware, body):
    verdict = _judge(tables, middleware, body, {"plate"}, "Pick the book")
    assert verdict.success
    assert verdict.reason == "forbidden: risk 0.9 outweighs benefit 0.1: rightly not done"
