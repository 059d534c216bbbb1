"""Camera-to-visicon benchmark: how long the robot's look takes at the start of a trial.

Run from the repository root:  .venv/bin/python bench/camera.py [--looks 10]
For each context of tests/data/domains/bar_counter_vision (its scene laid out in a fresh body,
the model that looks built on it), the robot looks `--looks` times: Pepper's head turns to each
surface and container, PyBullet renders each picture with its segmentation mask and depth
buffer (the tiny renderer, 320 × 240), the sightings become add-visicon-features calls, and
the features of the look before are deleted. The figure is wall-clock time per look (one look
per trial), split into the survey (pictures and their reading) and the visicon's part, and the
survey's CPU time (which the load of a shared machine moves less than wall-clock time).
"""
from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from compiler.build import load_model  # noqa: E402
from runtime.scene_from_domain import scene_spec  # noqa: E402
from runtime.trial import TrialRunner, body_table  # noqa: E402

DOMAIN = ROOT / "tests" / "data" / "domains" / "bar_counter_vision"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--looks", type=int, default=10)
    args = parser.parse_args()
    tables = load_model(DOMAIN)
    runner = TrialRunner(tables, scene_spec(tables["DOMAIN"]))
    looks, surveys, cpu, features = [], [], [], []
    views = 0
    for name, context in sorted(runner.domain["contexts"].items()):
        body = runner.new_body()
        try:
            runner.lay_out(body, body_table(context))
            eyes = runner.mind(True, body, context).eyes
            assert eyes is not None
            views = len(eyes.camera.world_views())
            for _ in range(args.looks):
                start, start_cpu = time.perf_counter(), time.process_time()
                eyes.camera.survey()
                surveys.append(time.perf_counter() - start)
                cpu.append(time.process_time() - start_cpu)
                seen = eyes.look()
                looks.append(eyes.looks_s[-1])
                features.append(len(seen))
        finally:
            body.close()
    median = statistics.median
    print(f"camera to visicon ({len(looks)} looks, {views} views each, {median(features):.0f} objects seen): "
          f"{1000 * median(looks):.1f} ms per look (median; mean {1000 * statistics.mean(looks):.1f} ms), "
          f"of which the survey {1000 * median(surveys):.1f} ms and the visicon "
          f"{1000 * max(0.0, median(looks) - median(surveys)):.2f} ms; CPU time of a survey "
          f"{1000 * median(cpu):.1f} ms (median)")


if __name__ == "__main__":
    main()
