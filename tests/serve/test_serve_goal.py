"""The goal buffer changed by a client between runs, as the tutorial's tasks change it (onehit.py
sets each hand's cards and results with mod-focus and then runs the model)."""
from __future__ import annotations

from pathlib import Path

import pytest

from remote_client import Client, serving

DATA = Path(__file__).resolve().parents[1] / "data"

# what Lisp ACT-R 7.27 prints for tests/data/serve/mod_focus.lisp driven as below
AFTER_MOD_FOCUS = """\
     0.000   GOAL                   GOAL-MODIFICATION
     0.000   PROCEDURAL             CONFLICT-RESOLUTION
     0.050   PROCEDURAL             PRODUCTION-FIRED HEARD
     0.050   PROCEDURAL             CONFLICT-RESOLUTION
     0.050   ------                 Stopped because no events left to process
""".splitlines()

# what Lisp ACT-R 7.27 prints for tests/data/serve/spec_goal.lisp after
# (schedule-set-buffer-chunk 'goal '(state go) 0) and (run 1)
AFTER_SPEC = """\
     0.000   NONE                   SET-BUFFER-CHUNK-FROM-SPEC GOAL \n\
     0.000   PROCEDURAL             CONFLICT-RESOLUTION
     0.050   PROCEDURAL             PRODUCTION-FIRED START
     0.050   PROCEDURAL             CONFLICT-RESOLUTION
     0.050   ------                 Stopped because no events left to process
""".splitlines()


@pytest.fixture
def client():
    with serving(root=DATA) as server:
        c = Client("127.0.0.1", server.port)
        yield c
        c.close()


def test_mod_focus_is_an_event_that_wakes_the_model_at_its_next_run(client):
    client.evaluate("load-act-r-model", str(DATA / "serve" / "mod_focus.lisp"))
    client.evaluate("run", 0.05)
    lines: list[str] = []
    client.add_command("trace-line", lambda text: lines.append(text))
    client.call("monitor", "model-trace", "trace-line")
    goal = client.evaluate("buffer-read", "goal")
    assert client.evaluate("mod-focus", "state", "hearing") == goal
    # as in Lisp the chunk is changed only when the event runs
    assert client.evaluate("buffer-slot-value", "goal", "state") == ["WAITING"]
    client.evaluate("run", 1)
    assert [line.rstrip("\n") for line in lines] == AFTER_MOD_FOCUS
    assert client.evaluate("buffer-slot-value", "goal", "state") == ["DONE"]


def test_a_goal_scheduled_from_a_spec_is_made_when_its_event_runs(client):
    client.evaluate("load-act-r-model", str(DATA / "serve" / "spec_goal.lisp"))
    lines: list[str] = []
    client.add_command("trace-line", lambda text: lines.append(text))
    client.call("monitor", "model-trace", "trace-line")
    client.evaluate("schedule-set-buffer-chunk", "goal", ["state", "go"], 0)
    assert client.evaluate("buffer-read", "goal") == [None]
    client.evaluate("run", 1)
    assert [line.rstrip("\n") for line in lines] == AFTER_SPEC
    assert client.evaluate("buffer-slot-value", "goal", "state") == ["DONE"]
