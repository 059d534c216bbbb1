"""The message mapping alone (runtime/ros/messages.py), and the wall-clock pacing
(runtime/ros/playback.py): no ROS needed."""
from __future__ import annotations

import json
import threading
import time

import numpy as np
import pytest

from runtime.body.interface import Motion
from runtime.body.trajectory import Segment
from runtime.ros import messages as m
from runtime.ros.playback import Pace, Player, Stopped
from runtime.trial import Line, TrialResult, TrialSpec


def _motion(duration: float = 1.0, dt: float = 1 / 240, start_s: float = 0.0) -> Motion:
    times = np.append(np.arange(0.0, duration, dt), duration)
    q = np.stack([np.linspace(0.0, 1.0, len(times)), np.linspace(0.5, -0.5, len(times))], axis=1)
    qd = np.gradient(q, times, axis=0)
    return Motion("right", "approach", ("RShoulderPitch", "RElbowRoll"), start_s,
                  Segment(times, q, qd, np.gradient(qd, times, axis=0), 0.0))


def test_a_base_move_is_a_twist_for_as_long_as_it_lasts():
    move = m.base_move({"t": 1.0, "duration_s": 2.0, "dx": 0.4, "dy": -0.2, "dyaw": 0.5})
    assert move == m.BaseMove(1.0, 2.0, 0.4, -0.2, 0.5)
    assert m.twist(move) == m.Twist((0.2, -0.1, 0.0), (0.0, 0.0, 0.25))
    assert m.twist(m.BaseMove(0.0, 0.0, dx=1.0)) == m.STILL


def test_a_timed_segment_is_a_joint_trajectory():
    motion = _motion()
    trajectory = m.trajectory(motion, stamp_s=12.5)
    assert trajectory.stamp_s == 12.5 and trajectory.joint_names == motion.joints
    times = [p.time_from_start_s for p in trajectory.points]
    assert times[0] == 0.0 and times[-1] == pytest.approx(1.0)
    assert all(b > a for a, b in zip(times, times[1:]))
    assert len(trajectory.points) == len(range(0, len(motion.segment.times) - 1, m.TRAJECTORY_STRIDE)) + 1
    assert trajectory.points[-1].positions == pytest.approx((1.0, -0.5))
    assert all(len(p.velocities) == len(p.accelerations) == 2 for p in trajectory.points)


def test_a_segment_of_one_sample_is_a_trajectory_of_one_point():
    times = np.array([0.0])
    q = np.array([[0.1, 0.2]])
    motion = Motion("left", "home", ("A", "B"), 3.0, Segment(times, q, 0 * q, 0 * q, 0.0))
    assert [p.time_from_start_s for p in m.trajectory(motion, 0.0).points] == [0.0]


def test_lines_go_to_their_topics():
    assert m.said(Line(1.0, "robot", "inner", "a turn")) == (m.INNER_SPEECH, m.Text("a turn"))
    assert m.said(Line(1.0, "robot", "overt", "aloud")) == (m.SPEECH, m.Text("aloud"))
    assert m.said(Line(1.0, "partner", "partner", "a command")) is None
    assert m.said(Line(1.0, "robot", "log", "a log line")) is None


def test_poses_are_frames_in_the_world():
    out = m.frames(4.0, {"base_link": ((0, 0, 0), (0, 0, 0, 1)), "cup": ((0.5, 0.1, 0.8), (0, 0, 0.7071, 0.7071))})
    assert [(t.parent, t.child) for t in out.transforms] == [("world", "base_link"), ("world", "cup")]
    assert out.transforms[1].translation == (0.5, 0.1, 0.8) and out.stamp_s == 4.0


def test_joint_states_name_every_joint_once():
    state = m.joint_state(2.0, {"A": 0.1, "B": 0.2}, {"B": 1.5})
    assert state == m.JointState(2.0, ("A", "B"), (0.1, 0.2), (0.0, 1.5))


@pytest.mark.parametrize("text, state", [
    ("ok", "ok"), ("right-hot", "right-hot"), (" Batt-Low ", "batt-low"),
    ('{"battery": "ok", "right": "ok", "left": "ok"}', "ok"),
    ('{"battery": "low", "right": "hot"}', "batt-low"),
    ('{"right": "ko"}', "right-ko"), ('{"left": "hot", "right": "ok"}', "left-hot"),
])
def test_robot_states_as_names_or_json(text, state):
    assert m.robot_state(text) == state


@pytest.mark.parametrize("text, says", [
    ("sleepy", "unknown robot state 'sleepy': expected one of ok, batt-low"),
    ("", "unknown robot state ''"),
    ("{oops", "is not valid JSON"),
    ("[1, 2]", "unknown robot state '[1, 2]'"),
    ('{"wheels": "ok"}', "names 'wheels': it takes battery, right and left"),
    ('{"battery": "empty"}', "the battery is ok or low, not 'empty'"),
    ('{"left": "melted"}', "the left arm is ok, ko, hot, not 'melted'"),
    ('{"left": "hot", "right": "ko"}', "one arm's trouble at a time"),
])
def test_a_robot_state_the_node_cannot_take_says_why(text, says):
    with pytest.raises(m.BadInput) as error:
        m.robot_state(text)
    assert says in str(error.value)


def test_the_trial_summary_is_the_trial_record():
    result = TrialResult.failed(TrialSpec(3, "C1", "do it", (), None), True, "the body broke")
    summary = json.loads(m.trial(result).data)
    assert summary == result.to_json()
    assert summary["success"] is False and {"td_ms", "te_ms", "transparent"} <= set(summary)


# ---------------------------------------------------------------------------------- pacing

def test_the_pace_lets_events_out_at_their_model_times():
    pace = Pace(speed=20.0, stopping=threading.Event())
    pace.start()
    begun = time.monotonic()
    pace.wait(2.0)  # 2 model seconds at 20 times real time
    assert 0.09 < time.monotonic() - begun < 0.5


def test_a_late_event_starts_the_clock_again_from_it():
    pace = Pace(speed=10.0, stopping=threading.Event())
    pace.start()
    time.sleep(0.3)  # the model was held up 3 model seconds (planning, a partner thinking)
    pace.wait(1.0)  # late: out at once, and the clock now runs from it
    begun = time.monotonic()
    pace.wait(2.0)
    assert 0.07 < time.monotonic() - begun < 0.3


def test_a_pace_stops_when_the_node_does():
    stopping = threading.Event()
    pace = Pace(speed=1.0, stopping=stopping)
    pace.start()
    threading.Timer(0.05, stopping.set).start()
    with pytest.raises(Stopped):
        pace.wait(30.0)


def test_the_player_plays_a_motion_and_holds_its_end():
    player = Player(speed=1.0)
    player.hold(["RShoulderPitch", "RElbowRoll", "HeadYaw"], [0.0, 0.5, 0.3])
    motion = _motion(duration=1.0)
    player.play(motion, wall_start=100.0)
    positions, velocities = player.sample(100.5)
    assert positions["RShoulderPitch"] == pytest.approx(0.5, abs=1e-2) and positions["HeadYaw"] == 0.3
    assert velocities["RShoulderPitch"] == pytest.approx(1.0, abs=1e-2)
    positions, velocities = player.sample(102.0)
    assert positions["RShoulderPitch"] == pytest.approx(1.0) and positions["RElbowRoll"] == pytest.approx(-0.5)
    assert velocities == {}
