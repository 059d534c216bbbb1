"""A trial in wall-clock time. The model runs in its own time, far faster than the world;
on a robot its words and motions must come out when they happen. `Pace` holds the model
back until each event's time comes; `Player` turns the motions it is given into joint
states at a steady rate, as a robot's joint encoders would report them."""
from __future__ import annotations

import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from runtime.body.interface import Motion


class Stopped(Exception):
    """The node is shutting down: the trial that is running ends here."""


@dataclass
class Pace:
    """Lets the model's events out at their model times, `speed` model seconds per wall-clock
    second. Whatever holds the model up in the world — planning a motion, a partner thinking
    over an answer, a real arm moving — is time the model does not see: an event that comes
    late is let out at once and the clock starts again from it."""
    speed: float
    stopping: threading.Event
    _wall: float = 0.0
    _model: float = 0.0

    def start(self, t: float = 0.0) -> None:
        self._wall, self._model = time.monotonic(), t

    def wait(self, t: float) -> None:
        delay = self._wall + (t - self._model) / self.speed - time.monotonic()
        if delay > 0:
            if self.stopping.wait(delay):
                raise Stopped("the node is shutting down")
        elif t >= self._model:
            self.start(t)


@dataclass
class _Playing:
    motion: Motion
    wall_start: float


@dataclass
class Player:
    """Joint positions and velocities over time, from where the joints stand and the motion
    being played (each started at the wall-clock time it is given, sped up by `speed`).
    Thread-safe: the node's main thread plays motions, a timer thread samples them."""
    speed: float
    _positions: dict[str, float] = field(default_factory=dict)
    _playing: _Playing | None = None
    _lock: threading.Lock = field(default_factory=threading.Lock)

    def hold(self, names: list[str], positions: list[float]) -> None:
        """The joints stand still here (a new body, at home)."""
        with self._lock:
            self._positions = {n: float(q) for n, q in zip(names, positions)}
            self._playing = None

    def play(self, motion: Motion, wall_start: float) -> None:
        with self._lock:
            self._settle()
            self._playing = _Playing(motion, wall_start)

    def _settle(self) -> None:
        """The motion played so far ends where it ends (its last sample)."""
        if self._playing is not None:
            motion = self._playing.motion
            self._positions.update(zip(motion.joints, map(float, motion.segment.q[-1])))
            self._playing = None

    def sample(self, wall: float) -> tuple[dict[str, float], dict[str, float]]:
        """(positions, velocities) of every joint at wall-clock time `wall`."""
        with self._lock:
            positions, velocities = dict(self._positions), dict[str, float]()
            if self._playing is None:
                return positions, velocities
            motion, segment = self._playing.motion, self._playing.motion.segment
            t = (wall - self._playing.wall_start) * self.speed
            if t >= segment.duration:
                self._settle()
                return dict(self._positions), velocities
            t = max(t, 0.0)
            k = int(np.searchsorted(segment.times, t, side="right")) - 1
            k1 = min(k + 1, len(segment.times) - 1)
            span = segment.times[k1] - segment.times[k]
            a = (t - segment.times[k]) / span if span > 0 else 0.0
            q = (1 - a) * segment.q[k] + a * segment.q[k1]
            qd = (1 - a) * segment.qd[k] + a * segment.qd[k1]
            positions.update(zip(motion.joints, map(float, q)))
            velocities.update(zip(motion.joints, map(float, qd)))
            return positions, velocities


class Ticker(threading.Thread):
    """Calls `tick` every `period_s` of wall-clock time until `stopping` is set, on a fixed
    schedule (a late tick does not push the next ones back)."""

    def __init__(self, period_s: float, tick: Callable[[], None], stopping: threading.Event) -> None:
        super().__init__(name="ticker", daemon=True)
        self.period_s, self.tick, self.stopping = period_s, tick, stopping

    def run(self) -> None:
        next_at = time.monotonic()
        while not self.stopping.is_set():
            self.tick()
            next_at += self.period_s
            delay = next_at - time.monotonic()
            if delay < 0:  # fell behind (a busy machine): start the schedule again from now
                next_at, delay = time.monotonic(), 0.0
            self.stopping.wait(delay)
