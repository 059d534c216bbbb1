"""What comes in on the node's topics that it cannot take — an empty string, words the domain
does not know, a command while a task runs, a /robot_state it does not know — is answered on
/feedback, logged on /rosout, and the node goes on: a state it does know reaches the next task."""
from __future__ import annotations

import json

import pytest

pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning:rospy.*")

COMMAND = "Place the napkin on the fork"


def _feedback(node, count: int) -> list[str]:
    listener = node.listener
    listener.wait_for(lambda: len(listener.texts("/feedback")) >= count, 20, f"{count} answers on /feedback")
    return listener.texts("/feedback")


def _warnings(node) -> list[str]:
    return [h.message.msg for h in node.listener.on("/rosout")
            if h.message.name == "/innerspeech" and h.message.level >= h.message.WARN]


def test_bad_input_is_answered_logged_and_the_node_goes_on(ros_node, tmp_path):
    with ros_node(tmp_path) as node:
        listener = node.listener
        node.say("")
        assert "empty message" in _feedback(node, 1)[0]
        node.say("frobnicate the zorb")
        assert "frobnicate, zorb" in _feedback(node, 2)[1]
        node.state.publish(data="sleepy")
        assert "unknown robot state 'sleepy'" in _feedback(node, 3)[2]
        node.state.publish(data='{"right": "melted"}')
        assert "not 'melted'" in _feedback(node, 4)[3]
        node.state.publish(data='{"right": "ko", "left": "hot"}')
        assert "one arm's trouble at a time" in _feedback(node, 5)[4]
        node.state.publish(data="{not json")
        assert "not valid JSON" in _feedback(node, 6)[5]
        assert not listener.on("/trial") and not listener.on("/inner_speech")

        # a command while one runs is dropped, and the running one goes on to its end
        listener.hooks["/speech"] = lambda m: node.say("Yes, I do") if m.data.endswith("?") else None
        node.say(COMMAND)
        listener.wait_for(lambda: listener.on("/inner_speech"), why="the first inner turn")
        node.say("Give me the fork")
        assert "a task is running ('Place the napkin on the fork')" in _feedback(node, 7)[6]
        listener.wait_for(lambda: listener.on("/trial"), why="the /trial summary")
        assert json.loads(listener.texts("/trial")[0])["success"] is True
        listener.wait_for(lambda: len(_warnings(node)) >= 7, 10, "the answers in the log")
        logged = _warnings(node)
        assert all(any(text in entry for entry in logged) for text in listener.texts("/feedback"))
        assert node.process.poll() is None
    assert node.process.returncode == 0
    assert "Traceback" not in node.log()


def test_the_robot_state_reaches_the_next_task(ros_node, tmp_path):
    """Context I1 has the robot ok; the robot reports its right arm out of order: the task is
    done with the left arm, the base turning it to the basket at its right (the turn goes out
    on /cmd_vel), until the robot reports it ok again."""
    with ros_node(tmp_path) as node:
        listener = node.listener
        node.state.publish(data='{"battery": "ok", "right": "ko", "left": "ok"}')
        listener.wait_for(lambda: any("the robot is right-ko" in h.message.msg for h in listener.on("/rosout")),
                          10, "the state in the log")
        node.say("Give me the fork")
        listener.wait_for(lambda: listener.on("/trial"), why="the /trial summary")
        trial = json.loads(listener.texts("/trial")[0])
        executed = [a for a in trial["actions"] if a["executed"]]
        assert trial["success"] is True and [a["arm"] for a in executed] == ["left"]
        assert executed[0]["base_moves"]
        listener.wait_for(lambda: any(h.message.angular.z != 0.0 for h in listener.on("/cmd_vel")), 30,
                          "the base's turn on /cmd_vel")
        # the state holds for later tasks too, until the robot reports another
        node.state.publish(data="ok")
        listener.wait_for(lambda: any(h.message.msg == "the robot is ok" for h in listener.on("/rosout")),
                          10, "the new state in the log")
        node.say("Give me the knife")
        listener.wait_for(lambda: len(listener.on("/trial")) == 2, why="the second /trial summary")
        second = json.loads(listener.texts("/trial")[1])
        assert second["id"] == 1 and second["success"] is True and [a["arm"] for a in second["actions"] if a["executed"]] == ["right"]
