"""The dispatcher: one table of commands, the server's own and those its clients add.

Evaluating a command runs the server's function or asks the client that added it (over its
connection, waiting for the answer), then its monitors: a `simple` monitor gets the same
parameters, a `before`/`after` one the name, the parameters and (after) the outcome, as in
ACT-R's dispatcher.lisp. A failing monitor is a warning; it never fails the command.

Each request a connection sends is handled in a thread of its own, so that a command a client
calls while the server waits on that client's callback (a `get-time` inside an `output-speech`
monitor) is answered meanwhile.
"""
from __future__ import annotations

import inspect
import socket
import threading
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from runtime.serve import protocol

Builtin = Callable[..., list[Any]]
MONITOR_KINDS = ("before", "after", "simple")
LOST = "Connection to command owner lost."


class CommandError(RuntimeError):
    """A command could not be evaluated; the message goes back as the error of the request."""


@dataclass(eq=False)
class Command:
    name: str
    documentation: str
    function: Builtin | None = None  # the server's own
    owner: Connection | None = None  # a client's: called back as `remote_name`
    remote_name: str | None = None
    monitors: dict[str, list[Command]] = field(default_factory=lambda: {k: [] for k in MONITOR_KINDS})
    monitoring: list[Command] = field(default_factory=list)
    signature: inspect.Signature | None = None

    def __post_init__(self) -> None:
        if self.function is not None:
            self.signature = inspect.signature(self.function)


@dataclass(eq=False)
class _Pending:
    done: threading.Event = field(default_factory=threading.Event)
    values: list[Any] | None = None
    error: str | None = None


class Connection:
    """One client: its socket, what it was named, the calls the server is waiting on."""

    def __init__(self, sock: socket.socket, address: str) -> None:
        self.sock = sock
        self.address = address
        self.name: str | None = None
        self.commands: list[Command] = []
        self._send_lock = threading.Lock()
        self._pending: dict[int, _Pending] = {}
        self._pending_lock = threading.Lock()
        self._next_id = 0
        self.closed = False

    def send(self, data: bytes) -> None:
        """Send one message; a client that went away is noticed by its reader, not here."""
        with self._send_lock:
            if self.closed:
                return
            try:
                self.sock.sendall(data)
            except OSError:
                self.closed = True

    def call(self, function: str, model: str | None, params: list[Any]) -> list[Any]:
        with self._pending_lock:
            self._next_id += 1
            id = self._next_id
            pending = self._pending[id] = _Pending()
        self.send(protocol.request("evaluate", [function, model, *params], id))
        # close() wakes every waiting call; a failed send marks the connection closed first
        while not pending.done.wait(0.5) and not self.closed:
            pass
        with self._pending_lock:
            self._pending.pop(id, None)
        if not pending.done.is_set():
            raise CommandError(LOST)
        if pending.error is not None:
            raise CommandError(pending.error)
        return pending.values or []

    @property
    def waiting(self) -> int:
        """Calls sent to this client that it has not answered yet."""
        with self._pending_lock:
            return len(self._pending)

    def answered(self, answer: protocol.Result) -> bool:
        with self._pending_lock:
            pending = self._pending.get(answer.id)
        if pending is None:
            return False
        pending.values, pending.error = answer.result, answer.error
        pending.done.set()
        return True

    def close(self) -> None:
        with self._send_lock:
            self.closed = True
        with self._pending_lock:
            waiting = list(self._pending.values())
        for pending in waiting:
            if not pending.done.is_set():
                pending.error = LOST
                pending.done.set()
        try:
            self.sock.close()
        except OSError:
            pass


