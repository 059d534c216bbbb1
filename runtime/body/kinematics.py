"""Pepper's kinematics in PyBullet: joints per arm, forward kinematics and an IK that
holds a fixed forward lean of knee and hip (an arm alone does not reach the table)."""
from __future__ import annotations

import functools
import xml.etree.ElementTree as ET
from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np
import pybullet as p
from scipy.spatial import cKDTree

from .base import HOME, Stance
from .client import connect
from .merge import attribute, sub_element
from .urdf import installed_mesh_dir, pepper_models, source_urdf

ARMS = ("right", "left")
LEAN_JOINTS = ("KneePitch", "HipPitch")
# Negative pitch leans forward. An arm alone reaches the table top only in a narrow band at
# full stretch, so IK holds one of these fixed leans of knee and hip, each moving that band
# further out; the seed an IK solution grows from decides which lean it keeps. The deeper
# one asks the knee for nearly 90 % of its URDF torque to hold the upper body: Pepper
# cannot lean further.
LEANS = ((-0.15, -0.15), (-0.30, -0.35))
_ARM_JOINTS = {
    "right": ("RShoulderPitch", "RShoulderRoll", "RElbowYaw", "RElbowRoll", "RWristYaw"),
    "left": ("LShoulderPitch", "LShoulderRoll", "LElbowYaw", "LElbowRoll", "LWristYaw"),
}
_HAND_LINK = {"right": "r_wrist", "left": "l_wrist"}
_GRIPPER_JOINT = {"right": "RGripper", "left": "LGripper"}
# Forearms folded up in front of the chest: the hands stay above table height on the way
# to and from any task, where hanging arms would sweep through the table's edge.
HOME_ARM = {
    "right": (0.2, -0.15, 1.2, 1.5, 0.0),
    "left": (0.2, 0.15, -1.2, -1.5, 0.0),
}
ARM_LINKS = {
    "right": ("RBicep", "RElbow", "RForeArm", "r_wrist"),
    "left": ("LBicep", "LElbow", "LForeArm", "l_wrist"),
}
TRUNK_LINKS = ("Tibia", "Pelvis", "Hip", "torso", "Head")
# Acceleration limits, stated here because the URDF gives none. Arm joints: 10 rad/s², about
# 0.7 s to reach the 7.3 rad/s shoulder limit, brisk but not violent for Pepper. Knee and hip
# swing the whole upper body, whose weight already takes most of their motors' torque:
# 1 rad/s² leaves them enough to follow the trajectory.
ARM_ACCELERATION = 10.0
LEAN_ACCELERATION = 1.0
ACCELERATION_LIMIT = np.array([LEAN_ACCELERATION] * len(LEAN_JOINTS) + [ARM_ACCELERATION] * 5)


# Workspace samples depend only on the model, so bodies in one process share them.
_WORKSPACE_CACHE: dict[tuple[str, bool], dict] = {}
# How many of the samples nearest a goal in position `reach` scores.
_REACH_NEIGHBOURS = 32
# The hand points whose places at the workspace samples are kept (Pepper._tips).
_TIP_CACHE_SIZE = 16
# Samples further than this from an IK goal seldom converge to it.
SEED_RADIUS = 0.10


def _tool_offsets() -> dict[str, tuple[float, float, float]]:
    robot = ET.fromstring(source_urdf())
    offsets = {}
    for arm, joint_name in _GRIPPER_JOINT.items():
        origin = sub_element(robot, f"joint[@name='{joint_name}']/origin")
        x, y, z = (float(v) for v in attribute(origin, "xyz").split())
        offsets[arm] = (x, y, z)
    return offsets


def _skew(v: np.ndarray) -> np.ndarray:
    return np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])


@dataclass
class _Tips:
    """A hand point's places at the workspace samples, and a k-d tree of them once asked."""
    places: np.ndarray
    _tree: cKDTree | None = None

    def tree(self) -> cKDTree:
        if self._tree is None:
            self._tree = cKDTree(self.places)
        return self._tree


