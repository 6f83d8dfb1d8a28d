"""Tests that kill the mutants of the order-2 checker's exact core (symclosure/verify/order2.py, issue 11).

The checker proves every sign and zero it uses with its own code: intervals (``_iv``, ``_strict``),
definedness (``_defined``), exact zero tests (``_sign``: minimal polynomials, ``_cancels``), and on
top of them ``_rank`` and ``_equal``. A mutant there could accept a forged proof, so each test pins
one of these at a case where a wrong answer would show: an interval that must contain the value and
be narrow, a sign that needs more precision, a 0/0, an argument at the edge of a domain, a zero that
only exact arithmetic sees. docs/mutation.rst gives the kill rate and the equivalent mutants.
"""

from __future__ import annotations

import mpmath
import pytest
import sympy

from symclosure.verify.expressions import MAX_ALGEBRAIC_DEGREE
from symclosure.verify.order2 import _cancels, _defined, _equal, _Fail, _interval_dps, _iv, _rank, _sign, _strict

t = sympy.Symbol("t", real=True)
S = sympy.S


def _contains(e, dps=30):
    """The interval of e holds e's value and is narrow (width below 10**-(dps - 5) times |e| + 1)."""
    with _interval_dps(dps):
        box = _iv(e)
        lo, hi = box.a, box.b  # pi and E are lazy constants: their bounds are made at this precision
    with mpmath.workdps(dps + 20):
        value = mpmath.mpf(str(sympy.N(e, dps + 20)))
        lo, hi = mpmath.mpf(lo), mpmath.mpf(hi)
        assert lo <= value <= hi, (e, box, value)
        assert hi - lo <= mpmath.mpf(10) ** (5 - dps) * (abs(value) + 1), (e, box)


# -- _iv: an interval that holds the value ----------------------------------------------------------
@pytest.mark.parametrize("e", [
    S(3), S(-7), S(1) / 3, S(-22) / 7, sympy.pi, sympy.E,
    sympy.sqrt(2) + 1, sympy.sqrt(2) + sympy.sqrt(3) + sympy.pi,  # sums start at 0
    3 * sympy.sqrt(2), sympy.pi * sympy.E * sympy.sqrt(5),  # products start at 1
    sympy.Pow(sympy.pi, 3, evaluate=False), sympy.Pow(sympy.pi, -2, evaluate=False),
    sympy.Pow(sympy.pi, 0, evaluate=False),
    sympy.sqrt(sympy.pi), 1 / sympy.sqrt(sympy.pi), sympy.pi ** sympy.Rational(1, 3),
    sympy.pi ** sympy.Rational(-2, 3), sympy.pi ** sympy.sqrt(2),
    sympy.sin(1), sympy.cos(1), sympy.tan(1), sympy.exp(1 + sympy.sqrt(2)), sympy.log(3),
    sympy.sin(sympy.sqrt(2)) - sympy.cos(sympy.pi / 7),
])
def test_the_interval_holds_the_value_and_is_narrow(e):
    _contains(e)
    _contains(e, dps=60)


def test_an_expression_the_interval_does_not_know_is_refused():
    with pytest.raises(_Fail, match="cannot enclose asin"):
        _iv(sympy.asin(sympy.Rational(1, 3)))


# -- _strict: a proved sign, never 0 ------------------------------------------------------------------
def test_strict_signs_of_rationals():
    assert _strict(S(1) / 2, "w") == 1 and _strict(S(-1) / 2, "w") == -1
    with pytest.raises(_Fail, match=r"^w: 0 is 0$"):
        _strict(S(0), "w")


def test_strict_signs_of_irrationals():
    assert _strict(sympy.sqrt(2) - 1, "w") == 1
    assert _strict(1 - sympy.sqrt(2), "w") == -1
    assert _strict(sympy.Rational(355, 113) - sympy.pi, "w") == 1  # 2.7e-7
    assert _strict("pi - 3", "w") == 1  # a string is read by sympify


@pytest.mark.parametrize("digits, sign", [(50, 1), (100, 1), (200, -1), (400, 1)])
def test_strict_raises_the_precision_until_the_sign_is_proved(digits, sign):
    # sqrt(2) minus its truncation to `digits` digits is about 10**-digits: 30 digits of work are not enough
    root = int(sympy.sqrt(2 * 10 ** (2 * digits)))  # floor(sqrt(2) * 10**digits)
    e = sympy.sqrt(2) - sympy.Rational(root, 10**digits)
    assert _strict(sign * e, "w") == sign


