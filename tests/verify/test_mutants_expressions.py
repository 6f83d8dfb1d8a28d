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

from symclosure.verify.expressions import (MAX_DIGITS, MAX_EXPRESSION_CHARS, MAX_LITERAL_DIGITS, MAX_NESTING,
                                           MAX_PI_DENOMINATOR, MAX_POWER, MAX_ROOT_DIGITS, degree_bound, parse)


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


# -- the power screen (_screen) -----------------------------------------------------------------
def test_the_power_limit_at_its_boundary():
    # x__screen__mutmut_4 (>= MAX_POWER): an exponent of exactly MAX_POWER is read
    assert MAX_POWER == 10_000
    x = sympy.Symbol("x")
    assert parse("x**10000", {"x": x}, "w") == x**10_000
    assert parse("2**10000", {}, "w") == 2**10_000
    _refused("2**10001", "raises to a power beyond", "MAX_POWER = 10000")


def test_a_power_of_too_many_digits_is_refused_even_when_it_cancels():
    # x__screen__mutmut_9 (log / exponent), 16 (the exponent read as 15), 19 (> MAX_DIGITS): the
    # evaluated value is 0, so only the screen of the unevaluated power can refuse it; and the
    # message echoes the text (x__screen__mutmut_21)
    _refused("10**4000 - 10**4000", "'10**4000 - 10**4000' makes a number of more than MAX_DIGITS = 4000 digits")
    _refused("(10**2)**2000 - 10**4000", "makes a number of more than MAX_DIGITS")
    assert parse("10**3999 - 10**3999", {}, "w") == 0


# -- parse: what is read, and each refusal with its message ---------------------------------------
@pytest.mark.parametrize("value", [True, False, 1.5, None, [1], {"a": 1}])
def test_only_strings_and_integers_are_read(value):
    _refused(value, "is not an exact number or expression (a string)")


def test_integers_up_to_the_literal_limit():
    assert MAX_LITERAL_DIGITS == 1000
    assert parse(10**999, {}, "w") == 10**999 and parse(-7, {}, "w") == -7
    _refused(10**1000, "an integer literal of 1,001 digits", "MAX_LITERAL_DIGITS = 1,000")
    _refused(2**3329, "an integer literal of 1,003 digits")  # 3330 bits: still counted by its digits
    _refused(10**5000, "an integer of more than MAX_LITERAL_DIGITS = 1000 digits")  # never printed
    assert parse("1" * 1000, {}, "w") == int("1" * 1000)
    _refused("1" * 1001, "an integer literal of 1,001 digits")


def test_the_length_limit_at_its_boundary():
    assert MAX_EXPRESSION_CHARS == 20_000
    text = "+".join(["1" * 999] * 20) + " "
    assert len(text) == 20_000 and parse(text, {}, "w") == 20 * int("1" * 999)
    _refused(text + "1", "an expression of 20,001 characters", "MAX_EXPRESSION_CHARS = 20,000")


@pytest.mark.parametrize("text", ["", "   ", "1;2", "a__b", "x.__class__", "1 # 2", "'1'"])
def test_what_is_not_an_expression_is_refused(text):
    _refused(text, f"{text!r} is not an exact expression")


def test_the_nesting_limit_at_its_boundary():
    assert MAX_NESTING == 100
    assert parse("(" * 100 + "1" + ")" * 100, {}, "w") == 1
    assert parse("-" * 99 + "1", {}, "w") == -1
    _refused("(" * 101 + "1" + ")" * 101, "nests deeper than the verifier's limit MAX_NESTING = 100")
    _refused("-" * 100 + "1", "nests deeper")
    _refused("1" + " " * 100 + "+1", "nests deeper")


def test_decimal_exponents_up_to_the_literal_limit():
    assert parse("2e3", {}, "w") == 2000 and parse("2.5e-3", {}, "w") == sympy.Rational(1, 400)
    assert parse("1e1000", {}, "w") == 10**1000 and parse("1E-1000", {}, "w") == sympy.Rational(1, 10**1000)
    _refused("1e1001", "has a decimal exponent beyond the verifier's limit MAX_LITERAL_DIGITS = 1000")
    _refused("1e-1001", "has a decimal exponent beyond")


