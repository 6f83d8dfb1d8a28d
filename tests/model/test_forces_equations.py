"""Contact forces and ejection ([1], §I): exact values, sign conventions by virtual work."""

from fractions import Fraction

import pytest
import sympy
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from symclosure.errors import FloatInputError, InputError, ShapeError
from symclosure.model.forces import (
    contact_forces,
    exact_sign,
    finger_forces,
    forces_report,
    input_velocity_matrix,
    transmission_matrix,
)
from symclosure.model.fourbar import FourBarFinger, FourBarStage, HalfTangent as H, actuation_row
from symclosure.model.tendon import PulleyFinger
from symclosure.model.tendon import actuation_row as pulley_row

Q = sympy.Rational


def _cs(a):
    return (a.cos, a.sin) if isinstance(a, H) else (sympy.cos(a), sympy.sin(a))


def contact_normal_velocities(lengths, locations, thetas, rates):
    """Independent of the library: v_i = y_i . d/dt (O_i + k_i e(Theta_i)), y_i = e(Theta_i + pi/2)."""
    t = sympy.Symbol("t")
    # theta_j(t) = theta_j + t * rate_j, differentiate at t = 0 using cos/sin addition
    n = len(lengths)
    angles = []  # (cos, sin) of Theta_j and d/dt of Theta_j
    c, s, w = sympy.Integer(1), sympy.Integer(0), sympy.Integer(0)
    for j in range(n):
        cj, sj = _cs(thetas[j])
        c, s = c * cj - s * sj, s * cj + c * sj
        w = w + rates[j]
        angles.append((c, s, w))
    v = []
    for i in range(n):
        vel = sympy.Matrix([0, 0])  # velocity of the contact point on phalanx i
        for p in range(i + 1):
            cp, sp, wp = angles[p]
            arm = locations[i] if p == i else lengths[p]
            vel += arm * wp * sympy.Matrix([-sp, cp])
        ci, si, _ = angles[i]
        v.append(sympy.cancel(vel.dot(sympy.Matrix([-si, ci]))))
    return v


half = st.fractions(min_value=Fraction(-1), max_value=Fraction(1), max_denominator=9).map(H)
pos = st.fractions(min_value=Fraction(1, 2), max_value=Fraction(4), max_denominator=6)
rat = st.fractions(min_value=-3, max_value=3, max_denominator=7)


@st.composite
def loaded_fingers(draw):
    n = draw(st.integers(1, 3))
    lengths = tuple(draw(pos) for _ in range(n))
    at = {f"theta_{j}": draw(half) for j in range(1, n + 1)}
    at.update({f"psi_{j}": draw(st.fractions(min_value=-4, max_value=4, max_denominator=5).map(H)) for j in range(1, n)})
    finger = FourBarFinger.design(
        lengths,
        cranks=tuple(draw(pos) for _ in range(n - 1)),
        rockers=tuple(draw(pos) for _ in range(n - 1)),
        offsets=tuple(draw(half) for _ in range(n - 1)),
        at=at,
    )
    locations = tuple(draw(st.fractions(min_value=Fraction(1, 4), max_value=l, max_denominator=12)) for l in lengths)
    torques = tuple(draw(rat) for _ in range(n))
    rates = tuple(Q(r.numerator, r.denominator) for r in (draw(rat) for _ in range(n)))
    return finger, at, locations, torques, rates


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(loaded_fingers())
def test_virtual_work_fixes_the_sign_conventions(case):
    """Power balance t . omega = f . v for an arbitrary exact motion (omega from the actuation row)."""
    finger, at, locations, torques, rates = case
    try:
        r = finger_forces(finger, locations, at, torques)
        c = actuation_row(finger, at)
    except InputError:  # dead centre
        assume(False)
    theta_dot = sympy.Matrix(rates)
    omega = [(c * theta_dot)[0]] + list(rates[1:])  # (theta_a', theta_2', ..., theta_n')
    v = contact_normal_velocities(finger.lengths, locations, [at[f"theta_{j}"] for j in range(1, finger.n + 1)], rates)
    t = [Q(x.numerator, x.denominator) for x in torques]
    assert sympy.cancel(sum(a * b for a, b in zip(t, omega)) - sum(a * b for a, b in zip(r.forces, v))) == 0
    assert r.ejected == tuple(i + 1 for i, f in enumerate(r.forces) if f < 0)


def test_single_phalanx_force_is_torque_over_lever_arm():
    f = FourBarFinger((3,), ())
    r = finger_forces(f, ("3/2",), {"theta_1": H("1/3")}, ("2",))
    assert r.forces == (Q(4, 3),) and r.signs == (1,) and r.stable


