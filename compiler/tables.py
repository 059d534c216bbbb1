"""Model AST → the rule tables of docs/tables.md (plain literals, no code)."""
from __future__ import annotations

from collections import defaultdict
from dataclasses import dataclass, field
from typing import Any

from dsl import nodes as n
from dsl.errors import Span
from compiler.values import encode, symbol_value

FORMAT = 1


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


def _condition(node: n.Node, sources: Sources) -> dict:
    loc = sources.loc(node.span)
    if isinstance(node, n.BufferTest):
        return {"kind": "match", "buffer": node.buffer.name, "isa": node.isa.name if node.isa else None,
                "tests": _tests(node.tests), "loc": loc}
    if isinstance(node, n.BufferQuery):
        return {"kind": "query", "buffer": node.buffer.name, "tests": _tests(node.tests), "loc": loc}
    if isinstance(node, n.EvalForm):
        return {"kind": "eval", "expr": encode(node.expr), "loc": loc}
    if isinstance(node, n.BindForm):
        return {"kind": "bind", "var": node.var.name[1:], "expr": encode(node.expr), "loc": loc}
    raise TypeError(node)


def _actions(node: n.Node, sources: Sources) -> list[dict]:
    loc = sources.loc(node.span)
    if isinstance(node, n.Modify):
        return [{"kind": "modify", "buffer": node.buffer.name, "slots": _slots(node.slots), "loc": loc}]
    if isinstance(node, n.Request):
        outputs = [a for o in node.outputs for a in _actions(o, sources)]
        if node.chunk is not None:
            return outputs + [{"kind": "request-chunk", "buffer": node.buffer.name,
                               "chunk": symbol_value(node.chunk), "loc": loc}]
        return outputs + [{"kind": "request", "buffer": node.buffer.name,
                           "isa": node.isa.name if node.isa else None, "tests": _tests(node.tests), "loc": loc}]
    if isinstance(node, n.Clear):
        return [{"kind": "clear", "buffer": node.buffer.name, "loc": loc}]
    if isinstance(node, n.Overwrite):
        if node.chunk is not None:
            return [{"kind": "overwrite", "buffer": node.buffer.name, "chunk": symbol_value(node.chunk), "loc": loc}]
        return [{"kind": "overwrite", "buffer": node.buffer.name, "slots": _slots(node.slots), "loc": loc}]
    if isinstance(node, n.Output):
        value = encode(node.value)
        args = value[1] if isinstance(value, tuple) and value[0] == "list" else value
        return [{"kind": "output", "args": args, "loc": loc}]
    if isinstance(node, n.EvalForm):
        return [{"kind": "eval", "expr": encode(node.expr), "loc": loc}]
    if isinstance(node, n.BindForm):
        return [{"kind": "bind", "var": node.var.name[1:], "expr": encode(node.expr), "loc": loc}]
    if isinstance(node, n.Stop):
        return [{"kind": "stop", "loc": loc}]
    raise TypeError(node)


def production_table(p: n.Production, sources: Sources) -> dict:
    return {"name": p.name.name, "loc": sources.loc(p.span), "doc": p.doc.value if p.doc else None,
            "lhs": tuple(_condition(c, sources) for c in p.lhs),
            "rhs": tuple(a for node in p.rhs for a in _actions(node, sources))}


def _number(datum) -> Any:
    return None if datum is None else encode(datum)


def _params(node: n.Sgp | n.Spp) -> tuple:
    return tuple((p.name.name, encode(p.value)) for p in node.params)


