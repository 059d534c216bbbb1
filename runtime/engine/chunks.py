"""Chunks, their names, and the copies buffers hold.

A buffer never holds a chunk of declarative memory itself: it holds a copy (named like ACT-R
names them, `A-0`, `A-1` …) so productions can modify it freely. When the copy leaves the
buffer, declarative memory either merges it into an equal chunk it already has — the copy's
name then becomes an alias of that chunk and the chunk gains a reference — or stores it as a
new chunk. Two chunks are equal when they have the same non-NIL slot values, the chunk-type
playing no part, as in ACT-R 7.

Slot values use the table encoding: a symbol (upper-case `str`, which names a chunk), a
number, `None` (NIL), `True` (T) or a tagged tuple such as `("str", "hello")`.
"""
from __future__ import annotations

from collections import defaultdict
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

MergeKey = tuple[tuple[str, Any], ...]


@dataclass(eq=False, slots=True)
class Chunk:
    name: str
    type: str | None
    slots: dict[str, Any]
    # declarative memory's bookkeeping; meaningless until `in_dm`
    in_dm: bool = False
    creation_ms: int = 0
    n_refs: float = 0  # a count, fractional only when set-base-levels says so
    ref_times_ms: list[float] = field(default_factory=list)
    base_level: float | None = None  # set by set-base-levels when :bll is NIL
    permanent_noise: float | None = None  # drawn the first time its activation is computed, as ACT-R does
    # where ACT-R's memory lists it: its slot signature's group (in order of first use) and its place
    dm_group: int = 0
    dm_order: int = 0
    # the DM chunk a buffer copy was made from, so an unmodified copy merges without a search
    origin: Chunk | None = None
    _key: MergeKey | None = None

    def get(self, slot: str) -> Any:
        return self.slots.get(slot)

    def modified(self) -> None:
        self._key = None
        self.origin = None


def is_chunk_value(value: Any) -> bool:
    """Symbols name chunks; numbers, strings, T and keywords do not."""
    return isinstance(value, str) and not value.startswith(":")


@dataclass
class ChunkStore:
    """Every chunk of a model by name, the aliases merging leaves, and ACT-R's name counters."""

    chunks: dict[str, Chunk] = field(default_factory=dict)
    aliases: dict[str, str] = field(default_factory=dict)
    _counters: dict[str, int] = field(default_factory=lambda: defaultdict(int))
    # called with a chunk before it is copied (declarative memory settles its permanent noise)
    before_copy: Callable[[Chunk], None] | None = None

    def reset(self) -> None:
        self.chunks.clear()
        self.aliases.clear()
        self._counters.clear()

    def new_name(self, prefix: str) -> str:
        """`prefix` followed by the next free number, as ACT-R's new-name makes it."""
        while True:
            name = f"{prefix}{self._counters[prefix]}"
            self._counters[prefix] += 1
            if name not in self.chunks and name not in self.aliases:
                return name

    def add(self, chunk: Chunk) -> Chunk:
        if chunk.name in self.chunks or chunk.name in self.aliases:
            raise ValueError(f"chunk {chunk.name} already exists")
        self.chunks[chunk.name] = chunk
        return chunk

    def create(self, type_: str | None, slots: dict[str, Any], prefix: str | None = None) -> Chunk:
        return self.add(Chunk(self.new_name(prefix or type_ or "CHUNK"), type_, slots))

    def discard(self, name: str) -> None:
        """Forget a chunk made in vain; its name stays used, as ACT-R's counters keep it."""
        self.chunks.pop(name, None)

    def get(self, name: str) -> Chunk | None:
        return self.chunks.get(self.aliases.get(name, name))

    def canonical(self, value: Any) -> Any:
        return self.aliases.get(value, value) if isinstance(value, str) else value

    def copy(self, chunk: Chunk) -> Chunk:
        """The copy a buffer holds: same type and slots, a fresh `NAME-k` name."""
        if self.before_copy is not None:
            self.before_copy(chunk)
        dup = self.add(Chunk(self.new_name(chunk.name + "-"), chunk.type, dict(chunk.slots)))
        dup.permanent_noise = chunk.permanent_noise
        dup.origin = chunk if chunk.in_dm else chunk.origin
        dup._key = chunk._key
        return dup

    def merge_key(self, chunk: Chunk) -> MergeKey:
        if chunk._key is None:
            aliases = self.aliases
            if aliases:
                pairs = [(slot, aliases.get(v, v) if isinstance(v, str) else v)
                         for slot, v in chunk.slots.items() if v is not None]
            else:  # as at add-dm: no name stands for another yet
                pairs = [item for item in chunk.slots.items() if item[1] is not None]
            pairs.sort()
            chunk._key = tuple(pairs)
        return chunk._key

    def alias(self, chunk: Chunk, target: Chunk) -> None:
        """`chunk` was merged into `target`: its name now refers to `target`."""
        self.chunks.pop(chunk.name, None)
        self.aliases[chunk.name] = target.name
