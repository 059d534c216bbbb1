"""Forms: reader data → model AST. Every form's shape is declared once, in FORMS tables.

A production's sides are declared the same way: a table of buffer markers (=goal>, +retrieval>,
?aural> ...) and of bang commands (!eval!, !output! ...) says what follows each of them.
"""
from __future__ import annotations

import difflib
from dataclasses import dataclass
from typing import Any, Callable, Generic, Protocol, TypeGuard, TypeVar

from dsl import nodes as n
from dsl.errors import Diagnostic, Span
from dsl.patterns import (NAME, NUMBER, Alt, AnyDatum, Cursor, Keywords, ListOf, Many, Of, Opt,
                          Pattern, Seq, ShapeError, Sym, list_end, match_all)
from dsl.reader import read_recovering
from dsl.sexpr import Datum, Number, Quote, SList, String, Symbol, describe

MODIFIERS = ("=", "-", "<", ">", "<=", ">=")

T = TypeVar("T")


@dataclass(frozen=True)
class Form(Generic[T]):
    """A form's shape and the node built from what the shape captured."""

    pattern: Pattern[T]
    build: Callable[[T, Span], n.Node]
    doc: str

    def shape(self, lst: SList) -> n.Node:
        """The node of `lst`, a list headed by this form's name; ShapeError when it is malformed."""
        return self.build(match_all(self.pattern, lst.items[1:], list_end(lst)), lst.span)


class AnyForm(Protocol):
    """A form of the tables, whatever its pattern captures."""

    @property
    def doc(self) -> str: ...

    def shape(self, lst: SList) -> n.Node: ...


def _is_modifier(item: Datum) -> TypeGuard[Symbol]:
    return isinstance(item, Symbol) and item.name in MODIFIERS


def _is_keyword(item: Datum) -> TypeGuard[Symbol]:
    return isinstance(item, Symbol) and item.is_keyword


def _all_symbols(items: tuple[Datum, ...]) -> TypeGuard[tuple[Symbol, ...]]:
    return all(isinstance(x, Symbol) for x in items)


def _slot_tests(cur: Cursor, allow_modifiers: bool, variable_names: bool = False) -> list[n.SlotTest]:
    """`[modifier] slot value` triples up to the end of the section. With `variable_names` a slot
    may be named by a variable (ACT-R's dynamic pattern matching), which the checker sees bound."""
    tests = []
    while (first := cur.peek()) is not None:
        op = "="
        if _is_modifier(first) and allow_modifiers:
            cur.take("a modifier")
            op = first.name
        elif _is_modifier(first):
            raise ShapeError(first.span, f"a modifier ({first.text}) is not allowed here")
        slot = cur.take("a slot name")
        if not isinstance(slot, Symbol):
            raise ShapeError(slot.span, f"expected a slot name, found {describe(slot)}")
        if slot.is_variable and not variable_names:
            raise ShapeError(slot.span, f"a slot may not be named by a variable ({slot.text}) here")
        if cur.peek() is None:
            raise ShapeError(cur.end, f"missing a value for slot {slot.text}")
        value = cur.take("a value")
        if isinstance(value, SList) and not slot.name.startswith(":"):
            raise ShapeError(value.span, f"a slot value must be a symbol, string, number or variable, found {describe(value)}")
        tests.append(n.SlotTest(slot.span, op, slot, value))
    return tests


def _isa(cur: Cursor) -> Symbol | None:
    item = cur.peek()
    if isinstance(item, Symbol) and item.name == "ISA":
        cur.take("isa")
        return Sym("a chunk-type name after isa").match(cur)
    return None


# ---- production sections -------------------------------------------------------------

def _section_span(marker: Symbol, items: tuple[Datum, ...]) -> Span:
    last = items[-1].span if items else marker.span
    return Span(marker.span.file, marker.span.line, marker.span.column, last.end_line, last.end_column)


def _buffer_test(marker: Symbol, buffer: Symbol, items: tuple[Datum, ...], end: Span) -> n.Node:
    cur = Cursor(items, end)
    isa = _isa(cur)
    return n.BufferTest(_section_span(marker, items), buffer, isa, _slot_tests(cur, True, True))


