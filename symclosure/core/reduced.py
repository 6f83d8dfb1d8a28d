"""A float proposal on an exact reduced basis of col(M): near-degenerate and disguised systems (issue 15).

Both certificates live in R^n: the weights in ker M^T and the motion's image
M w in col(M). Neither depends on the coordinates of w, so HiGHS runs on a
well-scaled exact basis C of col(M) (``C = M_J M_RJ^{-1}``), where a change of
columns or a margin eps that scales one direction of w no longer shows; the
proposal is then rebuilt and checked exactly in M's integers. Floats propose
only: whatever this returns has been checked exactly, and None sends the
caller to the exact LP (:mod:`symclosure.core.cone`).
"""

from __future__ import annotations

import time
from fractions import Fraction

import flint
import numpy as np

from symclosure.core.propose import pivot_columns, propose_split
from symclosure.exact import linalg

__all__ = ["reduced_basis", "reduced_split"]


_MAXC = 1e3  # maxvol swaps only while C is badly scaled


def _fz(rows):
    return flint.fmpz_mat(len(rows), len(rows[0]), [int(x) for r in rows for x in r])


def _sub(Mz, rows, cols):
    return flint.fmpz_mat(len(rows), len(cols), [Mz[i, j] for i in rows for j in cols])


def _piv(A, r):
    """Columns of A (float) chosen by QR with column pivoting: r of them."""
    return pivot_columns(A, min(r, A.shape[1]))


def reduced_basis(M, Mz, g, sweeps=6):
    """Floats of ``C = M_J M_RJ^{-1}`` (exact, FLINT's p-adic solve), rows R and columns J.

    ``C`` is the identity on the rows R and spans the column space of M, so
    ``lambda^T C = 0`` iff ``lambda^T M = 0``; maxvol swaps of R keep
    ``|C| <= 1e3``, which removes a disguise of the columns and a margin that
    scales one direction of w.
    """
    n = len(M)
    A = np.array([[x / (max(abs(y) for y in row) or 1) for x in row] for row in M], dtype=float)
    r = Mz.rank()
    R = sorted(_piv(A.T, r))
    J = sorted(_piv(A[R], r))
    if _sub(Mz, R, J).rank() != r:
        R, J = linalg.pivot_basis(M, g)
    MJt = _sub(Mz, range(n), J).transpose()
    for s in range(sweeps + 1):
        X = _sub(Mz, R, J).transpose().solve(MJt)  # fmpq_mat r x n, X^T = C
        C = np.array([float(x) for x in X.entries()]).reshape(r, n).T
        i, k = np.unravel_index(np.argmax(np.abs(C)), C.shape)
        if abs(C[i, k]) <= _MAXC or s == sweeps:
            return C, R, J, r, s
        R[k] = int(i)  # |det M_RJ| grows by the factor |C_ik|
        R.sort()  # keeps C's columns in R order (recomputed)


