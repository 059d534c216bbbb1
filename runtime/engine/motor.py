"""The motor module: a `+motor>` request is an action a body performs.

The module knows nothing about bodies. It hands the request's slots to a `BodyPort` and
stays busy for the model time the body reports the action took; then a result chunk enters
the motor buffer — status SUCCESS or FAILURE, the reason, the arm used — and a failure also
sets `?motor> state error`. The body decides what it can do; the model only sees the answer.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Protocol

from runtime.engine.lisp import is_tagged, lisp_princ
from runtime.engine.module import BufferSpec, Module, ModuleError, Request, register_module

RESULT_TYPE = "MOTOR-RESULT"
# Answer keys a body may add that enter the result chunk as symbols, for productions to match.
SYMBOL_KEYS = ("status", "cause", "base")


class BodyPort(Protocol):
    def execute(self, request: dict[str, Any]) -> dict[str, Any]:
        """Perform one action. `request` has the lower-case slot names of the `+motor>` request
        (symbols as lower-case `str`, Lisp strings as `str`) plus "t", the model time in
        seconds. The answer has at least "duration_s" (model seconds the action takes),
        "executed" (bool) and "reason" (why it was refused or failed, or None); "arm" if an
        arm was used. Any other keys are kept in the action record."""
        ...


def to_python(value: Any) -> Any:
    """A slot value as the body reads it: no Lisp encoding, symbols in lower case."""
    if is_tagged(value, "str"):
        return value[1]
    if isinstance(value, str):
        return value.lower()
    if is_tagged(value):
        return lisp_princ(value)
    return value


def arm_symbol(value: Any) -> str | None:
    """The body names arms in lower case; the model sees symbols."""
    return value.upper() if isinstance(value, str) and value else None


@dataclass
class ActionRecord:
    """What the body did for one request, stamped with the model time it started."""

    t: float
    request: dict[str, Any]
    result: dict[str, Any] = field(default_factory=dict)


class Motor(Module):
    name = "MOTOR"
    buffers = (BufferSpec("MOTOR"),)
    slots = ("VERB", "ARM", "RELATION", "ANCHOR", "CAUSE", "REASON", "BASE")

    def __init__(self, port: BodyPort | None = None) -> None:
        super().__init__()
        self.port = port
        self.actions: list[ActionRecord] = []
        self.arm: str | None = None

    def reset(self) -> None:
        super().reset()
        self.actions = []
        self.arm = None

    def query(self, buffer: str, query: str, value: Any) -> bool:
        if query == "ARM":
            return self.arm == value  # the arm of the action under way, or of the last one
        return super().query(buffer, query, value)

    def request(self, request: Request) -> None:
        if self.busy:
            self.model.warn(f"Motor request at {lisp_princ(self.now)} while an action is under way; ignored.")
            return
        if self.port is None:
            raise ModuleError("+motor>: no body is connected to the motor module")
        self.busy = True
        self.error = False
        slots = {slot.lower(): to_python(value) for op, slot, value in request.tests if op == "="}
        if request.isa is not None:
            slots["isa"] = request.isa.lower()
        verb = lisp_princ(request.get("VERB", request.get("CMD", request.isa)))
        self.schedule_ms(0, self._execute, request.slots(), slots, verb, self.port, details=f"EXECUTE {verb}")

    def _execute(self, asked: dict[str, Any], slots: dict[str, Any], verb: str, port: BodyPort) -> None:
        record = ActionRecord(self.now, slots)
        self.actions.append(record)
        try:
            result = dict(port.execute({**slots, "t": self.now}))
        except Exception as exc:  # a broken body is a failed action, not a crashed model
            result = {"duration_s": 0.0, "executed": False, "reason": f"the body failed: {exc}"}
        duration = result.get("duration_s")
        if not isinstance(duration, (int, float)) or isinstance(duration, bool) or duration < 0:
            result = {**result, "duration_s": 0.0, "executed": False,
                      "reason": f"the body reported no valid duration ({duration!r})"}
            duration = 0.0
        record.result = result
        self.arm = arm_symbol(result.get("arm") or slots.get("arm"))
        executed = bool(result.get("executed"))
        symbols = {key.upper(): result[key].upper() for key in SYMBOL_KEYS if isinstance(result.get(key), str)}
        self.schedule(duration, self._done, asked, result.get("reason"), executed, symbols,
                      details=f"{'ACTION-COMPLETE' if executed else 'ACTION-FAILED'} {verb}")

    def _done(self, asked: dict[str, Any], reason: Any, executed: bool, symbols: dict[str, str]) -> None:
        self.busy = False
        self.error = not executed
        chunk_slots = {
            **asked,  # the result answers the request, so it repeats what was asked
            "STATUS": "SUCCESS" if executed else "FAILURE",
            "REASON": None if reason is None else ("str", str(reason)),
            "ARM": self.arm,
            **symbols,
        }
        self.set_buffer_chunk("MOTOR", self.create_chunk(RESULT_TYPE, chunk_slots, "ACTION-RESULT"))


register_module(Motor)
