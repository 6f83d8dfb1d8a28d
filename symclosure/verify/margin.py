"""The independent check of a certified margin (docs/margins.rst), from its JSON form alone.

It shares no code with the solver (:mod:`symclosure.core.margin`) and imports only
:mod:`fractions` and the verifier's own modules. From the raw matrix it rebuilds the
normalised rows :math:`\\tilde M` (each row over its largest absolute entry) and checks,
in plain rational arithmetic:

* ``problem = "motion"`` (not form-closed, undetermined): the primal ``motion`` w has
  :math:`|w_j| \\le 1` and :math:`\\tilde M w \\ge t`; the dual ``weights`` y are
  :math:`\\ge 0` with sum 1; and :math:`t = \\|\\tilde M^T y\\|_1`. By weak duality
  (:math:`t \\le \\tilde m_i w` summed with y gives :math:`t \\le y^T\\tilde M w \\le
  \\|\\tilde M^T y\\|_1`) both are optimal. The value is :math:`-t`; t > 0 for
  not-form-closed, t = 0 for undetermined.
* ``problem = "weights"`` (form-closed): the primal ``weights`` :math:`\\lambda` have
  :math:`\\lambda \\ge t`, sum 1 and :math:`\\lambda^T\\tilde M = 0`; the dual ``motion``
  w and ``s`` give :math:`z = \\tilde M w + s \\ge 0` with sum 1; and t = s
  (:math:`t = t\\,\\mathbf 1^T z \\le \\lambda^T z = s`). The value is t > 0.

A report with ``"field": "algebraic"`` has algebraic entries, written as sympy
expressions: they are read by the verifier's own bounded parser
(:mod:`symclosure.verify.expressions`), and every sign is proved here, by an Arb ball
that excludes 0 or, for a zero, by sympy's exact minimal polynomial (degree at most
``MAX_ALGEBRAIC_DEGREE``). Without that key every entry must be rational.

That the verdict itself holds is the business of the report's own check
(:mod:`symclosure.verify.rational`): a form-closed margin needs rank M = g, proved there.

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

import re
import sys
from fractions import Fraction

from symclosure.verify.inputs import MAX_ENTRY_CHARS, MAX_MATRIX_ENTRIES, echo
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
        return str(v)


class _Algebraics:
    """Algebraic numbers as sympy expressions: read by the verifier's own bounded parser, each sign proved
    here (zero by sympy's exact minimal polynomial, otherwise an Arb ball that excludes 0)."""

    name = "algebraic"

    def __init__(self):
        import sympy

        self.sympy = sympy
        self.zero = sympy.Integer(0)
        self._x = sympy.Dummy("x")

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
        return e

    def sign(self, v) -> int:
        sympy = self.sympy
        if v.is_Rational:
            return int(v.p > 0) - int(v.p < 0)
        from symclosure.verify.expressions import MAX_ALGEBRAIC_DEGREE, degree_bound

        d = degree_bound(v)
        if d is None or d > MAX_ALGEBRAIC_DEGREE:
            raise _Fail(f"the sign of {echo(str(v))} needs an algebraic number of degree at most "
                        f"MAX_ALGEBRAIC_DEGREE = {MAX_ALGEBRAIC_DEGREE}")
        s = _ball_sign(v, (64, 256))  # a ball that excludes 0 proves the sign
        if s is not None:
            return s
        v = sympy.expand(sympy.radsimp(sympy.expand(v)))  # value-preserving; in Q(sqrt(3)) it usually collapses a zero to 0
        if v.is_Rational:
            return int(v.p > 0) - int(v.p < 0)
        try:
            zero = sympy.minimal_polynomial(v, self._x) == self._x  # exact: the minimal polynomial of 0 is x
        except Exception as exc:  # noqa: BLE001 - sympy's NotAlgebraic and kin: no proof, so a problem
            raise _Fail(f"the sign of {echo(str(v))} could not be proved ({type(exc).__name__})") from None
        if zero:
            return 0
        s = _ball_sign(v, (1024, 4096))
        if s is not None:
            return s
        raise _Fail(f"the sign of the nonzero number {echo(str(v))} was not proved at 4096 bits")

    def show(self, v) -> str:
        return self.sympy.sstr(v)


def _ball_sign(v, precisions) -> int | None:
    import flint

    old = flint.ctx.prec
    try:
        for prec in precisions:
            flint.ctx.prec = prec
            b = _arb(v)
            if b > 0:
                return 1
            if b < 0:
                return -1
    finally:
        flint.ctx.prec = old
    return None


def _arb(e):
    """An Arb ball containing the exact value of an algebraic sympy expression (own evaluator)."""
    import flint
    import sympy

    if isinstance(e, sympy.Rational):
        return flint.arb(flint.fmpq(int(e.p), int(e.q)))
    if isinstance(e, sympy.Add):
        return sum((_arb(a) for a in e.args), flint.arb(0))
    if isinstance(e, sympy.Mul):
        out = flint.arb(1)
        for a in e.args:
            out = out * _arb(a)
        return out
    if isinstance(e, sympy.Pow) and isinstance(e.args[1], sympy.Rational):
        b, ex = _arb(e.args[0]), e.args[1]
        if ex.q != 1:
            if not b > 0:
                raise _Fail(f"cannot enclose {echo(str(e))}: a root of a number not proved positive")
            b = b.root(int(ex.q))
        p = int(ex.p)
        return b**p if p >= 0 else 1 / b ** (-p)
    if isinstance(e, (sympy.sin, sympy.cos)):
        c = e.args[0] / sympy.pi
        if isinstance(c, sympy.Rational):
            x = flint.arb(flint.fmpq(int(c.p), int(c.q)))
            return x.sin_pi() if isinstance(e, sympy.sin) else x.cos_pi()
    raise _Fail(f"cannot enclose {echo(str(e))}")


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
    return -t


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
        N = _normalised(_matrix(report.get("matrix"), F), F)
        checked.append(f"normalised {len(N)} x {len(N[0])} rows to unit infinity-norm ({F.name} entries)")
        primal, dual = report.get("primal"), report.get("dual")
        if problem == "motion":
            value = _check_motion(N, primal, dual, verdict, checked, F)
        else:
            value = _check_weights(N, primal, dual, checked, F)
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
