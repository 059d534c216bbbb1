"""`:cst`, ACT-R's conflict-set trace: at each conflict resolution, every production that matches,
printed instantiated (the values its variables matched put in, as print-instantiation prints
it) with its utility and :u (as `spp` prints them)."""
from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import Any

from runtime.engine.lisp import lisp_princ, lisp_repr
from ruletables.codec import VAR, is_tagged, slot_variable
from ruletables.schema import Action, ActionKind, Condition, ConditionKind

_MARKERS: dict[str, str] = {ConditionKind.MATCH: "=", ConditionKind.QUERY: "?", ActionKind.MODIFY: "=", ActionKind.REQUEST: "+",
            ActionKind.REQUEST_CHUNK: "+", ActionKind.CLEAR: "-", ActionKind.OVERWRITE: "@",
            ActionKind.MOD_REQUEST: "*"}


def instantiated(value: Any, bindings: Mapping[str, Any]) -> Any:
    """`value` with the variables the production matched replaced; others (!bind!'s) kept."""
    if is_tagged(value, "var"):
        return bindings.get(value[1], value)
    if is_tagged(value, "list") or is_tagged(value, "quote"):
        inner = value[1]
        return (value[0], tuple(instantiated(v, bindings) for v in inner) if isinstance(inner, tuple)
                else instantiated(inner, bindings))
    return value


def _slot_shown(slot: str, b: Mapping[str, Any]) -> str:
    var = slot_variable(slot)
    return slot if var is None else lisp_repr(instantiated((VAR, var), b))


# (buffer, slot) -> (desired, real, similarity) of the slots a production matched partially (:ppm)
Partials = Mapping[tuple[str, str], tuple[Any, Any, float]]


def _value_shown(buffer: str, slot: str, v: Any, b: Mapping[str, Any], partials: Partials) -> str:
    partial = partials.get((buffer, slot)) if partials else None
    if partial is None:
        return lisp_repr(instantiated(v, b))
    desired, real, sim = partial
    return f"[{lisp_repr(desired)}, {lisp_repr(real)}, {lisp_princ(sim)}]"


def _slot_lines(buffer: str, tests: Iterable[tuple[str, str, Any]], b: Mapping[str, Any],
                partials: Partials) -> list[str]:
    return [f"       {_slot_shown(slot, b)} {_value_shown(buffer, _slot_shown(slot, b), v, b, partials)}" if op == "="
            else f"    {op:<2} {_slot_shown(slot, b)} {lisp_repr(instantiated(v, b))}" for op, slot, v in tests]


def _item_lines(item: Mapping[str, Any], b: Mapping[str, Any], partials: Partials) -> list[str]:
    """One condition or action (their table dicts), as print-production-text prints it."""
    kind = item["kind"]
    if kind in _MARKERS:
        head = f"   {_MARKERS[kind]}{item['buffer']}>"
        if kind == ActionKind.REQUEST_CHUNK:
            return [f"{head} {lisp_repr(instantiated(item['chunk'], b))}"]
        tests = item.get("tests") or tuple(("=", s, v) for s, v in item.get("slots", ()))
        # only conditions match partially: a buffer's actions show their values as they are
        partly = partials if kind == ConditionKind.MATCH else {}
        return [head] + _slot_lines(item["buffer"], tests, b, partly)
    if kind == ActionKind.OUTPUT:
        args = item["args"]
        shown = ("list", args) if isinstance(args, tuple) and not is_tagged(args) else args
        return [f"   !OUTPUT! {lisp_repr(instantiated(shown, b))}"]
    if kind == ActionKind.STOP:
        return ["   !STOP!"]
    expr = lisp_repr(instantiated(item["expr"], b))
    if kind in (ConditionKind.BIND, ActionKind.BIND):
        return [f"   !BIND! ={item['var']} {expr}"]
    return [f"   !EVAL! {expr}"]


def instantiation_text(name: str, doc: str | None, lhs: Iterable[Condition], rhs: Iterable[Action],
                       bindings: Mapping[str, Any], partials: Partials | None = None) -> str:
    lines = [f"(P {name}"] + ([f"  {lisp_repr(('str', doc))}"] if doc else [])
    for item in lhs:
        lines += _item_lines(dict(item), bindings, partials or {})
    lines.append(" ==>")
    for action in rhs:
        lines += _item_lines(dict(action), bindings, {})
    lines.append(")")
    return "\n".join(lines)


def parameters_text(name: str, utility: float, u: float) -> str:
    """spp's print of :utility and :u (~6,3F)."""
    return f"Parameters for production {name}:\n :UTILITY {utility:6.3f}\n :U {u:6.3f}"
