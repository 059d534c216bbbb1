"""The engine's errors share one root, keep their causes, and reach the CLI as messages."""
from __future__ import annotations

import inspect
import subprocess
import sys
from pathlib import Path

import pytest

from runtime.engine import errors
from runtime.engine.errors import EngineError, ModelError, ParameterError
from runtime.engine.model import Model
from tests.engine.tables_build import sgp, tables

ROOT = Path(__file__).resolve().parents[2]


def test_every_engine_error_has_the_one_root():
    classes = [c for _, c in inspect.getmembers(errors, inspect.isclass) if c.__module__ == errors.__name__]
    assert len(classes) == 7
    assert all(issubclass(c, EngineError) for c in classes)
    # the name no longer shadows Python's own BufferError
    assert not hasattr(errors, "BufferError")


def test_a_command_error_keeps_its_cause():
    with pytest.raises(ModelError, match=r"test\.lisp:1: sgp: unknown parameter :NO-SUCH") as caught:
        Model(tables("m", {}, [sgp((":NO-SUCH", 1))], []))
    assert isinstance(caught.value.__cause__, ParameterError)


def test_the_cli_reports_an_engine_error_without_a_traceback(tmp_path):
    model = tmp_path / "m.lisp"
    model.write_text("(define-model m\n  (chunk-type g state)\n  (add-dm (go isa g state go))\n  (goal-focus go)\n"
                     "  (p divide =goal> state go ==> !eval! (/ 1 0) -goal>))\n")
    result = subprocess.run([sys.executable, "-m", "runtime.cli", "run", str(model)], cwd=ROOT,
                            capture_output=True, text=True, timeout=120)
    assert "Traceback" not in result.stderr
    assert result.returncode == 1
    assert "m.lisp:5: error in production DIVIDE at 0.050 s: /: division by zero" in result.stderr
