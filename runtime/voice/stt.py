"""Speech in: pocketsphinx decodes a WAV file, restricted to a JSGF grammar, with the en-us
acoustic model and dictionary its wheel ships (never a download). Each hearing carries a
confidence, so that a caller can ask the speaker to repeat rather than act on a guess."""
from __future__ import annotations

import math
import re
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any, Mapping

from compiler.speech_grammar import SPOKEN_WORD
from runtime.voice import VoiceError
from runtime.voice.audio import Audio, read_wav, resampled
from runtime.voice.noise import with_white_noise

RATE = 16000  # the acoustic model's sample rate
# Settings chosen with bench/voice.py on the development voices only (runtime/voice/voices.py),
# by word error rate over every domain's protocol, clean and at 20 dB SNR; then measured once on
# the held-out voices (BENCHMARKS.md, Voice). One option at a time from the previous settings:
# * pip 2.5 (phoneme insertion "penalty" above 1, a bonus per phoneme): the largest effect — at 1 and 2
#   the article "the" was heard as the one-phoneme "a" (and "no" gained "i do" less often at 2.5);
#   half the development voices went 7.2% → 1.7% WER clean. 3 was as good, 4-10 worse.
# * topn 8 Gaussians per senone (4): 7.2% → 6.6%, with pip 2.5: a few tenths; 16 no better, slower.
# * wip 0.05 (0.2; pocketsphinx's 0.65 worse): 1.7% → 1.4% clean, 1.7% at 20 dB.
# * kept: fsgusealtpron off (on: +0.2%), bestpath off (lattice rescoring cost ten times the
#   search), default beams (1e-80 wider: -0.1% clean, +0.2% noisy, +15% time; 1e-30 narrower:
#   +1.7%), lw 6.5 (3 and 10 both worse), silprob and fillprob (no effect), fsgusefiller on (off:
#   25% WER, breaths and pauses have nowhere to go).
# * no effect or not settable: cmn and remove_noise come from the acoustic model's feat.params
#   (batch CMN, spectral noise removal), which overrides them, so live CMN with a -cmninit
#   warm-up cannot be chosen for whole files (it would matter only for streaming). pocketsphinx
#   5 has no -vtln search, only a fixed frequency warp (warp_type inverse_linear, warp_params):
#   1.1 and 1.15 were within noise of none, 0.9 worse, so none is used.
# * mean: the model's Gaussian means MAP-adapted to the development voices reading a text with no
#   command and no domain word (runtime/voice/adapt.py). Chosen over a global MLLR transform
#   estimated from the same data: with the voices split in two, adapted on one half and heard on
#   the other, WER 1.9% -> 0.04% clean and 2.4% -> 0.04% at 20 dB (MLLR: 1.0%, 1.0%). Split by
#   accent instead (adapted on the 12 en-us voices, heard in the 6 en-gb ones) MLLR did better
#   (3.3% -> 1.7% clean, MAP 5.5%), but on the held-out voices, measured after, MLLR estimated
#   on all 18 heard 5.8% clean and 6.8% at 20 dB against MAP's 2.7% and 3.6% (BENCHMARKS.md).
#   A per-speaker frequency warp chosen by likelihood (the best total score over a speaker's hearings among
#   warps 0.8-1.3) was measured too: 1.5% -> 1.4% on the unadapted model, not kept. The other
#   settings above were chosen before the adaptation, on the unadapted model.
ADAPTED_MEANS = Path(__file__).resolve().parent / "adaptation" / "means"
DECODER_OPTIONS: dict[str, Any] = {"cmn": "batch", "bestpath": False, "fsgusealtpron": False, "pip": 2.5, "topn": 8, "wip": 0.05,
                                   "mean": str(ADAPTED_MEANS)}
# When the grammar's search ends with no path to a final state (its beams pruned every one of them:
# a short "no" whose long vowel a voice outside the adaptation stretches), the same search again with
# these wider beams, for the words only (Recogniser.search); the retry costs a second decoder, built
# the first time it is needed. On the tuning voices WER 3.6% -> 2.9% clean, 6.0% -> 5.2% at 20 dB.
WIDE_BEAMS: dict[str, Any] = {"beam": 1e-80, "wbeam": 1e-60, "pbeam": 1e-80}
# Synthetic or studio audio has digital silence, which the model (trained on recorded speech)
# never saw; a noise floor 25 dB below the speech keeps those frames in its range, and leaves
# audio that is noisier already almost as it is.
FLOOR_SNR_DB = 25.0
FLOOR_SEED = 0

