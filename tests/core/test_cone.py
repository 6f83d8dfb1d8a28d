"""cddlib is a proposer too: every answer of core.cone is checked exactly (issue 18)."""

from __future__ import annotations

from fractions import Fraction as F

import pytest

from benchmarks.systems import near_degenerate as near_degenerate_form_closed  # one generator (issue 15)
from symclosure.core import cone


@pytest.mark.parametrize("digits", [9, 14, 15])
def test_implicit_equalities_near_degenerate_form_closed(digits):
    M = near_degenerate_form_closed(30, 40, F(1, 10**digits), seed=digits)
    assert cone.implicit_equalities(M, 30) == frozenset(range(40))


def test_split_is_checked_and_proves_its_answer():
    M = [[1, -1, 0], [-1, 0, 1], [0, 1, -1], [1, 0, 0], [0, 0, 1]]
    E, lam, w = cone.split(M, 3)
    assert E == {0, 1, 2}
    assert cone.check_split(M, 3, E, lam, w)
    assert not cone.check_split(M, 3, E | {3}, lam, w)  # the support must be E
    assert not cone.check_split(M, 3, E, lam, None)  # rows off E need a strict motion
    assert not cone.check_split(M, 3, E, (1, 1, 2, 0, 0), w)  # lambda^T M != 0
    assert not cone.check_split(M, 3, E, lam, (1, 1, 0))  # not zero on E
    assert not cone.check_split(M, 3, E, (1, 1, 1, 0, -1), w)  # negative weight


def _wrong(lp):
    """cddlib's answer with every t flipped: a claim that every row is strict."""
    return cone.LPSolution(lp.obj_value, (*lp.primal_solution[:3], *([F(1)] * 4)), ())


def test_a_wrong_dual_simplex_answer_is_caught_and_criss_cross_decides(monkeypatch):
    real = cone._solve_here

    def lying(array, lin_set, objective, maximize, solver):
        lp = real(array, lin_set, objective, maximize, solver)
        return _wrong(lp) if solver == cone.cdd.LPSolverType.DUAL_SIMPLEX and len(array) == 4 * 3 else lp

    monkeypatch.setattr(cone, "_solve_here", lying)
    # eq. 47 plus a strict row: in the child the monkeypatched function runs (fork keeps it)
    E, lam, w = cone.split([[1, -1, 0], [-1, 0, 1], [0, 1, -1], [1, 1, 1]], 3)
    assert E == {0, 1, 2} and lam == (F(1), F(1), F(1), F(0)) and w == (F(1), F(1), F(1))


def test_wrong_answers_from_both_solvers_are_an_error_never_a_verdict(monkeypatch):
    real = cone._solve_here
    monkeypatch.setattr(cone, "_solve_here", lambda *a: _wrong(real(*a)))
    with pytest.raises(ArithmeticError, match="failed the exact check"):
        cone.split([[1, -1, 0], [-1, 0, 1], [0, 1, -1], [1, 1, 1]], 3)


def test_strict_motion_and_positive_weights_are_checked():
    M = [[1, -1, 0], [-1, 0, 1], [0, 1, -1], [1, 1, 1]]
    w = cone.strict_motion(M, 3, {0, 1, 2})
    assert [sum(a * b for a, b in zip(r, w)) > 0 for r in M] == [False, False, False, True]
    assert cone.positive_weights(M, 3, [0, 1, 2]) == (F(1), F(1), F(1), F(0))
    with pytest.raises(ArithmeticError):
        cone.positive_weights(M, 3, [0, 1, 2, 3])  # row 3 is strict: no such weights
    with pytest.raises(ArithmeticError):
        cone.strict_motion(M, 3, {0})  # rows 1, 2 are implicit equalities too


def test_cone_generators_are_checked():
    lin, rays = cone.cone_generators([[1, 0, 0], [0, 1, 0], [-1, -1, 0]], 3)
    assert lin == [(F(0), F(0), F(1))] and rays == []
    lin, rays = cone.cone_generators([[1, 0], [0, 1]], 2)
    assert lin == [] and rays == [(F(1), F(0)), (F(0), F(1))]


def test_a_one_dimensional_free_cone_needs_no_double_description_and_agrees_with_it():
    import random

    from symclosure.core import rational

    rng = random.Random(8)
    for _ in range(30):
        a = [F(rng.randint(-2, 2)) for _ in range(rng.randint(1, 5))]
        assert rational._rays_on_a_line(a) == cone.cone_generators([[x] for x in a], 1)[1], a
    # eq. 47 plus a row on the free line's positive side: the ray (1, 1, 1) by both routes
    r = rational.rational_pieces([[F(x) for x in row] for row in ([1, -1, 0], [-1, 0, 1], [2, 1, -3], [1, 1, 1])], 3)
    assert r[0].value == "undetermined" and r[5].rays == ((F(1), F(1), F(1)),) and r[5].lineality == ()
