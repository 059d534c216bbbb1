"""A sweep's design and summary without running it (issue 13): every bad --grid is one message
naming the option (exit 2), a bad sweep file every problem at its line and column (exit 1),
a good one the settings it says; the summary's means, spreads and the fit's ranking are the
figures the docstrings state."""
from __future__ import annotations

import math
import statistics
from pathlib import Path

import pytest

from dsl.errors import DiagnosticError
from runtime.cli import main
from runtime.sweep import Outcome, Sweep, SweepResults
from runtime.sweep_design import Design, GridError, grid_design, read_design, read_references
from runtime.sweep_report import distance, rank, summarise
from runtime.trial import TrialSpec

ROOT = Path(__file__).resolve().parents[2]
DOMAIN = ROOT / "domains" / "table_setting"
DATA = ROOT / "tests" / "data" / "sweeps"


@pytest.mark.parametrize("grid, message", [
    (":rt=", "--grid: :RT has no values: must be :NAME=V1,V2,... (e.g. :rt=-2,-1.5,-1), not :rt="),
    ("rt=-1", "--grid: must be :NAME=V1,V2,... (e.g. :rt=-2,-1.5,-1), not rt=-1"),
    (":rt", "--grid: must be :NAME=V1,V2,... (e.g. :rt=-2,-1.5,-1), not :rt"),
    (":rtt=-1", "--grid: unknown parameter :RTT (did you mean :TT or :RT"),
    (":rt=-1,low", "--grid: the value low of :RT is not a number (a sweep's values are numbers: :rt=-1,low)"),
    (":rt=-1,,0", "--grid: an empty value of :RT is not a number"),
    (":rt=inf", "--grid: the value inf of :RT is not a number"),
    (":lf=0.1,-0.5", "--grid: parameter :LF must be a non-negative number, not -0.5"),
    (":trace-detail=1", "--grid: parameter :TRACE-DETAIL must be "),
    (":rt=-1,-1.0", "--grid: the value -1.0 of :RT is given twice (in :rt=-1,-1.0)"),
])
def test_a_bad_grid_is_one_message_naming_the_option(capsys, grid, message):
    assert main(["sweep", str(DOMAIN), "--grid", grid]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"innerspeech: {message}"), err
    assert "Traceback" not in err and err.count("\n") == 1


@pytest.mark.parametrize("argv, message", [
    (["--grid", ":rt=-1", "--grid", ":RT=0"], "--grid: parameter :RT is given twice: one --grid per parameter"),
    ([], "--grid|--design: a sweep needs its design: --grid :NAME=V1,V2,... or --design FILE"),
    (["--grid", ":rt=-1", "--design", str(DATA / "small.sweep")],
     "--grid, --design: give the design one way: --grid options or a --design file"),
    (["--grid", ":rt=-1", "--seeds", "0"], "--seeds: must be a positive integer (the number of seeds, 0 to N-1), not 0"),
    (["--grid", ":rt=-1", "--workers", "two"], "--workers: must be a positive integer (worker processes), not two"),
    (["--grid", ":rt=-1", "--workers", "2", "--address", "auto"],
     "--workers: sizes a local Ray; with --address the cluster's own CPUs run the sweep"),
    (["--grid", ":rt=-1", "--fit", "nowhere.actr"],
     "--fit: must be domain (the domain's reference-results) or a file of (reference-results ...) forms, "
     "not nowhere.actr (no such file)"),
    (["--grid", ":rt=-1", "--design", "nowhere.sweep"], "--design: must be an existing file, not nowhere.sweep"),
    (["--grid", ":rt=-1", "--mode", "fast"], "--mode: must be kinematic or dynamic, not fast"),
])
def test_the_sweep_options_together(capsys, argv, message):
    assert main(["sweep", str(DOMAIN), *argv]) == 2
    assert capsys.readouterr().err.startswith(f"innerspeech: {message}")


def test_grids_multiply_in_the_order_given():
    design = grid_design([":rt=-2,-1", ":LF=0.05,0.1,1"], 4)
    assert design.parameters == (":RT", ":LF")
    assert design.settings == tuple(((":RT", rt), (":LF", lf)) for rt in (-2, -1) for lf in (0.05, 0.1, 1))
    assert design.seeds == (0, 1, 2, 3)
    with pytest.raises(GridError, match="given twice"):
        grid_design([":ans=0.1", ":ANS=0.2"], 1)


