"""Buffers and productions: copies, strict harvesting, requests, utilities, learning, errors."""
from __future__ import annotations

import math

import pytest

from runtime.engine.model import Model, ModelError
from runtime.engine.module import BufferSpec, Module
from runtime.engine.procedural import ProductionError
from runtime.engine.trace import RecordingSink
from tables_build import (add_dm, chunk, clear, goal_focus, match, modify, output, production, query, request, sgp,
                          stop, tables)


def run(t: dict, seconds: float = 5.0, seed: int = 0) -> tuple[Model, RecordingSink]:
    sink = RecordingSink()
    model = Model(t, sinks=[sink], seed=seed)
    model.run(seconds)
    return model, sink


def lines(sink: RecordingSink, *needles: str) -> list[str]:
    return [r.line() for r in sink.records if any(n in r.text for n in needles)]


def fired(sink: RecordingSink) -> list[str]:
    return [r.text.split()[-1] for r in sink.records if r.text.startswith("PRODUCTION-FIRED")]


def one_step(lhs, rhs, *commands, detail="HIGH", types=None, more=()) -> dict:
    return tables("t", types or {"task": ("state", "x", "y")}, [
        sgp((":trace-detail", detail)), add_dm(chunk("g", "task", "state a", "x 1"), chunk("f", "task", "state z")),
        goal_focus("g"), *commands], [production("p", lhs, rhs, loc=7), *more])


def test_a_buffer_holds_a_copy_so_modifying_it_leaves_memory_alone():
    m, _ = run(one_step([match("goal", "task", "state a")], [modify("goal", "state b")]))
    assert m.declarative.get("G").slots["STATE"] == "A"
    held = m.buffers.chunk("GOAL")
    assert held.name == "G-0" and held.slots["STATE"] == "B"


def test_strict_harvesting_clears_tested_untouched_buffers_into_memory():
    # :do-not-harvest nil empties the list the goal module starts it with
    m, sink = run(one_step([match("goal", "task", "state a")], [output("done")], sgp((":do-not-harvest", None))))
    assert m.buffers.chunk("GOAL") is None
    assert lines(sink, "CLEAR-BUFFER") == ["     0.050   PROCEDURAL             CLEAR-BUFFER GOAL"]
    # unmodified, the copy merged back into G: one more reference
    assert m.declarative.get("G").n_refs == 2
    assert m.chunks.get("G-0") is m.declarative.get("G")


def test_do_not_harvest_keeps_the_buffer():
    m, sink = run(one_step([match("goal", "task", "state a")], [output("done")], sgp((":do-not-harvest", "GOAL"))))
    assert m.buffers.chunk("GOAL") is not None and lines(sink, "CLEAR-BUFFER") == []


def test_the_goal_is_not_harvested_by_default_and_do_not_harvest_adds_to_the_list():
    # ACT-R 7.27's goal module puts the goal in :do-not-harvest at reset; sgp adds to that list
    m, sink = run(one_step([match("goal", "task", "state a")], [output("done")], sgp((":do-not-harvest", "IMAGINAL"))))
    assert m.params[":DO-NOT-HARVEST"] == ("list", ("GOAL", "IMAGINAL"))
    assert m.buffers.chunk("GOAL") is not None and lines(sink, "CLEAR-BUFFER") == []


def test_a_modified_chunk_becomes_a_new_memory_chunk_when_cleared():
    m, _ = run(one_step([match("goal", "task", "state a")], [modify("goal", "state c"), clear("goal")]))
    new = m.chunks.get("G-0")
    assert new.in_dm and new.slots["STATE"] == "C" and new is not m.declarative.get("G")


def test_a_request_clears_the_buffer_after_the_request_and_goal_sets_a_new_chunk():
    t = one_step([match("goal", "task", "state a", "x =x")], [request("goal", "task", "state b", "y =x")])
    m, sink = run(t)
    assert lines(sink, "GOAL") == [
        "     0.000   GOAL                   SET-BUFFER-CHUNK GOAL G NIL",
        "     0.000   PROCEDURAL             BUFFER-READ-ACTION GOAL",
        "     0.050   PROCEDURAL             MODULE-REQUEST GOAL",
        "     0.050   PROCEDURAL             CLEAR-BUFFER GOAL",
        "     0.050   GOAL                   SET-BUFFER-CHUNK-FROM-SPEC GOAL "]
    assert m.buffers.chunk("GOAL").name == "CHUNK0" and m.buffers.chunk("GOAL").slots == {"STATE": "B", "Y": 1}


