"""A sweep's summary: for each parameter setting and block, the experiment's measures — RI, tr,
t_d, t_e, as `innerspeech experiment` reports them — as mean and spread (sample standard
deviation) over the seeds; the ranking of the settings by their distance to reference figures
(`--fit`); printed, and written to OUT/summary.json, OUT/summary.md and a plot per measure
against each swept parameter (OUT/ri-vs-rt.png ...).

Everything is computed from the results sorted by unit, so the summary is the same whatever
the number of workers and the order the trials finished in.

The distance to a reference (the paper's Table 5, say) is the mean, over the measures and
blocks the reference gives, of the squared relative error (x - r)² / r², each measure taken
as the reference states it: RI, tr as a fraction of the block's trials, mean t_d and t_e in
milliseconds. A reference value near zero would make any difference infinite; it counts as
at least 0.01 for the fractions and 100 ms for the times.
"""
from __future__ import annotations

import json
import statistics
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from runtime.sweep_design import Design, Figures, Setting, label

if TYPE_CHECKING:
    from runtime.sweep import Outcome, Sweep, Unit

SUMMARY_FORMAT = "innerspeech-sweep-summary"


@dataclass(frozen=True)
class Measure:
    key: str         # in summary.json
    title: str       # in tables and plots
    reference: str   # the reference-results keyword it compares with
    floor: float     # the least reference value a relative error divides by
    seconds: bool    # held in ms, shown in s


MEASURES = (Measure("RI", "RI", "ri", 0.01, False), Measure("tr", "tr", "tr", 0.01, False),
            Measure("td_ms", "t_d", "td-ms", 100.0, True), Measure("te_ms", "t_e", "te-ms", 100.0, True))
BLOCK_KEYS = {True: "INNER-SPEECH", False: "NO-INNER-SPEECH"}


@dataclass(frozen=True)
class Spread:
    mean: float
    sd: float | None  # None with one seed

    @classmethod
    def of(cls, values: list[float]) -> "Spread":
        return cls(statistics.fmean(values), statistics.stdev(values) if len(values) > 1 else None)

    def to_json(self) -> dict[str, float | None]:
        return {"mean": round(self.mean, 6), "sd": None if self.sd is None else round(self.sd, 6)}


@dataclass(frozen=True)
class BlockSummary:
    """One block of one setting over its seeds: each seed's measures, their mean and spread."""

    inner_speech: bool
    trials: int
    per_seed: dict[str, list[float]]  # measure key -> one value per seed, in the design's seed order
    interrupted: int

    def spread(self, key: str) -> Spread:
        return Spread.of(self.per_seed[key])

    def to_json(self) -> dict[str, Any]:
        return {"inner_speech": self.inner_speech, "N": self.trials, "interrupted": self.interrupted,
                **{m.key: self.spread(m.key).to_json() for m in MEASURES},
                "per_seed": {key: [round(v, 6) for v in values] for key, values in self.per_seed.items()}}


@dataclass(frozen=True)
class SettingSummary:
    setting: Setting
    blocks: tuple[BlockSummary, BlockSummary]

    def to_json(self) -> dict[str, Any]:
        return {"params": dict(self.setting), "blocks": [b.to_json() for b in self.blocks]}


def summarise(design: Design, trials: int, done: dict[Unit, Outcome]) -> list[SettingSummary]:
    """Each setting's blocks, from every unit of the design (all of them in `done`)."""
    out = []
    for s, setting in enumerate(design.settings):
        blocks = []
        for inner in (True, False):
            per_seed: dict[str, list[float]] = {m.key: [] for m in MEASURES}
            interrupted = 0
            for seed in design.seeds:
                outcomes = [done[(s, seed, inner, i)] for i in range(trials)]
                per_seed["RI"].append(sum(o.success for o in outcomes) / trials)
                per_seed["tr"].append(float(sum(o.transparent for o in outcomes)))
                per_seed["td_ms"].append(sum(o.td_ms for o in outcomes) / trials)
                per_seed["te_ms"].append(sum(o.te_ms for o in outcomes) / trials)
                interrupted += sum(o.error is not None for o in outcomes)
            blocks.append(BlockSummary(inner, trials, per_seed, interrupted))
        out.append(SettingSummary(setting, (blocks[0], blocks[1])))
    return out


