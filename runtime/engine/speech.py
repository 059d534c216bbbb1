"""The speech module and its vocal buffer, with ACT-R 7.27's motor-style timing.

A `+vocal> cmd speak string "..."` (or `cmd subvocalize`) prepares features — 3 for a new
movement, 2 when only the text differs from the last one prepared, 0 for the same text —
50 ms each; then initiation takes 50 ms and articulation max(syllable-rate,
syllable-rate·length/char-per-syllable). What the module says is heard again: at initiation
the audicon gets a word sound at location SELF (subvocalised: an INTERNAL sound with the
subvocalize detect delay and no recoding time). This is the phonological loop the inner
voice runs on. `:randomize-time` varies the preparation time, as ACT-R's motor-style modules
vary it.

Whoever wants to hear the utterances (a text-to-speech voice, a trial log) registers a
listener; the engine never imports them.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from enum import StrEnum
from typing import TYPE_CHECKING, Any

from runtime.engine.actr_random import single
from runtime.engine.audio import INTERNAL, SELF, WORD, Audio
from runtime.engine.lisp import is_tagged, lisp_princ
from runtime.engine.module import BufferSpec, Module, ModuleError, Request, register_module
from runtime.engine.params import Parameter, non_negative, number
from runtime.engine.scheduler import seconds_to_ms

if TYPE_CHECKING:
    from runtime.engine.model import Model

FEATURE_PREP_MS = 50
INITIATION_MS = 50
NEW_MOVEMENT_FEATURES = 3
CHANGED_TEXT_FEATURES = 2
STYLES = ("SPEAK", "SUBVOCALIZE")


class Voice(StrEnum):
    """How a thing is said: aloud (speak) or to oneself (subvocalize)."""

    OVERT = "overt"
    INNER = "inner"


@dataclass(frozen=True)
class Utterance:
    """One thing said; times in seconds."""

    text: str
    kind: Voice
    start_s: float
    duration_s: float


UtteranceListener = Callable[[Utterance], None]


@dataclass(eq=False)
class _Movement:
    style: str
    text: str
    requested_s: float  # ACT-R names a movement in the trace by the time it was requested
    exec_ms: int = 0
    finish_ms: int = 0

    @property
    def label(self) -> str:
        return lisp_princ(self.requested_s)


class Speech(Module):
    name = "SPEECH"
    buffers = (BufferSpec("VOCAL"),)
    parameters = (
        Parameter(":SYLLABLE-RATE", 0.15, non_negative, "seconds per syllable"),
        Parameter(":CHAR-PER-SYLLABLE", 3, lambda v: number(v) and v > 0, "characters per syllable"),
        Parameter(":SUBVOCALIZE-DETECT-DELAY", 0.3, non_negative, "detect time of a subvocalised word"),
    )

    def __init__(self, microphone: bool = True) -> None:
        """`microphone`: ACT-R's microphone device is installed, so speech prints its
        `output-speech` line (the reference runs install it)."""
        super().__init__()
        self.microphone = microphone
        self.listeners: list[UtteranceListener] = []
        # (model name, text) at the moment the microphone hears the words: ACT-R's output-speech
        self.microphone_hooks: list[Callable[[str, str], None]] = []
        self.articulation_times: dict[str, int] = {}
        # Seconds a real voice takes to say (text, style); when set, it times the model's own
        # speech instead of the syllable rate (a voice layer measures its audio).
        self.measure: Callable[[str, str], float] | None = None
        self._reset_state()

    def attach(self, model: Model) -> None:
        super().attach(model)
        # ACT-R prints what the microphone device hears under the device's name
        self._microphone = model.scheduler.for_module("MICROPHONE")

    def _reset_state(self) -> None:
        self.preparation = self.processor = self.execution = "FREE"
        self.last_command = "NONE"
        self.last_prepared: _Movement | None = None
        self.queue: list[_Movement] = []

    def reset(self) -> None:
        # registered articulation times outlive a reset, as they do in ACT-R
        super().reset()
        self._reset_state()

    def add_listener(self, listener: UtteranceListener) -> None:
        """`listener(utterance)` is called once per utterance, in model time order, when its
        articulation is scheduled (50 ms before `start_s`)."""
        self.listeners.append(listener)

    # ------------------------------------------------------------------ articulation

    def register_articulation_time(self, text: str, seconds: float) -> None:
        """ACT-R's `register-articulation-time`; texts compare without regard to case."""
        self.articulation_times[text.casefold()] = seconds_to_ms(seconds)

    def articulation_ms(self, text: str, style: str | None = None) -> int:
        """How long saying `text` takes; never less than one syllable. `style` (SPEAK or
        SUBVOCALIZE) is given for the model's own speech, which a measure may time."""
        known = self.articulation_times.get(text.casefold())
        if known is not None:
            return known
        if self.measure is not None and style is not None:
            return seconds_to_ms(self.measure(text, style))
        rate_ms = seconds_to_ms(self.param(":SYLLABLE-RATE"))
        return round(max(rate_ms, rate_ms * len(text) / self.param(":CHAR-PER-SYLLABLE")))

    # ------------------------------------------------------------------ state

    def _change(self, preparation: str | None = None, processor: str | None = None,
                execution: str | None = None) -> None:
        self.preparation = preparation or self.preparation
        self.processor = processor or self.processor
        self.execution = execution or self.execution
        self.busy = "BUSY" in (self.preparation, self.processor, self.execution)

    def query(self, buffer: str, query: str, value: Any) -> bool:
        if query == "LAST-COMMAND":
            return self.last_command == value
        if query == "STATE" and value == "ERROR":
            return False  # speech requests never fail
        states = {"STATE": "BUSY" if self.busy else "FREE", "MODALITY": "BUSY" if self.busy else "FREE",
                  "PREPARATION": self.preparation, "PROCESSOR": self.processor, "EXECUTION": self.execution}
        if query in states and value in ("FREE", "BUSY"):
            return states[query] == value
        raise ModuleError(f"?vocal> {query.lower()} {value}: not a query of the vocal buffer")

    # ------------------------------------------------------------------ requests

    def request(self, request: Request) -> None:
        cmd = request.get("CMD")
        if cmd is None and request.isa in STYLES:
            cmd = request.isa  # `isa speak`: the chunk-type's default cmd, as ACT-R 7 defines it
        if request.isa == "CLEAR" or cmd == "CLEAR":
            self.last_command = "CLEAR"
            self.schedule_ms(0, self._clear, details="CLEAR")
            return
        if cmd is None:  # ACT-R also takes `+vocal> speak "text"`
            cmd = next((style for style in STYLES if request.get(style) is not None), None)
            text = request.get(cmd) if cmd else None
        else:
            text = request.get("STRING")
        if cmd not in STYLES:
            self.model.warn(f"Invalid command {lisp_princ(cmd)} sent to the vocal buffer")
            return
        self.last_command = cmd
        if not is_tagged(text, "str"):
            self.model.warn(f"String slot in a {cmd} request must be a string.")
            return
        self.schedule_ms(0, self._prepare, _Movement(cmd, text[1], self.now),
                         details=f"{cmd} TEXT {text[1]}")

    def _clear(self) -> None:
        if self._jammed():
            return
        self._change(preparation="BUSY")
        self.schedule_ms(FEATURE_PREP_MS, self._cleared, details="CHANGE-STATE LAST NONE PREP FREE")

    def _cleared(self) -> None:
        self.last_command = "NONE"
        self.last_prepared = None
        self._change(preparation="FREE")

    def _jammed(self) -> bool:
        if self.preparation == "BUSY":
            self.model.warn(f"Module :SPEECH jammed at time {lisp_princ(self.now)}")
            return True
        return False

    def _features(self, movement: _Movement) -> int:
        last = self.last_prepared
        if last is None or last.style != movement.style:
            return NEW_MOVEMENT_FEATURES
        return 0 if last.text.casefold() == movement.text.casefold() else CHANGED_TEXT_FEATURES

    def _prepare(self, movement: _Movement) -> None:
        if self._jammed():
            return
        self._change(preparation="BUSY", processor="BUSY")
        features = self._features(movement)
        self.last_prepared = movement
        self.schedule_ms(self._preparation_ms(features), self._prepared, movement,
                         details=f"PREPARATION-COMPLETE {movement.label}", output="high")

    def _preparation_ms(self, features: int) -> int:
        """The features' preparation time, varied by :randomize-time as ACT-R varies it: in
        seconds, as single floats, then rounded to whole ms."""
        scale = self.param(":RANDOMIZE-TIME")
        if scale is None:
            return features * FEATURE_PREP_MS
        seconds = self.rng.randomize_s(single(single(FEATURE_PREP_MS / 1000) * features), scale)
        return round(single(seconds * 1000))

    def _prepared(self, movement: _Movement) -> None:
        self._change(preparation="FREE")
        self.queue.append(movement)
        self._maybe_execute()

    def _maybe_execute(self) -> None:
        if self.queue and self.execution == "FREE":
            self._perform(self.queue.pop(0))

    def _perform(self, movement: _Movement) -> None:
        self.schedule_ms(INITIATION_MS, self._initiated, details=f"INITIATION-COMPLETE {movement.label}",
                         output="high")
        self._change(processor="BUSY", execution="BUSY")
        articulation = self.articulation_ms(movement.text, movement.style)
        movement.exec_ms = INITIATION_MS
        movement.finish_ms = INITIATION_MS + articulation
        self._output(movement, articulation)
        self.schedule_ms(movement.finish_ms, self._finished, details=f"FINISH-MOVEMENT {movement.label}",
                         output="high")

    def _output(self, movement: _Movement, articulation_ms: int) -> None:
        """The utterance starts at initiation: the audicon hears it, devices and listeners see it."""
        audio = self.model.find(Audio)
        start_s = (self.now_ms + movement.exec_ms) / 1000
        if movement.style == "SPEAK":
            if audio is not None:
                audio.new_word_sound(movement.text, start_s, SELF)
            if self.microphone:
                self._microphone(movement.exec_ms, self._heard, movement.text,
                                 details=f"output-speech {self.model.name} {movement.text}", output="high")
            else:
                self.schedule_ms(movement.exec_ms, None, details=f"SPEAK {movement.text}", output="medium")
        elif audio is not None:
            audio.new_sound(("str", movement.text), articulation_ms,
                            seconds_to_ms(self.param(":SUBVOCALIZE-DETECT-DELAY")), 0, start_s, INTERNAL, WORD)
        utterance = Utterance(movement.text, Voice.OVERT if movement.style == "SPEAK" else Voice.INNER, start_s,
                              articulation_ms / 1000)
        for listener in self.listeners:
            listener(utterance)

    def _heard(self, text: str) -> None:
        """The microphone device's output-speech, at the moment the words start."""
        for hook in self.microphone_hooks:
            hook(self.model.name, text)

    def _initiated(self) -> None:
        self._change(processor="FREE")

    def _finished(self) -> None:
        self._change(execution="FREE")
        self._maybe_execute()


register_module(Speech)
