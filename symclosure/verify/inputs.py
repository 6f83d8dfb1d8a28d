"""The verifier's own readers: saved JSON reports, matrix files and constraint-system files.

They share no code with the solver's readers (:mod:`symclosure.files`,
:mod:`symclosure.core.matrixfile`, :mod:`symclosure.order2.systemfile`): every
input is hostile, so each reader refuses what is not a regular file (a FIFO,
a device, a directory), a file over :data:`MAX_FILE_BYTES`, text that is not
UTF-8, JSON nested deeper than :data:`MAX_JSON_DEPTH`, duplicate keys, NaN
and Infinity, and integers longer than :data:`MAX_INT_DIGITS`. Numbers are
read exactly (``parse_float=Decimal``). Every refusal is a :class:`ValueError`
with one line naming the file, the place and what was expected (the command
line turns it into exit status 2). Messages never echo more than
:data:`MAX_ECHO` characters of an input.

>>> read_json("/dev/zero", "a JSON report")
Traceback (most recent call last):
  ...
ValueError: /dev/zero: not a regular file (a character device); expected a JSON report
>>> loads_json('[' * 100 + ']' * 100, "r.json", "a JSON report")
Traceback (most recent call last):
  ...
ValueError: r.json: JSON nested 100 deep, beyond the verifier's limit MAX_JSON_DEPTH = 64; expected a JSON report

The constraint-system reader (:func:`read_system`) parses the generic TOML
form of ``docs/higher_order.rst`` (``[system] variables``, ``[[constraint]]``
with ``name``, ``phi`` and ``relative``, ``[definitions]``, ``[at]``) with its
own whitelist of sympy names; a ``[planar_body]`` file needs the derivation
code (curvature) and is refused here (:class:`PlanarBodyFile` says so).
"""

from __future__ import annotations

import csv
import io
import itertools
import json
import os
import re
import stat
import sys
import tomllib
from dataclasses import dataclass
from decimal import Decimal
from fractions import Fraction

__all__ = ["MAX_ECHO", "MAX_ENTRY_CHARS", "MAX_FILE_BYTES", "MAX_INT_DIGITS", "MAX_JSON_DEPTH",
           "MAX_MATRIX_ENTRIES", "MatrixText", "PlanarBodyFile", "SystemFile", "echo", "loads_json",
           "parse_assignments", "read_json", "read_matrix", "read_system"]

#: Largest file the verifier reads, in bytes.
MAX_FILE_BYTES = 10_000_000
#: Deepest nesting of JSON arrays and objects in a report or matrix file.
MAX_JSON_DEPTH = 64
#: Most decimal digits of one JSON integer (Python refuses more than 4300 by default).
MAX_INT_DIGITS = 100_000
#: Longest exact entry (a string such as ``"sqrt(3)/2"``) in a matrix file, in characters.
MAX_ENTRY_CHARS = 100_000
#: Most entries of a matrix (rows x columns).
MAX_MATRIX_ENTRIES = 1_000_000
#: Longest piece of an input quoted back in a message.
MAX_ECHO = 60

_KINDS = {stat.S_IFIFO: "a FIFO", stat.S_IFCHR: "a character device", stat.S_IFBLK: "a block device",
          stat.S_IFSOCK: "a socket", stat.S_IFDIR: "a directory"}


_Refused = ValueError  # every refusal is a plain ValueError with one line


def echo(x, limit: int = MAX_ECHO) -> str:
    """``repr(x)`` cut to about ``limit`` characters (never a whole huge input).

    >>> echo("7" * 5000)
    "'77777777777777777777777777777777777777777777777777777777777... (5002 characters)"
    """
    if isinstance(x, int) and not isinstance(x, bool) and x.bit_length() > 4 * limit:
        return f"an integer of about {int(x.bit_length() * 0.30103)} digits"
    try:
        text = repr(x)
    except ValueError:  # an int beyond Python's int/str limit
        return f"a {type(x).__name__} too large to print"
    return text if len(text) <= limit else f"{text[:limit]}... ({len(text)} characters)"


