"""The experiment's report: a Markdown page with the paper's Table 5 beside ours, what
explains each difference (computed from the trials), a transcript of every trial, and
pictures — RI and tr per block, and a timeline of each trial."""
from __future__ import annotations

from pathlib import Path
from statistics import mean
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from runtime.body.base import describe_moves  # noqa: E402
from runtime.experiment import Block  # noqa: E402
from runtime.trial import ROBOT_SPEECH, TrialResult  # noqa: E402

_BLOCK_KEY = {True: "INNER-SPEECH", False: "NO-INNER-SPEECH"}
_ROWS = (("partner", "partner"), ("robot", "inner"), ("robot", "overt"), ("robot", "log"))
_COLOURS = {"partner": "#4c72b0", "inner": "#dd8452", "overt": "#c44e52", "log": "#8c8c8c", "action": "#55a868"}


def _label(inner: bool) -> str:
    return "with inner speech" if inner else "without inner speech"


def _seconds(ms: float) -> str:
    return f"{ms / 1000:.1f} s"


def _table(blocks: list[Block], references: dict[str, Any]) -> list[str]:
    rows = ["| block | source | N | T_s | RI | mean t_d | mean t_e | tr (TRUE) |", "|---|---|---|---|---|---|---|---|"]
    for block in blocks:
        rows.append(f"| {_label(block.inner_speech)} | this run | {block.n} | {block.ts} | {block.ri:.3f} | "
                    f"{_seconds(block.td_mean_ms)} | {_seconds(block.te_mean_ms)} | {block.tr_true} |")
        ref = references.get(_BLOCK_KEY[block.inner_speech])
        if ref:
            rows.append(f"| {_label(block.inner_speech)} | {ref.get('source', 'reference')} | {ref['n']} | {ref['ts']} | "
                        f"{ref['ri']:.3f} | {_seconds(ref['td-ms'])} | {_seconds(ref['te-ms'])} | {ref['tr']} |")
    return rows


def _speech_before_motion(result: TrialResult) -> tuple[int, float]:
    first = result.actions[0]["t"] if result.actions else result.end_s
    said = [line for line in result.lines if line.kind in ROBOT_SPEECH and line.t < first]
    return len(said), first


def _differences(blocks: list[Block], references: dict[str, Any]) -> list[str]:
    out = []
    for block in blocks:
        ref = references.get(_BLOCK_KEY[block.inner_speech], {})
        failed = [r for r in block.results if not r.success]
        reasons: dict[str, list[int]] = {}
        for r in failed:
            reasons.setdefault(r.verdict.reason, []).append(r.spec.id)
        why = "; ".join(f"{reason} (trial{'s' * (len(ids) > 1)} {', '.join(map(str, ids))})"
                        for reason, ids in sorted(reasons.items(), key=lambda kv: kv[1]))
        turns = [_speech_before_motion(r) for r in block.results]
        conflicts = [r for r in block.results if r.conflicts_ms]
        opaque = [r.spec.id for r in block.results if not r.transparent]
        out.append(f"### {_label(block.inner_speech).capitalize()}")
        out.append("")
        ri_ref = f" (paper: {ref['ri']:.3f})" if ref else ""
        out.append(f"- **RI {block.ri:.3f}{ri_ref}.** {len(failed)} of {block.n} trials failed"
                   + (f": {why}." if failed else "."))
        te_ref = f" against the paper's {_seconds(ref['te-ms'])}" if ref else ""
        out.append(f"- **t_e {_seconds(block.te_mean_ms)}{te_ref}.** Before its first motion the robot said on average "
                   f"{mean(t[0] for t in turns):.1f} sentences. Times here are model seconds: ACT-R's articulation time "
                   f"for each sentence, its retrieval latencies and 50 ms per production, and the duration of the "
                   f"time-parameterised trajectories; the paper's were wall-clock times on Pepper, with speech "
                   f"synthesis, recognition and the ROS routines in the loop.")
        td_ref = f" (paper's block mean {_seconds(ref['td-ms'])})" if ref else ""
        if conflicts:
            td = mean(ms for r in conflicts for ms in r.conflicts_ms)
            out.append(f"- **t_d {_seconds(block.td_mean_ms)}{td_ref}.** {len(conflicts)} trials met a conflict; "
                       f"resolving one took {_seconds(td)} on average, the robot's turns and the partner's answers "
                       f"included" + (" — the routines decide on the spot, without reasoning" if td == 0 else "")
                       + f". The mean is over all {block.n} trials, as in the paper.")
        else:
            out.append(f"- **t_d 0 s{td_ref}.** No conflict rule fired in this block.")
        tr_ref = f" (paper: {ref['tr']})" if ref else ""
        out.append(f"- **tr {block.tr_true}{tr_ref}.** "
                   + (f"Not transparent: trials {', '.join(map(str, opaque))} — a decision took effect before the "
                      f"robot said anything about it." if opaque else "Every decision was spoken before it took effect."))
        out.append("")
    return out


