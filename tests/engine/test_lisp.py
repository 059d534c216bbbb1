"""The `!eval!`/`!bind!`/`!output!` interpreter against hand-worked Lisp values and print forms."""
from __future__ import annotations

import random

import pytest

from compiler.lisp_subset import SAFE_FORMS
from runtime.engine.lisp import Env, LispError, evaluate, lisp_princ, lisp_repr, output_text


def L(*items):
    return ("list", tuple(items))


def S(text):
    return ("str", text)


def ev(expr, variables=None, globals_=None, rng=None):
    return evaluate(expr, Env(variables or {}, globals_ if globals_ is not None else {}, rng))


@pytest.mark.parametrize(
    "expr, expected",
    [
        (L("+", 1, 2, 3), 6),
        (L("+"), 0),
        (L("-", 10, 4, 1), 5),
        (L("-", 3), -3),
        (L("*", 2, 3.5), 7.0),
        (L("/", 12, 4), 3),
        (L("/", 1, 4), 0.25),
        (L("/", 4), 0.25),
        (L("1+", 41), 42),
        (L("1-", 0), -1),
        (L("MOD", -7, 3), 2),
        (L("MOD", 7, -3), -2),
        (L("MIN", 3, 1, 2), 1),
        (L("MAX", 3, 1, 2), 3),
        (L("ABS", -2.5), 2.5),
        (L("=", 2, 2.0), True),
        (L("/=", 1, 2, 1), None),
        (L("/=", 1, 2, 3), True),
        (L("<", 1, 2, 3), True),
        (L("<", 1, 3, 2), None),
        (L(">=", 3, 3, 1), True),
        (L("<=", 2, 1), None),
        (L("AND", 1, 2), 2),
        (L("AND", 1, None, L("/", 1, 0)), None),
        (L("OR", None, ("quote", "X")), "X"),
        (L("OR"), None),
        (L("NOT", None), True),
        (L("NULL", 0), None),
        (L("IF", None, 1, 2), 2),
        (L("IF", None, 1), None),
        (L("WHEN", True, 1, 2), 2),
        (L("UNLESS", True, 1), None),
        (L("PROGN", 1, 2, 3), 3),
        (L("PROGN"), None),
        (L("LIST", 1, ("quote", "A")), L(1, "A")),
        (L("LIST"), None),
        (L("FIRST", ("quote", L("A", "B"))), "A"),
        (L("CAR", None), None),
        (L("REST", ("quote", L("A", "B"))), L("B")),
        (L("CDR", ("quote", L("A"))), None),
        (L("LENGTH", ("quote", L("A", "B", "C"))), 3),
        (L("LENGTH", S("fork")), 4),
        (L("LENGTH", None), 0),
        (L("CONCATENATE", ("quote", "STRING"), S("I have "), S("to")), S("I have to")),
        (L("STRING-EQUAL", S("Fork"), ("quote", "FORK")), True),
        (L("STRING-EQUAL", S("a"), S("b")), None),
        (L("EQUAL", S("a"), S("a")), True),
        (L("EQUAL", S("a"), S("A")), None),
        (L("EQUAL", ("quote", L(1, S("x"))), ("quote", L(1, S("x")))), True),
        (L("EQUAL", 1, 1.0), None),
        (L("EQ", ("quote", "A"), ("quote", "A")), True),
        (L("EQ", 1, True), None),
        (L("WRITE-TO-STRING", S("a")), S('"a"')),
        (L("WRITE-TO-STRING", ("quote", "FOO")), S("FOO")),
        (L("WRITE-TO-STRING", 0.5), S("0.5")),
        (L("FORMAT", None, S("~a is ~s~%"), S("x"), S("y")), S('x is "y"\n')),
        (L("FORMAT", None, S("~A and ~a"), ("quote", "SYM"), 3), S("SYM and 3")),
        (":KEY", ":KEY"),
        (S("text"), S("text")),
        (("quote", L("A", 1)), L("A", 1)),
    ],
)
def test_values(expr, expected):
    assert ev(expr) == expected


