"""Both blocks of a domain's protocol — with and without inner speech — and their measures:
RI = T_s / N, the mean t_d and t_e, and the number of transparent trials.

Every trial starts from a fresh model. A trial's initial context is declarative knowledge
(where each object is, which arm works); ACT-R cannot retract a chunk, so carrying one model
across trials would leave it holding the previous contexts' facts as well. Within a trial,
base-level learning works as in a session: a chain chosen once is more active the next time.
"""
from __future__ import annotations

import hashlib
import json
import os
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any, BinaryIO, Generic, TypeVar

from runtime.scene_from_domain import DomainError
from runtime.trial import TrialResult, TrialRunner, TrialSpec


@dataclass
class Block:
    inner_speech: bool
    results: list[TrialResult]

    @property
    def n(self) -> int:
        return len(self.results)

    @property
    def ts(self) -> int:
        return sum(r.success for r in self.results)

    @property
    def ri(self) -> float:
        return self.ts / self.n if self.n else 0.0

    @property
    def td_mean_ms(self) -> float:
        return sum(r.td_ms for r in self.results) / self.n if self.n else 0.0

    @property
    def te_mean_ms(self) -> float:
        return sum(r.te_ms for r in self.results) / self.n if self.n else 0.0

    @property
    def tr_true(self) -> int:
        return sum(r.transparent for r in self.results)

    def to_json(self) -> dict[str, Any]:
        return {"inner_speech": self.inner_speech, "N": self.n, "Ts": self.ts, "RI": round(self.ri, 4),
                "td_mean_ms": round(self.td_mean_ms, 1), "te_mean_ms": round(self.te_mean_ms, 1),
                "tr_true": self.tr_true, "trials": [r.to_json() for r in self.results]}


Progress = Callable[[bool, int, int, TrialResult], None]
# (inner_speech, position of the trial in the protocol, 0-based) -> its result
Key = tuple[bool, int]


def run_trial(runner: TrialRunner, spec: TrialSpec, inner_speech: bool) -> TrialResult:
    """One trial of a block. A trial whose body or model fails is recorded as interrupted; a
    domain error (a layout the body cannot make) is raised, since every trial would meet it."""
    try:
        return runner.run(spec, inner_speech)
    except DomainError:
        raise
    except Exception as exc:  # the body failed outside the model's run
        return TrialResult.failed(spec, inner_speech, f"{type(exc).__name__}: {exc}")


def run_blocks(runner: TrialRunner, trials: list[TrialSpec], progress: Progress | None = None,
               done: dict[Key, TrialResult] | None = None,
               finished: Callable[[Key, TrialResult], None] | None = None) -> list[Block]:
    """Both blocks. A trial in `done` is taken as it is (a resumed experiment), any other is
    run (`run_trial`: a failing trial is recorded and the block goes on, a domain error stops
    everything) and handed to `finished` (the journal) before `progress`."""
    done = done or {}
    blocks = []
    for inner_speech in (True, False):
        results = []
        for i, spec in enumerate(trials, 1):
            key = (inner_speech, i - 1)
            result = done.get(key)
            if result is None:
                result = run_trial(runner, spec, inner_speech)
                if finished is not None:
                    finished(key, result)
                if progress is not None:
                    progress(inner_speech, i, len(trials), result)
            results.append(result)
        blocks.append(Block(inner_speech, results))
    return blocks


def experiment_json(blocks: list[Block]) -> dict[str, Any]:
    return {"blocks": [b.to_json() for b in blocks]}


# ---------------------------------------------------------------------- the journal

JOURNAL_FORMAT = "innerspeech-experiment-journal"
JOURNAL_VERSION = 1


class JournalError(RuntimeError):
    """The journal cannot be read for this experiment, or cannot be written; the message says why."""


def journal_path(json_out: str | None, report: str | None, source: str) -> Path:
    """Where an experiment journals its trials: OUT.trials.jsonl beside --json OUT, else
    DIR/trials.jsonl in --report DIR, else, in the user's cache ($XDG_CACHE_HOME, ~/.cache),
    innerspeech/experiments/NAME-HASH.trials.jsonl for the domain directory NAME (HASH: of its
    absolute path), so that a bare `experiment DIR` leaves nothing where it was run."""
    if json_out:
        return Path(json_out + ".trials.jsonl")
    if report:
        return Path(report) / "trials.jsonl"
    domain = Path(source).resolve()
    cache = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache")
    key = hashlib.sha256(str(domain).encode()).hexdigest()[:12]
    return cache / "innerspeech" / "experiments" / f"{domain.name or 'experiment'}-{key}.trials.jsonl"


K = TypeVar("K")
V = TypeVar("V")


