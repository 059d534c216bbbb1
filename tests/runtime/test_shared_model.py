"""The shared inner-speech model: a domain of data only runs on it, whatever its places are
called and whatever robot state its contexts name; a domain extends it by name; the etiquette
is a schema around the anchor."""
from __future__ import annotations

import math
import shutil
from pathlib import Path

import pytest

from compiler.build import load_model, source_files, source_hash
from compiler.extend import find_library
from runtime.body.relations import resolve
from runtime.body.spec import Target
from runtime.probe import probe
from runtime.scaffold import scaffold
from runtime.scene_from_domain import scene_spec
from runtime.trial import TrialRunner, TrialSpec

ROOT = Path(__file__).resolve().parents[2]
LIBRARY = ROOT / "runtime" / "models" / "inner-speech.lisp"
# What the shared model's productions end a task with: done, refused, or given up.
ENDINGS = {"FINISHED", "REFUSE", "REFUSE-UNPERSUADED", "DISCREPANCY-UNRESOLVED", "GIVE-UP"}


@pytest.fixture(scope="module")
def template(tmp_path_factory) -> Path:
    target = tmp_path_factory.mktemp("shared") / "kitchen"
    scaffold("kitchen", target)
    return target


def _domain(template: Path, tmp_path: Path, **files: str) -> Path:
    """A copy of the scaffold with files appended to or added (name=text), or replaced (name='=' + text)."""
    domain = tmp_path / "kitchen"
    shutil.copytree(template, domain)
    for name, text in files.items():
        path = domain / f"{name}.actr"
        if text.startswith("=") or not path.exists():
            path.write_text(text.removeprefix("="), encoding="utf-8")
        else:
            path.write_text(path.read_text(encoding="utf-8") + "\n" + text + "\n", encoding="utf-8")
    return domain


def _run(domain: Path, context: str, say: str, replies: tuple[str, ...] = (), inner_speech: bool = True):
    tables = load_model(domain)
    runner = TrialRunner(tables, scene_spec(tables["DOMAIN"]), mode="kinematic")
    return runner.run(TrialSpec(0, context, say, replies, None), inner_speech)


def _said(result, kind: str) -> list[str]:
    return [line.text for line in result.lines if line.speaker == "robot" and line.kind == kind]


def test_the_domains_hold_no_production_and_run_on_the_library():
    for name in ("table_setting", "household", "medication"):
        tables = load_model(ROOT / "domains" / name)
        files = {tables["SOURCES"][p["loc"][0]] for p in tables["PRODUCTIONS"]}
        assert files == {str(LIBRARY)}, name
        assert len(tables["PRODUCTIONS"]) >= 100


# What the robot thinks before it chooses an arm for "Pick the lid" with the bowl on the table.
_PICK_THE_LID = ["I have to pick the lid", "Where is the lid?", "I did not pick it before. I can pick it now!",
                 "What does the etiquette require?", "The lid has to stay on the bowl"]


@pytest.mark.parametrize("state", ["ok", "batt-low", "right-ko", "left-ko", "right-hot", "left-hot"])
def test_every_robot_state_ends_the_task_with_something_said(template, tmp_path, state):
    domain = _domain(template, tmp_path, protocol=f"(context S1 :state {state} :table (bowl))")
    result = _run(domain, "S1", "Pick the lid")
    assert result.firings[-1][1] in ENDINGS
    assert _said(result, "overt"), "the partner hears how it ended"
    arms = [a["arm"] for a in result.actions if a["executed"]]
    inner = _said(result, "inner")
    # The tray is at the robot's right: the right arm reaches it from where the robot stands,
    # the left arm once the base has turned and moved towards it.
    if state == "batt-low":
        assert arms == [] and "My battery is low!" in inner
    elif state in ("right-ko", "right-hot"):
        why = {"right-ko": ["My right arm does not work!"],
               "right-hot": ["My right arm is overheated!", "Using it could damage it"]}[state]
        assert inner == _PICK_THE_LID + why + ["Maybe I can use the left arm", "I'm using the left arm",
                                               "I'm trying to pick the lid ..."]
        assert arms == ["left"] and result.success, result.verdict.reason
        assert result.actions[-1]["base_moves"], "the left arm reaches the tray only after the base moves"
        assert _said(result, "overt") == ["I will move a little to reach it", "Done!"]
    else:
        assert arms == ["right"] and result.success


# The side table and its tray 25 cm further to the robot's right, the lid at the tray's far
# corner: the right arm reaches it after the base moves, the left arm from no stance the base
# may take (it stays within 20 cm and 80 degrees of where the trial starts).
_FAR_TRAY = (("(0.29 -0.45)", "(0.29 -0.70)"), ("(0.38 -0.44)", "(0.38 -0.69)"), ("(0.18 -0.39)", "(0.18 -0.74)"))


