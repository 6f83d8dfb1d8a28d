"""Readable reports of a :class:`~symclosure.core.certificate.Certification`."""

from __future__ import annotations

from fractions import Fraction

from symclosure.core.certificate import Certification, Undecided, Verdict

__all__ = ["MAX_PRINTED_ENTRIES", "configuration_line", "describe_direction", "matrix_lines", "summary",
           "undecided_summary", "vector"]

#: Largest M (rows x columns) printed row by row in a summary; a larger one is only described.
MAX_PRINTED_ENTRIES = 400

_MEANING = {
    Verdict.NOT_FORM_CLOSED: "a grasp motion satisfies every constraint strictly (eq. 36)",
    Verdict.FORM_CLOSED: "no grasp motion but 0 satisfies the constraints: C = {0} (eq. 37)",
    Verdict.UNDETERMINED: "C is not {0} but no motion is strict in every row (eq. 38): "
    "first order cannot decide, higher-order analysis is needed",
}


def vector(v) -> str:
    """A vector as ``(a, b, c)``; ``None`` entries (solved from the basis on the irrational paths) as ``solved``.

    >>> from fractions import Fraction
    >>> vector([Fraction(1, 2), 0, None])
    '(1/2, 0, solved)'
    """
    return "(" + ", ".join("solved" if x is None else _text(x) for x in v) + ")"


def _text(x) -> str:
    from symclosure.core.certificate import format_number

    return x if isinstance(x, str) else format_number(x)


def configuration_line(configuration: dict) -> str:
    """The exact configuration as ``name = value`` pairs, in the model's order.

    >>> configuration_line({"u_x": "0", "theta_1": "30deg"})
    'configuration: u_x = 0, theta_1 = 30deg'
    >>> configuration_line({})
    'configuration: (no coordinates: M does not depend on any)'
    """
    if not configuration:
        return "configuration: (no coordinates: M does not depend on any)"
    return "configuration: " + ", ".join(f"{k} = {v}" for k, v in configuration.items())


def matrix_lines(M, columns, rows, title: str = "M (eq. 34)") -> list[str]:
    """M row by row, entries aligned, each row followed by its constraint's name.

    >>> print("\\n".join(matrix_lines([[1, -1], ["-1/2", 0]], ["u_x", "x_1"], ["left", "right"])))
    M (eq. 34): 2 rows over (u_x, x_1)
      (   1, -1)   left
      (-1/2,  0)   right
    """
    n, g = len(M), len(M[0]) if len(M) else 0
    head = f"{title}: {n} rows over ({', '.join(columns)})"
    if n * g > MAX_PRINTED_ENTRIES:
        return [f"{head}: {n} x {g} entries, more than MAX_PRINTED_ENTRIES = {MAX_PRINTED_ENTRIES} "
                "(symclosure.report); --json embeds M"]
    cells = [[_text(M[i][j]) for j in range(g)] for i in range(n)]
    widths = [max(len(cells[i][j]) for i in range(n)) for j in range(g)]
    out = [head]
    for i in range(n):
        entries = ", ".join(c.rjust(w) for c, w in zip(cells[i], widths))
        out.append(f"  ({entries})   {rows[i]}")
    return out


def _products(result: Certification, v) -> str:
    """M v for the report: exact on the rational path, decimal enclosures otherwise."""
    if result.path == "rational":
        return vector([sum((a * b for a, b in zip(row, v)), Fraction(0)) for row in result.matrix])
    if any(x is None for x in v):
        return "(solved entries: proved by ball arithmetic)"
    from symclosure.exact.interval import enclose

    out = []
    for row in result.matrix:
        s = sum((enclose(a, 64) * enclose(b, 64) for a, b in zip(row, v)), enclose(Fraction(0), 64))
        out.append("0" if s.is_zero() else "~" + s.str(6, radius=False))
    return "(" + ", ".join(out) + ")"


