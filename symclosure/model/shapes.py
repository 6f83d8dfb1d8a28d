r"""Shapes of the grasped object and of the phalanx pads (issue 12, item 1).

Every dimension is exact; a shape of zero size, a degenerate polygon
(repeated or collinear vertices), a pad outside its phalanx or a parametric
curve that is not smooth at the contact is an :class:`~symclosure.errors.InputError`
naming the item.

Objects are described in the *object frame*, which is the palm frame when
the object pose (``u_x, u_y, u_z, psi_x, psi_y, psi_z``) is zero:

* :class:`Polygon` (planar, convex, vertices in either order) — features
  ``"edge i"`` (from vertex i to vertex i+1, 1-based) and ``"vertex i"``;
* :class:`Polyhedron` (convex hull of its vertices) — ``"face i"``, ``"vertex i"``;
* :class:`Disc`, :class:`Sphere` — ``"surface"``;
* :class:`Ellipse`, :class:`Ellipsoid` (axis-aligned in the object frame) — ``"surface"``;
* :class:`Box` (axis-aligned) — ``"face +x"``, ``"face -y"``, ..., ``"vertex i"``;
* :class:`Cylinder` (axis along z) — ``"side"``, ``"top"``, ``"bottom"``;
* :class:`Curve`, a smooth planar curve :math:`(x(t), y(t))` given in sympy,
  counterclockwise — ``"t = VALUE"`` (the contact parameter).

Pads are placed in the *phalanx frame* (origin at the joint, x along the
phalanx of length l, y its normal, z the finger plane's normal):

* :class:`FlatPad` from one point to another; it faces the left of that
  direction (``z x (to - from)``): from ``[0, 0]`` to ``[l, 0]`` is the
  phalanx's own face, normal :math:`y_{i,k}` (eq. 12);
* :class:`RoundedPad`, a ball of a given radius about its centre;
* :class:`PointTip`, a point.

>>> Polygon([[0, 0], [2, 0], [2, 1], [0, 1]]).outward_normal(0)   # edge 1, from vertex 1 to vertex 2
(0, -2, 0)
>>> Polygon([[0, 0], [1, 1], [2, 2]], "triangle")
Traceback (most recent call last):
  ...
symclosure.errors.InputError: object shape triangle: vertices 1, 2, 3 are collinear; expected a convex polygon with distinct corners
>>> FlatPad((0, 0), (3, 0)).check_inside(2, "pad p")
Traceback (most recent call last):
  ...
symclosure.errors.InputError: pad p: x = 3 is outside the phalanx (length 2); a pad lies within 0 <= x <= l
"""

from __future__ import annotations

from dataclasses import dataclass, field
from itertools import combinations

import sympy

from symclosure.errors import InputError
from symclosure.exact.sign import sign
from symclosure.model.quantities import exact_expr

__all__ = [
    "Box",
    "Curve",
    "Cylinder",
    "Disc",
    "Ellipse",
    "Ellipsoid",
    "ArcPolygon",
    "FlatPad",
    "PointTip",
    "Polygon",
    "Polyhedron",
    "RoundedPad",
    "SHAPE_KINDS",
    "Sphere",
    "feature_names",
]

#: Smooth-looking functions that are not smooth everywhere: refused in curves.
_NONSMOOTH = (sympy.Abs, sympy.sign, sympy.Heaviside, sympy.Piecewise, sympy.Min, sympy.Max, sympy.floor,
              sympy.ceiling, sympy.DiracDelta)


def _num(value, where: str) -> sympy.Expr:
    e = exact_expr(value, where)
    if e.free_symbols:
        raise InputError(f"{where}: {e} is not a number; dimensions are exact numbers")
    if not e.is_real and e.is_real is not None:
        raise InputError(f"{where}: {e} is not real")
    return e


def _positive(value, where: str) -> sympy.Expr:
    e = _num(value, where)
    if sign(e, where) <= 0:
        raise InputError(f"{where} = {e}: zero or negative size; expected a positive exact length")
    return e


def _point(value, where: str, dim: int | None = None) -> tuple:
    """A point of 2 or 3 exact coordinates, as 3 (z = 0 for 2)."""
    v = list(value) if isinstance(value, (list, tuple)) else None
    if v is None or len(v) not in ((dim,) if dim else (2, 3)):
        raise InputError(f"{where}: expected {dim or '2 or 3'} exact coordinates, got {value!r}")
    v = [_num(x, f"{where}[{i}]") for i, x in enumerate(v)]
    return tuple(v + [sympy.Integer(0)] * (3 - len(v)))


