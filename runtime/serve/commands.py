"""The ACT-R commands a client calls, over one model at a time.

These are the commands ACT-R's own Python client (tutorial/python/actr.py) exposes for models
without a visual device, with ACT-R's names, parameters and results: names come back as their
print names, slot values that are strings in single quotes, times from `get-time` in ms.
What a command prints (pprint-chunks, buffer-status, whynot ...) goes to the `command-trace`
monitors, the model's trace to `model-trace`, warnings to `warning-trace` and `act-r-output`
to `general-trace`, one line at a time, as ACT-R sends them.

Loading, resetting and running take the top-level lock without waiting: a second client that
asks for a run while one is going gets an error reply, never a second model running at once.
Commands that only look or schedule (get-time, buffer-read, new-word-sound ...) need no lock,
so a client's monitor can call them while the run waits for it.
"""
from __future__ import annotations

import math
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path, PurePosixPath
from typing import Any

from runtime.engine.agi import Agi
from runtime.engine.audio import Audio
from runtime.engine.chunks import Chunk
from runtime.engine.devices import Devices
from runtime.engine.errors import ModuleError
from runtime.engine.slotmath import compare
from runtime.engine.lisp import lisp_princ, lisp_repr
from runtime.engine.model import Model
from runtime.engine.scheduler import BREAK, MAX, MIN, seconds_to_ms
from runtime.engine.trace import actr_line
from runtime.engine.vision import Vision
from runtime.serve.dispatcher import CommandError, Dispatcher
from runtime.serve.values import decode, encode, from_json, name

TRACES = ("model-trace", "command-trace", "warning-trace", "general-trace")
DEVICES = ("SPEECH", "MICROPHONE")
# What devices signal (Lisp ACT-R's commands that exist to be monitored), with their parameters.
SIGNALS = {
    "output-key": "A key the model pressed on the virtual keyboard. Params: model key",
    "click-mouse": "A click of the model's virtual mouse. Params: model (x y z) finger",
    "move-cursor": "The model's virtual cursor moved. Params: model cursor (x y z)",
    "delete-cursor": "The model's virtual cursor was removed. Params: model cursor",
}
# The model's own commands a client may call (Model.commands), and whether their strings stay
# strings (Lisp's device lists) rather than becoming names.
MODEL_COMMANDS = {"install-device": True, "remove-device": True, "current-devices": True,
                  "defined-devices": True, "defined-interfaces": True, "start-hand-at-mouse": False,
                  "start-hands-at-home": False, "start-hand-at-key": True, "start-hand-at-keypad": False,
                  "set-hand-location": False, "set-hand-location-fct": False, "set-cursor-position": True,
                  **{name: True for name in (*Agi.COMMANDS, *Agi.ADDERS)}}


def resolve_path(text: str, root: Path | None) -> Path:
    """A file a client names: `ACT-R:dir;dir;file.lisp` under the root, `~/...`, or a path."""
    if text[:6].upper() == "ACT-R:":
        if root is None:
            raise CommandError(f"{text} is an ACT-R logical pathname; start the server with --root ACT-R-FOLDER")
        parts = [p for p in text[6:].split(";") if p]
        if any(p in ("..", ".") or "/" in p or "\\" in p for p in parts):
            raise CommandError(f"{text}: a logical pathname names folders under the ACT-R root only")
        return root.joinpath(*PurePosixPath(*parts).parts) if parts else root
    return Path(text).expanduser()


