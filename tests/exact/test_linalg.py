"""Exact rational linear algebra (symclosure.exact.linalg), checked against sympy's exact matrices."""

from fractions import Fraction

import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from symclosure.exact.linalg import independent_rows, integer_rows, kernel, pivot_basis, primitive, rank, solve

F = Fraction
entries = st.fractions(min_value=-4, max_value=4, max_denominator=5)


def matrices(max_rows=5, max_cols=5):
    return st.integers(1, max_rows).flatmap(
        lambda n: st.integers(1, max_cols).flatmap(
            lambda g: st.lists(st.lists(entries, min_size=g, max_size=g), min_size=n, max_size=n)))


def _sympy(rows):
    return sympy.Matrix([[sympy.Rational(x.numerator, x.denominator) for x in row] for row in rows])


@settings(max_examples=60, deadline=None)
@given(matrices())
def test_rank_and_kernel_agree_with_sympy(rows):
    g = len(rows[0])
    A = _sympy(rows)
    assert rank(rows, g) == A.rank()
    K = kernel(rows, g)
    assert len(K) == g - A.rank()
    for v in K:
        assert all(x.denominator == 1 for x in v)  # primitive integer vectors
        assert A * sympy.Matrix([sympy.Integer(int(x)) for x in v]) == sympy.zeros(len(rows), 1)
    if K:
        assert sympy.Matrix([[sympy.Integer(int(x)) for x in v] for v in K]).rank() == len(K)


@settings(max_examples=60, deadline=None)
@given(matrices())
def test_pivot_basis_is_a_nonsingular_square_submatrix(rows):
    g = len(rows[0])
    B, J = pivot_basis(rows, g)
    A = _sympy(rows)
    assert len(B) == len(J) == A.rank()
    if B:
        assert A.extract(B, J).det() != 0
    assert independent_rows(rows, g) == B


@settings(max_examples=60, deadline=None)
@given(st.integers(1, 4).flatmap(lambda k: st.tuples(
    st.lists(st.lists(entries, min_size=k, max_size=k), min_size=k, max_size=k),
    st.lists(entries, min_size=k, max_size=k))))
def test_solve_is_exact(system):
    A, b = system
    if _sympy(A).det() == 0:
        return
    x = solve(A, b)
    assert all(sum(a * xi for a, xi in zip(row, x)) == bi for row, bi in zip(A, b))


def test_integer_rows_and_primitive():
    assert integer_rows([[F(1, 2), F(-1, 3)], [2, 0]]) == [[3, -2], [2, 0]]
    assert primitive([F(1, 2), F(-3, 4), 0]) == (F(2), F(-3), F(0))
    assert primitive([0, 0]) == (F(0), F(0))
    assert primitive([F(-6), F(4)]) == (F(-3), F(2))  # a positive multiple: signs kept


def test_empty_matrices():
    assert rank([], 3) == 0
    assert kernel([], 2) == [(F(1), F(0)), (F(0), F(1))]
    assert pivot_basis([], 2) == ([], [])
