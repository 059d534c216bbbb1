"""The synthetic partners the recogniser is measured on, written down once.

DEVELOPMENT voices are the only ones the decoder's settings (stt.DECODER_OPTIONS, the noise
floor, the confidence threshold) were chosen on. HELD_OUT voices were never used to choose
anything: other espeak-ng accents (Received Pronunciation, Caribbean, Lancaster, West Midlands,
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

SETS = {"development": DEVELOPMENT, "held-out": HELD_OUT}
