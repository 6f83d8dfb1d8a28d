"""An exact bounded simplex for the core's LP, warm-started from a float basis (issue 15).

The LP is the one HiGHS proposes from (:func:`symclosure.core.propose.propose_split`),
on integer columns ``A = M_J`` that span col(M)::

    max sum t   s.t.   A w - t - s = 0,   0 <= t <= 1,   s >= 0,   w free.

Its optimum has ``t_i = 0`` exactly on the implicit equalities E and
``t_i = 1`` elsewhere; the optimal duals ``y`` satisfy ``y^T A = 0``,
``y >= 0`` and ``y_i >= 1`` on E (the LP's row duals are ``-y``) (support exactly E, since a positive weight on
a row proves it zero on C), and ``w`` is the strict motion: the split of
:mod:`symclosure.core.rational`, proved by ``y`` and ``w``.

A basis is the set of basic columns; every row has at most one of ``t_i``,
``s_i`` basic, so with W the basic w's and L the rows covered by neither, the
basis matrix reduces to the square block ``A_LW`` (a Schur complement of the
unit columns): each solve is one FLINT integer solve of size ``|W| <= rank M``,
not of size n. HiGHS's optimal basis is the warm start; if it is not primal
feasible in exact arithmetic but dual feasible, dual simplex pivots repair
it, and otherwise the simplex starts from ``w = t = s = 0``.
Dantzig's rule with Bland's rule after a run of degenerate pivots
terminates. Whatever this returns is checked again by the caller
(:func:`symclosure.core.cone.check_split`), and None sends it to cdd.gmp.
"""

from __future__ import annotations

from fractions import Fraction

import flint

from symclosure.core.blocks import fmpq, fraction, solve_columns, submatrix
from symclosure.exact import linalg

__all__ = ["Basis", "simplex_split", "solve_lp"]

# Column indices: w_j = j (0 <= j < r), t_i = r + i, s_i = r + n + i.
_BLAND_AFTER = 30  # consecutive degenerate pivots before Bland's rule (no cycling)


class Basis:
    """The basic columns and, for each nonbasic t, whether it sits at its upper bound 1."""

    def __init__(self, basic: list[int], at_upper: set[int]):
        self.basic = list(basic)
        self.at_upper = set(at_upper)


def _blocks(A, n: int, r: int, basic: list[int]):
    """W (basic w's), U (row -> basic unit column), L (rows covered by no unit column); None if invalid."""
    W = sorted(j for j in basic if j < r)
    U: dict[int, int] = {}
    for j in basic:
        if j >= r:
            i = (j - r) % n
            if i in U:
                return None  # t_i and s_i both basic: two equal columns
            U[i] = j
    L = [i for i in range(n) if i not in U]
    if len(L) != len(W) or len(basic) != n:
        return None
    return W, U, L


_CACHE: dict = {}  # the blocks of the current basis, per solve_lp call (cleared there)


def _block(A, L, W, transpose: bool):
    """A_LW (or its transpose) as an fmpz_mat, kept while the basis stays."""
    key = (tuple(L), tuple(W), transpose)
    blk = _CACHE.pop(key, None)  # least recently used first: A itself stays
    if blk is None:
        other = _CACHE.get((key[0], key[1], not transpose))
        blk = other.transpose() if other is not None else submatrix(A, L, W)
        if transpose and other is None:
            blk = blk.transpose()
        while len(_CACHE) >= 16:
            _CACHE.pop(next(iter(_CACHE)))
    _CACHE[key] = blk
    return blk


def _times(A, rows, W, v, transpose: bool = False) -> list:
    """``A_{rows,W} v`` (or ``A_{rows,W}^T v``) exactly, by one FLINT product."""
    rows = list(rows)
    if not rows or not W:
        return [flint.fmpq(0)] * (len(W) if transpose else len(rows))
    blk = _block(A, rows, W, transpose)
    out = flint.fmpq_mat(blk) * flint.fmpq_mat(len(v), 1, [fmpq(x) for x in v])
    return [out[k, 0] for k in range(out.nrows())]


