"""The independent checker of order-2 reports (:mod:`symclosure.order2.second_order`).

It shares no code with the solver (nor with :mod:`symclosure.exact.sign`).
From the report alone (the constraint functions are written into it as text)
it re-derives, with sympy, the gradients M and the Hessians at :math:`w_0`,
and re-proves every claim with its own exact sign test: a zero is proved,
for an algebraic number, by the separation bound of the verifier's oracle
(:mod:`symclosure.verify.irrational`: a finite Arb ball closer to 0 than any
nonzero number of its degree and height can be, :func:`_separated`), or by
exact cancellation (:func:`_cancels`: polynomial arithmetic over the
non-polynomial sub-expressions and their true relations, never
``sympy.simplify`` nor ``sympy.minimal_polynomial``); a sign by Arb balls or
mpmath interval arithmetic at increasing precision. Claims:

* every :math:`\\varphi_i(w_0) = 0`;
* the first-order part, by the core's independent checkers
  (:mod:`symclosure.verify.rational`, :mod:`symclosure.verify.irrational`);
* order 2: :math:`\\lambda \\ge 0`, :math:`\\lambda \\ne 0`, :math:`\\lambda^T M = 0`;
  the basis Z satisfies :math:`M_S Z = 0` on the support S of
  :math:`\\lambda` and has ``g - rank M_S`` independent columns (so it spans
  :math:`\\ker M_S`, which holds every first-order free motion: two rank lower
  bounds, each one minor proved nonzero by an Arb ball, :func:`_rank_at_least`); the reduced
  form :math:`Z^T (\\sum \\lambda_i \\nabla^2\\varphi_i) Z` and its leading
  principal minors are as reported, with the reported signs;
* ``form-closed``: the signs alternate, :math:`(-1)^k D_k > 0` (negative definite);
  or Z is empty (:math:`\\ker M_S = \\{0\\}`, so :math:`C = \\{0\\}`: first order
  already decides, and no other verdict is accepted). An order-2 report with
  ``first_order`` null is judged on its order-2 evidence alone: the verdict
  must be the one that evidence proves, whatever first order would say;
* ``undetermined``: the reduced form is not negative definite, no escape, and
  :math:`C \\ne \\{0\\}` by the verified first-order certificate (its nonzero
  motion, eq. 38): with ``first_order`` null it is refused;
* ``not-form-closed``: along the escape path
  :math:`w_0 + t v + \\tfrac{t^2}{2} a` (v nonzero), every constraint's Taylor
  coefficients below the reported order vanish and the reported one is
  positive, or the composed function cancels exactly to 0 (``identically_zero``;
  a function that is 0 but does not cancel exactly is refused).

Every malformed field makes the check fail with a problem naming it (never
an exception). On the command line: ``symclosure check REPORT.json --system
FILE.toml`` (:mod:`symclosure.cli.check`).

>>> report = {"verdict": "form-closed", "order": 2,
...   "system": {"variables": ["x", "y"], "at": ["0", "0"],
...              "constraints": [{"name": "a", "phi": "y - x**2"}, {"name": "b", "phi": "-y - x**2"}]},
...   "first_order": None,
...   "second_order": {"weights": ["1", "1"], "basis": [["1", "0"]], "reduced_form": [["-4"]],
...                    "minors": ["-4"], "minor_signs": [-1], "escape": None}}
>>> r = check_second_order_report(report, first_order=False)
>>> r.ok, r.problems
(True, ())
>>> report["second_order"]["weights"] = ["1", "2"]
>>> check_second_order_report(report, first_order=False).problems[0]
'weights^T M is not zero (column y: -1)'
"""

from __future__ import annotations

import math
from contextlib import contextmanager
from dataclasses import dataclass

import mpmath
import sympy
from flint import arb, arb_mat
from sympy.polys.polyerrors import PolynomialError

from symclosure.verify.expressions import MAX_ALGEBRAIC_DEGREE, MAX_DIGITS, parse
from symclosure.verify.fields import check_model
from symclosure.verify.inputs import MAX_ECHO, echo
from symclosure.verify.irrational import (LIMIT_BITS, MAX_BALL_WORK, _at, _ball, _hb, _nodes, _NotAlgebraic, _Oracle,
                                          _pivots, _row_height, _zero_bits)

__all__ = ["MAX_ELIMINATION_NODES", "MAX_EXACT_MINOR", "MAX_EXPANSION_TERMS", "MAX_INTERVAL_NODES", "MAX_ORDER2_CONSTRAINTS", "MAX_ORDER2_VARIABLES",
           "MAX_SERIES_NODES", "MAX_SERIES_WORK", "MAX_SUBSTITUTED_NODES", "MAX_TAYLOR_ORDER", "MAX_TEXT_CHARS", "SecondOrderCheck",
           "check_second_order_report", "system_functions"]


@dataclass(frozen=True)
class SecondOrderCheck:
    """Outcome: ``ok``, the ``problems`` found and the claims ``checked``."""

    ok: bool
    problems: tuple[str, ...]
    checked: tuple[str, ...]


class _Fail(Exception):
    pass


_FUNCS = {"sqrt": sympy.sqrt, "sin": sympy.sin, "cos": sympy.cos, "tan": sympy.tan, "exp": sympy.exp,
          "log": sympy.log, "atan": sympy.atan, "asin": sympy.asin, "acos": sympy.acos, "pi": sympy.pi,
          "E": sympy.E, "Rational": sympy.Rational, "Integer": sympy.Integer}

#: Highest Taylor order of an escape path's leading coefficient that the checker computes.
MAX_TAYLOR_ORDER = 32
#: Most coefficient operations of one escape path's Taylor series: (distinct non-constant sub-expressions
#: of phi) x (order + 1)^2. Beyond it the leading coefficient is refused, not computed for minutes.
MAX_SERIES_WORK = 400_000
#: Most expression nodes of all the Taylor coefficients computed for one escape constraint (irrational
#: values at w0 make the coefficients swell): beyond it the leading coefficient is refused.
MAX_SERIES_NODES = 200_000
#: Most variables (g) of an order-2 report: gradients, Hessians and ranks cost about n g^2 exact sign tests
#: (the largest system of derivations/ has 6; a 100-variable report ran for 260 s).
MAX_ORDER2_VARIABLES = 32
#: Most constraints (n) of an order-2 report (the largest system of derivations/ has 9).
MAX_ORDER2_CONSTRAINTS = 64
#: Most nodes of an expression whose sign mpmath's interval arithmetic is asked for (after Arb's balls,
#: bounded by ``irrational.MAX_BALL_WORK``, failed), and of one printed in a message.
MAX_INTERVAL_NODES = 2_000
#: Most characters of a free-text field (``reason``, ``notes``, ``system.name``).
MAX_TEXT_CHARS = 100_000
#: Most expression nodes of a constraint or definition of a system file with its ``[definitions]``
#: substituted (counted before substituting, each definition once): a chain ``d_k = d_{k-1}**2 + d_{k-1}``
#: doubles at each step, and 20 such lines of 1 kB made the substitution run for minutes. A report's
#: ``phi`` has at most ``expressions.MAX_EXPRESSION_CHARS`` = 20,000 characters.
MAX_SUBSTITUTED_NODES = 40_000
#: Most expression nodes that the exact elimination (``_rank``, the fallback of the rank bounds by minors)
#: expands, summed over its row operations: beyond it a rank is refused (a 6 x 6 basis of entries
#: a + b sqrt(p) took sympy 10 s to eliminate, a 10 x 10 one 66 s; this limit stops them within about 1 s).
MAX_ELIMINATION_NODES = 2_000
#: Largest leading principal minor of the reduced form that is expanded by sympy (``Matrix.det``) when
#: Arb balls and the separation bound do not prove its value (a non-algebraic zero, say); beyond it the
#: minor is refused (a 6 x 6 determinant of entries in Q(sqrt 2, sqrt 3, sqrt 5) took sympy 12 s).
MAX_EXACT_MINOR = 4

_REPORT_KEYS = {"verdict", "order", "reason", "system", "matrix", "first_order", "second_order", "notes",
                "heuristic", "model"}
_SYSTEM_KEYS = {"name", "variables", "constraints", "at"}
_SECOND_KEYS = {"weights", "weights_unique", "basis", "form", "reduced_form", "minors", "minor_signs", "inertia",
                "escape"}
_ESCAPE_KEYS = {"direction", "acceleration", "leading"}
_LEADING_KEYS = {"order", "coefficient", "identically_zero"}


#: Most terms that the checker lets ``sympy.expand`` make of one expression (estimated from its tree
#: before expanding: ``(a + b)**n`` makes n + 1). A larger expression is checked unexpanded: its zero
#: tests use the separation bound or intervals, and exact cancellation (:func:`_cancels`) is not tried.
MAX_EXPANSION_TERMS = 500


class _TooBig(Exception):
    pass


# Deliberate twin of symclosure/exact/sign.py _expansion_terms (the verifier shares no code with the solver).
def _terms(e) -> int:
    """An upper bound on the number of terms of ``sympy.expand(e)``; _TooBig beyond MAX_EXPANSION_TERMS."""
    if e.is_Add:
        n = sum(_terms(a) for a in e.args)
    elif e.is_Mul:
        n = 1
        for a in e.args:
            n *= _terms(a)
            if n > MAX_EXPANSION_TERMS:
                break
    elif e.is_Pow and e.exp.is_Integer:
        k, p = _terms(e.base), abs(int(e.exp))
        n = 1 if k == 1 else math.comb(p + k - 1, k - 1) if p <= MAX_EXPANSION_TERMS else MAX_EXPANSION_TERMS + 1
    else:
        for a in e.args:  # expand works inside functions and roots too
            _terms(a)
        n = 1
    if n > MAX_EXPANSION_TERMS:
        raise _TooBig
    return n


