r"""Pictures of a sweep: a 1-D strip of verdicts under the margin curve, or a 2-D verdict map.

Colours are the Okabe-Ito palette (safe for the common colour-vision
deficiencies); each status also has its own legend entry with its count.
Floats appear here only to place cells on the page: every verdict drawn is the
exact one of the table. Where :mod:`symclosure.sweep.boundaries` can compute them
(M rational in the varied coordinates, no jaw that follows another axis), the
exact verdict changes are drawn over the cells: dashed lines at the algebraic
endpoints in 1-D, the boundary curves (zero sets of the minors) in 2-D.
"""

from __future__ import annotations

import io
import re
from fractions import Fraction

from symclosure.errors import SymclosureError
from symclosure.sweep.point import STATUSES

__all__ = ["COLOURS", "axis_label", "draw"]

#: status -> Okabe-Ito colour
COLOURS = {
    "form-closed": "#009E73",  # bluish green
    "undetermined": "#E69F00",  # orange
    "not-form-closed": "#D55E00",  # vermillion
    "undecided": "#CC79A7",  # reddish purple
    "infeasible": "#BBBBBB",  # grey
}


def axis_label(axis, model=None) -> str:
    """The axis name with its unit (model length units for lengths, degrees, or the half-angle tangent).

    >>> from fractions import Fraction
    >>> from symclosure.sweep.grid import Axis
    >>> axis_label(Axis("theta_1", Fraction(0), Fraction(90), 10, "deg"))
    'theta_1 (deg)'
    """
    if axis.unit == "deg":
        return f"{axis.name} (deg)"
    if axis.unit == "tan_half":
        return f"tan({axis.name}/2) (half-angle tangent)"
    if model is not None and axis.name in getattr(model, "parameters", {}):
        return f"{axis.name} (parameter, model length units)"
    return f"{axis.name} (model length units)"


#: Why a sweep picture may lack exact boundaries (the subtitle says it plainly).
WHY_EXACT = ("exact boundaries are computed only for rational coordinates (not angles or parameters), with fixed "
             "--at values and no four-bar loops")

#: The caption of the margin curve (docs/margins.rst).
MARGIN_CAPTION = "margin > 0: form-closed (by how far); < 0: not form-closed (by how far); 0: undetermined"

#: The caption of the verdict strip: its cells.
CELL_CAPTION = "each verdict cell is centred on its grid point; the axis is clipped to the grid range"


def _not_exact(axis, spec) -> str:
    """Why one axis gets no exact boundaries, in plain words.

    >>> from fractions import Fraction
    >>> from types import SimpleNamespace
    >>> from symclosure.sweep.grid import Axis
    >>> a = Axis("theta_1", Fraction(0), Fraction(90), 10, "deg")
    >>> _not_exact(a, SimpleNamespace(grid=SimpleNamespace(axes=[a], parameters={}), at={}))
    'no exact boundaries: theta_1 is an angle; exact boundaries are computed only for rational coordinates (not angles or parameters), with fixed --at values and no four-bar loops'
    """
    if axis.unit:
        what = f"{axis.name} is an angle"
    elif axis.name in spec.grid.parameters:
        what = f"{axis.name} is a model parameter"
    else:
        what = f"an --at coordinate follows {axis.name}"
    return f"no exact boundaries: {what}; {WHY_EXACT}"


def _follows(spec) -> bool:
    """Whether a fixed coordinate is an expression in the varied names (then boundaries would not follow it)."""
    names = [a.name for a in spec.grid.axes]
    return any(re.search(rf"\b{re.escape(n)}\b", v) for v in spec.at.values() for n in names)


def _boundaries_1d(spec, model):
    axis = spec.grid.axes[0]
    if axis.unit or axis.name in spec.grid.parameters or _follows(spec):
        return None, _not_exact(axis, spec)
    try:
        from symclosure.sweep.boundaries import model_boundaries

        at = [f"{k}={v}" for k, v in spec.at.items()]
        return model_boundaries(model, axis.name, axis.lo, axis.hi, at), ""
    except (ImportError, SymclosureError, ArithmeticError) as exc:
        return None, f"exact boundaries: not available ({str(exc).splitlines()[0][:90]})"


