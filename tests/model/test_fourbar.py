"""Four-bar finger transmissions (Fig. 7a, eq. 27-31): derivation checks.

Exact results are asserted with ``==``. The finite-difference tests are
*derivation checks*: they solve the loop closure with floats at nearby
configurations to confirm the symbolic differentiation; they never certify.
"""

import warnings
from fractions import Fraction

import numpy as np
import pytest
import scipy.optimize
import sympy
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from symclosure.errors import FloatInputError, InputError, ShapeError
from symclosure.model.fourbar import (
    FourBarFinger,
    FourBarStage,
    HalfTangent as H,
    actuation_row,
    h_distances,
    link_rates,
    loop_closure,
    ratios_from_h,
    transmission_ratios,
)

# A SARAH-like finger: three phalanges, two four-bar stages, rational configuration.
SARAH_AT = {"theta_1": H("1/5"), "theta_2": H("1/4"), "theta_3": H("1/3"), "psi_1": H(-2), "psi_2": H(-3)}


def sarah_finger():
    return FourBarFinger.design(
        (5, 4, 3), cranks=(2, "3/2"), rockers=("3/2", 1), offsets=(H("1/2"), H("-1/3")), at=SARAH_AT
    )


# --------------------------------------------------------------------------- float helpers (derivation checks only)


def _float_angle(a):
    return float(2 * sympy.atan(a.t)) if isinstance(a, H) else float(a)


def _numeric_loops(finger):
    syms = list(finger.theta) + list(finger.psi)
    F = sympy.lambdify(syms, list(loop_closure(finger)), "numpy")
    return F


def _solve_psi(F, theta, psi0):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # fsolve's "not making good progress" at 1e-13
        sol = scipy.optimize.fsolve(lambda psi: F(*theta, *psi), psi0, xtol=1e-13)
    assert np.max(np.abs(F(*theta, *sol))) < 1e-11  # the loops close at the perturbed point
    assert np.max(np.abs(sol - psi0)) < 1e-3  # same assembly branch
    return sol


def finite_difference_rates(finger, at, step=1e-5):
    """dpsi/dtheta by central differences of the numerically solved loop closure."""
    F = _numeric_loops(finger)
    theta = np.array([_float_angle(at[str(s)]) for s in finger.theta])
    psi0 = np.array([_float_angle(at[str(s)]) for s in finger.psi])
    assert np.allclose(F(*theta, *psi0), 0, atol=1e-9)  # the float geometry closes too
    R = np.zeros((finger.n - 1, finger.n))
    for j in range(finger.n):
        d = np.zeros(finger.n)
        d[j] = step
        plus = _solve_psi(F, theta + d, psi0)
        minus = _solve_psi(F, theta - d, psi0)
        R[:, j] = (plus - minus) / (2 * step)
    return R


# --------------------------------------------------------------------------- strategies

half = st.fractions(min_value=Fraction(-1), max_value=Fraction(1), max_denominator=12).map(H)
length = st.fractions(min_value=Fraction(1), max_value=Fraction(5), max_denominator=6)
arm = st.fractions(min_value=Fraction(1, 2), max_value=Fraction(3), max_denominator=6)


@st.composite
def fingers(draw, n=None):
    n = draw(st.integers(2, 4)) if n is None else n
    lengths = tuple(draw(length) for _ in range(n))
    cranks = tuple(draw(arm) for _ in range(n - 1))
    rockers = tuple(draw(arm) for _ in range(n - 1))
    offsets = tuple(draw(half) for _ in range(n - 1))
    at = {f"theta_{j}": draw(half) for j in range(1, n + 1)}
    at.update({f"psi_{j}": draw(st.fractions(min_value=-4, max_value=4, max_denominator=6).map(H)) for j in range(1, n)})
    finger = FourBarFinger.design(lengths, cranks, rockers, offsets, at)
    return finger, at


def _well_conditioned(finger, at, margin):
    """Float screen (test selection only): no stage near its dead centre."""
    F = sympy.Matrix(loop_closure(finger))
    J = F.jacobian(list(finger.psi))
    subs = {}
    for s in finger.theta + finger.psi:
        a = _float_angle(at[str(s)])
        subs[sympy.cos(s)] = np.cos(a)
        subs[sympy.sin(s)] = np.sin(a)
    return all(abs(float(J[i, i].xreplace(subs))) > margin for i in range(J.rows))


# --------------------------------------------------------------------------- tests


def test_sarah_finger_exact_rates():
    f = sarah_finger()
    assert link_rates(f, SARAH_AT) == sympy.Matrix(
        [[1, sympy.Rational(189, 149), sympy.Rational(189, 745)], [1, 1, sympy.Rational(1, 5)]]
    )
    assert transmission_ratios(f, SARAH_AT) == (-1, sympy.Rational(-189, 149), sympy.Rational(-189, 745))


