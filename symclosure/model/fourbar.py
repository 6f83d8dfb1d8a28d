r"""Underactuated fingers driven through a chain of four-bar linkages (Fig. 7a).

A planar finger of :math:`n` phalanges is closed by one actuator through
:math:`n-1` four-bar linkages in series, as in the SARAH and MARS hands [1].
This module derives, with sympy and from the geometry alone,

* the loop-closure (position) equation of every stage,
* the rates of the transmission links by implicit differentiation, in
  particular the row :math:`c(\theta)` with :math:`\dot\theta_a = c\,\dot\theta`
  (:func:`actuation_row`), which is the row of :math:`\mathbf K` for a
  non-backdrivable mechanism on the finger input (eq. 27-30),
* the distances :math:`h_i` of the paper's eq. 31 (:func:`h_distances`) and the
  ratios :math:`X_j` (:func:`transmission_ratios`, :func:`ratios_from_h`).

Geometry and conventions
------------------------
All angles are absolute (from the palm's x axis), positive counterclockwise,
and counterclockwise is the closing sense. Stage :math:`i` (:math:`1 \le i \le
n-1`) is the four-bar whose ground link is phalanx :math:`i`::

                          b_i (coupler)
              A_i o---------------------------o B_i
                 /                             \
            a_i /                               \ c_i
               /  psi_i                   phi_i  \
      --------o=================================o--------
             O_i      phalanx i, length l_i    O_{i+1}

* :math:`O_1` is the base joint (on the palm), :math:`O_{i+1} = O_i + l_i
  e(\Theta_i)` with :math:`e(x) = (\cos x, \sin x)` and :math:`\Theta_i =
  \theta_1 + \dots + \theta_i` (the :math:`\theta_i` are *relative* joint
  angles, eq. 29; :math:`\Theta_i` is the direction of phalanx :math:`i`).
* The crank :math:`O_iA_i` (length :math:`a_i`, direction :math:`\psi_i`)
  belongs to the link pivoting at :math:`O_i`: for :math:`i = 1` the
  *actuation bar* :math:`a_1` pivoting on the palm (:math:`\psi_1 = \theta_a`,
  eq. 27); for :math:`i > 1` the intermediate rocker, a rigid bent lever.
* The arm :math:`O_{i+1}B_i` (length :math:`c_i`, direction :math:`\phi_i`)
  belongs to the link pivoting at :math:`O_{i+1}`, at the fixed *offset*
  :math:`\epsilon_i`: :math:`\phi_i = \psi_{i+1} + \epsilon_i` on the rocker
  (:math:`i < n-1`) and :math:`\phi_{n-1} = \Theta_n + \epsilon_{n-1}` on the
  distal phalanx.
* The coupler :math:`A_iB_i` has length :math:`b_i`, so the loop closure of
  stage :math:`i` is :math:`F_i = |A_i - B_i|^2 - b_i^2 = 0`.

:math:`h_i` (:math:`2 \le i \le n`) is defined here as the signed distance from
:math:`O_i` to the point :math:`Q_i` where the coupler line :math:`A_{i-1}B_{i-1}`
meets the axis of phalanx :math:`i-1`, positive in the direction
:math:`O_{i-1} \to O_i`. :math:`Q_i` is the instantaneous centre of the stage's
input link relative to its output link (Kennedy), which gives the stage ratio
:math:`h_i/(h_i + l_{i-1})` of eq. 31 (see ``derivations/sarah_row.md``).

Exact configurations
--------------------
A configuration maps the joint symbols (:func:`joint_symbols`) or their names
(``"theta_1"``, ``"psi_1"``) to exact angles: sympy expressions such as
``pi/6``, or :class:`HalfTangent` values whose sine and cosine are rational.
It must close every loop exactly; :meth:`FourBarFinger.design` chooses the
coupler lengths that do.

References
----------
* [1] T. Laliberté, L. Birglen, C. Gosselin, "Underactuation in robotic
  grasping hands", 2002.
* [36] L. Birglen, C. Gosselin, "Kinetostatic analysis of underactuated
  fingers", IEEE T-RA 20(2), 2004.

Examples
--------
A two-phalanx finger whose coupler is parallel to the phalanx is a
parallelogram: the actuation bar turns as fast as phalanx 2, whatever the
configuration.

>>> import sympy
>>> from symclosure.model.fourbar import FourBarFinger, FourBarStage, actuation_row
>>> f = FourBarFinger(lengths=(2, 1), stages=(FourBarStage(crank=1, coupler=2, rocker=1, offset=0),))
>>> actuation_row(f, at={"theta_1": sympy.pi/6, "theta_2": sympy.pi/3, "psi_1": sympy.pi/2})
Matrix([[1, 1]])
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Mapping

import sympy

from symclosure.errors import InputError, ShapeError
from symclosure.exact.parse import exact_value as read_exact
from symclosure.exact.sign import is_zero, tidy

__all__ = [
    "FourBarFinger",
    "FourBarStage",
    "drive_values",
    "HalfTangent",
    "JointAngles",
    "actuation_row",
    "h_distances",
    "joint_symbols",
    "link_rates",
    "loop_closure",
    "ratios_from_h",
    "transmission_ratios",
]


# --------------------------------------------------------------------------- exact inputs


def exact_value(value, where: str, *, symbolic: bool = True) -> sympy.Expr:
    """Read an exact number (or, if ``symbolic``, an exact expression with symbols): THE reader,
    :func:`symclosure.exact.parse.exact_value`.

    Floats are refused; strings are parsed exactly ("0.1" is 1/10).

    >>> exact_value("0.1", "l_1"), exact_value(Fraction(1, 3), "l_1")
    (1/10, 1/3)
    >>> exact_value(0.5, "l_1")
    Traceback (most recent call last):
      ...
    symclosure.errors.FloatInputError: l_1: got the float 0.5; floats are not exact. Pass the string '0.5' or Fraction(1, 2) instead
    """
    return read_exact(value, where, symbolic=symbolic)


@dataclass(frozen=True)
class HalfTangent:
    r"""The angle :math:`x` given by :math:`t = \tan(x/2)`.

    With a rational :math:`t`, :math:`\cos x = (1-t^2)/(1+t^2)` and
    :math:`\sin x = 2t/(1+t^2)` are rational, which keeps J, K and M rational.

    >>> a = HalfTangent("1/2")
    >>> a.cos, a.sin
    (3/5, 4/5)
    """

    t: object

    def __post_init__(self):
        object.__setattr__(self, "t", exact_value(self.t, "HalfTangent.t"))

    @property
    def cos(self) -> sympy.Expr:
        return (1 - self.t**2) / (1 + self.t**2)

    @property
    def sin(self) -> sympy.Expr:
        return 2 * self.t / (1 + self.t**2)

    @property
    def angle(self) -> sympy.Expr:
        """The angle itself, :math:`2\\arctan t` (for display)."""
        return 2 * sympy.atan(self.t)


def _angle(value, where: str) -> HalfTangent | sympy.Expr:
    if isinstance(value, HalfTangent):
        return value
    return exact_value(value, where)


def _cos_sin(angle) -> tuple[sympy.Expr, sympy.Expr]:
    if isinstance(angle, HalfTangent):
        return angle.cos, angle.sin
    return sympy.cos(angle), sympy.sin(angle)


def _e(cs) -> sympy.Matrix:
    return sympy.Matrix([cs[0], cs[1]])


def _rot_sum(*pairs) -> tuple[sympy.Expr, sympy.Expr]:
    """cos and sin of a sum of angles, from their cos and sin (no trig of sums)."""
    c, s = sympy.Integer(1), sympy.Integer(0)
    for ci, si in pairs:
        c, s = sympy.expand(c * ci - s * si), sympy.expand(s * ci + c * si)
    return c, s


def _cross(u, v) -> sympy.Expr:
    return u[0] * v[1] - u[1] * v[0]


# --------------------------------------------------------------------------- the model


@dataclass(frozen=True)
class FourBarStage:
    """One four-bar stage, grounded on phalanx i (see the module sketch).

    Parameters
    ----------
    crank : exact
        :math:`a_i`, length of the arm :math:`O_iA_i` (the actuation bar for i = 1).
    coupler : exact
        :math:`b_i`, length of the coupler :math:`A_iB_i`.
    rocker : exact
        :math:`c_i`, length of the arm :math:`O_{i+1}B_i`.
    offset : exact angle or HalfTangent
        :math:`\\epsilon_i`, fixed angle from the crank :math:`a_{i+1}` of the
        next rocker (or from the axis of phalanx n, for the last stage) to the
        arm :math:`O_{i+1}B_i`.
    """

    crank: object
    coupler: object
    rocker: object
    offset: object = 0

    def __post_init__(self):
        for name in ("crank", "coupler", "rocker"):
            object.__setattr__(self, name, exact_value(getattr(self, name), f"FourBarStage.{name}"))
        object.__setattr__(self, "offset", _angle(self.offset, "FourBarStage.offset"))


class JointAngles:
    """The angle symbols of an n-phalanx driven finger, for a class with ``n`` (eq. 29).

    ``theta`` are the relative joint angles; ``psi`` the n - 1 angles of the drive: the crank
    directions of a four-bar finger (:math:`\\psi_1 = \\theta_a`) or the idler angles of a tendon
    finger (:math:`\\psi_n = \\Theta_n`).
    """

    @property
    def theta(self) -> tuple[sympy.Symbol, ...]:
        """Relative joint angles :math:`\\theta_1, \\dots, \\theta_n` (eq. 29)."""
        return joint_symbols(self.n)[0]

    @property
    def psi(self) -> tuple[sympy.Symbol, ...]:
        """The drive's angles :math:`\\psi_1, \\dots, \\psi_{n-1}`."""
        return joint_symbols(self.n)[1]


