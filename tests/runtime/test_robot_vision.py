"""The robot that looks: Pepper's head camera in the PyBullet scene fills the model's visicon,
the inner-speech model of a domain with :vision t asks its eyes where a thing is, and notices
what the partner moved before the trial (tests/data/domains/bar_counter_vision)."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from compiler.build import load_model
from runtime.body.camera import HeadCamera
from runtime.scene_from_domain import scene_spec
from runtime.trial import TrialRunner, TrialSpec, body_table, context_facts
from runtime.engine.vision import Vision

DOMAINS = Path(__file__).resolve().parents[1] / "data" / "domains"


def _runner(domain: str) -> TrialRunner:
    tables = load_model(DOMAINS / domain)
    return TrialRunner(tables, scene_spec(tables["DOMAIN"]))


@pytest.fixture(scope="module")
def seeing() -> TrialRunner:
    return _runner("bar_counter_vision")


@pytest.fixture(scope="module")
def blind() -> TrialRunner:
    return _runner("bar_counter")


def _trial(runner: TrialRunner, number: int) -> TrialSpec:
    return next(TrialSpec.from_domain(t) for t in runner.domain["trials"] if t["id"] == number)


def _body(runner: TrialRunner, table: set[str]):
    body = runner.new_body()
    runner.lay_out(body, table)
    return body


def test_the_head_camera_sees_each_object_where_the_physics_has_it_and_on_what(seeing):
    body = _body(seeing, {"coaster", "glass"})
    try:
        seen = {s.name: s for s in HeadCamera.of(body).survey()}
        assert set(seen) == {"coaster", "glass", "cup", "bottle", "straw", "tray"}
        assert {n: s.support for n, s in seen.items()} == {
            "coaster": "counter", "glass": "counter", "cup": "crate", "bottle": "crate", "straw": "crate",
            "tray": "crate"}
        for name, s in seen.items():
            # estimated from its depth buffer and the object's known shape, not the physics' pose
            assert math.dist(s.position[:2], body.object_pose(name)[0][:2]) < 0.01, name
        # the glass on the coaster hides the coaster's middle: seen in part, yet placed right
        assert seen["coaster"].hidden and seen["coaster"].partly and not seen["glass"].partly
        # what the camera saw of the glass spans its height as the scene gives it
        assert seen["glass"].size[2] == pytest.approx(body.world.spec.known_object("glass").height, abs=0.01)
    finally:
        body.close()


def test_what_leaves_the_field_of_view_or_stands_behind_another_is_not_seen(seeing):
    body = _body(seeing, {"coaster"})
    try:
        camera = HeadCamera.of(body)
        body.world.place_object("straw", (3.0, 3.0, 0.05), 0.0)  # far off every surface, out of every view
        # the tray held in the air between the camera and the coaster hides the coaster (no
        # physics step runs before the pictures, so it stays there)
        camera.look_at(body.object_pose("coaster")[0])
        eye = camera.eye()[0]
        coaster = np.array(body.object_pose("coaster")[0])
        body.world.place_object("tray", tuple(eye + 0.3 * (coaster - eye)), 0.0)
        looked = {s.name for s in camera.sightings("counter")}
        assert "tray" in looked and "coaster" not in looked
        names = {s.name for s in camera.survey()}
        assert "straw" not in names
        assert {"cup", "bottle", "glass", "tray"} <= names
        # the head is back where it was after the survey
        eye_before, _ = camera.eye()
        camera.survey()
        assert np.allclose(camera.eye()[0], eye_before)
    finally:
        body.close()


def test_the_eyes_put_what_the_camera_sees_into_the_visicon_as_vision_features(seeing):
    context = seeing.domain["contexts"]["B3"]
    body = _body(seeing, body_table(context))
    try:
        mind = seeing.mind(True, body, context)
        assert mind.eyes is not None and mind.eyes.installed
        seen = mind.eyes.look()
        mind.model.run(0.01)
        vision = mind.model.find(Vision)
        assert vision is not None
        features = {f.entry.get("KIND"): f.entry for f in vision.visicon}
        assert set(features) == {s.name.upper() for s in seen}
        glass, straw = features["GLASS"], features["STRAW"]
        assert glass.get("ON") == "COUNTER" and glass.get("ON-SETTING") is True
        assert straw.get("ON") == "CRATE" and straw.get("ON-SETTING") is None
        # the domain's colours, named: the straw is (0.9 0.2 0.2), the bottle (0.2 0.45 0.2)
        assert straw.get("COLOR") == "RED" and features["BOTTLE"].get("COLOR") == "GREEN"
        # millimetres from the anchor, as the robot looks at the table (x to its right, y towards
        # it): the glass on the coaster at the anchor, the straw where the physics has it in the
        # crate, within the centimetre the camera's estimate is held to above
        assert abs(glass.get("SCREEN-X")) <= 10 and abs(glass.get("SCREEN-Y")) <= 10
        x, y = body.object_pose("straw")[0][:2]
        anchor = mind.eyes.anchor
        assert abs(straw.get("SCREEN-X") - 1000 * (anchor[1] - y)) <= 10
        assert abs(straw.get("SCREEN-Y") - 1000 * (anchor[0] - x)) <= 10
        assert straw.get("SCREEN-X") > 150  # the crate is well to the robot's right
        assert mind.eyes.looks_s and mind.eyes.looks_s[-1] > 0
    finally:
        body.close()


def test_a_glass_the_partner_put_back_is_noticed_said_aloud_and_taken_from_where_it_is(seeing):
    spec = _trial(seeing, 11)
    context = seeing.domain["contexts"][spec.context]
    # the robot remembers the glass on the counter; the body has it back in the crate
    facts = {f["name"]: dict(f["slots"]) for f in context_facts(seeing.domain, context)}
    assert facts["WHERE-GLASS"]["ON-SETTING"] is True
    assert body_table(context) == {"coaster"}
    body = seeing.new_body()
    try:
        result = seeing.run(spec, body=body)
        said = [(line.kind, line.text) for line in result.lines if line.speaker == "robot"]
        assert ("overt", "The glass is not where I left it") in said
        fired = [name for _, name in result.firings]
        assert "SEEN-MOVED-OFF-SETTING" in fired and "RECALL-SEEN-OFF-SETTING" in fired
        assert "OBJECT-ALREADY-ON-TABLE" not in fired and "OBJECT-NOT-PLACED" in fired
        assert [(a["verb"], a["object"], a["executed"]) for a in result.actions] == [("pick-place", "glass", True)]
        assert result.verdict.success
        # physically: the glass taken from the crate now stands on the coaster
        glass, coaster = body.object_pose("glass")[0], body.object_pose("coaster")[0]
        assert math.dist(glass[:2], coaster[:2]) < 0.01 and glass[2] > coaster[2]
    finally:
        body.close()


def test_a_cup_the_partner_set_on_the_counter_is_seen_there_and_not_picked_again(seeing):
    spec = _trial(seeing, 12)
    context = seeing.domain["contexts"][spec.context]
    assert body_table(context) == {"coaster", "cup"} and "CUP" not in context["table"]
    body = seeing.new_body()
    try:
        result = seeing.run(spec, body=body)
        cup_at = seeing._setting()["cup"].pose
        assert cup_at is not None and math.dist(body.object_pose("cup")[0], cup_at) < 0.01
        said = [(line.kind, line.text) for line in result.lines if line.speaker == "robot"]
        assert ("overt", "The cup is not where I left it") in said
        fired = [name for _, name in result.firings]
        assert "SEEN-MOVED-ON-SETTING" in fired and "OBJECT-ALREADY-ON-TABLE" in fired
        assert "OBJECT-NOT-PLACED" not in fired[:fired.index("OBJECT-ALREADY-ON-TABLE")]
        # the customer's second wish, the straw, is handed over; the cup is never taken
        assert [(a["verb"], a["object"], a["executed"]) for a in result.actions] == [("hand-over", "straw", True)]
        assert result.verdict.success
    finally:
        body.close()


def test_without_inner_speech_the_routine_trusts_its_memory(seeing):
    result = seeing.run(_trial(seeing, 11), inner_speech=False)
    assert not result.verdict.success
    assert "The glass is not where I left it" not in [line.text for line in result.lines]


def _outcome(result):
    return (result.verdict.success, result.verdict.reason, [line.text for line in result.lines],
            [(a["verb"], a["object"], a["arm"], a["target"], a["executed"]) for a in result.actions])


@pytest.mark.parametrize("number", [1, 5])
def test_where_vision_agrees_with_memory_the_trial_goes_as_without_vision(seeing, blind, number):
    looked = seeing.run(_trial(seeing, number))
    remembered = blind.run(_trial(blind, number))
    assert _outcome(looked) == _outcome(remembered)
    fired = {name for _, name in looked.firings}
    assert fired & {"SEEN-ON-SETTING-AS-REMEMBERED", "SEEN-ELSEWHERE-AS-REMEMBERED"}
    assert "LOOK-AT-OBJECT" not in {name for _, name in remembered.firings}


def test_only_a_domain_that_asks_for_vision_runs_the_looking_model(seeing, blind):
    names = lambda runner: {p["name"] for p in runner.tables["PRODUCTIONS"]}
    assert {"LOOK-AT-OBJECT", "SEEN-MOVED-OFF-SETTING"} <= names(seeing)
    assert not names(blind) & {"LOOK-AT-OBJECT", "SEEN-MOVED-OFF-SETTING"}
    assert names(blind) <= names(seeing)
    body = blind.new_body()
    try:
        assert blind.mind(True, body, blind.domain["contexts"]["B1"]).model.find(Vision) is None
    finally:
        body.close()


def test_a_domain_model_extends_the_looking_model_which_extends_the_library(seeing, tmp_path):
    domain = tmp_path / "bar"
    domain.mkdir()
    for source in (DOMAINS / "bar_counter_vision").glob("*.actr"):
        (domain / source.name).write_text(source.read_text(encoding="utf-8"), encoding="utf-8")
    (domain / "model.actr").write_text(
        "(define-model bar (:extends inner-speech-vision)\n"
        "  (p object-not-in-view\n"
        "     =goal> isa task state looking\n"
        "     ?visual-location> buffer failure\n"
        "   ==>\n"
        "     +vocal> cmd subvocalize string \"I cannot see it\"\n"
        "     =goal> state where))\n", encoding="utf-8")
    tables = load_model(domain)
    names = [p["name"] for p in tables["PRODUCTIONS"]]
    assert names == [p["name"] for p in seeing.tables["PRODUCTIONS"]], "replaced in place, nothing added"
    assert names.count("ASK-WHERE") == 1 and "LOOK-AT-OBJECT" in names
    own = next(p for p in tables["PRODUCTIONS"] if p["name"] == "OBJECT-NOT-IN-VIEW")
    assert tables["SOURCES"][own["loc"][0]] == str(domain / "model.actr")
    tags = tables["DOMAIN"]["tags"]
    assert {"ASK-WHERE", "LOOK-AT-OBJECT"} <= set(tags["INNER-SPEECH"])
    assert "SEEN-MOVED-OFF-SETTING" in tags["CONFLICT"] and "OBJECT-UNKNOWN" in tags["CONFLICT"]


def test_the_same_seed_sees_and_says_the_same(seeing):
    first, second = (seeing.run(_trial(seeing, 11)) for _ in range(2))
    assert first.firings == second.firings
    assert [(line.t, line.text) for line in first.lines] == [(line.t, line.text) for line in second.lines]
