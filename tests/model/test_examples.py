"""The example models of derivations/: Fig. 4, SARAH-like and Barrett-like hands, derived and certified."""

from pathlib import Path

import pytest
import sympy

from symclosure import certify, check_report
from symclosure.errors import InputError
from symclosure.model import fourbar
from symclosure.model.fingers import phalanx_point
from symclosure.model.modelfile import load
from symclosure.model.quantities import cos_sin

DERIVATIONS = Path(__file__).resolve().parents[2] / "derivations"


def model(name):
    return load(DERIVATIONS / f"{name}.toml")


def _numeric(expr, values):
    sub = {}
    for s, v in values.items():
        c, si = cos_sin(v)
        sub[sympy.cos(s)], sub[sympy.sin(s)] = c, si
        sub[s] = getattr(v, "expr", v)
    return expr.xreplace(sub)


@pytest.mark.parametrize("name, centre, radius", [
    ("fig4", (0, 2, 0), 2),
    ("sarah_like", (0, 0, 2), 2),
])
def test_contacts_touch_the_object(name, centre, radius):
    """Every finger contact lies on the disc/sphere and its normal points to the centre."""
    m = model(name)
    vals = m.matrix.values(m.configuration)
    fingers = {f.name: f for f in m.grasp.hand.fingers}
    C = sympy.Matrix(centre)
    for c in m.grasp.contacts:
        if c.on_palm:
            p, n = sympy.Matrix(c.point), sympy.Matrix(c.normal)
        else:
            p, n = phalanx_point(fingers[c.finger], c.phalanx, c.location, c.offset, c.normal)
            p, n = _numeric(p, vals).applyfunc(sympy.nsimplify), _numeric(n, vals).applyfunc(sympy.nsimplify)
        assert (p - C).dot(p - C) == radius**2, c.name
        assert sympy.simplify(p + radius * n / sympy.sqrt(n.dot(n)) - C) == sympy.zeros(3, 1), c.name


@pytest.mark.parametrize("name", ["fig4", "sarah_like", "barrett_like"])
def test_examples_certify_with_checked_certificates(name):
    m = model(name)
    gm = m.matrix
    M = gm.rational_at(m.configuration)
    assert M is not None  # rational configurations: certified today
    result = certify(M, columns=list(gm.columns), rows=list(gm.rows))
    assert check_report(M, result.to_json()).ok
    if gm.n_k < gm.g + 1:  # eq. 51
        assert result.verdict.value != "form-closed"


def test_fig4_and_sarah_cannot_be_first_order_form_closed():
    for name in ("fig4", "sarah_like"):
        gm = model(name).matrix
        assert gm.n_k < gm.g + 1


def test_sarah_like_K_is_eq30_from_the_four_bar_rows():
    m = model("sarah_like")
    gm = m.matrix
    assert gm.K.shape == (3, 9)
    M = gm.at(m.configuration)
    drives = m.grasp.hand.transmission.drives
    for k, d in enumerate(drives):
        at = {"theta_1": sympy.pi / 2, "theta_2": fourbar.HalfTangent("1/2"), "theta_3": fourbar.HalfTangent("1/4"),
              "psi_1": fourbar.HalfTangent(2), "psi_2": fourbar.HalfTangent(-3)}
        c = fourbar.actuation_row(d.model, at)
        row = M.row(gm.rows.index(f"unidirectional lead screw {k + 1}"))
        # eq. 30: block diagonal, the finger's own joints only (the lead screw ratio and
        # the differential do not enter: the element sits on the actuation bar)
        expected = [0] * 6 + [0] * (3 * k) + list(c) + [0] * (3 * (2 - k))
        assert list(row) == expected
    assert str(gm.hand_class) == "differential + self-locking"


def test_sarah_like_refuses_configurations_that_do_not_close_the_loops():
    m = model("sarah_like")
    conf = dict(m.configuration, psi_1_1="tan_half:3")
    with pytest.raises(InputError, match="does not close"):
        m.matrix.at(conf)


def test_barrett_like_has_six_worm_drives_and_meets_eq51_count():
    gm = model("barrett_like").matrix
    assert gm.K.rows == 6
    assert gm.n_k == gm.g + 1
    assert gm.K == sympy.Matrix.hstack(sympy.eye(6))  # theta' >= 0 on every joint


def test_fig4_tendon_rows_are_eq32():
    from symclosure.model import tendon

    gm = model("fig4").matrix
    X = tendon.eq32_ratios((1, 1, 2, 1))
    assert gm.K == sympy.Matrix([[-X[0], -X[1], 0, 0], [0, 0, -X[0], -X[1]]])
    assert gm.K == sympy.Matrix([[1, sympy.Rational(1, 2), 0, 0], [0, 0, 1, sympy.Rational(1, 2)]])
