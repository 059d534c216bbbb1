"""The procedural module: productions matched against the buffers, one firing per cycle.

Each production of the tables is compiled once into plain lists the matcher walks without
interpreting the table again: per tested buffer its constant tests and first bindings, then
the tests that compare against bound variables, the queries, and the LHS `!eval!`/`!bind!`.

Conflict resolution does not try every production: a production with a constant `=` test is
filed under its first one, (buffer, slot) → value → productions, so one dict lookup per
(buffer, slot) finds the only productions that can match the chunk there.

The cycle, with ACT-R's events and priorities:
conflict resolution (MIN) → PRODUCTION-SELECTED (MAX) and its BUFFER-READ-ACTION /
QUERY-BUFFER-ACTION in LHS order → `:dat` later PRODUCTION-FIRED, which runs the !eval!,
!bind! and !output! actions at once and schedules MOD-BUFFER-CHUNK (100), OVERWRITE (90),
MODULE-REQUEST (50) and CLEAR-BUFFER (10: explicit clears, then strict harvesting, then the
clear each request implies) → conflict resolution again (MIN). With nothing to fire,
conflict resolution waits for the next change. Equal utilities go, as in ACT-R 7.27, to the
production tested last (source order), or to a random one of them with `:er t`.
"""
from __future__ import annotations

import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from typing import Any

from runtime.engine import lisp
from runtime.engine.actr_random import single
from runtime.engine.buffers import Buffer, harvested
from runtime.engine.compilation import Compilation, production_text
from runtime.engine.conflict_set import instantiation_text, parameters_text
from runtime.engine.errors import LispError, ModuleError, ProductionError
from runtime.engine.module import Module, Request, default_tests
from runtime.engine.scheduler import MAX, MIN, Event, Waiting, seconds_to_ms
from runtime.engine.slot_equality import slot_equal, slot_key
from runtime.engine.slotmath import compare
from ruletables.codec import is_tagged, is_var, slot_variable
from ruletables.schema import Action, ActionKind, CommandName, Condition, ConditionKind, ProductionTable

Bindings = dict[str, Any]
Step = Callable[[Bindings], object]  # one RHS action, its constants and variables sorted out once


def _bound(p: Production, b: Bindings, var: str) -> Any:
    try:
        return b[var]
    except KeyError as exc:
        raise ProductionError(f"{p.where}: production {p.name}: variable ={var.lower()} is not bound",
                              p.name) from exc


def _negated(value: Any) -> Any:
    """`- :param nil` means `:param t` and the other way round (ACT-R's request parameters)."""
    return True if value is None else None if value is True else value


def _split1(value: Any) -> tuple[Any, str | None]:
    """(constant, None) or (None, variable name)."""
    return (None, value[1]) if is_var(value) else (value, None)


def _split(pairs) -> tuple[tuple[str, Any, str | None, str | None], ...]:
    return tuple((slot, *_split1(v), slot_variable(slot)) for slot, v in pairs)


def _slot_name(p: Production, b: Bindings, slot: str, var: str | None) -> str:
    return slot if var is None else _bound(p, b, var)


def _resolve(p: Production, items: tuple[tuple[str, Any, str | None, str | None], ...], b: Bindings) -> tuple:
    return tuple((_slot_name(p, b, slot, sv), value if var is None else _bound(p, b, var))
                 for slot, value, var, sv in items)


_CODE = (ActionKind.EVAL, ActionKind.BIND, ActionKind.OUTPUT)

# The slot names Lisp ACT-R 7.27 has before a model defines any (its modules' chunk-types).
ACTR_SLOTS = frozenset(
    "NAME CLEAR STATE BUFFER ERROR ONSET OFFSET DURATION PITCH KIND LOCATION ID SET-AUDLOC-DEFAULT CONTENT EVENT "
    "ACTION SLOTS RESULT SIMPLE CMD STYLE HAND FINGER R THETA OBJECT LOC KEY TO-KEY OFFSETS STRING SPEAK SUBVOCALIZE "
    "TICKS SCREEN-POS VALUE STATUS COLOR HEIGHT WIDTH TEXT OVAL LINE END1-X END1-Y END2-X END2-Y SCREEN-X SCREEN-Y "
    "DISTANCE SIZE SET-VISLOC-DEFAULT SCALE PHRASE! OBJECTS WORDS COLORS LEFT RIGHT EMPTY-SPACE RECENTLY-RETRIEVED "
    "MP-VALUE RT-VALUE SCENE-CHANGE-VALUE SCENE-CHANGE MODALITY PREPARATION EXECUTION PROCESSOR LAST-COMMAND "
    "ATTENDED NEAREST CENTER FINISHED".split())
_ASKS = (ActionKind.REQUEST, ActionKind.REQUEST_CHUNK, ActionKind.MOD_REQUEST)


def _order(p: Production) -> int:
    return p.order


@dataclass(eq=False)
class _BufferMatch:
    buffer: Buffer
    var: str
    equal: list[tuple[str, Any]]  # constant `=` tests
    other: list[tuple[str, str, Any]]  # constant tests with other operators
    binds: list[tuple[str, str]]  # (slot, variable) first bindings


@dataclass(frozen=True)
class _DynamicTest:
    """A test of a slot a variable names, made once that variable is bound: it binds its value's
    variable (`binding`) when it is the first to, or compares with a constant or a bound variable."""

    buffer: Buffer
    op: str
    slot_var: str
    value: Any
    var: str | None
    binding: str | None


