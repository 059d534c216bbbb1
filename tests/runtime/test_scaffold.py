"""`innerspeech new`: the scaffold checks clean and runs, and a rule added to its DSL changes
what the robot does, with no Python touched."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def _cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "runtime.cli", *args], cwd=ROOT, capture_output=True,
                          text=True, timeout=120)


@pytest.fixture()
def domain(tmp_path: Path) -> Path:
    target = tmp_path / "kitchen"
    made = _cli("new", "kitchen", "--dir", str(target))
    assert made.returncode == 0, made.stderr
    return target


def _give(domain: Path) -> str:
    run = _cli("run", str(domain), "--say", "Give me the lid", "--context", "C2", "--mode", "kinematic")
    assert run.returncode == 0, run.stderr
    return run.stdout


def test_scaffold_is_data_only_and_checks_clean(domain):
    checked = _cli("check", str(domain))
    assert checked.returncode == 0, checked.stderr
    assert checked.stderr == ""
    assert sorted(p.suffix for p in domain.iterdir()) == [".actr"] * 5
    text = "".join(p.read_text() for p in domain.iterdir())
    assert "define-model" not in text and "(p " not in text and "(tag " not in text


def test_scaffold_runs_on_the_shared_model_named_after_its_directory(domain):
    from compiler.build import load_model

    tables = load_model(domain)
    assert tables["MODEL_NAME"] == "KITCHEN"
    library = [f for f in tables["SOURCES"] if f.endswith("inner-speech.lisp")]
    assert library and all(tables["SOURCES"][p["loc"][0]] == library[0] for p in tables["PRODUCTIONS"])


def test_new_refuses_to_overwrite(domain):
    before = (domain / "protocol.actr").read_text()
    again = _cli("new", "kitchen", "--dir", str(domain))
    assert again.returncode == 1
    assert "already exists" in again.stderr
    assert (domain / "protocol.actr").read_text() == before


def test_an_evaluation_added_to_the_dsl_changes_the_behaviour(domain):
    before = _give(domain)
    assert "hand-over lid" in before and "Done!" in before
    assert before.rstrip().splitlines()[-2].startswith("success")

    with (domain / "rules.actr").open("a") as rules:
        rules.write('\n(evaluation give lid :risk 0.9 :benefit 0.1 :say "The lid is too fragile to hand over")\n')
    after = _give(domain)
    assert "(thinks) The lid is too fragile to hand over" in after
    assert "ACTION:" not in after and "Done!" not in after



def test_the_scaffold_probes_clean(domain):
    """Everything it asks of the body, some arm can do: an author starts from a scene that works."""
    probed = _cli("probe", str(domain))
    assert probed.returncode == 0, probed.stdout + probed.stderr
    assert probed.stdout.splitlines()[-1] == "2 picks and 2 placements: some arm can do each"
