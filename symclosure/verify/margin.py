"""The independent check of a certified margin (docs/margins.rst), from its JSON form alone.

It shares no code with the solver (:mod:`symclosure.core.margin`) and imports only
:mod:`fractions`, python-flint, sympy (algebraic reports) and the verifier's own modules.
From the raw matrix it rebuilds the normalised rows :math:`\\tilde M` (each row over its
largest absolute entry) and checks, exactly:

* ``problem = "motion"`` (not form-closed, undetermined): the primal ``motion`` w has
  :math:`|w_j| \\le 1` and :math:`\\tilde M w \\ge t`; the dual ``weights`` y are
  :math:`\\ge 0` with sum 1; and :math:`t = \\|\\tilde M^T y\\|_1`. By weak duality
  (:math:`t \\le \\tilde m_i w` summed with y gives :math:`t \\le y^T\\tilde M w \\le
  \\|\\tilde M^T y\\|_1`) both are optimal. The value is :math:`-t`; t > 0 for
  not-form-closed (eq. 36); for undetermined t = 0 (no strict motion) and w must be
  nonzero, so C is not {0} and the grasp is not form-closed either (eq. 38).
* ``problem = "weights"`` (form-closed): the primal ``weights`` :math:`\\lambda` have
  :math:`\\lambda \\ge t`, sum 1 and :math:`\\lambda^T\\tilde M = 0`; the dual ``motion``
  w and ``s`` give :math:`z = \\tilde M w + s \\ge 0` with sum 1; and t = s
  (:math:`t = t\\,\\mathbf 1^T z \\le \\lambda^T z = s`). The value is t > 0. Eq. 37 also
  needs rank M = g: the g rows ``basis_rows`` must have a minor proved nonzero (FLINT's
  exact determinant; for algebraic M an Arb determinant that excludes 0). A report
  without ``basis_rows`` (written before the key existed) has its rows chosen here.

A report with ``"field": "algebraic"`` has algebraic entries, written as sympy
expressions: they are read by the verifier's own bounded parser
(:mod:`symclosure.verify.expressions`), every denominator is proved nonzero, and every
sign is proved by the oracle of :mod:`symclosure.verify.irrational`: Arb balls at
doubling precision up to ``LIMIT_BITS``, a zero by a ball inside the separation bound
of the number's field. A sign it cannot prove refuses the report in one line. Without
that key every entry must be rational.

>>> report = {"kind": "margin", "value": "-1", "verdict": "not-form-closed", "problem": "motion",
...           "matrix": [["1", "0"], ["0", "2"]], "primal": {"motion": ["1", "1"], "t": "1"},
...           "dual": {"weights": ["1/2", "1/2"]}}
>>> check_margin(report).ok
True
>>> report["primal"]["t"] = "2"
>>> check_margin(report).problems[0]
'primal: row 0 gives normalised M w = 1, below t = 2'
"""

from __future__ import annotations

import math
import re
import sys
from fractions import Fraction

from symclosure.verify.inputs import MAX_ECHO, MAX_ENTRY_CHARS, MAX_MATRIX_ENTRIES, echo
from symclosure.verify.result import CheckResult

__all__ = ["MAX_MARGIN_ROWS", "check_margin"]

#: Most rows (or columns) of a margin report's matrix that the verifier checks.
MAX_MARGIN_ROWS = 5_000

_RATIONAL = re.compile(r"[+-]?\d+(/\d+)?")
_VERDICTS = {"not-form-closed": "motion", "undetermined": "motion", "form-closed": "weights"}


class _Fail(Exception):
    pass


def _number(x, what: str) -> Fraction:
    if isinstance(x, bool) or not isinstance(x, (str, int)):
        raise _Fail(f"{what}: {echo(x)} is not an exact rational written as a string such as \"-7/2\"")
    if isinstance(x, int):
        return Fraction(x)
    if len(x) > MAX_ENTRY_CHARS:
        raise _Fail(f"{what}: an entry of {len(x):,} characters, beyond the verifier's limit "
                    f"MAX_ENTRY_CHARS = {MAX_ENTRY_CHARS:,}")
    if not _RATIONAL.fullmatch(x.strip()):
        raise _Fail(f"{what}: {echo(x)} is not an exact rational such as \"-7/2\"")
    num, _, den = x.strip().partition("/")
    old = sys.get_int_max_str_digits()
    sys.set_int_max_str_digits(0)  # up to MAX_ENTRY_CHARS digits, bounded above
    try:
        p, q = int(num), int(den) if den else 1
    finally:
        sys.set_int_max_str_digits(old)
    if q == 0:
        raise _Fail(f"{what}: {echo(x)} has denominator 0")
    return Fraction(p, q)


