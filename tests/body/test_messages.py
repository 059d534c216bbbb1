"""The body's reasons read as English sentences, as the robot says them aloud."""
import pytest

from runtime.body.interface import ActionRequest, Body
from runtime.body.spec import Target
from table_scene import ETIQUETTE, basket_scene


@pytest.mark.parametrize("target, words", [
    (Target("left", "box"), "at the left of the box"),
    (Target("right", "box"), "at the right of the box"),
    (Target("on", "box"), "on the box"),
    (Target("over", "box"), "over the box"),
    (Target("under", "box"), "under the box"),
    (Target("near", "box"), "near the box"),
    (Target(pose=(0.1, 0.2, 0.3)), "at (0.100 0.200 0.300)"),
])
def test_a_target_reads_as_a_place(target, words):
    assert target.describe() == words


@pytest.fixture(scope="module")
def body():
    b = Body(basket_scene())
    yield b
    b.close()


def test_a_place_reached_only_through_a_neighbour_says_so(body):
    # The glass stands over the knife's place: set first, it is in the way of the hand.
    body.reset({n: t for n, t in ETIQUETTE.items() if n != "knife"})
    request = ActionRequest("pick-place", "knife", "right", ETIQUETTE["knife"])
    assert body.arm_refusal(request, "right") == (
        "the right arm can set the knife down at its target only by hitting the glass")
    record = body.execute(request)
    assert not record.executed and record.reason == (
        "the right arm can set the knife down at its target only by hitting the glass")
    assert record.target == "at the right of the plate"


def test_an_arm_too_far_from_the_basket_says_what_it_cannot_reach(body):
    body.reset({})
    request = ActionRequest("hand-over", "napkin")
    assert body._plan("left", request, body.target_of(request), move=False)[1] == (
        "the left arm cannot reach the napkin without a collision")
