"""Benchmark: the independent rational checker (``symclosure.verify.rational``, FLINT) on large reports.

For each disguised system of known verdict (``benchmarks/systems.py``: not-form-closed,
form-closed and undetermined, small denominators and 12-digit decimals; a near-degenerate
form-closed one with margin 1e-15) it times

* ``certify`` end to end (in-process; it includes one run of the checker on the result),
* ``check_report`` on the saved form of the report (entries as strings, as ``symclosure check``
  reads them), and
* the REFERENCE below on the same report: a plain pure-Python checker with ``Fraction``
  parsing, integer rows and Python loops, ranks modulo 2^61 - 1 with an exact Bareiss
  fallback, which is how the checker worked before FLINT (issue 15). It is here only to be
  timed against; the library does not use it.

Both must accept each genuine report and refuse it once one weight or the motion is changed.

Run:  .venv/bin/python benchmarks/bench_verify.py [--sizes 60x100 200x300] [--seed 1] [--no-reference]

Timings are from one run on a shared machine: compare ratios, not absolute figures (the ratio is
of CPU times, which vary less than wall times when other processes share the cores).
Nothing here is a pass/fail test.
"""

from __future__ import annotations

import argparse
import copy
import random
import sys
import time
from fractions import Fraction as F

from symclosure import Verdict, certify
from symclosure.verify.rational import check_report
from systems import near_degenerate, random_system  # the one generator (benchmarks/systems.py)


# --- REFERENCE: a plain pure-Python Fraction checker (the algorithm the FLINT checker replaced) ----------------

