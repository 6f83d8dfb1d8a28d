r"""Contacts between the hand and the object (eq. 6, 10, 23, 35).

A contact is made by a phalanx of a finger (its point at :math:`k_{i,k}` along
the phalanx, its normal the phalanx normal :math:`y_{i,k}` unless given) or by
the palm (point :math:`p_p` and normal :math:`n_p` in the palm frame, eq. 35).
Normals are directed towards the object; they need not be unit vectors (a
positive scale of a row changes no verdict), but they must not vanish.
Each phalanx makes at most one contact (§III.B.1).

>>> Contact("c1", finger="f1", phalanx=2, location="1/2")
Contact(name='c1', finger='f1', phalanx=2, location=1/2, offset=0, normal=None, point=None)
>>> Contact("p", point=(0, 0, 0))
Traceback (most recent call last):
  ...
symclosure.errors.InputError: contact p: a palm contact needs a normal (towards the object) in the palm frame
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy

from symclosure.errors import InputError, ShapeError
from symclosure.model.quantities import exact_expr

__all__ = ["Contact"]


def _vector(value, where: str) -> tuple:
    v = tuple(value)
    if len(v) != 3:
        raise ShapeError(f"{where}: {len(v)} components; expected 3 (x, y, z)")
    return tuple(exact_expr(x, f"{where}[{i}]") for i, x in enumerate(v))


@dataclass(frozen=True)
class Contact:
    """One frictionless point contact.

    Parameters
    ----------
    name : str
    finger : str, optional
        The finger whose phalanx makes the contact; None for the palm.
    phalanx : int, optional
        1-based phalanx index (finger contacts).
    location : exact expression
        :math:`k_{i,k}` along the phalanx (finger contacts).
    offset : exact expression
        Along the phalanx's y axis (finger contacts), 0 by default.
    normal : 3 exact expressions, optional
        Finger contacts: in the phalanx frame, default :math:`y_{i,k} = (0, 1, 0)`.
        Palm contacts: in the palm frame, required.
    point : 3 exact expressions
        Palm contacts only: :math:`p_p` in the palm frame.
    """

    name: str
    finger: str | None = None
    phalanx: int | None = None
    location: object = None
    offset: object = 0
    normal: tuple | None = None
    point: tuple | None = None

    def __post_init__(self):
        where = f"contact {self.name}"
        if not isinstance(self.name, str) or not self.name:
            raise InputError(f"contact {self.name!r}: expected a non-empty name")
        if self.normal is not None:
            n = _vector(self.normal, f"{where}: normal")
            if all(x == 0 for x in n):
                raise InputError(f"{where}: normal {list(n)} is zero; expected a vector towards the object")
            object.__setattr__(self, "normal", n)
        if self.finger is None:
            if self.phalanx is not None or self.location is not None:
                raise InputError(f"{where}: a palm contact has no phalanx or location; give a finger for those")
            if self.point is None:
                raise InputError(f"{where}: a palm contact needs a point in the palm frame")
            if self.normal is None:
                raise InputError(f"{where}: a palm contact needs a normal (towards the object) in the palm frame")
            object.__setattr__(self, "point", _vector(self.point, f"{where}: point"))
        else:
            if self.point is not None:
                raise InputError(f"{where}: a finger contact is placed by its phalanx and location, not by a point")
            if isinstance(self.phalanx, bool) or not isinstance(self.phalanx, int) or self.phalanx < 1:
                raise InputError(f"{where}: phalanx {self.phalanx!r}; expected a phalanx number 1, 2, ...")
            if self.location is None:
                raise InputError(f"{where}: no location k along phalanx {self.phalanx}")
            object.__setattr__(self, "location", exact_expr(self.location, f"{where}: location"))
        object.__setattr__(self, "offset", exact_expr(self.offset, f"{where}: offset"))

    @property
    def on_palm(self) -> bool:
        return self.finger is None
