"""Production compilation (`:epl t`), as ACT-R 7.27's production-compilation module does it.

When a production fires within `:tt` of the one before, the two may be composed into a new
production that does in one step what they did in two: each buffer the pair uses is composed
by the rules of its compilation style — the goal style (goal buffer), the imaginal style
(imaginal buffer), the retrieval style (retrieval buffer, whose request and harvest drop
out, the retrieved chunk's values instantiated into the new production), the perceptual
style (aural, aural-location, visual, visual-location) and the motor style (vocal, manual).
The checker refuses `:epl` in models whose productions use buffers of the other styles.

The new production is named PRODUCTION0, PRODUCTION1 … with the parents' names (and the chunk
a dropped retrieval brought) as its documentation, starts at `:nu`, and joins conflict
resolution after the others. Composing the same pair again finds the one made before (by its
canonical form, variables named after the slots that bind them) and pulls its utility towards
the first parent's, U ← U + α(U₁ − U), instead of adding it again. `:pct t` prints ACT-R's
account of each step.

The representation mirrors ACT-R's: a production is a list of conditions and a list of
actions, each `((op, buffer, token), slots)` with slots `(modifier, slot, value)` sorted as
ACT-R sorts them, variables `("var", NAME)`; bindings are association lists of mutable pairs,
so that the unification of the composition treats a pair shared by two mappings as one, as
ACT-R's `remove-duplicates` does.
"""
from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from functools import cmp_to_key
from typing import TYPE_CHECKING, Any

from runtime.engine.errors import ProductionError
from runtime.engine.lisp import lisp_repr
from runtime.engine.slot_equality import slot_equal
from ruletables.codec import is_tagged, is_var
from ruletables.schema import Action, ActionKind, Condition, ConditionKind

if TYPE_CHECKING:
    from runtime.engine.procedural import Bindings, Procedural, Production

Head = tuple[str, str, str]  # (op, buffer or command, token)
Item = tuple[Head, Any]  # (head, slots) — slots a tuple of (modifier, slot, value), or a !command!'s arguments
Rep = tuple[list[Item], list[Item]]  # (conditions, actions)
Pair = list  # [variable, value]: one binding, mutable so that mappings can share it
Alist = list  # of Pairs

GOAL_STYLE, IMAGINAL_STYLE, RETRIEVAL_STYLE = "GOAL", "IMAGINAL", "RETRIEVAL"
PERCEPTUAL_STYLE, MOTOR_STYLE = "PERCEPTUAL", "MOTOR"
# each buffer's compilation style (ACT-R gives the vocal and manual buffers the default, motor, style)
STYLES = {"GOAL": GOAL_STYLE, "IMAGINAL": IMAGINAL_STYLE, "RETRIEVAL": RETRIEVAL_STYLE,
          "AURAL": PERCEPTUAL_STYLE, "AURAL-LOCATION": PERCEPTUAL_STYLE, "VOCAL": MOTOR_STYLE,
          "VISUAL": PERCEPTUAL_STYLE, "VISUAL-LOCATION": PERCEPTUAL_STYLE, "MANUAL": MOTOR_STYLE}


# ---------------------------------------------------------------------- Lisp's list operations


def remove_duplicates(items: Iterable[Any], same: Callable[[Any, Any], bool] = lambda a, b: a == b) -> list:
    """Lisp's remove-duplicates: of equal elements the last one stays."""
    items = list(items)
    return [x for i, x in enumerate(items) if not any(same(x, y) for y in items[i + 1:])]


def union(a: list, b: list) -> list:
    """SBCL's union of short lists: a's elements missing from b, last first, then b."""
    return [x for x in reversed(a) if x not in b] + list(b)


def intersection(a: list, b: list) -> list:
    return [x for x in reversed(a) if x in b]


def set_difference(a: list, b: list) -> list:
    return [x for x in reversed(a) if x not in b]


def replace_variables(value: Any, bindings: Alist) -> Any:
    """Lisp ACT-R's replace-variables: each variable bound in the alist (its first binding) by
    its value, anywhere in nested tuples and lists."""
    table: dict[Any, Any] = {}
    for pair in bindings:
        if pair is not None and is_var(pair[0]):
            table.setdefault(pair[0], pair[1])
    return _replaced(value, table) if table else value


def _replaced(value: Any, table: dict[Any, Any]) -> Any:
    kind = type(value)
    if kind is tuple:
        if len(value) == 2 and value[0] == "var":
            return table.get(value, value)
        return tuple(_replaced(v, table) for v in value)
    if kind is list:
        return [_replaced(v, table) for v in value]
    return value


def replace_for_eval(expr: Any, table: dict[Any, Any]) -> Any:
    """Lisp ACT-R's replace-variables-for-eval: in a !safe-eval!/!safe-bind! expression a variable's
    constant value is quoted (a string or another variable is put in as it is)."""
    if is_var(expr):
        if expr not in table:
            return expr
        value = table[expr]
        return value if is_var(value) or is_tagged(value, "str") else ("quote", value)
    if is_tagged(expr, "quote"):
        return _replaced(expr, table)
    if is_tagged(expr, "list") and expr[1]:
        head, *args = expr[1]
        head = replace_for_eval(head, table) if is_tagged(head, "list") else _replaced(head, table)
        return ("list", (head, *(replace_for_eval(a, table) for a in args)))
    return expr


def _replace_special(rep: Rep, bindings: Alist) -> Rep:
    """replace-variables-special: the statements' variables replaced, the !safe-…! ones for evaluation."""
    table: dict[Any, Any] = {}
    for pair in bindings:
        if pair is not None and is_var(pair[0]):
            table.setdefault(pair[0], pair[1])
    if not table:
        return rep

    def item(x: Item) -> Item:
        (op, name, _), slots = x
        if name == "SAFE-EVAL" and op == "!":
            return (x[0], (replace_for_eval(slots[0], table),))
        if name == "SAFE-BIND" and op == "!":
            return (x[0], (slots[0], replace_for_eval(slots[1], table)))
        return (x[0], _replaced(slots, table))
    return ([item(x) for x in rep[0]], [item(x) for x in rep[1]])


def find_variables(value: Any) -> list:
    if is_var(value):
        return [value]
    if isinstance(value, (tuple, list)):
        return remove_duplicates(v for item in value for v in find_variables(item))
    return []


def recursive_find(item: Any, value: Any) -> bool:
    if value == item:
        return True
    return isinstance(value, (tuple, list)) and not is_var(value) and any(recursive_find(item, v) for v in value)


def assoc(key: Any, alist: Alist) -> Pair | None:
    return next((pair for pair in alist if pair[0] == key), None)


def buffer_var(buffer: str) -> tuple[str, str]:
    return ("var", buffer)


# ---------------------------------------------------------------------- ACT-R's orderings


def _symbol_name(v: Any) -> str | None:
    """The name of a value Lisp reads as a symbol (variables, NIL and T too), else None."""
    if is_var(v):
        return "=" + v[1]
    if v is None:
        return "NIL"
    if v is True:
        return "T"
    return v if isinstance(v, str) else None


def _value_less(va: Any, vb: Any) -> bool:
    sa, sb = _symbol_name(va), _symbol_name(vb)
    string_a, string_b = isinstance(va, tuple) and va[:1] == ("str",), isinstance(vb, tuple) and vb[:1] == ("str",)
    number_a = isinstance(va, (int, float)) and not isinstance(va, bool)
    number_b = isinstance(vb, (int, float)) and not isinstance(vb, bool)
    if sa is not None:
        return sb is None or sa < sb
    if string_a:
        return sb is None and (not string_b or va[1] < vb[1])
    if number_a:
        return not (sb is not None or string_b) and (not number_b or va < vb)
    return not (sb is not None or string_b or number_b) and lisp_repr(va) < lisp_repr(vb)


_MODIFIER_AFTER = {"=": set(), "-": {"="}, "<": {"=", "-"}}


def _slot_less(a: tuple, b: tuple) -> bool:
    """ACT-R's sort-production-slots: by modifier (= - < > <= >=), slot name, then value."""
    if a[0] == b[0]:
        return _value_less(a[2], b[2]) if a[1] == b[1] else a[1] < b[1]
    if a[0] in _MODIFIER_AFTER:
        return b[0] not in _MODIFIER_AFTER[a[0]]
    if a[0] == ">":
        return b[0] in ("<=", ">=")
    if a[0] == "<=":
        return b[0] == ">="
    return False


