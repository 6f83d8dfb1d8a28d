"""Certified margins: how far a grasp is from changing its first-order verdict (issue 13, item 3).

Each row of M is scaled to unit infinity-norm, exactly (:func:`normalised_rows`);
call the result :math:`\\tilde M`. The signed margin is

* not form-closed (eq. 36): :math:`-\\max\\{t : \\tilde M w \\ge t\\mathbf 1,\\ \\|w\\|_\\infty \\le 1\\}`,
  the strict motion problem; its dual is :math:`\\min\\{\\|\\tilde M^T y\\|_1 : y \\ge 0,\\ \\mathbf 1^T y = 1\\}`;
* form-closed (eq. 37): :math:`\\max\\{t : \\lambda^T \\tilde M = 0,\\ \\lambda \\ge t\\mathbf 1,\\ \\mathbf 1^T\\lambda = 1\\}`,
  the weights problem; its dual is :math:`\\min\\{s : z = \\tilde M w + s\\mathbf 1 \\ge 0,\\ \\mathbf 1^T z = 1\\}`;
  ``basis_rows`` names g rows of M with a nonzero minor (rank M = g, which eq. 37 also needs);
* undetermined (eq. 38): 0, proved by the strict motion problem, whose optimum is then 0,
  with a nonzero motion of C = {w : M w >= 0} as its primal (from the LP's vertex, else
  from the first-order certificate of :func:`symclosure.certify`), so C is not {0}.

Each value is exact and proved optimal by a primal and a dual solution with the
same objective. HiGHS proposes an optimal basis; the vertex and the dual on it are
rebuilt exactly (FLINT) and checked; if that fails, cdd.gmp's exact LP (in an
isolated child, as :mod:`symclosure.core.cone` runs it) solves the primal and the
dual. For algebraic M the basis is solved over the entries' number field and its
signs proved by :mod:`symclosure.exact.sign`. :mod:`symclosure.verify.margin` then
re-checks the JSON form independently.
docs/margins.rst explains the measure.

>>> m = certified_margin([[1, -1, 0], [-1, 0, 1], [0, 1, 0], [0, 0, -1]], "form-closed")  # eq. 41
>>> m.value, m.primal["weights"]
(Fraction(1, 4), (Fraction(1, 4), Fraction(1, 4), Fraction(1, 4), Fraction(1, 4)))
>>> certified_margin([[1, 0], [0, 2]], "not-form-closed").value
Fraction(-1, 1)
"""

from __future__ import annotations

import functools
import json
import os
import threading
from dataclasses import dataclass
from fractions import Fraction

import flint
import numpy as np

from symclosure.core.certificate import Verdict, format_number
from symclosure.errors import CertificateError, InputError, UnsupportedEntryError
from symclosure.exact import linalg
from symclosure.exact.parse import exact_matrix, is_rational_matrix

try:
    import highspy
except ImportError:  # pragma: no cover - highspy is a dependency
    highspy = None

__all__ = ["MOTION", "Margin", "WEIGHTS", "certified_margin", "margin_problem", "normalised_rows"]

Vector = tuple[Fraction, ...]
#: The strict motion problem (not form-closed and undetermined grasps).
MOTION = "motion"
#: The weights problem (form-closed grasps).
WEIGHTS = "weights"
#: How the matrix is normalised before either problem is solved.
NORMALISATION = "each row divided by its infinity-norm (largest absolute entry); zero rows kept"

_PROPOSED = "HiGHS basis, rebuilt and checked exactly"
_EXACT_LP = "exact LP (cdd.gmp), primal and dual"


def normalised_rows(M) -> tuple[Vector, ...]:
    """Each row of a rational M divided by its largest absolute entry (exact); a zero row stays zero.

    >>> normalised_rows([[2, -4], [0, 0], [Fraction(1, 3), 0]])
    ((Fraction(1, 2), Fraction(-1, 1)), (Fraction(0, 1), Fraction(0, 1)), (Fraction(1, 1), Fraction(0, 1)))
    """
    out = []
    for row in M:
        row = [x if type(x) is Fraction else Fraction(x) for x in row]
        norm = max(abs(x) for x in row)
        out.append(tuple(x / norm for x in row) if norm else tuple(row))
    return tuple(out)


