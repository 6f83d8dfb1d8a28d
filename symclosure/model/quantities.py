r"""Exact quantities of a model: numbers, expressions and angles, never floats.

Text is read exactly: ``"0.1"`` is 1/10, ``"3/2"`` is 3/2, ``"sqrt(3)/2"`` is
algebraic, through the whitelist of :func:`symclosure.exact.parse.parse_expression`
(plus the model's own symbols); nothing else is ever evaluated. Angles carry an
explicit unit or are sympy expressions in radians:

* ``"30 deg"`` (also ``"30deg"``, ``"-90 deg"``, ``"1/3 deg"``) is :math:`\pi/6`;
* ``"pi/6"``, ``"pi/6 rad"`` and ``"0"`` are radians;
* ``"tan_half:1/3"`` is the angle :math:`x` with :math:`\tan(x/2) = 1/3`, whose
  cosine :math:`(1-t^2)/(1+t^2)` and sine :math:`2t/(1+t^2)` are rational, so
  that the matrices at that configuration stay rational.

>>> angle("30 deg"), angle("pi/2"), angle("tan_half:1/2")
(pi/6, pi/2, Angle(2*atan(1/2), tan_half=1/2))
>>> cos_sin(angle("tan_half:1/2"))
(3/5, 4/5)
>>> exact_expr(0.5, "finger f1: lengths[0]")
Traceback (most recent call last):
  ...
symclosure.errors.FloatInputError: finger f1: lengths[0]: got the float 0.5; floats are not exact. Pass the string '0.5' or Fraction(1, 2) instead
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from fractions import Fraction
from typing import Mapping

import sympy

from symclosure.errors import InputError
from symclosure.exact.parse import exact_value

__all__ = [
    "Angle",
    "angle",
    "cos_sin",
    "exact_expr",
]

_DEG = re.compile(r"^(.*?)\s*(deg|degree|degrees|°)$")
_RAD = re.compile(r"^(.*?)\s*(rad|radian|radians)$")
_TAN_HALF = re.compile(r"^tan_half\s*:\s*(.+)$")


def exact_expr(value, where: str, symbols: Mapping[str, sympy.Symbol] | None = None) -> sympy.Expr:
    """An exact sympy expression from an int, Fraction, Decimal, exact string or sympy expression.

    Floats (Python, NumPy or sympy) are refused with the exact alternative. This is THE
    reader, :func:`symclosure.exact.parse.exact_value`, plus the model's :class:`Angle`.

    >>> exact_expr("0.1", "x"), exact_expr(Fraction(2, 3), "x"), exact_expr("sqrt(2)", "x")
    (1/10, 2/3, sqrt(2))
    >>> exact_expr("l + 1", "x", {"l": sympy.Symbol("l")})
    l + 1
    """
    if isinstance(value, Angle):
        return value.expr
    return exact_value(value, where, symbols=symbols, symbolic=True)


@dataclass(frozen=True)
class Angle:
    r"""An angle known by the rational tangent of its half, :math:`t = \tan(x/2)`.

    >>> a = Angle.from_tan_half("1/3"); a.cos, a.sin
    (4/5, 3/5)
    """

    expr: sympy.Expr
    tan_half: sympy.Rational

    @classmethod
    def from_tan_half(cls, t, where: str = "tan_half") -> "Angle":
        t = exact_expr(t, where)
        if not t.is_Rational:
            raise InputError(f"{where}: tan_half needs a rational tangent such as '1/3', got {t}")
        return cls(2 * sympy.atan(t), t)

    @property
    def cos(self) -> sympy.Rational:
        t = self.tan_half
        return (1 - t**2) / (1 + t**2)

    @property
    def sin(self) -> sympy.Rational:
        t = self.tan_half
        return 2 * t / (1 + t**2)

    def __repr__(self) -> str:
        return f"Angle({self.expr}, tan_half={self.tan_half})"


def angle(value, where: str = "angle", symbols: Mapping[str, sympy.Symbol] | None = None):
    """Read an angle: ``"30 deg"``, ``"pi/6"``, ``"tan_half:1/3"``, a number (radians) or an :class:`Angle`.

    Returns a sympy expression (radians) or an :class:`Angle` for ``tan_half``.

    >>> angle("1/3 deg")
    pi/540
    >>> angle("30 degs", "--at theta_1")
    Traceback (most recent call last):
      ...
    symclosure.errors.InputError: --at theta_1: unknown name 'degs' in '30 degs'; ... (angles are written '30 deg', 'pi/6' or 'tan_half:1/3')
    """
    if isinstance(value, Angle):
        return value
    if isinstance(value, str):
        text = value.strip()
        m = _TAN_HALF.match(text)
        if m:
            return Angle.from_tan_half(m.group(1).strip(), where)
        m = _DEG.match(text)
        if m:
            return exact_expr(m.group(1), where, symbols) * sympy.pi / 180
        m = _RAD.match(text)
        if m:
            return exact_expr(m.group(1), where, symbols)
        try:
            return exact_expr(text, where, symbols)
        except InputError as exc:
            raise InputError(f"{exc} (angles are written '30 deg', 'pi/6' or 'tan_half:1/3')") from None
    return exact_expr(value, where, symbols)


def cos_sin(value) -> tuple[sympy.Expr, sympy.Expr]:
    """Exact cosine and sine of an angle (an :class:`Angle` or an expression).

    >>> cos_sin(sympy.pi / 2), cos_sin(sympy.pi / 6)
    ((0, 1), (sqrt(3)/2, 1/2))
    """
    if isinstance(value, Angle):
        return value.cos, value.sin
    return sympy.cos(value), sympy.sin(value)