class _Rationals:
    """Exact rationals: Fractions, signs by comparison."""

    name = "rational"
    zero = Fraction(0)

    read = staticmethod(_number)

    @staticmethod
    def sign(v) -> int:
        return (v > 0) - (v < 0)

    @staticmethod
    def show(v) -> str:
        return _cut(str(v))

    @staticmethod
    def minor_nonzero(A) -> bool:
        """True if the square rational matrix A is nonsingular (FLINT's exact determinant)."""
        return _fmpq_mat(A).det() != 0

    @staticmethod
    def pivot_rows(M) -> list[int]:
        """Independent rows of M, as many as its rank: the pivots of the exact echelon form of M^T (FLINT)."""
        R, r = _fmpq_mat(M).transpose().rref()
        rows, j = [], 0
        for i in range(r):
            while R[i, j] == 0:
                j += 1
            rows.append(j)
        return rows


def _fmpq_mat(A):
    import flint

    return flint.fmpq_mat(len(A), len(A[0]), [flint.fmpq(x.numerator, x.denominator) for row in A for x in row])


class _Algebraics:
    """Algebraic numbers as sympy expressions: read by the verifier's own bounded parser, each sign proved by
    the first-order irrational verifier's oracle (:mod:`symclosure.verify.irrational`): Arb balls at doubling
    precision up to ``LIMIT_BITS``, a zero by a ball inside the separation bound of its number field."""

    name = "algebraic"

    def __init__(self):
        import sympy

        from symclosure.verify.irrational import _Oracle

        self.sympy = sympy
        self.zero = sympy.Integer(0)
        self.oracle = _Oracle([])

    def read(self, x, what):
        from symclosure.verify.expressions import MAX_ALGEBRAIC_DEGREE, degree_bound, parse

        sympy = self.sympy
        if isinstance(x, bool) or not isinstance(x, (str, int)):
            raise _Fail(f"{what}: {echo(x)} is not an exact number written as a string such as \"sqrt(3)/2\"")
        try:
            e = parse(x, {}, what, _ALGEBRAIC_NAMES)
        except ValueError as exc:
            raise _Fail(str(exc)) from None
        if e.free_symbols or e.is_real is not True:
            raise _Fail(f"{what}: {echo(x)} is not evidently real")
        d = degree_bound(e)
        if d is None or d > MAX_ALGEBRAIC_DEGREE:
            raise _Fail(f"{what}: {echo(x)} is not an algebraic number of degree at most "
                        f"MAX_ALGEBRAIC_DEGREE = {MAX_ALGEBRAIC_DEGREE}")
        for node in sympy.preorder_traversal(e):  # defined: every denominator proved nonzero (no 0/0)
            if node.is_Pow and node.exp.is_negative and self._call(self.oracle.sign_nonzero, node.base) is None:
                raise _Fail(f"{what}: {echo(x)} divides by a number not proved nonzero")
        return e

    def _call(self, fn, *args):
        from symclosure.verify.irrational import _Fail as _OracleFail

        try:
            return fn(*args)
        except _OracleFail as exc:  # a subexpression it cannot enclose
            raise _Fail(str(exc)) from None

    def sign(self, v) -> int:
        if v.is_Rational:
            return int(v.p > 0) - int(v.p < 0)
        from symclosure.verify.expressions import MAX_ALGEBRAIC_DEGREE, degree_bound
        from symclosure.verify.irrational import LIMIT_BITS

        d = degree_bound(v)
        if d is None or d > MAX_ALGEBRAIC_DEGREE:
            raise _Fail(f"the sign of {echo(str(v))} needs an algebraic number of degree at most "
                        f"MAX_ALGEBRAIC_DEGREE = {MAX_ALGEBRAIC_DEGREE}")
        s = self._call(self.oracle.sign, v)  # balls first (precision doubling), the exact zero bound last
        if s is None:  # the zero bound needs no division: v = num/den, den proved nonzero by a ball
            num, den = self.sympy.fraction(self.sympy.together(v))
            sd = self._call(self.oracle.sign_nonzero, den)
            sn = self._call(self.oracle.sign, num) if sd is not None else None
            s = None if sn is None else sn * sd
        if s is None:
            raise _Fail(f"cannot prove the sign of {echo(str(v))}: no Arb ball up to LIMIT_BITS = {LIMIT_BITS:,} "
                        "bits excludes 0, and none is inside its field's zero bound")
        return s

    def minor_nonzero(self, A) -> bool:
        """True if the square matrix A is proved nonsingular (an Arb determinant that excludes 0)."""
        return self._call(self.oracle.minor_zero, A) is False

    def pivot_rows(self, M) -> list[int]:
        """Rows whose minor looks nonsingular, chosen on float midpoints (the minor is then proved)."""
        from symclosure.verify.irrational import _at, _ball, _pivots

        A = [[float(self._call(lambda x=x: _at(64, lambda: _ball(x).mid()))) for x in row] for row in M]
        if not all(math.isfinite(a) for row in A for a in row):
            raise _Fail("rank: an entry of M is too large to choose basis rows from; the report names no basis_rows")
        return _pivots(A, len(M[0]))[0]

    def show(self, v) -> str:
        return _cut(self.sympy.sstr(v))


