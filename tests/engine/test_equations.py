"""Every activation and latency equation against values worked by hand."""
from __future__ import annotations

import math

import pytest

from runtime.engine.chunks import Chunk
from runtime.engine.declarative import base_level_learned
from runtime.engine.model import Model
from runtime.engine.module import Request
from runtime.engine.trace import RecordingSink
from tables_build import add_dm, chunk, sgp, tables


def model_with(*commands, types=None) -> Model:
    return Model(tables("eq", types or {}, list(commands), []))


def at(model: Model, seconds: float) -> None:
    model.scheduler.now_ms = round(seconds * 1000)


# ---------------------------------------------------------------- base level


def test_one_reference_five_seconds_ago_optimized():
    # ln(1/(1-0.5)) - 0.5 ln 5 = 0.693147 - 0.804719
    assert base_level_learned(1, 5.0, [5.0], 0.5, True) == pytest.approx(-0.11157, abs=1e-5)


def test_optimized_learning_uses_count_and_life_only():
    # n = 3 over 10 s: ln(3/0.5) - 0.5 ln 10 = 1.791759 - 1.151293
    assert base_level_learned(3, 10.0, [1.0, 2.0, 10.0], 0.5, True) == pytest.approx(0.640466, abs=1e-6)


def test_exact_sum_without_optimized_learning():
    # ages 1 s and 4 s: ln(1^-0.5 + 4^-0.5) = ln 1.5
    assert base_level_learned(2, 4.0, [1.0, 4.0], 0.5, None) == pytest.approx(math.log(1.5), abs=1e-12)


def test_optimized_learning_k_mixes_exact_recent_and_approximated_rest():
    # k=1, the kept reference 1 s old, n = 3, L = 9: 1 + 2 (9^0.5 - 1^0.5) / (0.5 (9 - 1)) = 2
    assert base_level_learned(3, 9.0, [1.0], 0.5, 1) == pytest.approx(math.log(2.0), abs=1e-12)


def test_optimized_learning_k_keeps_only_the_k_most_recent_references():
    m = model_with(sgp((":esc", True), (":bll", 0.5), (":ol", 1)), add_dm(chunk("a", None, "w x")))
    a = m.declarative.get("A")
    for t in (4.0, 8.0):
        at(m, t)
        m.buffers.set_chunk("RETRIEVAL", a)
        m.buffers.clear("RETRIEVAL")
    at(m, 9.0)
    # refs at 0, 4, 8 s; kept: 8 s (age 1); 1 + 2 (9^0.5 - 1) / (0.5 * 8)
    assert m.declarative.base_level(a) == pytest.approx(math.log(2.0), abs=1e-12)


def test_reference_ages_are_floored_at_50_ms():
    assert base_level_learned(1, 0.0, [0.0], 0.5, None) == pytest.approx(-0.5 * math.log(0.05))
    assert base_level_learned(1, 0.01, [0.01], 0.5, True) == pytest.approx(math.log(2) - 0.5 * math.log(0.05))


def test_set_base_levels_with_learning_gives_references_and_creation_time():
    m = model_with(sgp((":esc", True), (":bll", 0.5)), add_dm(chunk("a", None, "w x")),
                   ("set-base-levels", (("A", 5, -30),), (0, 1)))
    at(m, 0.05)
    a = m.declarative.get("A")
    # ln(5/0.5) - 0.5 ln 30.05
    assert m.declarative.base_level(a) == pytest.approx(math.log(10) - 0.5 * math.log(30.05), abs=1e-9)


def test_without_learning_base_level_is_the_set_value_or_blc():
    m = model_with(sgp((":esc", True), (":blc", 0.25)), add_dm(chunk("a", None, "w x"), chunk("b", None, "w y")),
                   ("set-base-levels", (("A", 10, None),), (0, 1)))
    assert m.declarative.base_level(m.declarative.get("A")) == 10.0
    assert m.declarative.base_level(m.declarative.get("B")) == 0.25


