"""Reports of `certify MODEL` embed what they certified (issue 14, item 1): the model's name, its sha256,
the exact configuration and M; `check REPORT` verifies against the embedded M, `check REPORT --model MODEL`
also re-derives M (derivation code) and compares it."""

import hashlib
import json
from pathlib import Path

import pytest

from symclosure.cli import main

DERIVATIONS = Path(__file__).parents[2] / "derivations"
FIG3C = str(DERIVATIONS / "fig3c.toml")
FIG3D = str(DERIVATIONS / "fig3d.toml")
EQ41_M = [["1", "-1", "0"], ["-1", "0", "1"], ["0", "1", "0"], ["0", "0", "-1"]]


def _run(capsys, *argv):
    status = main(list(argv))
    out = capsys.readouterr()
    return status, out.out, out.err


@pytest.fixture(scope="module")
def fig3c_report():
    """The JSON report of `certify fig3c.toml --json` (made once: the model takes seconds to derive)."""
    import contextlib
    import io

    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        assert main(["certify", FIG3C, "--json"]) == 0
    return json.loads(buf.getvalue())


def _write(tmp_path, report, name="r.json"):
    p = tmp_path / name
    p.write_text(json.dumps(report))
    return str(p)


def test_certify_model_prints_name_configuration_and_m(capsys):
    status, out, _ = _run(capsys, "certify", FIG3C)
    assert status == 0
    lines = out.splitlines()
    assert lines[0] == f"{FIG3C}: Fig. 3c: geared differential, a worm drive on each jaw"
    assert lines[1] == "configuration: u_x = 0, x_1 = -1, x_2 = 1"
    assert lines[2] == "M (eq. 34): 4 rows over (u_x, x_1, x_2)"
    assert lines[3] == "  ( 1, -1,  0)   contact left (jaw1, phalanx 1)"
    assert lines[6] == "  ( 0,  0, -1)   unidirectional worm drive 2"
    assert "weights lambda = (1, 1, 1, 1)" in out and "basis rows 0, 1, 2 (" in out
    assert "['" not in out and "[[" not in out  # no Python reprs


def test_certify_model_at_prints_the_given_configuration(capsys):
    status, out, _ = _run(capsys, "certify", FIG3D, "--at", "u_x=1/2,x_1=-1/2,x_2=3/2")
    assert status == 0
    assert "configuration: u_x = 1/2, x_1 = -1/2, x_2 = 3/2" in out
    assert "verdict: not-form-closed (order 1)" in out


def test_json_embeds_model_name_digest_configuration_and_m(fig3c_report):
    r = fig3c_report
    assert r["M"] == EQ41_M  # eq. 41, exact strings as the matrix files write them
    assert r["model"] == {
        "name": "Fig. 3c: geared differential, a worm drive on each jaw",
        "file": FIG3C,
        "sha256": hashlib.sha256(Path(FIG3C).read_bytes()).hexdigest(),
        "configuration": {"u_x": "0", "x_1": "-1", "x_2": "1"},
    }


def test_check_without_matrix_uses_the_embedded_m(fig3c_report, tmp_path, capsys):
    status, out, _ = _run(capsys, "check", _write(tmp_path, fig3c_report))
    assert status == 0
    assert "certificate verified against the M embedded in the report: form-closed" in out
    assert "sha256 " + fig3c_report["model"]["sha256"] in out and "at u_x = 0, x_1 = -1, x_2 = 1" in out
    assert "give --model FILE.toml" in out  # says what this check does not prove


@pytest.mark.parametrize("edit, message", [
    (lambda r: r["M"][0].__setitem__(0, "2"), "weights^T M is not zero"),
    (lambda r: r["M"].pop(), "report says constraints = 4; expected the integer 3"),
    (lambda r: r["M"][1].__setitem__(2, 1), "the embedded M's entry [1][2] is 1; expected an exact number"),
    (lambda r: r["model"].__setitem__("sha256", "0" * 63), "model.sha256 must be 64 lowercase hexadecimal digits"),
    (lambda r: r["model"].__setitem__("extra", 1), "model has the unknown key 'extra'"),
    (lambda r: r["model"].pop("configuration"), "model has no configuration"),
    (lambda r: r["model"]["configuration"].__setitem__("x_1", -1), "model.configuration.x_1 must be an exact value"),
    (lambda r: r["model"]["configuration"].__setitem__("1x", "0"), "has the key '1x'; expected a coordinate name"),
])
def test_tampered_embedded_fields_fail(fig3c_report, tmp_path, capsys, edit, message):
    report = json.loads(json.dumps(fig3c_report))
    edit(report)
    status, out, _ = _run(capsys, "check", _write(tmp_path, report))
    assert status == 1
    assert "certificate FAILS" in out and message in out


