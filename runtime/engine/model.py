"""A running model built from compiled rule tables (docs/tables.md).

    model = Model(tables, seed=1, sinks=[ActrTextSink(sys.stdout)])
    model.run(10.0)                     # seconds of model time; returns why it stopped

Construction registers the modules — goal, imaginal, declarative and procedural, plus every
module registered with `register_module` (or the `modules` given) — compiles the productions,
and resets: parameters back to their defaults, the model's COMMANDS replayed in source order,
then the `sgp` overrides applied. All randomness comes from `model.rng`, ACT-R's own generator
(runtime.engine.actr_random), seeded at reset with `seed` and again by any `sgp :seed`.
"""
from __future__ import annotations

import inspect
from collections.abc import Callable, Iterable
from typing import Any, TypeVar

from runtime.engine import lisp
from runtime.engine.actr_random import ActrRandom
from runtime.engine.buffers import Buffer, BufferSet
from runtime.engine.chunks import Chunk, ChunkStore
from runtime.engine.declarative import Declarative
from runtime.engine.errors import ModelError, ModuleError, ParameterError
from runtime.engine.goal import Goal
from runtime.engine.imaginal import Imaginal
from runtime.engine.module import Module, registered_modules
from runtime.engine.params import Parameters
from runtime.engine.procedural import Procedural
from runtime.engine.scheduler import BREAK, MAX, MIN, NO_EVENTS, Event, Scheduler, seconds_to_ms
from runtime.engine.trace import Trace, TraceSink
from runtime.engine.vision import Vision
from ruletables import FORMAT
from ruletables.schema import ChunkTable, CommandName
from ruletables.bulk import collector_paused
from ruletables.lisp_forms import MODEL_COMMANDS

M = TypeVar("M", bound=Module)



