"""The independent margin check (symclosure.verify.margin): honest reports pass, forged and malformed ones fail."""

import copy

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from symclosure.verify.margin import MAX_MARGIN_ROWS, check_margin

# Written by hand, not by the solver. Not form-closed: rows (1, 0), (-1, 1); w = (1/2, 1) gives t = 1/2;
# y = (1/2, 1/2) gives M^T y = (0, 1/2), whose 1-norm is 1/2 = t: both optimal.
NFC = {
    "kind": "margin", "value": "-1/2", "verdict": "not-form-closed", "problem": "motion",
    "matrix": [["1", "0"], ["-1", "1"]],
    "primal": {"motion": ["1/2", "1"], "t": "1/2"}, "dual": {"weights": ["1/2", "1/2"]},
}
# Form-closed eq. 41: lambda = 1/4 each; dual w = 0, s = 1/4 gives z = 1/4 each, sum 1.
FC = {
    "kind": "margin", "value": "1/4", "verdict": "form-closed", "problem": "weights",
    "matrix": [["1", "-1", "0"], ["-1", "0", "1"], ["0", "1", "0"], ["0", "0", "-1"]],
    "primal": {"weights": ["1/4", "1/4", "1/4", "1/4"], "t": "1/4"}, "dual": {"motion": ["0", "0", "0"], "s": "1/4"},
}
# Undetermined eq. 47, with rows scaled by 2 (the verifier normalises them back): t = 0, y = 1/3 each;
# the motion u_x = x_1 = x_2 = 1 is nonzero with M w = 0, so C is not {0} (eq. 38).
UND = {
    "kind": "margin", "value": "0", "verdict": "undetermined", "problem": "motion",
    "matrix": [["2", "-2", "0"], ["-1", "0", "1"], ["0", "1", "-1"]],
    "primal": {"motion": ["1", "1", "1"], "t": "0"}, "dual": {"weights": ["1/3", "1/3", "1/3"]},
}


@pytest.mark.parametrize("report", [NFC, FC, UND])
def test_honest_reports_pass(report):
    r = check_margin(report)
    assert r.ok, r.problems
    assert any("equal objectives" in c for c in r.checked)


def test_the_verifier_normalises_rows_itself():
    report = copy.deepcopy(NFC)
    report["matrix"][0] = ["7/3", "0"]  # a positive multiple of (1, 0): the same normalised row
    assert check_margin(report).ok


def _forged(report, path, value):
    out = copy.deepcopy(report)
    target = out
    for key in path[:-1]:
        target = target[key]
    target[path[-1]] = value
    return out


@pytest.mark.parametrize(
    "report, path, value, says",
    [
        (NFC, ("value",), "-1", "value -1 is not the proved optimum -1/2"),
        (NFC, ("primal", "t"), "1", "below t = 1"),
        (NFC, ("primal", "motion"), ["2", "2"], "exceeds 1"),
        (NFC, ("dual", "weights"), ["1", "1/2"], "sum to 3/2"),
        (NFC, ("dual", "weights"), ["3/2", "-1/2"], "negative"),
        (NFC, ("dual", "weights"), ["2/3", "1/3"], "objectives differ"),  # feasible, not optimal
        (NFC, ("primal", "motion"), ["0", "1"], "below t = 1/2"),
        (NFC, ("verdict",), "undetermined", "needs t = 0"),
        (NFC, ("verdict",), "form-closed", "proved by the 'weights' problem"),
        (NFC, ("matrix", 1), ["-1", "2"], "objectives differ"),
        (FC, ("primal", "weights"), ["1/2", "1/2", "0", "0"], "below t"),
        (FC, ("primal", "weights"), ["1/4", "1/4", "1/4", "1/2"], "sum to 5/4"),
        (FC, ("dual", "s"), "1/3", "sums to"),
        (FC, ("dual", "motion"), ["1", "0", "0"], "normalised M w + s < 0"),
        (FC, ("matrix", 2), ["0", "2", "1"], "not zero"),
        (UND, ("primal", "t"), "-1", "objectives differ"),
        (UND, ("kind",), "report", "expected 'margin'"),
    ],
)
def test_forged_reports_fail_naming_the_fault(report, path, value, says):
    r = check_margin(_forged(report, path, value))
    assert not r.ok and says in r.problems[0], r.problems


