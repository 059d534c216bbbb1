"""The JSGF generator: golden text for the test vocabulary, every protocol sentence in its
language, other sentences out of it, and parts pruned when a domain lacks their words."""
from __future__ import annotations

import pytest

from compiler.speech_grammar import RARE_WEIGHT, speech_grammar, spoken_words
from voice_data import DATA
from grammar_matcher import accepts

GOLDEN = DATA / "vocabulary.jsgf"


def _words(pos: str, *words: str) -> dict:
    return {w.upper(): {"pos": pos, "sense": w.upper(), "act": None} for w in words}


def test_the_grammar_of_the_test_vocabulary_is_the_golden_one(domain):
    # To accept a deliberate change, write speech_grammar(domain).text to the golden file.
    assert speech_grammar(domain).text == GOLDEN.read_text()


def test_every_protocol_sentence_is_in_the_language(domain, sentences):
    rules = speech_grammar(domain).rules
    assert len(sentences) >= 20
    rejected = [s for s in sentences if not accepts(rules, spoken_words(s))]
    assert not rejected


@pytest.mark.parametrize("text", [
    "could you please give me the fork",
    "put the glass on the plate",
    "take the spoon and put it under the plate",
    "yes please",
])
def test_commands_and_answers_of_the_same_shapes_are_in_it(domain, text):
    assert accepts(speech_grammar(domain).rules, spoken_words(text))


@pytest.mark.parametrize("text", [
    "the fork",                      # no verb
    "give me",                       # no object
    "give me the fork the",          # fillers end a command only inside an answer
    "place the napkin on",           # a relation needs its anchor
    "yes no",
    "fork give",
    "",
])
def test_other_word_strings_are_not(domain, text):
    assert not accepts(speech_grammar(domain).rules, spoken_words(text))


def test_the_words_are_the_vocabulary_and_the_stop_words(domain):
    # All but "a": the article of the shapes is "the" (an "a" heard instead costs a word, and
    # the robot drops both).
    expected = {w.lower() for w in domain["vocabulary"]} | {w.lower() for w in domain["stop_words"]}
    assert set(speech_grammar(domain).words) == expected - {"a"}


def test_a_domain_without_positions_has_no_relations():
    grammar = speech_grammar({"vocabulary": _words("VERB", "lift") | _words("NOUN", "box"), "stop_words": ("THE",)})
    assert "relation" not in grammar.rules and "then" not in grammar.rules and "answer" not in grammar.rules
    assert "<relation>" not in grammar.text
    assert accepts(grammar.rules, ["lift", "the", "box"])


def test_a_domain_without_stop_words_has_no_function_words():
    grammar = speech_grammar({"vocabulary": _words("VERB", "lift") | _words("NOUN", "box") | _words("POSITION", "on"),
                              "stop_words": ()})
    assert not {"opening", "closing", "article", "then"} & set(grammar.rules)
    assert f"<acting> = <verb> <object> (/1/ <NULL> | /{RARE_WEIGHT:g}/ <relation>);" in grammar.text.splitlines()
    assert "<object> = <noun>;" in grammar.text.splitlines()
    assert accepts(grammar.rules, ["lift", "box", "on", "box"])
    assert not accepts(grammar.rules, ["lift", "the", "box"])


def test_answers_alone_make_a_grammar():
    grammar = speech_grammar({"vocabulary": _words("ANSWER", "yes", "no"), "stop_words": ()})
    assert grammar.text.splitlines()[3:] == ["public <utterance> = <answer>;", "<answer> = <reply>;", "<reply> = no | yes;"]


def test_a_domain_without_words_to_hear_is_refused():
    with pytest.raises(ValueError, match="no words to hear"):
        speech_grammar({"vocabulary": _words("NOUN", "box"), "stop_words": ()})


def test_a_word_that_cannot_be_spoken_is_refused():
    with pytest.raises(ValueError, match="'BOX-2' cannot be spoken"):
        speech_grammar({"vocabulary": _words("VERB", "lift") | _words("NOUN", "box-2"), "stop_words": ()})


def test_spoken_words_are_lower_case_without_punctuation():
    assert spoken_words("Yes, I do!") == ["yes", "i", "do"]
    assert spoken_words("  Don't  stop.") == ["don't", "stop"]


def test_rare_parts_are_weighted_against_the_common_ones():
    grammar = speech_grammar({"vocabulary": _words("VERB", "lift") | _words("NOUN", "box")
                              | {"IT": {"pos": "PRONOUN", "sense": "OBJECT", "act": None}}, "stop_words": ("THE",)})
    assert f"<object> = /1/ the <noun> | /{RARE_WEIGHT:g}/ <object-pronoun>;" in grammar.text.splitlines()
    assert accepts(grammar.rules, ["lift", "it"]) and accepts(grammar.rules, ["lift", "the", "box"])
