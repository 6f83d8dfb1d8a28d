r"""Pictures of the constraints in the space of grasp motions, as in Figs. 8-13 of the paper.

For a grasp with g <= 3 motion components, each row :math:`m_i` of M forbids
the open half-space :math:`\{\dot w : m_i \dot w < 0\}`; the permitted cone
is what is left (eq. 36-38). :func:`plot_system` draws, for the configuration
:math:`w_0` and (optionally) the neighbour configurations of the §V study
(:mod:`symclosure.order2.neighbours`), one panel each:

* g = 1: the line of motions, forbidden parts marked;
* g = 2: the plane, each forbidden half-plane shaded in its own colour (what
  is permitted is left white);
* g = 3: a cube of motions, the boundary plane :math:`m_i \dot w = 0` of each
  constraint (with an arrow towards its permitted side), a few sampled
  permitted directions marked on the unit sphere, and the exact free cone of
  :math:`w_0` (its lines and rays) in black; at a neighbour, the displacement
  direction is drawn back (green) and further (red). When the free cone is one
  line, a 2-D view along it follows (:func:`section_basis`): every row of M is
  orthogonal to the line, so that view loses nothing.

The headline is always the *exact* verdict (order 2 for constraint systems);
the neighbour panels are labelled as the paper's heuristic, and when they
disagree with the exact verdict the reason is printed under them. For a hand
model, a first panel draws the hand and the object (:func:`grasp_scene`).
Axes are the motion components :math:`\dot w_j` (:func:`motion_label`); fonts
are at least 9 pt at 100 dpi; long row names are numbered, with a key.

Pictures are presentation only: the exact entries are converted to floats to
draw them, and nothing here decides a verdict. matplotlib runs with the Agg
backend and writes PNG or PDF files (never a window).
"""

from __future__ import annotations

import io
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import sympy  # noqa: E402

from symclosure import limits  # noqa: E402
from symclosure.errors import InputError  # noqa: E402
from symclosure.files import parse_toml, read_text, write_outputs  # noqa: E402

__all__ = ["PLOT_STEP", "grasp_scene", "motion_label", "plot_command", "plot_matrices", "plot_system", "section_basis"]

_COLOURS = ["tab:blue", "tab:orange", "tab:purple", "tab:brown", "tab:pink", "tab:olive", "tab:cyan", "tab:gray"]

#: Font sizes (points) chosen to stay readable at 100 dpi.
_STYLE = {"font.size": 10, "axes.titlesize": 10.5, "axes.labelsize": 10.5, "xtick.labelsize": 9,
          "ytick.labelsize": 9, "legend.fontsize": 9.5, "figure.titlesize": 12}
_PANEL = 4.3  # inches per panel
_PER_ROW = 3
_LONG_NAME = 24  # longer row names are numbered in the panels, and named in a key under them
_GREEK = {"alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "iota", "kappa", "lambda", "mu",
          "nu", "xi", "pi", "rho", "sigma", "tau", "phi", "chi", "psi", "omega"}


def motion_label(name: str) -> str:
    r"""The axis label of a grasp motion component: its velocity, :math:`\dot w_j` (mathtext).

    >>> motion_label("u_x"), motion_label("psi_z"), motion_label("theta_1_2"), motion_label("q m")
    ('$\\dot{u}_{x}$', '$\\dot{\\psi}_{z}$', '$\\dot{\\theta}_{1,2}$', "q m'")
    """
    import re

    if not re.fullmatch(r"[A-Za-z][A-Za-z0-9]*(_[A-Za-z0-9]+)*", name) or len(name) > 40:
        return f"{name}'"
    base, _, sub = name.partition("_")
    base = f"\\{base}" if base in _GREEK else base
    return f"$\\dot{{{base}}}" + (f"_{{{sub.replace('_', ',')}}}$" if sub else "$")


def _floats(M) -> np.ndarray:
    """Float copies of exact entries, for drawing only."""
    return np.array([[float(sympy.N(sympy.sympify(x), 30)) for x in row] for row in M], dtype=float)


def _vec(v) -> np.ndarray:
    return np.array([float(sympy.N(sympy.sympify(x), 30)) for x in v], dtype=float)


def _plane_polygon(m: np.ndarray, r: float = 1.0):
    """The polygon where the plane m.w = 0 cuts the cube [-r, r]^3 (ordered)."""
    pts = []
    corners = [np.array([x, y, z]) for x in (-r, r) for y in (-r, r) for z in (-r, r)]
    for i, a in enumerate(corners):
        for b in corners[i + 1:]:
            if np.count_nonzero(a != b) != 1:
                continue
            fa, fb = m @ a, m @ b
            if fa == fb:
                continue
            s = fa / (fa - fb)
            if 0 <= s <= 1:
                pts.append(a + s * (b - a))
    if len(pts) < 3:
        return None
    pts = np.array(pts)
    c = pts.mean(axis=0)
    n = m / np.linalg.norm(m)
    u = pts[0] - c
    u /= np.linalg.norm(u)
    w = np.cross(n, u)
    ang = np.arctan2((pts - c) @ w, (pts - c) @ u)
    return pts[np.argsort(ang)]