def test_strict_refuses_what_it_cannot_separate_from_zero():
    zero = sympy.sin(1) ** 2 + sympy.cos(1) ** 2 - 1
    with pytest.raises(_Fail, match="is not proved nonzero"):
        _strict(zero, "w")
    with pytest.raises(_Fail, match="is not proved nonzero"):
        _strict(1 / zero, "w")  # an interval division by an interval that holds 0
    tiny = sympy.sqrt(2) - sympy.Rational(int(sympy.sqrt(2 * 10**2000)), 10**1000)  # about 10**-1000
    with pytest.raises(_Fail, match="is not proved nonzero"):
        _strict(tiny, "w")  # beyond the last precision (960 digits)


# -- _defined: every division, root, log, tan, asin/acos proved defined -------------------------------------
@pytest.mark.parametrize("e, at, message", [
    (1 / (sympy.sin(1) ** 2 + sympy.cos(1) ** 2 - 1), {}, "a denominator: .* is not proved nonzero"),
    (1 / t, {t: 0}, "a denominator: 0 is 0"),
    (sympy.sqrt(1 - sympy.sqrt(2)), {}, "the argument of a root is negative at w0"),
    (sympy.sqrt(t), {t: 0}, "the argument of a root: 0 is 0"),
    ((2 - t) ** sympy.Rational(1, 3), {t: 3}, "the argument of a root is negative at w0"),
    (sympy.log(t), {t: 1 - sympy.sqrt(2)}, "the argument of log is negative at w0"),
    (sympy.log(t), {t: 0}, "the argument of log: 0 is 0"),
    (sympy.tan(t), {t: sympy.pi / 2}, "cos of the argument of tan: 0 is 0"),
    (sympy.asin(t), {t: 2}, "the argument of asin/acos is outside"),
    (sympy.asin(t), {t: -2}, "the argument of asin/acos is outside"),
    (sympy.acos(t), {t: 1}, r"1 - \(argument of asin/acos\): 0 is 0"),
    (sympy.acos(t), {t: -1}, r"1 \+ \(argument of asin/acos\): 0 is 0"),
    (sympy.Abs(t), {t: 1}, "the function Abs is not supported"),
    ((1 - sympy.sqrt(3)) ** t, {t: 1}, "the base of a real power is negative at w0"),
    (t ** sympy.pi, {t: -1}, "the base of a real power is negative at w0"),
])
def test_what_is_not_defined_is_refused(e, at, message):
    with pytest.raises(_Fail, match=message):
        _defined(e, at, "phi")


@pytest.mark.parametrize("e, at", [
    (1 / t + sympy.sqrt(t) + sympy.log(t), {t: 1}),
    (t ** 2 + t ** 0, {t: 0}),  # nonnegative integer powers need nothing
    (sympy.tan(t) + sympy.asin(t) + sympy.acos(t), {t: S(1) / 2}),
    (sympy.sin(t) + sympy.cos(t) + sympy.exp(t) + sympy.atan(t), {t: 0}),
    (sympy.E ** sympy.sqrt(2) + sympy.exp(t) + 2 ** sympy.sqrt(2), {t: 5}),
    ((2 - t) ** sympy.Rational(1, 3), {t: 1}),
    (t ** sympy.pi, {t: 2}),
])
def test_what_is_defined_is_accepted(e, at):
    assert _defined(e, at, "phi") is None


# -- _sign: exact signs and zeros --------------------------------------------------------------------------
NESTED_ZERO = sympy.sqrt(2 + sympy.sqrt(3)) - (sympy.sqrt(6) + sympy.sqrt(2)) / 2  # 0, not evaluated as such


def test_sign_of_numbers():
    assert NESTED_ZERO != 0  # sympy does not see it
    assert _sign(NESTED_ZERO, "w") == 0
    assert _sign(S(0), "w") == 0 and _sign(S(2) / 3, "w") == 1 and _sign(S(-2) / 3, "w") == -1
    assert _sign(sympy.sqrt(2) - 1, "w") == 1 and _sign(1 - sympy.sqrt(3), "w") == -1
    assert _sign(sympy.sin(1) ** 2 + sympy.cos(1) ** 2 - 1, "w") == 0  # transcendental, cancels exactly
    assert _sign(sympy.pi - 3, "w") == 1 and _sign(sympy.E - 3, "w") == -1


def test_sign_of_a_high_degree_algebraic_number():
    c = sympy.cos(sympy.pi / 1009)  # degree phi(4036)/2 = 504
    assert 504 > MAX_ALGEBRAIC_DEGREE
    assert _sign(c - 1, "w") == -1  # proved by intervals
    assert _sign(c ** 2 - c * c, "w") == 0
    with pytest.raises(_Fail, match=r"could not be proved \(degree up to \d+, beyond MAX_ALGEBRAIC_DEGREE = 256\)"):
        _sign(c ** 2 - (1 + sympy.cos(2 * sympy.pi / 1009)) / 2, "w")  # 0, but neither test shows it


