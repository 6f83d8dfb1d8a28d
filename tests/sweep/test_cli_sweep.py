"""``symclosure sweep``: outputs, pictures, and bad input as one line with exit status 2 before any work."""

from pathlib import Path

import pandas as pd
import pytest

from symclosure.cli import main

DATA = Path(__file__).parent / "data"
MODEL = str(DATA / "fig3d_width.toml")
FIG3C = str(Path(__file__).resolve().parents[2] / "derivations" / "fig3c.toml")
FOLLOW = ["--at", "x_1=u_x-width/2", "--at", "x_2=u_x+width/2"]


def test_table_csv_parquet_reports_and_picture(tmp_path, capsys):
    csv, pq, rep, png = (tmp_path / n for n in ("t.csv", "t.parquet", "r.jsonl", "s.png"))
    assert main(["sweep", MODEL, "--vary", "u_x=-1/20..1/20:3", *FOLLOW, "--workers", "1", "-o", str(csv),
                 "--reports", str(rep), "--plot", str(png)]) == 0
    out, err = capsys.readouterr()
    assert err == ""  # no progress bar when standard error is not a terminal
    assert "3 points (u_x=-1/20..1/20:3)" in out and "1 form-closed, 2 not-form-closed" in out
    df = pd.read_csv(csv, dtype=str)
    assert list(df["u_x"]) == ["-1/20", "0", "1/20"] and list(df["order"]) == ["1", "2", "1"]
    assert len(rep.read_text().splitlines()) == 3
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert main(["sweep", MODEL, "--vary", "u_x=-1/20..1/20:3", *FOLLOW, "--workers", "1", "-o", str(pq)]) == 0
    t = pd.read_parquet(pq)
    assert list(t["digest"]) == list(df["digest"]) and list(t["status"]) == list(df["status"])


def test_map_of_two_axes(tmp_path, capsys):
    pdf = tmp_path / "m.pdf"
    assert main(["sweep", MODEL, "--vary", "u_x=-1/20..1/20:3", "--vary", "width=2..5/2:2", *FOLLOW, "--order", "1",
                 "--workers", "2", "--plot", str(pdf)]) == 0
    assert "6 points" in capsys.readouterr().out and pdf.read_bytes()[:5] == b"%PDF-"


def test_without_outputs_the_table_is_printed(capsys):
    assert main(["sweep", FIG3C, "--vary", "x_1=0..1:2", "--workers", "1"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].startswith(f"{FIG3C}: 2 points (x_1=0..1:2) in ") and lines[0].endswith(" s: 2 form-closed")
    assert [line.split() for line in lines[1:]] == [["x_1", "status", "order", "margin"],
                                                    ["0", "form-closed", "1", "1/4"], ["1", "form-closed", "1", "1/4"]]


@pytest.mark.parametrize("args, message", [
    (["--vary", "u_x=1..0:3"], "--vary u_x=1..0:3: reversed range (1 > 0)"),
    (["--vary", "u_x=0..0:3"], "--vary u_x=0..0:3: empty range"),
    (["--vary", "u_x=0..1:0"], "--vary u_x=0..1:0: N = 0"),
    (["--vary", "u_x=1e-3.5..1:3"], "cannot read '1e-3.5' as an exact number"),
    (["--vary", "u_x=0..1:100000", "--vary", "x_1=0..1:100000"], "10,000,000,000 points; the limit is"),
    (["--vary", "q=0..1:3"], "'q' is neither a coordinate nor a parameter of the model"),
    (["--vary", "u_x=0..1:3", "--param", "depth=2"], "--param depth: unknown parameter"),
    (["--vary", "u_x=0..1:3", "--param", "width=1e-3.5"], "--param width: cannot read '1e-3.5'"),
    (["--vary", "u_x=0..1:3", "--dask", "tcp://127.0.0.1:9"], "--dask tcp://127.0.0.1:9: cannot reach a Dask "
                                                              "scheduler within 5 s"),
    (["--vary", "u_x=0..1:3", "--dask", "local:x"], "--dask local:x: expected local:N"),
    (["--vary", "u_x=0..1:3", "--dask", "local:2", "--workers", "2"], "--workers and --dask: give one"),
    (["--vary", "u_x=0..1:3", "-o", "t.xlsx"], "-o t.xlsx: expected a file ending in .parquet or .csv"),
    (["--vary", "u_x=0..1:3", "--plot", "/nonexistent/dir/p.png"], "the directory /nonexistent/dir does not exist"),
    (["--vary", "u_x=0..1:3", "--vary", "x_1=0..1:2", "--vary", "x_2=0..1:2", "--plot", "p.png"],
     "--plot p.png: a picture shows 1 or 2 varied names"),
])
def test_bad_input_is_one_line_and_status_2(args, message, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(["sweep", MODEL, *args]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1, err
    assert not list(tmp_path.iterdir())  # no work, no output


def test_resume_into_a_file_is_refused(tmp_path, capsys):
    f = tmp_path / "f"
    f.write_text("x")
    assert main(["sweep", FIG3C, "--vary", "x_1=0..1:2", "--workers", "1", "--resume", str(f)]) == 2
    assert f"--resume {f}: not a directory" in capsys.readouterr().err


def test_pictures_say_what_they_draw(tmp_path, capsys):
    strip, grid = tmp_path / "s.svg", tmp_path / "g.svg"
    assert main(["sweep", FIG3C, "--vary", "x_1=-1..1:5", "--workers", "1", "--plot", str(strip)]) == 0
    text = strip.read_text()
    assert "exact boundaries: one verdict over the whole range" in text and "form-closed (5)" in text
    assert "x_1 (model length units)" in text and "certified margin" in text and "#009e73" in text.lower()
    assert main(["sweep", MODEL, "--vary", "u_x=-1/20..1/20:3", "--vary", "width=2..5/2:2", *FOLLOW, "--workers",
                 "2", "--plot", str(grid)]) == 0
    text = grid.read_text()
    assert "form-closed (2; 2 at order 2)" in text and "not-form-closed (4)" in text
    assert "hatched: decided at order 2" in text and "width (parameter, model length units)" in text


def test_a_progress_bar_on_a_terminal(monkeypatch):
    import io
    import sys

    import symclosure

    class Terminal(io.StringIO):
        def isatty(self):
            return True

    term = Terminal()
    monkeypatch.setattr(sys, "stderr", term)
    symclosure.sweep(FIG3C, ["x_1=0..1:3"], progress=True)
    assert "sweep" in term.getvalue() and "3/3" in term.getvalue()


def test_no_margin_leaves_the_column_empty(capsys):
    assert main(["sweep", FIG3C, "--vary", "x_1=0..1:2", "--workers", "1", "--no-margin"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert [line.split() for line in lines[2:]] == [["0", "form-closed", "1", "<NA>"], ["1", "form-closed", "1", "<NA>"]]
