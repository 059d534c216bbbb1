"""ACT-R's chunk-slot-equal: strings without regard to case, numbers by value, T apart from 1."""
from __future__ import annotations

import pytest

from runtime.engine.slot_equality import slot_equal, slot_key
from tables_build import add_dm, chunk, goal_focus, match, modify, production, request, sgp, tables
from runtime.engine.model import Model
from runtime.engine.trace import RecordingSink


@pytest.mark.parametrize(
    "a, b, equal",
    [
        (("str", "bring"), ("str", "BRING"), True),
        (("str", "bring"), ("str", "brings"), False),
        (1, 1.0, True),
        (2, 2.5, False),
        (True, 1, False),
        (True, True, True),
        (None, None, True),
        ("BRING", ("str", "BRING"), False),  # a symbol is no string
        (("list", (("str", "A"), 1)), ("list", (("str", "a"), 1.0)), True),
        (("char", "a"), ("char", "A"), True),
    ],
)
def test_slot_equal(a, b, equal):
    assert slot_equal(a, b) is equal
    assert (slot_key(a) == slot_key(b)) is equal


def _model(detail="LOW"):
    t = tables("t", {"task": ("state", "word", "n"), "meaning": ("word", "level")}, [
        sgp((":trace-detail", detail)),
        add_dm(chunk("g", "task", "state a", 'word "BRING"', "n 2"),
               chunk("m", "meaning", 'word "bring"', "level 2.0")),
        goal_focus("g")], [
        production("ask", [match("goal", "task", "state a", "word =w", "n =n")],
                   [modify("goal", "state b"), request("retrieval", "meaning", "word =w", "level =n")]),
        production("found", [match("goal", "task", "state b", 'word "bring"', "n 2.0"),
                             match("retrieval", "meaning", "level 2")],
                   [modify("goal", "state c")])])
    sink = RecordingSink()
    model = Model(t, sinks=[sink])
    model.run(1)
    return model, sink


def test_retrieval_and_conditions_use_it():
    model, sink = _model()
    fired = [r.text for r in sink.records if r.text.startswith("PRODUCTION-FIRED")]
    assert fired == ["PRODUCTION-FIRED ASK", "PRODUCTION-FIRED FOUND"]
    assert model.buffers.chunk("GOAL").slots["STATE"] == "C"