def _ref_rows(M):
    """Integer rows and their positive multipliers: row i of M is rows[i] / d[i]."""
    rows, d = [], []
    for row in M:
        fr = [F(x) for x in row]
        m = 1
        for x in fr:
            m = m * x.denominator // _ref_gcd(m, x.denominator)
        rows.append([x.numerator * (m // x.denominator) for x in fr])
        d.append(m)
    return rows, d


def _ref_gcd(a, b):
    while b:
        a, b = b, a % b
    return a


def _ref_ints(v):
    m = 1
    for x in v:
        m = m * x.denominator // _ref_gcd(m, x.denominator)
    return [int(x * m) for x in v]


def _ref_rank_mod(rows, ncols, p=(1 << 61) - 1):
    a = [[x % p for x in row] for row in rows]
    r = 0
    for c in range(ncols):
        piv = next((i for i in range(r, len(a)) if a[i][c]), None)
        if piv is None:
            continue
        a[r], a[piv] = a[piv], a[r]
        inv = pow(a[r][c], p - 2, p)
        for i in range(r + 1, len(a)):
            if a[i][c]:
                f = a[i][c] * inv % p
                a[i] = [(x - f * y) % p for x, y in zip(a[i], a[r])]
        r += 1
    return r


def _ref_rank_exact(rows, ncols):
    a, r, prev = [list(x) for x in rows], 0, 1
    for c in range(ncols):
        piv = next((i for i in range(r, len(a)) if a[i][c] != 0), None)
        if piv is None:
            continue
        a[r], a[piv] = a[piv], a[r]
        for i in range(r + 1, len(a)):
            a[i] = [(a[r][c] * a[i][j] - a[i][c] * a[r][j]) // prev for j in range(ncols)]
        prev, r = a[r][c], r + 1
    return r


def _ref_rank_at_least(rows, ncols, k):
    return k <= 0 or _ref_rank_mod(rows, ncols) >= k or _ref_rank_exact(rows, ncols) >= k


def reference_check(M, report) -> bool:
    """REFERENCE ONLY: the first-order claims of DESIGN.md in plain Python (no field checks, no messages)."""
    rows, d = _ref_rows(M)
    n, g = len(rows), len(rows[0])
    cert, verdict = report["certificate"], report["verdict"]
    eq = set(report["equality_rows"])

    def products(v):
        w = _ref_ints([F(x) for x in v])
        return [sum(a * b for a, b in zip(row, w)) for row in rows]

    def zero_combination(lam):
        mu = _ref_ints([x / di for x, di in zip(lam, d)])
        return all(sum(mu[i] * rows[i][j] for i in range(n)) == 0 for j in range(g))

    if verdict == "not-form-closed":
        return not eq and all(v > 0 for v in products(cert["motion"]))
    lam = [F(x) for x in cert["weights"]]
    if verdict == "form-closed":
        basis = cert["basis_rows"]
        return (all(x > 0 for x in lam) and zero_combination(lam) and len(set(basis)) == g
                and _ref_rank_at_least([rows[i] for i in basis], g, g) and eq == set(range(n)))
    Mw = products(cert["motion"])
    if any(x < 0 for x in lam) or not any(lam) or not zero_combination(lam) or min(Mw) < 0:
        return False
    if {i for i, x in enumerate(lam) if x > 0} != eq or any(Mw[i] <= 0 for i in range(n) if i not in eq):
        return False
    cone = report.get("free_cone") or {}
    lin = [[F(x) for x in v] for v in cone.get("lineality") or []]
    if any(any(products(v)) for v in lin):
        return False
    if not _ref_rank_at_least([_ref_ints(v) for v in lin], g, len(lin)) or not _ref_rank_at_least(rows, g, g - len(lin)):
        return False
    return all(any(r) and min(products(r)) >= 0 for r in cone.get("rays") or [])


# --- the benchmark -------------------------------------------------------------------------------------------------

def _systems(g, n, rng):
    for kind in Verdict:
        for big in (False, True):
            yield f"{kind.value}, {'12 digits' if big else 'small'}", kind, random_system(g, n, kind, rng, big)
    yield "near-degenerate FC, 1e-15", Verdict.FORM_CLOSED, near_degenerate(g, n, F(1, 10**15), rng)


def _tampered(report):
    bad = copy.deepcopy(report)
    c = bad["certificate"]
    if c.get("weights"):  # weights^T M then changes by row 0 of M, which is not zero
        c["weights"][0] = str(F(c["weights"][0]) + 1)
    else:  # M (-motion) < 0
        c["motion"] = [str(-F(x)) for x in c["motion"]]
    return bad


def _time(fn, *args):
    """(result, wall seconds, CPU seconds of this process): on a shared machine the CPU time varies less."""
    t, c = time.perf_counter(), time.process_time()
    out = fn(*args)
    return out, time.perf_counter() - t, time.process_time() - c


def run(sizes, seed: int, reference: bool) -> None:
    sys.set_int_max_str_digits(0)  # the reference's Fraction(str) reads weights of 5,000 digits and more
    rng = random.Random(seed)
    print("system                          g x n     certify s   check s (cpu)     reference s (cpu)  cpu ratio")
    for g, n in sizes:
        for name, kind, M in _systems(g, n, rng):
            result, tc, _ = _time(certify, M)
            assert result.verdict is kind, (name, result.verdict)
            report = result.to_json()
            S = [[str(x) for x in row] for row in M]
            check, tv, cv = _time(check_report, S, report)
            assert check.ok, check.problems
            bad = _tampered(report)
            assert not check_report(S, bad).ok, name
            if reference:
                ok, tr, cr = _time(reference_check, S, report)
                assert ok and not reference_check(S, bad), name
                ref = f"{tr:8.3f} ({cr:7.3f})  {cr / max(cv, 1e-6):7.1f}x"
            else:
                ref = f"{'(skipped)':>11s}"
            print(f"{name:31s} {g:3d}x{n:<5d} {tc:9.3f} {tv:8.3f} ({cv:6.3f})  {ref}", flush=True)


def _size(text: str):
    g, n = text.lower().split("x")
    return int(g), int(n)


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", nargs="+", type=_size, default=[(60, 100), (200, 300)])
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--no-reference", action="store_true", help="skip the pure-Python reference (minutes at 200x300)")
    a = ap.parse_args()
    run(a.sizes, a.seed, not a.no_reference)
