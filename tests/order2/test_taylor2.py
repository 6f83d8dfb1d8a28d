"""The exact 2-jets of :func:`symclosure.order2.constraints.taylor2` against sympy's own derivatives.

The expected values are computed here independently: ``sympy.diff`` of the whole
expression, substituted at the point, and compared by exact simplification.
"""

from __future__ import annotations

import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from symclosure.order2.constraints import ConstraintSystem, path_series, system_from_text, taylor2

x, y, z = sympy.symbols("x y z", real=True)
V = (x, y, z)
half = sympy.Rational(1, 2)


def _expected(e, point):
    p = dict(zip(V, point))
    value = e.xreplace(p)
    grad = [sympy.diff(e, v).xreplace(p) for v in V]
    hess = [[sympy.diff(e, a, b).xreplace(p) for b in V] for a in V]
    return value, grad, hess


def _same(a, b) -> bool:
    d = sympy.expand(a - b)
    return d == 0 or sympy.simplify(d) == 0


def _check(e, point):
    got = taylor2(e, V, point)
    assert got is not None, e
    v, g, h = got
    ev, eg, eh = _expected(e, point)
    assert _same(v, ev), (e, point)
    for i in range(3):
        assert _same(g.get(i, 0), eg[i]), (e, point, i)
        for j in range(3):
            assert _same(h.get((min(i, j), max(i, j)), 0), eh[i][j]), (e, point, i, j)
    assert all(i <= j for i, j in h)


EXPRESSIONS = [
    x * sympy.sqrt(1 + y**2) + sympy.sin(x * y),
    z * sympy.atan2(y + 1, x - 2),
    sympy.exp(x * z) / (1 + y**2),
    sympy.cos(x) ** 3 * sympy.sin(y - z),
    sympy.Abs(x + 2) * y,
    z**2 * sympy.log(2 + x * y),
    (1 + x) ** sympy.Rational(3, 2) - x * y * z,
    sympy.sqrt(3) * x * y + sympy.sqrt(2) * sympy.cos(z + sympy.pi / 6),
    sympy.sqrt((x + 1) ** 2 + (y - sympy.sqrt(3)) ** 2) - 2,  # a contact gap between two circles
    sympy.tan(x + y) - sympy.asin(z / 2) + sympy.acos(x / 3),
    (x - 1) ** 2 * (y + 2) ** -3,
]
POINTS = [(0, 0, 0), (1, half, -1), (sympy.sqrt(2) / 2, 0, 1)]


def test_every_entry_is_sympys_derivative():
    for e in EXPRESSIONS:
        for p in POINTS:
            _check(e, p)


def test_a_jet_that_is_not_defined_is_none():
    # sqrt at 0: no derivative; Max: not a plain function; a variable exponent: not handled here
    assert taylor2(sympy.sqrt(x**2 + y**2), V, (0, 0, 0)) is None
    assert taylor2(sympy.Max(x, 1 + y) * z, V, (0, 0, 0)) is None
    assert taylor2(x**y, V, (1, 1, 0)) is None
    assert taylor2(1 / x, V, (0, 1, 1)) is None


def test_the_system_falls_back_to_whole_differentiation_with_the_same_numbers():
    # a Max with a unique active argument is smooth at w0 but has no jet here: the old path gives M and H
    s = ConstraintSystem((x, y), (y - sympy.Max(x**2, y - 1), -y - x**2), (sympy.Integer(0),) * 2)
    assert taylor2(s.functions[0], s.variables, s.at) is None
    assert s.matrix() == ((0, 1), (0, -1))
    assert s.hessian(0).tolist() == [[-2, 0], [0, 0]] and s.hessian(1).tolist() == [[-2, 0], [0, 0]]


def test_the_system_matrix_and_hessians_match_sympy_on_an_algebraic_point():
    s = system_from_text(["x", "y"], ["sqrt(x**2 + y**2 + 1) - sqrt(10)/2", "x*y - sqrt(2)/2"],
                         ["sqrt(2)/2", "1"])
    p = s.point()
    for i, phi in enumerate(s.functions):
        assert all(_same(a, sympy.diff(phi, v).xreplace(p)) for a, v in zip(s.matrix()[i], s.variables))
        H = s.hessian(i)
        for a, va in enumerate(s.variables):
            for b, vb in enumerate(s.variables):
                assert _same(H[a, b], sympy.diff(phi, va, vb).xreplace(p))


_atoms = st.sampled_from([x, y, z, x + 1, y - 2, sympy.Integer(3), half])


@st.composite
def _expr(draw, depth=3):
    if depth == 0:
        return draw(_atoms)
    op = draw(st.sampled_from(["add", "mul", "sin", "cos", "exp", "pow", "atom"]))
    a = draw(_expr(depth - 1))
    if op == "add":
        return a + draw(_expr(depth - 1))
    if op == "mul":
        return a * draw(_expr(depth - 1))
    if op == "pow":
        return a ** draw(st.sampled_from([2, 3]))
    if op == "atom":
        return a
    return {"sin": sympy.sin, "cos": sympy.cos, "exp": sympy.exp}[op](a)


@settings(max_examples=30, deadline=None)
@given(_expr(), st.sampled_from(POINTS[:2]))
def test_random_smooth_expressions(e, p):
    if not (e.free_symbols & set(V)):
        return  # a constant: nothing to differentiate (checked by the cases above)
    _check(e, p)


def test_path_series_are_the_taylor_coefficients_of_the_composed_function():
    t = sympy.Symbol("t", real=True)
    cases = [EXPRESSIONS[0]] + EXPRESSIONS[2:4] + EXPRESSIONS[6:9]
    cases.append(sympy.cos(sympy.pi / 6 + x) * sympy.exp(-y) + z**4)
    paths = [((0, 0, 0), (1, 2, -1), (3, 0, 1)), ((1, half, 0), (0, 1, sympy.sqrt(2)), (0, 0, 0))]
    for e in cases:
        for p, v, a in paths:
            got = path_series(e, V, p, v, a, 4)
            assert got is not None, e
            d = e.xreplace({X: x0 + t * vj + t**2 / 2 * aj for X, x0, vj, aj in zip(V, p, v, a)})
            for k in range(5):
                assert _same(got[k], d.xreplace({t: 0}) / sympy.factorial(k)), (e, p, k)
                d = sympy.diff(d, t)


def test_a_path_series_that_is_not_defined_is_none():
    # sqrt of a base that is 0 at t = 0, log(0), an unsupported node: the caller differentiates instead
    assert path_series(sympy.sqrt(x**2 + y**2), V, (0, 0, 0), (1, 0, 0), (0, 0, 0), 4) is None
    assert path_series(sympy.log(x), V, (0, 0, 0), (1, 0, 0), (0, 0, 0), 4) is None
    assert path_series(sympy.atan(x), V, (0, 0, 0), (1, 0, 0), (0, 0, 0), 4) is None
    # a positive integer power of a base that is 0 at t = 0 is a product
    assert path_series((x - y) ** 3, V, (0, 0, 0), (1, 0, 0), (0, 2, 0), 4) == [0, 0, 0, 1, -3]
