"""Everyday objects at their real sizes, each picked from the basket and set on the table in
dynamic mode (240 Hz physics, position-controlled joints, the grasp a constraint); the grip
follows from each object's shape and size, and the hand's limits refuse, with a reason, what
Pepper cannot hold."""
from dataclasses import replace

import numpy as np
import pybullet as p
import pytest

from runtime.body.grasp import grip
from runtime.body.interface import ActionRequest, Body
from runtime.body.spec import HandSpec, ObjectSpec, Target
from table_scene import PICK_SLOT, TABLE_HEIGHT, scene_for

# A hand that opens 9 cm and lifts half a kilogram: the bottle weighs 0.45 kg.
HAND = HandSpec(grip_width=0.09, payload=0.5)


def _thing(name, shape, size, mass):
    return ObjectSpec(name, shape, size, mass, (0.6, 0.6, 0.65, 1.0), "basket", PICK_SLOT)


EVERYDAY = (
    (_thing("glass", "cylinder", (0.035, 0.11), 0.20), "wrap"),
    (_thing("cup", "cylinder", (0.04, 0.09), 0.25), "wrap"),
    (_thing("bottle", "cylinder", (0.035, 0.25), 0.45), "wrap"),
    (_thing("fork", "box", (0.18, 0.025, 0.01), 0.04), "pinch"),
    (_thing("knife", "box", (0.20, 0.02, 0.01), 0.05), "pinch"),
    (_thing("spoon", "box", (0.16, 0.035, 0.015), 0.04), "pinch"),
    (_thing("napkin", "box", (0.12, 0.12, 0.01), 0.02), "pinch"),
    (_thing("coaster", "cylinder", (0.05, 0.01), 0.02), "pinch"),
)


def _body(obj: ObjectSpec, mode: str = "dynamic") -> Body:
    body = Body(replace(scene_for("plate"), objects=(obj,), layout={}, hand=HAND), mode=mode)
    body.reset()
    return body


@pytest.mark.parametrize("obj, kind", EVERYDAY, ids=[o.name for o, _ in EVERYDAY])
def test_an_everyday_object_is_picked_and_placed_in_dynamic_mode(obj, kind):
    assert grip(obj).kind == kind
    body = _body(obj)
    try:
        target = (0.45, -0.15, TABLE_HEIGHT + obj.height / 2)
        record = body.execute(ActionRequest("pick-place", obj.name, None, Target(pose=target)))
        assert record.executed, record.reason
        assert record.max_vel_ratio <= 1.0 and record.max_acc_ratio <= 1.01
        pos, orn = body.object_pose(obj.name)
        assert np.linalg.norm(np.array(pos) - np.array(target)) < 0.01
        assert record.placement_error_m < 0.01
        up = np.array(p.getMatrixFromQuaternion(orn)).reshape(3, 3)[:, 2]
        assert up[2] > np.cos(np.radians(5))  # it stands (or lies) as it should, not tipped
    finally:
        body.close()


@pytest.mark.parametrize("obj, why, cause", (
    (_thing("book", "box", (0.22, 0.15, 0.03), 0.30), "is too big for the hand: 15 cm across, and the hand opens 9 cm",
     "too-big"),
    (_thing("jug", "cylinder", (0.04, 0.20), 0.90), "is too heavy for the hand: 0.90 kg, the hand holds 0.50 kg",
     "too-heavy"),
))
def test_the_hand_refuses_what_it_cannot_hold_with_a_reason(obj, why, cause):
    body = _body(obj, mode="kinematic")
    try:
        assert body.hand_refusal(obj.name) == (cause, f"the {obj.name} {why}")
        record = body.execute(ActionRequest("pick-place", obj.name, None, Target(pose=(0.45, -0.15, 0.7))))
        assert not record.executed and not record.planned and why in record.reason
        assert np.allclose(body.object_pose(obj.name)[0][:2], PICK_SLOT, atol=1e-3)
    finally:
        body.close()


def test_a_flat_thing_wider_than_the_hand_is_pinched_not_refused():
    napkin = EVERYDAY[6][0]
    assert min(napkin.size[:2]) > HAND.grip_width
    assert grip(napkin).width == napkin.height
    body = _body(napkin, "kinematic")
    try:
        assert body.hand_refusal("napkin") is None
    finally:
        body.close()
