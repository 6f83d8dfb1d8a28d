r"""Loop closure of four-bar fingers: the crank angles from the joint angles, exactly (issue 12, item 3).

Stage i of a :class:`~symclosure.model.fourbar.FourBarFinger` closes when the
crank end :math:`A_i` (on the circle of radius :math:`a_i` about :math:`O_i`)
is at the coupler length :math:`b_i` from :math:`B_i`. :math:`B_{n-1}` is fixed
by the joint angles, and :math:`B_i` by :math:`\psi_{i+1}`, so the stages are
solved from the distal one inwards. With :math:`D = B_i - O_i`,
:math:`\ell = (a^2 - b^2 + |D|^2)/2` and :math:`\Delta = a^2|D|^2 - \ell^2`,

.. math:: A_i - O_i = \bigl(\ell D + s\sqrt{\Delta}\, D^\perp\bigr) / |D|^2,
   \qquad \cos\psi_i = (A_i - O_i)_x / a_i,\ \sin\psi_i = (A_i - O_i)_y / a_i,

exact in :math:`\mathbb Q(\sqrt\Delta)` when the joint angles have rational
cosines and sines. :math:`\Delta < 0`: the loop cannot close;
:math:`\Delta = 0`: dead centre (the rates of eq. 31 are undefined). The
branch :math:`s = \pm 1` is the file's assembly: the side of :math:`O_iB_i`
on which :math:`A_i` lies at the file's ``[configuration]``.

>>> from symclosure.model.fourbar import FourBarFinger, FourBarStage
>>> f = FourBarFinger((2, 1), (FourBarStage(1, 2, 1, 0),))     # a parallelogram
>>> [a.cs for a in solve_cranks(f, [(1, 0), (0, 1)], (1,))]     # theta_1 = 0, theta_2 = 90 deg
[(0, 1)]
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy

from symclosure.errors import InputError
from symclosure.exact.sign import sign

__all__ = ["SolvedAngle", "assembly_of", "solve_cranks"]


@dataclass(frozen=True)
class SolvedAngle:
    """An angle known by its exact cosine and sine (a solved crank angle)."""

    cos: sympy.Expr
    sin: sympy.Expr

    @property
    def cs(self) -> tuple:
        return (self.cos, self.sin)

    @property
    def expr(self) -> sympy.Expr:
        """The angle in (-pi, pi], for display."""
        return sympy.atan2(self.sin, self.cos)

    def __str__(self) -> str:
        deg = float(sympy.N(self.expr * 180 / sympy.pi, 8))
        return f"cos = {sympy.sstr(self.cos)}, sin = {sympy.sstr(self.sin)} (~{deg:.4f} deg)"


def _t(x) -> sympy.Expr:
    x = sympy.expand(sympy.sympify(x))
    return x if x.is_Rational else sympy.radsimp(x)


def _rot(p, q):
    return _t(p[0] * q[0] - p[1] * q[1]), _t(p[1] * q[0] + p[0] * q[1])


def _frames(finger, theta_cs):
    Theta, acc = [], (sympy.Integer(1), sympy.Integer(0))
    for cs in theta_cs:
        acc = _rot(acc, tuple(map(sympy.sympify, cs)))
        Theta.append(acc)
    O = [(sympy.Integer(0), sympy.Integer(0))]
    for i in range(finger.n - 1):
        l = finger.lengths[i]
        O.append((_t(O[-1][0] + l * Theta[i][0]), _t(O[-1][1] + l * Theta[i][1])))
    return Theta, O


def _offset_cs(stage):
    from symclosure.model.fourbar import _cos_sin

    return tuple(map(sympy.sympify, _cos_sin(stage.offset)))


def _B(finger, i, Theta, O, psi_next):
    st = finger.stages[i]
    base = psi_next if i + 1 < finger.n - 1 else Theta[finger.n - 1]
    e = _rot(base, _offset_cs(st))
    return (_t(O[i + 1][0] + st.rocker * e[0]), _t(O[i + 1][1] + st.rocker * e[1]))


def assembly_of(finger, theta_cs, psi_cs) -> tuple:
    """The branch s_i of every stage at a closed configuration (the file's assembly)."""
    Theta, O = _frames(finger, theta_cs)
    out = []
    for i in range(finger.n - 1):
        B = _B(finger, i, Theta, O, psi_cs[i + 1] if i + 1 < finger.n - 1 else None)
        D = (B[0] - O[i][0], B[1] - O[i][1])
        a = finger.stages[i].crank
        A = (a * psi_cs[i][0], a * psi_cs[i][1])
        s = sign(_t(D[0] * A[1] - D[1] * A[0]), f"stage {i + 1}: assembly")
        if s == 0:
            raise InputError(f"stage {i + 1}: at [configuration] the crank a_{i + 1} is aligned with O_{i + 1}B_{i + 1}, "
                             f"which does not choose a branch; give a configuration off dead centre")
        out.append(s)
    return tuple(out)


def solve_cranks(finger, theta_cs, assembly, where: str = "", given=None) -> list[SolvedAngle]:
    """The crank angles psi_1..psi_{n-1} that close every stage at the joint angles (module docstring).

    ``given`` maps a stage index (0-based) to the (cos, sin) of a crank angle
    given explicitly (another assembly, say); it is kept, and checked by the
    loop-closure equations of :func:`symclosure.model.fourbar.loop_closure`.
    """
    pre = f"{where}: " if where else ""
    Theta, O = _frames(finger, theta_cs)
    psi = [None] * (finger.n - 1)
    given = given or {}
    for i in reversed(range(finger.n - 1)):
        if i in given:
            psi[i] = SolvedAngle(*map(sympy.sympify, given[i]))
            continue
        st = finger.stages[i]
        B = _B(finger, i, Theta, O, psi[i + 1].cs if i + 1 < finger.n - 1 else None)
        D = (_t(B[0] - O[i][0]), _t(B[1] - O[i][1]))
        d2 = _t(D[0] ** 2 + D[1] ** 2)
        a, b = st.crank, st.coupler
        ell = _t((a**2 - b**2 + d2) / 2)
        disc = _t(a**2 * d2 - ell**2)
        sd = sign(disc, f"{pre}loop {i + 1}")
        if sd < 0:
            raise InputError(f"{pre}loop {i + 1} cannot close at these joint angles: |O_{i + 1}B_{i + 1}| = "
                             f"{sympy.sstr(sympy.sqrt(d2))} is out of reach of the crank a_{i + 1} = {a} and the "
                             f"coupler b_{i + 1} = {sympy.sstr(b)}")
        if sd == 0:
            raise InputError(f"{pre}loop {i + 1} is at dead centre at these joint angles (crank and coupler aligned): "
                             f"the transmission ratio is undefined")
        r = sympy.sqrt(disc)
        s = assembly[i]
        Ax = _t((ell * D[0] - s * r * D[1]) / d2)
        Ay = _t((ell * D[1] + s * r * D[0]) / d2)
        psi[i] = SolvedAngle(_t(Ax / a), _t(Ay / a))
    return psi


def as_configuration_angle(a: SolvedAngle):
    """A quantities.Angle (rational half-tangent) when the solution is rational, else the SolvedAngle."""
    from symclosure.model.quantities import Angle

    c, s = a.cos, a.sin
    if c.is_Rational and s.is_Rational and c != -1:
        t = s / (1 + c)
        return Angle(2 * sympy.atan(t), t)
    return a
