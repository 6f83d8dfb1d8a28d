"""The exact sign of a real number given as a sympy expression.

Used by the higher-order analysis, whose decisions all come down to signs
(minors of a quadratic form, Taylor coefficients, entries of M at a
neighbour configuration). The sign is *proved*:

1. a rational number is compared exactly;
2. otherwise a ball (Arb, :func:`symclosure.exact.interval.enclose`) that excludes
   zero proves the sign; else the number is rewritten by :func:`tidy` (exact
   identities only) before the zero tests;
3. an algebraic number whose degree bound (read from its tree,
   :func:`degree_bound`) is at most :data:`symclosure.limits.MAX_ALGEBRAIC_DEGREE`
   is decided by a zero test that is exact and fast at every such degree:

   * a *cyclotomic* number (rationals, ``I``, trigonometric functions of
     rational multiples of pi) is reduced modulo the cyclotomic polynomial
     ``Phi_N`` (:func:`_cyclotomic_zero`): it is 0 exactly when the remainder is;
   * any such number (roots ``A**(p/q)`` too) has a separation bound
     ``|e| > 2^-k`` unless e = 0 (Liouville, from the norm of an algebraic
     integer: :func:`_separation_bits`); an Arb ball at ``k + 64`` bits or more
     then proves the sign, or proves e = 0 when it lies within ``2^-k`` of 0;
     k is at most :data:`MAX_ZERO_TEST_BITS`;

4. any other number is 0 when it cancels exactly (:func:`vanishes_identically`),
   else its sign needs a ball that excludes 0 up to
   :data:`symclosure.exact.interval.MAX_PRECISION` bits.

No step expands a number into more than :data:`MAX_EXPANSION_TERMS` terms
(``sympy.expand`` of ``(sqrt(3) + cos(2*pi/101))**2000`` alone takes seconds):
:func:`tidy` leaves such a number as it is, and exact cancellation is not tried.

A number that none of these decides raises :class:`SignUndecidable`: never a
guess. ``sympy.simplify`` (a heuristic rewrite) and ``sympy.minimal_polynomial``
(unbounded time: degree 120 took 42 s) are never used.

This module also holds THE exact tidying of symclosure, :func:`tidy`
(value-preserving rewrites only), used by the models and by order 2.

>>> sign("sqrt(2) - 1"), sign("sqrt(3)/2 - cos(pi/6)"), sign("1 - sqrt(2)")
(1, 0, -1)
>>> sign("cos(2*pi/61) - 2*cos(pi/61)**2 + 1")   # degree 60: reduced modulo Phi_244
0
>>> sign("sin(1/7)**2 + cos(1/7)**2 - 1")   # transcendental, 0 by exact cancellation
0
"""

from __future__ import annotations

from fractions import Fraction
from math import comb, lcm

import sympy
from flint import arb, fmpq, fmpq_poly, fmpz_poly
from sympy.polys.polyerrors import PolynomialError

from symclosure import limits
from symclosure.errors import FloatInputError, SignUndecidable, UnsupportedEntryError
from symclosure.exact import interval
from symclosure.exact.parse import clip, exact_value

__all__ = ["MAX_EXPANSION_TERMS", "MAX_ZERO_TEST_BITS", "SignUndecidable", "degree_bound", "is_zero", "sign", "tidy", "vanishes_identically"]

#: Most terms that the sign oracle lets ``sympy.expand`` make of one number (estimated from its tree before
#: expanding: ``(a + b)**n`` makes n + 1): :func:`tidy` leaves a larger number as it is, and exact
#: cancellation (:func:`vanishes_identically`) is not tried on it.
MAX_EXPANSION_TERMS = 500

#: Largest separation exponent k (``|e| > 2^-k`` for a nonzero algebraic e) for which the sign oracle
#: proves a zero from an Arb ball (at up to 2k + 64 bits); a larger k leaves the zero unproved.
MAX_ZERO_TEST_BITS = 1 << 16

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
    if _expansion_terms(e) is None:  # a number whose expansion would pass MAX_EXPANSION_TERMS: left as it is
        return e
    if e.has(*_TRIG) and all(_small_multiple(f.args[0]) for f in e.atoms(*_TRIG)):
        e = sympy.expand_trig(e)
    e = sympy.expand(e)
    if not e.has(sympy.Function):
        e = sympy.radsimp(e)
    return e


