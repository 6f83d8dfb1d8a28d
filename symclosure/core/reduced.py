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

from symclosure.core.blocks import integer_matrix, solve_columns, submatrix
from symclosure.core.propose import pivot_columns, pivot_rows, propose_split
from symclosure.exact import linalg

__all__ = ["reduced_basis", "reduced_split"]


_MAXC = 1e3  # maxvol swaps only while C is badly scaled
_UPDATE = 1e5  # a swap with a pivot above this recomputes C; below it, a rank-one float update
_PREC, _MAXPREC = 128, 1024  # bits of the ball-arithmetic solve for C's floats; exact beyond


def _piv(A, r):
    """Columns of A (float) chosen by QR with column pivoting: r of them."""
    return pivot_columns(A, min(r, A.shape[1]))


def scaled_floats(M) -> np.ndarray:
    """Floats of M's rows over their largest entries (each correctly rounded; huge integers too).

    >>> scaled_floats([[2, -1], [0, 0]]).tolist()
    [[1.0, -0.5], [0.0, 0.0]]
    """
    out = []
    for row in M:
        m = max(abs(y) for y in row) or 1
        out.append([x / m for x in row])
    return np.array(out, dtype=float)


def _c_floats(M, R, J, prec: int = 0) -> np.ndarray | None:
    """Floats of ``C = M_J M_RJ^{-1}`` (n x r), close to the exact values; None if M_RJ is singular.

    Floats only propose, so C need not be exact. ``C_R = I`` exactly; the other
    rows come from FLINT's ball-arithmetic LU (Arb, ``algorithm="approx"``) at
    ``prec`` bits (128 by default), with a few rows of R solved too as a test of accuracy: when they
    miss ``e_k`` by more than 1e-12, the precision grows by what was missed (to
    1024 bits; an exact solve beyond). An exact C (rationals of thousands of
    digits: 11 s at 200 x 300) was the cost of this step before.
    """
    n, r = len(M), len(R)
    inR = set(R)
    probe = sorted(set(np.linspace(0, r - 1, min(r, 6)).astype(int).tolist()))  # positions k in R
    rows = [i for i in range(n) if i not in inR] + [R[k] for k in probe]
    A = submatrix(M, R, J).transpose()
    B = submatrix(M, rows, J).transpose()
    C = np.zeros((n, r))
    C[R, range(r)] = 1.0
    old, prec = flint.ctx.prec, prec or _PREC
    try:
        while prec <= _MAXPREC:
            flint.ctx.prec = prec
            try:
                X = flint.arb_mat(A).solve(flint.arb_mat(B), algorithm="approx")
            except ZeroDivisionError:  # singular to this precision
                prec *= 2
                continue
            Xf = np.array([float(x.mid()) for x in X.entries()]).reshape(r, len(rows)).T
            test = Xf[len(rows) - len(probe) :]
            want = np.zeros_like(test)
            want[range(len(probe)), probe] = 1.0
            miss = np.max(np.abs(test - want)) if np.all(np.isfinite(Xf)) else np.inf
            if miss <= 1e-12:
                C[rows[: len(rows) - len(probe)]] = Xf[: len(rows) - len(probe)]
                return C
            # about log2(miss / 1e-14) bits were missing: add them, and a margin
            prec += max(64, int(np.log2(miss / 1e-14)) + 32) if np.isfinite(miss) else prec
            prec = (prec + 63) // 64 * 64
    finally:
        flint.ctx.prec = old
    if A.rank() != r:
        return None
    X = A.solve(submatrix(M, range(n), J).transpose())  # fmpq_mat r x n, exact
    return np.array([float(x) for x in X.entries()]).reshape(r, n).T