@dataclass(frozen=True)
class Margin:
    """A certified signed margin (docs/margins.rst).

    Attributes
    ----------
    value : Fraction
        The signed margin: < 0 not form-closed, > 0 form-closed, 0 undetermined.
    verdict : str
        The first-order verdict it belongs to.
    problem : str
        :data:`MOTION` or :data:`WEIGHTS`: which LP ``primal`` and ``dual`` solve.
    primal, dual : dict
        ``MOTION``: primal ``{"motion": w, "t": t}``, dual ``{"weights": y}``;
        ``WEIGHTS``: primal ``{"weights": lambda, "t": t}``, dual ``{"motion": w, "s": s}``.
        Their objectives (t, and :math:`\\|\\tilde M^T y\\|_1` or s) are equal.
    matrix : tuple of tuple of Fraction
        M as given (the verifier normalises it itself).
    method : str
        Which solver found the optimum.
    basis_rows : tuple of int or None
        ``WEIGHTS`` only: g rows of M whose g x g minor is nonzero, so rank M = g (eq. 37).
        For ``MOTION`` with verdict undetermined, the primal motion is nonzero instead
        (C is not {0}, eq. 38).
    """

    value: Fraction
    verdict: str
    problem: str
    primal: dict
    dual: dict
    matrix: tuple
    method: str
    basis_rows: tuple | None = None

    def to_json(self) -> dict:
        """The JSON form read by :func:`symclosure.verify.margin.check_margin` (numbers as strings).

        Written once per margin (printing algebraic entries is slow); each call returns a fresh copy.
        """
        cached = self.__dict__.get("_json_text")
        if cached is None:
            cached = self._json()
            object.__setattr__(self, "_json_text", cached)  # frozen, and its fields are never changed after it is made
        return json.loads(cached)

    def _json(self) -> str:
        def conv(part):
            return {k: ([format_number(x) for x in v] if isinstance(v, tuple) else format_number(v))
                    for k, v in part.items()}

        out = {
            "kind": "margin",
            "value": format_number(self.value),
            "verdict": self.verdict,
            "normalisation": NORMALISATION,
            "problem": self.problem,
            "primal": conv(self.primal),
            "dual": conv(self.dual),
            "matrix": [[format_number(x) for x in row] for row in self.matrix],
            "method": self.method,
        }
        if self.basis_rows is not None:
            out["basis_rows"] = list(self.basis_rows)
        if not all(isinstance(x, Fraction) for row in self.matrix for x in row):
            out["field"] = "algebraic"  # entries and solutions are algebraic numbers written as sympy expressions
        return json.dumps(out)


# -- a small exact LP layer: maximize c.x subject to rows a.x <= b ("le") or a.x = b ("eq"), x free --


@dataclass(frozen=True)
class _LP:
    rows: tuple  # tuple of Vector
    rhs: Vector
    eq: tuple  # bool per row
    cost: Vector

    @functools.cached_property
    def flint_rows(self) -> list:
        """The rows as FLINT rationals, converted once (rational LPs only)."""
        return [[_fmpq(a) for a in row] for row in self.rows]


def _fmpq(x) -> flint.fmpq:
    if type(x) is not Fraction:
        if isinstance(x, flint.fmpq):
            return x
        x = Fraction(x)
    return flint.fmpq(x.numerator, x.denominator)


def _float(x) -> float:
    """A proposal's float of an exact rational (correctly rounded, as ``float(Fraction)``)."""
    return x.numerator / x.denominator if type(x) is Fraction else float(x)


def _dot(a, x) -> Fraction:
    return sum((p * q for p, q in zip(a, x) if p and q), Fraction(0))


def _optimal(lp: _LP, x, z) -> bool:
    """x primal feasible, z dual feasible (A^T z = c, z >= 0 on "le" rows) and c.x = b.z, exactly (FLINT)."""
    m, nv = len(lp.rows), len(lp.cost)
    A = flint.fmpq_mat(m, nv, [a for row in lp.flint_rows for a in row])
    ax = A * flint.fmpq_mat(nv, 1, [_fmpq(v) for v in x])
    for k, (b, eq) in enumerate(zip(lp.rhs, lp.eq)):
        v, b = ax[k, 0], _fmpq(b)
        if (v != b) if eq else (v > b):
            return False
    if any(zk < 0 for zk, eq in zip(z, lp.eq) if not eq):
        return False
    atz = A.transpose() * flint.fmpq_mat(m, 1, [_fmpq(v) for v in z])
    if any(atz[j, 0] != _fmpq(lp.cost[j]) for j in range(nv)):
        return False
    return _dot(lp.cost, x) == _dot(lp.rhs, z)


