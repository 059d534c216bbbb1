"""The safe Lisp interpreter behind `!eval!`, `!bind!` and `!output!`.

Expressions and values use the rule-table encoding of docs/tables.md: symbols are upper-case
`str`, `None` is NIL, `True` is T, numbers are `int`/`float`, and tagged 2-tuples carry
strings `("str", s)`, lists `("list", items)`, quotes, `#'f` and characters. A value produced
here has the same shape as a literal in the tables, so chunk slots can hold either.

Only the forms of `ruletables.lisp_forms.SAFE_FORMS` exist, plus the functions a model's own
top-level `defun`s define; the compiler rejects any other, and this module refuses them again at
run time so a hand-built table cannot smuggle one in. Nothing is ever handed to Python's
`eval`/`exec`. Every evaluation has a budget of steps and a depth of calls, so a model's loop or
recursion ends in a LispError instead of hanging or exhausting the stack.
"""
from __future__ import annotations

import math
from collections.abc import Callable, Mapping, MutableMapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from runtime.engine.actr_random import ActrRandom
from runtime.engine.errors import LispError
from ruletables.codec import is_tagged, lisp_string, make_list
from ruletables.lisp_forms import MODEL_COMMANDS, SAFE_FORMS, is_global_name

MAX_STEPS = 1_000_000  # forms evaluated by one top-level evaluation
MAX_DEPTH = 60  # nested calls of a model's own functions (each costs several Python frames)


@dataclass(frozen=True)
class Function:
    """A model's `defun`: its lambda list and body, as table values."""

    name: str
    required: tuple[str, ...]
    optional: tuple[tuple[str, Any], ...]
    rest: str | None
    body: tuple[Any, ...]


@dataclass
class _Frame:
    """Local variables of one let, dolist, dotimes or function call, inside its parent's."""

    values: dict[str, Any]
    parent: _Frame | None = None

    def find(self, name: str) -> _Frame | None:
        frame: _Frame | None = self
        while frame is not None:
            if name in frame.values:
                return frame
            frame = frame.parent
        return None


@dataclass
class _Budget:
    steps: int = 0


@dataclass
class Env:
    """What an expression can see: the production's bindings, the model's globals and
    functions, and the local variables of the forms around it."""

    variables: Mapping[str, Any] = field(default_factory=dict)
    globals: MutableMapping[str, Any] = field(default_factory=dict)
    rng: ActrRandom | None = None  # the model's one seeded generator
    functions: MutableMapping[str, Function] = field(default_factory=dict)
    frame: _Frame | None = None
    depth: int = 0
    budget: _Budget = field(default_factory=_Budget)
    # ("command" args...): an ACT-R command of the dispatcher, e.g. one a connected client added
    dispatch: Callable[[str, list[Any]], Any] | None = None
    # the running model's trigger-reward (None where no model runs, as at the top level)
    reward: Callable[[Any], None] | None = None

    def within(self, values: dict[str, Any], depth: int | None = None) -> Env:
        return Env(self.variables, self.globals, self.rng, self.functions, _Frame(values, self.frame),
                   self.depth if depth is None else depth, self.budget, self.dispatch, self.reward)


class _Return(Exception):
    """`return` / `return-from` leaving the block named `block` (NIL for dolist, dotimes)."""

    def __init__(self, block: str | None, value: Any) -> None:
        super().__init__(block)
        self.block = block
        self.value = value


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
    try:
        return _evaluate(expr, env)
    except _Return as exc:
        raise LispError(f"RETURN: no block named {lisp_repr(exc.block)} is open", "RETURN") from None
    except RecursionError:
        raise LispError("the forms nest too deeply", None) from None


def _evaluate(expr: Any, env: Env) -> Any:
    if is_tagged(expr):
        tag, body = expr
        if tag == "var":
            if body not in env.variables:
                raise LispError(f"variable ={body.lower()} is not bound")
            return env.variables[body]
        if tag == "quote":
            # ACT-R puts the production's values in before it evaluates, quoted data too
            return _replaced(body, env.variables) if env.variables else body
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
    frame = env.frame.find(name) if env.frame is not None else None
    if frame is not None:
        return frame.values[name]
    if name in env.globals:
        return env.globals[name]
    raise LispError(f"the variable {name} is unbound", name)


