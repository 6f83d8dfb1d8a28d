"""Benchmark: symclosure against an exact peer (cdd.gmp's LP used directly) and a float LP (issue 15).

Systems: disguised random ones of each verdict (bench_certify's generator) and
near-degenerate ones with margins 1e-9, 1e-12, 1e-15 as exact rationals (rows
h_i + eps s_i w*, from benchmarks/systems.py, which the tests use too; verdict
known by construction), of sizes 6x8, 15x20, 30x40 (default) and 60x100, 200x300 (--big).
For each tool: time of one run and wrong verdicts. symclosure's certificates
are re-verified by the independent verifier; cdd.gmp is given --cdd-limit
seconds per system (in a child process) and counted as "timeout" beyond.

Run:  .venv/bin/python benchmarks/bench_peers.py [--big] [--seed 1] [--cdd-limit 20]

Timings are from one run on a shared machine: compare ratios, not absolute figures.
"""

from __future__ import annotations

import argparse
import multiprocessing
import random
import time
from fractions import Fraction as F

import cdd.gmp as cdd

from bench_certify import float_test
from systems import near_degenerate, random_system  # random_system: bench_certify's systems, built faster
from symclosure import Verdict, certify
from symclosure.core.rational import EXACT_LP, PROPOSED, REDUCED, SIMPLEX
from symclosure.exact.linalg import integer_rows, rank
from symclosure.verify.rational import check_report

SMALL = [(6, 8), (15, 20), (30, 40)]
HOW = {PROPOSED: "float", REDUCED: "reduced", SIMPLEX: "simplex", EXACT_LP: "exactLP"}
BIG = [(60, 100), (200, 300)]


def cdd_verdict(M) -> str:
    """cdd.gmp's LP used directly: max sum t, M w >= t, 0 <= t <= 1; E = {t_i = 0}; rank decides."""
    rows = integer_rows(M)
    n, g = len(rows), len(rows[0])
    array = [[0, *r, *(-int(k == i) for k in range(n))] for i, r in enumerate(rows)]
    for i in range(n):
        array.append([1, *([0] * g), *(-int(k == i) for k in range(n))])
        array.append([0, *([0] * g), *(int(k == i) for k in range(n))])
    mat = cdd.matrix_from_array(array, rep_type=cdd.RepType.INEQUALITY, obj_type=cdd.LPObjType.MAX,
                                obj_func=[0] * (g + 1) + [1] * n)
    lp = cdd.linprog_from_matrix(mat)
    cdd.linprog_solve(lp)
    E = [i for i in range(n) if lp.primal_solution[g + i] == 0]
    if not E:
        return Verdict.NOT_FORM_CLOSED.value
    return (Verdict.FORM_CLOSED if len(E) == n and rank(rows, g) == g else Verdict.UNDETERMINED).value


def _cdd_worker(M, queue):
    queue.put(cdd_verdict(M))


def timed_cdd(M, limit: float):
    ctx = multiprocessing.get_context("fork")
    queue = ctx.Queue()
    proc = ctx.Process(target=_cdd_worker, args=(M, queue))
    t = time.perf_counter()
    proc.start()
    proc.join(limit)
    if proc.is_alive():
        proc.kill()
        proc.join()
        return None, limit
    return queue.get(), time.perf_counter() - t


def cases(sizes, rng):
    for g, n in sizes:
        for kind in Verdict:
            yield f"{g}x{n} random {kind.value}", random_system(g, n, kind, rng, False), kind
        for k in (9, 12, 15):
            yield f"{g}x{n} near-deg FC 1e-{k}", near_degenerate(g, n, F(1, 10**k), rng, False), Verdict.FORM_CLOSED
        yield f"{g}x{n} near-deg NFC 1e-15", near_degenerate(g, n, F(1, 10**15), rng, True), Verdict.NOT_FORM_CLOSED


def run(sizes, seed: int, limit: float) -> None:
    rng = random.Random(seed)
    wrong = {"symclosure": 0, "cdd.gmp": 0, "float": 0}
    timeouts = fallbacks = 0
    print(f"{'system':34s} {'verdict':16s} {'symclosure s':>12s} {'how':>8s} {'cdd.gmp s':>10s} {'float s':>8s}"
          f" {'cdd/sym':>8s} {'sym/float':>9s}")
    for name, M, kind in cases(sizes, rng):
        t = time.perf_counter()
        r = certify(M)
        ts = time.perf_counter() - t
        if not check_report(r.matrix, r.to_json()).ok:  # certify checked it already; again, independently
            raise SystemExit(f"{name}: certificate fails the verifier")
        wrong["symclosure"] += r.verdict is not kind
        t = time.perf_counter()
        fc = float_test(M)
        tf = time.perf_counter() - t
        wrong["float"] += fc != (kind is Verdict.FORM_CLOSED)
        vc, tc = timed_cdd(M, limit)
        if vc is None:
            timeouts += 1
            cdd_s = f">{limit:.0f}"
        else:
            wrong["cdd.gmp"] += vc != kind.value
            cdd_s = f"{tc:.3f}"
        how = HOW.get(r.method, r.method)
        fallbacks += how == "exactLP"
        print(f"{name:34s} {r.verdict.value:16s} {ts:12.3f} {how:>8s} {cdd_s:>10s} {tf:8.3f}"
              f" {tc / ts:8.1f} {ts / tf:9.1f}", flush=True)
    print(f"wrong verdicts: {wrong}; cdd.gmp timeouts (> {limit:.0f} s): {timeouts}; "
          f"symclosure needed cdd.gmp's exact LP (how = exactLP) {fallbacks} times")


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--big", action="store_true", help="also 60x100 and 200x300 (minutes)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--cdd-limit", type=float, default=20.0)
    a = ap.parse_args()
    run(SMALL + (BIG if a.big else []), a.seed, a.cdd_limit)
