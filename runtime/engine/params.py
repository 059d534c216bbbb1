"""The `sgp` parameters, with ACT-R 7.27's defaults, and their checks.

Values use the table encoding: `True` is T, `None` is NIL, symbols are upper-case `str`.
Each module declares the parameters it owns (`Module.parameters`); the core ones are here.
An unknown name or a value of the wrong kind is a `ParameterError` that names the parameter.
"""
from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import Any


from runtime.engine.errors import ParameterError


def _is_number(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def number(v: Any) -> bool:
    return _is_number(v)


def number_or_nil(v: Any) -> bool:
    return v is None or _is_number(v)


def t_or_nil(v: Any) -> bool:
    return v is None or v is True


def non_negative(v: Any) -> bool:
    return _is_number(v) and v >= 0


def positive(v: Any) -> bool:
    return _is_number(v) and v > 0


def positive_int(v: Any) -> bool:
    return isinstance(v, int) and not isinstance(v, bool) and v > 0


def optimized_learning(v: Any) -> bool:
    return t_or_nil(v) or positive_int(v)


def detail(v: Any) -> bool:
    return v in ("LOW", "MEDIUM", "HIGH")


def trace_level(v: Any) -> bool:
    return v is None or v is True or detail(v)


def symbols(v: Any) -> bool:
    if v is None or isinstance(v, str):
        return True
    return isinstance(v, tuple) and len(v) == 2 and v[0] == "list" and all(isinstance(x, str) for x in v[1])


def anything(v: Any) -> bool:
    return True


def function_or_nil(v: Any) -> bool:
    """A hook: NIL, a string naming a command (of a client, say), or a symbol naming a model's function."""
    return v is None or (isinstance(v, str) and v != "T") or (isinstance(v, tuple) and len(v) == 2 and v[0] == "str")


def t_nil_or_int(v: Any) -> bool:
    return t_or_nil(v) or (isinstance(v, int) and not isinstance(v, bool))


def seed_pair(v: Any) -> bool:
    """`:seed (seed count)`: two non-negative integers."""
    return (isinstance(v, tuple) and len(v) == 2 and v[0] == "list" and len(v[1]) == 2
            and all(isinstance(x, int) and not isinstance(x, bool) and x >= 0 for x in v[1]))


_WHAT: dict[Callable[[Any], bool], str] = {number: "a number", number_or_nil: "a number or NIL", t_or_nil: "T or NIL",
         non_negative: "a non-negative number", positive: "a positive number", positive_int: "a positive integer",
         optimized_learning: "T, NIL or a positive integer", detail: "LOW, MEDIUM or HIGH",
         trace_level: "T, NIL, HIGH, MEDIUM or LOW",
         symbols: "a symbol or a list of symbols", anything: "any value",
         seed_pair: "a list of two non-negative integers", t_nil_or_int: "T, NIL or an integer",
         function_or_nil: "a function, string naming a command, or nil"}


@dataclass(frozen=True)
class Parameter:
    name: str  # upper case with the colon, as in the tables: ":ESC"
    default: Any
    check: Callable[[Any], bool] = anything
    doc: str = ""


CORE: tuple[Parameter, ...] = (
    # general
    Parameter(":ESC", None, t_or_nil, "enable subsymbolic computations"),
    Parameter(":V", True, t_or_nil, "print the trace"),
    Parameter(":TRACE-DETAIL", "MEDIUM", detail, "which events the trace shows"),
    Parameter(":SEED", None, seed_pair, "(seed count): seed the generator as ACT-R does, then discard count draws"),
    Parameter(":MODEL-WARNINGS", True, t_or_nil),
    Parameter(":STYLE-WARNINGS", True, t_or_nil),
    Parameter(":CMDT", None, anything),
    Parameter(":TRACE-FILTER", None, anything),
    Parameter(":RANDOMIZE-TIME", None, t_nil_or_int, "n (T: 3): the times it varies are uniform in t ± t/n"),
    Parameter(":SHOW-FOCUS", None, anything),
    Parameter(":NEEDS-MOUSE", None, anything),
    # procedural
    Parameter(":DAT", 0.05, non_negative, "default action time of a production"),
    Parameter(":ER", None, t_or_nil, "random choice among equal utilities"),
    Parameter(":EGS", 0.0, non_negative, "utility noise s"),
    Parameter(":UL", None, t_or_nil, "utility learning"),
    Parameter(":ALPHA", 0.2, number, "utility learning rate"),
    Parameter(":IU", 0.0, number, "initial utility of user-defined productions"),
    Parameter(":NU", 0.0, number, "initial utility of learned productions"),
    Parameter(":UT", None, number_or_nil, "utility threshold"),
    # the goal module's reset puts the goal buffer here in ACT-R 7.27
    Parameter(":DO-NOT-HARVEST", "GOAL", symbols, "buffers that strict harvesting leaves alone"),
    # … and the goal and declarative modules' resets put their buffers here
    Parameter(":DO-NOT-QUERY", ("list", ("GOAL", "RETRIEVAL")), symbols,
              "buffers a request to which adds no implicit ?buffer> state free"),
    Parameter(":CRT", None, t_or_nil),
    Parameter(":CST", None, t_or_nil, "the conflict-set trace"),
    Parameter(":LHST", True, t_or_nil),
    Parameter(":RHST", True, t_or_nil),
    Parameter(":VPFT", None, t_or_nil, "vary production firing times by :randomize-time"),
    Parameter(":UTRACE", None, t_or_nil),
    Parameter(":ULT", None, t_or_nil, "the utility-learning trace"),
    Parameter(":PPM", None, number_or_nil, "partial matching of productions: nil (off) or the mismatch penalty's scale"),
    # production compilation
    Parameter(":EPL", None, t_or_nil, "production compilation"),
    Parameter(":PCT", None, t_or_nil, "the production-compilation trace"),
    Parameter(":TT", 2.0, positive, "the longest time between two productions that are composed"),
    # declarative
    Parameter(":LF", 1.0, non_negative, "latency factor F"),
    Parameter(":LE", 1.0, non_negative, "latency exponent f"),
    Parameter(":RT", 0.0, number, "retrieval threshold"),
    Parameter(":BLL", None, number_or_nil, "base-level decay d"),
    Parameter(":OL", True, optimized_learning, "optimized learning"),
    Parameter(":BLC", 0.0, number, "base-level constant"),
    Parameter(":MAS", None, number_or_nil, "maximum associative strength S"),
    Parameter(":MP", None, number_or_nil, "mismatch penalty"),
    Parameter(":MD", -1.0, number, "maximum difference (similarity of different chunks)"),
    Parameter(":MS", 0.0, number, "maximum similarity (of a chunk with itself)"),
    Parameter(":SIM-HOOK", None, function_or_nil, "a function of two values giving their similarity, or none"),
    Parameter(":CACHE-SIM-HOOK-RESULTS", None, t_or_nil, "call the similarity hook once per pair of values"),
    Parameter(":ANS", None, number_or_nil, "transient activation noise s"),
    Parameter(":PAS", None, number_or_nil, "permanent activation noise s"),
    Parameter(":DECLARATIVE-NUM-FINSTS", 4, positive_int, "how many chunks are marked recently retrieved"),
    Parameter(":DECLARATIVE-FINST-SPAN", 3.0, non_negative, "how long a chunk stays recently retrieved"),
    Parameter(":ACT", None, trace_level, "the activation trace: t, high, medium, low or nil"),
    Parameter(":SACT", None, anything),
    Parameter(":NCNAR", True, anything),
    Parameter(":DCNN", True, anything),
    # source activation of the core buffers
    Parameter(":GA", 0.0, number, "goal buffer source activation W"),
    Parameter(":IMAGINAL-ACTIVATION", 1.0, number, "imaginal buffer source activation W"),
    Parameter(":RETRIEVAL-ACTIVATION", 0.0, number, "retrieval buffer source activation W"),
    # imaginal
    Parameter(":IMAGINAL-DELAY", 0.2, non_negative, "time to create an imaginal chunk"),
    Parameter(":VIDT", None, t_or_nil, "vary the imaginal delay by :randomize-time"),
)


class Parameters:
    """The current values of one model, checked against the declared parameters."""

    def __init__(self, declared: Iterable[Parameter] = CORE) -> None:
        self._declared: dict[str, Parameter] = {}
        self.values: dict[str, Any] = {}
        self.declare(declared)

    def declare(self, params: Iterable[Parameter]) -> None:
        for p in params:
            if p.name in self._declared:
                raise ParameterError(f"parameter {p.name} is declared twice")
            self._declared[p.name] = p
            self.values[p.name] = p.default

    def reset(self) -> None:
        # in place: modules may hold on to this dict
        self.values.clear()
        self.values.update((name, p.default) for name, p in self._declared.items())

    def __getitem__(self, name: str) -> Any:
        return self.values[name]

    def __contains__(self, name: str) -> bool:
        return name in self._declared

    def set(self, name: str, value: Any) -> None:
        key = name.upper()
        p = self._declared.get(key)
        if p is None:
            raise ParameterError(f"unknown parameter {key}")
        if not p.check(value):
            raise ParameterError(f"parameter {key} must be {_WHAT.get(p.check, 'valid')}, not {_show(value)}")
        if key in _ADDITIVE and value is not None:
            value = _added(self.values[key], value)
        self.values[key] = value

    def names(self) -> list[str]:
        return sorted(self._declared)


# ACT-R's hook-style lists: a value adds to the list, NIL empties it
_ADDITIVE = frozenset({":DO-NOT-HARVEST", ":DO-NOT-QUERY"})


def _added(old: Any, new: Any) -> Any:
    items = [] if old is None else [old] if isinstance(old, str) else list(old[1])
    for item in [new] if isinstance(new, str) else new[1]:
        if item not in items:
            items.append(item)
    return items[0] if len(items) == 1 else ("list", tuple(items))


def _show(value: Any) -> str:
    if value is None:
        return "NIL"
    if value is True:
        return "T"
    if isinstance(value, tuple) and len(value) == 2 and value[0] == "str":
        return f'"{value[1]}"'
    return str(value)
