"""Semantic analysis: every diagnostic in a model, errors and warnings, each at its position."""
from __future__ import annotations

from collections import Counter
from collections.abc import Callable, Iterable, Mapping, Set as AbstractSet
from dataclasses import dataclass, field
from typing import Any

from dsl import nodes as n
from dsl.errors import Diagnostic, Span
from dsl.sexpr import Datum, Quote, SList, String, Symbol, describe
from compiler import builtins
from compiler.lisp_check import Arity, LispChecker, toplevel_functions


@dataclass
class Report:
    diagnostics: list[Diagnostic] = field(default_factory=list)

    def error(self, span: Span, message: str) -> None:
        self.diagnostics.append(Diagnostic(span, message))

    def warn(self, span: Span, message: str) -> None:
        self.diagnostics.append(Diagnostic(span, message, severity="warning"))

    @property
    def errors(self) -> list[Diagnostic]:
        return [d for d in self.diagnostics if d.is_error]


@dataclass
class _Scope:
    """The names a model declares, gathered before anything is checked against them."""

    chunk_types: dict[str, tuple[str, ...]]
    chunks: set[str]
    productions: set[str]
    functions: Mapping[str, Arity] = field(default_factory=dict)  # the files' top-level defuns


def _type_slots(model: n.Model, report: Report, extra_types: dict[str, tuple[str, ...]]) -> dict[str, tuple[str, ...]]:
    types = {**builtins.CHUNK_TYPES, **extra_types}
    declared: dict[str, n.ChunkType] = {}
    for item in model.items:
        if not isinstance(item, n.ChunkType):
            continue
        name = item.name.name
        if name in declared:
            first = declared[name].span
            report.error(item.name.span, f"duplicate chunk-type {item.name.text} (first defined at line {first.line})")
            continue
        declared[name] = item
        parent_slots: tuple[str, ...] = ()
        if item.parent is not None:
            if item.parent.name not in types:
                report.error(item.parent.span, f"unknown chunk-type {item.parent.text} in :include")
            else:
                parent_slots = types[item.parent.name]
        own = [s.name.name for s in item.slots]
        for slot, count in Counter(own).items():
            if count > 1:
                report.error(item.name.span, f"chunk-type {item.name.text} names slot {slot.lower()} twice")
        types[name] = parent_slots + tuple(s for s in own if s not in parent_slots)
    return types


def _scope(model: n.Model, report: Report, extra_types: dict[str, tuple[str, ...]]) -> _Scope:
    types = _type_slots(model, report, extra_types)
    chunks: dict[str, Span] = {}
    productions: dict[str, Span] = {}
    for item in model.items:
        if isinstance(item, (n.AddDm, n.DefineChunks, n.SetBufferChunk)):
            for chunk in n.defined_chunks(item):
                if chunk.name is None:
                    continue
                if chunk.name.name in chunks:
                    report.error(chunk.name.span, f"duplicate chunk name {chunk.name.text} "
                                                  f"(first defined at line {chunks[chunk.name.name].line})")
                else:
                    chunks[chunk.name.name] = chunk.name.span
        elif isinstance(item, n.Production):
            if item.name.name in productions:
                report.error(item.name.span, f"duplicate production name {item.name.text} "
                                             f"(first defined at line {productions[item.name.name].line})")
            else:
                productions[item.name.name] = item.name.span
    return _Scope(types, set(chunks), set(productions))


def _check_type(isa: Symbol | None, scope: _Scope, report: Report) -> tuple[str, ...] | None:
    if isa is None:
        return None
    if isa.name not in scope.chunk_types:
        report.error(isa.span, f"unknown chunk-type {isa.text}")
        return None
    return scope.chunk_types[isa.name]


def _check_slots(slots: list[tuple[Symbol, Datum]], type_slots: tuple[str, ...] | None, owner: str,
                 report: Report, where: str) -> None:
    """`owner` names what the slots belong to: "chunk-type foo" or "a +vocal> request"."""
    if type_slots is None:
        return
    for slot, _ in slots:
        if slot.name.startswith(":") or slot.is_variable:  # a variable names its slot only as it runs
            continue
        if slot.name not in type_slots:
            report.warn(slot.span, f"slot {slot.text} is not in {owner}; ACT-R 7 accepts it {where}")


