"""Certified margins (symclosure.core.margin; issue 13 item 3), against hand calculations and a float LP."""

import json
from fractions import Fraction as F

import numpy as np
import pytest
import sympy
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from scipy.optimize import linprog

from symclosure import certify
from symclosure.core.margin import MOTION, WEIGHTS, certified_margin, normalised_rows
from symclosure.errors import FloatInputError, InputError, UnsupportedEntryError
from symclosure.verify.margin import check_margin

SETTINGS = settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
EQ41 = [[1, -1, 0], [-1, 0, 1], [0, 1, 0], [0, 0, -1]]  # Fig. 3c: form-closed
EQ47 = [[1, -1, 0], [-1, 0, 1], [0, 1, -1]]  # Fig. 3d centred: undetermined
SQUARE_PAIRS = [[1, 0], [-1, 0], [0, 1], [0, -1], [1, 1], [-1, -1]]  # form-closed, margin 1/6


def test_form_closed_eq41_by_hand():
    # lambda^T M = 0 forces lambda_1 = lambda_2 (column u_x), lambda_1 = lambda_3 (x_1),
    # lambda_2 = lambda_4 (x_2): all equal, so with sum 1 the best min weight is 1/4.
    m = certified_margin(EQ41, "form-closed")
    assert m.value == F(1, 4) and m.problem == WEIGHTS
    assert m.primal["weights"] == (F(1, 4),) * 4 and m.primal["t"] == F(1, 4)
    assert m.dual["s"] == F(1, 4)
    assert check_margin(m.to_json()).ok


def test_not_form_closed_by_hand():
    # One row (1, 1) normalised is itself; the best |w| <= 1 motion is (1, 1), t = 2; dual y = 1, ||(1,1)||_1 = 2.
    m = certified_margin([[1, 1]], "not-form-closed")
    assert m.value == -2 and m.primal == {"motion": (1, 1), "t": 2} and m.dual == {"weights": (1,)}
    # (1, 0), (0, 2) normalise to the unit rows: t = 1 at w = (1, 1).
    assert certified_margin([[1, 0], [0, 2]], "not-form-closed").value == -1
    # Rows (1, 0) and (-1, 1): t = min(w1, w2 - w1) is largest at w = (1/2, 1), t = 1/2.
    assert certified_margin([[1, 0], [-1, 1]], "not-form-closed").value == F(-1, 2)


def test_undetermined_is_zero_with_a_proof():
    m = certified_margin(EQ47, "undetermined")
    assert m.value == 0 and m.problem == MOTION and m.primal["t"] == 0
    assert sum(m.dual["weights"]) == 1 and all(y >= 0 for y in m.dual["weights"])
    assert check_margin(json.loads(json.dumps(m.to_json()))).ok


def test_normalisation_is_exact_and_keeps_zero_rows():
    assert normalised_rows([[F(-3, 7), F(1, 7)], [0, 0]]) == ((F(-1), F(1, 3)), (F(0), F(0)))
    # A zero row neither helps nor hurts a form-closed grasp beyond its share of the weight.
    m = certified_margin(EQ41 + [[0, 0, 0]], "form-closed")
    assert m.value == F(1, 5) and check_margin(m.to_json()).ok


def test_row_scaling_leaves_the_margin_unchanged():
    scaled = [[F(k) * x for x in row] for k, row in zip((3, F(1, 2), 7, 10), EQ41)]
    assert certified_margin(scaled, "form-closed").value == F(1, 4)


def test_exact_method_agrees_and_says_so():
    for M, v in ((EQ41, "form-closed"), (EQ47, "undetermined"), ([[1, 0], [-1, 1]], "not-form-closed")):
        a, b = certified_margin(M, v), certified_margin(M, v, method="exact")
        assert a.value == b.value and "cdd.gmp" in b.method and check_margin(b.to_json()).ok


def test_a_certification_may_be_passed_as_the_verdict():
    r = certify(EQ41)
    assert certified_margin(EQ41, r).value == F(1, 4)


@pytest.mark.parametrize(
    "M, verdict, says",
    [
        (EQ47, "not-form-closed", "no motion is strict"),
        ([[1, 1]], "undetermined", "is strict on every row"),
        ([[1, 1]], "form-closed", "rank M = 1 < g = 2"),
        ([[1, 0], [0, 1], [1, 1]], "form-closed", "no weights are positive on every row"),
        ([[1], [2]], "form-closed", "the weights problem has no optimum"),
        (EQ41, "form-closed (order 2)", "expected one of"),
        (EQ41, "undetermined", "the grasp is form-closed"),
        (SQUARE_PAIRS, "undetermined", "the grasp is form-closed"),
    ],
)
def test_a_wrong_verdict_is_refused_in_one_line(M, verdict, says):
    with pytest.raises(InputError, match=None) as info:
        certified_margin(M, verdict)
    assert says in str(info.value) and "\n" not in str(info.value)


