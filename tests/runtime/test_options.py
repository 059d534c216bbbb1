"""Every command-line value is checked before any work starts (runtime/options.py): a bad one
is one line on stderr naming the option, what it accepts and the value, exit status 2, and
nothing was compiled, scaffolded or simulated. In-process, through runtime.cli.main."""
from __future__ import annotations

import os
import wave
from pathlib import Path

import pytest

import compiler.build
import compiler.commands
import runtime.options
import runtime.scaffold
from runtime.body.interface import Body
from runtime.cli import _parser, main
from runtime.options import RULES, RUN_DIR, RUN_FILE

ROOT = Path(__file__).resolve().parents[2]
COUNT = "examples/count.lisp"
DOMAIN = "domains/table_setting"
SAY = ["--say", "Place the napkin on the fork"]


class Ran(AssertionError):
    """Work started: something was compiled, scaffolded or a body made."""


def _refuse(what: str):
    def refuse(*args, **kwargs):
        raise Ran(f"{what} started")
    return refuse


@pytest.fixture(autouse=True)
def at_root(monkeypatch):
    monkeypatch.chdir(ROOT)  # the messages name the paths as typed, relative to here


@pytest.fixture
def no_body(monkeypatch):
    monkeypatch.setattr(Body, "__init__", _refuse("a body (PyBullet)"))


@pytest.fixture
def no_work(monkeypatch, no_body):
    monkeypatch.setattr(compiler.build, "source_files", _refuse("compiling"))
    monkeypatch.setattr(compiler.commands, "source_files", _refuse("compiling"))
    monkeypatch.setattr(runtime.scaffold, "scaffold", _refuse("scaffolding"))


def cli(capsys, *argv: str) -> tuple[int, str, str]:
    try:
        status = main(list(argv))
    except SystemExit as exit_:  # argparse's own usage errors
        status = exit_.code
    out, err = capsys.readouterr()
    return status, out, err


def refused(capsys, argv, first_line: str, status: int = 2) -> str:
    code, out, err = cli(capsys, *argv)
    assert "Traceback" not in err
    assert "success:" not in out and "failure:" not in out and "wrote" not in out
    assert err.splitlines()[:1] == [first_line], err
    assert code == status
    return err


def _wav(path: Path, width: int = 2) -> str:
    with wave.open(str(path), "wb") as out:
        out.setnchannels(1)
        out.setsampwidth(width)
        out.setframerate(16000)
        out.writeframes(b"\x00" * width * 160)
    return str(path)


