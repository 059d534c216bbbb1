"""Models with Lisp around and inside their productions, against Lisp ACT-R 7.27's traces.

`gather_words.lisp` (tests/data/reference) is this project's stand-in for the paper's model: a
top-level defun with let/dolist/cond, setq/defvar/defparameter of globals, !eval! setq with
concatenate, !bind! of a global, write-to-string of eq, a retrieval of "bring" asked for as
"BRING", integers matched against floats. The paper's own model has no licence, so it is not in
the repository: point INNERSPEECH_AUTHORS_MODEL at a copy of INNER/inner_model.lisp (either
public version) to run it too, and INNERSPEECH_AUTHORS_TRACE at the trace Lisp ACT-R printed
for it, to compare them line for line.
"""
from __future__ import annotations

import os
from pathlib import Path

import pytest

from compiler.build import load_model
from runtime.cli import main
from runtime.engine.audio import Audio
from runtime.engine.model import Model
from runtime.engine.trace import RecordingSink

ROOT = Path(__file__).resolve().parents[2]
REFERENCE = ROOT / "tests" / "data" / "reference"
GATHER = REFERENCE / "gather_words.lisp"
WORDS = ("--word", "bring@0", "--word", "it@1", "--word", "here@2")


def run(capsys, *argv: str) -> tuple[int, str, str]:
    status = main(["run", *argv])
    out, err = capsys.readouterr()
    return status, out, err


def test_gather_words_matches_lisp_actr_line_for_line(capsys):
    status, out, err = run(capsys, str(GATHER), *WORDS, "--time", "10", "--trace", "actr")
    assert (status, err) == (0, "")
    assert out.splitlines() == (REFERENCE / "gather_words.trace").read_text().splitlines()


def test_gather_words_output_shows_the_lisp_values(capsys):
    _, out, _ = run(capsys, str(GATHER), *WORDS, "--time", "10", "--trace", "actr")
    assert [line for line in out.splitlines() if not line.startswith(" ")] == [
        'WORD 1 IS BRING FIRST "T" ', 'WORD 2 IS IT FIRST "NIL" ', 'WORD 3 IS HERE FIRST "NIL" ']
    assert ("     2.850   MICROPHONE             output-speech GATHER-WORDS BRING IT HERE (3 words,  bring it here)"
            in out.splitlines())


def _gather(model: Model) -> None:
    audio = model.find(Audio)
    for word, onset in (("bring", 0), ("it", 1), ("here", 2)):
        audio.new_word_sound(word, onset)
    model.run(10)


def test_reset_runs_the_top_level_lisp_again_as_a_reload_does():
    sink = RecordingSink()
    model = Model(load_model(GATHER), sinks=[sink])
    fresh = {"*SENTENCE*": ("str", ""), "*SPOKEN*": ("str", " "), "*WORDS*": None, "*HEARD*": 0}
    assert model.globals == fresh  # (defvar *first*) declares it without a value
    assert set(model.functions) == {"JOIN-WORDS"}
    _gather(model)
    first = sink.text()
    assert model.globals["*SENTENCE*"] == ("str", "BRING IT HERE") and model.globals["*HEARD*"] == 3
    assert model.globals["*FIRST*"] == ("str", "T")
    model.reset()
    assert model.globals == fresh
    sink.records.clear()
    _gather(model)
    assert sink.text() == first


def test_without_the_case_insensitive_match_nothing_is_understood(tmp_path):
    # the same model asking for a word no chunk holds in any case: the retrieval fails
    source = tmp_path / "m.lisp"
    source.write_text(GATHER.read_text().replace("(string-upcase =w)", '(concatenate \'string =w "x")'))
    sink = RecordingSink()
    model = Model(load_model(source), sinks=[sink])
    _gather(model)
    assert "PRODUCTION-FIRED UNDERSTOOD" not in sink.text()
    assert "RETRIEVAL-FAILURE" in sink.text()


# ---- the paper's model, when a copy of it is given

AUTHORS = os.environ.get("INNERSPEECH_AUTHORS_MODEL")
AUTHORS_TRACE = os.environ.get("INNERSPEECH_AUTHORS_TRACE")
PAPER_WORDS = ("--word", "put@0", "--word", "napkin@1.5", "--word", "near@3", "--word", "table@4.5",
               "--sgp", ":sound-decay-time=0.4", "--time", "30", "--trace", "actr")
# The firings of the fork's published trace (its README), both public versions alike but the last.
PAPER_FIRINGS = [
    ("0.350", "DETECTED-COMMAND-SOUND"), ("0.475", "RETRIEVE-MEANING-VERB"), ("0.600", "ENCODE-COMMAND"),
    ("1.850", "DETECTED-OBJECT-SOUND"), ("2.050", "RETRIEVE-MEANING-OBJECT"), ("2.100", "ENCODE-OBJECT"),
    ("3.350", "DETECTED-ADVERBIAL-SOUND"), ("3.500", "RETRIEVE-MEANING-ADVERB"), ("3.550", "ENCODE-ADVERB"),
    ("4.850", "DETECTED-LOCATION-SOUND"), ("5.025", "RETRIEVE-MEANING-LOCATION"), ("5.075", "ENCODE-LOCATION"),
    ("7.125", "RETRIEVE-ETIQUETTE-QUESTION"), ("8.925", "RETRIVED-ETIQUETTE-QUESTION"),
    ("8.975", "INNER-W-QUESTION"), ("9.025", "MAKE-ETIQUETTE-QUESTION"),
    ("9.075", "ANSWERING-ETIQUETTE-QUESTION"), ("9.125", "ANSWER-ETIQUETTE-QUESTION"),
    ("10.875", "COMPLETE-ANSWER-ETIQUETTE-QUESTION")]

