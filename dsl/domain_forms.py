"""Shapes of the domain forms (scene, vocabulary, etiquette, evaluations, chains) and of the
protocol forms (context, trial, session), registered with the top-level form table."""
from __future__ import annotations

from collections.abc import Callable
from typing import Any

from dsl import nodes as n
from dsl.errors import Span
from dsl.forms import TOPLEVEL_FORMS, Form
from dsl.patterns import (NAME, NUMBER, STRING, Alt, Cursor, Keywords, ListOf, Many, Of, Opt, Pattern,
                          Seq, ShapeError, Sym)
from dsl.sexpr import Number, String, Symbol

ROBOT_STATES = ("OK", "BATT-LOW", "RIGHT-KO", "LEFT-KO", "RIGHT-HOT", "LEFT-HOT")
CONFLICTS = ("NONE", "ETIQUETTE", "DISCREPANCY", "MALFUNCTION")

NUMBERS = ListOf(Many(NUMBER), "a list of numbers")
_SCENE_PROPS = {
    "shape": Sym("box or cylinder", names=("BOX", "CYLINDER")),
    "size": NUMBERS, "mass": NUMBER, "color": NUMBERS, "height": NUMBER, "at": NUMBERS,
    "on": NAME, "role": NAME, "yaw": NUMBER, "wall": NUMBER,
}
SURFACE_PROPS = {k: _SCENE_PROPS[k] for k in ("size", "height", "at", "color")}
CONTAINER_PROPS = {k: _SCENE_PROPS[k] for k in ("on", "size", "at", "wall", "color")}
OBJECT_PROPS = {k: _SCENE_PROPS[k] for k in ("shape", "size", "mass", "color", "on", "at", "yaw")}
SPACING = ListOf(Many(ListOf(Seq((("relation", NAME), ("distance", NUMBER))), "(relation metres)")),
                 "a list of (relation metres)")
SCENE_PROPS = {":setting": NAME, ":diner-yaw": NUMBER, ":anchor-at": NUMBERS, ":spacing": SPACING,
               ":hand-over": NUMBERS,
               # t: the robot looks (its head camera fills the visicon) to find where things are
               ":vision": Sym("t or nil", names=("T", "NIL"))}
# Where the partner moved an object before the trial, in the body's scene only: (object place).
MOVES = ListOf(Many(ListOf(Seq((("object", NAME), ("place", NAME))), "(object place)")),
               "a list of (object place)")


def _props(found: dict[str, Any]) -> dict[str, Any]:
    return {key: value for key, (_, value) in found.items()}


def _word_entries(pos: str) -> Callable[[list[Symbol | dict[str, Any]]], list[n.Word]]:
    def build(items: list[Symbol | dict[str, Any]]) -> list[n.Word]:
        words = []
        for item in items:
            if isinstance(item, Symbol):
                words.append(n.Word(item.span, item, pos, item, None))
            else:
                word, opts = item["word"], item["opts"]
                sense = opts.get(":sense", (None, word))[1]
                act = opts.get(":act", (None, None))[1]
                words.append(n.Word(word.span, word, pos, sense, act))
        return words
    return build


_WORD: Pattern[Symbol | dict[str, Any]] = Alt(
    (NAME, ListOf(Seq((("word", NAME), ("opts", Keywords({":sense": NAME, ":act": NAME})))), "(word :sense s :act a)")),
    "a word or (word :sense s :act a)")
_GROUPS = {"VERBS": "verb", "NOUNS": "noun", "POSITIONS": "position", "ANSWERS": "answer", "PRONOUNS": "pronoun",
           "OWNERS": "owner"}
VOCAB_GROUP = ListOf(Seq((("group", Sym("verbs, nouns, positions, answers, pronouns or owners", names=tuple(_GROUPS))),
                          ("words", Many(_WORD)))),
                     "(verbs|nouns|positions|answers|pronouns|owners word ...)")


def _vocabulary(found: list[dict[str, Any]], span: Span) -> n.Node:
    words = []
    for group in found:
        words.extend(_word_entries(_GROUPS[group["group"].name])(group["words"]))
    return n.Vocabulary(span, words)


RULE = ListOf(Seq((("obj", NAME), ("relation", NAME), ("anchor", NAME))), "(object relation anchor)")
BELONGING = ListOf(Seq((("obj", NAME), ("owner", NAME))), "(object owner)")


def _belongings(found: list[dict[str, Any]], span: Span) -> n.Node:
    return n.Belongings(span, [n.Belonging(b["_span"], b["obj"], b["owner"]) for b in found])


def _etiquette(found: dict[str, Any], span: Span) -> n.Node:
    rules = [n.EtiquetteRule(r["_span"], r["obj"], r["relation"], r["anchor"]) for r in found["rules"]]
    anchor = found["anchor"]["anchor"] if found["anchor"] else None
    return n.Etiquette(span, anchor, rules)


