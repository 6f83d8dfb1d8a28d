r"""Rich display of results in Jupyter: ``_repr_html_`` and ``_repr_latex_`` (presentation only).

The exact verdict is the headline; then M (eq. 34) with the names of its
columns (:math:`\dot w`) and rows (the constraints), the weights
:math:`\lambda` as a last column and the motion :math:`\dot w` as a last row,
so the certificate reads beside the matrix it proves. Every name and entry is
escaped (HTML: :func:`html.escape`; LaTeX: :func:`tex_text`), long entries are
shortened with their length stated, and large matrices are cut at
:data:`MAX_ROWS` x :data:`MAX_COLUMNS` with the rest counted. Nothing here
decides anything: it formats what :func:`symclosure.certify` proved.

>>> from symclosure import certify
>>> html = certify([[1, -1], [-1, 1]], columns=["u_x", "<x>"])._repr_html_()
>>> "undetermined" in html and "&lt;x&gt;" in html and "<x>" not in html
True
>>> tex_text("a_b & 50%")
'\\text{a\\_b \\& 50\\%}'
"""

from __future__ import annotations

import html
from fractions import Fraction

__all__ = [
    "MAX_COLUMNS",
    "MAX_ENTRY_CHARS",
    "MAX_ROWS",
    "VERDICT_MEANING",
    "certification_html",
    "certification_latex",
    "clip_text",
    "entry_text",
    "matrix_html",
    "matrix_latex",
    "tex_text",
    "undecided_html",
    "undecided_latex",
]

#: Rows of M shown; the rest are counted, not drawn.
MAX_ROWS = 40
#: Columns of M shown; the rest are counted, not drawn.
MAX_COLUMNS = 24
#: Characters of one entry shown; a longer one is shortened, its length stated.
MAX_ENTRY_CHARS = 40

#: What each first-order verdict means (eq. 36-38).
VERDICT_MEANING = {
    "form-closed": "no grasp motion respects every constraint: C = {0} (eq. 37)",
    "not-form-closed": "the motion w shown has M w > 0 in every row: the grasp can move (eq. 36)",
    "undetermined": "C is not {0}, but no motion is strictly feasible (eq. 38): a higher order must decide",
}

_COLOUR = {"form-closed": "#1a7f37", "not-form-closed": "#b42318", "undetermined": "#9a6700"}


