"""The wire of ACT-R's dispatcher protocol: each message is one JSON object ended by ASCII 4.

A request is `{"method": M, "params": [...], "id": ID}`; its answer is
`{"result": [...], "error": null, "id": ID}` or `{"result": null, "error": {"message": TEXT},
"id": ID}`. Both ends send requests (the server calls the commands a client added).
"""
from __future__ import annotations

import json
from dataclasses import dataclass
from typing import Any

END = b"\x04"
MAX_MESSAGE = 16 * 1024 * 1024  # a message longer than this is refused, not buffered forever
METHODS = ("add", "remove", "evaluate", "monitor", "remove-monitor", "check", "list-commands", "set-name",
           "list-connections")


class ProtocolError(ValueError):
    """A message that is not a request or a result; `id` is the request's when it had one."""

    def __init__(self, message: str, id: Any = None) -> None:
        super().__init__(message)
        self.id = id


@dataclass(frozen=True)
class Request:
    method: str
    params: list[Any]
    id: Any


@dataclass(frozen=True)
class Result:
    id: Any
    result: list[Any] | None
    error: str | None


def encode(message: dict[str, Any]) -> bytes:
    return json.dumps(message, allow_nan=False).encode("utf-8") + END


def result(id: Any, values: list[Any]) -> bytes:
    return encode({"result": values, "error": None, "id": id})


def error(id: Any, message: str) -> bytes:
    return encode({"result": None, "error": {"message": message}, "id": id})


def request(method: str, params: list[Any], id: Any) -> bytes:
    return encode({"method": method, "params": params, "id": id})


def decode(data: bytes) -> Request | Result:
    """One message (without its ASCII 4); ProtocolError says what is wrong with a bad one."""
    try:
        message = json.loads(data.decode("utf-8"))
    except UnicodeDecodeError as exc:
        raise ProtocolError(f"the message is not UTF-8: {exc.reason} at byte {exc.start}") from None
    except json.JSONDecodeError as exc:
        raise ProtocolError(f"the message is not JSON: {exc.msg} at character {exc.pos}") from None
    except RecursionError:
        raise ProtocolError("the message nests too deeply") from None
    if not isinstance(message, dict):
        raise ProtocolError(f"a message is a JSON object, not {type(message).__name__}")
    id = message.get("id")
    if "method" in message:
        method, params = message["method"], message.get("params", [])
        if "id" not in message:
            raise ProtocolError("a request needs an id")
        if not isinstance(method, str):
            raise ProtocolError(f"the method must be a string, not {json.dumps(method)}", id)
        if params is None:
            params = []
        if not isinstance(params, list):
            raise ProtocolError(f"the params of {method} must be a list", id)
        return Request(method, params, id)
    if "result" in message and "id" in message:
        problem = message.get("error")
        if problem is None:
            values = message["result"]
            return Result(id, values if isinstance(values, list) else [values], None)
        text = problem.get("message") if isinstance(problem, dict) else problem
        return Result(id, None, str(text) if text is not None else "No error messages received.")
    raise ProtocolError("a message is a request (method, params, id) or a result (result, error, id)", id)


class Framer:
    """Splits the bytes of a stream into messages at each ASCII 4."""

    def __init__(self) -> None:
        self._buffer = bytearray()

    def feed(self, data: bytes) -> list[bytes]:
        self._buffer += data
        messages = []
        while True:
            end = self._buffer.find(END)
            if end < 0:
                break
            messages.append(bytes(self._buffer[:end]))
            del self._buffer[:end + 1]
        if len(self._buffer) > MAX_MESSAGE:
            self._buffer.clear()
            raise ProtocolError(f"a message longer than {MAX_MESSAGE} bytes without its end (ASCII 4)")
        return messages
