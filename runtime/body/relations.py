"""Spatial relations: where "REL of ANCHOR" is, read in the diner's frame.

The scene's layout is a schema: an anchor that is not on the setting surface (it still waits
at its start, or it was handed over) counts as standing where the layout would put it, so a
relation to it gives the same place whether or not the anchor has been set yet. A relation's
spacing is the gap between the anchor's footprint and the object's, both set down square."""
from __future__ import annotations

from geometry import NEAR_DIRECTIONS, PLANAR, Footprint, gap_between, offset, spaced

from .footprint import footprint, overlap
from .scene import World
from .spec import Target, Vec3

_ALIASES = {"up": "over", "beyond": "over", "down": "under", "below": "under", "top": "on"}
RELATIONS = ("on", "near", *PLANAR)
# How many places further out a planar relation looks when its own place is taken.
_FURTHER = 2
# Vertical slack (metres) when telling whether one object rests on another or on a surface.
_REST_TOLERANCE = 0.01

# A place, or None and the reason there is none.
Placement = tuple[Vec3, None] | tuple[None, str]


def canonical(relation: str) -> str:
    return _ALIASES.get(relation, relation)


def _square(world: World, name: str) -> Footprint:
    """The object's footprint as it is set down: square, at its own yaw."""
    spec = world.spec.known_object(name)
    return footprint(spec, spec.yaw)


def near_gap(world: World, obj: str, position: Vec3, anchor: str, standing: Vec3) -> float:
    """The gap between the object at `position` and the anchor standing at `standing`, the
    way "near" spaces them."""
    return gap_between(_square(world, anchor), (standing[0], standing[1]), _square(world, obj), (position[0], position[1]))


def on_setting(world: World, name: str) -> bool:
    """Whether the object stands on the scene's main surface, directly or on other objects."""
    pos = world.object_position(name)
    spec = world.spec.object(name)
    if pos is None or spec is None:
        return False
    surface = world.surface_under(pos[0], pos[1])
    return (surface is not None and surface.name == world.spec.main_surface
            and pos[2] - spec.height / 2 >= surface.height - _REST_TOLERANCE)


def reference(world: World, name: str) -> Placement:
    """Where an anchor counts as standing: where it is when it is on the setting surface (or
    the layout does not place it), else where the layout puts it."""
    return _reference(world, name, frozenset())


def _reference(world: World, name: str, chain: frozenset[str]) -> Placement:
    if world.spec.object(name) is None:
        return None, f"the {name} is not in the scene"
    target = world.spec.layout.get(name)
    if target is None or on_setting(world, name):
        pos = world.object_position(name)
        return (pos, None) if pos is not None else (None, f"the {name} is not in the scene")
    if name in chain:
        return None, f"the layout places the {name} relative to itself, through its anchors"
    return _resolve(world, name, target, chain | {name})


def _stacked(world: World, anchor: str, at: Vec3) -> set[str]:
    """The anchor and the objects piled with it, on it or under it, however high the pile;
    the anchor counts as standing at `at`."""
    def rests(a: str, pa: Vec3, b: str, pb: Vec3) -> bool:
        sa, sb = world.spec.known_object(a), world.spec.known_object(b)
        return (overlap(footprint(sa, world.object_yaw(a)), (pa[0], pa[1]),
                        footprint(sb, world.object_yaw(b)), (pb[0], pb[1]))
                and abs(pa[2] - pb[2]) >= (sa.height + sb.height) / 2 - _REST_TOLERANCE)

    found = {o.name: world.object_position(o.name) for o in world.spec.objects if o.name != anchor}
    positions = {n: p for n, p in found.items() if p is not None}
    pile, frontier = {anchor: at}, [anchor]
    while frontier:
        member = frontier.pop()
        for other, pos in positions.items():
            if other not in pile and rests(member, pile[member], other, pos):
                pile[other] = pos
                frontier.append(other)
    return set(pile)


def _free(world: World, obj: str, ignored: set[str], xy: tuple[float, float]) -> bool:
    """No object but `obj` and the `ignored` ones overlaps the object's footprint at xy,
    where it would be set down square (at its own yaw)."""
    shape = _square(world, obj)
    for other in world.spec.objects:
        pos = world.object_position(other.name)
        if other.name == obj or other.name in ignored or pos is None:
            continue
        if overlap(shape, xy, footprint(other, world.object_yaw(other.name)), (pos[0], pos[1])):
            return False
    return True


def resolve(world: World, obj: str, target: Target) -> Placement:
    """The object's target centre, or None and the reason it has none."""
    return _resolve(world, obj, target, frozenset())


def _resolve(world: World, obj: str, target: Target, chain: frozenset[str]) -> Placement:
    if target.pose is not None:
        # Whatever sequence the pose was given as, the result is a tuple.
        x, y, z = target.pose
        return (x, y, z), None
    if target.relation is None or target.anchor is None:
        return None, "the target names neither a pose nor a relation and anchor"
    relation = canonical(target.relation)
    if relation not in RELATIONS:
        return None, f"unknown relation {target.relation!r}"
    standing = _reference(world, target.anchor, chain)
    if standing[0] is None:
        return standing
    anchor = standing[0]
    spec, anchor_spec = world.spec.known_object(obj), world.spec.known_object(target.anchor)
    if relation == "on":
        return (anchor[0], anchor[1], anchor[2] + anchor_spec.height / 2 + spec.height / 2), None
    gap = world.spec.spacing.get(relation)
    if gap is None:
        return None, f"the scene gives no spacing for {relation!r}"
    # A relation keeps to the anchor's table: "left of" an object never lands on the next one.
    home = world.surface_under(anchor[0], anchor[1])
    shape, anchor_shape = _square(world, obj), _square(world, target.anchor)

    def landing(direction: tuple[float, float], further: int = 0):
        """The place `gap` beyond the anchor along the direction, or `further` places of the
        object's own depth and gap beyond that."""
        u = offset(direction, 1.0, world.spec.diner_yaw)
        distance = spaced(anchor_shape, shape, u, gap) + further * (2 * shape.reach(u) + gap)
        xy = (anchor[0] + distance * u[0], anchor[1] + distance * u[1])
        surface = world.surface_under(*xy)
        return xy, surface if surface is not None and (home is None or surface == home) else None

    if relation == "near":
        ignored = _stacked(world, target.anchor, anchor)
        for direction in NEAR_DIRECTIONS:
            xy, surface = landing(direction)
            if surface is not None and _free(world, obj, ignored, xy):
                return (xy[0], xy[1], surface.height + spec.height / 2), None
        return None, f"no free place near the {target.anchor}"
    places = [landing(PLANAR[relation], k) for k in range(_FURTHER + 1)]
    xy, surface = places[0]
    if surface is None:
        return None, f"the place {target.describe()} is off {'the ' + home.name if home else 'every surface'}"
    # Where another object already stands there, the place is the next one further out the
    # same way, as a person would set it beyond what is already there. With no room further
    # out, the place stays the first one.
    ignored = _stacked(world, target.anchor, anchor)
    for further, there in places:
        if there is not None and _free(world, obj, ignored, further):
            xy, surface = further, there
            break
    return (xy[0], xy[1], surface.height + spec.height / 2), None