@dataclass(eq=False)
class Production:
    name: str
    order: int
    where: str
    lhs: tuple[Condition, ...]
    rhs: tuple[Action, ...]
    matches: list[_BufferMatch]
    var_tests: list[tuple[Buffer, str, str, str]]  # (buffer, op, slot, variable)
    dynamic: list[_DynamicTest]  # in an order where each slot's variable is bound before it
    lhs_queries: list[tuple[str, str, str, Any]]  # (buffer, op, query, value), as written
    lhs_code: list[Condition]  # !eval! / !bind! conditions, in order
    lhs_reads: list[tuple[str, str]]  # ("BUFFER-READ-ACTION" | "QUERY-BUFFER-ACTION", buffer), LHS order
    tested: list[str]
    kept: set[str]
    key: tuple[str, str, Any] | None  # (buffer, slot, value) it is filed under
    requested: list[str]  # buffers of +requests without an explicit -clear, in RHS order
    unqueried: list[str]  # buffers of + and * requests the LHS does not query, in RHS order
    harvest: list[str] = field(default_factory=list)
    # the LHS's queries and reads, with ACT-R's implicit `?buffer> state free` for `unqueried`
    queries: list[tuple[str, str, str, Any]] = field(default_factory=list)
    reads: list[tuple[str, str]] = field(default_factory=list)
    steps: list[Step] = field(default_factory=list)
    utility: float = 0.0
    # false until spp :u or the first run sets it: ACT-R's default is the :iu in force when first used
    utility_settled: bool = False
    reward: float | int | None = None
    action_time: float | None = None
    fixed: bool = False  # :fixed-utility — utility learning leaves it alone
    doc: str | None = None
    last_utility: float | None = None  # its utility (noise included) when it last matched
    partials: list | None = None  # its partial matches (:ppm) when it was last matched
    # (module, buffer) of each +request whose module asks to hear of it at selection (ACT-R's module warning)
    warned: list[tuple[Module, str]] = field(default_factory=list)


