"""The hands and the movements ACT-R 7.27's manual module makes with them: punch, peck,
peck-recoil, and the aimed movements (plies) of a hand or of a cursor it holds, each with its
features, its Fitts's-law times and the events it schedules when it is performed.

A movement works through the module that performs it, described by `Hands` (the manual module
is one); positions are in keyboard units for hands, pixels for cursors.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any, Protocol, cast

import numpy as np

from runtime.engine.actr_random import single
from runtime.engine.devices import DeviceList, Devices
from runtime.engine.keyboard import PLACES, Point, standard_offsets
from runtime.engine.pm import Movement, PmModule

MOUSE = ("motor", "cursor", "mouse")


def single_text(x: float) -> str:
    """A single float as SBCL prints it (the shortest digits that read back)."""
    return str(np.float32(x))


def polar_move(loc: tuple[float, ...], r: float, theta: float) -> tuple[float, ...]:
    """ACT-R's polar-move-xy: the point (rounded to whole units) r away in direction theta."""
    x, y = polar_move_xy(loc, r, theta)
    return (x, y, *loc[2:])


def polar_move_xy(loc: tuple[float, ...], r: float, theta: float) -> Point:
    return (round(loc[0] + r * math.cos(theta)), round(loc[1] + r * math.sin(theta)))


def to_polar(start: tuple[float, ...], end: tuple[float, ...]) -> tuple[float, float]:
    """ACT-R's xy-to-polar, in single floats: distance and direction from start to end."""
    dx, dy = end[0] - start[0], end[1] - start[1]
    distance = single(math.hypot(dx, dy))
    return distance, single(math.atan2(dy, dx)) if distance else 0.0


@dataclass
class HandPos:
    """Where a hand is: its point, each finger's offset, the cursor target it moves (other)."""

    loc: Point
    fingers: dict[str, Point]
    target: tuple[float, ...] | None = None  # a cursor's coordinates once a move-cursor is done
    device: DeviceList | None = None

    def finger(self, finger: str) -> Point:
        dx, dy = self.fingers[finger]
        return (self.loc[0] + dx, self.loc[1] + dy)


@dataclass
class Hand:
    name: str
    pos: HandPos
    next: HandPos | None = None  # where the movements prepared leave it
    device: DeviceList | None = None

    def position(self, current: bool = True) -> HandPos:
        return self.pos if current or self.next is None else self.next

    def device_for(self, current: bool = True) -> DeviceList | None:
        if not current and self.next is not None and self.next.device is not None:
            return self.next.device
        return self.device


def home_position(hand: str) -> HandPos:
    return HandPos(PLACES[f"{hand}-HOME"].hand, standard_offsets(hand))


# ---------------------------------------------------------------------------- movements


def _distance_equal(a: float, b: float) -> bool:
    return abs(a - b) < 2.0  # ACT-R: distances within two degrees re-use the feature


def _direction_equal(a: float, b: float) -> bool:
    delta = abs(a - b)
    return delta < math.pi / 4 or delta > 7 / 4 * math.pi


@dataclass(eq=False)
class Punch(Movement):
    style = "PUNCH"
    feature_slots = ("HAND", "FINGER")

    def differences(self, last: Movement) -> int:
        if self.feature("HAND") != last.feature("HAND"):
            return 2
        return 0 if self.feature("FINGER") == last.feature("FINGER") else 1

    def exec_time(self, module: PmModule) -> float:
        return single(module.initiation_s() + single(module.param(":KEY-CLOSURE-TIME")))

    def finish_time(self, module: PmModule) -> float:
        return single(single(module.initiation_s() + module.burst_s()) + module.burst_s())

    def output_events(self, module: PmModule) -> None:
        hands = _hands(module)
        hand = self.feature("HAND")
        hands.notify_at(self.exec_s, hand, "PUNCH", hands.hand(hand).pos.finger(self.feature("FINGER")), self)