def _buffer_query(marker: Symbol, buffer: Symbol, items: tuple[Datum, ...], end: Span) -> n.Node:
    cur = Cursor(items, end)
    return n.BufferQuery(_section_span(marker, items), buffer, _slot_tests(cur, True))


def _modify(marker: Symbol, buffer: Symbol, items: tuple[Datum, ...], end: Span) -> n.Node:
    cur = Cursor(items, end)
    _isa(cur)  # ACT-R 7 accepts and ignores isa in a modification
    return n.Modify(_section_span(marker, items), buffer, _slot_tests(cur, False, True))


def _request(marker: Symbol, buffer: Symbol, items: tuple[Datum, ...], end: Span) -> n.Node:
    span = _section_span(marker, items)
    if _names_a_chunk(items):
        assert isinstance(items[0], Symbol)
        return n.Request(span, buffer, None, [], chunk=items[0])
    # An !output! may stand among a request's slots, as real models write it.
    outputs, rest, i = [], [], 0
    while i < len(items):
        item = items[i]
        if isinstance(item, Symbol) and item.name == "!OUTPUT!":
            if i + 1 >= len(items):
                raise ShapeError(end, "missing the value of !output!")
            outputs.append(n.Output(item.span, items[i + 1]))
            i += 2
            continue
        rest.append(item)
        i += 1
    cur = Cursor(tuple(rest), end)
    isa = _isa(cur)
    return n.Request(span, buffer, isa, _slot_tests(cur, True, True), outputs=outputs)


def _clear(marker: Symbol, buffer: Symbol, items: tuple[Datum, ...], end: Span) -> n.Node:
    if items:
        raise ShapeError(items[0].span, f"a clear (-{buffer.text}>) takes nothing after it, found {describe(items[0])}")
    return n.Clear(marker.span, buffer)


def _mod_request(marker: Symbol, buffer: Symbol, items: tuple[Datum, ...], end: Span) -> n.Node:
    cur = Cursor(items, end)
    _isa(cur)  # as in a modification
    return n.ModRequest(_section_span(marker, items), buffer, _slot_tests(cur, False, True))


def _names_a_chunk(items: tuple[Datum, ...]) -> bool:
    """`@goal> =c` or `@goal> start`: a lone symbol (a slot would need a value) is a chunk."""
    return len(items) == 1 and isinstance(items[0], Symbol) and not items[0].name.startswith(":")


def _overwrite(marker: Symbol, buffer: Symbol, items: tuple[Datum, ...], end: Span) -> n.Node:
    span = _section_span(marker, items)
    if _names_a_chunk(items):
        assert isinstance(items[0], Symbol)
        return n.Overwrite(span, buffer, [], chunk=items[0])
    cur = Cursor(items, end)
    _isa(cur)
    return n.Overwrite(span, buffer, _slot_tests(cur, False, True))


# A section's node from its marker (=goal>), its buffer (GOAL), what follows it and where it ends.
SectionBuilder = Callable[[Symbol, Symbol, tuple[Datum, ...], Span], n.Node]
LHS_MARKERS: dict[str, SectionBuilder] = {"=": _buffer_test, "?": _buffer_query}
RHS_MARKERS: dict[str, SectionBuilder] = {"=": _modify, "+": _request, "-": _clear, "@": _overwrite,
                                           "*": _mod_request}


def _eval(bang: Symbol, items: tuple[Datum, ...], end: Span) -> n.Node:
    expr = match_all(Seq((("expr", AnyDatum("an expression")),)), items, end)["expr"]
    return n.EvalForm(bang.span, expr, safe=bang.name == "!SAFE-EVAL!")


def _bind(bang: Symbol, items: tuple[Datum, ...], end: Span) -> n.Node:
    found = match_all(Seq((("var", Sym("a variable (=name)", test=lambda s: s.is_variable)),
                           ("expr", AnyDatum("an expression")))), items, end)
    return n.BindForm(bang.span, found["var"], found["expr"], safe=bang.name == "!SAFE-BIND!")


def _output(bang: Symbol, items: tuple[Datum, ...], end: Span) -> n.Node:
    expr = match_all(Seq((("value", AnyDatum("a value to output")),)), items, end)["value"]
    return n.Output(bang.span, expr)


def _stop(bang: Symbol, items: tuple[Datum, ...], end: Span) -> n.Node:
    match_all(Seq(()), items, end)
    return n.Stop(bang.span)


