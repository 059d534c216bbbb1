"""Where the relations look for room, an object covers its real footprint: a long thing a
turned strip, not the circle around it."""
import math

from runtime.body.footprint import footprint, overlap
from runtime.body.spec import ObjectSpec


def _box(length, width):
    return ObjectSpec("knife", "box", (length, width, 0.01), 0.05, (0.5, 0.5, 0.5, 1.0), "table", (0.0, 0.0))


def _cylinder(radius):
    return ObjectSpec("glass", "cylinder", (radius, 0.11), 0.2, (0.5, 0.5, 0.5, 1.0), "table", (0.0, 0.0))


def _overlap(a, yaw_a, xy_a, b, yaw_b, xy_b):
    return overlap(footprint(a, yaw_a), xy_a, footprint(b, yaw_b), xy_b)


def test_a_glass_beside_a_long_knife_is_free_of_it():
    knife, glass = _box(0.20, 0.02), _cylinder(0.04)
    # 6 cm from the knife's middle, beside its blade: inside the circle around the knife
    # (10 cm), clear of the strip it covers (1 cm either side).
    assert not _overlap(glass, 0.0, (0.0, 0.06), knife, 0.0, (0.0, 0.0))
    assert _overlap(glass, 0.0, (0.0, 0.045), knife, 0.0, (0.0, 0.0))
    # Beyond its tip, the same distance from its middle is overlap.
    assert _overlap(glass, 0.0, (0.13, 0.0), knife, 0.0, (0.0, 0.0))
    assert not _overlap(glass, 0.0, (0.15, 0.0), knife, 0.0, (0.0, 0.0))


def test_the_turn_of_a_box_counts():
    knife, fork = _box(0.20, 0.02), _box(0.18, 0.02)
    assert not _overlap(knife, 0.0, (0.0, 0.0), fork, 0.0, (0.0, 0.05))
    assert _overlap(knife, math.pi / 2, (0.0, 0.0), fork, 0.0, (0.0, 0.05))
    # Half a turn leaves the strip where it was.
    assert not _overlap(knife, math.pi, (0.0, 0.0), fork, 0.0, (0.0, 0.05))


def test_a_corner_of_a_box_and_a_circle():
    napkin = _box(0.10, 0.10)
    # The circle's centre 4 cm beyond two sides: 5.7 cm from the corner.
    assert not _overlap(_cylinder(0.05), 0.0, (0.09, 0.09), napkin, 0.0, (0.0, 0.0))
    assert _overlap(_cylinder(0.06), 0.0, (0.09, 0.09), napkin, 0.0, (0.0, 0.0))
