"""Contacts given by geometry in ``forces`` and ``show`` (issue 12, item 2; issue 14, item 3)."""

from __future__ import annotations

from pathlib import Path

import sympy

from symclosure.cli import main
from symclosure.model.commands import model_forces

ROOT = Path(__file__).resolve().parents[2]
DER = ROOT / "derivations"


def test_forces_from_geometric_contacts_locate_k_from_the_shapes():
    # Fig. 4 disc (radius 2, centre (0, 2)); finger f2 based at (2, 0), phalanx 1 vertical: it touches the disc at
    # (2, 2), k_1 = 2; joint 2 at (2, 3), phalanx 2 at tan(theta_2/2) = 1/2 touches at C + 2 (3/5, 4/5) = (6/5, 18/5),
    # at distance |(6/5, 18/5) - (2, 3)| = 1 from the joint: k_2 = 1 (as derivations/fig4.toml places them by hand).
    (r,) = model_forces(str(DER / "fig4_disc.toml"), finger="f2")
    assert r.locations == (2, 1)
    (hand_placed,) = model_forces(str(DER / "fig4.toml"), finger="f2")
    assert r.result.forces == hand_placed.result.forces


def test_forces_refuse_a_geometric_contact_that_does_not_touch(capsys):
    status = main(["forces", str(DER / "fig4_disc.toml"), "--at", "theta_2_2=tan_half:1/3"])
    err = capsys.readouterr().err.strip().splitlines()
    assert status == 2 and len(err) == 1
    # the distal line at tan(theta/2) = 1/3 (cos 4/5, sin 3/5): distance 2 cos + sin = 11/5 from the centre, gap 1/5
    assert "contact f2 distal does not touch" in err[0] and "gap = 1/5" in err[0]


def test_forces_with_place_touch_again(capsys):
    status = main(["forces", str(DER / "fig4_disc.toml"), "--at", "theta_2_2=tan_half:1/3", "--place", "theta_2_2",
                   "--finger", "f2"])
    out, err = capsys.readouterr()
    assert status == 0, err
    assert "placed theta_2_2 = tan_half:1/2" in err and "contacts k = (2, 1)" in out


def test_show_prints_tidy_entries(capsys):
    # J of finger f1 of Fig. 4 (eq. 12): J_11 = k_1 = 2 and J_21 = k_2 + l_1 cos(theta_2) = 1 + 3 cos(theta_2_1),
    # J_22 = k_2 = 1; the raw derivation carries them as 2 sin^2 + 2 cos^2 and the like
    assert main(["show", str(DER / "fig4.toml"), "--symbolic"]) == 0
    out = capsys.readouterr().out
    assert "sin(theta_1_1)**2" not in out
    J = out[out.index("J = diag"):out.index("S (eq. 23)")]
    assert "3*cos(theta_2_1) + 1" in J and "2*sin" not in J


def test_tidy_entry_keeps_the_value():
    from symclosure.model.commands import _tidy_entry

    a, b = sympy.symbols("a b", real=True)
    e = sympy.sin(a) ** 3 * sympy.cos(b) + 2 * sympy.sin(a) ** 2 * sympy.sin(b) ** 4 - sympy.cos(a) ** 2
    t = _tidy_entry(e)
    for x, y in ((sympy.Rational(1, 3), sympy.Rational(2, 7)), (1, -2), (sympy.pi / 5, 3)):
        assert sympy.N(e.subs({a: x, b: y}) - t.subs({a: x, b: y}), 50) == 0 or \
            abs(sympy.N(e.subs({a: x, b: y}) - t.subs({a: x, b: y}), 50)) < 1e-45