def test_variables_and_globals():
    env = Env({"W": S("fork"), "N": 2}, {})
    assert evaluate(L("CONCATENATE", ("quote", "STRING"), S("say "), ("var", "W")), env) == S("say fork")
    assert evaluate(L("DEFVAR", "*COUNT*", L("*", ("var", "N"), 10)), env) == "*COUNT*"
    assert env.globals == {"*COUNT*": 20}
    # defvar leaves a bound global alone; defparameter always assigns
    evaluate(L("DEFVAR", "*COUNT*", 0), env)
    assert env.globals["*COUNT*"] == 20
    evaluate(L("DEFPARAMETER", "*COUNT*", 0), env)
    assert env.globals["*COUNT*"] == 0
    assert evaluate(L("SETQ", "*A*", 1, "*B*", L("1+", "*A*")), env) == 2
    assert env.globals == {"*COUNT*": 0, "*A*": 1, "*B*": 2}
    assert evaluate(L("DEFVAR", "*UNSET*"), env) == "*UNSET*"
    assert "*UNSET*" not in env.globals


def test_random_uses_the_model_generator():
    draws = [ev(L("RANDOM", 10), rng=random.Random(7)) for _ in range(3)]
    expected = random.Random(7).randrange(10)
    assert draws == [expected] * 3
    value = ev(L("RANDOM", 1.0), rng=random.Random(3))
    assert value == random.Random(3).random()


@pytest.mark.parametrize(
    "expr, form",
    [
        (L("EVAL", 1), "EVAL"),
        (L("DEFUN", "CONCATENATE", None), "DEFUN"),
        (L("SETQ", "X", 1), "SETQ"),
        (L("FORMAT", True, S("x")), "FORMAT"),
        (L("CONCATENATE", ("quote", "LIST"), None), "CONCATENATE"),
        (L("+", 1, S("a")), "+"),
        (L("/", 1, 0), "/"),
        (L("NOT", 1, 2), "NOT"),
        (L("RANDOM", 3), "RANDOM"),
        ("*MISSING*", "*MISSING*"),
        ("FORK", "FORK"),
    ],
)
def test_errors_name_the_form(expr, form):
    with pytest.raises(LispError) as caught:
        ev(expr)
    assert caught.value.form == form
    assert form in str(caught.value)


def test_unbound_production_variable():
    with pytest.raises(LispError, match="=w"):
        ev(("var", "W"))


def test_every_form_of_the_subset_is_implemented():
    # any name of the compiler's table can be called without "not in the subset"
    for name in SAFE_FORMS:
        try:
            ev(L(name))
        except LispError as error:
            assert "not in the Lisp subset" not in str(error)


@pytest.mark.parametrize(
    "value, printed, princed",
    [
        (None, "NIL", "NIL"),
        (True, "T", "T"),
        ("FORK", "FORK", "FORK"),
        (S('say "hi"'), '"say \\"hi\\""', 'say "hi"'),
        (L("I", S("x"), 1, None), '(I "x" 1 NIL)', "(I x 1 NIL)"),
        (0.5, "0.5", "0.5"),
        (1.0, "1.0", "1.0"),
        (0.1 + 0.2, "0.3", "0.3"),  # SBCL reads reals as single-floats
        (1e7, "1.0e7", "1.0e7"),
        (1.5e-5, "1.5e-5", "1.5e-5"),
        (-2, "-2", "-2"),
        (("char", "a"), "#\\a", "a"),
    ],
)
def test_print_forms(value, printed, princed):
    assert lisp_repr(value) == printed
    assert lisp_princ(value) == princed


def test_output_lines_as_actr_prints_them():
    # the reference traces: `!output! (I said =w)` with =w bound to "fork"; `(bank is =d)`
    assert output_text(("I", "SAID", ("var", "W")), {"W": S("fork")}) == 'I SAID "fork" '
    assert output_text(L("BANK", "IS", ("var", "D")), {"D": "ZERO"}) == "BANK IS ZERO "
    # a single atom prints with ~s and no trailing space
    assert output_text(("var", "W"), {"W": S("fork")}) == '"fork"'
    assert output_text(3, {}) == "3"
    # a leading string is a format control applied to the rest
    assert output_text((S("heard ~a at ~s"), ("var", "W"), 0.5), {"W": S("fork")}) == "heard fork at 0.5"
    # nothing inside !output! is evaluated
    assert output_text((L("+", 1, 2),), {}) == "(+ 1 2) "
