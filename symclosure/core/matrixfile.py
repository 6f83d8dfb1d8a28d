"""Matrix files: JSON and CSV, read exactly, with errors that name the place.

JSON::

    {"M": [[1, -1, 0], [-1, 0, 1], [0, 1, -1]],
     "columns": ["u_x", "x_1", "x_2"],          (optional)
     "rows": ["contact 1", "contact 2", "actuator"],   (optional)
     "title": "...", "source": "..."}             (optional, free text)

Entries are integers or exact strings ("-7/2", "0.125", "1e-3", and irrational
ones such as "sqrt(3)/2" or "cos(7/10)", see docs/irrational.rst); a JSON number
with a fraction part (``0.5``) is read as a Decimal, exactly. NaN and Infinity
are refused.

CSV: one row of M per line; lines starting with ``#`` are comments; the first
line may be a header of column names (every cell a name, none a number).
"""

from __future__ import annotations

import csv
import io
import json
import re
import sys
from dataclasses import dataclass
from decimal import Decimal
from pathlib import Path

from symclosure import limits
from symclosure.errors import InputError, LimitError
from symclosure.exact.parse import ExactMatrix, exact_matrix, parse_real
from symclosure.files import read_text

__all__ = ["MatrixInput", "read_matrix"]

_KEYS = {"M", "columns", "rows", "title", "source"}
_NAME = re.compile(r"[^\W\d][\w.'\u0300-\u036f]*")


@dataclass(frozen=True)
class MatrixInput:
    """A constraint matrix read from a file, with optional names."""

    matrix: ExactMatrix
    columns: tuple[str, ...] | None = None
    rows: tuple[str, ...] | None = None
    title: str = ""
    source: str = ""


def _refuse_constant(name: str):
    raise InputError(f"{name} is not an exact number")


def _names(obj, key: str, count: int, where: str) -> tuple[str, ...] | None:
    if obj is None:
        return None
    if not isinstance(obj, list) or not all(isinstance(x, str) and x.strip() for x in obj):
        raise InputError(f"{where}: '{key}' must be a list of non-empty strings")
    if len(obj) != count:
        what = "columns of M" if key == "columns" else "rows of M"
        raise InputError(f"{where}: '{key}' has {len(obj)} names but there are {count} {what}")
    if len(set(obj)) != len(obj):
        dup = next(x for x in obj if obj.count(x) > 1)
        raise InputError(f"{where}: '{key}' names {dup!r} twice; names must be unique")
    return tuple(obj)


def _unique_keys(pairs):
    """A JSON object's pairs as a dict; a key given twice is refused, not silently the last one."""
    out = {}
    for k, v in pairs:
        if k in out:
            raise InputError(f"the key {_shown(json.dumps(k))} appears twice in one object")
        out[k] = v
    return out


def _read_json(text: str, where: str) -> MatrixInput:
    try:
        data = json.loads(text, parse_float=Decimal, parse_constant=_refuse_constant, object_pairs_hook=_unique_keys)
    except InputError as exc:
        raise InputError(f"{where}: {exc}") from None
    except RecursionError:
        raise InputError(f"{where}: JSON nested too deeply; expected an object with 'M', a list of rows") from None
    except ValueError as exc:  # json.JSONDecodeError, or an integer over Python's digit limit
        if not isinstance(exc, json.JSONDecodeError):
            raise LimitError(f"{where}: a JSON integer has more than {sys.get_int_max_str_digits():,} digits, "
                             "Python's integer conversion limit; write it as an exact string") from None
        raise InputError(f"{where}: not valid JSON (line {exc.lineno}, column {exc.colno}: {exc.msg})") from None
    if not isinstance(data, dict):
        raise InputError(f"{where}: expected a JSON object with key 'M', got {type(data).__name__}")
    unknown = sorted(set(data) - _KEYS)
    if unknown:
        raise InputError(f"{where}: unknown key {unknown[0]!r}; expected {', '.join(sorted(_KEYS))}")
    if "M" not in data:
        raise InputError(f"{where}: missing key 'M' (the constraint matrix, a list of rows)")
    raw = data["M"]
    if not isinstance(raw, list):
        raise InputError(f"{where}: 'M' must be a list of rows, got {type(raw).__name__}")
    for i, row in enumerate(raw):
        if isinstance(row, list):
            for j, x in enumerate(row):
                if not isinstance(x, (int, str, Decimal)) or isinstance(x, bool):
                    raise InputError(
                        f"{where}: row {i}, column {j}: got {_shown(json.dumps(x, default=str))}; "
                        "expected a number or an exact string"
                    )
    _check_size(len(raw), max((len(r) for r in raw if isinstance(r, list)), default=0), where)
    matrix = exact_matrix(raw, where, irrational=True)
    for key in ("title", "source"):
        if key in data and not isinstance(data[key], str):
            raise InputError(f"{where}: '{key}' must be a string")
    return MatrixInput(
        matrix=matrix,
        columns=_names(data.get("columns"), "columns", len(matrix[0]), where),
        rows=_names(data.get("rows"), "rows", len(matrix), where),
        title=data.get("title", ""),
        source=data.get("source", ""),
    )


