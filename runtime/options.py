"""Every command-line value, checked before any work starts: one table, option → rule.

`validate(args)` runs once, right after argparse, before anything is compiled or a body
opened. Each rule takes the value as typed and returns the value the command uses (a
number for --time and --seed), or raises `Invalid` with what the option accepts; the message
names the option, the valid range or choices and the value:

    innerspeech: --time: must be a positive number of seconds, not -5

and the exit status is 2, as for argparse's own usage errors. A path given as the command's
source that does not exist is the one exception: status 1 with the message the compiler
gives (`innerspeech: x.lisp: no such file or directory`), as before.

One value can only be checked against the compiled domain: --context. `check_domain(args,
tables)` runs those rules right after the domain is loaded, before a body exists.

A value given to a command that has no use for it (`run FILE --say ...`, `run DIR --time 5`)
is a usage error too, rather than silently ignored.
"""
from __future__ import annotations

import argparse
import errno
import ipaddress
import math
import os
import stat
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from difflib import get_close_matches
from pathlib import Path
from typing import Any

RUN_FILE, RUN_DIR = "run FILE", "run DIR"
SEED_LIMIT = 2 ** 32  # numpy's and PyBullet's generators take 32-bit seeds
MODES = ("kinematic", "dynamic")
TRACES = ("actr", "json")


class OptionError(ValueError):
    """A value on the command line that the command cannot take (`status` is the exit status)."""

    def __init__(self, option: str, message: str, status: int = 2) -> None:
        super().__init__(f"{option}: {message}")
        self.option, self.status = option, status


class Invalid(ValueError):
    """Raised by a rule: the text after `OPTION: `."""


class Missing(Invalid):
    """The command's source does not exist (exit status 1, as the compiler has always said)."""


def shown(text: str, limit: int = 100) -> str:
    """A value as the user typed it, quoted when it would otherwise be invisible or ambiguous,
    cut in the middle when very long."""
    if len(text) > limit:
        text = f"{text[:limit // 2]}…{text[-limit // 2:]}"
    return text if text and text.isprintable() and not any(c.isspace() or c in "'\"" for c in text) else repr(text)


# ---------------------------------------------------------------------------------- values

