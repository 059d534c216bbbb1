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
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any

from runtime.engine import lisp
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
        d = values[":BLL"]
        if d is None:
            return chunk.base_level if chunk.base_level is not None else values[":BLC"]
        now = self.now_ms
        ol = values[":OL"]
        refs = chunk.ref_times_ms if ol is None else chunk.ref_times_ms[-ol:] if ol is not True else ()
        ages = [(now - t) / 1000 for t in reversed(refs)]
        return base_level_learned(chunk.n_refs, (now - chunk.creation_ms) / 1000, ages, d, ol) + values[":BLC"]

    def sources(self) -> list[tuple[Any, float]]:
        """(j, W_j) for every slot value j of the chunks in source buffers."""
        values = self.model.params.values
        if values[":MAS"] is None:
            return []
        out: list[tuple[Any, float]] = []
        store = self.model.chunks
        for buffer in self.model.buffers.buffers.values():
            if buffer.activation_param is None or buffer.chunk is None:
                continue
            w = values[buffer.activation_param]
            js = [store.canonical(v) for v in buffer.chunk.slots.values() if is_chunk_value(v)]
            if w and js:
                out.extend((j, w / len(js)) for j in js)
        return out

    def sji(self, j: Any, chunk: Chunk) -> float:
        """S_ji = S − ln(fan_j / n_ji), 0 when j is not associated with the chunk."""
        canonical = self.model.chunks.canonical
        n = sum(1 for v in chunk.slots.values() if is_chunk_value(v) and canonical(v) == j)
        n += j == chunk.name
        if not n:
            return 0.0
        value = self.model.params.values[":MAS"] - math.log(self.fan(j) / n)
        if value < 0 and self.model.params.values[":NSJI"] is not True:
            if self.model.params.values[":NSJI"] is not None:
                self.model.warn(f"Calculated Sji value between {j} and {chunk.name} is negative, but using a "
                                f"value of 0.")
            return 0.0
        return value

    def spreading(self, chunk: Chunk, sources: list[tuple[Any, float]]) -> float:
        return sum(w * self.sji(j, chunk) for j, w in sources)

    def similarity(self, a: Any, b: Any) -> float:
        values = self.model.params.values
        hooked = self._hooked_similarity(values[":SIM-HOOK"], a, b, values[":CACHE-SIM-HOOK-RESULTS"] is True)
        if hooked is not None:
            return hooked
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
        random = values[":ANS"] or values[":PAS"] or values[":ER"]
        if random and len(matching) > 1:
            if recent is not None and recently is True:
                # ACT-R takes the marked chunks in the order of its finsts, oldest first
                rank = {name: i for i, name in enumerate(recent)}
                matching.sort(key=lambda c: rank[c.name], reverse=partial)
            else:
                matching.sort(key=_listed_first if partial else _listed)
        if not esc:
            return Retrieval(self._pick(matching), None, 0)  # ACT-R picks among them as they are listed
        sources = self.sources()
        best: list[Chunk] = []
        best_a = -math.inf
        for chunk in matching:
            a = self.activation(chunk, sources, scored, mp=mp)
            if not best or a > best_a:
                best, best_a = [chunk], a
            elif a == best_a:
                best.append(chunk)
        if not best or best_a < threshold:
            return Retrieval(None, None, self.latency_ms(threshold))
        # ACT-R gathers the tied by pushing each onto its list: the last scored comes first
        return Retrieval(self._pick(best[::-1]), best_a, self.latency_ms(best_a))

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
