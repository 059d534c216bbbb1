"""Engine speed: production firings per second, and the cost of a cycle as memory grows.

    .venv/bin/python bench/engine.py [--count N] [--repeat R]

1. The tutorial's count model counting 1 → N (N = 1000) with N count-order chunks in memory,
   written as ACT-R source here and compiled, run by this engine; the identical model run by
   pyactr and by python_actr (PyPI `actr`) when they are installed.
2. The same run by this engine with noise on: activation noise (:ans 0.2) on every retrieval
   and utility noise (:egs 0.3) on every conflict resolution, seeded (:seed (1 0)).
3. The same run by this engine with production compilation on (:ul t :epl t): every firing
   offered to the compiler (the count model's increment, with its `- end` test, is not valid
   for compilation, so this is the cost of looking); and tests/data/reference/compile_count.lisp
   run for 200 s of model time, where pairs are composed and the new productions compete.
4. The cost of one cycle (firing + retrieval) with 1,000 and with 100,000 distractor chunks of
   the same chunk-type added to declarative memory.

Times are the CPU time of this process (time.process_time), so other load on the machine
does not count; the best of --repeat runs is kept for this engine.
"""
from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from compiler.build import load_model  # noqa: E402
from runtime.engine.model import Model  # noqa: E402


NOISE = ":ans 0.2 :egs 0.3 :rt -10 :seed (1 0)"
COMPILATION = ":ul t :epl t"


def count_model_text(n: int, distractors: int = 0, noise: str = "") -> str:
    """The count model with n count-order facts, and `distractors` chunks of another type;
    `noise` adds sgp settings (NOISE: activation and utility noise, seeded)."""
    facts = "\n".join(f" (c{i} isa count-order first {i} second {i + 1})" for i in range(1, n + 1))
    others = "".join(f"\n (d{i} isa distractor first {i + 100000} second {i + 100001} kind noise)"
                     for i in range(1, distractors + 1))
    return f"""(clear-all)
(define-model count-bench
(sgp :esc t :lf .05 :v nil {noise})
(chunk-type count-order first second)
(chunk-type count-from start end count)
(chunk-type distractor first second kind)
(add-dm
{facts}{others}
 (first-goal isa count-from start 1 end {n}))
(goal-focus first-goal)
(p start
   =goal> isa count-from start =num1 count nil
==>
   =goal> count =num1
   +retrieval> isa count-order first =num1)
(p increment
   =goal> isa count-from count =num1 - end =num1
   =retrieval> isa count-order first =num1 second =num2
==>
   =goal> count =num2
   +retrieval> isa count-order first =num2)
(p stop
   =goal> isa count-from count =num end =num
   =retrieval> isa count-order first =num
==>
   -goal>))
"""


def with_distractors(tables: dict, n: int) -> dict:
    chunks = tuple({"name": f"DISTRACTOR{i}", "type": "COUNT-ORDER", "slots": (("FIRST", -i), ("SECOND", -i - 1)),
                    "loc": None} for i in range(1, n + 1))
    return {**tables, "COMMANDS": tuple(tables["COMMANDS"]) + (("add-dm", chunks, None),)}


def best_of(repeat: int, fn) -> float:
    return min(fn() for _ in range(repeat))


def bench_this(tables: dict, repeat: int, seconds: float | None = None) -> tuple[float, int]:
    model = Model(tables, modules=[])
    firings = 0

    def once() -> float:
        nonlocal firings
        model.reset()
        start = time.process_time()
        model.run(seconds)
        elapsed = time.process_time() - start
        firings = model.procedural.firings
        return elapsed

    return best_of(repeat, once), firings