def test_a_merged_copy_adds_a_reference_at_the_time_it_leaves_the_buffer():
    m = model_with(sgp((":esc", True), (":bll", 0.5), (":ol", None)), add_dm(chunk("a", None, "w x")))
    a = m.declarative.get("A")
    at(m, 2.0)
    m.buffers.set_chunk("RETRIEVAL", a)
    m.buffers.clear("RETRIEVAL")
    assert a.n_refs == 2 and a.ref_times_ms == [0, 2000]
    at(m, 3.0)
    assert m.declarative.base_level(a) == pytest.approx(math.log(3 ** -0.5 + 1 ** -0.5), abs=1e-12)


# ---------------------------------------------------------------- spreading activation


def _fan_model(**params) -> Model:
    facts = [("hippie", "park"), ("hippie", "church"), ("hippie", "bank"), ("captain", "park"),
             ("captain", "cave"), ("debutante", "bank"), ("fireman", "park"), ("giant", "beach"),
             ("giant", "castle"), ("giant", "dungeon"), ("earl", "castle"), ("earl", "forest"),
             ("lawyer", "store")]
    words = sorted({w for fact in facts for w in fact})
    dm = [chunk(w, None) for w in words]
    dm += [chunk(f"p{i}", "comprehend-sentence", "relation in", f"arg1 {p}", f"arg2 {l}")
           for i, (p, l) in enumerate(facts, 1)]
    pairs = [(k, v) for k, v in {":esc": True, ":lf": 0.63, ":mas": 1.6, **params}.items()]
    return model_with(sgp(*pairs), add_dm(*dm), ("set-base-levels", tuple((w.upper(), 10, None) for w in words),
                                                 (0, 1)),
                      types={"comprehend-sentence": ("relation", "arg1", "arg2")})


def _probe(m: Model, person: str, location: str) -> None:
    probe = m.chunks.create("COMPREHEND-SENTENCE", {"ARG1": person, "ARG2": location})
    m.buffers.set_chunk("IMAGINAL", probe)


def test_fan_counts_the_chunks_holding_a_value_plus_one():
    m = _fan_model()
    assert m.declarative.fan("HIPPIE") == 4
    assert m.declarative.fan("LAWYER") == 2
    assert m.declarative.fan("IN") == 14


def test_spreading_from_imaginal_splits_w_among_its_slots():
    m = _fan_model()
    _probe(m, "HIPPIE", "PARK")
    p1 = m.declarative.get("P1")
    # 0.5 (1.6 - ln 4) + 0.5 (1.6 - ln 4): hippie and park both have 3 facts
    assert m.declarative.spreading(p1, m.declarative.sources()) == pytest.approx(1.6 - math.log(4), abs=1e-12)
    p4 = m.declarative.get("P4")  # captain park: only park is shared with the probe
    assert m.declarative.spreading(p4, m.declarative.sources()) == pytest.approx(0.5 * (1.6 - math.log(4)))


def test_goal_spreads_nothing_unless_ga_is_set():
    m = _fan_model()
    goal = m.chunks.create("COMPREHEND-SENTENCE", {"ARG1": "LAWYER", "ARG2": "STORE"})
    m.buffers.set_chunk("GOAL", goal)
    assert m.declarative.sources() == []
    m.sgp(":GA", 1.0)
    assert sorted(m.declarative.sources()) == [("LAWYER", 0.5), ("STORE", 0.5)]


def test_fan_1_1_target_latency_of_the_tutorial_fan_model():
    m = _fan_model()
    _probe(m, "LAWYER", "STORE")
    found = m.declarative.retrieve(Request("RETRIEVAL", "COMPREHEND-SENTENCE",
                                           (("=", "ARG1", "LAWYER"), ("=", "ARG2", "STORE"))))
    assert found.chunk.name == "P13"
    # A = 2 * 0.5 (1.6 - ln 2); latency 0.63 e^-A = 0.254 s
    assert found.activation == pytest.approx(1.6 - math.log(2), abs=1e-12)
    assert found.latency_ms == 254
    # the word chunks at base level 10 come back in no measurable time
    word = m.declarative.get("LAWYER")
    assert m.declarative.base_level(word) == 10.0
    assert m.declarative.latency_ms(m.declarative.activation(word, [])) == 0
    # the tutorial's model spends 0.845 s outside this retrieval (encoding, reading, response)
    assert 0.845 + found.latency_ms / 1000 == pytest.approx(1.099, abs=1e-9)