def _evaluation(found: dict[str, Any], span: Span) -> n.Node:
    keys = found["keys"]
    negotiable = keys.get("negotiable", (None, None))[1]
    return n.Evaluation(span, found["verb"], found["obj1"], keys.get("with", (None, None))[1],
                        keys["risk"][1], keys["benefit"][1], keys["say"][1],
                        negotiable is not None and negotiable.name == "T", keys.get("chain", (None, None))[1])


_TURN: Pattern[String | dict[str, Any]] = Alt(
    (STRING, ListOf(Seq((("kind", Sym("say or ask", names=("SAY", "ASK"))), ("text", STRING))),
                    "(say \"...\") or (ask \"...\")")),
    "a turn: \"text\", (say \"text\") or (ask \"text\")")
_CHAIN_KEYS = {"entry": Sym("t or nil", names=("T", "NIL")),
               "after": Alt((STRING, NAME), "a turn (\"...\") or a chain's name"), "on": NAME}


def _chain(found: dict[str, Any], span: Span) -> n.Node:
    turns = []
    for item in found["turns"]:
        if isinstance(item, String):
            turns.append(n.Turn(item.span, item, "inner"))
        else:
            turns.append(n.Turn(item["_span"], item["text"], item["kind"].name.lower()))
    opts = _props(found["opts"])
    if not turns:
        raise ShapeError(span, f"chain {found['name'].text} has no turns")
    if "on" in opts and "after" not in opts:
        raise ShapeError(opts["on"].span, "a chain with :on needs :after (the turn whose answer it follows)")
    entry = opts.get("entry")
    return n.Chain(span, found["name"], bool(entry and entry.name == "T"), opts.get("after"), opts.get("on"), turns)


class _Options(Keywords):
    """Keywords that stop at the first datum that is not a :keyword (the chain's turns follow)."""

    def match(self, cur: Cursor) -> dict[str, tuple[Symbol, Any]]:
        out = {}
        while isinstance(key := cur.peek(), Symbol) and key.is_keyword:
            cur.take("a :keyword")
            name = key.name.lower()[1:]
            if name not in self.allowed:
                raise ShapeError(key.span, f"unknown keyword {key.text} (known: {' '.join(':' + k for k in sorted(self.allowed))})")
            out[name] = (key, self.allowed[name].match(cur))
        return out


def _keys(spec: dict[str, Pattern[Any]]) -> dict[str, Pattern[Any]]:
    return {":" + k: v for k, v in spec.items()}


def _unkey(found: dict[str, Any]) -> dict[str, Any]:
    return {k[1:]: v for k, v in found.items()}


def _context(found: dict[str, Any], span: Span) -> n.Node:
    keys = _unkey(found["keys"])
    moved = [(m["object"], m["place"]) for m in keys.get("moved", (None, []))[1]]
    return n.Context(span, found["id"], keys["state"][1], keys.get("table", (None, []))[1], moved)


def _trial(found: dict[str, Any], span: Span) -> n.Node:
    keys = _unkey(found["keys"])
    get = lambda k, default=None: keys.get(k, (None, default))[1]
    return n.Trial(span, found["id"], get("context"), get("say"), get("replies", []), get("conflict"))


_SESSION_COMMAND = ListOf(Seq((("command", Sym("command", names=("COMMAND",))), ("say", STRING),
                                ("keys", Keywords({":replies": ListOf(Many(STRING), "a list of strings"),
                                                   ":after": NUMBER})))),
                          "(command \"...\" [:replies (\"...\")] [:after seconds])")


def _session(found: dict[str, Any], span: Span) -> n.Node:
    opts = _props(found["opts"])
    commands = []
    for c in found["commands"]:
        keys = _unkey(c["keys"])
        commands.append(n.SessionCommand(c["_span"], c["say"], keys.get("replies", (None, []))[1],
                                         keys.get("after", (None, None))[1]))
    return n.Session(span, found["id"], opts.get("context"), opts.get("partner"), commands)


# What a production tag tells the runtime: inner-speech productions are switched off without
# inner speech; a conflict production's firing starts t_d; a decision must be spoken first.
TAGS = ("INNER-SPEECH", "CONFLICT", "DECISION")

STATE = Sym("a robot state", names=ROBOT_STATES)
CONFLICT = Sym("a conflict (none etiquette discrepancy malfunction)", names=CONFLICTS)