# A command's node from its !command! symbol, what follows it and where it ends.
BangBuilder = Callable[[Symbol, tuple[Datum, ...], Span], n.Node]
# !safe-eval! and !safe-bind! act as !eval! and !bind! do; ACT-R only lets production
# compilation go on past them, and the checker refuses them with :epl.
LHS_BANGS: dict[str, BangBuilder] = {"!EVAL!": _eval, "!BIND!": _bind, "!SAFE-EVAL!": _eval, "!SAFE-BIND!": _bind}
RHS_BANGS: dict[str, BangBuilder] = {**LHS_BANGS, "!OUTPUT!": _output, "!STOP!": _stop}
UNSUPPORTED_BANGS = ("!MV-BIND!",)


def _is_marker(item: Datum) -> TypeGuard[Symbol]:
    """`=goal>`: a kind (= ? + - @) and a buffer name between it and `>`."""
    return (isinstance(item, Symbol) and len(item.name) > 2 and item.name[0] in "=?+-@*" and item.name.endswith(">")
            and not any(c in item.name[1:-1] for c in "=?+@*>"))


def _is_bang(item: Datum) -> TypeGuard[Symbol]:
    return isinstance(item, Symbol) and len(item.name) > 2 and item.name.startswith("!") and item.name.endswith("!")


def _sections(items: tuple[Datum, ...], end: Span, markers: dict[str, SectionBuilder],
              bangs: dict[str, BangBuilder], side: str, errors: list[Diagnostic]) -> list[n.Node]:
    out: list[n.Node] = []
    i = 0
    while i < len(items):
        head = items[i]
        j = i + 1
        in_request = "+" in markers and _is_marker(head) and head.name[0] == "+"
        while j < len(items) and not _is_marker(items[j]):
            bang = items[j]
            if _is_bang(bang):
                # `!output! value` followed by more slots stands inside a request's slot list.
                if not (in_request and bang.name == "!OUTPUT!" and j + 2 < len(items)
                        and all(not _is_marker(x) and not _is_bang(x) for x in items[j + 1:j + 3])):
                    break
                j += 1
            j += 1
        body = items[i + 1:j]
        section_end = items[j].span if j < len(items) else end
        try:
            if _is_marker(head):
                kind = head.name[0]
                if kind not in markers:
                    raise ShapeError(head.span, f"{head.text} cannot stand on the {side} of a production")
                buffer = Symbol(head.name[1:-1], head.text[1:-1], head.span)
                out.append(markers[kind](head, buffer, body, section_end))
            elif _is_bang(head):
                if head.name in UNSUPPORTED_BANGS:
                    raise ShapeError(head.span, f"{head.text} is not supported (no multiple values); use !bind! once per variable")
                if head.name not in bangs:
                    raise ShapeError(head.span, f"{head.text} cannot stand on the {side} of a production")
                out.append(bangs[head.name](head, body, section_end))
            else:
                raise ShapeError(head.span, f"expected a buffer test (=buffer>, ?buffer>) or !command! on the {side}, found {describe(head)}"
                                 if side == "left-hand side" else
                                 f"expected a buffer action (=buffer>, +buffer>, -buffer>, @buffer>, *buffer>) or !command! on the {side}, found {describe(head)}")
        except ShapeError as error:
            errors.append(Diagnostic(error.span, error.message))
        i = j
    return out


def _production(lst: SList, errors: list[Diagnostic]) -> n.Production | None:
    items = lst.items[1:]
    end = list_end(lst)
    if not items or not isinstance(items[0], Symbol) or _is_marker(items[0]):
        found = describe(items[0]) if items else "nothing"
        errors.append(Diagnostic(items[0].span if items else end, f"expected a production name, found {found}"))
        return None
    name, rest = items[0], items[1:]
    doc = None
    if rest and isinstance(rest[0], String):
        doc, rest = rest[0], rest[1:]
    arrows = [k for k, item in enumerate(rest) if isinstance(item, Symbol) and item.name == "==>"]
    if len(arrows) != 1:
        where = rest[arrows[1]].span if len(arrows) > 1 else end
        errors.append(Diagnostic(where, f"production {name.text} needs exactly one ==>, found {len(arrows)}"))
        return None
    arrow = arrows[0]
    arrow_span = rest[arrow].span
    lhs = _sections(rest[:arrow], arrow_span, LHS_MARKERS, LHS_BANGS, "left-hand side", errors)
    rhs = _sections(rest[arrow + 1:], end, RHS_MARKERS, RHS_BANGS, "right-hand side", errors)
    return n.Production(lst.span, name, doc, lhs, rhs)


