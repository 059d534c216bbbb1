"""The imaginal module: a goal-style buffer whose requests take `:imaginal-delay` (0.2 s),
varied by `:randomize-time` when `:vidt` is on, and the imaginal-action buffer, whose requests
call a function (a command's name or one of the model's functions) on the imaginal chunk."""
from __future__ import annotations

from collections.abc import Callable
from typing import Any

from runtime.engine import lisp
from runtime.engine.goal import goal_style_request
from runtime.engine.module import BufferSpec, Module, ModuleError, Request
from runtime.engine.scheduler import seconds_to_ms

IMAGINAL, ACTION = "IMAGINAL", "IMAGINAL-ACTION"


class Imaginal(Module):
    name = "IMAGINAL"
    buffers = (BufferSpec(IMAGINAL, ":IMAGINAL-ACTIVATION"), BufferSpec(ACTION))

    def _delay_ms(self) -> int:
        delay = seconds_to_ms(self.param(":IMAGINAL-DELAY"))
        return self.rng.randomize_ms(delay, self.param(":RANDOMIZE-TIME")) if self.param(":VIDT") else delay

    def request_defaults(self, isa: str) -> dict[str, Any]:
        # ACT-R's (chunk-type simple-action action slots (simple t))
        return {"SIMPLE": True} if isa == "SIMPLE-ACTION" else super().request_defaults(isa)

    def request(self, request: Request) -> None:
        if self.busy:
            self.model.warn(f"Imaginal request made to the {request.buffer} buffer while the imaginal module was "
                            f"busy. New request ignored.")
            return
        self.busy = True
        self.error = False
        if request.buffer == ACTION:
            self._action(request.with_defaults(self.request_defaults(request.isa) if request.isa else {}))
            return
        delay = self._delay_ms()
        # freed just after the new chunk is in the buffer (-1000), as ACT-R orders it
        self.schedule_ms(delay, self._free, priority=-1010, maintenance=True)
        self.schedule_ms(delay, goal_style_request, self, IMAGINAL, request)

    def _action(self, request: Request) -> None:
        """An imaginal-action request: the action called now with the slots' names; a simple one
        also clears the imaginal buffer and puts what the action gives (a chunk, or a spec of
        one) there after the delay, an error if it gives nothing. A generic one leaves the module
        busy until the action's set-imaginal-free."""
        tests = {slot: [(op, value) for op, s, value in request.tests if s == slot] for slot in ("ACTION", "SLOTS", "SIMPLE")}
        problem = _bad_action(tests, self.model.buffers.chunk(IMAGINAL) is not None)
        if problem is not None:
            self.busy = False
            self.model.warn(problem)
            return
        action = tests["ACTION"][0][1]
        slots = tests["SLOTS"][0][1] if tests["SLOTS"] else None
        params = tuple(slots[1]) if lisp.is_tagged(slots, "list") else ()
        simple = tests["SIMPLE"][0][1] if tests["SIMPLE"] else None
        try:
            result = self.model.apply(action, params)
        except lisp.LispError as exc:
            raise ModuleError(f"imaginal-action {lisp.lisp_princ(action)}: {exc}") from None
        if simple is None:
            return
        delay = self._delay_ms()
        self.schedule_ms(0, self.model.buffers.clear, IMAGINAL, details=f"CLEAR-BUFFER {IMAGINAL}")
        if result is None:
            self.schedule_ms(delay, self._free, output=None)
            self.schedule_ms(delay, self._fail, output=None)
            return
        name = result[1] if lisp.is_tagged(result, "str") else result
        chunk = self.model.chunks.get(name.upper()) if isinstance(name, str) else None
        spec = _spec(result) if chunk is None else None
        if chunk is not None:
            self.schedule_ms(delay, self.model.buffers.set_chunk, IMAGINAL, chunk,
                             details=f"SET-BUFFER-CHUNK {IMAGINAL} {chunk.name}", priority=-1000)
            self.schedule_ms(delay, self._free, priority=-1001, output=None, maintenance=True)
        elif spec is not None:
            # as in ACT-R 7.27, nothing frees the module after a chunk made from a spec
            self.schedule_ms(delay, self._set_from_spec, *spec, details=f"SET-BUFFER-CHUNK-FROM-SPEC {IMAGINAL} ",
                             priority=-1000)
        else:
            self.busy = False
            self.model.warn("Invalid result from the action of an imaginal-action simple-action function.")

    def _set_from_spec(self, isa: str | None, slots: dict[str, Any]) -> None:
        chunk = self.create_chunk(isa, {**self.model.type_defaults(isa), **slots}, f"{IMAGINAL}-CHUNK")
        self.model.buffers.set_chunk(IMAGINAL, chunk, copy=False)

    def mod_request(self, buffer: str, slots: tuple[tuple[str, Any], ...]) -> None:
        if buffer == ACTION:
            self.model.warn("Modification requests not available for the imaginal-action buffer")
            return
        if self.busy:
            self.model.warn(f"Imaginal modification request made to the {buffer} buffer while the imaginal module "
                            f"was busy. New request ignored.")
            return
        self.busy = True
        delay = self._delay_ms()
        self.schedule_ms(delay, self.modify_held, buffer, slots, details=f"MOD-BUFFER-CHUNK {buffer}")
        self.schedule_ms(delay, self._free, priority=-1, maintenance=True)

    def commands(self) -> dict[str, Callable[..., Any]]:
        return {"set-imaginal-free": self._set_free, "set-imaginal-error": self._set_error}

    def _set_free(self) -> bool:
        self._free()
        return True

    def _set_error(self) -> bool:
        self._fail()
        return True

    def _fail(self) -> None:
        self.error = True
        self.model.buffers[IMAGINAL].failure = True
        self.model.buffers[ACTION].failure = True

    def _free(self) -> None:
        self.busy = False