def _is_number(cell: str) -> bool:
    try:
        parse_real(cell)
    except InputError:
        return False
    return True


def _shown(text: str, width: int = 60) -> str:
    """``text`` as echoed in a message: at most ``width`` characters."""
    return text if len(text) <= width else f"{text[:width - 20]}...({len(text):,} characters)"


def _check_size(n: int, g: int, where: str) -> None:
    """Refuse matrices over the documented size limits (docs/limits.rst) before any work is done."""
    if g > limits.MAX_COLUMNS:
        raise LimitError(f"{where}: {g:,} columns (grasp motion components) is over the limit of "
                         f"{limits.MAX_COLUMNS:,} (symclosure.limits.MAX_COLUMNS)")
    if n > limits.MAX_ROWS:
        raise LimitError(f"{where}: {n:,} rows (constraints) is over the limit of {limits.MAX_ROWS:,} "
                         "(symclosure.limits.MAX_ROWS)")


def _read_csv(text: str, where: str) -> MatrixInput:
    try:
        lines = [(k + 1, row) for k, row in enumerate(csv.reader(io.StringIO(text)))]
    except csv.Error as exc:
        raise InputError(f"{where}: not a readable CSV file ({exc}); expected one row of M per line") from None
    lines = [(k, [c.strip() for c in row]) for k, row in lines if row and not row[0].lstrip().startswith("#")]
    lines = [(k, row) for k, row in lines if any(row)]
    if not lines:
        raise InputError(f"{where}: no matrix rows found; expected one row of M per line")
    columns = None
    first_line, first = lines[0]
    if all(_NAME.fullmatch(c) for c in first) and not any(_is_number(c) for c in first):
        columns = first
        lines = lines[1:]
        if not lines:
            raise InputError(f"{where}: a header line but no matrix rows")
    width = len(lines[0][1])
    _check_size(len(lines), width, where)
    rows = []
    for i, (line, row) in enumerate(lines):
        if len(row) != width:
            raise InputError(f"{where}: line {line}: {len(row)} entries; expected {width} like the first row")
        rows.append(tuple(parse_real(c, f"{where}: line {line} (row {i}), column {j}") for j, c in enumerate(row)))
    matrix = exact_matrix(rows, where, irrational=True)
    if columns is not None and len(columns) != width:
        raise InputError(f"{where}: line {first_line}: {len(columns)} column names for {width} columns")
    return MatrixInput(matrix=matrix, columns=_names(columns, "columns", width, where) if columns else None)


def read_matrix(path) -> MatrixInput:
    """Read a constraint matrix from a ``.json`` or ``.csv`` file.

    Raises :class:`~symclosure.errors.InputError` naming the file, the row
    and column and what was expected.
    """
    path = Path(path)
    where = str(path)
    suffix = path.suffix.lower()
    if suffix not in (".json", ".csv"):
        raise InputError(f"{where}: unknown file type {suffix or '(none)'!r}; expected .json or .csv "
                         "(or a .toml hand model)")
    text = read_text(path, "a matrix file (.json or .csv)")
    if not text.strip():
        raise InputError(f"{where}: the file is empty; expected a matrix")
    return _read_json(text, where) if suffix == ".json" else _read_csv(text, where)

