"""Scene checks: a name stands for one thing, start slots do not overlap and lie on their
support, and the places the placement rules give fit beside each other on the setting.

An object covers its real footprint: a box the rectangle of its x and y size turned by its
:yaw (0 unless given) in the world frame, a cylinder the circle of its radius; the body sets
objects at that yaw both at their start and where the layout puts them. Surfaces and
containers are rectangles along the world's axes. The places of the rules are read in the
diner's frame, as runtime/body/relations.py reads them: the anchor at the scene's :anchor-at,
each object at its relation's spacing from its anchor, "over" along the way the diner faces,
"left" on the diner's left; "near" at the near spacing, in whichever of the body's directions
it finds room.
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
# Where the body looks for room "near" an anchor, (forward, left): the planar directions,
# then every 15 degrees around it.
NEAR_DIRECTIONS = tuple(PLANAR.values()) + tuple(
    (round(math.cos(math.radians(a)), 12), round(math.sin(math.radians(a)), 12))
    for a in range(15, 360, 15) if a % 90)
# Relations whose spacing a rule needs: the planar ones and near.
SPACED = (*PLANAR, "NEAR")
# The body's containers have 1 cm walls (:wall is how high they stand, not how thick).
WALL_THICKNESS = 0.01
# Lengths closer than this (metres) count as equal: shapes that touch do not overlap.
EPS = 1e-9


def check_scene(check: "DomainCheck") -> None:
    """Add the scene's diagnostics to the check's report."""
    _one_thing_per_name(check)
    _start_slots(check)
    scene = check.scenes[0] if check.scenes else None
    if scene is None:
        return
    spacing = _spacing(scene)
    yaw = scene.props.get("diner-yaw")
    yaw = float(yaw.value) if isinstance(yaw, Number) else None
    known = check.relations()  # a rule with an unknown relation is reported by the domain check
    rules = [rule for etiquette in check.etiquette for rule in etiquette.rules if rule.relation.name in known]
    for rule in rules:
        _rule_fits(check, rule, spacing, yaw)
    if yaw is not None:
        _schema(check, scene, rules, spacing, yaw)


# ---- footprints -----------------------------------------------------------------------------

Vec2 = tuple[float, float]


@dataclass(frozen=True)
class Footprint:
    """What an object covers of the plane it stands on: a rectangle of half sizes `half`
    turned by `yaw`, or (`circle`) a disc of radius half[0]."""
    half: Vec2
    yaw: float = 0.0
    circle: bool = False

    @property
    def axes(self) -> tuple[Vec2, Vec2]:
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return (c, s), (-s, c)

    def reach(self, u: Vec2) -> float:
        """How far the footprint reaches from its centre along the unit direction u."""
        if self.circle:
            return self.half[0]
        return sum(h * abs(u[0] * a[0] + u[1] * a[1]) for h, a in zip(self.half, self.axes))

    @property
    def radius(self) -> float:
        """The farthest point from the centre."""
        return self.half[0] if self.circle else math.hypot(*self.half)

    def size(self) -> str:
        """The footprint as the (object ...) form gives it: "7.0 × 7.0 cm", "11.0 cm across"."""
        if self.circle:
            return f"{_cm(2 * self.half[0])} across"
        return f"{2 * self.half[0] * 100:.1f} × {_cm(2 * self.half[1])}"


def overlap(a: Footprint, pa: Vec2, b: Footprint, pb: Vec2) -> bool:
    """Whether the footprints at pa and pb share some area (touching is not overlapping)."""
    d = (pb[0] - pa[0], pb[1] - pa[1])
    if a.circle and b.circle:
        return math.hypot(*d) < a.half[0] + b.half[0] - EPS
    if a.circle or b.circle:
        box, circle, d = (b, a, (-d[0], -d[1])) if a.circle else (a, b, d)
        # The circle's centre in the box's frame, and the nearest point of the box to it.
        local = [d[0] * x + d[1] * y for x, y in box.axes]
        near = [max(-h, min(h, v)) for h, v in zip(box.half, local)]
        return math.dist(local, near) < circle.half[0] - EPS
    # Two rectangles overlap unless one of their four edge directions separates them.
    return all(abs(d[0] * n[0] + d[1] * n[1]) < a.reach(n) + b.reach(n) - EPS for n in (*a.axes, *b.axes))


def clearance(a: Footprint, b: Footprint, u: Vec2) -> float:
    """How far apart along the unit direction u the centres must be for b not to overlap a."""
    lo, hi = 0.0, a.radius + b.radius
    if not overlap(a, (0.0, 0.0), b, (0.0, 0.0)):
        return 0.0
    for _ in range(60):  # the shapes are convex and centred: they overlap up to one distance
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if overlap(a, (0.0, 0.0), b, (mid * u[0], mid * u[1])) else (lo, mid)
    return hi


def beyond(shape: Footprint, xy: Vec2, center: Vec2, half: Vec2) -> float:
    """How far (metres) the footprint at xy reaches beyond the world-aligned rectangle of
    `center` and `half` sizes; 0 or less when it lies on it."""
    return max(abs(xy[i] - center[i]) + shape.reach(((1.0, 0.0), (0.0, 1.0))[i]) - half[i] for i in (0, 1))


# ---- reading declarations -------------------------------------------------------------------

def _numbers(value: Any, count: int) -> tuple[float, ...] | None:
    """The values of a list of `count` numbers, or None when the datum is not one."""
    if not isinstance(value, list) or len(value) != count or not all(isinstance(x, Number) for x in value):
        return None
    return tuple(float(x.value) for x in value)


def _pair(value: Any) -> Vec2 | None:
    """The values of a list of two numbers, or None when the datum is not one."""
    numbers = _numbers(value, 2)
    return None if numbers is None else (numbers[0], numbers[1])


def _footprint(obj) -> Footprint | None:
    """The object's footprint at its :yaw, or None when its shape or size is malformed."""
    shape, size, yaw = obj.props.get("shape"), obj.props.get("size"), obj.props.get("yaw")
    if not isinstance(shape, Symbol):
        return None
    dims = _numbers(size, {"BOX": 3, "CYLINDER": 2}.get(shape.name, -1))
    if dims is None or any(d <= 0 for d in dims):
        return None
    if shape.name == "CYLINDER":
        return Footprint((dims[0], dims[0]), circle=True)
    return Footprint((dims[0] / 2, dims[1] / 2), float(yaw.value) if isinstance(yaw, Number) else 0.0)