def test_imaginal_takes_200_ms_and_is_busy_meanwhile():
    t = one_step([match("goal", "task", "state a")],
                 [modify("goal", "state b"), request("imaginal", "task", "x 5")],
                 more=[production("wait", [match("goal", "task", "state b"), query("imaginal", "state busy")],
                                  [modify("goal", "state c")]),
                       production("done", [match("goal", "task", "state c"), match("imaginal", "task", "x 5")],
                                  [modify("goal", "state d")])])
    m, sink = run(t)
    assert fired(sink) == ["P", "WAIT", "DONE"]
    assert lines(sink, "IMAGINAL") == [
        # ACT-R 7.27 queries the state of a buffer a production requests to (safe querying)
        "     0.000   PROCEDURAL             QUERY-BUFFER-ACTION IMAGINAL",
        "     0.050   PROCEDURAL             MODULE-REQUEST IMAGINAL",
        "     0.050   PROCEDURAL             CLEAR-BUFFER IMAGINAL",
        "     0.050   PROCEDURAL             QUERY-BUFFER-ACTION IMAGINAL",
        "     0.250   IMAGINAL               SET-BUFFER-CHUNK-FROM-SPEC IMAGINAL ",
        "     0.250   PROCEDURAL             BUFFER-READ-ACTION IMAGINAL",
        "     0.300   PROCEDURAL             CLEAR-BUFFER IMAGINAL"]
    assert [r.time_ms for r in sink.records if r.text == "PRODUCTION-FIRED DONE"] == [300]


def test_negation_and_comparisons():
    t = one_step([match("goal", "task", "- state b", "< x 2", ">= x 1", "- y nil")], [modify("goal", "state b")])
    _, sink = run(t)
    assert fired(sink) == []
    t = one_step([match("goal", "task", "- state b", "< x 2", ">= x 1", "y nil")], [modify("goal", "state b")])
    _, sink = run(t)
    assert fired(sink) == ["P"]


def test_higher_utility_wins_and_ties_go_to_the_last_production_tested():
    def model(u_second):
        return one_step([match("goal", "task", "state a")], [modify("goal", "state b")],
                        ("spp", (("Q", ((":U", u_second),)),), (0, 1)),
                        more=[production("q", [match("goal", "task", "state a")], [modify("goal", "state c")])])
    assert fired(run(model(0.0))[1]) == ["Q"]
    assert fired(run(model(1.0))[1]) == ["Q"]
    assert fired(run(model(-1.0))[1]) == ["P"]


def test_utility_noise_is_seeded_and_varies_with_the_seed():
    def choices(seed):
        t = one_step([match("goal", "task", "state a")], [modify("goal", "state a")],
                     sgp((":esc", True), (":egs", 1.0)),
                     more=[production("q", [match("goal", "task", "state a")], [modify("goal", "state a")])])
        return fired(run(t, 2.0, seed)[1])
    assert choices(5) == choices(5)
    assert any(choices(s) != choices(5) for s in range(4))
    assert set(choices(5)) == {"P", "Q"}


def test_utility_learning_with_a_reward():
    t = one_step([match("goal", "task", "state a")], [modify("goal", "state b")],
                 sgp((":esc", True), (":ul", True)), ("spp", (("R", ((":REWARD", 10),)),), (0, 1)),
                 more=[production("r", [match("goal", "task", "state b")], [modify("goal", "state c")])])
    m, _ = run(t)
    # both fired before the reward at 0.100: P selected at 0.000, R at 0.050; alpha 0.2, U0 = 0
    assert m.procedural.production("P").utility == pytest.approx(0.2 * (10 - 0.1))
    assert m.procedural.production("R").utility == pytest.approx(0.2 * (10 - 0.05))


def test_stop_ends_the_run():
    t = one_step([match("goal", "task", "state a")], [modify("goal", "state a"), stop()])
    m, sink = run(t)
    assert fired(sink) == ["P"]
    assert [r.line() for r in sink.records[-2:]] == [
        "     0.050   PROCEDURAL             MOD-BUFFER-CHUNK GOAL",
        "     0.050   ------                 BREAK-EVENT Stopped by !stop!"]
    assert m.time == pytest.approx(0.05)


