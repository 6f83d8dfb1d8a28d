r"""``symclosure.sweep(model, grid)``: the verdict at every point of an exact grid, as a pandas DataFrame.

Everything is checked before any point is evaluated: the axes (exact, ordered,
non-empty ranges; angles with a unit), that every varied or fixed name is a
coordinate or a parameter of the model, that the table fits in memory, and
that a Dask scheduler answers.

>>> from pathlib import Path
>>> fig3c = Path(__file__).parents[2] / "derivations" / "fig3c.toml"
>>> df = sweep(fig3c, ["x_1=-1..1:3"])   # contacts placed by hand: M does not depend on x_1
>>> list(df["x_1"]), list(df["status"]), list(df["margin"])
(['-1', '0', '1'], ['form-closed', 'form-closed', 'form-closed'], ['1/4', '1/4', '1/4'])
"""

from __future__ import annotations

import os
import shutil
import sys
import tempfile
from pathlib import Path

from symclosure.errors import InputError
from symclosure.sweep.grid import Axis, Grid, check_memory, parse_vary
from symclosure.sweep.point import SweepSpec
from symclosure.sweep.store import ChunkStore, table

__all__ = ["plan", "run_plan", "sweep"]


def _axes(grid) -> tuple:
    if isinstance(grid, Grid):
        return grid.axes
    if isinstance(grid, str):
        grid = [grid]
    if isinstance(grid, dict):
        out = []
        for name, v in grid.items():
            if isinstance(v, str):
                out.append(parse_vary(f"{name}={v}"))
            else:
                try:
                    a, b, n = v
                except (TypeError, ValueError):
                    raise InputError(f"grid {name}: expected (A, B, N) or 'A..B:N', got {v!r}") from None
                out.append(parse_vary(f"{name}={a}..{b}:{n}"))
        return tuple(out)
    return tuple(a if isinstance(a, Axis) else parse_vary(str(a)) for a in grid)


def plan(model, grid, *, parameters=None, at=None, order: int = 2, method: str = "auto",
         series_order: int | None = None, margin: bool = True) -> tuple[SweepSpec, object]:
    """The checked :class:`~symclosure.sweep.point.SweepSpec` of a sweep and the model (parameters applied).

    Raises
    ------
    symclosure.errors.InputError
        A bad axis, a name that is neither a coordinate nor a parameter of the
        model, a name both varied and fixed, an angle axis without a unit, too
        many points (one line each, before any work).
    """
    from symclosure import limits
    from symclosure.files import read_text
    from symclosure.model.modelfile import Model, loads, parse_assignments

    path = str(model.path if isinstance(model, Model) else model)
    if not path or not path.lower().endswith(".toml"):
        raise InputError(f"{path or 'model'}: expected a hand model file (.toml)")
    text = read_text(path, "a TOML model file")
    params = parameters if isinstance(parameters, dict) else parse_assignments(parameters, "--param")
    params = {k: str(v) for k, v in params.items()}
    fixed = at if isinstance(at, dict) else parse_assignments(at, "--at")
    fixed = {k: str(v) for k, v in fixed.items()}
    if order not in (1, 2):
        raise InputError(f"--order {order}: expected 1 or 2")
    if method not in ("auto", "exact"):
        raise InputError(f"method must be 'auto' or 'exact', got {method!r}")
    axes = _axes(grid)
    m = loads(text, path, params or None)
    gm = m.matrix
    angles = {str(s) for s in gm.angles}
    coords = [str(s) for s in gm.angles + gm.coordinates]
    known = set(coords) | set(m.parameters)
    for a in axes:
        where = f"--vary {a.spec}"
        if a.name not in known:
            raise InputError(f"{path}: {where}: {a.name!r} is neither a coordinate nor a parameter of the model; "
                             f"expected one of {', '.join(coords + sorted(m.parameters))}")
        if a.name in params or a.name in fixed:
            raise InputError(f"{path}: {where}: {a.name} is also fixed by --{'param' if a.name in params else 'at'}")
        if a.name in angles and not a.unit:
            raise InputError(f"{path}: {where}: {a.name} is an angle; give the unit, e.g. {a.name}={a.lo}..{a.hi}deg:"
                             f"{a.n} or {a.name}=tan_half:{a.lo}..{a.hi}:{a.n}")
        if a.name not in angles and a.unit:
            raise InputError(f"{path}: {where}: {a.name} is not an angle; its bounds take no unit")
    varied = {a.name for a in axes}
    for name, value in fixed.items():
        if name not in coords:
            raise InputError(f"{path}: --at {name}: unknown coordinate; expected one of {', '.join(coords)}")
        _check_fixed(path, name, value, varied | set(m.parameters), gm)
    pnames = frozenset(a.name for a in axes if a.name in m.parameters)
    g = Grid(axes, pnames)
    check_memory(len(g), f"{path}: sweep")
    spec = SweepSpec(text, path, g, params, fixed, order, method,
                     limits.SERIES_ORDER if series_order is None else series_order, bool(margin))
    return spec, m


def _check_fixed(path, name, value, names, gm) -> None:
    """An --at value: an expression in the varied names and parameters, or a value the configuration reads."""
    import re

    import sympy

    from symclosure.model.quantities import exact_expr

    used = [n for n in names if re.search(rf"\b{re.escape(n)}\b", value)]
    if used:
        exact_expr(value, f"{path}: --at {name}", {n: sympy.Symbol(n, real=True) for n in used})
        return
    try:
        gm.values({name: value})
    except InputError as exc:
        raise InputError(f"{path}: --at {name}: {exc}") from None


