r"""The Fig. 4 hand holding a disc, then an ellipse of the same width (issue 12, item 6).

The hand of ``derivations/fig4_disc.toml`` (two tendon fingers of two phalanges,
non-backdrivable inputs) has n_k = 7 < g + 1 = 8 rows: never form-closed at first
order (eq. 51), whatever the object. So the hand is changed here, as
docs/geometry.rst says: every joint also carries a ratchet that stops it opening
(theta' >= 0, eq. 26-27), giving n_k = 11.

Independent calculation (here, not by the code under test):

* the disc (radius 2, centre C = (0, 2)): every contact normal passes through C, so
  turning about C, u = (2 psi, 0) for a turn psi about the palm origin, moves no
  contact: first order leaves z = (2, 0, 1, 0, 0, 0, 0) free, and along the turn
  about C every gap stays exactly 0, so the second-order form on z vanishes;
* the ellipse of the same width (semi-axes 2 and b = 7/3, centre (0, 7/3), on the
  palm): the proximal pads x = +-2 touch it at (+-2, 7/3). The distal pad of f2 starts
  at J = (2, 3) with normal n = (-cos t, -sin t) (t = theta_2); tangency
  n.(C - J) = sqrt(4 cos^2 t + b^2 sin^2 t) gives 4 (3 - b) cos t = (6b - 9) sin t,
  tan t = 8/15 for b = 7/3: tan(t/2) = 1/4, the file's configuration. The contact
  point C - A n / h (A = diag(4, b^2), h = 106/51) is (90/53, 189/53), so the
  contact row is [n, p x n] = [-15/17, -8/17, 2115/901]. These normals are not
  concurrent: nothing turns freely, and the grasp is form-closed already at first
  order.
"""

from __future__ import annotations

import json
from pathlib import Path

import sympy

from symclosure.cli import main
from symclosure.model.modelfile import loads

ROOT = Path(__file__).resolve().parents[2]
DER = ROOT / "derivations"

_RATCHETS = '''    { name = "ratchet 1,1", kind = "ratchet", at = "theta_1_1", direction = 1 },
    { name = "ratchet 2,1", kind = "ratchet", at = "theta_2_1", direction = 1 },
    { name = "ratchet 1,2", kind = "ratchet", at = "theta_1_2", direction = 1 },
    { name = "ratchet 2,2", kind = "ratchet", at = "theta_2_2", direction = 1 },
]'''


def _hand(ellipse: bool) -> str:
    text = (DER / "fig4_disc.toml").read_text()
    text = text.replace('direction = 1 },\n]', 'direction = 1 },\n' + _RATCHETS, 1)
    assert _RATCHETS in text
    if ellipse:
        text = text.replace('shape = { kind = "disc", radius = 2, center = [0, 2] }',
                            'shape = { kind = "ellipse", axes = [2, "7/3"], center = [0, "7/3"] }')
        text = text.replace('theta_2_1 = "tan_half:1/2"', 'theta_2_1 = "tan_half:1/4"')
        text = text.replace('theta_2_2 = "tan_half:1/2"', 'theta_2_2 = "tan_half:1/4"')
        assert "ellipse" in text and text.count("tan_half:1/4") == 2
    return text


def _certify(tmp_path, capsys, ellipse: bool) -> dict:
    path = tmp_path / ("ellipse.toml" if ellipse else "disc.toml")
    path.write_text(_hand(ellipse))
    status = main(["certify", str(path), "--json"])
    out, err = capsys.readouterr()
    assert status == 0, err
    return json.loads(out)


def test_the_ellipse_contact_row_is_the_hand_calculation():
    m = loads(_hand(True), "ellipse.toml")
    M = m.matrix.at(m.configuration)  # the contacts are proved to touch at tan(theta_2/2) = 1/4
    row = list(m.matrix.rows).index("contact f2 distal (f2, phalanx 2)")
    assert list(M[row, :3]) == [sympy.Rational(-15, 17), sympy.Rational(-8, 17), sympy.Rational(2115, 901)]


def test_disc_and_ellipse_of_the_same_width_differ(tmp_path, capsys):
    disc = _certify(tmp_path, capsys, ellipse=False)
    # the disc: undetermined at first order with the turn about its centre free, and the second-order form
    # vanishes on it (the gaps stay 0): not decided at order 2 (an exact escape needs a curved path)
    assert disc["order"] == 2 and disc["verdict"] == "undetermined"
    assert disc["second_order"]["basis"] == [["2", "0", "1", "0", "0", "0", "0"]]
    assert disc["second_order"]["reduced_form"] == [["0"]]
    ellipse = _certify(tmp_path, capsys, ellipse=True)
    # the ellipse: the normals are not concurrent, nothing turns freely: form-closed (first order already)
    assert ellipse["verdict"] == "form-closed" and ellipse["order"] == 1
