"""The speech grammar of a domain: a JSGF grammar, generated from the domain's vocabulary and
stop-words, that restricts speech recognition to the commands and answers the domain knows.

The shapes are generic, the same for every domain; only the word lists come from the domain.
Stop-words stand only where English commands of these shapes put them:

    utterance  = command | answer                       (an answer may be a whole command)
    command    = [opening] action [closing]
    opening    = (could | can | would) you [please] | please | now
    action     = giving | placing | acting | teaching
    giving     = GIVE-VERB [me] object [recipient]      (a verb whose act is GIVE)
    placing    = PLACE-VERB object [relation] [also]    (a verb whose act is PLACE)
    acting     = VERB object [relation | then]          (every other verb)
    teaching   = object TEACH-VERB (relation | OWNER)    ("the NOUN goes REL the NOUN", "the NOUN is mine")
    then       = and PLACE-VERB it relation             ("... and place it REL the NOUN")
    also       = and object relation                    ("... and the NOUN REL it": a second task)
    relation   = POSITION-PHRASE object | PLACE-PRONOUN ("there")
    object     = the NOUN | OBJECT-PRONOUN              (nothing between article and noun; "it")
    recipient  = (to | for) (me | [the | my] PERSON)
    closing    = please | now
    answer     = ANSWER [i do | please]

The parts a partner seldom says — opening, closing, "also" and "then", a relation after a verb
that is not a placing one, the pronouns, an answer's assent — are Rare: weighted far below the
common shape beside them (RARE_WEIGHT), so that a voice the recogniser fits badly is not heard
saying a second task or an extra word where the one-task shape fits nearly as well.

The article is "the", and required where the domain lists it: the objects a partner names
are in the scene, the robot drops articles anyway, and an optional article or a choice of
"a" and "the" gave the recogniser words to insert or swap ("please move NOUN" for "place the
NOUN": with three espeak-ng voices other than the robot's, 37 of the table-setting protocol's
60 sentences were heard exactly with an optional article of three, 53 with "the"). A position is said with its phrase (compiler.domain.phrase: "at the left of"); shorter
forms ("left of") let "at the right of" be heard as "top of". PERSON is the domain's
stop-words that no shape and no phrase names (its own words for who receives: "to my
PERSON"). A literal word the domain does not list, as a stop-word or in its vocabulary, is not
in its grammar; a part that needs it, or a word list the domain leaves empty, is left out — so
a domain without positions still gets a grammar of plain commands.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any, Iterator, Union

from compiler.domain import phrase

# What a recogniser can return: lower-case words of letters and apostrophes.
SPOKEN_WORD = re.compile(r"[a-z][a-z']*")


def spoken_words(text: str) -> list[str]:
    """A sentence as a recogniser would return it: lower-case words, punctuation dropped."""
    return re.findall(r"[a-z0-9']+", text.lower())


@dataclass(frozen=True)
class Ref:
    rule: str


@dataclass(frozen=True)
class Seq:
    items: tuple["Expr", ...]


@dataclass(frozen=True)
class Opt:
    item: "Expr"


@dataclass(frozen=True)
class Alt:
    items: tuple["Expr", ...]


@dataclass(frozen=True)
class Repeat:
    """One or more of the item."""
    item: "Expr"


@dataclass(frozen=True)
class Rare:
    """A part the shapes allow but a partner seldom says (a second task, a pronoun, a polite
    opening): as an option or an alternative it is weighted RARE_WEIGHT against 1, so that it
    wins only where the sound clearly holds it."""
    item: "Expr"


@dataclass(frozen=True)
class IfListed:
    """The item where the domain has its words, nothing where it lacks them: a word English
    wants there but a domain may leave out (pruning replaces it by the item or by nothing)."""
    item: "Expr"


Expr = Union[str, Ref, Seq, Opt, Alt, Repeat, Rare, IfListed]

PUBLIC = "utterance"
SHAPES: dict[str, Expr] = {
    PUBLIC: Alt((Ref("command"), Ref("answer"))),
    "command": Seq((Opt(Rare(Ref("opening"))), Ref("action"), Opt(Rare(Ref("closing"))))),
    "opening": Alt((Seq((Alt(("could", "can", "would")), "you", Opt("please"))), "please", "now")),
    "action": Alt((Ref("giving"), Ref("placing"), Ref("acting"), Ref("teaching"))),
    "giving": Seq((Ref("give-verb"), Opt("me"), Ref("object"), Opt(Ref("recipient")))),
    "placing": Seq((Ref("place-verb"), Ref("object"), Opt(Ref("relation")), Opt(Rare(Ref("also"))))),
    "acting": Seq((Ref("verb"), Ref("object"), Opt(Rare(Alt((Ref("relation"), Ref("then"))))))),
    "teaching": Seq((Ref("object"), Ref("teach-verb"), Alt((Ref("relation"), Ref("owner"))))),
    "then": Seq(("and", Ref("place-verb"), "it", Ref("relation"))),
    "also": Seq(("and", Ref("object"), Ref("relation"))),
    "relation": Alt((Seq((Ref("position"), Ref("object"))), Rare(Ref("place-pronoun")))),
    "object": Alt((Seq((IfListed("the"), Ref("noun"))), Rare(Ref("object-pronoun")))),
    "recipient": Seq((Alt(("to", "for")), Alt(("me", Seq((Opt(Ref("determiner")), Ref("person"))))))),
    "determiner": Alt(("the", "my")),
    "closing": Alt(("please", "now")),
    "answer": Seq((Ref("reply"), Opt(Rare(Ref("assent"))))),
    "assent": Alt((Seq(("i", "do")), "please")),
}
# The weight of a Rare part against the common one beside it (or against leaving it out), chosen
# with bench/voice.py on the tuning voices (runtime/voice/voices.py; BENCHMARKS.md, Voice). WER over
# every domain, clean / 20 dB: unweighted 2.9% / 5.2%, 1e-4 2.2% / 4.5%, 1e-14 2.1% / 3.7%,
# 1e-20 2.1% / 2.9%, 1e-24 2.4% / 3.0% (two-task requests and an answer with its assent begin to be lost),
# 1e-28 4.7% / 5.6%. A wrong extra phrase can fit a voice the means were not adapted to by far
# more than a small weight makes up, so the one that helps is far below 1.
RARE_WEIGHT = 1e-20
# Word-list rules: the part of speech (DOMAIN vocabulary "pos") that fills them and, for verbs,
# which acts (None: every act no other verb rule takes; an owner word's act is no verb's).
WORD_RULES: dict[str, tuple[str, tuple[str, ...] | None]] = {
    "give-verb": ("VERB", ("GIVE",)), "place-verb": ("VERB", ("PLACE",)), "teach-verb": ("VERB", ("TEACH",)),
    "verb": ("VERB", None), "noun": ("NOUN", None), "reply": ("ANSWER", None), "owner": ("OWNER", None)}
# Pronouns by what they stand for (runtime.requests resolves them).
PRONOUN_RULES = {"object-pronoun": "OBJECT", "place-pronoun": "PLACE"}
POSITION_RULE, PERSON_RULE = "position", "person"
# Articles a partner may say that the shapes leave to "the": objects in the scene are definite,
# the robot drops every article, and a choice of article the recogniser can confuse costs
# words ("give me a NOUN" is heard as "give me the NOUN"). Never a PERSON either.
OTHER_ARTICLES = ("a", "an", "some")


@dataclass(frozen=True)
class SpeechGrammar:
    rules: dict[str, Expr]
    text: str

    @property
    def words(self) -> tuple[str, ...]:
        """Every word the grammar can hear, for a check against the recogniser's dictionary."""
        return tuple(sorted({node for expr in self.rules.values() for node in _nodes(expr) if isinstance(node, str)}))


