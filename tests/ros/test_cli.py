"""`innerspeech ros` where it cannot run: ROS 1 not importable, or no master to join. One
line that says what to do, exit status 1, no traceback."""
from __future__ import annotations

import os
import socket
import subprocess
import sys
from pathlib import Path

import pytest

pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning:rospy.*")

ROOT = Path(__file__).resolve().parents[2]


def _ros(env: dict[str, str]) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "runtime.cli", "ros", "domains/table_setting"], cwd=ROOT,
                          env={**os.environ, **env}, capture_output=True, text=True, timeout=120)


def test_without_ros_the_node_says_how_to_install_it():
    done = _ros({"INNERSPEECH_ROS_PYTHONPATH": str(ROOT / "no-ros-here")})
    assert done.returncode == 1 and "Traceback" not in done.stderr
    assert done.stderr.startswith("innerspeech: ROS 1's Python packages cannot be imported")
    assert "make ros-deps" in done.stderr


def test_without_a_master_the_node_says_so(master):  # the master fixture: ROS is here, its master elsewhere
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    done = _ros({"ROS_MASTER_URI": f"http://127.0.0.1:{port}"})
    assert done.returncode == 1 and "Traceback" not in done.stderr
    assert done.stderr.strip() == (f"innerspeech: no ROS master answers at http://127.0.0.1:{port}: start roscore, "
                                   f"or set ROS_MASTER_URI to one")