def _height(obj) -> float:
    size = obj.props["size"]
    return float(size[2].value if obj.props["shape"].name == "BOX" else size[1].value)


@dataclass(frozen=True)
class Top:
    """A rectangle objects stand on: a surface's top, or a container's floor inside its walls."""
    name: str
    center: Vec2
    half: Vec2
    container: bool

    def beyond(self, shape: Footprint, xy: Vec2) -> float:
        return beyond(shape, xy, self.center, self.half)

    def centre_out(self, xy: Vec2) -> float:
        """How far the point xy lies outside this rectangle; 0 or less when on it."""
        return max(abs(xy[i] - self.center[i]) - self.half[i] for i in (0, 1))


def _top(check: "DomainCheck", name: str) -> Top | None:
    node, wall = check.surfaces.get(name), 0.0
    if node is None:
        node, wall = check.containers.get(name), WALL_THICKNESS
    if node is None:
        return None
    center, size = _pair(node.props.get("at")), _pair(node.props.get("size"))
    if center is None or size is None:
        return None
    return Top(node.name.text, center, (size[0] / 2 - wall, size[1] / 2 - wall), wall > 0)


def _spacing(scene) -> dict[str, float]:
    spacing: dict[str, float] = {}
    for entry in scene.props.get("spacing", []):
        spacing.setdefault(entry["relation"].name, float(entry["distance"].value))
    return spacing


def _canonical(relation: Symbol) -> str:
    return ALIASES.get(relation.name, relation.name)


def _cm(metres: float) -> str:
    return f"{metres * 100:.1f} cm"


def _s(name: Symbol) -> str:
    return f"{name.text}'" if name.text.endswith("s") else f"{name.text}'s"


def _the(name: Symbol, shape: Footprint) -> str:
    return f"the {name.text} ({shape.size()})"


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


def _apart(a: Footprint, pa: Vec2, b: Footprint, pb: Vec2) -> str:
    """How far apart two overlapping footprints' centres are, and how far they must be along
    the line between them."""
    gap = math.dist(pa, pb)
    if gap < EPS:
        return "their centres coincide"
    u = ((pb[0] - pa[0]) / gap, (pb[1] - pa[1]) / gap)
    return f"their centres are {_cm(gap)} apart, {_cm(clearance(a, b, u))} needed"


