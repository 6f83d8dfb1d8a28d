r"""Contacts from the geometry: gap functions of a pad and an object feature (issue 12, items 2 and 4).

A *geometric contact* names a pad (on a phalanx, or the palm) and a feature of
the object's shape (:mod:`symclosure.model.shapes`). From the two shapes and
the configuration :math:`w` (object pose, joints) this module builds the
exact gap function :math:`\varphi(w)` — the distance between the two bodies
(or, for a point tip on an ellipse, the implicit function of the ellipse,
which has the same sign) — with :math:`\varphi \ge 0` where they do not
interpenetrate. Its gradient is the contact's row of M:

.. math::

   \nabla\varphi(w_0) = \bigl[\, n^T,\ (p \times n)^T \mid -n^T \partial p/\partial\theta \,\bigr]

(eq. 6, 11, 34: :math:`n` the unit normal from the pad into the object, :math:`p`
the contact point), because the object is moved by a *displacement* from its
pose at :math:`w_0` — a rotation about the palm origin then a translation —
whose first-order terms are the twist :math:`\dot u` of eq. 6. Its Hessian
carries the curvatures of both bodies (order 2, §V).

At a configuration a contact is *checked* (:func:`check_contacts`): the gap is
exactly 0 and the contact lies on the named feature and on the pad (normals
opposite, the point inside the face, the edge, the pad), every claim proved by
:func:`symclosure.exact.sign.sign`; otherwise one line names the contact and
gives the gap. Nothing is solved for: the contacts follow the configuration,
so a pad that has moved along with its jaw keeps touching, and one that has
left the object is refused.

>>> from symclosure.model.shapes import Disc, FlatPad
>>> pair = ContactPairing("c", None, None, PalmPad((0, 0, 0), (0, 1, 0)), "surface")
>>> f = contact_functions(Disc(1, (0, 1)), pair, ("u_x", "u_y", "psi_z"))
>>> zero_pose = {s: 0 for s in pose_symbols().values()}
>>> f.phi.xreplace(zero_pose)        # the disc's height above the palm minus its radius, after a displacement
_d_u_y + cos(_d_psi_z) - 1
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy

from symclosure.errors import InputError
from symclosure.exact.sign import sign
from symclosure.model import shapes as S
from symclosure.model.objects import pose_symbols

__all__ = [
    "ContactFunctions",
    "ContactPairing",
    "PalmPad",
    "check_contacts",
    "configuration_substitution",
    "contact_functions",
    "displacement_symbols",
    "object_placement",
    "phalanx_contact",
    "substitute_values",
]


@dataclass(frozen=True)
class PalmPad:
    """The palm's surface at a contact: the plane through ``point`` with ``normal`` (palm frame), unbounded."""

    point: tuple
    normal: tuple
    name: str = "palm"

    def __post_init__(self):
        n = [sympy.sympify(x) for x in self.normal]
        L = sympy.sqrt(sum(x**2 for x in n))
        object.__setattr__(self, "point", tuple(sympy.sympify(x) for x in self.point))
        object.__setattr__(self, "normal", tuple(sympy.radsimp(x / L) for x in n))


@dataclass(frozen=True)
class ContactPairing:
    """A contact given by geometry: a pad (on a phalanx, or the palm when ``finger`` is None) and a feature."""

    contact: str
    finger: str | None
    phalanx: int | None
    pad: object
    feature: str

    @property
    def name(self) -> str:
        return self.contact

    @property
    def on_palm(self) -> bool:
        return self.finger is None


@dataclass(frozen=True)
class ContactFunctions:
    """Exact functions of one geometric contact, in the configuration and the displacement symbols.

    Attributes
    ----------
    phi : sympy.Expr
        The gap :math:`\\varphi` (>= 0 where the bodies do not interpenetrate).
    exact : bool
        False when :attr:`phi` is exact to first order only (a feature frozen at
        its contact parameter, as for a :class:`~symclosure.model.shapes.Curve`):
        then M is exact but order 2 is refused.
    equalities : tuple of (str, sympy.Expr)
        Quantities that must be exactly 0 at a valid configuration (the gap first).
    inequalities : tuple of (str, sympy.Expr)
        Quantities that must be >= 0 (the contact on the feature and on the pad).
    point, normal : tuple of sympy.Expr
        Contact point and normal into the object (not always unit), palm frame.
    """

    phi: sympy.Expr
    exact: bool
    equalities: tuple
    inequalities: tuple
    point: tuple
    normal: tuple