def test_check_model_rederives_m_and_says_it_is_derivation_code(fig3c_report, tmp_path, capsys):
    status, out, _ = _run(capsys, "check", _write(tmp_path, fig3c_report), "--model", FIG3C)
    assert status == 0
    assert "M re-derived from" in out and "equal to the report's M" in out
    assert "derivation code (symclosure.model), not from the independent verifier" in out
    assert "as in the report" in out  # the file's sha256 is the report's


def test_a_consistent_forgery_passes_the_verifier_but_not_the_model(fig3c_report, tmp_path, capsys):
    """Row 3 doubled and its weight halved: still a valid certificate, but for another M than the model's."""
    report = json.loads(json.dumps(fig3c_report))
    report["M"][3] = ["0", "0", "-2"]
    report["certificate"]["weights"][3] = "1/2"
    path = _write(tmp_path, report)
    assert _run(capsys, "check", path)[0] == 0  # the certificate holds for the embedded M
    status, out, _ = _run(capsys, "check", path, "--model", FIG3C)
    assert status == 1
    assert "NOT the report's M (entry [3][2] is -1 in the model, -2 in the report)" in out
    assert "FAILS: the report is not about" in out


def test_check_model_against_another_model_fails(fig3c_report, tmp_path, capsys):
    status, out, _ = _run(capsys, "check", _write(tmp_path, fig3c_report), "--model", FIG3D)
    assert status == 1
    assert "NOT the report's M" in out and "is not the file the report was made from" in out


def test_check_matrix_with_a_model_file_says_what_to_give(fig3c_report, tmp_path, capsys):
    status, _, err = _run(capsys, "check", _write(tmp_path, fig3c_report), "--matrix", FIG3C)
    assert status == 2 and err.count("\n") == 1
    assert "a .toml file is a hand model or a constraint system, not a matrix file" in err
    assert f"give --model {FIG3C}" in err


def test_only_one_of_matrix_system_model(fig3c_report, tmp_path, capsys):
    status, _, err = _run(capsys, "check", _write(tmp_path, fig3c_report), "--model", FIG3C, "--system", FIG3D)
    assert status == 2 and "not --system and --model" in err


def test_old_reports_without_embedded_fields_check_as_before(fig3c_report, matrices_dir, tmp_path, capsys):
    old = {k: v for k, v in fig3c_report.items() if k not in ("M", "model", "rows")}
    path = _write(tmp_path, old)
    status, out, _ = _run(capsys, "check", path, "--matrix", str(matrices_dir / "eq41.json"))
    assert status == 0 and "certificate verified against" in out
    status, _, err = _run(capsys, "check", path)
    assert status == 2 and "the report embeds no M" in err and "--matrix FILE" in err
    status, out, _ = _run(capsys, "check", path, "--model", FIG3C)
    assert status == 0 and "the report embeds no M or configuration" in out


def test_matrix_file_reports_embed_m_and_check_matrix_compares(matrices_dir, tmp_path, capsys):
    eq41 = str(matrices_dir / "eq41.json")
    status, out, _ = _run(capsys, "certify", eq41, "--json")
    report = json.loads(out)
    assert report["M"] == EQ41_M and "model" not in report
    path = _write(tmp_path, report)
    assert _run(capsys, "check", path)[0] == 0
    assert _run(capsys, "check", path, "--matrix", eq41)[0] == 0
    report["M"][2][0] = "5"  # the embedded M is no longer the file's (the certificate still holds for the file's)
    status, out, _ = _run(capsys, "check", _write(tmp_path, report), "--matrix", eq41)
    assert status == 0  # the certificate holds for the file's M, and the output says the report was made for another
    assert "WARNING: the report's claim, its embedded M, is NOT what was verified: that M is not (or not provably) the matrix of" in out
    assert "entry [2][0] differs: '5' against '0'" in out