def _nodes(expr: Expr | None) -> Iterator[Expr]:
    if expr is None:
        return
    yield expr
    if isinstance(expr, (Seq, Alt)):
        for item in expr.items:
            yield from _nodes(item)
    elif isinstance(expr, (Opt, Repeat, Rare, IfListed)):
        yield from _nodes(expr.item)


def _word(symbol: str) -> str:
    word = symbol.lower()
    if not SPOKEN_WORD.fullmatch(word):
        raise ValueError(f"the word {symbol!r} cannot be spoken: a speech grammar takes words of letters and apostrophes")
    return word


def _literals(expr: Expr) -> set[str]:
    return {node for node in _nodes(expr) if isinstance(node, str)}


def _position_phrase(word: str, sense: str) -> Expr:
    """How a command says a position: its sense's phrase with the position word in it ("at the
    left of"), less the phrase's words the domain does not list; the word alone when the
    phrase does not name the sense."""
    words = phrase(sense).lower().split()
    core = sense.lower()
    if core not in words:
        return word
    return Seq(tuple(word if w == core else IfListed(w) for w in words)) if len(words) > 1 else word


def _word_lists(domain: dict[str, Any]) -> dict[str, Expr]:
    vocabulary = {_word(w): entry for w, entry in (domain.get("vocabulary") or {}).items()}
    named_acts = {act for pos, acts in WORD_RULES.values() if acts for act in acts}
    lists: dict[str, Expr] = {}
    for rule, (pos, acts) in WORD_RULES.items():
        lists[rule] = Alt(tuple(sorted(
            w for w, entry in vocabulary.items() if entry["pos"] == pos
            and (entry.get("act") in acts if acts else pos != "VERB" or entry.get("act") not in named_acts))))
    for rule, sense in PRONOUN_RULES.items():
        lists[rule] = Alt(tuple(sorted(w for w, entry in vocabulary.items()
                                       if entry["pos"] == "PRONOUN" and entry["sense"] == sense)))
    lists[POSITION_RULE] = Alt(tuple(_position_phrase(w, entry["sense"])
                                     for w, entry in sorted(vocabulary.items()) if entry["pos"] == "POSITION"))
    named = set(vocabulary) | set(OTHER_ARTICLES) | {w for expr in [*SHAPES.values(), lists[POSITION_RULE]]
                                                     for w in _literals(expr)}
    lists[PERSON_RULE] = Alt(tuple(sorted({_word(w) for w in domain.get("stop_words") or ()} - named)))
    return lists


