"""Float proposals (HiGHS through highspy; NumPy pivoted QR): guesses that exact code then verifies.

Nothing here decides anything. :func:`propose_split` guesses which rows of M
are equalities on the whole cone, a motion strict on the others and weights on
the equalities; :mod:`symclosure.core.rational` rebuilds an exact certificate from the
guess and checks it exactly, and falls back to the exact solver when it fails.
:func:`pivot_columns` and :func:`pivot_rows` choose well-conditioned blocks
(QR with column pivoting, LAPACK dgeqp3's rule); exact code proves them nonsingular.

HiGHS is called through ``highspy``, which imports in a fraction of the time
``scipy.optimize`` takes; ``scipy.optimize.linprog`` (the same HiGHS) is used
only when highspy is not installed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

try:
    import highspy
except ImportError:  # pragma: no cover - highspy is a dependency; scipy's copy of HiGHS is the fallback
    highspy = None

__all__ = ["Proposal", "pivot_columns", "pivot_rows", "propose_split"]


@dataclass(frozen=True)
class Proposal:
    """A float guess: ``equalities`` (row indices), ``motion`` and ``weights`` (float arrays).

    ``basis``, when HiGHS reports one: the status of each column (w, then t)
    and of each row, as ``(basic columns, basic rows, columns at their upper
    bound)``, a warm start for the exact simplex (:mod:`symclosure.core.simplex`).
    """

    equalities: frozenset[int]
    motion: np.ndarray
    weights: np.ndarray
    basis: tuple[frozenset[int], frozenset[int], frozenset[int]] | None = None


def _highs_highspy(c, A_ub, lower, upper):
    """min c x s.t. A_ub x <= 0, lower <= x <= upper: (x, row duals) or None."""
    n, nv = A_ub.shape
    # highspy._Highs (in highspy.__all__) is the C++ solver itself; the Highs subclass adds
    # callbacks and prints a banner on construction, before output_flag can be set.
    h = highspy._Highs()
    h.setOptionValue("output_flag", False)
    h.setOptionValue("log_to_console", False)
    h.setOptionValue("presolve", "on")
    h.setOptionValue("simplex_strategy", 1)  # dual simplex, as scipy's linprog(method="highs") asks
    lp = highspy.HighsLp()
    lp.num_col_, lp.num_row_ = nv, n
    lp.col_cost_ = c
    lp.col_lower_, lp.col_upper_ = lower, upper
    lp.row_lower_ = np.full(n, -highspy.kHighsInf)
    lp.row_upper_ = np.zeros(n)
    cols = [np.flatnonzero(A_ub[:, j]) for j in range(nv)]
    lp.a_matrix_.format_ = highspy.MatrixFormat.kColwise
    lp.a_matrix_.num_col_, lp.a_matrix_.num_row_ = nv, n
    lp.a_matrix_.start_ = np.concatenate([[0], np.cumsum([len(r) for r in cols])]).astype(np.int32)
    lp.a_matrix_.index_ = np.concatenate(cols).astype(np.int32)
    lp.a_matrix_.value_ = np.concatenate([A_ub[r, j] for j, r in enumerate(cols)])
    if h.passModel(lp) == highspy.HighsStatus.kError:  # a warning (tiny entries dropped) is no failure
        return None
    h.run()
    if h.getModelStatus() != highspy.HighsModelStatus.kOptimal:
        return None
    sol = h.getSolution()
    basis = None
    b = h.getBasis()
    if b.valid:
        basic, upper = highspy.HighsBasisStatus.kBasic, highspy.HighsBasisStatus.kUpper
        basis = (
            frozenset(j for j, st in enumerate(b.col_status) if st == basic),
            frozenset(i for i, st in enumerate(b.row_status) if st == basic),
            frozenset(j for j, st in enumerate(b.col_status) if st == upper),
        )
    return np.array(sol.col_value), np.array(sol.row_dual), basis


def _highs_scipy(c, A_ub, lower, upper):  # pragma: no cover - only without highspy
    from scipy.optimize import linprog

    res = linprog(c, A_ub=A_ub, b_ub=np.zeros(len(A_ub)), bounds=list(zip(lower, upper)), method="highs")
    if res.status != 0:
        return None
    return res.x, np.asarray(res.ineqlin.marginals), None


def propose_split(A: np.ndarray) -> Proposal | None:
    """Solve ``max sum t`` s.t. ``A w >= t``, ``0 <= t <= 1`` (w free) with HiGHS.

    By the cone property the optimum has ``t_i = 1`` exactly off the implicit
    equalities E and ``t_i = 0`` on E; the LP dual gives weights ``y >= 0`` with
    ``y^T A = 0`` and ``y_i >= 1`` on E. Returns None if HiGHS fails.

    >>> p = propose_split(np.array([[1., -1, 0], [-1, 0, 1], [0, 1, -1]]))
    >>> sorted(p.equalities)
    [0, 1, 2]
    """
    A = np.asarray(A, dtype=float)
    n, g = A.shape
    # Variables x = (w, t); constraints -A w + t <= 0.
    c = np.concatenate([np.zeros(g), -np.ones(n)])
    A_ub = np.hstack([-A, np.eye(n)])
    lower = np.concatenate([np.full(g, -np.inf), np.zeros(n)])
    upper = np.concatenate([np.full(g, np.inf), np.ones(n)])
    if not (np.all(np.isfinite(A))):
        return None
    solved = (_highs_highspy if highspy is not None else _highs_scipy)(c, A_ub, lower, upper)
    if solved is None:
        return None
    x, duals, basis = solved
    w, t = x[:g], x[g:]
    weights = -duals  # HiGHS row duals are <= 0 for <= rows of a min
    equalities = frozenset(int(i) for i in np.flatnonzero(t < 0.5))
    return Proposal(equalities=equalities, motion=w, weights=weights, basis=basis)


def pivot_columns(A: np.ndarray, k: int | None = None) -> list[int]:
    """The first ``k`` column pivots of Householder QR with column pivoting of A (all if k is None).

    LAPACK's dgeqp3/dlaqp2 rule (Businger-Golub), step for step: take the
    column of largest remaining norm (first index on ties), reflect, downdate
    the other norms and recompute a norm once cancellation has eaten half its
    digits. A proposal only: callers prove the chosen block nonsingular exactly.

    >>> pivot_columns(np.array([[1., 0, 3], [0, 2, 0]]), 2)
    [2, 1]
    >>> pivot_columns(np.array([[1., 2], [2, 4]]))
    [1, 0]
    """
    R = np.array(A, dtype=float, copy=True)
    if R.ndim != 2:
        raise ValueError(f"pivot_columns needs a 2-d array, got {R.ndim} dimensions")
    m, nc = R.shape
    k = nc if k is None else k
    if not 0 <= k <= nc:
        raise ValueError(f"cannot choose {k} column pivots of a {m} x {nc} matrix")
    perm = np.arange(nc)
    vn1 = np.linalg.norm(R, axis=0)  # downdated norms of the remaining parts of the columns
    vn2 = vn1.copy()  # the norms when last computed exactly
    tol3z = np.sqrt(np.finfo(float).eps / 2)
    for i in range(min(k, m)):  # past min(m, nc) the order is dgeqp3's: whatever the swaps left
        p = i + int(np.argmax(vn1[i:]))
        if p != i:
            R[:, [i, p]] = R[:, [p, i]]
            perm[[i, p]] = perm[[p, i]]
            vn1[p], vn2[p] = vn1[i], vn2[i]
        alpha, x = R[i, i], R[i + 1 :, i]
        xnorm = np.linalg.norm(x)
        if xnorm != 0:  # dlarfg: H = I - tau v v^T with v = (1, x / (alpha - beta))
            beta = -np.copysign(np.hypot(alpha, xnorm), alpha)
            tau = (beta - alpha) / beta
            v = np.concatenate([[1.0], x / (alpha - beta)])
            rest = R[i:, i + 1 :]
            rest -= tau * np.outer(v, v @ rest)
            R[i, i] = beta
            R[i + 1 :, i] = 0.0
        js = i + 1 + np.flatnonzero(vn1[i + 1 :] != 0)  # the norm downdate, vectorised
        if len(js):
            temp = np.maximum(1.0 - (np.abs(R[i, js]) / vn1[js]) ** 2, 0.0)
            again = temp * (vn1[js] / vn2[js]) ** 2 <= tol3z
            down = js[~again]
            vn1[down] *= np.sqrt(temp[~again])
            for j in js[again]:  # cancellation ate half the digits: recompute
                vn1[j] = vn2[j] = np.linalg.norm(R[i + 1 :, j]) if i + 1 < m else 0.0
    return [int(j) for j in perm[:k]]


def pivot_rows(A: np.ndarray, k: int | None = None) -> list[int]:
    """The first ``k`` row pivots of A: :func:`pivot_columns` of A^T.

    >>> pivot_rows(np.array([[1., 2], [0, 0], [3, 1]]), 2)
    [2, 0]
    """
    return pivot_columns(np.asarray(A).T, k)