@dataclass(frozen=True)
class FourBarFinger(JointAngles):
    """A planar finger of n phalanges driven through n - 1 four-bar stages (Fig. 7a).

    Parameters
    ----------
    lengths : sequence of exact
        Phalanx lengths :math:`l_1, \\dots, l_n` (:math:`l_n` only matters for contacts).
    stages : sequence of FourBarStage
        The n - 1 stages; stage i is grounded on phalanx i.
    """

    lengths: tuple
    stages: tuple

    def __post_init__(self):
        lengths = tuple(exact_value(l, f"FourBarFinger.lengths[{i}]") for i, l in enumerate(self.lengths))
        stages = tuple(self.stages)
        if not lengths:
            raise ShapeError("FourBarFinger.lengths: expected at least one phalanx length")
        if len(stages) != len(lengths) - 1:
            raise ShapeError(
                f"FourBarFinger.stages: a finger of {len(lengths)} phalanges has {len(lengths) - 1} "
                f"four-bar stages, got {len(stages)}"
            )
        for i, s in enumerate(stages):
            if not isinstance(s, FourBarStage):
                raise InputError(f"FourBarFinger.stages[{i}]: expected a FourBarStage, got {type(s).__name__}")
        object.__setattr__(self, "lengths", lengths)
        object.__setattr__(self, "stages", stages)

    @property
    def n(self) -> int:
        """Number of phalanges."""
        return len(self.lengths)

    @classmethod
    def design(cls, lengths, cranks, rockers, offsets, at) -> "FourBarFinger":
        """The finger whose couplers close every loop exactly at the configuration ``at``.

        :math:`b_i = |A_i B_i|` at ``at`` (exact, possibly a square root).

        >>> f = FourBarFinger.design((1, 1), cranks=(1,), rockers=(1,), offsets=(0,),
        ...     at={"theta_1": 0, "theta_2": 0, "psi_1": HalfTangent(1)})
        >>> f.stages[0].coupler
        sqrt(5)
        """
        lengths = tuple(lengths)
        k = len(lengths) - 1
        for name, seq in (("cranks", cranks), ("rockers", rockers), ("offsets", offsets)):
            if len(tuple(seq)) != k:
                raise ShapeError(f"FourBarFinger.design: {name} needs {k} entries, got {len(tuple(seq))}")
        draft = cls(lengths, tuple(FourBarStage(a, 1, c, e) for a, c, e in zip(cranks, rockers, offsets)))
        cs = _configuration(draft, at)
        pts = _points(draft, cs)
        stages = []
        for i, st in enumerate(draft.stages):
            A, B = pts["A"][i], pts["B"][i]
            b2 = _exact_simplify((A - B).dot(A - B))
            stages.append(FourBarStage(st.crank, sympy.sqrt(b2), st.rocker, st.offset))
        return cls(lengths, tuple(stages))


