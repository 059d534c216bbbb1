"""Every kind of production item has exactly one handler in each stage: parser, checker,
table writer and engine. Adding a kind without its handlers fails here, not in a user's model."""
from __future__ import annotations

from pathlib import Path

from compiler import check, tables
from compiler.build import compile_sources
from dsl import nodes as n
from dsl.forms import parse
from ruletables.schema import ActionKind, ConditionKind
from runtime.engine import procedural

GOOD = Path(__file__).resolve().parents[1] / "data" / "good" / "all_features.lisp"


def test_the_checker_has_one_check_per_node_kind():
    assert set(check.CONDITION_CHECKS) == set(n.CONDITIONS)
    assert set(check.ACTION_CHECKS) == set(n.ACTIONS)


def test_the_table_writer_has_one_writer_per_node_kind():
    assert set(tables.CONDITION_TABLES) == set(n.CONDITIONS)
    assert set(tables.ACTION_TABLES) == set(n.ACTIONS)


def test_the_engine_has_one_compiler_per_table_kind():
    assert set(procedural._CONDITIONS) == set(ConditionKind)
    assert set(procedural._ACTIONS) == set(ActionKind)


def _productions():
    model_file, _ = parse(GOOD.read_text(encoding="utf-8"), str(GOOD))
    [model] = [item for item in model_file.items if isinstance(item, n.Model)]
    return [item for item in model.items if isinstance(item, n.Production)]


def test_the_parser_builds_every_node_kind():
    productions = _productions()
    assert {type(c) for p in productions for c in p.lhs} == set(n.CONDITIONS)
    rhs = [a for p in productions for a in p.rhs]
    outputs = [o for a in rhs if isinstance(a, n.Request) for o in a.outputs]
    assert {type(a) for a in rhs + outputs} == set(n.ACTIONS)


def test_the_tables_use_every_kind_and_only_those():
    written = compile_sources([GOOD]).tables["PRODUCTIONS"]
    assert {c["kind"] for p in written for c in p["lhs"]} == {k.value for k in ConditionKind}
    assert {a["kind"] for p in written for a in p["rhs"]} == {k.value for k in ActionKind}
    # plain strings, so the generated module holds only literals of exact built-in types
    assert all(type(a["kind"]) is str for p in written for a in p["rhs"])
