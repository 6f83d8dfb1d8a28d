r"""Exact verdict boundaries over one configuration coordinate, and boundary curves over two (issue 13, item 4).

The first-order verdict of :math:`M(x)\dot w \ge 0` (eq. 36-38) depends only on the
oriented matroid of the rows of :math:`M(x)`, and that is fixed by the signs of the
:math:`r \times r` minors :math:`\det M(x)[B, J]` (r the generic rank, J the pivot
columns of a generically nonsingular block, B every set of r rows): a global sign
change of all of them changes nothing. So on an open interval where none of these
minors, and no denominator of M, has a root, the verdict is constant.

:func:`matrix_boundaries` takes M rational in x (a row with denominators is scaled
by the square of their lcm, a positive factor off its roots), computes those minors
exactly over :math:`\mathbb Q[x]` (each from its values at enough rational points:
FLINT determinants, exact interpolation), factors them into irreducible polynomials
(FLINT) and isolates their real roots in [A, B] exactly (sympy: rational isolating
intervals; radicals or ``CRootOf`` to show them). Then every open interval between
consecutive roots is certified at a rational interior point, and every root r at r
itself, :math:`M(r)` having algebraic entries (:func:`symclosure.certify`, whose
verdicts the independent verifier has re-checked). Where that fails the answer at r
is "cannot decide" with the reason; where a denominator vanishes, "undefined". A
model's own checks (contact gaps that must be 0, side conditions that must be >= 0,
loop closures) are polynomials in x too: their roots join the candidates, so each
check has one sign on every open interval, and where the model refuses the
configuration the piece is "infeasible", with the first reason.

Adjacent pieces with one verdict are merged, giving lines such as
``form-closed for x_1 in (-sqrt(2), 1/3]``. docs/margins.rst describes the method.

>>> import sympy
>>> s = sympy.Symbol("s", real=True)
>>> M = sympy.Matrix([[1, 0, 0], [-1, 0, s**2 - 2], [0, 1, 0], [0, -1, -1]])  # four fixed contacts, d = 3
>>> print(matrix_boundaries(M, s, -2, 2))
form-closed for s in [-2, -sqrt(2))
undetermined for s = -sqrt(2)
not-form-closed for s in (-sqrt(2), sqrt(2))
undetermined for s = sqrt(2)
form-closed for s in (sqrt(2), 2]
"""

from __future__ import annotations

import functools
import itertools
from dataclasses import dataclass, field
from fractions import Fraction
from math import comb

import sympy
from sympy.polys.matrices import DomainMatrix

from symclosure.errors import InputError, LimitError, SymclosureError, UnsupportedEntryError
from symclosure.limits import MAX_BOUNDARY_DEGREE, MAX_MINORS

__all__ = [
    "Boundaries",
    "Piece",
    "boundary_curves",
    "matrix_boundaries",
    "model_boundaries",
    "model_boundary_curves",
    "model_matrix_in",
    "parse_range",
]


#: Labels of pieces that are not verdicts.
CANNOT_DECIDE = "cannot decide"
UNDEFINED = "undefined"
INFEASIBLE = "infeasible"


@dataclass(frozen=True)
class Piece:
    """A maximal interval (or a single point) of one answer.

    ``low``/``high`` are exact sympy numbers, ``low_closed``/``high_closed`` say
    whether they belong to it; ``verdict`` is a first-order verdict or one of
    ``"cannot decide"``, ``"undefined"``, ``"infeasible"``; ``where`` lists the
    points at which it was certified and ``why`` explains a non-verdict.
    """

    low: object
    high: object
    low_closed: bool
    high_closed: bool
    verdict: str
    where: tuple = ()
    why: str = ""

    @property
    def is_point(self) -> bool:
        return self.low_closed and self.high_closed and self.low == self.high

    def text(self, name: str) -> str:
        """``form-closed for x_1 in (-sqrt(2), 1/3]``, or ``undetermined for x_1 = 1/3``."""
        if self.is_point:
            out = f"{self.verdict} for {name} = {_show(self.low)}"
        else:
            out = (f"{self.verdict} for {name} in {'[' if self.low_closed else '('}{_show(self.low)}, "
                   f"{_show(self.high)}{']' if self.high_closed else ')'}")
        return out + (f": {self.why}" if self.why else "")

    def to_json(self) -> dict:
        return {"low": _show(self.low), "high": _show(self.high), "low_closed": self.low_closed,
                "high_closed": self.high_closed, "verdict": self.verdict,
                "certified_at": [_show(w) for w in self.where], "why": self.why}


@dataclass(frozen=True)
class Boundaries:
    """The verdict of every x in [low, high], on exact pieces (see the module docstring)."""

    name: str
    low: object
    high: object
    pieces: tuple[Piece, ...]
    polynomials: tuple = field(default=(), repr=False)  # the irreducible factors whose roots were candidates

    @property
    def changes(self) -> tuple:
        """The points where the answer changes: the ends of the pieces inside (low, high)."""
        return tuple(dict.fromkeys(x for p in self.pieces for x in (p.low, p.high) if x not in (self.low, self.high)))

    def lines(self) -> list[str]:
        return [p.text(self.name) for p in self.pieces]

    def __str__(self) -> str:
        return "\n".join(self.lines())

    def to_json(self) -> dict:
        return {"vary": self.name, "low": _show(self.low), "high": _show(self.high),
                "pieces": [p.to_json() for p in self.pieces],
                "polynomials": [sympy.sstr(p.as_expr()) for p in self.polynomials]}


