"""The reader: the lark grammar's options and every reader feature, with exact spans."""
from __future__ import annotations

import pytest

from hypothesis import given, settings
from hypothesis import strategies as st
from lark import Transformer

from dsl.errors import Span
from dsl.reader import make_parser, read
from dsl.sexpr import Char, FunctionRef, Number, Quote, SList, String, Symbol


def span(line, column, end_line, end_column, file="<string>"):
    return Span(file, line, column, end_line, end_column)


def one(text):
    [datum] = read(text)
    return datum


def test_parser_is_strict_lalr_with_the_contextual_lexer_building_data_inline():
    parser = make_parser()
    assert parser.options.parser == "lalr"
    assert parser.options.lexer == "contextual"
    assert parser.options.strict is True
    # the data is built as rules reduce, so no parse tree is ever made
    assert isinstance(parser.options.transformer, Transformer)


def test_strict_construction_finds_no_terminal_collisions():
    # strict=True makes lark refuse colliding terminals; building must succeed
    parser = make_parser(debug=False)
    assert sorted(t.name for t in parser.terminals) == [
        "BAR_SYMBOL", "BLOCK_COMMENT", "CHAR", "FLAT_LIST", "FUNCTION_QUOTE", "LINE_COMMENT", "LPAR", "NUMBER",
        "QUOTE", "RPAR", "STRING", "SYMBOL", "WHITESPACE"]


def test_clear_all_and_define_model():
    data = read("(clear-all)\n(define-model count\n  (sgp :esc t))\n", "m.lisp")
    assert data == [
        SList((Symbol("CLEAR-ALL", "clear-all", span(1, 2, 1, 11, "m.lisp")),), span(1, 1, 1, 12, "m.lisp")),
        SList((Symbol("DEFINE-MODEL", "define-model", span(2, 2, 2, 14, "m.lisp")),
               Symbol("COUNT", "count", span(2, 15, 2, 20, "m.lisp")),
               SList((Symbol("SGP", "sgp", span(3, 4, 3, 7, "m.lisp")),
                      Symbol(":ESC", ":esc", span(3, 8, 3, 12, "m.lisp")),
                      Symbol("T", "t", span(3, 13, 3, 14, "m.lisp"))), span(3, 3, 3, 15, "m.lisp"))),
              span(2, 1, 3, 16, "m.lisp")),
    ]


@pytest.mark.parametrize("text, name", [("goal", "GOAL"), ("Goal", "GOAL"), ("=Retrieval>", "=RETRIEVAL>"),
                                         ("!EVAL!", "!EVAL!"), ("*x*", "*X*"), (":esc", ":ESC"),
                                         ("1+", "1+"), ("-", "-"), ("+", "+"), ("1-", "1-"), ("==>", "==>"),
                                         ("a.b", "A.B"), ("1a", "1A"), ("-x", "-X")])
def test_symbols_are_upper_cased_keeping_their_text(text, name):
    assert one(text) == Symbol(name, text, span(1, 1, 1, 1 + len(text)))


def test_bar_symbols_keep_case():
    assert one("|Mixed Case|") == Symbol("Mixed Case", "|Mixed Case|", span(1, 1, 1, 13))


@pytest.mark.parametrize("text, value", [("0", 0), ("42", 42), ("-7", -7), ("+3", 3), ("10.", 10), (".05", 0.05),
                                         ("-1.5", -1.5), ("1e3", 1000.0), ("2.5E-2", 0.025), ("1d2", 100.0),
                                         ("-.5", -0.5)])
def test_numbers(text, value):
    datum = one(text)
    assert datum == Number(value, text, span(1, 1, 1, 1 + len(text)))
    assert type(datum.value) is type(value)


def test_a_number_needs_the_whole_token():
    assert read("(1+ 2)") == [SList((Symbol("1+", "1+", span(1, 2, 1, 4)), Number(2, "2", span(1, 5, 1, 6))),
                                    span(1, 1, 1, 7))]
    assert one("12abc") == Symbol("12ABC", "12abc", span(1, 1, 1, 6))


@pytest.mark.parametrize("text, value", [('"plain"', "plain"), ('"a\\"b"', 'a"b'), ('"back\\\\slash"', "back\\slash"),
                                         ('"\\n"', "n"), ('""', ""), ('"two\nlines"', "two\nlines"),
                                         ('"(not a list) ;no comment"', "(not a list) ;no comment")])
def test_strings_with_escapes(text, value):
    assert one(text).value == value
    assert isinstance(one(text), String)


def test_string_span_across_lines():
    assert one('"ab\ncd"') == String("ab\ncd", span(1, 1, 2, 4))


