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
class _Pairs:
    """What a check compares against a list of obstacles: the fixtures' boxes (the objects'
    rows are filled at each check), which obstacles move, and the margin of each column of a
    check's comparison (see `collides`)."""
    obstacles: list[int]
    fixture_boxes: np.ndarray
    moving: list[int]
    margins: np.ndarray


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
    _cached: _Pairs | None = field(default=None, init=False, repr=False)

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
        # Bounding boxes first: two shapes whose boxes lie further apart than the margin
        # cannot come within it, so only the pairs of links and bodies whose boxes meet are
        # measured. The answer is the one measuring every pair gives, at a fraction of the
        # distance queries.
        links = _boxes(client, robot.body, range(-1, robot.link_count))
        obstacles = self._obstacles()
        pairs = self._pairs(obstacles)
        boxes = pairs.fixture_boxes.copy()
        for k in pairs.moving:
            boxes[k] = p.getAABB(obstacles[k], physicsClientId=client)
        held = None if self.carried is None else self.carried.body
        rows = links if held is None else np.concatenate([links, _boxes(client, held, (-1,))])
        # One comparison for every pair: the rows are the robot's links and what it carries;
        # the columns the obstacles with the robot's margins, the obstacles again with none
        # (what it carries may not touch them) and the robot's own links (nor them).
        meeting = _meeting(rows, np.concatenate([boxes, boxes, links]), pairs.margins)
        count, first_link = len(obstacles), 2 * len(obstacles)
        robot_near: list[bool] = np.any(meeting[:len(links), :count], axis=0).tolist()
        near: list[list[bool]] = meeting.tolist()
        carried_row = near[-1]
        # Every link counts: the lean carries the trunk and head forward over the table.
        for k, body in enumerate(obstacles):
            margin = float(pairs.margins[k])
            if robot_near[k] and any(near[row][k] and p.getClosestPoints(
                    robot.body, body, margin, linkIndexA=row - 1, physicsClientId=client)
                    for row in range(len(links))):
                return self.name(body)
            if held is not None and carried_row[count + k] and p.getClosestPoints(
                    held, body, -PENETRATION, physicsClientId=client):
                return f"{self.name(body)} with the object it carries"
        for link in robot.arm_links[arm][1:]:
            row = near[link + 1]
            for trunk in robot.trunk_links:
                if row[first_link + trunk + 1] and p.getClosestPoints(
                        robot.body, robot.body, 0.0, linkIndexA=link, linkIndexB=trunk, physicsClientId=client):
                    return "the robot's own body"
        if held is None:
            return None
        # What it carries may rest in the hand; any other link it pierces is hit.
        holding = (robot.hand_link[arm], robot.arm_links[arm][-2])
        for link in range(-1, robot.link_count):
            if carried_row[first_link + link + 1] and link not in holding and p.getClosestPoints(
                    held, robot.body, -PENETRATION, linkIndexB=link, physicsClientId=client):
                return "the robot with the object it carries"
        return None

    def _pairs(self, obstacles: list[int]) -> _Pairs:
        """The fixture boxes and margins of a check against these obstacles, worked out once
        for as long as the obstacles stay the same."""
        if self._cached is not None and self._cached.obstacles == obstacles:
            return self._cached
        fixtures = set(self.world.fixtures)
        boxes = np.zeros((len(obstacles), 2, 3))
        for k, body in enumerate(obstacles):
            if body in fixtures:
                boxes[k] = self._fixture_box(body)
        margins = np.concatenate([[self.fixture_clearance if b in fixtures else OBJECT_CLEARANCE
                                   for b in obstacles], np.zeros(len(obstacles) + self.robot.link_count + 1)])
        self._cached = _Pairs(list(obstacles), boxes,
                              [k for k, b in enumerate(obstacles) if b not in fixtures], margins)
        return self._cached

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


def _meeting(boxes: np.ndarray, others: np.ndarray, margins: np.ndarray) -> np.ndarray:
    """Which of `boxes` (rows) come within `margins` (one per column) of which of `others`
    (columns). Each box is read as (lower, -upper) and each other as (upper + margin,
    margin - lower), so that one comparison of six numbers tells whether two meet."""
    mine = boxes.reshape(-1, 6) * _SIGNS
    theirs = others[:, ::-1].reshape(-1, 6) * _SIGNS + margins[:, None]
    return (mine[:, None, :] <= theirs[None, :, :]).all(axis=2)


_SIGNS = np.array((1.0, 1.0, 1.0, -1.0, -1.0, -1.0))


def densify(a: np.ndarray, b: np.ndarray, step: float = 0.03) -> list[np.ndarray]:
    """Joint-space straight line from a to b (both included), no joint moving more than
    `step` radians between neighbours."""
    n = max(1, int(np.ceil(np.max(np.abs(b - a)) / step)))
    return [a + (b - a) * k / n for k in range(n + 1)]
