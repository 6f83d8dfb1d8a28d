"""Exact zero tests that are fast at every degree the limits admit (issue 11: hangs within limits).

sympy.minimal_polynomial took 42 s for ``cos(2*pi/61) - 2*cos(pi/61)**2 + 1`` (degree 60); the oracle now
reduces cyclotomic numbers modulo Phi_N and decides the others by a separation bound and an Arb ball.
Each identity below is decided 0, and each near-miss (10^-40 or 10^-60 away) gets its true sign.
"""

import pytest
import sympy

from symclosure import limits
from symclosure.errors import SignUndecidable
from symclosure.exact import sign as oracle
from symclosure.exact.sign import MAX_ZERO_TEST_BITS, degree_bound, is_zero, sign

S = sympy.sympify
pi = sympy.pi

IDENTITIES = [
    "cos(2*pi/61) - 2*cos(pi/61)**2 + 1",  # the example: degree 60
    "cos(2*pi/101) - 2*cos(pi/101)**2 + 1",  # degree 100
    "sin(2*pi/97) - 2*sin(pi/97)*cos(pi/97)",  # degree 96
    "cos(3*pi/89) - 4*cos(pi/89)**3 + 3*cos(pi/89)",
    "tan(pi/67)*(1 - tan(pi/134)**2) - 2*tan(pi/134)",  # tan of the double angle
    "cos(2*pi/37)**2 + sin(2*pi/37)**2 - 1",
    "sqrt(2) + sqrt(3) - sqrt(5 + 2*sqrt(6))",  # not an exact cancellation: the separation bound decides
    "(sqrt(2) + 1)**(1/3)*(sqrt(2) - 1)**(1/3) - 1",
    "sqrt(2)*cos(pi/61) - sqrt(2)*(2*cos(pi/122)**2 - 1)",  # sqrt(2) lies in Q(zeta_488): degree 120
    "cos(pi/5) - (1 + sqrt(5))/4",
    "(cos(2*pi/61) + 1/3)**3000 - (cos(2*pi/61) + 1/3)**2999*(cos(2*pi/61) + 1/3)",
]


def _sum_of_roots_of_unity(p):
    """sum_{k=1}^{p-1} cos(2 pi k / p) = -1 (a sum of p - 1 distinct cyclotomic atoms)."""
    return sympy.Add(*[sympy.cos(2 * pi * k / p) for k in range(1, p)]) + 1


@pytest.mark.parametrize("text", IDENTITIES)
def test_true_identities_are_zero(text):
    assert sign(text) == 0
    assert is_zero(text)


@pytest.mark.parametrize("text", IDENTITIES)
@pytest.mark.parametrize("eps", ["10**-40", "-10**-40", "10**-60"])
def test_near_misses_get_their_true_sign(text, eps):
    expected = 1 if not eps.startswith("-") else -1
    assert sign(f"{text} + {eps}") == expected


def test_a_sum_over_all_roots_of_unity():
    assert sign(_sum_of_roots_of_unity(61)) == 0
    assert sign(_sum_of_roots_of_unity(61) + sympy.Rational(1, 10**40)) == 1


def test_the_cyclotomic_reduction_itself():
    e = S("cos(2*pi/61) - 2*cos(pi/61)**2 + 1")
    N = oracle._cyclotomic_order(e)
    assert N == 244
    assert oracle._cyclotomic_zero(e, N) is True
    assert oracle._cyclotomic_zero(e + sympy.Rational(1, 10**40), N) is False
    i = sympy.I
    assert oracle._cyclotomic_zero(sympy.Mul(1 + i, 1 - i, evaluate=False) - 2, 4) is True
    assert oracle._cyclotomic_order(S("sqrt(2) + cos(pi/7)")) == 56  # sqrt(2) lies in Q(zeta_8)
    assert oracle._cyclotomic_order(S("2**(1/3) + cos(pi/7)")) is None  # a cube root: not in scope
    assert oracle._cyclotomic_order(S("cos(1)")) is None


def test_division_by_an_exact_zero_is_refused_never_a_value():
    z = S("cos(2*pi/61) - 2*cos(pi/61)**2 + 1")
    with pytest.raises(SignUndecidable, match="exactly 0"):
        oracle._algebraic_sign(sympy.Pow(z, -1, evaluate=False) - 1)
    # a root of an exact zero has no finite ball: not decided (no zero claimed from a NaN ball)
    s, why = oracle._algebraic_sign(sympy.Pow(z, sympy.Rational(1, 2), evaluate=False) + sympy.sqrt(2) - sympy.sqrt(2))
    assert s is None and "finite" in why


def test_separation_bits_follow_liouville():
    # sqrt(2) - 1 = A/1 with |conjugates| <= 1 + sqrt(2) < 3, degree 2: |e| > 1 / 3 (indeed 0.414)
    k = oracle._separation_bits(sympy.sqrt(2) - 1, 2)
    assert 1 <= k <= 4
    assert 2.0 ** -k < float(sympy.sqrt(2) - 1)
    assert oracle._separation_bits(S("cos(1) + 1"), 2) is None  # transcendental: no bound