def _sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def _tidy(e):
    e = sympy.expand(e)
    return sympy.radsimp(e) if not e.is_Rational else e


@dataclass(frozen=True)
class _Shape:
    name: str

    def feature(self, text: str, where: str):
        """The feature named ``text`` (``"edge 2"``, ``"surface"``...), as (kind, data)."""
        raise NotImplementedError  # pragma: no cover - every shape overrides it


def _indexed(text: str, word: str, n: int, where: str, names: str) -> int | None:
    parts = text.split()
    if len(parts) == 2 and parts[0] == word:
        if not parts[1].isdigit() or not 1 <= int(parts[1]) <= n:
            raise InputError(f"{where}: {text!r}; the {word}s are numbered 1..{n}")
        return int(parts[1]) - 1
    return None


def _unknown_feature(where: str, text, names: str):
    return InputError(f"{where}: unknown feature {text!r}; expected {names}")


@dataclass(frozen=True)
class Polygon(_Shape):
    """A convex polygon in the object's x-y plane (vertices kept counterclockwise)."""

    vertices: tuple = ()

    def __init__(self, vertices, name: str = "object"):
        where = f"object shape {name}"
        vs = [_point(v, f"{where}: vertices[{i}]", 2) for i, v in enumerate(vertices)]
        if len(vs) < 3:
            raise InputError(f"{where}: {len(vs)} vertices; a polygon needs at least 3")
        for i, j in combinations(range(len(vs)), 2):
            if vs[i] == vs[j]:
                raise InputError(f"{where}: vertices {i + 1} and {j + 1} are the same point; expected distinct corners")
        n = len(vs)
        signs = []
        for i in range(n):
            a, b, c = vs[i], vs[(i + 1) % n], vs[(i + 2) % n]
            s = sign(_cross(_sub(b, a), _sub(c, b))[2], where)
            if s == 0:
                raise InputError(f"{where}: vertices {i + 1}, {(i + 1) % n + 1}, {(i + 2) % n + 1} are collinear; "
                                 f"expected a convex polygon with distinct corners")
            signs.append(s)
        if len(set(signs)) != 1:
            raise InputError(f"{where}: not convex (the turn changes sense at a vertex); expected a convex polygon")
        object.__setattr__(self, "name", name)
        object.__setattr__(self, "vertices", tuple(vs))
        object.__setattr__(self, "_ccw", signs[0] > 0)

    def outward_normal(self, i: int) -> tuple:
        """Outward normal of edge i (0-based), not normalised: the edge rotated by -90 deg (ccw polygon)."""
        a, b = self.vertices[i], self.vertices[(i + 1) % len(self.vertices)]
        d = _sub(b, a)
        out = (d[1], -d[0], sympy.Integer(0))
        return out if self._ccw else tuple(-x for x in out)

    def feature(self, text, where):
        n = len(self.vertices)
        i = _indexed(text, "edge", n, where, "")
        if i is not None:
            return ("face", self.vertices[i], self.outward_normal(i), (self.vertices[i], self.vertices[(i + 1) % n]))
        i = _indexed(text, "vertex", n, where, "")
        if i is not None:
            return ("vertex", self.vertices[i], None, None)
        raise _unknown_feature(where, text, f"'edge 1'..'edge {n}' or 'vertex 1'..'vertex {n}'")


