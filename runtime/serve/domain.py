"""A domain over the dispatcher protocol: a client's script has the robot run trials in the body and
watches what it says and does, the way ACT-R clients watch output-speech.

    run-trial SAY [CONTEXT [REPLIES [INNER-SPEECH]]]   the partner says SAY; the trial's record
                                                       (as `innerspeech run DIR --json` writes it)
    robot-speech   called for each line of the trial: time, speaker, kind, text
    robot-action   called for each action the body carries out or refuses: the action's record

CONTEXT defaults to the domain's first; REPLIES (a list of strings) are the partner's answers
when the robot asks; INNER-SPEECH false runs the block without inner speech.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from runtime.serve.dispatcher import CommandError, Dispatcher
from runtime.trial import Line, TrialRunner, TrialSpec


@dataclass
class DomainSession:
    dispatcher: Dispatcher
    tables: dict[str, Any]
    runner: TrialRunner
    _trials: int = 0

    @property
    def model_name(self) -> str | None:
        return self.tables.get("MODEL_NAME")

    def run_trial(self, say: Any, context: Any = None, replies: Any = None, inner_speech: Any = True) -> list[Any]:
        domain = self.tables["DOMAIN"]
        contexts = sorted(domain["contexts"])
        if not isinstance(say, str) or not say.strip():
            raise CommandError(f"run-trial: what the partner says is a string of words, not {say!r}")
        if context in (None, False):
            if not contexts:
                raise CommandError("run-trial: the domain defines no context")
            context = contexts[0]
        if not isinstance(context, str) or context.upper() not in contexts:
            raise CommandError(f"run-trial: the context must be one of {', '.join(contexts)}, not {context!r}")
        answers = [] if replies in (None, False) else replies
        if not (isinstance(answers, list) and all(isinstance(r, str) for r in answers)):
            raise CommandError(f"run-trial: the replies are a list of strings, not {replies!r}")
        self._trials += 1
        spec = TrialSpec(self._trials, context.upper(), say, tuple(answers), None)
        self.runner.live = self._line
        self.runner.live_action = self._action
        result = self.runner.run(spec, inner_speech=inner_speech is not False and inner_speech is not None)
        return [result.to_json()]

    def _line(self, line: Line) -> None:
        self.dispatcher.evaluate("robot-speech", self.model_name, [round(line.t, 3), line.speaker, line.kind, line.text])

    def _action(self, action: dict[str, Any]) -> None:
        self.dispatcher.evaluate("robot-action", self.model_name, [action])


def define_domain(dispatcher: Dispatcher, tables: dict[str, Any], mode: str, seed: int) -> DomainSession:
    from runtime.scene_from_domain import scene_spec

    runner = TrialRunner(tables, scene_spec(tables["DOMAIN"]), mode=mode, seed=seed)
    session = DomainSession(dispatcher, tables, runner)
    dispatcher.define("run-trial", session.run_trial, "Run one trial of the domain in the body. "
                                                      "Params: say {context {replies {inner-speech}}}")
    dispatcher.define("robot-speech", None, "What the robot and its partner say in a trial, for monitoring. "
                                            "Params: time speaker kind text")
    dispatcher.define("robot-action", None, "What the robot's body does in a trial, for monitoring. Params: action")
    return session
