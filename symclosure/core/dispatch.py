"""First-order form-closure of ``M w >= 0``: :func:`certify`, the one entry point (eq. 36-38).

It reads M exactly (:mod:`symclosure.exact.parse`), sends rational M to the
rational path (:mod:`symclosure.core.rational`) and irrational M to the
algebraic and interval paths (:mod:`symclosure.core.algebraic`), and returns
nothing that the independent verifier (:mod:`symclosure.verify`) has not
re-checked.
"""

from __future__ import annotations

from symclosure.core.certificate import Certificate, Certification, Undecided, format_number
from symclosure.core.rational import rational_pieces
from symclosure.errors import CertificateError, InputError, ShapeError, UnsupportedEntryError
from symclosure.exact.parse import exact_matrix, is_rational_matrix
from symclosure.verify.rational import check_report

__all__ = ["certify", "default_names"]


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


def certify(M, columns=None, rows=None, *, method: str = "auto") -> Certification | Undecided:
    """Decide and prove the first-order form-closure of ``M w >= 0`` (eq. 36-38).

    Parameters
    ----------
    M : matrix
        The constraint matrix of eq. 34, one row per unilateral constraint:
        a list of rows of int, :class:`~fractions.Fraction` or exact strings
        (``"-7/2"``, ``"0.125"``, ``"sqrt(3)/2"``, ``"cos(7/10)"``), a sympy
        Matrix with exact entries, or a NumPy integer or object array. Floats
        are refused.
    columns, rows : sequence of str, optional
        Names of the grasp motion components and of the constraints.
    method : {"auto", "exact"}
        ``"auto"`` lets a float LP propose the certificate (fast); ``"exact"``
        uses cdd.gmp's exact LPs only. The verdict is the same; both are checked.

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
        matrix = exact_matrix(M)
    except UnsupportedEntryError:
        matrix = exact_matrix(M, irrational=True)
    n, g = len(matrix), len(matrix[0])
    default_cols, default_rows = default_names(g, n)
    columns = _names(columns, g, default_cols, "column")
    rows = _names(rows, n, default_rows, "row")

    if not is_rational_matrix(matrix):
        from symclosure.core.algebraic import certify_irrational  # the irrational paths (issue 3)

        result = certify_irrational(matrix, columns, rows, method)
        if isinstance(result, Undecided):
            return result
    else:
        verdict, E, weights, motion, basis_rows, free_cone, used = rational_pieces(matrix, g, method)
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
    check = check_report(entries, result.to_json())
    if not check.ok:
        raise CertificateError(
            "symclosure found a certificate that fails its own independent check; this is a bug, "
            f"please report it with the matrix: {'; '.join(check.problems)}"
        )
    return result
