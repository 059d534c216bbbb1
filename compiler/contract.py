"""The model contract: what a domain's data needs from its model's productions.

A context's robot state makes the body answer with a cause the model must handle, an
evaluation is only weighed if some production retrieves evaluations, a negotiable one only
changes anything if some production tests the slot, and a place a production names must be
one of the scene's. Each finding is positioned at the data or the production that needs it.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

from dsl import nodes as n
from dsl.sexpr import Symbol

if TYPE_CHECKING:
    from compiler.domain import DomainCheck

# What the body answers a check with, in each robot state (runtime/robot_port.py): the
# motor-result's status and cause a production has to match for the model to go on.
STATE_ANSWERS: dict[str, tuple[str, str]] = {
    "BATT-LOW": ("REFUSED", "BATTERY"),
    "RIGHT-KO": ("REFUSED", "BROKEN"),
    "LEFT-KO": ("REFUSED", "BROKEN"),
    "RIGHT-HOT": ("RISKY", "HOT"),
    "LEFT-HOT": ("RISKY", "HOT"),
}


def constant(test: n.SlotTest) -> str | None:
    value = test.value
    if isinstance(value, Symbol) and not value.is_variable:
        return value.name
    return None


def _can_match(test: n.BufferTest, slots: dict[str, str]) -> bool:
    """Whether a buffer test's constant =/- tests on these slots admit these values."""
    for slot_test in test.tests:
        want = slots.get(slot_test.slot.name)
        value = constant(slot_test)
        if want is None or value is None:
            continue
        if slot_test.op == "=" and value != want or slot_test.op == "-" and value == want:
            return False
    return True


def _lhs(check: "DomainCheck", buffer: str) -> list[tuple[n.Production, n.BufferTest]]:
    return [(p, t) for p in check.productions for t in p.lhs
            if isinstance(t, n.BufferTest) and t.buffer.name == buffer]


def requests(check: "DomainCheck", buffer: str, isa: str) -> list[n.Request]:
    return [a for p in check.productions for a in p.rhs
            if isinstance(a, n.Request) and a.buffer.name == buffer and a.isa is not None and a.isa.name == isa]


def _states(check: "DomainCheck") -> None:
    if not check.productions:  # data without a model to run: nothing to hold it to
        return
    motor = _lhs(check, "MOTOR")
    for context in check.contexts.values():
        answer = STATE_ANSWERS.get(context.state.name)
        if answer is None:
            continue
        status, cause = answer
        if not any(_can_match(test, {"STATUS": status, "CAUSE": cause}) for _, test in motor):
            check.report.error(context.state.span, (
                f"in state {context.state.text} the body answers status {status.lower()} cause {cause.lower()}, "
                f"and no production of the model matches it (=motor> isa motor-result ... cause {cause.lower()}): "
                f"the robot would stop there"))


def _evaluations(check: "DomainCheck") -> None:
    if not check.evaluations or not check.productions:
        return
    if not requests(check, "RETRIEVAL", "INNER-EVAL"):
        for ev in check.evaluations:
            check.report.error(ev.span, "no production of the model retrieves evaluations "
                                        "(+retrieval> isa inner-eval): this one is never weighed")
        return
    tested = any(slot.slot.name == "NEGOTIABLE" and slot.op == "=" and isinstance(slot.value, Symbol)
                 and slot.value.name == "T" for _, test in _lhs(check, "RETRIEVAL") for slot in test.tests)
    for ev in check.evaluations:
        if ev.negotiable and not tested:
            check.report.error(ev.span, "the evaluation is :negotiable, and no production tests an evaluation's "
                                        "negotiable slot (=retrieval> ... negotiable t): consent would change nothing")


def _places(check: "DomainCheck") -> None:
    if not check.scenes:
        return
    places = set(check.surfaces) | set(check.containers)
    known = ", ".join(sorted(p.lower() for p in places))
    for production in check.productions:
        for section in production.lhs + production.rhs:
            for test in getattr(section, "tests", []):
                place = constant(test) if test.slot.name == "PLACE" else None
                if place is not None and place != "NIL" and place not in places:
                    check.report.error(test.value.span, f"production {production.name.text} names the place "
                                                        f"{test.value.text}, which the scene does not have "
                                                        f"(places: {known})")


def _untagged_speech(check: "DomainCheck") -> None:
    inner = {p.name for tag in check.tags if tag.tag.name == "INNER-SPEECH" for p in tag.productions}
    if not check.tags:
        return
    for production in check.productions:
        speaks = any(isinstance(a, n.Request) and a.buffer.name == "VOCAL" for a in production.rhs)
        if speaks and production.name.name not in inner:
            check.report.warn(production.name.span, f"production {production.name.text} speaks (+vocal>) and is not "
                                                    f"tagged inner-speech: it speaks in the block without inner "
                                                    f"speech too")


def check_contract(check: "DomainCheck") -> None:
    _states(check)
    _evaluations(check)
    _places(check)
    _untagged_speech(check)
