"""`-v` logs the steps of long commands to stderr with timestamps, through the logging module (issue 14, item 10);
without it nothing more is printed."""

import logging
import re
from pathlib import Path

import pytest

from symclosure.cli import main

DERIVATIONS = Path(__file__).parents[2] / "derivations"
EQ47 = str(DERIVATIONS / "matrices" / "eq47.json")
STAMP = r"\d{4}-\d\d-\d\d \d\d:\d\d:\d\d,\d{3} "


def _run(capsys, *argv):
    status = main(list(argv))
    out = capsys.readouterr()
    return status, out.out, out.err


def test_without_v_nothing_extra_is_printed(capsys):
    status, out, err = _run(capsys, "certify", EQ47)
    assert status == 0 and err == ""
    assert "verdict: undetermined (order 1)" in out


@pytest.mark.parametrize("argv", [["certify", EQ47, "-v"], ["-v", "certify", EQ47], ["certify", "--verbose", EQ47]])
def test_v_logs_the_steps_of_certify_and_leaves_stdout_alone(capsys, argv):
    plain = _run(capsys, "certify", EQ47)[1]
    status, out, err = _run(capsys, *argv)
    assert status == 0 and out == plain
    lines = err.splitlines()
    assert lines and all(re.match(STAMP + r"symclosure[.\w]* (INFO|DEBUG): ", line) for line in lines)
    assert "symclosure.cli.certify INFO: read matrix file " + EQ47 in err
    assert "symclosure.core.dispatch INFO: first order: M is 3 x 3, rational: a float LP proposes" in err
    assert "symclosure.core.dispatch INFO: undetermined, found by " in err
    assert "symclosure.core.dispatch INFO: independent verification (symclosure.verify)" in err
    assert "DEBUG" not in err


def test_vv_adds_debug_detail(capsys):
    status, _, err = _run(capsys, "certify", EQ47, "-vv")
    assert status == 0
    assert "symclosure.core.dispatch DEBUG: verified: weights >= 0, nonzero" in err


def test_exact_method_logs_exact_lps(capsys):
    status, _, err = _run(capsys, "certify", EQ47, "--method", "exact", "-v")
    assert status == 0 and "rational: exact LPs (cdd.gmp) only" in err and "found by exact LP (cdd.gmp)" in err


def test_logging_is_undone_after_main(capsys):
    logger = logging.getLogger("symclosure")
    before = (list(logger.handlers), logger.level)
    _run(capsys, "certify", EQ47, "-v")
    assert (list(logger.handlers), logger.level) == before
    assert _run(capsys, "certify", EQ47)[2] == ""  # a later run without -v prints nothing extra


def test_v_on_a_model_logs_load_derive_and_order_2(capsys):
    status, _, err = _run(capsys, "certify", str(DERIVATIONS / "fig3d.toml"), "-v")
    assert status == 0
    for step in ("symclosure.cli.certify INFO: load model ",
                 "symclosure.cli.certify INFO: derive M (eq. 34) of Fig. 3d: cable differential, unidirectional "
                 "actuator at u_x = 0, x_1 = -1, x_2 = 1",
                 "symclosure.cli.certify INFO: M is 3 x 3",
                 "symclosure.core.dispatch INFO: undetermined, found by",
                 "symclosure.cli.certify INFO: first order is undetermined: order 2 from the model's shapes",
                 "symclosure.cli.certify INFO: order 2: "):
        assert step in err, step


def test_v_logs_the_steps_of_check(tmp_path, capsys):
    status, out, _ = _run(capsys, "certify", EQ47, "--json")
    report = tmp_path / "r.json"
    report.write_text(out)
    status, out, err = _run(capsys, "check", str(report), "-v")
    assert status == 0 and "certificate verified" in out
    assert f"symclosure.cli.check INFO: read report {report}" in err
    assert "symclosure.cli.check INFO: verify the certificate against the embedded M (symclosure.verify)" in err
    assert _run(capsys, "check", str(report))[2] == ""
