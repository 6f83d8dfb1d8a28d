r"""The grasped object: which of its motions are studied, and its contact rows.

The object twist is :math:`\dot u = [v_x, v_y, v_z, \omega_x, \omega_y,
\omega_z]`, with :math:`v` the velocity of the object point at the origin of
the palm frame :math:`\Re_p`; a study may keep only some components (planar
:math:`d = 3`: ``u_x, u_y, psi_z``; Fig. 3: ``u_x`` alone, :math:`d = 1`).
The components are named after the pose coordinates (by the paper's abuse of
notation :math:`\dot u`), which are also the symbols of the object pose in a
configuration.

A contact at the point :math:`p_i` with the normal :math:`n_i` directed towards
the object gives the row :math:`\hat n_i = [n_i; p_i \times n_i]` (eq. 6, 17-20),
restricted to the studied components.

>>> import sympy
>>> obj = GraspedObject.planar()
>>> obj.d, obj.motions
(3, ('u_x', 'u_y', 'psi_z'))
>>> contact_row(obj, (1, 0, 0), (0, 1, 0))
Matrix([[0, 1, 1]])
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy

from symclosure.errors import InputError

__all__ = [
    "PLANAR_MOTIONS",
    "SPATIAL_MOTIONS",
    "GraspedObject",
    "contact_row",
    "pose_symbols",
]

#: All twist components, in the order of eq. 6: translation then rotation.
SPATIAL_MOTIONS = ("u_x", "u_y", "u_z", "psi_x", "psi_y", "psi_z")
#: The planar motions (d = 3).
PLANAR_MOTIONS = ("u_x", "u_y", "psi_z")


def pose_symbols() -> dict[str, sympy.Symbol]:
    """The object pose coordinates as real sympy symbols, by name.

    >>> sorted(pose_symbols())
    ['psi_x', 'psi_y', 'psi_z', 'u_x', 'u_y', 'u_z']
    """
    return {name: sympy.Symbol(name, real=True) for name in SPATIAL_MOTIONS}


@dataclass(frozen=True)
class GraspedObject:
    """The object and the components of its twist that are studied.

    Parameters
    ----------
    motions : tuple of str
        A non-empty subset of ``SPATIAL_MOTIONS`` without repetition; the
        columns of :math:`\\dot u` in M, in this order.
    name : str
        A label for reports.
    shape : optional
        Its shape (:mod:`symclosure.model.shapes`), in the object frame (the
        palm frame at zero pose); needed by contacts given by geometry.

    >>> GraspedObject(("u_x",)).d
    1
    >>> GraspedObject(("u_x", "w"))
    Traceback (most recent call last):
      ...
    symclosure.errors.InputError: object.motions: unknown motion 'w'; expected a subset of u_x, u_y, u_z, psi_x, psi_y, psi_z
    """

    motions: tuple[str, ...] = SPATIAL_MOTIONS
    name: str = "object"
    shape: object = None

    def __post_init__(self):
        motions = tuple(self.motions) if not isinstance(self.motions, str) else (self.motions,)
        if not motions:
            raise InputError("object.motions: empty; expected at least one of " + ", ".join(SPATIAL_MOTIONS))
        for m in motions:
            if m not in SPATIAL_MOTIONS:
                raise InputError(
                    f"object.motions: unknown motion {m!r}; expected a subset of " + ", ".join(SPATIAL_MOTIONS)
                )
        if len(set(motions)) != len(motions):
            raise InputError(f"object.motions: {list(motions)} repeats a motion")
        object.__setattr__(self, "motions", motions)

    @classmethod
    def planar(cls, name: str = "object") -> "GraspedObject":
        """Planar motions in the palm's x-y plane (d = 3)."""
        return cls(PLANAR_MOTIONS, name)

    @classmethod
    def spatial(cls, name: str = "object") -> "GraspedObject":
        """All six motions (d = 6)."""
        return cls(SPATIAL_MOTIONS, name)

    @property
    def d(self) -> int:
        """Dimension of the studied object motions."""
        return len(self.motions)


def contact_row(obj: GraspedObject, point, normal) -> sympy.Matrix:
    r"""The row :math:`\hat n^T = [n^T, (p \times n)^T]` restricted to the studied motions (eq. 6).

    Parameters
    ----------
    obj : GraspedObject
    point, normal : sequences of 3 sympy expressions
        :math:`p_i` and :math:`n_i` (towards the object) in the palm frame.

    >>> contact_row(GraspedObject(("u_x",)), (0, 0, 0), (-1, 0, 0))
    Matrix([[-1]])
    """
    p = sympy.Matrix(list(point))
    n = sympy.Matrix(list(normal))
    full = list(n) + list(p.cross(n))
    index = {m: i for i, m in enumerate(SPATIAL_MOTIONS)}
    return sympy.Matrix([[full[index[m]] for m in obj.motions]])
