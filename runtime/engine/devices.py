"""ACT-R 7.27's device interface: the devices a model's perceptual and motor modules work with.

An *interface* ("motor", "vision", "speech") is a way a model touches the world; a *device*
("keyboard", "cursor", "exp-window" ...) is a thing on the other end. A module defines its
interface, a device its type, each with the functions ACT-R calls: `init` when one is
installed, `remove` when it goes, `notification` when the model acts on it. A model installs
a device for an interface with a device list, `("motor" "keyboard")` or `("motor" "cursor"
"mouse")`; names compare without regard to case, as Lisp's `equalp` compares them. A reset
removes every installed device (Lisp's reset-device).

What devices signal to the outside — ACT-R's `output-key`, `click-mouse`, `move-cursor` —
goes through `signal`: whoever monitors that command (a client of `innerspeech serve`, an
experiment window) is called with its parameters, as Lisp's dispatcher calls its monitors.
That is how a click reaches a window in ACT-R 7.27: the mouse signals `click-mouse` (model,
cursor position, finger) and the window, which monitors it, finds the button at that
position; a window is installed like any device (`define_device`, then `install`), for the
vision interface.
"""
from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from runtime.engine.lisp import is_tagged, lisp_princ, make_list
from runtime.engine.module import Module, register_module
from runtime.engine.params import Parameter, non_negative, positive

DeviceList = tuple[str, ...]
Features = Any  # what a notification carries: for motor actions a list of (name value) pairs
Signal = Callable[..., None]


def plain(value: Any) -> Any:
    """A Lisp value (the tables' encoding) as Python: strings and symbols as str, lists as lists."""
    if is_tagged(value, "str"):
        return value[1]
    if is_tagged(value, "list"):
        return [plain(item) for item in value[1]]
    return value


def lisp_value(value: Any) -> Any:
    """Back again: str as a Lisp string, sequences as lists."""
    if isinstance(value, str):
        return ("str", value)
    if isinstance(value, (list, tuple)):
        return make_list([lisp_value(item) for item in value])
    return value


def device_list(value: Any) -> DeviceList:
    """A device list as the model gave it (strings, or symbols as their names)."""
    items = plain(value)
    return tuple(str(item) for item in items) if isinstance(items, (list, tuple)) else ()


def _key(names: Sequence[str]) -> tuple[str, ...]:
    return tuple(name.casefold() for name in names)


@dataclass(frozen=True)
class Interface:
    """What an interface does when a device is installed, removed, or sends it a notification.
    `single`: at most one device at a time (installing another removes the first)."""

    name: str
    init: Callable[[DeviceList], bool] | None = None
    remove: Callable[[DeviceList], bool] | None = None
    single: bool = False
    notification: Callable[[Features], Any] | None = None


@dataclass(frozen=True)
class DeviceType:
    """A kind of device: its installation, removal, notification and hand set/unset functions."""

    name: str
    init: Callable[[DeviceList], bool] | None = None
    remove: Callable[[DeviceList], bool] | None = None
    notification: Callable[[DeviceList, Features], Any] | None = None
    set_hand: Callable[[DeviceList, str], None] | None = None
    unset_hand: Callable[[DeviceList, str], None] | None = None