def bench_pyactr(n: int) -> tuple[float, int] | str:
    try:
        import pyactr as actr
    except ImportError:
        return "pyactr is not installed (.venv/bin/pip install pyactr)"
    import warnings

    import simpy

    warnings.simplefilter("ignore")
    # symbolic, like the tutorial's model with activation 0: every retrieval takes 50 ms
    model = actr.ACTRModel(subsymbolic=False)
    actr.chunktype("countOrder", "first, second")
    actr.chunktype("countFrom", "start, end, count")
    for i in range(1, n + 1):
        model.decmem.add(actr.makechunk(nameofchunk=f"c{i}", typename="countOrder", first=i, second=i + 1))
    model.goal.add(actr.makechunk(nameofchunk="first-goal", typename="countFrom", start=1, end=n))
    model.productionstring(name="start", string="""
        =g> isa countFrom start =x count None
        ==>
        =g> isa countFrom count =x
        +retrieval> isa countOrder first =x""")
    model.productionstring(name="increment", string="""
        =g> isa countFrom count =x end ~=x
        =retrieval> isa countOrder first =x second =y
        ==>
        =g> isa countFrom count =y
        +retrieval> isa countOrder first =y""")
    model.productionstring(name="stop", string="""
        =g> isa countFrom count =x end =x
        =retrieval> isa countOrder first =x
        ==>
        ~g>""")
    sim = model.simulation(realtime=False, trace=False, gui=False)
    start = time.process_time()
    fired = 0
    while True:
        try:
            sim.step()
        except simpy.core.EmptySchedule:
            break
        if sim.current_event.action.startswith("RULE FIRED"):
            fired += 1
    return time.process_time() - start, fired


def bench_python_actr(n: int) -> tuple[float, int] | str:
    try:
        import python_actr
    except ImportError:
        return "python_actr is not installed (.venv/bin/pip install actr)"
    from python_actr_count import make_counter

    counter = make_counter(python_actr, n)
    start = time.process_time()
    counter.run()
    return time.process_time() - start, counter.fired


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--count", type=int, default=1000)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    n = args.count
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "count_bench.lisp"
        path.write_text(count_model_text(n))
        tables = load_model(path)
        noisy_path = Path(tmp) / "count_bench_noise.lisp"
        noisy_path.write_text(count_model_text(n, noise=NOISE))
        noisy = load_model(noisy_path)
        compiling_path = Path(tmp) / "count_bench_epl.lisp"
        compiling_path.write_text(count_model_text(n, noise=COMPILATION))
        compiling = load_model(compiling_path)

    print(f"count 1 -> {n}, {n} count-order chunks in memory (best of {args.repeat})")
    elapsed, fired = bench_this(tables, args.repeat)
    print(f"  this engine   {fired:6d} firings in {elapsed * 1000:8.1f} ms = {fired / elapsed:10,.0f} firings/s")
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    for label, result in (("pyactr", bench_pyactr(n)), ("python_actr", bench_python_actr(n))):
        if isinstance(result, str):
            print(f"  {label:13} missing: {result}")
        else:
            t, f = result
            print(f"  {label:13} {f:6d} firings in {t * 1000:8.1f} ms = {f / t:10,.0f} firings/s")

    elapsed, fired = bench_this(noisy, args.repeat)
    print(f"  with noise ({NOISE})")
    print(f"  this engine   {fired:6d} firings in {elapsed * 1000:8.1f} ms = {fired / elapsed:10,.0f} firings/s")

    elapsed, fired = bench_this(compiling, args.repeat)
    print(f"  with production compilation ({COMPILATION})")
    print(f"  this engine   {fired:6d} firings in {elapsed * 1000:8.1f} ms = {fired / elapsed:10,.0f} firings/s")

    composing = load_model(Path(__file__).resolve().parents[1] / "tests" / "data" / "reference" / "compile_count.lisp")
    elapsed, fired = bench_this(composing, args.repeat, seconds=200)
    print("  compile_count.lisp, 200 s of model time")
    print(f"  this engine   {fired:6d} firings in {elapsed * 1000:8.1f} ms = {fired / elapsed:10,.0f} firings/s")

    print("cost per cycle (one firing + one retrieval) with distractor chunks of the same type")
    costs = {}
    for extra in (1_000, 100_000):
        t, f = bench_this(with_distractors(tables, extra), args.repeat)
        costs[extra] = t / f
        print(f"  {extra:7,d} distractors: {costs[extra] * 1e6:7.2f} µs per cycle")
    print(f"  ratio 100,000 / 1,000: {costs[100_000] / costs[1_000]:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
