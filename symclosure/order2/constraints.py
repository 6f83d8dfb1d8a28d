"""A grasp as its unilateral constraint *functions* (for higher-order analysis, §V).

First order needs only the matrix M of eq. 34. Beyond first order the
constraints themselves are needed: each unilateral constraint is a function
:math:`\\varphi_i(w) \\ge 0` of the grasp configuration :math:`w` (object pose
and hand joints), active at the studied configuration :math:`w_0`
(:math:`\\varphi_i(w_0) = 0`), whose gradient there is row i of M:

.. math:: M = \\left[\\partial \\varphi_i / \\partial w_j\\right]_{w = w_0},

and whose Hessians :math:`\\nabla^2 \\varphi_i(w_0)` carry the second-order
information (contact curvatures, the geometry of a cable differential).

A :class:`ConstraintSystem` holds these functions as exact sympy expressions
in named configuration variables, with :math:`w_0`. It is built in Python
(:mod:`symclosure.order2.curvature` builds contact gap functions from curvatures)
or read from a TOML file (:func:`symclosure.order2.systemfile.load_system`; format in
``docs/higher_order.rst``).

>>> s = system_from_text(["u_x", "x_1", "x_2"], ["u_x - 1 - x_1", "x_2 - u_x - 1"], ["0", "-1", "1"])
>>> s.matrix()
((1, -1, 0), (-1, 0, 1))
"""

from __future__ import annotations

import decimal
from dataclasses import dataclass, field
from functools import cached_property
from fractions import Fraction

import sympy

from symclosure import limits
from symclosure.errors import FloatInputError, InputError, LimitError, ShapeError, SignUndecidable
from symclosure.exact.parse import clip, exact_value, parse_expression
from symclosure.exact.sign import sign, tidy

__all__ = [
    "ConstraintSystem",
    "as_expr",
    "check_active",
    "check_smooth",
    "check_table",
    "exact_value",
    "path_series",
    "positive_step",
    "value_bits",
    "system_from_text",
    "taylor2",
    "tidy",
    "unique_names",
]


def _symbol(name: str) -> sympy.Symbol:
    return sympy.Symbol(name, real=True)


