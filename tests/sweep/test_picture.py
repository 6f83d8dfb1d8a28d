"""Sweep pictures say what they draw: the grid range, what a margin's sign means, why boundaries are missing."""

from pathlib import Path

import pytest

from symclosure.cli import main
from symclosure.sweep.picture import CELL_CAPTION, MARGIN_CAPTION, WHY_EXACT

ROOT = Path(__file__).resolve().parents[2]
FIG3C = str(ROOT / "derivations" / "fig3c.toml")
MODEL = str(Path(__file__).parent / "data" / "fig3d_width.toml")
FOLLOW = ["--at", "x_1=u_x-width/2", "--at", "x_2=u_x+width/2"]


@pytest.fixture
def figures(monkeypatch):
    """The figures drawn, kept open instead of closed."""
    import matplotlib.pyplot as plt

    kept, close = [], plt.close
    monkeypatch.setattr(plt, "close", lambda fig=None: kept.append(fig))
    yield kept
    for fig in kept:
        close(fig)


def test_the_strip_is_clipped_to_the_grid_and_the_margin_sign_is_explained(tmp_path, figures, capsys):
    assert main(["sweep", FIG3C, "--vary", "x_1=-1/5..1/5:5", "--workers", "1", "--plot", str(tmp_path / "s.png")]) == 0
    (fig,) = figures
    top, strip = fig.axes[:2]
    assert strip.get_xlim() == pytest.approx((-0.2, 0.2))  # not -0.25..0.25: the cells at the ends are halves
    caption = fig._suptitle.get_text()
    assert CELL_CAPTION in caption
    assert MARGIN_CAPTION in caption.replace("\n", " ")
    assert "< 0: not form-closed" in MARGIN_CAPTION and "0: undetermined" in MARGIN_CAPTION


def test_missing_boundaries_are_explained_plainly(tmp_path, figures, capsys):
    out = tmp_path / "f.svg"
    assert main(["sweep", MODEL, "--vary", "u_x=-1/20..1/20:3", *FOLLOW, "--workers", "1", "--order", "1",
                 "--no-margin", "--plot", str(out)]) == 0
    caption = " ".join(figures[0]._suptitle.get_text().split())
    assert "no exact boundaries: an --at coordinate follows u_x; " + WHY_EXACT in caption
    assert "not for this axis" not in caption
    assert all(len(line) <= 110 for line in figures[0]._suptitle.get_text().splitlines()[1:])  # wrapped, not cut


def test_a_map_is_clipped_to_both_grid_ranges(tmp_path, figures, capsys):
    assert main(["sweep", MODEL, "--vary", "u_x=-1/20..1/20:3", "--vary", "width=2..5/2:2", *FOLLOW, "--order", "1",
                 "--no-margin", "--workers", "1", "--plot", str(tmp_path / "m.png")]) == 0
    ax = figures[0].axes[0]
    assert ax.get_xlim() == pytest.approx((-0.05, 0.05)) and ax.get_ylim() == pytest.approx((2.0, 2.5))
    assert "no exact boundaries: an --at coordinate follows the varied names" in figures[0]._suptitle.get_text()
