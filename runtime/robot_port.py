"""The motor module's port to the body: `+motor>` requests become body actions.

`cmd check` asks whether an arm can do the action now (the body answers by IK and collision
checking) and `cmd execute` does it. Answers carry a status and a cause the model can match
on (battery, broken, hot, too-big, too-heavy, no-place, unreachable, unknown), and the body's own reason
as text; a check the arm passes also says whether the base must move for it (base move or stay). Model time for an action is the duration of its time-parameterised trajectory; a check takes a fixed
short time, since the planner's wall-clock time would make runs differ.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from runtime.body.interface import ActionRecord, ActionRequest, Body
from runtime.body.spec import Target

# Model seconds a feasibility check takes (the robot's planner answering a question).
CHECK_S = 0.2
# Which generic act a `+motor>` verb asks the body for.
BODY_VERBS = {"give": "hand-over", "pick": "pick-place", "place": "pick-place"}


@dataclass
class RobotPort:
    body: Body
    on_action: Callable[[ActionRecord], None] | None = None
    progress: Callable[[str, float], None] | None = None
    actions: list[ActionRecord] = field(default_factory=list)
    checks: list[dict[str, Any]] = field(default_factory=list)

    def execute(self, request: dict[str, Any]) -> dict[str, Any]:
        command = request.get("cmd")
        action, problem = self._action(request)
        if command == "check":
            return self._check(request, action, problem)
        if command == "execute":
            return self._execute(action, problem)
        return {"duration_s": 0.0, "executed": False, "status": "refused", "cause": "unknown",
                "reason": f"the body takes cmd check or execute, not {command!r}"}

    def _action(self, request: dict[str, Any]) -> tuple[ActionRequest | None, str | None]:
        verb = BODY_VERBS.get(request.get("verb", ""))
        obj = request.get("object")
        if verb is None:
            return None, f"the body cannot {request.get('verb')}"
        if obj is None or self.body.spec.object(obj) is None:
            return None, f"there is no {obj or 'object'} the body can take"
        target = None
        if verb == "pick-place" and request.get("relation") is not None and request.get("anchor") is not None:
            target = Target(request["relation"], request["anchor"])
        # Without a place the body still answers for the hand (too big, too heavy) first.
        return ActionRequest(verb, obj, request.get("arm"), target, float(request.get("t", 0.0))), None

    def _cause(self, action: ActionRequest | None, arm: str | None) -> str:
        state = self.body.state
        if action is None:
            return "unknown"
        hand = self.body.hand_refusal(action.object)
        if hand is not None:
            return hand[0]
        if not state.can_move:
            return "battery"
        if arm is not None and state.refusal(arm) is not None:
            return "broken"
        if self.body.target_of(action) is None:
            return "no-place"
        return "unreachable"

    def _check(self, request, action: ActionRequest | None, problem: str | None) -> dict[str, Any]:
        arm = request.get("arm")
        reason, moves = problem, False
        if action is not None:
            reason, moves = self.body.arm_check(action, arm)
        if reason is None:
            status, cause = ("risky", "hot") if self.body.state.hot(arm) else ("ok", None)
            answer = {"status": status, "cause": cause, "reason": self.body.state.risk(arm), "executed": True,
                      "base": "move" if moves else "stay"}
        else:
            answer = {"status": "refused", "cause": self._cause(action, arm), "reason": reason, "executed": False}
        self.checks.append({"t": request.get("t"), "arm": arm, **answer})
        return {"duration_s": CHECK_S, "arm": arm, **answer}

    def _execute(self, action: ActionRequest | None, problem: str | None) -> dict[str, Any]:
        if action is None:
            return {"duration_s": 0.0, "executed": False, "status": "failed", "cause": "unknown", "reason": problem}
        record = self.body.execute(action, self.progress)
        self.actions.append(record)
        if self.on_action is not None:
            self.on_action(record)
        status = "done" if record.executed else "failed"
        cause = None if record.executed else self._cause(action, action.arm)
        return {"duration_s": record.duration_s, "executed": record.executed, "status": status, "cause": cause,
                "reason": record.reason, "arm": record.arm}