@dataclass(frozen=True)
class ConstraintSystem:
    """Unilateral constraints :math:`\\varphi_i(w) \\ge 0` active at :math:`w_0`.

    Attributes
    ----------
    variables : tuple of sympy.Symbol
        The configuration variables :math:`w` (their names are the columns of M).
    constraints : tuple of sympy.Expr
        The constraint functions as given, :math:`f_i(w)`.
    at : tuple of sympy.Expr
        :math:`w_0`, exact (rational or algebraic).
    names : tuple of str
        One name per constraint (the rows of M).
    name, source : str
        Title and bibliographic source.
    notes : tuple of str
        Modelling choices worth reporting.
    step : sympy.Rational or None
        Default step of the §V heuristic (see :mod:`symclosure.order2.neighbours`).
    relative : tuple of bool
        Per constraint: when True, :math:`\\varphi_i(w) = f_i(w) - f_i(w_0)`, a
        mechanism that locks at whatever value it has at :math:`w_0` (a ratchet
        on a cable length); else :math:`\\varphi_i = f_i`. See :attr:`functions`.
    """

    variables: tuple
    constraints: tuple
    at: tuple
    names: tuple = ()
    name: str = ""
    source: str = ""
    notes: tuple = field(default=())
    step: sympy.Rational | None = None
    relative: tuple = ()

    def __post_init__(self):
        g, n = len(self.variables), len(self.constraints)
        if g == 0:
            raise ShapeError("a constraint system needs at least one configuration variable")
        if n == 0:
            raise ShapeError("a constraint system needs at least one constraint")
        if len(self.at) != g:
            raise ShapeError(f"w0 has {len(self.at)} entries for {g} variables")
        if not self.names:
            object.__setattr__(self, "names", tuple(f"phi_{i + 1}" for i in range(n)))
        if not self.relative:
            object.__setattr__(self, "relative", (False,) * n)
        if len(self.relative) != n:
            raise ShapeError(f"{len(self.relative)} relative flags for {n} constraints")
        if len(self.names) != n:
            raise ShapeError(f"{len(self.names)} constraint names for {n} constraints")
        if len(set(self.names)) != n:
            raise InputError("constraint names must be unique")
        names = [str(v) for v in self.variables]
        if len(set(names)) != g:
            raise InputError("variable names must be unique")
        allowed = set(self.variables)
        for name, phi in zip(self.names, self.constraints):
            if phi.has(sympy.Float):
                raise FloatInputError(f"constraint {name}: {phi} holds a float; write it exactly")
            extra = phi.free_symbols - allowed
            if extra:
                raise InputError(
                    f"constraint {name}: unknown name(s) {', '.join(sorted(map(str, extra)))}; "
                    f"expected only the variables {', '.join(names)}"
                )
        for v, x in zip(self.variables, self.at):
            if x.free_symbols or x.has(sympy.Float):
                raise InputError(f"w0: {v} = {x} is not an exact number")

    # -- names and sizes -------------------------------------------------------
    @property
    def columns(self) -> tuple[str, ...]:
        """Names of the configuration variables (the columns of M)."""
        return tuple(str(v) for v in self.variables)

    @property
    def g(self) -> int:
        """Dimension of the grasp configuration space (eq. 53)."""
        return len(self.variables)

    @cached_property
    def functions(self) -> tuple:
        """:math:`\\varphi_i(w)`: the configuration is permitted where every one is >= 0."""
        p = self.point()
        return tuple(_tidy_function(f - f.xreplace(p)) if rel else f
                     for f, rel in zip(self.constraints, self.relative))

    def point(self, at=None) -> dict:
        """The substitution ``{variable: value}`` of a configuration (default :math:`w_0`)."""
        at = self.at if at is None else tuple(at)
        return dict(zip(self.variables, at))

    def moved(self, at, where: str = "") -> ConstraintSystem:
        """The same constraints at another configuration (values exact; errors name ``where`` and the variable)."""
        pre = f"{where}: " if where else ""
        at = tuple(exact_value(x, f"{pre}{v}") for v, x in zip(self.variables, at))
        return ConstraintSystem(self.variables, self.constraints, at, self.names, self.name, self.source,
                                self.notes, self.step, self.relative)

    # -- derivatives -------------------------------------------------------------
    def values(self, at=None) -> tuple:
        """:math:`\\varphi_i` at a configuration (default :math:`w_0`, where they vanish)."""
        p = self.point(at)
        return tuple(tidy(phi.xreplace(p)) for phi in self.functions)

    def matrix(self, at=None) -> tuple[tuple, ...]:
        """M: the gradients :math:`\\nabla \\varphi_i` at a configuration, exactly (eq. 33-34).

        From the exact 2-jets of :func:`taylor2`; a function whose jet is not defined
        there is differentiated whole by sympy.
        """
        p = self.point(at)
        rows = []
        for phi, jet in zip(self.functions, self._jets(p)):
            if jet is None:
                rows.append(tuple(tidy(sympy.diff(phi, v).xreplace(p)) for v in self.variables))
            else:
                rows.append(tuple(tidy(jet[1].get(k, sympy.Integer(0))) for k in range(self.g)))
        return tuple(rows)

    def hessian(self, i: int, at=None) -> sympy.ImmutableMatrix:
        """:math:`\\nabla^2 \\varphi_i` at a configuration, exactly (from the 2-jet, as :meth:`matrix`)."""
        p = self.point(at)
        phi = self.functions[i]
        jet = self._jets(p)[i]
        if jet is not None:
            h = {k: tidy(x) for k, x in jet[2].items()}
            zero = sympy.Integer(0)
            return sympy.ImmutableMatrix(self.g, self.g, lambda a, b: h.get((a, b) if a <= b else (b, a), zero))
        grad = [sympy.diff(phi, v) for v in self.variables]
        return sympy.ImmutableMatrix(
            self.g, self.g, lambda a, b: tidy(sympy.diff(grad[a], self.variables[b]).xreplace(p))
        )

    @cached_property
    def _jet_cache(self) -> dict:
        return {}

    def _jets(self, p: dict) -> tuple:
        """The 2-jet of every function at the point ``p`` (:func:`taylor2`; None where undefined), cached."""
        key = tuple(p[v] for v in self.variables)
        if key not in self._jet_cache:
            self._jet_cache[key] = tuple(taylor2(phi, self.variables, key) for phi in self.functions)
        return self._jet_cache[key]

    def texts(self) -> tuple[str, ...]:
        """The constraint functions as text that :func:`system_from_text` reads back."""
        return tuple(sympy.sstr(phi) for phi in self.functions)

    def to_json(self) -> dict:
        """The system itself, as text (so that a report can be re-checked from it alone)."""
        return {
            "name": self.name,
            "variables": list(self.columns),
            "constraints": [{"name": n, "phi": t} for n, t in zip(self.names, self.texts())],
            "at": [sympy.sstr(x) for x in self.at],
        }


