r"""Exact grids: ``--vary NAME=A..B:N`` read into axes whose points are rationals.

The :math:`k`-th value of an axis is :math:`A + k(B - A)/(N - 1)`, :math:`k = 0..N-1`,
an exact :class:`~fractions.Fraction` (never a float). A bound is an integer, a
fraction or a decimal (``1e-3`` is 1/1000); an angle carries its unit on the
axis: ``theta_1=0..90deg:19`` (degrees) or ``theta_1=tan_half:0..1:11`` (the
rational tangent of the half angle, whose cosine and sine are rational).

>>> ax = parse_vary("x_1=-1..1/2:4")
>>> ax.name, [str(v) for v in ax.values()]
('x_1', ['-1', '-1/2', '0', '1/2'])
>>> parse_vary("theta=0..90deg:3").text(1), parse_vary("theta=tan_half:0..1:3").text(2)
('45 deg', 'tan_half:1')
>>> parse_vary("x=1..0:3")
Traceback (most recent call last):
  ...
symclosure.errors.InputError: --vary x=1..0:3: reversed range (1 > 0); write the smaller bound first
"""

from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass
from fractions import Fraction

from symclosure.errors import InputError, LimitError
from symclosure.limits import MAX_SWEEP_POINTS

__all__ = [
    "ROW_BYTES",
    "Axis",
    "Grid",
    "check_memory",
    "parse_vary",
]

#: Memory a sweep holds per point for its table (exact texts, floats, digest, reason), in bytes;
#: measured on the Fig. 3d sweep (benchmarks/bench_sweep.py), rounded up.
ROW_BYTES = 1_000

_VARY = re.compile(r"^\s*([A-Za-z_][A-Za-z0-9_]*)\s*=\s*(tan_half\s*:)?(.+?)\.\.(.+?)(?::\s*([^:]*))?\s*$")
_DEG = re.compile(r"^(.*?)\s*deg\s*$")


def _bound(text: str, where: str) -> Fraction:
    from symclosure.exact.parse import clip as parse_clip, parse_real

    text = text.strip()
    if not text:
        raise InputError(f"{where}: a bound is missing; expected NAME=A..B:N, e.g. x_1=-1/2..1/2:11")
    x = parse_real(text, where)
    if not isinstance(x, Fraction):
        raise InputError(f"{where}: bound {text!r} is not rational; grid points are exact rationals "
                         f"(e.g. 1/3, 0.25, 1e-3)")
    try:  # the table also carries each coordinate as a float (NAME_float), for pictures
        float(x)
    except OverflowError:
        raise InputError(f"{where}: bound {parse_clip(text)} is beyond the range of a float (about 1.8e308), "
                         f"which the table's NAME_float columns need") from None
    return x


@dataclass(frozen=True)
class Axis:
    """One varied name: ``n`` exact values from ``lo`` to ``hi`` (``unit``: "", "deg" or "tan_half")."""

    name: str
    lo: Fraction
    hi: Fraction
    n: int
    unit: str = ""

    def value(self, k: int) -> Fraction:
        """The k-th grid value, :math:`A + k(B-A)/(N-1)`."""
        return self.lo + (self.hi - self.lo) * k / (self.n - 1)

    def values(self) -> list[Fraction]:
        return [self.value(k) for k in range(self.n)]

    def text(self, k: int) -> str:
        """The k-th value as the configuration reader takes it (``"1/2"``, ``"45 deg"``, ``"tan_half:1/3"``)."""
        v = str(self.value(k))
        return {"deg": f"{v} deg", "tan_half": f"tan_half:{v}"}.get(self.unit, v)

    @property
    def spec(self) -> str:
        lo, hi = str(self.lo), str(self.hi)
        if self.unit == "tan_half":
            return f"{self.name}=tan_half:{lo}..{hi}:{self.n}"
        return f"{self.name}={lo}..{hi}{'deg' if self.unit == 'deg' else ''}:{self.n}"


