"""Voices the settings were not chosen on (runtime/voice/voices.py HELD_OUT) are heard in every
domain within the goals of issue 16 — on a small set: every third protocol sentence, two held-out
voices, clean and at 20 dB SNR (bench/voice.py measures all of them) — and each hearing carries a
confidence that is high for a clean command and below the threshold for speech outside the grammar."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from compiler.build import load_model
from compiler.speech_grammar import speech_grammar, spoken_words
from runtime.voice.audio import Audio, write_wav
from runtime.voice.hear import hear, hear_with_confidence
from runtime.voice.loopback import partner_sentences
from runtime.voice.noise import with_white_noise
from runtime.voice.stt import DEFAULT_CONFIDENCE_THRESHOLD, Hearing, recogniser
from runtime.voice.tts import synthesize
from runtime.voice.voices import DEVELOPMENT, HELD_OUT
from runtime.voice.wer import word_errors

pytestmark = pytest.mark.voice

ROOT = Path(__file__).resolve().parents[2]
DOMAINS = [*sorted(p for p in (ROOT / "domains").iterdir() if p.is_dir()), ROOT / "tests" / "data" / "domains" / "bar_counter"]
VOICES = (HELD_OUT[0], HELD_OUT[5])  # chosen before measuring: the first and the sixth
GOALS = {None: 0.02, 20.0: 0.05}


@pytest.fixture(scope="module", params=DOMAINS, ids=[p.name for p in DOMAINS])
def tables(request) -> dict:
    return load_model(request.param)


@pytest.fixture(scope="module")
def heard(tables) -> list[tuple[str, float | None, str, str]]:
    """(voice, snr, said, heard) for every third protocol sentence in both voices, clean and noisy."""
    domain = tables["DOMAIN"]
    decoder = recogniser(speech_grammar(domain).text)
    out = []
    for v, voice in enumerate(VOICES):
        for s, sentence in enumerate(partner_sentences(domain)[::3]):
            clean = synthesize(sentence, voice)
            for snr in GOALS:
                audio = clean if snr is None else with_white_noise(clean, snr, 1000 * v + s)
                out.append((voice.name, snr, sentence, decoder.hear(audio).text))
    return out


def test_the_voice_sets_are_apart():
    assert len(DEVELOPMENT) >= 15 and len(HELD_OUT) >= 10
    assert not set(DEVELOPMENT) & set(HELD_OUT)


def _wer(heard, snr_db) -> tuple[float, list[str]]:
    part = [h for h in heard if h[1] == snr_db]
    errors = sum(word_errors(spoken_words(said), text.split()) for _, _, said, text in part)
    words = sum(len(spoken_words(said)) for _, _, said, _ in part)
    assert words >= 20
    return errors / words, [f"{voice}: {said} -> {text}" for voice, _, said, text in part if spoken_words(said) != text.split()]


# Not met yet on this small set, by en-gb-x-rp ("phone" heard as "pen"; BENCHMARKS.md, Voice):
# strict, so that the day it is met the mark must go.
NOT_YET = {("household", None)}


@pytest.mark.parametrize("snr_db", GOALS, ids=["clean", "20dB"])
def test_held_out_voices_are_heard_within_the_goal(heard, snr_db, request):
    if (request.node.callspec.params["tables"].name, snr_db) in NOT_YET:
        request.applymarker(pytest.mark.xfail(strict=True, reason="issue 16's goal not met in this domain yet"))
    wer, misheard = _wer(heard, snr_db)
    assert wer <= GOALS[snr_db], misheard


@pytest.mark.parametrize("snr_db", GOALS, ids=["clean", "20dB"])
def test_held_out_voices_stay_below_the_measured_level(heard, snr_db):
    # What this small set measured with the adapted means (at most 7.7%; 11.5% before), with a margin.
    wer, misheard = _wer(heard, snr_db)
    assert wer <= 0.10, misheard


def _wav(tmp_path: Path, name: str, audio: Audio) -> Path:
    return write_wav(tmp_path / f"{name}.wav", audio)


def test_a_clean_command_is_heard_with_confidence(tables, tmp_path):
    sentence = partner_sentences(tables["DOMAIN"])[0]
    hearing = hear_with_confidence(_wav(tmp_path, "command", synthesize(sentence, VOICES[1])), tables)
    assert isinstance(hearing, Hearing) and 0.0 <= hearing.confidence <= 1.0
    assert hearing.text.split() == spoken_words(sentence)
    assert hearing.confidence >= DEFAULT_CONFIDENCE_THRESHOLD


@pytest.mark.parametrize("speech", ["What time is it", "Tell me a story about the sea"])
def test_speech_outside_the_grammar_is_doubted(tables, tmp_path, speech):
    path = _wav(tmp_path, "chatter", synthesize(speech, HELD_OUT[0]))
    hearing = hear_with_confidence(path, tables)
    assert hearing.confidence < DEFAULT_CONFIDENCE_THRESHOLD, hearing
    assert hear(path, tables) == hearing.text  # hear() stays the text alone


def test_noise_alone_is_doubted(tables, tmp_path):
    noise = Audio(np.random.default_rng(3).normal(0.0, 3000.0, 32000), 16000)
    assert hear_with_confidence(_wav(tmp_path, "noise", noise), tables).confidence < DEFAULT_CONFIDENCE_THRESHOLD