def _spoken(domain: dict[str, Any]) -> frozenset[str]:
    """The words a domain lists: its vocabulary and its stop-words; no other word is heard."""
    return frozenset(_word(w) for w in [*(domain.get("vocabulary") or {}), *(domain.get("stop_words") or ())])


class _Pruner:
    """Drops every part that needs a word the domain lacks or an empty word list; None stands
    for a part that cannot match."""

    def __init__(self, rules: dict[str, Expr], words: frozenset[str]):
        self.rules = rules
        self.words = words
        self.done: dict[str, Expr | None] = {}

    def rule(self, name: str) -> Expr | None:
        if name not in self.done:
            self.done[name] = self.expr(self.rules[name])
        return self.done[name]

    def expr(self, expr: Expr) -> Expr | None:
        if isinstance(expr, str):
            return expr if expr in self.words else None
        if isinstance(expr, Ref):
            return expr if self.rule(expr.rule) is not None else None
        if isinstance(expr, Opt):
            item = self.expr(expr.item)
            return Opt(item) if item is not None else Seq(())
        if isinstance(expr, IfListed):
            item = self.expr(expr.item)
            return item if item is not None else Seq(())
        if isinstance(expr, Rare):
            item = self.expr(expr.item)
            return Rare(item) if item is not None else None
        if isinstance(expr, Repeat):
            item = self.expr(expr.item)
            return Repeat(item) if item is not None else None
        items = [self.expr(item) for item in expr.items]
        kept = tuple(i for i in items if i is not None)
        if isinstance(expr, Seq):
            if len(kept) < len(items):
                return None
            return Seq(tuple(i for i in kept if not (isinstance(i, Seq) and not i.items)))
        return Alt(kept) if kept else None


def _weight(expr: Expr) -> float:
    return RARE_WEIGHT if isinstance(expr, Rare) else 1.0


def _render(expr: Expr, nested: bool = False) -> str:
    if isinstance(expr, str):
        return expr
    if isinstance(expr, Ref):
        return f"<{expr.rule}>"
    if isinstance(expr, Rare):
        return _render(expr.item, nested)
    if isinstance(expr, Opt):
        if isinstance(expr.item, Rare):
            # Saying it or not as weighted alternatives; JSGF's <NULL> is the empty one.
            return f"(/1/ <NULL> | /{RARE_WEIGHT:g}/ {_render(expr.item, nested=True)})"
        return f"[{_render(expr.item)}]"
    if isinstance(expr, Repeat):
        inner = _render(expr.item, nested=True)
        return f"{inner}+" if isinstance(expr.item, (str, Ref)) else f"({inner})+"
    if isinstance(expr, Seq):
        return " ".join(_render(item, nested=True) for item in expr.items)
    if isinstance(expr, IfListed):
        raise ValueError("pruning replaces every IfListed part before the grammar is written")
    weighted = len(expr.items) > 1 and any(isinstance(item, Rare) for item in expr.items)
    text = " | ".join((f"/{_weight(item):g}/ " if weighted else "") + _render(item, nested=weighted) for item in expr.items)
    return f"({text})" if nested and len(expr.items) > 1 else text


def speech_grammar(domain: dict[str, Any], name: str = "domain") -> SpeechGrammar:
    """The JSGF grammar for a compiled domain (a tables' DOMAIN dict)."""
    rules: dict[str, Expr] = dict(SHAPES)
    rules.update(_word_lists(domain))
    pruner = _Pruner(rules, _spoken(domain))
    if pruner.rule(PUBLIC) is None:
        raise ValueError("the domain has no words to hear: its vocabulary needs verbs and nouns, or answers")
    reachable = _reachable(pruner)
    # A reachable rule always has a pruned expression: a reference to one without is dropped.
    kept = {rule: expr for rule in rules if rule in reachable and (expr := pruner.done[rule]) is not None}
    lines = ["#JSGF V1.0;", f"grammar {_word(name)};", ""]
    for rule, expr in kept.items():
        prefix = "public " if rule == PUBLIC else ""
        lines.append(f"{prefix}<{rule}> = {_render(expr)};")
    return SpeechGrammar(kept, "\n".join(lines) + "\n")


def _reachable(pruner: _Pruner) -> set[str]:
    seen: set[str] = set()
    todo = [PUBLIC]
    while todo:
        rule = todo.pop()
        if rule in seen:
            continue
        seen.add(rule)
        todo.extend(node.rule for node in _nodes(pruner.rule(rule)) if isinstance(node, Ref))
    return seen
