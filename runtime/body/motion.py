"""Planning one manipulation with one arm: IK for the approach, grasp, lift, transit, place
and retreat poses, collision-checked joint paths between them, re-planned with RRT-connect
where the straight line collides."""
from __future__ import annotations

import math
import time
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field

import numpy as np
import pybullet as p

from . import base
from .base import Stance
from .collision import FIXTURE_CLEARANCE, Carried, CollisionChecker, densify
from .kinematics import LEANS, IKGoal, Pepper
from .planner import plan_path
from .scene import World
from .trajectory import Segment, parametrize

APPROACH_HEIGHT = 0.05   # pre-grasp and pre-place poses stand this far above
GRASP_GAP = 0.002        # the tool point stops this far above the object's top
PLACE_GAP = 0.004        # the object is released this far above its resting height
GRASP_MAX_TILT = math.radians(50)
ATTITUDE_TOLERANCE = math.radians(1.5)


def _attitudes() -> list[tuple[float, float, float]]:
    """World up as seen in the hand frame, for a palm facing down and tipped forward and
    sideways by a few steps up to GRASP_MAX_TILT, least tipped first."""
    out = []
    for pitch in (0.0, 15.0, 30.0, 45.0):
        for roll in (0.0, -20.0, 20.0, -40.0, 40.0):
            a, b = math.radians(pitch), math.radians(roll)
            v = np.array((-math.sin(a), math.sin(b), math.cos(a) * math.cos(b)))
            if np.arccos(v[2] / np.linalg.norm(v)) <= GRASP_MAX_TILT:
                out.append(tuple(v / np.linalg.norm(v)))
    return sorted(out, key=lambda v: -v[2])


HAND_ATTITUDES = _attitudes()
# A box set down turned less than this from its own yaw counts as square.
SQUARE_TOLERANCE = math.radians(3)
CARRY_MAX_TILT = math.radians(2)
HANDOVER_MAX_TILT = math.radians(10)


# Each segment's label as the noun a message says it with ("during the descent").
_ACTIVITIES = {"approach": "the approach", "descend": "the descent", "lift": "the lift",
               "transit": "the transit", "place": "the placing", "retreat": "the retreat",
               "home": "the way home", "stow": "the stowing", "base": "the move of the base"}


def during(label: str) -> str:
    return _ACTIVITIES.get(label, f"the {label}")


# What happens when a segment ends.
GRASP, RELEASE, GIVE = "grasp", "release", "give"


@dataclass
class PlannedSegment:
    """A joint path, how it is checked, whether the hand holds the object along it, what
    happens at its end, and (once timed) its trajectory. An arm's path runs with the base
    at `stance`; a move of the base (label "base") has stances (x, y, yaw) for waypoints,
    and the arm held at `held` along it."""
    label: str
    waypoints: list[np.ndarray]
    carrying: bool
    checker: CollisionChecker
    stance: Stance = base.HOME
    replanned: bool = False
    then: str | None = None
    timed: Segment | None = None
    held: np.ndarray | None = None

    @property
    def moves_base(self) -> bool:
        return self.held is not None

    def arm_config(self) -> np.ndarray:
        """The arm's configuration along a move of the base."""
        if self.held is None:
            raise ValueError(f"{during(self.label)} moves the arm, not the base")
        return self.held

    def trajectory(self) -> Segment:
        """The timed trajectory, which `time_plan` gives every segment of a plan it accepts."""
        if self.timed is None:
            raise ValueError(f"{during(self.label)} has not been timed")
        return self.timed


@dataclass
class Plan:
    arm: str
    segments: list[PlannedSegment] = field(default_factory=list)
    grasp_point: tuple[float, float, float] = (0.0, 0.0, 0.0)
    carried: Carried | None = None
    # The carried object's own up axis in the hand frame: keeping it vertical keeps the
    # object upright whatever the hand's orientation.
    up_in_hand: tuple[float, float, float] = (0.0, 0.0, 1.0)
    # Milliseconds each move of the base took to check for collisions, for the benchmark.
    base_check_ms: list[float] = field(default_factory=list)

    def holding(self) -> Carried:
        """The carried object, which the plan has once its pick is planned."""
        if self.carried is None:
            raise ValueError("the plan holds nothing before its pick is planned")
        return self.carried