def _tmp_cases(tmp: Path) -> dict[str, tuple[list[str], str]]:
    """Cases whose paths live in a temporary directory: id → (argv, first line)."""
    (tmp / "a.txt").write_text("x")
    (tmp / "folder").mkdir()
    eight = _wav(tmp / "eight.wav", width=1)
    return {
        "hear-directory": ([ "run", DOMAIN, "--hear", str(tmp)],
                           f"innerspeech: --hear: must be a 16-bit PCM WAV file, not {tmp} (a directory)"),
        "hear-8-bit": (["run", DOMAIN, "--hear", eight],
                       f"innerspeech: --hear: must be a 16-bit PCM WAV file, not {eight} (8-bit samples)"),
        "json-is-a-directory": (["run", DOMAIN, *SAY, "--json", str(tmp)],
                                f"innerspeech: --json: must be a file in an existing, writable directory, "
                                f"not {tmp} (a directory)"),
        "json-no-such-directory": (["experiment", DOMAIN, "--json", str(tmp / "no" / "x.json")],
                                   f"innerspeech: --json: must be a file in an existing, writable directory, "
                                   f"not {tmp}/no/x.json ({tmp}/no is not a directory)"),
        "png-no-such-directory": (["run", DOMAIN, *SAY, "--png", str(tmp / "no" / "x.png")],
                                  f"innerspeech: --png: must be a .png file in an existing, writable directory, "
                                  f"not {tmp}/no/x.png ({tmp}/no is not a directory)"),
        "gif-is-a-directory": (["run", DOMAIN, *SAY, "--gif", str(tmp / "folder")],
                               f"innerspeech: --gif: must be a .gif file in an existing, writable directory, "
                               f"not {tmp}/folder (a directory)"),
        "audio-out-is-a-file": (["run", DOMAIN, *SAY, "--audio-out", str(tmp / "a.txt")],
                                f"innerspeech: --audio-out: must be a directory (created if need be), "
                                f"not {tmp}/a.txt (a file)"),
        "audio-out-under-a-file": (["run", DOMAIN, *SAY, "--audio-out", str(tmp / "a.txt" / "wavs")],
                                   f"innerspeech: --audio-out: must be a writable directory (created if need be), "
                                   f"not {tmp}/a.txt/wavs ({tmp}/a.txt is not a directory)"),
        "report-is-a-file": (["experiment", DOMAIN, "--report", str(tmp / "a.txt")],
                             f"innerspeech: --report: must be a directory (created if need be), not {tmp}/a.txt "
                             f"(a file)"),
        "trials-is-a-directory": (["experiment", DOMAIN, "--trials", str(tmp)],
                                  f"innerspeech: --trials: must be an existing file, not {tmp} (a directory)"),
        "new-dir-is-a-file": (["new", "kitchen", "--dir", str(tmp / "a.txt")],
                              f"innerspeech: --dir: must be a directory to create, not {tmp}/a.txt (a file)"),
        "new-dir-under-a-file": (["new", "kitchen", "--dir", str(tmp / "a.txt" / "k")],
                                 f"innerspeech: --dir: must be a directory to create in a writable place, "
                                 f"not {tmp}/a.txt/k ({tmp}/a.txt is not a directory)"),
        "rosbag-no-such-directory": (["ros", DOMAIN, "--rosbag", str(tmp / "no" / "t.bag")],
                                     f"innerspeech: --rosbag: must be a .bag file in an existing, writable directory, "
                                     f"not {tmp}/no/t.bag ({tmp}/no is not a directory)"),
        "compile-output-under-a-file": (["compile", COUNT, "-o", str(tmp / "a.txt" / "t.py")],
                                        f"innerspeech: -o: must be a file in a writable directory, "
                                        f"not {tmp}/a.txt/t.py ({tmp}/a.txt is not a directory)"),
    }