# ---- 2. start slots ---------------------------------------------------------------------------

def _start_slots(check: "DomainCheck") -> None:
    placed: dict[str, list[tuple[Any, Vec2, Footprint]]] = {}
    for obj in check.objects.values():
        on, at, shape = obj.props.get("on"), obj.props.get("at"), _footprint(obj)
        xy = _pair(at)
        if not isinstance(on, Symbol) or xy is None or shape is None:
            continue
        span = at[0].span
        for other, other_xy, other_shape in placed.get(on.name, []):
            if overlap(other_shape, other_xy, shape, xy):
                check.report.error(span, f"the {_s(obj.name)} start slot overlaps the {_s(other.name)}: "
                                         f"{_apart(other_shape, other_xy, shape, xy)}")
        placed.setdefault(on.name, []).append((obj, xy, shape))
        top = _top(check, on.name)
        if top is None:
            continue
        where = f"{_the(obj.name, shape)} at ({at[0].text} {at[1].text})"
        if top.centre_out(xy) > EPS:
            check.report.error(span, f"{where} is not {'in' if top.container else 'on'} {top.name}: its centre is "
                                     f"{_cm(top.centre_out(xy))} {'outside the walls' if top.container else 'off the top'}")
        elif top.beyond(shape, xy) > EPS:
            # Lying on a low wall or over a table's edge, an object still rests where it is.
            check.report.warn(span, f"{where} sticks {_cm(top.beyond(shape, xy))} over the "
                                    f"{'rim' if top.container else 'edge'} of {top.name}")


# ---- 3. rules whose objects fit ---------------------------------------------------------------

def _direction(relation: str, yaw: float) -> Vec2:
    return _offset(relation, 1.0, yaw) if relation in PLANAR else (0.0, 0.0)


def _rule_fits(check: "DomainCheck", rule, spacing: dict[str, float], yaw: float | None) -> None:
    relation = _canonical(rule.relation)
    obj, anchor = check.objects.get(rule.obj.name), check.objects.get(rule.anchor.name)
    if relation in SPACED and relation not in spacing:
        alias = f" ({rule.relation.text} means {relation.lower()})" if relation != rule.relation.name else ""
        check.report.error(rule.relation.span, f"the scene gives no spacing for {relation.lower()}{alias}")
        return
    if obj is None or anchor is None:
        return
    s_obj, s_anchor = _footprint(obj), _footprint(anchor)
    if s_obj is None or s_anchor is None:
        return
    if relation == "ON":
        over = _overhang(s_obj, s_anchor)
        if over > EPS:
            check.report.warn(rule.relation.span, f"{_the(rule.obj, s_obj)} is wider than {_the(rule.anchor, s_anchor)} "
                                                  f"it stands on: it overhangs by {_cm(over)}")
        return
    if relation not in SPACED or yaw is None:
        return
    if relation == "NEAR":
        # The body sets the object in the first direction with room: it must clear the anchor in all.
        need = max(clearance(s_anchor, s_obj, _offset_fl(d, 1.0, yaw)) for d in NEAR_DIRECTIONS)
        what = f"{_the(rule.obj, s_obj)} and {_the(rule.anchor, s_anchor)}"
    else:
        u = _direction(relation, yaw)
        need = clearance(s_anchor, s_obj, u)
        word = "wide" if relation in ("LEFT", "RIGHT") else "deep"  # as the diner sees them
        what = (f"the {rule.obj.text} ({_cm(2 * s_obj.reach(u))} {word}) and "
                f"the {rule.anchor.text} ({_cm(2 * s_anchor.reach(u))} {word})")
    if spacing[relation] < need - EPS:
        check.report.error(rule.relation.span, f"{what} would overlap: {relation.lower()} spacing "
                                               f"{spacing[relation]:g} m < {need:.3f} m needed")


def _overhang(top: Footprint, under: Footprint) -> float:
    """How far the footprint `top` reaches beyond `under` when both share their centre."""
    if under.circle:
        return top.radius - under.half[0]
    return max(top.reach(n) - h for n, h in zip(under.axes, under.half))


# ---- 4. the schema on the setting -------------------------------------------------------------

