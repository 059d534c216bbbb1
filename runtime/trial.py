"""One trial of a domain's protocol: the context set up in the body and in declarative
memory, the partner's command spoken, the model run, the outcome judged and measured.

Measures, as the paper defines them, in model time: t_e from the partner's first word to
the first motion routine (or, when none runs, to the robot's last step); t_d summed over the
conflicts, each from a conflict-tagged production firing to the next decision-tagged one;
transparency TRUE when, for every decision, the robot said something after the previous
decision and before this one took effect (the next motion routine, or the end of the trial).
"""
from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from enum import StrEnum
from typing import Any

from runtime.body.camera import HeadCamera
from runtime.body.interface import Body, LayoutError
from runtime.body.robot import RobotState
from runtime.body.spec import SceneSpec, Target
from runtime.engine.audio import Audio
from runtime.engine.devices import Devices
from runtime.engine.fault import fault_of
from runtime.engine.model import Model
from runtime.engine.motor import Motor
from runtime.engine.speech import Speech, Utterance, Voice
from runtime.engine.trace import TraceSink
from runtime.engine.vision import Vision
from runtime.judge import Command, Verdict, judge
from runtime.middleware import Middleware
from runtime.partner import Answerer, Heard, Partner, protocol_answers
from runtime.robot_port import RobotPort
from runtime.scene_from_domain import DomainError, layout_message, name
from runtime.vision_source import RobotEyes

# A trial that has not ended by then is stopped (model seconds).
TIME_LIMIT_S = 600.0


@dataclass(frozen=True)
class TrialSpec:
    id: int
    context: str
    say: str
    replies: tuple[str, ...]
    conflict: str | None  # the protocol's label: reports only, never the robot
    unclear: bool = False  # the recogniser was not sure it heard `say` right

    @classmethod
    def from_domain(cls, trial: dict[str, Any]) -> "TrialSpec":
        return cls(trial["id"], trial["context"], trial["say"], tuple(trial["replies"]), trial["conflict"])


class Speaker(StrEnum):
    ROBOT = "robot"
    PARTNER = "partner"


class LineKind(StrEnum):
    """What a line of the dialogue is: the robot's inner or overt speech, the partner's, a log."""

    INNER = "inner"
    OVERT = "overt"
    PARTNER = "partner"
    LOG = "log"


# what the robot says, to itself or aloud: what transparency and the timelines count
ROBOT_SPEECH = frozenset({LineKind.INNER, LineKind.OVERT})


@dataclass
class Line:
    t: float
    speaker: Speaker
    kind: LineKind
    text: str
    duration_s: float = 0.0  # how long saying it takes (for timelines; not in the JSON)

    def to_json(self) -> dict[str, Any]:
        return {"t": round(self.t, 3), "speaker": self.speaker, "kind": self.kind, "text": self.text}


@dataclass
class TrialResult:
    spec: TrialSpec
    inner_speech: bool
    verdict: Verdict
    conflicts_ms: list[int]
    te_ms: int
    transparent: bool
    lines: list[Line]
    actions: list[dict[str, Any]]
    firings: list[tuple[int, str]]
    end_s: float
    # Set when the trial failed inside the engine or the body: what was running, where, when.
    error: str | None = None
    stop: str = ""  # why the model stopped (the trace's closing reason; "" when it failed)

    @property
    def success(self) -> bool:
        return self.verdict.success and self.error is None

    @property
    def interrupted(self) -> bool:
        return self.error is not None

    @property
    def td_ms(self) -> int:
        return sum(self.conflicts_ms)

    def to_json(self) -> dict[str, Any]:
        return {"id": self.spec.id, "context": self.spec.context, "say": self.spec.say,
                "conflict": (self.spec.conflict or "none").lower(), "success": self.success,
                "td_ms": self.td_ms, "te_ms": self.te_ms, "transparent": self.transparent,
                "utterances": [line.to_json() for line in self.lines],
                "actions": self.actions, "task": self.verdict.task, "judgement": self.verdict.reason,
                **({"interrupted": True, "error": self.error} if self.error is not None else {})}

    def to_record(self) -> dict[str, Any]:
        """Everything the result holds, as JSON (an experiment's journal); `from_record` reads it."""
        return {"spec": {"id": self.spec.id, "context": self.spec.context, "say": self.spec.say,
                         "replies": list(self.spec.replies), "conflict": self.spec.conflict},
                "inner_speech": self.inner_speech,
                "verdict": {"success": self.verdict.success, "task": self.verdict.task, "reason": self.verdict.reason},
                "conflicts_ms": self.conflicts_ms, "te_ms": self.te_ms, "transparent": self.transparent,
                "lines": [[line.t, line.speaker, line.kind, line.text, line.duration_s] for line in self.lines],
                "actions": self.actions, "firings": [list(f) for f in self.firings], "end_s": self.end_s,
                "error": self.error, "stop": self.stop}

    @classmethod
    def from_record(cls, record: dict[str, Any]) -> "TrialResult":
        spec = record["spec"]
        return cls(TrialSpec(spec["id"], spec["context"], spec["say"], tuple(spec["replies"]), spec["conflict"]),
                   record["inner_speech"], Verdict(**record["verdict"]), list(record["conflicts_ms"]),
                   record["te_ms"], record["transparent"], [Line(*line) for line in record["lines"]],
                   record["actions"], [tuple(f) for f in record["firings"]], record["end_s"],
                   record["error"], record["stop"])

    @classmethod
    def failed(cls, spec: TrialSpec, inner_speech: bool, error: str) -> "TrialResult":
        """A trial that ended before anything could be measured (its body or model failed)."""
        return cls(spec, inner_speech, Verdict(False, spec.say, f"the trial was interrupted: {error}"), [], 0, False,
                   [], [], [], 0.0, error)


