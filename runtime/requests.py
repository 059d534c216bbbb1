"""From one sentence of a session's partner to the tasks it asks for, each a command of the
verb-object-place shape the model hears: "Put the A at the left of the B and the C at the
right of it" is two.

The sentence splits at "and" where what follows names an object of its own before any verb
("and the C ..."), and the new task takes the last verb; "and place it ..." stays one task,
as the paper's commands have it. The vocabulary's pronouns are resolved from what the dialogue
named before: one of `:sense object` ("it") where the task has named no object yet stands for
the last object, or after a position for the last noun named; one of `:sense place` ("there")
for the last place (a position and its anchor). A pronoun that needs nothing resolved (the
object already named) is left to be dropped as the stop-word it is. Nothing else changes, so a
sentence without these shapes is heard as it was said.
"""
from __future__ import annotations

from dataclasses import dataclass, field

from runtime.middleware import Middleware, tokenise

AND = "and"


@dataclass
class Referents:
    """What a pronoun can stand for: the last object, noun and place the dialogue named."""

    obj: str | None = None
    noun: str | None = None
    place: list[str] = field(default_factory=list)  # its words: "at the right of the B"


def _pos(middleware: Middleware, token: str) -> tuple[str | None, str | None]:
    entry = middleware.vocabulary.get(token.upper())
    return (entry["pos"], entry["sense"]) if entry else (None, None)


def _clauses(middleware: Middleware, tokens: list[str]) -> list[list[str]]:
    clauses: list[list[str]] = [[]]
    for i, token in enumerate(tokens):
        if token == AND and clauses[-1]:
            following = next((_pos(middleware, t)[0] for t in tokens[i + 1:]
                              if _pos(middleware, t)[0] in ("NOUN", "VERB", "PRONOUN")), None)
            if following == "NOUN":
                clauses.append([])
                continue
        clauses[-1].append(token)
    return clauses


def _resolve(middleware: Middleware, clause: list[str], known: Referents) -> list[str]:
    """The clause with its pronouns replaced by what they stand for, where it needs them."""
    out: list[str] = []
    seen_noun = seen_position = False
    for token in clause:
        pos, sense = _pos(middleware, token)
        if pos == "PRONOUN" and sense == "PLACE" and known.place and not seen_position:
            out += known.place
            seen_position = True
            continue
        if pos == "PRONOUN" and sense == "OBJECT":
            if seen_position and known.noun:
                out += ["the", known.noun]
                continue
            if not seen_noun and known.obj:
                out += ["the", known.obj]
                seen_noun = True
                continue
        seen_noun |= pos == "NOUN"
        seen_position |= pos == "POSITION"
        out.append(token)
    return out


def _remember(middleware: Middleware, clause: list[str], known: Referents) -> None:
    nouns = [t for t in clause if _pos(middleware, t)[0] == "NOUN"]
    if nouns:
        known.obj, known.noun = nouns[0], nouns[-1]
    position = next((i for i, t in enumerate(clause) if _pos(middleware, t)[0] == "POSITION"), None)
    if position is not None and len(nouns) > 1:
        start = position
        while start > 0 and _pos(middleware, clause[start - 1])[0] is None:  # "at the" before "left"
            start -= 1
        known.place = clause[start:]


def tasks(middleware: Middleware, sentence: str, known: Referents) -> list[str]:
    """The commands `sentence` asks for, in order; `known` is updated as they name things."""
    tokens = tokenise(sentence)
    clauses = _clauses(middleware, tokens)
    verb: str | None = None
    out = []
    for clause in clauses:
        resolved = _resolve(middleware, clause, known)
        verbs = [t for t in resolved if _pos(middleware, t)[0] == "VERB"]
        if not verbs and verb is not None:
            resolved = [verb, *resolved]
        verb = verbs[-1] if verbs else verb
        _remember(middleware, resolved, known)
        out.append(resolved)
    if len(out) == 1 and out[0] == tokens:
        return [sentence]  # as said: nothing to split or resolve
    return [" ".join(words).capitalize() for words in out]