# ---- model command shapes ---------------------------------------------------------------

SLOT_SPEC: Pattern[Symbol | dict[str, Any]] = Alt(
    (Sym("a slot name"), ListOf(Seq((("name", NAME), ("default", AnyDatum("a default value")))), "a (slot default) list")),
    "a slot name")
CHUNK_TYPE_NAME: Pattern[Symbol | dict[str, Any]] = Alt(
    (NAME, ListOf(Seq((("name", NAME), ("options", Many(AnyDatum())))), "(name (:include parent))")),
    "a chunk-type name")
CHUNK_DEF: Of[SList | Symbol] = Of((SList, Symbol), "a chunk definition (name isa type slot value ...) or a chunk name")
PARAM_LIST = Many(AnyDatum())
BASE_LEVEL = ListOf(Seq((("chunk", NAME), ("value", NUMBER), ("creation", Opt(NUMBER)))), "(chunk level [creation-time])")
SIMILARITY = ListOf(Seq((("a", NAME), ("b", NAME), ("value", NUMBER))), "(chunk chunk similarity)")


def _slot_spec(found: Symbol | dict[str, Any]) -> n.SlotSpec:
    if isinstance(found, Symbol):
        return n.SlotSpec(found.span, found)
    return n.SlotSpec(found["_span"], found["name"], found["default"])


def _chunk_type(found: dict[str, Any], span: Span) -> n.Node:
    head = found["name"]
    parent = None
    if isinstance(head, dict):
        name = head["name"]
        options = head["options"]
        k = 0
        while k < len(options):
            option = options[k]
            if isinstance(option, SList) and option.head() == ":INCLUDE" and len(option.items) == 2 \
                    and isinstance(option.items[1], Symbol):
                parent = option.items[1]
                k += 1
            elif isinstance(option, Symbol) and option.name == ":INCLUDE" and k + 1 < len(options) \
                    and isinstance(options[k + 1], Symbol):
                parent = options[k + 1]
                k += 2
            else:
                raise ShapeError(option.span, f"expected (:include parent), found {describe(option)}")
    else:
        name = head
    return n.ChunkType(span, name, parent, [_slot_spec(s) for s in found["slots"]])


def chunk_def(items: tuple[Datum, ...], span: Span, end: Span, named: bool = True) -> n.ChunkDef:
    """`(name isa type slot value ...)`, `(name slot value ...)` or `(isa type ...)`; a spec that
    is not `named` (set-buffer-chunk's) is `(slot value ...)` or `(isa type slot value ...)` only."""
    cur = Cursor(items, end)
    name = None
    first = cur.peek()
    if named and isinstance(first, Symbol) and first.name != "ISA":
        cur.take("a chunk name")
        name = first
    elif first is not None and not isinstance(first, Symbol):
        raise ShapeError(first.span, f"expected a chunk name, found {describe(first)}")
    isa = _isa(cur)
    rest = cur.items[cur.i:]
    if len(rest) == 1:
        raise ShapeError(rest[0].span, f"slot {describe(rest[0])} has no value")
    slots = [n.SlotValue(t.span, t.slot, t.value) for t in _slot_tests(cur, False)]
    return n.ChunkDef(span, name, isa, slots)


def _chunks(found: list[SList | Symbol], span: Span) -> list[n.ChunkDef]:
    # as ACT-R's define-chunks: bare names (chunks with no slots) or definitions, one kind per form
    if len({type(c) for c in found}) > 1:
        raise ShapeError(span, "chunk definitions must be all lists or all names, as ACT-R's define-chunks takes them")
    return [n.ChunkDef(c.span, c, None, []) if isinstance(c, Symbol) else chunk_def(c.items, c.span, list_end(c))
            for c in found]


