"""Tests that kill the mutants of the irrational checker's exact core (symclosure/verify/irrational.py, issue 11).

The checker decides signs with Arb balls (``_ball``) at rising precision, and zeros of algebraic
numbers with a separation bound: a degree bound (``_degree``), a height bound (``_hb``) and the
bits below which a nonzero number cannot lie (``_zero_bits``). A mutant that lowers the bound would
call a tiny nonzero number 0, and one that breaks a ball would prove a wrong sign; each test pins a
case where that would show (numbers within 10**-40 .. 10**-300 of 0, algebraic zeros that sympy does
not see). docs/mutation.rst gives the kill rate and the equivalent mutants.
"""

from __future__ import annotations

import mpmath
import pytest
import sympy
from flint import arb

from symclosure.verify.irrational import (LIMIT_BITS, _at, _ball, _degree, _Fail, _hb, _NotAlgebraic, _Oracle,
                                          _parse, _strict, _zero_bits)

S = sympy.S
NESTED_ZERO = sympy.sqrt(2 + sympy.sqrt(3)) - (sympy.sqrt(6) + sympy.sqrt(2)) / 2  # 0, not evaluated as such
HEPTAGON_ZERO = sympy.cos(sympy.pi / 7) + sympy.cos(3 * sympy.pi / 7) + sympy.cos(5 * sympy.pi / 7) - S(1) / 2


def _near_sqrt2(digits: int):
    """sqrt(2) minus its truncation to ``digits`` digits: positive, below 10**-digits."""
    return sympy.sqrt(2) - sympy.Rational(int(sympy.sqrt(2 * 10 ** (2 * digits))), 10**digits)


# -- _ball: Arb enclosures --------------------------------------------------------------------------
@pytest.mark.parametrize("e", [
    S(1) / 3, S(-22) / 7, sympy.pi, sympy.E, 2 * sympy.pi, sympy.sqrt(2) + 1, sympy.pi + sympy.E + S(1) / 7,
    3 * sympy.sqrt(2) * sympy.pi, sympy.cbrt(2), sympy.root(3, 5) ** 2, sympy.Pow(2, -3, evaluate=False),
    sympy.Pow(sympy.pi, -2, evaluate=False), 1 / sympy.cbrt(7), 2 ** sympy.sqrt(2), sympy.pi ** sympy.pi,
    sympy.sin(sympy.pi / 7), sympy.cos(2 * sympy.pi / 9), sympy.tan(sympy.pi / 7), sympy.cot(sympy.pi / 7),
    sympy.sin(1), sympy.cos(1), sympy.tan(1), sympy.cot(1), sympy.exp(S(1) / 3), sympy.log(2),
    sympy.asin(S(1) / 3), sympy.acos(S(1) / 3), sympy.atan(2), sympy.atan2(1, -2), sympy.atan2(sympy.sqrt(2), 3),
])
def test_the_ball_holds_the_value_and_is_narrow(e):
    with mpmath.workdps(120):
        value = mpmath.mpf(str(sympy.N(e, 120)))
    for prec in (64, 256):
        ball = _at(prec, lambda: _ball(e))
        with mpmath.workdps(120):
            mid, rad = mpmath.mpf(ball.mid().str(100, radius=False)), mpmath.mpf(ball.rad().str(10, radius=False))
            assert abs(mid - value) <= rad + mpmath.mpf(2) ** (-prec + 8), (e, prec, ball, value)
            assert rad <= mpmath.mpf(2) ** (-prec + 16) * (1 + abs(value)), (e, prec, ball)


def test_a_ball_of_what_the_checker_does_not_know_is_refused():
    with pytest.raises(_Fail, match="cannot enclose"):
        _ball(sympy.Abs(sympy.Symbol("x")))


def test_at_sets_and_restores_the_precision():
    import flint

    before = flint.ctx.prec
    assert _at(200, lambda: flint.ctx.prec) == 200
    assert flint.ctx.prec == before
    with pytest.raises(ZeroDivisionError):
        _at(100, lambda: 1 / 0)
    assert flint.ctx.prec == before


