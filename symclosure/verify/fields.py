"""Every field of a first-order report is checked or refused (shared by the rational and irrational checkers).

:func:`check_fields` refuses unknown keys, a ``g`` or ``constraints`` that is
not an int equal to M's shape (``true`` is not 1), an ``order`` other than 1,
names of the wrong length or type, free text that is not text, a
``free_cone`` on a form-closed or not-form-closed report, certificate
entries that the verdict does not use (``basis_rows`` of an undetermined
rational certificate among them), and a ``scaling`` off the
scaled-to-rational path or missing on it (its claim, diag(rows) M diag(columns)
rational with factors > 0, is proved by :mod:`symclosure.verify.irrational`).
``precision`` (an int up to MAX_PRECISION_BITS, or null) is the solver's record
of its ball precision: no checker uses it, and no value of it can change a
verdict, since every claim is proved at the checker's own precision. The evidence itself (motion, weights,
basis rows, free cone) is checked by :mod:`symclosure.verify.rational` and :mod:`symclosure.verify.irrational`.

A report of ``certify MODEL --json`` also embeds ``M`` (exact strings, as the
matrix files write them) and ``model`` (its name, the sha256 of the file's
bytes, the exact configuration): :func:`check_model` checks the second,
:func:`embedded_matrix` reads the first, and :func:`same_matrix` says whether
it is the matrix checked (``symclosure check`` without ``--matrix`` checks the
certificate against the embedded M itself).

>>> check_fields({"verdict": "form-closed", "g": True, "certificate": {}}, 2, 1)
'report says g = True; expected the integer 1 (the columns of M)'
>>> check_fields({"verdict": "form-closed", "M": [["1", "2"]]}, 2, 2)
'the embedded M has 1 rows; expected 2 (the rows of the matrix checked)'
>>> check_model({"name": "gripper", "sha256": "00", "configuration": {}})
'model.sha256 must be 64 lowercase hexadecimal digits (the sha256 of the model file)'
"""

from __future__ import annotations

import re
import sys
from fractions import Fraction

from symclosure.verify.inputs import MAX_ENTRY_CHARS, MAX_MATRIX_ENTRIES, echo

__all__ = ["MAX_CONFIGURATION_ENTRIES", "MAX_PRECISION_BITS", "MODEL_KEYS", "REPORT_KEYS", "check_fields",
           "check_model", "embedded_matrix", "same_matrix"]

#: The keys a first-order report may have; any other is refused.
REPORT_KEYS = frozenset({"verdict", "order", "g", "constraints", "columns", "rows", "certificate", "equality_rows",
                         "free_cone", "path", "method", "precision", "scaling", "notes", "M", "model"})
#: The keys of a report's ``model`` block (``file`` is optional); any other is refused.
MODEL_KEYS = frozenset({"name", "file", "sha256", "configuration", "parameters"})
#: Most coordinates of an embedded configuration.
MAX_CONFIGURATION_ENTRIES = 10_000
_SHA256 = re.compile(r"[0-9a-f]{64}")
_IDENT = re.compile(r"[^\W\d]\w*")
_RATIONAL = re.compile(r"[+-]?\d+(/\d+)?")
_CERT_KEYS = {"motion", "weights", "basis_rows", "pivot_columns"}
_CONE_KEYS = {"lineality", "rays"}
#: Largest ``precision`` (bits) a report may state.
MAX_PRECISION_BITS = 1 << 24
_TEXT_CHARS = 100_000


def _text(x) -> bool:
    return isinstance(x, str) and len(x) <= _TEXT_CHARS


def check_model(model) -> str | None:
    """The first problem with a report's ``model`` block (name, sha256, exact configuration, parameters), or None.

    The block says which model M was derived from; the verifier cannot re-derive
    M (that takes the derivation code: ``symclosure check REPORT --model FILE``).
    """
    if not isinstance(model, dict):
        return "model must be an object with name, sha256 and configuration"
    unknown = sorted(map(str, set(model) - MODEL_KEYS))
    if unknown:
        return f"model has the unknown key {echo(unknown[0])}; expected only {', '.join(sorted(MODEL_KEYS))}"
    missing = sorted({"name", "sha256", "configuration"} - set(model))
    if missing:
        return f"model has no {missing[0]}; expected name, sha256 and configuration"
    for key in ("name", "file"):
        if key in model and not _text(model[key]):
            return f"model.{key} must be a string of at most {_TEXT_CHARS:,} characters"
    if not isinstance(model["sha256"], str) or not _SHA256.fullmatch(model["sha256"]):
        return "model.sha256 must be 64 lowercase hexadecimal digits (the sha256 of the model file)"
    return (_exact_table(model["configuration"], "configuration", "coordinate", '"1/2", "30deg"')
            or _exact_table(model.get("parameters", {}), "parameters", "parameter", '"3/2"'))


def _exact_table(table, key: str, noun: str, example: str) -> str | None:
    """The first problem with ``model.<key>``, an object of names to exact values as text, or None."""
    if not isinstance(table, dict) or len(table) > MAX_CONFIGURATION_ENTRIES:
        return f"model.{key} must be an object of at most {MAX_CONFIGURATION_ENTRIES:,} {noun}s"
    for name, value in table.items():
        if not _IDENT.fullmatch(name) or len(name) > 200:
            return f"model.{key} has the key {echo(name)}; expected a {noun} name (letters, digits, _)"
        if not isinstance(value, str) or not value.strip() or len(value) > MAX_ENTRY_CHARS:
            return f"model.{key}.{name} must be an exact value as a non-empty string (e.g. {example})"
    return None


