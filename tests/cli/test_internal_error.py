"""An unexpected exception in a command is a bug: one line, status 70, the traceback only with -vv."""

import symclosure.cli.show as show
from symclosure.cli import main


def _boom(args):
    raise RuntimeError("a bug\nover two lines " + "x" * 1000)


def test_an_unexpected_exception_is_one_line_and_status_70(monkeypatch, capsys):
    monkeypatch.setattr(show, "run", _boom)
    assert main(["show", "derivations/fig3c.toml"]) == 70
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err
    assert err.startswith("symclosure: INTERNAL ERROR: RuntimeError: a bug over two lines x")
    assert "(1,0" in err and "please report it" in err and len(err) < 450


def test_minus_vv_logs_the_traceback(monkeypatch, capsys):
    monkeypatch.setattr(show, "run", _boom)
    assert main(["-vv", "show", "derivations/fig3c.toml"]) == 70
    err = capsys.readouterr().err
    assert "Traceback" in err and "RuntimeError: a bug" in err
