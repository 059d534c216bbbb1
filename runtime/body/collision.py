"""Collision checks of one arm's configuration against the world, with pybullet distances."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pybullet as p

from .kinematics import Pepper
from .scene import World

# Resting contact reads as a distance of about zero; only real interpenetration collides.
PENETRATION = 1e-3
# The robot keeps this much clear of tables and containers, a margin for the millimetres by
# which dynamic execution strays from the planned joint path...
FIXTURE_CLEARANCE = 1e-2
# ...and this much of objects it is not handling: objects stand close together, and the hand
# passes just above an object's neighbours when it grasps it.
OBJECT_CLEARANCE = 3e-3


@dataclass
class Carried:
    """An object held in the hand: its body and its pose in the hand link frame."""
    body: int
    position: tuple[float, float, float]
    orientation: tuple[float, float, float, float]


@dataclass
class CollisionChecker:
    """`placed` puts objects where they will be when the checked motion runs: planning moves
    the carried object about, and a later segment must not see it where a check left it."""
    robot: Pepper
    world: World
    ignored: set[int] = field(default_factory=set)
    carried: Carried | None = None
    placed: dict[int, tuple] = field(default_factory=dict)
    # Pinching a flat object brings the fingertips down to what it lies on (grasp.py).
    fixture_clearance: float = FIXTURE_CLEARANCE
    # Bounding boxes of the fixtures, which never move: computed at the first check.
    _fixture_boxes: dict[int, np.ndarray] = field(default_factory=dict, init=False, repr=False)

    def _obstacles(self) -> list[int]:
        bodies = self.world.fixtures + list(self.world.objects.values())
        skip = self.ignored | ({self.carried.body} if self.carried else set())
        return [b for b in bodies if b not in skip]

    def move_carried(self, arm: str) -> None:
        if self.carried is None:
            return
        hand_pos, hand_orn = self.robot.hand_pose(arm)
        pos, orn = p.multiplyTransforms(hand_pos, hand_orn, self.carried.position,
                                        self.carried.orientation)
        p.resetBasePositionAndOrientation(self.carried.body, pos, orn,
                                          physicsClientId=self.world.client)

    def collides(self, arm: str, q: np.ndarray) -> str | None:
        """What the arm (or what it carries) would hit at q, as a message names it, or None."""
        robot, client = self.robot, self.world.client
        for body, (pos, orn) in self.placed.items():
            p.resetBasePositionAndOrientation(body, pos, orn, physicsClientId=client)
        robot.set_config(arm, q)
        self.move_carried(arm)
        # Bounding boxes first: a pair whose boxes lie further apart than the margin cannot
        # come within it, so only the pairs whose boxes meet are measured. The answer is the
        # one measuring every pair gives, at a fraction of the distance queries.
        links = _boxes(client, robot.body, range(-1, robot.link_count))
        fixtures = set(self.world.fixtures)
        obstacles = self._obstacles()
        boxes = np.array([self._fixture_box(b) if b in fixtures else p.getAABB(b, physicsClientId=client)
                          for b in obstacles]).reshape(-1, 2, 3)
        margins = np.array([self.fixture_clearance if b in fixtures else OBJECT_CLEARANCE
                            for b in obstacles])
        robot_near = _meeting(links, boxes, margins).any(axis=0).reshape(-1)
        carried = self.carried
        carried_near: np.ndarray = (_meeting(_boxes(client, carried.body, (-1,)), boxes, 0.0)[0]
                                    if carried is not None else np.zeros(len(obstacles), dtype=bool))
        # Every link counts: the lean carries the trunk and head forward over the table.
        for k, body in enumerate(obstacles):
            if robot_near[k] and p.getClosestPoints(robot.body, body, float(margins[k]),
                                                    physicsClientId=client):
                return self.name(body)
            if carried is not None and carried_near[k] and p.getClosestPoints(
                    carried.body, body, -PENETRATION, physicsClientId=client):
                return f"{self.name(body)} with the object it carries"
        arm_links = robot.arm_links[arm][1:]
        self_near = _meeting(links[[link + 1 for link in arm_links]],
                             links[[trunk + 1 for trunk in robot.trunk_links]], 0.0)
        for i, link in enumerate(arm_links):
            for j, trunk in enumerate(robot.trunk_links):
                if self_near[i, j] and p.getClosestPoints(robot.body, robot.body, 0.0, linkIndexA=link,
                                                          linkIndexB=trunk, physicsClientId=client):
                    return "the robot's own body"
        if self.carried is not None:
            hand = robot.hand_link[arm]
            for point in p.getClosestPoints(self.carried.body, robot.body, -PENETRATION,
                                            physicsClientId=client):
                if point[4] not in (hand, robot.arm_links[arm][-2]):
                    return "the robot with the object it carries"
        return None

    def _fixture_box(self, body: int) -> np.ndarray:
        box = self._fixture_boxes.get(body)
        if box is None:
            parts = _boxes(self.world.client, body,
                           range(-1, p.getNumJoints(body, physicsClientId=self.world.client)))
            box = self._fixture_boxes[body] = np.stack([parts[:, 0].min(axis=0), parts[:, 1].max(axis=0)])
        return box

    def name(self, body: int) -> str:
        """The body as a message names what is hit: "the " and its name in the scene."""
        for group in (self.world.surfaces, self.world.containers, self.world.objects):
            for name, b in group.items():
                if b == body:
                    return f"the {name}"
        return f"body #{body}"

    def path_collides(self, arm: str, path: list[np.ndarray]) -> str | None:
        for q in path:
            hit = self.collides(arm, q)
            if hit is not None:
                return hit
        return None


def _boxes(client: int, body: int, links) -> np.ndarray:
    """The axis-aligned bounding boxes of a body's links, as rows of (lower, upper) corners."""
    return np.array([p.getAABB(body, link, physicsClientId=client) for link in links])


def _meeting(boxes: np.ndarray, others: np.ndarray, margin) -> np.ndarray:
    """Which of `boxes` (rows) come within `margin` of which of `others` (columns); the
    margin is one for all or one per column."""
    reach = np.asarray(margin, dtype=float).reshape(1, -1, 1)
    lower, upper = boxes[:, None, 0, :], boxes[:, None, 1, :]
    return ((lower <= others[None, :, 1, :] + reach).all(axis=2)
            & (upper >= others[None, :, 0, :] - reach).all(axis=2))


def densify(a: np.ndarray, b: np.ndarray, step: float = 0.03) -> list[np.ndarray]:
    """Joint-space straight line from a to b (both included), no joint moving more than
    `step` radians between neighbours."""
    n = max(1, int(np.ceil(np.max(np.abs(b - a)) / step)))
    return [a + (b - a) * k / n for k in range(n + 1)]