_OPS_BEFORE = {"!": "=?+*-@", "=": "?+*-@", "?": "+*-@", "+": "*-@", "*": "-@", "-": "@", "@": ""}


def _ops_less(a: tuple, b: tuple) -> bool:
    """ACT-R's sort-production-ops on (op, buffer, slots)."""
    if a[0] == b[0]:
        if a[1] != b[1]:
            return a[1] < b[1]
        if a[0] == "!" or len(a[2] or ()) != len(b[2] or ()):
            return False
        return _slots_text(a[2]) < _slots_text(b[2])
    return b[0] in _OPS_BEFORE[a[0]]


def _slots_text(slots: Any) -> str:
    """A statement's slots as Lisp prints the list of them (~s)."""
    return "(" + " ".join("(" + " ".join(lisp_repr(x) for x in s) + ")" for s in slots or ()) + ")"


def stable_sort(items: Iterable[Any], less: Callable[[Any, Any], bool]) -> list:
    return sorted(items, key=cmp_to_key(lambda a, b: -1 if less(a, b) else 1 if less(b, a) else 0))


# ---------------------------------------------------------------------- a production as ACT-R sees it


@dataclass
class Shape:
    """What compilation needs of a production, worked out once."""

    lhs: list[tuple[str, str, Any]]  # (op, buffer/command, slots or definition), ACT-R's order
    rhs: list[tuple[str, str, Any]]
    lhs_buffers: list[str]  # buffers of = conditions
    rhs_buffers: list[str]
    indices: dict[str, int]  # ACT-R's buffer usage: 8 tested, 16 queried, 1 modified, 2 cleared, 4 requested, 32 mod-requested
    variables: list[tuple[str, str]]
    invalid: str | None  # why it cannot be compiled at all
    not_first: str | None  # why it cannot be the first of a pair
    user: bool  # a production of the model, not one compilation made
    dynamic: bool = False  # it names slots by variables
    standard: tuple | None = None  # the canonical form duplicates are found by


def _test_slots(tests: Iterable[tuple[str, str, Any]]) -> tuple:
    return tuple(stable_sort(((op, slot, v) for op, slot, v in tests), _slot_less))


def _code_item(item: Condition | Action) -> tuple[str, str, Any]:
    """!safe-eval! (its expression) and !safe-bind! (its variable and expression), which compilation
    composes; !eval! and !bind! whole, which it does not."""
    kind = item["kind"]
    if not item.get("safe"):
        return ("!", kind.upper(), item)
    if kind in (ConditionKind.EVAL, ActionKind.EVAL):
        return ("!", "SAFE-EVAL", (item["expr"],))
    return ("!", "SAFE-BIND", (("var", item["var"]), item["expr"]))


def _lhs_item(cond: Condition) -> tuple[str, str, Any]:
    kind = cond["kind"]
    if kind == ConditionKind.MATCH:
        return ("=", cond["buffer"], _test_slots(cond["tests"]))
    if kind == ConditionKind.QUERY:
        return ("?", cond["buffer"], _test_slots(cond["tests"]))
    return _code_item(cond)


def _rhs_item(action: Action) -> tuple[str, str, Any]:
    kind = action["kind"]
    if kind == ActionKind.MODIFY:
        return ("=", action["buffer"], _test_slots(("=", s, v) for s, v in action["slots"]))
    if kind == ActionKind.MOD_REQUEST:
        return ("*", action["buffer"], _test_slots(("=", s, v) for s, v in action["slots"]))
    if kind == ActionKind.REQUEST:
        return ("+", action["buffer"], _test_slots(action["tests"]))
    if kind == ActionKind.REQUEST_CHUNK:
        return ("+", action["buffer"], [action["chunk"]])  # an indirect request: one value, not slots
    if kind == ActionKind.CLEAR:
        return ("-", action["buffer"], None)
    if kind == ActionKind.OVERWRITE:
        return ("@", action["buffer"], None)
    if kind == ActionKind.OUTPUT:
        args = action["args"]
        return ("!", "OUTPUT", (("list", args) if isinstance(args, tuple) and not is_tagged(args) else args,))
    if kind == ActionKind.STOP:
        return ("!", "STOP", ())
    return _code_item(action)


def names_slots_by_variables(p: Production) -> bool:
    tests = [slot for item in (*p.lhs, *p.rhs) for _, slot, _ in item.get("tests", ())]
    slots = [slot for item in p.rhs for slot, _ in item.get("slots", ())]
    return any(slot.startswith("=") for slot in tests + slots)


def shape(p: Production, user: bool) -> Shape:
    lhs = [_lhs_item(c) for c in p.lhs]
    lhs = [x for x in lhs if x[0] == "!"] + [x for x in lhs if x[0] != "!"]  # binds first, as ACT-R parses
    rhs = [_rhs_item(a) for a in p.rhs]
    lhs_buffers = [b for op, b, _ in lhs if op == "="]
    rhs_buffers = remove_duplicates(b for op, b, _ in rhs if op != "!")
    used = sorted(remove_duplicates([b for op, b, _ in reversed(lhs) if op != "!"] + rhs_buffers))
    indices = {}
    for b in used:
        rhs_ops = {op for op, target, _ in rhs if target == b}
        indices[b] = ((8 if b in lhs_buffers else 0) + (16 if any(op == "?" and t == b for op, t, _ in lhs) else 0)
                      + (1 if "=" in rhs_ops else 0) + (2 if "-" in rhs_ops else 0) + (4 if "+" in rhs_ops else 0)
                      + (32 if "*" in rhs_ops else 0))
    variables = remove_duplicates(find_variables([slots for op, name, slots in lhs if op != "!" or name in _SAFE])
                                  + find_variables([slots for op, name, slots in rhs
                                                    if op != "!" or name == "OUTPUT" or name in _SAFE])
                                  + [buffer_var(b) for b in lhs_buffers])
    return Shape(lhs, rhs, lhs_buffers, rhs_buffers, indices, variables, _invalid(lhs, rhs), _not_first(rhs), user,
                 names_slots_by_variables(p))


_SAFE = ("SAFE-EVAL", "SAFE-BIND")


def _nested_binds(items: list) -> bool:
    """A !safe-bind! variable used in a !safe-bind! expression on the same side."""
    binds = [slots for op, name, slots in items if op == "!" and name == "SAFE-BIND"]
    return any(recursive_find(var, [expr for _, expr in binds]) for var, _ in binds)


def _invalid(lhs: list, rhs: list) -> str | None:
    bangs = {name for op, name, _ in lhs + rhs if op == "!"}
    if "EVAL" in bangs:
        return "it contains one or more !eval! operators"
    if "BIND" in bangs:
        return "it contains one or more !bind! operators"
    if any(op == "@" for op, _, _ in rhs):
        return "it contains one or more buffer overwrite actions."
    if any(m != "=" for op, _, slots in lhs if op != "!" for m, _, _ in slots):
        return "it has conditions with modifiers on slot tests"
    if _nested_binds(lhs):
        return "it has nested safe-bind variables on the LHS"
    if _nested_binds(rhs):
        return "it has nested safe-bind variables on the RHS"
    indirect = next((b for op, b, slots in rhs if op in "=*+" and isinstance(slots, list)), None)
    if indirect is not None:
        return f"it has an indirect action with the {indirect} buffer"
    return None


def _not_first(rhs: list) -> str | None:
    if any(op == "!" and name == "STOP" for op, name, _ in rhs):
        return "it has a !stop! action"
    for op, what in (("=", "multiple modification actions for the {} buffer"), ("+", "multiple requests to the {} buffer"),
                     ("*", "multiple modification requests to the {} buffer")):
        targets = [b for o, b, _ in rhs if o == op]
        twice = next((b for b in targets if targets.count(b) > 1), None)
        if twice is not None:
            return "it has " + what.format(twice)
    return None


def _token(op: str, name: str) -> str:
    return f"!{name}!" if op == "!" else f"{op}{name}>"