def clip_text(text: str, limit: int = MAX_ENTRY_CHARS) -> str:
    """``text`` shortened to about ``limit`` characters, saying how long it was.

    >>> clip_text("1" * 100, 20)
    '1111111111…1111 (100 chars)'
    """
    if len(text) <= limit:
        return text
    head = max(1, limit // 2)
    return f"{text[:head]}…{text[-max(1, limit // 5):]} ({len(text):,} chars)"


def entry_text(x) -> str:
    """An exact entry as text (``-7/2``, ``sqrt(3)/2``); None (a solved entry) as ``solved``."""
    if x is None:
        return "solved"
    if isinstance(x, (Fraction, int)):
        if abs(x.numerator if isinstance(x, Fraction) else x).bit_length() > 4 * MAX_ENTRY_CHARS or (
                isinstance(x, Fraction) and x.denominator.bit_length() > 4 * MAX_ENTRY_CHARS):
            return _big(x)
        return str(x)
    if type(x).__module__.startswith("sympy"):
        import sympy

        return clip_text(sympy.sstr(x, order="none"))
    return clip_text(str(x))


def _big(x) -> str:
    """A rational too long to print whole: its decimal digit counts (no int->str limit is hit)."""
    import math

    def digits(k: int) -> int:
        return max(1, int(abs(k).bit_length() * math.log10(2)))

    q = Fraction(x)
    sign = "-" if q < 0 else ""
    if q.denominator == 1:
        return f"{sign}(about {digits(q.numerator):,}-digit integer)"
    return f"{sign}(about {digits(q.numerator):,}-digit / {digits(q.denominator):,}-digit fraction)"


def tex_text(text: str) -> str:
    """Plain text inside LaTeX math, every special character escaped."""
    out = []
    for ch in str(text):
        if ch in "&%$#_{}":
            out.append("\\" + ch)
        elif ch == "\\":
            out.append(r"\textbackslash{}")
        elif ch == "^":
            out.append(r"\^{}")
        elif ch == "~":
            out.append(r"\~{}")
        elif ch == "\n":
            out.append(" ")
        else:
            out.append(ch)
    return r"\text{" + "".join(out) + "}"


def _tex_entry(x) -> str:
    if x is None:
        return tex_text("solved")
    import sympy

    if isinstance(x, Fraction):
        x = sympy.Rational(x.numerator, x.denominator)
    try:
        text = sympy.latex(sympy.sympify(x) if not isinstance(x, sympy.Basic) else x)
    except (TypeError, ValueError, sympy.SympifyError):
        return tex_text(entry_text(x))
    return text if len(text) <= 4 * MAX_ENTRY_CHARS else tex_text(entry_text(x))


def _e(x) -> str:
    return html.escape(str(x), quote=True)


def _vector(v) -> str:
    return "(" + ", ".join(entry_text(x) for x in v) + ")"


def matrix_html(matrix, columns=(), rows=(), *, right=None, right_name="", bottom=None, bottom_name="",
                mark_rows=()) -> str:
    """M as an HTML table with named columns and rows, an optional extra last column and last row.

    ``mark_rows`` (row indices) are flagged with a dagger (equality rows).
    """
    n = len(matrix)
    g = len(matrix[0]) if n else 0
    shown_rows, shown_cols = min(n, MAX_ROWS), min(g, MAX_COLUMNS)
    cell = 'style="padding:1px 8px;text-align:right;font-family:monospace"'
    head = 'style="padding:1px 8px;text-align:right;font-weight:normal;font-style:italic"'
    rcell = 'style="padding:1px 8px;text-align:right;font-family:monospace;border-left:1px solid #888"'
    rhead = 'style="padding:1px 8px;text-align:right;font-weight:normal;font-style:italic;border-left:1px solid #888"'
    out = ['<table style="border-collapse:collapse;margin:4px 0">', "<tr><th></th>"]
    out += [f"<th {head}>{_e(columns[j] if j < len(columns) else f'w_{j + 1}')}</th>" for j in range(shown_cols)]
    if g > shown_cols:
        out.append(f"<th {head}>… {g - shown_cols} more</th>")
    if right is not None:
        out.append(f"<th {rhead}>{_e(right_name)}</th>")
    out.append("</tr>")
    marks = set(mark_rows)
    for i in range(shown_rows):
        name = rows[i] if i < len(rows) else f"c_{i + 1}"
        out.append(f"<tr><th {head}>{_e(name)}{' †' if i in marks else ''}</th>")
        out += [f"<td {cell}>{_e(entry_text(matrix[i][j]))}</td>" for j in range(shown_cols)]
        if g > shown_cols:
            out.append(f"<td {cell}>…</td>")
        if right is not None:
            out.append(f"<td {rcell}>{_e(entry_text(right[i]))}</td>")
        out.append("</tr>")
    if n > shown_rows:
        out.append(f"<tr><th {head}>… {n - shown_rows} more rows</th></tr>")
    if bottom is not None:
        out.append(f'<tr style="border-top:1px solid #888"><th {head}>{_e(bottom_name)}</th>')
        out += [f"<td {cell}>{_e(entry_text(bottom[j]))}</td>" for j in range(shown_cols)]
        out.append("</tr>")
    out.append("</table>")
    return "".join(out)


def matrix_latex(matrix) -> str:
    r"""M as a LaTeX ``bmatrix`` (cut at :data:`MAX_ROWS` x :data:`MAX_COLUMNS`, with dots)."""
    n = len(matrix)
    g = len(matrix[0]) if n else 0
    lines = []
    for i in range(min(n, MAX_ROWS)):
        cells = [_tex_entry(matrix[i][j]) for j in range(min(g, MAX_COLUMNS))]
        if g > MAX_COLUMNS:
            cells.append(r"\cdots")
        lines.append(" & ".join(cells))
    if n > MAX_ROWS:
        lines.append(r"\vdots")
    return r"\begin{bmatrix}" + r" \\ ".join(lines) + r"\end{bmatrix}"


def _headline(verdict: str, order: int, extra: str = "") -> str:
    colour = _COLOUR.get(verdict, "#333")
    return (f'<p style="font-size:1.15em;margin:2px 0"><strong style="color:{colour}">{_e(verdict)}</strong>'
            f" (order {order}){_e(extra)}</p>")


def certification_html(r) -> str:
    """The HTML display of a first-order :class:`~symclosure.core.certificate.Certification`."""
    v = r.verdict.value
    c = r.certificate
    out = ['<div class="symclosure-result">', _headline(v, r.order, f": {VERDICT_MEANING.get(v, '')}")]
    out.append(f'<p style="margin:2px 0;color:#555">g = {r.g} grasp motions, {r.constraints} constraints; '
               f"path {_e(r.path)}, {_e(r.method)}</p>")
    right = c.weights if c.weights is not None else None
    out.append(matrix_html(r.matrix, r.columns, r.rows, right=right, right_name="λ (weights)",
                           bottom=c.motion, bottom_name="ẇ (motion)", mark_rows=r.equality_rows))
    items = []
    if c.weights is not None:
        cond = "all > 0" if v == "form-closed" else "≥ 0, not all 0"
        items.append(f"weights λ = {_vector(c.weights)}: λ<sup>T</sup> M = 0, {cond} (Gordan)")
    if c.basis_rows is not None:
        items.append(f"basis rows {', '.join(str(i) for i in c.basis_rows)}: a nonsingular g × g submatrix, so "
                     "rank M = g")
    if c.motion is not None:
        cond = "> 0 in every row" if v == "not-form-closed" else "≥ 0, ẇ ≠ 0"
        items.append(f"motion ẇ = {_e(_vector(c.motion))}: M ẇ {cond}")
    if r.equality_rows and v == "undetermined":
        items.append("† equality rows (m<sub>i</sub> ẇ = 0 on all of C): "
                     + _e(", ".join(r.rows[i] if i < len(r.rows) else str(i) for i in r.equality_rows)))
    if r.free_cone is not None:
        fc = r.free_cone
        parts = [f"line {_e(_vector(x))}" for x in fc.lineality[:MAX_ROWS]]
        parts += [f"ray {_e(_vector(x))}" for x in fc.rays[:MAX_ROWS]]
        more = len(fc.lineality) + len(fc.rays) - len(parts)
        items.append("free cone C: " + "; ".join(parts) + (f"; … {more} more" if more > 0 else ""))
    items += [f"note: {_e(clip_text(x, 400))}" for x in r.notes]
    out.append("<ul style=\"margin:2px 0\">" + "".join(f"<li>{x}</li>" for x in items) + "</ul>")
    out.append("<p style=\"margin:2px 0;color:#555\">checked by the independent verifier "
               "(symclosure.verify)</p></div>")
    return "".join(out)


def certification_latex(r) -> str:
    """The LaTeX display (one ``$$ ... $$`` block) of a first-order certification."""
    v = r.verdict.value
    c = r.certificate
    parts = [tex_text(f"{v} (order {r.order}):") + r"\quad M = " + matrix_latex(r.matrix)]
    if c.weights is not None:
        parts.append(r"\lambda = " + matrix_latex([[x] for x in c.weights]) + r"^{T} M = 0")
    if c.motion is not None:
        parts.append(r"\dot w = " + matrix_latex([[x] for x in c.motion]))
    return "$$" + r",\quad ".join(parts) + "$$"


def undecided_html(u) -> str:
    """The HTML display of :class:`~symclosure.core.certificate.Undecided`: not a verdict."""
    out = ['<div class="symclosure-result">',
           '<p style="font-size:1.15em;margin:2px 0"><strong>undecided</strong> (no verdict)</p>',
           f"<p style=\"margin:2px 0\">{_e(clip_text(u.reason, 2000))}</p>",
           f"<p style=\"margin:2px 0\">needs: {_e(clip_text(u.needs, 2000))}</p>",
           f"<p style=\"margin:2px 0;color:#555\">tried up to {u.precision} bits; path {_e(u.path)}</p>"]
    if u.matrix:
        out.append(matrix_html(u.matrix, u.columns, u.rows))
    if u.rationalized:
        out.append(f"<p>note: {_e(u.rationalized)}</p>")
    return "".join(out) + "</div>"


def undecided_latex(u) -> str:
    return "$$" + tex_text("undecided (no verdict): " + clip_text(u.reason, 300)) + (
        r"\quad M = " + matrix_latex(u.matrix) if u.matrix else "") + "$$"
