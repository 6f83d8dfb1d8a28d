"""The independent checker rejects every tampered certificate."""

import copy

import pytest

from symclosure import certify, check_report
from symclosure.verify.rational import VERDICTS

EQ41 = [[1, -1, 0], [-1, 0, 1], [0, 1, 0], [0, 0, -1]]
EQ47 = [[1, -1, 0], [-1, 0, 1], [0, 1, -1]]
NFC = [[1, 0], [0, 1], [1, 1]]
PARTIAL = [[1, 0, 0], [-1, 0, 0], [0, 1, 0]]


def _strings(M):
    return [[str(x) for x in row] for row in M]


def _report(M):
    return certify(M).to_json()


def test_checker_module_imports_nothing_from_the_solver():
    import symclosure.verify.rational as checker

    source = open(checker.__file__, encoding="utf-8").read()
    imports = [line.strip() for line in source.splitlines() if line.strip().startswith(("import ", "from "))]
    assert list(dict.fromkeys(imports)) == [  # FLINT is imported where it is first used, in several functions
        "from __future__ import annotations", "import operator", "import re", "import sys",
        "from decimal import Decimal", "from fractions import Fraction",
        "from symclosure.verify.fields import check_fields",
        "from symclosure.verify.inputs import MAX_ENTRY_CHARS, echo",
        "from symclosure.verify.result import CheckResult",
        "import flint",
        "from symclosure.verify.irrational import check_irrational_report",
    ]


def test_irrational_checker_shares_no_code_with_the_solver():
    import symclosure.verify.irrational as checker

    source = open(checker.__file__, encoding="utf-8").read()
    imports = [line.strip() for line in source.splitlines() if line.strip().startswith(("import ", "from "))]
    solver = ("closure", "algebraic", "interval", "cone", "linalg", "propose", "numbers", "certificate")
    local = [line.split()[1] for line in imports if line.split()[1].startswith((".", "symclosure"))]
    assert all(m.startswith("symclosure.verify.") for m in local)  # the verifier's own modules only
    assert not [m for m in local if m.rsplit(".", 1)[-1] in solver]


@pytest.mark.parametrize("M", [EQ41, EQ47, NFC, PARTIAL])
def test_genuine_reports_pass(M):
    assert check_report(_strings(M), _report(M)).ok


def _tampered(M, edit):
    report = copy.deepcopy(_report(M))
    edit(report)
    return check_report(_strings(M), report)


@pytest.mark.parametrize(
    "M, edit, problem",
    [
        (NFC, lambda r: r["certificate"].update(motion=["-1", "1"]), "M motion is not > 0"),
        (NFC, lambda r: r["certificate"].update(motion=["1"]), "motion has 1 entries"),
        (NFC, lambda r: r.update(equality_rows=[0]), "no equality rows"),
        (EQ41, lambda r: r["certificate"].update(weights=["1", "1", "1", "0"]), "weights are not > 0"),
        (EQ41, lambda r: r["certificate"].update(weights=["2", "1", "1", "1"]), "weights^T M is not zero"),
        (EQ41, lambda r: r["certificate"].update(basis_rows=[0, 1, 1]), "3 distinct rows"),
        (EQ41, lambda r: r.update(verdict="not-form-closed"), "certificate has no weights"),
        (EQ47, lambda r: r.update(verdict="form-closed", certificate={"weights": ["1", "1", "1"], "basis_rows": [0, 1, 2]}),
         "has no free cone"),
        (EQ47, lambda r: r["certificate"].update(motion=["0", "0", "0"]), "motion must be nonzero"),
        (EQ47, lambda r: r["certificate"].update(weights=["0", "0", "0"]), "not all zero"),
        (EQ47, lambda r: r["free_cone"].update(lineality=[]), "not a basis of ker M"),
        (EQ47, lambda r: r["free_cone"].update(lineality=[["1", "1", "0"]]), "not in ker M"),
        (PARTIAL, lambda r: r.update(equality_rows=[0, 1, 2]), "support of the weights"),
        (PARTIAL, lambda r: r["free_cone"].update(rays=[["0", "-1", "0"]]), "not a nonzero vector of C"),
        (PARTIAL, lambda r: r["certificate"].update(motion=["0", "0", "1"]), "not strict off the equality rows"),
        (PARTIAL, lambda r: r.update(verdict="maybe"), "unknown verdict"),
        (PARTIAL, lambda r: r.update(g=4), "g = 4"),
        (PARTIAL, lambda r: r["certificate"].update(motion=["0.5", "x", "1"]), "is not an exact rational"),
        (PARTIAL, lambda r: r["certificate"].update(motion=[0.5, 1, 1]), "is not an exact number"),
        (PARTIAL, lambda r: r["certificate"].update(motion=["1e999999999", "1", "1"]), "exponent beyond"),
        (PARTIAL, lambda r: r.update(path={}), "unknown path"),
        (PARTIAL, lambda r: r.update(equality_rows=[True, 1]), "equality_rows must be"),
        (EQ41, lambda r: r["certificate"].update(basis_rows=[[0], [1], [2]]), "basis_rows must be a list of row indices"),
    ],
)
def test_tampered_reports_fail_with_a_reason(M, edit, problem):
    result = _tampered(M, edit)
    assert not result.ok
    assert problem in result.problems[0]


def test_verdict_names_match_the_contract():
    assert VERDICTS == ("not-form-closed", "form-closed", "undetermined")


def test_json_decimal_numbers_are_read_exactly_by_the_checker():
    from decimal import Decimal

    report = _report(NFC)
    report["certificate"]["motion"] = [Decimal("1.0"), Decimal("0.5")]
    assert check_report(_strings(NFC), report).ok


def test_an_undecided_report_claims_nothing_to_check():
    result = check_report([["1"]], {"answer": "undecided", "verdict": None, "reason": "r", "path": "interval"})
    assert not result.ok and "nothing to check" in result.problems[0]