def joint_symbols(n: int) -> tuple[tuple[sympy.Symbol, ...], tuple[sympy.Symbol, ...]]:
    """The symbols :math:`(\\theta_1..\\theta_n)` and :math:`(\\psi_1..\\psi_{n-1})`.

    >>> joint_symbols(3)
    ((theta_1, theta_2, theta_3), (psi_1, psi_2))
    """
    theta = tuple(sympy.Symbol(f"theta_{i}", real=True) for i in range(1, n + 1))
    psi = tuple(sympy.Symbol(f"psi_{i}", real=True) for i in range(1, n))
    return theta, psi


# --------------------------------------------------------------------------- geometry


def drive_values(drive, finger, values: dict) -> dict:
    """The four-bar's own joint values ``theta_i``/``psi_i`` of ``finger`` at a model configuration.

    ``drive`` names the crank coordinates (``drive.coordinates``); ``values`` maps the model's
    symbols to exact values or :class:`~symclosure.model.quantities.Angle`; angles become
    :class:`HalfTangent` values so that the loop stays rational where it can.
    """
    from symclosure.model.quantities import Angle

    theta, psi = joint_symbols(finger.n)
    names = {str(t): j.symbol for t, j in zip(theta, finger.joints)}
    names.update({str(p): sympy.Symbol(drive.coordinates[str(p)], real=True) for p in psi})
    at = {}
    for local, s in names.items():
        v = values.get(s)
        if v is not None:
            at[local] = HalfTangent(v.tan_half) if isinstance(v, Angle) else v
    return at


