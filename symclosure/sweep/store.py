"""Chunk files of a sweep: written atomically as they finish, so a killed sweep resumes where it stopped.

A sweep directory holds ``manifest.json`` (what the sweep is: model digest,
grid, parameters, order, chunk size) and, for each finished chunk ``k``,
``chunk-k.jsonl`` (the full reports, one JSON object a line) then
``chunk-k.json`` (the table rows). Each is written to a temporary file and
renamed (:func:`os.replace`), the rows last: a chunk whose rows file exists is
complete, and a sweep killed at any moment loses only the chunks in flight.
"""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path

from symclosure.errors import InputError

__all__ = ["ChunkStore", "atomic_write", "chunk_size", "table"]

#: the manifest's format version
VERSION = 1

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
        except json.JSONDecodeError:
            raise InputError(f"{p}: not a sweep chunk (invalid JSON); delete it to recompute its points") from None
        if not isinstance(rows, list) or [r.get("index") if isinstance(r, dict) else None for r in rows] != \
                list(self.chunk_range(k)):
            raise InputError(f"{p}: not the rows of chunk {k}; delete it to recompute its points")
        return rows

    def copy_reports(self, out) -> None:
        """Append every chunk's reports, in grid order, to the open binary file ``out``."""
        for k in range(self.count):
            with open(self.reports_path(k), "rb") as fh:
                while block := fh.read(1 << 20):
                    out.write(block)


def table(rows: list, axes) -> "pandas.DataFrame":  # noqa: F821
    """The rows as a DataFrame with fixed column types, sorted by grid index."""
    import pandas as pd

    columns = ["index"]
    for a in axes:
        columns += [a.name, f"{a.name}_float"]
    columns += ["status", "order", "path", "margin", "margin_float", "reason", "digest"]
    df = pd.DataFrame.from_records(rows, columns=columns)
    df = df.sort_values("index", kind="stable").reset_index(drop=True)
    types = {"index": "int64", "order": "Int64", "margin_float": "float64"}
    types.update({f"{a.name}_float": "float64" for a in axes})
    types.update({c: "string" for c in columns if c not in types})
    return df.astype(types)
