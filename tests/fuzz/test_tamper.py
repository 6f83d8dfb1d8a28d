"""Fuzzing the independent verifier (issue 11): tampered reports are never accepted unless still a proof.

Strategies take a genuine report (``tests/verify/data``, made by ``symclosure certify
--json``) and mutate one field: a number (+-1, negated, zero, scaled, huge, 0/0), an index,
the verdict, a list (an entry dropped, duplicated or added), a type (null, true, {}, [],
a string, a float), a deletion, or a new key. The property: when the checker accepts a
mutant, an independent recomputation inside the test (fractions for rational M, 60-digit
mpmath for irrational M, the paper's known verdicts for order 2) confirms that it is
still a valid proof. Hostile files go through the command line too: exit 1 or 2, never a
traceback.

Example counts are small by default (fast in CI). For a longer run set the environment
variable ``SYMCLOSURE_FUZZ_EXAMPLES``, e.g.::

    SYMCLOSURE_FUZZ_EXAMPLES=5000 .venv/bin/python -m pytest -p no:cacheprovider tests/fuzz
"""

from __future__ import annotations

import copy
import json
import os
from fractions import Fraction
from pathlib import Path

import mpmath
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from symclosure.cli import main
from symclosure.verify.inputs import read_system
from symclosure.verify.irrational import check_irrational_report
from symclosure.verify.order2 import check_second_order_report, system_functions
from symclosure.verify.rational import check_report

DATA = Path(__file__).resolve().parents[1] / "verify" / "data"
ROOT = Path(__file__).resolve().parents[2]
MATRICES = ROOT / "derivations" / "matrices"
SECOND = ROOT / "derivations" / "second_order"
SCALE = int(os.environ.get("SYMCLOSURE_FUZZ_EXAMPLES", "0") or 0)


def _examples(default: int) -> settings:
    return settings(max_examples=SCALE or default, deadline=None, derandomize=not SCALE,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                           HealthCheck.function_scoped_fixture])


def _report(name):
    return json.loads((DATA / f"{name}.report.json").read_text())


def _matrix(name):
    return [[str(x) for x in row] for row in json.loads((MATRICES / f"{name}.json").read_text())["M"]]


def _paths(node, prefix=()):
    yield prefix
    if isinstance(node, dict):
        for k, v in node.items():
            yield from _paths(v, (*prefix, k))
    elif isinstance(node, list):
        for k, v in enumerate(node):
            yield from _paths(v, (*prefix, k))


ZERO_OVER_ZERO = "(sin(1)**2+cos(1)**2-1)/(sin(2)**2+cos(2)**2-1)"
HOSTILE = [None, True, False, {}, [], "", "x", 1.5, 0, -1, 2, "0", "-1", "1/0", "nan", "oo", "1e999999",
           "9" * 5000, "10**10**10", "9**9**9", ZERO_OVER_ZERO, "sqrt(-1)", [[]], {"a": 1}, "__import__('os')"]


@st.composite
def mutants(draw, report):
    """One field of ``report`` changed (see the module docstring)."""
    report = copy.deepcopy(report)
    paths = [p for p in _paths(report) if p]
    path = draw(st.sampled_from(paths))
    parent = report
    for key in path[:-1]:
        parent = parent[key]
    key = path[-1]
    old = parent[key]
    kind = draw(st.sampled_from(["number", "hostile", "delete", "list", "verdict", "index", "newkey"]))
    if kind == "delete" and isinstance(parent, dict):
        del parent[key]
    elif kind == "newkey" and isinstance(parent, dict):
        parent[draw(st.sampled_from(["extra", "free_cone", "pivot_columns", "escape", "g"]))] = \
            draw(st.sampled_from(HOSTILE))
    elif kind == "list" and isinstance(old, list):
        choice = draw(st.sampled_from(["drop", "dup", "add", "swap"]))
        if choice == "drop" and old:
            old.pop(draw(st.integers(0, len(old) - 1)))
        elif choice == "dup" and old:
            old.append(copy.deepcopy(old[draw(st.integers(0, len(old) - 1))]))
        elif choice == "swap" and len(old) > 1:
            old[0], old[-1] = old[-1], old[0]
        else:
            old.append(draw(st.sampled_from(HOSTILE)))
    elif kind == "verdict":
        report["verdict"] = draw(st.sampled_from(["form-closed", "not-form-closed", "undetermined", "maybe"]))
    elif kind == "index" and type(old) is int:
        parent[key] = old + draw(st.sampled_from([-1, 1, 10, -10, 10**30]))
    elif kind == "number" and isinstance(old, str):
        parent[key] = draw(st.sampled_from([f"({old})+1", f"({old})-1", f"-({old})", "0", f"2*({old})",
                                            f"({old})/3", f"({old})+{ZERO_OVER_ZERO}", f"({old})*10**4000"]))
    else:
        parent[key] = draw(st.sampled_from(HOSTILE))
    return report


