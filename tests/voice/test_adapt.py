"""The recogniser's means adapted to the development voices (runtime/voice/adapt.py): the
decoder loads them, they are an adaptation of the model's own, they were estimated from a text
that is none of the measured sentences, and the pipeline that made them re-estimates means."""
from __future__ import annotations

import shutil
import struct
from pathlib import Path

import numpy as np
import pytest

from compiler.build import load_model
from compiler.speech_grammar import speech_grammar, spoken_words
from runtime.voice.adapt import SPHINXTRAIN, adapt, adaptation_utterances, mixture_weights, reading_sentences
from runtime.voice.loopback import partner_sentences
from runtime.voice.hear import domain_grammar
from runtime.voice.stt import ADAPTED_MEANS, Recogniser, model_dir, recogniser, unadapted
from runtime.voice.tts import OVERT, synthesize
from runtime.voice.voices import DEVELOPMENT
from voice_data import DATA

ROOT = Path(__file__).resolve().parents[2]
DOMAINS = [*sorted(p for p in (ROOT / "domains").iterdir() if p.is_dir()), *sorted((ROOT / "tests" / "data" / "domains").iterdir())]
# English cannot be read without these; every other word of every grammar is absent from the text.
FUNCTION_WORDS = {"a", "and", "at", "for", "i", "is", "it", "me", "my", "of", "on", "the", "there", "to", "you"}


def _means(path: Path) -> np.ndarray:
    """A Sphinx-III Gaussian file's values (after its text header and byte-order word)."""
    data = path.read_bytes()
    start = data.index(b"endhdr\n") + len(b"endhdr\n") + 4
    streams = struct.unpack_from("<I", data, start + 4)[0]
    offset = start + 12 + 4 * streams + 4  # codebooks, streams, densities, each stream's length, total
    return np.frombuffer(data, "<f4", (len(data) - offset) // 4, offset)


def test_the_recogniser_of_run_hear_and_talk_mic_decodes_with_the_adapted_means():
    """Both hear through stt.hear_file, which takes its decoder from stt.recogniser."""
    grammar = domain_grammar(load_model(DATA))
    heard = recogniser(grammar)
    assert heard.searches.decoder.config["mean"] == heard.wide.decoder.config["mean"] == str(ADAPTED_MEANS)
    assert Recogniser(grammar, unadapted()).searches.decoder.config["mean"] != str(ADAPTED_MEANS)


def test_the_adapted_means_are_the_models_own_moved():
    own, adapted = _means(model_dir() / "en-us" / "means"), _means(ADAPTED_MEANS)
    assert own.shape == adapted.shape and np.all(np.isfinite(adapted))
    moved = np.abs(adapted - own)
    assert 0.0 < float(np.median(moved)) < float(np.median(np.abs(own)))


@pytest.mark.parametrize("domain_dir", DOMAINS, ids=lambda p: p.name)
def test_the_reading_text_is_none_of_a_domains_sentences_nor_words(domain_dir):
    domain = load_model(domain_dir)["DOMAIN"]
    read = {w for s in reading_sentences() for w in spoken_words(s)}
    assert not set(map(str.lower, partner_sentences(domain))) & {s.lower() for s in reading_sentences()}
    assert set(speech_grammar(domain).words) & read <= FUNCTION_WORDS


def test_the_sendump_becomes_normalised_mixture_weights(tmp_path):
    out = tmp_path / "mixture_weights"
    mixture_weights(model_dir() / "en-us" / "sendump", out)
    data = out.read_bytes()
    start = data.index(b"endhdr\n") + len(b"endhdr\n")
    assert struct.unpack_from("<i", data, start)[0] == 0x11223344
    senones, streams, codewords, total = struct.unpack_from("<IIII", data, start + 4)
    assert (streams, codewords, total) == (3, 128, senones * 3 * 128) and senones > 1000
    weights = np.frombuffer(data, "<f4", total, start + 20).reshape(senones, streams, codewords)
    assert np.allclose(weights.sum(axis=2), 1.0, atol=1e-4) and weights.min() >= 0.0


@pytest.mark.voice
@pytest.mark.skipif(not (SPHINXTRAIN / "bw").exists() or shutil.which("sphinx_fe") is None,
                    reason="sphinxtrain and sphinxbase-utils are missing: run `make system-deps`")
def test_the_pipeline_re_estimates_means_that_the_recogniser_hears_with(tmp_path):
    utterances = adaptation_utterances(DEVELOPMENT[:1], reading_sentences()[:3])
    out = adapt(utterances, tmp_path / "means", tmp_path / "work")
    own, adapted = _means(model_dir() / "en-us" / "means"), _means(out)
    assert own.shape == adapted.shape and not np.array_equal(own, adapted)
    domain = load_model(DATA)["DOMAIN"]
    said = partner_sentences(domain)[0]
    heard = Recogniser(speech_grammar(domain).text, {"mean": str(out)}).decode(synthesize(said, OVERT))
    assert heard.split() == spoken_words(said)