def _owner(isa: Symbol | None) -> str:
    return f"chunk-type {isa.text}" if isa is not None else ""


def _check_chunk(chunk: n.ChunkDef, scope: _Scope, report: Report) -> None:
    type_slots = _check_type(chunk.isa, scope, report)
    _check_slots([(s.slot, s.value) for s in chunk.slots], type_slots, _owner(chunk.isa), report,
                 "and extends the chunk with it")
    seen: set[str] = set()
    for s in chunk.slots:
        if s.slot.name in seen:
            report.error(s.slot.span, f"slot {s.slot.text} is given twice")
        seen.add(s.slot.name)
        if isinstance(s.value, Symbol) and s.value.is_variable:
            report.error(s.value.span, f"a chunk cannot hold the variable {s.value.text}")


def _check_buffer(buffer: Symbol, report: Report) -> bool:
    if buffer.name not in builtins.BUFFERS:
        known = ", ".join(sorted(b.lower() for b in builtins.BUFFERS))
        report.error(buffer.span, f"unknown buffer {buffer.text} (known: {known})")
        return False
    return True


def _check_query(query: n.BufferQuery, report: Report) -> None:
    queries = builtins.BUFFERS[query.buffer.name]
    for test in query.tests:
        if test.op not in ("=", "-"):
            report.error(test.span, f"a buffer query takes only = or -, found {test.op}")
        if test.slot.name not in queries:
            known = ", ".join(sorted(q.lower() for q in queries))
            report.error(test.slot.span, f"buffer {query.buffer.text} has no query {test.slot.text} (known: {known})")
            continue
        legal = queries[test.slot.name]
        if legal is None or (isinstance(test.value, Symbol) and test.value.is_variable):
            continue
        value: str | bool | None = None  # t and nil stand for True and None, other symbols for their names
        if isinstance(test.value, Symbol):
            value = {"T": True, "NIL": None}.get(test.value.name, test.value.name)
        if value not in legal:
            shown = " ".join("t" if v is True else "nil" if v is None else v.lower() for v in legal)
            report.error(test.value.span, f"?{query.buffer.text}> {test.slot.text} takes one of: {shown}; "
                                          f"found {describe(test.value)}")


@dataclass
class _Vars:
    """Where each production variable is bound and used."""

    bound: dict[str, Span] = field(default_factory=dict)
    uses: Counter = field(default_factory=Counter)

    def bind(self, sym: Symbol) -> None:
        self.bound.setdefault(sym.name, sym.span)
        self.uses[sym.name] += 1

    def use(self, sym: Symbol) -> None:
        self.uses[sym.name] += 1


def _variables_in(datum: Datum) -> list[Symbol]:
    if isinstance(datum, Symbol):
        return [datum] if datum.is_variable else []
    if isinstance(datum, SList):
        return [v for item in datum.items for v in _variables_in(item)]
    if isinstance(datum, Quote):
        return _variables_in(datum.datum)  # ACT-R replaces variables in quoted data too
    return []  # an atom other than a symbol: no variables


def check_lisp(expr: Datum, report: Report, context: str, functions: Mapping[str, Arity]) -> None:
    """Only the safe subset and the model's own defuns may stand in !eval!/!bind!/!output!."""
    LispChecker(report, context, functions).form(expr, frozenset())