def _call(items: tuple[Any, ...], env: Env) -> Any:
    if not items:
        return None
    _tick(env)
    head, args = items[0], items[1:]
    if is_tagged(head, "str"):
        return _dispatch(head[1], [_evaluate(arg, env) for arg in args], env)
    if isinstance(head, str) and head not in SAFE_FORMS and head in env.functions:
        return _apply_defun(env.functions[head], [_evaluate(arg, env) for arg in args], env)
    if not isinstance(head, str) or head not in SAFE_FORMS:
        name = lisp_repr(head)
        raise LispError(f"{name} is not in the Lisp subset a model may use", name)
    least, most = SAFE_FORMS[head]
    if len(args) < least or (most is not None and len(args) > most):
        raise LispError(f"{head}: wrong number of arguments ({len(args)})", head)
    special = _SPECIAL_FORMS.get(head)
    if special is not None:
        return special(args, env)
    values = [_evaluate(arg, env) for arg in args]
    return _FUNCTIONS[head](head, values, env)


def _dispatch(command: str, values: list[Any], env: Env) -> Any:
    """ACT-R's dispatch-eval: a list headed by a string calls that command of the dispatcher."""
    if env.dispatch is None:
        raise LispError(f'the ACT-R command "{command}" is not available: commands come from the clients of '
                        f"innerspeech serve", command)
    return env.dispatch(command, values)


def _tick(env: Env) -> None:
    env.budget.steps += 1
    if env.budget.steps > MAX_STEPS:
        raise LispError(f"the evaluation took more than {MAX_STEPS} steps (an endless loop?)")


def _apply_defun(fn: Function, values: list[Any], env: Env) -> Any:
    least = len(fn.required)
    most = None if fn.rest else least + len(fn.optional)
    if len(values) < least or (most is not None and len(values) > most):
        raise LispError(f"{fn.name}: wrong number of arguments ({len(values)})", fn.name)
    if env.depth >= MAX_DEPTH:
        raise LispError(f"{fn.name}: calls nest more than {MAX_DEPTH} deep (an endless recursion?)", fn.name)
    # the body sees only its parameters and the globals, not the caller's locals
    inner = Env(env.variables, env.globals, env.rng, env.functions, None, env.depth + 1, env.budget, env.dispatch,
                env.reward)
    frame: dict[str, Any] = dict(zip(fn.required, values))
    inner = inner.within(frame)
    for k, (name, default) in enumerate(fn.optional):
        i = least + k
        frame[name] = values[i] if i < len(values) else _evaluate(default, inner)
    if fn.rest:
        frame[fn.rest] = make_list(values[least + len(fn.optional):])
    try:
        return _progn(fn.body, inner)
    except _Return as exc:
        if exc.block == fn.name:
            return exc.value
        raise


# Special forms see their arguments unevaluated.


def _assign_target(form: str, target: Any) -> str:
    if not isinstance(target, str) or not is_global_name(target):
        raise LispError(f"{form}: only *name* globals may be assigned, not {lisp_repr(target)}", form)
    return target


def _assign(form: str, target: Any, value: Any, env: Env) -> Any:
    """A local variable where one of that name is in scope, else a *global*."""
    frame = env.frame.find(target) if env.frame is not None and isinstance(target, str) else None
    if frame is not None:
        frame.values[target] = value
    else:
        env.globals[_assign_target(form, target)] = value
    return value


def _place(form: str, target: Any, env: Env) -> str:
    """A variable `setf`, `push`, `incf` ... can change: only variables, not (car x) and the like."""
    if not isinstance(target, str) or target.startswith(":"):
        raise LispError(f"{form}: only a variable can be changed, not {lisp_repr(target)}", form)
    return target


