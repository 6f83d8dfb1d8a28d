"""The Ferrari-Canny epsilon of frictionless contact wrenches, exactly (issue 13, item 3).

For contacts fixed on the object, each contact i can push with a normal force of
unit magnitude, giving the wrench :math:`\\hat n_i = [n_i;\\ p_i \\times n_i]` (eq. 6,
17-20): the rows of P, the object columns of M (eq. 34). Ferrari and Canny's
epsilon (L1 version, with a unit sum of contact forces) is the radius of the
largest ball about the origin inside the convex hull of these wrenches: the
distance from the origin to the nearest facet of the hull, 0 when the origin is
not interior (the grasp is not force-closed). Here the hull is computed by
cdd.gmp's double description (V to H) in exact rationals, every facet is checked
exactly, and the distance :math:`|b| / \\|a\\|_2` is the algebraic number
``sqrt(b**2 / (a . a))``. docs/margins.rst compares it with GraspIt's and
Dex-Net's float measures.

>>> e = ferrari_canny([[1, 0], [0, 1], [-1, -1]])
>>> e.value, e.squared, e.facet
(sqrt(5)/5, Fraction(1, 5), ((Fraction(1, 1), Fraction(-2, 1)), Fraction(1, 1)))
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from symclosure.core.certificate import format_number
from symclosure.errors import InputError, UnsupportedEntryError
from symclosure.exact import linalg
from symclosure.exact.parse import exact_matrix, is_rational_matrix

__all__ = ["Epsilon", "contact_wrenches", "ferrari_canny"]

Vector = tuple[Fraction, ...]


@dataclass(frozen=True)
class Epsilon:
    """The exact Ferrari-Canny epsilon of a set of wrenches (docs/margins.rst).

    Attributes
    ----------
    value : sympy number
        The epsilon, ``sqrt(squared)``: an algebraic number, 0 when the origin is not interior.
    squared : Fraction
        Its square, rational.
    interior : bool
        Whether the origin is in the interior of the hull (the wrenches force-close the object).
    facet : ((Vector, Fraction)) or None
        The nearest facet ``{x : c . x = h}`` with the hull in ``c . x <= h``
        (c a primitive integer vector, h >= 0); None when the hull is not full-dimensional.
    facet_wrenches : tuple of int
        The wrenches (row indices) on that facet.
    facets : int
        How many facets the hull has.
    why : str
        Why the value is 0, when it is.
    """

    value: object
    squared: Fraction
    interior: bool
    facet: tuple | None
    facet_wrenches: tuple[int, ...]
    facets: int
    why: str = ""

    def to_json(self) -> dict:
        """A JSON-ready dict: exact numbers as strings."""
        return {
            "epsilon": format_number(self.value),
            "epsilon_squared": format_number(self.squared),
            "interior": self.interior,
            "facet": None if self.facet is None else {
                "normal": [format_number(x) for x in self.facet[0]], "offset": format_number(self.facet[1])},
            "facet_wrenches": list(self.facet_wrenches),
            "facets": self.facets,
            "why": self.why,
        }


def contact_wrenches(M, d: int, rows=None) -> tuple[Vector, ...]:
    """The frictionless contact wrenches of a grasp with fixed contacts: the object part of M's contact rows.

    ``M`` is eq. 34's matrix, whose first ``d`` columns are the object twist; ``rows``
    (indices) selects the contact rows, by default every row whose object part is
    nonzero (the K rows of eq. 34 have none). Each wrench is the row as given: it is
    the wrench of a unit normal force when the model's normal is a unit vector.

    >>> contact_wrenches([[1, -1, 0], [-1, 0, 1], [0, 1, -1]], 1)
    ((Fraction(1, 1),), (Fraction(-1, 1),))
    """
    matrix = exact_matrix(M)
    if not 1 <= d <= len(matrix[0]):
        raise InputError(f"d = {d}: expected the number of object columns, between 1 and {len(matrix[0])}")
    chosen = range(len(matrix)) if rows is None else rows
    out = []
    for i in chosen:
        if not 0 <= i < len(matrix):
            raise InputError(f"row {i}: M has rows 0 to {len(matrix) - 1}")
        w = matrix[i][:d]
        if rows is not None or any(w):
            out.append(tuple(w))
    if not out:
        raise InputError("no contact row has a nonzero object part: there are no contact wrenches")
    return tuple(out)


def _hull_here(points):
    import cdd.gmp as cdd

    mat = cdd.matrix_from_array([[1, *p] for p in points], rep_type=cdd.RepType.GENERATOR)
    ineq = cdd.copy_inequalities(cdd.polyhedron_from_matrix(mat))
    return [tuple(r) for r in ineq.array], set(ineq.lin_set)


def _hull(points):
    from symclosure.core import cone  # cdd.gmp, in an isolated child (a crash never takes the caller down)

    kind, value = cone._run_isolated(_hull_here, [list(p) for p in points])
    if kind != "ok":
        raise ArithmeticError(f"cddlib's double description failed: {value}")
    return value


def ferrari_canny(wrenches) -> Epsilon:
    """The exact Ferrari-Canny epsilon (L1) of ``wrenches``, one rational wrench per row.

    Every facet cddlib returns is checked exactly: all wrenches on its inner side,
    and d affinely independent wrenches on it. That the list of facets is complete
    rests on cddlib (as for :func:`symclosure.core.cone.cone_generators`).

    >>> ferrari_canny([[1, 0], [-1, 0]]).why
    'the wrenches span an affine subspace of dimension 1 < d = 2: the origin is not interior'
    >>> ferrari_canny([[2], [-1]]).value
    1
    """
    W = exact_matrix(wrenches, irrational=True)
    if not is_rational_matrix(W):
        raise UnsupportedEntryError(
            "Ferrari-Canny epsilon not computed for irrational wrenches: the exact hull (cdd.gmp) needs "
            "rational entries (docs/margins.rst)")
    d = len(W[0])
    array, lin = _hull(W)
    if lin:
        dim = d - len(lin)
        return Epsilon(_sqrt(Fraction(0)), Fraction(0), False, None, (), 0,
                       f"the wrenches span an affine subspace of dimension {dim} < d = {d}: the origin is not interior")
    best = None
    for row in array:
        b, a = Fraction(row[0]), [Fraction(x) for x in row[1:]]
        values = [b + sum((p * q for p, q in zip(a, w)), Fraction(0)) for w in W]  # b + a.w >= 0 on the hull
        tight = [i for i, v in enumerate(values) if v == 0]
        if any(v < 0 for v in values) or linalg.rank([[1, *W[i]] for i in tight], d + 1) != d:
            raise ArithmeticError("cddlib returned an inequality that is not a facet of the hull")
        squared = b * b / sum((x * x for x in a), Fraction(0))
        if b <= 0:
            squared = -squared if b < 0 else Fraction(0)
        if best is None or squared < best[0]:
            best = (squared, b, a, tight)
    squared, b, a, tight = best
    c = linalg.primitive([-x for x in a])  # outward normal: c . x <= h on the hull
    h = next(b * y / -x for x, y in zip(a, c) if x)  # c = k (-a) with k = c_j / -a_j > 0, so h = k b
    facet = (c, h)
    if squared <= 0:
        why = "the origin lies on the facet" if squared == 0 else "the origin lies outside the hull"
        return Epsilon(_sqrt(Fraction(0)), Fraction(0), False, facet, tuple(tight), len(array),
                       why + ": the wrenches do not force-close the object")
    return Epsilon(_sqrt(squared), squared, True, facet, tuple(tight), len(array))


def _sqrt(q: Fraction):
    import sympy

    return sympy.sqrt(sympy.Rational(q.numerator, q.denominator))