def describe_direction(v, columns) -> str:
    """Say a free direction with the column names.

    >>> describe_direction([1, 1, 1], ["u_x", "x_1", "x_2"])
    'u_x = x_1 = x_2'
    >>> describe_direction([0, 0, 1], ["u_x", "u_y", "psi_z"])
    'psi_z free, u_x = u_y = 0'
    >>> describe_direction([2, -1, 0], ["a", "b", "c"])
    'a : b = 2 : -1, c = 0'
    """
    nonzero = [(c, Fraction(x)) for c, x in zip(columns, v) if x != 0]
    zero = [c for c, x in zip(columns, v) if x == 0]
    if len(nonzero) == 1:
        text = f"{nonzero[0][0]} free"
    elif len({x for _, x in nonzero}) == 1:
        text = " = ".join(c for c, _ in nonzero)
    else:
        text = " : ".join(c for c, _ in nonzero) + " = " + " : ".join(str(x) for _, x in nonzero)
    if zero:
        text += ", " + " = ".join(zero) + " = 0"
    return text


def summary(result: Certification, title: str = "", header=()) -> str:
    """The human-readable report printed by ``symclosure certify``; ``header`` lines follow the title.

    >>> from symclosure.core.dispatch import certify
    >>> r = certify([[1, -1, 0], [-1, 0, 1], [0, 1, 0], [0, 0, -1]], columns=["u_x", "x_1", "x_2"])
    >>> print(summary(r, "eq. 41"))  # doctest: +ELLIPSIS
    eq. 41
    verdict: form-closed (order 1)
    ...
      weights lambda = (1, 1, 1, 1)   > 0, lambda^T M = 0
      basis rows 0, 1, 2 (c_1, c_2, c_3): nonsingular, rank M = g
    ...
    """
    cert = result.certificate
    cols = ", ".join(result.columns)
    out = []
    if title:
        out.append(title)
    out.extend(header)
    out.append(f"verdict: {result.verdict.value} (order {result.order})")
    out.append(f"  {_MEANING[result.verdict]}")
    out.append(f"g = {result.g} grasp motion components ({cols}); {result.constraints} unilateral constraints")
    out.append("certificate (verified by the independent exact checker):")
    if result.verdict is Verdict.NOT_FORM_CLOSED:
        out.append(f"  motion  w = {vector(cert.motion)}   over ({cols})")
        out.append(f"  M w     = {_products(result, cert.motion)}   > 0 in every row")
    elif result.verdict is Verdict.FORM_CLOSED:
        out.append(f"  weights lambda = {vector(cert.weights)}   > 0, lambda^T M = 0")
        basis = ", ".join(result.rows[i] for i in cert.basis_rows)
        out.append(f"  basis rows {', '.join(map(str, cert.basis_rows))} ({basis}): nonsingular, rank M = g")
    else:
        out.append(f"  weights lambda = {vector(cert.weights)}   >= 0, lambda^T M = 0: no strict motion (Gordan)")
        out.append(f"  motion  w = {vector(cert.motion)}   M w = {_products(result, cert.motion)} >= 0")
        eq = ", ".join(result.rows[i] for i in result.equality_rows)
        out.append(f"equality rows (zero on every free motion): {eq}")
        if result.free_cone is None:
            out.append("free cone C: not computed on this path (see docs/irrational.rst)")
        else:
            out.append("free cone C:")
        for v in result.free_cone.lineality if result.free_cone else ():
            out.append(f"  free line  w = t {vector(v)}, t real:  {describe_direction(v, result.columns)}")
        for v in result.free_cone.rays if result.free_cone else ():
            out.append(f"  free ray   w = t {vector(v)}, t >= 0:  {describe_direction(v, result.columns)}")
    if result.path == "rational":
        out.append(f"found by: {result.method}; decided exactly ({result.path})")
    else:
        for note in result.notes:
            out.append(f"  {note}")
        bits = f", ball arithmetic at {result.precision} bits" if result.precision else ""
        out.append(f"found by: {result.method}; decided exactly on the {result.path} path{bits}")
    return "\n".join(out)


def undecided_summary(answer: Undecided, title: str = "") -> str:
    """The report of an :class:`~symclosure.core.certificate.Undecided` answer (not a verdict).

    >>> print(undecided_summary(Undecided(reason="M is degenerate", needs="exact entries", precision=4096)))
    undecided (no verdict): the input is not exact enough to decide
      why: M is degenerate
      precision reached: 4096 bits (interval path)
      would decide: exact entries
    """
    out = [title] if title else []
    out.append("undecided (no verdict): the input is not exact enough to decide")
    out.append(f"  why: {answer.reason}")
    out.append(f"  precision reached: {answer.precision} bits ({answer.path} path)")
    out.append(f"  would decide: {answer.needs}")
    return "\n".join(out)