def parse_vary(item: str) -> Axis:
    """Read one ``NAME=A..B:N`` (module docstring); every error is one line naming the option."""
    where = f"--vary {item}"
    m = _VARY.match(str(item))
    if not m:
        raise InputError(f"{where}: expected NAME=A..B:N, e.g. x_1=-1/2..1/2:11 or theta_1=0..90deg:10")
    name, tan_half, a, b, n = m.groups()
    unit = "tan_half" if tan_half else ""
    a, b = a.strip(), b.strip()
    da, db = _DEG.match(a), _DEG.match(b)
    if db:
        if tan_half:
            raise InputError(f"{where}: tan_half bounds are tangents, not degrees")
        unit, b = "deg", db.group(1)
        if da:
            a = da.group(1)
    elif da:
        raise InputError(f"{where}: give the unit once, after the upper bound (e.g. theta=0..90deg:10)")
    if n is None or not n.strip():
        raise InputError(f"{where}: the number of points N is missing; expected NAME=A..B:N")
    n = n.strip()
    if not re.fullmatch(r"\d+", n):
        raise InputError(f"{where}: N = {n!r}; expected a whole number of points such as 11")
    if len(n) > 12:
        raise LimitError(f"{where}: N = {n} points on one axis; the limit is "
                         f"symclosure.limits.MAX_SWEEP_POINTS = {MAX_SWEEP_POINTS:,} points in a sweep")
    count = int(n)
    lo, hi = _bound(a, where), _bound(b, where)
    if count == 0:
        raise InputError(f"{where}: N = 0; a sweep needs at least 2 points per axis")
    if lo > hi:
        raise InputError(f"{where}: reversed range ({lo} > {hi}); write the smaller bound first")
    if lo == hi:
        raise InputError(f"{where}: empty range ({lo}..{hi}); for one value use --at or --param instead")
    if count == 1:
        raise InputError(f"{where}: N = 1 gives no step; use N >= 2, or --at/--param for one value")
    return Axis(name, lo, hi, count, unit)


@dataclass(frozen=True)
class Grid:
    """The axes of a sweep; points are numbered in C order over ``order`` (the evaluation order).

    ``order`` lists the axes with the model's parameters first (slowest), so that
    consecutive points share a derived model; the table shows the axes as given.

    >>> g = Grid((Axis("a", Fraction(0), Fraction(1), 2), Axis("b", Fraction(0), Fraction(1), 3)))
    >>> len(g), g.point(4)
    (6, {'a': Fraction(1, 1), 'b': Fraction(1, 2)})
    """

    axes: tuple
    parameters: frozenset = frozenset()

    def __post_init__(self):
        names = [a.name for a in self.axes]
        dup = next((x for x in names if names.count(x) > 1), None)
        if dup is not None:
            raise InputError(f"--vary {dup}: given twice")
        if not self.axes:
            raise InputError("sweep: nothing varies; give at least one --vary NAME=A..B:N")

    @property
    def order(self) -> tuple:
        return tuple(sorted(self.axes, key=lambda a: a.name not in self.parameters))

    def __len__(self) -> int:
        return math.prod(a.n for a in self.axes)

    def indices(self, i: int) -> dict:
        """The per-axis index k of point ``i``, by axis name."""
        if not 0 <= i < len(self):
            raise IndexError(i)
        out = {}
        for a in reversed(self.order):
            i, out[a.name] = divmod(i, a.n)
        return out

    def point(self, i: int) -> dict:
        """The exact values of point ``i``, by axis name."""
        ks = self.indices(i)
        return {a.name: a.value(ks[a.name]) for a in self.axes}

    def texts(self, i: int) -> dict:
        """Point ``i`` as the configuration reader takes it, by axis name."""
        ks = self.indices(i)
        return {a.name: a.text(ks[a.name]) for a in self.axes}

    def to_json(self) -> dict:
        return {"axes": [a.spec for a in self.axes], "parameters": sorted(self.parameters)}


def check_memory(points: int, where: str = "sweep") -> None:
    """Refuse, before any work, a sweep whose table would not fit in memory (saying what it would need)."""
    if points > MAX_SWEEP_POINTS:
        raise LimitError(f"{where}: {points:,} points; the limit is symclosure.limits.MAX_SWEEP_POINTS = "
                         f"{MAX_SWEEP_POINTS:,} (the table alone would need "
                         f"about {_size(points * ROW_BYTES)})")
    need = points * ROW_BYTES
    try:
        avail = os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError, AttributeError):  # pragma: no cover - not POSIX
        return
    if need > avail // 2:
        raise LimitError(f"{where}: {points:,} points would need about {_size(need)} of memory for the table "
                         f"({ROW_BYTES} bytes a point); {_size(avail)} is free. Split the sweep")


def _size(n: int) -> str:
    for unit in ("bytes", "kB", "MB", "GB", "TB"):
        if n < 1000 or unit == "TB":
            return f"{n:,.0f} {unit}" if unit == "bytes" else f"{n:,.1f} {unit}"
        n /= 1000
    return str(n)  # pragma: no cover
