"""The Lisp a model writes, checked before it can run: at top level (defun, setq, defvar ...)
and in `!eval!`/`!bind!`/`!output!`.

Every operator must be in `ruletables.lisp_forms.SAFE_FORMS` or be one of the model's own
`defun`s, with an argument count it accepts; a variable must be a local one (a parameter, a
`let`, a `dolist` ...) or a `*global*`. Lisp that would reach files, processes or the Lisp
system (`open`, `load`, `eval` ...) is refused by name. Nothing here evaluates anything.
"""
from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Protocol

from dsl import nodes as n
from dsl.errors import Span
from dsl.forms import unknown_hint
from dsl.sexpr import Datum, FunctionRef, SList, String, Symbol, describe
from ruletables.lisp_forms import GLOBAL_DEFINERS, SAFE_FORMS, TOPLEVEL_FORMS, UNSAFE_FORMS, is_global_name

Arity = tuple[int, "int | None"]

SUBSET_HINT = ("setq, defvar, defparameter, defun, let, if, cond, case, dolist, concatenate, format nil ~a, "
               "equal, string-equal, arithmetic, comparisons, and/or/not ...")
_ASSIGNERS = ("SETQ", "SETF", "PUSH", "POP", "INCF", "DECF")
_CONSTANTS = ("T", "NIL")


class Reporter(Protocol):
    """What the checker reports to: compiler.check.Report, or anything with error()."""

    def error(self, span: Span, message: str) -> None: ...


def _arity_text(least: int, most: int | None) -> str:
    if most == least:
        return f"{least} argument{'' if least == 1 else 's'}"
    if most is None:
        return f"{least} or more arguments"
    return f"{least} to {most} arguments"


def defun_arity(datum: SList) -> tuple[str, Arity] | None:
    """(name, (least, most)) of a top-level `(defun name (params) ...)`, None for another form."""
    items = datum.items
    if datum.head() != "DEFUN" or len(items) < 3 or not isinstance(items[1], Symbol) or not isinstance(items[2], SList):
        return None
    least, optional, rest, mode = 0, 0, False, "required"
    for param in items[2].items:
        name = param.name if isinstance(param, Symbol) else None
        if name in ("&OPTIONAL", "&REST"):
            mode = name
        elif mode == "required":
            least += 1
        elif mode == "&OPTIONAL":
            optional += 1
        else:
            rest = True
    return items[1].name, (least, None if rest else least + optional)


def toplevel_functions(forms: Iterable[n.LispForm]) -> dict[str, Arity]:
    found = (defun_arity(form.datum) for form in forms)
    return dict(f for f in found if f is not None)