_SOLVERS = threading.local()  # one HiGHS instance per thread: building one costs more than a small solve


def _solver():
    h, pid = getattr(_SOLVERS, "highs", (None, None))
    if h is None or pid != os.getpid():  # never one inherited through fork (HiGHS keeps threads)
        h = highspy._Highs()  # the C++ solver itself: no banner (see symclosure.core.propose)
        h.setOptionValue("output_flag", False)
        h.setOptionValue("log_to_console", False)
        h.setOptionValue("presolve", "off")  # these LPs are small: presolve would triple the time
        _SOLVERS.highs = (h, os.getpid())
    return h


def _highs_basis(lp: _LP, scaled: np.ndarray) -> list[int] | None:
    """The rows HiGHS leaves nonbasic (tight) at its optimum, when every column is basic; else None."""
    if highspy is None:  # pragma: no cover
        return None
    m, nv = scaled.shape
    inf = highspy.kHighsInf
    rhs = np.array([_float(b) for b in lp.rhs])
    nz = scaled.T != 0  # column-wise
    start = np.concatenate([[0], np.cumsum(nz.sum(axis=1))]).astype(np.int32)
    index = np.nonzero(nz)[1].astype(np.int32)
    value = scaled.T[nz]
    h = _solver()
    h.clearModel()
    status = h.passModel(nv, m, int(len(value)), 1, 1, 0.0,  # column-wise, minimise
                         -np.array([_float(c) for c in lp.cost]), np.full(nv, -inf), np.full(nv, inf),
                         np.where(np.array(lp.eq), rhs, -inf), rhs, start, index, value, np.zeros(nv, np.int32))
    if status == highspy.HighsStatus.kError:
        return None
    h.run()
    if h.getModelStatus() != highspy.HighsModelStatus.kOptimal:
        return None
    basis = h.getBasis()
    if not basis.valid or any(s != highspy.HighsBasisStatus.kBasic for s in basis.col_status):
        return None
    tight = [i for i, s in enumerate(basis.row_status) if s != highspy.HighsBasisStatus.kBasic]
    return tight if len(tight) == nv else None


def _on_basis(lp: _LP, tight: list[int]):
    """The exact vertex and dual of the square system of the tight rows, or None if singular/not optimal."""
    nv = len(lp.cost)
    rows = lp.flint_rows
    A = flint.fmpq_mat(nv, nv, [a for i in tight for a in rows[i]])
    try:
        x = A.solve(flint.fmpq_mat(nv, 1, [_fmpq(lp.rhs[i]) for i in tight]))
        zt = A.transpose().solve(flint.fmpq_mat(nv, 1, [_fmpq(c) for c in lp.cost]))
    except ZeroDivisionError:  # a singular basis
        return None
    x = tuple(Fraction(int(x[k, 0].p), int(x[k, 0].q)) for k in range(nv))
    z = [Fraction(0)] * len(lp.rows)
    for k, i in enumerate(tight):
        z[i] = Fraction(int(zt[k, 0].p), int(zt[k, 0].q))
    return (x, tuple(z)) if _optimal(lp, x, z) else None


def _cdd_solve(lp: _LP):
    """cdd.gmp's exact optimum of the primal and of the dual LP, checked; in isolated children."""
    from symclosure.core import cone  # cdd.gmp: loaded only when needed

    nv, m = len(lp.cost), len(lp.rows)
    primal = [[b, *(-a for a in row)] for row, b in zip(lp.rows, lp.rhs)]  # b - a.x >= 0
    lin = [i for i, eq in enumerate(lp.eq) if eq]
    x = cone._solve(primal, lin, [0, *lp.cost], True, lambda s: tuple(s.primal_solution))
    # Dual: minimise b.z subject to A^T z = c, z_k >= 0 on the "le" rows.
    dual = [[-lp.cost[j], *(row[j] for row in lp.rows)] for j in range(nv)]
    dual += [[0, *(int(k == i) for k in range(m))] for i in range(m) if not lp.eq[i]]
    z = cone._solve(dual, list(range(nv)), [0, *lp.rhs], False, lambda s: tuple(s.primal_solution))
    return (x, z) if _optimal(lp, x, z) else None