@dataclass
class Session:
    """The model the clients share, and how it was made."""

    dispatcher: Dispatcher
    load: Callable[[Path], dict[str, Any]]  # compile a source into tables
    root: Path | None = None
    seed: int = 0
    model: Model | None = None
    source: Path | None = None
    microphone: bool = False
    top_level: threading.Lock = field(default_factory=threading.Lock)
    _holder: str | None = None

    # ---- helpers

    def current(self) -> Model:
        if self.model is None:
            raise CommandError("there is no current model: load one with load-act-r-model")
        return self.model

    @contextmanager
    def exclusive(self, what: str) -> Iterator[None]:
        if not self.top_level.acquire(blocking=False):
            raise CommandError(f"{what} cannot be called while {self._holder} is running")
        self._holder = what
        try:
            yield
        finally:
            self._holder = None
            self.top_level.release()

    def say(self, stream: str, text: str) -> None:
        """Send printed output to whoever monitors `stream`, a line at a time."""
        if self.dispatcher.monitored(stream):
            model = self.model.name if self.model is not None else None
            for line in text.splitlines():
                self.dispatcher.evaluate(stream, model, [line + "\n"])

    def warn(self, text: str) -> None:
        self.say("warning-trace", f"#|Warning: {text} |#")

    def _chunk(self, text: Any) -> Chunk:
        model = self.current()
        chunk = model.chunks.get(model.chunks.canonical(name(text)))
        if chunk is None:
            raise CommandError(f"{text!r} does not name a chunk in the current model.")
        return chunk

    def _buffer_name(self, text: Any) -> str:
        buffer = name(text)
        if buffer not in self.current().buffers:
            raise CommandError(f"{text!r} does not name a buffer.")
        return buffer

    # ---- models

    def load_model(self, path_text: Any) -> list[Any]:
        if not isinstance(path_text, str) or not path_text:
            raise CommandError(f"load-act-r-model takes a file name, not {path_text!r}")
        path = resolve_path(path_text, self.root)
        with self.exclusive("load-act-r-model"):
            self._build(path)
        return [True]

    def _build(self, path: Path) -> None:
        from dsl.errors import DiagnosticError

        try:
            tables = self.load(path)
        except DiagnosticError as exc:
            raise CommandError(exc.render()) from None
        except OSError as exc:
            raise CommandError(f"{path}: {exc.strerror or exc}") from None
        if tables.get("MODEL_NAME") is None:
            raise CommandError(f"{path} defines no model")
        before = self.model, self.source
        try:
            Model(tables, seed=self.seed, sinks=[_TraceSink(self)], connect=lambda model: self._connect(model, path))
        except BaseException:
            self.model, self.source = before
            raise

    def _connect(self, model: Model, path: Path) -> None:
        # before the model's first reset, which may already call the clients' commands (a
        # call-act-r-command in its definition) and they the model
        model.dispatch = lambda command, values: self._dispatch(model, command, values)
        speech: Any = model.modules.get("SPEECH")
        if speech is not None:
            speech.made_with_microphone(self.microphone)
            speech.microphone_hooks.append(self._output_speech)
        model.procedural.reward_listeners.append(lambda amount: self._rewarded(model, amount))
        devices = model.find(Devices)
        if devices is not None:
            for signal in SIGNALS:
                devices.monitor(signal, lambda *params, signal=signal: self._signal(model, signal, params))
        self.model, self.source = model, path

    def _rewarded(self, model: Model, amount: Any) -> None:
        # the model's own trigger-reward, told to the clients monitoring the command
        if self.dispatcher.monitored("trigger-reward"):
            self.dispatcher.evaluate("trigger-reward", model.name, [encode(amount)], run=False)

    def _dispatch(self, model: Model, command: str, values: list[Any]) -> Any:
        """A model's `!eval! ("command" ...)`: as ACT-R's dispatch-eval, a failure is a warning and NIL."""
        try:
            results = self.dispatcher.evaluate(command, model.name, [encode(v) for v in values])
        except CommandError as exc:
            self.warn(f"Error {exc} while attempting to evaluate the form {command!r}")
            return None
        return from_json(results[0]) if results else None

    def _output_speech(self, model_name: str, text: str) -> None:
        # the microphone device's call, evaluated as ACT-R's is: its monitors hear the words now
        self.dispatcher.evaluate("output-speech", model_name, [model_name, text])

    def _signal(self, model: Model, signal: str, params: tuple[Any, ...]) -> None:
        # a device's signal, evaluated as ACT-R evaluates it: its monitors get the parameters now
        if self.dispatcher.monitored(signal):
            self.dispatcher.evaluate(signal, model.name, [encode(p) for p in params])

    def reset(self) -> list[Any]:
        with self.exclusive("reset"):
            self.current().reset()
        return [True]

    def reload(self, _compile: Any = None) -> list[Any]:
        if self.source is None:
            raise CommandError("there is no model to reload")
        with self.exclusive("reload"):
            self._build(self.source)
        return [True]

    def current_model(self) -> list[Any]:
        return [self.model.name if self.model is not None else None]

    def mp_models(self) -> list[Any]:
        return [[self.model.name] if self.model is not None else None]

    # ---- running

    def _run(self, what: str, seconds: float, full: bool, real_time: Any = None) -> list[Any]:
        model = self.current()
        if seconds < 0:
            raise CommandError(f"{what}: the time must not be negative, not {seconds}")
        with self.exclusive(what):
            start = model.time
            end_ms = model.scheduler.now_ms + seconds_to_ms(seconds)
            # run-full-time runs the clock to the end even when no event is left: an empty event
            # just after it keeps the queue from running dry
            keep = model.schedule((end_ms + 1) / 1000, None, module="------", details=None, output=None) \
                if full else None
            try:
                reason = model.run(seconds, stop=_paced(model) if real_time not in (None, False) else None)
            finally:
                if keep is not None:
                    keep.cancel()
            # ACT-R answers (seconds run, events processed, whether a break ended it); the
            # number of events is not counted here
            return [round(model.time - start, 3), None, reason == BREAK]

    def run(self, seconds: Any, real_time: Any = None) -> list[Any]:
        return self._run("run", self._seconds("run", seconds), full=False, real_time=real_time)

    def run_full_time(self, seconds: Any, real_time: Any = None) -> list[Any]:
        return self._run("run-full-time", self._seconds("run-full-time", seconds), full=True, real_time=real_time)

    def run_until_time(self, at: Any, real_time: Any = None) -> list[Any]:
        at_s = self._seconds("run-until-time", at)
        return self._run("run-until-time", max(0.0, at_s - self.current().time), full=True, real_time=real_time)

    @staticmethod
    def _model_time_only(what: str, real_time: Any) -> None:
        if real_time not in (None, False):
            raise CommandError(f"{what}: real-time runs are not supported here; model time only")

    @staticmethod
    def _seconds(what: str, value: Any) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise CommandError(f"{what}: the time must be a number of seconds, not {value!r}")
        return float(value)

    def run_n_events(self, count: Any, real_time: Any = None) -> list[Any]:
        if isinstance(count, bool) or not isinstance(count, int) or count <= 0:
            raise CommandError(f"run-n-events: the event count must be a whole number above zero, not {count!r}")
        self._model_time_only("run-n-events", real_time)
        return self._stopping("run-n-events", lambda n, _next_ms: "Stopped because event limit reached"
                              if n == count else None)

    def run_until_condition(self, condition: Any, real_time: Any = None) -> list[Any]:
        """Before each event, the client's command `condition` is asked, with the event's time;
        a true answer stops the run (as ACT-R's run-until-condition does)."""
        if not isinstance(condition, str) or self.dispatcher.lookup(condition) is None:
            raise CommandError(f"run-until-condition: condition must be a command name, not {condition!r}")
        self._model_time_only("run-until-condition", real_time)
        model = self.current()

        def stop(_count: int, next_ms: int) -> str | None:
            try:
                answer = self.dispatcher.evaluate(condition, model.name, [next_ms / 1000])
            except CommandError as exc:
                self.warn(f"Run terminated because of Error:< {exc} > evaluating condition.")
                return "Stopped because condition is true"
            return "Stopped because condition is true" if answer and answer[0] not in (None, False) else None

        return self._stopping("run-until-condition", stop)

    def _stopping(self, what: str, stop) -> list[Any]:
        model = self.current()
        with self.exclusive(what):
            start = model.time
            reason = model.run(None, stop, no_events="Stopped because no events to process")
            return [round(model.time - start, 3), None, reason == BREAK]

    def get_time(self, model_time: Any = True) -> list[Any]:
        if model_time is False:
            return [round(time.monotonic() * 1000)]
        return [self.current().scheduler.now_ms]

    # ---- parameters and devices

    def set_parameter_value(self, param: Any, value: Any) -> list[Any]:
        model = self.current()
        key = name(param)
        try:
            model.sgp(key, decode(value))
        except Exception as exc:
            raise CommandError(str(exc)) from None
        return [encode(model.parameter(key), True)]

    def get_parameter_value(self, param: Any) -> list[Any]:
        model = self.current()
        key = name(param)
        if key not in model.params:
            raise CommandError(f"Parameter {key} is not the name of an available parameter")
        return [encode(model.parameter(key), True)]

    def install_device(self, device: Any) -> list[Any]:
        self._microphone(device, True)
        return self.model_command("install-device", True, device)

    def remove_device(self, device: Any) -> list[Any]:
        self._microphone(device, False)
        return self.model_command("remove-device", True, device)

    def _microphone(self, device: Any, on: bool) -> None:
        """Here the speech microphone a client installs stays through resets and for the models
        loaded after this one, until the client removes it."""
        items = [decode(d) for d in device] if isinstance(device, list) else [decode(device)]
        if items[:2] == list(DEVICES):
            self.microphone = on
            speech: Any = self.current().modules.get("SPEECH")
            if speech is not None:
                speech.made_with_microphone(on)

    def model_command(self, command: str, strings: bool, *params: Any) -> list[Any]:
        """One of the commands the model's modules serve, with the client's values as Lisp's."""
        served = self.current().commands.get(command)
        if served is None:
            raise CommandError(f"the current model has no module serving {command}")
        try:
            return [encode(served(*[from_json(p) if strings else decode(p) for p in params]))]
        except TypeError as exc:
            raise CommandError(f"{command}: {exc}") from None

    # ---- sounds

    def _audio(self) -> Audio:
        audio = self.current().find(Audio)
        if audio is None:
            raise CommandError("the model has no aural module")
        return audio

    def _onset(self, onset: Any, time_in_ms: Any) -> float | None:
        if onset is None or onset is False:
            return None
        if isinstance(onset, bool) or not isinstance(onset, (int, float)):
            raise CommandError(f"the onset must be a number, not {onset!r}")
        return onset / 1000 if time_in_ms not in (None, False) else float(onset)

    def new_word_sound(self, word: Any, onset: Any = None, location: Any = "external",
                       time_in_ms: Any = None) -> list[Any]:
        if not isinstance(word, str):
            raise CommandError(f"new-word-sound takes a string, not {word!r}")
        where = decode(location) if location not in (None, False) else "EXTERNAL"
        self._audio().new_word_sound(word, self._onset(onset, time_in_ms), where)
        return [True]

    def new_digit_sound(self, digit: Any, onset: Any = None, time_in_ms: Any = None) -> list[Any]:
        if isinstance(digit, bool) or not isinstance(digit, (int, float)):
            raise CommandError(f"new-digit-sound takes a number, not {digit!r}")
        self._audio().new_digit_sound(digit, self._onset(onset, time_in_ms))
        return [True]

    def new_tone_sound(self, frequency: Any, duration: Any, onset: Any = None, time_in_ms: Any = None) -> list[Any]:
        for value, what in ((frequency, "frequency"), (duration, "duration")):
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise CommandError(f"new-tone-sound: the {what} must be a number, not {value!r}")
        seconds = duration / 1000 if time_in_ms not in (None, False) else duration
        self._audio().new_tone_sound(frequency, seconds, self._onset(onset, time_in_ms))
        return [True]

    # ---- the visicon (ACT-R's vision commands; a feature's values are decoded as the wire encodes them)

    def _vision(self) -> Vision:
        vision = self.current().find(Vision)
        if vision is None:
            raise CommandError("the model has no vision module")
        return vision

    @staticmethod
    def _lists(what: str, items: tuple[Any, ...]) -> list[list[Any]]:
        if not all(isinstance(item, list) for item in items):
            raise CommandError(f"{what} takes lists of slots and values, not {list(items)!r}")
        return [[decode(v) for v in item] for item in items]

    def add_visicon_features(self, *features: Any) -> list[Any]:
        return [self._vision().add_visicon_features(self._lists("add-visicon-features", features))]

    def modify_visicon_features(self, *mods: Any) -> list[Any]:
        return [self._vision().modify_visicon_features(self._lists("modify-visicon-features", mods))]

    def delete_visicon_features(self, *names: Any) -> list[Any]:
        return [self._vision().delete_visicon_features([decode(n) for n in names])]

    def delete_all_visicon_features(self) -> list[Any]:
        self._vision().delete_all_visicon_features()
        return [True]

    def set_visloc_default(self, *spec: Any) -> list[Any]:
        items = [decode(v) for v in spec]
        tests = []
        while items:
            op = items.pop(0) if isinstance(items[0], str) and items[0] in ("=", "-", "<", ">", "<=", ">=") else "="
            if len(items) < 2 or not isinstance(items[0], str):
                raise CommandError(f"set-visloc-default: a slot without a value in {list(spec)!r}")
            tests.append((op, items.pop(0), items.pop(0)))
        try:
            self._vision().set_visloc_default(tests)
        except ModuleError as exc:
            raise CommandError(f"set-visloc-default: {exc}") from None
        return [True]

    def set_default_vis_loc_slots(self, x: Any, y: Any, z: Any) -> list[Any]:
        self._vision().set_default_vis_loc_slots(name(x), name(y), name(z))
        return [True]

    def add_word_characters(self, *chars: Any) -> list[Any]:
        if not all(isinstance(c, str) and len(c.strip("'")) == 1 for c in chars):
            raise CommandError(f"add-word-characters takes single characters, not {list(chars)!r}")
        return [self._vision().add_word_characters([c.strip("'") for c in chars])]

    @staticmethod
    def _number(what: str, value: Any) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise CommandError(f"{what}: the coordinates must be numbers, not {value!r}")
        return value

    def set_visual_center_point(self, x: Any, y: Any) -> list[Any]:
        self._vision().set_visual_center_point(self._number("set-visual-center-point", x),
                                               self._number("set-visual-center-point", y))
        return [[x, y]]

    def attend_visual_coordinates(self, x: Any, y: Any, distance: Any = None) -> list[Any]:
        what = "attend-visual-coordinates"
        self._vision().attend_visual_coordinates(self._number(what, x), self._number(what, y),
                                                 None if distance is None else self._number(what, distance))
        return [True]

    def remove_visual_finsts(self, set_new: Any = None, restuff: Any = None) -> list[Any]:
        self._vision().remove_visual_finsts(set_new not in (None, False), restuff not in (None, False))
        return [None]

    def print_visicon(self) -> list[Any]:
        self.say("command-trace", self._vision().print_visicon())
        return [None]

    def printed_visicon(self) -> list[Any]:
        return [self._vision().print_visicon() + "\n"]

    # ---- buffers and chunks

    def goal_focus(self, chunk: Any = None) -> list[Any]:
        model = self.current()
        if chunk is None or chunk is False:
            held = model.buffers.chunk("GOAL")
            self.say("command-trace", f"Goal buffer holds {held.name if held else 'nothing'}")
            return [held.name if held else None]
        target = self._chunk(chunk)
        model.goal.focus(target.name)
        return [target.name]

    def buffer_read(self, buffer: Any) -> list[Any]:
        held = self.current().buffers.chunk(self._buffer_name(buffer))
        return [held.name if held else None]

    def buffer_chunk(self, *buffers: Any) -> list[Any]:
        model = self.current()
        names = [self._buffer_name(b) for b in buffers] or sorted(model.buffers.buffers)
        out = []
        for buffer in names:
            held = model.buffers.chunk(buffer)
            self.say("command-trace", f"{buffer}: {held.name if held else 'NIL'}"
                     + (f" [{held.origin.name if held.origin else held.name}]" if held else ""))
            if held:
                self.say("command-trace", chunk_text(held))
            out.append([buffer, held.name if held else None])
        return [out]

    def buffer_status(self, *buffers: Any) -> list[Any]:
        model = self.current()
        names = [self._buffer_name(b) for b in buffers] or sorted(model.buffers.buffers)
        for buffer in names:
            query = model.buffers.query
            status = [(f"{q.lower()} {v.lower()}", query(buffer, q, v))
                      for q, v in (("BUFFER", "EMPTY"), ("BUFFER", "FULL"), ("BUFFER", "FAILURE"), ("BUFFER", "REQUESTED"),
                                   ("BUFFER", "UNREQUESTED"), ("STATE", "FREE"), ("STATE", "BUSY"), ("STATE", "ERROR"))]
            status += model.buffers[buffer].module.status(buffer)
            lines = [f"{buffer}:", *(f"  {label:<22}: {lisp_repr(value)}" for label, value in status)]
            self.say("command-trace", "\n".join(lines))
        return [names]

    def _chunk_or_spec(self, chunk: Any) -> Chunk:
        """A chunk's name, or a (slot value ...) spec that makes one, as set-buffer-chunk takes it."""
        if not isinstance(chunk, list):
            return self._chunk(chunk)
        model = self.current()
        slots = self._mods("set-buffer-chunk", tuple(chunk))
        return model.chunks.add(Chunk(model.chunks.new_name("CHUNK"), None, slots))

    def set_buffer_chunk(self, buffer: Any, chunk: Any, requested: Any = True) -> list[Any]:
        """ACT-R's set-buffer-chunk: a copy of the chunk in the buffer now (the old one cleared)."""
        held = self.current().buffers.set_chunk(self._buffer_name(buffer), self._chunk_or_spec(chunk),
                                                requested=requested not in (None, False))
        return [held.name]

    def schedule_set_buffer_chunk(self, buffer: Any, chunk: Any, at: Any, options: Any = None) -> list[Any]:
        model = self.current()
        given = {str(k).lower(): v for k, v in (options or [])}
        name_ = self._buffer_name(buffer)
        requested = given.get("requested", True) not in (None, False)
        delay_ms = self._event_time("schedule-set-buffer-chunk", at, options)
        action: Callable[..., Any]
        args: tuple[Any, ...]
        if isinstance(chunk, list):
            # ACT-R makes a spec's chunk only when the event runs, so its trace line names none
            action, args = self._set_from_spec, (model, name_, self._mods("set-buffer-chunk", tuple(chunk)), requested)
            details = f"SET-BUFFER-CHUNK-FROM-SPEC {name_} "
        else:
            source = self._chunk(chunk)
            action, args = model.buffers.set_chunk, (name_, source, requested)
            details = f"SET-BUFFER-CHUNK {name_} {source.name}" + ("" if requested else " NIL")
        level = given.get("output", "low")
        output = None if level in (None, False) else "low" if level is True else str(level).lower().lstrip(":")
        event = model.scheduler.schedule_at(model.scheduler.now_ms + delay_ms, action, *args,
                                            module=str(given.get("module") or ":NONE").upper().lstrip(":"),
                                            details=details if output else None, output=output)
        return [event.seq]

    @staticmethod
    def _set_from_spec(model: Model, buffer: str, slots: dict[str, Any], requested: bool) -> None:
        made = model.chunks.add(Chunk(model.chunks.new_name("CHUNK"), None, slots))
        model.buffers.set_chunk(buffer, made, requested=requested, copy=False)

    def spp(self, *params: Any) -> list[Any]:
        """ACT-R's spp from a client: (production :param value ...) sets, (production :param ...)
        answers each production's values."""
        model = self.current()
        names, rest = [], list(params)
        while rest and not (isinstance(rest[0], str) and rest[0].startswith(":")):
            names.append(rest.pop(0))
        productions = self._productions(tuple(names))
        if all(isinstance(k, str) and k.startswith(":") for k in rest):
            return [[[_production_value(p, decode(k)) for k in rest] for p in productions]]
        if len(rest) % 2:
            raise CommandError(f"spp: a parameter without a value in {rest!r}")
        settings = tuple((decode(k), decode(v)) for k, v in zip(rest[::2], rest[1::2]))
        for p in productions:
            model.procedural.spp(p.name, settings)
        return [True]

    def trigger_reward(self, reward: Any, maintenance: Any = None) -> list[Any]:
        self.current().procedural.trigger_reward(decode(reward))
        return [True]

    def chunk_p(self, chunk: Any) -> list[Any]:
        model = self.current()
        found = decode(chunk)
        return [isinstance(found, str) and model.chunks.get(model.chunks.canonical(found)) is not None]

    def copy_chunk(self, chunk: Any) -> list[Any]:
        return [self.current().chunks.copy(self._chunk(chunk)).name]

    def model_output(self, text: Any) -> list[Any]:
        self.current().output(text if isinstance(text, str) else lisp_princ(decode(text)))
        return [None]

    def clear_buffer(self, buffer: Any) -> list[Any]:
        cleared = self.current().buffers.clear(self._buffer_name(buffer))
        return [cleared.name if cleared else None]

    def chunk_slot_value(self, chunk: Any, slot: Any) -> list[Any]:
        model = self.current()
        found = model.chunks.get(model.chunks.canonical(decode(chunk))) if isinstance(decode(chunk), str) else None
        if found is None:  # as ACT-R answers it: a warning and NIL, not an error
            self.warn(f"{lisp_princ(decode(chunk))} does not name a chunk in the current model.")
            return [None]
        return [encode(found.slots.get(name(slot)), True)]

    def buffer_slot_value(self, buffer: Any, slot: Any) -> list[Any]:
        held = self.current().buffers.chunk(self._buffer_name(buffer))
        if held is None:
            raise CommandError(f"the {buffer} buffer is empty")
        return [encode(held.slots.get(name(slot)), True)]

    def mod_chunk(self, chunk: Any, *mods: Any) -> list[Any]:
        target = self._chunk(chunk)
        target.slots.update(self._mods("mod-chunk", mods))
        target.modified()
        return [target.name]

    def mod_focus(self, *mods: Any) -> list[Any]:
        model = self.current()
        held = model.buffers.chunk("GOAL")
        if held is None:
            raise CommandError("mod-focus: the goal buffer is empty")
        model.goal.mod_focus(tuple(self._mods("mod-focus", mods).items()))
        return [held.name]

    @staticmethod
    def _mods(what: str, mods: tuple[Any, ...]) -> dict[str, Any]:
        if len(mods) % 2:
            raise CommandError(f"{what}: a slot without a value in {list(mods)!r}")
        return {name(slot): decode(value) for slot, value in zip(mods[::2], mods[1::2])}

    def _specs(self, what: str, definitions: tuple[Any, ...]) -> list[dict[str, Any]]:
        specs = []
        for definition in definitions:
            if not isinstance(definition, list) or not definition:
                raise CommandError(f"{what}: a chunk is a list (name isa type slot value ...), not {definition!r}")
            items = list(definition)
            chunk_name = None
            if not (isinstance(items[0], str) and items[0].upper() == "ISA"):
                chunk_name = name(items.pop(0))
            type_name = None
            if items and isinstance(items[0], str) and items[0].upper() == "ISA":
                if len(items) < 2:
                    raise CommandError(f"{what}: isa without a chunk-type in {definition!r}")
                type_name = name(items[1])
                items = items[2:]
            slots = self._mods(what, tuple(items))
            model = self.current()
            if chunk_name is None:
                chunk_name = model.chunks.new_name(type_name or "CHUNK")
            specs.append({"name": chunk_name, "type": type_name, "slots": tuple(slots.items())})
        return specs

    def add_dm(self, *definitions: Any) -> list[Any]:
        specs = self._specs("add-dm", definitions)
        self.current().command("add-dm", tuple(specs))
        return [[s["name"] for s in specs]]

    def define_chunks(self, *definitions: Any) -> list[Any]:
        specs = self._specs("define-chunks", definitions)
        self.current().command("define-chunks", tuple(specs))
        return [[s["name"] for s in specs]]

    def pprint_chunks(self, *chunks: Any) -> list[Any]:
        model = self.current()
        found = [self._chunk(c) for c in chunks] if chunks else list(model.declarative.chunks)
        for chunk in found:
            self.say("command-trace", chunk_text(chunk))
        return [[c.name for c in found]]

    # ---- productions and memory

    def _productions(self, names: tuple[Any, ...]):
        procedural = self.current().procedural
        by_name = {p.name: p for p in procedural.productions}
        wanted = [name(n) for n in names] or list(by_name)
        unknown = [n for n in wanted if n not in by_name]
        if unknown:
            raise CommandError(f"no production named {', '.join(unknown)}")
        return [by_name[n] for n in wanted]

    def whynot(self, *productions: Any) -> list[Any]:
        model = self.current()
        matching = []
        for p in self._productions(productions):
            bindings = None if p.name in model.procedural.disabled else model.procedural.match(p)
            if bindings is None:
                why = "is disabled" if p.name in model.procedural.disabled else "does NOT match"
                self.say("command-trace", f"Production {p.name} {why}.")
            else:
                matching.append(p.name)
                values = " ".join(f"={v.lower()} {lisp_repr(x)}" for v, x in bindings.items())
                self.say("command-trace", f"Production {p.name} matches: {values}")
        return [matching or None]

    def dm(self, *chunks: Any) -> list[Any]:
        """Print chunks of declarative memory (all of them when none is named)."""
        model = self.current()
        found = [self._chunk(c) for c in chunks] if chunks else [c for c in model.declarative.chunks]
        for chunk in found:
            self.say("command-trace", chunk_text(chunk))
        return [[c.name for c in found] or None]

    def sdm(self, *spec: Any) -> list[Any]:
        """Search declarative memory: `{modifier} slot value ...`, `isa type` allowed; slot
        values compare as everywhere in ACT-R (strings without regard to case, 1 = 1.0)."""
        if not spec:
            return self.dm()
        items = list(spec)
        if items and isinstance(items[0], str) and items[0].upper() == "ISA":
            items = items[2:]  # ACT-R 7: isa names no slot; the slots tested are what counts
        tests = []
        while items:
            op = items.pop(0) if isinstance(items[0], str) and items[0] in ("=", "-", "<", ">", "<=", ">=") else "="
            if len(items) < 2:
                raise CommandError(f"sdm: a slot without a value in {list(spec)!r}")
            tests.append((op, name(items.pop(0)), decode(items.pop(0))))
        model = self.current()
        canonical = model.chunks.canonical
        found = [c for c in model.declarative.chunks
                 if all(compare(op, canonical(c.slots.get(slot)), canonical(v)) for op, slot, v in tests)]
        for chunk in found:
            self.say("command-trace", chunk_text(chunk))
        return [[c.name for c in found] or None]

    def whynot_dm(self, *chunks: Any) -> list[Any]:
        model = self.current()
        found = [self._chunk(c) for c in chunks] if chunks else list(model.declarative.chunks)
        for chunk in found:
            where = "is in declarative memory" if chunk.in_dm else "is not in declarative memory"
            self.say("command-trace", f"{chunk_text(chunk)}\n{chunk.name} {where}")
        return [[c.name for c in found if c.in_dm] or None]

    def penable(self, *productions: Any) -> list[Any]:
        names = [p.name for p in self._productions(productions)]
        self.current().procedural.disabled.difference_update(names)
        return [True]

    def pdisable(self, *productions: Any) -> list[Any]:
        names = [p.name for p in self._productions(productions)]
        self.current().procedural.disabled.update(names)
        return [True]

    # ---- output

    def act_r_output(self, text: Any) -> list[Any]:
        self.say("general-trace", text if isinstance(text, str) else lisp_princ(decode(text)))
        return [None]

    def print_warning(self, text: Any) -> list[Any]:
        self.warn(text if isinstance(text, str) else lisp_princ(decode(text)))
        return [None]

    def act_r_random(self, limit: Any) -> list[Any]:
        if isinstance(limit, bool) or not isinstance(limit, (int, float)) or limit <= 0:
            raise CommandError(f"act-r-random takes a positive number, not {limit!r}")
        return [self.current().rng.random(limit)]

    def _schedule(self, what: str, at_ms: int, action: Any, options: Any) -> list[Any]:
        """schedule-event and its relatives from a client: `action` a command's name, the options
        as actr.py sends them, (name value) pairs."""
        model = self.current()
        if not isinstance(action, str):
            raise CommandError(f"{what}: the action must be a command's name, not {action!r}")
        given = {str(k).lower(): v for k, v in (options or [])}
        params = given.get("params") or []
        if not isinstance(params, list):
            raise CommandError(f"{what}: params must be a list, not {params!r}")
        module = given.get("module") or ":NONE"
        priority = given.get("priority") or 0
        if isinstance(priority, str):
            priority = {":MAX": MAX, ":MIN": MIN}.get(priority.upper(), 0)
        output = given.get("output", True)
        level = None if output in (None, False) else "LOW" if output is True else str(output).upper().lstrip(":")
        details = given.get("details")
        event = model.schedule_call(at_ms, ("str", action), tuple(from_json(p) for p in params),
                                    module=str(module).upper().lstrip(":"), priority=priority, output=level,
                                    details=details if isinstance(details, str) else None,
                                    maintenance=given.get("maintenance") not in (None, False))
        return [event.seq]

    def _event_time(self, what: str, value: Any, options: Any) -> int:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise CommandError(f"{what}: the time must be a number, not {value!r}")
        in_ms = dict((str(k).lower(), v) for k, v in (options or [])).get("time-in-ms") not in (None, False)
        return round(value) if in_ms else seconds_to_ms(value)

    def schedule_event(self, at: Any, action: Any, options: Any = None) -> list[Any]:
        return self._schedule("schedule-event", self._event_time("schedule-event", at, options), action, options)

    def schedule_event_relative(self, delay: Any, action: Any, options: Any = None) -> list[Any]:
        delay_ms = self._event_time("schedule-event-relative", delay, options)
        return self._schedule("schedule-event-relative", self.current().scheduler.now_ms + delay_ms, action, options)

    def schedule_event_now(self, action: Any, options: Any = None) -> list[Any]:
        return self._schedule("schedule-event-now", self.current().scheduler.now_ms, action, options)

    def permute_list(self, items: Any) -> list[Any]:
        if not isinstance(items, list):
            raise CommandError(f"permute-list takes a list, not {items!r}")
        return [self.current().rng.permute(items)]

    def correlation(self, results: Any, data: Any, output: Any = True) -> list[Any]:
        xs, ys = _paired("correlation", results, data)
        n = len(xs)
        mx, my = sum(xs) / n, sum(ys) / n
        spread = math.sqrt(sum(x * x for x in xs) / n - mx * mx) * math.sqrt(sum(y * y for y in ys) / n - my * my)
        r = (sum(x * y for x, y in zip(xs, ys)) / n - mx * my) / spread if spread else 0.0
        return self._statistic("CORRELATION", r, output)

    def mean_deviation(self, results: Any, data: Any, output: Any = True) -> list[Any]:
        xs, ys = _paired("mean-deviation", results, data)
        return self._statistic("MEAN DEVIATION", math.sqrt(sum((x - y) ** 2 for x, y in zip(xs, ys)) / len(xs)),
                               output)

    def _statistic(self, label: str, value: float, output: Any) -> list[Any]:
        if output not in (None, False):  # ACT-R may also write to a file; here it is only printed
            self.say("command-trace", f"{label}: {value:6.3f}")
        return [value]

    def running(self) -> list[Any]:
        return [self.top_level.locked()]

    def table(self) -> dict[str, Callable[..., list[Any]]]:
        """ACT-R's command names, and what serves each."""
        return {
            "load-act-r-model": self.load_model, "load-act-r-code": self.load_model, "reset": self.reset,
            "reload": self.reload, "current-model": self.current_model, "mp-models": self.mp_models,
            "run": self.run, "run-full-time": self.run_full_time, "run-until-time": self.run_until_time,
            "run-n-events": self.run_n_events, "run-until-condition": self.run_until_condition,
            "get-time": self.get_time, "mp-time-ms": lambda: self.get_time(True),
            "set-parameter-value": self.set_parameter_value, "get-parameter-value": self.get_parameter_value,
            "install-device": self.install_device, "new-word-sound": self.new_word_sound,
            "new-digit-sound": self.new_digit_sound, "new-tone-sound": self.new_tone_sound,
            "goal-focus": self.goal_focus, "buffer-read": self.buffer_read, "buffer-chunk": self.buffer_chunk,
            "buffer-status": self.buffer_status, "clear-buffer": self.clear_buffer,
            "chunk-slot-value": self.chunk_slot_value, "buffer-slot-value": self.buffer_slot_value,
            "mod-chunk": self.mod_chunk, "mod-focus": self.mod_focus, "add-dm": self.add_dm,
            "define-chunks": self.define_chunks, "pprint-chunks": self.pprint_chunks, "whynot": self.whynot,
            "whynot-dm": self.whynot_dm, "dm": self.dm, "sdm": self.sdm,
            "penable": self.penable, "pdisable": self.pdisable,
            "act-r-output": self.act_r_output, "print-warning": self.print_warning,
            "act-r-random": self.act_r_random, "act-r-running-p": self.running,
            "correlation": self.correlation, "mean-deviation": self.mean_deviation,
            **{command: (lambda *params, command=command, strings=strings: self.model_command(command, strings, *params))
               for command, strings in MODEL_COMMANDS.items() if command not in ("install-device", "remove-device")},
            "remove-device": self.remove_device,
            "permute-list": self.permute_list, "schedule-event": self.schedule_event,
            "set-buffer-chunk": self.set_buffer_chunk, "chunk-p": self.chunk_p, "copy-chunk": self.copy_chunk,
            "model-output": self.model_output, "schedule-set-buffer-chunk": self.schedule_set_buffer_chunk,
            "spp": self.spp, "trigger-reward": self.trigger_reward,
            "schedule-event-relative": self.schedule_event_relative, "schedule-event-now": self.schedule_event_now,
            "add-visicon-features": self.add_visicon_features, "modify-visicon-features": self.modify_visicon_features,
            "delete-visicon-features": self.delete_visicon_features,
            "delete-all-visicon-features": self.delete_all_visicon_features,
            "set-visloc-default": self.set_visloc_default, "print-visicon": self.print_visicon,
            "printed-visicon": self.printed_visicon, "set-default-vis-loc-slots": self.set_default_vis_loc_slots,
            "add-word-characters": self.add_word_characters, "set-visual-center-point": self.set_visual_center_point,
            "attend-visual-coordinates": self.attend_visual_coordinates,
            "remove-visual-finsts": self.remove_visual_finsts,
        }


