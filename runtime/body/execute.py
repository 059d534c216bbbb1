"""Running time-parameterised segments on the simulated robot, in two modes.

dynamic: 240 Hz physics with position control tracking the trajectory; the grasp is a
fixed constraint. kinematic: joint states are set along the trajectory and checked for
collisions, the held object follows the hand; physics runs only to let released objects
settle. Both report the same events, so both give the same action record."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pybullet as p

from .base import stance_at
from .collision import Carried, CollisionChecker
from .kinematics import Pepper
from .scene import World
from .trajectory import Segment

MODES = ("kinematic", "dynamic")
PHYSICS_DT = 1.0 / 240.0
# Kinematic execution checks every fourth 240 Hz sample (60 Hz), as planning did.
KINEMATIC_STRIDE = 4
SETTLE_S = 0.3
GRASP_TOLERANCE = 0.005
# Position-control gains: the arm tracks its trajectory within a few millimetres.
_KP, _KD = 0.6, 1.0
_GRASP_FORCE = 50.0


@dataclass
class Grasp:
    carried: Carried
    constraint: int | None = None


class Executor:
    def __init__(self, robot: Pepper, world: World, mode: str, frame_hook=None) -> None:
        if mode not in MODES:
            raise ValueError(f"unknown mode {mode!r}; expected kinematic or dynamic")
        self.robot, self.world, self.mode = robot, world, mode
        self.client = world.client
        self.frame_hook = frame_hook
        self.sim_time = 0.0
        self._hold_targets()

    # -- low level -------------------------------------------------------------------------
    def _hold_targets(self) -> None:
        """Every joint holds where it is; the arm being moved overrides its own joints."""
        robot = self.robot
        joints = robot.movable
        positions = robot.all_positions()
        p.setJointMotorControlArray(robot.body, joints, p.POSITION_CONTROL,
                                    targetPositions=positions, targetVelocities=[0.0] * len(joints),
                                    forces=[robot.effort[j] for j in joints],
                                    positionGains=[_KP] * len(joints),
                                    velocityGains=[_KD] * len(joints), physicsClientId=self.client)

    def _step(self) -> None:
        p.stepSimulation(physicsClientId=self.client)
        self.sim_time += PHYSICS_DT
        if self.frame_hook is not None:
            self.frame_hook(self.sim_time)

    def settle(self, seconds: float = SETTLE_S) -> None:
        self._hold_targets()
        for _ in range(int(round(seconds / PHYSICS_DT))):
            self._step()

    def non_finite_state(self) -> str | None:
        """None while every object's pose and velocity and every joint's state is finite;
        otherwise what is not, as the reason of a failed action."""
        client = self.client
        for name, body in self.world.objects.items():
            pos, orn = p.getBasePositionAndOrientation(body, physicsClientId=client)
            lin, ang = p.getBaseVelocity(body, physicsClientId=client)
            if not np.all(np.isfinite((*pos, *orn, *lin, *ang))):
                what = "position" if not np.all(np.isfinite(pos)) else \
                    "orientation" if not np.all(np.isfinite(orn)) else "velocity"
                return (f"the physics produced a non-finite state: the {name}'s {what} is "
                        f"({', '.join(f'{v:.3g}' for v in (pos if what == 'position' else orn if what == 'orientation' else lin))})")
        robot = self.robot
        states = p.getJointStates(robot.body, robot.movable, physicsClientId=client)
        for j, state in zip(robot.movable, states):
            if not (np.isfinite(state[0]) and np.isfinite(state[1])):
                joint = next((n for n, i in robot.joint_index.items() if i == j), str(j))
                return (f"the physics produced a non-finite state: joint {joint} is at {state[0]:.3g} rad, "
                        f"moving at {state[1]:.3g} rad/s")
        return None

    # -- motion ----------------------------------------------------------------------------
    def move(self, arm: str, segment: Segment, checker: CollisionChecker) -> str | None:
        """Run one segment; what it collided with, if anything."""
        if self.mode == "dynamic":
            return self._move_dynamic(arm, segment, checker)
        return self._move_kinematic(arm, segment, checker)

    def _move_kinematic(self, arm: str, segment: Segment, checker: CollisionChecker) -> str | None:
        indices = list(range(0, len(segment.times), KINEMATIC_STRIDE))
        if indices[-1] != len(segment.times) - 1:
            indices.append(len(segment.times) - 1)
        hit = None
        for k in indices:
            hit = hit or checker.collides(arm, segment.q[k])
            if self.frame_hook is not None:
                self.frame_hook(self.sim_time + segment.times[k])
        self.sim_time += segment.duration
        for j, v, w in zip(self.robot.joints[arm], segment.q[-1], segment.qd[-1]):
            p.resetJointState(self.robot.body, j, float(v), float(w), physicsClientId=self.client)
        return hit

    def _move_dynamic(self, arm: str, segment: Segment, checker: CollisionChecker) -> str | None:
        """Track the trajectory; any contact of the robot with what the checker watches is
        reported, sampled every eighth step."""
        robot = self.robot
        joints = robot.joints[arm]
        forces = [robot.effort[j] for j in joints]
        world = checker.world
        handled = {checker.carried.body} if checker.carried else set()
        watched = [b for b in world.fixtures + list(world.objects.values())
                   if b not in checker.ignored | handled]
        hit = None
        for k in range(1, len(segment.times)):
            p.setJointMotorControlArray(robot.body, joints, p.POSITION_CONTROL,
                                        targetPositions=segment.q[k].tolist(),
                                        targetVelocities=segment.qd[k].tolist(), forces=forces,
                                        positionGains=[_KP] * len(joints),
                                        velocityGains=[_KD] * len(joints),
                                        physicsClientId=self.client)
            self._step()
            if k % 8 == 0:
                if hit is None:
                    for body in watched:
                        if p.getContactPoints(robot.body, body, physicsClientId=self.client):
                            hit = checker.name(body)
                if self.non_finite_state() is not None:
                    break  # nothing tracks a trajectory in a world of NaN; the caller reports it
        return hit

    def move_base(self, arm: str, segment: Segment, checker: CollisionChecker,
                  q_arm: np.ndarray) -> str | None:
        """Drive the base along a timed move (x, y, yaw) with the arm held at `q_arm`; what
        the robot or what it carries collided with, if anything. The wheels are not
        simulated: the base follows its trajectory exactly, and in dynamic mode the joints,
        the grasp and the objects keep their physics meanwhile."""
        robot = self.robot
        if self.mode == "kinematic":
            indices = list(range(0, len(segment.times), KINEMATIC_STRIDE))
            if indices[-1] != len(segment.times) - 1:
                indices.append(len(segment.times) - 1)
            hit = None
            for k in indices:
                robot.set_stance(stance_at(segment.q[k]))
                hit = hit or checker.collides(arm, q_arm)
                if self.frame_hook is not None:
                    self.frame_hook(self.sim_time + segment.times[k])
            self.sim_time += segment.duration
            return hit
        self._hold_targets()
        world = checker.world
        handled = {checker.carried.body} if checker.carried else set()
        watched = [b for b in world.fixtures + list(world.objects.values()) if b not in checker.ignored | handled]
        hit = None
        for k in range(1, len(segment.times)):
            robot.set_stance(stance_at(segment.q[k]))
            self._step()
            if k % 8 == 0 and hit is None:
                hit = next((checker.name(b) for b in watched
                            if p.getContactPoints(robot.body, b, physicsClientId=self.client)), None)
        return hit

    # -- grasp -----------------------------------------------------------------------------
    def grasp(self, arm: str, carried: Carried, grasp_point) -> tuple[Grasp, None] | tuple[None, str]:
        gap = float(np.linalg.norm(self.robot.tool_point(arm) - np.array(grasp_point)))
        if gap > GRASP_TOLERANCE:
            return None, f"the {arm} hand stopped {gap * 1000:.1f} mm from the grasp point"
        grasp = Grasp(carried)
        self.world.wake(carried.body)
        if self.mode == "dynamic":
            robot, body = self.robot, carried.body
            link = robot.hand_link[arm]
            state = p.getLinkState(robot.body, link, computeForwardKinematics=1,
                                   physicsClientId=self.client)
            obj_pos, obj_orn = p.getBasePositionAndOrientation(body, physicsClientId=self.client)
            inv_pos, inv_orn = p.invertTransform(state[0], state[1])
            rel_pos, rel_orn = p.multiplyTransforms(inv_pos, inv_orn, obj_pos, obj_orn)
            grasp.constraint = p.createConstraint(
                robot.body, link, body, -1, p.JOINT_FIXED, (0, 0, 0), rel_pos, (0, 0, 0),
                parentFrameOrientation=rel_orn, physicsClientId=self.client)
            p.changeConstraint(grasp.constraint, maxForce=_GRASP_FORCE, physicsClientId=self.client)
        return grasp, None

    def release(self, grasp: Grasp) -> None:
        if grasp.constraint is not None:
            p.removeConstraint(grasp.constraint, physicsClientId=self.client)
        self.world.wake(grasp.carried.body)

    def set_collisions(self, body: int, enabled: bool) -> None:
        """The hand touches the object it grasps: that contact must not push it away."""
        robot = self.robot
        for link in [-1] + list(range(p.getNumJoints(robot.body, physicsClientId=self.client))):
            p.setCollisionFilterPair(robot.body, body, link, -1, int(enabled),
                                     physicsClientId=self.client)
