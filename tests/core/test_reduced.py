"""The reduced-basis proposal decides near-degenerate systems with no exact LP (issue 15)."""

from __future__ import annotations

from fractions import Fraction as F

import pytest

from symclosure import Verdict, certify
from symclosure.core import cone
from symclosure.core.rational import EXACT_LP
from symclosure.core.reduced import reduced_split
from symclosure.exact.linalg import integer_rows
from benchmarks.systems import near_degenerate as near_degenerate_form_closed


@pytest.mark.parametrize("digits", [12, 15])
def test_near_degenerate_form_closed_needs_no_exact_lp(digits):
    M = near_degenerate_form_closed(30, 40, F(1, 10**digits), seed=digits)
    r = certify(M)  # the independent verifier has re-checked it
    assert r.verdict is Verdict.FORM_CLOSED
    assert r.method != EXACT_LP


def test_near_degenerate_not_form_closed_needs_no_exact_lp():
    M = near_degenerate_form_closed(30, 40, F(1, 10**15), seed=4, strict=True)
    r = certify(M)
    assert r.verdict is Verdict.NOT_FORM_CLOSED
    assert r.method != EXACT_LP


def test_reduced_split_is_checked_or_none():
    M = integer_rows(near_degenerate_form_closed(8, 12, F(1, 10**15), seed=5))
    split = reduced_split(M, 8)
    assert split is not None
    assert cone.check_split(M, 8, *split) and split[0] == frozenset(range(12))
    assert reduced_split([[0, 0], [0, 0]], 2) is None


def test_c_floats_gain_precision_until_they_are_accurate():
    import numpy as np

    from symclosure.core import reduced

    # M_RJ = [[k, k], [k, k + 1]], k = 10^40: cond ~ 10^80, beyond 128 bits
    k = 10**40
    M = [[k, k], [k, k + 1], [1, 0], [3, -7]]
    C = reduced._c_floats(M, [0, 1], [0, 1])
    # exact: C_i = M_i M_RJ^{-1}, M_RJ^{-1} = [[k + 1, -k], [-k, k]] / k
    exact = [[float(F(a * (k + 1) - b * k, k)), float(F(-a * k + b * k, k))] for a, b in ([1, 0], [3, -7])]
    assert np.array_equal(C[[0, 1]], np.eye(2))
    assert np.allclose(C[2:], exact, rtol=1e-12, atol=0)


def test_reduced_basis_swaps_until_c_is_well_scaled():
    import numpy as np

    from symclosure.core import reduced
    from symclosure.core.blocks import integer_matrix

    M = integer_rows(near_degenerate_form_closed(20, 30, F(1, 10**15), seed=2))
    C, R, J, r, sweeps = reduced.reduced_basis(M, integer_matrix(M), 20)
    assert r == 20 and np.max(np.abs(C)) <= 1e3
    assert np.allclose(C[R], np.eye(20))


def test_reduced_split_hands_its_columns_and_basis_to_the_simplex():
    from symclosure.core.simplex import Basis

    M = integer_rows(near_degenerate_form_closed(8, 12, F(1, 10**15), seed=5))
    found = {}
    assert reduced_split(M, 8, found=found) is not None
    assert len(found["J"]) == 8 and isinstance(found["basis"], Basis)
