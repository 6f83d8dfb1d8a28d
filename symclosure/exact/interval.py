"""Rigorous enclosures (Arb balls) of irrational constraint matrices, and strict proofs.

An entry such as ``cos(7/10)`` or ``sqrt(3)/2`` is evaluated by python-flint's
ball arithmetic (Arb): the result is a ball ``[m +/- r]`` that is guaranteed to
contain the exact value, at a working precision of ``prec`` bits. Raising the
precision shrinks the balls.

Two first-order verdicts are *strict*: they stay true for every matrix close
enough to M, so a ball computation can prove them for every matrix in the
enclosure at once (eq. 36, 37):

* ``not-form-closed``: a rational motion ``w`` with every ball of ``M w``
  positive;
* ``form-closed``: ``g`` basis rows B, rational weights ``lambda_N > 0`` on
  the other rows, and the enclosure of the exact solution of
  ``lambda_B^T M_B = -lambda_N^T M_N`` (a ball solve that also proves
  ``M_B`` nonsingular) positive in every entry; then
  ``lambda = (lambda_B, lambda_N) > 0`` and ``lambda^T M = 0``.

``undetermined`` (eq. 38) is not strict: no ball computation can prove it.
It needs exact zero tests (:mod:`symclosure.core.algebraic`), or the answer is
:class:`~symclosure.core.certificate.Undecided`.

Precision starts at :data:`START_PRECISION` bits and doubles up to
:data:`MAX_PRECISION` bits (2^12).
"""

from __future__ import annotations

import contextlib
from fractions import Fraction
from functools import lru_cache

import flint
import sympy
from flint import arb, arb_mat, fmpq

from symclosure.errors import UnsupportedEntryError

__all__ = [
    "MAX_PRECISION",
    "START_PRECISION",
    "enclose",
    "pi_multiple",
    "enclose_matrix",
    "exact_ball",
    "precisions",
    "rational_approximation",
    "solve_transposed",
    "working_precision",
]

#: First working precision in bits.
START_PRECISION = 64
#: The documented limit: precision doubles up to 2^12 bits, then the answer is undecided.
MAX_PRECISION = 4096


def precisions(limit: int = MAX_PRECISION):
    """The precision schedule: 64, 128, ... up to ``limit`` bits.

    >>> list(precisions(512))
    [64, 128, 256, 512]
    """
    p = START_PRECISION
    while p <= limit:
        yield p
        p *= 2


@contextlib.contextmanager
def working_precision(prec: int):
    """Set Arb's working precision (bits) inside the block."""
    old = flint.ctx.prec
    flint.ctx.prec = prec
    try:
        yield
    finally:
        flint.ctx.prec = old


def exact_ball(x: Fraction | int) -> arb:
    """A ball holding the rational ``x`` (exact when the precision allows)."""
    x = Fraction(x)
    return arb(fmpq(x.numerator, x.denominator))


def pi_multiple(arg) -> Fraction | None:
    c = arg / sympy.pi
    if isinstance(c, sympy.Rational):
        return Fraction(int(c.p), int(c.q))
    return None


_UNARY = {
    sympy.exp: arb.exp,
    sympy.log: arb.log,
    sympy.sin: arb.sin,
    sympy.cos: arb.cos,
    sympy.tan: arb.tan,
    sympy.cot: arb.cot,
    sympy.asin: arb.asin,
    sympy.acos: arb.acos,
    sympy.atan: arb.atan,
}
_UNARY_PI = {
    sympy.sin: lambda q: arb.sin_pi_fmpq(q),
    sympy.cos: lambda q: arb.cos_pi_fmpq(q),
    sympy.tan: lambda q: arb(q).tan_pi(),
    sympy.cot: lambda q: arb(q).cot_pi(),
}


# Deliberate duplicate: symclosure/verify/irrational.py (_ball) has its own copy of this evaluator,
# because the independent verifier shares no code with the solver (issue 10).
def _eval(e) -> arb:
    if isinstance(e, (Fraction, int)):
        return exact_ball(e)
    if isinstance(e, sympy.Rational):
        return arb(fmpq(int(e.p), int(e.q)))
    if e is sympy.pi:
        return arb.pi()
    if e is sympy.E:
        return arb.const_e()
    if isinstance(e, sympy.Add):
        out = arb(0)
        for a in e.args:
            out += _eval(a)
        return out
    if isinstance(e, sympy.Mul):
        out = arb(1)
        for a in e.args:
            out *= _eval(a)
        return out
    if isinstance(e, sympy.Pow):
        base, ex = e.args
        b = _eval(base)
        if isinstance(ex, sympy.Integer):
            n = int(ex)
            return b**n if n >= 0 else 1 / b ** (-n)
        if isinstance(ex, sympy.Rational):
            q = int(ex.q)  # arb.root takes a machine word; exp(log(b)/q) encloses the same root beyond it
            r = b.root(q) if q < 2**62 else (b.log() / q).exp()
            n = int(ex.p)
            return r**n if n >= 0 else 1 / r ** (-n)
        return (_eval(ex) * b.log()).exp()
    fn = type(e)
    if fn in _UNARY and len(e.args) == 1:
        q = pi_multiple(e.args[0]) if fn in _UNARY_PI else None
        if q is not None:
            return _UNARY_PI[fn](fmpq(q.numerator, q.denominator))
        return _UNARY[fn](_eval(e.args[0]))
    if fn is sympy.atan2:
        return arb.atan2(_eval(e.args[0]), _eval(e.args[1]))
    raise UnsupportedEntryError(f"cannot enclose {e} rigorously (unsupported function {fn.__name__})")


@lru_cache(maxsize=65536)
def _enclose_cached(e, prec: int) -> arb:
    with working_precision(prec):
        return _eval(e)


def enclose(e, prec: int) -> arb:
    """A ball that contains the exact real number ``e`` at ``prec`` bits.

    >>> x = enclose(sympy.sqrt(3) / 2, 128)
    >>> x.contains(enclose(sympy.cos(sympy.pi / 6), 128)), x > exact_ball(Fraction(86, 100)), x < 1
    (True, True, True)
    >>> enclose(sympy.cos(sympy.Rational(7, 10)), 64) > 0
    True
    """
    return _enclose_cached(e, prec)


def enclose_matrix(M, prec: int) -> list[list[arb]]:
    """Balls for every entry of M (rows of Fraction or sympy expressions)."""
    return [[enclose(x, prec) for x in row] for row in M]


def rational_approximation(x: arb) -> Fraction:
    """The midpoint of a ball as an exact rational (a proposal, never a proof).

    >>> rational_approximation(arb(3) / 4)
    Fraction(3, 4)
    """
    man, exp = x.mid().man_exp()
    man, exp = int(man), int(exp)
    return Fraction(man * 2**exp) if exp >= 0 else Fraction(man, 2 ** (-exp))


def solve_transposed(rows: list[list[arb]], rhs: list[arb], prec: int) -> list[arb] | None:
    """Balls for ``x`` with ``sum_k x_k rows[k] = rhs`` (``rows`` square), or None.

    None means the ball solve could not prove the matrix nonsingular at this
    precision; a list means it is nonsingular and the exact solution lies in
    the balls.
    """
    k = len(rows)
    with working_precision(prec):
        A = arb_mat(k, k, [rows[i][j] for j in range(k) for i in range(k)])  # A = rows^T
        b = arb_mat(k, 1, list(rhs))
        try:
            x = A.solve(b)
        except (ZeroDivisionError, ValueError):
            return None
        out = [x[i, 0] for i in range(k)]
    if not all(v.is_finite() for v in out):
        return None
    return out
