"""What several modules compute the same way: ACT-R's slot tests.

A leaf: it imports only other leaves (errors, slot equality), so procedural, declarative and
audio can share it without importing each other.
"""
from __future__ import annotations

from typing import Any

from runtime.engine.errors import ModuleError
from runtime.engine.slot_equality import slot_equal


def compare(op: str, have: Any, want: Any) -> bool:
    """A slot test `op` (= - < > <= >=) of the value a chunk has against the one wanted, `=`
    being ACT-R's slot equality; the ordering tests hold only between numbers, as in ACT-R."""
    if op == "=":
        return slot_equal(have, want)
    if op == "-":
        return not slot_equal(have, want)
    if not (isinstance(have, (int, float)) and isinstance(want, (int, float))) or isinstance(have, bool):
        return False
    if op == "<":
        return have < want
    if op == ">":
        return have > want
    if op == "<=":
        return have <= want
    if op == ">=":
        return have >= want
    raise ModuleError(f"unknown slot test {op}")

