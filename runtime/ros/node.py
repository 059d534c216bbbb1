"""`innerspeech ros DIR`: a domain's robot as a ROS node.

Each command that arrives on /partner_speech is one trial, run by the same machinery as
`run` and `talk` (runtime.trial): the partner's command and answers come from the topic
instead of --say and --reply; the trial's records go out as they happen — each inner turn
on /inner_speech and each sentence said aloud on /speech when the model says it, each
toppra-timed segment on /arm_trajectory as it starts, the joints on /joint_states at a
steady rate, the objects as tf frames — and its record, as `run --json` writes it, on
/trial when it ends. The model's time runs at the wall clock's pace (runtime.ros.playback).

With --sim the motions run in PyBullet, as `run` runs them; with --real they are published
for the robot, and each segment waits for the robot's own /joint_states to reach its goal.
Input the node cannot take is answered on /feedback and in the ROS log, and the node goes on.
"""
from __future__ import annotations

import argparse
import queue
import signal
import sys
import threading
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, Protocol

from runtime.body.interface import Body, Motion
from runtime.domain_cli import make_runner, open_in_context
from runtime.middleware import Middleware
from runtime.partner import is_question
from runtime.ros import messages as m
from runtime.ros.playback import Pace, Player, Stopped, Ticker
from runtime.scene_from_domain import DomainError
from runtime.trial import Line, TrialResult, TrialRunner, TrialSpec

JOINT_STATE_HZ = 50.0
# The objects' tf frames are sent again every this many joint-state ticks (10 Hz), so that a
# tf listener that starts late, or rviz, always has them.
FRAMES_EVERY = 5
# How near (radians) every joint of a segment must come to its goal for a real robot to
# have reached it.
GOAL_TOLERANCE_RAD = 0.05
IDLE, RUNNING, ASKING = "idle", "running", "asking"


class Transport(Protocol):
    """What the node needs of a middleware; runtime.ros.transport_ros1 is ROS 1's."""

    def now_s(self) -> float: ...
    def publish(self, topic: m.Topic, message: Any) -> None: ...
    def subscribe(self, topic: m.Topic, callback: Callable[[Any], None]) -> None: ...
    def log(self, level: str, text: str) -> None: ...
    def shutting_down(self) -> bool: ...
    def close(self) -> None: ...


@dataclass(frozen=True)
class NodeOptions:
    context: str
    inner_speech: bool
    real: bool
    speed: float  # model seconds per wall-clock second
    reply_timeout_s: float  # how long a question waits for its answer
    goal_timeout_s: float  # how long past a segment's own duration a real robot may take


@dataclass
class RobotJoints:
    """The joints as a real robot reports them on /joint_states."""
    _positions: dict[str, float] = field(default_factory=dict)
    _changed: threading.Condition = field(default_factory=threading.Condition)

    def update(self, message: m.JointState) -> None:
        with self._changed:
            self._positions.update(zip(message.name, message.position))
            self._changed.notify_all()

    def _off(self, goal: dict[str, float]) -> dict[str, float]:
        """How far each joint not yet within tolerance is from its goal (inf: never reported)."""
        distance = {n: abs(self._positions[n] - q) if n in self._positions else float("inf") for n, q in goal.items()}
        return {n: d for n, d in distance.items() if d > GOAL_TOLERANCE_RAD}

    def reach(self, motion: Motion, timeout_s: float, stopping: threading.Event) -> str | None:
        """None once the robot's joints stand at the segment's last sample; else, after
        `timeout_s`, what did not get there."""
        goal = dict(zip(motion.joints, map(float, motion.segment.q[-1])))
        deadline = time.monotonic() + timeout_s
        with self._changed:
            while (off := self._off(goal)) and time.monotonic() < deadline:
                if stopping.is_set():
                    raise Stopped("the node is shutting down")
                self._changed.wait(min(deadline - time.monotonic(), 0.1))
        if not off:
            return None
        missing = [n for n, d in off.items() if d == float("inf")]
        if missing:
            return (f"the robot did not reach the goal within {timeout_s:.1f} s: its /joint_states never "
                    f"reported {', '.join(missing)}")
        worst = max(off, key=lambda joint: off[joint])
        return (f"the robot did not reach the goal within {timeout_s:.1f} s: {worst} stayed {off[worst]:.3f} rad "
                f"from it (the tolerance is {GOAL_TOLERANCE_RAD} rad)")


@dataclass
class _Drive:
    """The base's velocity while a move lasts (wall-clock seconds)."""
    twist: m.Twist
    until: float


