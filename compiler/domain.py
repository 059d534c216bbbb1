"""Domain and protocol forms: their checks, and their lowering to the paper's chunk-types
(word, inner-eval, inner-etiquette-question, inner-where, turns-link) plus DOMAIN data."""
from __future__ import annotations

from collections import defaultdict
from typing import Any

from dsl import nodes as n
from dsl.errors import Span
from dsl.sexpr import Number, String, Symbol
from compiler.check import Report
from compiler.contract import check_contract, constant, requests
from compiler.scene_check import check_scene
from compiler.tables import Sources
from compiler.values import encode

# The paper's chunk-types, declared for a domain's model when it does not declare them itself.
# Each carries a slot or two beyond the paper's: a position's phrase, whether an evaluation
# is negotiable, what the robot says when a rule's anchor is not there yet, whether a place
# is the setting surface, and the chain a link belongs to (chains are started by name).
PAPER_TYPES: dict[str, tuple[str, ...]] = {
    "WORD": ("SYNTAX", "SENSE", "POS", "ACT", "PHRASE"),
    "INNER-EVAL": ("VERB", "OBJ1", "OBJ2", "RISK", "BENEFIT", "SYMB", "NEGOTIABLE"),
    "INNER-ETIQUETTE-QUESTION": ("POS", "OBJ1", "OBJ2", "SYMB", "ABSENT"),
    "INNER-WHERE": ("OBJ", "PLACE", "ON-SETTING"),
    "TURNS-LINK": ("INNER-TURN-1", "INNER-TURN-2", "KIND", "CUE", "CHAIN"),
    # The etiquette as a plan for a whole goal ("Set the table"): one step per object, the
    # anchor first, then each object after the one it is placed by.
    "PLAN-STEP": ("PLAN-FIRST", "PLAN-AFTER", "PLAN-OBJ", "PLAN-TEXT"),
}

# The word sound the middleware gives the audicon for a hearing the recogniser was not sure
# of: no spoken word has this form, so only the domain's UNCLEAR word chunk matches it.
UNCLEAR_SYNTAX = "?"
# What a pronoun of the vocabulary may stand for: the last object named, or the last place.
PRONOUN_SENSES = ("OBJECT", "PLACE")

# Generic spatial relations and how a sentence names them.
RELATION_PHRASES = {
    "ON": "on", "UNDER": "under", "OVER": "over", "NEAR": "near", "LEFT": "at the left of",
    "RIGHT": "at the right of", "UP": "up from", "DOWN": "down from", "TOP": "on top of",
}


def _of(files: list[n.ModelFile], kind: type) -> list:
    return [item for f in files for item in f.items if isinstance(item, kind)]


def first_at(first: Span, here: Span) -> str:
    return f"line {first.line}" if first.file == here.file else first.at()


def _declared(items: list, key, report: Report, what: str) -> dict[str, Any]:
    seen: dict[str, Any] = {}
    for item in items:
        name = key(item)
        if name.name in seen:
            report.error(name.span, f"duplicate {what} {name.text} (first at {first_at(seen[name.name].span, name.span)})")
        else:
            seen[name.name] = item
    return seen


def phrase(relation: str) -> str:
    return RELATION_PHRASES.get(relation, relation.lower())


def _sentence(obj: str, relation: str, anchor: str) -> str:
    return f"The {obj.lower()} has to stay {phrase(relation)} the {anchor.lower()}"


def _absent_sentence(obj: str, relation: str, anchor: str) -> str:
    """What the robot says when a rule's anchor is not on the table: the schema still gives the place."""
    return (f"The {anchor.lower()} is not there yet: I will put the {obj.lower()} {phrase(relation)} "
            f"the place of the {anchor.lower()}")