def reduced_split(M, g: int, timings=None):
    """(E, weights, motion) from a HiGHS proposal on the reduced basis C, checked exactly; or None.

    M has integer rows. The weights are the floats' exact binary values on E - B
    (no rounding, so no small weight is flushed to 0), solved exactly on a block B
    that is well conditioned in C; the motion solves ``[M_B; M_B'] w = [0; (C u)_B']``.
    Everything is then checked on M with integers: ``lambda^T M = 0`` with
    support E, ``M_E w = 0`` and ``M_i w > 0`` off E. None means: ask the exact LP.
    """
    t0 = time.perf_counter()
    n = len(M)
    Mz = _fz(M)
    if Mz.rank() == 0:  # M = 0: nothing to propose
        return None
    C, R, J, r, sweeps = reduced_basis(M, Mz, g)
    cm = np.max(np.abs(C), axis=1)
    cm[cm == 0] = 1
    Cn = C / cm[:, None]
    t1 = time.perf_counter()
    p = propose_split(Cn)
    t2 = time.perf_counter()
    if p is None:
        return None
    E = sorted(p.equalities)
    rest = [i for i in range(n) if i not in p.equalities]
    weights = motion = None
    MzJ = _sub(Mz, range(n), J)  # rank r: same kernel of M^T as M
    B = []
    if E:
        rE = _sub(MzJ, E, range(r)).rank()
        B = sorted(E[k] for k in _piv(Cn[E].T, rE))
        if _sub(MzJ, B, range(r)).rank() != rE:
            Bk, _ = linalg.pivot_basis([[int(MzJ[i, j]) for j in range(r)] for i in E], r)
            B = [E[k] for k in Bk]
        JJ = sorted(_piv(Cn[B], rE))
        blk = _sub(MzJ, B, JJ)
        if blk.rank() != rE:
            _, JJ = linalg.pivot_basis([[int(MzJ[i, j]) for j in range(r)] for i in B], r)
            blk = _sub(MzJ, B, JJ)
        others = [i for i in E if i not in B]
        if not others:
            return None
        # exact binary values of the floats (no flush of small weights): lambda_i = y_i / cm_i
        yq = [flint.fmpq(*Fraction(float(p.weights[i])).as_integer_ratio()) / flint.fmpq(*Fraction(float(cm[i])).as_integer_ratio()) for i in others]
        if min(yq) <= 0:
            return None
        lo = flint.fmpq_mat(len(others), 1, yq)
        rhs = -(flint.fmpq_mat(_sub(MzJ, others, JJ)).transpose() * lo)
        lB = flint.fmpq_mat(blk).transpose().solve(rhs)
        if not all(lB[k, 0] > 0 for k in range(len(B))):
            return None
        lam = dict(zip(others, yq))
        lam.update({i: lB[k, 0] for k, i in enumerate(B)})
        weights = linalg.primitive([Fraction(int(lam[i].p), int(lam[i].q)) if i in lam else Fraction(0) for i in range(n)])
    if rest:
        u = np.array(p.motion)
        v = C @ u  # float image of the motion, in C's scale
        # rows B' of rest completing B to a nonsingular block of C (project out C_B's row space)
        k = r - len(B)
        Cr = C[rest]
        if B:
            Q, _ = np.linalg.qr(C[B].T)
            Cr = Cr - (Cr @ Q) @ Q.T
        Bp = sorted(rest[a] for a in _piv(Cr.T, k)) if k else []
        rows = B + Bp
        sq = _sub(MzJ, rows, range(r))
        if sq.rank() != r:
            return None
        vs = v / np.max(np.abs(v[rest]))
        rhs = flint.fmpq_mat(r, 1, [0] * len(B) + [flint.fmpq(*Fraction(float(vs[i])).as_integer_ratio()) for i in Bp])
        # C_i u = M_iJ w_J for u = M_RJ w_J: [M_B; M_B'] w_J = (C u) on those rows, 0 on B.
        wJ = flint.fmpq_mat(sq).solve(rhs)
        w = [Fraction(0)] * g
        for a, j in enumerate(J):
            w[j] = Fraction(int(wJ[a, 0].p), int(wJ[a, 0].q))
        motion = linalg.primitive(w)
    t3 = time.perf_counter()
    ok = True
    if weights is not None:
        lw = flint.fmpz_mat(1, n, [int(x) for x in weights]) * Mz
        ok &= all(int(x) == 0 for x in lw.entries()) and all((weights[i] > 0) == (i in p.equalities) for i in range(n))
    if motion is not None:
        Mw = [int(x) for x in (Mz * flint.fmpz_mat(g, 1, [int(x) for x in motion])).entries()]
        ok &= all(Mw[i] == 0 for i in E) and all(Mw[i] > 0 for i in rest)
    if timings is not None:
        timings.update(basis=t1 - t0, sweeps=sweeps, highs=t2 - t1, rebuild=t3 - t2, check=time.perf_counter() - t3)
    return (frozenset(E), weights, motion) if ok else None
