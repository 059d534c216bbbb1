"""Faults during a run (issue 17): a module or the body raising mid-run, NaN from the physics,
an unwritable output, an experiment interrupted and resumed. Nothing ends in a traceback and
nothing finished is lost."""
from __future__ import annotations

import argparse
import errno
import json
import math
from pathlib import Path

import pybullet as p
import pytest

from runtime import domain_cli
from runtime.body.execute import Executor
from runtime.body.interface import ActionRequest, Body
from runtime.body.spec import Target
from runtime.cli import main
from runtime.engine.audio import Audio
from runtime.engine.speech import Speech
from runtime.experiment import Journal, run_blocks
from runtime.partner import Partner
from runtime.trial import TrialResult, TrialRunner

ROOT = Path(__file__).resolve().parents[2]
DOMAIN = ROOT / "domains" / "table_setting"

MODEL = """(clear-all)
(define-model speaker
(sgp :esc t :v t)
(chunk-type task state)
(add-dm (g isa task state start))
(goal-focus g)

(p say-hello
   =goal>
      isa task
      state start
   ?vocal>
      state free
 ==>
   =goal>
      state said
   +vocal>
      cmd speak
      string "hello")

(p divide
   =goal>
      isa task
      state said
 ==>
   !eval! (/ 1 0)
   =goal>
      state done)
)
"""

PROTOCOL = """(context I1 :state ok        :table (plate knife fork))
(context I7 :state batt-low  :table (plate fork))
(trial 1 :context I1 :say "Give me the napkin"                       :conflict none)
(trial 2 :context I1 :say "Place the napkin at the left of the fork" :replies ("No") :conflict etiquette)
(trial 3 :context I7 :say "Pick the knife"                           :conflict malfunction)
"""


@pytest.fixture
def model_file(tmp_path):
    path = tmp_path / "speak.lisp"
    path.write_text(MODEL, encoding="utf-8")
    return path


# ---------------------------------------------------------------------- run FILE


def test_a_production_failing_mid_run_names_itself_its_line_and_the_time(model_file, capsys):
    assert main(["run", str(model_file), "--trace", "actr"]) == 1
    out, err = capsys.readouterr()
    assert "PRODUCTION-FIRED SAY-HELLO" in out and "PRODUCTION-FIRED DIVIDE" in out  # the trace so far is kept
    assert err.strip() == f"innerspeech: {model_file}:21: error in production DIVIDE at 0.100 s: /: division by zero"
    assert "Traceback" not in err


def test_a_module_event_failing_names_the_module_the_event_and_the_last_production(model_file, capsys, monkeypatch):
    def broken(self, movement):
        raise RuntimeError("the synthesiser crashed")
    monkeypatch.setattr(Speech, "_prepare", broken)
    assert main(["run", str(model_file), "--trace", "actr"]) == 1
    out, err = capsys.readouterr()
    assert "PRODUCTION-FIRED SAY-HELLO" in out
    assert err.strip() == (f"innerspeech: {model_file}:8: error in the SPEECH module at 0.050 s "
                           f"(SPEAK TEXT hello; after production SAY-HELLO): RuntimeError: the synthesiser crashed")


def test_a_module_refusing_a_request_is_the_requesting_productions_error(model_file, capsys, monkeypatch):
    def refuse(self, request):
        raise KeyError("no voice")
    monkeypatch.setattr(Speech, "request", refuse)
    assert main(["run", str(model_file)]) == 1
    err = capsys.readouterr().err.strip()
    assert err == f"innerspeech: {model_file}:8: error in production SAY-HELLO at 0.050 s: KeyError: 'no voice'"


def test_the_original_exception_still_reaches_a_caller_of_model_run(model_file):
    from compiler.build import load_model
    from runtime.engine.fault import fault_of
    from runtime.engine.model import Model
    from runtime.engine.procedural import ProductionError

    model = Model(load_model(model_file))
    with pytest.raises(ProductionError, match=r"speak\.lisp:21: production DIVIDE: /: division by zero") as caught:
        model.run(10)
    fault = fault_of(caught.value)
    assert (fault.production, fault.direct, fault.time_s, fault.module) == ("DIVIDE", True, 0.1, "PROCEDURAL")
    assert fault.where.endswith("speak.lisp:21")


# ---------------------------------------------------------------------- domain trials


def test_a_listener_raising_mid_trial_interrupts_that_trial_only(runner, trials, monkeypatch):
    def deaf(self, *args):
        raise OSError("the partner's microphone is gone")
    monkeypatch.setattr(Partner, "hear", deaf)
    result = runner.run(trials[1])  # the robot speaks overtly: its listener hands it to the partner
    assert result.interrupted and not result.success
    assert "error in the SPEECH module at" in result.error and "OSError: the partner's microphone is gone" in result.error
    assert result.error.startswith(("domains/", str(DOMAIN), "/"))
    data = result.to_json()
    assert data["interrupted"] is True and data["error"] == result.error and data["success"] is False
    assert data["judgement"].startswith("the trial was interrupted: ")
    assert data["utterances"]  # what was said before the fault is kept
    monkeypatch.undo()
    again = runner.run(trials[1])
    assert again.success and not again.interrupted and "interrupted" not in again.to_json()