class LineJournal(Generic[K, V]):
    """Results written one JSON line each, synced as soon as each is known, after a header line
    naming the configuration that produced them; read back to go on where a run stopped. A
    subclass says what its header must match (`_differences`) and how an entry is written and
    read (`_entry`, `_decode`: ValueError, KeyError or TypeError for a line that is not one)."""

    FORMAT = JOURNAL_FORMAT
    VERSION = JOURNAL_VERSION
    NOUN = "journal"           # what the messages call the file
    WRITER = "experiment"      # "written by another ..."
    START_OVER = "rerun without --resume to start over"

    def __init__(self, path: Path, header: dict[str, Any]) -> None:
        self.path = path
        self.header = {"format": self.FORMAT, "version": self.VERSION, **header}
        self._file: BinaryIO | None = None
        self._keep = 0

    def _differences(self, found: dict[str, Any]) -> list[str]:
        raise NotImplementedError

    def _entry(self, key: K, value: V) -> dict[str, Any]:
        raise NotImplementedError

    def _decode(self, entry: dict[str, Any]) -> tuple[K, V]:
        raise NotImplementedError

    def _not_this_format(self, found: dict[str, Any]) -> bool:
        return found.get("format") != self.FORMAT or found.get("version") != self.VERSION

    def _run_differences(self, found: dict[str, Any], settings: tuple[str, ...]) -> list[str]:
        """How a header found differs from this run's in what both kinds of journal record: the
        compiled sources, the run's `settings`, and (when nothing else differs) the trials."""
        out = []
        if found.get("source_hash") != self.header["source_hash"]:
            out.append("the domain's sources or its protocol differ")
        for key in settings:
            if found.get(key) != self.header[key]:
                out.append(f"its {key} is {found.get(key)!r}, not {self.header[key]!r}")
        if found.get("trials") != self.header["trials"] and not out:
            out.append("its trials differ")
        return out

    def read(self) -> dict[K, V]:
        """The entries already written. A last line cut short (the run was killed while writing
        it) is dropped; a file of another configuration is refused."""
        try:
            data = self.path.read_bytes()
        except FileNotFoundError:
            return {}
        except OSError as exc:
            raise JournalError(f"cannot read the {self.NOUN} {self.path}: {exc.strerror or exc}") from None
        # only lines ended by a newline count: a tail without one was cut short while being
        # written (that entry is made again)
        complete, newline, _ = data.rpartition(b"\n")
        lines = complete.split(b"\n") if newline else []
        if not lines or not lines[0].strip():
            raise JournalError(f"{self.path} has no header line: {self.START_OVER}")
        done: dict[K, V] = {}
        for number, raw in enumerate(lines, 1):
            if not raw.strip():
                continue
            try:
                entry = json.loads(raw)
                if not isinstance(entry, dict):
                    raise ValueError("not a JSON object")
                if number == 1:
                    differences = self._differences(entry)
                    if differences:
                        start_over = self.START_OVER[0].upper() + self.START_OVER[1:]
                        raise JournalError(f"{self.path} was written by another {self.WRITER}: "
                                           f"{'; '.join(differences)}. {start_over} "
                                           f"(the {self.NOUN} is then replaced)")
                    continue
                key, value = self._decode(entry)
                done[key] = value
            except JournalError:
                raise
            except (ValueError, KeyError, TypeError) as exc:
                raise JournalError(f"{self.path}:{number}: not a {self.NOUN} entry ({exc}); "
                                   f"{self.START_OVER}") from None
        self._keep = len(complete) + 1
        return done

    def open(self, resume: bool) -> dict[K, V]:
        """Start the file (resume: go on with the one there); returns the entries done."""
        done: dict[K, V] = {}
        self._keep = 0
        if resume:
            done = self.read()
        try:
            if resume and self._keep:
                self._file = open(self.path, "r+b")
                self._file.truncate(self._keep)
                self._file.seek(self._keep)
            else:
                self.path.parent.mkdir(parents=True, exist_ok=True)
                self._file = open(self.path, "wb")
                self._write(self.header)
        except OSError as exc:
            raise JournalError(f"cannot write the {self.NOUN} {self.path}: {exc.strerror or exc}") from None
        return done

    def add(self, key: K, value: V) -> None:
        try:
            self._write(self._entry(key, value))
        except OSError as exc:
            raise JournalError(f"cannot write the {self.NOUN} {self.path}: {exc.strerror or exc}") from None

    def _write(self, entry: dict[str, Any]) -> None:
        if self._file is None:
            raise ValueError(f"the {self.NOUN} {self.path} is not open")
        self._file.write(json.dumps(entry, separators=(",", ":")).encode() + b"\n")
        self._file.flush()
        os.fsync(self._file.fileno())

    def close(self) -> None:
        if self._file is not None:
            try:
                self._file.close()
            except OSError:
                pass
            self._file = None


class Journal(LineJournal[Key, TrialResult]):
    """An experiment's journal: one line per finished trial after the header

        {"format": "innerspeech-experiment-journal", "version": 1, "domain": DIR,
         "source_hash": SHA256, "seed": N, "mode": M, "trials": [ID...]}
        {"block": "inner-speech"|"no-inner-speech", "index": I, "id": ID, "result": RECORD}

    RECORD is `TrialResult.to_record()`: the trial's JSON entry and what the report needs."""

    def _differences(self, found: dict[str, Any]) -> list[str]:
        if self._not_this_format(found):
            return [f"it is not an experiment journal of version {JOURNAL_VERSION}"]
        return self._run_differences(found, ("seed", "mode"))

    def _decode(self, entry: dict[str, Any]) -> tuple[Key, TrialResult]:
        ids = self.header["trials"]
        index, inner = entry["index"], entry["block"] == "inner-speech"
        if not (isinstance(index, int) and 0 <= index < len(ids)) or entry["id"] != ids[index]:
            raise ValueError(f"trial {entry['id']!r} at position {index} is not in this protocol")
        return (inner, index), TrialResult.from_record(entry["result"])

    def _entry(self, key: Key, result: TrialResult) -> dict[str, Any]:
        inner, index = key
        return {"block": "inner-speech" if inner else "no-inner-speech", "index": index,
                "id": result.spec.id, "result": result.to_record()}
