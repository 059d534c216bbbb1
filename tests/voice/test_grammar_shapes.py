"""The command shapes of every domain's grammar: each protocol sentence is in it, and the
sentences a recogniser could make of it by inserting, doubling or swapping a word are not —
above all a stop-word between article and noun ("give me the i napkin")."""
from __future__ import annotations

from pathlib import Path

import pytest

from compiler.build import load_model
from compiler.speech_grammar import speech_grammar, spoken_words
from grammar_matcher import accepts
from runtime.voice.loopback import partner_sentences
from runtime.voice.stt import Recogniser

ROOT = Path(__file__).resolve().parents[2]
DIRS = sorted(p for base in (ROOT / "domains", ROOT / "tests" / "data" / "domains") for p in base.iterdir() if p.is_dir())


@pytest.fixture(scope="module", params=DIRS, ids=[p.name for p in DIRS])
def domain(request) -> dict:
    return load_model(request.param)["DOMAIN"]


def _pos(domain: dict, pos: str) -> list[str]:
    return sorted(w.lower() for w, entry in domain["vocabulary"].items() if entry["pos"] == pos)


def _said(domain: dict) -> list[list[str]]:
    return [spoken_words(s) for s in partner_sentences(domain)]


def _article_nouns(domain: dict) -> list[tuple[list[str], int]]:
    """Each protocol sentence with the index of a noun that follows an article."""
    articles, nouns = {"the", "a", "an", "my", "some"}, set(_pos(domain, "NOUN"))
    return [(words, i) for words in _said(domain) for i in range(1, len(words))
            if words[i] in nouns and words[i - 1] in articles]


def test_every_protocol_sentence_is_in_the_grammar(domain):
    rules = speech_grammar(domain).rules
    said = partner_sentences(domain)
    assert said
    assert [s for s in said if not accepts(rules, spoken_words(s))] == []


def test_the_grammar_hears_only_the_domain_s_words(domain):
    listed = {w.lower() for w in domain["vocabulary"]} | {w.lower() for w in domain["stop_words"]}
    assert set(speech_grammar(domain).words) <= listed


def test_no_stop_word_stands_between_article_and_noun(domain):
    rules = speech_grammar(domain).rules
    cases = _article_nouns(domain)
    assert cases
    inserted = [" ".join(words[:i] + [stop.lower()] + words[i:]) for words, i in cases for stop in domain["stop_words"]]
    assert [s for s in inserted if accepts(rules, s.split())] == []


def test_a_noun_twice_is_not_a_command(domain):
    rules = speech_grammar(domain).rules
    doubled = [" ".join(words[:i + 1] + [words[i]] + words[i + 1:]) for words, i in _article_nouns(domain)]
    assert [s for s in doubled if accepts(rules, s.split())] == []


def test_a_verb_where_a_noun_stands_is_not_a_command(domain):
    rules = speech_grammar(domain).rules
    swapped = [" ".join(words[:i] + [verb] + words[i + 1:]) for words, i in _article_nouns(domain)
               for verb in _pos(domain, "VERB")]
    assert [s for s in swapped if accepts(rules, s.split())] == []


def test_a_word_outside_the_vocabulary_is_not_heard(domain):
    rules = speech_grammar(domain).rules
    stranger = "zebra"
    assert stranger.upper() not in domain["vocabulary"] and stranger.upper() not in domain["stop_words"]
    replaced = [" ".join(words[:i] + [stranger] + words[i + 1:]) for words, i in _article_nouns(domain)]
    assert replaced and not any(accepts(rules, s.split()) for s in replaced)


def test_the_grammar_loads_in_pocketsphinx(domain):
    Recogniser(speech_grammar(domain).text)


# ---- the shapes, in the table-setting domain (the example) --------------------------

@pytest.fixture(scope="module")
def table() -> dict:
    return load_model(ROOT / "domains" / "table_setting")["DOMAIN"]