def _cut(text: str) -> str:
    """A number's text cut to about MAX_ECHO characters (never a whole huge one in a problem line)."""
    return text if len(text) <= MAX_ECHO else f"{text[:MAX_ECHO]}... ({len(text)} characters)"


def _algebraic_names():
    import sympy

    return {"sqrt": sympy.sqrt, "cbrt": sympy.cbrt, "root": sympy.root, "pi": sympy.pi, "sin": sympy.sin,
            "cos": sympy.cos, "Rational": sympy.Rational, "Integer": sympy.Integer}


_ALGEBRAIC_NAMES: dict = {}


def _vector(obj, length: int, what: str, F=_Rationals) -> list:
    if not isinstance(obj, list):
        raise _Fail(f"{what} is missing or not a list")
    if len(obj) != length:
        raise _Fail(f"{what} has {len(obj)} entries; expected {length}")
    return [F.read(x, f"{what}[{i}]") for i, x in enumerate(obj)]


def _field(obj, key: str, what: str):
    if not isinstance(obj, dict):
        raise _Fail(f"{what} is missing or not an object")
    if key not in obj:
        raise _Fail(f"{what} has no {key!r}")
    return obj[key]


def _matrix(obj, F=_Rationals) -> list:
    if not isinstance(obj, list) or not obj:
        raise _Fail("matrix is missing, empty or not a list of rows")
    if len(obj) > MAX_MARGIN_ROWS:
        raise _Fail(f"matrix has {len(obj):,} rows, beyond the verifier's limit MAX_MARGIN_ROWS = {MAX_MARGIN_ROWS:,}")
    if not isinstance(obj[0], list) or not obj[0]:
        raise _Fail("matrix row 0 is empty or not a list")
    g = len(obj[0])
    if g > MAX_MARGIN_ROWS or len(obj) * g > MAX_MATRIX_ENTRIES:
        raise _Fail(f"matrix has {len(obj):,} x {g:,} entries, beyond the verifier's limit "
                    f"MAX_MATRIX_ENTRIES = {MAX_MATRIX_ENTRIES:,}")
    return [_vector(row, g, f"matrix row {i}", F) for i, row in enumerate(obj)]


def _normalised(M, F=_Rationals):
    out = []
    for row in M:
        best = None
        for x in row:
            if F.sign(x) != 0 and (best is None or F.sign(x * x - best * best) > 0):
                best = x
        if best is None:
            out.append(list(row))
            continue
        norm = best if F.sign(best) > 0 else -best
        out.append([x / norm for x in row])
    return out


