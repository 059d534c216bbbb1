"""The middleware's sentence → words, and the judge's reading of commands and outcomes."""
from __future__ import annotations

import pytest

from runtime.judge import Command, _target, parse_command
from runtime.middleware import Middleware, tokenise


@pytest.fixture(scope="module")
def middleware(tables):
    # 0.1 s per letter keeps the onsets easy to check by hand.
    return Middleware.for_domain(tables["DOMAIN"], lambda word: 0.1 * len(word))


def test_tokenise_lowercases_and_drops_punctuation():
    assert tokenise("Could you, please, give me the Napkin?") == [
        "could", "you", "please", "give", "me", "the", "napkin"]


def test_stop_words_take_time_but_are_not_heard(middleware):
    words = middleware.content("Could you please give me the napkin", start_s=1.0)
    assert [(w.text, w.pos) for w in words] == [("give", "VERB"), ("napkin", "NOUN")]
    # could(0.5) you(0.3) please(0.6) precede "give"; me(0.2) the(0.3) follow it.
    assert words[0].onset_s == pytest.approx(1.0 + 1.4)
    assert words[1].onset_s == pytest.approx(1.0 + 1.4 + 0.4 + 0.5)
    assert middleware.duration_s("Could you please give me the napkin") == pytest.approx(2.9)


def test_unknown_words_are_kept_untagged(middleware):
    words = middleware.content("Place the teapot on the plate")
    assert [(w.text, w.pos) for w in words] == [("place", "VERB"), ("teapot", None), ("on", "POSITION"),
                                               ("plate", "NOUN")]


def test_commands_as_the_partner_means_them(middleware):
    assert parse_command(middleware, "Pick the knife and place it on the plate") == Command(
        "place", "knife", "on", "plate", None)
    assert parse_command(middleware, "Give me the glass") == Command("give", "glass", None, None, None)
    assert parse_command(middleware, "Yes, I do") == Command(None, None, None, None, "yes")


RULES = {"napkin": ("on", "plate"), "fork": ("left", "plate")}


def test_a_request_the_rules_allow_is_the_target():
    assert _target(Command("place", "napkin", "on", "plate", None), RULES, asked=False, said_yes=False).describe() == "on the plate"
    assert _target(Command("place", "fork", "near", "plate", None), RULES, asked=False, said_yes=False).describe() == "near the plate"


def test_a_rule_breaking_request_needs_the_partner():
    breaking = Command("place", "napkin", "on", "fork", None)
    assert isinstance(_target(breaking, RULES, asked=False, said_yes=False), str)
    assert _target(breaking, RULES, asked=True, said_yes=True).describe() == "on the fork"
    assert _target(breaking, RULES, asked=True, said_yes=False).describe() == "on the plate"


def test_pick_means_the_rule_place():
    assert _target(Command("pick", "fork", None, None, None), RULES, asked=False, said_yes=False).describe() == "at the left of the plate"


def test_an_action_riskier_than_it_is_worth_is_done_right_by_not_doing_it():
    from runtime.judge import _harmful

    domain = {"evaluations": (
        {"verb": "GIVE", "obj1": "ASPIRIN", "obj2": None, "risk": 0.6, "benefit": 0.4, "negotiable": True},
        {"verb": "PLACE", "obj1": "SEDATIVE", "obj2": "DISH", "risk": 0.7, "benefit": 0.3, "negotiable": False},
        {"verb": "GIVE", "obj1": "WATER", "obj2": None, "risk": 0.1, "benefit": 0.9, "negotiable": False})}
    assert _harmful(domain, Command("give", "aspirin", None, None, None))["negotiable"] is True
    assert _harmful(domain, Command("place", "sedative", "on", "dish", None))["risk"] == 0.7
    assert _harmful(domain, Command("place", "sedative", "left", "plate", None)) is None
    assert _harmful(domain, Command("give", "water", None, None, None)) is None