def _params(items: list[Datum], span: Span, what: str) -> list[n.Param]:
    if len(items) % 2:
        raise ShapeError(items[-1].span, f"{what}: parameter {describe(items[-1])} has no value")
    params = []
    for key, value in zip(items[::2], items[1::2]):
        if not _is_keyword(key):
            raise ShapeError(key.span, f"expected a :parameter name, found {describe(key)}")
        params.append(n.Param(key.span, key, value))
    return params


def _spp(found: list[Datum], span: Span) -> n.Node:
    if found and all(isinstance(x, SList) for x in found):
        raise ShapeError(found[0].span, "write one spp per production: (spp name :param value ...)")
    productions = []
    k = 0
    while k < len(found) and not _is_keyword(found[k]):
        item = found[k]
        if isinstance(item, Symbol):
            productions.append(item)
        elif isinstance(item, SList) and _all_symbols(item.items):
            productions.extend(item.items)
        else:
            raise ShapeError(item.span, f"expected a production name, found {describe(item)}")
        k += 1
    params = _params(found[k:], span, "spp")
    if not params:
        raise ShapeError(span, "spp sets no parameter: (spp production :u 10)")
    return n.Spp(span, productions, params)


@dataclass
class LispChunk(Pattern[tuple[Symbol | None, n.ChunkDef | None]]):
    """A chunk as a model's Lisp hands one to ACT-R's commands: `'name`, `(car (define-chunks
    spec))` (a chunk made on the spot) or, where `specs` allows, a `'(slot value ...)` spec."""

    specs: bool = False
    expected: str = "a chunk: 'name or (car (define-chunks (isa type ...)))"

    def match(self, cur: Cursor) -> tuple[Symbol | None, n.ChunkDef | None]:
        item = cur.take(self.expected)
        if isinstance(item, Quote) and isinstance(item.datum, Symbol):
            return item.datum, None
        if isinstance(item, Quote) and isinstance(item.datum, SList) and self.specs:
            return None, chunk_def(item.datum.items, item.datum.span, list_end(item.datum), named=False)
        if isinstance(item, SList) and item.head() in ("CAR", "FIRST") and len(item.items) == 2:
            inner = item.items[1]
            if isinstance(inner, SList) and inner.head() == "DEFINE-CHUNKS" and len(inner.items) == 2 \
                    and isinstance(inner.items[1], SList):
                spec = inner.items[1]
                return None, chunk_def(spec.items, spec.span, list_end(spec))
        raise ShapeError(item.span, f"expected {self.expected}, found {describe(item)}")


QUOTED_NAME = Of((Quote,), "a quoted buffer name ('goal)")


def _quoted_buffer(found: Quote) -> Symbol:
    if not isinstance(found.datum, Symbol):
        raise ShapeError(found.span, f"expected a quoted buffer name ('goal), found {describe(found.datum)}")
    return found.datum


def _set_buffer_chunk(found: dict[str, Any], span: Span) -> n.Node:
    chunk, define = found["chunk"]
    return n.SetBufferChunk(span, _quoted_buffer(found["buffer"]), chunk, define, focus=False)


def _goal_focus_fct(found: dict[str, Any], span: Span) -> n.Node:
    chunk, define = found["chunk"]
    return n.SetBufferChunk(span, Symbol("GOAL", "goal", span), chunk, define, focus=True)


SCHEDULE_KEYS: dict[str, Pattern[Any]] = {key: AnyDatum() for key in (":params", ":module", ":priority", ":output", ":details",
                                              ":time-in-ms", ":maintenance")}


def _quoted_symbol(datum: Datum, what: str, allowed: tuple[str, ...] = ()) -> str:
    """A symbol as Lisp code gives one: 'name (or name itself where it evaluates to itself)."""
    sym = datum.datum if isinstance(datum, Quote) else datum
    if not isinstance(sym, Symbol) or (allowed and sym.name not in allowed):
        raise ShapeError(datum.span, f"expected {what}, found {describe(sym)}")
    return sym.name


def _flag(keys: dict[str, tuple[Symbol, Any]], key: str) -> bool:
    if key not in keys:
        return False
    return _quoted_symbol(keys[key][1], "t or nil", ("T", "NIL")) == "T"