def _sphere(n: int = 4000) -> np.ndarray:
    """n nearly evenly spread unit vectors (a Fibonacci sphere: no clustering at the poles)."""
    k = np.arange(n) + 0.5
    z = 1 - 2 * k / n
    ph = np.pi * (1 + 5 ** 0.5) * k
    r = np.sqrt(1 - z * z)
    return np.stack([r * np.cos(ph), r * np.sin(ph), z], axis=-1)


#: At most this many sampled permitted directions are marked in a 3-D panel.
_SAMPLES = 12
#: The legend entry of those marks.
SAMPLE_LABEL = "sampled permitted directions\n(unit w' with M w' >= 0, a few marked)"
#: The legend text of the permitted region of a 2-D panel.
PERMITTED_LABEL = "permitted: left white (every shaded side is forbidden)"


def _forbidden_label(row: str) -> str:
    """The legend entry of a constraint's shaded half-plane."""
    return f"{row}: its forbidden side (shaded)"


def _spread_labels(points, texts, project=None, step: float = 0.12) -> list:
    """Label places (left-aligned text) moved apart along z until no two boxes overlap on the page.

    ``project(p)`` gives the page position of a 3-D point (default: drop z,
    for tests); a box is about 0.022 of the cube's page width per character
    wide and 0.12 of its page height high (with a margin). Greedy, in order; at most 12 moves each.
    """
    project = project or (lambda p: np.array([p[0], p[2]]))
    corners = np.array([project(np.array([x, y, z])) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)])
    span = np.ptp(corners, axis=0)
    span[span == 0] = 1.0
    placed, boxes = [], []
    for p, text in zip(points, texts):
        q = np.array(p, dtype=float)
        for _ in range(12):
            x, y = project(q) / span
            w = 0.022 * len(text) * np.ptp(corners[:, 0]) / span[0]
            hit = [b for b in boxes if x < b[0] + b[2] and b[0] < x + w and abs(y - b[1]) < 0.12]
            if not hit:
                break
            q = q + np.array([0, 0, step if y >= hit[0][1] else -step])
        placed.append(q)
        boxes.append((x, y, w))
    return placed


_LABEL_BOX = dict(boxstyle="round,pad=0.15", facecolor="white", edgecolor="none", alpha=0.85)


def _panel3(ax, A, rows, columns, title, exact_lines=(), exact_rays=(), arrows=()):
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    for i, m in enumerate(A):
        col = _COLOURS[i % len(_COLOURS)]
        if not np.any(m):
            continue
        poly = _plane_polygon(m)
        if poly is not None:
            ax.add_collection3d(Poly3DCollection([poly], alpha=0.08, facecolor=col, edgecolor=col, linewidths=1.2))
        d = 0.55 * m / np.linalg.norm(m)
        ax.quiver(0, 0, 0, *d, color=col, arrow_length_ratio=0.25, linewidth=2)
    from mpl_toolkits.mplot3d import proj3d

    ax.view_init(elev=22, azim=-58)
    for setter in (ax.set_xlim, ax.set_ylim, ax.set_zlim):
        setter(-1, 1)

    def project(p):
        x, y, _ = proj3d.proj_transform(p[0], p[1], p[2], ax.get_proj())
        return np.array([x, y])

    tips = [0.8 * m / np.linalg.norm(m) if np.any(m) else None for m in A]
    names = [rows[i] for i, t in enumerate(tips) if t is not None]
    places = iter(_spread_labels([t for t in tips if t is not None], names, project))  # labels never stack
    for i, t in enumerate(tips):
        if t is not None:
            ax.text(*next(places), rows[i], color=_COLOURS[i % len(_COLOURS)], fontsize=9, bbox=_LABEL_BOX,
                    zorder=10)
    pts = _sphere()
    ok = np.flatnonzero(np.all(pts @ A.T >= -1e-9, axis=1))
    if ok.size:
        pick = ok[np.linspace(0, ok.size - 1, min(_SAMPLES, ok.size)).round().astype(int)]
        ax.scatter(*(0.95 * pts[pick]).T, s=30, marker="o", facecolor="white", edgecolor="forestgreen",
                   linewidths=1.5, depthshade=False, label=SAMPLE_LABEL)
    for v in exact_lines:
        v = v / np.linalg.norm(v)
        ax.plot(*np.stack([-v, v]).T, color="black", linewidth=3, label="free line (exact)")
    for v in exact_rays:
        v = v / np.linalg.norm(v)
        ax.plot(*np.stack([0 * v, v]).T, color="black", linewidth=3, label="free ray (exact)")
    for v, colour, label in arrows:
        v = 0.9 * v / np.linalg.norm(v)
        ax.quiver(0, 0, 0, *v, color=colour, arrow_length_ratio=0.2, linewidth=3, label=label)
    for setter in (ax.set_xlim, ax.set_ylim, ax.set_zlim):
        setter(-1, 1)
    for ticks in (ax.set_xticks, ax.set_yticks, ax.set_zticks):
        ticks([-1, 0, 1])
    ax.tick_params(pad=1)
    ax.set_xlabel(motion_label(columns[0]), labelpad=2)
    ax.set_ylabel(motion_label(columns[1]), labelpad=2)
    ax.set_zlabel(motion_label(columns[2]), labelpad=2)
    ax.set_title(title)
    ax.view_init(elev=22, azim=-58)
    ax.set_box_aspect((1, 1, 1), zoom=1.12)  # 3-D axes leave a wide margin by default


