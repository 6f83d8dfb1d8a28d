"""Place mode (issue 12, item 2): solve the object pose or a chosen coordinate so that the contacts touch.

Every expected value is computed here by hand from the drawings' dimensions,
not by the code under test.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import sympy

from symclosure.cli import main
from symclosure.errors import InputError
from symclosure.model.modelfile import load, loads
from symclosure.model.place import place
from symclosure.model.quantities import Angle

ROOT = Path(__file__).resolve().parents[2]
DER = ROOT / "derivations"

# a point tip at height 1/2 on a prismatic jaw (moving along x), against a unit disc that slides along x
TIP = '''
[model]
name = "a point tip on a disc"

[object]
motions = ["u_x"]
shape = { kind = "disc", radius = 1, center = [0, 0] }

[[fingers]]
name = "jaw"
joints = [{ name = "x_1", kind = "prismatic" }]
lengths = [0]
pads = [{ name = "tip", phalanx = 1, kind = "point", point = [0, "1/2"] }]

[[contacts]]
name = "tip"
finger = "jaw"
pad = "tip"
feature = "surface"

[configuration]
u_x = 0
x_1 = "-sqrt(3)/2"
'''


def run(capsys, *argv):
    status = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return status, out, err


def test_fig3d_jaws_opened_then_placed_on_the_moved_box(capsys):
    # the box (width 2) moved to u_x = 1/2: its faces are at -1/2 and 3/2, so the tips must go there
    status, _, err = run(capsys, "certify", DER / "fig3d.toml", "--at", "u_x=1/2")
    assert status == 2 and "contact left does not touch" in err
    m = load(DER / "fig3d.toml")
    p = place(m, ["x_1", "x_2"], {"u_x": "1/2"})
    assert p.values == {"x_1": sympy.Rational(-1, 2), "x_2": sympy.Rational(3, 2)}
    assert p.contacts == ("left", "right") and p.roots == 1
    status, out, err = run(capsys, "certify", DER / "fig3d.toml", "--at", "u_x=1/2", "--place", "x_1,x_2", "--json")
    assert status == 0, err
    assert "placed x_1 = -1/2, x_2 = 3/2" in err
    assert json.loads(out)["verdict"] == "not-form-closed"  # eq. 56 off centre


def test_fig3d_object_pose_placed_between_the_jaws(capsys):
    # jaws at -1/2 and 3/2: the box of half-width 1 is centred at their midpoint, 1/2
    status, out, err = run(capsys, "certify", DER / "fig3d.toml", "--at", "x_1=-1/2,x_2=3/2", "--place", "u_x")
    assert status == 0, err
    assert "placed u_x = 1/2" in err and "not-form-closed (order 1)" in out
    # jaws 5/2 apart cannot both touch a box 2 wide
    status, _, err = run(capsys, "certify", DER / "fig3d.toml", "--at", "x_1=-1/2,x_2=2", "--place", "u_x")
    assert status == 2 and len(err.strip().splitlines()) == 1
    assert "no value of u_x closes contacts left, right" in err


def test_fig4_phalanx_opened_then_placed_back(capsys):
    # Finger f2: base (2, 0), phalanx 1 vertical of length 3, so joint 2 is at (2, 3); phalanx 2 points along
    # (-sin t2, cos t2) and its pad normal is y_2 = (-cos t2, -sin t2). Tangent to the disc (centre (0, 2),
    # radius 2): y_2 . (C - (2, 3)) = 2 cos t2 + sin t2 = 2; with t = tan(t2/2): 4t^2 = 2t, t = 0 or 1/2.
    # t = 0 touches the line x = 2 at (2, 2), below the pad (which starts at y = 3): only t = 1/2 remains.
    status, _, err = run(capsys, "certify", DER / "fig4_disc.toml", "--at", "theta_2_2=tan_half:1/3")
    assert status == 2 and "f2 distal" in err
    m = load(DER / "fig4_disc.toml")
    p = place(m, ["theta_2_2"], {"theta_2_2": "tan_half:1/3"})
    assert p.values == {"theta_2_2": Angle.from_tan_half("1/2")} and p.roots == 1
    assert p.assignments["theta_2_2"] == "tan_half:1/2"
    assert m.matrix.at(m.configuration_with(p.assignments)) == m.matrix.at(m.configuration)


def test_algebraic_roots_and_the_nearest_one(capsys):
    # |(u_x, 0) - (x_1, 1/2)| = 1: u_x = x_1 -+ sqrt(3)/2, two roots; the nearest to u_x = 0 is chosen
    m = loads(TIP, "tip.toml")
    p = place(m, ["u_x"], {"x_1": "-1"})
    assert p.values == {"u_x": -1 + sympy.sqrt(3) / 2} and p.roots == 2
    p = place(m, ["u_x"], {"x_1": "1/3", "u_x": "-1"})  # the configuration's u_x chooses the other root
    assert p.values == {"u_x": sympy.Rational(1, 3) - sympy.sqrt(3) / 2}
    with pytest.raises(InputError, match=r"several placements close contacts tip \(u_x = -sqrt\(3\)/2; "
                                         r"u_x = sqrt\(3\)/2\), equally near"):
        place(m, ["u_x"], {"x_1": "0"})
    # placing the jaw instead: x_1 = u_x +- sqrt(3)/2
    p = place(m, ["x_1"], {"u_x": "1"})
    assert p.values == {"x_1": 1 - sympy.sqrt(3) / 2}
    M = m.matrix.at(m.configuration_with(p.assignments))
    # the normal from the tip (1 - sqrt(3)/2, 1/2) to the centre (1, 0) is (sqrt(3)/2, -1/2): P = sqrt(3)/2
    assert sympy.simplify(M[0, 0] - sympy.sqrt(3) / 2) == 0


def test_pose_continuum_and_idle_coordinates_are_refused():
    m = load(DER / "fig4_disc.toml")
    with pytest.raises(InputError, match=r"a continuum of placements .*\(psi_z free\)"):
        place(m, ["pose"])  # turning the disc about its centre keeps every gap 0
    with pytest.raises(InputError, match=r"no contact gap depends on u_z"):
        place(m, ["u_x", "u_z"])


@pytest.mark.parametrize("argv, message", [
    (["certify", DER / "fig3d.toml", "--place", "q"], "--place q: unknown coordinate 'q'; expected one of"),
    (["certify", DER / "fig3c.toml", "--place", "u_x"], "--place needs contacts given by geometry"),
    (["certify", DER / "matrices" / "eq41.json", "--place", "u_x"], "--place applies to hand models"),
    (["certify", DER / "second_order" / "fig3d.toml", "--place", "u_x"], "not to constraint systems"),
    (["certify", DER / "fig3d.toml", "--place", "u_x,u_x"], "--place: u_x is named twice"),
    (["show", DER / "fig3d.toml", "--place", "u_y"], "no contact gap depends on u_y"),
    (["plot", DER / "fig3d.toml", "--place", "zz", "-o", "never.png"], "--place zz: unknown coordinate"),
])
def test_bad_place_is_one_line_exit_2(capsys, argv, message):
    status, out, err = run(capsys, *argv)
    assert status == 2 and out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1 and message in lines[0] and str(argv[1]) in lines[0]


def test_show_prints_the_placed_configuration(capsys):
    status, out, err = run(capsys, "show", DER / "fig3d.toml", "--at", "u_x=1/2", "--place", "x_1,x_2")
    assert status == 0, err
    assert "placed x_1 = -1/2, x_2 = 3/2" in err and "M at u_x=1/2, x_1=-1/2, x_2=3/2" in out
