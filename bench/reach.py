"""What Pepper's arms can take from a table and set down: a map an author lays a scene out by.

For each arm, a small box (6 x 2 x 2 cm, 40 g) standing at each point of a grid on a table top
0.63 m high, its near edge 0.25 m in front of the robot, is planned (IK, collision checks, RRT-connect, toppra; nothing executed) to be
picked up and set down at a fixed place in front of the robot; then, at the best point, boxes
and cylinders of growing height. Prints the grid (o: the arm can, .: it cannot) and the sizes.

    .venv/bin/python bench/reach.py
"""
from __future__ import annotations

import time

from runtime.body.interface import ActionRequest, Body
from runtime.body.spec import ObjectSpec, SceneSpec, SurfaceSpec, Target

# The table's near edge at x 0.25: Pepper's own body stands closer than that.
TABLE = SurfaceSpec("table", center=(0.55, 0.0), size=(0.6, 1.2), height=0.63)
XS = (0.25, 0.30, 0.35, 0.40, 0.45, 0.50, 0.55, 0.60)
YS = (-0.50, -0.40, -0.30, -0.20, -0.10, 0.0, 0.10, 0.20, 0.30, 0.40, 0.50)
PLACE = {"right": (0.38, -0.20), "left": (0.38, 0.20)}
BEST = {"right": (0.38, -0.30), "left": (0.38, 0.30)}
HEIGHTS = (0.02, 0.04, 0.06, 0.08, 0.10, 0.12)


def _scene(obj: ObjectSpec) -> SceneSpec:
    return SceneSpec(surfaces=(TABLE,), containers=(), objects=(obj,), main_surface="table", diner_yaw=3.14159265,
                     spacing={})


def _can(obj: ObjectSpec, arm: str) -> str | None:
    body = Body(_scene(obj), mode="kinematic")
    try:
        x, y = PLACE[arm]
        target = Target(pose=(x, y, TABLE.height + obj.height / 2))
        return body.arm_refusal(ActionRequest("pick-place", obj.name, arm, target), arm)
    finally:
        body.close()


def _box(at: tuple[float, float], height: float = 0.02) -> ObjectSpec:
    return ObjectSpec("box", "box", (0.06, 0.02, height), 0.04, (0.6, 0.6, 0.6, 1.0), "table", at)


def _cylinder(at: tuple[float, float], height: float) -> ObjectSpec:
    return ObjectSpec("cylinder", "cylinder", (0.028, height), 0.05, (0.3, 0.6, 0.9, 1.0), "table", at)


def main() -> None:
    started = time.perf_counter()
    for arm in ("right", "left"):
        print(f"{arm} arm: a 6 x 2 x 2 cm box picked at (x, y) on a 0.63 m table, set down at {PLACE[arm]}")
        print("   y " + " ".join(f"{y:+.2f}" for y in YS))
        for x in XS:
            row = ["  o  " if _can(_box((x, y)), arm) is None else "  .  " for y in YS]
            print(f"x {x:.2f} " + " ".join(row))
        for shape, make in (("box 6 x 2 cm", _box), ("cylinder r 2.8 cm", _cylinder)):
            fine = [h for h in HEIGHTS if _can(make(BEST[arm], h), arm) is None]
            print(f"  {shape} at {BEST[arm]}: heights that work (m): {', '.join(f'{h:.2f}' for h in fine) or 'none'}")
    print(f"({time.perf_counter() - started:.0f} s)")


if __name__ == "__main__":
    main()
