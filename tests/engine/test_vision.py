"""The vision module driven from Python (the interface the experiment window uses) and from its
model commands: features made, changed and deleted as Lisp ACT-R 7.27 makes them — the names it
gives, the warnings it prints, the visicon print-visicon shows (tests/data/reference/vis_*.visicon,
printed by Lisp for the same calls) — and the checker's diagnostics for the visual buffers."""
from __future__ import annotations

from pathlib import Path

import pytest

from compiler.build import compile_sources, load_model
from dsl.errors import DiagnosticError
from runtime.engine.errors import ModelError
from runtime.engine.model import Model
from runtime.engine.trace import ActrTextSink
from runtime.engine.vision import Vision, spec_from

REFERENCE = Path(__file__).resolve().parents[2] / "tests" / "data" / "reference"


class _Lines:
    def __init__(self) -> None:
        self.lines: list[str] = []

    def write(self, text: str) -> int:
        self.lines.extend(line for line in text.splitlines() if line)
        return len(text)

    def flush(self) -> None:
        pass


def _model(name: str) -> tuple[Model, Vision, _Lines]:
    out = _Lines()
    model = Model(load_model(REFERENCE / f"{name}.lisp"), sinks=[ActrTextSink(out)])
    vision = model.find(Vision)
    assert vision is not None
    return model, vision, out


def _visicon(name: str) -> str:
    return (REFERENCE / f"{name}.visicon").read_text()


def test_print_visicon_as_lisp_prints_it():
    # Lisp: (add-visicon-features '(screen-x 1 screen-y 2)) → (VISICON-ID4), (run 1), (print-visicon)
    model, vision, _ = _model("vis_print")
    assert vision.add_visicon_features([["SCREEN-X", 1, "SCREEN-Y", 2]]) == ["VISICON-ID4"]
    model.run(1)
    assert vision.print_visicon() + "\n" == _visicon("vis_print")


def test_features_changed_and_deleted_from_outside_as_lisp_does():
    # the Lisp calls that printed vis_changes.visicon, one for one
    model, vision, out = _model("vis_changes")
    assert out.lines[:2] == [
        '#|Warning: Visicon feature (SCREEN-X 10) did not contain a valid feature and was not created. |#',
        '#|Warning: Visicon feature (SCREEN-X 10 SCREEN-Y "a") did not contain a valid feature and was not created. |#']
    oval = ["ISA", ("list", ("VISUAL-LOCATION", "OVAL")), "SCREEN-X", 50, "SCREEN-Y", 60,
            "COLOR", ("list", ("RED", "BLUE")), "WIDTH", 10, "HEIGHT", 10]
    assert vision.add_visicon_features([["SCREEN-X", 1, "SCREEN-Y", 2], ["A", "B", "C"], oval]) == \
        ["VISICON-ID3", None, "VISICON-ID4"]
    assert vision.modify_visicon_features([["VISICON-ID9", "SCREEN-X", 4], ["VISICON-ID3", "KIND", "X"],
                                           ["VISICON-ID3", "SCREEN-X", 30, "VALUE", ("str", "y")],
                                           ["VISICON-ID4", "COLOR", ("list", ("GREEN", "YELLOW")), "SCREEN-Y", 5]]) \
        == [None, None, "VISICON-ID3", "VISICON-ID4"]
    assert vision.delete_visicon_features(["VISICON-ID2", "NOTHING"]) == ["VISICON-ID2", None]
    assert out.lines[2:] == [
        '#|Warning: Visicon feature (A B C) did not contain a valid feature and was not created. |#',
        '#|Warning: Provided update (VISICON-ID9 SCREEN-X 4) does not contain a valid visual feature modification. |#',
        '#|Warning: Provided update (VISICON-ID3 KIND X) does not contain a valid visual feature modification. |#',
        '#|Warning: Feature NOTHING is not a valid feature name and cannot be removed. |#']
    model.run(1)
    assert vision.print_visicon() + "\n" == _visicon("vis_changes")
    # the object an attended feature becomes holds the object values (YELLOW), its location the others
    [oval_feature] = [f for f in vision.visicon if f.name == "VISICON-ID4"]
    assert oval_feature.loc.get("COLOR") == "GREEN" and oval_feature.entry.get("COLOR") == "YELLOW"
    assert ("COLOR", "YELLOW") in oval_feature.obj_spec
    # then (modify-visicon-features '(visicon-id3 value nil) '(visicon-id4 width (nil 30) height (12 nil))),
    # (run 1), (print-visicon): vis_changes2.visicon; the object spec Lisp keeps is
    # (ISA OVAL COLOR YELLOW WIDTH 30 HEIGHT 10 OVAL T)
    assert vision.modify_visicon_features([["VISICON-ID3", "VALUE", None],
                                           ["VISICON-ID4", "WIDTH", ("list", (None, 30)),
                                            "HEIGHT", ("list", (12, None))]]) == ["VISICON-ID3", "VISICON-ID4"]
    model.run(1)
    assert vision.print_visicon() + "\n" == _visicon("vis_changes2")
    assert oval_feature.obj_spec == [("ISA", "OVAL"), ("COLOR", "YELLOW"), ("WIDTH", 30), ("HEIGHT", 10),
                                     ("OVAL", True)]
    assert (oval_feature.loc.get("WIDTH"), oval_feature.loc.get("HEIGHT")) == (10, 12)