def _production_value(p: Any, key: Any) -> Any:
    """One production parameter as spp answers it."""
    values = {":U": p.utility, ":UTILITY": p.utility, ":REWARD": p.reward, ":AT": p.action_time,
              ":FIXED-UTILITY": True if p.fixed else None, ":NAME": p.name}
    if key not in values:
        raise CommandError(f"spp: unknown production parameter {key}")
    return encode(values[key])


def _paced(model: Model) -> Callable[[int, int], str | None]:
    """A real-time run: each event waits until as much wall-clock time has passed since the
    run began as model time will have (ACT-R's real-time mode); the events are the same."""
    start_ms, start_wall = model.scheduler.now_ms, time.monotonic()

    def wait(_count: int, next_ms: int) -> None:
        delay = start_wall + (next_ms - start_ms) / 1000 - time.monotonic()
        if delay > 0:
            time.sleep(delay)
        return None

    return wait


def _numbers(value: Any) -> list[float]:
    """The numbers of a nested list, in order, as ACT-R's numbers-list finds them."""
    if isinstance(value, list):
        return [n for item in value for n in _numbers(item)]
    return [value] if isinstance(value, (int, float)) and not isinstance(value, bool) else []


def _paired(what: str, results: Any, data: Any) -> tuple[list[float], list[float]]:
    xs, ys = _numbers(results), _numbers(data)
    n = min(len(xs), len(ys))
    if n == 0:
        raise CommandError(f"{what}: no numbers to compare in {results!r} and {data!r}")
    return xs[:n], ys[:n]