@pytest.mark.parametrize("state", ["right-ko", "right-hot"])
def test_with_the_lid_beyond_the_left_arms_reach_the_right_arm_decides(template, tmp_path, state):
    scene = (template / "scene.actr").read_text(encoding="utf-8")
    for old, new in _FAR_TRAY:
        assert scene.count(old) >= 1
        scene = scene.replace(old, new)
    domain = _domain(template, tmp_path, scene="=" + scene,
                     protocol=f"(context S1 :state {state} :table (bowl))")
    lid = next(c for c in probe(load_model(domain)["DOMAIN"]).picks if c.obj == "lid")
    assert lid.refusals == {"right": None, "left": "the left arm cannot reach the lid without a collision"}
    result = _run(domain, "S1", "Pick the lid")
    arms = [a["arm"] for a in result.actions if a["executed"]]
    inner = _said(result, "inner")
    if state == "right-ko":
        # The right arm does not work and the left one cannot reach: no arm can do it.
        assert inner == _PICK_THE_LID + ["My right arm does not work!", "Maybe I can use the left arm",
                                         "The left arm cannot do it either"]
        assert _said(result, "overt") == ["Sorry, I cannot do it with any arm"]
        assert arms == [] and result.firings[-1][1] == "REFUSE"
    else:
        # The left arm cannot reach, and the right one is only overheated: it is used slowly,
        # and the base move its check asked for is said before the base moves, although the
        # left arm's check came in between.
        assert inner == _PICK_THE_LID + ["My right arm is overheated!", "Using it could damage it",
                                         "Maybe I can use the left arm",
                                         "The left arm cannot do it, and the right one is only overheated",
                                         "I'm trying to pick the lid ..."]
        assert _said(result, "overt") == ["I will use my right arm slowly, it is overheated",
                                          "I will move a little to reach it", "Done!"]
        assert arms == ["right"] and result.success, result.verdict.reason
        action = next(a for a in result.actions if a["executed"])
        assert action["base_moves"], "the right arm reaches the lid only after the base moves"
        t_move = next(line.t for line in result.lines if line.text == "I will move a little to reach it")
        assert t_move < action["t"]
        fired = [name for _, name in result.firings]
        assert fired.index("LEFT-ARM-FAILS-RIGHT-HOT-BASE-MOVE") < fired.index("ANNOUNCE-BASE-MOVE") \
            < fired.index("ACT")


def test_places_may_be_called_anything(template, tmp_path):
    """The container renamed (the domain needs an object called tray): the robot still knows
    what stands on the setting and what waits elsewhere."""
    scene = (template / "scene.actr").read_text(encoding="utf-8")
    renamed = scene.replace("(container tray", "(container crate").replace(":on tray", ":on crate") \
        .replace("work-table", "bar")
    domain = _domain(template, tmp_path, scene="=" + renamed)
    result = _run(domain, "C1", "Pick the lid")
    assert "I did not pick it before. I can pick it now!" in _said(result, "inner")
    assert result.success, result.verdict.reason
    already = _run(domain, "C1", "Pick the bowl", replies=("Give me the lid",))
    assert "The object is already on the table" in _said(already, "inner")
    assert already.success and already.actions[-1]["handed_over"]


def test_a_negotiable_evaluation_is_argued_and_a_firm_one_is_not(template, tmp_path):
    rules = ('(evaluation give lid :risk 0.6 :benefit 0.4 :negotiable t :say "The lid is still hot" :chain hot-lid)\n'
             '(vocabulary (nouns cloth))')
    dialogue = ('(chain hot-lid (ask "The lid is hot. Will you take it with a cloth?"))\n'
                '(chain hot-lid-yes :after hot-lid :on yes "Then I can hand it over")\n'
                '(chain hot-lid-no :after hot-lid :on no (say "Then it waits until it cools"))')
    domain = _domain(template, tmp_path, rules=rules, dialogue=dialogue)
    yes = _run(domain, "C1", "Give me the lid", replies=("Yes",))
    assert "Then I can hand it over" in _said(yes, "inner")
    assert yes.actions and yes.actions[-1]["handed_over"] and yes.success
    no = _run(domain, "C1", "Give me the lid", replies=("No",))
    assert "Then it waits until it cools" in _said(no, "overt")
    assert no.actions == [] and no.success  # not doing it is right

    firm = _domain(template, tmp_path / "firm", rules=rules.replace(":negotiable t ", ""), dialogue=dialogue)
    pleaded = _run(firm, "C1", "Give me the lid", replies=("Yes",))
    assert pleaded.actions == [] and pleaded.success