# -- exact second-order Taylor jets at a point (fast M and Hessians, eq. 33-34) ----------------------
def taylor2(expr, variables, point):
    r"""Value, gradient and Hessian of ``expr`` at ``point``, exactly, by forward propagation of 2-jets.

    Each node of the expression tree gets its exact value :math:`f(w_0)`, gradient and
    Hessian at :math:`w_0` (stored sparsely) from those of its arguments: sums add,
    products follow Leibniz' rule, and a function :math:`F(u_1, \dots, u_m)` (``sin``,
    ``u**r``, ``sqrt``, ``atan2`` ...) follows the chain rule
    :math:`\nabla^2 F(u) = \sum_a F_a \nabla^2 u_a + \sum_{a,b} F_{ab} \nabla u_a \nabla u_b^T`,
    its partial derivatives :math:`F_a, F_{ab}` taken by sympy on the *node alone* and
    evaluated at the exact argument values. The numbers are the ones
    :func:`sympy.diff` followed by substitution gives (same algebra, in another order);
    nothing is approximated. Where a partial derivative is undefined at :math:`w_0`
    (``sqrt`` of 0, a pole) or does not evaluate, the answer is None (the caller then
    differentiates the whole expression as before).

    Returns ``(value, gradient, hessian)``: ``gradient`` maps a variable index to its
    entry, ``hessian`` an index pair ``(i, j)``, ``i <= j``, to its entry; entries not
    listed are 0. None when the jet is not defined (see above).

    >>> x, y = sympy.symbols("x y", real=True)
    >>> v, g, h = taylor2(x * sympy.sqrt(1 + y**2) + sympy.sin(x * y), (x, y), (1, 0))
    >>> v, sorted(g.items()), sorted(h.items())
    (1, [(0, 1), (1, 1)], [((0, 1), 1), ((1, 1), 1)])
    """
    index = {v: k for k, v in enumerate(variables)}
    values = {v: sympy.sympify(x) for v, x in zip(variables, point)}
    memo: dict = {}
    return _jet(sympy.sympify(expr), index, values, memo)


def _num(x):
    """An exact number kept small: rationals as they are, anything else expanded (value-preserving)."""
    if x.is_Rational:
        return x
    return sympy.expand(x)


_UNDEFINED = (sympy.zoo, sympy.nan, sympy.oo, -sympy.oo)


def _defined(x) -> bool:
    return not (x.has(*_UNDEFINED) or x.has(sympy.Derivative, sympy.Subs, sympy.DiracDelta))


def _jet(e, index, values, memo):
    got = memo.get(e)
    if got is not None:
        return got
    if e in index:
        k = index[e]
        out = (values[e], {k: sympy.Integer(1)}, {})
    elif not (e.free_symbols & values.keys()):
        out = (e, {}, {})
    elif e.is_Add or e.is_Mul:  # sums add jets, products by Leibniz' rule
        combine = _add if e.is_Add else _mul
        out = _jet(e.args[0], index, values, memo)
        for a in e.args[1:]:
            ja = _jet(a, index, values, memo)
            if out is None or ja is None:
                return None
            out = combine(out, ja)
    elif e.is_Pow and not (e.exp.free_symbols & values.keys()):
        ju = _jet(e.base, index, values, memo)
        if ju is None:
            return None
        u0, r = ju[0], e.exp
        fs = (u0**r, r * u0 ** (r - 1), r * (r - 1) * u0 ** (r - 2))
        if not all(_defined(f) for f in fs):
            return None
        out = _compose(tuple(_num(f) for f in fs), ju)
    else:
        out = _function(e, index, values, memo)
    if out is not None:
        memo[e] = out
    return out


def _add(a, b):
    g = dict(a[1])
    for k, x in b[1].items():
        g[k] = _num(g[k] + x) if k in g else x
    h = dict(a[2])
    for k, x in b[2].items():
        h[k] = _num(h[k] + x) if k in h else x
    return _num(a[0] + b[0]), g, h


def _outer(ga, gb, scale=1):
    """The symmetrised outer product ga gb^T + gb ga^T (times ``scale``), upper triangle."""
    out: dict = {}
    for i, x in ga.items():
        for j, y in gb.items():
            key = (i, j) if i <= j else (j, i)
            t = x * y * scale if i != j else 2 * x * y * scale
            out[key] = out[key] + t if key in out else t
    return out


def _mul(a, b):
    av, ag, ah = a
    bv, bg, bh = b
    g: dict = {}
    for k, x in ag.items():
        g[k] = x * bv
    for k, x in bg.items():
        g[k] = g[k] + av * x if k in g else av * x
    h: dict = {}
    for k, x in ah.items():
        h[k] = x * bv
    for k, x in bh.items():
        h[k] = h[k] + av * x if k in h else av * x
    if ag and bg:
        for k, x in _outer(ag, bg).items():
            h[k] = h[k] + x if k in h else x
    return _num(av * bv), {k: _num(x) for k, x in g.items()}, {k: _num(x) for k, x in h.items()}