def _expansion_terms(e) -> int | None:
    """An upper bound on the number of terms of ``sympy.expand(e)``, or None when it passes MAX_EXPANSION_TERMS.

    ``(a + b + c)**n`` makes at most ``C(n + 2, 2)`` terms; products multiply,
    sums add; ``expand`` also works inside functions and roots, whose
    arguments are bounded in turn. (Deliberate twin of the verifier's
    ``verify/order2._terms``.)

    >>> _expansion_terms(sympy.sympify("(sqrt(2) + cos(1))**3 * (1 + sqrt(3))")), _expansion_terms(sympy.sympify("(sqrt(2) + 1)**600"))
    (8, None)
    """
    cap = MAX_EXPANSION_TERMS

    def terms(x) -> int:
        if x.is_Add:
            n = sum(terms(a) for a in x.args)
        elif x.is_Mul:
            n = 1
            for a in x.args:
                n *= terms(a)
                if n > cap:
                    break
        elif x.is_Pow and x.exp.is_Integer:
            k, p = terms(x.base), abs(int(x.exp))
            n = 1 if k == 1 else comb(p + k - 1, k - 1) if p <= cap else cap + 1
        else:
            for a in x.args:
                terms(a)
            n = 1
        if n > cap:
            raise _OutOfScope
        return n

    try:
        return terms(e)
    except _OutOfScope:
        return None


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
    """An upper bound on the degree of a field that holds ``e`` and its sub-expressions, or None (not provably algebraic).

    Trigonometric functions of rational multiples of pi lie in a cyclotomic
    field ``Q(zeta_N)`` (N = lcm(4q)) of degree ``phi(N)``, in its real subfield
    (degree ``phi(N)/2``) when ``I`` does not occur: every sub-expression is then
    real wherever e is defined and real (roots of positive numbers). The
    roots ``A**(p/q)`` of one base A all lie in ``Q(A**(1/L))``, L the lcm of
    their q: each base at most multiplies the degree by L; or, the
    smaller bound, ``sqrt(a/b)`` (a, b > 0) joins the cyclotomic field, as
    ``sqrt(ab)/b`` lies in ``Q(zeta_4ab)`` (Gauss sums).

    >>> degree_bound(sympy.sqrt(2) + sympy.sqrt(3)), degree_bound(sympy.cos(2 * sympy.pi / 7)), degree_bound(sympy.sin(1))
    (4, 6, None)
    >>> degree_bound(sympy.sqrt(2) * sympy.cos(sympy.pi / 61))   # sqrt(2) lies in Q(zeta_488)
    120
    """
    trig = e.atoms(*_TRIG)
    real = not e.has(sympy.I)
    N = 1 if real else 4  # i = zeta_4
    for f in trig:
        q = interval.pi_multiple(f.args[0])
        if q is None:
            return None
        N = lcm(N, 4 * q.denominator)
        if N > limits.MAX_ALGEBRAIC_DEGREE ** 2:  # then phi(N) > 7,000: far beyond any limit, no factoring
            return N
    roots = set()
    stack = [e]  # the tree as it is (no re-evaluation), not inside the trigonometric atoms
    while stack:
        node = stack.pop()
        if node.is_Rational or node is sympy.I or node in trig:
            continue
        if node.is_Add or node.is_Mul or (node.is_Pow and node.exp.is_Integer):
            stack.extend(node.args)
            continue
        if node.is_Pow and node.exp.is_Rational:
            roots.add(node)
            stack.append(node.base)
            continue
        return None  # pi or E alone, exp, log, a non-integer power, ...

    def bound(N, others):
        d = int(sympy.totient(N)) if N > 1 else 1
        d = d // 2 if real and N > 2 else d
        by_base: dict = {}  # A**(p/q) = (A**(1/L))**(pL/q) (principal values): one factor L = lcm(q) per base A
        for node in others:
            by_base[node.base] = lcm(by_base.get(node.base, 1), int(node.exp.q))
        for L in by_base.values():
            d *= L
        return d

    best = bound(N, roots)
    square = {r for r in roots if r.exp.q == 2 and r.base.is_Rational and r.base > 0}
    M = lcm(N, *(4 * int(r.base.p) * int(r.base.q) for r in square)) if square else N
    if square and M <= limits.MAX_ALGEBRAIC_DEGREE ** 2:
        best = min(best, bound(M, roots - square))
    return best


