"""The rational path of first-order form-closure of ``M w >= 0`` (eq. 36-38).

The whole analysis rests on one split of the rows of M. Let E be the set of
rows that vanish on all of :math:`C = \\{\\dot w : M\\dot w \\ge 0\\}` (the
implicit equalities). Two exact objects prove what E is:

* weights :math:`\\lambda \\ge 0` with :math:`\\lambda^T M = 0` whose support is E
  (each such row is then zero on C), and
* a motion :math:`\\dot w` with :math:`M_E \\dot w = 0` and :math:`M_i \\dot w > 0`
  for every other row.

Then E = {} means not-form-closed (eq. 36); E = every row with rank M = g
means C = {0}, form-closed (eq. 37); anything else is undetermined (eq. 38),
and :math:`C = \\{\\dot w : M_E \\dot w = 0,\\ M_{\\bar E} \\dot w \\ge 0\\}`,
whose generators come from a double description of that reduced cone only.

A float LP (HiGHS) proposes E, the motion and the weights; exact code rebuilds
them on exact subspaces and checks them (on M, then on a reduced basis of
col(M)). If that fails, exact simplex pivots from HiGHS's basis
(:mod:`symclosure.core.simplex`) decide, and cdd.gmp's exact LPs last. Either way,
:mod:`symclosure.verify.rational` re-verifies the result before
it is returned.
"""

from __future__ import annotations

import contextlib
from fractions import Fraction
from math import gcd, lcm

import flint
import numpy as np

from symclosure.core import blocks
from symclosure.core.blocks import fmpq, fraction, integer_matrix, solve_columns, submatrix
from symclosure.exact import linalg
from symclosure.core.certificate import FreeCone, Verdict
from symclosure.core.propose import pivot_columns, pivot_rows, propose_split

__all__ = ["EXACT_LP", "PROPOSED", "REDUCED", "SIMPLEX", "basis_rows_of", "exact_split", "rational_pieces"]

Vector = tuple[Fraction, ...]
#: Method label: the HiGHS proposal, rebuilt and checked exactly.
PROPOSED = "float proposal (HiGHS), exact check"
#: Method label: the proposal on an exact well-scaled basis of col(M), checked exactly.
REDUCED = "float proposal on a reduced basis (HiGHS), exact check"
#: Method label: exact simplex pivots (FLINT) from HiGHS's basis decided.
SIMPLEX = "exact simplex from a float basis"
#: Method label: cdd.gmp's exact LP decided.
EXACT_LP = "exact LP (cdd.gmp)"


_BITS = (4, 10, 20, 40, None)  # short rationals first (readable certificates), then the floats' exact values


def _round(values: np.ndarray, bits: int | None = 40) -> list[Fraction] | None:
    """Short rationals near positive-scaled float values, or (``bits=None``) their exact binary values.

    A proposal only; it is checked later. The short rationals are relative to
    the largest value, so values below about ``2**-bits`` of it become 0; the
    exact values keep every nonzero float nonzero (weights spanning 1e15 do occur).

    >>> _round(np.array([1.0, 0.5, 1e-20]), 10)
    [Fraction(1, 1), Fraction(1, 2), Fraction(0, 1)]
    >>> _round(np.array([1.0, 0.5, 2.0**-70]), None)
    [Fraction(1, 1), Fraction(1, 2), Fraction(1, 1180591620717411303424)]
    """
    scale = np.max(np.abs(values)) if len(values) else 1.0
    if not np.all(np.isfinite(values)) or scale == 0:
        return None
    if bits is None:
        return [Fraction(float(x)) for x in values]  # exact: Fraction(float) has no rounding
    return [Fraction(float(x)).limit_denominator(1 << bits) for x in values / scale]


def _line(v: Vector) -> Vector:
    """A lineality direction, signed so that its first nonzero entry is positive."""
    first = next(x for x in v if x != 0)
    return v if first > 0 else tuple(-x for x in v)


def _dot(row, v) -> Fraction:
    return sum((a * b for a, b in zip(row, v)), Fraction(0))