def _positive(text: str, what: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not (math.isfinite(value) and value > 0):
        raise Invalid(f"must be {what}, not {shown(text)}")
    return value


def seconds(text: str) -> float:
    return _positive(text, "a positive number of seconds")


def factor(text: str) -> float:
    return _positive(text, "a positive number (1 is real time, 10 ten times faster)")


def seed(text: str) -> int:
    try:
        value = int(text, 10)
    except ValueError:
        value = -1
    if not 0 <= value < SEED_LIMIT:
        raise Invalid(f"must be an integer from 0 to {SEED_LIMIT - 1}, not {shown(text)}")
    return value


def port(text: str) -> int:
    try:
        value = int(text, 10)
    except ValueError:
        value = -1
    if not 0 <= value <= 65535:
        raise Invalid(f"must be a TCP port from 0 (any free one) to 65535, not {shown(text)}")
    return value


def host(text: str) -> str:
    try:
        ipaddress.ip_address(text)
    except ValueError:
        raise Invalid(f"must be an IP address to listen on, such as 127.0.0.1, not {shown(text)}") from None
    return text


def existing_dir(text: str) -> str:
    kind = _kind(Path(text))
    if kind != "dir":
        raise Invalid(f"must be an existing folder, not {shown(text)} ({_NOT.get(kind, 'a file')})")
    return text


def choice(*choices: str) -> Callable[[str], str]:
    def check(text: str) -> str:
        if text not in choices:
            raise Invalid(f"must be {' or '.join(choices)}, not {shown(text)}")
        return text
    return check


def words(what: str) -> Callable[[str], str]:
    def check(text: str) -> str:
        if not text.strip():
            raise Invalid(f"must be {what}, not {shown(text)}")
        return text
    return check


class UsageError(ValueError):
    """A value of --sgp or --word that cannot be read (kept for runtime.run's callers)."""


def parse_value(text: str) -> Any:
    """A parameter value written on the command line, read as a Lisp atom (the tables' encoding)."""
    if len(text) >= 2 and text[0] == text[-1] == '"':
        return ("str", text[1:-1])
    upper = text.upper()
    if upper == "T":
        return True
    if upper == "NIL":
        return None
    for kind in (int, float):
        try:
            value = kind(text)
        except ValueError:
            continue
        if not math.isfinite(value):
            raise UsageError(f"--sgp: cannot read the value {shown(text)}: a number must be finite")
        return value
    if not text or any(c.isspace() or c in "()'\";" for c in text):
        raise UsageError(f"--sgp: cannot read the value {shown(text)}: expected a number, T, NIL, a symbol "
                         f"or a \"string\"")
    return upper


def parse_sgp(option: str) -> tuple[str, Any]:
    name, sep, value = option.partition("=")
    if not sep or not name.startswith(":") or len(name) < 2:
        raise UsageError(f"--sgp: must be :NAME=VALUE (e.g. :lf=0.5), not {shown(option)}")
    return name.upper(), parse_value(value)


def parse_word(option: str) -> tuple[str, float]:
    word, sep, onset = option.rpartition("@")
    if not sep or not word.strip():
        raise UsageError(f"--word: must be WORD@ONSET (e.g. hello@1.5), not {shown(option)}")
    try:
        t = float(onset)
    except ValueError:
        t = math.nan
    if not (math.isfinite(t) and t >= 0):
        raise UsageError(f"--word: the onset must be a non-negative number of seconds, not {shown(onset)} "
                         f"(in {shown(option)})")
    return word, t


def _reread(parse: Callable[[str], Any]) -> Callable[[str], str]:
    """A rule from one of the parsers above: the text stays as typed, the command parses it."""
    def check(text: str) -> str:
        try:
            parse(text)
        except UsageError as error:
            raise Invalid(str(error).split(": ", 1)[1]) from None
        return text
    return check


# The parameters a model run by `run FILE` has: the core ones and those of every module the
# runner registers, with what each accepts in words (the checks without a name in the table).
_WHAT = {":CHAR-PER-SYLLABLE": "a positive number", ":UNSTUFF-AURAL-LOCATION": "T, NIL or a non-negative number"}


def known_parameters() -> dict[str, Any]:
    import runtime.engine.audio  # noqa: F401  (registers the aural module, as runtime.run does)
    import runtime.engine.speech  # noqa: F401  (registers the vocal module)
    from runtime.engine.declarative import Declarative
    from runtime.engine.goal import Goal
    from runtime.engine.imaginal import Imaginal
    from runtime.engine.module import Module, registered_modules
    from runtime.engine.params import CORE
    from runtime.engine.procedural import Procedural

    # The built-in modules' classes, and instances of the registered ones: both give `parameters`.
    modules: list[type[Module] | Module] = [Goal, Imaginal, Declarative, Procedural, *registered_modules()]
    return {p.name: p for p in (*CORE, *(p for m in modules for p in m.parameters))}


def sgp(text: str) -> str:
    from runtime.engine import params

    _reread(parse_sgp)(text)
    name, value = parse_sgp(text)
    known = known_parameters()
    parameter = known.get(name)
    if parameter is None:
        close = get_close_matches(name, known, n=3)
        hint = f"did you mean {' or '.join(close)}? " if close else ""
        raise Invalid(f"unknown parameter {name} ({hint}the parameters are {', '.join(sorted(known))})")
    if not parameter.check(value):
        what = params._WHAT.get(parameter.check) or _WHAT.get(name, "a valid value")
        raise Invalid(f"parameter {name} must be {what}, not {params._show(value)}")
    return text


def positive(what: str) -> Callable[[str], int]:
    def check(text: str) -> int:
        try:
            value = int(text, 10)
        except ValueError:
            value = 0
        if value < 1:
            raise Invalid(f"must be a positive integer ({what}), not {shown(text)}")
        return value
    return check


def grid(text: str) -> str:
    from runtime.sweep_design import GridError, read_grid

    try:
        read_grid(text)
    except GridError as error:
        raise Invalid(str(error)) from None
    return text


# ---------------------------------------------------------------------------------- paths

class Unusable(Invalid):
    """The system cannot even look at the path (a name too long, a NUL byte, no permission)."""


def _kind(path: Path) -> str | None:
    """"dir", "file", "other" (a device, a FIFO ...) or None when nothing is there."""
    try:
        mode = path.stat().st_mode
    except ValueError:  # an embedded NUL byte
        raise Unusable("the name holds a NUL byte") from None
    except OSError as error:
        if error.errno in (errno.ENOENT, errno.ENOTDIR):
            return None
        raise Unusable(os.strerror(error.errno).lower() if error.errno else str(error)) from None
    return "dir" if stat.S_ISDIR(mode) else "file" if stat.S_ISREG(mode) else "other"


_NOT = {"dir": "a directory", "other": "not a regular file", None: "no such file"}


def source(text: str) -> str:
    if _kind(Path(text)) is None:
        raise Missing("no such file or directory")
    return text


def domain_dir(text: str) -> str:
    if _kind(Path(source(text))) != "dir":
        raise Invalid(f"must be a domain directory, not the file {shown(text)}")
    return text


def wav(text: str) -> str:
    import wave

    kind = _kind(Path(text))
    if kind != "file":
        raise Invalid(f"must be a 16-bit PCM WAV file, not {shown(text)} ({_NOT[kind]})")
    try:
        with wave.open(text, "rb") as audio:
            width = audio.getsampwidth()
    except OSError as error:
        raise Invalid(f"must be a readable 16-bit PCM WAV file, not {shown(text)} ({error.strerror or error})") \
            from None
    except (wave.Error, EOFError) as error:
        raise Invalid(f"must be a 16-bit PCM WAV file, not {shown(text)} (not a WAV file: {error})") from None
    if width != 2:
        raise Invalid(f"must be a 16-bit PCM WAV file, not {shown(text)} ({8 * width}-bit samples)")
    return text


def existing_file(text: str) -> str:
    kind = _kind(Path(text))
    if kind != "file":
        raise Invalid(f"must be an existing file, not {shown(text)} ({_NOT[kind]})")
    if not os.access(text, os.R_OK):
        raise Invalid(f"must be a readable file, not {shown(text)} (permission denied)")
    return text


def _writable_dir(path: Path, text: str, what: str) -> None:
    if _kind(path) != "dir":
        raise Invalid(f"must be {what}, not {shown(text)} ({shown(str(path))} is not a directory)")
    if not os.access(path, os.W_OK | os.X_OK):
        raise Invalid(f"must be {what}, not {shown(text)} ({shown(str(path))} is not writable)")


def _nearest(path: Path) -> Path:
    """The path itself or its nearest ancestor that exists (what `mkdir -p` would start from)."""
    path = path.absolute()
    while _kind(path) is None and path != path.parent:
        path = path.parent
    return path


def out_file(suffix: str | None = None) -> Callable[[str], str]:
    """A file the command writes (not creating its directory): not a directory, with `suffix`
    if given, in an existing, writable directory."""
    what = f"a {suffix} file in an existing, writable directory" if suffix else \
        "a file in an existing, writable directory"

    def check(text: str) -> str:
        if not text:
            raise Invalid(f"must be {what}, not ''")
        path = Path(text)
        if _kind(path) == "dir":
            raise Invalid(f"must be {what}, not {shown(text)} (a directory)")
        if suffix and path.suffix.lower() != suffix:
            raise Invalid(f"must be a {suffix} file (the name ending in {suffix}), not {shown(text)}")
        _writable_dir(path.absolute().parent, text, what)
        return text
    return check


def compile_output(text: str) -> str:
    """-o of compile: a file, or a directory to write NAME_tables.py into (created if need be)."""
    if not text:
        raise Invalid("must be a file or a directory, not ''")
    path = Path(text)
    if _kind(path) == "dir":
        _writable_dir(path, text, "a writable directory or a file in one")
        return text
    _writable_dir(_nearest(path.parent), text, "a file in a writable directory")
    return text


def _made_dir(what: str, writable: str) -> Callable[[str], str]:
    """A directory the command creates with its parents if need be (and writes files into)."""
    def check(text: str) -> str:
        kind = _kind(Path(text)) if text else "file"
        if kind not in ("dir", None):
            raise Invalid(f"must be {what}, not {shown(text)}{' (a file)' if text else ''}")
        _writable_dir(_nearest(Path(text)), text, writable)
        return text
    return check


out_dir = _made_dir("a directory (created if need be)", "a writable directory (created if need be)")
# --dir of new: an existing directory is refused by the scaffold itself (status 1, nothing overwritten)
new_dir = _made_dir("a directory to create", "a directory to create in a writable place")


def fit_reference(text: str) -> str:
    """--fit: `domain` (the domain's own reference-results) or a file of reference-results forms."""
    from runtime.sweep_design import FIT_DOMAIN

    if text == FIT_DOMAIN:
        return text
    kind = _kind(Path(text))
    if kind != "file":
        raise Invalid(f"must be {FIT_DOMAIN} (the domain's reference-results) or a file of (reference-results ...) "
                      f"forms, not {shown(text)} ({_NOT[kind]})")
    return text


def domain_name(text: str) -> str:
    from runtime.scaffold import _NAME

    if not _NAME.fullmatch(text):
        raise Invalid(f"must be letters, digits, '-' and '_', starting with a letter, not {shown(text)}")
    return text


# ---------------------------------------------------------------------------------- the table

@dataclass(frozen=True)
class Rule:
    option: str                        # as the user types it: "--time", or the metavar of a positional
    dest: str                          # the attribute argparse sets
    commands: frozenset[str]           # check, compile, run FILE, run DIR, talk, new, experiment, probe, ros, sweep
    check: Callable[[str], Any] | None = None                  # the value as typed → the value used
    domain_check: Callable[[str, dict], Any] | None = None     # when it needs the compiled domain


def context(text: str, tables: dict[str, Any]) -> str:
    contexts = sorted(tables["DOMAIN"]["contexts"])
    if not contexts:
        raise Invalid(f"the domain defines no context, so none can be chosen (not {shown(text)})")
    if text.upper() not in contexts:
        raise Invalid(f"must be one of the domain's contexts {', '.join(contexts)}, not {shown(text)}")
    return text


def _rule(option: str, dest: str, commands: str, check=None, domain_check=None) -> Rule:
    return Rule(option, dest, frozenset(c.strip() for c in commands.split(",")), check, domain_check)


RULES: tuple[Rule, ...] = (
    _rule("FILE", "files", "check", source),
    _rule("FILE|DIR", "source", "compile, run FILE, run DIR", source),
    _rule("DIR", "source", "talk, experiment, sessions, probe, ros, sweep", domain_dir),
    _rule("NAME", "name", "new", domain_name),
    _rule("-o", "output", "compile", compile_output),
    _rule("--time", "time", RUN_FILE, seconds),
    _rule("--seed", "seed", "run FILE, run DIR, talk, experiment, sessions, ros, serve", seed),
    _rule("--sgp", "sgp", RUN_FILE, sgp),
    _rule("--word", "word", RUN_FILE, _reread(parse_word)),
    _rule("--trace", "trace", "run FILE, run DIR", choice(*TRACES)),
    _rule("--mode", "mode", "run DIR, talk, experiment, sessions, probe, ros, sweep", choice(*MODES)),
    _rule("--context", "context", "run DIR, talk, ros", domain_check=context),
    _rule("--say", "say", RUN_DIR, words("the partner's command, some words")),
    _rule("--hear", "hear", RUN_DIR, wav),
    _rule("--reply", "reply", RUN_DIR, words("the partner's answer, some words")),
    _rule("--no-inner-speech", "no_inner_speech", "run DIR, talk, ros"),
    _rule("--json", "json", "run DIR, experiment, sessions", out_file()),
    _rule("--png", "png", RUN_DIR, out_file(".png")),
    _rule("--gif", "gif", RUN_DIR, out_file(".gif")),
    _rule("--audio-out", "audio_out", RUN_DIR, out_dir),
    _rule("--voice", "voice", RUN_DIR),
    _rule("--measured-speech", "measured_speech", RUN_DIR),
    _rule("--trials", "trials", "experiment, sweep", existing_file),
    _rule("--report", "report", "experiment, sessions", out_dir),
    _rule("--resume", "resume", "experiment"),  # a flag: the journal it reads is checked by the experiment
    _rule("--mic", "mic", "talk"),
    _rule("--dir", "dir", "new", new_dir),
    _rule("--sim", "sim", "ros"),
    _rule("--real", "real", "ros"),
    _rule("--rosbag", "rosbag", "ros", out_file(".bag")),
    _rule("--speed", "speed", "ros", factor),
    _rule("--reply-timeout", "reply_timeout", "ros", seconds),
    _rule("--goal-timeout", "goal_timeout", "ros", seconds),
    _rule("--grid", "grid", "sweep", grid),
    _rule("--design", "design", "sweep", existing_file),
    _rule("--seeds", "seeds", "sweep", positive("the number of seeds, 0 to N-1")),
    _rule("--workers", "workers", "sweep", positive("worker processes")),
    _rule("--address", "address", "sweep", words("a Ray address: HOST:PORT, ray://HOST:PORT or auto")),
    _rule("--out", "out", "sweep", out_dir),
    _rule("--fit", "fit", "sweep", fit_reference),
    _rule("--fresh", "fresh", "sweep"),  # a flag: the results file it replaces is the sweep's to check
    _rule("FILE|DIR", "source", "serve", source),
    _rule("--port", "port", "serve", port),
    _rule("--host", "host", "serve", host),
    _rule("--root", "root", "serve", existing_dir),
)

# What a command does when an option is not given (the parser leaves it None so that a value
# given to a command that has no use for it can be told from no value).
DEFAULTS = {(RUN_DIR, "mode"): "dynamic", ("ros", "speed"): 1.0, ("ros", "reply_timeout"): 30.0,
            ("ros", "goal_timeout"): 5.0, ("serve", "port"): 2650, ("serve", "host"): "127.0.0.1"}


def command_of(args: argparse.Namespace) -> str:
    if args.command == "run":
        try:
            return RUN_DIR if _kind(Path(args.source)) == "dir" else RUN_FILE
        except Unusable:
            return RUN_FILE  # the source rule says why
    return args.command


def _given(value: Any) -> bool:
    return value not in (None, False, [])


def _one(rule: Rule, value: str, check: Callable[..., Any], *extra: Any) -> Any:
    try:
        return check(value, *extra)
    except Missing as error:
        raise OptionError(shown(value), str(error), status=1) from None
    except Unusable as error:
        if rule.option.startswith("-"):
            raise OptionError(rule.option, f"cannot use {shown(value)}: {error}") from None
        raise OptionError(shown(value), f"cannot read: {error}", status=1) from None
    except Invalid as error:
        raise OptionError(rule.option, str(error)) from None


def _label(rule: Rule, command: str) -> Rule:
    """A positional is named with its command in messages: `talk DIR: ...`."""
    if rule.option.startswith("-"):
        return rule
    return Rule(f"{command.split()[0]} {rule.option}", rule.dest, rule.commands, rule.check, rule.domain_check)


def _each(rule: Rule, value: Any, check: Callable[..., Any], *extra: Any) -> Any:
    """The checked value, or the list of them for an option given more than once."""
    if isinstance(value, list):
        return [_one(rule, v, check, *extra) for v in value]
    return _one(rule, value, check, *extra)


def _apply(args: argparse.Namespace, rules: Iterable[Rule]) -> None:
    for rule in rules:
        value = getattr(args, rule.dest, None)
        if rule.check is not None and _given(value):
            setattr(args, rule.dest, _each(rule, value, rule.check))


def _rules_for(command: str) -> Iterable[Rule]:
    return (_label(rule, command) for rule in RULES if command in rule.commands)


def validate(args: argparse.Namespace) -> argparse.Namespace:
    """Check every value `args` holds, in the order of the table, and store the values the
    command uses (numbers for --time and --seed); the first bad one raises OptionError."""
    command = command_of(args)
    rules = list(_rules_for(command))
    positional = [rule for rule in rules if not rule.option.startswith("-")]
    _apply(args, positional)  # the source first: the other values mean nothing without it
    if command in (RUN_FILE, RUN_DIR):
        other = RUN_DIR if command == RUN_FILE else RUN_FILE
        unused = [rule.option for rule in RULES
                  if other in rule.commands and command not in rule.commands and _given(getattr(args, rule.dest, None))]
        if unused:
            what = ("a domain trial (run DIR) takes" if command == RUN_FILE
                    else "a model file run (run FILE) takes")
            raise OptionError(", ".join(unused), f"only {what} {'these' if len(unused) > 1 else 'this'}, "
                                                 f"not {command} {shown(args.source)}")
    _apply(args, (rule for rule in rules if rule not in positional))
    if command == "ros" and _given(args.goal_timeout) and not args.real:
        raise OptionError("--goal-timeout", "only --real waits for a robot's joints to reach their goals, "
                                            "not --sim")
    for (where, dest), default in DEFAULTS.items():
        if where == command and getattr(args, dest, None) is None:
            setattr(args, dest, default)
    if command == "sweep":
        _sweep_design(args)
    if command == RUN_DIR and not (args.say or args.hear):
        raise OptionError("--say|--hear", "a domain run needs the partner's command: --say TEXT or --hear FILE.wav")
    return args


def _sweep_design(args: argparse.Namespace) -> None:
    """What a sweep's options say together: one design, each parameter in one --grid."""
    from runtime.sweep_design import GridError, grid_design

    if args.grid and args.design:
        raise OptionError("--grid, --design", "give the design one way: --grid options or a --design file")
    if not (args.grid or args.design):
        raise OptionError("--grid|--design", "a sweep needs its design: --grid :NAME=V1,V2,... or --design FILE")
    if args.workers and args.address:
        raise OptionError("--workers", "sizes a local Ray; with --address the cluster's own CPUs run the sweep")
    try:
        grid_design(args.grid, 1)
    except GridError as error:
        raise OptionError("--grid", str(error)) from None


def check_domain(args: argparse.Namespace, tables: dict[str, Any]) -> None:
    """The rules that need the compiled domain (--context), run right after it is loaded."""
    for rule in _rules_for(command_of(args)):
        value = getattr(args, rule.dest, None)
        if rule.domain_check is not None and _given(value):
            _each(rule, value, rule.domain_check, tables)
