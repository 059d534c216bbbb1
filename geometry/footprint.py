"""Footprints and the places of relations.

A box covers the rectangle of its x and y size turned by its yaw, a cylinder the disc of its
radius: a long thin thing covers a strip, not the circle around it. A relation's spacing is
the gap between the anchor's footprint and the object's along the relation's direction, so an
object sits as close beside a wide anchor as beside a narrow one, and a long thin box lying
along the relation's direction keeps its neighbour beyond its end."""
from __future__ import annotations

import math
from dataclasses import dataclass

Vec2 = tuple[float, float]

# Lengths closer than this (metres) count as equal: shapes that touch do not overlap.
EPS = 1e-9
# Each planar relation's direction in the diner's frame as (forward, left) components;
# "over" is beyond, away from the diner, so along the way the diner faces.
PLANAR: dict[str, Vec2] = {"left": (0.0, 1.0), "right": (0.0, -1.0), "over": (1.0, 0.0), "under": (-1.0, 0.0)}
# Where "near" looks for room, (forward, left): the four planar directions first, then every
# 15 degrees around the anchor.
NEAR_DIRECTIONS: tuple[Vec2, ...] = tuple(PLANAR.values()) + tuple(
    (round(math.cos(math.radians(a)), 12), round(math.sin(math.radians(a)), 12))
    for a in range(15, 360, 15) if a % 90)


@dataclass(frozen=True)
class Footprint:
    """A disc of radius `half[0]` (`circle`), or a rectangle of half sides `half` turned by
    `yaw`, about its centre."""
    half: Vec2
    yaw: float = 0.0
    circle: bool = False

    @classmethod
    def box(cls, size_x: float, size_y: float, yaw: float = 0.0) -> "Footprint":
        return cls((size_x / 2, size_y / 2), yaw)

    @classmethod
    def disc(cls, radius: float) -> "Footprint":
        return cls((radius, radius), circle=True)

    @property
    def axes(self) -> tuple[Vec2, Vec2]:
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return (c, s), (-s, c)

    def reach(self, u: Vec2) -> float:
        """How far the footprint reaches from its centre along the unit direction u."""
        if self.circle:
            return self.half[0]
        return sum(h * abs(u[0] * a[0] + u[1] * a[1]) for h, a in zip(self.half, self.axes))

    @property
    def radius(self) -> float:
        """The farthest point from the centre."""
        return self.half[0] if self.circle else math.hypot(*self.half)


def overlap(a: Footprint, pa: Vec2, b: Footprint, pb: Vec2) -> bool:
    """Whether the footprints at pa and pb share some area (touching is not overlapping)."""
    d = (pb[0] - pa[0], pb[1] - pa[1])
    if a.circle and b.circle:
        return math.hypot(*d) < a.half[0] + b.half[0] - EPS
    if a.circle or b.circle:
        box, circle, d = (b, a, (-d[0], -d[1])) if a.circle else (a, b, d)
        # The circle's centre in the box's frame, and the box's point nearest to it.
        local = [d[0] * x + d[1] * y for x, y in box.axes]
        near = [max(-h, min(h, v)) for h, v in zip(box.half, local)]
        return math.dist(local, near) < circle.half[0] - EPS
    # Two rectangles overlap unless one of their four side directions separates them.
    return all(abs(d[0] * n[0] + d[1] * n[1]) < a.reach(n) + b.reach(n) - EPS for n in (*a.axes, *b.axes))


def clearance(a: Footprint, b: Footprint, u: Vec2) -> float:
    """How far apart along the unit direction u the centres must be for b not to overlap a."""
    lo, hi = 0.0, a.radius + b.radius
    if not overlap(a, (0.0, 0.0), b, (0.0, 0.0)):
        return 0.0
    for _ in range(60):  # the shapes are convex and centred: they overlap up to one distance
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if overlap(a, (0.0, 0.0), b, (mid * u[0], mid * u[1])) else (lo, mid)
    return hi


def spaced(anchor: Footprint, obj: Footprint, u: Vec2, gap: float) -> float:
    """How far from the anchor's centre, along the unit direction u, the object's centre
    stands when `gap` separates their footprints along u."""
    return anchor.reach(u) + obj.reach(u) + gap


def gap_between(a: Footprint, pa: Vec2, b: Footprint, pb: Vec2) -> float:
    """The gap between two footprints along the line of their centres (negative where they
    reach into each other along it)."""
    d = math.dist(pa, pb)
    if d < EPS:
        return -(a.radius + b.radius)
    u = ((pb[0] - pa[0]) / d, (pb[1] - pa[1]) / d)
    return d - a.reach(u) - b.reach(u)


def offset(direction: Vec2, distance: float, yaw: float) -> Vec2:
    """The world offset of `distance` along a (forward, left) direction of a diner facing yaw."""
    forward, left = direction
    fx, fy = math.cos(yaw), math.sin(yaw)
    return (distance * (forward * fx - left * fy), distance * (forward * fy + left * fx))


def beyond(shape: Footprint, xy: Vec2, center: Vec2, half: Vec2) -> float:
    """How far (metres) the footprint at xy reaches beyond the world-aligned rectangle of
    `center` and `half` sizes; 0 or less when it lies on it."""
    return max(abs(xy[i] - center[i]) + shape.reach(((1.0, 0.0), (0.0, 1.0))[i]) - half[i] for i in (0, 1))
