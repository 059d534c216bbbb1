"""Plane geometry of a setting, shared by the compiler's scene checks and the robot's body so
that both read a layout the same way: what an object covers of the surface it stands on, when
two things overlap, and where a relation sets an object beside its anchor. It imports nothing
of the project: the body and the compiler both depend on it, never it on them."""
from geometry.footprint import (EPS, NEAR_DIRECTIONS, PLANAR, Footprint, Vec2, beyond, clearance, gap_between,
                                offset, overlap, spaced)

__all__ = ["EPS", "NEAR_DIRECTIONS", "PLANAR", "Footprint", "Vec2", "beyond", "clearance", "gap_between",
           "offset", "overlap", "spaced"]
