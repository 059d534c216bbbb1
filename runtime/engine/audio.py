"""The audio module: the audicon and the aural-location and aural buffers, as ACT-R 7.27 has them.

A sound event enters the audicon when it is created (its onset may lie ahead). It becomes
detectable `delay` after its onset — 0.3 s for words — and at that moment, if the
aural-location buffer is empty, the module stuffs it with the event (`:attended nil`, the
default spec). `+aural-location>` finds a detectable event by its features; `+aural> event
=loc` attends it, and the sound's content reaches the aural buffer `recode` later (for words
max(d/2, d − 0.15), d the word's duration, which is its articulation time). An event leaves the
audicon `:sound-decay-time` after it ends.

`:randomize-time` varies the detect delays of words, digits and tones (a digit's duration
too) and the time to encode a sound, as ACT-R does. Times are whole milliseconds, as ACT-R
keeps them for sounds; an event chunk's ONSET and
OFFSET slots are milliseconds too, DURATION seconds.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Protocol, runtime_checkable

from runtime.engine.chunks import Chunk
from runtime.engine.lisp import is_number
from runtime.engine.module import BufferSpec, Module, ModuleError, Request, register_module
from runtime.engine.params import Parameter, non_negative, t_or_nil
from runtime.engine.scheduler import MAX, MIN, Event, seconds_to_ms
from runtime.engine.slotmath import compare

EXTERNAL, INTERNAL, SELF = "EXTERNAL", "INTERNAL", "SELF"
WORD = "WORD"
RELATIVE_VALUES = ("LOWEST", "HIGHEST")


@runtime_checkable
class Articulation(Protocol):
    """What a word sound needs from the speech module: how long the model takes to say it."""

    def articulation_ms(self, text: str, style: str | None = None) -> int: ...


@dataclass(eq=False)
class SoundEvent:
    """One sound in the audicon; `event` is its AUDIO-EVENTn chunk, `sound` the chunk of its
    content (WORDn for words) that attending fills in."""

    onset_ms: int
    duration_ms: int
    delay_ms: int
    recode_ms: int
    content: Any
    kind: str
    location: str
    event: Chunk
    sound: Chunk
    pitch: str = "MIDDLE"
    attended: bool = False

    @property
    def offset_ms(self) -> int:
        return self.onset_ms + self.duration_ms

    @property
    def detect_ms(self) -> int:
        return self.onset_ms + self.delay_ms

    def finished(self, now_ms: int) -> bool:
        return now_ms >= self.offset_ms

    def features(self, now_ms: int) -> dict[str, Any]:
        """The event chunk's slots now; offset and duration are known once the sound ended."""
        slots: dict[str, Any] = {"ONSET": self.onset_ms, "LOCATION": self.location, "KIND": self.kind,
                                 "ID": self.event.name, "PITCH": self.pitch}
        if self.finished(now_ms):
            slots["OFFSET"] = self.offset_ms
            slots["DURATION"] = self.duration_ms / 1000
        return slots


def word_recode_ms(duration_ms: int) -> int:
    """Hearing a word takes half its duration, or all but its last 150 ms if that is longer."""
    return max(round(duration_ms / 2), duration_ms - 150)


ANY = object()  # a request that says nothing about :attended or :finished


@dataclass
class _FindSpec:
    tests: tuple[tuple[str, str, Any], ...] = ()
    attended: Any = ANY
    finished: Any = ANY


DEFAULT_STUFF_SPEC = _FindSpec(attended=None)


