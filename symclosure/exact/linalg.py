"""Exact rational linear algebra on tuples of Fractions, computed with FLINT.

Only what the cone analysis needs: integer scaling of rows, rank, a kernel
basis and a maximal set of independent rows. Every function is exact; FLINT
(python-flint) makes it fast.
"""

from __future__ import annotations

from fractions import Fraction
from math import gcd, lcm

import flint

__all__ = [
    "independent_rows",
    "integer_rows",
    "kernel",
    "pivot_basis",
    "primitive",
    "rank",
    "solve",
]

Vector = tuple[Fraction, ...]


def integer_rows(rows) -> list[list[int]]:
    """Scale each row by the lcm of its denominators: same kernel, same row signs.

    >>> integer_rows([[Fraction(1, 2), Fraction(-1, 3)], [2, 0]])
    [[3, -2], [2, 0]]
    """
    out = []
    for row in rows:
        if all(type(x) is int for x in row):
            out.append(list(row))
            continue
        row = [Fraction(x) for x in row]
        m = lcm(*(x.denominator for x in row)) if row else 1
        out.append([x.numerator * (m // x.denominator) for x in row])
    return out


def primitive(v) -> Vector:
    """The positive multiple of ``v`` that is a primitive integer vector.

    A positive scaling keeps every certificate valid (cone membership and
    ``lambda^T M = 0`` are invariant), and makes reports readable.

    >>> primitive([Fraction(1, 2), Fraction(-3, 4), 0])
    (Fraction(2, 1), Fraction(-3, 1), Fraction(0, 1))
    """
    (ints,) = integer_rows([v])
    d = gcd(*ints)
    if d == 0:
        return tuple(Fraction(0) for _ in ints)
    return tuple(Fraction(x // d) for x in ints)


def _fmpq(x) -> flint.fmpq:
    return flint.fmpq(x) if type(x) is int else flint.fmpq(x.numerator, x.denominator)


def _fmpz(rows, ncols: int) -> flint.fmpz_mat:
    ints = integer_rows(rows)
    return flint.fmpz_mat(len(ints), ncols, [x for row in ints for x in row])


def rank(rows, ncols: int) -> int:
    """Rank of the matrix whose rows are ``rows`` (``ncols`` columns).

    >>> rank([[1, 2], [2, 4]], 2), rank([], 3)
    (1, 0)
    """
    if not rows:
        return 0
    return _fmpz(rows, ncols).rank()


def kernel(rows, ncols: int) -> list[Vector]:
    """A basis of ``{x : A x = 0}`` as primitive integer vectors.

    >>> kernel([[1, -1, 0], [-1, 0, 1]], 3)
    [(Fraction(1, 1), Fraction(1, 1), Fraction(1, 1))]
    >>> kernel([], 2)
    [(Fraction(1, 1), Fraction(0, 1)), (Fraction(0, 1), Fraction(1, 1))]
    """
    if not rows:
        return [tuple(Fraction(int(i == j)) for j in range(ncols)) for i in range(ncols)]
    basis, nullity = _fmpz(rows, ncols).nullspace()
    return [primitive([int(basis[i, j]) for i in range(ncols)]) for j in range(nullity)]


def _pivots(mat: flint.fmpz_mat) -> list[int]:
    rref, _den, r = mat.rref()
    pivots = []
    for i in range(r):
        j = pivots[-1] + 1 if pivots else 0
        while rref[i, j] == 0:
            j += 1
        pivots.append(j)
    return pivots


def pivot_basis(rows, ncols: int) -> tuple[list[int], list[int]]:
    """Rows B and columns J such that the ``|B| x |J|`` submatrix is square and
    nonsingular, with ``|B| = rank``: B spans the row space, J the column space.

    >>> pivot_basis([[1, 1, 0], [2, 2, 0], [0, 1, 1]], 3)
    ([0, 2], [0, 1])
    """
    if not rows:
        return [], []
    B = _pivots(_fmpz(rows, ncols).transpose())
    J = _pivots(_fmpz([rows[i] for i in B], ncols))
    return B, J


def solve(A, b) -> Vector:
    """The solution x of the square nonsingular system ``A x = b``, exactly.

    >>> solve([[2, 0], [0, 4]], [1, 1])
    (Fraction(1, 2), Fraction(1, 4))
    """
    k = len(A)
    Aq = flint.fmpq_mat(k, k, [_fmpq(x) for row in A for x in row])
    bq = flint.fmpq_mat(k, 1, [_fmpq(x) for x in b])
    x = Aq.solve(bq)
    return tuple(Fraction(int(x[i, 0].p), int(x[i, 0].q)) for i in range(k))


def independent_rows(rows, ncols: int) -> list[int]:
    """Indices of a maximal set of linearly independent rows (the first ones greedily).

    >>> independent_rows([[1, 0], [2, 0], [0, 1]], 2)
    [0, 2]
    """
    # Pivot columns of the reduced row echelon form of A^T are independent rows of A.
    return pivot_basis(rows, ncols)[0]
