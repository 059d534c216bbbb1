"""ROS node benchmark: `innerspeech ros` in real time (--speed 1) on the paper's trial 16, on a
roscore of its own on a free loopback port. Prints the node's start-up time, the latency from
the command on /partner_speech to the first /inner_speech (and how much of it is the model's
own 2 s), how far each inner turn comes from its model time, the /joint_states rate and its
intervals, and the latency from the partner's answer to the next inner turn.

Run from the repository root, with ROS 1 installed (make ros-deps):  .venv/bin/python bench/ros.py
"""
from __future__ import annotations

import json
import os
import signal
import socket
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from runtime.ros.transport_ros1 import import_ros  # noqa: E402

COMMAND, ANSWER = "Place the napkin on the fork", "Yes, I do"


def _port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def main() -> None:
    ros = import_ros()
    rospy, String, JointState = ros.rospy, ros.std_msgs.String, ros.sensor_msgs.JointState
    home = tempfile.mkdtemp(prefix="innerspeech-ros-bench-")
    env = {**os.environ, "ROS_MASTER_URI": f"http://127.0.0.1:{_port()}", "ROS_HOSTNAME": "localhost",
           "ROS_HOME": home}
    os.environ.update(env)
    core = subprocess.Popen(["roscore", "-p", env["ROS_MASTER_URI"].rsplit(":", 1)[1]], env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT, start_new_session=True)
    node = None
    try:
        while not ros.rosgraph.is_master_online(env["ROS_MASTER_URI"]):
            time.sleep(0.1)
        rospy.init_node("innerspeech_bench", anonymous=True, disable_signals=True)
        heard: list[tuple[float, str, object]] = []
        lock = threading.Lock()
        partner = rospy.Publisher("/partner_speech", String, queue_size=10)
        answered: list[float] = []

        def got(message, topic: str) -> None:
            now = time.monotonic()
            with lock:
                heard.append((now, topic, message))
            if topic == "/speech" and message.data.endswith("?"):
                answered.append(time.monotonic())
                partner.publish(String(data=ANSWER))

        subscribers = [rospy.Subscriber(t, k, got, callback_args=t, queue_size=1000)
                       for t, k in (("/inner_speech", String), ("/speech", String), ("/trial", String),
                                    ("/joint_states", JointState), ("/arm_trajectory",
                                                                    ros.trajectory_msgs.JointTrajectory))]
        bag = Path(home) / "trial16.bag"
        started = time.monotonic()
        node = subprocess.Popen([sys.executable, "-m", "runtime.cli", "ros", "domains/table_setting", "--context",
                                 "I1", "--speed", "1", "--rosbag", str(bag)], cwd=ROOT, env=env,
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        while not (partner.get_num_connections() and all(s.get_num_connections() for s in subscribers)):
            time.sleep(0.02)
        ready = time.monotonic() - started
        time.sleep(1.0)
        sent = time.monotonic()
        partner.publish(String(data=COMMAND))
        while not any(topic == "/trial" for _, topic, _ in heard):
            time.sleep(0.05)
        trial = json.loads(next(m.data for _, topic, m in heard if topic == "/trial"))
    finally:
        if node is not None:
            node.send_signal(signal.SIGINT)
            node.wait(30)
        rospy.signal_shutdown("done")
        os.killpg(core.pid, signal.SIGINT)
        core.wait(15)

    said = [(w, topic, m.data) for w, topic, m in heard if topic in ("/inner_speech", "/speech")]
    model = [(u["t"], u["text"]) for u in trial["utterances"] if u["kind"] in ("inner", "overt")]
    question = next(i for i, (_, topic, text) in enumerate(said) if topic == "/speech" and text.endswith("?"))
    before = [w - sent - t for (w, _, _), (t, _) in zip(said[:question + 1], model[:question + 1])]
    first = said[0][0] - sent
    states = [w for w, topic, _ in heard if topic == "/joint_states"]
    gaps = [b - a for a, b in zip(states, states[1:])]
    motion = [w for w, topic, _ in heard if topic == "/arm_trajectory"]
    during = [w for w in states if motion[0] <= w <= motion[-1]]
    after_answer = said[question + 1][0] - answered[0]
    answer_t = next(u["t"] for u in trial["utterances"] if u["kind"] == "partner" and u["text"] == ANSWER)
    print("innerspeech ros, trial 16, --sim --mode kinematic --speed 1 (real time)")
    print(f"  start-up to connected: {ready:.1f} s")
    print(f"  /partner_speech -> first /inner_speech: {first * 1000:.0f} ms (the model's first turn at "
          f"{model[0][0]:.2f} s: {(first - model[0][0]) * 1000:+.0f} ms of node and transport)")
    print(f"  inner turns up to the question, wall time minus model time: {min(before) * 1000:+.0f} .. "
          f"{max(before) * 1000:+.0f} ms")
    print(f"  answer sent -> next inner turn: {after_answer * 1000:.0f} ms (model: "
          f"{(model[question + 1][0] - answer_t) * 1000:.0f} ms after the answer starts)")
    print(f"  /joint_states: {(len(states) - 1) / (states[-1] - states[0]):.1f} Hz over "
          f"{states[-1] - states[0]:.0f} s; intervals median {statistics.median(gaps) * 1000:.1f} ms, "
          f"p99 {sorted(gaps)[int(0.99 * len(gaps))] * 1000:.1f} ms, max {max(gaps) * 1000:.1f} ms; "
          f"{len(during)} during the motion ({motion[-1] - motion[0]:.1f} s from first to last segment)")
    print(f"  /trial: success {trial['success']}, t_e {trial['te_ms']} ms, t_d {trial['td_ms']} ms; "
          f"bag {bag.stat().st_size / 1e6:.1f} MB")


if __name__ == "__main__":
    main()
