"""Tests that kill the mutants of symclosure/verify/expressions.py that the other tests let survive (issue 11).

The verifier's expression reader refuses, before sympy evaluates anything, what would make sympy
factor or expand without bound. Each test pins one limit at its boundary (the last value accepted,
the first refused) and names the mutants it kills (``mutmut show NAME``); docs/mutation.rst gives
the kill rate and the equivalent mutants. All through the public :func:`parse` and
:func:`degree_bound`.
"""

from __future__ import annotations

import pytest
import sympy

from symclosure.verify.expressions import (MAX_DIGITS, MAX_PI_DENOMINATOR, MAX_ROOT_DIGITS, degree_bound,
                                           parse)


def _refused(text, *needles):
    with pytest.raises(ValueError) as exc:
        parse(text, {}, "w[0]")
    message = str(exc.value)
    assert message.startswith("w[0]: ") and "\n" not in message, message
    for needle in needles:
        assert needle in message, message
    return message


def _root_refused(text):
    return _refused(text, "takes a root of a number of more than", f"MAX_ROOT_DIGITS = {MAX_ROOT_DIGITS}")


# -- the root screen: the exact rational under a root, from +, *, integer powers (_rational, _digits) --
def test_a_root_of_a_power_beyond_the_root_limit_is_refused():
    # x__rational__mutmut_34, 35, 36 (integer powers not evaluated), 42 (b * e for b ** e)
    assert MAX_ROOT_DIGITS == 300
    _root_refused("sqrt(10**300)")  # 301 digits
    _root_refused("sqrt(10**301)")
    assert parse("sqrt(10**299)", {}, "w") == sympy.sqrt(10) * 10**149  # 300 digits: read


def test_a_root_of_a_product_is_screened_by_its_exact_value():
    # x__rational__mutmut_8 (a product not evaluated), 14 (a product summed)
    _root_refused("sqrt(10**150*10**151)")
    # x__rational__mutmut_26 (a product started at 2): 6*10**299 has 300 digits, 12*10**299 has 301
    assert parse("sqrt(6*10**299)", {}, "w") == sympy.sqrt(6) * sympy.sqrt(10) * 10**149


def test_a_root_of_a_sum_is_screened_by_its_exact_value():
    # x__rational__mutmut_13 (a sum multiplied), 15, 16, 17, 19 (a sum that raises), 20 (a sum started at 1)
    assert parse("sqrt(10**301 - 10**301 + 2)", {}, "w") == sympy.sqrt(2)
    assert parse("sqrt(10**300 - 1)", {}, "w") ** 2 == 10**300 - 1  # 300 nines: read
    _root_refused("sqrt(10**300 - 1 + 1)")


def test_a_root_of_a_quotient_is_screened_by_its_denominator():
    # x__rational__mutmut_37, 38 (negative powers not evaluated); _digits counts the denominator exactly
    _root_refused("sqrt(1/10**300)")
    _root_refused("sqrt(1/10**302)")
    assert parse("sqrt(1/(10**300 - 1))", {}, "w") ** 2 == sympy.Rational(1, 10**300 - 1)


def test_a_non_integer_power_inside_a_root_is_not_taken_for_a_rational():
    # x__rational__mutmut_30, 31: sqrt(2)*10**301 would be screened as 10**301 (sqrt(2)**0 = 1) and refused
    e = parse("sqrt(2**(1/2)*10**301)", {}, "w")
    assert sympy.expand(e**4) == 2 * 10**602


def test_zero_to_the_power_zero_inside_a_root_is_one():
    # x__rational__mutmut_40, 41 (0**0 not evaluated): 0**0 * 10**301 is 10**301, refused
    _root_refused("sqrt(0**0*10**301)")


def test_a_root_of_a_rational_over_4300_digits_is_refused_by_the_root_limit_not_by_str():
    # x__digits mutants that always call str(): Python refuses str() of an integer of over 4300 digits
    assert 4 * 1500 + 1 > 4300
    _root_refused("sqrt((10**3000*10**3000 + 1)/(10**3000*10**3000))")
    _root_refused("sqrt((10**3000*10**3000)/(10**3000*10**3000 + 1))")


def test_a_division_by_zero_inside_an_angle_is_not_finite():
    # x__rational__mutmut_39 (0**-1 computed: ZeroDivisionError, 'cannot read'): the value is refused as not finite
    _refused("cos(pi*0**-1)", "is not a finite number")


# -- the angle screen ---------------------------------------------------------------------------
def test_the_angle_denominator_limit_at_its_boundary():
    assert MAX_PI_DENOMINATOR == 10**7
    assert parse("cos(pi/10**7)", {}, "w") == sympy.cos(sympy.pi / 10**7)
    _refused("cos(pi/(10**7 + 1))", "MAX_PI_DENOMINATOR = 10,000,000")
    assert parse("cos(3*pi/(2*5000001))", {}, "w") == sympy.cos(sympy.pi / 3333334)


# -- degree_bound -------------------------------------------------------------------------------
def test_degree_bound_at_the_angle_limit():
    # x_degree_bound__mutmut_19 (>= the limit): q = MAX_PI_DENOMINATOR is still bounded, phi(4q)/2
    q = MAX_PI_DENOMINATOR
    assert degree_bound(sympy.cos(sympy.pi / q)) == int(sympy.totient(4 * q)) // 2 == 8_000_000
    assert degree_bound(sympy.cos(sympy.pi / (q + 1))) is None


def test_degree_bound_multiplies_the_degrees_of_its_atoms():
    # x_degree_bound__mutmut_34 (d = instead of d *=): two angles give 6 * 2, not the last one's degree
    c7, c9 = sympy.cos(sympy.pi / 7), sympy.cos(sympy.pi / 9)
    assert degree_bound(c7) == 6 and degree_bound(c9) == 6
    assert degree_bound(c7 * c9) == 36
    assert degree_bound(c7 + sympy.sqrt(2) + sympy.cbrt(3)) == 36


def test_degree_bound_of_a_tangent_is_the_full_cyclotomic_degree():
    # x_degree_bound__mutmut_42 (tan taken as cos): tan(pi/7) lies in Q(zeta_28), degree phi(28) = 12
    assert degree_bound(sympy.tan(sympy.pi / 7)) == 12
    assert degree_bound(sympy.cot(sympy.pi / 9)) == int(sympy.totient(36)) == 12
    assert degree_bound(sympy.sin(sympy.pi / 9)) == 6


def test_degree_bound_of_an_unevaluated_rational_angle():
    # x_degree_bound__mutmut_40 (max(2, ...)): cos(pi), left unevaluated, is -1: degree 1
    assert degree_bound(sympy.cos(sympy.pi, evaluate=False)) == 1
    assert degree_bound(sympy.Integer(5)) == 1


def test_a_number_of_max_digits_digits_is_read_and_one_more_is_refused():
    # a number of exactly MAX_DIGITS digits was refused: the bit count 3.32 * MAX_DIGITS is below
    # log2(10**3999) (13,284 bits); the digits are now counted
    assert MAX_DIGITS == 4000
    assert parse("10**3999", {}, "w") == 10**3999
    assert parse("10**3999 * 9 + (10**3999 - 1)", {}, "w") == 10**4000 - 1  # 4000 nines
    _refused("10**4000", f"MAX_DIGITS = {MAX_DIGITS}")
    _refused("10**3999 * 10", f"MAX_DIGITS = {MAX_DIGITS}")
    _refused("1/(10**3999 * 10)", f"MAX_DIGITS = {MAX_DIGITS}")
