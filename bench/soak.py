"""Soak: random commands built from a domain's vocabulary, and words outside it, run as trials.

Run from the repository root:  .venv/bin/python bench/soak.py domains/table_setting [DOMAIN...] [--n 200] [--seed 1]

Each command is drawn at random: a sentence of the domain's own shape (verb, object, position,
anchor, with stop-words and answers thrown in) or a bag of its words in any order, with
unknown words, numbers, punctuation and non-ASCII mixed in, of any length — the empty command
and absurd ones (a hundred words) included. Each runs through runtime.trial.TrialRunner in a
random context (one of the domain's, or a random robot state and a random part of the table
laid out), with inner speech on or off, and random replies for the robot's questions.

Counted, per domain:
  crashes      an exception out of the trial runner, or a trial interrupted by a fault
  hangs        a trial over WALL_LIMIT_S of wall time, or one whose model ran to the trial's
               TIME_LIMIT_S
  impossible   a body state after the trial that cannot be: a non-finite pose or joint, an
               object below the floor or sunk into a table, a joint outside its limits
and the trials per second. Exit status 1 when any of them is not 0.
"""
from __future__ import annotations

import argparse
import random
import string
import sys
import time
import traceback
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import pybullet as p  # noqa: E402

from compiler.build import load_model  # noqa: E402
from runtime.body.robot import STATES  # noqa: E402
from runtime.engine.scheduler import TIME_LIMIT  # noqa: E402
from runtime.scene_from_domain import scene_spec  # noqa: E402
from runtime.trial import TIME_LIMIT_S, TrialRunner, TrialSpec  # noqa: E402

WALL_LIMIT_S = 60.0
# An object's lowest point this far below a table top, over the table, has sunk into it (m).
SINK_M = 0.01
JOINT_SLACK = 1e-3  # rad
OUTSIDE = ("banana", "quickly", "spaceship", "the", "xyzzy", "42", "3.5", "!!", "?", "-", "'s", "café", "naïve",
           "über", "日本", "emoji🙂", "DROP TABLE", "(", ")", ";", '"', "nil", "t", "=goal>", "a" * 300)


@dataclass
class Stats:
    domain: str
    trials: int = 0
    crashes: list[tuple[str, str]] = field(default_factory=list)  # (command, what)
    hangs: list[tuple[str, str]] = field(default_factory=list)
    impossible: list[tuple[str, str]] = field(default_factory=list)
    seconds: float = 0.0
    successes: int = 0

    @property
    def rate(self) -> float:
        return self.trials / self.seconds if self.seconds else 0.0

    def line(self) -> str:
        return (f"{self.domain}: {self.trials} trials, {len(self.crashes)} crashes, {len(self.hangs)} hangs, "
                f"{len(self.impossible)} impossible states, {self.successes} judged successful, "
                f"{self.seconds:.1f} s, {self.rate:.2f} trials/s")


class Commands:
    """Random commands and replies from one domain's vocabulary."""

    def __init__(self, domain: dict[str, Any], rng: random.Random) -> None:
        self.rng = rng
        words: dict[str, list[str]] = {}
        for word, entry in domain["vocabulary"].items():
            words.setdefault(entry["pos"], []).append(word.lower())
        self.verbs = words.get("VERB", ["take"])
        self.nouns = words.get("NOUN", ["thing"])
        self.positions = words.get("POSITION", ["on"])
        self.answers = words.get("ANSWER", ["yes"])
        self.stop = [w.lower() for w in domain["stop_words"]] or ["the"]

    def word(self) -> str:
        rng = self.rng
        kind = rng.random()
        if kind < 0.2:
            return rng.choice(self.verbs)
        if kind < 0.45:
            return rng.choice(self.nouns)
        if kind < 0.6:
            return rng.choice(self.positions)
        if kind < 0.75:
            return rng.choice(self.stop)
        if kind < 0.8:
            return rng.choice(self.answers)
        if kind < 0.9:
            return rng.choice(OUTSIDE)
        return "".join(rng.choice(string.ascii_letters) for _ in range(rng.randint(1, 12)))

    def sentence(self) -> str:
        """The domain's own shape, words sometimes swapped for others."""
        rng = self.rng
        parts = [rng.choice(["", "please", "could you", "can you please"]), rng.choice(self.verbs),
                 rng.choice(["", "the", "me the", "a"]), rng.choice(self.nouns)]
        if rng.random() < 0.6:
            parts += [rng.choice(["", "it", "and place it", "and put it"]), rng.choice(["", "at the", "on the"]),
                      rng.choice(self.positions), rng.choice(["", "of", "of the", "the"]), rng.choice(self.nouns)]
        words = [w for part in parts for w in part.split()]
        for _ in range(rng.randint(0, 2)):
            if words:
                words[rng.randrange(len(words))] = self.word()
        return " ".join(words)

    def command(self) -> str:
        rng = self.rng
        kind = rng.random()
        if kind < 0.03:
            return rng.choice(["", " ", "\t", "...", "?"])
        if kind < 0.06:
            return " ".join(self.word() for _ in range(rng.randint(40, 100)))  # absurd
        if kind < 0.5:
            return self.sentence()
        words = [self.word() for _ in range(rng.randint(1, 12))]
        text = " ".join(words)
        return text.upper() if rng.random() < 0.1 else text.capitalize() if rng.random() < 0.5 else text

    def replies(self) -> tuple[str, ...]:
        rng = self.rng
        out = []
        for _ in range(rng.choice([0, 0, 1, 1, 2, 3])):
            kind = rng.random()
            out.append(rng.choice(self.answers) if kind < 0.4 else
                       rng.choice(["yes, I do", "no, thanks", "I don't know"]) if kind < 0.55 else
                       self.command())
        return tuple(out)


