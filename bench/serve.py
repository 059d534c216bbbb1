"""Remote-interface benchmark: how fast a client drives `innerspeech serve` on the loopback.

Run from the repository root:  .venv/bin/python bench/serve.py
The server runs as its own process (`innerspeech serve --port 0`, its address files in a
temporary home), the client is the protocol client of the tests (tests/serve/remote_client.py),
one request at a time, each waiting for its reply. Figures:
* the round trip of `evaluate get-time` (median and 95th percentile);
* `new-word-sound` calls a second;
* whole runs a second of tests/data/reference/gather_words.lisp (reset, three word sounds,
  run 10 s of model time), without monitors, with an output-speech monitor (a callback per
  utterance) and with the model trace monitored too (a callback per trace line, 140 a run).
"""
from __future__ import annotations

import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "serve"))

from remote_client import Client  # noqa: E402

MODEL = ROOT / "tests" / "data" / "reference" / "gather_words.lisp"
ROUND_TRIPS = 3000
WORDS = 3000
RUNS = 200


def _start(home: Path) -> subprocess.Popen:
    env = dict(os.environ, HOME=str(home), PYTHONPATH=str(ROOT))
    server = subprocess.Popen([sys.executable, "-m", "runtime.cli", "serve", "--port", "0"], cwd=ROOT, env=env,
                              stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    port_file = home / "act-r-port-num.txt"
    deadline = time.monotonic() + 30
    while not port_file.exists():
        if server.poll() is not None or time.monotonic() > deadline:
            raise SystemExit(f"the server did not start: {server.stderr.read() if server.stderr else ''}")
        time.sleep(0.05)
    time.sleep(0.2)  # the port file is written just before the server listens
    return server


def _percentile(values: list[float], p: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, round(p * (len(ordered) - 1)))]


def _runs(client: Client, label: str) -> None:
    started = time.perf_counter()
    for _ in range(RUNS):
        client.evaluate("reset")
        for word, onset in (("bring", 0), ("it", 1), ("here", 2)):
            client.evaluate("new-word-sound", word, onset)
        client.evaluate("run", 10)
    elapsed = time.perf_counter() - started
    print(f"runs a second, {label}: {RUNS / elapsed:.1f} ({elapsed / RUNS * 1000:.2f} ms a run of 5 requests)")


def main() -> None:
    with tempfile.TemporaryDirectory() as home:
        server = _start(Path(home))
        try:
            client = Client("127.0.0.1", int((Path(home) / "act-r-port-num.txt").read_text()))
            client.evaluate("load-act-r-model", str(MODEL))
            client.evaluate("install-device", ["speech", "microphone"])
            for _ in range(200):  # warm up
                client.evaluate("get-time")
            trips = []
            for _ in range(ROUND_TRIPS):
                started = time.perf_counter()
                client.evaluate("get-time")
                trips.append((time.perf_counter() - started) * 1e6)
            print(f"evaluate get-time round trip: median {statistics.median(trips):.0f} us, "
                  f"p95 {_percentile(trips, 0.95):.0f} us ({ROUND_TRIPS} calls)")
            started = time.perf_counter()
            for i in range(WORDS):
                client.evaluate("new-word-sound", "word", 100 + i)
            elapsed = time.perf_counter() - started
            print(f"new-word-sound calls a second: {WORDS / elapsed:.0f}")
            _runs(client, "no monitors")
            client.add_command("heard", lambda model, text: True)
            client.call("monitor", "output-speech", "heard")
            _runs(client, "output-speech monitored")
            client.add_command("line", lambda text: True)
            client.call("monitor", "model-trace", "line")
            _runs(client, "output-speech and model-trace monitored")
            client.close()
        finally:
            server.terminate()
            server.wait(10)


if __name__ == "__main__":
    main()
