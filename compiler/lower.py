"""Lowering: the checked files of a model → one set of rule tables.

ACT-R forms map one to one onto tables; domain and protocol forms become the paper's
chunk-types and chunks (compiler.domain) plus the DOMAIN data the trial runner reads.
"""
from __future__ import annotations

from typing import Any

from dsl import nodes as n
from compiler import extend
from compiler.check import Report, check_files
from compiler.domain import PAPER_TYPES, DomainCheck, lower_domain
from compiler.tables import Sources, lisp_table, model_tables
from ruletables import FORMAT


def lower_files(files: list[n.ModelFile], check: DomainCheck) -> dict[str, Any]:
    sources = Sources([f.path for f in files])
    models = [item for f in files for item in f.items if isinstance(item, n.Model)]
    if models:
        tables = model_tables(models[0], sources)
    else:  # a protocol or domain file on its own: data, no model to run
        tables = {"FORMAT": FORMAT, "MODEL_NAME": None, "CHUNK_TYPES": {}, "PRODUCTIONS": (), "COMMANDS": ()}
    chunks, domain = lower_domain(check, sources)
    if chunks:
        for name, slots in PAPER_TYPES.items():
            tables["CHUNK_TYPES"].setdefault(name, {"slots": slots, "defaults": (), "parent": None, "loc": None})
        tables["COMMANDS"] = (("add-dm", tuple(chunks), chunks[0]["loc"]),) + tables["COMMANDS"]
    tables["SOURCES"] = tuple(sources.files)
    tables["DOMAIN"] = domain
    tables["LISP"] = lisp_table(files, sources)
    return tables


def check_and_lower(files: list[n.ModelFile], report: Report, name: str = "domain") -> dict[str, Any] | None:
    """Run every check across the files (even past shape errors); lower them when none failed.
    `name` names the model of a domain that has none (it runs on the library's)."""
    shaped = bool(report.errors)
    files = extend.resolve(files, report, name)
    domain = DomainCheck(files, report)
    check_files(files, report, PAPER_TYPES if domain.present() else None)
    domain.run()
    if report.errors or shaped:
        return None
    return lower_files(files, domain)