def composition_rep(s: Shape) -> Rep:
    return ([((op, b, _token(op, b)), slots) for op, b, slots in stable_sort(s.lhs, _ops_less)],
            [((op, b, _token(op, b)), slots) for op, b, slots in stable_sort(s.rhs, _ops_less)])


def _bang_key(item: tuple[str, str, Any]) -> str:
    """How ACT-R orders a production's !commands! in its canonical form: by their printed arguments
    (!eval! and !bind!, which no compiled production has, by the table's own text)."""
    return _slots_text((item[2],)) if item[1] in ("OUTPUT", "STOP") else repr(item[2])


def standard_rep(s: Shape) -> tuple:
    """ACT-R's canonical form of a (composable) production: its statements sorted, each LHS
    variable renamed after the buffer and slot that bind it, the !commands! last."""
    lhs = stable_sort(s.lhs, _ops_less)
    rhs = stable_sort(s.rhs, _ops_less)
    buffer_vars = [buffer_var(b) for op, b, _ in lhs if op == "="]
    slot_vars: list[tuple] = []
    for op, b, slots in lhs:
        if op == "=":
            for m, slot, v in slots:
                if m == "=" and is_var(v) and v not in [x[0] for x in slot_vars] and v not in buffer_vars:
                    slot_vars.insert(0, (v, b, slot))
    renamed = [[v, ("var", f"{b}-&-{slot}")] for v, b, slot in reversed(slot_vars)]
    lhs = replace_variables(lhs, renamed)
    rhs = replace_variables(rhs, renamed)
    bangs = sorted((x for x in rhs if x[0] == "!"), key=_bang_key)
    rest = stable_sort((x for x in rhs if x[0] != "!"), _ops_less)
    return (tuple(lhs), tuple(rest + bangs))


# ---------------------------------------------------------------------- the styles


def _find(items: list[Item], op: str, buffer: str) -> Item | None:
    return next((x for x in items if x[0][0] == op and x[0][1] == buffer), None)


def _both(p1s: Rep, p2s: Rep, side: int, op: str, buffer: str) -> tuple[Item | None, Item | None]:
    """The buffer's item with `op` on one side (0: conditions, 1: actions) of each production."""
    return _find(p1s[side], op, buffer), _find(p2s[side], op, buffer)


def _harvested_query(pair: _Pair, buffer: str, query: Item | None) -> Item | None:
    """The second production's query of a buffer the first one harvested, without its
    `buffer empty` test (the harvest made it true), or nothing if that was all it asked."""
    if query is None or pair.compiler.unharvested(buffer):
        return query
    kept = tuple(x for x in query[1] if x != ("=", "BUFFER", "EMPTY"))
    return (query[0], kept) if kept else None


@dataclass
class _Pair:
    """The two productions being composed and what compilation knows of them."""

    compiler: Compilation
    p1: Production
    p2: Production
    s1: Shape
    s2: Shape
    b1: Alist  # the first production's bindings when it fired
    b2: Alist  # the second's
    instan: Alist = field(default_factory=list)  # the second's bindings, its variables renamed

    def usage(self, buffer: str) -> tuple[int, int]:
        return self.s1.indices.get(buffer, 0), self.s2.indices.get(buffer, 0)


def _map_pairs(pair: _Pair, p1_slots: list, p2_slots: list, slots: Iterable[str]) -> list:
    """For each slot both set and test: the second's variable stands for the first's value, or
    the first's variable for the second's constant."""
    out: list = []
    for slot in slots:
        for a in (x for x in p1_slots if x[0] == "=" and x[1] == slot):
            for b in (x for x in p2_slots if x[0] == "=" and x[1] == slot):
                out.insert(0, [a[2], b[2]] if pair.compiler.constant(b[2]) else [b[2], a[2]])
    return out


def _equal_slots(*lists: list) -> list[str]:
    return remove_duplicates(x[1] for slots in lists for x in slots if x[0] == "=")


@dataclass(frozen=True)
class _Cases:
    """Which usages of a buffer each of ACT-R's mappings of a goal-like style applies to."""

    request: tuple[tuple[int, ...], tuple[int, ...]]  # a + in the first, a test in the second
    modify: tuple[tuple[int, ...], tuple[int, ...]]  # an = action in the first
    mod_request: tuple[tuple[int, ...], tuple[int, ...]]  # a * action in the first
    tested: tuple[tuple[int, ...], tuple[int, ...]]  # only a test in the first
    tested_op: str  # the op of the first's statement the tested case reads (the goal style's finds none)


def _within(cases: tuple[tuple[int, ...], tuple[int, ...]], i1: int, i2: int) -> bool:
    return i1 in cases[0] and i2 in cases[1]


def _map_goal_like(cases: _Cases) -> Callable[[_Pair, str, Rep, Rep], list]:
    def mapping(pair: _Pair, buffer: str, p1s: Rep, p2s: Rep) -> list:
        i1, i2 = pair.usage(buffer)
        c2 = _slots_of(_find(p2s[0], "=", buffer))
        a2 = _slots_of(_find(p2s[1], "=", buffer) or _find(p2s[1], "*", buffer))
        if _within(cases.request, i1, i2):
            a1 = _slots_of(_find(p1s[1], "+", buffer))
            return _map_pairs(pair, a1, c2, _equal_slots(a1, c2, a2))
        if _within(cases.modify, i1, i2) or _within(cases.mod_request, i1, i2):
            c1 = _slots_of(_find(p1s[0], "=", buffer))
            a1 = _slots_of(_find(p1s[1], "=" if _within(cases.modify, i1, i2) else "*", buffer))
            changed = {x[1] for x in a1}
            p1_slots = [x for x in c1 if x[0] == "=" and x[1] not in changed] + a1
            return _map_pairs(pair, p1_slots, c2, _equal_slots(p1_slots, c2, a2))
        if _within(cases.tested, i1, i2):
            c1 = _slots_of(_find(p1s[0], cases.tested_op, buffer))
            return _map_pairs(pair, c1, c2, intersection(_equal_slots(c1), _equal_slots(c2)))
        return []
    return mapping


map_goal = _map_goal_like(_Cases(((4, 12, 13, 44), (8, 9, 12, 13, 40, 44)), ((9,), (8, 9, 12, 13)),
                                 ((40,), (8, 12, 40, 44)), ((8,), (8, 9, 12, 13, 40, 44)), "+"))
map_imaginal = _map_goal_like(_Cases(((4, 12, 13, 20, 28, 29), (8, 9, 12, 13, 24, 25, 28, 29, 40, 56)),
                                     ((9, 25), (8, 9, 12, 13, 24, 25, 28, 29)),
                                     ((40, 56), (8, 9, 24, 25, 40, 56)),
                                     ((8, 24), (8, 9, 12, 13, 24, 25, 28, 29, 40, 56)), "="))


def _slots_of(item: Item | None) -> list:
    return list(item[1] or ()) if item is not None else []


def map_retrieval(pair: _Pair, buffer: str, p1s: Rep, p2s: Rep) -> list:
    i1, i2 = pair.usage(buffer)
    if not (i1 in (4, 12, 20, 28) and i2 in (8, 12, 24, 28)):
        return []
    chunk_name = _value(pair.b2, buffer_var(buffer))
    if chunk_name is None:
        return []
    chunk = pair.compiler.chunk(chunk_name)
    out: list = [[buffer_var(buffer), chunk_name]]
    for m, slot, v in _slots_of(_find(p1s[1], "+", buffer)):
        if m == "=" and is_var(v):
            found = assoc(v, pair.b1)
            out.insert(0, found)
    for m, slot, v in _slots_of(_find(p2s[0], "=", buffer)):
        if m == "=" and is_var(v):
            out.insert(0, [v, chunk.get(slot) if chunk is not None else None])
    return out


def _value(alist: Alist, key: Any) -> Any:
    found = assoc(key, alist)
    return None if found is None else found[1]


def _union_actions(a1: Item, a2: Item) -> Item:
    """ACT-R's buffer+-union: the first's slots the second does not set, then the second's."""
    names = [x[1] for x in a2[1] or ()]
    remain = [x for x in a1[1] or () if not (x[0] == "=" and x[1] in names)]
    return (a1[0], tuple(remain) + tuple(a2[1] or ()))


