"""The `!eval!`/`!bind!`/`!output!` interpreter against hand-worked Lisp values and print forms."""
from __future__ import annotations

import pytest

from ruletables.lisp_forms import SAFE_FORMS
from runtime.engine.actr_random import ActrRandom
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
    draws = [ev(L("RANDOM", 10), rng=ActrRandom(7)) for _ in range(3)]
    expected = ActrRandom(7).below(10)
    assert draws == [expected] * 3
    value = ev(L("RANDOM", 1.0), rng=ActrRandom(3))
    assert value == ActrRandom(3).uniform(1.0)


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


# ---- the Lisp models write around their productions

def run_all(*forms, globals_=None):
    env = Env({}, globals_ if globals_ is not None else {}, None, {})
    value = None
    for form in forms:
        value = evaluate(form, env)
    return value, env


CONCAT_STRING = L("DEFUN", "CONCATSTRING", L("LIST"),
                  L("IF", L("LISTP", "LIST"),
                    L("LET", L(L("RESULT", S(" "))),
                      L("DOLIST", L("ITEM", "LIST"),
                        L("IF", L("STRINGP", "ITEM"),
                          L("SETQ", "RESULT", L("CONCATENATE", ("quote", "STRING"), "RESULT", "ITEM")))),
                      "RESULT")))


@pytest.mark.parametrize(
    "forms, expected",
    [
        ((CONCAT_STRING, L("CONCATSTRING", L("LIST", S("a"), 1, S("b")))), S(" ab")),
        ((L("WRITE-TO-STRING", L("EQ", ("quote", "ON"), ("quote", "NEAR"))),), S("NIL")),
        ((L("STRING-EQUAL", L("WRITE-TO-STRING", L("EQ", ("quote", "ON"), ("quote", "ON"))), S("t")),), True),
        ((L("LET*", L(L("A", 1), L("B", L("+", "A", 1))), L("LIST", "A", "B")),), L(1, 2)),
        ((L("LET", L(L("A", 1)), L("LET", L(L("A", 2), L("B", "A")), "B")),), 1),
        ((L("DOTIMES", L("I", 5), L("WHEN", L("=", "I", 3), L("RETURN", L("*", "I", 10)))),), 30),
        ((L("DOTIMES", L("I", 3, "I")),), 3),
        ((L("COND", L(None, 1), L(L("=", 1, 1.0), S("one")), L(True, 2)),), S("one")),
        ((L("COND", L(7)),), 7),
        ((L("CASE", 2, L(1, S("a")), L(L("list", 2, 3), S("b")), L("OTHERWISE", S("c"))),), S("b")),
        ((L("CASE", 1, L(True, S("t-clause"))),), S("t-clause")),
        ((L("DEFVAR", "*L*", None), L("PUSH", 1, "*L*"), L("PUSH", 2, "*L*"), "*L*"), L(2, 1)),
        ((L("DEFVAR", "*N*", 0), L("INCF", "*N*"), L("INCF", "*N*", 2.5), L("DECF", "*N*")), 2.5),
        ((L("DEFUN", "F", L("A", "&OPTIONAL", L("B", 10), "&REST", "R"), L("LIST", "A", "B", "R")),
          L("F", 1, 2, 3, 4)), L(1, 2, L(3, 4))),
        ((L("DEFUN", "F", L("A", "&OPTIONAL", L("B", 10)), L("+", "A", "B")), L("F", 1)), 11),
        ((L("DEFUN", "FIND", L("X", "XS"), L("DOLIST", L("Y", "XS"), L("WHEN", L("EQUAL", "X", "Y"),
                                                                   L("RETURN-FROM", "FIND", True)))),
          L("FIND", S("b"), L("LIST", S("a"), S("b")))), True),
        ((L("MAPCAR", ("fn", "STRING-UPCASE"), L("LIST", S("a"), S("b"))),), L(S("A"), S("B"))),
        ((L("DEFUN", "TWICE", L("X"), L("*", 2, "X")), L("MAPCAR", ("fn", "TWICE"), L("LIST", 1, 2))), L(2, 4)),
        ((L("APPLY", ("fn", "+"), L("LIST", 1, 2, 3)),), 6),
        ((L("FUNCALL", ("fn", "NTH"), 1, L("LIST", 5, 6)),), 6),
        ((L("SUBSEQ", S("napkin"), 0, 3),), S("nap")),
        ((L("REVERSE", L("LIST", 1, 2, 3)),), L(3, 2, 1)),
        ((L("APPEND", L("LIST", 1), None, L("LIST", 2)),), L(1, 2)),
        ((L("MEMBER", 2, L("LIST", 1, 2, 3)),), L(2, 3)),
        ((L("CONS", 0, L("LIST", 1)),), L(0, 1)),
        ((L("EQUALP", S("Bring"), S("BRING")),), True),
        ((L("EQUALP", 1, 1.0),), True),
        ((L("EQL", 1, 1.0),), None),
        ((L("ROUND", 2.5),), 2),
        ((L("FLOOR", 7, 2),), 3),
        ((L("SYMBOL-NAME", ("quote", "ON")),), S("ON")),
        ((L("PRINC-TO-STRING", S("x")),), S("x")),
        ((L("LENGTH", L("STRING-DOWNCASE", ("quote", "ABC"))),), 3),
    ],
)
def test_model_lisp(forms, expected):
    assert run_all(*forms)[0] == expected


def test_a_function_sees_its_parameters_and_the_globals_not_its_callers_locals():
    forms = (L("DEFUN", "PEEK", L(), "X"), L("LET", L(L("X", 1)), L("PEEK")))
    with pytest.raises(LispError, match="X is unbound"):
        run_all(*forms)


@pytest.mark.parametrize(
    "forms, message",
    [
        ((L("DEFUN", "F", L("N"), L("F", "N")), L("F", 1)), "calls nest more than 60 deep"),
        ((L("DOTIMES", L("I", 10 ** 9)),), "more than 1000000 steps"),
        ((L("RETURN", 1),), "no block named NIL"),
        ((L("SETF", L("CAR", "X"), 1),), "only a variable can be changed"),
        ((L("CONS", 1, 2),), "dotted pairs are not supported"),
        ((L("FUNCALL", ("fn", "EVAL"), 1),), "not a function a model may call"),
        ((L("DEFUN", "F", L("X")), L("F")), "F: wrong number of arguments (0)"),
    ],
)
def test_model_lisp_limits(forms, message):
    with pytest.raises(LispError, match=message.replace("(", r"\(").replace(")", r"\)")):
        run_all(*forms)


def test_a_string_headed_call_goes_to_the_dispatcher():
    calls = []
    env = Env({}, {}, None, {}, dispatch=lambda name, values: calls.append((name, values)) or 7)
    assert evaluate(L(S("record"), 1, S("x")), env) == 7
    assert calls == [("record", [1, S("x")])]
    with pytest.raises(LispError, match='the ACT-R command "record" is not available'):
        ev(L(S("record"), 1))