def _symbolic_cs(finger: FourBarFinger) -> dict:
    """cos/sin pairs of the joint symbols, as sympy trig functions."""
    theta, psi = finger.theta, finger.psi
    return {s: (sympy.cos(s), sympy.sin(s)) for s in theta + psi}


def _configuration(finger, at: Mapping, symbols=None) -> dict:
    """Exact cos/sin pairs of every joint symbol (or of ``symbols``) at a configuration."""
    if not isinstance(at, Mapping):
        raise InputError(f"configuration: expected a mapping from joint names to exact angles, got {type(at).__name__}")
    symbols = tuple(finger.theta + finger.psi) if symbols is None else tuple(symbols)
    by_name = {str(s): s for s in symbols}
    cs = {}
    for key, value in at.items():
        name = str(key)
        if name not in by_name:
            raise InputError(f"configuration: unknown joint {name!r}; expected one of {', '.join(by_name)}")
        ang = _angle(value, f"configuration[{name!r}]")
        if not isinstance(ang, HalfTangent) and ang.free_symbols:
            raise InputError(f"configuration[{name!r}]: {ang} is not a number")
        cs[by_name[name]] = _cos_sin(ang)
    missing = [n for n, s in by_name.items() if s not in cs]
    if missing:
        raise InputError(f"configuration: no angle given for {', '.join(missing)}")
    return cs


def _points(finger: FourBarFinger, cs: dict) -> dict:
    """Joint centres O_i, crank ends A_i, arm ends B_i and phalanx directions."""
    theta, psi = finger.theta, finger.psi
    n = finger.n
    Theta = []  # cos/sin of the absolute phalanx directions
    acc = []
    for j in range(n):
        acc.append(cs[theta[j]])
        Theta.append(_rot_sum(*acc))
    O = [sympy.zeros(2, 1)]
    for i in range(n - 1):
        O.append(O[-1] + finger.lengths[i] * _e(Theta[i]))
    A, B = [], []
    for i, st in enumerate(finger.stages):
        A.append(O[i] + st.crank * _e(cs[psi[i]]))
        base = cs[psi[i + 1]] if i + 1 < n - 1 else Theta[n - 1]
        B.append(O[i + 1] + st.rocker * _e(_rot_sum(base, _cos_sin(st.offset))))
    return {"O": O, "A": A, "B": B, "Theta": Theta}


def loop_closure(finger: FourBarFinger) -> tuple[sympy.Expr, ...]:
    """The loop-closure equations :math:`F_i = |A_i - B_i|^2 - b_i^2 = 0`, one per stage.

    In terms of the cosines and sines of the joint symbols.

    >>> f = FourBarFinger((2, 1), (FourBarStage(1, 2, 1, 0),))
    >>> F, = loop_closure(f)
    >>> t1, t2 = f.theta; p1, = f.psi
    >>> sympy.simplify(F.subs(p1, t1 + t2))  # a parallelogram: crank parallel to rocker
    0
    """
    pts = _points(finger, _symbolic_cs(finger))
    return tuple(
        sympy.expand((A - B).dot(A - B) - st.coupler**2)
        for A, B, st in zip(pts["A"], pts["B"], finger.stages)
    )


# --------------------------------------------------------------------------- rates