def test_line_and_block_comments_are_ignored():
    text = "; a line comment\n#| a block\n   comment (with parens |# (a ; trailing\n b) #|x|#"
    assert read(text) == [SList((Symbol("A", "a", span(3, 29, 3, 30)), Symbol("B", "b", span(4, 2, 4, 3))),
                                span(3, 28, 4, 4))]


def test_quote_and_function_quote():
    assert one("'x") == Quote(Symbol("X", "x", span(1, 2, 1, 3)), span(1, 1, 1, 3))
    assert one("#'car") == FunctionRef(Symbol("CAR", "car", span(1, 3, 1, 6)), span(1, 1, 1, 6))
    assert one("'(a b)") == Quote(SList((Symbol("A", "a", span(1, 3, 1, 4)), Symbol("B", "b", span(1, 5, 1, 6))),
                                        span(1, 2, 1, 7)), span(1, 1, 1, 7))
    assert one("''a") == Quote(Quote(Symbol("A", "a", span(1, 3, 1, 4)), span(1, 2, 1, 4)), span(1, 1, 1, 4))


@pytest.mark.parametrize("text, value", [("#\\c", "c"), ("#\\C", "C"), ("#\\(", "("), ("#\\Space", "Space"),
                                         ("#\\;", ";")])
def test_characters(text, value):
    assert one(text) == Char(value, span(1, 1, 1, 1 + len(text)))


def test_spans_of_a_production_across_lines():
    text = "(p start\n   =goal>  isa count\n==>\n   !stop!)"
    production = one(text)
    assert production.span == span(1, 1, 4, 11)
    assert [item.span for item in production.items] == [
        span(1, 2, 1, 3), span(1, 4, 1, 9), span(2, 4, 2, 10), span(2, 12, 2, 15), span(2, 16, 2, 21),
        span(3, 1, 3, 4), span(4, 4, 4, 10)]
    assert [item.text for item in production.items] == ["p", "start", "=goal>", "isa", "count", "==>", "!stop!"]


def test_tokens_need_no_spaces_between_parens_and_strings():
    assert read('(a"s"(b)\'c)') == [SList((
        Symbol("A", "a", span(1, 2, 1, 3)), String("s", span(1, 3, 1, 6)),
        SList((Symbol("B", "b", span(1, 7, 1, 8)),), span(1, 6, 1, 9)),
        Quote(Symbol("C", "c", span(1, 10, 1, 11)), span(1, 9, 1, 11))), span(1, 1, 1, 12))]


def test_empty_text_and_empty_list():
    assert read("") == []
    assert read("  ; only a comment\n") == []
    assert one("()") == SList((), span(1, 1, 1, 3))


def test_variables_and_keywords():
    assert one("=x").is_variable and not one("=x").is_keyword
    assert one(":esc").is_keyword and not one(":esc").is_variable
    assert not one("=goal>").is_variable
    assert not one("=").is_variable
    assert not one(":").is_keyword


_ATOMS = st.sampled_from(["a", "Goal", "=x", "isa", "1", "-2.5", "1+", "3e2", ".5", "1d3", "x-y", "*g*",
                          "12345678901234567890", "-", "=retrieval>", "1.", "a#b"])
_SPACE = st.sampled_from([" ", "  ", "\n", " \n  ", "\t", "\r\n", "\f"])


@settings(max_examples=200, deadline=None)
@given(st.lists(st.tuples(_SPACE, _ATOMS), max_size=12), _SPACE, st.sampled_from(["", "x\n", "(p\n  "]))
def test_a_flat_list_reads_as_the_general_rule_reads_it(parts, tail, before):
    """A list of plain atoms is read by the FLAT_LIST token; the same atoms followed by a
    string are read by the general list rule. Every atom, with its span, must be the same."""
    body = "".join(space + atom for space, atom in parts) + tail
    flat = read(before + "(" + body + ")" + (")" if before.startswith("(") else ""))
    general = read(before + "(" + body + ' "")' + (")" if before.startswith("(") else ""))
    if before.startswith("("):
        flat, general = [flat[0].items[-1]], [general[0].items[-1]]
    else:
        flat, general = flat[-1:], general[-1:]
    [fast], [slow] = flat, general
    assert fast.items == slow.items[:-1]
    assert (fast.span.line, fast.span.column) == (slow.span.line, slow.span.column)
    last_line = (before + "(" + body + ")").split("\n")[-1]
    assert (fast.span.end_line, fast.span.end_column) == (slow.span.end_line, len(last_line) + 1)
