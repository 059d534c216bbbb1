"""ACT-R 7.27's tutorial tasks of units 5-8, their Python files driven unchanged through its actr.py
against `innerspeech serve --root ACT-R-FOLDER` (opt-in, as test_actr_tutorial.py: set
INNERSPEECH_ACTR_FOLDER to an ACT-R 7.27 folder).

Expected figures: for the deterministic tasks and the seeded model, what Lisp ACT-R 7.27 gives for
the same task (tutorial/lisp); for the noisy ones the figures the unit texts report, within the
spread Lisp ACT-R's own runs show.
"""
from __future__ import annotations

import ast
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from test_actr_tutorial import FOLDER, TUTORIAL, home, result_of  # noqa: F401  (home is a fixture)

pytestmark = pytest.mark.skipif(not FOLDER, reason="opt-in: set INNERSPEECH_ACTR_FOLDER to an ACT-R 7.27 folder "
                                                   "(the tutorial is not in this repository)")


def script(home: Path, code: str, timeout: float = 600) -> str:
    """Run Python code that imports the tutorial's task files (unchanged) and talks to the server
    through actr.py; its output."""
    result = subprocess.run([sys.executable, "-c", code], cwd=TUTORIAL / "python", capture_output=True, text=True,
                            timeout=timeout, env={**os.environ, "HOME": str(home), "PYTHONPATH": str(TUTORIAL / "python")})
    assert result.returncode == 0, result.stderr[-2000:]
    return result.stdout


def figure(out: str, label: str) -> float:
    return float(re.search(rf"{label}:\s+(-?[0-9.]+)", out).group(1))


def rows(out: str, after: str) -> list[float]:
    """The numbers of the line after the `Trial ...` header that follows `after`."""
    lines = out[out.index(after):].splitlines()
    header = next(i for i, line in enumerate(lines) if line.startswith("Trial"))
    return [float(x) for x in lines[header + 1].split()]


def test_fan_no_pm_times_are_lisp_actrs(home):
    # deterministic: Lisp ACT-R's (fan-experiment) of tutorial/lisp/fan-no-pm.lisp prints these
    out = script(home, "import fan_no_pm\nfan_no_pm.experiment()")
    assert "CORRELATION:  0.864" in out and "MEAN DEVIATION:  0.053" in out
    table = re.findall(r"([0-9]\.[0-9]{3}) \(True \)", out)
    assert table == ["1.099", "1.157", "1.205", "1.157", "1.227", "1.286", "1.205", "1.286", "1.354",
                     "1.245", "1.290", "1.328", "1.290", "1.335", "1.373", "1.328", "1.373", "1.411"]


def test_utility_learning_issues_learns_lisp_actrs_utilities(home):
    # the model sets :seed (100 2); Lisp ACT-R, ul-issues.lisp loaded and (run 100), has these :u
    out = script(home, "import ul_issues, actr\nactr.run(100)\n"
                       "print('RESULT', [actr.spp(p, ':u')[0][0] for p in ['choose-a', 'choose-b', 'response-matches', "
                       "'response-doesnt-match', 'unknown-response']], actr.get_time())")
    utilities, time = result_of(out).rsplit(" ", 1)
    assert int(time) == 100000
    assert ast.literal_eval(utilities.rstrip(",")) == pytest.approx([-3.5906951, -3.6632583, 2.655664, -0.03951424,
                                                                     -1.7380002], abs=1e-6)


def test_onehit_wins_as_unit5_reports(home):
    # unit 5: the given model wins about 30% in each quarter of the 100 hands, (onehit-learning 50)
    # giving 0.297 0.306 0.299 0.315 (Lisp ACT-R's own 50 games here: 0.297 0.306 0.284 0.302)
    out = script(home, "import onehit\nprint('HANDS', onehit.hands(10, True))\n"
                       "print('RESULT', onehit.learning(20, False))")
    hands = [line for line in out.splitlines() if line.startswith("Model:")]
    assert len(hands) == 10
    assert any(len(line.split("->")[0].split()) == 4 for line in hands)  # the model hits as well as stays
    quarters, fifths = ast.literal_eval(result_of(out))
    assert len(fifths) == 20
    assert all(abs(q - 0.30) < 0.06 for q in quarters)
    assert abs(sum(quarters) / 4 - 0.30) < 0.03


