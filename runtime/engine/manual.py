"""ACT-R 7.27's manual module: two virtual hands, the `manual` buffer, and the movements they
make on the installed devices (the keyboard, the mouse).

Requests (`+manual> cmd ...`): press-key, punch, peck, peck-recoil, point-hand-at-key,
hand-to-home, hand-to-keypad, hand-to-mouse, move-cursor, click-mouse, prepare, execute, clear.
Each becomes a movement (runtime.engine.movements) of the motor state machine
(runtime.engine.pm) with ACT-R's features and times:
Fitts's law for aimed movements (`:peck-fitts-coeff`, `:cursor-fitts-coeff`,
`:min-fitts-time`), the key closure time for a punch, `:randomize-time` on each.

Lisp ACT-R names this module `motor` and prints its events under MOTOR; this project's robot
body already has a module named MOTOR (buffer `motor`). The two are different modules: this
one is registered as MANUAL and prints under MOTOR, as Lisp does, so both traces stay ACT-R's.
The hands' devices are reached only through the device interface (runtime.engine.devices);
move-cursor takes the target's screen-x / screen-y / distance slots of the chunk it names, so
this module needs no vision.
"""
from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import replace
from typing import TYPE_CHECKING, Any, ClassVar

from runtime.engine.actr_random import single
from runtime.engine.chunks import Chunk
from runtime.engine.devices import DeviceList, Devices, Interface, device_list, lisp_value, plain
from runtime.engine.keyboard import FINGERS, KEYBOARD, PLACES, KeyboardDevice, Point, standard_offsets
from runtime.engine.lisp import is_tagged, lisp_princ
from runtime.engine.module import BufferSpec, ModuleError, Request, register_module
from runtime.engine.mouse import MouseDevice
from runtime.engine.movements import (MOUSE, CursorPly, Hand, HandPly, HandPos, Hfrt, Peck, PeckRecoil, Punch,
                                      home_position, polar_move, polar_move_xy, to_polar)
from runtime.engine.params import Parameter, non_negative, t_or_nil
from runtime.engine.pm import Movement, PmModule

if TYPE_CHECKING:
    from runtime.engine.model import Model


# The features of each request that names a movement style: the request's slots, in order.
STYLES: dict[str, tuple[type[Hfrt] | type[Punch], tuple[str, ...]]] = {
    "PUNCH": (Punch, ("HAND", "FINGER")),
    "PECK": (Peck, ("HAND", "FINGER", "R", "THETA")),
    "PECK-RECOIL": (PeckRecoil, ("HAND", "FINGER", "R", "THETA")),
}
# Requests whose features are all optional (printed only when given), and those with none.
PARTIAL = {"MOVE-CURSOR": ("LOC", "OBJECT", "HAND"), "POINT-HAND-AT-KEY": ("HAND", "TO-KEY", "OFFSETS"),
           "HAND-TO-HOME": ("HAND",)}
SIMPLE = ("HAND-TO-MOUSE", "HAND-TO-KEYPAD", "CLICK-MOUSE", "EXECUTE")
COMMANDS = (*STYLES, "PRESS-KEY", *PARTIAL, *SIMPLE, "PREPARE", "CLEAR")
REQUEST_SLOTS = ("CMD", "KEY", "HAND", "FINGER", "R", "THETA", "LOC", "OBJECT", "TO-KEY", "OFFSETS", "STYLE")


