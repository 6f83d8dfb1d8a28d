"""The one exact-value reader (symclosure.exact.parse): exact text, refusals, limits, start-up."""

import json
import subprocess
import sys
from decimal import Decimal
from fractions import Fraction

import pytest
import sympy

from symclosure import limits
from symclosure.errors import FloatInputError, InputError, LimitError, ShapeError, UnsupportedEntryError
from symclosure.exact.parse import (
    clip,
    exact_matrix,
    exact_value,
    is_rational_matrix,
    parse_exact,
    parse_expression,
    parse_real,
)

F = Fraction


@pytest.mark.parametrize("text, value", [
    ("3", F(3)), ("-7/2", F(-7, 2)), ("0.125", F(1, 8)), ("1e-3", F(1, 1000)), (" +4 / 6 ", F(2, 3)),
    ("2**10", F(1024)), ("(1/3)^2", F(1, 9)), ("cos(pi/3)", F(1, 2)),
])
def test_rational_text_is_read_exactly(text, value):
    assert parse_exact(text) == value


def test_json_decimals_are_exact():
    data = json.loads('{"M": [[0.1, -2.5e-3, 7]]}', parse_float=Decimal)
    assert exact_matrix(data["M"]) == ((F(1, 10), F(-1, 400), F(7)),)


def test_plain_numbers_do_not_import_sympy():
    code = ("import sys; from decimal import Decimal; from symclosure.exact.parse import exact_matrix, parse_exact; "
            "exact_matrix([['1', '-1/2', '0.125', Decimal('2.5'), 3]]); parse_exact('1e-3'); "
            "print('sympy' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "False"


def test_irrational_entries():
    assert parse_real("sqrt(3)/2") == sympy.sqrt(3) / 2
    assert exact_matrix([["sqrt(2)", 1]], irrational=True)[0][0] == sympy.sqrt(2)
    assert not is_rational_matrix(exact_matrix([["sqrt(2)", 1]], irrational=True))
    with pytest.raises(UnsupportedEntryError, match="irrational"):
        parse_exact("sqrt(2)")
    for bad in ("sqrt(-2)", "asin(2)"):
        with pytest.raises(InputError, match="real"):
            parse_real(bad)


def test_exact_value_is_the_one_reader():
    from symclosure.model import fourbar, quantities
    from symclosure.order2 import constraints

    assert constraints.exact_value is exact_value
    x = sympy.Symbol("x")
    for read in (exact_value, lambda v, w: fourbar.exact_value(v, w), quantities.exact_expr):
        assert read("0.1", "v") == sympy.Rational(1, 10)
        assert read("sqrt(2)", "v") == sympy.sqrt(2)
        with pytest.raises(FloatInputError, match="Fraction\\(1, 2\\)"):
            read(0.5, "v")
    assert quantities.exact_expr("l + 1", "v", {"l": x}) == x + 1
    with pytest.raises(InputError, match="free symbols"):
        exact_value(x, "v")
    assert exact_value(x + 1, "v", symbolic=True) == x + 1


@pytest.mark.parametrize("value, needle", [
    (0.1, "float"), (True, "boolean"), ("", "empty"), ("1/0", "divides by zero"), ("nan", "not finite"),
    ("x", "unknown name 'x'"), ("__import__('os')", "not an exact number"), ("5!", "not an exact number"),
    (sympy.Float(1.5), "Float"), ([1], "expected an int"), ("zoo", "unknown name"), ("1/(1-1)", "not finite"),
])
def test_bad_entries_are_refused_in_one_line(value, needle):
    with pytest.raises((InputError, FloatInputError)) as exc:
        parse_real(value, "m.json: row 0, column 0")
    assert needle in str(exc.value) and "\n" not in str(exc.value)


@pytest.mark.parametrize("text, limit", [
    ("-" * 2000 + "1", "MAX_NESTING"),
    ("(" * 500 + "1" + ")" * 500, "MAX_NESTING"),
    ("+".join(["1"] * 20000), "MAX_ENTRY_CHARS"),
    ("+".join(["1"] * 2000), "MAX_OPERATORS"),
    ("7" * 5000, "MAX_DIGITS"),
    ("7" * 5000 + "/3", "MAX_DIGITS"),
    ("1e10000", "MAX_DIGITS"),
    ("1e-9999", "MAX_DIGITS"),
    ("sin(10**5000)", "MAX_DIGITS"),
    ("sqrt(10**4000+1)", "MAX_DIGITS"),
    ("10**600*10**600", "MAX_DIGITS"),
    ("2**100000", "MAX_EXPONENT"),
    ("10**10**10", "MAX_EXPONENT"),
    ("1e99999", "MAX_EXPONENT"),
])
def test_hostile_numbers_are_refused_naming_the_limit(text, limit):
    with pytest.raises(InputError) as exc:
        parse_real(text, "f.json: weights[0]")
    msg = str(exc.value)
    assert f"symclosure.limits.{limit}" in msg and hasattr(limits, limit), msg
    assert len(msg) < 300 and "\n" not in msg  # a huge entry is never echoed in full


def test_numbers_just_inside_the_limits_are_read():
    n = int("7" * limits.MAX_DIGITS)
    assert parse_exact("7" * limits.MAX_DIGITS) == n
    assert parse_exact("-" * 3 + "1") == -1
    assert parse_real("sqrt(10**400+1)") == sympy.sqrt(sympy.Integer(10) ** 400 + 1)


def test_empty_expression_is_an_input_error():
    for text in ("", "   "):
        with pytest.raises(InputError, match="empty expression"):
            parse_expression(text, "f.toml: constraint[0].phi")


def test_clip():
    assert clip("abc") == "'abc'"
    shown = clip("9" * 5000)
    assert len(shown) < 110 and "5,000 characters" in shown


def test_exact_matrix_shapes():
    with pytest.raises(ShapeError, match="no rows"):
        exact_matrix([])
    with pytest.raises(ShapeError, match="expected 2"):
        exact_matrix([[1, 2], [3]])
    assert exact_matrix(sympy.Matrix([[1, sympy.Rational(1, 2)]])) == ((F(1), F(1, 2)),)
