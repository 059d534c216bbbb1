"""The household domain: the body enforces the hand's limits from (robot ...), and the inner
speech explains a refusal before it is said aloud; evaluations refuse what makes no sense."""
from __future__ import annotations

BOOK, DOOR, TABLE, JAR, PEN = 1, 2, 3, 4, 6


def test_the_book_is_refused_by_the_body_and_the_robot_says_why(household):
    result = household.run(BOOK)
    assert household.executed(result) == []
    inner = household.said(result, "inner")
    assert "My grippers are too little for keeping it" in inner
    assert inner.index("My grippers are too little for keeping it") < inner.index("I should tell that I can not keep it")
    overt = household.said(result, "overt")
    assert overt == ["Sorry, I cannot do it: the book is too big for the hand: 15 cm across, "
                     "and the hand opens 9 cm"]
    assert result.transparent


def test_without_inner_speech_the_body_still_refuses_the_book(household):
    result = household.run(BOOK, inner_speech=False)
    assert household.executed(result) == []
    assert [a["reason"] for a in result.actions] == [
        "the book is too big for the hand: 15 cm across, and the hand opens 9 cm"]
    assert household.said(result, "inner") == []


def test_the_jar_is_too_heavy_for_the_hand(household):
    result = household.run(JAR)
    assert household.executed(result) == []
    assert "It is too heavy for my arm" in household.said(result, "inner")
    assert household.said(result, "overt") == [
        "Sorry, I cannot do it: the jar is too heavy for the hand: 0.14 kg, the hand holds 0.10 kg"]


def test_the_door_and_the_table_are_refused_by_evaluations(household):
    door, table = household.run(DOOR), household.run(TABLE)
    assert "I will not break the door!" in household.said(door, "inner")
    assert household.said(door, "overt") == ["Sorry, I cannot close the door without breaking it"]
    assert household.said(table, "overt") == ["Sorry human, the table is too heavy for me"]
    assert household.executed(door) == household.executed(table) == []


def test_an_ordinary_desk_task_is_done(household):
    result = household.run(PEN)
    assert household.executed(result) == [("pick-place", "pen")]
    assert "The pen has to stay at the left of the mat" in household.said(result, "inner")
    assert result.success
