"""`innerspeech serve DIR`: a client's script runs a domain's trial in the body and watches the
robot's speech and actions through the same remote interface."""
from __future__ import annotations

from pathlib import Path

import pytest

from remote_client import Client, RemoteError, serving

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def client():
    with serving(ROOT / "domains" / "table_setting") as srv:
        c = Client("127.0.0.1", srv.port, timeout=300)
        yield c
        c.close()


def test_a_trial_driven_and_watched_over_the_protocol(client):
    said, done = [], []
    client.add_command("said", lambda t, speaker, kind, text: said.append((speaker, kind, text)))
    client.add_command("done", lambda action: done.append(action))
    client.call("monitor", "robot-speech", "said")
    client.call("monitor", "robot-action", "done")
    (record,) = client.evaluate("run-trial", "Place the napkin on the fork", "I1", ["Yes, I do"])
    assert record["success"] is True and record["context"] == "I1"
    assert ("robot", "overt", "Sorry, do you desire that?") in said
    assert said.index(("partner", "partner", "Yes, I do")) > said.index(("robot", "overt", "Sorry, do you desire that?"))
    assert [(a["verb"], a["object"], a["target"], a["executed"]) for a in done] == [
        ("pick-place", "napkin", "on the fork", True)]
    assert [u["text"] for u in record["utterances"]] == [text for _, _, text in said]


def test_trial_parameters_are_checked(client):
    with pytest.raises(RemoteError, match="the context must be one of"):
        client.evaluate("run-trial", "Give me the fork", "NOWHERE")
    with pytest.raises(RemoteError, match="a string of words"):
        client.evaluate("run-trial", 5)
    with pytest.raises(RemoteError, match="the replies are a list of strings"):
        client.evaluate("run-trial", "Give me the fork", None, "yes")