@dataclass(frozen=True)
class ArcPolygon(Polygon):
    r"""A convex polygon whose edges bulge outwards as circular arcs (x-y plane): the object of Fig. 2c.

    ``edge_radius`` is one radius :math:`\rho` for every edge, or one per edge
    (edge i runs from vertex i to vertex i + 1), ``"inf"`` for a straight edge.
    Edge i (half-length :math:`h_i`) is the minor arc of radius :math:`\rho_i \ge h_i`
    through its vertices, centred at :math:`C_i = m_i - \sqrt{\rho_i^2 - h_i^2}\, \hat n_i`
    (:math:`m_i` the edge's midpoint, :math:`\hat n_i` its outward unit normal): the
    object's curvature radius at a contact on it is :math:`\rho_i`, where a polygon's is
    infinite (Fig. 2b). The outline must stay convex at every vertex.

    >>> t = ArcPolygon([[0, 2], ["-sqrt(3)", -1], ["sqrt(3)", -1]], "13/4")
    >>> t.feature("edge 2", "c")[1]    # the arc below y = -1: its centre 11/4 above it
    (0, 7/4, 0)
    >>> ArcPolygon([[0, 2], ["-sqrt(3)", -1], ["sqrt(3)", -1]], "7/4")
    Traceback (most recent call last):
      ...
    symclosure.errors.InputError: object shape object: edge_radius: the arcs make the outline non-convex at vertex 2; expected a convex object (larger radii)
    """

    edge_radius: tuple = ()

    def __init__(self, vertices, edge_radius, name: str = "object"):
        Polygon.__init__(self, vertices, name)
        where = f"object shape {name}: edge_radius"
        n = len(self.vertices)
        given = list(edge_radius) if isinstance(edge_radius, (list, tuple)) else [edge_radius] * n
        if len(given) != n:
            raise InputError(f"{where}: {len(given)} radii for {n} edges; expected one radius, or one per edge")
        radii = []
        for i, rho in enumerate(given):
            if isinstance(rho, str) and rho.strip() in ("inf", "oo"):
                radii.append(None)
                continue
            rho = _positive(rho, f"{where}[{i}]" if isinstance(edge_radius, (list, tuple)) else where)
            d = _sub(self.vertices[(i + 1) % n], self.vertices[i])
            if sign(4 * rho**2 - _dot(d, d), where) < 0:
                raise InputError(f"{where} = {rho} is less than half of edge {i + 1} "
                                 f"(length {sympy.sstr(_tidy(sympy.sqrt(_dot(d, d))))}); no arc of that radius "
                                 f"joins its vertices")
            radii.append(rho)
        object.__setattr__(self, "edge_radius", tuple(radii))
        for i in range(n):  # convex at vertex i + 1: the outline turns the same way from edge i to edge i + 1
            t_in, t_out = self._tangent(i, 1), self._tangent((i + 1) % n, 0)
            if sign(_cross(t_in, t_out)[2] * (1 if self._ccw else -1), where) < 0:
                raise InputError(f"{where}: the arcs make the outline non-convex at vertex {(i + 1) % n + 1}; "
                                 f"expected a convex object (larger radii)")

    def _arc(self, i: int):
        n = len(self.vertices)
        a, b = self.vertices[i], self.vertices[(i + 1) % n]
        out = self.outward_normal(i)
        L = sympy.sqrt(_dot(out, out))
        unit = tuple(_tidy(x / L) for x in out)
        rho = self.edge_radius[i]
        depth = _tidy(sympy.sqrt(rho**2 - _dot(_sub(b, a), _sub(b, a)) / 4))
        return tuple(_tidy((x + y) / 2 - depth * u) for x, y, u in zip(a, b, unit)), rho, (a, b, unit)

    def _tangent(self, i: int, end: int) -> tuple:
        """The outline's direction at the start (end = 0) or end (1) of edge i, in the vertices' order."""
        n = len(self.vertices)
        a, b = self.vertices[i], self.vertices[(i + 1) % n]
        if self.edge_radius[i] is None:
            return _sub(b, a)
        c, _, _ = self._arc(i)
        x = _sub(b if end else a, c)
        turn = (-x[1], x[0], sympy.Integer(0))  # the arc turns about its centre the way the polygon does
        return turn if self._ccw else tuple(-t for t in turn)

    def feature(self, text, where):
        n = len(self.vertices)
        i = _indexed(text, "edge", n, where, "")
        if i is None or self.edge_radius[i] is None:
            return Polygon.feature(self, text, where)
        centre, rho, chord = self._arc(i)
        return ("arc", centre, rho, chord)