class DomainCheck:
    """Everything known about a domain's names, gathered once and checked against."""

    def __init__(self, files: list[n.ModelFile], report: Report):
        self.report = report
        self.objects = _declared(_of(files, n.ObjectDecl), lambda o: o.name, report, "object")
        self.surfaces = _declared(_of(files, n.Surface), lambda s: s.name, report, "surface")
        self.containers = _declared(_of(files, n.Container), lambda c: c.name, report, "container")
        self.scenes = _of(files, n.Scene)
        self.robots = _of(files, n.RobotLimits)
        self.words = [w for v in _of(files, n.Vocabulary) for w in v.words]
        self.contexts = _declared(_of(files, n.Context), lambda c: c.id, report, "context")
        self.chains = _declared(_of(files, n.Chain), lambda c: c.name, report, "chain")
        self.etiquette = _of(files, n.Etiquette)
        self.belongings = [b for bs in _of(files, n.Belongings) for b in bs.items]
        self.evaluations = _of(files, n.Evaluation)
        self.trials = _of(files, n.Trial)
        self.sessions = _of(files, n.Session)
        self.stop_words = [w for s in _of(files, n.StopWords) for w in s.words]
        self.tags = _of(files, n.Tag)
        self.references = _declared(_of(files, n.ReferenceResults), lambda r: r.block, report, "reference-results for")
        self.productions = [item for f in files for m in f.items if isinstance(m, n.Model)
                            for item in m.items if isinstance(item, n.Production)]

    def present(self) -> bool:
        return any((self.objects, self.surfaces, self.containers, self.scenes, self.robots, self.words, self.tags,
                    self.references, self.etiquette, self.evaluations,
                    self.chains, self.contexts, self.trials, self.sessions, self.stop_words))

    def nouns(self) -> set[str]:
        return {w.word.name for w in self.words if w.pos == "noun"}

    def things(self) -> set[str] | None:
        """Objects a rule may name: declared objects, else the vocabulary's nouns, else anything."""
        if self.objects:
            return set(self.objects)
        return self.nouns() or None

    def relations(self) -> set[str]:
        positions = {w.word.name for w in self.words if w.pos == "position"}
        return positions or set(RELATION_PHRASES)

    def run(self) -> None:
        self._tags()
        _declared(self.words, lambda w: w.word, self.report, "word in the vocabulary:")
        self._scene()
        check_scene(self)
        self._etiquette()
        self._evaluations()
        self._pronouns()
        self._belongings()
        self._chains()
        self._protocol()
        check_contract(self)

    def _tags(self) -> None:
        names = {p.name.name for p in self.productions}
        for tag in self.tags:
            for name in tag.productions:
                if name.name not in names:
                    self.report.error(name.span, f"tag {tag.tag.text} names an unknown production {name.text}")

    def _scene(self) -> None:
        for extra in self.robots[1:]:
            self.report.error(extra.span, f"a domain has one robot form (the first is at {first_at(self.robots[0].span, extra.span)})")
        for robot in self.robots[:1]:
            for key, value in robot.props.items():
                if value.value <= 0:
                    self.report.error(value.span, f"the robot's :{key} must be positive")
                elif key == "hearing-threshold" and value.value >= 1:
                    self.report.error(value.span, "the robot's :hearing-threshold is a confidence, below 1")
        for extra in self.scenes[1:]:
            self.report.error(extra.span, f"a domain has one scene (the first is at {first_at(self.scenes[0].span, extra.span)})")
        for scene in self.scenes[:1]:
            setting = scene.props["setting"]
            if setting.name not in self.surfaces:
                self.report.error(setting.span, f"the scene's setting {setting.text} is not a surface")
            for entry in scene.props["spacing"]:
                if entry["relation"].name not in RELATION_PHRASES:
                    self.report.error(entry["relation"].span, f"spacing for an unknown relation {entry['relation'].text}")
        for container in self.containers.values():
            on = container.props["on"]
            if on.name not in self.surfaces:
                self.report.error(on.span, f"container {container.name.text} stands on an unknown surface {on.text}")
        for obj in self.objects.values():
            on = obj.props.get("on")
            if on is not None and on.name not in self.surfaces and on.name not in self.containers:
                self.report.error(on.span, f"object {obj.name.text} starts on {on.text}, which is neither a surface "
                                           f"nor a container")
            mass = obj.props.get("mass")
            if isinstance(mass, Number) and not 0 < mass.value:
                self.report.error(mass.span, f"object {obj.name.text} needs a positive :mass")
            size = obj.props.get("size")
            if isinstance(size, list) and any(not isinstance(x, Number) or x.value <= 0 for x in size):
                self.report.error(obj.name.span, f"object {obj.name.text} needs positive sizes")

    def _thing(self, sym: Symbol, where: str) -> None:
        things = self.things()
        if things is not None and sym.name not in things:
            known = ", ".join(sorted(t.lower() for t in things))
            self.report.error(sym.span, f"{where} names an unknown object {sym.text} (known: {known})")

    def _etiquette(self) -> None:
        relations = self.relations()
        for etiquette in self.etiquette:
            if etiquette.anchor is not None:
                self._thing(etiquette.anchor, "the etiquette")
            placed: dict[str, n.EtiquetteRule] = {}
            for rule in etiquette.rules:
                self._thing(rule.obj, "an etiquette rule")
                self._thing(rule.anchor, "an etiquette rule")
                if rule.relation.name not in relations:
                    known = ", ".join(sorted(r.lower() for r in relations))
                    self.report.error(rule.relation.span, f"an etiquette rule names an unknown relation "
                                                          f"{rule.relation.text} (known: {known})")
                if rule.obj.name == rule.anchor.name:
                    self.report.error(rule.anchor.span, f"an etiquette rule places {rule.obj.text} relative to itself")
                if rule.obj.name in placed:
                    self.report.error(rule.obj.span, f"the etiquette places {rule.obj.text} twice "
                                                     f"(first at {first_at(placed[rule.obj.name].span, rule.span)})")
                placed[rule.obj.name] = rule

    def _belongings(self) -> None:
        owners = {w.sense.name for w in self.words if w.pos == "owner"}
        seen: set[str] = set()
        for item in self.belongings:
            self._thing(item.obj, "a belonging")
            if item.owner.name not in owners:
                self.report.error(item.owner.span, f"a belonging names an owner no owner word of the vocabulary has "
                                                   f"as its :sense: {item.owner.text}")
            if item.obj.name in seen:
                self.report.error(item.obj.span, f"the belongings give {item.obj.text} two owners")
            seen.add(item.obj.name)

    def _pronouns(self) -> None:
        for word in self.words:
            if word.pos == "pronoun" and word.sense.name not in PRONOUN_SENSES:
                self.report.error(word.sense.span, f"a pronoun stands for an object or a place (:sense object or "
                                                   f":sense place), not {word.sense.text}")

    def _evaluations(self) -> None:
        verbs = {w.word.name for w in self.words if w.pos == "verb"}
        nouns = self.nouns()
        for ev in self.evaluations:
            if verbs and ev.verb.name not in verbs:
                self.report.error(ev.verb.span, f"evaluation of an unknown verb {ev.verb.text}")
            for obj in (ev.obj1, ev.obj2):
                if obj is not None and nouns and obj.name not in nouns:
                    self.report.error(obj.span, f"evaluation names {obj.text}, which is not a noun of the vocabulary")
            for value in (ev.risk, ev.benefit):
                if isinstance(value, Number) and not 0 <= value.value <= 1:
                    self.report.error(value.span, "risk and benefit lie between 0 and 1")

    # ---- chains ----------------------------------------------------------------------------

    def after(self, chain: n.Chain) -> str | None:
        """The turn a chain follows: its :after turn, or the last turn of its :after chain."""
        if isinstance(chain.after, Symbol):
            named = self.chains.get(chain.after.name)
            return named.turns[-1].text.value if named is not None else None
        return chain.after.value if chain.after is not None else None

    def links(self) -> list[tuple[str, str, str, str | None, n.Chain, Span]]:
        """(from, to, kind of `to`, cue, chain, span) for every link the chains make, and the
        link from each evaluation's sentence to the chain it names."""
        out = []
        for chain in self.chains.values():
            previous = self.after(chain)
            cue = chain.on.name if chain.on is not None else None
            for turn in chain.turns:
                if previous is not None:
                    out.append((previous, turn.text.value, turn.kind, cue, chain, turn.span))
                previous, cue = turn.text.value, None
        for ev in self.evaluations:
            chain = self.chains.get(ev.chain.name) if ev.chain is not None else None
            if chain is not None:
                first = chain.turns[0]
                out.append((ev.say.value, first.text.value, first.kind, None, chain, ev.chain.span))
        return out

    def started(self) -> dict[str, Span]:
        """Chains that productions start by name (+retrieval> isa turns-link chain NAME)."""
        out: dict[str, Span] = {}
        for request in requests(self, "RETRIEVAL", "TURNS-LINK"):
            for test in request.tests:
                chain = constant(test) if test.slot.name == "CHAIN" else None
                if chain is not None:
                    out.setdefault(chain, test.value.span)
        return out

    def spoken(self) -> set[str]:
        """Turns that something other than a chain says: evaluations, etiquette, productions."""
        said = {ev.say.value for ev in self.evaluations}
        said |= {_sentence(r.obj.name, r.relation.name, r.anchor.name) for e in self.etiquette for r in e.rules}
        for production in self.productions:
            for action in production.rhs:
                for test in getattr(action, "tests", []) + getattr(action, "slots", []):
                    if isinstance(test.value, String):
                        said.add(test.value.value)
        return said

    def _chains(self) -> None:
        links = self.links()
        turns = {t.text.value for c in self.chains.values() for t in c.turns}
        targets = {to for _, to, *_ in links}
        spoken = self.spoken()
        started = self.started()
        for name, span in started.items():
            if name not in self.chains:
                self.report.error(span, f"a production starts chain {name.lower()}, which no chain defines")
        for ev in self.evaluations:
            if ev.chain is not None and ev.chain.name not in self.chains:
                self.report.error(ev.chain.span, f"evaluation names chain {ev.chain.text}, which no chain defines")
        for chain in self.chains.values():
            self._follows(chain, turns)
            first = chain.turns[0].text.value
            if chain.after is None and not chain.entry and chain.name.name not in started \
                    and first not in targets and first not in spoken:
                self.report.error(chain.turns[0].span, f"no chain reaches the turn {first!r}: nothing says it; "
                                                       f"start the chain with :entry t or :after a turn, or name "
                                                       f"it in an evaluation's :chain")
        self._cycles(links)

    def _follows(self, chain: n.Chain, turns: set[str]) -> None:
        after = chain.after
        if isinstance(after, Symbol):
            named = self.chains.get(after.name)
            if named is None:
                self.report.error(after.span, f"chain {chain.name.text} follows chain {after.text}, which is not defined")
            elif named.turns[-1].kind != "ask":
                self.report.error(after.span, f"chain {chain.name.text} follows chain {after.text}, which ends "
                                              f"without a question (ask \"...\"): no answer ever comes")
        elif after is not None and after.value not in turns:
            self.report.error(after.span, f"chain {chain.name.text} follows {after.value!r}, which no chain says")

    def _cycles(self, links) -> None:
        graph: dict[str, list[str]] = defaultdict(list)
        where: dict[tuple[str, str], Span] = {}
        for src, dst, _, _, _, span in links:
            graph[src].append(dst)
            where.setdefault((src, dst), span)
        for component in _strongly_connected(graph):
            nodes = set(component)
            closed = len(nodes) > 1 or any(v in graph[v] for v in nodes)
            exits = any(dst not in nodes for v in nodes for dst in graph[v])
            if closed and not exits:
                span = min(where[(v, d)] for v in nodes for d in graph[v] if (v, d) in where)
                loop = " -> ".join(repr(t) for t in sorted(nodes))
                self.report.error(span, f"these turns loop forever with no way out: {loop}")

    # ---- protocol --------------------------------------------------------------------------

    def _protocol(self) -> None:
        things = self.things()
        for context in self.contexts.values():
            for obj in context.table:
                if things is not None and obj.name not in things:
                    self.report.error(obj.span, f"context {context.id.text} puts an unknown object {obj.text} on the table")
            self._moves(context)
        seen: dict[Any, n.Trial] = {}
        for trial in self.trials:
            if trial.id.value in seen:
                self.report.error(trial.id.span, f"duplicate trial {trial.id.text} (first at {first_at(seen[trial.id.value].span, trial.span)})")
            seen[trial.id.value] = trial
            if trial.say is None:
                self.report.error(trial.span, f"trial {trial.id.text} has no :say (what the partner says to start it)")
            elif not trial.say.value.strip():
                self.report.error(trial.say.span, f"trial {trial.id.text} says nothing")
            self._known_context(f"trial {trial.id.text}", trial.span, trial.context)
        sessions: dict[Any, n.Session] = {}
        for session in self.sessions:
            what = f"session {session.id.text}"
            if session.id.value in sessions:
                self.report.error(session.id.span, f"duplicate {what} (first at "
                                                   f"{first_at(sessions[session.id.value].span, session.span)})")
            sessions[session.id.value] = session
            self._known_context(what, session.span, session.context)
            for command in session.commands:
                if not command.say.value.strip():
                    self.report.error(command.say.span, f"a command of {what} says nothing")
                if command.after is not None and command.after.value < 0:
                    self.report.error(command.after.span, f"{what}: :after must be seconds, 0 or more")

    def _moves(self, context: n.Context) -> None:
        """A move puts an object where the robot does not remember it: on the setting when the
        context has it elsewhere, back where it starts when the context has it on the setting."""
        setting = self.scenes[0].props["setting"].name if self.scenes else None
        moved: set[str] = set()
        for obj, place in context.moved:
            decl = self.objects.get(obj.name)
            if decl is None:
                self.report.error(obj.span, f"context {context.id.text} moves an unknown object {obj.text}")
                continue
            if obj.name in moved:
                self.report.error(obj.span, f"context {context.id.text} moves {obj.text} twice")
            moved.add(obj.name)
            start = decl.props["on"].name
            on_table = any(o.name == obj.name for o in context.table)
            wanted = start if on_table else setting
            if wanted is not None and place.name != wanted:
                where = "on the table" if on_table else "where it starts"
                self.report.error(place.span, f"context {context.id.text} has {obj.text} {where}: the partner can "
                                              f"move it to {wanted.lower()} only, not {place.text}")

    def _known_context(self, what: str, span: Span, context: Symbol | None) -> None:
        if context is None:
            self.report.error(span, f"{what} has no :context")
        elif context.name not in self.contexts:
            known = ", ".join(sorted(self.contexts)) or "none defined"
            self.report.error(context.span, f"{what} names an unknown context {context.text} (known: {known})")