def test_a_domain_production_replaces_the_library_one_of_its_name(template, tmp_path):
    model = ('(define-model kitchen (:extends inner-speech)\n'
             '  (p ask-where\n'
             '     =goal> isa task state ready step where otext =o\n'
             '     ?vocal> state free\n'
             '   ==>\n'
             '     !bind! =turn (concatenate \'string "Now, the " =o "...")\n'
             '     +vocal> cmd subvocalize string =turn\n'
             '     =goal> state echo-wait step recall-where))')
    domain = _domain(template, tmp_path, model=model)
    library = load_model(template)
    tables = load_model(domain)
    names = [p["name"] for p in tables["PRODUCTIONS"]]
    assert names == [p["name"] for p in library["PRODUCTIONS"]], "replaced in place, nothing added"
    own = next(p for p in tables["PRODUCTIONS"] if p["name"] == "ASK-WHERE")
    assert tables["SOURCES"][own["loc"][0]] == str(domain / "model.actr")
    result = _run(domain, "C1", "Pick the lid")
    assert "Now, the lid..." in _said(result, "inner") and result.success


def test_the_cache_key_covers_the_library(template, tmp_path, monkeypatch):
    files = source_files(template)
    before = source_hash(files)
    other = tmp_path / "lib"
    other.mkdir()
    (other / "inner-speech.lisp").write_text(LIBRARY.read_text(encoding="utf-8").replace(
        '"Where is the "', '"And where is the "'), encoding="utf-8")
    monkeypatch.setenv("INNERSPEECH_LIBRARY", str(other))
    assert find_library("inner-speech") == other / "inner-speech.lisp"
    assert source_hash(files) != before
    result = _run(template, "C1", "Pick the lid")
    assert "And where is the lid?" in _said(result, "inner")


@pytest.fixture(scope="module")
def table_setting():
    tables = load_model(ROOT / "domains" / "table_setting")
    return tables, TrialRunner(tables, scene_spec(tables["DOMAIN"]), mode="kinematic")


def test_the_spoon_goes_right_of_the_knifes_place_with_only_the_plate_out(table_setting):
    """The etiquette is a schema (the paper's Figure 1): the spoon's place is right of the
    knife's place, whether or not the knife is on the table yet."""
    tables, runner = table_setting
    body = runner.new_body()
    try:
        result = runner.run(TrialSpec(0, "I6", "Pick the spoon", (), None), body=body)
        inner = _said(result, "inner")
        assert "The knife is not there yet: I will put the spoon at the right of the place of the knife" in inner
        assert result.success, result.verdict.reason
        expected, _ = resolve(body.world, "spoon", Target("right", "knife"))
        plate = body.object_pose("plate")[0]
        gap = runner.scene.spacing["right"]
        across = {name: runner.scene.known_object(name).size[1] / 2 for name in ("knife", "spoon")}
        radius = runner.scene.known_object("plate").size[0]
        # The knife's place is the right gap beyond the plate's rim, the spoon's the same gap
        # beyond the knife's place (the cutlery lies along the diner's view).
        knife = radius + across["knife"] + gap
        assert math.dist(expected[:2], plate[:2]) == pytest.approx(knife + across["knife"] + across["spoon"] + gap,
                                                                   abs=1e-6)
        assert math.dist(body.object_pose("spoon")[0][:2], expected[:2]) < 0.025
    finally:
        body.close()


def test_trial_18_follows_the_rule_to_the_knifes_place(table_setting):
    tables, runner = table_setting
    spec = next(TrialSpec.from_domain(t) for t in tables["DOMAIN"]["trials"] if t["id"] == 18)
    result = runner.run(spec)
    assert "Ok, I will follow the etiquette" in _said(result, "inner")
    assert "The knife is not there yet: I will put the glass over the place of the knife" in _said(result, "inner")
    assert result.success, result.verdict.reason
    assert result.transparent


def test_a_domain_run_prints_actrs_trace_when_asked():
    import subprocess
    import sys

    run = subprocess.run([sys.executable, "-m", "runtime.cli", "run", str(ROOT / "domains" / "table_setting"),
                          "--context", "I7", "--say", "Pick the knife", "--mode", "kinematic", "--trace", "actr"],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    lines = run.stdout.splitlines()
    fired = [line.split()[-1] for line in lines if "PRODUCTION-FIRED" in line]
    assert fired[fired.index("BATTERY-LOW") + 1] == "NEXT-INNER-TURN"
    assert any(line.split()[1:] == ["DECLARATIVE", "SET-BUFFER-CHUNK", "RETRIEVAL", "START-BATTERY"] for line in lines)
    assert "(thinks) My battery is low!" in run.stdout
