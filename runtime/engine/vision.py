"""The vision module: the visicon and the visual-location and visual buffers, as ACT-R 7.27 has them.

Features enter the visicon through `add_visicon_features` (and change or leave it through
`modify_`/`delete_`/`delete_all_visicon_features`); the changes take effect at the module's
next proc-display, scheduled at once, which may stuff the visual-location buffer with the
location `set-visloc-default` describes (`screen-x lowest :attended new` by default) and
re-encodes the attended object when it changed or went away.

`+visual-location>` finds a feature by its slots (= - < > <= >=, `lowest`/`highest`,
`current`), `:attended t/nil/new` and `:nearest` (current, current-x/-y/-distance,
clockwise, counterclockwise or a location, about `:center`); a random draw from the model's
generator breaks ties, in Lisp's draw order. `+visual> cmd move-attention screen-pos =loc`
takes `:visual-attention-latency` (varied by `:randomize-time`), then the object at that
location enters the visual buffer and gets a finst (`:visual-num-finsts`,
`:visual-finst-span`); `cmd start-tracking` keeps both buffers on the attended feature as
it moves. Times are whole milliseconds, as ACT-R keeps them.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from runtime.engine.chunks import Chunk
from runtime.engine.lisp import is_number, is_tagged, lisp_princ, lisp_repr, list_items, make_list
from runtime.engine.module import BufferSpec, Module, ModuleError, Request, register_module
from runtime.engine.params import Parameter, non_negative, positive, t_or_nil
from runtime.engine.scheduler import MAX, MIN, Event, seconds_to_ms
from runtime.engine.slotmath import compare
from ruletables.vision_types import ISA, LOC_SLOTS, TYPES, type_defaults
from runtime.engine.visicon import (Feature, FeatureError, Visicon, angle_between, angle_from_view,
                                    build_feature, distance, matching, objs_extreme, same_values, size_of,
                                    string_features,
                                    xyz_of)

LOCATION, VISUAL = "VISUAL-LOCATION", "VISUAL"
EXTREMES = ("LOWEST", "HIGHEST")
NEAREST_AXES = {"CURRENT-X": 0, "CURRENT-Y": 1, "CURRENT-DISTANCE": 2}


def _unit(v: Any) -> bool:
    return is_number(v) and 0.0 <= v <= 1.0


def _t_nil_or_number(v: Any) -> bool:
    return t_or_nil(v) or is_number(v)


@dataclass
class LocationSpec:
    """What a visual-location request (or the stuffing default) asks for."""

    tests: tuple[tuple[str, str, Any], ...] = ()
    attended: tuple[str, Any] | None = None  # (op, T | NIL | NEW)
    nearest: Any = None
    center: Any = None


DEFAULT_SPEC = LocationSpec((("=", "SCREEN-X", "LOWEST"),), ("=", "NEW"))


def spec_from(items: list[tuple[str, str, Any]]) -> LocationSpec:
    """A spec from `(op, slot, value)` triples; `:attended`, `:nearest`, `:center` are its parameters."""
    tests, params = [], {}
    for op, slot, value in items:
        if slot.startswith(":"):
            if slot in params:
                raise ModuleError(f"{slot.lower()} specification only allowed once in a visual-location request")
            params[slot] = (op, value)
        else:
            tests.append((op, slot, value))
    nearest, center = params.get(":NEAREST"), params.get(":CENTER")
    return LocationSpec(tuple(tests), params.get(":ATTENDED"), nearest[1] if nearest else None,
                        center[1] if center else None)


@dataclass(eq=False)
class _Copy:
    """A location chunk a buffer holds, and what it was copied from (ACT-R's chunk extensions)."""

    feature: Feature
    slots: dict[str, Any]
    tstamp: int


@dataclass(eq=False)
class _Finst:
    feature: Feature
    tstamp: int


@dataclass
class _Marker:
    """Where attention is: the location chunk it was moved to, and that chunk's x, y, z."""

    chunk: str | None = None
    xyz: tuple[Any, Any, Any] | None = None


class Vision(Module):
    name = "VISION"
    buffers = (BufferSpec(LOCATION), BufferSpec(VISUAL))
    warned_on_selection = True
    slots = tuple(dict.fromkeys(s for t in TYPES.values() for s in t[2]))
    parameters = (
        Parameter(":SCENE-CHANGE-THRESHOLD", 0.25, _unit, "share of the visicon that must change for a scene change"),
        Parameter(":OPTIMIZE-VISUAL", True, lambda v: v is True, "text is words, not sub-letter features (T only)"),
        Parameter(":VISUAL-ATTENTION-LATENCY", 0.085, non_negative, "time for a shift of visual attention"),
        Parameter(":VISUAL-FINST-SPAN", 3.0, non_negative, "lifespan of a visual finst"),
        Parameter(":VISUAL-MOVEMENT-TOLERANCE", 0.5, non_negative, "degrees an object may move and stay the same"),
        Parameter(":VISUAL-NUM-FINSTS", 4, positive, "number of visual finsts"),
        Parameter(":VISUAL-ONSET-SPAN", 0.5, non_negative, "how long a new feature stays attended NEW"),
        Parameter(":AUTO-ATTEND", None, t_or_nil, "visual-location requests also move attention"),
        Parameter(":DELETE-VISICON-CHUNKS", True, t_or_nil, "purge the chunks of deleted features"),
        Parameter(":UNSTUFF-VISUAL-LOCATION", True, _t_nil_or_number,
                  "take an unused stuffed location out: after this many seconds, or :visual-onset-span (T)"),
        Parameter(":OVERSTUFF-VISUAL-LOCATION", None, t_or_nil, "a new location may replace one stuffed earlier"),
        Parameter(":TRACKING-CLEAR", True, t_or_nil, "a tracking failure clears the attended location"),
        Parameter(":FORCE-VISUAL-COMMANDS", None, t_or_nil, "visicon changes go through the dispatcher"),
        # :viewing-distance and :pixels-per-inch belong to the device module, as in ACT-R
    )

    def __init__(self) -> None:
        super().__init__()
        self._reset_state()

    def _reset_state(self) -> None:
        self.visicon = Visicon()
        self.loc_slots = LOC_SLOTS  # the x, y, z slots of locations (set-default-vis-loc-slots)
        # chunk-types devices define for their features (the mouse's cursor), with their defaults
        self.device_types: dict[str, tuple[tuple[str, Any], ...]] = {}
        self.proc = self.exec = self.prep = False  # the processor, execution and preparation states busy
        self.last_command: str | None = "NONE"
        self.finsts: list[_Finst] = []
        self.marker = _Marker()
        self.attended: Chunk | None = None  # the object chunk attention last landed on
        self.moving = False
        self.scale: Any = None
        self.loc_failure = False
        self.attend_failure = False
        self.scene_change: tuple[float, int] | None = None
        self.default_spec = DEFAULT_SPEC
        self.center: tuple[float, float] = (0, 0)
        self.word_chars: list[str] = []
        self.tracked: Feature | None = None  # the feature start-tracking follows
        self.tracked_loc: str | None = None  # the location chunk last put in the buffer for it
        self.updated: list[Feature] = []  # features the last proc-display modified
        self.locks = 0
        self.blocked = False
        self.visual_lock = False  # a production that requests to the visual buffer is on its way
        self.display_event: Event | None = None
        self.unstuff_event: Event | None = None
        # the feature each location and object chunk (and each buffer copy of one) stands for
        self._copies: dict[str, _Copy] = {}

    def reset(self) -> None:
        super().reset()
        self._reset_state()
        # as the module's reset does: requests to it add no implicit ?visual-location> state free
        self.model.params.set(":DO-NOT-QUERY", LOCATION)

    @property
    def busy(self) -> bool:
        return self.proc or self.exec or self.prep

    @busy.setter
    def busy(self, value: bool) -> None:
        self.proc = self.exec = self.prep = value

    # ------------------------------------------------------------------ the visicon commands

    def view_dist(self) -> int:
        return round(self.param(":VIEWING-DISTANCE") * self.param(":PIXELS-PER-INCH"))

    def define_type(self, name: str, parent: str, defaults: tuple[tuple[str, Any], ...] = ()) -> None:
        """A chunk-type a device defines for its features, as Lisp's mouse defines
        `(chunk-type (cursor (:include visual-object)) (cursor t))`; it lasts until the reset."""
        self.device_types[name] = (*self._defaults(parent), *defaults)

    def _is_type(self, name: str) -> bool:
        return name in TYPES or name in self.device_types or name in self.model.chunk_types

    def _defaults(self, name: str) -> list[tuple[str, Any]]:
        if name in self.model.chunk_types:
            return list(self.model.type_defaults(name).items())
        if name in self.device_types:
            return list(self.device_types[name])
        return list(type_defaults(name))

    def request_defaults(self, isa: str) -> dict[str, Any]:
        return dict(self._defaults(isa)) if self._is_type(isa) else {}

    def add_visicon_features(self, features: list[list[Any]]) -> list[str | None]:
        """ACT-R's add-visicon-features: one name per feature, None for one that could not be made."""
        names: list[str | None] = []
        for items in features:
            try:
                feature = build_feature(self.model.chunks, items, self.loc_slots, self.view_dist(), self._is_type,
                                        self._defaults)
            except FeatureError as exc:
                self.model.warn(f"Visicon feature {lisp_repr(_lisp_list(items))} {exc} and was not created.")
                names.append(None)
                continue
            self.visicon.pending.append((":add", feature))
            names.append(feature.name)
        self._schedule_display()
        return names

    def delete_visicon_features(self, names: list[str]) -> list[str | None]:
        out: list[str | None] = []
        for name in names:
            feature = self.visicon.named(name) if isinstance(name, str) else None
            if feature is None:
                self.model.warn(f"Feature {lisp_princ(name)} is not a valid feature name and cannot be removed.")
                out.append(None)
                continue
            self.visicon.pending.append((":delete", feature))
            out.append(name)
        self._schedule_display()
        return out

    def delete_all_visicon_features(self) -> None:
        self.visicon.pending.append((":delete-all", None))
        self._schedule_display()

    def modify_visicon_features(self, mods: list[list[Any]]) -> list[str | None]:
        out: list[str | None] = []
        for mod in mods:
            feature = self.visicon.named(mod[0]) if mod and isinstance(mod[0], str) else None
            slots = mod[1::2]
            bad = (feature is None or len(mod) % 2 == 0 or len(mod) < 2 or len(set(slots)) != len(slots)
                   or any(s in (ISA, "KIND") or (isinstance(s, str) and s.startswith(":")) for s in slots))
            if not bad and feature is not None:
                values = dict(zip(slots, mod[2::2]))
                for axis in feature.loc_slots[:2]:
                    if axis in values:
                        first = values[axis][1][0] if is_tagged(values[axis], "list") and values[axis][1] else values[axis]
                        bad = bad or not is_number(first)
            if bad or feature is None:
                self.model.warn(f"Provided update {lisp_repr(_lisp_list(mod))} does not contain a valid visual "
                                f"feature modification.")
                out.append(None)
                continue
            self.visicon.pending.append((":update", (feature, list(mod[1:]))))
            out.append(feature.name)
        self._schedule_display()
        return out

    def set_default_vis_loc_slots(self, x: str, y: str, z: str) -> None:
        """ACT-R's set-default-vis-loc-slots: the slots new features and plain location chunks keep
        their coordinates in."""
        if len({x, y, z}) < 3:
            self.model.warn(f"Duplicate slot names provided for set-default-vis-loc-slots: {x}, {y}, {z}")
            return
        self.loc_slots = (x, y, z)

    def set_visloc_default(self, items: list[tuple[str, str, Any]]) -> None:
        self.default_spec = spec_from(items)

    def add_word_characters(self, chars: list[str]) -> list[str]:
        """ACT-R's add-word-characters: marks that text items count as part of a word."""
        for c in chars:
            if len(c) == 1 and c not in self.word_chars:
                self.word_chars.insert(0, c)
        return list(self.word_chars)

    def string_features(self, text: str, start_x: int, y: float, width_of: Callable[[str], int], height: float,
                        line_height: float = 0, x_off: int = 0, y_off: int = 0,
                        x_of: Callable[[str, int], Any] | None = None) -> list[list[Any]]:
        """The features of a text item (build-string-feats), in the model's location slots."""
        return string_features(text, start_x, y, width_of, height, line_height, x_off, y_off, self.loc_slots,
                               self.word_chars, x_of)

    def set_visual_center_point(self, x: float, y: float) -> None:
        """ACT-R's set-visual-center-point: what :nearest clockwise turns about without a :center."""
        self.center = (x, y)

    def attend_visual_coordinates(self, x: float, y: float, distance: float | None = None) -> str:
        """ACT-R's attend-visual-coordinates: attention rests at a new location chunk there."""
        xs, ys, zs = self.loc_slots
        chunk = self.create_chunk("VISUAL-LOCATION", {xs: x, ys: y, zs: self.view_dist() if distance is None
                                                      else distance})
        self._set_marker(chunk.name)
        return chunk.name

    def remove_visual_finsts(self, set_new: bool = False, restuff: bool = False) -> None:
        """ACT-R's remove-visual-finsts: no feature is attended any more; with `set_new` every
        feature is NEW from now, else those within :visual-onset-span of their onset are."""
        self.finsts = []
        span = seconds_to_ms(self.param(":VISUAL-ONSET-SPAN"))
        for f in self.visicon:
            if set_new:
                f.tstamp, f.new = self.now_ms, True
            else:
                f.new = self.now_ms - f.tstamp <= span
        if restuff:
            self._stuff()

    def print_visicon(self) -> str:
        self._update_new()
        self._check_finsts()
        return self.visicon.printed(self.feat_attended)

    def commands(self) -> dict[str, Callable[..., Any]]:
        def names(found: list[str | None]) -> Any:
            return make_list(found) if found else None

        return {
            "add-visicon-features": lambda *args: names(self.add_visicon_features(
                [list(list_items(f, "add-visicon-features")) for f in args])),
            "modify-visicon-features": lambda *args: names(self.modify_visicon_features(
                [list(list_items(m, "modify-visicon-features")) for m in args])),
            "delete-visicon-features": lambda *args: names(self.delete_visicon_features(list(args))),
            "delete-all-visicon-features": self._delete_all,
            "print-visicon": self._print,
        }

    def _delete_all(self) -> bool:
        self.delete_all_visicon_features()
        return True

    def _print(self) -> None:
        for line in self.print_visicon().splitlines():
            self.output(line)

    # ------------------------------------------------------------------ proc-display

    def _schedule_display(self) -> None:
        if self.display_event is None:
            self.display_event = self.schedule_ms(0, self._proc_display, details="proc-display", priority=-100,
                                                  output="high", maintenance=True)

    def _proc_display(self) -> None:
        self.display_event = None
        if self.locks:
            self.blocked = True
            return
        self.blocked = False
        self._process_display()

    def _lock(self) -> None:
        self.locks += 1
        self.schedule_ms(0, self._unlock, priority=9, output=None, maintenance=True)

    def _unlock(self) -> None:
        self.locks = max(0, self.locks - 1)
        if not self.locks and self.blocked:
            self.blocked = False
            self._process_display()

    def _process_display(self) -> None:
        visicon = self.visicon
        old = len(visicon)
        added: list[Feature] = []
        deleted: list[Feature] = []
        transfer: list[Feature] = []
        updates: list[tuple[Feature, list[Any]]] = []
        self.updated = []
        for kind, item in visicon.pending:
            if kind == ":add":
                item.tstamp, item.new = self.now_ms, True
                added.insert(0, item)
            elif kind == ":delete":
                if item in visicon:
                    visicon.remove(item)
                    if self.feat_attended(item) is True:
                        transfer.insert(0, item)
                elif any(a is item for a in added):
                    added = [a for a in added if a is not item]
                else:
                    self.model.warn(f"Attempt to delete visicon feature {item.name} which is not in the visicon.")
                deleted.append(item)
            elif kind == ":delete-all":
                for f in visicon:
                    deleted.append(f)
                    if self.feat_attended(f) is True:
                        transfer.insert(0, f)
                visicon.clear()
                added, updates = [], []
            else:
                updates.append(item)
        visicon.pending = []
        changed: list[Feature] = []
        for feature, mods in updates:
            self._apply_update(feature, mods)
            if feature in visicon:
                if not any(u is feature for u in self.updated):
                    self.updated.insert(0, feature)
                if not any(c is feature for c in changed):
                    changed.append(feature)
                visicon.remove(feature)
                visicon.insert(feature)
        for feature in added:
            visicon.insert(feature)
        for gone in transfer:
            twin = next((f for f in visicon if same_values(f.entry, gone.entry)), None)
            finst = next((x for x in self.finsts if x.feature is gone), None)
            if twin is not None and finst is not None:
                twin.tstamp, twin.new = finst.tstamp, gone.new
                finst.feature = twin
        n = len(added)
        self.scene_change = (0 if old + n == 0 else (len(deleted) + n + len(changed)) / (old + n), self.now_ms)
        if self.tracked is not None:
            self._update_tracking(from_display=True)
        self._update_new()
        self._check_finsts()
        self._update_attended_loc()
        self._stuff()
        self.schedule_ms(0, None, details="visicon-update", output="medium")

    def _apply_update(self, feature: Feature, mods: list[Any]) -> None:
        """One modify-visicon-features change: a value `(loc obj)` changes the location and the
        object apart, a single value both; NIL takes the slot away."""
        original = dict(feature.obj_spec)
        obj = dict(original)
        for slot, value in zip(mods[::2], mods[1::2]):
            values = list(value[1]) if is_tagged(value, "list") else [] if value is None else [value]
            loc_value = values[0] if values else None
            obj_value = values[1] if len(values) == 2 else None
            if len(values) == 1 or loc_value is not None:
                feature.loc.slots[slot] = loc_value
            seen = obj_value if obj_value is not None else original.get(slot) if len(values) == 2 else None
            feature.entry.slots[slot] = seen if seen is not None else loc_value
            if slot in feature.loc_slots or (len(values) == 2 and obj_value is None):
                continue
            new = obj_value if len(values) == 2 else loc_value
            if new is None:
                obj.pop(slot, None)
            else:
                obj[slot] = new
        feature.obj_spec = list(obj.items())
        for chunk in (feature.loc, feature.entry):
            if not is_number(chunk.get(feature.loc_slots[2])):
                chunk.slots[feature.loc_slots[2]] = self.view_dist()
            chunk.slots["SIZE"] = size_of(chunk, feature.loc_slots[2])
            chunk.modified()

    # ------------------------------------------------------------------ finsts and NEW

    def _update_new(self) -> None:
        span = seconds_to_ms(self.param(":VISUAL-ONSET-SPAN"))
        for f in self.visicon:
            if f.new and self.now_ms - f.tstamp > span:
                f.new = False

    def _check_finsts(self) -> None:
        span = seconds_to_ms(self.param(":VISUAL-FINST-SPAN"))
        self.finsts = [x for x in self.finsts if x.feature in self.visicon and self.now_ms - x.tstamp <= span]

    def feat_attended(self, feature: Feature) -> Any:
        """T (a finst is on it), NEW or NIL (None)."""
        if any(x.feature is feature for x in self.finsts):
            return True
        if feature in self.visicon and feature.new:
            return "NEW"
        return None

    def _add_finst(self, feature: Feature) -> None:
        finst = next((x for x in self.finsts if x.feature is feature), None)
        if finst is not None:
            finst.tstamp = self.now_ms
        else:
            self.finsts.insert(0, _Finst(feature, self.now_ms))
        feature.new = False
        if len(self.finsts) > self.param(":VISUAL-NUM-FINSTS"):
            self.finsts.sort(key=lambda x: x.tstamp)
            self.finsts.pop(0)

    def _attended_ok(self, attended: tuple[str, Any], feature: Feature) -> bool:
        op, value = attended
        mark = self.feat_attended(feature)
        result = mark == "NEW" if value == "NEW" else mark in ("NEW", None) if value is None else mark is True
        return not result if op == "-" else result

    # ------------------------------------------------------------------ finding locations

    def _feature_of(self, name: Any) -> Feature | None:
        copy = self._copies.get(name) if isinstance(name, str) else None
        return copy.feature if copy is not None else None

    def _chunk_xyz(self, chunk: Chunk) -> tuple[Any, Any, Any]:
        feature = self._feature_of(chunk.name)
        return xyz_of(chunk, feature.loc_slots if feature else self.loc_slots)

    def find_locations(self, spec: LocationSpec) -> list[Feature]:
        """The features a spec picks, in the order Lisp's last filter leaves them."""
        current = self._feature_of(self.marker.chunk)
        tests = []
        for op, slot, value in spec.tests:
            if value == "CURRENT":
                if current is not None and current.entry.get(slot) is not None:
                    value = current.entry.get(slot)
                else:
                    self.model.warn(f"Current visual-location does not have a slot named {slot} so it is ignored in "
                                    f"the request." if current is not None else
                                    f"There is no currently attended location.  So, request specifying {slot} as "
                                    f"current is being ignored.")
                    continue
            tests.append((op, slot, value))
        plain = [t for t in tests if t[2] not in EXTREMES]
        extremes = [t for t in tests if t[2] in EXTREMES]
        features: list[Feature] = list(self.visicon)
        if spec.attended is not None:
            self._update_new()
            self._check_finsts()
            attended = spec.attended
            features = [f for f in features if self._attended_ok(attended, f)]
        found = matching(features, plain, compare)
        if found:
            for op, slot, extreme in extremes:
                numbers = [f.entry.get(slot) for f in found if is_number(f.entry.get(slot))]
                if not numbers:
                    self.model.warn(f"Cannot apply {lisp_princ((op, slot, extreme))} constraint because no chunks "
                                    f"which match the other features have a numerical value.")
                    continue
                target = min(numbers) if extreme == "LOWEST" else max(numbers)
                found = matching(found, [(op, slot, target)], compare)
        if spec.nearest is not None and found:
            found = self._nearest(spec, found)
        return found

    def _nearest(self, spec: LocationSpec, found: list[Feature]) -> list[Feature]:
        nearest = spec.nearest
        clof = self.marker.xyz
        if nearest in NEAREST_AXES:
            axis = NEAREST_AXES[nearest]
            if clof is None:
                self.model.warn(f"No location has yet been attended so current is assumed to be at 0,0,{self.view_dist()}.")
                here: Any = (0, 0, self.view_dist())[axis]
            else:
                here = clof[axis]
            return objs_extreme(found, lambda f: abs(here - f.xyz()[axis]), lowest=True)
        if nearest in ("CLOCKWISE", "COUNTERCLOCKWISE"):
            center = self._center(spec.center)
            if clof is None:
                self.model.warn("No location has yet been attended so current is assumed to be at 0,0.")
            point = clof[:2] if clof is not None else (0, 0)
            return objs_extreme(found, lambda f: angle_between(point, f.xyz()[:2], center),
                                lowest=nearest == "COUNTERCLOCKWISE")
        if nearest == "CURRENT":
            if clof is None:
                self.model.warn(f"No location has yet been attended so current is assumed to be at 0,0,{self.view_dist()}.")
            point3 = clof if clof is not None else (0, 0, self.view_dist())
            return objs_extreme(found, lambda f: distance(f.xyz(), point3), lowest=True)
        chunk = self.model.chunks.get(nearest) if isinstance(nearest, str) else None
        if chunk is not None and self._valid_location(chunk):
            x, y, z = self._chunk_xyz(chunk)
            point3 = (x, y, z if is_number(z) else self.view_dist())
            return objs_extreme(found, lambda f: distance(f.xyz(), point3), lowest=True)
        self.model.warn("Nearest test in a visual-location request must be current, current-x, current-y, clockwise, "
                        "counterclockwise, or a chunk with valid coordinates.")
        self.model.warn(f"Ignoring nearest request for {lisp_princ(nearest)}.")
        return found

    def _center(self, name: Any) -> tuple[Any, Any]:
        chunk = self.model.chunks.get(name) if isinstance(name, str) else None
        if chunk is None:
            return self.center
        if self._valid_location(chunk):
            return self._chunk_xyz(chunk)[:2]
        pos = self.model.chunks.get(chunk.get("SCREEN-POS")) if isinstance(chunk.get("SCREEN-POS"), str) else None
        if pos is not None and self._valid_location(pos):
            return self._chunk_xyz(pos)[:2]
        return self.center

    def _valid_location(self, chunk: Chunk) -> bool:
        x, y, _ = self._chunk_xyz(chunk)
        return x is not None and y is not None

    # ------------------------------------------------------------------ the visual-location buffer

    def _record(self, chunk: Chunk, feature: Feature) -> None:
        self._copies[chunk.name] = _Copy(feature, dict(chunk.slots), feature.tstamp)

    def _put(self, buffer: str, chunk: Chunk, feature: Feature, requested: bool, overwrite: bool) -> None:
        """The chunk into the buffer; the copy the buffer holds stands for the same feature."""
        buffers = self.model.buffers
        if overwrite:
            buffers.overwrite(buffer, chunk)
            held = buffers.chunk(buffer)
            assert held is not None
        else:
            held = buffers.set_chunk(buffer, chunk, requested)
        self._record(held, feature)

    def _schedule_put(self, buffer: str, chunk: Chunk, feature: Feature, requested: bool,
                      overwrite: bool = False) -> None:
        verb = "OVERWRITE-BUFFER-CHUNK" if overwrite else "SET-BUFFER-CHUNK"
        self._record(chunk, feature)
        self.schedule_ms(0, self._put, buffer, chunk, feature, requested, overwrite,
                         details=f"{verb} {buffer} {chunk.name}" + ("" if requested else " NIL"), priority=10)

    def _schedule_location(self, feature: Feature, requested: bool, overwrite: bool = False) -> None:
        self._schedule_put(LOCATION, feature.loc, feature, requested, overwrite)
        self._lock()

    def _unmodified(self, chunk: Chunk) -> _Copy | None:
        """What the chunk was copied from, if it has not been changed since (chunk-copied-from)."""
        copy = self._copies.get(chunk.name)
        return copy if copy is not None and chunk.slots == copy.slots else None

    def _find_location(self, spec: LocationSpec) -> None:
        found = self.find_locations(spec)
        if found:
            feature = self.rng.pick(objs_extreme(found, lambda f: f.tstamp, lowest=False))
            self.loc_failure = False
            self._schedule_location(feature, requested=True)
            if self.param(":AUTO-ATTEND"):
                self.schedule_ms(0, self._auto_attend, details=f"automatically attending {feature.name}",
                                 output="high")
            return
        buffer = self.model.buffers[LOCATION]
        if buffer.chunk is None:
            buffer.failure = True
        self.loc_failure = True
        self.schedule_ms(0, None, details="find-loc-failure")

    def _auto_attend(self) -> None:
        held = self.model.buffers.chunk(LOCATION)
        if held is None:
            self.model.warn("Auto-attend failed because visual-location buffer was empty.")
            return
        self.exec = self.proc = True
        self.schedule_ms(50, self._move_attention, held.name, None, details=f"Move-attention {held.name}",
                         output="medium")
        self.schedule_ms(50, self._free, priority=1, output=None)

    def _free(self) -> None:
        self.exec = self.proc = False

    def _stuff(self) -> None:
        held = self.model.buffers.chunk(LOCATION)
        buffer = self.model.buffers[LOCATION]
        if not (held is None or (self.param(":OVERSTUFF-VISUAL-LOCATION") and self._unmodified(held) is not None
                                 and not buffer.requested)):
            return
        if self.locks or self.tracked is not None:
            return
        found = self.find_locations(self.default_spec)
        if not found:
            return
        newest = sorted(objs_extreme(found, lambda f: f.tstamp, lowest=False), key=lambda f: f.name)
        feature = self.rng.pick(newest)
        if held is not None and same_values(held, feature.loc):
            return
        self._schedule_location(feature, requested=False, overwrite=held is not None)
        unstuff = self.param(":UNSTUFF-VISUAL-LOCATION")
        if unstuff is None:
            return
        delay = seconds_to_ms(self.param(":VISUAL-ONSET-SPAN") if unstuff is True else unstuff)
        if self.unstuff_event is not None:
            self.unstuff_event.cancel()
        self.unstuff_event = self.schedule_ms(delay, self._unstuff, feature, output=None, maintenance=True)

    def buffer_cleared(self, buffer: str, chunk: Chunk) -> None:
        copy = self._copies.get(chunk.name)
        twin = self.model.chunks.get(chunk.name)
        if copy is not None and twin is not None and twin is not chunk:
            # merged into an equal chunk of memory: as ACT-R merges the chunk extensions, the
            # twin stands for the newer chunk's feature (visicon-entry :second-if) with the greater
            # time stamp, so attending it again finds that feature without a random draw
            old = self._copies.get(twin.name)
            self._copies[twin.name] = _Copy(copy.feature, dict(twin.slots),
                                            max(copy.tstamp, old.tstamp) if old is not None else copy.tstamp)
        # ACT-R checks unstuffing as the event's precondition, so a cleared buffer's unstuffing
        # never happens (nor moves the clock)
        event = self.unstuff_event
        if buffer == LOCATION and event is not None and copy is not None and copy.feature is event.args[0]:
            event.cancel()
            self.unstuff_event = None

    def _unstuff(self, feature: Feature) -> None:
        self.unstuff_event = None
        held = self.model.buffers.chunk(LOCATION)
        copy = self._unmodified(held) if held is not None else None
        if copy is None or copy.feature is not feature or self.model.buffers[LOCATION].requested:
            return
        self.schedule_ms(0, self._erase, details=f"ERASE-BUFFER {LOCATION}", output="high")

    def _erase(self) -> None:
        buffer = self.model.buffers[LOCATION]
        buffer.chunk, buffer.requested, buffer.failure = None, False, False

    # ------------------------------------------------------------------ attention

    def _move_attention(self, location: str, scale: Any) -> None:
        if self.exec and self.tracked is None:
            self.model.warn(f"Attention shift requested at {lisp_princ(self.now)} while one was already in progress.")
            return
        self.moving = True
        if self.tracked is not None:
            self._stop_tracking()
        self.attended = None
        self._set_marker(location)
        self.scale = scale
        self.attend_failure = False
        delay = self.rng.randomize_ms(seconds_to_ms(self.param(":VISUAL-ATTENTION-LATENCY")),
                                      self.param(":RANDOMIZE-TIME"))
        self.schedule_ms(delay, self._encoding_complete, location, scale, True,
                         details=f"Encoding-complete {location} {lisp_princ(scale)}", output="medium")
        self.exec = self.proc = True

    def _set_marker(self, location: str | None) -> None:
        chunk = self.model.chunks.get(location) if location is not None else None
        self.marker = _Marker(location, self._chunk_xyz(chunk)) if chunk is not None else _Marker()

    def _encoding_complete(self, location: str, scale: Any, requested: bool) -> None:
        self.moving = False
        self.exec = self.proc = False
        obj = self._object_at(location)
        self._set_marker(location)
        self.attended = obj
        feature = self._feature_of(obj.name) if obj is not None else None
        if obj is not None and feature is not None:
            self._schedule_put(VISUAL, obj, feature, requested)
            self._add_finst(feature)
            return
        buffer = self.model.buffers[VISUAL]
        if buffer.chunk is None:
            buffer.failure = True
        self.attend_failure = True
        self.schedule_ms(0, None, details="No visual-object found", output="medium", maintenance=True)

    def _object_at(self, location: str) -> Chunk | None:
        loc = self.model.chunks.get(location)
        if loc is None:
            return None
        xyz = self._chunk_xyz(loc)
        near = self._within_move(xyz)
        if not near:
            return None
        best = self._best_feature(near, loc, xyz)
        slots = {slot: value for slot, value in best.obj_spec if slot != ISA}
        obj_type = next((value for slot, value in best.obj_spec if slot == ISA), None)
        obj = self.model.chunks.create(obj_type, slots)
        obj.slots["SCREEN-POS"] = loc.name
        self._record(obj, best)
        return obj

    def _within_move(self, xyz: tuple[Any, Any, Any]) -> list[Feature]:
        tolerance = self.param(":VISUAL-MOVEMENT-TOLERANCE")
        if not all(is_number(v) for v in xyz):
            return []
        near = [f for f in self.visicon
                if (f.xyz() == xyz if tolerance == 0 else tolerance >= angle_from_view(xyz, f.xyz()))]
        near.reverse()
        return near

    def _best_feature(self, near: list[Feature], loc: Chunk, xyz: tuple[Any, Any, Any]) -> Feature:
        copy = self._copies.get(loc.name)
        entry = copy.feature if copy is not None else None
        if entry is not None and any(f is entry for f in near) and self._unmodified(loc) is not None \
                and copy is not None and copy.tstamp == entry.tstamp:
            return entry
        source = entry.entry if entry is not None else loc
        positions = entry.loc_slots if entry is not None else self.loc_slots
        wanted = [(s, v) for s, v in source.slots.items() if v is not None and s not in positions]
        scored = objs_extreme(near, lambda f: sum(compare("=", f.entry.get(s), v) for s, v in wanted), lowest=False)
        return self.rng.pick(objs_extreme(scored, lambda f: distance(f.xyz(), xyz), lowest=True))

    def _update_attended_loc(self) -> None:
        if self.tracked is not None or self.moving or self.exec:
            return
        attended = self.attended
        feature = self._feature_of(attended.name) if attended is not None else None
        gone = attended is not None and (feature is None or feature not in self.visicon)
        appeared = self.marker.chunk is not None and attended is None and self.marker.xyz is not None \
            and bool(self._within_move(self.marker.xyz))
        changed = feature is not None and any(u is feature for u in self.updated)
        if not (gone or appeared or changed):
            return
        self.exec = True
        self.schedule_ms(0, None, output=None, priority=MAX)
        marker = self.marker.chunk
        assert marker is not None
        delay = self.rng.randomize_ms(seconds_to_ms(self.param(":VISUAL-ATTENTION-LATENCY")),
                                      self.param(":RANDOMIZE-TIME"))
        self.schedule_ms(delay, self._encoding_complete, marker, self.scale, False,
                         details=f"Encoding-complete {marker} {lisp_princ(self.scale)}", output="medium")

    # ------------------------------------------------------------------ tracking

    def _start_tracking(self) -> None:
        current = self.attended
        feature = self._feature_of(current.name) if current is not None else None
        if current is None:
            self.model.warn("Request to track object but nothing is currently being attended.")
        elif feature is None:
            self.model.warn("Last attended object does not have a visicon entry and cannot be tracked.")
        elif feature not in self.visicon:
            self.model.warn("Last attended object no longer in the visicon and cannot be tracked.")
        else:
            self.exec = True
            self.tracked, self.tracked_loc = feature, None
            self._update_tracking(from_display=False)

    def _stop_tracking(self) -> None:
        self.tracked = self.tracked_loc = None
        self.exec = False

    def _tracking_failed(self) -> None:
        self.schedule_ms(0, self.model.buffers.clear, VISUAL, details=f"CLEAR-BUFFER {VISUAL}", output="high",
                         priority=13)
        self.exec = self.proc = False
        self.attended = None
        self.attend_failure = True
        self.tracked = None
        if self.param(":TRACKING-CLEAR"):
            self.marker = _Marker()
        buffer = self.model.buffers[VISUAL]
        if buffer.chunk is None:
            buffer.failure = True

    def _update_tracking(self, from_display: bool) -> None:
        """The tracked feature moved or changed: both buffers follow it, as far as they hold its chunks."""
        tracked = self.tracked
        if tracked is None or tracked not in self.visicon:
            self._tracking_failed()
            return
        buffers = self.model.buffers
        loc_chunk, obj_chunk = buffers.chunk(LOCATION), buffers.chunk(VISUAL)
        obj_is_tracked = obj_chunk is not None and self._feature_of(obj_chunk.name) is tracked
        old_loc = self.tracked_loc
        if old_loc is None and loc_chunk is not None and self._feature_of(loc_chunk.name) is tracked:
            old_loc = loc_chunk.name
        new_obj = self._object_of(tracked)
        self._add_finst(tracked)
        loc_is_old = loc_chunk is not None and loc_chunk.name == old_loc
        if loc_chunk is None:
            self._track_put(LOCATION, tracked.loc, tracked, 15, from_display)
            if obj_chunk is None:
                self._track_put(VISUAL, new_obj, tracked, 14)
            elif obj_is_tracked:
                self._track_mod(VISUAL, new_obj, obj_chunk, 14)
            self._track_update_loc(obj_chunk is None or obj_is_tracked)
        elif loc_is_old:
            self._track_mod(LOCATION, tracked.loc, loc_chunk, 15)
            if obj_chunk is None:
                self._track_put(VISUAL, new_obj, tracked, 14)
            elif obj_is_tracked:
                self._track_mod(VISUAL, new_obj, obj_chunk, 14)
            if obj_chunk is None or obj_is_tracked:
                self._track_update_loc(True)
        elif obj_chunk is None or obj_is_tracked:
            if new_obj.get("SCREEN-POS") is None:
                new_obj.slots["SCREEN-POS"] = tracked.loc.name
            if obj_chunk is None:
                self._track_put(VISUAL, new_obj, tracked, 14)
            else:
                self._track_mod(VISUAL, new_obj, obj_chunk, 14)
        self.marker = _Marker(tracked.entry.name, tracked.xyz())

    def _object_of(self, feature: Feature) -> Chunk:
        slots = {slot: value for slot, value in feature.obj_spec if slot != ISA}
        obj = self.model.chunks.create(next((v for s, v in feature.obj_spec if s == ISA), None), slots)
        self._record(obj, feature)
        return obj

    def _track_put(self, buffer: str, chunk: Chunk, feature: Feature, priority: int, lock: bool = False) -> None:
        self._record(chunk, feature)
        self.schedule_ms(0, self._put, buffer, chunk, feature, False, False,
                         details=f"SET-BUFFER-CHUNK {buffer} {chunk.name} NIL", priority=priority, output="high")
        if lock:
            self.locks += 1
            self.schedule_ms(0, self._unlock, priority=14, output=None, maintenance=True)

    def _track_mod(self, buffer: str, source: Chunk, held: Chunk, priority: int) -> None:
        """Make the buffer's chunk hold what `source` holds (chunk-difference-to-chunk-spec)."""
        slots = [*source.slots.items(), *((s, None) for s in held.slots if s not in source.slots)]
        self.schedule_ms(0, self.model.buffers.modify, buffer, tuple(slots), details=f"MOD-BUFFER-CHUNK {buffer}",
                         priority=priority, output="high")

    def _track_update_loc(self, modify: bool) -> None:
        self.schedule_ms(0, self._tracked_loc_chunk, modify, priority=13, output=None)

    def _tracked_loc_chunk(self, modify: bool) -> None:
        held = self.model.buffers.chunk(LOCATION)
        self.tracked_loc = held.name if held is not None else None
        self.marker = _Marker(self.tracked_loc, self.marker.xyz)
        if modify and self.model.buffers.chunk(VISUAL) is not None:
            self.model.buffers.modify(VISUAL, (("SCREEN-POS", self.tracked_loc),))

    # ------------------------------------------------------------------ requests

    def request(self, request: Request) -> None:
        if request.buffer == LOCATION:
            self._location_request(request)
        else:
            self._visual_request(request)

    def _location_request(self, request: Request) -> None:
        items = list(request.tests) + [("=", k, v) for k, v in request.params.items()]
        if self._slot(request, "SET-VISLOC-DEFAULT") is not None:
            rest = [t for t in items if t[1] != "SET-VISLOC-DEFAULT"]
            self.schedule_ms(0, self._set_default_request, spec_from(rest), details="Set-visloc-default",
                             output="medium", priority=9)
            self.last_command = "SET-VISLOC-DEFAULT"
            return
        self.schedule_ms(0, self._find_location, spec_from(items), details="Find-location", output="medium")
        self.last_command = "FIND-LOCATION"

    def _set_default_request(self, spec: LocationSpec) -> None:
        self.default_spec = spec
        self._update_new()
        self._check_finsts()
        self._stuff()

    def request_selected(self, buffer: str) -> None:
        # the display waits from the selection of a production with a +visual> request to its
        # request, so that what the production saw is what attention finds
        if buffer == VISUAL and not self.visual_lock:
            self.locks += 1
            self.visual_lock = True

    @staticmethod
    def _slot(request: Request, slot: str) -> Any:
        """A request's slot, or the default its chunk-type gives it (`isa move-attention` sets cmd)."""
        value = request.get(slot)
        if value is None and request.isa in TYPES:
            value = dict(type_defaults(request.isa)).get(slot)
        return value

    def _visual_request(self, request: Request) -> None:
        if self.visual_lock:
            self.visual_lock = False
            self.schedule_ms(0, self._unlock, priority=MIN, output=None, maintenance=True)
        cmd = self._slot(request, "CMD")
        if request.isa == "CLEAR" or cmd == "CLEAR" or request.get("CLEAR") not in (None,):
            self.schedule_ms(0, self._clear, details="CLEAR")
            self.last_command = "CLEAR"
            return
        if cmd is None:
            self.model.warn("Invalid request sent to the visual buffer")
            return
        self.last_command = cmd
        if cmd == "MOVE-ATTENTION":
            where = request.get("SCREEN-POS")
            chunk = self.model.chunks.get(where) if isinstance(where, str) else None
            if chunk is None or not self._valid_location(chunk):
                self.model.warn(f"screen-pos value {lisp_princ(where)} in a move-attention request was not a valid chunk")
                return
            scale = request.get("SCALE")
            self.schedule_ms(0, self._move_attention, where, scale,
                             details=f"Move-attention {where} {lisp_princ(scale)}", output="high")
        elif cmd == "CLEAR-ALL-FINSTS":
            self.schedule_ms(0, self.finsts.clear, details="CLEAR-ALL-FINSTS")
        elif cmd == "CLEAR-SCENE-CHANGE":
            self.schedule_ms(0, self._clear_scene_change, details="CLEAR-SCENE-CHANGE")
        elif cmd == "ASSIGN-FINST":
            target = request.get("OBJECT") or request.get("LOCATION")
            if target is None:
                self.model.warn("An object or location is required for an assign-finst request")
                return
            what = "OBJECT" if request.get("OBJECT") else "LOCATION"
            self.schedule_ms(0, self._assign_finst, target, details=f"assign-finst {what} {target}", output="medium")
        elif cmd == "START-TRACKING":
            self.schedule_ms(0, self._start_tracking, details="START-TRACKING", output="medium")
        else:
            self.model.warn(f"Invalid command {lisp_princ(cmd)} sent to the visual buffer")

    def _clear_scene_change(self) -> None:
        self.scene_change = None

    def _assign_finst(self, name: str) -> None:
        feature = self._feature_of(name)
        if feature is None:
            self.model.warn(f"{name} does not name an object or feature in the current visicon. No finst created.")
            return
        self._add_finst(feature)

    def _clear(self) -> None:
        self.prep = True
        self.schedule_ms(50, self._cleared, details="CHANGE-STATE LAST NONE PREP FREE PROC FREE",
                         output="high")
        self.attended = None
        self.marker = _Marker()
        self.loc_failure = self.attend_failure = False
        self.scene_change = None
        self._stop_tracking()

    def _cleared(self) -> None:
        self.last_command = "NONE"
        self.prep = self.proc = False

    # ------------------------------------------------------------------ queries

    def query(self, buffer: str, query: str, value: Any) -> bool:
        if buffer == LOCATION:
            return self._query_location(query, value)
        if query == "STATE" and value == "ERROR":
            return self.attend_failure
        if query in ("STATE", "MODALITY"):
            return self._state(self.busy, buffer, query, value)
        if query == "EXECUTION":
            return self._state(self.exec, buffer, query, value)
        if query == "PREPARATION":
            return self._state(self.prep, buffer, query, value)
        if query == "PROCESSOR":
            return self._state(self.proc, buffer, query, value)
        if query == "LAST-COMMAND":
            return self.last_command == value
        if query == "ERROR":
            return self.attend_failure == (value is True)
        if query == "SCENE-CHANGE":
            change = self.scene_change
            detected = (change is not None and change[0] >= self.param(":SCENE-CHANGE-THRESHOLD")
                        and self.now_ms <= change[1] + seconds_to_ms(self.param(":VISUAL-ONSET-SPAN")))
            return detected == (value is not None)
        if query == "SCENE-CHANGE-VALUE":
            return is_number(value) and self.scene_change is not None and self.scene_change[0] >= value
        raise ModuleError(f"?visual> {query.lower()} {lisp_princ(value)}: not a query of the visual buffer")

    def _state(self, busy: bool, buffer: str, query: str, value: Any) -> bool:
        if value in ("FREE", "BUSY"):
            return busy == (value == "BUSY")
        self.model.warn(f"Invalid query made of the {buffer} buffer with slot {query} and value {lisp_princ(value)}")
        return False

    def _query_location(self, query: str, value: Any) -> bool:
        if query == "STATE":
            if value in ("FREE", "BUSY"):
                return value == "FREE"  # visual-location requests complete at once
            if value == "ERROR":
                return self.loc_failure
        elif query == "ERROR":
            return self.loc_failure == (value is True)
        elif query == "ATTENDED":
            held = self.model.buffers.chunk(LOCATION)
            feature = self._feature_of(held.name) if held is not None else None
            if feature is None:
                return False
            self._update_new()
            self._check_finsts()
            return self._attended_ok(("=", value), feature)
        raise ModuleError(f"?visual-location> {query.lower()} {lisp_princ(value)}: not a query of the "
                          f"visual-location buffer")


def _lisp_list(items: list[Any]) -> Any:
    return ("list", tuple(items))


register_module(Vision)
