"""Verdicts, certificates and their JSON form (DESIGN.md, "the three verdicts").

A :class:`Certification` is what :func:`symclosure.certify` returns: the verdict
on the cone :math:`C = \\{\\dot w : M \\dot w \\ge 0\\}` (eq. 36-38), the exact
certificate that proves it, and, for an undetermined grasp, the free cone itself.
Every exact number is a :class:`fractions.Fraction`; in JSON it is a string
such as ``"-7/2"``.

This module only holds data and converts it; the proof is checked by
:mod:`symclosure.verify.rational`, which shares no code with the solver.
"""

from __future__ import annotations

import contextlib
import enum
import json
import sys
from decimal import Decimal
from dataclasses import dataclass, field
from fractions import Fraction

from symclosure.errors import InputError
from symclosure.files import read_text

__all__ = [
    "Certificate",
    "Certification",
    "FreeCone",
    "Undecided",
    "Verdict",
    "format_number",
    "format_numbers",
    "read_report",
]

Vector = tuple[Fraction, ...]


class Verdict(str, enum.Enum):
    """The three first-order verdicts of Krut et al. (eq. 36-38)."""

    NOT_FORM_CLOSED = "not-form-closed"  # eq. 36: some motion is strictly feasible
    FORM_CLOSED = "form-closed"  # eq. 37: C = {0}
    UNDETERMINED = "undetermined"  # eq. 38: C != {0}, no strict motion

    def __str__(self) -> str:
        return self.value


@contextlib.contextmanager
def unlimited_digits():
    """Lift Python's limit on int/str conversions (4300 digits) for exact certificates.

    Exact certificates of matrices with large denominators legitimately hold
    integers of thousands of digits.
    """
    old = sys.get_int_max_str_digits()
    sys.set_int_max_str_digits(0)
    try:
        yield
    finally:
        sys.set_int_max_str_digits(old)


def read_report(path) -> object:
    """Read a saved JSON report exactly (numbers with a fraction part as Decimals).

    Raises :class:`~symclosure.errors.InputError` naming the file and what is wrong.
    """
    where = str(path)
    text = read_text(where, "a JSON report")
    try:
        return json.loads(text, parse_float=Decimal)
    except RecursionError:
        raise InputError(f"{where}: JSON nested too deeply; expected a report object") from None
    except json.JSONDecodeError as exc:
        raise InputError(f"{where}: not valid JSON (line {exc.lineno}, column {exc.colno}: {exc.msg})") from None


def format_number(x) -> str:
    """Write an exact number as the string used in reports and JSON.

    Rationals as ``"-7/2"``; on the irrational paths, algebraic numbers as a
    sympy expression that :func:`symclosure.exact.parse.parse_expression` reads back.

    >>> format_number(Fraction(-7, 2)), format_number(Fraction(3)), len(format_number(Fraction(10**5000)))
    ('-7/2', '3', 5001)
    """
    if not isinstance(x, (Fraction, int)) and type(x).__module__.startswith("sympy"):
        import sympy

        return sympy.sstr(x, order="none")  # unordered terms: fast, and still parsable
    with unlimited_digits():
        return str(x)


def format_numbers(values) -> list[str | None]:
    """:func:`format_number` of each entry (None stays None), under one lift of the digit limit.

    Rationals take a fast path: a 300 x 200 matrix of 12-digit entries is written
    in 0.08 s CPU, where one :func:`format_number` call per entry takes 0.22 s.

    >>> format_numbers([Fraction(-7, 2), 3, None, Fraction(10**5000)])[:3]
    ['-7/2', '3', None]
    """
    out = []
    with unlimited_digits():
        for x in values:
            t = type(x)
            if t is Fraction:
                out.append(str(x.numerator) if x.denominator == 1 else f"{x.numerator}/{x.denominator}")
            elif t is int:
                out.append(str(x))
            else:
                out.append(None if x is None else format_number(x))
    return out


def _vector_to_json(v: Vector | None) -> list[str] | None:
    # On the algebraic and interval paths an entry may be None: "solved" (see Certificate).
    return None if v is None else format_numbers(v)


def _vector_from_json(obj, what: str) -> Vector | None:
    if obj is None:
        return None
    if not isinstance(obj, list):
        raise InputError(f"{what}: expected a list of exact numbers as strings, got {type(obj).__name__}")
    out = []
    for j, x in enumerate(obj):
        if isinstance(x, bool) or not isinstance(x, (str, int)):
            raise InputError(f"{what}[{j}]: expected an exact number such as \"-7/2\", got {x!r}")
        try:
            with unlimited_digits():
                out.append(Fraction(x))
        except (ValueError, ZeroDivisionError):
            raise InputError(f"{what}[{j}]: {x!r} is not an exact rational number") from None
    return tuple(out)


