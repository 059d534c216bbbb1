"""The scene checks (compiler.scene_check), run directly on parsed files: each tests/data/bad/scene_*
file gives exactly its sidecar's diagnostics, the real domains no error, and the shared geometry
(boxes as turned rectangles, cylinders as circles, spacings as gaps between footprints) places
what the body places."""
from __future__ import annotations

import math
from pathlib import Path

import pytest

from compiler.build import source_files
from compiler.check import Report
from compiler.domain import DomainCheck
from compiler.scene_check import ALIASES, _footprint, _schema_places, _spacing, check_scene
from dsl.forms import parse
from geometry import Footprint, clearance, gap_between, offset, overlap, spaced

ROOT = Path(__file__).resolve().parents[2]
BAD = ROOT / "tests" / "data" / "bad"
SCENE_CASES = sorted(BAD.glob("scene_*.actr"))


def domain_check(target: Path) -> DomainCheck:
    files = []
    for path in source_files(target):
        model_file, diagnostics = parse(path.read_text(encoding="utf-8"), str(path))
        assert diagnostics == [], [d.headline() for d in diagnostics]
        files.append(model_file)
    return DomainCheck(files, Report())


def scene_headlines(target: Path, prefix: str = "", errors_only: bool = False) -> list[str]:
    """What check_scene adds, each diagnostic's headline without `prefix`."""
    check = domain_check(target)
    before = len(check.report.diagnostics)
    check_scene(check)
    shown = [d.headline() for d in check.report.diagnostics[before:] if d.is_error or not errors_only]
    assert all(line.startswith(prefix) for line in shown), shown
    return [line[len(prefix):] for line in shown]


def test_every_scene_check_has_a_bad_file():
    assert {p.stem for p in SCENE_CASES} >= {"scene_duplicate_name", "scene_start_slots", "scene_rule_fit",
                                              "scene_schema", "scene_spacing_missing", "scene_anchor_off"}


@pytest.mark.parametrize("source", SCENE_CASES, ids=lambda p: p.name)
def test_scene_check_reports_exactly_the_expected_diagnostics(source, monkeypatch):
    monkeypatch.chdir(BAD)
    expected = source.with_suffix(".expected").read_text(encoding="utf-8").splitlines()
    assert expected
    assert scene_headlines(Path(source.name), f"{source.name}:") == expected


@pytest.mark.parametrize("source", SCENE_CASES, ids=lambda p: p.name)
def test_scene_bad_files_break_no_other_check(source):
    """Their sidecars hold only the scene's diagnostics: the whole domain check (which runs the
    scene checks) adds none of its own."""
    check = domain_check(source)
    check.run()
    assert [d.headline() for d in check.report.diagnostics] == scene_headlines(source)


# The real domains give no scene error (warnings, objects lying over a container's 1 cm rim, are
# allowed).
REAL = ("domains/table_setting", "domains/household", "domains/medication", "runtime/scaffold",
        "tests/data/good/domain")


@pytest.mark.parametrize("target", REAL)
def test_real_domains_pass_the_scene_checks(target):
    assert scene_headlines(ROOT / target, errors_only=True) == []


def test_the_scaffold_has_no_scene_warning_either():
    """A new domain starts from it: it must check clean."""
    assert scene_headlines(ROOT / "runtime" / "scaffold") == []


def test_relation_aliases_agree_with_the_body():
    relations = pytest.importorskip("runtime.body.relations")
    assert {k.upper(): v.upper() for k, v in relations._ALIASES.items()} == ALIASES


def test_the_diner_facing_the_robot_has_the_robots_right_on_the_left():
    assert offset((0.0, 1.0), 1.0, math.pi) == pytest.approx((0.0, -1.0))    # left
    assert offset((1.0, 0.0), 1.0, math.pi) == pytest.approx((-1.0, 0.0))    # over
    assert offset((0.0, -1.0), 1.0, math.pi / 2) == pytest.approx((1.0, 0.0))  # right
    assert offset((-1.0, 0.0), 1.0, math.pi / 2) == pytest.approx((0.0, -1.0))  # under


