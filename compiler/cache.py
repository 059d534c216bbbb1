"""The compile cache's file format: the tables as marshal data, signed.

Reading a generated module back means parsing Python literals, which takes seconds for a
model of 100,000 chunks; marshal restores the same tuples and dicts at C speed. marshal
trusts what it reads, so nothing reaches it that this user's own key did not sign: a file
tampered with, cut short, or written by another Python or compiler is refused, and the caller
rebuilds it. Loading never runs code — the tables are plain values, as in a generated module.

    MAGIC
    <format> <compiler version> <python cache tag> <marshal version>\n
    <HMAC-SHA256 of the rest, hex>\n
    <marshal data>
"""
from __future__ import annotations

import hashlib
import hmac
import marshal
import os
import secrets
import sys
from pathlib import Path
from typing import Any

from compiler.version import COMPILER_VERSION
from ruletables import FORMAT

MAGIC = b"innerspeech rule tables\n"
SUFFIX = ".tables"
_KEY_FILE = "key"


def _version_line() -> bytes:
    return f"{FORMAT} {COMPILER_VERSION} {sys.implementation.cache_tag} {marshal.version}\n".encode()


def _key(directory: Path) -> bytes:
    """This user's signing key, made on first use, readable by its owner only."""
    path = directory / _KEY_FILE
    try:
        return path.read_bytes()
    except FileNotFoundError:
        pass
    directory.mkdir(parents=True, exist_ok=True)
    key = secrets.token_bytes(32)
    try:
        fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
    except FileExistsError:  # another process made it first: use theirs
        return path.read_bytes()
    with os.fdopen(fd, "wb") as file:
        file.write(key)
        file.flush()
        os.fsync(file.fileno())
    return key


def _signature(key: bytes, payload: bytes) -> bytes:
    return hmac.new(key, payload, hashlib.sha256).hexdigest().encode()


def dumps(tables: dict[str, Any], directory: Path) -> bytes:
    """The cache file's bytes for `tables`, signed with the key kept in `directory`."""
    payload = _version_line() + marshal.dumps(tables)
    return MAGIC + _signature(_key(directory), payload) + b"\n" + payload


def loads(data: bytes, directory: Path) -> dict[str, Any] | None:
    """The tables a cache file holds, or None when it is not one this compiler wrote for this
    user (wrong magic or version, a bad signature, a short file)."""
    if not data.startswith(MAGIC):
        return None
    signature, _, payload = data[len(MAGIC):].partition(b"\n")
    try:
        key = (directory / _KEY_FILE).read_bytes()
    except OSError:
        return None
    if not hmac.compare_digest(signature, _signature(key, payload)):
        return None
    version, _, body = payload.partition(b"\n")
    if version + b"\n" != _version_line():
        return None
    tables = marshal.loads(body)
    return tables if isinstance(tables, dict) else None
