"""Start-up time of the command line, whole process, next to ``python -c pass`` and ``import sympy``.

Targets on a 2-core machine (issue 10): ``symclosure --version`` <= 0.3 s and
``symclosure certify derivations/matrices/eq41.json`` <= 0.8 s, about what
``python -c "import sympy"`` takes. Not a test: run it on an idle machine,

    .venv/bin/python benchmarks/bench_startup.py [--reps 7]

It prints the median wall time of each command and its ratio to ``python -c pass``.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PY = sys.executable
CLI = [PY, "-m", "symclosure.cli"]

COMMANDS = {
    "python -c pass": [PY, "-c", "pass"],
    'python -c "import sympy"': [PY, "-c", "import sympy"],
    "symclosure --version": [*CLI, "--version"],
    "symclosure --help": [*CLI, "--help"],
    "symclosure certify eq41.json": [*CLI, "certify", "derivations/matrices/eq41.json"],
    "symclosure check (rational report)": None,  # filled in below: needs a saved report
    "symclosure audit Table I": [*CLI, "audit", "catalogue/krut2010_table1.toml"],
}


def _time(cmd, reps: int) -> float:
    times = []
    for _ in range(reps):
        t = time.perf_counter()
        subprocess.run(cmd, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--reps", type=int, default=7)
    args = ap.parse_args()
    report = ROOT / "benchmarks" / "results" / "eq41.json"
    report.parent.mkdir(parents=True, exist_ok=True)
    report.write_text(subprocess.run([*CLI, "certify", "--json", "derivations/matrices/eq41.json"], cwd=ROOT,
                                     capture_output=True, text=True, check=True).stdout)
    COMMANDS["symclosure check (rational report)"] = [*CLI, "check", str(report), "--matrix",
                                                      "derivations/matrices/eq41.json"]
    base = None
    print(f"{'command':40s} {'median s':>9s} {'x pass':>7s}")
    for name, cmd in COMMANDS.items():
        t = _time(cmd, args.reps)
        base = base or t
        print(f"{name:40s} {t:9.3f} {t / base:7.1f}")


if __name__ == "__main__":
    main()
