"""Every kind of exit-2 refusal of every command names the input file, in one short line (issue 11).

For each command (certify, check, show, forces, plot, derive, audit, audit-paper) a small bad
input drives each refusal found in its code path (``raise InputError`` / ``raise LimitError``),
and the test asserts: exit status 2, exactly one line on stderr, the line names the bad file,
no traceback, and at most :data:`MAX_LINE` characters. A refusal whose message lives in a
module this test's author does not own is marked ``xfail(strict=True)`` naming that module:
when its owner makes it name the file, the strict xfail turns into a failure to remove the mark.
"""

from __future__ import annotations

import contextlib
import io
import json
from pathlib import Path

import pytest

from symclosure.cli import main

ROOT = Path(__file__).resolve().parents[2]
DERIVATIONS = ROOT / "derivations"
#: the longest refusal line accepted (a line of a terminal or two, never a whole echoed input)
MAX_LINE = 300

SYSTEM = (DERIVATIONS / "second_order" / "fig3b.toml").read_text()
BODY = (DERIVATIONS / "second_order" / "disc.toml").read_text()
MODEL = (DERIVATIONS / "fig2b.toml").read_text()
CATALOGUE = (ROOT / "catalogue" / "other_hands.toml").read_text()
OK_MATRIX = '{"M": [[1, -1]]}'


def _sub(text: str, old: str, new: str) -> str:
    assert old in text, old  # the base file still holds what the case changes
    return text.replace(old, new, 1)


def _owner(path: str):
    return pytest.mark.xfail(strict=True, reason=f"owner: {path}")


def _run(argv) -> tuple[object, str, str]:
    err, out = io.StringIO(), io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(out):
        try:
            status = main([str(a) for a in argv])
        except SystemExit as exc:
            status = exc.code
    return status, out.getvalue(), err.getvalue()


def _assert_refusal(argv, named: Path) -> str:
    status, _out, err = _run(argv)
    assert status == 2, (status, err)
    assert err.endswith("\n") and err.count("\n") == 1, err
    assert "Traceback" not in err, err
    assert str(named) in err, f"the message does not name {named}: {err}"
    # the temporary directory's path is pytest's, of any length: count the message around it
    assert len(err.rstrip("\n").replace(str(named), Path(named).name)) <= MAX_LINE, f"{len(err)} characters: {err}"
    return err


@pytest.fixture(scope="module")
def reports(tmp_path_factory):
    """A valid first-order report (of OK_MATRIX) and a valid order-2 report (of fig3b.toml)."""
    d = tmp_path_factory.mktemp("reports")
    (d / "ok.json").write_text(OK_MATRIX)
    status, out, err = _run(["certify", "--json", d / "ok.json"])
    assert status == 0, err
    (d / "order1.json").write_text(out)
    status, out, err = _run(["certify", "--json", DERIVATIONS / "second_order" / "fig3b.toml"])
    assert status == 0, err
    (d / "order2.json").write_text(out)
    return d


# -- matrix files: certify FILE and check REPORT --matrix FILE -----------------------------------
MATRICES = {
    "invalid JSON": ("m.json", "{"),
    "not an object": ("m.json", "[1, 2]"),
    "unknown key": ("m.json", '{"x": 1}'),
    "ragged rows": ("m.json", '{"M": [[1, 2], [1]]}'),
    "no rows": ("m.json", '{"M": []}'),
    "empty row": ("m.json", '{"M": [[]]}'),
    "M not a list": ("m.json", '{"M": "x"}'),
    "a boolean entry": ("m.json", '{"M": [[true]]}'),
    "repeated column names": ("m.json", '{"M": [[1, -1]], "columns": ["a", "a"]}'),
    "too few column names": ("m.json", '{"M": [[1, -1]], "columns": ["a"]}'),
    "repeated row names": ("m.json", '{"M": [[1], [2]], "rows": ["r", "r"]}'),
    "nested 1000 deep": ("m.json", "[" * 1000 + "]" * 1000),
    "a 100 kB bad entry": ("m.json", json.dumps({"M": [[{"x": "y" * 100_000}]]})),
    "not UTF-8": ("m.json", b"\xff\xfe"),
    "CSV ragged": ("m.csv", "1,2\n1\n"),
    "CSV empty": ("m.csv", ""),
    "CSV blank lines": ("m.csv", "\n\n"),
    "CSV repeated header": ("m.csv", "a,a\n1,2\n"),
    "CSV long field": ("m.csv", "1," + "2" * 200_000 + "\n"),
}
# what certify refuses but check reads and decides (a failed certificate, exit 1; or verified): no exit-2 cases there
CERTIFY_ONLY = {
    "unknown name": ("m.json", '{"M": [["foo"]]}'),
    "zoo": ("m.json", '{"M": [["zoo"]]}'),
    "division by zero": ("m.json", '{"M": [["1/0", "1"]]}'),
    "CSV unknown name": ("m.csv", "1,foo\n"),
    "a 5000-digit integer": ("m.json", '{"M": [[' + "7" * 5000 + "]]}"),
    "CSV wider than MAX_COLUMNS": ("m.csv", ",".join(["1"] * 3000) + "\n" + ",".join(["-1"] * 3000) + "\n"),
}


