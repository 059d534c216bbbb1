from __future__ import annotations

from pathlib import Path

import pytest

from compiler.build import load_model
from runtime.scene_from_domain import scene_spec
from runtime.trial import TrialResult, TrialRunner, TrialSpec

DOMAINS = Path(__file__).resolve().parents[2] / "domains"


class DomainTrials:
    """One domain's protocol trials, run by id in kinematic mode, and what a run shows."""

    def __init__(self, name: str) -> None:
        tables = load_model(DOMAINS / name)
        self.runner = TrialRunner(tables, scene_spec(tables["DOMAIN"]), mode="kinematic")
        self.specs = {t["id"]: TrialSpec.from_domain(t) for t in tables["DOMAIN"]["trials"]}

    def run(self, trial_id: int, inner_speech: bool = True) -> TrialResult:
        return self.runner.run(self.specs[trial_id], inner_speech)

    @staticmethod
    def said(result: TrialResult, kind: str) -> list[str]:
        return [line.text for line in result.lines if line.speaker == "robot" and line.kind == kind]

    @staticmethod
    def executed(result: TrialResult) -> list[tuple[str, str]]:
        return [(a["verb"], a["object"]) for a in result.actions if a["executed"]]


@pytest.fixture(scope="session")
def table_setting() -> DomainTrials:
    return DomainTrials("table_setting")


@pytest.fixture(scope="session")
def household() -> DomainTrials:
    return DomainTrials("household")


@pytest.fixture(scope="session")
def medication() -> DomainTrials:
    return DomainTrials("medication")