def _pivot_block(M, A: np.ndarray, E: list[int], g: int) -> tuple[list[int], list[int]]:
    """Rows B of E and columns J with M_BJ square, nonsingular and |B| = rank M_E.

    Float QR with column pivoting proposes a well-conditioned block of the exact
    rank; FLINT confirms its rank, else the exact pivots of the echelon form are used.
    """
    if not E:
        return [], []
    rows = [M[i] for i in E]
    r = blocks.rank(rows, g)
    if r:
        B = sorted(E[k] for k in pivot_rows(A[E], r))
        J = sorted(pivot_columns(A[B], r))
        if blocks.rank([[M[i][j] for j in J] for i in B], r) == r:
            return B, J
    B, J = linalg.pivot_basis(rows, g)
    return [E[k] for k in B], J


def _common_integers(values: np.ndarray, scale) -> list[Fraction] | None:
    """Integers ``k_i`` proportional to ``values_i / scale_i`` to within ``2**-60`` of each nonzero one.

    The floats' exact values over integer scales would have the lcm of all the
    scales as their denominator (about 9,000 bits for 100 rows of 93-bit
    integers): the exact solve then lifts that many more bits, and the reported
    weights carry the factor. One power of two as the common scale gives
    integers of about 60 bits plus the spread of the values instead. A proposal
    only: it is checked later.

    >>> _common_integers(np.array([1.0, 0.5, 0.0]), [3, 1, 1])
    [Fraction(6148914691236517205, 1), Fraction(9223372036854775808, 1), Fraction(0, 1)]
    """
    if not np.all(np.isfinite(values)):
        return None
    exact = [Fraction(float(x)) for x in values]
    sizes = [int(s).bit_length() - (abs(v.numerator).bit_length() - v.denominator.bit_length())
             for v, s in zip(exact, scale) if v]
    if not sizes:
        return None
    shift = 62 + max(sizes)  # every nonzero |values_i / scale_i| * 2**shift >= 2**60
    return [Fraction(round(v * (1 << shift) / int(s))) for v, s in zip(exact, scale)]


def _candidates(values: np.ndarray, scale=None, bits_list=_BITS) -> list[list[Fraction]]:
    """The distinct roundings of ``values`` at each of ``bits_list`` (each divided by ``scale``), short first.

    ``bits = None`` with integer scales gives :func:`_common_integers`: the same
    proposal to 60 bits, without the lcm of the scales as a denominator.
    """
    out = []
    for bits in bits_list:
        if bits is None and scale is not None:
            vals = _common_integers(values, scale)
            if vals is not None and vals not in out:
                out.append(vals)
            continue
        vals = _round(values, bits)
        if vals is None:
            continue
        if scale is not None:
            vals = [x / s for x, s in zip(vals, scale)]
        if vals not in out:
            out.append(vals)
    return out


_LARGE = 60  # blocks beyond this size try only the floats' exact values after the shortest rounding


def _in_two_rounds(complete):
    """Try the shortest rounding alone (most proposals pass it: small systems stay fast), then the rest at once.

    Blocks larger than ``_LARGE`` try the floats' values alone (``bits=None``),
    in one round: each right-hand side costs a second or two at 200 x 300, the
    shortest rounding failed there on every system tried, and the floats'
    values give the smallest certificates at that size (the solved entries are
    as long as det M_BJ whatever the rest are).
    """

    def both(M, B, *args, **kw):
        if len(B) > _LARGE:
            return complete(M, B, *args, bits_list=_BITS[-1:], **kw)
        return complete(M, B, *args, bits_list=_BITS[:1], **kw) or complete(M, B, *args, bits_list=_BITS[1:], **kw)

    both.__doc__ = complete.__doc__
    return both


@_in_two_rounds
def _complete_weights(M, B, J, block, others, proposed: np.ndarray, m, bits_list=_BITS) -> dict | None:
    """Weights on E: proposed (rounded, > 0) on E - B, solved exactly on B; None unless all > 0.

    Short rationals are tried first, for readable certificates; then the floats'
    exact values, so that no small proposed weight is flushed to 0. One exact
    solve (FLINT) serves every rounding of a round: one right-hand side each.
    """
    # Weights proposed for the scaled rows M_i / m_i are y_i / m_i for M (exactly).
    cands = [c for c in _candidates(proposed[others], [m[i] for i in others], bits_list) if all(x > 0 for x in c)] if others else []
    if not B:
        return dict(zip(others, cands[0])) if cands else None
    if not cands:  # lambda_B^T M_B = 0 with M_BJ nonsingular forces lambda_B = 0
        return None
    L = flint.fmpq_mat(len(others), len(cands), [fmpq(c[k]) for k in range(len(others)) for c in cands])
    rhs = -(flint.fmpq_mat(submatrix(M, others, J).transpose()) * L)
    X = solve_columns(block.transpose(), rhs)
    for c, vals in enumerate(cands):
        if all(X[k, c] > 0 for k in range(len(B))):
            lam = dict(zip(others, vals))
            lam.update((i, fraction(X[k, c])) for k, i in enumerate(B))
            return lam
    return None


