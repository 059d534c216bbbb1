"""The scene checks (compiler.scene_check), run directly on parsed files: each tests/data/bad/scene_*
file gives exactly its sidecar's diagnostics, the real domains give none, and the geometry agrees
with the body's."""
from __future__ import annotations

import math
from pathlib import Path

import pytest

from compiler.build import source_files
from compiler.check import Report
from compiler.domain import DomainCheck
from compiler.scene_check import ALIASES, PLANAR, _footprint, _offset, check_scene
from dsl.forms import parse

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


def scene_headlines(target: Path, prefix: str = "") -> list[str]:
    """What check_scene adds, each diagnostic's headline without `prefix`."""
    check = domain_check(target)
    before = len(check.report.diagnostics)
    check_scene(check)
    shown = [d.headline() for d in check.report.diagnostics[before:]]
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
    """Their sidecars hold only the scene's diagnostics, so that the other checks must add none."""
    check = domain_check(source)
    check.run()
    assert [d.headline() for d in check.report.diagnostics] == []


# The real domains break scene checks today (see the reasons); strict, so that the marks go
# once the domains are fixed.
REAL = {
    "domains/table_setting": "plate, napkin, fork, spoon stick out of the basket; spoon overlaps napkin; "
                             "fork too wide for the left spacing and off the table's edge",
    "domains/household": "mat, wallet, pen, remote stick out of the crate; remote overlaps wallet; book off the "
                         "shelf; pen and book too wide for their spacing; book off the desk, over three places",
    "domains/medication": "dish, vitamins, sedative, inhaler stick out of the tray; inhaler overlaps vitamins; "
                          "sedative too wide for the left spacing and off the nightstand's edge",
    "runtime/scaffold": "bowl and lid stick out of the tray",
    "tests/data/good/domain": "spoon overlaps the saucer and sticks out of the tray",
}


@pytest.mark.parametrize("target", [pytest.param(t, marks=pytest.mark.xfail(strict=True, reason=why))
                                    for t, why in REAL.items()])
def test_real_domains_pass_the_scene_checks(target):
    assert scene_headlines(ROOT / target) == []


def test_relation_tables_agree_with_the_body():
    relations = pytest.importorskip("runtime.body.relations")
    assert {k.upper(): v for k, v in relations._PLANAR.items()} == PLANAR
    assert {k.upper(): v.upper() for k, v in relations._ALIASES.items()} == ALIASES


def test_the_diner_facing_the_robot_has_the_robots_right_on_the_left():
    assert _offset("LEFT", 1.0, math.pi) == pytest.approx((0.0, -1.0))
    assert _offset("OVER", 1.0, math.pi) == pytest.approx((-1.0, 0.0))
    assert _offset("RIGHT", 1.0, math.pi / 2) == pytest.approx((1.0, 0.0))
    assert _offset("UNDER", 1.0, math.pi / 2) == pytest.approx((0.0, -1.0))


def test_footprints_agree_with_the_body():
    spec = pytest.importorskip("runtime.body.spec")
    check = domain_check(ROOT / "domains" / "table_setting")
    for name, obj in check.objects.items():
        size = tuple(float(x.value) for x in obj.props["size"])
        body = spec.ObjectSpec(name, obj.props["shape"].name.lower(), size, 0.1, (1, 1, 1, 1), "x", (0, 0))
        assert _footprint(obj) == pytest.approx(body.footprint_radius)


def test_a_malformed_size_is_skipped(tmp_path):
    path = tmp_path / "scene.actr"
    path.write_text("(surface bench :size (1 1) :height 0.6 :at (0 0))\n"
                    "(object cup :shape cylinder :size (0.04) :mass 0.08 :on bench :at (0.49 0))\n"
                    "(object mug :shape box :size (0 0.1 0.1) :mass 0.08 :on bench :at (0.49 0))\n")
    assert scene_headlines(path) == []
