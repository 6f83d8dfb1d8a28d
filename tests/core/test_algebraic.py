"""Irrational M with algebraic entries: scaled-to-rational and algebraic paths (issue 3)."""

import json
from fractions import Fraction

import numpy as np
import pytest
import sympy
from scipy.optimize import linprog

from symclosure import InputError, Verdict, certify, check_report
from symclosure.core.algebraic import analyse, field_degree, scale_to_rational, sign_of_combination
from symclosure.cli import main
from symclosure.core.matrixfile import read_matrix
from symclosure.exact.parse import irrational_entries, parse_real

S3 = "sqrt(3)/2"
EQ55 = [[0, 1, 0], ["-" + S3, "-1/2", 0], [S3, "-1/2", 0]]
COLS = ["u_x", "u_y", "psi_z"]
CORNERS = {225: ("3/2", "1"), 315: ("-3/2", "1"), 45: ("-3/2", "-1"), 135: ("3/2", "-1")}


def rotated_eq55(degrees):
    """Eq. 55's normals (90, 210, 330 degrees) rotated as a whole; lines through the origin."""
    return [[f"cos({a + degrees}*pi/180)", f"sin({a + degrees}*pi/180)", 0] for a in (90, 210, 330)]


def rectangle(angles):
    """Rows [n_x, n_y, p x n] (eq. 6) of a 3 x 2 rectangle touched at its corners."""
    rows = []
    for a, corner in zip(angles, (225, 315, 45, 135)):
        px, py = CORNERS[corner]
        c, s = f"cos({a}*pi/180)", f"sin({a}*pi/180)"
        rows.append([c, s, f"({px})*{s} - ({py})*{c}"])
    return rows


def float_lp_verdict(M):
    """Numeric cross-check only: the verdict a float LP (HiGHS) gives, with tolerances."""
    A = np.array([[float(sympy.N(parse_real(x), 30)) for x in row] for row in M])
    n, g = A.shape
    # max t  s.t.  A w >= t, |w_j| <= 1, t <= 1
    res = linprog(np.r_[np.zeros(g), -1.0], A_ub=np.hstack([-A, np.ones((n, 1))]), b_ub=np.zeros(n),
                  bounds=[(-1, 1)] * g + [(None, 1)], method="highs")
    if -res.fun > 1e-9:
        return "not-form-closed"
    # lambda >= 1 with lambda^T A = 0 and rank g: form-closed
    res = linprog(np.ones(n), A_eq=A.T, b_eq=np.zeros(g), bounds=[(1, None)] * n, method="highs")
    if res.status == 0 and np.linalg.matrix_rank(A) == g:
        return "form-closed"
    return "undetermined"


def test_eq55_as_printed_is_undetermined_psi_z_free():
    r = certify(EQ55, columns=COLS)
    assert r.verdict is Verdict.UNDETERMINED
    assert r.path == "scaled-to-rational"
    assert r.free_cone.lineality == ((Fraction(0), Fraction(0), Fraction(1)),)
    assert r.free_cone.rays == ()
    assert r.certificate.weights == (Fraction(1), Fraction(1), Fraction(1))
    assert r.equality_rows == (0, 1, 2)
    assert r.matrix[1][0] == -sympy.sqrt(3) / 2
    assert r.to_json()["scaling"] == {"rows": ["1", "2", "2"], "columns": ["sqrt(3)/3", "1", "1"]}


def test_eq55_scaling_is_the_rational_matrix():
    r, c, M = scale_to_rational(analyse([[parse_real(x) for x in row] for row in EQ55]))
    assert M == ((0, 1, 0), (-1, -1, 0), (1, -1, 0))
    assert r == (1, 2, 2) and c == (sympy.sqrt(3) / 3, 1, 1)


def test_eq55_rotated_17_degrees_is_still_undetermined_exactly():
    M = rotated_eq55(17)
    assert field_degree([parse_real(x) for row in M for x in row if x != 0]) == 48
    r = certify(M, columns=COLS)
    assert r.verdict is Verdict.UNDETERMINED
    assert r.path == "algebraic"
    assert r.certificate.weights == (1, 1, 1)
    assert r.certificate.motion == (0, 0, 1)
    assert r.free_cone.lineality == ((0, 0, 1),)
    assert check_report([[str(x) for x in row] for row in r.matrix], r.to_json()).ok


