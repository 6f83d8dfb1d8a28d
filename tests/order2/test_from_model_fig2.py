r"""Fig. 2b and 2c from geometry alone, and where the verdict flips (issue 12, item 6).

Three contacts at distance :math:`d` from the point O where their normals meet,
120 degrees apart, on fixed (locked) fingers; the only free motion at first
order is the rotation :math:`\psi` about O (eq. 55). Independent calculation
(done here, not by the code under test): the object is locally a circle of
radius :math:`\rho` (centre at :math:`d - \rho` from O on the contact's normal line), the
pad a circle of radius :math:`r` (centre at :math:`d + r`). After the rotation
:math:`\psi` about O the distance of the centres is

.. math:: D^2 = (d + r)^2 + (d - \rho)^2 - 2 (d + r)(d - \rho)\cos\psi,

so the gap :math:`D - (\rho + r) = K \psi^2/2 + O(\psi^4)` with
:math:`K = (d + r)(d - \rho)/(\rho + r)`, and :math:`K = -(d + r)` for a flat edge
(:math:`\rho \to \infty`). With weights :math:`\lambda_i` on the three (equal)
contacts the reduced second-order form is :math:`K \sum \lambda_i`: form-closed at
order 2 iff :math:`K < 0`.

Consequences: on the triangle's flat edges :math:`K = -(d + r) < 0` for every convex pad
(:math:`r \ge 0`) — no pad radius flips Fig. 2b, and a concave pad cannot touch a flat
edge at all. The verdict flips with the *object's* curvature: :math:`\rho < d` escapes
(Fig. 2c), :math:`\rho > d` holds, whatever the convex pad.
"""

from __future__ import annotations

from pathlib import Path

import pytest
import sympy

from symclosure.model.modelfile import load, loads
from symclosure.order2.from_model import system_from_model
from symclosure.order2.second_order import certify_second_order
from symclosure.order2.systemfile import load_system

ROOT = Path(__file__).resolve().parents[2]
DER = ROOT / "derivations"

_FINGER = '''
[[fingers]]
name = "c{k}"
joints = [{{ name = "x_{k}", kind = "prismatic" }}]
lengths = [0]
base = {{ position = [{x}, {y}, 0], rotation = {{ z = "{rot} deg" }} }}
pads = [{pad}]

[[contacts]]
name = "contact {k}"
finger = "c{k}"
pad = "pad"
feature = "{feature}"

[[transmission.actuators]]
name = "m_{k}"
control = "locked"

[[transmission.links]]
from = "m_{k}"
to = "x_{k}"
kind = "lead_screw"
ratio = 1
'''


def _rot(k):
    a = 2 * sympy.pi * k / 3
    return sympy.Matrix([[sympy.cos(a), -sympy.sin(a)], [sympy.sin(a), sympy.cos(a)]])


def _q(e) -> str:
    return '"' + sympy.sstr(sympy.radsimp(sympy.expand(e))) + '"'


def held(r, rho=None, sin_cos=("3/5", "4/5")) -> str:
    """A model: contacts at distance d = 1 from O, pads of radius r on locked jaws.

    rho None: the triangle of inradius 1 (flat edges, Fig. 2b); "disc": the unit disc;
    else the hexagon whose edges 1, 3, 5 are arcs of radius rho centred 1 - rho from O on
    the contacts' normals (their ends at sin/cos ``sin_cos`` from the arc's middle), Fig. 2c.
    """
    r = sympy.Rational(r)
    pad = (f'{{ name = "pad", phalanx = 1, kind = "rounded", center = [0, 0], radius = "{r}" }}' if r
           else '{ name = "pad", phalanx = 1, kind = "point", point = [0, 0] }')
    if rho is None:
        shape = '{ kind = "polygon", vertices = [[0, 2], ["-sqrt(3)", -1], ["sqrt(3)", -1]] }'
        features = ["edge 2", "edge 3", "edge 1"]
    elif rho == "disc":
        shape = '{ kind = "disc", radius = 1, center = [0, 0] }'
        features = ["surface"] * 3
    else:
        rho = sympy.Rational(rho)
        s, c = map(sympy.Rational, sin_cos)
        ends = [sympy.Matrix([-rho * s, -1 + rho - rho * c]), sympy.Matrix([rho * s, -1 + rho - rho * c])]
        verts = ", ".join(f"[{_q(v[0])}, {_q(v[1])}]" for k in range(3) for v in (_rot(k) * e for e in ends))
        radii = ", ".join([f'"{rho}"', '"inf"'] * 3)
        shape = f'{{ kind = "arc_polygon", vertices = [{verts}], edge_radius = [{radii}] }}'
        features = ["edge 1", "edge 3", "edge 5"]
    text = f'[model]\nname = "held at 120 deg"\n\n[object]\nmotions = "planar"\nshape = {shape}\n'
    for k in range(3):
        p = _rot(k) * sympy.Matrix([0, -(1 + r)])
        text += _FINGER.format(k=k + 1, x=_q(p[0]), y=_q(p[1]), rot=90 + 120 * k, pad=pad, feature=features[k])
    return text + "\n[configuration]\nx_1 = 0\nx_2 = 0\nx_3 = 0\n"


