"""The irrational checker's zero test of a determinant uses the whole separation bound (issue 11, mutation testing).

``_Oracle.minor_zero`` calls a minor singular when its Arb ball lies within 2**-bits of 0, where ``bits`` comes
from a Hadamard bound over *every* row and the denominators of *every* row (Liouville). A weaker bound (one row
only, or one row's denominators) would call a tiny but nonzero determinant zero. The determinants here are
p - q*sqrt(2) for a Pell pair p**2 - 2*q**2 = +-1: |det| = 1/(p + q*sqrt(2)), as small as an algebraic number
of degree 2 and this height can be, so only the full bound separates it from 0.
"""

import sympy

from symclosure.verify.irrational import _Oracle


def _pell(digits):
    p, q = 1, 1
    while p < 10**digits:
        p, q = p + 2 * q, p + q
    return p, q


def _minor_zero(A):
    return _Oracle([x for row in A for x in row]).minor_zero(A)


def test_a_pell_determinant_is_proved_nonzero():
    for digits in (5, 20, 40):
        p, q = _pell(digits)
        assert abs(p * p - 2 * q * q) == 1
        A = [[sympy.Integer(p), q * sympy.sqrt(2)], [sympy.Integer(1), sympy.Integer(1)]]
        assert _minor_zero(A) is False, digits


def test_a_pell_determinant_with_large_denominators_in_the_first_row_is_proved_nonzero():
    p, q = _pell(30)
    for K in (7, 10**20, 3**60):
        A = [[sympy.Rational(p, K), q * sympy.sqrt(2) / K], [sympy.Integer(1), sympy.Integer(1)]]
        assert _minor_zero(A) is False, K
        B = [[sympy.Integer(1), sympy.Integer(1)], [sympy.Rational(p, K), q * sympy.sqrt(2) / K]]
        assert _minor_zero(B) is False, K


def test_a_pell_determinant_in_a_larger_minor_is_proved_nonzero():
    p, q = _pell(25)
    s2 = sympy.sqrt(2)
    A = [[sympy.Integer(p), q * s2, sympy.Integer(0)],
         [sympy.Integer(1), sympy.Integer(1), sympy.Integer(0)],
         [sympy.Integer(3), s2, sympy.Integer(1)]]
    assert _minor_zero(A) is False


def test_exactly_singular_minors_are_proved_zero():
    p, q = _pell(30)
    s2 = sympy.sqrt(2)
    assert _minor_zero([[sympy.Integer(p), q * s2], [sympy.Integer(p), q * s2]]) is True
    # rows equal only through an identity: (1 + sqrt 2)**2 = 3 + 2 sqrt 2
    assert _minor_zero([[(1 + s2) ** 2, sympy.Integer(1)], [3 + 2 * s2, sympy.Integer(1)]]) is True