def _solve(lp: _LP, method: str):
    """An exactly proved optimal (x, z, method label) of the LP."""
    if method == "auto":
        A = np.array([[_float(a) for a in row] for row in lp.rows], dtype=float)
        tight = _highs_basis(lp, A)
        if tight is not None:
            found = _on_basis(lp, tight)
            if found is not None:
                return (*found, _PROPOSED)
    found = _cdd_solve(lp)
    if found is None:
        raise ArithmeticError("cddlib's exact LP returned a solution that fails the exact check")  # a bug
    return (*found, _EXACT_LP)


# -- the two margin problems --------------------------------------------------------------------


def margin_problem(N, problem: str) -> _LP:
    """The LP of ``problem`` on normalised rows N, as ``max c.x`` s.t. ``A x <= b`` / ``A x = b``.

    ``MOTION``: x = (w, t); rows ``t - n_i w <= 0``, ``w_j <= 1``, ``-w_j <= 1``.
    ``WEIGHTS``: x = (lambda, t); rows ``N^T lambda = 0``, ``1^T lambda = 1``, ``t - lambda_i <= 0``.
    """
    n, g = len(N), len(N[0])
    one, zero = Fraction(1), Fraction(0)
    rows, rhs, eq = [], [], []
    if problem == MOTION:
        for r in N:
            rows.append((*(-x for x in r), one))
            rhs.append(zero)
            eq.append(False)
        for j in range(g):
            for s in (one, -one):
                rows.append((*(s if k == j else zero for k in range(g)), zero))
                rhs.append(one)
                eq.append(False)
        cost = (*([zero] * g), one)
    else:
        for j in range(g):
            rows.append((*(r[j] for r in N), zero))
            rhs.append(zero)
            eq.append(True)
        rows.append((*([one] * n), zero))
        rhs.append(one)
        eq.append(True)
        for i in range(n):
            rows.append((*(-one if k == i else zero for k in range(n)), one))
            rhs.append(zero)
            eq.append(False)
        cost = (*([zero] * n), one)
    return _LP(tuple(rows), tuple(rhs), tuple(eq), cost)


def _verdict_name(verdict) -> str:
    if hasattr(verdict, "verdict"):  # a Certification
        verdict = verdict.verdict
    name = verdict.value if isinstance(verdict, Verdict) else verdict
    if name not in (v.value for v in Verdict):
        raise InputError(f"verdict {verdict!r}: expected one of {', '.join(v.value for v in Verdict)} "
                         "(the first-order verdict; a grasp form-closed only at order 2 has margin 0: pass 'undetermined')")
    return name


def certified_margin(M, verdict, *, method: str = "auto", verify: bool = True) -> Margin:
    """The certified signed margin of ``M w >= 0`` for its first-order ``verdict`` (docs/margins.rst).

    Parameters
    ----------
    M : matrix
        The constraint matrix of eq. 34, rational (as :func:`symclosure.certify` accepts it).
    verdict : str, Verdict or Certification
        The first-order verdict (eq. 36-38). It is not trusted: if the LP's
        optimum contradicts it, :class:`~symclosure.errors.InputError` says so.
    method : {"auto", "exact"}
        ``"auto"``: HiGHS proposes the optimal basis, exact code proves it; ``"exact"``: cdd.gmp only.
    verify : bool
        Re-check the result with :func:`symclosure.verify.margin.check_margin` (default).

    Raises
    ------
    UnsupportedEntryError
        "margin not computed for irrational M: ..." when M has a transcendental entry, or
        when the proposed basis of an algebraic M cannot be proved optimal (no exact LP
        over number fields to fall back on). Algebraic M is solved over its number field.

    >>> certified_margin([[1, -1, 0], [-1, 0, 1], [0, 1, -1]], "undetermined").value  # eq. 47
    Fraction(0, 1)
    """
    if method not in ("auto", "exact"):
        raise InputError(f"method must be 'auto' or 'exact', got {method!r}")
    name = _verdict_name(verdict)
    given = verdict if hasattr(verdict, "certificate") else None  # a Certification: its motion may be reused
    if given is not None and M is getattr(given, "matrix", None) and isinstance(M, tuple):
        matrix = M  # the Certification's own M, already read by exact_matrix (symclosure.certify): not twice
    else:
        try:
            matrix = exact_matrix(M)
        except UnsupportedEntryError:
            matrix = exact_matrix(M, irrational=True)
    rational = is_rational_matrix(matrix)
    if not rational:
        return _checked(_algebraic_margin(matrix, name, given), verify)
    N = normalised_rows(matrix)
    return _checked(_margin(matrix, N, name, method, rational, given), verify)


