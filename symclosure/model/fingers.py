r"""Fingers: planar serial chains of revolute and prismatic joints, placed in space.

A finger :math:`k` has joints :math:`1..n`; phalanx :math:`i` is the link after
joint :math:`i`, of length :math:`l_{i,k}` along its own :math:`x` axis. In the
finger's plane (the x-y plane of its base frame) a revolute joint turns about
:math:`z` by the *relative* angle :math:`\theta_{i,k}` (eq. 29), a prismatic
joint slides along the :math:`x` (or :math:`y`) axis of the previous link. The
base pose (position and rotation in the palm frame) places the planar finger in
space, as in spatial hands.

A contact on phalanx :math:`i` lies at :math:`k_{i,k}` along the phalanx (and
``offset`` along its :math:`y` axis); its normal, towards the object, is the
phalanx normal :math:`y_{i,k}` unless another one is given. The row of the
finger Jacobian for that contact is the velocity of the phalanx's material
point along the normal (eq. 10-11), obtained by differentiating the forward
kinematics; :func:`closed_form_jacobian` is the paper's eq. 12-14, and the two
are equal for planar revolute fingers (tests/test_model_fingers.py proves it
symbolically).

>>> f = Finger.planar_revolute("f", (2, 1), names=("a", "b"))
>>> finger_jacobian(f, locations=(1, "1/2"), simplify=True)
Matrix([
[                1,   0],
[2*cos(b) + 1/2, 1/2]])
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy

from symclosure.exact.sign import is_zero
from symclosure.errors import InputError, ShapeError, SignUndecidable
from symclosure.model.quantities import Angle, angle, cos_sin, exact_expr

__all__ = [
    "Finger",
    "Joint",
    "closed_form_jacobian",
    "distinct_items",
    "finger_jacobian",
    "phalanx_frames",
    "phalanx_point",
    "rotation",
]

def distinct_items(items: tuple, kind: type, where: str, what: str) -> None:
    """Refuse items that are not of ``kind`` or whose names repeat (a finger's joints, a hand's fingers).

    >>> distinct_items((Joint("a"), Joint("b"), Joint("a")), Joint, "finger f1", "joints")
    Traceback (most recent call last):
      ...
    symclosure.errors.InputError: finger f1: joints named a appear more than once; expected distinct names
    """
    for i, item in enumerate(items):
        if not isinstance(item, kind):
            raise InputError(f"{where}: {what}[{i}] is {type(item).__name__}; expected a {kind.__name__}")
    names = [item.name for item in items]
    repeated = sorted({n for n in names if names.count(n) > 1})
    if repeated:
        raise InputError(f"{where}: {what} named {', '.join(repeated)} appear more than once; expected distinct names")


_X = sympy.Matrix([1, 0, 0])
_Y = sympy.Matrix([0, 1, 0])


def rotation(z=0, y=0, x=0) -> sympy.ImmutableMatrix:
    r"""The rotation :math:`R_z(z) R_y(y) R_x(x)` from exact angles (``"90 deg"``, ``"pi"``, ...).

    >>> rotation(z="90 deg")
    Matrix([
    [0, -1, 0],
    [1,  0, 0],
    [0,  0, 1]])
    """
    cz, sz = cos_sin(angle(z, "rotation z"))
    cy, sy = cos_sin(angle(y, "rotation y"))
    cx, sx = cos_sin(angle(x, "rotation x"))
    Rz = sympy.Matrix([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    Ry = sympy.Matrix([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    Rx = sympy.Matrix([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    return sympy.ImmutableMatrix(Rz * Ry * Rx)



def _all_zero(entries, where: str) -> bool:
    """Every entry proved 0 by the one oracle; one it cannot decide is refused, never assumed."""
    try:
        return all(is_zero(e, where) for e in entries)
    except SignUndecidable:
        raise InputError(f"{where}: cannot prove that it is a rotation (an entry of R^T R - I or det R - 1 "
                         "is undecidable); give exact rational or algebraic entries") from None

@dataclass(frozen=True)
class Joint:
    """One joint of a finger.

    Parameters
    ----------
    name : str
        The joint coordinate (a column of M), e.g. ``"theta_1_1"`` or ``"x_1"``.
    kind : {"revolute", "prismatic"}
    axis : {"z", "x", "y"}
        ``"z"`` for a revolute joint (the normal of the finger plane); ``"x"``
        or ``"y"`` of the previous link for a prismatic joint.
    """

    name: str
    kind: str = "revolute"
    axis: str = ""

    def __post_init__(self):
        if not isinstance(self.name, str) or not self.name.isidentifier():
            raise InputError(f"joint {self.name!r}: the name must be an identifier such as 'theta_1_1'")
        if self.kind not in ("revolute", "prismatic"):
            raise InputError(f"joint {self.name}: kind {self.kind!r}; expected 'revolute' or 'prismatic'")
        axis = self.axis or ("z" if self.kind == "revolute" else "x")
        allowed = ("z",) if self.kind == "revolute" else ("x", "y")
        if axis not in allowed:
            raise InputError(f"joint {self.name}: axis {axis!r}; a {self.kind} joint of a planar finger "
                             f"has axis {' or '.join(map(repr, allowed))}")
        object.__setattr__(self, "axis", axis)

    @property
    def symbol(self) -> sympy.Symbol:
        """The joint coordinate as a real sympy symbol."""
        return sympy.Symbol(self.name, real=True)


@dataclass(frozen=True)
class Finger:
    """A planar serial finger placed in the palm frame.

    Parameters
    ----------
    name : str
    joints : tuple of Joint
        From the palm outwards.
    lengths : tuple of exact expressions
        :math:`l_{i,k}`, the length of phalanx :math:`i` (from joint i to joint i+1).
    base_position : 3 exact expressions
        Position of joint 1 in the palm frame.
    base_rotation : 3x3 matrix
        Orientation of the finger's base frame in the palm frame (see :func:`rotation`).

    >>> Finger("f", (Joint("a"),), lengths=(-1,))
    Traceback (most recent call last):
      ...
    symclosure.errors.InputError: finger f: lengths[0] = -1; expected a length >= 0
    """

    name: str
    joints: tuple
    lengths: tuple
    base_position: tuple = (0, 0, 0)
    base_rotation: sympy.ImmutableMatrix = field(default_factory=lambda: sympy.ImmutableMatrix(sympy.eye(3)))

    def __post_init__(self):
        where = f"finger {self.name}"
        if not isinstance(self.name, str) or not self.name.isidentifier():
            raise InputError(f"finger {self.name!r}: the name must be an identifier such as 'f1'")
        joints = tuple(self.joints)
        if not joints:
            raise ShapeError(f"{where}: no joints; expected at least one")
        distinct_items(joints, Joint, where, "joints")
        lengths = tuple(exact_expr(v, f"{where}: lengths[{i}]") for i, v in enumerate(self.lengths))
        if len(lengths) != len(joints):
            raise ShapeError(f"{where}: {len(lengths)} lengths for {len(joints)} joints; expected one length per phalanx")
        for i, v in enumerate(lengths):
            if v.is_negative:
                raise InputError(f"{where}: lengths[{i}] = {v}; expected a length >= 0")
        pos = tuple(self.base_position)
        if len(pos) != 3:
            raise ShapeError(f"{where}: base position has {len(pos)} coordinates; expected 3 (x, y, z)")
        pos = tuple(exact_expr(v, f"{where}: base position[{i}]") for i, v in enumerate(pos))
        R = sympy.ImmutableMatrix(self.base_rotation)
        if R.shape != (3, 3):
            raise ShapeError(f"{where}: base rotation has shape {R.shape}; expected 3x3")
        if not R.free_symbols and not _all_zero(R.T * R - sympy.eye(3), f"{where}: base rotation"):
            raise InputError(f"{where}: base rotation {R.tolist()} is not a rotation (R^T R != I)")
        if not R.free_symbols and not _all_zero([R.det() - 1], f"{where}: base rotation"):
            raise InputError(f"{where}: base rotation {R.tolist()} is a reflection (det R = -1); expected a rotation")
        object.__setattr__(self, "joints", joints)
        object.__setattr__(self, "lengths", lengths)
        object.__setattr__(self, "base_position", pos)
        object.__setattr__(self, "base_rotation", R)

    @classmethod
    def planar_revolute(cls, name: str, lengths, names=None, base_position=(0, 0, 0), base_rotation=None) -> "Finger":
        """A finger of revolute joints named ``theta_{i}_{name}`` unless ``names`` are given.

        >>> [j.name for j in Finger.planar_revolute("1", (1, 1)).joints]
        Traceback (most recent call last):
          ...
        symclosure.errors.InputError: finger '1': the name must be an identifier such as 'f1'
        >>> [j.name for j in Finger.planar_revolute("f1", (1, 1)).joints]
        ['theta_1_f1', 'theta_2_f1']
        """
        lengths = tuple(lengths)
        names = tuple(names) if names is not None else tuple(f"theta_{i + 1}_{name}" for i in range(len(lengths)))
        R = sympy.ImmutableMatrix(sympy.eye(3)) if base_rotation is None else base_rotation
        return cls(name, tuple(Joint(n) for n in names), lengths, tuple(base_position), R)

    @property
    def n(self) -> int:
        """Number of phalanges (= joints)."""
        return len(self.joints)

    @property
    def symbols(self) -> tuple[sympy.Symbol, ...]:
        """The joint coordinates :math:`\\theta_k`."""
        return tuple(j.symbol for j in self.joints)


def phalanx_frames(finger: Finger) -> list[tuple[sympy.Matrix, sympy.Matrix]]:
    r"""Forward kinematics: the pose (R_i, o_i) of every phalanx frame in the palm frame.

    Phalanx i's frame has its origin at joint i and its x axis along the phalanx.

    >>> f = Finger.planar_revolute("f", (2, 1), names=("a", "b"))
    >>> R2, o2 = phalanx_frames(f)[1]
    >>> list(o2)
    [2*cos(a), 2*sin(a), 0]
    """
    R = sympy.Matrix(finger.base_rotation)
    o = sympy.Matrix(list(finger.base_position))
    frames = []
    for i, j in enumerate(finger.joints):
        q = j.symbol
        if j.kind == "revolute":
            c, s = sympy.cos(q), sympy.sin(q)
            R = R * sympy.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])
        else:
            o = o + R * (q * (_X if j.axis == "x" else _Y))
        frames.append((R, o))
        o = o + R * (finger.lengths[i] * _X)
    return frames


def phalanx_point(finger: Finger, phalanx: int, location, offset=0, normal=None):
    r"""The contact point :math:`p` and normal :math:`n` on a phalanx, in the palm frame.

    Parameters
    ----------
    phalanx : int
        1-based index i.
    location : exact expression
        :math:`k_{i,k}`, distance along the phalanx from joint i.
    offset : exact expression
        Distance along the phalanx's y axis (its thickness), 0 by default.
    normal : 3 exact expressions, optional
        In the phalanx frame; the phalanx normal :math:`y_{i,k} = (0, 1, 0)` by default.
    """
    if not 1 <= phalanx <= finger.n:
        raise InputError(f"finger {finger.name}: phalanx {phalanx}; expected 1..{finger.n}")
    R, o = phalanx_frames(finger)[phalanx - 1]
    local = sympy.Matrix([location, offset, 0])
    nl = _Y if normal is None else sympy.Matrix(list(normal))
    return o + R * local, R * nl


def finger_jacobian(finger: Finger, locations=None, normals=None, offsets=None, simplify: bool = False) -> sympy.Matrix:
    r"""The finger Jacobian :math:`J_k` (eq. 11): row i is :math:`n_i^T \partial p_i / \partial \theta_k`.

    :math:`p_i` is the material point of phalanx i at the contact, :math:`n_i`
    the contact normal (the phalanx normal :math:`y_{i,k}` unless given), both
    from the forward kinematics. Row i involves the joints 1..i only, so
    :math:`J_k` is lower triangular as in eq. 12.

    Parameters
    ----------
    finger : Finger
    locations : sequence, optional
        :math:`k_{1,k}..k_{n,k}`; symbols ``k_{i}_{finger}`` by default.
    normals, offsets : sequences, optional
        Per phalanx; None entries take the defaults.
    simplify : bool
        Apply ``trigsimp`` for display (slow on large fingers; the exact
        evaluation never needs it).

    >>> jaw = Finger("jaw", (Joint("x_1", "prismatic"),), lengths=(0,))
    >>> finger_jacobian(jaw, locations=(0,), normals=((1, 0, 0),))
    Matrix([[1]])
    """
    n = finger.n
    locations = tuple(locations) if locations is not None else (None,) * n
    normals = tuple(normals) if normals is not None else (None,) * n
    offsets = tuple(offsets) if offsets is not None else (0,) * n
    if not len(locations) == len(normals) == len(offsets) == n:
        raise ShapeError(f"finger {finger.name}: expected {n} locations, normals and offsets (one per phalanx)")
    q = finger.symbols
    rows = []
    for i in range(n):
        k = locations[i] if locations[i] is not None else sympy.Symbol(f"k_{i + 1}_{finger.name}", real=True)
        p, nv = phalanx_point(finger, i + 1, exact_expr(k, f"finger {finger.name}: location {i + 1}"),
                              offsets[i] if offsets[i] is not None else 0, normals[i])
        rows.append([sympy.expand(nv.dot(p.diff(qj))) for qj in q])
    J = sympy.Matrix(rows)
    if simplify:
        J = J.applyfunc(lambda e: sympy.trigsimp(e) if e.has(sympy.sin, sympy.cos) else e)
    return J


def closed_form_jacobian(finger: Finger, locations=None) -> sympy.Matrix:
    r"""Eq. 12-14 for a planar finger of revolute joints with contacts along the phalanx normals.

    :math:`J[i, i] = k_{i,k}` and, for :math:`i < j`,
    :math:`J[j, i] = r_{ij,k}^T x_{j,k} = k_{j,k} + \sum_{p=i}^{j-1} l_{p,k}
    \cos(\sum_{q=p+1}^{j} \theta_{q,k})` (eq. 13).

    >>> f = Finger.planar_revolute("f", (2, 1), names=("a", "b"))
    >>> closed_form_jacobian(f, locations=(1, "1/2"))
    Matrix([
    [                1,   0],
    [2*cos(b) + 1/2, 1/2]])
    """
    if any(j.kind != "revolute" for j in finger.joints):
        raise InputError(f"finger {finger.name}: eq. 12-14 hold for revolute joints only")
    n = finger.n
    th = finger.symbols
    ks = [
        exact_expr(locations[i], f"finger {finger.name}: location {i + 1}") if locations is not None
        else sympy.Symbol(f"k_{i + 1}_{finger.name}", real=True)
        for i in range(n)
    ]
    l = finger.lengths
    J = sympy.zeros(n, n)
    for j in range(n):
        J[j, j] = ks[j]  # eq. 14
        for i in range(j):
            J[j, i] = ks[j] + sum(l[p] * sympy.cos(sum(th[p + 1:j + 1])) for p in range(i, j))  # eq. 13
    return J