def _expand(e):
    """``sympy.expand(e)``, or e itself when its expansion would pass MAX_EXPANSION_TERMS (the same value)."""
    e = sympy.sympify(e)
    try:
        _terms(e)
    except _TooBig:
        return e
    return sympy.expand(e)


_expand_bounded = _expand


def _parse(text, names: dict, what: str) -> sympy.Expr:
    """An exact expression, read by the verifier's bounded parser (:mod:`symclosure.verify.expressions`)."""
    try:
        return parse(text, names, what, _FUNCS)
    except ValueError as exc:
        raise _Fail(str(exc)) from None


def _keys(obj: dict, allowed: set, what: str) -> None:
    unknown = sorted(map(str, set(obj) - allowed))
    if unknown:
        raise _Fail(f"{what} has the unknown key {echo(unknown[0])}; expected only {', '.join(sorted(allowed))}")


def _show(e) -> str:
    """An exact value as text, cut to MAX_ECHO characters (never a whole huge number, nor a huge expression:
    printing one of 18,000 nodes takes sympy 10 s)."""
    nodes = _nodes([e])
    if nodes > MAX_INTERVAL_NODES:
        return f"an exact expression of more than {MAX_INTERVAL_NODES:,} nodes"
    try:
        text = sympy.sstr(e)
    except ValueError:  # an integer beyond Python's int/str limit
        return "a number too large to print"
    return text if len(text) <= MAX_ECHO else f"{text[:MAX_ECHO]}... ({len(text)} characters)"


def _text(obj, what: str) -> None:
    if not isinstance(obj, str) or len(obj) > MAX_TEXT_CHARS:
        raise _Fail(f"{what} must be a string of at most MAX_TEXT_CHARS = {MAX_TEXT_CHARS:,} characters")


# -- an exact sign, independent of symclosure.exact.sign ---------------------------------
def _iv(e):
    """An mpmath interval that contains the real number e."""
    iv = mpmath.iv
    if e.is_Integer:
        return iv.mpf(int(e))
    if e.is_Rational:
        return iv.mpf(int(e.p)) / iv.mpf(int(e.q))
    if e is sympy.pi:
        return iv.pi
    if e is sympy.E:
        return iv.e
    if e.is_Add:
        out = iv.mpf(0)
        for a in e.args:
            out += _iv(a)
        return out
    if e.is_Mul:
        out = iv.mpf(1)
        for a in e.args:
            out *= _iv(a)
        return out
    if e.is_Pow:
        b, x = e.args
        bi = _iv(b)
        if x.is_Integer:
            n = int(x)
            return bi**n if n >= 0 else 1 / bi ** (-n)
        if x == sympy.Rational(1, 2):
            return iv.sqrt(bi)
        if x == sympy.Rational(-1, 2):
            return 1 / iv.sqrt(bi)
        return iv.exp(_iv(x) * iv.log(bi))
    fns = {sympy.sin: iv.sin, sympy.cos: iv.cos, sympy.tan: iv.tan, sympy.exp: iv.exp, sympy.log: iv.log}
    if type(e) in fns:
        return fns[type(e)](_iv(e.args[0]))
    raise _Fail(f"cannot enclose {e} in an interval")


def _cancels(e) -> bool:
    """Whether e is 0 by exact cancellation (False: not proved).

    Each sub-expression that is not a sum, a product or an integer power
    becomes a fresh symbol; the numerator of the resulting rational function
    is reduced modulo the true relations among those symbols (``r**q = A**p``
    for ``r = A**(p/q)``, ``p > 0``; ``s**2 + c**2 = 1`` for ``sin(u)``,
    ``cos(u)``). Their leading terms (lex, outer symbols first) are powers
    of distinct symbols, so they form a Groebner basis and remainder 0
    proves ideal membership: e = 0 wherever it is defined.

    >>> t = sympy.Symbol("t")
    >>> _cancels(sympy.cos(t)**2 + sympy.sin(t)**2 - 1), _cancels(sympy.sin(t) - t)
    (True, False)
    """
    e = sympy.sympify(e)
    if e == 0:
        return True
    try:
        _terms(e)
    except _TooBig:  # its expansion would pass MAX_EXPANSION_TERMS: not proved
        return False
    table: dict = {}
    order: list = []
    rels: list = []

    def walk(x):
        if x.is_Rational or x.is_Symbol:
            return x
        if x.is_Add:
            return sympy.Add(*map(walk, x.args))
        if x.is_Mul:
            return sympy.Mul(*map(walk, x.args))
        if x.is_Pow and x.exp.is_Integer:
            return walk(x.base) ** x.exp
        if x.is_Pow and x.exp.is_Rational and x.exp < 0:
            return 1 / walk(sympy.Pow(x.base, -x.exp))
        if x not in table:
            args = [walk(a) for a in x.args]
            y = sympy.Dummy("y")
            table[x] = y
            order.append(y)
            if x.is_Pow and x.exp.is_Rational:
                rels.append(y ** x.exp.q - args[0] ** x.exp.p)
            elif isinstance(x, (sympy.sin, sympy.cos)):
                other = (sympy.cos if isinstance(x, sympy.sin) else sympy.sin)(x.args[0])
                if other in table:
                    rels.append(y**2 + table[other] ** 2 - 1)
        return table[x]

    num = sympy.numer(sympy.together(walk(e)))
    try:
        _terms(num)  # together multiplies the denominators out: bound the numerator again
    except _TooBig:
        return False
    num = sympy.expand(num)
    if num == 0:
        return True
    if not rels:
        return False
    gens = order[::-1] + sorted(e.free_symbols, key=str)
    try:
        return sympy.expand(sympy.reduced(num, rels, *gens, order="lex")[1]) == 0
    except PolynomialError:  # pragma: no cover - a polynomial in gens by construction
        return False


def _strict(e, what: str) -> int:
    """+1 or -1, proved by an Arb ball or an interval that excludes 0; never 0 (refused when not proved).

    mpmath's intervals up to 960 digits for an expression of at most MAX_INTERVAL_NODES nodes; a larger
    one gets Arb's balls instead (:meth:`irrational._Oracle.sign_nonzero`, up to 4096 bits and
    MAX_BALL_WORK), which are many times faster (an 18,000-node hidden zero took mpmath minutes).
    """
    e = sympy.sympify(e)
    if e.is_Rational:
        if e == 0:
            raise _Fail(f"{what}: {echo(e)} is 0")
        return 1 if e > 0 else -1
    if _nodes([e]) > MAX_INTERVAL_NODES:
        try:
            s = _Oracle([]).sign_nonzero(e)
        except Exception:  # noqa: BLE001 - a function Arb cannot enclose: not proved
            s = None
        if s is not None:
            return s
        raise _Fail(f"{what}: {_show(e)} is not proved nonzero (Arb balls within MAX_BALL_WORK = "
                    f"{MAX_BALL_WORK:,} node-bits; no intervals beyond MAX_INTERVAL_NODES = {MAX_INTERVAL_NODES:,})")
    for dps in (30, 60, 120, 240, 480, 960):
        with _interval_dps(dps):
            try:
                x = _iv(e)
            except (ValueError, ZeroDivisionError, TypeError, OverflowError):
                continue
            if x.a > 0:
                return 1
            if x.b < 0:
                return -1
    raise _Fail(f"{what}: {_show(e)} is not proved nonzero")


# Deliberate twin of symclosure/exact/interval.py working_precision (the verifier shares no code with the solver).
@contextmanager
def _interval_dps(dps: int):
    """Interval arithmetic (``mpmath.iv``, whose precision is its own, not ``mpmath.mp``'s) at ``dps`` digits."""
    old = mpmath.iv.dps
    mpmath.iv.dps = dps
    try:
        yield
    finally:
        mpmath.iv.dps = old


def _defined(e, at: dict, what: str) -> None:
    """Prove e analytic (so finite and defined) at the point ``at`` (for a number: ``at = {}``).

    Every division is by a sub-expression proved nonzero there, every
    non-integer power and ``log`` has an argument proved > 0, every ``tan``
    a cosine proved nonzero, every ``asin``/``acos`` an argument proved
    inside (-1, 1). Signs are proved by intervals that exclude 0, never by a
    zero test, so ``(sin(1)**2 + cos(1)**2 - 1)/(sin(2)**2 + cos(2)**2 - 1)``
    (0/0) is refused. Near such a point the composed function is analytic, so
    its derivatives and Taylor coefficients are defined.
    """
    for node in sympy.preorder_traversal(e):
        if node.is_Pow:
            base, ex = node.args
            if not ex.is_Rational:
                if ex.free_symbols or not (base is sympy.E):
                    _fail_positive(base, at, what, "the base of a real power")
                continue
            if ex.is_Integer and ex >= 0:
                continue
            if ex.is_Integer:
                _strict(base.xreplace(at), f"{what}: a denominator")
            elif _strict(base.xreplace(at), f"{what}: the argument of a root") < 0:
                raise _Fail(f"{what}: the argument of a root is negative at w0")
        elif isinstance(node, sympy.log):
            _fail_positive(node.args[0], at, what, "the argument of log")
        elif isinstance(node, sympy.tan):
            _strict(sympy.cos(node.args[0]).xreplace(at), f"{what}: cos of the argument of tan")
        elif isinstance(node, (sympy.asin, sympy.acos)):
            x = node.args[0].xreplace(at)
            if _strict(1 - x, f"{what}: 1 - (argument of asin/acos)") < 0 or \
                    _strict(1 + x, f"{what}: 1 + (argument of asin/acos)") < 0:
                raise _Fail(f"{what}: the argument of asin/acos is outside (-1, 1) at w0")
        elif node.is_Function and not isinstance(node, (sympy.sin, sympy.cos, sympy.exp, sympy.atan)):
            raise _Fail(f"{what}: the function {node.func} is not supported by the checker")


