"""The ROS 1 transport: rospy publishers and subscribers for the topics of
`runtime.ros.messages`, each message also written to a bag when one is asked for.

ROS 1's Python packages come from Debian (`make ros-deps`) and live in the system Python's
dist-packages, which the project's environment does not see. `import_ros` puts that folder
at the end of the search path, in this process only: every package the environment has
(numpy and the rest) is still found in the environment first, and the other commands never
see Debian's packages at all.
"""
from __future__ import annotations

import importlib
import os
import sys
import threading
from collections.abc import Callable
from pathlib import Path
from types import SimpleNamespace
from typing import Any

from runtime.ros import messages as m

# Where Debian's python3-rospy installs; INNERSPEECH_ROS_PYTHONPATH names other places
# (a ROS built from source), separated as PATH is.
SYSTEM_PACKAGES = "/usr/lib/python3/dist-packages"
ROS_MODULES = ("rospy", "rosgraph", "rosbag", "std_msgs.msg", "sensor_msgs.msg", "trajectory_msgs.msg",
               "geometry_msgs.msg", "tf2_msgs.msg", "rosgraph_msgs.msg")
_LEVELS = {"debug": 1, "info": 2, "warn": 4, "error": 8}


class RosUnavailable(RuntimeError):
    """ROS 1's Python packages cannot be imported here, or no master answers; the text says why."""


def import_ros() -> SimpleNamespace:
    """The ROS 1 modules the transport uses, by their last name (`ros.rospy`, `ros.std_msgs`)."""
    extra = os.environ.get("INNERSPEECH_ROS_PYTHONPATH", SYSTEM_PACKAGES).split(os.pathsep)
    for folder in extra:
        if folder and Path(folder).is_dir() and folder not in sys.path:
            sys.path.append(folder)
    modules = {}
    for name in ROS_MODULES:
        try:
            modules[name.split(".")[0]] = importlib.import_module(name)
        except ImportError as error:
            raise RosUnavailable(
                f"ROS 1's Python packages cannot be imported ({error}); `make ros-deps` installs them from "
                f"Debian's packages (ros-core, python3-rospy, python3-rosbag and the message packages), looked for "
                f"in {os.pathsep.join(extra)} (set INNERSPEECH_ROS_PYTHONPATH for another place)") from None
    return SimpleNamespace(**modules)


