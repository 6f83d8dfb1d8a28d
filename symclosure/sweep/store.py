"""Chunk files of a sweep: written atomically as they finish, so a killed sweep resumes where it stopped.

A sweep directory holds ``manifest.json`` (what the sweep is: model digest,
grid, parameters, order, chunk size) and, for each finished chunk ``k``,
``chunk-k.jsonl`` (the full reports, one JSON object a line) then
``chunk-k.json`` (the table rows). Each is written to a temporary file and
renamed (:func:`os.replace`), the rows last: a chunk whose rows file exists is
complete, and a sweep killed at any moment loses only the chunks in flight.

A resumed sweep trusts no chunk it did not just write (:meth:`ChunkStore.resumed_rows`,
docs/sweeps.rst): every row is checked against the plan's point and against its
report, and every verdict is re-verified by :mod:`symclosure.verify` from the
certificate and the M the report embeds (eq. 36-38; order 2: §V).
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import re
import tempfile
from pathlib import Path

from symclosure.errors import InputError

__all__ = ["ChunkStore", "atomic_write", "check_row", "chunk_size", "point_system", "table"]

#: the manifest's format version (2: reports embed M, resumed chunks are re-verified)
VERSION = 2

#: most points in one chunk (a killed sweep loses at most this many per worker)
MAX_CHUNK = 64


def chunk_size(points: int) -> int:
    """Points per chunk: about 64 chunks, 1 to :data:`MAX_CHUNK` points each (a function of the grid only).

    >>> chunk_size(10), chunk_size(1000), chunk_size(10_000)
    (1, 16, 64)
    """
    return max(1, min(MAX_CHUNK, -(-points // 64)))


def atomic_write(path: Path, data: bytes) -> None:
    """Write ``data`` to ``path`` through a temporary file beside it and a rename."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".part")
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