class Devices(Module):
    """Lisp's :device module: the installed devices and the parameters they share."""

    name = "DEVICE"
    parameters = (
        Parameter(":PIXELS-PER-INCH", 72.0, positive, "pixels per inch of the display"),
        Parameter(":VIEWING-DISTANCE", 15.0, positive, "distance of the eyes from the display, in inches"),
        Parameter(":KEY-CLOSURE-TIME", 0.01, non_negative, "time from a key's contact to its registering"),
        Parameter(":CURSOR-FITTS-COEFF", 0.1, non_negative, "b of Fitts's law for aimed movements"),
        Parameter(":DEFAULT-TARGET-WIDTH", 1.0, non_negative, "width of targets of no width given"),
    )

    def __init__(self) -> None:
        super().__init__()
        self.interfaces: dict[str, Interface] = {}
        self.types: dict[str, DeviceType] = {}
        self.installed: list[DeviceList] = []
        self.monitors: dict[str, list[Signal]] = {}

    # ------------------------------------------------------------------ definitions

    def define_interface(self, interface: Interface) -> bool:
        if interface.name.casefold() in self.interfaces:
            self.model.warn(f'Interface "{interface.name}" already exists and cannot be created.')
            return False
        self.interfaces[interface.name.casefold()] = interface
        return True

    def define_device(self, device: DeviceType) -> bool:
        if device.name.casefold() in self.types:
            self.model.warn(f'Device "{device.name}" already exists and cannot be created.')
            return False
        self.types[device.name.casefold()] = device
        return True

    # ------------------------------------------------------------------ installing

    def reset(self) -> None:
        super().reset()
        for installed in list(self.installed):
            self._remove(installed)
        self.installed = []

    def find(self, devices: Sequence[str]) -> DeviceList | None:
        """The installed device with that list, if any."""
        key = _key(devices)
        return next((d for d in self.installed if _key(d) == key), None)

    def install(self, devices: Sequence[str]) -> DeviceList | None:
        """ACT-R's install-device; the device list, or None (after Lisp's warning) when refused."""
        given = tuple(devices)
        shown = _lisp_list(given)
        if not 2 <= len(given) <= 3:
            self.model.warn(f"Invalid device-list provided {shown}.  No device installed.")
            return None
        interface = self.interfaces.get(given[0].casefold())
        device = self.types.get(given[1].casefold())
        if interface is None:
            self.model.warn(f'Invalid interface "{given[0]}" in call to install-device with {shown}. '
                            f"No device installed.")
            return None
        if device is None:
            self.model.warn(f'Invalid device "{given[1]}" in call to install-device with {shown}. No device installed.')
            return None
        if self.find(given) is not None:
            self.model.warn(f"The device {shown} is already installed. No device installed.")
            return None
        if interface.single:
            other = next((d for d in self.installed if d[0].casefold() == given[0].casefold()), None)
            if other is not None and not self._remove(other):
                return None
        self.installed.insert(0, given)  # there before its init runs, as in Lisp; gone again if init fails
        for init in (interface.init, device.init):
            if init is not None and not init(given):
                self.installed.remove(given)
                return None
        return given

    def remove(self, devices: Sequence[str]) -> bool:
        """ACT-R's remove-device."""
        found = self.find(devices)
        if found is None:
            self.model.warn(f"Device {_lisp_list(devices)} is not currently installed and cannot be removed.")
            return False
        return self._remove(found)

    def _remove(self, installed: DeviceList) -> bool:
        interface = self.interfaces.get(installed[0].casefold())
        device = self.types.get(installed[1].casefold())
        for remove in (interface.remove if interface else None, device.remove if device else None):
            if remove is not None and not remove(installed):
                return False
        self.installed.remove(installed)
        return True

    def current(self, interface: str) -> list[DeviceList] | None:
        """ACT-R's current-devices: the devices installed for that interface, newest first."""
        if interface.casefold() not in self.interfaces:
            self.model.warn(f'"{interface}" does not name a valid interface in call to current-devices.')
            return None
        return [d for d in self.installed if d[0].casefold() == interface.casefold()]

    def for_interface(self, interface: str, device: str) -> DeviceList | None:
        """The installed device of that interface and kind ("motor", "keyboard")."""
        return next((d for d in self.installed
                     if d[0].casefold() == interface.casefold() and d[1].casefold() == device.casefold()), None)

    def commands(self) -> dict[str, Callable[..., Any]]:
        return {"install-device": lambda devices: lisp_value(self.install(device_list(devices))),
                "remove-device": lambda devices: True if self.remove(device_list(devices)) else None,
                "current-devices": lambda interface: lisp_value(self.current(str(plain(interface)))),
                "defined-devices": lambda: lisp_value(sorted(d.name for d in self.types.values())),
                "defined-interfaces": lambda: lisp_value(sorted(i.name for i in self.interfaces.values()))}

    # ------------------------------------------------------------------ notifications

    def notify(self, devices: DeviceList, features: Features) -> Any:
        """ACT-R's notify-device: the device's notification function, with the features."""
        found = self.find(devices)
        if found is None:
            self.model.warn(f"Device {_lisp_list(devices)} is not installed when trying to notify with features "
                            f"{features}.")
            return None
        device = self.types.get(found[1].casefold())
        if device is None or device.notification is None:
            return None
        return device.notification(found, features)

    def notify_interface(self, name: str, features: Features) -> Any:
        """ACT-R's notify-interface."""
        interface = self.interfaces.get(name.casefold())
        if interface is None:
            self.model.warn(f'Interface "{name}" could not be found when calling notify-interface with features '
                            f"{features}.")
            return None
        if interface.notification is None:
            self.model.warn(f'Interface "{name}" does not accept notifications. Ignoring notification features '
                            f"{features}.")
            return None
        return interface.notification(features)

    def hand_changed(self, devices: DeviceList, hand: str, placed: bool) -> None:
        """ACT-R's notify-device-hand-set (placed) and -unset: the device learns of the hand."""
        found = self.find(devices)
        if found is None:
            state = "set" if placed else "unset"
            self.model.warn(f"Device {_lisp_list(devices)} is not installed when trying to notify for hand being {state}.")
            return
        device = self.types.get(found[1].casefold())
        action = None if device is None else device.set_hand if placed else device.unset_hand
        if action is not None:
            action(found, hand)

    # ------------------------------------------------------------------ signals

    def monitor(self, command: str, listener: Signal) -> None:
        """Call `listener(*params)` whenever a device signals `command` (e.g. "output-key")."""
        self.monitors.setdefault(command.casefold(), []).append(listener)

    def unmonitor(self, command: str, listener: Signal) -> None:
        listeners = self.monitors.get(command.casefold(), [])
        if listener in listeners:
            listeners.remove(listener)

    def signal(self, command: str, *params: Any) -> None:
        for listener in list(self.monitors.get(command.casefold(), ())):
            listener(*params)

    def announce(self, module: str, command: str, *params: Any) -> None:
        """Signal `command` now, as an event of `module` in the trace (how Lisp's devices
        schedule their output-key, click-mouse and move-cursor)."""
        details = " ".join([command, *(lisp_princ(p) for p in params)])
        self.model.scheduler.schedule(0, self.signal, command, *params, module=module, details=details,
                                      output="high", maintenance=True)

    # ------------------------------------------------------------------ geometry

    def viewing_distance_pixels(self) -> float:
        return self.param(":VIEWING-DISTANCE") * self.param(":PIXELS-PER-INCH")

    def pixels_to_angle(self, pixels: float, distance: float | None = None) -> float:
        """ACT-R's pm-pixels-to-angle: degrees of visual angle `pixels` subtend (at `distance`
        pixels, or the viewing distance)."""
        far = distance if distance is not None else self.viewing_distance_pixels()
        return math.degrees(2 * math.atan2(pixels / 2, far))


def _lisp_list(items: Sequence[str]) -> str:
    return "(" + " ".join(f'"{item}"' for item in items) + ")"


register_module(Devices)