def _panel2(ax, A, rows, columns, title, exact_lines=(), exact_rays=(), arrows=(), labels=None):
    xs = np.linspace(-1, 1, 401)
    X, Y = np.meshgrid(xs, xs)
    for i, m in enumerate(A):
        col = _COLOURS[i % len(_COLOURS)]
        if not np.any(m):
            continue
        ax.contourf(X, Y, (m[0] * X + m[1] * Y < 0).astype(float), levels=[0.5, 1.5], colors=[col], alpha=0.18)
        ax.fill([], [], facecolor=col, alpha=0.3, edgecolor=col, label=_forbidden_label(rows[i]))  # legend patch
        t = np.array([-m[1], m[0]]) / np.linalg.norm(m)
        ax.plot([-2 * t[0], 2 * t[0]], [-2 * t[1], 2 * t[1]], color=col, linewidth=1.2)
        u = m / np.linalg.norm(m)
        d = 0.45 * u
        ax.annotate("", xy=d, xytext=(0, 0), arrowprops=dict(arrowstyle="->", color=col, linewidth=2))
        ha = "left" if u[0] > 0.3 else "right" if u[0] < -0.3 else "center"  # beside the tip, clear of the arrow
        va = "bottom" if u[1] > 0.3 else "top" if u[1] < -0.3 else "center"
        ax.annotate(rows[i], xy=d, xytext=(6 * u[0], 6 * u[1]), textcoords="offset points", color=col, fontsize=9,
                    ha=ha, va=va, bbox=_LABEL_BOX)
    ax.fill([], [], facecolor="white", edgecolor="#888", label=PERMITTED_LABEL)  # a legend entry
    for v in exact_lines:
        v = v / np.linalg.norm(v)
        ax.plot([-v[0], v[0]], [-v[1], v[1]], color="black", linewidth=3, label="free line (exact)")
    for v in exact_rays:
        v = v / np.linalg.norm(v)
        ax.plot([0, v[0]], [0, v[1]], color="black", linewidth=3, label="free ray (exact)")
    for v, colour, label in arrows:
        v = 0.9 * v / np.linalg.norm(v)
        ax.annotate("", xy=v, xytext=(0, 0), arrowprops=dict(arrowstyle="->", color=colour, linewidth=2.5))
        ax.plot([], [], color=colour, linewidth=2.5, label=label)  # a legend entry for the arrow
    ax.plot([0], [0], marker="o", color="black", markersize=4)
    ax.set_xlim(-1, 1)
    ax.set_ylim(-1, 1)
    ax.set_xticks([-1, 0, 1])
    ax.set_yticks([-1, 0, 1])
    ax.set_aspect("equal")
    xl, yl = labels if labels is not None else (motion_label(columns[0]), motion_label(columns[1]))
    ax.set_xlabel(xl)
    ax.set_ylabel(yl)
    ax.set_title(title)


def _panel1(ax, A, rows, columns, title, exact_lines=(), exact_rays=(), arrows=()):
    for i, m in enumerate(A[:, 0]):
        col = _COLOURS[i % len(_COLOURS)]
        y = 0.1 * (i + 1)
        if m > 0:
            ax.plot([-1, 0], [y, y], color=col, linewidth=5, label=f"{rows[i]} forbids")
        elif m < 0:
            ax.plot([0, 1], [y, y], color=col, linewidth=5, label=f"{rows[i]} forbids")
    ax.axhline(0, color="black", linewidth=1)
    ax.set_xlim(-1, 1)
    ax.set_xticks([-1, 0, 1])
    ax.set_yticks([])
    ax.set_xlabel(motion_label(columns[0]))
    ax.set_title(title)
    ax.legend(loc="upper left")


