"""`innerspeech new NAME [--dir DIR]`: a minimal domain that checks clean and runs at once.

The domain is data files only, copied from the package (runtime/scaffold/): it runs on the
shared inner-speech model, whose name for it is the directory's.
"""
from __future__ import annotations

import argparse
import re
import sys
from importlib import resources
from pathlib import Path

# A model name is an ACT-R symbol; a directory name is also what the author types later.
_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_-]*")


def scaffold(name: str, target: Path) -> list[Path]:
    """Write the template domain into `target` (which must not exist); the files written."""
    if not _NAME.fullmatch(name):
        raise ValueError(f"{name!r} is not a domain name: use letters, digits, '-' and '_', starting with a letter")
    if target.exists():
        raise FileExistsError(f"{target} already exists: choose another name or --dir, nothing was overwritten")
    target.mkdir(parents=True)
    written = []
    for template in sorted(resources.files("runtime").joinpath("scaffold").iterdir(), key=lambda t: t.name):
        if not template.name.endswith(".actr"):
            continue
        path = target / template.name
        path.write_text(template.read_text(encoding="utf-8"), encoding="utf-8")
        written.append(path)
    return written


def main(args: argparse.Namespace) -> int:
    target = Path(args.dir) if args.dir else Path(args.name)
    try:
        written = scaffold(args.name, target)
    except (ValueError, FileExistsError) as error:
        print(f"innerspeech: {error}", file=sys.stderr)
        return 1
    print(f"created {target} ({len(written)} files): try\n"
          f"  innerspeech check {target}\n"
          f"  innerspeech experiment {target}")
    return 0
