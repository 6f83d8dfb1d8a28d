"""Float proposals (core/propose.py): HiGHS through highspy, and the pivoted-QR block choice (issue 10).

scipy is used here only as the reference the proposals replace: the same LP
through ``scipy.optimize.linprog`` and LAPACK's dgeqp3 through ``scipy.linalg.qr``.
"""

from __future__ import annotations

import subprocess
import sys
from fractions import Fraction as F

import numpy as np
import pytest
import scipy.linalg
from scipy.optimize import linprog

from symclosure.core import cone
from symclosure.core.propose import pivot_columns, pivot_rows, propose_split
from symclosure.core.rational import EXACT_LP, PROPOSED, rational_pieces


def _systems(seed: int, count: int):
    """Small integer systems: generic, with a positive dependency, and with opposite rows (equalities)."""
    rng = np.random.default_rng(seed)
    for k in range(count):
        n, g = int(rng.integers(2, 12)), int(rng.integers(1, 7))
        A = rng.integers(-3, 4, size=(n, g)).astype(float)
        if k % 3 == 1:
            A = np.vstack([A, -A.sum(axis=0)])
        elif k % 3 == 2:
            A = np.vstack([A, -A[: max(1, n // 2)]])
        if np.any(A):
            yield A


def _scipy_split(A):
    n, g = A.shape
    res = linprog(np.concatenate([np.zeros(g), -np.ones(n)]), A_ub=np.hstack([-A, np.eye(n)]), b_ub=np.zeros(n),
                  bounds=[(None, None)] * g + [(0, 1)] * n, method="highs")
    assert res.status == 0
    return frozenset(int(i) for i in np.flatnonzero(res.x[g:] < 0.5)), -res.fun


@pytest.mark.parametrize("seed", [1, 2])
def test_propose_split_solves_the_same_lp_as_scipy_linprog(seed):
    """Same optimum (sum t) and same E; the dual weights mean what the docstring says."""
    for A in _systems(seed, 60):
        p = propose_split(A)
        assert p is not None
        E, optimum = _scipy_split(A)
        assert p.equalities == E
        n, g = A.shape
        rest = [i for i in range(n) if i not in E]
        t = np.clip(A @ p.motion, 0, 1)
        assert abs(t.sum() - optimum) < 1e-7 and abs(len(rest) - optimum) < 1e-7
        assert np.all(A[list(E)] @ p.motion < 1e-7) if E else True
        assert np.all(A[rest] @ p.motion > 1 - 1e-7) if rest else True
        y = p.weights
        assert np.all(y >= -1e-9) and np.allclose(y @ A, 0, atol=1e-7 * max(1.0, np.abs(y).max()))
        assert all(y[i] >= 1 - 1e-7 for i in E) and all(abs(y[i]) < 1e-9 for i in rest)


def test_propose_split_of_the_centred_gripper_eq47():
    p = propose_split(np.array([[1.0, -1, 0], [-1, 0, 1], [0, 1, -1]]))
    assert p.equalities == frozenset({0, 1, 2})
    assert np.allclose(p.weights, 1)


def test_propose_split_refuses_non_finite_floats():
    assert propose_split(np.array([[1.0, np.nan], [0, 1]])) is None
    assert propose_split(np.array([[np.inf, 0.0], [0, 1]])) is None


def test_propose_split_prints_nothing(capfd):
    """HiGHS writes its banner and log from C++: none of it may reach stdout or stderr."""
    propose_split(np.array([[1.0, 0], [0, 1], [-1, -1]]))
    out, err = capfd.readouterr()
    assert out == "" and err == ""


def _dgeqp3(A, r):
    return [int(i) for i in scipy.linalg.qr(A, pivoting=True, mode="economic")[2][:r]]


def test_pivot_columns_is_dgeqp3_on_generic_matrices():
    """No ties in exact arithmetic: the same pivots as LAPACK, full rank and rank-deficient alike."""
    rng = np.random.default_rng(11)
    for _ in range(300):
        m, n = int(rng.integers(1, 15)), int(rng.integers(1, 15))
        r = int(rng.integers(1, min(m, n) + 1))
        A = rng.standard_normal((m, r)) @ rng.standard_normal((r, n))
        r = np.linalg.matrix_rank(A)
        assert pivot_columns(A, r) == _dgeqp3(A, r)
        assert sorted(pivot_columns(A)) == list(range(n))


def _cond(B):
    s = np.linalg.svd(B, compute_uv=False)
    return s[0] / s[-1]


def test_pivot_columns_chooses_as_well_as_dgeqp3_with_ties():
    """Integer matrices have exact ties, broken by rounding: the same rank, a block as well conditioned."""
    rng = np.random.default_rng(12)
    checked = 0
    for k in range(400):
        m, n = int(rng.integers(1, 15)), int(rng.integers(1, 15))
        A = rng.integers(-1 - k % 2, 2 + k % 2, size=(m, n)).astype(float)
        r = np.linalg.matrix_rank(A)
        if r == 0:
            continue
        ours = pivot_columns(A, r)
        assert len(set(ours)) == r and np.linalg.matrix_rank(A[:, ours]) == r
        assert _cond(A[:, ours]) <= 2 * _cond(A[:, _dgeqp3(A, r)])
        checked += 1
    assert checked > 300


def test_pivot_rows_is_pivot_columns_of_the_transpose():
    A = np.array([[1.0, 2], [0, 0], [3, 1], [3, 1]])
    assert pivot_rows(A, 2) == pivot_columns(A.T, 2) == [2, 0]
    assert pivot_rows(A, 0) == []


def test_pivot_columns_beyond_the_row_count_returns_the_remaining_order():
    A = np.array([[0.0, 1, 2, 0]])
    assert pivot_columns(A, 3) == _dgeqp3(A, 3) == [2, 1, 0]
    assert pivot_columns(A) == _dgeqp3(A, 4)


@pytest.mark.parametrize("k", [-1, 4])
def test_pivot_columns_refuses_an_impossible_count(k):
    with pytest.raises(ValueError, match=f"cannot choose {k} column pivots of a 2 x 3 matrix"):
        pivot_columns(np.ones((2, 3)), k)


def test_pivot_columns_refuses_a_vector():
    with pytest.raises(ValueError, match="2-d array"):
        pivot_columns(np.ones(3))


def _chain(D: int, k: int):
    """Form-closed rows e_0, -D e_i + e_(i+1) (i < k), -e_k twice: the weights span D^k (FINDINGS (c))."""
    g = k + 1
    M = [[1] + [0] * k]
    for i in range(k):
        row = [0] * g
        row[i], row[i + 1] = -D, 1
        M.append(row)
    M += [[0] * k + [-1]] * 2
    return M, g


@pytest.mark.parametrize("D, k", [(20000, 3), (30000, 3), (3 * 10**6, 2)])
def test_weights_far_below_the_largest_are_not_flushed_to_zero(D, k):
    """Weights below 2^-40 of the largest used to round to 0 and reject the plain proposal."""
    M, g = _chain(D, k)
    verdict, E, weights, motion, *_, used = rational_pieces([[F(x) for x in row] for row in M], g)
    assert used == PROPOSED and verdict.value == "form-closed"
    assert cone.check_split(M, g, E, weights, motion) and E == frozenset(range(len(M)))
    assert max(weights) / min(weights) > 10**12


def test_short_rationals_are_kept_when_they_work():
    """The readable certificate of eq. 41 (README): weights 1, 1, 1, 1 from the plain proposal."""
    M = [[1, -1, 0], [-1, 0, 1], [0, 1, 0], [0, 0, -1]]
    verdict, E, weights, *_, used = rational_pieces([[F(x) for x in row] for row in M], 3)
    assert used == PROPOSED and weights == (1, 1, 1, 1)
    assert used != EXACT_LP


def test_the_rational_path_imports_neither_scipy_nor_sympy():
    """Start-up (issue 10): ``symclosure certify`` of a rational matrix loads no scipy and no sympy."""
    code = ("import sys; import symclosure.core.dispatch, symclosure.core.reduced, symclosure.core.matrixfile; "
            "from symclosure.core.dispatch import certify; certify([[1, -1, 0], [-1, 0, 1], [0, 1, 0], [0, 0, -1]]); "
            "print(sorted({m.split('.')[0] for m in sys.modules} & {'scipy', 'sympy'}))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"


def test_without_highspy_scipy_linprog_proposes_the_same(monkeypatch):
    """The fallback when highspy is not installed: the same LP through scipy's copy of HiGHS."""
    import symclosure.core.propose as propose

    A = np.array([[1.0, -1, 0], [-1, 0, 1], [0, 1, -1], [1, 0, 0]])  # eq. 47 and a strict row
    with_highspy = propose_split(A)
    monkeypatch.setattr(propose, "highspy", None)
    without = propose_split(A)
    assert without.equalities == with_highspy.equalities == frozenset({0, 1, 2})
    assert A[3] @ without.motion > 1 - 1e-7 and np.allclose(A[:3] @ without.motion, 0)
    assert np.allclose(without.weights, with_highspy.weights) and np.allclose(without.weights[:3] @ A[:3], 0)


def test_highs_reports_its_optimal_basis():
    A = np.array([[1., -1, 0], [-1, 0, 1], [0, 1, -1], [1, 1, 1]])
    p = propose_split(A)
    cols, rows, upper = p.basis
    assert len(cols) + len(rows) == 4  # one basic variable per row
    assert all(0 <= j < 3 + 4 for j in cols | upper) and all(0 <= i < 4 for i in rows)
    assert upper <= {3 + i for i in range(4)}  # only the t's have an upper bound


def test_a_near_degenerate_system_skips_the_plain_proposal():
    from benchmarks.systems import near_degenerate
    from symclosure.core.rational import REDUCED

    out = rational_pieces(near_degenerate(12, 16, F(1, 10**15), seed=2), 12)
    assert out[0].value == "form-closed" and out[-1] == REDUCED


def test_basis_rows_modulo_p_are_nonsingular_and_an_unlucky_prime_falls_back():
    from symclosure.core.rational import basis_rows_of
    from symclosure.exact.linalg import independent_rows, rank

    rng = np.random.default_rng(3)
    for _ in range(10):
        M = [[int(x) for x in row] for row in rng.integers(-3, 4, size=(9, 5))]
        if rank(M, 5) == 5:
            B = basis_rows_of(M, 5)
            assert list(B) == independent_rows(M, 5) and rank([M[i] for i in B], 5) == 5
    p = (1 << 61) - 1
    assert basis_rows_of([[p, 0], [0, 1], [1, 1]], 2) == (1, 2)  # row 0 vanishes mod p: another valid choice
    assert basis_rows_of([[p, 0], [0, 1]], 2) == (0, 1)  # rank 1 mod p: the exact echelon form decides


def test_large_blocks_go_from_the_shortest_rounding_to_the_floats_exact_values(monkeypatch):
    """Past ``_LARGE`` rows the second round is the floats' exact values alone; they still decide."""
    from symclosure.core import rational

    monkeypatch.setattr(rational, "_LARGE", 0)
    M, g = _chain(3 * 10**6, 2)  # the 4-bit rounding flushes the small weights: the second round decides
    verdict, E, weights, motion, *_, used = rational_pieces([[F(x) for x in row] for row in M], g)
    assert used == PROPOSED and verdict.value == "form-closed"
    assert cone.check_split(M, g, E, weights, motion) and max(weights) / min(weights) > 10**12
