"""The shape of every table, as docs/tables.md describes it.

Tables stay plain dicts and tuples — a generated module holds only literals — so these are
TypedDicts: the type checker holds both sides to one shape at no cost when the engine runs.
The kinds of conditions and actions are closed sets; each stage that handles them keeps one
handler per kind in a table keyed by these enums, and a test checks that none is missing.
"""
from __future__ import annotations

from enum import StrEnum
from typing import Any, NotRequired, TypeAlias, TypedDict

# (index into SOURCES, line); None where the compiler made the thing itself
Loc: TypeAlias = tuple[int, int]
# (op, slot, value): op is one of = - < > <= >=, value a constant or ("var", NAME)
SlotTest: TypeAlias = tuple[str, str, Any]
SlotValue: TypeAlias = tuple[str, Any]


class ConditionKind(StrEnum):
    MATCH = "match"
    QUERY = "query"
    EVAL = "eval"
    BIND = "bind"


class ActionKind(StrEnum):
    MODIFY = "modify"
    REQUEST = "request"
    REQUEST_CHUNK = "request-chunk"
    CLEAR = "clear"
    OVERWRITE = "overwrite"
    MOD_REQUEST = "mod-request"
    OUTPUT = "output"
    EVAL = "eval"
    BIND = "bind"
    STOP = "stop"


class CommandName(StrEnum):
    SGP = "sgp"
    ADD_DM = "add-dm"
    DEFINE_CHUNKS = "define-chunks"
    GOAL_FOCUS = "goal-focus"
    SET_BUFFER_CHUNK = "set-buffer-chunk"
    SCHEDULE_EVENT = "schedule-event"
    LISP = "lisp"
    INSTALL_DEVICE = "install-device"
    SET_BASE_LEVELS = "set-base-levels"
    SET_ALL_BASE_LEVELS = "set-all-base-levels"
    SET_SIMILARITIES = "set-similarities"
    SPP = "spp"
    ADD_VISICON_FEATURES = "add-visicon-features"
    SET_VISLOC_DEFAULT = "set-visloc-default"
    DELETE_ALL_VISICON_FEATURES = "delete-all-visicon-features"


class ChunkTypeTable(TypedDict):
    slots: tuple[str, ...]
    defaults: tuple[SlotValue, ...]
    parent: str | None
    loc: Loc | None


class ChunkTable(TypedDict):
    name: str
    type: str | None
    slots: tuple[SlotValue, ...]
    loc: Loc | None


class Condition(TypedDict, total=False):
    """One LHS item; `kind` says which of the other keys it has (docs/tables.md)."""

    kind: str
    buffer: str
    isa: str | None
    tests: tuple[SlotTest, ...]
    var: str
    expr: Any
    safe: bool  # written !safe-eval! / !safe-bind! (only then present)
    loc: Loc


class Action(TypedDict, total=False):
    """One RHS item; `kind` says which of the other keys it has (docs/tables.md)."""

    kind: str
    buffer: str
    isa: str | None
    tests: tuple[SlotTest, ...]
    slots: tuple[SlotValue, ...]
    chunk: Any
    args: Any
    var: str
    expr: Any
    safe: bool
    loc: Loc


class ProductionTable(TypedDict):
    name: str
    loc: Loc
    doc: str | None
    lhs: tuple[Condition, ...]
    rhs: tuple[Action, ...]


# (name, args, loc): args as the command's row of docs/tables.md says
Command: TypeAlias = tuple[str, Any, Loc | None]


class SceneTable(TypedDict, total=False):
    setting: str
    loc: Loc
    spacing: dict[str, float]


class ContextTable(TypedDict):
    state: str
    table: tuple[str, ...]
    loc: Loc
    source: str
    # only where the context moves something: (object, place) in the body's scene
    moved: NotRequired[tuple[tuple[str, str], ...]]


class TrialTable(TypedDict):
    id: int
    context: str | None
    say: str | None
    replies: tuple[str, ...]
    conflict: str | None
    loc: Loc


class EtiquetteTable(TypedDict):
    anchor: str | None
    rules: tuple[tuple[str, str, str], ...]
    sources: dict[str, str]


class ChainTable(TypedDict):
    entry: bool
    after: str | None
    on: str | None
    turns: tuple[tuple[str, str], ...]
    loc: Loc


class DomainTable(TypedDict):
    """The domain's data for the runtime. Places and objects keep the properties their DSL
    form gave (size, at, on, mass, colour, shape ...) plus `loc` and `source`."""

    robot: dict[str, Any]
    scene: dict[str, Any] | None
    surfaces: dict[str, dict[str, Any]]
    containers: dict[str, dict[str, Any]]
    objects: dict[str, dict[str, Any]]
    vocabulary: dict[str, dict[str, Any]]
    stop_words: tuple[str, ...]
    etiquette: EtiquetteTable
    contexts: dict[str, ContextTable]
    trials: tuple[TrialTable, ...]
    references: dict[str, dict[str, Any]]
    evaluations: tuple[dict[str, Any], ...]
    tags: dict[str, tuple[str, ...]]
    chains: dict[str, ChainTable]


class Tables(TypedDict):
    FORMAT: int
    COMPILER_VERSION: str
    SOURCE_HASH: str
    SOURCES: tuple[str, ...]
    MODEL_NAME: str | None
    CHUNK_TYPES: dict[str, ChunkTypeTable]
    PRODUCTIONS: tuple[ProductionTable, ...]
    COMMANDS: tuple[Command, ...]
    DOMAIN: DomainTable | None
    # the files' top-level Lisp (defun, defvar, setq ...) as (expression, loc), run at reset
    LISP: tuple[tuple[Any, Loc], ...]


# The names a generated module defines, in the order it writes them.
TABLE_NAMES = ("FORMAT", "COMPILER_VERSION", "SOURCE_HASH", "SOURCES", "MODEL_NAME", "CHUNK_TYPES",
               "PRODUCTIONS", "COMMANDS", "DOMAIN", "LISP")
