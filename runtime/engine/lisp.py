"""The safe Lisp interpreter behind `!eval!`, `!bind!` and `!output!`.

Expressions and values use the rule-table encoding of docs/tables.md: symbols are upper-case
`str`, `None` is NIL, `True` is T, numbers are `int`/`float`, and tagged 2-tuples carry
strings `("str", s)`, lists `("list", items)`, quotes, `#'f` and characters. A value produced
here has the same shape as a literal in the tables, so chunk slots can hold either.

Only the forms of `ruletables.lisp_forms.SAFE_FORMS` exist; the compiler rejects any other, and
this module refuses them again at run time so a hand-built table cannot smuggle one in. Nothing
is ever handed to Python's `eval`/`exec`.
"""
from __future__ import annotations

import math
import random
from collections.abc import Callable, Mapping, MutableMapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from runtime.engine.errors import LispError
from ruletables.codec import is_tagged, lisp_string, make_list
from ruletables.lisp_forms import SAFE_FORMS, is_global_name


@dataclass
class Env:
    """What an expression can see: the production's bindings and the model's globals."""

    variables: Mapping[str, Any] = field(default_factory=dict)
    globals: MutableMapping[str, Any] = field(default_factory=dict)
    rng: random.Random | None = None  # the model's one seeded generator


# --------------------------------------------------------------------------------- values


def list_items(value: Any, form: str) -> tuple[Any, ...]:
    if value is None:
        return ()
    if is_tagged(value, "list"):
        return value[1]
    raise LispError(f"{form}: {lisp_repr(value)} is not a list", form)


def is_number(value: Any) -> bool:
    # bool is an int in Python but T is not a number in Lisp
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _float_text(x: float) -> str:
    """A float as SBCL prints it: reals read as single-floats, plain notation in [1e-3, 1e7)."""
    if math.isnan(x) or math.isinf(x):
        raise LispError(f"float overflow or invalid value {x!r}")
    single = np.float32(x)
    if single == 0 or 1e-3 <= abs(single) < 1e7:
        return np.format_float_positional(single, unique=True, trim="0")
    mantissa, exponent = np.format_float_scientific(single, unique=True, trim="0").split("e")
    return f"{mantissa}e{int(exponent)}"


def _atom_text(value: Any) -> str:
    if value is None:
        return "NIL"
    if value is True:
        return "T"
    if isinstance(value, bool):  # False never comes from the tables; print it as NIL anyway
        return "NIL"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return _float_text(value)
    if isinstance(value, str):
        return value
    raise LispError(f"cannot print {value!r}")


def _text(value: Any, readably: bool) -> str:
    if is_tagged(value):
        tag, body = value
        if tag == "str":
            if not readably:
                return body
            return '"' + body.replace("\\", "\\\\").replace('"', '\\"') + '"'
        if tag == "list":
            return "(" + " ".join(_text(item, readably) for item in body) + ")"
        if tag == "quote":
            return "'" + _text(body, readably)
        if tag == "fn":
            return "#'" + _text(body, readably)
        if tag == "char":
            return "#\\" + body if readably else body
        return "=" + body  # an unreplaced production variable prints as its symbol
    return _atom_text(value)


def lisp_repr(value: Any) -> str:
    """`prin1` / `~s` / `write-to-string`: strings keep their quotes."""
    return _text(value, readably=True)


def lisp_princ(value: Any) -> str:
    """`princ` / `~a`: strings without quotes."""
    return _text(value, readably=False)


# ----------------------------------------------------------------------------- evaluation


def evaluate(expr: Any, env: Env) -> Any:
    """The value of one expression."""
    if is_tagged(expr):
        tag, body = expr
        if tag == "var":
            if body not in env.variables:
                raise LispError(f"variable ={body.lower()} is not bound")
            return env.variables[body]
        if tag == "quote":
            return body
        if tag == "list":
            return _call(body, env)
        return expr  # strings, characters and #'f evaluate to themselves
    if isinstance(expr, str):
        return _symbol_value(expr, env)
    if expr is None or expr is True or is_number(expr):
        return expr
    raise LispError(f"cannot evaluate {expr!r}")


def _symbol_value(name: str, env: Env) -> Any:
    if name.startswith(":"):
        return name
    if is_global_name(name) and name in env.globals:
        return env.globals[name]
    raise LispError(f"the variable {name} is unbound", name)