class Procedural(Module):
    name = "PROCEDURAL"

    def __init__(self) -> None:
        super().__init__()
        self.productions: list[Production] = []
        self._by_name: dict[str, Production] = {}
        self._keyed: list[tuple[Buffer, str, dict[Any, list[Production]]]] = []
        self._unkeyed: list[Production] = []
        self._waiting: Waiting | None = None  # conflict resolution waiting for a change
        self._due: Event | None = None  # conflict resolution scheduled after a firing
        self._fired_since_reward: list[tuple[Production, int]] = []
        self.disabled: set[str] = set()  # production names pdisable took out of conflict resolution
        self.firings = 0  # productions fired since reset, for statistics
        self.definition_warnings: list[str] = []  # what ACT-R warns of as it defines the productions
        self.last_fired: Production | None = None  # for fault reports: what ran last
        # who hears of each trigger-reward (innerspeech serve: the clients monitoring it)
        self.reward_listeners: list[Callable[[Any], None]] = []
        self._lhs_trace = True
        self._ppm: float | None = None  # :ppm, as the run found it
        self._rhs_high: str | None = "high"
        self._rhs_medium: str | None = "medium"
        self.compilation = Compilation(self)
        # the slot names defined; a slot a variable names extends them as the production fires (ACT-R's
        # extend-possible-slots), afresh at each reset as ACT-R defines the model afresh
        self._defined_slots: frozenset[str] = frozenset()
        self.slot_names: set[str] = set()
        self._user_productions = 0  # the model's own; the ones after them production compilation made

    # ------------------------------------------------------------------ building

    def load(self, tables: tuple[ProductionTable, ...]) -> None:
        self.productions = [self._compile(i, p) for i, p in enumerate(tables)]
        self._user_productions = len(self.productions)
        known = self._known_slots()
        self.definition_warnings = _undefined_slot_warnings(tables, known)  # known gains the productions' slots
        self._defined_slots = frozenset(known)
        for p in self.productions:
            p.steps = self._compile_rhs(p)
        self._index()

    def _index(self) -> None:
        self._by_name = {p.name: p for p in self.productions}
        groups: dict[tuple[str, str], dict[Any, list[Production]]] = {}
        self._unkeyed = []
        for p in self.productions:
            if p.key is None:
                self._unkeyed.append(p)
            else:
                buffer, slot, value = p.key
                groups.setdefault((buffer, slot), {}).setdefault(slot_key(value), []).append(p)
        # with a single (buffer, slot) key — usually the goal's state — each value's candidate
        # list is merged with the unkeyed productions once, here, instead of at every cycle
        self._keyed = [(self.model.buffers[b], slot,
                        {v: sorted(ps + self._unkeyed, key=_order) if len(groups) == 1 else ps
                         for v, ps in table.items()})
                       for (b, slot), table in groups.items()]

    def _known_slots(self) -> set[str]:
        """The slots defined before the productions: ACT-R's, the model's chunk-types' and chunks',
        and those of this project's own modules."""
        model = self.model
        known = set(ACTR_SLOTS)
        known.update(slot for info in model.chunk_types.values() for slot in info["slots"])
        known.update(slot for m in model.modules.values() for slot in m.slots)
        for name, args, _ in model.tables.get("COMMANDS", ()):
            if name in (CommandName.ADD_DM, CommandName.DEFINE_CHUNKS):
                known.update(slot for spec in args for slot, _ in spec["slots"])
        return known

    def _compile(self, order: int, table: ProductionTable) -> Production:
        where = self.model.where(table.get("loc"))
        table = {**table, "lhs": tuple(self._with_type_defaults(c) for c in table["lhs"])}
        lhs = _Lhs(self, table["name"], where)
        for cond in table["lhs"]:
            handler = _CONDITIONS.get(cond["kind"])
            if handler is None:
                raise ProductionError(f"{where}: unknown condition kind {cond['kind']!r}")
            handler(lhs, cond)
        dynamic = _order_dynamic(lhs, where, table["name"])
        for buffer, op, slot, var in lhs.var_tests:
            if var not in lhs.bound:
                raise ProductionError(f"{where}: production {table['name']}: variable ={var.lower()} "
                                      f"is tested but never bound")
        # any RHS action on a buffer (even -buffer>) exempts it from strict harvesting
        kept = {a["buffer"] for a in table["rhs"] if "buffer" in a}
        for a in table["rhs"]:
            if "buffer" in a:
                self._buffer(a["buffer"], where)
        key = next(((m.var, slot, value) for m in lhs.matches for slot, value in m.equal), None)
        cleared = {a["buffer"] for a in table["rhs"] if a["kind"] == ActionKind.CLEAR}
        requested = list(dict.fromkeys(a["buffer"] for a in table["rhs"]
                                       if a["kind"] in (ActionKind.REQUEST, ActionKind.REQUEST_CHUNK)
                                       and a["buffer"] not in cleared))
        queried = {q[0] for q in lhs.queries}
        unqueried = list(dict.fromkeys(a["buffer"] for a in table["rhs"] if a["kind"] in _ASKS
                                       and a["buffer"] not in queried))
        warned = [(module, buffer) for buffer in dict.fromkeys(
                      a["buffer"] for a in table["rhs"] if a["kind"] in (ActionKind.REQUEST, ActionKind.REQUEST_CHUNK))
                  if (module := self.model.buffers[buffer].module).warned_on_selection]
        return Production(table["name"], order, where, table["lhs"], table["rhs"], lhs.matches, lhs.var_tests,
                          dynamic, lhs.queries, lhs.code, lhs.reads, lhs.tested, kept, key, requested, unqueried,
                          queries=list(lhs.queries), reads=list(lhs.reads), doc=table.get("doc"), warned=warned)

    def _buffer(self, name: str, where: str) -> Buffer:
        if name not in self.model.buffers:
            raise ProductionError(f"{where}: no module provides the buffer {name}")
        return self.model.buffers[name]

    def reset(self) -> None:
        super().reset()
        self._waiting = None
        self._due = None
        self._fired_since_reward = []
        self.firings = 0
        self.last_fired = None
        self.disabled.clear()  # ACT-R's reset defines the productions afresh, all enabled
        self.slot_names = set(self._defined_slots)
        if len(self.productions) > self._user_productions:  # … and only the model's own
            del self.productions[self._user_productions:]
            self._index()
        for p in self.productions:
            p.utility_settled = False
            p.reward = None
            p.action_time = None
            p.fixed = False
            p.last_utility = None
        self.compilation.reset()
        # ACT-R's reset schedules the first conflict resolution, so a model whose buffers start
        # empty resolves once at the start too
        self._due = self.schedule_ms(0, self.conflict_resolution, details="CONFLICT-RESOLUTION", priority=MIN,
                                     output="medium", maintenance=True)

    def find(self, name: str) -> Production | None:
        return self._by_name.get(name)

    def production(self, name: str) -> Production:
        try:
            return self._by_name[name]
        except KeyError as exc:
            raise ModuleError(f"no production named {name}") from exc

    def spp(self, name: str, params: tuple[tuple[str, Any], ...]) -> None:
        p = self.production(name)
        for key, value in params:
            if key in (":U", ":UTILITY"):
                p.utility, p.utility_settled = float(value), True
            elif key == ":REWARD":
                if not self.param(":UL"):  # ACT-R refuses it, with this warning
                    self.model.warn("PARAMETER REWARD CAN ONLY BE SET WHEN UL IS T.")
                    continue
                p.reward = value  # a number (kept as written, for the trace) or NIL
            elif key == ":AT":
                p.action_time = float(value)
            elif key == ":FIXED-UTILITY":
                p.fixed = value is True
            elif key == ":NAME":
                continue  # names the production spp applies to; nothing to set
            else:
                raise ModuleError(f"spp {name}: unknown production parameter {key}")

    # ------------------------------------------------------------------ matching

    def match(self, p: Production) -> Bindings | None:
        b: Bindings = {}
        aliases = self.model.chunks.aliases
        # with :ppm, an = test that fails may match partially: (buffer, slot, desired, real, similarity)
        partials: list[tuple[str, str, Any, Any, float]] | None = None if self._ppm is None else []
        p.partials = partials
        for m in p.matches:
            chunk = m.buffer.chunk
            if chunk is None:
                return None
            slots = chunk.slots
            for slot, value in m.equal:
                # most tests are of symbols, for which ACT-R's equality is plain ==
                if (slots.get(slot) != value) if type(value) is str else not slot_equal(slots.get(slot), value):
                    if partials is None or not self._partially(partials, m.var, slot, value, slots.get(slot)):
                        return None
            for op, slot, value in m.other:
                if not compare(op, slots.get(slot), value):
                    return None
            b[m.var] = chunk.name
            for slot, var in m.binds:
                value = slots.get(slot)
                if value is None:
                    return None
                # a buffer copy merged back into memory is known by the chunk it merged into
                b[var] = aliases.get(value, value) if aliases and type(value) is str else value
        for d in p.dynamic:
            slot = b[d.slot_var]
            held = d.buffer.chunk
            if type(slot) is not str or held is None:
                return None
            value = held.slots.get(slot)
            if d.binding is not None:
                if value is None:
                    return None
                b[d.binding] = aliases.get(value, value) if aliases and type(value) is str else value
            elif not compare(d.op, value, desired := d.value if d.var is None else b[d.var]):
                if d.op != "=" or partials is None or not self._partially(partials, d.buffer.name, slot, desired, value):
                    return None
        for buffer, op, slot, var in p.var_tests:
            tested = buffer.chunk  # held: the buffer was matched above
            if tested is None:
                return None
            if not compare(op, real := tested.slots.get(slot), b[var]):
                if op != "=" or partials is None or not self._partially(partials, buffer.name, slot, b[var], real):
                    return None
        if p.queries:
            query = self.model.buffers.query
            for name, op, q, value in p.queries:
                if query(name, q, value) != (op == "="):
                    return None
        for code in p.lhs_code:
            value = self._evaluate(p, code["expr"], b)
            if code["kind"] == ConditionKind.BIND:
                if value is None:
                    return None
                b[code["var"]] = value
            elif value is None:
                return None
        return b

    def _partially(self, partials: list, buffer: str, slot: str, desired: Any, real: Any) -> bool:
        """ACT-R's partial matching of a production's = test: it matches when the similarity of
        the value wanted and the value there is above :md, and the production keeps it."""
        sim = self.model.declarative.similarity(desired, real)
        if isinstance(sim, (int, float)) and sim > self.model.params.values[":MD"]:
            partials.append((buffer, slot, desired, real, sim))
            return True
        return False

    def _ppm_offset(self, p: Production) -> float:
        """The mismatch penalty :ppm adds to the utility: :ppm times the partial matches' similarities."""
        return self._ppm * sum(sim for *_, sim in p.partials) if self._ppm is not None and p.partials else 0.0

    def _evaluate(self, p: Production, expr: Any, b: Bindings) -> Any:
        try:
            return lisp.evaluate(expr, lisp.Env(b, self.model.globals, self.rng, self.model.functions,
                                                dispatch=self.model.call, reward=self.trigger_reward))
        except LispError as exc:
            raise ProductionError(f"{p.where}: production {p.name}: {exc}", p.name) from exc

    def candidates(self) -> list[Production]:
        """The productions that can match the buffers now, in source order."""
        if self._ppm is not None:  # any test may match partially, the one a production is filed under too
            return self.productions
        keyed = self._keyed
        if len(keyed) == 1:
            buffer, slot, table = keyed[0]
            chunk = buffer.chunk
            if chunk is None:
                return self._unkeyed
            value = chunk.slots.get(slot)
            return table.get(value if type(value) is str else slot_key(value), self._unkeyed)
        found = list(self._unkeyed)
        for buffer, slot, table in keyed:
            chunk = buffer.chunk
            if chunk is not None:
                group = table.get(slot_key(chunk.slots.get(slot)))
                if group:
                    found.extend(group)
        found.sort(key=_order)
        return found

    def conflict_resolution(self) -> None:
        self._waiting = None
        self._due = None
        values = self.model.params.values
        egs = values[":EGS"] if values[":ESC"] else 0.0
        threshold = values[":UT"]
        best: list[tuple[Production, Bindings]] = []
        best_u = -math.inf
        disabled = self.disabled
        traced_set = values[":CST"] is True and self.model.trace.enabled
        for p in self.candidates():
            if disabled and p.name in disabled:
                continue
            b = self.match(p)
            if b is None:
                continue
            u = p.utility + self.rng.noise(egs) if egs else p.utility
            if p.partials:
                u += self._ppm_offset(p)
            p.last_utility = u
            if traced_set:
                partials = {(buffer, slot): (want, real, sim) for buffer, slot, want, real, sim in p.partials or ()}
                self.model.output(instantiation_text(p.name, p.doc, p.lhs, self._printed_rhs(p), b, partials))
                self.model.output(parameters_text(p.name, u, p.utility))
            if threshold is not None and u < threshold:
                continue
            if not best or u > best_u:
                best, best_u = [(p, b)], u
            elif u == best_u:
                # ACT-R: with :er a random one of the tied, without it the last one tested
                best = best + [(p, b)] if values[":ER"] else [(p, b)]
        if not best:
            self._wait()
            return
        chosen, bindings = self.rng.permute(best)[0] if len(best) > 1 else best[0]
        if self.model.trace.active("high"):
            self.schedule_ms(0, self._selected, chosen, bindings, details=f"PRODUCTION-SELECTED {chosen.name}",
                             priority=MAX, output="high", maintenance=True)
        else:
            # conflict resolution is the last event of its time step and the selection would be
            # the next, so untraced it can happen right here
            self._selected(chosen, bindings)

    def wait_for_change(self) -> None:
        """At the start of a run: resolve conflicts once something happens, unless already due
        (as it is at a reset)."""
        skip = self.model.do_not_harvest()
        unasked = self.model.do_not_query()
        # ACT-R gives a production without an spp :u the :iu in force when its utility is first used
        iu = self.model.params.values[":IU"]
        for p in self.productions:
            self._settle(p, skip, unasked)
            if not p.utility_settled:
                p.utility, p.utility_settled = iu, True
        values = self.model.params.values
        # :lhst and :rhst switch the trace of the conditions and the actions
        self._lhs_trace = values[":LHST"] is True
        self._ppm = values[":PPM"]
        self._rhs_high, self._rhs_medium = ("high", "medium") if values[":RHST"] is True else (None, None)
        if self._waiting is None and self._due is None and not self.busy:
            self._wait()

    def _settle(self, p: Production, skip: set[str], unasked: set[str]) -> None:
        """What a production's harvesting and queries are under the parameters of this run."""
        p.harvest = harvested(p.tested, p.kept, skip)
        # ACT-R 7.27's safe querying: a request to a buffer the LHS does not query waits for its
        # module to be free, as though `?buffer> state free` were written last on the LHS
        implied = [b for b in p.unqueried if b not in unasked]
        p.queries = p.lhs_queries + [(b, "=", "STATE", "FREE") for b in implied]
        p.reads = p.lhs_reads + [("QUERY-BUFFER-ACTION", b) for b in implied]

    def _wait(self) -> None:
        self._waiting = self.schedule_after_change(self.conflict_resolution, details="CONFLICT-RESOLUTION",
                                                   output="medium", maintenance=True)

    def _selected(self, p: Production, b: Bindings) -> None:
        self.busy = True
        for module, buffer in p.warned:
            module.request_selected(buffer)
        sched = self.schedule_ms
        if self._lhs_trace and self.model.trace.active("high"):
            for what, buffer in p.reads:
                sched(0, None, details=f"{what} {buffer}", output="high", maintenance=True)
        values = self.model.params.values
        delay = seconds_to_ms(p.action_time if p.action_time is not None else values[":DAT"])
        if values[":VPFT"]:
            delay = self.rng.randomize_ms(delay, values[":RANDOMIZE-TIME"])
        sched(delay, self._fired, p, b, self.now_ms, details=f"PRODUCTION-FIRED {p.name}")

    # ------------------------------------------------------------------ firing

    def _value(self, p: Production, value: Any, b: Bindings) -> Any:
        if is_var(value):
            return _bound(p, b, value[1])
        return value

    def _compile_rhs(self, p: Production) -> list[Step]:
        """One closure per RHS action, with its constants and variables sorted out once. As in
        ACT-R, !eval!, !bind! and !output! run first, so buffer actions see their bindings."""
        code = [a for a in p.rhs if a["kind"] in _CODE]
        buffer_actions = [a for a in p.rhs if a["kind"] not in _CODE and not (a["kind"] == ActionKind.MODIFY and not a["slots"])]
        return [self._compile_action(p, action) for action in code + buffer_actions]

    def _compile_action(self, p: Production, action: Action) -> Step:
        handler = _ACTIONS.get(action["kind"])
        if handler is None:
            raise ProductionError(f"{p.where}: production {p.name}: unknown action kind {action['kind']!r}")
        return handler(self, p, action)

    def _fired(self, p: Production, b: Bindings, selected_ms: int) -> None:
        self.firings += 1
        self.last_fired = p
        for step in p.steps:
            step(b)
        sched = self.schedule_ms
        clear = self.model.buffers.clear
        # strict harvesting first, then the clears every request implies, as ACT-R orders them
        for name in (*p.harvest, *p.requested):
            sched(0, clear, name, details=f"CLEAR-BUFFER {name}", priority=10,
                  output=self._rhs_medium)
        self._learn(p, selected_ms)
        self._due = sched(0, self.conflict_resolution, details="CONFLICT-RESOLUTION",
                          priority=MIN, output="medium", maintenance=True)
        if self.model.params.values[":EPL"]:
            self.compilation.fired(p, b)
        self.busy = False

    # ------------------------------------------------------------------ compiled productions

    def add_compiled(self, compilation: Compilation, doc: str, conditions: list, actions: list,
                     p1: Production, p2: Production) -> None:
        """The production compilation composed of p1 and p2: new, made again, or a user's."""
        name = self.model.chunks.new_name("PRODUCTION")
        while name in self._by_name:
            name = self.model.chunks.new_name("PRODUCTION")
        table: ProductionTable = {"name": name, "loc": None, "doc": doc,  # type: ignore[typeddict-item]
                                  "lhs": tuple(_condition_table(c) for c in conditions),
                                  "rhs": tuple(_action_table(a) for a in actions)}
        p3 = self._compile(len(self.productions), table)
        values = self.model.params.values
        trace = values[":PCT"] and values[":V"]
        old = compilation.duplicate(p3, doc)
        if old is None:
            p3.steps = self._compile_rhs(p3)
            self._settle(p3, self.model.do_not_harvest(), self.model.do_not_query())
            if trace:
                self.model.output("  New production:\n")
                self.model.output(production_text(name, doc, conditions, actions))
            dat = values[":DAT"]
            p3.action_time = max(dat if p.action_time is None else p.action_time for p in (p1, p2))
            rewards = [p.reward for p in (p1, p2) if isinstance(p.reward, (int, float))]
            p3.reward = max(rewards) if rewards else p1.reward if p1.reward is not None else p2.reward
            p3.utility, p3.utility_settled = values[":NU"], True
            self.productions.append(p3)
            self._index()
            compilation.added(p3, doc)
            shown = p3
        elif not compilation.shape(old).user:
            if trace:
                self.model.output(f"  Recreating production {old.name}")
            if values[":UL"] and not old.fixed:
                traced = self.param(":ULT") is True
                if traced:
                    self.model.output(f"  Updating utility of production {old.name} from production compilation")
                    self.model.output(f"    U(n-1) = {_f(old.utility)}   R(n) = {_f(p1.utility)} [U(n) for first "
                                      f"parent] alpha = {_f(values[':ALPHA'])}")
                self._linear_update(old, p1.utility)
                if traced:
                    self.model.output(f"    U(n) = {_f(old.utility)}")
            shown = old
        else:
            if trace:
                self.model.output(f"  Result is production {old.name}\n  No actions taken.")
            return
        if trace:
            self._print_parameters(shown)

    def _print_parameters(self, p: Production) -> None:
        """spp's listing of a production's parameters, as ACT-R prints it."""
        values = self.model.params.values
        out = self.model.output
        out(f"Parameters for production {p.name}:")
        if values[":ESC"]:
            out(f" :utility {_fixed(p.last_utility)}")
        out(f" :u  {_fixed(p.utility)}")
        out(f" :at {_fixed(p.action_time if p.action_time is not None else values[':DAT'])}")
        if values[":ESC"] and values[":UL"]:
            out(f" :reward {_fixed(p.reward)}")
            out(f" :fixed-utility {_fixed(True if p.fixed else None)}")

    def _output_text(self, p: Production, args: tuple, b: Bindings) -> str:
        try:
            return lisp.output_text(args, b)
        except LispError as exc:
            raise ProductionError(f"{p.where}: production {p.name}: {exc}", p.name) from exc

    def _extend(self, buffer: str, slots: Iterable[str], priority: int | None) -> None:
        """Slots a variable named that no chunk had yet become slots; a modification of a buffer
        shows it in the trace (EXTEND-BUFFER-CHUNK, just before the modification, as ACT-R 7.27)."""
        new = [slot for slot in slots if slot not in self.slot_names]
        if new:
            self.slot_names.update(new)
            if priority is not None:
                self.schedule_ms(0, _unchanged, details=f"EXTEND-BUFFER-CHUNK {buffer}", priority=priority,
                                 output=self._rhs_high)

    def _modify(self, p: Production, buffer: str, slots: tuple) -> None:
        if self.model.buffers[buffer].chunk is None:
            self.model.warn(f"{p.where}: production {p.name} modifies the empty {buffer} buffer")
            return
        self.model.buffers.modify(buffer, slots)

    def _overwrite(self, p: Production, action: dict, b: Bindings) -> None:
        buffers = self.model.buffers
        if "chunk" in action:
            chunk = self.model.chunks.get(self._value(p, action["chunk"], b))
            if chunk is None:
                raise ProductionError(f"{p.where}: production {p.name}: @{action['buffer'].lower()}> "
                                      f"names no chunk", p.name)
        else:
            slots = dict(_resolve(p, _split(action["slots"]), b))
            chunk = self.model.chunks.create(None, slots)
        buffers.overwrite(action["buffer"], chunk)

    def _module_request(self, p: Production, request: Request) -> None:
        self._module_call(p, self.model.buffers[request.buffer].module.request, request)

    def _module_call(self, p: Production, call: Callable[..., None], *args: Any) -> None:
        try:
            call(*args)
        except ModuleError as exc:
            raise ProductionError(f"{p.where}: production {p.name}: {exc}", p.name) from exc

    # ------------------------------------------------------------------ utility learning

    def _learn(self, p: Production, selected_ms: int) -> None:
        if not self.param(":UL"):
            return
        self._fired_since_reward.append((p, selected_ms))
        if p.reward is not None:
            # ACT-R: the production's reward is a trigger-reward at the end of this moment
            self.schedule_ms(0, self.trigger_reward, p.reward, details=f"TRIGGER-REWARD {lisp.lisp_princ(p.reward)}",
                             priority=MIN, output="high")

    def trigger_reward(self, amount: Any) -> None:
        """ACT-R's trigger-reward: the reward propagates (utility module, first at this moment)."""
        for listener in self.reward_listeners:
            listener(amount)
        self.model.scheduler.schedule_at(self.now_ms, self.reward, amount, module="UTILITY",
                                         details=f"PROPAGATE-REWARD {lisp.lisp_princ(amount)}", priority=MAX,
                                         output="medium")

    def reward(self, amount: Any) -> None:
        """trigger-reward: U ← U + α(R − U) for every production fired since the last reward,
        R discounted by the time since that production was selected."""
        values = self.model.params.values
        if not (values[":ESC"] and values[":UL"]):
            self.model.warn("Trigger-reward can only be used if utility learning is enabled.")
            return
        traced = self.param(":ULT") is True
        if isinstance(amount, bool) or not isinstance(amount, (int, float)):
            if traced:
                self.model.output("  Non-numeric reward clears utility learning history.")
            self._fired_since_reward = []  # ACT-R: a non-numeric reward clears the history
            return
        alpha = self.param(":ALPHA")
        now = self.now_ms
        if traced:
            self.model.output(f" Utility updates with Reward = {_f(amount)}   alpha = {_f(alpha)}")
        for p, selected_ms in self._fired_since_reward:
            if p.fixed:
                if traced:
                    self.model.output(f"  Updating of production {p.name} skipped because it has a fixed utility")
                continue
            # in single floats, as Lisp computes with the model's numbers
            since = single((now - selected_ms) / 1000)
            r = single(amount - since)
            if traced:
                self.model.output(f"  Updating utility of production {p.name}")
                self.model.output(f"   U(n-1) = {_f(p.utility)}   R(n) = {_f(r)} "
                                  f"[{_f(amount)} - {_f(since)} seconds since selection]")
            self._linear_update(p, r)
            if traced:
                self.model.output(f"   U(n) = {_f(p.utility)}")
        self._fired_since_reward = []

    def _with_type_defaults(self, cond: Condition) -> Condition:
        """`=buffer> isa type` tests the type's default slot values too, as in ACT-R 7.27."""
        if cond["kind"] != ConditionKind.MATCH or not cond.get("isa"):
            return cond
        extra = default_tests(cond["tests"], self.model.type_defaults(cond["isa"]))
        return {**cond, "tests": cond["tests"] + extra} if extra else cond

    def _printed_rhs(self, p: Production) -> tuple[Action, ...]:
        """The actions as Lisp prints an instantiation: an isa request with the defaults its
        type gives (the modules add those when the request is made)."""
        return tuple(self._with_request_defaults(a) for a in p.rhs)

    def _with_request_defaults(self, action: Action) -> Action:
        isa = action.get("isa")
        if action["kind"] != ActionKind.REQUEST or not isa:
            return action
        module = self.model.buffers[action["buffer"]].module
        extra = default_tests(action["tests"], module.request_defaults(isa))
        return {**action, "tests": action["tests"] + extra} if extra else action

    def _linear_update(self, p: Production, target: float) -> None:
        """U ← U + α(target − U), in single floats as Lisp computes with the model's numbers."""
        p.utility = single(p.utility + single(single(self.param(":ALPHA")) * single(target - p.utility)))