def _schedule_event(found: dict[str, Any], span: Span) -> n.Node:
    action, keys = found["action"], found["keys"]
    if isinstance(action, Quote):
        _quoted_symbol(action, "a quoted function name")
        action = action.datum
    params = keys[":params"][1] if ":params" in keys else None
    if isinstance(params, Quote) and isinstance(params.datum, SList):
        params = params.datum
    elif params is not None and _quoted_symbol(params, "a quoted list of parameters '(value ...)", ("NIL",)) == "NIL":
        params = None
    priority: int | float | str = 0
    if ":priority" in keys:
        value = keys[":priority"][1]
        priority = value.value if isinstance(value, Number) else \
            _quoted_symbol(value, "a number, :max or :min", (":MAX", ":MIN"))[1:]
    output: str | None = "LOW"
    if ":output" in keys:
        level = _quoted_symbol(keys[":output"][1], "t, nil, low, medium or high", ("T", "NIL", "LOW", "MEDIUM", "HIGH"))
        output = None if level == "NIL" else "LOW" if level == "T" else level
    details = keys[":details"][1] if ":details" in keys else None
    if details is not None and not isinstance(details, String):
        raise ShapeError(details.span, f"expected a string of details, found {describe(details)}")
    module = _quoted_symbol(keys[":module"][1], "a quoted module name") if ":module" in keys else "NONE"
    return n.ScheduleEvent(span, found["time"], action, params, module, priority, output,
                           details.value if details is not None else None, _flag(keys, ":time-in-ms"),
                           _flag(keys, ":maintenance"))


def _features(found: list[Datum], span: Span) -> n.Node:
    features = []
    for item in found:
        if not (isinstance(item, Quote) and isinstance(item.datum, SList)):
            raise ShapeError(item.span, f"expected a quoted feature list '(slot value ...), found {describe(item)}")
        features.append(item.datum)
    return n.VisiconFeatures(span, features)


def _visloc_default(found: list[Datum], span: Span) -> n.Node:
    return n.SetVislocDefault(span, _slot_tests(Cursor(tuple(found), span), True))
def _device_strings(datum: Datum) -> tuple[Datum, ...]:
    """The items of '(...), (quote (...)) or (list ...): how Lisp files write a device list."""
    if isinstance(datum, Quote):
        return datum.datum.items if isinstance(datum.datum, SList) else ()
    if isinstance(datum, SList) and datum.head() == "QUOTE" and len(datum.items) == 2:
        return _device_strings(Quote(datum.items[1], datum.span))
    if isinstance(datum, SList) and datum.head() == "LIST":
        return datum.items[1:]
    return ()


def _install_device(found: dict[str, Any], span: Span) -> n.Node:
    given = found["devices"]
    if isinstance(given, Symbol) or (isinstance(given, SList) and given.head() not in ("QUOTE", "LIST")):
        # a device list the model's Lisp computes (`(install-device *window*)`): called where it stands
        return n.ModelCall(span, SList((Symbol("INSTALL-DEVICE", "install-device", span), given), span))
    items = _device_strings(given)
    if not 2 <= len(items) <= 3 or not all(isinstance(item, String) for item in items):
        raise ShapeError(given.span, "a device list is two or three strings: '(\"interface\" \"device\" [\"detail\"])")
    return n.InstallDevice(span, [item for item in items if isinstance(item, String)])