@dataclass(frozen=True)
class Place:
    """Where the schema sets an object: its centre, its footprint, its height band, its stack."""
    obj: Symbol
    xy: Vec2
    shape: Footprint
    bottom: float
    top: float
    stack: str
    rule: Any | None


def _offset_fl(direction: tuple[float, float], distance: float, yaw: float) -> Vec2:
    """The world offset of `distance` along a (forward, left) direction of the diner facing yaw."""
    forward, left = direction
    fx, fy = math.cos(yaw), math.sin(yaw)
    return (distance * (forward * fx - left * fy), distance * (forward * fy + left * fx))


def _offset(relation: str, distance: float, yaw: float) -> Vec2:
    return _offset_fl(PLANAR[relation], distance, yaw)


def _place_of(check: "DomainCheck", rule, anchor: Place, spacing: dict[str, float], yaw: float) -> Place | None:
    """Where the rule sets its object relative to its placed anchor; None when it has no fixed place."""
    relation, obj = _canonical(rule.relation), check.objects.get(rule.obj.name)
    shape = _footprint(obj) if obj is not None else None
    if shape is None:
        return None
    if relation == "ON":
        return Place(rule.obj, anchor.xy, shape, anchor.top, anchor.top + _height(obj), anchor.stack, rule)
    if relation not in PLANAR or relation not in spacing:
        return None
    dx, dy = _offset(relation, spacing[relation], yaw)
    return Place(rule.obj, (anchor.xy[0] + dx, anchor.xy[1] + dy), shape, 0.0, _height(obj), rule.obj.name, rule)


def _schema_places(check: "DomainCheck", scene, rules: list, spacing: dict[str, float], yaw: float) -> list[Place]:
    """The anchor at :anchor-at, then every rule whose anchor has a place, in the order the body lays them."""
    anchor = next((e.anchor for e in check.etiquette if e.anchor is not None), None)
    at = _pair(scene.props.get("anchor-at"))
    obj = check.objects.get(anchor.name) if anchor is not None else None
    shape = _footprint(obj) if obj is not None else None
    if anchor is None or at is None or shape is None:
        return []
    places = {anchor.name: Place(anchor, at, shape, 0.0, _height(obj), anchor.name, None)}
    pending = [r for r in rules if r.obj.name not in places]
    while True:
        ready = [r for r in pending if r.anchor.name in places]
        if not ready:
            return list(places.values())
        for rule in ready:
            pending.remove(rule)
            place = _place_of(check, rule, places[rule.anchor.name], spacing, yaw)
            if place is not None and rule.obj.name not in places:
                places[rule.obj.name] = place


def _related(a: Place, b: Place) -> bool:
    """Whether a rule sets one beside the other (its spacing is checked) or both share a stack."""
    pair = {a.obj.name, b.obj.name}
    return a.stack == b.stack or any(p.rule is not None and {p.rule.obj.name, p.rule.anchor.name} == pair
                                     for p in (a, b))


def _schema(check: "DomainCheck", scene, rules: list, spacing: dict[str, float], yaw: float) -> None:
    setting = scene.props.get("setting")
    top = _top(check, setting.name) if isinstance(setting, Symbol) and setting.name in check.surfaces else None
    if top is None:
        return
    places = _schema_places(check, scene, rules, spacing, yaw)
    for i, place in enumerate(places):
        span = _where(place, scene)
        if top.beyond(place.shape, place.xy) > EPS:
            check.report.error(span, f"{_describe(place)} sticks {_cm(top.beyond(place.shape, place.xy))} "
                                     f"out of the top of {top.name}")
        for other in places[:i]:
            if (place.bottom < other.top and other.bottom < place.top and not _related(place, other)
                    and overlap(other.shape, other.xy, place.shape, place.xy)):
                check.report.error(span, f"{_describe(place)} and {_describe(other)} would overlap: "
                                         f"{_apart(other.shape, other.xy, place.shape, place.xy)}")


def _describe(place: Place) -> str:
    from compiler.domain import RELATION_PHRASES
    rule = place.rule
    where = (f"set {RELATION_PHRASES.get(rule.relation.name, rule.relation.text)} the {rule.anchor.text}"
             if rule is not None else "at the scene's :anchor-at")
    return f"{_the(place.obj, place.shape)} {where}"


def _where(place: Place, scene) -> Span:
    return place.rule.span if place.rule is not None else scene.props["anchor-at"][0].span
