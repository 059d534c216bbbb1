"""`innerspeech ros` on a real roscore: the paper's trial 16 commanded on /partner_speech and
answered when the robot asks; what comes out on each topic, checked with rospy subscribers
against the limits of the robot and against `run --json` of the same trial and seed."""
from __future__ import annotations

import json
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from runtime.body.urdf import source_urdf

pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning:rospy.*")

ROOT = Path(__file__).resolve().parents[2]
DOMAIN = "domains/table_setting"

COMMAND = "Place the napkin on the fork"
ANSWER = "Yes, I do"


@pytest.fixture(scope="module")
def expected(tmp_path_factory) -> dict:
    """The trial as `run --json` records it, with the node's defaults (kinematic, seed 0)."""
    out = tmp_path_factory.mktemp("run") / "trial.json"
    done = subprocess.run([sys.executable, "-m", "runtime.cli", "run", DOMAIN, "--context", "I1", "--say", COMMAND,
                           "--reply", ANSWER, "--mode", "kinematic", "--seed", "0", "--json", str(out)],
                          cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    return json.loads(out.read_text())


def _limits() -> dict[str, tuple[float, float, float]]:
    """URDF joint name → (lower, upper, velocity)."""
    robot = ET.fromstring(source_urdf())
    limits = {}
    for joint in robot.iter("joint"):
        limit = joint.find("limit")
        if limit is not None and joint.get("type") != "fixed":
            limits[joint.get("name")] = (float(limit.get("lower")), float(limit.get("upper")),
                                         float(limit.get("velocity")))
    return limits


def _comparable(trial: dict) -> dict:
    """A trial record without what the wall clock decides (the planner's milliseconds)."""
    return {**trial, "actions": [{k: v for k, v in a.items() if k != "planning_ms"} for a in trial["actions"]]}


@pytest.fixture(scope="module")
def trial16(ros_node, tmp_path_factory):
    """Trial 16 through the node, with a bag; the node stopped before the tests look."""
    tmp = tmp_path_factory.mktemp("trial16")
    bag = tmp / "trial16.bag"
    import rospy
    import tf2_ros  # importable once the master fixture found ROS

    frames = tf2_ros.Buffer()
    tf_listener = tf2_ros.TransformListener(frames)
    with ros_node(tmp, "--sim", "--rosbag", str(bag)) as node:
        listener = node.listener
        listener.hooks["/speech"] = lambda m: node.say(ANSWER) if m.data.rstrip().endswith("?") else None
        sent = node.say(COMMAND)
        listener.wait_for(lambda: listener.on("/trial"), why="the /trial summary")
        first_inner = listener.on("/inner_speech")[0].wall
        assert node.process.poll() is None
        # a few more joint states while the robot stands still
        listener.wait_for(lambda: len(listener.on("/joint_states")) > 10 + len(
            [h for h in listener.on("/joint_states") if h.wall <= listener.on("/trial")[0].wall]), why="joint states")
        moved = json.loads(listener.texts("/trial")[0])["actions"][0]["object"]
        looked_up = frames.lookup_transform("world", moved, rospy.Time(0), rospy.Duration(5.0))
    tf_listener.unregister()
    return {"listener": listener, "bag": bag, "latency_s": first_inner - sent, "log": node.log(),
            "status": node.process.returncode, "tf": looked_up}


def test_inner_turns_come_in_order_before_the_speech_that_follows_them(trial16, expected):
    listener = trial16["listener"]
    said = sorted(listener.on("/inner_speech") + listener.on("/speech"), key=lambda h: h.wall)
    got = [("inner" if h.topic == "/inner_speech" else "overt", h.message.data) for h in said]
    want = [(u["kind"], u["text"]) for u in expected["utterances"] if u["kind"] in ("inner", "overt")]
    assert got == want
    assert got[0][0] == "inner" and any(kind == "overt" for kind, _ in got)
    # the first inner turn comes at 2 model seconds: 0.2 s at ten times real time, and some set-up
    assert 0.1 < trial16["latency_s"] < 3.0, trial16["latency_s"]


def test_the_trial_summary_is_what_run_json_gives(trial16, expected):
    summary = json.loads(trial16["listener"].texts("/trial")[0])
    assert {"success", "td_ms", "te_ms", "transparent"} <= set(summary)
    assert summary["success"] is True
    assert _comparable(summary) == _comparable(expected)


def test_every_trajectory_is_within_the_joint_limits_with_increasing_times(trial16, expected):
    limits = _limits()
    trajectories = [h.message for h in trial16["listener"].on("/arm_trajectory")]
    assert len(trajectories) >= 5  # approach, descent, lift, transit, lowering, retreat ...
    for trajectory in trajectories:
        names = list(trajectory.joint_names)
        assert names and all(n in limits for n in names)
        times = [p.time_from_start.to_sec() for p in trajectory.points]
        assert all(b > a for a, b in zip(times, times[1:])), times
        for point in trajectory.points:
            assert len(point.positions) == len(point.velocities) == len(names)
            for name, q, qd in zip(names, point.positions, point.velocities):
                lower, upper, velocity = limits[name]
                assert lower - 1e-6 <= q <= upper + 1e-6, (name, q)
                assert abs(qd) <= velocity + 1e-6, (name, qd)
    # the motion's length is the action's: the segments' durations add up to less than it (the
    # grasp and the release settle between them)
    total = sum(t.points[-1].time_from_start.to_sec() for t in trajectories)
    assert 0.5 * expected["actions"][0]["duration_s"] < total <= expected["actions"][0]["duration_s"]


def test_joint_states_flow_at_a_steady_rate_and_follow_the_motion(trial16):
    listener = trial16["listener"]
    states = listener.on("/joint_states")
    walls = np.array([h.wall for h in states])
    rate = (len(walls) - 1) / (walls[-1] - walls[0])
    assert 35 < rate < 60, rate
    assert np.percentile(np.diff(walls), 99) < 0.2  # no long gap, motion or not
    trajectories = listener.on("/arm_trajectory")
    start, end = trajectories[0].wall, trajectories[-1].wall
    names = list(trajectories[0].message.joint_names)
    during = [h.message for h in states if start <= h.wall <= end]
    assert len(during) >= 10
    moving = [s for s in during if any(abs(v) > 1e-3 for v in s.velocity)]
    assert len(moving) >= 5
    # the arm's joints go through the trajectories' positions: the last state is the last goal
    last = dict(zip(states[-1].message.name, states[-1].message.position))
    goal = dict(zip(names, trajectories[-1].message.points[-1].positions))
    assert all(abs(last[n] - goal[n]) < 1e-6 for n in goal)


def test_the_objects_are_tf_frames(trial16, expected):
    transforms = [t for h in trial16["listener"].on("/tf") for t in h.message.transforms]
    children = {t.child_frame_id for t in transforms}
    moved = expected["actions"][0]["object"]
    assert {"base_link", moved} <= children
    assert {t.header.frame_id for t in transforms} == {"world"}
    where = [(t.transform.translation.x, t.transform.translation.y, t.transform.translation.z)
             for t in transforms if t.child_frame_id == moved]
    assert np.linalg.norm(np.subtract(where[0], where[-1])) > 0.05  # it was carried across
    # a standard tf listener sees it where the node last put it
    found = trial16["tf"].transform.translation
    assert np.allclose((found.x, found.y, found.z), where[-1])


def test_a_bag_of_the_trial_reads_back(trial16, expected):
    import rosbag  # importable once the master fixture found ROS

    assert trial16["status"] == 0, trial16["log"]
    assert "Traceback" not in trial16["log"]
    with rosbag.Bag(str(trial16["bag"])) as bag:
        topics = set(bag.get_type_and_topic_info().topics)
        inner = [m.data for _, m, _ in bag.read_messages(topics=["/inner_speech"])]
        trials = [json.loads(m.data) for _, m, _ in bag.read_messages(topics=["/trial"])]
        partner = [m.data for _, m, _ in bag.read_messages(topics=["/partner_speech"])]
        states = bag.get_message_count("/joint_states")
    assert {"/partner_speech", "/inner_speech", "/speech", "/joint_states", "/arm_trajectory", "/tf", "/trial",
            "/rosout"} <= topics
    assert inner == [u["text"] for u in expected["utterances"] if u["kind"] == "inner"]
    assert partner == [COMMAND, ANSWER]
    assert [_comparable(t) for t in trials] == [_comparable(expected)]
    assert states > 50
    info = subprocess.run(["rosbag", "info", str(trial16["bag"])], capture_output=True, text=True, timeout=60)
    assert info.returncode == 0 and "/arm_trajectory" in info.stdout, info.stderr
