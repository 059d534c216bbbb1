"""The node's topics and what goes on each, as plain data: a trial's records (its lines, its
motions, its actions, its result) become the fields of ROS messages, and the text that
arrives on the input topics becomes what the node acts on.

Nothing here imports ROS: a transport (`transport_ros1` today) turns these dataclasses into
its own message classes, field for field, so that another transport (ROS 2) is a module of
its own and this mapping stays as it is.
"""
from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from runtime.body.interface import Motion
from runtime.body.robot import STATES
from runtime.trial import Line, TrialResult

# The frame the objects' and the robot's poses are given in: the simulated world's origin.
WORLD_FRAME = "world"
# Toppra's samples come every 1/240 s; every fourth of them (60 Hz, the rate the planner
# checked the path for collisions at) is plenty for a joint trajectory controller.
TRAJECTORY_STRIDE = 4


@dataclass(frozen=True)
class Topic:
    name: str
    type: str  # the ROS message type, package/Name


PARTNER_SPEECH = Topic("/partner_speech", "std_msgs/String")
ROBOT_STATE = Topic("/robot_state", "std_msgs/String")
JOINT_STATES = Topic("/joint_states", "sensor_msgs/JointState")  # published with --sim, read with --real
INNER_SPEECH = Topic("/inner_speech", "std_msgs/String")
SPEECH = Topic("/speech", "std_msgs/String")
ARM_TRAJECTORY = Topic("/arm_trajectory", "trajectory_msgs/JointTrajectory")
CMD_VEL = Topic("/cmd_vel", "geometry_msgs/Twist")
TF = Topic("/tf", "tf2_msgs/TFMessage")
TRIAL = Topic("/trial", "std_msgs/String")
# The node's answer to input it cannot take (why, and what it takes instead).
FEEDBACK = Topic("/feedback", "std_msgs/String")

PUBLISHED = (INNER_SPEECH, SPEECH, JOINT_STATES, ARM_TRAJECTORY, CMD_VEL, TF, TRIAL, FEEDBACK)


class BadInput(ValueError):
    """A message on an input topic that the node cannot take; the text says why."""


# ------------------------------------------------------------------------------ messages

@dataclass(frozen=True)
class Text:
    data: str


@dataclass(frozen=True)
class JointState:
    stamp_s: float
    name: tuple[str, ...]
    position: tuple[float, ...]
    velocity: tuple[float, ...] = ()


@dataclass(frozen=True)
class TrajectoryPoint:
    positions: tuple[float, ...]
    velocities: tuple[float, ...]
    accelerations: tuple[float, ...]
    time_from_start_s: float


@dataclass(frozen=True)
class JointTrajectory:
    stamp_s: float
    joint_names: tuple[str, ...]
    points: tuple[TrajectoryPoint, ...]


@dataclass(frozen=True)
class Twist:
    linear: tuple[float, float, float]
    angular: tuple[float, float, float]


STILL = Twist((0.0, 0.0, 0.0), (0.0, 0.0, 0.0))


@dataclass(frozen=True)
class Transform:
    parent: str
    child: str
    translation: tuple[float, float, float]
    rotation: tuple[float, float, float, float]  # x, y, z, w (PyBullet's order and ROS's)


@dataclass(frozen=True)
class Transforms:
    stamp_s: float
    transforms: tuple[Transform, ...]


# ------------------------------------------------------------------------------ records → messages

def said(line: Line) -> tuple[Topic, Text] | None:
    """Where a line of the trial goes: inner turns to /inner_speech, what the robot says aloud
    to /speech; the partner's own words came in on /partner_speech, and log lines go to the log."""
    if line.speaker != "robot":
        return None
    topic = {"inner": INNER_SPEECH, "overt": SPEECH}.get(line.kind)
    return None if topic is None else (topic, Text(line.text))


def trajectory(motion: Motion, stamp_s: float, stride: int = TRAJECTORY_STRIDE) -> JointTrajectory:
    """A toppra-timed segment as a JointTrajectory: every `stride`-th sample and the last, with
    the positions, velocities and accelerations toppra gave them."""
    segment = motion.segment
    last = len(segment.times) - 1
    indices = list(range(0, last, stride)) + [last]
    points = tuple(TrajectoryPoint(tuple(map(float, segment.q[k])), tuple(map(float, segment.qd[k])),
                                   tuple(map(float, segment.qdd[k])), float(segment.times[k]))
                   for k in indices)
    return JointTrajectory(stamp_s, motion.joints, points)


