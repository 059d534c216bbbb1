"""What several modules compute the same way: slot tests and ACT-R's logistic noise.

A leaf: it imports only other leaves (errors, slot equality), so procedural, declarative and
audio can share it without importing each other.
"""
from __future__ import annotations

import math
from typing import Any, Protocol

from runtime.engine.errors import ModuleError
from runtime.engine.slot_equality import slot_equal


class Uniform(Protocol):
    """The part of the model's seeded generator that noise needs (stdlib `random.Random`)."""

    def random(self) -> float: ...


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


def logistic_noise(rng: Uniform, s: float) -> float:
    """s·ln((1−p)/p), p uniform but kept inside [0.0001, 0.9999] as ACT-R's act-r-noise does."""
    p = min(max(rng.random(), 0.0001), 0.9999)
    return s * math.log((1.0 - p) / p)
