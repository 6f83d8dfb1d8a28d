"""Tests that kill the mutants of symclosure/verify/margin.py, the independent check of a margin (issue 11).

Each test names the mutants it was written from (``mutmut show NAME``) and asserts a verdict or a
message; docs/mutation.rst gives the kill rate and the equivalent mutants. The reports are written by
hand (docs/margins.rst: eq. 36-38 and the LP duality of the margin), never by the solver.
"""

from __future__ import annotations

import copy

import pytest
import sympy

from symclosure.verify import margin
from symclosure.verify.margin import check_margin

# Form-closed eq. 41 (tests/verify/test_margin.py): lambda = 1/4 each; dual w = 0, s = 1/4.
FC = {
    "kind": "margin", "value": "1/4", "verdict": "form-closed", "problem": "weights",
    "matrix": [["1", "-1", "0"], ["-1", "0", "1"], ["0", "1", "0"], ["0", "0", "-1"]],
    "primal": {"weights": ["1/4", "1/4", "1/4", "1/4"], "t": "1/4"}, "dual": {"motion": ["0", "0", "0"], "s": "1/4"},
}
# The tripod of unit normals at 120 degrees (tests/verify/test_margin.py ALG).
ALG = {
    "kind": "margin", "field": "algebraic", "value": "3/4 - sqrt(3)/4", "verdict": "form-closed", "problem": "weights",
    "matrix": [["1", "0"], ["-1/2", "sqrt(3)/2"], ["-1/2", "-sqrt(3)/2"]],
    "primal": {"weights": ["-1/2 + sqrt(3)/2", "3/4 - sqrt(3)/4", "3/4 - sqrt(3)/4"], "t": "3/4 - sqrt(3)/4"},
    "dual": {"motion": ["-3/4 + sqrt(3)/4", "1/2"], "s": "3/4 - sqrt(3)/4"},
}


def _with(report, path, value):
    out = copy.deepcopy(report)
    node = out
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value
    return out


def _fails(report, message):
    r = check_margin(report)
    assert not r.ok and len(r.problems) == 1 and "\n" not in r.problems[0], r
    assert r.problems[0] == message or r.problems[0].startswith(message), r.problems[0]
    return r


# -- the algebraic names ------------------------------------------------------------------------------
def test_the_algebraic_whitelist_is_exactly_its_eight_names(monkeypatch):
    # x__algebraic_names__mutmut_1..18: the table is filled once per process, so a test must rebuild it
    assert margin._algebraic_names() == {
        "sqrt": sympy.sqrt, "cbrt": sympy.cbrt, "root": sympy.root, "pi": sympy.pi, "sin": sympy.sin,
        "cos": sympy.cos, "Rational": sympy.Rational, "Integer": sympy.Integer}
    monkeypatch.setattr(margin, "_ALGEBRAIC_NAMES", {})
    report = _with(ALG, ("matrix", 0), ["cbrt(8)*sin(pi/2)**2", "root(16, 4)*cos(pi/2) - Integer(0)"])
    report = _with(report, ("matrix", 1, 0), "Rational(-1, 2)")
    r = check_margin(report)
    assert r.ok, r.problems
    assert margin._ALGEBRAIC_NAMES == margin._algebraic_names()


# -- rank of an algebraic M whose basis rows the verifier chooses --------------------------------------
def test_an_entry_too_large_for_a_float_cannot_choose_the_basis_rows():
    # xǁ_Algebraicsǁpivot_rows__mutmut_9, 15..18: row 0 = (10**400, 0) normalises to (1, 0), so every other
    # check passes, but the float midpoints that choose the rows overflow
    report = _with(ALG, ("matrix", 0, 0), "10**400")
    _fails(report, "rank: an entry of M is too large to choose basis rows from; the report names no basis_rows")
    assert check_margin({**report, "basis_rows": [0, 1]}).ok  # named rows need no float choice


