"""First-order form-closure of ``M w >= 0``: :func:`certify`, the one entry point (eq. 36-38).

It reads M exactly (:mod:`symclosure.exact.parse`), sends rational M to the
rational path (:mod:`symclosure.core.rational`) and irrational M to the
algebraic and interval paths (:mod:`symclosure.core.algebraic`), and returns
nothing that the independent verifier (:mod:`symclosure.verify`) has not
re-checked.
"""

from __future__ import annotations

import logging
from dataclasses import replace

from symclosure.core.certificate import Certificate, Certification, Undecided, format_number
from symclosure.core.inputs import grasp_matrix, is_grasp, rationalize_matrix
from symclosure.core.rational import EXACT_LP, rational_pieces
from symclosure.errors import CertificateError, FloatInputError, InputError, ShapeError, UnsupportedEntryError
from symclosure.exact.parse import exact_matrix, is_rational_matrix
from symclosure.verify.rational import check_report

__all__ = ["certify", "default_names"]

_log = logging.getLogger(__name__)


def default_names(g: int, n: int) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """Column names ``w_1 .. w_g`` and row names ``c_1 .. c_n`` used when none are given.

    >>> default_names(2, 3)
    (('w_1', 'w_2'), ('c_1', 'c_2', 'c_3'))
    """
    return tuple(f"w_{j + 1}" for j in range(g)), tuple(f"c_{i + 1}" for i in range(n))


def _names(given, count: int, default: tuple[str, ...], what: str) -> tuple[str, ...]:
    if given is None:
        return default
    names = tuple(given)
    if len(names) != count:
        raise ShapeError(f"{len(names)} {what} names given for {count} {what}s")
    for k, name in enumerate(names):
        if not isinstance(name, str) or not name.strip():
            raise InputError(f"{what} name {k} is {name!r}; expected a non-empty string")
    if len(set(names)) != len(names):
        dup = next(x for x in names if names.count(x) > 1)
        raise InputError(f"{what} name {dup!r} is given twice; names must be unique")
    return names


def certify(M, columns=None, rows=None, *, at=None, method: str = "auto",
            rationalize=None) -> Certification | Undecided:
    """Decide and prove the first-order form-closure of ``M w >= 0`` (eq. 36-38).

    Parameters
    ----------
    M : matrix
        The constraint matrix of eq. 34, one row per unilateral constraint:
        a list of rows of int, :class:`~fractions.Fraction` or exact strings
        (``"-7/2"``, ``"0.125"``, ``"sqrt(3)/2"``, ``"cos(7/10)"``), a sympy
        Matrix with exact entries, or a NumPy integer or object array. Floats
        are refused unless ``rationalize`` is given. Or a grasp object of
        :mod:`symclosure.model` (a ``Grasp``, a ``Model`` read from a file, or
        a ``GraspMatrix``): M is then derived and evaluated exactly at ``at``
        (docs/python_api.rst).
    columns, rows : sequence of str, optional
        Names of the grasp motion components and of the constraints (a grasp
        object names them itself).
    at : mapping or sequence of str, optional
        For a grasp object only: the configuration, ``{"x_1": "-1/2",
        "theta_1": "30 deg"}`` or ``["x_1=-1/2", "theta_1=30deg"]``. A
        ``Model`` starts from its file's ``[configuration]``.
    method : {"auto", "exact"}
        ``"auto"`` lets a float LP propose the certificate (fast); ``"exact"``
        uses cdd.gmp's exact LPs only. The verdict is the same; both are checked.
    rationalize : {"exact"} or int, optional
        Accept float entries (and float configuration values) by replacing
        each, before anything is decided, with its exact binary value
        (``"exact"``) or the nearest fraction of denominator at most the given
        integer. The result's ``rationalized`` says what was done, and its
        notes (also in the JSON report) repeat it. Floats never decide.

    Returns
    -------
    Certification or Undecided
        The verdict with a certificate that the independent checker has
        verified. ``path`` says which path decided: ``"rational"``;
        ``"scaled-to-rational"``, ``"algebraic"`` or ``"interval"`` for
        irrational M (docs/irrational.rst). Only for irrational M can the answer
        be :class:`~symclosure.core.certificate.Undecided`, which is not a verdict: for
        transcendental entries near a degenerate matrix, or algebraic ones whose
        exact zero tests exceed the documented precision limit; it says why and
        what input would decide.

    Examples
    --------
    The gripper of Fig. 3c (eq. 41) is form-closed:

    >>> r = certify([[1, -1, 0], [-1, 0, 1], [0, 1, 0], [0, 0, -1]], columns=["u_x", "x_1", "x_2"])
    >>> r.verdict.value, r.certificate.weights, r.certificate.basis_rows
    ('form-closed', (Fraction(1, 1), Fraction(1, 1), Fraction(1, 1), Fraction(1, 1)), (0, 1, 2))

    The gripper of Fig. 3d at its centred position (eq. 47) is undetermined,
    free along u_x = x_1 = x_2:

    >>> r = certify([[1, -1, 0], [-1, 0, 1], [0, 1, -1]], columns=["u_x", "x_1", "x_2"])
    >>> r.verdict.value, r.free_cone.lineality
    ('undetermined', ((Fraction(1, 1), Fraction(1, 1), Fraction(1, 1)),))

    Eq. 55 as printed, with entries +-sqrt(3)/2, is undetermined: psi_z is free.

    >>> r = certify([[0, 1, 0], ["-sqrt(3)/2", "-1/2", 0], ["sqrt(3)/2", "-1/2", 0]])
    >>> r.verdict.value, r.path, r.free_cone.lineality
    ('undetermined', 'scaled-to-rational', ((Fraction(0, 1), Fraction(0, 1), Fraction(1, 1)),))
    """
    if method not in ("auto", "exact"):
        raise InputError(f"method must be 'auto' or 'exact', got {method!r}")
    try:
        if is_grasp(M):  # a hand model: derive M at the configuration (eq. 34)
            M, cols, rws, _name, note = grasp_matrix(M, at, rationalize)
            columns, rows = cols if columns is None else columns, rws if rows is None else rows
        elif at is not None:
            raise InputError(f"at= applies to a grasp object (Grasp, Model or GraspMatrix), not to a "
                             f"{type(M).__name__} matrix")
        else:
            M, note = rationalize_matrix(M, rationalize)
        result = _certify_exact(M, columns, rows, method)
    except FloatInputError as exc:
        if rationalize is not None:
            raise
        raise FloatInputError(f"{exc}; or let certify convert floats, saying so in its answer: "
                              "rationalize=\"exact\" (each float's binary value) or rationalize=N "
                              "(the nearest fraction with denominator <= N)") from None
    if note is not None:
        result = replace(result, rationalized=note, **({"notes": result.notes + (note,)}
                                                          if isinstance(result, Certification) else {}))
    return result


