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
from typing import TYPE_CHECKING

from runtime.engine.actr_random import single
from runtime.engine.audio import INTERNAL, SELF, WORD, Audio
from runtime.engine.devices import DeviceList, Devices, DeviceType, Interface
from runtime.engine.lisp import is_tagged, lisp_princ
from runtime.engine.module import BufferSpec, Request, register_module
from runtime.engine.params import Parameter, non_negative, number
from runtime.engine.pm import Movement, PmModule
from runtime.engine.scheduler import seconds_to_ms

if TYPE_CHECKING:
    from runtime.engine.model import Model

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
class _Saying(Movement):
    """Speaking or subvocalizing `text`: 3 features for a new movement, 2 when only the text
    differs from the last one prepared, none for the same text (without regard to case)."""

    text: str = ""
    articulation_ms: int = 0

    def num_to_prepare(self) -> int:
        return NEW_MOVEMENT_FEATURES

    def differences(self, last: Movement) -> int:
        same = isinstance(last, _Saying) and last.text.casefold() == self.text.casefold()
        return 0 if same else CHANGED_TEXT_FEATURES

    def exec_time(self, module: PmModule) -> float:
        return module.initiation_s()

    def finish_time(self, module: PmModule) -> float:
        speech = module
        assert isinstance(speech, Speech)
        self.articulation_ms = speech.articulation_ms(self.text, self.style)
        return single(self.exec_s + single(self.articulation_ms / 1000))

    def output_events(self, module: PmModule) -> None:
        assert isinstance(module, Speech)
        module.say(self)


class _Speak(_Saying):
    style = "SPEAK"


class _Subvocalize(_Saying):
    style = "SUBVOCALIZE"


class Speech(PmModule):
    name = "SPEECH"
    lisp_name = "SPEECH"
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
        self._installed_by_default = microphone
        self.listeners: list[UtteranceListener] = []
        # (model name, text) at the moment the microphone hears the words: ACT-R's output-speech
        self.microphone_hooks: list[Callable[[str, str], None]] = []
        self.articulation_times: dict[str, int] = {}
        # Seconds a real voice takes to say (text, style); when set, it times the model's own
        # speech instead of the syllable rate (a voice layer measures its audio).
        self.measure: Callable[[str, str], float] | None = None

    def attach(self, model: Model) -> None:
        super().attach(model)
        # ACT-R prints what the microphone device hears under the device's name
        self._microphone = model.scheduler.for_module("MICROPHONE")

    def reset(self) -> None:
        # registered articulation times outlive a reset, as they do in ACT-R
        super().reset()
        devices = self.model.find(Devices)
        if devices is not None and "speech" not in devices.interfaces:
            devices.define_interface(Interface("speech"))
            devices.define_device(DeviceType("microphone", init=self._microphone_installed,
                                             remove=self._microphone_removed))

    def made_with_microphone(self, on: bool) -> None:
        """Whether the module hears itself without a microphone device installed (the CLI's runs
        do; innerspeech serve's only once a client installs one); a removed microphone returns to this."""
        self.microphone = self._installed_by_default = on

    def _microphone_installed(self, installed: DeviceList) -> bool:
        self.microphone = True
        return True

    def _microphone_removed(self, installed: DeviceList) -> bool:
        # back to how the module was made: a run that has its microphone from the start keeps it
        self.microphone = self._installed_by_default
        return True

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

    # ------------------------------------------------------------------ requests

    def request(self, request: Request) -> None:
        cmd = request.get("CMD")
        if cmd is None and request.isa in STYLES:
            cmd = request.isa  # `isa speak`: the chunk-type's default cmd, as ACT-R 7 defines it
        if request.isa == "CLEAR" or cmd == "CLEAR":
            self.last_command = "CLEAR"
            self.schedule_ms(0, self.clear, details="CLEAR")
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
        movement = (_Speak if cmd == "SPEAK" else _Subvocalize)(requested_s=self.now, text=text[1])
        self.schedule_ms(0, self._prepare, movement, details=f"{cmd} TEXT {text[1]}")

    def _prepare(self, movement: _Saying) -> None:
        if not self.jammed():
            self.prepare_movement(movement)

    def say(self, movement: _Saying) -> None:
        """The utterance starts at initiation: the audicon hears it, devices and listeners see it."""
        audio = self.model.find(Audio)
        exec_ms = round(single(movement.exec_s * 1000))
        start_s = (self.now_ms + exec_ms) / 1000
        if movement.style == "SPEAK":
            if audio is not None:
                audio.new_word_sound(movement.text, start_s, SELF)
            if self.microphone:
                self._microphone(exec_ms, self._heard, movement.text,
                                 details=f"output-speech {self.model.name} {movement.text}", output="high")
            else:
                self.schedule_ms(exec_ms, None, details=f"SPEAK {movement.text}", output="medium")
        elif audio is not None:
            audio.new_sound(("str", movement.text), movement.articulation_ms,
                            seconds_to_ms(self.param(":SUBVOCALIZE-DETECT-DELAY")), 0, start_s, INTERNAL, WORD)
        utterance = Utterance(movement.text, Voice.OVERT if movement.style == "SPEAK" else Voice.INNER, start_s,
                              movement.articulation_ms / 1000)
        for listener in self.listeners:
            listener(utterance)

    def _heard(self, text: str) -> None:
        """The microphone device's output-speech, at the moment the words start."""
        for hook in self.microphone_hooks:
            hook(self.model.name, text)


register_module(Speech)