def _write(tmp_path: Path, name: str, content) -> Path:
    p = tmp_path / name
    if isinstance(content, bytes):
        p.write_bytes(content)
    else:
        p.write_text(content)
    return p


@pytest.mark.parametrize("case", sorted({**MATRICES, **CERTIFY_ONLY}))
def test_certify_a_bad_matrix_file(tmp_path, case):
    name, content = {**MATRICES, **CERTIFY_ONLY}[case]
    f = _write(tmp_path, name, content)
    _assert_refusal(["certify", f], f)


@pytest.mark.parametrize("case", sorted(MATRICES))
def test_check_a_bad_matrix_file(tmp_path, reports, case):
    name, content = MATRICES[case]
    f = _write(tmp_path, name, content)
    _assert_refusal(["check", reports / "order1.json", "--matrix", f], f)


def test_certify_files_that_are_no_matrix(tmp_path):
    _assert_refusal(["certify", tmp_path / "nope.json"], tmp_path / "nope.json")
    _assert_refusal(["certify", tmp_path], tmp_path)
    f = _write(tmp_path, "m.txt", "1,2\n")
    _assert_refusal(["certify", f], f)


def test_certify_options_that_do_not_apply_to_a_matrix(tmp_path):
    f = _write(tmp_path, "ok.json", OK_MATRIX)
    _assert_refusal(["certify", f, "--at", "x=1"], f)
    _assert_refusal(["certify", f, "--heuristic"], f)
    _assert_refusal(["certify", f, "--step", "1/10"], f)


# -- reports: check REPORT ... --------------------------------------------------------------------
REPORTS = {
    "invalid JSON": "{",
    "empty": "",
    "nested 1000 deep": "[" * 1000 + "]" * 1000,
    "not UTF-8": b"\xff",
    "a JSON array": "[1, 2]",
    "a JSON string": '"x"',
    "a JSON number": "1.5",
    "JSON null": "null",
}
NOT_AN_OBJECT = {"a JSON array": "got an array", "a JSON string": "got a string", "a JSON number": "got a number",
                 "JSON null": "got null"}


@pytest.mark.parametrize("option", [None, "--matrix", "--system", "--model"])
@pytest.mark.parametrize("case", sorted(NOT_AN_OBJECT))
def test_check_a_report_that_is_no_json_object(tmp_path, reports, case, option):
    f = _write(tmp_path, "r.json", REPORTS[case])
    other = {None: None, "--matrix": reports / "ok.json", "--system": DERIVATIONS / "second_order" / "fig3b.toml",
             "--model": DERIVATIONS / "fig2b.toml"}[option]
    err = _assert_refusal(["check", f] + ([option, other] if option else []), f)
    assert f"expected a JSON object (a report from certify --json), {NOT_AN_OBJECT[case]}" in err, err