def test_rectangle_diagonal_normals_is_form_closed_and_agrees_with_float_lp():
    M = rectangle([225, 315, 45, 135])
    r = certify(M, columns=COLS)
    assert r.verdict is Verdict.FORM_CLOSED
    assert r.path != "rational"
    assert r.certificate.weights == (1, 1, 1, 1)
    assert float_lp_verdict(M) == r.verdict.value


def test_rectangle_with_last_normal_at_154_degrees_is_not_form_closed():
    M = rectangle([225, 315, 45, 154])
    r = certify(M, columns=COLS)
    assert r.verdict is Verdict.NOT_FORM_CLOSED
    assert r.path == "algebraic"
    w = r.certificate.motion
    assert all(isinstance(x, Fraction) for x in w)
    for row in r.matrix:  # M w > 0, exactly re-checked here with sympy at 50 digits of margin
        assert sympy.N(sum(x * sympy.Rational(y.numerator, y.denominator) for x, y in zip(row, w)), 50) > 0
    assert float_lp_verdict(M) == r.verdict.value


def test_near_degenerate_form_closed_where_the_float_lp_is_wrong():
    delta = "sqrt(2) - 1414213562373095/10**15"  # about 6.2e-17 > 0
    M = [[1, 0], [-1, delta], ["sqrt(3)/1000", -1]]  # weights (1 - sqrt(3) delta/1000, 1, delta)
    r = certify(M)
    assert r.verdict is Verdict.FORM_CLOSED and r.path == "algebraic"
    assert float_lp_verdict(M) != "form-closed"


def test_near_degenerate_not_form_closed_where_the_float_lp_is_wrong():
    delta = "1414213562373095/10**15 - sqrt(2)"  # about -6.2e-17 < 0
    M = [[1, 0], [-1, delta], ["sqrt(3)/1000", -1]]  # w_2 < -w_1/|delta| is strict
    r = certify(M)
    assert r.verdict is Verdict.NOT_FORM_CLOSED and r.path == "algebraic"
    w = r.certificate.motion
    assert w[1] < 0 and abs(w[1] / w[0]) > 10**16
    assert float_lp_verdict(M) != "not-form-closed"


def test_exact_degenerate_algebraic_pair_is_undetermined():
    # Two opposite normals at 20 degrees and a third: the pair is an exact equality.
    M = [["cos(pi/9)", "sin(pi/9)"], ["-cos(pi/9)", "-sin(pi/9)"], ["sin(pi/9)", "-cos(pi/9)"]]
    r = certify(M)
    assert r.verdict is Verdict.UNDETERMINED
    assert r.equality_rows == (0, 1)


def test_sign_and_exact_zero_test():
    info = analyse([[parse_real("cos(pi/5)"), parse_real("sqrt(5)")], [Fraction(1), Fraction(0)]])
    # cos(pi/5) = (1 + sqrt(5))/4: 4 cos(pi/5) - sqrt(5) - 1 = 0 exactly
    assert sign_of_combination(info, [4, -1, -1], [(0, 0), (0, 1), (1, 0)]) == 0
    info = analyse([[parse_real("cos(2*pi/7)"), parse_real("cos(4*pi/7)"), parse_real("cos(6*pi/7)")], [Fraction(1), 0, 0]])
    # cos(2pi/7) + cos(4pi/7) + cos(6pi/7) = -1/2 (degree-3 field, no simplification by sympy)
    assert sign_of_combination(info, [2, 2, 2, 1], [(0, 0), (0, 1), (0, 2), (1, 0)]) == 0
    assert sign_of_combination(info, [2, 2, 2, 1, Fraction(1, 10**40)], [(0, 0), (0, 1), (0, 2), (1, 0), (1, 0)]) == 1