@dataclass(eq=False)
class Hfrt(Movement):
    """A movement of a hand or finger by r (distance) and theta (direction)."""

    feature_slots = ("HAND", "FINGER", "R", "THETA")

    def differences(self, last: Movement) -> int:
        if self.feature("HAND") != last.feature("HAND"):
            return self.num_possible() - 1
        if self.feature("FINGER") != last.feature("FINGER"):
            return self.num_possible() - 2
        return (not _distance_equal(self.feature("R"), last.feature("R"))) + \
            (not _direction_equal(self.feature("THETA"), last.feature("THETA")))

    def fitts(self, module: PmModule, coefficient: float, width: float = 1.0) -> float:
        return _hands(module).fitts(coefficient, self.feature("R"), width)


@dataclass(eq=False)
class Peck(Hfrt):
    style = "PECK"

    def prepare_features(self, module: PmModule) -> None:
        self.updated_pos = _hands(module).moved_finger(self.feature("HAND"), self.feature("FINGER"),
                                                        self.feature("R"), self.feature("THETA"))

    def exec_time(self, module: PmModule) -> float:
        fitts = self.fitts(module, module.param(":PECK-FITTS-COEFF"))
        return single(module.initiation_s() + max(module.burst_s(), module.randomize(fitts)))

    def output_events(self, module: PmModule) -> None:
        hands = _hands(module)
        hand = self.feature("HAND")
        hands.schedule_s(self.exec_s, hands.place_hand, hand, self.updated_pos, output=None)
        hands.notify_at(self.exec_s, hand, "PECK", self.updated_pos.finger(self.feature("FINGER")), self)


@dataclass(eq=False)
class PeckRecoil(Hfrt):
    style = "PECK"  # ACT-R counts a peck-recoil as a peck when comparing features
    move_s: float = 0.0

    def exec_time(self, module: PmModule) -> float:
        self.move_s = max(module.burst_s(), self.fitts(module, module.param(":PECK-FITTS-COEFF")))
        return single(module.initiation_s() + max(module.burst_s(), module.randomize(self.move_s)))

    def finish_time(self, module: PmModule) -> float:
        return single(single(self.exec_s + module.burst_s()) + max(module.burst_s(), module.randomize(self.move_s)))

    def output_events(self, module: PmModule) -> None:
        hands = _hands(module)
        hand = self.feature("HAND")
        start = hands.hand(hand).pos.finger(self.feature("FINGER"))
        hands.notify_at(self.exec_s, hand, "PECK-RECOIL",
                         polar_move(start, self.feature("R"), self.feature("THETA")), self)


@dataclass(eq=False)
class Ply(Hfrt):
    """An aimed movement (ACT-R's ply): of the whole hand, or of a cursor the hand holds."""

    style = "PLY"
    width: float = 1.0
    coefficient: float = 0.1

    def num_possible(self) -> int:
        return len(self.feature_slots)

    def exec_time(self, module: PmModule) -> float:
        fitts = _hands(module).fitts(self.coefficient, self.feature("R"), self.width)
        return single(module.initiation_s() + module.randomize(fitts))


@dataclass(eq=False)
class HandPly(Ply):
    """A hand moved (point-hand-at-key, hand-to-home, hand-to-mouse): the fingers' new
    offsets (None: as they are), the device the hand is on when it gets there."""

    offsets: dict[str, Point] | None = None
    device: DeviceList | None = None

    def prepare_features(self, module: PmModule) -> None:
        hands = _hands(module)
        hand = hands.hand(self.feature("HAND")).position(current=False)
        fingers = dict(hand.fingers) if self.offsets is None else {**hand.fingers, **self.offsets}
        self.updated_pos = replace(hand, loc=polar_move_xy(hand.loc, self.feature("R"), self.feature("THETA")),
                                   fingers=fingers, device=self.device)

    def output_events(self, module: PmModule) -> None:
        hands = _hands(module)
        hand = self.feature("HAND")
        if self.device is not None:
            hands.schedule_s(self.exec_s, hands.set_hand_device, hand, self.device, output=None, priority=1)
        r, theta = self.feature("R"), self.feature("THETA")
        hands.schedule_s(self.exec_s, hands.place_hand, hand, self.updated_pos,
                          details=f"MOVE-A-HAND {hand} {single_text(r)} {single_text(theta)}")


