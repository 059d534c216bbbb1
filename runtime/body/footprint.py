"""What an object covers of the surface it stands on: a circle for a cylinder, a rectangle
turned by its yaw for a box. A long thin thing covers a strip, not the circle around it, so
whether two things overlap is decided with the shapes themselves. (The scene checks in
compiler/scene_check.py read footprints the same way; the body imports nothing from the
compiler, so it has its own.)"""
from __future__ import annotations

import math
from dataclasses import dataclass

from .spec import ObjectSpec

Vec2 = tuple[float, float]


@dataclass(frozen=True)
class Footprint:
    """A disc of radius `half[0]` (`circle`), or a rectangle of half sides `half` turned by
    `yaw`, about its centre."""
    half: Vec2
    yaw: float = 0.0
    circle: bool = False

    @property
    def axes(self) -> tuple[Vec2, Vec2]:
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return (c, s), (-s, c)

    def reach(self, u: Vec2) -> float:
        """How far the footprint reaches from its centre along the unit direction u."""
        if self.circle:
            return self.half[0]
        return sum(h * abs(u[0] * a[0] + u[1] * a[1]) for h, a in zip(self.half, self.axes))


def footprint(spec: ObjectSpec, yaw: float) -> Footprint:
    if spec.shape == "box":
        return Footprint((spec.size[0] / 2, spec.size[1] / 2), yaw)
    return Footprint((spec.size[0], spec.size[0]), circle=True)


def overlap(a: Footprint, pa: Vec2, b: Footprint, pb: Vec2) -> bool:
    """Whether the footprints at pa and pb share some area (touching does not count)."""
    d = (pb[0] - pa[0], pb[1] - pa[1])
    if a.circle and b.circle:
        return math.hypot(*d) < a.half[0] + b.half[0]
    if a.circle or b.circle:
        box, circle, d = (b, a, (-d[0], -d[1])) if a.circle else (a, b, d)
        # The circle's centre in the box's frame, and the box's point nearest to it.
        local = [d[0] * x + d[1] * y for x, y in box.axes]
        near = [max(-h, min(h, v)) for h, v in zip(box.half, local)]
        return math.dist(local, near) < circle.half[0]
    # Two rectangles overlap unless one of their four side directions separates them.
    return all(abs(d[0] * n[0] + d[1] * n[1]) < a.reach(n) + b.reach(n) for n in (*a.axes, *b.axes))
