"""Every error the engine raises on purpose, under one root, so a caller catches one type.

Their messages are written for the model's author and start with the DSL `file:line` where
one is known; a fault report (runtime.engine.fault) prints them as they are and names the type
of any other exception.
"""
from __future__ import annotations


class EngineError(RuntimeError):
    """The root: a model could not be built or run as written."""


class ModelError(EngineError):
    """The tables cannot be run (bad command, unknown chunk …); the message names file:line."""


class ModuleError(EngineError):
    """A module was used in a way it does not support (unknown query, bad request …)."""


class BufferConfigError(EngineError):
    """A buffer that does not exist was named, or two modules claim the same one."""


class ParameterError(EngineError, ValueError):
    """An unknown parameter, or a value of the wrong kind; the message names the parameter."""


class ProductionError(EngineError):
    """A production failed at run time; the message starts with its DSL `file:line`.
    `production` names it when it is known (a fault report then says what failed alone)."""

    def __init__(self, message: str, production: str | None = None) -> None:
        super().__init__(message)
        self.production = production


class LispError(EngineError):
    """A form failed at run time; `form` names the operator (or `None` for a bad atom)."""

    def __init__(self, message: str, form: str | None = None) -> None:
        super().__init__(message)
        self.form = form
