"""Finger Jacobians from forward kinematics vs. the closed form of eq. 12-14; P, S, palm rows."""

import pytest
import sympy

from symclosure.errors import FloatInputError, InputError
from symclosure.model import (
    Contact,
    Finger,
    Grasp,
    GraspedObject,
    Hand,
    Joint,
    closed_form_jacobian,
    constraint_matrix,
    contact_row,
    finger_jacobian,
    palm_rows,
    projection_matrix,
    rotation,
    selection_matrix,
)


@pytest.mark.slow
@pytest.mark.parametrize("n", [1, 2, 3, 4])
def test_fk_jacobian_equals_eq_12_14_symbolically(n):
    lengths = sympy.symbols(f"l_1:{n + 1}", positive=True)
    ks = sympy.symbols(f"k_1:{n + 1}", positive=True)
    f = Finger.planar_revolute("f", lengths)
    J = finger_jacobian(f, locations=ks)
    Jc = closed_form_jacobian(f, locations=ks)
    assert (J - Jc).applyfunc(lambda e: sympy.simplify(sympy.expand_trig(e))) == sympy.zeros(n, n)
    assert J.is_lower


def test_jacobian_does_not_depend_on_where_the_finger_is_placed():
    f0 = Finger.planar_revolute("f", (2, 1))
    f1 = Finger.planar_revolute("f", (2, 1), base_position=(5, -3, 7), base_rotation=rotation(z="90 deg", x="pi/2"))
    d = finger_jacobian(f0, locations=(1, 1)) - finger_jacobian(f1, locations=(1, 1))
    assert d.applyfunc(sympy.simplify) == sympy.zeros(2, 2)


def test_prismatic_joint_row_is_the_normal_along_the_axis():
    f = Finger("f", (Joint("a"), Joint("s", "prismatic", "x")), (1, 0))
    J = finger_jacobian(f, locations=(0, 0), normals=(None, (1, 1, 0)))
    s = sympy.Symbol("s", real=True)
    # phalanx 2 slides along phalanx 1's x axis, its origin at (1 + s) along it; normal (1, 1) in its frame
    assert sympy.simplify(J[1, 1]) == 1
    assert sympy.simplify(J[1, 0] - (1 + s)) == 0
    assert J[0, 1] == 0


def test_finger_jacobian_matches_a_finite_difference():
    """Numeric cross-check (floats, labelled): J row = d/dt of n . p along a joint motion."""
    f = Finger.planar_revolute("f", (2, sympy.Rational(3, 2)))
    J = finger_jacobian(f, locations=(1, sympy.Rational(1, 2)))
    t1, t2 = f.symbols
    from symclosure.model.fingers import phalanx_point
    p, n = phalanx_point(f, 2, sympy.Rational(1, 2))
    at = {t1: 0.3, t2: 0.7}
    h = 1e-6
    for j, t in enumerate((t1, t2)):
        plus = {**at, t: at[t] + h}
        minus = {**at, t: at[t] - h}
        fd = ((p.subs(plus) - p.subs(minus)) / (2 * h)).dot(n.subs(at))
        assert abs(float(fd) - float(J[1, j].subs(at))) < 1e-6


def _fig4_like():
    f1 = Finger.planar_revolute("f1", (3, 2), base_position=(-2, 0, 0), base_rotation=rotation(y="180 deg"))
    f2 = Finger.planar_revolute("f2", (3, 2), base_position=(2, 0, 0))
    cs = (Contact("a", "f1", 1, 2), Contact("b", "f2", 2, 1))
    return Grasp(GraspedObject.planar(), Hand((f1, f2)), cs)


def test_selection_keeps_the_phalanges_in_contact():
    g = _fig4_like()
    S = selection_matrix(g)
    assert S == sympy.Matrix([[1, 0, 0, 0], [0, 0, 0, 1]])
    gm = constraint_matrix(g)
    assert gm.matrix[:, :3] == (S * projection_matrix(g)).applyfunc(sympy.expand)
    assert not gm.matrix.free_symbols & {sympy.Symbol("k_2_f1", real=True), sympy.Symbol("k_1_f2", real=True)}


def test_contact_row_is_n_and_p_cross_n():
    obj = GraspedObject.spatial()
    row = contact_row(obj, (1, 2, 3), (0, 0, 1))
    assert row == sympy.Matrix([[0, 0, 1, 2, -1, 0]])


def test_palm_row_eq35():
    g = Grasp(GraspedObject.planar(), Hand((Finger.planar_revolute("f", (1,)),)),
              (Contact("p", point=(1, 0, 0), normal=(0, 1, 0)), Contact("c", "f", 1, 1)))
    assert palm_rows(g) == sympy.Matrix([[0, 1, 1]])
    gm = constraint_matrix(g)
    assert gm.rows[-1] == "palm contact p"
    assert gm.matrix.row(gm.matrix.rows - 1) == sympy.Matrix([[0, 1, 1, 0]])


def test_contact_validation_messages():
    f = Finger.planar_revolute("f", (1,))
    with pytest.raises(InputError, match="finger f has 1 phalanges, not 2"):
        Grasp(GraspedObject.planar(), Hand((f,)), (Contact("c", "f", 2, 1),))
    with pytest.raises(InputError, match="at most one contact"):
        Grasp(GraspedObject.planar(), Hand((f,)), (Contact("c", "f", 1, 1), Contact("d", "f", 1, 0)))
    with pytest.raises(InputError, match="normal \\[0, 0, 0\\] is zero"):
        Contact("c", "f", 1, 1, normal=(0, 0, 0))
    with pytest.raises(InputError, match="unknown finger 'g'"):
        Grasp(GraspedObject.planar(), Hand((f,)), (Contact("c", "g", 1, 1),))


def test_finger_validation_messages():
    with pytest.raises(InputError, match="2 lengths for 1 joints"):
        Finger("f", (Joint("a"),), (1, 2))
    with pytest.raises(InputError, match="axis 'z'; a prismatic joint"):
        Joint("s", "prismatic", "z")
    with pytest.raises(InputError, match="not a rotation"):
        Finger("f", (Joint("a"),), (1,), base_rotation=sympy.ImmutableMatrix(2 * sympy.eye(3)))
    with pytest.raises(FloatInputError, match="floats are not exact"):
        Finger("f", (Joint("a"),), (0.5,))
