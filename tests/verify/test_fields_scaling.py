"""The scaled-to-rational path's ``scaling`` is checked, not only proved positive (issue 11, session 4 item 3).

The solver (core.algebraic.scale_to_rational) claims diag(rows) M diag(columns) is rational, decides that
rational matrix and maps its certificate back. The verifier proves each factor > 0 and each scaled entry
equal to a rational (a candidate read off an Arb ball, the difference proved 0 by the separation bound);
a scaling that does not make M rational is refused, as is a scaled-to-rational report without one.
``precision`` is the solver's record: listed as not evidence, and no value of it changes the verdict.
"""

import copy
import json
from fractions import Fraction
from pathlib import Path

import pytest

from symclosure.verify.fields import check_fields
from symclosure.verify.irrational import _rational_value, check_irrational_report
from symclosure.verify.rational import check_report

DATA = Path(__file__).parent / "data"
M55 = [["0", "1", "0"], ["-sqrt(3)/2", "-1/2", "0"], ["sqrt(3)/2", "-1/2", "0"]]


@pytest.fixture
def report():
    return json.loads((DATA / "irrational_eq55.report.json").read_text())


def test_the_honest_scaling_is_checked(report):
    r = check_report(M55, report)
    assert r.ok, r.problems
    assert "scaling: every factor > 0 and diag(rows) M diag(columns) rational, entry by entry (exact zero tests)" \
        in r.checked


@pytest.mark.parametrize("key, k, value, entry", [
    ("columns", 0, "sqrt(2)", "[1][0] = '-sqrt(6)'"),  # positive, but the scaled M is not rational
    ("columns", 0, "2*sqrt(3)/3 + 10**-40", "[1][0]"),  # within 1e-40 of a scaling that works: not rational
    ("rows", 0, "sqrt(2)", "[0][1] = 'sqrt(2)'"),
])
def test_a_positive_scaling_that_leaves_m_irrational_is_refused(report, key, k, value, entry):
    report["scaling"][key][k] = value
    r = check_report(M55, report)
    assert not r.ok
    assert r.problems[0].startswith(f"scaling: (diag(rows) M diag(columns)){entry}"), r.problems
    assert r.problems[0].endswith("is not proved rational (the scaled-to-rational path's claim)"), r.problems


def test_another_scaling_that_makes_m_rational_is_accepted(report):
    # the claim is "diag(r) M diag(c) is rational", which any positive multiple of a good scaling keeps
    report["scaling"] = {"rows": ["3", "6", "6"], "columns": ["2*sqrt(3)/7", "5", "1/9"]}
    r = check_report(M55, report)
    assert r.ok, r.problems


def test_a_nonpositive_factor_is_still_refused(report):
    report["scaling"]["columns"][0] = "-sqrt(3)/3"
    assert check_report(M55, report).problems == ("scaling.columns[0] is not proved > 0",)


def test_a_scaled_to_rational_report_without_its_scaling_is_refused(report):
    del report["scaling"]
    assert check_report(M55, report).problems == (
        "a scaled-to-rational report needs its scaling (the row and column factors it claims)",)
    assert check_fields({"verdict": "form-closed", "path": "scaled-to-rational", "scaling": None}, 3, 3) == \
        "a scaled-to-rational report needs its scaling (the row and column factors it claims)"


@pytest.mark.parametrize("precision", [None, 64, 4096])
def test_precision_is_a_record_that_never_changes_the_verdict(report, precision):
    report["precision"] = precision
    r = check_report(M55, report)
    assert r.ok, r.problems
    said = [c for c in r.checked if c.startswith("precision")]
    assert said == ([] if precision is None else [f"precision = {precision} bits: the solver's record of its balls, "
                                                  "not evidence (every claim above is proved at the checker's own "
                                                  "precision)"])
    forged = copy.deepcopy(report)
    forged["certificate"]["weights"] = ["1", "1", "2"]
    assert not check_report(M55, forged).ok  # a good precision does not make a bad certificate pass


def test_rational_values_are_proved_or_refused():
    import sympy

    pi = sympy.pi
    assert _rational_value(sympy.Mul(sympy.sqrt(3), sympy.sqrt(12), sympy.Rational(1, 4), evaluate=False)) == \
        Fraction(3, 2)
    # not evaluated by sympy: the candidate 1/2 comes from a ball, its difference is proved 0 by the separation bound
    assert _rational_value(sympy.cos(pi / 7) + sympy.cos(3 * pi / 7) + sympy.cos(5 * pi / 7)) == Fraction(1, 2)
    assert _rational_value(sympy.sqrt(2)) is None
    assert _rational_value(sympy.cos(pi / 7) + sympy.cos(3 * pi / 7) + sympy.cos(5 * pi / 7) + sympy.Rational(1, 10**50)
                           - sympy.Rational(1, 10**50) * sympy.sqrt(2)) is None
    assert _rational_value(pi) is None  # transcendental: never called rational


@pytest.mark.parametrize("basis", [{"any": ["thing", 10**9]}, [0, 1], []])
def test_basis_rows_of_a_rational_undetermined_certificate_are_refused(basis):
    # the rational checker does not use them (rank M comes from the free cone): a field neither checked nor refused
    report = json.loads((DATA / "eq47.report.json").read_text())
    matrix = [[str(x) for x in row] for row in json.loads((DATA.parents[2] / "derivations" / "matrices" /
                                                             "eq47.json").read_text())["M"]]
    assert check_report(matrix, report).ok
    report["certificate"]["basis_rows"] = basis
    assert check_report(matrix, report).problems == (
        "an undetermined certificate on the rational path has no basis_rows (it must be null)",)
