"""`innerspeech talk DIR`: a person is the partner. They type (or, with --mic, say) a command;
the robot's inner and overt speech appear as it thinks and talks; when it asks, the session
waits for the person's answer, and when it says it does as they wanted last time, it waits
for them to object (an empty line lets it go on); actions show their progress; each command ends with its
measures. The session goes on, command after command, in one world and one mind
(runtime.session), until an empty line, Ctrl-C or the end of input. Model time stands still
while the person types."""
from __future__ import annotations

import argparse
import sys
from typing import Any, Callable

from runtime.domain_cli import heard, make_runner, open_in_context, printer, show_action
from runtime.partner import Heard, is_question
from runtime.scene_from_domain import DomainError, name
from runtime.session import Session
from runtime.trial import TrialResult

PROMPT = "you> "
# After a sentence that leaves the partner room to object (runtime.partner): Enter lets it go on.
OBJECT_PROMPT = "you (no to stop it, Enter to let it go on)> "


def _typed(prompt: str) -> str | None:
    try:
        line = input(prompt)
    except EOFError:
        return None
    return line.strip() or None


def _listener(args: argparse.Namespace, tables: dict[str, Any]) -> Callable[[str], str | Heard | None] | None:
    """Typing, or with --mic the microphone; None (after saying why) when there is none."""
    if not args.mic:
        return _typed
    from runtime.voice import VoiceError
    from runtime.voice.microphone import capture_devices, listen  # only --mic needs the voice

    if not capture_devices():
        print("innerspeech: no microphone here (no ALSA capture device): drop --mic and type", file=sys.stderr)
        return None

    def spoken(prompt: str) -> Heard | None:
        try:
            hearing = listen(args.source, prompt)
        except VoiceError as error:
            print(f"\ninnerspeech: {error}", file=sys.stderr)
            return None
        return None if hearing is None else heard(tables, hearing.text, hearing.confidence)
    return spoken


def _describe(domain: dict[str, Any], context: str) -> str:
    info = domain["contexts"][context]
    table = ", ".join(name(o) for o in info["table"]) or "nothing"
    return f"Context {context}: the robot is {name(info['state'])}; on the table: {table}."


def _progress(phase: str, fraction: float) -> None:
    print(f"\r          ... {phase} {fraction:4.0%}", end="\n" if fraction >= 1 else "", flush=True)


def _verdict(result: TrialResult) -> None:
    print(f"\n{'success' if result.success else 'failure'}: {result.verdict.task} — {result.verdict.reason}")
    print(f"t_e {result.te_ms} ms, t_d {result.td_ms} ms, transparent: {result.transparent}", flush=True)


def talk(args: argparse.Namespace) -> int:
    opened = open_in_context(args)  # --context, before anything else happens
    if isinstance(opened, int):
        return opened
    tables, context = opened
    domain = tables["DOMAIN"]
    hear = _listener(args, tables)
    if hear is None:
        return 1
    session: Session | None = None
    try:
        print(_describe(domain, context))
        print("Tell the robot what to do, one command after another "
              "(Ctrl-C or an empty line ends the session).", flush=True)
        command = hear(PROMPT)
        if command is not None:
            runner = make_runner(tables, args, live=printer(sys.stdout.isatty()), live_action=show_action,
                                 live_progress=_progress)
            session = Session(runner, context, inner_speech=not args.no_inner_speech)

        def answer(question: str) -> str | Heard | None:
            return hear(PROMPT if is_question(question) else OBJECT_PROMPT)

        while command is not None and session is not None:
            for result in session.say(command, answer):
                _verdict(result)
            command = hear(PROMPT)
    except KeyboardInterrupt:
        print()
    except DomainError as error:
        print(f"innerspeech: {error}", file=sys.stderr)
        return 1
    finally:
        if session is not None:
            session.close()
    done = session.results if session is not None else []
    print(f"session ended after {len(done)} command{'' if len(done) == 1 else 's'}"
          f" ({sum(r.success for r in done)} done right)")
    return 0