CASES = {
    # run FILE
    "time-negative": (["run", COUNT, "--time", "-5"], "innerspeech: --time: must be a positive number of seconds, not -5"),
    "time-zero": (["run", COUNT, "--time", "0"], "innerspeech: --time: must be a positive number of seconds, not 0"),
    "time-infinite": (["run", COUNT, "--time", "inf"], "innerspeech: --time: must be a positive number of seconds, not inf"),
    "time-not-a-number": (["run", COUNT, "--time", "soon"],
                          "innerspeech: --time: must be a positive number of seconds, not soon"),
    "seed-negative": (["run", COUNT, "--seed", "-1"], "innerspeech: --seed: must be an integer from 0 to 4294967295, not -1"),
    "seed-too-large": (["run", COUNT, "--seed", "4294967296"],
                       "innerspeech: --seed: must be an integer from 0 to 4294967295, not 4294967296"),
    "seed-not-an-integer": (["run", COUNT, "--seed", "1.5"],
                            "innerspeech: --seed: must be an integer from 0 to 4294967295, not 1.5"),
    "seed-of-talk": (["talk", DOMAIN, "--seed", "x"], "innerspeech: --seed: must be an integer from 0 to 4294967295, not x"),
    "seed-of-experiment": (["experiment", DOMAIN, "--seed", "-3"],
                           "innerspeech: --seed: must be an integer from 0 to 4294967295, not -3"),
    "sgp-not-name-value": (["run", COUNT, "--sgp", "lf=1"], "innerspeech: --sgp: must be :NAME=VALUE (e.g. :lf=0.5), not lf=1"),
    "sgp-no-value": (["run", COUNT, "--sgp", ":lf"], "innerspeech: --sgp: must be :NAME=VALUE (e.g. :lf=0.5), not :lf"),
    "sgp-wrong-type": (["run", COUNT, "--sgp", ":lf=x"],
                       "innerspeech: --sgp: parameter :LF must be a non-negative number, not X"),
    "sgp-negative": (["run", COUNT, "--sgp", ":dat=-0.1"],
                     "innerspeech: --sgp: parameter :DAT must be a non-negative number, not -0.1"),
    "sgp-not-an-integer": (["run", COUNT, "--sgp", ":declarative-num-finsts=1.5"],
                           "innerspeech: --sgp: parameter :DECLARATIVE-NUM-FINSTS must be a positive integer, not 1.5"),
    "sgp-not-t-or-nil": (["run", COUNT, "--sgp", ":esc=1"], "innerspeech: --sgp: parameter :ESC must be T or NIL, not 1"),
    "sgp-choices": (["run", COUNT, "--sgp", ":trace-detail=loud"],
                    "innerspeech: --sgp: parameter :TRACE-DETAIL must be LOW, MEDIUM or HIGH, not LOUD"),
    "sgp-module-parameter": (["run", COUNT, "--sgp", ":char-per-syllable=0"],
                             "innerspeech: --sgp: parameter :CHAR-PER-SYLLABLE must be a positive number, not 0"),
    "sgp-not-finite": (["run", COUNT, "--sgp", ":lf=nan"],
                       "innerspeech: --sgp: cannot read the value nan: a number must be finite"),
    "sgp-unreadable": (["run", COUNT, "--sgp", ":lf=(1"],
                       "innerspeech: --sgp: cannot read the value (1: expected a number, T, NIL, a symbol or a "
                       "\"string\""),
    "word-no-onset": (["run", COUNT, "--word", "fork"], "innerspeech: --word: must be WORD@ONSET (e.g. hello@1.5), not fork"),
    "word-no-word": (["run", COUNT, "--word", "@1"], "innerspeech: --word: must be WORD@ONSET (e.g. hello@1.5), not @1"),
    "word-onset-negative": (["run", COUNT, "--word", "fork@-1"],
                            "innerspeech: --word: the onset must be a non-negative number of seconds, not -1 "
                            "(in fork@-1)"),
    "word-onset-not-a-number": (["run", COUNT, "--word", "fork@soon"],
                                "innerspeech: --word: the onset must be a non-negative number of seconds, not soon "
                                "(in fork@soon)"),
    "word-onset-infinite": (["run", COUNT, "--word", "fork@inf"],
                            "innerspeech: --word: the onset must be a non-negative number of seconds, not inf "
                            "(in fork@inf)"),
    "trace-of-run-file": (["run", COUNT, "--trace", "xml"], "innerspeech: --trace: must be actr or json, not xml"),
    "trace-of-run-dir": (["run", DOMAIN, *SAY, "--trace", "text"], "innerspeech: --trace: must be actr or json, not text"),
    "run-file-takes-no-trial-options": (["run", COUNT, "--say", "hi", "--reply", "yes"],
                                        f"innerspeech: --say, --reply: only a domain trial (run DIR) takes these, "
                                        f"not run FILE {COUNT}"),
    "run-file-takes-no-mode": (["run", COUNT, "--mode", "kinematic"],
                               f"innerspeech: --mode: only a domain trial (run DIR) takes this, not run FILE {COUNT}"),
    "run-dir-takes-no-time": (["run", DOMAIN, *SAY, "--time", "5", "--word", "fork@0"],
                              f"innerspeech: --time, --word: only a model file run (run FILE) takes these, "
                              f"not run DIR {DOMAIN}"),
    # run DIR, talk, experiment, probe
    "mode-of-run-dir": (["run", DOMAIN, *SAY, "--mode", "fast"], "innerspeech: --mode: must be kinematic or dynamic, not fast"),
    "mode-of-talk": (["talk", DOMAIN, "--mode", "Dynamic"], "innerspeech: --mode: must be kinematic or dynamic, not Dynamic"),
    "mode-of-experiment": (["experiment", DOMAIN, "--mode", ""], "innerspeech: --mode: must be kinematic or dynamic, not ''"),
    "mode-of-probe": (["probe", DOMAIN, "--mode", "x"], "innerspeech: --mode: must be kinematic or dynamic, not x"),
    "say-empty": (["run", DOMAIN, "--say", ""], "innerspeech: --say: must be the partner's command, some words, not ''"),
    "say-only-whitespace": (["run", DOMAIN, "--say", " \t"],
                            "innerspeech: --say: must be the partner's command, some words, not ' \\t'"),
    "say-or-hear-missing": (["run", DOMAIN],
                            "innerspeech: --say|--hear: a domain run needs the partner's command: --say TEXT or "
                            "--hear FILE.wav"),
    "reply-empty": (["run", DOMAIN, *SAY, "--reply", "yes", "--reply", " "],
                    "innerspeech: --reply: must be the partner's answer, some words, not ' '"),
    "hear-no-such-file": (["run", DOMAIN, "--hear", "nope.wav"],
                          "innerspeech: --hear: must be a 16-bit PCM WAV file, not nope.wav (no such file)"),
    "hear-not-a-wav": (["run", DOMAIN, "--hear", "README.md"],
                       "innerspeech: --hear: must be a 16-bit PCM WAV file, not README.md (not a WAV file: file does "
                       "not start with RIFF id)"),
    "png-suffix": (["run", DOMAIN, *SAY, "--png", "scene.jpg"],
                   "innerspeech: --png: must be a .png file (the name ending in .png), not scene.jpg"),
    "gif-suffix": (["run", DOMAIN, *SAY, "--gif", "trial.png"],
                   "innerspeech: --gif: must be a .gif file (the name ending in .gif), not trial.png"),
    "json-empty": (["run", DOMAIN, *SAY, "--json", ""],
                   "innerspeech: --json: must be a file in an existing, writable directory, not ''"),
    "trials-no-such-file": (["experiment", DOMAIN, "--trials", "nope.actr"],
                            "innerspeech: --trials: must be an existing file, not nope.actr (no such file)"),
    "talk-needs-a-directory": (["talk", COUNT], f"innerspeech: talk DIR: must be a domain directory, not the file {COUNT}"),
    "experiment-needs-a-directory": (["experiment", COUNT],
                                     f"innerspeech: experiment DIR: must be a domain directory, not the file {COUNT}"),
    "probe-needs-a-directory": (["probe", COUNT], f"innerspeech: probe DIR: must be a domain directory, not the file {COUNT}"),
    # ros
    "speed-negative": (["ros", DOMAIN, "--speed", "-1"],
                       "innerspeech: --speed: must be a positive number (1 is real time, 10 ten times faster), not -1"),
    "speed-zero": (["ros", DOMAIN, "--speed", "0"],
                   "innerspeech: --speed: must be a positive number (1 is real time, 10 ten times faster), not 0"),
    "reply-timeout-not-a-number": (["ros", DOMAIN, "--reply-timeout", "soon"],
                                   "innerspeech: --reply-timeout: must be a positive number of seconds, not soon"),
    "goal-timeout-negative": (["ros", DOMAIN, "--real", "--goal-timeout", "-2"],
                              "innerspeech: --goal-timeout: must be a positive number of seconds, not -2"),
    "goal-timeout-without-real": (["ros", DOMAIN, "--goal-timeout", "2"],
                                  "innerspeech: --goal-timeout: only --real waits for a robot's joints to reach their "
                                  "goals, not --sim"),
    "rosbag-suffix": (["ros", DOMAIN, "--rosbag", "trial.txt"],
                      "innerspeech: --rosbag: must be a .bag file (the name ending in .bag), not trial.txt"),
    "mode-of-ros": (["ros", DOMAIN, "--mode", "fast"], "innerspeech: --mode: must be kinematic or dynamic, not fast"),
    "seed-of-ros": (["ros", DOMAIN, "--seed", "-1"], "innerspeech: --seed: must be an integer from 0 to 4294967295, not -1"),
    "ros-needs-a-directory": (["ros", COUNT], f"innerspeech: ros DIR: must be a domain directory, not the file {COUNT}"),
    # new, compile
    "new-name": (["new", "1kitchen"],
                 "innerspeech: new NAME: must be letters, digits, '-' and '_', starting with a letter, not 1kitchen"),
    "new-name-with-a-space": (["new", "my kitchen"],
                              "innerspeech: new NAME: must be letters, digits, '-' and '_', starting with a letter, "
                              "not 'my kitchen'"),
    "compile-output-empty": (["compile", COUNT, "-o", ""], "innerspeech: -o: must be a file or a directory, not ''"),
}