def _rough_c(M, R, J) -> np.ndarray | None:
    """Floats of ``C = M_J M_RJ^{-1}`` by one float LU: only to choose the first block swap.

    When ``M_RJ`` is nearly singular (near-degenerate M) these floats keep few
    digits, but enough to tell C's huge columns and the rows of largest volume
    in them; the swap is then proved nonsingular exactly and C recomputed
    accurately (:func:`_c_floats`, a second each at 200 x 300). None if the
    float LU fails (or an entry exceeds the float range).

    >>> _rough_c([[2, 0], [0, 4], [2, 4]], [0, 1], [0, 1]).tolist()
    [[1.0, 0.0], [0.0, 1.0], [1.0, 1.0]]
    """
    try:
        B = np.array([[float(row[j]) for j in J] for row in M])
        C = np.linalg.solve(B[R].T, B.T).T
    except (OverflowError, np.linalg.LinAlgError):  # entries beyond 1e308, or singular in floats
        return None
    return C if np.all(np.isfinite(C)) else None


def reduced_basis(M, Mz, g, sweeps=6):
    """Floats of ``C = M_J M_RJ^{-1}``, rows R and columns J (M_RJ nonsingular, proved by FLINT).

    ``C`` is the identity on the rows R and spans the column space of M, so
    ``lambda^T C = 0`` iff ``lambda^T M = 0``; maxvol swaps of R keep
    ``|C| <= 1e3``, which removes a disguise of the columns and a margin that
    scales one direction of w. A swap of row ``R_k`` for row i is the rank-one
    update ``C -= C[:, k] (C[i] - e_k) / C_ik`` (Sherman-Morrison), in floats when
    ``|C_ik| <= 1e5``; columns K with larger entries swap a block of rows at once
    (those of largest volume in ``C[:, K]``) and C is recomputed.
    """
    n = len(M)
    A = scaled_floats(M)
    r = Mz.rank()
    R = sorted(_piv(A.T, r))
    J = sorted(_piv(A[R], r))
    if submatrix(M, R, J).rank() != r:
        R, J = linalg.pivot_basis(M, g)
    # a block whose floats look singular needed 192 bits on every near-degenerate system tried
    first = 192 if np.linalg.cond(A[R][:, J]) > 1e13 else _PREC
    C = _rough_c(M, R, J)
    rough = C is not None and np.max(np.abs(C)) > _UPDATE  # a block swap ahead: rough floats choose it
    if not rough:
        C = _c_floats(M, R, J, first)
    if C is None:  # pragma: no cover - M_RJ is nonsingular (proved above)
        R, J = linalg.pivot_basis(M, g)
        C = _c_floats(M, R, J)
    R0, C0 = list(R), None  # C0: the accurate C on R0, computed only if a swap is undone
    s = 0
    for s in range(sweeps + 1):
        i, k = np.unravel_index(np.argmax(np.abs(C)), C.shape)
        if abs(C[i, k]) <= _MAXC or s == sweeps:
            break
        K = np.flatnonzero(np.max(np.abs(C), axis=0) > _UPDATE)
        if len(K):  # a float update would cancel entries this large: swap a block, then recompute
            # rows I of largest volume in C's bad columns K: det M_RJ grows by |det C_IK|
            I = [int(x) for x in pivot_rows(C[:, K], len(K))]
            keep = {R[j] for j in range(r)} - {R[j] for j in K}
            before = list(R)
            if keep.isdisjoint(I):
                for j, x in zip(K, I):
                    R[j] = x
            else:  # pragma: no cover - rows of R outside K are zero in C's columns K
                R[k] = int(i)
            if rough and submatrix(M, R, J).rank() != r:  # the rough floats chose badly: start again, accurately
                R, C, rough = before, _c_floats(M, before, J, first), False
                continue
            rough = False
            C = _c_floats(M, R, J)
            if C is None:  # pragma: no cover - the swap multiplied a nonzero det by |C_ik|
                R = list(R0)
                C = C0 = _c_floats(M, R, J, first)
                break
            continue
        R[k] = int(i)  # |det M_RJ| grows by the factor |C_ik|
        v = C[i].copy()
        v[k] -= 1.0
        C = C - np.outer(C[:, k], v) / C[i, k]  # absolute error about 1e-16 |C_ik|
        C[i] = 0.0
        C[i, k] = 1.0
    if s and submatrix(M, R, J).rank() != r:  # pragma: no cover - each swap multiplies det by |C_ik| >= 1e3
        R, C = list(R0), (C0 if C0 is not None else _c_floats(M, R0, J, first))
    order = np.argsort(R)  # C's columns in R order
    return C[:, order], sorted(R), J, r, s


