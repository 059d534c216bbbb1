"""A sweep's design: the parameter settings to run a domain's experiment with, and the seeds.

On the command line, one `--grid :NAME=V1,V2,...` per parameter, the settings being every
combination of their values. A sweep file (`--design FILE`) says the same in DSL forms and
can say more — several grids over the same parameters (their union: a design need not be a
full rectangle), values as ranges, parameters fixed for every setting, a list of seeds:

    (sweep :seeds 20 :fit domain :trials "protocol.actr" :mode kinematic)   ; at most one
    (fixed :ans 0.2)                                  ; set in every setting
    (grid :rt (range -3 -1 0.5) :lf (0.05 0.1))       ; 5 x 2 settings
    (grid :rt 0 :lf 0.2)                              ; and one more

Every value is a number the parameter accepts (as ACT-R's own `sgp` would); the names are the
engine's parameters. A bad grid is a message naming --grid; a bad file is every problem in it
at its `file:line:col`.
"""
from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from difflib import get_close_matches
from pathlib import Path
from typing import Any

from dsl.errors import Diagnostic, DiagnosticError, Span
from dsl.sexpr import Datum, Number, SList, String, Symbol, describe

Value = int | float
Setting = tuple[tuple[str, Value], ...]  # (parameter, value) in the design's parameter order

FIT_DOMAIN = "domain"   # --fit domain: the domain's own (reference-results ...) forms
MAX_RANGE = 10_000      # values one (range ...) may give: a typo in a step should not hang the sweep
MODES = ("kinematic", "dynamic")


@dataclass(frozen=True)
class Design:
    parameters: tuple[str, ...]          # the swept parameters, upper case with their colon
    settings: tuple[Setting, ...]        # in the order given; each names every parameter
    seeds: tuple[int, ...] = (0,)
    fixed: Setting = ()                  # parameters set alike in every setting
    fit: str | None = None               # FIT_DOMAIN or a reference file
    trials: str | None = None            # a protocol file instead of the domain's own
    mode: str | None = None

    def sgp(self, setting: Setting) -> Setting:
        """The parameters a setting's model runs with, after the model's own `sgp`."""
        return self.fixed + setting

    def to_json(self) -> dict[str, Any]:
        return {"parameters": list(self.parameters), "settings": [[v for _, v in s] for s in self.settings],
                "seeds": list(self.seeds), "fixed": [[p, v] for p, v in self.fixed]}


def label(setting: Setting) -> str:
    return " ".join(f"{name.lower()} {show(value)}" for name, value in setting) or "(the model's own)"


def show(value: Value) -> str:
    return repr(value) if isinstance(value, float) else str(value)


# ---------------------------------------------------------------------------------- values

def unknown_parameter(name: str) -> str | None:
    """Why `name` (upper case, with its colon) is not a parameter, or None when it is one."""
    from runtime.options import known_parameters

    known = known_parameters()
    if name in known:
        return None
    close = get_close_matches(name, known, n=3)
    hint = f"did you mean {' or '.join(close)}? " if close else ""
    return f"unknown parameter {name} ({hint}the parameters are {', '.join(sorted(known))})"


def refused(name: str, value: Value) -> str | None:
    """Why the parameter `name` cannot take `value`, or None when it can."""
    from runtime.engine import params
    from runtime.options import _WHAT, known_parameters

    parameter = known_parameters()[name]
    if parameter.check(value):
        return None
    what = params._WHAT.get(parameter.check) or _WHAT.get(name, "a valid value")
    return f"parameter {name} must be {what}, not {show(value)}"


def number(text: str) -> Value | None:
    """A number as written on the command line (an integer stays one), or None."""
    for kind in (int, float):
        try:
            value = kind(text)
        except ValueError:
            continue
        return value if math.isfinite(value) else None
    return None


# ---------------------------------------------------------------------------------- --grid

class GridError(ValueError):
    """A --grid that cannot be read: the text after `--grid: `."""


_GRID_FORM = ":NAME=V1,V2,... (e.g. :rt=-2,-1.5,-1)"


