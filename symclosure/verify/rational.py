"""The independent checker: re-verifies a verdict from its certificate alone.

It shares no code with the solver. It reads the JSON form of a report (exact
numbers as strings) with its own parser, clears denominators row by row (a
positive row factor changes neither the sign of ``M v`` nor whether
``lambda^T M = 0``), and checks with FLINT's exact integer matrices
(``flint.fmpz_mat``) the claims of DESIGN.md:

* ``not-form-closed``: ``M motion > 0`` in every row (eq. 36);
* ``form-closed``: ``weights > 0``, ``weights^T M = 0`` and the ``basis_rows``
  submatrix is ``g x g`` and nonsingular, so C = {0} (eq. 37);
* ``undetermined``: ``weights >= 0``, nonzero, ``weights^T M = 0`` (no strict
  motion, by Gordan's theorem), ``motion != 0`` with ``M motion >= 0`` (eq. 38).
  The equality rows are proved too: they are the support of the weights, and
  the motion is strict on every other row. The free cone's lineality basis is
  checked to span ker M exactly, and every ray to lie in C.

A rank is only ever used as a lower bound (``rank >= k``): a rank modulo a prime
never exceeds the rank over Q, so a large one proves it; otherwise FLINT's exact
``fmpz_mat.rank`` decides.

What it does not prove: that the list of extreme rays is complete (that rests
on cddlib's double description).

>>> M = [["1", "-1", "0"], ["-1", "0", "1"], ["0", "1", "-1"]]
>>> report = {"verdict": "undetermined", "g": 3, "constraints": 3,
...           "certificate": {"motion": ["1", "1", "1"], "weights": ["1", "1", "1"], "basis_rows": None},
...           "equality_rows": [0, 1, 2],
...           "free_cone": {"lineality": [["1", "1", "1"]], "rays": []}}
>>> check_report(M, report).ok
True
>>> report["certificate"]["weights"] = ["1", "1", "0"]
>>> check_report(M, report).problems[0]
'weights^T M is not zero (column 1: -1)'
"""

from __future__ import annotations

import operator
import re
import sys
from decimal import Decimal
from fractions import Fraction

from symclosure.verify.fields import check_fields
from symclosure.verify.inputs import MAX_ENTRY_CHARS, echo
# The module header and limits mirror verify/irrational.py on purpose: each checker stands alone.
from symclosure.verify.result import CheckResult

__all__ = ["CheckResult", "MAX_CLEARED_BITS", "check_report"]

VERDICTS = ("not-form-closed", "form-closed", "undetermined")
PATHS = ("rational", "scaled-to-rational", "algebraic", "interval")


class _Fail(Exception):
    pass


_TOKEN = re.compile(r"\s*[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?(\s*/\s*[+-]?\d+)?\s*")
_LONG_INT = re.compile(r"\s*([+-]?)([0-9]+)\s*")
_SHORT = 1000  # digits that int() reads at once; FLINT reads longer ones (CPython's int(str) is quadratic)
MAX_EXPONENT = 10_000  # a decimal exponent beyond this is refused, not expanded
#: Most bits the checker spends on clearing denominators: the sum over the rows of M of (entries x bits of the
#: row's common denominator), and the same for one certificate vector. A bound on memory: denominators that
#: share no factor multiply.
MAX_CLEARED_BITS = 1 << 28
_PRIMES = ((1 << 61) - 1, (1 << 31) - 1)  # the moduli of the rank's lower bounds (two Mersenne primes)


def _number(x, what):
    """An exact rational from an int, a Fraction, a finite Decimal or a string like "-7/2"."""
    if isinstance(x, Decimal):  # a JSON number read exactly
        if not x.is_finite() or abs(x.as_tuple().exponent) > MAX_EXPONENT:
            raise _Fail(f"{what}: {echo(x)} is not a finite exact number of reasonable size")
        return Fraction(x)
    if isinstance(x, bool) or not isinstance(x, (str, int, Fraction)):
        raise _Fail(f"{what}: {echo(x)} is not an exact number")
    if isinstance(x, str):
        m = _TOKEN.fullmatch(x)
        if m is None:
            raise _Fail(f"{what}: {echo(x)} is not an exact rational")
        if m.group(3) and abs(int(m.group(3)[1:])) > MAX_EXPONENT:
            raise _Fail(f"{what}: {echo(x)} has an exponent beyond the verifier's limit MAX_EXPONENT = {MAX_EXPONENT}")
    try:
        if isinstance(x, str) and len(x) > MAX_ENTRY_CHARS:
            raise _Fail(f"{what}: an entry of {len(x):,} characters, beyond the verifier's limit "
                        f"MAX_ENTRY_CHARS = {MAX_ENTRY_CHARS:,}")
        if isinstance(x, str) and len(x) > 4000:  # beyond Python's default int/str limit
            old = sys.get_int_max_str_digits()
            sys.set_int_max_str_digits(0)
            try:
                return Fraction(x)
            finally:
                sys.set_int_max_str_digits(old)
        return Fraction(x)
    except (ValueError, ZeroDivisionError):
        raise _Fail(f"{what}: {echo(x)} is not an exact rational") from None


