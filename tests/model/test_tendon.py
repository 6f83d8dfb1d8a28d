"""Pulley/cable finger transmissions (Fig. 7b, eq. 32): derivation checks.

Exact results are asserted with ``==``; the finite-difference test is a labelled
float derivation check of the implicit differentiation, never a certification.
"""

from fractions import Fraction

import numpy as np
import pytest
import scipy.optimize
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from symclosure.errors import FloatInputError, InputError, ShapeError
from symclosure.model.tendon import (
    THETA_A,
    PulleyFinger,
    actuation_row,
    cable_lengths,
    eq32_ratios,
    transmission_ratios,
)

radius = st.fractions(min_value=Fraction(1, 4), max_value=Fraction(4), max_denominator=8)


@st.composite
def pulley_fingers(draw):
    n = draw(st.integers(1, 4))
    return PulleyFinger(tuple(draw(radius) for _ in range(2 * n)))


@settings(max_examples=60, deadline=None)
@given(pulley_fingers())
def test_derived_ratios_equal_eq32(finger):
    """Exact: the cable-length derivation gives eq. 32, X_1 = -r_2/r_1 included."""
    assert transmission_ratios(finger) == eq32_ratios(finger.radii)
    assert actuation_row(finger)[0] == finger.radii[1] / finger.radii[0]


def test_symbolic_radii_identity():
    r = sympy.symbols("r_1:7", positive=True)
    f = PulleyFinger(r)
    X = transmission_ratios(f)
    for x, y in zip(X, eq32_ratios(r)):
        assert sympy.simplify(x - y) == 0
    assert X[2] == -r[1] * r[3] * r[5] / (r[0] * r[2] * r[4])


@pytest.mark.filterwarnings("ignore:The iteration is not making good progress")
@settings(max_examples=20, deadline=None)
@given(pulley_fingers(), st.lists(st.floats(-1, 1), min_size=4, max_size=4))
def test_row_matches_finite_differences(finger, theta0):
    """Derivation check (floats): solve the cable-length equations at nearby joint angles."""
    L = cable_lengths(finger)
    q = [THETA_A] + list(finger.psi)
    theta = list(finger.theta)
    Lf = sympy.lambdify(q + theta, list(L), "numpy")
    th0 = np.array(theta0[: finger.n])
    target = np.array(Lf(*np.zeros(len(q)), *th0))  # lengths at the reference assembly q = 0

    def solve(th):
        return scipy.optimize.fsolve(lambda qq: np.array(Lf(*qq, *th)) - target, np.zeros(len(q)), xtol=1e-13)

    c = np.array(actuation_row(finger).evalf(30).tolist(), dtype=float)[0]
    step = 1e-6
    for j in range(finger.n):
        d = np.zeros(finger.n)
        d[j] = step
        fd = (solve(th0 + d)[0] - solve(th0 - d)[0]) / (2 * step)
        assert abs(fd - c[j]) < 1e-6 * max(1, abs(c[j]))


def test_k_row_differs_from_eq30_printed_form():
    """Eq. 30's 2 - X_1 with eq. 32's X_1 = -r_2/r_1 is 2 + r_2/r_1, not the derived r_2/r_1."""
    f = PulleyFinger((1, 2, 3, 1, 1, 1))
    X = transmission_ratios(f)
    assert actuation_row(f) == sympy.Matrix([[2, sympy.Rational(2, 3), sympy.Rational(2, 3)]])
    assert 2 - X[0] == 4 != actuation_row(f)[0]


def test_bad_radii():
    with pytest.raises(ShapeError, match="2n pulley radii"):
        PulleyFinger((1, 2, 3))
    with pytest.raises(InputError, match=r"radii\[1\] \(r_2\): expected a positive radius"):
        PulleyFinger((1, 0))
    with pytest.raises(FloatInputError, match=r"r_1.*'0.5'"):
        PulleyFinger((0.5, 1))