def _boundaries_2d(spec, model):
    import sympy

    ax, ay = spec.grid.axes
    if ax.unit or ay.unit or spec.grid.parameters or _follows(spec):
        return None, ("no exact boundaries: " + ("an --at coordinate follows the varied names" if _follows(spec)
                                                 else "an axis is an angle or a model parameter") + "; " + WHY_EXACT)
    try:
        from symclosure.model.modelfile import parse_assignments
        from symclosure.sweep.boundaries import boundary_curves

        gm = model.matrix
        if gm.solver is not None:
            return None, "no exact boundaries: this model has four-bar loops (solved per configuration); " + WHY_EXACT
        cfg = model.configuration_with(parse_assignments([f"{k}={v}" for k, v in spec.at.items()], "--at"))
        cfg[ax.name], cfg[ay.name] = 0, 0
        vals = gm.values(cfg)
        x, y = gm.symbol(ax.name), gm.symbol(ay.name)
        vals[x], vals[y] = x, y
        M = gm.evaluator.exact(vals)
        return boundary_curves(sympy.Matrix(M), x, y), ""
    except (ImportError, SymclosureError, ArithmeticError) as exc:
        return None, f"exact boundaries: not available ({str(exc).splitlines()[0][:90]})"


def _legend_handles(df):
    from matplotlib.patches import Patch

    counts = df["status"].value_counts()
    second = df[df["order"].fillna(0) == 2]["status"].value_counts()

    def label(s):
        n2 = int(second[s]) if s in second else 0
        return f"{s} ({int(counts[s])}" + (f"; {n2} at order 2)" if n2 else ")")

    return [Patch(facecolor=COLOURS[s], edgecolor="black", linewidth=0.5, label=label(s))
            for s in STATUSES if s in counts]


def _edges(values):
    import numpy as np

    v = np.asarray(values, dtype=float)
    mid = (v[1:] + v[:-1]) / 2
    return np.concatenate([[v[0] - (mid[0] - v[0])], mid, [v[-1] + (v[-1] - mid[-1])]])