def _show(v) -> str:
    if isinstance(v, sympy.CRootOf):  # sympy prints its polynomial afresh each time: slow at high degree
        return f"CRootOf({_show_poly(v.poly)}, {v.index})"
    return sympy.sstr(v)


@functools.lru_cache(maxsize=256)
def _show_poly(p: sympy.Poly) -> str:
    return sympy.sstr(p.as_expr())


# -- exact real roots ----------------------------------------------------------------------------


class _Root:
    """A real root of an irreducible polynomial p, with a rational isolating interval [a, b] (a = b if rational)."""

    def __init__(self, p: sympy.Poly, a, b, expr):
        self.p, self.a, self.b, self.expr = p, sympy.Rational(a), sympy.Rational(b), expr

    @property
    def rational(self) -> bool:
        return self.a == self.b

    def refine(self) -> None:
        if not self.rational:
            self.a, self.b = (sympy.Rational(v) for v in self.p.refine_root(self.a, self.b, eps=(self.b - self.a) / 4))

    def below(self, q) -> bool:
        """r < q for a rational q, exactly (an irrational r is never q: refine until q is outside [a, b])."""
        while not self.rational and self.a <= q <= self.b:
            self.refine()
        return self.b < q if not self.rational else self.a < q

    def above(self, q) -> bool:
        """r > q for a rational q, exactly."""
        while not self.rational and self.a <= q <= self.b:
            self.refine()
        return self.a > q


def _less(r: _Root, s: _Root) -> bool:
    """r < s for distinct roots, exactly (disjoint isolating intervals)."""
    while not (r.b < s.a or s.b < r.a or (r.rational and s.rational)):
        r.refine()
        s.refine()
    return r.a < s.a if r.rational and s.rational else r.b < s.a


def _simplest(lo: Fraction, hi: Fraction | None) -> Fraction:
    """The rational of smallest denominator (then smallest size) in the open interval (lo, hi); hi None is infinity."""
    import math

    k = math.floor(lo) + 1  # the least integer > lo
    if hi is None or k < hi:
        if lo < 0 and (hi is None or hi > 0):
            return Fraction(0)
        return Fraction(k) if lo >= 0 else Fraction(math.ceil(hi) - 1)
    n = k - 1  # lo and hi in [n, n + 1]: no integer strictly between
    a = lo - n
    inner = _simplest(1 / (hi - n), None if a == 0 else 1 / a)
    return n + 1 / inner


def _simplest_between(lo, hi) -> sympy.Rational:
    """The simplest rational strictly between sympy rationals lo < hi.

    >>> _simplest_between(sympy.Rational(1, 3), sympy.Rational(1, 2)), _simplest_between(sympy.Integer(-3), sympy.Integer(2))
    (2/5, 0)
    """
    q = _simplest(Fraction(int(lo.p), int(lo.q)), Fraction(int(hi.p), int(hi.q)))
    return sympy.Rational(q.numerator, q.denominator)


def _between(left, right):
    """A simple rational strictly between two breakpoints (each a _Root or a rational)."""
    while True:
        lo = left.b if isinstance(left, _Root) else left
        hi = right.a if isinstance(right, _Root) else right
        if lo < hi:
            return _simplest_between(lo, hi)
        for r in (left, right):
            if isinstance(r, _Root):
                r.refine()


def _roots_in(p: sympy.Poly, low, high) -> list[_Root]:
    out = []
    exprs = p.real_roots()
    if all(isinstance(e, sympy.CRootOf) for e in exprs):  # the isolating intervals sympy found already
        spans = [(e._get_interval().a, e._get_interval().b) for e in exprs]
    else:  # degree <= 2: radicals or rationals, cheap to isolate again
        spans = [ab for ab, _mult in p.intervals()]
    for (a, b), expr in zip(spans, exprs):
        r = _Root(p, a, b, expr)
        if r.rational:
            if low < r.a < high:
                out.append(r)
        elif r.above(low) and r.below(high):
            out.append(r)
    return out


# -- M(x) as polynomial rows, and the minors ------------------------------------------------------


def _polynomial_rows(M: sympy.Matrix, x: sympy.Symbol):
    """(rows of fmpq_poly, denominators as sympy Polys): row i of M times d_i**2 (d_i the lcm of its
    denominators, so a positive factor off the roots of d_i) is polynomial in x."""
    n, g = M.shape
    rows, dens = [], []
    for i in range(n):
        parts = []
        d = sympy.Poly(1, x, domain="QQ")
        for j in range(g):
            num, den = sympy.fraction(sympy.cancel(sympy.together(M[i, j])))
            try:
                pn, pd = sympy.Poly(num, x, domain="QQ"), sympy.Poly(den, x, domain="QQ")
            except (sympy.PolynomialError, sympy.CoercionFailed, sympy.GeneratorsNeeded) as exc:
                raise UnsupportedEntryError(
                    f"M[{i}, {j}] = {_clip(M[i, j])} is not a rational function of {x} with rational "
                    f"coefficients ({type(exc).__name__}); exact boundaries need M rational in {x} "
                    "(docs/margins.rst)") from None
            parts.append((pn, pd))
            d = d.lcm(pd)
        rows.append([_to_flint(pn * d.exquo(pd) * d) for pn, pd in parts])
        dens.append(d)
    return rows, dens


