"""`innerspeech run FILE`: compile any ACT-R model, run it, print its trace.

    innerspeech run model.lisp --word hello@0 --word world@1.5 --sgp :sound-decay-time=0.4
                    --time 30 --trace actr --seed 1

`--word` schedules word sounds as Lisp ACT-R's `new-word-sound` does; `--sgp` sets parameters
after the model's own `sgp` calls. Bad input is a one-line message and exit status 1 (2 for
a malformed option, see runtime/options.py), never a traceback.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import TextIO

import runtime.engine.audio  # noqa: F401  (registers the aural module)
import runtime.engine.speech  # noqa: F401  (registers the vocal module)
from runtime.engine.fault import fault_of
from runtime.engine.audio import Audio
from runtime.engine.errors import EngineError
from runtime.engine.model import Model
from runtime.engine.trace import ActrTextSink, JsonLinesSink
from runtime.options import UsageError, parse_sgp, parse_word  # the rules check them before main runs

DEFAULT_TIME_S = 600.0  # a model that never stops on its own still ends


def _fail(message: str, status: int = 1) -> int:
    print(f"innerspeech run: error: {message}", file=sys.stderr)
    return status


def main(args: argparse.Namespace, out: TextIO | None = None) -> int:
    out = out if out is not None else sys.stdout
    try:
        overrides = [parse_sgp(o) for o in args.sgp]
        words = [parse_word(w) for w in args.word]
    except UsageError as exc:  # only when called without runtime.options.validate
        return _fail(str(exc), 2)
    source = Path(args.source)

    from compiler.build import load_model
    from dsl.errors import DiagnosticError

    try:
        tables = load_model(source)
    except DiagnosticError as exc:
        print(exc.render(), file=sys.stderr)
        return 1
    except OSError as exc:
        return _fail(f"{source}: {exc.strerror or exc}")

    sink = JsonLinesSink(out) if args.trace == "json" else ActrTextSink(out)
    try:
        model = Model(tables, seed=args.seed if args.seed is not None else 0, sinks=[sink], sgp=overrides)
        if words:
            audio = model.find(Audio)
            if audio is None:
                return _fail("--word needs an aural module, and none is loaded")
            for word, onset in words:
                audio.new_word_sound(word, onset)
        model.run(args.time if args.time is not None else DEFAULT_TIME_S)
    except Exception as exc:
        out.flush()  # the trace so far stays printed
        fault = fault_of(exc)
        if fault is not None:  # mid-run: what was running, where and when
            print(f"innerspeech: {fault.message}", file=sys.stderr)
            return 1
        if isinstance(exc, EngineError):
            return _fail(str(exc))
        raise
    return 0
