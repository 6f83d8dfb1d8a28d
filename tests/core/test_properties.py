"""Hypothesis properties of the first-order verdict (DESIGN.md, "Tests")."""

from fractions import Fraction as F

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from scipy.optimize import linprog

from symclosure import Verdict, certify, check_report

SETTINGS = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])


@st.composite
def matrices(draw, max_rows=7, max_cols=4, bound=4):
    g = draw(st.integers(1, max_cols))
    n = draw(st.integers(1, max_rows))
    entry = st.integers(-bound, bound)
    rows = draw(st.lists(st.lists(entry, min_size=g, max_size=g), min_size=n, max_size=n))
    return [[F(x) for x in r] for r in rows]


@st.composite
def unimodular_like(draw, g):
    """An invertible rational g x g matrix: a product of elementary operations."""
    T = [[F(int(i == j)) for j in range(g)] for i in range(g)]
    for _ in range(draw(st.integers(0, 4))):
        i, j = draw(st.integers(0, g - 1)), draw(st.integers(0, g - 1))
        if i != j:
            k = F(draw(st.integers(-3, 3)), draw(st.integers(1, 3)))
            for row in T:
                row[j] += k * row[i]
        d = F(draw(st.sampled_from([-2, -1, 1, 2, 3])), draw(st.integers(1, 3)))
        for row in T:
            row[i] *= d
    return T


def _mul(A, B):
    return [[sum((a * B[k][j] for k, a in enumerate(row)), F(0)) for j in range(len(B[0]))] for row in A]


def _check(M, r):
    assert check_report([[str(x) for x in row] for row in M], r.to_json()).ok


@SETTINGS
@given(matrices(), st.data())
def test_verdict_invariant_under_positive_row_scaling_and_permutation(M, data):
    r = certify(M)
    scales = data.draw(st.lists(st.fractions(min_value=F(1, 9), max_value=9).filter(lambda x: x > 0),
                                min_size=len(M), max_size=len(M)))
    perm = data.draw(st.permutations(range(len(M))))
    M2 = [[scales[i] * x for x in M[i]] for i in perm]
    r2 = certify(M2)
    assert r2.verdict is r.verdict
    assert len(r2.equality_rows) == len(r.equality_rows)
    assert {perm[i] for i in r2.equality_rows} == set(r.equality_rows)
    _check(M2, r2)


@SETTINGS
@given(matrices(), st.data())
def test_verdict_invariant_under_invertible_change_of_coordinates(M, data):
    T = data.draw(unimodular_like(len(M[0])))
    r, r2 = certify(M), certify(_mul(M, T))
    assert r2.verdict is r.verdict
    assert r2.equality_rows == r.equality_rows
    if r.free_cone is not None:
        assert len(r2.free_cone.lineality) == len(r.free_cone.lineality)
        assert len(r2.free_cone.rays) == len(r.free_cone.rays)


@SETTINGS
@given(matrices())
def test_float_proposal_and_exact_lp_agree_and_both_certificates_check(M):
    r, e = certify(M, method="auto"), certify(M, method="exact")
    assert r.verdict is e.verdict
    assert r.equality_rows == e.equality_rows
    assert r.free_cone == e.free_cone  # canonical: kernel basis and primitive rays
    _check(M, r)
    _check(M, e)


def _float_verdict(M):
    """The textbook float test, three-way: max t s.t. M w >= t, |w| <= 1; then Lynch & Park."""
    A = np.array(M, dtype=float)
    n, g = A.shape
    res = linprog(np.r_[np.zeros(g), -1.0], A_ub=np.hstack([-A, np.ones((n, 1))]), b_ub=np.zeros(n),
                  bounds=[(-1, 1)] * g + [(None, 1)], method="highs")
    if -res.fun > 1e-9:
        return Verdict.NOT_FORM_CLOSED
    lp = linprog(np.ones(n), A_eq=A.T, b_eq=np.zeros(g), bounds=[(1, None)] * n, method="highs")
    if lp.status == 0 and np.linalg.matrix_rank(A) == g:
        return Verdict.FORM_CLOSED
    return Verdict.UNDETERMINED


@SETTINGS
@given(matrices(max_rows=8, max_cols=5, bound=6))
def test_agrees_with_a_float_lp_on_small_integer_systems(M):
    # Small integer entries keep every margin far above the float tolerance.
    assert certify(M).verdict is _float_verdict(M)


@SETTINGS
@given(matrices())
def test_form_closed_needs_g_plus_one_constraints(M):
    # eq. 51: n_k >= g + 1 is necessary for first-order form-closure.
    if len(M) < len(M[0]) + 1:
        assert certify(M).verdict is not Verdict.FORM_CLOSED