class Node:
    def __init__(self, tables: dict[str, Any], transport: Transport, options: NodeOptions,
                 make_runner: Callable[..., TrialRunner]) -> None:
        self.domain = tables["DOMAIN"]
        self.transport, self.options = transport, options
        self.runner = make_runner(live=self._line, live_action=self._action)
        self.stopping = threading.Event()
        self.pace = Pace(options.speed, self.stopping)
        self.player = Player(options.speed)
        self.robot_joints = RobotJoints()
        # Only to tell the words the domain knows: how long they take to say does not matter.
        self.middleware = Middleware.for_domain(self.domain, lambda word: 0.0)
        self._lock = threading.Lock()
        self._phase, self._task = IDLE, ""
        self._state: str | None = None  # as /robot_state last reported it; None: the context's
        self._commands: queue.Queue[str] = queue.Queue()
        self._answers: queue.Queue[str] = queue.Queue()
        self._body: Body | None = None
        self._poses: dict[str, tuple] = {}
        self._drives: deque[_Drive] = deque()  # the main thread adds, the ticker takes
        self._ticks = 0
        self._trials = 0
        self._ticker = Ticker(1.0 / JOINT_STATE_HZ, self._tick, self.stopping)
        body = self.runner.new_body()  # the robot at home, before any command comes
        try:
            self.player.hold(body.robot.movable_names(), body.robot.all_positions())
            self._poses = body.frames()
        finally:
            body.close()

    # -- the loop ---------------------------------------------------------------------------
    def serve(self) -> None:
        transport = self.transport
        transport.subscribe(m.PARTNER_SPEECH, self._partner)
        transport.subscribe(m.ROBOT_STATE, self._robot_state)
        if self.options.real:
            transport.subscribe(m.JOINT_STATES, self.robot_joints.update)
        self._ticker.start()
        where = "the robot (--real)" if self.options.real else "PyBullet (--sim)"
        transport.log("info", f"ready: context {self.options.context}, motions in {where}; "
                              f"waiting for a command on {m.PARTNER_SPEECH.name}")
        while not self.stopping.is_set() and not transport.shutting_down():
            try:
                command = self._commands.get(timeout=0.1)
            except queue.Empty:
                continue
            result = None
            try:
                result = self._trial(command)
            except Stopped:
                break
            except Exception as error:  # a node serves on: a task that breaks is reported, not fatal
                self._feedback(f"the task {command!r} failed: {type(error).__name__}: {error}", "error")
            finally:
                with self._lock:
                    self._phase, self._task = IDLE, ""
            if result is not None:  # once the next command is welcome: a partner may send it at once
                self._report(result)

    def close(self) -> None:
        self.stopping.set()
        if self._ticker.is_alive():
            self._ticker.join()
        self.transport.close()

    def _trial(self, command: str) -> TrialResult | None:
        spec = TrialSpec(self._trials, self.options.context, command, (), None)
        self._trials += 1
        body = self._body = self.runner.new_body()
        body.follower = self._follow
        body.base_follower = self._drive
        self.player.hold(body.robot.movable_names(), body.robot.all_positions())
        self.pace.start()
        try:
            result = self.runner.run(spec, inner_speech=self.options.inner_speech, answer=self._answer, body=body,
                                     state=self._state)
        except DomainError as error:
            self._feedback(f"the task {command!r} cannot start: {error}", "error")
            return None
        finally:
            self._body = None
            body.close()
        if self.stopping.is_set():
            raise Stopped("the node is shutting down")
        return result

    def _report(self, result: TrialResult) -> None:
        self.transport.publish(m.TRIAL, m.trial(result))
        outcome = "success" if result.success else "failure"
        self.transport.log("info" if result.success else "warn",
                           f"trial {result.spec.id}: {outcome}: {result.verdict.task} — {result.verdict.reason}; "
                           f"t_e {result.te_ms} ms, t_d {result.td_ms} ms, transparent: {result.transparent}")

    # -- what comes in ----------------------------------------------------------------------
    def _feedback(self, text: str, level: str = "warn") -> None:
        self.transport.publish(m.FEEDBACK, m.Text(text))
        self.transport.log(level, text)

    def _partner(self, message: m.Text) -> None:
        text = message.data.strip()
        if not text:
            self._feedback(f"an empty message on {m.PARTNER_SPEECH.name}: nothing to do (send a command, or the "
                           f"answer when the robot asks)")
            return
        with self._lock:
            phase, busy = self._phase, self._task
            if phase == ASKING:
                self._answers.put(text)
                return
            unknown = [] if phase == RUNNING else [w.text for w in self.middleware.content(text) if w.pos is None]
            if phase == IDLE and not unknown:
                self._phase, self._task = RUNNING, text
                self._commands.put(text)
                return
        if phase == RUNNING:
            self._feedback(f"a task is running ({busy!r}): {text!r} is dropped; send it again once {m.TRIAL.name} "
                           f"reports the end of the task")
        else:
            self._feedback(f"{text!r} has words the domain's vocabulary lacks ({', '.join(unknown)}): nothing is done")

    def _robot_state(self, message: m.Text) -> None:
        try:
            state = m.robot_state(message.data)
        except m.BadInput as error:
            self._feedback(f"{m.ROBOT_STATE.name}: {error}")
            return
        with self._lock:
            self._state = state
            running = self._phase != IDLE
        self.transport.log("info", f"the robot is {state}" + (
            ": from the next task on (the running task keeps the state it started in)" if running else ""))

    def _answer(self, question: str) -> str | None:
        """The partner's answer on /partner_speech; None (silence) when none comes in time.
        The model's time stands still meanwhile."""
        deadline = time.monotonic() + self.options.reply_timeout_s
        try:
            while (remaining := deadline - time.monotonic()) > 0:
                if self.stopping.is_set():
                    raise Stopped("the node is shutting down")
                try:
                    return self._answers.get(timeout=min(remaining, 0.1))
                except queue.Empty:
                    continue
        finally:
            with self._lock:
                self._phase = RUNNING
        self._feedback(f"no answer to {question!r} within {self.options.reply_timeout_s:g} s: "
                       f"the robot takes it as silence")
        return None

    # -- what goes out ----------------------------------------------------------------------
    def _frames(self) -> None:
        if self._body is not None:
            self._poses = self._body.frames()
            self.transport.publish(m.TF, m.frames(self.transport.now_s(), self._poses))

    def _line(self, line: Line) -> None:
        self.pace.wait(line.t)
        self._frames()
        if line.kind == "overt" and is_question(line.text):
            with self._lock:  # before it is out: an answer may come back at once
                self._phase = ASKING
        out = m.said(line)
        if out is not None:
            self.transport.publish(*out)
        self.transport.log("info", f"{line.t:8.2f}  {line.kind}: {line.text}")

    def _follow(self, motion: Motion) -> str | None:
        """Each segment as it starts: out on /arm_trajectory; played on /joint_states (--sim),
        or followed by the robot until its joints reach the goal (--real)."""
        self.pace.wait(motion.start_s)
        self._frames()
        self.transport.publish(m.ARM_TRAJECTORY, m.trajectory(motion, self.transport.now_s()))
        if not self.options.real:
            self.player.play(motion, time.monotonic())
            return None
        why = self.robot_joints.reach(motion, motion.segment.duration + self.options.goal_timeout_s, self.stopping)
        if why is not None:
            self._feedback(f"{m.ARM_TRAJECTORY.name} ({motion.arm} arm, {motion.label}): {why}", "error")
        return why

    def _drive(self, move: dict[str, float]) -> None:
        """Each move of the base as it starts: its velocity on /cmd_vel while it lasts."""
        step = m.base_move(move)
        self.pace.wait(step.t)
        self._frames()
        self._drives.append(_Drive(m.twist(step), time.monotonic() + step.duration_s / self.options.speed))

    def _action(self, action: dict[str, Any]) -> None:
        self._frames()
        outcome = "done" if action["executed"] else f"not done: {action['reason']}"
        self.transport.log("info" if action["executed"] else "warn",
                           f"{action['t']:8.2f}  action: {action['verb']} {action['object']} {action['target'] or ''} "
                           f"({action['arm'] or 'no'} arm, {action['duration_s']:.2f} s) {outcome}")

    def _tick(self) -> None:
        transport = self.transport
        if transport.shutting_down():
            self.stopping.set()
            return
        now = transport.now_s()
        if not self.options.real:
            positions, velocities = self.player.sample(time.monotonic())
            transport.publish(m.JOINT_STATES, m.joint_state(now, positions, velocities))
        if self._drives:
            drive = self._drives[0]
            if time.monotonic() < drive.until:
                transport.publish(m.CMD_VEL, drive.twist)
            else:
                self._drives.popleft()
                if not self._drives:
                    transport.publish(m.CMD_VEL, m.STILL)
        self._ticks += 1
        if self._ticks % FRAMES_EVERY == 0:
            transport.publish(m.TF, m.frames(now, self._poses))


def main(args: argparse.Namespace) -> int:
    opened = open_in_context(args)
    if isinstance(opened, int):
        return opened
    tables, context = opened
    from runtime.ros.transport_ros1 import Ros1Transport, RosUnavailable

    try:
        transport = Ros1Transport("innerspeech", args.rosbag)
    except RosUnavailable as error:
        print(f"innerspeech: {error}", file=sys.stderr)
        return 1
    except OSError as error:
        print(f"innerspeech: --rosbag: cannot write {args.rosbag}: {error.strerror or error}", file=sys.stderr)
        return 1
    options = NodeOptions(context, not args.no_inner_speech, args.real, args.speed, args.reply_timeout,
                          args.goal_timeout)
    # A service manager's stop is the same as Ctrl-C: end the trial, close the bag.
    signal.signal(signal.SIGTERM, signal.default_int_handler)
    node = None
    try:
        node = Node(tables, transport, options, lambda **live: make_runner(tables, args, **live))
        node.serve()
    except KeyboardInterrupt:
        pass
    finally:
        if node is not None:
            node.close()
        else:
            transport.close()
    print("innerspeech: the node stopped" + (f"; wrote {args.rosbag}" if args.rosbag else ""), file=sys.stderr)
    return 0