def _f(x: float) -> str:
    """Lisp's ~f of a number: as a float, however it was given."""
    return lisp.lisp_princ(float(x))


def _fixed(value: Any) -> str:
    """~6,3F for a number, ~6@s for anything else."""
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return f"{value:6.3f}"
    return f"{lisp.lisp_repr(value):>6}"


def _code_table(name: str, slots: tuple, eval_kind: str, bind_kind: str) -> dict[str, Any]:
    """A composed !safe-eval! (its expression) or !safe-bind! (its variable and expression)."""
    if name == "SAFE-EVAL":
        return {"kind": eval_kind, "expr": slots[0], "safe": True}
    return {"kind": bind_kind, "var": slots[0][1], "expr": slots[1], "safe": True}


def _condition_table(item: tuple) -> Condition:
    (op, buffer, _), slots = item
    if op == "!":
        return _code_table(buffer, slots, ConditionKind.EVAL, ConditionKind.BIND)  # type: ignore[return-value]
    if op == "?":
        return {"kind": ConditionKind.QUERY, "buffer": buffer, "tests": tuple(slots)}
    return {"kind": ConditionKind.MATCH, "buffer": buffer, "isa": None, "tests": tuple(slots)}


def _action_table(item: tuple) -> Action:
    (op, buffer, _), slots = item
    if op == "!":
        if buffer == "STOP":
            return {"kind": ActionKind.STOP}
        if buffer in ("SAFE-EVAL", "SAFE-BIND"):
            return _code_table(buffer, slots, ActionKind.EVAL, ActionKind.BIND)  # type: ignore[return-value]
        value = slots[0]
        return {"kind": ActionKind.OUTPUT, "args": value[1] if is_tagged(value, "list") else value}
    if op == "-":
        return {"kind": ActionKind.CLEAR, "buffer": buffer}
    if op == "+":
        return {"kind": ActionKind.REQUEST, "buffer": buffer, "isa": None, "tests": tuple(slots)}
    kind = ActionKind.MODIFY if op == "=" else ActionKind.MOD_REQUEST
    return {"kind": kind, "buffer": buffer, "slots": tuple((slot, v) for _, slot, v in slots or ())}


