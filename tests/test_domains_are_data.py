"""Domain knowledge lives only in domains/: no object, surface, noun or trial sentence of any
domain may appear in the code of dsl/, geometry/, compiler/ or runtime/."""
from __future__ import annotations

import re
from pathlib import Path

import pytest

from compiler.build import load_model

ROOT = Path(__file__).resolve().parents[1]
CODE = [p for package in ("dsl", "geometry", "compiler", "runtime") for p in sorted((ROOT / package).rglob("*"))
        if p.suffix in (".py", ".lark", ".j2")]
DOMAINS = sorted(p for p in (ROOT / "domains").iterdir() if p.is_dir())
# The recogniser's own model files are named by its makers ("en-us-phone.lm.bin"): a name,
# not domain knowledge, whatever a domain calls its objects.
EXTERNAL_FILE = re.compile(r"[\w.-]+\.(?:lm\.bin|dict)\b")
# Ray names the call that runs a task `.remote(...)`: its API, not a domain's remote control.
RAY_CALL = re.compile(r"\.remote\(")


def _domain_words(domain_dir: Path) -> set[str]:
    domain = load_model(domain_dir)["DOMAIN"]
    # Objects, containers and surfaces are the domain's things; a noun such as "table" is
    # also an everyday word of code (rule tables), so the vocabulary is left out.
    names = set(domain["objects"]) | set(domain["surfaces"]) | set(domain["containers"])
    return {n.lower() for n in names}


def _sentences(domain_dir: Path) -> set[str]:
    domain = load_model(domain_dir)["DOMAIN"]
    said = {t["say"] for t in domain["trials"]} | {r for t in domain["trials"] for r in t["replies"]}
    said |= {text for chain in domain["chains"].values() for _, text in chain["turns"]}
    return {s for s in said if len(s.split()) > 2}


def test_there_are_domains():
    assert DOMAINS, "no domain under domains/"


@pytest.mark.parametrize("domain_dir", DOMAINS, ids=lambda p: p.name)
def test_no_domain_word_in_code(domain_dir):
    words = _domain_words(domain_dir)
    assert words
    pattern = re.compile(r"\b(" + "|".join(sorted(map(re.escape, words))) + r")\b", re.IGNORECASE)
    found = [f"{path.relative_to(ROOT)}:{i}: {m.group(0)}"
             for path in CODE for i, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1)
             for m in [pattern.search(RAY_CALL.sub("(", EXTERNAL_FILE.sub("", line)))] if m]
    assert found == []


@pytest.mark.parametrize("domain_dir", DOMAINS, ids=lambda p: p.name)
def test_no_domain_sentence_in_code(domain_dir):
    sentences = _sentences(domain_dir)
    assert sentences
    code = {path: path.read_text(encoding="utf-8").lower() for path in CODE}
    found = [f"{path.relative_to(ROOT)}: {s!r}" for s in sentences for path, text in code.items() if s.lower() in text]
    assert found == []


LIBRARY = sorted((ROOT / "runtime" / "models").glob("*.lisp"))


@pytest.mark.parametrize("domain_dir", DOMAINS, ids=lambda p: p.name)
def test_the_shared_model_names_no_thing_of_a_domain(domain_dir):
    """Its productions and default chains read places from memory (on-setting), never by name."""
    assert LIBRARY
    pattern = re.compile(r"\b(" + "|".join(sorted(map(re.escape, _domain_words(domain_dir)))) + r")\b", re.IGNORECASE)
    found = [f"{path.relative_to(ROOT)}:{i}: {m.group(0)}"
             for path in LIBRARY for i, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1)
             for m in [pattern.search(line)] if m]
    assert found == []