def _union_conditions(c1: Item | None, c2: Item | None, a1: Item | None) -> Item | None:
    """ACT-R's buffer-condition-union: c1 and what of c2 a1 did not set."""
    if c2 is None:
        return c1
    set_by_a1 = [x[1] for x in (a1[1] or ())] if a1 is not None else []
    remain = [x for x in c2[1] if x[1] not in set_by_a1]
    if c1 is None:
        return (c2[0], tuple(remain))
    return (c1[0], tuple(remove_duplicates(list(c1[1]) + remain)))


def _listed(*items: Item | None) -> list[Item]:
    return [x for x in items if x is not None]


def compose_goal(pair: _Pair, buffer: str, p1s: Rep, p2s: Rep) -> tuple[list[Item], list[Item]]:
    i1, i2 = pair.usage(buffer)
    c1, c2 = _both(p1s, p2s, 0, "=", buffer)
    a1m, a2m = _both(p1s, p2s, 1, "=", buffer)
    a1p, a2p = _both(p1s, p2s, 1, "+", buffer)
    a1r, a2r = _both(p1s, p2s, 1, "*", buffer)
    if i1 in (4, 12, 13, 44):
        later = (_union_actions(a1p, a2m) if a1p and a2m else _union_actions(a1p, a2r)
                 if a1p and a2r else a1p)
        return _listed(c1), _listed(a1m or a1r, later)
    if i1 in (0, 8):
        return _listed(_union_conditions(c1, c2, a1m)), _listed(a2m, a2r, a2p)
    if i1 in (9, 40):
        return (_listed(_union_conditions(c1, c2, a1m or a1r)),
                _listed(_merged_mods(pair, buffer, i2, (8,), a1m, a2m, a1r, a2r), a2p))
    return [], []


def compose_retrieval(pair: _Pair, buffer: str, p1s: Rep, p2s: Rep) -> tuple[list[Item], list[Item]]:
    i1, i2 = pair.usage(buffer)
    c1, c2 = _both(p1s, p2s, 0, "=", buffer)
    q1, q2 = _both(p1s, p2s, 0, "?", buffer)
    a1, a2 = _both(p1s, p2s, 1, "+", buffer)
    if i1 == 0:
        return _listed(c2, q2), _listed(a2)
    if i1 in (4, 12):
        return _listed(c1), _listed(a1 if i2 in (0, 16) else a2)
    if i1 == 8:
        return _listed(c1, _harvested_query(pair, buffer, q2)), _listed(a2)
    if i1 == 16:
        return _listed(c2, q1), _listed(a2)
    if i1 == 24:
        return _listed(c1, q1), _listed(a2)
    if i1 in (20, 28):
        return _listed(c1, q1), _listed(a1 if i2 in (0, 16) else a2)
    return [], []


def _query_slots(rep: Rep, buffer: str) -> list:
    return _slots_of(_find(rep[0], "?", buffer))


def _r_b_c1(pair: _Pair, buffer: str, p1s: Rep, p2s: Rep) -> bool:
    """When the first requests and the second does not harvest, the second may only ask
    whether the module is busy or the buffer empty."""
    return all(x in (("=", "STATE", "BUSY"), ("=", "BUFFER", "EMPTY")) for x in _query_slots(p2s, buffer))


def _r_b_c2(pair: _Pair, buffer: str, p1s: Rep, p2s: Rep) -> bool:
    q1, q2 = _query_slots(p1s, buffer), _query_slots(p2s, buffer)
    return len(q1) == len(q2) == len(remove_duplicates(q1 + q2))


def _no_rhs_goal_ref(pair: _Pair, buffer: str, p1s: Rep, p2s: Rep) -> bool:
    return not recursive_find(buffer_var(buffer), [x[1] for x in p2s[1]])


def _no_goal_harvesting(pair: _Pair, buffer: str, p1s: Rep, p2s: Rep) -> bool:
    return pair.compiler.unharvested(buffer)


def _no_goal_harvesting_or_null_mod(pair: _Pair, buffer: str, p1s: Rep, p2s: Rep) -> bool:
    mod = _find(p1s[1], "=", buffer)
    return pair.compiler.unharvested(buffer) or (mod is not None and not mod[1])


def _g_b_c1(pair: _Pair, buffer: str, p1s: Rep, p2s: Rep) -> bool:
    return _no_rhs_goal_ref(pair, buffer, p1s, p2s) and _no_goal_harvesting(pair, buffer, p1s, p2s)


Check = Callable[[_Pair, str, Rep, Rep], bool]


def _table(rows: str, named: Mapping[str, Check]) -> dict[tuple[int, int], Check | bool]:
    out: dict[tuple[int, int], Check | bool] = {}
    for row in rows.split(";"):
        a, b, what = row.split()
        out[(int(a), int(b))] = True if what == "T" else named[what]
    return out


_GOAL_CHECKS: dict[str, Check] = {"NO-RHS-GOAL-REF": _no_rhs_goal_ref, "NO-GOAL-HARVESTING": _no_goal_harvesting,
                "NO-GOAL-HARVESTING-OR-NULL-MOD": _no_goal_harvesting_or_null_mod, "G-B-C1": _g_b_c1}
# (usage in the first, usage in the second) → composable, or the test that decides
GOAL_TABLE = _table(
    "44 40 NO-RHS-GOAL-REF;44 9 NO-RHS-GOAL-REF;44 8 G-B-C1;44 0 T;40 44 T;40 40 T;40 13 T;40 12 T;40 9 T;"
    "40 8 NO-GOAL-HARVESTING;40 4 T;40 0 T;13 40 NO-RHS-GOAL-REF;13 9 NO-RHS-GOAL-REF;13 8 G-B-C1;13 0 T;"
    "12 40 NO-RHS-GOAL-REF;12 9 NO-RHS-GOAL-REF;12 8 G-B-C1;12 0 T;9 13 T;9 12 T;9 9 T;"
    "9 8 NO-GOAL-HARVESTING-OR-NULL-MOD;9 4 T;9 0 T;8 44 NO-GOAL-HARVESTING;8 40 NO-GOAL-HARVESTING;"
    "8 13 NO-GOAL-HARVESTING;8 12 NO-GOAL-HARVESTING;8 9 NO-GOAL-HARVESTING;8 8 NO-GOAL-HARVESTING;8 4 T;8 0 T;"
    "4 40 NO-RHS-GOAL-REF;4 9 NO-RHS-GOAL-REF;4 8 G-B-C1;4 0 T;0 44 T;0 40 T;0 13 T;0 12 T;0 9 T;0 8 T;0 4 T",
    _GOAL_CHECKS)
RETRIEVAL_TABLE = _table(
    "28 28 T;28 24 T;28 20 R-B-C1;28 16 R-B-C1;28 12 T;28 8 T;28 4 T;28 0 T;24 20 R-B-C2;24 16 R-B-C2;24 4 T;"
    "24 0 T;20 28 T;20 24 T;20 20 R-B-C1;20 16 R-B-C1;20 12 T;20 8 T;20 4 T;20 0 T;16 28 R-B-C2;16 24 R-B-C2;"
    "16 20 R-B-C2;16 16 R-B-C2;16 12 T;16 8 T;16 4 T;16 0 T;12 28 T;12 24 T;12 20 R-B-C1;12 16 R-B-C1;12 12 T;"
    "12 8 T;12 4 T;12 0 T;8 20 T;8 16 T;8 4 T;8 0 T;4 28 T;4 24 T;4 20 R-B-C1;4 16 R-B-C1;4 12 T;4 8 T;4 4 T;"
    "4 0 T;0 28 T;0 24 T;0 20 T;0 16 T;0 12 T;0 8 T;0 4 T",
    {"R-B-C1": _r_b_c1, "R-B-C2": _r_b_c2})

_CLEARED = (2, 6, 10, 14, 18, 22, 26, 30)
_MODIFIED = (9, 11, 13, 15, 25, 27, 29)