def _dot(a, b, F):
    return sum((x * y for x, y in zip(a, b)), F.zero)


def _check_motion(N, primal, dual, verdict, checked, F=_Rationals):
    n, g = len(N), len(N[0])
    w = _vector(_field(primal, "motion", "primal"), g, "primal motion", F)
    t = F.read(_field(primal, "t", "primal"), "primal t")
    for j, x in enumerate(w):
        if F.sign(1 - x) < 0 or F.sign(1 + x) < 0:
            raise _Fail(f"primal: |motion[{j}]| = {F.show(abs(x))} exceeds 1")
    for i, row in enumerate(N):
        v = _dot(row, w, F)
        if F.sign(v - t) < 0:
            raise _Fail(f"primal: row {i} gives normalised M w = {F.show(v)}, below t = {F.show(t)}")
    checked.append("primal feasible: |w_j| <= 1 and normalised M w >= t")
    y = _vector(_field(dual, "weights", "dual"), n, "dual weights", F)
    for i, x in enumerate(y):
        if F.sign(x) < 0:
            raise _Fail(f"dual: weights[{i}] is negative")
    total = sum(y, F.zero)
    if F.sign(total - 1) != 0:
        raise _Fail(f"dual: the weights sum to {F.show(total)}, not 1")
    checked.append("dual feasible: y >= 0, sum y = 1")
    cols = [sum((y[i] * N[i][j] for i in range(n)), F.zero) for j in range(g)]
    obj = sum((c if F.sign(c) >= 0 else -c for c in cols), F.zero)
    if F.sign(obj - t) != 0:
        raise _Fail(f"objectives differ: primal t = {F.show(t)}, dual ||normalised M^T y||_1 = {F.show(obj)}")
    checked.append("equal objectives: t = ||normalised M^T y||_1, so both are optimal")
    if verdict == "not-form-closed" and not F.sign(t) > 0:
        raise _Fail(f"verdict not-form-closed needs t > 0; t = {F.show(t)}")
    if verdict == "undetermined" and F.sign(t) != 0:
        raise _Fail(f"verdict undetermined needs t = 0; t = {F.show(t)} (a strict motion exists)")
    if verdict == "undetermined":  # eq. 38: C is not {0}, or the grasp would be form-closed (eq. 37)
        if all(F.sign(x) == 0 for x in w):
            raise _Fail("verdict undetermined needs a nonzero primal motion w with normalised M w >= 0, "
                        "proving the grasp is not form-closed (eq. 38); the motion is zero")
        checked.append("the motion is nonzero with normalised M w >= 0: not form-closed (eq. 38)")
    return -t


def _check_rank(M, basis, checked, F=_Rationals):
    """rank M = g (eq. 37), by a g x g minor proved nonzero: of the report's ``basis_rows``, or, in a report
    written before that key, of rows the verifier chooses itself."""
    n, g = len(M), len(M[0])
    if basis is None:
        rows = F.pivot_rows(M)
        whose = "chosen by the verifier"
        if len(rows) < g:
            raise _Fail(f"rank: M has rank {len(rows)} < g = {g}, so it is not form-closed (eq. 37)")
    else:
        if (not isinstance(basis, list) or len(basis) != g
                or not all(isinstance(i, int) and not isinstance(i, bool) and 0 <= i < n for i in basis)
                or len(set(basis)) != g):
            raise _Fail(f"basis_rows {echo(basis)}: expected {g} distinct row indices below {n} (g = {g})")
        rows, whose = sorted(basis), "named by the report"
    if not F.minor_nonzero([[M[i][j] for j in range(g)] for i in rows]):
        raise _Fail(f"rank: the minor of rows {rows} ({whose}) is not proved nonzero, so rank M = g = {g} "
                    "is not proved (eq. 37)")
    checked.append(f"rank M = g = {g}: the minor of rows {rows} ({whose}) is nonzero")


