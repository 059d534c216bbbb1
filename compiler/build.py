"""Compile-and-cache: sources → checked tables → cached tables (or a generated module),
rebuilt whenever stale.

The cache key covers the sources' bytes, the compiler version and the language's own code;
a cache entry (compiler.cache) is verified — its signature, then its SOURCE_HASH and
COMPILER_VERSION — before it is used.
"""
from __future__ import annotations

import hashlib
import os
import stat
from dataclasses import dataclass
from functools import cached_property, lru_cache
from pathlib import Path
from typing import Any

import compiler
import dsl
import geometry
import ruletables
from compiler import cache, codegen
from compiler.check import Report
from compiler.extend import library_files
from compiler.lower import check_and_lower
from compiler.version import COMPILER_VERSION
from dsl.errors import Diagnostic, DiagnosticError
from dsl.forms import parse
from dsl.source import MAX_FILE_BYTES, read_source
from ruletables.bulk import collector_paused

SOURCE_SUFFIXES = (".lisp", ".actr", ".lsp", ".cl")


@dataclass
class Compiled:
    tables: dict[str, Any]
    warnings: list[Diagnostic]

    @cached_property
    def text(self) -> str:
        """The generated module: written only when asked for (`innerspeech compile`), as the
        cache keeps the tables in its own format."""
        return codegen.render(self.tables)


PROTOCOL_FILE = "protocol.actr"


def source_files(target: str | Path, trials: str | Path | None = None) -> list[Path]:
    """A file, or every model file of a directory (a domain) in name order; `trials` names a
    protocol file that replaces the domain's own protocol.actr."""
    if trials is not None:
        extra = Path(trials)
        if not extra.is_file():
            raise FileNotFoundError(f"{extra}: no such file")
        return [p for p in source_files(target) if p.name != PROTOCOL_FILE] + [extra]
    path = Path(target)
    if path.is_dir():
        files = sorted(p for p in path.iterdir() if p.suffix in SOURCE_SUFFIXES and p.is_file())
        if not files:
            raise FileNotFoundError(f"{path}: no model files ({', '.join(SOURCE_SUFFIXES)}) in this directory")
        return files
    if not path.exists():
        raise FileNotFoundError(f"{path}: no such file or directory")
    return [path]


# The packages the compiler's output depends on: the language, the compiler, the tables' schema
# and the scene geometry.
LANGUAGE_PACKAGES = (dsl, compiler, ruletables, geometry)


@lru_cache(maxsize=1)
def _language_digest() -> str:
    """A digest of LANGUAGE_PACKAGES, so a changed compiler never reuses a cache."""
    digest = hashlib.sha256()
    for package in LANGUAGE_PACKAGES:
        root = Path(str(package.__file__)).parent
        for path in sorted(root.rglob("*")):
            if path.suffix in (".py", ".lark", ".j2"):
                digest.update(path.relative_to(root).as_posix().encode())
                digest.update(path.read_bytes())
    return digest.hexdigest()


def source_hash(files: list[Path]) -> str:
    """Covers the library models too: a domain that extends one is stale when it changes."""
    digest = hashlib.sha256(COMPILER_VERSION.encode())
    digest.update(_language_digest().encode())
    for path in files + library_files():
        digest.update(str(path).encode() + b"\0")
        _hash_file(digest, path)
        digest.update(b"\0")
    return digest.hexdigest()


def _hash_file(digest, path: Path) -> None:
    """The file's bytes, read in pieces; a file the reader refuses (unreadable, not a regular
    file, too big) adds its state instead, so that compiling it says why."""
    try:
        info = path.stat()
        if not stat.S_ISREG(info.st_mode) or info.st_size > MAX_FILE_BYTES:
            raise OSError("refused")
        with path.open("rb") as stream:
            for piece in iter(lambda: stream.read(1 << 20), b""):
                digest.update(piece)
    except (OSError, ValueError):
        digest.update(b"\0unreadable\0" + os.urandom(16))  # never a cache hit


def compile_sources(files: list[Path], key: str | None = None) -> Compiled:
    """Parse, check and lower; raise DiagnosticError with every error (warnings included).
    `key` is the sources' `source_hash`, when the caller has already computed it."""
    with collector_paused():
        return _compile_sources(files, source_hash(files) if key is None else key)


def _compile_sources(files: list[Path], key: str) -> Compiled:
    report = Report()
    texts: dict[str, str] = {}  # what each file's diagnostics show their lines from
    readable = []
    for p in files:
        try:
            texts[str(p)] = read_source(p)
        except DiagnosticError as error:  # not UTF-8, beyond a limit, unreadable
            report.diagnostics.extend(error.diagnostics)
            texts.update(error.sources)
        else:
            readable.append(str(p))
    parsed = []
    for name in readable:
        try:
            model_file, diagnostics = parse(texts[name], name)
        except DiagnosticError as error:
            report.diagnostics.extend(error.diagnostics)
            continue
        report.diagnostics.extend(diagnostics)
        parsed.append(model_file)
    tables = check_and_lower(parsed, report, model_name(files)) if parsed and len(parsed) == len(files) else None
    if report.errors or tables is None:
        raise DiagnosticError(report.diagnostics, texts)
    tables["SOURCE_HASH"] = key
    tables["COMPILER_VERSION"] = COMPILER_VERSION
    return Compiled(tables, [d for d in report.diagnostics if not d.is_error])


def model_name(files: list[Path]) -> str:
    """The name of the model a domain without one runs: its directory's (or file's) name."""
    stem = files[0].parent.name if len(files) > 1 else files[0].stem
    return "".join(c if c.isalnum() else "-" for c in stem).strip("-").lower() or "domain"


def cache_dir() -> Path:
    root = os.environ.get("INNERSPEECH_CACHE") or os.path.join(
        os.environ.get("XDG_CACHE_HOME") or os.path.expanduser("~/.cache"), "innerspeech")
    return Path(root) / "compiled"


def _cache_path(files: list[Path], key: str) -> Path:
    stem = files[0].parent.name if len(files) > 1 else files[0].stem
    safe = "".join(c if c.isalnum() or c in "-_" else "_" for c in stem)[:40]
    return cache_dir() / f"{safe}-{key[:16]}{cache.SUFFIX}"


def load_model(target: str | Path, trials: str | Path | None = None) -> dict[str, Any]:
    """The tables for a model file or domain directory, from the cache when it is fresh."""
    files = source_files(target, trials)
    key = source_hash(files)
    path = _cache_path(files, key)
    try:
        with collector_paused():
            tables = cache.loads(path.read_bytes(), path.parent)
    except (OSError, ValueError, EOFError, TypeError):  # absent, unreadable or damaged: rebuilt below
        tables = None
    if tables is not None and tables.get("SOURCE_HASH") == key and tables.get("COMPILER_VERSION") == COMPILER_VERSION:
        return tables
    compiled = compile_sources(files, key)
    write_atomic(path, cache.dumps(compiled.tables, path.parent))
    return compiled.tables


def write_atomic(path: Path, data: str | bytes) -> None:
    """Write `data` to `path` whole or not at all: a full disk or a crash leaves the old file
    as it was, and no partial file behind."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(f".{os.getpid()}.tmp")
    try:
        with open(tmp, "wb") as file:
            file.write(data.encode("utf-8") if isinstance(data, str) else data)
            file.flush()
            os.fsync(file.fileno())
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
