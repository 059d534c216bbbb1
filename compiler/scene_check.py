"""Scene checks: a name stands for one thing, start slots do not overlap and lie on their
support, and the places the placement rules give fit beside each other on the setting.

An object's footprint is the circle it covers whatever its yaw (a box: half its x-y diagonal;
a cylinder: its radius), as the body reckons it. The places of the rules are read in the
diner's frame: the anchor at the scene's :anchor-at, each object at its relation's spacing
from its anchor, "over" along the way the diner faces, "left" on the diner's left.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from dsl.errors import Span
from dsl.sexpr import Number, Symbol

if TYPE_CHECKING:
    from compiler.domain import DomainCheck

# Each planar relation's direction in the diner's frame, as (forward, left) components.
PLANAR = {"LEFT": (0.0, 1.0), "RIGHT": (0.0, -1.0), "OVER": (1.0, 0.0), "UNDER": (-1.0, 0.0)}
ALIASES = {"UP": "OVER", "BEYOND": "OVER", "DOWN": "UNDER", "BELOW": "UNDER", "TOP": "ON"}
# Relations whose spacing a rule needs: the planar ones and near.
SPACED = (*PLANAR, "NEAR")
# The body's containers have 1 cm walls (:wall is how high they stand, not how thick).
WALL_THICKNESS = 0.01


def check_scene(check: "DomainCheck") -> None:
    """Add the scene's diagnostics to the check's report."""
    _one_thing_per_name(check)
    _start_slots(check)
    scene = check.scenes[0] if check.scenes else None
    if scene is None:
        return
    spacing = _spacing(scene)
    known = check.relations()  # a rule with an unknown relation is reported by the domain check
    rules = [rule for etiquette in check.etiquette for rule in etiquette.rules if rule.relation.name in known]
    for rule in rules:
        _rule_fits(check, rule, spacing)
    _schema(check, scene, rules, spacing)


# ---- reading declarations -------------------------------------------------------------------

def _numbers(value: Any, count: int) -> tuple[float, ...] | None:
    """The values of a list of `count` numbers, or None when the datum is not one."""
    if not isinstance(value, list) or len(value) != count or not all(isinstance(x, Number) for x in value):
        return None
    return tuple(float(x.value) for x in value)


def _footprint(obj) -> float | None:
    """The radius of the circle an object covers, or None when its shape or size is malformed."""
    shape, size = obj.props.get("shape"), obj.props.get("size")
    if not isinstance(shape, Symbol):
        return None
    dims = _numbers(size, {"BOX": 3, "CYLINDER": 2}.get(shape.name, -1))
    if dims is None or any(d <= 0 for d in dims):
        return None
    return 0.5 * math.hypot(dims[0], dims[1]) if shape.name == "BOX" else dims[0]


def _height(obj) -> float:
    size = obj.props["size"]
    return float(size[2].value if obj.props["shape"].name == "BOX" else size[1].value)


@dataclass(frozen=True)
class Top:
    """A rectangle objects stand on: a surface's top, or a container's floor inside its walls."""
    name: str
    center: tuple[float, float]
    half: tuple[float, float]
    inside: str

    def overhang(self, xy: tuple[float, float], radius: float) -> float:
        """How far (metres) a circle at xy reaches beyond this rectangle; 0 or less when on it."""
        return max(abs(xy[i] - self.center[i]) + radius - self.half[i] for i in (0, 1))


def _top(check: "DomainCheck", name: str) -> Top | None:
    node, wall, inside = check.surfaces.get(name), 0.0, "the top of"
    if node is None:
        node, wall, inside = check.containers.get(name), WALL_THICKNESS, "the inside of"
    if node is None:
        return None
    center, size = _numbers(node.props.get("at"), 2), _numbers(node.props.get("size"), 2)
    if center is None or size is None:
        return None
    return Top(node.name.text, center, (size[0] / 2 - wall, size[1] / 2 - wall), inside)


def _spacing(scene) -> dict[str, float]:
    spacing = {}
    for entry in scene.props.get("spacing", []):
        spacing.setdefault(entry["relation"].name, float(entry["distance"].value))
    return spacing


def _canonical(relation: Symbol) -> str:
    return ALIASES.get(relation.name, relation.name)


def _cm(metres: float) -> str:
    return f"{metres * 100:.1f} cm"


def _across(name: Symbol, radius: float) -> str:
    return f"the {name.text} ({_cm(2 * radius)} across)"


# ---- 1. one thing per name --------------------------------------------------------------------

def _one_thing_per_name(check: "DomainCheck") -> None:
    from compiler.domain import first_at
    declared = [(node.name, kind) for kind, table in (("object", check.objects), ("container", check.containers),
                                                      ("surface", check.surfaces)) for node in table.values()]
    first: dict[str, tuple[Symbol, str]] = {}
    for name, kind in sorted(declared, key=lambda d: d[0].span):
        if name.name not in first:
            first[name.name] = (name, kind)
            continue
        other, other_kind = first[name.name]
        check.report.error(name.span, f"{name.text} is declared as {_a(other_kind)} at {first_at(other.span, name.span)} "
                                      f"and as {_a(kind)} here: a name stands for one thing")


def _a(kind: str) -> str:
    return f"{'an' if kind[0] in 'aeiou' else 'a'} {kind}"


# ---- 2. start slots ---------------------------------------------------------------------------

def _start_slots(check: "DomainCheck") -> None:
    placed: dict[str, list[tuple[Any, tuple[float, float], float]]] = {}
    for obj in check.objects.values():
        on, at, radius = obj.props.get("on"), obj.props.get("at"), _footprint(obj)
        xy = _numbers(at, 2)
        if not isinstance(on, Symbol) or xy is None or radius is None:
            continue
        span = at[0].span
        for other, other_xy, other_radius in placed.get(on.name, []):
            gap, need = math.dist(xy, other_xy), radius + other_radius
            if gap < need:
                check.report.error(span, f"the {obj.name.text}'s start slot overlaps the {other.name.text}'s: their "
                                         f"centres are {_cm(gap)} apart, {_cm(need)} needed")
        placed.setdefault(on.name, []).append((obj, xy, radius))
        top = _top(check, on.name)
        if top is not None and top.overhang(xy, radius) > 1e-9:
            check.report.error(span, f"{_across(obj.name, radius)} at ({at[0].text} {at[1].text}) sticks "
                                     f"{_cm(top.overhang(xy, radius))} out of {top.inside} {top.name}")


# ---- 3. rules whose objects fit ---------------------------------------------------------------

def _rule_fits(check: "DomainCheck", rule, spacing: dict[str, float]) -> None:
    relation = _canonical(rule.relation)
    obj, anchor = check.objects.get(rule.obj.name), check.objects.get(rule.anchor.name)
    if relation in SPACED and relation not in spacing:
        alias = f" ({rule.relation.text} means {relation.lower()})" if relation != rule.relation.name else ""
        check.report.error(rule.relation.span, f"the scene gives no spacing for {relation.lower()}{alias}")
        return
    if obj is None or anchor is None:
        return
    r_obj, r_anchor = _footprint(obj), _footprint(anchor)
    if r_obj is None or r_anchor is None:
        return
    if relation in SPACED and spacing[relation] < r_obj + r_anchor:
        check.report.error(rule.relation.span, f"{_across(rule.obj, r_obj)} and {_across(rule.anchor, r_anchor)} "
                                               f"would overlap: {relation.lower()} spacing {spacing[relation]:g} m "
                                               f"< {r_obj + r_anchor:.3f} m needed")
    if relation == "ON" and r_obj > r_anchor:
        check.report.warn(rule.relation.span, f"{_across(rule.obj, r_obj)} is wider than {_across(rule.anchor, r_anchor)} "
                                              f"it stands on: it overhangs")


# ---- 4. the schema on the setting -------------------------------------------------------------

@dataclass(frozen=True)
class Place:
    """Where the schema sets an object: its centre, its footprint, its height band, its stack."""
    obj: Symbol
    xy: tuple[float, float]
    radius: float
    bottom: float
    top: float
    stack: str
    rule: Any | None


def _offset(relation: str, distance: float, yaw: float) -> tuple[float, float]:
    forward, left = PLANAR[relation]
    fx, fy = math.cos(yaw), math.sin(yaw)
    return (distance * (forward * fx - left * fy), distance * (forward * fy + left * fx))


def _place_of(check: "DomainCheck", rule, anchor: Place, spacing: dict[str, float], yaw: float) -> Place | None:
    """Where the rule sets its object relative to its placed anchor; None when it has no fixed place."""
    relation, obj = _canonical(rule.relation), check.objects.get(rule.obj.name)
    radius = _footprint(obj) if obj is not None else None
    if radius is None:
        return None
    if relation == "ON":
        return Place(rule.obj, anchor.xy, radius, anchor.top, anchor.top + _height(obj), anchor.stack, rule)
    if relation not in PLANAR or relation not in spacing:
        return None
    dx, dy = _offset(relation, spacing[relation], yaw)
    return Place(rule.obj, (anchor.xy[0] + dx, anchor.xy[1] + dy), radius, 0.0, _height(obj), rule.obj.name, rule)


def _schema_places(check: "DomainCheck", scene, rules: list, spacing: dict[str, float]) -> list[Place]:
    """The anchor at :anchor-at, then every rule whose anchor has a place, in the order the body lays them."""
    anchor = next((e.anchor for e in check.etiquette if e.anchor is not None), None)
    at, yaw = _numbers(scene.props.get("anchor-at"), 2), scene.props.get("diner-yaw")
    obj = check.objects.get(anchor.name) if anchor is not None else None
    radius = _footprint(obj) if obj is not None else None
    if at is None or radius is None or not isinstance(yaw, Number):
        return []
    places = {anchor.name: Place(anchor, at, radius, 0.0, _height(obj), anchor.name, None)}
    pending = [r for r in rules if r.obj.name not in places]
    while True:
        ready = [r for r in pending if r.anchor.name in places]
        if not ready:
            return list(places.values())
        for rule in ready:
            pending.remove(rule)
            place = _place_of(check, rule, places[rule.anchor.name], spacing, float(yaw.value))
            if place is not None and rule.obj.name not in places:
                places[rule.obj.name] = place


def _related(a: Place, b: Place) -> bool:
    """Whether a rule sets one beside the other (its spacing is checked) or both share a stack."""
    pair = {a.obj.name, b.obj.name}
    return a.stack == b.stack or any(p.rule is not None and {p.rule.obj.name, p.rule.anchor.name} == pair
                                     for p in (a, b))


def _schema(check: "DomainCheck", scene, rules: list, spacing: dict[str, float]) -> None:
    setting = scene.props.get("setting")
    top = _top(check, setting.name) if isinstance(setting, Symbol) and setting.name in check.surfaces else None
    if top is None:
        return
    places = _schema_places(check, scene, rules, spacing)
    for i, place in enumerate(places):
        span = _where(place, scene)
        if top.overhang(place.xy, place.radius) > 1e-9:
            check.report.error(span, f"{_describe(place)} sticks {_cm(top.overhang(place.xy, place.radius))} "
                                     f"out of the top of {top.name}")
        for other in places[:i]:
            gap, need = math.dist(place.xy, other.xy), place.radius + other.radius
            if gap < need and place.bottom < other.top and other.bottom < place.top and not _related(place, other):
                check.report.error(span, f"{_describe(place)} and {_describe(other)} would overlap: their centres "
                                         f"are {_cm(gap)} apart, {_cm(need)} needed")


def _describe(place: Place) -> str:
    from compiler.domain import RELATION_PHRASES
    rule = place.rule
    where = (f"set {RELATION_PHRASES.get(rule.relation.name, rule.relation.text)} the {rule.anchor.text}"
             if rule is not None else "at the scene's :anchor-at")
    return f"{_across(place.obj, place.radius)} {where}"


def _where(place: Place, scene) -> Span:
    return place.rule.span if place.rule is not None else scene.props["anchor-at"][0].span
