"""How the hand takes an object, chosen from the object's shape and size.

An object thicker than PINCH_THICKNESS is wrapped: the fingers close across its
footprint (a box's narrower side, a cylinder's diameter), which must fit the hand's opening.
A thinner one (a cloth, a thin disc, a flat bar lying down) is pinched across its thickness,
whatever its footprint: the fingertips come down to the surface it lies on, so the hand may
come as close as PINCH_CLEARANCE to the furniture while it takes it and sets it down."""
from __future__ import annotations

from dataclasses import dataclass

from .collision import FIXTURE_CLEARANCE
from .spec import HandSpec, ObjectSpec

PINCH_THICKNESS = 0.015
PINCH_CLEARANCE = 0.002


@dataclass(frozen=True)
class Grip:
    kind: str          # "wrap" or "pinch"
    width: float       # what the fingers close across (m)
    clearance: float   # how close the hand comes to the furniture (m)


def grip(obj: ObjectSpec) -> Grip:
    if obj.height <= PINCH_THICKNESS:
        return Grip("pinch", obj.height, PINCH_CLEARANCE)
    width = min(obj.size[:2]) if obj.shape == "box" else 2 * obj.size[0]
    return Grip("wrap", width, FIXTURE_CLEARANCE)


def refusal(name: str, obj: ObjectSpec, hand: HandSpec) -> tuple[str, str] | None:
    """("too-big" or "too-heavy", why) when the hand cannot hold the object at all."""
    held = grip(obj)
    if hand.grip_width is not None and held.width > hand.grip_width:
        return "too-big", (f"the {name} is too big for the hand: {held.width * 100:.0f} cm across, "
                           f"and the hand opens {hand.grip_width * 100:.0f} cm")
    if hand.payload is not None and obj.mass > hand.payload:
        return "too-heavy", (f"the {name} is too heavy for the hand: {obj.mass:.2f} kg, "
                             f"the hand holds {hand.payload:.2f} kg")
    return None