def test_undetermined_is_refused_for_a_form_closed_grasp_whatever_the_dual():
    # The dual vertex of SQUARE_PAIRS has zero weights (y = (1/2, 1/2, 0, ...) is optimal): the old guard, which
    # looked for positive dual weights, let a margin of 0 through. C = {0}, so no nonzero motion exists.
    assert certify(SQUARE_PAIRS).verdict.value == "form-closed"
    for method in ("auto", "exact"):
        with pytest.raises(InputError, match=r"C = \{w : M w >= 0\} is \{0\}.*form-closed \(eq. 37\)"):
            certified_margin(SQUARE_PAIRS, "undetermined", method=method)
    assert certified_margin(SQUARE_PAIRS, "form-closed").value == F(1, 6)


def _in_cone(M, w):
    return all(sum(F(a) * F(x) for a, x in zip(row, w)) >= 0 for row in M)


@pytest.mark.parametrize("method", ["auto", "exact"])
@pytest.mark.parametrize("M", [EQ47, [[1, 0], [-1, 0]], [[0]], [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 1]]])
def test_an_undetermined_margin_carries_a_nonzero_motion_in_c(M, method):
    # Eq. 38: t = 0 (no strict motion) and a nonzero w with M w >= 0 (C is not {0}), scaled to max |w_j| = 1.
    for verdict in ("undetermined", certify(M)):
        m = certified_margin(M, verdict, method=method)
        w = m.primal["motion"]
        assert m.value == 0 and max(abs(x) for x in w) == 1 and _in_cone(M, w)
        assert check_margin(m.to_json()).ok


def test_a_certification_of_another_matrix_lends_no_motion():
    # certify(EQ47)'s motion (1, 1, 1) is checked against EQ41's rows, fails (row (0, 0, -1)), and EQ41's own
    # first-order certificate shows C = {0}.
    with pytest.raises(InputError, match="the grasp is form-closed"):
        certified_margin(EQ41, certify(EQ47), method="exact")


def test_a_form_closed_margin_names_rows_of_a_nonsingular_minor():
    m = certified_margin(EQ41, "form-closed")
    rows = m.to_json()["basis_rows"]
    assert len(rows) == 3 and sympy.Matrix([EQ41[i] for i in rows]).det() != 0
    assert any("(named by the report)" in c for c in check_margin(m.to_json()).checked)
    assert "basis_rows" not in certified_margin(EQ47, "undetermined").to_json()


S3 = "sqrt(3)/2"
TRIPOD = [[1, 0], ["-1/2", S3], ["-1/2", "-" + S3]]  # three unit normals 120 degrees apart in the plane


def test_algebraic_form_closed_by_hand():
    # Normalised rows (1, 0), (-1/sqrt(3), 1), (-1/sqrt(3), -1). lambda^T N = 0: lambda_2 = lambda_3 and
    # lambda_1 = 2 lambda_2 / sqrt(3) > lambda_2; with sum 1, lambda_2 = 1 / (2 + 2/sqrt(3)) = (3 - sqrt(3)) / 4.
    m = certified_margin(TRIPOD, "form-closed")
    assert sympy.simplify(m.value - (3 - sympy.sqrt(3)) / 4) == 0
    assert m.to_json()["field"] == "algebraic" and "number field" in m.method
    assert check_margin(json.loads(json.dumps(m.to_json()))).ok


def test_algebraic_undetermined_and_not_form_closed():
    eq55 = [[0, 1, 0], ["-sqrt(3)/2", "-1/2", 0], ["sqrt(3)/2", "-1/2", 0]]  # psi_z free: undetermined
    m = certified_margin(eq55, "undetermined")
    assert m.value == 0 and [abs(x) for x in m.primal["motion"]] == [0, 0, 1]  # the free psi_z
    assert m.to_json()["field"] == "algebraic" and check_margin(m.to_json()).ok
    closed = [[1, 0], ["-1/2", S3], ["-1/2", "-" + S3], [0, -1]]  # the tripod with a fourth normal: form-closed
    with pytest.raises(InputError, match="the grasp is form-closed"):
        certified_margin(closed, "undetermined")
    # (1, 0) and (sqrt(2), 1) normalise to (1, 0) and (1, 1/sqrt(2)): w = (1, 1) gives t = 1.
    assert certified_margin([[1, 0], ["sqrt(2)", 1]], "not-form-closed").value == -1