def draw(df, spec, *, fmt: str = "png", model=None, boundaries: bool = True) -> bytes:
    """The picture of a sweep table (1 or 2 axes) as bytes of ``fmt`` ("png", "pdf" or "svg")."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    matplotlib.rcParams["svg.fonttype"] = "none"  # text stays text in SVG (searchable, accessible)
    import numpy as np

    axes = spec.grid.axes
    codes = {s: i for i, s in enumerate(STATUSES)}
    notes = []
    from pathlib import Path

    title = f"{Path(spec.path).name}: {len(df)} points" + (", first order only" if spec.order == 1 else "")
    if len(axes) == 1:
        a = axes[0]
        fig, (top, strip) = plt.subplots(2, 1, sharex=True, figsize=(8, 4.2),
                                         gridspec_kw={"height_ratios": [4, 1]}, constrained_layout=True)
        xs = df[f"{a.name}_float"].to_numpy()
        edges = _edges(xs)
        for status, colour in COLOURS.items():
            sel = (df["status"] == status).to_numpy()
            for k in np.flatnonzero(sel):
                strip.axvspan(edges[k], edges[k + 1], color=colour, linewidth=0)
        second = (df["order"].fillna(0) == 2).to_numpy()
        for k in np.flatnonzero(second):  # order-2 verdicts hatched: order 1 left them undetermined
            strip.axvspan(edges[k], edges[k + 1], fill=False, hatch="//", edgecolor="black", linewidth=0)
        if second.any():
            notes.append("hatched: decided at order 2")
        strip.set_yticks([])
        if len(xs) > 1 and np.nanmax(xs) > np.nanmin(xs):  # the grid range [A, B]; the end cells are halves
            strip.set_xlim(float(np.nanmin(xs)), float(np.nanmax(xs)))
            notes.append(CELL_CAPTION)
        strip.set_xlabel(axis_label(a, model))
        strip.set_ylabel("verdict", rotation=0, ha="right", va="center")
        m = df["margin_float"].to_numpy(dtype=float)
        if np.isfinite(m).any():
            top.plot(xs, m, color="black", linewidth=1.2, marker="." if len(xs) <= 200 else None, label="margin")
            top.axhline(0, color="grey", linewidth=0.6)
            notes.append(MARGIN_CAPTION)
        else:
            top.text(0.5, 0.5, "no certified margin at these points (--no-margin, irrational M, or infeasible)", ha="center",
                     va="center", transform=top.transAxes, color="grey")
        top.set_ylabel("certified margin\n(row-normalised M)")
        if np.isfinite(m).any() and not np.isfinite(m).all():
            notes.append(f"margin at {int(np.isfinite(m).sum())} of {len(m)} points (rational M only)")
        if boundaries and model is not None:
            b, why = _boundaries_1d(spec, model)
            if b is not None and not b.changes:
                notes.append("exact boundaries: one verdict over the whole range")
            elif b is not None:
                for c in b.changes:
                    v = float(_n(c))
                    for axx in (top, strip):
                        axx.axvline(v, color="black", linestyle="--", linewidth=0.8)
                notes.append(f"dashed: exact verdict changes ({len(b.changes)})")
            elif why:
                notes.append(why)
        top.legend(handles=_legend_handles(df), loc="upper left", bbox_to_anchor=(1.01, 1), fontsize=8,
                   title="verdict", title_fontsize=8)
    elif len(axes) == 2:
        ax_, ay = axes
        fig, ax = plt.subplots(figsize=(8, 5.6), constrained_layout=True)
        xs, ys = ax_.values(), ay.values()
        grid = np.full((len(ys), len(xs)), np.nan)
        xi = {v: i for i, v in enumerate(xs)}
        yi = {v: i for i, v in enumerate(ys)}
        for xv, yv, s in zip(df[ax_.name], df[ay.name], df["status"]):
            grid[yi[Fraction(yv)], xi[Fraction(xv)]] = codes[s]
        from matplotlib.colors import BoundaryNorm, ListedColormap

        cmap = ListedColormap([COLOURS[s] for s in STATUSES])
        norm = BoundaryNorm(np.arange(len(STATUSES) + 1) - 0.5, cmap.N)
        ax.pcolormesh(_edges([float(v) for v in xs]), _edges([float(v) for v in ys]), grid, cmap=cmap, norm=norm,
                      shading="flat")
        second = (df["order"].fillna(0) == 2).to_numpy()
        if second.any() and second.sum() <= 5000:  # order-2 verdicts hatched: order 1 left them undetermined
            from matplotlib.patches import Rectangle

            ex, ey = _edges([float(v) for v in xs]), _edges([float(v) for v in ys])
            for xv, yv in zip(df[ax_.name][second], df[ay.name][second]):
                i, j = xi[Fraction(xv)], yi[Fraction(yv)]
                ax.add_patch(Rectangle((ex[i], ey[j]), ex[i + 1] - ex[i], ey[j + 1] - ey[j], fill=False,
                                       hatch="//", edgecolor="black", linewidth=0))
            notes.append("hatched: decided at order 2")
        fx, fy = [float(v) for v in xs], [float(v) for v in ys]
        if min(fx) < max(fx) and min(fy) < max(fy):  # the grid ranges; cells are centred on their points
            ax.set_xlim(min(fx), max(fx))
            ax.set_ylim(min(fy), max(fy))
            notes.append(CELL_CAPTION.replace("verdict cell", "cell").replace("the axis is", "the axes are")
                         .replace("range", "ranges"))
        ax.set_xlabel(axis_label(ax_, model))
        ax.set_ylabel(axis_label(ay, model))
        if boundaries and model is not None:
            curves, why = _boundaries_2d(spec, model)
            if curves:
                X, Y = np.meshgrid(np.linspace(float(ax_.lo), float(ax_.hi), 400),
                                   np.linspace(float(ay.lo), float(ay.hi), 400))
                import sympy

                for p in curves:
                    f = sympy.lambdify(p.gens, p.as_expr(), "numpy")
                    Z = np.broadcast_to(np.asarray(f(X, Y), dtype=float), X.shape)
                    if np.nanmin(Z) < 0 < np.nanmax(Z):
                        ax.contour(X, Y, Z, levels=[0], colors="black", linewidths=1.0)
                notes.append(f"black: exact boundary curves ({len(curves)} polynomials)")
            elif why:
                notes.append(why)
        ax.legend(handles=_legend_handles(df), loc="upper left", bbox_to_anchor=(1.01, 1), fontsize=8,
                  title="verdict", title_fontsize=8)
    else:
        raise SymclosureError(f"a picture shows 1 or 2 varied names, this sweep has {len(axes)}")
    import textwrap

    lines = [line for n in notes for line in textwrap.wrap(n, 110)]  # each note on its own lines, none cut off
    fig.suptitle(title + "".join("\n" + line for line in lines), fontsize=9)
    buf = io.BytesIO()
    fig.savefig(buf, format=fmt, dpi=130, metadata={"Software": None} if fmt == "png" else None)
    plt.close(fig)
    return buf.getvalue()


def _n(v):
    """A float of an exact boundary point, to place a line on the page."""
    import sympy

    return sympy.N(v, 17)
