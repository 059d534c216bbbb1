"""A session: one context, then command after command, in one world and one mind.

The body keeps its scene (objects stay where the last command put them) and the model its
memory. What the robot did changes what it believes, the ACT-R way: once it has moved an
object, its belief about it (the object's inner-where chunk) is modified, which counts as a
reference to it. A conflict the partner resolved, and a rule or a fact the partner taught, the model
keeps itself as chunks about this partner (runtime/models/inner-speech.lisp), which decay
with base-level learning; without inner speech the routines keep nothing. When the robot
says aloud that it does as the partner wanted last time and the partner contradicts it, the
partner's new answer replaces the old one: the old wish is modified in place (mod-chunk),
as a belief is once the robot has acted, so that it cannot outlive the contradiction.

The knowledge the designer gave the robot (its words, chains, rules, what stands where at
the start) is long practised: a session gives it, once, the base level of `PRACTICE_REFS`
references spread over `PRACTICE_S` seconds before the session, so that a session lasting
minutes does not forget its own vocabulary, while what one partner said once fades.
"""
from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any

from runtime.body.interface import ActionRecord, Body
from runtime.body.robot import RobotState
from runtime.engine.trace import TraceSink
from runtime.judge import Command, consent, taught_fact, taught_rule
from runtime.partner import Answerer, Heard, is_question, protocol_answers
from runtime.requests import Referents, tasks
from runtime.scene_from_domain import name
from runtime.trial import LineKind, Mind, TrialResult, TrialRunner, TrialSpec, body_table

# How long practised the designer's knowledge is at the start of a session (see above).
PRACTICE_REFS = 100
PRACTICE_S = 10000.0
# Model seconds between the end of one command and the partner's next one, when no pause is given.
TURN_GAP_S = 1.0
# Who the partner is when the session does not say: what the robot remembers is about them.
PARTNER = "partner"
# The production that fires when the partner contradicts a wish the robot recalled aloud.
CONTRADICTED = "REMEMBERED-WISH-CONTRADICTED"


def setting_objects(body: Body, setting: str) -> set[str]:
    """The objects that stand on the setting surface now (not handed over, not elsewhere)."""
    on = set()
    for obj in body.spec.objects:
        pose = body.object_pose(obj.name)
        if pose is None:
            continue
        surface = body.world.surface_under(pose[0][0], pose[0][1])
        if surface is not None and surface.name == setting:
            on.add(obj.name)
    return on


def questions(result: TrialResult) -> int:
    """How many questions the robot put to the partner during a command."""
    return sum(line.kind == LineKind.OVERT and is_question(line.text) for line in result.lines)


