"""The base class of every ACT-R module, and the registry that lets a model find them.

A module owns buffers, declares its `sgp` parameters, answers queries (`?buffer> state free`)
and handles requests (`+buffer> ...`). It never touches time itself: everything it does later
goes through `schedule`, so the trace shows it and the order within a time step is ACT-R's.

Writing a module::

    class Vocal(Module):
        name = "SPEECH"                                   # the trace's module column
        buffers = (BufferSpec("VOCAL"),)
        parameters = (Parameter(":SYLLABLE-RATE", 0.15, non_negative),)

        def request(self, request: Request) -> None:
            self.busy = True
            self.schedule(0.15, self._prepared, details="PREPARATION-COMPLETE")

Registering it — once, at import time, so every model built afterwards gets one::

    register_module(Vocal)          # or any zero-argument factory returning a Module

A model may also be handed module instances directly: `Model(tables, modules=[Vocal()])`.

How a request reaches a module: the production fires, its `MODULE-REQUEST` event (priority
50) calls `request`, then the buffer's implicit `CLEAR-BUFFER` (priority 10) runs. So
`request` must not change the buffer synchronously; it schedules `set_buffer_chunk` or other
events (priority 0 or lower), which therefore run after the clear.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, ClassVar

from runtime.engine.actr_random import ActrRandom
from runtime.engine.chunks import Chunk
from runtime.engine.errors import ModuleError
from runtime.engine.params import Parameter
from runtime.engine.scheduler import Event, ScheduleMs, Waiting, seconds_to_ms

if TYPE_CHECKING:
    from runtime.engine.model import Model


@dataclass(frozen=True)
class BufferSpec:
    """A buffer a module owns. `activation_param` names the sgp parameter holding its source
    activation W for spreading activation (declare it among the module's parameters); `None`
    means the buffer spreads no activation."""

    name: str
    activation_param: str | None = None


@dataclass(slots=True)
class Request:
    """A `+buffer>` request with the production's variables already replaced by their values.

    `tests` keeps every `(op, slot, value)` of the request in order; request parameters (slot
    names starting with `:`, like `:RECENTLY-RETRIEVED`) are in `params`. `chunk` is set
    instead for `+buffer> =chunk` (the chunk's name)."""

    buffer: str
    isa: str | None = None
    tests: tuple[tuple[str, str, Any], ...] = ()
    params: dict[str, Any] = field(default_factory=dict)
    chunk: str | None = None
    production: str | None = None

    def slots(self) -> dict[str, Any]:
        """The `=` tests as a slot → value mapping (what a module creating a chunk wants)."""
        return {slot: value for op, slot, value in self.tests if op == "="}

    def get(self, slot: str, default: Any = None) -> Any:
        for op, name, value in self.tests:
            if op == "=" and name == slot:
                return value
        return default

    def with_defaults(self, defaults: dict[str, Any]) -> Request:
        """The request with its chunk-type's default slot values as tests (see `default_tests`)."""
        extra = default_tests(self.tests, defaults)
        if not extra:
            return self
        return Request(self.buffer, self.isa, self.tests + extra, self.params, self.chunk, self.production)


def default_tests(tests: tuple[tuple[str, str, Any], ...], defaults: dict[str, Any]) -> tuple[tuple[str, str, Any], ...]:
    """The `=` tests a chunk-type's default slot values add to an `isa` spec, as ACT-R 7.27 builds
    one (a condition's or a request's): a default yields to any test of its slot that asks for a
    value or for nil (a `- slot value` test leaves it in)."""
    decided = {slot for op, slot, value in tests if op != "-" or value is None}
    return tuple(("=", slot, value) for slot, value in defaults.items() if slot not in decided)


class Module:
    """Subclass and set `name`, `buffers`, `parameters`; override `request`, `query`, `reset`."""

    name: ClassVar[str] = ""
    buffers: ClassVar[tuple[BufferSpec, ...]] = ()
    parameters: ClassVar[tuple[Parameter, ...]] = ()
    # slot names the module's chunks use beyond ACT-R's own (no "undefined slots" warning for them)
    slots: ClassVar[tuple[str, ...]] = ()
    # whether `request_selected` is called when a production that requests to it is selected
    warned_on_selection: ClassVar[bool] = False
    # the model that took the module; set once by `attach`, before any other method runs
    model: Model
    # `schedule` in whole milliseconds (set by `attach`): the way every event of the module
    # goes onto the queue
    schedule_ms: ScheduleMs

    def __init__(self) -> None:
        self.busy = False
        self.error = False

    # ------------------------------------------------------------------ lifecycle (override)

    def attach(self, model: Model) -> None:
        """Called once when the model takes the module; `self.model` is usable from here on."""
        self.model = model
        self.schedule_ms = model.scheduler.for_module(self.name)

    def reset(self) -> None:
        """Called at every model reset, after parameters return to their defaults and before
        the model's commands (sgp, add-dm, goal-focus …) are replayed. Subclasses call super()."""
        self.busy = False
        self.error = False

    def request(self, request: Request) -> None:
        """Handle a `+buffer>` request for one of this module's buffers."""
        raise ModuleError(f"the {self.name} module takes no requests (+{request.buffer.lower()}>)")

    def request_defaults(self, isa: str) -> dict[str, Any]:
        """The slot values a request `isa` the type carries unless it tests those slots: the
        chunk-type's defaults (a module whose request types are its own says what they are)."""
        return self.model.type_defaults(isa)

    def request_selected(self, buffer: str) -> None:
        """A production that will request to `buffer` was just selected (ACT-R's module warning,
        which a module heeds by setting `warned_on_selection`); its request follows when it fires."""

    def mod_request(self, buffer: str, slots: tuple[tuple[str, Any], ...]) -> None:
        """Handle a `*buffer>` modification request (the slots with their values)."""
        raise ModuleError(f"the {self.name} module takes no modification requests (*{buffer.lower()}>)")

    def modify_held(self, buffer: str, slots: tuple[tuple[str, Any], ...]) -> None:
        """A modification request's change of the buffer's chunk, when it comes due."""
        if self.model.buffers.chunk(buffer) is None:
            self.model.warn(f"module-mod-request called with no chunk in buffer {buffer}")
            return
        self.model.buffers.modify(buffer, slots)

    def query(self, buffer: str, query: str, value: Any) -> bool:
        """`?buffer> query value`; the base answers `state free|busy|error` and `error t|nil`.
        `query` and `value` are upper-case symbols (T is True, NIL None). Raise ModuleError for a
        query the module does not know."""
        if query == "STATE":
            if value == "FREE":
                return not self.busy
            if value == "BUSY":
                return self.busy
            if value == "ERROR":
                return self.error
            raise ModuleError(f"?{buffer.lower()}> state {value}: state is free, busy or error")
        if query == "ERROR":  # ACT-R 6's `error t`, still accepted by ACT-R 7
            return self.error == (value is True)
        raise ModuleError(f"the {self.name} module has no query {query} for ?{buffer.lower()}>")

    def status(self, buffer: str) -> list[tuple[str, Any]]:
        """What buffer-status prints for the module after the buffer's own queries (Lisp's
        status function of the buffer): (label, value) pairs."""
        return []

    def commands(self) -> dict[str, Callable[..., Any]]:
        """ACT-R commands the module serves (`install-device` ...), by lower-case name: called
        from the model's Lisp and by clients of innerspeech serve with Lisp values (the tables'
        encoding), answering one."""
        return {}

    def buffer_cleared(self, buffer: str, chunk: Chunk) -> None:
        """Called whenever one of this module's buffers is cleared (the chunk just left it)."""

    # ------------------------------------------------------------------ for subclasses to use

    @property
    def now_ms(self) -> int:
        return self.model.scheduler.now_ms

    @property
    def now(self) -> float:
        """The model time in seconds."""
        return self.model.scheduler.now_ms / 1000

    @property
    def rng(self) -> ActrRandom:
        """The model's one seeded generator: draw every random number from it."""
        return self.model.rng

    def param(self, name: str) -> Any:
        """The current value of an sgp parameter, e.g. `self.param(":SOUND-DECAY-TIME")`."""
        return self.model.params.values[name]

    def schedule(self, delay_s: float, action: Callable[..., Any] | None, *args: Any,
                 details: str | None = None, priority: float = 0, output: str | None = "low",
                 maintenance: bool = False) -> Event:
        """Run `action(*args)` `delay_s` seconds from now (rounded to whole ms, as ACT-R does).
        `details` is the trace text (None: not traced); `output` the level at which it shows:
        "low" (always), "medium", "high" or None. Maintenance events do not wake the
        procedural module. Returns the event; `event.cancel()` withdraws it."""
        return self.schedule_ms(seconds_to_ms(delay_s), action, *args, details=details, priority=priority,
                                output=output, maintenance=maintenance)

    def schedule_at_ms(self, time_ms: int, action: Callable[..., Any] | None, *args: Any,
                       details: str | None = None, priority: float = 0, output: str | None = "low") -> Event:
        """Schedule at an absolute model time (a sound that starts at its onset)."""
        if time_ms < self.now_ms:
            raise ModuleError(f"the {self.name} module scheduled {details or action} at {time_ms} ms, "
                              f"before now ({self.now_ms} ms)")
        return self.model.scheduler.schedule_at(time_ms, action, *args, module=self.name, details=details,
                                                priority=priority, output=output)

    def schedule_after_change(self, action: Callable[..., Any], *args: Any, details: str | None = None,
                              output: str | None = "low", maintenance: bool = False) -> Waiting:
        """Run `action` at the first moment anything changes (how conflict resolution waits)."""
        return self.model.scheduler.schedule_after_change(action, *args, module=self.name, details=details,
                                                          output=output, maintenance=maintenance)

    def set_buffer_chunk(self, buffer: str, chunk: Chunk, delay_s: float = 0.0, requested: bool = True,
                         priority: float = 0) -> Event:
        """Schedule `SET-BUFFER-CHUNK buffer chunk`: the buffer then holds a copy of `chunk`
        (its previous chunk is cleared first). `requested=False` prints the trailing NIL ACT-R
        prints for chunks nobody asked for."""
        details = f"SET-BUFFER-CHUNK {buffer} {chunk.name}" + ("" if requested else " NIL")
        return self.schedule(delay_s, self.model.buffers.set_chunk, buffer, chunk, requested,
                             details=details, priority=priority)

    def create_chunk(self, type_: str | None, slots: dict[str, Any], prefix: str | None = None) -> Chunk:
        """A new chunk, not in declarative memory, named `PREFIX<n>` (default: the type name)."""
        return self.model.chunks.create(type_, slots, prefix)

    def output(self, text: str) -> None:
        """A line of model output (like !output!), shown whenever the trace is on."""
        self.model.output(text)


ModuleFactory = Callable[[], Module]
_REGISTRY: dict[str, ModuleFactory] = {}


def register_module(factory: ModuleFactory, name: str | None = None) -> ModuleFactory:
    """Make every model built from now on include a module made by `factory` (a Module
    subclass or any zero-argument callable). Usable as a class decorator."""
    key = name or getattr(factory, "name", None) or getattr(factory, "__name__", "")
    if not key:
        raise ModuleError("a registered module needs a name")
    _REGISTRY[key] = factory
    return factory


def registered_modules() -> list[Module]:
    """One fresh instance of every registered module, in registration order."""
    return [factory() for factory in _REGISTRY.values()]
