"""`innerspeech serve` driven by a client that speaks the protocol from its documentation:
what Lisp ACT-R would print and say, at the times it would, and bad input answered, not fatal."""
from __future__ import annotations

import json
import os
import socket
import threading
import time
from pathlib import Path

import pytest

from remote_client import Client, RemoteError, serving
from runtime.cli import main

ROOT = Path(__file__).resolve().parents[2]
REFERENCE = ROOT / "tests" / "data" / "reference"
GATHER = REFERENCE / "gather_words.lisp"


@pytest.fixture
def server():
    with serving(root=ROOT / "tests" / "data") as srv:
        yield srv


@pytest.fixture
def client(server):
    c = Client("127.0.0.1", server.port)
    yield c
    c.close()


def gather(client: Client, path: str = str(GATHER)) -> None:
    client.evaluate("load-act-r-model", path)
    client.evaluate("install-device", ["speech", "microphone"])
    for word, onset in (("bring", 0), ("it", 1), ("here", 2)):
        client.evaluate("new-word-sound", word, onset)


def test_a_client_hears_what_the_model_says_when_lisp_actr_says_it(client):
    heard = []
    client.add_command("speech-heard", lambda model, text: heard.append((model, text, client.evaluate("get-time")[0])))
    gather(client)
    assert client.evaluate("set-parameter-value", ":sound-decay-time", 0.4) == [0.4]
    assert client.evaluate("get-parameter-value", ":sound-decay-time") == [0.4]
    assert client.call("monitor", "output-speech", "speech-heard") == ["speech-heard"]
    assert client.evaluate("run", 10) == [4.8, None, False]
    # Lisp ACT-R: MICROPHONE output-speech GATHER-WORDS BRING IT HERE (3 words) at 2.850
    assert heard == [("GATHER-WORDS", "BRING IT HERE (3 words,  bring it here)", 2850)]
    assert client.evaluate("get-time", True) == [4800]


def test_the_model_trace_reaches_its_monitor_line_for_line(client):
    lines = []
    client.add_command("trace-line", lambda text: lines.append(text))
    client.call("monitor", "model-trace", "trace-line")
    gather(client)
    client.evaluate("run", 10)
    assert all(line.endswith("\n") for line in lines)
    assert [line[:-1] for line in lines] == (REFERENCE / "gather_words.trace").read_text().splitlines()


def test_the_authors_demo_sequence_with_a_logical_pathname(client):
    # demo.py's calls, the model named as ACT-R names files under its folder (--root tests/data)
    client.evaluate("load-act-r-model", "ACT-R:reference;gather_words.lisp")
    assert client.evaluate("current-model") == ["GATHER-WORDS"]
    client.call("set-name", "demo")
    assert client.call("check", "speech-heard") == [None]
    client.add_command("speech-heard", lambda model, text: True)
    assert client.call("check", "speech-heard") == [True, True, "speech-heard, a test client's command"]
    client.call("monitor", "output-speech", "speech-heard")
    client.evaluate("install-device", ["speech", "microphone"])
    for word, onset in (("bring", 0), ("it", 1), ("here", 2)):
        client.evaluate("new-word-sound", word, onset)
    client.evaluate("run", 30)
    goal = client.evaluate("buffer-read", "goal")[0]
    assert client.evaluate("chunk-slot-value", goal, "state") == ["DONE"]
    assert client.evaluate("chunk-slot-value", goal, "said") == ["'BRING IT HERE'"]
    assert client.evaluate("buffer-slot-value", "goal", "n") == [3]
    client.call("remove-monitor", "output-speech", "speech-heard")
    assert client.call("remove", "speech-heard") == ["speech-heard"]


def test_reset_and_reload_run_the_same_again(client):
    lines = []
    client.add_command("trace-line", lambda text: lines.append(text))
    client.call("monitor", "model-trace", "trace-line")
    gather(client)
    client.evaluate("run", 10)
    first, lines[:] = list(lines), []
    for again in ("reset", "reload"):
        client.evaluate(again)
        for word, onset in (("bring", 0), ("it", 1), ("here", 2)):
            client.evaluate("new-word-sound", word, onset)
        client.evaluate("run", 10)
        assert lines == first, again
        lines[:] = []


