"""The domains' experiments do what their golden JSON (seed 0) pins: who succeeds, what the
robot says, what the body does. A change that moves them must regenerate the files with
`innerspeech experiment domains/NAME --seed 0 --json tests/data/golden/experiments/NAME.json`
and say why in its commit."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from compiler.build import load_model
from runtime.experiment import experiment_json, run_blocks
from runtime.scene_from_domain import scene_spec
from runtime.trial import TrialRunner, TrialSpec

ROOT = Path(__file__).resolve().parents[2]
GOLDEN = ROOT / "tests" / "data" / "golden" / "experiments"


def _essence(experiment: dict) -> list[tuple]:
    return [(block["inner_speech"], trial["id"], trial["success"], trial["transparent"], trial["judgement"],
             tuple((u["speaker"], u["kind"], u["text"]) for u in trial["utterances"]),
             tuple((a["verb"], a["object"], a["arm"], a["target"], a["executed"], a["reason"]) for a in trial["actions"]))
            for block in experiment["blocks"] for trial in block["trials"]]


@pytest.mark.parametrize("name", ["household", "medication"])
def test_the_experiment_matches_its_golden_json(name):
    tables = load_model(ROOT / "domains" / name)
    runner = TrialRunner(tables, scene_spec(tables["DOMAIN"]), mode="kinematic", seed=0)
    trials = [TrialSpec.from_domain(t) for t in tables["DOMAIN"]["trials"]]
    got = experiment_json(run_blocks(runner, trials))
    assert _essence(got) == _essence(json.loads((GOLDEN / f"{name}.json").read_text(encoding="utf-8")))
