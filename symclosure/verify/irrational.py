"""Independent checker for certificates of irrational M (paths other than ``rational``).

It shares no code with the solver (:mod:`symclosure.core.algebraic`,
:mod:`symclosure.exact.interval`): it parses the exact strings itself (sympy, with
its own whitelist), encloses numbers with its own Arb evaluator, and proves:

* a **sign** by an Arb ball that excludes 0, at precision doubling up to a limit;
* a **zero** (algebraic numbers only) by a ball narrower than the separation
  bound ``1 / (N U^(D-1))`` of the number ``A / N`` (``A`` an algebraic
  integer with conjugates ``<= U``, degree ``<= D``): a nonzero algebraic
  integer has a nonzero integer norm, so ``|A| >= U^-(D-1)``. For a minor it
  uses Hadamard's inequality on every conjugate.
* a **solved** entry (``null`` in the JSON) by a ball solve of the stated
  linear system, which also proves the system nonsingular.

The claims are those of :mod:`symclosure.verify.rational` (eq. 36-38), with solved
entries as described in :class:`symclosure.core.certificate.Certificate`.

>>> M = [["0", "1", "0"], ["-sqrt(3)/2", "-1/2", "0"], ["sqrt(3)/2", "-1/2", "0"]]
>>> report = {"verdict": "undetermined", "path": "algebraic", "g": 3, "constraints": 3,
...           "certificate": {"motion": ["0", "0", "1"], "weights": ["1", "1", "1"], "basis_rows": None},
...           "equality_rows": [0, 1, 2], "free_cone": {"lineality": [["0", "0", "1"]], "rays": []}}
>>> check_irrational_report(M, report).ok
True
>>> report["certificate"]["weights"] = ["1", "1", "1/2"]
>>> check_irrational_report(M, report).problems[0]
'weights^T M is not zero (column 0)'
"""

from __future__ import annotations

import math
from fractions import Fraction

import flint
import sympy
from flint import arb, arb_mat, fmpq
from symclosure.verify.expressions import MAX_PI_DENOMINATOR, parse
from symclosure.verify.fields import check_fields
from symclosure.verify.inputs import echo
from symclosure.verify.result import CheckResult

__all__ = ["LIMIT_BITS", "MAX_BALL_WORK", "check_irrational_report"]

#: Highest precision (bits) the checker tries for a sign or a zero.
LIMIT_BITS = 1 << 16
#: Most Arb work of one sign or zero test, in node-bits: (nodes of the expression tree) x (precision), summed
#: over the doubling precisions tried. A large expression stops at a lower precision, and what it leaves
#: undecided is refused as not proved, not evaluated for minutes (a 18,000-node hidden zero: > 300 s).
MAX_BALL_WORK = 10**8
_NAMES = {
    "pi": sympy.pi, "E": sympy.E, "sqrt": sympy.sqrt, "cbrt": sympy.cbrt, "root": sympy.root,
    "sin": sympy.sin, "cos": sympy.cos, "tan": sympy.tan, "cot": sympy.cot, "asin": sympy.asin,
    "acos": sympy.acos, "atan": sympy.atan, "atan2": sympy.atan2, "exp": sympy.exp, "log": sympy.log,
    "Rational": sympy.Rational, "Integer": sympy.Integer,
}


class _Fail(Exception):
    pass


def _parse(x, what):
    """An exact real number, read by the verifier's bounded parser and proved defined (denominators nonzero)."""
    try:
        e = parse(x, {}, what, _NAMES)
    except ValueError as exc:
        raise _Fail(str(exc)) from None
    if e.free_symbols:
        raise _Fail(f"{what}: {echo(x)} is not a number")
    if e.is_real is not True:
        raise _Fail(f"{what}: {echo(x)} is not evidently real")
    for node in sympy.preorder_traversal(e):
        if node.is_Pow and node.exp.is_negative:
            if _Oracle([]).sign_nonzero(node.base) is None:
                raise _Fail(f"{what}: {echo(x)} divides by a number not proved nonzero")
    return e


# ---- Arb enclosures (own evaluator) ----------------------------------------------------