def test_memory_and_buffers(client):
    client.evaluate("load-act-r-model", str(GATHER))
    assert client.evaluate("add-dm", ["m9", "isa", "meaning", "word", "'again'", "sense", "again", "level", 9]) == [["M9"]]
    assert client.evaluate("chunk-slot-value", "m9", "word") == ["'again'"]
    assert client.evaluate("mod-chunk", "m9", "level", 10) == ["M9"]
    assert client.evaluate("chunk-slot-value", "m9", "level") == [10]
    assert client.evaluate("define-chunks", ["isa", "listen", "state", "waiting"])[0][0].startswith("LISTEN")
    printed = []
    client.add_command("printed", lambda text: printed.append(text))
    client.call("monitor", "command-trace", "printed")
    assert client.evaluate("pprint-chunks", "m9") == [["M9"]]
    assert printed[0] == "M9\n" and '  WORD   "again"\n' in printed
    client.evaluate("run", 0.05)
    assert client.evaluate("buffer-read", "goal")[0] is not None
    assert client.evaluate("mod-focus", "state", "hearing") == [client.evaluate("buffer-read", "goal")[0]]
    # Lisp's mod-focus is an event: the chunk changes when the model next runs
    assert client.evaluate("buffer-slot-value", "goal", "state") == ["WAITING"]
    client.evaluate("run", 0)
    assert client.evaluate("buffer-slot-value", "goal", "state") == ["HEARING"]
    client.evaluate("buffer-status", "goal")
    assert "  state free            : T\n" in printed  # Lisp ACT-R's columns
    assert client.evaluate("whynot", "say-it") == [None]
    assert "Production SAY-IT does NOT match.\n" in printed
    assert client.evaluate("pdisable", "attend") == [True]
    assert client.evaluate("penable", "attend") == [True]


def test_bad_messages_get_error_replies_and_the_server_goes_on(server, client):
    client.send_raw(b'{"method": "evaluate", "params": ["get-time"' + b"\x04")
    client.send_raw(b"[1, 2]\x04")
    client.send_raw(b"\xff\xfe\x04")
    deadline = time.time() + 5
    while len(client.unmatched) < 3 and time.time() < deadline:
        time.sleep(0.01)
    assert [m["id"] for m in client.unmatched] == [None, None, None]
    assert "not JSON" in client.unmatched[0]["error"]["message"]
    assert "not UTF-8" in client.unmatched[2]["error"]["message"]
    for method, params, message in [
        ("frobnicate", [], "Invalid method 'frobnicate'"),
        ("evaluate", [], "Invalid form for 'evaluate' method"),
        ("remove", ["a", "b"], "Invalid form for 'remove' method"),
        ("evaluate", ["no-such-command", None], "Command 'no-such-command' not found"),
        ("evaluate", ["get-time", None, True, 1, 2], "get-time: wrong parameters (3 given)"),
        ("evaluate", ["chunk-slot-value", None, "nobody", "state"], "there is no current model"),
        ("monitor", ["output-speech", "nobody"], "does not exist thus it cannot monitor"),
    ]:
        with pytest.raises(RemoteError, match=message.replace("(", r"\(").replace(")", r"\)")):
            client.call(method, *params)
    client.evaluate("load-act-r-model", str(GATHER))
    warnings = []
    client.add_command("warned", lambda text: warnings.append(text))
    client.call("monitor", "warning-trace", "warned")
    assert client.evaluate("chunk-slot-value", None, "state") == [None]  # as demo.py meets it
    assert warnings == ["#|Warning: NIL does not name a chunk in the current model. |#\n"]
    with pytest.raises(RemoteError, match="does not name a buffer"):
        client.evaluate("buffer-read", "nowhere")
    with pytest.raises(RemoteError, match="real-time runs are not supported"):
        client.evaluate("run-n-events", 3, True)
    assert client.evaluate("get-time") == [0]