def _setq(args: tuple[Any, ...], env: Env, form: str = "SETQ") -> Any:
    if len(args) % 2:
        raise LispError(f"{form}: odd number of arguments", form)
    value = None
    for target, expr in zip(args[::2], args[1::2]):
        value = _assign(form, _place(form, target, env), _evaluate(expr, env), env)
    return value


def _defvar(args: tuple[Any, ...], env: Env) -> Any:
    name = _assign_target("DEFVAR", args[0])
    if name not in env.globals and len(args) == 2:
        env.globals[name] = _evaluate(args[1], env)
    return name


def _defparameter(args: tuple[Any, ...], env: Env) -> Any:
    name = _assign_target("DEFPARAMETER", args[0])
    env.globals[name] = _evaluate(args[1], env)
    return name


def _and(args: tuple[Any, ...], env: Env) -> Any:
    value: Any = True
    for arg in args:
        value = _evaluate(arg, env)
        if value is None:
            return None
    return value


def _or(args: tuple[Any, ...], env: Env) -> Any:
    for arg in args:
        value = _evaluate(arg, env)
        if value is not None:
            return value
    return None


def _if(args: tuple[Any, ...], env: Env) -> Any:
    if _evaluate(args[0], env) is not None:
        return _evaluate(args[1], env)
    return _evaluate(args[2], env) if len(args) == 3 else None


def _progn(args: tuple[Any, ...], env: Env) -> Any:
    value = None
    for arg in args:
        value = _evaluate(arg, env)
    return value


def _when(args: tuple[Any, ...], env: Env) -> Any:
    return _progn(args[1:], env) if _evaluate(args[0], env) is not None else None


def _unless(args: tuple[Any, ...], env: Env) -> Any:
    return _progn(args[1:], env) if _evaluate(args[0], env) is None else None


def _lambda_list(name: str, params: Any) -> tuple[tuple[str, ...], tuple[tuple[str, Any], ...], str | None]:
    required: list[str] = []
    optional: list[tuple[str, Any]] = []
    rest = None
    mode = "required"
    for item in list_items(params, "DEFUN"):
        if item in ("&OPTIONAL", "&REST"):
            mode = item
            continue
        if mode == "&OPTIONAL" and is_tagged(item, "list") and len(item[1]) in (1, 2) and isinstance(item[1][0], str):
            optional.append((item[1][0], item[1][1] if len(item[1]) == 2 else None))
            continue
        if not isinstance(item, str) or item.startswith(("&", ":")):
            raise LispError(f"DEFUN {name}: {lisp_repr(item)} cannot be a parameter", "DEFUN")
        if mode == "required":
            required.append(item)
        elif mode == "&OPTIONAL":
            optional.append((item, None))
        elif rest is None:
            rest = item
        else:
            raise LispError(f"DEFUN {name}: &rest takes one parameter", "DEFUN")
    return tuple(required), tuple(optional), rest


def _defun(args: tuple[Any, ...], env: Env) -> Any:
    name, params, *body = args
    if not isinstance(name, str) or name.startswith(":") or name in SAFE_FORMS:
        raise LispError(f"DEFUN: {lisp_repr(name)} cannot be defined by a model", "DEFUN")
    if body and is_tagged(body[0], "str") and len(body) > 1:
        body = body[1:]  # a documentation string
    env.functions[name] = Function(name, *_lambda_list(name, params), tuple(body))
    return name


def _binding(form: str, item: Any) -> tuple[str, Any]:
    if isinstance(item, str) and not item.startswith(":"):
        return item, None
    if is_tagged(item, "list") and 1 <= len(item[1]) <= 2 and isinstance(item[1][0], str):
        return item[1][0], item[1][1] if len(item[1]) == 2 else None
    raise LispError(f"{form}: {lisp_repr(item)} is not a binding (name or (name value))", form)