@dataclass(frozen=True)
class Polyhedron(_Shape):
    """The convex hull of its vertices; faces are computed exactly (numbered by first appearance)."""

    vertices: tuple = ()
    faces: tuple = ()  # (point on the face, outward normal, indices of its vertices)

    def __init__(self, vertices, name: str = "object"):
        where = f"object shape {name}"
        vs = [_point(v, f"{where}: vertices[{i}]", 3) for i, v in enumerate(vertices)]
        if len(vs) < 4:
            raise InputError(f"{where}: {len(vs)} vertices; a polyhedron needs at least 4")
        if len(vs) > 64:
            raise InputError(f"{where}: {len(vs)} vertices; at most 64 (limit of the exact hull)")
        for i, j in combinations(range(len(vs)), 2):
            if vs[i] == vs[j]:
                raise InputError(f"{where}: vertices {i + 1} and {j + 1} are the same point")
        faces, planes = [], set()
        for i, j, k in combinations(range(len(vs)), 3):
            nrm = tuple(_tidy(x) for x in _cross(_sub(vs[j], vs[i]), _sub(vs[k], vs[i])))
            if all(x == 0 for x in nrm):
                continue
            side = {sign(_dot(nrm, _sub(v, vs[i])), where) for v in vs}
            if side <= {0, 1}:
                nrm = tuple(-x for x in nrm)
            elif not side <= {0, -1}:
                continue
            g = sympy.gcd_list([x for x in nrm if x != 0]) if all(x.is_Rational for x in nrm) else 1
            key = (tuple(x / g for x in nrm), _tidy(_dot(nrm, vs[i]) / g))
            if key in planes:
                continue
            planes.add(key)
            on = tuple(m for m, v in enumerate(vs) if sign(_dot(nrm, _sub(v, vs[i])), where) == 0)
            faces.append((vs[i], nrm, on))
        if not faces or any(len(on) == len(vs) for _, _, on in faces):
            raise InputError(f"{where}: the vertices are coplanar; a polyhedron needs volume")
        for m in range(len(vs)):
            if sum(1 for _, _, on in faces if m in on) < 3:
                raise InputError(f"{where}: vertex {m + 1} is not a corner of the convex hull (it lies on an edge, "
                                 f"a face or inside); expected the corners only")
        object.__setattr__(self, "name", name)
        object.__setattr__(self, "vertices", tuple(vs))
        object.__setattr__(self, "faces", tuple(faces))

    def feature(self, text, where):
        i = _indexed(text, "face", len(self.faces), where, "")
        if i is not None:
            p, nrm, on = self.faces[i]
            return ("face3", p, nrm, tuple(self.vertices[m] for m in on))
        i = _indexed(text, "vertex", len(self.vertices), where, "")
        if i is not None:
            return ("vertex", self.vertices[i], None, None)
        raise _unknown_feature(where, text, f"'face 1'..'face {len(self.faces)}' or 'vertex 1'..")


@dataclass(frozen=True)
class Disc(_Shape):
    """A disc (planar) of the given radius about its centre."""

    radius: object = 1
    center: tuple = (0, 0, 0)

    def __init__(self, radius, center=(0, 0), name: str = "object"):
        object.__setattr__(self, "name", name)
        object.__setattr__(self, "radius", _positive(radius, f"object shape {name}: radius"))
        object.__setattr__(self, "center", _point(center, f"object shape {name}: center"))

    def feature(self, text, where):
        if text != "surface":
            raise _unknown_feature(where, text, "'surface'")
        return ("ellipsoid", self.center, (self.radius,) * 3, None)


class Sphere(Disc):
    """A sphere of the given radius about its centre."""


@dataclass(frozen=True)
class Ellipse(_Shape):
    """An ellipse with semi-axes (a, b) along the object's x and y axes."""

    axes: tuple = ()
    center: tuple = (0, 0, 0)

    def __init__(self, axes, center=(0, 0), name: str = "object"):
        where = f"object shape {name}"
        n = 3 if type(self) is Ellipsoid else 2
        if not isinstance(axes, (list, tuple)) or len(axes) != n:
            raise InputError(f"{where}: axes: expected {n} semi-axes, got {axes!r}")
        ax = tuple(_positive(a, f"{where}: axes[{i}]") for i, a in enumerate(axes))
        if n == 2:
            ax = ax + (sympy.Integer(1),)  # z unused by a planar ellipse (z stays 0)
        object.__setattr__(self, "name", name)
        object.__setattr__(self, "axes", ax)
        object.__setattr__(self, "center", _point(center, f"{where}: center"))

    def feature(self, text, where):
        if text != "surface":
            raise _unknown_feature(where, text, "'surface'")
        return ("ellipsoid", self.center, self.axes, None)


class Ellipsoid(Ellipse):
    """An ellipsoid with semi-axes (a, b, c) along the object's axes."""


