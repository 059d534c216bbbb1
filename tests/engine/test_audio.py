"""The audicon and the aural buffers: words scheduled at onsets are detected, found, attended
and recoded at ACT-R 7.27's times; sounds decay; failures set the error states."""
from __future__ import annotations

import pytest

from runtime.engine.audio import Audio, word_recode_ms
from runtime.engine.model import Model
from runtime.engine.module import Request
from runtime.engine.speech import Speech
from runtime.engine.trace import RecordingSink
from tables_build import sgp, tables


def bare_model(*params):
    """A model without productions: the tests act as the procedural module would."""
    sink = RecordingSink()
    commands = [sgp((":v", True), (":trace-detail", "HIGH"), *params)]
    model = Model(tables("hearing", {}, commands, []), modules=[Audio(), Speech()], sinks=[sink])
    return model, model.module("AUDIO"), sink


def at(model, seconds, action, *args):
    model.schedule(seconds, action, *args, module="TEST")


def lines_at(sink, module="AUDIO"):
    return [(r.time_ms, r.text) for r in sink.records if r.module == module]


@pytest.mark.parametrize("duration_ms, recode_ms", [(150, 75), (200, 100), (250, 125), (300, 150), (350, 200),
                                                    (600, 450)])
def test_word_recode_time(duration_ms, recode_ms):
    assert word_recode_ms(duration_ms) == recode_ms


def test_a_word_is_stuffed_when_detectable():
    model, audio, sink = bare_model()
    evt = audio.new_word_sound("spoon", 1.0)
    assert (evt.onset_ms, evt.duration_ms, evt.detect_ms, evt.recode_ms) == (1000, 250, 1300, 125)
    model.run(5)
    assert lines_at(sink) == [(1000, "new-sound"), (1300, "SET-BUFFER-CHUNK AURAL-LOCATION AUDIO-EVENT0 NIL")]
    held = model.buffers.chunk("AURAL-LOCATION")
    assert held.name == "AUDIO-EVENT0-0"
    assert (held.type, held.get("KIND"), held.get("LOCATION"), held.get("ONSET")) == ("AUDIO-EVENT", "WORD", "EXTERNAL", 1000)
    # the word ended before it was detected, so offset and duration are known
    assert (held.get("OFFSET"), held.get("DURATION")) == (1250, 0.25)
    assert model.buffers.query("AURAL-LOCATION", "BUFFER", "UNREQUESTED")
    assert audio.query("AURAL-LOCATION", "ATTENDED", None)


def test_attending_recodes_the_content():
    model, audio, sink = bare_model()
    audio.new_word_sound("cup", 0)

    def attend():
        audio.request(Request("AURAL", tests=(("=", "EVENT", model.buffers.chunk("AURAL-LOCATION").name),)))

    at(model, 0.4, attend)
    model.run(2)
    assert lines_at(sink)[-3:] == [(400, "ATTEND-SOUND AUDIO-EVENT0-0"), (475, "AUDIO-ENCODING-COMPLETE AUDIO-EVENT0"),
                                   (475, "SET-BUFFER-CHUNK AURAL WORD0")]
    heard = model.buffers.chunk("AURAL")
    assert (heard.type, heard.get("CONTENT"), heard.get("KIND"), heard.get("EVENT")) == ("SOUND", ("str", "cup"), "WORD", "AUDIO-EVENT0")
    assert audio.audicon[0].attended


def test_aural_is_busy_while_encoding():
    model, audio, _ = bare_model()
    audio.new_word_sound("abcdefghi", 0)  # 9 chars: 450 ms, recode 300 ms
    states = []
    at(model, 0.35, lambda: audio.request(Request("AURAL", tests=(("=", "EVENT", "AUDIO-EVENT0-0"),))))
    for t in (0.36, 0.64, 0.66):
        at(model, t, lambda: states.append(audio.query("AURAL", "STATE", "BUSY")))
    model.run(2)
    assert states == [True, True, False]