class Ros1Transport:
    """One rospy node: a publisher per published topic, the subscriptions the node asks
    for, and the bag. Safe to publish from any thread."""

    def __init__(self, node_name: str, bag_path: str | None = None) -> None:
        ros = self.ros = import_ros()
        uri = ros.rosgraph.get_master_uri()
        if not ros.rosgraph.is_master_online(uri):
            raise RosUnavailable(f"no ROS master answers at {uri}: start roscore, or set ROS_MASTER_URI to one")
        # The node's own options are not ROS remappings, and Ctrl-C is the node's to handle.
        ros.rospy.init_node(node_name, argv=[sys.argv[0]], disable_signals=True)
        self._classes = {
            "std_msgs/String": ros.std_msgs.String, "sensor_msgs/JointState": ros.sensor_msgs.JointState,
            "trajectory_msgs/JointTrajectory": ros.trajectory_msgs.JointTrajectory,
            "geometry_msgs/Twist": ros.geometry_msgs.Twist, "tf2_msgs/TFMessage": ros.tf2_msgs.TFMessage}
        # A subscriber that connects after a trial ended still gets its summary.
        latched = {m.TRIAL.name}
        self._publishers = {topic.name: ros.rospy.Publisher(topic.name, self._classes[topic.type], queue_size=50,
                                                            latch=topic.name in latched)
                            for topic in m.PUBLISHED}
        self._subscribers: list[Any] = []
        self._bag = ros.rosbag.Bag(bag_path, "w") if bag_path else None
        self._bag_lock = threading.Lock()
        self.name = ros.rospy.get_name()

    # -- the node's side ----------------------------------------------------------------------
    def now_s(self) -> float:
        return self.ros.rospy.get_time()

    def publish(self, topic: m.Topic, message: Any) -> None:
        ros_message = self._to_ros(message)
        self._publishers[topic.name].publish(ros_message)
        self._record(topic.name, ros_message)

    def subscribe(self, topic: m.Topic, callback: Callable[[Any], None]) -> None:
        def received(ros_message) -> None:
            self._record(topic.name, ros_message)
            callback(self._from_ros(ros_message))
        self._subscribers.append(self.ros.rospy.Subscriber(topic.name, self._classes[topic.type], received,
                                                           queue_size=50))

    def log(self, level: str, text: str) -> None:
        """To the ROS log (/rosout, and the console), and into the bag with the trial's topics."""
        rospy = self.ros.rospy
        {"debug": rospy.logdebug, "info": rospy.loginfo, "warn": rospy.logwarn, "error": rospy.logerr}[level](text)
        if self._bag is not None:
            entry = self.ros.rosgraph_msgs.Log(level=_LEVELS[level], name=self.name, msg=text)
            entry.header.stamp = rospy.Time.now()
            self._record("/rosout", entry)

    def shutting_down(self) -> bool:
        return self.ros.rospy.is_shutdown()

    def close(self) -> None:
        for subscriber in self._subscribers:
            subscriber.unregister()
        with self._bag_lock:
            if self._bag is not None:
                self._bag.close()
                self._bag = None
        self.ros.rospy.signal_shutdown("the node was stopped")

    # -- conversions ----------------------------------------------------------------------------
    def _record(self, topic: str, ros_message) -> None:
        with self._bag_lock:
            if self._bag is not None:
                self._bag.write(topic, ros_message, self.ros.rospy.Time.now())

    def _stamp(self, seconds: float):
        return self.ros.rospy.Time.from_sec(seconds)

    def _to_ros(self, message: Any):
        ros = self.ros
        if isinstance(message, m.Text):
            return ros.std_msgs.String(data=message.data)
        if isinstance(message, m.JointState):
            out = ros.sensor_msgs.JointState(name=list(message.name), position=list(message.position),
                                             velocity=list(message.velocity))
            out.header.stamp = self._stamp(message.stamp_s)
            return out
        if isinstance(message, m.JointTrajectory):
            out = ros.trajectory_msgs.JointTrajectory(joint_names=list(message.joint_names), points=[
                ros.trajectory_msgs.JointTrajectoryPoint(
                    positions=list(p.positions), velocities=list(p.velocities), accelerations=list(p.accelerations),
                    time_from_start=ros.rospy.Duration.from_sec(p.time_from_start_s))
                for p in message.points])
            out.header.stamp = self._stamp(message.stamp_s)
            return out
        if isinstance(message, m.Twist):
            return ros.geometry_msgs.Twist(linear=ros.geometry_msgs.Vector3(*message.linear),
                                           angular=ros.geometry_msgs.Vector3(*message.angular))
        if isinstance(message, m.Transforms):
            stamped = []
            for t in message.transforms:
                one = ros.geometry_msgs.TransformStamped(child_frame_id=t.child)
                one.header.stamp = self._stamp(message.stamp_s)
                one.header.frame_id = t.parent
                one.transform.translation = ros.geometry_msgs.Vector3(*t.translation)
                one.transform.rotation = ros.geometry_msgs.Quaternion(*t.rotation)
                stamped.append(one)
            return ros.tf2_msgs.TFMessage(transforms=stamped)
        raise TypeError(f"no ROS 1 message for {type(message).__name__}")

    def _from_ros(self, ros_message) -> Any:
        if isinstance(ros_message, self.ros.std_msgs.String):
            return m.Text(ros_message.data)
        if isinstance(ros_message, self.ros.sensor_msgs.JointState):
            return m.JointState(ros_message.header.stamp.to_sec(), tuple(ros_message.name),
                                tuple(ros_message.position), tuple(ros_message.velocity))
        raise TypeError(f"no message of the node's for {type(ros_message).__name__}")
