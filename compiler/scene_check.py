"""Scene checks: a name stands for one thing, start slots do not overlap and lie on their
support, and the places the placement rules give fit beside each other on the setting.

An object covers its real footprint: a box the rectangle of its x and y size turned by its
:yaw (0 unless given) in the world frame, a cylinder the circle of its radius; the body sets
objects at that yaw both at their start and where the layout puts them. Surfaces and
containers are rectangles along the world's axes. The places of the rules are read in the
diner's frame with the geometry the body reads them with (geometry/): the anchor at the
scene's :anchor-at, each object the relation's spacing (the gap between the two footprints)
beyond its anchor, "over" along the way the diner faces, "left" on the diner's left.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from dsl.errors import Span
from dsl.sexpr import Number, Symbol
from geometry import EPS, NEAR_DIRECTIONS, PLANAR, Footprint, Vec2, beyond, clearance, offset, overlap, spaced

if TYPE_CHECKING:
    from compiler.domain import DomainCheck

ALIASES = {"UP": "OVER", "BEYOND": "OVER", "DOWN": "UNDER", "BELOW": "UNDER", "TOP": "ON"}
# Relations whose spacing a rule needs: the planar ones and near.
SPACED = (*(r.upper() for r in PLANAR), "NEAR")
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
    yaw = scene.props.get("diner-yaw")
    yaw = float(yaw.value) if isinstance(yaw, Number) else None
    known = check.relations()  # a rule with an unknown relation is reported by the domain check
    rules = [rule for etiquette in check.etiquette for rule in etiquette.rules if rule.relation.name in known]
    for rule in rules:
        _rule_fits(check, rule, spacing, yaw)
    if yaw is not None:
        _schema(check, scene, rules, spacing, yaw)


# ---- footprints -----------------------------------------------------------------------------

def _size(shape: Footprint) -> str:
    """The footprint as the (object ...) form gives it: "7.0 × 7.0 cm", "11.0 cm across"."""
    if shape.circle:
        return f"{_cm(2 * shape.half[0])} across"
    return f"{2 * shape.half[0] * 100:.1f} × {_cm(2 * shape.half[1])}"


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
        return Footprint.disc(dims[0])
    return Footprint.box(dims[0], dims[1], float(yaw.value) if isinstance(yaw, Number) else 0.0)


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
    return f"the {name.text} ({_size(shape)})"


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
    return offset(PLANAR[relation.lower()], 1.0, yaw)


def _least_gap(anchor: Footprint, obj: Footprint, u: Vec2) -> float:
    """The least spacing along u that keeps the object clear of the anchor (0 or less: a gap
    between footprints keeps convex shapes apart; only a negative spacing can make them overlap)."""
    return clearance(anchor, obj, u) - spaced(anchor, obj, u, 0.0)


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
        need = max(_least_gap(s_anchor, s_obj, offset(d, 1.0, yaw)) for d in NEAR_DIRECTIONS)
        what = f"{_the(rule.obj, s_obj)} and {_the(rule.anchor, s_anchor)}"
    else:
        u = _direction(relation, yaw)
        need = _least_gap(s_anchor, s_obj, u)
        word = "wide" if relation in ("LEFT", "RIGHT") else "deep"  # as the diner sees them
        what = (f"the {rule.obj.text} ({_cm(2 * s_obj.reach(u))} {word}) and "
                f"the {rule.anchor.text} ({_cm(2 * s_anchor.reach(u))} {word})")
    if spacing[relation] < need - EPS:
        check.report.error(rule.relation.span, f"{what} would overlap: {relation.lower()} spacing "
                                               f"{spacing[relation]:g} m < {round(need, 3) + 0.0:.3f} m needed (the gap between them)")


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


def _place_of(check: "DomainCheck", rule, anchor: Place, spacing: dict[str, float], yaw: float) -> Place | None:
    """Where the rule sets its object relative to its placed anchor; None when it has no fixed place."""
    relation, obj = _canonical(rule.relation), check.objects.get(rule.obj.name)
    shape = _footprint(obj) if obj is not None else None
    if shape is None:
        return None
    if relation == "ON":
        return Place(rule.obj, anchor.xy, shape, anchor.top, anchor.top + _height(obj), anchor.stack, rule)
    if relation.lower() not in PLANAR or relation not in spacing:
        return None
    u = _direction(relation, yaw)
    distance = spaced(anchor.shape, shape, u, spacing[relation])
    xy = (anchor.xy[0] + distance * u[0], anchor.xy[1] + distance * u[1])
    return Place(rule.obj, xy, shape, 0.0, _height(obj), rule.obj.name, rule)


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