def _margin(matrix, N, name: str, method: str, rational: bool, given=None) -> Margin:
    """The margin of normalised rows N (see :func:`certified_margin`), before the independent check."""
    n, g = len(N), len(N[0])
    problem = WEIGHTS if name == Verdict.FORM_CLOSED.value else MOTION
    basis = None
    if problem == WEIGHTS and len(basis := _basis_rows(matrix, g, rational)) < g:
        raise InputError(f"verdict 'form-closed' given, but rank M = {len(basis)} < g = {g}: "
                         "the grasp is not form-closed at first order (eq. 37)")
    lp = margin_problem(N, problem)
    try:
        x, z, used = _solve(lp, method) if rational else _solve_algebraic(lp)
    except ArithmeticError as exc:
        if not rational:  # a sign the oracle could not prove: reported by _algebraic_margin
            raise
        if problem == MOTION:  # always feasible and bounded: a failure is a bug
            raise
        raise InputError("verdict 'form-closed' given, but the weights problem has no optimum: no weights "
                         f"lambda >= 0 with lambda^T M = 0 and sum 1 exist (eq. 37; {exc})") from None
    if problem == MOTION:
        w, t = x[:g], x[g]
        primal, dual = {"motion": w, "t": t}, {"weights": z[:n]}
        value = -t
        if name == Verdict.NOT_FORM_CLOSED.value and not _sgn(t) > 0:
            raise InputError("verdict 'not-form-closed' given, but no motion is strict on every row: "
                             "the strict motion problem's optimum is 0 (eq. 36)")
        if name == Verdict.UNDETERMINED.value and _sgn(t) != 0:
            raise InputError(f"verdict 'undetermined' given, but the motion {[format_number(v) for v in w]} "
                             "is strict on every row: the grasp is not form-closed (eq. 36)")
        if name == Verdict.UNDETERMINED.value and all(_sgn(v) == 0 for v in w):
            # t = 0 proves no strict motion; a nonzero w with N w >= 0 proves C != {0} (eq. 38).
            w = _free_motion(matrix, N, given, rational)
            primal = {"motion": w, "t": t}
    else:
        lam, t = x[:n], x[n]
        primal, dual = {"weights": lam, "t": t}, {"motion": z[:g], "s": z[g]}
        value = t
        if not _sgn(t) > 0:
            raise InputError("verdict 'form-closed' given, but no weights are positive on every row (eq. 37)")
    return Margin(value=value, verdict=name, problem=problem, primal=primal, dual=dual, matrix=matrix, method=used,
                  basis_rows=None if basis is None else tuple(basis))