class Manual(PmModule):
    name = "MANUAL"
    lisp_name = "MOTOR"
    buffers = (BufferSpec("MANUAL"),)
    slots = REQUEST_SLOTS[1:] + ("SCREEN-X", "SCREEN-Y", "DISTANCE", "WIDTH", "HEIGHT")
    feature_prep_param = ":MOTOR-FEATURE-PREP-TIME"
    initiation_param = ":MOTOR-INITIATION-TIME"
    burst_param = ":MOTOR-BURST-TIME"
    parameters = (
        Parameter(":MOTOR-FEATURE-PREP-TIME", 0.05, non_negative, "time to prepare a movement feature"),
        Parameter(":MOTOR-INITIATION-TIME", 0.05, non_negative, "time to initiate a motor movement"),
        Parameter(":MOTOR-BURST-TIME", 0.05, non_negative, "minimum time of any movement"),
        Parameter(":PECK-FITTS-COEFF", 0.075, non_negative, "b of Fitts's law for pecks"),
        Parameter(":MIN-FITTS-TIME", 0.1, non_negative, "minimum time of an aimed movement"),
        Parameter(":CURSOR-NOISE", None, t_or_nil, "noise in where a cursor ends"),
        Parameter(":INCREMENTAL-MOUSE-MOVES", None, lambda v: t_or_nil(v) or non_negative(v),
                  "cursor moves output in steps (T: every 50 ms, or every that many seconds)"),
    )
    _requests: ClassVar[dict[str, str]] = {
        "PRESS-KEY": "press_key", "POINT-HAND-AT-KEY": "point_hand_at_key", "HAND-TO-HOME": "hand_to_home",
        "HAND-TO-KEYPAD": "hand_to_keypad", "HAND-TO-MOUSE": "hand_to_mouse", "MOVE-CURSOR": "move_cursor",
        "CLICK-MOUSE": "click_mouse", "EXECUTE": "execute_prepared",
    }

    def __init__(self) -> None:
        super().__init__()
        self.hands = {"LEFT": Hand("LEFT", home_position("LEFT")), "RIGHT": Hand("RIGHT", home_position("RIGHT"))}

    def attach(self, model: Model) -> None:
        super().attach(model)
        self.schedule_ms = model.scheduler.for_module(self.lisp_name)

    @property
    def devices(self) -> Devices:
        devices = self.model.find(Devices)
        if devices is None:
            raise ModuleError("the manual module needs the device module (runtime.engine.devices)")
        return devices

    def define_devices(self) -> None:
        """The motor interface and the keyboard and mouse devices (once, when the model starts)."""
        if self.model.find(Devices) is not None and self.devices.interfaces.get("motor") is None:
            self.devices.define_interface(Interface("motor", notification=self._interface_notified))
            self.keyboard = KeyboardDevice(self.devices)
            MouseDevice(self.devices)

    def reset(self) -> None:
        super().reset()
        self.define_devices()
        self.hands = {"LEFT": Hand("LEFT", home_position("LEFT")), "RIGHT": Hand("RIGHT", home_position("RIGHT"))}

    def hand(self, name: str) -> Hand:
        return self.hands[name]

    # ------------------------------------------------------------------ the motor interface

    def _interface_notified(self, features: Any) -> Any:
        """What devices ask of the hands (Lisp's motor-interface notifications)."""
        action, hand_name, *rest = features
        hand = self.hands.get(str(hand_name).upper())
        if hand is None:
            self.model.warn(f"Invalid hand {hand_name} provided when notifying motor interface for {action}.")
            return None
        if action == "get-hand-device":
            return hand.device
        if action == "set-hand-device":
            self.set_hand_device(hand.name, rest[0])
        elif action == "set-hand-position":
            hand.pos = HandPos((rest[0], rest[1]), standard_offsets(hand.name))
        elif action == "set-finger-offset":
            hand.pos = replace(hand.pos, fingers={**hand.pos.fingers, **rest[0]})
        return None

    def set_hand_device(self, hand_name: str, device: DeviceList | None) -> None:
        hand = self.hands[hand_name]
        if hand.device is not None:
            self.devices.hand_changed(hand.device, hand_name, placed=False)
        hand.device = device
        if device is not None:
            self.devices.hand_changed(device, hand_name, placed=True)

    def place_hand(self, hand_name: str, pos: HandPos) -> None:
        self.hands[hand_name].pos = pos

    def update_prepared(self) -> None:
        last = self.last_prep
        if last is not None and "HAND" in last.feature_slots:
            self.hands[last.feature("HAND")].next = last.updated_pos

    def moved_finger(self, hand_name: str, finger: str, r: float, theta: float) -> HandPos:
        pos = self.hands[hand_name].position(current=False)
        if r == 0:
            return pos
        return replace(pos, fingers={**pos.fingers, finger: polar_move_xy(pos.fingers[finger], r, theta)})

    # ------------------------------------------------------------------ geometry and Fitts

    def fitts(self, coefficient: float, distance: float, width: float = 1.0) -> float:
        if width <= 0:
            default = self.param(":DEFAULT-TARGET-WIDTH")
            self.model.warn(f"Fitts time computation received a negative or zero width.  Using the "
                            f"default-target-width setting {lisp_princ(default)}.")
            width = default
        return max(single(self.param(":MIN-FITTS-TIME")), single(coefficient * math.log2(distance / width + 0.5)))

    def angle_to_pixels(self, angle: float) -> int:
        return round(2 * self.devices.viewing_distance_pixels() * math.tan(math.radians(angle / 2)))

    # ------------------------------------------------------------------ devices

    def notify_at(self, delay_s: float, hand: str, style: str, loc: tuple[float, ...], movement: Movement) -> None:
        self.schedule_s(delay_s, self.notify, self.hands[hand].device, hand, style, loc, movement, output=None)

    def notify(self, device: DeviceList | None, hand: str, style: str, loc: tuple[float, ...],
               movement: Movement) -> None:
        """A movement's stroke reaches the hand's device (or, on none, is only traced)."""
        if device is None:
            self.schedule_ms(0, None, details=f"MOTOR-ACTION-PERFORMED {movement.label}", output="medium")
            return
        features = (("MODEL", self.model.name), ("STYLE", style), ("HAND", hand), ("LOC", loc))
        self.devices.notify(device, features)

    def _on_keyboard(self, what: str) -> DeviceList | None:
        keyboard = self.devices.for_interface("motor", "keyboard")
        if keyboard is None:
            self.model.warn(f"No keyboard device installed for motor module.  {what} action ignored.")
        return keyboard

    # ------------------------------------------------------------------ requests

    def request_defaults(self, isa: str) -> dict[str, Any]:
        # `isa press-key`: the chunk-type's default cmd, as ACT-R 7 defines each command's type
        return {"CMD": isa} if isa in COMMANDS else super().request_defaults(isa)

    def request(self, request: Request) -> None:
        cmd = request.get("CMD")
        if cmd is None and request.isa is not None:
            cmd = self.request_defaults(request.isa).get("CMD")
        slots = request.slots()
        clear = set(slots) == {"CLEAR"} and slots["CLEAR"] is not None
        self._request(request, "CLEAR" if clear else cmd, slots)
        # whatever came of it, the request's command is the last command (as Lisp's :after method has it)
        last = "CLEAR" if clear else cmd
        if last is not None and last != self.last_command:
            self.change(last=last)

    def _request(self, request: Request, cmd: Any, slots: dict[str, Any]) -> None:
        if cmd == "CLEAR":
            self.schedule_ms(0, self.clear, details="CLEAR", output="medium")
        elif cmd is None:
            self.model.warn("Invalid command to motor module does not specify the cmd slot.")
        elif cmd == "PREPARE":
            self._prepare_request(request)
        elif cmd in STYLES or cmd == "PRESS-KEY":
            names = STYLES[cmd][1] if cmd in STYLES else ("KEY",)
            missing = next((n for n in names if request.get(n) is None), None)
            if missing is not None:
                self.model.warn(f"{cmd} command to :{self.lisp_name} module requires a value for the {missing} slot.")
                self.model.warn(f"{cmd} request aborted because feature {missing} is missing or specified "
                                f"multiple times")
            else:
                self._event(cmd, {n: request.get(n) for n in names}, names)
        elif cmd in PARTIAL:
            values = {n: request.get(n) for n in PARTIAL[cmd] if n in slots}
            self._event(cmd, values, tuple(values))
        elif cmd in SIMPLE:
            self.schedule_ms(0, getattr(self, self._requests[cmd]), {}, details=cmd,
                             output="medium" if cmd == "EXECUTE" else "low")
        else:
            self.model.warn(f"Invalid command {lisp_princ(cmd)} sent to the manual buffer")

    def _event(self, cmd: str, values: dict[str, Any], names: tuple[str, ...]) -> None:
        details = f"{cmd} " + " ".join(f"{n} {lisp_princ(values[n])}" for n in names)
        if cmd in STYLES:
            self.schedule_ms(0, self._style, cmd, values, details=details)
        else:
            self.schedule_ms(0, getattr(self, self._requests[cmd]), values, details=details)

    def _prepare_request(self, request: Request) -> None:
        style = request.get("STYLE")
        features = {n: request.get(n) for n in ("HAND", "FINGER", "R", "THETA") if request.get(n) is not None}
        if style not in STYLES:
            self.model.warn(f"Invalid style {lisp_princ(style)} in a prepare request to the motor module.")
            return
        details = " ".join(["PREPARE", str(style), *(f"{n} {lisp_princ(v)}" for n, v in features.items())])
        self.schedule_ms(0, self._prepare_only, style, features, details=details)

    def _prepare_only(self, style: str, features: dict[str, Any]) -> None:
        if self._valid(style, features):
            self.prepare_movement(STYLES[style][0](requested_s=self.now, features=_numbers(features),
                                                   exec_immediately=False))

    def _style(self, style: str, features: dict[str, Any]) -> None:
        if not self.jammed() and self._valid(style, features):
            self.prepare_movement(STYLES[style][0](requested_s=self.now, features=_numbers(features)))

    def _valid(self, style: str, features: dict[str, Any]) -> bool:
        """A movement's hand and finger name a hand and one of its fingers (Lisp ACT-R stops with
        an error where this warns)."""
        hand, finger = features.get("HAND"), features.get("FINGER")
        if hand not in self.hands or finger not in FINGERS:
            self.model.warn(f"Invalid hand {lisp_princ(hand)} or finger {lisp_princ(finger)} in a {style} movement.")
            return False
        r, theta = features.get("R", 0), features.get("THETA", 0)
        if not (_is_number(r) and _is_number(theta)):
            self.model.warn(f"Invalid r {lisp_princ(r)} or theta {lisp_princ(theta)} in a {style} movement.")
            return False
        return True

    # ---- the keyboard

    def press_key(self, values: dict[str, Any]) -> None:
        if self._on_keyboard("Press-key") is None:
            return
        key = _key_name(values["KEY"])
        stroke = KEYBOARD.stroke(key)
        if stroke is None:
            self.model.warn(f'No press-key mapping available for key "{key}".')
            return
        hand = self.hands[stroke.hand]
        device = hand.device_for(current=False)
        if device is None or device[1].casefold() != "keyboard":
            self.model.warn(f"The {stroke.hand} hand in a press-key action is not on the keyboard.  "
                            f"Press-key action ignored.")
            return
        place = PLACES[stroke.place]
        pos = hand.position(current=False)
        if pos.loc != place.hand or any(pos.fingers.get(f) != off for f, off in place.fingers.items()):
            self.model.warn("Hand not at correct starting position for press-key action.")
        features: dict[str, Any] = {"HAND": stroke.hand, "FINGER": stroke.finger}
        if stroke.style != "PUNCH":
            features.update(R=stroke.r, THETA=stroke.theta)
        self._style(stroke.style, features)

    def _point_hand(self, hand: str, target: Point, width: float, offsets: dict[str, Point] | None,
                    device: DeviceList | None, already: str) -> None:
        """Move a hand to `target` on `device` unless it is (or will be) there already."""
        pos = self.hands[hand].position(current=False)
        r, theta = to_polar(pos.loc, target)
        there = r == 0 and self.hands[hand].device_for(current=False) == device and \
            all(pos.fingers.get(f) == off for f, off in (offsets or standard_offsets(hand)).items())
        if there:
            self.model.warn(already)
            return
        if self.jammed():
            return
        self.prepare_movement(HandPly(requested_s=self.now, features={"HAND": hand, "FINGER": "DUMMY", "R": r,
                                                                      "THETA": theta},
                                      width=width, coefficient=single(self.param(":CURSOR-FITTS-COEFF")),
                                      offsets=offsets, device=device))

    def point_hand_at_key(self, values: dict[str, Any]) -> None:
        keyboard = self._on_keyboard("Point-hand-at-key")
        if keyboard is None:
            return
        key = _key_name(values.get("TO-KEY"))
        target = KEYBOARD.position(key)
        if target is None:
            self.model.warn(f'No key mapping available for key "{key}". Point-hand-at-key action ignored.')
            return
        hand = values.get("HAND") or "RIGHT"
        if hand not in self.hands:
            self.model.warn(f"Invalid hand {lisp_princ(hand)} in point-hand-at-key.")
            return
        offsets = standard_offsets(hand) if values.get("OFFSETS") == "STANDARD" else None
        self._point_hand(hand, target, single(self.param(":DEFAULT-TARGET-WIDTH")), offsets, keyboard,
                         "POINT-HAND-AT-KEY requested but hand already is (or will be) at the requested key position.")

    def hand_to_home(self, values: dict[str, Any]) -> None:
        keyboard = self.devices.for_interface("motor", "keyboard")
        if keyboard is None:
            self.model.warn("Keyboard device is not installed. Cannot move hand to home position.")
            return
        hand = values.get("HAND") or "RIGHT"
        if hand not in self.hands:
            self.model.warn(f"Invalid hand {lisp_princ(hand)} in hand-to-home.")
            return
        place = PLACES[f"{hand}-HOME"]
        self._point_hand(hand, place.hand, 4.0, dict(place.fingers), keyboard,
                         "HAND-TO-HOME requested but hand already is (or will be) at the home position.")

    def hand_to_keypad(self, values: dict[str, Any]) -> None:
        keyboard = self.devices.for_interface("motor", "keyboard")
        if keyboard is None:
            self.model.warn("Keyboard device is not installed. Cannot move right hand to keypad position.")
            return
        place = PLACES["KEYPAD"]
        self._point_hand("RIGHT", place.hand, 4.0, dict(place.fingers), keyboard,
                         "HAND-TO-KEYPAD requested but hand already is (or will be) at the keypad position.")

    def execute_prepared(self, values: dict[str, Any]) -> None:
        self.execute()

    # ---- the mouse

    def _mouse(self) -> DeviceList | None:
        return self.devices.find(MOUSE)

    def hand_to_mouse(self, values: dict[str, Any]) -> None:
        mouse = self._mouse()
        if mouse is None:
            self.model.warn("HAND-TO-mouse requested but no mouse device available.")
            return
        position = tuple(self.devices.notify(mouse, ["DEVICE-LOCATION"]))
        hand = self.hands["RIGHT"]
        already = "HAND-TO-MOUSE requested but hand already is (or will be) at the mouse device."
        if hand.position(current=False).loc == position and hand.device_for(current=False) == mouse:
            self.model.warn(already)  # wherever its fingers are, unlike the keyboard's positions
            return
        self._point_hand("RIGHT", position, 4.0, standard_offsets("RIGHT"), mouse, already)

    def click_mouse(self, values: dict[str, Any]) -> None:
        mouse = self._mouse()
        if mouse is None:
            self.model.warn("CLICK-MOUSE requested but no mouse device available.")
        elif self.hands["RIGHT"].device_for(current=False) != mouse:
            self.model.warn("CLICK-MOUSE requested when hand not at mouse!")
        else:
            self._style("PUNCH", {"HAND": "RIGHT", "FINGER": "INDEX"})

    def move_cursor(self, values: dict[str, Any]) -> None:
        hand_name = str(values.get("HAND") or "RIGHT").upper()
        hand = self.hands.get(hand_name)
        if hand is None:
            self.model.warn(f"Hand value for move-cursor action must be left or right but given {hand_name}.")
            return
        cursor = hand.device_for(current=False)
        if cursor is None or cursor[1].casefold() != "cursor":
            self.model.warn("Hand is not on a cursor device in request to move-cursor.")
            return
        if self.jammed():
            return
        named = values.get("OBJECT") or values.get("LOC")
        chunk = self.model.chunks.get(named) if isinstance(named, str) else None
        target = _screen_position(self, chunk) if chunk is not None else None
        if chunk is None or target is None:
            self.model.warn(f"No valid location could be generated from {lisp_princ(values.get('OBJECT'))} or "
                            f"{lisp_princ(values.get('LOC'))} when trying to move a cursor.")
            return
        start = hand.position(current=False).target or tuple(self.devices.notify(cursor, ["CURRENT-POSITION"]))
        r, theta = to_polar(start, target)
        if r == 0 and start[2:] == target[2:]:
            self.model.warn(f"Move-cursor action aborted because cursor is at requested target {chunk.name}")
            return
        width = self._approach_width(chunk, theta)
        if self.param(":CURSOR-NOISE"):
            target = self._noisy(target, width)
            r, theta = to_polar(start, target)
        order = self.devices.notify(cursor, ["CONTROL-ORDER"]) or 0
        coefficient = single(self.param(":CURSOR-FITTS-COEFF")) * 2 ** order
        self.prepare_movement(CursorPly(requested_s=self.now, features={"HAND": hand_name, "FINGER": "DUMMY",
                                                                        "R": self.devices.pixels_to_angle(r),
                                                                        "THETA": theta},
                                        width=width, coefficient=coefficient, target=target, cursor=cursor,
                                        start=start))

    def _approach_width(self, chunk: Chunk, theta: float) -> float:
        """ACT-R's approach-width: the target's extent along the direction of approach, in degrees."""
        w, h, z = (chunk.slots.get(s) for s in ("WIDTH", "HEIGHT", "DISTANCE"))
        if not (isinstance(w, (int, float)) and isinstance(h, (int, float))):
            return single(self.param(":DEFAULT-TARGET-WIDTH"))
        critical = math.atan2(h, w)
        angle = abs(theta)
        if angle > math.pi / 2:
            angle = math.pi - angle
        if angle == 0:
            extent = w
        elif angle == math.pi / 2:
            extent = h
        elif angle <= critical:
            extent = w / math.cos(angle)
        else:
            extent = h / math.cos(math.pi / 2 - angle)
        return self.devices.pixels_to_angle(extent, z if isinstance(z, (int, float)) else None)

    def _noisy(self, target: tuple[float, ...], width: float) -> tuple[float, ...]:
        pixels = self.angle_to_pixels(width)
        if pixels == 0:
            return target
        return polar_move(target, self.rng.noise(pixels / 7.8), self.rng.uniform(math.pi))

    # ------------------------------------------------------------------ commands

    def set_hand_location(self, hand: Any, x: Any, y: Any, *device: Any) -> bool | None:
        """ACT-R's set-hand-location: the hand at (x, y), standard finger offsets, on the device if one is given."""
        name = str(plain(hand)).upper()
        if name not in self.hands:
            self.model.warn(f"Invalid hand {lisp_princ(hand)} specified in set-hand-location-fct.")
            return None
        if not (_is_number(x) and _is_number(y)):
            self.model.warn(f"Invalid location ({lisp_princ(x)} {lisp_princ(y)}) provided to set-hand-location-fct.")
            return None
        on = device_list(device[0]) if device and device[0] is not None else None
        if on is not None and self.devices.find(on) is None:
            self.model.warn(f"Invalid device {on} given to set-hand-location-fct.")
            return None
        self.hands[name].pos = HandPos((x, y), standard_offsets(name))
        if device:
            self.set_hand_device(name, on)
        return True

    def _set_hand_location_fct(self, hand: Any, loc: Any, *device: Any) -> bool | None:
        xy = plain(loc)
        if not (isinstance(xy, list) and len(xy) == 2):
            self.model.warn(f"Invalid location {lisp_princ(loc)} provided to set-hand-location-fct.")
            return None
        return self.set_hand_location(hand, xy[0], xy[1], *device)

    def start_hand_at_mouse(self) -> bool | None:
        if self._mouse() is None:
            self.model.warn("Installing a default mouse because of start-hand-at-mouse.")
            if self.devices.install(MOUSE) is None:
                self.model.warn("Could not install a mouse cursor for the motor interface.")
                return None
        mouse = self._mouse()
        assert mouse is not None
        position = self.devices.notify(mouse, ["DEVICE-LOCATION"])
        return self.set_hand_location("RIGHT", position[0], position[1], mouse)

    def set_cursor_position(self, x: Any, y: Any, z: Any = None, cursor: Any = ("str", "mouse")) -> Any:
        """ACT-R's set-cursor-position: the cursor's screen position (x y z), z the viewing distance if not given."""
        name = str(plain(cursor))
        if not (_is_number(x) and _is_number(y) and (z is None or _is_number(z))):
            self.model.warn(f"Location for set-cursor-position-fct must be a list of two or three values but "
                            f"({lisp_princ(x)} {lisp_princ(y)}) provided.")
            return None
        mouse = self.devices.find(("motor", "cursor", name))
        if mouse is None:
            self.model.warn(f'No cursor device named "{name}" is currently installed for the motor interface.')
            return None
        return lisp_value(self.devices.notify(mouse, ["SET-POSITION", x, y, z]))

    def _keyboard_for(self, command: str) -> DeviceList:
        """The keyboard, installed now (with Lisp's warning) if it was not."""
        keyboard = self.devices.for_interface("motor", "keyboard")
        if keyboard is None:
            keyboard = self.devices.install(("motor", "keyboard"))
            self.model.warn(f"Default keyboard device installed automatically by {command}")
        assert keyboard is not None
        return keyboard

    def start_hands_at_home(self) -> bool:
        """ACT-R's start-hands-at-home: both hands on the keyboard's home row."""
        self.keyboard.home_hands(self._keyboard_for("start-hands-at-home"), force=True)
        return True

    def start_hand_at_keypad(self) -> bool:
        """ACT-R's start-hand-at-keypad: the right hand on the keypad's middle row."""
        self.keyboard.place_hand(self._keyboard_for("start-hand-at-keypad."), "RIGHT", PLACES["KEYPAD"])
        return True

    def start_hand_at_key(self, hand: Any, key: Any) -> bool | None:
        """ACT-R's start-hand-at-key: the hand's index finger over the key."""
        keyboard = self._keyboard_for("start-hand-at-key.")
        name = str(plain(hand)).upper()
        position = KEYBOARD.position(_key_name(key))
        if name not in self.hands:
            self.model.warn(f"Invalid hand {lisp_princ(hand)} in start-hand-at-key.")
            return None
        if position is None:
            self.model.warn(f'Invalid key "{_key_name(key)}" in start-hand-at-key.')
            return None
        self.set_hand_device(name, keyboard)
        self.hands[name].pos = HandPos(position, standard_offsets(name))
        return True

    def commands(self) -> dict[str, Callable[..., Any]]:
        """The ACT-R commands this module serves, by name."""
        return {"set-hand-location": self.set_hand_location,
                "set-hand-location-fct": lambda hand, loc, *device: self._set_hand_location_fct(hand, loc, *device),
                "start-hand-at-mouse": self.start_hand_at_mouse,
                "start-hands-at-home": self.start_hands_at_home, "start-hand-at-key": self.start_hand_at_key,
                "start-hand-at-keypad": self.start_hand_at_keypad,
                "set-cursor-position": self.set_cursor_position}


def _is_number(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _numbers(features: dict[str, Any]) -> dict[str, Any]:
    return {k: (float(v) if k in ("R", "THETA") and _is_number(v) else v) for k, v in features.items()}


def _key_name(value: Any) -> str:
    """A key as press-key names it: a string as it is, anything else as Lisp prints it."""
    return value[1] if is_tagged(value, "str") else lisp_princ(value)


def _screen_position(manual: Manual, chunk: Chunk) -> tuple[float, ...] | None:
    """ACT-R's chunk-to-visual-position: the chunk's (or its screen-pos chunk's) screen-x,
    screen-y and distance, when all are numbers."""
    pos = chunk.slots.get("SCREEN-POS")
    source = manual.model.chunks.get(pos) if isinstance(pos, str) else None
    held = (source or chunk).slots
    loc = tuple(v for v in (held.get(s) for s in ("SCREEN-X", "SCREEN-Y", "DISTANCE")) if isinstance(v, (int, float)))
    return loc if len(loc) == 3 else None


register_module(Manual)