def _fail_positive(x, at, what, which):
    if _strict(x.xreplace(at), f"{what}: {which}") < 0:
        raise _Fail(f"{what}: {which} is negative at w0")


def _separated(e) -> tuple[int | None, int | None]:
    """(sign, D): the sign of e (+1, -1 or 0) proved by the verifier's separation-bound oracle, or None.

    D is the degree bound of the field of e's atoms (:mod:`symclosure.verify.irrational`, None when e is
    not evidently algebraic). For D <= MAX_ALGEBRAIC_DEGREE the oracle writes e = A/N with A an
    algebraic integer whose conjugates are <= U, so a nonzero e has ``|e| >= 1/(N U^(D-1))`` (the norm of
    A is a nonzero integer): a finite Arb ball narrower than that around 0 proves e = 0 (a finite ball
    also proves every division and root in e defined); a ball excluding 0 proves the sign. Both are
    tried at precisions doubling up to ``irrational.LIMIT_BITS``.
    """
    D = _Oracle._field_degree([e])
    if D is None or D > MAX_ALGEBRAIC_DEGREE:
        return None, D
    return _Oracle([]).sign(e), D


def _sign(e, what: str) -> int:
    """The exact sign of a number already proved defined (:func:`_defined`).

    An algebraic number of degree <= MAX_ALGEBRAIC_DEGREE by the separation bound (:func:`_separated`);
    else a zero only by exact cancellation (:func:`_cancels`, for a number that is not evidently
    algebraic) and a sign by intervals that exclude 0; anything else is refused ("could not be proved").
    """
    e = sympy.sympify(e)
    if e.free_symbols:
        raise _Fail(f"{what}: {_show(e)} is not a number")
    if e.is_Rational:
        return 1 if e > 0 else (-1 if e < 0 else 0)
    s, degree = _separated(e)
    if s is not None:
        return s
    if degree is None and _cancels(e):  # transcendental: only an exact cancellation proves 0
        return 0
    try:
        return _strict(e, what)
    except _Fail:
        pass
    why = (f" (degree up to {degree}, beyond MAX_ALGEBRAIC_DEGREE = {MAX_ALGEBRAIC_DEGREE})"
           if degree is not None and degree > MAX_ALGEBRAIC_DEGREE
           else f" (algebraic of degree up to {degree}, within 2^-{LIMIT_BITS} of 0 but not proved 0)"
           if degree is not None else " (transcendental, not shown to be 0)")
    raise _Fail(f"{what}: the sign of {_show(e)} could not be proved{why}")


def _zero(e, what: str) -> bool:
    return _sign(e, what) == 0


def _rank(rows, what: str) -> int:
    """The exact rank, by division-free Gaussian elimination with pivots proved nonzero (:func:`_sign`).

    Row i becomes ``p * row_i - a_ic * row_r`` (p the pivot, proved nonzero: an invertible row operation), so
    the entries stay sums and products of the input, expanded. The expression nodes that the elimination
    expands, summed, are bounded by MAX_ELIMINATION_NODES; beyond it the rank is refused, not computed for
    minutes. The checker's rank bounds (:func:`_rank_at_least`, :func:`_rank_exactly`) need no elimination:
    it is only their fallback (a non-algebraic zero, say).
    """
    A = [list(r) for r in rows]
    if not A:
        return 0
    r, ncols, work = 0, len(A[0]), 0
    for c in range(ncols):
        piv = next((i for i in range(r, len(A)) if not _zero(A[i][c], what)), None)
        if piv is None:
            continue
        A[r], A[piv] = A[piv], A[r]
        p = A[r][c]  # proved nonzero
        for i in range(r + 1, len(A)):
            f = A[i][c]
            new = [p * a - f * b for a, b in zip(A[i], A[r])]
            work += _nodes(new)
            if work > MAX_ELIMINATION_NODES:
                raise _Fail(f"{what}: the exact elimination passes MAX_ELIMINATION_NODES = "
                            f"{MAX_ELIMINATION_NODES:,} expression nodes; the rank is not proved")
            A[i] = [_expand(x) for x in new]
        r += 1
    return r


# -- rank bounds by minors: Arb balls prove a minor nonzero, floats only choose it ------------------------------
def _mids(rows) -> list:
    """Float midpoints of the entries' Arb balls: they only *propose* which minor to prove (NaN: 0.0)."""
    out = []
    for row in rows:
        vals = []
        for x in row:
            try:
                v = float(_at(128, lambda x=x: _ball(x)).mid())
            except Exception:  # noqa: BLE001 - a function Arb cannot enclose: propose nothing from it
                v = 0.0
            vals.append(v if math.isfinite(v) else 0.0)
        out.append(vals)
    return out


def _berkowitz(B):
    """det of the square matrix of Arb balls B, division-free (Samuelson-Berkowitz, O(n^4) ball operations).

    Arb's own ``arb_mat.det`` returns a Hadamard-wide ball for a singular matrix at any precision; without
    divisions the ball of a zero determinant shrinks with the precision, so a zero can be proved.
    The coefficients of det(x I - B_r) are built from those of B_(r-1) by a Toeplitz product; det B is
    (-1)^n times the constant one.
    """
    n = len(B)
    C = [arb(1), -B[0][0]]
    for r in range(1, n):
        R, v, a = B[r][:r], [B[i][r] for i in range(r)], B[r][r]
        T = [arb(1), -a]
        for step in range(r):
            T.append(-sum((R[j] * v[j] for j in range(r)), arb(0)))
            if step < r - 1:
                v = [sum((B[i][j] * v[j] for j in range(r)), arb(0)) for i in range(r)]
        C = [sum((T[i - j] * C[j] for j in range(max(0, i - r - 1), min(i, r) + 1)), arb(0)) for i in range(r + 2)]
    return C[n] * (-1) ** n


def _zero_bits_of(A, c=0):
    """Bits b such that a nonzero det(A) - c has |det(A) - c| > 2^-b, or None (not algebraic of degree
    <= MAX_ALGEBRAIC_DEGREE, or a bound beyond the oracle's). Row i times L_i (the product of its
    denominator bounds, ``irrational._hb``) is a row of algebraic integers, so det(A) = A_d / N_d with
    N_d <= prod L_i and every conjugate of A_d at most H = prod_i ||L_i row_i|| (Hadamard, on each
    conjugate matrix); with c = A_c / N_c, det(A) - c = (A_d N_c - A_c N_d) / (N_d N_c), an algebraic
    integer over a denominator <= N_d N_c whose conjugates are <= H N_c + U_c N_d: a nonzero value is
    at least 1 / (N_d N_c (H N_c + U_c N_d)^(D-1)) in absolute value (its norm is a nonzero integer)."""
    c = sympy.sympify(c)
    D = _Oracle._field_degree([x for row in A for x in row] + [c])
    if D is None or D > MAX_ALGEBRAIC_DEGREE:
        return None

    def bound():
        H, N = arb(1), 1
        for row in A:
            h, L = _row_height(row, D)
            H, N = H * h, N * L
            if N.bit_length() > 4 * LIMIT_BITS:  # no zero is provable at LIMIT_BITS bits anyway
                raise _NotAlgebraic("a denominator bound beyond 4 LIMIT_BITS bits")
        uc, nc = _hb(c, D)
        return _zero_bits(arb((H * nc + uc * N).upper()), N * nc, D)
    try:
        return _at(64, bound)
    except _NotAlgebraic:
        return None


def _row_bounds(A):
    """(D, [(h_i, L_i)]) for the rows of A (all algebraic, D <= MAX_ALGEBRAIC_DEGREE), or None: L_i the
    product of the row's denominator bounds and h_i the norm of L_i row_i's conjugate bounds. For any
    square submatrix on rows R (and any columns), det = A_d / N_d with N_d <= prod_R L_i and every
    conjugate of A_d at most prod_R h_i (Hadamard; a sub-row's norm is at most the row's), the bound of
    :func:`_zero_bits_of` for c = 0 over the whole rows."""
    D = _Oracle._field_degree([x for row in A for x in row])
    if D is None or D > MAX_ALGEBRAIC_DEGREE:
        return None

    def bound():
        out = []
        for row in A:
            h, L = _row_height(row, D)
            if L.bit_length() > 4 * LIMIT_BITS:
                raise _NotAlgebraic("a denominator bound beyond 4 LIMIT_BITS bits")
            out.append((arb(h.upper()), L))
        return out
    try:
        return D, _at(64, bound)
    except _NotAlgebraic:
        return None


