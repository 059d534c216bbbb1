"""A small client of ACT-R's remote interface, written from its documentation (ACT-R's
docs/remote.pdf and the comments of framework/dispatcher.lisp), not from its Python client.

Messages are JSON objects ended by ASCII 4. The client sends `{"method", "params", "id"}` and
reads `{"result", "error", "id"}`; the server may send it `evaluate` requests for the commands
it added, which it answers the same way. A reader thread sorts the two apart.
"""
from __future__ import annotations

import json
import socket
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from runtime.serve.server import Server, make_server

END = b"\x04"


class RemoteError(RuntimeError):
    pass


class Client:
    def __init__(self, host: str, port: int, timeout: float = 30.0) -> None:
        self.sock = socket.create_connection((host, port), timeout=timeout)
        self.sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        self.timeout = timeout
        self.functions: dict[str, Callable[..., Any]] = {}
        self.replies: dict[Any, dict] = {}
        self.unmatched: list[dict] = []  # replies with an id this client never used
        self._cv = threading.Condition()
        self._send_lock = threading.Lock()
        self._next = 0
        self.closed = False
        self._reader = threading.Thread(target=self._read, daemon=True)
        self._reader.start()

    # ---- the wire

    def send_raw(self, data: bytes) -> None:
        with self._send_lock:
            self.sock.sendall(data)

    def _answer(self, message: dict) -> None:
        try:
            self._send(message)
        except OSError:
            pass  # this client was closed while its command ran: nobody is left to answer

    def _send(self, message: dict) -> None:
        self.send_raw(json.dumps(message).encode("utf-8") + END)

    def _read(self) -> None:
        buffer = b""
        try:
            while True:
                data = self.sock.recv(65536)
                if not data:
                    break
                buffer += data
                while END in buffer:
                    raw, buffer = buffer.split(END, 1)
                    self._dispatch(json.loads(raw.decode("utf-8")))
        except OSError:
            pass
        finally:
            with self._cv:
                self.closed = True
                self._cv.notify_all()

    def _dispatch(self, message: dict) -> None:
        if "method" in message:
            threading.Thread(target=self._serve, args=(message,), daemon=True).start()
            return
        with self._cv:
            if message.get("id") in self.replies:
                self.replies[message["id"]] = message
            else:
                self.unmatched.append(message)
            self._cv.notify_all()

    def _serve(self, message: dict) -> None:
        """An evaluate request from the server: params are [function, model, args...]."""
        function, _model, *args = message["params"]
        try:
            value = self.functions[function](*args)
        except Exception as exc:  # the server gets the error, as the protocol says
            self._answer({"result": None, "error": {"message": f"{type(exc).__name__}: {exc}"}, "id": message["id"]})
            return
        self._answer({"result": [value], "error": None, "id": message["id"]})

    # ---- requests

    def request(self, method: str, *params: Any) -> dict:
        """Send a request and wait for its reply (the whole reply message)."""
        with self._cv:
            self._next += 1
            id = self._next
            self.replies[id] = None
        self._send({"method": method, "params": list(params), "id": id})
        with self._cv:
            if not self._cv.wait_for(lambda: self.replies[id] is not None or self.closed, self.timeout):
                raise TimeoutError(f"no reply to {method} {params!r}")
            reply = self.replies.pop(id)
        if reply is None:
            raise RemoteError("the connection closed")
        return reply

    def call(self, method: str, *params: Any) -> list[Any]:
        reply = self.request(method, *params)
        if reply["error"] is not None:
            raise RemoteError(reply["error"]["message"])
        return reply["result"]

    def evaluate(self, command: str, *params: Any) -> list[Any]:
        return self.call("evaluate", command, None, *params)

    def add_command(self, name: str, function: Callable[..., Any]) -> None:
        self.functions[name] = function
        self.call("add", name, name, f"{name}, a test client's command", True)

    def close(self) -> None:
        try:
            self.sock.shutdown(socket.SHUT_RDWR)
        except OSError:
            pass
        self.sock.close()


@contextmanager
def serving(source: Path | None = None, root: Path | None = None) -> Iterator[Server]:
    """`innerspeech serve` on a free local port in a thread of this process (Server.in_background)."""
    server = make_server(source, "127.0.0.1", 0, root, 0)
    with server.in_background():
        yield server