# -- the degree bound ------------------------------------------------------------------------------------
@pytest.mark.parametrize("exprs, degree", [
    ([S(1) / 3], 1), ([sympy.sqrt(2)], 2), ([sympy.sqrt(2), sympy.sqrt(3)], 4), ([sympy.sqrt(S(2) / 3)], 2), ([sympy.sqrt(3599)], 2),
    ([sympy.cos(sympy.pi / 7)], 6), ([sympy.tan(sympy.pi / 7)], 6), ([sympy.cbrt(2)], 3),
    ([sympy.cbrt(2), sympy.root(2, 6)], 6), ([sympy.root(3, 5), sympy.sqrt(2)], 10),
    ([sympy.cbrt(sympy.sqrt(2) + 1)], 6), ([NESTED_ZERO], 8), ([HEPTAGON_ZERO], 6),
])
def test_degree(exprs, degree):
    assert _degree(exprs) == degree


def test_degree_of_what_is_not_algebraic_or_too_large():
    with pytest.raises(_NotAlgebraic):
        _degree([sympy.pi])
    with pytest.raises(_NotAlgebraic):
        _degree([sympy.sin(1)])
    with pytest.raises(_NotAlgebraic, match="MAX_PI_DENOMINATOR = 10000000"):
        _degree([sympy.cos(sympy.pi / (10**7 + 1))])
    assert _degree([sympy.cos(sympy.pi / (2 * 10**6))]) == int(sympy.totient(4 * 10**6)) // 2


# -- the height bound and the zero bits -------------------------------------------------------------------
@pytest.mark.parametrize("e, D", [
    (S(3) / 7, 1), (S(-5), 1), (sympy.sqrt(2), 2), (sympy.sqrt(2) + S(1) / 3, 2), (3 * sympy.sqrt(2) / 5, 2),
    (1 / sympy.sqrt(2), 2), (1 / (sympy.sqrt(3) - 1), 2), (sympy.cbrt(S(2) / 3), 3),
    (sympy.cos(sympy.pi / 7), 6), (sympy.tan(sympy.pi / 7), 12), (sympy.cot(sympy.pi / 5), 8),
    ((1 + sympy.sqrt(5)) ** 3 / 8, 2), (sympy.Pow(sympy.sqrt(2) + 1, -2, evaluate=False), 2),
])
def test_the_height_bound_bounds_the_number(e, D):
    # e = A / N' with A an algebraic integer whose conjugates are at most U and 0 < N' <= N, so |e| * N' <= U
    U, N = _at(128, lambda: _hb(e, D))
    assert isinstance(N, int) and N >= 1
    value = abs(sympy.N(e, 40))
    assert value * 1 <= U.upper().mid().__float__() * (1 + 1e-12), (e, U, N)
    assert float(U.upper().mid()) >= 1 or isinstance(e, sympy.Rational)


def test_the_height_bound_of_rationals_and_sums_is_exact():
    U, N = _hb(S(3) / 7, 1)
    assert (float(U.mid()), N) == (3.0, 7)
    U, N = _at(64, lambda: _hb(S(1) / 2 + S(1) / 3, 1))  # (3 + 2) / 6
    assert (float(U.mid()), N) == (5.0, 6)
    U, N = _at(64, lambda: _hb(S(2) / 3 * sympy.sqrt(5), 2))
    assert N == 3 and abs(float(U.mid()) - 2 * 5**0.5) < 1e-9


def test_zero_bits():
    assert _zero_bits(arb(1), 1, 1) == 1
    assert _zero_bits(arb(8), 4, 3) == 2 + 2 * 3 + 1 + 1  # ceil(log2 4 + 2 log2 8) + 1
    assert _zero_bits(arb("0.5"), 4, 3) == 2 + 1 + 1  # U below 1 counts as 1
    assert _zero_bits(arb(2) ** 100, 2**50, 2) == 151 + 1


# -- signs and zeros ------------------------------------------------------------------------------------------
@pytest.mark.parametrize("digits", [20, 40, 100, 300])
def test_a_tiny_nonzero_algebraic_number_is_not_called_zero(digits):
    oracle = _Oracle([])
    assert oracle.sign(_near_sqrt2(digits)) == 1
    assert oracle.sign(-_near_sqrt2(digits)) == -1
    assert oracle.sign(_near_sqrt2(digits) * sympy.cos(sympy.pi / 7)) == 1


