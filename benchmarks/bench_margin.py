"""Benchmark: certified margins, the exact Ferrari-Canny epsilon and exact boundaries (issue 13, items 3-4).

* ``certified_margin`` on the paper's matrices, the models' M and random disguised
  systems of known verdict (benchmarks/systems.py), with the HiGHS basis rebuilt
  exactly (``auto``) and with cdd.gmp's exact LPs (``exact``); the value is the
  same (checked here), and the share of ``auto`` runs that needed the fallback;
* ``ferrari_canny`` on random rational wrench sets (d = 3 and 6);
* ``model_boundaries`` on Fig. 4 (an angle, through its half-tangent).

Run:  .venv/bin/python benchmarks/bench_margin.py [--reps 3] [--seed 1]

Timings are medians of one run on a shared 2-core machine; nothing here is a test.
"""

from __future__ import annotations

import argparse
import random
import statistics
import sys
import time
from fractions import Fraction as F
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))

import systems  # noqa: E402

from symclosure import certify  # noqa: E402
from symclosure.core.ferrari_canny import ferrari_canny  # noqa: E402
from symclosure.core.margin import certified_margin  # noqa: E402


def _median(fn, reps):
    times, out = [], None
    for _ in range(reps):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times), out


def margins(reps: int, seed: int) -> None:
    from symclosure.model.modelfile import load

    cases = {
        "eq. 41 (4x3)": [[1, -1, 0], [-1, 0, 1], [0, 1, 0], [0, 0, -1]],
        "eq. 47 (3x3)": [[1, -1, 0], [-1, 0, 1], [0, 1, -1]],
    }
    for name in ("fig3d", "fig4"):
        model = load(str(ROOT / "derivations" / f"{name}.toml"))
        cases[f"{name} model ({len(model.matrix.rows)}x{model.matrix.g})"] = model.matrix.at(model.configuration_with({}))
    rng = random.Random(seed)
    for g, n in ((6, 8), (15, 20), (30, 40)):
        for verdict in ("not-form-closed", "form-closed"):
            from symclosure import Verdict

            M = systems.random_system(g, n, Verdict(verdict), rng)
            cases[f"random {verdict} ({n}x{g})"] = M
    print(f"{'system':40s} {'verdict':16s} {'auto s':>9s} {'exact s':>9s}  method (auto)")
    for name, M in cases.items():
        r = certify(M)
        verdict = r.verdict.value
        ta, a = _median(lambda: certified_margin(r.matrix, verdict), reps)
        te, e = _median(lambda: certified_margin(r.matrix, verdict, method="exact"), reps)
        assert a.value == e.value, name
        print(f"{name:40s} {verdict:16s} {ta:9.4f} {te:9.4f}  {a.method}")


def epsilons(reps: int, seed: int) -> None:
    rng = random.Random(seed)
    print(f"\n{'wrench set':30s} {'epsilon':>12s} {'s':>9s}")
    for d, k in ((3, 6), (3, 12), (6, 14), (6, 24)):
        W = [[F(rng.randint(-6, 6), 3) for _ in range(d)] for _ in range(k)]
        t, e = _median(lambda: ferrari_canny(W), reps)
        print(f"{f'{k} wrenches in R^{d}':30s} {float(e.value):12.6f} {t:9.4f}")


def boundaries(reps: int) -> None:
    from symclosure.model.modelfile import load
    from symclosure.sweep.boundaries import model_boundaries

    model = load(str(ROOT / "derivations" / "fig4.toml"))
    model.matrix  # derive once, outside the timing
    t, b = _median(lambda: model_boundaries(model, "theta_1_1", -1, 1, tan_half=True), reps)
    print(f"\nFig. 4, theta_1_1 over tan_half [-1, 1]: {len(b.pieces)} piece(s), "
          f"{len(b.polynomials)} candidate polynomial(s), {t:.3f} s")


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--reps", type=int, default=3)
    p.add_argument("--seed", type=int, default=1)
    args = p.parse_args()
    margins(args.reps, args.seed)
    epsilons(args.reps, args.seed)
    boundaries(args.reps)


if __name__ == "__main__":
    main()
