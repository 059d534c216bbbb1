"""The motor module as the caller of a body: requests reach the port, the module is busy for the
time the body reports, and the result or failure chunk comes back into the motor buffer."""
from __future__ import annotations

from dataclasses import dataclass, field

import pytest

from runtime.engine.model import Model
from runtime.engine.motor import Motor
from runtime.engine.procedural import ProductionError
from runtime.engine.trace import RecordingSink
from tables_build import (add_dm, chunk, goal_focus, match, modify, output, production, query, request, sgp,
                          tables)


@dataclass
class FakeBody:
    """Answers every action with a fixed outcome and remembers what it was asked."""

    duration_s: float = 1.25
    executed: bool = True
    reason: str | None = None
    arm: str | None = "right"
    asked: list[dict] = field(default_factory=list)

    def execute(self, action: dict) -> dict:
        self.asked.append(action)
        return {"duration_s": self.duration_s, "executed": self.executed, "reason": self.reason, "arm": self.arm,
                "planning_ms": 12.0}


class BrokenBody:
    def execute(self, action: dict) -> dict:
        raise RuntimeError("joint limits unknown")


def act_tables(extra_request: bool = False) -> dict:
    act = request("motor", "action", "verb pick-place", "object =obj", "arm right", "relation on", "anchor =where")
    # ACT-R 7.27 would hold AGAIN's request back while the module is busy (an implicit
    # ?motor> state free) unless the motor buffer is on :do-not-query, as it is here
    return tables("act", {"task": ("state", "obj", "where")},
                  [sgp((":v", True), (":trace-detail", "HIGH"), *([(":do-not-query", "MOTOR")] if extra_request else [])),
                   add_dm(chunk("g", "task", "state start", "obj cup", 'where "saucer"')), goal_focus("g")],
                  [production("move", [match("goal", "task", "state start", "obj =obj", "where =where"),
                                       query("motor", "state free")],
                              [act, modify("goal", "state moving")]),
                   *([production("again", [match("goal", "task", "state moving", "obj =obj", "where =where")],
                                 [act, modify("goal", "state waiting")])] if extra_request else []),
                   production("moved", [match("goal", "task", "state moving"),
                                        match("motor", "motor-result", "status success", "arm =arm")],
                              [output("moved", "with", "=arm"), modify("goal", "state done")]),
                   production("not-moved", [match("goal", "task", "state moving"),
                                            match("motor", "motor-result", "status failure", "reason =why"),
                                            query("motor", "state error")],
                              [output("failed", "=why"), modify("goal", "state done")])])


def run(body, extra_request: bool = False):
    sink = RecordingSink()
    model = Model(act_tables(extra_request), modules=[Motor(body)], sinks=[sink])
    model.run(10)
    return model, sink


def motor_lines(sink):
    return [(r.time_ms, r.text) for r in sink.records if r.module == "MOTOR"]


def test_a_successful_action():
    body = FakeBody()
    model, sink = run(body)
    assert body.asked == [{"isa": "action", "verb": "pick-place", "object": "cup", "arm": "right", "relation": "on",
                           "anchor": "saucer", "t": 0.05}]
    assert motor_lines(sink) == [(50, "EXECUTE PICK-PLACE"), (1300, "ACTION-COMPLETE PICK-PLACE"),
                                 (1300, "SET-BUFFER-CHUNK MOTOR ACTION-RESULT0")]
    assert "MOVED WITH RIGHT " in sink.lines()
    assert [r.time_ms for r in sink.records if r.text == "PRODUCTION-FIRED MOVED"] == [1350]
    record = model.module("MOTOR").actions[0]
    assert (record.t, record.result["planning_ms"]) == (0.05, 12.0)


def test_the_result_repeats_the_request():
    model, _ = run(FakeBody(arm=None))
    result = model.declarative.get("ACTION-RESULT0-0") or model.chunks.get("ACTION-RESULT0")
    assert result.type == "MOTOR-RESULT"
    assert {k: result.get(k) for k in ("VERB", "OBJECT", "ANCHOR", "STATUS", "REASON", "ARM")} == {
        "VERB": "PICK-PLACE", "OBJECT": "CUP", "ANCHOR": ("str", "saucer"), "STATUS": "SUCCESS", "REASON": None,
        "ARM": "RIGHT"}


def test_busy_for_the_reported_duration():
    model = Model(act_tables(), modules=[Motor(FakeBody(duration_s=0.5))])
    motor = model.module("MOTOR")
    seen = []
    for t in (0.04, 0.06, 0.54, 0.56):
        model.schedule(t, lambda: seen.append(motor.query("MOTOR", "STATE", "BUSY")), module="TEST")
    model.run(2)
    assert seen == [False, True, True, False]
    assert motor.query("MOTOR", "ARM", "RIGHT")


def test_a_refused_action_comes_back_as_failure():
    _, sink = run(FakeBody(duration_s=0.0, executed=False, reason="the right arm is broken", arm=None))
    assert motor_lines(sink)[1] == (50, "ACTION-FAILED PICK-PLACE")
    assert 'FAILED "the right arm is broken" ' in sink.lines()


def test_a_broken_body_is_a_failed_action():
    model, sink = run(BrokenBody())
    assert 'FAILED "the body failed: joint limits unknown" ' in sink.lines()
    assert model.module("MOTOR").actions[0].result["executed"] is False


def test_a_request_while_busy_is_ignored():
    body = FakeBody()
    _, sink = run(body, extra_request=True)
    assert len(body.asked) == 1
    assert any("while an action is under way" in line for line in sink.lines())


def test_a_second_request_waits_for_the_module_to_be_free():
    # without :do-not-query, ACT-R's safe querying: AGAIN matches only once the motor is free
    body = FakeBody(duration_s=0.5)
    model = Model(act_tables(extra_request=True), modules=[Motor(body)], sgp=[(":do-not-query", None)])
    sink = RecordingSink()
    model.add_sink(sink)
    model.run(10)
    assert not any("while an action is under way" in line for line in sink.lines())
    # AGAIN cannot match while the action runs; once it is over MOVED is chosen (tested last)
    assert [line.split()[-1] for line in sink.lines() if "PRODUCTION-FIRED" in line] == ["MOVE", "MOVED"]
    assert len(body.asked) == 1


def test_no_body_connected():
    with pytest.raises(ProductionError, match="no body is connected"):
        run(None)


def test_symbolic_answers_of_the_body_enter_the_chunk():
    @dataclass
    class OverheatedBody(FakeBody):
        def execute(self, action: dict) -> dict:
            return {**super().execute(action), "executed": False, "cause": "arm-hot", "reason": "too hot"}

    model, _ = run(OverheatedBody())
    result = model.chunks.get("ACTION-RESULT0")
    assert (result.get("STATUS"), result.get("CAUSE"), result.get("REASON")) == ("FAILURE", "ARM-HOT", ("str", "too hot"))