@dataclass
class _Production:
    """What the checks of one production's items share as they go through it in order."""

    p: n.Production
    scope: _Scope
    report: Report
    variables: _Vars = field(default_factory=_Vars)
    tested: set[str] = field(default_factory=set)
    queried: set[str] = field(default_factory=set)
    # variables in -, <, >, queries: ACT-R needs them bound by an = test
    tested_only: list[Symbol] = field(default_factory=list)
    # variables naming slots of conditions, and those the conditions' = tests bind (ACT-R needs one of these)
    slot_names: list[Symbol] = field(default_factory=list)
    test_bound: set[str] = field(default_factory=set)
    # what the right-hand side may use: the left-hand side's bindings, then its own !bind!s
    bound: dict[str, Span] = field(default_factory=dict)

    def use_all(self, datum: Datum, where: str) -> None:
        for var in _variables_in(datum):
            if var.name not in self.bound:
                self.report.error(var.span, f"variable {var.text} in {where} is never bound on the left-hand side")
            self.variables.use(var)

    def rebind(self, var: Symbol) -> None:
        if var.name in self.bound:
            self.report.error(var.span, f"!bind! rebinds {var.text}, already bound")
        self.bound[var.name] = var.span
        self.variables.bind(var)


def _check_buffer_test(cond: n.BufferTest, c: _Production) -> None:
    if not _check_buffer(cond.buffer, c.report):
        return
    if cond.buffer.name in c.tested:
        c.report.error(cond.buffer.span, f"production {c.p.name.text} tests ={cond.buffer.text}> twice")
    c.tested.add(cond.buffer.name)
    c.variables.bound.setdefault("=" + cond.buffer.name, cond.buffer.span)
    type_slots = _check_type(cond.isa, c.scope, c.report)
    _check_slots([(t.slot, t.value) for t in cond.tests], type_slots, _owner(cond.isa), c.report,
                 "as a test of an extended slot")
    for test in cond.tests:
        if test.slot.is_variable:
            c.variables.use(test.slot)
            c.slot_names.append(test.slot)
        for var in _variables_in(test.value):
            if test.op == "=" and var.name not in c.variables.bound:
                c.variables.bind(var)
                c.test_bound.add(var.name)
            else:
                c.variables.use(var)
                c.tested_only.append(var)


def _check_buffer_query(cond: n.BufferQuery, c: _Production) -> None:
    if _check_buffer(cond.buffer, c.report):
        _check_query(cond, c.report)
        if cond.buffer.name in c.queried:  # ACT-R does not define such a production
            c.report.error(cond.buffer.span, f"production {c.p.name.text} queries ?{cond.buffer.text}> twice; "
                                             f"ACT-R allows one ?{cond.buffer.text}> condition")
        c.queried.add(cond.buffer.name)
    for test in cond.tests:
        for var in _variables_in(test.value):
            c.variables.use(var)
            c.tested_only.append(var)


def _check_lhs_code(cond: n.EvalForm | n.BindForm, c: _Production) -> None:
    context = cond.marker
    check_lisp(cond.expr, c.report, context, c.scope.functions)
    for var in _variables_in(cond.expr):
        if var.name not in c.variables.bound:
            c.report.error(var.span, f"variable {var.text} is used in {context} before it is bound")
        c.variables.use(var)
    if isinstance(cond, n.BindForm):
        if cond.var.name in c.variables.bound:
            c.report.error(cond.var.span, f"!bind! rebinds {cond.var.text}, already bound")
        c.variables.bind(cond.var)


def _buffer_action(action: n.Modify | n.Request | n.Clear | n.Overwrite | n.ModRequest, c: _Production) -> str | None:
    """The action's `+buffer>` text, or None when the buffer does not exist (already reported)."""
    return f"{action.marker}{action.buffer.text}>" if _check_buffer(action.buffer, c.report) else None


def _check_modify(action: n.Modify, c: _Production) -> None:
    where = _buffer_action(action, c)
    if where is None:
        return
    if "=" + action.buffer.name not in c.variables.bound:
        c.report.error(action.buffer.span, f"={action.buffer.text}> modifies a buffer the left-hand side does not test")
    for slot in action.slots:
        c.use_all(slot.slot, where)
        c.use_all(slot.value, where)