def test_sign_of_a_transcendental_zero_that_does_not_cancel():
    with pytest.raises(_Fail, match=r"could not be proved \(transcendental, not shown to be 0\)"):
        _sign(sympy.log(6) - sympy.log(2) - sympy.log(3), "w")


def test_sign_of_an_algebraic_zero_is_not_left_to_intervals():
    with pytest.raises(_Fail, match=r"^w: t is not a number$"):
        _sign(t, "w")
    z = sympy.cos(sympy.pi / 7) + sympy.cos(3 * sympy.pi / 7) + sympy.cos(5 * sympy.pi / 7) - S(1) / 2  # 0
    assert _sign(z, "w") == 0


# -- _rank and _equal on top of the exact sign ----------------------------------------------------------------
@pytest.mark.parametrize("rows, rank", [
    ([], 0), ([[0, 0]], 0), ([[1, 2], [2, 4]], 1), ([[1, 0], [0, 1]], 2), ([[0, 1], [1, 0]], 2),
    ([[0, 0, 1], [0, 1, 0], [1, 0, 0]], 3), ([[1, 1, 1], [1, 2, 3], [2, 3, 4]], 2),
    ([[sympy.sqrt(2), 1], [2, sympy.sqrt(2)]], 1), ([[NESTED_ZERO, 1], [0, 0]], 1),
    ([[sympy.sqrt(2 + sympy.sqrt(3)), 1], [(sympy.sqrt(6) + sympy.sqrt(2)) / 2, 1]], 1),
    ([[0, 1, 0], [0, 2, 1], [0, 3, 1]], 2),
])
def test_rank_is_exact(rows, rank):
    assert _rank([[S(x) for x in r] for r in rows], "M") == rank


def test_equal_proves_equality_exactly_or_says_no():
    assert _equal((t + 1) ** 2, t ** 2 + 2 * t + 1, "w")
    assert _equal(sympy.sin(t) ** 2, 1 - sympy.cos(t) ** 2, "w")
    assert not _equal(sympy.sin(t), sympy.cos(t), "w")
    assert _equal(sympy.sqrt(2 + sympy.sqrt(3)), (sympy.sqrt(6) + sympy.sqrt(2)) / 2, "w")
    assert not _equal(sympy.sqrt(2), S(1), "w")
    assert not _equal(sympy.log(6), sympy.log(2) + sympy.log(3), "w")  # true, but not proved: not equal


# -- _cancels: exact cancellation modulo the true relations -----------------------------------------------------
@pytest.mark.parametrize("e, zero", [
    (S(0), True), (t - t, True),
    (sympy.sin(t) ** 2 + sympy.cos(t) ** 2 - 1, True),
    (sympy.cos(t) ** 2 + sympy.sin(t) ** 2 - 1, True),
    (sympy.cos(t) ** 2 - (1 - sympy.sin(t) ** 2), True),
    (sympy.sin(t) ** 2 + sympy.cos(t) ** 2 - 2, False),
    (sympy.sin(t) + sympy.cos(t), False),
    (sympy.sin(t) ** 2 + sympy.cos(2 * t) ** 2 - 1, False),  # different arguments: no relation
    (sympy.Pow(sympy.sqrt(t + 1), 2, evaluate=False) - t - 1, True),
    (sympy.Mul(sympy.Pow(t + 1, sympy.Rational(1, 3)) ** 3, 1, evaluate=False) - (t + 1), True),
    (sympy.sqrt(t + 1) * sympy.Pow(t + 1, sympy.Rational(-1, 2)) - 1, True),
    (1 / (sympy.sin(t) ** 2 + sympy.cos(t) ** 2) - 1, True),  # the numerator 1 - s**2 - c**2 reduces to 0
    (sympy.sqrt(t + 1) - t, False),
    (sympy.exp(t) - sympy.exp(t), True),
    (sympy.log(t ** 2) - 2 * sympy.log(t), False),  # log's rules are not among the relations: not proved
])
def test_cancels(e, zero):
    assert _cancels(e) is zero


# -- survivors of the mutation run of the exact core ------------------------------------------------------
u = sympy.Symbol("u", real=True)


def _pow(b, e):
    return sympy.Pow(b, e, evaluate=False)