def _free_motion(matrix, N, given, rational: bool) -> tuple:
    """A nonzero w with N w >= 0 and ``max |w_j| = 1``: C is not {0}, so the grasp is not form-closed (eq. 38).

    Taken from the first-order certificate (``motion``, or a lineality vector or ray of the free cone) of the
    Certification passed in, else of :func:`symclosure.certify`; each is checked exactly here. When certify
    proves C = {0}, the claimed verdict 'undetermined' is wrong: :class:`~symclosure.errors.InputError`.
    """
    w = _motion_of(given, N, rational)
    if w is not None:
        return w
    from symclosure.core.dispatch import certify

    result = certify([list(row) for row in matrix])
    verdict = getattr(result, "verdict", None)
    if verdict is Verdict.FORM_CLOSED:
        raise InputError("verdict 'undetermined' given, but C = {w : M w >= 0} is {0} (rank M = g, positive "
                         "weights; symclosure.certify): the grasp is form-closed (eq. 37)")
    if verdict is None:  # Undecided: irrational M whose first order could not be decided
        raise UnsupportedEntryError(f"margin not computed for irrational M: no nonzero motion in C was proved "
                                    f"({getattr(result, 'reason', result)})")
    w = _motion_of(result, N, rational)
    if w is None:
        raise CertificateError(f"symclosure.certify says {verdict.value}, but no motion of its certificate has "
                               "N w >= 0 and w != 0 while the margin LP's optimum is 0; this is a bug, please "
                               "report it with the matrix")
    return w


def _motion_of(result, N, rational: bool):
    """The first candidate motion of a Certification that is complete, nonzero and in C, scaled to
    ``max |w_j| = 1``; None if there is none."""
    if result is None:
        return None
    cert, cone = getattr(result, "certificate", None), getattr(result, "free_cone", None)
    candidates = [getattr(cert, "motion", None)]
    if cone is not None:
        candidates += [*cone.lineality, *cone.rays]
    g = len(N[0])
    for v in candidates:
        if v is None or len(v) != g or any(x is None for x in v):
            continue  # absent, of another shape, or with solved entries (irrational paths)
        v = [Fraction(x) if isinstance(x, (int, Fraction)) else x for x in v]
        if not rational:
            v = [_sym(x) for x in v]
        best = None
        for x in v:
            if _sgn(x) != 0 and (best is None or _sgn(x * x - best * best) > 0):
                best = x
        if best is None:
            continue
        norm = best if _sgn(best) > 0 else -best
        w = tuple(x / norm for x in v) if rational else tuple(_tidy(x / norm) for x in v)
        if all(_sgn(_row_dot(row, w, rational)) >= 0 for row in N):
            return w
    return None


def _row_dot(row, w, rational: bool):
    if rational:
        return _dot(row, w)
    import sympy

    return _tidy(sum((_sym(a) * x for a, x in zip(row, w) if a != 0 and x != 0), sympy.Integer(0)))


def _tidy(x):
    from symclosure.exact.sign import tidy

    return tidy(x)


def _checked(result: Margin, verify: bool) -> Margin:
    if verify:
        from symclosure.verify.margin import check_margin

        check = check_margin(result.to_json())
        if not check.ok:
            raise CertificateError("symclosure found a margin that fails its own independent check; this is a bug, "
                                   f"please report it with the matrix: {'; '.join(check.problems)}")
    return result


def _algebraic_margin(matrix, name: str, given=None) -> Margin:
    """The margin of algebraic M; any failure to prove it becomes one UnsupportedEntryError line."""
    from symclosure.errors import SignUndecidable

    try:
        return _margin(matrix, _algebraic_normalised(matrix), name, "auto", False, given)
    except (InputError, CertificateError, UnsupportedEntryError):
        raise
    except SignUndecidable as exc:
        raise UnsupportedEntryError(f"margin not computed for irrational M: a sign could not be proved ({exc})") from None
    except Exception as exc:  # noqa: BLE001 - sympy's number-field machinery failing: no proof, so no margin
        raise UnsupportedEntryError(f"margin not computed for irrational M: {type(exc).__name__}: {exc}") from None


# -- irrational (algebraic) M ----------------------------------------------------------------------

#: Method label: the HiGHS basis solved over the entries' number field, signs by the sign oracle.
_ALGEBRAIC = "HiGHS basis, solved exactly over the entries' number field, signs proved (symclosure.exact.sign)"


def _sgn(v) -> int:
    """The proved sign of an exact number (a Fraction, or an algebraic sympy number through THE oracle)."""
    if isinstance(v, (Fraction, int)):
        return (v > 0) - (v < 0)
    p = getattr(v, "p", None)  # a sympy Rational (Integer, Zero, One, ...): its sign is its numerator's
    if isinstance(p, int) and getattr(v, "is_Rational", False):
        return (p > 0) - (p < 0)
    from symclosure.exact import interval
    from symclosure.exact.sign import sign

    try:  # the oracle's own first step: a finite Arb ball that excludes 0 proves the sign
        b = interval.enclose(v, interval.START_PRECISION)
    except (UnsupportedEntryError, ValueError, ZeroDivisionError, TypeError, AttributeError):
        b = None
    if b is not None and b.is_finite() and (b > 0 or b < 0):
        return 1 if b > 0 else -1

    return sign(v, "margin")


