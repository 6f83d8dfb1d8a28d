"""Fuzzing the independent verifier (issue 11): tampered reports are never accepted unless still a proof.

Strategies take a genuine report (``tests/verify/data``, made by ``symclosure certify
--json``; ``tests/fuzz/data/quartic``: an order-2 undetermined case) and mutate one field:
a number (+-1, negated, zero, scaled, huge, 0/0), an index, the verdict, a list (an entry
dropped, duplicated or added), a type (null, true, {}, [], a string, a float), a deletion,
or a new key. Coordinated mutations change several fields, and M itself, together: a column
M c appended, M T for a column operation T (vectors carried by T^-1 or not), a row scaled
with its weight, weights re-solved for a perturbed M, another report's certificate, cone and
equality-row edits; at order 2 weights or basis rescaled with every claim recomputed, a
basis off the kernel or dependent, a definite reduced form claimed, a wrong inertia.

The property: when the checker accepts a mutant, an independent recomputation inside the
test confirms that it is still a proof. It shares no code with symclosure: fractions for
rational M (the whole first-order contract of DESIGN.md, eq. 36-38: equality rows, basis
rank, lineality spanning ker M), 60-digit mpmath for irrational M, sympy for order 2
(gradients, Hessians, the reduced form Z^T (sum lambda_i Hess phi_i) Z, its minors,
inertia and definiteness, the escape's Taylor coefficients). Tests switch parts of the
checker off and show that the fixed coordinated examples expose each (adversarial finding
F7). Hostile files go through the command line too: exit 1 or 2, never a traceback.

Example counts are small by default (fast in CI). For a longer run set the environment
variable ``SYMCLOSURE_FUZZ_EXAMPLES``, e.g.::

    SYMCLOSURE_FUZZ_EXAMPLES=5000 .venv/bin/python -m pytest -p no:cacheprovider tests/fuzz
"""

from __future__ import annotations

import contextlib
import copy
import functools
import io
import json
import os
import re
from fractions import Fraction
from pathlib import Path

import mpmath
import pytest
import sympy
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
FUZZ_DATA = Path(__file__).resolve().parent / "data"  # quartic: an order-2 undetermined report
SCALE = int(os.environ.get("SYMCLOSURE_FUZZ_EXAMPLES", "0") or 0)


def _examples(default: int) -> settings:
    return settings(max_examples=SCALE or default, deadline=None, derandomize=not SCALE,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                           HealthCheck.function_scoped_fixture])


def _report(name):
    own = FUZZ_DATA / f"{name}.report.json"
    return json.loads((own if own.exists() else DATA / f"{name}.report.json").read_text())


def _system_file(name):
    own = FUZZ_DATA / f"{name}.toml"
    return own if own.exists() else SECOND / f"{name}.toml"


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


# -- the full first-order contract, recomputed with fractions (DESIGN.md; verify/rational.py) ---------------
_EXACT = re.compile(r"\s*[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d{1,4})?\s*")


class _Invalid(Exception):
    """The report is not a proof (the recomputation's own refusal)."""


def _exact(x) -> Fraction:
    """An exact rational from an int or a string "a", "a/b", "1.5e3" (never a float, a bool or 0/0)."""
    if isinstance(x, int) and not isinstance(x, bool):
        return Fraction(x)
    if isinstance(x, sympy.Rational):  # the recomputation's own numbers
        return Fraction(int(x.p), int(x.q))
    if not isinstance(x, str) or len(x) > 20_000:
        raise _Invalid(f"{x!r} is not an exact number")
    parts = x.split("/")
    if len(parts) > 2 or not all(_EXACT.fullmatch(p) for p in parts):
        raise _Invalid(f"{x!r} is not an exact number")
    num = Fraction(parts[0].strip())
    den = Fraction(parts[1].strip()) if len(parts) == 2 else Fraction(1)
    if den == 0:
        raise _Invalid(f"{x!r} divides by zero")
    return num / den


def _vec(v, length, num=_exact) -> list:
    if not isinstance(v, list) or len(v) != length:
        raise _Invalid(f"{v!r} is not a vector of {length} numbers")
    return [num(x) for x in v]


def _indices(v, n) -> list:
    if not isinstance(v, list) or not all(type(i) is int and 0 <= i < n for i in v) or len(set(v)) != len(v):
        raise _Invalid(f"{v!r} is not a list of distinct row indices")
    return v


def _contract(M, report, num=_exact) -> None:
    """Raise _Invalid unless ``report`` proves its verdict for M (eq. 36-38), every claim recomputed:

    not-form-closed: M w > 0 and no equality rows; form-closed: weights > 0, weights^T M = 0, every row an
    equality row, basis_rows g distinct rows of rank g (so rank M = g, C = {0}); undetermined: weights >= 0 and
    nonzero with weights^T M = 0, equality rows = the support of the weights, a motion w != 0 with M w >= 0 that
    is strict off the equality rows, and a free cone (when given) whose lineality is a basis of ker M
    (in ker M, independent, g - rank M of them) and whose rays are nonzero vectors of C.
    """
    M = [[num(x) for x in row] for row in M]
    n, g = len(M), len(M[0])
    if not isinstance(report, dict) or not isinstance(report.get("certificate"), dict):
        raise _Invalid("no certificate")
    for key, size in (("g", g), ("constraints", n)):
        if key in report and not (type(report[key]) is int and report[key] == size):
            raise _Invalid(f"{key} is not {size}")
    cert, verdict = report["certificate"], report.get("verdict")
    eq = set(_indices(report.get("equality_rows"), n))
    Mv = lambda v: [sum(a * b for a, b in zip(row, v)) for row in M]  # noqa: E731
    lTM = lambda lam: [sum(lam[i] * M[i][j] for i in range(n)) for j in range(g)]  # noqa: E731
    if verdict == "not-form-closed":
        if not all(x > 0 for x in Mv(_vec(cert.get("motion"), g, num))) or eq:
            raise _Invalid("M w is not > 0, or equality rows are claimed")
        return
    if verdict not in ("form-closed", "undetermined"):
        raise _Invalid(f"verdict {verdict!r}")
    lam = _vec(cert.get("weights"), n, num)
    if any(x != 0 for x in lTM(lam)) or any(x < 0 for x in lam) or all(x == 0 for x in lam):
        raise _Invalid("weights^T M != 0, or weights not >= 0 and nonzero")
    if verdict == "form-closed":
        basis = _indices(cert.get("basis_rows"), n)
        if not all(x > 0 for x in lam) or eq != set(range(n)) or len(basis) != g or \
                _rank([M[i] for i in basis]) != g:
            raise _Invalid("weights not > 0, equality rows not all rows, or basis rows not of rank g")
        return
    w = _vec(cert.get("motion"), g, num)
    Mw = Mv(w)
    if all(x == 0 for x in w) or any(x < 0 for x in Mw):
        raise _Invalid("motion zero or M w not >= 0")
    if eq != {i for i, x in enumerate(lam) if x > 0} or any(Mw[i] <= 0 for i in range(n) if i not in eq):
        raise _Invalid("equality rows are not the support of the weights, or w not strict off them")
    cone = report.get("free_cone")
    if cone is None:
        return
    if not isinstance(cone, dict):
        raise _Invalid("free_cone is not an object")
    lin = [_vec(v, g, num) for v in (cone.get("lineality") or [])]
    rays = [_vec(v, g, num) for v in (cone.get("rays") or [])]
    if any(any(x != 0 for x in Mv(v)) for v in lin) or _rank(lin) != len(lin) or len(lin) != g - _rank(M):
        raise _Invalid("the lineality is not a basis of ker M")
    if any(all(x == 0 for x in r) or any(x < 0 for x in Mv(r)) for r in rays):
        raise _Invalid("a ray is not a nonzero vector of C")