@dataclass
class Session:
    runner: TrialRunner
    context: str
    inner_speech: bool = True
    partner: str = PARTNER
    sinks: Iterable[TraceSink] = ()
    body: Body | None = None
    # the partner's answers to conflicts and the rules they taught so far, as the
    # experimenter records them (judge)
    consents: dict[Command, bool] = field(default_factory=dict)
    taught: dict[str, tuple[str, str]] = field(default_factory=dict)
    owned: dict[str, str] = field(default_factory=dict)  # what a pick of the partner's thing becomes
    results: list[TrialResult] = field(default_factory=list)
    referents: Referents = field(default_factory=Referents)  # what "it" and "there" stand for
    _mind: Mind | None = None
    _own_body: bool = False

    def __post_init__(self) -> None:
        context = self.runner.domain["contexts"][self.context]
        if self.body is None:
            self.body, self._own_body = self.runner.new_body(), True
        self.body.state = RobotState(name(context["state"]))
        self.runner.lay_out(self.body, body_table(context))
        self._mind = self.runner.mind(self.inner_speech, self.body, context, self.sinks)
        shown = self._mind.port.on_action

        def acted(record: ActionRecord) -> None:
            if shown is not None:
                shown(record)
            self._believe(record)
        self._mind.port.on_action = acted
        model = self._mind.model
        model.declarative.set_all_base_levels(PRACTICE_REFS, -PRACTICE_S)
        # A sound the robot did not attend to (its own last "Done!") must not hold the
        # aural-location buffer against the partner's next command: ACT-R's unstuffing.
        model.sgp(":UNSTUFF-AURAL-LOCATION", True)

    @property
    def mind(self) -> Mind:
        assert self._mind is not None
        return self._mind

    @property
    def setting(self) -> str:
        return name(self.runner.domain["scene"]["setting"])

    def close(self) -> None:
        if self._own_body and self.body is not None:
            self.body.close()

    def say(self, said: str | Heard, answer: Answerer, pause_s: float = 0.0,
            replies: tuple[str, ...] = ()) -> list[TrialResult]:
        """What the partner says next: each task it asks for (runtime.requests) a command in
        turn, the first `pause_s` model seconds after the last one ended."""
        heard = said if isinstance(said, Heard) else Heard(said)
        if heard.unclear:
            return [self.command(heard, answer, pause_s, replies)]
        asked = tasks(self.mind.middleware, heard.text, self.referents)
        return [self.command(task, answer, pause_s if i == 0 else 0.0, replies) for i, task in enumerate(asked)]

    def command(self, say: str | Heard, answer: Answerer, pause_s: float = 0.0,
                replies: tuple[str, ...] = ()) -> TrialResult:
        """One command of the verb-object-place shape, `pause_s` model seconds after the last
        one ended; `replies` are recorded with it (the protocol's answers)."""
        heard = say if isinstance(say, Heard) else Heard(say)
        model = self.mind.model
        start = model.time + (TURN_GAP_S + pause_s if self.results else 0.0)
        self._focus_new_task()
        assert self.body is not None
        table = setting_objects(self.body, self.setting)
        spec = TrialSpec(len(self.results) + 1, self.context, heard.text, replies, None, heard.unclear)
        result = self.runner.command(self.mind, spec, answer, table, start, self.consents, self.taught,
                                     self.owned)
        answers = tuple(line.text for line in result.lines if line.kind == LineKind.PARTNER)[1:]
        given = consent(self.mind.middleware, heard.text, answers) if questions(result) else None
        if given is not None:
            self.consents[given[0]] = given[1]
            if any(production == CONTRADICTED for _, production in result.firings):
                self._replace_wish(given[0], given[1])
        rule = taught_rule(self.runner.domain, self.mind.middleware, heard.text, answers)
        if rule is not None:
            self.taught[rule[0]] = rule[1]
        fact = taught_fact(self.runner.domain, self.mind.middleware, heard.text, answers)
        if fact is not None:
            obj, act = fact
            if act is None:
                self.owned.pop(obj, None)
            else:
                self.owned[obj] = act
        self.results.append(result)
        return result

    def _focus_new_task(self) -> None:
        """A new goal for the next command, as an experimenter's goal-focus between runs; the
        first command's too, so that every goal names the partner."""
        model = self.mind.model
        goal = model.chunks.create("TASK", {**model.type_defaults("TASK"), "STATE": "LISTEN", "MODE": "COMMAND",
                                            "PARTNER": self.partner.upper()}, "TASK")
        model.goal.focus(goal.name)

    def _replace_wish(self, task: Command, yes: bool) -> None:
        """The wishes this partner had about `task` now say what they answered this time."""
        about = {"WISH-OF": self.partner.upper(), "ACT": None, "OBJ": task.obj, "REL": task.relation,
                 "ANCHOR": task.anchor}
        memory = self.mind.model.declarative
        for chunk in list(memory.chunks):
            if chunk.type == "PARTNER-WISH" and all(
                    chunk.get(slot) == (value.upper() if isinstance(value, str) else value)
                    for slot, value in about.items()):
                memory.modify(chunk.name, {"ANSWER": "YES" if yes else "NO"})

    def _believe(self, action: ActionRecord) -> None:
        """What the robot did is what it now believes about where the object is: as soon as
        the motion is done, so that the next step of a plan knows it too."""
        if not action.executed or self.body is None:
            return
        on_setting = action.object in setting_objects(self.body, self.setting)
        self.mind.model.declarative.modify(f"WHERE-{action.object.upper()}", {
            "PLACE": self.setting.upper() if on_setting else None, "ON-SETTING": True if on_setting else None})


def run_session(runner: TrialRunner, session: dict[str, Any], inner_speech: bool = True) -> list[TrialResult]:
    """A protocol's (session ...): every command in turn, each question answered with the
    next of that command's :replies, each command :after its pause."""
    live = Session(runner, session["context"], inner_speech, (session["partner"] or PARTNER).lower())
    try:
        for command in session["commands"]:
            live.say(command["say"], protocol_answers(command["replies"]), command["after"], command["replies"])
        return live.results
    finally:
        live.close()