def test_a_real_time_run_takes_as_long_on_the_clock_as_in_the_model(client):
    gather(client)
    started = time.monotonic()
    assert client.evaluate("run", 1, True) == [1.0, None, False]
    assert time.monotonic() - started >= 0.9  # each event waited for the clock to reach its time
    assert client.evaluate("get-time", True) == [1000]


def test_a_client_command_that_raises_is_an_error_reply(client):
    def broken(*args):
        raise ValueError("the client's own bug")
    client.add_command("broken", broken)
    with pytest.raises(RemoteError, match="ValueError: the client's own bug"):
        client.evaluate("broken", 1)
    # as a monitor its failure is a warning: the run goes on
    warnings = []
    client.add_command("warned", lambda text: warnings.append(text))
    client.call("monitor", "warning-trace", "warned")
    client.call("monitor", "output-speech", "broken")
    gather(client)
    assert client.evaluate("run", 10)[0] == 4.8
    assert any("'broken' as a monitor for 'output-speech'" in w for w in warnings)


def test_a_client_that_vanishes_mid_run_leaves_the_server_serving(server, client):
    leaver = Client("127.0.0.1", server.port)
    gone = threading.Event()

    def vanish(model, text):
        gone.set()
        leaver.close()
        time.sleep(10)  # never answers: the server must notice the closed socket

    leaver.add_command("vanish", vanish)
    leaver.call("monitor", "output-speech", "vanish")
    gather(client)
    started = time.time()
    assert client.evaluate("run", 10)[0] == 4.8
    assert gone.is_set() and time.time() - started < 5
    assert client.call("check", "vanish") == [None]  # its commands went with it
    assert client.evaluate("get-time") == [4800]


def test_one_model_runs_at_a_time(server, client):
    other = Client("127.0.0.1", server.port)
    refused = []

    def meanwhile(model, text):
        try:
            other.evaluate("run", 1)
        except RemoteError as exc:
            refused.append(str(exc))
        return True

    client.add_command("meanwhile", meanwhile)
    client.call("monitor", "output-speech", "meanwhile")
    gather(client)
    client.evaluate("run", 10)
    other.close()
    assert refused == ["run cannot be called while run is running"]


def test_unsafe_lisp_in_a_model_file_is_diagnosed_not_run(client, tmp_path):
    marker = tmp_path / "ran"
    source = tmp_path / "unsafe.lisp"
    source.write_text(f'(clear-all)\n(defvar *x* (open "{marker}" :direction :output))\n(define-model m)\n')
    with pytest.raises(RemoteError, match=r"unsafe.lisp:2:14: top level: \(open \.\.\.\) is not allowed"):
        client.evaluate("load-act-r-model", str(source))
    assert not marker.exists()
    with pytest.raises(RemoteError, match="ACT-R logical pathname|under the ACT-R root"):
        client.evaluate("load-act-r-model", "ACT-R:..;secret.lisp")


def test_the_address_files_say_where_the_server_is(server, tmp_path):
    server.write_address_files(tmp_path)
    assert (tmp_path / "act-r-address.txt").read_text() == "127.0.0.1"
    assert (tmp_path / "act-r-port-num.txt").read_text() == str(server.port)


def test_several_clients_and_raw_protocol_framing(server):
    # two requests in one packet and one request split over two: the ASCII 4 frames them
    sock = socket.create_connection(("127.0.0.1", server.port), timeout=5)
    sock.sendall(b'{"method": "set-name", "params": ["raw"], "id": 1}\x04{"method": "check", "params": ["run"], "id": 2}\x04{"method": "che')
    sock.sendall(b'ck", "params": ["nothing"], "id": 3}\x04')
    data = b""
    while data.count(b"\x04") < 3:
        data += sock.recv(4096)
    replies = sorted((json.loads(m) for m in data.split(b"\x04") if m), key=lambda m: m["id"])
    assert replies[0] == {"result": ["raw"], "error": None, "id": 1}
    assert replies[1]["result"][0] is True and replies[1]["result"][1] is False
    assert replies[2] == {"result": [None], "error": None, "id": 3}
    sock.close()