# ---------------------------------------------------------------------------------- the fit

def _compared(block: BlockSummary, measure: Measure, figures: Figures) -> tuple[float, float]:
    """The block's mean and the reference's value of `measure`, tr both as fractions."""
    mean = block.spread(measure.key).mean
    reference = float(figures[measure.reference])
    if measure.key == "tr":
        return mean / block.trials, reference / float(figures["n"])
    return mean, reference


def distance(summary: SettingSummary, references: dict[str, Figures]) -> float:
    """The mean squared relative error over the measures of the blocks the reference gives."""
    errors = []
    for block in summary.blocks:
        figures = references.get(BLOCK_KEYS[block.inner_speech])
        if not figures:
            continue
        for measure in MEASURES:
            x, r = _compared(block, measure, figures)
            errors.append(((x - r) / max(abs(r), measure.floor)) ** 2)
    return statistics.fmean(errors) if errors else 0.0


def rank(summaries: list[SettingSummary], references: dict[str, Figures]) -> list[tuple[float, int]]:
    """(distance, setting's position) from the nearest; equal distances in the design's order."""
    return sorted((distance(s, references), i) for i, s in enumerate(summaries))


# ---------------------------------------------------------------------------------- rendering

def _value(measure: Measure, spread: Spread) -> str:
    scale, digits = (1000.0, 2) if measure.seconds else (1.0, 3 if measure.key == "RI" else 1)
    sd = "—" if spread.sd is None else f"{spread.sd / scale:.{digits}f}"
    return f"{spread.mean / scale:.{digits}f} ± {sd}"


def _header() -> list[str]:
    return ["setting", "block", *(f"{m.title}{' (s)' if m.seconds else ''}" for m in MEASURES)]


def _rows(summaries: list[SettingSummary]) -> list[list[str]]:
    rows = []
    for summary in summaries:
        for block in summary.blocks:
            rows.append([label(summary.setting), "with inner speech" if block.inner_speech else "without",
                         *(_value(m, block.spread(m.key)) for m in MEASURES)])
    return rows


def text_table(summaries: list[SettingSummary]) -> str:
    rows = [_header(), *_rows(summaries)]
    widths = [max(len(row[c]) for row in rows) for c in range(len(rows[0]))]
    return "\n".join("  ".join(cell.ljust(w) for cell, w in zip(row, widths)).rstrip() for row in rows)


def markdown(sweep: Sweep, summaries: list[SettingSummary], ranking: list[tuple[float, int]] | None,
             references: dict[str, Figures] | None) -> str:
    design = sweep.design
    fixed = f"; fixed: {label(design.fixed)}" if design.fixed else ""
    lines = [f"# Sweep of `{sweep.source}`", "",
             f"{len(design.settings)} settings of {' '.join(design.parameters) or 'no parameter'}{fixed}; "
             f"{len(design.seeds)} seeds ({', '.join(map(str, design.seeds[:10]))}"
             f"{' ...' if len(design.seeds) > 10 else ''}); {len(sweep.trials)} trials per block; {sweep.mode} "
             f"execution. Each cell: mean ± sample standard deviation over the seeds; tr is the number of "
             f"transparent trials of the block.", "",
             "| " + " | ".join(_header()) + " |", "|" + "---|" * len(_header())]
    lines += ["| " + " | ".join(row) + " |" for row in _rows(summaries)]
    if ranking is not None and references is not None:
        lines += ["", f"## Fit to {_reference_name(references)}", "",
                  "Distance: mean squared relative error over RI, tr/N, t_d and t_e of the blocks the reference "
                  "gives (see runtime/sweep_report.py).", "", "| rank | setting | distance |", "|---|---|---|"]
        lines += [f"| {n} | {label(summaries[i].setting)} | {d:.4f} |" for n, (d, i) in enumerate(ranking, 1)]
    return "\n".join(lines) + "\n"


def _reference_name(references: dict[str, Figures]) -> str:
    sources = sorted({str(f.get("source")) for f in references.values() if f.get("source")})
    return "; ".join(sources) if sources else "the reference results"