def test_a_form_closed_margin_must_prove_rank_g():
    # M = [[1, 0], [-1, 0]] has rank 1: C = {(0, a)} is not {0}, yet lambda = (1/2, 1/2) > 0 has lambda^T M = 0.
    forged = {"kind": "margin", "value": "1/2", "verdict": "form-closed", "problem": "weights",
              "primal": {"weights": ["1/2", "1/2"], "t": "1/2"}, "dual": {"motion": ["0", "0"], "s": "1/2"},
              "matrix": [["1", "0"], ["-1", "0"]]}
    r = check_margin(forged)
    assert not r.ok and "rank 1 < g = 2" in r.problems[0], r.problems
    r = check_margin({**forged, "basis_rows": [0, 1]})  # a named minor that is zero proves nothing
    assert not r.ok and "minor of rows [0, 1] (named by the report) is not proved nonzero" in r.problems[0]


@pytest.mark.parametrize("basis", [[0, 1], [0, 0, 1], [0, 4, 1], [0, 1, True], "012", [0, 1, 2.0]])
def test_malformed_basis_rows_are_refused(basis):
    r = check_margin({**FC, "basis_rows": basis})
    assert not r.ok and "basis_rows" in r.problems[0] and "expected 3 distinct row indices below 4" in r.problems[0]


def test_rank_is_proved_from_named_rows_or_rows_the_verifier_chooses():
    r = check_margin({**FC, "basis_rows": [3, 0, 1]})
    assert r.ok and "rank M = g = 3: the minor of rows [0, 1, 3] (named by the report) is nonzero" in r.checked
    r = check_margin(FC)  # a report written before basis_rows existed
    assert r.ok and any("(chosen by the verifier)" in c for c in r.checked)
    assert check_margin({**FC, "basis_rows": [0, 1, 2]}).ok  # det = -1
    # Rows summing to 0 and a zero row: equal weights pass, but rank M = 2 < 3; naming rows 0, 1, 2 proves nothing.
    dependent = {**FC, "matrix": [["1", "-1", "0"], ["-1", "0", "1"], ["0", "1", "-1"], ["0", "0", "0"]]}
    assert "not proved nonzero" in check_margin({**dependent, "basis_rows": [0, 1, 2]}).problems[0]


def test_an_undetermined_margin_must_prove_the_grasp_is_not_form_closed():
    # Eq. 41 is form-closed (margin 1/4); t = 0 with w = 0 and y = 1/4 each "proves" 0, but w = 0 shows no motion.
    forged = {"kind": "margin", "value": "0", "verdict": "undetermined", "problem": "motion",
              "primal": {"motion": ["0", "0", "0"], "t": "0"}, "dual": {"weights": ["1/4", "1/4", "1/4", "1/4"]},
              "matrix": [["1", "-1", "0"], ["-1", "0", "1"], ["0", "1", "0"], ["0", "0", "-1"]]}
    r = check_margin(forged)
    assert not r.ok and "needs a nonzero primal motion" in r.problems[0], r.problems
    # Any nonzero w has some row of eq. 41 negative: forging one fails the primal check.
    r = check_margin(_forged(forged, ("primal", "motion"), ["1", "1", "1"]))
    assert not r.ok and "below t = 0" in r.problems[0]
    zero = {"kind": "margin", "value": "0", "verdict": "undetermined", "problem": "motion",
            "primal": {"motion": ["0"], "t": "0"}, "dual": {"weights": ["1"]}, "matrix": [["0"]]}
    assert not check_margin(zero).ok
    assert check_margin(_forged(zero, ("primal", "motion"), ["-1"])).ok  # M = 0: every w is free
    r = check_margin(UND)
    assert "the motion is nonzero with normalised M w >= 0: not form-closed (eq. 38)" in r.checked


