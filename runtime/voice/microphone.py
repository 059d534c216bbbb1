"""Speech from a microphone: a few seconds recorded with ALSA's arecord at 16 kHz, then heard
within the domain's generated grammar, like a WAV file given with --hear."""
from __future__ import annotations

import shutil
import subprocess
import tempfile
from pathlib import Path

from compiler.build import load_model
from runtime.voice import VoiceError
from runtime.voice.hear import domain_grammar
from runtime.voice.stt import Hearing, hear_file

# How long one turn of the partner may last.
TURN_S = 5


def capture_devices() -> list[Path]:
    snd = Path("/dev/snd")
    return sorted(snd.glob("pcmC*D*c")) if snd.is_dir() else []


def listen(domain_dir: str, prompt: str) -> Hearing | None:
    """Record one turn after printing `prompt`; what was heard and how sure, or None for silence."""
    if shutil.which("arecord") is None or not capture_devices():
        raise VoiceError("no microphone here (no ALSA capture device, or arecord is missing): type instead")
    print(f"{prompt}(speaking, {TURN_S} s) ", end="", flush=True)
    with tempfile.TemporaryDirectory(prefix="innerspeech-mic-") as tmp:
        wav = Path(tmp) / "turn.wav"
        done = subprocess.run(["arecord", "-q", "-f", "S16_LE", "-r", "16000", "-c", "1", "-d", str(TURN_S), str(wav)],
                              capture_output=True, check=False)
        if done.returncode != 0:
            raise VoiceError(f"arecord failed: {done.stderr.decode(errors='replace').strip()}")
        hearing = hear_file(wav, domain_grammar(load_model(domain_dir)))
    print(f"{hearing.text} (confidence {hearing.confidence:.2f})")
    return hearing if hearing.text else None
