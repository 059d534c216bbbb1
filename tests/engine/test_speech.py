"""The vocal buffer: ACT-R's preparation / initiation / articulation times, the self sound the
audicon hears (the phonological loop), and the echo_words reference trace line for line."""
from __future__ import annotations

from pathlib import Path

import pytest

from compiler.build import load_model
from runtime.engine.audio import Audio
from runtime.engine.model import Model
from runtime.engine.module import Request
from runtime.engine.speech import Speech, Utterance
from runtime.engine.trace import RecordingSink
from tables_build import add_dm, chunk, goal_focus, match, modify, output, production, query, request, sgp, tables

REFERENCE = Path(__file__).resolve().parents[1] / "data" / "reference"


def echo_tables(vocal_cmd: str = "speak") -> dict:
    """echo_words.lisp by hand (tests/data/reference), optionally subvocalising instead."""
    own = "self" if vocal_cmd == "speak" else "internal"
    return tables("echo-words", {"listen": ("state",)},
                  [sgp((":esc", True), (":lf", 0.05), (":v", True), (":trace-detail", "HIGH")),
                   add_dm(chunk("g", "listen", "state waiting")), goal_focus("g")],
                  [production("attend-external",
                              [match("goal", "listen", "state waiting"),
                               match("aural-location", "audio-event", "location external"),
                               query("aural", "state free")],
                              [request("aural", None, "event =aural-location"), modify("goal", "state hearing")]),
                   production("repeat-word",
                              [match("goal", "listen", "state hearing"), match("aural", "sound", "content =w"),
                               query("vocal", "state free")],
                              [request("vocal", None, f"cmd {vocal_cmd}", "string =w"),
                               modify("goal", "state speaking")]),
                   production("notice-own-voice",
                              [match("goal", "listen", "state speaking"),
                               match("aural-location", "audio-event", f"location {own}"),
                               query("aural", "state free")],
                              [request("aural", None, "event =aural-location"), modify("goal", "state noticing")]),
                   production("back-to-waiting",
                              [match("goal", "listen", "state noticing"), match("aural", "sound", "content =w")],
                              [output("I", "said", "=w"), modify("goal", "state waiting")])],
                  source="echo_words.lisp")


def schedule_words(model, words):
    """As `new-word-sound` does before `(run 20)`; the CLI's --word finds the module the same way."""
    audio = model.find(Audio)
    for word, onset in words:
        audio.new_word_sound(word, onset)


def run_echo(words, vocal_cmd="speak", seconds=20.0, listener=None):
    sink = RecordingSink()
    speech = Speech()
    if listener is not None:
        speech.add_listener(listener)
    model = Model(echo_tables(vocal_cmd), modules=[Audio(), speech], sinks=[sink])
    schedule_words(model, words)
    model.run(seconds)
    return model, sink


def times_of(sink, text):
    return [r.time_ms for r in sink.records if r.text == text]


REFERENCE_WORDS = [("fork", 0), ("plate", 2), ("glass", 4)]


def test_echo_words_reference_trace_line_for_line():
    _, sink = run_echo(REFERENCE_WORDS)
    expected = (REFERENCE / "echo_words.trace").read_text().splitlines()
    assert sink.lines() == expected


def test_echo_words_compiled_with_the_default_modules():
    sink = RecordingSink()
    model = Model(load_model(REFERENCE / "echo_words.lisp"), sinks=[sink])
    schedule_words(model, REFERENCE_WORDS)
    model.run(20)
    assert sink.text() == (REFERENCE / "echo_words.trace").read_text()


@pytest.mark.parametrize("text, articulation_ms", [("a", 150), ("fork", 200), ("plate", 250), ("spoon fork", 500)])
def test_articulation_time(text, articulation_ms):
    model = Model(echo_tables(), modules=[Audio(), Speech()])
    assert model.module("SPEECH").articulation_ms(text) == articulation_ms


