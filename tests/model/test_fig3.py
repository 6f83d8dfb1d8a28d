"""The four grippers of Fig. 3 (d = 1) as model files: M derived, then certified (Table II)."""

from pathlib import Path

import pytest
import sympy

from symclosure import UnsupportedEntryError, certify
from symclosure.model.modelfile import load
from symclosure.model.transmission import velocity_row

DERIVATIONS = Path(__file__).resolve().parents[2] / "derivations"

EQ41 = sympy.Matrix([[1, -1, 0], [-1, 0, 1], [0, 1, 0], [0, 0, -1]])
EQ47 = sympy.Matrix([[1, -1, 0], [-1, 0, 1], [0, 1, -1]])


def model(name):
    return load(DERIVATIONS / f"{name}.toml")


def certified(name):
    m = model(name)
    gm = m.matrix
    M = gm.at(m.configuration)
    return m, M, certify(M, columns=list(gm.columns), rows=list(gm.rows))


# Table II, first-order column as stated in the paper (§II.C, §III.C, §V).
@pytest.mark.parametrize("name, verdict", [
    ("fig3a", "form-closed"),
    ("fig3b", "undetermined"),
    ("fig3c", "form-closed"),
    ("fig3d", "undetermined"),
])
def test_table_ii_first_order_column(name, verdict):
    _, _, result = certified(name)
    assert result.verdict.value == verdict


def test_columns_are_the_paper_grasp_motion():
    for name in ("fig3a", "fig3b", "fig3c", "fig3d"):
        assert model(name).matrix.columns == ("u_x", "x_1", "x_2")


def test_fig3c_is_eq41():
    _, M, _ = certified("fig3c")
    assert M == EQ41


def test_fig3c_is_eq41_symbolically():
    # nothing in Fig. 3c depends on the configuration: the symbolic M is eq. 41 itself
    assert model("fig3c").matrix.matrix == EQ41


def test_fig3d_centred_is_eq47_up_to_positive_row_scaling():
    _, M, _ = certified("fig3d")
    assert M.shape == EQ47.shape
    for i in range(3):
        j = next(j for j in range(3) if EQ47[i, j] != 0)
        scale = M[i, j] / EQ47[i, j]
        assert scale > 0
        assert M.row(i) == scale * EQ47.row(i)
    assert M.row(2) == sympy.Matrix([[0, sympy.Rational(5, 8), -sympy.Rational(5, 8)]])  # 1/(2 cos theta_1)


@pytest.mark.parametrize("name", ["fig3b", "fig3d"])
def test_free_motion_is_ux_eq_x1_eq_x2(name):
    _, _, result = certified(name)
    cone = result.free_cone
    assert cone.rays == ()
    assert len(cone.lineality) == 1
    v = cone.lineality[0]
    assert v[0] != 0 and v[0] == v[1] == v[2]


def test_fig3b_has_the_cone_of_eq47():
    # The paper models Fig. 3b by eq. 47; our locked actuator gives two opposite
    # rows instead of one. Same verdict, same free cone.
    _, M, ours = certified("fig3b")
    paper = certify(EQ47)
    assert ours.verdict == paper.verdict
    span = lambda c: sympy.Matrix([list(v) for v in c.lineality]).rref()[0]
    assert span(ours.free_cone) == span(paper.free_cone)
    assert ours.free_cone.rays == paper.free_cone.rays == ()


def test_fig3a_locks_are_equalities():
    m, M, result = certified("fig3a")
    rows = m.matrix.rows
    locked = [i for i, r in enumerate(rows) if r.startswith("locked")]
    assert len(locked) == 4
    for i in locked[::2]:
        assert M.row(i) == -M.row(i + 1)
    assert result.certificate.weights is not None and all(w > 0 for w in result.certificate.weights)


def test_hand_classes():
    assert str(model("fig3a").matrix.hand_class).startswith("not underactuated")
    assert str(model("fig3b").matrix.hand_class) == "differential"
    assert str(model("fig3c").matrix.hand_class) == "differential + self-locking"
    assert str(model("fig3d").matrix.hand_class) == "differential + self-locking"


def _fig3d_sines(x_1, x_2):
    """sin/cos of the cable angles of derivations/fig3d.toml, from its geometry."""
    l1, l2 = 6 + x_1, 6 - x_2
    ax = (l1**2 - l2**2) / 12
    ay = 4 - sympy.sqrt(l1**2 - (ax + 3) ** 2)
    l0 = sympy.sqrt(ax**2 + (ay + 5) ** 2)
    # directions from A: e_1 = (-s1, c1) to O_1, e_2 = (s2, c2) to O_2, e_0 = (-s0, -c0) to O_0
    s1, c1 = (ax + 3) / l1, (4 - ay) / l1
    s2, c2 = (3 - ax) / l2, (4 - ay) / l2
    s0, c0 = ax / l0, (ay + 5) / l0
    return (s0, c0), (s1, c1), (s2, c2)


def test_fig3d_relation_is_eq45():
    """The gradient of l_0 is eq. 45: q_m' sin(t1+t2) = -x_1' sin(t2-t0) + x_2' sin(t1+t0)."""
    gm = model("fig3d")
    G = gm.grasp.hand.graph
    row = velocity_row(G, "q_m")
    x_1, x_2 = sympy.symbols("x_1 x_2", real=True)
    (s0, c0), (s1, c1), (s2, c2) = _fig3d_sines(x_1, x_2)
    sin_12 = s1 * c2 + c1 * s2
    sin_2m0 = s2 * c0 - c2 * s0
    sin_1p0 = s1 * c0 + c1 * s0
    expected = [-sin_2m0 / sin_12, sin_1p0 / sin_12]
    # exact at configurations around the centre (symbolic simplification of nested roots is unreliable)
    for a, b in [(-1, 1), (sympy.Rational(-1, 2), sympy.Rational(3, 2)), (-2, 1), (0, sympy.Rational(1, 3))]:
        for got, want in zip(row, expected):
            diff = (got - want).subs({x_1: a, x_2: b})
            assert sympy.minimal_polynomial(sympy.radsimp(diff), sympy.Symbol("z")) == sympy.Symbol("z")


OFF_CENTRE = {"u_x": "1/2", "x_1": "-1/2", "x_2": "3/2"}


def test_fig3d_off_centre_is_eq56_and_irrational():
    """Off centre (u_x = 1/2) M is eq. 56 with irrational entries (exact algebraic equality)."""
    m = model("fig3d")
    M = m.matrix.at(OFF_CENTRE)
    (s0, c0), (s1, c1), (s2, c2) = _fig3d_sines(sympy.Rational(-1, 2), sympy.Rational(3, 2))
    sin_12 = s1 * c2 + c1 * s2
    eq56 = sympy.Matrix([[1, -1, 0], [-1, 0, 1], [0, (s2 * c0 - c2 * s0) / sin_12, -(s1 * c0 + c1 * s0) / sin_12]])
    z = sympy.Symbol("z")
    for a, b in zip(M, eq56):
        assert sympy.minimal_polynomial(sympy.radsimp(a - b), z) == z
    assert not all(v.is_Rational for v in M)


def test_fig3d_off_centre_is_not_form_closed():
    """Off centre the object moves to the right (§II.C(d)): not form-closed, on the exact algebraic path."""
    M = model("fig3d").matrix.at(OFF_CENTRE)
    r = certify(M)
    assert r.verdict.value == "not-form-closed"
    assert r.path in ("algebraic", "scaled-to-rational")


