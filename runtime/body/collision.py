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
        # Every link counts: the lean carries the trunk and head forward over the table.
        fixtures = set(self.world.fixtures)
        for body in self._obstacles():
            margin = self.fixture_clearance if body in fixtures else OBJECT_CLEARANCE
            if p.getClosestPoints(robot.body, body, margin, physicsClientId=client):
                return self.name(body)
            if self.carried is not None:
                if p.getClosestPoints(self.carried.body, body, -PENETRATION,
                                      physicsClientId=client):
                    return f"{self.name(body)} with the object it carries"
        for link in robot.arm_links[arm][1:]:
            for trunk in robot.trunk_links:
                if p.getClosestPoints(robot.body, robot.body, 0.0, linkIndexA=link,
                                      linkIndexB=trunk, physicsClientId=client):
                    return "the robot's own body"
        if self.carried is not None:
            hand = robot.hand_link[arm]
            for point in p.getClosestPoints(self.carried.body, robot.body, -PENETRATION,
                                            physicsClientId=client):
                if point[4] not in (hand, robot.arm_links[arm][-2]):
                    return "the robot with the object it carries"
        return None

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


def densify(a: np.ndarray, b: np.ndarray, step: float = 0.03) -> list[np.ndarray]:
    """Joint-space straight line from a to b (both included), no joint moving more than
    `step` radians between neighbours."""
    n = max(1, int(np.ceil(np.max(np.abs(b - a)) / step)))
    return [a + (b - a) * k / n for k in range(n + 1)]
