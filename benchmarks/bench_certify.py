"""Benchmark: exact certification against the textbook float test.

The float test is what a user would otherwise run: Lynch & Park's LP (find
k >= 1 with M^T k = 0) with scipy's HiGHS, plus numpy's matrix_rank; it answers
form-closed or not. symclosure answers the same question exactly, with a
checked certificate, through a HiGHS proposal verified in exact arithmetic
(``method="auto"``), or with cdd.gmp's exact LPs alone (``method="exact"``).

Systems: the paper's examples; random disguised systems of known verdict
(not-form-closed, form-closed, undetermined) of sizes g x n = 6x8, 15x20,
30x40, 60x100, with small denominators (p/q, q < 10) and large ones (12-digit
decimals, denominator 10^12, as measured data would give); near-degenerate systems with
margins 1e-9 .. 1e-17 (exact rationals).

Run:  .venv/bin/python benchmarks/bench_certify.py [--reps 3] [--seed 1]

It prints per-size medians, the exact/float ratio and the number of wrong
verdicts of each test. Timings are from one run on a shared machine: compare
ratios, not absolute figures. Nothing here is a pass/fail test.
"""

from __future__ import annotations

import argparse
import random
import statistics
import time
from fractions import Fraction as F

import numpy as np
from scipy.optimize import linprog

from symclosure import Verdict, certify
from systems import dense_disguise as _disguise, random_system  # the one generator (benchmarks/systems.py)

SIZES = [(6, 8), (15, 20), (30, 40), (60, 100)]


def float_test(M) -> bool:
    """Lynch & Park's form-closure LP with HiGHS, and numpy's rank: True = form-closed."""
    A = np.array([[float(x) for x in row] for row in M])
    n, g = A.shape
    if np.linalg.matrix_rank(A) < g:
        return False
    res = linprog(np.ones(n), A_eq=A.T, b_eq=np.zeros(g), bounds=[(1, None)] * n, method="highs")
    return res.status == 0


def near_degenerate(eps: F, rng: random.Random):
    """Systems whose exact verdict hinges on a margin eps, with that verdict."""
    yield "eq.47, row 3 tilted by eps", [[1, -1, 0], [-1, 0, 1], [0, 1, -1 + eps]], Verdict.NOT_FORM_CLOSED
    yield "eq.47 plus row (eps, 0, 0)", [[1, -1, 0], [-1, 0, 1], [0, 1, -1], [eps, 0, 0]], Verdict.UNDETERMINED
    yield "two jaws, a rank gap eps", [[1, 0], [-1, 0], [0, eps], [0, -eps]], Verdict.FORM_CLOSED
    yield "Lynch-Park 12.7, row 4 tilted", [[0, -1, 0], [0, 0, -1], [-1, 1, 0], [2, 0, eps]], Verdict.FORM_CLOSED


def _time(fn, *args, **kw):
    t = time.perf_counter()
    out = fn(*args, **kw)
    return out, time.perf_counter() - t


def run(reps: int, seed: int) -> None:
    rng = random.Random(seed)
    wrong = {"exact": 0, "float": 0}
    total = 0

    print("paper examples                   verdict          exact ms   float ms")
    paper = {
        "eq. 41 (Fig. 3c)": [[1, -1, 0], [-1, 0, 1], [0, 1, 0], [0, 0, -1]],
        "eq. 47 (Fig. 3d)": [[1, -1, 0], [-1, 0, 1], [0, 1, -1]],
        "Fig. 3a": [[1], [-1]],
        "eq. 55 scaled": [[0, 1, 0], [-3, -1, 0], [3, -1, 0]],
        "Lynch & Park 12.7": [[0, -1, 0], [0, 0, -1], [-1, 1, 0], [2, 0, 1]],
    }
    for name, M in paper.items():
        r, te = _time(certify, M)
        fc, tf = _time(float_test, M)
        print(f"  {name:30s} {r.verdict.value:16s} {1e3 * te:8.2f} {1e3 * tf:10.2f}")

    print()
    print("random disguised systems (median over verdict kinds, denominators and reps)")
    print("  g x n     denominators  exact ms (auto)  float ms   ratio   exact-LP ms (cdd.gmp)")
    for g, n in SIZES:
        for big in (False, True):
            te_all, tf_all, tx_all = [], [], []
            for kind in Verdict:
                for rep in range(reps):
                    M = random_system(g, n, kind, rng, big)
                    r, te = _time(certify, M)
                    fc, tf = _time(float_test, M)
                    te_all.append(te)
                    tf_all.append(tf)
                    total += 1
                    wrong["exact"] += r.verdict is not kind
                    wrong["float"] += fc != (kind is Verdict.FORM_CLOSED)
                    if rep == 0 and (g * n <= 1200 or not big):  # the exact LP alone takes minutes beyond
                        rx, tx = _time(certify, M, method="exact")
                        assert rx.verdict is r.verdict
                        tx_all.append(tx)
            me, mf = statistics.median(te_all), statistics.median(tf_all)
            label = "12 digits" if big else "small (<10)"
            tx = f"{1e3 * statistics.median(tx_all):12.1f}" if tx_all else f"{'(skipped)':>12s}"
            print(f"  {g:3d}x{n:<4d}  {label:13s} {1e3 * me:14.1f} {1e3 * mf:10.1f} {me / mf:7.1f}x {tx}")

    print()
    print("near-degenerate systems (exact margins)")
    print("  margin   system                           exact verdict    float says FC?  float right?")
    for k in (9, 11, 13, 15, 17):
        eps = F(1, 10**k)
        for name, M, kind in near_degenerate(eps, rng):
            M = _disguise([[F(x) for x in row] for row in M], rng, False)
            r = certify(M)
            fc = float_test(M)
            total += 1
            ok_float = fc == (kind is Verdict.FORM_CLOSED)
            wrong["exact"] += r.verdict is not kind
            wrong["float"] += not ok_float
            print(f"  1e-{k:<3d}  {name:32s} {r.verdict.value:16s} {str(fc):15s} {'yes' if ok_float else 'NO'}")

    print()
    print(f"wrong verdicts over {total} systems: symclosure {wrong['exact']}, float test {wrong['float']}")


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()
    run(a.reps, a.seed)
