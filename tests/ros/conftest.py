"""A real ROS master for the tests of `innerspeech ros`: roscore on a free port of the
loopback (ROS_MASTER_URI set for these tests), one rospy node of the tests' own to publish
and listen with, and the node under test as a subprocess.

Skipped, saying why, only where ROS 1 is not installed (`make ros-deps` installs it)."""
from __future__ import annotations

import os
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pytest

from runtime.ros.transport_ros1 import RosUnavailable, import_ros

ROOT = Path(__file__).resolve().parents[2]
DOMAIN = "domains/table_setting"
# Ten model seconds a wall-clock second: a trial of half a minute takes three.
SPEED = "10"

try:
    ros = import_ros()
    MISSING = None if shutil.which("roscore") else "no roscore on PATH (make ros-deps installs ros-core)"
except RosUnavailable as error:
    ros, MISSING = None, str(error)


def _types() -> dict[str, Any]:
    """The message class of each topic the tests publish or listen to."""
    string = ros.std_msgs.String
    return {"/partner_speech": string, "/robot_state": string, "/inner_speech": string, "/speech": string,
            "/joint_states": ros.sensor_msgs.JointState, "/arm_trajectory": ros.trajectory_msgs.JointTrajectory,
            "/tf": ros.tf2_msgs.TFMessage, "/trial": string, "/feedback": string, "/rosout": ros.rosgraph_msgs.Log,
            "/cmd_vel": ros.geometry_msgs.Twist}


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="session")
def master(tmp_path_factory) -> Iterator[dict[str, str]]:
    """roscore on a free port; the environment the tests and the node under test share."""
    if MISSING is not None:
        pytest.skip(f"ROS 1 is not installed here: {MISSING}")
    port = _free_port()
    env = {"ROS_MASTER_URI": f"http://127.0.0.1:{port}", "ROS_HOSTNAME": "localhost",
           "ROS_HOME": str(tmp_path_factory.mktemp("ros_home"))}
    saved = {k: os.environ.get(k) for k in env}
    os.environ.update(env)
    log = open(Path(env["ROS_HOME"]) / "roscore.log", "w")
    core = subprocess.Popen(["roscore", "-p", str(port)], stdout=log, stderr=subprocess.STDOUT,
                            env={**os.environ, **env}, start_new_session=True)
    deadline = time.monotonic() + 30
    while not ros.rosgraph.is_master_online(env["ROS_MASTER_URI"]):
        assert core.poll() is None and time.monotonic() < deadline, "roscore did not start"
        time.sleep(0.1)
    ros.rospy.init_node("innerspeech_tests", anonymous=True, disable_signals=True)
    try:
        yield {**os.environ, **env}
    finally:
        ros.rospy.signal_shutdown("the tests are over")
        os.killpg(core.pid, signal.SIGINT)  # roscore and the master and rosout it started
        try:
            core.wait(15)
        except subprocess.TimeoutExpired:
            os.killpg(core.pid, signal.SIGKILL)
        log.close()
        for key, value in saved.items():
            if value is None:
                os.environ.pop(key, None)
            else:
                os.environ[key] = value


@dataclass
class Heard:
    wall: float
    topic: str
    message: Any


@dataclass
class Listener:
    """Every message on the node's topics, with the wall-clock time it arrived, in order."""
    heard: list[Heard] = field(default_factory=list)
    lock: threading.Lock = field(default_factory=threading.Lock)
    subscribers: list[Any] = field(default_factory=list)
    hooks: dict[str, Callable[[Any], None]] = field(default_factory=dict)

    def start(self) -> None:
        for topic, kind in _types().items():
            if topic in ("/partner_speech", "/robot_state"):
                continue
            self.subscribers.append(ros.rospy.Subscriber(topic, kind, self._got, callback_args=topic, queue_size=1000))

    def _got(self, message, topic: str) -> None:
        with self.lock:
            self.heard.append(Heard(time.monotonic(), topic, message))
        hook = self.hooks.get(topic)
        if hook is not None:
            hook(message)

    def on(self, topic: str) -> list[Heard]:
        with self.lock:
            return [h for h in self.heard if h.topic == topic]

    def texts(self, topic: str) -> list[str]:
        return [h.message.data for h in self.on(topic)]

    def wait_for(self, what: Callable[[], Any], timeout_s: float = 60.0, why: str = "") -> Any:
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            found = what()
            if found:
                return found
            time.sleep(0.02)
        raise AssertionError(f"timed out after {timeout_s:.0f} s waiting for {why or what}")

    def stop(self) -> None:
        for subscriber in self.subscribers:
            subscriber.unregister()


@dataclass
class RunningNode:
    process: subprocess.Popen
    output: Path
    listener: Listener
    partner: Any
    state: Any
    joints: Any

    def say(self, text: str) -> float:
        """Publish on /partner_speech; the wall-clock time it went out."""
        sent = time.monotonic()
        self.partner.publish(ros.std_msgs.String(data=text))
        return sent

    def log(self) -> str:
        return self.output.read_text(encoding="utf-8", errors="replace")


@pytest.fixture(scope="session")
def ros_node(master):
    """`ros_node(tmp_path, *args)`: the node under test, as a context manager."""
    return lambda tmp_path, *args: _ros_node(master, tmp_path, *args)


@contextmanager
def _ros_node(master: dict[str, str], tmp_path: Path, *args: str) -> Iterator[RunningNode]:
    """`innerspeech ros DOMAIN --context I1 --speed SPEED ARGS` until the block ends (then
    Ctrl-C), once its subscriptions and publishers are connected to the tests' node."""
    listener = Listener()
    listener.start()
    rospy, types = ros.rospy, _types()
    partner = rospy.Publisher("/partner_speech", types["/partner_speech"], queue_size=10)
    state = rospy.Publisher("/robot_state", types["/robot_state"], queue_size=10)
    joints = rospy.Publisher("/joint_states", types["/joint_states"], queue_size=100)
    output = tmp_path / "node.log"
    with open(output, "w") as out:
        process = subprocess.Popen([sys.executable, "-m", "runtime.cli", "ros", DOMAIN, "--context", "I1",
                                    "--speed", SPEED, *args], cwd=ROOT, env=master, stdout=out,
                                   stderr=subprocess.STDOUT)
    node = RunningNode(process, output, listener, partner, state, joints)
    try:
        deadline = time.monotonic() + 90
        while not (partner.get_num_connections() and state.get_num_connections()
                   and all(s.get_num_connections() for s in listener.subscribers)
                   and "ready:" in node.log()):
            assert process.poll() is None, f"the node ended at start:\n{node.log()}"
            assert time.monotonic() < deadline, f"the node did not get ready:\n{node.log()}"
            time.sleep(0.05)
        yield node
    finally:
        if process.poll() is None:
            process.send_signal(signal.SIGINT)
            try:
                process.wait(30)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait()
        listener.stop()
        for publisher in (partner, state, joints):
            publisher.unregister()