class Model:
    def __init__(self, tables: dict[str, Any], *, modules: Iterable[Module] | None = None, seed: int = 0,
                 sinks: Iterable[TraceSink] = (), sgp: Iterable[tuple[str, Any]] = (),
                 connect: Callable[[Model], None] | None = None) -> None:
        """`connect` is called with the model before its first reset (what a server hooks up)."""
        if tables.get("FORMAT") != FORMAT:
            raise ModelError(f"rule tables of format {tables.get('FORMAT')!r}; this runtime reads format {FORMAT}")
        self.tables = tables
        self.name: str = tables["MODEL_NAME"]
        self.sources: tuple[str, ...] = tuple(tables.get("SOURCES", ()))
        self.chunk_types: dict[str, dict] = dict(tables.get("CHUNK_TYPES", {}))
        self._defaults: dict[str | None, dict[str, Any]] = {}  # type_defaults, by type
        self.seed = seed
        self.rng = ActrRandom(seed)
        self.globals: dict[str, Any] = {}
        self.functions: dict[str, lisp.Function] = {}
        # how `!eval! ("command" ...)` reaches ACT-R commands (set by innerspeech serve)
        self.dispatch: Callable[[str, list[Any]], Any] | None = None
        # the ACT-R commands the model's own modules serve (install-device ...), by name
        self.commands: dict[str, Callable[..., Any]] = {"call-act-r-command": self._call_command}
        self.chunks = ChunkStore()
        self.buffers = BufferSet(self.chunks)
        self.trace = Trace()
        self.scheduler = Scheduler()
        for sink in sinks:
            self.add_sink(sink)
        self.params = Parameters()
        self.overrides: list[tuple[str, Any]] = list(sgp)
        self.modules: dict[str, Module] = {}
        self.goal = Goal()
        self.imaginal = Imaginal()
        self.declarative = Declarative()
        self.procedural = Procedural()
        extra = registered_modules() if modules is None else list(modules)
        for module in [self.goal, self.imaginal, self.declarative, self.procedural, *extra]:
            self.add_module(module)
        self.procedural.load(tables["PRODUCTIONS"])
        if connect is not None:
            connect(self)
        self.reset()

    # ------------------------------------------------------------------ structure

    def add_module(self, module: Module) -> None:
        if module.name in self.modules:
            raise ModelError(f"two modules are named {module.name}")
        self.params.declare(module.parameters)
        for spec in module.buffers:
            self.buffers.add(Buffer(spec.name, module, spec.activation_param))
        self.modules[module.name] = module
        module.attach(self)
        self.commands.update(module.commands())

    def module(self, name: str) -> Module:
        try:
            return self.modules[name]
        except KeyError as exc:
            raise ModelError(f"no module named {name}") from exc

    def find(self, kind: type[M]) -> M | None:
        """The model's module of that class (e.g. Audio), if it has one."""
        return next((m for m in self.modules.values() if isinstance(m, kind)), None)

    def call(self, command: str, values: list[Any]) -> Any:
        """An ACT-R command from the model's Lisp: one its modules serve, else the dispatcher's."""
        served = self.commands.get(command.lower())
        if served is not None:
            try:
                inspect.signature(served).bind(*values)
            except TypeError:  # a string-headed form's call is not checked by the compiler
                raise lisp.LispError(f"{command}: wrong number of arguments ({len(values)})", command) from None
            return served(*values)
        if self.dispatch is None:
            raise lisp.LispError(f'the ACT-R command "{command}" is not available: commands come from the clients of '
                                 f"innerspeech serve", command)
        return self.dispatch(command, values)

    def _call_command(self, command: Any, *params: Any) -> Any:
        """ACT-R's call-act-r-command: the command a string names, with the params."""
        if not lisp.is_tagged(command, "str"):
            raise lisp.LispError(f"call-act-r-command: {lisp.lisp_repr(command)} is not a command's name", "call-act-r-command")
        return self.call(command[1], list(params))

    def where(self, loc: tuple[int, int] | None) -> str:
        """`file:line` of a table location, for messages."""
        if not loc:
            return self.name
        index, line = loc
        source = self.sources[index] if 0 <= index < len(self.sources) else f"<source {index}>"
        return f"{source}:{line}"

    def do_not_harvest(self) -> set[str]:
        return self._buffer_names(":DO-NOT-HARVEST")

    def do_not_query(self) -> set[str]:
        return self._buffer_names(":DO-NOT-QUERY")

    def _buffer_names(self, param: str) -> set[str]:
        value = self.params[param]
        if value is None:
            return set()
        if isinstance(value, str):
            return {value}
        return set(value[1])

    # ------------------------------------------------------------------ reset and commands

    def reset(self) -> None:
        with collector_paused():
            self._reset()

    def _reset(self) -> None:
        self.scheduler.reset()
        self.chunks.reset()
        self.buffers.reset()
        self.params.reset()
        self.globals.clear()
        self.functions.clear()
        # the random stream goes on across a reset, as in Lisp ACT-R: only a model's own
        # `sgp :seed`, replayed below, starts it again (the run's seed applied when it was built)
        for module in self.modules.values():
            module.reset()
        # as Lisp ACT-R's reload does: the file's defuns and globals afresh, before the model; its
        # calls of the model's own commands (install-device ...) after it, as they need the model
        forms = self.tables.get("LISP", ())
        self._evaluate_toplevel(f for f in forms if not _calls_model_command(f[0]))
        for command in self.tables.get("COMMANDS", ()):
            self._command(*command)
        self._evaluate_toplevel(f for f in forms if _calls_model_command(f[0]))
        for name, value in self.overrides:
            self.sgp(name, value)
        self._sync_trace()
        for text in self.procedural.definition_warnings:
            self.warn(text)

    def _evaluate_toplevel(self, forms: Iterable[tuple[Any, tuple[int, int] | None]]) -> None:
        for expr, loc in forms:
            try:
                lisp.evaluate(expr, lisp.Env({}, self.globals, self.rng, self.functions, dispatch=self.call))
            except lisp.LispError as exc:
                raise ModelError(f"{self.where(loc)}: {exc}") from None

    def sgp(self, name: str, value: Any, loc: tuple[int, int] | None = None) -> None:
        try:
            self.params.set(name, value)
        except ParameterError as exc:
            raise ModelError(f"{self.where(loc)}: sgp: {exc}" if loc else f"sgp: {exc}") from exc
        if name.upper() == ":SEED":
            self.rng.seed(*value[1])
        self._sync_trace()

    def parameter(self, name: str) -> Any:
        """A parameter's value as ACT-R reads it: `:seed` is where the stream is now (its seed
        and the words drawn since), the others what was set."""
        if name.upper() == ":SEED":
            return lisp.make_list([self.rng.initial_seed, self.rng.count])
        return self.params[name]

    def _sync_trace(self) -> None:
        self.trace.detail = self.params[":TRACE-DETAIL"].lower()
        self.trace.enabled = self.params[":V"] is True

    def command(self, name: str, args: Any) -> None:
        """One model command in the tables' encoding (docs/tables.md), given from outside the
        sources: a connected client's add-dm or define-chunks."""
        self._command(name, args, None)

    def _command(self, name: str, args: Any, loc: tuple[int, int] | None) -> None:
        handler = _COMMANDS.get(name)
        if handler is None:
            raise ModelError(f"{self.where(loc)}: unknown model command {name}")
        try:
            handler(self, args, loc)
        except (ModuleError, ValueError) as exc:
            raise ModelError(f"{self.where(loc)}: {name}: {exc}") from exc

    def _sgp_all(self, args: Any, loc: tuple[int, int] | None) -> None:
        for param, value in args:
            self.sgp(param, value, loc)

    def _add_dm(self, args: Any, loc: tuple[int, int] | None) -> None:
        self.declarative.add_unmerged([self._define(spec) for spec in args])

    def _define_chunks(self, args: Any, loc: tuple[int, int] | None) -> None:
        for spec in args:
            self._define(spec)

    def _set_buffer_chunk(self, args: Any, loc: tuple[int, int] | None) -> None:
        """set-buffer-chunk (at once, a copy of the chunk) or goal-focus-fct (as goal-focus), on a
        chunk named or one the command defines on the spot."""
        buffer, name, spec, focus = args
        if spec is not None:
            name = self._define(spec).name
        if focus:
            self.goal.focus(name)
            return
        chunk = self.chunks.get(name)
        if chunk is None:
            raise ModuleError(f"{name} is not the name of a chunk")
        self.buffers.set_chunk(buffer, chunk)

    def _schedule_event(self, args: Any, loc: tuple[int, int] | None) -> None:
        time, action, params, module, priority, output, details, in_ms, maintenance = args
        self.schedule_call(round(time) if in_ms else seconds_to_ms(time), action, params, module=module,
                           priority=_PRIORITIES.get(priority, priority), output=output, details=details,
                           maintenance=maintenance, loc=loc)

    def schedule_call(self, at_ms: int, action: Any, params: tuple[Any, ...] = (), *, module: str = "NONE",
                      priority: float = 0, output: str | None = "LOW", details: str | None = None,
                      maintenance: bool = False, loc: tuple[int, int] | None = None) -> Event:
        """ACT-R's schedule-event: a command (a string) or one of the model's functions, called
        with its params at that absolute time; the trace line shows the action and its params
        unless `details` says otherwise, at the `output` level (None: no line)."""
        shown = details if details is not None else " ".join(lisp.lisp_princ(v) for v in (action, *params))
        return self.scheduler.schedule_at(at_ms, self._scheduled_call, action, params, loc, module=module,
                                          details=shown if output else None, priority=priority,
                                          output=output.lower() if output else None, maintenance=maintenance)

    def _lisp(self, expr: Any, loc: tuple[int, int] | None) -> None:
        """A Lisp call among the model's commands (install-device ...), evaluated where it stands."""
        try:
            lisp.evaluate(expr, lisp.Env({}, self.globals, self.rng, self.functions, dispatch=self.call))
        except lisp.LispError as exc:
            raise ModelError(f"{self.where(loc)}: {exc}") from None

    def apply(self, action: Any, params: tuple[Any, ...]) -> Any:
        """ACT-R's dispatch-apply: a command (a string) or one of the model's functions (a
        symbol) called with the params; raises lisp.LispError."""
        call = ("list", (action, *(("quote", p) for p in params)))
        return lisp.evaluate(call, lisp.Env({}, self.globals, self.rng, self.functions, dispatch=self.call))

    def _scheduled_call(self, action: Any, params: tuple[Any, ...], loc: tuple[int, int] | None) -> None:
        try:
            self.apply(action, params)
        except lisp.LispError as exc:
            raise ModelError(f"{self.where(loc)}: schedule-event: {exc}") from None

    def _spp_all(self, args: Any, loc: tuple[int, int] | None) -> None:
        for production, params in args:
            self.procedural.spp(production, params)

    def _define(self, spec: ChunkTable) -> Chunk:
        slots = self.type_defaults(spec["type"])
        slots.update(spec["slots"])
        return self.chunks.add(Chunk(spec["name"], spec["type"], slots))

    def type_defaults(self, type_name: str | None) -> dict[str, Any]:
        """The default slot values a chunk made `isa type_name` starts with (parents' first),
        as a dict of its own for the caller to fill."""
        defaults = self._defaults.get(type_name)
        if defaults is None:
            info = self.chunk_types.get(type_name) if type_name else None
            defaults = {} if info is None else {**self.type_defaults(info.get("parent")), **dict(info.get("defaults", ()))}
            self._defaults[type_name] = defaults
        return dict(defaults)

    # ------------------------------------------------------------------ running

    @property
    def time(self) -> float:
        return self.scheduler.now_ms / 1000

    def run(self, seconds: float | None = None, stop: Callable[[int, int], str | None] | None = None,
            no_events: str = NO_EVENTS) -> str:
        """Run for at most `seconds` of model time (None: until nothing is left to do) and
        print ACT-R's closing line; returns that line's reason. `stop` may end the run sooner
        (Scheduler.run); `no_events` is the closing line when the queue runs dry."""
        limit = None if seconds is None else self.scheduler.now_ms + seconds_to_ms(seconds)
        self.procedural.wait_for_change()
        try:
            reason = self.scheduler.run(limit, stop)
        except Exception as exc:
            # the exception goes on as it is, carrying what was running (runtime.engine.fault)
            from runtime.engine.fault import describe

            fault = describe(self, exc, self.scheduler.failed_event)
            setattr(exc, "run_fault", fault)  # any type of exception may carry it (fault.fault_of)
            exc.add_note(f"while running: {fault.message}")
            raise
        if reason == NO_EVENTS:
            reason = no_events
        if reason != BREAK:  # the break event's own line closes the trace
            self.trace.event(self.scheduler.now_ms, "------", reason, "low")
        return reason

    def schedule(self, at_s: float, action, *args: Any, module: str, details: str | None = None,
                 priority: float = 0, output: str | None = "low") -> Event:
        """Schedule an outside event at absolute model time `at_s` (e.g. a sound a person makes)."""
        return self.scheduler.schedule_at(seconds_to_ms(at_s), action, *args, module=module, details=details,
                                          priority=priority, output=output)

    def add_sink(self, sink: TraceSink) -> None:
        """Send the trace to `sink` too; without sinks the clock skips tracing altogether."""
        self.trace.sinks.append(sink)
        self.scheduler.listener = self._traced

    def output(self, text: str) -> None:
        self.trace.output(self.scheduler.now_ms, text)

    def warn(self, text: str) -> None:
        self.trace.output(self.scheduler.now_ms, f"#|Warning: {text} |#")

    def _traced(self, event: Event) -> None:
        if event.details is not None:
            self.trace.event(event.time_ms, event.module, event.details, event.output)