def _harvest_reason(i1: int, i2: int, failed: Check | bool | None) -> str | None:
    """The reasons the retrieval and perceptual styles share, in the order ACT-R tests them."""
    if failed is _r_b_c1:
        return ("when the first production makes a request and the second does not harvest it the second can "
                "only query for state busy or buffer empty.")
    if failed is _r_b_c2:
        return "the queries in both productions must be the same."
    if i1 > 30 or i1 in _MODIFIED:
        return "buffer modification actions in first production are not allowed."
    if i2 > 30:
        return "buffer modification actions in second production are not allowed."
    if i1 in _CLEARED:
        return "the buffer is explicitly cleared in the first production."
    if i2 in _CLEARED:
        return "the buffer is explicitly cleared in the second production."
    if i2 in _MODIFIED:
        return "buffer modification actions in second production are not allowed."
    return None


def retrieval_reason(i1: int, i2: int, failed: Check | bool | None) -> str:
    return _harvest_reason(i1, i2, failed) or (
        "strict harvesting should have prevented the buffer condition from matching in the second production.")


_G_CLEARED = (2, 6, 10, 11, 14, 15, 42, 43, 46, 47)
_G_QUERIED = (16, 18, 20, 22, 24, 25, 26, 27, 28, 29, 30, 31, 56, 57, 58, 60, 59, 61, 62, 63)
_GOAL_FAILURES: dict[Check, str] = {_no_rhs_goal_ref: "the buffer variable cannot be used in the actions of the second production if "
                                    "there is a request in the first production.",
                  _no_goal_harvesting: "the buffer is being strict harvested.",
                  _g_b_c1: "either the buffer is being strict harvested or the buffer variable is used in the actions "
                           "of the second production."}


def goal_reason(i1: int, i2: int, failed: Check | bool | None) -> str:
    if callable(failed):
        return _GOAL_FAILURES.get(failed, f"unknown reason {failed}")
    for index, which in ((i1, "first"), (i2, "second")):
        if index in _G_CLEARED:
            return f"the buffer is explicitly cleared in the {which} production"
        if index in _G_QUERIED:
            return f"there are queries of the buffer in the {which} production"
        if index in (41, 45):
            return f"the {which} production makes both a modification and a modification request"
    if i1 in (4, 12, 13, 44):
        return "both productions make requests"
    return "one production makes a modification and the other makes a modification request"


def _consistency(ops: dict[int, str]) -> Check:
    """ACT-R's check-consistency: what the first production's action on the buffer sets (by its
    usage: a request, a modification or a modification request) is what the second tests."""
    def check(pair: _Pair, buffer: str, p1s: Rep, p2s: Rep) -> bool:
        op = ops.get(pair.usage(buffer)[0])
        if op is None:
            return True
        action = replace_variables(_slots_of(_find(p1s[1], op, buffer)), pair.b1)
        condition = replace_variables(_slots_of(_find(p2s[0], "=", buffer)), pair.b2)
        for test in condition:
            setting = [a for a in action if a[1] == test[1]]
            if setting and not all(slot_equal(a[2], test[2]) for a in setting):
                return False
        return True
    return check


check_goal_consistency = _consistency({4: "+", 12: "+", 13: "+", 44: "+", 9: "=", 40: "*"})
check_imaginal_consistency = _consistency({4: "+", 12: "+", 13: "+", 20: "+", 28: "+", 29: "+", 9: "=", 25: "=",
                                           40: "*", 56: "*"})


def compose_imaginal(pair: _Pair, buffer: str, p1s: Rep, p2s: Rep) -> tuple[list[Item], list[Item]]:
    i1, i2 = pair.usage(buffer)
    c1, c2 = _both(p1s, p2s, 0, "=", buffer)
    q1, q2 = _both(p1s, p2s, 0, "?", buffer)
    a1m, a2m = _both(p1s, p2s, 1, "=", buffer)
    a1p, a2p = _both(p1s, p2s, 1, "+", buffer)
    a1r, a2r = _both(p1s, p2s, 1, "*", buffer)
    if i1 in (4, 12, 13, 20, 28, 29):
        later = (_union_actions(a1p, a2m) if a1p and a2m else _union_actions(a1p, a2r)
                 if a1p and a2r else a1p)
        return _listed(c1, q1), _listed(a1m or a1r, later)
    if i1 in (0, 8, 16, 24):
        if q1 is None and q2 is not None and not pair.compiler.unharvested(buffer):
            kept = tuple(x for x in q2[1] if x != ("=", "BUFFER", "EMPTY"))
            q2 = (q2[0], kept) if kept else None
        return _listed(_union_conditions(c1, c2, a1m), q1 or q2), _listed(a2m, a2r, a2p)
    if i1 in (9, 40, 25, 56):
        # a modification request followed by a state free query: the query goes
        query = q1 or (q2 if not (i1 == 40 and i2 in (24, 25, 56)) else None)
        return _listed(_union_conditions(c1, c2, a1m or a1r), query), _listed(_merged_mods(pair, buffer, i2, (8, 24),
                                                                                         a1m, a2m, a1r, a2r), a2p)
    return [], []


def _merged_mods(pair: _Pair, buffer: str, i2: int, harvesting: tuple[int, ...], a1m: Item | None,
                 a2m: Item | None, a1r: Item | None, a2r: Item | None) -> Item | None:
    """The one modification (or modification request) the pair's make together."""
    if i2 in harvesting and not pair.compiler.unharvested(buffer) and a1m is not None and not a1m[1]:
        return None
    if a1r and a2m:
        return _union_actions(a1r, a2m)
    if a1m or a2m:
        return _union_actions(a1m, a2m) if a1m and a2m else a1m or a2m
    if a1r or a2r:
        return _union_actions(a1r, a2r) if a1r and a2r else a1r or a2r
    return None


def _i_b_c3(pair: _Pair, buffer: str, p1s: Rep, p2s: Rep) -> bool:
    return all(x == ("=", "STATE", "FREE") for x in _query_slots(p2s, buffer))


def _i_b_c4(pair: _Pair, buffer: str, p1s: Rep, p2s: Rep) -> bool:
    return _i_b_c3(pair, buffer, p1s, p2s) and _no_rhs_goal_ref(pair, buffer, p1s, p2s)


def _i_b_c5(pair: _Pair, buffer: str, p1s: Rep, p2s: Rep) -> bool:
    return pair.compiler.unharvested(buffer)


def _i_b_c6(pair: _Pair, buffer: str, p1s: Rep, p2s: Rep) -> bool:
    return _i_b_c5(pair, buffer, p1s, p2s) and _r_b_c2(pair, buffer, p1s, p2s)


def _i_b_c7(pair: _Pair, buffer: str, p1s: Rep, p2s: Rep) -> bool:
    return _i_b_c5(pair, buffer, p1s, p2s) and _no_rhs_goal_ref(pair, buffer, p1s, p2s)


def _i_b_c8(pair: _Pair, buffer: str, p1s: Rep, p2s: Rep) -> bool:
    return _i_b_c5(pair, buffer, p1s, p2s) and _i_b_c3(pair, buffer, p1s, p2s)


def _i_b_c10(pair: _Pair, buffer: str, p1s: Rep, p2s: Rep) -> bool:
    return _r_b_c2(pair, buffer, p1s, p2s) and _no_goal_harvesting_or_null_mod(pair, buffer, p1s, p2s)


_IMAGINAL_CHECKS: dict[str, Check] = {
    "I-B-C1": _r_b_c1, "I-B-C2": _r_b_c2, "I-B-C3": _i_b_c3, "I-B-C4": _i_b_c4, "I-B-C5": _i_b_c5,
    "I-B-C6": _i_b_c6, "I-B-C7": _i_b_c7, "I-B-C8": _i_b_c8, "I-B-C9": _no_goal_harvesting_or_null_mod,
    "I-B-C10": _i_b_c10, "NO-RHS-IMAGINAL-REF": _no_rhs_goal_ref}
