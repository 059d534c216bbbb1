"""Voice benchmark: word error rate, sentence accuracy and decode time of the closed loop
espeak-ng → pocketsphinx, per domain, on the development, tuning or held-out voices.

    .venv/bin/python bench/voice.py [DOMAIN_DIR...] [--voices held-out|development|tuning|robot]
                                    [--snr DB] [--seed N] [--set OPTION=VALUE]... [--floor DB|none]
                                    [--unadapted] [--errors] [--jobs N] [--cache DIR] [--json OUT]

Every :say and :replies sentence of each domain's protocol (by default every domain under
domains/ and tests/data/domains/) is spoken by espeak-ng in every voice of the set
(runtime/voice/voices.py; `robot` is the robot's own two voices), clean and with seeded white
noise at --snr dB (20 by default), and decoded by pocketsphinx within the JSGF grammar the
compiler generates from that domain (compiler.speech_grammar). --set overrides one decoder
option of runtime.voice.stt.DECODER_OPTIONS (how the settings were chosen, on the development
voices only, and since the adapted means on the tuning voices); --floor the noise floor; --unadapted decodes with the model's own means instead
of those adapted to the development voices (runtime/voice/adapt.py). Decode times are wall-clock
seconds of one decode, the recogniser already built, audio resampling and the noise floor
included; xRT is decode time over audio time, CPU xRT the decoding process's CPU time over it
(what a decode costs, however busy the shared machine). --json writes every hearing (with its
confidence and score) for analysis.
"""
from __future__ import annotations

import argparse
import hashlib
import json
import multiprocessing
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from compiler.build import load_model  # noqa: E402
from compiler.speech_grammar import speech_grammar, spoken_words  # noqa: E402
from runtime.voice.audio import Audio  # noqa: E402
from runtime.voice.loopback import partner_sentences  # noqa: E402
from runtime.voice.noise import with_white_noise  # noqa: E402
from runtime.voice.stt import DEFAULT_CONFIDENCE_THRESHOLD, FLOOR_SNR_DB, Recogniser, confidence, unadapted  # noqa: E402
from runtime.voice.tts import VOICES, Voice, synthesize  # noqa: E402
from runtime.voice.voices import SETS  # noqa: E402
from runtime.voice.wer import word_errors  # noqa: E402

DEFAULT_DOMAINS = [*sorted(p for p in (ROOT / "domains").iterdir() if p.is_dir()),
                   *sorted(p for p in (ROOT / "tests" / "data" / "domains").iterdir() if p.is_dir())]
VOICE_SETS = {**SETS, "robot": tuple(VOICES.values())}
# Speech no domain's grammar holds, for the confidence measure: what it heard is always wrong.
CHATTER = ("What time is it", "The weather is lovely today", "Hello, how are you", "Tell me a story about the sea",
           "I am going home now", "Thank you very much")
STRANGERS_PER_DOMAIN = 8


@dataclass(frozen=True)
class Item:
    domain: str
    voice: Voice
    sentence: str
    snr_db: float | None
    seed: int
    known: bool = True  # False: a sentence outside the domain's grammar, which no hearing gets right


def _spoken(sentence: str, voice: Voice, cache: Path | None) -> Audio:
    """espeak-ng's audio, rounded to 16-bit samples as a WAV file holds it (cached on disk)."""
    path = None
    if cache is not None:
        key = hashlib.sha1(repr((sentence, voice)).encode()).hexdigest()[:20]
        path = cache / f"{key}.npz"
        if path.exists():
            data = np.load(path)
            return Audio(data["samples"].astype(np.float64), int(data["rate"]))
    audio = synthesize(sentence, voice)
    audio = Audio(np.clip(np.round(audio.samples), -32768, 32767), audio.rate)
    if path is not None:
        np.savez(path, samples=audio.samples.astype(np.int16), rate=audio.rate)
    return audio


_STATE: dict = {}