def displacement_symbols(motions) -> dict:
    """Symbols of the object displacement, one per studied motion (``_d_u_x``, ...)."""
    return {m: sympy.Symbol(f"_d_{m}", real=True) for m in motions}


def _rot(z, y, x, cs) -> sympy.Matrix:
    cz, sz = cs(z)
    cy, sy = cs(y)
    cx, sx = cs(x)
    Rz = sympy.Matrix([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    Ry = sympy.Matrix([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    Rx = sympy.Matrix([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    return Rz * Ry * Rx


def _cs(a):
    if a == 0:
        return sympy.Integer(1), sympy.Integer(0)
    return sympy.cos(a), sympy.sin(a)


def object_placement(motions, disp: dict | None = None):
    r"""(Q, T): a point X of the object frame is at :math:`Q X + T` in the palm frame.

    :math:`Q = R_d R_0`, :math:`T = R_d u_0 + \delta u`: the pose :math:`(u_0, R_0)`
    of the configuration (pose symbols), then the displacement (rotation
    :math:`R_d` about the palm origin, translation :math:`\delta u`) along the studied motions.
    """
    p = pose_symbols()
    disp = displacement_symbols(motions) if disp is None else disp
    R0 = _rot(p["psi_z"], p["psi_y"], p["psi_x"], _cs)
    Rd = _rot(disp.get("psi_z", 0), disp.get("psi_y", 0), disp.get("psi_x", 0), _cs)
    du = sympy.Matrix([disp.get("u_x", 0), disp.get("u_y", 0), disp.get("u_z", 0)])
    u0 = sympy.Matrix([p["u_x"], p["u_y"], p["u_z"]])
    return Rd * R0, Rd * u0 + du


def _v(t) -> sympy.Matrix:
    return sympy.Matrix(list(t))


def _unit(t) -> sympy.Matrix:
    v = _v(t)
    L = sympy.sqrt(sum(x**2 for x in v))
    return (v / L).applyfunc(sympy.radsimp)


def _norm(v: sympy.Matrix) -> sympy.Expr:
    return sympy.sqrt(v.dot(v))


def _polytope_faces(shape):
    """(point, outward unit normal) of every face of a polygon, box or polyhedron, object frame."""
    if isinstance(shape, S.Polygon):
        n = len(shape.vertices)
        return [(_v(shape.vertices[i]), _unit(shape.outward_normal(i))) for i in range(n)]
    if isinstance(shape, S.Polyhedron):
        return [(_v(p), _unit(nrm)) for p, nrm, _ in shape.faces]
    if isinstance(shape, S.Box):
        out = []
        for k in range(len(shape.size)):
            for s in (1, -1):
                p = list(shape.center)
                p[k] = p[k] + s * shape.size[k] / 2
                nrm = [0, 0, 0]
                nrm[k] = s
                out.append((_v(p), _v(nrm)))
        return out
    return None


def _vertices(shape):
    if isinstance(shape, (S.Polygon, S.Polyhedron)):
        return [_v(v) for v in shape.vertices]
    if isinstance(shape, S.Box):
        d = len(shape.size)
        out = []
        for i in range(2**d):
            p = list(shape.center)
            for k in range(d):
                p[k] = p[k] + (1 if (i >> k) & 1 else -1) * shape.size[k] / 2
            out.append(_v(p))
        return out
    return None


def _on_arc(where, feature, chord, X):
    """Inequality: the contact point X (object frame) is on the arc, i.e. outside its chord (a minor arc)."""
    a, _, unit = chord
    return (f"{where}: the contact point is on the arc of {feature} (outside its chord)", (X - _v(a)).dot(_v(unit)))


def _pad_extent(pad, R, o, world_point, label):
    """Inequalities: the contact point lies on the flat pad's segment (phalanx frame)."""
    if not isinstance(pad, S.FlatPad):
        return []
    a, b = _v(pad.start), _v(pad.end)
    d = b - a
    # local . d with local = R^T (X - o), the point in the phalanx frame, is (X - o) . (R d): a transpose,
    # the same number, without the 3 x 3 product R^T (X - o) of two symbolic factors
    s = (world_point - o).dot(R * d)
    return [(f"{label}: the contact point is on pad {pad.name} (not before its start)", s - a.dot(d)),
            (f"{label}: the contact point is on pad {pad.name} (not past its end)", b.dot(d) - s)]


def contact_functions(shape, pairing: ContactPairing, motions, frame=None, disp=None) -> ContactFunctions:
    """The gap function and the checks of one geometric contact (module docstring).

    Parameters
    ----------
    shape : a shape of :mod:`symclosure.model.shapes`
    pairing : ContactPairing
    motions : sequence of str
        The studied object motions (the displacement symbols).
    frame : (R, o), optional
        The pad's phalanx frame in the palm frame (symbolic in the joints); the
        palm (identity) by default.
    """
    where = f"contact {pairing.contact}"
    Q, T = object_placement(motions, disp)
    R, o = frame if frame is not None else (sympy.eye(3), sympy.zeros(3, 1))
    pad = pairing.pad
    feat = shape.feature(pairing.feature, f"{where}: feature")
    kind = feat[0]
    flat = isinstance(pad, (S.FlatPad, PalmPad))
    eqs, ineqs = [], []
    exact = True
    if flat:
        q = o + R * _v(pad.start if isinstance(pad, S.FlatPad) else pad.point)
        n = R * _v(pad.normal)
        m = Q.T * n  # the pad normal in the object frame
        if kind in ("face", "face3", "box_face", "disc_face"):
            raise InputError(f"{where}: a flat pad on a flat {pairing.feature!r} is a line or face contact; "
                             f"use a rounded pad or a point tip, or name a vertex")
        if kind == "cylinder":
            raise InputError(f"{where}: a flat pad on the side of a cylinder is a line contact; use a rounded pad "
                             f"or a point tip")
        if kind == "vertex" and isinstance(shape, S.ArcPolygon):
            raise InputError(f"{where}: a flat pad on a vertex of an arc polygon is not supported (its arcs may cross "
                             f"the pad); name an edge")
        if kind == "arc":  # a flat pad on an arc: as on a disc of the arc's radius, the point on the arc
            C, rho = _v(feat[1]), feat[2]
            phi = n.dot(Q * C + T - q) - rho
            point = Q * C + T - rho * n
            ineqs.append(_on_arc(where, pairing.feature, feat[3], Q.T * (point - T)))
        elif kind == "vertex":
            V = Q * _v(feat[1]) + T
            phi = n.dot(V - q)
            point = V
            for j, Vj in enumerate(_vertices(shape)):
                if Vj != _v(feat[1]):
                    ineqs.append((f"{where}: the pad supports the object at {pairing.feature} (vertex {j + 1} "
                                  f"does not cross the pad's plane)", n.dot(Q * (Vj - _v(feat[1])))))
        elif kind == "ellipsoid":
            C, ax = _v(feat[1]), feat[2]
            A = sympy.diag(*[a**2 for a in ax])
            if len(set(ax)) == 1:  # disc or sphere
                r = ax[0]
                phi = n.dot(Q * C + T - q) - r
                point = Q * C + T - r * n
            else:
                h = sympy.sqrt(sympy.expand((m.T * A * m)[0, 0]))
                phi = n.dot(Q * C + T - q) - h
                point = Q * (C - A * m / h) + T
        elif kind == "curve":
            exact = False
            X0, N = _v(feat[1]), _v(feat[2])
            point = Q * X0 + T
            phi = n.dot(point - q)
            eqs.append((f"{where}: the pad is tangent to the curve at {pairing.feature} (normals opposite)",
                        (n.cross(Q * N))[2] if len(motions) else sympy.Integer(0)))
            ineqs.append((f"{where}: the pad faces the curve at {pairing.feature}", -n.dot(Q * N)))
        else:  # pragma: no cover - every feature kind is listed above
            raise InputError(f"{where}: unsupported feature {pairing.feature!r}")
        normal = n
        ineqs += _pad_extent(pad, R, o, point, where)
    else:
        c = o + R * _v(pad.center)
        r = pad.radius
        if kind in ("face", "face3", "box_face", "disc_face"):
            P = _v(feat[1])
            N = _unit(feat[2])
            phi = (Q * N).dot(c - (Q * P + T)) - r
            X = Q.T * (c - T) - r * N  # the contact point, object frame
            faces = _polytope_faces(shape)
            if faces is not None:
                for j, (Pj, Nj) in enumerate(faces):
                    if Nj != N or Pj.dot(Nj) != P.dot(N):
                        ineqs.append((f"{where}: the contact point is on {pairing.feature} (inside face {j + 1})",
                                      -Nj.dot(X - Pj)))
            if kind == "disc_face":
                Cc, rad = feat[3]
                dxy = sympy.Matrix([X[0] - Cc[0], X[1] - Cc[1]])
                ineqs.append((f"{where}: the contact point is on the {pairing.feature} face", rad**2 - dxy.dot(dxy)))
            normal = -(Q * N)
            point = Q * X + T
        elif kind == "arc":  # a rounded pad or a tip on an arc: as on a disc, the point on the arc
            C, rho = _v(feat[1]), feat[2]
            d = c - (Q * C + T)
            phi = _norm(d) - rho - r
            normal = -d
            point = c - r * d / _norm(d)
            ineqs.append(_on_arc(where, pairing.feature, feat[3], Q.T * (point - T)))
        elif kind == "vertex":
            if r == 0:
                raise InputError(f"{where}: a point tip on a vertex has no contact normal; use a rounded pad or a "
                                 f"flat pad")
            V = Q * _v(feat[1]) + T
            phi = _norm(c - V) - r
            normal = V - c
            point = V
        elif kind == "ellipsoid":
            C, ax = _v(feat[1]), feat[2]
            d = c - (Q * C + T)
            if len(set(ax)) == 1:
                phi = _norm(d) - ax[0] - r
                normal = -d
                point = c - r * d / _norm(d)
            elif r == 0:
                X = Q.T * d
                phi = sum((X[k] / ax[k]) ** 2 for k in range(3)) - 1
                grad = sympy.Matrix([2 * X[k] / ax[k] ** 2 for k in range(3)])
                normal = -(Q * grad)
                point = c
            else:
                raise InputError(f"{where}: a rounded pad on an ellipse or ellipsoid has no closed-form contact "
                                 f"(a root of a quartic); use a point tip or a flat pad")
        elif kind == "cylinder":
            C = _v(feat[1])
            rad, height = feat[2]
            a = Q * sympy.Matrix([0, 0, 1])
            d = c - (Q * C + T)
            radial = d - d.dot(a) * a
            phi = sympy.sqrt(sympy.expand(d.dot(d) - d.dot(a) ** 2)) - rad - r
            normal = -radial
            point = c - r * radial / _norm(radial)
            ineqs += [(f"{where}: the contact point is on the side (below the top)", height / 2 - d.dot(a)),
                      (f"{where}: the contact point is on the side (above the bottom)", height / 2 + d.dot(a))]
        elif kind == "curve":
            exact = False
            X0, N = _v(feat[1]), _unit(feat[2])
            phi = (Q * N).dot(c - (Q * X0 + T)) - r
            X = Q.T * (c - T) - r * N
            tang = X - X0
            eqs.append((f"{where}: the pad touches the curve at {pairing.feature} (tangential offset)",
                        tang.dot(tang)))
            normal = -(Q * N)
            point = Q * X + T
        else:  # pragma: no cover
            raise InputError(f"{where}: unsupported feature {pairing.feature!r}")
    eqs.insert(0, ("gap", phi))
    return ContactFunctions(phi, exact, tuple(eqs), tuple(ineqs), tuple(point), tuple(normal))


def substitute_values(e, vals: dict, skip=frozenset()):
    """``e`` with every configuration symbol but ``skip`` replaced by its exact value (angles by cos and sin).

    ``vals`` maps symbols to exact values or :class:`~symclosure.model.quantities.Angle` s
    (:meth:`~symclosure.model.hand.GraspMatrix.values`).
    """
    from symclosure.model.quantities import Angle

    trig, plain = {}, {}
    for s, v in vals.items():
        if s in skip:
            continue
        if isinstance(v, Angle):
            trig[sympy.cos(s)], trig[sympy.sin(s)] = v.cos, v.sin
            plain[s] = v.expr
        else:
            plain[s] = v
    return e.xreplace(trig).xreplace(plain) if trig else e.xreplace(plain)


def configuration_substitution(vals: dict, angles=(), displaced=None, rename=None):
    r"""A function that puts a configuration's exact values into an expression, in one simultaneous substitution.

    ``vals`` maps symbols to exact values, :class:`~symclosure.model.quantities.Angle` s or
    solved angles (:meth:`~symclosure.model.hand.GraspMatrix.values`). An angle (a symbol of
    ``angles``, a ``psi_`` coordinate, or a value that carries its cosine and sine) enters
    through :math:`\cos` and :math:`\sin`, with their exact values; the cosines and sines of sums
    (a phalanx at :math:`\theta_1 + \theta_2`) are first expanded, node by node, to those of
    single symbols. ``displaced`` maps joint symbols to ``(kind, variable)``: the joint then
    becomes :math:`\theta_0 + \delta` (:math:`\cos(\theta_0 + \delta) = c_0 \cos\delta - s_0 \sin\delta`,
    a prismatic joint :math:`x_0 + \delta`), the displacement of order 2 (eq. 6, §V). ``rename``
    maps further symbols (the object's displacements) to others, in the same pass.

    >>> from symclosure.model.quantities import Angle
    >>> a, x, d = sympy.symbols("a x d", real=True)
    >>> at = configuration_substitution({a: Angle.from_tan_half("1/2"), x: 2}, angles=[a])
    >>> at(x * sympy.cos(a) + sympy.sin(2 * a))
    54/25
    >>> configuration_substitution({a: Angle.from_tan_half("1/2")}, [a], {a: ("revolute", d)})(sympy.sin(a))
    3*sin(d)/5 + 4*cos(d)/5
    """
    from symclosure.model.quantities import Angle

    def cs(v):
        if hasattr(v, "cs"):
            return v.cs
        if isinstance(v, Angle):
            return v.cos, v.sin
        return sympy.cos(v), sympy.sin(v)

    displaced = displaced or {}
    angles = set(angles)
    rep = dict(rename or {})
    for s, v in vals.items():
        if s in displaced:
            continue
        if s in angles or s.name.startswith("psi_") or isinstance(v, Angle) or hasattr(v, "cs"):
            c, si = cs(v)
            rep[sympy.cos(s)], rep[sympy.sin(s)] = c, si
        rep[s] = getattr(v, "expr", v)
    for s, (kind, d) in displaced.items():
        v = vals[s]
        if kind == "revolute":
            c, si = cs(v)
            rep[sympy.cos(s)] = c * sympy.cos(d) - si * sympy.sin(d)
            rep[sympy.sin(s)] = si * sympy.cos(d) + c * sympy.sin(d)
            rep[s] = getattr(v, "expr", v) + d  # outside cos and sin (a member's position)
        else:
            rep[s] = getattr(v, "expr", v) + d

    def at(e):
        trig = {f: sympy.expand_trig(f) for f in e.atoms(sympy.sin, sympy.cos) if not f.args[0].is_Symbol}
        return (e.xreplace(trig) if trig else e).xreplace(rep)

    return at


def phalanx_contact(grasp, pairing: ContactPairing, vals: dict) -> tuple:
    r"""(point, unit normal) of a geometric contact on a phalanx, in the phalanx frame, at the configuration.

    The normal points from the pad into the object (eq. 10); for the force
    analysis (eq. 12-14) it must be the phalanx normal :math:`y_i`, and the
    point's first coordinate is then the location :math:`k_i`.
    """
    from symclosure.exact.sign import tidy
    from symclosure.model.fingers import phalanx_frames

    finger = next(f for f in grasp.hand.fingers if f.name == pairing.finger)
    R, o = phalanx_frames(finger)[pairing.phalanx - 1]
    cf = grasp.contact_functions[pairing.contact]
    zero = {d: 0 for d in displacement_symbols(grasp.object.motions).values()}

    def at(v):
        return sympy.Matrix(v).xreplace(zero).applyfunc(lambda e: tidy(substitute_values(e, vals)))

    R, o = at(R), at(o)
    p = (R.T * (at(cf.point) - o)).applyfunc(tidy)
    n = R.T * at(cf.normal)
    n = (n / sympy.sqrt(n.dot(n))).applyfunc(tidy)
    return tuple(p), tuple(n)


def _show(x) -> str:
    x = sympy.nsimplify(x) if x.has(sympy.Float) else x
    return sympy.sstr(sympy.radsimp(x)) if not x.is_Rational else sympy.sstr(x)


def check_contacts(names, values, labels, path: str = "") -> None:
    """Prove every geometric contact at a configuration, or raise one line naming it.

    ``values[i]`` are the exact values of ``labels[i]`` = (contact, kind, text)
    with kind "eq" (must be 0) or "ge" (must be >= 0).
    """
    pre = f"{path}: " if path else ""
    for (contact, kind, text), v in zip(labels, values):
        s = sign(v, f"{pre}contact {contact}: {text}")
        if kind == "eq" and s != 0:
            if text == "gap":
                state = "does not touch" if s > 0 else "penetrates the object"
                raise InputError(f"{pre}contact {contact} {state} at this configuration: gap = {_show(v)}"
                                 f" (~{float(sympy.N(v, 6)):.6g}); expected exactly 0")
            raise InputError(f"{pre}{text}: {_show(v)}, expected exactly 0")
        if kind == "ge" and s < 0:
            raise InputError(f"{pre}{text} fails at this configuration ({_show(v)} < 0)")