def _let(args: tuple[Any, ...], env: Env) -> Any:
    pairs = [_binding("LET", item) for item in list_items(args[0], "LET")]
    # LET evaluates every value before binding any of them
    values = {name: _evaluate(expr, env) for name, expr in pairs}
    return _progn(args[1:], env.within(values))


def _let_star(args: tuple[Any, ...], env: Env) -> Any:
    frame: dict[str, Any] = {}
    inner = env.within(frame)
    for name, expr in (_binding("LET*", item) for item in list_items(args[0], "LET*")):
        frame[name] = _evaluate(expr, inner)
    return _progn(args[1:], inner)


def _cond(args: tuple[Any, ...], env: Env) -> Any:
    for clause in args:
        items = list_items(clause, "COND")
        if not items:
            raise LispError("COND: an empty clause", "COND")
        test = _evaluate(items[0], env)
        if test is not None:
            return _progn(items[1:], env) if len(items) > 1 else test
    return None


def _case(args: tuple[Any, ...], env: Env) -> Any:
    key = _evaluate(args[0], env)
    for clause in args[1:]:
        items = list_items(clause, "CASE")
        if not items:
            raise LispError("CASE: an empty clause", "CASE")
        keys = items[0]
        if keys is True or keys == "OTHERWISE" or (
                keys is not None and any(_eql(key, k) for k in (keys[1] if is_tagged(keys, "list") else (keys,)))):
            return _progn(items[1:], env)
    return None


def _loop_spec(form: str, spec: Any) -> tuple[str, Any, Any]:
    items = list_items(spec, form)
    if not 2 <= len(items) <= 3 or not isinstance(items[0], str):
        raise LispError(f"{form}: expected (variable value [result]), found {lisp_repr(spec)}", form)
    return items[0], items[1], items[2] if len(items) == 3 else None


def _dolist(args: tuple[Any, ...], env: Env) -> Any:
    var, expr, result = _loop_spec("DOLIST", args[0])
    frame = {var: None}
    inner = env.within(frame)
    try:
        for item in list_items(_evaluate(expr, env), "DOLIST"):
            _tick(env)
            frame[var] = item
            _progn(args[1:], inner)
        frame[var] = None
        return _evaluate(result, inner)
    except _Return as exc:
        if exc.block is None:
            return exc.value
        raise


def _dotimes(args: tuple[Any, ...], env: Env) -> Any:
    var, expr, result = _loop_spec("DOTIMES", args[0])
    count = _evaluate(expr, env)
    if not isinstance(count, int) or isinstance(count, bool):
        raise LispError(f"DOTIMES: {lisp_repr(count)} is not an integer", "DOTIMES")
    frame: dict[str, Any] = {var: 0}
    inner = env.within(frame)
    try:
        for i in range(count):
            _tick(env)
            frame[var] = i
            _progn(args[1:], inner)
        frame[var] = max(count, 0)
        return _evaluate(result, inner)
    except _Return as exc:
        if exc.block is None:
            return exc.value
        raise


def _return(args: tuple[Any, ...], env: Env) -> Any:
    raise _Return(None, _evaluate(args[0], env) if args else None)


def _return_from(args: tuple[Any, ...], env: Env) -> Any:
    if not isinstance(args[0], str):
        raise LispError(f"RETURN-FROM: {lisp_repr(args[0])} is not a block name", "RETURN-FROM")
    raise _Return(args[0], _evaluate(args[1], env) if len(args) == 2 else None)


def _setf(args: tuple[Any, ...], env: Env) -> Any:
    return _setq(args, env, "SETF")


def _push(args: tuple[Any, ...], env: Env) -> Any:
    name = _place("PUSH", args[1], env)
    item = _evaluate(args[0], env)
    return _assign("PUSH", name, make_list((item, *list_items(_symbol_value(name, env), "PUSH"))), env)


def _pop(args: tuple[Any, ...], env: Env) -> Any:
    name = _place("POP", args[0], env)
    items = list_items(_symbol_value(name, env), "POP")
    _assign("POP", name, make_list(items[1:]), env)
    return items[0] if items else None