def test_bst_learns_overshoot_as_unit6_reports(home):
    # unit 6, 100 runs: CORRELATION 0.772, MEAN DEVIATION 18.155, and the learned utilities
    # DECIDE-OVER 13.21, DECIDE-UNDER 10.86, FORCE-OVER 12.04, FORCE-UNDER 6.66; Lisp ACT-R's own
    # 100 runs here: 0.708 / 20.060 and 0.785 / 17.718
    out = script(home, "import bst\nbst.experiment(100)")
    assert figure(out, "CORRELATION") >= 0.6
    assert figure(out, "MEAN DEVIATION") <= 23
    overshoot = rows(out, "MEAN DEVIATION")
    assert len(overshoot) == 15
    assert overshoot[0] < 40 and overshoot[4] > 80 and overshoot[11] < 40  # the problems unit 6 discusses
    for production, reported in (("decide-over", 13.21), ("decide-under", 10.86), ("force-over", 12.04),
                                 ("force-under", 6.66)):
        assert abs(figure(out, re.escape(production) + r"\s*") - reported) < 0.8


def test_paired_learning_speeds_up_as_unit7_reports(home):
    # unit 7, with production compilation (:epl t, as the model comes): latencies 2.018 1.912 1.838
    # 1.657 1.669 1.644 1.559 and accuracies 0.35 0.63 0.83 0.86 0.86 0.94 0.95 on trials 2-8
    out = script(home, "import paired, actr\nactr.load_act_r_model('ACT-R:tutorial;unit7;paired-learning-model.lisp')\n"
                       "paired.experiment(10)")
    latency, accuracy = rows(out, "Latency"), rows(out, "Accuracy")
    for got, reported in zip(latency[1:], [2.018, 1.912, 1.838, 1.657, 1.669, 1.644, 1.559]):
        assert abs(got - reported) < 0.3
    for got, reported in zip(accuracy[1:], [0.35, 0.63, 0.83, 0.86, 0.86, 0.94, 0.95]):
        assert abs(got - reported) < 0.17
    assert latency[7] < latency[1] - 0.25  # compiled productions make recall faster


def test_production_compilation_issues_model_improves_as_unit7_reports(home):
    # unit 7's modeling text, 50 games of the starting model: scores 2.38 4.94 6.46 ... 8.30 and
    # response times 7.84 4.71 3.08 ... 1.24 s per block of 10 trials
    out = script(home, "import pcomp_issues\npcomp_issues.game(10)")
    lines = out.splitlines()
    scores = [float(x) for x in lines[lines.index("Average Score of 10 trials") + 1].split()]
    times = [float(x) for x in lines[lines.index("Average Response times") + 1].split()]
    assert len(scores) == len(times) == 15
    assert scores[0] < 4 and sum(scores[10:]) / 5 > 7
    assert times[0] > 6 and sum(times[10:]) / 5 < 1.6


def test_bst_seeded_as_in_lisp_chooses_and_learns_what_lisp_actr_does(home):
    # the same :seed set the same way: Lisp ACT-R, bst.lisp loaded, (sgp :seed (42 0)) and
    # (do-experiment '(15 250 55 125)), chooses "over", is done at 6.475 s and has these :u
    out = script(home, "import bst, actr\nactr.set_parameter_value(':seed', [42, 0])\n"
                       "bst.do_experiment([15, 250, 55, 125])\n"
                       "print('RESULT', [bst.choice, actr.get_time()] + [actr.spp(p, ':u')[0][0] for p in "
                       "['decide-over', 'decide-under', 'force-over', 'force-under', 'move-mouse', 'click-mouse', "
                       "'read-done']])")
    choice, time, *utilities = ast.literal_eval(result_of(out))
    assert (choice, time) == ("over", 6475)
    assert utilities == pytest.approx([13, 13, 10.96, 10, 10.132784, 10.347803, 3.9900002], abs=1e-6)