# ---------------------------------------------------------------- partial matching


def test_partial_matching_penalises_by_similarity():
    m = model_with(sgp((":esc", True), (":mp", 2.0), (":rt", -2.0)),
                   add_dm(chunk("f1", None, "size small"), chunk("f2", None, "size large")),
                   ("set-similarities", (("SMALL", "MEDIUM", -0.25),), (0, 1)))
    d = m.declarative
    wanted = [("=", "SIZE", "MEDIUM")]
    assert d.activation(d.get("F1"), [], wanted) == pytest.approx(2.0 * -0.25)
    assert d.activation(d.get("F2"), [], wanted) == pytest.approx(2.0 * -1.0)  # :md default
    # a negation costs MP·md only where the chunk holds the value it excludes
    assert d.mismatch(d.get("F1"), [("-", "SIZE", "SMALL")]) == pytest.approx(2.0 * -1.0)
    assert d.mismatch(d.get("F2"), [("-", "SIZE", "SMALL")]) == 0.0
    found = d.retrieve(Request("RETRIEVAL", None, (("=", "SIZE", "MEDIUM"),)))
    assert found.chunk.name == "F1" and found.activation == pytest.approx(-0.5)


def test_without_mp_a_mismatch_never_matches():
    m = model_with(sgp((":esc", True)), add_dm(chunk("f1", None, "size small")))
    assert m.declarative.retrieve(Request("RETRIEVAL", None, (("=", "SIZE", "MEDIUM"),))).chunk is None


# ---------------------------------------------------------------- latency and threshold


def test_retrieval_failure_latency_uses_the_threshold():
    m = model_with(sgp((":esc", True), (":lf", 0.4), (":rt", -1.5)), add_dm(chunk("a", None, "w x")))
    found = m.declarative.retrieve(Request("RETRIEVAL", None, (("=", "W", "NONE"),)))
    assert found.chunk is None
    assert found.latency_ms == round(0.4 * math.exp(1.5) * 1000) == 1793


def test_below_threshold_is_a_failure():
    m = model_with(sgp((":esc", True), (":rt", 0.5)), add_dm(chunk("a", None, "w x")))
    found = m.declarative.retrieve(Request("RETRIEVAL", None, (("=", "W", "X"),)))
    assert found.chunk is None and found.latency_ms == round(math.exp(-0.5) * 1000)


def test_latency_exponent_and_rounding_to_whole_ms():
    m = model_with(sgp((":esc", True), (":lf", 0.3), (":le", 2.0)))
    assert m.declarative.latency_ms(0.1) == round(0.3 * math.exp(-0.2) * 1000) == 246
    m.sgp(":LF", 0.0025)  # 2.5 ms: Lisp rounds half to even
    assert m.declarative.latency_ms(0.0) == 2


def test_a_chunk_request_asks_for_that_chunks_slot_values():
    m = model_with(add_dm(chunk("a", None, "w x", "v 2"), chunk("b", None, "w x")))
    assert m.declarative.retrieve(Request("RETRIEVAL", chunk="B")).chunk.name == "A"  # A < B, both match
    assert m.declarative.retrieve(Request("RETRIEVAL", chunk="A")).chunk.name == "A"


def test_without_esc_retrieval_is_immediate_and_first_match_wins():
    m = model_with(add_dm(chunk("a", None, "w x"), chunk("b", None, "w x", "v 1")))
    found = m.declarative.retrieve(Request("RETRIEVAL", None, (("=", "W", "X"),)))
    assert found.chunk.name == "A" and found.latency_ms == 0


# ---------------------------------------------------------------- noise


def _noisy(seed: int, s: float = 0.5) -> list[float]:
    m = Model(tables("noise", {}, [sgp((":esc", True), (":ans", s)), add_dm(chunk("a", None, "w x"))], []), seed=seed)
    a = m.declarative.get("A")
    return [m.declarative.activation(a, []) for _ in range(5)]


def test_activation_noise_is_seeded():
    assert _noisy(1) == _noisy(1)
    assert _noisy(1) != _noisy(2)
    assert len(set(_noisy(3))) == 5