# Confidence (Recogniser.hear): the grammar path's acoustic score against a free phoneme loop's over
# the same frames (a log-likelihood ratio per frame, `Decoding.llr`), through a logistic. Of the
# measures tried (on the unadapted model) it separated right from wrong hearings best (area under
# the ROC 0.86 for protocol sentences misheard, 0.97 for speech outside the grammar; the per-frame
# score deficit without the phoneme loop 0.85 and 0.96; the worst or median word's ratio
# 0.74-0.87). The phoneme loop doubles the decode time, and runs only when a confidence is asked.
# The logistic's midpoint and scale were fitted (right hearings against wrong ones, the two
# classes weighted equally) on the tuning voices (runtime/voice/voices.py), which no adaptation
# saw: every domain's protocol, clean and at 20 dB, and sentences outside each grammar. Fitted
# before on development voices, which the adapted means now fit almost perfectly, it doubted 41% of
# the right hearings of the held-out voices (BENCHMARKS.md, Voice).
CONFIDENCE_MIDPOINT = -24.8
CONFIDENCE_SCALE = 4.5
# Below this a hearing should be doubted (the robot asks again): the point where as many right
# hearings of the tuning voices are doubted (15%) as wrong ones accepted (15%; it catches 60% of
# the misheard protocol sentences and 88% of the hearings of speech outside the grammar).
DEFAULT_CONFIDENCE_THRESHOLD = 0.55


@dataclass(frozen=True)
class Hearing:
    """What was heard, as lower-case words, and how sure the recogniser is of it (0..1)."""
    text: str
    confidence: float


@dataclass(frozen=True)
class Decoding:
    """One decode's raw result: the words, the utterance's length in frames, the grammar path's
    score and (when asked for) the free phoneme loop's, both in pocketsphinx's log units relative
    to the best-scoring state of each frame."""
    text: str
    frames: int
    log_score: float
    phone_log_score: float | None = None

    @property
    def deficit(self) -> float:
        """How far below the best state per frame the grammar's path stayed (per frame)."""
        return -self.log_score / self.frames if self.frames else math.inf

    @property
    def llr(self) -> float | None:
        """The grammar path's score over the phoneme loop's, per frame: high when the words fit the
        sound, far lower when the grammar forced its words onto other speech or noise."""
        if self.phone_log_score is None or not self.frames or not self.text:
            return None
        return (self.log_score - self.phone_log_score) / self.frames


def confidence(decoding: Decoding) -> float:
    """0..1 from the log-likelihood ratio; nothing heard (no path through the grammar) is 0."""
    llr = decoding.llr
    if llr is None or not math.isfinite(llr):
        return 0.0
    return 1.0 / (1.0 + math.exp(-(llr - CONFIDENCE_MIDPOINT) / CONFIDENCE_SCALE))


def model_dir() -> Path:
    """The en-us model pocketsphinx's wheel ships: dictionary, language models and en-us/ (acoustic)."""
    try:
        from pocketsphinx import get_model_path
    except ImportError:
        raise VoiceError("pocketsphinx is not installed: `make` installs the project's dependencies") from None
    return Path(get_model_path()) / "en-us"


def unadapted() -> dict[str, Any]:
    """Options that decode with the model's own means, as before adaptation (for comparison)."""
    return {"mean": str(model_dir() / "en-us" / "means")}