# -- independent recomputation ------------------------------------------------------------------
def _q(x):
    return Fraction(str(x))


def _rank(rows):
    A = [list(r) for r in rows]
    r = 0
    for c in range(len(A[0]) if A else 0):
        p = next((i for i in range(r, len(A)) if A[i][c] != 0), None)
        if p is None:
            continue
        A[r], A[p] = A[p], A[r]
        for i in range(len(A)):
            if i != r and A[i][c] != 0:
                f = A[i][c] / A[r][c]
                A[i] = [a - f * b for a, b in zip(A[i], A[r])]
        r += 1
    return r


def _valid_rational(M, report) -> bool:
    """Whether the report is a proof of its verdict, recomputed with fractions (eq. 36-38)."""
    M = [[_q(x) for x in row] for row in M]
    n, g = len(M), len(M[0])
    cert = report["certificate"]
    verdict = report["verdict"]
    Mv = lambda v: [sum(a * b for a, b in zip(row, v)) for row in M]  # noqa: E731
    lTM = lambda lam: [sum(lam[i] * M[i][j] for i in range(n)) for j in range(g)]  # noqa: E731
    if verdict == "not-form-closed":
        return all(x > 0 for x in Mv([_q(x) for x in cert["motion"]]))
    lam = [_q(x) for x in cert["weights"]]
    if any(x != 0 for x in lTM(lam)):
        return False
    if verdict == "form-closed":
        return all(x > 0 for x in lam) and _rank(M) == g
    w = [_q(x) for x in cert["motion"]]
    if not (all(x >= 0 for x in lam) and any(x > 0 for x in lam) and any(x != 0 for x in w)
            and all(x >= 0 for x in Mv(w))):
        return False
    cone = report.get("free_cone") or {}
    for v in cone.get("lineality") or []:
        if any(x != 0 for x in Mv([_q(x) for x in v])):
            return False
    return all(all(x >= 0 for x in Mv([_q(x) for x in v])) for v in cone.get("rays") or [])


def _num(x):
    import sympy

    return mpmath.mpf(sympy.N(sympy.sympify(x), 60))


def _valid_irrational(M, report) -> bool:
    """The same recomputation with 60-digit numbers (|x| < 1e-40 counts as 0); solved (null) entries skipped."""
    with mpmath.workdps(60):
        M = [[_num(x) for x in row] for row in M]
        n, g = len(M), len(M[0])
        cert = report["certificate"]
        zero = lambda x: abs(x) < mpmath.mpf(10) ** -40  # noqa: E731
        if report["verdict"] == "not-form-closed":
            w = [_num(x) for x in cert["motion"]]
            return all(sum(a * b for a, b in zip(row, w)) > 0 for row in M)
        lam = cert["weights"]
        if None not in lam:
            lam = [_num(x) for x in lam]
            if not all(zero(sum(lam[i] * M[i][j] for i in range(n))) for j in range(g)):
                return False
            if report["verdict"] == "form-closed" and not all(x > 0 for x in lam):
                return False
        if report["verdict"] == "undetermined" and None not in cert["motion"]:
            w = [_num(x) for x in cert["motion"]]
            return any(not zero(x) for x in w) and all(sum(a * b for a, b in zip(row, w)) > -10 ** -40 for row in M)
        return True


