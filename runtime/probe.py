"""`innerspeech probe DIR`: what the body cannot do in a domain, and why.

Each object is picked from where it starts and handed over, and each object is set at its
place in the layout with the rest of the setting laid out around it (the object itself, and
what the layout places relative to it, waiting at their starts), once per arm, in physics;
the planner answers without moving anything. Every line starts at the DSL form it is about: the object's form for a pick, its
placement rule for a placement. Productions play no part: only the scene and the rules."""
from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass
from typing import Any

from runtime.body.interface import ActionRequest, Body, LayoutError
from runtime.body.kinematics import ARMS
from runtime.body.spec import SceneSpec, Target
from runtime.domain_cli import open_domain
from runtime.scene_from_domain import DomainError, layout_message, object_source, place_source, scene_spec


@dataclass(frozen=True)
class Check:
    """One thing the body is asked to do; `refusals` maps each arm to None (it can) or why
    not; `layout` is the problem that kept the scene from being set up for it, if any."""
    source: str | None
    obj: str
    what: str
    refusals: dict[str, str | None]
    layout: str | None = None

    @property
    def possible(self) -> bool:
        return self.layout is None and any(r is None for r in self.refusals.values())

    def line(self) -> str:
        if self.layout is not None:
            return self.layout
        reasons = set(self.refusals.values())
        if len(reasons) == 1 and None not in reasons:
            arms = f"no arm: {reasons.pop()}"
        else:
            arms = ", ".join(f"{arm} arm ok" if why is None else f"{arm} arm: {why}"
                             for arm, why in self.refusals.items())
        return f"{_at(self.source)}{self.obj}: {self.what}: {arms}"


def _at(source: str | None) -> str:
    return f"{source}: " if source else ""


def _check(domain: dict[str, Any], scene: SceneSpec, mode: str, obj: str, what: str,
           table: dict[str, Target], verb: str, target: Target | None = None) -> Check:
    source = object_source(domain, obj) if verb == "hand-over" else place_source(domain, obj)
    refusals: dict[str, str | None] = {}
    for arm in ARMS:
        # A fresh body per check: nothing one plan leaves behind can change the next.
        body = Body(scene, mode=mode)
        try:
            body.reset(table)
            refusals[arm] = body.arm_refusal(ActionRequest(verb, obj, arm, target), arm)
        except LayoutError as error:
            return Check(source, obj, what, refusals, layout_message(domain, error))
        finally:
            body.close()
    return Check(source, obj, what, refusals)


@dataclass(frozen=True)
class Probe:
    """The hand's limits, as lines; each object's pick and each layout place, checked."""
    limits: list[str]
    picks: list[Check]
    placements: list[Check]

    def lines(self) -> list[str]:
        return self.limits + [c.line() for c in self.picks + self.placements]

    def summary(self) -> str:
        impossible = [c for c in self.picks + self.placements if not c.possible]
        counted = f"{len(self.picks)} picks and {len(self.placements)} placements"
        if not impossible:
            return f"{counted}: some arm can do each"
        return f"{counted}: no arm can do {len(impossible)}: " + "; ".join(
            f"{c.obj} ({c.what})" for c in impossible)

    @property
    def ok(self) -> bool:
        return all(c.possible for c in self.picks + self.placements)


def _setting(domain: dict[str, Any], scene: SceneSpec, mode: str) -> tuple[dict[str, Target], dict[str, str]]:
    """The layout's places a reset can set, and, for each object it cannot set, the layout
    problem: that object waits at its start, so that one bad rule spoils only its own check."""
    setting = dict(scene.layout)
    problems: dict[str, str] = {}
    body = Body(scene, mode=mode)
    try:
        while True:
            try:
                body.reset(setting)
                return setting, problems
            except LayoutError as error:
                problems[error.object] = layout_message(domain, error)
                del setting[error.object]
    finally:
        body.close()


def _anchors(scene: SceneSpec, obj: str) -> set[str]:
    """Every object the layout places `obj` relative to, directly or through another."""
    found: set[str] = set()
    target = scene.layout.get(obj)
    while target is not None and target.anchor is not None and target.anchor not in found:
        found.add(target.anchor)
        target = scene.layout.get(target.anchor)
    return found


def probe(domain: dict[str, Any], mode: str = "kinematic") -> Probe:
    """Every check of a domain, in the order of its objects and of its layout."""
    scene = scene_spec(domain)
    limits = []
    body = Body(scene, mode=mode)
    try:
        for spec in scene.objects:
            refusal = body.hand_refusal(spec.name)
            if refusal is not None:
                limits.append(f"{_at(object_source(domain, spec.name))}{spec.name}: {refusal[1]}")
    finally:
        body.close()
    picks = [_check(domain, scene, mode, obj.name, f"pick from the {obj.start_on}", {}, "hand-over")
             for obj in scene.objects]
    setting, problems = _setting(domain, scene, mode)
    placements = []
    for obj, target in scene.layout.items():
        what = f"place {target.describe()}"
        if obj in problems:
            placements.append(Check(place_source(domain, obj), obj, what, {}, problems[obj]))
            continue
        # What is placed relative to the object waits with it: it could only stand in the way.
        others = {other: place for other, place in setting.items()
                  if other != obj and obj not in _anchors(scene, other)}
        placements.append(_check(domain, scene, mode, obj, what, others, "pick-place", target))
    return Probe(limits, picks, placements)


def main(args: argparse.Namespace) -> int:
    tables = open_domain(args)
    if tables is None:
        return 1
    try:
        result = probe(tables["DOMAIN"], args.mode)
    except DomainError as error:  # a layout the schema cannot reach
        print(f"innerspeech: {error}", file=sys.stderr)
        return 1
    for line in result.lines():
        print(line)
    print(result.summary())
    return 0 if result.ok else 1
