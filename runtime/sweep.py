"""`innerspeech sweep DIR`: a domain's experiment — both blocks of its protocol — run for every
(parameter setting, seed) of a design (runtime.sweep_design), on Ray: a local Ray by default
(`--workers N` processes), an existing cluster with `--address`.

The unit of work is one trial of one block of one (setting, seed) experiment. Trials differ
by a factor of thirty in cost, so units that small keep every worker busy to the end, and a
sweep stopped at any point loses at most the trials running. A trial is deterministic from
its inputs (the compiled tables, the mode, the parameters, the seed): every trial starts from
a fresh model and a fresh body. So where and in which order the units run changes nothing,
and the summary, built from the results sorted by unit, is the same on one core or many.

Each finished trial is one JSON line of the results file (OUT/results.jsonl), written and
synced as it arrives, after a header naming the configuration (runtime.experiment's
LineJournal, as the experiment's journal):

    {"format": "innerspeech-sweep-results", "version": 1, "domain": DIR, "source_hash": SHA256,
     "mode": M, "trials": [ID...], "design": {"parameters", "settings", "seeds", "fixed"}}
    {"setting": S, "params": {NAME: VALUE...}, "seed": N, "block": "inner-speech"|"no-inner-speech",
     "index": I, "id": ID, "result": {"success", "td_ms", "te_ms", "transparent", "error", "judgement"}}

Rerunning the same command goes on from there: the trials in the file are not run again. A
results file of another configuration is refused (`--fresh` starts it over).
"""
from __future__ import annotations

import argparse
import hashlib
import json
import logging
import os
import socket
import sys
import time
from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TextIO

from dsl.errors import DiagnosticError
from runtime.experiment import LineJournal, JournalError, run_trial
from runtime.scene_from_domain import DomainError
from runtime.sweep_design import FIT_DOMAIN, Design, Figures, Setting, grid_design, read_design, read_references
from runtime.trial import TrialRunner, TrialSpec

RESULTS_FORMAT = "innerspeech-sweep-results"
RESULTS_VERSION = 1
BLOCKS = (True, False)  # with inner speech, then without, as an experiment runs them

# (setting's position in the design, seed, inner speech, trial's position in the protocol)
Unit = tuple[int, int, bool, int]


@dataclass(frozen=True)
class Outcome:
    """What a sweep keeps of one trial: the measures, and why it failed."""

    success: bool
    td_ms: int
    te_ms: int
    transparent: bool
    error: str | None
    judgement: str

    def to_json(self) -> dict[str, Any]:
        return {"success": self.success, "td_ms": self.td_ms, "te_ms": self.te_ms,
                "transparent": self.transparent, "error": self.error, "judgement": self.judgement}

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> "Outcome":
        return cls(bool(data["success"]), int(data["td_ms"]), int(data["te_ms"]), bool(data["transparent"]),
                   data["error"], str(data["judgement"]))


@dataclass(frozen=True)
class Sweep:
    """A sweep ready to run: the domain compiled, the design and the protocol resolved."""

    source: str
    tables: dict[str, Any]
    design: Design
    mode: str
    trials: tuple[TrialSpec, ...]

    def units(self) -> list[Unit]:
        return [(s, seed, inner, i) for s in range(len(self.design.settings)) for seed in self.design.seeds
                for inner in BLOCKS for i in range(len(self.trials))]

    def header(self) -> dict[str, Any]:
        return {"domain": self.source, "source_hash": self.tables["SOURCE_HASH"], "mode": self.mode,
                "trials": [t.id for t in self.trials], "design": self.design.to_json()}


def _block(inner: bool) -> str:
    return "inner-speech" if inner else "no-inner-speech"


