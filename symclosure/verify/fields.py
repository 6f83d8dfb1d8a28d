"""Every field of a first-order report is checked or refused (shared by the rational and irrational checkers).

:func:`check_fields` refuses unknown keys, a ``g`` or ``constraints`` that is
not an int equal to M's shape (``true`` is not 1), an ``order`` other than 1,
names of the wrong length or type, free text that is not text, a
``free_cone`` on a form-closed or not-form-closed report, and certificate
entries that the verdict does not use. The evidence itself (motion, weights,
basis rows, free cone) is checked by :mod:`symclosure.verify.rational` and :mod:`symclosure.verify.irrational`.

>>> check_fields({"verdict": "form-closed", "g": True, "certificate": {}}, 2, 1)
'report says g = True; expected the integer 1 (the columns of M)'
"""

from __future__ import annotations

from symclosure.verify.inputs import echo

__all__ = ["MAX_PRECISION_BITS", "REPORT_KEYS", "check_fields"]

#: The keys a first-order report may have; any other is refused.
REPORT_KEYS = frozenset({"verdict", "order", "g", "constraints", "columns", "rows", "certificate", "equality_rows",
                         "free_cone", "path", "method", "precision", "scaling", "notes"})
_CERT_KEYS = {"motion", "weights", "basis_rows", "pivot_columns"}
_CONE_KEYS = {"lineality", "rays"}
#: Largest ``precision`` (bits) a report may state.
MAX_PRECISION_BITS = 1 << 24
_TEXT_CHARS = 100_000


def _text(x) -> bool:
    return isinstance(x, str) and len(x) <= _TEXT_CHARS


def check_fields(report: dict, n: int, g: int) -> str | None:
    """The first problem with the report's fields (not its evidence), or None."""
    unknown = sorted(map(str, set(report) - REPORT_KEYS))
    if unknown:
        return f"the report has the unknown key {echo(unknown[0])}; expected only {', '.join(sorted(REPORT_KEYS))}"
    for key, value, what in (("g", g, "the columns of M"), ("constraints", n, "the rows of M")):
        if key in report and (type(report[key]) is not int or report[key] != value):
            return f"report says {key} = {echo(report[key])}; expected the integer {value} ({what})"
    if "order" in report and (type(report["order"]) is not int or report["order"] != 1):
        return f"order is {echo(report['order'])}; a first-order report has order 1"
    for key, count in (("columns", g), ("rows", n)):
        names = report.get(key)
        if names is not None and (not isinstance(names, list) or len(names) != count
                                  or not all(_text(x) for x in names)):
            return f"{key} must be a list of {count} names"
    if "method" in report and not _text(report["method"]):
        return "method must be a string"
    notes = report.get("notes")
    if notes is not None and (not isinstance(notes, list) or not all(_text(x) for x in notes)):
        return "notes must be a list of strings"
    precision = report.get("precision")
    if precision is not None and (type(precision) is not int or not 0 < precision <= MAX_PRECISION_BITS):
        return f"precision must be null or a number of bits up to MAX_PRECISION_BITS = {MAX_PRECISION_BITS}"
    cert = report.get("certificate")
    if isinstance(cert, dict):
        unknown = sorted(map(str, set(cert) - _CERT_KEYS))
        if unknown:
            return f"the certificate has the unknown key {echo(unknown[0])}; expected only {', '.join(sorted(_CERT_KEYS))}"
        verdict = report.get("verdict")
        unused = {"form-closed": ("motion",), "not-form-closed": ("weights", "basis_rows", "pivot_columns")}
        for key in unused.get(verdict, ()) if isinstance(verdict, str) else ():  # a bad verdict is named later
            if cert.get(key) is not None:
                return f"a {verdict} certificate has no {key}"
        if report.get("path", "rational") == "rational" and cert.get("pivot_columns") is not None:
            return "pivot_columns belong to the algebraic path only"
    cone = report.get("free_cone")
    if cone is not None:
        if report.get("verdict") != "undetermined":
            return f"a {report.get('verdict')} report has no free cone (C = {{0}} or C has interior points)"
        if not isinstance(cone, dict) or set(cone) - _CONE_KEYS:
            return "free_cone must be an object with only 'lineality' and 'rays'"
    scaling = report.get("scaling")
    if scaling is not None:
        if report.get("path") != "scaled-to-rational":
            return "scaling belongs to the scaled-to-rational path only"
        if not isinstance(scaling, dict) or set(scaling) != {"rows", "columns"} or \
                not isinstance(scaling["rows"], list) or len(scaling["rows"]) != n or \
                not isinstance(scaling["columns"], list) or len(scaling["columns"]) != g:
            return f"scaling must be an object with 'rows' ({n} entries) and 'columns' ({g} entries)"
    return None