def _init(grammars: dict[str, str], options: dict, floor, cache) -> None:
    _STATE.update(grammars=grammars, options=options, floor=floor, cache=cache, recognisers={})


def _recogniser(domain: str) -> Recogniser:
    if domain not in _STATE["recognisers"]:
        _STATE["recognisers"][domain] = Recogniser(_STATE["grammars"][domain], _STATE["options"], _STATE["floor"])
    return _STATE["recognisers"][domain]


def _hear(item: Item) -> dict:
    recogniser = _recogniser(item.domain)
    audio = _spoken(item.sentence, item.voice, _STATE["cache"])
    if item.snr_db is not None:
        audio = with_white_noise(audio, item.snr_db, item.seed)
        audio = Audio(np.clip(np.round(audio.samples), -32768, 32767), audio.rate)
    start, cpu_start = time.perf_counter(), time.process_time()
    decoding = recogniser.search(audio)
    decode_s, cpu_s = time.perf_counter() - start, time.process_time() - cpu_start
    said = spoken_words(item.sentence)
    return {"domain": item.domain, "known": item.known, "voice": f"{item.voice.name} s{item.voice.speed} p{item.voice.pitch}",
            "snr_db": item.snr_db, "said": " ".join(said), "heard": decoding.text,
            "errors": word_errors(said, decoding.text.split()), "words": len(said),
            "deficit": decoding.deficit if decoding.text else None, "llr": decoding.llr if decoding.text else None,
            "confidence": confidence(decoding),
            "audio_s": audio.duration, "decode_s": decode_s, "cpu_s": cpu_s}


def _value(text: str):
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return {"yes": True, "true": True, "no": False, "false": False}.get(text.lower(), text)


