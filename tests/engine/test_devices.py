"""The device interface and the hands' devices from Python: installing and removing devices
with Lisp ACT-R's warnings, the keyboard's output-key and the mouse's click-mouse reaching
whoever monitors them (an experiment window, a client), cursor and hand positions."""
from __future__ import annotations

from pathlib import Path

import pytest

from compiler.build import load_model
from runtime.engine.devices import Devices, DeviceType, Interface
from runtime.engine.manual import Manual
from runtime.engine.model import Model
from runtime.engine.speech import Speech
from runtime.engine.trace import RecordingSink

REFERENCE = Path(__file__).resolve().parents[1] / "data" / "reference"


def model_of(name: str) -> tuple[Model, RecordingSink]:
    sink = RecordingSink()
    return Model(load_model(REFERENCE / f"{name}.lisp"), sinks=[sink]), sink


def warnings(sink: RecordingSink) -> list[str]:
    return [line for line in sink.text().splitlines() if line.startswith("#|Warning")]


@pytest.fixture
def keys() -> tuple[Model, Devices, RecordingSink]:
    model, sink = model_of("manual_keys")
    devices = model.find(Devices)
    assert devices is not None
    return model, devices, sink


def test_a_reset_leaves_the_devices_the_model_installs(keys):
    model, devices, _ = keys
    assert devices.current("motor") == [("motor", "keyboard")]
    assert devices.remove(("MOTOR", "Keyboard"))  # names compare as Lisp's equalp compares them
    assert devices.current("motor") == []
    model.reset()
    assert devices.current("motor") == [("motor", "keyboard")]


def test_bad_device_lists_are_warned_about_and_not_installed(keys):
    model, devices, sink = keys
    assert devices.install(("motor", "trackball")) is None
    assert devices.install(("touch", "keyboard")) is None
    assert devices.install(("motor",)) is None
    assert devices.install(("motor", "keyboard")) is None
    assert not devices.remove(("motor", "cursor", "mouse"))
    assert devices.current("smell") is None
    assert warnings(sink) == [
        '#|Warning: Invalid device "trackball" in call to install-device with ("motor" "trackball"). No device installed. |#',
        '#|Warning: Invalid interface "touch" in call to install-device with ("touch" "keyboard"). No device installed. |#',
        '#|Warning: Invalid device-list provided ("motor").  No device installed. |#',
        '#|Warning: The device ("motor" "keyboard") is already installed. No device installed. |#',
        '#|Warning: Device ("motor" "cursor" "mouse") is not currently installed and cannot be removed. |#',
        '#|Warning: "smell" does not name a valid interface in call to current-devices. |#',
    ]


def test_a_single_device_interface_holds_one_and_a_failed_init_installs_none(keys):
    _, devices, _ = keys
    removed: list[tuple[str, ...]] = []
    assert devices.define_interface(Interface("screen", remove=lambda d: removed.append(d) or True, single=True))
    assert not devices.define_interface(Interface("screen"))
    devices.define_device(DeviceType("window"))
    devices.define_device(DeviceType("broken", init=lambda d: False))
    assert devices.install(("screen", "window", "one")) == ("screen", "window", "one")
    assert devices.install(("screen", "window", "two")) == ("screen", "window", "two")
    assert removed == [("screen", "window", "one")]
    assert devices.current("screen") == [("screen", "window", "two")]
    assert devices.install(("motor", "broken")) is None
    assert devices.current("motor") == [("motor", "keyboard")]


def test_the_keys_pressed_reach_a_monitor_when_they_close(keys):
    model, devices, _ = keys
    pressed: list[tuple[str, str, int]] = []
    devices.monitor("output-key", lambda m, key: pressed.append((m, key[1], model.scheduler.now_ms)))
    model.run(20)
    # the times Lisp ACT-R prints for manual_keys: KEYBOARD output-key MANUAL-KEYS a at 0.260 ...
    assert pressed[:3] == [("MANUAL-KEYS", "a", 260), ("MANUAL-KEYS", "s", 510), ("MANUAL-KEYS", "j", 660)]
    assert len(pressed) == 14