class Dispatcher:
    def __init__(self, on_warning: Callable[[str], None] | None = None) -> None:
        self._commands: dict[str, Command] = {}
        self._lock = threading.RLock()
        self.connections: list[Connection] = []
        self.on_warning = on_warning  # where a failed monitor is reported

    # ---- the table

    def define(self, name: str, function: Builtin | None, documentation: str) -> None:
        """One of the server's own commands (function None: a command only to be monitored)."""
        self._commands[name] = Command(name, documentation, function)

    def lookup(self, name: str) -> Command | None:
        with self._lock:
            return self._commands.get(name)

    def monitored(self, name: str) -> bool:
        """Whether evaluating `name` would reach anyone (so output nobody watches costs nothing)."""
        command = self._commands.get(name)
        return command is not None and any(command.monitors.values())

    def add(self, connection: Connection, name: Any, function: Any = None, documentation: Any = None,
            *_options: Any) -> list[Any]:
        if not isinstance(name, str) or not (function is None or isinstance(function, str)):
            raise CommandError(f"Invalid parameters when trying to add command specified with name {name!r} "
                               f"and function {function!r}")
        with self._lock:
            if name in self._commands:
                raise CommandError(f"Command {name!r} already exists in the table and cannot be added.")
            command = Command(name, documentation if isinstance(documentation, str) else "",
                              owner=connection, remote_name=function)
            self._commands[name] = command
            connection.commands.append(command)
        return [name]

    def remove(self, name: Any) -> list[Any]:
        with self._lock:
            command = self._commands.get(name) if isinstance(name, str) else None
            if command is None:
                raise CommandError(f"Command {name!r} not in the table and cannot be removed.")
            self._drop(command)
        return [name]

    def _drop(self, command: Command) -> None:
        del self._commands[command.name]
        for watched in command.monitoring:
            for kind in MONITOR_KINDS:
                if command in watched.monitors[kind]:
                    watched.monitors[kind].remove(command)
        for kind in MONITOR_KINDS:
            for monitor in command.monitors[kind]:
                if command in monitor.monitoring:
                    monitor.monitoring.remove(command)
        if command.owner is not None and command in command.owner.commands:
            command.owner.commands.remove(command)

    def monitor(self, original: Any, monitor: Any, when: Any = None) -> list[Any]:
        if not (isinstance(original, str) and isinstance(monitor, str)):
            raise CommandError(f"Invalid monitoring parameter both names must be strings but given "
                               f"{original!r} and {monitor!r}")
        if original == monitor:
            raise CommandError(f"Command cannot monitor itself in attempt to set monitor command for {original!r}")
        kind = when.lower() if isinstance(when, str) and when.lower() in ("before", "after") else "simple"
        with self._lock:
            watcher = self._commands.get(monitor)
            if watcher is None:
                raise CommandError(f"Command {monitor!r} does not exist thus it cannot monitor another command.")
            watched = self._commands.get(original)
            if watched is None:
                raise CommandError(f"Command {original!r} does not exist thus it cannot be monitored.")
            if watcher in watched.monitors[kind]:
                raise CommandError(f"Command {monitor!r} already on the {kind} list for command {original!r}.")
            watched.monitors[kind].append(watcher)
            watcher.monitoring.append(watched)
        return [monitor]

    def remove_monitor(self, original: Any, monitor: Any) -> list[Any]:
        with self._lock:
            watched = self._commands.get(original) if isinstance(original, str) else None
            if watched is None:
                raise CommandError(f"Command {original!r} does not exist so monitor {monitor!r} does not need "
                                   f"to be removed.")
            watcher = self._commands.get(monitor) if isinstance(monitor, str) else None
            if watcher is None:
                raise CommandError(f"Command {monitor!r} does not exist so it cannot be removed as a monitor "
                                   f"of {original!r}.")
            for kind in MONITOR_KINDS:
                if watcher in watched.monitors[kind]:
                    watched.monitors[kind].remove(watcher)
            if watched in watcher.monitoring:
                watcher.monitoring.remove(watched)
        return [monitor]

    def check(self, connection: Connection, name: Any) -> list[Any]:
        command = self.lookup(name) if isinstance(name, str) else None
        if command is None:
            return [None]
        return [True, command.owner is connection, command.documentation]

    def list_commands(self) -> list[Any]:
        with self._lock:
            return [[[c.name, c.documentation] for c in self._commands.values()]]

    def list_connections(self) -> list[Any]:
        with self._lock:
            own = sorted(c.name for c in self._commands.values() if c.owner is None)
            # (name, address, calls it has pending here, calls it is to answer, its commands)
            return [[[c.name, c.address, 0, c.waiting, sorted(cmd.name for cmd in c.commands)] for c in self.connections]
                    + [["internal ACT-R commands", "", -1, -1, own]]]

    def disconnected(self, connection: Connection) -> None:
        """A client went away: its commands go with it, as ACT-R's dispatcher removes them."""
        with self._lock:
            for command in list(connection.commands):
                if self._commands.get(command.name) is command:
                    self._drop(command)
            if connection in self.connections:
                self.connections.remove(connection)

    # ---- evaluation

    def evaluate(self, name: Any, model: str | None, params: list[Any], run: bool = True) -> list[Any]:
        """Call the command and its monitors; `run=False` only tells the monitors (the command
        was carried out already, inside the model)."""
        if not isinstance(name, str):
            raise CommandError(f"{name!r} given but command names must be strings.")
        command = self.lookup(name)
        if command is None:
            raise CommandError(f"Command {name!r} not found in the table and cannot be executed.")
        with self._lock:
            before, after, simple = (list(command.monitors[k]) for k in MONITOR_KINDS)
        for monitor in before:
            self._notify(monitor, command, model, [name, params, None, None])
        try:
            values = self._run(command, model, params) if run else [True]
        except CommandError as exc:
            for monitor in after:
                self._notify(monitor, command, model, [name, params, None, str(exc)])
            raise
        for monitor in after:
            self._notify(monitor, command, model, [name, params, True, values])
        for monitor in simple:
            self._notify(monitor, command, model, params)
        return values

    def _run(self, command: Command, model: str | None, params: list[Any]) -> list[Any]:
        if command.owner is not None:
            if command.remote_name is None:
                return [True]
            return command.owner.call(command.remote_name, model, params)
        if command.function is None:
            return [True]
        try:
            if command.signature is not None:
                command.signature.bind(*params)
        except TypeError as exc:
            raise CommandError(f"{command.name}: wrong parameters ({len(params)} given): {exc}") from None
        try:
            return command.function(*params)
        except CommandError:
            raise
        except Exception as exc:  # a command's own failure is its caller's error reply, never the server's
            raise CommandError(f"Error {exc} occurred while trying to evaluate command {command.name!r} "
                               f"with parameters {params!r}") from None

    def _notify(self, monitor: Command, command: Command, model: str | None, params: list[Any]) -> None:
        try:
            self._run(monitor, model, params)
        except CommandError as exc:
            if self.on_warning is not None:
                self.on_warning(f"Error while calling {monitor.name!r} as a monitor for {command.name!r}: {exc}")
