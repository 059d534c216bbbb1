"""A module written on the base class, the registry, trace levels and sinks."""
from __future__ import annotations

import io
import json

import pytest

from runtime.engine import module as module_api
from runtime.engine.model import Model, ModelError
from runtime.engine.module import BufferSpec, Module, ModuleError, Request, register_module
from runtime.engine.params import Parameter, non_negative
from runtime.engine.procedural import ProductionError
from runtime.engine.trace import ActrTextSink, JsonLinesSink, RecordingSink
from tables_build import add_dm, chunk, goal_focus, match, modify, production, query, request, sgp, tables
from tables_tutorial import count


class Echo(Module):
    """Answers `+echo> word X` with a chunk holding X after :echo-delay."""

    name = "ECHO"
    buffers = (BufferSpec("ECHO", ":ECHO-ACTIVATION"),)
    parameters = (Parameter(":ECHO-DELAY", 0.1, non_negative), Parameter(":ECHO-ACTIVATION", 0.0))

    def __init__(self) -> None:
        super().__init__()
        self.requests: list[Request] = []

    def request(self, request: Request) -> None:
        self.requests.append(request)
        self.busy = True
        reply = self.create_chunk("REPLY", {"WORD": request.get("WORD")})
        self.schedule(self.param(":ECHO-DELAY"), self._done, reply, details=f"ECHOED {request.get('WORD')}")

    def _done(self, reply) -> None:
        self.busy = False
        self.set_buffer_chunk("ECHO", reply)

    def query(self, buffer: str, query: str, value) -> bool:
        if query == "LOUD":
            return value is True
        return super().query(buffer, query, value)


def echo_tables() -> dict:
    return tables("e", {"task": ("state",), "reply": ("word",)},
                  [sgp((":trace-detail", "HIGH"), (":echo-delay", 0.25)),
                   add_dm(chunk("g", "task", "state go")), goal_focus("g")],
                  [production("ask", [match("goal", "task", "state go"), query("echo", "state free", "loud t")],
                              [modify("goal", "state wait"), request("echo", None, "word hello")]),
                   production("heard", [match("goal", "task", "state wait"), match("echo", "reply", "word =w")],
                              [modify("goal", "state =w")])])


def test_a_module_on_the_base_class_takes_requests_queries_and_parameters():
    sink = RecordingSink()
    echo = Echo()
    m = Model(echo_tables(), modules=[echo], sinks=[sink])
    m.run(2)
    assert echo.requests == [Request("ECHO", None, (("=", "WORD", "HELLO"),), {}, production="ASK")]
    assert [(r.time_ms, r.module, r.text) for r in sink.records if r.module == "ECHO"] == [
        (300, "ECHO", "ECHOED HELLO"), (300, "ECHO", "SET-BUFFER-CHUNK ECHO REPLY0")]
    assert m.buffers.chunk("GOAL").slots["STATE"] == "HELLO"


def test_the_base_answers_state_and_refuses_unknown_queries_and_requests():
    m = Model(echo_tables(), modules=[Echo()])
    assert m.buffers.query("ECHO", "STATE", "FREE") is True
    with pytest.raises(ModuleError, match="no query COLOUR"):
        m.buffers.query("ECHO", "COLOUR", "RED")
    with pytest.raises(ModuleError, match="takes no requests"):
        Module.request(m.module("ECHO"), Request("ECHO"))


def test_registered_modules_join_every_model(monkeypatch):
    monkeypatch.setattr(module_api, "_REGISTRY", {})
    register_module(Echo)
    m = Model(echo_tables())
    assert isinstance(m.module("ECHO"), Echo) and m.find(Echo) is m.module("ECHO")
    with pytest.raises(ModelError, match="no module named NOPE"):
        m.module("NOPE")


def test_without_the_module_its_parameter_and_buffer_are_unknown():
    with pytest.raises(ModelError, match="unknown parameter :ECHO-DELAY"):
        Model(tables("e", {}, [sgp((":echo-delay", 0.25))], []), modules=[])
    with pytest.raises(ProductionError, match="test.lisp:1: no module provides the buffer ECHO"):
        Model(echo_tables(), modules=[])


def test_external_events_are_scheduled_at_absolute_times():
    sink = RecordingSink()
    m = Model(echo_tables(), modules=[Echo()], sinks=[sink])
    m.schedule(1.5, m.output, "a knock", module="WORLD", details="KNOCK")
    m.run(3)
    assert [r.line() for r in sink.records if "KNOCK" in r.text or r.module is None] == [
        "     1.500   WORLD                  KNOCK", "a knock"]


def _lines_at(detail: str) -> list[str]:
    sink = RecordingSink()
    Model(count(trace_detail=detail), sinks=[sink]).run(1)
    return [r.text.split()[0] for r in sink.records if r.module]


def test_trace_detail_levels():
    high, medium, low = _lines_at("HIGH"), _lines_at("MEDIUM"), _lines_at("LOW")
    assert {"PRODUCTION-SELECTED", "BUFFER-READ-ACTION", "MOD-BUFFER-CHUNK", "MODULE-REQUEST"} <= set(high)
    assert set(medium) == {"SET-BUFFER-CHUNK", "CONFLICT-RESOLUTION", "PRODUCTION-FIRED", "CLEAR-BUFFER",
                           "start-retrieval", "RETRIEVED-CHUNK", "Stopped"}
    assert set(low) == {"SET-BUFFER-CHUNK", "PRODUCTION-FIRED", "Stopped"}


def test_v_nil_silences_everything():
    sink = RecordingSink()
    t = count()
    t = {**t, "COMMANDS": t["COMMANDS"] + (sgp((":v", None)),)}
    Model(t, sinks=[sink]).run(1)
    assert sink.records == []


def test_text_and_json_sinks_carry_the_same_lines():
    text, js = io.StringIO(), io.StringIO()
    Model(count(), sinks=[ActrTextSink(text), JsonLinesSink(js)]).run(1)
    records = [json.loads(line) for line in js.getvalue().splitlines()]
    assert len(records) == len(text.getvalue().splitlines())
    assert records[0] == {"t": 0.0, "module": "GOAL", "event": "SET-BUFFER-CHUNK GOAL FIRST-GOAL NIL"}
    assert {"t": 0.15, "output": "2 "} in records


def test_lhst_and_rhst_hide_the_condition_and_action_lines():
    sink = RecordingSink()
    t = count()
    t = {**t, "COMMANDS": t["COMMANDS"] + (sgp((":lhst", None), (":rhst", None)),)}
    Model(t, sinks=[sink]).run(1)
    kinds = {r.text.split()[0] for r in sink.records if r.module}
    assert kinds == {"SET-BUFFER-CHUNK", "CONFLICT-RESOLUTION", "PRODUCTION-SELECTED", "PRODUCTION-FIRED",
                     "start-retrieval", "RETRIEVED-CHUNK", "Stopped"}