def test_a_sweep_file_gives_its_settings_seeds_and_options():
    design = read_design(str(DATA / "design.sweep"))
    assert design.parameters == (":LF", ":RT")
    rts = (-2.0, -1.5, -1.0)
    assert design.settings == (*(((":LF", lf), (":RT", rt)) for lf in (0.04, 0.05) for rt in rts),
                               ((":LF", 0.1), (":RT", 0)))
    assert design.fixed == ((":ANS", 0.5),)
    assert design.seeds == (0, 1, 2)
    assert (design.fit, design.trials) == ("domain", str(DATA / "protocol.actr"))
    assert design.sgp(design.settings[0]) == ((":ANS", 0.5), (":LF", 0.04), (":RT", -2.0))


def test_a_sweep_file_and_its_grid_make_the_same_design():
    from_file = read_design(str(DATA / "small.sweep"))
    assert (from_file.parameters, from_file.settings, from_file.seeds) == \
        (lambda d: (d.parameters, d.settings, d.seeds))(grid_design([":ans=0.5", ":lf=0.04,0.05"], 3))


def _expected(name: str) -> list[str]:
    return [f"{DATA / name}.sweep:{line}" for line in (DATA / f"{name}.expected").read_text().splitlines()]


def test_a_bad_sweep_file_reports_every_problem_at_its_line_and_column():
    with pytest.raises(DiagnosticError) as caught:
        read_design(str(DATA / "bad.sweep"))
    headlines = [d.headline() for d in caught.value.diagnostics]
    expected = _expected("bad")
    assert len(headlines) == len(expected), "\n".join(headlines)
    for headline, prefix in zip(headlines, expected):
        assert headline.startswith(prefix), (headline, prefix)


def test_a_bad_sweep_file_is_exit_1_before_anything_runs(capsys):
    assert main(["sweep", str(DOMAIN), "--design", str(DATA / "bad.sweep")]) == 1
    err = capsys.readouterr().err
    assert f"{DATA / 'bad.sweep'}:4:22: a value of :LF must be a number, not symbol fast\n" in err
    assert "    (grid :lf (0.05 0.05 fast) :rt (range -1 -2 0.5))\n" + " " * 25 + "^" in err  # the caret line
    assert "Traceback" not in err and "sweep of" not in err


def test_a_sweep_file_with_a_syntax_error_is_a_diagnostic(tmp_path):
    bad = tmp_path / "open.sweep"
    bad.write_text("(grid :rt (1 2)\n", encoding="utf-8")
    with pytest.raises(DiagnosticError) as caught:
        read_design(str(bad))
    assert caught.value.diagnostics[0].headline().startswith(f"{bad}:1:")


def test_a_reference_file_is_read_as_the_domain_form_and_checked(capsys):
    figures = read_references(str(DATA / "reference.actr"))
    assert figures["INNER-SPEECH"] == {"n": 2, "ts": 1, "ri": 0.5, "td-ms": 5500, "te-ms": 12200, "tr": 2,
                                       "source": "made up for a test"}
    with pytest.raises(DiagnosticError) as caught:
        read_references(str(DATA / "bad_reference.actr"))
    where = [(d.span.line, d.span.column) for d in caught.value.diagnostics]
    assert where == [(1, 20), (3, 20), (4, 1)]
    assert main(["sweep", str(DOMAIN), "--grid", ":rt=-1", "--fit", str(DATA / "bad_reference.actr")]) == 1
    assert "bad_reference.actr:3:20: a second reference for inner-speech" in capsys.readouterr().err


# ---------------------------------------------------------------------------------- the summary

def _outcome(success: bool, td: int, te: int, transparent: bool) -> Outcome:
    return Outcome(success, td, te, transparent, None, "")


