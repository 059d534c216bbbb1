"""Pick-and-place from the basket to the etiquette places, judged from measured poses."""
import pytest

from body_helpers import assert_placed, mirrored_body, table_body
from runtime.body.interface import ActionRequest
from table_scene import ACROSS, ETIQUETTE, SPACING, UTENSILS


@pytest.mark.parametrize("utensil", UTENSILS)
def test_right_arm_sets_each_utensil_kinematic(utensil):
    body = table_body(utensil)
    try:
        request = ActionRequest("pick-place", utensil, "right", ETIQUETTE[utensil])
        target = body.target_of(request)
        record = body.execute(request)
        assert_placed(record, body, utensil, target)
        assert record.arm == "right" and record.duration_s > 1.0
    finally:
        body.close()


@pytest.mark.parametrize("utensil", UTENSILS)
def test_right_arm_sets_each_utensil_dynamic(utensil):
    body = table_body(utensil, mode="dynamic")
    try:
        request = ActionRequest("pick-place", utensil, "right", ETIQUETTE[utensil])
        target = body.target_of(request)
        assert_placed(body.execute(request), body, utensil, target)
    finally:
        body.close()


def test_the_left_arm_reaches_the_basket_at_the_right_only_by_moving_the_base():
    for utensil in ("plate", "fork"):
        body = table_body(utensil)
        try:
            request = ActionRequest("pick-place", utensil, "left", ETIQUETTE[utensil])
            assert "left arm cannot reach" in body._plan("left", request, body.target_of(request), move=False)[1]
            feasible = body.feasible_arms(request)
            assert feasible["right"] is None and feasible["left"] is None, feasible
            record = body.execute(request)
            assert record.executed and record.base_moves, record.reason
        finally:
            body.close()


@pytest.mark.parametrize("utensil", UTENSILS)
def test_left_arm_sets_each_utensil_from_a_basket_at_the_left(utensil):
    body, target = mirrored_body(utensil)
    try:
        request = ActionRequest("pick-place", utensil, "left", target)
        assert body.feasible_arms(request)["left"] is None
        assert_placed(body.execute(request), body, utensil, target.pose)
    finally:
        body.close()


@pytest.mark.parametrize("utensil", ("plate", "glass"))
def test_left_arm_dynamic(utensil):
    body, target = mirrored_body(utensil, mode="dynamic")
    try:
        record = body.execute(ActionRequest("pick-place", utensil, "left", target))
        assert_placed(record, body, utensil, target.pose)
    finally:
        body.close()


def test_the_fork_lands_left_of_the_plate_in_the_diners_frame():
    body = table_body("fork")
    try:
        plate = body.object_pose("plate")[0]
        record = body.execute(ActionRequest("pick-place", "fork", "right", ETIQUETTE["fork"]))
        fork = body.object_pose("fork")[0]
        # The diner faces the robot, so the diner's left is the robot's right (-y).
        assert fork[1] == pytest.approx(plate[1] - ACROSS["plate"] - ACROSS["fork"] - SPACING["left"], abs=0.01)
        assert fork[0] == pytest.approx(plate[0], abs=0.01)
        assert record.placement_error_m < 0.01
    finally:
        body.close()
