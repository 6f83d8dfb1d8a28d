"""Forged and tampered reports (issue 11, soundness items 1, 3, 4): each is refused.

The genuine reports in ``tests/verify/data`` were made with ``symclosure certify --json``
(``derivations/second_order/fig2b.toml``, ``fig3d.toml`` and the matrices of
``derivations/matrices``); each test tampers with one and runs the independent checker
and ``symclosure check``. Z below is 0/0: ``(sin(1)**2+cos(1)**2-1)/(sin(2)**2+cos(2)**2-1)``.
Its numerator cancels exactly, and so does the numerator of anything that holds Z, which
is how a checker that tests only numerators was fooled.
"""

import argparse
import copy
import json
from pathlib import Path

import pytest

from symclosure.cli import main
from symclosure.cli.check import check_system
from symclosure.verify.order2 import check_second_order_report
from symclosure.verify.rational import check_report

DATA = Path(__file__).parent / "data"
ROOT = Path(__file__).resolve().parents[2]
SECOND = ROOT / "derivations" / "second_order"
MATRICES = ROOT / "derivations" / "matrices"
Z = "(sin(1)**2+cos(1)**2-1)/(sin(2)**2+cos(2)**2-1)"


def _report(name):
    return json.loads((DATA / f"{name}.report.json").read_text())


def _cli(tmp_path, report, *target):
    path = tmp_path / "forged.json"
    path.write_text(json.dumps(report))
    return main(["check", str(path), *target])


def _check_system(tmp_path, report, system=None):
    path = tmp_path / "r.json"
    path.write_text(json.dumps(report))
    return check_system(argparse.Namespace(certificate=str(path), system=system, matrix=None))


def _escape_through_zero_over_zero(report, direction):
    """Claim not-form-closed with an escape along which every phi 'cancels' because it holds Z."""
    report["verdict"] = "not-form-closed"
    so = report["second_order"]
    so["escape"] = {"direction": direction, "acceleration": ["0"] * len(direction),
                    "leading": [{"order": None, "coefficient": "0", "identically_zero": True}
                                for _ in report["system"]["constraints"]]}
    return report


@pytest.mark.parametrize("name, direction", [
    ("fig2b", [Z, "0", "1"]),
    ("fig3d", [f"1+{Z}"] * 3),
])
def test_zero_over_zero_escape_does_not_make_a_form_closed_grasp_open(name, direction, tmp_path, capsys):
    report = _escape_through_zero_over_zero(_report(name), direction)
    result = check_second_order_report(report)
    assert not result.ok and "not proved nonzero" in result.problems[0], result.problems
    if name == "fig3d":
        assert _cli(tmp_path, report, "--system", str(SECOND / "fig3d.toml")) == 1
    else:  # a [planar_body] file: checked against the functions written in the report
        assert _check_system(tmp_path, report) == 1
    assert "certificate FAILS" in capsys.readouterr().out


@pytest.mark.parametrize("field", ["weights", "minors"])
def test_zero_over_zero_numbers_are_refused(field):
    report = _report("fig3d")
    so = report["second_order"]
    if field == "weights":
        so["weights"] = [f"{w} + {Z}" for w in so["weights"]]
    else:
        so["minors"] = [f"{m} + {Z}" for m in so["minors"]]
    result = check_second_order_report(report)
    assert not result.ok and "not proved nonzero" in result.problems[0], result.problems


def test_zero_over_zero_in_a_constraint_function_is_refused():
    report = _report("fig3d")
    report["system"]["constraints"][0]["phi"] += f" + {Z}"
    result = check_second_order_report(report)
    assert not result.ok and "a denominator" in result.problems[0], result.problems


@pytest.mark.parametrize("name", ["fig2b", "fig3d"])
def test_a_verdict_weaker_than_its_evidence_is_refused(name, tmp_path, capsys):
    report = _report(name)
    report["verdict"] = "undetermined"
    result = check_second_order_report(report)
    assert not result.ok and "prove form-closure" in result.problems[0], result.problems


