"""Adaptation of the acoustic model to the development voices: every voice of
runtime/voice/voices.DEVELOPMENT reads runtime/voice/adaptation/reading.txt (phonetically varied
sentences, none of them a command and none with a content word of any domain), clean and at
20 dB SNR, and maximum a posteriori (MAP) re-estimation moves the Gaussian means of pocketsphinx's
en-us model towards what those voices sound like. The decoder then loads the adapted means
(stt.ADAPTED_MEANS) in place of the model's own; nothing else of the model changes.

    python -m runtime.voice.adapt [--out runtime/voice/adaptation/means] [--work DIR]

regenerates the committed means from scratch (a few minutes of CPU). It needs Debian's
sphinxtrain (bw, map_adapt), sphinxbase-utils (sphinx_fe) and pocketsphinx
(pocketsphinx_mdef_convert), which `make system-deps` installs; decoding needs none of them.
The result is the same on every run: espeak-ng's audio and the seeded noise are deterministic.
"""
from __future__ import annotations

import argparse
import shutil
import struct
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable, Sequence

import numpy as np

from compiler.speech_grammar import spoken_words
from runtime.voice import VoiceError
from runtime.voice.audio import Audio, resampled, write_wav
from runtime.voice.noise import with_white_noise
from runtime.voice.stt import ADAPTED_MEANS, FLOOR_SEED, FLOOR_SNR_DB, RATE, model_dir
from runtime.voice.tts import Voice, synthesize
from runtime.voice.voices import DEVELOPMENT

READING = Path(__file__).resolve().parent / "adaptation" / "reading.txt"
SPHINXTRAIN = Path("/usr/lib/sphinxtrain")
# The same sentences again in white noise, so that the means move towards speech as the
# recogniser meets it in both conditions bench/voice.py measures.
NOISY_SNR_DB = 20.0
NOISE_SEED = 99
# The model's mixture weights ship only as sendump: 8-bit quantised negative logs (base 1.0001,
# shifted left by this many bits), which sphinxtrain's bw cannot read.
SENDUMP_SHIFT = 10


@dataclass(frozen=True)
class Utterance:
    name: str
    audio: Audio
    words: tuple[str, ...]


def reading_sentences(path: Path = READING) -> list[str]:
    return [line.strip() for line in path.read_text().splitlines() if line.strip()]


def adaptation_utterances(voices: Sequence[Voice], sentences: Sequence[str]) -> list[Utterance]:
    """Every sentence in every voice, clean and in seeded white noise."""
    out = []
    for v, voice in enumerate(voices):
        for s, sentence in enumerate(sentences):
            clean = synthesize(sentence, voice)
            words = tuple(spoken_words(sentence))
            out.append(Utterance(f"v{v}s{s}clean", clean, words))
            out.append(Utterance(f"v{v}s{s}noisy", with_white_noise(clean, NOISY_SNR_DB, NOISE_SEED + 1000 * v + s), words))
    return out


def mixture_weights(sendump: Path, out: Path) -> None:
    """The sendump's mixture weights as a Sphinx-III float file (senones x streams x codewords)."""
    data = sendump.read_bytes()
    pos = 0
    while (length := struct.unpack_from("<I", data, pos)[0]) != 0:  # the header's strings
        pos += 4 + length
    codewords, senones = struct.unpack_from("<II", data, pos + 4)
    streams = (len(data) - pos - 12) // (codewords * senones)
    quantised = np.frombuffer(data, np.uint8, streams * codewords * senones, pos + 12)
    weights = np.power(1.0001, -(quantised.astype(np.float64) * 2 ** SENDUMP_SHIFT))
    weights = weights.reshape(streams, codewords, senones).transpose(2, 0, 1)
    weights /= weights.sum(axis=2, keepdims=True)
    header = b"s3\nversion 1.0\n"
    header += b" " * (-(len(header) + len(b"endhdr\n")) % 4) + b"endhdr\n"
    out.write_bytes(header + struct.pack("<iIIII", 0x11223344, senones, streams, codewords, weights.size)
                    + weights.astype("<f4").tobytes())