def test_certificate_round_trip_and_tampering():
    r = certify(rotated_eq55(17), columns=COLS)
    M = [[str(x) for x in row] for row in r.matrix]
    report = r.to_json()
    assert check_report(M, json.loads(json.dumps(report))).ok
    bad = json.loads(json.dumps(report))
    bad["certificate"]["weights"] = ["1", "1", "99/100"]
    assert not check_report(M, bad).ok
    bad = json.loads(json.dumps(report))
    bad["verdict"] = "form-closed"
    assert not check_report(M, bad).ok
    bad = json.loads(json.dumps(report))
    bad["path"] = "rational"  # the rational checker refuses irrational entries
    assert not check_report(M, bad).ok
    nfc = certify(rectangle([225, 315, 45, 154])).to_json()
    Mr = [[str(x) for x in row] for row in certify(rectangle([225, 315, 45, 154])).matrix]
    nfc["certificate"]["motion"] = ["0", "0", "1"]
    assert not check_report(Mr, nfc).ok


def test_matrix_files_and_cli(matrices_dir, tmp_path, capsys):
    assert main(["certify", str(matrices_dir / "irrational_eq55.json")]) == 0
    out = capsys.readouterr().out
    assert "verdict: undetermined" in out and "psi_z free" in out and "scaled-to-rational" in out
    main(["certify", "--json", str(matrices_dir / "irrational_eq55_rotated17.json")])
    report = json.loads(capsys.readouterr().out)
    assert report["path"] == "algebraic" and report["precision"] == 64
    cert = tmp_path / "cert.json"
    cert.write_text(json.dumps(report))
    assert main(["check", str(cert), "--matrix", str(matrices_dir / "irrational_eq55_rotated17.json")]) == 0
    assert main(["check", str(cert), "--matrix", str(matrices_dir / "irrational_eq55.json")]) == 0  # same cone
    assert main(["check", str(cert), "--matrix", str(matrices_dir / "irrational_rectangle_154.json")]) in (1, 2)
    with irrational_entries():
        src = read_matrix(matrices_dir / "irrational_rectangle_154.json")
    assert certify(src.matrix).verdict is Verdict.NOT_FORM_CLOSED


@pytest.mark.parametrize(
    "entry, message",
    [("foo(2)", r"row 1, column 0: unknown name 'foo' in 'foo\(2\)'"),
     ("sqrt(-3)", r"row 1, column 0: 'sqrt\(-3\)' is not a real number"),
     ("log(0)", r"row 1, column 0: 'log\(0\)' is not finite"),
     ("tan(pi/2)", r"row 1, column 0: 'tan\(pi/2\)' is not finite"),
     ("1/(sqrt(2)-sqrt(2))", "is not finite"),
     ("acos(3)", "is not a real number")],
)
def test_bad_irrational_input_names_row_column_and_text(entry, message):
    with pytest.raises(InputError, match=message):
        certify([[1, "sqrt(2)"], [entry, 0]])


def test_free_symbols_are_refused():
    x = sympy.Symbol("x")
    with pytest.raises(InputError, match=r"row 0, column 1: .*free symbols \(x\)"):
        certify(sympy.Matrix([[1, sympy.sqrt(2) * x]]))


def test_sympy_matrix_with_algebraic_entries():
    M = sympy.Matrix([[0, 1, 0], [-sympy.sqrt(3) / 2, -sympy.Rational(1, 2), 0], [sympy.sqrt(3) / 2, -sympy.Rational(1, 2), 0]])
    assert certify(M).verdict is Verdict.UNDETERMINED


def test_method_exact_gives_the_same_verdicts():
    for M in (EQ55, rotated_eq55(17), rectangle([225, 315, 45, 135]), rectangle([225, 315, 45, 154])):
        assert certify(M, method="exact").verdict == certify(M).verdict


# ---- review fixes: no float tolerance decides, truthful undecided, robust checker ----------------

from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from symclosure.core.algebraic import exact_rank_minor  # noqa: E402
from symclosure.core.certificate import Undecided  # noqa: E402
from symclosure.verify.irrational import check_irrational_report  # noqa: E402