@pytest.mark.parametrize("option", ["--matrix", "--system"])
@pytest.mark.parametrize("case", sorted(REPORTS))
def test_check_an_unreadable_report(tmp_path, reports, case, option):
    f = _write(tmp_path, "r.json", REPORTS[case])
    other = reports / "ok.json" if option == "--matrix" else DERIVATIONS / "second_order" / "fig3b.toml"
    _assert_refusal(["check", f, option, other], f)


def test_check_wrong_options_for_the_report(tmp_path, reports):
    one, two, system = reports / "order1.json", reports / "order2.json", DERIVATIONS / "second_order" / "fig3b.toml"
    _assert_refusal(["check", tmp_path / "nope.json", "--matrix", reports / "ok.json"], tmp_path / "nope.json")
    _assert_refusal(["check", one, "--matrix", reports / "ok.json", "--system", system], one)
    _assert_refusal(["check", two, "--matrix", reports / "ok.json"], two)
    _assert_refusal(["check", one, "--system", system], one)
    _assert_refusal(["check", one, "--matrix", tmp_path / "nope.json"], tmp_path / "nope.json")


# -- constraint-system files: certify FILE, check REPORT --system FILE, plot FILE --------------------
SYSTEMS = {
    "invalid TOML": "[system\n",
    "only an unknown table": "[x]\na = 1\n",
    "repeated constraint names": _sub(SYSTEM, 'name = "right"', 'name = "left"'),
    "repeated variables": _sub(SYSTEM, 'variables = ["u_x", "x_1", "x_2"]', 'variables = ["u_x", "u_x", "x_2"]'),
    "no variables": _sub(SYSTEM, 'variables = ["u_x", "x_1", "x_2"]', ""),
    "an empty phi": _sub(SYSTEM, 'phi = "u_x - 1 - x_1"', 'phi = ""'),
    "an unknown name in phi": _sub(SYSTEM, 'phi = "u_x - 1 - x_1"', 'phi = "u_x - 1 - foo"'),
    "Abs in phi": _sub(SYSTEM, 'phi = "u_x - 1 - x_1"', 'phi = "Abs(u_x) - 1 - x_1"'),
    "a division by zero in phi": _sub(SYSTEM, 'phi = "u_x - 1 - x_1"', 'phi = "1/0 + x_1"'),
    "a missing [at] value": _sub(SYSTEM, "x_2 = 1\n", ""),
    "a bad [at] value": _sub(SYSTEM, "x_2 = 1\n", 'x_2 = "foo"\n'),
    "an unknown [at] key": SYSTEM + "y = 1\n",
    "an unknown [system] key": _sub(SYSTEM, "[system]", "[system]\nfoo = 1"),
    "a planar body point of one entry": _sub(BODY, 'point = ["0", "-1"]', 'point = ["0"]'),
    "a planar body radius that is no number": _sub(BODY, 'object_radius = "1"', 'object_radius = "foo"'),
    "an unknown planar body key": _sub(BODY, 'finger_radius = "0"', 'finger_radius = "0"\nbogus = 1'),
    "not UTF-8": b"[system]\n\xff",
}
NOT_ACTIVE = {  # a constraint not active at w0: certify and plot refuse it; check finds the report wrong (exit 1)
    "phi(w0) = 5": _sub(SYSTEM, 'phi = "u_x - 1 - x_1"', "phi = 5"),
    "phi(w0) = 6": _sub(SYSTEM, "x_2 = 1\n", "x_2 = 7\n"),
}


@pytest.mark.parametrize("case", sorted({**SYSTEMS, **NOT_ACTIVE}))
def test_certify_a_bad_constraint_system(tmp_path, case):
    f = _write(tmp_path, "s.toml", {**SYSTEMS, **NOT_ACTIVE}[case])
    _assert_refusal(["certify", f], f)


@pytest.mark.parametrize("case", sorted(SYSTEMS))
def test_check_against_a_bad_constraint_system(tmp_path, reports, case):
    f = _write(tmp_path, "s.toml", SYSTEMS[case])
    _assert_refusal(["check", reports / "order2.json", "--system", f], f)