def _feature_arguments(feat_params: Path) -> list[str]:
    """The front end's settings of the model's feat.params that sphinx_fe knows (not the
    feature type, stream split or normalisation, which bw takes itself)."""
    words = feat_params.read_text().split()
    pairs = dict(zip(words[::2], words[1::2]))
    return [a for key in ("-lowerf", "-upperf", "-nfilt", "-transform", "-lifter", "-remove_noise")
            if key in pairs for a in (key, pairs[key])]


def _run(command: list[str], log: Path) -> None:
    try:
        result = subprocess.run(command, capture_output=True, text=True, timeout=1800)
    except FileNotFoundError:
        raise VoiceError(f"{command[0]} is missing: `make system-deps` installs sphinxtrain and sphinxbase-utils") from None
    log.write_text(result.stdout + result.stderr)
    if result.returncode:
        raise VoiceError(f"{Path(command[0]).name} failed (exit {result.returncode}); see {log}")


def adapt(utterances: Iterable[Utterance], out: Path, work: Path) -> Path:
    """MAP-adapted means from `utterances` and their words, written to `out`."""
    model = model_dir()
    acoustic = model / "en-us"
    (work / "wav").mkdir(parents=True, exist_ok=True)
    (work / "mfc").mkdir(exist_ok=True)
    names, transcripts = [], []
    for u in utterances:
        # What the recogniser hears: 16 kHz with its noise floor.
        write_wav(work / "wav" / f"{u.name}.wav", with_white_noise(resampled(u.audio, RATE), FLOOR_SNR_DB, FLOOR_SEED))
        names.append(u.name)
        transcripts.append(f"<s> {' '.join(u.words)} </s> ({u.name})")
    (work / "ctl").write_text("\n".join(names) + "\n")
    (work / "lsn").write_text("\n".join(transcripts) + "\n")
    _run(["pocketsphinx_mdef_convert", "-text", str(acoustic / "mdef"), str(work / "mdef")], work / "mdef.log")
    mixture_weights(acoustic / "sendump", work / "mixture_weights")
    _run(["sphinx_fe", *_feature_arguments(acoustic / "feat.params"), "-samprate", str(RATE), "-remove_silence", "no",
          "-c", str(work / "ctl"), "-di", str(work / "wav"), "-do", str(work / "mfc"), "-ei", "wav", "-eo", "mfc",
          "-mswav", "yes"], work / "fe.log")
    model_files = ["-moddeffn", str(work / "mdef"), "-ts2cbfn", ".ptm.", "-mixwfn", str(work / "mixture_weights"),
                   "-meanfn", str(acoustic / "means"), "-varfn", str(acoustic / "variances"),
                   "-tmatfn", str(acoustic / "transition_matrices")]
    (work / "acc").mkdir(exist_ok=True)
    _run([str(SPHINXTRAIN / "bw"), *model_files, "-feat", "1s_c_d_dd", "-svspec", "0-12/13-25/26-38", "-cmn", "batch",
          "-agc", "none", "-varnorm", "no", "-dictfn", str(model / "cmudict-en-us.dict"),
          "-fdictfn", str(acoustic / "noisedict"), "-ctlfn", str(work / "ctl"), "-lsnfn", str(work / "lsn"),
          "-cepdir", str(work / "mfc"), "-cepext", "mfc", "-accumdir", str(work / "acc")], work / "bw.log")
    _run([str(SPHINXTRAIN / "map_adapt"), *model_files, "-accumdir", str(work / "acc"),
          "-mapmeanfn", str(work / "adapted_means"), "-mapvarfn", str(work / "adapted_variances"),
          "-mapmixwfn", str(work / "mixw"), "-maptmatfn", str(work / "tmat")], work / "map.log")
    out.parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(work / "adapted_means", out)
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description="Adapt the recogniser's means to the development voices.")
    parser.add_argument("--out", type=Path, default=ADAPTED_MEANS)
    parser.add_argument("--work", type=Path, help="keep the intermediate files here")
    args = parser.parse_args(argv)
    utterances = adaptation_utterances(DEVELOPMENT, reading_sentences())
    try:
        if args.work:
            adapt(utterances, args.out, args.work)
        else:
            with tempfile.TemporaryDirectory() as work:
                adapt(utterances, args.out, Path(work))
    except VoiceError as error:
        print(f"adapt: {error}", file=sys.stderr)
        return 1
    print(f"adapted means of {len(utterances)} utterances written to {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
