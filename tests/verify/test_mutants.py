"""Tests that kill the mutants of the verifier that the other tests let survive (issue 11).

Each test names the mutants it kills (``mutmut show NAME`` prints one) and asserts real behaviour:
a forged or broken report is rejected with the exact reason, a valid one is accepted. The
reports are written out by hand, so that they test the checker and not the solver that made them.
docs/mutation.rst says how to run mutmut, the kill rate and why each surviving mutant is equivalent.
"""

from decimal import Decimal

import pytest

from symclosure.verify.rational import MAX_EXPONENT, check_report

P = (1 << 61) - 1  # the prime of the verifier's modular rank: a matrix of multiples of P has rank 0 modulo P


def _m(rows, scale=1):
    return [[str(scale * x) for x in row] for row in rows]


def _form_closed(weights, basis):
    n = len(weights)
    return {"verdict": "form-closed", "certificate": {"motion": None, "weights": weights, "basis_rows": basis},
            "equality_rows": list(range(n)), "free_cone": None, "path": "rational"}


def _undetermined(motion, weights, eq, lineality, rays):
    return {"verdict": "undetermined", "certificate": {"motion": motion, "weights": weights, "basis_rows": None},
            "equality_rows": eq, "free_cone": {"lineality": lineality, "rays": rays}, "path": "rational"}


def _ok(M, report):
    result = check_report(M, report)
    assert result.ok, result.problems
    return result


def _refused(M, report):
    result = check_report(M, report)
    assert not result.ok
    return result.problems[0]


# eq. 41: form-closed; rows 0..2 are a nonsingular basis and the four rows sum to zero.
EQ41 = [[1, -1, 0], [-1, 0, 1], [0, 1, 0], [0, 0, -1]]
# x >= 0, y = z: undetermined; ker M = span (0, 1, 1) has a leading zero, C has the ray (1, 0, 0).
SLAB = [[1, 0, 0], [0, 1, -1], [0, -1, 1]]
# x = 0, y >= 0: undetermined with a pointed free cone (no lineality), the ray (0, 1).
POINTED = [[1, 0], [0, 1], [-1, 0]]
# rows 0, 1, 2 = 5 r0 + 7 r1 are singular; r3 = -(r0 + r1 + r2), so weights 1 give weights^T M = 0.
SINGULAR = [[3, -7, 11], [-5, 2, 13], [-20, -21, 146], [22, 26, -170]]


# --- the exact rank (Bareiss) decides where the rank modulo P cannot --------------------------------------------
# kills x__rank_exact__mutmut_7, 14, 15, 17, 18, 22, 24, 33 and x__rank_at_least__mutmut_5, 22: with every entry
# a multiple of P the modular rank is 0, so only the exact elimination can accept these valid reports.


def test_a_valid_report_on_multiples_of_the_modular_prime_is_accepted():
    _ok(_m(EQ41, P), _form_closed(["1", "1", "1", "1"], [0, 1, 2]))
    # a lineality vector with a leading zero: the elimination must skip that column, not stop
    _ok(_m(SLAB, P), _undetermined(["1", "0", "0"], ["0", "1", "1"], [1, 2], [["0", str(P), str(P)]], [["1", "0", "0"]]))


# --- a singular basis is refused, whichever rank decides it -------------------------------------------------------
# kills x__rank_mod__mutmut_24, 37 and x__rank_at_least__mutmut_12, 14 (a wrong modular inverse or elimination
# raises the modular rank of a singular matrix), x__rank_exact__mutmut_27, 28 (float or wrong-sign Bareiss steps, with the large entries).


@pytest.mark.parametrize("scale", [1, P, 3 * P])
def test_a_forged_form_closed_report_with_a_singular_basis_is_refused(scale):
    problem = _refused(_m(SINGULAR, scale), _form_closed(["1", "1", "1", "1"], [0, 1, 2]))
    assert problem == "the basis_rows submatrix is singular"


# entries of 13 digits: float steps would round where Bareiss divides exactly (r2 = 3 r0 + 5 r1, r3 = -(r0 + r1 + r2))
_R0, _R1 = [250412573173, 764576291551, -859280659516], [-741206449092, 672870155643, 37017667747]
_R2 = [3 * x + 5 * y for x, y in zip(_R0, _R1)]
SINGULAR_BIG = [_R0, _R1, _R2, [-(x + y + z) for x, y, z in zip(_R0, _R1, _R2)]]