@dataclass(eq=False)
class CursorPly(Ply):
    """The cursor the hand holds moved to `target` (x y z pixels), in steps with
    :incremental-mouse-moves."""

    target: tuple[float, ...] = ()
    cursor: DeviceList = MOUSE
    start: tuple[float, ...] = ()

    def prepare_features(self, module: PmModule) -> None:
        hand = _hands(module).hand(self.feature("HAND")).position(current=False)
        self.updated_pos = replace(hand, target=self.target)

    def output_events(self, module: PmModule) -> None:
        hands = _hands(module)
        hand = self.feature("HAND")
        step = hands.param(":INCREMENTAL-MOUSE-MOVES")
        if step is not None:
            total_ms = round(single(self.exec_s * 1000))
            step_ms = 50 if step is True else round(single(step * 1000))
            steps = max(1, round(total_ms / step_ms))
            start = tuple(hands.devices.notify(self.cursor, ["CURRENT-POSITION"]) or self.start)
            for k in range(1, steps):
                moved = _minimum_jerk(k * step_ms, self.feature("R"), total_ms)
                loc = polar_move(start, hands.angle_to_pixels(moved), self.feature("THETA"))
                hands.schedule_ms(k * step_ms, hands.notify, self.cursor, hand, "MOVE-CURSOR", loc, self,
                                   output=None)
        hands.schedule_s(self.exec_s, hands.notify, self.cursor, hand, "MOVE-CURSOR", self.target, self,
                          output=None)
        hands.schedule_s(self.exec_s, hands.place_hand, hand, self.updated_pos, output=None)


def _minimum_jerk(t_ms: float, distance: float, total_ms: float) -> float:
    """How far a minimum-jerk movement of `distance` lasting `total_ms` has gone at `t_ms`."""
    if t_ms >= total_ms:
        return distance
    if t_ms <= 0 or total_ms <= 0:
        return 0
    f = t_ms / total_ms
    return distance * (10 * f ** 3 - 15 * f ** 4 + 6 * f ** 5)


def _hands(module: PmModule) -> Hands:
    return cast(Hands, module)


class Hands(Protocol):
    """What a movement needs of the module performing it."""

    devices: Devices

    def hand(self, name: str) -> Hand: ...

    def param(self, name: str) -> Any: ...

    def initiation_s(self) -> float: ...

    def burst_s(self) -> float: ...

    def randomize(self, seconds: float) -> float: ...

    def fitts(self, coefficient: float, distance: float, width: float = 1.0) -> float: ...

    def moved_finger(self, hand_name: str, finger: str, r: float, theta: float) -> HandPos: ...

    def angle_to_pixels(self, angle: float) -> int: ...

    def schedule_s(self, seconds: float, action: Any, *args: Any, details: str | None = None,
                   output: str | None = "high", priority: float = 0) -> None: ...

    def schedule_ms(self, delay_ms: int, action: Any, *args: Any, details: str | None = None,
                    priority: float = 0, output: str | None = "low", maintenance: bool = False) -> Any: ...

    def notify_at(self, delay_s: float, hand: str, style: str, loc: tuple[float, ...], movement: Movement) -> None: ...

    def notify(self, device: DeviceList | None, hand: str, style: str, loc: tuple[float, ...],
               movement: Movement) -> None: ...

    def place_hand(self, hand_name: str, pos: HandPos) -> None: ...

    def set_hand_device(self, hand_name: str, device: DeviceList | None) -> None: ...