def _spec(result: Any) -> tuple[str | None, dict[str, Any]] | None:
    """A chunk's description an action gave, `(isa type slot value ...)` or `(slot value ...)`."""
    if not lisp.is_tagged(result, "list"):
        return None
    items = list(result[1])
    isa = items[1] if len(items) >= 2 and items[0] == "ISA" and isinstance(items[1], str) else None
    pairs = items[2:] if isa is not None else items
    if len(pairs) % 2 or not all(isinstance(s, str) for s in pairs[::2]):
        return None
    return isa, dict(zip(pairs[::2], pairs[1::2]))


def _bad_action(tests: dict[str, list[tuple[str, Any]]], holds_chunk: bool) -> str | None:
    """What Lisp ACT-R warns of an imaginal-action request it will not act on, if anything."""
    action, slots, simple = tests["ACTION"], tests["SLOTS"], tests["SIMPLE"]
    if not action:
        return "An imaginal-action request requires an action."
    if len(action) > 1:
        return "An imaginal-action request requires a single action."
    if action[0][0] != "=":
        return "An imaginal-action request requires the = specifier for the action."
    if not (lisp.is_tagged(action[0][1], "str") or isinstance(action[0][1], str)):
        return "An imaginal-action request requires the action to name a valid function or a string naming a command."
    if slots:
        if len(slots) > 1:
            return "An imaginal-action request can only specify one slots list."
        if slots[0][0] != "=":
            return "An imaginal-action request requires the = specifier for the slots."
        if not (slots[0][1] is None or lisp.is_tagged(slots[0][1], "list")):
            return "An imaginal-action request slots value must be a list."
        if not holds_chunk:
            return "An imaginal-action request which specifies slots requires a chunk in the imaginal buffer."
    if len(simple) > 1:
        return "An imaginal-action request can only specify the simple slot once."
    if simple and simple[0][0] != "=":
        return "An imaginal-action request requires the = specifier for the simple slot"
    return None
