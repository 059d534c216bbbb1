"""Buffers: what each holds, and the ACT-R rules for setting, modifying, clearing and querying.

* Setting copies the chunk into the buffer; a chunk already there is cleared first.
* Clearing hands the chunk to the `on_clear` listeners (declarative memory merges it).
* Overwriting (`@buffer>`) replaces the chunk without clearing it, so nothing is merged.
* Clearing also resets the buffer's failure flag, even when the buffer is empty.
* Strict harvesting: a buffer a production tests on its LHS (`=buffer>`, or `?buffer> buffer
  failure`) and names in no RHS action is cleared when the production fires, unless
  `:do-not-harvest` names it.
"""
from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from runtime.engine.chunks import Chunk, ChunkStore
from runtime.engine.errors import BufferConfigError

if TYPE_CHECKING:
    from runtime.engine.module import Module


@dataclass(eq=False)
class Buffer:
    name: str
    module: Module
    activation_param: str | None = None
    chunk: Chunk | None = None
    requested: bool = False  # whether the chunk now held came from a request
    failure: bool = False  # the module's last request for this buffer failed


ClearListener = Callable[[Buffer, Chunk], None]


@dataclass
class BufferSet:
    store: ChunkStore
    buffers: dict[str, Buffer] = field(default_factory=dict)
    on_clear: list[ClearListener] = field(default_factory=list)

    def add(self, buffer: Buffer) -> None:
        if buffer.name in self.buffers:
            raise BufferConfigError(f"two modules define the buffer {buffer.name}")
        self.buffers[buffer.name] = buffer

    def __getitem__(self, name: str) -> Buffer:
        try:
            return self.buffers[name]
        except KeyError as exc:
            raise BufferConfigError(f"no buffer named {name}") from exc

    def __contains__(self, name: str) -> bool:
        return name in self.buffers

    def reset(self) -> None:
        for b in self.buffers.values():
            b.chunk = None
            b.requested = False
            b.failure = False

    def chunk(self, name: str) -> Chunk | None:
        return self[name].chunk

    def set_chunk(self, name: str, chunk: Chunk, requested: bool = True, copy: bool = True) -> Chunk:
        """`copy=False` for a chunk made for the buffer from a spec: ACT-R puts that one in as it is."""
        buffer = self[name]
        if buffer.chunk is not None:
            self.clear(name)
        held = self.store.copy(chunk) if copy else chunk
        buffer.chunk = held
        buffer.requested = requested
        buffer.failure = False
        return held

    def overwrite(self, name: str, chunk: Chunk) -> None:
        buffer = self[name]
        buffer.chunk = self.store.copy(chunk)
        buffer.requested = False

    def clear(self, name: str) -> Chunk | None:
        buffer = self[name]
        buffer.failure = False
        chunk = buffer.chunk
        if chunk is None:
            return None
        buffer.chunk = None
        buffer.requested = False
        for listener in self.on_clear:
            listener(buffer, chunk)
        buffer.module.buffer_cleared(name, chunk)
        return chunk

    def modify(self, name: str, slots: Iterable[tuple[str, Any]]) -> None:
        chunk = self[name].chunk
        if chunk is None:
            raise BufferConfigError(f"={name.lower()}> modifies the empty {name} buffer")
        for slot, value in slots:
            chunk.slots[slot] = value
        chunk.modified()

    def query(self, name: str, query: str, value: Any) -> bool:
        """`?name> query value`; `buffer` queries are answered here, the rest by the module."""
        buffer = self[name]
        if query == "BUFFER":
            if value == "FULL":
                return buffer.chunk is not None
            if value == "EMPTY":
                return buffer.chunk is None
            if value == "REQUESTED":
                return buffer.chunk is not None and buffer.requested
            if value == "UNREQUESTED":
                return buffer.chunk is not None and not buffer.requested
            if value == "FAILURE":
                return buffer.failure
            raise BufferConfigError(f"?{name.lower()}> buffer {value}: buffer is full, empty, requested, "
                              f"unrequested or failure")
        return buffer.module.query(name, query, value)


def harvested(tested: Iterable[str], kept: set[str], do_not_harvest: set[str]) -> list[str]:
    """The buffers strict harvesting clears, in the order the LHS tests them."""
    out: list[str] = []
    for name in tested:
        if name not in kept and name not in do_not_harvest and name not in out:
            out.append(name)
    return out