@dataclass(frozen=True)
class Box(_Shape):
    """An axis-aligned box of the given size (full edge lengths) about its centre."""

    size: tuple = ()
    center: tuple = (0, 0, 0)

    def __init__(self, size, center=(0, 0, 0), name: str = "object"):
        where = f"object shape {name}"
        if not isinstance(size, (list, tuple)) or len(size) not in (2, 3):
            raise InputError(f"{where}: size: expected [sx, sy] or [sx, sy, sz], got {size!r}")
        s = tuple(_positive(a, f"{where}: size[{i}]") for i, a in enumerate(size))
        object.__setattr__(self, "name", name)
        object.__setattr__(self, "size", s)
        object.__setattr__(self, "center", _point(center, f"{where}: center"))

    def feature(self, text, where):
        axes = "xyz"[: len(self.size)]
        parts = text.split()
        if len(parts) == 2 and parts[0] == "face" and len(parts[1]) == 2 and parts[1][0] in "+-" and parts[1][1] in axes:
            k = axes.index(parts[1][1])
            sgn = 1 if parts[1][0] == "+" else -1
            nrm = [sympy.Integer(0)] * 3
            nrm[k] = sympy.Integer(sgn)
            p = list(self.center)
            p[k] = p[k] + sgn * self.size[k] / 2
            return ("box_face", tuple(p), tuple(nrm), (self, k))
        i = _indexed(text, "vertex", 2 ** len(self.size), where, "")
        if i is not None:
            p = list(self.center)
            for k in range(len(self.size)):
                p[k] = p[k] + (1 if (i >> k) & 1 else -1) * self.size[k] / 2
            return ("vertex", tuple(p), None, None)
        raise _unknown_feature(where, text, "'face +x', 'face -x', ... or 'vertex i'")


@dataclass(frozen=True)
class Cylinder(_Shape):
    """A cylinder with its axis along the object's z axis."""

    radius: object = 1
    height: object = 1
    center: tuple = (0, 0, 0)

    def __init__(self, radius, height, center=(0, 0, 0), name: str = "object"):
        where = f"object shape {name}"
        object.__setattr__(self, "name", name)
        object.__setattr__(self, "radius", _positive(radius, f"{where}: radius"))
        object.__setattr__(self, "height", _positive(height, f"{where}: height"))
        object.__setattr__(self, "center", _point(center, f"{where}: center"))

    def feature(self, text, where):
        if text == "side":
            return ("cylinder", self.center, (self.radius, self.height), None)
        if text in ("top", "bottom"):
            s = 1 if text == "top" else -1
            c = self.center
            return ("disc_face", (c[0], c[1], c[2] + s * self.height / 2), (0, 0, s), (c, self.radius))
        raise _unknown_feature(where, text, "'side', 'top' or 'bottom'")


_T = sympy.Symbol("t", real=True)


@dataclass(frozen=True)
class Curve(_Shape):
    """A smooth planar curve :math:`(x(t), y(t))`, counterclockwise (the object on its left)."""

    x: object = None
    y: object = None

    def __init__(self, x, y, name: str = "object"):
        where = f"object shape {name}"
        ex = exact_expr(x, f"{where}: x", {"t": _T})
        ey = exact_expr(y, f"{where}: y", {"t": _T})
        for lab, e in (("x", ex), ("y", ey)):
            if e.free_symbols - {_T}:
                raise InputError(f"{where}: {lab} = {e} uses {sorted(map(str, e.free_symbols - {_T}))}; expected "
                                 f"an expression in t only")
        object.__setattr__(self, "name", name)
        object.__setattr__(self, "x", ex)
        object.__setattr__(self, "y", ey)

    def at(self, t0, where: str):
        """Point, tangent and second derivative at t0, proved finite, and the tangent nonzero."""
        t0 = _num(t0, f"{where}: t")
        for e in (self.x, self.y):
            bad = e.atoms(*_NONSMOOTH)
            if bad:
                raise InputError(f"{where}: the curve uses {sorted(map(str, bad))[0]}, which is not smooth; "
                                 f"write it with smooth functions near the contact")
        out = []
        for k in range(3):
            row = []
            for e in (self.x, self.y):
                v = sympy.diff(e, _T, k).subs(_T, t0)
                if v.has(sympy.zoo, sympy.oo, -sympy.oo, sympy.nan) or v.is_real is False or v.is_finite is False:
                    raise InputError(f"{where}: the curve is not smooth at t = {t0} (its derivative of order {k} "
                                     f"is {v}); expected a smooth curve at the contact")
                row.append(sympy.nsimplify(v) if v.has(sympy.Float) else v)
            out.append(tuple(row) + (sympy.Integer(0),))
        if sign(out[1][0] ** 2 + out[1][1] ** 2, f"{where}: |c'(t)|^2") == 0:
            raise InputError(f"{where}: the curve is not smooth at t = {t0} (zero tangent: a cusp or a stop)")
        return out

    def feature(self, text, where):
        name, eq, value = str(text).partition("=")
        if name.strip() != "t" or not eq:
            raise _unknown_feature(where, text, "'t = VALUE', the contact parameter")
        p, d, dd = self.at(value.strip(), where)
        return ("curve", p, (d[1], -d[0], sympy.Integer(0)), (d, dd))