needs_authors = pytest.mark.skipif(
    not AUTHORS, reason="the paper's model has no licence and is not in the repository; "
                        "set INNERSPEECH_AUTHORS_MODEL to a copy of INNER/inner_model.lisp")


@needs_authors
def test_the_papers_model_runs_as_the_published_trace_shows(capsys):
    status, out, _ = run(capsys, AUTHORS, *PAPER_WORDS)
    assert status == 0
    fired = [(line.split()[0], line.split()[-1]) for line in out.splitlines() if "PRODUCTION-FIRED" in line]
    assert len(fired) == 20 and fired[:19] == PAPER_FIRINGS
    # 14.725 s in one public version, 14.675 s in the other: their sentences differ by a space
    assert fired[19] in (("14.725", "REQUIRED-CONFIRMATION"), ("14.675", "REQUIRED-CONFIRMATION"))
    speech = [line for line in out.splitlines() if "SPEAK TEXT" in line]
    assert len(speech) == 5 and speech[-1].endswith("Would you like I do that action anyway?")


@needs_authors
@pytest.mark.skipif(not AUTHORS_TRACE, reason="set INNERSPEECH_AUTHORS_TRACE to Lisp ACT-R's trace of the model")
def test_the_papers_model_matches_lisp_actr_line_for_line(capsys):
    status, out, _ = run(capsys, AUTHORS, *PAPER_WORDS)
    assert status == 0
    assert out.splitlines() == Path(AUTHORS_TRACE).read_text().splitlines()


@pytest.mark.parametrize(("cached", "calls"), [(True, 3), (False, 6)])
def test_the_similarity_hook_is_called_as_often_as_lisp_actr_calls_it(tmp_path, cached, calls):
    """sim_hook.lisp counts its hook's calls: for its two requests of one size Lisp ACT-R 7.27 made 3
    with :cache-sim-hook-results and 6 without (its trace is tests/data/reference/sim_hook.trace)."""
    source = (REFERENCE / "sim_hook.lisp").read_text(encoding="utf-8")
    if not cached:
        source = source.replace(":cache-sim-hook-results t", ":cache-sim-hook-results nil")
    path = tmp_path / "sim_hook.lisp"
    path.write_text(source, encoding="utf-8")
    model = Model(load_model(path))
    model.run(20.0)
    assert model.globals["*HOOK-CALLS*"] == calls


def test_scheduled_calls_reach_the_models_function_with_their_params_in_lisp_actrs_order():
    """schedule_event.lisp's `note` collects what each event passed it; Lisp ACT-R 7.27 printed
    (NIL (QUIET) (BAR "a string") (3) (FIRST) NIL) for *seen* after the run (the :max event at
    0.5 s first, the one with no trace line called all the same)."""
    model = Model(load_model(REFERENCE / "schedule_event.lisp"))
    model.run(20.0)
    lst = lambda *items: ("list", items)  # noqa: E731
    assert model.globals["*SEEN*"] == lst(None, lst("QUIET"), lst("BAR", ("str", "a string")), lst(3), lst("FIRST"), None)


def test_the_models_click_runs_the_buttons_action_and_the_window_empties():
    """agi_button.lisp: the model clicks the window's button with its mouse; the button's action
    (the file's `clicked`) sets *clicked* and clears the window, as in Lisp ACT-R 7.27 (its trace
    is tests/data/reference/agi_button.trace: the display changes at the click, 1.066 s)."""
    from runtime.engine.agi import Agi

    model = Model(load_model(REFERENCE / "agi_button.lisp"))
    agi = model.find(Agi)
    assert agi is not None
    window = agi.windows["Choice"]
    assert [type(i).__name__ for i in window.added] == ["TextItem", "ButtonItem"]
    model.run(0.01)
    assert len(model.modules["VISION"].visicon) == 3  # the word, the button's oval and its label
    model.run(20.0)
    assert model.globals["*CLICKED*"] is True
    assert window.added == []
    assert len(model.modules["VISION"].visicon) == 0


def test_a_reset_goes_on_with_the_random_stream_unless_the_model_sets_its_seed(tmp_path):
    """Lisp ACT-R 7.27: (define-model b (sgp :seed (1 0))), then (act-r-random 1000) twice gives
    (417 997), and again after (reset); without :seed a reset goes on with the stream, so a task
    that resets between trials (ACT-R's tutorial tasks) gets new letters each trial."""
    seeded = tmp_path / "seeded.lisp"
    seeded.write_text("(define-model b (sgp :v nil :seed (1 0)))", encoding="utf-8")
    model = Model(load_model(seeded))
    assert [model.rng.random(1000), model.rng.random(1000)] == [417, 997]
    model.reset()
    assert [model.rng.random(1000), model.rng.random(1000)] == [417, 997]
    plain = tmp_path / "plain.lisp"
    plain.write_text("(define-model a (sgp :v nil))", encoding="utf-8")
    model = Model(load_model(plain), seed=7)
    first = [model.rng.random(1000) for _ in range(4)]
    model = Model(load_model(plain), seed=7)
    assert [model.rng.random(1000), model.rng.random(1000)] == first[:2]
    model.reset()
    assert [model.rng.random(1000), model.rng.random(1000)] == first[2:]