def test_lhs_eval_and_bind_and_rhs_bind():
    t = one_step([match("goal", "task", "state a", "x =x"),
                  {"kind": "bind", "var": "Y", "expr": ("list", ("+", ("var", "X"), 1)), "loc": (0, 3)},
                  {"kind": "eval", "expr": ("list", (">", ("var", "Y"), 1)), "loc": (0, 4)}],
                 [{"kind": "bind", "var": "Z", "expr": ("list", ("*", ("var", "Y"), 10)), "loc": (0, 5)},
                  modify("goal", "x =z", "state done")])
    m, _ = run(t)
    assert m.buffers.chunk("GOAL").slots["X"] == 20


def test_runtime_errors_name_the_dsl_line():
    t = one_step([match("goal", "task", "state a")], [modify("goal", "x =unbound")])
    with pytest.raises(ProductionError, match=r"^test\.lisp:7: production P: variable =unbound is not bound"):
        run(t)


def test_queries_of_buffers_and_states():
    t = one_step([match("goal", "task", "state a"), query("retrieval", "buffer empty", "state free"),
                  query("imaginal", "- state busy")], [modify("goal", "state b")])
    _, sink = run(t)
    assert fired(sink) == ["P"]
    assert lines(sink, "QUERY-BUFFER-ACTION") == ["     0.000   PROCEDURAL             QUERY-BUFFER-ACTION RETRIEVAL",
                                                  "     0.000   PROCEDURAL             QUERY-BUFFER-ACTION IMAGINAL"]


def test_recently_retrieved_finsts():
    t = tables("t", {}, [sgp((":esc", True)), add_dm(chunk("a", None, "k 1"), chunk("b", None, "k 1"),
                                                     chunk("g", None, "state go")), goal_focus("g")], [
        production("first", [match("goal", None, "state go")],
                   [modify("goal", "state next"), request("retrieval", None, "k 1")]),
        production("second", [match("goal", None, "state next"), match("retrieval", None, "k 1")],
                   [modify("goal", "state done"), request("retrieval", None, "k 1", ":recently-retrieved nil")]),
    ])
    m, sink = run(t)
    assert lines(sink, "RETRIEVED-CHUNK") == ["     1.050   DECLARATIVE            RETRIEVED-CHUNK A",
                                              "     2.100   DECLARATIVE            RETRIEVED-CHUNK B"]


def test_unknown_parameter_is_named():
    with pytest.raises(ModelError, match=r"test\.lisp:1: sgp: unknown parameter :NO-SUCH-PARAM"):
        Model(one_step([match("goal", "task", "state a")], [], sgp((":no-such-param", 1))))
    with pytest.raises(ModelError, match=r"parameter :LF must be a non-negative number, not X"):
        Model(one_step([match("goal", "task", "state a")], [], sgp((":lf", "X"))))


def test_same_seed_same_trace_byte_for_byte():
    t = tables("noisy", {}, [sgp((":esc", True), (":ans", 0.5), (":rt", -5)),
                             add_dm(*[chunk(f"c{i}", None, "k 1", f"v {i}") for i in range(10)],
                                    chunk("g", None, "n 0")), goal_focus("g")], [
        production("ask", [match("goal", None, "n =n"), query("retrieval", "state free", "buffer empty")],
                   [modify("goal", "n =n"), request("retrieval", None, "k 1")]),
        production("got", [match("goal", None, "n =n"), match("retrieval", None, "v =v")],
                   [output("=v"), modify("goal", "n =v")])])
    a = run(t, 5.0, seed=11)[1].text()
    assert a == run(t, 5.0, seed=11)[1].text()
    assert a != run(t, 5.0, seed=12)[1].text()
    assert len({line for line in a.splitlines() if not line.startswith(" ")}) > 1


def test_reset_replays_the_commands_and_reseeds():
    t = one_step([match("goal", "task", "state a")], [modify("goal", "state b")])
    m, sink = run(t)
    first = sink.text()
    m.reset()
    m.run(5.0)
    assert sink.text() == first * 2
    assert math.isclose(m.time, 0.05)