@dataclass(frozen=True)
class Certificate:
    """The exact proof of a verdict (DESIGN.md).

    Attributes
    ----------
    motion : tuple of Fraction or None
        A grasp motion :math:`\\dot w`. For ``not-form-closed``,
        :math:`M \\dot w > 0` in every row; for ``undetermined``,
        :math:`\\dot w \\ne 0` and :math:`M \\dot w \\ge 0`, strictly in every row
        that is not an equality row.
    weights : tuple of Fraction or None
        Row weights :math:`\\lambda \\ge 0` with :math:`\\lambda^T M = 0`
        (Gordan's alternative: no strict motion exists). All positive for
        ``form-closed``; for ``undetermined`` their support is exactly the set
        of equality rows.
    basis_rows : tuple of int or None
        For ``form-closed``: ``g`` row indices whose ``g x g`` submatrix is
        nonsingular, so that rank M = g.
    pivot_columns : tuple of int or None
        Only on the ``algebraic`` path, for ``undetermined``: ``basis_rows``
        are then r equality rows and ``pivot_columns`` r columns J with
        ``M[basis_rows, J]`` nonsingular and rank of the equality rows = r.

    On the ``algebraic`` and ``interval`` paths (see docs/irrational.rst) an
    entry of ``weights`` or ``motion`` may be ``None``: it is *solved*, the
    unique solution of a stated linear system, so the vector is still exact.
    ``weights`` is None exactly on ``basis_rows`` B, where
    ``lambda_B^T M[B, J] = -sum_{i not in B} lambda_i M[i, J]`` (J =
    ``pivot_columns``, or every column); ``motion`` (and a lineality vector)
    is None exactly on J, where ``M[B, J] w_J = -M[B, F] w_F``.
    """

    motion: Vector | None = None
    weights: Vector | None = None
    basis_rows: tuple[int, ...] | None = None
    pivot_columns: tuple[int, ...] | None = None

    def to_json(self) -> dict:
        out = {
            "motion": _vector_to_json(self.motion),
            "weights": _vector_to_json(self.weights),
            "basis_rows": None if self.basis_rows is None else list(self.basis_rows),
        }
        if self.pivot_columns is not None:
            out["pivot_columns"] = list(self.pivot_columns)
        return out

    @classmethod
    def from_json(cls, obj: dict, where: str = "certificate") -> Certificate:
        if not isinstance(obj, dict):
            raise InputError(f"{where}: expected an object with 'motion', 'weights', 'basis_rows'")
        basis = obj.get("basis_rows")
        if basis is not None:
            if not isinstance(basis, list) or not all(
                isinstance(i, int) and not isinstance(i, bool) for i in basis
            ):
                raise InputError(f"{where}.basis_rows: expected a list of row indices (integers)")
            basis = tuple(basis)
        return cls(
            motion=_vector_from_json(obj.get("motion"), f"{where}.motion"),
            weights=_vector_from_json(obj.get("weights"), f"{where}.weights"),
            basis_rows=basis,
        )


@dataclass(frozen=True)
class FreeCone:
    """The free cone C of an undetermined grasp, as generators.

    ``C = { sum_j a_j lineality[j] + sum_k b_k rays[k] : a real, b >= 0 }``;
    every generator is a primitive integer vector.
    """

    lineality: tuple[Vector, ...] = ()
    rays: tuple[Vector, ...] = ()

    def to_json(self) -> dict:
        return {
            "lineality": [_vector_to_json(v) for v in self.lineality],
            "rays": [_vector_to_json(v) for v in self.rays],
        }

    @classmethod
    def from_json(cls, obj: dict, where: str = "free_cone") -> FreeCone:
        if not isinstance(obj, dict):
            raise InputError(f"{where}: expected an object with 'lineality' and 'rays'")
        lin = obj.get("lineality", [])
        rays = obj.get("rays", [])
        if not isinstance(lin, list) or not isinstance(rays, list):
            raise InputError(f"{where}: 'lineality' and 'rays' must be lists of vectors")
        return cls(
            lineality=tuple(_vector_from_json(v, f"{where}.lineality[{i}]") for i, v in enumerate(lin)),
            rays=tuple(_vector_from_json(v, f"{where}.rays[{i}]") for i, v in enumerate(rays)),
        )