def _written_denominators(M: sympy.Matrix, gens) -> list[sympy.Poly]:
    """The denominators of M's entries as written, before any cancellation, as Polys in ``gens``.

    An entry such as (x**2 - x)/x cancels to x - 1, yet M with x = 0 substituted divides by
    zero: every base b of a negative power in an entry joins the candidates (the numerator
    of b over a common denominator; b's own denominators are negative powers themselves).
    """
    out = []
    for k, e in enumerate(M):
        for node in sympy.preorder_traversal(e):
            if not (node.is_Pow and node.exp.is_number and node.exp.is_negative):
                continue
            num = sympy.fraction(sympy.together(node.base))[0]
            if not num.free_symbols & set(gens):
                continue
            try:
                out.append(sympy.Poly(num, *gens, domain="QQ"))
            except (sympy.PolynomialError, sympy.CoercionFailed, sympy.GeneratorsNeeded) as exc:
                i, j = divmod(k, M.shape[1])
                raise UnsupportedEntryError(
                    f"M[{i}, {j}] = {_clip(e)} divides by {_clip(node.base)}, not a polynomial in "
                    f"{', '.join(map(str, gens))} with rational coefficients ({type(exc).__name__}); exact boundaries "
                    "need M rational (docs/margins.rst)") from None
    return out


def _clip(e, width: int = 60) -> str:
    text = sympy.sstr(e)
    return text if len(text) <= width else text[: width - 3] + "..."


def _to_flint(p: sympy.Poly):
    import flint

    return flint.fmpq_poly([flint.fmpq(int(c.p), int(c.q)) for c in reversed(p.all_coeffs())])


def _to_sympy(p, x) -> sympy.Poly:
    return sympy.Poly([sympy.Rational(int(c.p), int(c.q)) for c in reversed(p.coeffs())] or [0], x, domain="QQ")


def _values(rows, t):
    """The rows at x = t (a flint fmpq), as a list of lists of fmpq."""
    return [[f(t) for f in row] for row in rows]


def _interpolate(ts, ys):
    """The polynomial of degree < len(ts) through (ts[k], ys[k]) (Lagrange, exactly)."""
    import flint

    out = flint.fmpq_poly([])
    for k, (tk, yk) in enumerate(zip(ts, ys)):
        if yk == 0:
            continue
        term = flint.fmpq_poly([yk])
        for j, tj in enumerate(ts):
            if j != k:
                term *= flint.fmpq_poly([-tj, 1]) / (tk - tj)
        out += term
    return out


def _rank_at(values, g: int) -> int:
    import flint

    return flint.fmpq_mat(len(values), g, [v for row in values for v in row]).rank()


def _minors(rows, g: int):
    """(r, J, the nonzero r x r minors det M[B, J] as fmpq_poly) for the generic rank r and pivot columns J.

    Exact: a minor of rows B has degree at most D_B, the sum of their degrees, so its
    values at D_B + 1 points determine it. The generic rank r is the rank at some point,
    proved maximal by the rank at enough points to make every (r + 1)-minor vanish identically.
    """
    import flint

    from symclosure.exact import linalg

    n = len(rows)
    deg = [max((f.degree() for f in row), default=-1) for row in rows]
    top = sorted((max(d, 0) for d in deg), reverse=True)

    def point(k):
        return flint.fmpq(k, 1) if k % 2 == 0 else flint.fmpq(-(k + 1), 2)  # 0, -1, 2, -2, 4, ...

    cache = {}

    def at(k):
        if k not in cache:
            cache[k] = _values(rows, point(k))
        return cache[k]

    r, best = -1, 0
    while True:  # the generic rank: r(k) at points until D + 1 points show no larger rank
        bound = sum(top[: r + 1]) if r >= 0 else 0
        for k in range(bound + 1):
            rk = _rank_at(at(k), g)
            if rk > r:
                r, best = rk, k
                break
        else:
            break
        if r == min(n, g):
            break
    if r == 0:
        return 0, (), []
    count = comb(n, r)
    if count > MAX_MINORS:
        raise LimitError(f"{count:,} minors of size {r} would be needed, beyond the limit "
                         f"symclosure.limits.MAX_MINORS = {MAX_MINORS:,}")
    frac = [[Fraction(int(v.p), int(v.q)) for v in row] for row in at(best)]
    _B, J = linalg.pivot_basis(frac, g)
    out = []
    for B in itertools.combinations(range(n), r):
        D = sum(max(deg[i], 0) for i in B)
        ts, ys = [], []
        for k in range(D + 1):
            vals = at(k)
            ts.append(point(k))
            ys.append(flint.fmpq_mat(r, r, [vals[i][j] for i in B for j in J]).det())
        f = _interpolate(ts, ys)
        if not f.is_zero():
            out.append(f)
    return r, tuple(J), out


