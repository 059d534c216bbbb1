"""`innerspeech run DIR` (one trial of a domain, the dialogue printed as it happens) and
`innerspeech experiment DIR` (both blocks of its protocol, the JSON and the report)."""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Any

from compiler.build import load_model, write_atomic
from dsl.errors import DiagnosticError
from runtime.body.base import describe_moves
from runtime.engine.trace import ActrTextSink, JsonLinesSink, TraceSink
from runtime.experiment import experiment_json, run_blocks
from runtime.options import OptionError, check_domain
from runtime.partner import Heard
from runtime.scene_from_domain import DomainError, scene_spec
from runtime.trial import ROBOT_SPEECH, Line, TrialResult, TrialRunner, TrialSpec

_STYLE = {"inner": ("\x1b[3;33m", "  (thinks) "), "overt": ("\x1b[1;31m", "ROBOT:     "),
          "partner": ("\x1b[1;34m", "PARTNER:   "), "log": ("\x1b[2m", "  [log]    ")}


def _fail(message: str) -> int:
    print(f"innerspeech: {message}", file=sys.stderr)
    return 1


def _write_json(path: str, data: Any, kept: str = "") -> bool:
    """Write `data` as JSON to `path` and say so, or say why not (with what is kept elsewhere)."""
    try:
        write_atomic(Path(path), json.dumps(data, indent=1) + "\n")
    except OSError as error:
        _fail(f"cannot write {path}: {error.strerror or error}{kept}")
        return False
    print(f"wrote {path}")
    return True


def _load(args: argparse.Namespace) -> dict[str, Any]:
    """A domain has a scene; one without a model of its own runs on the shared one."""
    tables = load_model(args.source, getattr(args, "trials", None))
    if not tables.get("DOMAIN") or not tables["DOMAIN"].get("scene"):
        raise DomainError(f"{args.source}: not a domain (no scene, objects and protocol forms)")
    return tables


def open_domain(args: argparse.Namespace) -> dict[str, Any] | None:
    """The compiled domain, or None once every problem with it has been printed."""
    try:
        return _load(args)
    except DiagnosticError as error:
        print(error.render(), file=sys.stderr)
    except (DomainError, FileNotFoundError) as error:
        _fail(str(error))
    return None


def domain_options(args: argparse.Namespace, tables: dict[str, Any]) -> int:
    """0, or the exit status (2) once a value the domain has no place for (--context) is named;
    checked right after loading, before a body is made."""
    try:
        check_domain(args, tables)
    except OptionError as error:
        print(f"innerspeech: {error}", file=sys.stderr)
        return error.status
    return 0


def choose_context(tables: dict[str, Any], requested: str | None) -> str | None:
    """The context asked for (the first one when none is), or None after saying why not."""
    contexts = tables["DOMAIN"]["contexts"]
    if not contexts:
        _fail("the domain defines no context to run a trial in: a (context ...) form")
        return None
    context = (requested or next(iter(contexts))).upper()
    if context not in contexts:  # only when called without runtime.options.check_domain
        _fail(f"--context: must be one of the domain's contexts {', '.join(sorted(contexts))}, not {requested!r}")
        return None
    return context


def printer(colour: bool):
    def show(line: Line) -> None:
        style, label = _STYLE[line.kind]
        text = f"{line.t:8.2f}  {label}{line.text}"
        print(f"{style}{text}\x1b[0m" if colour else text, flush=True)
    return show


def show_action(action: dict[str, Any]) -> None:
    outcome = "done" if action["executed"] else f"refused: {action['reason']}"
    print(f"{action['t']:8.2f}  ACTION:    {action['verb']} {action['object']} {action['target'] or ''} "
          f"({action['arm'] or 'no'} arm{describe_moves(action.get('base_moves') or [])}, {action['duration_s']:.2f} s) "
          f"{outcome}", flush=True)


def make_runner(tables: dict[str, Any], args: argparse.Namespace, **live) -> TrialRunner:
    measure = None
    if getattr(args, "measured_speech", False):
        from runtime.voice.tts import VOICES, measured_duration

        def measure(text: str, style: str) -> float:
            return measured_duration(text, VOICES["overt" if style == "SPEAK" else "inner"])
    return TrialRunner(tables, scene_spec(tables["DOMAIN"]), mode=args.mode, seed=args.seed or 0,
                       measure_speech=measure, **live)


def _voiced(show, args: argparse.Namespace):
    """`show`, and the robot's sentences spoken (and written to --audio-out) when asked."""
    if not (args.audio_out or args.voice):
        return show
    from pathlib import Path

    from runtime.voice.speaker import Speaker

    speaker = Speaker(out_dir=Path(args.audio_out) if args.audio_out else None)

    def show_and_say(line: Line) -> None:
        show(line)
        if line.kind in ROBOT_SPEECH:
            speaker.say(line.text, line.kind, line.t)
    return show_and_say


