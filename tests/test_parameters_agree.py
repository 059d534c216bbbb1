"""The checker's list of sgp parameters is the runtime's: a model that checks clean never
fails at run time on an unknown parameter, and no runtime parameter is rejected (the traces
the project does not print are accepted by both, when set to nil)."""
from __future__ import annotations

from pathlib import Path

from compiler.build import load_model
from compiler.builtins import SGP_PARAMETERS, SGP_REFUSED, SGP_NIL_ONLY
from runtime.engine.model import Model

ROOT = Path(__file__).resolve().parents[1]


def test_checker_and_runtime_know_the_same_parameters():
    model = Model(load_model(ROOT / "examples" / "count.lisp"))
    assert set(model.params.names()) == SGP_PARAMETERS | set(SGP_NIL_ONLY)
    assert not set(model.params.names()) & set(SGP_REFUSED)