def _factors(polys, x) -> list[sympy.Poly]:
    """The distinct monic irreducible factors over Q of the nonconstant ``polys`` (fmpq_poly), as sympy Polys."""
    seen, done = {}, set()
    for f in polys:
        if f.degree() > MAX_BOUNDARY_DEGREE:
            raise LimitError(f"a minor of degree {f.degree()} in the varied coordinate, beyond the limit "
                             f"symclosure.limits.MAX_BOUNDARY_DEGREE = {MAX_BOUNDARY_DEGREE}")
        if f.degree() <= 0:
            continue
        monic = f / f.leading_coefficient()
        key = tuple(monic.coeffs())
        if key in done:
            continue
        done.add(key)
        for p, _e in monic.factor()[1]:
            p = p / p.leading_coefficient()
            seen.setdefault(tuple(p.coeffs()), p)
    out = [_to_sympy(p, x) for p in seen.values()]
    return sorted(out, key=lambda p: (p.degree(), str(p.as_expr())))


# -- the 1-D study ---------------------------------------------------------------------------------


def _rational_evaluate(M, x, written):
    """M at a rational v from each entry's cancelled numerator and denominator (FLINT), refusing v
    where a denominator as written vanishes (``written``: fmpq_poly): then it is M(v) exactly, and
    fast where sympy's substitution into a polynomial of degree 60 takes 60 ms an entry."""
    import flint

    parts = []
    for e in M:
        num, den = sympy.fraction(sympy.cancel(sympy.together(e)))
        parts.append((_to_flint(sympy.Poly(num, x, domain="QQ")), _to_flint(sympy.Poly(den, x, domain="QQ"))))
    symbolic = _default_evaluate(M, x)

    def evaluate(v):
        if not isinstance(v, sympy.Rational):
            return symbolic(v)
        q = flint.fmpq(int(v.p), int(v.q))
        if any(d(q) == 0 for d in written):
            raise ZeroDivisionError  # a denominator of M vanishes at v
        out = []
        for n, d in parts:
            c = n(q) / d(q)
            out.append(sympy.Rational(int(c.p), int(c.q)))
        return sympy.Matrix(M.shape[0], M.shape[1], out)

    return evaluate


def _default_evaluate(M, x):
    def evaluate(v):
        A = M.xreplace({x: v})
        if any(e.has(sympy.zoo, sympy.nan, sympy.oo, -sympy.oo) for e in A):
            raise ZeroDivisionError  # a denominator of M vanishes at v
        return A

    return evaluate


def _decide(evaluate, v, M=None, x=None) -> tuple[str, str]:
    """(verdict, why) of M at x = v: certified, or a non-verdict with the reason.

    At a rational v the matrix certified is also compared with the symbolic M(v) whose
    minors gave the candidates: a difference would be a bug, never a verdict.
    """
    from symclosure.core.certificate import Undecided
    from symclosure.core.dispatch import certify

    try:
        A = evaluate(v)
    except ZeroDivisionError:
        return UNDEFINED, "an entry of M divides by zero"
    except UnsupportedEntryError as exc:
        return CANNOT_DECIDE, str(exc)
    except InputError as exc:
        return INFEASIBLE, str(exc)
    if M is not None and isinstance(v, sympy.Rational):
        try:
            same = sympy.Matrix(A) == M.xreplace({x: v}).applyfunc(sympy.cancel)
        except ZeroDivisionError:
            same = False
        if not same:
            raise ArithmeticError(f"the symbolic M and the model's M differ at {x} = {v}: a bug, please report it")
    try:
        result = certify(A)
    except SymclosureError as exc:
        return CANNOT_DECIDE, f"M could not be certified there: {exc}"
    if isinstance(result, Undecided):
        return CANNOT_DECIDE, f"M could not be certified there: {result.reason}"
    return result.verdict.value, ""


def parse_range(text: str, where: str = "--vary") -> tuple[str, Fraction, Fraction, bool]:
    """``NAME=A..B`` with exact rational bounds A < B: (name, A, B, tan_half).

    For an angle the bounds are half-angle tangents, ``NAME=tan_half:A..tan_half:B``.

    >>> parse_range("x_1=-1/2..3")
    ('x_1', Fraction(-1, 2), Fraction(3, 1), False)
    >>> parse_range("theta=tan_half:0..tan_half:1")
    ('theta', Fraction(0, 1), Fraction(1, 1), True)
    >>> parse_range("x_1=1..1")
    Traceback (most recent call last):
      ...
    symclosure.errors.InputError: --vary x_1=1..1: the range is empty or reversed; expected NAME=A..B with A < B
    """
    from symclosure.exact.parse import parse_exact

    name, eq, span = text.partition("=")
    lo, dots, hi = span.partition("..")
    name, lo, hi = name.strip(), lo.strip(), hi.strip()
    if not eq or not dots or not name.isidentifier():
        raise InputError(f"{where} {text}: expected NAME=A..B, e.g. x_1=-1/2..1")
    half = [b.startswith("tan_half:") for b in (lo, hi)]
    if half[0] != half[1]:
        raise InputError(f"{where} {text}: give both bounds as tan_half:VALUE, or neither")
    if half[0]:
        lo, hi = lo[len("tan_half:"):], hi[len("tan_half:"):]
    a = parse_exact(lo, f"{where} {name}: lower bound")
    b = parse_exact(hi, f"{where} {name}: upper bound")
    if not a < b:
        raise InputError(f"{where} {text}: the range is empty or reversed; expected NAME=A..B with A < B")
    return name, a, b, half[0]