@pytest.mark.parametrize("argv, message", [
    (["serve", "--port", "70000"], "--port: must be a TCP port from 0 (any free one) to 65535, not 70000"),
    (["serve", "--host", "example"], "--host: must be an IP address to listen on"),
    (["serve", "--root", "/no/such/folder"], "--root: must be an existing folder"),
])
def test_bad_options_are_one_line_and_status_2(capsys, argv, message):
    assert main(argv) == 2
    assert message in capsys.readouterr().err


CALLS_BACK = """(clear-all)
(define-model calls-back
  (sgp :esc t)
  (chunk-type item name next)
  (add-dm (a isa item name "one" next b) (b isa item name "two" next nil))
  (goal-focus a)
  (p tell
     =goal> isa item name =n next =next
     ==>
     !bind! =answer ("note-item" =n =next 3)
     !output! (the client answered =answer)
     +goal> isa item name =answer next nil))
"""


def test_a_model_calls_a_client_command_from_eval_as_dispatch_eval_does(client, tmp_path):
    source = tmp_path / "calls_back.lisp"
    source.write_text(CALLS_BACK)
    notes, lines = [], []
    client.add_command("note-item", lambda name, next_, n: notes.append((name, next_, n)) or f"noted {name}")
    client.add_command("trace-line", lambda text: lines.append(text))
    client.call("monitor", "model-trace", "trace-line")
    client.evaluate("load-act-r-model", str(source))
    client.evaluate("run", 1)
    assert notes == [("one", "B", 3)]  # a string stays a string, a chunk is its name
    assert 'THE CLIENT ANSWERED "noted one" \n' in lines


def test_statistics_and_pdisable_until_reset(client):
    printed = []
    client.add_command("printed", lambda text: printed.append(text))
    client.call("monitor", "command-trace", "printed")
    r = client.evaluate("correlation", [1, [2, 3]], [2, 4, 6.5])[0]
    assert r == pytest.approx(0.9979487157886736)  # numpy.corrcoef gives the same
    assert client.evaluate("mean-deviation", [1, 2], [1, 4], False) == [pytest.approx(2 ** 0.5)]
    assert printed == ["CORRELATION:  0.998\n"]
    gather(client)
    client.evaluate("pdisable", "attend")
    client.evaluate("run", 10)
    assert client.evaluate("buffer-slot-value", "goal", "state") == ["WAITING"]
    client.evaluate("reset")  # every production enabled again
    for word, onset in (("bring", 0), ("it", 1), ("here", 2)):
        client.evaluate("new-word-sound", word, onset)
    client.evaluate("run", 10)
    assert client.evaluate("buffer-slot-value", "goal", "state") == ["DONE"]


def test_run_n_events_and_run_until_condition(client):
    lines = []
    client.add_command("trace-line", lambda text: lines.append(text))
    client.call("monitor", "model-trace", "trace-line")
    gather(client)
    assert client.evaluate("run-n-events", 5)[0] == 0.3
    assert lines[-1] == "     0.300   ------                 Stopped because event limit reached\n"
    asked = []

    def past_two(t):
        asked.append(t)
        return t > 2.0

    client.add_command("past-two", past_two)
    client.evaluate("run-until-condition", "past-two")
    assert lines[-1].endswith("Stopped because condition is true\n") and asked[-1] > 2.0 >= asked[-2]
    assert client.evaluate("get-time") == [round(asked[-2] * 1000)]
    client.evaluate("run-full-time", 10)
    assert client.evaluate("get-time")[0] == round(asked[-2] * 1000) + 10000
    assert lines[-1].endswith("Stopped because time limit reached\n")
    with pytest.raises(RemoteError, match="above zero"):
        client.evaluate("run-n-events", 0)


