"""Vision benchmark: visual-location requests per second over a visicon of 1,000 and of 10,000
features, and the time to put that many features into the visicon.

Run from the repository root:  .venv/bin/python bench/vision.py [--features 1000 10000] [--seconds 2]
Each visicon holds text, oval and plain features on a grid (kinds and colors cycling), added
with add-visicon-features and shown by one proc-display, as a window of that many items would
be. A request is what a `+visual-location>` request makes the module do: search the visicon
with the request's constraints and draw among the newest matches from the model's generator.
Each kind of request is repeated for `--seconds` of wall-clock time; the figure is requests per
second of CPU time (time.process_time), which other load on the machine does not inflate.
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from compiler.build import load_model  # noqa: E402
from runtime.engine.model import Model  # noqa: E402
from runtime.engine.vision import Vision, spec_from  # noqa: E402

MODEL = ROOT / "tests" / "data" / "reference" / "vis_print.lisp"
KINDS = ("TEXT", "OVAL", "SQUARE")
COLORS = ("RED", "GREEN", "BLUE", "BLACK")

# name → the request's (op, slot, value) items, as a production would write them
REQUESTS = {
    "kind text": [("=", "KIND", "TEXT")],
    "screen-x lowest :attended nil": [("=", "SCREEN-X", "LOWEST"), ("=", ":ATTENDED", None)],
    "color red > screen-y 300 screen-x highest": [("=", "COLOR", "RED"), (">", "SCREEN-Y", 300),
                                                  ("=", "SCREEN-X", "HIGHEST")],
    ":nearest current kind oval": [("=", ":NEAREST", "CURRENT"), ("=", "KIND", "OVAL")],
    "value \"w18\" (one match)": [("=", "VALUE", ("str", "w18"))],
}


def _features(n: int) -> list[list]:
    out = []
    for i in range(n):
        kind = KINDS[i % len(KINDS)]
        slots = ["SCREEN-X", (i * 37) % 1000, "SCREEN-Y", (i * 11) % 700, "COLOR", COLORS[i % len(COLORS)],
                 "WIDTH", 20, "HEIGHT", 12]
        if kind == "TEXT":
            slots = ["ISA", ("list", ("VISUAL-LOCATION", "TEXT")), "VALUE", ("list", ("TEXT", ("str", f"w{i}"))),
                     *slots]
        elif kind == "OVAL":
            slots = ["ISA", ("list", ("VISUAL-LOCATION", "OVAL")), *slots]
        else:
            slots = ["KIND", kind, *slots]
        out.append(slots)
    return out


def _visicon(n: int) -> tuple[Model, Vision, float]:
    model = Model(load_model(MODEL))
    vision = model.find(Vision)
    assert vision is not None
    vision.delete_all_visicon_features()
    model.run(0.01)
    features = _features(n)
    start = time.process_time()
    vision.add_visicon_features(features)
    model.run(0.01)  # the proc-display that shows them
    elapsed = time.process_time() - start
    assert len(vision.visicon) == n
    # attention rests somewhere, so `current` means something
    vision.marker.xyz = (500, 350, vision.view_dist())
    return model, vision, elapsed


def _rate(vision: Vision, items: list, seconds: float) -> tuple[float, int]:
    spec = spec_from(items)
    count, cpu, wall_end = 0, 0.0, time.perf_counter() + seconds
    matches = 0
    while time.perf_counter() < wall_end:
        start = time.process_time()
        found = vision.find_locations(spec)
        if found:
            vision.rng.pick(found)
        cpu += time.process_time() - start
        matches = len(found)
        count += 1
    return count / cpu if cpu else float("inf"), matches


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--features", type=int, nargs="+", default=[1000, 10000])
    parser.add_argument("--seconds", type=float, default=2.0)
    args = parser.parse_args()
    print("vision benchmark: visual-location requests per CPU second")
    for n in args.features:
        _, vision, adding = _visicon(n)
        print(f"\n{n} features (added and shown in {adding * 1000:.0f} ms CPU)")
        for name, items in REQUESTS.items():
            rate, matches = _rate(vision, items, args.seconds)
            print(f"  {name:<45} {rate:10.0f} requests/s  ({matches} matching after the last filter)")


if __name__ == "__main__":
    main()