def _det_sign(A, c=0) -> int | None:
    """The sign of det(A) - c (A square, entries and c numbers proved defined), or None when not proved.

    +1 or -1 when an Arb ball of det(A) - c excludes 0 (:meth:`irrational._Oracle._loop`, within
    MAX_BALL_WORK). 0 when the entries and c are algebraic and a finite ball (:func:`_berkowitz`) is
    narrower than the separation bound (:func:`_zero_bits_of`).
    """
    c = sympy.sympify(c)
    k = len(A)
    flat = [x for row in A for x in row]
    bits = _zero_bits_of(A, c)

    def ball():
        balls = [_ball(x) for x in flat]
        det = arb_mat(k, k, balls).det() if k else arb(1)
        if bits is not None and k and not (det > 0 or det < 0):
            det = _berkowitz([balls[i * k:(i + 1) * k] for i in range(k)])
        return det - _ball(c)
    try:
        return _Oracle([])._loop(ball, bits, _nodes(flat + [c]) + k**4)
    except Exception:  # noqa: BLE001 - a function Arb cannot enclose: not proved
        return None


def _rank_at_least(rows, r: int, what: str) -> None:
    """Prove rank(rows) >= r: one r x r minor proved nonzero (:func:`_det_sign`), else _Fail.

    A nonzero r-minor means r independent rows, so rank >= r: this is sound whatever the floats that
    chose it (:func:`irrational._pivots`, complete pivoting on midpoints) say. When the proposed minor is not
    proved nonzero, the exact elimination (:func:`_rank`, bounded by MAX_ELIMINATION_NODES) decides;
    when neither proves it, the claim is refused ("cannot prove ... >= r"), never accepted.
    """
    A = [list(row) for row in rows]
    if r <= 0:
        return
    ncols = len(A[0]) if A else 0
    if r > min(len(A), ncols):
        raise _Fail(f"cannot prove {what} >= {r}: the matrix is {len(A)} x {ncols}")
    I, J = _pivots(_mids(A), r)
    if len(I) == r and _det_sign([[A[i][j] for j in J] for i in I]) in (1, -1):
        return
    try:
        exact = _rank(A, what)
    except _Fail as exc:
        raise _Fail(f"cannot prove {what} >= {r}: no {r} x {r} minor proved nonzero by Arb balls "
                    f"(MAX_BALL_WORK = {MAX_BALL_WORK:,} node-bits), and {exc}") from None
    if exact < r:
        raise _Fail(f"cannot prove {what} >= {r}: it is {exact}")


def _float_rank(F) -> int:
    """A float estimate of the rank (complete pivoting, relative tolerance 1e-9): it only proposes r."""
    A = [list(row) for row in F]
    top = max((abs(x) for row in A for x in row), default=0.0)
    used_r, used_c, r = set(), set(), 0
    while True:
        best = max(((abs(A[i][j]), i, j) for i in range(len(A)) if i not in used_r
                    for j in range(len(A[0])) if j not in used_c), default=(0.0, -1, -1))
        if best[0] <= 1e-9 * top or best[0] == 0.0:
            return r
        _, p, q = best
        used_r.add(p)
        used_c.add(q)
        r += 1
        for i in range(len(A)):
            if i not in used_r:
                f = A[i][q] / A[p][q]
                A[i] = [a - f * b for a, b in zip(A[i], A[p])]


def _rank_exactly(rows, what: str) -> int:
    """The exact rank r: an r x r minor proved nonzero and every (r+1)-minor bordering it proved zero.

    Bordering theorem: if a minor A_11 of size r is nonzero and every minor of size r + 1 containing it is
    zero, every other row is a combination of its rows, so rank = r. The bordered minor of row b and
    column c is +-det(A_11) S_bc, S = A_22 - A_21 A_11^-1 A_12 the Schur complement (one ball solve for
    all of them); it is proved zero when its ball is narrower than its separation bound
    (:func:`_zero_bits_of`). Floats only propose r and the minor. When a proposed minor or a zero is not
    proved, the bounded exact elimination (:func:`_rank`) decides, or the rank is refused.
    """
    A = [list(row) for row in rows]
    if not A or not A[0]:
        return 0
    m, n = len(A), len(A[0])
    F = _mids(A)
    r = _float_rank(F)
    I, J = _pivots(F, r) if r else ([], [])
    if len(I) == r and (r == 0 or _det_sign([[A[i][j] for j in J] for i in I]) in (1, -1)):
        Ib, Jc = [b for b in range(m) if b not in I], [c for c in range(n) if c not in J]
        pairs = [(b, c) for b in Ib for c in Jc]
        rows_ = _row_bounds(A)  # one bound per row, for all the bordered minors of its rows
        if rows_ is not None:
            D, hl = rows_
            H, N = arb(1), 1
            for i in I:
                H, N = H * hl[i][0], N * hl[i][1]

            def bits_of(b):
                try:
                    return _at(64, lambda: _zero_bits(arb((H * hl[b][0]).upper()), N * hl[b][1], D))
                except _NotAlgebraic:
                    return None
            by_row = {b: bits_of(b) for b in Ib}
            bits = {(b, c): by_row[b] for b, c in pairs}
            if None not in bits.values() and _schur_zero(A, I, J, Ib, Jc, bits):
                return r
    return _rank(A, what)


def _schur_zero(A, I, J, Ib, Jc, bits) -> bool:
    """Every bordered minor det(A_11) S_bc proved zero by balls within its bits (precision doubling, at
    most MAX_BALL_WORK node-bits in all); False when one is not proved (or is proved nonzero)."""
    if not Ib or not Jc:
        return True
    r = len(I)
    nodes = _nodes([x for row in A for x in row]) + (r + len(Ib)) * (r + len(Jc)) * max(r, 1)
    top = min(LIMIT_BITS, max(4096, 2 * max(bits.values()) + 128))
    prec, work, todo = 64, 0, set(bits)
    while prec <= top and todo:
        work += nodes * prec
        if work > MAX_BALL_WORK and prec > 64:
            return False

        def step():
            ball = [[_ball(x) for x in row] for row in A]
            if r:
                A11 = arb_mat(r, r, [ball[i][j] for i in I for j in J])
                X = A11.solve(arb_mat(r, len(Jc), [ball[i][c] for i in I for c in Jc]))
                d = A11.det()
            out = {}
            for b, c in todo:
                x = ball[b][c]
                if r:
                    x = (x - sum((ball[b][J[t]] * X[t, Jc.index(c)] for t in range(r)), arb(0))) * d
                out[b, c] = x
            return out
        try:
            vals = _at(prec, step)
        except Exception:  # noqa: BLE001 - a singular ball solve or a function Arb cannot enclose
            return False
        for key, x in vals.items():
            if x > 0 or x < 0:
                return False  # a nonzero bordered minor: the float rank was too low
            if x.is_finite() and _at(prec, lambda x=x: x.abs_upper() < arb(2) ** (-bits[key])):
                todo.discard(key)
        prec *= 2
    return not todo


def _minor(R, m: int, c) -> int:
    """The sign of D_m - c, D_m the leading principal m-minor of R: by Arb balls and the separation bound
    (:func:`_det_sign`), else (a non-algebraic zero, say) by sympy's exact determinant for m <= MAX_EXACT_MINOR
    and the exact sign (:func:`_sign`); else refused."""
    A = [row[:m] for row in R[:m]]
    s = _det_sign(A, c)
    if s is not None:
        return s
    if m > MAX_EXACT_MINOR:
        raise _Fail(f"minor {m}: the sign of (minor - {_show(c)}) is not proved by Arb balls (MAX_BALL_WORK = "
                    f"{MAX_BALL_WORK:,} node-bits), and an exact determinant of size {m} is beyond MAX_EXACT_MINOR "
                    f"= {MAX_EXACT_MINOR}")
    return _sign(_expand(sympy.Matrix(A).det(method="berkowitz") - c), f"minor {m}")


def _list(obj, what, length=None):
    if not isinstance(obj, list):
        raise _Fail(f"{what} is missing or not a list")
    if length is not None and len(obj) != length:
        raise _Fail(f"{what} has {len(obj)} entries; expected {length}")
    return obj


def _number(x, what: str) -> sympy.Expr:
    """A number of the report, parsed and proved finite and defined."""
    e = _parse(x, {}, what)
    if e.free_symbols:
        raise _Fail(f"{what}: {echo(x)} is not a number")
    _defined(e, {}, what)
    return e


def _equal(a, b, what: str) -> bool:
    """a = b, both proved defined near w0: exactly (a zero difference, or exact cancellation of functions)."""
    d = _expand(a - b)
    if d == 0:
        return True
    if d.free_symbols:
        return _cancels(d)
    try:
        return _sign(d, what) == 0
    except _Fail:
        return False


