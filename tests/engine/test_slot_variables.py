"""Slot names given by variables (ACT-R 7.27's dynamic pattern matching): the traces Lisp prints
are checked line for line by the reference models var_slots and var_slots_negated
(test_reference_models.py); what is not built yet is refused where it happens."""
from __future__ import annotations

from pathlib import Path

from runtime.cli import main

REFERENCE = Path(__file__).resolve().parents[1] / "data" / "reference"


def test_production_compilation_of_such_productions_is_refused_where_it_happens(tmp_path, capsys):
    source = tmp_path / "m.lisp"
    source.write_text((REFERENCE / "var_slots.lisp").read_text().replace(":trace-detail high)", ":trace-detail high :epl t)"))
    assert main(["run", str(source), "--time", "20"]) == 1
    err = capsys.readouterr().err
    assert f"{source}:16: error in production ASK at 0.050 s: production compilation (:epl t) of a production " \
           "whose slots are named by variables is not supported" in err
