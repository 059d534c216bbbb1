"""The `innerspeech` command: one parser, each subcommand handled by the stage that owns it."""
from __future__ import annotations

import argparse
import gc
import sys
from pathlib import Path


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="innerspeech", description="ACT-R models with an inner voice")
    sub = parser.add_subparsers(dest="command", required=True)

    check = sub.add_parser("check", help="report diagnostics; exit 1 on any error")
    check.add_argument("files", nargs="+", metavar="FILE")

    comp = sub.add_parser("compile", help="write the generated rule-table module(s)")
    comp.add_argument("source", metavar="FILE|DIR")
    comp.add_argument("-o", "--output", metavar="OUT")

    run = sub.add_parser("run", help="run a model or a domain trial")
    run.add_argument("source", metavar="FILE|DIR")
    source = run.add_mutually_exclusive_group()
    source.add_argument("--say", action="append", metavar="TEXT",
                        help="the partner's command (domain runs; repeat for a session of several)")
    source.add_argument("--hear", metavar="WAV")
    run.add_argument("--context", metavar="ID")
    run.add_argument("--no-inner-speech", action="store_true")
    run.add_argument("--word", action="append", default=[], metavar="WORD@ONSET")
    run.add_argument("--sgp", action="append", default=[], metavar=":NAME=VALUE")
    run.add_argument("--time", default=None, metavar="SECONDS", help="a positive number (model files)")
    run.add_argument("--trace", default=None, metavar="actr|json")
    run.add_argument("--json", metavar="OUT")
    run.add_argument("--audio-out", metavar="DIR")
    run.add_argument("--seed", default=None, metavar="N", help="an integer from 0 to 2^32-1")
    run.add_argument("--reply", action="append", default=[], metavar="TEXT",
                     help="what the partner answers when asked (domain runs; repeat for more)")
    run.add_argument("--mode", default=None, metavar="kinematic|dynamic",
                     help="how the body executes motions (domain runs; default dynamic)")
    run.add_argument("--gif", metavar="OUT.gif", help="record an animated GIF of the trial (domain runs)")
    run.add_argument("--png", metavar="OUT.png", help="a picture of the scene at the end (domain runs)")
    run.add_argument("--voice", action="store_true", help="say the robot's sentences aloud (domain runs)")
    run.add_argument("--measured-speech", action="store_true",
                     help="time the robot's speech by its real audio, not ACT-R's syllable rate (domain runs)")

    talk = sub.add_parser("talk", help="be the robot's partner in the terminal")
    talk.add_argument("source", metavar="DIR")
    talk.add_argument("--context", metavar="ID")
    talk.add_argument("--no-inner-speech", action="store_true")
    talk.add_argument("--mic", action="store_true", help="speak instead of typing (needs a microphone)")
    talk.add_argument("--seed", default=None, metavar="N")
    talk.add_argument("--mode", default="kinematic", metavar="kinematic|dynamic")

    ros = sub.add_parser("ros", help="a ROS 1 node for a domain: commands in, inner speech and motions out")
    ros.add_argument("source", metavar="DIR")
    ros.add_argument("--context", metavar="ID")
    where = ros.add_mutually_exclusive_group()
    where.add_argument("--sim", action="store_true", help="run the motions in PyBullet, as run does (the default)")
    where.add_argument("--real", action="store_true",
                       help="only publish the motions, and wait for the robot's /joint_states to reach each goal")
    ros.add_argument("--rosbag", metavar="FILE.bag", help="record every topic of the node's trials in a bag")
    ros.add_argument("--no-inner-speech", action="store_true")
    ros.add_argument("--seed", default=None, metavar="N")
    ros.add_argument("--mode", default="kinematic", metavar="kinematic|dynamic", help="how --sim runs the motions")
    ros.add_argument("--speed", default=None, metavar="FACTOR",
                     help="model seconds per wall-clock second (default 1: real time)")
    ros.add_argument("--reply-timeout", default=None, metavar="SECONDS",
                     help="how long a question waits for the partner's answer (default 30)")
    ros.add_argument("--goal-timeout", default=None, metavar="SECONDS",
                     help="with --real: how long past a segment's duration the robot may take to reach it (default 5)")

    new = sub.add_parser("new", help="scaffold a minimal domain that checks clean and runs")
    new.add_argument("name", metavar="NAME")
    new.add_argument("--dir", metavar="DIR", help="where to write it (default: ./NAME)")

    probe = sub.add_parser("probe", help="what the body cannot do in a domain, and why")
    probe.add_argument("source", metavar="DIR")
    probe.add_argument("--mode", default="kinematic", metavar="kinematic|dynamic")

    serve = sub.add_parser("serve", help="ACT-R 7's dispatcher protocol (actr.py clients) over this engine")
    serve.add_argument("source", nargs="?", default=None, metavar="FILE|DIR",
                       help="a model to load at once (clients may load others)")
    serve.add_argument("--port", default=None, metavar="N", help="the TCP port (default 2650; 0: any free one)")
    serve.add_argument("--host", default=None, metavar="ADDRESS", help="the address to listen on (default 127.0.0.1)")
    serve.add_argument("--root", default=None, metavar="ACT-R-FOLDER",
                       help="where ACT-R logical pathnames (ACT-R:tutorial;unit1;count.lisp) point")
    serve.add_argument("--seed", default=None, metavar="N")

    exp = sub.add_parser("experiment", help="run both blocks of a domain's protocol")
    exp.add_argument("source", metavar="DIR")
    exp.add_argument("--trials", metavar="FILE", help="a protocol file to run instead of the domain's own")
    exp.add_argument("--json", metavar="OUT")
    exp.add_argument("--report", metavar="DIR")
    exp.add_argument("--resume", action="store_true", help="run only the trials its journal does not hold yet")
    exp.add_argument("--seed", default=None, metavar="N")
    exp.add_argument("--mode", default="kinematic", metavar="kinematic|dynamic")

    sessions = sub.add_parser("sessions", help="run the protocol's sessions (command after command, one world "
                                                "and one mind), with inner speech and without")
    sessions.add_argument("source", metavar="DIR")
    sessions.add_argument("--json", metavar="OUT")
    sessions.add_argument("--report", metavar="DIR")
    sessions.add_argument("--seed", default=None, metavar="N")
    sessions.add_argument("--mode", default="kinematic", metavar="kinematic|dynamic")

    sweep = sub.add_parser("sweep", help="the experiment over a grid of parameters and seeds, on Ray")
    sweep.add_argument("source", metavar="DIR")
    sweep.add_argument("--grid", action="append", default=[], metavar=":NAME=V1,V2,...",
                       help="a parameter and its values (repeat for more: every combination runs)")
    sweep.add_argument("--design", metavar="FILE", help="a sweep file (DSL) instead of --grid")
    sweep.add_argument("--seeds", default=None, metavar="N", help="run each setting with seeds 0 to N-1 (default 1)")
    sweep.add_argument("--trials", metavar="FILE", help="a protocol file to run instead of the domain's own")
    sweep.add_argument("--mode", default=None, metavar="kinematic|dynamic", help="default kinematic")
    sweep.add_argument("--workers", default=None, metavar="N", help="worker processes of the local Ray (default: the CPUs)")
    sweep.add_argument("--address", metavar="RAY", help="an existing Ray cluster to run on instead")
    sweep.add_argument("--out", metavar="DIR", help="results.jsonl, summary.json, summary.md and plots go here")
    sweep.add_argument("--fit", metavar="REFERENCE",
                       help="rank the settings by their distance to domain (its reference-results) or a file of them")
    sweep.add_argument("--fresh", action="store_true", help="start the results file over instead of going on with it")
    return parser


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    from runtime.options import OptionError, validate

    try:
        validate(args)  # every value, before anything is compiled or a body opened
    except OptionError as error:
        print(f"innerspeech: {error}", file=sys.stderr)
        return error.status
    if args.command in ("check", "compile"):
        from compiler import commands

        return commands.main(args)
    if args.command == "new":
        from runtime import scaffold

        return scaffold.main(args)
    if args.command == "talk":
        from runtime import talk

        return talk.talk(args)
    if args.command == "ros":
        from runtime.ros import node

        return node.main(args)
    if args.command == "probe":
        from runtime import probe

        return probe.main(args)
    if args.command == "sweep":
        from runtime import sweep

        return sweep.main(args)
    if args.command == "experiment":
        from runtime import domain_cli

        return domain_cli.experiment(args)
    if args.command == "sessions":
        from runtime import domain_cli

        return domain_cli.sessions(args)
    if args.command == "serve":
        from runtime.serve import server

        return server.main(args)
    if Path(args.source).is_dir():
        from runtime import domain_cli

        return domain_cli.run_domain(args)
    from runtime import run

    return run.main(args)


def script() -> None:
    """The `innerspeech` command: `main`, then the process ends. What the command built — a
    large model's chunks hold reference cycles through their model — is left for the system to
    reclaim (gc.freeze) rather than traced and freed object by object as Python exits, which
    took longer than loading the model."""
    status = main()
    gc.freeze()
    sys.exit(status)


if __name__ == "__main__":
    script()
