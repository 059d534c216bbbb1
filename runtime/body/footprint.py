"""An object's footprint, read from its spec with the shared plane geometry (geometry/), the
same geometry the compiler's scene checks read the layout with."""
from __future__ import annotations

from geometry import Footprint, overlap

from .spec import ObjectSpec

__all__ = ["Footprint", "footprint", "overlap"]


def footprint(spec: ObjectSpec, yaw: float) -> Footprint:
    if spec.shape == "box":
        return Footprint.box(spec.size[0], spec.size[1], yaw)
    return Footprint.disc(spec.size[0])