def test_bst_seeded_over_its_15_problems_stays_in_step_with_lisp_actr(home):
    # Lisp ACT-R, bst.lisp loaded, (sgp :seed (42 0)) and (bst-set nil nil *exp-stims*): these
    # choices, done at 129.723 s with these :u (problem 2 on re-attends the Reset button's location
    # merged in memory with problem 1's, which must not draw a number)
    out = script(home, "import bst, actr\nactr.set_parameter_value(':seed', [42, 0])\n"
                       "choices = bst.bst_set(False, False, bst.exp_stims)\n"
                       "print('RESULT', [choices, actr.get_time()] + [actr.spp(p, ':u')[0][0] for p in "
                       "['decide-over', 'decide-under', 'force-over', 'force-under', 'move-mouse', 'click-mouse', "
                       "'read-done']])")
    choices, time, *utilities = ast.literal_eval(result_of(out))
    assert choices == ["over", "under", "over", "under", "over", "under", "under", "over", "over", "over",
                       "under", "over", "over", "under", "over"]
    assert time == 129723
    assert utilities == pytest.approx([13, 13.6352005, 11.515442, 4.4037547, 15.219434, 15.56928, 19.248074],
                                      abs=1e-6)


def test_bst_ppm_seeded_over_its_15_problems_is_lisp_actrs(home):
    # unit 8's building-sticks model with partial matching and the imaginal-action buffer; Lisp
    # ACT-R, bst-ppm.lisp loaded, (sgp :seed (42 0)) and (bst-set nil nil *exp-stims*): these
    # choices, done at 127.238 s with these :u
    out = script(home, "import bst_ppm, actr\nactr.set_parameter_value(':seed', [42, 0])\n"
                       "choices = bst_ppm.bst_set(False, False, bst_ppm.exp_stims)\n"
                       "print('RESULT', [choices, actr.get_time()] + [actr.spp(p, ':u')[0][0] for p in "
                       "['decide-over', 'decide-under']])")
    choices, time, *utilities = ast.literal_eval(result_of(out))
    assert choices == ["under", "under", "over", "under", "over", "under", "over", "over", "over", "over",
                       "under", "under", "under", "over", "under"]
    assert time == 127238
    assert utilities == pytest.approx([10.368639, 6.7291136], abs=1e-6)


def test_bst_ppm_fits_as_unit8_reports(home):
    # unit 8, 100 runs: CORRELATION 0.876, MEAN DEVIATION 13.619, DECIDE-OVER 11.8611, DECIDE-UNDER
    # 7.2320; Lisp ACT-R's own 100 runs here (seeds 1 and 2): 0.831 / 15.864 / 11.81 / 7.21 and
    # 0.849 / 14.873 / 11.99 / 7.06
    out = script(home, "import bst_ppm\nbst_ppm.experiment(100)")
    assert figure(out, "CORRELATION") >= 0.78
    assert figure(out, "MEAN DEVIATION") <= 18
    overshoot = rows(out, "MEAN DEVIATION")
    assert len(overshoot) == 15 and overshoot[0] < 35 and overshoot[4] > 75 and overshoot[11] < 35
    assert abs(figure(out, r"decide-over\s*") - 11.86) < 0.6
    assert abs(figure(out, r"decide-under\s*") - 7.23) < 0.6


def test_past_tense_starting_model_inflects_nothing_as_in_lisp_actr(home):
    # unit 7's past-tense model comes unfinished (the modeler adds its productions): Lisp ACT-R's
    # (past-tense-trials 200) prints this row and warns of the missing reward on each trial
    out = script(home, "import past_tense\npast_tense.trials(200)")
    assert re.search(r"^\s+200\s+0\.000\s+0\.000\s+1\.000\s+0\.000$", out, re.M)
    assert out.count("Model did not receive a reward when given") == 200
