r"""Underactuated fingers driven through pulleys and cables (Fig. 7b, eq. 32).

The model follows the paper's numbering of the pulley radii
:math:`r_1, \dots, r_{2n}` for a finger of :math:`n` phalanges: :math:`n`
open cable loops in series, loop :math:`i` running from a pulley of radius
:math:`r_{2i-1}` to a pulley of radius :math:`r_{2i}`::

    palm                 phalanx 1                  phalanx 2
     (r_1)======loop 1=====(r_2)(r_3)======loop 2=====(r_4)(r_5) ...
   actuator               O_1: link psi_1            O_2: link psi_2

* loop 1 is grounded on the palm: the actuator pulley :math:`r_1`
  (angle :math:`\theta_a`) drives the pulley :math:`r_2` pivoting at :math:`O_1`;
* loop :math:`i \ge 2` is grounded on phalanx :math:`i-1`: the pulley
  :math:`r_{2i-1}` at :math:`O_{i-1}` drives the pulley :math:`r_{2i}` at
  :math:`O_i`; pulleys :math:`r_{2i}` and :math:`r_{2i+1}` form one idler
  body pivoting at :math:`O_i` (absolute angle :math:`\psi_i`), and the last
  pulley :math:`r_{2n}` is fixed to phalanx :math:`n` (:math:`\psi_n = \Theta_n`).

Angles are absolute, counterclockwise = closing, and
:math:`\Theta_j = \theta_1 + \dots + \theta_j` as in :mod:`symclosure.model.fourbar`.
An inextensible cable makes the wrapped length of loop :math:`i`, measured on
its carrier (:math:`\Theta_0 = 0` for the palm, :math:`\psi_0 = \theta_a`),

.. math:: L_i = r_{2i-1}(\psi_{i-1} - \Theta_{i-1}) - r_{2i}(\psi_i - \Theta_{i-1})

constant; differentiating the :math:`L_i` gives the actuator row
(:func:`actuation_row`). With this numbering the derived ratios equal eq. 32
exactly, :math:`X_1 = -r_2/r_1` included: the actuator pulley is the first
stage. See ``docs/transmissions.rst`` for the comparison.

Examples
--------
>>> from symclosure.model.tendon import PulleyFinger, actuation_row, eq32_ratios
>>> f = PulleyFinger(radii=(1, 2, 3, 1))
>>> actuation_row(f)
Matrix([[2, 2/3]])
>>> eq32_ratios(f.radii)
(-2, -2/3)
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy

from symclosure.errors import InputError, ShapeError
from symclosure.model.fourbar import JointAngles, exact_value

__all__ = [
    "PulleyFinger",
    "actuation_row",
    "cable_lengths",
    "eq32_ratios",
    "transmission_ratios",
]


@dataclass(frozen=True)
class PulleyFinger(JointAngles):
    """A finger of n phalanges driven by n cable loops (paper's radii r_1..r_{2n}).

    Parameters
    ----------
    radii : sequence of exact
        :math:`r_1, \\dots, r_{2n}`, all nonzero (symbols allowed).
    """

    radii: tuple

    def __post_init__(self):
        radii = tuple(exact_value(r, f"PulleyFinger.radii[{i}] (r_{i + 1})") for i, r in enumerate(self.radii))
        if not radii or len(radii) % 2:
            raise ShapeError(
                f"PulleyFinger.radii: a finger of n phalanges has 2n pulley radii r_1..r_2n, got {len(radii)}"
            )
        for i, r in enumerate(radii):
            if r == 0 or r.is_nonpositive:
                raise InputError(f"PulleyFinger.radii[{i}] (r_{i + 1}): expected a positive radius, got {r}")
        object.__setattr__(self, "radii", radii)

    @property
    def n(self) -> int:
        """Number of phalanges."""
        return len(self.radii) // 2


THETA_A = sympy.Symbol("theta_a", real=True)


def cable_lengths(finger: PulleyFinger) -> tuple[sympy.Expr, ...]:
    """The wrapped lengths :math:`L_1..L_n` of the cable loops (constant in every motion).

    >>> cable_lengths(PulleyFinger((1, 2)))
    (-2*theta_1 + theta_a,)
    """
    r = finger.radii
    theta, psi = finger.theta, finger.psi
    n = finger.n
    Theta = [sympy.Integer(0)] + [sum(theta[: j + 1]) for j in range(n)]  # Theta_0 = 0 (palm)
    link = [THETA_A] + list(psi) + [Theta[n]]  # psi_0 = theta_a, psi_n = Theta_n
    return tuple(
        sympy.expand(r[2 * i] * (link[i] - Theta[i]) - r[2 * i + 1] * (link[i + 1] - Theta[i])) for i in range(n)
    )


def actuation_row(finger: PulleyFinger) -> sympy.Matrix:
    r"""The row :math:`c` with :math:`\dot\theta_a = c\,\dot\theta` (relative joint velocities).

    By implicit differentiation of the constant cable lengths: the unknown
    rates :math:`(\dot\theta_a, \dot\psi_1, \dots)` solve the (lower bidiagonal)
    system :math:`L_q \dot q + L_\theta \dot\theta = 0`.

    >>> actuation_row(PulleyFinger((2, 2, 1, 3, 1, 1)))
    Matrix([[1, 3, 3]])
    """
    L = sympy.Matrix(cable_lengths(finger))
    q = [THETA_A] + list(finger.psi)
    Lq, Lt = L.jacobian(q), L.jacobian(list(finger.theta))
    rates = Lq.LUsolve(-Lt)
    return rates[0, :].applyfunc(sympy.cancel)


def transmission_ratios(finger: PulleyFinger) -> tuple[sympy.Expr, ...]:
    """:math:`X_j = -c_j` from the derived row (the form of eq. 30-32)."""
    return tuple(-c for c in actuation_row(finger))


def eq32_ratios(radii) -> tuple[sympy.Expr, ...]:
    r"""Eq. 32 as printed: :math:`X_j = -\prod_{i=1}^{j} r_{2i}/r_{2i-1}`, j = 1..n.

    >>> eq32_ratios((1, 2, 3, 1))
    (-2, -2/3)
    """
    radii = tuple(exact_value(r, f"radii[{i}]") for i, r in enumerate(radii))
    if not radii or len(radii) % 2:
        raise ShapeError(f"radii: expected 2n radii r_1..r_2n, got {len(radii)}")
    X, prod = [], sympy.Integer(1)
    for i in range(len(radii) // 2):
        prod = prod * radii[2 * i + 1] / radii[2 * i]
        X.append(sympy.cancel(-prod))
    return tuple(X)