def test_a_device_defines_the_chunk_type_of_its_features():
    # as Lisp's mouse does: (chunk-type (cursor (:include visual-object)) (cursor t)), then its feature
    model, vision, _ = _model("vis_print")
    cursor = ["ISA", ("list", ("VISUAL-LOCATION", "CURSOR")), "SCREEN-X", 3, "SCREEN-Y", 4, "VALUE",
              ("list", ("CURSOR", "POINTER"))]
    assert vision.add_visicon_features([cursor]) == [None]
    vision.define_type("CURSOR", "VISUAL-OBJECT", (("CURSOR", True),))
    [name] = vision.add_visicon_features([cursor])
    model.run(0.1)
    [feature] = [f for f in vision.visicon if f.name == name]
    assert feature.entry.get("KIND") == "CURSOR" and feature.entry.get("CURSOR") is True
    assert feature.obj_spec[0] == ("ISA", "CURSOR") and ("VALUE", "POINTER") in feature.obj_spec
    model.reset()
    assert vision.add_visicon_features([cursor]) == [None]


def test_delete_all_empties_the_visicon_at_the_next_display_and_reset_forgets_it():
    model, vision, _ = _model("vis_print")
    model.run(0.1)
    assert len(vision.visicon) == 4
    vision.delete_all_visicon_features()
    assert len(vision.visicon) == 4  # the change waits for the module's proc-display
    model.run(0.1)
    assert len(vision.visicon) == 0 and model.buffers.chunk("VISUAL-LOCATION") is not None
    model.reset()
    model.run(0.1)
    assert len(vision.visicon) == 4  # the model's own features again, nothing left over


def test_a_location_request_over_many_features_picks_the_extreme():
    model, vision, _ = _model("vis_print")
    vision.add_visicon_features([["SCREEN-X", x, "SCREEN-Y", 500 - x, "KIND", "DOT"] for x in range(0, 400, 7)])
    model.run(0.1)
    spec = [("=", "KIND", "DOT"), ("=", "SCREEN-Y", "LOWEST")]
    [found] = vision.find_locations(spec_from(spec))
    assert found.xyz()[:2] == (399, 101)


BAD = """(clear-all)
(define-model bad
  (add-visicon-features '(isa (visual-location blob) screen-x 1 screen-y 2) '(screen-x 1 screen-y) '(:w-slot a screen-x 1))
  (set-visloc-default :farthest t)
  (p one
     ?visual> scene-change maybe
     ?visual-location> attended sometimes
     ==>
     +visual-location> :closest t - :attended new
     +visual> cmd move-attention screen-pos here))
"""


def test_the_checker_positions_every_error_in_vision_forms_and_requests(tmp_path):
    source = tmp_path / "bad.lisp"
    source.write_text(BAD)
    with pytest.raises(DiagnosticError) as caught:
        compile_sources([source])
    found = sorted((d.span.line, d.span.column, d.message) for d in caught.value.diagnostics if d.is_error)
    assert [(line, col) for line, col, _ in found] == [(3, 48), (3, 90), (3, 102), (4, 23), (6, 28), (7, 33), (9, 24), (9, 37)]
    messages = [m for _, _, m in found]
    assert "blob in a visicon feature's isa" in messages[0]
    assert "no value" in messages[1]
    assert "takes no parameter :w-slot" in messages[2]
    assert "set-visloc-default takes no request parameter :farthest" in messages[3]
    assert "?visual> scene-change takes one of: t nil" in messages[4]
    assert "?visual-location> attended takes one of: t nil new" in messages[5]
    assert "takes no request parameter :closest" in messages[6]
    assert "request parameter :attended may not use a modifier other than = (found -)" in messages[7]