def _certify_exact(M, columns, rows, method: str) -> Certification | Undecided:
    try:
        matrix = exact_matrix(M)
    except UnsupportedEntryError:
        matrix = exact_matrix(M, irrational=True)
    n, g = len(matrix), len(matrix[0])
    default_cols, default_rows = default_names(g, n)
    columns = _names(columns, g, default_cols, "column")
    rows = _names(rows, n, default_rows, "row")

    if not is_rational_matrix(matrix):
        from symclosure.core.algebraic import certify_irrational  # the irrational paths (issue 3)

        _log.info("first order: M is %d x %d, irrational: the scaled-to-rational, algebraic and interval paths", n, g)
        result = certify_irrational(matrix, columns, rows, method)
        if isinstance(result, Undecided):
            _log.info("undecided: %s", result.reason)
            return result
        _log.info("%s on the %s path, found by %s", result.verdict.value, result.path, result.method)
    else:
        _log.info("first order: M is %d x %d, rational: %s", n, g,
                  "a float LP proposes, the exact rebuild checks" if method == "auto" else "exact LPs (cdd.gmp) only")
        verdict, E, weights, motion, basis_rows, free_cone, used = rational_pieces(matrix, g, method)
        if method == "auto" and used == EXACT_LP:
            _log.info("the float proposals gave no exact certificate: fallback to the exact LPs (cdd.gmp)")
        _log.info("%s, found by %s", verdict.value, used)
        result = Certification(
            verdict=verdict,
            matrix=matrix,
            certificate=Certificate(motion=motion, weights=weights, basis_rows=basis_rows),
            equality_rows=tuple(sorted(E)),
            free_cone=free_cone,
            columns=columns,
            rows=rows,
            method=used,
        )
    entries = result.matrix if result.path == "rational" else [[format_number(x) for x in row] for row in result.matrix]
    _log.info("independent verification (symclosure.verify)")
    check = check_report(entries, result.to_json())
    _log.debug("verified: %s", "; ".join(check.checked))
    if not check.ok:
        raise CertificateError(
            "symclosure found a certificate that fails its own independent check; this is a bug, "
            f"please report it with the matrix: {'; '.join(check.problems)}"
        )
    return result
