"""The goal module, and the "goal-style" request it shares with the imaginal module.

A goal-style request builds a new chunk from the request's slots: one
`SET-BUFFER-CHUNK-FROM-SPEC` event (priority -1000, after the other actions of the moment but
before a retrieval starts at -2000) makes it and puts it in the buffer, as ACT-R 7.27 does.
"""
from __future__ import annotations

from typing import Any

from runtime.engine.module import BufferSpec, Module, ModuleError, Request
from runtime.engine.scheduler import MAX


def goal_style_request(module: Module, buffer: str, request: Request) -> None:
    if request.chunk is not None:
        source = module.model.chunks.get(request.chunk)
        if source is None:
            raise ModuleError(f"+{buffer.lower()}> {request.chunk}: no such chunk")
        slots = dict(source.slots)
    else:
        slots = module.model.type_defaults(request.isa)
        slots.update(request.slots())
    # ACT-R's trace line names no chunk: the chunk is made only when the event runs
    module.schedule_ms(0, _set_buffer_chunk_from_spec, module, buffer, request.isa, slots,
                       details=f"SET-BUFFER-CHUNK-FROM-SPEC {buffer} ", priority=-1000)


def _set_buffer_chunk_from_spec(module: Module, buffer: str, type_: str | None, slots: dict) -> None:
    module.model.buffers.set_chunk(buffer, module.create_chunk(type_, slots, "CHUNK"), copy=False)


class Goal(Module):
    name = "GOAL"
    buffers = (BufferSpec("GOAL", ":GA"),)

    def focus(self, chunk_name: str) -> None:
        """`(goal-focus NAME)`: the chunk enters the buffer now, ahead of anything else due; a
        name that is no chunk is only warned about, as ACT-R does."""
        chunk = self.model.chunks.get(chunk_name)
        if chunk is None:
            self.model.warn(f"{chunk_name} is not the name of a chunk in the current model - goal-focus failed")
            return
        self.set_buffer_chunk("GOAL", chunk, requested=False, priority=MAX)

    def mod_focus(self, slots: tuple[tuple[str, Any], ...]) -> None:
        """`(mod-focus slot value ...)`: an event now, ahead of anything else due, so the change
        wakes conflict resolution as ACT-R's GOAL-MODIFICATION does (traced at medium detail)."""
        self.schedule_ms(0, self.modify_held, "GOAL", slots, details="GOAL-MODIFICATION", priority=MAX,
                         output="medium")

    def request(self, request: Request) -> None:
        goal_style_request(self, "GOAL", request)

    def mod_request(self, buffer: str, slots: tuple[tuple[str, Any], ...]) -> None:
        # at once, before any clear (10) of the same production, as ACT-R's goal-style modules do
        self.schedule_ms(0, self.modify_held, buffer, slots, details=f"MOD-BUFFER-CHUNK {buffer}", priority=20)
