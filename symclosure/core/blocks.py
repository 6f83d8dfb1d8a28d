"""Exact blocks and solves on FLINT integer matrices, for the proposals' exact rebuild (issue 15).

A float proposal is rebuilt on square nonsingular blocks of M's integer rows
(:mod:`symclosure.core.rational`, :mod:`symclosure.core.reduced`,
:mod:`symclosure.core.simplex`). FLINT solves integer systems by p-adic lifting
far faster than it solves rational ones (0.05 s against 4 s for a 60 x 60
block with five right-hand sides whose denominators have 100 digits), so
:func:`solve_columns` clears each right-hand side's denominators first.
"""

from __future__ import annotations

from fractions import Fraction
from math import lcm

import flint

__all__ = ["fmpq", "fraction", "integer_matrix", "kernel", "rank", "solve_columns", "submatrix"]


def fmpq(x) -> flint.fmpq:
    """An exact FLINT rational from an int, a Fraction or an fmpq.

    >>> fmpq(Fraction(-3, 4))
    -3/4
    """
    if isinstance(x, flint.fmpq):
        return x
    return flint.fmpq(x) if type(x) is int else flint.fmpq(x.numerator, x.denominator)


def fraction(x) -> Fraction:
    """A Fraction from an FLINT fmpq or fmpz, exactly.

    >>> fraction(flint.fmpq(2, 6))
    Fraction(1, 3)
    """
    if isinstance(x, flint.fmpz):
        return Fraction(int(x))
    return Fraction(int(x.p), int(x.q))


def integer_matrix(rows, ncols: int | None = None) -> flint.fmpz_mat:
    """An fmpz_mat of integer rows (Python ints, or anything int() takes exactly).

    >>> integer_matrix([[1, 2], [3, 4]]).det()
    -2
    >>> integer_matrix([[Fraction(1, 2)]])
    Traceback (most recent call last):
    ...
    ValueError: integer_matrix needs integer entries, got Fraction(1, 2)
    """
    rows = list(rows)
    if not rows:
        return flint.fmpz_mat(0, ncols or 0)
    try:
        return flint.fmpz_mat(rows)
    except TypeError:  # not all Python ints (numpy ints, integral Fractions)
        return flint.fmpz_mat([[_integer(x) for x in r] for r in rows])


def _integer(x) -> int:
    k = int(x)
    if k != x:
        raise ValueError(f"integer_matrix needs integer entries, got {x!r}")
    return k


def submatrix(M, rows, cols) -> flint.fmpz_mat:
    """The submatrix on the given rows and columns (in that order) of integer rows (lists) or an fmpz_mat.

    Python lists of ints are indexed directly: faster than an fmpz_mat's entries.

    >>> submatrix([[1, 2], [3, 4]], [1], [1, 0]).tolist()
    [[4, 3]]
    >>> submatrix(integer_matrix([[1, 2], [3, 4]]), [0, 1], [1]).tolist()
    [[2], [4]]
    """
    rows, cols = list(rows), list(cols)
    if not rows or not cols:
        return flint.fmpz_mat(len(rows), len(cols))
    if isinstance(M, flint.fmpz_mat):
        return flint.fmpz_mat(len(rows), len(cols), [M[i, j] for i in rows for j in cols])
    return flint.fmpz_mat([[M[i][j] for j in cols] for i in rows])


def solve_columns(A: flint.fmpz_mat, rhs: flint.fmpq_mat) -> flint.fmpq_mat:
    """The exact X with ``A X = rhs`` for a square nonsingular integer A (ZeroDivisionError if singular).

    Each column of ``rhs`` is scaled by the lcm of its denominators, solved
    over the integers by FLINT, then scaled back.

    >>> solve_columns(integer_matrix([[2, 0], [0, 4]]), flint.fmpq_mat(2, 1, [flint.fmpq(1, 3), 1])).tolist()
    [[1/6], [1/4]]
    """
    k, c = rhs.nrows(), rhs.ncols()
    dens = [lcm(*(int(rhs[i, j].q) for i in range(k))) if k else 1 for j in range(c)]
    Z = flint.fmpz_mat(k, c, [int(rhs[i, j] * dens[j]) for i in range(k) for j in range(c)])
    X = A.solve(Z)  # fmpq_mat
    if all(d == 1 for d in dens):
        return X
    return flint.fmpq_mat(k, c, [X[i, j] / dens[j] for i in range(k) for j in range(c)])


def rank(rows, ncols: int) -> int:
    """The rank of integer rows (as :func:`symclosure.exact.linalg.rank`, without its scan for fractions).

    >>> rank([[1, 2], [2, 4]], 2), rank([], 3)
    (1, 0)
    """
    rows = list(rows)
    return integer_matrix(rows, ncols).rank() if rows else 0


def kernel(rows, ncols: int) -> list[tuple[Fraction, ...]]:
    """A basis of ``{x : A x = 0}`` for integer rows, as primitive integer vectors.

    The same basis as :func:`symclosure.exact.linalg.kernel` (FLINT's nullspace of
    the same matrix), without its scan for fractions.

    >>> kernel([[1, -1, 0], [-1, 0, 1]], 3)
    [(Fraction(1, 1), Fraction(1, 1), Fraction(1, 1))]
    """
    from symclosure.exact import linalg

    rows = list(rows)
    if not rows:
        return linalg.kernel([], ncols)
    basis, nullity = integer_matrix(rows, ncols).nullspace()
    return [linalg.primitive([int(basis[i, j]) for i in range(ncols)]) for j in range(nullity)]