@_in_two_rounds
def _complete_motion(M, B, J, block, rest, proposed: np.ndarray, g: int, bits_list=_BITS) -> Vector | None:
    """A motion: proposed (rounded) off J, solved exactly on J so that M_E w = 0;
    None unless M_i w > 0 on every row off E. Short rationals are tried first, then the floats' exact values."""
    free = [j for j in range(g) if j not in J]
    cands = _candidates(proposed[free], None, bits_list) if free else [[]]
    if not cands:
        return None
    W = flint.fmpq_mat(g, len(cands))
    for c, vals in enumerate(cands):
        for j, x in zip(free, vals):
            W[j, c] = fmpq(x)
    if J:
        rhs = -(flint.fmpq_mat(submatrix(M, B, free)) * flint.fmpq_mat(len(free), len(cands), [W[j, c] for j in free for c in range(len(cands))])) if free else flint.fmpq_mat(len(B), len(cands))
        X = solve_columns(block, rhs)
        for a, j in enumerate(J):
            for c in range(len(cands)):
                W[j, c] = X[a, c]
    MW = flint.fmpq_mat(submatrix(M, rest, range(g))) * W
    for c in range(len(cands)):
        if all(MW[k, c] > 0 for k in range(len(rest))):
            return linalg.primitive([fraction(W[j, c]) for j in range(g)])
    return None


_SEEN = 1e-8  # singular values below this fraction of the largest are invisible to a float LP's tolerances


def _floats_see_rank(A: np.ndarray, rank: int) -> bool:
    """True unless M has more directions (its exact rank) than A's floats show clearly.

    Near-degenerate M (margins eps <= 1e-9) has singular values near eps: the
    float LP then works in a nearly singular space and its proposal fails the
    exact check after a costly solve (14 s at 200 x 300). A proposal decision
    only: it never decides a verdict.

    >>> _floats_see_rank(np.array([[1.0, 0], [0, 1e-12]]), 2), _floats_see_rank(np.array([[1.0, 0], [0, 0]]), 1)
    (False, True)
    """
    if rank == 0:
        return True
    s = np.linalg.svd(A, compute_uv=False)
    return int(np.sum(s >= _SEEN * s[0])) >= rank


def _exact_from_proposal(M, g: int):
    """Rebuild and check (E, weights, motion) from the float proposal, or None.

    With B, J a nonsingular pivot block of M_E (rows B span the rows of M_E):
    weights: choose lambda_i > 0 on E - B from the proposal and solve
    M_BJ^T lambda_B = -sum over E - B of lambda_i m_iJ; motion: choose w off J and
    solve M_BJ w_J = -M_B,notJ w_notJ, so that M_E w = 0. Both are then
    checked: lambda_B > 0, and M_i w > 0 on every row off E.
    """
    # M has integer rows. Positive row and column scalings change nothing: the
    # floats for HiGHS are rows over their largest entry (exactly rounded, huge
    # entries included), columns equilibrated too.
    m = np.array([max(abs(x) for x in row) or 1 for row in M], dtype=object)
    A = np.array([[x / mi for x in row] for row, mi in zip(M, m)], dtype=float)
    c = np.max(np.abs(A), axis=0)
    c[c == 0] = 1
    A /= c[None, :]
    Mz = integer_matrix(M, g)
    if not _floats_see_rank(A, Mz.rank()):
        return None  # near-degenerate: the reduced basis proposes instead (issue 15)
    p = propose_split(A)
    if p is None:
        return None
    n = len(M)
    E = sorted(p.equalities)
    rest = [i for i in range(n) if i not in p.equalities]
    B, J = _pivot_block(M, A, E, g)
    block = submatrix(M, B, J)

    weights = None
    if E:
        others = [i for i in E if i not in B]
        lam = _complete_weights(M, B, J, block, others, p.weights, m)
        if lam is None:
            return None
        weights = linalg.primitive([lam.get(i, Fraction(0)) for i in range(n)])

    motion = None
    if rest:
        motion = _complete_motion(M, B, J, block, rest, p.motion / c, g)
        if motion is None:
            return None
    return frozenset(E), weights, motion


