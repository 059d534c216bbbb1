"""Spatial relations read in the diner's frame with the scene's spacings: the gap between the
anchor's footprint and the spoon's (2.5 cm across the diner's view, 10 cm along it)."""
import pytest

from body_helpers import table_body
from runtime.body.relations import resolve
from runtime.body.spec import Target
from table_scene import ACROSS, ALONG, PLATE_AT, TABLE_HEIGHT


@pytest.fixture(scope="module")
def body():
    b = table_body("spoon")  # plate and knife on the table, the spoon in the basket
    yield b
    b.close()


def _at(body, relation, anchor="plate"):
    pos, reason = resolve(body.world, "spoon", Target(relation, anchor))
    assert reason is None, reason
    return pos


def test_planar_relations_face_the_diner(body):
    px, py, _ = body.object_pose("plate")[0]
    kx, ky, _ = body.object_pose("knife")[0]
    spacing = body.spec.spacing
    across = ACROSS["plate"] + ACROSS["spoon"]
    assert _at(body, "left")[:2] == pytest.approx((px, py - across - spacing["left"]), abs=1e-9)
    # The knife stands at the right of the plate: the spoon's place is the next one out, its
    # own width and the gap further.
    assert _at(body, "right")[:2] == pytest.approx(
        (px, py + across + spacing["right"] + 2 * ACROSS["spoon"] + spacing["right"]), abs=1e-9)
    assert _at(body, "right", "knife")[:2] == pytest.approx(
        (kx, ky + ACROSS["knife"] + ACROSS["spoon"] + spacing["right"]), abs=1e-5)
    # over is beyond, away from the diner: towards the robot
    along = ALONG["plate"] + ALONG["spoon"]
    assert _at(body, "over")[:2] == pytest.approx((px - along - spacing["over"], py), abs=1e-9)
    assert _at(body, "under")[:2] == pytest.approx((px + along + spacing["under"], py), abs=1e-9)
    assert _at(body, "up") == _at(body, "over")
    assert _at(body, "left")[2] == pytest.approx(TABLE_HEIGHT + 0.01)


def test_on_stacks_on_the_anchor(body):
    plate = body.object_pose("plate")[0]
    assert _at(body, "on") == pytest.approx((plate[0], plate[1], plate[2] + 0.01 + 0.01))


def test_near_takes_the_first_free_side_at_the_near_spacing(body):
    px, py, _ = body.object_pose("plate")[0]
    near = body.spec.spacing["near"]
    # left of the plate is free; right of it is the knife's place
    assert _at(body, "near")[:2] == pytest.approx((px, py - ACROSS["plate"] - ACROSS["spoon"] - near), abs=1e-9)
    kx, ky, _ = body.object_pose("knife")[0]
    # the knife's left is the plate, its right is free
    assert _at(body, "near", "knife")[:2] == pytest.approx((kx, ky + ACROSS["knife"] + ACROSS["spoon"] + near),
                                                           abs=1e-9)


def test_explicit_pose_and_unresolvable_targets(body):
    assert resolve(body.world, "spoon", Target(pose=PLATE_AT)) == (PLATE_AT, None)
    assert resolve(body.world, "spoon", Target("left", "glass")) == (
        None, "the glass is not in the scene")
    assert resolve(body.world, "spoon", Target("beside", "plate"))[1] == "unknown relation 'beside'"


def test_a_planar_relation_takes_the_first_free_place_out(body):
    """With the knife moved one place further out, the first place at the right of the
    plate is free again, and it is the one the relation gives."""
    knife = body.object_pose("knife")[0]
    px, py, _ = body.object_pose("plate")[0]
    first = ACROSS["plate"] + ACROSS["spoon"] + body.spec.spacing["right"]
    body.world.place_object("knife", (px, py + first + 0.05, knife[2]), 0.0)
    try:
        assert _at(body, "right")[:2] == pytest.approx((px, py + first), abs=1e-9)
    finally:
        body.world.place_object("knife", knife, 0.0)