def _statement_slots(item: Condition | Action) -> list[str]:
    """The chunk slots one LHS or RHS statement names (not request parameters or queries)."""
    if item["kind"] == ConditionKind.MATCH or item["kind"] == ActionKind.REQUEST:
        return [slot for _, slot, _ in item["tests"] if not slot.startswith((":", "="))]
    if item["kind"] in (ActionKind.MODIFY, ActionKind.OVERWRITE, ActionKind.MOD_REQUEST):
        slots: Any = item.get("slots", ())  # an overwrite with a chunk has none
        return [slot for slot, _ in slots if slot_variable(slot) is None]
    return []


def _undefined_slot_warnings(tables: tuple[ProductionTable, ...], known: set[str]) -> list[str]:
    """ACT-R's "Production P uses previously undefined slots (…)", one per statement that names
    slots nobody defined yet, in definition order; each such slot is defined from then on. ACT-R
    lists a statement's new slots last-named first."""
    warnings = []
    for table in tables:
        for item in (*table["lhs"], *table["rhs"]):
            new = list(dict.fromkeys(s for s in _statement_slots(item) if s not in known))
            if new:
                warnings.append(f"Production {table['name']} uses previously undefined slots ({' '.join(reversed(new))}).")
                known.update(new)
    return warnings


# ---------------------------------------------------------------------- one handler per kind


