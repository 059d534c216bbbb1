"""The holonomic base: its moves keep Pepper's limits and clear the furniture, and they let
either arm reach what it does not reach from where the robot stands."""
import math

import numpy as np
import pybullet as p
import pytest

from body_helpers import table_body
from runtime.body import base
from runtime.body.base import Stance
from runtime.body.interface import ActionRequest, Body
from runtime.body.motion import Failure, MotionPlanner, Plan
from runtime.body.spec import Target
from table_scene import basket_scene


@pytest.mark.parametrize("goal", (Stance(0.2, -0.2, 0.0), Stance(0.0, 0.0, -1.4), Stance(-0.1, 0.2, 0.7)))
def test_a_move_keeps_the_base_limits_and_ends_at_rest_where_asked(goal):
    move = base.parametrize_move(base.HOME, goal, 1 / 240)
    vel, acc = base.ratios(move)
    assert vel <= 1.0 and acc <= 1.0
    assert np.allclose(move.q[-1], goal.array(), atol=1e-6) and np.allclose(move.q[0], 0.0, atol=1e-9)
    assert np.allclose(move.qd[[0, -1]], 0.0, atol=1e-6)
    # Over the floor, not per axis: the diagonal move reaches the speed limit itself.
    speed = np.linalg.norm(move.qd[:, :2], axis=1).max()
    assert speed <= base.LINEAR_VELOCITY + 1e-9
    if goal.x and goal.y and math.hypot(goal.x, goal.y) > 0.5:
        assert speed > 0.9 * base.LINEAR_VELOCITY


def _base_pose(body: Body) -> tuple[float, float, float]:
    pos, orn = p.getBasePositionAndOrientation(body.robot.body, physicsClientId=body.client)
    return pos[0], pos[1], p.getEulerFromQuaternion(orn)[2]


@pytest.mark.parametrize("mode", ("kinematic", "dynamic"))
def test_with_the_right_arm_broken_the_left_arm_fetches_from_the_basket_at_the_right(mode):
    """The basket stands at the robot's right, out of the left arm's reach: the base turns."""
    body = Body(basket_scene(("plate", "knife")), state="right-ko", mode=mode)
    try:
        body.reset(["plate"])
        request = ActionRequest("pick-place", "knife", None, Target("left", "plate"))
        target = np.array(body.target_of(request))
        record = body.execute(request)
        assert record.executed and record.arm == "left", record.reason
        assert record.base_moves, "the base must have moved"
        assert record.max_vel_ratio <= 1.0 and record.max_acc_ratio <= 1.01
        assert np.linalg.norm(np.array(body.object_pose("knife")[0]) - target) < 0.01
        # The robot stands where the record says the last move took it.
        # The moves, each in the base's frame at its start, add up to where the robot stands.
        stance = base.HOME
        for move in record.base_moves:
            c, s = math.cos(stance.yaw), math.sin(stance.yaw)
            stance = Stance(stance.x + c * move["dx"] - s * move["dy"], stance.y + s * move["dx"] + c * move["dy"],
                            stance.yaw + move["dyaw"])
        assert np.allclose(body.robot.stance.array(), stance.array(), atol=1e-3)
        assert _base_pose(body)[2] == pytest.approx(stance.yaw, abs=1e-3)
        # The frame the ROS node publishes for base_link is the URDF's, on the floor.
        position, orientation = body.frames()["base_link"]
        assert np.allclose(position, (stance.x, stance.y, 0.0), atol=1e-3)
        assert p.getEulerFromQuaternion(orientation)[2] == pytest.approx(stance.yaw, abs=1e-3)
        assert record.duration_s > sum(m["duration_s"] for m in record.base_moves) > 0
        assert all(record.t <= m["t"] < record.t + record.duration_s for m in record.base_moves)
    finally:
        body.close()


def test_a_stance_the_base_would_reach_only_through_a_table_is_refused():
    body = table_body("glass")
    try:
        planner = MotionPlanner(body.robot, body.world)
        with pytest.raises(Failure, match="base would hit the main-table"):
            planner.move_base("right", Stance(0.5, 0.0, 0.0), body.robot.home("right"), Plan("right"))
        assert body.robot.stance == base.HOME
    finally:
        body.close()


