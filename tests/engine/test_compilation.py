"""Production compilation beyond the reference traces: a reset forgets what was learned."""
from __future__ import annotations

from pathlib import Path

import pytest

from compiler.build import load_model
from runtime.engine.model import Model
from runtime.engine.procedural import ProductionError
from runtime.engine.trace import RecordingSink

REFERENCE = Path(__file__).resolve().parents[2] / "tests" / "data" / "reference"


def test_a_reset_drops_the_compiled_productions_and_the_run_repeats():
    sink = RecordingSink()
    model = Model(load_model(REFERENCE / "compile_count.lisp"), sinks=[sink])
    users = [p.name for p in model.procedural.productions]
    model.run(20)
    first = sink.lines()
    learned = [p.name for p in model.procedural.productions]
    assert learned[:len(users)] == users and len(learned) > len(users)
    assert model.procedural.find("PRODUCTION0") is not None
    model.reset()
    assert [p.name for p in model.procedural.productions] == users
    assert model.procedural.find("PRODUCTION0") is None
    sink.records.clear()
    model.run(20)
    # ACT-R's reset releases the generated names too: PRODUCTION0 … again, the same trace
    assert sink.lines() == first


def test_production_compilation_with_ppm_set_by_a_client_is_refused_where_it_happens():
    # the checker refuses :epl with :ppm in a model file (tests/data/bad/epl_ppm.lisp); a client's sgp can set it
    model = Model(load_model(REFERENCE / "compile_count.lisp"), sinks=[RecordingSink()])
    model.params.set(":PPM", 1)
    with pytest.raises(ProductionError, match=r"production compilation \(:epl t\) with :ppm is not supported"):
        model.run(20)
