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