def test_the_command_line_server_writes_its_address_and_serves(tmp_path):
    import subprocess
    import sys

    env = dict(os.environ, HOME=str(tmp_path), PYTHONPATH=str(ROOT))
    proc = subprocess.Popen([sys.executable, "-m", "runtime.cli", "serve", str(GATHER), "--port", "0"], cwd=ROOT,
                            env=env, stderr=subprocess.PIPE, text=True)
    try:
        banner = proc.stderr.readline()
        assert banner.startswith("innerspeech serve: ACT-R dispatcher on 127.0.0.1:")
        port = int((tmp_path / "act-r-port-num.txt").read_text())
        assert banner.strip().endswith(f":{port}") and (tmp_path / "act-r-address.txt").read_text() == "127.0.0.1"
        c = Client("127.0.0.1", port)
        assert c.evaluate("current-model") == ["GATHER-WORDS"]  # the model given on the command line
        c.close()
    finally:
        proc.terminate()
        proc.wait(10)


def test_sdm_searches_memory_with_actr_slot_equality(client):
    client.evaluate("load-act-r-model", str(GATHER))
    assert client.evaluate("sdm", "word", "'BRING'") == [["M1"]]  # the chunk holds "bring"
    assert client.evaluate("sdm", "level", 2) == [["M2"]]  # it holds 2.0
    assert client.evaluate("sdm", ">", "level", 1.5, "-", "word", "'here'") == [["M2"]]
    assert client.evaluate("sdm", "word", "'nothing'") == [None]
    assert client.evaluate("dm", "m3") == [["M3"]]


AUTHORS = os.environ.get("INNERSPEECH_AUTHORS_MODEL")


@pytest.mark.skipif(not AUTHORS, reason="the paper's model has no licence and is not in the repository; "
                                        "set INNERSPEECH_AUTHORS_MODEL to a copy of INNER/inner_model.lisp")
def test_the_papers_demo_over_the_protocol(client):
    # demo.py's calls; Lisp ACT-R's microphone hears the five sentences at these times
    heard = []
    client.evaluate("load-act-r-model", AUTHORS)
    client.evaluate("set-parameter-value", ":sound-decay-time", 0.4)
    client.add_command("inner-speech-response", lambda model, text: heard.append((client.evaluate("get-time")[0], text)))
    client.call("monitor", "output-speech", "inner-speech-response")
    client.evaluate("install-device", ["speech", "microphone"])
    for i, word in enumerate(("put", "napkin", "near", "table")):
        client.evaluate("new-word-sound", word, 1.5 * i)
    client.evaluate("run", 30)
    assert [t for t, _ in heard][:4] == [5275, 7275, 9075, 11025]
    assert heard[4] in ((14875, "Would you like I do that action anyway?"), (14825, "Would you like I do that action anyway?"))
    assert client.evaluate("chunk-slot-value", client.evaluate("buffer-read", "goal")[0], "state") == ["ATTENDING-CONF"]


def test_the_visicon_over_the_protocol_as_actr_py_calls_it(client):
    # actr.add_visicon_features / modify / delete / print_visicon, features as the wire encodes them
    client.evaluate("load-act-r-model", str(REFERENCE / "vis_print.lisp"))
    printed = []
    client.add_command("printed", lambda text: printed.append(text))
    client.call("monitor", "command-trace", "printed")
    assert client.evaluate("add-visicon-features", ["screen-x", 1, "screen-y", 2]) == [["VISICON-ID4"]]
    assert client.evaluate("run", 1)[0] == 0.5  # the stuffed location is erased at 0.5, then nothing is left
    client.evaluate("print-visicon")
    assert "".join(printed) == (REFERENCE / "vis_print.visicon").read_text()
    assert client.evaluate("modify-visicon-features", ["visicon-id4", "value", "'moved'"]) == [["VISICON-ID4"]]
    assert client.evaluate("delete-visicon-features", "visicon-id0", "nothing") == [["VISICON-ID0", None]]
    assert client.evaluate("set-visloc-default", "kind", "text", ":attended", "nil") == [True]
    client.evaluate("run", 1)
    text = client.evaluate("printed-visicon")[0]
    assert '"moved"' in text and "VISUAL-LOCATION0" not in text
    assert client.evaluate("set-visual-center-point", 10, 20) == [[10, 20]]
    assert client.evaluate("attend-visual-coordinates", 5, 6) == [True]
    assert client.evaluate("remove-visual-finsts", True) == [None]
    with pytest.raises(RemoteError, match="coordinates must be numbers"):
        client.evaluate("attend-visual-coordinates", "here", 6)
    assert client.evaluate("add-word-characters", "'-'") == [["-"]]
    assert client.evaluate("set-default-vis-loc-slots", "x", "y", "z") == [True]
    assert client.evaluate("add-visicon-features", ["x", 5, "y", 6, "kind", "dot"]) == [["VISICON-ID5"]]
    assert client.evaluate("delete-all-visicon-features") == [True]
    client.evaluate("run", 1)
    assert client.evaluate("printed-visicon")[0].splitlines()[0].split() == ["Name", "Att", "Loc"]


