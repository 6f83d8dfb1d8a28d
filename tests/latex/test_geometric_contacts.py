"""The LaTeX derivation of a model whose contacts are given by geometry (issue 12, item 2)."""

from __future__ import annotations

from symclosure.latex.document import DERIVATIONS, derivation_document


def _contacts_table(text: str) -> str:
    start = text.index("\\paragraph{Contacts}")
    return text[start:text.index("\\end{tabular}", start)]


def test_fig3d_contact_rows_come_from_the_box_and_the_tips():
    text = derivation_document(DERIVATIONS / "fig3d.toml")
    assert "\\paragraph{Object} box: size $\\begin{bmatrix}2 & 2\\end{bmatrix}$" in text
    table = _contacts_table(text)
    # the box 2 wide centred at u_x = 0: face -x at x = -1 touched by the tip of jaw 1, normal +x into the box
    assert ("\\texttt{left} & \\texttt{jaw1}, phalanx 1: point tip \\texttt{tip1} at $\\begin{bmatrix}0 & 0"
            "\\end{bmatrix}$ & face -x at $\\begin{bmatrix}-1 & 0 & 0\\end{bmatrix}$ & $\\begin{bmatrix}1 & 0 & 0"
            "\\end{bmatrix}$") in table
    assert "face +x at $\\begin{bmatrix}1 & 0 & 0\\end{bmatrix}$ & $\\begin{bmatrix}-1 & 0 & 0\\end{bmatrix}$" in table
    assert "\\midrule\n \\\\" not in table  # the row is no longer blank


def test_fig4_disc_contact_points_follow_the_configuration():
    # distal pad of f2 at tan(theta_2/2) = 1/2 touches the disc (centre (0, 2), radius 2) at C + 2 (3/5, 4/5)
    table = _contacts_table(derivation_document(DERIVATIONS / "fig4_disc.toml"))
    assert ("surface at $\\begin{bmatrix}\\frac{6}{5} & \\frac{18}{5} & 0\\end{bmatrix}$ & "
            "$\\begin{bmatrix}- \\frac{3}{5} & - \\frac{4}{5} & 0\\end{bmatrix}$") in table
    assert "palm: palm plane through $\\begin{bmatrix}0 & 0 & 0\\end{bmatrix}$ & surface at" in table