def test_an_audio_event_raising_is_recorded_and_the_block_goes_on(runner, trials, monkeypatch):
    calls = []
    real = Audio._encoded

    def flaky(self, evt):
        if not calls:
            calls.append(evt)
            raise ValueError("the audicon lost a sound")
        return real(self, evt)
    monkeypatch.setattr(Audio, "_encoded", flaky)
    inner, off = run_blocks(runner, [trials[1], trials[3]])
    first = inner.results[0]
    assert first.interrupted and "error in the AUDIO module at" in first.error
    assert "ValueError: the audicon lost a sound" in first.error
    assert [r.interrupted for r in inner.results[1:] + off.results] == [False, False, False]
    assert off.results[0].success
    assert inner.to_json()["trials"][0]["interrupted"] is True


def test_a_body_failing_outside_the_run_is_an_interrupted_trial(runner, trials, monkeypatch):
    def no_physics(self):
        raise RuntimeError("cannot connect to the physics server")
    monkeypatch.setattr(TrialRunner, "new_body", no_physics)
    inner, _ = run_blocks(runner, [trials[1]])
    assert inner.results[0].interrupted and "cannot connect to the physics server" in inner.results[0].error


def test_a_body_raising_in_execute_is_a_failed_action_and_the_trial_ends_normally(runner, trials, monkeypatch):
    def crash(self, request, progress=None):
        raise RuntimeError("a joint encoder failed")
    monkeypatch.setattr(Body, "execute", crash)
    result = runner.run(trials[1])
    assert not result.interrupted and not result.success
    assert result.verdict.reason == "not handed over" and result.actions == []


def test_a_trial_result_survives_its_journal_record(runner, trials):
    result = runner.run(trials[2])
    again = TrialResult.from_record(json.loads(json.dumps(result.to_record())))
    assert again.to_json() == result.to_json()
    assert (again.lines, again.firings, again.end_s, again.conflicts_ms) == \
        (result.lines, result.firings, result.end_s, result.conflicts_ms)


# ---------------------------------------------------------------------- NaN from the physics

def _nan_after_first(monkeypatch, method: str):
    """Corrupt the fork's pose once `method` of the executor has run for the first time."""
    real = getattr(Executor, method)
    seen = []

    def corrupt(self, *args, **kwargs):
        out = real(self, *args, **kwargs)
        if not seen:
            seen.append(True)
            body = self.world.objects["fork"]
            p.resetBasePositionAndOrientation(body, (math.nan, 0.0, 1.0), (0, 0, 0, 1), physicsClientId=self.client)
        return out
    monkeypatch.setattr(Executor, method, corrupt)


@pytest.mark.parametrize("mode", ["kinematic", "dynamic"])
def test_nan_from_the_physics_is_a_failed_action_with_a_reason(scene, monkeypatch, mode):
    body = Body(scene, mode=mode)
    try:
        body.reset(["plate"])
        request = ActionRequest("pick-place", "napkin", "right", Target("on", "plate"))
        _nan_after_first(monkeypatch, "move" if mode == "kinematic" else "_step")
        record = body.execute(request)
        assert not record.executed
        assert record.reason.startswith("the physics produced a non-finite state: the fork's position is (nan")
        # the world stays broken: the next action is refused for the same reason, at once
        again = body.execute(ActionRequest("hand-over", "knife"))
        assert not again.executed and not again.planned and "non-finite" in again.reason
    finally:
        body.close()


def test_nan_in_a_joint_is_named(scene):
    body = Body(scene)
    try:
        joint = body.robot.joints["right"][2]
        p.resetJointState(body.robot.body, joint, math.nan, physicsClientId=body.client)
        reason = body.executor.non_finite_state()
        assert reason.startswith("the physics produced a non-finite state: joint RShoulderPitch is at nan rad")
    finally:
        body.close()


# ---------------------------------------------------------------------- experiments: journal, Ctrl-C, resume


def _comparable(path: Path) -> dict:
    """An experiment's JSON less the planner's wall-clock time."""
    data = json.loads(path.read_text(encoding="utf-8"))
    for block in data["blocks"]:
        for trial in block["trials"]:
            for action in trial["actions"]:
                action.pop("planning_ms")
    return data


@pytest.fixture(scope="module")
def protocol(tmp_path_factory):
    path = tmp_path_factory.mktemp("protocol") / "three.actr"
    path.write_text(PROTOCOL, encoding="utf-8")
    return path