def _call(items: tuple[Any, ...], env: Env) -> Any:
    if not items:
        return None
    head, args = items[0], items[1:]
    if not isinstance(head, str) or head not in SAFE_FORMS:
        name = lisp_repr(head)
        raise LispError(f"{name} is not in the Lisp subset a model may use", name)
    least, most = SAFE_FORMS[head]
    if len(args) < least or (most is not None and len(args) > most):
        raise LispError(f"{head}: wrong number of arguments ({len(args)})", head)
    special = _SPECIAL_FORMS.get(head)
    if special is not None:
        return special(args, env)
    values = [evaluate(arg, env) for arg in args]
    return _FUNCTIONS[head](head, values, env)


# Special forms see their arguments unevaluated.


def _assign_target(form: str, target: Any) -> str:
    if not isinstance(target, str) or not is_global_name(target):
        raise LispError(f"{form}: only *name* globals may be assigned, not {lisp_repr(target)}", form)
    return target


def _setq(args: tuple[Any, ...], env: Env) -> Any:
    if len(args) % 2:
        raise LispError("SETQ: odd number of arguments", "SETQ")
    value = None
    for target, expr in zip(args[::2], args[1::2]):
        name = _assign_target("SETQ", target)
        value = evaluate(expr, env)
        env.globals[name] = value
    return value


def _defvar(args: tuple[Any, ...], env: Env) -> Any:
    name = _assign_target("DEFVAR", args[0])
    if name not in env.globals and len(args) == 2:
        env.globals[name] = evaluate(args[1], env)
    return name


def _defparameter(args: tuple[Any, ...], env: Env) -> Any:
    name = _assign_target("DEFPARAMETER", args[0])
    env.globals[name] = evaluate(args[1], env)
    return name


def _and(args: tuple[Any, ...], env: Env) -> Any:
    value: Any = True
    for arg in args:
        value = evaluate(arg, env)
        if value is None:
            return None
    return value


def _or(args: tuple[Any, ...], env: Env) -> Any:
    for arg in args:
        value = evaluate(arg, env)
        if value is not None:
            return value
    return None


def _if(args: tuple[Any, ...], env: Env) -> Any:
    if evaluate(args[0], env) is not None:
        return evaluate(args[1], env)
    return evaluate(args[2], env) if len(args) == 3 else None


def _progn(args: tuple[Any, ...], env: Env) -> Any:
    value = None
    for arg in args:
        value = evaluate(arg, env)
    return value


def _when(args: tuple[Any, ...], env: Env) -> Any:
    return _progn(args[1:], env) if evaluate(args[0], env) is not None else None


def _unless(args: tuple[Any, ...], env: Env) -> Any:
    return _progn(args[1:], env) if evaluate(args[0], env) is None else None


_SPECIAL_FORMS: dict[str, Callable[[tuple[Any, ...], Env], Any]] = {
    "SETQ": _setq,
    "DEFVAR": _defvar,
    "DEFPARAMETER": _defparameter,
    "AND": _and,
    "OR": _or,
    "IF": _if,
    "WHEN": _when,
    "UNLESS": _unless,
    "PROGN": _progn,
}


# Functions see their arguments evaluated: (form name, values, env).


def _numbers(form: str, values: list[Any]) -> list[int | float]:
    for value in values:
        if not is_number(value):
            raise LispError(f"{form}: {lisp_repr(value)} is not a number", form)
    return values


def _add(form: str, values: list[Any], env: Env) -> Any:
    return sum(_numbers(form, values), 0)


def _multiply(form: str, values: list[Any], env: Env) -> Any:
    return math.prod(_numbers(form, values))


def _subtract(form: str, values: list[Any], env: Env) -> Any:
    first, *rest = _numbers(form, values)
    if not rest:
        return -first
    for value in rest:
        first -= value
    return first


def _divide_two(a: int | float, b: int | float) -> int | float:
    if b == 0:
        raise LispError("/: division by zero", "/")
    # an exact integer quotient stays an integer; Lisp would give a ratio otherwise
    if isinstance(a, int) and isinstance(b, int) and a % b == 0:
        return a // b
    return a / b


