"""ACT-R's experiment windows (the AGI, modules/act-gui-interface.lisp), virtual only.

A task opens a window (`open-exp-window` answers its device list ("vision" "exp-window"
TITLE)), creates text, buttons and lines in it, and installs it for the model with
`install-device`. While it is installed every item added shows in the visicon, through the
vision module's add-visicon-features, with the features runtime.engine.window_items builds as
Lisp's virtual window does; removing or clearing items deletes their features again. Installing
a window also installs the keyboard (and, with :needs-mouse, the mouse) as Lisp does. A click
of the model's mouse (the cursor device's `click-mouse` signal) at a button runs its action: a
command's name (a client's, say), one of the model's functions, or either with arguments.

Windows live as long as the model does, across resets as in Lisp; a reset only uninstalls them.
The commands take Lisp values (runtime.engine.lisp), options as keyword arguments or, as
clients send them, one list of (name value) pairs.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, ClassVar

from runtime.engine import lisp
from runtime.engine.devices import DeviceList, DeviceType, Devices, Interface, plain
from runtime.engine.module import Module, register_module
from runtime.engine.speech import Speech
from runtime.engine.window_items import ButtonItem, Item, LineItem, TextItem, Window, lisp_round
from ruletables.codec import is_tagged, lisp_string, make_list

DEFAULT_ACTION = "default-button-action"


@dataclass(frozen=True)
class Options:
    """Keyword options of one command: their names and defaults, in Lisp's order."""

    defaults: dict[str, Any]

    def read(self, command: str, args: tuple[Any, ...], warn: Callable[[str], None]) -> dict[str, Any] | None:
        """`args` as `:key value ...` or as one list of (name value) pairs; None (after ACT-R's
        warning) when a name is not an option of the command."""
        if len(args) == 1 and (args[0] is None or is_tagged(args[0], "list")):
            flat = [v for pair in lisp.list_items(args[0], command) for v in lisp.list_items(pair, command)[:2]]
        else:
            flat = list(args)
        pairs = list(zip(flat[::2], flat[1::2]))
        found = dict(self.defaults)
        for key, value in pairs:
            name = str(plain(key)).lstrip(":").lower()
            if name not in self.defaults:
                warn(f"Invalid option {lisp.lisp_princ(key)} for {command}. Valid options are: "
                     f"{' '.join(':' + k.upper() for k in self.defaults)}")
                return None
            found[name] = value
        return found


WINDOW_OPTIONS = Options({"visible": True, "width": 300, "height": 300, "x": 300, "y": 300})
TEXT_OPTIONS = Options({"x": 0, "y": 0, "color": "BLACK", "height": 20, "width": 75, "font-size": 12})
BUTTON_OPTIONS = Options({"text": ("str", ""), "x": 0, "y": 0, "action": None, "height": 18, "width": 60,
                          "color": "GRAY"})


def _color(value: Any, default: str) -> Any:
    """A color as Lisp takes it: a symbol, or a string read as one."""
    if is_tagged(value, "str"):
        text = value[1].strip().upper()
        return text if text and " " not in text else default
    return value


def _text(value: Any) -> str | None:
    return value[1] if is_tagged(value, "str") else None


def _number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