IMAGINAL_TABLE = _table(
    "56 56 I-B-C3;56 40 T;56 25 I-B-C3;56 24 I-B-C8;56 16 I-B-C1;56 9 T;56 8 I-B-C5;56 0 T;"
    "40 56 I-B-C3;40 40 T;40 25 I-B-C3;40 24 I-B-C8;40 16 I-B-C1;40 9 T;40 8 I-B-C5;40 0 T;"
    + "".join(f"{i} 56 I-B-C4;{i} 40 NO-RHS-IMAGINAL-REF;{i} 25 I-B-C3;{i} 24 I-B-C8;{i} 16 I-B-C1;"
              f"{i} 9 NO-RHS-IMAGINAL-REF;{i} 8 I-B-C7;{i} 0 T;" for i in (29, 28, 20, 13, 12, 4))
    + "25 29 I-B-C2;25 28 I-B-C2;25 25 I-B-C2;25 24 I-B-C10;25 20 I-B-C2;25 16 I-B-C2;25 13 T;25 12 T;25 9 T;"
    "25 8 I-B-C9;25 4 T;25 0 T;"
    "24 56 I-B-C6;24 40 I-B-C6;24 29 I-B-C6;24 28 I-B-C6;24 25 I-B-C6;24 24 I-B-C6;24 20 I-B-C2;24 16 I-B-C2;"
    "24 13 I-B-C5;24 12 I-B-C5;24 9 I-B-C5;24 8 I-B-C5;24 4 T;24 0 T;"
    "16 56 I-B-C2;16 40 T;16 29 I-B-C2;16 28 I-B-C2;16 25 I-B-C2;16 24 I-B-C2;16 20 I-B-C2;16 16 I-B-C2;"
    "16 13 T;16 12 T;16 9 T;16 8 T;16 4 T;16 0 T;"
    "9 29 T;9 28 T;9 25 T;9 24 I-B-C9;9 20 T;9 16 T;9 13 T;9 12 T;9 9 T;9 8 I-B-C9;9 4 T;9 0 T;"
    "8 56 I-B-C5;8 40 I-B-C5;8 29 I-B-C5;8 28 I-B-C5;8 25 I-B-C5;8 24 I-B-C5;8 20 T;8 16 T;8 13 I-B-C5;"
    "8 12 I-B-C5;8 9 I-B-C5;8 8 I-B-C5;8 4 T;8 0 T;"
    "0 56 T;0 40 T;0 29 T;0 28 T;0 25 T;0 24 T;0 20 T;0 16 T;0 13 T;0 12 T;0 9 T;0 8 T;0 4 T",
    _IMAGINAL_CHECKS)

_I_STRICT = ("strict harvesting is enabled for the buffer and the combined production would leave the buffer with a "
             "chunk while the original pair would have left it empty")
_IMAGINAL_FAILURES: dict[Check, str] = {
    _no_rhs_goal_ref: "the buffer variable cannot be used in the actions of the second production if there is a "
                      "request in the first production.",
    _r_b_c1: "when the first production makes a request and the second does not harvest it the second can only query "
             "for state busy or buffer empty.",
    _r_b_c2: "the queries in both productions must be the same.",
    _i_b_c3: "when the first production makes a request and the second harvests it the second can only query for "
             "state free.",
    _i_b_c4: "when the first production makes a request and the second harvests it the second can only query for "
             "state free and the buffer variable cannot be used in the actions of the second.",
    _i_b_c5: "strict harvesting is enabled for the buffer and either the first production cleared the buffer or the "
             "combined production would leave the buffer with a chunk while the original pair would have left it "
             "empty.",
    _i_b_c6: f"either {_I_STRICT} or the queries in the productions are not the same.",
    _i_b_c7: f"either {_I_STRICT} or the buffer variable cannot be used in the actions of the second production if "
             f"there is a request in the first production.",
    _i_b_c8: f"either {_I_STRICT} or the first production makes a request and the second harvests it so it can only "
             f"query for state free."}
_I_CLEARED = (2, 6, 10, 11, 14, 15, 42, 43, 46, 47, 18, 22, 26, 27, 30, 31, 58, 59, 63, 62)
_I_REQUESTS = (4, 12, 13, 20, 28, 29)


def imaginal_reason(i1: int, i2: int, failed: Check | bool | None) -> str:
    if callable(failed) and failed in _IMAGINAL_FAILURES:
        return _IMAGINAL_FAILURES[failed]
    for index, which in ((i1, "first"), (i2, "second")):
        if index in _I_CLEARED:
            return f"the buffer is explicitly cleared in the {which} production."
        if index in (44, 45, 60, 61):
            return f"the {which} production makes both a request and a modification request."
        if index in (41, 57):
            return f"the {which} production makes both a modification and a modification request."
        if which == "second" and index in (40, 56):
            return "the first production makes a modification and the second makes a modification request."
    if i1 in _I_REQUESTS:
        return "both productions make requests."
    if i2 in _I_REQUESTS:
        return "the first production makes a modification request and the second makes a request."
    return "the first production makes a modification request and the other makes a modification."


def compose_perceptual(pair: _Pair, buffer: str, p1s: Rep, p2s: Rep) -> tuple[list[Item], list[Item]]:
    i1, _ = pair.usage(buffer)
    c1, c2 = _both(p1s, p2s, 0, "=", buffer)
    q1, q2 = _both(p1s, p2s, 0, "?", buffer)
    a1, a2 = _both(p1s, p2s, 1, "+", buffer)
    if i1 == 0:
        return _listed(c2, q2), _listed(a2)
    if i1 in (4, 12):
        return _listed(c1), _listed(a1)
    if i1 == 8:
        return _listed(_union_conditions(c1, c2, None), _harvested_query(pair, buffer, q2)), _listed(a2)
    if i1 in (16, 24):
        return _listed(_union_conditions(c1, c2, None), q1), _listed(a2)
    if i1 in (20, 28):
        return _listed(c1, q1), _listed(a1)
    return [], []


def compose_motor(pair: _Pair, buffer: str, p1s: Rep, p2s: Rep) -> tuple[list[Item], list[Item]]:
    i1, _ = pair.usage(buffer)
    q1, q2 = _both(p1s, p2s, 0, "?", buffer)
    a1, a2 = _both(p1s, p2s, 1, "+", buffer)
    if i1 in (0, 16):
        return _listed(q2 if i1 == 0 else q1), _listed(a2)
    if i1 in (4, 20):
        return _listed(q1 if i1 == 20 else None), _listed(a1)
    return [], []


def _m_b_c1(pair: _Pair, buffer: str, p1s: Rep, p2s: Rep) -> bool:
    """After a request the second may only ask whether the module is busy."""
    return all(x == ("=", "STATE", "BUSY") for x in _query_slots(p2s, buffer))


def _p_b_c4(pair: _Pair, buffer: str, p1s: Rep, p2s: Rep) -> bool:
    return _r_b_c2(pair, buffer, p1s, p2s) and _i_b_c5(pair, buffer, p1s, p2s)


PERCEPTUAL_TABLE = _table(
    "28 16 P-B-C1;28 0 T;24 28 P-B-C4;24 24 P-B-C4;24 20 P-B-C2;24 16 P-B-C2;24 12 P-B-C3;24 8 P-B-C3;24 4 T;"
    "24 0 T;20 16 P-B-C1;20 0 T;16 28 P-B-C2;16 24 P-B-C2;16 20 P-B-C2;16 16 P-B-C2;16 12 T;16 8 T;16 4 T;"
    "16 0 T;12 16 P-B-C1;12 0 T;8 28 P-B-C3;8 24 P-B-C3;8 20 T;8 16 T;8 12 P-B-C3;8 8 P-B-C3;8 4 T;8 0 T;"
    "4 16 P-B-C1;4 0 T;0 28 T;0 24 T;0 20 T;0 16 T;0 12 T;0 8 T;0 4 T",
    {"P-B-C1": _r_b_c1, "P-B-C2": _r_b_c2, "P-B-C3": _i_b_c5, "P-B-C4": _p_b_c4})
MOTOR_TABLE = _table("20 16 M-B-C1;20 0 T;16 20 M-B-C2;16 16 M-B-C2;16 4 T;16 0 T;4 16 M-B-C1;4 0 T;0 20 T;"
                     "0 16 T;0 4 T", {"M-B-C1": _m_b_c1, "M-B-C2": _r_b_c2})


def perceptual_reason(i1: int, i2: int, failed: Check | bool | None) -> str:
    shared = _harvest_reason(i1, i2, failed)
    if shared is not None:
        return shared
    if i2 in (4, 20):
        return "both productions make a request."
    if i1 in (4, 12, 20, 28):
        return "the first production makes a request and the second production harvests the chunk."
    return ("the second production harvests a chunk which is there because of buffer stuffing or because strict "
            "harvesting has been disabled.")