def _pi_q(arg):
    c = arg / sympy.pi
    return fmpq(int(c.p), int(c.q)) if isinstance(c, sympy.Rational) else None


# Deliberate twin of symclosure/exact/interval.py enclose: the verifier's own Arb evaluator (issue 10).
def _ball(e):
    if isinstance(e, sympy.Rational):
        return arb(fmpq(int(e.p), int(e.q)))
    if e is sympy.pi:
        return arb.pi()
    if e is sympy.E:
        return arb.const_e()
    if isinstance(e, sympy.Add):
        return sum((_ball(a) for a in e.args), arb(0))
    if isinstance(e, sympy.Mul):
        out = arb(1)
        for a in e.args:
            out = out * _ball(a)
        return out
    if isinstance(e, sympy.Pow):
        b, ex = _ball(e.args[0]), e.args[1]
        if isinstance(ex, sympy.Rational):
            if ex.q != 1:
                b = b.root(int(ex.q))
            p = int(ex.p)
            return b**p if p >= 0 else 1 / b ** (-p)
        return (_ball(ex) * b.log()).exp()
    f = e.func
    if f in (sympy.sin, sympy.cos, sympy.tan, sympy.cot):
        q = _pi_q(e.args[0])
        if q is not None:
            x = arb(q)
            return {sympy.sin: x.sin_pi, sympy.cos: x.cos_pi, sympy.tan: x.tan_pi, sympy.cot: x.cot_pi}[f]()
    table = {sympy.sin: arb.sin, sympy.cos: arb.cos, sympy.tan: arb.tan, sympy.cot: arb.cot,
             sympy.exp: arb.exp, sympy.log: arb.log, sympy.asin: arb.asin, sympy.acos: arb.acos,
             sympy.atan: arb.atan}
    if f in table:
        return table[f](_ball(e.args[0]))
    if f is sympy.atan2:
        return arb.atan2(_ball(e.args[0]), _ball(e.args[1]))
    raise _Fail(f"cannot enclose {e}")


def _at(prec, fn):
    old = flint.ctx.prec
    flint.ctx.prec = prec
    try:
        return fn()
    finally:
        flint.ctx.prec = old


# ---- separation bounds ---------------------------------------------------------------

class _NotAlgebraic(Exception):
    pass


def _generators(e, trig, roots, cyclotomic=True):
    if isinstance(e, sympy.Rational):
        return
    if isinstance(e, (sympy.Add, sympy.Mul)):
        for a in e.args:
            _generators(a, trig, roots, cyclotomic)
    elif isinstance(e, sympy.Pow) and isinstance(e.args[1], sympy.Rational):
        if cyclotomic and e.args[1].q == 2 and isinstance(e.args[0], sympy.Rational):
            trig.add(4 * abs(int(e.args[0].p) * int(e.args[0].q)))  # sqrt(m) in Q(zeta_4m)^+
        elif e.args[1].q != 1:
            roots.add((e.args[0], int(e.args[1].q)))
        _generators(e.args[0], trig, roots, cyclotomic)
    elif e.func in (sympy.sin, sympy.cos, sympy.tan, sympy.cot) and _pi_q(e.args[0]) is not None:
        q = e.args[0] / sympy.pi / 2
        trig.add(int(q.q))
    else:
        raise _NotAlgebraic(str(e))


def _degree(exprs):
    """A bound on the degree of the field the numbers generate: the smaller of two sound bounds,
    sqrt(m) inside the cyclotomic field of the angles (Q(zeta_4m)^+), or as a quadratic factor of its
    own (the degree of a compositum is at most the product): sqrt(3599) alone has degree 2, not 3480.
    When the first exceeds MAX_PI_DENOMINATOR (a sqrt of a large m), the second alone is the bound."""
    try:
        cyclotomic = _degree_with(exprs, True)
    except _NotAlgebraic:
        return _degree_with(exprs, False)
    return min(cyclotomic, _degree_with(exprs, False))


