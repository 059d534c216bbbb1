"""`innerspeech ros --real`: the node only publishes the motions and waits for the robot's own
/joint_states to reach each goal. Here the tests play the robot: it follows each trajectory
(reporting its goal at once), then stops following, and the node says so and goes on."""
from __future__ import annotations

import json

import pytest

pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning:rospy.*")


def test_the_real_robot_follows_and_then_does_not(ros_node, tmp_path):
    with ros_node(tmp_path, "--real", "--goal-timeout", "0.5") as node:
        listener = node.listener
        following = [True]
        from sensor_msgs.msg import JointState  # importable once the master fixture found ROS

        def robot(trajectory) -> None:
            if following[0]:
                node.joints.publish(JointState(name=trajectory.joint_names,
                                               position=trajectory.points[-1].positions))

        listener.hooks["/arm_trajectory"] = robot
        node.say("Give me the fork")
        listener.wait_for(lambda: listener.on("/trial"), why="the /trial summary")
        done = json.loads(listener.texts("/trial")[0])
        assert done["success"] is True and [a["executed"] for a in done["actions"]] == [True]
        assert len(listener.on("/arm_trajectory")) >= 3
        # the robot reports its joints; the node publishes none of its own with --real
        callers = {h.message._connection_header["callerid"] for h in listener.on("/joint_states")}
        assert "/innerspeech" not in callers

        following[0] = False
        node.say("Give me the knife")
        listener.wait_for(lambda: len(listener.on("/trial")) == 2, why="the second /trial summary")
        failed = json.loads(listener.texts("/trial")[1])
        assert failed["success"] is False
        reasons = [a["reason"] for a in failed["actions"] if not a["executed"]]
        assert reasons and "the robot did not reach the goal within" in reasons[0]
        assert any("did not reach the goal" in text and "stayed" in text for text in listener.texts("/feedback"))
        assert node.process.poll() is None
    assert node.process.returncode == 0 and "Traceback" not in node.log()
