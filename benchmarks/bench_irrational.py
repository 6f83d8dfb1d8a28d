"""Benchmark of the irrational paths (issue 3): algebraic and interval vs rational and a float LP.

Not a test: it prints timings. Run with

    .venv/bin/python benchmarks/bench_irrational.py

For g = 3 .. 15 (the paper's sizes) it builds, with a fixed seed, systems of
n = g + 3 rows whose entries are cosines of whole degrees (a degree-48 number
field, the algebraic path) or of rational radians (transcendental, the
interval path), random, closed by a simplex of rows (form-closed) or degenerate (an exactly
opposite pair of rows), and times

* symclosure on the algebraic / interval path,
* symclosure on the rational path, on the 64-bit rational rounding of the same M,
* a float LP (scipy HiGHS: max t s.t. M w >= t, |w| <= 1), which decides nothing.
"""

from __future__ import annotations

import random
import sys
import time
from fractions import Fraction

import numpy as np
import sympy
from scipy.optimize import linprog

sys.path.insert(0, ".")
from symclosure import certify  # noqa: E402
from symclosure.exact.interval import enclose, rational_approximation  # noqa: E402


def entry(a: int, kind: str):
    return sympy.cos(sympy.Rational(a, 180) * sympy.pi) if kind == "algebraic" else sympy.cos(sympy.Rational(a, 100))


def system(g: int, kind_of_system: str, kind: str, rng: random.Random):
    """n = g + 3 rows: "random"; "closed" (a simplex of rows closes it); "degenerate" (an opposite pair)."""
    n = g + 3

    def row():
        return [entry(rng.randrange(1, 359), kind) for _ in range(g)]

    if kind_of_system == "closed":  # rows e_j and -(1, ..., 1) positively span: form-closed
        rows = [row() for _ in range(n - g - 1)]
        rows += [[int(i == j) for j in range(g)] for i in range(g)] + [[-1] * g]
    elif kind_of_system == "degenerate":  # rows r and -r: equalities on all of C
        rows = [row() for _ in range(n - 1)]
        rows.append([-x for x in rows[0]])
    else:
        rows = [row() for _ in range(n)]
    return rows


def float_lp(M) -> float:
    A = np.array([[float(enclose(x, 64).mid()) for x in row] for row in M])
    n, g = A.shape
    t0 = time.perf_counter()
    linprog(np.r_[np.zeros(g), -1.0], A_ub=np.hstack([-A, np.ones((n, 1))]), b_ub=np.zeros(n),
            bounds=[(-1, 1)] * g + [(None, 1)], method="highs")
    return time.perf_counter() - t0


def main() -> None:
    rng = random.Random(2010)
    print(f"{'kind':14} {'system':10} {'g':>3} {'n':>3} {'answer':16} {'path':19} {'bits':>5} {'symclosure s':>12} "
          f"{'rational s':>10} {'float LP s':>10}")
    for kind in ("algebraic", "transcendental"):
        for g in (3, 6, 9, 12, 15):
            for verdict in ("random", "closed", "degenerate"):
                M = system(g, verdict, kind, rng)
                t0 = time.perf_counter()
                r = certify(M)
                t_sym = time.perf_counter() - t0
                answer = r.verdict.value if r.decided else "undecided"
                approx = [[rational_approximation(enclose(x, 64)) for x in row] for row in M]
                t0 = time.perf_counter()
                certify(approx)
                t_rat = time.perf_counter() - t0
                print(f"{kind:14} {verdict:10} {g:3d} {len(M):3d} {answer:16} {r.path:19} {str(r.precision or '-'):>5} "
                      f"{t_sym:12.3f} {t_rat:10.3f} {float_lp(M):10.4f}")


if __name__ == "__main__":
    main()
