"""The independent checker: re-verifies a verdict from its certificate alone.

It shares no code with the solver. It imports nothing but :mod:`fractions` and
:mod:`dataclasses`, reads the JSON form of a report (exact numbers as strings),
and checks, in plain rational arithmetic, the claims of DESIGN.md:

* ``not-form-closed``: ``M motion > 0`` in every row (eq. 36);
* ``form-closed``: ``weights > 0``, ``weights^T M = 0`` and the ``basis_rows``
  submatrix is ``g x g`` and nonsingular, so C = {0} (eq. 37);
* ``undetermined``: ``weights >= 0``, nonzero, ``weights^T M = 0`` (no strict
  motion, by Gordan's theorem), ``motion != 0`` with ``M motion >= 0`` (eq. 38).
  The equality rows are proved too: they are the support of the weights, and
  the motion is strict on every other row. The free cone's lineality basis is
  checked to span ker M exactly, and every ray to lie in C.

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

import re
import sys
from decimal import Decimal
from fractions import Fraction

from symclosure.verify.fields import check_fields
from symclosure.verify.inputs import MAX_ENTRY_CHARS, echo
# The module header and limits mirror verify/irrational.py on purpose: each checker stands alone.
from symclosure.verify.result import CheckResult

__all__ = ["CheckResult", "check_report"]

VERDICTS = ("not-form-closed", "form-closed", "undetermined")
PATHS = ("rational", "scaled-to-rational", "algebraic", "interval")


class _Fail(Exception):
    pass


_TOKEN = re.compile(r"\s*[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?(\s*/\s*[+-]?\d+)?\s*")
MAX_EXPONENT = 10_000  # a decimal exponent beyond this is refused, not expanded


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


def _vector(obj, length, what):
    if not isinstance(obj, (list, tuple)):
        raise _Fail(f"{what} is missing or not a list")
    if len(obj) != length:
        raise _Fail(f"{what} has {len(obj)} entries; expected {length}")
    return [_number(x, f"{what}[{i}]") for i, x in enumerate(obj)]


def _common(v):
    """(integers, d) with v = integers / d and d > 0."""
    d = 1
    for x in v:
        d = d * x.denominator // _gcd(d, x.denominator)
    return [int(x * d) for x in v], d


def _products(Mi, v):
    """M v up to one positive factor per row (signs and zeros exact); Mi = integer rows of M."""
    ints, _ = _common(v)
    return [sum(a * b for a, b in zip(row, ints)) for row in Mi]


def _left_products(Mi, d, lam, g):
    """lambda^T M up to one positive factor, with M_i = Mi_i / d_i."""
    mu, _ = _common([x / di for x, di in zip(lam, d)])
    return [sum(mu[i] * Mi[i][j] for i in range(len(Mi))) for j in range(g)]


def _integer_rows(rows, multipliers=None):
    out = []
    for row in rows:
        m = 1
        for x in row:
            m = m * x.denominator // _gcd(m, x.denominator)
        out.append([x.numerator * (m // x.denominator) for x in row])
        if multipliers is not None:
            multipliers.append(m)
    return out


def _gcd(a, b):
    while b:
        a, b = b, a % b
    return a


def _rank_mod(rows, ncols, p):
    a = [[x % p for x in row] for row in rows]
    r = 0
    for c in range(ncols):
        piv = next((i for i in range(r, len(a)) if a[i][c]), None)
        if piv is None:
            continue
        a[r], a[piv] = a[piv], a[r]
        inv = pow(a[r][c], p - 2, p)
        for i in range(r + 1, len(a)):
            if a[i][c]:
                f = a[i][c] * inv % p
                a[i] = [(x - f * y) % p for x, y in zip(a[i], a[r])]
        r += 1
    return r


def _rank_exact(rows, ncols):
    """Fraction-free (Bareiss) elimination over the integers."""
    a = [list(r) for r in rows]
    r, prev = 0, 1
    for c in range(ncols):
        piv = next((i for i in range(r, len(a)) if a[i][c] != 0), None)
        if piv is None:
            continue
        a[r], a[piv] = a[piv], a[r]
        for i in range(r + 1, len(a)):
            a[i] = [(a[r][c] * a[i][j] - a[i][c] * a[r][j]) // prev for j in range(ncols)]
        prev = a[r][c]
        r += 1
    return r


def _rank_at_least(rows, ncols, k):
    """True iff the integer matrix ``rows`` has rank >= k. A rank modulo the prime 2^61 - 1 never exceeds the
    rank over Q, so a large one proves the claim; otherwise compute exactly."""
    if k <= 0:
        return True
    ints = rows
    return _rank_mod(ints, ncols, (1 << 61) - 1) >= k or _rank_exact(ints, ncols) >= k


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
        M = [[_number(x, f"M[{i}][{j}]") for j, x in enumerate(row)] for i, row in enumerate(matrix)]
        n = len(M)
        g = len(M[0]) if n else 0
        if n == 0 or g == 0 or any(len(r) != g for r in M):
            raise _Fail("M must be a non-empty rectangular matrix")
        d: list[int] = []
        Mi = _integer_rows(M, d)  # row i of M is Mi[i] / d[i], d[i] > 0
        if not isinstance(report, dict):
            raise _Fail("the report must be an object")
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
        eq = set(eq)

        if verdict == "not-form-closed":
            w = _vector(cert.get("motion"), g, "motion")
            bad = [i for i, v in enumerate(_products(Mi, w)) if v <= 0]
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
            _zero_combination(Mi, d, lam, g)
            basis = cert.get("basis_rows")
            if not isinstance(basis, list) or not all(
                isinstance(i, int) and not isinstance(i, bool) and 0 <= i < n for i in basis
            ):
                raise _Fail("basis_rows must be a list of row indices of M")
            if len(set(basis)) != g or len(basis) != g:
                raise _Fail(f"basis_rows must list {g} distinct rows")
            if not _rank_at_least([Mi[i] for i in basis], g, g):
                raise _Fail("the basis_rows submatrix is singular")
            if eq != set(range(n)):
                raise _Fail("every row is an equality row of a form-closed grasp")
            checked.append("weights > 0 and weights^T M = 0; basis rows nonsingular: C = {0} (eq. 37)")

        else:
            lam = _vector(cert.get("weights"), n, "weights")
            if any(x < 0 for x in lam) or all(x == 0 for x in lam):
                raise _Fail("weights must be >= 0 and not all zero")
            _zero_combination(Mi, d, lam, g)
            w = _vector(cert.get("motion"), g, "motion")
            if all(x == 0 for x in w):
                raise _Fail("motion must be nonzero")
            Mw = _products(Mi, w)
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
                _check_free_cone(Mi, g, cone)
                checked.append("free cone: lineality spans ker M; every ray lies in C")
    except _Fail as exc:
        return CheckResult(False, (str(exc),), tuple(checked))
    except (TypeError, AttributeError, KeyError, IndexError, ValueError, ZeroDivisionError) as exc:
        # Last resort: a malformed field the checks above did not name; never an exception.
        return CheckResult(False, (f"malformed report ({type(exc).__name__}: {echo(str(exc))})",), tuple(checked))
    return CheckResult(True, (), tuple(checked))


def _zero_combination(Mi, d, lam, g):
    s = _left_products(Mi, d, lam, g)
    bad = [j for j, v in enumerate(s) if v != 0]
    if bad:
        raise _Fail(f"weights^T M is not zero (column {bad[0]}: {echo(s[bad[0]])})")


def _check_free_cone(Mi, g, cone):
    if not isinstance(cone, dict):
        raise _Fail("free_cone must be an object")
    for key in ("lineality", "rays"):
        if cone.get(key) is not None and not isinstance(cone[key], list):
            raise _Fail(f"free_cone.{key} must be a list of vectors")
    lin = [_vector(v, g, f"lineality[{k}]") for k, v in enumerate(cone.get("lineality") or [])]
    rays = [_vector(v, g, f"rays[{k}]") for k, v in enumerate(cone.get("rays") or [])]
    for k, v in enumerate(lin):
        if any(x != 0 for x in _products(Mi, v)):
            raise _Fail(f"lineality[{k}] is not in ker M")
    # lin in ker M and independent, and rank M >= g - len(lin): then lin spans ker M.
    if not _rank_at_least(_integer_rows(lin), g, len(lin)) or not _rank_at_least(Mi, g, g - len(lin)):
        raise _Fail("the lineality vectors are not a basis of ker M")
    for k, r in enumerate(rays):
        if all(x == 0 for x in r) or any(x < 0 for x in _products(Mi, r)):
            raise _Fail(f"rays[{k}] is not a nonzero vector of C")
