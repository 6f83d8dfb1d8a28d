"""The solver's reader refuses roots of huge index with the limit's name (adversarial finding F9, issue 11).

Ninety nested square roots are one root of index 2**90 once sympy evaluates them; Arb's ``root`` takes a
machine word, so such an entry used to end in an OverflowError (exit 70).
"""

import pytest

from symclosure import limits
from symclosure.errors import LimitError
from symclosure.exact.interval import enclose
from symclosure.exact.parse import parse_expression


@pytest.mark.parametrize("text", ["root(2, 10**30)", "sqrt(" * 90 + "2" + ")" * 90,
                                  f"root(3, {limits.MAX_ALGEBRAIC_DEGREE + 1})"])
def test_a_root_beyond_the_degree_limit_is_refused(text):
    with pytest.raises(LimitError, match=r"takes a root of index .*MAX_ALGEBRAIC_DEGREE"):
        parse_expression(text, "row 0, column 0")


def test_a_root_at_the_limit_is_read():
    e = parse_expression(f"root(3, {limits.MAX_ALGEBRAIC_DEGREE})", "row 0, column 0")
    assert e ** limits.MAX_ALGEBRAIC_DEGREE == 3


def test_an_enclosure_of_a_root_beyond_a_machine_word():
    import sympy

    ball = enclose(sympy.Pow(2, sympy.Rational(1, 2**90)), 128)
    assert ball.contains(1) is False and (ball - 1).contains(0) is False
    assert float(ball.mid()) == pytest.approx(1.0)