def test_names_are_the_given_symbols_and_functions_only():
    x = sympy.Symbol("x")
    assert parse("x**2 + sin(x)", {"x": x}, "w") == x**2 + sympy.sin(x)
    _refused("y + 1", "unknown name 'y' in 'y + 1'")
    with pytest.raises(ValueError, match="unknown name 'sin'"):
        parse("sin(1)", {}, "w", functions={"cos": sympy.cos})
    assert parse("cos(0)", {}, "w", functions={"cos": sympy.cos}) == 1
    assert parse("Rational(1, 3) + Integer(5)", {}, "w") == sympy.Rational(16, 3)


@pytest.mark.parametrize("text, message", [
    ("1,2", "'1,2' is not an expression"),
    ("sin", "'sin' is not an expression"),
    ("1+", "cannot read '1+'"),
    ("log(0)", "'log(0)' is not a finite number"),
    ("0**-1", "'0**-1' is not a finite number"),
    ("1/0", "'1/0' is not a finite number"),
    ("1" + "+1" * 9999, "is too long or too deeply nested to read"),
])
def test_what_cannot_be_read_is_refused_in_one_line(text, message):
    _refused(text, message)


def test_exact_decimals_and_xor():
    assert parse("1.5", {}, "w") == sympy.Rational(3, 2)
    assert parse("3^2", {}, "w") == 9
    assert parse("E**(1/2)", {}, "w") == sympy.exp(sympy.Rational(1, 2))


def test_a_power_of_zero_makes_no_digits():
    # x__log10__mutmut_19 (log10 of 0 taken as 1): 0**5000 is 0, not a number of 5000 digits
    assert parse("0**5000", {}, "w") == 0
    assert parse("(0*1)**9000 + 1", {}, "w") == 1


def test_one_to_a_negative_power_inside_a_root_is_one():
    # x__rational__mutmut_39 (b == 1 and e < 0 not evaluated): 1**-1 * 10**301 is 10**301, refused
    _root_refused("sqrt(1**-1*10**301)")
    assert parse("sqrt(1**-1*10**299)", {}, "w") == sympy.sqrt(10) * 10**149


def test_a_product_of_over_max_digits_digits_is_refused_after_evaluation():
    # x__digits__mutmut_6 (bits // 4): 10**4300 has 14,285 bits, estimated 4,761 digits, not 3,571
    _refused("10**3000*10**1300", "'10**3000*10**1300' makes a number of more than MAX_DIGITS = 4000 digits")
    _refused("1/(10**3000*10**1300)", "makes a number of more than MAX_DIGITS")


def test_irrational_and_symbolic_exponents_are_read():
    # x__screen__mutmut_24 (the root test asked of an exponent that is not rational)
    x = sympy.Symbol("x")
    assert parse("2**sqrt(2)", {}, "w") == 2 ** sympy.sqrt(2)
    assert parse("x**x + 2**x", {"x": x}, "w") == x**x + 2**x


def test_the_refusals_of_the_screen_quote_the_text():
    # x__screen__mutmut_35, 49 (the message echoes None)
    _refused("sqrt(10**301)", "'sqrt(10**301)' takes a root of a number of more than MAX_ROOT_DIGITS = 300 digits")
    _refused("cos(pi/(10**7 + 1))", "'cos(pi/(10**7 + 1))' holds an angle p*pi/q with q beyond")


@pytest.mark.parametrize("text", ["1 + pi/(10**7 + 1)", "pi/(10**7 + 1) + 1", "pi/(10**7 + 1)", "(pi/(10**7 + 1))**2"])
def test_a_multiple_of_pi_outside_a_function_is_no_angle(text):
    # x__screen__mutmut_36 (sums and products screened as angles): pi/10000001 is a number, not an angle
    value = parse(text, {}, "w")
    assert value.has(sympy.pi) and not value.has(sympy.cos)
