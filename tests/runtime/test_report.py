"""The report's pictures: each timeline bar carries what was said or done, and the RI/tr plot
puts the paper's figures beside this run's."""
from types import SimpleNamespace

import numpy as np
from PIL import Image

from runtime import report
from runtime.trial import Line, LineKind, Speaker

PAPER_BLUE = (0x4C, 0x72, 0xB0)


def _trial():
    lines = [Line(0.0, Speaker.PARTNER, LineKind.PARTNER, "Give me the wallet", 0.8),
             Line(1.6, Speaker.ROBOT, LineKind.INNER, "Maybe I can use the left arm and turn to the shelf", 1.2),
             Line(9.0, Speaker.ROBOT, LineKind.OVERT, "Done!", 0.4)]
    actions = [{"t": 3.0, "verb": "hand-over", "object": "wallet", "arm": "left", "duration_s": 5.5,
                "executed": True, "base_moves": [{"t": 3.0, "duration_s": 1.2, "dx": 0.1, "dy": 0.0, "dyaw": -1.0}]}]
    return SimpleNamespace(lines=lines, actions=actions, inner_speech=True,
                           spec=SimpleNamespace(id=11, say="Give me the wallet"))


def test_every_timeline_bar_is_labelled_with_what_was_said_or_done(tmp_path, monkeypatch):
    drawn = []
    subplots = report.plt.subplots

    def keep(*args, **kwargs):
        fig, ax = subplots(*args, **kwargs)
        drawn.append(ax)
        return fig, ax

    monkeypatch.setattr(report.plt, "subplots", keep)
    report.timeline(_trial(), tmp_path / "t.png")
    labels = [t.get_text() for t in drawn[0].texts]
    assert labels == ["Give me the wallet", "Maybe I can use the left…", "Done!",
                      "hand-over wallet (left ar…"]
    assert all(len(label) <= 26 for label in labels)
    assert Image.open(tmp_path / "t.png").format == "PNG"


def _blue_pixels(path) -> int:
    pixels = np.asarray(Image.open(path).convert("RGB")).astype(int)
    return int((np.abs(pixels - PAPER_BLUE).sum(axis=2) < 12).sum())


def test_the_ri_tr_plot_shows_the_papers_figures_beside_this_run(tmp_path):
    blocks = [SimpleNamespace(inner_speech=True, ri=0.933, tr_true=30, n=30),
              SimpleNamespace(inner_speech=False, ri=0.433, tr_true=13, n=30)]
    references = {"INNER-SPEECH": {"ri": 0.867, "tr": 28}, "NO-INNER-SPEECH": {"ri": 0.6, "tr": 12}}
    report._bars(blocks, references, tmp_path / "with.png")
    report._bars(blocks, {}, tmp_path / "without.png")
    assert _blue_pixels(tmp_path / "with.png") > 2000
    assert _blue_pixels(tmp_path / "without.png") == 0