def _small_at(e, at: dict, what: str) -> None:
    """Refuse e when evaluating it at w0 could make an exact number of more than MAX_DIGITS digits.

    A bound on the bits of every number made, from the tree (each node once): a rational its numerator's and
    denominator's, a variable its value's; a sum the largest term's + log2(terms); a product the sum; a power
    |p| times its base's (p/q the exponent). ((x + 1)**2 + 1)**2 ... squared 26 times is about 40 million bits
    at x = 0 (a 0.3 kB report ran for minutes); it is refused before anything evaluates it.
    """
    cap = MAX_DIGITS * math.log2(10)
    memo: dict = {}

    def bits(x) -> float:
        if x in memo:
            return memo[x]
        if x.is_Rational:
            out = float(int(x.p).bit_length() + int(x.q).bit_length())
        elif x.is_Symbol:
            out = bits(at[x]) if x in at else 1.0
        elif not x.args:  # pi, E
            out = 2.0
        elif x.is_Add:
            out = max(bits(a) for a in x.args) + math.log2(len(x.args))
        elif x.is_Mul:
            out = sum(bits(a) for a in x.args)
        elif x.is_Pow and x.exp.is_Rational:
            out = abs(int(x.exp.p)) * bits(x.base) + 1
        else:  # exp, log, trigonometric functions and their inverses, a power by an expression: their arguments
            out = sum(bits(a) for a in x.args) + 1
        if out > cap:
            raise _Fail(f"{what}: evaluated at w0 it could make a number of more than the verifier's limit "
                        f"MAX_DIGITS = {MAX_DIGITS:,} digits (about {min(out, 1e18):.3g} bits)")
        memo[x] = out
        return out

    bits(e)


def _index(obj, n: int, what: str) -> int:
    if type(obj) is not int or not 0 <= obj < n:
        raise _Fail(f"{what} must be a row index below {n}")
    return obj


def _check(report: dict, first_order: bool, checked: list, given=None):
    if not isinstance(report, dict):
        raise _Fail("the report is not a JSON object")
    _keys(report, _REPORT_KEYS, "the report")
    if "model" in report:  # certify MODEL --json: which model the functions come from (verify.fields.check_model)
        problem = check_model(report["model"])
        if problem:
            raise _Fail(problem)
    sysj = report.get("system")
    if not isinstance(sysj, dict):
        raise _Fail("the report's 'system' (the constraint functions) is missing or not an object")
    _keys(sysj, _SYSTEM_KEYS, "system")
    for key in ("reason",):
        if key in report:
            _text(report[key], key)
    if "name" in sysj:
        _text(sysj["name"], "system.name")
    if "notes" in report:
        for k, x in enumerate(_list(report["notes"], "notes")):
            _text(x, f"notes[{k}]")
    names = _list(sysj.get("variables"), "system.variables")
    if not names:
        raise _Fail("system.variables is empty")
    for j, v in enumerate(names):
        if not isinstance(v, str) or not v.isidentifier() or v in _FUNCS or v.startswith("_"):
            raise _Fail(f"system.variables[{j}] = {echo(v)} is not a variable name")
    if len(set(names)) != len(names):
        raise _Fail("system.variables has a repeated name")
    syms = {v: sympy.Symbol(v, real=True) for v in names}
    X = [syms[v] for v in names]
    g = len(X)
    if g > MAX_ORDER2_VARIABLES:
        raise _Fail(f"system.variables has {g} variables, beyond the verifier's limit MAX_ORDER2_VARIABLES = "
                    f"{MAX_ORDER2_VARIABLES}")
    cons = _list(sysj.get("constraints"), "system.constraints")
    if not cons:
        raise _Fail("system.constraints is empty")
    if len(cons) > MAX_ORDER2_CONSTRAINTS:
        raise _Fail(f"system.constraints has {len(cons)} constraints, beyond the verifier's limit "
                    f"MAX_ORDER2_CONSTRAINTS = {MAX_ORDER2_CONSTRAINTS}")
    for i, c in enumerate(cons):
        if not isinstance(c, dict):
            raise _Fail(f"system.constraints[{i}] is not an object with 'name' and 'phi'")
        _keys(c, {"name", "phi"}, f"system.constraints[{i}]")
        if "name" in c and not (isinstance(c["name"], str) and c["name"]):
            raise _Fail(f"system.constraints[{i}].name must be a non-empty string")
    rows = [c.get("name", f"phi_{i + 1}") for i, c in enumerate(cons)]
    if len(set(rows)) != len(rows):
        raise _Fail("system.constraints: constraint names must be unique")
    for i, c in enumerate(cons):
        if not isinstance(c.get("phi"), str):
            raise _Fail(f"system.constraints[{i}].phi must be an expression as a string, not {echo(c.get('phi'))}")
    phis = [_parse(c.get("phi"), syms, f"system.constraints[{i}].phi") for i, c in enumerate(cons)]
    w0 = [_number(x, f"system.at[{j}]") for j, x in enumerate(_list(sysj.get("at"), "system.at", g))]
    at = dict(zip(X, w0))
    n = len(phis)
    for name, phi in zip(rows, phis):
        _small_at(phi, at, f"phi {name}")
        _defined(phi, at, f"phi {name}")
    checked.append("every constraint function is analytic at w0 (denominators, roots and logs proved nonzero "
                   "or positive there)")
    if "model" in report:
        checked.append("model block well formed (name, sha256, exact configuration); that the functions are the "
                       "model's is not checked here (symclosure check REPORT --model FILE re-derives them)")
    if given is not None:
        _same_system(given, names, rows, phis, w0, syms)
        checked.append("the report is about the given constraint system")
    for name, phi in zip(rows, phis):
        if not _zero(phi.xreplace(at), f"phi {name} at w0"):
            raise _Fail(f"constraint {name} is not active at w0 (phi(w0) = {_show((phi.xreplace(at)))})")
    checked.append(f"every constraint is active at w0 ({n} constraints, g = {g})")
    # symbolic derivatives, except where they would swell (d/dx of a product of k factors has k terms: a
    # 0.6 kB report ran for minutes): there the gradient and Hessian at w0 are the Taylor coefficients (jets)
    jets = {i: _jets(phi, X, w0, rows[i]) for i, phi in enumerate(phis) if _swells(phi)}
    grads = [None if i in jets else [sympy.diff(phi, x) for x in X] for i, phi in enumerate(phis)]
    M = [jets[i][0] if i in jets else [_expand(d.xreplace(at)) for d in grads[i]] for i in range(n)]

    def hessian(i):  # only for the rows of the support S, when the form is needed
        if i in jets:
            return jets[i][1]
        return sympy.Matrix(g, g, lambda a, b: sympy.diff(grads[i][a], X[b]).xreplace(at)
                            if X[b] in grads[i][a].free_symbols else sympy.Integer(0))
    if "matrix" in report:
        rep = _list(report["matrix"], "matrix", n)
        for i in range(n):
            row = _list(rep[i], f"matrix[{i}]", g)
            for j in range(g):
                if not _equal(M[i][j], _number(row[j], f"matrix[{i}][{j}]"), f"matrix[{i}][{j}]"):
                    raise _Fail(f"matrix[{i}][{j}] is not proved equal to d phi_{i} / d {names[j]} at w0 = "
                                f"{_show((M[i][j]))}")
        checked.append("matrix = the gradients of the functions at w0")
    if "heuristic" in report:
        if not isinstance(report["heuristic"], dict):
            raise _Fail("heuristic must be an object")
        checked.append("heuristic: the paper's §V neighbour study, which is not a proof: not evidence, not checked")

    fo = report.get("first_order")
    if fo is not None and not isinstance(fo, dict):
        raise _Fail("first_order is not an object (the first-order certificate)")
    if first_order and fo is not None:
        _first(M, fo, checked)

    order = report.get("order")
    verdict = report.get("verdict")
    if verdict not in ("form-closed", "not-form-closed", "undetermined"):
        raise _Fail(f"unknown verdict {echo(verdict)}; expected form-closed, not-form-closed or undetermined")
    if type(order) is not int or order not in (1, 2):
        raise _Fail(f"order is {echo(order)}; expected 1 or 2")
    if order == 1:
        if fo is None or fo.get("verdict") != verdict:
            got = None if fo is None else fo.get("verdict")
            raise _Fail(f"order 1 but the first-order verdict is {echo(got)}, not {echo(verdict)}")
        if report.get("second_order") is not None:
            raise _Fail("an order-1 report carries no 'second_order' certificate")
        return
    if fo is not None and fo.get("verdict") != "undetermined":
        raise _Fail(f"order 2 is reached only when first order is undetermined, not {echo(fo.get('verdict'))}")
    so = report.get("second_order")
    if not isinstance(so, dict):
        raise _Fail("order 2 without a 'second_order' certificate")
    _keys(so, _SECOND_KEYS, "second_order")
    lam = [_number(x, f"weights[{i}]") for i, x in enumerate(_list(so.get("weights"), "weights", n))]
    signs = [_sign(x, f"weights[{i}]") for i, x in enumerate(lam)]
    if any(s < 0 for s in signs) or not any(s > 0 for s in signs):
        raise _Fail("weights must be >= 0 and not all zero")
    for j in range(g):
        s = _expand(sum(lam[i] * M[i][j] for i in range(n)))
        if not _zero(s, f"(weights^T M)[{names[j]}]"):
            raise _Fail(f"weights^T M is not zero (column {names[j]}: {_show((s))})")
    checked.append("weights >= 0, nonzero, weights^T M = 0: no strict first-order motion (Gordan)")
    S = [i for i in range(n) if signs[i] > 0]
    if "weights_unique" in so:
        _unique(so["weights_unique"], fo, M, n, S, checked)
    Z = [[_number(x, f"basis[{k}][{j}]") for j, x in enumerate(_list(z, f"basis[{k}]", g))]
         for k, z in enumerate(_list(so.get("basis"), "basis"))]
    for k, z in enumerate(Z):
        for i in S:
            if not _zero(_expand(sum(M[i][j] * z[j] for j in range(g))), f"M z[{k}]"):
                raise _Fail(f"basis vector {k} is not in the kernel of the weighted rows (row {rows[i]})")
    # Z spans ker M_S, from two rank LOWER bounds, each proved by one nonzero minor (_rank_at_least):
    # rank Z >= k (= len Z) makes the k vectors independent, and M_S Z = 0 (proved above) puts them in
    # ker M_S, so dim ker M_S >= k; rank M_S >= g - k gives dim ker M_S = g - rank M_S <= k. Hence
    # dim ker M_S = k and Z is a basis of it. No upper bound on a rank (no exact zero of a minor) is needed.
    k = len(Z)
    if k > g:
        raise _Fail(f"basis has {k} vectors in dimension g = {g}: they cannot be independent")
    try:
        _rank_at_least(Z, k, "rank Z")
    except _Fail as exc:
        raise _Fail(f"basis: its {k} vectors are not proved independent ({exc})") from None
    try:
        _rank_at_least([M[i] for i in S], g - k, "rank M_S")
    except _Fail as exc:
        raise _Fail(f"basis has {k} vectors, but ker M_S is not proved to have dimension <= {k} ({exc})") from None
    checked.append(f"basis Z spans ker M_S (dimension {k}: rank Z = {k} and rank M_S >= {g - k}, each by a nonzero "
                   "minor), which holds every first-order free motion")
    Q = sympy.zeros(g, g)
    for i in S:
        Q += lam[i] * hessian(i)
    if "form" in so:
        rep = _list(so["form"], "form", g)
        for a in range(g):
            row = _list(rep[a], f"form[{a}]", g)
            for b in range(g):
                if not _equal(Q[a, b], _number(row[b], f"form[{a}][{b}]"), f"form[{a}][{b}]"):
                    raise _Fail(f"form[{a}][{b}] is not (sum weights Hess phi)[{a}][{b}] = "
                                f"{_show(_expand(Q[a, b]))}")
    Zm = sympy.Matrix(Z).T if Z else sympy.zeros(g, 0)
    R = Zm.T * Q * Zm  # unexpanded: each entry is proved equal to the reported one by a zero test
    rep = _list(so.get("reduced_form"), "reduced_form", k)
    Rr = []  # the reported reduced form, each entry proved equal to R's: its minors are R's
    for a in range(k):
        row = _list(rep[a], f"reduced_form[{a}]", k)
        Rr.append([_number(x, f"reduced_form[{a}][{b}]") for b, x in enumerate(row)])
        for b in range(k):
            if not _zero(R[a, b] - Rr[a][b], f"reduced_form[{a}][{b}]"):
                raise _Fail(f"reduced_form[{a}][{b}] is not Z^T (sum weights Hess phi) Z = {_show((R[a, b]))}")
    claimed = _list(so.get("minor_signs"), "minor_signs", k)
    got = [_minor(Rr, m, 0) for m in range(1, k + 1)]
    if any(type(c) is not int for c in claimed) or list(claimed) != got:
        raise _Fail(f"leading principal minors have signs {got}, not {echo(list(claimed))}")
    for m, x in enumerate(_list(so.get("minors"), "minors", k)):
        d = _minor(Rr, m + 1, _number(x, f"minors[{m}]"))
        if d != 0:
            raise _Fail(f"minor {m + 1} is not {echo(x)}: it is {'larger' if d > 0 else 'smaller'} (proved)")
    checked.append(f"reduced form and its leading principal minors recomputed (signs {got})")
    if "inertia" in so:
        _inertia(so["inertia"], Rr, got, checked)
    escape = so.get("escape")
    if k == 0:  # ker M_S = {0}: M v >= 0 gives (M v)_S >= 0 with weights_S^T (M v)_S = 0, so (M v)_S = 0, v = 0
        if verdict != "form-closed":
            raise _Fail(f"the verdict is {verdict!r}, but the basis is empty: ker M_S = {{0}} proves C = {{0}} "
                        "(eq. 36-38), i.e. form-closed (at first order already)")
        if escape is not None:
            raise _Fail("a form-closed report carries no escape path")
        checked.append("form-closed: ker M_S = {0}, so C = {v : M v >= 0} = {0} (eq. 36-38); first order alone "
                       "decides, the order-2 evidence proves it")
        return
    definite = all(s == (-1) ** (m + 1) for m, s in enumerate(got))
    if verdict == "form-closed":
        if not definite:
            raise _Fail("form-closed needs a negative definite reduced form: (-1)^k D_k > 0 for every k")
        if escape is not None:
            raise _Fail("a form-closed report carries no escape path")
        checked.append("form-closed at order 2: the reduced form is negative definite (Sylvester)")
        return
    if verdict == "not-form-closed":
        _escape(escape, phis, X, w0, rows, checked)
    if definite:
        raise _Fail(f"the verdict is {verdict!r}, but the checked minors prove form-closure at order 2 "
                    "(a negative definite reduced form)")
    if verdict == "not-form-closed":
        return
    if escape is not None:
        raise _Fail("an undetermined report carries no escape path (an escape would prove not-form-closed)")
    if fo is None:  # ker M_S != {0} does not prove C != {0}: rows outside S can still cut C to {0} (eq. 37)
        raise _Fail("an undetermined report needs its first-order certificate (first_order is null): only a "
                    "verified nonzero motion v with M v >= 0 proves C != {0} (eq. 38)")
    if not first_order:
        _first(M, fo, checked)
    checked.append("undetermined at order 2: C != {0} by the first-order motion (eq. 38), and the reduced form is "
                   "not negative definite (a claim of no proof)")