def K(r, rho, d=1):
    """The independent second-order coefficient of every gap along psi (module docstring)."""
    r, d = sympy.Rational(r), sympy.Rational(d)
    if rho is None:
        return -(d + r)
    rho = sympy.Rational(rho)
    return (d + r) * (d - rho) / (rho + r)


def _second(text):
    return certify_second_order(system_from_model(loads(text, "held.toml")))


@pytest.mark.parametrize("r, rho, sin_cos", [
    ("0", None, None),        # Fig. 2b with point tips: form-closed
    ("1/2", None, None),      # rounded pads on the flat edges: still form-closed (K = -(d + r))
    ("3", None, None),        # large pads too
    ("0", "1/2", ("3/5", "4/5")),      # Fig. 2c, curvature radius 1/2 < d: escapes
    ("1/2", "1/2", ("3/5", "4/5")),    # ... with rounded pads as well
    ("1/2", "2", ("5/13", "12/13")),   # flatter than the disc, rho = 2 > d: holds again
])
def test_the_verdict_follows_the_sign_of_k(r, rho, sin_cos):
    args = (r,) if rho is None else (r, rho, sin_cos)
    res = _second(held(*args))
    k = K(r, rho)
    assert res.verdict.value == ("form-closed" if k < 0 else "not-form-closed")
    assert res.order == 2
    lam = [sympy.Rational(x) for x in res.to_json()["second_order"]["weights"][:3]]
    R = sympy.Matrix(res.to_json()["second_order"]["reduced_form"]).applyfunc(sympy.Rational)
    assert R == sympy.Matrix([[k * sum(lam)]])


def test_the_disc_escapes_exactly_whatever_the_pads():
    # rho = d: K = 0 and, about the disc's centre, every gap is constant: an exact escape
    for r in ("0", "1/2"):
        res = _second(held(r, "disc"))
        assert res.verdict.value == "not-form-closed" and res.order == 2


def test_an_arc_triangle_through_the_vertices_that_would_escape_is_not_convex():
    # arcs of radius rho through the triangle's vertices: the outline is convex only for rho >= 2 (the
    # circumradius, where the arcs' half-angle asin(sqrt(3)/rho) <= 60 deg), and there K <= 0
    bad = held("0").replace('kind = "polygon", vertices = [[0, 2], ["-sqrt(3)", -1], ["sqrt(3)", -1]]',
                            'kind = "arc_polygon", vertices = [[0, 2], ["-sqrt(3)", -1], ["sqrt(3)", -1]], '
                            'edge_radius = "7/4"')
    with pytest.raises(Exception, match=r"edge_radius: the arcs make the outline non-convex at vertex"):
        loads(bad, "held.toml")


def _same(a, b) -> bool:
    return sympy.simplify(sympy.expand(a - b)) == 0


@pytest.mark.parametrize("model, hand", [
    (DER / "fig2b_geometry.toml", "fig2b.toml"),
    (DER / "fig2c_geometry.toml", "fig2c.toml"),
    (None, "disc.toml"),
])
def test_generated_functions_equal_the_hand_written_planar_bodies(model, hand):
    m = load(model) if model is not None else loads(held("0", "disc"), "disc.toml")
    gen = system_from_model(m)
    written = load_system(DER / "second_order" / hand)
    assert written.at == (0, 0, 0)
    by_name = dict(zip(gen.names, gen.functions))
    fixed = {sympy.Symbol(f"x_{k}", real=True): 0 for k in (1, 2, 3)}  # the locked jaws stay at their place
    for k, (name, phi) in enumerate(zip(written.names, written.functions), 1):
        assert _same(by_name[f"contact contact {k}"].xreplace(fixed), phi), name
    # the model's own verdict is the file's
    assert certify_second_order(gen).verdict == certify_second_order(written).verdict


def test_fig3b_contacts_and_tendon_equal_the_hand_written_file():
    gen = system_from_model(load(DER / "fig3b.toml"))
    written = load_system(DER / "second_order" / "fig3b.toml")
    shift = {v: v + x for v, x in zip(written.variables, written.at)}
    by_name = dict(zip(gen.names, gen.functions))
    for name, phi in zip(written.names, written.functions):
        if name == "tendon":  # the file's one unilateral row is one side of the model's locked tendon pair
            plus, minus = by_name["locked m (+)"], by_name["locked m (-)"]
            assert _same(plus, -minus)
            assert _same(plus, phi.xreplace(shift)) or _same(minus, phi.xreplace(shift))
        else:
            assert _same(by_name[f"contact {name}"], phi.xreplace(shift)), name