@pytest.fixture(scope="module")
def fig3d_order2_report():
    import contextlib
    import io

    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        assert main(["certify", FIG3D, "--json"]) == 0
    return json.loads(buf.getvalue())


def test_order2_report_from_a_model_embeds_it_and_checks(fig3d_order2_report, tmp_path, capsys):
    r = fig3d_order2_report
    assert r["order"] == 2 and r["verdict"] == "form-closed"
    assert r["model"]["configuration"] == {"u_x": "0", "x_1": "-1", "x_2": "1"}
    assert r["model"]["sha256"] == hashlib.sha256(Path(FIG3D).read_bytes()).hexdigest()
    path = _write(tmp_path, r)
    status, out, _ = _run(capsys, "check", path)
    assert status == 0 and "order-2 certificate verified: form-closed" in out and "model: Fig. 3d" in out
    status, out, _ = _run(capsys, "check", path, "--model", FIG3D)
    assert status == 0 and "re-derived from" in out
    assert "derivation code (symclosure.order2.from_model), not from the independent verifier" in out
    bad = json.loads(json.dumps(r))
    bad["model"]["sha256"] = "zz"
    status, out, _ = _run(capsys, "check", _write(tmp_path, bad))
    assert status == 1 and "model.sha256 must be 64 lowercase hexadecimal digits" in out


def test_order2_human_output_shows_configuration_and_m(capsys):
    status, out, _ = _run(capsys, "certify", FIG3D)
    assert status == 0
    assert "configuration: u_x = 0, x_1 = -1, x_2 = 1" in out
    assert "M (eq. 34): 3 rows over (u_x, x_1, x_2)" in out and "( 0, 5/8, -5/8)   unidirectional actuator" in out


def test_irrational_model_report_rechecks_with_its_model(tmp_path, capsys):
    fig4 = str(DERIVATIONS / "fig4.toml")
    status, out, _ = _run(capsys, "certify", fig4, "--at", "theta_1_1=30deg", "--json")
    report = json.loads(out)
    assert status == 0 and report["path"] != "rational"
    assert report["model"]["configuration"]["theta_1_1"] == "30deg"
    assert "sqrt(3)/2" in report["M"][0]
    path = _write(tmp_path, report)
    status, out, _ = _run(capsys, "check", path, "--model", fig4)
    assert status == 0 and "at theta_1_1 = 30deg, " in out and "equal to the report's M" in out
    report["model"]["configuration"]["theta_1_1"] = "90 deg"  # another configuration: another M
    status, out, _ = _run(capsys, "check", _write(tmp_path, report), "--model", fig4)
    assert status == 1 and "NOT the report's M" in out


def test_order2_report_with_other_functions_fails_against_the_model(fig3d_order2_report, tmp_path, capsys):
    bad = json.loads(json.dumps(fig3d_order2_report))
    bad["system"]["constraints"][0]["phi"] = "2*u_x - x_1"
    status, out, _ = _run(capsys, "check", _write(tmp_path, bad), "--model", FIG3D)
    assert status == 1 and "certificate FAILS against the constraint functions of" in out


def test_an_undecided_report_still_says_which_m(matrices_dir, tmp_path, capsys):
    status, out, _ = _run(capsys, "certify", str(matrices_dir / "irrational_transcendental.json"), "--json")
    report = json.loads(out)
    assert status == 0 and report["answer"] == "undecided"
    assert report["M"][0] == ["cos(7/10)", "sin(7/10)"]
    status, out, _ = _run(capsys, "check", _write(tmp_path, report))
    assert status == 1 and "it claims no verdict, so there is nothing to check" in out


