"""Pepper's holonomic base: where it may stand and how it gets there.

A stance is (x, y, yaw) of `base_link` on the floor. A move between two stances is the
straight line in x, y and yaw, time-parameterised with toppra like the arm's paths: the
path is parameterised by the distance travelled and the yaw, so the limits below bound the
speed over the floor itself, not each axis apart."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .trajectory import Segment, parametrize

# Pepper's base limits, the maxima NAOqi's ALMotion accepts in its move configuration
# (MaxVelXY, MaxVelTheta, MaxAccXY, MaxAccTheta), as qibullet's PepperBaseController states
# them (base_controller.py: MAX_LINEAR_VELOCITY 0.55 m/s, MAX_ANGULAR_VELOCITY 2.0 rad/s,
# MAX_LINEAR_ACCELERATION 0.55 m/s², MAX_ANGULAR_ACCELERATION 3.0 rad/s²).
LINEAR_VELOCITY = 0.55
ANGULAR_VELOCITY = 2.0
LINEAR_ACCELERATION = 0.55
ANGULAR_ACCELERATION = 3.0
_VELOCITY = np.array((LINEAR_VELOCITY, ANGULAR_VELOCITY))
_ACCELERATION = np.array((LINEAR_ACCELERATION, ANGULAR_ACCELERATION))

# Where the planner looks for a stance: turns on the spot first, then short moves around the
# stance the robot starts a trial at. The robot never drives far: the setting is one table.
_YAWS = tuple(math.radians(d) for d in (0, -20, 20, -40, 40, -60, 60, -80, 80))
_STEPS = (0.0, -0.10, 0.10, -0.20, 0.20)


@dataclass(frozen=True)
class Stance:
    x: float = 0.0
    y: float = 0.0
    yaw: float = 0.0

    def array(self) -> np.ndarray:
        return np.array((self.x, self.y, self.yaw))

    def to_local(self, point) -> np.ndarray:
        """A world point in the base frame."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        dx, dy = point[0] - self.x, point[1] - self.y
        return np.array((c * dx + s * dy, -s * dx + c * dy, point[2]))


HOME = Stance()


def travel_estimate(a: Stance, b: Stance) -> float:
    """Seconds of a rest-to-rest move at full acceleration (no cruise), for ordering stances."""
    distance = math.hypot(b.x - a.x, b.y - a.y)
    turn = abs(b.yaw - a.yaw)
    return max(2 * math.sqrt(distance / LINEAR_ACCELERATION), 2 * math.sqrt(turn / ANGULAR_ACCELERATION))


def candidates(origin: Stance, current: Stance) -> list[Stance]:
    """Stances around `origin`, nearest to `current` in travel time first (current itself first)."""
    found = {Stance(origin.x + dx, origin.y + dy, origin.yaw + yaw)
             for yaw in _YAWS for dx in _STEPS for dy in _STEPS}
    found.discard(current)
    ordered = sorted(found, key=lambda s: (travel_estimate(current, s), s.yaw, s.x, s.y))
    return [current] + ordered


def parametrize_move(start: Stance, goal: Stance, dt: float) -> Segment | None:
    """The fastest rest-to-rest straight move from `start` to `goal`, sampled every `dt`;
    its q holds (x, y, yaw) and its qd, qdd their rates."""
    dx, dy = goal.x - start.x, goal.y - start.y
    distance = math.hypot(dx, dy)
    unit = np.array((dx, dy)) / distance if distance > 0 else np.zeros(2)
    timed = parametrize([np.array((0.0, start.yaw)), np.array((distance, goal.yaw))],
                        _VELOCITY, _ACCELERATION, dt)
    if timed is None:
        return None

    def spread(values: np.ndarray) -> np.ndarray:
        """(distance, yaw) columns as (x, y, yaw) columns."""
        return np.column_stack((values[:, 0] * unit[0], values[:, 0] * unit[1], values[:, 1]))

    q = spread(timed.q) + np.array((start.x, start.y, 0.0))
    return Segment(timed.times, q, spread(timed.qd), spread(timed.qdd), timed.planning_ms)


def ratios(segment: Segment) -> tuple[float, float]:
    """Largest speed and acceleration over their limits: over the floor, and in yaw."""
    speed = np.column_stack((np.linalg.norm(segment.qd[:, :2], axis=1), np.abs(segment.qd[:, 2])))
    accel = np.column_stack((np.linalg.norm(segment.qdd[:, :2], axis=1), np.abs(segment.qdd[:, 2])))
    return float(np.max(speed / _VELOCITY)), float(np.max(accel / _ACCELERATION))


def turned_about(stance: Stance, point, angle: float) -> Stance:
    """The stance turned by `angle` about the vertical through `point`: whatever the robot
    holds at that point stays there, turned by the same angle."""
    c, s = math.cos(angle), math.sin(angle)
    dx, dy = stance.x - point[0], stance.y - point[1]
    return Stance(point[0] + c * dx - s * dy, point[1] + s * dx + c * dy, stance.yaw + angle)


def move_record(t: float, move: Segment) -> dict:
    """A timed move as an action record lists it: its start, duration, and displacement in
    the base's frame at its start (dx forward, dy left, dyaw anticlockwise)."""
    start, end = stance_at(move.q[0]), stance_at(move.q[-1])
    dx, dy, _ = start.to_local((end.x, end.y, 0.0))
    return {"t": round(t, 4), "duration_s": round(move.duration, 4), "dx": round(float(dx), 4),
            "dy": round(float(dy), 4), "dyaw": round(end.yaw - start.yaw, 4)}


def describe_moves(moves: list[dict]) -> str:
    """An action record's moves of the base as words: ", the base turned 60° and moved 0.10 m"."""
    return "".join(f", the base turned {math.degrees(m['dyaw']):.0f}° and moved "
                   f"{math.hypot(m['dx'], m['dy']):.2f} m" for m in moves)


def stance_at(q: np.ndarray) -> Stance:
    return Stance(float(q[0]), float(q[1]), float(q[2]))