def _cyclotomic_zero(e, N: int) -> bool | None:
    """Exact zero test in the cyclotomic field Q(zeta_N): True / False, or None when e is not in its scope.

    The scope: rationals, ``I``, sin, cos, tan, cot of rational multiples
    of pi whose denominators divide N/2 (4 | N), and ``sqrt(m)`` (m a positive
    integer, 4m | N), combined by sums, products and integer powers. ``z -> exp(2 pi i / N)`` is a field isomorphism
    ``Q[z]/(Phi_N) -> Q(zeta_N)`` (Phi_N, the N-th cyclotomic polynomial, is
    irreducible over Q), so e = 0 exactly when its image, reduced modulo Phi_N
    (python-flint ``fmpq_poly``), is the zero polynomial. With ``u = pi a/b``
    and ``k = a N/(2b)``: ``cos u = (z^k + z^-k)/2``, ``sin u = (z^k - z^-k)/(2i)``,
    ``i = z^(N/4)``, ``tan = sin/cos``, ``cot = cos/sin``; a division inverts its
    residue (extended gcd with Phi_N); ``sqrt(2) = z^(N/8) + z^(-N/8)``, and
    for an odd prime p the Gauss sum ``g_p = sum_a (a/p) z^(a N/p)`` is
    ``sqrt(p)`` when ``p = 1 (mod 4)`` and ``i sqrt(p)`` when ``p = 3 (mod 4)``
    (Gauss's sign theorem). It raises :class:`SignUndecidable`
    when the divisor is exactly 0 (e is then undefined). Cost: a few products
    of polynomials of degree < phi(N) per node of e, whose coefficients are
    kept under :data:`MAX_ZERO_TEST_BITS` bits (a larger one is out of scope:
    ``((c - 1/2)**1000 + 1/3)**1000`` would take minutes).
    """
    phi = fmpq_poly(list(fmpz_poly.cyclotomic(N).coeffs()))
    memo: dict = {}

    def power_of_z(k: int):
        return fmpq_poly([0] * (k % N) + [1]) % phi

    def inverse(r):
        if r.is_zero():
            raise SignUndecidable(f"{clip(sympy.sstr(e))} divides by a number that is exactly 0 (undefined)")
        g, s, _ = r.xgcd(phi)  # s r + t phi = g, a nonzero constant (phi irreducible, r != 0 mod phi)
        return (s / g.coeffs()[0]) % phi

    def bits(r) -> int:
        return r.numer().height_bits() + r.denom().bit_length()

    def product(a, b):  # coefficients of more than MAX_ZERO_TEST_BITS bits: out of scope, never computed
        if bits(a) + bits(b) + N.bit_length() > MAX_ZERO_TEST_BITS:
            raise _OutOfScope
        return (a * b) % phi

    def power(b, n: int):
        if n < 0:
            b, n = inverse(b), -n
        r = fmpq_poly([1])
        while n:  # square and multiply, reduced at every step
            if n & 1:
                r = product(r, b)
            n >>= 1
            if n:
                b = product(b, b)
        return r

    def square_root(m: int):
        """sqrt(m), m > 0: a product of sqrt(2) = z_8 + 1/z_8 and of Gauss sums (Gauss: g_p = sqrt(p) or i sqrt(p))."""
        r = fmpq_poly([1])
        for p, k in sympy.factorint(m).items():
            if k % 2 == 0:
                r = r * p ** (k // 2)
                continue
            r = r * p ** (k // 2)
            if p == 2:
                s = power_of_z(N // 8) + power_of_z(-(N // 8))
            else:  # g_p = sum_a (a/p) zeta_p^a; g_p^2 = (-1)^((p-1)/2) p, and g_p = sqrt(p) (p = 1 mod 4), i sqrt(p)
                g = fmpq_poly([0])
                for a in range(1, p):
                    g = g + (1 if pow(a, (p - 1) // 2, p) == 1 else -1) * power_of_z(a * (N // p))
                s = g if p % 4 == 1 else (g * power_of_z(-(N // 4))) % phi  # -i g = sqrt(p)
            r = (r * s) % phi
        return r

    def image(x):  # raises _OutOfScope for a node outside Q(zeta_N)
        if x in memo:
            return memo[x]
        if x.is_Rational:
            r = fmpq_poly([fmpq(int(x.p), int(x.q))])
        elif x is sympy.I:
            r = power_of_z(N // 4)
        elif x.is_Add:
            r = fmpq_poly([0])
            for a in x.args:
                r = r + image(a)
        elif x.is_Mul:
            r = fmpq_poly([1])
            for a in x.args:
                r = product(r, image(a))
        elif x.is_Pow and x.exp.is_Integer:
            r = power(image(x.base), int(x.exp))
        elif isinstance(x, _TRIG):
            q = interval.pi_multiple(x.args[0])
            if q is None or N % (2 * q.denominator):
                raise _OutOfScope
            k = q.numerator * (N // (2 * q.denominator))
            c = (power_of_z(k) + power_of_z(-k)) / 2
            s = ((power_of_z(-k) - power_of_z(k)) * power_of_z(N // 4) / 2) % phi  # (z^k - z^-k) / (2i)
            r = {sympy.cos: lambda: c, sympy.sin: lambda: s, sympy.tan: lambda: s * inverse(c) % phi,
                 sympy.cot: lambda: c * inverse(s) % phi}[x.func]()
        elif x.is_Pow and x.exp.is_Rational and x.exp.q == 2 and x.base.is_Integer and x.base > 0:
            if N % (4 * int(x.base)):
                raise _OutOfScope
            r = power(square_root(int(x.base)), int(x.exp.p))
        else:
            raise _OutOfScope
        memo[x] = r
        return r

    try:
        r = image(e)
    except _OutOfScope:
        return None
    return r.is_zero()

class _OutOfScope(Exception):
    """A node that the exact zero test at hand does not cover."""


def _cyclotomic_order(e) -> int | None:
    """The N of a cyclotomic field Q(zeta_N) that holds e, for :func:`_cyclotomic_zero`, or None.

    N = lcm(4, 2b, 4m) over the angles ``pi a/b`` of e's trigonometric atoms and
    the integers m of its square roots ``m**(p/2)`` (``sqrt(m)`` lies in
    ``Q(zeta_4m)``); None when e has any other atom, or when ``phi(N)`` exceeds
    twice :data:`symclosure.limits.MAX_ALGEBRAIC_DEGREE` (N is never factored beyond
    ``2 MAX_ALGEBRAIC_DEGREE^2``, nor is an m beyond ``MAX_ALGEBRAIC_DEGREE^2``).
    """
    N, top = 4, 2 * limits.MAX_ALGEBRAIC_DEGREE**2
    stack = [e]
    while stack:
        x = stack.pop()
        if x.is_Rational or x is sympy.I:
            continue
        if x.is_Add or x.is_Mul or (x.is_Pow and x.exp.is_Integer):
            stack.extend(x.args)
            continue
        if x.is_Pow and x.exp.is_Rational and x.exp.q == 2 and x.base.is_Integer and 0 < x.base <= top // 2:
            N = lcm(N, 4 * int(x.base))
        else:
            q = interval.pi_multiple(x.args[0]) if isinstance(x, _TRIG) else None
            if q is None:
                return None
            N = lcm(N, 2 * q.denominator)
        if N > top:
            return None
    return N if int(sympy.totient(N)) <= 2 * limits.MAX_ALGEBRAIC_DEGREE else None


class _Height:
    """``e = A / d`` with A an algebraic integer whose conjugates all have modulus <= U, and 0 < d <= dbound.

    ``U`` and ``dbound`` are Arb upper bounds; ``d`` is the exact integer when it is known (else None).
    """

    __slots__ = ("U", "d", "dbound")

    def __init__(self, U, d, dbound=None):
        self.U = arb(U).upper()
        self.dbound = arb(d if dbound is None else dbound).upper()
        self.d = d if d is None or d.bit_length() <= MAX_ZERO_TEST_BITS else None  # a huge one: its bound only


def _height(e, D: int, memo: dict) -> _Height:
    """A height bound of the algebraic number e, in a field of degree <= D (:func:`_separation_bits`).

    Every rule keeps ``d e`` an algebraic integer and bounds all its conjugates
    (its images under the embeddings of the field):

    * ``p/q``: ``(|p|, q)``; ``cos(pi a/b) = (z + 1/z)/2`` and
      ``sin(pi a/b) = (z - 1/z)/(2i)`` with z a root of unity: ``(2, 2)``; ``I``: ``(1, 1)``;
    * a sum over a common denominator (the lcm when the denominators are known), a product term by term;
    * ``x^(1/q)`` for ``x = a/d``: ``(a d^(q-1))^(1/q) / d``, a root of ``t^q - a d^(q-1)``;
    * ``1/x`` for ``x = a/d`` (``a != 0``): ``d (N(a)/a) / N(a)`` with the norm ``N(a)`` a nonzero
      integer, ``|N(a)| <= U^D``, and ``N(a)/a`` (the product of the other conjugates) an algebraic
      integer with conjugates <= ``U^(D-1)``; tan and cot are sin/cos and cos/sin.
    """
    if e in memo:
        return memo[e]
    if e.is_Rational:
        h = _Height(abs(int(e.p)), int(e.q))
    elif e is sympy.I:
        h = _Height(1, 1)
    elif e.is_Add:
        parts = [_height(a, D, memo) for a in e.args]
        if all(p.d is not None for p in parts):
            d = lcm(*(p.d for p in parts))
            h = _Height(sum((p.U * (d // p.d) for p in parts), arb(0)), d)
        else:
            dbound = arb(1)
            for p in parts:
                dbound *= p.dbound
            h = _Height(sum((p.U * dbound / p.dbound for p in parts), arb(0)), None, dbound)
    elif e.is_Mul:
        U, d, dbound = arb(1), 1, arb(1)
        for a in e.args:
            p = _height(a, D, memo)
            U, dbound = U * p.U, dbound * p.dbound
            d = None if d is None or p.d is None else d * p.d
        h = _Height(U, d, dbound)
    elif e.is_Pow and e.exp.is_Rational:
        x = _height(e.base, D, memo)
        p, q = int(e.exp.p), int(e.exp.q)
        if q > 1:
            x = _Height((x.U * x.dbound ** (q - 1)).root(q), x.d, x.dbound)
        if p < 0:
            u = max(x.U, arb(1))
            x, p = _Height(x.dbound * u ** (D - 1), None, u**D), -p
        exact = x.d is not None and x.d.bit_length() * p <= MAX_ZERO_TEST_BITS  # else only its bound (no huge int)
        h = _Height(x.U**p, x.d**p if exact else None, x.dbound**p)
    elif isinstance(e, (sympy.cos, sympy.sin)) and interval.pi_multiple(e.args[0]) is not None:
        h = _Height(2, 2)
    elif isinstance(e, (sympy.tan, sympy.cot)) and interval.pi_multiple(e.args[0]) is not None:
        s, c = sympy.sin(e.args[0], evaluate=False), sympy.cos(e.args[0], evaluate=False)
        h = _height(sympy.Mul(s, sympy.Pow(c, -1, evaluate=False), evaluate=False), D, memo)
    else:
        raise _OutOfScope
    memo[e] = h
    return h


def _separation_bits(e, D: int) -> int | None:
    """k such that the algebraic number e, if nonzero, has ``|e| > 2^-k``; None when e is not covered.

    Liouville's bound: with ``e = A/d`` (:func:`_height`), ``A != 0`` an algebraic
    integer of a field of degree ``<= D`` whose conjugates have modulus ``<= U``
    (``U >= 1``), the norm of A is a nonzero integer, so
    ``1 <= |A| U^(D-1)`` and ``|e| >= 1 / (d U^(D-1))``.
    """
    with interval.working_precision(64):
        try:
            h = _height(e, D, {})
        except _OutOfScope:
            return None
        u = max(h.U, arb(1))
        k = (h.dbound.log() + (D - 1) * u.log()) / arb(2).log()
        if not k.is_finite():  # pragma: no cover - the bounds are finite by construction
            return None
        return int(k.upper().ceil().unique_fmpz()) + 1


def _algebraic_sign(e) -> tuple[int | None, str]:
    """The proved sign of an algebraic number of degree <= MAX_ALGEBRAIC_DEGREE, or (None, why not).

    A cyclotomic number (:func:`_cyclotomic_zero`) is proved 0 or nonzero
    exactly (while its coefficients stay under MAX_ZERO_TEST_BITS bits). Any covered number (roots too) is then enclosed by Arb balls up to
    ``2 k + 64`` bits (k from :func:`_separation_bits`, at most
    :data:`MAX_ZERO_TEST_BITS`): a ball excluding 0 proves the sign, a finite
    ball within ``2^-k`` of 0 proves e = 0. A finite ball also proves e
    defined: Arb returns an indeterminate (non-finite) ball for a division by
    a ball containing 0 and for a root of a ball reaching 0 or below.
    """
    d = degree_bound(e)
    if d is None:
        return None, "transcendental"
    if d > limits.MAX_ALGEBRAIC_DEGREE:
        return None, f"algebraic of degree up to {d:,}, over symclosure.limits.MAX_ALGEBRAIC_DEGREE = " \
                     f"{limits.MAX_ALGEBRAIC_DEGREE}"
    N = _cyclotomic_order(e)
    zero = None if N is None else _cyclotomic_zero(e, N)  # None: not decided by the reduction
    if zero:
        return 0, ""
    nonzero = zero is False
    k = _separation_bits(e, d)
    why = "nonzero" if nonzero else f"algebraic of degree up to {d:,}"
    if k is not None and k > MAX_ZERO_TEST_BITS:
        why, k = (f"{why}; its separation bound 2^-{k:,} is beyond symclosure.exact.sign.MAX_ZERO_TEST_BITS = "
                  f"{MAX_ZERO_TEST_BITS:,}"), None
    top = max(interval.MAX_PRECISION, MAX_ZERO_TEST_BITS if nonzero else 0, 0 if k is None else 2 * k + 64)
    prec = interval.START_PRECISION if k is None else max(interval.START_PRECISION, k + 64)
    finite = False
    while prec <= top:
        try:
            b = interval.enclose(e, prec)
        except (UnsupportedEntryError, ValueError, ZeroDivisionError):
            return None, "its ball cannot be computed"
        if b.is_finite():
            finite = True
            if b > 0:
                return 1, ""
            if b < 0:
                return -1, ""
            if k is not None and not nonzero:
                with interval.working_precision(prec):
                    if b.abs_upper() < arb(2) ** (-k):
                        return 0, ""
        prec *= 2
    if not finite:
        why = f"{why}; no ball of it is finite up to {top:,} bits (a division by, or a root of, a number near 0)"
    return None, why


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
    if _expansion_terms(e) is None:  # its expansion would pass MAX_EXPANSION_TERMS: not proved
        return False
    atoms: dict = {}
    relations: list = []
    numerator = sympy.fraction(sympy.together(_polynomial_form(e, atoms, relations)))[0]
    if _expansion_terms(numerator) is None:  # together multiplied the denominators out
        return False
    numerator = sympy.expand(numerator)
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
    s, why = _algebraic_sign(e)
    if s is not None:
        return s
    if vanishes_identically(e):  # transcendental, or not decided above: only an exact cancellation proves 0
        return 0
    for prec in interval.precisions():
        s = _ball_sign(e, prec)
        if s is not None:
            return s
    raise SignUndecidable(
        f"{where or 'value'}: the sign of {clip(sympy.sstr(e))} cannot be proved: no ball up to "
        f"{interval.MAX_PRECISION} bits excludes 0 (it holds 0, or is not finite where the number may be undefined), "
        f"and it cannot be shown to be 0 ({why}); give the configuration where the functions take algebraic values"
    )


def is_zero(x, where: str = "") -> bool:
    """True when the exact number is proved 0, False when proved nonzero.

    Never a guess: raises :class:`SignUndecidable` when neither can be proved.

    >>> is_zero("sqrt(2)**2 - 2"), is_zero("2**(1/3) - 1")
    (True, False)
    """
    return sign(x, where) == 0
