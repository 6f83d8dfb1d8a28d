"""The one sign/zero oracle (symclosure.exact.sign): consistency properties and regressions (issue 10)."""

from fractions import Fraction

import flint
import pytest
import sympy
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from symclosure import limits
from symclosure.errors import FloatInputError, InputError, LimitError, SignUndecidable
from symclosure.exact.sign import degree_bound, is_zero, sign, tidy, vanishes_identically
from symclosure.model.forces import exact_sign

Q = sympy.Rational
PREC = 256


def _ball(q: Fraction):
    return flint.arb(flint.fmpq(q.numerator, q.denominator))


# Each example is (sympy expression, its Arb ball computed here, independently of symclosure.exact.interval).
rationals = st.fractions(min_value=-5, max_value=5, max_denominator=12)
positive = st.fractions(min_value=Fraction(1, 12), max_value=6, max_denominator=12)


@st.composite
def leaves(draw):
    kind = draw(st.sampled_from(["q", "sqrt", "cos", "sin", "cospi", "sinpi"]))
    with flint.ctx.workprec(PREC):
        if kind == "q":
            q = draw(rationals)
            return Q(q.numerator, q.denominator), _ball(q)
        if kind == "sqrt":
            q = draw(positive)
            return sympy.sqrt(Q(q.numerator, q.denominator)), _ball(q).sqrt()
        q = draw(rationals)
        r = Q(q.numerator, q.denominator)
        fq = flint.fmpq(q.numerator, q.denominator)
        if kind == "cos":
            return sympy.cos(r), _ball(q).cos()
        if kind == "sin":
            return sympy.sin(r), _ball(q).sin()
        if kind == "cospi":
            return sympy.cos(r * sympy.pi), flint.arb.cos_pi_fmpq(fq)
        return sympy.sin(r * sympy.pi), flint.arb.sin_pi_fmpq(fq)


def _combine(children):
    @st.composite
    def node(draw):
        (a, ba), (b, bb) = draw(children), draw(children)
        op = draw(st.sampled_from(["+", "-", "*"]))
        with flint.ctx.workprec(PREC):
            if op == "+":
                return a + b, ba + bb
            if op == "-":
                return a - b, ba - bb
            return a * b, ba * bb
    return node()


exprs = st.recursive(leaves(), _combine, max_leaves=4)
SETTINGS = settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def _sign_or_undecidable(x):
    try:
        return sign(x)
    except SignUndecidable:
        return "undecidable"


@SETTINGS
@given(exprs)
def test_sign_is_odd(example):
    x, _ = example
    s, t = _sign_or_undecidable(x), _sign_or_undecidable(-x)
    assert (s, t) == ("undecidable", "undecidable") or (s != "undecidable" and t == -s), (x, s, t)


@SETTINGS
@given(exprs)
def test_a_number_minus_itself_is_zero(example):
    x, _ = example
    assert sign(sympy.Add(x, -x, evaluate=False)) == 0  # unevaluated: the oracle must find the cancellation
    assert sign(x - sympy.expand(x)) == 0
    assert sign(x - tidy(x)) == 0  # tidy never changes a value


@SETTINGS
@given(exprs, exprs)
def test_sign_agrees_with_an_independent_arb_enclosure(a, b):
    (x, bx), (y, by) = a, b
    with flint.ctx.workprec(PREC):
        d = bx - by
    if d > 0:
        assert sign(x - y) == 1, (x, y)
    elif d < 0:
        assert sign(x - y) == -1, (x, y)


def test_cos_one_seventh_regression():
    # issue 10: model/forces.exact_sign raised UnsupportedEntryError where the oracle said -1
    assert sign("cos(1/7) - 99/100") == -1
    assert exact_sign(sympy.cos(Q(1, 7)) - Q(99, 100)) == -1


def test_exact_zeros_algebraic_and_transcendental():
    assert sign("sqrt(3)/2 - cos(pi/6)") == 0
    assert sign(sympy.cos(sympy.pi / 5) - (1 + sympy.sqrt(5)) / 4) == 0
    assert sign("sin(1/7)**2 + cos(1/7)**2 - 1") == 0
    assert is_zero("cos(2*atan(1/3)) - 4/5")
    assert not is_zero("2**(1/3) - 1")


def test_is_zero_raises_instead_of_guessing():
    # Machin-like: atan(1/2) + atan(1/3) = pi/4 exactly, but neither a minimal polynomial nor an
    # exact cancellation proves it: the oracle says so instead of guessing 0 (or "nonzero").
    with pytest.raises(SignUndecidable, match="cannot be shown to be 0"):
        is_zero("atan(1/2) + atan(1/3) - pi/4")
    assert sign("atan(1/2) + atan(1/3) - pi/5") == 1  # a nonzero transcendental is decided by balls


def test_refusals():
    with pytest.raises(InputError, match="free symbols"):
        sign(sympy.Symbol("x"))
    with pytest.raises(FloatInputError):
        sign(sympy.Float(0.5))
    with pytest.raises(FloatInputError):
        sign(0.5)
    with pytest.raises(LimitError, match="MAX_DIGITS"):
        sign("sin(" + "9" * 5000 + ")")


def test_degree_bound_limits_the_minimal_polynomial():
    assert degree_bound(sympy.sqrt(2) * sympy.cos(sympy.pi / 5)) <= 16
    assert degree_bound(sympy.exp(1)) is None
    N = 100000000000000000000000000000319 * 1000000000000000000000000000057  # a 63-digit semiprime
    big = sympy.cos(2 * sympy.pi / N)
    assert degree_bound(big) > limits.MAX_ALGEBRAIC_DEGREE
    assert sign(big - 1) == -1  # decided by balls, no factoring, no minimal polynomial of degree 10^62
    assert sign(big + 5) == 1


def test_cos_2pi_over_a_large_prime_is_decided_by_balls():
    assert sign("cos(2*pi/1000003) + 5") == 1
    assert sign("cos(2*pi/1000003) - 1") == -1


def test_vanishes_identically_never_claims_an_unproved_zero():
    assert not vanishes_identically(sympy.sympify("sqrt(2) + sqrt(3) - sqrt(5 + 2*sqrt(6))"))
    assert sign("sqrt(2) + sqrt(3) - sqrt(5 + 2*sqrt(6))") == 0  # the minimal polynomial proves it


def test_tidy_is_the_one_simplification():
    from symclosure.model import fourbar
    from symclosure.order2 import constraints

    assert fourbar._exact_simplify is tidy and constraints.tidy is tidy
    assert tidy("cos(2*atan(1/3) + pi/2)") == Q(-3, 5)
    assert tidy(sympy.sqrt(2) / (1 + sympy.sqrt(2))) == 2 - sympy.sqrt(2)