def heard(tables: dict[str, Any], text: str, confidence: float) -> Heard:
    """A hearing as the robot takes it: unclear below the domain's (robot :hearing-threshold)."""
    from runtime.voice.stt import DEFAULT_CONFIDENCE_THRESHOLD

    threshold = tables["DOMAIN"]["robot"].get("hearing-threshold", DEFAULT_CONFIDENCE_THRESHOLD)
    return Heard(text, confidence < threshold)


def _heard(args: argparse.Namespace, tables: dict[str, Any]) -> Heard | None:
    """The partner's (first) command: --say, or what the recogniser hears in --hear (and how sure)."""
    if args.say:
        return Heard(args.say[0])
    from runtime.voice import VoiceError
    from runtime.voice.hear import domain_grammar
    from runtime.voice.stt import hear_file

    try:
        hearing = hear_file(args.hear, domain_grammar(tables))
    except VoiceError as error:
        _fail(str(error))
        return None
    print(f"heard in {args.hear}: {hearing.text!r} (confidence {hearing.confidence:.2f})")
    return heard(tables, hearing.text, hearing.confidence) if hearing.text else None


def open_in_context(args: argparse.Namespace) -> tuple[dict[str, Any], str] | int:
    """The domain's tables and the context the command runs in, or the exit status after
    saying what is wrong (the domain, an option that needs it, the context)."""
    tables = open_domain(args)  # the options are checked (runtime.options); --context needs the domain
    if tables is None:
        return 1
    status = domain_options(args, tables)
    if status:
        return status
    context = choose_context(tables, args.context)
    if not context:
        return 1
    return tables, context


def run_domain(args: argparse.Namespace) -> int:
    opened = open_in_context(args)
    if isinstance(opened, int):
        return opened
    tables, context = opened
    command = _heard(args, tables)
    if command is None:
        return 1
    spec = TrialSpec(0, context, command.text, tuple(args.reply), None, command.unclear)
    runner = make_runner(tables, args, live=_voiced(printer(sys.stdout.isatty()), args), live_action=show_action)
    body = runner.new_body()
    if args.gif:
        body.start_recording()
    sinks: tuple[TraceSink, ...] = ()
    if args.trace:
        sinks = (JsonLinesSink(sys.stdout) if args.trace == "json" else ActrTextSink(sys.stdout),)
    try:
        if args.say and len(args.say) > 1:
            results = _session(runner, context, args, body, sinks)
        else:
            results = [runner.run(spec, inner_speech=not args.no_inner_speech, sinks=sinks, body=body)]
    except DomainError as error:
        return _fail(str(error))
    for result in results:
        print(f"\n{'success' if result.success else 'failure'}: {result.verdict.task} — {result.verdict.reason}")
        print(f"t_e {result.te_ms} ms, t_d {result.td_ms} ms, transparent: {result.transparent}")
    if args.gif:
        frames = body.record_gif(args.gif, result.end_s)
        print(f"wrote {args.gif} ({frames} frames)")
    if args.png:
        body.snapshot_png(args.png)
        print(f"wrote {args.png}")
    if args.json:
        written = results[0].to_json() if len(results) == 1 else {"session": [r.to_json() for r in results]}
        Path(args.json).write_text(json.dumps(written, indent=1) + "\n", encoding="utf-8")
    interrupted = next((r for r in results if r.interrupted), None)
    if interrupted is not None:
        return _fail(f"the trial was interrupted: {interrupted.error}")
    return 0


def _session(runner: TrialRunner, context: str, args: argparse.Namespace, body, sinks) -> list[TrialResult]:
    """Each --say in turn, in one world and one mind (runtime.session); the --reply answers
    the robot's questions in order, whichever command it asks them in."""
    from runtime.partner import protocol_answers
    from runtime.session import Session

    session = Session(runner, context, inner_speech=not args.no_inner_speech, sinks=sinks, body=body)
    answer = protocol_answers(tuple(args.reply))
    for say in args.say:
        if any(result.interrupted for result in session.say(say, answer)):
            break
    return session.results