# Each model command's table name and arguments, by node type: (node, chunk table) -> args.
COMMAND_TABLES = {
    n.Sgp: ("sgp", lambda node, chunk: _params(node)),
    n.AddDm: ("add-dm", lambda node, chunk: tuple(chunk(c) for c in node.chunks)),
    n.DefineChunks: ("define-chunks", lambda node, chunk: tuple(chunk(c) for c in node.chunks)),
    n.GoalFocus: ("goal-focus", lambda node, chunk: node.chunk.name),
    n.SetBaseLevels: ("set-base-levels", lambda node, chunk: tuple(
        (e.chunk.name, encode(e.value), _number(e.creation)) for e in node.entries)),
    n.SetAllBaseLevels: ("set-all-base-levels", lambda node, chunk: (encode(node.value), _number(node.creation))),
    n.SetSimilarities: ("set-similarities", lambda node, chunk: tuple(
        (e.a.name, e.b.name, encode(e.value)) for e in node.entries)),
    n.Spp: ("spp", lambda node, chunk: tuple((name.name, _params(node)) for name in node.productions)),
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
        if isinstance(item, (n.AddDm, n.DefineChunks)):
            for chunk in item.chunks:
                if chunk.name is not None:
                    names[id(chunk)] = chunk.name.name
                else:
                    base = chunk.isa.name if chunk.isa else "CHUNK"
                    names[id(chunk)] = f"{base}{counters[base]}"
                    counters[base] += 1
    return names


def build_index(productions: tuple[dict, ...]) -> dict:
    by_type: dict[tuple, list[int]] = defaultdict(list)
    by_constant: dict[tuple, list[int]] = defaultdict(list)
    buffers: dict[str, list[int]] = defaultdict(list)
    for i, p in enumerate(productions):
        for cond in p["lhs"]:
            if cond["kind"] != "match":
                continue
            buffer = cond["buffer"]
            if i not in buffers[buffer]:
                buffers[buffer].append(i)
            if cond["isa"] is not None and i not in by_type[(buffer, cond["isa"])]:
                by_type[(buffer, cond["isa"])].append(i)
            for op, slot, value in cond["tests"]:
                constant = not (isinstance(value, tuple) and value[0] == "var")
                key = (buffer, slot, value)
                if op == "=" and constant and i not in by_constant[key]:
                    by_constant[key].append(i)
    freeze = lambda d: {k: tuple(v) for k, v in sorted(d.items(), key=lambda kv: repr(kv[0]))}
    return {"by_buffer_type": freeze(by_type), "by_constant": freeze(by_constant), "buffers": freeze(buffers)}


def model_tables(model: n.Model, sources: Sources) -> dict[str, Any]:
    names = chunk_names(model)
    chunk_types = {}
    productions = []
    commands = []
    source_map: dict[str, tuple[int, int]] = {}
    for item in model.items:
        if isinstance(item, n.ChunkType):
            chunk_types[item.name.name] = {"slots": tuple(s.name.name for s in item.slots),
                                           "defaults": tuple((s.name.name, encode(s.default)) for s in item.slots
                                                             if s.default is not None),
                                           "parent": item.parent.name if item.parent else None,
                                           "loc": sources.loc(item.span)}
            source_map[f"chunk-type:{item.name.name}"] = sources.loc(item.span)
        elif isinstance(item, n.Production):
            table = production_table(item, sources)
            productions.append(table)
            source_map[f"production:{table['name']}"] = table["loc"]
        else:
            command = _command(item, sources, names)
            if command is not None:
                commands.append(command)
                if command[0] in ("add-dm", "define-chunks"):
                    for chunk in command[1]:
                        source_map[f"chunk:{chunk['name']}"] = chunk["loc"]
    productions_t = tuple(productions)
    return {"FORMAT": FORMAT, "MODEL_NAME": model.name.name, "CHUNK_TYPES": chunk_types,
            "PRODUCTIONS": productions_t, "COMMANDS": tuple(commands), "INDEX": build_index(productions_t),
            "SOURCE_MAP": source_map}


def lisp_table(files: list[n.ModelFile], sources: Sources) -> tuple:
    """The files' top-level Lisp forms in load order: (expression, loc) pairs."""
    return tuple((encode(item.datum), sources.loc(item.span))
                 for f in files for item in f.items if isinstance(item, n.LispForm))
