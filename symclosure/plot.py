"""Pictures of the constraints in the space of grasp motions, as in Figs. 8-13 of the paper.

For a grasp with g <= 3 motion components, each row :math:`m_i` of M forbids
the open half-space :math:`\\{\\dot w : m_i \\dot w < 0\\}`; the permitted cone
is what is left (eq. 36-38). :func:`plot_system` draws, for the configuration
:math:`w_0` and (optionally) the neighbour configurations of the §V study
(:mod:`symclosure.order2.neighbours`), one panel each:

* g = 1: the line of motions, forbidden parts marked;
* g = 2: the plane, each forbidden half-plane shaded in its own colour;
* g = 3: a cube of motions, the boundary plane :math:`m_i \\dot w = 0` of each
  constraint (with an arrow towards its permitted side), the permitted
  directions as points on the unit sphere, and the exact free cone of
  :math:`w_0` (its lines and rays) in black; at a neighbour, the displacement
  direction is drawn back (green) and further (red).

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
from symclosure.files import read_text, write_outputs  # noqa: E402

__all__ = ["PLOT_STEP", "plot_command", "plot_matrices", "plot_system"]

_COLOURS = ["tab:blue", "tab:orange", "tab:purple", "tab:brown", "tab:pink", "tab:olive", "tab:cyan", "tab:gray"]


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


def _sphere(n: int = 70) -> np.ndarray:
    th, ph = np.meshgrid(np.linspace(0, np.pi, n), np.linspace(0, 2 * np.pi, 2 * n))
    return np.stack([np.sin(th) * np.cos(ph), np.sin(th) * np.sin(ph), np.cos(th)], axis=-1).reshape(-1, 3)


def _panel3(ax, A, rows, columns, title, exact_lines=(), exact_rays=(), arrows=()):
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    for i, m in enumerate(A):
        col = _COLOURS[i % len(_COLOURS)]
        if not np.any(m):
            continue
        poly = _plane_polygon(m)
        if poly is not None:
            ax.add_collection3d(Poly3DCollection([poly], alpha=0.18, facecolor=col, edgecolor=col, linewidths=0.6))
        d = 0.6 * m / np.linalg.norm(m)
        ax.quiver(0, 0, 0, *d, color=col, arrow_length_ratio=0.25, linewidth=1.5)
        ax.text(*(1.12 * d), rows[i], color=col, fontsize=8)
    pts = _sphere()
    ok = np.all(pts @ A.T >= -1e-9, axis=1)
    if ok.any():
        ax.scatter(*(0.95 * pts[ok]).T, s=2, color="tab:green", alpha=0.5, label="permitted directions")
    for v in exact_lines:
        v = v / np.linalg.norm(v)
        ax.plot(*np.stack([-v, v]).T, color="black", linewidth=2.5, label="free line (exact)")
    for v in exact_rays:
        v = v / np.linalg.norm(v)
        ax.plot(*np.stack([0 * v, v]).T, color="black", linewidth=2.5, label="free ray (exact)")
    for v, colour, label in arrows:
        v = 0.9 * v / np.linalg.norm(v)
        ax.quiver(0, 0, 0, *v, color=colour, arrow_length_ratio=0.2, linewidth=2.5, label=label)
    ax.set_xlim(-1, 1)
    ax.set_ylim(-1, 1)
    ax.set_zlim(-1, 1)
    ax.set_xlabel(columns[0])
    ax.set_ylabel(columns[1])
    ax.set_zlabel(columns[2])
    ax.set_title(title, fontsize=9)
    ax.view_init(elev=22, azim=-58)


def _panel2(ax, A, rows, columns, title, exact_lines=(), exact_rays=(), arrows=()):
    xs = np.linspace(-1, 1, 401)
    X, Y = np.meshgrid(xs, xs)
    for i, m in enumerate(A):
        col = _COLOURS[i % len(_COLOURS)]
        if not np.any(m):
            continue
        ax.contourf(X, Y, (m[0] * X + m[1] * Y < 0).astype(float), levels=[0.5, 1.5], colors=[col], alpha=0.22)
        t = np.array([-m[1], m[0]]) / np.linalg.norm(m)
        ax.plot([-2 * t[0], 2 * t[0]], [-2 * t[1], 2 * t[1]], color=col, linewidth=1)
        d = 0.5 * m / np.linalg.norm(m)
        ax.annotate("", xy=d, xytext=(0, 0), arrowprops=dict(arrowstyle="->", color=col, linewidth=1.5))
        ax.text(*(1.2 * d), rows[i], color=col, fontsize=8, ha="center", va="center")
    for v in exact_lines:
        v = v / np.linalg.norm(v)
        ax.plot([-v[0], v[0]], [-v[1], v[1]], color="black", linewidth=2.5)
    for v in exact_rays:
        v = v / np.linalg.norm(v)
        ax.plot([0, v[0]], [0, v[1]], color="black", linewidth=2.5)
    for v, colour, label in arrows:
        v = 0.9 * v / np.linalg.norm(v)
        ax.annotate("", xy=v, xytext=(0, 0), arrowprops=dict(arrowstyle="->", color=colour, linewidth=2))
    ax.set_xlim(-1, 1)
    ax.set_ylim(-1, 1)
    ax.set_aspect("equal")
    ax.set_xlabel(columns[0])
    ax.set_ylabel(columns[1])
    ax.set_title(title, fontsize=9)


def _panel1(ax, A, rows, columns, title, exact_lines=(), exact_rays=(), arrows=()):
    for i, m in enumerate(A[:, 0]):
        col = _COLOURS[i % len(_COLOURS)]
        y = 0.1 * (i + 1)
        if m > 0:
            ax.plot([-1, 0], [y, y], color=col, linewidth=4, label=f"{rows[i]} forbids")
        elif m < 0:
            ax.plot([0, 1], [y, y], color=col, linewidth=4, label=f"{rows[i]} forbids")
    ax.axhline(0, color="black", linewidth=1)
    ax.set_xlim(-1, 1)
    ax.set_yticks([])
    ax.set_xlabel(columns[0])
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=7)


def plot_matrices(panels, rows, columns, path, *, suptitle: str = "") -> list[Path]:
    """Draw one panel per (title, M, exact_lines, exact_rays, arrows) and write ``path``.

    ``path`` may be a single file name or a list of them (``.png``, ``.pdf``).
    An unknown suffix, a missing directory or a place that cannot be written
    raises :class:`~symclosure.errors.InputError` naming the path.

    >>> plot_matrices([("M", [[1]], [], [], [])], ["c"], ["x"], "/nonexistent/dir/x.png")
    Traceback (most recent call last):
      ...
    symclosure.errors.InputError: plot: /nonexistent/dir/x.png: the directory /nonexistent/dir does not exist
    """
    g = len(columns)
    if g > 3:
        raise InputError(f"plot: g = {g} grasp motion components; pictures are drawn for g <= 3 only")
    paths = [Path(path)] if isinstance(path, (str, Path)) else [Path(x) for x in path]
    for out in paths:  # refuse before drawing
        if out.suffix.lower() not in (".png", ".pdf"):
            raise InputError(f"plot: {out}: expected a .png or .pdf output file")
        parent = out.parent if str(out.parent) else Path(".")
        if not parent.is_dir():
            raise InputError(f"plot: {out}: the directory {parent} does not exist")
        if out.is_dir():
            raise InputError(f"plot: {out}: is a directory; expected an output file name")
    k = len(panels)
    fig = plt.figure(figsize=(4.6 * k, 4.6))
    for p, (title, M, lines, rays, arrows) in enumerate(panels):
        A = _floats(M)
        if g == 3:
            ax = fig.add_subplot(1, k, p + 1, projection="3d")
            _panel3(ax, A, rows, columns, title, lines, rays, arrows)
        else:
            ax = fig.add_subplot(1, k, p + 1)
            (_panel2 if g == 2 else _panel1)(ax, A, rows, columns, title, lines, rays, arrows)
    if suptitle:
        fig.suptitle(suptitle, fontsize=10)
    handles, labels = [], []
    for ax in fig.axes:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            if lab not in labels:
                handles.append(h)
                labels.append(lab)
    if handles and g == 3:
        fig.legend(handles, labels, loc="lower center", ncol=len(labels), fontsize=8)
    fig.tight_layout(rect=(0, 0.06, 1, 0.95))
    try:  # render every format first, then write all the files or none
        rendered = {}
        for out in paths:
            buf = io.BytesIO()
            fig.savefig(buf, dpi=110, format=out.suffix.lstrip(".").lower())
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


def plot_system(system, path, *, neighbours: bool = True, step=PLOT_STEP) -> list[Path]:
    """Figs. 11-13 for a :class:`~symclosure.order2.constraints.ConstraintSystem`: w0 and its neighbours.

    The neighbours are :math:`w_0 \\pm` ``step`` :math:`v` (default :data:`PLOT_STEP`).
    """
    from symclosure.core.certificate import Undecided
    from symclosure.core.dispatch import certify
    from symclosure.order2.neighbours import neighbour_study

    M = system.matrix()
    first = certify(sympy.Matrix(M), columns=system.columns, rows=system.names)
    lines, rays = [], []
    verdict = "undecided" if isinstance(first, Undecided) else first.verdict.value
    if not isinstance(first, Undecided) and first.free_cone is not None:
        lines = [_vec(v) for v in first.free_cone.lineality]
        rays = [_vec(v) for v in first.free_cone.rays]
    panels = [(f"w0 = ({', '.join(map(sympy.sstr, system.at))}): {verdict}", M, lines, rays, [])]
    if neighbours:
        h = neighbour_study(system, step=step)
        for n in h.neighbours:
            v = _vec(n.direction) * n.sense
            sgn = "+" if n.sense > 0 else "-"
            ret = "tends to return" if n.tends_to_return else "does not tend to return"
            panels.append((f"w0 {sgn} {sympy.sstr(h.step)} v: {ret}", n.matrix, [], [],
                           [(-v, "tab:green", "back towards w0"), (v, "tab:red", "further away")]))
    return plot_matrices(panels, system.names, system.columns, path, suptitle=system.name)


def _is_system_file(path) -> bool:
    """A constraint-system file (else a hand model file).

    Note: this duplicates ``symclosure.cli._is_constraint_system`` (same purpose,
    slightly different test: the keys ``planar_body`` / ``constraint`` here,
    ``system`` there); one of them should go when the CLI settles.
    """
    import tomllib

    try:
        data = tomllib.loads(read_text(path, "a TOML file"))
    except (InputError, tomllib.TOMLDecodeError):
        return True  # let the system loader report the problem (an InputError naming the file)
    return "planar_body" in data or "constraint" in data


def plot_command(args) -> int:
    """Run ``symclosure plot``; prints the files written."""
    if _is_system_file(args.file):
        from symclosure.order2.second_order import system_at

        system = system_at(args.file, args.at)
        paths = plot_system(system, args.output, neighbours=not args.no_neighbours, step=args.step)
    else:  # a hand model file: M at the configuration (no constraint functions, so no neighbours)
        from symclosure.core.certificate import Undecided
        from symclosure.core.dispatch import certify
        from symclosure.model.modelfile import load, parse_assignments

        model = load(args.file)
        if model.grasp.pairings and not model.grasp.contacts:  # contacts from geometry: its constraint functions
            from symclosure.order2.from_model import system_from_model

            system = system_from_model(model, parse_assignments(args.at))
            paths = plot_system(system, args.output, neighbours=not args.no_neighbours, step=args.step)
            for p in paths:
                print(f"wrote {p}")
            return 0
        gm = model.matrix
        M = gm.at(model.configuration_with(parse_assignments(args.at)))
        first = certify(M, columns=list(gm.columns), rows=list(gm.rows))
        lines = rays = []
        verdict = "undecided" if isinstance(first, Undecided) else first.verdict.value
        if not isinstance(first, Undecided) and first.free_cone is not None:
            lines = [_vec(v) for v in first.free_cone.lineality]
            rays = [_vec(v) for v in first.free_cone.rays]
        paths = plot_matrices([(f"M at the configuration: {verdict}", M.tolist(), lines, rays, [])],
                              gm.rows, gm.columns, args.output, suptitle=model.name)
    for p in paths:
        print(f"wrote {p}")
    return 0
