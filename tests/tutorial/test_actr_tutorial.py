"""ACT-R 7.27's own tutorial, run here: its model files checked, its Python task files driven
unchanged through its actr.py against `innerspeech serve --root ACT-R-FOLDER`.

The tutorial is not part of this repository, so these tests are opt-in: set
INNERSPEECH_ACTR_FOLDER to an ACT-R 7.27 folder (the one holding tutorial/). Expected figures are
the tutorial's: what its unit texts report and what its Lisp tasks (tutorial/lisp) give in Lisp
ACT-R 7.27 for the models that set :seed.
"""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from runtime.serve.server import make_server

FOLDER = os.environ.get("INNERSPEECH_ACTR_FOLDER")
pytestmark = pytest.mark.skipif(not FOLDER, reason="opt-in: set INNERSPEECH_ACTR_FOLDER to an ACT-R 7.27 folder "
                                                   "(the tutorial is not in this repository)")
ROOT = Path(FOLDER) if FOLDER else Path()
TUTORIAL = ROOT / "tutorial"
REPO = Path(__file__).resolve().parents[2]

# Each of the tutorial's model files, and what this project does not yet have for the ones that
# do not check (each an error the checker positions).
NOT_YET: dict[str, str] = {}
MODEL_FILES = sorted(str(p.relative_to(TUTORIAL)) for p in TUTORIAL.glob("unit*/*.lisp")) if FOLDER else []


def check(path: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "runtime.cli", "check", str(path)], cwd=REPO, capture_output=True,
                          text=True, timeout=120)


@pytest.mark.parametrize("name", MODEL_FILES)
def test_the_tutorials_model_file_checks(name):
    result = check(TUTORIAL / name)
    assert "Traceback" not in result.stderr
    if name == "unit1/broken-addition.lisp":
        pytest.skip("the exercise's errors: test_the_broken_addition_exercise_has_its_errors_positioned")
    if name in NOT_YET:
        assert result.returncode == 1, f"{name} now checks: take it off NOT_YET"
        assert f"{name.split('/')[1]}:" in result.stderr  # its errors positioned, file:line:col
        pytest.xfail(f"not yet: {NOT_YET[name]}")
    assert result.returncode == 0, result.stderr


def test_the_tutorial_has_the_31_model_files_of_units_1_to_8():
    assert len(MODEL_FILES) == 31


def test_the_broken_addition_exercise_has_its_errors_positioned():
    """Lisp ACT-R cannot read the exercise (its define-model is never closed); the checker says so
    and, closing it at the end, finds the exercise's other mistakes too."""
    result = check(TUTORIAL / "unit1" / "broken-addition.lisp")
    assert result.returncode == 1
    lines = [line.split("tutorial/unit1/")[1] for line in result.stderr.splitlines() if "tutorial/unit1/" in line]
    assert lines[0].startswith("broken-addition.lisp:4:1: unclosed '(': this form is still open at the end of the file")
    assert any(line.startswith("broken-addition.lisp:32:4: expected a buffer action") for line in lines)  # `=goal`
    assert any(line.startswith("broken-addition.lisp:71:4: duplicate production name increment-sum") for line in lines)
    assert any(line.startswith("broken-addition.lisp:46:7: warning: slot summ is not in chunk-type add") for line in lines)


def test_tutor_model_checks_with_lisps_warning():
    result = check(TUTORIAL / "unit1" / "tutor-model.lisp")
    assert result.returncode == 0
    assert "warning: goal is not the name of a chunk in the current model - goal-focus failed" in result.stderr


def serving(tmp_path_factory, seed: int):
    """A running `innerspeech serve --root ACT-R-FOLDER --seed SEED`, its address files in a home
    of its own."""
    home = tmp_path_factory.mktemp("home")
    server = make_server(None, "127.0.0.1", 0, ROOT, seed)
    with server.in_background():
        server.write_address_files(home)
        yield home


@pytest.fixture(scope="module")
def home(tmp_path_factory):
    yield from serving(tmp_path_factory, 0)


@pytest.fixture(scope="module")
def seeded_home(tmp_path_factory):
    """--seed 1 is Lisp ACT-R's (sgp :seed (1 0)) set after the model is loaded."""
    yield from serving(tmp_path_factory, 1)


