"""The exact sign of a real number given as a sympy expression.

Used by the higher-order analysis, whose decisions all come down to signs
(minors of a quadratic form, Taylor coefficients, entries of M at a
neighbour configuration). The sign is *proved*:

1. a rational number is compared exactly;
2. otherwise a ball (Arb, :func:`symclosure.exact.interval.enclose`) that excludes
   zero proves the sign; else the number is rewritten by :func:`tidy` (exact
   identities only) before the zero tests;
3. a ball that contains zero is decided by an exact zero test: an algebraic
   number is 0 exactly when its minimal polynomial is ``z``; any number is 0
   when it cancels exactly (:func:`vanishes_identically`);
4. a nonzero algebraic number is enclosed at doubling precision until its
   ball excludes zero (this terminates).

A transcendental number whose balls keep containing zero up to
:data:`symclosure.exact.interval.MAX_PRECISION` bits and that does not cancel
exactly raises :class:`SignUndecidable`: never a guess. ``sympy.simplify``
(a heuristic rewrite) is never used, neither to claim a zero nor to tidy a value.

The minimal polynomial (step 3) is computed only when a degree bound read from
the expression's tree is at most :data:`symclosure.limits.MAX_ALGEBRAIC_DEGREE`
(``cos(2*pi/n)`` has degree up to n/2: a 59-digit n would never finish); above
it, balls and exact cancellation still decide, else :class:`SignUndecidable`
names the limit.

This module also holds THE exact tidying of symclosure, :func:`tidy`
(value-preserving rewrites only), used by the models and by order 2.

>>> sign("sqrt(2) - 1"), sign("sqrt(3)/2 - cos(pi/6)"), sign("1 - sqrt(2)")
(1, 0, -1)
>>> sign("sin(1/7)**2 + cos(1/7)**2 - 1")   # transcendental, 0 by exact cancellation
0
"""

from __future__ import annotations

from fractions import Fraction
from math import lcm

import sympy
from sympy.polys.polyerrors import NotAlgebraic, PolynomialError

from symclosure import limits
from symclosure.errors import FloatInputError, SignUndecidable, UnsupportedEntryError
from symclosure.exact import interval
from symclosure.exact.parse import clip, exact_value

__all__ = ["SignUndecidable", "degree_bound", "is_zero", "sign", "tidy", "vanishes_identically"]

_Z = sympy.Symbol("z")
_TRIG = (sympy.sin, sympy.cos, sympy.tan, sympy.cot)
# Trigonometric arguments with an integer coefficient up to this are expanded by tidy
# (cos(2*atan(1/3) + pi/2) = -3/5); larger multiples are left alone (no Chebyshev blow-up).
_TRIG_MULTIPLE = 16


def _as_expr(x, where: str) -> sympy.Expr:
    """An exact number (int, Fraction, text, sympy) as a sympy expression, by THE reader."""
    if isinstance(x, Fraction):
        return sympy.Rational(x.numerator, x.denominator)
    return exact_value(x, where)


def tidy(e) -> sympy.Expr:
    """THE exact tidying of symclosure: a tidier form of an exact value, never a different value.

    Only value-preserving rewrites, in this order: an expression in symbols is
    brought to one cancelled fraction; a number has its trigonometric
    functions of sums and small integer multiples expanded (so
    ``cos(2*atan(1/3) + pi/2)`` becomes ``-3/5``), is expanded, and has its
    radical denominators rationalised. No heuristic ``simplify``.

    >>> tidy("cos(2*atan(1/3) + pi/2)"), tidy(sympy.sqrt(2) / (1 + sympy.sqrt(2)))
    (-3/5, 2 - sqrt(2))
    >>> x = sympy.Symbol("x"); tidy(1 / x + 1 / (x + 1))
    (2*x + 1)/(x**2 + x)
    """
    if not isinstance(e, sympy.Basic):
        e = _as_expr(e, "value")
    if e.is_Rational:
        return e
    if e.has(sympy.Float):
        raise FloatInputError(f"a float {clip(e)} reached an exact computation; give exact values")
    if e.free_symbols:
        return sympy.cancel(sympy.together(e))
    if e.has(*_TRIG) and all(_small_multiple(f.args[0]) for f in e.atoms(*_TRIG)):
        e = sympy.expand_trig(e)
    e = sympy.expand(e)
    if not e.has(sympy.Function):
        e = sympy.radsimp(e)
    return e


def _small_multiple(arg) -> bool:
    for term in sympy.Add.make_args(arg):
        c, _ = term.as_coeff_Mul()
        if c.is_Integer and abs(int(c)) > _TRIG_MULTIPLE:
            return False
    return True


