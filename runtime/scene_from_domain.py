"""A compiled domain's scene data (DOMAIN in the tables) → the body's SceneSpec.

Names become lower case, as a person writes them; where each object stands when a context
puts it on the table follows the domain's placement rules, the anchor at the scene's
`:anchor-at`, every other object at its rule's relation to its anchor.
"""
from __future__ import annotations

from dataclasses import replace
from typing import Any

from runtime.body.interface import LayoutError
from runtime.body.spec import RGBA, ContainerSpec, HandSpec, ObjectSpec, SceneSpec, SurfaceSpec, Target

_GREY = (0.7, 0.7, 0.7, 1.0)


class DomainError(ValueError):
    """The domain lacks what a run needs (say, a scene); the message names what is missing."""


def _rgba(color: Any, default: RGBA = _GREY) -> RGBA:
    if not color:
        return default
    rgb = tuple(float(c) for c in color)
    if len(rgb) == 3:
        return rgb + (1.0,)
    if len(rgb) == 4:
        return rgb
    # PyBullet takes a colour of any length without a word, and draws something else.
    raise DomainError(f"a :color has three components (r g b) or four, not {len(rgb)}: {color}")


def name(symbol: str) -> str:
    return symbol.lower()


def placement_rules(domain: dict[str, Any]) -> dict[str, tuple[str, str]]:
    """object → (relation, anchor), lower case, from the domain's placement rules."""
    return {name(o): (name(r), name(a)) for o, r, a in domain["etiquette"]["rules"]}


def object_source(domain: dict[str, Any], obj: str) -> str | None:
    """The DSL position (file:line:col) of the object's (object ...) form; None for a name
    the domain does not have."""
    return next((info.get("source") for symbol, info in domain.get("objects", {}).items()
                 if name(symbol) == obj), None)


def place_source(domain: dict[str, Any], obj: str) -> str | None:
    """The DSL position of what says where the object goes: its placement rule, else (the
    anchor, placed by the scene) its object form."""
    rules = domain["etiquette"].get("sources", {})
    return next((where for symbol, where in rules.items() if name(symbol) == obj), None) \
        or object_source(domain, obj)


def layout_message(domain: dict[str, Any], error: LayoutError) -> str:
    """A body's LayoutError as the modeller reads it: "FILE:LINE:COL: cannot lay out OBJ:
    REASON", at the rule (or object form) that asked for the place."""
    where = place_source(domain, error.object)
    return f"{where}: {error}" if where else str(error)


def _layout(domain: dict[str, Any], spec_objects: dict[str, ObjectSpec], surfaces: dict[str, SurfaceSpec]) -> dict[str, Target]:
    scene = domain["scene"]
    anchor = domain["etiquette"]["anchor"]
    rules = placement_rules(domain)
    layout: dict[str, Target] = {}
    if anchor is not None:
        obj = spec_objects[name(anchor)]
        top = surfaces[name(scene["setting"])].height
        x, y = scene["anchor-at"]
        layout[obj.name] = Target(pose=(x, y, top + obj.height / 2))
    # Anchors before the objects placed relative to them.
    pending = dict(rules)
    while pending:
        ready = [o for o, (_, a) in pending.items() if a in layout]
        if not ready:
            start = f"the anchor {name(anchor)}" if anchor is not None else "an anchor (the etiquette names none)"
            where = place_source(domain, next(iter(pending)))
            raise DomainError(f"{where + ': ' if where else ''}placement rules never reach "
                              f"{', '.join(sorted(pending))} from {start}")
        for o in ready:
            relation, a = pending.pop(o)
            layout[o] = Target(relation, a)
    return layout


def _surface(surface_name: str, s: dict[str, Any]) -> SurfaceSpec:
    surface = SurfaceSpec(surface_name, center=tuple(s["at"]), size=tuple(s["size"]), height=s["height"])
    return replace(surface, colour=_rgba(s["color"])) if s.get("color") else surface


def scene_spec(domain: dict[str, Any] | None) -> SceneSpec:
    if not domain or not domain.get("scene"):
        raise DomainError("the domain has no (scene ...) form: nothing for the body to build")
    surfaces = {name(n): _surface(name(n), s) for n, s in domain["surfaces"].items()}
    containers = tuple(ContainerSpec(name(n), name(c["on"]), center=tuple(c["at"]), size=tuple(c["size"]),
                                     **({"wall_height": c["wall"]} if "wall" in c else {}))
                       for n, c in domain["containers"].items())
    objects = {name(n): ObjectSpec(name(n), o["shape"].lower(), tuple(o["size"]), o["mass"], _rgba(o.get("color")),
                                   name(o["on"]), tuple(o["at"]), o.get("yaw", 0.0))
               for n, o in domain["objects"].items()}
    scene = domain["scene"]
    return SceneSpec(
        surfaces=tuple(surfaces.values()), containers=containers, objects=tuple(objects.values()),
        main_surface=name(scene["setting"]), diner_yaw=scene["diner-yaw"],
        spacing={name(r): d for r, d in scene["spacing"].items()},
        layout=_layout(domain, objects, surfaces), handover_point=tuple(scene["hand-over"]),
        hand=HandSpec(domain["robot"].get("grip-width"), domain["robot"].get("payload", HandSpec.payload)))