def _strongly_connected(graph: dict[str, list[str]]) -> list[list[str]]:
    """Tarjan's algorithm, iterative, in a deterministic order."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    on_stack: set[str] = set()
    stack: list[str] = []
    out: list[list[str]] = []
    counter = 0
    nodes = sorted(set(graph) | {d for ds in graph.values() for d in ds})
    for root in nodes:
        if root in index:
            continue
        work = [(root, 0)]
        while work:
            v, i = work.pop()
            if i == 0:
                index[v] = low[v] = counter
                counter += 1
                stack.append(v)
                on_stack.add(v)
            successors = graph.get(v, [])
            if i < len(successors):
                work.append((v, i + 1))
                w = successors[i]
                if w not in index:
                    work.append((w, 0))
                elif w in on_stack:
                    low[v] = min(low[v], index[w])
                continue
            if low[v] == index[v]:
                component = []
                while True:
                    w = stack.pop()
                    on_stack.discard(w)
                    component.append(w)
                    if w == v:
                        break
                out.append(component)
            if work:
                parent = work[-1][0]
                low[parent] = min(low[parent], low[v])
    return out


# ---- lowering -------------------------------------------------------------------------------

def _value(datum) -> Any:
    if isinstance(datum, list):
        return tuple(encode(x) for x in datum)
    return encode(datum)


def _at(span: Span) -> str:
    """A DSL position for messages the runtime prints about this item (file:line:col)."""
    return f"{span.file}:{span.line}:{span.column}"


def _chunk(name: str, type_: str, slots: dict[str, Any], span: Span, sources: Sources) -> dict:
    return {"name": name, "type": type_, "slots": tuple(slots.items()), "loc": sources.loc(span)}


def _plan(check: DomainCheck) -> list[tuple[str, Span]]:
    """The objects in the order a whole setting is laid: the etiquette's anchor, then, in the
    rules' order, each object whose anchor is laid already (one whose anchor never is, last)."""
    rules = [r for e in check.etiquette for r in e.rules]
    anchor = next((e.anchor for e in check.etiquette if e.anchor is not None), None)
    order: list[tuple[str, Span]] = [(anchor.name, anchor.span)] if anchor is not None else []
    laid = {name for name, _ in order}
    waiting = list(rules)
    while waiting:
        ready = [r for r in waiting if r.anchor.name in laid] or waiting[:1]
        rule = ready[0]
        waiting.remove(rule)
        if rule.obj.name not in laid:
            order.append((rule.obj.name, rule.span))
            laid.add(rule.obj.name)
    return order


