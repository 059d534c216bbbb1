"""The state machine ACT-R's motor-style modules share (Lisp's general-pm): preparation,
initiation and execution of movements, the features a movement re-uses from the last one
prepared, the queue of prepared movements, jamming, clear, prepare and execute.

A movement prepares its features (50 ms each by default); then it waits until execution is
free, and its initiation (50 ms) and execution follow, with the events the movement itself
schedules (a key's stroke, a hand's arrival). `?buffer> state busy` while any of the three
is busy. Times are single floats in seconds, as Lisp ACT-R computes them, then whole ms.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, ClassVar

from runtime.engine.actr_random import single
from runtime.engine.lisp import lisp_princ
from runtime.engine.module import Module, ModuleError
from runtime.engine.scheduler import seconds_to_ms

FREE, BUSY = "FREE", "BUSY"


@dataclass(eq=False)
class Movement:
    """One movement of a style. Subclasses give its features (`feature_slots`, in order), how
    many differ from another of the style, its times and its output events."""

    style: ClassVar[str] = ""
    feature_slots: ClassVar[tuple[str, ...]] = ()
    requested_s: float = 0.0  # ACT-R names a movement in the trace by the time it was requested
    exec_immediately: bool = True
    updated_pos: Any = None  # where the movement leaves the hand, once prepared
    exec_s: float = 0.0
    finish_s: float = 0.0
    features: dict[str, Any] = field(default_factory=dict)

    @property
    def label(self) -> str:
        return lisp_princ(self.requested_s)

    def feature(self, name: str) -> Any:
        return self.features.get(name)

    def num_to_prepare(self) -> int:
        return 1 + sum(1 for slot in self.feature_slots if self.features.get(slot) not in (None, "DUMMY"))

    def num_possible(self) -> int:
        return 1 + len(self.feature_slots)

    def differences(self, last: Movement) -> int:
        """Features to prepare when `last` (of the same style) was the last one prepared."""
        raise NotImplementedError

    def prepare_features(self, module: PmModule) -> None:
        """Work out where the movement leaves things (`updated_pos`), at preparation."""

    def exec_time(self, module: PmModule) -> float:
        raise NotImplementedError

    def finish_time(self, module: PmModule) -> float:
        return single(module.burst_s() + self.exec_s)

    def output_events(self, module: PmModule) -> None:
        raise NotImplementedError


class PmModule(Module):
    """A module with ACT-R's preparation / processor / execution states."""

    # the name in ACT-R's jam warning (Module :MOTOR jammed ...)
    lisp_name: ClassVar[str] = ""
    # the sgp parameters of its times ("": ACT-R's fixed 50 ms)
    feature_prep_param: ClassVar[str] = ""
    initiation_param: ClassVar[str] = ""
    burst_param: ClassVar[str] = ""

    def __init__(self) -> None:
        super().__init__()
        self._reset_pm()

    def _reset_pm(self) -> None:
        self.preparation = self.processor = self.execution = FREE
        self.last_command: Any = "NONE"
        self.last_prep: Movement | None = None
        self.queue: list[Movement] = []
        self.init_stamp_ms = -100

    def reset(self) -> None:
        super().reset()
        self._reset_pm()

    # ------------------------------------------------------------------ parameters in seconds

    def _seconds(self, param: str) -> float:
        # a module without the parameter has ACT-R's pm-module time, 50 ms
        return single(self.param(param) if param else 0.05)

    def feature_prep_s(self) -> float:
        return self._seconds(self.feature_prep_param)

    def initiation_s(self) -> float:
        return self._seconds(self.initiation_param)

    def burst_s(self) -> float:
        return self._seconds(self.burst_param)

    def randomize(self, seconds: float) -> float:
        return self.rng.randomize_s(single(seconds), self.param(":RANDOMIZE-TIME"))

    def schedule_s(self, seconds: float, action: Any, *args: Any, details: str | None = None,
                   output: str | None = "high", priority: float = 0) -> None:
        """Schedule `seconds` (a single float) from now, in whole ms as Lisp's seconds->ms; the
        movements' own events show at :trace-detail high only, as in Lisp ACT-R."""
        self.schedule_ms(round(single(seconds * 1000)), action, *args, details=details, output=output,
                         priority=priority)

    # ------------------------------------------------------------------ states and queries

    def change(self, preparation: str | None = None, processor: str | None = None,
               execution: str | None = None, last: Any = None) -> None:
        self.preparation = preparation or self.preparation
        self.processor = processor or self.processor
        self.execution = execution or self.execution
        if last is not None:
            self.last_command = last
        self.busy = BUSY in (self.preparation, self.processor, self.execution)

    def query(self, buffer: str, query: str, value: Any) -> bool:
        if query == "LAST-COMMAND":
            return self.last_command == value
        if query == "STATE" and value == "ERROR":
            return False  # motor-style requests never fail
        states = {"STATE": BUSY if self.busy else FREE, "MODALITY": BUSY if self.busy else FREE,
                  "PREPARATION": self.preparation, "PROCESSOR": self.processor, "EXECUTION": self.execution}
        if query in states and value in (FREE, BUSY):
            return states[query] == value
        raise ModuleError(f"?{buffer.lower()}> {query.lower()} {lisp_princ(value)}: not a query of the "
                          f"{buffer.lower()} buffer")

    def status(self, buffer: str) -> list[tuple[str, Any]]:
        states = (("preparation", self.preparation), ("processor", self.processor), ("execution", self.execution))
        return [(f"{name} {value}", state == value.upper()) for name, state in states for value in ("free", "busy")] \
            + [("last-command", self.last_command)]

    def jammed(self) -> bool:
        """A movement asked for while features are being prepared is lost (ACT-R's jam)."""
        if self.preparation == BUSY:
            self.model.warn(f"Module :{self.lisp_name} jammed at time {lisp_princ(self.now)}")
            return True
        return False

    # ------------------------------------------------------------------ movements

    def prepare_movement(self, movement: Movement) -> None:
        self.change(preparation=BUSY, processor=BUSY)
        movement.prepare_features(self)
        last = self.last_prep
        features = movement.num_to_prepare() if last is None or last.style != movement.style \
            else movement.differences(last)
        prep_s = self.randomize(single(self.feature_prep_s() * features))
        self.last_prep = movement
        self.schedule_s(prep_s, self._prepared, details=f"PREPARATION-COMPLETE {movement.label}", output="high")

    def update_prepared(self) -> None:
        """A prepared movement is queued: where it leaves the hand is where the next starts."""

    def _prepared(self) -> None:
        self.change(preparation=FREE)
        last = self.last_prep
        if last is not None:
            if last.exec_immediately:
                self.queue.append(last)
                if last.updated_pos is not None:
                    self.update_prepared()
            elif self.init_stamp_ms < 0 or self.now_ms >= self.init_stamp_ms + seconds_to_ms(self.initiation_s()):
                self.change(processor=FREE)
        self._maybe_execute()

    def _maybe_execute(self) -> None:
        if self.queue and self.execution == FREE:
            self._perform(self.queue.pop(0))

    def _perform(self, movement: Movement) -> None:
        self.schedule_s(self.initiation_s(), self.change, None, FREE,
                        details=f"INITIATION-COMPLETE {movement.label}", output="high")
        self.change(processor=BUSY, execution=BUSY)
        self.init_stamp_ms = self.now_ms
        movement.exec_s = movement.exec_time(self)
        movement.finish_s = movement.finish_time(self)
        movement.output_events(self)
        self.schedule_s(movement.finish_s, self._finished, details=f"FINISH-MOVEMENT {movement.label}",
                        output="high")

    def _finished(self) -> None:
        self.change(execution=FREE)
        self._maybe_execute()

    def clear(self) -> None:
        """ACT-R's clear: the last movement forgotten, the queue emptied, after one feature's time."""
        self.change(preparation=BUSY)
        self.schedule_s(self.feature_prep_s(), self.change, FREE, FREE, None, "NONE",
                        details="CHANGE-STATE LAST NONE PREP FREE PROC FREE")
        self.last_prep = None
        self.queue = []
        self.init_stamp_ms = -100

    def execute(self) -> None:
        """ACT-R's execute: the movement prepared last, again."""
        last = self.last_prep
        if last is None:
            self.model.warn(f"{self.lisp_name.capitalize()} Module has no movement to EXECUTE.")
        elif self.preparation == BUSY:
            self.model.warn(f"{self.lisp_name.capitalize()} Module cannot EXECUTE features being prepared.")
        else:
            self.queue.append(last)
            if last.updated_pos is not None:
                self.update_prepared()
            self._maybe_execute()