def _solve(A, L, W, rhs: list, transpose: bool = False) -> list | None:
    """x with ``A_LW x = rhs`` (or ``A_LW^T x = rhs``) exactly; None if singular."""
    if not W:
        return []
    try:
        X = solve_columns(_block(A, L, W, transpose), flint.fmpq_mat(len(rhs), 1, [fmpq(v) for v in rhs]))
    except ZeroDivisionError:
        return None
    return [X[k, 0] for k in range(X.nrows())]


def _column(A, n: int, r: int, j: int, i: int):
    """Entry (i, j) of the constraint matrix [A | -I | -I]."""
    if j < r:
        return A[i][j]
    return -1 if (j - r) % n == i else 0


def _primal(A, n, r, blocks, at_upper) -> dict | None:
    """Values of the basic variables: B x_B = sum over t_i at 1 of e_i (nonbasic w = s = 0)."""
    W, U, L = blocks
    b = [1 if (r + i) in at_upper else 0 for i in range(n)]
    xW = _solve(A, L, W, [b[i] for i in L])
    if xW is None:
        return None
    x = dict(zip(W, xW))
    Ur = list(U)
    for i, v in zip(Ur, _times(A, Ur, W, xW)):  # row i: A_iW x_W - x_j = b_i
        x[U[i]] = v - b[i]
    return x


def _left_solve(A, n, blocks, cost) -> list | None:
    """v with ``B^T v = c_B``, ``cost(j)`` giving c_j for each basic column j.

    A basic unit column j of row i gives ``v_i = -c_j``; the basic w's then give
    ``A_LW^T v_L = c_W - A_UW^T v_U``.
    """
    W, U, L = blocks
    v = [flint.fmpq(0)] * n
    for i, j in U.items():
        v[i] = flint.fmpq(-cost(j))
    Ur = list(U)
    rhs = [cost(w) - x for w, x in zip(W, _times(A, Ur, W, [v[i] for i in Ur], True))]
    vL = _solve(A, L, W, rhs, True)
    if vL is None:
        return None
    for i, x in zip(L, vL):
        v[i] = x
    return v


def _duals(A, n, r, blocks) -> list | None:
    """y with B^T y = c_B (c = 1 on the t's)."""
    return _left_solve(A, n, blocks, lambda j: 1 if r <= j < r + n else 0)


def _row_of_inverse(A, n, r, blocks, p) -> list | None:
    """rho with B^T rho = e_p for the basic column p: row p of B^{-1}, by rows."""
    return _left_solve(A, n, blocks, lambda j: 1 if j == p else 0)


def _dot_column(A, n, r, j, v) -> flint.fmpq:
    """a_j^T v for column j of [A | -I | -I]."""
    if j < r:
        return sum((A[i][j] * v[i] for i in range(n)), flint.fmpq(0))
    return -v[(j - r) % n]


def _reduced_cost(A, n, r, j, y) -> flint.fmpq:
    """d_j = c_j - a_j^T y (c = 1 on the t's)."""
    return (1 if r <= j < r + n else 0) - _dot_column(A, n, r, j, y)


def _dual_feasible(A, n, r, basis: Basis, y) -> bool:
    basic = set(basis.basic)
    for j in range(r + 2 * n):
        if j in basic:
            continue
        d = _reduced_cost(A, n, r, j, y)
        if (d != 0) if j < r else (d < 0 if j in basis.at_upper else d > 0):
            return False
    return True


