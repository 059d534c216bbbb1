"""Time one sweep on a local Ray of 1 and of 2 workers: wall-clock seconds of each (the whole
command, Ray's start included, and the trials alone), the speed-up, and a check that both
wrote the same results and the same summary. On a machine shared with other work, the
speed-up two plain CPU-bound processes get, before and after, says how much was there to gain.

    .venv/bin/python bench/sweep.py [--seeds N]

The sweep: the table-setting domain's second protocol (12 trials, both blocks), activation
noise on (:ans 0.3) and three latency factors, 3 seeds by default: 3 x 3 x 24 = 216 trials.
"""
from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DOMAIN = ROOT / "domains" / "table_setting"
PROTOCOL = DOMAIN / "protocols" / "more_trials.actr"


def sweep(out: Path, workers: int, seeds: int) -> tuple[float, float, int]:
    """(wall seconds of the command, seconds of the trials alone, trials run)."""
    command = [sys.executable, "-m", "runtime.cli", "sweep", str(DOMAIN), "--trials", str(PROTOCOL),
               "--grid", ":ans=0.3", "--grid", ":lf=0.04,0.05,0.06", "--seeds", str(seeds),
               "--workers", str(workers), "--out", str(out)]
    started = time.perf_counter()
    done = subprocess.run(command, cwd=ROOT, capture_output=True, text=True)
    wall = time.perf_counter() - started
    if done.returncode != 0:
        sys.exit(f"the sweep on {workers} worker(s) failed:\n{done.stderr}")
    ran = re.search(r"ran (\d+) trials in ([\d.]+) s", done.stderr)
    if ran is None:
        sys.exit(f"the sweep on {workers} worker(s) did not say what it ran:\n{done.stderr}")
    return wall, float(ran.group(2)), int(ran.group(1))


_SPIN = "x = 0\nfor i in range(20_000_000):\n    x += i\n"


def machine_speed_up() -> float:
    """What two plain CPU-bound processes gain over one on this machine just now: the most the
    sweep can gain with the other work that is running."""
    def timed(n: int) -> float:
        started = time.perf_counter()
        spinning = [subprocess.Popen([sys.executable, "-c", _SPIN]) for _ in range(n)]
        for process in spinning:
            process.wait()
        return time.perf_counter() - started
    return 2 * timed(1) / timed(2)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=3, help="seeds per setting (default 3: 216 trials)")
    args = parser.parse_args()
    print(f"load average before: {os.getloadavg()[0]:.2f} on {os.cpu_count()} CPUs; two CPU-bound processes "
          f"run {machine_speed_up():.2f} times as fast as one")
    with tempfile.TemporaryDirectory() as tmp:
        runs = {}
        for workers in (1, 2):
            out = Path(tmp) / f"workers-{workers}"
            runs[workers] = sweep(out, workers, args.seeds)
            wall, trials_s, n = runs[workers]
            print(f"{workers} worker{'s' if workers > 1 else ' '}: {n} trials, {wall:6.1f} s wall "
                  f"({trials_s:6.1f} s running trials, {n / trials_s:.2f} trials/s)")
        one, two = (Path(tmp) / f"workers-{w}" for w in (1, 2))
        same_results = sorted((one / "results.jsonl").read_text().splitlines()) == \
            sorted((two / "results.jsonl").read_text().splitlines())
        same_summary = (one / "summary.json").read_bytes() == (two / "summary.json").read_bytes()
    print(f"speed-up on 2 workers: {runs[1][0] / runs[2][0]:.2f} (whole command), "
          f"{runs[1][1] / runs[2][1]:.2f} (trials)")
    print(f"same results: {same_results}; same summary: {same_summary}")
    print(f"load average after: {os.getloadavg()[0]:.2f}; two CPU-bound processes run {machine_speed_up():.2f} "
          f"times as fast as one")
    if not (same_results and same_summary):
        sys.exit("the two sweeps disagree")


if __name__ == "__main__":
    main()
