"""Hostile inputs to the verifier (issue 11, hangs and crashes): each is refused or decided in seconds,
in one line naming the limit, never with a traceback or a whole huge number echoed back."""

import json
import os
from pathlib import Path

import pytest

from symclosure.cli import main
from symclosure.verify import inputs
from symclosure.verify.irrational import check_irrational_report
from symclosure.verify.order2 import check_second_order_report
from symclosure.verify.rational import check_report

DATA = Path(__file__).parent / "data"
ROOT = Path(__file__).resolve().parents[2]
MATRICES = ROOT / "derivations" / "matrices"
SEMIPRIME = 10007 * 99999999999999999999999999999999999999999999999999999989  # 59 digits; never factored


def _report(name):
    return json.loads((DATA / f"{name}.report.json").read_text())


def _matrix(name):
    return [[str(x) for x in row] for row in json.loads((MATRICES / f"{name}.json").read_text())["M"]]


@pytest.mark.parametrize("weight, limit", [
    ("10**10**10", "MAX_POWER"),
    ("9**9**9", "MAX_POWER"),
    (f"cos(2*pi/{SEMIPRIME})", "MAX_PI_DENOMINATOR"),
    ("sqrt(10**4000+1)", "MAX_DIGITS"),
    ("7" * 5000, "MAX_LITERAL_DIGITS"),
    ("-" * 2000 + "1", "MAX_NESTING"),
    ("(" * 1000 + "1" + ")" * 1000, "MAX_NESTING"),
])
def test_hostile_irrational_weights_are_refused_naming_the_limit(weight, limit):
    report = _report("irrational_eq55_rotated17")
    report["certificate"]["weights"][0] = weight
    result = check_irrational_report(_matrix("irrational_eq55_rotated17"), report)
    assert not result.ok and limit in result.problems[0], result.problems
    assert len(result.problems[0]) < 400


def test_hostile_irrational_entry_is_refused():
    M = _matrix("irrational_eq55_rotated17")
    report = _report("irrational_eq55_rotated17")
    for entry, limit in ((f"cos(2*pi/{SEMIPRIME})", "MAX_PI_DENOMINATOR"), ("sqrt(10**4000+1)", "MAX_DIGITS")):
        bad = [row[:] for row in M]
        bad[0][0] = entry
        result = check_irrational_report(bad, report)
        assert not result.ok and limit in result.problems[0], result.problems


def test_a_weight_of_huge_algebraic_degree_is_decided_by_intervals_not_a_minimal_polynomial():
    report = _report("fig3d")
    report["second_order"]["weights"][0] = "cos(2*pi/1000003)+5"
    result = check_second_order_report(report)
    assert not result.ok and "weights^T M is not zero" in result.problems[0], result.problems


def test_five_thousand_digit_weights_are_checked_exactly_and_not_echoed(tmp_path, capsys):
    report = _report("eq41")
    big = "1" + "0" * 4999
    report["certificate"]["weights"] = [big, big, big, big]  # still a valid proof (a positive multiple)
    assert check_report(_matrix("eq41"), report).ok
    report["certificate"]["weights"] = [big, big, big, "1" + "0" * 4998 + "1"]
    result = check_report(_matrix("eq41"), report)
    assert not result.ok and len(result.problems[0]) < 200, result.problems
    path = tmp_path / "r.json"  # the same as JSON integers, beyond Python's default int/str limit
    report["certificate"]["weights"] = ["BIG"] * 3 + ["BIG1"]
    path.write_text(json.dumps(report).replace('"BIG1"', big[:-1] + "1").replace('"BIG"', big))
    assert main(["check", str(path), "--matrix", str(MATRICES / "eq41.json")]) == 1
    out = capsys.readouterr().out
    assert len(out) < 1000 and "FAILS" in out


@pytest.mark.parametrize("text, limit", [
    ("[" * 1000 + "]" * 1000, "MAX_JSON_DEPTH"),
    ('{"verdict": ' * 1000 + "1" + "}" * 1000, "MAX_JSON_DEPTH"),
    ('{"g": ' + "9" * 200_000 + "}", "MAX_INT_DIGITS"),
    ('{"g": NaN}', "not an exact number"),
    ('{"g": 1, "g": 2}', "appears twice"),
])
def test_hostile_json_reports_are_exit_2(tmp_path, capsys, text, limit):
    path = tmp_path / "r.json"
    path.write_text(text)
    assert main(["check", str(path), "--matrix", str(MATRICES / "eq41.json")]) == 2
    err = capsys.readouterr().err
    assert limit in err and err.count("\n") == 1 and len(err) < 400