def _degree_with(exprs, cyclotomic):
    trig, roots = set(), set()
    for e in exprs:
        _generators(e, trig, roots, cyclotomic)
    big = math.lcm(4, *trig) if trig else 4
    if big > 4 * MAX_PI_DENOMINATOR:  # no factoring of a huge modulus: no exact zero tests
        raise _NotAlgebraic(f"the angles' common denominator exceeds MAX_PI_DENOMINATOR = {MAX_PI_DENOMINATOR}")
    d = int(sympy.totient(big)) // 2 if trig else 1
    by_base = {}
    for b, q in roots:  # real roots of one base: all in Q(b^(1/lcm))
        by_base[b] = math.lcm(by_base.get(b, 1), q)
    for q in by_base.values():
        d *= q
    return d


#: Most bits of a denominator bound N in _hb; beyond it (zero bits > 4 LIMIT_BITS) no zero is provable at
#: LIMIT_BITS bits anyway, so the bound is abandoned before its integers grow without limit (x**-10000 nested).
_HEIGHT_BITS = 4 * LIMIT_BITS


def _capped(n: int) -> int:
    if n.bit_length() > _HEIGHT_BITS:
        raise _NotAlgebraic(f"a height bound beyond {_HEIGHT_BITS} bits")
    return n


def _hb(e, D):
    """(U, N): e = A/N', A algebraic integer with conjugates <= U, 0 < N' <= N. U an arb upper bound."""
    if isinstance(e, sympy.Rational):
        return arb(abs(int(e.p))), int(e.q)
    if isinstance(e, sympy.Add):
        parts = [_hb(a, D) for a in e.args]
        N = _capped(math.prod(n for _u, n in parts))
        return arb(sum((u * (N // n) for u, n in parts), arb(0)).upper()), N
    if isinstance(e, sympy.Mul):
        U, N = arb(1), 1
        for a in e.args:
            u, n = _hb(a, D)
            U, N = arb((U * u).upper()), _capped(N * n)
        return U, N
    if isinstance(e, sympy.Pow):
        u, n = _hb(e.args[0], D)
        ex = e.args[1]
        q, p = int(ex.q), int(ex.p)
        if q != 1:
            u = arb((u * arb(n) ** (q - 1)).root(q).upper())
        if p < 0:
            uu = u if u > 1 else arb(1)
            big = (uu**D).upper()
            if not big < arb(2) ** _HEIGHT_BITS:
                raise _NotAlgebraic(f"a height bound beyond {_HEIGHT_BITS} bits")
            u, n, p = arb((n * uu ** (D - 1)).upper()), int(big.ceil().unique_fmpz()), -p
        if (n.bit_length() - 1) * p > _HEIGHT_BITS:
            raise _NotAlgebraic(f"a height bound beyond {_HEIGHT_BITS} bits")
        return arb((u**p).upper()), n**p
    if e.func in (sympy.sin, sympy.cos):
        return arb(2), 2
    if e.func in (sympy.tan, sympy.cot):
        return arb((2 * 2 * arb(2) ** (D - 1)).upper()), 2 * 2**D
    raise _NotAlgebraic(str(e))


def _row_height(row, D):
    """(h, L) of one row of algebraic numbers: L the product of its entries' denominator bounds (:func:`_hb`)
    and h the norm of the conjugate bounds of L * row, an algebraic-integer row. A determinant over rows R is
    then A / N with N <= prod_R L and every conjugate of A at most prod_R h (Hadamard, on each conjugate
    matrix; a sub-row's norm is at most the row's): the inputs of :func:`_zero_bits` for a minor."""
    hb = [_hb(x, D) for x in row]
    L = math.prod(n for _u, n in hb)
    return sum(((u * (L // n)) ** 2 for u, n in hb), arb(0)).sqrt(), L


def _zero_bits(U, N, D):
    u = U if U > 1 else arb(1)
    return int(((arb(N).log() + (D - 1) * u.log()) / arb(2).log()).upper().ceil().unique_fmpz()) + 1


def _nodes(exprs) -> int:
    """The nodes of the expression trees (what one Arb evaluation walks), counted up to MAX_BALL_WORK // 64."""
    n, cap = 0, MAX_BALL_WORK // 64
    for e in exprs:
        for _node in sympy.preorder_traversal(e):
            n += 1
            if n > cap:
                return n
    return n


class _Oracle:
    """Signs and zeros of numbers built from M and the certificate.

    The degree bound ``D`` of each zero test is that of the field generated by
    the number's own atoms (it contains the number), so a transcendental entry
    elsewhere in the certificate does not disable the exact zero tests of M.
    """

    def __init__(self, exprs):
        self.D = self._field_degree(exprs)

    @staticmethod
    def _field_degree(exprs):
        try:
            return _at(64, lambda: _degree(exprs))
        except _NotAlgebraic:
            return None

    @property
    def exact(self):
        return self.D is not None

    def _loop(self, ball_at, zero_bits, nodes=1):
        top = LIMIT_BITS if zero_bits is None else min(LIMIT_BITS, max(4096, 2 * zero_bits + 128))
        prec, work = 64, 0
        while prec <= top:
            work += nodes * prec
            if work > MAX_BALL_WORK and prec > 64:
                return None  # not determined within MAX_BALL_WORK
            x = _at(prec, ball_at)
            if x > 0:
                return 1
            if x < 0:
                return -1
            if zero_bits is not None and x.is_finite() and _at(prec, lambda: x.abs_upper() < arb(2) ** (-zero_bits)):
                return 0
            prec *= 2
        return None  # not determined

    def sign(self, e):
        if isinstance(e, sympy.Rational):
            return int(bool(e > 0)) - int(bool(e < 0))
        D = self._field_degree([e])
        bits = None
        if D is not None:
            try:
                bits = _at(64, lambda: _zero_bits(*_hb(e, D), D))
            except _NotAlgebraic:
                bits = None
        return self._loop(lambda: _ball(e), bits, _nodes([e]))

    def sign_nonzero(self, e):
        """+1 or -1 when an Arb ball of e excludes 0 (no zero test), else None."""
        if isinstance(e, sympy.Rational):
            return None if e == 0 else (1 if e > 0 else -1)
        prec, work, nodes = 64, 0, _nodes([e])
        while prec <= 4096:
            work += nodes * prec
            if work > MAX_BALL_WORK and prec > 64:
                return None
            x = _at(prec, lambda: _ball(e))
            if x > 0 or x < 0:
                return 1 if x > 0 else -1
            prec *= 2
        return None

    def minor_zero(self, A):
        """True if the square exact matrix A (sympy entries) is singular, False if not, None if unknown."""
        k = len(A)
        D = self._field_degree([x for row in A for x in row])

        def bound():
            H, N = arb(1), 1
            for row in A:
                h, L = _row_height(row, D)
                H, N = H * h, N * L
            return _zero_bits(arb(H.upper()), N, D)

        bits = _at(64, bound) if D is not None else None
        s = self._loop(lambda: arb_mat(k, k, [_ball(x) for row in A for x in row]).det(), bits,
                       _nodes([x for row in A for x in row]) + k**3)
        return None if s is None else s == 0


def _pivots(A, k):
    """Rows and columns of a k x k minor of the float matrix A that looks nonsingular.

    Gaussian elimination with complete pivoting on float copies: it only
    *chooses* the minor, whose nonsingularity is then proved exactly.
    """
    A = [list(row) for row in A]
    rows, cols = [], []
    for _ in range(min(k, len(A), len(A[0]) if A else 0)):
        best = max(((abs(A[i][j]), i, j) for i in range(len(A)) if i not in rows
                    for j in range(len(A[0])) if j not in cols), default=(0.0, -1, -1))
        if best[0] == 0.0:
            break
        _, p, q = best
        rows.append(p)
        cols.append(q)
        for i in range(len(A)):
            if i not in rows:
                f = A[i][q] / A[p][q]
                A[i] = [a - f * b for a, b in zip(A[i], A[p])]
    return sorted(rows), sorted(cols)


def _dot(a, b):
    return sympy.Add(*[x * y for x, y in zip(a, b) if x != 0 and y != 0])


def _vec(obj, length, what, nulls=False):
    if not isinstance(obj, list) or len(obj) != length:
        raise _Fail(f"{what} must be a list of {length} entries")
    out = []
    for k, x in enumerate(obj):
        if x is None and nulls:
            out.append(None)
        else:
            out.append(_parse(x, f"{what}[{k}]"))
    return out


def _indices(obj, n, what):
    if not isinstance(obj, list) or not all(isinstance(i, int) and not isinstance(i, bool) and 0 <= i < n for i in obj):
        raise _Fail(f"{what} must be a list of indices below {n}")
    if len(set(obj)) != len(obj):
        raise _Fail(f"{what} repeats an index")
    return list(obj)


def _solve(Mrows, rhs_terms, prec):
    """Balls x with Mrows^T x = rhs (square), or None; rhs given as exact expressions."""
    k = len(Mrows)

    def go():
        A = arb_mat(k, k, [_ball(Mrows[i][j]) for j in range(k) for i in range(k)])
        b = arb_mat(k, 1, [_ball(e) for e in rhs_terms])
        try:
            x = A.solve(b)
        except ZeroDivisionError:
            return None
        return [x[i, 0] for i in range(k)]

    return _at(prec, go)


def _strict(fn):
    """fn(prec) -> list of balls that must all be > 0; True if proved, False if refuted, None."""
    prec = 64
    while prec <= LIMIT_BITS // 4:
        vals = fn(prec)
        if vals is not None:
            if any(v < 0 or v == 0 for v in vals):
                return False
            if all(v > 0 for v in vals):
                return True
        prec *= 2
    return None


def _list(obj, key):
    """``obj[key]`` as a list (missing or null: empty)."""
    value = obj.get(key)
    if value is None:
        return []
    if not isinstance(value, list):
        raise _Fail(f"{key} must be a list, not {type(value).__name__}")
    return value


def _check(M, report):
    checked = []
    n, g = len(M), len(M[0])
    verdict = report.get("verdict")
    cert = report.get("certificate")
    if not isinstance(cert, dict):
        raise _Fail("the certificate is missing" if cert is None else "the certificate must be an object")
    eq = set(_indices(report.get("equality_rows"), n, "equality_rows"))
    motion = cert.get("motion")
    weights = cert.get("weights")
    motion = None if motion is None else _vec(motion, g, "motion", nulls=True)
    weights = None if weights is None else _vec(weights, n, "weights", nulls=True)
    cone = report.get("free_cone")
    lines, rays = [], []
    if cone is not None:
        if not isinstance(cone, dict):
            raise _Fail("free_cone must be an object")
        lines = [_vec(v, g, f"lineality[{k}]", nulls=True) for k, v in enumerate(_list(cone, "lineality"))]
        rays = [_vec(v, g, f"rays[{k}]") for k, v in enumerate(_list(cone, "rays"))]
    numbers = [x for row in M for x in row]
    for v in [motion, weights, *lines, *rays]:
        numbers += [x for x in (v or []) if x is not None]
    oracle = _Oracle(numbers)

    def sign(e, what):
        s = oracle.sign(e)
        if s is None:
            raise _Fail(f"the sign of {what} cannot be determined (Arb balls up to LIMIT_BITS = {LIMIT_BITS} bits "
                        f"and MAX_BALL_WORK = {MAX_BALL_WORK:,} node-bits)")
        return s

    def col(j, rows):
        return [M[i][j] for i in rows]

    def nonzero(v):
        """Some entry of v is PROVED nonzero (a sign of +-1); an undetermined sign proves nothing."""
        return any(x is not None and oracle.sign(x) in (1, -1) for x in v)

    if verdict == "not-form-closed":
        if motion is None or None in motion:
            raise _Fail("a not-form-closed certificate needs an explicit motion")
        for i in range(n):
            if sign(_dot(M[i], motion), f"(M motion)[{i}]") <= 0:
                raise _Fail(f"M motion is not > 0 in row {i}")
        if eq:
            raise _Fail("a not-form-closed grasp has no equality rows")
        checked.append("M motion > 0 in every row, proved by ball arithmetic (eq. 36)")
        return checked

    if weights is None:
        raise _Fail("weights are missing")
    basis = cert.get("basis_rows")
    solved_rows = [i for i, x in enumerate(weights) if x is None]

    if verdict == "form-closed":
        B = _indices(basis, n, "basis_rows")
        if len(B) != g:
            raise _Fail(f"basis_rows must list {g} distinct rows")
        if eq != set(range(n)):
            raise _Fail("every row is an equality row of a form-closed grasp")
        for i, x in enumerate(weights):
            if x is not None and sign(x, f"weights[{i}]") <= 0:
                raise _Fail(f"weights are not > 0 (row {i})")
        if solved_rows:
            if sorted(solved_rows) != sorted(B):
                raise _Fail("solved weights must be exactly the basis rows")
            N = [i for i in range(n) if i not in B]
            rhs = [-_dot([weights[i] for i in N], col(j, N)) for j in range(g)]
            ok = _strict(lambda p: _solve([M[i] for i in B], rhs, p))
            if not ok:
                raise _Fail("the solved basis weights are not proved > 0 (or M_B is not proved nonsingular)")
            checked.append("basis weights solved from lambda_B^T M_B = -lambda_N^T M_N: M_B nonsingular and "
                           "lambda_B > 0, proved by ball arithmetic; so lambda > 0, lambda^T M = 0 and rank M = g: "
                           "C = {0} (eq. 37)")
            return checked
        for j in range(g):
            if sign(_dot(weights, col(j, range(n))), f"(weights^T M)[{j}]") != 0:
                raise _Fail(f"weights^T M is not zero (column {j})")
        if oracle.minor_zero([M[i] for i in B]) is not False:
            raise _Fail("the basis_rows submatrix is not proved nonsingular")
        checked.append("weights > 0 and weights^T M = 0 (exact zero tests); basis rows nonsingular: C = {0} (eq. 37)")
        return checked

    if verdict != "undetermined":
        raise _Fail(f"unknown verdict {verdict!r}")
    # Zero claims below need exact zero tests: for non-algebraic numbers only an exact
    # symbolic cancellation (sympy's automatic evaluation to 0) can prove them.
    J = cert.get("pivot_columns")
    rank_proved = None
    if J is None and basis is not None:  # every field is checked or refused: here it would be neither
        raise _Fail("basis_rows of an undetermined certificate goes with pivot_columns (the rank proof); "
                    "without them it must be null")
    if J is not None:
        B = _indices(basis, n, "basis_rows")
        J = _indices(J, g, "pivot_columns")
        if len(B) != len(J) or not set(B) <= eq:
            raise _Fail("basis_rows must be equality rows, as many as pivot_columns")
        if oracle.minor_zero([[M[i][j] for j in J] for i in B]) is not False:
            raise _Fail("M[basis_rows, pivot_columns] is not proved nonsingular")
        F = [j for j in range(g) if j not in J]
        for i in sorted(eq - set(B)):
            for c in F:
                cols_ = sorted(J + [c])
                if oracle.minor_zero([[M[r][j] for j in cols_] for r in B + [i]]) is not True:
                    raise _Fail(f"row {i} is not proved to lie in the span of the basis rows")
        rank_proved = len(B)
        checked.append(f"rank of the equality rows = {len(B)} (nonzero minor; bordered minors exactly zero)")
    # weights
    if any(weights[i] is not None and weights[i] != 0 for i in range(n) if i not in eq):
        raise _Fail("weights must be zero off the equality rows")
    for i in eq:
        if weights[i] is not None and sign(weights[i], f"weights[{i}]") <= 0:
            raise _Fail("equality_rows are not the support of the weights")
    if solved_rows:
        if rank_proved is None or sorted(solved_rows) != sorted(B):
            raise _Fail("solved weights need basis_rows and pivot_columns and must be exactly the basis rows")
        rest = [i for i in eq if i not in B]
        rhs = [-_dot([weights[i] for i in rest], [M[i][j] for i in rest]) for j in J]
        if not _strict(lambda p: _solve([[M[i][j] for j in J] for i in B], rhs, p)):
            raise _Fail("the solved weights are not proved > 0")
    else:
        for j in range(g):
            if sign(_dot(weights, col(j, range(n))), f"(weights^T M)[{j}]") != 0:
                raise _Fail(f"weights^T M is not zero (column {j})")
    if not eq:
        raise _Fail("weights must not be all zero")
    checked.append("weights >= 0, support = equality rows, weights^T M = 0: no strict motion (Gordan)")

    def motion_ok(v, what, strict_off_eq):
        others = [i for i in range(n) if i not in eq]
        if None in v:
            if rank_proved is None or sorted(j for j, x in enumerate(v) if x is None) != sorted(J):
                raise _Fail(f"{what}: solved entries need pivot_columns and must be exactly those columns")
            wF = [(j, v[j]) for j in F]
            if not nonzero([x for _j, x in wF]):  # w_J is solved from w_F: w != 0 iff w_F != 0
                raise _Fail(f"{what}: the explicit (free) entries are not proved nonzero")
            rhs = [-_dot([x for _j, x in wF], [M[i][j] for j, _x in wF]) for i in B]

            def vals(p):
                sol = _solve([[M[i][j] for i in B] for j in J], rhs, p)
                if sol is None:
                    return None
                full = dict(zip(J, sol))

                def prods():
                    return [sum((_ball(M[i][j]) * (full[j] if j in full else _ball(v[j])) for j in range(g)), arb(0))
                            for i in (others if strict_off_eq else range(n))]

                return _at(p, prods) if strict_off_eq else []

            if strict_off_eq and others and not _strict(vals):
                raise _Fail(f"M {what} is not proved > 0 off the equality rows")
            return
        if not nonzero(v):
            raise _Fail(f"{what} is not proved nonzero (no entry has a proved sign)")
        for i in range(n):
            s = sign(_dot(M[i], v), f"(M {what})[{i}]")
            if s < 0 or (i in eq and s != 0) or (strict_off_eq and i not in eq and s <= 0):
                raise _Fail(f"M {what} has the wrong sign in row {i}")

    if motion is None:
        raise _Fail("motion is missing")
    motion_ok(motion, "motion", True)
    checked.append("motion != 0, zero on the equality rows and > 0 on the others: C != {0} (eq. 38)")
    if cone is not None:
        if eq != set(range(n)) and any(None in v for v in lines):
            raise _Fail("solved lineality vectors need every row to be an equality row")
        for k, v in enumerate(lines):
            if None in v:
                motion_ok(v, f"lineality[{k}]", False)
            else:
                for i in range(n):
                    if sign(_dot(M[i], v), f"(M lineality[{k}])[{i}]") != 0:
                        raise _Fail(f"lineality[{k}] is not in ker M")
        # rank M: proved above when every row is an equality row, else a nonzero minor of size g - k
        k = len(lines)
        if rank_proved is None or eq != set(range(n)):
            A = [[float(_at(64, lambda x=x: _ball(x)).mid()) for x in row] for row in M]
            rk = g - k
            if rk > 0:
                rows_, cols_ = _pivots(A, rk)  # floats only choose the minor; it must be rk x rk
                if len(rows_) != rk or len(cols_) != rk or \
                        oracle.minor_zero([[M[i][j] for j in cols_] for i in rows_]) is not False:
                    raise _Fail("rank M = g - (number of lineality vectors) is not proved")
        elif rank_proved != g - k:
            raise _Fail("the lineality vectors are not a basis of ker M")
        if k:
            known = [[x if x is not None else sympy.Integer(0) for x in v] for v in lines]
            A = [[float(_at(64, lambda x=x: _ball(x)).mid()) for x in v] for v in known]
            if None in sum(lines, []):
                sub = [[v[j] for j in F] for v in lines]
            else:
                cols_ = _pivots(A, k)[1]
                sub = [[v[j] for j in cols_] for v in lines]
            if len(sub[0]) != k or oracle.minor_zero(sub) is not False:
                raise _Fail("the lineality vectors are not independent")
        for k2, r in enumerate(rays):
            if not nonzero(r) or any(sign(_dot(M[i], r), f"(M rays[{k2}])[{i}]") < 0 for i in range(n)):
                raise _Fail(f"rays[{k2}] is not a nonzero vector of C")
        checked.append("free cone: lineality spans ker M; every ray lies in C")
    return checked


def _rational_value(e):
    """e (a real number) proved equal to a rational q, or None: q is read off an Arb ball of e (continued
    fractions, at precisions doubling to 1024 bits: it only proposes), and e - q = 0 is proved by the
    separation bound (:meth:`_Oracle.sign`)."""
    if isinstance(e, sympy.Rational):
        return Fraction(int(e.p), int(e.q))
    prec = 64
    while prec <= 1024:
        try:
            x = _at(prec, lambda: _ball(e))
        except _Fail:
            return None
        if x.is_finite():
            man, exp = x.mid().man_exp()
            mid = Fraction(int(man)) * (Fraction(2) ** int(exp))
            q = mid.limit_denominator(1 << (prec // 2 - 8))
            if _at(prec, lambda q=q: x.contains(fmpq(q.numerator, q.denominator))) and \
                    _Oracle([]).sign(e - sympy.Rational(q.numerator, q.denominator)) == 0:
                return q
        prec *= 2
    return None


def _scaling(M, scaling) -> list[str]:
    """The scaled-to-rational path's claim (the solver's ``scale_to_rational``): every row factor r_i and
    column factor c_j is > 0, and diag(r) M diag(c) is a rational matrix, on which the solver decided and
    whose certificate it mapped back (w = c w', lambda = r lambda'). Each r_i M_ij c_j is proved equal to a
    rational (:func:`_rational_value`), else the field is refused. (The certificate itself is checked on M.)
    """
    factors = {}
    for key in ("rows", "columns"):
        factors[key] = []
        for k, x in enumerate(scaling[key]):
            e = _parse(x, f"scaling.{key}[{k}]")
            if _Oracle([]).sign(e) != 1:
                raise _Fail(f"scaling.{key}[{k}] is not proved > 0")
            factors[key].append(e)
    r, c = factors["rows"], factors["columns"]
    for i, row in enumerate(M):
        for j, x in enumerate(row):
            if _rational_value(r[i] * x * c[j]) is None:
                raise _Fail(f"scaling: (diag(rows) M diag(columns))[{i}][{j}] = {echo(str(r[i] * x * c[j]), 60)} is "
                            "not proved rational (the scaled-to-rational path's claim)")
    return ["scaling: every factor > 0 and diag(rows) M diag(columns) rational, entry by entry (exact zero tests)"]


def check_irrational_report(matrix, report: dict) -> CheckResult:
    """Check a report of the scaled-to-rational, algebraic or interval path against M.

    Parameters
    ----------
    matrix : sequence of rows of str
        M with exact entries as strings (``"sqrt(3)/2"``, ``"cos(7/10)"``).
    report : dict
        The JSON form of the certification (``path`` not ``rational``).
    """
    try:
        if not isinstance(report, dict):
            raise _Fail(f"the report must be an object (a JSON dict), not {type(report).__name__}")
        if not isinstance(matrix, (list, tuple)) or not all(isinstance(row, (list, tuple)) for row in matrix):
            raise _Fail("M must be a list of rows (lists of exact numbers)")
        M = [[_parse(x, f"M[{i}][{j}]") for j, x in enumerate(row)] for i, row in enumerate(matrix)]
        n = len(M)
        g = len(M[0]) if n else 0
        if n == 0 or g == 0 or any(len(r) != g for r in M):
            raise _Fail("M must be a non-empty rectangular matrix")
        problem = check_fields(report, n, g)
        if problem:
            raise _Fail(problem)
        scaling = report.get("scaling")
        said = _scaling(M, scaling) if scaling is not None else []
        checked = _check(M, report) + said
        if report.get("precision") is not None:
            checked.append(f"precision = {report['precision']} bits: the solver's record of its balls, not evidence "
                           "(every claim above is proved at the checker's own precision)")
    except _Fail as exc:
        return CheckResult(False, (str(exc),), ())
    except (TypeError, AttributeError, KeyError, IndexError, ValueError, ZeroDivisionError, OverflowError) as exc:
        # Last resort: a malformed field the checks above did not name; never an exception.
        return CheckResult(False, (f"malformed report ({type(exc).__name__}: {exc})",), ())
    return CheckResult(True, (), tuple(checked))
