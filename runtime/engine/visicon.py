"""The visicon: the features a model can see, as ACT-R 7.27's vision module keeps them.

A feature is made from a flat slot/value list, as `add-visicon-features` takes it: a value
given as a list `(loc-value obj-value)` says what the visual-location chunk holds and what
the object made when the feature is attended holds (`value (text "b")`: the location's VALUE
is TEXT, the object's "b"). Each feature has three parts, as in Lisp ACT-R:

* its visicon chunk (VISICON-IDn), holding the object's values where given — what
  `+visual-location>` requests are matched against;
* its location chunk (VISUAL-LOCATIONn), what enters the visual-location buffer;
* its object spec, the chunk made when attention lands on it.

The visicon is kept ordered by x, y, z and then name, as Lisp keeps it, because that order
decides which of several equal features a random draw picks.
"""
from __future__ import annotations

import bisect
import math
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from typing import Any, TypeVar

from runtime.engine.chunks import Chunk, ChunkStore
from runtime.engine.lisp import is_number, is_tagged, lisp_repr
from runtime.engine.slot_equality import slot_equal
from ruletables.vision_types import ISA, LOC_SLOTS

T = TypeVar("T")


class FeatureError(ValueError):
    """A feature list add-visicon-features cannot make a feature of."""


@dataclass(eq=False)
class Feature:
    entry: Chunk  # VISICON-IDn: the values location requests test
    loc: Chunk  # VISUAL-LOCATIONn: what enters the visual-location buffer
    obj_spec: list[tuple[str, Any]]  # the object's chunk, ISA first when the feature names a type
    loc_slots: tuple[str, str, str] = LOC_SLOTS
    tstamp: int = 0  # when the feature entered the visicon (ms)
    new: bool = False  # attended NEW: entered less than :visual-onset-span ago and not attended yet
    shown: bool = False  # in the visicon now (kept by Visicon, so membership costs no search)

    @property
    def name(self) -> str:
        return self.entry.name

    def xyz(self) -> tuple[Any, Any, Any]:
        return xyz_of(self.entry, self.loc_slots)

    def sort_key(self) -> tuple[Any, ...]:
        x, y, z = self.xyz()
        return (x, y, z if is_number(z) else 0, self.entry.name)


def xyz_of(chunk: Chunk, slots: Sequence[str] = LOC_SLOTS) -> tuple[Any, Any, Any]:
    return chunk.get(slots[0]), chunk.get(slots[1]), chunk.get(slots[2])


def pixels_to_angle(pixels: float, distance: float) -> float:
    """Degrees of visual angle `pixels` subtend at `distance` pixels away."""
    return math.degrees(2 * math.atan2(pixels / 2, distance))


def size_of(chunk: Chunk, distance_slot: str) -> float:
    """ACT-R's simple-size: width × height in degrees², to 0.01; 1.0 without all three numbers."""
    w, h, d = chunk.get("WIDTH"), chunk.get("HEIGHT"), chunk.get(distance_slot)
    if is_number(w) and is_number(h) and is_number(d):
        return 0.01 * round(pixels_to_angle(w, d) * pixels_to_angle(h, d) / 0.01)
    return 1.0


def _items(value: Any) -> list[Any]:
    """A feature value's parts: (loc obj) lists give both, NIL gives none, anything else one."""
    if value is None:
        return []
    if is_tagged(value, "list"):
        return list(value[1])
    return [value]