@pytest.mark.parametrize("e", [
    NESTED_ZERO, HEPTAGON_ZERO, 1 / (sympy.sqrt(2) - 1) - sympy.sqrt(2) - 1,
    sympy.cos(sympy.pi / 7) * sympy.cos(2 * sympy.pi / 7) * sympy.cos(4 * sympy.pi / 7) + S(1) / 8,
    sympy.sin(sympy.pi / 7) ** 2 + sympy.cos(sympy.pi / 7) ** 2 - 1,
])
def test_an_algebraic_zero_is_proved_zero(e):
    assert e != 0  # sympy does not see it
    assert _Oracle([]).sign(e) == 0


def test_signs_of_rationals_and_transcendentals():
    oracle = _Oracle([])
    assert (oracle.sign(S(0)), oracle.sign(S(1) / 9), oracle.sign(S(-1) / 9)) == (0, 1, -1)
    assert oracle.sign(sympy.pi - S(355) / 113) == -1 and oracle.sign(sympy.E - 2) == 1
    assert oracle.sign(sympy.sin(1) ** 2 + sympy.cos(1) ** 2 - 1) is None  # transcendental: never called 0
    assert oracle.exact and oracle.D == 1 and _Oracle([sympy.sqrt(2)]).D == 2
    assert _Oracle([sympy.pi]).D is None


def test_sign_nonzero():
    oracle = _Oracle([])
    assert oracle.sign_nonzero(S(0)) is None
    assert oracle.sign_nonzero(S(-2)) == -1 and oracle.sign_nonzero(S(2)) == 1
    assert oracle.sign_nonzero(1 - sympy.sqrt(2)) == -1
    assert oracle.sign_nonzero(_near_sqrt2(300)) == 1  # needs about 1000 bits
    assert oracle.sign_nonzero(NESTED_ZERO) is None  # never a zero test


def test_minor_zero():
    oracle = _Oracle([])
    m = lambda rows: [[S(x) for x in r] for r in rows]  # noqa: E731
    assert oracle.minor_zero(m([[sympy.sqrt(2), 1], [2, sympy.sqrt(2)]])) is True
    assert oracle.minor_zero(m([[1, 0], [0, 1]])) is False
    assert oracle.minor_zero(m([[NESTED_ZERO + 1, 1], [1, 1]])) is True
    assert oracle.minor_zero(m([[_near_sqrt2(60), 0], [0, 1]])) is False
    assert oracle.minor_zero(m([[sympy.pi, 1], [1, sympy.pi]])) is False
    assert oracle.minor_zero(m([[sympy.sin(1) ** 2, 1], [1 - sympy.cos(1) ** 2, 1]])) is None


def test_strict_balls():
    assert _strict(lambda prec: [arb(1), arb(2)]) is True
    assert _strict(lambda prec: [arb(1), arb(-1)]) is False
    assert _strict(lambda prec: [arb(0)]) is False
    assert _strict(lambda prec: None) is None
    assert _strict(lambda prec: [arb(1), arb(0, 1)]) is None  # never separated from 0
    seen = []
    assert _strict(lambda prec: seen.append(prec) or ([arb(1)] if prec >= 1024 else None)) is True
    assert seen == [64, 128, 256, 512, 1024]
    seen.clear()
    _strict(lambda prec: seen.append(prec))
    assert seen[-1] == LIMIT_BITS // 4


def test_parse_proves_numbers_real_and_defined():
    assert _parse("sqrt(2)/2", "w") == sympy.sqrt(2) / 2
    with pytest.raises(_Fail, match="w: '1/\\(sqrt\\(2\\)-sqrt\\(2\\)\\)' is not a finite number"):
        _parse("1/(sqrt(2)-sqrt(2))", "w")
    with pytest.raises(_Fail, match="is not evidently real"):
        _parse("sqrt(-1)", "w")
    with pytest.raises(_Fail, match="unknown name 'x'"):
        _parse("x", "w")
    with pytest.raises(_Fail, match="is not evidently real"):
        _parse("1/(sqrt(2+sqrt(3)) - (sqrt(6)+sqrt(2))/2)", "w")  # 1/0 in disguise
    assert _parse("1/(sqrt(2) - 1)", "w") == 1 / (sympy.sqrt(2) - 1)