def _ratio(x, what):
    """(p, q) with x = p / q and q > 0, the number :func:`_number` reads (not always in lowest terms).

    The common forms ("3", "-7/2", Fractions, ints) are read directly; every other one, and every
    refusal, goes through :func:`_number`.

    >>> _ratio(" -6/4 ", "x"), _ratio(Fraction(3, 2), "x"), _ratio("0.25", "x")
    ((-6, 4), (3, 2), (1, 4))
    """
    t = type(x)
    if t is Fraction:
        return x.numerator, x.denominator
    if t is int:
        return x, 1
    if t is str and len(x) <= MAX_ENTRY_CHARS and "_" not in x:
        num, slash, den = x.partition("/")
        p = _int(num)
        q = _int(den) if slash else 1
        # int() takes "+4", "-4" and " 4" as a denominator, Fraction none of them, nor "3 /4"
        if p is not None and q is not None and q > 0 and (not slash or "+" not in den and
                                                           num[-1:] == num[-1:].strip() and den[:1] == den[:1].strip()):
            return p, q
    f = _number(x, what)
    return f.numerator, f.denominator


def _int(s):
    """int(s), or None where int() or FLINT cannot read it (then :func:`_number` decides)."""
    if len(s) <= _SHORT:
        try:
            return int(s)
        except ValueError:
            return None
    m = _LONG_INT.fullmatch(s)
    if m is None:
        return None
    # FLINT is imported here and below on first use: importing this module stays light (tests/test_architecture.py)
    import flint

    v = int(flint.fmpz(m.group(2)))
    return -v if m.group(1) == "-" else v


def _vector(obj, length, what):
    if not isinstance(obj, (list, tuple)):
        raise _Fail(f"{what} is missing or not a list")
    if len(obj) != length:
        raise _Fail(f"{what} has {len(obj)} entries; expected {length}")
    return [Fraction(*_ratio(x, f"{what}[{i}]")) for i, x in enumerate(obj)]


def _lcm(denominators, size, what, spent=0):
    """The lcm m of the denominators, refused once ``spent + size * bits(m)`` exceeds MAX_CLEARED_BITS.

    In FLINT's integers (GMP's subquadratic gcd): Python's gcd is quadratic, minutes on million-bit m.
    """
    import flint

    m = flint.fmpz(1)
    for q in denominators:
        if q != 1:
            m = m.lcm(flint.fmpz(q))
            if spent + int(m.bit_length()) * size > MAX_CLEARED_BITS:
                before = f", after {spent:,} bits for the rows before" if spent else ""
                raise _Fail(f"{what}: a common denominator of {int(m.bit_length()):,} bits for {size} entries{before}, beyond "
                            f"the verifier's limit MAX_CLEARED_BITS = {MAX_CLEARED_BITS:,} (entries x bits of their "
                            "common denominator)")
    return int(m)


