"""Robot states change what is possible and how fast, decided by IK and collisions."""
import pytest

from body_helpers import assert_placed, mirrored_body, table_body
from runtime.body.interface import ActionRequest
from runtime.body.robot import HOT_VELOCITY_SCALE, RobotState
from table_scene import ETIQUETTE


def _request(utensil="plate", arm=None):
    return ActionRequest("pick-place", utensil, arm, ETIQUETTE[utensil])


def test_battery_low_allows_no_motion():
    body = table_body("plate", state="batt-low")
    try:
        before = body.object_pose("plate")[0]
        feasible = body.feasible_arms(_request())
        assert all("battery" in reason for reason in feasible.values())
        record = body.execute(_request())
        assert not record.executed and not record.planned and "battery" in record.reason
        assert record.duration_s == 0.0
        assert body.object_pose("plate")[0] == before
    finally:
        body.close()


def test_right_ko_refuses_the_right_arm_and_the_left_reaches_once_the_base_turns():
    body = table_body("plate", state="right-ko")
    try:
        feasible = body.feasible_arms(_request())
        assert "out of order" in feasible["right"]
        assert feasible["left"] is None
        assert not body.execute(_request(arm="right")).executed
        record = body.execute(_request())
        assert record.executed and record.arm == "left" and record.base_moves, record.reason
        assert record.base_moves[0]["dyaw"] < 0  # it turns to the basket at its right
    finally:
        body.close()


def test_right_ko_with_the_work_at_the_left_uses_the_left_arm():
    body, target = mirrored_body("plate", state="right-ko")
    try:
        record = body.execute(ActionRequest("pick-place", "plate", None, target))
        assert record.arm == "left"
        assert_placed(record, body, "plate", target.pose)
    finally:
        body.close()


def test_left_ko_refuses_the_left_arm():
    body, target = mirrored_body("plate", state="left-ko")
    try:
        request = ActionRequest("pick-place", "plate", None, target)
        feasible = body.feasible_arms(request)
        assert "out of order" in feasible["left"] and feasible["right"] is None
        assert not body.execute(ActionRequest("pick-place", "plate", "left", target)).executed
        record = body.execute(request)
        assert record.executed and record.arm == "right" and record.base_moves, record.reason
    finally:
        body.close()


def test_a_hot_arm_moves_slower_within_reduced_limits_and_reports_the_risk():
    cool = table_body("plate")
    hot = table_body("plate", state="right-hot")
    try:
        fast = cool.execute(_request())
        fast_arm = max(cool.last_stats.joint_vel_ratios[2:])
        slow = hot.execute(_request())
        slow_arm = max(hot.last_stats.joint_vel_ratios[2:])
        assert fast.executed and slow.executed and slow.arm == "right"
        assert slow.placement_error_m < 0.01
        # the arm's own joints are held to the reduced limits; knee and hip are not the arm's
        assert slow_arm <= HOT_VELOCITY_SCALE < fast_arm
        assert slow.duration_s > fast.duration_s * 1.15
        assert "risk" in slow.reason and "overheated" in slow.reason
        assert fast.reason is None
    finally:
        cool.close()
        hot.close()


def test_left_hot_prefers_nothing_when_only_the_left_arm_reaches():
    body, target = mirrored_body("plate", state="left-hot")
    try:
        record = body.execute(ActionRequest("pick-place", "plate", None, target))
        assert record.executed and record.arm == "left"
        assert max(body.last_stats.joint_vel_ratios[2:]) <= HOT_VELOCITY_SCALE
        assert "left arm is overheated" in record.reason
    finally:
        body.close()


def test_a_hot_arm_is_tried_after_a_cool_one():
    assert RobotState("right-hot").arm_order() == ["left", "right"]
    assert RobotState("left-hot").arm_order() == ["right", "left"]
    assert RobotState("right-ko").arm_order()[-1] == "right"


def test_unknown_state_is_an_error():
    with pytest.raises(ValueError):
        RobotState("sleepy")