@pytest.mark.parametrize("scale", [1, P])
def test_a_singular_basis_with_large_entries_is_refused(scale):
    problem = _refused(_m(SINGULAR_BIG, scale), _form_closed(["1", "1", "1", "1"], [0, 1, 2]))
    assert problem == "the basis_rows submatrix is singular"


# --- the lineality basis: a zero vector is no basis, an empty one is the basis of ker M = {0} ---------------------
# kills x__rank_at_least__mutmut_2 (k = 1 taken as proved) and x__rank_at_least__mutmut_3 (k = 0 refused).


def test_a_zero_lineality_vector_is_not_a_basis_of_the_kernel():
    report = _undetermined(["1", "0", "0"], ["0", "1", "1"], [1, 2], [["0", "0", "0"]], [["1", "0", "0"]])
    assert _refused(_m(SLAB), report) == "the lineality vectors are not a basis of ker M"


def test_a_pointed_free_cone_with_no_lineality_is_accepted():
    _ok(_m(POINTED), _undetermined(["0", "1"], ["1", "0", "1"], [0, 2], [], [["0", "1"]]))
    # ... but claiming no lineality where ker M != {0} is refused
    report = _undetermined(["1", "0", "0"], ["0", "1", "1"], [1, 2], [], [["1", "0", "0"]])
    assert _refused(_m(SLAB), report) == "the lineality vectors are not a basis of ker M"


# --- rays: any nonzero vector of C, and never the zero vector ------------------------------------------------------
# kills x__check_free_cone__mutmut_62 (a ray with no zero entry refused), 63 (the zero ray accepted).


def test_a_ray_with_no_zero_entry_is_accepted_and_the_zero_ray_is_refused():
    _ok(_m(SLAB), _undetermined(["1", "0", "0"], ["0", "1", "1"], [1, 2], [["0", "1", "1"]], [["2", "1", "1"]]))
    report = _undetermined(["1", "0", "0"], ["0", "1", "1"], [1, 2], [["0", "1", "1"]], [["1", "0", "0"], ["0", "0", "0"]])
    assert _refused(_m(SLAB), report) == "rays[1] is not a nonzero vector of C"


# --- the free cone's messages name the vector at fault ------------------------------------------------------------
# kills x__check_free_cone__mutmut_8, 20 (the vector's name lost), 56 (the message altered).


def test_free_cone_problems_name_the_vector():
    bad_lineality = _undetermined(["1", "0", "0"], ["0", "1", "1"], [1, 2], [["0", "1"]], [["1", "0", "0"]])
    assert _refused(_m(SLAB), bad_lineality) == "lineality[0] has 2 entries; expected 3"
    bad_ray = _undetermined(["1", "0", "0"], ["0", "1", "1"], [1, 2], [["0", "1", "1"]], [["1", "0", "0"], ["x", "0", "0"]])
    assert _refused(_m(SLAB), bad_ray) == "rays[1][0]: 'x' is not an exact rational"
    two = _undetermined(["1", "0", "0"], ["0", "1", "1"], [1, 2], [["0", "1", "1"], ["0", "2", "2"]], [])
    assert _refused(_m(SLAB), two) == "the lineality vectors are not a basis of ker M"


# --- JSON numbers read as Decimal: finite, and an exponent up to MAX_EXPONENT --------------------------------------
# kills x__number__mutmut_1 (NaN or a huge exponent let through), 4 (the limit itself refused), 5, 6, 11 (messages).

NFC = [[1, 0], [0, 1], [1, 1]]


def _motion(*entries):
    return {"verdict": "not-form-closed", "certificate": {"motion": list(entries), "weights": None, "basis_rows": None},
            "equality_rows": [], "free_cone": None, "path": "rational"}


def test_decimal_entries_up_to_the_exponent_limit_are_read_exactly():
    _ok(_m(NFC), _motion(Decimal(f"1E+{MAX_EXPONENT}"), Decimal("1")))
    _ok(_m(NFC), _motion(Decimal(f"1E-{MAX_EXPONENT}"), Decimal("1")))


@pytest.mark.parametrize("entry", [Decimal("NaN"), Decimal("Infinity"), Decimal(f"1E+{MAX_EXPONENT + 1}")])
def test_a_decimal_that_is_not_finite_or_beyond_the_exponent_limit_is_refused(entry):
    problem = _refused(_m(NFC), _motion(entry, Decimal("1")))
    assert problem == f"motion[0]: {entry!r} is not a finite exact number of reasonable size"


def test_an_entry_of_the_wrong_type_is_named_in_the_message():
    assert _refused(_m(NFC), _motion(1.5, "1")) == "motion[0]: 1.5 is not an exact number"
    assert _refused(_m(NFC), _motion(True, "1")) == "motion[0]: True is not an exact number"