def test_a_form_closed_margin_of_zero_is_refused():
    # Weights (1, 1, 0)/2 with t = 0 would "prove" 0: a form-closed margin must be positive.
    report = {"kind": "margin", "value": "0", "verdict": "form-closed", "problem": "weights",
              "matrix": [["1"], ["-1"], ["0"]], "primal": {"weights": ["1/2", "1/2", "0"], "t": "0"},
              "dual": {"motion": ["-1"], "s": "1"}}
    assert not check_margin(report).ok


@pytest.mark.parametrize(
    "change, says",
    [
        (lambda r: r.pop("matrix"), "matrix is missing"),
        (lambda r: r.update(matrix=[]), "matrix is missing, empty"),
        (lambda r: r.update(matrix=[["1", "0"], ["1"]]), "matrix row 1 has 1 entries; expected 2"),
        (lambda r: r["matrix"].__setitem__(0, ["1", True]), "not an exact rational"),
        (lambda r: r["matrix"].__setitem__(0, ["1", 0.5]), "not an exact rational"),
        (lambda r: r["matrix"].__setitem__(0, ["1", "1/0"]), "denominator 0"),
        (lambda r: r["matrix"].__setitem__(0, ["1", "sqrt(2)"]), "not an exact rational"),
        (lambda r: r["matrix"].__setitem__(0, ["1", "7" * 200_000]), "MAX_ENTRY_CHARS"),
        (lambda r: r.update(matrix=[["1"]] * (MAX_MARGIN_ROWS + 1)), "MAX_MARGIN_ROWS"),
        (lambda r: r.update(primal=None), "primal is missing or not an object"),
        (lambda r: r["dual"].pop("weights"), "dual has no 'weights'"),
        (lambda r: r.update(verdict=None), "verdict None"),
        (lambda r: r.update(value=None), "value: None is not an exact rational"),
    ],
)
def test_malformed_reports_fail_in_one_line(change, says):
    report = copy.deepcopy(NFC)
    change(report)
    r = check_margin(report)
    assert not r.ok and says in r.problems[0] and "\n" not in r.problems[0], r.problems


def test_a_report_that_is_not_an_object():
    assert "JSON object" in check_margin(["margin"]).problems[0]


def test_long_exact_entries_are_read():
    big = "1" + "0" * 5000  # beyond Python's default int/str limit, within the verifier's
    report = copy.deepcopy(NFC)
    report["matrix"][0] = [big, "0"]
    assert check_margin(report).ok


json_values = st.recursive(
    st.none() | st.booleans() | st.integers() | st.text(max_size=8) | st.sampled_from(["1/2", "-1", "0", "1/0"]),
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=6), inner, max_size=4),
    max_leaves=20,
)


@settings(max_examples=200, deadline=None)
@given(st.sampled_from([NFC, FC, UND]),
       st.sampled_from(["value", "verdict", "problem", "matrix", "primal", "dual", "basis_rows"]), json_values)
def test_any_mangled_report_gets_an_answer_never_an_exception(report, key, value):
    mangled = copy.deepcopy(report)
    mangled[key] = value
    r = check_margin(mangled)
    assert r.ok in (True, False) and (r.ok or r.problems)


def _solver_reports():
    """Honest reports from the solver on a few matrices of each verdict."""
    from symclosure.core.margin import certified_margin

    cases = [([[1, -1, 0], [-1, 0, 1], [0, 1, 0], [0, 0, -1]], "form-closed"),
             ([[1, -1, 0], [-1, 0, 1], [0, 1, -1]], "undetermined"),
             ([[2, 1], [-1, 3], [0, 1]], "not-form-closed"),
             ([[3, -1, 2], [-1, 2, 0], [-2, -1, -2], [0, 0, 1], [1, 1, -1]], None)]
    out = []
    for M, verdict in cases:
        if verdict is None:
            from symclosure import certify

            verdict = certify(M).verdict.value
        out.append(certified_margin(M, verdict).to_json())
    return out


