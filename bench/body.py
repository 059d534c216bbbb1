"""Body benchmark: toppra planning time per segment and per pick-and-place, whole planning
time, the real-time factor of kinematic and dynamic execution, and the moves of the base.

Run from the repository root:  .venv/bin/python bench/body.py
(`--base`: only the part with the base moving, the worst case of the planning time.)
The scene is the table-setting test scene (tests/body/table_scene.py): its six objects are
put in the basket one at a time, and the robot (right arm) places each at its etiquette
place, so the later ones are planned around the earlier ones. The real-time factor is
simulated seconds over execution seconds (planning excluded), by the wall clock and by the
process's CPU time, which other load on the machine does not inflate. The table is then
set once more with the right arm out of order: the left arm does not reach the basket at
the robot's right, so the base turns and drives for each pick and each place; each move's
collision check and toppra time are measured, and the planning time of those actions.
"""
from __future__ import annotations

import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests" / "body"))

from runtime.body.interface import ActionRequest, Body  # noqa: E402
from table_scene import ETIQUETTE, PICK_SLOT, UTENSILS, waiting_scene  # noqa: E402

ROUNDS = 3
CONFIGURATIONS = (("kinematic", "reduced"), ("dynamic", "reduced"), ("dynamic", "full"))


def _set_table(mode: str, model: str, state: str = "ok", arm: str = "right") -> list:
    """(record, stats, planning CPU ms) of each placement while setting the whole table once."""
    body = Body(waiting_scene(), mode=mode, model=model, state=state)
    try:
        results = []
        for utensil in UTENSILS:
            body.put(utensil, "basket", PICK_SLOT)
            cpu = time.process_time()
            record = body.execute(ActionRequest("pick-place", utensil, arm, ETIQUETTE[utensil]))
            stats = body.last_stats if record.planned else None
            cpu = time.process_time() - cpu - (stats.execution_cpu_s if stats else 0.0)
            results.append((record, stats, cpu * 1000.0))
        return results
    finally:
        body.close()


def main() -> None:
    print(f"body benchmark: the table set {ROUNDS} times ({len(UTENSILS)} pick-and-place "
          "actions each), right arm")
    toppra_segment, toppra_action, planning, planning_cpu, replanned = [], [], [], [], []
    for mode, model in CONFIGURATIONS:
        simulated = wall = cpu = 0.0
        errors, failures = [], []
        for _ in range(ROUNDS):
            for record, stats, cpu_ms in _set_table(mode, model):
                if stats is not None:
                    simulated += stats.simulated_s
                    wall += stats.execution_wall_s
                    cpu += stats.execution_cpu_s
                if not record.executed:
                    failures.append(f"{record.object}: {record.reason}")
                    continue
                errors.append(record.placement_error_m)
                if model == "reduced":
                    toppra_segment.extend(stats.toppra_ms)
                    toppra_action.append(sum(stats.toppra_ms))
                    planning.append(record.planning_ms)
                    planning_cpu.append(cpu_ms)
                    replanned.extend(stats.replanned)
        done = len(errors)
        print(f"{mode:9s} {model:7s}  real-time factor {simulated / wall:6.1f} wall, "
              f"{simulated / cpu:6.1f} CPU  ({simulated:.1f} s simulated)  "
              f"executed {done}/{done + len(failures)}, placement error median "
              f"{statistics.median(errors) * 1000:.2f} mm, max {max(errors) * 1000:.2f} mm")
        for failure in sorted(set(failures)):
            print(f"    not executed: {failure}")
    p95 = statistics.quantiles(toppra_segment, n=20)[-1]
    print(f"toppra per segment        median {statistics.median(toppra_segment):6.2f} ms  "
          f"95th percentile {p95:6.2f} ms  max {max(toppra_segment):6.2f} ms  "
          f"({len(toppra_segment)} segments)")
    print(f"toppra per pick-and-place median {statistics.median(toppra_action):6.2f} ms")
    print("planning per pick-and-place (IK, collision checks, RRT-connect, toppra) median "
          f"{statistics.median(planning):.0f} ms wall, {statistics.median(planning_cpu):.0f} ms CPU; "
          "segments re-planned by RRT-connect: "
          f"{len(replanned)} of {len(toppra_segment)}"
          + (f" ({', '.join(sorted(set(replanned)))})" if replanned else ""))

    _base()


def _base() -> None:
    checks: list[float] = []
    toppra: list[float] = []
    planning: list[float] = []
    planning_cpu: list[float] = []
    moved: list[float] = []
    failures = []
    for record, stats, cpu_ms in _set_table("kinematic", "reduced", "right-ko", "left"):
        if not record.executed:
            failures.append(f"{record.object}: {record.reason}")
            continue
        planning.append(record.planning_ms)
        planning_cpu.append(cpu_ms)
        checks.extend(stats.base_check_ms)
        toppra.extend(stats.base_toppra_ms)
        moved.extend(m["duration_s"] for m in record.base_moves)
    print(f"left arm, right arm out of order: executed {len(planning)}/{len(UTENSILS)}, "
          f"{len(toppra)} moves of the base, {statistics.median(moved):.2f} s each (median)")
    for failure in failures:
        print(f"    not executed: {failure}")
    for what, values in (("collision check", checks), ("toppra", toppra),
                         ("check + toppra", [a + b for a, b in zip(checks, toppra)])):
        print(f"base move {what:16s} median {statistics.median(values):6.2f} ms  "
              f"95th percentile {statistics.quantiles(values, n=20)[-1]:6.2f} ms")
    print(f"planning per pick-and-place with the base moving median {statistics.median(planning):.0f} ms wall "
          f"({statistics.median(planning_cpu):.0f} ms CPU), max {max(planning):.0f} ms wall "
          f"({max(planning_cpu):.0f} ms CPU)")


if __name__ == "__main__":
    if "--base" in sys.argv[1:]:
        _base()
    else:
        main()
