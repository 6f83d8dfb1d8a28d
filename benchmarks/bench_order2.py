"""Benchmark: order 2 straight from a hand model (issue 12, speed: < 2 s for g <= 15). Not a test: prints figures.

    .venv/bin/python benchmarks/bench_order2.py [MODEL.toml ...]

For each model (default: Fig. 3d, the Fig. 4 hand on a disc, Fig. 2b and 2c from
geometry), in a fresh interpreter each (sympy's cache would otherwise carry
derivatives from one run to the next), the CPU time of every stage of
``symclosure certify MODEL``:

* ``load + M``: reading the model and M at its configuration, as shipped: for a model whose
  contacts are all given by geometry, each contact's row is the exact gradient of its gap
  function at the configuration (symclosure/model/hand.py, ``GraspMatrix.direct``), without
  deriving M symbolically; ``symbolic``: the same with M derived symbolically and compiled
  first (symclosure/model/hand.py, evaluate.py), the route of a sweep and of every model before;
* ``order 1``: the first-order certification;
* ``order 2``: the constraint functions from the model (order2/from_model.py) and the
  order-2 test (order2/second_order.py), as shipped;
* ``order 2, reference``: the same order-2 test with the NAIVE REFERENCE below in place
  of the exact jets and series: M and every Hessian by ``sympy.diff`` of the whole
  functions then substitution, and the Taylor coefficients of an escape path by
  differentiating the composed function ``order`` times (how order2/ computed them
  before this benchmark was written). Both must give the same verdict (checked).

and the whole command (``symclosure certify MODEL``, start-up included): its CPU time (user + system
of the child process) and its wall time, which the machine's load inflates most.
"""

from __future__ import annotations

import json
import resource
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DEFAULT = ["fig3d", "fig4_disc", "fig2b_geometry", "fig2c_geometry"]


def _reference() -> None:
    """Install the naive reference (module docstring) in place of the jets and series."""
    import sympy

    from symclosure.exact.sign import tidy
    from symclosure.order2 import constraints, second_order

    def matrix(self, at=None):
        p = self.point(at)
        return tuple(tuple(tidy(sympy.diff(phi, v).xreplace(p)) for v in self.variables) for phi in self.functions)

    def hessian(self, i, at=None):
        p = self.point(at)
        grad = [sympy.diff(self.functions[i], v) for v in self.variables]
        return sympy.ImmutableMatrix(self.g, self.g,
                                     lambda a, b: tidy(sympy.diff(grad[a], self.variables[b]).xreplace(p)))

    constraints.ConstraintSystem.matrix = matrix
    constraints.ConstraintSystem.hessian = hessian
    second_order.path_series = lambda *args: None  # _taylor then differentiates the composed function


def _stages(path: str, reference: bool) -> dict:
    """Run in a child interpreter: the CPU time of each stage (module docstring)."""
    t = time.process_time()
    from symclosure.cli.certify import load_model
    from symclosure.core.dispatch import certify
    from symclosure.order2.from_model import system_from_model
    from symclosure.order2.second_order import certify_second_order

    if reference:
        _reference()
    out = {"import": time.process_time() - t}
    if reference:  # M derived symbolically and compiled before it is evaluated (GraspMatrix.evaluator)
        from symclosure.model import modelfile

        derive = modelfile.constraint_matrix
        modelfile.constraint_matrix = lambda grasp: _compiled(derive(grasp))
    t = time.process_time()
    model, conf, _digest, M, cols, rows = load_model(path, [])
    out["load + M"] = time.process_time() - t
    t = time.process_time()
    first = certify(M, columns=tuple(cols), rows=tuple(rows))
    out["order 1"] = time.process_time() - t
    t = time.process_time()
    system = system_from_model(model, conf)
    result = certify_second_order(system)
    out["order 2"] = time.process_time() - t
    out["g"] = system.g
    out["verdict"] = f"{first.verdict.value} -> {result.verdict.value} (order {result.order})"
    return out


def _compiled(gm):
    gm.evaluator  # noqa: B018 - derive and compile now
    return gm


def _child(path: str, reference: bool) -> dict:
    code = (f"import json, sys; sys.path.insert(0, {str(ROOT / 'benchmarks')!r}); import bench_order2 as b; "
            f"print(json.dumps(b._stages({path!r}, {reference!r})))")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, stdin=subprocess.DEVNULL,
                       timeout=1800, cwd=ROOT)
    if r.returncode:
        raise SystemExit(f"{path}: {r.stderr.strip().splitlines()[-1] if r.stderr.strip() else 'failed'}")
    return json.loads(r.stdout.strip().splitlines()[-1])


def _command(path: str) -> tuple[float, float]:
    """(CPU, wall) seconds of ``symclosure certify PATH`` in a child process."""
    exe = Path(sys.executable).with_name("symclosure")
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    subprocess.run([str(exe), "certify", path], capture_output=True, stdin=subprocess.DEVNULL, timeout=1800,
                   check=True, cwd=ROOT)
    wall = time.perf_counter() - t
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime, wall


def main(argv) -> None:
    paths = argv or [f"derivations/{n}.toml" for n in DEFAULT]
    print(f"{'model':34} {'g':>2} {'load + M':>9} {'symbolic':>9} {'order 1':>8} {'order 2':>8} {'reference':>10}"
          f" {'ratio':>6} {'cmd CPU':>8} {'cmd wall':>9}  verdict")
    for path in paths:
        new, ref = _child(path, False), _child(path, True)
        if new["verdict"] != ref["verdict"]:
            raise SystemExit(f"{path}: the reference says {ref['verdict']}, the shipped code {new['verdict']}")
        ratio = ref["order 2"] / new["order 2"] if new["order 2"] else float("inf")
        cpu, wall = _command(path)
        print(f"{path:34} {new['g']:>2} {new['load + M']:>8.2f}s {ref['load + M']:>8.2f}s {new['order 1']:>7.2f}s "
              f"{new['order 2']:>7.2f}s {ref['order 2']:>9.2f}s {ratio:>5.1f}x {cpu:>7.2f}s {wall:>8.2f}s  "
              f"{new['verdict']}")
    print("CPU seconds per stage ('symbolic' and 'reference': the routes before, see the module docstring); the "
          "command's CPU and wall time include start-up; the machine's load inflates all of them (wall most)")


if __name__ == "__main__":
    main(sys.argv[1:])