class SweepResults(LineJournal[Unit, Outcome]):
    """The results file: one line per finished trial (see the module's docstring)."""

    FORMAT = RESULTS_FORMAT
    VERSION = RESULTS_VERSION
    NOUN = "results file"
    WRITER = "sweep"
    START_OVER = "rerun with --fresh to start over, or give another --out"

    def __init__(self, path: Path, sweep: Sweep) -> None:
        super().__init__(path, sweep.header())
        self.sweep = sweep

    def _differences(self, found: dict[str, Any]) -> list[str]:
        if self._not_this_format(found):
            return [f"it is not a sweep's results file of version {RESULTS_VERSION}"]
        out = self._run_differences(found, ("mode",))
        found_design = found.get("design")
        design: dict[str, Any] = found_design if isinstance(found_design, dict) else {}
        for part in ("parameters", "settings", "seeds", "fixed"):
            if design.get(part) != self.header["design"][part]:
                out.append(f"its {part} differ")
        return out

    def _entry(self, unit: Unit, outcome: Outcome) -> dict[str, Any]:
        setting, seed, inner, index = unit
        return {"setting": setting, "params": dict(self.sweep.design.settings[setting]), "seed": seed,
                "block": _block(inner), "index": index, "id": self.sweep.trials[index].id, "result": outcome.to_json()}

    def _decode(self, entry: dict[str, Any]) -> tuple[Unit, Outcome]:
        design, trials = self.sweep.design, self.sweep.trials
        setting, seed, index = entry["setting"], entry["seed"], entry["index"]
        if not (isinstance(setting, int) and 0 <= setting < len(design.settings)):
            raise ValueError(f"setting {setting!r} is not in this design")
        if seed not in design.seeds:
            raise ValueError(f"seed {seed!r} is not in this design")
        if not (isinstance(index, int) and 0 <= index < len(trials)) or entry["id"] != trials[index].id:
            raise ValueError(f"trial {entry['id']!r} at position {index} is not in this protocol")
        if entry["block"] not in (_block(True), _block(False)):
            raise ValueError(f"no block {entry['block']!r}")
        return (setting, seed, entry["block"] == _block(True), index), Outcome.from_json(entry["result"])


def default_out(sweep: Sweep) -> Path:
    """Where a sweep without --out keeps its files: in the user's cache ($XDG_CACHE_HOME,
    ~/.cache), innerspeech/sweeps/NAME-HASH for the domain directory NAME (HASH: of its absolute
    path and the sweep's configuration), so that the same command finds them again."""
    domain = Path(sweep.source).resolve()
    configuration = json.dumps([str(domain), sweep.mode, [t.id for t in sweep.trials], sweep.design.to_json()])
    key = hashlib.sha256(configuration.encode()).hexdigest()[:12]
    cache = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache")
    return cache / "innerspeech" / "sweeps" / f"{domain.name or 'sweep'}-{key}"


# ---------------------------------------------------------------------------------- a worker

# A worker process keeps the tables it was handed and the runners it made: the trials of one
# (setting, seed) share a runner (which caches the setting's poses and each block's tables).
_TABLES: dict[str, dict[str, Any]] = {}
_RUNNERS: OrderedDict[tuple[Any, ...], TrialRunner] = OrderedDict()
_RUNNERS_KEPT = 16


def _runner(source_hash: str, tables_box: list[Any], mode: str, sgp: Setting, seed: int) -> TrialRunner:
    import ray

    from runtime.scene_from_domain import scene_spec

    key = (source_hash, mode, sgp, seed)
    runner = _RUNNERS.get(key)
    if runner is None:
        if source_hash not in _TABLES:
            _TABLES.clear()  # a worker serves one sweep at a time
            _TABLES[source_hash] = ray.get(tables_box[0])
        tables = _TABLES[source_hash]
        runner = TrialRunner(tables, scene_spec(tables["DOMAIN"]), mode=mode, seed=seed, sgp=sgp)
        _RUNNERS[key] = runner
        if len(_RUNNERS) > _RUNNERS_KEPT:
            _RUNNERS.popitem(last=False)
    _RUNNERS.move_to_end(key)
    return runner


def run_unit(source_hash: str, tables_box: list[Any], mode: str, sgp: Setting, seed: int, spec: TrialSpec,
             inner: bool) -> dict[str, Any]:
    """One trial, in a Ray worker: its Outcome as JSON, or {"domain_error": message} when the
    domain itself cannot run (every trial would meet it). The tables come boxed in a list so
    that Ray hands the reference over instead of the tables each time."""
    try:
        result = run_trial(_runner(source_hash, tables_box, mode, sgp, seed), spec, inner)
    except DomainError as error:
        return {"domain_error": str(error)}
    return Outcome(result.success, result.td_ms, result.te_ms, result.transparent, result.error,
                   result.verdict.reason).to_json()


# ---------------------------------------------------------------------------------- Ray

class RayStartError(RuntimeError):
    """Ray could not be started or reached; the message says why."""


