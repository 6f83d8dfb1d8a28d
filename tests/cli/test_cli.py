"""The command line: summaries, JSON, re-checking, and one-line errors with exit status 2."""

import json
import subprocess
import sys

import pytest

from symclosure.cli import main


def test_certify_eq47_summary(matrices_dir, capsys):
    assert main(["certify", str(matrices_dir / "eq47.json")]) == 0
    out = capsys.readouterr().out
    assert "verdict: undetermined (order 1)" in out
    assert "u_x = x_1 = x_2" in out
    assert "g = 3" in out and "3 unilateral constraints" in out


def test_certify_json_contract(matrices_dir, capsys):
    assert main(["certify", "--json", str(matrices_dir / "eq41.json")]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["verdict"] == "form-closed"
    assert report["order"] == 1
    assert report["certificate"]["weights"] == ["1", "1", "1", "1"]
    assert report["certificate"]["basis_rows"] == [0, 1, 2]
    assert report["free_cone"] is None
    assert report["equality_rows"] == [0, 1, 2, 3]


def test_check_round_trip_and_tampering(matrices_dir, tmp_path, capsys):
    matrix = str(matrices_dir / "eq47.json")
    main(["certify", "--json", matrix])
    cert = tmp_path / "cert.json"
    cert.write_text(capsys.readouterr().out)
    assert main(["check", str(cert), "--matrix", matrix]) == 0
    assert "certificate verified" in capsys.readouterr().out
    report = json.loads(cert.read_text())
    report["certificate"]["weights"] = ["1", "1", "0"]
    cert.write_text(json.dumps(report))
    assert main(["check", str(cert), "--matrix", matrix]) == 1
    assert "certificate FAILS" in capsys.readouterr().out
    # A certificate checked against another matrix fails too.
    main(["certify", "--json", str(matrices_dir / "eq41.json")])
    cert.write_text(capsys.readouterr().out)
    assert main(["check", str(cert), "--matrix", matrix]) == 1


@pytest.mark.parametrize(
    "content, message",
    [("", "the file is empty"), ('{"M": [[1, "sqrt(-2)"]]}', "row 0, column 1: 'sqrt(-2)' is not a real number"),
     ('{"M": [[1, 2], [3]]}', "row 1 has 1 entries")],
)
def test_bad_input_is_one_line_exit_2(tmp_path, capsys, content, message):
    p = tmp_path / "m.json"
    p.write_text(content)
    assert main(["certify", str(p)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and message in err and str(p) in err and "Traceback" not in err


def test_missing_files(tmp_path, capsys):
    assert main(["certify", str(tmp_path / "nope.json")]) == 2
    assert "no such file" in capsys.readouterr().err
    assert main(["check", str(tmp_path / "nope.json"), "--matrix", str(tmp_path / "m.json")]) == 2
    assert "no such file" in capsys.readouterr().err


def test_installed_console_script_runs(matrices_dir):
    exe = [sys.executable, "-m", "symclosure.cli"]
    done = subprocess.run([*exe, "certify", str(matrices_dir / "fig3a.json")], capture_output=True, text=True)
    assert done.returncode == 0 and "verdict: form-closed" in done.stdout


def test_certify_a_hand_model_file(capsys):
    from tests.conftest import ROOT

    assert main(["certify", str(ROOT / "derivations" / "fig3d.toml")]) == 0
    out = capsys.readouterr().out
    # undetermined at first order (free along u_x = x_1 = x_2), so the model's own constraint functions
    # go on to order 2 (issue 12): form-closed with lambda = (5, 5, 8), as Table II says
    assert "first order (eq. 36-38): undetermined" in out and "verdict: form-closed (order 2)" in out
    assert "lambda = [5, 5, 8]" in out
    assert main(["certify", "--json", str(ROOT / "derivations" / "fig3c.toml")]) == 0
    assert json.loads(capsys.readouterr().out)["verdict"] == "form-closed"


def test_at_is_for_models_only(matrices_dir, capsys):
    assert main(["certify", str(matrices_dir / "eq47.json"), "--at", "x_1=0"]) == 2
    assert "--at applies to hand models" in capsys.readouterr().err


def test_show_prints_the_derived_matrices(capsys):
    from tests.conftest import ROOT

    assert main(["show", str(ROOT / "derivations" / "fig3c.toml")]) == 0
    out = capsys.readouterr().out
    assert "M (eq. 34)" in out and "K (eq. 26-32)" in out


def test_bad_model_configuration_is_exit_2(capsys):
    from tests.conftest import ROOT

    assert main(["certify", str(ROOT / "derivations" / "fig3d.toml"), "--at", "nonsense"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err


def test_constraint_system_is_certified_at_order_2_and_rechecked(tmp_path, capsys):
    from tests.conftest import ROOT

    system = str(ROOT / "derivations" / "second_order" / "fig3d.toml")
    assert main(["certify", system]) == 0
    assert "verdict: form-closed (order 2)" in capsys.readouterr().out
    assert main(["certify", "--json", system]) == 0
    cert = tmp_path / "o2.json"
    cert.write_text(capsys.readouterr().out)
    report = json.loads(cert.read_text())
    assert report["order"] == 2 and report["verdict"] == "form-closed"
    assert main(["check", str(cert), "--system", system]) == 0
    assert "order-2 certificate verified" in capsys.readouterr().out
    assert main(["check", str(cert)]) == 0  # against the functions the report holds, and it says so
    assert "no --system given: only the functions written in the report" in capsys.readouterr().out


def test_heuristic_is_for_constraint_systems_only(matrices_dir, capsys):
    assert main(["certify", str(matrices_dir / "eq47.json"), "--heuristic"]) == 2
    assert "--heuristic and --step apply to constraint-system files" in capsys.readouterr().err


def test_plot_writes_a_picture(tmp_path, capsys):
    from tests.conftest import ROOT

    out = tmp_path / "fig13.png"
    assert main(["plot", str(ROOT / "derivations" / "second_order" / "fig3d.toml"), "-o", str(out)]) == 0
    assert out.stat().st_size > 10_000 and out.read_bytes()[:4] == b"\x89PNG"


@pytest.mark.parametrize("command", [["certify"], ["show"], ["audit"], ["derive", "-o", "out.tex"], ["forces"]])
def test_a_binary_file_is_a_one_line_error(tmp_path, capsys, command):
    bad = tmp_path / ("bad.toml" if command[0] != "certify" else "bad.json")
    bad.write_bytes(b"\xff\xfe\x00binary")
    args = [command[0], str(bad), *command[1:]]
    if command[0] == "derive":
        args = ["derive", str(bad), "-o", str(tmp_path / "out.tex")]
    assert main(args) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "UTF-8" in err and "Traceback" not in err


def test_check_refuses_a_directory_and_two_targets(matrices_dir, tmp_path, capsys):
    assert main(["check", str(tmp_path), "--matrix", str(matrices_dir / "eq47.json")]) == 2
    assert "is a directory" in capsys.readouterr().err
    assert main(["check", "r.json", "--matrix", "m.json", "--system", "s.toml"]) == 2
    assert "not --matrix and --system" in capsys.readouterr().err


def test_derive_output_must_be_a_tex_file(tmp_path, capsys):
    from tests.conftest import ROOT

    model = str(ROOT / "derivations" / "fig3c.toml")
    assert main(["derive", model, "-o", str(tmp_path / "x.png")]) == 2
    assert "ending in .tex" in capsys.readouterr().err
    (tmp_path / "d.tex").mkdir()
    assert main(["derive", model, "-o", str(tmp_path / "d.tex")]) == 2
    assert "is a directory" in capsys.readouterr().err
    assert not (tmp_path / "x.png").exists()


def test_certify_help_names_every_input_kind_and_both_orders(capsys):
    with pytest.raises(SystemExit) as e:
        main(["certify", "--help"])
    assert e.value.code == 0
    text = " ".join(capsys.readouterr().out.split())
    assert "first order" in text and "order 2" in text and "first-order" not in text
    assert "constraint-system file" in text and "hand model" in text and "matrix file" in text


def test_summaries_print_vectors_as_tuples_not_python_lists(matrices_dir, capsys):
    for name in ("eq41.json", "eq47.json", "fig3a.json"):
        assert main(["certify", str(matrices_dir / name)]) == 0
        out = capsys.readouterr().out
        assert "[" not in out and "'" not in out, out
    assert main(["certify", str(matrices_dir / "irrational_eq55.json")]) == 0
    assert "free line  w = t (0, 0, 1), t real:  psi_z free" in capsys.readouterr().out
    assert main(["certify", str(matrices_dir / "eq47.json")]) == 0
    out = capsys.readouterr().out
    assert "  motion  w = (1, 1, 1)   M w = (0, 0, 0) >= 0" in out
    assert "free line  w = t (1, 1, 1), t real:  u_x = x_1 = x_2" in out