class Failure(Exception):
    """A domain-level reason the plan cannot be made; caught by the caller, never leaked."""


def _rotation(orn) -> np.ndarray:
    return np.array(p.getMatrixFromQuaternion(orn)).reshape(3, 3)


class MotionPlanner:
    def __init__(self, robot: Pepper, world: World, seed: int = 0,
                 clearance: float = FIXTURE_CLEARANCE) -> None:
        self.robot = robot
        self.world = world
        self.seed = seed
        # How close the hand may come to the furniture in this manipulation (grasp.py).
        self.clearance = clearance
        # Why `grasps` yielded nothing, once it has run and if it did not.
        self.grasp_problem = ""

    def _checker(self, ignored=(), carried: Carried | None = None, placed=None) -> CollisionChecker:
        return CollisionChecker(self.robot, self.world, set(ignored), carried, placed or {}, self.clearance)

    def _ik(self, arm: str, goal: IKGoal, checker: CollisionChecker, near, task: str):
        """`task` completes "the right arm cannot ..." ("lift the cup", "reach above the cup")."""
        hits = []

        def free(q) -> bool:
            hit = checker.collides(arm, q)
            hits.append(hit)
            return hit is None

        q = self.robot.solve_any(arm, goal, near=near, accept=free)
        if q is None and not hits:
            raise Failure(f"the {arm} arm cannot {task}")
        if q is None:
            raise Failure(f"the {arm} arm can {task} only by hitting {hits[0]}")
        return q

    def _path(self, arm: str, label: str, start, goal, checker: CollisionChecker,
              carrying: bool, seed: int) -> PlannedSegment:
        lower, upper = self.robot.lower[arm].copy(), self.robot.upper[arm].copy()
        # Knee and hip are sampled only between upright and the deepest lean: leaning back
        # or further forward never helps an arm over a table, and it strains the hip.
        lower[:2] = np.min(LEANS, axis=0)
        upper[:2] = 0.0
        waypoints, replanned = plan_path(
            start, goal, lower, upper, lambda q: checker.collides(arm, q) is not None, seed=seed)
        if waypoints is None:
            raise Failure(f"the {arm} arm finds no collision-free path for {during(label)}")
        return PlannedSegment(label, waypoints, carrying, checker, self.robot.stance, replanned)

    def _straight(self, arm: str, label: str, start, goal, line: IKGoal, origin,
                  checker: CollisionChecker, carrying: bool, steps: int = 4) -> PlannedSegment:
        """A Cartesian straight line: `line`'s point moves from `origin` to `line.target`,
        through IK waypoints each grown from the one before."""
        waypoints = [start]
        for k in range(1, steps):
            f = k / steps
            via = tuple(a + (b - a) * f for a, b in zip(origin, line.target))
            q = self.robot.solve(arm, IKGoal(line.point, via, line.axis, np.pi), waypoints[-1])
            if q is None:
                # Near the edge of the workspace the line may leave it: the joint-space line
                # to the goal, checked below like any other, is the fallback.
                break
            waypoints.append(q)
        waypoints.append(goal)
        for a, b in zip(waypoints, waypoints[1:]):
            hit = checker.path_collides(arm, densify(a, b, 0.02))
            if hit is not None:
                raise Failure(f"the {arm} arm would hit {hit} during {during(label)}")
        return PlannedSegment(label, waypoints, carrying, checker, self.robot.stance)

    def move_base(self, arm: str, goal: Stance, q_arm: np.ndarray, plan: Plan,
                  carried: Carried | None = None) -> None:
        """The straight move of the base from where it stands to `goal`, the arm held at
        `q_arm`; refused where the robot (or what it carries) would hit the furniture."""
        start = self.robot.stance
        if goal == start:
            return
        began = time.perf_counter()
        checker = self._checker(carried=carried)
        steps = max(1, int(np.ceil(max(np.hypot(goal.x - start.x, goal.y - start.y) / 0.02,
                                       abs(goal.yaw - start.yaw) / 0.03))))
        for q in densify(start.array(), goal.array(), np.max(np.abs(goal.array() - start.array())) / steps):
            self.robot.set_stance(base.stance_at(q))
            hit = checker.collides(arm, q_arm)
            if hit is not None:
                self.robot.set_stance(start)
                raise Failure(f"the base would hit {hit} on its way to where the {arm} arm reaches")
        plan.segments.append(PlannedSegment("base", [start.array(), goal.array()], carried is not None,
                                            checker, start, held=q_arm))
        plan.base_check_ms.append((time.perf_counter() - began) * 1000.0)

    def stow(self, arm: str, q_from: np.ndarray, plan: Plan) -> np.ndarray:
        """The arm folded home with what it holds, for the base to move."""
        home = self.robot.home(arm)
        plan.segments.append(self._path(arm, "stow", q_from, home, self._checker(carried=plan.holding()),
                                        True, self.seed + 3))
        return home

    def time_plan(self, plan: Plan, velocity_limit: np.ndarray, acceleration_limit: np.ndarray,
                  dt: float, check_every: int) -> None:
        """Time-parameterise every segment with toppra and check the timed path itself: the
        spline through a re-planned path's corners can cut them, so such a path is
        re-timed through a denser polyline before it is refused."""
        for planned in plan.segments:
            if planned.moves_base:
                self._time_base(plan.arm, planned, dt, check_every)
                continue
            self.robot.set_stance(planned.stance)
            for step in (None, 0.03):
                waypoints = planned.waypoints
                if step is not None:
                    waypoints = [waypoints[0]] + [q for a, b in zip(waypoints, waypoints[1:])
                                                  for q in densify(a, b, step)[1:]]
                timed = parametrize(waypoints, velocity_limit, acceleration_limit, dt)
                if timed is None:
                    raise Failure(f"toppra finds no feasible timing for {during(planned.label)}")
                samples = list(timed.q[::check_every]) + [timed.q[-1]]
                hit = planned.checker.path_collides(plan.arm, samples)
                if hit is None:
                    planned.timed = timed
                    break
            else:
                raise Failure(f"the timed path of the {plan.arm} arm hits {hit} during "
                              f"{during(planned.label)}")

    def _time_base(self, arm: str, planned: PlannedSegment, dt: float, check_every: int) -> None:
        start, goal = (base.stance_at(q) for q in planned.waypoints)
        timed = base.parametrize_move(start, goal, dt)
        if timed is None:
            raise Failure("toppra finds no feasible timing for the move of the base")
        for q in list(timed.q[::check_every]) + [timed.q[-1]]:
            self.robot.set_stance(base.stance_at(q))
            hit = planned.checker.collides(arm, planned.arm_config())
            if hit is not None:
                raise Failure(f"the timed move of the base hits {hit}")
        planned.timed = timed

    def _above(self, arm: str, point, hand_point, axis, max_tilt, checker, near, task: str):
        """The pose straight above `point` to come down from, and its configuration; lower
        approach heights are tried where the full one leaves the workspace."""
        failures = []
        for height in (APPROACH_HEIGHT, APPROACH_HEIGHT / 2):
            above = (point[0], point[1], point[2] + height)
            try:
                return above, self._ik(arm, IKGoal(hand_point, above, axis, max_tilt), checker,
                                       near, task)
            except Failure as exc:
                failures.append(exc)
        raise failures[-1]

    def grasp_point(self, obj: str) -> tuple[float, float, float]:
        pos, _ = self.world.object_pose(obj)
        top = pos[2] + self.world.spec.known_object(obj).height / 2
        return (pos[0], pos[1], top + GRASP_GAP)

    def place_point(self, obj: str, target) -> tuple[float, float, float]:
        """Where the tool point stands when the object is released at `target`."""
        spec = self.world.spec.known_object(obj)
        return (target[0], target[1], target[2] + PLACE_GAP + spec.height / 2 + GRASP_GAP)

    def reach_goal(self, arm: str, point) -> IKGoal:
        """The palm-down goal at `point` by which stances are judged before any IK."""
        return IKGoal(self.robot.tool[arm], tuple(point), (0.0, 0.0, 1.0))

    def grasps(self, arm: str, obj: str, target=None, place_stances: Iterable[Stance] = ()
               ) -> Iterator[tuple[np.ndarray, np.ndarray | None, Stance]]:
        """Collision-free grasp configurations from where the base stands, each with a seed
        for the place IK and the stance it is solved from: the first of `place_stances`
        from which the arm reaches the target holding the object that way.

        The hand keeps the object's attitude, so at the place the hand needs the grasp's
        attitude turned about the vertical: world up must read the same in the hand frame.
        Both are solved for each of a few such hand attitudes, the most upright first.

        Five arm joints that hold the hand's point and attitude leave its turn about the
        vertical to the arm: a box may land turned from the way it should stand, into its
        neighbour. Once every such solution is offered, each is offered again from the stance
        turned about the target by the box's error, which sets it down square."""
        robot = self.robot
        pick_stance = robot.stance
        stances = list(place_stances) or [pick_stance]
        squared: list[tuple[np.ndarray, np.ndarray, Stance]] = []
        grasp = self.grasp_point(obj)
        body = self.world.objects[obj]
        touching = self._checker(ignored=[body], placed={body: self.world.object_pose(obj)})
        self.grasp_problem = f"the {arm} arm cannot reach the {obj} without a collision"
        for attitude in HAND_ATTITUDES:
            q_grasp = robot.solve_any(
                arm, IKGoal(robot.tool[arm], grasp, attitude, ATTITUDE_TOLERANCE),
                accept=lambda q: touching.collides(arm, q) is None)
            if q_grasp is None:
                continue
            if target is None:
                for stance in stances:
                    yield q_grasp, None, stance
                continue
            self.grasp_problem = (f"the {arm} arm cannot reach the target of the {obj} holding "
                                  "it the way it can grasp it")
            for stance in stances:
                robot.set_stance(stance)
                q_place = robot.solve_any(arm, IKGoal(robot.tool[arm], self.place_point(obj, target),
                                                      attitude, ATTITUDE_TOLERANCE), near=q_grasp)
                if q_place is not None:
                    error = self._turn_error(arm, obj, q_grasp, q_place, pick_stance, stance)
                    if abs(error) > SQUARE_TOLERANCE:
                        squared.append((q_grasp, q_place, base.turned_about(stance, target, -error)))
                robot.set_stance(pick_stance)
                if q_place is not None:
                    yield q_grasp, q_place, stance
        yield from squared

    def _turn_error(self, arm: str, obj: str, q_grasp, q_place, pick_stance: Stance,
                    place_stance: Stance) -> float:
        """How far the object would stand turned from its own yaw if grasped at `q_grasp`
        and set down at `q_place`, modulo the turns that leave its footprint the same."""
        spec = self.world.spec.known_object(obj)
        if spec.shape != "box":
            return 0.0
        robot = self.robot
        robot.set_stance(pick_stance)
        robot.set_config(arm, q_grasp)
        hand_pos, hand_orn = robot.hand_pose(arm)
        pos, orn = self.world.object_pose(obj)
        inv_pos, inv_orn = p.invertTransform(hand_pos, hand_orn)
        _, rel_orn = p.multiplyTransforms(inv_pos, inv_orn, pos, orn)
        robot.set_stance(place_stance)
        robot.set_config(arm, q_place)
        _, placed = p.multiplyTransforms(*robot.hand_pose(arm), (0.0, 0.0, 0.0), rel_orn)
        yaw = _rotation(placed)[:, 0]
        period = math.pi / 2 if abs(spec.size[0] - spec.size[1]) < 1e-6 else math.pi
        error = math.atan2(yaw[1], yaw[0]) - spec.yaw
        return (error + period / 2) % period - period / 2

    def pick(self, arm: str, obj: str, q_start: np.ndarray, q_grasp: np.ndarray,
             plan: Plan) -> np.ndarray:
        """From `q_start`, approach, descend to `q_grasp` and lift; returns the lifted
        configuration."""
        robot, world = self.robot, self.world
        body = world.objects[obj]
        pos, orn = world.object_pose(obj)
        grasp = self.grasp_point(obj)
        start = {body: (pos, orn)}
        touching = self._checker(ignored=[body], placed=start)
        clear = self._checker(placed=start)
        robot.set_config(arm, q_grasp)
        hand_pos, hand_orn = robot.hand_pose(arm)
        # The hand comes down with the attitude it grasps with: world up in the hand frame.
        attitude = tuple(_rotation(hand_orn)[2])
        above, q_pre = self._above(arm, grasp, robot.tool[arm], attitude, CARRY_MAX_TILT,
                                   clear, q_grasp, f"reach above the {obj}")
        plan.segments.append(self._path(arm, "approach", q_start, q_pre, clear, False, self.seed))
        descend = self._straight(arm, "descend", q_pre, q_grasp,
                                 IKGoal(robot.tool[arm], grasp, attitude), above, touching, False)
        descend.then = GRASP
        plan.segments.append(descend)
        inv_pos, inv_orn = p.invertTransform(hand_pos, hand_orn)
        rel_pos, rel_orn = p.multiplyTransforms(inv_pos, inv_orn, pos, orn)
        plan.carried = Carried(body, rel_pos, rel_orn)
        plan.grasp_point = grasp
        carrying = self._checker(carried=plan.carried)
        plan.up_in_hand = up = tuple(_rotation(rel_orn)[:, 2])
        lifted = (pos[0], pos[1], pos[2] + APPROACH_HEIGHT)
        q_lift = self._ik(arm, IKGoal(rel_pos, lifted, up, CARRY_MAX_TILT), carrying, q_grasp,
                          f"lift the {obj}")
        plan.segments.append(self._straight(arm, "lift", q_grasp, q_lift,
                                            IKGoal(rel_pos, lifted, up), pos, carrying, True))
        return q_lift

    def place(self, arm: str, obj: str, target, q_from, plan: Plan, seed=None) -> np.ndarray:
        """Transit above the target centre and descend to just over it."""
        carried = plan.holding()
        carrying = self._checker(carried=carried)
        up = plan.up_in_hand
        release = (target[0], target[1], target[2] + PLACE_GAP)
        q_place = self._ik(arm, IKGoal(carried.position, release, up, CARRY_MAX_TILT),
                           carrying, seed, f"set the {obj} down at its target")
        above, q_above = self._above(arm, release, carried.position, up, CARRY_MAX_TILT,
                                     carrying, q_place, f"hold the {obj} above its target")
        plan.segments.append(self._path(arm, "transit", q_from, q_above, carrying, True,
                                        self.seed + 1))
        lower = self._straight(arm, "place", q_above, q_place,
                               IKGoal(carried.position, release, up), above, carrying, True)
        lower.then = RELEASE
        plan.segments.append(lower)
        return q_place

    def hand_over(self, arm: str, obj: str, point, q_from, plan: Plan) -> np.ndarray:
        """Transit so that the object's centre is at the partner's hand-over point."""
        carried = plan.holding()
        carrying = self._checker(carried=carried)
        q_give = self._ik(arm, IKGoal(carried.position, point, plan.up_in_hand,
                                      HANDOVER_MAX_TILT),
                          carrying, q_from, f"bring the {obj} to the hand-over point")
        transit = self._path(arm, "transit", q_from, q_give, carrying, True, self.seed + 1)
        transit.then = GIVE
        plan.segments.append(transit)
        return q_give

    def go_home(self, arm: str, q_from, plan: Plan, ignored=(), placed=None) -> None:
        plan.segments.append(self._path(arm, "home", q_from, self.robot.home(arm),
                                        self._checker(ignored=ignored, placed=placed), False,
                                        self.seed + 2))

    def retreat(self, arm: str, obj: str, q_from, plan: Plan) -> None:
        """Up and away from the released object, then home."""
        robot = self.robot
        robot.set_config(arm, q_from)
        body = self.world.objects[obj]
        # The object is released where the hand holds it at q_from.
        self._checker(carried=plan.carried).move_carried(arm)
        released = {body: self.world.object_pose(obj)}
        tool = robot.tool_point(arm)
        leaving = self._checker(ignored=[body], placed=released)
        up_goal = IKGoal(robot.tool[arm], tuple(tool + np.array((0, 0, APPROACH_HEIGHT))))
        q_up = self._ik(arm, up_goal, leaving, q_from, f"rise clear of the {obj} once it is placed")
        plan.segments.append(self._straight(arm, "retreat", q_from, q_up, up_goal, tuple(tool),
                                            leaving, False))
        self.go_home(arm, q_up, plan, placed=released)