def experiment(args: argparse.Namespace) -> int:
    """Both blocks; every finished trial journaled at once (see runtime.experiment.Journal),
    so that Ctrl-C or a failure loses nothing and `--resume` runs only what is missing."""
    from runtime.experiment import Journal, JournalError, journal_path

    tables = open_domain(args)
    if tables is None:
        return 1
    trials = [TrialSpec.from_domain(t) for t in tables["DOMAIN"]["trials"]]
    if not trials:
        return _fail(f"{args.source}: the protocol has no trials")
    seed, total = args.seed or 0, 2 * len(trials)
    journal = Journal(journal_path(args.json, args.report, args.source),
                      {"domain": str(args.source), "source_hash": tables["SOURCE_HASH"], "seed": seed,
                       "mode": args.mode, "trials": [t.id for t in trials]})
    resume = getattr(args, "resume", False)
    if resume and not journal.path.exists():
        print(f"innerspeech: no journal at {journal.path}; running every trial", file=sys.stderr)
    try:
        done = journal.open(resume)
    except JournalError as error:
        return _fail(str(error))
    if done:
        print(f"resuming from {journal.path}: {len(done)} of {total} trials done", file=sys.stderr, flush=True)
    runner = make_runner(tables, args)
    started = time.perf_counter()
    finished = [len(done)]

    def record(key, result) -> None:
        journal.add(key, result)
        finished[0] += 1

    def progress(inner: bool, i: int, n: int, result) -> None:
        block = "with inner speech" if inner else "without inner speech"
        outcome = f"interrupted: {result.error}" if result.interrupted else \
            "success" if result.success else "failure"
        print(f"[{time.perf_counter() - started:6.1f} s] {block}: trial {result.spec.id} ({i}/{n}) {outcome}",
              file=sys.stderr, flush=True)

    try:
        blocks = run_blocks(runner, trials, progress, done=done, finished=record)
    except DomainError as error:
        return _fail(str(error))
    except JournalError as error:
        return _fail(f"{error}; the {finished[0]} trials finished before are in it: rerun with --resume "
                     f"once it can be written")
    except KeyboardInterrupt:
        print(f"\ninnerspeech: interrupted after {finished[0]} of {total} trials; rerun with --resume to finish "
              f"(journal: {journal.path})", file=sys.stderr)
        return 130
    finally:
        journal.close()
    for block in blocks:
        print(f"{'with' if block.inner_speech else 'without'} inner speech: N {block.n}  Ts {block.ts}  "
              f"RI {block.ri:.3f}  t_d {block.td_mean_ms / 1000:.1f} s  t_e {block.te_mean_ms / 1000:.1f} s  "
              f"tr {block.tr_true}")
    interrupted = sum(r.interrupted for block in blocks for r in block.results)
    if interrupted:
        print(f"{interrupted} trials were interrupted by a fault (\"interrupted\": true in the JSON)")
    kept = f"; every trial is in the journal {journal.path}: rerun with --resume to write it again"
    if args.json and not _write_json(args.json, experiment_json(blocks), kept):
        return 1
    if args.report:
        from runtime.report import write_report

        settings = (f"Domain `{args.source}`, {len(trials)} trials per block, seed {seed}, "
                    f"{args.mode} execution.")
        try:
            path = write_report(blocks, tables["DOMAIN"], Path(args.report), settings)
        except OSError as error:
            return _fail(f"cannot write the report in {args.report}: {error.strerror or error}{kept}")
        print(f"wrote {path}")
    return 0


def sessions(args: argparse.Namespace) -> int:
    """The protocol's sessions with inner speech and without (runtime.session_report)."""
    from runtime.session_report import run_sessions, sessions_json, write_session_report

    tables = open_domain(args)
    if tables is None:
        return 1
    if not tables["DOMAIN"]["sessions"]:
        return _fail(f"{args.source}: the protocol has no sessions: a (session N :context ID (command \"...\") ...) form")
    runner = make_runner(tables, args)
    try:
        runs = run_sessions(runner)
    except DomainError as error:
        return _fail(str(error))
    for run in runs:
        for block in run.blocks:
            first, again = run.first_and_again(block.inner_speech)
            print(f"session {run.session['id']} {'with' if block.inner_speech else 'without'} inner speech: "
                  f"N {block.n}  Ts {block.ts}  t_d {block.td_mean_ms / 1000:.1f} s  t_e {block.te_mean_ms / 1000:.1f} s"
                  f"  questions {' '.join(map(str, run.questions(block.inner_speech)))}"
                  f"  (per command {first:.2f} asked first, {again:.2f} asked again)")
    if args.json and not _write_json(args.json, sessions_json(runs)):
        return 1
    if args.report:
        settings = (f"Domain `{args.source}`, seed {args.seed or 0}, {args.mode} execution "
                    f"(`innerspeech sessions {args.source} --seed {args.seed or 0} --mode {args.mode} --report DIR`).")
        try:
            path = write_session_report(runs, Path(args.report), settings)
        except OSError as error:
            return _fail(f"cannot write the report in {args.report}: {error.strerror or error}")
        print(f"wrote {path}")
    return 0