_PRIME = (1 << 61) - 1  # a Mersenne prime: ranks mod p (nmod_mat) are FLINT's fastest


def basis_rows_of(M, g: int) -> tuple[int, ...]:
    """g rows of M (rank g, integer rows) whose g x g submatrix is nonsingular: the first ones greedily, mod p.

    The greedy choice is made modulo a 61-bit prime (FLINT's nmod_mat, about
    100x faster than the exact echelon form at 60 x 100): a submatrix that is
    nonsingular mod p has a nonzero determinant, so the choice is proved. In
    the rare case that p divides every such minor, the exact echelon form decides.

    >>> basis_rows_of([[1, 0], [2, 0], [0, 1]], 2)
    (0, 2)
    """
    if len(M) >= g:
        T = flint.nmod_mat(integer_matrix(M, g).transpose(), _PRIME)
        R, r = T.rref()
        if r == g:  # the pivot of each row of the echelon form: its first nonzero entry
            return tuple(next(j for j in range(len(M)) if R[i, j] != 0) for i in range(g))
    return tuple(linalg.independent_rows(M, g))


def exact_split(M, g: int):
    """(E, weights, motion) from cdd.gmp's exact LP alone (M rational)."""
    from symclosure.core import cone  # cdd.gmp: loaded only when needed (start-up, issue 10)

    return cone.split(M, g)


_BLAS_ONE_THREAD = 2000  # from this many entries of M on, BLAS runs on one thread (threadpoolctl)


def _one_blas_thread(entries: int):
    """A context in which OpenBLAS uses one thread, for M with at least ``_BLAS_ONE_THREAD`` entries.

    The float work here is on matrices of at most a few hundred rows, where BLAS
    threads gain nothing and, on a loaded 2-core machine, spin: a 300 x 200 SVD
    took 0.03 s on two threads and 0.008 s on one (best of five), and up to
    0.9 s once in a loaded run. Small M skips threadpoolctl's import (40 ms);
    without threadpoolctl installed nothing changes.
    """
    if entries < _BLAS_ONE_THREAD:
        return contextlib.nullcontext()
    try:
        from threadpoolctl import threadpool_limits
    except ImportError:  # pragma: no cover - threadpoolctl is a dependency; without it BLAS keeps its threads
        return contextlib.nullcontext()
    return threadpool_limits(limits=1, user_api="blas")


def _proposed_split(matrix, g: int):
    """(split or None, method label): floats propose, exact code checks (the plain proposal, the reduced basis, the exact simplex)."""
    from symclosure.core.reduced import reduced_split

    split, used = _exact_from_proposal(matrix, g), PROPOSED
    found: dict = {}
    if split is None:
        split, used = reduced_split(matrix, g, found=found), REDUCED
    if split is None:  # exact simplex pivots from HiGHS's basis
        from symclosure.core.simplex import simplex_split

        split, used = simplex_split(matrix, g, found.get("J"), found.get("basis")), SIMPLEX
    return split, (used if split is not None else EXACT_LP)


def _size(x: Fraction) -> int:
    return x.numerator.bit_length() + (x.denominator.bit_length() if x.denominator != 1 else 0)


def _short_weights(weights, d) -> Vector:
    """Weights for M's rows from weights for the integer rows ``d_i M_i``: the shorter of two positive multiples.

    Any positive multiple of the weights is a certificate as good (DESIGN.md: ``lambda >= 0``,
    ``lambda^T M = 0`` and the support E are invariant under positive scaling, and the verifier
    checks no more). ``lambda_i = d_i lambda'_i`` (lambda' primitive integers) is written with
    fractions; the primitive integer multiple of it carries the lcm of the denominators of the
    d_i, the contents of M's rows: about 6,000 bits on every weight for 300 rows scaled by
    6-digit rationals. The integers are kept unless the fractions are a quarter shorter, so small
    examples keep the integer weights a reader of the paper expects (Fig. 3d: (5, 5, 8), not (1, 1, 8/5)).

    >>> _short_weights((Fraction(1), Fraction(1)), (Fraction(1, 3), Fraction(1, 5)))
    (Fraction(5, 1), Fraction(3, 1))
    >>> _short_weights((Fraction(5), Fraction(5), Fraction(8)), (Fraction(1, 5), Fraction(1, 5), Fraction(1, 5)))
    (Fraction(5, 1), Fraction(5, 1), Fraction(8, 1))
    >>> _short_weights((Fraction(2), Fraction(3), Fraction(5)), (Fraction(1, 2**40), Fraction(1, 3**30), Fraction(1, 5**20)))
    (Fraction(1, 549755813888), Fraction(1, 68630377364883), Fraction(1, 19073486328125))
    """
    lam = [w * di for w, di in zip(linalg.primitive(weights), d)]
    ints = linalg.primitive(lam)
    return ints if 3 * sum(map(_size, ints)) <= 4 * sum(map(_size, lam)) else tuple(lam)