#: Above this estimate of a derivative's nodes (nodes of phi x the most non-constant factors of one product),
#: the gradient and Hessian at w0 come from truncated Taylor series (:func:`_jets`), not sympy.diff.
_SYMBOLIC_DIFF_NODES = 2_000


def _swells(phi) -> bool:
    """Whether sympy.diff of phi, then of its gradient, would make a large tree (the product rule's k terms)."""
    nodes, k = 0, 1
    for e in sympy.preorder_traversal(phi):
        nodes += 1
        if e.is_Mul:
            k = max(k, sum(1 for a in e.args if a.free_symbols))
    return nodes * k * k > _SYMBOLIC_DIFF_NODES


def _jets(phi, X, w0, name):
    """Gradient and Hessian of phi at w0: c_1 = grad . s and c_2 = s^T H s / 2, the Taylor coefficients of
    phi(w0 + t s) in t with s symbolic (:func:`_series`: truncated series, no derivative is taken)."""
    g = len(X)
    s = [sympy.Dummy(f"s{j}") for j in range(g)]
    c = _series(phi, {x: [v, d] for x, v, d in zip(X, w0, s)}, 2, f"the gradient and Hessian of {name}")
    grad = [sympy.Integer(0)] * g
    for monomial, coeff in sympy.Poly(c[1], *s).terms():
        if coeff != 0:  # the zero polynomial has one term, (0, ..., 0) with coefficient 0
            grad[monomial.index(1)] = _expand(coeff)
    H = sympy.zeros(g, g)
    for monomial, coeff in sympy.Poly(c[2], *s).terms():
        if coeff == 0:
            continue
        a, b = [j for j, e in enumerate(monomial) for _ in range(e)]  # c_2 is a quadratic form in s
        if a == b:
            H[a, a] = 2 * coeff
        else:
            H[a, b] = H[b, a] = coeff
    return grad, H


def _unique(claim, fo, M, n, S, checked):
    """weights_unique: the left kernel of M_E (E the first-order equality rows) has dimension 1, or not.

    Its dimension is |E| - rank M_E. ``true``: rank M_E >= |E| - 1 by one nonzero minor
    (:func:`_rank_at_least`), and the checked weights (lambda^T M = 0, support S inside E) are a nonzero
    vector of that left kernel, so rank M_E <= |E| - 1: the dimension is exactly 1. ``false``: the exact
    rank (:func:`_rank_exactly`: a nonzero minor and zero bordered minors, or the bounded elimination)
    must leave a dimension other than 1.
    """
    if not isinstance(claim, bool):
        raise _Fail(f"weights_unique must be true or false, not {echo(claim)}")
    E = fo.get("equality_rows") if isinstance(fo, dict) else None
    if not isinstance(E, list) or not E:
        raise _Fail("weights_unique needs the first-order equality_rows")
    E = sorted({_index(i, n, "first_order.equality_rows[...]") for i in E})
    ME = [M[i] for i in E]
    if claim and set(S) <= set(E):
        try:
            _rank_at_least(ME, len(E) - 1, "rank M_E")
        except _Fail as exc:
            raise _Fail(f"weights_unique is true, but {{mu : mu^T M_E = 0}} is not proved to have dimension <= 1 "
                        f"({exc})") from None
        nullity = 1
    else:
        nullity = len(E) - _rank_exactly(ME, "rank M_E")
    if claim != (nullity == 1):
        raise _Fail(f"weights_unique is {str(claim).lower()}, but {{mu : mu^T M_E = 0}} has dimension {nullity}")
    checked.append(f"weights_unique = {str(claim).lower()}: the left kernel of M_E has dimension {nullity}")