# Exact algebraic entries of degree 4, ~1e-10 from degenerate: column 1 is 10^10 times smaller
# than column 0. lambda = (1, b/(a+b), a/(a+b)) > 0 with a = sqrt(2) - 1.4142135623 and
# b = sqrt(3) - 1.7320508075: form-closed.
TINY_COLUMN = [["1", "0"], ["-1", "sqrt(2)-14142135623/10000000000"], ["-1", "-(sqrt(3)-17320508075/10000000000)"]]
DELTA = "sqrt(2) - 1414213562373095/10**15"
BASES = {
    "tiny column": (TINY_COLUMN, Verdict.FORM_CLOSED),
    "eq55 rotated 17": (rotated_eq55(17), Verdict.UNDETERMINED),
    "rectangle 135": (rectangle([225, 315, 45, 135]), Verdict.FORM_CLOSED),
    "rectangle 154": (rectangle([225, 315, 45, 154]), Verdict.NOT_FORM_CLOSED),
    "pair at 20 degrees": ([["cos(pi/9)", "sin(pi/9)"], ["-cos(pi/9)", "-sin(pi/9)"], ["sin(pi/9)", "-cos(pi/9)"]],
                           Verdict.UNDETERMINED),
    "near-degenerate form-closed": ([[1, 0], [-1, DELTA], ["sqrt(3)/1000", -1]], Verdict.FORM_CLOSED),
    "near-degenerate not-form-closed": ([[1, 0], [-1, f"-({DELTA})"], ["sqrt(3)/1000", -1]], Verdict.NOT_FORM_CLOSED),
}
FACTORS = ["1", "10**10", "10**-10", "sqrt(2)", "1/sqrt(2)", "3/7", "sqrt(3)/2", "2**(1/3)", "10**10*sqrt(5)"]


def scaled(M, r, c):
    return [[f"({x})*({r[i]})*({c[j]})" for j, x in enumerate(row)] for i, row in enumerate(M)]


@pytest.mark.parametrize("method", ["auto", "exact"])
def test_columns_of_very_different_scale_are_form_closed_exactly(method):
    r = certify(TINY_COLUMN, method=method)
    assert r.verdict is Verdict.FORM_CLOSED and r.path == "algebraic"
    assert r.equality_rows == (0, 1, 2)
    assert check_report([[str(x) for x in row] for row in r.matrix], r.to_json()).ok


def test_columns_of_very_different_scale_from_the_cli(tmp_path, capsys):
    path = tmp_path / "tiny.json"
    path.write_text(json.dumps({"M": TINY_COLUMN}))
    for extra in ([], ["--method", "exact"]):
        assert main(["certify", *extra, str(path)]) == 0
        out = capsys.readouterr().out
        assert "verdict: form-closed" in out and "undecided" not in out


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    name=st.sampled_from(sorted(BASES)),
    rows_=st.lists(st.sampled_from(FACTORS), min_size=4, max_size=4),
    cols=st.lists(st.sampled_from(FACTORS), min_size=3, max_size=3),
)
@pytest.mark.slow
def test_verdict_is_invariant_under_positive_row_and_column_scaling(name, rows_, cols):
    M, verdict = BASES[name]
    base = certify(M)
    assert base.verdict is verdict
    r = certify(scaled(M, rows_, cols))
    assert not isinstance(r, Undecided), r.reason
    rational = all(isinstance(x, Fraction) for row in r.matrix for x in row)  # e.g. sqrt(2) * sqrt(2)/2
    assert r.verdict is verdict and r.path == ("rational" if rational else base.path)
    assert check_report([[str(x) for x in row] for row in r.matrix], r.to_json()).ok


def test_scaling_by_ten_to_the_ten_both_ways_at_once():
    M, verdict = BASES["eq55 rotated 17"]
    r = certify(scaled(M, ["10**10", "10**-10", "1"], ["10**-10", "10**10", "sqrt(2)"]))
    assert r.verdict is verdict and r.path == "algebraic"


def test_exact_rank_is_proved_whatever_the_float_matrix_proposes():
    info = analyse([[parse_real(x) for x in row] for row in
                    [["1", "sqrt(2)", "sqrt(3)"], ["-1", "-sqrt(2)", "-sqrt(3)"], ["0", "1", "1"], ["0", DELTA, "0"]]])
    # Rows 0-2 have rank 2 exactly; with row 3 (entries ~6e-17) the rank is 3.
    for A in (np.zeros((4, 3)), np.ones((4, 3)), np.eye(4, 3), np.random.default_rng(1).normal(size=(4, 3))):
        B, J = exact_rank_minor(info, [0, 1, 2], A)
        assert len(B) == len(J) == 2 and set(B) <= {0, 1, 2}
        B, J = exact_rank_minor(info, [0, 1, 2, 3], A)
        assert len(B) == len(J) == 3