# -- reading algebraic entries: each refusal names the entry and quotes it -------------------------------
@pytest.mark.parametrize("entry, message", [
    (None, 'matrix row 0[0]: None is not an exact number written as a string such as "sqrt(3)/2"'),
    (True, 'matrix row 0[0]: True is not an exact number written as a string such as "sqrt(3)/2"'),
    (1.5, 'matrix row 0[0]: 1.5 is not an exact number written as a string such as "sqrt(3)/2"'),
    ("exp(1)", "matrix row 0[0]: unknown name 'exp' in 'exp(1)'"),
    ("sqrt(-3)", "matrix row 0[0]: 'sqrt(-3)' is not evidently real"),
    ("2**(1/128)*3**(1/3)", "matrix row 0[0]: '2**(1/128)*3**(1/3)' is not an algebraic number of degree at most "
                            "MAX_ALGEBRAIC_DEGREE = 256"),  # degree 384
])
def test_algebraic_entries_refused_by_name(entry, message):
    # xǁ_Algebraicsǁread__mutmut_2, 4, 5, 9, 21, 28
    _fails(_with(ALG, ("matrix", 0, 0), entry), message)


def test_the_degree_limit_at_its_boundary():
    # xǁ_Algebraicsǁread__mutmut_26 and xǁ_Algebraicsǁsign__mutmut_10, 12..15: 2**(1/256) has degree 256,
    # so it is read, and the sum of the weights, of degree 256, has its sign proved: the sum is not 1
    report = {**FC, "field": "algebraic"}
    r = _fails(_with(report, ("primal", "weights", 0), "2**(1/256)"), "primal: the weights sum to ")
    assert r.problems[0].endswith(", not 1")
    # with sqrt(3) beside it, the sum has degree 512: its sign is refused, naming the number
    r = _fails(_with(ALG, ("primal", "weights", 0), "2**(1/256)"), "the sign of ")
    assert "2**(1/256)" in r.problems[0] and "sqrt(3)" in r.problems[0]
    assert r.problems[0].endswith(" needs an algebraic number of degree at most MAX_ALGEBRAIC_DEGREE = 256")


def test_algebraic_numbers_are_shown_in_messages():
    # xǁ_Algebraicsǁshow__mutmut_2
    _fails(_with(ALG, ("value",), "1/4"), "value 1/4 is not the proved optimum 3/4 - sqrt(3)/4")


# Four rows, g = 2, rows 0 and 1 parallel (normalised both (1, 0)); the tripod's weight of row 0 split in two.
# lambda = ((sqrt(3) - 1)/4, same, (3 - sqrt(3))/4, same), t = (sqrt(3) - 1)/4; dual w = ((3 - sqrt(3))/4, 0),
# s = t: z = (w_1 + t, w_1 + t, 0, 0), sum 1. Rank 2, but not from rows 0 and 1.
PARALLEL = {
    "kind": "margin", "field": "algebraic", "value": "sqrt(3)/4 - 1/4", "verdict": "form-closed", "problem": "weights",
    "matrix": [["1", "0"], ["2", "0"], ["-1/2", "sqrt(3)/2"], ["-1/2", "-sqrt(3)/2"]],
    "primal": {"weights": ["sqrt(3)/4 - 1/4", "sqrt(3)/4 - 1/4", "3/4 - sqrt(3)/4", "3/4 - sqrt(3)/4"],
               "t": "sqrt(3)/4 - 1/4"},
    "dual": {"motion": ["3/4 - sqrt(3)/4", "0"], "s": "sqrt(3)/4 - 1/4"},
}


def test_the_verifier_chooses_independent_rows_not_the_first_g():
    # xǁ_Algebraicsǁpivot_rows__mutmut_23 (the pivot columns, 0..g-1, taken as the rows)
    r = check_margin(PARALLEL)
    assert r.ok, r.problems
    rank = [c for c in r.checked if c.startswith("rank M = g = 2: the minor of rows ")]
    assert len(rank) == 1 and "(chosen by the verifier)" in rank[0] and "rows [0, 1]" not in rank[0]
    _fails({**PARALLEL, "basis_rows": [0, 1]}, "rank: the minor of rows [0, 1] (named by the report) is not proved "
                                                "nonzero, so rank M = g = 2 is not proved (eq. 37)")
    rational = {**PARALLEL, "field": "rational", "matrix": [["1", "0"], ["2", "0"], ["-1", "1"], ["-1", "-1"]],
                "primal": {"weights": ["1/4"] * 4, "t": "1/4"}, "dual": {"motion": ["0", "0"], "s": "1/4"},
                "value": "1/4"}
    r = check_margin(rational)
    assert r.ok, r.problems
    assert "rank M = g = 2: the minor of rows [0, 2] (chosen by the verifier) is nonzero" in r.checked