def test_a_client_monitors_the_keys_the_model_presses(client):
    # the keys and times Lisp ACT-R 7.27 prints for manual_keys (KEYBOARD output-key MANUAL-KEYS a at 0.260 ...)
    pressed = []
    client.add_command("key-pressed", lambda model, key: pressed.append((model, key, client.evaluate("get-time")[0])))
    client.evaluate("load-act-r-model", str(REFERENCE / "manual_keys.lisp"))
    assert client.evaluate("current-devices", "motor") == [[["motor", "keyboard"]]]
    assert client.call("monitor", "output-key", "key-pressed") == ["key-pressed"]
    client.evaluate("run", 20)
    assert pressed[:4] == [("MANUAL-KEYS", "a", 260), ("MANUAL-KEYS", "s", 510), ("MANUAL-KEYS", "j", 660),
                           ("MANUAL-KEYS", "j", 860)]
    assert [key for _, key, _ in pressed] == ["a", "s", "j", "j", "g", "h", "1", "space", "return", "d", "k", "x",
                                              "b", "k"]
    printed = []
    client.add_command("printed", lambda text: printed.append(text))
    client.call("monitor", "command-trace", "printed")
    client.evaluate("buffer-status", "manual")
    # as Lisp ACT-R prints it after the run: the buffer's queries, then the module's states
    assert printed[0] == "MANUAL:\n" and printed[-7:] == [
        "  preparation free      : T\n", "  preparation busy      : NIL\n",
        "  processor free        : T\n", "  processor busy        : NIL\n",
        "  execution free        : T\n", "  execution busy        : NIL\n",
        "  last-command          : PRESS-KEY\n"]


def test_devices_installed_and_removed_by_a_client(client):
    clicks, warnings = [], []
    client.add_command("clicked", lambda model, loc, finger: clicks.append((loc, finger, client.evaluate("get-time")[0])))
    client.add_command("warned", lambda text: warnings.append(text))
    client.call("monitor", "click-mouse", "clicked")
    client.call("monitor", "model-trace", "warned")
    client.evaluate("load-act-r-model", str(REFERENCE / "manual_mouse.lisp"))
    assert client.evaluate("remove-device", ["motor", "cursor", "mouse"]) == [True]
    assert client.evaluate("current-devices", "motor") == [[["motor", "keyboard"]]]
    assert client.evaluate("install-device", ["motor", "cursor", "mouse"]) == [["motor", "cursor", "mouse"]]
    assert client.evaluate("install-device", ["motor", "cursor", "mouse"]) == [None]
    client.evaluate("run", 20)
    # Lisp ACT-R: MOUSE click-mouse MANUAL-MOUSE (100 50 1080) INDEX at 1.309, (320 160 1080) at 2.604
    assert clicks == [([100, 50, 1080], "INDEX", 1309), ([320, 160, 1080], "INDEX", 2604)]
    assert '#|Warning: The device ("motor" "cursor" "mouse") is already installed. No device installed. |#\n' in warnings
    client.evaluate("reset")
    assert client.evaluate("current-devices", "motor") == [[["motor", "cursor", "mouse"], ["motor", "keyboard"]]]
    assert client.evaluate("set-hand-location", "right", 28, 2, ["motor", "cursor", "mouse"]) == [True]
    assert client.evaluate("set-cursor-position", 10, 20) == [[10, 20, 1080]]


