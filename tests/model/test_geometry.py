"""Shapes in model files and contacts from the pose (issue 12, items 1, 2, 5)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
import sympy

from symclosure.errors import InputError
from symclosure.model import shapes
from symclosure.model.modelfile import load, loads

ROOT = Path(__file__).resolve().parents[2]
DER = ROOT / "derivations"

JAWS = '''
[object]
motions = ["u_x"]
shape = {shape}

[[fingers]]
name = "jaw1"
joints = [{{ name = "x_1", kind = "prismatic" }}]
lengths = [{length}]
pads = [{pad}]

[[contacts]]
name = "left"
finger = "jaw1"
pad = "tip"
feature = "{feature}"

[configuration]
x_1 = {x1}
'''


def jaw(shape='{ kind = "box", size = [2, 2] }', pad='{ name = "tip", phalanx = 1, kind = "point", point = [0, 0] }',
        feature="face -x", x1=-1, length=0):
    return loads(JAWS.format(shape=shape, pad=pad, feature=feature, x1=x1, length=length), "jaw.toml")


# --------------------------------------------------------------------------- item 1: shapes


@pytest.mark.parametrize("shape, message", [
    ('{ kind = "disc", radius = 0 }', "radius = 0: zero or negative size"),
    ('{ kind = "box", size = [2, 0] }', "size[1] = 0: zero or negative size"),
    ('{ kind = "ellipse", axes = [2, "-1"] }', "axes[1] = -1: zero or negative size"),
    ('{ kind = "cylinder", radius = 1, height = 0 }', "height = 0"),
    ('{ kind = "polygon", vertices = [[0, 0], [1, 1], [2, 2]] }', "vertices 1, 2, 3 are collinear"),
    ('{ kind = "polygon", vertices = [[0, 0], [1, 0], [1, 0], [0, 1]] }', "vertices 2 and 3 are the same point"),
    ('{ kind = "polygon", vertices = [[0, 0], [2, 0], [1, "1/2"], [1, 2]] }', "not convex"),
    ('{ kind = "polyhedron", vertices = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]] }', "coplanar"),
    ('{ kind = "polyhedron", vertices = [[0, 0, 0], [2, 0, 0], [0, 2, 0], [0, 0, 2], ["1/4", "1/4", "1/4"]] }',
     "vertex 5 is not a corner"),
    ('{ kind = "sphere", radius = "x_1" }', "radius: unknown name 'x_1'"),
])
def test_degenerate_shapes_are_one_line_naming_the_item(shape, message):
    with pytest.raises(InputError) as e:
        jaw(shape=shape, feature="surface")
    text = str(e.value)
    assert text.startswith("jaw.toml: ") and message in text and "\n" not in text


@pytest.mark.parametrize("pad, message", [
    ('{ name = "tip", phalanx = 1, kind = "point", point = [2, 0] }', r"x = 2 is outside the phalanx \(length 0\)"),
    ('{ name = "tip", phalanx = 1, kind = "flat", from = [0, 1], to = [0, 1] }', "the same point"),
    ('{ name = "tip", phalanx = 1, kind = "rounded", center = [0, 0], radius = 0 }', "radius = 0"),
    ('{ name = "tip", phalanx = 2, kind = "point", point = [0, 0] }', "expected a phalanx number 1..1"),
])
def test_bad_pads(pad, message):
    with pytest.raises(InputError, match=message):
        jaw(pad=pad)


def test_curve_not_smooth_at_the_contact():
    # a quarter superellipse x = cos(t)^(1/2), y = sin(t)^(1/2): y' is infinite at t = 0
    curve = '{ kind = "curve", x = "sqrt(cos(t))", y = "sqrt(sin(t))" }'
    with pytest.raises(InputError, match="not smooth at t = 0"):
        jaw(shape=curve, feature="t = 0")
    with pytest.raises(InputError, match="unknown name 'Abs'"):  # not even a name in files
        jaw(shape='{ kind = "curve", x = "Abs(t)", y = "t" }', feature="t = 0")
    t = sympy.Symbol("t", real=True)
    with pytest.raises(InputError, match=r"Abs\(t\), which is not smooth"):  # from Python
        shapes.Curve(sympy.Abs(t), t).feature("t = 1", "contact c")
    # smooth at pi/4: the feature is accepted (the contact itself is then checked: the tip is not there)
    with pytest.raises(InputError, match="contact left penetrates the object"):
        jaw(shape=curve, feature="t = pi/4").matrix.at({"x_1": -1})


def test_unknown_feature_names_the_choices():
    with pytest.raises(InputError, match=r"unknown feature 'edge 1'; expected 'face \+x'"):
        jaw(feature="edge 1")


def test_polygon_outward_normals_either_orientation():
    ccw = shapes.Polygon([[0, 0], [2, 0], [2, 1]])
    cw = shapes.Polygon([[0, 0], [2, 1], [2, 0]])
    assert ccw.outward_normal(0) == (0, -2, 0)          # the edge on y = 0, object above it
    assert cw.outward_normal(2) == (0, -2, 0)           # the same edge, listed the other way


def test_polyhedron_faces_of_a_cube_are_six():
    cube = shapes.Polyhedron([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)])
    normals = sorted(tuple(sympy.sign(v) for v in n) for _, n, _ in cube.faces)
    assert normals == sorted([(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)])


# --------------------------------------------------------------------------- item 2: contacts from the pose


def test_fig3d_centred_contacts_touch_and_m_is_eq47_scaled():
    m = load(DER / "fig3d.toml")
    M = m.matrix.at(m.configuration)
    # eq. 47, its third row scaled by 5/8 (tests/model/test_fig3.py derives the factor)
    assert M == sympy.Matrix([[1, -1, 0], [-1, 0, 1], [0, sympy.Rational(5, 8), -sympy.Rational(5, 8)]])


def test_fig3d_moving_the_object_alone_is_refused_naming_the_contact():
    m = load(DER / "fig3d.toml")
    with pytest.raises(InputError, match=r"^contact left does not touch at this configuration: gap = 1/2 "):
        m.matrix.at(m.configuration_with({"u_x": "1/2"}))
    # the jaws following the object: both contacts touch again (eq. 56)
    M = m.matrix.at(m.configuration_with({"u_x": "1/2", "x_1": "-1/2", "x_2": "3/2"}))
    assert M[:2, :] == sympy.Matrix([[1, -1, 0], [-1, 0, 1]])


def test_gap_of_one_hundredth_is_refused():
    m = load(DER / "fig3d.toml")
    with pytest.raises(InputError, match=r"contact right does not touch.*gap = 1/100"):
        m.matrix.at(m.configuration_with({"x_2": "101/100"}))
    with pytest.raises(InputError, match=r"contact right penetrates the object.*gap = -1/100"):
        m.matrix.at(m.configuration_with({"x_2": "99/100"}))


def test_cli_refuses_a_non_touching_contact_with_exit_2():
    r = subprocess.run([sys.executable, "-m", "symclosure.cli", "certify", str(DER / "fig3d.toml"), "--at", "x_1=-101/100"],
                       capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "fig3d.toml" in lines[0] and "contact left does not touch" in lines[0]
    assert "gap = 1/100" in lines[0]


def test_point_tip_off_the_face_is_refused():
    # the tip at y = 3 lies on the plane of face -x but beyond the box (|y| <= 1)
    with pytest.raises(InputError, match=r"contact left: the contact point is on face -x \(inside face"):
        jaw(pad='{ name = "tip", phalanx = 1, kind = "point", point = [0, 3] }').matrix.at({"x_1": -1})


def test_flat_pad_on_a_flat_face_is_a_line_contact():
    with pytest.raises(InputError, match="line or face contact"):
        jaw(pad='{ name = "tip", phalanx = 1, kind = "flat", from = [0, 1], to = [0, -1] }').matrix


def test_flat_pad_on_a_disc_contact_must_lie_on_the_pad():
    disc = '{ kind = "disc", radius = 1, center = [0, 0] }'
    # the jaw's pad faces +x, from y = 1 down to y = -1: the disc touches it at y = 0
    ok = jaw(shape=disc, pad='{ name = "tip", phalanx = 1, kind = "flat", from = [0, 1], to = [0, -1] }',
             feature="surface")
    assert ok.matrix.at({"x_1": -1}) == sympy.Matrix([[1, -1]])
    short = jaw(shape=disc, pad='{ name = "tip", phalanx = 1, kind = "flat", from = [0, 3], to = [0, 1] }',
                feature="surface")
    with pytest.raises(InputError, match="the contact point is on pad tip"):
        short.matrix.at({"x_1": -1})


def test_fig4_from_geometry_equals_the_hand_placed_model():
    disc = load(DER / "fig4_disc.toml")
    hand = load(DER / "fig4.toml")
    assert disc.matrix.at(disc.configuration) == hand.matrix.at(hand.configuration)
    with pytest.raises(InputError, match="contact f2 distal does not touch"):
        disc.matrix.at(disc.configuration_with({"theta_2_2": "tan_half:1/3"}))


@pytest.mark.parametrize("location, length, message", [
    (5, 3, "location k = 5 is beyond the end of phalanx 1 of finger f (length 3)"),
    (-2, 3, "location k = -2 on phalanx 1 of finger f; expected 0 <= k <= l = 3"),
    (2, 0, "location k = 2 is beyond the end of phalanx 1 of finger f (length 0)"),
])
def test_contact_locations_outside_the_phalanx_are_refused(location, length, message):
    text = f'''
[object]
motions = ["u_x"]
[[fingers]]
name = "f"
joints = [{{ name = "x_1", kind = "prismatic" }}]
lengths = [{length}]
[[contacts]]
name = "c"
finger = "f"
phalanx = 1
location = {location}
normal = [1, 0, 0]
'''
    with pytest.raises(InputError) as e:
        loads(text, "k.toml")
    assert str(e.value) == f"k.toml: contacts[0]: contact c: {message}" or message in str(e.value)
    assert str(e.value).startswith("k.toml: ")


# --------------------------------------------------------------------------- item 5: angles need units


@pytest.mark.parametrize("value", ["30", "1/2", "0.5", "-2"])
def test_bare_numbers_for_angles_are_refused(value):
    m = load(DER / "fig4.toml")
    with pytest.raises(InputError, match=rf'an angle needs a unit; write "{value} deg" or "{value} rad"'):
        m.matrix.at(m.configuration_with({"theta_1_1": value}))


def test_cli_bare_angle_exit_2():
    r = subprocess.run([sys.executable, "-m", "symclosure.cli", "certify", str(DER / "fig4.toml"), "--at", "theta_1_1=30"],
                       capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 2 and '"30 deg" or "30 rad"' in r.stderr and len(r.stderr.strip().splitlines()) == 1


def test_zero_and_units_are_accepted():
    m = load(DER / "fig4.toml")
    for v in ("90 deg", "pi/2", "pi/2 rad"):
        assert m.matrix.at(m.configuration_with({"theta_1_1": v})) == m.matrix.at(m.configuration)


def test_a_bare_angle_that_is_not_a_number_is_named_not_a_crash():
    # adversarial finding (issue 11): "1/0" reached Fraction(1, 0) in the bare-angle check (exit 70)
    r = subprocess.run([sys.executable, "-m", "symclosure.cli", "certify", str(DER / "fig4.toml"), "--at", "theta_1_1=1/0"],
                       capture_output=True, text=True, stdin=subprocess.DEVNULL, timeout=300)
    assert r.returncode == 2
    assert "theta_1_1: '1/0' divides by zero" in r.stderr and r.stderr.count("\n") == 1
