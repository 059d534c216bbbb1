"""Scale: how fast large models compile and start, and how much memory each chunk takes.

    .venv/bin/python bench/scale.py [--sizes 0.1,1,5] [--chunks 1000,10000,110000] [--no-peer]

The models are bench/engine.py's count model with F count facts and D distractor chunks of
another type (three slots each), about 61 bytes of ACT-R source per chunk.

1. Compile speed: source bytes → cached tables, with an empty cache (best of two), for models
   of about 0.1, 1 and 5 MB.
2. Warm start: `innerspeech run MODEL` in a fresh process with the cache filled (best of
   three, wall time), against the same for a ten-chunk model.
3. Memory per chunk: the growth of a fresh process's resident memory from loading the
   tables and building the model, divided by the chunks in declarative memory.
4. The peer: pyactr (when installed) adding the same chunks to its declarative memory —
   its time and memory per chunk, in a fresh process too.
Times are wall-clock (time.perf_counter); the machine's other load counts.
"""
from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "bench"))

from engine import count_model_text  # noqa: E402  (bench/engine.py: the same model)

BYTES_PER_CHUNK = 61  # of the distractors below, for choosing a size


def split(chunks: int) -> tuple[int, int]:
    """Facts and distractors for a model of `chunks` chunks, as the issue's 10,000 + 100,000."""
    facts = max(10, chunks // 11)
    return facts, max(0, chunks - facts - 1)


def write_model(directory: Path, chunks: int) -> Path:
    path = directory / f"count-{chunks}.lisp"
    path.write_text(count_model_text(*split(chunks)), encoding="utf-8")
    return path


def _child(code: str, env: dict[str, str], *args: str) -> dict:
    """Run `code` in a fresh interpreter; it prints one JSON object."""
    done = subprocess.run([sys.executable, "-c", code, *args], cwd=ROOT, env=env, capture_output=True, text=True,
                          check=True)
    return json.loads(done.stdout.strip().splitlines()[-1])


# The children print one JSON line; RSS is the process's resident memory in bytes.
_RSS = "int(open(f'/proc/{os.getpid()}/statm').read().split()[1]) * os.sysconf('SC_PAGE_SIZE')"

_OURS = """
import gc, json, os, sys, time
from compiler.build import load_model
from runtime.engine.model import Model
gc.collect(); before = RSS
t = time.perf_counter(); tables = load_model(sys.argv[1]); load_s = time.perf_counter() - t
t = time.perf_counter(); model = Model(tables); build_s = time.perf_counter() - t
gc.collect(); after = RSS
n = len(model.declarative.chunks)
print(json.dumps({"chunks": n, "load_s": load_s, "build_s": build_s, "bytes_per_chunk": (after - before) / n}))
""".replace("RSS", _RSS)

_PYACTR = """
import gc, json, os, sys, time, warnings
warnings.simplefilter("ignore")
import pyactr as actr
facts, distractors = int(sys.argv[1]), int(sys.argv[2])
gc.collect(); before = RSS
t = time.perf_counter()
model = actr.ACTRModel(subsymbolic=False)
actr.chunktype("countOrder", "first, second")
actr.chunktype("distractor", "first, second, kind")
for i in range(1, facts + 1):
    model.decmem.add(actr.makechunk(nameofchunk=f"c{i}", typename="countOrder", first=i, second=i + 1))
for i in range(1, distractors + 1):
    model.decmem.add(actr.makechunk(nameofchunk=f"d{i}", typename="distractor", first=i + 100000,
                                    second=i + 100001, kind="noise"))
elapsed = time.perf_counter() - t
gc.collect(); after = RSS
n = facts + distractors
print(json.dumps({"chunks": n, "load_s": elapsed, "bytes_per_chunk": (after - before) / n}))
""".replace("RSS", _RSS)


def compile_speed(directory: Path, megabytes: float, env: dict[str, str]) -> tuple[int, float]:
    from compiler.build import load_model

    chunks = int(megabytes * 1e6 / BYTES_PER_CHUNK)
    path = write_model(directory, chunks)
    cache = Path(env["INNERSPEECH_CACHE"])
    best = float("inf")
    for _ in range(2):
        shutil.rmtree(cache, ignore_errors=True)
        start = time.perf_counter()
        load_model(path)
        best = min(best, time.perf_counter() - start)
    return path.stat().st_size, best


def warm_start(path: Path, env: dict[str, str]) -> float:
    command = [sys.executable, "-m", "runtime.cli", "run", str(path), "--time", "1"]
    subprocess.run(command, cwd=ROOT, env=env, capture_output=True, check=True)  # fills the cache
    best = float("inf")
    for _ in range(3):
        start = time.perf_counter()
        subprocess.run(command, cwd=ROOT, env=env, capture_output=True, check=True)
        best = min(best, time.perf_counter() - start)
    return best


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="0.1,1,5", help="model sizes in MB for the compile speed")
    parser.add_argument("--chunks", default="1000,10000,110000", help="chunk counts for start and memory")
    parser.add_argument("--no-peer", action="store_true", help="leave pyactr out")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        directory = Path(tmp)
        env = {**os.environ, "INNERSPEECH_CACHE": str(directory / "cache")}
        os.environ["INNERSPEECH_CACHE"] = env["INNERSPEECH_CACHE"]
        print("compile speed (source bytes → cached tables, empty cache, best of 2)")
        for size in (float(s) for s in args.sizes.split(",")):
            nbytes, seconds = compile_speed(directory, size, env)
            print(f"  {nbytes / 1e6:5.2f} MB in {seconds:6.2f} s = {nbytes / 1e3 / seconds:7.0f} KB/s")

        tiny = write_model(directory, 10)
        tiny_s = warm_start(tiny, env)
        print(f"warm start (`innerspeech run`, cache filled, best of 3); tiny model: {tiny_s:.2f} s")
        print("memory per chunk (a fresh process's resident memory after loading and building)")
        for chunks in (int(c) for c in args.chunks.split(",")):
            path = write_model(directory, chunks)
            start_s = warm_start(path, env)
            ours = _child(_OURS, env, str(path))
            print(f"  {ours['chunks']:7,} chunks: start {start_s:5.2f} s ({start_s - tiny_s:+.2f} s over the tiny "
                  f"model; load {ours['load_s']:.2f} s, build {ours['build_s']:.2f} s), "
                  f"{ours['bytes_per_chunk']:6.0f} B per chunk")
            if args.no_peer:
                continue
            facts, distractors = split(chunks)
            try:
                peer = _child(_PYACTR, env, str(facts), str(distractors))
            except subprocess.CalledProcessError as error:
                print(f"  {'':7}         pyactr: did not load ({error.stderr.strip().splitlines()[-1]})")
                continue
            print(f"  {'':7}         pyactr: {peer['load_s']:6.2f} s to add them, "
                  f"{peer['bytes_per_chunk']:6.0f} B per chunk")


if __name__ == "__main__":
    main()