class _Firings:
    """A trace sink that keeps what the measures need: production firings and model output."""

    def __init__(self, on_output: Callable[[float, str], None]) -> None:
        self.firings: list[tuple[int, str]] = []
        self.on_output = on_output

    def event(self, time_ms: int, module: str, details: str) -> None:
        if details.startswith("PRODUCTION-FIRED "):
            self.firings.append((time_ms, details.split(" ", 1)[1]))

    def output(self, time_ms: int, text: str) -> None:
        self.on_output(time_ms / 1000, text.strip())


def block_tables(tables: dict[str, Any], inner_speech: bool) -> dict[str, Any]:
    """The tables of one block: without inner speech, the inner-speech productions are gone."""
    if inner_speech:
        return tables
    off = set(tables["DOMAIN"]["tags"]["INNER-SPEECH"])
    productions = tuple(p for p in tables["PRODUCTIONS"] if p["name"] not in off)
    kept = {p["name"] for p in productions}
    commands = tuple(
        (cmd, tuple((prod, params) for prod, params in args if prod in kept), loc) if cmd == "spp" else (cmd, args, loc)
        for cmd, args, loc in tables["COMMANDS"])
    return {**tables, "PRODUCTIONS": productions, "COMMANDS": commands}


def context_facts(domain: dict[str, Any], context: dict[str, Any]) -> tuple[dict, ...]:
    """inner-where chunks: each object on the setting surface if the context has it there,
    else where it starts; ON-SETTING says which, so that a model need not know the places' names."""
    setting = domain["scene"]["setting"]
    facts = []
    for obj, info in domain["objects"].items():
        on_setting = obj in context["table"]
        place = setting if on_setting else info["on"]
        facts.append({"name": f"WHERE-{obj}", "type": "INNER-WHERE",
                      "slots": (("OBJ", obj), ("PLACE", place), ("ON-SETTING", True if on_setting else None)),
                      "loc": context["loc"]})
    return tuple(facts)


def body_table(context: dict[str, Any]) -> set[str]:
    """What stands on the setting surface in the body's scene: the context's table, with what
    the partner moved onto it or off it before the trial (the robot's memory keeps the table)."""
    table = {name(o) for o in context["table"]}
    for obj, _ in context.get("moved", ()):
        table ^= {name(obj)}  # the compiler lets an object move only onto the setting or off it
    return table


def looks(domain: dict[str, Any]) -> bool:
    """The domain asks the robot to look: its scene says :vision t."""
    return (domain.get("scene") or {}).get("vision") is True