def _compose(fs, ju):
    """The jet of f(u) from f, f', f'' at u(w0) and the jet of u (chain rule)."""
    f0, f1, f2 = fs
    _, ug, uh = ju
    g = {k: _num(f1 * x) for k, x in ug.items()}
    h = {k: f1 * x for k, x in uh.items()}
    if f2 != 0:
        for k, x in _outer(ug, ug, f2 / 2).items():
            h[k] = h[k] + x if k in h else x
    return f0, g, {k: _num(x) for k, x in h.items()}


_PARTIALS: dict = {}


def _partials(func, n):
    """Dummy arguments, F(x), its first and second partial derivatives (sympy, on the node alone; cached)."""
    key = (func, n)
    if key not in _PARTIALS:
        xs = tuple(sympy.Dummy(f"x{a}", real=True) for a in range(n))
        F = func(*xs)
        d1 = tuple(sympy.diff(F, x) for x in xs)
        d2 = tuple(tuple(sympy.diff(d1[a], xs[b]) for b in range(n)) for a in range(n))
        _PARTIALS[key] = (xs, F, d1, d2)
    return _PARTIALS[key]


def _function(e, index, values, memo):
    """The jet of F(u_1, ..., u_m) by the chain rule, or None (unknown or undefined derivative)."""
    if not isinstance(e, sympy.Function) or not e.args:
        return None
    jets = [_jet(a, index, values, memo) for a in e.args]
    if any(j is None for j in jets):
        return None
    try:
        xs, F, d1, d2 = _partials(e.func, len(e.args))
    except (TypeError, ValueError):  # a function sympy cannot build on plain arguments
        return None
    at = dict(zip(xs, (j[0] for j in jets)))
    live = [a for a, j in enumerate(jets) if j[1] or j[2]]
    f0 = F.xreplace(at)
    f1 = {a: d1[a].xreplace(at) for a in live}
    f2 = {(a, b): d2[a][b].xreplace(at) for a in live for b in live if a <= b}
    if not all(_defined(x) for x in (f0, *f1.values(), *f2.values())):
        return None
    g: dict = {}
    h: dict = {}
    for a in live:
        _, ga, ha = jets[a]
        for k, x in ga.items():
            g[k] = g[k] + f1[a] * x if k in g else f1[a] * x
        for k, x in ha.items():
            h[k] = h[k] + f1[a] * x if k in h else f1[a] * x
        for b in live:
            if b < a or f2[a, b] == 0:
                continue
            scale = f2[a, b] / 2 if a == b else f2[a, b]
            for k, x in _outer(ga, jets[b][1], scale).items():
                h[k] = h[k] + x if k in h else x
    return _num(f0), {k: _num(x) for k, x in g.items()}, {k: _num(x) for k, x in h.items()}


# -- exact Taylor coefficients along a path (escape paths of order 2) --------------------------------
def path_series(expr, variables, point, velocity, acceleration, order: int):
    r"""The Taylor coefficients :math:`c_0, \dots, c_N` of :math:`\varphi(w_0 + t v + \tfrac{t^2}{2} a)` in t, exactly.

    Truncated power series are propagated through the expression tree: sums and
    products (Cauchy product), and the recurrences of :math:`u^r` (J. C. P. Miller's
    :math:`n u_0 w_n = \sum_{k=1}^{n} ((r + 1) k - n)\, u_k w_{n-k}`), :math:`e^u`, :math:`\log u`,
    :math:`\sin u` and :math:`\cos u`, all from :math:`w' = F'(u)\, u'`. The numbers are
    those of differentiating the composed function N times at t = 0 and dividing by
    :math:`k!`. None for any other node, or where a coefficient is undefined
    (a power of a base that is 0 at t = 0): the caller then differentiates as before.

    >>> x, y = sympy.symbols("x y", real=True)
    >>> path_series(sympy.sqrt(1 + x) - 1 - y, (x, y), (0, 0), (2, 1), (0, 0), 3)
    [0, 0, -1/2, 1/2]
    """
    n = int(order)
    start = {}
    for var, x0, vj, aj in zip(variables, point, velocity, acceleration):
        c = [sympy.sympify(x0), sympy.sympify(vj), sympy.sympify(aj) / 2] + [sympy.Integer(0)] * (n - 2)
        start[var] = c[: n + 1]
    return _series(sympy.sympify(expr), start, n, {})


