"""The experiment's claims: figures come from the model and the physics (never from the
protocol's conflict label), inner speech raises RI and tr and costs time, seeds matter only
through noise, and another protocol file runs in the same domain."""
from __future__ import annotations

import dataclasses
import json
import subprocess
import sys
from pathlib import Path

import pytest

from compiler.build import load_model
from runtime.experiment import run_blocks
from runtime.scene_from_domain import scene_spec
from runtime.trial import TrialRunner, TrialSpec

ROOT = Path(__file__).resolve().parents[2]
DOMAIN = ROOT / "domains" / "table_setting"
MORE = DOMAIN / "protocols" / "more_trials.actr"


def _observed(result):
    """All a run shows, less the planner's wall-clock time."""
    actions = [{k: v for k, v in a.items() if k != "planning_ms"} for a in result.actions]
    return ([line.to_json() for line in result.lines], actions, result.firings, result.success,
            result.td_ms, result.te_ms, result.transparent)


@pytest.fixture(scope="module")
def blocks(runner, trials):
    return run_blocks(runner, [trials[i] for i in sorted(trials)])


def test_the_conflict_label_changes_nothing(runner, trials):
    for trial_id in (2, 13, 16):
        spec = trials[trial_id]
        relabelled = dataclasses.replace(spec, conflict="NONE")
        for inner in (True, False):
            assert _observed(runner.run(spec, inner)) == _observed(runner.run(relabelled, inner))


def test_inner_speech_is_more_robust_more_transparent_and_slower(blocks):
    inner, off = blocks
    assert (inner.n, off.n) == (30, 30)
    assert inner.ri > off.ri
    assert inner.tr_true > off.tr_true
    assert inner.te_mean_ms > off.te_mean_ms
    assert inner.td_mean_ms > off.td_mean_ms


def test_each_block_reports_the_paper_measures(blocks):
    for block in blocks:
        data = block.to_json()
        assert data["RI"] == pytest.approx(data["Ts"] / data["N"], abs=1e-4)
        assert data["tr_true"] == sum(t["transparent"] for t in data["trials"])
        assert data["te_mean_ms"] == pytest.approx(sum(t["te_ms"] for t in data["trials"]) / data["N"], abs=0.1)
        for trial in data["trials"]:
            assert {u["speaker"] for u in trial["utterances"]} <= {"robot", "partner"}
            assert {u["kind"] for u in trial["utterances"]} <= {"inner", "overt", "partner", "log"}


def _branch(result, after: str) -> str | None:
    texts = [line.text for line in result.lines]
    return texts[texts.index(after) + 1] if after in texts and texts.index(after) + 1 < len(texts) else None


def test_seed_changes_nothing_without_noise(tables, scene, trials):
    first, second = (TrialRunner(tables, scene, seed=s).run(trials[16]) for s in (1, 2))
    assert _observed(first) == _observed(second)


def test_with_activation_noise_the_seed_chooses_between_alternative_turns():
    tables = load_model(DOMAIN, MORE)
    spec = next(TrialSpec.from_domain(t) for t in tables["DOMAIN"]["trials"] if t["say"] == "Pick the table")
    fork = "I will tell that such an action is a not sense"
    scene = scene_spec(tables["DOMAIN"])
    quiet = {_branch(TrialRunner(tables, scene, seed=s).run(spec), fork) for s in range(6)}
    assert len(quiet) == 1
    noisy = {_branch(TrialRunner(tables, scene, seed=s, sgp=((":ANS", 0.5),)).run(spec), fork) for s in range(12)}
    assert noisy == {"Sorry human, the table is too heavy for me", "It's a stupid action..."}


def test_a_second_protocol_covers_every_context_and_runs_with_trials(tmp_path):
    tables = load_model(DOMAIN, MORE)
    domain = tables["DOMAIN"]
    assert len(domain["trials"]) >= 10
    assert {t["context"] for t in domain["trials"]} == set(domain["contexts"]) == {f"I{i}" for i in range(1, 9)}
    assert any(t["say"].lower().startswith("could you please") for t in domain["trials"])
    out = tmp_path / "more.json"
    done = subprocess.run([sys.executable, "-m", "runtime.cli", "experiment", str(DOMAIN), "--trials", str(MORE),
                           "--json", str(out)], cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    data = json.loads(out.read_text())
    assert [b["inner_speech"] for b in data["blocks"]] == [True, False]
    assert [t["id"] for t in data["blocks"][0]["trials"]] == [t["id"] for t in domain["trials"]]
    assert "trial 112" in done.stderr
