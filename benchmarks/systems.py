"""Disguised systems whose first-order verdict is known by construction (issues 15 and 18).

One generator for the benchmarks (``bench_peers.py``) and the tests
(``tests/core/test_cone.py``, ``test_reduced.py``, ``test_simplex.py``): import it as
``systems`` from ``benchmarks/`` or as ``benchmarks.systems`` from the repository root.
Nothing here decides a verdict; the construction proves it, and the tests check
the rank it relies on exactly.
"""

from __future__ import annotations

import random
from fractions import Fraction as F

import flint

from symclosure import Verdict
from symclosure.exact.linalg import kernel, rank

__all__ = ["dense_disguise", "disguise", "near_degenerate", "random_system"]


def disguise(rows, rng: random.Random):
    """A unimodular change of columns, then positively scaled and shuffled rows: the same verdict.

    >>> [[int(x) for x in r] for r in disguise([[1, 0], [0, 1]], random.Random(0))]
    [[5, 25], [3, 12]]
    """
    g = len(rows[0])
    T = [[int(i == j) for j in range(g)] for i in range(g)]  # elementary column operations
    for _ in range(4 * g):
        a, b = rng.sample(range(g), 2)
        k = rng.choice((-2, -1, 1, 2))
        for row in T:
            row[b] += k * row[a]
    scale = [rng.randint(1, 5) for _ in rows]
    # FLINT's exact products: the Fraction loops took minutes at 200 x 300
    Q = flint.fmpq_mat(len(rows), g, [_q(x) for r in rows for x in r]) * flint.fmpq_mat(flint.fmpz_mat(T))
    out = [[_fraction(Q[i, j]) * si for j in range(g)] for i, si in zip(range(len(rows)), scale)]
    rng.shuffle(out)
    return out


def _q(x) -> flint.fmpq:
    if isinstance(x, flint.fmpq):
        return x
    x = F(x)
    return flint.fmpq(x.numerator, x.denominator)


def _fraction(x: flint.fmpq) -> F:
    return F(int(x.p), int(x.q))


def near_degenerate(g: int, n: int, eps: F, seed: int | random.Random, strict: bool = False) -> list[list[F]]:
    """Form-closed (``strict`` False) or not form-closed (``strict`` True) with margin ``eps``, disguised.

    Rows ``h_i + eps s_i w*``: the h_i positively span the hyperplane w*^perp
    (``lambda^T h = 0``, lambda > 0) and ``lambda^T s = 0``, so ``lambda^T M = 0``
    with lambda > 0 and rank M = g (checked): every row is an implicit equality
    (eq. 37). With ``strict``, ``s_i = 1`` instead: ``M w* = eps |w*|^2 > 0``, not
    form-closed (eq. 36). A float LP cannot see eps below about 1e-11.

    >>> M = near_degenerate(3, 5, F(1, 10**15), seed=1)
    >>> len(M), len(M[0]), rank(M, 3)
    (5, 3, 3)
    """
    rng = seed if isinstance(seed, random.Random) else random.Random(seed)
    wstar = [rng.randint(1, 5) * rng.choice((-1, 1)) for _ in range(g)]
    Z = kernel([wstar], g)
    lam = [rng.randint(1, 9) for _ in range(n)]
    C = [[F(rng.randint(-9, 9)) for _ in range(g - 1)] for _ in range(n - 1)]
    C.append([-sum(l * c[k] for l, c in zip(lam, C)) / lam[-1] for k in range(g - 1)])
    s = [F(rng.randint(-9, 9)) for _ in range(n - 1)]
    s.append(-sum(l * x for l, x in zip(lam, s)) / lam[-1])
    if strict:
        s = [F(1)] * n
    CZ = flint.fmpq_mat(n, g - 1, [_q(x) for c in C for x in c]) * flint.fmpq_mat(g - 1, g, [_q(x) for z in Z for x in z])
    S = flint.fmpq_mat(n, 1, [_q(eps * si) for si in s]) * flint.fmpq_mat(1, g, wstar)
    rows = (CZ + S).tolist()
    rows = disguise(rows, rng)
    if rank(rows, g) != g:  # a random C of full rank almost surely; the verdict relies on it
        raise ValueError(f"near_degenerate({g}, {n}): rank {rank(rows, g)} < {g}, try another seed")
    return rows


def _entry(rng: random.Random, big: bool) -> F:
    """Small: p/q with q < 10. Large: a 12-digit decimal such as 3.141592653589 (denominator 1e12)."""
    q = 10**12 if big else rng.randint(1, 9)
    return F(rng.randint(-9 * q, 9 * q), q)


def dense_disguise(M, rng: random.Random, big: bool = False):
    """Positive row scaling, row permutation, and a dense invertible integer change of coordinates.

    The same systems as ``bench_certify._disguise`` (same random draws), with FLINT's products.
    """
    g = len(M[0])
    while True:  # a random dense integer T is invertible (checked exactly) and well conditioned
        T = [[F(rng.randint(-3, 3)) for _ in range(g)] for _ in range(g)]
        if rank(T, g) == g:
            break
    Q = flint.fmpq_mat(len(M), g, [_q(x) for r in M for x in r]) * flint.fmpq_mat(g, g, [int(x) for r in T for x in r])
    out = []
    for i in range(len(M)):
        s = F(rng.randint(1, 10**6), rng.randint(1, 10**6)) if big else F(rng.randint(1, 5))
        out.append([s * _fraction(Q[i, j]) for j in range(g)])
    rng.shuffle(out)
    return out


def random_system(g: int, n: int, kind: Verdict, rng: random.Random, big: bool = False):
    """A random disguised g x n system of the given verdict (as ``bench_certify.random_system``, faster).

    Not form-closed: every row positive on a hidden motion. Form-closed: the
    last row is minus a positive combination of the others (rank g almost surely;
    the benchmark's verifier run checks the verdict's certificate). Undetermined:
    form-closed in g - 1 coordinates, plus a row free in the last one.

    >>> rng = random.Random(3)
    >>> len(random_system(4, 6, Verdict.UNDETERMINED, rng)), rank(random_system(4, 6, Verdict.FORM_CLOSED, rng), 4)
    (6, 4)
    """
    if kind is Verdict.NOT_FORM_CLOSED:  # every row positive on a hidden motion w0
        w0 = [_entry(rng, big) for _ in range(g)]
        rows = []
        while len(rows) < n:
            r = [_entry(rng, big) for _ in range(g)]
            s = sum((a * b for a, b in zip(r, w0)), F(0))
            if s != 0:
                rows.append(r if s > 0 else [-x for x in r])
    elif kind is Verdict.FORM_CLOSED:  # the last row is minus a positive combination of the others
        rows = [[_entry(rng, big) for _ in range(g)] for _ in range(n - 1)]
        lam = [F(rng.randint(1, 9)) for _ in rows]
        rows.append([-sum((l * r[j] for l, r in zip(lam, rows)), F(0)) for j in range(g)])
    else:  # form-closed in g-1 coordinates, and one more row free in the last: a free ray
        rows = [r + [F(0)] for r in random_system(g - 1, n - 1, Verdict.FORM_CLOSED, rng, big)]
        rows.append([F(0)] * (g - 1) + [F(1)])
    return dense_disguise(rows, rng, big)
