"""Hostile input files through the command line: one line naming the file, exit status 2, never a traceback."""

from __future__ import annotations

import json
import os

import pytest

from symclosure.cli import main


def _one_line_error(capsys, argv, *needles):
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err, err
    for needle in needles:
        assert needle in err, err
    return err


def test_a_matrix_wider_than_the_limit_is_refused_before_any_work(tmp_path, capsys):
    f = tmp_path / "wide.csv"
    f.write_text(",".join(["1"] * 3000) + "\n" + ",".join(["-1"] * 3000) + "\n")
    _one_line_error(capsys, ["certify", str(f)], "wide.csv", "3,000 columns", "symclosure.limits.MAX_COLUMNS")
    j = tmp_path / "wide.json"
    j.write_text(json.dumps({"M": [[1] * 3000, [-1] * 3000]}))
    _one_line_error(capsys, ["certify", str(j)], "wide.json", "MAX_COLUMNS")


def test_json_nested_a_thousand_deep(tmp_path, capsys):
    f = tmp_path / "deep.json"
    f.write_text("[" * 1000 + "]" * 1000)
    _one_line_error(capsys, ["certify", str(f)], "deep.json", "nested too deeply")


def test_a_json_integer_over_pythons_digit_limit(tmp_path, capsys):
    f = tmp_path / "digits.json"
    f.write_text('{"M": [[' + "7" * 5000 + "]]}")
    err = _one_line_error(capsys, ["certify", str(f)], "digits.json", "digits")
    assert "7" * 100 not in err  # the number is not echoed


def test_a_long_csv_field(tmp_path, capsys):
    f = tmp_path / "long.csv"
    f.write_text("1," + "2" * 200_000 + "\n")
    _one_line_error(capsys, ["certify", str(f)], "long.csv", "not a readable CSV file")


def test_a_bad_json_value_is_not_echoed_in_full(tmp_path, capsys):
    f = tmp_path / "obj.json"
    f.write_text(json.dumps({"M": [[{"x": "y" * 100_000}]]}))
    err = _one_line_error(capsys, ["certify", str(f)], "obj.json", "row 0, column 0")
    assert len(err) < 400


@pytest.mark.parametrize("target", ["/dev/zero", "/dev/urandom"])
def test_symlinks_to_devices_are_refused(tmp_path, capsys, target):
    link = tmp_path / "m.json"
    link.symlink_to(target)
    _one_line_error(capsys, ["certify", str(link)], "m.json", "not a regular file")


def test_a_fifo_is_refused(tmp_path, capsys):
    fifo = tmp_path / "m.csv"
    os.mkfifo(fifo)
    _one_line_error(capsys, ["certify", str(fifo)], "m.csv", "not a regular file (a FIFO)")


@pytest.mark.parametrize("argv, needle", [
    (["certify"], "the following arguments are required: file"),
    (["certify", "m.json", "--method", "foo"], "invalid choice: 'foo'"),
    (["bogus"], "invalid choice: 'bogus'"),
    (["check", "r.json", "--nope"], "unrecognized arguments: --nope"),
])
def test_usage_errors_are_one_line(capsys, argv, needle):
    with pytest.raises(SystemExit) as exc:
        main(argv)
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and needle in err and "--help" in err, err


def test_plot_outputs_are_all_or_none(tmp_path, capsys, monkeypatch):
    """When the second output cannot be written, the first is not left behind (issue 11)."""
    import symclosure.files as files

    real = files.os.replace
    seen = []

    def replace(src, dst):
        seen.append(dst)
        if len(seen) == 2:
            raise OSError(28, "No space left on device")
        real(src, dst)

    monkeypatch.setattr(files.os, "replace", replace)
    a, b = tmp_path / "a.png", tmp_path / "b.pdf"
    _one_line_error(capsys, ["plot", "derivations/second_order/fig3b.toml", "--no-neighbours", "-o", str(a),
                             "-o", str(b)], "b.pdf: cannot write (No space left on device)")
    assert list(tmp_path.iterdir()) == []


def _run(args, **kw):
    import subprocess
    import sys

    return subprocess.run([sys.executable, "-m", "symclosure.cli", *args], capture_output=True, text=True, **kw)


def test_a_full_disk_is_one_line_and_status_74():
    with open("/dev/full", "w") as full:
        import subprocess
        import sys

        done = subprocess.run([sys.executable, "-m", "symclosure.cli", "certify", "derivations/matrices/eq41.json"],
                              stdout=full, stderr=subprocess.PIPE, text=True)
    assert done.returncode == 74
    assert done.stderr == "symclosure: error: cannot write the output (No space left on device)\n"


@pytest.mark.parametrize("argv", [["certify", "derivations/fig3d.toml"], ["show", "derivations/fig3d.toml"],
                                  ["forces", "derivations/fig4.toml"]])
def test_output_piped_into_head_exits_as_sigpipe(argv):
    """A reader that goes away (``| head -1``) ends the command quietly, with SIGPIPE's conventional 141."""
    import subprocess
    import sys

    proc = subprocess.Popen([sys.executable, "-m", "symclosure.cli", *argv], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE)
    proc.stdout.readline()
    proc.stdout.close()  # the reader goes away before the command has written everything
    err = proc.stderr.read().decode()
    status = proc.wait(timeout=120)
    assert status in (0, 141), (status, err)  # 0 only if everything fitted in the pipe before it closed
    assert "Traceback" not in err and err == ""


def test_an_angle_with_a_59_digit_denominator_is_refused_in_seconds(tmp_path, capsys):
    """cos(2*pi/N), N a 59-digit semiprime: no factoring; refused by the limit the verifier shares (issue 11)."""
    n = 1000000000000000000000000000057 * 100000000000000000000000000000067
    f = tmp_path / "semi.json"
    f.write_text(json.dumps({"M": [[f"cos(2*pi/{n})", "1"], ["-1", "-1"]]}))
    err = _one_line_error(capsys, ["certify", str(f)], "semi.json: ", "symclosure.limits.MAX_PI_DENOMINATOR")
    assert str(n) not in err


@pytest.mark.parametrize("argv, name", [
    (["certify", "{f}"], "hand.toml"),            # a model (or constraint-system) file
    (["show", "{f}"], "hand.toml"),
    (["check", "{f}", "--matrix", "derivations/matrices/eq41.json"], "report.json"),
    (["audit", "{f}"], "catalogue.toml"),
])
def test_no_reader_follows_a_link_to_an_endless_device(tmp_path, capsys, argv, name):
    """Every input file goes through one safe reader: /dev/zero behind any name is one line, never a hang."""
    link = tmp_path / name
    link.symlink_to("/dev/zero")
    _one_line_error(capsys, [a.format(f=link) for a in argv], name, "not a regular file")