class Window:
    """A stand-in for an experiment window with one button: it takes clicks as Lisp's window
    does, by monitoring click-mouse, and finds the button under the cursor."""

    def __init__(self, devices: Devices, button: tuple[int, int, int, int]) -> None:
        self.button = button  # x y width height
        self.pressed: list[tuple[float, ...]] = []
        devices.monitor("click-mouse", self.clicked)

    def clicked(self, model: str, loc: tuple[str, tuple[float, ...]], finger: str) -> None:
        x, y, width, height = self.button
        cx, cy = loc[1][:2]
        if finger == "INDEX" and x <= cx <= x + width and y <= cy <= y + height:
            self.pressed.append(loc[1])


def test_a_click_at_the_cursor_reaches_the_button_under_it():
    model, _ = model_of("manual_mouse")
    devices = model.find(Devices)
    assert devices is not None
    window = Window(devices, (90, 40, 20, 20))  # around p1 (100, 50), where the first click is
    model.run(20)
    assert window.pressed == [(100, 50, 1080)]


def test_a_cursor_set_by_command_is_where_the_next_move_starts():
    model, _ = model_of("manual_mouse")
    manual = model.find(Manual)
    devices = model.find(Devices)
    assert manual is not None and devices is not None
    moves: list[tuple[float, ...]] = []
    devices.monitor("move-cursor", lambda m, name, loc: moves.append(loc[1]))
    assert manual.set_cursor_position(100, 50) == ("list", (100, 50, 1080))
    model.run(20)
    # already at p1 the first move-cursor is aborted; the cursor then goes to p2 and p3
    assert moves[:2] == [(100, 50, 1080), (300, 150, 1080)]
    assert devices.notify(("motor", "cursor", "mouse"), ["CURRENT-POSITION"]) == [320, 160, 1080]


def test_hands_placed_by_command(keys):
    model, devices, sink = keys
    manual = model.find(Manual)
    assert manual is not None
    assert manual.set_hand_location("LEFT", 1, 2) is True
    assert manual.hands["LEFT"].pos.loc == (1, 2)
    assert manual.hands["LEFT"].pos.finger("THUMB") == (2, 4)
    assert manual.set_hand_location("MIDDLE", 1, 2) is None
    assert manual.start_hand_at_key(("str", "right"), ("str", "p")) is True
    assert manual.hands["RIGHT"].pos.loc == (10, 3)
    assert manual.start_hand_at_mouse() is True  # installs the mouse, with Lisp's warning
    assert manual.hands["RIGHT"].device == ("motor", "cursor", "mouse")
    assert manual.hands["RIGHT"].pos.loc == (28, 2)
    assert warnings(sink) == ["#|Warning: Invalid hand MIDDLE specified in set-hand-location-fct. |#",
                              "#|Warning: Installing a default mouse because of start-hand-at-mouse. |#"]


def test_the_microphone_is_a_device_of_the_speech_interface(keys):
    model, devices, _ = keys
    speech = model.find(Speech)
    assert speech is not None
    speech.microphone = False
    assert devices.install(("speech", "microphone")) == ("speech", "microphone")
    assert speech.microphone and devices.current("speech") == [("speech", "microphone")]
    assert devices.remove(("speech", "microphone"))
    assert speech.microphone  # as the module was made: with its microphone (Speech(microphone=True))


def test_a_command_called_with_the_wrong_arguments_is_a_positioned_error(tmp_path, capsys):
    from runtime.cli import main

    source = tmp_path / "m.lisp"
    source.write_text('(define-model m\n  (add-dm (g isa chunk))\n  (goal-focus g)\n'
                      '  (p a =goal> ==> !eval! ("install-device" 1 2 3) -goal>))\n')
    assert main(["run", str(source), "--time", "1"]) == 1
    assert f"{source}:4: error in production A at 0.050 s: install-device: wrong number of arguments (3)" \
        in capsys.readouterr().err
