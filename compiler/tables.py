"""Model AST → the rule tables of docs/tables.md (plain literals, no code)."""
from __future__ import annotations

from collections import defaultdict
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, TypeVar

from dsl import nodes as n
from dsl.errors import Span
from compiler.values import encode, symbol_value
from ruletables import FORMAT
from ruletables.schema import Action, ActionKind, CommandName, Condition, ConditionKind, Loc


@dataclass
class Sources:
    """Maps file names to the small integers that locations carry."""

    files: list[str] = field(default_factory=list)

    def loc(self, span: Span) -> tuple[int, int]:
        if span.file not in self.files:
            self.files.append(span.file)
        return (self.files.index(span.file), span.line)


def _tests(tests: list[n.SlotTest]) -> tuple:
    return tuple((t.op, t.slot.name, encode(t.value)) for t in tests)


def _slots(tests: list[n.SlotTest]) -> tuple:
    return tuple((t.slot.name, encode(t.value)) for t in tests)


def chunk_table(chunk: n.ChunkDef, name: str, sources: Sources) -> dict:
    return {"name": name, "type": chunk.isa.name if chunk.isa else None,
            "slots": tuple((s.slot.name, encode(s.value)) for s in chunk.slots),
            "loc": sources.loc(chunk.span)}


def _match(node: n.BufferTest, loc: Loc) -> Condition:
    return {"kind": ConditionKind.MATCH.value, "buffer": node.buffer.name, "isa": node.isa.name if node.isa else None,
            "tests": _tests(node.tests), "loc": loc}


def _query(node: n.BufferQuery, loc: Loc) -> Condition:
    return {"kind": ConditionKind.QUERY.value, "buffer": node.buffer.name, "tests": _tests(node.tests), "loc": loc}


_Item = TypeVar("_Item", Condition, Action)


def _eval(node: n.EvalForm, loc: Loc) -> Condition:
    cond: Condition = {"kind": ConditionKind.EVAL.value, "expr": encode(node.expr), "loc": loc}
    return _marked(cond, node)


def _bind(node: n.BindForm, loc: Loc) -> Condition:
    cond: Condition = {"kind": ConditionKind.BIND.value, "var": node.var.name[1:], "expr": encode(node.expr), "loc": loc}
    return _marked(cond, node)


def _eval_action(node: n.EvalForm, loc: Loc, sources: Sources) -> list[Action]:
    action: Action = {"kind": ActionKind.EVAL.value, "expr": encode(node.expr), "loc": loc}
    return [_marked(action, node)]


def _bind_action(node: n.BindForm, loc: Loc, sources: Sources) -> list[Action]:
    action: Action = {"kind": ActionKind.BIND.value, "var": node.var.name[1:], "expr": encode(node.expr), "loc": loc}
    return [_marked(action, node)]


def _marked(item: _Item, node: n.EvalForm | n.BindForm) -> _Item:
    """!safe-eval! and !safe-bind! are marked (production compilation composes them); the others hold no key."""
    if node.safe:
        item["safe"] = True
    return item


def _modify(node: n.Modify, loc: Loc, sources: Sources) -> list[Action]:
    return [{"kind": ActionKind.MODIFY.value, "buffer": node.buffer.name, "slots": _slots(node.slots), "loc": loc}]


def _request(node: n.Request, loc: Loc, sources: Sources) -> list[Action]:
    outputs = [a for o in node.outputs for a in _output(o, sources.loc(o.span), sources)]
    if node.chunk is not None:
        return outputs + [{"kind": ActionKind.REQUEST_CHUNK.value, "buffer": node.buffer.name,
                           "chunk": symbol_value(node.chunk), "loc": loc}]
    return outputs + [{"kind": ActionKind.REQUEST.value, "buffer": node.buffer.name,
                       "isa": node.isa.name if node.isa else None, "tests": _tests(node.tests), "loc": loc}]


def _clear(node: n.Clear, loc: Loc, sources: Sources) -> list[Action]:
    return [{"kind": ActionKind.CLEAR.value, "buffer": node.buffer.name, "loc": loc}]


def _overwrite(node: n.Overwrite, loc: Loc, sources: Sources) -> list[Action]:
    if node.chunk is not None:
        return [{"kind": ActionKind.OVERWRITE.value, "buffer": node.buffer.name, "chunk": symbol_value(node.chunk),
                 "loc": loc}]
    return [{"kind": ActionKind.OVERWRITE.value, "buffer": node.buffer.name, "slots": _slots(node.slots), "loc": loc}]


def _mod_request(node: n.ModRequest, loc: Loc, sources: Sources) -> list[Action]:
    return [{"kind": ActionKind.MOD_REQUEST.value, "buffer": node.buffer.name, "slots": _slots(node.slots), "loc": loc}]


def _output(node: n.Output, loc: Loc, sources: Sources) -> list[Action]:
    value = encode(node.value)
    args = value[1] if isinstance(value, tuple) and value[0] == "list" else value
    return [{"kind": ActionKind.OUTPUT.value, "args": args, "loc": loc}]


def _stop(node: n.Stop, loc: Loc, sources: Sources) -> list[Action]:
    return [{"kind": ActionKind.STOP.value, "loc": loc}]


# The table of each production item, by node type: a new kind of item is one entry here
# (tests/dsl/test_dispatch.py holds every stage to the node list of dsl.nodes).
CONDITION_TABLES: dict[type[n.Node], Callable[[Any, Loc], Condition]] = {
    n.BufferTest: _match, n.BufferQuery: _query, n.EvalForm: _eval, n.BindForm: _bind,
}
ACTION_TABLES: dict[type[n.Node], Callable[[Any, Loc, Sources], list[Action]]] = {
    n.Modify: _modify, n.Request: _request, n.Clear: _clear, n.Overwrite: _overwrite, n.ModRequest: _mod_request,
    n.Output: _output,
    n.EvalForm: _eval_action, n.BindForm: _bind_action, n.Stop: _stop,
}


