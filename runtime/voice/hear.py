"""A WAV file of what the partner says → the text the middleware takes, heard within the
grammar the compiler generates from the domain's vocabulary, with the recogniser's confidence."""
from __future__ import annotations

from pathlib import Path
from typing import Any

from compiler.speech_grammar import speech_grammar
from runtime.voice import VoiceError
from runtime.voice.stt import Hearing, hear_file


def domain_grammar(tables: dict[str, Any]) -> str:
    """The JSGF text for a compiled model's domain."""
    domain = tables.get("DOMAIN")
    if not domain or not domain.get("vocabulary"):
        raise VoiceError(f"model {tables.get('MODEL_NAME')}: no vocabulary to hear with (a domain needs a (vocabulary ...) form)")
    try:
        return speech_grammar(domain).text
    except ValueError as error:
        raise VoiceError(str(error)) from None


def hear_with_confidence(wav_path: str | Path, tables: dict[str, Any]) -> Hearing:
    """What the partner said in `wav_path`, as lower-case words, and how sure the recogniser is
    (compare with stt.DEFAULT_CONFIDENCE_THRESHOLD, or the domain's own threshold)."""
    if not Path(wav_path).is_file():
        raise VoiceError(f"{wav_path}: no such file")
    return hear_file(wav_path, domain_grammar(tables))


def hear(wav_path: str | Path, tables: dict[str, Any]) -> str:
    """What the partner said in `wav_path`, as lower-case words."""
    return hear_with_confidence(wav_path, tables).text