LONG = "a" * 5000  # longer than any file name the system allows
# Values the system cannot even look up are said as such, not a traceback.
CASES.update({
    "json-name-too-long": (["run", DOMAIN, *SAY, "--json", f"{LONG}/x.json"],
                           f"innerspeech: --json: cannot use {'a' * 50}…{'a' * 43}/x.json: file name too long"),
    "dir-with-a-nul-byte": (["new", "kitchen", "--dir", "kitchen\0"],
                            "innerspeech: --dir: cannot use 'kitchen\\x00': the name holds a NUL byte"),
    "hear-not-a-regular-file": (["run", DOMAIN, "--hear", "/dev/null"],
                                "innerspeech: --hear: must be a 16-bit PCM WAV file, not /dev/null (not a regular file)"),
})

# A source that does not exist keeps the compiler's message and exit status 1 (DESIGN §6).
MISSING = {
    "check-missing-file": (["check", COUNT, "nope.lisp"], "innerspeech: nope.lisp: no such file or directory"),
    "compile-missing-file": (["compile", "nope.lisp"], "innerspeech: nope.lisp: no such file or directory"),
    "run-missing-file": (["run", "nope.lisp", "--time", "1"], "innerspeech: nope.lisp: no such file or directory"),
    "run-missing-file-before-options": (["run", "nowhere", "--say", "x"],
                                        "innerspeech: nowhere: no such file or directory"),
    "talk-missing-directory": (["talk", "nowhere"], "innerspeech: nowhere: no such file or directory"),
    "experiment-missing-directory": (["experiment", "nowhere"], "innerspeech: nowhere: no such file or directory"),
    "probe-missing-directory": (["probe", "nowhere", "--mode", "x"], "innerspeech: nowhere: no such file or directory"),
    "ros-missing-directory": (["ros", "nowhere", "--speed", "x"], "innerspeech: nowhere: no such file or directory"),
    "source-name-too-long": (["run", LONG], f"innerspeech: {'a' * 50}…{'a' * 50}: cannot read: file name too long"),
}