def _jacobians(finger: FourBarFinger):
    F = sympy.Matrix(loop_closure(finger))
    theta, psi = finger.theta, finger.psi
    return F.jacobian(list(psi)), F.jacobian(list(theta))


def _substitute(expr, finger: FourBarFinger, cs: dict):
    rep = {}
    for s, (c, si) in cs.items():
        rep[sympy.cos(s)] = c
        rep[sympy.sin(s)] = si
    return expr.xreplace(rep)


# THE exact tidying and THE zero test (symclosure.exact.sign); the old private names stay for callers.
_exact_simplify = tidy


def _is_zero(v: sympy.Expr, where: str) -> bool:
    """Exact zero test by the one oracle (raises SignUndecidable rather than guess)."""
    return is_zero(v, where)


def _check_closure(finger: FourBarFinger, cs: dict) -> None:
    for i, F in enumerate(loop_closure(finger)):
        r = _substitute(F, finger, cs)
        if not _is_zero(r, f"stage {i + 1}"):
            raise InputError(
                f"configuration: loop {i + 1} does not close (|A_{i + 1}B_{i + 1}|^2 - b_{i + 1}^2 = "
                f"{_exact_simplify(r)}); give angles that close every loop, or build the finger with "
                f"FourBarFinger.design(..., at=...)"
            )


def link_rates(finger: FourBarFinger, at: Mapping | None = None) -> sympy.Matrix:
    r"""The matrix :math:`R` with :math:`\dot\psi = R\,\dot\theta` (implicit differentiation).

    From :math:`F(\theta, \psi) = 0`: :math:`F_\psi \dot\psi + F_\theta \dot\theta = 0`,
    and :math:`F_\psi` is upper bidiagonal (stage i involves :math:`\psi_i` and
    :math:`\psi_{i+1}`), so :math:`R = -F_\psi^{-1} F_\theta` by back substitution.

    Parameters
    ----------
    finger : FourBarFinger
    at : mapping, optional
        An exact configuration; without it the result is symbolic in the
        cosines and sines of the joint symbols.

    Returns
    -------
    sympy.Matrix
        Shape (n - 1, n).
    """
    Fpsi, Ftheta = _jacobians(finger)
    if at is not None:
        cs = _configuration(finger, at)
        _check_closure(finger, cs)
        Fpsi = Fpsi.applyfunc(lambda e: _exact_simplify(_substitute(e, finger, cs)))
        Ftheta = Ftheta.applyfunc(lambda e: _exact_simplify(_substitute(e, finger, cs)))
    for i in range(Fpsi.rows):
        if (at is not None and _is_zero(Fpsi[i, i], f"stage {i + 1}")) or Fpsi[i, i] == 0:
            raise InputError(
                f"stage {i + 1} is at a singular (dead-centre) position: its crank a_{i + 1} and "
                f"coupler b_{i + 1} are aligned, so the transmission ratio is undefined"
            )
    R = Fpsi.upper_triangular_solve(-Ftheta)
    if at is not None:
        R = R.applyfunc(_exact_simplify)
    return R


def actuation_row(finger: FourBarFinger, at: Mapping | None = None, angles: str = "relative") -> sympy.Matrix:
    r"""The row :math:`c` with :math:`\dot\theta_a = c\,\dot\theta` (eq. 27-30).

    :math:`\dot\theta_a = \dot\psi_1` is the velocity of the actuation bar
    :math:`a_1` relative to the palm. This is the row of :math:`\mathbf K`
    for a non-backdrivable mechanism at the finger input.

    Parameters
    ----------
    finger : FourBarFinger
    at : mapping, optional
        Exact configuration; symbolic result without it.
    angles : {"relative", "absolute"}
        Coordinates of :math:`\dot\theta`: the relative joint velocities of
        eq. 29 (default) or the absolute phalanx velocities
        :math:`\dot\Theta_j = \dot\theta_1 + \dots + \dot\theta_j`.

    >>> f = FourBarFinger((2, 1), (FourBarStage(1, 2, 1, 0),))
    >>> at = {"theta_1": 0, "theta_2": sympy.pi/2, "psi_1": sympy.pi/2}
    >>> actuation_row(f, at), actuation_row(f, at, angles="absolute")
    (Matrix([[1, 1]]), Matrix([[0, 1]]))
    """
    if angles not in ("relative", "absolute"):
        raise InputError(f"angles: expected 'relative' or 'absolute', got {angles!r}")
    n = finger.n
    if n == 1:
        row = sympy.Matrix([[1]])
    else:
        row = link_rates(finger, at)[0, :]
    if angles == "absolute":
        # theta_j = Theta_j - Theta_{j-1}: coefficient of Theta_j is c_j - c_{j+1}
        row = sympy.Matrix([[row[j] - (row[j + 1] if j + 1 < n else 0) for j in range(n)]])
        if at is not None:
            row = row.applyfunc(_exact_simplify)
    return row