@pytest.mark.parametrize("target", REAL[:3] + ("tests/data/domains/bar_counter",))
def test_the_schema_places_are_the_bodys_places(target):
    """Where the compiler's schema sets each object is where the body sets it when the layout
    is laid out: one geometry serves both."""
    interface = pytest.importorskip("runtime.body.interface")
    from compiler.build import load_model
    from runtime.scene_from_domain import scene_spec
    check = domain_check(ROOT / target)
    scene = check.scenes[0]
    yaw = float(scene.props["diner-yaw"].value)
    rules = [rule for etiquette in check.etiquette for rule in etiquette.rules]
    places = {p.obj.name.lower(): p.xy for p in _schema_places(check, scene, rules, _spacing(scene), yaw)}
    spec = scene_spec(load_model(ROOT / target)["DOMAIN"])
    body = interface.Body(spec)
    try:
        body.reset(dict(spec.layout))
        planar = [name for name in places if name in spec.layout and spec.layout[name].relation != "on"]
        assert len(planar) >= 3
        for name in planar:
            assert body.object_pose(name)[0][:2] == pytest.approx(places[name], abs=1e-3), name
    finally:
        body.close()


def test_footprints_agree_with_the_body():
    """The body's circle of an object (spec.footprint_radius) is the farthest reach of its footprint."""
    spec = pytest.importorskip("runtime.body.spec")
    check = domain_check(ROOT / "domains" / "table_setting")
    for name, obj in check.objects.items():
        size = tuple(float(x.value) for x in obj.props["size"])
        body = spec.ObjectSpec(name, obj.props["shape"].name.lower(), size, 0.1, (1, 1, 1, 1), "x", (0, 0))
        assert _footprint(obj).radius == pytest.approx(body.footprint_radius)


STICK = Footprint((0.05, 0.01))          # a box 10 x 2 cm, along x
TURNED = Footprint((0.05, 0.01), math.pi / 2)
DISC = Footprint((0.03, 0.03), circle=True)


def test_boxes_overlap_as_turned_rectangles():
    assert not overlap(STICK, (0, 0), STICK, (0, 0.03))         # side by side; their circles would overlap
    assert overlap(STICK, (0, 0), STICK, (0, 0.019))
    assert overlap(STICK, (0, 0), TURNED, (0, 0.05))            # the turned one crosses the other
    assert not overlap(STICK, (0, 0), TURNED, (0, 0.061))
    assert not overlap(STICK, (0, 0), STICK, (0.1, 0))          # touching is not overlapping
    diagonal = Footprint((0.05, 0.01), math.pi / 4)
    assert not overlap(diagonal, (0, 0), diagonal, (0.02, -0.02))  # parallel, 2.8 cm apart across
    assert overlap(diagonal, (0, 0), diagonal, (0.01, -0.01))


def test_a_box_and_a_circle_overlap_at_the_box_corner_only_when_they_reach():
    corner = (0.05 + 0.03 / math.sqrt(2), 0.01 + 0.03 / math.sqrt(2))
    assert not overlap(STICK, (0, 0), DISC, (corner[0] + 1e-4, corner[1] + 1e-4))
    assert overlap(STICK, (0, 0), DISC, (corner[0] - 1e-3, corner[1] - 1e-3))
    assert overlap(DISC, (0, 0), STICK, (0.0, 0.0))


def test_a_spacing_is_the_gap_between_the_footprints():
    # A stick beside a stick, 2 cm apart across; a disc 2 cm beyond the stick's tip.
    assert spaced(STICK, STICK, (0.0, 1.0), 0.02) == pytest.approx(0.04)
    assert spaced(STICK, DISC, (1.0, 0.0), 0.02) == pytest.approx(0.10)
    assert spaced(TURNED, STICK, (1.0, 0.0), 0.0) == pytest.approx(0.06)
    assert gap_between(STICK, (0, 0), DISC, (0.10, 0.0)) == pytest.approx(0.02)
    assert gap_between(DISC, (0, 0), DISC, (0.0, 0.05)) == pytest.approx(-0.01)


def test_clearance_is_the_spacing_that_keeps_them_apart():
    assert clearance(STICK, STICK, (0.0, 1.0)) == pytest.approx(0.02)
    assert clearance(STICK, TURNED, (1.0, 0.0)) == pytest.approx(0.06)
    assert clearance(DISC, STICK, (0.0, 1.0)) == pytest.approx(0.04)
    assert clearance(DISC, DISC, (0.6, 0.8)) == pytest.approx(0.06)
    assert clearance(STICK, STICK, (math.sqrt(0.5), math.sqrt(0.5))) == pytest.approx(0.02 * math.sqrt(2))


def test_a_malformed_size_is_skipped(tmp_path):
    path = tmp_path / "scene.actr"
    path.write_text("(surface bench :size (1 1) :height 0.6 :at (0 0))\n"
                    "(object cup :shape cylinder :size (0.04) :mass 0.08 :on bench :at (0.49 0))\n"
                    "(object mug :shape box :size (0 0.1 0.1) :mass 0.08 :on bench :at (0.49 0))\n")
    assert scene_headlines(path) == []