def strangers(grammar_words: set[str], others: list[str]) -> list[str]:
    """Sentences with a word the grammar does not have: the other domains' protocol sentences
    (every STRANGERS_PER_DOMAIN-th of those outside it) and chatter."""
    outside = [s for s in dict.fromkeys(others) if not set(spoken_words(s)) <= grammar_words]
    step = max(1, len(outside) // STRANGERS_PER_DOMAIN)
    return outside[::step][:STRANGERS_PER_DOMAIN] + list(CHATTER)


def run(domains: list[Path], voices, snrs, options: dict, floor, seed: int, jobs: int, cache: Path | None,
        with_strangers: bool = False) -> list[dict]:
    grammars, items, protocols = {}, [], {}
    for path in domains:
        domain = load_model(path)["DOMAIN"]
        grammars[path.name] = speech_grammar(domain)
        protocols[path.name] = partner_sentences(domain)
    for d, path in enumerate(domains):
        sentences = [(s, True) for s in protocols[path.name]]
        if with_strangers:
            others = [s for name, p in protocols.items() if name != path.name for s in p]
            sentences += [(s, False) for s in strangers(set(grammars[path.name].words), others)]
        for v, voice in enumerate(voices):
            for s, (sentence, known) in enumerate(sentences):
                for snr in snrs:
                    items.append(Item(path.name, voice, sentence, snr, seed + 100000 * d + 1000 * v + s, known))
    texts = {name: grammar.text for name, grammar in grammars.items()}
    if jobs <= 1:
        _init(texts, options, floor, cache)
        return [_hear(item) for item in items]
    with multiprocessing.get_context("fork").Pool(jobs, _init, (texts, options, floor, cache)) as pool:
        return pool.map(_hear, items, chunksize=8)


def _row(label: str, noise: str, part: list[dict]) -> str:
    errors, words = sum(h["errors"] for h in part), sum(h["words"] for h in part)
    exact = sum(h["errors"] == 0 for h in part)
    decode = [h["decode_s"] for h in part]
    audio_s = sum(h["audio_s"] for h in part)
    xrt, cpu_xrt = sum(decode) / audio_s, sum(h["cpu_s"] for h in part) / audio_s
    return (f"| {label} | {noise} | {errors / words:.1%} | {errors} / {words} | {exact / len(part):.1%} | "
            f"{exact} / {len(part)} | {np.mean(decode):.3f} | {max(decode):.3f} | {xrt:.3f} | {cpu_xrt:.3f} |")


def report(heard: list[dict], snrs) -> list[str]:
    heard = [h for h in heard if h["known"]]
    lines = ["| domain | noise | WER | errors / words | sentences right | right / heard | decode mean s | max s | ×RT | CPU ×RT |",
             "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    domains = list(dict.fromkeys(h["domain"] for h in heard))
    for snr in snrs:
        noise = "clean" if snr is None else f"{snr:g} dB"
        for domain in domains:
            lines.append(_row(domain, noise, [h for h in heard if h["domain"] == domain and h["snr_db"] == snr]))
        lines.append(_row("**all**", noise, [h for h in heard if h["snr_db"] == snr]))
    return lines


def confidence_report(heard: list[dict], threshold: float) -> list[str]:
    """How many hearings a confidence threshold doubts, among right ones, wrong ones of
    protocol sentences and (always wrong) hearings of sentences outside the grammar."""
    groups = {"right": [h for h in heard if h["known"] and not h["errors"]],
              "misheard": [h for h in heard if h["known"] and h["errors"]],
              "outside": [h for h in heard if not h["known"]]}
    lines = [f"| hearings | heard | confidence < {threshold:g} | share |", "|---|---:|---:|---:|"]
    for name, part in groups.items():
        low = sum(h["confidence"] < threshold for h in part)
        lines.append(f"| {name} | {len(part)} | {low} | {low / len(part) if part else 0:.1%} |")
    return lines


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("domains", nargs="*", metavar="DOMAIN_DIR")
    parser.add_argument("--voices", choices=sorted(VOICE_SETS), default="held-out")
    parser.add_argument("--snr", type=float, default=20.0)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--set", action="append", default=[], metavar="OPTION=VALUE")
    parser.add_argument("--floor", default=str(FLOOR_SNR_DB))
    parser.add_argument("--unadapted", action="store_true", help="the model's own means, not the adapted ones")
    parser.add_argument("--jobs", type=int, default=min(2, multiprocessing.cpu_count()))
    parser.add_argument("--cache", type=Path, help="keep espeak-ng's audio here between runs")
    parser.add_argument("--json", type=Path)
    parser.add_argument("--errors", action="store_true", help="print every misheard sentence")
    parser.add_argument("--no-strangers", action="store_true",
                        help="leave out the sentences outside each grammar (heard only for the confidence table)")
    args = parser.parse_args()
    options = {**(unadapted() if args.unadapted else {}),
               **dict((key, _value(value)) for key, value in (s.split("=", 1) for s in args.set))}
    floor = None if args.floor == "none" else float(args.floor)
    domains = [Path(d) for d in args.domains] or DEFAULT_DOMAINS
    voices = VOICE_SETS[args.voices]
    if args.cache:
        args.cache.mkdir(parents=True, exist_ok=True)
    snrs = (None, args.snr)
    start = time.perf_counter()
    heard = run(domains, voices, snrs, options, floor, args.seed, args.jobs, args.cache,
                not args.no_strangers)
    print(f"{args.voices} voices ({len(voices)}): " + ", ".join(f"{v.name} s{v.speed} p{v.pitch}" for v in voices))
    print(f"options {options or 'as in stt.py'}, floor {floor}; {len(heard)} hearings in {time.perf_counter() - start:.0f} s")
    print("\n".join(report(heard, snrs)))
    print("\n".join(confidence_report(heard, DEFAULT_CONFIDENCE_THRESHOLD)))
    if args.errors:
        for h in heard:
            if h["errors"] and h["known"]:
                print(f"  {h['domain']} {h['voice']} {h['snr_db']}: {h['said']} -> {h['heard']} ({h['confidence']:.2f})")
    if args.json:
        args.json.write_text(json.dumps(heard))
    return 0


if __name__ == "__main__":
    sys.exit(main())
