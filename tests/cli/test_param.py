"""``--param NAME=VALUE`` on certify, show, plot, forces and derive (issue 13: a design variant without editing
the file), recorded in the report's model block and re-applied by ``check REPORT --model``."""

from __future__ import annotations

import contextlib
import io
import json
from pathlib import Path

import pytest

from symclosure.cli import main
from symclosure.verify.fields import check_model

ROOT = Path(__file__).resolve().parents[2]
WIDTH = ROOT / "tests" / "sweep" / "data" / "fig3d_width.toml"  # [parameters] width = 2; jaws at -+width/2


def _run(*argv) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main([str(a) for a in argv])
    return code, out.getvalue(), err.getvalue()


@pytest.fixture(scope="module")
def report(tmp_path_factory) -> Path:
    code, out, err = _run("certify", WIDTH, "--param", "width=3", "--json")
    assert code == 0, err
    path = tmp_path_factory.mktemp("param") / "width3.json"
    path.write_text(out)
    return path


def test_certify_applies_the_parameter_and_the_report_records_it(report):
    data = json.loads(report.read_text())
    assert data["model"]["parameters"] == {"width": "3"}
    assert data["model"]["configuration"] == {"u_x": "0", "x_1": "-3/2", "x_2": "3/2"}  # -width/2, width/2
    assert check_model(data["model"]) is None
    code, out, _ = _run("certify", WIDTH, "--param", "width=3")
    assert code == 0 and "x_1 = -3/2, x_2 = 3/2" in out


def test_without_param_the_report_has_no_parameters_block():
    code, out, _ = _run("certify", WIDTH, "--json")
    assert code == 0 and "parameters" not in json.loads(out)["model"]


def test_check_model_re_derives_with_the_reports_parameters(report):
    code, out, _ = _run("check", report, "--model", WIDTH)
    assert code == 0, out
    assert "parameters (--param, from the report): width = 3" in out


def test_a_tampered_parameter_is_not_verified(report, tmp_path):
    data = json.loads(report.read_text())
    data["model"]["parameters"] = {"width": "2"}  # the jaws at -+3/2 do not touch a box 2 wide
    forged = tmp_path / "forged.json"
    forged.write_text(json.dumps(data))
    code, out, err = _run("check", forged, "--model", WIDTH)
    assert code != 0 and "verified" not in out
    assert "does not touch" in err


@pytest.mark.parametrize("block, problem", [
    ({"parameters": {"width": 3}}, "model.parameters.width must be an exact value"),
    ({"parameters": {"wi dth": "3"}}, "model.parameters has the key"),
    ({"parameters": ["width=3"]}, "model.parameters must be an object"),
    ({"parameters": {"width": ""}}, "model.parameters.width must be an exact value"),
])
def test_the_verifier_checks_the_parameters_field(block, problem):
    base = {"name": "m", "sha256": "0" * 64, "configuration": {}}
    assert problem in check_model({**base, **block})


@pytest.mark.parametrize("argv, message", [
    (["certify", WIDTH, "--param", "wdth=3"], "--param wdth: unknown parameter; the model's parameters are width"),
    (["certify", WIDTH, "--param", "width"], "--param"),
    (["certify", WIDTH, "--param", "width=foo"], "width"),
    (["certify", ROOT / "derivations" / "matrices" / "eq41.json", "--param", "w=1"], "--param applies to hand models"),
    (["certify", ROOT / "derivations" / "second_order" / "fig2b.toml", "--param", "w=1"], "not to constraint systems"),
    (["show", WIDTH, "--param", "wdth=3"], "unknown parameter"),
    (["forces", WIDTH, "--param", "wdth=3"], "unknown parameter"),
])
def test_bad_param_is_one_line_exit_2(argv, message):
    code, out, err = _run(*argv)
    assert code == 2 and out == ""
    assert len(err.strip().splitlines()) == 1 and message in err and "Traceback" not in err
    assert str(argv[1]) in err or Path(argv[1]).name in err


def test_show_and_derive_use_the_parameter(tmp_path):
    code, out, _ = _run("show", WIDTH, "--param", "width=3")
    assert code == 0 and "M at u_x=0, x_1=-3/2, x_2=3/2 (3x3)" in out
    tex = tmp_path / "w3.tex"
    code, _, err = _run("derive", WIDTH, "--param", "width=3", "-o", tex)
    assert code == 0, err
    assert r"\frac{3}{2}" in tex.read_text()


def test_plot_refuses_param_on_a_constraint_system(tmp_path):
    code, _, err = _run("plot", ROOT / "derivations" / "second_order" / "fig2b.toml", "--param", "w=1",
                        "-o", tmp_path / "x.png")
    assert code == 2 and "not to constraint systems" in err and not (tmp_path / "x.png").exists()