class ChunkStore:
    """The chunk files of one sweep in ``directory`` (created if missing)."""

    def __init__(self, directory, manifest: dict, points: int):
        self.dir = Path(directory)
        self.points = points
        where = f"--resume {self.dir}"
        if self.dir.exists() and not self.dir.is_dir():
            raise InputError(f"{where}: not a directory")
        try:
            self.dir.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise InputError(f"{where}: cannot create the directory ({exc.strerror or exc})") from None
        mpath = self.dir / "manifest.json"
        want = {"version": VERSION, **manifest, "points": points, "chunk_size": chunk_size(points)}
        if mpath.exists():
            from symclosure.files import read_text

            try:
                have = json.loads(read_text(mpath, "a sweep manifest"))
            except json.JSONDecodeError:
                raise InputError(f"{mpath}: not a sweep manifest (invalid JSON)") from None
            if not isinstance(have, dict):
                raise InputError(f"{mpath}: not a sweep manifest (expected a JSON object)")
            diff = sorted(k for k in set(want) | set(have) if want.get(k) != have.get(k))
            if diff:
                raise InputError(f"{where}: the directory holds another sweep (its {diff[0]} differs: "
                                 f"{have.get(diff[0])!r}, this sweep {want.get(diff[0])!r}); use a new directory")
        else:
            try:
                atomic_write(mpath, json.dumps(want, indent=1, sort_keys=True).encode())
            except OSError as exc:
                raise InputError(f"{where}: cannot write ({exc.strerror or exc})") from None
        self.size = want["chunk_size"]
        self.count = -(-points // self.size)

    def chunk_range(self, k: int) -> range:
        return range(k * self.size, min((k + 1) * self.size, self.points))

    def rows_path(self, k: int) -> Path:
        return self.dir / f"chunk-{k:07d}.json"

    def reports_path(self, k: int) -> Path:
        return self.dir / f"chunk-{k:07d}.jsonl"

    def done(self) -> set[int]:
        """The chunks already written (their rows file exists)."""
        out = set()
        for p in self.dir.glob("chunk-*.json"):
            try:
                k = int(p.stem.split("-")[1])
            except (IndexError, ValueError):
                continue
            if 0 <= k < self.count:
                out.add(k)
        return out

    def write(self, k: int, rows: list, reports: str) -> None:
        """Write chunk ``k``: its reports first, then its rows (the completion mark)."""
        atomic_write(self.reports_path(k), reports.encode("utf-8"))
        atomic_write(self.rows_path(k), json.dumps(rows, separators=(",", ":")).encode("utf-8"))

    def rows(self, k: int) -> list:
        from symclosure.files import read_text

        p = self.rows_path(k)
        try:
            rows = json.loads(read_text(p, "a sweep chunk", max_bytes=1 << 30))
        except (json.JSONDecodeError, RecursionError):
            raise InputError(f"{p}: not a sweep chunk (invalid JSON); delete {p.name} to recompute its points") from None
        if not isinstance(rows, list) or [r.get("index") if isinstance(r, dict) else None for r in rows] != \
                list(self.chunk_range(k)):
            raise InputError(f"{p}: not the rows of chunk {k} (points {self.chunk_range(k).start} to "
                             f"{self.chunk_range(k).stop - 1}); delete {p.name} to recompute its points")
        return rows

    def resumed_rows(self, k: int, spec, reverify: bool = True) -> list:
        """The rows of chunk ``k`` written by an earlier run, each checked against the plan and its evidence.

        Refused (:class:`~symclosure.errors.InputError`, one line naming the chunk file and what is
        wrong) unless every row has the fixed columns and types, the grid index and the plan's
        exact point, and a report in ``chunk-k.jsonl`` whose SHA-256 is the row's digest, whose
        status, order, path, reason and margin are the row's, and whose verdict the independent
        verifier re-checks against the M it embeds (and the second-order certificate, §V).
        ``reverify=False`` skips the last part (M derived again and the verifier: most of the time).
        """
        rows = self.rows(k)
        p, rp = self.rows_path(k), self.reports_path(k)
        fix = f"delete {p.name} to recompute its points"
        if not rp.exists():
            raise InputError(f"{p}: its reports file {rp.name} is missing, so its verdicts have no evidence; {fix}")
        from symclosure.files import read_text

        lines = read_text(rp, "the reports of a sweep chunk", max_bytes=1 << 30).splitlines()
        if len(lines) != len(rows):
            raise InputError(f"{rp}: {len(lines)} reports for the {len(rows)} rows of {p.name}; {fix}")
        for row, line in zip(rows, lines):
            try:
                problem = check_row(spec, row, line, reverify)
            except (RecursionError, ValueError, TypeError, ArithmeticError) as exc:  # hostile content: refused
                problem = f"cannot be checked ({type(exc).__name__}: {str(exc)[:200]})"
            if problem:
                raise InputError(f"{p}: point {row.get('index')}: {problem}; {fix}")
        return rows

    def copy_reports(self, out) -> None:
        """Append every chunk's reports, in grid order, to the open binary file ``out``."""
        for k in range(self.count):
            rp = self.reports_path(k)
            try:
                fh = open(rp, "rb")
            except OSError as exc:
                raise InputError(f"{rp}: cannot read the reports of chunk {k} ({exc.strerror or exc}); delete "
                                 f"{self.rows_path(k).name} too to recompute its points") from None
            with fh:
                while block := fh.read(1 << 20):
                    out.write(block)


_HEX64 = re.compile(r"[0-9a-f]{64}")
_VERDICTS = ("form-closed", "not-form-closed", "undetermined")


def _columns(axes) -> list:
    columns = ["index"]
    for a in axes:
        columns += [a.name, f"{a.name}_float"]
    return columns + ["status", "order", "path", "margin", "margin_float", "reason", "digest"]


def _optional_text(x) -> bool:
    return x is None or isinstance(x, str)


def _float(x) -> bool:
    return isinstance(x, float) and math.isfinite(x)


def _margin_float(text: str):
    """The float of an exact margin text, as the sweep writes it (:func:`symclosure.sweep.point.evaluate_point`)."""
    from fractions import Fraction

    from symclosure.exact.parse import parse_real

    try:
        v = parse_real(text, "margin")
    except ValueError:  # an InputError: not an exact number, so no float can go with it
        return None
    if isinstance(v, Fraction):
        return float(v)
    import sympy

    return float(sympy.N(v, 17))


def check_row(spec, row, line: str, reverify: bool = True) -> str | None:
    """What is wrong with a resumed ``row`` and its report ``line`` (JSON), or None.

    Checked: the columns and their types; the index and the exact coordinates of
    the plan's point; the report's SHA-256 equal to the row's digest; the report's
    model, point, status, order, path, reason and margin equal to the plan's and
    the row's; the embedded M equal to the model's M at the point (derived again,
    :func:`symclosure.sweep.point.point_matrix`); and each verdict re-verified by
    :mod:`symclosure.verify` (order 1 against the embedded M, eq. 36-38; order 2
    against the model's constraint functions at the point, :func:`point_system`, its
    matrix and first-order M being the verified M, §V; the margin by
    :func:`symclosure.verify.margin.check_margin`); ``reverify=False`` stops before M and the verifier.
    """
    from symclosure.sweep.point import STATUSES

    grid = spec.grid
    if not isinstance(row, dict) or sorted(row) != sorted(_columns(grid.axes)):
        return f"expected the columns {', '.join(_columns(grid.axes))}"
    i = row["index"]
    if isinstance(i, bool) or not isinstance(i, int) or not 0 <= i < len(grid):
        return f"index {i!r} is not a point of the grid (0 to {len(grid) - 1})"
    values = grid.point(i)
    for a in grid.axes:
        if row[a.name] != str(values[a.name]):
            return f"{a.name} is {row[a.name]!r}, the plan's point {i} has {a.name} = {values[a.name]}"
        if not _float(row[f"{a.name}_float"]) or row[f"{a.name}_float"] != float(values[a.name]):
            return f"{a.name}_float is {row[f'{a.name}_float']!r}, expected {float(values[a.name])!r}"
    status, order = row["status"], row["order"]
    if status not in STATUSES:
        return f"status {status!r} is not one of {', '.join(STATUSES)}"
    if order is not None and (isinstance(order, bool) or order not in (1, 2)):
        return f"order {order!r} is not 1, 2 or null"
    if (order is None) != (status not in _VERDICTS):
        return f"order {order!r} with status {status}: a verdict has an order, no other status has one"
    if order == 2 and spec.order != 2:
        return "order 2 in a sweep run with --order 1"
    for key in ("path", "margin"):
        if not _optional_text(row[key]):
            return f"{key} {row[key]!r} is not text or null"
    if not isinstance(row["reason"], str):
        return f"reason {row['reason']!r} is not text"
    if (row["margin"] is None) != (row["margin_float"] is None) or not (
            row["margin_float"] is None or _float(row["margin_float"])):
        return f"margin_float {row['margin_float']!r} does not go with margin {row['margin']!r}"
    if row["margin"] is not None and row["margin_float"] != _margin_float(row["margin"]):
        return f"margin_float {row['margin_float']!r} is not the float of margin {row['margin']!r}"
    if not isinstance(row["digest"], str) or not _HEX64.fullmatch(row["digest"]):
        return f"digest {row['digest']!r} is not a SHA-256 (64 lower-case hex digits)"
    try:
        rec = json.loads(line)
    except (json.JSONDecodeError, RecursionError):
        return "its report line is not JSON"
    if not isinstance(rec, dict) or sorted(rec) != ["digest", "index", "report"] or not isinstance(rec["report"], dict):
        return 'its report line is not an object {"index", "digest", "report"}'
    if rec["index"] != i or rec["digest"] != row["digest"]:
        return "its report line is for another point or digest"
    report = rec["report"]
    text = json.dumps(report, sort_keys=True, separators=(",", ":"), ensure_ascii=True)
    if hashlib.sha256(text.encode("ascii")).hexdigest() != row["digest"]:
        return "the SHA-256 of its report is not the row's digest"
    model = report.get("model")
    if not isinstance(model, dict) or model.get("sha256") != spec.model_sha256:
        return "its report is about another model file (sha256)"
    if report.get("point") != grid.texts(i):
        return f"its report is about another point than the plan's {grid.texts(i)}"
    for key in ("status", "order", "path", "reason"):
        if report.get(key) != row[key]:
            return f"the row's {key} {row[key]!r} is not its report's {report.get(key)!r}"
    return _evidence(spec, row, report) if reverify else None


def _evidence(spec, row, report) -> str | None:
    """The verdict of ``row`` re-verified from ``report`` by the independent verifier, or what fails."""
    from symclosure.verify.fields import embedded_matrix, same_matrix
    from symclosure.verify.margin import check_margin
    from symclosure.verify.order2 import check_second_order_report
    from symclosure.verify.rational import check_report

    status, margin = row["status"], report.get("margin")
    if status not in _VERDICTS and row["margin"] is not None:
        return f"a margin with status {status}"
    if status not in _VERDICTS or (status == "undetermined" and row["order"] == 1 and spec.order == 2):
        problem = _recomputed(spec, row)  # no (order-2) verdict claimed: no certificate, so the point is redone
        if problem or status not in _VERDICTS:
            return problem
    first = report.get("first_order")
    if not isinstance(first, dict):
        return "its report has no first-order certificate"
    try:
        M = embedded_matrix(first)
    except ValueError as exc:
        return f"its first-order report: {exc}"
    from symclosure.errors import SymclosureError
    from symclosure.sweep.point import point_matrix

    try:  # the embedded M must be the model's M at the plan's point (derivation code, symclosure.model)
        differ = same_matrix(M, point_matrix(spec, row["index"]))
    except SymclosureError as exc:
        return f"it claims a verdict, but the model has no M at this point ({exc})"[:400]
    if differ:
        return f"the M its report embeds is not the model's M at this point ({differ})"
    want = status if row["order"] == 1 else "undetermined"
    if first.get("verdict") != want:
        return f"its first-order verdict {first.get('verdict')!r} is not {want!r}"
    try:
        res = check_report(M, first)
    except RecursionError:
        res = None
    if res is None or not res.ok:
        return ("its first-order certificate fails the independent verifier: "
                + ("; ".join(res.problems) if res else "too deeply nested"))[:400]
    second = report.get("second_order")
    if row["order"] == 2:
        if not isinstance(second, dict) or second.get("verdict") != status:
            return f"its second-order report does not give {status}"
        problem = _tied_to_first_order(second, M)
        if problem:
            return problem
        try:  # the functions of the model at the plan's point (derivation code), as check --model does
            system = point_system(spec, row["index"])
        except SymclosureError as exc:
            return f"it claims an order-2 verdict, but the model has no constraint functions at this point ({exc})"[:400]
        chk = check_second_order_report(second, system)
        if not chk.ok:
            return ("its second-order certificate fails the independent verifier against the model's constraint "
                    "functions at this point: " + "; ".join(chk.problems))[:400]
    if row["margin"] is None:
        return None
    if not isinstance(margin, dict) or margin.get("value") != row["margin"]:
        return "the row's margin is not its report's"
    if margin.get("verdict") != first.get("verdict") or same_matrix(margin.get("matrix") or [], M) is not None:
        return "its margin is about another verdict or matrix than its first-order certificate"
    chk = check_margin(margin)
    if not chk.ok:
        return ("its margin fails the independent verifier: " + "; ".join(chk.problems))[:400]
    return None


def _recomputed(spec, row) -> str | None:
    """A row without a verdict (infeasible, undecided), or undetermined at order 1 in an ``--order 2`` sweep,
    has no certificate of what it claims (that no M or no order-2 verdict exists at the point): the point is
    evaluated again (:func:`symclosure.sweep.point.evaluate_point`) and must give the row's status and order."""
    from symclosure.sweep.point import evaluate_point

    fresh, _ = evaluate_point(spec, row["index"])
    if (fresh["status"], fresh["order"]) != (row["status"], row["order"]):
        claim = row["status"] if row["order"] is None else "undetermined at order 1 (no order-2 verdict)"
        again = fresh["status"] + ("" if fresh["order"] is None else f" at order {fresh['order']}")
        return f"it says {claim}, which has no certificate, and the point evaluated again is {again}"
    return None


def _tied_to_first_order(second: dict, M) -> str | None:
    """What ties the order-2 report to the verified first-order M is missing or differs, or None.

    Its ``matrix`` (the gradients at w0, eq. 34) and the M of its own ``first_order`` certificate
    (undetermined, eq. 38) must both be the first-order M just verified against the model.
    """
    from symclosure.verify.fields import embedded_matrix, same_matrix

    if not isinstance(second.get("matrix"), list):
        return "its second-order report has no matrix (the gradients at w0) to tie it to the first-order M"
    differ = same_matrix(second["matrix"], M)
    if differ:
        return f"its second-order report's matrix is not the verified first-order M ({differ})"
    fo = second.get("first_order")
    if not isinstance(fo, dict) or fo.get("verdict") != "undetermined":
        return "its second-order report has no undetermined first-order certificate (eq. 38)"
    try:
        differ = same_matrix(embedded_matrix(fo), M)
    except ValueError as exc:
        return f"its second-order report's first-order certificate: {exc}"
    if differ:
        return f"its second-order report's first-order M is not the verified first-order M ({differ})"
    return None


def point_system(spec, i: int) -> dict:
    """The constraint functions of the model at point ``i`` (:func:`~symclosure.order2.from_model.system_from_model`).

    As ``{"variables", "constraints", "at"}``, what :func:`symclosure.verify.order2.check_second_order_report`
    compares a resumed order-2 report with (the model and configuration of
    :func:`symclosure.sweep.point.point_matrix`); InputError if the model has none there.
    """
    from symclosure.order2.from_model import system_from_model
    from symclosure.sweep.point import _setup

    model, assignments, _, _ = _setup(spec, i, {"model": {}})
    return system_from_model(model, assignments).to_json()


def table(rows: list, axes) -> "pandas.DataFrame":  # noqa: F821
    """The rows as a DataFrame with fixed column types, sorted by grid index."""
    import pandas as pd

    columns = _columns(axes)
    df = pd.DataFrame.from_records(rows, columns=columns)
    df = df.sort_values("index", kind="stable").reset_index(drop=True)
    types = {"index": "int64", "order": "Int64", "margin_float": "float64"}
    types.update({f"{a.name}_float": "float64" for a in axes})
    types.update({c: "string" for c in columns if c not in types})
    return df.astype(types)