def start_ray(workers: int | None, address: str | None) -> None:
    """A local Ray of `workers` CPUs, or the cluster at `address`; quiet, no dashboard, no
    usage statistics sent anywhere."""
    os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
    # Ray's workers run at nice 15 by default, which on a machine doing anything else leaves a
    # sweep a few per cent of a core; the sweep is the user's own job, as `experiment` is.
    os.environ.setdefault("RAY_worker_niceness", "0")
    try:
        import ray
    except ImportError:
        raise RayStartError("Ray is not installed: pip install 'ray>=2.50,<3' (a dependency of this package)") \
            from None

    if address:
        _reachable(address)
    try:
        if address:
            ray.init(address=address, include_dashboard=False, logging_level=logging.ERROR, log_to_driver=False)
        else:
            # "local": a Ray of its own, even where `ray start` left a cluster running
            ray.init(address="local", num_cpus=workers or os.cpu_count() or 1, include_dashboard=False,
                     logging_level=logging.ERROR, log_to_driver=False)
    except (ConnectionError, RuntimeError, ValueError) as error:
        where = f"the Ray cluster at {address}" if address else "a local Ray"
        raise RayStartError(f"cannot start {where}: {error}") from None


def _reachable(address: str) -> None:
    """Refuse a HOST:PORT nothing listens on at once: Ray itself would keep trying for minutes."""
    host, _, port = address.removeprefix("ray://").rpartition(":")
    if not (host and port.isdigit()):
        return  # "auto", or a form Ray resolves itself
    try:
        socket.create_connection((host, int(port)), timeout=5).close()
    except OSError as error:
        raise RayStartError(f"cannot reach the Ray cluster at {address}: {error.strerror or error}") from None


def stop_ray() -> None:
    """Shut down the Ray this process started or joined, if it got that far."""
    ray = sys.modules.get("ray")
    if ray is not None:
        ray.shutdown()


def run_units(sweep: Sweep, todo: list[Unit], finished: Callable[[Unit, Outcome], None]) -> None:
    """Every unit of `todo` on the Ray started, each handed to `finished` as it completes. A
    bounded number is in flight at once, enough to keep every worker busy."""
    import ray
    from ray.exceptions import RayError

    task = ray.remote(num_cpus=1)(run_unit)
    box = [ray.put(sweep.tables)]
    source_hash = sweep.tables["SOURCE_HASH"]
    window = 2 * max(1, int(ray.cluster_resources().get("CPU", 1)))
    queue = iter(todo)
    pending: dict[Any, Unit] = {}

    def submit() -> None:
        while len(pending) < window:
            unit = next(queue, None)
            if unit is None:
                return
            setting, seed, inner, index = unit
            ref = task.remote(source_hash, box, sweep.mode, sweep.design.sgp(sweep.design.settings[setting]),
                                seed, sweep.trials[index], inner)
            pending[ref] = unit

    submit()
    while pending:
        ready, _ = ray.wait(list(pending), num_returns=1, timeout=1.0)
        for ref in ready:
            unit = pending.pop(ref)
            try:
                record = ray.get(ref)
            except RayError as error:  # the worker process died (a crash in the physics, memory)
                record = Outcome(False, 0, 0, False, f"the worker running it failed: {type(error).__name__}",
                                 "the trial was interrupted").to_json()
            if "domain_error" in record:
                raise DomainError(record["domain_error"])
            finished(unit, Outcome.from_json(record))
        submit()


# ---------------------------------------------------------------------------------- progress

class ProgressBar:
    """A plain-text bar on stderr: redrawn in place on a terminal, a line every tenth otherwise."""

    WIDTH = 30

    def __init__(self, total: int, done: int, stream: TextIO = sys.stderr) -> None:
        self.total, self.done, self.stream = total, done, stream
        self.first, self.started = done, time.perf_counter()
        self.tty = stream.isatty()
        self._shown_tenth = -1
        self._shown_at = 0.0

    def advance(self) -> None:
        self.done += 1
        self.show()

    def show(self, final: bool = False) -> None:
        now = time.perf_counter()
        tenth = 10 * self.done // max(1, self.total)
        if self.tty and not final and now - self._shown_at < 0.1 and self.done < self.total:
            return
        if not self.tty and tenth == self._shown_tenth and not final:
            return
        self._shown_tenth, self._shown_at = tenth, now
        filled = self.WIDTH * self.done // max(1, self.total)
        elapsed = now - self.started
        ran = self.done - self.first
        left = f", ~{_duration(elapsed / ran * (self.total - self.done))} left" if ran and self.done < self.total else ""
        line = (f"sweep [{'#' * filled}{'.' * (self.WIDTH - filled)}] {self.done}/{self.total} trials "
                f"{100 * self.done // max(1, self.total)}%  {_duration(elapsed)}{left}")
        self.stream.write(f"\r{line}\x1b[K" if self.tty else f"{line}\n")
        if self.tty and (final or self.done == self.total):
            self.stream.write("\n")
        self.stream.flush()


