"""A layout the body cannot make, and placement rules that never reach the anchor, are the
domain's errors at the DSL form that asked for them."""
from __future__ import annotations

import os
from pathlib import Path

import pytest

from compiler.build import load_model
from runtime.body.interface import Body, LayoutError
from runtime.scene_from_domain import DomainError, layout_message, object_source, place_source, scene_spec

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def probe_domain():
    # Relative to the repository, as a modeller types it: the messages name the file so.
    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        return load_model("tests/data/probe_domain")["DOMAIN"]
    finally:
        os.chdir(cwd)


def test_a_place_off_the_table_is_an_error_at_its_rule(probe_domain):
    # The compiler refuses such a rule; a scene the runtime is handed may still have one.
    edge = {**probe_domain, "scene": {**probe_domain["scene"], "anchor-at": (0.45, 0.58)}}
    body = Body(scene_spec(edge))
    try:
        with pytest.raises(LayoutError) as caught:
            body.reset(list(body.spec.layout))
    finally:
        body.close()
    assert (caught.value.object, caught.value.reason) == (
        "knife", "the place at the right of the plate is off the main-table")
    assert layout_message(edge, caught.value) == (
        "tests/data/probe_domain/etiquette.actr:9:3: cannot lay out knife: "
        "the place at the right of the plate is off the main-table")


def test_the_anchor_has_no_rule_and_is_found_at_its_object_form(probe_domain):
    assert place_source(probe_domain, "plate") == object_source(probe_domain, "plate") == (
        "tests/data/probe_domain/scene.actr:18:1")
    assert place_source(probe_domain, "spoon") == "tests/data/probe_domain/etiquette.actr:10:3"
    assert object_source(probe_domain, "spoon") == "tests/data/probe_domain/scene.actr:22:1"
    assert layout_message(probe_domain, LayoutError("teapot", "it is not in the scene")) == (
        "cannot lay out teapot: it is not in the scene")


def test_rules_that_never_reach_the_anchor_name_the_first_of_them(probe_domain):
    rules = tuple(r for r in probe_domain["etiquette"]["rules"] if r[0] not in ("KNIFE", "GLASS")) + (
        ("KNIFE", "RIGHT", "GLASS"), ("GLASS", "OVER", "KNIFE"))
    domain = {**probe_domain, "etiquette": {**probe_domain["etiquette"], "rules": rules}}
    with pytest.raises(DomainError) as caught:
        scene_spec(domain)
    assert str(caught.value) == ("tests/data/probe_domain/etiquette.actr:10:3: placement rules never reach "
                                 "glass, knife, spoon from the anchor plate")