def _valid_rational(M, report) -> bool:
    """Whether the report is a proof of its verdict for M (:func:`_contract`)."""
    try:
        _contract(M, report)
    except (_Invalid, ValueError, ZeroDivisionError, TypeError, AttributeError, IndexError):
        return False
    return True


# -- irrational M: exact arithmetic in the cyclotomic field Q(zeta), zeta = exp(i pi/180) ------------------
_z = sympy.Symbol("z")
_PHI = sympy.Poly(sympy.cyclotomic_poly(360, _z), _z, domain="QQ")


class _K:
    """An element of Q(zeta_360) (every rational, sqrt(2), sqrt(3), sqrt(5), cos and sin of whole degrees):
    a polynomial in zeta mod the 360th cyclotomic polynomial, so = 0 is exact; a sign is read off a value
    computed at rising precision until it clears its error (never for 0, which is decided first)."""

    __slots__ = ("p",)

    def __init__(self, p):
        self.p = p.rem(_PHI)

    @staticmethod
    def of(q) -> _K:
        return _K(sympy.Poly(sympy.Rational(q), _z, domain="QQ"))

    @staticmethod
    def zeta(k) -> _K:
        return _K(sympy.Poly(_z ** (k % 360), _z, domain="QQ"))

    def _k(self, other):
        return other if isinstance(other, _K) else _K.of(sympy.Rational(str(other)) if isinstance(other, Fraction)
                                                         else other)

    def __add__(self, other):
        return _K(self.p + self._k(other).p)

    __radd__ = __add__

    def __sub__(self, other):
        return _K(self.p - self._k(other).p)

    def __rsub__(self, other):
        return _K(self._k(other).p - self.p)

    def __neg__(self):
        return _K(-self.p)

    def __mul__(self, other):
        return _K(self.p * self._k(other).p)

    __rmul__ = __mul__

    def __truediv__(self, other):
        other = self._k(other)
        if other.p.is_zero:
            raise ZeroDivisionError("division by an exact zero")
        return _K(self.p * other.p.invert(_PHI))

    def sign(self) -> int:
        if self.p.is_zero:
            return 0
        coeffs = [sympy.Rational(c) for c in self.p.all_coeffs()[::-1]]
        for dps in (50, 200, 1000, 5000):
            with mpmath.workdps(dps + 10):
                w = mpmath.expjpi(mpmath.mpf(1) / 180)
                v = mpmath.fsum(mpmath.mpf(c.p) / c.q * w ** k for k, c in enumerate(coeffs))
                if abs(v.imag) > mpmath.mpf(10) ** (-dps // 2) * (1 + abs(v)):
                    raise _Invalid("a complex number where a real one is meant")
                if abs(v.real) > mpmath.mpf(10) ** (-dps):
                    return 1 if v.real > 0 else -1
        raise _Invalid("a sign not decided at 5000 digits")

    def __eq__(self, other):
        return (self - other).p.is_zero

    def __ne__(self, other):
        return not self == other

    def __gt__(self, other):
        return (self - other).sign() > 0

    def __lt__(self, other):
        return (self - other).sign() < 0

    def __ge__(self, other):
        return (self - other).sign() >= 0

    def __le__(self, other):
        return (self - other).sign() <= 0

    __hash__ = None


_SQRT = {2: _K.zeta(45) + _K.zeta(-45), 3: _K.zeta(30) + _K.zeta(-30), 5: 2 * (_K.zeta(36) + _K.zeta(-36)) - 1}


def _sqrt(m: int) -> _K:
    out, r = _K.of(1), m
    for p in (2, 3, 5):
        while r % (p * p) == 0:
            r //= p * p
            out = out * p
        if r % p == 0:
            r //= p
            out = out * _SQRT[p]
    if r != 1:
        raise _Invalid(f"sqrt({m}) is outside Q(zeta_360)")
    return out


def _field(e) -> _K:
    """The sympy number e in Q(zeta_360), or _Invalid."""
    if e.is_Rational:
        return _K.of(e)
    if e.is_Add or e.is_Mul:
        parts = [_field(a) for a in e.args]
        out = parts[0]
        for a in parts[1:]:
            out = out + a if e.is_Add else out * a
        return out
    if e.is_Pow and e.exp.is_Rational and e.exp.q in (1, 2) and abs(e.exp.p) <= 64:
        base = _field(e.base) if e.exp.q == 1 else None
        if e.exp.q == 2:
            if not (e.base.is_Rational and e.base > 0):
                raise _Invalid(f"{e} is outside Q(zeta_360)")
            base = _sqrt(int(e.base.p)) / _sqrt(int(e.base.q))
        out = _K.of(1)
        for _ in range(abs(e.exp.p)):
            out = out * base
        return out if e.exp.p > 0 else _K.of(1) / out
    if isinstance(e, (sympy.cos, sympy.sin)):
        q = e.args[0] / sympy.pi
        if not (q.is_Rational and (180 * q).is_integer):
            raise _Invalid(f"{e} is not at a whole degree")
        k = int(180 * q)
        if isinstance(e, sympy.cos):
            return (_K.zeta(k) + _K.zeta(-k)) / 2
        return (_K.zeta(k) - _K.zeta(-k)) * _K.zeta(270) / 2
    raise _Invalid(f"{e} is outside Q(zeta_360)")


def _algebraic(x) -> _K:
    """An entry of M or of a certificate on an irrational path, exactly (bounded text; never a float)."""
    if isinstance(x, _K):
        return x
    if isinstance(x, int) and not isinstance(x, bool):
        return _K.of(x)
    if not isinstance(x, str) or len(x) > 2000 or x.count("**") > 1:
        raise _Invalid(f"{x!r} is not an exact number the test reads")
    return _field(sympy.sympify(x, locals={"E": sympy.E}))


def _solve(A, b):
    """The unique x with A x = b (A square, exact), or _Invalid."""
    k = len(A)
    if any(len(r) != k for r in A) or _rank(A) != k:
        raise _Invalid("a solved entry's system is not square and nonsingular")
    T = [list(r) + [bi] for r, bi in zip(A, b)]
    for c in range(k):
        p = next(i for i in range(c, k) if T[i][c] != 0)
        T[c], T[p] = T[p], T[c]
        T[c] = [x / T[c][c] for x in T[c]]
        for i in range(k):
            if i != c and T[i][c] != 0:
                T[i] = [a - T[i][c] * bb for a, bb in zip(T[i], T[c])]
    return [r[k] for r in T]


def _filled(M, report):
    """The report with its solved (null) entries solved exactly (Certificate: weights null exactly on
    basis_rows B, lambda_B^T M[B, J] = -sum_{i not in B} lambda_i M[i, J]; motion and lineality null exactly
    on J = pivot_columns, M[B, J] w_J = -M[B, F] w_F)."""
    rep = copy.deepcopy(report)
    cert = rep.get("certificate")
    if not isinstance(cert, dict):
        return rep
    n, g = len(M), len(M[0])
    B, J = cert.get("basis_rows"), cert.get("pivot_columns")
    cols = list(range(g)) if J is None else J
    lam = cert.get("weights")
    if isinstance(lam, list) and None in lam:
        B = _indices(B, n)
        if [i for i, x in enumerate(lam) if x is None] != sorted(B):
            raise _Invalid("weights are not null exactly on basis_rows")
        known = {i: _algebraic(x) for i, x in enumerate(lam) if x is not None}
        rhs = [-sum((known[i] * M[i][j] for i in known), _K.of(0)) for j in cols]
        for i, x in zip(B, _solve([[M[i][j] for i in B] for j in cols], rhs)):
            lam[i] = x
    vectors = [cert.get("motion")] + list(((rep.get("free_cone") or {}).get("lineality") or []))
    for v in vectors:
        if isinstance(v, list) and None in v:
            B, J = _indices(B, n), _indices(J, g)
            if [j for j, x in enumerate(v) if x is None] != sorted(J):
                raise _Invalid("a vector is not null exactly on pivot_columns")
            F = [j for j in range(g) if j not in J]
            rhs = [-sum((M[i][j] * _algebraic(v[j]) for j in F), _K.of(0)) for i in B]
            for j, x in zip(J, _solve([[M[i][j] for j in J] for i in B], rhs)):
                v[j] = x
    return rep


def _contract_irrational(M, report) -> None:
    """:func:`_contract` in Q(zeta_360), after the solved entries are solved; the pivot claim (M[B, J]
    nonsingular, rank of the equality rows = |B|) and a scaling (factors > 0, diag(r) M diag(c) rational)."""
    M = [[_algebraic(x) for x in row] for row in M]
    n, g = len(M), len(M[0])
    full = _filled(M, report)
    _contract(M, full, num=_algebraic)
    cert = full["certificate"]
    if cert.get("pivot_columns") is not None:
        B, J = _indices(cert.get("basis_rows"), n), _indices(cert["pivot_columns"], g)
        E = full.get("equality_rows") or []
        if len(B) != len(J) or not set(B) <= set(E) or _rank([[M[i][j] for j in J] for i in B]) != len(B) or \
                _rank([M[i] for i in E]) != len(B):
            raise _Invalid("pivot claim")
    if full.get("path") == "scaled-to-rational" or "scaling" in full:
        sc = full.get("scaling")
        if not isinstance(sc, dict):
            raise _Invalid("no scaling")
        r, c = _vec(sc.get("rows"), n, _algebraic), _vec(sc.get("columns"), g, _algebraic)
        if not all(x > 0 for x in r + c) or \
                any((r[i] * M[i][j] * c[j]).p.degree() > 0 for i in range(n) for j in range(g)):
            raise _Invalid("scaling")


def _valid_irrational(M, report) -> bool:
    """Whether the report is a proof of its verdict for M, recomputed exactly in Q(zeta_360)."""
    try:
        _contract_irrational(M, report)
    except (_Invalid, ValueError, ZeroDivisionError, TypeError, AttributeError, IndexError, KeyError,
            sympy.SympifyError, RecursionError):
        return False
    return True


RATIONAL = ["eq41", "eq47", "fig3a", "eq55_scaled", "lynch_park_12_7"]
IRRATIONAL = ["irrational_eq55_rotated17", "irrational_rectangle_154", "irrational_eq55"]


@pytest.mark.parametrize("name", RATIONAL)
def test_tampered_rational_reports(name):
    M, base = _matrix(name), _report(name)
    found = _counterexamples(_fixed_coordinated(name))  # every run: the fixed coordinated mutants too
    assert not found, f"accepted, but not a proof: {found[0]}"

    @_examples(40)
    @given(st.one_of(mutants(base).map(lambda m: (M, m)), st.sampled_from(_fixed_coordinated(name))))
    def run(example):
        M2, mutant = example
        if check_report(M2, mutant).ok:
            assert _valid_rational(M2, mutant), (M2, mutant)

    run()


# -- coordinated mutations: several fields (and M itself) changed together -------------------------------
def _s(x: Fraction) -> str:
    return str(x)


def _comb(pairs) -> str:
    """sum c * x over (c, x) as an exact string: a rational when every x is one, else an expression."""
    try:
        return _s(sum((c * _exact(x) for c, x in pairs), Fraction(0)))
    except _Invalid:
        return " + ".join(f"({c})*({x})" for c, x in pairs if c != 0) or "0"


def _inverse(T):
    """T^-1 by Gauss-Jordan over the rationals, or None when T is singular."""
    k = len(T)
    A = [list(r) + [Fraction(int(i == j)) for j in range(k)] for i, r in enumerate(T)]
    for c in range(k):
        p = next((i for i in range(c, k) if A[i][c] != 0), None)
        if p is None:
            return None
        A[c], A[p] = A[p], A[c]
        A[c] = [x / A[c][c] for x in A[c]]
        for i in range(k):
            if i != c and A[i][c] != 0:
                A[i] = [a - A[i][c] * b for a, b in zip(A[i], A[c])]
    return [r[k:] for r in A]


def _kernel(M):
    """A basis of ker M (sympy, exact)."""
    import sympy

    return [[Fraction(str(x)) for x in v] for v in sympy.Matrix([[sympy.Rational(str(x)) for x in r] for r in M])
            .nullspace()]


def _map_vectors(report, f):
    """Apply f to the motion, the lineality and the rays (not null entries)."""
    cert = report["certificate"]
    if cert.get("motion") is not None:
        cert["motion"] = f(cert["motion"])
    cone = report.get("free_cone")
    if cone:
        cone["lineality"] = [f(v) for v in cone.get("lineality") or []]
        cone["rays"] = [f(v) for v in cone.get("rays") or []]


def _add_column(M, report, c, complete):
    """M' = [M | M c]: rank unchanged, ker M' one larger. Vectors get a 0; with ``complete`` the lineality also
    gets the new kernel vector (c, -1), and a form-closed report a g+1'th basis row (it cannot be nonsingular)."""
    M2 = [[*r, _comb(zip(c, r))] for r in M]
    rep = copy.deepcopy(report)
    _map_vectors(rep, lambda v: [*v, "0"])
    rep["g"] = len(M2[0])
    if "columns" in rep:
        rep["columns"] = [*rep["columns"], "extra"]
    if complete and rep.get("free_cone"):
        rep["free_cone"]["lineality"].append([*map(_s, c), "-1"])
    basis = rep["certificate"].get("basis_rows")
    if complete and isinstance(basis, list):
        rep["certificate"]["basis_rows"] = [*basis, *[i for i in range(len(M)) if i not in basis][:1]]
    return M2, rep


def _transform(M, report, T, carry):
    """M' = M T (column operations): weights^T M' = 0 still; with ``carry`` (and T invertible) the motion,
    lineality and rays become T^-1 v, so M' T^-1 v = M v and a valid report stays valid."""
    g = len(M[0])
    M2 = [[_comb((T[k][j], row[k]) for k in range(g)) for j in range(g)] for row in M]
    rep = copy.deepcopy(report)
    Ti = _inverse(T)
    if carry and Ti is not None:
        try:
            _map_vectors(rep, lambda v: [_s(sum(Ti[i][k] * _exact(v[k]) for k in range(g))) for i in range(g)])
        except _Invalid:  # a solved (null) entry: carried as it is
            pass
    return M2, rep


def _scale_row(M, report, i, c, carry):
    """Row i of M times c; with ``carry`` weight i divided by c (a valid proof for c > 0)."""
    M2 = [list(r) for r in M]
    M2[i] = [_comb([(c, x)]) for x in M2[i]]
    rep = copy.deepcopy(report)
    lam = rep["certificate"].get("weights")
    if carry and lam is not None and c != 0:
        lam[i] = _s(_exact(lam[i]) / c)
    return M2, rep


def _resolve(M, report, i, j, delta):
    """M[i][j] + delta, and the certificate re-solved for it (sympy): weights from the left kernel, motion and
    lineality from the kernel, equality rows from the weights; the verdict kept. Valid or not, as it happens."""
    M2 = [list(r) for r in M]
    M2[i][j] = _s(_exact(M2[i][j]) + delta)
    rep = copy.deepcopy(report)
    Q = [[_exact(x) for x in r] for r in M2]
    left = _kernel([list(col) for col in zip(*Q)])
    ker = _kernel(Q)
    cert = rep["certificate"]
    if left and cert.get("weights") is not None:
        lam = left[0] if sum(left[0]) >= 0 else [-x for x in left[0]]
        cert["weights"] = [_s(x) for x in lam]
        if rep.get("verdict") == "undetermined":
            rep["equality_rows"] = [k for k, x in enumerate(lam) if x > 0]
    if ker and cert.get("motion") is not None:
        cert["motion"] = [_s(x) for x in ker[0]]
    if rep.get("free_cone"):
        rep["free_cone"]["lineality"] = [[_s(x) for x in v] for v in ker]
    return M2, rep


def _nudge(M, report, key, eps):
    """An entry of the weights or the motion moved by a tiny eps: a near-zero that is no zero."""
    rep = copy.deepcopy(report)
    v = rep["certificate"].get(key)
    if isinstance(v, list) and v and v[0] is not None:
        v[0] = f"({v[0]}) + {eps}"
    return M, rep


def _swap(M, report, other):
    """Another report's certificate, equality rows, free cone and verdict, on this M."""
    rep = copy.deepcopy(report)
    for key in ("verdict", "certificate", "equality_rows", "free_cone"):
        rep[key] = copy.deepcopy(other.get(key))
    return M, rep


def _edit_cone(M, report, how):
    rep = copy.deepcopy(report)
    cone = rep.get("free_cone") or {"lineality": [], "rays": []}
    rep["free_cone"] = cone
    lin, g = cone.setdefault("lineality", []), len(M[0])
    if how == "drop" and lin:
        lin.pop()
    elif how == "dup" and lin:
        lin.append(list(lin[0]))
    elif how == "double" and lin:
        lin[0] = [_s(2 * _exact(x)) for x in lin[0]]
    elif how == "unit":
        lin.append(["1", *["0"] * (g - 1)])
    elif how == "ray" and lin:
        cone.setdefault("rays", []).append([_s(-_exact(x)) for x in lin[0]])
    else:
        cone["rays"] = [*(cone.get("rays") or []), ["0"] * g]
    return M, rep


def _edit_equalities(M, report, how):
    rep = copy.deepcopy(report)
    n, eq = len(M), list(rep.get("equality_rows") or [])
    rep["equality_rows"] = {"drop": eq[:-1], "all": list(range(n)), "none": [],
                            "first": [0], "rest": list(range(1, n))}[how]
    return M, rep


def coordinated(name):
    """(M', report'): a coordinated change of M and the certificate (see the helpers above)."""
    M, report = _matrix(name), _report(name)
    n, g = len(M), len(M[0])
    small = st.integers(-2, 2)
    return st.one_of(
        st.tuples(st.lists(small, min_size=g, max_size=g), st.booleans()).map(
            lambda a: _add_column(M, report, [Fraction(x) for x in a[0]], a[1])),
        st.tuples(st.lists(st.lists(small, min_size=g, max_size=g), min_size=g, max_size=g), st.booleans()).map(
            lambda a: _transform(M, report, [[Fraction(x) for x in r] for r in a[0]], a[1])),
        st.tuples(st.integers(0, n - 1), st.sampled_from([Fraction(2), Fraction(1, 3), Fraction(-1), Fraction(0)]),
                  st.booleans()).map(lambda a: _scale_row(M, report, *a)),
        st.tuples(st.integers(0, n - 1), st.integers(0, g - 1), st.sampled_from([-1, 1, Fraction(1, 2)])).map(
            lambda a: _resolve(M, report, *a)),
        st.sampled_from(RATIONAL).map(lambda other: _swap(M, report, _report(other))),
        st.sampled_from(["drop", "dup", "double", "unit", "ray", "zero"]).map(lambda h: _edit_cone(M, report, h)),
        st.sampled_from(["drop", "all", "none", "first", "rest"]).map(lambda h: _edit_equalities(M, report, h)),
    )


def _fixed_coordinated(name):
    """The same constructions at fixed arguments: the examples every run checks (and the broken-verifier test);
    for irrational M without the re-solved weights (they need a rational M)."""
    M, report = _matrix(name), _report(name)
    n, g = len(M), len(M[0])
    one = [Fraction(1)] + [Fraction(0)] * (g - 1)
    identity = [[Fraction(int(i == j)) for j in range(g)] for i in range(g)]
    singular = [list(r) for r in identity]
    singular[-1] = [Fraction(0)] * g  # the last column of M T is 0: rank drops when it was needed
    shear = [list(r) for r in identity]
    shear[0] = [Fraction(1)] * g
    out = [_add_column(M, report, one, False), _add_column(M, report, one, True),
           _transform(M, report, singular, True), _transform(M, report, shear, True),
           _transform(M, report, shear, False), _scale_row(M, report, 0, Fraction(2), True),
           _scale_row(M, report, 0, Fraction(-1), True)]
    if name in RATIONAL:
        out.append(_resolve(M, report, 0, 0, 1))
    out += [_nudge(M, report, key, Fraction(1, 10**e)) for key in ("weights", "motion") for e in (30, 45)]
    out += [_swap(M, report, _report(other)) for other in RATIONAL + IRRATIONAL if other != name]
    out += [_edit_cone(M, report, h) for h in ("drop", "dup", "double", "unit", "ray", "zero")]
    out += [_edit_equalities(M, report, h) for h in ("drop", "all", "none", "first", "rest")]
    return out


def _counterexamples(examples, check=None):
    """The (M, report) the checker accepts although the recomputation refutes them."""
    check = check or check_report
    return [(M, rep) for M, rep in examples if check(M, rep).ok and not _valid_first_order(M, rep)]


def _valid_first_order(M, report) -> bool:
    """The recomputation the report's path calls for: fractions, or Q(zeta_360) for irrational M."""
    rational = not isinstance(report, dict) or report.get("path", "rational") == "rational"
    return _valid_rational(M, report) if rational else _valid_irrational(M, report)


@pytest.mark.parametrize("name", RATIONAL)
def test_coordinated_rational_mutants(name):
    @_examples(30)
    @given(coordinated(name))
    def run(example):
        M, mutant = example
        if check_report(M, mutant).ok:
            assert _valid_rational(M, mutant), (M, mutant)

    run()


@pytest.mark.parametrize("name", RATIONAL)
def test_fixed_coordinated_rational_mutants(name):
    examples = _fixed_coordinated(name)
    assert _counterexamples(examples) == []
    # The recomputation is no constant: the genuine report is valid, and so is some mutant the checker accepts.
    assert _valid_rational(_matrix(name), _report(name))
    assert any(check_report(M, r).ok and _valid_rational(M, r) for M, r in examples)
    assert any(not _valid_rational(M, r) for M, r in examples)


@pytest.mark.parametrize("broken", ["_rank_at_least", "_check_free_cone", "_zero_combination"])
def test_the_property_catches_a_broken_rational_checker(monkeypatch, broken):
    """Switch a part of the checker off (adversarial finding F7: every rank bound holds, no free-cone check,
    weights^T M = 0 unchecked): the fixed examples must expose it."""
    import symclosure.verify.rational as rational

    monkeypatch.setattr(rational, broken, (lambda Z, k: True) if broken == "_rank_at_least" else (lambda *a: None))
    found = [ex for name in RATIONAL for ex in _counterexamples(_fixed_coordinated(name))]
    assert found, f"the property did not notice a checker with {broken}"


@pytest.mark.parametrize("name", IRRATIONAL)
def test_fixed_coordinated_irrational_mutants(name):
    examples = _fixed_coordinated(name)
    assert _counterexamples(examples) == []
    assert _valid_irrational(_matrix(name), _report(name))
    assert any(check_report(M, r).ok and _valid_irrational(M, r) for M, r in examples)
    assert any(not _valid_irrational(M, r) for M, r in examples)


@pytest.mark.parametrize("bits", [16, 64])
def test_the_property_catches_a_broken_irrational_checker(monkeypatch, bits):
    """The irrational checker's most important bug class (adversarial finding F7): a near-zero taken for a
    zero (a separation bound of 16 or 64 bits instead of the proved one)."""
    import symclosure.verify.irrational as irrational

    monkeypatch.setattr(irrational, "_zero_bits", lambda U, N, D: bits)
    found = [ex for name in IRRATIONAL for ex in _counterexamples(_fixed_coordinated(name))]
    assert found, f"the property did not notice an irrational checker with a {bits}-bit zero test"


@pytest.mark.parametrize("name", IRRATIONAL)
def test_coordinated_irrational_mutants(name):
    M, base = _matrix(name), _report(name)

    @_examples(8)
    @given(st.one_of(mutants(base).map(lambda m: (M, m)), st.sampled_from(_fixed_coordinated(name))))
    def run(example):
        M2, mutant = example
        if check_report(M2, mutant).ok:
            assert _valid_first_order(M2, mutant), (M2, mutant)

    run()


@pytest.mark.parametrize("name", IRRATIONAL)
def test_tampered_irrational_reports(name):
    M, base = _matrix(name), _report(name)
    found = _counterexamples(_fixed_coordinated(name))  # every run: the fixed coordinated mutants too
    assert not found, f"accepted, but not a proof: {found[0]}"

    @_examples(15)
    @given(mutants(base))
    def run(mutant):
        if check_irrational_report(M, mutant).ok:
            assert _valid_irrational(M, mutant), mutant

    run()


# -- order 2: the contract recomputed with sympy from the genuine report's functions --------------------
@functools.lru_cache(maxsize=None)
def _truth(name):
    """(system, X, phis, w0, M, Hessians) of a genuine order-2 report: sympy, exact, at w0."""
    system = _report(name)["system"]
    X = sympy.symbols(system["variables"])
    names = dict(zip(system["variables"], X))
    phis = [sympy.sympify(c["phi"], locals=names) for c in system["constraints"]]
    at = {x: sympy.Rational(a) for x, a in zip(X, system["at"])}
    M = [[sympy.nsimplify(sympy.simplify(sympy.diff(p, x).subs(at))) for x in X] for p in phis]
    H = [sympy.Matrix([[sympy.simplify(sympy.diff(p, a, b).subs(at)) for b in X] for a in X]) for p in phis]
    assert all(sympy.simplify(p.subs(at)) == 0 for p in phis)
    return system, X, phis, at, M, H


def _exacts(v, length=None):
    if not isinstance(v, list) or (length is not None and len(v) != length):
        raise _Invalid(f"{v!r} is not a list of {length} numbers")
    return [_rational_expr(x) for x in v]


def _rational_expr(x):
    """An exact rational, also written as an expression ("-(0)", "(1)+1": the order-2 checker reads those)."""
    try:
        q = _exact(x)
        return sympy.Rational(q.numerator, q.denominator)
    except _Invalid:
        if not isinstance(x, str) or len(x) > 2000 or x.count("**") > 1:
            raise
    try:
        e = sympy.sympify(x, locals={})
    except (sympy.SympifyError, TypeError, ValueError, SyntaxError) as exc:
        raise _Invalid(f"{x!r} is not an exact number") from exc
    if not isinstance(e, sympy.Basic) or not e.is_number:
        raise _Invalid(f"{x!r} is not a number")
    e = e if e.is_Rational else sympy.simplify(e)
    if not e.is_Rational:
        raise _Invalid(f"{x!r} is not a rational number")
    return e


def _claims(name, lam, Z):
    """What weights lam and basis Z entail: (form sum lam_i H_i, reduced form Z^T F Z, leading minors, signs,
    inertia) - the reduced form's inertia from its eigenvalues (sympy), independent of the minors."""
    H = _truth(name)[5]
    g = H[0].shape[0]
    F = sympy.zeros(g, g)
    for li, Hi in zip(lam, H):
        F += li * Hi
    F = F.applyfunc(sympy.nsimplify)
    Zm = sympy.Matrix(Z).T if Z else sympy.zeros(g, 0)
    R = (Zm.T * F * Zm).applyfunc(sympy.simplify)
    k = R.shape[0]
    minors = [sympy.simplify(R[:m, :m].det()) for m in range(1, k + 1)]
    eig = [e for e, mult in R.eigenvals().items() for _ in range(mult)] if k else []
    inertia = {"positive": sum(1 for e in eig if e > 0), "zero": sum(1 for e in eig if e == 0),
               "negative": sum(1 for e in eig if e < 0)}
    return F, R, minors, [int(sympy.sign(d)) for d in minors], inertia


def _same(value, claim) -> bool:
    return sympy.simplify(sympy.sympify(value) - _rational_expr(claim)) == 0


def _contract2(name, report) -> None:
    """Raise _Invalid unless ``report`` proves its verdict for the genuine system of ``name`` (DESIGN.md, order 2):
    the system and M as derived; a valid undetermined first-order certificate; weights >= 0, nonzero,
    weights^T M = 0; a basis of ker M_S (S the support); form, reduced form, minors, signs and inertia as
    recomputed; form-closed iff the reduced form is negative definite (or the basis empty), undetermined only
    without an escape and with a first-order motion, not-form-closed with an escape whose leading Taylor
    coefficients are as claimed and positive (or the function vanishes identically)."""
    system, X, phis, at, M, H = _truth(name)
    n, g = len(M), len(X)
    if not isinstance(report, dict) or not isinstance(report.get("system"), dict):
        raise _Invalid("no system")
    got = report["system"]
    if got.get("variables") != system["variables"] or not isinstance(got.get("constraints"), list) or \
            [c.get("phi") if isinstance(c, dict) else c for c in got["constraints"]] != \
            [c["phi"] for c in system["constraints"]] or \
            _exacts(got.get("at"), g) != [at[x] for x in X]:
        raise _Invalid("another system")
    rows = report.get("matrix")
    if not isinstance(rows, list) or len(rows) != n or \
            not all(_same(M[i][j], x) for i, r in enumerate(rows) for j, x in enumerate(_exacts(r, g))):
        raise _Invalid("matrix is not the gradients at w0")
    verdict, order, fo = report.get("verdict"), report.get("order"), report.get("first_order")
    Ms = [[str(x) for x in r] for r in M]
    if fo is not None:
        _contract(Ms, fo)
    if order == 1:
        if fo is None or fo.get("verdict") != verdict or verdict == "undetermined" or \
                report.get("second_order") is not None:
            raise _Invalid("order 1 but first order does not decide")
        return
    if type(order) is not int or order != 2 or (fo is not None and fo.get("verdict") != "undetermined"):
        raise _Invalid("order 2 without an undetermined first order")
    so = report.get("second_order")
    if not isinstance(so, dict):
        raise _Invalid("no second_order")
    lam = _exacts(so.get("weights"), n)
    if any(x < 0 for x in lam) or all(x == 0 for x in lam) or \
            any(sympy.simplify(sum(lam[i] * M[i][j] for i in range(n))) != 0 for j in range(g)):
        raise _Invalid("weights")
    S = [i for i in range(n) if lam[i] > 0]
    basis = so.get("basis")
    if not isinstance(basis, list):
        raise _Invalid("basis")
    Z = [_exacts(z, g) for z in basis]
    MS = sympy.Matrix([M[i] for i in S])
    if any(sympy.simplify(x) != 0 for z in Z for x in MS * sympy.Matrix(z)) or \
            (Z and sympy.Matrix(Z).rank() != len(Z)) or len(Z) != g - MS.rank(simplify=True):
        raise _Invalid("basis is not a basis of ker M_S")
    if "weights_unique" in so:
        E = fo.get("equality_rows") if isinstance(fo, dict) else None
        if not isinstance(E, list):
            raise _Invalid("weights_unique without equality rows")
        ME = sympy.Matrix([M[i] for i in E])
        if so["weights_unique"] not in (True, False) or so["weights_unique"] != (len(E) - ME.rank() == 1):
            raise _Invalid("weights_unique")
    F, R, minors, signs, inertia = _claims(name, lam, Z)
    k = len(Z)
    form = so.get("form", [[str(x) for x in F.row(a)] for a in range(g)])
    if not isinstance(form, list) or len(form) != g or \
            not all(_same(F[a, b], x) for a, r in enumerate(form) for b, x in enumerate(_exacts(r, g))):
        raise _Invalid("form")
    red = so.get("reduced_form")
    if not isinstance(red, list) or len(red) != k or \
            not all(_same(R[a, b], x) for a, r in enumerate(red) for b, x in enumerate(_exacts(r, k))):
        raise _Invalid("reduced_form")
    claimed = so.get("minor_signs")
    if not all(_same(d, x) for d, x in zip(minors, _exacts(so.get("minors"), k))) or \
            not isinstance(claimed, list) or any(type(c) is not int for c in claimed) or claimed != signs:
        raise _Invalid("minors")
    if "inertia" in so and so["inertia"] != inertia:
        raise _Invalid("inertia")
    definite = k == 0 or sympy.Matrix(R).is_negative_definite
    escape = so.get("escape")
    if verdict == "form-closed":
        if not definite or escape is not None:
            raise _Invalid("form-closed without a negative definite reduced form")
    elif verdict == "undetermined":
        if definite or escape is not None or fo is None:
            raise _Invalid("undetermined, but order 2 decides (or no first-order motion)")
    elif verdict == "not-form-closed":
        _escape(phis, X, at, escape)
    else:
        raise _Invalid(f"verdict {verdict!r}")


def _escape(phis, X, at, escape) -> None:
    """An exact escape w0 + t v + t^2/2 a: each phi's first nonzero Taylor coefficient as claimed and > 0."""
    if not isinstance(escape, dict) or not isinstance(escape.get("leading"), list) or \
            len(escape["leading"]) != len(phis):
        raise _Invalid("escape")
    v, a = _exacts(escape.get("direction"), len(X)), _exacts(escape.get("acceleration"), len(X))
    if all(x == 0 for x in v):
        raise _Invalid("escape direction 0")
    t = sympy.Symbol("t")
    path = {x: at[x] + t * vi + t ** 2 * ai / 2 for x, vi, ai in zip(X, v, a)}
    for phi, lead in zip(phis, escape["leading"]):
        f = phi.subs(path)
        if not isinstance(lead, dict):
            raise _Invalid("escape.leading")
        if lead.get("identically_zero") is True:
            if sympy.simplify(f) != 0:
                raise _Invalid("not identically zero")
            continue
        k = lead.get("order")
        if lead.get("identically_zero") is not False or type(k) is not int or not 1 <= k <= 8:
            raise _Invalid("escape order")
        coeffs = sympy.Poly(sympy.series(f, t, 0, k + 1).removeO(), t).all_coeffs()[::-1]
        coeffs += [0] * (k + 1 - len(coeffs))
        if any(sympy.simplify(c) != 0 for c in coeffs[1:k]) or not _same(coeffs[k], lead.get("coefficient")) or \
                not sympy.simplify(coeffs[k]) > 0:
            raise _Invalid("escape coefficient")


def _valid_order2(name, report) -> bool:
    try:
        _contract2(name, report)
    except (_Invalid, ValueError, ZeroDivisionError, TypeError, AttributeError, IndexError, KeyError):
        return False
    return True


def _set_claims(name, report, lam, Z, verdict=None):
    """A self-consistent forgery: weights, basis and every claim they entail recomputed (verdict as given)."""
    rep = copy.deepcopy(report)
    so = rep["second_order"]
    F, R, minors, signs, inertia = _claims(name, lam, Z)
    so.update(weights=[str(x) for x in lam], basis=[[str(x) for x in z] for z in Z],
              form=[[str(x) for x in F.row(a)] for a in range(F.shape[0])],
              reduced_form=[[str(x) for x in R.row(a)] for a in range(R.shape[0])],
              minors=[str(d) for d in minors], minor_signs=signs, inertia=inertia)
    if verdict is not None:
        rep["verdict"] = verdict
        if verdict != "not-form-closed":
            so["escape"] = None
    return rep


def _fixed_order2(name):
    """Coordinated order-2 mutants: verdicts flipped with the evidence made to match, weights or basis
    rescaled (valid), a basis vector off the kernel, a reduced form of the other sign, another report's block."""
    report = _report(name)
    so = report["second_order"]
    lam, Z = _exacts(so["weights"]), [_exacts(z) for z in so["basis"]]
    g = len(Z[0]) if Z else len(lam)
    out = [_set_claims(name, report, [2 * x for x in lam], Z), _set_claims(name, report, lam, [[3 * x for x in z]
                                                                                             for z in Z])]
    for verdict in ("form-closed", "undetermined", "not-form-closed"):
        out.append(_set_claims(name, report, lam, Z, verdict))
        off = [[x + (1 if j == 0 else 0) for j, x in enumerate(z)] for z in Z] or [[1] + [0] * (g - 1)]
        out.append(_set_claims(name, report, lam, off, verdict))
        other = [-x for x in lam]
        out.append(_set_claims(name, report, other, Z, verdict))
    for sgn in (-1, 1):  # the reduced form claimed definite (minors to match), whatever it is
        for verdict in ("form-closed", "undetermined"):
            lie = copy.deepcopy(report)
            lso = lie["second_order"]
            k = len(lso["reduced_form"])
            lso["reduced_form"] = [[str(sgn * int(a == b)) for b in range(k)] for a in range(k)]
            lso["minors"] = [str(sgn ** m) for m in range(1, k + 1)]
            lso["minor_signs"] = [sgn ** m for m in range(1, k + 1)]
            lso["inertia"] = {"positive": k * (sgn > 0), "zero": 0, "negative": k * (sgn < 0)}
            lso["escape"] = None
            lie["verdict"] = verdict
            out.append(lie)
    out.append(_set_claims(name, report, lam, [], "form-closed"))  # no basis: claims ker M_S = {0}
    out += [_set_claims(name, report, lam, Z + Z, v) for v in ("form-closed", "undetermined", "not-form-closed")]
    for key, value in (("inertia", {"positive": 1, "zero": 1, "negative": 1}),
                       ("inertia", {"positive": 0, "zero": 0, "negative": len(Z)}),
                       ("weights_unique", not so.get("weights_unique"))):
        wrong = copy.deepcopy(report)
        wrong["second_order"][key] = value
        out.append(wrong)
    for other in ORDER2:
        if other != name:
            swap = copy.deepcopy(report)
            swap["second_order"] = copy.deepcopy(_report(other)["second_order"])
            swap["verdict"] = _report(other)["verdict"]
            out.append(swap)
    return out


def _order2_counterexamples(name, examples):
    system = system_functions(read_system(_system_file(name)))
    return [m for m in examples if check_second_order_report(m, system).ok and not _valid_order2(name, m)]


# The verdicts of Table II of the paper (and of Fig. 3b's escape), known independently of the code; quartic's
# (order 2 undetermined: the reduced form is 0) is judged by the recomputation alone.
KNOWN = {"fig3d": "form-closed", "fig3b": "not-form-closed", "quartic": None}
ORDER2 = sorted(KNOWN)


@pytest.mark.parametrize("name", ORDER2)
def test_tampered_order2_reports(name):
    system = system_functions(read_system(_system_file(name)))
    base = _report(name)
    assert check_second_order_report(base, system).ok and _valid_order2(name, base)
    found = _order2_counterexamples(name, _fixed_order2(name))  # every run: the fixed forgeries too
    assert not found, f"accepted, but not a proof: {found[0]}"

    @_examples(6)
    @given(st.one_of(mutants(base), st.sampled_from(_fixed_order2(name))))
    def run(mutant):
        if check_second_order_report(mutant, system).ok:
            assert _valid_order2(name, mutant), mutant
            # "undetermined" claims only that order 2 does not decide: no contradiction of a known verdict
            assert mutant["verdict"] in (KNOWN[name], "undetermined") or KNOWN[name] is None, mutant

    run()


@pytest.mark.parametrize("name", ORDER2)
def test_fixed_coordinated_order2_mutants(name):
    examples = _fixed_order2(name)
    assert _order2_counterexamples(name, examples) == []
    assert any(_valid_order2(name, m) for m in examples)  # the rescaled weights and basis are proofs still
    assert any(not _valid_order2(name, m) for m in examples)


@pytest.mark.parametrize("broken", ["_zero", "_rank_at_least", "_inertia", "_unique"])
def test_the_property_catches_a_broken_order2_checker(monkeypatch, broken):
    """A part of the order-2 checker switched off (adversarial finding F7: every zero test answers "zero";
    no rank bound; inertia or weights_unique unchecked): the fixed examples must expose it."""
    import symclosure.verify.order2 as order2

    monkeypatch.setattr(order2, broken, (lambda e, what: True) if broken == "_zero" else (lambda *a, **k: None))
    found = {name: _order2_counterexamples(name, _fixed_order2(name)) for name in ORDER2}
    assert any(found.values()), f"the property did not notice an order-2 checker with {broken} switched off"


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
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main(argv)
    out, err = out.getvalue(), err.getvalue()
    assert code in (1, 2), (code, out, err)
    assert "Traceback" not in out + err
    if code == 2:  # bad input: ONE line, naming the file
        assert out == "" and err.count("\n") == 1 and err.endswith("\n"), err
        assert err.startswith("symclosure: error: ") and hostile.name in err, err
    else:  # a report that fails its check says so, naming what it checked
        assert "FAILS" in out and (hostile.name in out or genuine.name in out), out
