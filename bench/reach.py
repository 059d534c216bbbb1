"""What Pepper's arms can take from a table and set down: a map an author lays a scene out by.

For the right arm (the left one is its mirror image), a small box (6 x 2 x 2 cm, 40 g)
standing at each point of a grid on a table top 0.63 m high, its near edge 0.25 m in front of
the robot, is planned (IK, collision checks, RRT-connect, toppra; nothing executed) to be
picked up and set down at a fixed place in front of the robot: once from where the robot
stands, once with the base free to turn and drive to a stance from which the arm reaches (for
the pick and again for the place, as the body does in a trial). Then, at a point the arm
reaches only once the base has moved, boxes and cylinders of growing height. Prints the grid
(o: the arm can from where the robot stands, b: only once the base moves, .: not even then).

    .venv/bin/python bench/reach.py
"""
from __future__ import annotations

import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from runtime.body.interface import ActionRequest, Body  # noqa: E402
from runtime.body.spec import ObjectSpec, SceneSpec, SurfaceSpec, Target  # noqa: E402

# The table's near edge at x 0.25: Pepper's own body stands closer than that.
TABLE = SurfaceSpec("table", center=(0.60, 0.0), size=(0.7, 1.4), height=0.63)
XS = (0.30, 0.40, 0.50, 0.60, 0.70, 0.80)
YS = (-0.60, -0.50, -0.40, -0.30, -0.20, -0.10, 0.0, 0.10, 0.20, 0.30, 0.40, 0.50, 0.60)
ARM = "right"
PLACE = (0.38, -0.20)
# Beyond the band the right arm reaches from where the robot stands: across to the robot's left.
MOVED = (0.40, 0.20)
HEIGHTS = (0.02, 0.06, 0.10, 0.12, 0.16, 0.20, 0.25)


def _scene(obj: ObjectSpec) -> SceneSpec:
    return SceneSpec(surfaces=(TABLE,), containers=(), objects=(obj,), main_surface="table", diner_yaw=3.14159265,
                     spacing={})


def _refusal(body: Body, obj: ObjectSpec, move: bool) -> str | None:
    target = Target(pose=(PLACE[0], PLACE[1], TABLE.height + obj.height / 2))
    return body.arm_check(ActionRequest("pick-place", obj.name, ARM, target), ARM, move)[0]


def _box(at: tuple[float, float], height: float = 0.02) -> ObjectSpec:
    return ObjectSpec("box", "box", (0.06, 0.02, height), 0.04, (0.6, 0.6, 0.6, 1.0), "table", at)


def _cylinder(at: tuple[float, float], height: float) -> ObjectSpec:
    return ObjectSpec("cylinder", "cylinder", (0.03, height), 0.05, (0.3, 0.6, 0.9, 1.0), "table", at)


def _grid() -> tuple[int, int]:
    """Prints the map; returns how many points the arm reaches standing, and with the base free."""
    body = Body(_scene(_box(PLACE)), mode="kinematic")
    standing = free = 0
    try:
        print("   y " + " ".join(f"{y:+.2f}" for y in YS))
        for x in XS:
            row = []
            for y in YS:
                body.put("box", "table", (x, y))
                if _refusal(body, _box((x, y)), move=False) is None:
                    mark, standing, free = "o", standing + 1, free + 1
                elif _refusal(body, _box((x, y)), move=True) is None:
                    mark, free = "b", free + 1
                else:
                    mark = "."
                row.append(f"  {mark}  ")
            print(f"x {x:.2f} " + " ".join(row))
    finally:
        body.close()
    return standing, free


def _heights(make) -> list[float]:
    fine = []
    for height in HEIGHTS:
        body = Body(_scene(make(MOVED, height)), mode="kinematic")
        try:
            if _refusal(body, make(MOVED, height), move=True) is None:
                fine.append(height)
        finally:
            body.close()
    return fine


def main() -> None:
    started = time.perf_counter()
    print(f"{ARM} arm: a 6 x 2 x 2 cm box picked at (x, y) on a 0.63 m table, set down at {PLACE}")
    standing, free = _grid()
    print(f"  points reached: {standing} of {len(XS) * len(YS)} from where the robot stands, "
          f"{free} with the base free")
    for shape, make in (("box 6 x 2 cm", _box), ("cylinder r 3 cm", _cylinder)):
        fine = _heights(make)
        print(f"  {shape} at {MOVED}, the base free: heights that work (m): "
              f"{', '.join(f'{h:.2f}' for h in fine) or 'none'}")
    print(f"left arm: the mirror image ({time.perf_counter() - started:.0f} s)")


if __name__ == "__main__":
    main()