def task(home: Path, module: str, expression: str, timeout: float = 600) -> str:
    """Run a tutorial task file through actr.py, unchanged: `print(repr(module.expression))`."""
    code = f"import {module}\nprint('RESULT', repr({module}.{expression}))"
    result = subprocess.run([sys.executable, "-c", code], cwd=TUTORIAL / "python", capture_output=True, text=True,
                            timeout=timeout, env={**os.environ, "HOME": str(home), "PYTHONPATH": str(TUTORIAL / "python")})
    assert result.returncode == 0, result.stderr[-2000:]
    return result.stdout


def result_of(out: str) -> str:
    return next(line for line in reversed(out.splitlines()) if line.startswith("RESULT "))[7:]


def test_demo2_types_the_letter_lisp_actr_types(home):
    # demo2-model sets :seed (123456 0): Lisp ACT-R's demo2-experiment presents and types "v"
    assert result_of(task(home, "demo2", "experiment()")) == "'v'"


def test_unit2_runs_to_the_end(home):
    # the unit's assignment model does not do the task yet, as it comes: the task reports False
    assert result_of(task(home, "unit2", "experiment()")) == "False"


def test_sperling_scores_what_lisp_actr_scores(home):
    # sperling-model sets :seed; Lisp ACT-R's (one-block) returns (4 2 2 2)
    assert result_of(task(home, "sperling", "one_block()")) == "[4, 2, 2, 2]"


def test_paired_learns_as_lisp_actr_learns(home):
    # paired-model sets :seed; Lisp ACT-R's (paired-experiment 2) prints these fits
    out = task(home, "paired", "experiment(2)")
    latency, accuracy = out.split("Accuracy")
    assert "CORRELATION:  0.974" in latency and "MEAN DEVIATION:  0.171" in latency
    assert "CORRELATION:  0.983" in accuracy and "MEAN DEVIATION:  0.094" in accuracy


def test_grouped_recalls_what_lisp_actr_recalls(home):
    # grouped-model sets :seed; Lisp ACT-R's (grouped-recall) gives ("1" "2" "3" "4" "6" "5" "7" "8")
    assert result_of(task(home, "grouped", "recall()")) == "['1', '2', '3', '4', '6', '5', '7', '8']"


def test_fan_fits_the_data_as_unit5_reports(home):
    out = task(home, "fan", "experiment()")
    assert "CORRELATION:  0.864" in out and "MEAN DEVIATION:  0.053" in out


def test_zbrodoff_times_are_lisp_actrs_with_the_same_seed(seeded_home):
    # Lisp ACT-R: (load "tutorial/lisp/zbrodoff.lisp") (sgp :seed (1 0)) (zbrodoff-experiment nil t)
    # prints blocks 1-3 of 2.389 3.047 3.647 / 2.404 3.037 3.658 / 2.400 3.047 3.645 (the task's
    # own means: 3.6575 is a float sum just under it in Python)
    times, counts = eval(result_of(task(seeded_home, "zbrodoff", "experiment(show=False)")))
    assert counts == [64] * 9
    lisp = [2.389, 3.047, 3.647, 2.404, 3.037, 3.6575, 2.400, 3.047, 3.645]
    assert all(abs(got - want) < 0.0006 for got, want in zip(times, lisp))


def test_zbrodoff_times_are_within_the_spread_unit4_reports(home):
    # unit 4: one pass of the experiment, blocks 1-3: 2.406/2.395/2.392 s for addend 2,
    # 3.045/3.043/3.047 for 3, 3.643/3.658/3.643 for 4 (64 trials each)
    times, counts = eval(result_of(task(home, "zbrodoff", "experiment(show=False)")))
    assert counts == [64] * 9
    for got, reported in zip(times, [2.406, 3.045, 3.643, 2.395, 3.043, 3.658, 2.392, 3.047, 3.643]):
        assert abs(got - reported) < 0.05


def test_siegler_fits_the_childrens_data_within_unit5s_spread(home):
    # unit 5: CORRELATION 0.947, MEAN DEVIATION 0.066 in an example run (noisy: no :seed)
    out = task(home, "siegler", "experiment(100)")
    figures = dict(line.split(":") for line in out.splitlines() if line.startswith(("CORRELATION", "MEAN DEVIATION")))
    assert abs(float(figures["CORRELATION"]) - 0.947) < 0.03
    assert float(figures["MEAN DEVIATION"]) < 0.1