def production_table(p: n.Production, sources: Sources) -> dict:
    return {"name": p.name.name, "loc": sources.loc(p.span), "doc": p.doc.value if p.doc else None,
            "lhs": tuple(CONDITION_TABLES[type(c)](c, sources.loc(c.span)) for c in p.lhs),
            "rhs": tuple(a for node in p.rhs for a in ACTION_TABLES[type(node)](node, sources.loc(node.span), sources))}


def _number(datum) -> Any:
    return None if datum is None else encode(datum)


def _params(node: n.Sgp | n.Spp) -> tuple:
    return tuple((p.name.name, encode(p.value)) for p in node.params)


# Each model command's table name and arguments, by node type: (node, chunk table) -> args.
COMMAND_TABLES = {
    n.Sgp: (CommandName.SGP.value, lambda node, chunk: _params(node)),
    n.AddDm: (CommandName.ADD_DM.value, lambda node, chunk: tuple(chunk(c) for c in node.chunks)),
    n.DefineChunks: (CommandName.DEFINE_CHUNKS.value, lambda node, chunk: tuple(chunk(c) for c in node.chunks)),
    n.GoalFocus: (CommandName.GOAL_FOCUS.value, lambda node, chunk: node.chunk.name),
    n.ModelCall: (CommandName.LISP.value, lambda node, chunk: encode(node.datum)),
    n.ScheduleEvent: (CommandName.SCHEDULE_EVENT.value, lambda node, chunk: (
        encode(node.time), encode(node.action), tuple(encode(x) for x in node.params.items) if node.params else (),
        node.module, node.priority, node.output, node.details, node.time_in_ms, node.maintenance)),
    n.SetBufferChunk: (CommandName.SET_BUFFER_CHUNK.value, lambda node, chunk: (
        node.buffer.name, node.chunk.name if node.chunk else None, chunk(node.define) if node.define else None,
        node.focus)),
    n.InstallDevice: (CommandName.INSTALL_DEVICE.value, lambda node, chunk: tuple(s.value for s in node.devices)),
    n.SetBaseLevels: (CommandName.SET_BASE_LEVELS.value, lambda node, chunk: tuple(
        (e.chunk.name, encode(e.value), _number(e.creation)) for e in node.entries)),
    n.SetAllBaseLevels: (CommandName.SET_ALL_BASE_LEVELS.value, lambda node, chunk: (encode(node.value), _number(node.creation))),
    n.SetSimilarities: (CommandName.SET_SIMILARITIES.value, lambda node, chunk: tuple(
        (e.a.name, e.b.name, encode(e.value)) for e in node.entries)),
    n.Spp: (CommandName.SPP.value, lambda node, chunk: tuple((name.name, _params(node)) for name in node.productions)),
    n.VisiconFeatures: (CommandName.ADD_VISICON_FEATURES.value, lambda node, chunk: tuple(
        encode(f) for f in node.features)),
    n.SetVislocDefault: (CommandName.SET_VISLOC_DEFAULT.value, lambda node, chunk: _tests(node.tests)),
    n.DeleteAllVisiconFeatures: (CommandName.DELETE_ALL_VISICON_FEATURES.value, lambda node, chunk: ()),
}


def _command(node: n.Node, sources: Sources, chunk_names: dict[int, str]) -> tuple | None:
    if type(node) not in COMMAND_TABLES:
        return None
    name, args = COMMAND_TABLES[type(node)]
    return (name, args(node, lambda c: chunk_table(c, chunk_names[id(c)], sources)), sources.loc(node.span))


def chunk_names(model: n.Model) -> dict[int, str]:
    """Names for every chunk definition, generating one (as ACT-R does) where none is written."""
    names: dict[int, str] = {}
    counters: dict[str, int] = defaultdict(int)
    for item in model.items:
        if isinstance(item, (n.AddDm, n.DefineChunks, n.SetBufferChunk)):
            for chunk in n.defined_chunks(item):
                if chunk.name is not None:
                    names[id(chunk)] = chunk.name.name
                else:
                    base = chunk.isa.name if chunk.isa else "CHUNK"
                    names[id(chunk)] = f"{base}{counters[base]}"
                    counters[base] += 1
    return names


def model_tables(model: n.Model, sources: Sources) -> dict[str, Any]:
    names = chunk_names(model)
    chunk_types = {}
    productions = []
    commands = []
    for item in model.items:
        if isinstance(item, n.ChunkType):
            chunk_types[item.name.name] = {"slots": tuple(s.name.name for s in item.slots),
                                           "defaults": tuple((s.name.name, encode(s.default)) for s in item.slots
                                                             if s.default is not None),
                                           "parent": item.parent.name if item.parent else None,
                                           "loc": sources.loc(item.span)}
        elif isinstance(item, n.Production):
            productions.append(production_table(item, sources))
        else:
            command = _command(item, sources, names)
            if command is not None:
                commands.append(command)
    return {"FORMAT": FORMAT, "MODEL_NAME": model.name.name, "CHUNK_TYPES": chunk_types,
            "PRODUCTIONS": tuple(productions), "COMMANDS": tuple(commands)}


def lisp_table(files: list[n.ModelFile], sources: Sources) -> tuple:
    """The files' top-level Lisp forms in load order: (expression, loc) pairs."""
    return tuple((encode(item.datum), sources.loc(item.span))
                 for f in files for item in f.items if isinstance(item, n.LispForm))
