"""Benchmarks of the model pipeline (issue 4, item 9). Not a test: prints figures.

    .venv/bin/python benchmarks/bench_models.py

1. A five-finger, three-phalanx spatial hand: symbolic derivation of M, then
   evaluation + certification at one configuration (target: < 1 s after the
   derivation).
2. The SARAH-like model (derivations/sarah_like.toml) certified at 1,000
   configurations (target: < 10 s). The configurations turn each finger
   rigidly in its plane by an angle of rational half-tangent (theta_1 and both
   crank angles together), which keeps every four-bar loop closed and M rational.
3. The SARAH-like hand with its loops (issue 12, speed: < 1 s per configuration after the
   first derivation), with its contacts placed by hand (sarah_like.toml: symbolic M, compiled)
   and given by geometry (benchmarks/models/sarah_geometry.toml: M from the gap functions at
   each configuration); then order 2 from the geometric models of derivations/ (< 2 s, g <= 15).
"""

from __future__ import annotations

import itertools
import time
from fractions import Fraction
from pathlib import Path

from symclosure import certify
from symclosure.model import (
    Contact,
    Finger,
    Grasp,
    GraspedObject,
    Hand,
    Transmission,
    Unidirectional,
    constraint_matrix,
    rotation,
)
from symclosure.model.modelfile import load
from symclosure.model.quantities import Angle

ROOT = Path(__file__).resolve().parents[1]


def five_finger_hand() -> tuple[Grasp, dict]:
    azimuths = ["0", "tan_half:1/2", "tan_half:2", "tan_half:-2", "tan_half:-1/2"]
    fingers, contacts, unis, conf = [], [], [], {}
    for k, az in enumerate(azimuths, 1):
        R = rotation(z=az, x="90 deg")
        pos = tuple(R * __import__("sympy").Matrix([2, 0, 0]))
        f = Finger.planar_revolute(f"f{k}", (3, 2, 1), base_position=pos, base_rotation=R)
        fingers.append(f)
        for i, (j, t) in enumerate(zip(f.joints, ("1", "1/2", "1/3"))):
            contacts.append(Contact(f"c{k}{i + 1}", f.name, i + 1, Fraction(1, 2) + Fraction(i, 3)))
            unis.append(Unidirectional(f"u_{j.name}", j.name, 1))
            conf[j.name] = Angle.from_tan_half(t)
    contacts.append(Contact("palm", point=(0, 0, 0), normal=(0, 0, 1)))
    return Grasp(GraspedObject.spatial(), Hand(tuple(fingers), Transmission(unidirectional=tuple(unis))),
                 tuple(contacts)), conf


def _add_half_tangents(a: Fraction, b: Fraction) -> Fraction:
    """tan((x + y)/2) from tan(x/2) and tan(y/2)."""
    return (a + b) / (1 - a * b)


def sarah_configurations(count: int):
    turns = [Fraction(i, 40) for i in range(-5, 5)]  # 10 rigid turns per finger -> 10**3 configurations
    base = {"theta_2": "tan_half:1/2", "theta_3": "tan_half:1/4"}
    t1, p1, p2 = Fraction(1), Fraction(2), Fraction(-3)  # theta_1 = 90 deg, psi_1, psi_2
    for combo in itertools.islice(itertools.product(turns, repeat=3), count):
        conf = {}
        for k, a in enumerate(combo, 1):
            conf[f"theta_1_{k}"] = f"tan_half:{_add_half_tangents(t1, a)}"
            conf[f"psi_1_{k}"] = f"tan_half:{_add_half_tangents(p1, a)}"
            conf[f"psi_2_{k}"] = f"tan_half:{_add_half_tangents(p2, a)}"
            conf[f"theta_2_{k}"] = base["theta_2"]
            conf[f"theta_3_{k}"] = base["theta_3"]
        yield conf


