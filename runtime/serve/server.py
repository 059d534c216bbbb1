"""`innerspeech serve [FILE|DIR] [--port 2650] [--host 127.0.0.1] [--root ACT-R-FOLDER]`.

A TCP server speaking ACT-R 7's dispatcher protocol, so ACT-R's own Python client (actr.py) and
the scripts written for it drive this engine. Like ACT-R it writes its address and port to
`~/act-r-address.txt` and `~/act-r-port-num.txt` for clients to find. Several clients may be
connected; a client that goes away takes its commands with it and the server keeps serving;
a message that cannot be understood gets an error reply. Ctrl-C stops the server.
"""
from __future__ import annotations

import argparse
import socket
import sys
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TextIO

from runtime.serve import protocol
from runtime.serve.commands import Session, define_all
from runtime.serve.dispatcher import CommandError, Connection, Dispatcher

INVALID_METHOD = ("Invalid method {!r}. Only add, remove, evaluate, monitor, remove-monitor, check, set-name, "
                  "list-connections, and list-commands are allowed.")


@dataclass
class Server:
    session: Session
    host: str = "127.0.0.1"
    port: int = 2650
    log: TextIO | None = None
    _listener: socket.socket | None = None

    @property
    def dispatcher(self) -> Dispatcher:
        return self.session.dispatcher

    def bind(self) -> int:
        """Listen on host:port (0: a free port); the port actually used."""
        listener = socket.create_server((self.host, self.port))
        self._listener = listener
        self.port = listener.getsockname()[1]
        return self.port

    def write_address_files(self, home: Path) -> None:
        """ACT-R's ~/act-r-address.txt and ~/act-r-port-num.txt, where actr.py looks first."""
        (home / "act-r-address.txt").write_text(self.host)
        (home / "act-r-port-num.txt").write_text(str(self.port))

    @contextmanager
    def in_background(self) -> Iterator[int]:
        """Bind and serve from a thread of this process until the block ends (a server beside a
        notebook's or a test's client); yields the port it listens on."""
        port = self.bind()
        thread = threading.Thread(target=self.serve_forever, daemon=True)
        thread.start()
        try:
            yield port
        finally:
            self.shutdown()
            thread.join(5)

    def serve_forever(self) -> None:
        assert self._listener is not None, "bind() first"
        while True:
            try:
                sock, peer = self._listener.accept()
            except OSError:
                return  # closed by shutdown()
            sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
            connection = Connection(sock, f"{peer[0]}:{peer[1]}")
            self.dispatcher.connections.append(connection)
            self._say(f"connection from {connection.address}")
            threading.Thread(target=self._read, args=(connection,), daemon=True).start()

    def shutdown(self) -> None:
        if self._listener is not None:
            try:
                self._listener.shutdown(socket.SHUT_RDWR)  # wakes the accept() of serve_forever
            except OSError:
                pass
            self._listener.close()
        for connection in list(self.dispatcher.connections):
            connection.close()

    def _say(self, text: str) -> None:
        if self.log is not None:
            print(f"innerspeech serve: {text}", file=self.log, flush=True)

    # ---- one connection

    def _read(self, connection: Connection) -> None:
        framer = protocol.Framer()
        try:
            while True:
                try:
                    data = connection.sock.recv(65536)
                except OSError:
                    break
                if not data:
                    break
                try:
                    messages = framer.feed(data)
                except protocol.ProtocolError as exc:
                    connection.send(protocol.error(None, str(exc)))
                    continue
                for message in messages:
                    self._received(connection, message)
        finally:
            connection.close()
            self.dispatcher.disconnected(connection)
            self._say(f"{connection.name or connection.address} disconnected")

    def _received(self, connection: Connection, data: bytes) -> None:
        try:
            message = protocol.decode(data)
        except protocol.ProtocolError as exc:
            connection.send(protocol.error(exc.id, str(exc)))
            return
        if isinstance(message, protocol.Result):
            if not connection.answered(message):
                connection.send(protocol.error(message.id, f"a result for id {message.id!r}, which no call "
                                                           f"is waiting for"))
            return
        # its own thread: a command may wait for this very client's callback
        threading.Thread(target=self._handle, args=(connection, message), daemon=True).start()

    def _handle(self, connection: Connection, request: protocol.Request) -> None:
        try:
            values = self._method(connection, request)
        except CommandError as exc:
            connection.send(protocol.error(request.id, str(exc)))
            return
        try:
            connection.send(protocol.result(request.id, values))
        except (TypeError, ValueError) as exc:
            connection.send(protocol.error(request.id, f"Could not convert result {values!r} to JSON: {exc}"))

    def _method(self, connection: Connection, request: protocol.Request) -> list[Any]:
        method, params, d = request.method.lower(), request.params, self.dispatcher
        if method not in protocol.METHODS:
            raise CommandError(INVALID_METHOD.format(request.method))
        shape = _SHAPES[method]
        if not shape(params):
            raise CommandError(f"Invalid form for {request.method!r} method: params {params!r}")
        if method == "evaluate":
            return d.evaluate(params[0], params[1] if len(params) > 1 and isinstance(params[1], str) else None,
                              params[2:])
        if method == "add":
            return d.add(connection, *params)
        if method == "remove":
            return d.remove(params[0])
        if method == "monitor":
            return d.monitor(*params[:3])
        if method == "remove-monitor":
            return d.remove_monitor(*params)
        if method == "check":
            return d.check(connection, params[0])
        if method == "set-name":
            connection.name = params[0]
            return [params[0]]
        if method == "list-commands":
            return d.list_commands()
        return d.list_connections()