_M_TESTED = (8, 9, 10, 11, 12, 13, 14, 15, 24, 25, 26, 27, 28, 29, 30, 31, 40, 41, 42, 44, 43, 45, 46, 47, 56, 57, 58,
             60, 59, 61, 62, 63)


def motor_reason(i1: int, i2: int, failed: Check | bool | None) -> str:
    if failed is _m_b_c1:
        return "when the first production makes a request the second can only query for state busy."
    if failed is _r_b_c2:
        return "the queries in both productions must be the same."
    for index, which in ((i1, "first"), (i2, "second")):
        if index in _M_TESTED:
            return f"buffer tests in {which} production are not allowed."
        if index in (2, 6, 18, 22):
            return f"the buffer is explicitly cleared in the {which} production."
    return "both productions make requests."


def _no_mapping(pair: _Pair, buffer: str, p1s: Rep, p2s: Rep) -> list:
    return []


@dataclass(frozen=True)
class Style:
    table: dict[tuple[int, int], Check | bool]
    map: Callable[[_Pair, str, Rep, Rep], list]
    compose: Callable[[_Pair, str, Rep, Rep], tuple[list[Item], list[Item]]]
    consistency: Check | None
    drop_out: bool
    reason: Callable[[int, int, Check | bool | None], str]


STYLE_RULES = {
    GOAL_STYLE: Style(GOAL_TABLE, map_goal, compose_goal, check_goal_consistency, False, goal_reason),
    IMAGINAL_STYLE: Style(IMAGINAL_TABLE, map_imaginal, compose_imaginal, check_imaginal_consistency, False,
                          imaginal_reason),
    RETRIEVAL_STYLE: Style(RETRIEVAL_TABLE, map_retrieval, compose_retrieval, None, True, retrieval_reason),
    PERCEPTUAL_STYLE: Style(PERCEPTUAL_TABLE, _no_mapping, compose_perceptual, None, False, perceptual_reason),
    MOTOR_STYLE: Style(MOTOR_TABLE, _no_mapping, compose_motor, None, False, motor_reason),
}


# ---------------------------------------------------------------------- the module's work


@dataclass
class _Previous:
    production: Production
    bindings: Alist
    time_ms: int


class Compilation:
    """The production-compilation module of one model, driven by the procedural module."""

    def __init__(self, procedural: Procedural) -> None:
        self.procedural = procedural
        self.shapes: dict[str, Shape] = {}
        self.previous: _Previous | None = None
        self.composable: dict[tuple[str, str], tuple[str, str | None] | bool] = {}
        self.made_from: dict[str, list[Production]] = {}  # documentation → compiled productions
        self.basic: dict[str, list] = {}

    def reset(self) -> None:
        self.previous = None
        self.composable.clear()
        self.made_from.clear()
        self.basic.clear()
        self.shapes.clear()

    def shape(self, p: Production) -> Shape:
        """What compilation needs of a production, worked out when first needed: the model's
        own productions are only looked at when :epl is on."""
        found = self.shapes.get(p.name)
        if found is None:
            found = self.shapes[p.name] = shape(p, True)
        return found

    # -------------------------------------------------------------- helpers

    @property
    def model(self) -> Any:
        return self.procedural.model

    def param(self, name: str) -> Any:
        return self.model.params.values[name]

    def say(self, text: str) -> None:
        if self.param(":PCT"):
            self.model.output(text)

    def constant(self, value: Any) -> bool:
        return not is_var(value) or value[1] in self.model.buffers

    def unharvested(self, buffer: str) -> bool:
        return buffer in self.model.do_not_harvest()

    def chunk(self, name: Any) -> Any:
        return self.model.chunks.get(name) if isinstance(name, str) else None

    def style(self, buffer: str) -> Style:
        return STYLE_RULES[STYLES[buffer]]

    # -------------------------------------------------------------- ACT-R's compile-productions

    def fired(self, p2: Production, bindings: Bindings) -> None:
        s2 = self.shape(p2)
        if s2.dynamic:
            # ACT-R composes these too (instantiating the slot names); not built here yet
            raise ProductionError(f"{p2.where}: production {p2.name}: production compilation (:epl t) of a production "
                                  f"whose slots are named by variables is not supported", p2.name)
        if self.param(":PPM") is not None:
            # ACT-R unifies partially matched productions by the values they matched; not built here
            raise ProductionError(f"{p2.where}: production {p2.name}: production compilation (:epl t) with :ppm "
                                  f"is not supported", p2.name)
        self.say(f"Production Compilation process started for {p2.name}")
        b2 = [[("var", k), v] for k, v in bindings.items()]
        previous = self.previous
        if s2.invalid is not None:
            self.say(f"  Production {p2.name} is not valid for compilation")
            self.say(f"   because {s2.invalid}")
            self.previous = None
            return
        if previous is None:
            self.say("  No previous production to compose with.")
        else:
            p1 = previous.production
            s1 = self.shape(p1)
            if self.procedural.now_ms - previous.time_ms > round(self.param(":TT") * 1000):
                self.say(f"  Cannot compile {p1.name} and {p2.name} because the time between them exceeds the "
                         f"threshold time.")
            else:
                pair = _Pair(self, p1, p2, s1, s2, previous.bindings, b2)
                p1s, p2s = composition_rep(s1), composition_rep(s2)
                if not self._composable(pair, p1s, p2s):
                    self.say(f"  Production {p1.name} and {p2.name} cannot be composed.")
                else:
                    self.say(f"  Production {p1.name} and {p2.name} are being composed.")
                    self._compose(pair, p1s, p2s)
        self._keep_as_first(p2, s2, b2)

    def _keep_as_first(self, p: Production, s: Shape, bindings: Alist) -> None:
        if s.not_first is None:
            self.previous = _Previous(p, [list(pair) for pair in bindings], self.procedural.now_ms)
            self.say(f"  Setting previous production to {p.name}.")
        else:
            self.say(f"  Production {p.name} is not valid as a first production for compilation")
            self.say(f"   because {s.not_first}")
            self.previous = None

    def _composable(self, pair: _Pair, p1s: Rep, p2s: Rep) -> bool:
        key = (pair.p1.name, pair.p2.name)
        if key in self.composable:
            known = self.composable[key]
            if known is True:
                return True
            assert isinstance(known, tuple)
            self._prevents(*known)
            return False
        found = self._determine(pair, p1s, p2s)
        self.composable[key] = found
        return found is True

    def _prevents(self, buffer: str, reason: str | None) -> None:
        self.say(f"  Buffer {buffer} prevents composition of these productions"
                 + (f"\n   because {reason}" if reason else ""))

    def _determine(self, pair: _Pair, p1s: Rep, p2s: Rep) -> tuple[str, str | None] | bool:
        s1, s2 = pair.s1, pair.s2
        for buffer in remove_duplicates(s1.lhs_buffers + s2.lhs_buffers + s1.rhs_buffers + s2.rhs_buffers):
            style = self.style(buffer)
            i1, i2 = pair.usage(buffer)
            rule = style.table.get((i1, i2))
            if not (rule and (rule is True or rule(pair, buffer, p1s, p2s))):
                reason = style.reason(i1, i2, rule)
                self._prevents(buffer, reason)
                return (buffer, reason)
        for buffer in intersection(s1.rhs_buffers, s2.lhs_buffers):
            consistency = self.style(buffer).consistency
            if consistency is not None and not consistency(pair, buffer, p1s, p2s):
                self._prevents(buffer, "the consistency test failed")
                return (buffer, "the consistency test failed")
            used = [slots for op, _, slots in s2.lhs if op != "!"]
            if recursive_find(buffer_var(buffer), used) and any(op == "+" and b == buffer for op, b, _ in s1.rhs):
                reason = (f"the buffer variable ={buffer} is used in conditions of the second and there is a request "
                          f"in the first production")
                self._prevents(buffer, reason)
                return (buffer, reason)
        return True

    def _basic_variables(self, p: Production, s: Shape) -> list:
        if p.name not in self.basic:
            dropped = [buffer_var(b) for b in self.model.buffers.buffers if b in STYLES
                       and self.style(b).drop_out]
            self.basic[p.name] = set_difference([v for v in s.variables if v not in dropped],
                                                [buffer_var(b) for b in s.lhs_buffers])
        return self.basic[p.name]

    def _rename(self, rep: Rep, variables: list, avoid: list) -> tuple[Rep, Alist]:
        bindings: Alist = []
        for var in variables:
            while True:
                new = ("var", self.model.chunks.new_name("=" + var[1])[1:])
                if new not in avoid:
                    break
            bindings.insert(0, [var, new])
        return replace_variables(rep, bindings), bindings

    def _compose(self, pair: _Pair, p1s: Rep, p2s: Rep) -> None:
        s1, s2 = pair.s1, pair.s2
        basic1, basic2 = self._basic_variables(pair.p1, s1), self._basic_variables(pair.p2, s2)
        shared = intersection(basic1, basic2)
        if shared:
            p2s, renamed = self._rename(p2s, shared, union(basic1, basic2))
            pair.instan = [[replace_variables(k, renamed), v] for k, v in pair.b2]
        else:
            pair.instan = pair.b2
        used = union(list(s1.indices), list(s2.indices))
        mappings: list = []
        for buffer in used:
            mappings = self.style(buffer).map(pair, buffer, p1s, p2s) + mappings
        # the first production's !safe-bind! actions become the values they bound (and so do the
        # variables their expressions used)
        for (op, name, _), slots in p1s[1]:
            if op == "!" and name == "SAFE-BIND":
                mappings += [assoc(v, pair.b1) for v in [slots[0], *find_variables(slots[1])]]
        # a binding the first production lacks is NIL to ACT-R, and a NIL mapping ends the unification
        mappings = remove_duplicates(mappings, lambda a, b: a is b)
        mappings.sort(key=lambda m: 1 if m is None else (1 if self.constant(m[0]) else 2) if self.constant(m[1]) else 0)
        bind_vars = [slots[0] for rep in (p1s, p2s) for (op, name, _), slots in rep[0] if op == "!" and name == "SAFE-BIND"]
        while mappings:
            mapping = mappings.pop(0)
            if mapping is None:
                break
            if mapping[0] in bind_vars:
                continue
            p1s = _replace_special(p1s, [mapping])
            p2s = _replace_special(p2s, [mapping])
            for i, other in enumerate(mappings):
                if other is not None and other[0] == mapping[0]:
                    mappings[i] = [mapping[1], other[1]]
        conditions: list[Item] = []
        actions: list[Item] = []
        for buffer in used:
            c, a = self.style(buffer).compose(pair, buffer, p1s, p2s)
            conditions += c
            actions += a
        conditions, actions = _carried_code(p1s, p2s, conditions, actions)
        # a variable only the dropped conditions bound takes the second production's value
        lhs_vars = find_variables([x[1] for x in conditions])
        rhs_binds = [x[1][0] for x in actions if x[0][0] == "!" and x[0][1] == "SAFE-BIND"]
        for v in find_variables([x[1] for x in actions]):
            if v not in lhs_vars and v not in rhs_binds and v[1] not in self.model.buffers:
                found = assoc(v, pair.instan)
                actions = replace_variables(actions, [found]) if found is not None else actions
        dropped = sorted((b, self._origin(_value(pair.b2, buffer_var(b)))) for b in s2.lhs_buffers
                         if b in STYLES and self.style(b).drop_out and s1.indices.get(b, 0) & 4)
        doc = f"{pair.p1.name} & {pair.p2.name}" + "".join(f" - {name}" for _, name in dropped)
        if self.param(":PCT"):
            conditions = sorted(conditions, key=lambda x: "z" if x[0][0] == "!" else x[0][2])
            actions = stable_sort(actions, lambda a, b: a[0][2] > b[0][2])
        self.procedural.add_compiled(self, doc, conditions, actions, pair.p1, pair.p2)

    def _origin(self, name: Any) -> Any:
        chunk = self.chunk(name)
        origin = getattr(chunk, "origin", None)
        if origin is not None and origin.slots == chunk.slots:
            return origin.name
        return name

    # -------------------------------------------------------------- the new production

    def duplicate(self, p3: Production, doc: str) -> Production | None:
        s3 = shape(p3, False)
        s3.standard = standard_rep(s3)
        for old in self.made_from.get(doc, []):
            if self._standard(old) == s3.standard:
                return old
        signature = self._signature(s3)
        for old in self.procedural.productions:
            s = self.shape(old)
            if self._signature(s) == signature and self._standard(old) == s3.standard:
                return old
        return None

    def _standard(self, p: Production) -> tuple:
        s = self.shape(p)
        if s.standard is None:
            s.standard = standard_rep(s)
        return s.standard

    @staticmethod
    def _signature(s: Shape) -> tuple:
        return (tuple(sorted(s.indices.items())), len(s.variables), len(s.lhs), len(s.rhs))

    def added(self, p3: Production, doc: str) -> None:
        self.shapes[p3.name] = shape(p3, False)
        self.made_from.setdefault(doc, []).append(p3)