def random_contexts(domain: dict[str, Any], layout: list[str], rng: random.Random, count: int) -> dict[str, dict]:
    """Contexts the domain does not have: any robot state, any part of the table laid out."""
    loc = next(iter(domain["contexts"].values()))["loc"]
    contexts = {}
    for k in range(count):
        table = tuple(o.upper() for o in layout if rng.random() < 0.5)
        contexts[f"SOAK-{k}"] = {"state": rng.choice(STATES).upper(), "table": table, "loc": loc,
                                 "source": "bench/soak.py"}
    return contexts


def impossible_state(body) -> str | None:
    """What cannot be about the body after a trial, or None."""
    broken = body.executor.non_finite_state()
    if broken is not None:
        return broken
    client = body.client
    for name, obj in body.world.objects.items():
        (x, y, z), _ = p.getBasePositionAndOrientation(obj, physicsClientId=client)
        low, high = p.getAABB(obj, physicsClientId=client)
        if high[2] < 0.0 or z < -SINK_M:
            return f"the {name} is below the floor (centre at z {z:.3f} m)"
        for surface in body.spec.surfaces:
            cx, cy = surface.center
            over = abs(x - cx) < surface.size[0] / 2 and abs(y - cy) < surface.size[1] / 2
            top = surface.height
            if over and low[2] < top - SINK_M and high[2] > top - surface.thickness:
                return f"the {name} has sunk {100 * (top - low[2]):.1f} cm into the {surface.name}"
    robot = body.robot
    states = p.getJointStates(robot.body, robot.movable, physicsClientId=client)
    for j, state in zip(robot.movable, states):
        lower, upper = robot.limits[j]
        if lower < upper and not (lower - JOINT_SLACK <= state[0] <= upper + JOINT_SLACK):
            joint = next(n for n, i in robot.joint_index.items() if i == j)
            return f"joint {joint} at {state[0]:.3f} rad, outside [{lower:.3f}, {upper:.3f}]"
    return None


def soak(source: str | Path, n: int, seed: int = 1, mode: str = "kinematic", wall_limit_s: float = WALL_LIMIT_S,
         verbose: bool = False) -> Stats:
    rng = random.Random(f"{seed}:{Path(source).name}")
    tables = load_model(Path(source))
    domain = tables["DOMAIN"]
    scene = scene_spec(domain)
    layout = list(scene.layout)
    extra = random_contexts(domain, layout, rng, max(4, n // 10))
    tables = {**tables, "DOMAIN": {**domain, "contexts": {**domain["contexts"], **extra}}}
    contexts = list(tables["DOMAIN"]["contexts"])
    commands = Commands(domain, rng)
    runner = TrialRunner(tables, scene, mode=mode, seed=seed)
    stats = Stats(Path(source).name)
    started = time.perf_counter()
    for i in range(n):
        spec = TrialSpec(i, rng.choice(contexts), commands.command(), commands.replies(), None)
        inner = rng.random() < 0.7
        shown = f"{spec.say!r} in {spec.context} (inner speech {'on' if inner else 'off'}, replies {spec.replies!r})"
        body = runner.new_body()
        t0 = time.perf_counter()
        try:
            result = runner.run(spec, inner, body=body)
        except Exception as exc:  # noqa: BLE001 — counting them is the point
            stats.crashes.append((shown, "".join(traceback.format_exception_only(exc)).strip()))
            if verbose:
                traceback.print_exc()
            body.close()
            stats.trials += 1
            continue
        wall = time.perf_counter() - t0
        stats.trials += 1
        stats.successes += result.success
        if result.interrupted:
            stats.crashes.append((shown, result.error))
        if wall > wall_limit_s:
            stats.hangs.append((shown, f"{wall:.1f} s of wall time"))
        elif result.stop == TIME_LIMIT:
            stats.hangs.append((shown, f"the model ran to the {TIME_LIMIT_S:.0f} s time limit"))
        try:
            wrong = impossible_state(body)
        finally:
            body.close()
        if wrong is not None:
            stats.impossible.append((shown, wrong))
        if verbose:
            print(f"{i:5d} {wall:6.2f} s {'ok ' if result.success else '-- '}{shown}", flush=True)
    stats.seconds = time.perf_counter() - started
    return stats


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("domains", nargs="+", metavar="DOMAIN")
    parser.add_argument("--n", type=int, default=200, help="random commands per domain")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--mode", choices=("kinematic", "dynamic"), default="kinematic")
    parser.add_argument("--verbose", action="store_true", help="one line per trial")
    args = parser.parse_args(argv)
    bad = 0
    for source in args.domains:
        stats = soak(source, args.n, args.seed, args.mode, verbose=args.verbose)
        print(stats.line(), flush=True)
        for label, found in (("crash", stats.crashes), ("hang", stats.hangs), ("impossible", stats.impossible)):
            for command, what in found:
                print(f"  {label}: {command}: {what}")
        bad += len(stats.crashes) + len(stats.hangs) + len(stats.impossible)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
