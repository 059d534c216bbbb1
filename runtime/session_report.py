"""`innerspeech sessions DIR`: the protocol's sessions, each run with inner speech and without
(the routines keep nothing from one command to the next), reported like the paper's Table 5
plus what a session adds: the questions the robot asked at each command (they fall as it
internalises what the partner wants), t_d and success per command. Trials are judged from
the physics as in the experiment (runtime.judge)."""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from statistics import mean
from typing import Any

from runtime.experiment import Block
from runtime.session import questions, run_session
from runtime.trial import TrialResult, TrialRunner

BLOCKS = (True, False)


@dataclass
class SessionRun:
    session: dict[str, Any]
    blocks: list[Block]  # with inner speech, then without

    def questions(self, inner_speech: bool) -> list[int]:
        return [questions(r) for r in self.block(inner_speech).results]

    def block(self, inner_speech: bool) -> Block:
        return next(b for b in self.blocks if b.inner_speech == inner_speech)

    def first_and_again(self, inner_speech: bool) -> tuple[float, float]:
        """Mean questions per command the first time the partner asks for something, and when
        they ask for it again: what internalising the partner's answers changes."""
        seen: set[str] = set()
        first: list[int] = []
        again: list[int] = []
        for result in self.block(inner_speech).results:
            request = " ".join(result.spec.say.lower().split())
            (again if request in seen else first).append(questions(result))
            seen.add(request)
        return (mean(first) if first else 0.0), (mean(again) if again else 0.0)

    def to_json(self) -> dict[str, Any]:
        return {"id": self.session["id"], "context": self.session["context"], "partner": self.session["partner"],
                "blocks": [{**{k: v for k, v in b.to_json().items() if k != "trials"},
                            "questions": self.questions(b.inner_speech),
                            "questions_first_again": [round(q, 3) for q in self.first_and_again(b.inner_speech)],
                            "commands": [_command_json(r) for r in b.results]} for b in self.blocks]}


def _command_json(result: TrialResult) -> dict[str, Any]:
    return {**result.to_json(), "questions": questions(result)}


def run_sessions(runner: TrialRunner) -> list[SessionRun]:
    return [SessionRun(s, [Block(inner, run_session(runner, s, inner)) for inner in BLOCKS])
            for s in runner.domain["sessions"]]


def sessions_json(runs: list[SessionRun]) -> dict[str, Any]:
    return {"sessions": [run.to_json() for run in runs]}


def _label(inner: bool) -> str:
    return "with inner speech" if inner else "without inner speech"


def _session_lines(run: SessionRun) -> list[str]:
    s = run.session
    out = [f"## Session {s['id']} (context {s['context']}, partner {(s['partner'] or 'partner').lower()})", "",
           "| block | N | T_s | RI | mean t_d | mean t_e | tr (TRUE) | questions | per command: asked first → again |",
           "|---|---|---|---|---|---|---|---|---|"]
    for block in run.blocks:
        first, again = run.first_and_again(block.inner_speech)
        out.append(f"| {_label(block.inner_speech)} | {block.n} | {block.ts} | {block.ri:.3f} | "
                   f"{block.td_mean_ms / 1000:.1f} s | {block.te_mean_ms / 1000:.1f} s | {block.tr_true} | "
                   f"{sum(run.questions(block.inner_speech))} | {first:.2f} → {again:.2f} |")
    out += ["", "| # | the partner says | questions (with / without) | t_d (with / without) | "
                "success (with / without) |", "|---|---|---|---|---|"]
    with_, without = (run.block(inner).results for inner in BLOCKS)
    for i, (a, b) in enumerate(zip(with_, without), 1):
        out.append(f"| {i} | {a.spec.say} | {questions(a)} / {questions(b)} | {a.td_ms / 1000:.1f} s / "
                   f"{b.td_ms / 1000:.1f} s | {'yes' if a.success else 'no'} / {'yes' if b.success else 'no'} |")
    out += ["", "Transcript with inner speech:", "", "```"]
    for i, result in enumerate(with_, 1):
        out.append(f"-- command {i}: {'success' if result.success else 'failure'}: {result.verdict.reason}")
        out += [f"{line.t:8.2f}  {line.kind:8} {line.text}" for line in result.lines]
    return out + ["```", ""]


def write_session_report(runs: list[SessionRun], directory: Path, settings: str) -> Path:
    directory.mkdir(parents=True, exist_ok=True)
    text = ["# Session report", "", settings, ""]
    for run in runs:
        text += _session_lines(run)
    path = directory / "sessions.md"
    path.write_text("\n".join(text), encoding="utf-8")
    return path