def _series(e, start, n, memo):
    got = memo.get(e)
    if got is not None:
        return got
    zero = sympy.Integer(0)
    if e in start:
        out = start[e]
    elif not (e.free_symbols & start.keys()):
        out = [e] + [zero] * n
    elif e.is_Add or e.is_Mul:
        out = None
        for a in e.args:
            s = _series(a, start, n, memo)
            if s is None:
                return None
            if out is None:
                out = s
            elif e.is_Add:
                out = [_num(p + q) for p, q in zip(out, s)]
            else:
                out = _cauchy(out, s, n)
    elif e.is_Pow and not (e.exp.free_symbols & start.keys()):
        u = _series(e.base, start, n, memo)
        out = None if u is None else _power(u, e.exp, n)
    elif isinstance(e, (sympy.exp, sympy.log, sympy.sin, sympy.cos)) and len(e.args) == 1:
        u = _series(e.args[0], start, n, memo)
        out = None if u is None else _elementary(type(e), u, n)
    else:
        out = None
    if out is not None:
        memo[e] = out
    return out


def _cauchy(p, q, n):
    return [_num(sum((p[k] * q[m - k] for k in range(m + 1) if p[k] != 0 and q[m - k] != 0), sympy.Integer(0)))
            for m in range(n + 1)]


def _power(u, r, n):
    """Series of u**r (Miller's recurrence); repeated products for a positive integer power of a base 0 at t = 0."""
    u0 = u[0]
    if u0 == 0:
        if not (r.is_Integer and r > 0):
            return None
        out = [sympy.Integer(1)] + [sympy.Integer(0)] * n
        for _ in range(int(r)):
            out = _cauchy(out, u, n)
        return out
    w = [_num(u0**r)]
    if not _defined(w[0]):
        return None
    for m in range(1, n + 1):
        acc = sum(((r + 1) * k - m) * u[k] * w[m - k] for k in range(1, m + 1) if u[k] != 0)
        w.append(_num(acc / (m * u0)))
    return w


def _elementary(f, u, n):
    """Series of exp, log, sin or cos of u, from w' = F'(u) u'."""
    u0 = u[0]
    if f is sympy.exp:
        w = [sympy.exp(u0)]
        for m in range(1, n + 1):
            w.append(_num(sum(k * u[k] * w[m - k] for k in range(1, m + 1)) / m))
        return w
    if f is sympy.log:
        if u0 == 0:
            return None
        w = [sympy.log(u0)]
        for m in range(1, n + 1):
            w.append(_num((u[m] - sum(k * w[k] * u[m - k] for k in range(1, m)) / m) / u0))
        return w
    s, c = [sympy.sin(u0)], [sympy.cos(u0)]
    for m in range(1, n + 1):
        s.append(_num(sum(k * u[k] * c[m - k] for k in range(1, m + 1)) / m))
        c.append(_num(-sum(k * u[k] * s[m - k] for k in range(1, m + 1)) / m))
    return s if f is sympy.sin else c


def _tidy_function(e) -> sympy.Expr:
    """f - f(w0) with the constant tidied (an exact number)."""
    const = e.as_independent(*e.free_symbols)[0] if e.free_symbols else e
    return e - const + tidy(const)


def as_expr(x) -> sympy.Expr:
    """An exact number as a sympy expression: sympy values as they are, anything else by THE reader.

    Internal (used by :mod:`symclosure.order2.second_order` and :mod:`symclosure.order2.neighbours`) on values
    that are already exact (Fractions from :func:`symclosure.certify`, sympy numbers).
    """
    if isinstance(x, sympy.Basic):
        return x
    if isinstance(x, Fraction):
        return sympy.Rational(x.numerator, x.denominator)
    return exact_value(x)