def _check_request(action: n.Request, c: _Production) -> None:
    where = _buffer_action(action, c)
    if where is None:
        return
    for output in action.outputs:
        c.use_all(output.value, "!output!")
    if action.chunk is not None:
        _check_named_chunk(action.chunk, where, c)
        return
    type_slots = _check_type(action.isa, c.scope, c.report)
    if type_slots is None and action.isa is None:
        type_slots = builtins.REQUEST_SLOTS.get(action.buffer.name)
    owner = _owner(action.isa) if action.isa else f"a +{action.buffer.text}> request"
    _check_slots([(t.slot, t.value) for t in action.tests], type_slots, owner, c.report, "in a request")
    for test in action.tests:
        if test.slot.name.startswith(":") and test.slot.name not in builtins.REQUEST_PARAMETERS.get(action.buffer.name, ()):
            c.report.error(test.slot.span, f"{where} takes no request parameter {test.slot.text}")
        elif test.slot.name.startswith(":") and test.op != "=":
            # ACT-R 7.27 refuses the production: "Request parameters may not use a modifier other than ="
            c.report.error(test.span, f"request parameter {test.slot.text} may not use a modifier other than = "
                                      f"(found {test.op}), as ACT-R refuses it")
        c.use_all(test.slot, where)
        c.use_all(test.value, where)


def _check_clear(action: n.Clear, c: _Production) -> None:
    _buffer_action(action, c)


def _check_overwrite(action: n.Overwrite, c: _Production) -> None:
    where = _buffer_action(action, c)
    if where is None:
        return
    for slot in action.slots:
        c.use_all(slot.slot, where)
        c.use_all(slot.value, where)
    if action.chunk is not None:
        _check_named_chunk(action.chunk, where, c)


def _check_named_chunk(chunk: Symbol, where: str, c: _Production) -> None:
    """`+buffer> =c` / `@buffer> name`: a variable the LHS binds, or a chunk the model defines."""
    if chunk.is_variable:
        c.use_all(chunk, where)
    elif chunk.name not in c.scope.chunks:
        c.report.error(chunk.span, f"{where} names {chunk.text}, which is not a chunk of the model")


def _check_mod_request(action: n.ModRequest, c: _Production) -> None:
    where = _buffer_action(action, c)
    if where is None:
        return
    if action.buffer.name not in builtins.MOD_REQUEST_BUFFERS:
        takers = " and ".join(b.lower() for b in builtins.MOD_REQUEST_BUFFERS)
        c.report.error(action.buffer.span, f"{where}: the {action.buffer.text} buffer's module takes no "
                                           f"modification requests (only {takers} take them)")
    for slot in action.slots:
        c.use_all(slot.slot, where)
        c.use_all(slot.value, where)


def _check_output(action: n.Output, c: _Production) -> None:
    c.use_all(action.value, "!output!")


def _check_rhs_code(action: n.EvalForm | n.BindForm, c: _Production) -> None:
    check_lisp(action.expr, c.report, action.marker, c.scope.functions)
    c.use_all(action.expr, action.marker)
    if isinstance(action, n.BindForm):
        c.rebind(action.var)


def _check_stop(action: n.Stop, c: _Production) -> None:
    """!stop! uses nothing and needs nothing."""


# The checks of each production item, by node type: a new kind of item is one entry here
# (tests/dsl/test_dispatch.py holds every stage to the node list of dsl.nodes).
CONDITION_CHECKS: dict[type[n.Node], Callable[[Any, _Production], None]] = {
    n.BufferTest: _check_buffer_test, n.BufferQuery: _check_buffer_query,
    n.EvalForm: _check_lhs_code, n.BindForm: _check_lhs_code,
}
ACTION_CHECKS: dict[type[n.Node], Callable[[Any, _Production], None]] = {
    n.Modify: _check_modify, n.Request: _check_request, n.Clear: _check_clear, n.Overwrite: _check_overwrite,
    n.ModRequest: _check_mod_request,
    n.Output: _check_output, n.EvalForm: _check_rhs_code, n.BindForm: _check_rhs_code, n.Stop: _check_stop,
}


