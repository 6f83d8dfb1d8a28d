"""Irrational constraint matrices: exact verdicts for algebraic entries (eq. 36-38).

Three paths, tried in this order by :func:`certify_irrational`:

``scaled-to-rational``
    A positive scaling of rows and columns keeps every verdict (it maps the
    cone C onto itself up to a positive diagonal change of coordinates). If
    some ``diag(r) M diag(c)`` is rational (eq. 55 becomes
    ``[[0, 1, 0], [-1, -1, 0], [1, -1, 0]]``), the rational solver decides it
    and the certificate is mapped back: ``w = c * w'``, ``lambda = r * lambda'``.
    The scaling is found on a spanning forest of the nonzero pattern; when
    one exists, this one does.

``algebraic``
    Every entry is a real algebraic number built from rationals, ``+``,
    ``*``, ``/``, rational powers and trigonometric functions at rational
    multiples of pi. Strict claims (``M w > 0``, solved weights ``> 0``) are
    proved with Arb balls (:mod:`symclosure.exact.interval`); claims of equality
    (``lambda^T M = 0``, a vanishing minor) by an **exact zero test**: a
    nonzero algebraic number ``x = A / N`` (``A`` an algebraic integer, ``N``
    a positive integer) of degree at most ``D`` with all conjugates of ``A``
    at most ``U`` in modulus satisfies ``|x| >= 1 / (N U^(D-1))``, because
    the norm of ``A`` is a nonzero integer. So a ball around ``x`` narrower
    than that bound proves ``x = 0``. ``U``, ``N`` and ``D`` are bounded
    along the expression (the root-separation bounds of exact geometric
    computation); ``D`` is the degree of the field the entries generate,
    bounded by ``phi(n)/2`` for the trigonometric values (they lie in the
    real cyclotomic field of order n) times ``q`` for each ``q``-th root.
    No number field is ever constructed, so the degree-48 field of a 17
    degree rotation costs a few hundred bits of Arb precision, not minutes of
    polynomial arithmetic.

``interval``
    Some entry is transcendental (``cos(7/10)``) or of too high degree for
    the zero test: only the strict verdicts can be proved; otherwise the
    answer is :class:`~symclosure.core.certificate.Undecided`.

Floats only propose (HiGHS on the equilibrated float matrix, then cdd.gmp on
rational approximations of M at increasing precision); every claim is then
proved on M itself. No float rank gates a proof: the form-closed proof is
tried whenever every row is an equality (its ball solve proves ``M_B``
nonsingular), and the rank of the equality rows is proved by exact minors
(:func:`exact_rank_minor`), so the verdict does not depend on the scale of
the rows and columns.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from functools import lru_cache

import numpy as np
import sympy
from flint import arb, arb_mat

from symclosure import limits
from symclosure.errors import LimitError, NotAlgebraicError
from symclosure.core.propose import pivot_rows, propose_split
from symclosure.core.rational import exact_split, rational_pieces
from symclosure.exact import interval
from symclosure.exact.linalg import primitive
from symclosure.core.certificate import Certificate, Certification, FreeCone, Undecided, Verdict, unlimited_digits
from symclosure.exact.interval import pi_multiple, enclose, exact_ball, precisions, rational_approximation, working_precision

__all__ = [
    "MAX_ZERO_TEST_BITS",
    "MatrixInfo",
    "analyse",
    "certify_irrational",
    "equilibrate",
    "exact_rank_minor",
    "scale_to_rational",
    "sign_of_combination",
]

#: Zero tests needing more bits than this are "too slow": they are not attempted, and a claim
#: that needs one is reported as the reason of an :class:`~symclosure.core.certificate.Undecided`.
MAX_ZERO_TEST_BITS = 1 << 16

Entry = Fraction | sympy.Expr



class _Undecidable(Exception):
    pass


# --------------------------------------------------------------------------------------
# Degree and separation bounds


def _atoms(e, trig: set, radicals: set) -> None:
    """Collect what generates the field of ``e``; raise NotAlgebraicError when it is not algebraic."""
    if isinstance(e, (Fraction, int, sympy.Rational)):
        return
    if isinstance(e, (sympy.Add, sympy.Mul)):
        for a in e.args:
            _atoms(a, trig, radicals)
        return
    if isinstance(e, sympy.Pow):
        base, ex = e.args
        if isinstance(ex, sympy.Integer):
            _atoms(base, trig, radicals)
            return
        if isinstance(ex, sympy.Rational):
            if int(ex.q) == 2 and isinstance(base, sympy.Rational):
                # sqrt(m) lies in the real cyclotomic field of order 4 |m| (Gauss sums)
                m = abs(int(base.p) * int(base.q))
                trig.add(4 * m)
                return
            radicals.add((base, int(ex.q)))
            _atoms(base, trig, radicals)
            return
        raise NotAlgebraicError(str(e))
    if isinstance(e, (sympy.sin, sympy.cos, sympy.tan, sympy.cot)):
        q = pi_multiple(e.args[0])
        if q is None:
            raise NotAlgebraicError(str(e))
        if q.denominator > limits.MAX_PI_DENOMINATOR:
            raise LimitError(f"the angle of {_shown_expr(e)} has a denominator over the limit of "
                             f"{limits.MAX_PI_DENOMINATOR:,} (symclosure.limits.MAX_PI_DENOMINATOR)")
        trig.add((q / 2).denominator)  # cos(q pi) = cos(2 pi (q/2)) lies in Q(zeta_n)^+
        return
    raise NotAlgebraicError(str(e))


def _shown_expr(e) -> str:
    text = str(e)
    return text if len(text) <= 60 else text[:40] + f"... ({len(text)} characters)"


def field_degree(entries) -> int:
    """An upper bound on the degree over Q of the field generated by ``entries``.

    >>> field_degree([sympy.sqrt(3) / 2, Fraction(1, 2)])
    2
    >>> field_degree([sympy.cos(17 * sympy.pi / 180), sympy.sin(17 * sympy.pi / 180), sympy.sqrt(3)])
    48
    >>> field_degree([sympy.cbrt(2), sympy.Integer(2) ** sympy.Rational(5, 6)])  # both in Q(2^(1/6))
    6
    """
    trig, radicals = set(), set()
    for e in entries:
        _atoms(e, trig, radicals)
    degree = 1
    if trig:
        n = math.lcm(4, *trig)  # sines need i, i.e. 4 | n
        # phi(n) needs n's factors: past 64 bits (a 59-digit semiprime, say) factoring could take hours,
        # and a degree near n would need far more than MAX_ZERO_TEST_BITS: intervals only, no zero test.
        if n.bit_length() > 64:
            raise NotAlgebraicError(f"its angles' common denominator ~2^{n.bit_length()} is too large for "
                                    f"exact zero tests (more than MAX_ZERO_TEST_BITS = {MAX_ZERO_TEST_BITS} bits)")
        degree = int(sympy.totient(n)) // 2
    # Real q-th roots of one base generate the field of its lcm-th root (b^(1/q) = (b^(1/L))^(L/q)).
    roots: dict = {}
    for base, q in radicals:
        roots[base] = math.lcm(roots.get(base, 1), q)
    for q in roots.values():
        degree *= q
    return degree


def _up(x: arb) -> arb:
    return arb(x.upper())


#: Largest separation-bound integer (house powers, norms) built: 2^(4 MAX_ZERO_TEST_BITS). Past it no
#: zero test could finish anyway, and GMP would abort the process on the conversion ("overflow in mpz").
_HUGE_BITS = 4 * MAX_ZERO_TEST_BITS


def _int_up(x: arb) -> int:
    up = x.upper()
    if not up < arb(2) ** _HUGE_BITS:
        raise NotAlgebraicError(f"a separation bound above 2^{_HUGE_BITS} (4 MAX_ZERO_TEST_BITS): no exact zero "
                                "test can use it")
    return int(up.ceil().unique_fmpz())


@dataclass(frozen=True)
class Bound:
    """``x = A / N`` with ``A`` an algebraic integer whose conjugates are ``<= house``, ``0 < N <= den``."""

    house: arb
    den: int


def _inverse(b: Bound, D: int) -> Bound:
    # 1/x = N A' / Norm(A), A' = Norm(A)/A the product of the other conjugates.
    u = b.house if b.house > 1 else arb(1)
    return Bound(_up(b.den * u ** (D - 1)), max(1, _int_up(u**D)))


def _power(b: Bound, n: int, D: int) -> Bound:
    if n < 0:
        b, n = _inverse(b, D), -n
    return Bound(_up(b.house**n), b.den**n)


@lru_cache(maxsize=65536)
def bound(e, D: int) -> Bound:
    """Separation data of the algebraic number ``e`` in a field of degree ``<= D``.

    >>> b = bound(sympy.sqrt(3) / 2, 2)
    >>> b.den, b.house.upper() >= 1.7320508
    (2, True)
    """
    with working_precision(64):
        if isinstance(e, (Fraction, int)):
            e = sympy.Rational(Fraction(e).numerator, Fraction(e).denominator)
        if isinstance(e, sympy.Rational):
            return Bound(arb(abs(int(e.p))), int(e.q))
        if isinstance(e, sympy.Add):
            parts = [bound(a, D) for a in e.args]
            den = math.prod(p.den for p in parts)
            house = arb(0)
            for p in parts:
                house += p.house * (den // p.den)
            return Bound(_up(house), den)
        if isinstance(e, sympy.Mul):
            house, den = arb(1), 1
            for a in e.args:
                p = bound(a, D)
                house, den = house * p.house, den * p.den
            return Bound(_up(house), den)
        if isinstance(e, sympy.Pow):
            base, ex = e.args
            b = bound(base, D)
            if isinstance(ex, sympy.Integer):
                return _power(b, int(ex), D)
            if isinstance(ex, sympy.Rational):
                q = int(ex.q)
                # x^(1/q) = (A N^(q-1))^(1/q) / N, a root of a monic polynomial over the integers
                root = Bound(_up((b.house * b.den ** (q - 1)).root(q)), b.den)
                return _power(root, int(ex.p), D)
        if isinstance(e, (sympy.sin, sympy.cos)):
            return Bound(arb(2), 2)  # 2 cos(q pi) is an algebraic integer
        if isinstance(e, (sympy.tan, sympy.cot)):
            s, c = Bound(arb(2), 2), _inverse(Bound(arb(2), 2), D)
            return Bound(_up(s.house * c.house), s.den * c.den)
    raise NotAlgebraicError(str(e))


def _bits(house: arb, den: int, D: int) -> int:
    """``-log2`` of the separation bound ``1 / (den * house^(D-1))``, rounded up."""
    with working_precision(64):
        u = house if house > 1 else arb(1)
        return _int_up((arb(den).log() + (D - 1) * u.log()) / arb(2).log()) + 1


# --------------------------------------------------------------------------------------
# The matrix, its enclosures and its exact sign tests


@dataclass(frozen=True)
class MatrixInfo:
    """What is known about the entries of an irrational M.

    ``algebraic`` is True when every entry has separation bounds (exact zero
    tests possible); ``degree`` bounds the degree of the field they generate.
    """

    matrix: tuple[tuple[Entry, ...], ...]
    algebraic: bool
    degree: int | None
    why_not: str = ""

    @property
    def n(self) -> int:
        return len(self.matrix)

    @property
    def g(self) -> int:
        return len(self.matrix[0])

    def entry_bound(self, i: int, j: int) -> Bound:
        return bound(_sym(self.matrix[i][j]), self.degree)


def _sym(x):
    if isinstance(x, Fraction):
        return sympy.Rational(x.numerator, x.denominator)
    return x


def analyse(matrix) -> MatrixInfo:
    """Classify the entries of M: algebraic (with a degree bound) or not.

    >>> analyse([[Fraction(1), sympy.sqrt(2)]]).algebraic, analyse([[sympy.cos(Fraction(7, 10))]]).algebraic
    (True, False)
    """
    matrix = tuple(tuple(_sym(x) if not isinstance(x, Fraction) else x for x in row) for row in matrix)
    entries = [x for row in matrix for x in row if not isinstance(x, Fraction)]
    try:
        D = field_degree(entries)
        for i, row in enumerate(matrix):
            for j, x in enumerate(row):
                bound(_sym(x), D)
    except NotAlgebraicError as exc:
        return MatrixInfo(matrix, False, None, f"the entry {exc} is not known to be algebraic")
    return MatrixInfo(matrix, True, D)


def _combination_bound(info: MatrixInfo, coeffs, entries) -> tuple[Bound, int]:
    """Bound of ``sum_k coeffs[k] * M[entries[k]]`` (rational coefficients)."""
    parts = []
    for c, (i, j) in zip(coeffs, entries):
        c = Fraction(c)
        if c == 0:
            continue
        b = info.entry_bound(i, j)
        parts.append(Bound(b.house * abs(c.numerator), b.den * c.denominator))
    if not parts:
        return Bound(arb(0), 1), 0
    with working_precision(64):
        den = math.prod(p.den for p in parts)
        house = arb(0)
        for p in parts:
            house += p.house * (den // p.den)
    return Bound(_up(house), den), len(parts)


def _sign_loop(evaluate, zero_bits: int | None, limit: int) -> int:
    """Sign of an exact number from its enclosures; 0 proved by the separation bound."""
    top = limit if zero_bits is None else max(limit, 2 * zero_bits + 128)
    top = min(top, MAX_ZERO_TEST_BITS * 4)
    for prec in precisions(top):
        x = evaluate(prec)
        if x > 0:
            return 1
        if x < 0:
            return -1
        if zero_bits is not None and x.is_finite():
            with working_precision(prec):
                if x.abs_upper() < arb(2) ** (-zero_bits):
                    return 0
    raise _Undecidable(f"sign not determined at {top} bits")


def sign_of_combination(info: MatrixInfo, coeffs, entries, exact: bool = True) -> int:
    """Sign of ``sum_k coeffs[k] * M[i_k][j_k]`` for rational coefficients, proved.

    With ``exact`` (and algebraic entries) a zero is proved by the separation
    bound; otherwise only a nonzero sign can be found (or ``_Undecidable``).

    >>> info = analyse([[sympy.sqrt(3) / 2, Fraction(-1, 2)], [Fraction(0), sympy.sqrt(3)]])
    >>> sign_of_combination(info, [2, -1], [(0, 0), (1, 1)]), sign_of_combination(info, [1, 1], [(0, 0), (0, 1)])
    (0, 1)
    """
    zero_bits = None
    if exact and info.algebraic:
        b, k = _combination_bound(info, coeffs, entries)
        if k == 0:
            return 0
        zero_bits = _bits(b.house, b.den, info.degree)
        if zero_bits > MAX_ZERO_TEST_BITS:
            zero_bits = None

    def evaluate(prec):
        with working_precision(prec):
            s = arb(0)
            for c, (i, j) in zip(coeffs, entries):
                if c != 0:
                    s += exact_ball(c) * enclose(info.matrix[i][j], prec)
            return s

    try:
        return _sign_loop(evaluate, zero_bits, interval.MAX_PRECISION)
    except _Undecidable:
        if exact and info.algebraic and zero_bits is None:
            raise _Undecidable(
                f"the exact zero test of a combination of entries needs more than MAX_ZERO_TEST_BITS = "
                f"{MAX_ZERO_TEST_BITS} bits"
            ) from None
        raise


def _minor_is_zero(info: MatrixInfo, rows, cols) -> bool:
    """Exact test: is the minor ``det M[rows, cols]`` zero? (Hadamard bound on conjugates.)"""
    D = info.degree
    with working_precision(64):
        den_total, house_total = 1, arb(1)
        for i in rows:
            bs = [info.entry_bound(i, j) for j in cols]
            L = math.prod(b.den for b in bs)
            s = arb(0)
            for b in bs:
                s += (b.house * (L // b.den)) ** 2
            house_total *= s.sqrt()
            den_total *= L
        zero_bits = _bits(_up(house_total), den_total, D)
    too_costly = zero_bits > MAX_ZERO_TEST_BITS

    def evaluate(prec):
        with working_precision(prec):
            A = arb_mat(len(rows), len(cols), [enclose(info.matrix[i][j], prec) for i in rows for j in cols])
            return A.det()

    try:  # a nonzero minor is proved by its ball alone; a zero one needs the affordable zero test
        return _sign_loop(evaluate, None if too_costly else zero_bits, interval.MAX_PRECISION) == 0
    except _Undecidable:
        if too_costly:
            raise _Undecidable(
                f"the exact zero test of the minor on rows {list(rows)}, columns {list(cols)} needs {zero_bits} "
                f"bits, more than the limit MAX_ZERO_TEST_BITS = {MAX_ZERO_TEST_BITS}"
            ) from None
        raise


# --------------------------------------------------------------------------------------
# Scaled to rational


def _exact_rational(e, info_degree: int | None) -> Fraction | None:
    """The rational value of ``e`` when it is provably rational, else None."""
    if isinstance(e, sympy.Rational):
        return Fraction(int(e.p), int(e.q))
    if info_degree is None:
        return None
    try:
        bound(e, info_degree)
    except NotAlgebraicError:
        return None
    guess = rational_approximation(enclose(e, 256)).limit_denominator(10**12)
    diff = e - sympy.Rational(guess.numerator, guess.denominator)
    if isinstance(diff, sympy.Rational):
        return guess if diff == 0 else None
    try:
        db = bound(diff, info_degree)
    except NotAlgebraicError:
        return None
    bits = _bits(db.house, db.den, info_degree)
    if bits > MAX_ZERO_TEST_BITS:
        return None
    try:
        zero = _sign_loop(lambda p: enclose(diff, p), bits, interval.MAX_PRECISION) == 0
    except _Undecidable:
        return None
    return guess if zero else None


def _entry_sign(info: MatrixInfo, i: int, j: int) -> int:
    x = info.matrix[i][j]
    if isinstance(x, Fraction):
        return (x > 0) - (x < 0)
    return sign_of_combination(info, [1], [(i, j)])


def scale_to_rational(info: MatrixInfo):
    """Positive ``r``, ``c`` (sympy numbers) with ``diag(r) M diag(c)`` rational, or None.

    >>> s3 = sympy.sqrt(3) / 2
    >>> r, c, M = scale_to_rational(analyse([[0, 1, 0], [-s3, Fraction(-1, 2), 0], [s3, Fraction(-1, 2), 0]]))
    >>> [[str(x) for x in row] for row in M]
    [['0', '1', '0'], ['-1', '-1', '0'], ['1', '-1', '0']]
    >>> r, c
    ((1, 2, 2), (sqrt(3)/3, 1, 1))
    """
    n, g = info.n, info.g
    try:
        signs = {(i, j): _entry_sign(info, i, j) for i in range(n) for j in range(g)}
    except _Undecidable:
        return None
    r: list = [None] * n
    c: list = [None] * g
    for start in range(n):
        if r[start] is not None:
            continue
        r[start] = sympy.Integer(1)
        todo = [("r", start)]
        while todo:
            kind, k = todo.pop()
            if kind == "r":
                for j in range(g):
                    if signs[k, j] and c[j] is None:
                        m = _sym(info.matrix[k][j])
                        c[j] = 1 / (r[k] * (m if signs[k, j] > 0 else -m))
                        todo.append(("c", j))
            else:
                for i in range(n):
                    if signs[i, k] and r[i] is None:
                        m = _sym(info.matrix[i][k])
                        r[i] = 1 / (c[k] * (m if signs[i, k] > 0 else -m))
                        todo.append(("r", i))
    c = [sympy.Integer(1) if x is None else x for x in c]
    scaled = []
    for i in range(n):
        row = []
        for j in range(g):
            if not signs[i, j]:
                row.append(Fraction(0))
                continue
            q = _exact_rational(r[i] * _sym(info.matrix[i][j]) * c[j], info.degree)
            if q is None:
                return None
            row.append(q)
        scaled.append(tuple(row))
    return tuple(r), tuple(c), tuple(scaled)


def _normalise(v):
    """Divide an exact vector by the absolute value of its first nonzero entry; rational -> primitive."""
    if v is None:
        return None
    v = [_sym(x) for x in v]
    first = next((x for x in v if x != 0), None)
    if first is None:
        return tuple(Fraction(0) for _ in v)
    s = sympy.Abs(first)
    v = [x / s for x in v]
    if all(isinstance(x, sympy.Rational) for x in v):
        return primitive([Fraction(int(x.p), int(x.q)) for x in v])
    return tuple(Fraction(int(x.p), int(x.q)) if isinstance(x, sympy.Rational) else x for x in v)


def _scaled_certification(info, scaling, columns, rows, method):
    r, c, M1 = scaling
    verdict, E, weights, motion, basis_rows, free_cone, used = rational_pieces(M1, info.g, method)

    def cols(v):
        return None if v is None else _normalise([c[j] * _sym(x) for j, x in enumerate(v)])

    lam = None if weights is None else _normalise([r[i] * _sym(x) for i, x in enumerate(weights)])
    cone = None
    if free_cone is not None:
        cone = FreeCone(lineality=tuple(cols(v) for v in free_cone.lineality), rays=tuple(cols(v) for v in free_cone.rays))
    notes = (
        "rows scaled by r = (" + ", ".join(map(str, r)) + "), columns by c = (" + ", ".join(map(str, c)) + ")",
        "scaled matrix diag(r) M diag(c), by rows: " + "; ".join("(" + ", ".join(map(str, row)) + ")" for row in M1),
    )
    return Certification(
        verdict=verdict,
        matrix=info.matrix,
        certificate=Certificate(motion=cols(motion), weights=lam, basis_rows=basis_rows),
        equality_rows=tuple(sorted(E)),
        free_cone=cone,
        columns=columns,
        rows=rows,
        method=f"positive scaling to a rational matrix; {used}",
        path="scaled-to-rational",
        notes=notes,
        scaling=(tuple(str(x) for x in r), tuple(str(x) for x in c)),
    )


# --------------------------------------------------------------------------------------
# Proposals


@dataclass(frozen=True)
class _Proposal:
    equalities: frozenset
    weights: tuple  # rational, >= 0
    motion: tuple  # rational
    source: str


def _float_entry(x) -> float:
    """The nearest float to ``x`` (raising Arb's precision through cancellation): a proposal aid."""
    for prec in (64, 256, 1024):
        ball = enclose(x, prec)
        with working_precision(prec):
            if not ball.mid().is_zero() and ball.rad() < abs(ball.mid()) * arb(2) ** -60:
                break
    return float(ball.mid())


def _float_matrix(info: MatrixInfo) -> np.ndarray:
    return np.array([[_float_entry(x) for x in row] for row in info.matrix])


def _power_of_two(x: np.ndarray) -> np.ndarray:
    return np.exp2(np.round(np.log2(x)))


def equilibrate(A: np.ndarray, sweeps: int = 12) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Power-of-two ``r``, ``c`` with every row and column of ``diag(r) A diag(c)`` of size about 1.

    Ruiz's iteration (square roots of the row and column maxima), rounded to
    powers of two so that the scaled matrix is exact in floats and the factors
    map a certificate back exactly. Rows and columns that differ by 10^10 in
    scale otherwise mislead every float tolerance (rank, pivots, rounding).
    Only proposals are ever computed from it.

    >>> As, r, c = equilibrate(np.array([[1.0, 0.0], [-1.0, 7e-11], [-1.0, -7e-11]]))
    >>> [round(float(x), 2) for x in np.max(np.abs(As), axis=0)], np.log2(c).tolist(), np.log2(r).tolist()
    ([1.0, 0.6], [0.0, 33.0], [0.0, 0.0, 0.0])
    """
    n, g = A.shape
    r, c = np.ones(n), np.ones(g)
    for _ in range(sweeps):
        As = A * r[:, None] * c[None, :]
        row = np.max(np.abs(As), axis=1) if g else np.ones(n)
        row[row == 0] = 1
        r = r / _power_of_two(np.sqrt(row))
        As = A * r[:, None] * c[None, :]
        col = np.max(np.abs(As), axis=0) if n else np.ones(g)
        col[col == 0] = 1
        c = c / _power_of_two(np.sqrt(col))
    return A * r[:, None] * c[None, :], r, c


def _round_vector(v: np.ndarray, scale=None) -> tuple[Fraction, ...]:
    """Short rationals near ``v`` (relative to its largest entry), times the exact ``scale``.

    Like ``closure._round`` (kept separate: closure is the rational path's
    module); ``scale`` is a vector of powers of two from :func:`equilibrate`.
    """
    size = float(np.max(np.abs(v))) if len(v) else 0.0
    if not np.isfinite(size) or size == 0:
        return tuple(Fraction(0) for _ in v)
    out = [Fraction(float(x / size)).limit_denominator(1 << 24) for x in v]
    if scale is not None:
        out = [x * Fraction(float(s)) for x, s in zip(out, scale)]
    return tuple(out)


def _float_proposal(info: MatrixInfo, A: np.ndarray):
    As, r, c = equilibrate(A)
    p = propose_split(As)
    if p is None:
        return None
    # As = R A C: a motion w' of As is C^-1 w for A (w = C w'), weights lambda = R lambda'.
    w = _round_vector(p.motion, c)
    lam = np.where(np.isin(np.arange(len(A)), list(p.equalities)), np.maximum(p.weights, 0), 0.0)
    return _Proposal(p.equalities, _round_vector(lam, r), w, "float proposal (HiGHS)")


def _rational_proposal(info: MatrixInfo, prec: int):
    approx = tuple(tuple(rational_approximation(enclose(x, prec)) for x in row) for row in info.matrix)
    try:
        with unlimited_digits():
            E, weights, motion = exact_split(approx, info.g)
    except (ArithmeticError, ValueError):
        return None
    zero = tuple(Fraction(0) for _ in range(info.n))
    return _Proposal(
        frozenset(E), weights if weights is not None else zero,
        motion if motion is not None else tuple(Fraction(0) for _ in range(info.g)),
        f"exact LP (cdd.gmp) on a {prec}-bit rational approximation",
    )


def _proposals(info: MatrixInfo, method: str):
    A = _float_matrix(info)
    if method == "auto":
        p = _float_proposal(info, A)
        if p is not None:
            yield p
    for prec in (128, 512, 2048):
        p = _rational_proposal(info, prec)
        if p is not None:
            yield p


# --------------------------------------------------------------------------------------
# Proofs on M itself


def _pivots(A: np.ndarray, k: int) -> list[int]:
    """k well-conditioned row indices of A (column-pivoted QR of the equilibrated A^T): a proposal only."""
    if k == 0:
        return []
    return sorted(pivot_rows(equilibrate(A)[0], k))


def _rank_proposal(A: np.ndarray) -> int:
    """A guess at the rank of A from the singular values of the equilibrated A: a proposal only."""
    if A.size == 0:
        return 0
    s = np.linalg.svd(equilibrate(A)[0], compute_uv=False)
    return int(np.sum(s > 1e-9 * s[0])) if s[0] > 0 else 0


def exact_rank_minor(info: MatrixInfo, E, A: np.ndarray) -> tuple[list[int], list[int]]:
    """Rows ``B`` of ``E`` and columns ``J`` with ``rank M_E = |B|``, proved exactly.

    ``det M[B, J] != 0`` is proved by a ball and every bordered minor
    ``M[B + i, J + c]`` is proved zero by the exact zero test, so by the
    bordering theorem the rank of ``M_E`` is ``|B|``. The float rank and
    pivots (on the equilibrated matrix) only propose the start: a zero start
    minor shrinks it, a nonzero bordered minor grows it. Raises
    ``_Undecidable`` when a zero test is too costly.

    >>> info = analyse([[Fraction(1), Fraction(0)], [Fraction(-1), sympy.sqrt(2) - Fraction(14142135623, 10**10)]])
    >>> exact_rank_minor(info, [0, 1], _float_matrix(info))
    ([0, 1], [0, 1])
    """
    E = list(E)
    AE = A[E]
    r = min(_rank_proposal(AE), len(E), info.g)
    while r > 0:
        B = [E[k] for k in _pivots(AE, r)]
        J = _pivots(A[B].T, r)
        if not _minor_is_zero(info, B, J):
            break
        r -= 1
    else:
        B, J = [], []
    grown = True
    while grown:
        grown = False
        for i in E:
            if i in B:
                continue
            for c in range(info.g):
                if c not in J and not _minor_is_zero(info, sorted(B + [i]), sorted(J + [c])):
                    B, J, grown = sorted(B + [i]), sorted(J + [c]), True
                    break
            if grown:
                break
    return B, J


def _strict(claims, limit=interval.MAX_PRECISION):
    """Run ``claims(prec) -> True | False | None`` at rising precision; (result, precision)."""
    for prec in precisions(limit):
        res = claims(prec)
        if res is not None:
            return res, prec
    return None, limit


class _Result:
    def __init__(self, **kw):
        self.__dict__.update(kw)


def _products(info, w, rows_, prec):
    """Balls of (M w)_i for rational or ball w."""
    out = []
    with working_precision(prec):
        for i in rows_:
            s = arb(0)
            for j, x in enumerate(w):
                if x is None:
                    continue
                wx = x if isinstance(x, arb) else exact_ball(x)
                s += enclose(info.matrix[i][j], prec) * wx
            out.append(s)
    return out


def _prove_not_form_closed(info, w, why):
    if all(x == 0 for x in w):
        why.append("a proposal gave a zero motion")
        return None
    # Prefer a short rational motion: the same direction with small denominators.
    scale = max(abs(x) for x in w)
    for limit in (16, 256, 1 << 16):
        short = tuple((x / scale).limit_denominator(limit) for x in w)
        if short == tuple(w):
            break
        res = _prove_motion(info, short, limit=256)
        if res is not None:
            return res
    res = _prove_motion(info, w)
    if res is None:
        why.append(f"a proposed motion w is not proved to give M w > 0 at {interval.MAX_PRECISION} bits")
    return res


def _prove_motion(info, w, limit=interval.MAX_PRECISION):
    if all(x == 0 for x in w):
        return None

    def claims(prec):
        Mw = _products(info, w, range(info.n), prec)
        if any(v < 0 or v == 0 for v in Mw):
            return False
        return True if all(v > 0 for v in Mw) else None

    ok, prec = _strict(claims, limit)
    return _Result(verdict=Verdict.NOT_FORM_CLOSED, motion=tuple(w), weights=None, basis_rows=None,
                   pivot_columns=None, equality_rows=(), free_cone=None, precision=prec) if ok else None


def _solve_weights(info, B, J, lam_rest, prec):
    """Balls of lambda_B with lambda_B^T M[B, J] = -sum_{i not in B} lam_rest_i M[i, J]."""
    with working_precision(prec):
        rowsB = [[enclose(info.matrix[i][j], prec) for j in J] for i in B]
        rhs = []
        for j in J:
            s = arb(0)
            for i, x in lam_rest.items():
                if x != 0:
                    s -= exact_ball(x) * enclose(info.matrix[i][j], prec)
            rhs.append(s)
    return interval.solve_transposed(rowsB, rhs, prec)


def _solve_motion(info, B, J, F, wF, prec):
    """Balls of w_J with M[B, J] w_J = -M[B, F] w_F."""
    with working_precision(prec):
        cols = [[enclose(info.matrix[i][j], prec) for i in B] for j in J]  # rows of M[B,J]^T
        rhs = []
        for i in B:
            s = arb(0)
            for j, x in zip(F, wF):
                if x != 0:
                    s -= exact_ball(x) * enclose(info.matrix[i][j], prec)
            rhs.append(s)
    return interval.solve_transposed(cols, rhs, prec)


def _prove_form_closed(info, A, lam_guess, why):
    """Eq. 37 by a ball solve: no rank test gates it, the solve itself proves M_B nonsingular."""
    n, g = info.n, info.g
    if n < g:
        why.append(f"fewer rows ({n}) than columns ({g}): rank M < g, so not form-closed")
        return None
    B = _pivots(A, g)
    N = [i for i in range(n) if i not in B]
    if any(lam_guess[i] <= 0 for i in N):
        why.append("a form-closed proposal has a weight that is not positive")
        return None
    lam_rest = {i: lam_guess[i] for i in N}
    state = {"singular": True}

    def claims(prec):
        sol = _solve_weights(info, B, list(range(g)), lam_rest, prec)
        if sol is None:
            return None
        state["singular"] = False
        if any(v < 0 for v in sol):
            return False
        return True if all(v > 0 for v in sol) else None

    ok, prec = _strict(claims)
    if not ok:
        if state["singular"]:
            why.append(f"M on the basis rows {B} is not proved nonsingular at {interval.MAX_PRECISION} bits")
        elif ok is False:
            why.append(f"the proposed weights solved on the basis rows {B} are negative somewhere (proposal refuted)")
        else:
            why.append(f"the weights solved on the basis rows {B} are not proved > 0 at {interval.MAX_PRECISION} bits")
        return None
    weights = tuple(None if i in B else lam_guess[i] for i in range(n))
    # Exact rational weights when all entries are algebraic and the guess is exact.
    if info.algebraic and all(x > 0 for x in lam_guess) and _left_zero(info, lam_guess, range(n)):
        weights = tuple(lam_guess)
    return _Result(verdict=Verdict.FORM_CLOSED, motion=None, weights=weights, basis_rows=tuple(B),
                   pivot_columns=None, equality_rows=tuple(range(n)), free_cone=None, precision=prec)


def _left_zero(info, lam, support) -> bool:
    try:
        return all(
            sign_of_combination(info, [lam[i] for i in support], [(i, j) for i in support]) == 0
            for j in range(info.g)
        )
    except _Undecidable:
        return False


def _right_zero(info, w, rows_) -> bool:
    try:
        return all(sign_of_combination(info, list(w), [(i, j) for j in range(info.g)]) == 0 for i in rows_)
    except _Undecidable:
        return False


def _positive_rows(info, w, rows_) -> bool:
    try:
        return all(sign_of_combination(info, list(w), [(i, j) for j in range(info.g)]) > 0 for i in rows_)
    except _Undecidable:
        return False


def _recognise(balls) -> tuple[Fraction, ...]:
    return tuple(rational_approximation(b).limit_denominator(10**6) for b in balls)


def _completed(info, B, J, F, wF, g, prec):
    """The motion with free part w_F and w_J left to the verifier (None), and the same with w_J
    recognised as short rationals from its balls (M[B, J] w_J = -M[B, F] w_F), to be checked."""
    implicit = [None] * g
    for j, x in zip(F, wF):
        implicit[j] = x
    explicit = list(implicit)
    for j, x in zip(J, _recognise(_solve_motion(info, B, J, F, wF, prec))):
        explicit[j] = x
    return implicit, explicit


def _prove_undetermined(info, A, prop, why):
    n, g = info.n, info.g
    E = sorted(prop.equalities)
    rest = [i for i in range(n) if i not in prop.equalities]
    try:
        B, J = exact_rank_minor(info, E, A)  # rank M_E = |B|, proved exactly
    except _Undecidable as exc:
        why.append(f"the rank of the proposed equality rows is not proved: {exc}")
        return None
    F = [j for j in range(g) if j not in J]
    if not F:
        why.append("the proposed equality rows have rank g: no nonzero motion vanishes on them")
        return None
    lam = prop.weights
    if any(lam[i] <= 0 for i in E) or any(lam[i] != 0 for i in rest):
        why.append("an undetermined proposal has weights that are not positive exactly on its equality rows")
        return None
    lam_rest = {i: lam[i] for i in E if i not in B}
    if rest:
        wF = [prop.motion[j] for j in F]
        if all(x == 0 for x in wF):
            why.append("an undetermined proposal has a zero free part of the motion")
            return None
    else:
        wF = [Fraction(int(j == F[0])) for j in F]

    def claims(prec):
        lb = _solve_weights(info, B, J, lam_rest, prec)
        wJ = _solve_motion(info, B, J, F, wF, prec)
        if lb is None or wJ is None:
            return None
        if any(v < 0 for v in lb):
            return False
        w = [None] * g
        for j, x in zip(J, wJ):
            w[j] = x
        for j, x in zip(F, wF):
            w[j] = x
        strict = _products(info, w, rest, prec)
        if any(v < 0 for v in strict):
            return False
        return True if all(v > 0 for v in lb) and all(v > 0 for v in strict) else None

    ok, prec = _strict(claims)
    if not ok:
        why.append(
            "the proposed undetermined certificate (solved weights > 0, M w > 0 off the equality rows) is "
            + ("refuted on M" if ok is False else f"not proved at {interval.MAX_PRECISION} bits")
        )
        return None
    weights = tuple(None if i in B else lam[i] for i in range(n))
    if _left_zero(info, lam, E):
        weights = tuple(lam)
    motion, explicit = _completed(info, B, J, F, wF, g, prec)
    if _right_zero(info, explicit, E) and _positive_rows(info, explicit, rest):
        motion = explicit
    free_cone = None
    if not rest:  # C = ker M: one line per free column
        lines = []
        for f in F:
            v, guess = _completed(info, B, J, F, [Fraction(int(j == f)) for j in F], g, prec)
            lines.append(tuple(guess) if _right_zero(info, guess, range(n)) else tuple(v))
        free_cone = FreeCone(lineality=tuple(lines), rays=())
    return _Result(verdict=Verdict.UNDETERMINED, motion=tuple(motion), weights=weights, basis_rows=tuple(B),
                   pivot_columns=tuple(J), equality_rows=tuple(E), free_cone=free_cone, precision=prec)


def _approximations(info, res) -> tuple[str, ...]:
    """Readable decimal enclosures of the solved (implicit) certificate entries."""
    notes = []
    prec = res.precision
    if res.weights is not None and any(x is None for x in res.weights):
        B = [i for i, x in enumerate(res.weights) if x is None]
        J = list(res.pivot_columns) if res.pivot_columns else list(range(info.g))
        rest = {i: x for i, x in enumerate(res.weights) if x is not None}
        sol = _solve_weights(info, B, J, rest, prec)
        notes.append("solved weights: " + ", ".join(f"lambda_{i} = {v.str(10, radius=False)}" for i, v in zip(B, sol)))
    if res.motion is not None and any(x is None for x in res.motion):
        J = [j for j, x in enumerate(res.motion) if x is None]
        F = [j for j, x in enumerate(res.motion) if x is not None]
        sol = _solve_motion(info, list(res.basis_rows), J, F, [res.motion[j] for j in F], prec)
        notes.append("solved motion: " + ", ".join(f"w[{j}] = {v.str(10, radius=False)}" for j, v in zip(J, sol)))
    return tuple(notes)


def certify_irrational(matrix, columns, rows, method: str = "auto"):
    """Decide first-order form-closure of an irrational M (see the module docstring).

    Returns a :class:`~symclosure.core.certificate.Certification` (path
    ``scaled-to-rational``, ``algebraic`` or ``interval``) or an
    :class:`~symclosure.core.certificate.Undecided` answer; the caller
    (:func:`symclosure.certify`) runs the independent checker.
    """
    info = analyse(matrix)
    scaling = scale_to_rational(info)
    if scaling is not None:
        from symclosure.verify.irrational import check_irrational_report

        result = _scaled_certification(info, scaling, columns, rows, method)
        # With transcendental scale factors the mapped certificate rests on symbolic
        # cancellation; if that cannot be shown, decide on M itself instead.
        if info.algebraic or check_irrational_report([[str(x) for x in r] for r in info.matrix], result.to_json()).ok:
            return result
    path = "algebraic" if info.algebraic else "interval"
    A = _float_matrix(info)
    suggestions, why = [], []
    for prop in _proposals(info, method):
        res = None
        if not prop.equalities:
            res = _prove_not_form_closed(info, prop.motion, why)
        else:
            if len(prop.equalities) == info.n:  # always tried: its ball solve proves rank M = g
                res = _prove_form_closed(info, A, prop.weights, why)
            if res is None and info.algebraic:
                res = _prove_undetermined(info, A, prop, why)
            elif res is None:
                suggestions.append(prop)
        if res is not None:
            return Certification(
                verdict=res.verdict,
                matrix=info.matrix,
                certificate=Certificate(motion=res.motion, weights=res.weights, basis_rows=res.basis_rows,
                                        pivot_columns=res.pivot_columns),
                equality_rows=res.equality_rows,
                free_cone=res.free_cone,
                columns=columns,
                rows=rows,
                method=f"{prop.source}; proved on M by ball arithmetic"
                + (" and exact zero tests (separation bound)" if info.algebraic else ""),
                path=path,
                precision=res.precision,
                notes=_approximations(info, res),
            )
    reason, needs = _undecided_reason(info, rows, suggestions, why)
    return Undecided(reason=reason, needs=needs, precision=interval.MAX_PRECISION, matrix=info.matrix,
                     columns=columns, rows=rows, path=path)


def _undecided_reason(info, rows, suggestions, why) -> tuple[str, str]:
    """The real reason no verdict was proved, and what would decide (for :class:`Undecided`)."""
    failures = "; ".join(dict.fromkeys(why)) or "neither the float nor the exact-LP proposal gave a certificate"
    if not info.algebraic:
        if suggestions:
            names = ", ".join(rows[i] for i in sorted(suggestions[-1].equalities))
            reason = (
                f"the proposals find constraints that vanish on every feasible motion ({names}): M is, or is "
                f"within 2^-{interval.MAX_PRECISION} of, a degenerate (undetermined, eq. 38) matrix, and ball "
                f"arithmetic can prove only strict verdicts; {info.why_not}"
            )
        else:
            reason = f"no strict certificate could be proved by ball arithmetic ({failures}); {info.why_not}"
        needs = (
            "exact algebraic entries (angles as rational multiples of pi, e.g. cos(pi/6) rather than cos(0.5236); "
            "radicals rather than decimals) so that equalities can be proved exactly, or the exact relation "
            "between the rows"
        )
        return reason, needs
    reason = f"the entries are exact algebraic numbers (field degree <= {info.degree}), but {failures}"
    if "MAX_ZERO_TEST_BITS" in failures:
        needs = (
            f"exact zero tests within MAX_ZERO_TEST_BITS = {MAX_ZERO_TEST_BITS} bits: entries generating a field of "
            f"lower degree (now <= {info.degree}) or with smaller numerators and denominators"
        )
    elif f"{interval.MAX_PRECISION} bits" in failures:
        needs = (
            f"more than {interval.MAX_PRECISION} bits of ball arithmetic: a claim of the proposed certificate is "
            f"within 2^-{interval.MAX_PRECISION} of 0"
        )
    else:
        needs = "a better proposal than the solver found (the proposals were refuted on M); please report the matrix"
    return reason, needs