def _primitive(v) -> tuple:
    from math import gcd, lcm

    den = lcm(*[x.denominator for x in v]) if v else 1
    ints = [int(x * den) for x in v]
    g = 0
    for k in ints:
        g = gcd(g, k)
    return tuple(k // g for k in ints) if g else tuple(ints)


def section_basis(line) -> tuple[tuple, tuple] | None:
    """An orthogonal integer basis (a, b) of the plane orthogonal to a free line v of a 3-D cone.

    For presentation: C = span(v) + (C on that plane), since every row of M is
    orthogonal to the lineality space. None if v is not rational.

    >>> section_basis((1, 1, 1))
    ((-1, 1, 0), (-1, -1, 2))
    """
    from fractions import Fraction

    try:
        v = [Fraction(str(sympy.nsimplify(x))) if not isinstance(x, (int, Fraction)) else Fraction(x) for x in line]
    except (ValueError, TypeError):
        return None
    ns = sympy.Matrix([[sympy.Rational(x.numerator, x.denominator) for x in v]]).nullspace()
    if len(ns) != 2:
        return None
    a = [Fraction(int(x.p), int(x.q)) for x in ns[0]]
    c = [Fraction(int(x.p), int(x.q)) for x in ns[1]]
    k = sum(x * y for x, y in zip(a, c)) / sum(x * x for x in a)
    b = [y - k * x for x, y in zip(a, c)]
    return _primitive(a), _primitive(b)


def _vec_text(v) -> str:
    return "(" + ", ".join(str(x) for x in v) + ")"


def _direction_label(e, columns) -> str:
    """An axis along an integer direction: the motion's own label when it is a coordinate axis."""
    nonzero = [j for j, x in enumerate(e) if x]
    if len(nonzero) == 1 and abs(e[nonzero[0]]) == 1:
        return ("-" if e[nonzero[0]] < 0 else "") + motion_label(columns[nonzero[0]])
    return f"along {_vec_text(e)}"


def plot_matrices(panels, rows, columns, path, *, suptitle: str = "", section: bool = True, scene=None,
                  footer: str = "") -> list[Path]:
    """Draw one panel per (title, M, exact_lines, exact_rays, arrows) and write ``path``.

    ``path`` may be a single file name or a list of them (``.png``, ``.pdf``).
    An unknown suffix, a missing directory or a place that cannot be written
    raises :class:`~symclosure.errors.InputError` naming the path.

    For g = 3, a panel whose exact free cone is one line (and no ray) is
    followed by a 2-D view on the plane orthogonal to that line
    (:func:`section_basis`), where nothing is lost: every constraint is a line
    there. ``scene(ax)``, if given, draws a first panel (the hand and the
    object); ``footer`` is printed under the panels (the exact headline's reason,
    a disagreement of the heuristic).

    >>> plot_matrices([("M", [[1]], [], [], [])], ["c"], ["x"], "/nonexistent/dir/x.png")
    Traceback (most recent call last):
      ...
    symclosure.errors.InputError: plot: /nonexistent/dir/x.png: the directory /nonexistent/dir does not exist
    """
    import textwrap

    g = len(columns)
    if g > 3 and (panels or scene is None):
        raise InputError(f"plot: g = {g} grasp motion components; pictures of M are drawn for g <= 3 only")
    paths = [Path(path)] if isinstance(path, (str, Path)) else [Path(x) for x in path]
    for out in paths:  # refuse before drawing
        if out.suffix.lower() not in (".png", ".pdf"):
            raise InputError(f"plot: {out}: expected a .png or .pdf output file")
        parent = out.parent if str(out.parent) else Path(".")
        if not parent.is_dir():
            raise InputError(f"plot: {out}: the directory {parent} does not exist")
        if out.is_dir():
            raise InputError(f"plot: {out}: is a directory; expected an output file name")
    drawn = []  # (kind, payload)
    if scene is not None:
        drawn.append(("scene", scene))
    for title, M, lines, rays, arrows in panels:
        flines, frays = [_vec(v) for v in lines], [_vec(v) for v in rays]
        drawn.append(("matrix", (title, M, flines, frays, arrows)))
        if g == 3 and section and len(lines) == 1:
            basis = section_basis(lines[0])
            if basis is not None:
                drawn.append(("section", (M, basis, frays)))
    key = ""
    if panels and max((len(r) for r in rows), default=0) > _LONG_NAME:  # long row names: numbered, with a key below
        key = "Rows: " + "; ".join(f"{i + 1} = {r}" for i, r in enumerate(rows)) + "."
        rows = [str(i + 1) for i in range(len(rows))]
        footer = f"{key} {footer}".strip()
    k = len(drawn)
    ncols = 2 if k == 4 else min(k, _PER_ROW)
    nrows = -(-k // _PER_ROW)
    wrapped = textwrap.wrap(footer, width=int(max(ncols * _PANEL + 0.3, 7.0) * 14)) if footer else []
    per_legend_row = 2 if ncols <= 2 else 3
    empty = nrows * ncols - k  # cells left empty in the last row: the legend goes there
    fig_width = max(_PANEL * ncols + 0.3, 7.0)
    hspace = 0.45 if nrows > 1 else 0.2  # room for the tick labels and a three-line title
    side = min(fig_width * ((0.92 if g == 3 else 0.96) - 0.07) / (ncols + 0.42 * (ncols - 1)), 3.6)  # axes width
    grid_height = side * (nrows + hspace * (nrows - 1))  # square panels (equal aspect): no empty bands
    with matplotlib.rc_context(_STYLE):
        fig = plt.figure(figsize=(fig_width, grid_height + 2.0))
        for p, (kind, payload) in enumerate(drawn):
            if kind == "scene":
                ax = fig.add_subplot(nrows, ncols, p + 1)
                payload(ax)
                continue
            if kind == "section":
                M, (a, b), rays = payload
                A = _floats(M)
                ea, eb = np.array(a, dtype=float), np.array(b, dtype=float)
                ea, eb = ea / np.linalg.norm(ea), eb / np.linalg.norm(eb)
                A2 = np.stack([A @ ea, A @ eb], axis=1)
                ax = fig.add_subplot(nrows, ncols, p + 1)
                r2 = [np.array([r @ ea, r @ eb]) for r in rays if np.linalg.norm([r @ ea, r @ eb]) > 1e-12]
                _panel2(ax, A2, rows, columns, "w0, seen along the free line:\nonly 0 is permitted" if not r2
                        else "w0, seen along the free line", (), r2, (),
                        labels=tuple(_direction_label(e, columns) for e in (a, b)))
                continue
            title, M, lines, rays, arrows = payload
            A = _floats(M)
            if g == 3:
                ax = fig.add_subplot(nrows, ncols, p + 1, projection="3d")
                _panel3(ax, A, rows, columns, title, lines, rays, arrows)
            else:
                ax = fig.add_subplot(nrows, ncols, p + 1)
                (_panel2 if g == 2 else _panel1)(ax, A, rows, columns, title, lines, rays, arrows)
        if suptitle:
            width = int(fig.get_size_inches()[0] * 8.5)  # characters of 12 pt bold per line
            fig.suptitle("\n".join(textwrap.fill(line, width) for line in suptitle.split("\n")), fontweight="bold")
        handles, labels = [], []
        for ax in fig.axes:
            for h, lab in zip(*ax.get_legend_handles_labels()):
                if lab not in labels:
                    handles.append(h)
                    labels.append(lab)
        in_slot = bool(handles) and g >= 2 and empty > 0 and nrows > 1
        legend_rows = -(-len(labels) // per_legend_row) if handles and g >= 2 and not in_slot else 0
        below = 0.25 + 0.22 * len(wrapped) + (0.3 * legend_rows + 0.45 if legend_rows else 0.25)  # inches
        title_lines = max((str(d[1][0]).count("\n") + 1 for d in drawn if d[0] == "matrix"), default=2)
        above = (0.2 + 0.2 * (suptitle.count("\n") + 1) if suptitle else 0.15) + 0.2 + 0.18 * max(title_lines, 2)
        height = grid_height + below + above
        fig.set_size_inches(fig_width, height)
        bottom, top = below / height, 1 - above / height  # the headline, then the panels' titles
        if legend_rows:
            fig.legend(handles, labels, loc="lower center", ncol=min(len(labels), per_legend_row),
                       bbox_to_anchor=(0.5, (0.12 + 0.22 * len(wrapped)) / height))
        if wrapped:
            fig.text(0.5, 0.1 / height, "\n".join(wrapped), ha="center", va="bottom", fontsize=9.5)
        if g == 3 or scene is not None or len(drawn) > 1:  # 3-D axes defeat tight_layout: place the grid
            fig.subplots_adjust(left=0.07, right=0.92 if g == 3 else 0.96, bottom=bottom + 0.02, top=top,
                                wspace=0.42, hspace=hspace)
        else:
            fig.tight_layout(rect=(0, bottom, 1, top))
        if in_slot:  # no empty axes: the legend fills the free cells of the last row
            cells = [fig.add_subplot(nrows, ncols, c) for c in (k + 1, nrows * ncols)]
            first, last = (c.get_position() for c in cells)
            for c in cells:
                c.remove()
            fig.legend(handles, labels, loc="center", ncol=1,
                       bbox_to_anchor=((first.x0 + last.x1) / 2, (first.y0 + first.y1) / 2))
        try:  # render every format first, then write all the files or none
            rendered = {}
            for out in paths:
                buf = io.BytesIO()
                fig.savefig(buf, dpi=100, format=out.suffix.lstrip(".").lower())
                rendered[out] = buf.getvalue()
        finally:
            plt.close(fig)
    try:
        write_outputs(rendered)
    except InputError as exc:
        raise InputError(f"plot: {exc}") from None
    return paths


#: Neighbour step of the pictures: larger than the study's 1/100 so that the permitted
#: cone at a neighbour is visible (the paper's Figs. 12-13 exaggerate it too).
PLOT_STEP = sympy.Rational(limits.PLOT_STEP.numerator, limits.PLOT_STEP.denominator)


def _headline(result) -> str:
    """The exact verdict, as the picture's headline."""
    from symclosure.core.certificate import Undecided

    if isinstance(result, Undecided):
        return "undecided (no verdict): the input is not exact enough to decide"
    return f"exact verdict: {result.verdict.value} (order {result.order})"


def w0_title(columns, at, meaning: str = "the coordinates") -> str:
    """The first panel's title: what w0 is, with the variables' names.

    >>> print(w0_title(["u_x", "x_1"], [0, -1]))
    w0: (u_x, x_1) = (0, -1),
    the coordinates
    """
    return f"w0: ({', '.join(columns)}) = ({', '.join(map(sympy.sstr, at))}),\n{meaning}"


#: What w0 means for a hand model's picture: its constraint functions are written in displacements.
MODEL_W0 = "displacements from the configuration"


def plot_system(system, path, *, neighbours: bool = True, step=PLOT_STEP, scene=None,
                w0_meaning: str = "the coordinates") -> list[Path]:
    """Figs. 11-13 for a :class:`~symclosure.order2.constraints.ConstraintSystem`: w0 and its neighbours.

    The headline is the exact verdict (:func:`~symclosure.order2.second_order.certify_second_order`);
    the neighbours :math:`w_0 \\pm` ``step`` :math:`v` (default :data:`PLOT_STEP`)
    are the paper's §V heuristic, labelled so, and a disagreement with the
    exact verdict is explained under the panels
    (:func:`~symclosure.order2.neighbours.disagreement`). ``scene(ax)`` draws
    the hand and the object in a first panel (:func:`grasp_scene`). The first
    title names w0's variables and what they are (``w0_meaning``: the system
    file's coordinates, or :data:`MODEL_W0` for a hand model's displacements).
    """
    from symclosure.core.certificate import Undecided
    from symclosure.order2.neighbours import disagreement, neighbour_study
    from symclosure.order2.second_order import certify_second_order

    M = system.matrix()
    exact = certify_second_order(system)
    first = None if isinstance(exact, Undecided) else exact.first
    lines, rays = [], []
    verdict = "undecided" if first is None else first.verdict.value
    if first is not None and first.free_cone is not None:
        lines, rays = list(first.free_cone.lineality), list(first.free_cone.rays)  # exact; drawn as floats
    panels = [(f"{w0_title(system.columns, system.at, w0_meaning)}\norder 1: {verdict}", M, lines, rays, [])]
    footer = [] if isinstance(exact, Undecided) else [f"Exact: {exact.reason}."]
    if neighbours and first is not None and first.verdict.value == "undetermined":
        h = neighbour_study(system, step=step)
        for n in h.neighbours:
            v = _vec(n.direction) * n.sense
            sgn = "+" if n.sense > 0 else "-"
            ret = "tends to return" if n.tends_to_return else "does not tend to return"
            bad = f"\n(infeasible there: {', '.join(n.violated)} < 0)" if n.violated else ""
            panels.append((f"§V heuristic, w0 {sgn} {sympy.sstr(h.step)} v:\n{ret}{bad}", n.matrix, [], [],
                           [(-v, "tab:green", "back towards w0"), (v, "tab:red", "further away")]))
        why = disagreement(h, exact)
        footer.append(f"Neighbour panels: the paper's §V heuristic at step {sympy.sstr(h.step)}, not a proof."
                      + (f" It disagrees: {why}" if why else ""))
    name = system.name or "constraint system"
    return plot_matrices(panels, system.names, system.columns, path,
                         suptitle=f"{name}\n{_headline(exact)}", scene=scene, footer=" ".join(footer))


def _number(x, vals) -> float:
    e = sympy.sympify(x)
    if e.free_symbols:
        e = e.xreplace({s: vals.get(s, 0) for s in e.free_symbols})
    return float(sympy.N(e, 30))


def grasp_scene(model, assignments=None):
    """A drawing function ``scene(ax)`` of the hand and the object at a configuration (x-y plane).

    Presentation only: the exact configuration is converted to floats to
    draw the object's shape, the phalanges, the pads (rounded, flat, point)
    and each contact with its normal (into the object).
    """
    from matplotlib.patches import Circle, Ellipse, Polygon as PolygonPatch

    from symclosure.model import shapes as S
    from symclosure.model.fingers import phalanx_frames, phalanx_point
    from symclosure.model.geometry import displacement_symbols, object_placement

    grasp, gm = model.grasp, model.matrix
    vals = gm.values(model.configuration_with(dict(assignments or {})))
    fv = {s: sympy.Float(float(sympy.N(getattr(v, "expr", v), 30)), 30) for s, v in vals.items()}
    for d in displacement_symbols(grasp.object.motions).values():
        fv[d] = sympy.Float(0)
    for f in grasp.hand.fingers:
        for j in f.joints:
            fv.setdefault(j.symbol, sympy.Float(0))

    def num(x):
        return _number(x, fv)

    def pt(v):
        return np.array([num(v[0]), num(v[1])])

    Q, T = object_placement(grasp.object.motions)
    Qf = np.array([[num(Q[i, j]) for j in range(3)] for i in range(3)])
    Tf = np.array([num(T[i]) for i in range(3)])

    def place(xy):
        p = Qf @ np.array([xy[0], xy[1], 0.0]) + Tf
        return p[:2]

    def draw(ax):
        shape = grasp.object.shape
        style = dict(facecolor="#d9e6f2", edgecolor="#1f4e79", linewidth=1.8, zorder=1)
        outline = None
        if isinstance(shape, S.Box):
            cx, cy = num(shape.center[0]), num(shape.center[1])
            sx, sy = num(shape.size[0]) / 2, num(shape.size[1]) / 2
            outline = [(cx - sx, cy - sy), (cx + sx, cy - sy), (cx + sx, cy + sy), (cx - sx, cy + sy)]
        elif isinstance(shape, S.Polygon):
            outline = [(num(v[0]), num(v[1])) for v in shape.vertices]
        elif isinstance(shape, S.Polyhedron):
            xy = np.array([(num(v[0]), num(v[1])) for v in shape.vertices])
            c = xy.mean(axis=0)
            order = np.argsort(np.arctan2(xy[:, 1] - c[1], xy[:, 0] - c[0]))
            outline = [tuple(xy[i]) for i in order]
        elif isinstance(shape, S.Curve):  # sampled over one turn of its parameter
            t = next(iter((shape.x + shape.y).free_symbols), sympy.Symbol("t"))
            fx = sympy.lambdify(t, shape.x, "numpy")
            fy = sympy.lambdify(t, shape.y, "numpy")
            ts = np.linspace(0, 2 * np.pi, 240)
            xs, ys = np.broadcast_to(fx(ts), ts.shape), np.broadcast_to(fy(ts), ts.shape)
            ok = np.isfinite(xs) & np.isfinite(ys)
            ax.plot(*np.array([place(q) for q in zip(xs[ok], ys[ok])]).T, color="#1f4e79", linewidth=1.8)
        if outline is not None:
            ax.add_patch(PolygonPatch([place(p) for p in outline], closed=True, **style))
        elif isinstance(shape, (S.Disc, S.Ellipse, S.Cylinder)):
            c = place((num(shape.center[0]), num(shape.center[1])))
            if isinstance(shape, S.Ellipse):
                w, h = 2 * num(shape.axes[0]), 2 * num(shape.axes[1])
            else:
                w = h = 2 * num(shape.radius)
            angle = float(np.degrees(np.arctan2(Qf[1, 0], Qf[0, 0])))
            ax.add_patch(Ellipse(tuple(c), w, h, angle=angle, **style))
        fingers = {f.name: f for f in grasp.hand.fingers}
        for f in grasp.hand.fingers:
            frames = phalanx_frames(f)
            for i, (R, o) in enumerate(frames):
                a = pt(o)
                Rf = np.array([[num(R[r, c]) for c in range(3)] for r in range(3)])
                b = a + Rf[:2, 0] * num(f.lengths[i])
                ax.plot([a[0], b[0]], [a[1], b[1]], color="#555", linewidth=4, solid_capstyle="round", zorder=2)
                ax.plot([a[0]], [a[1]], marker="o", color="#333", markersize=5, zorder=3)
        for c in grasp.pairings:
            pad = c.pad
            if c.on_palm:
                p0, n0 = pt(pad.point), pt(pad.normal)
                t = np.array([-n0[1], n0[0]])
                ax.plot(*np.stack([p0 - 1.5 * t, p0 + 1.5 * t]).T, color="#555", linewidth=3, zorder=2)
                continue
            R, o = phalanx_frames(fingers[c.finger])[c.phalanx - 1]
            Rf = np.array([[num(R[r, cc]) for cc in range(3)] for r in range(3)])
            of = np.array([num(o[0]), num(o[1]), num(o[2])])

            def world(q):
                return (of + Rf @ np.array([num(q[0]), num(q[1]), num(q[2]) if len(q) > 2 else 0.0]))[:2]

            if isinstance(pad, S.RoundedPad):
                ax.add_patch(Circle(tuple(world(pad.center)), num(pad.radius), facecolor="#bbb", edgecolor="#333",
                                    linewidth=1.5, zorder=2))
            elif isinstance(pad, S.FlatPad):
                ax.plot(*np.stack([world(pad.start), world(pad.end)]).T, color="#333", linewidth=5, zorder=2)
            else:
                ax.plot(*world(pad.point), marker="v", color="#333", markersize=8, zorder=2, linestyle="none",
                        label="point pad (fingertip)")
        contacts = []
        for c in grasp.pairings:
            cf = grasp.contact_functions[c.name]
            contacts.append((c.name, pt(cf.point), pt(cf.normal)))
        for c in grasp.contacts:
            if c.on_palm:
                contacts.append((c.name, pt(c.point), pt(c.normal)))
            else:
                p, n = phalanx_point(fingers[c.finger], c.phalanx, c.location, c.offset, c.normal)
                contacts.append((c.name, pt(p), pt(n)))
        pts = np.array([p for _, p, _ in contacts]) if contacts else np.zeros((1, 2))
        size = max(float(np.ptp(pts[:, 0])), float(np.ptp(pts[:, 1])), 1.0)
        for k, (name, p, n) in enumerate(contacts):
            nn = n / (np.linalg.norm(n) or 1.0)
            ax.annotate("", xy=tuple(p + 0.3 * size * nn), xytext=tuple(p),
                        arrowprops=dict(arrowstyle="->", color="tab:red", linewidth=2), zorder=5)
            ax.plot(*p, marker="o", color="tab:red", markersize=6, zorder=6, linestyle="none",
                    label="contact (arrow: its normal, into the object)")
            ax.text(*(p - 0.16 * size * nn), name, color="tab:red", fontsize=9.5, ha="center", va="center",
                    bbox=_LABEL_BOX, zorder=7)
        ax.set_aspect("equal")
        ax.autoscale_view()
        (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
        cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
        half = 0.75 * max(x1 - x0, y1 - y0, size, 1.0)
        ax.set_xlim(cx - half, cx + half)
        ax.set_ylim(cy - half, cy + half)
        ax.set_xlabel("x (palm frame, model length units)")
        ax.set_ylabel("y (model length units)")
        ax.set_title("the grasp at w0\n(contacts and normals into the object)")

    return draw


def _is_system_file(path) -> bool:
    """A constraint-system file (else a hand model file).

    Any of the tables ``[system]``, ``[planar_body]``, ``[[constraint]]`` makes it a
    constraint-system file, so that a system file missing one of them is refused by
    the system loader (naming what is missing), not read as a hand model, as
    ``symclosure.cli.certify.is_constraint_system`` does.
    """
    try:
        data = parse_toml(read_text(path, "a TOML file"), path)
    except InputError:
        return True  # let the system loader report the problem (an InputError naming the file)
    return "system" in data or "planar_body" in data or "constraint" in data


def _naming(path, call, *args):
    """``call(*args)``, its :class:`~symclosure.errors.InputError` naming ``path`` (configuration errors do not)."""
    try:
        return call(*args)
    except InputError as exc:
        if str(exc).startswith(str(path)):
            raise
        raise type(exc)(f"{path}: {exc}") from None


def plot_command(args) -> int:
    """Run ``symclosure plot``; prints the files written.

    Bad options are refused before any work, in one line naming the file (``--step``
    must be a positive exact rational, ``--at`` names a variable or coordinate of the file).
    """
    from symclosure.order2.constraints import positive_step

    step = positive_step(args.step, f"{args.file}: --step")
    if _is_system_file(args.file):
        from symclosure.order2.second_order import system_at

        if getattr(args, "param", None):
            raise InputError(f"{args.file}: --param applies to hand models with a [parameters] table, not to "
                             f"constraint systems")
        system = system_at(args.file, args.at)
        paths = plot_system(system, args.output, neighbours=not args.no_neighbours, step=step)
    else:  # a hand model file: M at the configuration (no constraint functions, so no neighbours)
        from symclosure.core.certificate import Undecided
        from symclosure.core.dispatch import certify
        from symclosure.model.modelfile import load, parse_assignments, parse_parameters

        model = load(args.file, parse_parameters(getattr(args, "param", None), args.file))
        assignments = parse_assignments(args.at, f"{args.file}: --at")
        scene = _naming(args.file, grasp_scene, model, assignments)  # proves the --at values first
        gm = model.matrix
        geometric = bool(model.grasp.pairings) and not model.grasp.contacts  # its constraint functions exist
        if geometric and gm.g <= 3:
            from symclosure.order2.from_model import system_from_model

            system = system_from_model(model, assignments)
            paths = plot_system(system, args.output, neighbours=not args.no_neighbours, step=step, scene=scene,
                                w0_meaning=MODEL_W0)
            for p in paths:
                print(f"wrote {p}")
            return 0
        M = _naming(args.file, gm.at, model.configuration_with(assignments))
        first = certify(M, columns=list(gm.columns), rows=list(gm.rows))
        exact = first
        if geometric and not isinstance(first, Undecided) and first.verdict.value == "undetermined":
            from symclosure.order2.from_model import system_from_model
            from symclosure.order2.second_order import certify_second_order

            exact = certify_second_order(system_from_model(model, assignments))
        headline = _headline(exact) + ("" if geometric or isinstance(first, Undecided)
                                       or first.verdict.value != "undetermined"
                                       else "; contacts placed by hand: no constraint functions for order 2")
        if gm.g > 3:  # the cone cannot be drawn: the grasp and its exact verdict
            paths = plot_matrices([], gm.rows, gm.columns, args.output, suptitle=f"{model.name}\n{headline}",
                                  scene=scene, footer=f"g = {gm.g} grasp motion components: the cone of M is drawn "
                                                      "for g <= 3 only.")
        else:
            lines = rays = []
            if not isinstance(first, Undecided) and first.free_cone is not None:
                lines, rays = list(first.free_cone.lineality), list(first.free_cone.rays)
            paths = plot_matrices([("M at the configuration (order 1)", M.tolist(), lines, rays, [])],
                                  gm.rows, gm.columns, args.output, suptitle=f"{model.name}\n{headline}", scene=scene)
    for p in paths:
        print(f"wrote {p}")
    return 0
