"""Benchmark: symclosure against an exact peer (cdd.gmp's LP used directly) and a float LP (issue 15).

Systems: disguised random ones of each verdict (bench_certify's generator) and
near-degenerate ones with margins 1e-9, 1e-12, 1e-15 as exact rationals (rows
h_i + eps s_i w*, from benchmarks/systems.py, which the tests use too; verdict
known by construction), of sizes 6x8, 15x20, 30x40 (default) and 60x100, 200x300 (--big).
For each tool: time of one run and wrong verdicts. symclosure's certificates
are re-verified by the independent verifier; the exact peers, cdd.gmp's LP and
PPL's MIP solver (pplpy, when installed: ``pip install pplpy``), are given
--cdd-limit seconds per system (in a child process from g = 16 on, fork
included in the time; in-process below) and counted as "timeout" beyond. "how" says what decided for symclosure: the
plain float proposal, the reduced basis, the exact simplex, or cdd.gmp's LP.

Run:  .venv/bin/python benchmarks/bench_peers.py [--big] [--seed 1] [--cdd-limit 20] [--only 200x300]

Timings are from one run on a shared machine: compare ratios, not absolute figures.
"cpu s" is symclosure's CPU time (its process, every thread), which a loaded machine
inflates less than the wall time.
"""

from __future__ import annotations

import argparse
import multiprocessing
import random
import time
from fractions import Fraction as F

import cdd.gmp as cdd

try:  # pplpy is a benchmark peer only, not a dependency: pip install pplpy
    import ppl  # noqa: F401

    HAVE_PPL = True
except ImportError:
    HAVE_PPL = False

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


def ppl_verdict(M) -> str:
    """PPL's exact MIP solver (pplpy) on the same LP: max sum t, M w >= t, 0 <= t <= 1; rank decides."""
    import ppl

    rows = integer_rows(M)
    n, g = len(rows), len(rows[0])
    x = [ppl.Variable(k) for k in range(g + n)]
    cs = ppl.Constraint_System()
    for i, r in enumerate(rows):
        e = ppl.Linear_Expression(0)
        for j, a in enumerate(r):
            if a:
                e += a * x[j]
        cs.insert(e - x[g + i] >= 0)
        cs.insert(x[g + i] >= 0)
        cs.insert(x[g + i] <= 1)
    objective = ppl.Linear_Expression(0)
    for i in range(n):
        objective += x[g + i]
    point = ppl.MIP_Problem(g + n, cs, objective, "maximization").optimizing_point()
    E = [i for i in range(n) if point.coefficient(x[g + i]) == 0]
    if not E:
        return Verdict.NOT_FORM_CLOSED.value
    return (Verdict.FORM_CLOSED if len(E) == n and rank(rows, g) == g else Verdict.UNDETERMINED).value


def _worker(solver, M, queue):
    queue.put(solver(M))


IN_PROCESS = 15  # systems with g <= this run their exact peers in-process: a fork costs more than they do


def timed_cdd(M, limit: float, solver=None):
    """(verdict, seconds) of an exact peer (in a child process for large M), or (None, limit) past the limit."""
    solver = solver or cdd_verdict
    if len(M[0]) <= IN_PROCESS:
        t = time.perf_counter()
        return solver(M), time.perf_counter() - t
    ctx = multiprocessing.get_context("fork")
    queue = ctx.Queue()
    proc = ctx.Process(target=_worker, args=(solver, M, queue))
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


def run(sizes, seed: int, limit: float, only=None) -> None:
    rng = random.Random(seed)
    wrong = {"symclosure": 0, "cdd.gmp": 0, "ppl": 0, "float": 0}
    timeouts = {"cdd.gmp": 0, "ppl": 0}
    fallbacks = 0
    print(f"{'system':34s} {'verdict':16s} {'symclosure s':>12s} {'cpu s':>7s} {'how':>8s} {'cdd.gmp s':>10s} {'ppl s':>8s}"
          f" {'float s':>8s} {'cdd/sym':>8s} {'ppl/sym':>8s} {'sym/float':>9s}")
    for name, M, kind in cases(sizes, rng):
        if only and name.split()[0] not in only:  # built all the same: the random draws stay those of a full run
            continue

        def peer(tool, solver):
            """An exact peer's time as text and seconds; its wrong verdicts and timeouts counted."""
            verdict, seconds = timed_cdd(M, limit, solver)
            if verdict is None:
                timeouts[tool] += 1
                return f">{limit:.0f}", seconds
            wrong[tool] += verdict != kind.value
            return f"{seconds:.3f}", seconds

        t, c = time.perf_counter(), time.process_time()
        r = certify(M)
        ts, cs = time.perf_counter() - t, time.process_time() - c
        if not check_report(r.matrix, r.to_json()).ok:  # certify checked it already; again, independently
            raise SystemExit(f"{name}: certificate fails the verifier")
        wrong["symclosure"] += r.verdict is not kind
        t = time.perf_counter()
        fc = float_test(M)
        tf = time.perf_counter() - t
        wrong["float"] += fc != (kind is Verdict.FORM_CLOSED)
        cdd_s, tc = peer("cdd.gmp", cdd_verdict)
        ppl_s, tp = peer("ppl", ppl_verdict) if HAVE_PPL else ("-", None)
        how = HOW.get(r.method, r.method)
        fallbacks += how == "exactLP"
        ppl_ratio = f"{tp / ts:8.1f}" if tp is not None else f"{'-':>8s}"
        print(f"{name:34s} {r.verdict.value:16s} {ts:12.3f} {cs:7.3f} {how:>8s} {cdd_s:>10s} {ppl_s:>8s} {tf:8.3f}"
              f" {tc / ts:8.1f} {ppl_ratio} {ts / tf:9.1f}", flush=True)
    print(f"wrong verdicts: {wrong}; timeouts (> {limit:.0f} s): {timeouts}; "
          f"symclosure needed cdd.gmp's exact LP (how = exactLP) {fallbacks} times")


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--big", action="store_true", help="also 60x100 and 200x300 (minutes)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--cdd-limit", type=float, default=20.0)
    ap.add_argument("--only", nargs="+", metavar="GxN", help="run only these sizes (of the ones above), e.g. 200x300;"
                    " the systems are those of the full run with the same seed")
    a = ap.parse_args()
    run(SMALL + (BIG if a.big else []), a.seed, a.cdd_limit, a.only)