@dataclass
class _Lhs:
    """A production's left-hand side as it is compiled, condition by condition."""

    procedural: Procedural
    name: str
    where: str
    bound: set[str] = field(default_factory=set)
    matches: list[_BufferMatch] = field(default_factory=list)
    var_tests: list[tuple[Buffer, str, str, str]] = field(default_factory=list)
    dynamic: list[tuple[Buffer, str, str, Any]] = field(default_factory=list)  # (buffer, op, slot variable, value)
    queries: list[tuple[str, str, str, Any]] = field(default_factory=list)
    code: list[Condition] = field(default_factory=list)
    reads: list[tuple[str, str]] = field(default_factory=list)
    tested: list[str] = field(default_factory=list)


def _lhs_match(lhs: _Lhs, cond: Condition) -> None:
    name = cond["buffer"]
    buffer = lhs.procedural._buffer(name, lhs.where)
    m = _BufferMatch(buffer, name, [], [], [])
    lhs.bound.add(name)
    for op, slot, value in cond["tests"]:
        slot_var = slot_variable(slot)
        if slot_var is not None:
            lhs.dynamic.append((buffer, op, slot_var, value))
        elif not is_var(value):
            (m.equal.append((slot, value)) if op == "=" else m.other.append((op, slot, value)))
        elif op == "=" and value[1] not in lhs.bound:
            lhs.bound.add(value[1])
            m.binds.append((slot, value[1]))
        else:
            lhs.var_tests.append((buffer, op, slot, value[1]))
    lhs.matches.append(m)
    lhs.tested.append(name)
    lhs.reads.append(("BUFFER-READ-ACTION", name))


