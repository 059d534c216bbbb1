"""The action record: its keys, determinism, progress, and refusals without exceptions."""
import json

from body_helpers import table_body
from runtime.body.interface import RECORD_KEYS, ActionRequest
from runtime.body.spec import Target
from table_scene import ETIQUETTE

DESIGN_KEYS = ("t", "verb", "object", "arm", "target", "planned", "executed", "duration_s",
               "planning_ms", "max_vel_ratio", "max_acc_ratio", "placement_error_m",
               "handed_over", "reason", "base_moves")


def test_to_json_has_exactly_the_design_keys():
    body = table_body("plate")
    try:
        record = body.execute(ActionRequest("pick-place", "plate", "right", ETIQUETTE["plate"], t=3.25))
        data = record.to_json()
        assert tuple(data) == DESIGN_KEYS == RECORD_KEYS
        assert data["t"] == 3.25 and data["verb"] == "pick-place" and data["arm"] == "right"
        assert data["planned"] and data["executed"] and data["planning_ms"] > 0
        assert json.loads(record.dumps()) == data
    finally:
        body.close()


def test_same_inputs_same_record():
    records = []
    for _ in range(2):
        body = table_body("napkin")
        try:
            records.append(body.execute(ActionRequest("pick-place", "napkin", None, ETIQUETTE["napkin"])).to_json())
            records[-1]["final"] = body.object_pose("napkin")
        finally:
            body.close()
    # planning_ms is a wall-clock measurement; everything else is simulated and repeats.
    for record in records:
        record.pop("planning_ms")
    assert records[0] == records[1]


def test_progress_reports_every_segment_up_to_completion():
    body = table_body("plate")
    seen = []
    try:
        body.execute(ActionRequest("pick-place", "plate", "right", ETIQUETTE["plate"]),
                     progress=lambda label, fraction: seen.append((label, fraction)))
    finally:
        body.close()
    assert [label for label, _ in seen] == ["approach", "descend", "lift", "transit", "place",
                                            "retreat", "home"]
    fractions = [f for _, f in seen]
    assert fractions == sorted(fractions) and abs(fractions[-1] - 1.0) < 1e-9


def test_domain_failures_are_records_not_exceptions():
    body = table_body("plate")
    try:
        cases = {
            ActionRequest("juggle", "plate", None, ETIQUETTE["plate"]): "unknown action",
            ActionRequest("pick-place", "teapot", None, ETIQUETTE["plate"]): "no teapot",
            ActionRequest("pick-place", "plate", "middle", ETIQUETTE["plate"]): "unknown arm",
            ActionRequest("pick-place", "plate", None, None): "nothing says where the plate goes",
            ActionRequest("pick-place", "plate", None, Target("beside", "plate")): "unknown relation",
            ActionRequest("pick-place", "plate", None, Target("left", "teapot")): "teapot is not",
        }
        for request, words in cases.items():
            record = body.execute(request)
            assert not record.executed and not record.planned
            assert words in record.reason
    finally:
        body.close()


def test_both_modes_give_the_same_record():
    records = {}
    for mode in ("kinematic", "dynamic"):
        body = table_body("knife", mode=mode)
        try:
            records[mode] = body.execute(ActionRequest("pick-place", "knife", None, ETIQUETTE["knife"])).to_json()
        finally:
            body.close()
    kinematic, dynamic = records["kinematic"], records["dynamic"]
    for key in ("verb", "object", "arm", "target", "planned", "executed", "max_vel_ratio",
                "max_acc_ratio", "handed_over", "reason"):
        assert kinematic[key] == dynamic[key], key
    assert abs(kinematic["duration_s"] - dynamic["duration_s"]) < 0.05
    assert kinematic["placement_error_m"] < 0.01 and dynamic["placement_error_m"] < 0.01
