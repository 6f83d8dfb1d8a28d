"""The five report formats of a catalogue audit: terminal table (rich), Markdown, CSV, LaTeX (booktabs), JSON.

This module and what it imports load only the standard library (the command
line reads :data:`FORMATS` while it builds its parser); rich is imported by
the terminal renderer when it runs.
"""

from __future__ import annotations

import csv
import io
import json
import sys

from symclosure.catalogue.rule import AGREES, DISAGREES, FAILS, MEETS, UNDECIDED
from symclosure.catalogue.schema import _UNKNOWN
from symclosure.errors import InputError

__all__ = ["FORMATS", "audit_command", "render"]

#: Report formats of :func:`render`.
FORMATS = ("table", "markdown", "csv", "latex", "json")


# ---------------------------------------------------------------------------------------
# Reports


def _cell(check: RuleCheck) -> str:
    if check.margin is None:
        return UNDECIDED
    return f"{check.status} ({check.margin:+d})"


def _count_text(value: int | None) -> str:
    return _UNKNOWN if value is None else str(value)


def _rows(audit: CatalogueAudit) -> tuple[list[str], list[list[str]]]:
    """Header and rows shared by the table, Markdown and LaTeX reports."""
    given = any(a.given is not None for a in audit.hands)
    header = ["Hand", "n_p", "n_u", "Unidirectional mechanisms", "Class (II.A.2)"]
    header += [f"eq. 54, d = {d}, n_c = n_p + 1" for d in audit.ds]
    if given:
        header += ["n_c given"] + [f"eq. 54, d = {d}, n_c given" for d in audit.ds]
    rows = []
    for a in audit.hands:
        h = a.hand
        row = [h.name, _count_text(h.n_p), _count_text(h.n_u), h.describe_mechanisms(), h.describe_classes()]
        row += [_cell(c) for c in a.assumed]
        if given:
            if a.given is None:
                row += ["not given"] + ["" for _ in audit.ds]
            else:
                row += [_count_text(a.given[0].n_c)] + [_cell(c) for c in a.given]
        rows.append(row)
    return header, rows


def _render_table(audit: CatalogueAudit) -> str:
    from rich.console import Console
    from rich.table import Table

    header, rows = _rows(audit)
    caption = "eq. 54: n_u + n_c >= n_p + d + 1 (necessary for 1st-order form-closure)"
    table = Table(title=audit.catalogue.title, caption=caption)
    for i, name in enumerate(header):
        table.add_column(name, justify="right" if name in ("n_p", "n_u", "n_c given") else "left")
    style = {MEETS: "green", FAILS: "red", UNDECIDED: "yellow"}
    for row in rows:
        verdict = [c.split(" (")[0] for c in row]
        table.add_row(*[f"[{style[v]}]{c}[/]" if v in style else c for v, c in zip(verdict, row)])
    claims = Table(title="The paper's claims, checked against the catalogue", show_lines=True)
    for name in ("Claim", "Status", "Quote", "What the catalogue implies"):
        claims.add_column(name)
    cstyle = {AGREES: "green", DISAGREES: "red", UNDECIDED: "yellow"}
    for c in audit.claims:
        claims.add_row(f"{c.claim.id}\n(§{c.claim.section})", f"[{cstyle[c.status]}]{c.status}[/]",
                       f"\u201c{c.claim.quote}\u201d",
                       c.finding + (f"\nNote: {c.claim.note}" if c.claim.note else ""))
    buffer = io.StringIO()
    console = Console(file=buffer, width=160, force_terminal=False, color_system=None, highlight=False)
    console.print(table)
    for line in audit.summary():
        console.print(line)
    if audit.claims:
        console.print(claims)
    return buffer.getvalue()


def _md(text: str) -> str:
    return text.replace("|", "\\|")


def _render_markdown(audit: CatalogueAudit) -> str:
    cat = audit.catalogue
    header, rows = _rows(audit)
    out = [f"# Audit: {cat.title}", "", f"Source: {cat.source}", "",
           "Rule (Krut et al. 2010, eq. 54): n_u + n_c >= n_p + d + 1, necessary for a "
           "1st-order form-closed grasp; with n_c = n_p + 1 it reads n_u >= d. "
           "Cells give the verdict and the margin n_u + n_c - (n_p + d + 1).", ""]
    out.append("| " + " | ".join(_md(h) for h in header) + " |")
    out.append("|" + "|".join("---:" if h in ("n_p", "n_u", "n_c given") else "---" for h in header) + "|")
    out += ["| " + " | ".join(_md(c) for c in row) + " |" for row in rows]
    out += [""] + [f"- {line}" for line in audit.summary()]
    if audit.claims:
        out += ["", "## Claims of the text, checked against the catalogue", ""]
        for c in audit.claims:
            out.append(f"- **{c.claim.id}** (§{c.claim.section}): **{c.status}**.")
            out.append(f"  > \u201c{c.claim.quote}\u201d")
            out.append("")
            out.append(f"  {c.finding}." + (f" *Note:* {c.claim.note}" if c.claim.note else ""))
            out.append("")
    return "\n".join(out).rstrip() + "\n"