def test_the_summary_is_mean_and_sample_sd_over_seeds_of_each_experiments_measures():
    design = Design((":RT",), (((":RT", -1),),), seeds=(0, 1, 2))
    done = {}
    per_seed = {0: [(True, 100, 1000, True), (False, 0, 3000, False)],
                1: [(True, 300, 2000, True), (True, 0, 2000, True)],
                2: [(False, 500, 4000, False), (False, 200, 1000, True)]}
    for seed, trials in per_seed.items():
        for i, figures in enumerate(trials):
            done[(0, seed, True, i)] = _outcome(*figures)
            done[(0, seed, False, i)] = _outcome(False, 0, 500, False)
    inner, off = summarise(design, 2, done)[0].blocks
    assert inner.per_seed == {"RI": [0.5, 1.0, 0.0], "tr": [1.0, 2.0, 1.0], "td_ms": [50.0, 150.0, 350.0],
                              "te_ms": [2000.0, 2000.0, 2500.0]}
    assert inner.spread("td_ms").mean == pytest.approx(550 / 3)
    assert inner.spread("td_ms").sd == pytest.approx(statistics.stdev([50, 150, 350]))
    assert off.spread("RI").mean == 0.0 and off.spread("RI").sd == 0.0
    one_seed = Design((":RT",), (((":RT", -1),),), seeds=(0,))
    assert summarise(one_seed, 2, done)[0].blocks[0].spread("RI").sd is None


def test_the_fit_ranks_by_mean_squared_relative_error():
    design = Design((":RT",), tuple(((":RT", v),) for v in (-2, -1, 0)), seeds=(0,))
    done = {}
    for s, (ri_trials, te) in enumerate([((True, False), 12000), ((True, True), 30000), ((True, False), 12200)]):
        for i, success in enumerate(ri_trials):
            done[(s, 0, True, i)] = _outcome(success, 5500, te, True)
            done[(s, 0, False, i)] = _outcome(i == 0, 0, 1900, False)
    references = read_references(str(DATA / "reference.actr"))
    summaries = summarise(design, 2, done)
    # the third setting meets every figure: distance 0; the first misses t_e by 200 ms of 12200
    assert distance(summaries[2], references) == 0.0
    assert distance(summaries[0], references) == pytest.approx((200 / 12200) ** 2 / 8)
    # the second: RI 1 for 0.5 and t_e 30000 for 12200, of the 8 terms
    assert distance(summaries[1], references) == pytest.approx((((1 - 0.5) / 0.5) ** 2 + (17800 / 12200) ** 2) / 8)
    assert [i for _, i in rank(summaries, references)] == [2, 0, 1]
    # a zero reference (t_d without inner speech) divides by its floor, 100 ms, not by zero
    done[(0, 0, False, 0)] = _outcome(True, 50, 1900, False)
    assert math.isfinite(distance(summarise(design, 2, done)[0], references))


def test_a_results_file_of_another_design_is_refused(tmp_path):
    trials = (TrialSpec(1, "I1", "x", (), None),)
    tables = {"SOURCE_HASH": "h"}
    first = Sweep("d", tables, grid_design([":rt=-1,0"], 2), "kinematic", trials)
    results = SweepResults(tmp_path / "results.jsonl", first)
    results.open(resume=True)
    results.add((1, 1, False, 0), _outcome(True, 1, 2, True))
    results.close()
    assert SweepResults(tmp_path / "results.jsonl", first).read() == {(1, 1, False, 0): _outcome(True, 1, 2, True)}
    other = Sweep("d", tables, grid_design([":rt=-1,0"], 3), "kinematic", trials)
    from runtime.experiment import JournalError

    with pytest.raises(JournalError, match=r"was written by another sweep: its seeds differ\. Rerun with --fresh "
                                           r"to start over, or give another --out \(the results file is then replaced\)"):
        SweepResults(tmp_path / "results.jsonl", other).open(resume=True)


def test_an_address_nothing_listens_on_is_one_message_at_once(capsys, tmp_path):
    argv = ["sweep", str(DOMAIN), "--trials", str(DATA / "protocol.actr"), "--grid", ":rt=-1", "--out", str(tmp_path)]
    assert main([*argv, "--address", "127.0.0.1:1"]) == 1
    assert capsys.readouterr().err.endswith("innerspeech: cannot reach the Ray cluster at 127.0.0.1:1: "
                                            "Connection refused\n")
