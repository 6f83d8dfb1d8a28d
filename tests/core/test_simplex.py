"""The exact simplex from a float basis decides when both proposals fail, before cdd.gmp (issue 15)."""

from __future__ import annotations

import random
from fractions import Fraction as F

import pytest

from benchmarks.systems import near_degenerate
from symclosure import Verdict, certify
from symclosure.core import cone, rational, reduced, simplex
from symclosure.exact.linalg import integer_rows


def _pivots(monkeypatch):
    seen = {}
    real = simplex.solve_lp

    def counting(A, n, r, start=None, max_pivots=20000):
        out = real(A, n, r, start, max_pivots)
        seen["pivots"] = None if out is None else out[3]
        seen["warm"] = start is not None
        return out

    monkeypatch.setattr(simplex, "solve_lp", counting)
    return seen


def test_simplex_split_agrees_with_cdd_on_random_small_systems():
    rng = random.Random(11)
    for _ in range(40):
        g, n = rng.randint(1, 5), rng.randint(1, 8)
        M = [[rng.randint(-2, 2) for _ in range(g)] for _ in range(n)]
        got = simplex.simplex_split(M, g)
        assert got is not None, M
        assert cone.check_split(M, g, *got), M
        assert got[0] == cone.split(M, g)[0], M


def test_the_optimum_has_t_zero_on_E_and_one_elsewhere():
    # eq. 47 plus a strict row: E = {0, 1, 2}
    A = [[1, -1, 0], [-1, 0, 1], [0, 1, -1], [1, 1, 1]]
    basis, x, y, pivots = simplex.solve_lp(A, 4, 3)  # rank 3: every column
    assert [x[3 + i] for i in range(4)] == [0, 0, 0, 1]
    assert all(v <= -1 for v in y[:3]) and y[3] == 0


def test_highs_basis_is_a_warm_start(monkeypatch):
    M = integer_rows(near_degenerate(12, 16, F(1, 10**15), seed=7))
    found = {}
    reduced.reduced_split(M, 12, found=found)
    assert isinstance(found["basis"], simplex.Basis) and len(found["basis"].basic) == 16
    seen = _pivots(monkeypatch)
    warm = simplex.simplex_split(M, 12, found["J"], found["basis"])
    warm_pivots = seen["pivots"]
    cold = simplex.simplex_split(M, 12, found["J"])
    assert warm == cold or warm[0] == cold[0] == frozenset(range(16))
    assert cone.check_split(M, 12, *warm)
    assert warm_pivots < seen["pivots"]  # fewer exact pivots from HiGHS's basis than from w = t = s = 0


def test_an_invalid_warm_start_falls_back_to_the_cold_start():
    M = [[1, -1, 0], [-1, 0, 1], [0, 1, -1], [1, 1, 1]]
    bad = simplex.Basis([3, 3 + 4, 0, 1], set())  # t_0 and s_0 both basic: a singular basis
    assert simplex.simplex_split(M, 3, [0, 1, 2], bad)[0] == frozenset({0, 1, 2})
    short = simplex.Basis([0], set())  # too few basic columns
    assert simplex.simplex_split(M, 3, [0, 1, 2], short)[0] == frozenset({0, 1, 2})
    infeasible = simplex.Basis([0, 1, 2, 3 + 4 + 3], set())  # w basic, rows 0-2 tight: t = 0, w = 0; fine
    assert simplex.simplex_split(M, 3, [0, 1, 2], infeasible)[0] == frozenset({0, 1, 2})


@pytest.mark.parametrize("strict, verdict", [(False, Verdict.FORM_CLOSED), (True, Verdict.NOT_FORM_CLOSED)])
def test_certify_uses_the_simplex_when_both_proposals_fail(monkeypatch, strict, verdict):
    monkeypatch.setattr(rational, "_exact_from_proposal", lambda M, g: None)
    real = reduced.reduced_split
    monkeypatch.setattr(reduced, "reduced_split", lambda M, g, timings=None, found=None: real(M, g, found=found) and None)
    M = near_degenerate(10, 14, F(1, 10**15), seed=3, strict=strict)
    r = certify(M)  # the independent verifier has re-checked it
    assert r.verdict is verdict
    assert r.method == rational.SIMPLEX


def test_certify_undetermined_by_the_simplex(monkeypatch):
    monkeypatch.setattr(rational, "_exact_from_proposal", lambda M, g: None)
    monkeypatch.setattr(reduced, "reduced_split", lambda M, g, timings=None, found=None: None)
    r = certify([[1, -1, 0], [-1, 0, 1], [0, 1, -1], [1, 1, 1]])  # no warm start: J found exactly
    assert r.verdict is Verdict.UNDETERMINED and r.method == rational.SIMPLEX
    assert r.equality_rows == (0, 1, 2)


def test_a_failed_simplex_leaves_cdd_to_decide(monkeypatch):
    monkeypatch.setattr(rational, "_exact_from_proposal", lambda M, g: None)
    monkeypatch.setattr(reduced, "reduced_split", lambda M, g, timings=None, found=None: None)
    monkeypatch.setattr(simplex, "solve_lp", lambda *a, **k: None)
    r = certify([[1, -1, 0], [-1, 0, 1], [0, 1, 0], [0, 0, -1]])
    assert r.verdict is Verdict.FORM_CLOSED and r.method == rational.EXACT_LP


def test_a_wrong_optimum_is_caught_by_the_exact_check(monkeypatch):
    real = simplex.solve_lp

    def lying(A, n, r, start=None, max_pivots=20000):
        basis, x, y, pivots = real(A, n, r, start, max_pivots)
        x = dict(x)
        x[r] = 1  # claim that row 0 is strict
        return basis, x, y, pivots

    monkeypatch.setattr(simplex, "solve_lp", lying)
    assert simplex.simplex_split([[1, -1, 0], [-1, 0, 1], [0, 1, -1], [1, 1, 1]], 3) is None


def test_a_primal_infeasible_warm_start_is_repaired_by_dual_pivots(monkeypatch):
    M = integer_rows(near_degenerate(30, 40, F(1, 10**15), seed=2, strict=True))
    found = {}
    reduced.reduced_split(M, 30, found=found)
    start = found["basis"]
    A = [[row[j] for j in found["J"]] for row in M]
    blocks = simplex._blocks(A, 40, 30, start.basic)
    x = simplex._primal(A, 40, 30, blocks, start.at_upper)
    assert not simplex._feasible(x, 40, 30)  # HiGHS's basis is slightly infeasible in exact arithmetic
    calls = []
    real = simplex._dual_simplex
    monkeypatch.setattr(simplex, "_dual_simplex", lambda *a: calls.append(1) or real(*a))
    seen = _pivots(monkeypatch)
    got = simplex.simplex_split(M, 30, found["J"], start)
    assert calls and got is not None and got[0] == frozenset() and cone.check_split(M, 30, *got)
    assert seen["pivots"] < 10  # the cold start takes about 115 primal pivots here