def _order_dynamic(lhs: _Lhs, where: str, name: str) -> list[_DynamicTest]:
    """The tests of slots named by variables, each once its slot's variable is bound (by the
    conditions' own slots or by an earlier such test), as ACT-R orders a dynamic pattern."""
    ordered, waiting = [], list(lhs.dynamic)
    while waiting:
        ready = [t for t in waiting if t[2] in lhs.bound]
        if not ready:
            raise ProductionError(f"{where}: production {name}: variable ={waiting[0][2].lower()} names a slot "
                                  f"but is never bound")
        for buffer, op, slot_var, value in ready:
            const, var = _split1(value)
            binding = var if op == "=" and var is not None and var not in lhs.bound else None
            if binding is not None:
                lhs.bound.add(binding)
            ordered.append(_DynamicTest(buffer, op, slot_var, const, var, binding))
            waiting.remove((buffer, op, slot_var, value))
    return ordered


def _lhs_query(lhs: _Lhs, cond: Condition) -> None:
    name = cond["buffer"]
    lhs.procedural._buffer(name, lhs.where)
    lhs.queries.extend((name, op, q, v) for op, q, v in cond["tests"])
    lhs.reads.append(("QUERY-BUFFER-ACTION", name))
    # a tested failure is harvested too: the clear resets it
    if ("=", "BUFFER", "FAILURE") in cond["tests"]:
        lhs.tested.append(name)


def _lhs_code(lhs: _Lhs, cond: Condition) -> None:
    lhs.code.append(cond)
    if cond["kind"] == ConditionKind.BIND:
        lhs.bound.add(cond["var"])


def _unchanged() -> None:
    """ACT-R's extension event changes nothing itself: the modification after it does."""


def _named(items: tuple, slots: Iterable[str]) -> list[str]:
    """The slots of `slots` (as resolved) that variables named in `items` (as written)."""
    return [slot for (_, _, _, sv), slot in zip(items, slots) if sv is not None]