def sweep(model, grid, *, parameters=None, at=None, order: int = 2, workers: int = 1, dask=None, resume=None,
          reports=None, progress: bool = False, method: str = "auto", margin: bool = True, reverify: bool = True):
    """Certify a model at every point of an exact grid.

    Parameters
    ----------
    model : str, Path or Model
        A hand model file (``.toml``; a :class:`~symclosure.model.modelfile.Model` read from one).
    grid : Grid, list of str or dict
        The axes: ``["x_1=-1..1:21", "r=1/2..2:7"]``, ``{"x_1": (-1, 1, 21)}`` or ``{"x_1": "-1..1:21"}``;
        configuration coordinates or ``[parameters]`` of the model.
    parameters, at : dict or list of "NAME=VALUE", optional
        Fixed parameters (``--param``) and coordinates (``--at``; a value may use the varied
        names, e.g. ``x_1=u_x-1``: the jaw follows the object).
    order : {1, 2}
        2 (default): order 2 where order 1 is undetermined (contacts given by shapes).
    workers : int
        Local worker processes (1: in this process).
    dask : str or distributed.Client, optional
        ``"tcp://host:8786"``, ``"local:N"`` or a Client.
    resume : path, optional
        Directory of the chunk files; a sweep run again with it skips the finished points, after
        checking each one's row against the plan and its report and re-verifying its verdict
        (:meth:`~symclosure.sweep.store.ChunkStore.resumed_rows`; a chunk that fails is refused).
    reverify : bool
        Re-derive M and re-verify every resumed verdict with :mod:`symclosure.verify` (default);
        ``False`` keeps the other checks of a resumed row but trusts its certificate (docs/sweeps.rst).
    reports : path, optional
        Write the full report of every point there, one JSON object a line, in grid order.
    progress : bool
        A progress bar with ETA on standard error (only if it is a terminal).
    margin : bool
        Compute the certified margin at each point (default; ``False`` leaves the column empty
        and saves its time, about 40 % of a point on irrational M).

    Returns
    -------
    pandas.DataFrame
        One row per point, sorted by ``index``: each axis (exact text) and ``<axis>_float``
        (for plots), ``status``, ``order``, ``path``, ``margin`` (exact text; None while
        :mod:`symclosure.core.margin` is absent), ``margin_float``, ``reason``, ``digest``.
    """
    spec, m = plan(model, grid, parameters=parameters, at=at, order=order, method=method, margin=margin)
    return run_plan(spec, m, workers=workers, dask=dask, resume=resume, reports=reports, progress=progress,
                    reverify=reverify)


def run_plan(spec, m, *, workers: int = 1, dask=None, resume=None, reports=None, progress: bool = False,
             reverify: bool = True):
    """Run a sweep planned by :func:`plan` (``m``: its model); see :func:`sweep`."""
    if isinstance(workers, bool) or not isinstance(workers, int) or not 1 <= workers <= 256:
        raise InputError(f"--workers {workers!r}: expected a whole number from 1 to 256")
    client, cluster = None, None
    if dask is not None:
        from symclosure.sweep.runner import connect_dask

        if isinstance(dask, str):
            client, cluster = connect_dask(dask)
        else:
            client = dask
    try:
        return _run(spec, m, workers, client, resume, reports, progress, reverify)
    finally:
        if isinstance(dask, str) and client is not None:
            client.close()
            if cluster is not None:
                cluster.close()


def _run(spec, m, workers, client, resume, reports, progress, reverify=True):
    from symclosure.sweep.point import remember_model
    from symclosure.sweep.runner import run_chunks

    remember_model(spec, spec.parameters, m)  # the derived model, shared with forked workers
    points = len(spec.grid)
    temp = None
    if resume is None:
        temp = tempfile.mkdtemp(prefix="symclosure-sweep-")
        directory = temp
    else:
        directory = resume
    try:
        store = ChunkStore(directory, spec.to_json(), points)
        done = store.done()
        resumed = {k: store.resumed_rows(k, spec, reverify) for k in sorted(done)}  # checked and re-verified, before any work
        todo = [k for k in range(store.count) if k not in done]
        bar = _progress(progress, points, points - sum(len(store.chunk_range(k)) for k in todo))
        try:
            run_chunks(spec, store, todo, workers=workers, dask=client, on_done=bar.advance if bar else None)
        finally:
            if bar:
                bar.stop()
        rows = []
        for k in range(store.count):
            rows += resumed[k] if k in resumed else store.rows(k)
        df = table(rows, spec.grid.axes)
        if reports is not None:
            _write_reports(store, Path(reports))
        df.attrs["sweep"] = spec.to_json()
        return df
    finally:
        if temp is not None:
            shutil.rmtree(temp, ignore_errors=True)


def _write_reports(store, path: Path) -> None:
    fd, tmp = tempfile.mkstemp(dir=path.parent if str(path.parent) else ".", prefix=f".{path.name}.", suffix=".part")
    try:
        with os.fdopen(fd, "wb") as fh:
            store.copy_reports(fh)
        os.replace(tmp, path)
    except OSError as exc:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise InputError(f"{path}: cannot write ({exc.strerror or exc})") from None


class _Bar:
    def __init__(self, total, done):
        from rich.console import Console
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

        self.p = Progress(TextColumn("sweep"), BarColumn(), MofNCompleteColumn(), TextColumn("ETA"),
                          TimeRemainingColumn(), console=Console(file=sys.stderr), transient=True)
        self.task = self.p.add_task("sweep", total=total, completed=done)
        self.p.start()

    def advance(self, n):
        self.p.advance(self.task, n)

    def stop(self):
        self.p.stop()


def _progress(enabled, total, done):
    if not enabled or not sys.stderr.isatty():
        return None
    return _Bar(total, done)