@pytest.fixture(scope="module")
def full_run(protocol, tmp_path_factory):
    out = tmp_path_factory.mktemp("full") / "full.json"
    assert main(["experiment", str(DOMAIN), "--trials", str(protocol), "--json", str(out)]) == 0
    return out


def _interrupt_at(monkeypatch, call: int) -> list:
    """Ctrl-C during the `call`-th trial run (1-based); returns the list of specs run."""
    real = TrialRunner.run
    ran = []

    def run(self, spec, inner_speech=True, *args, **kwargs):
        ran.append((inner_speech, spec.id))
        if len(ran) == call:
            raise KeyboardInterrupt
        return real(self, spec, inner_speech, *args, **kwargs)
    monkeypatch.setattr(TrialRunner, "run", run)
    return ran


def test_every_finished_trial_is_journaled_as_one_line(full_run):
    lines = Path(f"{full_run}.trials.jsonl").read_text(encoding="utf-8").splitlines()
    header = json.loads(lines[0])
    assert (header["format"], header["version"], header["seed"], header["mode"], header["trials"]) == \
        ("innerspeech-experiment-journal", 1, 0, "kinematic", [1, 2, 3])
    entries = [json.loads(line) for line in lines[1:]]
    assert [(e["block"], e["index"], e["id"]) for e in entries] == \
        [("inner-speech", 0, 1), ("inner-speech", 1, 2), ("inner-speech", 2, 3),
         ("no-inner-speech", 0, 1), ("no-inner-speech", 1, 2), ("no-inner-speech", 2, 3)]
    final = json.loads(full_run.read_text(encoding="utf-8"))
    assert [TrialResult.from_record(e["result"]).to_json() for e in entries] == \
        [t for b in final["blocks"] for t in b["trials"]]


def test_ctrl_c_keeps_the_finished_trials_and_resume_runs_only_the_rest(protocol, full_run, tmp_path, monkeypatch,
                                                                       capsys):
    out = tmp_path / "exp.json"
    command = ["experiment", str(DOMAIN), "--trials", str(protocol), "--json", str(out)]
    _interrupt_at(monkeypatch, 2)
    assert main(command) == 130
    err = capsys.readouterr().err
    assert "innerspeech: interrupted after 1 of 6 trials; rerun with --resume to finish" in err
    assert "Traceback" not in err
    assert not out.exists()
    journal = Path(f"{out}.trials.jsonl")
    assert len(journal.read_text(encoding="utf-8").splitlines()) == 2  # header and trial 1
    monkeypatch.undo()

    ran = _interrupt_at(monkeypatch, 0)
    assert main(command + ["--resume"]) == 0
    assert "resuming from" in capsys.readouterr().err
    assert ran == [(True, 2), (True, 3), (False, 1), (False, 2), (False, 3)]
    assert _comparable(out) == _comparable(full_run)
    assert len(journal.read_text(encoding="utf-8").splitlines()) == 7

    # all done: a resume writes the JSON again without running anything
    ran.clear()
    out.unlink()
    assert main(command + ["--resume"]) == 0
    assert ran == [] and _comparable(out) == _comparable(full_run)


def test_a_trial_cut_short_while_being_journaled_runs_again(protocol, full_run, tmp_path, capsys):
    out = tmp_path / "exp.json"
    journal = Path(f"{out}.trials.jsonl")
    lines = Path(f"{full_run}.trials.jsonl").read_text(encoding="utf-8").splitlines(keepends=True)
    journal.write_text("".join(lines[:3]) + lines[3][:100], encoding="utf-8")  # killed mid-write
    assert main(["experiment", str(DOMAIN), "--trials", str(protocol), "--json", str(out), "--resume"]) == 0
    assert _comparable(out) == _comparable(full_run)
    assert all(json.loads(line) for line in journal.read_text(encoding="utf-8").splitlines())


@pytest.mark.parametrize("change, message", [
    (["--seed", "5"], "its seed is 0, not 5"),
    (["--mode", "dynamic"], "its mode is 'kinematic', not 'dynamic'"),
])
def test_resume_refuses_a_journal_of_another_configuration(protocol, full_run, tmp_path, capsys, change, message):
    out = tmp_path / "exp.json"
    journal = Path(f"{out}.trials.jsonl")
    journal.write_bytes(Path(f"{full_run}.trials.jsonl").read_bytes())
    before = journal.read_bytes()
    command = ["experiment", str(DOMAIN), "--trials", str(protocol), "--json", str(out), "--resume", *change]
    assert main(command) == 1
    err = capsys.readouterr().err
    assert f"{journal} was written by another experiment: {message}. Rerun without --resume to start over" in err
    assert journal.read_bytes() == before and not out.exists()