def _divide(form: str, values: list[Any], env: Env) -> Any:
    first, *rest = _numbers(form, values)
    if not rest:
        return _divide_two(1, first)
    for value in rest:
        first = _divide_two(first, value)
    return first


def _mod(form: str, values: list[Any], env: Env) -> Any:
    a, b = _numbers(form, values)
    if b == 0:
        raise LispError("MOD: division by zero", form)
    return a % b  # Python's % takes the divisor's sign, as Lisp's MOD does


def _compare(test: Callable[[Any, Any], bool]) -> Callable[[str, list[Any], Env], Any]:
    def compare(form: str, values: list[Any], env: Env) -> Any:
        numbers = _numbers(form, values)
        return True if all(test(a, b) for a, b in zip(numbers, numbers[1:])) else None

    return compare


def _all_different(form: str, values: list[Any], env: Env) -> Any:
    numbers = _numbers(form, values)
    for i, a in enumerate(numbers):
        if any(a == b for b in numbers[i + 1 :]):
            return None
    return True


def _eql(a: Any, b: Any) -> bool:
    if is_number(a) or is_number(b):
        # type first: 1 and 1.0 differ, and True (T) must never equal the number 1
        return type(a) is type(b) and a == b
    if is_tagged(a, "char") and is_tagged(b, "char"):
        return a == b
    if is_tagged(a) or is_tagged(b):
        return a is b  # strings and lists are objects: EQ only when they are the same one
    return a == b


def _equal(a: Any, b: Any) -> bool:
    if is_tagged(a, "str") and is_tagged(b, "str"):
        return a[1] == b[1]
    if is_tagged(a, "list") and is_tagged(b, "list"):
        return len(a[1]) == len(b[1]) and all(_equal(x, y) for x, y in zip(a[1], b[1]))
    return _eql(a, b) or (is_tagged(a) and a == b)


def _string_designator(form: str, value: Any) -> str:
    if is_tagged(value, "str") or is_tagged(value, "char"):
        return value[1]
    if isinstance(value, str) or value is None or value is True:
        return lisp_princ(value)
    raise LispError(f"{form}: {lisp_repr(value)} is not a string designator", form)


def _string_equal(form: str, values: list[Any], env: Env) -> Any:
    a, b = (_string_designator(form, v) for v in values)
    return True if a.casefold() == b.casefold() else None


def _sequence_text(form: str, value: Any) -> str:
    if is_tagged(value, "str"):
        return value[1]
    parts = list_items(value, form)
    if all(is_tagged(part, "char") for part in parts):
        return "".join(part[1] for part in parts)
    raise LispError(f"{form}: {lisp_repr(value)} is not a sequence of characters", form)


def _concatenate(form: str, values: list[Any], env: Env) -> Any:
    result_type, *sequences = values
    if result_type != "STRING":
        raise LispError(f"CONCATENATE: only 'string is supported, not {lisp_repr(result_type)}", form)
    return lisp_string("".join(_sequence_text(form, s) for s in sequences))


def format_directives(control: str, args: list[Any], form: str = "FORMAT") -> str:
    """Lisp `format` for ~a ~s ~d ~% ~& ~~ — what models put in their messages."""
    out: list[str] = []
    remaining = list(args)
    i = 0
    while i < len(control):
        char = control[i]
        if char != "~":
            out.append(char)
            i += 1
            continue
        if i + 1 >= len(control):
            raise LispError(f"{form}: the control string ends in ~", form)
        directive = control[i + 1].lower()
        i += 2
        if directive in "asd":
            if not remaining:
                raise LispError(f"{form}: no argument left for ~{directive}", form)
            value = remaining.pop(0)
            out.append(lisp_repr(value) if directive == "s" else lisp_princ(value))
        elif directive == "%":
            out.append("\n")
        elif directive == "&":
            if out and not "".join(out).endswith("\n"):
                out.append("\n")
        elif directive == "~":
            out.append("~")
        else:
            raise LispError(f"{form}: the directive ~{directive} is not supported", form)
    return "".join(out)


def _format(form: str, values: list[Any], env: Env) -> Any:
    destination, control, *args = values
    if destination is not None:
        raise LispError("FORMAT: only (format nil ...) is supported", form)
    if not is_tagged(control, "str"):
        raise LispError(f"FORMAT: the control {lisp_repr(control)} is not a string", form)
    return lisp_string(format_directives(control[1], args, form))