def system_from_text(variables, constraints, at, names=(), *, name: str = "", source: str = "",
                     definitions=None, where: str = "", step=None, relative=()) -> ConstraintSystem:
    """Build a :class:`ConstraintSystem` from text (what a TOML file holds).

    Parameters
    ----------
    variables : sequence of str
        Names of the configuration variables.
    constraints : sequence of str
        :math:`\\varphi_i(w)` as exact expressions (``"u_x - 1 - x_1"``,
        ``"sqrt(x**2 + 1) - 1"``). Decimals are exact (``"0.1"`` is 1/10).
    at : sequence
        :math:`w_0`, exact numbers or strings.
    definitions : sequence of (str, str), optional
        Named helper expressions, in order; each may use the variables and the
        earlier definitions. They are substituted into the constraints.
    relative : sequence of bool, optional
        Per constraint, whether :math:`\\varphi_i = f_i - f_i(w_0)` (see :class:`ConstraintSystem`).

    >>> s = system_from_text(["x"], ["l - 1"], ["0"], definitions=[("l", "sqrt(1 + x**2)")])
    >>> s.constraints[0], s.hessian(0)
    (sqrt(x**2 + 1) - 1, Matrix([[1]]))
    """
    pre = f"{where}: " if where else ""
    variables = list(variables)
    for k, v in enumerate(variables):
        if not isinstance(v, str) or not v.isidentifier():
            raise InputError(f"{pre}variables[{k}] = {clip(v)}: expected a name (letters, digits, _)")
    unique_names(variables, f"{pre}variables", "variable")
    unique_names(names or (), f"{pre}constraint", "constraint", field=".name")
    syms = {v: _symbol(v) for v in variables}
    defs: dict[sympy.Symbol, sympy.Expr] = {}
    sizes: dict[sympy.Symbol, int] = {}  # a definition's nodes with the earlier definitions substituted

    def bounded(e, what):  # the tree that substituting makes, counted first (each definition once)
        n = sum(sizes.get(x, 1) for x in sympy.preorder_traversal(e))
        if n > limits.MAX_SUBSTITUTED_NODES:
            raise LimitError(f"{what}: with its definitions substituted it has more than "
                             f"symclosure.limits.MAX_SUBSTITUTED_NODES = {limits.MAX_SUBSTITUTED_NODES:,} "
                             f"expression nodes (definitions used again and again)")
        return n

    names_in_scope = dict(syms)
    for dname, text in definitions or ():
        if not isinstance(dname, str) or not dname.isidentifier() or dname in names_in_scope:
            raise InputError(f"{pre}definitions.{dname}: expected a new name (not a variable or an earlier definition)")
        e = _expression(text, f"{pre}definitions.{dname}", names_in_scope)
        s = sympy.Symbol(dname, real=True)
        sizes[s] = bounded(e, f"{pre}definitions.{dname}")
        defs[s] = e.xreplace(defs)
        names_in_scope[dname] = s
    exprs = []
    for i, text in enumerate(constraints):
        e = _expression(text, f"{pre}constraint[{i}].phi", names_in_scope)
        bounded(e, f"{pre}constraint[{i}].phi")
        exprs.append(e.xreplace(defs))  # each definition holds the earlier ones already
    if len(at) != len(variables):
        raise ShapeError(f"{pre}at: {len(at)} values for {len(variables)} variables")
    w0 = tuple(exact_value(x, f"{pre}at.{v}") for v, x in zip(variables, at))
    system = ConstraintSystem(
        variables=tuple(syms[v] for v in variables),
        constraints=tuple(exprs),
        at=w0,
        names=tuple(names),
        name=name,
        source=source,
        step=None if step is None else positive_step(step, f"{pre}heuristic.step"),
        relative=tuple(bool(x) for x in relative),
    )
    point = dict(zip(system.variables, w0))
    for i, phi in enumerate(exprs):
        value_bits(phi, point, f"{pre}constraint[{i}].phi")
    check_active(system, pre)
    return system


def value_bits(e, point: dict, what: str) -> float:
    """A bound on the bits of every exact number made by evaluating ``e`` at ``point``; LimitError beyond MAX_DIGITS.

    Each node once: a rational its numerator's and denominator's bits, a variable its value's; a sum the largest
    term's + log2(terms); a product the sum; a power ``b**(p/q)`` abs(p) times its base's. ``((x + 1)**2 + 1)**2 ...``
    squared 26 times is about 40 million bits at x = 0: refused before anything evaluates it (the verifier has its
    own twin, ``verify.order2._small_at``).

    >>> x = sympy.Symbol("x")
    >>> value_bits((x + 1)**3, {x: sympy.Integer(7)}, "phi") < 30  # 8**3 = 512 has 10 bits
    True
    >>> t = x
    >>> for _ in range(20):
    ...     t = (t + 1)**2
    >>> value_bits(t, {x: sympy.Integer(0)}, "f.toml: constraint[0].phi")
    Traceback (most recent call last):
    ...
    symclosure.errors.LimitError: f.toml: constraint[0].phi: evaluated at w0 it could make a number of more than 1,000 digits (about 3.6e+03 bits; limit symclosure.limits.MAX_DIGITS = 1,000)
    """
    cap = limits.MAX_DIGITS * 3.3219280948873626  # log2(10)
    memo: dict = {}

    def bits(x) -> float:
        if x in memo:
            return memo[x]
        if x.is_Rational:
            out = float(int(x.p).bit_length() + int(x.q).bit_length())
        elif x.is_Symbol:
            out = bits(point[x]) if x in point else 1.0
        elif not x.args:  # pi, E
            out = 2.0
        elif x.is_Add:
            out = max(bits(a) for a in x.args) + len(x.args).bit_length()
        elif x.is_Mul:
            out = sum(bits(a) for a in x.args)
        elif x.is_Pow and x.exp.is_Rational:
            out = abs(int(x.exp.p)) * bits(x.base) + 1
        else:  # functions and powers by expressions: their arguments
            out = sum(bits(a) for a in x.args) + 1
        if out > cap:
            raise LimitError(f"{what}: evaluated at w0 it could make a number of more than {limits.MAX_DIGITS:,} "
                             f"digits (about {min(out, 1e18):.2g} bits; limit symclosure.limits.MAX_DIGITS = "
                             f"{limits.MAX_DIGITS:,})")
        memo[x] = out
        return out

    return bits(e)


