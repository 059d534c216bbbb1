"""An experiment window built by a client over `innerspeech serve`, as ACT-R's tutorial tasks
build theirs through actr.py: the model reads the window's letter and types it, then clicks the
window's button with the mouse. The key, the click and their times, and the model's trace, are
what Lisp ACT-R 7.27 gives for the same task (tests/data/agi/key_task_driver.lisp builds it in
Lisp; key_task.LEVEL.trace are its traces at :trace-detail low, medium and high: the key at
395 ms, the click at 1957 ms)."""
from __future__ import annotations

from pathlib import Path

import pytest

from remote_client import Client, serving

ROOT = Path(__file__).resolve().parents[2]
AGI = ROOT / "tests" / "data" / "agi"


@pytest.fixture
def root(tmp_path, request) -> Path:
    """An ACT-R folder with key_task.lisp at the trace detail the test asks for (low by default)."""
    level = getattr(request, "param", "low")
    (tmp_path / "agi").mkdir()
    source = (AGI / "key_task.lisp").read_text(encoding="utf-8")
    (tmp_path / "agi" / "key_task.lisp").write_text(source.replace(":trace-detail low", f":trace-detail {level}"),
                                                   encoding="utf-8")
    return tmp_path


@pytest.fixture
def client(root):
    with serving(root=root) as srv:
        c = Client("127.0.0.1", srv.port)
        yield c
        c.close()


def build_task(client: Client) -> list:
    events: list = []
    client.add_command("task-key", lambda model, key: events.append(("key", key, client.evaluate("get-time")[0])))
    client.add_command("task-click", lambda *args: events.append(("click", list(args), client.evaluate("get-time")[0])))
    client.evaluate("load-act-r-model", "ACT-R:agi;key_task.lisp")
    client.evaluate("reset")
    window = client.evaluate("open-exp-window", "Keys", [["visible", False], ["width", 300], ["height", 300],
                                                          ["x", 0], ["y", 0]])[0]
    assert window == ["vision", "exp-window", "Keys"]
    assert client.evaluate("add-text-to-exp-window", window, "k", [["x", 40], ["y", 40]]) == [["Keys", "TEXT-VDI-0"]]
    button = client.evaluate("add-button-to-exp-window", window, [["text", "done"], ["x", 150], ["y", 200],
                                                                   ["action", ["task-click", "done"]]])
    assert button == [["Keys", "BUTTON-VDI-0"]]
    client.call("monitor", "output-key", "task-key")
    assert client.evaluate("install-device", window) == [window]
    return events


@pytest.mark.parametrize("root", ["low", "medium", "high"], indirect=True)
def test_the_models_key_and_click_reach_the_task_when_lisp_actr_makes_them(client, root, request):
    level = request.node.callspec.params["root"]
    events = build_task(client)
    lines: list[str] = []
    client.add_command("trace-line", lambda text: lines.append(text[:-1]))
    client.call("monitor", "model-trace", "trace-line")
    client.evaluate("run", 10)
    assert events == [("key", "k", 395), ("click", ["done"], 1957)]
    assert lines == (AGI / f"key_task.{level}.trace").read_text(encoding="utf-8").splitlines()


def test_the_window_shows_its_items_in_the_visicon_and_clearing_it_empties_the_visicon(client):
    build_task(client)
    printed: list[str] = []
    client.add_command("printed", lambda text: printed.append(text))
    client.call("monitor", "command-trace", "printed")
    client.evaluate("run", 0.01)
    client.evaluate("print-visicon")
    shown = "".join(printed)
    assert '"k"' in shown and '"done"' in shown and "OVAL" in shown
    assert client.evaluate("clear-exp-window") == [True]
    assert client.evaluate("remove-items-from-exp-window", ["vision", "exp-window", "Keys"], ["Keys", "TEXT-VDI-0"]) \
        == [None]  # already gone with the rest, as Lisp answers
    assert client.evaluate("close-exp-window", "Keys") == [True]
    assert client.evaluate("visible-virtuals-available?") == [None]