TOPLEVEL_FORMS.update({
    "SURFACE": Form(Seq((("name", NAME), ("props", Keywords(_keys(SURFACE_PROPS), required=(":size", ":height", ":at"))))),
                    lambda f, s: n.Surface(s, f["name"], _unkey(_props(f["props"]))),
                    "(surface NAME :size (w d) :height h :at (x y) [:color (r g b)])"),
    "CONTAINER": Form(Seq((("name", NAME), ("props", Keywords(_keys(CONTAINER_PROPS), required=(":on", ":size", ":at"))))),
                      lambda f, s: n.Container(s, f["name"], _unkey(_props(f["props"]))),
                      "(container NAME :on SURFACE :size (w d) :at (x y) [:wall h])"),
    "ROBOT": Form(Keywords({":grip-width": NUMBER, ":payload": NUMBER, ":hearing-threshold": NUMBER}),
                  lambda f, s: n.RobotLimits(s, _unkey(_props(f))),
                  "(robot [:grip-width metres] [:payload kg] [:hearing-threshold 0..1])"),
    "SCENE": Form(Keywords(SCENE_PROPS, required=(":setting", ":diner-yaw", ":anchor-at", ":spacing", ":hand-over")),
                  lambda f, s: n.Scene(s, _unkey(_props(f))),
                  "(scene :setting SURFACE :diner-yaw rad :anchor-at (x y) :spacing ((rel m) ...) :hand-over (x y z) [:vision t])"),
    "OBJECT": Form(Seq((("name", NAME), ("props", Keywords(_keys(OBJECT_PROPS), required=(":shape", ":size", ":mass", ":on", ":at"))))),
                   lambda f, s: n.ObjectDecl(s, f["name"], _unkey(_props(f["props"]))),
                   "(object NAME :shape box|cylinder :size (x y z)|(r h) :mass kg :on CONTAINER|SURFACE :at (x y) [:yaw rad] [:color (r g b)])"),
    "VOCABULARY": Form(Many(VOCAB_GROUP), _vocabulary, "(vocabulary (verbs w (w :act a) ...) (nouns ...) (positions ...) (answers ...) "
                                                        "[(pronouns (w :sense object|place) ...)] [(owners (w :sense owner [:act a]) ...)])"),
    "BELONGINGS": Form(Many(BELONGING), _belongings, "(belongings (object owner) ...)"),
    "STOP-WORDS": Form(Many(NAME), lambda f, s: n.StopWords(s, f), "(stop-words word ...)"),
    "ETIQUETTE": Form(Seq((("anchor", Opt(Seq((("key", Sym(":anchor", names=(":ANCHOR",))), ("anchor", NAME)))) ),
                           ("rules", Many(RULE)))), _etiquette,
                      "(etiquette [:anchor OBJECT] (object relation anchor) ...)"),
    "EVALUATION": Form(Seq((("verb", NAME), ("obj1", NAME),
                            ("keys", Keywords({":with": NAME, ":risk": NUMBER, ":benefit": NUMBER, ":say": STRING,
                                               ":negotiable": Sym("t or nil", names=("T", "NIL")), ":chain": NAME},
                                              required=(":risk", ":benefit", ":say"))))),
                       lambda f, s: _evaluation({**f, "keys": _unkey(f["keys"])}, s),
                       "(evaluation VERB OBJECT [:with OBJECT] :risk r :benefit b :say \"...\" [:chain NAME] [:negotiable t])"),
    "CHAIN": Form(Seq((("name", NAME), ("opts", _Options(_CHAIN_KEYS)), ("turns", Many(_TURN)))), _chain,
                  "(chain NAME [:entry t] [:after \"turn\"|CHAIN :on CUE] \"turn\" (say \"turn\") (ask \"turn\") ...)"),
    "TAG": Form(Seq((("tag", Sym("inner-speech, conflict or decision", names=TAGS)), ("productions", Many(NAME, least=1)))),
                lambda f, s: n.Tag(s, f["tag"], f["productions"]),
                "(tag inner-speech|conflict|decision production ...)"),
    "REFERENCE-RESULTS": Form(
        Seq((("block", Sym("inner-speech or no-inner-speech", names=("INNER-SPEECH", "NO-INNER-SPEECH"))),
             ("keys", Keywords({":n": NUMBER, ":ts": NUMBER, ":ri": NUMBER, ":td-ms": NUMBER, ":te-ms": NUMBER,
                                ":tr": NUMBER, ":source": STRING}, required=(":n", ":ts", ":ri", ":td-ms", ":te-ms", ":tr"))))),
        lambda f, s: n.ReferenceResults(s, f["block"], _unkey(_props(f["keys"]))),
        "(reference-results inner-speech|no-inner-speech :n N :ts N :ri x :td-ms ms :te-ms ms :tr N [:source \"...\"])"),
    "CONTEXT": Form(Seq((("id", NAME), ("keys", Keywords({":state": STATE, ":table": ListOf(Many(NAME), "a list of objects"),
                                                          ":moved": MOVES},
                                                         required=(":state",))))), _context,
                    "(context ID :state STATE :table (object ...) [:moved ((object place) ...)])"),
    "TRIAL": Form(Seq((("id", Of((Number,), "a trial number")),
                       ("keys", Keywords({":context": NAME, ":say": STRING,
                                          ":replies": ListOf(Many(STRING), "a list of strings"), ":conflict": CONFLICT})))),
                  _trial, "(trial N :context ID :say \"...\" [:replies (\"...\")] [:conflict KIND])"),
    "SESSION": Form(Seq((("id", Of((Number,), "a session number")),
                         ("opts", _Options({"context": NAME, "partner": NAME})),
                         ("commands", Many(_SESSION_COMMAND, least=1)))),
                    _session, "(session N :context ID [:partner NAME] (command \"...\" [:replies (\"...\")] "
                              "[:after seconds]) ...)"),
})
