"""Smaller certificates and fewer bits in the exact solves of the rational path (issue 15)."""

from __future__ import annotations

import random
from fractions import Fraction as F

import numpy as np
import pytest

from benchmarks.systems import random_system
from symclosure import Verdict, certify
from symclosure.core.certificate import format_number, format_numbers
from symclosure.core.rational import _common_integers, _one_blas_thread, _short_weights, rational_pieces
from symclosure.exact.linalg import primitive
from symclosure.verify.rational import check_report


def _bits(v) -> int:
    return sum(x.numerator.bit_length() + (x.denominator.bit_length() if x.denominator != 1 else 0) for x in v)


def _rows_scaled(M, rng):
    """Each row times its own positive rational p/q with 6-digit p and q: the same cone."""
    out = []
    for row in M:
        s = F(rng.randint(10**5, 10**6), rng.randint(10**5, 10**6))
        out.append([x * s for x in row])
    return out


@pytest.mark.parametrize("kind", [Verdict.FORM_CLOSED, Verdict.UNDETERMINED])
def test_weights_of_rows_scaled_by_rationals_are_fractions_shorter_than_integers_and_verified(kind):
    rng = random.Random(5)
    M = _rows_scaled(random_system(8, 14, kind, rng), rng)
    r = certify(M)
    assert r.verdict is kind
    w = r.certificate.weights
    assert any(x.denominator != 1 for x in w)  # the integer multiple would carry the lcm of the row factors
    assert _bits(w) < _bits(primitive(w))
    report = r.to_json()
    assert check_report([[str(x) for x in row] for row in M], report).ok
    bad = dict(report, certificate=dict(report["certificate"], weights=[str(F(report["certificate"]["weights"][0]) * 2)]
                                        + report["certificate"]["weights"][1:]))
    assert not check_report(M, bad).ok  # one weight doubled: lambda^T M is no longer 0


def test_integer_matrices_keep_primitive_integer_weights():
    r = certify([[1, -1, 0], [-1, 0, 1], [0, 1, 0], [0, 0, -1]])
    assert r.certificate.weights == (F(1), F(1), F(1), F(1))
    M = [[2, 0], [-4, 0], [0, 6], [0, -3]]  # row contents 2, 4, 6, 3: the fractions would be no shorter
    r = certify(M)
    w = r.certificate.weights
    assert all(x.denominator == 1 and x > 0 for x in w) and primitive(w) == w
    assert w[0] == 2 * w[1] and w[3] == 2 * w[2] and check_report(M, r.to_json()).ok


def test_short_weights_take_the_shorter_multiple():
    assert _short_weights((F(1), F(1)), (F(1, 3), F(1, 5))) == (F(5), F(3))
    lam = _short_weights((F(1), F(1), F(1)), (F(1, 2**50), F(1, 3**40), F(1, 7**20)))
    assert lam == (F(1, 2**50), F(1, 3**40), F(1, 7**20))


def test_row_contents_are_divided_out_without_changing_the_verdict_or_the_equalities():
    rng = random.Random(11)
    M = random_system(6, 9, Verdict.UNDETERMINED, rng)
    big = [[x * (3**40 * (i + 1)) for x in row] for i, row in enumerate(M)]  # rows with a large content
    a, b = rational_pieces(M, 6), rational_pieces(big, 6)
    assert a[0] is b[0] is Verdict.UNDETERMINED and a[1] == b[1]
    lam = b[2]
    assert all(sum(lam[i] * big[i][j] for i in range(9)) == 0 for j in range(6))
    assert all((lam[i] > 0) == (i in b[1]) for i in range(9)) and check_report(big, _report(b)).ok


def _report(pieces):
    verdict, E, weights, motion, basis_rows, _cone, _used = pieces
    return {"verdict": verdict.value, "equality_rows": sorted(E),
            "certificate": {"weights": [str(x) for x in weights], "motion": [str(x) for x in motion],
                            "basis_rows": basis_rows}}


def test_common_integers_are_proportional_to_the_scaled_values_within_2_to_minus_60():
    rng = np.random.default_rng(3)
    values = rng.uniform(1e-12, 1.0, 50)
    scale = [int(x) * 2**40 + 1 for x in rng.integers(1, 2**62, 50)]  # integer scales of about 100 bits
    ks = _common_integers(values, scale)
    assert all(k.denominator == 1 and k > 0 for k in ks)
    exact = [F(float(v)) / s for v, s in zip(values, scale)]
    ratio = [k / e for k, e in zip(ks, exact)]
    assert max(ratio) / min(ratio) - 1 < F(1, 2**59)
    assert _common_integers(np.array([0.0, 0.0]), [1, 1]) is None
    assert _common_integers(np.array([np.inf, 1.0]), [1, 1]) is None


def test_format_numbers_writes_what_format_number_writes():
    values = [F(-7, 2), F(3), 0, 12, F(10**5000, 3), None, F(-1, 10**12)]
    out = format_numbers(values)
    assert out == [None if x is None else format_number(x) for x in values]
    assert out[4].endswith("/3") and len(out[4]) == 5003


def test_large_systems_run_blas_on_one_thread():
    threadpoolctl = pytest.importorskip("threadpoolctl")
    with _one_blas_thread(300 * 200):
        blas = [x for x in threadpoolctl.threadpool_info() if x["user_api"] == "blas"]
        assert blas and all(x["num_threads"] == 1 for x in blas)
    with _one_blas_thread(8 * 6) as ctx:  # small systems skip threadpoolctl entirely
        assert ctx is None