@pytest.mark.parametrize("case", sorted({**SYSTEMS, **NOT_ACTIVE}))
def test_plot_a_bad_constraint_system(tmp_path, case):
    f = _write(tmp_path, "s.toml", {**SYSTEMS, **NOT_ACTIVE}[case])
    _assert_refusal(["plot", f, "-o", tmp_path / "o.png", "--no-neighbours"], f)
    assert not (tmp_path / "o.png").exists()


def test_plot_files_and_outputs(tmp_path):
    f = _write(tmp_path, "s.toml", SYSTEM)
    _assert_refusal(["plot", tmp_path / "nope.toml", "-o", tmp_path / "o.png"], tmp_path / "nope.toml")
    _assert_refusal(["plot", f, "-o", tmp_path / "o.gif"], tmp_path / "o.gif")


def test_certify_a_system_with_a_bad_series_order(tmp_path):
    f = _write(tmp_path, "s.toml", SYSTEM)
    err = _assert_refusal(["certify", f, "--series-order", "0"], "--series-order")
    assert "integer order >= 2" in err


@pytest.mark.parametrize("argv, needle", [
    (["--at", "q=1"], "--at: unknown variable 'q'; expected one of u_x, x_1, x_2"),
    (["--at", "u_x=foo"], "--at: u_x: unknown name 'foo'"),
    (["--at", "u_x"], "--at 'u_x': expected name=value"),
    (["--at", "q" * 100_000 + "=1"], "(100,000 characters)"),
    (["--heuristic", "--step", "foo"], "--step: unknown name 'foo'"),
    (["--heuristic", "--step=-1/10"], "--step: '-1/10'; expected a positive exact rational"),
    (["--step", "1/10"], "--step is the step of the §V neighbour study: give it with --heuristic"),
], ids=["unknown --at", "bad --at", "--at without =", "a 100 kB --at name", "bad --step", "negative --step",
        "--step without --heuristic"])
def test_certify_a_system_with_bad_options(tmp_path, argv, needle):
    f = _write(tmp_path, "s.toml", SYSTEM)
    err = _assert_refusal(["certify", f, *argv], f)
    assert needle in err, err


@pytest.mark.parametrize("argv, needle", [
    (["--at", "zz=1"], "--at: unknown variable 'zz'"),
    (["--at", "zz"], "--at 'zz': expected name=value"),
    (["--step", "foo"], "--step: unknown name 'foo'"),
    (["--step", "0"], "--step: '0'; expected a positive exact rational"),
], ids=["unknown --at", "--at without =", "bad --step", "zero --step"])
def test_plot_a_system_with_bad_options(tmp_path, argv, needle):
    f = _write(tmp_path, "s.toml", SYSTEM)
    err = _assert_refusal(["plot", f, "-o", tmp_path / "o.png", *argv], f)
    assert needle in err, err
    assert not (tmp_path / "o.png").exists()


@pytest.mark.parametrize("content, needle", [
    ('[system]\nvariables = ["x"]\n[at]\nx = 0\n', "expected one or more [[constraint]] tables"),
    ('[system]\n[[constraint]]\nphi = "x"\n[at]\nx = 0\n', "system: missing key 'variables'"),
    ('[[constraint]]\nphi = "x"\n[at]\nx = 0\n', "no [system] table; expected [system] with variables"),
], ids=["no [[constraint]]", "no variables", "no [system]"])
def test_plot_a_constraint_system_missing_a_table(tmp_path, content, needle):
    """A system file missing a table is refused as a system file, not read as a hand model."""
    f = _write(tmp_path, "s.toml", content)
    err = _assert_refusal(["plot", f, "-o", tmp_path / "o.png"], f)
    assert needle in err and "model" not in err, err


@pytest.mark.parametrize("content, needle", [
    ('[system]\nvariables = ["x"]\n[at]\nx = 0\n', "expected one or more [[constraint]] tables"),
    ('[[constraint]]\nphi = "x"\n[at]\nx = 0\n', "no [system] table; expected [system] with variables"),
], ids=["no [[constraint]]", "no [system]"])
def test_certify_a_constraint_system_missing_a_table(tmp_path, content, needle):
    """certify tells a system file by the same tables as plot: refused as a system file, not read as a model."""
    f = _write(tmp_path, "s.toml", content)
    err = _assert_refusal(["certify", f], f)
    assert needle in err and "model" not in err, err


