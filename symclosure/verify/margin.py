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


def _vector(obj, length: int, what: str) -> list[Fraction]:
    if not isinstance(obj, list):
        raise _Fail(f"{what} is missing or not a list")
    if len(obj) != length:
        raise _Fail(f"{what} has {len(obj)} entries; expected {length}")
    return [_number(x, f"{what}[{i}]") for i, x in enumerate(obj)]


def _field(obj, key: str, what: str):
    if not isinstance(obj, dict):
        raise _Fail(f"{what} is missing or not an object")
    if key not in obj:
        raise _Fail(f"{what} has no {key!r}")
    return obj[key]


def _matrix(obj) -> list[list[Fraction]]:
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
    return [_vector(row, g, f"matrix row {i}") for i, row in enumerate(obj)]


def _normalised(M):
    out = []
    for row in M:
        norm = max(abs(x) for x in row)
        out.append([x / norm for x in row] if norm != 0 else list(row))
    return out


def _check_motion(N, primal, dual, verdict, checked):
    n, g = len(N), len(N[0])
    w = _vector(_field(primal, "motion", "primal"), g, "primal motion")
    t = _number(_field(primal, "t", "primal"), "primal t")
    for j, x in enumerate(w):
        if abs(x) > 1:
            raise _Fail(f"primal: |motion[{j}]| = {abs(x)} exceeds 1")
    for i, row in enumerate(N):
        v = sum((a * b for a, b in zip(row, w)), Fraction(0))
        if v < t:
            raise _Fail(f"primal: row {i} gives normalised M w = {v}, below t = {t}")
    checked.append("primal feasible: |w_j| <= 1 and normalised M w >= t")
    y = _vector(_field(dual, "weights", "dual"), n, "dual weights")
    if any(x < 0 for x in y):
        raise _Fail(f"dual: weights[{next(i for i, x in enumerate(y) if x < 0)}] is negative")
    if sum(y) != 1:
        raise _Fail(f"dual: the weights sum to {sum(y)}, not 1")
    checked.append("dual feasible: y >= 0, sum y = 1")
    obj = sum((abs(sum((y[i] * N[i][j] for i in range(n)), Fraction(0))) for j in range(g)), Fraction(0))
    if obj != t:
        raise _Fail(f"objectives differ: primal t = {t}, dual ||normalised M^T y||_1 = {obj}")
    checked.append("equal objectives: t = ||normalised M^T y||_1, so both are optimal")
    if verdict == "not-form-closed" and not t > 0:
        raise _Fail(f"verdict not-form-closed needs t > 0; t = {t}")
    if verdict == "undetermined" and t != 0:
        raise _Fail(f"verdict undetermined needs t = 0; t = {t} (a strict motion exists)")
    return -t


def _check_weights(N, primal, dual, checked):
    n, g = len(N), len(N[0])
    lam = _vector(_field(primal, "weights", "primal"), n, "primal weights")
    t = _number(_field(primal, "t", "primal"), "primal t")
    if sum(lam) != 1:
        raise _Fail(f"primal: the weights sum to {sum(lam)}, not 1")
    for i, x in enumerate(lam):
        if x < t:
            raise _Fail(f"primal: weights[{i}] = {x} is below t = {t}")
    for j in range(g):
        v = sum((lam[i] * N[i][j] for i in range(n)), Fraction(0))
        if v != 0:
            raise _Fail(f"primal: lambda^T (normalised M) is not zero (column {j}: {v})")
    checked.append("primal feasible: lambda >= t, sum lambda = 1, lambda^T normalised M = 0")
    w = _vector(_field(dual, "motion", "dual"), g, "dual motion")
    s = _number(_field(dual, "s", "dual"), "dual s")
    z = [sum((a * b for a, b in zip(row, w)), Fraction(0)) + s for row in N]
    if any(x < 0 for x in z):
        raise _Fail(f"dual: row {next(i for i, x in enumerate(z) if x < 0)} gives normalised M w + s < 0")
    if sum(z) != 1:
        raise _Fail(f"dual: normalised M w + s sums to {sum(z)}, not 1")
    checked.append("dual feasible: z = normalised M w + s >= 0, sum z = 1")
    if s != t:
        raise _Fail(f"objectives differ: primal t = {t}, dual s = {s}")
    checked.append("equal objectives: t = s, so both are optimal")
    if not t > 0:
        raise _Fail(f"verdict form-closed needs t > 0; t = {t}")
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
        N = _normalised(_matrix(report.get("matrix")))
        checked.append(f"normalised {len(N)} x {len(N[0])} rows to unit infinity-norm")
        primal, dual = report.get("primal"), report.get("dual")
        if problem == "motion":
            value = _check_motion(N, primal, dual, verdict, checked)
        else:
            value = _check_weights(N, primal, dual, checked)
        claimed = _number(report.get("value"), "value")
        if claimed != value:
            raise _Fail(f"value {claimed} is not the proved optimum {value}")
        checked.append(f"value = {value}")
    except _Fail as exc:
        return CheckResult(False, (str(exc),), tuple(checked))
    return CheckResult(True, (), tuple(checked))
