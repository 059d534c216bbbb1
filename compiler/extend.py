"""Extension: a model built on a library model, resolved before anything is checked.

`(define-model NAME (:extends LIBRARY) ...)` starts from the library model's items; an item of
the domain's model that declares a production or a chunk-type the library has replaces it in
place, every other item is added after the library's. A domain (files with a scene) that has
no model at all runs on the default library, or on its looking variant (VISION_LIBRARY) when
its scene says `:vision t`. A library model may itself extend another library model. The
library's file may also hold domain forms — its default chains and its tags; a domain's chain
of the same name replaces the library's.

Library models are ACT-R source files `NAME.lisp` in the library directories: the runtime's
models/ folder, after any folders listed in INNERSPEECH_LIBRARY.
"""
from __future__ import annotations

import importlib.util
import os
from dataclasses import replace
from functools import lru_cache
from pathlib import Path

from dsl import nodes as n
from dsl.errors import DiagnosticError, Span
from dsl.forms import parse
from dsl.source import read_source
from compiler.check import Report

DEFAULT_LIBRARY = "INNER-SPEECH"
VISION_LIBRARY = "INNER-SPEECH-VISION"


def library_dirs() -> list[Path]:
    extra = [Path(p) for p in os.environ.get("INNERSPEECH_LIBRARY", "").split(os.pathsep) if p]
    spec = importlib.util.find_spec("runtime")
    shipped = [Path(p) / "models" for p in (spec.submodule_search_locations or [])] if spec else []
    return extra + shipped


def library_files() -> list[Path]:
    """Every library model, folder by folder in the search order (so the first of a name is
    the one used), so that a cache key can cover whichever one a model extends."""
    return [p for d in library_dirs() if d.is_dir() for p in sorted(d.glob("*.lisp"))]


def find_library(name: str) -> Path | None:
    wanted = f"{name.lower()}.lisp"
    return next((p for p in library_files() if p.name.lower() == wanted), None)


@lru_cache(maxsize=8)
def _parsed(path: str, stamp: float) -> n.ModelFile:
    text = read_source(path)
    model_file, diagnostics = parse(text, path)
    errors = [d for d in diagnostics if d.is_error]
    if errors:
        raise DiagnosticError(errors, {path: text})
    return model_file


def _library(name: n.Symbol, report: Report) -> n.ModelFile | None:
    path = find_library(name.text)
    if path is None:
        known = ", ".join(p.stem for p in library_files()) or "none"
        report.error(name.span, f"no library model {name.text} (known: {known})")
        return None
    try:
        stamp = path.stat().st_mtime
    except OSError:
        stamp = 0.0  # gone since the listing: the read below says so
    try:
        return _parsed(str(path), stamp)
    except DiagnosticError as error:
        report.diagnostics.extend(error.diagnostics)
        return None


def _key(item: n.Node) -> tuple[str, str] | None:
    """What a domain item replaces in the library: a production or chunk-type of its name."""
    if isinstance(item, n.Production):
        return ("p", item.name.name)
    if isinstance(item, n.ChunkType):
        return ("chunk-type", item.name.name)
    return None


def merge_models(library: n.Model, own: n.Model) -> n.Model:
    items = list(library.items)
    where = {_key(item): i for i, item in enumerate(items) if _key(item) is not None}
    for item in own.items:
        key = _key(item)
        if key in where:
            items[where[key]] = item
        else:
            items.append(item)
    return replace(own, items=items, extends=None)


def _models(files: list[n.ModelFile]) -> list[n.Model]:
    return [item for f in files for item in f.items if isinstance(item, n.Model)]


def _scene(files: list[n.ModelFile]) -> n.Scene | None:
    return next((item for f in files for item in f.items if isinstance(item, n.Scene)), None)


def _implicit_model(path: str, name: str, scene: n.Scene) -> n.Model:
    span = Span.point(path, 1, 1)
    vision = scene.props.get("vision")
    library = VISION_LIBRARY if isinstance(vision, n.Symbol) and vision.name == "T" else DEFAULT_LIBRARY
    return n.Model(span, n.Symbol(name.upper(), name.lower(), span), [], n.Symbol(library, library.lower(), span))


def resolve(files: list[n.ModelFile], report: Report, name: str) -> list[n.ModelFile]:
    """The files with every (:extends ...) resolved: the library's model merged into the
    domain's, its other forms added unless the domain replaces them. `name` names a model
    made for a domain that has none."""
    models = _models(files)
    scene = _scene(files)
    if not models and scene is not None:
        first = files[0]
        files = [replace(first, items=first.items + [_implicit_model(first.path, name, scene)]), *files[1:]]
        models = _models(files)
    extending = next(((m, m.extends) for m in models if m.extends is not None), None)
    if extending is None:
        return files
    own, library = extending
    library_file = _library(library, report)
    if library_file is None:
        return files
    # a library that extends another comes resolved, its base's other forms after it
    library_files = resolve([library_file], report, library.text)
    library_model = next((m for m in _models(library_files)), None)
    merged = merge_models(library_model, own) if library_model is not None else replace(own, extends=None)
    chains = {c.name.name for f in files for c in f.items if isinstance(c, n.Chain)}
    rest = [replace(f, items=[item for item in f.items if not isinstance(item, (n.Model, n.ClearAll))
                              and not (isinstance(item, n.Chain) and item.name.name in chains)])
            for f in library_files]
    resolved = [replace(f, items=[merged if item is own else item for item in f.items]) for f in files]
    return resolved + rest
