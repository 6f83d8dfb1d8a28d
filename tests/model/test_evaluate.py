"""symclosure.model.evaluate: the compiled rational evaluator (FLINT fmpq) agrees with sympy, exactly."""

from fractions import Fraction

import pytest
import sympy

from symclosure.errors import InputError
from symclosure.model.evaluate import CompiledMatrix
from symclosure.model.quantities import angle

a, b, x, y = sympy.symbols("a b x y", real=True)
M = sympy.Matrix([
    [sympy.cos(a + b) * x - y / 3, sympy.sin(a) ** 2 / (1 + x**2), (x - y) ** 3],
    [sympy.sqrt(x**2 + y**2), sympy.cos(2 * b) / (x - 2), -sympy.Rational(7, 5)],
])


@pytest.fixture(scope="module")
def ev():
    return CompiledMatrix(M, angles=[a, b], others=[x, y])


@pytest.mark.parametrize("ta, tb, xv, yv", [("1/2", "1/3", Fraction(3, 7), Fraction(-5, 4)),  # |(x, y)| = 37/28
                                            ("-2", "0", Fraction(6 * 10**30, 5), Fraction(-8 * 10**30, 5)),
                                            ("7/11", "-1/9", Fraction(0), Fraction(2))])
def test_rational_entries_equal_sympy_substitution(ev, ta, tb, xv, yv):
    A, B = angle(f"tan_half:{ta}"), angle(f"tan_half:{tb}")
    got = ev.rational({a: A, b: B, x: xv, y: yv})
    assert got is not None and all(type(v) is Fraction for row in got for v in row)
    ca, sa = (1 - A.tan_half**2) / (1 + A.tan_half**2), 2 * A.tan_half / (1 + A.tan_half**2)
    cb, sb = (1 - B.tan_half**2) / (1 + B.tan_half**2), 2 * B.tan_half / (1 + B.tan_half**2)
    rep = {sympy.cos(a): ca, sympy.sin(a): sa, sympy.cos(b): cb, sympy.sin(b): sb, x: xv, y: yv}
    want = sympy.expand_trig(M).xreplace(rep)
    assert all(want[i, j].is_Rational for i in range(2) for j in range(3))
    assert [[sympy.Rational(v.numerator, v.denominator) for v in row] for row in got] == want.tolist()
    E = ev.exact({a: A, b: B, x: xv, y: yv})  # the sympy Matrix built from the same values
    assert E == sympy.Matrix([[sympy.Rational(v.numerator, v.denominator) for v in row] for row in got])


def test_an_inexact_square_root_gives_way_to_the_symbolic_evaluator(ev):
    vals = {a: angle("tan_half:1/2"), b: angle("tan_half:1/3"), x: Fraction(1), y: Fraction(1)}
    assert ev.rational(vals) is None  # sqrt(2): irrational, so the rational evaluator gives way
    assert ev.exact(vals)[1, 0] == sympy.sqrt(2) and ev.exact(vals)[0, 2] == 0
    vals[x], vals[y] = Fraction(4, 9), Fraction(-1, 3)  # sqrt(16/81 + 9/81) = 5/9: exact, so rational
    assert ev.rational(vals)[1][0] == Fraction(5, 9)


def test_a_division_by_zero_names_the_entry(ev):
    vals = {a: angle("tan_half:1/2"), b: angle("tan_half:1/3"), x: Fraction(2), y: Fraction(0)}
    with pytest.raises(InputError, match=r"singular, entry \[1\]\[1\] of the matrix, .*divides by zero at .*x = 2"):
        ev.rational(vals)
