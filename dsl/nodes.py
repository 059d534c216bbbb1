"""The model AST: what a DSL file means, each node with the span it came from.

Values inside nodes stay reader data (dsl.sexpr) so that every slot value, variable and
expression still knows its position; the compiler encodes them.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import ClassVar

from dsl.errors import Span
from dsl.sexpr import Datum, Number, SList, String, Symbol


@dataclass
class Node:
    span: Span


# ---- ACT-R model commands -------------------------------------------------------------

@dataclass
class SlotSpec(Node):
    name: Symbol
    default: Datum | None = None


@dataclass
class ChunkType(Node):
    name: Symbol
    parent: Symbol | None
    slots: list[SlotSpec]


@dataclass
class SlotValue(Node):
    slot: Symbol
    value: Datum


@dataclass
class ChunkDef(Node):
    name: Symbol | None
    isa: Symbol | None
    slots: list[SlotValue]


@dataclass
class AddDm(Node):
    chunks: list[ChunkDef]


@dataclass
class DefineChunks(Node):
    chunks: list[ChunkDef]


@dataclass
class Param(Node):
    name: Symbol
    value: Datum


@dataclass
class Sgp(Node):
    params: list[Param]


@dataclass
class Spp(Node):
    productions: list[Symbol]
    params: list[Param]


@dataclass
class GoalFocus(Node):
    chunk: Symbol


@dataclass
class SetBufferChunk(Node):
    """`(set-buffer-chunk 'buffer chunk)` and `(goal-focus-fct chunk)` (focus): the chunk named,
    or one made on the spot from `define` as `(car (define-chunks spec))` or a `'(slot value ...)`
    spec makes it."""

    buffer: Symbol
    chunk: Symbol | None
    define: ChunkDef | None
    focus: bool


@dataclass
class DeclareBufferUsage(Node):
    """`(declare-buffer-usage buffer type slot ...)`: slots the model's code, not its productions,
    puts in the buffer; ACT-R uses it only for its style warnings."""

    buffer: Symbol
    type: Symbol
    slots: list[Symbol]


@dataclass
class ModelCall(Node):
    """A Lisp call of an ACT-R command of the model's modules, `(install-device '("motor"
    "keyboard"))`, made where it stands among the model's commands."""

    datum: SList


@dataclass
class ScheduleEvent(Node):
    """`(schedule-event time action :params '(...) :module 'm :priority p :output o :details "..."
    :time-in-ms t :maintenance t)`: `action` a string naming a command or 'a-defun."""

    time: Number
    action: String | Symbol
    params: SList | None
    module: str  # the trace's module column
    priority: int | float | str  # a number, or "MAX" / "MIN"
    output: str | None  # LOW MEDIUM HIGH, None for no trace line
    details: str | None
    time_in_ms: bool
    maintenance: bool


@dataclass
class VisiconFeatures(Node):
    """(add-visicon-features '(slot value ...) ...): each feature a quoted slot/value list."""

    features: list[SList]


@dataclass
class SetVislocDefault(Node):
    """(set-visloc-default {modifier} slot value ...), the spec vision stuffs its buffer by."""

    tests: list[SlotTest]


@dataclass
class DeleteAllVisiconFeatures(Node):
    pass


@dataclass
class InstallDevice(Node):
    devices: list[String]


@dataclass
class BaseLevel(Node):
    chunk: Symbol
    value: Datum
    creation: Datum | None


@dataclass
class SetBaseLevels(Node):
    entries: list[BaseLevel]


@dataclass
class SetAllBaseLevels(Node):
    value: Datum
    creation: Datum | None


@dataclass
class Similarity(Node):
    a: Symbol
    b: Symbol
    value: Datum


@dataclass
class SetSimilarities(Node):
    entries: list[Similarity]


def defined_chunks(item: AddDm | DefineChunks | SetBufferChunk) -> list[ChunkDef]:
    """The chunks a model command defines: add-dm's and define-chunks' own, or the one a
    set-buffer-chunk or goal-focus-fct makes on the spot."""
    if isinstance(item, SetBufferChunk):
        return [] if item.define is None else [item.define]
    return item.chunks


# ---- productions ----------------------------------------------------------------------

@dataclass
class SlotTest(Node):
    op: str  # = - < > <= >=
    slot: Symbol
    value: Datum


@dataclass
class BufferTest(Node):
    buffer: Symbol
    isa: Symbol | None
    tests: list[SlotTest]


@dataclass
class BufferQuery(Node):
    buffer: Symbol
    tests: list[SlotTest]


@dataclass
class EvalForm(Node):
    expr: Datum
    safe: bool = False  # written !safe-eval!
    marker: ClassVar[str] = "!eval!"


@dataclass
class BindForm(Node):
    var: Symbol
    expr: Datum
    safe: bool = False  # written !safe-bind!
    marker: ClassVar[str] = "!bind!"


@dataclass
class Modify(Node):
    buffer: Symbol
    slots: list[SlotTest]
    marker: ClassVar[str] = "="


@dataclass
class Request(Node):
    marker: ClassVar[str] = "+"
    buffer: Symbol
    isa: Symbol | None
    tests: list[SlotTest]
    chunk: Symbol | None = None
    outputs: list["Output"] = field(default_factory=list)


@dataclass
class Clear(Node):
    buffer: Symbol
    marker: ClassVar[str] = "-"


@dataclass
class Overwrite(Node):
    marker: ClassVar[str] = "@"
    buffer: Symbol
    slots: list[SlotTest]
    chunk: Symbol | None = None


@dataclass
class ModRequest(Node):
    """`*buffer> slot value ...`: a modification request, which the buffer's module carries out."""
    buffer: Symbol
    slots: list[SlotTest]
    marker: ClassVar[str] = "*"


@dataclass
class Output(Node):
    value: Datum


@dataclass
class Stop(Node):
    pass


# Every kind of item a production's sides hold; each stage has one handler for each of them.
CONDITIONS: tuple[type[Node], ...] = (BufferTest, BufferQuery, EvalForm, BindForm)
ACTIONS: tuple[type[Node], ...] = (Modify, Request, Clear, Overwrite, ModRequest, Output, EvalForm, BindForm, Stop)


@dataclass
class Production(Node):
    name: Symbol
    doc: String | None
    lhs: list[Node]
    rhs: list[Node]


# ---- files and models -----------------------------------------------------------------

@dataclass
class Model(Node):
    name: Symbol
    items: list[Node]
    extends: Symbol | None = None  # a library model this one builds on: (:extends NAME)


@dataclass
class ClearAll(Node):
    pass


@dataclass
class Skipped(Node):
    """A top-level Lisp form outside any model that ACT-R files carry (defun, load ...)."""

    what: str


@dataclass
class LispForm(Node):
    """A top-level Lisp form (defun, setq, defvar ...) that ACT-R's load evaluates in file order."""

    datum: SList


@dataclass
class ModelFile(Node):
    path: str
    items: list[Node]  # top level: ClearAll, Model, domain and protocol forms, LispForm, Skipped


# ---- domain forms -------------------------------------------------------------------------

@dataclass
class Surface(Node):
    name: Symbol
    props: dict[str, Datum]


@dataclass
class Container(Node):
    name: Symbol
    props: dict[str, Datum]


@dataclass
class Scene(Node):
    props: dict[str, Datum]


@dataclass
class RobotLimits(Node):
    """What the robot's hand can hold, which its body enforces."""

    props: dict[str, Datum]


@dataclass
class ObjectDecl(Node):
    name: Symbol
    props: dict[str, Datum]


@dataclass
class Word(Node):
    word: Symbol
    pos: str  # verb | noun | position | answer | pronoun | owner
    sense: Symbol
    act: Symbol | None


@dataclass
class Vocabulary(Node):
    words: list[Word]


@dataclass
class StopWords(Node):
    words: list[Symbol]


@dataclass
class EtiquetteRule(Node):
    obj: Symbol
    relation: Symbol
    anchor: Symbol


@dataclass
class Belonging(Node):
    obj: Symbol
    owner: Symbol  # the sense of an owner word of the vocabulary


@dataclass
class Belongings(Node):
    """Whose things are, as the designer knows it; a partner may teach more (an owner word)."""
    items: list[Belonging]


@dataclass
class Etiquette(Node):
    anchor: Symbol | None
    rules: list[EtiquetteRule]


@dataclass
class Evaluation(Node):
    verb: Symbol
    obj1: Symbol
    obj2: Symbol | None
    risk: Datum
    benefit: Datum
    say: String
    negotiable: bool = False  # the partner's consent makes the action acceptable
    chain: Symbol | None = None  # the chain that goes on from the sentence said


@dataclass
class Turn(Node):
    text: String
    kind: str  # inner | say | ask


@dataclass
class Chain(Node):
    name: Symbol
    entry: bool
    after: String | Symbol | None  # a turn, or a chain (its last turn, a question)
    on: Symbol | None
    turns: list[Turn]


@dataclass
class Tag(Node):
    tag: Symbol
    productions: list[Symbol]


@dataclass
class ReferenceResults(Node):
    """Published figures to report beside a domain's own (the block is with or without inner speech)."""

    block: Symbol
    figures: dict[str, Datum]


# ---- protocol forms -----------------------------------------------------------------------

@dataclass
class Context(Node):
    id: Symbol
    state: Symbol
    table: list[Symbol]
    # what the partner moved before the trial, in the body's scene only: (object, place)
    moved: list[tuple[Symbol, Symbol]] = field(default_factory=list)


@dataclass
class Trial(Node):
    id: Number
    context: Symbol | None
    say: String | None
    replies: list[String]
    conflict: Symbol | None


@dataclass
class SessionCommand(Node):
    say: String
    replies: list[String]
    after: Number | None  # model seconds of pause before it


@dataclass
class Session(Node):
    """One context, then a sequence of commands and replies, in one world and one mind."""
    id: Number
    context: Symbol | None
    partner: Symbol | None
    commands: list[SessionCommand]