def test_text_becomes_the_features_lisp_builds_for_it():
    # Lisp: (add-word-characters "-") then (build-string-feats :text (format nil "  Hello, wo-rld!  x~%second  line")
    #   :start-x 10 :y-pos 50 :width-fct (lambda (s) (* 7 (length s))) :height 12 :line-height 20 :x-off 3 :y-off 4)
    _, vision, _ = _model("vis_print")
    vision.add_word_characters(["-"])
    features = vision.string_features("  Hello, wo-rld!  x\nsecond  line", 10, 50, lambda s: 7 * len(s), 12,
                                      line_height=20, x_off=3, y_off=4)
    text = ("list", ("VISUAL-LOCATION", "TEXT"))
    assert [(f[3], f[7][1][1][1], f[9], f[11]) for f in features] == [
        (54, "Hello", 35, 45), (54, ",", 7, 66), (54, "wo-rld", 42, 97), (54, "!", 7, 122), (54, "x", 7, 143),
        (74, "second", 42, 34), (74, "line", 28, 83)]
    assert all(f[:3] == ["ISA", text, "SCREEN-Y"] and f[4:6] == ["HEIGHT", 12] and f[10] == "SCREEN-X"
               for f in features)
    assert vision.string_features("", 0, 0, len, 10) == []


@pytest.mark.parametrize("name, value", [(":visual-num-finsts", 0), (":scene-change-threshold", 1.5),
                                         (":visual-attention-latency", -0.1), (":unstuff-visual-location", "soon"),
                                         (":optimize-visual", None)])
def test_vision_parameters_are_checked_as_lisp_checks_them(name, value):
    model, _, _ = _model("vis_print")
    with pytest.raises(ModelError, match=name.upper()):
        model.sgp(name, value)


def test_vision_parameters_have_lisp_defaults():
    model, _, _ = _model("vis_print")
    values = model.params.values
    assert (values[":VISUAL-ATTENTION-LATENCY"], values[":VISUAL-NUM-FINSTS"], values[":VISUAL-FINST-SPAN"],
            values[":VISUAL-ONSET-SPAN"], values[":VISUAL-MOVEMENT-TOLERANCE"], values[":SCENE-CHANGE-THRESHOLD"],
            values[":UNSTUFF-VISUAL-LOCATION"], values[":OVERSTUFF-VISUAL-LOCATION"], values[":AUTO-ATTEND"]) == \
        (0.085, 4, 3.0, 0.5, 0.5, 0.25, True, None, None)
    assert "VISUAL-LOCATION" in values[":DO-NOT-QUERY"][1]


def test_attention_placed_by_hand_and_finsts_removed():
    # attend-visual-coordinates, set-visual-center-point, remove-visual-finsts (ACT-R's commands)
    model, vision, _ = _model("vis_print")
    model.schedule(2.0, None, module="TEST")  # time for the features to be no longer NEW
    model.run(3)
    vision.attend_visual_coordinates(60, 25)
    [near] = vision.find_locations(spec_from([("=", ":NEAREST", "CURRENT")]))
    assert near.xyz() == (50, 20, 1080)
    # about a centre at (60, 200), clockwise (as screen y runs down) from (60, 25) first meets (100, 100)
    vision.set_visual_center_point(60, 200)
    [turn] = vision.find_locations(spec_from([("=", ":NEAREST", "CLOCKWISE")]))
    assert turn.xyz()[:2] == (100, 100)
    vision._add_finst(near)
    assert vision.feat_attended(near) is True
    vision.remove_visual_finsts()
    assert vision.feat_attended(near) is None  # older than :visual-onset-span: not NEW again
    vision.remove_visual_finsts(set_new=True)
    assert vision.feat_attended(near) == "NEW"