def test_sarah_finger_rates_match_finite_differences():
    """Derivation check (floats): every entry of dpsi/dtheta against central differences."""
    f = sarah_finger()
    exact = np.array(link_rates(f, SARAH_AT).evalf(30).tolist(), dtype=float)
    assert np.allclose(finite_difference_rates(f, SARAH_AT), exact, rtol=1e-6, atol=1e-6)


@pytest.mark.slow
@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(fingers())
def test_rates_match_finite_differences(case):
    """Derivation check (floats), random exact geometries and configurations."""
    finger, at = case
    assume(_well_conditioned(finger, at, margin=0.2))
    exact = np.array(link_rates(finger, at).evalf(30).tolist(), dtype=float)
    assume(np.max(np.abs(exact)) < 10)  # far from dead centres, where differences are ill-conditioned
    assert np.allclose(finite_difference_rates(finger, at), exact, rtol=1e-4, atol=1e-6)


@pytest.mark.slow
@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(fingers())
def test_eq31_product_of_h_ratios_equals_derived_row(case):
    """Exact: X_j = -c_j equals eq. 31, -prod h_i/(h_i + l_{i-1}), with h from the geometry."""
    finger, at = case
    try:
        X = transmission_ratios(finger, at)
        h = h_distances(finger, at)
    except InputError:  # dead centre, or a coupler parallel to its phalanx (h infinite)
        assume(False)
    assert ratios_from_h(h, finger.lengths) == X
    assert X[0] == -1  # rigid rotation of the finger: theta_a' = theta_1'


def test_eq31_identity_symbolic_two_phalanges():
    """Symbolic: for n = 2 the implicit-differentiation ratio is h_2 / (h_2 + l_1) identically."""
    f = FourBarFinger((sympy.Rational(5), 3), (FourBarStage(2, 4, "3/2", H("1/2")),))
    c = actuation_row(f)
    (h,) = h_distances(f)
    assert c[0] == 1
    assert sympy.simplify(c[1] - h / (h + f.lengths[0])) == 0


def test_symbolic_row_evaluates_to_exact_row():
    f = sarah_finger()
    c = actuation_row(f)
    rep = {}
    for s in f.theta + f.psi:
        rep[sympy.cos(s)] = SARAH_AT[str(s)].cos
        rep[sympy.sin(s)] = SARAH_AT[str(s)].sin
    assert c.xreplace(rep).applyfunc(sympy.cancel) == actuation_row(f, SARAH_AT)


@pytest.mark.slow
@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(fingers(), st.lists(st.fractions(max_denominator=7, min_value=-3, max_value=3), min_size=4, max_size=4))
def test_absolute_and_relative_rows_agree(case, rates):
    """The same actuation velocity in relative (eq. 29) and absolute phalanx velocities."""
    finger, at = case
    try:
        rel = actuation_row(finger, at)
    except InputError:
        assume(False)
    ab = actuation_row(finger, at, angles="absolute")
    rel_rates = [sympy.Rational(r.numerator, r.denominator) for r in rates[: finger.n]]
    abs_rates = [sum(rel_rates[: j + 1]) for j in range(finger.n)]
    assert (rel * sympy.Matrix(rel_rates))[0] == (ab * sympy.Matrix(abs_rates))[0]
    assert sum(ab) == 1  # rigid rotation: all phalanges turn by 1, so does the actuation bar


def test_parallelogram_stage_has_ratio_one_everywhere():
    f = FourBarFinger((2, 1), (FourBarStage(1, 2, 1, 0),))
    t1, t2 = f.theta
    (p1,) = f.psi
    # symbolic row on the parallelogram branch psi_1 = theta_1 + theta_2
    c = actuation_row(f).subs(p1, t1 + t2).applyfunc(sympy.simplify)
    assert c == sympy.Matrix([[1, 1]])


def test_single_phalanx_row():
    f = FourBarFinger((3,), ())
    assert actuation_row(f, {"theta_1": sympy.pi / 7}) == sympy.Matrix([[1]])
    assert transmission_ratios(f) == (-1,)


def test_exact_angles_pi_over_6():
    """Irrational but exact configurations: a square-root-valued row."""
    at = {"theta_1": sympy.pi / 6, "theta_2": sympy.pi / 6, "psi_1": -sympy.pi / 2}
    f = FourBarFinger.design((2, 1), cranks=(1,), rockers=(1,), offsets=(sympy.pi / 2,), at=at)
    c = actuation_row(f, at)
    assert c[0] == 1
    # c_2 from h: exact identity even with square roots
    assert sympy.simplify(c[1] + ratios_from_h(h_distances(f, at), f.lengths)[1]) == 0


# --------------------------------------------------------------------------- bad input


def test_float_length_is_refused_with_exact_alternative():
    with pytest.raises(FloatInputError, match=r"FourBarFinger.lengths\[0\].*'0.1' or Fraction\(1, 10\)"):
        FourBarFinger((0.1, 1), (FourBarStage(1, 1, 1),))


