"""Benchmarks of ``symclosure sweep`` (issue 13, speed). Not a test: prints figures.

    .venv/bin/python benchmarks/bench_sweep.py            # the issue's sizes (long: see below)
    .venv/bin/python benchmarks/bench_sweep.py --scale 0.02   # 2 % of every size, times extrapolated

1. Fig. 3d (derivations/fig3d.toml), 10,000 points of u_x in [-1/2, 1/2] with the jaws
   following the box (--at x_1=u_x-1 --at x_2=u_x+1), order 1 and order 2 where
   undetermined, 2 workers (goal < 60 s). M is irrational at almost every point
   (A_y = 4 - (4/3) sqrt(9 - u_x^2)): the algebraic path decides.
2. The SARAH-like hand (derivations/sarah_like.toml), 1,000 points: theta_1 of each
   finger over tan_half:4/5..6/5 (10 x 10 x 10), the crank angles solved from the
   joints (rational: the finger turns rigidly), 2 workers (goal < 20 s).
3. Parallel efficiency from 1 to 2 workers on the Fig. 3d sweep (goal >= 80 %).
4. Peak memory of the sweeping process at 1,000 and 10,000 points (Fig. 3c, rational and
   fast; goal: flat within 10 %): rows stream to chunk files, reports are never held.
5. The same Fig. 3d points as a plain Python loop over certify: (a) reloading the model
   at every point, as ``load_grasp_matrix(path, at)`` does; (b) the model derived once.

6. (``--only 6``) Where a point's time goes: CPU milliseconds a point in each phase
   (M's exact evaluation and its tidying, certify, the margin's solve, the margin's
   independent check), one process, Fig. 3d and SARAH-like.

Each case runs in a fresh interpreter (so its peak memory is its own); the load
average is printed with the figures, since the machine may be shared. Besides the
wall time, each sweep prints its CPU time (this process and its pool workers), which
a loaded machine inflates much less: "CPU ms a point a worker" is the figure to compare
across runs.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
FIG3D = str(ROOT / "derivations" / "fig3d.toml")
FIG3C = str(ROOT / "derivations" / "fig3c.toml")
SARAH = str(ROOT / "derivations" / "sarah_like.toml")
FOLLOW = ["x_1=u_x-1", "x_2=u_x+1"]


def _fig3d_axes(n):
    return [f"u_x=-1/2..1/2:{n}"]


def _sarah_axes(n):
    k = max(2, round(n ** (1 / 3)))
    return [f"theta_1_{f}=tan_half:4/5..6/5:{k}" for f in (1, 2, 3)]


def _case(name: str, n: int, workers: int) -> dict:
    """Run in a child interpreter: one sweep, its time and this process's peak memory."""
    import symclosure
    from symclosure.sweep.driver import plan, run_plan

    model, axes, at = {"fig3d": (FIG3D, _fig3d_axes(n), FOLLOW), "sarah": (SARAH, _sarah_axes(n), []),
                       "fig3c": (FIG3C, [f"x_1=-1..1:{n}"], [])}[name]
    t0 = time.perf_counter()
    spec, m = plan(model, axes, at=at)
    setup = time.perf_counter() - t0
    t1 = time.perf_counter()
    c1 = _cpu()
    df = run_plan(spec, m, workers=workers)
    run = time.perf_counter() - t1
    assert symclosure  # imported as a user would
    return {"case": name, "points": len(df), "workers": workers, "setup_s": setup, "run_s": run,
            "cpu_s": _cpu() - c1,
            "statuses": {str(k): int(v) for k, v in df["status"].value_counts().items()},
            "orders": {str(k): int(v) for k, v in df["order"].value_counts(dropna=False).items()},
            "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024}


def _cpu() -> float:
    """CPU seconds of this process and of its finished children (the pool's workers)."""
    own, kids = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + kids.ru_utime + kids.ru_stime


def _phases(name: str, n: int) -> dict:
    """CPU ms a point in each phase of :func:`symclosure.sweep.point.evaluate_point` (one process)."""
    import collections

    import symclosure.core.dispatch as dispatch
    import symclosure.core.margin as margin
    import symclosure.model.evaluate as evaluate
    import symclosure.sweep.point as point
    import symclosure.verify.margin as vmargin
    from symclosure.sweep.driver import plan

    spent = collections.defaultdict(float)

    def timed(mod, attr, label):
        f = getattr(mod, attr)

        def wrapper(*a, **k):
            t = time.process_time()
            try:
                return f(*a, **k)
            finally:
                spent[label] += time.process_time() - t
        setattr(mod, attr, wrapper)

    labels = ("M (loops, contacts, exact entries)", "of which tidy (radsimp) of irrational entries",
              "certify (with its independent check)", "margin (with its independent check)",
              "of which the margin's independent check")
    timed(point, "_setup", labels[0])
    timed(evaluate, "_exact_simplify", labels[1])  # M compiled (hand-placed contacts)
    import symclosure.model.hand as hand

    if hasattr(hand, "_entry"):  # M from the gap functions (contacts by shapes): its entries tidied here
        timed(hand, "_entry", labels[1])
    timed(dispatch, "certify", labels[2])
    timed(point, "_margin", labels[3])
    timed(vmargin, "check_margin", labels[4])
    assert margin  # the margin module is loaded by point._margin
    model, axes, at = {"fig3d": (FIG3D, _fig3d_axes(n), FOLLOW), "sarah": (SARAH, _sarah_axes(n), [])}[name]
    spec, _ = plan(model, axes, at=at)
    point.evaluate_point(spec, 0)  # warm: caches, HiGHS
    spent.clear()
    t = time.process_time()
    for i in range(1, len(spec.grid)):
        point.evaluate_point(spec, i)
    k = len(spec.grid) - 1
    total = time.process_time() - t
    return {"case": f"phases-{name}", "points": k, "ms": {"total": 1000 * total / k,
            **{key: 1000 * spent[key] / k for key in labels if key in spent}}}


def _loop(n: int, reload_every_point: bool) -> dict:
    """The Fig. 3d points as a plain loop over certify (order 2 where undetermined, as certify MODEL does)."""
    from fractions import Fraction

    from symclosure.core.dispatch import certify
    from symclosure.model.commands import load_grasp_matrix
    from symclosure.model.modelfile import load
    from symclosure.order2.from_model import system_from_model
    from symclosure.order2.second_order import certify_second_order

    t0 = time.perf_counter()
    model = load(FIG3D)
    gm = model.matrix
    setup = time.perf_counter() - t0
    t1 = time.perf_counter()
    c1 = _cpu()
    counts = {}
    for k in range(n):
        u = Fraction(-1, 2) + Fraction(k, max(n - 1, 1))
        at = {"u_x": str(u), "x_1": str(u - 1), "x_2": str(u + 1)}
        if reload_every_point:
            M, cols, rows = load_grasp_matrix(FIG3D, [f"{a}={b}" for a, b in at.items()])
            model = load(FIG3D)
        else:
            M, cols, rows = gm.at(model.configuration_with(at)), gm.columns, gm.rows
        r = certify(M, columns=cols, rows=rows)
        v = r.verdict.value
        if v == "undetermined":
            v = certify_second_order(system_from_model(model, at)).verdict.value
        counts[v] = counts.get(v, 0) + 1
    return {"case": "loop-reload" if reload_every_point else "loop-once", "points": n, "setup_s": setup,
            "run_s": time.perf_counter() - t1, "cpu_s": _cpu() - c1, "statuses": counts}


def _child(args: list[str]) -> dict:
    r = subprocess.run([sys.executable, __file__, *args], capture_output=True, text=True, cwd=ROOT)
    if r.returncode != 0:
        raise SystemExit(f"benchmark case {args} failed:\n{r.stderr}")
    return json.loads(r.stdout.strip().splitlines()[-1])


def _load() -> str:
    return "load average %.1f %.1f %.1f on %d CPUs" % (*os.getloadavg(), os.cpu_count() or 1)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scale", type=float, default=1.0, help="fraction of every size to run (times extrapolated)")
    p.add_argument("--case", help=argparse.SUPPRESS)
    p.add_argument("--points", type=int, help=argparse.SUPPRESS)
    p.add_argument("--workers", type=int, default=2, help=argparse.SUPPRESS)
    p.add_argument("--only", default="1,2,3,4,5", help="which cases, e.g. 1,4 (6: the phases of a point)")
    a = p.parse_args()
    if a.case:
        if a.case.startswith("phases-"):
            out = _phases(a.case.split("-", 1)[1], a.points)
        elif a.case.startswith("loop"):
            out = _loop(a.points, a.case == "loop-reload")
        else:
            out = _case(a.case, a.points, a.workers)
        print(json.dumps(out))
        return
    only = {int(x) for x in a.only.split(",")}

    def scaled(n):
        return max(4, round(n * a.scale))

    def line(r, target_points=None, goal=None):
        per = r["run_s"] / r["points"]
        text = (f"  {r['points']:,} points, {r.get('workers', 1)} worker(s): {r['run_s']:.1f} s "
                f"({1000 * per:.0f} ms a point) + setup {r['setup_s']:.1f} s; {r['statuses']}")
        if "cpu_s" in r:
            text += (f"\n  CPU {r['cpu_s']:.1f} s (all processes): {1000 * r['cpu_s'] / r['points']:.0f} ms a point; "
                     f"on {r.get('workers', 1)} idle core(s) about {r['cpu_s'] / r.get('workers', 1):.1f} s")
        if target_points and target_points != r["points"]:
            text += f"\n  -> {target_points:,} points: about {per * target_points:.0f} s (extrapolated)"
        if goal:
            text += f"  [goal < {goal} s]"
        return text

    print(f"symclosure sweep benchmark; {_load()}")
    fig3d = None
    if 1 in only:
        print("1. Fig. 3d, u_x in [-1/2, 1/2], jaws following, order 1 then 2, 2 workers")
        fig3d = _child(["--case", "fig3d", "--points", str(scaled(10_000)), "--workers", "2"])
        print(line(fig3d, 10_000, 60) + f"; orders {fig3d['orders']}; {_load()}")
    if 2 in only:
        print("2. SARAH-like hand, theta_1 of each finger (rigid turns, rational M), 2 workers")
        r = _child(["--case", "sarah", "--points", str(scaled(1_000)), "--workers", "2"])
        print(line(r, 1_000, 20) + f"; {_load()}")
    if 3 in only:
        n = max(20, scaled(200))
        print(f"3. parallel efficiency, Fig. 3d, {n} points")
        one = _child(["--case", "fig3d", "--points", str(n), "--workers", "1"])
        two = _child(["--case", "fig3d", "--points", str(n), "--workers", "2"])
        eff = one["run_s"] / (2 * two["run_s"])
        print(f"  1 worker {one['run_s']:.1f} s, 2 workers {two['run_s']:.1f} s: efficiency {100 * eff:.0f} % "
              f"[goal >= 80 %]; {_load()}")
    if 4 in only:
        print("4. peak memory of the sweeping process (Fig. 3c, 2 workers)")
        small = _child(["--case", "fig3c", "--points", "1000", "--workers", "2"])
        big = _child(["--case", "fig3c", "--points", "10000", "--workers", "2"])
        print(f"  1,000 points: {small['peak_rss_mb']:.0f} MB ({small['run_s']:.1f} s); 10,000 points: "
              f"{big['peak_rss_mb']:.0f} MB ({big['run_s']:.1f} s): "
              f"{100 * (big['peak_rss_mb'] / small['peak_rss_mb'] - 1):+.1f} % [goal within 10 %]")
    if 5 in only:
        n = max(10, scaled(40))
        print(f"5. the same Fig. 3d points as a plain Python loop over certify ({n} points, 1 process)")
        for case in ("loop-reload", "loop-once"):
            r = _child(["--case", case, "--points", str(n)])
            print(f"  {case}: " + line(r, 10_000).strip())
        if fig3d:
            print(f"  (the sweep above: {1000 * fig3d['run_s'] / fig3d['points']:.0f} ms a point with 2 workers)")
    if 6 in only:
        print("6. where a point's CPU time goes (one process)")
        for name, n in (("fig3d", max(6, scaled(1_000))), ("sarah", 27)):
            r = _child(["--case", f"phases-{name}", "--points", str(n)])
            ms = r["ms"]
            parts = "; ".join(f"{k} {v:.0f} ({100 * v / ms['total']:.0f} %)" for k, v in ms.items() if k != "total")
            print(f"  {name}, {r['points']} points: {ms['total']:.0f} ms a point: {parts}")


if __name__ == "__main__":
    main()