def _ball_sign(e, prec: int) -> int | None:
    try:
        b = interval.enclose(e, prec)
    except (UnsupportedEntryError, ValueError, ZeroDivisionError):
        return None
    if not b.is_finite():
        return None
    if b > 0:
        return 1
    if b < 0:
        return -1
    return None


def degree_bound(e) -> int | None:
    """An upper bound on the algebraic degree of ``e`` read from its tree, or None (not provably algebraic).

    Trigonometric functions of rational multiples of pi lie in a cyclotomic field
    ``Q(zeta_N)`` (degree ``phi(N)``); each distinct root ``A**(p/q)`` at most
    multiplies the degree by q.

    >>> degree_bound(sympy.sqrt(2) + sympy.sqrt(3)), degree_bound(sympy.cos(2 * sympy.pi / 7)), degree_bound(sympy.sin(1))
    (4, 12, None)
    """
    trig = e.atoms(*_TRIG)
    N = 1
    for f in trig:
        q = interval.pi_multiple(f.args[0])
        if q is None:
            return None
        N = lcm(N, 4 * q.denominator)
        if N > limits.MAX_ALGEBRAIC_DEGREE ** 2:  # phi(N) >= sqrt(N / 2): far beyond any limit, no factoring
            return N
    bound = 1
    for node in sympy.preorder_traversal(e.xreplace({f: sympy.Dummy() for f in trig})):
        if node.is_Rational or node.is_Add or node.is_Mul or node is sympy.I or isinstance(node, sympy.Dummy):
            continue
        if node.is_Pow and node.exp.is_Integer:
            continue
        if node.is_Pow and node.exp.is_Rational:
            bound *= int(node.exp.q)
            continue
        return None  # pi or E alone, exp, log, a non-integer power, ...
    return (int(sympy.totient(N)) if N > 1 else 1) * bound


def _is_algebraic_zero(e, where: str) -> bool | None:
    """True / False when the minimal polynomial decides; None when e is not (provably, cheaply) algebraic."""
    d = degree_bound(e)
    if d is None or d > limits.MAX_ALGEBRAIC_DEGREE:
        return None
    try:
        return sympy.minimal_polynomial(e, _Z) == _Z
    except (NotAlgebraic, NotImplementedError, PolynomialError):
        return None


def _polynomial_form(e, atoms: dict, relations: list) -> sympy.Expr:
    """e with every non-polynomial sub-expression replaced by a new symbol (an *atom*).

    Sums, products and integer powers are kept; anything else (a root, sin,
    exp, pi, ...) becomes an atom. True identities between the atoms are
    recorded in ``relations`` as polynomials that vanish at the atoms' values:
    ``a**q - A**p`` for ``a = A**(p/q)`` (p > 0), ``a**2 + 1`` for ``I``, and
    ``s**2 + c**2 - 1`` for ``s = sin(u)``, ``c = cos(u)``.
    """
    if e.is_Rational or e.is_Symbol:
        return e
    if e.is_Add or e.is_Mul:
        return e.func(*(_polynomial_form(a, atoms, relations) for a in e.args))
    if e.is_Pow and e.exp.is_Integer:
        return _polynomial_form(e.base, atoms, relations) ** e.exp
    if e.is_Pow and e.exp.is_Rational and e.exp < 0:  # A**(-p/q) = 1 / A**(p/q)
        return 1 / _polynomial_form(sympy.Pow(e.base, -e.exp), atoms, relations)
    if e in atoms:
        return atoms[e]
    inner = [_polynomial_form(a, atoms, relations) for a in e.args]  # inner atoms first
    a = atoms[e] = sympy.Dummy(f"atom{len(atoms)}")
    if e.is_Pow and e.exp.is_Rational and e.exp.p > 0:
        relations.append((a, a ** e.exp.q - inner[0] ** e.exp.p))
    elif e is sympy.I:
        relations.append((a, a**2 + 1))
    elif isinstance(e, sympy.cos) and sympy.sin(e.args[0]) in atoms:
        relations.append((a, atoms[sympy.sin(e.args[0])] ** 2 + a**2 - 1))
    elif isinstance(e, sympy.sin) and sympy.cos(e.args[0]) in atoms:
        relations.append((a, a**2 + atoms[sympy.cos(e.args[0])] ** 2 - 1))
    return a