def _duration(seconds: float) -> str:
    minutes, secs = divmod(int(seconds), 60)
    return f"{minutes}m{secs:02d}s" if minutes else f"{seconds:.1f}s"


# ---------------------------------------------------------------------------------- the command

def _fail(message: str) -> int:
    print(f"innerspeech: {message}", file=sys.stderr)
    return 1


def _count(n: int, what: str) -> str:
    return f"{n} {what}{'s' if n != 1 else ''}"


def _design(args: argparse.Namespace) -> Design:
    """The design from --grid or --design, the command line's values over the file's."""
    if args.design:
        design = read_design(args.design)
    else:
        design = grid_design(args.grid, 1)
    return Design(design.parameters, design.settings,
                  tuple(range(args.seeds)) if args.seeds else design.seeds, design.fixed,
                  args.fit or design.fit, args.trials or design.trials, args.mode or design.mode or "kinematic")


def main(args: argparse.Namespace) -> int:
    from runtime.domain_cli import open_domain
    from runtime.sweep_report import write_summary

    references: dict[str, Figures] | None
    try:
        design = _design(args)
        references = read_references(design.fit) if design.fit not in (None, FIT_DOMAIN) else None
    except DiagnosticError as error:
        print(error.render(), file=sys.stderr)
        return 1
    args.trials = design.trials
    tables = open_domain(args)
    if tables is None:
        return 1
    trials = tuple(TrialSpec.from_domain(t) for t in tables["DOMAIN"]["trials"])
    if not trials:
        return _fail(f"{args.source}: the protocol has no trials")
    if design.fit == FIT_DOMAIN:
        references = tables["DOMAIN"].get("references") or None
        if references is None:
            return _fail(f"--fit domain: {args.source} has no (reference-results ...) forms to fit to")
    sweep = Sweep(str(args.source), tables, design, design.mode or "kinematic", trials)
    out = Path(args.out) if args.out else default_out(sweep)
    results = SweepResults(out / "results.jsonl", sweep)
    try:
        done = results.open(resume=not args.fresh)
    except JournalError as error:
        return _fail(str(error))
    units = sweep.units()
    todo = [u for u in units if u not in done]
    print(f"sweep of {args.source}: {_count(len(design.settings), 'setting')} x {_count(len(design.seeds), 'seed')} "
          f"x 2 blocks x {_count(len(trials), 'trial')} = {len(units)} trials ({sweep.mode}); results in {results.path}"
          + (f"; {len(units) - len(todo)} done before" if len(todo) < len(units) else ""), file=sys.stderr, flush=True)
    status = _run(sweep, todo, done, results, args, len(units)) if todo else 0
    results.close()
    if status:
        return status
    return write_summary(sweep, done, references, out)


def _run(sweep: Sweep, todo: list[Unit], done: dict[Unit, Outcome], results: SweepResults,
         args: argparse.Namespace, total: int) -> int:
    """The units not done yet, on Ray; `done` gains each as it is written. 0, or the exit status."""
    bar: ProgressBar | None = None

    def finished(unit: Unit, outcome: Outcome) -> None:
        results.add(unit, outcome)
        done[unit] = outcome
        if bar is not None:
            bar.advance()

    started = time.perf_counter()
    try:
        start_ray(args.workers, args.address)
        ready = time.perf_counter()
        bar = ProgressBar(total, total - len(todo))
        bar.show()
        run_units(sweep, todo, finished)
    except RayStartError as error:
        return _fail(str(error))
    except DomainError as error:
        return _fail(str(error))
    except JournalError as error:
        return _fail(f"{error}; the trials finished before are in it: rerun once it can be written")
    except KeyboardInterrupt:
        print(f"\ninnerspeech: interrupted after {len(done)} of {total} trials; rerun the same command to finish "
              f"(results: {results.path})", file=sys.stderr)
        return 130
    finally:
        stop_ray()
    print(f"ran {len(todo)} trials in {time.perf_counter() - ready:.1f} s (Ray started in {ready - started:.1f} s)",
          file=sys.stderr)
    return 0
