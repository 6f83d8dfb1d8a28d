"""Contact gap functions of a planar rigid body from the contact curvatures.

A planar object with configuration :math:`q = (u_x, u_y, \\psi_z)` (its body
frame coincides with the palm frame at :math:`q_0 = 0`) touches fixed fingers
at points :math:`p_i` with unit normals :math:`n_i` pointing into the object,
as in eq. 6. Near contact i, the object's boundary is a circle of radius of
curvature :math:`\\rho_o` and the finger's one of radius :math:`\\rho_f`,
both signed (positive convex, negative concave; ``oo`` flat; a pointed
finger has :math:`\\rho_f = 0`). The centres of curvature are
:math:`c_o = p + \\rho_o n` (in the body) and :math:`c_f = p - \\rho_f n`
(fixed), and the exact gap between the two circles is

.. math::

    \\varphi(q) = \\sigma\\,\\bigl(\\lVert R(\\psi) c_o + t - c_f \\rVert - |\\rho_o + \\rho_f|\\bigr),
    \\qquad \\sigma = \\operatorname{sign}(\\rho_o + \\rho_f),

(the distance between the centres minus the radii; for a concave surface the
smaller circle must stay inside the larger). Flat limits: a flat object face
gives :math:`\\varphi = (R n)\\cdot(R p + t - c_f) - \\rho_f`; a flat finger gives
:math:`\\varphi = n \\cdot (R c_o + t - p) - \\rho_o`.

At :math:`q_0` the gradient is the row :math:`[n^T, (p \\times n)]` of eq. 6,
and the Hessian has the closed form (Rimon and Burdick's relative curvature
form, derived here and checked against the geometry in the tests)

.. math::

    \\nabla^2 \\varphi(q_0) = \\frac{1}{\\rho_o + \\rho_f}\\, r r^T - (n\\cdot p + \\rho_o)\\, e_\\psi e_\\psi^T,
    \\qquad r = \\begin{bmatrix} \\tau \\\\ n\\cdot p + \\rho_o \\end{bmatrix},\\ \\tau = (-n_y, n_x),

whose limits are :math:`\\begin{bmatrix} 0 & \\tau \\\\ \\tau^T & n\\cdot p - \\rho_f\\end{bmatrix}`
for a flat object and :math:`-(n\\cdot p + \\rho_o) e_\\psi e_\\psi^T` for a flat finger.

>>> c = PlanarContact("bottom", point=(0, -1), normal=(0, 1), object_radius=FLAT, finger_radius=0)
>>> gap_hessian(c).tolist()
[[0, 0, -1], [0, 0, 0], [-1, 0, -1]]
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy

from symclosure.exact.parse import exact_value
from symclosure.exact.sign import is_zero, sign, tidy
from symclosure.order2.constraints import ConstraintSystem, check_active, check_table, positive_step
from symclosure.errors import InputError

__all__ = [
    "FLAT",
    "PlanarContact",
    "contact_gap",
    "contact_row",
    "gap_hessian",
    "planar_body_from_table",
    "planar_body_system",
]

#: The radius of curvature of a flat surface.
FLAT = sympy.oo

DEFAULT_VARIABLES = ("u_x", "u_y", "psi_z")


def _radius(value, where: str):
    if value is sympy.oo or (isinstance(value, str) and value.strip().lower() in {"oo", "inf", "flat"}):
        return FLAT
    return exact_value(value, where)


@dataclass(frozen=True)
class PlanarContact:
    """One contact of a planar object with a fixed finger, with its curvatures.

    Parameters
    ----------
    name : str
    point : pair
        Contact point :math:`p` in the palm frame (= body frame at :math:`q_0`).
    normal : pair
        Unit normal :math:`n` at the contact, pointing into the object (eq. 6).
    object_radius, finger_radius :
        Signed radii of curvature :math:`\\rho_o, \\rho_f` (``FLAT`` or ``"inf"``
        for a flat surface, 0 for a vertex or a pointed finger).
    """

    name: str
    point: tuple
    normal: tuple
    object_radius: object = FLAT
    finger_radius: object = 0

    def __post_init__(self):
        w = f"contact {self.name}"
        object.__setattr__(self, "point", tuple(exact_value(x, f"{w}: point[{k}]") for k, x in enumerate(self.point)))
        object.__setattr__(self, "normal", tuple(exact_value(x, f"{w}: normal[{k}]") for k, x in enumerate(self.normal)))
        object.__setattr__(self, "object_radius", _radius(self.object_radius, f"{w}: object_radius"))
        object.__setattr__(self, "finger_radius", _radius(self.finger_radius, f"{w}: finger_radius"))
        if len(self.point) != 2 or len(self.normal) != 2:
            raise InputError(f"{w}: point and normal must have 2 entries (planar)")
        if not is_zero(self.normal[0] ** 2 + self.normal[1] ** 2 - 1, f"{w}: |normal|^2 - 1"):
            raise InputError(f"{w}: normal {list(self.normal)} is not a unit vector (exactly); "
                             "e.g. [\"-sqrt(3)/2\", \"-1/2\"] or [\"3/5\", \"4/5\"]")
        ro, rf = self.object_radius, self.finger_radius
        so = None if ro is FLAT else sign(ro, f"{w}: object_radius")  # every sign by the oracle
        sf = None if rf is FLAT else sign(rf, f"{w}: finger_radius")
        if ro is FLAT and rf is FLAT:
            raise InputError(f"{w}: both surfaces flat is a line contact; model it as two point "
                             "contacts at the ends of the common segment")
        if ro is not FLAT and rf is not FLAT:
            if so == 0 and sf == 0:
                raise InputError(f"{w}: a vertex against a pointed finger has no contact normal")
            if (so < 0 or sf < 0) and not sign(ro + rf, f"{w}: rho_o + rho_f") < 0:
                raise InputError(f"{w}: radii {ro} and {rf}: the concave surface must have the larger "
                                 "radius (rho_o + rho_f < 0), else the surfaces interpenetrate")
            if so < 0 and sf < 0:
                raise InputError(f"{w}: two concave surfaces cannot touch at a point")
        elif ro is FLAT and sf < 0:
            raise InputError(f"{w}: a concave finger cannot touch a flat face at one point")
        elif rf is FLAT and so < 0:
            raise InputError(f"{w}: a concave object cannot touch a flat finger at one point")


def _rot(psi):
    return sympy.Matrix([[sympy.cos(psi), -sympy.sin(psi)], [sympy.sin(psi), sympy.cos(psi)]])


def contact_gap(contact: PlanarContact, x, y, psi) -> sympy.Expr:
    """The exact gap function :math:`\\varphi(u_x, u_y, \\psi_z)` of one contact (module docstring).

    >>> x, y, psi = sympy.symbols("u_x u_y psi_z", real=True)
    >>> disc = PlanarContact("c", (0, -1), (0, 1), object_radius=1, finger_radius=0)
    >>> contact_gap(disc, x, y, psi)        # a unit disc centred at the body origin
    sqrt(u_x**2 + u_y**2 + 2*u_y + 1) - 1
    """
    p = sympy.Matrix(contact.point)
    n = sympy.Matrix(contact.normal)
    t = sympy.Matrix([x, y])
    R = _rot(psi)
    ro, rf = contact.object_radius, contact.finger_radius
    if ro is FLAT:  # the object's face is the line through p, normal n
        c_f = p - rf * n
        return sympy.expand((R * n).dot(R * p + t - c_f) - rf)
    c_o = p + ro * n
    if rf is FLAT:  # the finger's face is the fixed line through p, normal n
        return sympy.expand(n.dot(R * c_o + t - p) - ro)
    s = ro + rf
    c_f = p - rf * n
    d = R * c_o + t - c_f
    sigma = 1 if sign(s, f"contact {contact.name}: rho_o + rho_f") > 0 else -1
    return sigma * (sympy.sqrt(sympy.expand(sympy.trigsimp(d.dot(d)))) - sigma * s)


def contact_row(contact: PlanarContact) -> tuple:
    """Row :math:`[n^T, p \\times n]` of P (eq. 6): the gradient of the gap at :math:`q_0`.

    >>> contact_row(PlanarContact("c", (0, -1), (0, 1)))
    (0, 1, 0)
    """
    (px, py), (nx, ny) = contact.point, contact.normal
    return (nx, ny, tidy(px * ny - py * nx))


def gap_hessian(contact: PlanarContact) -> sympy.Matrix:
    """The closed-form Hessian of :func:`contact_gap` at :math:`q_0` (module docstring)."""
    (px, py), (nx, ny) = contact.point, contact.normal
    tau = (-ny, nx)
    npd = tidy(nx * px + ny * py)
    ro, rf = contact.object_radius, contact.finger_radius
    if ro is FLAT:
        return sympy.Matrix([[0, 0, tau[0]], [0, 0, tau[1]], [tau[0], tau[1], tidy(npd - rf)]])
    if rf is FLAT:
        return sympy.Matrix([[0, 0, 0], [0, 0, 0], [0, 0, tidy(-(npd + ro))]])
    r = sympy.Matrix([tau[0], tau[1], npd + ro])
    H = r * r.T / (ro + rf)
    H[2, 2] -= npd + ro
    return H.applyfunc(tidy)


def planar_body_system(contacts, variables=DEFAULT_VARIABLES, *, name: str = "", source: str = "",
                       at=None, step=None) -> ConstraintSystem:
    """A planar object held by fixed fingers, as a :class:`ConstraintSystem` at :math:`q_0 = 0`.

    ``at`` may give another configuration to study (the contacts are still
    described at :math:`q_0 = 0`); the system must be active there.

    >>> tri = [PlanarContact(f"c{k}", p, n) for k, (p, n) in enumerate([((0, -1), (0, 1))])]
    >>> planar_body_system(tri).matrix()
    ((0, 1, 0),)
    """
    contacts = tuple(contacts)
    if len(variables) != 3:
        raise InputError(f"planar_body: variables must name (u_x, u_y, psi_z); got {list(variables)}")
    syms = tuple(sympy.Symbol(v, real=True) for v in variables)
    phis = tuple(contact_gap(c, *syms) for c in contacts)
    w0 = (0, 0, 0) if at is None else at
    system = ConstraintSystem(
        variables=syms,
        constraints=phis,
        at=tuple(exact_value(v, f"at[{k}]") for k, v in enumerate(w0)),
        names=tuple(c.name for c in contacts),
        name=name,
        source=source,
        notes=tuple(
            f"{c.name}: p = {list(c.point)}, n = {list(c.normal)}, rho_o = {c.object_radius}, "
            f"rho_f = {c.finger_radius}" for c in contacts
        ),
        step=step,
    )
    check_active(system)
    return system


def planar_body_from_table(table, path: str, *, name: str = "", source: str = "", at=None, step=None):
    """Read the ``[planar_body]`` table of a constraint file (see :func:`symclosure.order2.systemfile.loads_system`)."""
    where = f"{path}: planar_body"
    t = check_table(table, where, {"variables", "contact"}, {"contact"})
    variables = t.get("variables", list(DEFAULT_VARIABLES))
    if not isinstance(variables, list) or len(variables) != 3 or not all(isinstance(v, str) for v in variables):
        raise InputError(f"{where}.variables: expected three names, e.g. [\"u_x\", \"u_y\", \"psi_z\"]")
    items = t["contact"]
    if not isinstance(items, list) or not items:
        raise InputError(f"{where}.contact: expected one or more [[planar_body.contact]] tables")
    contacts = []
    for i, c in enumerate(items):
        w = f"{where}.contact[{i}]"
        c = check_table(c, w, {"name", "point", "normal", "object_radius", "finger_radius"}, {"point", "normal"})
        for key in ("point", "normal"):
            if not isinstance(c[key], list) or len(c[key]) != 2:
                raise InputError(f"{w}.{key}: expected two exact numbers, e.g. [\"0\", \"-1\"]")
        try:
            contacts.append(PlanarContact(str(c.get("name", f"c_{i + 1}")), tuple(c["point"]), tuple(c["normal"]),
                                          c.get("object_radius", "inf"), c.get("finger_radius", 0)))
        except InputError as exc:
            raise InputError(f"{w}: {exc}") from None
    w0 = None
    if at is not None:
        at = check_table(at, f"{path}: at", set(variables))
        w0 = [at.get(v, 0) for v in variables]
    return planar_body_system(contacts, tuple(variables), name=name, source=source, at=w0,
                              step=None if step is None else positive_step(step, f"{path}: heuristic.step"))
