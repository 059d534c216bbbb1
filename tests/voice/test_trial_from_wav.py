"""One trial end to end from a WAV file: the partner's command spoken by espeak-ng, heard by
pocketsphinx within the domain's generated grammar, run, and the robot's speech written out
as WAV files in its two voices, timed by the real audio."""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from runtime.voice.audio import write_wav
from runtime.voice.tts import OVERT, synthesize

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.voice
def test_trial16_from_a_wav_file(tmp_path):
    wav = write_wav(tmp_path / "command.wav", synthesize("Place the napkin on the fork", OVERT))
    out, record = tmp_path / "said", tmp_path / "trial.json"
    done = subprocess.run(
        [sys.executable, "-m", "runtime.cli", "run", "domains/table_setting", "--hear", str(wav), "--context", "I1",
         "--reply", "Yes, I do", "--mode", "kinematic", "--audio-out", str(out), "--measured-speech",
         "--json", str(record)], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert "heard in" in done.stdout and "'place the napkin on the fork'" in done.stdout
    trial = json.loads(record.read_text())
    assert trial["say"] == "place the napkin on the fork"
    assert trial["success"] is True
    spoken = [u for u in trial["utterances"] if u["speaker"] == "robot" and u["kind"] in ("inner", "overt")]
    files = sorted(out.glob("*.wav"))
    assert len(files) == len(spoken)
    assert [f.stem.rsplit("-", 1)[1] for f in files] == [u["kind"] for u in spoken]
    assert {"inner", "overt"} <= {u["kind"] for u in spoken}


@pytest.mark.voice
def test_a_hearing_in_doubt_makes_the_robot_ask_again(tmp_path):
    """Speech outside the grammar is forced onto some command by the recogniser, with a low
    confidence: the robot does not act on it, it asks the partner to say it again."""
    wav = write_wav(tmp_path / "mumble.wav", synthesize("The weather was lovely in the mountains yesterday", OVERT))
    done = subprocess.run(
        [sys.executable, "-m", "runtime.cli", "run", "domains/table_setting", "--hear", str(wav), "--context", "I1",
         "--reply", "Give me the napkin", "--mode", "kinematic"], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert "(thinks) I am not sure I heard it right" in done.stdout
    assert "Sorry, I did not understand. Could you say it again?" in done.stdout
    assert "success: give napkin" in done.stdout