def transmission_ratios(finger: FourBarFinger, at: Mapping | None = None) -> tuple[sympy.Expr, ...]:
    r"""The ratios :math:`X_1, \dots, X_n` of eq. 30-31, from the derived row: :math:`X_j = -c_j`.

    :math:`X_1 = -1` always (a rigid rotation of the whole finger turns the
    actuation bar with it), matching eq. 31's empty product.

    >>> f = FourBarFinger((2, 1), (FourBarStage(1, 2, 1, 0),))
    >>> transmission_ratios(f, {"theta_1": 0, "theta_2": sympy.pi/2, "psi_1": sympy.pi/2})
    (-1, -1)
    """
    return tuple(-c for c in actuation_row(finger, at))


def h_distances(finger: FourBarFinger, at: Mapping | None = None) -> tuple[sympy.Expr, ...]:
    r"""The distances :math:`h_2, \dots, h_n` of eq. 31 (module docstring: definition).

    :math:`h_i` is the signed distance from :math:`O_i` to the intersection
    :math:`Q_i` of the coupler line :math:`A_{i-1}B_{i-1}` with the axis of
    phalanx :math:`i-1`, positive from :math:`O_{i-1}` towards :math:`O_i`.
    Undefined (an error) when the coupler is parallel to the phalanx; the
    ratio itself is then 1 and :func:`transmission_ratios` still applies.

    >>> f = FourBarFinger.design((1, 1), cranks=(1,), rockers=(1,), offsets=(0,),
    ...     at={"theta_1": 0, "theta_2": 0, "psi_1": HalfTangent(1)})
    >>> at = {"theta_1": 0, "theta_2": 0, "psi_1": HalfTangent(1)}
    >>> h = h_distances(f, at); h
    (1,)
    >>> ratios_from_h(h, f.lengths), transmission_ratios(f, at)
    ((-1, -1/2), (-1, -1/2))
    """
    cs = _symbolic_cs(finger) if at is None else _configuration(finger, at)
    if at is not None:
        _check_closure(finger, cs)
    pts = _points(finger, cs)
    hs = []
    for i in range(finger.n - 1):  # stage i + 1 gives h_{i + 2}
        O0 = pts["O"][i]
        u = _e(pts["Theta"][i])
        A, B = pts["A"][i] - O0, pts["B"][i] - O0
        # Q = A + lam (B - A) on the phalanx axis: cross(u, Q) = 0
        den = _cross(u, B - A)
        if at is not None:
            den = _exact_simplify(den)
            if _is_zero(den, f"stage {i + 1}"):
                raise InputError(
                    f"h_{i + 2}: the coupler b_{i + 1} is parallel to phalanx {i + 1}, so h_{i + 2} is "
                    f"infinite (the stage ratio is 1)"
                )
        # u . Q - l_i, with Q = A + lam (B - A), lam = -cross(u, A)/den
        h = (u.dot(A) * den - _cross(u, A) * u.dot(B - A)) / den - finger.lengths[i]
        hs.append(_exact_simplify(h) if at is not None else sympy.together(h))
    return tuple(hs)


def ratios_from_h(h: tuple, lengths: tuple) -> tuple[sympy.Expr, ...]:
    r"""Eq. 31: :math:`X_j = -\prod_{i=2}^{j} h_i/(h_i + l_{i-1})`, for j = 1..n.

    Parameters
    ----------
    h : tuple
        :math:`h_2, \dots, h_n` (from :func:`h_distances`).
    lengths : tuple
        :math:`l_1, \dots, l_n` (at least :math:`l_1..l_{n-1}`).

    >>> ratios_from_h((sympy.Integer(1),), (1, 1))
    (-1, -1/2)
    """
    X = [sympy.Integer(-1)]
    prod = sympy.Integer(1)
    for i, hi in enumerate(h):
        prod = prod * hi / (hi + lengths[i])
        X.append(sympy.cancel(-prod))
    return tuple(X)