def matrix_boundaries(M, x, low, high, *, name: str | None = None, evaluate=None,
                      at_roots: bool = True, conditions=()) -> Boundaries:
    """The certified verdict of M(x) for every x in [low, high] (see the module docstring).

    Parameters
    ----------
    M : sympy.Matrix
        Entries rational functions of the symbol ``x`` with rational coefficients.
    low, high : exact rationals, low < high
    name : str
        How x is written in the output (default ``str(x)``).
    evaluate : callable, optional
        ``evaluate(v)`` gives the exact matrix at a rational x = v that is certified; by
        default M with x replaced by v. A model passes its own (contacts checked, loops
        closed); InputError from it marks the point infeasible. At every rational point
        its matrix must equal M(v).
    at_roots : bool
        At an irrational root r of p, M(r) is certified with r substituted; if that
        fails and ``at_roots`` (the default), M(r) is rebuilt in Q(r): each entry reduced
        modulo p (so an entry that vanishes at r is exactly 0), then r written by radicals
        (degree up to 4, when sympy's radical root is real and is proved to lie in r's
        isolating interval).
    conditions : sequence of sympy expressions in x, or of (expression, kind, label)
        What ``evaluate`` checks besides M (a model's contact gaps, kind "eq": = 0; side
        conditions, "ge": >= 0; loop closures, "eq"). Their numerators and denominators
        join the candidate polynomials, so that each has one sign on every open interval
        and the interval's interior point decides feasibility for all of it; at an
        irrational root each is decided exactly (p divides it, or refine r's interval
        until it has no root there).
    """
    from symclosure.exact.parse import parse_exact

    low, high = sympy.Rational(str(parse_exact(low, "low"))), sympy.Rational(str(parse_exact(high, "high")))
    if not low < high:
        raise InputError(f"the range [{low}, {high}] is empty or reversed; expected low < high")
    M = sympy.Matrix(M)
    other = sorted(map(str, M.free_symbols - {x}))
    if other:
        raise InputError(f"M depends on {', '.join(other)} besides {x}; give their values")
    name = name or str(x)
    given = M if evaluate is not None else None  # a given evaluate's matrices are compared with M(v)
    rows, dens = _polynomial_rows(M, x)
    dens = dens + _written_denominators(M, (x,))  # (x**2 - x)/x: x = 0 is undefined, though x - 1 is not
    evaluate = evaluate or _rational_evaluate(M, x, [_to_flint(d) for d in dens])
    _r, _J, minors = _minors(rows, M.shape[1])
    checks = [c if isinstance(c, tuple) else (c, "eq", sympy.sstr(c)) for c in conditions]
    feasibility = _condition_polys([c[0] for c in checks], x)
    factors = _factors(minors + [_to_flint(d) for d in dens] + feasibility, x)
    den_factors = {tuple(p.all_coeffs()) for p in _factors([_to_flint(d) for d in dens], x)}
    roots = []
    for p in factors:
        roots.extend(_roots_in(p, low, high))
    points = [low, *_sorted(roots), high]

    full = []  # alternately a point and the open interval after it: [low, high, low_closed, high_closed, verdict, where, why]
    for k, pt in enumerate(points):
        expr = pt.expr if isinstance(pt, _Root) else pt
        if isinstance(pt, _Root) and tuple(pt.p.all_coeffs()) in den_factors:
            full.append([expr, expr, True, True, UNDEFINED, (), "a denominator of M vanishes"])
        elif isinstance(pt, _Root) and not pt.rational:
            full.append([expr, expr, True, True, *_decide_at_root(M, x, pt, checks, at_roots)])
        else:
            v, why = _decide(evaluate, pt.a if isinstance(pt, _Root) else pt, given, x)
            full.append([expr, expr, True, True, v, (expr,), why])
        if k + 1 < len(points):
            q = _between(pt, points[k + 1])
            _not_a_candidate(q, factors, x)
            v, why = _decide(evaluate, q, given, x)
            if v in (INFEASIBLE, UNDEFINED, CANNOT_DECIDE):
                why = f"at its interior point {name} = {_show(q)}: {why}"
            nxt = points[k + 1].expr if isinstance(points[k + 1], _Root) else points[k + 1]
            full.append([expr, nxt, False, False, v, (q,), why])
    return Boundaries(name, low, high, tuple(_merge(full)), tuple(factors))


def _not_a_candidate(q, factors, x) -> None:
    """Guard: an interior point q, certified for its whole open interval, is a root of no candidate."""
    for p in factors:
        if p.eval(q) == 0:
            raise ArithmeticError(f"the interior point {x} = {q} is a root of the candidate {p.as_expr()}: "
                                  "a bug, please report it")


