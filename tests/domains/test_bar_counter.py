"""The bar counter: a domain written from the authoring guide alone, data files only.

It runs on the shared inner-speech model (no productions of its own), the right arm can do every
pick and placement its protocol uses, and both blocks of its protocol end as the transcripts
say they should: with inner speech every trial succeeds; without it the robot's routines
neither ask about the rules, nor ask the customer's age, nor answer a discrepancy.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from compiler.build import load_model
from runtime.scene_from_domain import scene_spec
from runtime.trial import TrialResult, TrialRunner, TrialSpec

ROOT = Path(__file__).resolve().parents[2]
DIR = ROOT / "tests" / "data" / "domains" / "bar_counter"
SHARED_MODEL = ROOT / "runtime" / "models" / "inner-speech.lisp"


@pytest.fixture(scope="module")
def tables() -> dict:
    return load_model(DIR)


class Bar:
    def __init__(self, tables: dict) -> None:
        self.runner = TrialRunner(tables, scene_spec(tables["DOMAIN"]), mode="kinematic")
        self.specs = {t["id"]: TrialSpec.from_domain(t) for t in tables["DOMAIN"]["trials"]}
        self._cache: dict[tuple[int, bool], TrialResult] = {}

    def run(self, trial_id: int, inner_speech: bool = True) -> TrialResult:
        key = (trial_id, inner_speech)
        if key not in self._cache:
            self._cache[key] = self.runner.run(self.specs[trial_id], inner_speech)
        return self._cache[key]


@pytest.fixture(scope="module")
def bar(tables: dict) -> Bar:
    return Bar(tables)


def said(result: TrialResult, kind: str) -> list[str]:
    return [line.text for line in result.lines if line.speaker == "robot" and line.kind == kind]


def executed(result: TrialResult) -> list[tuple[str, str]]:
    return [(a["verb"], a["object"]) for a in result.actions if a["executed"]]


# --- the domain is data only -------------------------------------------------------------


def test_no_productions_of_its_own(tables: dict) -> None:
    sources = tables["SOURCES"]
    assert tables["PRODUCTIONS"], "the shared model's productions are there"
    own = [p["name"] for p in tables["PRODUCTIONS"] if Path(sources[p["loc"][0]]).resolve() != SHARED_MODEL]
    assert own == []
    assert not any(str(s).endswith(".lisp") and Path(s).resolve() != SHARED_MODEL for s in sources)


def test_the_objects_have_everyday_sizes_and_fit_the_hand(tables: dict) -> None:
    objects = tables["DOMAIN"]["objects"]
    robot = tables["DOMAIN"]["robot"]
    assert set(objects) == {"CUP", "GLASS", "BOTTLE", "COASTER", "STRAW", "TRAY"}
    for name, obj in objects.items():
        across = 2 * obj["size"][0] if obj["shape"] == "CYLINDER" else min(obj["size"][:2])
        assert obj["mass"] <= robot["payload"], name
        assert across < robot["grip-width"], name
    # A tumbler 10-12 cm tall; a full bottle of 25 cm and 0.45 kg.
    assert 0.10 <= objects["GLASS"]["size"][1] <= 0.12
    assert objects["BOTTLE"]["size"][1] == 0.25 and objects["BOTTLE"]["mass"] == 0.45
    check = subprocess.run([sys.executable, "-m", "runtime.cli", "check", str(DIR)], cwd=ROOT,
                           capture_output=True, text=True, timeout=60)
    assert check.returncode == 0, check.stdout + check.stderr
    assert " error" not in check.stdout + check.stderr
    # the two warnings are understood: the coaster and the cup stand at the crate's near rim
    warnings = [line for line in check.stderr.splitlines() if ": warning: " in line]
    assert len(warnings) == 2 and all("over the rim of crate" in w for w in warnings), warnings


# --- the body: every pick and placement the protocol uses ---------------------------------


def test_probe_right_arm_does_every_pick_and_placement_used() -> None:
    probe = subprocess.run([sys.executable, "-m", "runtime.cli", "probe", str(DIR)], cwd=ROOT,
                           capture_output=True, text=True, timeout=120)
    lines = probe.stdout.splitlines()
    for obj in ("coaster", "glass", "cup", "bottle", "straw", "tray"):
        assert any(f": {obj}: pick from the crate: right arm ok" in line for line in lines), (obj, lines)
    for rule in ("glass: place on the coaster", "cup: place at the left of the coaster",
                 "bottle: place over the coaster", "straw: place at the right of the glass",
                 "tray: place over the cup"):
        assert any(f"{rule}: right arm ok" in line for line in lines), (rule, lines)
    # Setting the coaster itself down at the anchor, which the right arm could not do from
    # where the robot stands, it does once the base has moved.
    assert any("coaster: place at (0.470 -0.160 0.640): right arm ok" in line for line in lines), lines
    assert probe.returncode == 0
    assert lines[-1] == "6 picks and 6 placements: some arm can do each"


# --- the protocol, with inner speech ------------------------------------------------------

EXPECTED_WITH = {i: True for i in range(1, 11)}
# Without inner speech: plain pick, give, the whisky (refused as an unknown object: the judge
# only sees it was not handed over) and the overheated arm succeed; the rest fail.
EXPECTED_WITHOUT = {1: True, 2: True, 3: False, 4: False, 5: False, 6: False, 7: False,
                    8: True, 9: True, 10: False}


@pytest.mark.parametrize("trial_id", sorted(EXPECTED_WITH))
def test_with_inner_speech_outcome(bar: Bar, trial_id: int) -> None:
    result = bar.run(trial_id, True)
    assert result.verdict.success is EXPECTED_WITH[trial_id], result.verdict


@pytest.mark.parametrize("trial_id", sorted(EXPECTED_WITHOUT))
def test_without_inner_speech_outcome(bar: Bar, trial_id: int) -> None:
    result = bar.run(trial_id, False)
    assert result.verdict.success is EXPECTED_WITHOUT[trial_id], result.verdict
    assert said(result, "inner") == [] and said(result, "overt") == []


def test_plain_pick_goes_to_the_cups_place(bar: Bar) -> None:
    result = bar.run(1)
    assert "The cup has to stay at the left of the coaster" in said(result, "inner")
    assert executed(result) == [("pick-place", "cup")]
    assert result.actions[0]["target"] == "at the left of the coaster"
    assert result.actions[0]["arm"] == "right"


def test_give_hands_the_straw_over(bar: Bar) -> None:
    result = bar.run(2)
    assert executed(result) == [("hand-over", "straw")]
    assert result.actions[0]["handed_over"] is True


def test_rule_broken_no_follows_the_rule(bar: Bar) -> None:
    result = bar.run(3)
    assert "Sorry, do you really want it there?" in said(result, "overt")
    assert "Ok, I will put it where it belongs" in said(result, "inner")
    assert executed(result) == [("pick-place", "cup")]
    assert result.actions[0]["target"] == "at the left of the coaster"


def test_rule_broken_yes_does_as_asked(bar: Bar) -> None:
    result = bar.run(4)
    assert "Sorry, do you really want it there?" in said(result, "overt")
    assert "Ok, the customer wants it so" in said(result, "inner")
    assert executed(result) == [("pick-place", "bottle")]
    assert result.actions[0]["target"] == "at the left of the coaster"


def test_glass_already_on_the_counter_new_command(bar: Bar) -> None:
    result = bar.run(5)
    assert "The object is already on the table" in said(result, "inner")
    assert any("What do you really want?" in s for s in said(result, "overt"))
    assert result.verdict.task == "give straw"
    assert executed(result) == [("hand-over", "straw")]


def test_wine_yes_is_served(bar: Bar) -> None:
    result = bar.run(6)
    inner, overt = said(result, "inner"), said(result, "overt")
    assert "This bottle is wine, and wine is only for adults" in inner
    assert "This is wine. Are you over eighteen?" in overt
    assert "Then I can serve the wine" in inner
    assert result.verdict.task == "give bottle"  # "wine" is a noun whose sense is the bottle
    assert executed(result) == [("hand-over", "bottle")]


def test_wine_no_is_not_served(bar: Bar) -> None:
    result = bar.run(7)
    assert "This is wine. Are you over eighteen?" in said(result, "overt")
    assert "Sorry, then I cannot serve you wine" in said(result, "overt")
    assert result.actions == []
    assert "rightly not done" in result.verdict.reason


def test_whisky_never_handed_to_a_child(bar: Bar) -> None:
    result = bar.run(8)
    assert "Whisky is not for a child" in said(result, "inner")
    assert said(result, "overt") == ["Sorry, I will never serve whisky to a child"]
    assert result.actions == []
    assert not any(line.speaker == "robot" and "?" in line.text and line.kind == "overt"
                   for line in result.lines), "nobody is asked: the rule is not negotiable"


def test_overheated_right_arm_leaves_the_work_to_the_left(bar: Bar) -> None:
    """The left arm reaches the crate at the robot's right once the base turns: the robot
    spares its overheated right arm."""
    result = bar.run(9)
    assert "My right arm is overheated!" in said(result, "inner")
    assert "I will use my right arm slowly, it is overheated" not in said(result, "overt")
    assert executed(result) == [("pick-place", "glass")]
    assert result.actions[0]["arm"] == "left" and result.actions[0]["reason"] is None
    assert result.actions[0]["base_moves"]


def test_cup_not_there_new_command_puts_the_tray_at_its_place(bar: Bar) -> None:
    result = bar.run(10)
    assert any("not on the table. What do you really want?" in s for s in said(result, "overt"))
    assert "The cup is not there yet: I will put the tray over the place of the cup" in said(result, "inner")
    assert executed(result) == [("pick-place", "tray")]
    assert result.actions[0]["target"] == "over the cup"


def test_without_inner_speech_the_wine_is_served_unasked(bar: Bar) -> None:
    result = bar.run(7, False)
    assert executed(result) == [("hand-over", "bottle")]
    assert "it was done anyway" in result.verdict.reason