# --- every result in full: the verdict, the exact reason, and what was checked -----------------------------------
# kills the message and ``checked`` mutants of check_report (x_check_report__mutmut_2-11, 21, 23, 28-32, 39, 41, 46,
# 84-87, 105, 119-121, 137, 167-172, 179, 186, 187, 217, 218, 231-243, 247, 254, 255, 264, 277, 284, 285, 290,
# 300-311, 318, 326-330, 342-348, 356, 357) and of _number and _vector (16, 27, 30, 40, 41; _vector 2, 6).

from symclosure.verify.result import CheckResult  # noqa: E402

PARTIAL = [[1, 0, 0], [-1, 0, 0], [0, 1, 0]]  # x = 0, y >= 0, z free: undetermined
FC = "weights > 0 and weights^T M = 0; basis rows nonsingular: C = {0} (eq. 37)"
GORDAN = "weights >= 0, nonzero, weights^T M = 0: no strict motion (Gordan)"
EQ38 = "motion != 0 with M motion >= 0: C != {0} (eq. 38)"
SUPPORT = "equality rows = support of weights; motion strict on the others"
CONE = "free cone: lineality spans ker M; every ray lies in C"


def _partial(**edit):
    report = _undetermined(["0", "1", "0"], ["1", "1", "0"], [0, 1], [["0", "0", "1"]], [["0", "1", "0"]])
    for key, value in edit.items():
        if key in ("motion", "weights"):
            report["certificate"][key] = value
        else:
            report[key] = value
    return report


def _fc(**edit):
    report = _form_closed(["1", "1", "1", "1"], [0, 1, 2])
    report.update(edit)
    return report


def _fails(problem, *checked):
    return CheckResult(False, (problem,), tuple(checked))


CASES = [
    (NFC, _motion("1", "1"), CheckResult(True, (), ("M motion > 0 in every row (eq. 36)",))),
    (EQ41, _fc(), CheckResult(True, (), (FC,))),
    (PARTIAL, _partial(), CheckResult(True, (), (GORDAN, EQ38, SUPPORT, CONE))),
    (PARTIAL, _partial(free_cone=None), CheckResult(True, (), (GORDAN, EQ38, SUPPORT))),
    (NFC, ["not", "an", "object"], _fails("the report must be a JSON object")),
    (NFC, dict(_motion("1", "1"), path="zzz"),
     _fails("unknown path 'zzz'; expected one of rational, scaled-to-rational, algebraic, interval")),
    (NFC, {"answer": "undecided", "verdict": None, "path": "interval"},
     _fails("the report is 'undecided': it claims no verdict, so there is nothing to check")),
    (NFC, dict(_motion("1", "1"), verdict="maybe"),
     _fails("unknown verdict 'maybe'; expected one of not-form-closed, form-closed, undetermined")),
    (NFC, {"verdict": "not-form-closed", "equality_rows": []}, _fails("the certificate is missing")),
    (NFC, dict(_motion("1", "1"), equality_rows=[3]), _fails("equality_rows must be a list of row indices")),
    (NFC, dict(_motion("1", "1"), equality_rows=[2]), _fails("a not-form-closed grasp has no equality rows")),
    (NFC, _motion("1", "0"), _fails("M motion is not > 0 in row 1")),  # M motion = (1, 0, 1): zero is not > 0
    (NFC, _motion("1"), _fails("motion has 1 entries; expected 2")),
    (NFC, {"verdict": "not-form-closed", "certificate": {"motion": None}, "equality_rows": []},
     _fails("motion is missing or not a list")),
    (NFC, _motion("1", "1/0"), _fails("motion[1]: '1/0' is not an exact rational")),
    (NFC, _motion("1", "2e+"), _fails("motion[1]: '2e+' is not an exact rational")),
    (NFC, _motion("1", f"1e{MAX_EXPONENT + 1}"),
     _fails(f"motion[1]: '1e{MAX_EXPONENT + 1}' has an exponent beyond the verifier's limit MAX_EXPONENT = {MAX_EXPONENT}")),
    (EQ41, _fc(certificate={"weights": ["1", "x", "1", "1"], "basis_rows": [0, 1, 2]}),
     _fails("weights[1]: 'x' is not an exact rational")),
    (EQ41, _fc(certificate={"weights": ["1", "1", "1", "1"], "basis_rows": [0, 1, 4]}),
     _fails("basis_rows must be a list of row indices of M")),
    (EQ41, _fc(equality_rows=[0, 1, 2]), _fails("every row is an equality row of a form-closed grasp")),
    (PARTIAL, _partial(weights=["1", "y", "0"]), _fails("weights[1]: 'y' is not an exact rational")),
    (PARTIAL, _partial(weights=["1", "-1", "0"]), _fails("weights must be >= 0 and not all zero")),
    (PARTIAL, _partial(motion=["0", "z", "0"]), _fails("motion[1]: 'z' is not an exact rational")),
    (PARTIAL, _partial(motion=["0", "0", "0"]), _fails("motion must be nonzero")),
    (PARTIAL, _partial(motion=["0", "-1", "0"]), _fails("M motion has a negative entry")),
    (PARTIAL, _partial(equality_rows=[0]), _fails("equality_rows are not the support of the weights", GORDAN, EQ38)),
    (PARTIAL, _partial(motion=["0", "0", "1"]), _fails("motion is not strict off the equality rows", GORDAN, EQ38)),
    (PARTIAL, _partial(free_cone={"lineality": [], "rays": []}),
     _fails("the lineality vectors are not a basis of ker M", GORDAN, EQ38, SUPPORT)),
]