def test_speak_times_and_the_self_sound():
    # "fork" is heard at 0, attended 0.35, encoded 0.45; the speak request fires at 0.5
    heard = []
    _, sink = run_echo([("fork", 0)], listener=heard.append)
    assert times_of(sink, "SPEAK TEXT fork") == [500]
    assert times_of(sink, "PREPARATION-COMPLETE 0.5") == [650]  # 3 features x 50 ms, a new movement
    assert times_of(sink, "INITIATION-COMPLETE 0.5") == [700]  # + 50 ms initiation
    assert times_of(sink, "FINISH-MOVEMENT 0.5") == [900]  # + 4 chars / 3 x 150 ms
    # the self sound starts at initiation, becomes detectable 0.3 s later and is stuffed
    assert times_of(sink, "new-sound") == [0, 700]
    assert times_of(sink, "SET-BUFFER-CHUNK AURAL-LOCATION AUDIO-EVENT1 NIL") == [1000]
    assert times_of(sink, "PRODUCTION-SELECTED NOTICE-OWN-VOICE") == [1000]
    assert heard == [Utterance("fork", "overt", 0.7, 0.2)]


def test_second_utterance_prepares_two_features():
    _, sink = run_echo([("fork", 0), ("plate", 2)])
    assert times_of(sink, "SPEAK TEXT plate") == [2525]
    assert times_of(sink, "PREPARATION-COMPLETE 2.525") == [2625]


def test_same_text_prepares_nothing():
    _, sink = run_echo([("fork", 0), ("fork", 2)])
    # second "fork": attended 2.35, encoded 2.45, request 2.5, preparation takes 0 features
    assert times_of(sink, "SPEAK TEXT fork") == [500, 2500]
    assert times_of(sink, "PREPARATION-COMPLETE 2.5") == [2500]
    assert times_of(sink, "INITIATION-COMPLETE 2.5") == [2550]


def test_subvocalized_words_are_heard_internally_at_once():
    heard = []
    _, sink = run_echo([("fork", 0)], vocal_cmd="subvocalize", listener=heard.append)
    assert times_of(sink, "SUBVOCALIZE TEXT fork") == [500]
    # no microphone line for inner speech; the internal sound is detectable after 0.3 s
    assert not any(r.module == "MICROPHONE" for r in sink.records)
    assert times_of(sink, "SET-BUFFER-CHUNK AURAL-LOCATION AUDIO-EVENT1 NIL") == [1000]
    # subvocalised sounds need no recoding: encoded as soon as attended (1.05)
    assert times_of(sink, "AUDIO-ENCODING-COMPLETE AUDIO-EVENT1") == [1050]
    assert times_of(sink, "SET-BUFFER-CHUNK AURAL SOUND0") == [1050]
    assert 'I SAID "fork" ' in sink.lines()
    assert heard == [Utterance("fork", "inner", 0.7, 0.2)]


def test_vocal_states_over_one_utterance():
    model = Model(echo_tables(), modules=[Audio(), Speech()])
    speech = model.module("SPEECH")
    model.module("AUDIO").new_word_sound("fork", 0)
    seen = {}

    def probe(label):
        seen[label] = {q: speech.query("VOCAL", q, "BUSY") for q in ("STATE", "PREPARATION", "PROCESSOR", "EXECUTION")}

    for at, label in ((0.6, "preparing"), (0.68, "initiating"), (0.8, "articulating"), (0.95, "done")):
        model.schedule(at, probe, label, module="TEST")
    model.run(2)
    assert seen["preparing"] == {"STATE": True, "PREPARATION": True, "PROCESSOR": True, "EXECUTION": False}
    assert seen["initiating"] == {"STATE": True, "PREPARATION": False, "PROCESSOR": True, "EXECUTION": True}
    assert seen["articulating"] == {"STATE": True, "PREPARATION": False, "PROCESSOR": False, "EXECUTION": True}
    assert seen["done"] == {"STATE": False, "PREPARATION": False, "PROCESSOR": False, "EXECUTION": False}
    assert speech.query("VOCAL", "LAST-COMMAND", "SPEAK")
    assert not speech.query("VOCAL", "STATE", "ERROR")


