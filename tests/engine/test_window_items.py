"""The experiment window's items become the visicon features Lisp ACT-R 7.27 builds for them.

tests/data/agi/window_items.lisp makes a virtual window in Lisp ACT-R 7.27 (text with words,
marks, two lines, a larger font and runs of spaces; two buttons; two lines) and
window_items.visicon is the print-visicon it printed. The same items here must give the same
features: position, kind, colour, value, height and width, in the order Lisp adds them (the
number in each VISUAL-LOCATIONn name).
"""
from __future__ import annotations

import re
from pathlib import Path

import pytest

from runtime.engine.visicon import chop_string
from runtime.engine.window_items import ButtonItem, LineItem, TextItem, Window, lisp_round, orientation

VISICON = Path(__file__).resolve().parents[1] / "data" / "agi" / "window_items.visicon"
ROW = re.compile(r'VISUAL-LOCATION(\d+)\s+NEW\s+\(\s*(-?\d+)\s+(-?\d+)\s+\d+\)\s+(\w+)\s+(\w+)\s+("[^"]*"|\S+)\s+(\d+)\s+(\d+)')


def lisp_rows() -> dict[int, tuple]:
    rows = {}
    for line in VISICON.read_text(encoding="utf-8").splitlines():
        m = ROW.match(line)
        if m:
            n, x, y, kind, color, value, height, width = m.groups()
            rows[int(n)] = (int(x), int(y), kind, color, value, int(height), int(width))
    return rows


def the_window() -> Window:
    w = Window("Test", 10, 20, 400, 300)
    w.added = [TextItem("T0", 50, 60, 75, 20, "BLACK", w, text="Hello, world 42!"),
               TextItem("T1", 100, 150, 75, 20, "RED", w, text="A", font_size=20),
               TextItem("T2", 200, 100, 30, 20, "BLACK", w, text="two\nlines"),
               TextItem("T3", 20, 200, 75, 20, "BLACK", w, text="  a b  c d ..x"),
               ButtonItem("B0", 300, 250, 60, 18, "GRAY", w, text="OK"),
               ButtonItem("B1", 5, 5, 20, 10, "GRAY", w, text=""),
               LineItem("L0", 10, 10, 110, 60, "BLUE", w),
               LineItem("L1", 300, 40, 250, 240, "BLACK", w)]
    return w


def shown(feature: list) -> tuple:
    """A feature as print-visicon shows it: the object's value where there is one."""
    slots = dict(zip(feature[::2], feature[1::2]))
    kind = slots["ISA"][1][1]
    value = slots["VALUE"]
    if isinstance(value, tuple):  # (location-value object-value)
        location, obj = value[1]
        value = f'"{obj[1]}"' if obj is not None else location
    return (slots["SCREEN-X"], slots["SCREEN-Y"], kind, slots["COLOR"], str(value), slots["HEIGHT"], slots["WIDTH"])


def test_every_item_gives_lisp_actrs_features_in_lisp_actrs_order():
    features = [f for item in the_window().sorted_items() for f in item.features()]
    rows = lisp_rows()
    assert len(rows) == 19
    assert [shown(f) for f in features] == [rows[n] for n in range(len(rows))]


def test_a_line_of_text_is_chopped_as_lisp_chops_it():
    assert chop_string("Hello, world 42!") == ["Hello", ",", 1, "world", 1, "42", "!"]
    # the space count is reset only inside a word of two or more characters, as in Lisp: the
    # positions of window_items.visicon ("a" at 49, "b" at 77 ...) follow from these counts
    assert chop_string("  a b  c d ..x") == [2, "a", 3, "b", 4, "c", 4, "d", 4, "..", "x"]
    assert chop_string("can't", "'") == ["can't"]


@pytest.mark.parametrize(("x", "rounded"), [(0.5, 0), (1.5, 2), (2.5, 2), (-0.5, 0), (17.5, 18), (3.4, 3)])
def test_rounding_is_lisps_halves_to_even(x, rounded):
    assert lisp_round(x) == rounded


def test_orientations_run_from_minus_89_to_90_with_0_vertical():
    assert orientation(0, 0, 0, 10) == 0
    assert orientation(0, 0, 10, 0) == 90
    assert orientation(0, 0, 100, 50) == -63
    assert orientation(0, 0, 0, 0) == 90


def test_a_click_finds_the_button_under_it_in_window_coordinates():
    w = the_window()
    ok = w.added[4]
    assert w.button_at(10 + 300, 20 + 250) is ok
    assert w.button_at(10 + 360, 20 + 268) is ok
    assert w.button_at(10 + 361, 20 + 268) is None
    assert w.button_at(5, 5) is None  # outside the window
