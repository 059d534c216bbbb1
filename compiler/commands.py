"""`innerspeech check` and `innerspeech compile`."""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from compiler.build import Compiled, compile_sources, source_files, write_atomic
from dsl.errors import DiagnosticError
from dsl.source import os_reason


def _compile(target: str) -> tuple[list[Path], Compiled | None, int]:
    try:
        files = source_files(target)
    except OSError as error:  # no such file; or a directory it may not list, a name too long ...
        # source_files' own errors carry their message; the system's are said the same way
        said = str(error) if error.errno is None else f"{target}: cannot read: {os_reason(error)}"
        print(f"innerspeech: {said}", file=sys.stderr)
        return [], None, 1
    try:
        compiled = compile_sources(files)
    except DiagnosticError as error:
        print(error.render(), file=sys.stderr)
        errors = sum(d.is_error for d in error.diagnostics)
        print(f"{errors} error{'s' * (errors != 1)}", file=sys.stderr)
        return files, None, 1
    for warning in compiled.warnings:
        print(warning.render(), file=sys.stderr)
    return files, compiled, 0


def check(args: argparse.Namespace) -> int:
    status = 0
    for target in args.files:
        files, _, code = _compile(target)
        status = max(status, code)
        if code == 0:
            print(f"{target}: ok ({len(files)} file{'s' * (len(files) != 1)})")
    return status


def compile_(args: argparse.Namespace) -> int:
    files, compiled, code = _compile(args.source)
    if compiled is None:
        return code
    out = Path(args.output) if args.output else Path(f"{Path(args.source).stem}_tables.py")
    if out.is_dir():
        out = out / f"{Path(args.source).stem}_tables.py"
    try:
        write_atomic(out, compiled.text)
    except OSError as error:
        blocker = next((p for p in out.parents if p.exists() and not p.is_dir()), None)
        reason = f"{blocker} is not a directory" if blocker else os_reason(error)
        print(f"innerspeech: cannot write {out}: {reason}", file=sys.stderr)
        return 1
    print(f"wrote {out}")
    return 0


def main(args: argparse.Namespace) -> int:
    return check(args) if args.command == "check" else compile_(args)