def test_algebraic_undecided_states_the_real_reason():
    a = "pi/100003"  # a field of degree 100002: the exact zero test would need 500011 bits
    u = certify([[f"cos({a})", f"sin({a})"], [f"-cos({a})", f"-sin({a})"], [f"sin({a})", f"-cos({a})"]])
    assert isinstance(u, Undecided) and u.path == "algebraic"
    assert "exact algebraic numbers (field degree <= 100002)" in u.reason
    assert "needs 500011 bits, more than the limit MAX_ZERO_TEST_BITS = 65536" in u.reason
    assert "exact algebraic entries" not in u.needs and "MAX_ZERO_TEST_BITS = 65536" in u.needs
    assert "within 2^-4096" not in u.reason


# ---- independent checker: solved (null) entries and pivot_columns --------------------------------

KER = [["1", "sqrt(2)", "sqrt(3)"], ["-1", "-sqrt(2)", "-sqrt(3)"], ["0", "1", "1"], ["0", "-1", "-1"]]


@pytest.fixture(scope="module")
def ker_report():
    r = certify(KER)
    assert r.verdict is Verdict.UNDETERMINED and r.path == "algebraic"
    report = r.to_json()
    assert report["certificate"]["pivot_columns"] == [0, 2] and report["certificate"]["basis_rows"] == [0, 2]
    assert report["certificate"]["motion"] == [None, "1", None]
    assert report["free_cone"]["lineality"] == [[None, "1", None]]
    assert check_irrational_report(KER, report).ok
    return report


def tampered(report, **changes):
    bad = json.loads(json.dumps(report))
    for path, value in changes.items():
        obj = bad
        *keys, last = path.split("__")
        for k in keys:
            obj = obj[k]
        obj[last] = value
    return bad


UNPROVABLE_ZERO = "sin(1)**2 + cos(1)**2 - 1"  # 0, but no ball excludes 0 and it is not algebraic


@pytest.mark.parametrize(
    "changes, problem",
    [
        ({"certificate__motion": [None, "0", None]}, "motion: the explicit (free) entries are not proved nonzero"),
        ({"certificate__motion": [None, UNPROVABLE_ZERO, None]}, "motion: the explicit (free) entries are not proved nonzero"),
        ({"free_cone__lineality": [[None, UNPROVABLE_ZERO, None]]},
         "lineality[0]: the explicit (free) entries are not proved nonzero"),
        ({"certificate__motion": ["0", "1", None]},
         "motion: solved entries need pivot_columns and must be exactly those columns"),
        ({"certificate__pivot_columns": [1, 2]},
         "motion: solved entries need pivot_columns and must be exactly those columns"),
        ({"certificate__pivot_columns": [0]}, "basis_rows must be equality rows, as many as pivot_columns"),
        ({"certificate__pivot_columns": [0], "certificate__basis_rows": [0]},
         "row 2 is not proved to lie in the span of the basis rows"),
        ({"certificate__basis_rows": [0, 1]}, "M[basis_rows, pivot_columns] is not proved nonsingular"),
        ({"certificate__pivot_columns": [0, 0]}, "pivot_columns repeats an index"),
        ({"certificate__weights": [None, "-1", None, "1"]}, "equality_rows are not the support of the weights"),
        ({"certificate__weights": [None, "1", "1", None]},
         "solved weights need basis_rows and pivot_columns and must be exactly the basis rows"),
    ],
)
def test_checker_refuses_tampered_solved_entries(ker_report, changes, problem):
    res = check_irrational_report(KER, tampered(ker_report, **changes))
    assert not res.ok and res.problems == (problem,)