_PRIORITIES = {"MAX": MAX, "MIN": MIN}
def _calls_model_command(expr: Any) -> bool:
    """A top-level form that calls one of the model's own commands (install-device ...)."""
    return lisp.is_tagged(expr, "list") and bool(expr[1]) and expr[1][0] in MODEL_COMMANDS


# What each model command does, by its name in the tables (ruletables.schema.CommandName).
_COMMANDS: dict[str, Callable[[Model, Any, tuple[int, int] | None], None]] = {
    CommandName.SGP: Model._sgp_all,
    CommandName.ADD_DM: Model._add_dm,
    CommandName.DEFINE_CHUNKS: Model._define_chunks,
    CommandName.GOAL_FOCUS: lambda model, args, loc: model.goal.focus(args),
    CommandName.SET_BUFFER_CHUNK: Model._set_buffer_chunk,
    CommandName.SCHEDULE_EVENT: Model._schedule_event,
    CommandName.LISP: Model._lisp,
    CommandName.INSTALL_DEVICE: lambda model, args, loc: model.call("install-device",
                                                                    [lisp.make_list([("str", d) for d in args])]),
    CommandName.SET_BASE_LEVELS: lambda model, args, loc: model.declarative.set_base_levels(args),
    CommandName.SET_ALL_BASE_LEVELS: lambda model, args, loc: model.declarative.set_all_base_levels(*args),
    CommandName.SET_SIMILARITIES: lambda model, args, loc: model.declarative.set_similarities(args),
    CommandName.SPP: Model._spp_all,
    CommandName.ADD_VISICON_FEATURES: lambda model, args, loc: _add_features(model, args),
    CommandName.SET_VISLOC_DEFAULT: lambda model, args, loc: _vision(model).set_visloc_default(list(args)),
    CommandName.DELETE_ALL_VISICON_FEATURES: lambda model, args, loc: _vision(model).delete_all_visicon_features(),
}


def _add_features(model: Model, features: Any) -> None:
    _vision(model).add_visicon_features([list(lisp.list_items(f, "add-visicon-features")) for f in features])


def _vision(model: Model) -> Vision:
    vision = model.find(Vision)
    if vision is None:
        raise ModuleError("the model has no vision module")
    return vision