# -- hand models: certify, show, forces, derive, plot MODEL.toml -----------------------------------
MODELS = {
    "invalid TOML": "[model\n",
    "an unknown table": _sub(MODEL, "[model]", "[modelx]"),
    "no fingers or contacts": "[model]\nname = 'x'\n[object]\nmotions = 'planar'\n",
    "a contact on an unknown finger": _sub(MODEL, 'finger = "c1"', 'finger = "c9"'),
    "a contact on phalanx 5 of 1": _sub(MODEL, "phalanx = 1", "phalanx = 5"),
    "a contact at location -2": _sub(MODEL, "location = 0", "location = -2"),
    "an unknown joint kind": _sub(MODEL, 'kind = "prismatic"', 'kind = "spring"'),
    "a finger named twice": _sub(MODEL, 'name = "c2"', 'name = "c1"'),
    "a joint named twice": _sub(MODEL, 'name = "x_2"', 'name = "x_1"'),
    "a zero normal": _sub(MODEL, "normal = [1, 0, 0]", "normal = [0, 0, 0]"),
    "a normal of two entries": _sub(MODEL, "normal = [1, 0, 0]", "normal = [1, 0]"),
    "a rotation that is no angle": _sub(MODEL, 'z = "90 deg"', 'z = "foo"'),
    "a position of two entries": _sub(MODEL, "position = [0, -1, 0]", "position = [0, -1]"),
    "unknown motions": _sub(MODEL, 'motions = "planar"', 'motions = "wobbly"'),
    "two lengths for one joint": _sub(MODEL, "lengths = [0]", "lengths = [0, 1]"),
    "a length that is no number": _sub(MODEL, "lengths = [0]", 'lengths = ["x"]'),
    "not UTF-8": b"[model]\n\xff",
    "a matrix file given as a model": OK_MATRIX,
}
COMMANDS = {
    "certify": lambda f, d: ["certify", f],
    "show": lambda f, d: ["show", f],
    "forces": lambda f, d: ["forces", f],
    "derive": lambda f, d: ["derive", f, "-o", d / "o.tex"],
    "plot": lambda f, d: ["plot", f, "-o", d / "o.png", "--no-neighbours"],
}


@pytest.mark.parametrize("command", sorted(COMMANDS))
@pytest.mark.parametrize("case", sorted(MODELS))
def test_a_bad_model_file(tmp_path, command, case):
    f = _write(tmp_path, "h.toml", MODELS[case])
    _assert_refusal(COMMANDS[command](f, tmp_path), f)


@pytest.mark.parametrize("command", sorted(COMMANDS))
def test_a_missing_model_file(tmp_path, command):
    f = tmp_path / "nope.toml"
    _assert_refusal(COMMANDS[command](f, tmp_path), f)


# parse_assignments names what its caller passes as ``where``: every command passes "FILE: --at"


@pytest.mark.parametrize("command, at", [
    ("certify", "q=1"), ("certify", "x_1=foo"),
    ("certify", "x_1"),
    ("show", "q=1"), ("show", "x_1=foo"), ("show", "x_1"), ("show", "x_1=1,x_1=2"),
    ("show", "x" * 100_000), ("show", "x" * 100_000 + "=1," + "x" * 100_000 + "=2"),
    ("show", "q" * 100_000 + "=1"), ("forces", "q" * 100_000 + "=1"),
    ("forces", "q=1"), ("forces", "x_1=foo"), ("forces", "x_1"), ("forces", "x_1=I"), ("forces", "psi_z=30"),
    ("derive", "q=1"), ("derive", "x_1=foo"),
    ("derive", "x_1"),
    ("plot", "q=1"), ("plot", "x_1=foo"), ("plot", "x_1"),
])
def test_a_bad_configuration_of_a_model(tmp_path, command, at):
    f = _write(tmp_path, "h.toml", MODEL)
    _assert_refusal([*COMMANDS[command](f, tmp_path), "--at", at], f)