@pytest.mark.parametrize("e, zero", [
    (S(1), False), (S(-3), False),  # x__cancels__mutmut_4 (a nonzero number taken for 0)
    # x__cancels__mutmut_25 .. 32: a negative rational power is 1 over the positive one
    (sympy.Mul(_pow(t + 1, sympy.Rational(-1, 2)), _pow(t + 1, sympy.Rational(1, 2)), evaluate=False) - 1, True),
    (sympy.Mul(_pow(t + 1, sympy.Rational(-3, 2)), _pow(t + 1, sympy.Rational(3, 2)), evaluate=False) - 1, True),
    (sympy.Mul(_pow(t + 1, sympy.Rational(-1, 2)), _pow(t + 1, sympy.Rational(-1, 2)), evaluate=False) - 1, False),
    # x__cancels__mutmut_46: the relation of r = A**(p/q) is r**q = A**p, not r**q = p*A
    (_pow(_pow(t + 1, sympy.Rational(2, 3)), 3) - (t + 1) ** 2, True),
    (_pow(_pow(t + 1, sympy.Rational(3, 2)), 2) - (t + 1) ** 3, True),
    (_pow(_pow(t + 1, sympy.Rational(2, 3)), 3) - 2 * (t + 1), False),
    # x__cancels__mutmut_51: a cosine alone has no relation (2 cos(t)**2 - 1 = cos(2t) is not 0)
    (2 * sympy.cos(t) ** 2 - 1, False), (2 * sympy.sin(t) ** 2 - 1, False),
    (sympy.cos(t) ** 2 + sympy.sin(t) ** 2 - 1 + 0 * t, True),
    # x__cancels__mutmut_74, 75, 86: the generators outer first, every one of them
    (_pow(_pow(_pow(t + 1, sympy.Rational(1, 2)) + 1, sympy.Rational(1, 2)), 2) - sympy.sqrt(t + 1) - 1, True),
    (_pow(_pow(sympy.sin(t) + 2, sympy.Rational(1, 2)), 2) - sympy.sin(t) - 2 + sympy.sin(t) ** 2
     + sympy.cos(t) ** 2 - 1, True),
    (_pow(_pow(sympy.sin(t) + 2, sympy.Rational(1, 2)), 2) - sympy.cos(t) - 2, False),
    # x__cancels__mutmut_77, 79: two free symbols are sorted by name
    (sympy.sin(t * u) ** 2 + sympy.cos(t * u) ** 2 - 1, True),
    (sympy.sin(t + u) ** 2 + sympy.cos(t + u) ** 2 - u, False),
])
def test_cancels_relations(e, zero):
    assert _cancels(e) is zero


def test_rank_names_the_matrix_when_a_sign_cannot_be_proved():
    # x__rank__mutmut_18 (the place of the failure lost)
    c = sympy.cos(sympy.pi / 1009)
    with pytest.raises(_Fail, match=r"^M: the sign of .* could not be proved"):
        _rank([[c ** 2 - (1 + sympy.cos(2 * sympy.pi / 1009)) / 2, S(1)]], "M")


def test_intervals_of_powers_at_the_edges():
    # x__iv__mutmut_52 (b**(-1/3) taken as 1/sqrt(b)); x__iv__mutmut_28 (a square of an interval around 0
    # computed as 1 over its inverse square: no longer narrow)
    _contains(sympy.pi ** sympy.Rational(-1, 3))
    _contains(sympy.pi ** sympy.Rational(-1, 2))
    _contains(_pow(sympy.sin(1) ** 2 + sympy.cos(1) ** 2 - 1 + sympy.Rational(1, 10**40), 2))


def test_equal_of_two_different_numbers_is_false():
    # x__equal__mutmut_5 (a difference of 1 taken for 0)
    assert not _equal(S(2), S(1), "w") and not _equal(S(1), S(0), "w")
    assert _equal(S(1), S(1), "w")


def test_strict_never_calls_an_interval_touching_zero_a_sign():
    # x__strict__mutmut_24 (x.a >= 0): the square of an exact zero has the interval [0, tiny]
    zero = sympy.sin(1) ** 2 + sympy.cos(1) ** 2 - 1
    with pytest.raises(_Fail, match="is not proved nonzero"):
        _strict(_pow(zero, 2), "w")
    with pytest.raises(_Fail, match="is not proved nonzero"):
        _strict(-_pow(zero, 2), "w")


def test_strict_retries_at_a_higher_precision_after_an_interval_fails():
    # x__strict__mutmut_23 (break for continue): at 30 digits the argument of the root holds negative
    # numbers and the interval root fails; at 60 digits it is positive
    tiny = sympy.sqrt(2) - sympy.Rational(int(sympy.sqrt(2 * 10**100)), 10**50)  # about 10**-50
    assert _strict(_pow(tiny, sympy.Rational(1, 2)), "w") == 1
    assert _strict(-_pow(tiny, sympy.Rational(1, 2)), "w") == -1


def test_strict_names_the_number_it_cannot_separate_from_zero():
    # x__strict__mutmut_32 (the number left out of the message)
    with pytest.raises(_Fail, match=r"^w: -1 \+ cos\(1\)\*\*2 \+ sin\(1\)\*\*2 is not proved nonzero$"):
        _strict(sympy.sin(1) ** 2 + sympy.cos(1) ** 2 - 1, "w")
