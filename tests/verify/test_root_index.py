"""Roots of huge index are refused by the verifier's reader, not passed to Arb (adversarial finding F9, issue 11).

``arb.root`` takes a machine-word index, so ``root(2, 10**30)`` or ninety nested square roots (one root of index
2**90 once sympy evaluates it) used to end in an OverflowError (exit 70).
"""

import json
from pathlib import Path

import pytest

from symclosure.verify.expressions import MAX_ALGEBRAIC_DEGREE, parse
from symclosure.verify.irrational import check_irrational_report

DATA = Path(__file__).parent / "data"


@pytest.mark.parametrize("text", ["root(2, 10**30)", "sqrt(" * 90 + "2" + ")" * 90, f"root(3, {MAX_ALGEBRAIC_DEGREE + 1})"])
def test_a_root_beyond_the_degree_limit_is_refused(text):
    with pytest.raises(ValueError, match="takes a root of index .* MAX_ALGEBRAIC_DEGREE = 256"):
        parse(text, {}, "M[0][1]")


def test_a_root_at_the_limit_is_read():
    e = parse(f"root(3, {MAX_ALGEBRAIC_DEGREE})", {}, "M[0][1]")
    assert e ** MAX_ALGEBRAIC_DEGREE == 3


def test_the_irrational_checker_refuses_the_report_in_one_line():
    r = json.loads((DATA / "eq55_irrational.report.json").read_text())
    r["M"][0][1] = "root(2, 10**30)"
    res = check_irrational_report(r["M"], r)
    assert not res.ok
    assert "MAX_ALGEBRAIC_DEGREE" in res.problems[0] and "\n" not in res.problems[0]
    assert "1000000000000000000000000000000" not in res.problems[0]
