"""cddlib is a proposer too: every answer of core.cone is checked exactly (issue 18)."""

from __future__ import annotations

import random
from fractions import Fraction as F

import pytest

from symclosure.core import cone
from symclosure.exact.linalg import kernel, rank


def near_degenerate_form_closed(g: int, n: int, eps: F, seed: int, strict: bool = False) -> list[list[F]]:
    """Form-closed by construction, with margin ``eps`` (issue 18).

    Rows ``h_i + eps s_i w*``: the h_i positively span the hyperplane w*^perp
    (``lambda^T h = 0``, lambda > 0), ``lambda^T s = 0``, so ``lambda^T M = 0``
    with lambda > 0 and rank M = g (checked): every row is an implicit equality.
    With ``strict``, ``s_i = 1`` instead: ``M w* = eps |w*|^2 > 0``, not form-closed.
    Then a unimodular change of columns, shuffled and positively scaled rows.
    """
    rng = random.Random(seed)
    wstar = [rng.randint(1, 5) * rng.choice((-1, 1)) for _ in range(g)]
    Z = kernel([wstar], g)
    lam = [rng.randint(1, 9) for _ in range(n)]
    C = [[F(rng.randint(-9, 9)) for _ in range(g - 1)] for _ in range(n - 1)]
    C.append([-sum(l * c[k] for l, c in zip(lam, C)) / lam[-1] for k in range(g - 1)])
    s = [F(rng.randint(-9, 9)) for _ in range(n - 1)]
    s.append(-sum(l * x for l, x in zip(lam, s)) / lam[-1])
    if strict:
        s = [F(1)] * n
    rows = [[sum(c[k] * Z[k][j] for k in range(g - 1)) + eps * si * wstar[j] for j in range(g)]
            for c, si in zip(C, s)]
    T = [[int(i == j) for j in range(g)] for i in range(g)]  # unimodular: elementary column operations
    for _ in range(4 * g):
        a, b = rng.sample(range(g), 2)
        k = rng.choice((-2, -1, 1, 2))
        for row in T:
            row[b] += k * row[a]
    scale = [rng.randint(1, 5) for _ in rows]
    rows = [[si * sum(r[k] * T[k][j] for k in range(g)) for j in range(g)] for r, si in zip(rows, scale)]
    rng.shuffle(rows)
    assert rank(rows, g) == g
    return rows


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