def _transcript(result: TrialResult) -> list[str]:
    mark = "ok" if result.success else "failed"
    lines = [f"#### Trial {result.spec.id} ({_label(result.inner_speech)}) — context {result.spec.context}: {mark}",
             "", f"Task judged: {result.verdict.task} — {result.verdict.reason}. t_d {result.td_ms} ms, "
             f"t_e {result.te_ms} ms, transparent: {result.transparent}.", "", "```"]
    entries = [(line.t, "partner" if line.speaker == "partner" else f"robot ({line.kind})", line.text)
               for line in result.lines]
    for action in result.actions:
        state = "done" if action["executed"] else f"refused: {action['reason']}"
        moves = describe_moves(action.get("base_moves") or [])
        entries.append((action["t"], "body", f"{action['verb']} {action['object']} {action['target'] or ''} "
                                             f"with the {action['arm']} arm{moves}, {action['duration_s']:.2f} s: "
                                             f"{state}"))
    lines += [f"{t:8.3f}  {who:15} {text}" for t, who, text in sorted(entries, key=lambda e: e[0])]
    lines += ["```", ""]
    return lines


def _bars(blocks: list[Block], references: dict[str, Any], path: Path) -> None:
    """RI and tr per block, this run's bar beside the paper's where the domain gives it."""
    fig, axes = plt.subplots(1, 2, figsize=(8, 3.4))
    labels = [_label(b.inner_speech) for b in blocks]
    refs = [references.get(_BLOCK_KEY[b.inner_speech]) for b in blocks]
    width = 0.38 if any(refs) else 0.6
    for ax, title, ours, theirs, top in (
            (axes[0], "robustness RI", [b.ri for b in blocks], [r and r["ri"] for r in refs], 1.0),
            (axes[1], "transparent trials tr", [b.tr_true for b in blocks], [r and r["tr"] for r in refs],
             max(b.n for b in blocks) or 1)):
        xs = range(len(blocks))
        shift = width / 2 if any(refs) else 0.0
        bars = ax.bar([x - shift for x in xs], ours, width, color="#dd8452", label="this run")
        ax.bar_label(bars, fmt="%.3g", fontsize=7)
        if any(refs):
            known = [(x, v) for x, v in zip(xs, theirs) if v is not None]
            paper = ax.bar([x + shift for x, _ in known], [v for _, v in known], width, color="#4c72b0",
                           label="paper")
            ax.bar_label(paper, fmt="%.3g", fontsize=7)
        ax.set_xticks(list(xs), labels)
        ax.set_ylim(0, top * 1.12)
        ax.set_title(title)
        ax.tick_params(axis="x", labelsize=8)
        ax.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def _short(text: str, limit: int = 26) -> str:
    return text if len(text) <= limit else text[:limit - 1].rstrip() + "…"


def _action_words(action: dict[str, Any]) -> str:
    """What the body did, as a bar's label says it."""
    moves = len(action.get("base_moves") or [])
    base = f", base moved {moves}×" if moves else ""
    return f"{action['verb']} {action['object']} ({action['arm'] or 'no'} arm{base})"


def timeline(result: TrialResult, path: Path) -> None:
    """One row per speaker and kind of speech and one for the body; each bar is labelled
    with what was said or done, shortened, its rows alternating above and below so that
    neighbours do not overlap."""
    fig, ax = plt.subplots(figsize=(12, 3.2))
    rows = [f"{s} {k}" if s == "robot" else s for s, k in _ROWS] + ["body"]
    bars: list[tuple[int, float, float, str, str]] = []
    for y, (speaker, kind) in enumerate(_ROWS):
        bars += [(y, line.t, max(line.duration_s, 0.1), _COLOURS[kind], line.text)
                 for line in result.lines if line.speaker == speaker and line.kind == kind]
    bars += [(len(_ROWS), a["t"], max(a["duration_s"], 0.1), _COLOURS["action"] if a["executed"] else "#000000",
              _action_words(a)) for a in result.actions]
    for k, (y, left, width, colour, text) in enumerate(sorted(bars, key=lambda b: (b[0], b[1]))):
        ax.barh(y, width, left=left, color=colour, height=0.5, edgecolor="white", linewidth=0.5)
        ax.text(left, y + (0.42 if k % 2 else -0.42), _short(text), fontsize=6, va="center", ha="left",
                clip_on=True)
    ax.set_yticks(range(len(rows)), rows, fontsize=8)
    ax.set_ylim(-0.8, len(rows) - 0.2)
    ax.set_xlabel("model time (s)")
    ax.set_title(f"trial {result.spec.id} {_label(result.inner_speech)}: \"{result.spec.say}\"", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def write_report(blocks: list[Block], domain: dict[str, Any], directory: Path, settings: str) -> Path:
    directory.mkdir(parents=True, exist_ok=True)
    (directory / "timelines").mkdir(exist_ok=True)
    references = domain.get("references") or {}
    _bars(blocks, references, directory / "ri_tr.png")
    text = ["# Experiment report", "", settings, "",
            "Each trial starts from a fresh model: a trial's initial context (where each object is, the robot's "
            "state) is declarative knowledge, and ACT-R cannot retract a chunk, so one model carried across the "
            "block would also hold every earlier context's facts. The body is reset to the context's table "
            "before each trial.", "", "## Table 5", ""]
    text += _table(blocks, references)
    text += ["", "![RI and tr per block](ri_tr.png)", "", "## What explains the differences", ""]
    text += _differences(blocks, references)
    text += ["## Trials", ""]
    for block in blocks:
        for result in block.results:
            picture = f"timelines/trial-{result.spec.id:02d}-{'inner' if block.inner_speech else 'off'}.png"
            timeline(result, directory / picture)
            text += _transcript(result) + [f"![timeline]({picture})", ""]
    path = directory / "report.md"
    path.write_text("\n".join(text), encoding="utf-8")
    return path