def test_logistic_noise_has_the_logistic_variance():
    m = Model(tables("noise", {}, [sgp((":esc", True), (":ans", 0.4)), add_dm(chunk("a", None, "w x"))], []), seed=7)
    a = m.declarative.get("A")
    draws = [m.declarative.activation(a, []) for _ in range(20000)]
    mean = sum(draws) / len(draws)
    var = sum((x - mean) ** 2 for x in draws) / len(draws)
    assert abs(mean) < 0.02
    assert var == pytest.approx(math.pi ** 2 / 3 * 0.4 ** 2, rel=0.05)


def test_permanent_noise_is_drawn_once_per_chunk_when_first_needed():
    m = Model(tables("noise", {}, [sgp((":esc", True), (":pas", 0.3)), add_dm(chunk("a", None, "w x"))], []), seed=3)
    a = m.declarative.get("A")
    assert a.permanent_noise is None and m.rng.count == 0  # as in ACT-R: not drawn at add-dm
    assert m.declarative.activation(a, []) == m.declarative.activation(a, []) == a.permanent_noise != 0.0
    assert m.rng.count == 1


def test_add_dm_keeps_equal_chunks_apart():
    m = model_with(add_dm(chunk("a", None, "w x"), chunk("b", None, "w x")))
    assert m.declarative.get("A") is not m.declarative.get("B")


def test_chunk_equality_for_merging_ignores_type_and_nil_slots():
    m = model_with(add_dm(chunk("a", "t1", "w x")))
    twin = m.chunks.add(Chunk("Z", "T2", {"W": "X", "V": None}))
    assert m.declarative.add(twin) is m.declarative.get("A")
    assert m.chunks.get("Z") is m.declarative.get("A")


# ---------------------------------------------------------------- ACT-R 7 specifics


def test_chunk_types_do_not_restrict_a_request():
    m = model_with(add_dm(chunk("a", "pet", "name rex")), types={"pet": ("name",), "toy": ("name",)})
    assert m.declarative.retrieve(Request("RETRIEVAL", "TOY", (("=", "NAME", "REX"),))).chunk.name == "A"


def test_ties_go_to_the_first_name_in_string_order_or_at_random_with_er():
    m = model_with(add_dm(chunk("c10", None, "k 1"), chunk("c9", None, "k 1"), chunk("b", None, "k 2")))
    request = Request("RETRIEVAL", None, (("=", "K", 1),))
    assert m.declarative.retrieve(request).chunk.name == "C10"  # "C10" < "C9" as strings
    m.sgp(":ESC", True)
    assert m.declarative.retrieve(request).chunk.name == "C10"
    m.sgp(":ER", True)
    assert {m.declarative.retrieve(request).chunk.name for _ in range(40)} == {"C10", "C9"}


def test_sji_counts_each_occurrence_and_negative_strengths_become_zero():
    m = model_with(sgp((":esc", True), (":mas", 1.0)),
                   add_dm(chunk("i", None, "a x", "b x"), *[chunk(f"o{k}", None, "a x") for k in range(5)]))
    d = m.declarative
    i = d.get("I")
    # fan_x = 2 + 5 + 1 = 8 slot occurrences and self; x twice in i: S = 1 - ln(8 / 2)
    assert d.fan("X") == 8
    assert d.sji("X", i) == 0.0  # 1 - ln 4 < 0: clamped, with a warning
    m.sgp(":MAS", 2.0)
    assert d.sji("X", i) == pytest.approx(2.0 - math.log(4.0))
    m.sgp(":MAS", 1.0)
    m.sgp(":NSJI", True)
    assert d.sji("X", i) == pytest.approx(1.0 - math.log(4.0))
    assert d.sji("Y", i) == 0.0


def test_set_base_levels_spreads_references_evenly_back_from_now():
    m = model_with(sgp((":esc", True), (":bll", 0.5), (":ol", None)), add_dm(chunk("a", None, "w x")),
                   ("set-base-levels", (("A", 4, -8),), (0, 1)))
    a = m.declarative.get("A")
    assert a.ref_times_ms == [-8000, -6000, -4000, -2000]
    at(m, 2.0)
    assert m.declarative.base_level(a) == pytest.approx(math.log(sum(t ** -0.5 for t in (10, 8, 6, 4))))