def plots(sweep: Sweep, summaries: list[SettingSummary], out: Path) -> list[Path]:
    """One PNG per measure and swept parameter: the measure against the parameter's values,
    error bars of one standard deviation, a line per block and combination of the others."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    written = []
    parameters = sweep.design.parameters
    for name in parameters:
        others = [p for p in parameters if p != name]
        for measure in MEASURES:
            figure, axes = plt.subplots(figsize=(6.4, 4.0))
            scale = 1000.0 if measure.seconds else 1.0
            for inner in (True, False):
                lines: dict[Setting, list[tuple[float, Spread]]] = {}
                for summary in summaries:
                    values = dict(summary.setting)
                    rest = tuple((p, values[p]) for p in others)
                    lines.setdefault(rest, []).append((values[name], summary.blocks[0 if inner else 1].spread(measure.key)))
                for rest, points in lines.items():
                    points.sort(key=lambda point: point[0])
                    tag = "with inner speech" if inner else "without"
                    axes.errorbar([x for x, _ in points], [s.mean / scale for _, s in points],
                                  yerr=[(s.sd or 0.0) / scale for _, s in points], marker="o" if inner else "s",
                                  linestyle="-" if inner else "--", capsize=3,
                                  label=f"{tag}{', ' + label(rest) if rest else ''}")
            axes.set_xlabel(name.lower())
            axes.set_ylabel(f"{measure.title}{' (s)' if measure.seconds else ''}")
            axes.set_title(f"{measure.title} against {name.lower()} (mean ± sd over {len(sweep.design.seeds)} seeds)")
            axes.legend(fontsize="small")
            path = out / f"{measure.title.replace('_', '').lower()}-vs-{name.lstrip(':').lower()}.png"
            figure.tight_layout()
            figure.savefig(path, dpi=100)
            plt.close(figure)
            written.append(path)
    return written


def summary_json(sweep: Sweep, summaries: list[SettingSummary], ranking: list[tuple[float, int]] | None,
                 references: dict[str, Figures] | None) -> dict[str, Any]:
    data: dict[str, Any] = {"format": SUMMARY_FORMAT, "version": 1, "domain": sweep.source,
                            "source_hash": sweep.tables["SOURCE_HASH"], "mode": sweep.mode,
                            "trials": [t.id for t in sweep.trials], **sweep.design.to_json(),
                            "summary": [s.to_json() for s in summaries]}
    if ranking is not None:
        data["fit"] = {"reference": references, "distance": "mean squared relative error over RI, tr/N, t_d, t_e",
                       "ranking": [{"params": dict(summaries[i].setting), "distance": round(d, 6)} for d, i in ranking]}
    return data


def write_summary(sweep: Sweep, done: dict[Unit, Outcome], references: dict[str, Figures] | None, out: Path) -> int:
    """Print the summary (and the fit's ranking) and write it into `out`; 0, or 1 when a file
    cannot be written (the results file keeps every trial)."""
    from compiler.build import write_atomic

    summaries = summarise(sweep.design, len(sweep.trials), done)
    ranking = rank(summaries, references) if references is not None else None
    print(text_table(summaries))
    if ranking is not None and references is not None:
        print(f"\nfit to {_reference_name(references)} (mean squared relative error over RI, tr/N, t_d, t_e):")
        width = max(len(label(s.setting)) for s in summaries)
        for n, (d, i) in enumerate(ranking, 1):
            print(f"{n:3d}. {label(summaries[i].setting).ljust(width)}  {d:.4f}")
    try:
        write_atomic(out / "summary.json", json.dumps(summary_json(sweep, summaries, ranking, references), indent=1) + "\n")
        write_atomic(out / "summary.md", markdown(sweep, summaries, ranking, references))
        pictures = plots(sweep, summaries, out)
    except OSError as error:
        print(f"innerspeech: cannot write the summary in {out}: {error.strerror or error}; every trial is in "
              f"{out / 'results.jsonl'}: rerun to write it again", file=sys.stderr)
        return 1
    print(f"wrote {out / 'summary.json'}, {out / 'summary.md'} and {len(pictures)} plots", file=sys.stderr)
    return 0

