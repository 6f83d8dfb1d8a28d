"""Ctrl-C and SIGTERM stop symclosure at once, and no child process outlives it (issue 17).

Each test starts a long certification (``--method exact`` on a 60 x 100 form-closed
system: the exact LP runs for tens of seconds in a forked child), waits until that
child exists, signals the parent and checks the exit status, the one-line message,
that no traceback is printed and that the child is gone. The time bounds are hang
guards, not timing claims.
"""

from __future__ import annotations

import json
import os
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

pytestmark = pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs Linux /proc")

HANG_GUARD = 10.0  # seconds; the real figure is well under one
CLI = [sys.executable, "-c", "import sys; from symclosure.cli import main; sys.exit(main())"]  # the console script


def _form_closed(g: int, n: int, seed: int = 1) -> list[list[int]]:
    """Random integer rows, the last minus a positive combination of the others."""
    rng = random.Random(seed)
    rows = [[rng.randint(-9, 9) for _ in range(g)] for _ in range(n - 1)]
    lam = [rng.randint(1, 9) for _ in rows]
    rows.append([-sum(l * r[j] for l, r in zip(lam, rows)) for j in range(g)])
    rng.shuffle(rows)
    return rows


@pytest.fixture(scope="module")
def long_system(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("signals") / "fc-60x100.json"
    path.write_text(json.dumps({"M": _form_closed(60, 100)}))
    return path


def _stat(pid: int) -> tuple[str, int, str] | None:
    """(state, parent pid, start time) of a live process, None once it is gone (or a zombie)."""
    try:
        text = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return None
    fields = text[text.rindex(")") + 2:].split()
    return (None if fields[0] in "ZX" else (fields[0], int(fields[1]), fields[19]))


def _children(pid: int) -> dict[int, str]:
    """Live children of ``pid``, with their start times (to tell a reused pid apart)."""
    out = {}
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit() and (st := _stat(int(entry.name))) and st[1] == pid:
            out[int(entry.name)] = st[2]
    return out


def _alive(pid: int, start: str) -> bool:
    st = _stat(pid)
    return st is not None and st[2] == start


def _start(cmd: list[str]) -> tuple[subprocess.Popen, dict[int, str]]:
    """Start ``cmd`` (SIGINT not ignored, whatever the test runner inherited) and wait for its child."""
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and proc.poll() is None:
        if kids := _children(proc.pid):
            time.sleep(0.3)  # let the child get into the LP
            return proc, kids
        time.sleep(0.05)
    proc.kill()
    proc.communicate()
    pytest.fail("the exact LP's child process never started")


def _gone(kids: dict[int, str], within: float = 5.0) -> bool:
    deadline = time.monotonic() + within
    while any(_alive(p, s) for p, s in kids.items()):
        if time.monotonic() > deadline:
            return False
        time.sleep(0.05)
    return True


@pytest.mark.parametrize("signum, status", [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_cli_stops_at_once_and_leaves_no_child(long_system, signum, status):
    proc, kids = _start([*CLI, "certify", "--method", "exact", str(long_system)])
    sent = time.monotonic()
    proc.send_signal(signum)
    out, err = proc.communicate(timeout=HANG_GUARD)
    assert time.monotonic() - sent < HANG_GUARD
    assert proc.returncode == status, err
    assert err == "symclosure: interrupted\n"
    assert out == ""
    assert _gone(kids), "the exact LP's child outlived the command"


def test_child_dies_with_a_killed_parent(long_system):
    """SIGKILL leaves the parent no chance to clean up: the child dies by itself (PR_SET_PDEATHSIG)."""
    proc, kids = _start([*CLI, "certify", "--method", "exact", str(long_system)])
    proc.kill()
    proc.communicate(timeout=HANG_GUARD)
    assert _gone(kids), "the exact LP's child was orphaned"


API = """
import json, os, sys
from symclosure import certify
M = json.load(open(sys.argv[1]))["M"]
try:
    certify(M, method="exact")
except KeyboardInterrupt:
    kids = []
    for p in filter(str.isdigit, os.listdir("/proc")):
        try:
            if open(f"/proc/{p}/stat").read().rsplit(")", 1)[1].split()[1] == str(os.getpid()):
                kids.append(p)
        except OSError:
            pass
    print("caught", kids)
"""


def test_api_raises_keyboard_interrupt_and_leaves_no_child(long_system):
    proc, kids = _start([sys.executable, "-c", API, str(long_system)])
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=HANG_GUARD)
    assert proc.returncode == 0, err
    assert out.strip() == "caught []"  # the caller sees KeyboardInterrupt with no child left
    assert "Traceback" not in err
    assert _gone(kids, within=0.5)