@dataclass(frozen=True)
class IKGoal:
    """Bring `point` (in the hand link frame) to `target`, and, if given, turn `axis` (in
    the hand frame) towards world up; `max_tilt` is the largest angle accepted between them."""
    point: tuple[float, float, float]
    target: tuple[float, float, float]
    axis: tuple[float, float, float] | None = None
    max_tilt: float = np.pi


def _sample_workspace_elsewhere(reduced: bool) -> dict:
    """IK seeds, sampled on a robot in a client of its own: sampling moves the robot through
    thousands of poses, and the robot a scene uses must not keep any trace of that."""
    client = connect()
    try:
        scratch = Pepper(client, reduced, sample=False)
        return {arm: scratch._sample_workspace(arm) for arm in ARMS}
    finally:
        p.disconnect(client)


class Pepper:
    """One robot body in one PyBullet client."""

    def __init__(self, client: int, reduced: bool = True, sample: bool = True) -> None:
        self.client = client
        models = pepper_models(installed_mesh_dir())
        path = models.reduced if reduced else models.full
        self.body = p.loadURDF(str(path), useFixedBase=True, flags=p.URDF_USE_INERTIA_FROM_FILE,
                               physicsClientId=client)
        self.joint_index: dict[str, int] = {}
        self.link_index: dict[str, int] = {"base_link": -1}
        self.movable: list[int] = []
        self.link_count = p.getNumJoints(self.body, physicsClientId=client)
        lower, upper, vel, effort = {}, {}, {}, {}
        for i in range(p.getNumJoints(self.body, physicsClientId=client)):
            info = p.getJointInfo(self.body, i, physicsClientId=client)
            name, kind = info[1].decode(), info[2]
            self.joint_index[name] = i
            self.link_index[info[12].decode()] = i
            if kind != p.JOINT_FIXED:
                self.movable.append(i)
                lower[i], upper[i], effort[i], vel[i] = info[8], info[9], info[10], info[11]
        self.tool = _tool_offsets()
        self.hand_link = {arm: self.link_index[_HAND_LINK[arm]] for arm in ARMS}
        self.joints = {arm: [self.joint_index[n] for n in LEAN_JOINTS + _ARM_JOINTS[arm]]
                       for arm in ARMS}
        self.lower = {arm: np.array([lower[j] for j in self.joints[arm]]) for arm in ARMS}
        self.upper = {arm: np.array([upper[j] for j in self.joints[arm]]) for arm in ARMS}
        self.velocity_limit = {arm: np.array([vel[j] for j in self.joints[arm]]) for arm in ARMS}
        self.effort = effort
        self.limits = {j: (lower[j], upper[j]) for j in self.movable}
        self.arm_links = {arm: [self.link_index[n] for n in ARM_LINKS[arm]] for arm in ARMS}
        self.trunk_links = [-1] + [self.link_index[n] for n in TRUNK_LINKS if n in self.link_index]
        self._dof_column = {j: k for k, j in enumerate(self.movable)}
        key = (str(path), reduced)
        if sample and key not in _WORKSPACE_CACHE:
            _WORKSPACE_CACHE[key] = _sample_workspace_elsewhere(reduced)
        self._seeds = _WORKSPACE_CACHE.get(key)
        self._tip_cache: dict[tuple, _Tips] = {}
        self._base_inertial = p.getDynamicsInfo(self.body, -1, physicsClientId=client)[3:5]
        self.stance = HOME
        self.go_home()

    # -- configuration -------------------------------------------------------------------
    def home(self, arm: str) -> np.ndarray:
        return np.array((0.0, 0.0) + HOME_ARM[arm])

    def go_home(self) -> None:
        self.set_stance(HOME)
        # Zero is outside some hand joints' ranges; holding a joint there fights its limit.
        for j in self.movable:
            rest = float(np.clip(0.0, *self.limits[j]))
            p.resetJointState(self.body, j, rest, physicsClientId=self.client)
        for arm in ARMS:
            self.set_config(arm, self.home(arm))

    def set_config(self, arm: str, q: np.ndarray) -> None:
        # One call for all the joints: collision checks set a configuration thousands of
        # times per plan, and a call per joint was a fifth of their time.
        p.resetJointStatesMultiDof(self.body, self.joints[arm], [[float(v)] for v in q],
                                   physicsClientId=self.client)

    def joint_names(self, arm: str) -> tuple[str, ...]:
        """The URDF names of the joints an arm's configuration holds, in its order."""
        return LEAN_JOINTS + _ARM_JOINTS[arm]

    def movable_names(self) -> list[str]:
        """The URDF names of every movable joint, in the order of all_positions."""
        names = {i: n for n, i in self.joint_index.items()}
        return [names[j] for j in self.movable]

    def config(self, arm: str) -> np.ndarray:
        states = p.getJointStates(self.body, self.joints[arm], physicsClientId=self.client)
        return np.array([s[0] for s in states])

    def all_positions(self) -> list[float]:
        states = p.getJointStates(self.body, self.movable, physicsClientId=self.client)
        return [s[0] for s in states]

    # -- base ----------------------------------------------------------------------------
    def set_stance(self, stance: Stance) -> None:
        """Stand the base at `stance`; the joints keep their positions."""
        # PyBullet places a base by its inertial frame, which sits off the URDF link frame.
        pos, orn = p.multiplyTransforms((stance.x, stance.y, 0.0),
                                        p.getQuaternionFromEuler((0.0, 0.0, stance.yaw)),
                                        *self._base_inertial)
        p.resetBasePositionAndOrientation(self.body, pos, orn, physicsClientId=self.client)
        self.stance = stance

    def base_rotation(self) -> np.ndarray:
        c, s = np.cos(self.stance.yaw), np.sin(self.stance.yaw)
        return np.array(((c, -s, 0.0), (s, c, 0.0), (0.0, 0.0, 1.0)))

    # -- forward kinematics --------------------------------------------------------------
    def hand_pose(self, arm: str):
        """Position and quaternion of the hand link's URDF frame."""
        state = p.getLinkState(self.body, self.hand_link[arm], computeForwardKinematics=1,
                               physicsClientId=self.client)
        return state[4], state[5]

    def hand_frame(self, arm: str) -> tuple[np.ndarray, np.ndarray]:
        """The same as a position vector and a rotation matrix."""
        pos, orn = self.hand_pose(arm)
        return np.array(pos), np.array(p.getMatrixFromQuaternion(orn)).reshape(3, 3)

    def tool_point(self, arm: str) -> np.ndarray:
        pos, rot = self.hand_frame(arm)
        return pos + rot @ np.array(self.tool[arm])

    # -- inverse kinematics --------------------------------------------------------------
    def _jacobians(self, arm: str, point_world: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        link = self.hand_link[arm]
        com = np.array(p.getLinkState(self.body, link, physicsClientId=self.client)[0])
        zeros = [0.0] * len(self.movable)
        lin, ang = p.calculateJacobian(self.body, link, (0, 0, 0), self.all_positions(), zeros,
                                       zeros, physicsClientId=self.client)
        cols = [self._dof_column[j] for j in self.joints[arm][2:]]
        # PyBullet states a fixed base's Jacobian in the base frame: turned into the world's,
        # it serves wherever the base stands.
        turn = self.base_rotation()
        lin, ang = turn @ np.array(lin)[:, cols], turn @ np.array(ang)[:, cols]
        return lin - _skew(point_world - com) @ ang, ang

    def _sample_workspace(self, arm: str, count: int = 3000):
        """Leaning configurations spread over the joint box, with their tool points and hand
        rotations: local IK converges from the nearest of them, where it stalls from afar."""
        rng = np.random.default_rng(12345)
        lo, hi = self.lower[arm][2:], self.upper[arm][2:]
        qs = np.concatenate([np.concatenate([np.tile(lean, (count, 1)) for lean in LEANS]),
                             rng.uniform(lo, hi, (count * len(LEANS), 5))], axis=1)
        points, rots = np.empty((len(qs), 3)), np.empty((len(qs), 3, 3))
        for k, q in enumerate(qs):
            self.set_config(arm, q)
            pos, rot = self.hand_frame(arm)
            points[k], rots[k] = pos + rot @ np.array(self.tool[arm]), rot
        return qs, points, rots

    def _scores(self, arm: str, goal: IKGoal, stance: Stance) -> tuple[np.ndarray, np.ndarray]:
        """How far each workspace sample is from the goal with the base at `stance`: the
        distance of its point, plus a little for the tilt of its axis."""
        if self._seeds is None:
            raise RuntimeError("a robot built with sample=False has no IK seeds")
        qs, _, rots = self._seeds[arm]
        # The samples were taken with the base at home; the goal is read in the base frame.
        # Turning about the vertical changes no hand's view of world up.
        reach = self._tips(arm, goal.point).places - stance.to_local(goal.target)
        score = np.linalg.norm(reach, axis=1)
        if goal.axis is not None:
            up = (rots @ np.array(goal.axis))[:, 2]
            score = score + 0.05 * np.arccos(np.clip(up, -1.0, 1.0))
        return qs, score

    def _tips(self, arm: str, point) -> _Tips:
        """Where `point` (in the hand frame) is at each workspace sample, in the base frame.
        A plan asks again and again for the same few points (the tool point, the carried
        object's centre), so each is worked out once."""
        if self._seeds is None:
            raise RuntimeError("a robot built with sample=False has no IK seeds")
        key = (arm, tuple(float(v) for v in point))
        found = self._tip_cache.get(key)
        if found is None:
            if len(self._tip_cache) >= _TIP_CACHE_SIZE:
                self._tip_cache.pop(next(iter(self._tip_cache)))
            _, points, rots = self._seeds[arm]
            found = self._tip_cache[key] = _Tips(points + rots @ (np.array(point) - np.array(self.tool[arm])))
        return found

    def reach(self, arm: str, goal: IKGoal, stances: list[Stance]) -> np.ndarray:
        """For each stance, the score of the nearest workspace sample: small where the arm
        reaches the goal from there with room to spare, large where it does not reach it.
        Only the samples nearest in position are scored: the tilt adds at most a few cm."""
        if self._seeds is None:
            raise RuntimeError("a robot built with sample=False has no IK seeds")
        _, _, rots = self._seeds[arm]
        tips = self._tips(arm, goal.point)
        tilt = np.zeros(len(tips.places)) if goal.axis is None else 0.05 * np.arccos(
            np.clip((rots @ np.array(goal.axis))[:, 2], -1.0, 1.0))
        distance, nearest = tips.tree().query(np.array([s.to_local(goal.target) for s in stances]),
                                              k=_REACH_NEIGHBOURS)
        return np.min(distance + tilt[nearest], axis=1)

    def seeds(self, arm: str, goal: IKGoal, per_lean: int = 3) -> list[np.ndarray]:
        """The samples nearest the goal, a few for each lean and none too like another: near
        seeds that share a basin would all end in the same local minimum."""
        qs, score = self._scores(arm, goal, self.stance)
        chosen: list[np.ndarray] = []
        taken = dict.fromkeys(LEANS, 0)
        # The nearest 400 within SEED_RADIUS, nearest first (ties in sample order): sorting
        # only those within the radius, not every sample, gives the same order.
        within = np.flatnonzero(score <= SEED_RADIUS)
        for k in within[np.argsort(score[within], kind="stable")][:400]:
            q = qs[k]
            lean = (q[0], q[1])
            if taken[lean] >= per_lean or any(np.max(np.abs(q - c)) < 0.4 for c in chosen):
                continue
            chosen.append(q)
            taken[lean] += 1
            if len(chosen) == per_lean * len(LEANS):
                break
        return chosen

    def solve_any(self, arm: str, goal: IKGoal, near: np.ndarray | None = None,
                  accept=None) -> np.ndarray | None:
        """A solution from `near` if given, else from the workspace samples; `accept` may
        reject a solution (a collision, say) so that the next seed is tried."""
        def candidates() -> Iterator[np.ndarray]:
            if near is not None:
                yield near
            # The samples are scored only if `near` gives no solution.
            yield from self.seeds(arm, goal)

        for seed in candidates():
            q = self.solve(arm, goal, seed)
            if q is not None and (accept is None or accept(q)):
                return q
        return None

    def solve(self, arm: str, goal: IKGoal, seed: np.ndarray, iterations: int = 60,
              tolerance: float = 5e-4) -> np.ndarray | None:
        """Damped least squares on the five arm joints with the seed's lean held; None if the
        goal is out of reach within the joint limits."""
        q = np.clip(np.array(seed, dtype=float), self.lower[arm], self.upper[arm])
        lo, hi = self.lower[arm][2:], self.upper[arm][2:]
        target = np.array(goal.target)
        point = np.array(goal.point)
        up = np.array((0.0, 0.0, 1.0))
        history: list[float] = []
        for _ in range(iterations):
            self.set_config(arm, q)
            pos, rot = self.hand_frame(arm)
            world_point = pos + rot @ point
            err = target - world_point
            jp, ja = self._jacobians(arm, world_point)
            secondary = None
            tilt = 0.0
            if goal.axis is not None:
                axis = rot @ np.array(goal.axis)
                tilt = float(np.arccos(np.clip(axis @ up, -1.0, 1.0)))
                secondary = (-_skew(axis) @ ja, up - axis)
            distance = float(np.linalg.norm(err))
            if distance < tolerance and tilt <= goal.max_tilt:
                return q
            history.append(distance + tilt * 0.01)
            # A solve that has stopped improving is in a local minimum or against limits:
            # giving up early leaves time for the next seed.
            if len(history) > 10 and history[-1] > 0.95 * history[-11]:
                return None
            dq = _prioritised_step(jp, err, secondary, q[2:], lo, hi)
            q[2:] = np.clip(q[2:] + dq, lo, hi)
        return None


@functools.lru_cache(maxsize=None)
def _eye(n: int) -> np.ndarray:
    """The n-by-n identity, made once: the IK step wants one thousands of times a plan."""
    eye = np.eye(n)
    eye.flags.writeable = False
    return eye


def _damped_pinv(jac: np.ndarray, damping: float) -> np.ndarray:
    return jac.T @ np.linalg.inv(jac @ jac.T + damping ** 2 * _eye(jac.shape[0]))


def _prioritised_step(jp: np.ndarray, err: np.ndarray, secondary, q: np.ndarray,
                      lo: np.ndarray, hi: np.ndarray, damping: float = 0.02,
                      max_step: float = 0.3) -> np.ndarray:
    """A damped least-squares step for the position, with the axis task, if any, in its
    null space so it never pulls the point off target. Joints pressed against a limit drop
    out, so the others take up the motion instead of the solver stalling there."""
    n = len(q)
    free = np.ones(n, dtype=bool)
    dq = np.zeros(n)
    for _ in range(n):
        j1 = jp[:, free]
        pinv = _damped_pinv(j1, damping)
        step = pinv @ err
        if secondary is not None:
            ja, ea = secondary
            null = _eye(int(free.sum())) - pinv @ j1
            j2 = ja[:, free] @ null
            extra = null @ (_damped_pinv(j2, 0.05) @ (ea - ja[:, free] @ step))
            # The axis task is nonlinear near upright: a half step that stays small converges
            # where a full one oscillates.
            size = np.linalg.norm(extra)
            step = step + 0.5 * extra * min(1.0, 0.1 / size if size > 0 else 1.0)
        dq[:] = 0.0
        dq[free] = step
        blocked = free & (((q <= lo + 1e-9) & (dq < 0)) | ((q >= hi - 1e-9) & (dq > 0)))
        if not blocked.any():
            break
        free &= ~blocked
        if not free.any():
            return np.zeros(n)
    norm = np.linalg.norm(dq)
    return dq * (max_step / norm) if norm > max_step else dq