def chunk_text(chunk: Chunk) -> str:
    """A chunk as pprint-chunks prints it: its name, then a slot and its value a line."""
    lines = [chunk.name]
    width = max((len(s) for s in chunk.slots), default=0)
    for slot, value in chunk.slots.items():
        if value is not None:
            lines.append(f"  {slot:<{width}}  {lisp_repr(value)}")
    return "\n".join(lines)


class _TraceSink:
    """The model's trace, to the `model-trace` monitors a line at a time (Lisp ACT-R's format)."""

    def __init__(self, session: Session) -> None:
        self.session = session

    def event(self, time_ms: int, module: str, details: str) -> None:
        if self.session.dispatcher.monitored("model-trace"):
            self.session.say("model-trace", actr_line(time_ms, module, details))

    def output(self, time_ms: int, text: str) -> None:
        if self.session.dispatcher.monitored("model-trace"):
            self.session.say("model-trace", text)


def define_all(dispatcher: Dispatcher, session: Session) -> None:
    for command, function in session.table().items():
        doc = (function.__doc__ or "").strip().splitlines()[0] if getattr(function, "__doc__", None) else ""
        dispatcher.define(command, function, doc or f"ACT-R's {command}")
    for stream in TRACES:
        dispatcher.define(stream, None, f"Output of {stream.split('-')[0]} for monitoring - shouldn't be evaluated.")
    dispatcher.define("output-speech", None, "What the model says, when its microphone hears it. Params: model string")
    for signal, doc in SIGNALS.items():
        dispatcher.define(signal, None, doc)