def vanishes_identically(e) -> bool:
    """True when e is 0 by exact cancellation; False means *not proved* (e may still be 0).

    The proof: replace every non-polynomial sub-expression of e by an atom
    (:func:`_polynomial_form`), bring the result to one fraction, and reduce
    its numerator modulo the recorded relations. Each relation's leading
    monomial (lexicographic order, every atom above the atoms inside it) is a
    power of its own atom, so the relations are a Groebner basis (Buchberger's
    coprime criterion) and a zero remainder proves that the numerator lies in
    their ideal, hence vanishes at the atoms' values: e = 0 wherever it is
    defined. This holds for a number and, with free symbols (the path
    parameter t), for every value of them where e is defined. sympy's
    automatic evaluation (``sqrt(4) -> 2``, ``sin(0) -> 0``) and polynomial
    arithmetic are the only rewrites used.

    >>> t = sympy.Symbol("t", real=True)
    >>> vanishes_identically(sympy.sin(t)**2 + sympy.cos(t)**2 - 1)
    True
    >>> vanishes_identically((sympy.sqrt(t) + 1) * (sympy.sqrt(t) - 1) - t + 1)
    True
    >>> vanishes_identically(sympy.sympify("sqrt(2) + sqrt(3) - sqrt(5 + 2*sqrt(6))"))   # 0, not by cancellation
    False
    """
    e = sympy.sympify(e)
    if e == 0:
        return True
    atoms: dict = {}
    relations: list = []
    numerator = sympy.expand(sympy.fraction(sympy.together(_polynomial_form(e, atoms, relations)))[0])
    if numerator == 0:
        return True
    if not relations:
        return False
    # lexicographic order: later (outer) atoms first, then the free symbols
    gens = [atoms[x] for x in reversed(list(atoms))] + sorted(e.free_symbols, key=str)
    try:
        _, remainder = sympy.reduced(numerator, [r for _, r in relations], *gens, order="lex")
    except PolynomialError:  # pragma: no cover - every input is a polynomial in gens by construction
        return False
    return sympy.expand(remainder) == 0


def sign(x, where: str = "") -> int:
    """The proved sign (-1, 0 or 1) of an exact real number: THE sign oracle of symclosure.

    Parameters
    ----------
    x : int, Fraction, str or sympy expression
        An exact real number without free symbols.
    where : str
        Named in the error when the sign cannot be proved.

    Raises
    ------
    SignUndecidable
        For a number that cannot be shown nonzero or zero (module docstring).

    >>> sign("cos(1/7) - 99/100"), sign(sympy.cos(sympy.pi / 5) - (1 + sympy.sqrt(5)) / 4)
    (-1, 0)
    """
    e = _as_expr(x, where)
    if e.free_symbols:
        raise UnsupportedEntryError(f"{where or clip(e)}: has free symbols; expected a number")
    if e.is_Rational:
        return int(e.p > 0) - int(e.p < 0)
    s = _ball_sign(e, interval.START_PRECISION)
    if s is not None:
        return s
    e = tidy(e)  # value-preserving rewrites: cos(2*atan(1/3)) becomes 4/5
    if e.is_Rational:
        return int(e.p > 0) - int(e.p < 0)
    zero = _is_algebraic_zero(e, where)
    if zero is None:  # transcendental (or beyond the degree limit): only an exact cancellation proves zero
        if vanishes_identically(e):
            return 0
    elif zero:
        return 0
    for prec in interval.precisions():
        s = _ball_sign(e, prec)
        if s is not None:
            return s
    if zero is False:  # pragma: no cover - a nonzero algebraic number is separated from 0 long before
        raise SignUndecidable(f"{where or clip(e)}: nonzero, but its sign needs more than {interval.MAX_PRECISION} bits")
    d = degree_bound(e)
    why = ("transcendental" if d is None else
           f"algebraic of degree up to {d:,}, over symclosure.limits.MAX_ALGEBRAIC_DEGREE = "
           f"{limits.MAX_ALGEBRAIC_DEGREE}")
    raise SignUndecidable(
        f"{where or 'value'}: {clip(sympy.sstr(e))} is within 2^-{interval.MAX_PRECISION} of 0 and cannot be shown "
        f"to be 0 ({why}); give the configuration where the functions take algebraic values"
    )


def is_zero(x, where: str = "") -> bool:
    """True when the exact number is proved 0, False when proved nonzero.

    Never a guess: raises :class:`SignUndecidable` when neither can be proved.

    >>> is_zero("sqrt(2)**2 - 2"), is_zero("2**(1/3) - 1")
    (True, False)
    """
    return sign(x, where) == 0