def _radical(r: _Root):
    """r by radicals, proved: a real radical root of p (degree <= 4) whose Arb enclosure lies in (a, b)."""
    from symclosure.exact import interval
    from symclosure.exact.sign import is_zero

    if r.rational or r.p.degree() > 4:
        return None
    if r.p.degree() <= 2:
        return r.expr  # sympy's real_roots gives quadratics by radicals
    x = r.p.gen
    for c in sympy.roots(r.p, x, cubics=True, quartics=True):
        if c.has(sympy.I):
            continue
        try:
            ball = interval.enclose(c, 256)
            inside = bool(ball > _arb_q(r.a)) and bool(ball < _arb_q(r.b))
            if inside and is_zero(r.p.as_expr().xreplace({x: c})):
                return c
        except (SymclosureError, ValueError, TypeError):
            continue
    return None


def _arb_q(q):
    """An exact Arb ball of a sympy rational."""
    import flint

    return flint.arb(flint.fmpq(int(q.p), int(q.q)))


def _reduced_at(M, x, r: _Root):
    """M at the irrational root r of p, each entry reduced modulo p first, r by radicals; None if not possible."""
    c = _radical(r)
    if c is None:
        return None
    out = []
    for e in M:
        num, den = sympy.fraction(sympy.cancel(sympy.together(e)))
        n_r = sympy.Poly(num, x, domain="QQ").rem(r.p)
        d_r = sympy.Poly(den, x, domain="QQ").rem(r.p)
        if d_r.is_zero:
            return None
        out.append(sympy.expand(n_r.as_expr().xreplace({x: c})) / sympy.expand(d_r.as_expr().xreplace({x: c}))
                   if not n_r.is_zero else sympy.Integer(0))
    return sympy.Matrix(M.shape[0], M.shape[1], out)


def _sign_at_root(f: sympy.Poly, r: _Root, steps: int = 1000) -> int | None:
    """The exact sign of the polynomial f at the irrational root r of the irreducible p.

    f(r) = 0 exactly when p divides f; otherwise r's isolating interval is refined until f
    has no root in it, and f's sign there is its sign at r. None if ``steps`` do not suffice.
    """
    if f.is_zero or f.rem(r.p).is_zero:
        return 0
    for _ in range(steps):
        if f.count_roots(r.a, r.b) == 0:
            return int(sympy.sign(f.eval((r.a + r.b) / 2)))
        r.refine()
    return None


def _decide_at_root(M, x, r: _Root, checks, at_roots: bool):
    """(verdict, where, why) at an irrational root r: the checks' signs exactly, then M(r) certified."""
    for e, kind, label in checks:
        num, den = sympy.fraction(sympy.cancel(sympy.together(e)))
        sn = _sign_at_root(sympy.Poly(num, x, domain="QQ"), r)
        sd = _sign_at_root(sympy.Poly(den, x, domain="QQ"), r)
        if sn is None or sd is None:
            return CANNOT_DECIDE, (), f"the sign of the check {label} was not proved there"
        if sd == 0:
            return UNDEFINED, (), f"the check {label} divides by zero there"
        sg = sn * sd
        if (kind == "eq" and sg != 0) or (kind == "ge" and sg < 0):
            return INFEASIBLE, (r.expr,), f"{label} fails there (sign {sg:+d})"
    if isinstance(r.expr, sympy.CRootOf):
        # The exact path encloses radicals, not CRootOf: certifying M(r) with r as CRootOf could only fail,
        # after printing its entries (seconds at degree 60). Only the radical rebuild below can succeed.
        v, why = CANNOT_DECIDE, (f"M could not be certified there: r is a root of {_show_poly(r.p)} "
                                 f"(degree {r.p.degree()}) and M(r) was not rebuilt by radicals (degree <= 4 only)")
    else:
        v, why = _decide(_default_evaluate(M, x), r.expr)
    if v == CANNOT_DECIDE and at_roots:
        reduced = _reduced_at(M, x, r)
        if reduced is not None:
            v2, _why2 = _decide(lambda _v: reduced, r.expr)
            if v2 != CANNOT_DECIDE:
                v, why = v2, ""
    return v, (r.expr,), why


def _condition_polys(conditions, x) -> list:
    """Numerators and denominators (fmpq_poly) of the conditions that are not identically 0."""
    out = []
    for k, e in enumerate(conditions):
        num, den = sympy.fraction(sympy.cancel(sympy.together(e)))
        try:
            pn, pd = sympy.Poly(num, x, domain="QQ"), sympy.Poly(den, x, domain="QQ")
        except (sympy.PolynomialError, sympy.CoercionFailed, sympy.GeneratorsNeeded) as exc:
            raise UnsupportedEntryError(
                f"a contact or loop check of the model, {_clip(e)}, is not rational in {x} ({type(exc).__name__}); "
                "exact boundaries need it rational, or the checks could change inside an interval") from None
        if not pn.is_zero:
            out += [_to_flint(pn), _to_flint(pd)]
    return out