@pytest.mark.parametrize("case", CASES)
def test_a_bad_value_is_one_line_and_status_2_before_any_work(capsys, no_work, case):
    argv, first_line = CASES[case]
    refused(capsys, argv, first_line)


TMP_CASES = ["hear-directory", "hear-8-bit", "json-is-a-directory", "json-no-such-directory", "png-no-such-directory",
             "gif-is-a-directory", "audio-out-is-a-file", "audio-out-under-a-file", "report-is-a-file",
             "trials-is-a-directory", "new-dir-is-a-file", "new-dir-under-a-file", "compile-output-under-a-file",
             "rosbag-no-such-directory"]


@pytest.mark.parametrize("case", TMP_CASES)
def test_a_bad_path_is_one_line_and_status_2_before_any_work(capsys, no_work, tmp_path, case):
    argv, first_line = _tmp_cases(tmp_path)[case]
    refused(capsys, argv, first_line)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.txt", "eight.wav", "folder"]  # nothing written


def test_an_unwritable_directory_is_refused(capsys, monkeypatch, no_work, tmp_path):
    locked = tmp_path / "locked"
    locked.mkdir(mode=0o500)
    if os.geteuid() == 0:  # root may write anywhere: let the check see what a user would
        access = os.access
        monkeypatch.setattr(runtime.options.os, "access", lambda p, mode: Path(p) != locked and access(p, mode))
    refused(capsys, ["experiment", DOMAIN, "--report", str(locked / "r")],
            f"innerspeech: --report: must be a writable directory (created if need be), not {locked}/r "
            f"({locked} is not writable)")


@pytest.mark.parametrize("case", MISSING)
def test_a_missing_source_is_status_1_before_any_work(capsys, no_work, case):
    argv, first_line = MISSING[case]
    refused(capsys, argv, first_line, status=1)