#: The object shapes a model file may name.
SHAPE_KINDS = {
    "polygon": (Polygon, {"vertices"}, set()),
    "arc_polygon": (ArcPolygon, {"vertices", "edge_radius"}, set()),
    "polyhedron": (Polyhedron, {"vertices"}, set()),
    "disc": (Disc, {"radius"}, {"center"}),
    "sphere": (Sphere, {"radius"}, {"center"}),
    "ellipse": (Ellipse, {"axes"}, {"center"}),
    "ellipsoid": (Ellipsoid, {"axes"}, {"center"}),
    "box": (Box, {"size"}, {"center"}),
    "cylinder": (Cylinder, {"radius", "height"}, {"center"}),
    "curve": (Curve, {"x", "y"}, set()),
}


def feature_names(shape) -> str:
    """The features a shape offers (for messages and docs)."""
    return {Polygon: "edge i, vertex i", ArcPolygon: "edge i (an arc), vertex i", Polyhedron: "face i, vertex i", Box: "face +x ... face -z, vertex i",
            Cylinder: "side, top, bottom", Curve: "t = VALUE"}.get(type(shape), "surface")


# --------------------------------------------------------------------------- pads


@dataclass(frozen=True)
class _Pad:
    name: str = "pad"

    def check_inside(self, length, where: str) -> None:
        """Every point of the pad has 0 <= x <= l in the phalanx frame."""
        for p in self.points():
            if sign(p[0], where) < 0 or sign(p[0] - length, where) > 0:
                raise InputError(f"{where}: x = {p[0]} is outside the phalanx (length {length}); a pad lies within "
                                 f"0 <= x <= l")


@dataclass(frozen=True)
class FlatPad(_Pad):
    """A flat pad, the segment from ``start`` to ``end`` (phalanx frame); it faces ``z x (end - start)``."""

    start: tuple = ()
    end: tuple = ()

    def __init__(self, start, end, name: str = "pad"):
        where = f"pad {name}"
        a, b = _point(start, f"{where}: from"), _point(end, f"{where}: to")
        if a == b:
            raise InputError(f"{where}: from and to are the same point; a flat pad has a nonzero length")
        if a[2] != 0 or b[2] != 0:
            raise InputError(f"{where}: a flat pad lies in the finger's plane (z = 0)")
        object.__setattr__(self, "name", name)
        object.__setattr__(self, "start", a)
        object.__setattr__(self, "end", b)

    def points(self):
        return (self.start, self.end)

    @property
    def normal(self) -> tuple:
        """Unit normal in the phalanx frame, exact (possibly algebraic)."""
        d = _sub(self.end, self.start)
        L = sympy.sqrt(d[0] ** 2 + d[1] ** 2)
        return (_tidy(-d[1] / L), _tidy(d[0] / L), sympy.Integer(0))


@dataclass(frozen=True)
class RoundedPad(_Pad):
    """A rounded pad: the ball of radius ``radius`` about ``center`` (phalanx frame)."""

    center: tuple = ()
    radius: object = 1

    def __init__(self, center, radius, name: str = "pad"):
        object.__setattr__(self, "name", name)
        object.__setattr__(self, "center", _point(center, f"pad {name}: center"))
        object.__setattr__(self, "radius", _positive(radius, f"pad {name}: radius"))

    def points(self):
        return (self.center,)


@dataclass(frozen=True)
class PointTip(_Pad):
    """A point tip at ``point`` (phalanx frame): a rounded pad of radius 0."""

    point: tuple = ()
    radius: object = field(default=sympy.Integer(0))

    def __init__(self, point, name: str = "pad"):
        object.__setattr__(self, "name", name)
        object.__setattr__(self, "point", _point(point, f"pad {name}: point"))
        object.__setattr__(self, "radius", sympy.Integer(0))

    @property
    def center(self):
        return self.point

    def points(self):
        return (self.point,)
