"""Pictures of Figs. 8-13 (issue 7, part 4): files are written and readable."""

import argparse
from pathlib import Path

import pytest

from symclosure import InputError
from symclosure.order2.constraints import system_from_text
from symclosure.order2.systemfile import load_system
from symclosure.cli.plot import add_arguments as add_plot_arguments
from symclosure.plot import plot_command, plot_matrices, plot_system

ROOT = Path(__file__).resolve().parents[1]
SECOND = ROOT / "derivations" / "second_order"


def _is_png(p):
    return p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("name", ["fig2b", "fig3d"])
def test_png_and_pdf_for_g3_with_neighbours(tmp_path, name):
    paths = plot_system(load_system(SECOND / f"{name}.toml"), [tmp_path / "a.png", tmp_path / "a.pdf"])
    assert [p.name for p in paths] == ["a.png", "a.pdf"]
    assert _is_png(paths[0]) and paths[1].read_bytes()[:5] == b"%PDF-"


def test_g2_and_g1(tmp_path):
    s2 = system_from_text(["x", "y"], ["y - x**2", "2*x**2 - y"], [0, 0])
    assert _is_png(plot_system(s2, tmp_path / "g2.png")[0])
    s1 = system_from_text(["x"], ["x", "-x"], [0])
    assert _is_png(plot_system(s1, tmp_path / "g1.png", neighbours=False)[0])


def test_refusals(tmp_path):
    with pytest.raises(InputError, match="g <= 3"):
        plot_matrices([("t", [[1, 0, 0, 0]], [], [], [])], ["c"], ["a", "b", "c", "d"], tmp_path / "x.png")
    with pytest.raises(InputError, match=".png or .pdf"):
        plot_matrices([("t", [[1]], [], [], [])], ["c"], ["a"], tmp_path / "x.jpg")


def _run(argv):
    p = argparse.ArgumentParser()
    add_plot_arguments(p)
    return plot_command(p.parse_args(argv))


def test_plot_command_system_and_model_files(tmp_path, capsys):
    out = tmp_path / "fig13.png"
    assert _run([str(SECOND / "fig3d.toml"), "-o", str(out)]) == 0
    assert _is_png(out) and f"wrote {out}" in capsys.readouterr().out
    out = tmp_path / "off.png"
    assert _run([str(SECOND / "fig3d.toml"), "--at", "u_x=1/2,x_1=-1/2,x_2=3/2", "-o", str(out)]) == 0
    out = tmp_path / "fig8.png"  # a hand model file (Fig. 3c, eq. 41): M at its configuration
    assert _run([str(ROOT / "derivations" / "fig3c.toml"), "-o", str(out)]) == 0
    assert _is_png(out)


@pytest.mark.parametrize("output, message", [
    ("/nonexistent/dir/x.png", "the directory /nonexistent/dir does not exist"),
    ("x.jpg", "expected a .png or .pdf output file"),
    ("dir.png", "is a directory"),
])
def test_bad_outputs_are_input_errors_naming_the_path(tmp_path, output, message):
    (tmp_path / "dir.png").mkdir()
    out = output if output.startswith("/") else str(tmp_path / output)
    with pytest.raises(InputError, match=message) as exc:
        _run([str(SECOND / "fig2b.toml"), "-o", str(tmp_path / "fine.png"), "-o", out])
    assert out in str(exc.value)
    assert not (tmp_path / "fine.png").exists()  # refused before anything is drawn or written


def test_an_unwritable_place_is_an_input_error(tmp_path, monkeypatch):
    import symclosure.files

    def refuse(*args, **kw):
        raise PermissionError(13, "Permission denied")

    monkeypatch.setattr(symclosure.files.tempfile, "mkstemp", refuse)  # the picture is written through files
    out = tmp_path / "x.png"
    with pytest.raises(InputError, match="cannot write \\(Permission denied\\)") as exc:
        plot_matrices([("t", [[1]], [], [], [])], ["c"], ["a"], out)
    assert str(out) in str(exc.value)


def test_plot_through_the_cli_is_a_one_line_error(tmp_path, capsys):
    from symclosure.cli import main

    assert main(["plot", str(SECOND / "fig2b.toml"), "-o", "/nonexistent/dir/x.png"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "/nonexistent/dir/x.png" in err and "Traceback" not in err


def test_a_non_utf8_system_file_is_an_input_error(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_bytes(b"\xff\xfe\x00binary")
    with pytest.raises(InputError, match="not a UTF-8 text file") as exc:
        _run([str(bad), "-o", str(tmp_path / "x.png")])
    assert str(bad) in str(exc.value)


def test_a_geometric_hand_model_is_drawn_from_its_constraint_functions(tmp_path, capsys):
    """Contacts from geometry give the model's own phi(w), so `plot MODEL` draws w0 and its neighbours (issue 12)."""
    from symclosure.cli import main

    out = tmp_path / "fig3d.png"
    assert main(["plot", str(ROOT / "derivations" / "fig3d.toml"), "-o", str(out)]) == 0
    assert out.read_bytes().startswith(b"\x89PNG") and f"wrote {out}" in capsys.readouterr().out