def _matrix_shape(M, n: int | None = None, g: int | None = None) -> str | None:
    if not isinstance(M, list) or not M or not all(isinstance(row, list) and row for row in M):
        return "the embedded M must be a non-empty list of non-empty rows"
    if n is not None and len(M) != n:
        return f"the embedded M has {len(M)} rows; expected {n} (the rows of the matrix checked)"
    width = len(M[0]) if g is None else g
    if len(M) * width > MAX_MATRIX_ENTRIES:
        return f"the embedded M has {len(M)} x {width} entries, beyond the verifier's limit MAX_MATRIX_ENTRIES"
    for i, row in enumerate(M):
        if len(row) != width:
            return (f"the embedded M's row {i} has {len(row)} entries; expected {width} "
                    "(the columns of the matrix checked)")
        for j, x in enumerate(row):
            if not isinstance(x, str) or not x.strip() or len(x) > MAX_ENTRY_CHARS:
                return f"the embedded M's entry [{i}][{j}] is {echo(x)}; expected an exact number as a string"
    return None


def embedded_matrix(report) -> list[list[str]]:
    """The M a report embeds, checked for shape and entry type; ValueError (one line) if absent or malformed.

    >>> embedded_matrix({"M": [["1", "-1/2"]]})
    [['1', '-1/2']]
    >>> embedded_matrix({"verdict": "form-closed"})
    Traceback (most recent call last):
      ...
    ValueError: the report embeds no M (it was made before reports embedded M)
    """
    if not isinstance(report, dict) or "M" not in report:
        raise ValueError("the report embeds no M (it was made before reports embedded M)")
    problem = _matrix_shape(report["M"])
    if problem:
        raise ValueError(problem)
    return [list(row) for row in report["M"]]


def _rational(x) -> Fraction | None:
    """x as a Fraction if it is an int, a Fraction or the text of a rational (nonzero denominator)."""
    if isinstance(x, (int, Fraction)) and not isinstance(x, bool):
        return Fraction(x)
    if not isinstance(x, str) or len(x) > MAX_ENTRY_CHARS:
        return None
    text = "".join(x.split())
    if not _RATIONAL.fullmatch(text):
        return None
    old = sys.get_int_max_str_digits()
    sys.set_int_max_str_digits(0)  # bounded by MAX_ENTRY_CHARS above
    try:
        num, _, den = text.partition("/")
        return None if den and int(den) == 0 else Fraction(int(num), int(den or 1))
    finally:
        sys.set_int_max_str_digits(old)


def _same_entry(a, b) -> bool:
    if isinstance(a, str) and isinstance(b, str) and "".join(a.split()) == "".join(b.split()):
        return True
    qa, qb = _rational(a), _rational(b)
    return qa is not None and qb is not None and qa == qb


def same_matrix(A, B) -> str | None:
    """None when the matrices are equal entry by entry, else the first difference.

    Entries are texts (or ints and Fractions). They are equal when their texts are (spaces aside) or when both are
    rationals of equal value; two different texts of one irrational number
    are reported as a difference (equality not proved), never assumed.

    >>> same_matrix([["1/2", "0"]], [["2/4", " 0 "]]) is None
    True
    >>> same_matrix([["1", "0"]], [["1", "1"]])
    "entry [0][1] differs: '0' against '1'"
    """
    if len(A) != len(B):
        return f"{len(A)} rows against {len(B)}"
    for i, (ra, rb) in enumerate(zip(A, B)):
        if len(ra) != len(rb):
            return f"row {i} has {len(ra)} entries against {len(rb)}"
        for j, (a, b) in enumerate(zip(ra, rb)):
            if not _same_entry(a, b):
                return f"entry [{i}][{j}] differs: {echo(a, 40)} against {echo(b, 40)}"
    return None


def check_fields(report: dict, n: int, g: int, matrix=None) -> str | None:
    """The first problem with the report's fields (not its evidence), or None.

    An embedded ``M`` must have the shape n x g of the matrix checked and exact
    strings as entries, and, when ``matrix`` (the rows checked: strings, ints or
    Fractions) is given, equal it (:func:`same_matrix`); a ``model`` block is
    checked by :func:`check_model`.
    """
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
        if report.get("path", "rational") == "rational" and verdict == "undetermined" and \
                cert.get("basis_rows") is not None:  # the rational checker proves rank M from the free cone
            return "an undetermined certificate on the rational path has no basis_rows (it must be null)"
    if "M" in report:
        problem = _matrix_shape(report["M"], n, g)
        if problem:
            return problem
        if matrix is not None:
            problem = same_matrix(report["M"], [list(row) for row in matrix])
            if problem:
                return f"the embedded M is not the matrix checked ({problem})"
    if "model" in report:
        if "M" not in report:
            return "a report with a model block must embed the M derived from it"
        problem = check_model(report["model"])
        if problem:
            return problem
    cone = report.get("free_cone")
    if cone is not None:
        if report.get("verdict") != "undetermined":
            return f"a {report.get('verdict')} report has no free cone (C = {{0}} or C has interior points)"
        if not isinstance(cone, dict) or set(cone) - _CONE_KEYS:
            return "free_cone must be an object with only 'lineality' and 'rays'"
    scaling = report.get("scaling")
    if scaling is None and report.get("path") == "scaled-to-rational":
        return "a scaled-to-rational report needs its scaling (the row and column factors it claims)"
    if scaling is not None:
        if report.get("path") != "scaled-to-rational":
            return "scaling belongs to the scaled-to-rational path only"
        if not isinstance(scaling, dict) or set(scaling) != {"rows", "columns"} or \
                not isinstance(scaling["rows"], list) or len(scaling["rows"]) != n or \
                not isinstance(scaling["columns"], list) or len(scaling["columns"]) != g:
            return f"scaling must be an object with 'rows' ({n} entries) and 'columns' ({g} entries)"
    return None