def build_feature(store: ChunkStore, items: Sequence[Any], loc_slots: Sequence[str], view_dist: int,
                  is_type: Callable[[str], bool], defaults_of: Callable[[str], Iterable[tuple[str, Any]]]) -> Feature:
    """One feature from its flat slot/value list (add-visicon-features' argument), as Lisp builds it."""
    if not items or len(items) % 2:
        raise FeatureError("did not contain a valid feature")
    specs = [[slot, *_items(value)] for slot, value in zip(items[::2], items[1::2])]
    slots = list(loc_slots)
    chunk_specs = []
    for spec in specs:
        key = spec[0]
        if isinstance(key, str) and key.startswith(":"):
            where = {":X-SLOT": 0, ":Y-SLOT": 1, ":Z-SLOT": 2}.get(key)
            if where is None or len(spec) != 2 or not isinstance(spec[1], str):
                raise FeatureError("did not contain a valid feature")
            slots[where] = spec[1]
        elif not isinstance(key, str) or len(spec) > 3:
            raise FeatureError("did not contain a valid feature")
        else:
            chunk_specs.append(spec)
    isas = [s for s in chunk_specs if s[0] == ISA]
    if len(isas) > 1 or any(not (isinstance(t, str) and is_type(t)) for s in isas for t in s[1:]):
        raise FeatureError("did not contain a valid feature")
    if isas:
        isa = isas[0]
        chunk_specs.remove(isa)
        chunk_specs.insert(0, isa)
        if len(isa) == 3 and not any(s[0] == "KIND" for s in chunk_specs):
            chunk_specs.append(["KIND", isa[2], None])
        if len(isa) > 1:
            for slot, default in defaults_of(isa[1]):
                if not any(s[0] == slot for s in chunk_specs):
                    chunk_specs.append([slot, default])
        if len(isa) == 3:
            for slot, default in defaults_of(isa[2]):
                have = next((s for s in chunk_specs if s[0] == slot), None)
                if have is None:
                    chunk_specs.append([slot, None, default])
                elif len(have) == 2:
                    chunk_specs.remove(have)
                    chunk_specs.append([slot, have[1], default])
    loc_spec = [(s[0], s[1]) for s in chunk_specs if len(s) > 1 and s[1] is not None]
    has_x = any(slot == slots[0] and is_number(v) for slot, v in loc_spec)
    has_y = any(slot == slots[1] and is_number(v) for slot, v in loc_spec)
    obj_spec: list[tuple[str, Any]] = []
    for s in chunk_specs:
        if s[0] in slots:
            continue
        if len(s) == 3 and s[2] is not None:
            obj_spec.append((s[0], s[2]))
        elif len(s) == 2 and s[1] is not None:
            obj_spec.append((s[0], s[1]))
    entry_slots = {s[0]: (s[2] if len(s) == 3 and s[2] is not None else s[1] if len(s) > 1 else None)
                   for s in chunk_specs if s[0] != ISA}
    loc_type = next((v for slot, v in loc_spec if slot == ISA), None)
    loc = store.create(loc_type, {slot: v for slot, v in loc_spec if slot != ISA})
    entry = store.create(None, {slot: v for slot, v in entry_slots.items() if v is not None}, "VISICON-ID")
    if not (has_x and has_y):
        # Lisp makes both chunks before it checks the coordinates, so their names are used up
        store.discard(loc.name)
        store.discard(entry.name)
        raise FeatureError("did not contain a valid feature")
    for chunk in (loc, entry):
        if not is_number(chunk.get(slots[2])):
            chunk.slots[slots[2]] = view_dist
        if not is_number(chunk.get("SIZE")):
            chunk.slots["SIZE"] = size_of(chunk, slots[2])
    return Feature(entry, loc, obj_spec or [(ISA, "VISUAL-OBJECT")], (slots[0], slots[1], slots[2]))


# ------------------------------------------------------------------------------ text

WORD, SPACE, MISC = "word", "space", "misc"


def chop_string(text: str, word_chars: Iterable[str] = ()) -> list[str | int]:
    """ACT-R's chop-string: a line as words and runs of other marks (strings) and the number of
    spaces between them (integers), as vision.lisp carves it."""
    if not text:
        return []
    extra = set(word_chars)

    def state(c: str) -> str:
        if c.isalnum() or c in extra:
            return WORD
        return SPACE if c == " " or not c.isprintable() else MISC

    old = state(text[0])
    word, count = "", 0
    out: list[str | int] = []
    for c in text:
        now = state(c)
        if now == old and now in (WORD, MISC):
            word += c
            count = 0
        elif old in (WORD, MISC) and now != old:
            out.append(word)
            word = c if now != SPACE else ""
        elif old == SPACE and now != old:
            out.append(count + 1)
            word += c
        else:
            count += 1
        old = now
    if word:
        out.append(word)
    if out and isinstance(out[0], int):
        out[0] -= 1
    return out


def string_features(text: str, start_x: int, y: float, width_of: Callable[[str], int], height: float,
                    line_height: float = 0, x_off: int = 0, y_off: int = 0, loc_slots: Sequence[str] = LOC_SLOTS,
                    word_chars: Iterable[str] = (), x_of: Callable[[str, int], Any] | None = None) -> list[list[Any]]:
    """ACT-R's build-string-feats: one text feature per word of each line, centred on the word,
    in the flat form add-visicon-features takes — what a window shows for a text item."""
    features: list[list[Any]] = []
    if not text:
        return features
    space = width_of(" ")
    chars = tuple(word_chars)
    for line in text.split("\n"):
        x = x_of(line, start_x) if x_of is not None else start_x
        x = x if is_number(x) else start_x
        for word in chop_string(line, chars):
            if isinstance(word, str):
                width = width_of(word)
                features.append([ISA, ("list", ("VISUAL-LOCATION", "TEXT")), loc_slots[1], y + y_off, "HEIGHT", height,
                                 "VALUE", ("list", ("TEXT", ("str", word))), "WIDTH", width,
                                 loc_slots[0], x + x_off + round(width / 2)])
                x += width
            else:
                x += word * space
        y += line_height
    return features


# ------------------------------------------------------------------------------ searching

def objs_extreme(items: Iterable[T], key: Callable[[T], Any], lowest: bool) -> list[T]:
    """ACT-R's objs-min-val / objs-max-val: the items of the extreme value, the later ones first."""
    best: Any = None
    out: list[T] = []
    for item in items:
        value = key(item)
        if best is None or (value < best if lowest else value > best):
            best, out = value, [item]
        elif value == best:
            out.append(item)
    out.reverse()  # Lisp pushes each tie onto the front
    return out


