"""The partner: says the trial's command, then answers each question the robot says aloud —
with the next of the protocol's replies (the simulated partner), or with what a person types
(`talk`) — or stays silent when there is no answer.

The partner hears only what the robot says overtly, and takes an overt sentence that ends
in a question mark as a question put to it; one that ends in an ellipsis ("…", as "As last
time, I place ... …") is no question but leaves the partner a pause to object in, which the
partner may fill (the same answerer: the next protocol reply, what a person types) or leave
silent. Its words take speech time like the robot's.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from runtime.middleware import Middleware

# Time the partner takes to start answering once the robot has finished its question.
REACTION_S = 0.8
# How the robot ends a sentence it pauses after (see above).
PAUSE = "…"


@dataclass
class Said:
    t: float
    text: str
    duration_s: float


@dataclass(frozen=True)
class Heard:
    """What the partner said as the robot's ears took it: `unclear` when the recogniser's
    confidence was below the robot's hearing threshold."""
    text: str
    unclear: bool = False


Answerer = Callable[[str], "str | Heard | None"]


def is_question(text: str) -> bool:
    """An overt sentence put to the partner, which the partner answers."""
    return text.rstrip().endswith("?")


def leaves_room(text: str) -> bool:
    """An overt sentence after which the robot pauses for the partner to object, if they want."""
    return text.rstrip().endswith(PAUSE)


def protocol_answers(replies: tuple[str, ...]) -> Answerer:
    """Answers in the protocol's order, one per question; silence once they run out."""
    queue = list(replies)
    return lambda question: queue.pop(0) if queue else None


@dataclass
class Partner:
    command: str | Heard
    answer: Answerer
    middleware: Middleware
    on_say: Callable[[Said], None] | None = None
    said: list[Said] = field(default_factory=list)
    questions: int = 0

    def start(self, audio, at_s: float = 0.0) -> None:
        self._say(audio, self.command, at_s)

    def hear(self, audio, text: str, start_s: float, duration_s: float) -> None:
        """The robot said `text` aloud; answer it if it is a question, or object if it leaves room."""
        if is_question(text):
            self.questions += 1
        elif not leaves_room(text):
            return
        at = start_s + duration_s + REACTION_S
        reply = self.answer(text)
        if reply:
            self._say(audio, reply, at)
        else:
            self.middleware.feed_silence(audio, at)

    def answers_given(self) -> tuple[str, ...]:
        return tuple(s.text for s in self.said[1:])

    def _say(self, audio, heard: str | Heard, at_s: float) -> None:
        heard = heard if isinstance(heard, Heard) else Heard(heard)
        said = Said(at_s, heard.text, self.middleware.duration_s(heard.text))
        self.said.append(said)
        self.middleware.feed(audio, heard.text, at_s, heard.unclear)
        if self.on_say is not None:
            self.on_say(said)