def unique_names(names, where: str, what: str, field: str = "") -> None:
    """Refuse, in one line naming the place, a name given twice.

    >>> unique_names(["x", "y", "x"], "f.toml: system.variables", "variable")
    Traceback (most recent call last):
      ...
    symclosure.errors.InputError: f.toml: system.variables[2]: 'x' is given twice; variable names must be unique
    """
    names = list(names)
    for k, n in enumerate(names):
        if n in names[:k]:
            raise InputError(f"{where}[{k}]{field}: {clip(n)} is given twice; {what} names must be unique")


def positive_step(value, where: str) -> sympy.Rational:
    """The step of the neighbour study (§V): a positive exact rational of bounded size.

    >>> positive_step("1/100", "step")
    1/100
    >>> positive_step("1e-40", "--step")
    Traceback (most recent call last):
      ...
    symclosure.errors.LimitError: --step: '1e-40' has 41 digits (limit symclosure.limits.MAX_STEP_DIGITS = 30)
    """
    x = exact_value(value, where)
    if not x.is_Rational or x <= 0:
        raise InputError(f"{where}: {clip(value)}; expected a positive exact rational such as '1/100'")
    digits = max(len(str(abs(int(x.p)))), len(str(int(x.q))))
    if digits > limits.MAX_STEP_DIGITS:
        raise LimitError(f"{where}: {clip(value)} has {digits} digits "
                         f"(limit symclosure.limits.MAX_STEP_DIGITS = {limits.MAX_STEP_DIGITS})")
    return x


# -- smoothness at w0 (issue 11: a non-differentiable constraint must never be differentiated) -------
_ENTIRE = (sympy.exp, sympy.sin, sympy.cos, sympy.atan)


def check_smooth(system: ConstraintSystem, where: str = "") -> None:
    """Prove every constraint function analytic near :math:`w_0`, or refuse it in one line.

    M (eq. 33-34), the Hessians of order 2 and the Taylor coefficients of an
    escape path are derivatives at :math:`w_0`: they mean something only where
    the functions are smooth. Polynomials, ``exp``, ``sin``, ``cos`` and ``atan``
    are analytic everywhere. Each other construct is analytic near
    :math:`w_0` under a condition proved by the sign oracle at :math:`w_0`:
    a root or non-integer power ``A**r`` and ``log(A)`` need ``A(w0) > 0``; a
    negative power needs ``A(w0) != 0``; ``tan``/``cot`` a nonzero cosine/sine;
    ``asin``/``acos`` ``|A(w0)| < 1``; ``atan2(y, x)`` ``x(w0) > 0`` or
    ``y(w0) != 0``; ``Abs``, ``sign`` and ``Heaviside`` a nonzero argument;
    ``Min``/``Max`` a unique active argument; ``floor``/``ceiling`` a
    rational non-integer argument. ``Piecewise``, ``DiracDelta`` and any other
    function are refused.

    >>> s = system_from_text(["x", "y"], ["y - x**2 + 2*x*sqrt(x**2)", "-y"], [0, 0])
    >>> check_smooth(s, "f.toml")
    Traceback (most recent call last):
      ...
    symclosure.errors.InputError: f.toml: constraint phi_1: Abs(x) is not smooth at w0 (its argument x is 0 there); the analysis differentiates the constraints, so they must be smooth (analytic) near w0
    """
    p = system.point()
    pre = f"{where}: " if where else ""
    for name, phi in zip(system.names, system.functions):
        seen = set()
        for node in sympy.preorder_traversal(phi):
            if node in seen or node.is_Atom:
                continue
            seen.add(node)
            why = _not_smooth(node, p)
            if why:
                raise InputError(f"{pre}constraint {name}: {clip(sympy.sstr(node), 60)[1:-1]} is not smooth at w0 "
                                 f"({why}); the analysis differentiates the constraints, so they must be smooth "
                                 "(analytic) near w0")