def read_grid(text: str) -> tuple[str, tuple[Value, ...]]:
    """One --grid: the parameter and its values, each checked."""
    from runtime.options import shown

    name, sep, values = text.partition("=")
    name = name.strip().upper()
    if not sep or not name.startswith(":") or len(name) < 2:
        raise GridError(f"must be {_GRID_FORM}, not {shown(text)}")
    problem = unknown_parameter(name)
    if problem:
        raise GridError(problem)
    if not values.strip():
        raise GridError(f"{name} has no values: must be {_GRID_FORM}, not {shown(text)}")
    out: list[Value] = []
    for part in values.split(","):
        value = number(part.strip())
        if value is None:
            what = "an empty value" if not part.strip() else f"the value {shown(part.strip())}"
            raise GridError(f"{what} of {name} is not a number (a sweep's values are numbers: {shown(text)})")
        problem = refused(name, value)
        if problem:
            raise GridError(problem)
        if value in out:
            raise GridError(f"the value {show(value)} of {name} is given twice (in {shown(text)})")
        out.append(value)
    return name, tuple(out)


def grid_design(grids: list[str], seeds: int) -> Design:
    """The design of the --grid options: every combination of their values."""
    axes: dict[str, tuple[Value, ...]] = {}
    for text in grids:
        name, values = read_grid(text)
        if name in axes:
            raise GridError(f"parameter {name} is given twice: one --grid per parameter")
        axes[name] = values
    return Design(tuple(axes), _product(axes), tuple(range(seeds)))


def _product(axes: dict[str, tuple[Value, ...]]) -> tuple[Setting, ...]:
    names = tuple(axes)
    return tuple(tuple(zip(names, combination)) for combination in itertools.product(*axes.values()))


# ---------------------------------------------------------------------------------- the file