def test_forces_reads_every_at_value_even_one_no_driven_finger_uses(tmp_path):
    """fig2b.toml has no finger drive: a bad --at value used to be ignored (exit 0)."""
    f = _write(tmp_path, "h.toml", MODEL)
    assert "--at x_1: unknown name 'foo'" in _assert_refusal(["forces", f, "--at", "x_1=foo"], f)
    assert "--at psi_z = 30: an angle needs a unit" in _assert_refusal(["forces", f, "--at", "psi_z=30"], f)
    status, out, err = _run(["forces", f, "--at", "x_1=1/2, psi_z=0"])
    assert (status, err) == (0, "") and "no underactuated drive" in out


def test_show_symbolic_with_a_configuration(tmp_path):
    f = _write(tmp_path, "h.toml", MODEL)
    assert "--symbolic" in _assert_refusal(["show", f, "--symbolic", "--at", "x_1=1"], f)


@pytest.mark.parametrize("argv", [
    ["--torques", "c1=foo"], ["--torques", "c9=1"], ["--torques", "c1=1,2,3"], ["--finger", "c9"],
])
def test_forces_with_bad_torques_or_finger(tmp_path, argv):
    f = _write(tmp_path, "h.toml", MODEL)
    _assert_refusal(["forces", f, *argv], f)


def test_derive_to_a_bad_output(tmp_path):
    f = _write(tmp_path, "h.toml", MODEL)
    _assert_refusal(["derive", f, "-o", tmp_path / "o.png"], tmp_path / "o.png")
    _assert_refusal(["derive", f, "-o", tmp_path / "nodir" / "o.tex"], tmp_path / "nodir" / "o.tex")


# -- catalogues: audit CATALOGUE ------------------------------------------------------------------
CATALOGUES = {
    "invalid TOML": ("c.toml", "[catalogue\n"),
    "no source": ("c.toml", "[catalogue]\ntitle = 'x'\n"),
    "an unknown hand field": ("c.toml", _sub(CATALOGUE, "fingers = 4", "fingers = 4\nbogus = 1")),
    "a dof that is no count": ("c.toml", _sub(CATALOGUE, "dof = 19", 'dof = "many"')),
    "a negative dof": ("c.toml", _sub(CATALOGUE, "dof = 19", "dof = -3")),
    "a 5000-digit dof": ("c.toml", _sub(CATALOGUE, "dof = 19", "dof = " + "9" * 5000)),
    "a 100 kB bad value": ("c.toml", _sub(CATALOGUE, "dof = 19", 'dof = "' + "y" * 100_000 + '"')),
    "a hand named twice": ("c.toml", _sub(CATALOGUE, 'name = "Pisa/IIT SoftHand"', 'name = "Yale OpenHand Model T"')),
    "mechanisms that are no table": ("c.toml", _sub(CATALOGUE, 'mechanisms = "unknown"', 'mechanisms = "gears"')),
    "a year that is no count": ("c.toml", _sub(CATALOGUE, "year = 2013", 'year = "x"')),
    "evidence for an unknown field": ("c.toml", _sub(CATALOGUE, 'fingers = "It consists', 'nonsense = "It consists')),
    "TOML nested 1000 deep": ("c.toml", "a = " + "[" * 1000 + "]" * 1000 + "\n"),
    "invalid JSON": ("c.json", "{"),
    "JSON nested 1000 deep": ("c.json", "[" * 1000 + "]" * 1000),
    "a 5000-digit JSON integer": ("c.json", '{"catalogue": {"title": "t", "source": "s"}, "hand": [{"dof": '
                                  + "9" * 5000 + "}]}"),
    "JSON NaN": ("c.json", '{"catalogue": {"title": "t", "source": "s"}, "hand": [{"dof": NaN}]}'),
    "a JSON list": ("c.json", "[1]"),
    "not UTF-8": ("c.toml", b"\xff"),
    "neither TOML nor JSON": ("c.txt", "x"),
}


@pytest.mark.parametrize("case", sorted(CATALOGUES))
def test_audit_a_bad_catalogue(tmp_path, case):
    name, content = CATALOGUES[case]
    f = _write(tmp_path, name, content)
    _assert_refusal(["audit", f], f)