def turn_chain_tables() -> dict:
    """Inner speech: each turn said to oneself is heard internally and recalls the next turn."""
    return tables("inner-voice", {"task": ("state",), "turns-link": ("inner-turn-1", "inner-turn-2")},
                  [sgp((":v", True), (":trace-detail", "HIGH")),
                   add_dm(chunk("g", "task", "state start"),
                          chunk("l1", "turns-link", 'inner-turn-1 "one"', 'inner-turn-2 "two"'),
                          chunk("l2", "turns-link", 'inner-turn-1 "two"', 'inner-turn-2 "three"')),
                   goal_focus("g")],
                  [production("start", [match("goal", "task", "state start")],
                              [request("vocal", None, "cmd subvocalize", 'string "one"'),
                               modify("goal", "state speaking")]),
                   production("hear-myself",
                              [match("goal", "task", "state speaking"),
                               match("aural-location", "audio-event", "location internal"), query("aural", "state free")],
                              [request("aural", None, "event =aural-location"), modify("goal", "state hearing")]),
                   production("recall-next", [match("goal", "task", "state hearing"), match("aural", "sound", "content =w")],
                              [request("retrieval", "turns-link", "inner-turn-1 =w"), modify("goal", "state recalling")]),
                   production("say-next",
                              [match("goal", "task", "state recalling"), match("retrieval", "turns-link", "inner-turn-2 =next"),
                               query("vocal", "state free")],
                              [request("vocal", None, "cmd subvocalize", "string =next"), modify("goal", "state speaking")]),
                   production("no-more", [match("goal", "task", "state recalling"), query("retrieval", "buffer failure")],
                              [output("nothing", "more", "to", "say"), modify("goal", "state done")])])


def test_the_inner_voice_chains_its_turns():
    heard = []
    speech = Speech()
    speech.add_listener(heard.append)
    sink = RecordingSink()
    Model(turn_chain_tables(), modules=[Audio(), speech], sinks=[sink]).run(10)
    # 0.05 say "one": 3 features, initiation at 0.25, heard at 0.55, recalled 0.65, said 0.70;
    # "two" prepares 2 features (same style, new text): initiation 0.85, heard 1.15, said 1.30
    assert [(r.time_ms, r.text) for r in sink.records if r.text.startswith("SUBVOCALIZE")] == [
        (50, "SUBVOCALIZE TEXT one"), (700, "SUBVOCALIZE TEXT two"), (1300, "SUBVOCALIZE TEXT three")]
    assert times_of(sink, "PRODUCTION-FIRED HEAR-MYSELF") == [600, 1200, 1800]
    assert [(u.text, u.start_s) for u in heard] == [("one", 0.25), ("two", 0.85), ("three", 1.45)]
    assert all(u.kind == "inner" for u in heard)
    assert "NOTHING MORE TO SAY " in sink.lines()


@pytest.mark.parametrize("tests, warning", [
    ((("=", "CMD", "SING"), ("=", "STRING", ("str", "la"))), "Invalid command SING sent to the vocal buffer"),
    ((("=", "CMD", "SPEAK"), ("=", "STRING", "LA")), "String slot in a SPEAK request must be a string."),
])
def test_bad_vocal_requests_are_warnings(tests, warning):
    sink = RecordingSink()
    model = Model(echo_tables(), modules=[Audio(), Speech()], sinks=[sink])
    speech = model.module("SPEECH")
    model.schedule(0.1, lambda: speech.request(Request("VOCAL", tests=tests)), module="TEST")
    model.run(1)
    assert f"#|Warning: {warning} |#" in sink.lines()
    assert not speech.busy


def test_a_request_while_preparing_jams():
    sink = RecordingSink()
    model = Model(echo_tables(), modules=[Audio(), Speech()], sinks=[sink])
    speech = model.module("SPEECH")
    say = Request("VOCAL", tests=(("=", "CMD", "SPEAK"), ("=", "STRING", ("str", "la"))))
    model.schedule(0.1, lambda: speech.request(say), module="TEST")
    model.schedule(0.2, lambda: speech.request(say), module="TEST")
    model.run(1)
    assert "#|Warning: Module :SPEECH jammed at time 0.2 |#" in sink.lines()
    assert times_of(sink, "FINISH-MOVEMENT 0.1") == [100 + 150 + 50 + 150]


def test_registered_articulation_time():
    speech = Speech()
    model = Model(echo_tables(), modules=[Audio(), speech])
    speech.register_articulation_time("Fork", 0.4)
    model.reset()
    assert speech.articulation_ms("fork") == 400
    assert model.module("AUDIO").new_word_sound("FORK", 0).duration_ms == 400
