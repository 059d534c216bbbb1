"""Rule tables → the text of a generated Python module, through a jinja2 template.

Every interpolation passes `finalize`, which admits only literals of safe types and writes
them with repr(); the only names the module defines are fixed ones that pass an identifier
check. The result is parsed with `ast` before anyone may save it.
"""
from __future__ import annotations

import ast
import keyword
import math
from importlib import resources
from typing import Any

import jinja2

from compiler.version import COMPILER_VERSION

# The names a module defines, in the order they are written.
TABLE_NAMES = ("FORMAT", "COMPILER_VERSION", "SOURCE_HASH", "SOURCES", "MODEL_NAME", "CHUNK_TYPES",
               "PRODUCTIONS", "COMMANDS", "INDEX", "SOURCE_MAP", "DOMAIN", "LISP")


class UnsafeValue(TypeError):
    pass


def literal(value: Any) -> str:
    """repr() of a value made only of None, bool, int, finite float, str, tuple and dict."""
    _check(value)
    return repr(value)


def _check(value: Any) -> None:
    # exact types: a subclass could override __repr__ and write code into the module
    if value is None or type(value) in (bool, int, str):
        return
    if type(value) is float:
        if not math.isfinite(value):
            raise UnsafeValue(f"non-finite number {value!r} cannot be written as a literal")
        return
    if type(value) is tuple:
        for item in value:
            _check(item)
        return
    if type(value) is dict:
        for key, item in value.items():
            if type(key) not in (str, int, bool, tuple):
                raise UnsafeValue(f"unsafe key type {type(key).__name__}")
            _check(key)
            _check(item)
        return
    raise UnsafeValue(f"unsafe value type {type(value).__name__}")


def identifier(name: str) -> str:
    if not (isinstance(name, str) and name.isidentifier() and not keyword.iskeyword(name) and name in TABLE_NAMES):
        raise UnsafeValue(f"not an allowed module name: {name!r}")
    return name


class _Identifier(str):
    """Marks a template value as already checked by the `identifier` filter."""


def _environment() -> jinja2.Environment:
    env = jinja2.Environment(
        loader=jinja2.FunctionLoader(lambda name: resources.files("compiler").joinpath("templates", name).read_text("utf-8")),
        undefined=jinja2.StrictUndefined,
        autoescape=False,
        keep_trailing_newline=True,
        trim_blocks=True,
        lstrip_blocks=True,
        finalize=lambda value: value if isinstance(value, _Identifier) else literal(value),
    )
    env.filters["identifier"] = lambda name: _Identifier(identifier(name))
    return env


_ENV = _environment()


def render(tables: dict[str, Any]) -> str:
    """The module text for `tables` (a dict with every name of TABLE_NAMES)."""
    missing = [name for name in TABLE_NAMES if name not in tables]
    if missing:
        raise UnsafeValue(f"tables lack {', '.join(missing)}")
    text = _ENV.get_template("module.py.j2").render(
        compiler_version=COMPILER_VERSION,
        sources=tables["SOURCES"],
        names=[(name, tables[name]) for name in TABLE_NAMES],
    )
    ast.parse(text)
    return text


def load_text(text: str) -> dict[str, Any]:
    """Read a generated module back without executing it: each assignment by literal_eval."""
    tree = ast.parse(text)
    out: dict[str, Any] = {}
    for stmt in tree.body:
        if not (isinstance(stmt, ast.Assign) and len(stmt.targets) == 1 and isinstance(stmt.targets[0], ast.Name)):
            raise UnsafeValue(f"line {stmt.lineno}: a generated module holds only NAME = literal")
        out[identifier(stmt.targets[0].id)] = ast.literal_eval(stmt.value)
    return out