# Deliberate twin of symclosure/files.py read_text (the verifier imports nothing of the solver).
def _read_bytes(path, what: str) -> bytes:
    where = str(path)
    try:
        # O_NONBLOCK: opening a FIFO must not wait for a writer; fstat then refuses it.
        fd = os.open(where, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
    except FileNotFoundError:
        raise _Refused(f"{where}: no such file; expected {what}") from None
    except IsADirectoryError:
        raise _Refused(f"{where}: is a directory; expected {what}") from None
    except OSError as exc:
        raise _Refused(f"{where}: cannot read ({exc.strerror or exc}); expected {what}") from None
    try:
        mode = os.fstat(fd).st_mode
        if stat.S_ISDIR(mode):
            raise _Refused(f"{where}: is a directory; expected {what}")
        if not stat.S_ISREG(mode):
            raise _Refused(f"{where}: not a regular file ({_KINDS.get(stat.S_IFMT(mode), 'not a regular file')}); "
                           f"expected {what}")
        chunks, size = [], 0
        while size <= MAX_FILE_BYTES:
            chunk = os.read(fd, min(1 << 20, MAX_FILE_BYTES + 1 - size))
            if not chunk:
                break
            chunks.append(chunk)
            size += len(chunk)
    except OSError as exc:
        raise _Refused(f"{where}: cannot read ({exc.strerror or exc}); expected {what}") from None
    finally:
        os.close(fd)
    if size > MAX_FILE_BYTES:
        raise _Refused(f"{where}: larger than the verifier's limit MAX_FILE_BYTES = {MAX_FILE_BYTES:,} bytes; "
                       f"expected {what}")
    return b"".join(chunks)


def _read_text(path, what: str) -> str:
    data = _read_bytes(path, what)
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise _Refused(f"{path}: not a UTF-8 text file (byte {exc.start}); expected {what}") from None


_STRING = re.compile(r'"(?:[^"\\]|\\.)*"', re.S)
_NOT_BRACKET = re.compile(r"[^\[\]{}]+")
_STEP = {"[": 1, "{": 1, "]": -1, "}": -1}


def _depth(text: str) -> int:
    """Deepest bracket nesting of JSON text, strings skipped (linear time, no recursion)."""
    brackets = _NOT_BRACKET.sub("", _STRING.sub("", text))
    return max(itertools.accumulate(map(_STEP.__getitem__, brackets)), default=0)


# Deliberate twin of the digit guard in verify/rational.py _number (each checker module stands alone).
def _int(text: str) -> int:
    digits = len(text.lstrip("-"))
    if digits > MAX_INT_DIGITS:
        raise _Refused(f"an integer of {digits} digits, beyond the verifier's limit MAX_INT_DIGITS = {MAX_INT_DIGITS}")
    old = sys.get_int_max_str_digits()
    sys.set_int_max_str_digits(0)
    try:
        return int(text)
    finally:
        sys.set_int_max_str_digits(old)


def _constant(name: str):
    raise _Refused(f"{name} is not an exact number")


def _pairs(pairs):
    out = {}
    for k, v in pairs:
        if k in out:
            raise _Refused(f"the key {echo(k)} appears twice in one object")
        out[k] = v
    return out


def loads_json(text: str, where: str, what: str):
    """JSON text read exactly and defensively (see the module docstring)."""
    depth = _depth(text)
    if depth > MAX_JSON_DEPTH:
        raise _Refused(f"{where}: JSON nested {depth} deep, beyond the verifier's limit MAX_JSON_DEPTH = "
                       f"{MAX_JSON_DEPTH}; expected {what}")
    try:
        return json.loads(text, parse_float=Decimal, parse_int=_int, parse_constant=_constant,
                          object_pairs_hook=_pairs)
    except json.JSONDecodeError as exc:
        raise _Refused(f"{where}: not valid JSON (line {exc.lineno}, column {exc.colno}: {exc.msg}); "
                       f"expected {what}") from None
    except ValueError as exc:  # from the hooks: a huge integer, NaN, a repeated key
        raise _Refused(f"{where}: {exc}; expected {what}") from None
    except RecursionError:  # pragma: no cover - the depth limit comes first
        raise _Refused(f"{where}: JSON nested too deeply; expected {what}") from None


def read_json(path, what: str = "a JSON report"):
    """A JSON file read exactly and defensively (see the module docstring)."""
    return loads_json(_read_text(path, what), str(path), what)


# -- matrix files -------------------------------------------------------------------------------
@dataclass(frozen=True)
class MatrixText:
    """A matrix file as the verifier reads it: entries as exact strings, and the optional names."""

    rows: tuple[tuple[str, ...], ...]
    column_names: tuple[str, ...] | None = None
    row_names: tuple[str, ...] | None = None


_MATRIX_KEYS = {"M", "columns", "rows", "title", "source"}
_NAME = re.compile(r"[^\W\d][\w.'\u0300-\u036f]*")
_CONSTANTS = {"pi", "E"}


def _entry(x, where: str) -> str:
    if isinstance(x, bool) or not isinstance(x, (int, str, Decimal)):
        raise _Refused(f"{where}: got {echo(x)}; expected a number or an exact string")
    if isinstance(x, Decimal):
        if not x.is_finite() or abs(x.as_tuple().exponent) > MAX_INT_DIGITS:
            raise _Refused(f"{where}: {echo(x)} is not a finite exact number of reasonable size")
        q = Fraction(x)
        x = str(q.numerator) if q.denominator == 1 else f"{q.numerator}/{q.denominator}"
    elif isinstance(x, int):
        old = sys.get_int_max_str_digits()
        sys.set_int_max_str_digits(0)
        try:
            x = str(x)
        finally:
            sys.set_int_max_str_digits(old)
    text = x.strip()
    if not text:
        raise _Refused(f"{where}: an empty entry; expected an exact number")
    if len(text) > MAX_ENTRY_CHARS:
        raise _Refused(f"{where}: an entry of {len(text):,} characters, beyond the verifier's limit "
                       f"MAX_ENTRY_CHARS = {MAX_ENTRY_CHARS:,}")
    return text


def _shape(raw, where: str) -> tuple[tuple[str, ...], ...]:
    if not isinstance(raw, list) or not raw:
        raise _Refused(f"{where}: 'M' must be a non-empty list of rows")
    width = None
    out = []
    for i, row in enumerate(raw):
        if not isinstance(row, list) or not row:
            raise _Refused(f"{where}: row {i} is not a non-empty list of entries")
        if width is None:
            width = len(row)
            if len(raw) * width > MAX_MATRIX_ENTRIES:
                raise _Refused(f"{where}: {len(raw)} x {width} entries, beyond the verifier's limit "
                               f"MAX_MATRIX_ENTRIES = {MAX_MATRIX_ENTRIES:,}")
        if len(row) != width:
            raise _Refused(f"{where}: row {i} has {len(row)} entries; expected {width} like row 0")
        out.append(tuple(_entry(x, f"{where}: row {i}, column {j}") for j, x in enumerate(row)))
    return tuple(out)


def _names(obj, key: str, count: int, where: str):
    if obj is None:
        return None
    if not isinstance(obj, list) or not all(isinstance(x, str) and x.strip() for x in obj):
        raise _Refused(f"{where}: '{key}' must be a list of non-empty strings")
    if len(obj) != count:
        raise _Refused(f"{where}: '{key}' has {len(obj)} names for {count} {key} of M")
    _unique(obj, f"{where}: '{key}'", "names")
    return tuple(obj)


# Deliberate twin of symclosure/order2/constraints.py unique_names (the same message, written independently).
def _unique(names, where: str, what: str, field: str = "") -> None:
    """Refuse a name given twice, naming the place of the second one.

    >>> _unique(["a", "b", "a"], "m.json: 'columns'", "names")
    Traceback (most recent call last):
      ...
    ValueError: m.json: 'columns'[2]: 'a' is given twice; names must be unique
    """
    seen = set()
    for k, name in enumerate(names):
        if name in seen:
            raise _Refused(f"{where}[{k}]{field}: {echo(name)} is given twice; {what} must be unique")
        seen.add(name)


# Deliberate twin of symclosure/core/matrixfile.py _read_json: the same format, read independently.
def _matrix_json(text: str, where: str) -> MatrixText:
    data = loads_json(text, where, "a matrix file")
    if not isinstance(data, dict):
        raise _Refused(f"{where}: expected a JSON object with key 'M', got {type(data).__name__}")
    unknown = sorted(set(data) - _MATRIX_KEYS)
    if unknown:
        raise _Refused(f"{where}: unknown key {echo(unknown[0])}; expected {', '.join(sorted(_MATRIX_KEYS))}")
    if "M" not in data:
        raise _Refused(f"{where}: missing key 'M' (the constraint matrix, a list of rows)")
    for key in ("title", "source"):
        if key in data and not isinstance(data[key], str):
            raise _Refused(f"{where}: '{key}' must be a string")
    rows = _shape(data["M"], where)
    return MatrixText(rows, _names(data.get("columns"), "columns", len(rows[0]), where),
                      _names(data.get("rows"), "rows", len(rows), where))


def _matrix_csv(text: str, where: str) -> MatrixText:
    lines = []
    reader = csv.reader(io.StringIO(text))
    old = csv.field_size_limit()
    csv.field_size_limit(MAX_ENTRY_CHARS + 2)
    try:
        for k, row in enumerate(reader):
            if row and not row[0].lstrip().startswith("#") and any(c.strip() for c in row):
                lines.append((k + 1, [c.strip() for c in row]))
    except csv.Error as exc:
        raise _Refused(f"{where}: line {reader.line_num}: not valid CSV ({exc}; the verifier's limit "
                       f"MAX_ENTRY_CHARS = {MAX_ENTRY_CHARS:,})") from None
    finally:
        csv.field_size_limit(old)
    if not lines:
        raise _Refused(f"{where}: no matrix rows found; expected one row of M per line")
    columns = None
    first = lines[0][1]
    if all(_NAME.fullmatch(c) and c not in _CONSTANTS for c in first):
        columns, lines = first, lines[1:]
        if not lines:
            raise _Refused(f"{where}: a header line but no matrix rows")
    width = len(lines[0][1])
    if len(lines) * width > MAX_MATRIX_ENTRIES:
        raise _Refused(f"{where}: {len(lines)} x {width} entries, beyond the verifier's limit "
                       f"MAX_MATRIX_ENTRIES = {MAX_MATRIX_ENTRIES:,}")
    rows = []
    for i, (line, row) in enumerate(lines):
        if len(row) != width:
            raise _Refused(f"{where}: line {line}: {len(row)} entries; expected {width} like the first row")
        rows.append(tuple(_entry(c, f"{where}: line {line} (row {i}), column {j}") for j, c in enumerate(row)))
    return MatrixText(tuple(rows), _names(columns, "columns", width, where) if columns else None)


def read_matrix(path) -> MatrixText:
    """A ``.json`` or ``.csv`` matrix file (format of ``symclosure/core/matrixfile.py``), entries as strings.

    The entries are not interpreted here: the checkers parse them (fractions
    on the rational path, their own sympy whitelist on the irrational one).
    """
    where = str(path)
    suffix = os.path.splitext(where)[1].lower()
    if suffix not in (".json", ".csv"):
        raise _Refused(f"{where}: unknown file type {suffix or '(none)'!r}; expected a .json or .csv matrix file")
    text = _read_text(path, "a matrix file")
    if not text.strip():
        raise _Refused(f"{where}: the file is empty; expected a matrix")
    return _matrix_json(text, where) if suffix == ".json" else _matrix_csv(text, where)


# -- constraint-system files -------------------------------------------------------------------
@dataclass(frozen=True)
class SystemFile:
    """A generic constraint-system file as text: what :func:`read_system` found.

    ``definitions`` are ``(name, text)`` pairs in order; ``phis`` the
    constraint texts; ``relative`` the flags (``phi = f - f(w0)``); ``at`` the
    texts of w0. :mod:`symclosure.verify.order2` parses them with its own
    whitelist (:func:`symclosure.verify.order2.system_functions`).
    """

    variables: tuple[str, ...]
    names: tuple[str, ...]
    phis: tuple[str, ...]
    relative: tuple[bool, ...]
    definitions: tuple[tuple[str, str], ...]
    at: tuple[str, ...]
    where: str


@dataclass(frozen=True)
class PlanarBodyFile:
    """A ``[planar_body]`` system file: its functions come from the derivation code (curvature), not from text."""

    where: str


_TOP = {"system", "definitions", "constraint", "at", "heuristic", "planar_body"}


def _value_text(x, where: str) -> str:
    if isinstance(x, bool) or not isinstance(x, (int, str, Decimal)):
        raise _Refused(f"{where}: got {echo(x)}; expected an exact number or an expression as a string")
    return _entry(x, where)


# Deliberate twin of symclosure/order2/constraints.py check_table (the system reader below mirrors
# symclosure/order2/systemfile.py loads_system): the same format, read independently.
def _table(obj, where: str, allowed: set, required: set = frozenset()) -> dict:
    if not isinstance(obj, dict):
        raise _Refused(f"{where}: expected a table")
    unknown = sorted(set(obj) - allowed)
    if unknown:
        raise _Refused(f"{where}: unknown key {echo(unknown[0])}; expected {', '.join(sorted(allowed))}")
    missing = sorted(set(required) - set(obj))
    if missing:
        raise _Refused(f"{where}: missing key {missing[0]!r}")
    return obj


def read_system(path) -> SystemFile | PlanarBodyFile:
    """A constraint-system TOML file (``docs/higher_order.rst``), read as text by the verifier."""
    where = str(path)
    text = _read_text(path, "a TOML constraint-system file")
    try:
        data = tomllib.loads(text, parse_float=Decimal)
    except tomllib.TOMLDecodeError as exc:
        raise _Refused(f"{where}: not valid TOML ({exc})") from None
    except RecursionError:
        raise _Refused(f"{where}: TOML nested too deeply") from None
    except ValueError as exc:  # e.g. an integer beyond Python's int/str limit
        raise _Refused(f"{where}: not readable TOML ({echo(str(exc))})") from None
    _table(data, where, _TOP)
    if "planar_body" in data:
        return PlanarBodyFile(where)
    meta = _table(data.get("system"), f"{where}: system", {"name", "source", "variables", "notes"}, {"variables"})
    variables = meta["variables"]
    if not isinstance(variables, list) or not variables:
        raise _Refused(f"{where}: system.variables: expected a non-empty array of names")
    for k, v in enumerate(variables):
        if not isinstance(v, str) or not v.isidentifier() or v.startswith("_"):
            raise _Refused(f"{where}: system.variables[{k}] = {echo(v)}: expected a name (letters, digits, _)")
    _unique(variables, f"{where}: system.variables", "variable names")
    defs = data.get("definitions", {})
    if not isinstance(defs, dict):
        raise _Refused(f"{where}: definitions: expected a table of name = \"expression\"")
    definitions = []
    for name, value in defs.items():
        if not name.isidentifier() or name.startswith("_") or name in variables:
            raise _Refused(f"{where}: definitions.{echo(name)}: expected a new name (not a variable)")
        definitions.append((name, _value_text(value, f"{where}: definitions.{name}")))
    items = data.get("constraint")
    if not isinstance(items, list) or not items:
        raise _Refused(f"{where}: constraint: expected one or more [[constraint]] tables with name and phi")
    names, phis, relative = [], [], []
    for i, c in enumerate(items):
        c = _table(c, f"{where}: constraint[{i}]", {"name", "phi", "note", "relative"}, {"phi"})
        names.append(str(c.get("name", f"phi_{i + 1}")))
        phis.append(_value_text(c["phi"], f"{where}: constraint[{i}].phi"))
        rel = c.get("relative", False)
        if not isinstance(rel, bool):
            raise _Refused(f"{where}: constraint[{i}].relative: expected true or false, got {echo(rel)}")
        relative.append(rel)
    _unique(names, f"{where}: constraint", "constraint names", ".name")
    at = _table(data.get("at", {}), f"{where}: at", set(variables))
    missing = [v for v in variables if v not in at]
    if missing:
        raise _Refused(f"{where}: at: missing value for {missing[0]}")
    return SystemFile(tuple(variables), tuple(names), tuple(phis), tuple(relative), tuple(definitions),
                      tuple(_value_text(at[v], f"{where}: at.{v}") for v in variables), where)


# Deliberate twin of symclosure/model/modelfile.py parse_assignments (the --at syntax, read independently).
def parse_assignments(items, variables, where: str = "--at") -> dict[str, str]:
    """``NAME=VALUE`` assignments (repeated or comma-separated), names among ``variables``.

    >>> parse_assignments(["x=1/2, y = 0"], ["x", "y"])
    {'x': '1/2', 'y': '0'}
    >>> parse_assignments(["z=1"], ["x"])
    Traceback (most recent call last):
      ...
    ValueError: --at: unknown variable 'z'; expected one of x
    """
    out = {}
    for item in items or ():
        for part in str(item).split(","):
            part = part.strip()
            if not part:
                continue
            name, eq, value = part.partition("=")
            name, value = name.strip(), value.strip()
            if not eq or not name.isidentifier() or not value:
                raise _Refused(f"{where} {echo(part)}: expected name=value, e.g. x_1=1/2")
            if name not in variables:
                raise _Refused(f"{where}: unknown variable {echo(name)}; expected one of {', '.join(variables)}")
            if name in out:
                raise _Refused(f"{where}: {name} is given twice")
            out[name] = _entry(value, f"{where} {name}")
    return out