@pytest.mark.parametrize("name, path, value, problem", [
    ("fig3d", ("second_order", "inertia", "negative"), 0, "inertia"),
    ("fig3d", ("second_order", "form", 2, 2), "5", "form[2][2]"),
    ("fig3d", ("second_order", "weights_unique"), False, "weights_unique"),
    ("fig3d", ("matrix", 0, 0), "2", "matrix[0][0]"),
    ("fig3d", ("surprise",), 1, "unknown key"),
    ("fig3d", ("second_order", "surprise"), 1, "unknown key"),
    ("fig3b", ("second_order", "escape", "leading", 0, "coefficient"), "7", "coefficient"),
    ("fig3b", ("second_order", "escape", "leading", 0), {"order": 10**6, "coefficient": "1", "identically_zero": False},
     "MAX_TAYLOR_ORDER"),
    ("fig3b", ("second_order", "escape", "leading", 0), {"order": 10**10**4, "identically_zero": False},
     "MAX_TAYLOR_ORDER"),
    ("fig3d", ("second_order", "escape"), {"direction": ["1", "1", "1"], "acceleration": ["0", "0", "0"],
                                           "leading": []}, "no escape"),
])
def test_every_order2_field_is_checked(name, path, value, problem):
    report = _report(name)
    node = report
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value
    result = check_second_order_report(report)
    assert not result.ok and problem in result.problems[0], result.problems


def _matrix(name):
    return [[str(x) for x in row] for row in json.loads((MATRICES / f"{name}.json").read_text())["M"]]


@pytest.mark.parametrize("name, edit, problem", [
    ("eq41", lambda r: r.update(g=True), "g = True"),
    ("eq41", lambda r: r.update(constraints=True), "constraints = True"),
    ("eq41", lambda r: r.update(free_cone={"lineality": [["9", "9", "9"]], "rays": []}), "no free cone"),
    ("fig3a", lambda r: r.update(free_cone={"lineality": [], "rays": [["1", "0", "0"]]}), "no free cone"),
    ("eq41", lambda r: r.update(order=2), "order is 2"),
    ("eq41", lambda r: r.update(extra="x"), "unknown key 'extra'"),
    ("eq41", lambda r: r["certificate"].update(motion=["1", "1", "1"]), "has no motion"),
    ("eq47", lambda r: r["certificate"].update(pivot_columns=[0]), "pivot_columns"),
    ("eq47", lambda r: r.update(columns=["a"]), "columns must be"),
    ("eq47", lambda r: r["free_cone"].update(lineality=True), "free_cone.lineality must be a list"),  # found by fuzzing
    ("irrational_eq55", lambda r: r.update(g=True), "g = True"),
    ("irrational_eq55", lambda r: r["scaling"].update(rows=["-1", "2", "2"]), "scaling.rows[0]"),
    ("irrational_rectangle_154", lambda r: r.update(free_cone={"lineality": [], "rays": []}), "no free cone"),
])
def test_every_first_order_field_is_checked(name, edit, problem):
    report = copy.deepcopy(_report(name))
    edit(report)
    result = check_report(_matrix(name), report)
    assert not result.ok and problem in result.problems[0], result.problems


@pytest.mark.parametrize("name", ["eq41", "eq47", "eq55_scaled", "fig3a", "irrational_eq55",
                                  "irrational_eq55_rotated17", "irrational_rectangle_154", "lynch_park_12_7"])
def test_genuine_first_order_reports_pass_through_the_cli(name, tmp_path, capsys):
    assert _cli(tmp_path, _report(name), "--matrix", str(MATRICES / f"{name}.json")) == 0
    assert "certificate verified" in capsys.readouterr().out


@pytest.mark.parametrize("name, target", [("fig3d", "fig3d"), ("fig3b", "fig3b"), ("fig3d_off", "fig3d"),
                                          ("fig2b", None), ("fig2c", None), ("disc", None)])
def test_genuine_order2_reports_pass(name, target, tmp_path, capsys):
    system = None if target is None else str(SECOND / f"{target}.toml")
    assert _check_system(tmp_path, _report(name), system) == 0, capsys.readouterr().out


def test_wrong_kind_of_report_is_a_usage_error(tmp_path, capsys):
    """issue 14, item 2: a first-order report with --system, an order-2 report with --matrix: exit 2."""
    assert _cli(tmp_path, _report("eq47"), "--system", str(SECOND / "fig3d.toml")) == 2
    assert "a first-order report" in capsys.readouterr().err
    assert _cli(tmp_path, _report("fig3d"), "--matrix", str(MATRICES / "eq47.json")) == 2
    assert "an order-2 report" in capsys.readouterr().err


def test_a_planar_body_file_says_it_uses_the_derivation_code(tmp_path, capsys):
    assert _cli(tmp_path, _report("fig2b"), "--system", str(SECOND / "fig2b.toml")) == 0
    out = capsys.readouterr().out
    assert "verified: form-closed" in out and "derivation code" in out and "not from the independent verifier" in out