def _warm_start(p, n: int, r: int):
    """HiGHS's basis on C as a basis of the exact LP on M_J, when every u is basic (w_J = M_RJ^{-1} u then is)."""
    if p.basis is None:
        return None
    cols, rows, upper = p.basis
    if not all(j in cols for j in range(r)):
        return None
    from symclosure.core.simplex import Basis

    basic = list(range(r)) + [r + i for i in range(n) if r + i in cols] + [r + n + i for i in sorted(rows)]
    return Basis(basic, {r + i for i in range(n) if r + i in upper})


def reduced_split(M, g: int, timings=None, found=None):
    """(E, weights, motion) from a HiGHS proposal on the reduced basis C, checked exactly; or None.

    M has integer rows. The weights are the floats' exact binary values on E - B
    (no rounding, so no small weight is flushed to 0), solved exactly on a block B
    that is well conditioned in C; the motion solves ``[M_B; M_B'] w = [0; (C u)_B']``.
    Everything is then checked on M with integers: ``lambda^T M = 0`` with
    support E, ``M_E w = 0`` and ``M_i w > 0`` off E. None means: ask the exact LP.

    ``found``, a dict, receives the columns J and HiGHS's basis in the exact
    simplex's numbering (:class:`symclosure.core.simplex.Basis`), its warm start.
    """
    t0 = time.perf_counter()
    n = len(M)
    Mz = integer_matrix(M)
    if Mz.rank() == 0:  # M = 0: nothing to propose
        return None
    C, R, J, r, sweeps = reduced_basis(M, Mz, g)
    cm = np.max(np.abs(C), axis=1)
    cm[cm == 0] = 1
    Cn = C / cm[:, None]
    t1 = time.perf_counter()
    p = propose_split(Cn)
    t2 = time.perf_counter()
    if found is not None:
        found["J"] = J
        found["basis"] = _warm_start(p, n, r) if p is not None else None
    if p is None:
        return None
    E = sorted(p.equalities)
    rest = [i for i in range(n) if i not in p.equalities]
    weights = motion = None
    MJ = [[row[j] for j in J] for row in M]  # rank r: same kernel of M^T as M
    B = []
    if E:
        rE = submatrix(MJ, E, range(r)).rank()
        B = sorted(E[k] for k in _piv(Cn[E].T, rE))
        if submatrix(MJ, B, range(r)).rank() != rE:
            Bk, _ = linalg.pivot_basis([MJ[i] for i in E], r)
            B = [E[k] for k in Bk]
        JJ = sorted(_piv(Cn[B], rE))
        blk = submatrix(MJ, B, JJ)
        if blk.rank() != rE:
            _, JJ = linalg.pivot_basis([MJ[i] for i in B], r)
            blk = submatrix(MJ, B, JJ)
        others = [i for i in E if i not in B]
        if not others:
            return None
        # exact binary values of the floats (no flush of small weights): lambda_i = y_i / cm_i
        yq = [flint.fmpq(*Fraction(float(p.weights[i])).as_integer_ratio()) / flint.fmpq(*Fraction(float(cm[i])).as_integer_ratio()) for i in others]
        if min(yq) <= 0:
            return None
        lo = flint.fmpq_mat(len(others), 1, yq)
        rhs = -(flint.fmpq_mat(submatrix(MJ, others, JJ)).transpose() * lo)
        lB = solve_columns(blk.transpose(), rhs)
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
        sq = submatrix(MJ, rows, range(r))
        if sq.rank() != r:
            return None
        vs = v / np.max(np.abs(v[rest]))
        rhs = flint.fmpq_mat(r, 1, [0] * len(B) + [flint.fmpq(*Fraction(float(vs[i])).as_integer_ratio()) for i in Bp])
        # C_i u = M_iJ w_J for u = M_RJ w_J: [M_B; M_B'] w_J = (C u) on those rows, 0 on B.
        wJ = solve_columns(sq, rhs)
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