class _Reader:
    """The forms of one sweep file, every problem collected as a diagnostic."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.errors: list[Diagnostic] = []
        self.options: dict[str, Any] = {}
        self.fixed: dict[str, Value] = {}
        self.fixed_keys: dict[str, Symbol] = {}
        self.grids: list[tuple[SList, dict[str, tuple[Value, ...]], bool]] = []
        self._sweep: SList | None = None

    def error(self, span: Span, message: str) -> None:
        self.errors.append(Diagnostic(span, message))

    def form(self, datum: Datum) -> None:
        operator = datum.operator() if isinstance(datum, SList) else None
        if not isinstance(datum, SList) or operator is None or operator.name not in _FORMS:
            self.error(datum.span, f"expected (sweep ...), (grid ...) or (fixed ...), found {describe(datum)}")
            return
        _FORMS[operator.name](self, datum)

    def pairs(self, lst: SList) -> list[tuple[Symbol, Datum]]:
        """The form's `:key value` pairs; a key given twice or without a value is an error."""
        items, out, seen = lst.items[1:], [], set()
        for i in range(0, len(items), 2):
            key = items[i]
            if not (isinstance(key, Symbol) and key.is_keyword):
                self.error(key.span, f"expected a :keyword in ({lst.head() or ''} ...), found {describe(key)}")
                continue
            if i + 1 == len(items):
                self.error(key.span, f"missing a value after {key.text}")
                continue
            if key.name in seen:
                self.error(key.span, f"{key.text} is given twice in this form")
                continue
            seen.add(key.name)
            out.append((key, items[i + 1]))
        return out

    def sweep(self, lst: SList) -> None:
        if self._sweep is not None:
            self.error(lst.span, f"a second (sweep ...) form: the first is at line {self._sweep.span.line}")
            return
        self._sweep = lst
        for key, value in self.pairs(lst):
            option = _OPTIONS.get(key.name)
            if option is None:
                self.error(key.span, f"unknown keyword {key.text} in (sweep ...) (known: {' '.join(k.lower() for k in _OPTIONS)})")
                continue
            found = option(self, value)
            if found is not None:
                self.options[key.name[1:].lower()] = found

    def seeds(self, value: Datum) -> tuple[int, ...] | None:
        from runtime.options import SEED_LIMIT

        if isinstance(value, Number) and isinstance(value.value, int) and value.value > 0:
            return tuple(range(value.value))
        if isinstance(value, SList) and value.items:
            seeds: list[int] = []
            for item in value.items:
                if not (isinstance(item, Number) and isinstance(item.value, int) and 0 <= item.value < SEED_LIMIT):
                    self.error(item.span, f"a seed is an integer from 0 to {SEED_LIMIT - 1}, not {describe(item)}")
                elif item.value in seeds:
                    self.error(item.span, f"seed {item.value} is given twice")
                else:
                    seeds.append(item.value)
            return tuple(seeds)
        self.error(value.span, f":seeds takes a positive number of seeds (0 to N-1) or a list of seeds, "
                               f"not {describe(value)}")
        return None

    def file(self, value: Datum) -> str | None:
        if not isinstance(value, String):
            self.error(value.span, f"expected a file name as a string, found {describe(value)}")
            return None
        path = self.path.parent / value.value
        if not path.is_file():
            self.error(value.span, f"no such file {value.value!r} (relative to {self.path.parent})")
            return None
        return str(path)

    def fit(self, value: Datum) -> str | None:
        if isinstance(value, Symbol) and value.name == FIT_DOMAIN.upper():
            return FIT_DOMAIN
        if isinstance(value, String):
            return self.file(value)
        self.error(value.span, f":fit takes domain (the domain's reference-results) or a reference file, "
                               f"not {describe(value)}")
        return None

    def mode(self, value: Datum) -> str | None:
        if isinstance(value, Symbol) and value.name.lower() in MODES:
            return value.name.lower()
        self.error(value.span, f":mode takes {' or '.join(MODES)}, not {describe(value)}")
        return None

    def parameter(self, key: Symbol) -> str | None:
        problem = unknown_parameter(key.name)
        if problem:
            self.error(key.span, problem)
            return None
        return key.name

    def value(self, name: str, datum: Datum) -> Value | None:
        if not isinstance(datum, Number):
            self.error(datum.span, f"a value of {name} must be a number, not {describe(datum)}")
            return None
        problem = refused(name, datum.value)
        if problem:
            self.error(datum.span, problem)
            return None
        return datum.value

    def values(self, name: str, datum: Datum) -> tuple[Value, ...]:
        """A number, a list of numbers, or (range FROM TO STEP)."""
        if isinstance(datum, SList) and datum.head() == "RANGE":
            return self.range(name, datum)
        items = datum.items if isinstance(datum, SList) else (datum,)
        if not items:
            self.error(datum.span, f"{name} has no values")
        out: list[Value] = []
        for item in items:
            value = self.value(name, item)
            if value is None:
                continue
            if value in out:
                self.error(item.span, f"the value {show(value)} of {name} is given twice")
                continue
            out.append(value)
        return tuple(out)

    def range(self, name: str, lst: SList) -> tuple[Value, ...]:
        bounds = lst.items[1:]
        if len(bounds) != 3 or not all(isinstance(b, Number) for b in bounds):
            self.error(lst.span, f"a range is (range FROM TO STEP), three numbers, not {len(bounds)} items")
            return ()
        start, stop, step = (b.value for b in bounds if isinstance(b, Number))
        if not (step > 0 and start <= stop):
            self.error(lst.span, f"a range needs FROM <= TO and a positive STEP, not from {start} to {stop} by {step}")
            return ()
        count = math.floor((stop - start) / step + 1e-9) + 1
        if count > MAX_RANGE:
            self.error(lst.span, f"this range gives {count} values; a range gives at most {MAX_RANGE}")
            return ()
        integral = all(isinstance(b, int) for b in (start, stop, step))
        # each value computed from the start, not by adding steps, so that no rounding error
        # accumulates; rounded so that -3 + 0.1 * 7 reads -2.3, as the author meant
        values = tuple(start + i * step if integral else round(start + i * step, 12) for i in range(count))
        out: list[Value] = []
        for value in values:
            problem = refused(name, value)
            if problem:
                self.error(lst.span, f"{problem} (in this range)")
                return ()
            out.append(value)
        return tuple(out)

    def fixed_form(self, lst: SList) -> None:
        for key, datum in self.pairs(lst):
            name = self.parameter(key)
            if name is None:
                continue
            if name in self.fixed:
                self.error(key.span, f"{name} is fixed twice")
                continue
            value = self.value(name, datum)
            if value is not None:
                self.fixed[name], self.fixed_keys[name] = value, key

    def grid(self, lst: SList) -> None:
        """A grid's axes; one whose every parameter is known counts for the check that the
        grids agree on their parameters even when a value is bad (its settings do not count)."""
        axes: dict[str, tuple[Value, ...]] = {}
        known, complete = True, True
        for key, datum in self.pairs(lst):
            name = self.parameter(key)
            if name is None:
                known = False
                continue
            axes[name] = self.values(name, datum)
            complete = complete and bool(axes[name])
        if not axes and known:
            self.error(lst.span, "a grid names at least one parameter and its values: (grid :rt (-2 -1) ...)")
        elif known:
            self.grids.append((lst, axes, complete))

    def design(self) -> Design:
        """The design the forms give, once every form is read; raises DiagnosticError."""
        if not self.grids and not self.errors:
            self.error(Span.point(str(self.path), 1, 1), "the sweep file has no (grid ...) form: nothing to sweep")
        first = self.grids[0][0] if self.grids else None
        parameters = tuple(self.grids[0][1]) if self.grids else ()
        settings: dict[Setting, int] = {}
        for lst, axes, complete in self.grids:
            if first is not None and set(axes) != set(parameters):
                self.error(lst.items[0].span, f"this grid sweeps {' '.join(axes)}, the first (line {first.span.line}) "
                                              f"{' '.join(parameters)}: every grid of a sweep names the same parameters")
                continue
            if not complete:
                continue
            for setting in _product({name: axes[name] for name in parameters}):
                if setting in settings:
                    self.error(lst.items[0].span, f"the setting {label(setting)} is already in the grid at line "
                                                  f"{settings[setting]}")
                    break
                settings[setting] = lst.span.line
        for name in self.fixed:
            if name in parameters:
                self.error(self.fixed_keys[name].span, f"{name} is both fixed and swept")
        if self.errors:
            raise DiagnosticError(self.errors)
        return Design(parameters, tuple(settings), self.options.get("seeds", (0,)), tuple(self.fixed.items()),
                      self.options.get("fit"), self.options.get("trials"), self.options.get("mode"))