def _clear(pairs, what, spent=0):
    """(integers z, m > 0) with ``p / q = z / m`` for each pair (p, q): m is the lcm of the q.

    >>> _clear([(1, 2), (-1, 3), (0, 1)], "v")
    ([3, -2, 0], 6)
    """
    m = _lcm((q for _, q in pairs), len(pairs), what, spent)
    return [p * (m // q) for p, q in pairs], m


def _integers(v, what):
    """v (Fractions) times a positive integer: integers with the signs and zeros of v."""
    return _clear([(x.numerator, x.denominator) for x in v], what)[0]


def _matrix(rows, ncols):
    """FLINT's exact integer matrix with these rows (lists of ints of length ncols)."""
    import flint

    return flint.fmpz_mat(len(rows), ncols, [x for r in rows for x in r])


def _products(rows, v, what):
    """M v up to one positive factor per row (signs and zeros exact); rows = integer rows of M.
    In Python's integers: for one vector that is faster than converting M to FLINT."""
    w = _integers(v, what)
    return [sum(map(operator.mul, row, w)) for row in rows]


def _left_products(Z, d, lam):
    """lambda^T M exactly (FLINT rationals), with M_i = Z_i / d_i."""
    dens = [x.denominator * di for x, di in zip(lam, d)]
    _lcm(dens, len(dens), "weights")  # FLINT clears these denominators: bound them first
    import flint

    mu = flint.fmpq_mat(1, len(lam), [flint.fmpq(x.numerator, q) for x, q in zip(lam, dens)])
    return (mu * flint.fmpq_mat(Z)).entries()


def _rank_at_least(Z, k):
    """True iff the integer matrix Z has rank >= k. A rank modulo a prime never exceeds the rank over Q,
    so a large one proves the claim; otherwise FLINT's exact rank decides."""
    if k <= 0:
        return True
    import flint

    return any(flint.nmod_mat(Z, p).rank() >= k for p in _PRIMES) or Z.rank() >= k


def _integer_matrix(matrix):
    """(rows, d): row i of M is rows[i] / d[i], with d[i] > 0."""
    rows, d, bits = [], [], 0
    for i, row in enumerate(matrix):
        ints, m = _clear([_ratio(x, f"M[{i}][{j}]") for j, x in enumerate(row)], f"M[{i}]", bits)
        bits += m.bit_length() * len(ints)
        rows.append(ints)
        d.append(m)
    n = len(rows)
    g = len(rows[0]) if n else 0
    if n == 0 or g == 0 or any(len(r) != g for r in rows):
        raise _Fail("M must be a non-empty rectangular matrix")
    return rows, d


def check_report(matrix, report: dict) -> CheckResult:
    """Check a report (the JSON form of a verdict) against the matrix M.

    Parameters
    ----------
    matrix : sequence of rows
        M, with entries that :class:`fractions.Fraction` reads exactly
        (int, Fraction, or strings such as ``"-7/2"``).
    report : dict
        At least ``verdict``, ``certificate`` (``motion``, ``weights``,
        ``basis_rows``) and ``equality_rows``; ``g``, ``constraints`` and
        ``free_cone`` are checked when present.

    Returns
    -------
    CheckResult
    """
    if not isinstance(report, dict):
        return CheckResult(False, ("the report must be a JSON object",), ())
    if report.get("path", "rational") not in PATHS:
        return CheckResult(False, (f"unknown path {report.get('path')!r}; expected one of {', '.join(PATHS)}",), ())
    if report.get("answer") == "undecided":
        return CheckResult(False, ("the report is 'undecided': it claims no verdict, so there is nothing to check",), ())
    if report.get("path", "rational") != "rational":
        # Irrational M (scaled-to-rational, algebraic, interval): its own independent checker.
        from symclosure.verify.irrational import check_irrational_report

        return check_irrational_report(matrix, report)
    checked: list[str] = []
    try:
        rows, d = _integer_matrix(matrix)  # row i of M is rows[i] / d[i], d[i] > 0
        n, g = len(rows), len(rows[0])
        verdict = report.get("verdict")
        if verdict not in VERDICTS:
            raise _Fail(f"unknown verdict {verdict!r}; expected one of {', '.join(VERDICTS)}")
        problem = check_fields(report, n, g)
        if problem:
            raise _Fail(problem)
        cert = report.get("certificate")
        if not isinstance(cert, dict):
            raise _Fail("the certificate is missing")
        eq = report.get("equality_rows")
        if not isinstance(eq, list) or not all(isinstance(i, int) and not isinstance(i, bool) and 0 <= i < n for i in eq):
            raise _Fail("equality_rows must be a list of row indices")
        if len(set(eq)) != len(eq):
            raise _Fail("equality_rows lists a row twice")
        eq = set(eq)

        if verdict == "not-form-closed":
            w = _vector(cert.get("motion"), g, "motion")
            bad = [i for i, v in enumerate(_products(rows, w, "motion")) if v <= 0]
            if bad:
                raise _Fail(f"M motion is not > 0 in row {bad[0]}")
            if eq:
                raise _Fail("a not-form-closed grasp has no equality rows")
            checked.append("M motion > 0 in every row (eq. 36)")

        elif verdict == "form-closed":
            lam = _vector(cert.get("weights"), n, "weights")
            bad = [i for i, x in enumerate(lam) if x <= 0]
            if bad:
                raise _Fail(f"weights are not > 0 (row {bad[0]})")
            _zero_combination(_matrix(rows, g), d, lam)
            basis = cert.get("basis_rows")
            if not isinstance(basis, list) or not all(
                isinstance(i, int) and not isinstance(i, bool) and 0 <= i < n for i in basis
            ):
                raise _Fail("basis_rows must be a list of row indices of M")
            if len(set(basis)) != g or len(basis) != g:
                raise _Fail(f"basis_rows must list {g} distinct rows")
            if not _rank_at_least(_matrix([rows[i] for i in basis], g), g):
                raise _Fail("the basis_rows submatrix is singular")
            if eq != set(range(n)):
                raise _Fail("every row is an equality row of a form-closed grasp")
            checked.append("weights > 0 and weights^T M = 0; basis rows nonsingular: C = {0} (eq. 37)")

        else:
            lam = _vector(cert.get("weights"), n, "weights")
            if any(x < 0 for x in lam) or all(x == 0 for x in lam):
                raise _Fail("weights must be >= 0 and not all zero")
            Z = _matrix(rows, g)
            _zero_combination(Z, d, lam)
            w = _vector(cert.get("motion"), g, "motion")
            if all(x == 0 for x in w):
                raise _Fail("motion must be nonzero")
            Mw = _products(rows, w, "motion")
            if any(v < 0 for v in Mw):
                raise _Fail("M motion has a negative entry")
            checked.append("weights >= 0, nonzero, weights^T M = 0: no strict motion (Gordan)")
            checked.append("motion != 0 with M motion >= 0: C != {0} (eq. 38)")
            support = {i for i, x in enumerate(lam) if x > 0}
            if support != eq:
                raise _Fail("equality_rows are not the support of the weights")
            if any(Mw[i] <= 0 for i in range(n) if i not in eq):
                raise _Fail("motion is not strict off the equality rows")
            checked.append("equality rows = support of weights; motion strict on the others")
            cone = report.get("free_cone")
            if cone is not None:
                _check_free_cone(Z, g, cone)
                checked.append("free cone: lineality spans ker M; every ray lies in C")
    except _Fail as exc:
        return CheckResult(False, (str(exc),), tuple(checked))
    except (TypeError, AttributeError, KeyError, IndexError, ValueError, ZeroDivisionError) as exc:
        # Last resort: a malformed field the checks above did not name; never an exception.
        return CheckResult(False, (f"malformed report ({type(exc).__name__}: {echo(str(exc))})",), tuple(checked))
    return CheckResult(True, (), tuple(checked))


def _zero_combination(Z, d, lam):
    s = _left_products(Z, d, lam)
    bad = [j for j, v in enumerate(s) if v != 0]
    if bad:
        v = s[bad[0]]
        value = echo(int(v.p)) if v.q == 1 else f"{echo(int(v.p))}/{echo(int(v.q))}"
        raise _Fail(f"weights^T M is not zero (column {bad[0]}: {value})")


def _vectors(vectors, g, what):
    """The integer matrix whose rows are the vectors, each times a positive integer."""
    return _matrix([_integers(v, f"{what}[{k}]") for k, v in enumerate(vectors)], g)


def _check_free_cone(Z, g, cone):
    if not isinstance(cone, dict):
        raise _Fail("free_cone must be an object")
    for key in ("lineality", "rays"):
        if cone.get(key) is not None and not isinstance(cone[key], list):
            raise _Fail(f"free_cone.{key} must be a list of vectors")
    lin = [_vector(v, g, f"lineality[{k}]") for k, v in enumerate(cone.get("lineality") or [])]
    rays = [_vector(v, g, f"rays[{k}]") for k, v in enumerate(cone.get("rays") or [])]
    L = _vectors(lin, g, "lineality")
    Zt = Z.transpose()
    if lin:
        for k, image in enumerate((L * Zt).tolist()):  # row k: M lin[k], up to a positive factor per row of M
            if any(x != 0 for x in image):
                raise _Fail(f"lineality[{k}] is not in ker M")
    # lin in ker M and independent, and rank M >= g - len(lin): then lin spans ker M.
    if not _rank_at_least(L, len(lin)) or not _rank_at_least(Z, g - len(lin)):
        raise _Fail("the lineality vectors are not a basis of ker M")
    if rays:
        for k, (r, image) in enumerate(zip(rays, (_vectors(rays, g, "rays") * Zt).tolist())):
            if all(x == 0 for x in r) or any(x < 0 for x in image):
                raise _Fail(f"rays[{k}] is not a nonzero vector of C")