def test_every_executed_base_move_stays_clear_of_the_furniture():
    """Kinematic execution checks every 60 Hz sample of the move: an executed action with
    moves of the base had none of them collide."""
    body = Body(basket_scene(("plate", "napkin")), state="right-ko")
    try:
        body.reset(["plate"])
        record = body.execute(ActionRequest("hand-over", "napkin", None))
        assert record.executed and record.handed_over and record.arm == "left", record.reason
        assert record.base_moves and record.placement_error_m < body.spec.handover_tolerance
    finally:
        body.close()


def test_a_box_goes_beside_the_neighbour_that_holds_its_place():
    """The napkin goes at the right of the plate, where the knife stands: its place is the
    next one out, and it lands there touching neither the plate nor the knife."""
    body = Body(basket_scene(("plate", "knife", "napkin")))
    try:
        body.reset(["plate", "knife"])
        request = ActionRequest("pick-place", "napkin", "right", Target("right", "plate"))
        target = np.array(body.target_of(request))
        knife, plate = (np.array(body.object_pose(n)[0]) for n in ("knife", "plate"))
        gap = body.spec.spacing["right"]
        # The first place, the gap beyond the plate's rim, is the knife's; the next one is the
        # napkin's own 7 cm and the gap further out.
        first = 0.055 + 0.035 + gap
        assert abs(target[1] - plate[1]) == pytest.approx(first + 0.07 + gap, abs=1e-5)
        assert abs(target[1] - knife[1]) - 0.035 - 0.01 >= gap - 1e-9
        record = body.execute(request)
        assert record.executed, record.reason
        assert np.linalg.norm(np.array(body.object_pose("napkin")[0]) - target) < 0.01
        assert np.linalg.norm(np.array(body.object_pose("knife")[0]) - knife) < 1e-3
        assert np.linalg.norm(np.array(body.object_pose("plate")[0]) - plate) < 1e-3
    finally:
        body.close()


def test_turning_the_base_about_the_target_sets_a_box_down_square():
    """The same arm configuration from the stance turned about the target by the box's
    error puts the box down at the same point, square."""
    body = Body(basket_scene(("plate", "napkin")))
    try:
        body.reset(["plate"])
        planner = MotionPlanner(body.robot, body.world)
        target = body.target_of(ActionRequest("pick-place", "napkin", "right", Target("left", "plate")))
        q_grasp, q_place, stance = next(planner.grasps("right", "napkin", target, [base.HOME]))
        error = planner._turn_error("right", "napkin", q_grasp, q_place, base.HOME, stance)
        assert abs(error) > math.radians(1)  # the arm alone sets it down turned
        turned = base.turned_about(stance, target, -error)
        assert abs(planner._turn_error("right", "napkin", q_grasp, q_place, base.HOME, turned)) < 1e-6
        body.robot.set_stance(turned)
        body.robot.set_config("right", q_place)
        assert np.allclose(body.robot.tool_point("right"), planner.place_point("napkin", target), atol=1e-3)
    finally:
        body.close()


def test_a_base_follower_hears_of_each_move_as_it_starts():
    """A middleware driving the base (the ROS node's /cmd_vel) is told of each move of the
    base as it starts, before the body runs it: the robot still stands where the move begins."""
    body = Body(basket_scene(("plate", "napkin")), state="right-ko")
    heard = []
    body.base_follower = lambda move: heard.append((move, body.robot.stance))
    try:
        body.reset(["plate"])
        start = body.robot.stance
        record = body.execute(ActionRequest("hand-over", "napkin", None))
        assert record.executed and record.base_moves, record.reason
        assert [move for move, _ in heard] == record.base_moves
        assert heard[0][1] == start
        # Each later move begins where the one before ended, not where the robot ends.
        assert all(stance != body.robot.stance for _, stance in heard)
    finally:
        body.close()
