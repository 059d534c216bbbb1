"""What was running when a model failed mid-run: the production (or the module event), its
DSL line, the model time.

`Model.run` lets the exception through unchanged (callers and tests still catch its own
type) and attaches a `RunFault` to it, which `fault_of(exc)` returns::

    try:
        model.run(10)
    except Exception as exc:
        fault = fault_of(exc)           # None: not raised by the run
        print(f"innerspeech: {fault.message}")

The message reads `FILE:LINE: error in production NAME at 1.234 s: WHAT` when a production
was firing (or its request, buffer change or !eval! raised), and `FILE:LINE: error in the
SPEECH module at 1.234 s (EVENT; after production NAME): WHAT` for a module's own event,
FILE:LINE then being the last production fired (the model's file when none had fired).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from runtime.engine.errors import EngineError
from runtime.engine.module import Request
from runtime.engine.procedural import Production
from runtime.engine.scheduler import Event

if TYPE_CHECKING:
    from runtime.engine.model import Model



@dataclass(frozen=True)
class RunFault:
    time_s: float
    module: str  # the trace's module column of the event that raised
    event: str | None  # the event's trace text (None: an untraced event)
    production: str | None  # the production firing, or the last one fired
    direct: bool  # the production itself raised (else a module event after it)
    where: str  # file:line of the production, or the model's file
    detail: str  # what went wrong, without the location

    @property
    def message(self) -> str:
        at = f"{self.time_s:.3f} s"
        if self.direct:
            return f"{self.where}: error in production {self.production} at {at}: {self.detail}"
        context = "; ".join(x for x in (self.event, self.production and f"after production {self.production}") if x)
        return f"{self.where}: error in the {self.module} module at {at}" + (f" ({context})" if context else "") \
            + f": {self.detail}"

    def __str__(self) -> str:
        return self.message


def fault_of(exc: BaseException) -> RunFault | None:
    """The fault a failed `Model.run` attached to its exception, or None."""
    return getattr(exc, "run_fault", None)


def _detail(exc: BaseException, production: Any) -> str:
    text = str(exc)
    if production is not None:
        prefix = f"{production.where}: production {production.name}: "
        if text.startswith(prefix):
            text = text[len(prefix):]
    if not isinstance(exc, EngineError):  # the engine's own messages are meant for the author as they are
        text = f"{type(exc).__name__}: {text}" if text else type(exc).__name__
    return text or type(exc).__name__


def describe(model: Model, exc: BaseException, event: Event | None) -> RunFault:
    procedural = model.procedural
    production = None
    direct = False
    named = getattr(exc, "production", None)
    if isinstance(named, str) and procedural.find(named) is not None:
        production, direct = procedural.find(named), True
    args = event.args if event is not None else ()
    if production is None:
        found = next((a for a in args if isinstance(a, Production)), None)
        if found is not None:
            production, direct = found, True
    if production is None:
        request = next((a for a in args if isinstance(a, Request)), None)
        if request is not None and request.production is not None and procedural.find(request.production):
            production, direct = procedural.find(request.production), True
    if production is None and event is not None and event.module == procedural.name \
            and (event.details or "").startswith("CLEAR-BUFFER") and procedural.last_fired is not None:
        # the clears and harvests a firing schedules belong to it
        production, direct = procedural.last_fired, True
    if production is None:
        production = procedural.last_fired
    module = event.module if event is not None else "------"
    where = production.where if production is not None else (model.sources[0] if model.sources else model.name)
    time_ms = event.time_ms if event is not None else model.scheduler.now_ms
    return RunFault(time_ms / 1000, module, event.details if event is not None else None,
                    production.name if production is not None else None, direct, where,
                    _detail(exc, production if direct else None))