def test_audit_a_missing_catalogue(tmp_path):
    _assert_refusal(["audit", tmp_path / "nope.toml"], tmp_path / "nope.toml")


@pytest.mark.parametrize("d", ["0", "7", "--d=-3", "x", "2.5", "", "--d=--", "\u0663", "9" * 5000])
def test_audit_a_bad_dimension(d):
    """d of eq. 54 is the dimension of the object's configuration space: 1 to 6 (a rigid body has six motions)."""
    option = [d] if d.startswith("--d=") else ["--d", d]
    err = _assert_refusal(["audit", ROOT / "catalogue" / "other_hands.toml", *option], "--d")
    assert "expected an object dimension 1 to 6" in err and len(err) < MAX_LINE, err


@pytest.mark.parametrize("d", ["1", "2", "4", "5"])
def test_audit_a_dimension_below_six(d):
    """Fewer than six object motions are studied (Fig. 3: d = 1); a model's object.motions may list any 1 to 6 of them."""
    status, out, err = _run(["audit", ROOT / "catalogue" / "other_hands.toml", "--d", d, "--format", "json"])
    assert status == 0 and err == "", err
    assert json.loads(out)["d"] == [int(d)]


# -- audit-paper --seed FILE ----------------------------------------------------------------------
@pytest.mark.parametrize("name, content", [
    ("nope.txt", None), ("seed.txt", b"\xff\xfe"), ("seed.txt", ""), ("seed.txt", "  \n"),
], ids=["missing", "not UTF-8", "empty", "blank"])
def test_audit_paper_a_bad_seed(tmp_path, name, content):
    f = tmp_path / name if content is None else _write(tmp_path, name, content)
    _assert_refusal(["audit-paper", "--seed", f], f)


def test_audit_paper_a_seed_that_is_a_directory(tmp_path):
    _assert_refusal(["audit-paper", "--seed", tmp_path], tmp_path)


def test_audit_paper_an_unknown_claim():
    err = _assert_refusal(["audit-paper", "--only", "NOPE"], "symclosure/paper/claims.toml")
    assert "'NOPE'" in err


# -- limits (LimitError): each names the file and the limit -----------------------------------------
def test_an_input_over_the_size_limit(tmp_path, monkeypatch, reports):
    from symclosure import limits
    from symclosure.verify import inputs

    f = _write(tmp_path, "m.json", '{"M": [[1, -1], [2, -2]]}')
    monkeypatch.setattr(limits, "MAX_INPUT_BYTES", 10)
    err = _assert_refusal(["certify", f], f)
    assert "MAX_INPUT_BYTES" in err
    monkeypatch.setattr(inputs, "MAX_FILE_BYTES", 10)
    err = _assert_refusal(["check", reports / "order1.json", "--matrix", f], reports / "order1.json")
    assert "MAX_FILE_BYTES" in err


def test_a_matrix_over_the_row_limit(tmp_path, monkeypatch):
    from symclosure import limits

    monkeypatch.setattr(limits, "MAX_ROWS", 2)
    f = _write(tmp_path, "m.json", '{"M": [[1], [2], [-3]]}')
    err = _assert_refusal(["certify", f], f)
    assert "MAX_ROWS" in err


@pytest.mark.parametrize("entry, needle", [
    ("2**100000", "raises to a power beyond"),
    ("cos(2*pi/1000000007) - 2", "denominator over the limit"),
])
def test_an_entry_beyond_an_exact_limit(tmp_path, entry, needle):
    f = _write(tmp_path, "m.json", json.dumps({"M": [[entry, "1"], ["-1", "-1"]]}))
    err = _assert_refusal(["certify", f], f)
    assert needle in err


def test_certify_a_system_with_a_step_of_too_many_digits(tmp_path):
    f = _write(tmp_path, "s.toml", _sub(SYSTEM, "[at]", '[heuristic]\nstep = "1e-40"\n[at]'))
    err = _assert_refusal(["certify", f, "--heuristic"], f)
    assert "MAX_STEP_DIGITS" in err