MODEL_FORMS: dict[str, AnyForm] = {
    "SGP": Form(PARAM_LIST, lambda f, s: n.Sgp(s, _params(f, s, "sgp")), "(sgp :name value ...)"),
    "SPP": Form(PARAM_LIST, _spp, "(spp production :name value ...)"),
    "CHUNK-TYPE": Form(Seq((("name", CHUNK_TYPE_NAME), ("slots", Many(SLOT_SPEC)))), _chunk_type,
                       "(chunk-type name slot ...)"),
    "ADD-DM": Form(Many(CHUNK_DEF), lambda f, s: n.AddDm(s, _chunks(f, s)), "(add-dm (name isa type slot value ...) ...)"),
    "DEFINE-CHUNKS": Form(Many(CHUNK_DEF), lambda f, s: n.DefineChunks(s, _chunks(f, s)), "(define-chunks (name ...) ...)"),
    "GOAL-FOCUS": Form(Seq((("chunk", NAME),)), lambda f, s: n.GoalFocus(s, f["chunk"]), "(goal-focus chunk)"),
    "GOAL-FOCUS-FCT": Form(Seq((("chunk", LispChunk()),)), _goal_focus_fct,
                           "(goal-focus-fct 'chunk) or (goal-focus-fct (car (define-chunks (isa type ...))))"),
    "SET-BUFFER-CHUNK": Form(Seq((("buffer", QUOTED_NAME), ("chunk", LispChunk(specs=True)))), _set_buffer_chunk,
                             "(set-buffer-chunk 'buffer 'chunk), with (car (define-chunks spec)) or '(slot value ...) "
                             "for the chunk"),
    "SCHEDULE-EVENT": Form(Seq((("time", NUMBER), ("action", Of((String, Quote), "a command's name or 'function")),
                                ("keys", Keywords(SCHEDULE_KEYS)))), _schedule_event,
                           "(schedule-event time \"command\" {:params '(value ...)} {:module 'name} {:priority n} "
                           "{:output level} {:details \"text\"} {:time-in-ms t} {:maintenance t})"),
    "DECLARE-BUFFER-USAGE": Form(Seq((("buffer", NAME), ("type", NAME), ("slots", Many(NAME, least=1)))),
                                 lambda f, s: n.DeclareBufferUsage(s, f["buffer"], f["type"], f["slots"]),
                                 "(declare-buffer-usage buffer chunk-type slot ...) or ... chunk-type :all"),
    "INSTALL-DEVICE": Form(Seq((("devices", AnyDatum("a device list")),)), _install_device,
                           "(install-device '(\"interface\" \"device\" [\"detail\"]))"),
    "SET-BASE-LEVELS": Form(Many(BASE_LEVEL), lambda f, s: n.SetBaseLevels(
        s, [n.BaseLevel(e["_span"], e["chunk"], e["value"], e["creation"]) for e in f]), "(set-base-levels (chunk level [time]) ...)"),
    "SET-ALL-BASE-LEVELS": Form(Seq((("value", NUMBER), ("creation", Opt(NUMBER)))), lambda f, s: n.SetAllBaseLevels(
        s, f["value"], f["creation"]), "(set-all-base-levels level [time])"),
    "SET-SIMILARITIES": Form(Many(SIMILARITY), lambda f, s: n.SetSimilarities(
        s, [n.Similarity(e["_span"], e["a"], e["b"], e["value"]) for e in f]), "(set-similarities (a b value) ...)"),
    "ADD-VISICON-FEATURES": Form(Many(AnyDatum()), _features, "(add-visicon-features '(slot value ...) ...)"),
    "SET-VISLOC-DEFAULT": Form(PARAM_LIST, _visloc_default, "(set-visloc-default {modifier} slot value ...)"),
    "DELETE-ALL-VISICON-FEATURES": Form(Seq(()), lambda f, s: n.DeleteAllVisiconFeatures(s),
                                        "(delete-all-visicon-features)"),
}

# ACT-R commands of the model's modules that a model may call among its commands, as Lisp calls
# (install-device ...); the compiler names them (ruletables.lisp_forms.MODEL_COMMANDS).
MODEL_CALLS: set[str] = set()

# Lisp that ACT-R files carry around a model and that changes nothing the model can see.
SKIPPED_TOPLEVEL = ("IN-PACKAGE",)


def _model_item(lst: SList, errors: list[Diagnostic]) -> n.Node | None:
    operator = lst.operator()
    if operator is not None and operator.name in ("P", "P*"):
        return _production(lst, errors)
    form = MODEL_FORMS.get(operator.name) if operator is not None else None
    if form is None and operator is not None and operator.name in MODEL_CALLS:
        return n.ModelCall(lst.span, lst)
    if operator is None or form is None:
        what = describe(lst.items[0]) if lst.items else "an empty list"
        known = ", ".join(sorted(k.lower() for k in MODEL_FORMS) + ["p"])
        errors.append(Diagnostic(lst.items[0].span if lst.items else lst.span,
                                 f"unknown model command {what} (known: {known})"))
        return None
    return build_form(form, operator, lst, errors)


def build_form(form: AnyForm, operator: Symbol, lst: SList, errors: list[Diagnostic]) -> n.Node | None:
    """`lst` shaped by `form`, the form its `operator` names; None when it is malformed (reported)."""
    try:
        return form.shape(lst)
    except ShapeError as error:
        errors.append(Diagnostic(error.span, f"{error.message} in {operator.text}; the form is {form.doc}"))
        return None