@pytest.mark.parametrize("text", [
    "give me the napkin",
    "could you please give me the napkin",
    "can you pick the knife please",
    "would you place the fork near the glass",
    "please pick the spoon",
    "pick the knife and place it on the plate",
    "take the fork and put it at the left of the plate",
    "place the glass on top of the knife",
    "give the spoon to me",
    "yes i do",
    "no",
    "yes please",
    "give me the glass",      # an answer may be a command
    # a session's richer requests: a pronoun, two tasks, a taught rule, a whole goal
    "place it on the plate",
    "put the spoon there",
    "put the fork at the left of the plate and the knife at the right of it",
    "the spoon goes at the right of the knife",
    "set the table",
])
def test_commands_and_answers_of_the_shapes_are_heard(table, text):
    assert accepts(speech_grammar(table).rules, text.split())


@pytest.mark.parametrize("text", [
    "give me the i napkin",
    "give me the the napkin",
    "the give me napkin",
    "pick me the knife",             # "me" only after a verb whose act is GIVE
    "give me the napkin on the plate",
    "pick the knife and place it",   # the second clause needs its place
    "place the fork at the left of the plate and the knife",   # and so does a second task
    "the spoon goes",                # a taught rule needs its place
    "goes the spoon at the right of the knife",
    "put there the spoon",
    "pick the knife and",
    "place the napkin at the of the fork",
    "place the napkin at left the fork",
    "place the napkin left of the fork",   # a position is said with its whole phrase
    "give me knife",                       # the article is required where the domain has it
    "give me a knife",                     # and it is "the": "a" and "the" were confused
    "yes the",
    "i do",
    "please",
    "could you",
])
def test_other_word_strings_are_not(table, text):
    assert not accepts(speech_grammar(table).rules, text.split())


# ---- pruning: a part needs the domain's words ------------------------------------------------

def _domain(stop_words: tuple[str, ...], **pos: tuple[tuple[str, str | None], ...]) -> dict:
    names = {"verbs": "VERB", "nouns": "NOUN", "positions": "POSITION", "answers": "ANSWER"}
    return {"vocabulary": {w.upper(): {"pos": names[kind], "sense": w.upper(), "act": act}
                           for kind, words in pos.items() for w, act in words},
            "stop_words": tuple(w.upper() for w in stop_words)}


def test_a_shape_word_the_domain_does_not_list_is_not_heard():
    small = _domain(("the", "you", "please"), verbs=(("lift", "PICK"),), nouns=(("box", None),))
    grammar = speech_grammar(small)
    assert set(grammar.words) == {"lift", "box", "the", "please"}  # "you" needs "could", "can" or "would"
    assert accepts(grammar.rules, "please lift the box please".split())
    assert not accepts(grammar.rules, "could you lift the box".split())
    assert not accepts(grammar.rules, "lift a box".split())


def test_a_stop_word_no_shape_names_is_who_receives():
    bar = _domain(("the", "to", "my", "child"), verbs=(("serve", "GIVE"), ("pick", "PICK")), nouns=(("tea", None),))
    rules = speech_grammar(bar).rules
    assert accepts(rules, "serve the tea to my child".split())
    assert not accepts(rules, "pick the tea to my child".split())
    assert not accepts(rules, "serve the child".split())


def test_a_position_s_phrase_keeps_the_words_the_domain_lists():
    def grammar(*stop_words):
        return speech_grammar(_domain(stop_words, verbs=(("put", "PLACE"),), nouns=(("box", None),),
                                      positions=(("left", None), ("on", None))))
    full, bare = grammar("the", "at", "of"), grammar()
    assert accepts(full.rules, "put the box at the left of the box".split())
    assert not accepts(full.rules, "put the box left the box".split())
    assert accepts(bare.rules, "put box left box".split()) and accepts(bare.rules, "put box on box".split())
    assert set(bare.words) == {"put", "box", "left", "on"}


@pytest.fixture(scope="module")
def desk() -> dict:
    return load_model(ROOT / "domains" / "household")["DOMAIN"]


@pytest.mark.parametrize("text, heard", [
    ("the phone is mine", True),      # a taught fact: an owner word where a rule has its place
    ("the remote is yours", True),
    ("the phone is", False),
    ("is the phone mine", False),
    ("the phone is mine at the left of the mat", False),
])
def test_a_taught_fact_is_heard(desk, text, heard):
    assert accepts(speech_grammar(desk).rules, text.split()) is heard
