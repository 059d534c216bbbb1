"""A sweep on Ray (issue 13), through the command line in processes of their own: the same
results and summary on one worker and on two; a sweep killed half way goes on where it was
without running a finished trial again and ends with the summary of an uninterrupted run; no
Ray process outlives a sweep. Small: two trials of the table-setting domain, 24 units."""
from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
DOMAIN = ROOT / "domains" / "table_setting"
DATA = ROOT / "tests" / "data" / "sweeps"
GRID = ["--trials", str(DATA / "protocol.actr"), "--grid", ":ans=0.5", "--grid", ":lf=0.04,0.05", "--seeds", "3",
        "--fit", "domain"]
UNITS = 2 * 3 * 2 * 2  # settings x seeds x blocks x trials


def _session(sid: int) -> list[int]:
    """The processes still in the session `sid` (a sweep started as its leader)."""
    found = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[3]) == sid and fields[0] != "Z":
                found.append(int(entry.name))
    return found


def _end_session(sid: int) -> None:
    for pid in _session(sid):
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass


@dataclass
class Run:
    status: int
    err: str
    out: str
    left: list[int]  # processes of its session still there once it had ended


def _start(out: Path, *argv: str) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "runtime.cli", "sweep", str(DOMAIN), *argv, "--out", str(out)],
                            cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True)


def _sweep(out: Path, *argv: str) -> Run:
    process = _start(out, *argv)
    try:
        stdout, stderr = process.communicate(timeout=120)
        deadline = time.monotonic() + 10
        while _session(process.pid) and time.monotonic() < deadline:
            time.sleep(0.2)
        return Run(process.returncode, stderr, stdout, _session(process.pid))
    finally:
        _end_session(process.pid)


def _lines(out: Path) -> list[str]:
    return (out / "results.jsonl").read_text(encoding="utf-8").splitlines()


def _unit(line: str) -> tuple:
    entry = json.loads(line)
    return entry["setting"], entry["seed"], entry["block"], entry["index"]


@pytest.fixture(scope="module")
def one(tmp_path_factory) -> tuple[Path, Run]:
    out = tmp_path_factory.mktemp("one")
    return out, _sweep(out, *GRID, "--workers", "1")


def test_a_sweep_writes_every_trial_once_and_its_summary(one):
    out, run = one
    assert run.status == 0, run.err
    lines = _lines(out)
    header = json.loads(lines[0])
    assert header["format"] == "innerspeech-sweep-results" and header["trials"] == [1, 2]
    assert header["design"] == {"parameters": [":ANS", ":LF"], "settings": [[0.5, 0.04], [0.5, 0.05]],
                                "seeds": [0, 1, 2], "fixed": []}
    units = [_unit(line) for line in lines[1:]]
    assert len(units) == UNITS == len(set(units))
    summary = json.loads((out / "summary.json").read_text())
    assert [s["params"] for s in summary["summary"]] == [{":ANS": 0.5, ":LF": 0.04}, {":ANS": 0.5, ":LF": 0.05}]
    assert {p.name for p in out.glob("*.png")} == {f"{m}-vs-{p}.png" for m in ("ri", "tr", "td", "te")
                                                   for p in ("ans", "lf")}
    assert "| :ans 0.5 :lf 0.04 | with inner speech |" in (out / "summary.md").read_text()
    assert "sweep [" in run.err and f"{UNITS}/{UNITS} trials 100%" in run.err
    assert not run.left, "Ray processes outlived the sweep"


def test_the_summary_is_the_results_figures(one):
    """The means in summary.json recomputed from results.jsonl; the seed matters (noise is on)."""
    out, _ = one
    entries = [json.loads(line) for line in _lines(out)[1:]]
    summary = json.loads((out / "summary.json").read_text())
    for s, setting in enumerate(summary["summary"]):
        for block in setting["blocks"]:
            name = "inner-speech" if block["inner_speech"] else "no-inner-speech"
            per_seed = []
            for seed in (0, 1, 2):
                trials = [e["result"] for e in entries if (e["setting"], e["seed"], e["block"]) == (s, seed, name)]
                per_seed.append(sum(t["td_ms"] for t in trials) / len(trials))
            assert block["per_seed"]["td_ms"] == pytest.approx(per_seed)
            assert block["td_ms"]["mean"] == pytest.approx(sum(per_seed) / 3, abs=1e-6)
    assert len(set(summary["summary"][0]["blocks"][0]["per_seed"]["td_ms"])) > 1


def test_the_fit_ranks_by_the_stated_distance(one):
    out, run = one
    summary = json.loads((out / "summary.json").read_text())
    references = summary["fit"]["reference"]
    distances = []
    for setting in summary["summary"]:
        errors = []
        for block in setting["blocks"]:
            ref = references["INNER-SPEECH" if block["inner_speech"] else "NO-INNER-SPEECH"]
            pairs = [(block["RI"]["mean"], ref["ri"], 0.01), (block["tr"]["mean"] / block["N"], ref["tr"] / ref["n"], 0.01),
                     (block["td_ms"]["mean"], ref["td-ms"], 100), (block["te_ms"]["mean"], ref["te-ms"], 100)]
            errors += [((x - r) / max(abs(r), floor)) ** 2 for x, r, floor in pairs]
        distances.append(sum(errors) / len(errors))
    ranking = summary["fit"]["ranking"]
    assert [r["distance"] for r in ranking] == pytest.approx(sorted(distances), abs=1e-5)
    assert ranking[0]["params"] == summary["summary"][distances.index(min(distances))]["params"]
    assert "fit to Pipitone & Chella 2021" in run.out and "  1. :ans 0.5 :lf" in run.out