def test_the_microphone_removed_hears_nothing(client):
    heard = []
    client.add_command("speech-heard", lambda model, text: heard.append(text))
    client.call("monitor", "output-speech", "speech-heard")
    gather(client)
    assert client.evaluate("current-devices", "speech") == [[["speech", "microphone"]]]
    assert client.evaluate("remove-device", ["speech", "microphone"]) == [True]
    client.evaluate("run", 10)
    assert heard == []


def test_the_seed_reads_as_where_the_stream_is(client, tmp_path):
    # Lisp ACT-R 7.27: (sgp :seed (42 0)) in the model, then (get-parameter-value :seed) gives
    # (42 0), after (act-r-random 10) and (act-r-random 1.0) (42 2), and after (reset) (42 0)
    model = tmp_path / "seeded.lisp"
    model.write_text("(clear-all)\n(define-model seeded (sgp :seed (42 0)))\n")
    client.evaluate("load-act-r-model", str(model))
    assert client.evaluate("get-parameter-value", ":seed") == [[42, 0]]
    client.evaluate("act-r-random", 10)
    client.evaluate("act-r-random", 1.0)
    assert client.evaluate("get-parameter-value", ":seed") == [[42, 2]]
    client.evaluate("reset")
    assert client.evaluate("get-parameter-value", ":seed") == [[42, 0]]


def test_a_model_calls_a_client_command_among_its_own_as_call_act_r_command_does(client, tmp_path):
    # the tutorial's categorize model: (call-act-r-command "create-example-memories") in its
    # define-model adds the training examples through the client, at the load and at each reset
    source = tmp_path / "examples.lisp"
    source.write_text("(clear-all)\n(define-model examples\n  (chunk-type example category size)\n"
                      "  (call-act-r-command \"make-examples\" 2))\n")
    calls = []

    def make_examples(n):
        calls.append(n)
        for k in range(n):
            client.evaluate("add-dm", ["isa", "example", "category", k + 1, "size", 10 * (k + 1)])

    client.add_command("make-examples", make_examples)
    client.evaluate("load-act-r-model", str(source))
    assert calls == [2]
    assert client.evaluate("sdm", "category", 2) == [["EXAMPLE1"]]
    assert client.evaluate("chunk-slot-value", "EXAMPLE1", "size") == [20]
    client.evaluate("reset")
    assert calls == [2, 2]
    assert client.evaluate("sdm", "isa", "example") == [["EXAMPLE0", "EXAMPLE1"]]


def test_an_imaginal_action_calls_the_clients_command_and_takes_the_chunk_it_names(client, tmp_path):
    # as the tutorial's bst-ppm task does: the action copies the imaginal chunk with a new slot
    # value (copy-chunk, mod-chunk) and answers the copy's name, which is in the buffer 0.2 s later
    source = tmp_path / "act.lisp"
    source.write_text("(clear-all)\n(define-model act\n  (chunk-type pair a b)\n  (define-chunks (go) (done))\n"
                      "  (add-dm (g isa chunk))\n  (goal-focus g)\n  (set-buffer-chunk 'imaginal '(a 1 b 2))\n"
                      "  (p go =imaginal> a 1 ?imaginal-action> state free ==> +imaginal-action> action \"double\" simple t)\n"
                      "  (p done =imaginal> a 2 ==> !stop!))\n")
    seen = []

    def double():
        chunk = client.evaluate("buffer-read", "imaginal")[0]
        copy = client.evaluate("copy-chunk", chunk)[0]
        client.evaluate("mod-chunk", copy, "a", 2)
        seen.append(client.evaluate("get-time")[0])
        return copy

    client.add_command("double", double)
    client.evaluate("load-act-r-model", str(source))
    client.evaluate("run", 5)
    assert seen == [50]
    # done, which wants a 2 in the imaginal buffer, fires then: 0.05 + :imaginal-delay 0.2 + 0.05,
    # as Lisp ACT-R 7.27 stops the same model (its !stop! at 0.300)
    assert client.evaluate("get-time")[0] == 300