def test_candidates_filed_under_different_buffers_keep_source_order():
    t = tables("t", {}, [add_dm(chunk("g", None, "state a", "x 1"), chunk("i", None, "state b")), goal_focus("g")], [
        production("by-imaginal", [match("goal", None, "x =x"), match("imaginal", None, "state b")],
                   [modify("goal", "state c")]),
        production("by-goal", [match("goal", None, "state a")], [modify("goal", "state d")]),
        production("unkeyed", [match("goal", None, "x =x")], [modify("goal", "state e")]),
    ])
    m = Model(t)
    m.buffers.set_chunk("IMAGINAL", m.chunks.get("I"))
    m.buffers.set_chunk("GOAL", m.chunks.get("G"))
    assert [p.name for p in m.procedural.candidates()] == ["BY-IMAGINAL", "BY-GOAL", "UNKEYED"]
    m.buffers.clear("IMAGINAL")
    assert [p.name for p in m.procedural.candidates()] == ["BY-GOAL", "UNKEYED"]


def test_rhs_bindings_come_before_buffer_actions_whatever_the_order():
    t = one_step([match("goal", "task", "state a", "x =x")],
                 [modify("goal", "x =y", "state b"),
                  {"kind": "bind", "var": "Y", "expr": ("list", ("+", ("var", "X"), 41)), "loc": (0, 5)}])
    m, _ = run(t)
    assert m.buffers.chunk("GOAL").slots["X"] == 42


def test_an_empty_modification_only_keeps_the_buffer():
    t = one_step([match("goal", "task", "state a"), match("retrieval", None, "state a")],
                 [modify("goal"), modify("retrieval", "state b")])
    model = Model(t)
    model.buffers.set_chunk("RETRIEVAL", model.chunks.get("G"))
    sink = RecordingSink()
    model.add_sink(sink)
    model.run(1)
    assert lines(sink, "MOD-BUFFER-CHUNK", "CLEAR-BUFFER") == [
        "     0.050   PROCEDURAL             MOD-BUFFER-CHUNK RETRIEVAL"]
    assert model.buffers.chunk("GOAL") is not None


def test_a_negated_request_parameter_is_its_opposite():
    seen = []

    class Recorder(Module):
        name = "REC"
        buffers = (BufferSpec("REC"),)

        def request(self, request):
            seen.append(request.params)

    t = one_step([match("goal", "task", "state a")],
                 [modify("goal", "state b"), request("rec", None, "- :recently-retrieved nil", "- :other t")])
    Model(t, modules=[Recorder()]).run(1)
    assert seen == [{":RECENTLY-RETRIEVED": True, ":OTHER": None}]


def test_fixed_utility_is_not_learned():
    t = one_step([match("goal", "task", "state a")], [modify("goal", "state b")],
                 sgp((":esc", True), (":ul", True)),
                 ("spp", (("P", ((":FIXED-UTILITY", True), (":U", 3))), ("R", ((":REWARD", 10),))), (0, 1)),
                 more=[production("r", [match("goal", "task", "state b")], [modify("goal", "state c")])])
    m, _ = run(t)
    assert m.procedural.production("P").utility == 3.0
    assert m.procedural.production("R").utility == pytest.approx(0.2 * (10 - 0.05))


def test_a_goal_request_starts_from_the_chunk_types_defaults():
    # the condition names no type: `isa task` would test the default x 0 too, which g (x 1) fails
    t = one_step([match("goal", None, "state a")], [request("goal", "task", "x 5")])
    t["CHUNK_TYPES"]["TASK"]["defaults"] = (("STATE", "FRESH"), ("X", 0))
    m, _ = run(t)
    assert m.buffers.chunk("GOAL").slots == {"STATE": "FRESH", "X": 5}


def test_recently_retrieved_and_error_queries():
    t = tables("t", {}, [sgp((":esc", True)), add_dm(chunk("a", None, "k 1"), chunk("g", None, "state go")),
                         goal_focus("g")], [
        production("ask", [match("goal", None, "state go")],
                   [modify("goal", "state got"), request("retrieval", None, "k 1")]),
        production("marked", [match("goal", None, "state got"), query("retrieval", "recently-retrieved t")],
                   [modify("goal", "state fail"), request("retrieval", None, "k 2")]),
        production("failed", [match("goal", None, "state fail"), query("retrieval", "error t")],
                   [modify("goal", "state done")]),
    ])
    _, sink = run(t)
    assert fired(sink) == ["ASK", "MARKED", "FAILED"]