def _check_production(p: n.Production, scope: _Scope, report: Report) -> None:
    c = _Production(p, scope, report)
    for cond in p.lhs:
        CONDITION_CHECKS[type(cond)](cond, c)
    for var in c.tested_only:
        if var.name not in c.variables.bound:
            report.error(var.span, f"variable {var.text} is only tested, never bound by an = test on the left-hand side")
    for var in c.slot_names:
        if var.name not in c.test_bound:
            report.error(var.span, f"variable {var.text} names a slot but no = test of a buffer's slot binds it")
    c.bound = dict(c.variables.bound)
    for action in p.rhs:
        ACTION_CHECKS[type(action)](action, c)
    for name, span in c.variables.bound.items():
        if c.variables.uses[name] == 1 and name[1:] not in builtins.BUFFERS:
            report.warn(span, f"variable {name.lower()} is bound once and never used in production {p.name.text}")


def _known(names: AbstractSet[str], symbols: Iterable[Symbol], report: Report, what: str) -> None:
    for sym in symbols:
        if sym.name not in names:
            report.error(sym.span, f"{what} {sym.text}")


def _check_sgp(item: n.Sgp, scope: _Scope, report: Report) -> None:
    for p in item.params:
        name = p.name.name
        if name in builtins.SGP_REFUSED:
            report.error(p.name.span, f"parameter {p.name.text} is not supported: {builtins.SGP_REFUSED[name]}")
        elif name in builtins.SGP_NIL_ONLY:
            if not (isinstance(p.value, Symbol) and p.value.name == "NIL"):
                report.error(p.value.span, f"parameter {p.name.text} can only be nil here: "
                                           f"{builtins.SGP_NIL_ONLY[name]}")
        elif name in builtins.SGP_ONLY_T:
            if not (isinstance(p.value, Symbol) and p.value.name == "T"):
                report.error(p.value.span, f"parameter {p.name.text} can only be t here: {builtins.SGP_ONLY_T[name]}")
        elif name not in builtins.SGP_PARAMETERS:
            report.error(p.name.span, f"unknown parameter {p.name.text}")
        elif name in builtins.SGP_HOOKS:
            _check_hook(p, scope, report)


def _check_hook(p: n.Param, scope: _Scope, report: Report) -> None:
    """A hook is NIL, a string naming a command (known only when the model runs) or one of the
    files' defuns."""
    value = p.value
    if isinstance(value, Symbol) and value.name != "NIL" and value.name not in scope.functions:
        report.error(value.span, f"parameter {p.name.text} names {value.text}, which is no defun of the model's files")
    elif not isinstance(value, (Symbol, String)):
        report.error(value.span, f"parameter {p.name.text} must be a function, string naming a command, or nil")


def _check_spp(item: n.Spp, scope: _Scope, report: Report) -> None:
    _known(scope.productions, item.productions, report, "spp names an unknown production")
    _known(builtins.SPP_PARAMETERS, (p.name for p in item.params), report, "unknown production parameter")


def _check_goal_focus(item: n.GoalFocus, scope: _Scope, report: Report) -> None:
    # ACT-R 7.27 only warns, and the model runs with an empty goal buffer
    if item.chunk.name not in scope.chunks:
        report.warn(item.chunk.span, f"{item.chunk.text} is not the name of a chunk in the current model - "
                                     f"goal-focus failed")


def _check_set_buffer_chunk(item: n.SetBufferChunk, scope: _Scope, report: Report) -> None:
    _check_buffer(item.buffer, report)
    if item.define is not None:
        _check_chunk(item.define, scope, report)
    elif item.chunk is not None:
        _known(scope.chunks, (item.chunk,), report,
               "goal-focus-fct names an unknown chunk" if item.focus else "set-buffer-chunk names an unknown chunk")


def _check_schedule_event(item: n.ScheduleEvent, scope: _Scope, report: Report) -> None:
    """A command's name is known only when the model runs; a function must be the files' own."""
    if isinstance(item.action, Symbol) and item.action.name not in scope.functions:
        report.error(item.action.span, f"schedule-event names {item.action.text}, which is no defun of the model's files")
    if isinstance(item.time.value, (int, float)) and item.time.value < 0:
        report.error(item.time.span, f"schedule-event: the time {item.time.text} is before the model's start")


