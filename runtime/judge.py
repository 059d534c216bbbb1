"""Whether a trial succeeded, judged as the experimenter judges it: from what the partner
asked and answered, the domain's placement rules, and the final physical state.

The judge never sees the robot's reasoning nor the protocol's conflict label. A request that
breaks a placement rule counts as done right only when the partner was asked and either
agreed (then the object must stand where the partner said) or declined (then where the rule
says); a request the table makes impossible (the object is already there, the anchor is
missing) counts only if the partner's new request, asked for by the robot, was fulfilled.
A rule's place is where the layout puts it, whether or not its anchor is on the table yet.
An action the domain's evaluations weigh as riskier than it is worth is done right by not
doing it — unless the evaluation is negotiable and the partner, asked, agreed.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace
from collections.abc import Mapping
from typing import Any

from runtime.body.kinematics import ARMS
from runtime.body.relations import near_gap, reference, resolve
from runtime.body.robot import RobotState
from runtime.body.spec import Target
from runtime.middleware import Middleware
from runtime.scene_from_domain import placement_rules

# The act of a verb that states a placement rule rather than asks for an action.
TEACH = "teach"
# The act of a verb that asks for the whole setting: every object where its rule has it.
ARRANGE = "arrange"
# How far an object may stand from where it should be (metres, in the table plane).
TOLERANCE_M = 0.025


@dataclass(frozen=True)
class Command:
    act: str | None
    obj: str | None
    relation: str | None
    anchor: str | None
    answer: str | None
    owner: str | None = None  # the sense of an owner word ("mine"): a fact taught, not a rule

    def describe(self) -> str:
        parts = [self.act or "?", self.obj or "?"]
        if self.owner:
            parts.append(f"of {self.owner}")
        if self.relation:
            parts += [self.relation, self.anchor or "?"]
        return " ".join(parts)


def parse_command(middleware: Middleware, text: str) -> Command:
    """The partner's meaning: the last verb's act, the first noun, the position, the second noun."""
    act = obj = relation = anchor = answer = owner = None
    for word in middleware.content(text):
        entry = middleware.vocabulary.get(word.text.upper())
        if entry is None:
            continue
        pos = entry["pos"]
        if pos == "VERB":
            act = (entry["act"] or entry["sense"]).lower()
        elif pos == "NOUN":
            if obj is None:
                obj = entry["sense"].lower()
            else:
                anchor = entry["sense"].lower()
        elif pos == "POSITION":
            relation = entry["sense"].lower()
        elif pos == "ANSWER":
            answer = entry["sense"].lower()
        elif pos == "OWNER":
            owner = entry["sense"].lower()
    return Command(act, obj, relation, anchor, answer, owner)


@dataclass(frozen=True)
class Verdict:
    success: bool
    task: str
    reason: str


def judge(domain: dict[str, Any], middleware: Middleware, table: set[str], command: str,
          answers: tuple[str, ...], asked: bool, body, acted_on: set[str],
          earlier: Mapping[Command, bool] | None = None,
          taught: Mapping[str, tuple[str, str]] | None = None,
          owned: Mapping[str, str] | None = None) -> Verdict:
    """`acted_on`: the objects of the actions the body executed. In a session, `earlier` is
    what the partner answered (yes: True) when asked about a task before (`consent`), which
    stands for this task when the robot did not ask again, `taught` the placement rules
    the partner taught (`taught_rule`), which stand before the domain's own, and `owned` the
    act a pick of a thing becomes because the partner said whose it is (`taught_fact`)."""
    rules = {**placement_rules(domain), **(taught or {})}
    task = final_request(middleware, command, answers)
    instead = (owned or {}).get(task.obj or "") if task.act == "pick" else None
    if instead is not None:
        task = replace(task, act=instead)
    said_yes = any(parse_command(middleware, a).answer == "yes" for a in answers)
    before = _answered_before(domain, task, earlier or {}) if not asked else None
    if before is not None:
        asked, said_yes = True, before
    if task.act == TEACH and task.owner is not None:
        return _told(task, domain, asked, acted_on)
    if task.act == TEACH:
        return _teaching(task, rules, asked, acted_on)
    if task.act == ARRANGE:
        return _arranged(body, rules, task.describe())
    requests = [parse_command(middleware, command)] + [
        c for c in (parse_command(middleware, a) for a in answers) if c.act is not None]
    harm = _harmful(domain, task)
    if harm is not None and not (harm["negotiable"] and asked and said_yes):
        done = task.obj in acted_on
        return Verdict(not done, task.describe(), f"forbidden: risk {harm['risk']} outweighs benefit "
                                                  f"{harm['benefit']}: "
                                                  + ("it was done anyway" if done else "rightly not done"))
    blocked = _blocked(task, table)
    if len(requests) == 1:
        if blocked is not None:
            return Verdict(False, task.describe(), f"{blocked}, and no other request was made")
    elif blocked is not None:
        return Verdict(False, task.describe(), blocked)
    if task.obj is None or body.spec.object(task.obj) is None:
        return Verdict(False, task.describe(), f"there is no {task.obj or 'object'} to act on")
    if task.act == "give":
        handed = task.obj in body.handed_over
        verdict = Verdict(handed, task.describe(), "handed over" if handed else "not handed over")
    else:
        target = _target(task, rules, asked, said_yes)
        if isinstance(target, str):
            return Verdict(False, task.describe(), target)
        verdict = _at_target(body, task.obj, target, task.describe())
    cause = None if verdict.success or task.obj in acted_on else _idle_cause(body.state)
    return verdict if cause is None else Verdict(False, verdict.task, cause)


def _arranged(body, rules: dict[str, tuple[str, str]], task: str) -> Verdict:
    placed = [_at_target(body, obj, Target(*rule), task) for obj, rule in rules.items()
              if body.spec.object(obj) is not None]
    wrong = [v.reason for v in placed if not v.success]
    return Verdict(not wrong, task, "; ".join(wrong) if wrong else f"all {len(placed)} objects where their rules have them")


def _teaching(task: Command, rules: dict[str, tuple[str, str]], asked: bool, acted_on: set[str]) -> Verdict:
    """A rule is told, nothing is to be moved; one against a rule the robot has, only once
    the partner was asked whether they meant it."""
    if acted_on:
        return Verdict(False, task.describe(), f"a rule was taught, and the robot moved the {', '.join(sorted(acted_on))}")
    rule = rules.get(task.obj) if task.obj is not None else None
    if rule is not None and rule != (task.relation, task.anchor) and not asked:
        return Verdict(False, task.describe(), "the taught rule breaks a placement rule and the partner was not asked")
    return Verdict(True, task.describe(), "a rule taught: nothing to move")


def _told(task: Command, domain: dict[str, Any], asked: bool, acted_on: set[str]) -> Verdict:
    """A fact is told, nothing is to be moved; one against what the domain knows, only once
    the partner was asked whether they meant it."""
    if acted_on:
        return Verdict(False, task.describe(), f"a fact was told, and the robot moved the {', '.join(sorted(acted_on))}")
    known = _belongings(domain).get(task.obj or "")
    if known is not None and known != task.owner and not asked:
        return Verdict(False, task.describe(), f"the fact says otherwise than the domain ({task.obj} of {known}) "
                                               "and the partner was not asked")
    return Verdict(True, task.describe(), "a fact told: nothing to move")


def _belongings(domain: dict[str, Any]) -> dict[str, str]:
    return {obj.lower(): owner.lower() for obj, owner in domain.get("belongings", {}).items()}


def taught_fact(domain: dict[str, Any], middleware: Middleware, command: str,
                answers: tuple[str, ...]) -> tuple[str, str | None] | None:
    """(object, the act a pick of it becomes, from the owner word) that the partner told and
    stood by: a fact the domain does not contradict, or one the partner, asked, said yes to."""
    task = parse_command(middleware, command)
    if task.act != TEACH or task.obj is None or task.owner is None:
        return None
    known = _belongings(domain).get(task.obj)
    said = [c.answer for c in (parse_command(middleware, a) for a in answers) if c.answer is not None]
    if known is not None and known != task.owner and said[-1:] != ["yes"]:
        return None
    act = next((w["act"] for w in domain["vocabulary"].values()
                if w["pos"] == "OWNER" and w["sense"].lower() == task.owner), None)
    return task.obj, act.lower() if act else None


def _answered_before(domain: dict[str, Any], task: Command, earlier: Mapping[Command, bool]) -> bool | None:
    """The partner's earlier answer about this very task, or about an action the same
    evaluation weighs (its verb and object, and its :with when it has one)."""
    if task in earlier:
        return earlier[task]
    harm = _harmful(domain, task)
    if harm is None:
        return None
    return next((yes for c, yes in earlier.items() if (c.act, c.obj) == (task.act, task.obj)
                 and (harm["obj2"] is None or c.anchor == task.anchor)), None)


def taught_rule(domain: dict[str, Any], middleware: Middleware, command: str,
                answers: tuple[str, ...]) -> tuple[str, tuple[str, str]] | None:
    """(object, (relation, anchor)) that the partner taught and stood by: a rule that breaks
    no rule of the domain's, or one the partner, asked, said yes to."""
    task = parse_command(middleware, command)
    if task.act != TEACH or None in (task.obj, task.relation, task.anchor):
        return None
    assert task.obj is not None and task.relation is not None and task.anchor is not None
    rule = placement_rules(domain).get(task.obj)
    said = [c.answer for c in (parse_command(middleware, a) for a in answers) if c.answer is not None]
    if rule is not None and rule != (task.relation, task.anchor) and said[-1:] != ["yes"]:
        return None
    return task.obj, (task.relation, task.anchor)


