r"""Contact forces of an underactuated finger and the ejection phenomenon ([1], §I).

For a finger in static equilibrium against an object, with frictionless
contacts on every phalanx, the contact forces are

.. math:: f = J^{-T}\, T^{-T}\, t

where :math:`J` is the finger Jacobian (contact normal velocities
:math:`v = J\dot\theta`, eq. 11-14), :math:`T` the transmission matrix
(:math:`\dot\theta = T\,\omega`, with the input velocities
:math:`\omega = (\dot\theta_a, \dot\theta_2, \dots, \dot\theta_n)`) and
:math:`t = (T_a, T_2, \dots, T_n)` the actuator torque and the spring torques.
A phalanx whose force would have to be negative cannot be in equilibrium: the
object is *ejected* (Laliberté, Birglen, Gosselin [1]).

Sign conventions (fixed by the virtual-work test in ``tests/test_forces.py``,
not taken from one printed formula): all velocities and torques are positive
in the closing sense; :math:`T_a` is the torque applied to the actuation bar,
:math:`T_i` the torque applied at joint :math:`i` (a spring that resists
closing has :math:`T_i < 0`); :math:`f_i` is the force phalanx :math:`i`
exerts on the object along the contact normal :math:`y_i` (towards the
object), so :math:`f_i \ge 0` for a real contact. The power balance is
:math:`t^T\omega = f^T v` for every motion, hence :math:`J^T f = T^{-T} t`.

Every value is exact; every sign and zero is decided by the one oracle,
:mod:`symclosure.exact.sign`, never by a float.

Examples
--------
The classic two-phalanx ejection: a parallelogram finger (:math:`\dot\theta_a
= \dot\theta_1 + \dot\theta_2`), no spring, contacts at the middle of the
phalanges, straight finger: the proximal phalanx would have to pull.

>>> from symclosure.model.fourbar import FourBarFinger, FourBarStage
>>> from symclosure.model.forces import finger_forces, forces_report
>>> import sympy
>>> f = FourBarFinger((2, 2), (FourBarStage(1, 2, 1, sympy.pi / 2),))
>>> at = {"theta_1": 0, "theta_2": 0, "psi_1": sympy.pi / 2}
>>> r = finger_forces(f, locations=(1, 1), at=at, torques=(1, 0))
>>> r.forces, r.ejected
((-2, 1), (1,))
>>> print(forces_report(r))
phalanx 1: f_1 = -2  negative: ejection
phalanx 2: f_2 = 1
ejection: phalanx 1
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping

import sympy

from symclosure.errors import InputError, ShapeError
from symclosure.exact.parse import exact_value
from symclosure.exact.sign import is_zero, sign, tidy
from symclosure.model.fourbar import FourBarFinger, _configuration
from symclosure.model.fourbar import actuation_row as fourbar_row
from symclosure.model.tendon import PulleyFinger
from symclosure.model.tendon import actuation_row as tendon_row

__all__ = [
    "ContactForces",
    "contact_forces",
    "exact_sign",
    "finger_forces",
    "forces_report",
    "input_velocity_matrix",
    "transmission_matrix",
]


@dataclass(frozen=True)
class ContactForces:
    """Exact contact forces of a finger and the phalanges that would eject the object.

    Attributes
    ----------
    forces : tuple of sympy exact numbers
        :math:`f_1..f_n` (force of phalanx i on the object along its normal).
    signs : tuple of int
        -1, 0 or 1, decided exactly.
    ejected : tuple of int
        1-based indices of the phalanges with :math:`f_i < 0`.
    torques : tuple
        The input torques :math:`t = (T_a, T_2, \\dots, T_n)`.
    """

    forces: tuple
    signs: tuple
    ejected: tuple
    torques: tuple

    @property
    def stable(self) -> bool:
        """True when no phalanx force is negative."""
        return not self.ejected


def input_velocity_matrix(row) -> sympy.Matrix:
    r"""The matrix :math:`W = T^{-1}` with :math:`\omega = W\dot\theta`.

    Its first row is the actuation row :math:`c` (:math:`\dot\theta_a =
    c\,\dot\theta`); the others pick :math:`\dot\theta_2..\dot\theta_n` (the
    spring joints).

    >>> input_velocity_matrix(sympy.Matrix([[1, 2, 3]]))
    Matrix([
    [1, 2, 3],
    [0, 1, 0],
    [0, 0, 1]])
    """
    row = sympy.Matrix(row)
    if row.rows != 1:
        row = row.T
    if row.rows != 1:
        raise ShapeError(f"actuation row: expected one row, got shape {row.shape}")
    n = row.cols
    return sympy.Matrix.vstack(row, sympy.eye(n)[1:, :])


def transmission_matrix(row) -> sympy.Matrix:
    r"""The transmission matrix :math:`T` (:math:`\dot\theta = T\omega`) from the actuation row.

    :math:`T = W^{-1}`; with :math:`c_1 = 1` its first row is
    :math:`[1, X_2, \dots, X_n]` (:math:`X_j = -c_j`, eq. 31).

    >>> transmission_matrix(sympy.Matrix([[1, sympy.Rational(1, 2)]]))
    Matrix([
    [1, -1/2],
    [0,    1]])
    """
    W = input_velocity_matrix(row)
    if W[0, 0] == 0:
        raise InputError("actuation row: its first entry is 0, so the actuator does not drive joint 1 and T does not exist")
    return W.inv()


def contact_forces(J, T, t) -> ContactForces:
    r"""Exact contact forces :math:`f = J^{-T} T^{-T} t` and the ejected phalanges.

    Parameters
    ----------
    J : sympy Matrix (n x n)
        Finger Jacobian at the configuration, every phalanx in contact.
    T : sympy Matrix (n x n)
        Transmission matrix, :math:`\dot\theta = T\omega`.
    t : sequence of n exact numbers
        :math:`(T_a, T_2, \dots, T_n)`.

    >>> r = contact_forces(sympy.Matrix([[2]]), sympy.Matrix([[1]]), ["3/2"])
    >>> r.forces, r.ejected
    ((3/4,), ())
    """
    J, T = sympy.Matrix(J), sympy.Matrix(T)
    t = tuple(exact_value(v, f"torques[{i}]") for i, v in enumerate(t))
    n = len(t)
    if J.shape != (n, n) or T.shape != (n, n):
        raise ShapeError(f"contact_forces: J is {J.shape}, T is {T.shape}, t has {n} entries; expected {n}x{n} matrices")
    for name, M in (("J", J), ("T", T)):
        if M.free_symbols:
            raise InputError(f"contact_forces: {name} has free symbols {sorted(map(str, M.free_symbols))}; evaluate it at a configuration first")
    if is_zero(J.det(), "det J"):
        raise InputError("contact_forces: J is singular (a contact at a joint, or a phalanx of zero lever arm); the forces are not determined")
    if is_zero(T.det(), "det T"):
        raise InputError("contact_forces: T is singular")
    tau = T.inv().T * sympy.Matrix(t)  # joint torques, eq. J^T f = T^{-T} t
    f = J.T.LUsolve(tau).applyfunc(tidy)
    forces = tuple(f)
    signs = tuple(exact_sign(v, f"f_{i + 1}") for i, v in enumerate(forces))
    ejected = tuple(i + 1 for i, s in enumerate(signs) if s < 0)
    return ContactForces(forces=forces, signs=signs, ejected=ejected, torques=t)


def finger_forces(finger, locations, at: Mapping, torques, lengths=None) -> ContactForces:
    """Contact forces of a four-bar or pulley finger at an exact configuration.

    Parameters
    ----------
    finger : FourBarFinger or PulleyFinger
    locations : sequence
        :math:`k_1..k_n`, contact distances along each phalanx from its joint.
    at : mapping
        Exact configuration (``theta_j``, and ``psi_j`` for a four-bar finger).
    torques : sequence
        :math:`(T_a, T_2, \\dots, T_n)`.
    lengths : sequence, optional
        Phalanx lengths; required for a PulleyFinger (a FourBarFinger has its own).
    """
    from symclosure.model.fingers import Finger, finger_jacobian  # B1's general planar Jacobian (eq. 11-14)

    if isinstance(finger, FourBarFinger):
        row = fourbar_row(finger, at)
        lengths = finger.lengths if lengths is None else lengths
        cs = _configuration(finger, at)
    elif isinstance(finger, PulleyFinger):
        row = tendon_row(finger)
        if lengths is None:
            raise InputError("finger_forces: a PulleyFinger needs the phalanx lengths (lengths=...)")
        cs = _configuration(finger, at, symbols=finger.theta)
    else:
        raise InputError(f"finger_forces: expected a FourBarFinger or a PulleyFinger, got {type(finger).__name__}")
    lengths = tuple(lengths)
    if len(lengths) != finger.n or len(tuple(locations)) != finger.n:
        raise ShapeError(f"finger_forces: expected {finger.n} lengths and {finger.n} contact locations")
    planar = Finger.planar_revolute("finger", lengths, names=tuple(str(s) for s in finger.theta))
    J = finger_jacobian(planar, locations=tuple(locations))
    rep = {}
    for s in finger.theta:
        c, si = cs[s]
        rep[sympy.cos(s)] = c
        rep[sympy.sin(s)] = si
    J = J.xreplace(rep).applyfunc(tidy)
    return contact_forces(J, transmission_matrix(row), torques)


# --------------------------------------------------------------------------- exact signs


def exact_sign(value, where: str = "value") -> int:
    """The sign of a real exact constant, decided without floats: THE oracle, :func:`symclosure.exact.sign.sign`.

    >>> exact_sign(sympy.Rational(-1, 3)), exact_sign(sympy.sqrt(2) - sympy.Rational(7, 5))
    (-1, 1)
    >>> exact_sign(sympy.sqrt(8) - 2 * sympy.sqrt(2)), exact_sign("cos(1/7) - 99/100")
    (0, -1)
    """
    return sign(value, where)


def forces_report(result: ContactForces) -> str:
    """A short text report, one line per phalanx (for ``symclosure forces``)."""
    lines = []
    for i, (f, s) in enumerate(zip(result.forces, result.signs), start=1):
        note = "  negative: ejection" if s < 0 else ("  zero: on the verge of ejection" if s == 0 else "")
        lines.append(f"phalanx {i}: f_{i} = {sympy.sstr(f)}{note}")
    if result.ejected:
        lines.append("ejection: phalanx " + ", ".join(map(str, result.ejected)))
    else:
        lines.append("no ejection: every contact force is >= 0")
    return "\n".join(lines)