def _dual_simplex(A, n, r, basis: Basis, max_pivots: int) -> Basis | None:
    """Bounded dual simplex from a dual feasible basis to a primal feasible one, or None.

    The leaving variable is the first basic one out of its bounds; the entering
    one keeps every reduced cost's sign (smallest ratio, first index on ties).
    """
    for _ in range(max_pivots):
        blocks = _blocks(A, n, r, basis.basic)
        x = _primal(A, n, r, blocks, basis.at_upper) if blocks else None
        if x is None:
            return None
        out = [j for j in sorted(x) if j >= r and (x[j] < 0 or (j < r + n and x[j] > 1))]
        if not out:
            return basis
        p = out[0]
        low = x[p] < 0  # x_p must rise to 0 (else fall to 1)
        rho = _row_of_inverse(A, n, r, blocks, p)
        y = _duals(A, n, r, blocks)
        if rho is None or y is None:
            return None
        basic = set(basis.basic)
        best, q = None, None
        At_rho = _times(A, range(n), range(r), rho, True)
        At_y = _times(A, range(n), range(r), y, True)
        for j in range(r + 2 * n):
            if j in basic:
                continue
            a = At_rho[j] if j < r else -rho[(j - r) % n]  # x_p changes by -a per unit of x_j
            if a == 0:
                continue
            if j >= r:
                up = j not in basis.at_upper  # x_j can only rise from 0 (or fall from 1)
                if (a < 0) != (up == low):
                    continue
            d = -At_y[j] if j < r else (1 if j < r + n else 0) + y[(j - r) % n]
            ratio = abs(d / a)
            if best is None or ratio < best:
                best, q = ratio, j
        if q is None:
            return None  # the LP would be infeasible: impossible (w = t = s = 0); a bug, never a verdict
        basis.at_upper.discard(q)
        basis.basic[basis.basic.index(p)] = q
        if not low and p < r + n:
            basis.at_upper.add(p)
    return None


def _direction(A, n, r, blocks, q) -> dict | None:
    """alpha = B^{-1} a_q, keyed by basic column."""
    W, U, L = blocks
    a = [_column(A, n, r, q, i) for i in range(n)]
    aW = _solve(A, L, W, [a[i] for i in L])
    if aW is None:
        return None
    alpha = dict(zip(W, aW))
    Ur = list(U)
    for i, v in zip(Ur, _times(A, Ur, W, aW)):
        alpha[U[i]] = v - a[i]
    return alpha


def _feasible(x: dict, n: int, r: int) -> bool:
    return all(v >= 0 and (j >= r + n or v <= 1) for j, v in x.items() if j >= r)


def solve_lp(A, n: int, r: int, start: Basis | None = None, max_pivots: int = 20000):
    """Exact optimum of the core's LP on integer columns A (n x r): (basis, x, y, pivots) or None.

    ``x`` maps every column to its value, ``y`` is the dual of the rows: ``-y``
    are the weights (``y <= 0``, ``y_i <= -1`` where ``t_i = 0``, ``y^T A = 0``).

    >>> basis, x, y, pivots = solve_lp([[1], [-1]], 2, 1)
    >>> [x[1 + i] for i in range(2)], [int(v) for v in y]
    ([0, 0], [-1, -1])
    """
    _CACHE.clear()
    try:
        return _solve_lp(A, n, r, start, max_pivots)
    finally:
        _CACHE.clear()