def _basis_rows(matrix, g: int, rational: bool) -> list[int]:
    """Independent rows of M, as many as its rank (pivots of the exact echelon form of M^T)."""
    if rational:
        return linalg.independent_rows([list(row) for row in matrix], g)
    from sympy.polys.matrices import DomainMatrix
    import sympy

    D = DomainMatrix.from_Matrix(sympy.Matrix([[_sym(x) for x in row] for row in matrix]).T, extension=True)
    return list(D.to_field().rref()[1])


def _sym(x):
    import sympy

    return sympy.Rational(x.numerator, x.denominator) if isinstance(x, (Fraction, int)) else x


def _algebraic_normalised(matrix):
    """Rows over their largest absolute entry, exactly (comparisons by the sign oracle); algebraic entries only."""
    from symclosure.core.algebraic import analyse
    from symclosure.exact.sign import tidy

    info = analyse(matrix)
    if not info.algebraic:
        raise UnsupportedEntryError(f"margin not computed for irrational M: {info.why_not}; the margin LP is solved "
                                    "exactly only over a number field (algebraic entries, docs/margins.rst)")
    out = []
    for row in matrix:
        row = [_sym(x) for x in row]
        best = None
        for x in row:
            if _sgn(x) == 0:
                continue
            if best is None or _sgn(x**2 - best**2) > 0:
                best = x
        norm = None if best is None else (best if _sgn(best) > 0 else -best)
        out.append(tuple(row) if norm is None else tuple(tidy(x / norm) for x in row))
    return tuple(out)


def _solve_algebraic(lp: _LP):
    """The HiGHS basis solved over the number field of the entries, then proved optimal with exact signs."""
    import sympy
    from sympy.polys.matrices import DomainMatrix

    from symclosure.exact.sign import tidy

    m, nv = len(lp.rows), len(lp.cost)
    A = np.array([[float(sympy.N(_sym(a), 30)) for a in row] for row in lp.rows], dtype=float)
    tight = _highs_basis(lp, A)
    if tight is None:
        raise UnsupportedEntryError("margin not computed for irrational M: HiGHS proposed no optimal basis, and "
                                    "symclosure has no exact LP over number fields to fall back on")
    full = sympy.Matrix([[_sym(a) for a in lp.rows[i]] + [_sym(lp.rhs[i])] for i in tight]
                        + [[_sym(c) for c in lp.cost] + [0]])
    D = DomainMatrix.from_Matrix(full, extension=True).to_field()
    B = D.extract(list(range(nv)), list(range(nv)))
    try:
        xs = B.lu_solve(D.extract(list(range(nv)), [nv]))
        zs = B.transpose().lu_solve(D.extract([nv], list(range(nv))).transpose())
    except Exception as exc:  # a singular basis (sympy's NonInvertibleMatrixError and kin)
        raise UnsupportedEntryError(f"margin not computed for irrational M: the proposed basis is singular ({exc})")
    x = tuple(tidy(v) for v in xs.to_Matrix())
    z = [sympy.Integer(0)] * m
    for k, i in enumerate(tight):
        z[i] = tidy(zs.to_Matrix()[k])
    for i, (row, b, eq) in enumerate(zip(lp.rows, lp.rhs, lp.eq)):
        if i in tight:
            continue  # solved: a.x = b exactly
        slack = tidy(_sym(b) - sum((_sym(a) * v for a, v in zip(row, x) if a != 0), sympy.Integer(0)))
        if (_sgn(slack) != 0) if eq else (_sgn(slack) < 0):
            raise UnsupportedEntryError("margin not computed for irrational M: the proposed basis is not feasible")
    if any(_sgn(z[i]) < 0 for i in tight if not lp.eq[i]):
        raise UnsupportedEntryError("margin not computed for irrational M: the proposed basis is not optimal")
    return x, tuple(z), _ALGEBRAIC
