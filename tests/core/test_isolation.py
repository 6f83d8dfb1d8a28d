"""cddlib runs in a forked child: a crash or its messages never reach the caller (issues 11, 17)."""

from __future__ import annotations

import ctypes
import os
import signal
import sys
from fractions import Fraction as F

import pytest

from symclosure.core import cone

pytestmark = pytest.mark.skipif(not hasattr(os, "fork"), reason="needs fork")


def _noisy_crash():
    os.write(1, b"max number 161000 of pivots performed by the criss-cross method\n")
    os.write(2, b"munmap_chunk(): invalid pointer\n")
    ctypes.string_at(0)  # a segmentation fault, like cddlib's dual simplex


def _noisy_answer(x):
    os.write(2, b"floating-point arithmetics error\n")
    return x + 1


def _raises():
    raise ValueError("no optimum")


def test_a_crashing_child_is_reported_and_stays_quiet(capfd):
    kind, what = cone._run_isolated(_noisy_crash)
    assert kind == "crashed"
    assert f"killed by signal {int(signal.SIGSEGV)}" in what and "munmap_chunk" in what
    out, err = capfd.readouterr()
    assert out == "" and err == ""  # nothing on the user's terminal: no glibc line, no faulthandler dump


def test_a_childs_messages_are_captured_and_its_answer_returned(capfd):
    assert cone._run_isolated(_noisy_answer, 41) == ("ok", 42)
    assert capfd.readouterr() == ("", "")


def test_a_childs_exception_comes_back_as_a_message():
    assert cone._run_isolated(_raises) == ("error", "ValueError: no optimum")


def test_dual_simplex_crash_falls_back_to_criss_cross(monkeypatch, capfd):
    real = cone._solve_here

    def crashing_dual(array, lin_set, objective, maximize, solver):
        if solver == cone.cdd.LPSolverType.DUAL_SIMPLEX:
            _noisy_crash()
        return real(array, lin_set, objective, maximize, solver)

    monkeypatch.setattr(cone, "_solve_here", crashing_dual)
    E, weights, motion = cone.split([[1, -1, 0], [-1, 0, 1], [0, 1, -1], [1, 0, 0]], 3)
    assert sorted(E) == [0, 1, 2] and weights == (F(1), F(1), F(1), F(0))
    assert capfd.readouterr() == ("", "")


def test_both_solvers_crashing_is_an_error_not_a_verdict(monkeypatch):
    monkeypatch.setattr(cone, "_solve_here", lambda *args: _noisy_crash())
    with pytest.raises(ArithmeticError, match="failed with both solvers"):
        cone.split([[1, 0], [0, 1]], 2)


def test_the_parent_process_is_untouched():
    """The child leaves through os._exit: the caller's signal handlers and fds are its own."""
    before = signal.getsignal(signal.SIGINT), sorted(os.listdir("/proc/self/fd")) if sys.platform == "linux" else None
    cone._run_isolated(_noisy_answer, 1)
    after = signal.getsignal(signal.SIGINT), sorted(os.listdir("/proc/self/fd")) if sys.platform == "linux" else None
    assert before == after
