"""CLI entry points of model files (symclosure/model/commands.py)."""

import argparse
from pathlib import Path

import pytest
import sympy

from symclosure.errors import InputError
from symclosure.cli.show import add_arguments as add_show_arguments
from symclosure.model.commands import load_grasp_matrix, show_command

FIG3D = str(Path(__file__).resolve().parents[2] / "derivations" / "fig3d.toml")
FIG4 = str(Path(__file__).resolve().parents[2] / "derivations" / "fig4.toml")


def test_load_grasp_matrix_default_configuration_and_at():
    M, cols, rows = load_grasp_matrix(FIG3D, [])
    assert cols == ["u_x", "x_1", "x_2"]
    assert rows[-1] == "unidirectional actuator"
    assert M.row(2) == sympy.Matrix([[0, sympy.Rational(5, 8), -sympy.Rational(5, 8)]])
    M2, _, _ = load_grasp_matrix(FIG4, ["theta_2_1=tan_half:1/3,theta_2_2=tan_half:1/3"])
    assert all(v.is_Rational for v in M2) and M2 != load_grasp_matrix(FIG4, [])[0]


def test_irrational_configuration_gives_an_exact_algebraic_matrix():
    M, _, _ = load_grasp_matrix(FIG4, ["theta_2_1=30deg"])
    assert any(not v.is_Rational for v in M)
    assert any(v.has(sympy.sqrt(3)) for v in M)


def test_errors_name_the_file_and_the_key():
    with pytest.raises(InputError, match="fig4.toml: configuration: unknown coordinate 'theta_9'"):
        load_grasp_matrix(FIG4, ["theta_9=1"])
    with pytest.raises(InputError, match="--at 'theta_2_1'"):
        load_grasp_matrix(FIG4, ["theta_2_1"])


def test_show_prints_the_derived_matrices(capsys):
    p = argparse.ArgumentParser()
    add_show_arguments(p)
    assert show_command(p.parse_args([FIG4, "--at", "theta_2_1=tan_half:1/3"])) == 0
    out = capsys.readouterr().out
    for title in ("P = N^T G^T", "J = diag(J_k)", "S (eq. 23)", "K (eq. 26-32)", "palm rows", "M (eq. 34)", "M at "):
        assert title in out
    assert "theta_2_1=tan_half:1/3" in out