class _Searches:
    """One pocketsphinx decoder with two searches over the same frames: the grammar, and a free
    phoneme loop to compare against."""

    def __init__(self, grammar_text: str, settings: Mapping[str, Any], phonemes: bool = True):
        try:
            from pocketsphinx import Config, Decoder
        except ImportError:
            raise VoiceError("pocketsphinx is not installed: `make` installs the project's dependencies") from None
        self.decoder = Decoder(Config(lm=None, **settings))
        self.logmath = self.decoder.get_logmath()
        missing = [w for w in _grammar_words(grammar_text) if self.decoder.lookup_word(w) is None]
        if missing:
            raise VoiceError(f"words missing from the recogniser's dictionary: {', '.join(missing)}")
        try:
            self.decoder.add_jsgf_string("grammar", grammar_text)
        except (RuntimeError, ValueError) as error:
            raise VoiceError(f"the recogniser rejected the grammar: {error}") from None
        if phonemes:
            # Every phoneme after every other with equal probability: the loop the confidence was
            # fitted against (the model's phoneme bigram is not what "any sound at all" means here).
            self.decoder.add_allphone_file("phonemes")
        self.decoder.activate_search("grammar")

    def run(self, pcm: bytes, search: str) -> tuple[str | None, float]:
        if self.decoder.current_search() != search:
            self.decoder.activate_search(search)
        # The acoustic model's feat.params turns on spectral noise removal, whose noise estimate
        # would otherwise carry over from one utterance to the next (and make a hearing depend on
        # the ones before it): every search starts from a fresh one.
        self.decoder.reinit_feat()
        self.decoder.start_utt()
        self.decoder.process_raw(pcm, full_utt=True)
        self.decoder.end_utt()
        hyp = self.decoder.hyp()
        if hyp is None or hyp.score <= 0:
            return None, -math.inf
        return hyp.hypstr, float(self.logmath.log(hyp.score))

    def search(self, pcm: bytes, phone_loop: bool) -> Decoding:
        text, log_score = self.run(pcm, "grammar")
        frames = self.decoder.n_frames()
        if text is None:
            return Decoding("", frames, -math.inf)
        return Decoding(text.lower(), frames, log_score, self.run(pcm, "phonemes")[1] if phone_loop else None)


class Recogniser:
    """Decodes audio within one grammar: the decoder's settings first, wider beams where those
    find no path through the grammar."""

    def __init__(self, grammar_text: str, options: Mapping[str, Any] | None = None,
                 floor_snr_db: float | None = FLOOR_SNR_DB):
        self.grammar_text = grammar_text
        self.settings = {**DECODER_OPTIONS, **(options or {}), "loglevel": "FATAL"}
        self.floor_snr_db = floor_snr_db
        self.searches = _Searches(grammar_text, self.settings)
        self._wide: _Searches | None = None

    @property
    def wide(self) -> _Searches:
        if self._wide is None:
            self._wide = _Searches(self.grammar_text, {**self.settings, **WIDE_BEAMS}, phonemes=False)
        return self._wide

    def pcm(self, audio: Audio) -> bytes:
        """The audio as the decoder takes it: 16-bit samples at the model's rate, on the noise floor."""
        speech = resampled(audio, RATE)
        if self.floor_snr_db is not None:
            speech = with_white_noise(speech, self.floor_snr_db, FLOOR_SEED)
        return speech.pcm16()

    def search(self, audio: Audio, phone_loop: bool = True) -> Decoding:
        if not len(audio.samples):
            return Decoding("", 0, -math.inf)
        pcm = self.pcm(audio)
        decoding = self.searches.search(pcm, phone_loop)
        # What only the wider beams find is the decoder's guess, not a hearing it supports: it has
        # no phoneme loop to compare against, so its confidence is 0 and the robot asks again
        # (white noise alone is heard there as "no", as well as the word fits it).
        return decoding if decoding.text else self.wide.search(pcm, phone_loop=False)

    def hear(self, audio: Audio) -> Hearing:
        """What was said in `audio`, with the recogniser's confidence in it."""
        decoding = self.search(audio)
        return Hearing(decoding.text, confidence(decoding))

    def decode(self, audio: Audio) -> str:
        """The words alone (no phoneme loop: half the time)."""
        return self.search(audio, phone_loop=False).text


def _grammar_words(grammar_text: str) -> list[str]:
    """The words of a rule grammar: what its rule bodies hold besides <rule> names and operators."""
    bodies = [line.split("=", 1)[1] for line in grammar_text.splitlines() if "=" in line]
    return sorted({w for body in bodies for w in SPOKEN_WORD.findall(re.sub(r"<[^>]*>", " ", body))})


@lru_cache(maxsize=4)
def recogniser(grammar_text: str) -> Recogniser:
    return Recogniser(grammar_text)


def transcribe(wav_path: str | Path, grammar_text: str) -> str:
    """The words pocketsphinx hears in a WAV file, in lower case, within the grammar."""
    return recogniser(grammar_text).decode(read_wav(wav_path))


def hear_file(wav_path: str | Path, grammar_text: str) -> Hearing:
    """What pocketsphinx hears in a WAV file within the grammar, with its confidence."""
    return recogniser(grammar_text).hear(read_wav(wav_path))