def _modify_step(proc: Procedural, p: Production, action: Action) -> Step:
    sched, buffer = proc.schedule_ms, action["buffer"]
    items = _split(action["slots"])
    details = f"MOD-BUFFER-CHUNK {buffer}"
    if all(sv is None for *_, sv in items):
        return lambda b: sched(0, proc._modify, p, buffer, _resolve(p, items, b), details=details, priority=100,
                               output=proc._rhs_high)

    def modify(b: Bindings) -> None:
        slots = _resolve(p, items, b)
        sched(0, proc._modify, p, buffer, slots, details=details, priority=100, output=proc._rhs_high)
        proc._extend(buffer, _named(items, (slot for slot, _ in slots)), 101)
    return modify


def _request_step(proc: Procedural, p: Production, action: Action) -> Step:
    sched, buffer = proc.schedule_ms, action["buffer"]
    tests = tuple((op, slot, *_split1(v), slot_variable(slot)) for op, slot, v in action["tests"]
                  if not slot.startswith(":"))
    params = _split((slot, _negated(v) if op == "-" else v)
                    for op, slot, v in action["tests"] if slot.startswith(":"))
    isa = action["isa"]
    details = f"MODULE-REQUEST {buffer}"
    named = any(sv is not None for *_, sv in tests)

    def request(b: Bindings) -> None:
        values = tuple((op, _slot_name(p, b, slot, sv), value if var is None else _bound(p, b, var))
                       for op, slot, value, var, sv in tests)
        req = Request(buffer, isa, values, dict(_resolve(p, params, b)) if params else {}, production=p.name)
        sched(0, proc._module_request, p, req, details=details, priority=50, output=proc._rhs_high)
        if named:  # a request extends the slots too, unseen in the trace
            proc._extend(buffer, (slot for (_, slot, _), (*_, sv) in zip(values, tests) if sv is not None), None)
    return request


def _request_chunk_step(proc: Procedural, p: Production, action: Action) -> Step:
    sched, buffer, chunk = proc.schedule_ms, action["buffer"], action["chunk"]
    details = f"MODULE-REQUEST {buffer}"
    return lambda b: sched(0, proc._module_request, p, Request(buffer, chunk=proc._value(p, chunk, b), production=p.name),
                           details=details, priority=50, output=proc._rhs_high)


def _clear_step(proc: Procedural, p: Production, action: Action) -> Step:
    sched, buffer, clear = proc.schedule_ms, action["buffer"], proc.model.buffers.clear
    details = f"CLEAR-BUFFER {buffer}"
    return lambda b: sched(0, clear, buffer, details=details, priority=10, output=proc._rhs_medium)


def _overwrite_step(proc: Procedural, p: Production, action: Action) -> Step:
    sched, buffer = proc.schedule_ms, action["buffer"]
    if "chunk" in action:
        # ACT-R's trace names the chunk (and that the buffer is not marked requested)
        return lambda b: sched(0, proc._overwrite, p, action, dict(b), priority=90, output=proc._rhs_high,
                               details=f"OVERWRITE-BUFFER-CHUNK {buffer} {proc._value(p, action['chunk'], b)} NIL")
    details = f"OVERWRITE-BUFFER-CHUNK-FROM-SPEC {buffer}  NIL"
    items = _split(action["slots"])
    named = any(sv is not None for *_, sv in items)

    def overwrite(b: Bindings) -> None:
        sched(0, proc._overwrite, p, action, dict(b), details=details, priority=90, output=proc._rhs_high)
        if named:
            proc._extend(buffer, _named(items, (slot for slot, _ in _resolve(p, items, b))), 91)
    return overwrite


def _mod_request_step(proc: Procedural, p: Production, action: Action) -> Step:
    sched, buffer = proc.schedule_ms, action["buffer"]
    items = _split(action["slots"])
    module = proc.model.buffers[buffer].module
    details = f"MODULE-MOD-REQUEST {buffer}"

    def mod_request(b: Bindings) -> None:
        slots = _resolve(p, items, b)
        sched(0, proc._module_call, p, module.mod_request, buffer, slots, details=details,
              priority=50, output=proc._rhs_high)
        proc._extend(buffer, _named(items, (slot for slot, _ in slots)), 51)
    return mod_request


def _output_step(proc: Procedural, p: Production, action: Action) -> Step:
    args = action["args"]
    return lambda b: proc.model.output(proc._output_text(p, args, b))


def _eval_step(proc: Procedural, p: Production, action: Action) -> Step:
    expr = action["expr"]
    return lambda b: proc._evaluate(p, expr, b)


def _bind_step(proc: Procedural, p: Production, action: Action) -> Step:
    var, expr = action["var"], action["expr"]

    def bind(b: Bindings) -> None:
        b[var] = proc._evaluate(p, expr, b)
    return bind


def _stop_step(proc: Procedural, p: Production, action: Action) -> Step:
    return lambda b: proc.model.scheduler.request_break("Stopped by !stop!")


# How each kind of table item is compiled: a new kind is one entry here (tests/dsl/test_dispatch.py
# holds these to ruletables.schema's kinds).
_CONDITIONS: dict[str, Callable[[_Lhs, Condition], None]] = {
    ConditionKind.MATCH: _lhs_match, ConditionKind.QUERY: _lhs_query,
    ConditionKind.EVAL: _lhs_code, ConditionKind.BIND: _lhs_code,
}
_ACTIONS: dict[str, Callable[[Procedural, Production, Action], Step]] = {
    ActionKind.MODIFY: _modify_step, ActionKind.REQUEST: _request_step, ActionKind.REQUEST_CHUNK: _request_chunk_step,
    ActionKind.CLEAR: _clear_step, ActionKind.OVERWRITE: _overwrite_step, ActionKind.MOD_REQUEST: _mod_request_step,
    ActionKind.OUTPUT: _output_step,
    ActionKind.EVAL: _eval_step, ActionKind.BIND: _bind_step, ActionKind.STOP: _stop_step,
}