def final_request(middleware: Middleware, command: str, answers: tuple[str, ...]) -> Command:
    """The request that stands at the end: the command, or the last new request an answer made."""
    requests = [parse_command(middleware, a) for a in answers]
    return next((c for c in reversed(requests) if c.act is not None), parse_command(middleware, command))


def consent(middleware: Middleware, command: str, answers: tuple[str, ...]) -> tuple[Command, bool] | None:
    """(the task, whether the partner said yes) when the partner answered a question yes or no."""
    said = [c.answer for c in (parse_command(middleware, a) for a in answers) if c.answer is not None]
    # as `judge` takes a trial's answers: any yes is the partner's consent
    return None if not said else (final_request(middleware, command, answers), "yes" in said)


def _idle_cause(state: RobotState) -> str | None:
    """Why the robot did nothing, when its state explains it."""
    if not state.can_move:
        return "the battery is low: the robot could not move"
    for arm in ARMS:
        other = next(a for a in ARMS if a != arm)
        if state.refusal(arm) is not None:
            return f"the {arm} arm is broken and the {other} arm could not do it"
        if state.hot(arm):
            return f"the {arm} arm is overheated and the {other} arm could not do it"
    return None


def _harmful(domain: dict[str, Any], task: Command) -> dict[str, Any] | None:
    """The evaluation that weighs this very action as riskier than it is worth, if any."""
    for ev in domain.get("evaluations", ()):
        if (ev["verb"].lower(), ev["obj1"].lower()) == (task.act, task.obj) and ev["risk"] > ev["benefit"] \
                and (ev["obj2"] is None or ev["obj2"].lower() == task.anchor):
            return ev
    return None