def main() -> None:
    grasp, conf = five_finger_hand()
    t = time.perf_counter()
    gm = constraint_matrix(grasp)
    derive = time.perf_counter() - t
    t = time.perf_counter()
    M = gm.rational_at(conf)
    result = certify(M, columns=list(gm.columns), rows=list(gm.rows))
    once = time.perf_counter() - t
    print(f"five-finger, three-phalanx spatial hand: M is {len(M)}x{len(M[0])}, g = {gm.g}, n_k = {gm.n_k}")
    print(f"  symbolic derivation + compilation: {derive:.2f} s")
    print(f"  evaluate + certify at one configuration: {once:.3f} s (target < 1 s) -> {result.verdict}")

    model = load(ROOT / "derivations" / "sarah_like.toml")
    t = time.perf_counter()
    gm = model.matrix
    derive = time.perf_counter() - t
    confs = list(sarah_configurations(1000))
    t = time.perf_counter()
    verdicts = {}
    for c in confs:
        M = gm.rational_at(c)
        v = certify(M).verdict.value
        verdicts[v] = verdicts.get(v, 0) + 1
    total = time.perf_counter() - t
    print(f"SARAH-like hand: derivation {derive:.2f} s; {len(confs)} configurations evaluated and certified "
          f"in {total:.2f} s (target < 10 s); verdicts {verdicts}")


    geometry()


def geometry() -> None:
    from symclosure.model.modelfile import parse_assignments
    from symclosure.order2.from_model import system_from_model
    from symclosure.order2.second_order import certify_second_order

    t = time.perf_counter()
    model = load(ROOT / "derivations" / "sarah_like.toml")
    gm = model.matrix
    first = time.perf_counter() - t
    times = []
    for turn in ("1", "3/4", "4/3"):  # tan(theta_1 / 2) on every finger: the cranks are solved from it
        conf = model.configuration_with(parse_assignments([f"theta_1_{k}=tan_half:{turn}" for k in (1, 2, 3)]))
        t = time.perf_counter()
        M = gm.at(conf)  # loops solved, M evaluated (exact)
        result = certify(M, columns=list(gm.columns), rows=list(gm.rows))
        times.append(time.perf_counter() - t)
    print(f"SARAH-like 3x3 spatial hand with its loops: load + derivation {first:.2f} s; then solve the loops, "
          f"M ({M.rows}x{M.cols}) and certify: {', '.join(f'{x:.3f}' for x in times)} s (target < 1 s) -> "
          f"{result.verdict}")
    t = time.process_time()
    model = load(ROOT / "benchmarks" / "models" / "sarah_geometry.toml")
    gm = model.matrix
    first = time.process_time() - t
    times = []
    for turn in ("1/3", "1/2", "2/3"):  # the sphere turned about its axis: every pad still touches it
        conf = model.configuration_with({"psi_z": f"tan_half:{turn}"})
        t = time.process_time()
        M = gm.at(conf)  # loops solved, contacts proved, M from the gap functions (exact)
        result = certify(M, columns=list(gm.columns), rows=list(gm.rows))
        times.append(time.process_time() - t)
    print(f"the same hand with its contacts from geometry (benchmarks/models/sarah_geometry.toml): load + contact "
          f"functions {first:.2f} s CPU, no symbolic M (GraspMatrix.direct: {gm.direct}); then solve the loops, "
          f"prove the contacts, M ({M.rows}x{M.cols}) and certify: {', '.join(f'{x:.3f}' for x in times)} s CPU "
          f"(target < 1 s) -> {result.verdict}")
    for name in ("fig3d.toml", "fig2b_geometry.toml", "fig2c_geometry.toml", "fig4_disc.toml"):
        model = load(ROOT / "derivations" / name)
        model.matrix  # noqa: B018 - loaded and its contact functions built, not timed below
        t = time.process_time()
        system = system_from_model(model)
        built = time.process_time() - t
        second = certify_second_order(system)
        total = time.process_time() - t
        g = len(system.columns)
        print(f"order 2 from the model {name} (g = {g}): functions {built:.2f} s, total {total:.2f} s CPU "
              f"(target < 2 s for g <= 15) -> {getattr(second, 'verdict', 'undecided')}")


if __name__ == "__main__":
    main()