def _bangs(rep_side: list, names: tuple[str, ...]) -> list:
    return [x for x in rep_side if x[0][0] == "!" and x[0][1] in names]


def _carried_code(p1s: Rep, p2s: Rep, conditions: list[Item], actions: list[Item]) -> tuple[list[Item], list[Item]]:
    """What the new production takes over besides the buffers, as ACT-R 7.27 adds it (each put in
    front): the second's !safe-eval! conditions, its !safe-eval!, !output! and !stop! actions,
    then its !safe-bind! actions and conditions; the first's !safe-bind! conditions (one computing
    what one of the second's does is that one, its variable renamed), its !safe-eval! conditions
    and its !safe-eval! and !output! actions, a !safe-eval! already there not twice."""
    conditions, actions = list(conditions), list(actions)
    for x in _bangs(p2s[0], ("SAFE-EVAL",)):
        conditions.insert(0, x)
    for x in _bangs(p2s[1], ("SAFE-EVAL", "OUTPUT", "STOP")):
        actions.insert(0, x)
    for x in _bangs(p2s[1], ("SAFE-BIND",)):
        actions.insert(0, x)
    existing = _bangs(p2s[0], ("SAFE-BIND",))
    for x in existing:
        conditions.insert(0, x)
    duplicates: Alist = []
    for x in _bangs(p1s[0], ("SAFE-BIND",)):
        same = next((y for y in existing if y[1][1] == x[1][1]), None)
        if same is None:
            conditions.insert(0, x)
        else:
            duplicates.insert(0, [x[1][0], same[1][0]])
    if duplicates:
        conditions, actions = _replace_special((conditions, actions), duplicates)
    p1_lhs, p1_rhs = _replace_special(p1s, duplicates) if duplicates else p1s
    for x in _bangs(p1_lhs, ("SAFE-EVAL",)):
        if x not in conditions:
            conditions.insert(0, x)
    for x in _bangs(p1_rhs, ("SAFE-EVAL", "OUTPUT")):
        if not (x[0][1] == "SAFE-EVAL" and x in actions):
            actions.insert(0, x)
    return conditions, actions


def production_text(name: str, doc: str, conditions: list[Item], actions: list[Item]) -> str:
    """The new production as ACT-R's print-production prints it."""
    lines = [f"(P {name}", f"  {lisp_repr(('str', doc))}"]
    # the !safe-…! conditions first, as ACT-R holds a production's conditions
    for (op, buffer, token), slots in sorted(conditions, key=lambda x: x[0][0] != "!"):
        if op == "!":
            lines.append(f"   {token} " + " ".join(lisp_repr(x) for x in slots))
            continue
        lines.append(f"   {token}")
        lines += [_slot_line(s) for s in slots]
    lines.append(" ==>")
    for (op, buffer, token), slots in actions:
        if op == "!":
            lines.append(f"   {token} " + " ".join(lisp_repr(x) for x in slots))
        elif op == "-":
            lines.append(f"   {token}")
        else:
            lines.append(f"   {token}")
            lines += [_slot_line(s) for s in slots or ()]
    lines.append(")")
    return "\n".join(lines)


def _slot_line(test: tuple) -> str:
    m, slot, value = test
    if m == "=":
        return f"       {slot} {lisp_repr(value)}"
    return f"    {m:<2} {slot} {lisp_repr(value)}"
