"""ACT-R's random module, draw for draw: the Mersenne Twister of mt19937ar.c as ACT-R 7.27 seeds
it and turns its words into numbers, so a model with `:seed` gives Lisp ACT-R's noisy trace.

* seeding, `:seed (s n)`: `init_genrand(s)` for a seed of at most 32 bits (ACT-R's test is
  `ceiling(log2 s) <= 32`, in single floats), `init_by_array([low 32 bits, high 32 bits])` for a
  larger one; then n words are drawn and thrown away.
* `act-r-random` of an integer limit below 2^32: ⌊limit · w/2^32⌋ in double floats; of a float
  limit: limit · (w/2^32 in single floats) — SBCL reads `1.0` as a single float, and so the
  noise ACT-R adds is single-float arithmetic, which `noise` reproduces bit for bit.
* `act-r-noise s`: s·ln((1−p)/p), p = act-r-random 1.0 kept inside [0.0001, 0.9999].
* `randomize-time-ms t` (with `:randomize-time n`, T meaning 3): t − r + act-r-random(2r+1),
  r = t/n rounded to the nearest integer (an exact half to the even one, as Lisp's `round`);
  `randomize-time t` (seconds, the motor-style modules' feature preparation): t/n · (n − 1 +
  act-r-random 2.0), in single floats.

The words come from CPython's own MT19937 (`random.Random`), whose state is set to the one
`init_genrand` makes: its `getrandbits(32)` is mt19937ar's `genrand_int32`, word for word.
"""
from __future__ import annotations

import math
import random
import struct
from collections.abc import Sequence
from fractions import Fraction
from typing import Any, TypeVar

_N = 624
_WORD = 0xFFFFFFFF
_TWO_32 = 4294967296.0
_SINGLE = struct.Struct("<f")
_pack, _unpack = _SINGLE.pack, _SINGLE.unpack

T = TypeVar("T")


def single(x: float) -> float:
    """x rounded to the nearest IEEE single float, as SBCL's single-float arithmetic rounds.
    (An operation on two singles done in double floats and then rounded gives the single-float
    result: a double holds more than twice a single's digits.)"""
    return _unpack(_pack(x))[0]


_LOW, _HIGH = single(0.0001), single(0.9999)


def _init_genrand(seed: int) -> list[int]:
    mt = [seed & _WORD]
    for i in range(1, _N):
        prev = mt[-1]
        mt.append((1812433253 * (prev ^ (prev >> 30)) + i) & _WORD)
    return mt


def _fits_32_bits(seed: int) -> bool:
    # Lisp's (log seed 2) of an integer is a single float: seeds just above 2^32 count as 32 bits
    return seed <= 1 or math.ceil(single(math.log2(single(float(seed))))) <= 32


class ActrRandom:
    """One model's random stream. `count` is the number of 32-bit words drawn since seeding
    (the second number of ACT-R's `:seed`)."""

    def __init__(self, seed: int = 0) -> None:
        self._mt = random.Random()
        self._bits = self._mt.getrandbits
        self._scales: dict[float, float] = {}  # s → s as a single float (a model uses one or two)
        self.initial_seed = seed
        self.count = 0
        self.seed(seed)

    def seed(self, seed: int, count: int = 0) -> None:
        if seed < 0 or count < 0:
            raise ValueError(f"a seed is two non-negative integers, not ({seed} {count})")
        if _fits_32_bits(seed):
            self._mt.setstate((3, (*_init_genrand(seed), _N), None))
        else:
            # CPython's own seeding of a 64-bit integer is init_by_array of its two 32-bit words
            self._mt.seed(seed & ((1 << 64) - 1))
        self.initial_seed = seed
        self.count = 0
        for _ in range(count):
            self.word()

    def word(self) -> int:
        """genrand_int32: the next 32-bit word."""
        self.count += 1
        return self._bits(32)

    def below(self, limit: int) -> int:
        """act-r-random of a positive integer: uniform in 0 … limit−1."""
        if limit < _WORD:
            return math.floor(limit * (self.word() / _TWO_32))
        accum = 0
        for _ in range(math.ceil((1 + math.log2(limit)) / 32)):
            accum = (accum << 32) + self.word()
        return accum % limit

    def uniform(self, limit: float) -> float:
        """act-r-random of a positive float: uniform in [0, limit), in single floats."""
        return single(single(limit) * (single(float(self.word())) / _TWO_32))

    def random(self, limit: int | float) -> int | float:
        """act-r-random: an integer limit gives an integer, a float one a float."""
        if isinstance(limit, int) and not isinstance(limit, bool):
            return self.below(limit)
        return self.uniform(limit)

    def noise(self, s: float) -> float:
        """act-r-noise: a logistic sample of scale s (every model's hottest draw, so inlined:
        p = act-r-random 1.0, kept inside [0.0001, 0.9999], then s·ln((1−p)/p), all in singles)."""
        scale = self._scales.get(s)
        if scale is None:
            scale = self._scales[s] = single(s)
        p = _unpack(_pack(self.word()))[0] / _TWO_32
        if p < _LOW:
            p = _LOW
        elif p > _HIGH:
            p = _HIGH
        ratio = _unpack(_pack(_unpack(_pack(1.0 - p))[0] / p))[0]
        return _unpack(_pack(scale * _unpack(_pack(math.log(ratio)))[0]))[0]

    def randomize_ms(self, ms: int, scale: Any) -> int:
        """randomize-time-ms with `:randomize-time` = scale (NIL: no change, T: 3)."""
        if scale is None or ms == 0:
            return ms
        step = round(Fraction(ms, 3 if scale is True else int(scale)))
        return ms - step + self.below(1 + 2 * step)

    def randomize_s(self, seconds: float, scale: Any) -> float:
        """randomize-time of a time in seconds, a single float as ACT-R computes it:
        t/n · (n − 1 + act-r-random 2.0)."""
        if scale is None or seconds == 0:
            return seconds
        n = 3 if scale is True else int(scale)
        return single(single(single(seconds) / n) * single(n - 1 + self.uniform(2.0)))

    def pick(self, items: Sequence[T]) -> T:
        """random-item: one of the items."""
        return items[self.below(len(items))]

    def permute(self, items: Sequence[T]) -> list[T]:
        """permute-list: a random order of the items, built as ACT-R builds it."""
        rest = list(items)
        out: list[T] = []
        while rest:
            out.insert(0, rest.pop(self.below(len(rest))))
        return out
