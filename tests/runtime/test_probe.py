"""`innerspeech probe DIR`: every pick and every placement of a domain tried per arm in
physics, each line at the DSL form it is about."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from compiler.build import load_model
from runtime.probe import probe

ROOT = Path(__file__).resolve().parents[2]
BAD = "tests/data/probe_domain"


def _innerspeech(*args: str, cwd: Path = ROOT) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    return subprocess.run([sys.executable, "-m", "runtime.cli", *args], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=300)


@pytest.fixture(scope="module")
def bad_run():
    return _innerspeech("probe", BAD)


def test_a_domain_with_faults_says_what_no_arm_can_do_and_why(bad_run):
    assert bad_run.returncode == 1, bad_run.stderr
    assert "Traceback" not in bad_run.stderr
    lines = bad_run.stdout.splitlines()
    at = f"{BAD}/scene.actr"
    rule = f"{BAD}/etiquette.actr"
    heavy = "the glass is too heavy for the hand: 0.40 kg, the hand holds 0.15 kg"
    for line in (
            f"{at}:23:1: glass: {heavy}",
            f"{at}:23:1: glass: pick from the basket: no arm: {heavy}",
            f"{rule}:11:3: glass: place over the knife: no arm: {heavy}",
            f"{rule}:7:3: napkin: place under the plate: right arm: the right arm cannot reach the napkin "
            "without a collision, left arm: the left arm cannot reach the target of the napkin holding it the "
            "way it can grasp it"):
        assert line in lines
    # What only the faults spoil is still done, by either arm: the base moves the left arm
    # within reach of the basket at the robot's right.
    assert f"{at}:19:1: napkin: pick from the basket: right arm ok, left arm ok" in lines
    # The glass stands over the knife: while the knife's place is tried it waits at its start.
    assert f"{rule}:9:3: knife: place at the right of the plate: right arm ok, left arm ok" in lines
    assert lines[-1].startswith("6 picks and 6 placements: no arm can do 5: ")
    assert "glass (pick from the basket)" in lines[-1] and "napkin (place under the plate)" in lines[-1]


def test_the_table_setting_domain_is_probed_arm_by_arm():
    result = probe(load_model(ROOT / "domains" / "table_setting")["DOMAIN"])
    picks = {c.obj: c for c in result.picks}
    # The basket stands at the robot's right: the right arm reaches it from where the robot
    # stands, the left arm after the base moves. Only the plate, wider than the hand opens, is
    # beyond both.
    for obj in ("napkin", "fork", "knife", "spoon", "glass"):
        assert picks[obj].refusals == {"right": None, "left": None}, obj
    too_big = "the plate is too big for the hand: 11 cm across, and the hand opens 9 cm"
    assert picks["plate"].refusals == {"right": too_big, "left": too_big}
    assert not picks["plate"].possible
    scene = ROOT / "domains" / "table_setting" / "scene.actr"
    line = next(n for n, text in enumerate(scene.read_text().splitlines(), 1) if text.startswith("(object plate"))
    assert result.limits == [f"{scene}:{line}:1: plate: {too_big}"]
    # The 16 cm spoon, taken across its 3 cm by the left hand from the basket at the robot's
    # right, cannot be turned to lie along the knife at its place without a new grasp.
    spoon_left = "the left arm cannot reach the target of the spoon holding it the way it can grasp it"
    for placement in result.placements:
        expected = too_big if placement.obj == "plate" else None
        left = spoon_left if placement.obj == "spoon" else expected
        assert placement.refusals == {"right": expected, "left": left}, placement.obj
    assert [c.obj for c in result.placements] == ["plate", "napkin", "fork", "knife", "spoon", "glass"]
    spoon = next(c for c in result.placements if c.obj == "spoon")
    # Its anchor, the knife, waits in the basket: its place is still right of the knife's place.
    assert spoon.what == "place at the right of the knife" and spoon.refusals["right"] is None


def test_a_missing_folder_and_a_broken_file_are_messages_not_tracebacks(tmp_path):
    missing = _innerspeech("probe", str(tmp_path / "nowhere"))
    assert missing.returncode == 1 and missing.stderr.startswith("innerspeech: ")
    assert "Traceback" not in missing.stderr
    (tmp_path / "scene.actr").write_text("(surface bench :size (1 1) :height 0.6 :at (0 0)\n")
    broken = _innerspeech("probe", str(tmp_path))
    assert broken.returncode == 1 and "Traceback" not in broken.stderr
    assert f"{tmp_path}/scene.actr:" in broken.stderr
