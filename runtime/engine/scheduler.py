"""The discrete-event clock: ACT-R's meta-process, in whole milliseconds.

Events run in order of time, then priority (higher first; `MAX` before any number, `MIN`
after), then the order they were scheduled. That one rule gives ACT-R's order within a time
step: a production's buffer modifications (100) before its requests (50) before its clears
(10) before module actions (0), and conflict resolution (`MIN`) last.

An event scheduled "after change" waits until some other, non-maintenance event has run and
then runs at that time after everything else already due — how the procedural module waits
for the world to change when no production matched.
"""
from __future__ import annotations

import heapq
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, Protocol

from runtime.engine.errors import ModuleError

MAX = float("inf")
MIN = float("-inf")

# Why a run ended, worded as ACT-R words it in the trace.
NO_EVENTS = "Stopped because no events left to process"
TIME_LIMIT = "Stopped because time limit reached"
BREAK = "Stopped because a break event was encountered"


def seconds_to_ms(seconds: float) -> int:
    """ACT-R's seconds->ms: round half to even, as Lisp's `round` does."""
    return round(seconds * 1000)


@dataclass(eq=False, slots=True)
class Event:
    """One scheduled action. `details` is the trace text; `None` keeps the event out of it."""

    time_ms: int
    priority: float
    seq: int
    module: str
    details: str | None
    action: Callable[..., Any] | None
    args: tuple = ()
    output: str | None = "low"
    maintenance: bool = False
    cancelled: bool = False

    def cancel(self) -> None:
        self.cancelled = True


@dataclass(eq=False, slots=True)
class Waiting:
    module: str
    details: str | None
    action: Callable[..., Any] | None
    args: tuple
    output: str | None
    maintenance: bool
    cancelled: bool = False

    def cancel(self) -> None:
        self.cancelled = True


EventListener = Callable[[Event], None]


class ScheduleMs(Protocol):
    """A module's way onto the queue: run `action(*args)` `delay_ms` from now."""

    def __call__(self, delay_ms: int, action: Callable[..., Any] | None, *args: Any, details: str | None = None,
                 priority: float = 0, output: str | None = "low", maintenance: bool = False) -> Event: ...


@dataclass
class Scheduler:
    """The queue and the clock. `listener` sees every event just before its action runs."""

    listener: EventListener | None = None
    now_ms: int = 0
    _queue: list[tuple[int, float, int, Event]] = field(default_factory=list)
    _waiting: list[Waiting] = field(default_factory=list)
    _seq: int = 0
    _break: bool = False
    failed_event: Event | None = None  # the event whose action raised, after a failed run

    def reset(self) -> None:
        self.now_ms = 0
        self._queue.clear()
        self._waiting.clear()
        self._seq = 0
        self._break = False

    def schedule_at(self, time_ms: int, action: Callable[..., Any] | None, *args: Any, module: str,
                    details: str | None = None, priority: float = 0, output: str | None = "low",
                    maintenance: bool = False) -> Event:
        if time_ms < self.now_ms:
            raise ValueError(f"cannot schedule {details or action} at {time_ms} ms, before now ({self.now_ms} ms)")
        self._seq += 1
        event = Event(time_ms, priority, self._seq, module, details, action, args, output, maintenance)
        heapq.heappush(self._queue, (time_ms, -priority, self._seq, event))
        return event

    def schedule(self, delay_ms: int, action: Callable[..., Any] | None, *args: Any, module: str,
                 details: str | None = None, priority: float = 0, output: str | None = "low",
                 maintenance: bool = False) -> Event:
        # the hot path of every cycle: schedule_at without its check (callers pass delays ≥ 0)
        self._seq += 1
        event = Event(self.now_ms + delay_ms, priority, self._seq, module, details, action, args, output, maintenance)
        heapq.heappush(self._queue, (event.time_ms, -priority, self._seq, event))
        return event

    def for_module(self, module: str) -> ScheduleMs:
        """`schedule` for one module: its name in the trace's module column, a delay in the past
        refused. The push is written out here rather than delegated, because a module's events
        are most of a cycle's work and a second call per event would cost the engine ~10%."""
        queue, push = self._queue, heapq.heappush

        def schedule(delay_ms: int, action: Callable[..., Any] | None, *args: Any, details: str | None = None,
                     priority: float = 0, output: str | None = "low", maintenance: bool = False) -> Event:
            if delay_ms < 0:
                raise ModuleError(f"the {module} module scheduled {details or action} {-delay_ms} ms in the past")
            self._seq += 1
            event = Event(self.now_ms + delay_ms, priority, self._seq, module, details, action, args, output,
                          maintenance)
            push(queue, (event.time_ms, -priority, self._seq, event))
            return event
        return schedule

    def schedule_after_change(self, action: Callable[..., Any] | None, *args: Any, module: str,
                              details: str | None = None, output: str | None = "low",
                              maintenance: bool = False) -> Waiting:
        waiting = Waiting(module, details, action, args, output, maintenance)
        self._waiting.append(waiting)
        return waiting

    def request_break(self, details: str) -> None:
        """End the run now, after the events already due at this time (`!stop!`)."""
        self.schedule(0, self._set_break, module="------", details=f"BREAK-EVENT {details}", priority=MIN,
                      output="low", maintenance=True)

    def _set_break(self) -> None:
        self._break = True

    def run(self, limit_ms: int | None = None, stop: Callable[[int, int], str | None] | None = None) -> str:
        """Run events until none is left, the time limit passes or a break; return why it ended.
        `stop(events run so far, time of the next event)`, asked before each event, may end the
        run with the reason it returns (ACT-R's run-n-events and run-until-condition)."""
        queue = self._queue
        pop = heapq.heappop
        event = None
        count = 0
        self.failed_event = None
        try:
            while True:
                if not queue:
                    return NO_EVENTS
                entry = queue[0]
                event = entry[3]
                if event.cancelled:
                    pop(queue)
                    continue
                if limit_ms is not None and entry[0] > limit_ms:
                    self.now_ms = max(self.now_ms, limit_ms)
                    return TIME_LIMIT
                if stop is not None:
                    reason = stop(count, entry[0])
                    if reason is not None:
                        return reason
                    count += 1
                pop(queue)
                self.now_ms = entry[0]
                if self.listener is not None:
                    self.listener(event)
                if event.action is not None:
                    event.action(*event.args)
                if self._waiting and not event.maintenance:
                    self._release_waiting()
                if self._break:
                    self._break = False
                    return BREAK
        except Exception:
            # what was running when an action raised, for the fault report (runtime.engine.fault)
            self.failed_event = event
            raise

    def _release_waiting(self) -> None:
        waiting, self._waiting = self._waiting, []
        for w in waiting:
            if not w.cancelled:
                self.schedule(0, w.action, *w.args, module=w.module, details=w.details, priority=MIN,
                              output=w.output, maintenance=w.maintenance)