def _at_w0(e, p, what: str) -> int | str:
    """The proved sign of e at w0, or a reason string when it cannot be proved."""
    try:
        return sign(e.xreplace(p), what)
    except (SignUndecidable, InputError) as exc:
        return f"its sign at w0 cannot be proved: {exc}"


def _not_smooth(node, p) -> str | None:
    """None when ``node`` (applied to smooth arguments) is analytic near w0, else why not."""
    if node.is_Add or node.is_Mul or isinstance(node, _ENTIRE):
        return None
    if node.is_Pow:
        b, e = node.args
        if e.is_Integer and e >= 0:
            return None
        if not b.free_symbols:
            return None if e.free_symbols or sign(b, "base") > 0 else "a non-integer power of a number <= 0"
        s = _at_w0(b, p, "base")
        if isinstance(s, str):
            return s
        if e.is_Integer:
            return None if s != 0 else f"it divides by {clip(sympy.sstr(b), 40)[1:-1]}, which is 0 at w0"
        return None if s > 0 else (f"the base {clip(sympy.sstr(b), 40)[1:-1]} is "
                                   + ("0" if s == 0 else "negative") + " at w0")
    f, args = node.func, node.args
    if f is sympy.log:
        s = _at_w0(args[0], p, "log")
        return s if isinstance(s, str) else (None if s > 0 else "its argument is not positive at w0")
    if f in (sympy.tan, sympy.cot):
        s = _at_w0((sympy.cos if f is sympy.tan else sympy.sin)(args[0]), p, str(f))
        return s if isinstance(s, str) else (None if s != 0 else "it has a pole at w0")
    if f in (sympy.asin, sympy.acos):
        s = _at_w0(1 - args[0] ** 2, p, str(f))
        return s if isinstance(s, str) else (None if s > 0 else "its argument is not inside (-1, 1) at w0")
    if f is sympy.atan2:
        sx, sy = _at_w0(args[1], p, "atan2"), _at_w0(args[0], p, "atan2")
        if isinstance(sx, str) or isinstance(sy, str):
            return sx if isinstance(sx, str) else sy
        return None if (sx > 0 or sy != 0) else "it is on its branch cut or undefined at w0"
    if f in (sympy.Abs, sympy.sign, sympy.Heaviside):
        s = _at_w0(args[0], p, str(f))
        if isinstance(s, str):
            return s
        return None if s != 0 else f"its argument {clip(sympy.sstr(args[0]), 40)[1:-1]} is 0 there"
    if f in (sympy.Min, sympy.Max):
        vals = [a.xreplace(p) for a in args]
        try:
            best = [i for i in range(len(vals))
                    if all(sign(vals[i] - v) * (1 if f is sympy.Max else -1) >= 0 for v in vals)]
        except (SignUndecidable, InputError) as exc:
            return f"its active argument at w0 cannot be proved: {exc}"
        return None if len(best) == 1 else "two of its arguments are equal and active at w0"
    if f in (sympy.floor, sympy.ceiling):
        v = args[0].xreplace(p)
        return None if (v.is_Rational and not v.is_Integer) else "its argument may be an integer at w0"
    return f"{f.__name__} is not a smooth function symclosure can prove analytic"


def _expression(text, where: str, names: dict) -> sympy.Expr:
    if isinstance(text, bool) or not isinstance(text, (str, int, decimal.Decimal)):
        raise InputError(f"{where}: expected an expression as a string (e.g. \"x_2 - u_x - 1\"), got {text!r}")
    if isinstance(text, decimal.Decimal):
        return exact_value(text, where)
    return parse_expression(str(text), where, names)


def check_active(system: ConstraintSystem, pre: str = "") -> None:
    """Every constraint must be active at w0: phi_i(w0) = 0 (exactly)."""
    for name, value in zip(system.names, system.values()):
        if sign(value, f"{pre}constraint {name} at w0") != 0:
            raise InputError(
                f"{pre}constraint {name}: phi(w0) = {value}, not 0; every constraint must be active "
                "(in contact, mechanism at its limit) at the studied configuration w0"
            )


def check_table(value, where: str, allowed: set, required: set = frozenset()) -> dict:
    """``value`` as a TOML table with only ``allowed`` keys and every ``required`` one."""
    if not isinstance(value, dict):
        raise InputError(f"{where}: expected a table, got {type(value).__name__}")
    unknown = sorted(set(value) - allowed)
    if unknown:
        raise InputError(f"{where}: unknown key {unknown[0]!r}; expected one of {', '.join(sorted(allowed))}")
    missing = sorted(required - set(value))
    if missing:
        raise InputError(f"{where}: missing key {missing[0]!r}")
    return value