def _check_model_call(item: n.ModelCall, scope: _Scope, report: Report) -> None:
    LispChecker(report, "define-model", scope.functions).form(item.datum, frozenset())


def _check_buffer_usage(item: n.DeclareBufferUsage, scope: _Scope, report: Report) -> None:
    _check_buffer(item.buffer, report)
    type_slots = _check_type(item.type, scope, report)
    if type_slots is None or [s.name for s in item.slots] == [":ALL"]:
        return
    for slot in item.slots:
        if slot.name not in type_slots:
            report.error(slot.span, f"declare-buffer-usage: slot {slot.text} is not a slot of chunk-type "
                                    f"{item.type.text}")


def _check_base_levels(item: n.SetBaseLevels, scope: _Scope, report: Report) -> None:
    _known(scope.chunks, (e.chunk for e in item.entries), report, "set-base-levels names an unknown chunk")


def _check_similarities(item: n.SetSimilarities, scope: _Scope, report: Report) -> None:
    for sym in (s for e in item.entries for s in (e.a, e.b)):
        if sym.name not in scope.chunks:
            report.warn(sym.span, f"set-similarities names {sym.text}, which no add-dm defines; "
                                  f"ACT-R 7 creates it as a chunk")


def _check_chunks(item: n.AddDm | n.DefineChunks, scope: _Scope, report: Report) -> None:
    for chunk in item.chunks:
        _check_chunk(chunk, scope, report)


def _check_features(item: n.VisiconFeatures, scope: _Scope, report: Report) -> None:
    for feature in item.features:
        items = feature.items
        if len(items) % 2:
            report.error(items[-1].span if items else feature.span,
                         f"a visicon feature is slot/value pairs; {describe(items[-1]) if items else 'it'} has no value")
            continue
        for slot, value in zip(items[::2], items[1::2]):
            if not isinstance(slot, Symbol):
                report.error(slot.span, f"expected a slot name in a visicon feature, found {describe(slot)}")
            elif slot.name.startswith(":") and slot.name not in builtins.FEATURE_PARAMETERS:
                known = ", ".join(p.lower() for p in builtins.FEATURE_PARAMETERS)
                report.error(slot.span, f"a visicon feature takes no parameter {slot.text} (known: {known})")
            elif slot.name == "ISA":
                types = value.items if isinstance(value, SList) else (value,)
                for t in types:
                    if not (isinstance(t, Symbol) and t.name in scope.chunk_types):
                        report.error(t.span, f"unknown chunk-type {describe(t)} in a visicon feature's isa")


def _check_visloc_default(item: n.SetVislocDefault, scope: _Scope, report: Report) -> None:
    for test in item.tests:
        if test.slot.name.startswith(":") and test.slot.name not in builtins.REQUEST_PARAMETERS["VISUAL-LOCATION"]:
            report.error(test.slot.span, f"set-visloc-default takes no request parameter {test.slot.text}")


# What each model command is checked for, by node type (each check takes its own type's node).
COMMAND_CHECKS: dict[type[n.Node], Callable[[Any, _Scope, Report], None]] = {
    n.Sgp: _check_sgp, n.Spp: _check_spp, n.GoalFocus: _check_goal_focus,
    n.SetBufferChunk: _check_set_buffer_chunk, n.DeclareBufferUsage: _check_buffer_usage,
    n.ScheduleEvent: _check_schedule_event, n.ModelCall: _check_model_call,
    n.SetBaseLevels: _check_base_levels, n.SetSimilarities: _check_similarities,
    n.AddDm: _check_chunks, n.DefineChunks: _check_chunks,
    n.VisiconFeatures: _check_features, n.SetVislocDefault: _check_visloc_default,
}