def _inertia(obj, R, minor_signs, checked):
    """Numbers of positive, zero and negative eigenvalues of the symmetric R (k x k).

    Every leading principal minor D_m nonzero (their signs proved): Jacobi's rule, R = L diag(D_m / D_(m-1))
    L^T with D_0 = 1, so by Sylvester's law of inertia the negative eigenvalues are the sign changes of
    1, D_1, ..., D_k, and none is zero. Otherwise (k <= MAX_EXACT_MINOR) Descartes' rule: the characteristic
    polynomial of a real symmetric matrix has only real roots, so the sign changes of its coefficients
    count the positive roots exactly (and those of p(-x) the negative ones).
    """
    if not isinstance(obj, dict) or set(obj) != {"positive", "zero", "negative"} or \
            any(type(v) is not int for v in obj.values()):
        raise _Fail("inertia must be an object with integer 'positive', 'zero' and 'negative'")
    k = len(R)

    def changes(seq):
        seq = [s for s in seq if s != 0]
        return sum(1 for a, b in zip(seq, seq[1:]) if a != b)

    if all(s != 0 for s in minor_signs):
        neg = changes([1, *minor_signs])
        pos, zero, rule = k - neg, 0, "Jacobi"
    else:
        if k > MAX_EXACT_MINOR:
            raise _Fail(f"inertia: a leading minor of the reduced form is 0, and its characteristic polynomial of "
                        f"degree {k} is beyond MAX_EXACT_MINOR = {MAX_EXACT_MINOR}")
        x = sympy.Symbol("x")
        coeffs = sympy.Poly(sympy.Matrix(R).charpoly(x).as_expr(), x).all_coeffs()
        signs = [_sign(_expand(c), "a coefficient of the characteristic polynomial") for c in coeffs]
        zero = next((m for m, s in enumerate(reversed(signs)) if s != 0), 0)
        pos = changes(signs)
        neg = changes([s * (-1) ** (len(signs) - 1 - m) for m, s in enumerate(signs)])
        rule = "Descartes"
    if (obj["positive"], obj["zero"], obj["negative"]) != (pos, zero, neg):
        raise _Fail(f"inertia is {obj}, but the reduced form has {pos} positive, {zero} zero and {neg} negative "
                    "eigenvalues")
    checked.append(f"inertia of the reduced form: {pos} positive, {zero} zero, {neg} negative ({rule})")


def _escape(esc, phis, X, w0, rows, checked):
    if not isinstance(esc, dict):
        raise _Fail("not-form-closed at order 2 needs an 'escape' path")
    _keys(esc, _ESCAPE_KEYS, "escape")
    g = len(X)
    v = [_number(x, f"escape.direction[{j}]") for j, x in enumerate(_list(esc.get("direction"), "escape.direction", g))]
    a = [_number(x, f"escape.acceleration[{j}]")
         for j, x in enumerate(_list(esc.get("acceleration"), "escape.acceleration", g))]
    if all(_zero(x, "direction") for x in v):
        raise _Fail("the escape direction is zero")
    lead = _list(esc.get("leading"), "escape.leading", len(phis))
    t = sympy.Symbol("t", real=True)
    sub = {x: x0 + t * vj + t**2 / 2 * aj for x, x0, vj, aj in zip(X, w0, v, a)}
    path = {x: [x0, vj, aj / 2] for x, x0, vj, aj in zip(X, w0, v, a)}
    for i, (phi, claim) in enumerate(zip(phis, lead)):
        f = phi.xreplace(sub)
        if not isinstance(claim, dict):
            raise _Fail(f"escape.leading[{i}] is not an object")
        _keys(claim, _LEADING_KEYS, f"escape.leading[{i}]")
        zero = claim.get("identically_zero", False)
        if not isinstance(zero, bool):
            raise _Fail(f"escape.leading[{i}].identically_zero must be true or false, not {echo(zero)}")
        if zero:
            if claim.get("order") is not None:
                raise _Fail(f"escape.leading[{i}]: an identically zero function has no leading order")
            if "coefficient" in claim and not _equal(_number(claim["coefficient"], f"escape.leading[{i}].coefficient"),
                                                   sympy.Integer(0), "coefficient"):
                raise _Fail(f"escape.leading[{i}].coefficient must be 0 for an identically zero function")
            if not _cancels(f):  # f is analytic near t = 0 (proved above), so 0 wherever defined is 0 there
                raise _Fail(f"{rows[i]}: phi along the path is not identically 0 by exact cancellation "
                            f"({_show((f))})")
            continue
        k = claim.get("order")
        if type(k) is not int or k < 1:
            raise _Fail(f"escape.leading[{i}].order must be a positive integer")
        if k > MAX_TAYLOR_ORDER:
            raise _Fail(f"escape.leading[{i}].order = {echo(k)} is beyond the verifier's limit "
                        f"MAX_TAYLOR_ORDER = {MAX_TAYLOR_ORDER}")
        coeffs = _series(phi, path, k, f"escape.leading[{i}] ({rows[i]})")
        for m in range(1, k + 1):
            c = coeffs[m]
            s = _sign(c, f"{rows[i]}: Taylor coefficient {m}")
            if m < k and s != 0:
                raise _Fail(f"{rows[i]}: Taylor coefficient {m} along the path is {_show((c))}, not 0")
            if m == k and s <= 0:
                raise _Fail(f"{rows[i]}: leading Taylor coefficient {m} is {_show((c))}, not positive")
        if "coefficient" in claim and not _equal(c, _number(claim["coefficient"], f"escape.leading[{i}].coefficient"),
                                                 "coefficient"):
            raise _Fail(f"escape.leading[{i}].coefficient is not the Taylor coefficient {_show((c))}")
    checked.append("escape path: every phi_i(w(t)) has a positive leading Taylor coefficient or is identically 0")


def _series(f, path: dict, K: int, what: str) -> list:
    """The Taylor coefficients ``c_0 .. c_K`` of ``f(w(t))`` at t = 0, by truncated power series.

    ``path`` maps each variable to the coefficients of its polynomial path
    ``w0 + t v + t^2 a / 2``. No derivative of the composed function is
    taken: sums and products are termwise and Cauchy products; for
    ``b = u^alpha`` (u_0 != 0) Miller's recurrence
    ``n u_0 b_n = sum_{k=1}^n (alpha k - (n - k)) u_k b_{n-k}`` (from
    ``u b' = alpha u' b``); ``b = exp(u)``: ``n b_n = sum k u_k b_{n-k}``;
    ``b = log(u)``: ``u_0 b_n = u_n - (1/n) sum_{k<n} k b_k u_{n-k}``;
    ``sin``/``cos`` together (``s' = u' c``, ``c' = -u' s``); ``tan`` a
    quotient; ``atan``, ``asin``, ``acos`` the integral of ``u'/(1 + u^2)``,
    ``+-u'/sqrt(1 - u^2)``. Every division is by a value at w0 that
    :func:`_defined` proved nonzero. Work: (distinct non-constant
    sub-expressions) x (K + 1)^2 <= MAX_SERIES_WORK and at most MAX_SERIES_NODES
    expression nodes in all the coefficients, else refused.

    >>> x = sympy.Symbol("x", real=True)
    >>> _series(sympy.exp(sympy.sin(x)), {x: [0, 1]}, 4, "phi")
    [1, 1, 1/2, 0, -1/8]
    """
    nodes = {e for e in sympy.preorder_traversal(f) if e.free_symbols}
    if len(nodes) * (K + 1) ** 2 > MAX_SERIES_WORK:
        raise _Fail(f"{what}: the Taylor series to order {K} of a function of {len(nodes)} sub-expressions is "
                    f"beyond the verifier's limit MAX_SERIES_WORK = {MAX_SERIES_WORK:,} (sub-expressions x "
                    "(order + 1)^2)")
    zero = sympy.Integer(0)
    budget = [MAX_SERIES_NODES]

    def _expand(c):  # the module's bounded expand, counting the nodes made against MAX_SERIES_NODES
        c = _expand_bounded(c)
        if not c.is_Atom:
            for _node in sympy.preorder_traversal(c):
                budget[0] -= 1
                if budget[0] < 0:
                    raise _Fail(f"{what}: the Taylor coefficients to order {K} grow beyond the verifier's limit "
                                f"MAX_SERIES_NODES = {MAX_SERIES_NODES:,} expression nodes")
        return c

    def const(c):
        return [c] + [zero] * K

    def mul(p, q):
        out = [zero] * (K + 1)
        for i, x in enumerate(p):
            if x != 0:
                for j in range(K + 1 - i):
                    if q[j] != 0:
                        out[i + j] += x * q[j]
        return [_expand(c) for c in out]

    def div(u, w):  # q = u / w, w_0 proved nonzero
        q = []
        for n in range(K + 1):
            q.append(_expand((u[n] - sum((w[k] * q[n - k] for k in range(1, n + 1) if w[k] != 0), zero)) / w[0]))
        return q

    def power(u, alpha):
        if alpha.is_Integer and alpha >= 0:
            out, base, m = const(sympy.Integer(1)), u, int(alpha)
            while m:
                if m & 1:
                    out = mul(out, base)
                m >>= 1
                if m:
                    base = mul(base, base)
            return out
        b = [u[0] ** alpha]
        for n in range(1, K + 1):
            b.append(_expand(sum((((alpha * k - (n - k)) * u[k] * b[n - k]) for k in range(1, n + 1) if u[k] != 0),
                                 zero) / (n * u[0])))
        return b

    def exp(u):
        b = [sympy.exp(u[0])]
        for n in range(1, K + 1):
            b.append(_expand(sum((k * u[k] * b[n - k] for k in range(1, n + 1) if u[k] != 0), zero) / n))
        return b

    def log(u):
        b = [sympy.log(u[0])]
        for n in range(1, K + 1):
            b.append(_expand((u[n] - sum((k * b[k] * u[n - k] for k in range(1, n)), zero) / n) / u[0]))
        return b

    def sincos(u):
        s, c = [sympy.sin(u[0])], [sympy.cos(u[0])]
        for n in range(1, K + 1):
            terms = [(k * u[k], n - k) for k in range(1, n + 1) if u[k] != 0]
            s.append(_expand(sum((a * c[m] for a, m in terms), zero) / n))
            c.append(_expand(-sum((a * s[m] for a, m in terms), zero) / n))
        return s, c

    def integral(u, d):  # b with b_0 = u0 and b' = d
        return [u] + [_expand(d[n - 1] / n) for n in range(1, K + 1)]

    def deriv(u):
        return [(m + 1) * u[m + 1] for m in range(K)] + [zero]

    memo: dict = {}

    def go(e):
        if not e.free_symbols:
            return const(e)
        if e in memo:
            return memo[e]
        if e.is_Symbol:
            out = (list(path[e]) + [zero] * (K + 1))[:K + 1]
        elif e.is_Add:
            parts = [go(a) for a in e.args]
            out = [_expand(sympy.Add(*c)) for c in zip(*parts)]
        elif e.is_Mul:
            out = go(e.args[0])
            for a in e.args[1:]:
                out = mul(out, go(a))
        elif e.is_Pow and e.exp.is_Rational:
            out = power(go(e.base), e.exp)
        elif e.is_Pow:  # base^x = exp(x log base), base proved > 0 (or E)
            out = exp(go(e.exp) if e.base is sympy.E else mul(go(e.exp), log(go(e.base))))
        elif isinstance(e, sympy.exp):
            out = exp(go(e.args[0]))
        elif isinstance(e, sympy.log):
            out = log(go(e.args[0]))
        elif isinstance(e, (sympy.sin, sympy.cos, sympy.tan)):
            s, c = sincos(go(e.args[0]))
            out = s if isinstance(e, sympy.sin) else c if isinstance(e, sympy.cos) else div(s, c)
        elif isinstance(e, (sympy.atan, sympy.asin, sympy.acos)):
            u = go(e.args[0])
            if isinstance(e, sympy.atan):
                d = div(deriv(u), [_expand(c) for c in map(sum, zip(const(sympy.Integer(1)), mul(u, u)))])
            else:
                d = mul(deriv(u), power([_expand(c) for c in map(lambda p: p[0] - p[1], zip(const(sympy.Integer(1)),
                                                                                           mul(u, u)))],
                                        sympy.Rational(-1, 2)))
                d = d if isinstance(e, sympy.asin) else [-c for c in d]
            out = integral(e.func(u[0]), d)
        else:
            raise _Fail(f"{what}: the function {e.func} is not supported by the checker")
        memo[e] = out
        return out

    return go(f)