def test_float_in_stage_is_refused():
    with pytest.raises(FloatInputError, match="FourBarStage.crank"):
        FourBarStage(0.5, 1, 1)


def test_wrong_number_of_stages():
    with pytest.raises(ShapeError, match="3 phalanges has 2 four-bar stages, got 1"):
        FourBarFinger((1, 1, 1), (FourBarStage(1, 1, 1),))


def test_configuration_errors_name_the_joint():
    f = sarah_finger()
    with pytest.raises(InputError, match="no angle given for psi_2"):
        actuation_row(f, {k: v for k, v in SARAH_AT.items() if k != "psi_2"})
    with pytest.raises(InputError, match="unknown joint 'phi_1'"):
        actuation_row(f, {**SARAH_AT, "phi_1": 0})
    with pytest.raises(FloatInputError, match=r"configuration\['theta_1'\]"):
        actuation_row(f, {**SARAH_AT, "theta_1": 0.2})


def test_configuration_that_does_not_close_is_refused():
    f = sarah_finger()
    with pytest.raises(InputError, match="loop 1 does not close"):
        actuation_row(f, {**SARAH_AT, "psi_1": H(-1)})


def test_dead_centre_is_refused():
    # crank O_1A = (0, 1) along the coupler AB, B = (0, 0): dF/dpsi_1 = 0
    at = {"theta_1": 0, "theta_2": 0, "psi_1": H(1)}
    f = FourBarFinger.design((2, 1), cranks=(1,), rockers=(2,), offsets=(sympy.pi,), at=at)
    assert f.stages[0].coupler == 1
    with pytest.raises(InputError, match="dead-centre"):
        actuation_row(f, at)


# --------------------------------------------------------------------------- the SARAH row (issue 4, item 4)


def _eq30_printed(X):
    """Eq. 30 as printed: [2 - X_1, -X_2, -X_3]."""
    return sympy.Matrix([[2 - X[0]] + [-x for x in X[1:]]])


@pytest.mark.slow
@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(fingers(n=3))
def test_sarah_row_derived_from_geometry(case):
    """K row of a non-backdrivable input (eq. 27): [1, -X_2, -X_3], i.e. [-X_1, -X_2, -X_3].

    Eq. 30 as printed, with eq. 31's X_1 = -1 (empty product), has first entry 3:
    it disagrees with the geometry. It agrees when X_1 is read as T_11 = +1, the
    first entry of the first row of T (theta_1' = theta_a' + X_2 theta_2' + X_3 theta_3').
    """
    finger, at = case
    try:
        K = actuation_row(finger, at)
        h = h_distances(finger, at)
    except InputError:
        assume(False)
    X = ratios_from_h(h, finger.lengths)  # eq. 31, X_1 = -1
    assert K == sympy.Matrix([[-x for x in X]])
    assert K[0] == 1
    assert _eq30_printed(X)[0] == 3 and _eq30_printed(X) != K
    assert _eq30_printed((1,) + X[1:]) == K  # X_1 := T_11 = 1
    # absolute phalanx angles: [1 + X_2, X_3 - X_2, -X_3]
    assert actuation_row(finger, at, angles="absolute") == sympy.Matrix([[1 + X[1], X[2] - X[1], -X[2]]])
    # actuation bar measured relative to phalanx 1: [0, -X_2, -X_3]
    rel_to_phalanx_1 = K - sympy.Matrix([[1, 0, 0]])
    assert rel_to_phalanx_1 == sympy.Matrix([[0, -X[1], -X[2]]])


def test_sarah_row_first_entry_by_finite_differences():
    """Derivation check (floats): turning only joint 1 turns the actuation bar at rate 1, not 3."""
    f = sarah_finger()
    fd = finite_difference_rates(f, SARAH_AT)
    assert abs(fd[0, 0] - 1) < 1e-8
    assert abs(fd[0, 0] - 3) > 1


def test_printed_eq30_forbids_an_allowed_motion():
    """The worked example of derivations/sarah_row.md: the printed row changes K's constraint."""
    f = sarah_finger()
    K = actuation_row(f, SARAH_AT)
    X = transmission_ratios(f, SARAH_AT)
    motion = sympy.Matrix([-2, sympy.Rational(447, 189), 0])
    assert (K * motion)[0] == 1  # allowed by the mechanism
    assert (_eq30_printed(X) * motion)[0] == -3  # forbidden by the printed eq. 30
    assert h_distances(f, SARAH_AT) == (sympy.Rational(-189, 8), 1)
    assert actuation_row(f, SARAH_AT, angles="absolute") == sympy.Matrix(
        [[sympy.Rational(-40, 149), sympy.Rational(756, 745), sympy.Rational(189, 745)]]
    )