def joint_state(stamp_s: float, positions: Mapping[str, float], velocities: Mapping[str, float]) -> JointState:
    names = tuple(positions)
    return JointState(stamp_s, names, tuple(float(positions[n]) for n in names),
                      tuple(float(velocities.get(n, 0.0)) for n in names))


def frames(stamp_s: float, poses: Mapping[str, tuple[Sequence[float], Sequence[float]]]) -> Transforms:
    """Each named pose (position, quaternion x y z w) as a frame of its own in the world frame."""
    return Transforms(stamp_s, tuple(
        Transform(WORLD_FRAME, name, _vec3(pos), _quaternion(orn)) for name, (pos, orn) in poses.items()))


def _vec3(v: Sequence[float]) -> tuple[float, float, float]:
    x, y, z = v
    return (float(x), float(y), float(z))


def _quaternion(q: Sequence[float]) -> tuple[float, float, float, float]:
    x, y, z, w = q
    return (float(x), float(y), float(z), float(w))


def trial(result: TrialResult) -> Text:
    """The trial's record, as `run --json` writes it: success, td_ms, te_ms, transparent and the rest."""
    return Text(json.dumps(result.to_json(), sort_keys=False))


@dataclass(frozen=True)
class BaseMove:
    """A move of the robot's base, in the base's own frame at its start: forward `dx`, left
    `dy` (metres) and turned `dyaw` (radians, anticlockwise), over `duration_s`."""
    t: float
    duration_s: float
    dx: float = 0.0
    dy: float = 0.0
    dyaw: float = 0.0


def base_move(move: Mapping[str, Any]) -> BaseMove:
    """A move of the base as an action record lists it (one of its "base_moves")."""
    return BaseMove(**move)


def twist(move: BaseMove) -> Twist:
    """The constant velocity that makes the move in its time, for /cmd_vel while it lasts."""
    if move.duration_s <= 0:
        return STILL
    d = move.duration_s
    return Twist((move.dx / d, move.dy / d, 0.0), (0.0, 0.0, move.dyaw / d))


# ------------------------------------------------------------------------------ input → what the node does

ARM_CONDITIONS = ("ok", "ko", "hot")


def robot_state(text: str) -> str:
    """The robot state a /robot_state message reports, as the DSL names it.

    Either the name itself (`ok`, `batt-low`, `right-hot` ...) or JSON with the battery and
    each arm: `{"battery": "ok"|"low", "right": "ok"|"ko"|"hot", "left": ...}` (a key left out
    is ok). A low battery stops every motion, so it is the state whatever the arms are; the
    model knows one arm's trouble at a time."""
    text = text.strip()
    if text.lower() in STATES:
        return text.lower()
    if not text.startswith("{"):
        raise BadInput(f"unknown robot state {text!r}: expected one of {', '.join(STATES)}, "
                       f"or JSON like {{\"battery\": \"ok\", \"right\": \"hot\", \"left\": \"ok\"}}")
    try:
        report = json.loads(text)
    except json.JSONDecodeError as error:
        raise BadInput(f"the robot state {text!r} is not valid JSON: {error.msg} at character {error.pos}") from None
    unknown = sorted(set(report) - {"battery", "right", "left"})
    if unknown:
        raise BadInput(f"the robot state names {', '.join(map(repr, unknown))}: it takes battery, right and left")
    battery = report.get("battery", "ok")
    if battery not in ("ok", "low"):
        raise BadInput(f"the battery is ok or low, not {battery!r}")
    arms = {arm: report.get(arm, "ok") for arm in ("right", "left")}
    bad = {arm: value for arm, value in arms.items() if value not in ARM_CONDITIONS}
    if bad:
        arm, value = next(iter(bad.items()))
        raise BadInput(f"the {arm} arm is {', '.join(ARM_CONDITIONS)}, not {value!r}")
    if battery == "low":
        return "batt-low"
    troubled = [f"{arm}-{value}" for arm, value in arms.items() if value != "ok"]
    if len(troubled) > 1:
        raise BadInput(f"both arms are in trouble ({' and '.join(troubled)}): the model knows one arm's trouble at "
                       f"a time, so the node keeps the state it had")
    return troubled[0] if troubled else "ok"