@dataclass
class TrialRunner:
    """Runs trials of one compiled domain. Each trial gets a fresh body (a new PyBullet world,
    50 ms), so a trial's physics never depends on the trials before it."""

    tables: dict[str, Any]
    scene: SceneSpec
    mode: str = "kinematic"
    seed: int = 0
    sgp: tuple[tuple[str, Any], ...] = ()
    live: Callable[[Line], None] | None = None
    live_action: Callable[[dict[str, Any]], None] | None = None
    live_progress: Callable[[str, float], None] | None = None
    # Seconds a real voice takes to say (text, SPEAK|SUBVOCALIZE), to time speech by; None
    # keeps ACT-R's syllable rate.
    measure_speech: Callable[[str, str], float] | None = None
    _blocks: dict[bool, dict[str, Any]] = field(default_factory=dict)
    _poses: dict[str, Target] = field(default_factory=dict)

    @property
    def domain(self) -> dict[str, Any]:
        return self.tables["DOMAIN"]

    def new_body(self) -> Body:
        return Body(self.scene, mode=self.mode, seed=self.seed)

    def _setting(self) -> dict[str, Target]:
        """Where each object stands in the complete setting. A context that leaves an anchor
        in its start place still has the other objects here, not relative to where it waits."""
        if not self._poses:
            body = self.new_body()
            layout = list(self.scene.layout)
            try:
                self._reset(body, layout)
                self._poses = {obj: Target(pose=body.object_pose(obj)[0]) for obj in layout}
            finally:
                body.close()
        return self._poses

    def lay_out(self, body: Body, table: set[str]) -> None:
        """The objects of `table` where the complete setting has them, the rest at their start."""
        self._reset(body, {obj: self._setting()[obj] for obj in sorted(table)})

    def _reset(self, body: Body, table) -> None:
        """Lay the table out; a layout the body cannot make is the domain's error, at its DSL line."""
        try:
            body.reset(table)
        except LayoutError as error:
            raise DomainError(layout_message(self.domain, error)) from error

    def run(self, spec: TrialSpec, inner_speech: bool = True, sinks: Iterable[TraceSink] = (),
            answer: Answerer | None = None, body: Body | None = None, state: str | None = None) -> TrialResult:
        """One trial; `answer` replaces the protocol's replies (a person at the keyboard);
        `body` is a fresh body the caller keeps (to film it, say) instead of one made here;
        `state` is the robot's state as a real robot reports it, instead of the context's."""
        context = self.domain["contexts"][spec.context]
        table = body_table(context)
        own = body is None
        if body is None:
            body = self.new_body()
        body.state = RobotState(state or name(context["state"]))
        try:
            self.lay_out(body, table)
            return self._run(spec, inner_speech, sinks, answer, body, context, table)
        finally:
            if own:
                body.close()

    def _run(self, spec: TrialSpec, inner_speech: bool, sinks: Iterable[TraceSink], answer: Answerer | None,
             body: Body, context: dict[str, Any], table: set[str]) -> TrialResult:
        return self.command(self.mind(inner_speech, body, context, sinks), spec, answer, table)

    def mind(self, inner_speech: bool, body: Body, context: dict[str, Any],
             sinks: Iterable[TraceSink] = ()) -> "Mind":
        """The model of a trial (or of a session's commands), knowing the context, with its
        modules, its port to `body` and the trace the measures read."""
        base = self._blocks.setdefault(inner_speech, block_tables(self.tables, inner_speech))
        tables = {**base, "COMMANDS": base["COMMANDS"] + (("add-dm", context_facts(self.domain, context),
                                                           context["loc"]),)}
        mind = Mind(inner_speech, live=self.live)
        mind.firings = _Firings(lambda t, text: mind.emit(Line(t, Speaker.ROBOT, LineKind.LOG, text)))
        live_action = self.live_action
        mind.port = RobotPort(body, on_action=None if live_action is None else
                              lambda record: live_action(record.to_json()), progress=self.live_progress)
        mind.speech, mind.audio = Speech(), Audio()
        mind.speech.measure = self.measure_speech
        eyes = looks(self.domain)
        mind.model = Model(tables, modules=[mind.speech, mind.audio, Motor(mind.port),
                                            *((Devices(), Vision()) if eyes else ())], seed=self.seed,
                           sinks=[mind.firings, *sinks], sgp=self.sgp)
        if eyes:
            x, y = self.domain["scene"]["anchor-at"]
            mind.eyes = RobotEyes.install(mind.model, HeadCamera.of(body), self.scene, (x, y))
        mind.middleware = Middleware.for_domain(self.domain, lambda w: mind.speech.articulation_ms(w) / 1000)
        mind.speech.add_listener(mind.heard)
        return mind

    def command(self, mind: "Mind", spec: TrialSpec, answer: Answerer | None, table: set[str],
                start_s: float = 0.0, earlier: Mapping[Command, bool] | None = None,
                taught: Mapping[str, tuple[str, str]] | None = None,
                owned: Mapping[str, str] | None = None) -> TrialResult:
        """The partner says `spec`'s command at `start_s` (model time), the model runs until it
        has nothing left to do, and the outcome is judged and measured from `start_s` on.
        `table` is what stands on the setting surface as the command is given; `earlier`,
        `taught` and `owned`, what the partner answered and taught before this command (judge)."""
        mind.lines = []
        firsts = len(mind.firings.firings), len(mind.port.actions)
        partner = Partner(Heard(spec.say, spec.unclear), answer or protocol_answers(spec.replies), mind.middleware,
                          on_say=lambda said: mind.emit(Line(said.t, Speaker.PARTNER, LineKind.PARTNER, said.text,
                                                             said.duration_s)))
        mind.partner = partner
        partner.start(mind.audio, start_s)
        if mind.eyes is not None:
            mind.eyes.look()  # what the robot sees as the partner speaks
        error, stop = None, ""
        try:
            stop = mind.model.run(start_s - mind.model.time + TIME_LIMIT_S)
        except Exception as exc:  # a fault mid-run ends this trial, recorded as interrupted
            fault = fault_of(exc)
            error = fault.message if fault is not None else f"{type(exc).__name__}: {exc}"
        lines = sorted(mind.lines, key=lambda line: (line.t, line.speaker != Speaker.PARTNER))
        firings = mind.firings.firings[firsts[0]:]
        actions = mind.port.actions[firsts[1]:]
        body = mind.port.body
        try:
            verdict = judge(self.domain, mind.middleware, table, spec.say, partner.answers_given(),
                            partner.questions > 0, body, {a.object for a in actions if a.executed}, earlier, taught,
                            owned)
        except Exception as exc:  # a body left in a state the judge cannot read
            error = error or f"judging the final state failed: {type(exc).__name__}: {exc}"
            verdict = Verdict(False, spec.say, "")
        if error is not None:
            verdict = Verdict(False, verdict.task, f"the trial was interrupted: {error}")
        end_s = firings[-1][0] / 1000 if firings else start_s
        motion_s = [a.t for a in actions]
        tags = self.domain["tags"]
        return TrialResult(
            spec, mind.inner_speech, verdict,
            conflicts_ms=_conflicts(firings, set(tags["CONFLICT"]), set(tags["DECISION"])),
            te_ms=round(1000 * ((motion_s[0] if motion_s else end_s) - start_s)),
            transparent=_transparent(firings, set(tags["DECISION"]), lines, motion_s, end_s, start_s),
            lines=lines, actions=[a.to_json() for a in actions], firings=firings, end_s=end_s,
            error=error, stop=stop)


