"""From a sentence to sounds: tokenise, tag each word's part of speech from the domain's
vocabulary, drop the stop-words, and give the audicon the rest as external word sounds at
the onsets the whole sentence would have when spoken (stop-words take time too). A short
silence after the last word tells the listener that the speaker's turn is over, as voice
activity detection does for a speech recogniser."""
from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any, Callable

from compiler.domain import UNCLEAR_SYNTAX

# How long the speaker must stay silent before the listener takes the turn as over.
END_OF_TURN_PAUSE_S = 0.5
SILENCE = "SILENCE"
PRONOUN = "PRONOUN"


@dataclass(frozen=True)
class TaggedWord:
    text: str
    pos: str | None  # VERB, NOUN, POSITION, ANSWER; None for a word the vocabulary lacks
    stop: bool
    onset_s: float
    duration_s: float


def tokenise(sentence: str) -> list[str]:
    return re.findall(r"[a-z]+(?:'[a-z]+)?", sentence.lower())


@dataclass
class Middleware:
    vocabulary: dict[str, dict[str, Any]]
    stop_words: frozenset[str]
    articulation_s: Callable[[str], float]

    @classmethod
    def for_domain(cls, domain: dict[str, Any], articulation_s: Callable[[str], float]) -> "Middleware":
        return cls(domain["vocabulary"], frozenset(domain["stop_words"]), articulation_s)

    def tag(self, sentence: str, start_s: float = 0.0) -> list[TaggedWord]:
        words, t = [], start_s
        for token in tokenise(sentence):
            upper = token.upper()
            duration = self.articulation_s(token)
            entry = self.vocabulary.get(upper)
            words.append(TaggedWord(token, entry["pos"] if entry else None, upper in self.stop_words, t, duration))
            t += duration
        return words

    def content(self, sentence: str, start_s: float = 0.0) -> list[TaggedWord]:
        """The words the model hears: not the stop-words, nor a pronoun (runtime.requests
        resolves one to the words it stands for before)."""
        return [w for w in self.tag(sentence, start_s) if not w.stop and w.pos != PRONOUN]

    def duration_s(self, sentence: str) -> float:
        return sum(self.articulation_s(token) for token in tokenise(sentence))

    def feed(self, audio, sentence: str, start_s: float, unclear: bool = False) -> float:
        """Schedule the sentence's content words and the end-of-turn silence; return the time
        the silence is detected (the turn is over for the listener). A sentence the recogniser
        was not sure of (`unclear`) reaches the audicon as one sound that says so, lasting as
        long as the sentence, instead of words the robot might act on."""
        if unclear:
            audio.new_word_sound(UNCLEAR_SYNTAX, start_s)
        else:
            for word in self.content(sentence, start_s):
                audio.new_word_sound(word.text, word.onset_s)
        return self.feed_silence(audio, start_s + self.duration_s(sentence))

    def feed_silence(self, audio, start_s: float) -> float:
        pause_ms = round(END_OF_TURN_PAUSE_S * 1000)
        audio.new_sound(None, pause_ms, pause_ms, 0, start_s, "EXTERNAL", SILENCE, "SILENCE")
        return start_s + END_OF_TURN_PAUSE_S