@register_module
class Agi(Module):
    name = "AGI"

    def __init__(self) -> None:
        super().__init__()
        self.windows: dict[str, Window] = {}
        self.installed: list[str] = []  # titles of the windows installed for the model
        self.features: dict[int, list[str | None]] = {}  # id(item) → its visicon features' names
        self._counts: dict[str, int] = {}

    # ------------------------------------------------------------------ lifecycle

    @property
    def devices(self) -> Devices:
        devices = self.model.find(Devices)
        assert devices is not None, "experiment windows need the device module"
        return devices

    def reset(self) -> None:
        super().reset()
        self.installed = []
        self.features = {}
        self._counts = {}
        devices = self.devices
        if "exp-window" not in devices.types:
            if "vision" not in devices.interfaces:
                devices.define_interface(Interface("vision"))
            devices.define_device(DeviceType("exp-window", init=self._installed, remove=self._removed,
                                             notification=self._notified))
            devices.monitor("click-mouse", self._clicked)

    def _new_id(self, prefix: str) -> str:
        """Lisp's new-symbol-fct: PREFIX-0, PREFIX-1 … counted afresh at each reset."""
        n = self._counts.get(prefix, 0)
        self._counts[prefix] = n + 1
        return f"{prefix}-{n}"

    # ------------------------------------------------------------------ the visicon

    def _vision(self) -> Any:
        return self.model.modules.get("VISION")

    def _show(self, item: Item) -> None:
        vision = self._vision()
        if vision is not None:
            self.features[id(item)] = vision.add_visicon_features(item.features(vision.string_features))

    def _hide(self, item: Item) -> None:
        names = [n for n in self.features.pop(id(item), []) if n is not None]
        vision = self._vision()
        if vision is not None and names:
            vision.delete_visicon_features(names)

    def _installed(self, device: DeviceList) -> bool:
        """init-exp-window: the keyboard (and mouse) too, then every item into the visicon."""
        if device[0].casefold() != "vision":
            self.model.warn(f"Experiment windows can only be installed for the vision interface, but {device[0]} given.")
            return False
        window = self.windows.get(device[2]) if len(device) > 2 else None
        if window is None:
            self.model.warn(f'Window "{device[2] if len(device) > 2 else ""}" could not be found when being installed.')
            return False
        self.installed.append(window.title)
        devices = self.devices
        if "motor" in devices.interfaces:
            if devices.for_interface("motor", "keyboard") is None:
                devices.install(("motor", "keyboard"))
            if self.param(":NEEDS-MOUSE") and not any(d[1].casefold() == "cursor" and len(d) > 2
                                                      and d[2].casefold() == "mouse" for d in devices.installed):
                devices.install(("motor", "cursor", "mouse"))
                self.model.call("set-cursor-position", [window.x, window.y])
        speech = self.model.find(Speech)
        if speech is not None:  # Lisp installs the microphone with the window
            speech.microphone = True
        vision = self._vision()
        if vision is not None:
            vision.center = (window.x + lisp_round(window.width / 2), window.y + lisp_round(window.height / 2))
        for item in window.sorted_items():
            self._show(item)
        return True

    def _removed(self, device: DeviceList) -> bool:
        title = device[2] if len(device) > 2 else None
        window = self.windows.get(title) if title is not None else None
        if window is not None and title in self.installed:
            for item in window.added:
                self._hide(item)
            self.installed.remove(title)
        return True

    def _notified(self, device: DeviceList, features: Any) -> Any:
        return None  # a virtual window draws nothing, so notifications change nothing

    def _clicked(self, model: Any, loc: Any, finger: Any) -> None:
        """A click of the model's mouse: the button under it, in an installed window, runs its action."""
        x, y = plain(loc)[:2]
        for title in self.installed:
            button = self.windows[title].button_at(x, y)
            if button is not None:
                self._act(button.action)
                return

    def _act(self, action: Any) -> None:
        head, args = action, []
        if is_tagged(action, "list"):
            head, *args = lisp.list_items(action, "button action")
        if head is None or head == DEFAULT_ACTION or _text(head) == DEFAULT_ACTION:
            self.model.warn(f"Button with no valid action clicked at time {lisp.lisp_princ(self.model.time)}.")
            return
        call = ("list", (head, *(("quote", a) for a in args)))
        lisp.evaluate(call, lisp.Env({}, self.model.globals, self.model.rng, self.model.functions,
                                     dispatch=self.model.call))

    # ------------------------------------------------------------------ windows

    def _window(self, reference: Any) -> Window | None:
        """determine-exp-window: the device list, a title, or nothing when one window is open."""
        found = plain(reference)
        if isinstance(found, list) and len(found) == 3 and str(found[0]).casefold() == "vision":
            found = found[2]
        if found is None:
            if len(self.windows) == 1:
                return next(iter(self.windows.values()))
            self.model.warn(f"There is {'more than one' if self.windows else 'no'} window to use in the AGI so a nil "
                            f"reference will not work.")
            return None
        window = self.windows.get(found) if isinstance(found, str) else None
        if window is None:
            self.model.warn(f"{lisp.lisp_repr(reference)} is not {'the title of' if isinstance(found, str) else 'a reference to'} "
                            f"an open window.")
        return window

    def open(self, title: Any, *args: Any) -> Any:
        options = WINDOW_OPTIONS.read("open-exp-window", args, self.model.warn)
        text = _text(title)
        if options is None:
            return None
        if text is None:
            self.model.warn(f"Experiment window title must be a string, but {lisp.lisp_repr(title)} was specified.")
            return None
        for key in ("width", "height", "x", "y"):
            if not _number(options[key]):
                self.model.warn(f"Cannot create an experiment window with value {lisp.lisp_repr(options[key])} for "
                                f"the {key.upper()} parameter.")
                return None
        if text in self.windows:
            self.close(title)
        if options["visible"] is not None:
            self.model.warn("No handler available for displaying a visible window.  Using a virtual window instead.")
        self.windows[text] = Window(text, options["x"], options["y"], options["width"], options["height"])
        return self.device_list(text)

    @staticmethod
    def device_list(title: str) -> Any:
        return make_list([lisp_string("vision"), lisp_string("exp-window"), lisp_string(title)])

    def close(self, reference: Any = None) -> Any:
        window = self._window(reference)
        if window is None:
            self.model.warn(f"Could not close window {lisp.lisp_repr(reference)}")
            return None
        if window.title in self.installed:
            self.devices.remove(("vision", "exp-window", window.title))
        del self.windows[window.title]
        return True

    def close_all(self) -> Any:
        return make_list([self.close(lisp_string(title)) for title in list(self.windows)])

    def select(self, reference: Any = None) -> Any:
        return True if self._window(reference) is not None else None

    # ------------------------------------------------------------------ items

    def _item_key(self, window: Window, item: Item) -> Any:
        return make_list([lisp_string(window.title), lisp_string(item.id)])

    def _item(self, window: Window, key: Any) -> Item | None:
        found = plain(key)
        if isinstance(found, list) and len(found) == 2:
            return window.created.get(str(found[1]))
        return None

    def _created(self, window: Window, item: Item) -> Any:
        item.window = window
        window.created[item.id] = item
        return self._item_key(window, item)

    def create_text(self, reference: Any, text: Any, *args: Any) -> Any:
        options = TEXT_OPTIONS.read("create-text-for-exp-window", args, self.model.warn)
        window = self._window(reference)
        string = _text(text)
        if options is None or window is None:
            return None
        if string is None:
            self.model.warn(f"Text must be a string in create-text-for-exp-window. Cannot create with "
                            f"{lisp.lisp_repr(text)}.")
            return None
        font = options["font-size"] if _number(options["font-size"]) else 12
        return self._created(window, TextItem(self._new_id("TEXT-VDI"), options["x"], options["y"], options["width"],
                                              options["height"], _color(options["color"], "BLACK"), text=string,
                                              font_size=font))

    def create_button(self, reference: Any, *args: Any) -> Any:
        options = BUTTON_OPTIONS.read("create-button-for-exp-window", args, self.model.warn)
        window = self._window(reference)
        if options is None or window is None:
            return None
        string = _text(options["text"])
        if string is None:
            self.model.warn(f"Text must be a string in create-button-for-exp-window. Cannot create with "
                            f"{lisp.lisp_repr(options['text'])}.")
            return None
        action = options["action"] if options["action"] is not None else DEFAULT_ACTION
        return self._created(window, ButtonItem(self._new_id("BUTTON-VDI"), options["x"], options["y"],
                                                options["width"], options["height"],
                                                _color(options["color"], "GRAY"), text=string, action=action))

    def create_line(self, reference: Any, start: Any, end: Any, color: Any = "BLACK") -> Any:
        window = self._window(reference)
        points = [plain(start), plain(end)]
        if not all(isinstance(p, list) and len(p) == 2 and all(_number(v) for v in p) for p in points):
            self.model.warn(f"Start and end points for a line must be 2 element lists.  Cannot create a line given "
                            f"{lisp.lisp_repr(start)} and {lisp.lisp_repr(end)}.")
            return None
        if window is None:
            return None
        (x1, y1), (x2, y2) = ([lisp_round(v) for v in p] for p in points)
        return self._created(window, LineItem(self._new_id("VV"), x1, y1, x2, y2, _color(color, "BLACK")))

    def _keyed(self, key: Any) -> Item | None:
        """The item an item key (title id) names, in whichever window it was made."""
        found = plain(key)
        window = self.windows.get(found[0]) if isinstance(found, list) and len(found) == 2 else None
        return self._item(window, key) if window is not None else None

    def modify_line(self, key: Any, start: Any, end: Any, color: Any = None) -> Any:
        """modify-line-for-exp-window: new ends (either may be NIL) and colour; a line in the
        visicon has its feature modified in place, as Lisp passes it to modify-visicon-features."""
        line = self._keyed(key)
        if not isinstance(line, LineItem):
            self.model.warn(f"Could not modify line {lisp.lisp_repr(key)} because it does not refer to an existing "
                            f"interface item.")
            return None
        points: list[list[int] | None] = []
        for point, which in ((start, "start"), (end, "end")):
            found = plain(point)
            if isinstance(found, list) and len(found) == 2 and all(_number(v) for v in found):
                points.append([lisp_round(v) for v in found])
            else:
                if point is not None:
                    self.model.warn(f"Invalid {which}-point {lisp.lisp_repr(point)} specified for "
                                    f"modify-line-for-exp-window.")
                points.append(None)
        if points[0] is not None:
            line.x, line.y = points[0]
        if points[1] is not None:
            line.width, line.height = points[1]
        if color is not None:
            line.color = _color(color, line.color)
        names = self.features.get(id(line))
        vision = self._vision()
        if names and names[0] is not None and vision is not None:
            vision.modify_visicon_features([[names[0], *line.features(vision.string_features)[0][2:]]])
        return key

    def add_items(self, reference: Any, *keys: Any) -> Any:
        window = self._window(reference)
        if window is None:
            self.model.warn("No window available for add-items-to-exp-window.")
            return None
        items = [self._item(window, k) for k in keys]
        if not all(items) or any(i in window.added for i in items):
            self.model.warn("One or more invalid items in call to add-items-to-exp-window.  No items added.")
            return None
        for item in items:
            assert item is not None
            window.added.append(item)
            if window.title in self.installed:
                self._show(item)
        return True

    def remove_items(self, reference: Any, *keys: Any) -> Any:
        window = self._window(reference)
        if window is None:
            self.model.warn("No window available for remove-items-from-exp-window.")
            return None
        items = [self._item(window, k) for k in keys]
        if not all(i is not None and i in window.added for i in items):
            self.model.warn("One or more invalid items in call to remove-items-from-exp-window.  No items removed.")
            return None
        for item in items:
            assert item is not None
            self._hide(item)
            window.added.remove(item)
        return True

    def clear(self, reference: Any = None) -> Any:
        window = self._window(reference)
        if window is None:
            self.model.warn("No window available for clear-exp-window.")
            return None
        for item in window.added:
            self._hide(item)
        window.added = []
        return True

    def _create_and_add(self, create: Callable[..., Any]) -> Callable[..., Any]:
        def add(reference: Any, *args: Any) -> Any:
            key = create(reference, *args)
            return key if key is not None and self.add_items(reference, key) else None
        return add

    # the ACT-R commands the module serves, by name: the method of each, and the add-…-to-exp-window
    # commands, each a create-… command whose item is added to the window at once
    COMMANDS: ClassVar[dict[str, str]] = {
        "open-exp-window": "open", "close-exp-window": "close", "close-all-exp-windows": "close_all",
        "select-exp-window": "select", "clear-exp-window": "clear",
        "create-text-for-exp-window": "create_text", "create-button-for-exp-window": "create_button",
        "create-line-for-exp-window": "create_line", "modify-line-for-exp-window": "modify_line",
        "add-items-to-exp-window": "add_items", "remove-items-from-exp-window": "remove_items",
        "visible-virtuals-available?": "visible_virtuals",
    }
    ADDERS: ClassVar[dict[str, str]] = {
        "add-text-to-exp-window": "create_text", "add-button-to-exp-window": "create_button",
        "add-line-to-exp-window": "create_line",
    }

    @staticmethod
    def visible_virtuals() -> Any:
        """No display handler: windows are virtual."""
        return None

    def commands(self) -> dict[str, Callable[..., Any]]:
        return {**{name: getattr(self, method) for name, method in self.COMMANDS.items()},
                **{name: self._create_and_add(getattr(self, method)) for name, method in self.ADDERS.items()}}
