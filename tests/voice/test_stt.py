"""Speech in with the real pocketsphinx: decoding within a grammar, the dictionary check, and
hear() from a compiled model's domain."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from compiler.build import load_model
from compiler.speech_grammar import speech_grammar
from voice_data import DATA
from runtime.voice import VoiceError
from runtime.voice.audio import Audio, resampled, write_wav
from runtime.voice.hear import domain_grammar, hear
import compiler.speech_grammar
from runtime.voice.stt import Recogniser, recogniser, transcribe
from runtime.voice.tts import OVERT, Voice, synthesize

pytestmark = pytest.mark.voice

SMALL = {"vocabulary": {"LIFT": {"pos": "VERB", "sense": "LIFT", "act": None},
                        "BOX": {"pos": "NOUN", "sense": "BOX", "act": None},
                        "SHELF": {"pos": "NOUN", "sense": "SHELF", "act": None},
                        "ON": {"pos": "POSITION", "sense": "ON", "act": None}},
         "stop_words": ("THE",)}


def test_a_spoken_command_is_transcribed_within_the_grammar(tmp_path):
    path = write_wav(tmp_path / "lift.wav", synthesize("Lift the box on the shelf", OVERT))
    assert transcribe(path, speech_grammar(SMALL).text) == "lift the box on the shelf"


def test_any_rate_and_channel_count_is_heard(tmp_path):
    audio = resampled(synthesize("Lift the box", OVERT), 44100)
    path = write_wav(tmp_path / "lift44k.wav", Audio(audio.samples, 44100))
    assert transcribe(path, speech_grammar(SMALL).text) == "lift the box"


ROOT = Path(__file__).resolve().parents[2]


def _grammar(domain_dir: Path) -> str:
    return speech_grammar(load_model(domain_dir)["DOMAIN"]).text


def test_a_search_that_reaches_no_end_of_the_grammar_is_tried_again_with_wider_beams():
    # A tuning voice (runtime/voice/voices.py) whose command the default beams lose entirely; the
    # wider ones hear the command's shape (the pitch-85 voice's "wallet" comes back as "remote").
    audio = synthesize("Place the wallet on the mat", Voice("en+Annie", 150, 85))
    heard = Recogniser(_grammar(ROOT / "domains" / "household"))
    assert heard.searches.search(heard.pcm(audio), phone_loop=False).text == ""
    words = heard.decode(audio).split()
    assert words[:2] == ["place", "the"] and words[3:] == ["on", "the", "mat"], words


def test_a_rare_shape_does_not_win_where_the_common_one_fits(monkeypatch):
    # A tuning voice: with a second task as likely as none, "at the left of the fork" was heard
    # as "and the plate on the fork"; weighted, the request stays one task.
    audio = synthesize("Place the napkin at the left of the fork", Voice("en+Annie", 150, 85))
    weighted = Recogniser(_grammar(ROOT / "domains" / "table_setting")).decode(audio)
    monkeypatch.setattr(compiler.speech_grammar, "RARE_WEIGHT", 1.0)
    unweighted = Recogniser(_grammar(ROOT / "domains" / "table_setting")).decode(audio)
    assert unweighted.split()[3] == "and" and "and" not in weighted.split(), (unweighted, weighted)


def test_the_test_vocabulary_is_all_in_the_dictionary(domain):
    assert recogniser(speech_grammar(domain).text) is not None


def test_a_word_missing_from_the_dictionary_is_named():
    grammar = "#JSGF V1.0;\ngrammar g;\npublic <u> = <w> | zzqxv;\n<w> = lift | qqxzv;\n"
    with pytest.raises(VoiceError, match="dictionary: qqxzv, zzqxv"):
        recogniser(grammar)


def test_hear_uses_the_domain_of_a_compiled_model(tmp_path):
    tables = load_model(DATA)
    assert domain_grammar(tables) == speech_grammar(tables["DOMAIN"]).text
    path = write_wav(tmp_path / "give.wav", synthesize("Please give me the spoon", OVERT))
    assert hear(path, tables) == "please give me the spoon"


def test_hearing_needs_a_vocabulary_and_a_file(tmp_path):
    with pytest.raises(VoiceError, match="no vocabulary to hear with"):
        domain_grammar({"MODEL_NAME": "COUNT", "DOMAIN": None})
    with pytest.raises(VoiceError, match="no such file"):
        hear(tmp_path / "missing.wav", load_model(DATA))


def test_an_empty_recording_is_heard_as_nothing(tmp_path):
    path = write_wav(tmp_path / "empty.wav", Audio(np.zeros(0), 16000))
    assert transcribe(path, speech_grammar(SMALL).text) == ""