def check_model(model: n.Model, report: Report, extra_types: dict[str, tuple[str, ...]] | None = None,
                functions: Mapping[str, Arity] | None = None) -> None:
    scope = _scope(model, report, extra_types or {})
    scope.functions = functions or {}
    for item in model.items:
        if isinstance(item, n.Production):
            _check_production(item, scope, report)
        elif type(item) in COMMAND_CHECKS:
            COMMAND_CHECKS[type(item)](item, scope, report)
    _check_randomized_modules(model, report)
    _check_compiled_buffers(model, report)


_ON_A_BUFFER = (n.BufferTest, n.BufferQuery, n.Modify, n.Request, n.Clear, n.Overwrite, n.ModRequest)


def _check_randomized_modules(model: n.Model, report: Report) -> None:
    """:randomize-time varies the times of the procedural, imaginal, aural, visual and vocal modules: a
    model that also uses the motor buffer (the robot's body, whose times ACT-R's manual module
    would vary) is refused, not run unvaried."""
    used = {node.buffer.name for p in model.items if isinstance(p, n.Production)
            for node in (*p.lhs, *p.rhs) if isinstance(node, _ON_A_BUFFER)}
    fixed = sorted(used & builtins.UNRANDOMIZED_BUFFERS)
    if not fixed:
        return
    for item in model.items:
        if isinstance(item, n.Sgp):
            for p in item.params:
                if p.name.name == ":RANDOMIZE-TIME" and not (isinstance(p.value, Symbol) and p.value.name == "NIL"):
                    report.error(p.name.span, f"{p.name.text} is not supported with the "
                                              f"{', '.join(b.lower() for b in fixed)} buffer(s): it varies production (:vpft), "
                                              f"imaginal (:vidt), aural, visual and vocal times here")


def _set_params(model: n.Model, name: str) -> list[n.Param]:
    """The sgp settings of one parameter in a model, other than NIL."""
    return [p for item in model.items if isinstance(item, n.Sgp) for p in item.params
            if p.name.name == name and not (isinstance(p.value, Symbol) and p.value.name == "NIL")]


def _check_compiled_buffers(model: n.Model, report: Report) -> None:
    """Production compilation composes the buffers of ACT-R's modules this project has: a model
    that turns it on with the motor buffer (the robot's body) is refused, not compiled as ACT-R
    would compile its manual module."""
    settings = _set_params(model, ":EPL")
    if not settings:
        return
    for ppm in _set_params(model, ":PPM"):
        report.error(ppm.name.span, f"{ppm.name.text} is not supported with :epl: production compilation of "
                                    f"partially matched productions (ACT-R unifies them by the values they matched) "
                                    f"is not built")
    productions = [p for p in model.items if isinstance(p, n.Production)]
    used = {node.buffer.name for p in productions for node in (*p.lhs, *p.rhs) if isinstance(node, _ON_A_BUFFER)}
    others = sorted(used - builtins.COMPILED_BUFFERS)
    if others:
        report.error(settings[0].name.span, f"{settings[0].name.text} is not supported with the "
                                            f"{', '.join(b.lower() for b in others)} buffer(s): production "
                                            f"compilation composes the goal, imaginal, retrieval, aural, aural-location, visual, "
                                            f"visual-location, vocal and manual buffers only")


def check_files(files: list[n.ModelFile], report: Report,
                extra_types: dict[str, tuple[str, ...]] | None = None) -> None:
    """The sources of one model (a file, or a domain's files): one define-model among them."""
    lisp = [item for f in files for item in f.items if isinstance(item, n.LispForm)]
    functions = toplevel_functions(lisp)
    for form in lisp:
        LispChecker(report, "top level", functions).toplevel(form.datum)
    models = [item for f in files for item in f.items if isinstance(item, n.Model)]
    for extra in models[1:]:
        report.error(extra.name.span, f"a model is defined once; {extra.name.text} is a second "
                                      f"(the first is {models[0].name.text} at {models[0].span.at()})")
    for model in models[:1]:
        check_model(model, report, extra_types, functions)