def _write_to_string(form: str, values: list[Any], env: Env) -> Any:
    return lisp_string(lisp_repr(values[0]))


def _length(form: str, values: list[Any], env: Env) -> Any:
    value = values[0]
    if is_tagged(value, "str"):
        return len(value[1])
    return len(list_items(value, form))


def _first(form: str, values: list[Any], env: Env) -> Any:
    items = list_items(values[0], form)
    return items[0] if items else None


def _rest(form: str, values: list[Any], env: Env) -> Any:
    return make_list(list_items(values[0], form)[1:])


def _random(form: str, values: list[Any], env: Env) -> Any:
    (limit,) = _numbers(form, values)
    if env.rng is None:
        raise LispError("RANDOM: the model has no random generator", form)
    if limit <= 0:
        raise LispError(f"RANDOM: the limit {lisp_repr(limit)} is not positive", form)
    if isinstance(limit, int):
        return env.rng.randrange(limit)
    return env.rng.random() * limit


def _one(fn: Callable[[Any], Any]) -> Callable[[str, list[Any], Env], Any]:
    return lambda form, values, env: fn(values[0])


def _numeric(fn: Callable[..., Any]) -> Callable[[str, list[Any], Env], Any]:
    return lambda form, values, env: fn(*_numbers(form, values))


def _truth(value: bool) -> Any:
    return True if value else None


_FUNCTIONS: dict[str, Callable[[str, list[Any], Env], Any]] = {
    "CONCATENATE": _concatenate,
    "STRING-EQUAL": _string_equal,
    "EQUAL": lambda form, values, env: _truth(_equal(*values)),
    "EQ": lambda form, values, env: _truth(_eql(*values)),
    "WRITE-TO-STRING": _write_to_string,
    "FORMAT": _format,
    "+": _add,
    "-": _subtract,
    "*": _multiply,
    "/": _divide,
    "1+": _numeric(lambda x: x + 1),
    "1-": _numeric(lambda x: x - 1),
    "MOD": _mod,
    "MIN": _numeric(min),
    "MAX": _numeric(max),
    "ABS": _numeric(abs),
    "=": _compare(lambda a, b: a == b),
    "/=": _all_different,
    "<": _compare(lambda a, b: a < b),
    ">": _compare(lambda a, b: a > b),
    "<=": _compare(lambda a, b: a <= b),
    ">=": _compare(lambda a, b: a >= b),
    "NOT": _one(lambda v: _truth(v is None)),
    "NULL": _one(lambda v: _truth(v is None)),
    "LIST": lambda form, values, env: make_list(values),
    "FIRST": _first,
    "CAR": _first,
    "REST": _rest,
    "CDR": _rest,
    "LENGTH": _length,
    "RANDOM": _random,
}

# The subset is declared once, with the table format; every name there must be implemented here.
assert set(_SPECIAL_FORMS) | set(_FUNCTIONS) == set(SAFE_FORMS), "interpreter and subset disagree"


# --------------------------------------------------------------------------------- output


def substitute(value: Any, variables: Mapping[str, Any]) -> Any:
    """Replace production variables without evaluating anything, as `!output!` does."""
    if is_tagged(value, "var"):
        if value[1] not in variables:
            raise LispError(f"variable ={value[1].lower()} is not bound")
        return variables[value[1]]
    if is_tagged(value, "list"):
        return ("list", tuple(substitute(item, variables) for item in value[1]))
    return value


def output_text(args: Any, variables: Mapping[str, Any]) -> str:
    """The line `!output!` prints, as ACT-R's print-production-output formats it.

    `args` is either one value (an atom, printed with ~s, or a `("list", ...)`) or a plain
    tuple holding the items of the output list. A list starting with a string is a format
    control string applied to the rest; any other list prints each item with ~s and a space.
    """
    if is_tagged(args) or not isinstance(args, tuple):
        if not is_tagged(args, "list"):
            return lisp_repr(substitute(args, variables))
        args = args[1]
    items = [substitute(item, variables) for item in args]
    if items and is_tagged(args[0], "str"):
        return format_directives(items[0][1], items[1:], "!OUTPUT!")
    return "".join(lisp_repr(item) + " " for item in items)
