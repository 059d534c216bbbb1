"""`innerspeech talk` in a pseudo-terminal: a person types the paper's trial 16 and answers
the robot's question; the inner turns appear, the robot acts, the session reports success."""
from __future__ import annotations

import sys
from pathlib import Path

import pexpect

ROOT = Path(__file__).resolve().parents[2]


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
    child.expect(r"ACTION:\s+pick-place napkin on the fork \(right arm, [0-9.]+ s\) done")
    child.expect(r"success: place napkin on fork")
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
