"""The paper's matrices and the textbook example, with exact expected results."""

from fractions import Fraction as F

import pytest
import sympy

from symclosure import Verdict, certify, check_report
from symclosure.core.matrixfile import read_matrix

EQ41 = [[1, -1, 0], [-1, 0, 1], [0, 1, 0], [0, 0, -1]]
EQ47 = [[1, -1, 0], [-1, 0, 1], [0, 1, -1]]
FIG3A = [[1], [-1]]
EQ55_SCALED = [[0, 1, 0], [-3, -1, 0], [3, -1, 0]]
LYNCH_PARK_12_7 = [[0, -1, 0], [0, 0, -1], [-1, 1, 0], [2, 0, 1]]


@pytest.fixture(params=["auto", "exact"])
def method(request):
    return request.param


def test_eq41_fig3c_is_form_closed(method):
    r = certify(EQ41, columns=["u_x", "x_1", "x_2"], method=method)
    assert r.verdict is Verdict.FORM_CLOSED
    assert r.certificate.weights == (F(1), F(1), F(1), F(1))
    assert r.certificate.basis_rows == (0, 1, 2)
    assert r.equality_rows == (0, 1, 2, 3)
    assert r.free_cone is None


def test_eq47_fig3d_centred_is_undetermined_along_ux_x1_x2(method):
    r = certify(EQ47, columns=["u_x", "x_1", "x_2"], method=method)
    assert r.verdict is Verdict.UNDETERMINED
    assert r.equality_rows == (0, 1, 2)
    assert r.free_cone.lineality == ((F(1), F(1), F(1)),)
    assert r.free_cone.rays == ()
    assert r.certificate.weights == (F(1), F(1), F(1))
    assert r.certificate.motion in {(F(1), F(1), F(1)), (F(-1), F(-1), F(-1))}


def test_fig3a_is_form_closed(method):
    r = certify(FIG3A, method=method)
    assert r.verdict is Verdict.FORM_CLOSED
    assert r.certificate.weights == (F(1), F(1))
    assert r.certificate.basis_rows == (0,)


def test_eq55_scaled_is_undetermined_with_free_rotation_only(method):
    r = certify(EQ55_SCALED, columns=["u_x", "u_y", "psi_z"], method=method)
    assert r.verdict is Verdict.UNDETERMINED
    assert r.free_cone.lineality == ((F(0), F(0), F(1)),)
    assert r.free_cone.rays == ()
    assert r.certificate.weights == (F(2), F(1), F(1))


def test_lynch_park_example_12_7_is_form_closed(method):
    r = certify(LYNCH_PARK_12_7, method=method)
    assert r.verdict is Verdict.FORM_CLOSED
    assert r.certificate.weights == (F(2), F(1), F(2), F(1))


def test_not_form_closed_motion_is_strict(method):
    r = certify([[1, 0], [0, 1], [1, 1]], method=method)
    assert r.verdict is Verdict.NOT_FORM_CLOSED
    assert all(a * r.certificate.motion[0] + b * r.certificate.motion[1] > 0 for a, b in [(1, 0), (0, 1), (1, 1)])
    assert r.equality_rows == ()


def test_undetermined_with_rays_and_partial_equalities(method):
    # Rows 0 and 1 cancel (x = 0 on C); row 2 is strict somewhere: C = {x = 0, y >= 0} x R(z).
    r = certify([[1, 0, 0], [-1, 0, 0], [0, 1, 0]], columns=["x", "y", "z"], method=method)
    assert r.verdict is Verdict.UNDETERMINED
    assert r.equality_rows == (0, 1)
    assert r.free_cone.lineality == ((F(0), F(0), F(1)),)
    assert r.free_cone.rays == ((F(0), F(1), F(0)),)
    assert r.certificate.weights == (F(1), F(1), F(0))


def test_full_rank_but_not_positively_spanning_is_undetermined(method):
    # Fig. 3b's matrix is eq. 47; a rank-deficient example: x >= 0, -x >= 0 in R^2.
    r = certify([[1, 0], [-1, 0]], method=method)
    assert r.verdict is Verdict.UNDETERMINED
    assert r.free_cone.lineality == ((F(0), F(1)),)


def test_checked_matrix_files_give_the_papers_verdicts(matrices_dir):
    expected = {
        "eq41.json": "form-closed",
        "eq47.json": "undetermined",
        "fig3a.json": "form-closed",
        "eq55_scaled.json": "undetermined",
        "lynch_park_12_7.json": "form-closed",
    }
    for name, verdict in expected.items():
        src = read_matrix(matrices_dir / name)
        r = certify(src.matrix, columns=src.columns, rows=src.rows)
        assert r.verdict.value == verdict, name
        assert check_report([[str(x) for x in row] for row in src.matrix], r.to_json()).ok, name


def test_inputs_of_every_kind_agree():
    import numpy as np

    as_strings = [[str(x) for x in row] for row in EQ47]
    as_fractions = [[F(x) for x in row] for row in EQ47]
    as_sympy = sympy.Matrix(EQ47)
    as_numpy = np.array(as_fractions, dtype=object)
    as_int_numpy = np.array(EQ47)
    results = [certify(m) for m in (EQ47, as_strings, as_fractions, as_sympy, as_numpy, as_int_numpy)]
    assert {r.verdict for r in results} == {Verdict.UNDETERMINED}
    assert {r.free_cone for r in results} == {results[0].free_cone}


def test_huge_integer_entry_works():
    r = certify([[10**400, 0], [-1, 0], [0, 1], [0, -(10**400)]])
    assert r.verdict is Verdict.FORM_CLOSED
    assert r.certificate.weights == (F(1), F(10**400), F(10**400), F(1))


def test_json_report_has_the_contract_fields():
    r = certify(EQ47, columns=["u_x", "x_1", "x_2"]).to_json()
    assert r["verdict"] == "undetermined"
    assert r["order"] == 1
    assert r["g"] == 3
    assert r["constraints"] == 3
    assert r["certificate"] == {"motion": ["1", "1", "1"], "weights": ["1", "1", "1"], "basis_rows": None}
    assert r["free_cone"] == {"lineality": [["1", "1", "1"]], "rays": []}
    assert r["equality_rows"] == [0, 1, 2]


def test_certificates_with_thousands_of_digits_are_written_and_checked():
    # Distinct 12-digit denominators in every entry make exact weights legitimately huge.
    import random

    rng = random.Random(7)
    g, n = 18, 24
    rows = [[F(rng.randint(-10**13, 10**13), rng.randint(1, 10**12)) for _ in range(g)] for _ in range(n - 1)]
    rows.append([-sum((r[j] for r in rows), F(0)) for j in range(g)])
    r = certify(rows)
    assert r.verdict is Verdict.FORM_CLOSED
    report = r.to_json()
    assert max(len(x) for x in report["certificate"]["weights"]) > 4300
    assert check_report([[str(x) for x in row] for row in rows], report).ok


def test_an_lp_that_crashes_cddlibs_dual_simplex_is_still_decided():
    # eq. 47 with its third row tilted by 1e-15, disguised by a change of coordinates:
    # cddlib 0.94m's dual simplex segfaults on the exact LP of this system. The LP runs
    # in a child process, and the criss-cross method decides after the crash.
    M = [[-9, 6, 12], [3999999999999998, -999999999999997, -2999999999999997], [-5, -5, -5]]
    for method in ("auto", "exact"):
        assert certify(M, method=method).verdict is Verdict.NOT_FORM_CLOSED
