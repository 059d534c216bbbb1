"""The synthetic partners the recogniser is measured on, written down once.

DEVELOPMENT voices are the ones the acoustic model's means were adapted to (runtime/voice/adapt.py)
and the decoder's settings (stt.DECODER_OPTIONS, the noise floor) first chosen on. TUNING voices are
development voices too, added when the adapted means heard DEVELOPMENT almost perfectly (so that it
could no longer tell settings apart): no adaptation ever saw them, and the grammar's weights, the
empty-hearing retry and the confidence's fit were chosen on them. HELD_OUT voices were never used
to choose anything: other espeak-ng accents (Received Pronunciation, Caribbean, Lancaster, West Midlands,
New York), variants absent from the development set, and rates and pitches next to and outside
its range. bench/voice.py measures both; the goals of issue 16 are judged on HELD_OUT.
"""
from __future__ import annotations

from runtime.voice.tts import Voice

# Accents en-us, en-gb, en-gb-scotland; female f1-f4, male m1-m7 and Klatt 1-4 variants;
# rates 130-200 words per minute, pitches 30-80.
DEVELOPMENT: tuple[Voice, ...] = (
    Voice("en-us", 175, 50),
    Voice("en-gb", 150, 40),
    Voice("en-gb-scotland", 170, 60),
    Voice("en-us+f1", 160, 70),
    Voice("en-us+f2", 190, 55),
    Voice("en-gb+f3", 140, 80),
    Voice("en-us+f4", 200, 65),
    Voice("en-us+m1", 180, 35),
    Voice("en-gb+m2", 165, 45),
    Voice("en-us+m3", 130, 50),
    Voice("en-us+m4", 185, 30),
    Voice("en-gb-scotland+m5", 155, 55),
    Voice("en-us+m6", 195, 40),
    Voice("en-us+m7", 145, 35),
    Voice("en-us+klatt", 175, 50),
    Voice("en-gb+klatt2", 160, 60),
    Voice("en-us+klatt3", 135, 45),
    Voice("en-us+klatt4", 190, 75),
)

# Variants neither set above has, in the development accents only (en-us, en-gb-scotland, and
# en: espeak-ng ignores a variant after "en-gb", so en-gb+f3 above is plain en-gb), at rates
# 120-215 and pitches 25-90, the range the held-out voices span.
TUNING: tuple[Voice, ...] = (
    Voice("en-us+Andy", 170, 60),
    Voice("en+Annie", 150, 85),
    Voice("en-gb-scotland+robert", 160, 30),
    Voice("en-us+steph2", 180, 70),
    Voice("en+travis", 205, 45),
    Voice("en-us+aunty", 125, 90),
    Voice("en-us+max", 210, 25),
    Voice("en+paul", 140, 55),
    Voice("en-us+Michael", 190, 40),
    Voice("en-gb-scotland+linda", 165, 75),
    Voice("en-us+john", 120, 50),
    Voice("en+Jacky", 215, 60),
)

# Accents and variants the development set does not have, at other rates and pitches
# (some outside the development range: 120 and 215 words per minute, pitch 20 and 90).
HELD_OUT: tuple[Voice, ...] = (
    Voice("en-gb-x-rp", 165, 50),
    Voice("en-029", 150, 45),
    Voice("en-gb-x-gbclan", 175, 40),
    Voice("en-gb-x-gbcwmd", 140, 60),
    Voice("en-us-nyc", 185, 55),
    Voice("en-us+f5", 170, 75),
    Voice("en-gb-x-rp+f4", 120, 90),
    Voice("en-us+m8", 160, 20),
    Voice("en-029+m3", 205, 65),
    Voice("en-us+klatt6", 215, 50),
    Voice("en-gb-x-rp+klatt5", 155, 35),
    Voice("en-us-nyc+steph", 145, 70),
)

SETS = {"development": DEVELOPMENT, "tuning": TUNING, "held-out": HELD_OUT}
