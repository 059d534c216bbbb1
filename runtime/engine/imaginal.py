"""The imaginal module: a goal-style buffer whose requests take `:imaginal-delay` (0.2 s),
varied by `:randomize-time` when `:vidt` is on."""
from __future__ import annotations

from typing import Any

from runtime.engine.goal import goal_style_request
from runtime.engine.module import BufferSpec, Module, Request
from runtime.engine.scheduler import seconds_to_ms


class Imaginal(Module):
    name = "IMAGINAL"
    buffers = (BufferSpec("IMAGINAL", ":IMAGINAL-ACTIVATION"),)

    def _delay_ms(self) -> int:
        delay = seconds_to_ms(self.param(":IMAGINAL-DELAY"))
        return self.rng.randomize_ms(delay, self.param(":RANDOMIZE-TIME")) if self.param(":VIDT") else delay

    def request(self, request: Request) -> None:
        if self.busy:
            self.model.warn(f"Imaginal request made to the {request.buffer} buffer while the imaginal module was "
                            f"busy. New request ignored.")
            return
        self.busy = True
        self.error = False
        delay = self._delay_ms()
        # freed just after the new chunk is in the buffer (-1000), as ACT-R orders it
        self.schedule_ms(delay, self._free, priority=-1010, maintenance=True)
        self.schedule_ms(delay, goal_style_request, self, "IMAGINAL", request)

    def mod_request(self, buffer: str, slots: tuple[tuple[str, Any], ...]) -> None:
        if self.busy:
            self.model.warn(f"Imaginal modification request made to the {buffer} buffer while the imaginal module "
                            f"was busy. New request ignored.")
            return
        self.busy = True
        delay = self._delay_ms()
        self.schedule_ms(delay, self.modify_held, buffer, slots, details=f"MOD-BUFFER-CHUNK {buffer}")
        self.schedule_ms(delay, self._free, priority=-1, maintenance=True)

    def _free(self) -> None:
        self.busy = False