def test_find_sound_by_features():
    model, audio, sink = bare_model()
    audio.new_word_sound("one", 0)
    audio.new_word_sound("two", 0.5, "SELF")
    audio.new_word_sound("three", 1.0)
    found = []

    def find(*tests, **params):
        audio.request(Request("AURAL-LOCATION", "AUDIO-EVENT", tests, params))

    def record():
        found.append(model.buffers.chunk("AURAL-LOCATION").get("ID"))

    at(model, 2.0, find, ("=", "LOCATION", "SELF"))
    at(model, 2.01, record)
    at(model, 2.1, find, ("=", "LOCATION", "EXTERNAL"), ("=", "ONSET", "HIGHEST"))
    at(model, 2.11, record)
    at(model, 2.2, find, ("=", "ONSET", "LOWEST"))
    at(model, 2.21, record)
    at(model, 2.3, find, ("-", "LOCATION", "EXTERNAL"), (">", "ONSET", 400))
    at(model, 2.31, record)
    model.run(3)
    assert found == ["AUDIO-EVENT1", "AUDIO-EVENT2", "AUDIO-EVENT0", "AUDIO-EVENT1"]
    assert (2000, "FIND-SOUND") in lines_at(sink)
    assert (2000, "SET-BUFFER-CHUNK AURAL-LOCATION AUDIO-EVENT1") in lines_at(sink)  # requested: no NIL


def test_find_sound_attended_and_failure():
    model, audio, sink = bare_model()
    audio.new_word_sound("one", 0)
    errors = []
    at(model, 0.4, lambda: audio.request(Request("AURAL", tests=(("=", "EVENT", "AUDIO-EVENT0-0"),))))
    at(model, 1.0, lambda: audio.request(Request("AURAL-LOCATION", params={":ATTENDED": None})))
    at(model, 1.01, lambda: errors.append(audio.query("AURAL-LOCATION", "STATE", "ERROR")))
    at(model, 1.1, lambda: audio.request(Request("AURAL-LOCATION", params={":ATTENDED": True})))
    at(model, 1.11, lambda: errors.append(audio.query("AURAL-LOCATION", "STATE", "ERROR")))
    model.run(2)
    assert (1000, "find-sound-failure") in lines_at(sink)
    assert errors == [True, False]
    assert model.buffers.chunk("AURAL-LOCATION").get("ID") == "AUDIO-EVENT0"


def test_sounds_decay_from_the_audicon():
    model, audio, sink = bare_model((":sound-decay-time", 0.4))
    audio.new_word_sound("one", 0)  # one syllable: ends at 0.15 s, so gone after 0.55 s
    at(model, 0.31, lambda: model.buffers.clear("AURAL-LOCATION"))
    at(model, 0.55, lambda: audio.request(Request("AURAL-LOCATION")))
    at(model, 0.56, lambda: audio.request(Request("AURAL-LOCATION")))
    model.run(2)
    audio_lines = lines_at(sink)
    assert (550, "SET-BUFFER-CHUNK AURAL-LOCATION AUDIO-EVENT0") in audio_lines
    assert (560, "find-sound-failure") in audio_lines
    assert audio.audicon == []


def test_attending_a_decayed_sound_fails():
    model, audio, sink = bare_model((":sound-decay-time", 0.2))
    audio.new_word_sound("one", 0)  # stuffed at 0.3, gone after 0.35
    at(model, 1.0, lambda: audio.request(Request("AURAL", tests=(("=", "EVENT", "AUDIO-EVENT0-0"),))))
    model.run(3)
    assert (1500, "attend-sound-failure") in lines_at(sink)
    assert audio.query("AURAL", "STATE", "ERROR")
    assert model.buffers.query("AURAL", "BUFFER", "FAILURE")


def test_a_long_word_updates_the_held_chunk_when_it_ends():
    model, audio, sink = bare_model()
    audio.new_word_sound("abcdefghi", 0)  # 450 ms: still sounding when detected at 0.3
    model.run(2)
    assert lines_at(sink)[1:] == [(300, "SET-BUFFER-CHUNK AURAL-LOCATION AUDIO-EVENT0 NIL"),
                                  (450, "AUDIO-EVENT-ENDED AUDIO-EVENT0"),
                                  (450, "MOD-BUFFER-CHUNK AURAL-LOCATION")]
    held = model.buffers.chunk("AURAL-LOCATION")
    assert (held.get("OFFSET"), held.get("DURATION")) == (450, 0.45)


def test_a_full_buffer_is_not_stuffed():
    model, audio, sink = bare_model()
    audio.new_word_sound("one", 0)
    audio.new_word_sound("two", 0.1)
    model.run(2)
    assert [t for t, text in lines_at(sink) if text.startswith("SET-BUFFER-CHUNK")] == [300]
    assert model.buffers.chunk("AURAL-LOCATION").get("ID") == "AUDIO-EVENT0"