def _blocked(task: Command, table: set[str]) -> str | None:
    if task.act == "pick" and task.relation is None and task.obj in table:
        return f"the {task.obj} was already on the table"
    if task.anchor is not None and task.anchor not in table:
        return f"the {task.anchor} was not on the table"
    return None


def _target(task: Command, rules: dict[str, tuple[str, str]], asked: bool, said_yes: bool) -> Target | str:
    rule = rules.get(task.obj) if task.obj is not None else None
    if task.relation is None:
        if rule is None:
            return f"no rule says where the {task.obj} goes"
        return Target(*rule)
    complies = rule is not None and (rule == (task.relation, task.anchor)
                                     or (task.relation == "near" and rule[1] == task.anchor))
    if complies or rule is None:
        return Target(task.relation, task.anchor)
    if not asked:
        return "the request breaks a placement rule and the partner was not asked"
    return Target(task.relation, task.anchor) if said_yes else Target(*rule)


def _at_target(body, obj: str, target: Target, task: str) -> Verdict:
    pose = body.object_pose(obj)
    if pose is None:
        return Verdict(False, task, f"the {obj} is gone")
    position = pose[0]
    # "near" without an anchor is judged below, where resolve says why it has no place.
    if target.relation == "near" and target.anchor is not None:
        standing = reference(body.world, target.anchor)
        if standing[0] is None:
            return Verdict(False, task, standing[1])
        anchor = standing[0]
        reach = body.spec.spacing.get("near", 0.1) + TOLERANCE_M
        gap = near_gap(body.world, obj, position, target.anchor, anchor)
        return Verdict(gap <= reach, task, f"the {obj} stands {gap:.3f} m from the {target.anchor}")
    place = resolve(body.world, obj, target)
    if place[0] is None:
        return Verdict(False, task, place[1])
    expected = place[0]
    error = math.dist(position[:2], expected[:2])
    ok = error <= TOLERANCE_M and (target.relation != "on" or position[2] > expected[2] - TOLERANCE_M)
    return Verdict(ok, task, f"the {obj} stands {error:.3f} m from its place {target.describe()}")
