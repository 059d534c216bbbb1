"""The body as the motor module sees it: request an action, get its record.

The body knows objects, surfaces, relations, arms and robot states; it never imports the
cognitive engine."""
from __future__ import annotations

import json
import time
from collections.abc import Callable, Iterable, Iterator, Mapping
from dataclasses import asdict, dataclass, field, replace
from typing import TypedDict, Unpack

import numpy as np
import pybullet as p

from . import base, render
from .base import Stance
from .client import connect
from .collision import CollisionChecker
from .execute import KINEMATIC_STRIDE, PHYSICS_DT, SETTLE_S, Executor, Grasp
from .grasp import grip, refusal
from .kinematics import ACCELERATION_LIMIT, ARMS, IKGoal, Pepper
from .motion import GIVE, GRASP, RELEASE, Failure, MotionPlanner, Plan, during
from .relations import resolve
from .robot import RobotState
from .scene import build_world
from .spec import SceneSpec, Target
from .trajectory import Segment

VERBS = ("pick-place", "hand-over")
# A stance other than where the base stands is tried only where a workspace sample comes this
# close to the goal (metres, plus 0.05 m per radian of the hand's tilt from palm down), and
# STANCE_TRAVEL per second of the move counts against it. At most STANCES_TRIED such
# stances are tried for each pick and each place, the best first.
STANCE_REACH = 0.08
STANCE_TRAVEL = 0.005
STANCES_TRIED = 3
RECORD_KEYS = ("t", "verb", "object", "arm", "target", "planned", "executed", "duration_s",
               "planning_ms", "max_vel_ratio", "max_acc_ratio", "placement_error_m",
               "handed_over", "reason", "base_moves")


class LayoutError(ValueError):
    """A reset cannot set `object` where it should stand; `reason` says why."""

    def __init__(self, obj: str, reason: str) -> None:
        super().__init__(f"cannot lay out {obj}: {reason}")
        self.object = obj
        self.reason = reason


@dataclass(frozen=True)
class ActionRequest:
    """`verb` is pick-place (take `object` and put it at `target`) or hand-over (take it to
    the scene's hand-over point, where the partner takes it); `arm` None lets the body
    choose; `t` is the model time the action starts at, copied into the record."""
    verb: str
    object: str
    arm: str | None = None
    target: Target | None = None
    t: float = 0.0


@dataclass
class ActionRecord:
    """What happened: an entry of the `actions` that `run --json` prints. The ratios are the largest |q̇|/limit and
    |q̈|/limit over the executed trajectory against the URDF velocity limits and the stated
    acceleration limits; placement_error_m is the distance from the object's measured final
    centre to its target (for a hand-over, to the hand-over point); `reason` says why an
    action was refused or failed, or, for an executed one, the risk it ran. `base_moves`
    lists the moves of the base the action made, in order: the model time each starts at,
    its duration, and how far it goes in the base's own frame at its start (forward dx, left
    dy in metres, turned dyaw in radians, anticlockwise), as the ROS node's /cmd_vel takes
    them; the ratios cover them too, against the base's speed and acceleration limits over
    the floor and in yaw."""
    t: float
    verb: str
    object: str
    arm: str | None
    target: str | None
    planned: bool
    executed: bool
    duration_s: float
    planning_ms: float
    max_vel_ratio: float
    max_acc_ratio: float
    placement_error_m: float | None
    handed_over: bool
    reason: str | None
    base_moves: list[dict] = field(default_factory=list)

    def to_json(self) -> dict:
        return {k: v for k, v in asdict(self).items() if k in RECORD_KEYS}

    def dumps(self) -> str:
        return json.dumps(self.to_json(), sort_keys=False)


class _Outcome(TypedDict, total=False):
    """An ActionRecord's fields other than its duration and those its request gives."""
    arm: str | None
    planned: bool
    executed: bool
    planning_ms: float
    max_vel_ratio: float
    max_acc_ratio: float
    placement_error_m: float | None
    handed_over: bool
    reason: str | None
    base_moves: list[dict]


def _holding(grasp: Grasp | None) -> Grasp:
    """The grasp a plan lets go of: the segment that grasps always comes before."""
    if grasp is None:
        raise ValueError("the plan lets go of an object it has not grasped")
    return grasp


Progress = Callable[[str, float], None]


@dataclass(frozen=True)
class Motion:
    """One timed segment of an action as it starts: the arm, the segment's label, the URDF
    names of the joints its samples hold (in their order), and the model time it starts at
    (the action's `t` plus the time the action has taken so far)."""
    arm: str
    label: str
    joints: tuple[str, ...]
    start_s: float
    segment: Segment