def _check_weights(N, primal, dual, checked, F=_Rationals):
    n, g = len(N), len(N[0])
    lam = _vector(_field(primal, "weights", "primal"), n, "primal weights", F)
    t = F.read(_field(primal, "t", "primal"), "primal t")
    total = sum(lam, F.zero)
    if F.sign(total - 1) != 0:
        raise _Fail(f"primal: the weights sum to {F.show(total)}, not 1")
    for i, x in enumerate(lam):
        if F.sign(x - t) < 0:
            raise _Fail(f"primal: weights[{i}] = {F.show(x)} is below t = {F.show(t)}")
    for j in range(g):
        v = sum((lam[i] * N[i][j] for i in range(n)), F.zero)
        if F.sign(v) != 0:
            raise _Fail(f"primal: lambda^T (normalised M) is not zero (column {j}: {F.show(v)})")
    checked.append("primal feasible: lambda >= t, sum lambda = 1, lambda^T normalised M = 0")
    w = _vector(_field(dual, "motion", "dual"), g, "dual motion", F)
    s = F.read(_field(dual, "s", "dual"), "dual s")
    z = [_dot(row, w, F) + s for row in N]
    for i, x in enumerate(z):
        if F.sign(x) < 0:
            raise _Fail(f"dual: row {i} gives normalised M w + s < 0")
    total = sum(z, F.zero)
    if F.sign(total - 1) != 0:
        raise _Fail(f"dual: normalised M w + s sums to {F.show(total)}, not 1")
    checked.append("dual feasible: z = normalised M w + s >= 0, sum z = 1")
    if F.sign(s - t) != 0:
        raise _Fail(f"objectives differ: primal t = {F.show(t)}, dual s = {F.show(s)}")
    checked.append("equal objectives: t = s, so both are optimal")
    if not F.sign(t) > 0:
        raise _Fail(f"verdict form-closed needs t > 0; t = {F.show(t)}")
    return t


def check_margin(report) -> CheckResult:
    """Check a margin's JSON form (see the module docstring); never raises on bad input."""
    checked: list[str] = []
    try:
        if not isinstance(report, dict):
            raise _Fail(f"a margin report is a JSON object, got {type(report).__name__}")
        if report.get("kind") != "margin":
            raise _Fail(f"kind is {echo(report.get('kind'))}; expected 'margin'")
        verdict = report.get("verdict")
        if not isinstance(verdict, str) or verdict not in _VERDICTS:
            raise _Fail(f"verdict {echo(verdict)}; expected one of {', '.join(sorted(_VERDICTS))}")
        problem = report.get("problem")
        if not isinstance(problem, str) or problem != _VERDICTS[verdict]:
            raise _Fail(f"problem {echo(problem)}; a {verdict} margin is proved by the {_VERDICTS[verdict]!r} problem")
        field = report.get("field", "rational")
        if field not in ("rational", "algebraic"):
            raise _Fail(f"field {echo(field)}; expected 'rational' (the default) or 'algebraic'")
        if field == "algebraic":
            if not _ALGEBRAIC_NAMES:
                _ALGEBRAIC_NAMES.update(_algebraic_names())
            F = _Algebraics()
        else:
            F = _Rationals
        M = _matrix(report.get("matrix"), F)
        N = _normalised(M, F)
        checked.append(f"normalised {len(N)} x {len(N[0])} rows to unit infinity-norm ({F.name} entries)")
        primal, dual = report.get("primal"), report.get("dual")
        if problem == "motion":
            value = _check_motion(N, primal, dual, verdict, checked, F)
        else:
            value = _check_weights(N, primal, dual, checked, F)
            _check_rank(M, report.get("basis_rows"), checked, F)
        claimed = F.read(report.get("value"), "value")
        if F.sign(claimed - value) != 0:
            raise _Fail(f"value {F.show(claimed)} is not the proved optimum {F.show(value)}")
        checked.append(f"value = {F.show(value)}")
    except _Fail as exc:
        return CheckResult(False, (str(exc),), tuple(checked))
    except (ArithmeticError, ValueError, TypeError, RecursionError) as exc:  # hostile input that broke arithmetic
        return CheckResult(False, (f"the report could not be checked: {type(exc).__name__}: {echo(str(exc))}",),
                           tuple(checked))
    return CheckResult(True, (), tuple(checked))
