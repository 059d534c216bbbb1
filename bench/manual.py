"""The manual module's speed: movements per second of CPU time.

    .venv/bin/python bench/manual.py [--keys N] [--repeat R]

1. A model typing N keys (N = 1000) with press-key, each on the virtual keyboard, its
   output-key counted by a monitor: every movement prepared (features re-used or not), started
   and finished, with the productions that request them.
2. A model moving the mouse's cursor N times between two places with Fitts's law, and
   clicking after each move.

Times are the CPU time of this process (time.process_time), the best of --repeat runs; the
model time each run covers is printed beside it.
"""
from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from compiler.build import load_model  # noqa: E402
from runtime.engine.devices import Devices  # noqa: E402
from runtime.engine.model import Model  # noqa: E402

TYPING = """(clear-all)
(define-model typing-bench
  (sgp :v nil)
  (chunk-type task left)
  (add-dm (g isa task left {n}))
  (goal-focus g)
  (install-device '("motor" "keyboard"))
  (p type-f =goal> left =n > left 0 ?manual> state free ==> !bind! =m (- =n 1) +manual> cmd press-key key "f"
     =goal> left =m)
  (p type-j =goal> left =n > left 0 ?manual> preparation free state busy ==> !bind! =m (- =n 1)
     +manual> cmd press-key key "j" =goal> left =m))
"""

POINTING = """(clear-all)
(define-model pointing-bench
  (sgp :v nil)
  (chunk-type place screen-x screen-y distance width height)
  (chunk-type task left state)
  (add-dm (a isa place screen-x 100 screen-y 80 distance 1080 width 40 height 20)
          (b isa place screen-x 600 screen-y 400 distance 1080 width 40 height 20)
          (g isa task left {n} state a))
  (goal-focus g)
  (install-device '("motor" "cursor" "mouse"))
  (p to-a =goal> state a left =n > left 0 ?manual> state free ==> +manual> cmd move-cursor loc a =goal> state click-a)
  (p to-b =goal> state b ?manual> state free ==> +manual> cmd move-cursor loc b =goal> state click-b)
  (p click-a =goal> state click-a ?manual> state free ==> +manual> cmd click-mouse =goal> state b)
  (p click-b =goal> state click-b left =n ?manual> state free ==> !bind! =m (- =n 1) +manual> cmd click-mouse
     =goal> state a left =m))
(start-hand-at-mouse)
"""


def run(source: str, signal: str) -> tuple[float, int, float]:
    """(CPU seconds, signals counted, model seconds) of one run of the model `source`."""
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "bench.lisp"
        path.write_text(source)
        tables = load_model(path)
    model = Model(tables)
    devices = model.find(Devices)
    assert devices is not None
    seen: list[object] = []
    devices.monitor(signal, lambda *params: seen.append(params))
    start = time.process_time()
    model.run(None)
    return time.process_time() - start, len(seen), model.time


def report(what: str, source: str, signal: str, repeat: int) -> None:
    best = min(run(source, signal) for _ in range(repeat))
    seconds, count, model_s = best
    print(f"  {what:<30} {count:6d} {signal:<12} in {seconds * 1000:8.1f} ms = {count / seconds:9,.0f}/s "
          f"({model_s:.1f} s of model time)")


def main() -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("--keys", type=int, default=1000)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    print(f"the manual module, best of {args.repeat} (CPU time)")
    report("press-key, alternating hands", TYPING.format(n=args.keys), "output-key", args.repeat)
    report("move-cursor + click-mouse", POINTING.format(n=args.keys // 2), "click-mouse", args.repeat)
    return 0


if __name__ == "__main__":
    sys.exit(main())
