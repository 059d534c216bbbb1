"""Declarative memory and the retrieval buffer, with ACT-R 7.27's activation equations.

    A_i = B_i + Σ_b Σ_j W_bj·S_ji + P_i + ε_i            (activation)
    B_i = ln(n/(1−d)) − d·ln L                            (:bll d, :ol t)
    B_i = ln Σ_j t_j^−d                                   (:ol nil; every age floored at 50 ms)
    S_ji = S − ln(fan_j / n_ji)                           (:mas S; n_ji: times j is in a slot of i,
                                                           i counting as holding itself; negative → 0)
    P_i = MP·Σ_k M_ki                                     (:mp; similarities :ms, :md, set-similarities)
    ε = s·ln((1−p)/p)                                     (logistic noise, :ans s; :pas once per chunk)
    retrieval time F·e^(−f·A_i), failure F·e^(−f·τ)       (:lf F, :le f, :rt τ), in whole ms

As in ACT-R 7, a chunk-type is no test: a request matches on slots only. Among equally good
chunks the first by name wins (ACT-R's `string<`), or a random one with `:er t`.

Noise is drawn as Lisp ACT-R draws it, so a seeded run gives its trace: per matching chunk in
the order its memory lists them (chunks grouped by the set of slots they fill, the group used
last first, the newest chunk of a group first; with `:recently-retrieved t` the marked chunks
oldest mark first; under partial matching the reverse), the transient noise first, then —
the first time the chunk is scored — its permanent noise.

A request never scans chunks that cannot match: chunks are indexed by (slot, value), and the
shortest list among the request's `=` tests is the candidate set. Only a request without any
such test, or partial matching (which must consider mismatching chunks), looks at all of memory.
"""
from __future__ import annotations

import math
from collections import defaultdict
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from runtime.engine import lisp
from runtime.engine.actr_random import single
from runtime.engine.buffers import Buffer
from runtime.engine.chunks import Chunk, MergeKey, is_chunk_value
from runtime.engine.errors import LispError
from runtime.engine.module import BufferSpec, Module, ModuleError, Request
from runtime.engine.params import Parameter, anything
from runtime.engine.scheduler import MAX, Event, seconds_to_ms
from runtime.engine.slot_equality import slot_equal, slot_key
from runtime.engine.slotmath import compare

MIN_AGE_S = 0.05
NO_REFERENCES = -999999.0  # ACT-R's base level of a chunk without references
_EMPTY: list[Chunk] = []
_ANY = object()  # no :recently-retrieved in the request


def base_level_learned(n: float, life_s: float, ages_s: list[float], d: float, ol: Any) -> float:
    """B_i from n references over a life of `life_s`; `ages_s` are the kept references' ages,
    most recent first (all of them with :ol nil, the k most recent with :ol k)."""
    if n <= 0:
        return NO_REFERENCES
    if ol is True:
        return math.log(n * max(life_s, MIN_AGE_S) ** -d / (1 - d))
    total = sum(max(t, MIN_AGE_S) ** -d for t in ages_s)
    if ol is not None and n > ol and ages_s:
        oldest = ages_s[-1]
        total += (n - ol) * (max(life_s, 0.0) ** (1 - d) - max(oldest, 0.0) ** (1 - d)) / (
            max(life_s - oldest, MIN_AGE_S) * (1 - d))
    return math.log(total)


def _listed(chunk: Chunk) -> tuple[int, int]:
    """Where ACT-R's memory lists a chunk: newest slot signature first, newest chunk first."""
    return -chunk.dm_group, -chunk.dm_order


def _listed_first(chunk: Chunk) -> tuple[int, int]:
    """The reverse of `_listed`, the order partial matching scores chunks in."""
    return chunk.dm_group, chunk.dm_order


def _f(x: float) -> str:
    """A number as ACT-R's ~f prints its single-floats: plain notation, the shortest digits."""
    return np.format_float_positional(np.float32(x), unique=True, trim="0")


def _silent(text: str) -> None:
    """The lines of an :act level that does not show them."""