def _first(M, fo, checked):
    from symclosure.verify.rational import check_report  # the independent first-order checkers

    strings = [[sympy.sstr(x) for x in row] for row in M]
    if all(x.is_Rational for row in M for x in row):
        res = check_report(strings, fo)
    else:
        from symclosure.verify.irrational import check_irrational_report

        res = check_irrational_report(strings, fo)
    if not res.ok:
        raise _Fail("first-order certificate: " + "; ".join(res.problems))
    checked.append(f"first-order certificate ({fo.get('verdict')}) verified on M recomputed from the functions")


def _same_system(given, names, rows, phis, w0, syms):
    """The report's functions and w0 equal those of the given system (exactly, not as text)."""
    if not isinstance(given, dict):
        raise _Fail("the given system is not an object")
    if list(given.get("variables") or []) != list(names):
        raise _Fail("the report's system.variables differs from the given system")
    cons = given.get("constraints") or []
    if [c.get("name") for c in cons] != list(rows):
        raise _Fail("the report's system.constraints differs from the given system (names)")
    at = given.get("at") or []
    if len(at) != len(w0):
        raise _Fail("the report's system.at differs from the given system")
    for j, (x, y) in enumerate(zip(at, w0)):
        if not _equal(_number(x, f"given at[{j}]"), y, f"system.at[{j}]"):
            raise _Fail(f"the report's system.at differs from the given system (at {names[j]})")
    point = dict(zip(syms.values(), w0))
    for i, (c, phi) in enumerate(zip(cons, phis)):
        other = _parse(c.get("phi"), syms, f"given constraint {rows[i]}")
        _defined(other, point, f"given constraint {rows[i]}")
        if not _equal(other, phi, f"constraint {rows[i]}"):
            raise _Fail(f"the report's system.constraints differs from the given system (constraint {rows[i]})")


def system_functions(system, at=None) -> dict:
    """The ``{"variables", "constraints", "at"}`` of a :class:`~symclosure.verify.inputs.SystemFile`, by the verifier.

    ``at`` (texts, or None for the file's ``[at]``) is the configuration;
    definitions are substituted, and a ``relative`` constraint becomes
    ``f - f(w0)``. Raises ValueError naming the file and the key.

    >>> from symclosure.verify.inputs import SystemFile
    >>> s = SystemFile(("x",), ("c",), ("l - 1",), (True,), (("l", "sqrt(1 + x**2)"),), ("0",), "f.toml")
    >>> system_functions(s)["constraints"]
    [{'name': 'c', 'phi': 'sqrt(x**2 + 1) - 1'}]
    """
    where = system.where
    syms = {v: sympy.Symbol(v, real=True) for v in system.variables}
    sizes = {}  # a definition's symbol -> the nodes of its expression with the definitions substituted

    def substituted(e, what):  # e with the definitions in it, bounded before sympy builds (and walks) the tree
        n = sum(sizes.get(x, 1) for x in sympy.preorder_traversal(e))
        if n > MAX_SUBSTITUTED_NODES:
            raise _Fail(f"{what}: with its definitions substituted it has more than MAX_SUBSTITUTED_NODES = "
                        f"{MAX_SUBSTITUTED_NODES:,} expression nodes (definitions used again and again)")
        return e.xreplace(defs), n

    try:
        scope = dict(syms)
        defs = {}
        for name, text in system.definitions:
            if name in _FUNCS:
                raise _Fail(f"{where}: definitions.{name}: a reserved name")
            e, n = substituted(_parse(text, scope, f"{where}: definitions.{name}"), f"{where}: definitions.{name}")
            s = sympy.Symbol(name, real=True)
            defs[s], sizes[s] = e, n
            scope[name] = s
        texts = system.at if at is None else at
        w0 = [_number(x, f"{where}: at.{v}") for v, x in zip(system.variables, texts)]
        point = dict(zip(syms.values(), w0))
        out = []
        for name, text, rel in zip(system.names, system.phis, system.relative):
            e, _ = substituted(_parse(text, scope, f"{where}: constraint {name}"), f"{where}: constraint {name}")
            if e.free_symbols - set(syms.values()):
                raise _Fail(f"{where}: constraint {name}: unknown names")
            if rel:
                _defined(e, point, f"{where}: constraint {name}")
                e = e - e.xreplace(point)
            out.append({"name": name, "phi": sympy.sstr(e)})
    except _Fail as exc:
        raise ValueError(str(exc)) from None
    return {"variables": list(system.variables), "constraints": out, "at": [sympy.sstr(x) for x in w0]}


def check_second_order_report(report: dict, system_text=None, *, first_order: bool = True) -> SecondOrderCheck:
    """Re-verify a report of :func:`symclosure.order2.second_order.certify_second_order` (its ``to_json()``).

    Parameters
    ----------
    report : dict
        The JSON report (exact numbers as strings).
    system_text : dict, optional
        The ``{"variables", "constraints", "at"}`` of the constraint system the
        report should be about (e.g. :func:`system_functions` of its file): the
        report's functions and w0 must equal them exactly.
    first_order : bool
        Also re-verify the first-order certificate (default).
    """
    checked: list[str] = []
    try:
        if system_text is not None:
            got = report.get("system") if isinstance(report, dict) else None
            if not isinstance(got, dict):
                raise _Fail("the report's 'system' is missing or not an object")
            if not isinstance(system_text, dict) or got.get("variables") != system_text.get("variables"):
                raise _Fail("the report's system.variables differs from the given system")
        _check(report, first_order, checked, system_text)
    except _Fail as exc:
        return SecondOrderCheck(False, (str(exc),), tuple(checked))
    except RecursionError:
        return SecondOrderCheck(False, ("the report holds an expression too deeply nested to check",), tuple(checked))
    except Exception as exc:  # noqa: BLE001 - a malformed report fails its check, never a traceback
        stage = checked[-1] if checked else "the start"
        return SecondOrderCheck(False, (f"malformed report: {type(exc).__name__}: {echo(str(exc))} (after {stage})",),
                                tuple(checked))
    return SecondOrderCheck(True, (), tuple(checked))