class Audio(Module):
    name = "AUDIO"
    buffers = (BufferSpec("AURAL-LOCATION"), BufferSpec("AURAL"))
    parameters = (
        Parameter(":DIGIT-DETECT-DELAY", 0.3, non_negative, "lag between onset and detectability of digits and words"),
        Parameter(":DIGIT-RECODE-DELAY", 0.5, non_negative, "recoding time of digits (and of a failed attend)"),
        Parameter(":DIGIT-DURATION", 0.6, non_negative, "how long a digit sound lasts"),
        Parameter(":TONE-DETECT-DELAY", 0.05, non_negative, "lag between onset and detectability of tones"),
        Parameter(":TONE-RECODE-DELAY", 0.285, non_negative, "recoding time of tones"),
        Parameter(":SOUND-DECAY-TIME", 3.0, non_negative, "how long an ended sound stays in the audicon"),
        Parameter(":OVERSTUFF-AURAL-LOCATION", None, t_or_nil, "a new sound may replace one stuffed earlier"),
        Parameter(":UNSTUFF-AURAL-LOCATION", None, lambda v: t_or_nil(v) or non_negative(v),
                  "take an unused stuffed chunk out: after this many seconds, or when its sound decays (T)"),
    )

    def __init__(self) -> None:
        super().__init__()
        self.audicon: list[SoundEvent] = []
        self.loc_failure = False
        self.last_stuffed: SoundEvent | None = None
        self._unstuffing: Event | None = None

    def reset(self) -> None:
        super().reset()
        self.audicon = []
        self.loc_failure = False
        self.last_stuffed = None
        self._unstuffing = None

    # ------------------------------------------------------------------ creating sounds

    def new_word_sound(self, word: str, onset_s: float | None = None, location: str = EXTERNAL) -> SoundEvent:
        """ACT-R's `new-word-sound`: the word lasts as long as the model would take to say it."""
        # the speech module, found by what it offers: it imports this module, not the other way
        articulation = next((m for m in self.model.modules.values() if isinstance(m, Articulation)), None)
        if articulation is None:
            raise ModuleError("word sounds need the speech module for their duration")
        duration = articulation.articulation_ms(word)
        return self.new_sound(("str", word), duration, self._varied(":DIGIT-DETECT-DELAY"),
                              word_recode_ms(duration), onset_s, location, WORD, "WORD")

    def new_digit_sound(self, digit: int | float, onset_s: float | None = None) -> SoundEvent:
        duration = self._varied(":DIGIT-DURATION")  # drawn before the delay, as ACT-R draws them
        return self.new_sound(digit, duration, self._varied(":DIGIT-DETECT-DELAY"),
                              seconds_to_ms(self.param(":DIGIT-RECODE-DELAY")), onset_s, EXTERNAL, "DIGIT", "DIGIT")

    def new_tone_sound(self, frequency: int | float, duration_s: float, onset_s: float | None = None) -> SoundEvent:
        pitch = "HIGH" if frequency > 1500 else "LOW" if frequency < 900 else "MIDDLE"
        return self.new_sound(frequency, seconds_to_ms(duration_s), self._varied(":TONE-DETECT-DELAY"),
                              seconds_to_ms(self.param(":TONE-RECODE-DELAY")), onset_s, EXTERNAL, "TONE", "TONE",
                              pitch)

    def _vary_ms(self, ms: int) -> int:
        """A time as :randomize-time varies it (ACT-R varies the audio module's times always)."""
        return self.rng.randomize_ms(ms, self.param(":RANDOMIZE-TIME"))

    def _varied(self, name: str) -> int:
        return self._vary_ms(seconds_to_ms(self.param(name)))

    def new_sound(self, content: Any, duration_ms: int, delay_ms: int, recode_ms: int,
                  onset_s: float | None = None, location: str = EXTERNAL, kind: str = "SPEECH",
                  sound_prefix: str = "SOUND", pitch: str = "MIDDLE") -> SoundEvent:
        """ACT-R's `new-other-sound` (times in ms); onset None means now. `sound_prefix` names
        the content chunk (WORD0, DIGIT0 …) as ACT-R names it for each kind of sound."""
        onset_ms = self.now_ms if onset_s is None else seconds_to_ms(onset_s)
        if onset_ms < self.now_ms:
            raise ModuleError(f"a sound cannot start at {onset_ms / 1000} s, before now ({self.now} s)")
        sound = self.create_chunk("SOUND", {}, sound_prefix)
        event = self.create_chunk("AUDIO-EVENT", {}, "AUDIO-EVENT")
        evt = SoundEvent(onset_ms, duration_ms, delay_ms, recode_ms, content, kind, location.upper(), event, sound,
                         pitch)
        self.audicon.append(evt)
        self.schedule_at_ms(evt.detect_ms, self._stuff, output=None)
        self.schedule_at_ms(onset_ms, None, details="new-sound", output="medium")
        return evt

    # ------------------------------------------------------------------ the audicon

    def _purge(self) -> None:
        decay = seconds_to_ms(self.param(":SOUND-DECAY-TIME"))
        now = self.now_ms
        self.audicon = [e for e in self.audicon if e.offset_ms + decay >= now]

    def current_audicon(self) -> list[SoundEvent]:
        """The sounds that have begun and not yet decayed."""
        self._purge()
        return [e for e in self.audicon if e.onset_ms <= self.now_ms]

    def detectable_audicon(self) -> list[SoundEvent]:
        self._purge()
        return [e for e in self.audicon if e.detect_ms <= self.now_ms]

    def _event_of(self, chunk: Chunk | None) -> SoundEvent | None:
        ident = chunk.get("ID") if chunk is not None else None
        return next((e for e in self.audicon if e.event.name == ident), None)

    # ------------------------------------------------------------------ queries

    def query(self, buffer: str, query: str, value: Any) -> bool:
        if buffer == "AURAL-LOCATION":
            return self._query_location(query, value)
        if query in ("STATE", "MODALITY", "EXECUTION"):
            if value in ("FREE", "BUSY"):
                return self.busy == (value == "BUSY")
            if value == "ERROR" and query == "STATE":
                return self.error
        elif query in ("PREPARATION", "PROCESSOR") and value in ("FREE", "BUSY"):
            return value == "FREE"  # hearing prepares and processes nothing
        raise ModuleError(f"?aural> {query.lower()} {value}: not a query of the aural buffer")

    def _query_location(self, query: str, value: Any) -> bool:
        if query == "STATE":
            if value == "FREE":
                return True  # aural-location requests complete at once
            if value == "BUSY":
                return False
            if value == "ERROR":
                return self.loc_failure
        elif query in ("ATTENDED", "FINISHED"):
            evt = self._event_of(self.model.buffers.chunk("AURAL-LOCATION"))
            if evt is None:
                return False
            have = evt.attended if query == "ATTENDED" else evt.finished(self.now_ms)
            return have == (value is not None)
        raise ModuleError(f"?aural-location> {query.lower()} {value}: not a query of the aural-location buffer")

    # ------------------------------------------------------------------ requests

    def request(self, request: Request) -> None:
        if request.buffer == "AURAL-LOCATION":
            spec = _FindSpec(request.tests, request.params.get(":ATTENDED", ANY),
                             request.params.get(":FINISHED", ANY))
            self.schedule_ms(0, self._find_sound, spec, False, details="FIND-SOUND", output="medium")
            return
        if request.isa == "CLEAR" or request.get("CMD") == "CLEAR":
            self.schedule_ms(0, self._clear, details="CLEAR", output="medium")
            return
        name = request.get("EVENT")
        chunk = self.model.chunks.get(name) if isinstance(name, str) else None
        if chunk is None:
            self.model.warn("Invalid command to the aural buffer does not describe a valid action")
            return
        # the chunk is read now: the aural-location buffer is cleared before attending starts
        self.schedule_ms(0, self._attend, chunk, details=f"ATTEND-SOUND {name}", output="medium")

    def _clear(self) -> None:
        self.busy = False
        self.error = False
        self.loc_failure = False

    def _find_sound(self, spec: _FindSpec, stuffed: bool) -> None:
        matches = self._matching(spec)
        self.loc_failure = False
        if not matches:
            self.schedule_ms(0, self._find_failed, details="find-sound-failure", output="medium")
            return
        # ACT-R's random-item, which draws from the stream even when one sound matches
        evt = self.rng.pick(matches)
        if stuffed and self.model.buffers.chunk("AURAL-LOCATION") is not None:
            self.schedule_ms(0, self.model.buffers.overwrite, "AURAL-LOCATION", evt.event,
                             details=f"OVERWRITE-BUFFER-CHUNK AURAL-LOCATION {evt.event.name} NIL", priority=10)
        else:
            self.set_buffer_chunk("AURAL-LOCATION", evt.event, requested=not stuffed, priority=10)
        if stuffed:
            self.last_stuffed = evt
            self._schedule_unstuff(evt)
        if not evt.finished(self.now_ms):
            # the chunk learns the sound's offset and duration when it ends, if still held
            self.schedule_ms(evt.offset_ms - self.now_ms, self._ended, evt, priority=9, maintenance=True)

    def _matching(self, spec: _FindSpec) -> list[SoundEvent]:
        now = self.now_ms
        events = self.detectable_audicon()
        if spec.attended is not ANY:
            events = [e for e in events if e.attended == (spec.attended is not None)]
        if spec.finished is not ANY:
            events = [e for e in events if e.finished(now) == (spec.finished is not None)]
        for e in events:
            e.event.slots.update(e.features(now))
            e.event.modified()
        absolute = [t for t in spec.tests if t[2] not in RELATIVE_VALUES]
        relative = [t for t in spec.tests if t[2] in RELATIVE_VALUES]
        matches = [e for e in events if all(compare(op, e.event.get(slot), v) for op, slot, v in absolute)]
        for op, slot, extreme in relative:
            values = [e.event.get(slot) for e in matches]
            if not all(is_number(v) for v in values):
                self.model.warn(f"cannot apply {slot} {extreme} because not every sound has a number there")
                continue
            if values:
                target = min(values) if extreme == "LOWEST" else max(values)
                matches = [e for e in matches if compare(op, e.event.get(slot), target)]
        return matches

    def _find_failed(self) -> None:
        self.loc_failure = True
        buffer = self.model.buffers["AURAL-LOCATION"]
        if buffer.chunk is None:
            buffer.failure = True

    def _stuff(self) -> None:
        held = self.model.buffers.chunk("AURAL-LOCATION")
        if held is None or (self.param(":OVERSTUFF-AURAL-LOCATION") and self._still_stuffed(held)):
            self._find_sound(DEFAULT_STUFF_SPEC, True)

    def _still_stuffed(self, held: Chunk) -> bool:
        """The buffer holds, as it was put there, the last event the module stuffed into it."""
        last = self.last_stuffed
        return (last is not None and not self.model.buffers["AURAL-LOCATION"].requested
                and held.get("ID") == last.event.name
                and {k: v for k, v in held.slots.items() if v is not None} == last.event.slots)

    def _schedule_unstuff(self, evt: SoundEvent) -> None:
        unstuff = self.param(":UNSTUFF-AURAL-LOCATION")
        if unstuff is None:
            return
        if self._unstuffing is not None:
            self._unstuffing.cancel()  # only the newest stuffed chunk can still be taken out
        if unstuff is True:
            delay = evt.offset_ms + seconds_to_ms(self.param(":SOUND-DECAY-TIME")) - self.now_ms
        else:
            delay = seconds_to_ms(unstuff)
        self._unstuffing = self.schedule_ms(max(delay, 0), self._unstuff, priority=MIN, output=None,
                                            maintenance=True)

    def _unstuff(self) -> None:
        self._unstuffing = None
        held = self.model.buffers.chunk("AURAL-LOCATION")
        if held is not None and self._still_stuffed(held):
            self.model.buffers.clear("AURAL-LOCATION")

    def _ended(self, evt: SoundEvent) -> None:
        held = self.model.buffers.chunk("AURAL-LOCATION")
        if held is None or held.get("ID") != evt.event.name:
            return
        evt.event.slots.update(evt.features(self.now_ms))
        evt.event.modified()
        self.model.trace.event(self.now_ms, self.name, f"AUDIO-EVENT-ENDED {evt.event.name}", "high")
        slots = (("OFFSET", evt.offset_ms), ("DURATION", evt.duration_ms / 1000))
        self.schedule_ms(0, self.model.buffers.modify, "AURAL-LOCATION", slots,
                         details="MOD-BUFFER-CHUNK AURAL-LOCATION", priority=MAX)

    def _attend(self, chunk: Chunk) -> None:
        if self.busy:
            self.model.warn(f"Auditory attention shift requested at {self.now} while one was already in progress.")
            return
        ident = chunk.get("ID")
        evt = next((e for e in self.current_audicon() if e.event.name == ident), None)
        self.error = False
        self.busy = True
        if evt is None:
            self.schedule_ms(self._varied(":DIGIT-RECODE-DELAY"), self._attend_failed,
                             details="attend-sound-failure", output="medium")
            return
        self.schedule_ms(self._vary_ms(evt.recode_ms), self._encoded, evt, details=f"AUDIO-ENCODING-COMPLETE {ident}",
                         output="high")

    def _attend_failed(self) -> None:
        self.error = True
        self.busy = False
        self.model.buffers["AURAL"].failure = True

    def _encoded(self, evt: SoundEvent) -> None:
        self.busy = False
        evt.attended = True
        evt.sound.slots.update({"CONTENT": evt.content, "KIND": evt.kind, "EVENT": evt.event.name})
        evt.sound.modified()
        self.set_buffer_chunk("AURAL", evt.sound)


register_module(Audio)