def _solve_lp(A, n: int, r: int, start: Basis | None, max_pivots: int):
    basis = None
    if start is not None:
        blocks = _blocks(A, n, r, start.basic)
        if blocks is not None:
            x = _primal(A, n, r, blocks, start.at_upper)
            if x is not None and _feasible(x, n, r):
                basis = Basis(start.basic, start.at_upper)
            elif x is not None:  # primal infeasible: the dual simplex repairs it if it is dual feasible
                y = _duals(A, n, r, blocks)
                warm = Basis(start.basic, start.at_upper)
                if y is not None and _dual_feasible(A, n, r, warm, y):
                    basis = _dual_simplex(A, n, r, warm, 2 * (n + r))
    if basis is None:  # w = t = s = 0 is feasible: all s basic
        basis = Basis([r + n + i for i in range(n)], set())
    degenerate = 0
    for pivots in range(max_pivots + 1):
        blocks = _blocks(A, n, r, basis.basic)
        x = _primal(A, n, r, blocks, basis.at_upper) if blocks else None
        y = _duals(A, n, r, blocks) if x is not None else None
        if y is None:
            return None  # a singular basis: a bug, never a verdict
        basic = set(basis.basic)
        # reduced costs d_j = c_j - a_j^T y; for the w's, one product A^T y
        Aty = _times(A, range(n), range(r), y, True)
        best, q, sigma = None, None, 0
        for j in range(r + 2 * n):
            if j in basic:
                continue
            if j < r:
                d = -Aty[j]
                if d == 0:
                    continue
                s = 1 if d > 0 else -1
            else:
                i = (j - r) % n
                d = (1 if j < r + n else 0) + y[i]
                if j in basis.at_upper:
                    if d >= 0:
                        continue
                    s = -1
                elif d > 0:
                    s = 1
                else:
                    continue
            if degenerate >= _BLAND_AFTER:  # Bland: the first improving column
                q, sigma = j, s
                break
            if best is None or abs(d) > best:
                best, q, sigma = abs(d), j, s
        if q is None:
            values = {j: 0 for j in range(r + 2 * n)}
            for j in basis.at_upper:
                values[j] = 1
            values.update(x)
            return basis, values, y, pivots
        alpha = _direction(A, n, r, blocks, q)
        if alpha is None:
            return None
        # x_B(theta) = x_B - sigma theta alpha; entering moves by sigma theta
        theta, leave, bound = None, None, None
        if q >= r and q < r + n:
            theta = flint.fmpq(1)  # a t can flip to its other bound
        for j in sorted(alpha):
            a = sigma * alpha[j]
            if a == 0 or j < r:
                continue
            if a > 0:  # x_j decreases to its lower bound 0
                lim, at = x[j] / a, 0
            elif j < r + n:  # a t increases to 1
                lim, at = (x[j] - 1) / a, 1
            else:
                continue
            if theta is None or lim < theta:
                theta, leave, bound = lim, j, at
        if theta is None:
            return None  # unbounded: impossible (sum t <= n); a bug, never a verdict
        degenerate = degenerate + 1 if theta == 0 else 0
        if leave is None:  # bound flip of the entering t
            basis.at_upper ^= {q}
            continue
        basis.at_upper.discard(q)
        k = basis.basic.index(leave)
        basis.basic[k] = q
        if bound == 1:
            basis.at_upper.add(leave)
    return None


def simplex_split(M, g: int, J: list[int] | None = None, start: Basis | None = None):
    """(E, weights, motion) for integer M from the exact LP on ``A = M_J``, checked; or None.

    J must be r = rank M columns of M spanning its column space (found exactly
    if not given); ``start`` is a warm-start basis in the column numbering above.

    >>> simplex_split([[1, -1, 0], [-1, 0, 1], [0, 1, -1], [1, 1, 1]], 3)
    (frozenset({0, 1, 2}), (Fraction(1, 1), Fraction(1, 1), Fraction(1, 1), Fraction(0, 1)), (Fraction(1, 1), Fraction(1, 1), Fraction(1, 1)))
    """
    n = len(M)
    if J is None:
        _, J = linalg.pivot_basis(M, g)
    r = len(J)
    A = [[row[j] for j in J] for row in M]
    solved = solve_lp(A, n, r, start)
    if solved is None:
        return None
    _basis, x, y, _pivots = solved
    E = frozenset(i for i in range(n) if x[r + i] == 0)
    weights = linalg.primitive([fraction(-y[i]) if i in E else Fraction(0) for i in range(n)]) if E else None
    motion = None
    if len(E) < n:
        w = [Fraction(0)] * g
        for a, j in enumerate(J):
            w[j] = fraction(x[a]) if not isinstance(x[a], int) else Fraction(x[a])
        motion = linalg.primitive(w)
    # the exact check: lambda >= 0 with lambda^T M = 0 and support E; M_E w = 0, M_i w > 0 elsewhere
    if weights is not None:
        if any(weights[i] <= 0 for i in E) or any(sum(weights[i] * M[i][j] for i in range(n)) != 0 for j in range(g)):
            return None
    if motion is not None:
        for i in range(n):
            v = sum(a * b for a, b in zip(M[i], motion))
            if (v != 0) if i in E else (v <= 0):
                return None
    return E, weights, motion