# Another party to each motion (a robot middleware publishing it, a real robot following
# it): called as each segment starts, before the body runs it; a reason returned fails the
# action there, as a collision would.
Follower = Callable[[Motion], "str | None"]
# A party driving the base (a robot middleware): called with each move of the base, as the
# action record lists it, as the move starts and before the body runs it.
BaseFollower = Callable[[dict], None]


@dataclass
class ExecutionStats:
    """Details of the last executed action: its segments, which of them RRT-connect
    re-planned, toppra's time per segment of the arm and per move of the base, the time
    each move of the base took to check for collisions, the wall-clock and
    simulated seconds of its execution (and its process CPU seconds, which other load on
    the machine does not inflate), and each moved joint's largest |q̇|/limit against
    its URDF limit (knee, hip, then the five arm joints)."""
    segments: list[str]
    replanned: list[str]
    toppra_ms: list[float]
    base_toppra_ms: list[float]
    base_check_ms: list[float]
    execution_wall_s: float
    execution_cpu_s: float
    simulated_s: float
    joint_vel_ratios: list[float]


class Body:
    """One simulated robot in one scene. `state` is a robot state (ok, batt-low, right-ko,
    left-ko, right-hot, left-hot); `mode` is kinematic or dynamic; `model` is reduced
    (finger, hand and wheel joints fixed) or full."""

    def __init__(self, scene: SceneSpec, state: str = "ok", mode: str = "kinematic",
                 model: str = "reduced", seed: int = 0) -> None:
        if model not in ("reduced", "full"):
            raise ValueError(f"unknown model {model!r}; expected reduced or full")
        self.spec = scene
        self.state = RobotState(state)
        self.mode = mode
        self.seed = seed
        client = connect()
        # None once closed.
        self.client: int | None = client
        p.setGravity(0, 0, -9.81, physicsClientId=client)
        p.setTimeStep(PHYSICS_DT, physicsClientId=client)
        self.robot = Pepper(client, reduced=model == "reduced")
        self.world = build_world(client, scene)
        self.handed_over: set[str] = set()
        self.last_stats: ExecutionStats | None = None
        self.follower: Follower | None = None
        self.base_follower: BaseFollower | None = None
        self._recorder: render.Recorder | None = None
        # The model time up to which the recording shows the trial.
        self._recorded_to = 0.0
        self.executor = Executor(self.robot, self.world, mode, self._frame)
        self.reset()

    def close(self) -> None:
        if self.client is not None:
            p.disconnect(self.client)
            self.client = None

    # -- scene -----------------------------------------------------------------------------
    def reset(self, table: Iterable[str] | Mapping[str, Target] = ()) -> None:
        """Robot home; the objects named in `table` on the main surface (at the scene's
        layout, or at the targets given), every other object at its start. A target that
        does not resolve raises LayoutError."""
        self.robot.go_home()
        self.handed_over.clear()
        for obj in self.spec.objects:
            if obj.name not in self.world.objects:
                self.world.objects[obj.name] = self.world.recreate(obj)
            self.world.place_object(obj.name, self.world.start_position(obj), obj.yaw)
        targets = dict(table) if isinstance(table, Mapping) else {
            name: self.spec.layout[name] for name in table}
        ordered = [n for n in self.spec.layout if n in targets] + [
            n for n in targets if n not in self.spec.layout]
        # Objects to lay out wait far away first, so that a relation resolved for one never
        # sees another still at its start.
        for k, name in enumerate(ordered):
            self.world.place_object(name, (50.0 + k, 50.0, 0.5), 0.0)
        for name in ordered:
            place = resolve(self.world, name, targets[name])
            if place[0] is None:
                raise LayoutError(name, place[1])
            self.world.place_object(name, place[0], self.spec.known_object(name).yaw)
        self.executor.settle(0.25)

    def put(self, name: str, support: str, xy: tuple[float, float], yaw: float = 0.0) -> None:
        """Someone else sets an object down on a surface or in a container (the partner
        handing the robot its next object, say); it settles there."""
        spec = self.spec.object(name)
        if spec is None or name in self.handed_over:
            raise ValueError(f"{name} is not in the scene")
        z = self.world.support_top(support) + spec.height / 2
        self.world.place_object(name, (xy[0], xy[1], z), yaw)
        self.executor.settle(0.25)

    def object_pose(self, name: str):
        """(position, quaternion) of an object, or None once it has been handed over."""
        if name in self.handed_over:
            return None
        return self.world.object_pose(name)

    def frames(self) -> dict[str, tuple]:
        """Where the robot's base (`base_link`) and each object still in the scene stand, as
        (position, quaternion x y z w) in the world."""
        stance = self.robot.stance
        # The URDF frame of base_link, on the floor where the base stands (PyBullet's own base
        # pose is the inertial frame's, 32 cm up).
        poses = {"base_link": ((stance.x, stance.y, 0.0), p.getQuaternionFromEuler((0.0, 0.0, stance.yaw)))}
        poses.update((name, self.world.object_pose(name)) for name in self.world.objects)
        return poses

    # -- feasibility -----------------------------------------------------------------------
    def target_of(self, request: ActionRequest):
        """Where the request would put its object's centre, from the current poses; None if
        the target does not resolve."""
        return self._target_position(request)[0]

    def _target_position(self, request: ActionRequest):
        if request.verb == "hand-over":
            if self.spec.handover_point is None:
                return None, "the scene has no hand-over point"
            return self.spec.handover_point, None
        if request.target is None:
            return None, f"nothing says where the {request.object} goes"
        return resolve(self.world, request.object, request.target)

    def _check_request(self, request: ActionRequest) -> str | None:
        broken = self.executor.non_finite_state()
        if broken is not None:  # nothing can be planned in that world any more
            return broken
        if request.verb not in VERBS:
            return f"unknown action {request.verb!r}"
        if self.spec.object(request.object) is None:
            return f"there is no {request.object} in the scene"
        if request.object in self.handed_over:
            return f"the {request.object} has been handed over"
        if request.arm is not None and request.arm not in ARMS:
            return f"unknown arm {request.arm!r}"
        refusal = self.hand_refusal(request.object)
        return refusal[1] if refusal else None

    def hand_refusal(self, name: str) -> tuple[str, str] | None:
        """("too-big" or "too-heavy", why) when the hand cannot hold the object at all."""
        return refusal(name, self.spec.known_object(name), self.spec.hand)

    def _plan(self, arm: str, request: ActionRequest, target,
              move: bool = True) -> tuple[Plan, None] | tuple[None, str]:
        """Plan with one arm, leaving the world exactly as it was. The base stays where it
        stands if the arm can do the action from there; otherwise, if `move`, it moves, for
        the pick, for the place, or for both, to stances from which the arm reaches."""
        saved = {n: self.world.object_pose(n) for n in self.world.objects}
        q0 = {a: self.robot.config(a) for a in ARMS}
        stance0 = self.robot.stance
        obj = request.object
        planner = MotionPlanner(self.robot, self.world, self.seed,
                                grip(self.spec.known_object(obj)).clearance)
        placing = request.verb != "hand-over"
        pick_goal = planner.reach_goal(arm, planner.grasp_point(obj))
        end_goal = planner.reach_goal(arm, planner.place_point(obj, target) if placing else target)
        reason = None
        try:
            for pick_stance in self._stances(arm, pick_goal, stance0, move):
                self.robot.set_stance(pick_stance)
                ends = list(self._stances(arm, end_goal, pick_stance, move))
                for q_grasp, place_seed, end_stance in planner.grasps(arm, obj, target if placing else None,
                                                                      ends):
                    try:
                        return self._plan_from(planner, arm, request, target, q0[arm], stance0,
                                               (pick_stance, end_stance), (q_grasp, place_seed)), None
                    except Failure as failure:
                        # The first reason is the one from where the robot stands, the
                        # plainest to say; later ones come from stances it would move to.
                        reason = reason or str(failure)
                    finally:
                        self._restore(saved, q0, pick_stance)
            return None, reason or planner.grasp_problem
        finally:
            self._restore(saved, q0, stance0)

    def _plan_from(self, planner: MotionPlanner, arm: str, request: ActionRequest, target, q_start,
                   start: Stance, stances: tuple[Stance, Stance], configs) -> Plan:
        """One plan: the base to the pick stance, the pick, the base to the place (or
        hand-over) stance with the arm folded, and the place; raises Failure."""
        pick_stance, end_stance = stances
        q_grasp, place_seed = configs
        plan = Plan(arm)
        self.robot.set_stance(start)
        planner.move_base(arm, pick_stance, q_start, plan)
        q = planner.pick(arm, request.object, q_start, q_grasp, plan)
        if end_stance != pick_stance:
            q = planner.stow(arm, q, plan)
            planner.move_base(arm, end_stance, q, plan, plan.holding())
        if request.verb == "hand-over":
            q = planner.hand_over(arm, request.object, target, q, plan)
            # The partner has taken the object by then.
            planner.go_home(arm, q, plan, ignored=[self.world.objects[request.object]])
        else:
            q = planner.place(arm, request.object, target, q, plan, place_seed)
            planner.retreat(arm, request.object, q, plan)
        planner.time_plan(plan, *self._limits(arm), PHYSICS_DT, KINEMATIC_STRIDE)
        return plan

    def _stances(self, arm: str, goal: IKGoal, current: Stance, move: bool) -> Iterator[Stance]:
        """Where the base may stand for the arm to reach `goal`: where it stands, then, if
        it may `move`, a few stances around the trial's, clear of the furniture, from which
        the arm reaches the goal best (a short move breaking a near tie)."""
        yield current
        if not move:
            return
        stances = base.candidates(base.HOME, current)[1:]
        reach = self.robot.reach(arm, goal, stances)
        scored = sorted((reach[k] + STANCE_TRAVEL * base.travel_estimate(current, s), k)
                        for k, s in enumerate(stances))
        found = 0
        for score, k in scored:
            if found == STANCES_TRIED or score > STANCE_REACH:
                return
            if self._stands_clear(arm, stances[k]):
                found += 1
                yield stances[k]

    def _stands_clear(self, arm: str, stance: Stance) -> bool:
        before = self.robot.stance
        self.robot.set_stance(stance)
        try:
            return CollisionChecker(self.robot, self.world).collides(arm, self.robot.config(arm)) is None
        finally:
            self.robot.set_stance(before)

    def _restore(self, poses, configs, stance: Stance) -> None:
        for name, (pos, orn) in poses.items():
            p.resetBasePositionAndOrientation(self.world.objects[name], pos, orn,
                                              physicsClientId=self.client)
        self.robot.set_stance(stance)
        for arm in ARMS:
            self.robot.set_config(arm, configs[arm])

    def feasible_arms(self, request: ActionRequest) -> dict[str, str | None]:
        """For each arm, None if it can do the request now, else the reason it cannot;
        decided by the robot state, IK and collision checking."""
        return {arm: self.arm_refusal(request, arm) for arm in ARMS}

    def arm_refusal(self, request: ActionRequest, arm: str) -> str | None:
        """None if this arm can do the request now, else the reason it cannot (plans only it)."""
        return self.arm_check(request, arm)[0]

    def arm_check(self, request: ActionRequest, arm: str, move: bool = True) -> tuple[str | None, bool]:
        """Whether this arm can do the request now, as `arm_refusal` answers it, and whether
        doing it moves the base (so that the robot can say so before it moves); with `move`
        False, whether it can from where the base stands."""
        if arm not in ARMS:
            return f"the robot has no {arm} arm", False
        problem = self._check_request(request)
        target, reason = self._target_position(request) if problem is None else (None, problem)
        refusal = self.state.refusal(arm) or reason
        if refusal is not None:
            return refusal, False
        plan, refusal = self._plan(arm, request, target, move)
        return refusal, plan is not None and any(s.moves_base for s in plan.segments)

    def risk(self, arm: str) -> str | None:
        """The risk of using an arm that the state allows but endangers (overheated)."""
        return self.state.risk(arm)

    # -- execution -------------------------------------------------------------------------
    def _record(self, request: ActionRequest, duration_s: float = 0.0,
                **fields: Unpack[_Outcome]) -> ActionRecord:
        base = ActionRecord(t=request.t, verb=request.verb, object=request.object, arm=request.arm,
                            target=request.target.describe() if request.target else None,
                            planned=False, executed=False, duration_s=duration_s, planning_ms=0.0,
                            max_vel_ratio=0.0, max_acc_ratio=0.0, placement_error_m=None,
                            handed_over=False, reason=None)
        return replace(base, **fields)

    def execute(self, request: ActionRequest, progress: Progress | None = None) -> ActionRecord:
        """Plan and run the request; the record says what happened. Never raises for a
        domain-level failure."""
        if self._recorder is not None:
            self._recorder.hold(request.t - self._recorded_to)
        record = self._execute(request, progress)
        self._recorded_to = max(self._recorded_to, request.t + record.duration_s)
        return record

    def _execute(self, request: ActionRequest, progress: Progress | None) -> ActionRecord:
        start = time.perf_counter()
        problem = self._check_request(request)
        if problem is None and not self.state.can_move:
            problem = self.state.refusal(ARMS[0])
        if problem is None and request.arm is not None:
            problem = self.state.refusal(request.arm)
        target, reason = (None, problem) if problem else self._target_position(request)
        if target is None:
            return self._record(request, reason=reason)
        arms = [request.arm] if request.arm else [
            a for a in self.state.arm_order() if self.state.refusal(a) is None]
        # Left to choose, the body takes an arm that does the action from where the robot
        # stands before one that needs the base to move.
        tries = [(arm, False) for arm in arms] if request.arm is None else []
        reasons: dict[str, str] = {}
        for arm, move in tries + [(arm, True) for arm in arms]:
            attempt = self._plan(arm, request, target, move)
            if attempt[0] is None:
                reasons[arm] = attempt[1]
                continue
            planning_ms = (time.perf_counter() - start) * 1000.0
            return self._run(request, arm, attempt[0], target, planning_ms, progress)
        return self._record(request, arm=request.arm, planning_ms=(time.perf_counter() - start) * 1000.0,
                            reason="; ".join(reasons.values()))

    def _limits(self, arm: str) -> tuple[np.ndarray, np.ndarray]:
        vel = self.robot.velocity_limit[arm].copy()
        vel[2:] *= self.state.velocity_scale(arm)
        return vel, ACCELERATION_LIMIT

    def _run(self, request: ActionRequest, arm: str, plan: Plan, target, planning_ms: float,
             progress: Progress | None) -> ActionRecord:
        executor, world = self.executor, self.world
        body = world.objects[request.object]
        nominal_vel = self.robot.velocity_limit[arm]
        timed = [planned.trajectory() for planned in plan.segments]
        ratios = [base.ratios(s) if planned.moves_base else s.ratios(nominal_vel, ACCELERATION_LIMIT)
                  for planned, s in zip(plan.segments, timed)]
        starts = np.concatenate([[0.0], np.cumsum([s.duration for s in timed])])
        moves = [base.move_record(request.t + start, s) for planned, s, start in zip(plan.segments, timed, starts)
                 if planned.moves_base]
        fields = _Outcome(arm=arm, planned=True, executed=True, planning_ms=planning_ms,
                          max_vel_ratio=max(r[0] for r in ratios),
                          max_acc_ratio=max(r[1] for r in ratios), reason=self.state.risk(arm), base_moves=moves)
        t0 = executor.sim_time
        wall0, cpu0 = time.perf_counter(), time.process_time()
        executor.set_collisions(body, False)
        grasp: Grasp | None = None
        total = sum(s.duration for s in timed)
        done = 0.0
        pending = iter(moves)
        try:
            for planned, segment in zip(plan.segments, timed):
                # Execution checks the world as it is, not as planning imagined it.
                checker = CollisionChecker(self.robot, world, planned.checker.ignored,
                                           grasp.carried if planned.carrying and grasp else None,
                                           fixture_clearance=planned.checker.fixture_clearance)
                # A follower takes joint trajectories; a base follower the moves of the base.
                if planned.moves_base:
                    move = next(pending)
                    if self.base_follower is not None:
                        self.base_follower(move)
                elif self.follower is not None:
                    why = self.follower(Motion(arm, planned.label, self.robot.joint_names(arm),
                                               request.t + executor.sim_time - t0, segment))
                    if why is not None:
                        return self._failed(request, fields, t0, f"{why} during {during(planned.label)}")
                hit = (executor.move_base(arm, segment, checker, planned.arm_config()) if planned.moves_base
                       else executor.move(arm, segment, checker))
                done += segment.duration
                if progress is not None:
                    progress(planned.label, done / total if total else 1.0)
                broken = executor.non_finite_state()
                if broken is not None:
                    return self._failed(request, fields, t0, f"{broken} during {during(planned.label)}")
                if hit is not None:
                    return self._failed(request, fields, t0,
                                        f"collision with {hit} during {during(planned.label)}")
                if planned.then == GRASP:
                    grasped = executor.grasp(arm, plan.holding(), plan.grasp_point)
                    if grasped[0] is None:
                        return self._failed(request, fields, t0, grasped[1])
                    grasp = grasped[0]
                elif planned.then == GIVE:
                    fields.update(self._hand_over(request.object, _holding(grasp), target))
                    grasp = None
                elif planned.then == RELEASE:
                    executor.release(_holding(grasp))
                    grasp = None
                    executor.settle(SETTLE_S)
                    broken = executor.non_finite_state()
                    if broken is not None:
                        return self._failed(request, fields, t0, f"{broken} after the release")
        finally:
            if grasp is not None:
                executor.release(grasp)
            if request.object in world.objects:
                executor.set_collisions(body, True)
            arm_timed = [s for planned, s in zip(plan.segments, timed) if not planned.moves_base]
            joint_ratios = np.max([np.max(np.abs(s.qd), axis=0) for s in arm_timed], axis=0) / nominal_vel
            self.last_stats = ExecutionStats([s.label for s in plan.segments],
                                             [s.label for s in plan.segments if s.replanned],
                                             [s.planning_ms for s in arm_timed],
                                             [s.planning_ms for planned, s in zip(plan.segments, timed)
                                              if planned.moves_base], plan.base_check_ms,
                                             time.perf_counter() - wall0,
                                             time.process_time() - cpu0, executor.sim_time - t0,
                                             joint_ratios.tolist())
        if request.verb != "hand-over":
            # Judged from the final state, once the arm has left the object.
            pos = world.object_position(request.object)
            fields["placement_error_m"] = float(np.linalg.norm(np.array(pos) - np.array(target)))
        return self._record(request, duration_s=executor.sim_time - t0, **fields)

    def _failed(self, request: ActionRequest, fields: _Outcome, t0: float, reason: str) -> ActionRecord:
        failed: _Outcome = {**fields, "executed": False, "reason": reason}
        return self._record(request, duration_s=self.executor.sim_time - t0, **failed)

    def _hand_over(self, name: str, grasp: Grasp, point) -> _Outcome:
        """The partner takes the object if it is held within tolerance of the hand-over
        point; otherwise the hand lets it go there and the record says how far off it was."""
        pos = self.world.object_position(name)
        error = float(np.linalg.norm(np.array(pos) - np.array(point)))
        self.executor.release(grasp)
        if error > self.spec.handover_tolerance:
            return _Outcome(placement_error_m=error, handed_over=False, executed=False,
                            reason=f"the {name} stopped {error * 100:.1f} cm from the hand-over point")
        self.world.remove_object(name)
        self.handed_over.add(name)
        return _Outcome(placement_error_m=error, handed_over=True)

    # -- pictures --------------------------------------------------------------------------
    def view(self) -> render.View:
        """The camera on the robot and the objects as they stand now."""
        robot = self.robot
        # The head and the hands, wherever they are; the trunk's middle stands for the rest.
        links = [robot.link_index[n] for n in ("Head", "torso")] + list(robot.hand_link.values())
        points = [tuple(state[0]) for state in p.getLinkStates(robot.body, links, physicsClientId=self.client)]
        points.append((robot.stance.x, robot.stance.y, self.world.support_top(self.spec.main_surface)))
        points += [tuple(self.world.object_pose(name)[0]) for name in self.world.objects]
        for c in self.spec.containers:
            top = self.world.support_top(c.surface)
            points += [(c.center[0] + sx * c.size[0] / 2, c.center[1] + sy * c.size[1] / 2, top)
                       for sx in (-1, 1) for sy in (-1, 1)]
        return render.frame(self.spec, points)

    def labels(self) -> dict[str, tuple[float, float, float]]:
        """Each object still in the scene, named just above its top."""
        out = {}
        for name in self.world.objects:
            x, y, z = self.world.object_pose(name)[0]
            out[name] = (x, y, z + self.spec.known_object(name).height / 2 + 0.015)
        return out

    def picture(self, width: int = 640, height: int = 480):
        """The labelled picture of this moment and its segmentation mask."""
        return render.capture(self.world.client, self.view(), self.labels(), width, height)

    def snapshot_png(self, path: str) -> None:
        self.picture()[0].save(path, format="PNG")

    def start_recording(self, fps: float = 10.0) -> None:
        """Frames from now on, from the view of the scene as it stands now, until record_gif;
        the scene stands still on them between actions, for the model time between them."""
        self._recorder = render.Recorder(self.world.client, self.view(), self.labels, fps)
        self._recorded_to = 0.0

    def record_gif(self, path: str, until: float | None = None) -> int:
        """Write the frames recorded since start_recording, the scene held still after the
        last action up to model time `until` if given; returns their number."""
        if self._recorder is None:
            return 0
        if until is not None:
            self._recorder.hold(until - self._recorded_to)
        count = self._recorder.save_gif(path)
        self._recorder = None
        return count

    def _frame(self, sim_time: float) -> None:
        if self._recorder is not None:
            self._recorder.offer(sim_time)
