"""`innerspeech talk` in a pseudo-terminal: a person types the paper's trial 16 and answers
the robot's question; the inner turns appear, the robot acts, the command reports success;
the session goes on, in the same world and mind, until an empty line."""
from __future__ import annotations

import sys
from pathlib import Path

import pexpect

ROOT = Path(__file__).resolve().parents[2]
ACTION = r"ACTION:\s+"
# Where the arm reaches only after the base turns or drives, the action says how it moved.
MOVES = r"(, the base [^()]*)?"


def _session(*args: str) -> pexpect.spawn:
    return pexpect.spawn(sys.executable, ["-m", "runtime.cli", "talk", "domains/table_setting", *args],
                         cwd=str(ROOT), encoding="utf-8", timeout=120, dimensions=(50, 200))


def test_trial16_typed_in_a_terminal():
    child = _session("--context", "I1")
    child.expect("on the table: plate, knife, fork")
    child.expect_exact("you> ")
    child.sendline("Place the napkin on the fork")
    child.expect_exact("(thinks) I have to place the napkin on the fork")
    child.expect_exact("(thinks) The position contravenes the etiquette!")
    child.expect_exact("ROBOT:     Sorry, do you desire that?")
    child.expect_exact("you> ")
    child.sendline("Yes, I do")
    child.expect_exact("(thinks) Ok, I prefer to follow your desire ...")
    child.expect(ACTION + r"pick-place napkin on the fork \(right arm" + MOVES + r", [0-9.]+ s\) done")
    child.expect(r"success: place napkin on fork")
    child.expect_exact("you> ")
    child.sendline("")
    child.expect_exact("session ended after 1 command (1 done right)")
    child.expect(pexpect.EOF)
    child.close()
    assert child.exitstatus == 0


def test_a_session_goes_on_and_remembers():
    """The issue's scenario: the partner wants the knife on the plate (asked, yes); then at
    the right of the plate, from where the knife is now; then on the plate again, which the
    robot does without asking, saying to itself what the partner wanted last time."""
    child = _session("--context", "I1")
    child.expect_exact("you> ")
    child.sendline("Place the knife on the plate")
    child.expect_exact("ROBOT:     Sorry, do you desire that?")
    child.expect_exact("you> ")
    child.sendline("yes")
    child.expect(ACTION + r"pick-place knife on the plate \(right arm" + MOVES + r", [0-9.]+ s\) done")
    child.expect_exact("success: place knife on plate")
    child.expect_exact("you> ")
    child.sendline("Place the knife at the right of the plate")
    child.expect_exact("(thinks) It is on the table, I can take it from there")
    child.expect(ACTION + r"pick-place knife at the right of the plate \(right arm" + MOVES + r", [0-9.]+ s\) done")
    child.expect_exact("success: place knife right plate")
    child.expect_exact("you> ")
    child.sendline("Place the knife on the plate")
    child.expect_exact("(thinks) Last time you wanted the knife on the plate")
    child.expect_exact("ROBOT:     As last time, I place the knife on the plate…")
    child.expect_exact("you (no to stop it, Enter to let it go on)> ")
    assert "?" not in child.before  # nothing was asked
    child.sendline("")
    child.expect(ACTION + r"pick-place knife on the plate \(right arm" + MOVES + r", [0-9.]+ s\) done")
    assert "?" not in child.before  # nothing was asked before acting
    child.expect_exact("success: place knife on plate")
    child.expect_exact("you> ")
    child.sendline("")
    child.expect_exact("session ended after 3 commands (3 done right)")
    child.expect(pexpect.EOF)
    child.close()
    assert child.exitstatus == 0


def test_end_of_input_ends_the_session():
    child = _session("--context", "I1")
    child.expect_exact("you> ")
    child.sendline("Give me the napkin")
    child.expect_exact("success: give napkin")
    child.expect_exact("you> ")
    child.sendeof()
    child.expect_exact("session ended after 1 command (1 done right)")
    child.expect(pexpect.EOF)
    child.close()
    assert child.exitstatus == 0


def test_ctrl_c_ends_the_session_cleanly():
    child = _session("--context", "I1")
    child.expect_exact("you> ")
    child.sendintr()
    child.expect("session ended")
    child.expect(pexpect.EOF)
    child.close()
    assert child.exitstatus == 0
    assert "Traceback" not in (child.before or "")


def test_mic_without_a_microphone_says_so():
    import subprocess

    done = subprocess.run([sys.executable, "-m", "runtime.cli", "talk", "domains/table_setting", "--mic"],
                          cwd=ROOT, capture_output=True, text=True, timeout=60)
    if Path("/dev/snd").is_dir() and list(Path("/dev/snd").glob("pcmC*D*c")):
        return  # a machine with a microphone records instead; nothing to refuse
    assert done.returncode == 1
    assert "no microphone" in done.stderr and "Traceback" not in done.stderr


def test_the_partner_contradicts_a_remembered_wish():
    """The robot says aloud that it does as last time; the person says no: it stops, asks
    again, and does what they answer now."""
    child = _session("--context", "I1")
    child.expect_exact("you> ")
    child.sendline("Place the knife on the plate")
    child.expect_exact("ROBOT:     Sorry, do you desire that?")
    child.expect_exact("you> ")
    child.sendline("yes")
    child.expect_exact("success: place knife on plate")
    child.expect_exact("you> ")
    child.sendline("Place the knife at the right of the plate")
    child.expect_exact("success: place knife right plate")
    child.expect_exact("you> ")
    child.sendline("Place the knife on the plate")
    child.expect_exact("ROBOT:     As last time, I place the knife on the plate…")
    child.expect_exact("you (no to stop it, Enter to let it go on)> ")
    child.sendline("no")
    child.expect_exact("ROBOT:     Sorry, do you desire that?")
    assert "ACTION" not in child.before  # stopped before acting
    child.expect_exact("you> ")
    child.sendline("no")
    child.expect_exact("(thinks) Ok, I will follow the etiquette")
    child.expect_exact("success: place knife on plate")
    child.expect_exact("you> ")
    child.sendline("")
    child.expect_exact("session ended after 3 commands (3 done right)")
    child.expect(pexpect.EOF)
    child.close()