def _trace_best(out: Callable[[str], None], chunk: Chunk, a: float, best: list[Chunk], best_a: float,
                shown: float) -> None:
    """ACT-R's :act line on how a newly scored chunk (activation `a`, printed as `shown`) stands
    against the best so far."""
    if not best:
        out(f"Chunk {chunk.name} has the current best activation {_f(shown)}")
    elif a == best_a:
        out(f"Chunk {chunk.name} matches the current best activation {_f(shown)}")
    elif a > best_a:
        out(f"Chunk {chunk.name} is now the current best with activation {_f(shown)}")


@dataclass(frozen=True, slots=True)
class Retrieval:
    """What a retrieval request found: the chunk (None on failure), its activation and latency."""

    chunk: Chunk | None
    activation: float | None
    latency_ms: int


class Declarative(Module):
    name = "DECLARATIVE"
    buffers = (BufferSpec("RETRIEVAL", ":RETRIEVAL-ACTIVATION"),)
    parameters = (Parameter(":NSJI", "WARN", anything, "T: allow negative Sji; WARN or NIL: use 0 (WARN says so)"),)

    def __init__(self) -> None:
        super().__init__()
        self._sim_cache: dict[tuple[Any, Any, Any], Any] = {}
        self._clear_memory()

    def _clear_memory(self) -> None:
        self.chunks: list[Chunk] = []
        self._by_key: dict[MergeKey, Chunk] = {}
        # (slot, value) → the DM chunks holding it; a pair only one chunk holds (a number, a
        # name) maps to that chunk itself, which keeps a large memory's index small
        self._by_slot: dict[tuple[str, Any], Chunk | list[Chunk]] = {}
        self._fan: dict[Any, int] = defaultdict(int)  # counted for chunk values, the only sources
        self._groups: dict[tuple[str, ...], int] = {}  # filled slots → when first stored (ACT-R's listing)
        self.similarities: dict[tuple[Any, Any], float] = {}
        self._finsts: dict[str, int] = {}
        self._pending: Event | None = None

    def attach(self, model) -> None:
        super().attach(model)
        model.buffers.on_clear.append(self._merge_cleared)
        # ACT-R copies a chunk's permanent noise with it, drawing it first if it has none yet
        model.chunks.before_copy = self._permanent_noise

    def reset(self) -> None:
        super().reset()
        self._clear_memory()

    # ------------------------------------------------------------------ memory contents

    def add(self, chunk: Chunk, merge: bool = True) -> Chunk:
        """Put `chunk` into memory now, merging it into an equal chunk if there is one
        (`merge=False`, as add-dm does: keep it as a chunk of its own)."""
        store = self.model.chunks
        now = self.now_ms
        origin = chunk.origin
        twin: Chunk | None
        if merge and origin is not None and origin.in_dm:
            key = None  # an unmodified copy: its origin is the twin, no search needed
            twin = origin
        else:
            key = store.merge_key(chunk)
            twin = self._by_key.get(key) if merge else None
        if twin is not None and twin is not chunk:
            twin.n_refs += 1
            twin.ref_times_ms.append(now)
            store.alias(chunk, twin)
            return twin
        if not chunk.in_dm:
            self._store((chunk,))
        return chunk

    def add_unmerged(self, chunks: Iterable[Chunk]) -> None:
        """What add-dm does: each chunk into memory as a chunk of its own, in order."""
        self._store(chunk for chunk in chunks if not chunk.in_dm)

    def _store(self, chunks: Iterable[Chunk]) -> None:
        # written for add-dm's thousands of chunks at once: everything it needs looked up once
        now, stored = self.now_ms, self.chunks
        new = list(chunks)
        for chunk in new:
            chunk.in_dm = True
            chunk.origin = None
            chunk.creation_ms = now
            chunk.n_refs = 1
            chunk.ref_times_ms = [now]
            chunk.dm_order = len(stored)
            stored.append(chunk)
        self._index(new)

    def _index(self, chunks: Iterable[Chunk]) -> None:
        """Memory's indexes of the chunks' contents: by merge key, by (slot, value), the fan, and
        the group of chunks filling the same slots (the order ACT-R lists memory in)."""
        keys, by_key, by_slot, fan, groups = (self.model.chunks.merge_key, self._by_key, self._by_slot,
                                              self._fan, self._groups)
        for chunk in chunks:
            key = keys(chunk)
            signature = tuple(pair[0] for pair in key)
            chunk.dm_group = groups.setdefault(signature, len(groups))
            by_key.setdefault(key, chunk)
            for pair in key:
                value = pair[1]
                equal_as = slot_key(value)
                # the key's own (slot, value) pair indexes the chunk where ACT-R's equality is Python's
                entry = pair if equal_as is value else (pair[0], equal_as)
                held = by_slot.get(entry)
                if held is None:
                    by_slot[entry] = chunk
                elif isinstance(held, list):
                    held.append(chunk)
                else:
                    by_slot[entry] = [held, chunk]
                if type(value) is str and value[:1] != ":":  # is_chunk_value, inline on this hot path
                    fan[value] += 1

    def _unindex(self, chunk: Chunk, key: MergeKey) -> None:
        if self._by_key.get(key) is chunk:
            del self._by_key[key]
        for slot, value in key:
            entry = (slot, slot_key(value))
            held = self._by_slot.get(entry)
            if isinstance(held, list):
                held.remove(chunk)
            elif held is chunk:
                del self._by_slot[entry]
            if is_chunk_value(value):
                self._fan[value] -= 1

    def modify(self, name: str, slots: dict[str, Any]) -> Chunk:
        """`mod-chunk` of a chunk in memory: its slots change in place, and the change counts
        as an encoding of it (a reference now, as when a copy merges back); its name, creation
        time and earlier references stay. Memory's indexes follow the new contents."""
        chunk = self._known(name)
        store = self.model.chunks
        self._unindex(chunk, store.merge_key(chunk))
        chunk.slots.update(slots)
        chunk.modified()
        self._index((chunk,))
        chunk.n_refs += 1
        chunk.ref_times_ms.append(self.now_ms)
        return chunk

    def _merge_cleared(self, buffer: Buffer, chunk: Chunk) -> None:
        self.add(chunk)

    def get(self, name: str) -> Chunk | None:
        chunk = self.model.chunks.get(name)
        return chunk if chunk is not None and chunk.in_dm else None

    def _known(self, name: str) -> Chunk:
        chunk = self.get(name)
        if chunk is None:
            raise ModuleError(f"no chunk named {name} in declarative memory")
        return chunk

    def set_base_levels(self, entries: Iterable[tuple[str, float, float | None]]) -> None:
        """`(set-base-levels (name n-or-level [creation-time]) ...)`: with :bll on, the chunk
        has n references since the creation time; with :bll off, the level is B itself."""
        for name, value, creation in entries:
            self._set_base_level(self._known(name), value, creation)

    def set_all_base_levels(self, value: float, creation: float | None) -> None:
        for chunk in self.chunks:
            self._set_base_level(chunk, value, creation)

    def _set_base_level(self, chunk: Chunk, value: float, creation: float | None) -> None:
        if creation is not None:
            chunk.creation_ms = seconds_to_ms(creation)
        if self.param(":BLL") is None:
            chunk.base_level = float(value)
            return
        # ACT-R's even-references: n references spread evenly back from now to the creation
        now = self.now_ms
        chunk.n_refs = value
        step = (now - chunk.creation_ms) / value if value > 0 else 0
        chunk.ref_times_ms = [now - i * step for i in range(round(value), 0, -1)]

    def set_similarities(self, entries: Iterable[tuple[Any, Any, float]]) -> None:
        for a, b, value in entries:
            self.similarities[(a, b)] = float(value)
            self.similarities[(b, a)] = float(value)

    def fan(self, value: Any) -> int:
        """fan_j: the DM chunks that hold j in a slot, plus one for j itself."""
        return self._fan.get(self.model.chunks.canonical(value), 0) + 1

    # ------------------------------------------------------------------ equations

    def base_level(self, chunk: Chunk) -> float:
        values = self.model.params.values
        if values[":BLL"] is None:
            return chunk.base_level if chunk.base_level is not None else values[":BLC"]
        return self._learned(chunk) + values[":BLC"]

    def _kept_references(self, chunk: Chunk) -> Sequence[float]:
        """The reference times :ol keeps, oldest first."""
        ol = self.model.params.values[":OL"]
        return chunk.ref_times_ms if ol is None else chunk.ref_times_ms[-ol:] if ol is not True else ()

    def _learned(self, chunk: Chunk) -> float:
        """B_i of base-level learning, before :blc."""
        values = self.model.params.values
        now = self.now_ms
        ages = [(now - t) / 1000 for t in reversed(self._kept_references(chunk))]
        return base_level_learned(chunk.n_refs, (now - chunk.creation_ms) / 1000, ages, values[":BLL"], values[":OL"])

    def sources(self) -> list[tuple[Any, float]]:
        """(j, W_j) for every slot value j of the chunks in source buffers."""
        return [(j, w / len(js)) for _, _, w, js in self._source_buffers() for j in js]

    def _source_buffers(self) -> list[tuple[str, str, float, list[Any]]]:
        """(buffer, its chunk, W, the chunk's slot values that are chunks) of every buffer spreading."""
        values = self.model.params.values
        if values[":MAS"] is None:
            return []
        out: list[tuple[str, str, float, list[Any]]] = []
        store = self.model.chunks
        for buffer in self.model.buffers.buffers.values():
            if buffer.activation_param is None or buffer.chunk is None:
                continue
            w = values[buffer.activation_param]
            if w:
                out.append((buffer.name, buffer.chunk.name, w,
                            [store.canonical(v) for v in buffer.chunk.slots.values() if is_chunk_value(v)]))
        return out

    def sji(self, j: Any, chunk: Chunk) -> float:
        """S_ji = S − ln(fan_j / n_ji), 0 when j is not associated with the chunk."""
        n = self._links(j, chunk)
        if not n:
            return 0.0
        value = self.model.params.values[":MAS"] - math.log(self.fan(j) / n)
        if value < 0 and self.model.params.values[":NSJI"] is not True:
            if self.model.params.values[":NSJI"] is not None:
                self.model.warn(f"Calculated Sji value between {j} and {chunk.name} is negative, but using a "
                                f"value of 0.")
            return 0.0
        return value

    def _links(self, j: Any, chunk: Chunk) -> int:
        """n_ji: the chunk's slots holding j, plus one when j is the chunk itself."""
        canonical = self.model.chunks.canonical
        return sum(1 for v in chunk.slots.values() if is_chunk_value(v) and canonical(v) == j) + (j == chunk.name)

    def spreading(self, chunk: Chunk, sources: list[tuple[Any, float]]) -> float:
        return sum(w * self.sji(j, chunk) for j, w in sources)

    def similarity(self, a: Any, b: Any) -> float:
        values = self.model.params.values
        hooked = self._hooked_similarity(values[":SIM-HOOK"], a, b, values[":CACHE-SIM-HOOK-RESULTS"] is True)
        return self._listed_similarity(a, b) if hooked is None else hooked

    def _listed_similarity(self, a: Any, b: Any) -> float:
        """The similarity of two values from set-similarities, :ms and :md."""
        values = self.model.params.values
        if not (is_chunk_value(a) and is_chunk_value(b)):
            return values[":MS"] if slot_equal(a, b) else values[":MD"]
        found = self.similarities.get((a, b))
        if found is not None:
            return found
        return values[":MS"] if a == b else values[":MD"]

    def _hooked_similarity(self, hook: Any, a: Any, b: Any, cached: bool) -> float | None:
        """The :sim-hook's number for the pair, None when there is no hook or it gives no number
        (then the similarities apply). Cached results outlive a reset, as in ACT-R, and belong to
        the hook that gave them."""
        if hook is None:
            return None
        key = (hook, a, b)
        if cached and key in self._sim_cache:
            result = self._sim_cache[key]
        else:
            call = ("list", (hook, ("quote", a), ("quote", b)))
            model = self.model
            try:
                result = lisp.evaluate(call, lisp.Env({}, model.globals, model.rng, model.functions,
                                                      dispatch=model.call))
            except LispError as exc:
                raise ModuleError(f":sim-hook: {exc}") from exc
            if cached:
                self._sim_cache[key] = result
        return float(result) if lisp.is_number(result) else None

    def mismatch(self, chunk: Chunk, tests: Sequence[tuple[str, str, Any]], mp: float | None = None) -> float:
        """P_i over the request's = and - tests: MP·M for =, MP·:md for a - that holds the value."""
        values = self.model.params.values
        mp = values[":MP"] if mp is None else mp
        ms, md = values[":MS"], values[":MD"]
        canonical = self.model.chunks.canonical
        total = 0.0
        for op, slot, v in tests:
            sim = self.similarity(v, canonical(chunk.slots.get(slot)))
            if op == "=":
                total += mp * sim
            elif sim == ms:
                total += mp * md
        return total

    def activation(self, chunk: Chunk, sources: list[tuple[Any, float]], partial: Sequence[tuple[str, str, Any]] = (),
                   noise: bool = True, mp: float | None = None) -> float:
        """A_i; `partial` are the = and - tests partial matching scores (with `mp`, default :mp)."""
        values = self.model.params.values
        a = self.base_level(chunk)
        if sources:
            a += self.spreading(chunk, sources)
        mp = values[":MP"] if mp is None else mp
        if partial and mp is not None:
            a += self.mismatch(chunk, partial, mp)
        if noise:
            ans = values[":ANS"]
            if ans:
                a += self.rng.noise(ans)
            a += self._permanent_noise(chunk)
        return a

    def _permanent_noise(self, chunk: Chunk) -> float:
        """The chunk's permanent noise, drawn the first time it is needed (0 without :pas)."""
        if chunk.permanent_noise is None:
            pas = self.model.params.values[":PAS"]
            chunk.permanent_noise = self.rng.noise(pas) if pas else 0.0
        return chunk.permanent_noise

    def traced_activation(self, chunk: Chunk, scored: Sequence[tuple[str, str, Any]], mp: float | None,
                          medium: bool) -> tuple[float, float]:
        """`activation` (the same value from the same draws) and the activation ACT-R prints for it,
        printing ACT-R's :act lines as it goes: the components at medium and high, the total at
        every level. ACT-R computes the printed numbers in single floats, step by step, so the
        numbers shown are worked out so too."""
        values = self.model.params.values
        out = self.model.output if medium else _silent
        out(f"Computing activation for chunk {chunk.name}")
        out("Computing base-level")
        a = self.base_level(chunk)
        blc = single(values[":BLC"])
        if values[":BLL"] is not None:
            out(f"Starting with blc: {_f(blc)}")
            learned = NO_REFERENCES
            if chunk.n_refs > 0:
                refs = list(reversed(self._kept_references(chunk)))
                n = int(chunk.n_refs) if float(chunk.n_refs).is_integer() else chunk.n_refs
                out(f"Computing base-level from {n} references ({' '.join(f'{t / 1000:.3f}' for t in refs)})")
                out(f"  creation time: {chunk.creation_ms / 1000:.3f} decay: {_f(values[':BLL'])}  "
                    f"Optimized-learning: {lisp.lisp_repr(values[':OL'])}")
                learned = self._single_learned(chunk, refs)
                out(f"base-level value: {_f(learned)}")
            shown = single(blc + learned)
        else:
            shown = blc if chunk.base_level is None else single(chunk.base_level)
            out(f"User provided chunk base-level: {_f(shown)}" if chunk.base_level is not None
                else f"Starting with blc: {_f(shown)}")
        out(f"Total base-level: {_f(shown)}")
        if values[":MAS"] is not None:
            out("Computing activation spreading from buffers")
            spread = shown_spread = 0.0
            for buffer, held, w, js in self._source_buffers():
                out(f"  Spreading {_f(w)} from buffer {buffer} chunk {held}")
                out(f"    sources of activation are: {lisp.lisp_repr(('list', tuple(js)))}")
                level = single(single(w) / len(js)) if js else 0.0
                for j in js:
                    sji = self.sji(j, chunk)
                    shown_sji = 0.0 if sji == 0.0 else single(
                        single(values[":MAS"]) - single(math.log(single(self.fan(j) / self._links(j, chunk)))))
                    out(f"    Spreading activation  {_f(single(level * shown_sji))} from source {j} level  "
                        f"{_f(level)} times Sji {_f(shown_sji)}")
                    spread += w / len(js) * sji
                    shown_spread = single(shown_spread + single(level * shown_sji))
            out(f"Total spreading activation: {_f(shown_spread)}")
            a += spread
            shown = single(shown + shown_spread)
        if mp is not None:
            pm, shown_pm = self._traced_mismatch(chunk, scored, mp, out)
            a += pm
            shown = single(shown + shown_pm)
        ans = values[":ANS"]
        transient = self.rng.noise(ans) if ans else 0.0
        permanent = self._permanent_noise(chunk)
        out(f"Adding transient noise {_f(transient)}")
        out(f"Adding permanent noise {_f(permanent)}")
        if ans:
            a += transient
        a += permanent
        shown = single(shown + single(single(transient) + single(permanent)))
        self.model.output(f"Chunk {chunk.name} has an activation of: {_f(shown)}")
        return a, shown

    def _single_learned(self, chunk: Chunk, refs: list[float]) -> float:
        """B_i before :blc as ACT-R works it out, in single floats over whole-ms ages (the
        references, most recent first, are those :ol keeps)."""
        values = self.model.params.values
        d, ol, n = single(values[":BLL"]), values[":OL"], chunk.n_refs
        now = self.now_ms
        scale = single(math.log(single(0.001 ** -d)))
        if ol is True:
            life = single(max(0.05, single((now - chunk.creation_ms) / 1000)))
            return single(math.log(single(single(n * single(life ** -d)) / single(1 - d))))
        value = 0.0
        for t in refs:
            value = single(value + single(max(50.0, now - t) ** -d))
        if ol is not None and n > ol and refs:
            power = single(1 - d)
            last, born = refs[-1], chunk.creation_ms
            value = single(value + single(
                single((n - ol) * single(single(max(0.0, now - born) ** power) - single(max(0.0, now - last) ** power)))
                / single(max(50.0, last - born) * power)))
        return single(single(math.log(value)) + scale)

    def _traced_mismatch(self, chunk: Chunk, tests: Sequence[tuple[str, str, Any]], mp: float,
                         out: Callable[[str], None]) -> tuple[float, float]:
        """`mismatch` and the single-float total ACT-R prints, with its lines for each slot compared."""
        values = self.model.params.values
        ms, md = values[":MS"], values[":MD"]
        out("Computing partial matching component")
        total = shown_total = 0.0
        for op, slot, v in tests:
            have = self.model.chunks.canonical(chunk.slots.get(slot))
            out(f"  comparing slot {slot}")
            out(f"  Requested: {op} {lisp.lisp_repr(v)}  Chunk's slot value: {lisp.lisp_repr(have)}")
            hooked = self._hooked_similarity(values[":SIM-HOOK"], v, have, values[":CACHE-SIM-HOOK-RESULTS"] is True)
            sim = self._listed_similarity(v, have) if hooked is None else hooked
            out(f"  similarity: {_f(sim)}" if hooked is None else f"  similarity hook returns: {_f(sim)}")
            if op == "=":
                effect, shown = mp * sim, single(single(mp) * single(sim))
            elif sim == ms:
                effect, shown = mp * md, single(single(mp) * single(md))
            else:
                out("  negation test with similarity not ms has no effect")
                effect = shown = 0.0
            out(f"  effective similarity value is {_f(shown)}")
            total += effect
            shown_total = single(shown_total + shown)
        out(f"Total similarity score {_f(shown_total)}")
        return total, shown_total

    def latency_ms(self, activation: float) -> int:
        # ACT-R keeps :lf in whole ms and rounds the product
        values = self.model.params.values
        return round(seconds_to_ms(values[":LF"]) * math.exp(-values[":LE"] * activation))

    # ------------------------------------------------------------------ retrieval

    def _candidates(self, request: Request, partial: bool) -> list[Chunk]:
        if not partial:
            aliases = self.model.chunks.aliases
            by_slot = self._by_slot
            best: list[Chunk] | None = None
            for op, slot, v in request.tests:
                if op == "=" and v is not None:
                    held = by_slot.get((slot, slot_key(aliases.get(v, v) if isinstance(v, str) else v)), _EMPTY)
                    found = held if isinstance(held, list) else [held]
                    if best is None or len(found) < len(best):
                        best = found
            if best is not None:
                return best
        return self.chunks

    def _recent(self) -> dict[str, int]:
        """The finsts still valid: name → time marked, oldest first (so expiry stops early)."""
        finsts = self._finsts
        if finsts:
            span = seconds_to_ms(self.model.params.values[":DECLARATIVE-FINST-SPAN"])
            now = self.now_ms
            while finsts:
                oldest = next(iter(finsts))
                if now - finsts[oldest] <= span:
                    break
                del finsts[oldest]
        return finsts

    def retrieve(self, request: Request) -> Retrieval:
        """Find the chunk a request retrieves, with its activation and the time it takes."""
        if request.chunk is not None:
            request = self._spec_of(request)
        values = self.model.params.values
        esc = values[":ESC"]
        params = request.params
        # :mp-value and :rt-value stand in for :mp and :rt in this one request
        mp = params.get(":MP-VALUE", values[":MP"]) if params else values[":MP"]
        threshold = params.get(":RT-VALUE", values[":RT"]) if params else values[":RT"]
        partial = bool(esc) and mp is not None
        recently = params.get(":RECENTLY-RETRIEVED", _ANY) if params else _ANY
        if recently == "RESET":
            self._finsts.clear()
            recently = _ANY
        recent = self._recent() if recently is not _ANY else None
        canonical = self.model.chunks.canonical
        exact: list[tuple[str, str, Any]] = []  # must hold for a chunk to be considered
        scored: list[tuple[str, str, Any]] = []  # = and - tests, under partial matching
        filled: list[str] = []  # under partial matching, slots that must still be full
        empty: list[str] = []  # … or empty
        for op, slot, v in request.tests:
            v = canonical(v)
            if partial and op in ("=", "-"):
                scored.append((op, slot, v))
                # as ACT-R's chunk-spec: `= nil` needs the slot empty, `= x` and `- nil` filled,
                # and `- x` neither (a chunk without the slot does not hold x)
                if v is None:
                    (empty if op == "=" else filled).append(slot)
                elif op == "=":
                    filled.append(slot)
            else:
                exact.append((op, slot, v))
        equal = [(slot, v) for op, slot, v in exact if op == "="]
        other = [t for t in exact if t[0] != "="]
        matching = []
        for chunk in self._candidates(request, partial):
            if recent is not None and (chunk.name in recent) != (recently is True):
                continue
            slots = chunk.slots
            if partial and not (all(slots.get(s) is not None for s in filled)
                                and all(slots.get(s) is None for s in empty)):
                continue
            for slot, v in equal:
                have = slots.get(slot)
                # symbols (most tests) are ACT-R-equal when ==; anything else by slot_equal
                if (have != v if type(v) is str else not slot_equal(have, v)) and canonical(have) != v:
                    break
            else:
                if all(compare(op, canonical(slots.get(slot)), v) for op, slot, v in other):
                    matching.append(chunk)
        act = values[":ACT"]
        # ACT-R's order matters to the draws, and to the :act trace
        if (act is not None or values[":ANS"] or values[":PAS"] or values[":ER"]) and len(matching) > 1:
            if recent is not None and recently is True:
                # ACT-R takes the marked chunks in the order of its finsts, oldest first
                rank = {name: i for i, name in enumerate(recent)}
                matching.sort(key=lambda c: rank[c.name], reverse=partial)
            else:
                matching.sort(key=_listed_first if partial else _listed)
        if act is not None and act != "LOW":
            self._trace_matches(request.tests, recent, recently, matching, partial, act != "MEDIUM")
        if not esc:
            return Retrieval(self._pick(matching), None, 0)  # ACT-R picks among them as they are listed
        sources = self.sources()
        best: list[Chunk] = []
        best_a = -math.inf
        shown: dict[str, float] = {}  # under :act, the activations ACT-R prints
        for chunk in matching:
            if act is None:
                a = self.activation(chunk, sources, scored, mp=mp)
            else:
                a, shown[chunk.name] = self.traced_activation(chunk, scored, mp, act != "LOW")
                _trace_best(self.model.output if act != "LOW" else _silent, chunk, a, best, best_a,
                            shown[chunk.name])
            if not best or a > best_a:
                best, best_a = [chunk], a
            elif a == best_a:
                best.append(chunk)
        if not best or best_a < threshold:
            if act is not None:
                self.model.output(f"No chunk above the retrieval threshold: {_f(threshold)}" if best
                                  else "No matching chunk found retrieval failure")
            return Retrieval(None, None, self.latency_ms(threshold))
        # ACT-R gathers the tied by pushing each onto its list: the last scored comes first
        chosen = self._pick(best[::-1])
        if act is not None and chosen is not None:
            value = _f(shown[chosen.name])
            self.model.output(f"Chunk {chosen.name} with activation {value} is the best" if len(best) == 1
                              else f"Chunk {chosen.name} chosen among the chunks with activation {value}")
        return Retrieval(chosen, best_a, self.latency_ms(best_a))

    def _trace_matches(self, tests: Sequence[tuple[str, str, Any]], recent: dict[str, int] | None, recently: Any,
                       matching: list[Chunk], partial: bool, high: bool) -> None:
        """ACT-R's :act lines before the activations (medium: the chunks that match exactly; high:
        also those of the request's slots that do not, and the recently retrieved ones set aside),
        over the chunks ACT-R considers: those filling the slots the request needs filled and
        leaving empty those it needs empty, in memory's order."""
        out = self.model.output
        filled = {slot for op, slot, v in tests if (op == "-") == (v is None)}
        empty = {slot for op, slot, v in tests if op == "=" and v is None}
        listed = sorted((c for c in self.chunks if all(c.slots.get(s) is not None for s in filled)
                         and all(c.slots.get(s) is None for s in empty)), key=_listed)
        if recent is not None:
            if recently is True:
                rank = {name: i for i, name in enumerate(recent)}
                listed = sorted((c for c in listed if c.name in recent), key=lambda c: rank[c.name])
                if high:
                    out(f"Only recently retrieved chunks: {lisp.lisp_repr(('list', tuple(c.name for c in listed)))}")
            else:
                if high:
                    out("Removing recently retrieved chunks:")
                    for c in listed:
                        if c.name in recent:
                            out(c.name)
                listed = [c for c in listed if c.name not in recent]
        found = {c.name for c in matching}
        for c in listed:
            if c.name not in found:
                if high:
                    out(f"Chunk {c.name} does not match")
            elif not partial:
                out(f"Chunk {c.name} matches")

    def _spec_of(self, request: Request) -> Request:
        """`+retrieval> =chunk` asks, as in ACT-R 7, for a chunk with that chunk's slot values."""
        chunk = None if request.chunk is None else self.model.chunks.get(request.chunk)
        if chunk is None:
            raise ModuleError(f"+retrieval> {request.chunk}: no such chunk")
        tests = tuple(("=", slot, v) for slot, v in chunk.slots.items() if v is not None)
        return Request(request.buffer, None, tests, request.params, production=request.production)

    def _pick(self, tied: list[Chunk]) -> Chunk | None:
        """One of the equally good chunks, in the order ACT-R holds them."""
        if len(tied) <= 1:
            return tied[0] if tied else None
        if self.model.params.values[":ER"]:
            return self.rng.pick(tied)
        return min(tied, key=lambda c: c.name)

    def query(self, buffer: str, query: str, value: Any) -> bool:
        if query == "RECENTLY-RETRIEVED":
            chunk = self.model.buffers[buffer].chunk
            held = None if chunk is None else chunk.origin.name if chunk.origin is not None else chunk.name
            return (held is not None and held in self._recent()) == (value is True)
        return super().query(buffer, query, value)

    def request(self, request: Request) -> None:
        if self._pending is not None:
            self.model.warn("A retrieval event has been aborted by a new request")
            self._pending.cancel()
            self._pending = None
        self.busy = True
        self.error = False
        self.model.buffers["RETRIEVAL"].failure = False
        if request.isa is not None:
            request = request.with_defaults(self.model.type_defaults(request.isa))
        # at -2000, after every other action of this moment, so the sources have settled
        self._pending = self.schedule_ms(0, self._start, request, details="start-retrieval", priority=-2000,
                                         output="medium")

    def _start(self, request: Request) -> None:
        found = self.retrieve(request)
        if found.chunk is None:
            self._pending = self.schedule_ms(found.latency_ms, self._failed, details="RETRIEVAL-FAILURE")
        else:
            self._pending = self.schedule_ms(found.latency_ms, self._retrieved, found.chunk,
                                             details=f"RETRIEVED-CHUNK {found.chunk.name}", output="medium")

    def _retrieved(self, chunk: Chunk) -> None:
        self._pending = None
        self.busy = False
        recent = self._recent()
        recent.pop(chunk.name, None)
        recent[chunk.name] = self.now_ms
        if len(recent) > self.model.params.values[":DECLARATIVE-NUM-FINSTS"]:
            del recent[next(iter(recent))]
        self.schedule_ms(0, self.model.buffers.set_chunk, "RETRIEVAL", chunk, True,
                         details=f"SET-BUFFER-CHUNK RETRIEVAL {chunk.name}", priority=MAX)

    def _failed(self) -> None:
        self._pending = None
        self.busy = False
        self.error = True
        self.model.buffers["RETRIEVAL"].failure = True