RATIONAL = ["eq41", "eq47", "fig3a", "eq55_scaled", "lynch_park_12_7"]
IRRATIONAL = ["irrational_eq55_rotated17", "irrational_rectangle_154", "irrational_eq55"]


@pytest.mark.parametrize("name", RATIONAL)
def test_tampered_rational_reports(name):
    M, base = _matrix(name), _report(name)

    @_examples(40)
    @given(mutants(base))
    def run(mutant):
        if check_report(M, mutant).ok:
            assert _valid_rational(M, mutant), mutant

    run()


@pytest.mark.parametrize("name", IRRATIONAL)
def test_tampered_irrational_reports(name):
    M, base = _matrix(name), _report(name)

    @_examples(15)
    @given(mutants(base))
    def run(mutant):
        if check_irrational_report(M, mutant).ok:
            assert _valid_irrational(M, mutant), mutant

    run()


# The verdicts of Table II of the paper (and of Fig. 3b's escape), known independently of the code.
KNOWN = {"fig3d": ("fig3d", "form-closed"), "fig3b": ("fig3b", "not-form-closed")}


@pytest.mark.parametrize("name", sorted(KNOWN))
def test_tampered_order2_reports(name):
    system_file, truth = KNOWN[name]
    system = system_functions(read_system(SECOND / f"{system_file}.toml"))
    base = _report(name)

    @_examples(6)
    @given(mutants(base))
    def run(mutant):
        if check_second_order_report(mutant, system).ok:
            assert mutant["verdict"] == truth, mutant

    run()


# -- hostile files through the command line ----------------------------------------------------
def _hostile_text():
    leaf = st.one_of(st.none(), st.booleans(), st.integers(), st.text(max_size=20),
                     st.sampled_from([x for x in HOSTILE if isinstance(x, str)]))
    tree = st.recursive(leaf, lambda kids: st.one_of(st.lists(kids, max_size=4),
                                                     st.dictionaries(st.sampled_from(
                                                         ["verdict", "certificate", "weights", "motion", "M", "g",
                                                          "system", "second_order", "at", "phi"]), kids,
                                                         max_size=4)), max_leaves=12)
    return st.one_of(tree.map(json.dumps), st.binary(max_size=200).map(lambda b: b.decode("latin-1")),
                     st.integers(1, 3000).map(lambda k: "[" * k + "]" * k),
                     st.sampled_from(['{"M": [[' + "9" * 6000 + "]]}", "{" * 5000, "\x00\xff",
                                      "[system]\nvariables = [\"x\"]\n[[constraint]]\nphi = \"" + "-" * 3000 + "x\"\n"
                                      "[at]\nx = 0\n", "a,b\n" + "1," * 5000 + "\n"]))


@_examples(40)
@given(text=_hostile_text(), suffix=st.sampled_from([".json", ".csv", ".toml"]), role=st.sampled_from(
    ["report", "matrix", "system"]))
def test_hostile_files_through_the_command_line(tmp_path_factory, text, suffix, role):
    tmp = tmp_path_factory.mktemp("fuzz")
    hostile = tmp / f"h{suffix}"
    hostile.write_text(text, encoding="utf-8", errors="surrogateescape")
    genuine = tmp / "r.json"
    genuine.write_text(json.dumps(_report("eq47" if role == "matrix" else "fig3d")))
    if role == "report":
        argv = ["check", str(hostile), "--matrix", str(MATRICES / "eq47.json")]
    elif role == "matrix":
        argv = ["check", str(genuine), "--matrix", str(hostile)]
    else:
        argv = ["check", str(genuine), "--system", str(hostile)]
    assert main(argv) in (1, 2)