@dataclass
class Mind:
    """One model with its modules and its port to the body, kept across a session's
    commands; `lines` and `partner` are those of the command running now."""

    inner_speech: bool
    live: Callable[[Line], None] | None = None
    model: Model = field(init=False)
    speech: Speech = field(init=False)
    audio: Audio = field(init=False)
    port: RobotPort = field(init=False)
    firings: "_Firings" = field(init=False)
    middleware: Middleware = field(init=False)
    lines: list[Line] = field(default_factory=list)
    partner: Partner | None = None
    # the head camera as the model's vision device, in a domain that looks
    eyes: RobotEyes | None = None

    def emit(self, line: Line) -> None:
        self.lines.append(line)
        if self.live is not None:
            self.live(line)

    def heard(self, utterance: Utterance) -> None:
        """What the robot says is a line of the dialogue; said aloud, the partner hears it."""
        self.emit(Line(utterance.start_s, Speaker.ROBOT, LineKind(utterance.kind), utterance.text,
                       utterance.duration_s))
        if utterance.kind == Voice.OVERT and self.partner is not None:
            self.partner.hear(self.audio, utterance.text, utterance.start_s, utterance.duration_s)


def _conflicts(firings: list[tuple[int, str]], conflict: set[str], decision: set[str]) -> list[int]:
    """The duration of each conflict (ms): from a conflict rule to the next decision."""
    durations, started = [], None
    for t, production in firings:
        if started is None and production in conflict:
            started = t
        if started is not None and production in decision:
            durations.append(t - started)
            started = None
    if started is not None:
        durations.append(firings[-1][0] - started)
    return durations


def _transparent(firings, decision: set[str], lines: list[Line], motion_s: list[float], end_s: float,
                 start_s: float = 0.0) -> bool:
    """Every decision has something the robot said after the previous decision and before
    this one took effect: a refusal is said before the refusing rule fires, a choice of arm
    as it is made."""
    said = [line.t for line in lines if line.kind in ROBOT_SPEECH]
    previous = start_s
    for t_ms, production in firings:
        if production not in decision:
            continue
        t = t_ms / 1000
        effect = next((m for m in motion_s if m >= t), end_s)
        if not any(previous < s <= effect for s in said):
            return False
        previous = t
    return True