def _step(sign: int) -> Callable[[tuple[Any, ...], Env], Any]:
    form = "INCF" if sign > 0 else "DECF"

    def step(args: tuple[Any, ...], env: Env) -> Any:
        name = _place(form, args[0], env)
        (old,) = _numbers(form, [_symbol_value(name, env)])
        (delta,) = _numbers(form, [_evaluate(args[1], env) if len(args) == 2 else 1])
        return _assign(form, name, old + sign * delta, env)

    return step


_SPECIAL_FORMS: dict[str, Callable[[tuple[Any, ...], Env], Any]] = {
    "DEFUN": _defun,
    "LET": _let,
    "LET*": _let_star,
    "COND": _cond,
    "CASE": _case,
    "DOLIST": _dolist,
    "DOTIMES": _dotimes,
    "RETURN": _return,
    "RETURN-FROM": _return_from,
    "SETF": _setf,
    "PUSH": _push,
    "POP": _pop,
    "INCF": _step(1),
    "DECF": _step(-1),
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
    return env.rng.random(limit)


def _noise(form: str, values: list[Any], env: Env) -> Any:
    (s,) = _numbers(form, values)
    if env.rng is None:
        raise LispError("ACT-R-NOISE: the model has no random generator", form)
    if s <= 0:
        raise LispError(f"ACT-R-NOISE: the s value {lisp_repr(s)} is not positive", form)
    return env.rng.noise(s)


def _trigger_reward(form: str, values: list[Any], env: Env) -> Any:
    if env.reward is None:
        raise LispError("TRIGGER-REWARD: no model is running", form)
    if values[0] is None:
        raise LispError("TRIGGER-REWARD must be called with a non-null value", form)
    env.reward(values[0])
    return True


def _equalp(a: Any, b: Any) -> bool:
    """EQUALP: numbers by value (1 = 1.0), strings and characters ignoring case, lists item by item."""
    if is_number(a) and is_number(b):
        return a == b
    if (is_tagged(a, "str") and is_tagged(b, "str")) or (is_tagged(a, "char") and is_tagged(b, "char")):
        return a[1].lower() == b[1].lower()
    if is_tagged(a, "list") and is_tagged(b, "list"):
        return len(a[1]) == len(b[1]) and all(_equalp(x, y) for x, y in zip(a[1], b[1]))
    return _eql(a, b)


def _member(form: str, values: list[Any], env: Env) -> Any:
    item, seq = values
    items = list_items(seq, form)
    for i, candidate in enumerate(items):
        if _eql(item, candidate):
            return make_list(items[i:])
    return None


def _cons(form: str, values: list[Any], env: Env) -> Any:
    head, tail = values
    if tail is not None and not is_tagged(tail, "list"):
        raise LispError(f"CONS: {lisp_repr(tail)} is not a list (dotted pairs are not supported)", form)
    return make_list((head, *list_items(tail, form)))


def _index(form: str, value: Any) -> int:
    if not isinstance(value, int) or isinstance(value, bool) or value < 0:
        raise LispError(f"{form}: {lisp_repr(value)} is not an index", form)
    return value


def _nth(form: str, values: list[Any], env: Env) -> Any:
    items = list_items(values[1], form)
    i = _index(form, values[0])
    return items[i] if i < len(items) else None


def _nthcdr(form: str, values: list[Any], env: Env) -> Any:
    return make_list(list_items(values[1], form)[_index(form, values[0]):])


def _item(i: int) -> Callable[[str, list[Any], Env], Any]:
    def item(form: str, values: list[Any], env: Env) -> Any:
        items = list_items(values[0], form)
        return items[i] if i < len(items) else None

    return item


def _append(form: str, values: list[Any], env: Env) -> Any:
    return make_list([item for value in values for item in list_items(value, form)])


def _reverse(form: str, values: list[Any], env: Env) -> Any:
    value = values[0]
    if is_tagged(value, "str"):
        return lisp_string(value[1][::-1])
    return make_list(list_items(value, form)[::-1])


def _subseq(form: str, values: list[Any], env: Env) -> Any:
    value, start, *end = values
    seq: Any = value[1] if is_tagged(value, "str") else list_items(value, form)
    first = _index(form, start)
    last = _index(form, end[0]) if end and end[0] is not None else len(seq)
    if not first <= last <= len(seq):
        raise LispError(f"{form}: the bounds {first} {last} are outside a sequence of length {len(seq)}", form)
    return lisp_string(seq[first:last]) if is_tagged(value, "str") else make_list(seq[first:last])


def _function_of(form: str, value: Any, env: Env) -> Callable[[list[Any]], Any]:
    """What funcall, apply and mapcar may call: #'f of a subset function or of a model's defun."""
    name = value[1] if is_tagged(value, "fn") else value
    if isinstance(name, str) and name in env.functions and name not in SAFE_FORMS:
        fn = env.functions[name]
        return lambda args: _apply_defun(fn, args, env)
    if isinstance(name, str) and name in _FUNCTIONS:
        least, most = SAFE_FORMS[name]

        def call(args: list[Any]) -> Any:
            if len(args) < least or (most is not None and len(args) > most):
                raise LispError(f"{name}: wrong number of arguments ({len(args)})", name)
            return _FUNCTIONS[name](name, args, env)

        return call
    raise LispError(f"{form}: {lisp_repr(value)} is not a function a model may call", form)


def _funcall(form: str, values: list[Any], env: Env) -> Any:
    return _function_of(form, values[0], env)(values[1:])


def _apply(form: str, values: list[Any], env: Env) -> Any:
    return _function_of(form, values[0], env)(list(list_items(values[1], form)))


def _mapcar(form: str, values: list[Any], env: Env) -> Any:
    fn = _function_of(form, values[0], env)
    return make_list([fn([item]) for item in list_items(values[1], form)])


def _case_of(change: Callable[[str], str]) -> Callable[[str, list[Any], Env], Any]:
    return lambda form, values, env: lisp_string(change(_string_designator(form, values[0])))


def _symbol_name(form: str, values: list[Any], env: Env) -> Any:
    value = values[0]
    if not (isinstance(value, str) or value is None or value is True):
        raise LispError(f"{form}: {lisp_repr(value)} is not a symbol", form)
    return lisp_string(lisp_princ(value).lstrip(":"))


def _divisions(fn: Callable[[float], float]) -> Callable[[str, list[Any], Env], Any]:
    """floor, round, truncate: the quotient only (Lisp's second value, the remainder, is dropped)."""
    def divide(form: str, values: list[Any], env: Env) -> Any:
        number, *divisor = _numbers(form, values)
        if divisor and divisor[0] == 0:
            raise LispError(f"{form}: division by zero", form)
        return int(fn(number / divisor[0] if divisor else number))

    return divide


def _sqrt(form: str, values: list[Any], env: Env) -> Any:
    (x,) = _numbers(form, values)
    if x < 0:
        raise LispError(f"SQRT: {lisp_repr(x)} is negative (complex numbers are not supported)", form)
    return math.sqrt(x)


def _expt(form: str, values: list[Any], env: Env) -> Any:
    base, power = _numbers(form, values)
    if isinstance(power, int) and power < 0 and isinstance(base, int):
        return _divide_two(1, base ** -power)
    try:
        return base ** power
    except (OverflowError, ZeroDivisionError) as exc:
        raise LispError(f"EXPT: {exc}", form) from None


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
    "ACT-R-RANDOM": _random,
    "ACT-R-NOISE": _noise,
    "TRIGGER-REWARD": _trigger_reward,
    **{name: lambda form, values, env: _dispatch(form.lower(), values, env) for name in MODEL_COMMANDS},
    "STRINGP": _one(lambda v: _truth(is_tagged(v, "str"))),
    "LISTP": _one(lambda v: _truth(v is None or is_tagged(v, "list"))),
    "CONSP": _one(lambda v: _truth(is_tagged(v, "list"))),
    "ATOM": _one(lambda v: _truth(not is_tagged(v, "list"))),
    "NUMBERP": _one(lambda v: _truth(is_number(v))),
    "INTEGERP": _one(lambda v: _truth(is_number(v) and isinstance(v, int))),
    "FLOATP": _one(lambda v: _truth(isinstance(v, float))),
    "SYMBOLP": _one(lambda v: _truth(v is None or v is True or (isinstance(v, str)))),
    "ZEROP": _numeric(lambda x: _truth(x == 0)),
    "PLUSP": _numeric(lambda x: _truth(x > 0)),
    "MINUSP": _numeric(lambda x: _truth(x < 0)),
    "EVENP": lambda form, values, env: _truth(_index(form, abs(_numbers(form, values)[0])) % 2 == 0),
    "ODDP": lambda form, values, env: _truth(_index(form, abs(_numbers(form, values)[0])) % 2 == 1),
    "EQL": lambda form, values, env: _truth(_eql(*values)),
    "EQUALP": lambda form, values, env: _truth(_equalp(*values)),
    "STRING=": lambda form, values, env: _truth(
        _string_designator(form, values[0]) == _string_designator(form, values[1])),
    "MEMBER": _member,
    "CONS": _cons,
    "SECOND": _item(1),
    "THIRD": _item(2),
    "NTH": _nth,
    "NTHCDR": _nthcdr,
    "LAST": lambda form, values, env: make_list(list_items(values[0], form)[-1:]),
    "APPEND": _append,
    "REVERSE": _reverse,
    "MAPCAR": _mapcar,
    "FUNCALL": _funcall,
    "APPLY": _apply,
    "STRING-UPCASE": _case_of(str.upper),
    "STRING-DOWNCASE": _case_of(str.lower),
    "STRING": _case_of(lambda text: text),
    "PRINC-TO-STRING": lambda form, values, env: lisp_string(lisp_princ(values[0])),
    "PRIN1-TO-STRING": _write_to_string,
    "SYMBOL-NAME": _symbol_name,
    "SUBSEQ": _subseq,
    "FLOOR": _divisions(math.floor),
    "ROUND": _divisions(round),
    "TRUNCATE": _divisions(math.trunc),
    "FLOAT": _numeric(float),
    "SQRT": _sqrt,
    "EXPT": _expt,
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
    if is_tagged(value, "list") or is_tagged(value, "quote"):
        return _walked(value, lambda item: substitute(item, variables))
    return value


def _replaced(value: Any, variables: Mapping[str, Any]) -> Any:
    """`substitute` that leaves a symbol like =x alone when it is no production variable."""
    if is_tagged(value, "var"):
        return variables.get(value[1], value)
    if is_tagged(value, "list") or is_tagged(value, "quote"):
        return _walked(value, lambda item: _replaced(item, variables))
    return value


def _walked(value: tuple, each: Callable[[Any], Any]) -> tuple:
    tag, body = value
    return (tag, tuple(each(item) for item in body)) if tag == "list" else (tag, each(body))


def output_text(args: Any, variables: Mapping[str, Any]) -> str:
    """The line `!output!` prints, as ACT-R's print-production-output formats it.

    `args` is either one value (an atom, printed with ~s, or a `("list", ...)`) or a plain
    tuple holding the items of the output list. A list starting with a string is a format
    control string applied to the rest; any other list prints each item with ~s and a space.
    """
    if is_tagged(args, "quote"):
        args = ("QUOTE", args[1])  # `!output! '(…)` is the list (quote (…)) to ACT-R
    elif is_tagged(args) or not isinstance(args, tuple):
        if not is_tagged(args, "list"):
            return lisp_repr(substitute(args, variables))
        args = args[1]
    items = [substitute(item, variables) for item in args]
    if items and is_tagged(args[0], "str"):
        return format_directives(items[0][1], items[1:], "!OUTPUT!")
    return "".join(lisp_repr(item) + " " for item in items)