def test_checker_solves_weights_on_the_basis_rows(ker_report):
    # lambda_B solved from lambda_B^T M[B, J] = -(row 1 + row 3)[J]: lambda_0 = lambda_2 = 1 > 0.
    assert check_irrational_report(KER, tampered(ker_report, certificate__weights=[None, "1", None, "1"])).ok
    # ... and lambda_0 = 1, lambda_2 = 1/2 for lambda_3 = 1/2
    assert check_irrational_report(KER, tampered(ker_report, certificate__weights=[None, "1", None, "1/2"])).ok


def test_checker_needs_a_proved_nonzero_explicit_motion():
    r = certify(KER[:3])
    report = r.to_json()
    assert report["certificate"]["pivot_columns"] == [2] and check_irrational_report(KER[:3], report).ok
    for free in (["0", "0", None], ["0", UNPROVABLE_ZERO, None]):
        res = check_irrational_report(KER[:3], tampered(report, certificate__motion=free))
        assert res.problems == ("motion: the explicit (free) entries are not proved nonzero",)
    explicit = tampered(report, certificate__motion=[UNPROVABLE_ZERO, "0", "0"], certificate__pivot_columns=None,
                        certificate__basis_rows=None)
    assert check_irrational_report(KER[:3], explicit).problems[0].startswith("motion is not proved nonzero")
    stale = tampered(report, certificate__pivot_columns=None)  # basis_rows left without the columns it goes with
    assert check_irrational_report(KER[:3], stale).problems == (
        "basis_rows of an undetermined certificate goes with pivot_columns (the rank proof); without them it must "
        "be null",)


@pytest.mark.parametrize(
    "report, problem",
    [
        ("x", "the report must be an object (a JSON dict), not str"),
        ([1], "the report must be an object (a JSON dict), not list"),
        (None, "the report must be an object (a JSON dict), not NoneType"),
        ({"verdict": "undetermined"}, "the certificate is missing"),
        ({"verdict": "undetermined", "certificate": "x"}, "the certificate must be an object"),
        ({"verdict": "undetermined", "certificate": {}, "equality_rows": "x"},
         "equality_rows must be a list of indices below 4"),
        ({"verdict": "undetermined", "certificate": {"motion": 5}, "equality_rows": []},
         "motion must be a list of 3 entries"),
        ({"verdict": "undetermined", "certificate": {"weights": {"a": 1}}, "equality_rows": []},
         "weights must be a list of 4 entries"),
        ({"verdict": "undetermined", "certificate": {}, "equality_rows": [], "free_cone": "x"},
         "free_cone must be an object with only 'lineality' and 'rays'"),
        ({"verdict": "undetermined", "certificate": {}, "equality_rows": [], "free_cone": {"lineality": 5}},
         "lineality must be a list, not int"),
        ({"verdict": "undetermined", "certificate": {}, "equality_rows": [], "free_cone": {"rays": [[0.5, 0, 0]]}},
         "rays[0][0]: 0.5 is not an exact number or expression (a string)"),
        ({"verdict": "form-closed", "certificate": {"weights": ["1"] * 4, "basis_rows": "x"},
          "equality_rows": [0, 1, 2, 3]}, "basis_rows must be a list of indices below 4"),
        ({"verdict": "undetermined", "path": "algebraic",
          "certificate": {"weights": ["1"] * 4, "basis_rows": [0, 2], "pivot_columns": [1.5]},
          "equality_rows": [0, 1, 2, 3]},
         "pivot_columns must be a list of indices below 3"),
        ({"g": "x"}, "report says g = 'x'; expected the integer 3 (the columns of M)"),
        ({"verdict": ["x"], "certificate": {"weights": ["1"] * 4}, "equality_rows": [0, 1, 2, 3]},
         "unknown verdict ['x']"),
    ],
)
def test_checker_refuses_malformed_reports_without_raising(report, problem):
    res = check_irrational_report(KER, report)
    assert not res.ok and res.problems == (problem,)


@pytest.mark.parametrize("matrix", ["x", [1, 2], [[]], [["1", "2"], ["1"]], 7])
def test_checker_refuses_a_malformed_matrix_without_raising(matrix, ker_report):
    res = check_irrational_report(matrix, ker_report)
    assert not res.ok and len(res.problems) == 1