def test_an_unknown_parameter_names_the_close_ones_and_every_one(capsys, no_work):
    code, out, err = cli(capsys, "run", COUNT, "--sgp", ":lff=1")
    assert code == 2 and out == "" and "Traceback" not in err
    line = err.splitlines()[0]
    assert line.startswith("innerspeech: --sgp: unknown parameter :LFF (did you mean :LF? the parameters are :ACT, ")
    assert ":SOUND-DECAY-TIME" in line and ":SYLLABLE-RATE" in line and len(err.splitlines()) == 1


@pytest.mark.parametrize("command", [["run", DOMAIN, *SAY], ["talk", DOMAIN], ["ros", DOMAIN]],
                         ids=["run-dir", "talk", "ros"])
def test_an_unknown_context_lists_the_domains_before_a_body_is_made(capsys, no_body, command):
    refused(capsys, [*command, "--context", "I9"],
            "innerspeech: --context: must be one of the domain's contexts I1, I2, I3, I4, I5, I6, I7, I8, not I9")


def test_a_domain_without_contexts_says_so(capsys, no_body, tmp_path):
    domain = tmp_path / "bare"
    assert cli(capsys, "new", "bare", "--dir", str(domain))[0] == 0
    (domain / "protocol.actr").write_text("; no contexts, no trials\n")
    refused(capsys, ["run", str(domain), "--say", "Pick the lid", "--context", "C1"],
            "innerspeech: --context: the domain defines no context, so none can be chosen (not C1)")
    refused(capsys, ["run", str(domain), "--say", "Pick the lid"],
            "innerspeech: the domain defines no context to run a trial in: a (context ...) form", status=1)


def test_argparse_usage_errors_still_exit_2(capsys, no_work):
    code, _, err = cli(capsys, "run", COUNT, "--time")
    assert code == 2 and "argument --time: expected one argument" in err and "Traceback" not in err


# ---------------------------------------------------------------------------------- valid values

def test_a_model_run_with_valid_values_runs(capsys):
    code, out, err = cli(capsys, "run", COUNT, "--time", "1", "--trace", "actr", "--seed", "4294967295",
                         "--sgp", ":lf=0.5", "--sgp", ":trace-detail=low", "--word", "hello@0.5")
    assert (code, err) == (0, "")
    assert out.splitlines()[-1] == "     1.000   ------                 Stopped because time limit reached"


class BodyMade(Exception):
    pass


def test_a_domain_run_with_valid_values_gets_as_far_as_the_body(capsys, monkeypatch, tmp_path):
    def made(self, *args, **kwargs):
        raise BodyMade
    monkeypatch.setattr(Body, "__init__", made)
    with pytest.raises(BodyMade):  # every value passed; --context is case-insensitive as before
        main(["run", DOMAIN, *SAY, "--context", "i1", "--reply", "Yes, I do", "--mode", "kinematic",
              "--seed", "0", "--trace", "json", "--json", str(tmp_path / "t.json"), "--png", str(tmp_path / "s.PNG"),
              "--gif", str(tmp_path / "t.gif"), "--audio-out", str(tmp_path / "new" / "wavs")])
    assert "innerspeech:" not in capsys.readouterr().err


def test_compile_and_new_with_valid_paths_work(capsys, tmp_path):
    code, out, _ = cli(capsys, "compile", COUNT, "-o", str(tmp_path / "made" / "count_tables.py"))
    assert code == 0 and (tmp_path / "made" / "count_tables.py").is_file()
    code, out, _ = cli(capsys, "new", "kitchen", "--dir", str(tmp_path / "deep" / "kitchen"))
    assert code == 0 and (tmp_path / "deep" / "kitchen" / "scene.actr").is_file()


def test_every_option_of_every_command_has_a_rule():
    """A new option with a value gets a row in runtime.options.RULES (flags need none)."""
    subparsers = next(a for a in _parser()._actions if a.dest == "command").choices
    missing = []
    for name, sub in subparsers.items():
        commands = {RUN_FILE, RUN_DIR} if name == "run" else {name}
        for action in sub._actions:
            if action.dest == "help" or action.nargs == 0:
                continue
            if not any(rule.dest == action.dest and rule.commands & commands for rule in RULES):
                missing.append(f"{name} {action.option_strings or action.dest}")
    assert missing == []