_FORMS = {"SWEEP": _Reader.sweep, "GRID": _Reader.grid, "FIXED": _Reader.fixed_form}
_OPTIONS = {":SEEDS": _Reader.seeds, ":FIT": _Reader.fit, ":TRIALS": _Reader.file, ":MODE": _Reader.mode}


def read_design(path: str) -> Design:
    """The design of a sweep file; DiagnosticError with every problem in it."""
    from dsl.reader import read
    from dsl.source import read_source

    text = read_source(path)
    reader = _Reader(Path(path))
    try:
        for datum in read(text, path):
            reader.form(datum)
        return reader.design()
    except DiagnosticError as error:
        raise DiagnosticError(error.diagnostics, {path: text}) from None


# ---------------------------------------------------------------------------------- references

Figures = dict[str, Any]  # n, ts, ri, td-ms, te-ms, tr, source: as DOMAIN["references"] holds them


def read_references(path: str) -> dict[str, Figures]:
    """A reference file's (reference-results ...) forms, shaped as in a domain (the DSL's own
    form), by block (INNER-SPEECH, NO-INNER-SPEECH); DiagnosticError with every problem."""
    from dsl import nodes
    from dsl.forms import parse
    from dsl.source import read_source

    text = read_source(path)
    tree, diagnostics = parse(text, path)
    errors = [d for d in diagnostics if d.is_error]
    found: dict[str, Figures] = {}
    for item in tree.items:
        if not isinstance(item, nodes.ReferenceResults):
            errors.append(Diagnostic(item.span, "a reference file holds (reference-results ...) forms only"))
        elif item.block.name in found:
            errors.append(Diagnostic(item.block.span, f"a second reference for {item.block.text}"))
        else:
            found[item.block.name] = {k: getattr(v, "value", None) for k, v in item.figures.items()}
    if not found and not errors:
        errors.append(Diagnostic(Span.point(path, 1, 1), "no (reference-results ...) form to fit to"))
    if errors:
        raise DiagnosticError(errors, {path: text})
    return found