def test_algebraic_margin_agrees_with_a_float_lp():
    m = certified_margin(TRIPOD, "form-closed")
    N = [[float(sympy.sympify(x)) for x in row] for row in TRIPOD]
    N = [[x / max(abs(y) for y in row) for x in row] for row in N]
    res = linprog([0, 0, 0, -1], A_ub=[[-1, 0, 0, 1], [0, -1, 0, 1], [0, 0, -1, 1]], b_ub=[0, 0, 0],
                  A_eq=[[N[0][0], N[1][0], N[2][0], 0], [N[0][1], N[1][1], N[2][1], 0], [1, 1, 1, 0]],
                  b_eq=[0, 0, 1], bounds=[(None, None)] * 4)
    assert abs(float(m.value) + res.fun) < 1e-9


def test_refusals_of_entries():
    with pytest.raises(UnsupportedEntryError, match="margin not computed for irrational M: .*not known to be algebraic"):
        certified_margin([[1, 0], ["cos(7/10)", 1]], "not-form-closed")
    with pytest.raises(FloatInputError):
        certified_margin([[0.5, 1]], "not-form-closed")
    with pytest.raises(InputError, match="method"):
        certified_margin(EQ41, "form-closed", method="fast")


def _float_margin(M, verdict):
    A = np.array([[float(x) for x in r] for r in normalised_rows(M)])
    n, g = A.shape
    if verdict == "form-closed":  # max t: A^T lam = 0, sum lam = 1, lam >= t
        c = np.r_[np.zeros(n), -1.0]
        A_eq = np.vstack([np.c_[A.T, np.zeros(g)], np.r_[np.ones(n), 0.0]])
        b_eq = np.r_[np.zeros(g), 1.0]
        A_ub = np.c_[-np.eye(n), np.ones(n)]
        res = linprog(c, A_ub=A_ub, b_ub=np.zeros(n), A_eq=A_eq, b_eq=b_eq, bounds=[(None, None)] * (n + 1))
        return -res.fun
    c = np.r_[np.zeros(g), -1.0]  # max t: A w >= t, |w| <= 1
    res = linprog(c, A_ub=np.c_[-A, np.ones(n)], b_ub=np.zeros(n), bounds=[(-1, 1)] * g + [(None, None)])
    return res.fun  # = -t


@st.composite
def matrices(draw, max_rows=7, max_cols=4, bound=4):
    g = draw(st.integers(1, max_cols))
    n = draw(st.integers(1, max_rows))
    rows = draw(st.lists(st.lists(st.integers(-bound, bound), min_size=g, max_size=g), min_size=n, max_size=n))
    return [[F(x) for x in r] for r in rows]


@SETTINGS
@given(matrices())
def test_margin_sign_follows_the_verdict_and_agrees_with_a_float_lp(M):
    verdict = certify(M).verdict.value
    m = certified_margin(M, verdict)
    assert check_margin(m.to_json()).ok
    if verdict == "undetermined":
        assert m.value == 0 and any(m.primal["motion"]) and _in_cone(M, m.primal["motion"])
        return
    if verdict == "form-closed":
        rows = m.basis_rows
        assert len(rows) == len(M[0]) and sympy.Matrix([M[i] for i in rows]).det() != 0
    assert (m.value > 0) == (verdict == "form-closed") and m.value != 0
    assert abs(float(m.value) - _float_margin(M, verdict)) < 1e-7


@SETTINGS
@given(matrices(), st.data())
def test_margin_is_invariant_under_positive_row_scaling_and_order(M, data):
    verdict = certify(M).verdict.value
    perm = data.draw(st.permutations(range(len(M))))
    k = data.draw(st.lists(st.fractions(min_value=F(1, 9), max_value=9), min_size=len(M), max_size=len(M)))
    N = [[k[i] * x for x in M[i]] for i in perm]
    assert certified_margin(N, verdict).value == certified_margin(M, verdict).value


def test_a_larger_random_system_on_both_paths():
    rng = np.random.default_rng(7)
    M = [[F(int(x)) for x in row] for row in rng.integers(-9, 10, size=(40, 8))]
    verdict = certify(M).verdict.value
    a, b = certified_margin(M, verdict), certified_margin(M, verdict, method="exact")
    assert a.value == b.value and abs(float(a.value) - _float_margin(M, verdict)) < 1e-7