def _render_csv(audit: CatalogueAudit) -> str:
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    header = ["hand", "n_p", "n_u", "mechanisms", "class"]
    for d in audit.ds:
        header += [f"margin_d{d}", f"verdict_d{d}"]
    header += ["n_c_given"] + [x for d in audit.ds for x in (f"margin_given_d{d}", f"verdict_given_d{d}")]
    writer.writerow(header)
    for a in audit.hands:
        h = a.hand
        row = [h.name, _blank(h.n_p), _blank(h.n_u), h.describe_mechanisms(), h.describe_classes()]
        for c in a.assumed:
            row += [_blank(c.margin), c.status]
        if a.given is None:
            row += [""] + ["", "not given"] * len(audit.ds)
        else:
            row += [_blank(a.given[0].n_c)] + [x for c in a.given for x in (_blank(c.margin), c.status)]
        writer.writerow(row)
    return buffer.getvalue()


def _blank(value: int | None) -> str:
    return "" if value is None else str(value)


_LATEX_SPECIAL = {"\\": r"\textbackslash{}", "&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#",
                  "_": r"\_", "{": r"\{", "}": r"\}", "~": r"\textasciitilde{}", "^": r"\textasciicircum{}",
                  "∅": r"$\emptyset$", "≥": r"$\geq$", "§": r"\S{}"}


def _tex(text: str) -> str:
    return "".join(_LATEX_SPECIAL.get(ch, ch) for ch in text)


def _render_latex(audit: CatalogueAudit) -> str:
    header, rows = _rows(audit)
    math = {"n_p": "$n_p$", "n_u": "$n_u$", "n_c given": "$n_c$ given"}
    head = []
    for h in header:
        if h in math:
            head.append(math[h])
        elif h == "Unidirectional mechanisms":
            head.append("Unidir.\\ mechanisms")
        elif h.startswith("eq. 54"):
            d = h.split("d = ")[1].split(",")[0]
            head.append(f"$d={d}$" + (", $n_c$ given" if h.endswith("given") else ""))
        else:
            head.append(_tex(h))
    # Text columns wrap so that the table fits a portrait page.
    width = {"Hand": "2.6cm", "Unidirectional mechanisms": "2cm", "Class (II.A.2)": "2.2cm"}
    align = "".join("r" if h in math else f"p{{{width.get(h, '1.1cm')}}}" for h in header)
    lines = [
        "% Generated by symclosure.catalogue; needs \\usepackage{booktabs}.",
        "\\begin{table}[htbp]",
        "\\centering",
        "\\scriptsize",
        "\\setlength{\\tabcolsep}{3pt}",
        f"\\caption{{{_tex(audit.catalogue.title)}: the count rule $n_u + n_c \\geq n_p + d + 1$ "
        "(eq.~54), with $n_c = n_p + 1$ unless stated; each cell gives the verdict and the "
        "margin $n_u + n_c - (n_p + d + 1)$.}",
        f"\\begin{{tabular}}{{{align}}}",
        "\\toprule",
        " & ".join(head) + " \\\\",
        "\\midrule",
    ]
    for row in rows:
        lines.append(" & ".join(_tex(c).replace("(-", "($-$") for c in row) + " \\\\")
    lines += ["\\bottomrule", "\\end{tabular}", "\\end{table}"]
    return "\n".join(lines) + "\n"


def render(audit: CatalogueAudit, format: str = "table") -> str:
    """The audit as text in one of :data:`FORMATS`.

    >>> from symclosure.catalogue import CATALOGUE_DIR, audit_catalogue, load_catalogue
    >>> audit = audit_catalogue(load_catalogue(CATALOGUE_DIR / "krut2010_table1.toml"), ds=(6,))
    >>> print(render(audit, "csv").splitlines()[4])
    Barrett Hand,7,6,worm drive (6),self-locking,0,meets,,,not given
    """
    if format == "json":
        return json.dumps(audit.to_json(), indent=2, ensure_ascii=False) + "\n"
    renderers = {"table": _render_table, "markdown": _render_markdown,
                 "csv": _render_csv, "latex": _render_latex}
    if format not in renderers:
        raise InputError(f"unknown report format {format!r}; use one of {', '.join(FORMATS)}")
    return renderers[format](audit)



# ---------------------------------------------------------------------------------------
# Command line (wired into ``symclosure audit`` by symclosure.cli)


def audit_command(args) -> int:
    """Run ``symclosure audit``: print the report to stdout, return 0.

    Bad input raises :class:`~symclosure.errors.InputError`.
    """
    from symclosure.catalogue.audit import MAX_OBJECT_DIMENSION, audit_catalogue, expected_dimension

    ds = tuple(args.d) if args.d else (6, 3)
    bad = [d for d in ds if isinstance(d, bool) or not isinstance(d, int) or not 1 <= d <= MAX_OBJECT_DIMENSION]
    if bad:
        raise InputError(f"--d {expected_dimension(str(bad[0]) if isinstance(bad[0], int) else repr(bad[0])[:20])}")
    from symclosure.catalogue.schema import load_catalogue

    audit = audit_catalogue(load_catalogue(args.catalogue), ds=tuple(dict.fromkeys(ds)))
    sys.stdout.write(render(audit, args.format))
    return 0