def test_no_sound_in_the_past():
    model, audio, _ = bare_model()
    at(model, 1.0, lambda: audio.new_word_sound("late", 0.5))
    with pytest.raises(Exception, match="before now"):
        model.run(2)


def test_digits_and_tones():
    model, audio, sink = bare_model((":tone-detect-delay", 0.1))
    digit = audio.new_digit_sound(7, 0)
    tone = audio.new_tone_sound(2000, 0.2, 1.0)
    assert (digit.duration_ms, digit.detect_ms, digit.recode_ms, digit.kind) == (600, 300, 500, "DIGIT")
    assert (tone.duration_ms, tone.detect_ms, tone.recode_ms, tone.pitch) == (200, 1100, 285, "HIGH")
    at(model, 0.31, lambda: model.buffers.clear("AURAL-LOCATION"))
    at(model, 1.2, lambda: audio.request(Request("AURAL", tests=(("=", "EVENT", "AUDIO-EVENT1-0"),))))
    model.run(3)
    assert (1100, "SET-BUFFER-CHUNK AURAL-LOCATION AUDIO-EVENT1 NIL") in lines_at(sink)
    assert (1485, "SET-BUFFER-CHUNK AURAL TONE0") in lines_at(sink)
    assert model.buffers.chunk("AURAL").get("CONTENT") == 2000


def test_attending_nothing_is_a_warning():
    model, audio, sink = bare_model()
    at(model, 0.1, lambda: audio.request(Request("AURAL", tests=(("=", "EVENT", "NO-SUCH-EVENT"),))))
    model.run(1)
    assert "#|Warning: Invalid command to the aural buffer does not describe a valid action |#" in sink.lines()
    assert not audio.busy


@pytest.mark.parametrize("overstuff, held", [(None, "AUDIO-EVENT0"), (True, "AUDIO-EVENT1")])
def test_overstuffing(overstuff, held):
    # "one" has left the audicon when "two" is detected, so "two" is the only candidate
    model, audio, sink = bare_model((":overstuff-aural-location", overstuff), (":sound-decay-time", 0.4))
    audio.new_word_sound("one", 0)
    audio.new_word_sound("two", 0.5)
    model.run(2)
    assert model.buffers.chunk("AURAL-LOCATION").get("ID") == held
    assert ((800, "OVERWRITE-BUFFER-CHUNK AURAL-LOCATION AUDIO-EVENT1 NIL") in lines_at(sink)) == bool(overstuff)


@pytest.mark.parametrize("unstuff, empty_after_ms", [(0.5, 800), (True, 3150)])
def test_unstuffing(unstuff, empty_after_ms):
    model, audio, _ = bare_model((":unstuff-aural-location", unstuff))
    audio.new_word_sound("one", 0)  # stuffed at 0.3, ends at 0.15
    seen = []
    for t_ms in (empty_after_ms, empty_after_ms + 1):  # the unstuffing runs last in its time step
        at(model, t_ms / 1000, lambda: seen.append(model.buffers.chunk("AURAL-LOCATION") is None))
    model.run(5)
    assert seen == [False, True]


def test_a_requested_chunk_is_never_unstuffed():
    model, audio, _ = bare_model((":unstuff-aural-location", 0.5))
    audio.new_word_sound("one", 0)
    at(model, 0.4, lambda: audio.request(Request("AURAL-LOCATION")))
    model.run(2)
    assert model.buffers.chunk("AURAL-LOCATION") is not None


def test_a_choice_among_equal_sounds_comes_from_the_model_seed():
    def chosen(seed):
        model = Model(tables("hearing", {}, [], []), modules=[Audio(), Speech()], seed=seed)
        audio = model.module("AUDIO")
        audio.new_word_sound("one", 0)
        audio.new_word_sound("two", 0)  # both detectable at 0.3: the stuffing picks one
        model.run(1)
        return model.buffers.chunk("AURAL-LOCATION").get("ID")

    picks = [chosen(seed) for seed in range(12)]
    assert picks == [chosen(seed) for seed in range(12)]
    assert set(picks) == {"AUDIO-EVENT0", "AUDIO-EVENT1"}