def _strings(params: list[Any], n: int) -> bool:
    return all(isinstance(p, str) for p in params[:n])


# What each method's params must look like, as dispatcher.lisp checks them.
_SHAPES = {
    "add": lambda p: len(p) >= 2 and _strings(p, 1) and (p[1] is None or isinstance(p[1], str)),
    "remove": lambda p: len(p) == 1 and _strings(p, 1),
    "evaluate": lambda p: len(p) >= 1 and _strings(p, 1),
    "monitor": lambda p: len(p) >= 2 and _strings(p, 2),
    "remove-monitor": lambda p: len(p) == 2 and _strings(p, 2),
    "check": lambda p: len(p) == 1 and _strings(p, 1),
    "set-name": lambda p: len(p) == 1 and _strings(p, 1),
    "list-commands": lambda p: not p,
    "list-connections": lambda p: not p,
}


def make_server(source: Path | None, host: str, port: int, root: Path | None, seed: int,
                log: TextIO | None = None, mode: str = "kinematic") -> Server:
    """A server with ACT-R's commands defined and, when `source` is given, its model loaded;
    a domain directory also gets the commands of runtime.serve.domain (trials in the body)."""
    from compiler.build import load_model

    session = Session(Dispatcher(), load_model, root=root, seed=seed)
    session.dispatcher.on_warning = session.warn
    define_all(session.dispatcher, session)
    if source is not None and source.is_dir():
        from dsl.errors import DiagnosticError
        from runtime.serve.domain import define_domain

        try:
            tables = load_model(source)
        except DiagnosticError as exc:
            raise CommandError(exc.render()) from None
        if not (tables.get("DOMAIN") or {}).get("scene"):
            raise CommandError(f"{source}: not a domain (no scene, objects and protocol forms)")
        define_domain(session.dispatcher, tables, mode, seed)
    if source is not None:
        session.load_model(str(source))
    return Server(session, host, port, log)


def main(args: argparse.Namespace) -> int:
    try:
        server = make_server(Path(args.source) if args.source else None, args.host, args.port,
                             Path(args.root) if args.root else None, args.seed or 0, log=sys.stderr)
    except CommandError as exc:
        print(f"innerspeech serve: {exc}", file=sys.stderr)
        return 1
    try:
        port = server.bind()
    except OSError as exc:
        print(f"innerspeech serve: cannot listen on {args.host}:{args.port}: {exc.strerror or exc}", file=sys.stderr)
        return 1
    try:
        server.write_address_files(Path.home())
    except OSError as exc:
        print(f"innerspeech serve: cannot write the address files in {Path.home()}: {exc.strerror or exc}",
              file=sys.stderr)
    print(f"innerspeech serve: ACT-R dispatcher on {server.host}:{port}", file=sys.stderr, flush=True)
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        pass
    finally:
        server.shutdown()
    return 0