def test_a_huge_taylor_order_is_refused():
    report = _report("fig3b")
    report["second_order"]["escape"]["leading"][0] = {"order": 100000, "identically_zero": False}
    result = check_second_order_report(report)
    assert not result.ok and "MAX_TAYLOR_ORDER" in result.problems[0]


def test_non_regular_files_are_refused(tmp_path, capsys):
    fifo = tmp_path / "r.json"
    os.mkfifo(fifo)
    assert main(["check", str(fifo), "--matrix", str(MATRICES / "eq41.json")]) == 2
    assert "not a regular file (a FIFO)" in capsys.readouterr().err
    link = tmp_path / "m.json"
    link.symlink_to("/dev/zero")
    (tmp_path / "ok.json").write_text(json.dumps(_report("eq41")))
    assert main(["check", str(tmp_path / "ok.json"), "--matrix", str(link)]) == 2
    assert "a character device" in capsys.readouterr().err


def test_oversized_files_are_refused(tmp_path, monkeypatch):
    monkeypatch.setattr(inputs, "MAX_FILE_BYTES", 100)
    path = tmp_path / "r.json"
    path.write_text(" " * 200 + "{}")
    with pytest.raises(ValueError, match="MAX_FILE_BYTES"):
        inputs.read_json(path)


def test_matrix_files_json_and_csv(tmp_path):
    (tmp_path / "m.csv").write_text("# eq. 47\nu_x,x_1,x_2\n1,-1,0\n-1,0,1\n0,1,-1\n")
    m = inputs.read_matrix(tmp_path / "m.csv")
    assert m.column_names == ("u_x", "x_1", "x_2") and m.rows[2] == ("0", "1", "-1")
    (tmp_path / "m.json").write_text('{"M": [[0.5, "sqrt(3)/2"], [1, -2]], "rows": ["a", "b"]}')
    m = inputs.read_matrix(tmp_path / "m.json")
    assert m.rows == (("1/2", "sqrt(3)/2"), ("1", "-2")) and m.row_names == ("a", "b")
    (tmp_path / "long.csv").write_text("1," + "2" * 200_000 + "\n")
    with pytest.raises(ValueError, match="MAX_ENTRY_CHARS"):
        inputs.read_matrix(tmp_path / "long.csv")
    (tmp_path / "wide.csv").write_text("\n".join([",".join(["1"] * 3000)] * 2) + "\n")
    assert len(inputs.read_matrix(tmp_path / "wide.csv").rows[0]) == 3000
    for text, problem in (('{"M": [[1, 2], [3]]}', "row 1 has 1 entries"), ('{"M": [[true]]}', "expected a number"),
                          ('{"M": [[1]], "x": 1}', "unknown key")):
        (tmp_path / "bad.json").write_text(text)
        with pytest.raises(ValueError, match=problem):
            inputs.read_matrix(tmp_path / "bad.json")


def test_a_wide_csv_is_decided_in_the_verifier(tmp_path, capsys):
    """A 2 x 3000 CSV: the rows (1, ..., 1) and (-1, ..., -1) with weights (1, 1): undetermined, checked."""
    (tmp_path / "m.csv").write_text(",".join(["1"] * 3000) + "\n" + ",".join(["-1"] * 3000) + "\n")
    motion = ["1", "-1"] + ["0"] * 2998
    report = {"verdict": "undetermined", "g": 3000, "constraints": 2,
              "certificate": {"motion": motion, "weights": ["1", "1"], "basis_rows": None},
              "equality_rows": [0, 1], "free_cone": None, "path": "rational"}
    (tmp_path / "r.json").write_text(json.dumps(report))
    assert main(["check", str(tmp_path / "r.json"), "--matrix", str(tmp_path / "m.csv")]) == 0


def test_system_files_are_read_by_the_verifier(tmp_path):
    sf = inputs.read_system(ROOT / "derivations" / "second_order" / "fig3d.toml")
    assert sf.variables == ("u_x", "x_1", "x_2") and sf.relative == (False, False, True)
    assert isinstance(inputs.read_system(ROOT / "derivations" / "second_order" / "fig2b.toml"), inputs.PlanarBodyFile)
    (tmp_path / "s.toml").write_text('[system]\nvariables = ["x"]\n[[constraint]]\nphi = "x"\n[at]\n')
    with pytest.raises(ValueError, match="at: missing value for x"):
        inputs.read_system(tmp_path / "s.toml")