def _word_phrase(word: n.Word) -> tuple[str, str] | None:
    """What the robot says for a word in its own sentences: a position's phrase, an owner's sense."""
    if word.pos == "position":
        return ("str", phrase(word.sense.name))
    if word.pos == "owner":
        return ("str", word.sense.text.lower())
    return None


def lower_domain(check: DomainCheck, sources: Sources) -> tuple[list[dict], dict[str, Any] | None]:
    """The chunks a domain adds to declarative memory, and its DOMAIN data (None if none)."""
    chunks: list[dict] = []
    if check.words:
        chunks.append(_chunk("WORD-UNCLEAR-HEARING", "WORD", {"SYNTAX": ("str", UNCLEAR_SYNTAX), "POS": "UNCLEAR"},
                             check.words[0].span, sources))
    for word in check.words:
        if word.pos == "pronoun":  # resolved to the words it stands for before the model hears them
            continue
        chunks.append(_chunk(f"WORD-{word.word.name}", "WORD", {
            "SYNTAX": ("str", word.word.text.lower()), "SENSE": word.sense.name, "POS": word.pos.upper(),
            "ACT": word.act.name if word.act else None,
            "PHRASE": _word_phrase(word)}, word.span, sources))
    for etiquette in check.etiquette:
        for rule in etiquette.rules:
            obj, relation, anchor = rule.obj.name, rule.relation.name, rule.anchor.name
            chunks.append(_chunk(f"ETIQUETTE-{obj}", "INNER-ETIQUETTE-QUESTION", {
                "POS": relation, "OBJ1": obj, "OBJ2": anchor, "SYMB": ("str", _sentence(obj, relation, anchor)),
                "ABSENT": ("str", _absent_sentence(obj, relation, anchor))}, rule.span, sources))
    for item in check.belongings:
        chunks.append(_chunk(f"BELONGS-{item.obj.name}", "BELONGING", {
            "THING": item.obj.name, "OWNER": item.owner.name, "PHRASE": ("str", item.owner.text.lower())},
            item.span, sources))
    previous = None
    for obj, span in _plan(check):
        chunks.append(_chunk(f"PLAN-{obj}", "PLAN-STEP", {
            "PLAN-FIRST": True if previous is None else None, "PLAN-AFTER": previous, "PLAN-OBJ": obj,
            "PLAN-TEXT": ("str", obj.lower())}, span, sources))
        previous = obj
    for i, ev in enumerate(check.evaluations):
        chunks.append(_chunk(f"EVAL-{i}", "INNER-EVAL", {
            "VERB": ev.verb.name, "OBJ1": ev.obj1.name, "OBJ2": ev.obj2.name if ev.obj2 else None,
            "RISK": encode(ev.risk), "BENEFIT": encode(ev.benefit), "SYMB": ("str", ev.say.value),
            "NEGOTIABLE": True if ev.negotiable else None}, ev.span, sources))
    for name, chain in check.chains.items():
        first = chain.turns[0]
        chunks.append(_chunk(f"START-{name}", "TURNS-LINK", {
            "INNER-TURN-2": ("str", first.text.value), "KIND": first.kind.upper(), "CHAIN": name}, first.span, sources))
    for i, (src, dst, kind, cue, chain, span) in enumerate(check.links()):
        chunks.append(_chunk(f"LINK-{i}", "TURNS-LINK", {
            "INNER-TURN-1": ("str", src), "INNER-TURN-2": ("str", dst), "KIND": kind.upper(), "CUE": cue,
            "CHAIN": chain.name.name}, span, sources))
    has_domain = any((check.objects, check.surfaces, check.words, check.etiquette, check.evaluations,
                      check.chains, check.contexts, check.trials, check.sessions))
    if not has_domain:
        return chunks, None
    anchor = next((e.anchor.name for e in check.etiquette if e.anchor is not None), None)
    props = lambda node: {k: _value(v) for k, v in node.props.items()} | {"loc": sources.loc(node.span),
                                                                           "source": _at(node.span)}
    scene = None
    if check.scenes:
        first = check.scenes[0]
        scene = {k: _value(v) for k, v in first.props.items() if k != "spacing"}
        scene["spacing"] = {e["relation"].name: e["distance"].value for e in first.props["spacing"]}
        scene["loc"] = sources.loc(first.span)
    domain = {
        "robot": {k: v.value for k, v in check.robots[0].props.items()} if check.robots else {},
        "scene": scene,
        "surfaces": {name: props(s) for name, s in check.surfaces.items()},
        "containers": {name: props(c) for name, c in check.containers.items()},
        "objects": {name: props(o) for name, o in check.objects.items()},
        "vocabulary": {w.word.name: {"pos": w.pos.upper(), "sense": w.sense.name, "act": w.act.name if w.act else None}
                       for w in check.words},
        "stop_words": tuple(sorted({w.name for w in check.stop_words})),
        "belongings": {b.obj.name: b.owner.name for b in check.belongings},
        "etiquette": {"anchor": anchor, "rules": tuple((r.obj.name, r.relation.name, r.anchor.name)
                                                       for e in check.etiquette for r in e.rules),
                      "sources": {r.obj.name: _at(r.span) for e in check.etiquette for r in e.rules}},
        "contexts": {name: {"state": c.state.name, "table": tuple(o.name for o in c.table), "loc": sources.loc(c.span),
                            "source": _at(c.span),
                            **({"moved": tuple((o.name, p.name) for o, p in c.moved)} if c.moved else {})}
                     for name, c in check.contexts.items()},
        "trials": tuple({"id": t.id.value, "context": t.context.name if t.context else None,
                         "say": t.say.value if t.say else None, "replies": tuple(r.value for r in t.replies),
                         "conflict": t.conflict.name if t.conflict else None, "loc": sources.loc(t.span)}
                        for t in check.trials),
        "sessions": tuple({"id": s.id.value, "context": s.context.name if s.context else None,
                           "partner": s.partner.name if s.partner else None,
                           "commands": tuple({"say": c.say.value, "replies": tuple(r.value for r in c.replies),
                                              "after": c.after.value if c.after is not None else 0}
                                             for c in s.commands), "loc": sources.loc(s.span)}
                          for s in check.sessions),
        "references": {block: {k: v.value for k, v in r.figures.items()} for block, r in check.references.items()},
        "evaluations": tuple({"verb": ev.verb.name, "obj1": ev.obj1.name, "obj2": ev.obj2.name if ev.obj2 else None,
                              "risk": ev.risk.value, "benefit": ev.benefit.value, "negotiable": ev.negotiable}
                             for ev in check.evaluations),
        "tags": {t: tuple(sorted({p.name for tag in check.tags if tag.tag.name == t for p in tag.productions}))
                 for t in ("INNER-SPEECH", "CONFLICT", "DECISION")},
        "chains": {name: {"entry": c.entry, "after": check.after(c),
                          "on": c.on.name if c.on else None,
                          "turns": tuple((t.kind.upper(), t.text.value) for t in c.turns), "loc": sources.loc(c.span)}
                   for name, c in check.chains.items()},
    }
    return chunks, domain
