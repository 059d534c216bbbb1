"""A small soak (bench/soak.py): seeded random commands from the domain's vocabulary and
outside it, random contexts and replies; no trial may crash, hang or leave the body in an
impossible state."""
from __future__ import annotations

import importlib.util
import math
import sys
from pathlib import Path

import pybullet as p

ROOT = Path(__file__).resolve().parents[2]
_spec = importlib.util.spec_from_file_location("soak", ROOT / "bench" / "soak.py")
soak = importlib.util.module_from_spec(_spec)
sys.modules["soak"] = soak  # dataclasses look their module up
_spec.loader.exec_module(soak)


def test_thirty_random_commands_neither_crash_nor_hang_nor_break_the_body():
    stats = soak.soak(ROOT / "domains" / "table_setting", 30, seed=7, wall_limit_s=30.0)
    assert stats.trials == 30
    assert stats.crashes == [] and stats.hangs == [] and stats.impossible == []


def test_the_soak_sees_an_impossible_body(scene):
    from runtime.body.interface import Body

    body = Body(scene)
    try:
        assert soak.impossible_state(body) is None
        fork = body.world.objects["fork"]
        p.resetBasePositionAndOrientation(fork, (0.62, 0.145, 0.60), (0, 0, 0, 1), physicsClientId=body.client)
        assert soak.impossible_state(body).startswith("the fork has sunk")
        p.resetBasePositionAndOrientation(fork, (2.0, 2.0, -0.5), (0, 0, 0, 1), physicsClientId=body.client)
        assert soak.impossible_state(body).startswith("the fork is below the floor")
        p.resetBasePositionAndOrientation(fork, (math.nan, 0, 1), (0, 0, 0, 1), physicsClientId=body.client)
        assert "non-finite" in soak.impossible_state(body)
    finally:
        body.close()


def test_the_soak_sees_a_joint_outside_its_limits(scene):
    from runtime.body.interface import Body

    body = Body(scene)
    try:
        joint = body.robot.joints["right"][2]
        lower, upper = body.robot.limits[joint]
        p.resetJointState(body.robot.body, joint, upper + 0.5, physicsClientId=body.client)
        assert soak.impossible_state(body).startswith("joint RShoulderPitch at")
    finally:
        body.close()