@dataclass
class LispChecker:
    report: Reporter
    context: str  # how a message starts: "!eval!", "!bind!", "top level"
    functions: Mapping[str, Arity]

    def toplevel(self, datum: SList) -> None:
        head = datum.items[0]
        name = head.name if isinstance(head, Symbol) else None
        if name in TOPLEVEL_FORMS or name in UNSAFE_FORMS or name in self.functions:
            self.form(datum, frozenset(), toplevel=True)
        else:
            self.report.error(head.span, f"unknown top-level form {describe(head)}{unknown_hint(name)}")

    def form(self, expr: Datum, scope: frozenset[str], toplevel: bool = False) -> None:
        if isinstance(expr, Symbol):
            self._variable(expr, scope)
        elif isinstance(expr, FunctionRef):
            target = expr.datum
            if not (isinstance(target, Symbol) and (target.name in SAFE_FORMS or target.name in self.functions)):
                self.report.error(expr.span, f"{self.context}: #'{getattr(target, 'text', '...')} is not a function "
                                             f"a model may call")
        elif isinstance(expr, SList) and expr.items:
            self._call(expr, scope, toplevel)

    def body(self, items: Iterable[Datum], scope: frozenset[str]) -> None:
        for item in items:
            self.form(item, scope)

    def _variable(self, sym: Symbol, scope: frozenset[str]) -> None:
        if sym.is_variable or sym.is_keyword or sym.name in _CONSTANTS or sym.name in scope or is_global_name(sym.name):
            return
        self.report.error(sym.span, f"{self.context}: {sym.text} is neither a local variable nor a global *name*")

    def _call(self, expr: SList, scope: frozenset[str], toplevel: bool) -> None:
        head, args = expr.items[0], expr.items[1:]
        if isinstance(head, String):  # ("command" ...): an ACT-R command, known only when it runs
            self.body(args, scope)
            return
        if not isinstance(head, Symbol):
            self.report.error(head.span, f"{self.context}: expected an operator, found {describe(head)}")
            return
        name = head.name
        if name in UNSAFE_FORMS:
            self.report.error(head.span, f"{self.context}: ({head.text} ...) is not allowed: a model cannot reach "
                                         f"files, processes or the Lisp system")
            return
        if name in SAFE_FORMS:
            least, most = SAFE_FORMS[name]
        elif name in self.functions:
            least, most = self.functions[name]
        else:
            self.report.error(head.span, f"{self.context}: ({head.text} ...) is not in the supported Lisp subset "
                                         f"({SUBSET_HINT})")
            return
        if len(args) < least or (most is not None and len(args) > most):
            self.report.error(head.span, f"{self.context}: ({head.text} ...) takes {_arity_text(least, most)}, "
                                         f"found {len(args)}")
            return
        special = _SPECIAL.get(name)
        if special is None:
            self.body(args, scope)
        elif name == "DEFUN" and not toplevel:
            self.report.error(head.span, f"{self.context}: (defun ...) belongs at the top level of the file")
        else:
            special(self, head, args, scope)

    # ---- special forms: what each binds and which of its parts are evaluated

    def _target(self, form: Symbol, target: Datum, scope: frozenset[str], locals_too: bool = True) -> None:
        ok = isinstance(target, Symbol) and not target.is_keyword and not target.is_variable and (
            is_global_name(target.name) or (locals_too and target.name in scope))
        if not ok:
            what = "a local variable or a global *name*" if locals_too else "a global *name*"
            self.report.error(target.span, f"{self.context}: {form.text} may only assign {what}, found {describe(target)}")

    def _assign(self, head: Symbol, args: tuple[Datum, ...], scope: frozenset[str]) -> None:
        if head.name in ("SETQ", "SETF"):
            if len(args) % 2:
                self.report.error(head.span, f"{self.context}: {head.text} needs a value for every variable")
            targets, values = args[::2], args[1::2]
        elif head.name == "PUSH":
            targets, values = args[1:], args[:1]
        else:
            targets, values = args[:1], args[1:]
        for target in targets:
            self._target(head, target, scope)
        self.body(values, scope)

    def _define_global(self, head: Symbol, args: tuple[Datum, ...], scope: frozenset[str]) -> None:
        self._target(head, args[0], scope, locals_too=False)
        self.body(args[1:], scope)

    def _names(self, head: Symbol, datum: Datum, what: str) -> list[Datum]:
        """The items of a list a special form expects (bindings, parameters, a loop spec)."""
        if not isinstance(datum, SList):
            self.report.error(datum.span, f"{self.context}: {head.text} expects {what}, found {describe(datum)}")
            return []
        return list(datum.items)

    def _local(self, head: Symbol, datum: Datum) -> str | None:
        if isinstance(datum, Symbol) and not datum.is_keyword and not datum.is_variable and datum.name not in _CONSTANTS:
            return datum.name
        self.report.error(datum.span, f"{self.context}: {head.text}: {describe(datum)} cannot name a variable")
        return None

    def _defun(self, head: Symbol, args: tuple[Datum, ...], scope: frozenset[str]) -> None:
        name = args[0]
        if not isinstance(name, Symbol) or name.is_keyword or name.name in SAFE_FORMS or name.name in UNSAFE_FORMS:
            self.report.error(name.span, f"{self.context}: defun cannot define {describe(name)}")
        params: set[str] = set()
        for param in self._names(head, args[1], "a parameter list"):
            if isinstance(param, Symbol) and param.name in ("&OPTIONAL", "&REST"):
                continue
            if isinstance(param, SList) and param.items:  # (name default) after &optional
                local = self._local(head, param.items[0])
                self.body(param.items[1:], scope | params)
            else:
                local = self._local(head, param)
            if local:
                params.add(local)
        self.body(args[2:], scope | params)

    def _let(self, head: Symbol, args: tuple[Datum, ...], scope: frozenset[str]) -> None:
        inner = set(scope)
        for binding in self._names(head, args[0], "a list of bindings"):
            if isinstance(binding, SList) and 1 <= len(binding.items) <= 2:
                local = self._local(head, binding.items[0])
                self.body(binding.items[1:], frozenset(inner) if head.name == "LET*" else scope)
            else:
                local = self._local(head, binding)
            if local:
                inner.add(local)
        self.body(args[1:], frozenset(inner))

    def _loop(self, head: Symbol, args: tuple[Datum, ...], scope: frozenset[str]) -> None:
        spec = self._names(head, args[0], "(variable value [result])")
        if not spec:
            return
        if not 2 <= len(spec) <= 3:
            self.report.error(args[0].span, f"{self.context}: {head.text} expects (variable value [result])")
            return
        local = self._local(head, spec[0])
        self.form(spec[1], scope)
        inner = scope | {local} if local else scope
        self.body(spec[2:], inner)
        self.body(args[1:], inner)

    def _cond(self, head: Symbol, args: tuple[Datum, ...], scope: frozenset[str]) -> None:
        for clause in args:
            if not (isinstance(clause, SList) and clause.items):
                self.report.error(clause.span, f"{self.context}: a cond clause is (test form ...), found {describe(clause)}")
                continue
            self.body(clause.items, scope)

    def _case(self, head: Symbol, args: tuple[Datum, ...], scope: frozenset[str]) -> None:
        self.form(args[0], scope)
        for clause in args[1:]:
            if not (isinstance(clause, SList) and clause.items):
                self.report.error(clause.span, f"{self.context}: a case clause is (keys form ...), found {describe(clause)}")
                continue
            self.body(clause.items[1:], scope)  # the keys are data, not evaluated

    def _return_from(self, head: Symbol, args: tuple[Datum, ...], scope: frozenset[str]) -> None:
        if not isinstance(args[0], Symbol):
            self.report.error(args[0].span, f"{self.context}: return-from names a block, found {describe(args[0])}")
        self.body(args[1:], scope)


_SPECIAL = {
    **{name: LispChecker._assign for name in _ASSIGNERS},
    **{name: LispChecker._define_global for name in GLOBAL_DEFINERS if name != "SETQ"},
    "DEFUN": LispChecker._defun,
    "LET": LispChecker._let,
    "LET*": LispChecker._let,
    "DOLIST": LispChecker._loop,
    "DOTIMES": LispChecker._loop,
    "COND": LispChecker._cond,
    "CASE": LispChecker._case,
    "RETURN-FROM": LispChecker._return_from,
}
