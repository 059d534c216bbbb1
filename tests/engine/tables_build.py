"""Hand-made rule tables (docs/tables.md) for engine tests, independent of the compiler.

Slot tests are written as short strings — "COUNT =NUM1", "- END =NUM1", "SUM NIL" — and
turned into the table encoding here, so a test reads like the ACT-R model it stands for.
"""
from __future__ import annotations

from typing import Any

from ruletables import FORMAT

OPS = ("=", "-", "<", ">", "<=", ">=")


def value(token: str) -> Any:
    if token.startswith("="):
        return ("var", token[1:].upper())
    if token.startswith('"'):
        return ("str", token.strip('"'))
    upper = token.upper()
    if upper == "NIL":
        return None
    if upper == "T":
        return True
    try:
        return int(token)
    except ValueError:
        pass
    try:
        return float(token)
    except ValueError:
        return upper


def test(text: str) -> tuple[str, str, Any]:
    parts = text.split()
    op = "="
    if parts[0] in OPS:
        op, parts = parts[0], parts[1:]
    slot, val = parts
    return (op, slot.upper(), value(val))


def match(buffer: str, isa: str | None, *tests: str, loc: int = 1) -> dict:
    return {"kind": "match", "buffer": buffer.upper(), "isa": isa.upper() if isa else None,
            "tests": tuple(test(t) for t in tests), "loc": (0, loc)}


def query(buffer: str, *tests: str, loc: int = 1) -> dict:
    return {"kind": "query", "buffer": buffer.upper(), "tests": tuple(test(t) for t in tests), "loc": (0, loc)}


def modify(buffer: str, *slots: str, loc: int = 1) -> dict:
    return {"kind": "modify", "buffer": buffer.upper(), "slots": tuple(test(s)[1:] for s in slots), "loc": (0, loc)}


def request(buffer: str, isa: str | None, *tests: str, loc: int = 1) -> dict:
    return {"kind": "request", "buffer": buffer.upper(), "isa": isa.upper() if isa else None,
            "tests": tuple(test(t) for t in tests), "loc": (0, loc)}


def clear(buffer: str, loc: int = 1) -> dict:
    return {"kind": "clear", "buffer": buffer.upper(), "loc": (0, loc)}


def output(*items: str, loc: int = 1) -> dict:
    return {"kind": "output", "args": tuple(value(i) for i in items), "loc": (0, loc)}


def stop(loc: int = 1) -> dict:
    return {"kind": "stop", "loc": (0, loc)}


def production(name: str, lhs: list[dict], rhs: list[dict], loc: int = 1) -> dict:
    return {"name": name.upper(), "loc": (0, loc), "doc": None, "lhs": tuple(lhs), "rhs": tuple(rhs)}


def chunk(name: str, type_: str | None, *slots: str) -> dict:
    return {"name": name.upper(), "type": type_.upper() if type_ else None,
            "slots": tuple(test(s)[1:] for s in slots), "loc": (0, 1)}


def tables(name: str, types: dict[str, tuple[str, ...]], commands: list[tuple], productions: list[dict],
           source: str = "test.lisp") -> dict:
    chunk_types = {t.upper(): {"slots": tuple(s.upper() for s in slots), "parent": None, "loc": (0, 1)}
                   for t, slots in types.items()}
    return {"FORMAT": FORMAT, "COMPILER_VERSION": "test", "SOURCE_HASH": "", "SOURCES": (source,),
            "MODEL_NAME": name.upper(), "CHUNK_TYPES": chunk_types, "PRODUCTIONS": tuple(productions),
            "COMMANDS": tuple(commands), "DOMAIN": None}


def sgp(*pairs: tuple[str, Any]) -> tuple:
    return ("sgp", tuple((k.upper(), v) for k, v in pairs), (0, 1))


def add_dm(*chunks: dict) -> tuple:
    return ("add-dm", tuple(chunks), (0, 1))


def goal_focus(name: str) -> tuple:
    return ("goal-focus", name.upper(), (0, 1))


def with_goal(tables_: dict, goal: str) -> dict:
    """The same model focused on another goal chunk, as the tutorial asks for semantic."""
    commands = tuple(("goal-focus", goal.upper(), c[2]) if c[0] == "goal-focus" else c
                     for c in tables_["COMMANDS"])
    return {**tables_, "COMMANDS": commands}
