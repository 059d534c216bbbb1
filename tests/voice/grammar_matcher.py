"""A tiny recogniser over a generated grammar's structure: does the rule set accept these words?"""
from __future__ import annotations

from compiler.speech_grammar import PUBLIC, Alt, Expr, Opt, Rare, Ref, Repeat, Seq


def _ends(rules: dict[str, Expr], expr: Expr, words: list[str], start: int) -> set[int]:
    """Every position where a match of `expr` that begins at `start` can end."""
    if isinstance(expr, str):
        return {start + 1} if start < len(words) and words[start] == expr else set()
    if isinstance(expr, Ref):
        return _ends(rules, rules[expr.rule], words, start)
    if isinstance(expr, Opt):
        return {start} | _ends(rules, expr.item, words, start)
    if isinstance(expr, Rare):
        return _ends(rules, expr.item, words, start)
    if isinstance(expr, Alt):
        return set().union(*(_ends(rules, item, words, start) for item in expr.items))
    if isinstance(expr, Seq):
        here = {start}
        for item in expr.items:
            here = set().union(*(_ends(rules, item, words, i) for i in here)) if here else set()
        return here
    if isinstance(expr, Repeat):
        found, frontier = set(), {start}
        while frontier:
            frontier = set().union(*(_ends(rules, expr.item, words, i) for i in frontier)) - found
            found |= frontier
        return found
    raise TypeError(expr)


def accepts(rules: dict[str, Expr], words: list[str]) -> bool:
    return len(words) in _ends(rules, rules[PUBLIC], words, 0)
