"""The layout is a schema: a relation to an anchor that is not on the setting surface is read
from where the layout would put that anchor; `near` looks for room at the near spacing."""
import math
from dataclasses import replace

import pytest

from runtime.body.interface import ActionRequest, Body, LayoutError
from runtime.body.relations import on_setting, resolve
from runtime.body.spec import ObjectSpec, SceneSpec, Target
from table_scene import ACROSS, ALONG, CONTAINERS, ETIQUETTE, PLATE_AT, SPACING, SURFACES, TABLE_HEIGHT, basket_scene

HEIGHT = 0.02  # every utensil of the test scene is 2 cm high
# Where "right" sets the knife from the plate's centre, and the spoon from the knife's: the
# gap between their footprints.
KNIFE_RIGHT = ACROSS["plate"] + ACROSS["knife"] + SPACING["right"]
SPOON_RIGHT = ACROSS["knife"] + ACROSS["spoon"] + SPACING["right"]
# Objects set down settle under physics by some micrometres.
TOL = 1e-4


@pytest.fixture()
def body():
    b = Body(basket_scene())
    yield b
    b.close()


def _resolved(body, obj, relation, anchor):
    pos, reason = resolve(body.world, obj, Target(relation, anchor))
    assert reason is None, reason
    return pos


def test_an_anchor_still_at_its_start_counts_at_its_place_in_the_layout(body):
    body.reset({"plate": ETIQUETTE["plate"]})
    knife = body.object_pose("knife")[0]
    assert not on_setting(body.world, "knife") and on_setting(body.world, "plate")
    spoon = _resolved(body, "spoon", "right", "knife")
    # right is +y for a diner facing the robot: the knife's place is right of the plate,
    # the spoon's right of that
    assert spoon == pytest.approx((PLATE_AT[0], PLATE_AT[1] + KNIFE_RIGHT + SPOON_RIGHT, TABLE_HEIGHT + HEIGHT / 2), abs=TOL)
    assert math.dist(spoon[:2], knife[:2]) > 0.3
    # the place is also where the body would take the spoon
    assert body.target_of(ActionRequest("pick-place", "spoon", None, Target("right", "knife"))) == spoon


def test_the_anchor_of_the_anchor_may_wait_too(body):
    body.reset({})
    assert not on_setting(body.world, "plate")
    glass = _resolved(body, "glass", "over", "knife")
    assert glass == pytest.approx((PLATE_AT[0] - ALONG["knife"] - ALONG["glass"] - SPACING["over"], PLATE_AT[1] + KNIFE_RIGHT,
                                   TABLE_HEIGHT + 0.045 / 2), abs=TOL)


def test_a_handed_over_anchor_counts_at_its_place(body):
    body.reset({"plate": ETIQUETTE["plate"], "knife": ETIQUETTE["knife"]})
    before = _resolved(body, "spoon", "right", "knife")
    record = body.execute(ActionRequest("hand-over", "knife", "right"))
    assert record.handed_over, record.reason
    assert body.object_pose("knife") is None
    assert _resolved(body, "spoon", "right", "knife") == pytest.approx(before, abs=TOL)


def test_an_anchor_on_the_setting_counts_where_it_is(body):
    moved = (PLATE_AT[0] + 0.1, PLATE_AT[1] + 0.3, TABLE_HEIGHT + HEIGHT / 2)
    body.reset({"plate": ETIQUETTE["plate"], "knife": Target(pose=moved)})
    assert on_setting(body.world, "knife")
    spoon = _resolved(body, "spoon", "right", "knife")
    assert spoon[:2] == pytest.approx((moved[0], moved[1] + SPOON_RIGHT), abs=TOL)


def _ring_scene(layout) -> SceneSpec:
    """Five small pucks on the main table: a hub and, around it, whatever the test puts."""
    puck = ObjectSpec("hub", "cylinder", (0.02, 0.02), 0.05, (0.5, 0.5, 0.5, 1.0), "main-table", (0.60, 0.10))
    objects = [puck] + [replace(puck, name=n, start=(0.85, 0.1 * k)) for k, n in enumerate("abcde", 1)]
    return SceneSpec(SURFACES, CONTAINERS, tuple(objects), "main-table", math.pi, SPACING, layout=layout)


def test_a_cycle_in_the_layout_is_a_reason_not_a_recursion():
    body = Body(_ring_scene({"a": Target("right", "b"), "b": Target("left", "a")}))
    try:
        body.put("a", "side-table", (0.2, -0.40))
        body.put("b", "side-table", (0.3, -0.40))
        pos, reason = resolve(body.world, "c", Target("near", "a"))
        assert pos is None
        assert reason == "the layout places the a relative to itself, through its anchors"
    finally:
        body.close()


def test_near_ignores_what_stands_on_the_anchor_or_under_it():
    body = Body(basket_scene(("plate", "napkin", "fork")))
    try:
        body.reset({"plate": ETIQUETTE["plate"], "napkin": ETIQUETTE["napkin"]})
        # The napkin lies on the plate: the old free-space test took each for an obstacle
        # of a place near the other and found "no free place near" either.
        for anchor in ("napkin", "plate"):
            near = ACROSS[anchor] + ACROSS["fork"] + SPACING["near"]
            assert _resolved(body, "fork", "near", anchor)[:2] == pytest.approx((PLATE_AT[0], PLATE_AT[1] - near), abs=TOL)
    finally:
        body.close()


def test_near_goes_round_the_anchor_when_the_four_sides_are_taken():
    near = 2 * 0.02 + SPACING["near"]  # the pucks' radii and the gap between them
    body = Body(_ring_scene({}))
    try:
        hub = body.object_pose("hub")[0][:2]
        # diner yaw pi: left is -y, right +y, over -x, under +x
        for name, (dx, dy) in zip("abcd", ((0, -near), (0, near), (-near, 0), (near, 0))):
            body.put(name, "main-table", (hub[0] + dx, hub[1] + dy))
        hub = body.object_pose("hub")[0][:2]
        pos = _resolved(body, "e", "near", "hub")
        # 15 and 30 degrees from "over" towards the left are still too close to the puck
        # over the hub; 45 degrees is free
        a = math.radians(45)
        assert pos[:2] == pytest.approx((hub[0] - near * math.cos(a), hub[1] - near * math.sin(a)), abs=TOL)
        assert math.dist(pos[:2], hub) == pytest.approx(near, abs=TOL)
    finally:
        body.close()


def test_a_place_off_the_anchors_table_cannot_be_laid_out():
    edge = (0.45, 0.58, TABLE_HEIGHT + 0.01)  # the plate at the main table's right edge
    body = Body(replace(basket_scene(), layout={**ETIQUETTE, "plate": Target(pose=edge)}))
    try:
        with pytest.raises(LayoutError) as caught:
            body.reset(["plate", "knife"])
        assert (caught.value.object, caught.value.reason) == (
            "knife", "the place at the right of the plate is off the main-table")
        assert str(caught.value) == "cannot lay out knife: the place at the right of the plate is off the main-table"
        assert isinstance(caught.value, ValueError)
    finally:
        body.close()