def test_latency_factor_is_kept_in_whole_ms_like_actr():
    m = model_with(sgp((":esc", True), (":lf", 0.0004)))
    # :lf becomes 0 ms, so every retrieval is immediate
    assert m.declarative.latency_ms(-5.0) == 0


def test_noise_probability_is_clamped():
    from runtime.engine.actr_random import ActrRandom

    class Extreme(ActrRandom):
        def __init__(self, w: int) -> None:
            super().__init__()
            self.w = w

        def word(self) -> int:
            return self.w

    assert Extreme(0).noise(1.0) == pytest.approx(math.log(0.9999 / 0.0001), rel=1e-6)
    # the largest word is 2^32 as a single float: p = 1.0, kept at 0.9999; 1 − p in single
    # floats is 1.00017e-4, so the sample is −9.21007, as in Lisp ACT-R
    assert Extreme(2 ** 32 - 1).noise(1.0) == pytest.approx(math.log(0.0001 / 0.9999), rel=1e-4)


def test_a_new_request_aborts_the_pending_retrieval():
    sink = RecordingSink()
    m = Model(tables("eq", {}, [sgp((":esc", True)), add_dm(chunk("a", None, "k 1"), chunk("b", None, "k 2"))], []),
              sinks=[sink])
    m.declarative.request(Request("RETRIEVAL", None, (("=", "K", 1),)))
    m.run(0.5)
    m.declarative.request(Request("RETRIEVAL", None, (("=", "K", 2),)))
    m.declarative.request(Request("RETRIEVAL", None, (("=", "K", 1),)))
    m.run(2)
    # A = 0: each retrieval takes :lf = 1 s; the first is still pending at 0.5 s
    assert [r.line() for r in sink.records if "RETRIEVED" in r.text or r.module is None] == [
        "#|Warning: A retrieval event has been aborted by a new request |#",
        "#|Warning: A retrieval event has been aborted by a new request |#",
        "     1.500   DECLARATIVE            RETRIEVED-CHUNK A"]


def test_mp_value_and_rt_value_apply_to_one_request():
    m = model_with(sgp((":esc", True), (":rt", -2.0)),
                   add_dm(chunk("f1", None, "size small"), chunk("f2", None, "size large")),
                   ("set-similarities", (("SMALL", "MEDIUM", -0.25),), (0, 1)))
    d = m.declarative
    tests = (("=", "SIZE", "MEDIUM"),)
    assert d.retrieve(Request("RETRIEVAL", None, tests)).chunk is None
    found = d.retrieve(Request("RETRIEVAL", None, tests, {":MP-VALUE": 1.0}))
    assert found.chunk.name == "F1" and found.activation == pytest.approx(-0.25)
    assert d.retrieve(Request("RETRIEVAL", None, tests, {":MP-VALUE": 1.0, ":RT-VALUE": 0.0})).chunk is None


# ---------------------------------------------------------------- mod-chunk of a chunk in memory


def test_a_modified_chunk_is_found_by_its_new_contents_only_and_gains_a_reference():
    m = model_with(sgp((":esc", True), (":bll", 0.5), (":ol", None), (":rt", -10)),
                   add_dm(chunk("where-a", None, "obj a", "place basket"), chunk("where-b", None, "obj b", "place basket")))
    d = m.declarative
    at(m, 4.0)
    d.modify("WHERE-A", {"PLACE": "TABLE"})
    by_place = lambda place: d.retrieve(Request("RETRIEVAL", None, (("=", "PLACE", place),))).chunk
    assert by_place("TABLE") is d.get("WHERE-A")
    assert by_place("BASKET") is d.get("WHERE-B")  # where-a no longer holds basket
    assert d.fan("BASKET") == 2 and d.fan("TABLE") == 2
    a = d.get("WHERE-A")
    assert a.creation_ms == 0 and a.ref_times_ms == [0, 4000]
    # equal contents now merge into the modified chunk, not into a stale key
    copy = m.chunks.create(None, {"OBJ": "A", "PLACE": "TABLE"})
    assert d.add(copy) is a and a.n_refs == 3
