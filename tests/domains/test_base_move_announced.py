"""The robot says what it does before it does it: when the arm reaches only after the base
moves, the robot says so aloud (the shared model's chain base-move) after it has said what it
is trying to do and before the action starts; when the base stays, it says nothing of a move."""
from __future__ import annotations

MOVE = "I will move a little to reach it"


def test_a_move_of_the_base_is_announced_before_the_action(table_setting):
    result = table_setting.run(8)  # "Give me the spoon": the spoon waits at the basket's far side
    assert result.success
    action = next(a for a in result.actions if a["executed"])
    assert action["base_moves"], "the base must move for this trial to show the announcement"
    lines = [(line.t, line.kind, line.text) for line in result.lines if line.speaker == "robot"]
    said = [text for _, _, text in lines]
    assert MOVE in said
    t_move = next(t for t, kind, text in lines if text == MOVE)
    assert next(kind for _, kind, text in lines if text == MOVE) == "overt"
    assert said.index("I'm trying to give the spoon ...") < said.index(MOVE)
    assert t_move < action["t"]
    assert said[-1] == "Done!"


def test_no_move_no_announcement(table_setting):
    result = table_setting.run(1)  # "Give me the napkin": the right arm reaches it from where it stands
    assert result.success
    action = next(a for a in result.actions if a["executed"])
    assert action["base_moves"] == []
    assert MOVE not in table_setting.said(result, "overt")