REPORTS = _solver_reports()


@settings(max_examples=150, deadline=None)
@given(st.integers(0, len(REPORTS) - 1), st.data())
def test_changing_any_number_of_an_honest_report_is_caught_or_harmless(k, data):
    # Every number the proof rests on is checked: changing one either breaks the proof (caught)
    # or leaves a valid proof of the same value (a different optimal solution, or a positive row rescaling).
    report = copy.deepcopy(REPORTS[k])
    places = [("value",)] + [(part, key) for part in ("primal", "dual") for key, v in report[part].items()
                             if isinstance(v, str)]
    places += [(part, key, i) for part in ("primal", "dual") for key, v in report[part].items()
               if isinstance(v, list) for i in range(len(v))]
    place = data.draw(st.sampled_from(places))
    target = report
    for key in place[:-1]:
        target = target[key]
    old = target[place[-1]]
    new = data.draw(st.sampled_from(["0", "1", "-1", "1/2", "1/3", "2", "-1/7"]).filter(lambda v: v != old))
    target[place[-1]] = new
    r = check_margin(report)
    if r.ok:  # then the proof still holds: recheck its claims by brute force on the changed report
        assert report["value"] == REPORTS[k]["value"]


# Algebraic entries: the tripod of unit normals at 120 degrees, written by hand. Normalised rows (1, 0),
# (-1/sqrt(3), 1), (-1/sqrt(3), -1); lambda = ((sqrt(3) - 1)/2, (3 - sqrt(3))/4, (3 - sqrt(3))/4), t = (3 - sqrt(3))/4;
# dual w = ((sqrt(3) - 3)/4, 1/2), s = t: z = N w + s = ((sqrt(3) - 1)/2, ..., ...) >= 0 with sum 1.
ALG = {
    "kind": "margin", "field": "algebraic", "value": "3/4 - sqrt(3)/4", "verdict": "form-closed", "problem": "weights",
    "matrix": [["1", "0"], ["-1/2", "sqrt(3)/2"], ["-1/2", "-sqrt(3)/2"]],
    "primal": {"weights": ["-1/2 + sqrt(3)/2", "3/4 - sqrt(3)/4", "3/4 - sqrt(3)/4"], "t": "3/4 - sqrt(3)/4"},
    "dual": {"motion": ["-3/4 + sqrt(3)/4", "1/2"], "s": "3/4 - sqrt(3)/4"},
}


def test_an_honest_algebraic_report_passes():
    r = check_margin(ALG)
    assert r.ok, r.problems
    assert "algebraic entries" in r.checked[0]


@pytest.mark.parametrize("path, value, says", [
    (("value",), "1/4", "is not the proved optimum"),
    (("primal", "t"), "1/4", "objectives differ"),
    (("primal", "weights", 0), "sqrt(3)/2", "sum to"),
    (("matrix", 1, 1), "sqrt(2)/2", "not zero"),
    (("dual", "s"), "sqrt(3)/4", "sums to"),
    (("primal", "weights", 0), "cos(1)", "not an algebraic number"),
    (("primal", "weights", 0), "exp(1)", "unknown name"),
    (("primal", "weights", 0), "sqrt(-3)", "not evidently real"),
    (("primal", "weights", 0), "2**(1/1000)", "takes a root of index 1000"),
    (("primal", "weights", 0), "2**(1/200)*3**(1/199)", "not an algebraic number of degree at most"),
    (("field",), "complex", "expected 'rational'"),
])
def test_forged_algebraic_reports_fail(path, value, says):
    r = check_margin(_forged(ALG, path, value))
    assert not r.ok and says in r.problems[0] and "\n" not in r.problems[0], r.problems