@pytest.mark.parametrize("M, report, expected", CASES)
def test_each_report_gets_exactly_its_result(M, report, expected):
    assert check_report(_m(M), report) == expected


# --- the shape of M: non-empty and rectangular; one row is enough ------------------------------------------------
# kills x_check_report__mutmut_74 (empty M indexed), 76, 77 (M = [[]] or ragged rows let through), 79 (one row refused).


@pytest.mark.parametrize("M", [[], [[]], [["1", "0"], ["1"]], [["1"], ["1", "0"]]])
def test_a_matrix_that_is_empty_or_ragged_is_refused(M):
    assert check_report(M, _motion("1", "1")) == _fails("M must be a non-empty rectangular matrix")


def test_a_one_row_matrix_is_checked():
    assert _ok([["2", "-1"]], _motion("1", "0")).checked == ("M motion > 0 in every row (eq. 36)",)
    assert _refused([["2", "-1"]], _motion("1", "2")) == "M motion is not > 0 in row 0"


# --- an irrational report goes to the irrational checker, with its matrix and report ---------------------------
# kills x_check_report__mutmut_48, 52, 53 (the path key misread: sqrt(2) read as a rational) and 59-62 (arguments lost).


def test_an_algebraic_report_is_checked_by_the_irrational_checker():
    M = [["sqrt(2)", "-1", "0"], ["-1", "0", "1"], ["0", "1", "0"], ["0", "0", "-sqrt(2)"]]
    report = _form_closed(["1", "sqrt(2)", "1", "1"], [0, 1, 2])
    report.update(path="algebraic", precision=None)
    assert _ok(M, report).checked == (
        "weights > 0 and weights^T M = 0 (exact zero tests); basis rows nonsingular: C = {0} (eq. 37)",)
    report["certificate"]["weights"] = ["1", "1", "1", "1"]
    assert not check_report(M, report).ok


# --- string entries at the limits: an exponent of MAX_EXPONENT, an entry of MAX_ENTRY_CHARS characters --------------
# kills x__number__mutmut_24 (an unsigned exponent misread), 25, 29 (the limit itself refused), 30 (its message).


def test_string_entries_at_the_limits_are_read_and_beyond_them_refused():
    from symclosure.verify.inputs import MAX_ENTRY_CHARS

    _ok(_m(NFC), _motion(f"1e{MAX_EXPONENT}", f"1e-{MAX_EXPONENT}"))
    assert _refused(_m(NFC), _motion("1", f"1e{MAX_EXPONENT + 1}")).startswith("motion[1]: '1e10001' has an exponent")
    longest = "0" * (MAX_ENTRY_CHARS - 1) + "3"
    _ok(_m(NFC), _motion(longest, "1"))
    assert _refused(_m(NFC), _motion("1", longest + "0")) == (
        f"motion[1]: an entry of {MAX_ENTRY_CHARS + 1:,} characters, beyond the verifier's limit "
        f"MAX_ENTRY_CHARS = {MAX_ENTRY_CHARS:,}")


# kills x_check_report__mutmut_66 (an entry of M not named in the message).
def test_a_bad_entry_of_the_matrix_is_named():
    M = [["1", "0"], ["x", "1"], ["1", "1"]]
    assert check_report(M, _motion("1", "1")) == _fails("M[1][0]: 'x' is not an exact rational")