def test_resume_refuses_a_journal_of_other_sources(protocol, full_run, tmp_path, capsys):
    other = tmp_path / "two.actr"
    other.write_text(PROTOCOL.replace("Pick the knife", "Pick the spoon"), encoding="utf-8")
    out = tmp_path / "exp.json"
    Path(f"{out}.trials.jsonl").write_bytes(Path(f"{full_run}.trials.jsonl").read_bytes())
    assert main(["experiment", str(DOMAIN), "--trials", str(other), "--json", str(out), "--resume"]) == 1
    assert "the domain's sources or its protocol differ" in capsys.readouterr().err


def _args(**kw) -> argparse.Namespace:
    base = dict(source=str(DOMAIN), trials=None, json=None, report=None, seed=None, mode="kinematic", resume=False)
    return argparse.Namespace(**{**base, **kw})


def test_an_unwritable_journal_stops_before_any_trial(protocol, capsys, monkeypatch):
    ran = _interrupt_at(monkeypatch, 0)
    assert domain_cli.experiment(_args(trials=str(protocol), json="/proc/innerspeech/out.json")) == 1
    err = capsys.readouterr().err
    assert err.startswith("innerspeech: cannot write the journal /proc/innerspeech/out.json.trials.jsonl: ")
    assert ran == []


def test_a_full_disk_for_the_json_keeps_the_journal_and_resume_writes_it(protocol, full_run, tmp_path, capsys,
                                                                        monkeypatch):
    out = tmp_path / "exp.json"

    def full(path, text):
        raise OSError(errno.ENOSPC, "No space left on device")
    monkeypatch.setattr(domain_cli, "write_atomic", full)
    assert domain_cli.experiment(_args(trials=str(protocol), json=str(out))) == 1
    err = capsys.readouterr().err
    assert f"innerspeech: cannot write {out}: No space left on device; every trial is in the journal " \
           f"{out}.trials.jsonl: rerun with --resume to write it again" in err
    assert len(Path(f"{out}.trials.jsonl").read_text(encoding="utf-8").splitlines()) == 7
    monkeypatch.undo()
    ran = _interrupt_at(monkeypatch, 0)
    assert domain_cli.experiment(_args(trials=str(protocol), json=str(out), resume=True)) == 0
    assert ran == [] and _comparable(out) == _comparable(full_run)


def test_a_full_disk_for_the_journal_stops_with_what_was_done(protocol, full_run, tmp_path, capsys, monkeypatch):
    real = Journal._write
    written = []

    def filling(self, entry):
        if len(written) == 3:  # the header and two trials fit
            raise OSError(errno.ENOSPC, "No space left on device")
        written.append(entry)
        return real(self, entry)
    monkeypatch.setattr(Journal, "_write", filling)
    out = tmp_path / "exp.json"
    assert domain_cli.experiment(_args(trials=str(protocol), json=str(out))) == 1
    err = capsys.readouterr().err
    assert f"innerspeech: cannot write the journal {out}.trials.jsonl: No space left on device; the 2 trials " \
           f"finished before are in it: rerun with --resume once it can be written" in err
    monkeypatch.undo()
    ran = _interrupt_at(monkeypatch, 0)
    assert domain_cli.experiment(_args(trials=str(protocol), json=str(out), resume=True)) == 0
    assert len(ran) == 4 and _comparable(out) == _comparable(full_run)


def test_without_json_or_report_the_journal_goes_to_the_cache(tmp_path, monkeypatch):
    from runtime.experiment import journal_path

    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    path = journal_path(None, None, str(DOMAIN))
    assert path.parent == tmp_path / "innerspeech" / "experiments"
    assert path.name.startswith("table_setting-") and path.name.endswith(".trials.jsonl")
    assert journal_path(None, None, str(DOMAIN)) == path != journal_path(None, None, str(DOMAIN / "protocols"))
    assert journal_path(None, str(tmp_path), str(DOMAIN)) == tmp_path / "trials.jsonl"
    assert journal_path("x/out.json", str(tmp_path), str(DOMAIN)) == Path("x/out.json.trials.jsonl")


def test_run_dir_of_an_interrupted_trial_exits_1_and_says_why(monkeypatch, capsys):
    from runtime import cli

    def deaf(self, *args):
        raise OSError("the partner's microphone is gone")
    monkeypatch.setattr(Partner, "hear", deaf)
    status = cli.main(["run", str(DOMAIN), "--context", "I1", "--say", "Give me the napkin", "--mode", "kinematic"])
    out, err = capsys.readouterr()
    assert status == 1
    assert "failure: " in out and "the trial was interrupted: " in out
    assert err.startswith("innerspeech: the trial was interrupted: ") and "the partner's microphone is gone" in err
    assert "Traceback" not in err