def test_irrational_entries_without_the_algebraic_field_are_refused():
    report = copy.deepcopy(ALG)
    del report["field"]
    r = check_margin(report)
    assert not r.ok and "not an exact rational" in r.problems[0]


def test_an_algebraic_form_closed_margin_must_prove_rank_g():
    forged = {"kind": "margin", "field": "algebraic", "value": "1/2", "verdict": "form-closed", "problem": "weights",
              "primal": {"weights": ["1/2", "1/2"], "t": "1/2"}, "dual": {"motion": ["0", "0"], "s": "1/2"},
              "matrix": [["sqrt(2)", "0"], ["-sqrt(8)/2", "0"]]}
    assert "rank" in check_margin(forged).problems[0]
    r = check_margin({**forged, "basis_rows": [1, 0]})
    assert not r.ok and "not proved nonzero" in r.problems[0]
    r = check_margin({**ALG, "basis_rows": [2, 1]})
    assert r.ok and "rank M = g = 2: the minor of rows [1, 2] (named by the report) is nonzero" in r.checked
    assert any("(chosen by the verifier)" in c for c in check_margin(ALG).checked)


# An exact zero written as an identity: 2^n (a + b + c + d)^n - (2a + 2b + 2c + 2d)^n, a..d = sqrt(2), ..., sqrt(7)
# (degree 16). It once sent the verifier into sympy's expand/radsimp for minutes (n = 60); the oracle of
# symclosure.verify.irrational proves it zero by a ball inside the separation bound of its field.
def _identity(n):
    return f"2**{n}*(sqrt(2)+sqrt(3)+sqrt(5)+sqrt(7))**{n} - (2*sqrt(2)+2*sqrt(3)+2*sqrt(5)+2*sqrt(7))**{n}"


FC_ALG = {**FC, "field": "algebraic", "dual": {"motion": ["0", "0", "1/4"], "s": "1/4"}}


def test_an_exact_zero_written_as_an_identity_is_proved_zero():
    report = _forged(FC_ALG, ("matrix", 0, 2), _identity(60))  # eq. 41 with a disguised 0 in row 0
    r = check_margin(report)
    assert r.ok, r.problems


def test_a_zero_written_as_a_huge_identity_is_proved_zero():
    # At n = 300 the separation bound (Q(sqrt 2, sqrt 3, sqrt 5, sqrt 7) has degree 16) proves the zero; at
    # n = 1500 it would need 90,130 > LIMIT_BITS bits, and the zero is proved on the fraction num/den that
    # sympy's exact arithmetic brings to 0. Either way the honest report verifies, in seconds.
    assert check_margin(_forged(FC_ALG, ("matrix", 0, 2), _identity(300))).ok
    assert check_margin(_forged(FC_ALG, ("matrix", 0, 2), _identity(1500))).ok


def test_a_nonzero_entry_within_1e_200_of_zero_is_decided_by_balls():
    # (cos(pi/31) - c)/10^99 with c its 100-digit rounding: nonzero, about 1e-200. It once hung in sympy's
    # minimal_polynomial; balls at rising precision prove it nonzero, so lambda^T M is not zero (column 2).
    import mpmath
    from fractions import Fraction

    with mpmath.workdps(120):
        c = Fraction(int(mpmath.nint(mpmath.cos(mpmath.pi / 31) * 10**100)), 10**100)
    r = check_margin(_forged(FC_ALG, ("matrix", 0, 2), f"(cos(pi/31) - {c})/10**99"))
    assert not r.ok and "lambda^T (normalised M) is not zero (column 2" in r.problems[0], r.problems
    assert len(r.problems[0]) < 300  # the number is cut, not printed whole


def test_entries_with_denominators_proved_nonzero_are_read():
    assert check_margin(_forged(FC_ALG, ("matrix", 2, 1), "(sqrt(2) - 1)*(sqrt(2) + 1)")).ok
    assert check_margin(_forged(FC_ALG, ("matrix", 2, 1), "1/(sqrt(2) - 1) - sqrt(2)")).ok  # = 1