def _sorted(roots: list[_Root]) -> list[_Root]:
    import functools

    return sorted(roots, key=functools.cmp_to_key(lambda r, s: -1 if _less(r, s) else 1))


def _merge(items) -> list[Piece]:
    out = []
    for lo, hi, lc, hc, v, where, why in items:
        if out and out[-1].verdict == v and ((not why and not out[-1].why) or v == INFEASIBLE):
            prev = out[-1]  # infeasible pieces merge too, keeping the first reason
            out[-1] = Piece(prev.low, hi, prev.low_closed, hc, v, prev.where + tuple(where), prev.why)
        else:
            out.append(Piece(lo, hi, lc, hc, v, tuple(where), why))
    return out


# -- models -----------------------------------------------------------------------------------------


class _HalfTangent:
    """An angle known by its half-tangent t (a symbol or a number): cos and sin rational in t, as the evaluator takes them."""

    def __init__(self, t):
        self.cs = ((1 - t**2) / (1 + t**2), 2 * t / (1 + t**2))


def model_matrix_in(model, name: str, at=None, *, tan_half: bool = False):
    """(M as a sympy Matrix in the coordinate ``name``, its symbol, the name to show, evaluate) for a model.

    The other coordinates take their values from the model's configuration, updated by
    ``at`` (``NAME=VALUE`` texts, as ``--at``). An angle is varied through its half-tangent
    :math:`t = \tan(x/2)` (``tan_half=True``; cos and sin are rational in t), shown as
    ``tan(NAME/2)``. Four-bar fingers (loops solved per configuration) and design
    parameters are refused.
    """
    from symclosure.model.modelfile import Model, load, parse_assignments

    if not isinstance(model, Model):
        model = load(str(model))
    gm = model.matrix
    names = [str(s) for s in gm.angles + gm.coordinates]
    params = getattr(model, "parameters", {}) or {}
    if name in params:
        raise UnsupportedEntryError(
            f"--vary {name}: a design parameter; exact boundaries over a parameter need the model derived with the "
            "parameter symbolic, which the model reader does not do yet; vary a configuration coordinate, or sweep it")
    if name not in names:
        raise InputError(f"--vary {name}: not a coordinate of the model; expected one of {', '.join(names)}")
    x = gm.symbol(name)
    angle = x in gm.angles
    if angle and not tan_half:
        raise InputError(f"--vary {name}: {name} is an angle; give its range as half-angle tangents, "
                         f"{name}=tan_half:A..tan_half:B (M is rational in tan({name}/2))")
    if tan_half and not angle:
        raise InputError(f"--vary {name}: tan_half: bounds are for angles; {name} is a length or position")
    if gm.solver is not None:
        raise UnsupportedEntryError(f"--vary {name}: the model has four-bar fingers whose loops are solved per "
                                    "configuration; exact boundaries do not follow them yet")
    config = model.configuration_with(parse_assignments(at or [], "--at"))
    cfg = dict(config)
    cfg[name] = "tan_half:0" if angle else 0
    vals = gm.values(cfg)
    t = sympy.Symbol(f"tan_half_{name}", real=True) if angle else x
    vals[x] = _HalfTangent(t) if angle else x
    M = gm.evaluator.exact(vals)
    conditions, labels = [], []
    if gm.check_evaluator is not None:  # geometric contacts: each gap = 0, each side condition >= 0
        E = gm.check_evaluator.exact(vals)
        conditions += [E[i, 0] for i in range(E.rows)]
        labels += list(gm.check_labels)
    if gm.closures:  # loop closures: = 0
        C = gm.closure_evaluator.exact(vals)
        conditions += [C[i, 0] for i in range(C.rows)]
        labels += [(cname, "closure", f"{cname} closes") for cname, _ in gm.closures]
    conditions = [(e, kind, f"contact {contact}: {text}" if kind != "closure" else text)
                  for e, (contact, kind, text) in zip(conditions, labels)]
    conditions = [(e, "eq" if kind == "closure" else kind, label) for e, kind, label in conditions
                  if t in e.free_symbols]

    def evaluate(v):
        """M at a rational value through the model (contacts checked, loops closed)."""
        cfg = dict(config)
        cfg[name] = f"tan_half:{v}" if angle else v
        return gm.at(cfg)

    evaluate.checked = bool(labels)  # whether the model checks contacts or loops at each configuration
    evaluate.conditions = conditions  # (expression in t, "eq" or "ge", label): checked exactly at irrational roots
    return M, t, (f"tan({name}/2)" if angle else name), evaluate


def model_boundaries(model, name: str, low, high, at=None, *, tan_half: bool = False) -> Boundaries:
    """:func:`matrix_boundaries` of a model's M over the configuration coordinate ``name`` in [low, high].

    Every interval is certified at a rational point through the model itself
    (contacts checked, loops closed); a point where the model refuses the
    configuration is reported ``infeasible`` with its reason. For an angle,
    ``tan_half=True`` and [low, high] bounds its half-angle tangent.
    """
    M, t, shown, evaluate = model_matrix_in(model, name, at, tan_half=tan_half)
    return matrix_boundaries(M, t, low, high, name=shown, evaluate=evaluate, conditions=evaluate.conditions)


