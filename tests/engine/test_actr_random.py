"""ACT-R's random stream, draw for draw (the noisy models using it: test_reference_models.py).

The numbers below are what Lisp ACT-R 7.27.7 (SBCL 2.2.9) printed for the same calls after
`(sgp :seed ...)`: `act-r-random` of an integer and of 1.0, `act-r-noise`, `permute-list` and
`randomize-time-ms` (single floats compared by their bits, as `sb-kernel:single-float-bits`
gives them, unsigned).
"""
from __future__ import annotations

import struct
import pytest

from runtime.engine.actr_random import ActrRandom


def bits(x: float) -> int:
    return struct.unpack("<I", struct.pack("<f", x))[0]


def test_integers_floats_and_noise_are_lisp_actrs_for_seed_42():
    r = ActrRandom(42)
    assert [r.random(1000) for _ in range(5)] == [374, 796, 950, 183, 731]
    assert [bits(r.random(1.0)) for _ in range(5)] == [1061657044, 1058619823, 1058589484, 1042269018, 1055147057]
    assert [bits(r.noise(0.3)) for _ in range(5)] == [1057073684, 1059636397, 1062598563, 1028177595, 3205459404]


def test_a_seed_count_discards_that_many_draws():
    r = ActrRandom()
    r.seed(7, 3)
    assert [bits(r.noise(0.5)) for _ in range(5)] == [1052912894, 1040027717, 3220407075, 3203805954, 1035364276]
    assert r.count == 8


@pytest.mark.parametrize("seed, draws", [(5000000000, [8666, 95487, 60679]),  # init_by_array of two words
                                         (4294967295, [9763, 11160, 91238]),  # the largest 32-bit seed
                                         (4294967296, [54881, 59284, 71518]),  # single-float log2: 32 bits
                                         (1, [41702, 99718, 72032])])
def test_seeds_of_every_size_seed_as_lisp_actr_does(seed, draws):
    r = ActrRandom(seed)
    assert [r.below(100000) for _ in range(3)] == draws


def test_permute_list_and_randomize_time_ms_follow_on_in_the_stream():
    r = ActrRandom(1)
    for _ in range(3):
        r.below(100000)
    assert r.permute(list("ABCDEF")) == list("DECBAF")
    assert [r.randomize_ms(50, True) for _ in range(5)] == [41, 36, 46, 39, 46]
    assert (r.initial_seed, r.count) == (1, 14)  # what (sgp :seed) answers then: (1 14)


def test_randomize_time_off_draws_nothing():
    r = ActrRandom(3)
    assert r.randomize_ms(50, None) == 50 and r.randomize_ms(0, True) == 0
    assert r.count == 0