def test_a_separation_bound_beyond_the_limit_is_named():
    c = sympy.cos(2 * pi / 61)
    a = sympy.cbrt(2) + c
    zero = a**2 - (sympy.cbrt(2) ** 2 + 2 * sympy.cbrt(2) * c + c**2)  # 0, not by sympy's automatic evaluation
    e = sympy.Mul(zero, a**3000, evaluate=False)
    assert degree_bound(e) <= limits.MAX_ALGEBRAIC_DEGREE
    s, why = oracle._algebraic_sign(e)
    assert s is None and "MAX_ZERO_TEST_BITS" in why and f"{MAX_ZERO_TEST_BITS:,}" in why


def test_a_hidden_zero_times_a_huge_power_is_decided_exactly():
    # with sqrt(3) the number is cyclotomic (Gauss sums): the reduction modulo Phi_N decides it, no expansion
    c = "cos(2*pi/101)"
    hidden = f"((sqrt(3) + {c})**2 - (3 + 2*sqrt(3)*{c} + {c}**2))*(sqrt(3) + {c})**2000"
    assert sign(hidden) == 0
    assert sign(f"{hidden} + 10**-40") == 1


@pytest.mark.parametrize("p", [7, 11, 13, 17, 19, 23, 29, 31, 97, 101])
def test_square_roots_are_gauss_sums_with_gauss_sign(p):
    # sqrt(p) = sum_a (a/p) cos(2 pi a/p) for p = 1 (mod 4), sum_a (a/p) sin(2 pi a/p) for p = 3 (mod 4):
    # the trigonometric images and the Gauss-sum image of sqrt(p) are computed by different code
    trig = sympy.sin if p % 4 == 3 else sympy.cos
    g = sympy.Add(*[sympy.legendre_symbol(a, p) * trig(2 * pi * a / p) for a in range(1, p)])
    for e, zero in ((sympy.sqrt(p) - g, True), (sympy.sqrt(p) + g, False), (sympy.sqrt(2 * p) - sympy.sqrt(2) * g, True)):
        N = oracle._cyclotomic_order(e)
        assert N is not None and oracle._cyclotomic_zero(e, N) is zero
    assert sign(sympy.sqrt(p) - g) == 0


def test_the_square_root_of_two_and_the_eighth_roots_of_unity():
    e = sympy.sqrt(6) - 4 * sympy.sin(pi / 4, evaluate=False) * sympy.cos(pi / 6, evaluate=False)
    assert oracle._cyclotomic_zero(e, oracle._cyclotomic_order(e)) is True
    assert oracle._cyclotomic_zero(sympy.sqrt(5) - 1, 4) is None  # 20 does not divide N = 4: out of scope


def test_beyond_the_degree_limit_is_undecidable_with_the_limit_named():
    e = S("cos(2*pi/211) - 2*cos(pi/211)**2 + 1")  # in the real subfield of Q(zeta_844): degree bound 210
    assert degree_bound(e) > limits.MAX_ALGEBRAIC_DEGREE
    with pytest.raises(SignUndecidable, match="MAX_ALGEBRAIC_DEGREE"):
        sign(e)
    assert sign(e + sympy.Rational(1, 10**10)) == 1  # a ball still decides what is not near 0


def test_degree_bound_counts_each_root_once_and_uses_the_real_subfield():
    r = sympy.sqrt(5)
    assert degree_bound(sympy.Mul(r, sympy.cos(pi / 7), evaluate=False) + r) <= 2 * 6
    assert degree_bound(sympy.cos(2 * pi / 7)) == 6
    assert degree_bound(sympy.I + sympy.sqrt(2)) == 4  # I is zeta_4: the degree is not 2


def test_coefficient_growth_in_the_reduction_is_bounded():
    c = sympy.cos(2 * pi / 61)
    q = sympy.Rational(1, 3)
    small = sympy.Add(((c - q) ** 100 + q) ** 100, -(((c - q) ** 100 + q) ** 100), evaluate=False)
    assert oracle._cyclotomic_zero(small, 244) is True
    huge = sympy.Add(((c - q) ** 1000 + q) ** 1000, -(((c - q) ** 1000 + q) ** 1000), evaluate=False)
    assert oracle._cyclotomic_zero(huge, 244) is None  # coefficients beyond MAX_ZERO_TEST_BITS: not computed
    s, why = oracle._algebraic_sign(huge)
    assert s is None and "nonzero" not in why and "MAX_ZERO_TEST_BITS" in why


def test_degree_bound_reads_the_tree_as_it_is():
    # an unevaluated x - x: re-evaluating it (xreplace) would drop the cube root and undercount the degree
    # of the field that the height bounds of its sub-expressions need
    x = (sympy.cos(2 * pi / 61) + sympy.cbrt(2) - sympy.Rational(1, 3)) ** 7
    assert degree_bound(sympy.Add(x, -x, evaluate=False)) == 180