def test_two_workers_give_the_same_results_and_summary(one, tmp_path):
    out, _ = one
    run = _sweep(tmp_path, *GRID, "--workers", "2")
    assert run.status == 0, run.err
    assert sorted(_lines(tmp_path)) == sorted(_lines(out))
    assert (tmp_path / "summary.json").read_text() == (out / "summary.json").read_text()
    assert (tmp_path / "summary.md").read_text() == (out / "summary.md").read_text()
    assert run.out == one[1].out
    assert not run.left


def test_a_killed_sweep_resumes_without_redoing_finished_trials(one, tmp_path):
    """Killed (SIGKILL, no chance to clean up) once 8 trials are written, a last line cut
    short added as a crash mid-write would leave it; the same command from a sweep file of the
    same design finishes the rest and writes the uninterrupted run's summary."""
    argv = ("--design", str(DATA / "small.sweep"), "--workers", "1")
    process = _start(tmp_path, *argv)
    results = tmp_path / "results.jsonl"
    try:
        deadline = time.monotonic() + 90
        while time.monotonic() < deadline and process.poll() is None:
            if results.exists() and results.read_bytes().count(b"\n") >= 1 + 8:
                break
            time.sleep(0.05)
        assert process.poll() is None, "the sweep ended before it could be killed"
        os.killpg(process.pid, signal.SIGKILL)
        process.wait()
    finally:
        _end_session(process.pid)
    kept = results.read_bytes()
    kept = kept[:kept.rfind(b"\n") + 1]
    finished = kept.decode().splitlines()
    assert 1 + 8 <= len(finished) < 1 + UNITS
    results.write_bytes(kept + b'{"setting":0,"params":{":ANS":0.5')
    run = _sweep(tmp_path, *argv)
    assert run.status == 0, run.err
    done_before = len(finished) - 1
    assert f"{done_before} done before" in run.err
    assert f"ran {UNITS - done_before} trials" in run.err
    lines = _lines(tmp_path)
    assert lines[:len(finished)] == finished
    assert len(lines) == 1 + UNITS and len({_unit(line) for line in lines[1:]}) == UNITS
    assert sorted(lines[1:]) == sorted(_lines(one[0])[1:])
    assert (tmp_path / "summary.json").read_text() == (one[0] / "summary.json").read_text()
    assert not run.left


def test_a_finished_sweep_run_again_runs_nothing(one, tmp_path):
    out, _ = one
    (tmp_path / "results.jsonl").write_bytes((out / "results.jsonl").read_bytes())
    run = _sweep(tmp_path, *GRID)
    assert run.status == 0, run.err
    assert f"{UNITS} done before" in run.err and "ran " not in run.err and "sweep [" not in run.err
    assert (tmp_path / "summary.json").read_text() == (out / "summary.json").read_text()


def test_a_results_file_of_another_sweep_is_refused_and_kept(one, tmp_path):
    out, _ = one
    (tmp_path / "results.jsonl").write_bytes((out / "results.jsonl").read_bytes())
    run = _sweep(tmp_path, *GRID[:-4], "--seeds", "2")
    assert run.status == 1
    assert run.err.strip().endswith(f"{tmp_path / 'results.jsonl'} was written by another sweep: its seeds differ. "
                                    f"Rerun with --fresh to start over, or give another --out "
                                    f"(the results file is then replaced)")
    assert (tmp_path / "results.jsonl").read_bytes() == (out / "results.jsonl").read_bytes()


def test_each_unit_is_the_trial_the_experiment_runs(one):
    """A (setting, seed) of the sweep is `run_blocks` with that seed and those parameters."""
    from compiler.build import load_model
    from runtime.experiment import run_blocks
    from runtime.scene_from_domain import scene_spec
    from runtime.trial import TrialRunner, TrialSpec

    out, _ = one
    tables = load_model(DOMAIN, DATA / "protocol.actr")
    runner = TrialRunner(tables, scene_spec(tables["DOMAIN"]), seed=1, sgp=((":ANS", 0.5), (":LF", 0.05)))
    blocks = run_blocks(runner, [TrialSpec.from_domain(t) for t in tables["DOMAIN"]["trials"]])
    entries = {(e["block"], e["index"]): e["result"] for e in map(json.loads, _lines(out)[1:])
               if (e["setting"], e["seed"]) == (1, 1)}
    for block in blocks:
        for index, result in enumerate(block.results):
            found = entries["inner-speech" if block.inner_speech else "no-inner-speech", index]
            assert (found["success"], found["td_ms"], found["te_ms"], found["transparent"]) == \
                (result.success, result.td_ms, result.te_ms, result.transparent)