@dataclass(frozen=True)
class Certification:
    """A checked first-order verdict on ``M w >= 0`` with its certificate.

    Attributes
    ----------
    verdict : Verdict
    matrix : tuple of tuple of Fraction
        The constraint matrix M (eq. 34), ``constraints x g``.
    certificate : Certificate
    equality_rows : tuple of int
        Rows with :math:`m_i \\dot w = 0` on all of C (empty unless undetermined,
        every row when form-closed).
    free_cone : FreeCone or None
        C itself when undetermined, else None.
    columns, rows : tuple of str
        Names of the motion components (columns) and of the constraints (rows).
    method : str
        How the certificate was found: ``"float proposal (HiGHS), exact check"``,
        ``"float proposal on a reduced basis (HiGHS), exact check"``, ``"exact simplex
        from a float basis"`` or ``"exact LP (cdd.gmp)"``. It never changes the verdict.
    order : int
        The order of the analysis; 1 here.
    path : str
        Which path decided: ``"rational"``, ``"scaled-to-rational"``,
        ``"algebraic"`` or ``"interval"`` (docs/irrational.rst). On the
        irrational paths ``matrix`` holds the exact entries (Fraction or
        sympy expression).
    notes : tuple of str
        Readable extras (the scaling, decimal enclosures of solved entries).
    precision : int or None
        Ball-arithmetic precision in bits at which the strict claims were
        proved (algebraic and interval paths).
    scaling : pair of tuples of str, or None
        Row and column scale factors of the ``scaled-to-rational`` path.
    rationalized : str or None
        Set when float input was rationalised on request
        (``certify(..., rationalize=...)``): what was replaced, and how. The
        same sentence is one of the ``notes``.
    """

    verdict: Verdict
    matrix: tuple[Vector, ...]
    certificate: Certificate
    equality_rows: tuple[int, ...] = ()
    free_cone: FreeCone | None = None
    columns: tuple[str, ...] = ()
    rows: tuple[str, ...] = ()
    method: str = ""
    order: int = 1
    path: str = "rational"
    notes: tuple[str, ...] = field(default=())
    precision: int | None = None
    scaling: tuple[tuple[str, ...], tuple[str, ...]] | None = None
    rationalized: str | None = None

    decided = True  # an Undecided answer has decided = False

    @property
    def g(self) -> int:
        """Dimension of the grasp configuration space (eq. 53)."""
        return len(self.columns)

    @property
    def constraints(self) -> int:
        """Number of unilateral constraints n_k (eq. 52)."""
        return len(self.matrix)

    def to_json(self) -> dict:
        """The report as a JSON-ready dict; exact numbers are strings, and M is embedded (``check REPORT``
        verifies against it alone)."""
        out = {
            "verdict": self.verdict.value,
            "order": self.order,
            "g": self.g,
            "constraints": self.constraints,
            "columns": list(self.columns),
            "rows": list(self.rows),
            "certificate": self.certificate.to_json(),
            "equality_rows": list(self.equality_rows),
            "free_cone": None if self.free_cone is None else self.free_cone.to_json(),
            "path": self.path,
            "method": self.method,
            "M": [format_numbers(row) for row in self.matrix],
        }
        if self.path != "rational":
            out["precision"] = self.precision
            if self.scaling is not None:
                out["scaling"] = {"rows": list(self.scaling[0]), "columns": list(self.scaling[1])}
        if self.path != "rational" or self.notes:
            out["notes"] = list(self.notes)
        return out

    def _repr_html_(self) -> str:
        """Jupyter: the verdict as the headline, M with its names, and the certificate (all escaped)."""
        from symclosure.core.display import certification_html

        return certification_html(self)

    def _repr_latex_(self) -> str:
        """Jupyter and LaTeX front ends: the verdict, M and the certificate as display math."""
        from symclosure.core.display import certification_latex

        return certification_latex(self)


@dataclass(frozen=True)
class Undecided:
    """The answer when the input is not exact enough to decide: never a verdict.

    Returned by :func:`symclosure.certify` only for irrational matrices: with
    transcendental entries, when ball arithmetic up to the documented precision
    limit cannot prove a strict verdict (typically M is degenerate, undetermined
    by eq. 38, which only an exact zero test can prove, or within
    ``2^-precision`` of a degenerate one); or with algebraic entries whose exact
    zero tests would need more than the documented limit of bits. ``reason``
    says which.

    Attributes
    ----------
    reason : str
        Why no verdict could be proved.
    needs : str
        What exact input would decide.
    precision : int
        The highest precision tried, in bits.
    matrix, columns, rows, path, rationalized
        As in :class:`Certification`.
    """

    reason: str
    needs: str
    precision: int
    matrix: tuple = ()
    columns: tuple[str, ...] = ()
    rows: tuple[str, ...] = ()
    path: str = "interval"
    rationalized: str | None = None

    decided = False

    def _repr_html_(self) -> str:
        """Jupyter: "undecided" (never a verdict), why, and what input would decide."""
        from symclosure.core.display import undecided_html

        return undecided_html(self)

    def _repr_latex_(self) -> str:
        from symclosure.core.display import undecided_latex

        return undecided_latex(self)

    def to_json(self) -> dict:
        return {
            "answer": "undecided",
            "verdict": None,
            "reason": self.reason,
            "needs": self.needs,
            "precision": self.precision,
            "g": len(self.columns),
            "constraints": len(self.matrix),
            "columns": list(self.columns),
            "rows": list(self.rows),
            "path": self.path,
        }