@pytest.mark.parametrize("t2", [Q(0), Q(1, 3), Q(-1, 2)])
@pytest.mark.parametrize("theta2", [H(0), H(Q(1, 3)), H(Q(-1, 2)), H(2)])
def test_parallelogram_finger_closed_form(theta2, t2):
    """Ratio-1 finger: f_2 = (1 + T_2)/k_2, f_1 = (1 - (k_2 + l_1 cos theta_2) f_2)/k_1 (T_a = 1)."""
    l1, k1, k2 = Q(2), Q(1), Q(3, 4)
    f = FourBarFinger((l1, 2), (FourBarStage(1, 2, 1, sympy.pi / 2),))
    # parallelogram branch: crank parallel to the arm on phalanx 2, psi_1 = theta_1 + theta_2 + pi/2
    at = {"theta_1": 0, "theta_2": theta2, "psi_1": 2 * sympy.atan(theta2.t) + sympy.pi / 2}
    r = finger_forces(f, (k1, k2), at, (1, t2))
    f2 = (1 + t2) / k2
    f1 = (1 - (k2 + l1 * theta2.cos) * f2) / k1
    assert r.forces == (f1, f2)


def test_classic_ejection_and_report():
    f = FourBarFinger((2, 2), (FourBarStage(1, 2, 1, sympy.pi / 2),))
    at = {"theta_1": 0, "theta_2": 0, "psi_1": sympy.pi / 2}
    r = finger_forces(f, (1, 1), at, (1, -2))  # a spring on joint 2 stronger than the actuator
    assert r.forces == (4, -1) and r.signs == (1, -1) and r.ejected == (2,)
    assert forces_report(r) == "phalanx 1: f_1 = 4\nphalanx 2: f_2 = -1  negative: ejection\nejection: phalanx 2"
    r = finger_forces(f, (1, 1), at, (1, "-2/3"))  # the spring that balances phalanx 1 exactly
    assert r.forces == (0, Q(1, 3)) and r.signs == (0, 1) and r.stable
    assert forces_report(r) == (
        "phalanx 1: f_1 = 0  zero: on the verge of ejection\n"
        "phalanx 2: f_2 = 1/3\n"
        "no ejection: every contact force is >= 0"
    )


def test_irrational_configuration_signs_are_exact():
    at = {"theta_1": sympy.pi / 6, "theta_2": sympy.pi / 4, "psi_1": -sympy.pi / 3}
    f = FourBarFinger.design((2, "3/2"), cranks=(1,), rockers=("1/2",), offsets=(sympy.pi / 2,), at=at)
    r = finger_forces(f, (1, 1), at, (1, 0))
    assert any(not x.is_Rational for x in r.forces)
    for x, s in zip(r.forces, r.signs):
        assert s == exact_sign(x)
        assert s == (1 if x.is_positive else -1 if x.is_negative else 0)  # sympy's own view agrees


def test_pulley_finger_forces():
    p = PulleyFinger((1, 2, 3, 1))  # theta_a' = 2 theta_1' + 2/3 theta_2'
    r = finger_forces(p, (1, 1), {"theta_1": 0, "theta_2": 0}, (1, 0), lengths=(2, 2))
    # tau = W^T t = (2, 2/3); J = [[1, 0], [3, 1]]; J^T f = tau
    assert r.forces == (0, Q(2, 3))
    assert transmission_matrix(pulley_row(p)) == input_velocity_matrix(pulley_row(p)).inv()


def test_transmission_matrix_first_row_is_1_X2_X3():
    """T of the paper (theta' = T omega): first row [1, X_2, X_3] when c_1 = 1."""
    c = sympy.Matrix([[1, Q(189, 149), Q(189, 745)]])
    T = transmission_matrix(c)
    assert T.row(0) == sympy.Matrix([[1, -Q(189, 149), -Q(189, 745)]])


def test_exact_sign_cases():
    assert exact_sign(sympy.sqrt(3) / 2 - Q(866, 1000)) == 1
    assert exact_sign(sympy.cos(sympy.pi / 5) - (1 + sympy.sqrt(5)) / 4) == 0
    assert exact_sign(Q(-5, 7)) == -1


def test_bad_inputs():
    with pytest.raises(FloatInputError, match=r"torques\[0\]"):
        contact_forces(sympy.eye(1), sympy.eye(1), [0.5])
    with pytest.raises(ShapeError, match="expected 2x2"):
        contact_forces(sympy.eye(2), sympy.eye(1), [1, 1])
    with pytest.raises(InputError, match="J is singular"):
        contact_forces(sympy.zeros(1, 1), sympy.eye(1), [1])
    with pytest.raises(InputError, match="free symbols"):
        contact_forces(sympy.Matrix([[sympy.Symbol("k")]]), sympy.eye(1), [1])
    with pytest.raises(InputError, match="needs the phalanx lengths"):
        finger_forces(PulleyFinger((1, 1)), (1,), {"theta_1": 0}, (1,))
    with pytest.raises(InputError, match="first entry is 0"):
        transmission_matrix(sympy.Matrix([[0, 1]]))