def boundary_curves(M, x, y, conditions=()) -> tuple[sympy.Poly, ...]:
    """The irreducible polynomials in (x, y) whose zero sets bound the verdict regions of M(x, y).

    The same minors as in 1-D, over :math:`\\mathbb Q[x, y]`, and the denominators: off
    their zero sets the verdict is locally constant. Some curves may not separate
    different verdicts (a minor can vanish without the verdict changing); the map
    draws them all, the cells tell which separate.

    >>> import sympy
    >>> x, y = sympy.symbols("x y", real=True)
    >>> [str(p.as_expr()) for p in boundary_curves(sympy.Matrix([[1, 0, 0], [-1, 0, y], [0, 1, 0], [0, -1, -x]]), x, y)]
    ['x', 'y']
    """
    M = sympy.Matrix(M)
    other = sorted(map(str, M.free_symbols - {x, y}))
    if other:
        raise InputError(f"M depends on {', '.join(other)} besides {x} and {y}; give their values")
    n, g = M.shape
    rows, dens = [], []
    for i in range(n):
        fr = [sympy.fraction(sympy.cancel(sympy.together(M[i, j]))) for j in range(g)]
        try:
            polys = [(sympy.Poly(a, x, y, domain="QQ"), sympy.Poly(b, x, y, domain="QQ")) for a, b in fr]
        except (sympy.PolynomialError, sympy.CoercionFailed, sympy.GeneratorsNeeded):
            raise UnsupportedEntryError(f"row {i} of M is not rational in {x}, {y} with rational coefficients") from None
        d = sympy.Poly(1, x, y, domain="QQ")
        for _a, b in polys:
            d = d.lcm(b)
        rows.append([a * d.exquo(b) * d for a, b in polys])
        dens.append(d)
    ring = sympy.QQ[x, y]
    dM = DomainMatrix.from_Matrix(sympy.Matrix([[p.as_expr() for p in row] for row in rows])).convert_to(ring)
    _rref, pivots = dM.to_field().rref()
    r = len(pivots)
    if comb(n, r) > MAX_MINORS:
        raise LimitError(f"{comb(n, r):,} minors of size {r} would be needed, beyond the limit "
                         f"symclosure.limits.MAX_MINORS = {MAX_MINORS:,}")
    polys = list(dens) + _written_denominators(M, (x, y))
    for B in itertools.combinations(range(n), r) if r else ():
        f = sympy.Poly(ring.to_sympy(dM.extract(list(B), list(pivots)).det()), x, y, domain="QQ")
        if not f.is_zero:
            polys.append(f)
    for e in conditions:  # a model's contact and loop checks: where they change sign, feasibility may change
        num, den = sympy.fraction(sympy.cancel(sympy.together(e)))
        try:
            pn, pd = sympy.Poly(num, x, y, domain="QQ"), sympy.Poly(den, x, y, domain="QQ")
        except (sympy.PolynomialError, sympy.CoercionFailed, sympy.GeneratorsNeeded):
            raise UnsupportedEntryError(f"a contact or loop check, {_clip(e)}, is not rational in {x}, {y}") from None
        if not pn.is_zero:
            polys += [pn, pd]
    found = {}
    for p in polys:
        for q, _ in p.factor_list()[1]:
            if q.total_degree() > 0:
                q = q.monic() if q.LC() else q
                found.setdefault(tuple(q.terms()), q)
    return tuple(sorted(found.values(), key=lambda p: (p.total_degree(), str(p.as_expr()))))


def model_boundary_curves(model, x_name: str, y_name: str, at=None) -> tuple[sympy.Poly, ...]:
    """:func:`boundary_curves` of a model's M over two lengths or positions, its contact and loop checks included.

    >>> from pathlib import Path
    >>> model_boundary_curves(str(Path(__file__).parents[2] / "derivations" / "fig3c.toml"), "u_x", "x_1")  # M constant
    ()
    """
    from symclosure.model.modelfile import Model, load, parse_assignments

    if not isinstance(model, Model):
        model = load(str(model))
    gm = model.matrix
    names = [str(s) for s in gm.coordinates]
    for nm in (x_name, y_name):
        if nm not in names:
            raise InputError(f"{nm}: not a length or position coordinate of the model; expected one of {', '.join(names)}")
    if gm.solver is not None:
        raise UnsupportedEntryError("the model has four-bar fingers whose loops are solved per configuration; "
                                    "boundary curves do not follow them yet")
    cfg = model.configuration_with(parse_assignments(at or [], "--at"))
    cfg[x_name], cfg[y_name] = 0, 0
    vals = gm.values(cfg)
    x, y = gm.symbol(x_name), gm.symbol(y_name)
    vals[x], vals[y] = x, y
    conditions = []
    if gm.check_evaluator is not None:
        E = gm.check_evaluator.exact(vals)
        conditions += [E[i, 0] for i in range(E.rows)]
    if gm.closures:
        C = gm.closure_evaluator.exact(vals)
        conditions += [C[i, 0] for i in range(C.rows)]
    return boundary_curves(gm.evaluator.exact(vals), x, y, conditions)
