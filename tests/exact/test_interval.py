"""Transcendental entries: strict verdicts by ball arithmetic, otherwise `undecided` (issue 3)."""

import json
from fractions import Fraction

import numpy as np
from scipy.optimize import linprog

from symclosure import Verdict, certify, check_report
from symclosure.core.certificate import Undecided
from symclosure.cli import main
from symclosure.exact.interval import MAX_PRECISION, enclose, precisions

C, S = "cos(7/10)", "sin(7/10)"


def float_lp_says_form_closed(A):
    """Numeric cross-check only: HiGHS looks for lambda >= 1 with lambda^T A = 0."""
    n, g = A.shape
    res = linprog(np.ones(n), A_eq=A.T, b_eq=np.zeros(g), bounds=[(1, None)] * n, method="highs")
    return res.status == 0


def test_not_form_closed_with_transcendental_entries():
    M = [[C, S], [S, f"-{C}"]]  # not scalable to rational: cos^2/sin^2 is not rational
    r = certify(M)
    assert r.verdict is Verdict.NOT_FORM_CLOSED and r.path == "interval"
    assert all(isinstance(x, Fraction) for x in r.certificate.motion)
    assert r.precision == 64
    assert check_report([[str(x) for x in row] for row in r.matrix], r.to_json()).ok


def test_form_closed_with_solved_weights():
    M = [[C, S], [S, f"-{C}"], ["-1", "0"], ["0", "1"], ["-1", "-1"]]
    r = certify(M)
    assert r.verdict is Verdict.FORM_CLOSED and r.path == "interval"
    w = r.certificate.weights
    assert sorted(i for i, x in enumerate(w) if x is None) == sorted(r.certificate.basis_rows)
    report = r.to_json()
    assert check_report([[str(x) for x in row] for row in r.matrix], report).ok
    report["certificate"]["weights"] = [None if x is None else "-1" for x in report["certificate"]["weights"]]
    assert not check_report([[str(x) for x in row] for row in r.matrix], report).ok


def test_near_degenerate_transcendental_where_the_float_lp_is_wrong():
    # Row 2 is -row 1 tilted by 10^-30: the three rows positively span the plane.
    M = [[C, S], [f"-{C}", f"-{S} + 1/10**30"], [S, f"-{C}"]]
    r = certify(M)
    assert r.verdict is Verdict.FORM_CLOSED and r.path == "interval" and r.precision == 128
    A = np.array([[float(enclose(x, 64).mid()) for x in row] for row in r.matrix])
    assert not float_lp_says_form_closed(A)


def test_degenerate_transcendental_is_undecided_never_undetermined(matrices_dir, capsys):
    M = [[C, S], [f"-{C}", f"-{S}"], [S, f"-{C}"]]
    u = certify(M)
    assert isinstance(u, Undecided) and not u.decided
    assert u.precision == MAX_PRECISION == 4096
    assert "degenerate" in u.reason and "c_1, c_2" in u.reason
    assert "exact algebraic entries" in u.needs
    assert u.to_json()["answer"] == "undecided" and u.to_json()["verdict"] is None
    assert main(["certify", str(matrices_dir / "irrational_transcendental.json")]) == 0
    out = capsys.readouterr().out
    assert out.splitlines()[1] == "undecided (no verdict): the input is not exact enough to decide"
    assert main(["certify", "--json", str(matrices_dir / "irrational_transcendental.json")]) == 0
    assert json.loads(capsys.readouterr().out)["answer"] == "undecided"


def test_exactly_cancelling_transcendental_scaling_is_undetermined():
    # A column scaling by 1/cos(7/10) makes it rational; the cancellation is symbolic and exact.
    r = certify([[C, 0], [f"-{C}", 0], [0, 1]])
    assert r.verdict is Verdict.UNDETERMINED and r.path == "scaled-to-rational"
    assert r.free_cone.rays == ((0, 1),) and r.free_cone.lineality == ()


def test_precision_schedule():
    assert list(precisions()) == [64, 128, 256, 512, 1024, 2048, 4096]