def _define_model(lst: SList, errors: list[Diagnostic]) -> n.Node | None:
    name = lst.items[1] if len(lst.items) > 1 else None
    if not isinstance(name, Symbol):
        where = name.span if name is not None else list_end(lst)
        errors.append(Diagnostic(where, "expected a model name after define-model"))
        return None
    items = []
    extends, rest = _extends(lst.items[2:], errors)
    for item in rest:
        if not isinstance(item, SList):
            errors.append(Diagnostic(item.span, f"expected a model command in define-model, found {describe(item)}"))
            continue
        node = _model_item(item, errors)
        if node is not None:
            items.append(node)
    return n.Model(lst.span, name, items, extends)


EXTENDS = Seq((("key", Sym(":extends", names=(":EXTENDS",))), ("library", NAME)))


def _extends(items: tuple[Datum, ...], errors: list[Diagnostic]) -> tuple[Symbol | None, tuple[Datum, ...]]:
    """`(:extends NAME)` as a model's first item: the library model it builds on."""
    first = items[0] if items else None
    if not (isinstance(first, SList) and (first.head() or "").startswith(":")):
        return None, items
    try:
        found = match_all(EXTENDS, first.items, list_end(first))
    except ShapeError as error:
        errors.append(Diagnostic(error.span, f"{error.message}; a model extends a library as (:extends NAME)"))
        return None, items[1:]
    return found["library"], items[1:]


# Top-level forms other modules add (domain and protocol forms), by head symbol.
TOPLEVEL_FORMS: dict[str, AnyForm] = {}


def _toplevel(lst: SList, errors: list[Diagnostic], warnings: list[Diagnostic]) -> n.Node | None:
    head = lst.head()
    if head == "CLEAR-ALL":
        if len(lst.items) > 1:
            errors.append(Diagnostic(lst.items[1].span, f"(clear-all) takes no arguments, found {describe(lst.items[1])}"))
        return n.ClearAll(lst.span)
    if head == "DEFINE-MODEL":
        return _define_model(lst, errors)
    operator = lst.operator()
    if operator is not None and operator.name in SKIPPED_TOPLEVEL:
        warnings.append(Diagnostic(lst.span, f"skipped top-level ({operator.text} ...): it changes nothing a model can see",
                                   severity="warning"))
        return n.Skipped(lst.span, operator.name.lower())
    form = TOPLEVEL_FORMS.get(head or "")
    if form is None and operator is not None:
        # Lisp around the model (defun, setq ...): the compiler checks it against the subset
        return n.LispForm(lst.span, lst)
    if operator is None or form is None:
        what = describe(lst.items[0]) if lst.items else "an empty list"
        errors.append(Diagnostic(lst.items[0].span if lst.items else lst.span,
                                 f"unknown top-level form {what}{unknown_hint(head)}"))
        return None
    return build_form(form, operator, lst, errors)


def unknown_hint(head: str | None) -> str:
    """"; did you mean X?" for a top-level head close to a known one, else nothing."""
    known = ["CLEAR-ALL", "DEFINE-MODEL", *TOPLEVEL_FORMS]
    close = difflib.get_close_matches(head or "", known, n=1)
    return f"; did you mean {close[0].lower()}?" if close else ""


def parse(text: str, file: str = "<string>") -> tuple[n.ModelFile, list[Diagnostic]]:
    """Read and shape a whole file.

    Syntax errors raise DiagnosticError (nothing can be shaped without the data), except forms
    left open at the end, which are closed there and reported with the rest. Shape errors and
    warnings are returned beside the forms that did shape, so that later checks still run over
    the rest of the file and one pass reports every error.
    """
    data, diagnostics = read_recovering(text, file)
    warnings: list[Diagnostic] = []
    items = []
    for datum in data:
        if not isinstance(datum, SList):
            diagnostics.append(Diagnostic(datum.span, f"expected a form at top level, found {describe(datum)}"))
            continue
        node = _toplevel(datum, diagnostics, warnings)
        if node is not None:
            items.append(node)
    end = data[-1].span if data else Span.point(file, 1, 1)
    return n.ModelFile(Span(file, 1, 1, end.end_line, end.end_column), file, items), diagnostics + warnings