def matching(features: Iterable[Feature], tests: Sequence[tuple[str, str, Any]],
             compare: Callable[[str, Any, Any], bool]) -> list[Feature]:
    """The features whose visicon chunk passes every test, in reverse order (find-matching-chunks)."""
    if tests:
        out = [f for f in features if all(compare(op, f.entry.slots.get(slot), value) for op, slot, value in tests)]
    else:
        out = list(features)
    out.reverse()
    return out


def distance(a: Sequence[Any], b: Sequence[Any]) -> float:
    """ACT-R's dist: coordinates that are not both numbers count as 0 apart."""
    return math.sqrt(sum((p - q) ** 2 for p, q in zip(a, b) if is_number(p) and is_number(q)))


def angle_between(p1: Sequence[float], p2: Sequence[float], center: Sequence[float]) -> float:
    """The angle from p1 to p2 about center, in [0, 2π), as clockwise/counterclockwise measure it."""
    a = math.atan2(p1[1] - center[1], p1[0] - center[0]) - math.atan2(p2[1] - center[1], p2[0] - center[0])
    return a + 2 * math.pi if a < 0 else a


def angle_from_view(xyz: Sequence[Any], other: Sequence[Any]) -> float:
    """Degrees between the line of sight through xyz and the feature at other (within-move)."""
    x1, y1, _ = xyz
    x2, y2, z2 = other
    return math.degrees(math.acos(z2 / math.sqrt((x2 - x1) ** 2 + (y2 - y1) ** 2 + z2 ** 2)))


def same_values(a: Chunk, b: Chunk) -> bool:
    """equal-chunks: the same slots filled with equal values."""
    fa = {k: v for k, v in a.slots.items() if v is not None}
    fb = {k: v for k, v in b.slots.items() if v is not None}
    return fa.keys() == fb.keys() and all(slot_equal(v, fb[k]) for k, v in fa.items())


@dataclass
class Visicon:
    """The features, in ACT-R's order, and the changes waiting for the next proc-display."""

    features: list[Feature] = field(default_factory=list)
    pending: list[tuple[str, Any]] = field(default_factory=list)  # (":add"|":delete"|":delete-all"|":update", …)

    def __iter__(self) -> Iterator[Feature]:
        return iter(self.features)

    def __len__(self) -> int:
        return len(self.features)

    def __contains__(self, feature: object) -> bool:
        return isinstance(feature, Feature) and feature.shown

    def insert(self, feature: Feature) -> None:
        bisect.insort(self.features, feature, key=Feature.sort_key)
        feature.shown = True

    def remove(self, feature: Feature) -> None:
        self.features = [f for f in self.features if f is not feature]
        feature.shown = False

    def clear(self) -> None:
        for f in self.features:
            f.shown = False
        self.features = []

    def named(self, name: str) -> Feature | None:
        found = next((f for f in self.features if f.name == name), None)
        if found is None:
            found = next((x for kind, x in self.pending if kind == ":add" and x.name == name), None)
        return found

    def printed(self, attended: Callable[[Feature], Any]) -> str:
        """print-visicon's table: name, attended, location, then every other slot, the most used first."""
        columns: dict[str, list[int]] = {}  # slot → [width, uses]
        loc_widths = [0, 0, 0]
        name_width = 4
        for f in self.features:
            name_width = max(name_width, len(f.loc.name))
            for slot, value in f.entry.slots.items():
                if value is None:
                    continue
                w = len(lisp_repr(value))
                if slot in f.loc_slots:
                    k = f.loc_slots.index(slot)
                    loc_widths[k] = max(loc_widths[k], w)
                elif slot in columns:
                    columns[slot][0] = max(columns[slot][0], w)
                    columns[slot][1] += 1
                else:
                    columns[slot] = [max(w, len(slot)), 1]
        # Lisp pushes each new slot to the front, then sorts stably by use
        order = sorted(reversed(list(columns)), key=lambda s: -columns[s][1])
        loc_w = sum(loc_widths) + 4
        lines = [f"{'Name':<{name_width}}  Att  {'Loc':<{loc_w}}  " + "".join(f"{s:<{columns[s][0]}}  " for s in order),
                 f"{'':-<{name_width}}  ---  {'':-<{loc_w}}  " + "  ".join("-" * columns[s][0] for s in order)]
        for f in self.features:
            x, y, z = (lisp_repr(v) for v in f.xyz())
            cells = "".join(f"{lisp_repr(f.entry.get(s)) if f.entry.get(s) is not None else '':<{columns[s][0]}}  "
                            for s in order)
            mark = {True: "T", None: "NIL"}.get(attended(f), "NEW")
            lines.append(f"{f.loc.name:<{name_width}}  {mark:<3}  ({x:>{loc_widths[0]}} {y:>{loc_widths[1]}} "
                         f"{z:>{loc_widths[2]}})  {cells}")
        return "\n".join(lines)