def test_a_configuration_the_model_refuses_is_one_line_naming_both(fig3c_report, tmp_path, capsys):
    report = json.loads(json.dumps(fig3c_report))
    report["model"]["configuration"]["zz"] = "1"
    path = _write(tmp_path, report)
    status, _, err = _run(capsys, "check", path, "--model", FIG3C)
    assert status == 2 and err.count("\n") == 1
    assert f"{path}: re-deriving M from {FIG3C} at the report's configuration: " in err
    assert "unknown coordinate 'zz'" in err


def test_check_against_the_embedded_m_imports_no_solver(fig3c_report, tmp_path):
    """`check REPORT` on a rational report runs on the verifier alone: no sympy, mpmath, scipy or cdd (FLINT's exact
    integer matrices are the verifier's own, issue 15)."""
    import subprocess
    import sys

    path = _write(tmp_path, fig3c_report)
    code = ("import sys; from symclosure.cli import main; status = main(['check', sys.argv[1]]); "
            "heavy = sorted(m for m in sys.modules if m.split('.')[0] in ('sympy', 'mpmath', 'scipy', 'cdd')); "
            "print(status, heavy)")
    r = subprocess.run([sys.executable, "-c", code, path], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert r.stdout.splitlines()[-1] == "0 []"


# ---- check --model: bounded comparison, names, provenance warnings, clipped echoes (adversarial review) ----

FIG4 = str(DERIVATIONS / "fig4.toml")
_S = "(sqrt(2)+sqrt(3)+sqrt(5)+sqrt(7))"
_T = "(2*sqrt(2)+2*sqrt(3)+2*sqrt(5)+2*sqrt(7))"


@pytest.fixture(scope="module")
def fig4_30_report():
    """`certify fig4.toml --at theta_2_1=30deg --json`: M[1][0] is sqrt(3)/2."""
    import contextlib
    import io

    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        assert main(["certify", FIG4, "--at", "theta_2_1=30deg", "--json"]) == 0
    report = json.loads(buf.getvalue())
    assert report["M"][1][0] == "sqrt(3)/2"
    return report


def _with_entry(report, text):
    r = json.loads(json.dumps(report))
    r["M"][1][0] = text
    return r


def test_an_equal_entry_written_as_a_zero_identity_is_proved_by_the_separation_bound(fig4_30_report, tmp_path,
                                                                                      capsys):
    """sqrt(3)/2 + (a 60th-power identity that is 0): the derivation side used to expand it (minutes); a ball
    narrower than the separation bound of the difference proves it 0."""
    entry = f"sqrt(3)/2 + 2**60*{_S}**60 - {_T}**60"
    status, out, _ = _run(capsys, "check", _write(tmp_path, _with_entry(fig4_30_report, entry)), "--model", FIG4)
    assert status == 0, out
    assert "equal to the report's M" in out


def test_an_entry_whose_equality_cannot_be_proved_within_the_limits_fails_as_not_provably_equal(
        fig4_30_report, tmp_path, capsys):
    entry = f"sqrt(3)/2 + 2**600*{_S}**600 - {_T}**600"  # 0, but its zero test needs > MAX_ZERO_TEST_BITS
    path = _write(tmp_path, _with_entry(fig4_30_report, entry))
    assert _run(capsys, "check", path)[0] == 0  # the certificate itself holds for the embedded M
    status, out, _ = _run(capsys, "check", path, "--model", FIG4)
    assert status == 1
    assert "NOT the report's M (entry [1][0] is sqrt(3)/2 in the model" in out
    assert "not provably equal (its exact zero test needs more than symclosure.core.algebraic.MAX_ZERO_TEST_BITS" in out
    assert "FAILS: the report is not about" in out and "(its M differs)" in out


def test_a_transcendental_entry_beyond_the_expansion_limit_is_not_provably_equal(tmp_path, capsys):
    """With a transcendental difference only balls and a bounded exact cancellation may decide."""
    status, out, _ = _run(capsys, "certify", FIG4, "--at", "theta_2_1=1 rad", "--json")  # 1 radian: cos(1), sin(1)
    report = json.loads(out)
    assert status == 0 and report["M"][1][0] == "cos(1)"
    c, c2 = "(sin(1)+cos(1)+sin(2)+cos(2))", "(2*sin(1)+2*cos(1)+2*sin(2)+2*cos(2))"
    path = _write(tmp_path, _with_entry(report, f"cos(1) + 2**60*{c}**60 - {c2}**60"))
    status, out, _ = _run(capsys, "check", path, "--model", FIG4)
    assert status == 1
    assert "not provably equal (no ball up to 4096 bits separates them, and the expanded difference would exceed " \
           "symclosure.limits.MAX_OPERATORS = 1000 terms)" in out
    path = _write(tmp_path, _with_entry(report, "cos(1) + sin(1)**2 + cos(1)**2 - 1"))  # cos(1), by exact cancellation
    status, out, _ = _run(capsys, "check", path, "--model", FIG4)
    assert status == 0 and "equal to the report's M" in out


def test_check_model_compares_the_row_and_column_names(fig3c_report, tmp_path, capsys):
    report = json.loads(json.dumps(fig3c_report))
    report["columns"][1], report["columns"][2] = report["columns"][2], report["columns"][1]
    status, out, _ = _run(capsys, "check", _write(tmp_path, report), "--model", FIG3C)
    assert status == 1
    assert "columns of M re-derived from" in out and "NOT the report's (column 1 is 'x_1' in the model, 'x_2' in " \
                                                   "the report)" in out
    assert "(its column names differ)" in out
    report = json.loads(json.dumps(fig3c_report))
    report["rows"][0], report["rows"][2] = report["rows"][2], report["rows"][0]
    status, out, _ = _run(capsys, "check", _write(tmp_path, report), "--model", FIG3C)
    assert status == 1 and "rows of M re-derived from" in out and "(its row names differ)" in out


def test_check_model_warns_when_the_reports_model_is_not_the_one_verified(fig3c_report, tmp_path, capsys):
    report = json.loads(json.dumps(fig3c_report))
    report["model"].update(name="Some other hand", sha256="0" * 64, file="derivations/other.toml")
    status, out, _ = _run(capsys, "check", _write(tmp_path, report), "--model", FIG3C)
    assert status == 0  # the certificate is proved for the M checked
    warning = [line for line in out.splitlines() if line.lstrip().startswith("WARNING:")]
    assert len(warning) == 1, out
    assert "the report claims model 'Some other hand' (derivations/other.toml, sha256 " + "0" * 64 + ")" in warning[0]
    assert "that claim is NOT what was verified" in warning[0]
    assert "is not the file the report was made from" in warning[0]
    assert "the model is named 'Fig. 3c: geared differential, a worm drive on each jaw'" in warning[0]
    assert "as in the report" not in out


def test_check_matrix_warns_that_the_reports_model_m_is_not_what_was_verified(fig3c_report, tmp_path, capsys):
    m2 = tmp_path / "m2.json"
    m2.write_text(json.dumps({"M": [[2, -1, 0], [-2, 0, 1], [0, 1, 0], [0, 0, -1]]}))
    status, out, _ = _run(capsys, "check", _write(tmp_path, fig3c_report), "--matrix", str(m2))
    assert status == 0
    warning = [line for line in out.splitlines() if line.lstrip().startswith("WARNING:")]
    assert len(warning) == 1, out
    assert "the report's claim, its embedded M (the M of model 'Fig. 3c: geared differential, a worm drive on each " \
           "jaw', sha256 " + fig3c_report["model"]["sha256"] + "), is NOT what was verified" in warning[0]
    assert "entry [0][0] differs: '1' against '2'" in warning[0]


def test_a_long_configuration_value_is_clipped_in_the_output(fig3c_report, tmp_path, capsys):
    report = json.loads(json.dumps(fig3c_report))
    value = "(" * 99 + "-1" + ")" * 99  # x_1 = -1, written 200 characters long
    report["model"]["configuration"]["x_1"] = value
    report["M"][3] = ["0", "0", "-2"]  # and another M: the FAILS line echoes the configuration
    report["certificate"]["weights"][3] = "1/2"
    status, out, _ = _run(capsys, "check", _write(tmp_path, report), "--model", FIG3C)
    assert status == 1 and "FAILS: the report is not about" in out
    assert value not in out and "(200 characters)" in out
    assert max(len(line) for line in out.splitlines()) < 400