def rational_pieces(matrix, g: int, method: str = "auto"):
    """The rational path: (verdict, E, weights, motion, basis_rows, free_cone, method used)."""
    # Work on primitive integer rows M'_i = d_i M_i (d_i > 0: the lcm of row i's denominators over the
    # gcd of the numerators it gives): the same cone, the same equalities; weights convert back as
    # lambda_i = d_i lambda'_i. The gcds shrink every exact solve: a row scaled by p/q keeps p in
    # each entry otherwise (20 bits of 93 per entry at 12 digits, so det M_BJ and the weights lose a fifth).
    d, rows = [], []
    for row in matrix:
        den = lcm(*(x.denominator for x in row))
        ints = [x.numerator * (den // x.denominator) for x in row]
        c = gcd(*ints) or 1
        rows.append([x // c for x in ints] if c != 1 else ints)
        d.append(Fraction(den, c))
    matrix = rows
    split, used = None, EXACT_LP
    if method == "auto":
        with _one_blas_thread(len(matrix) * g):
            split, used = _proposed_split(matrix, g)
    if split is None:  # the last resort: cdd.gmp's exact LP (its answer checked exactly too)
        split = exact_split(matrix, g)
    E, weights, motion = split
    if weights is not None:
        weights = _short_weights(weights, d)
    n = len(matrix)
    free_cone = None
    basis_rows = None
    if not E:
        verdict = Verdict.NOT_FORM_CLOSED
    else:
        lineality = [_line(v) for v in blocks.kernel(matrix, g)]
        if len(E) == n and not lineality:
            verdict = Verdict.FORM_CLOSED
            basis_rows = basis_rows_of(matrix, g)
        else:
            verdict = Verdict.UNDETERMINED
            if motion is None:  # every row an equality: any kernel vector moves freely
                motion = lineality[0]
            free_cone = _free_cone(matrix, g, E, lineality)
    return verdict, E, weights, motion, basis_rows, free_cone, used


def _rays_on_a_line(a: list[Fraction]) -> list[Vector]:
    """The rays of ``{c in R : a_i c >= 0 for all i}`` modulo its lineality, as cdd gives them.

    >>> _rays_on_a_line([Fraction(2), Fraction(0)]), _rays_on_a_line([Fraction(-1)]), _rays_on_a_line([Fraction(0)])
    ([(Fraction(1, 1),)], [(Fraction(-1, 1),)], [])
    >>> _rays_on_a_line([Fraction(1), Fraction(-1)])
    []
    """
    up, down = all(x >= 0 for x in a), all(x <= 0 for x in a)
    if up and down:  # every a_i = 0: a line (lineality), no ray
        return []
    if up:
        return [(Fraction(1),)]
    if down:
        return [(Fraction(-1),)]
    return []  # {0}


def _free_cone(M, g: int, E, lineality: list[Vector]) -> FreeCone:
    """C = {w : M_E w = 0, M_rest w >= 0} through the reduced cone on ker M_E."""
    rest = [i for i in range(len(M)) if i not in E]
    Z = blocks.kernel([M[i] for i in sorted(E)], g)
    if not rest:
        return FreeCone(lineality=tuple(lineality), rays=())
    reduced = [[_dot(M[i], z) for z in Z] for i in rest]
    if len(Z) == 1:  # a half-line, a line or {0}: no double description (and no child process) needed
        rays = _rays_on_a_line([a for (a,) in reduced])
    else:
        from symclosure.core import cone  # cdd.gmp: loaded only when needed (start-up, issue 10)

        _lin, rays = cone.cone_generators(reduced, len(Z))
    back = [linalg.primitive([sum((c * z[j] for c, z in zip(ray, Z)), Fraction(0)) for j in range(g)]) for ray in rays]
    return FreeCone(lineality=tuple(lineality), rays=tuple(back))
