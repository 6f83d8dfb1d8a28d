"""Exact second-order form closure of an undetermined grasp (beyond §V of the paper).

The grasp is a :class:`~symclosure.order2.constraints.ConstraintSystem`: unilateral
constraints :math:`\\varphi_i(w) \\ge 0`, all active at :math:`w_0`, with
:math:`M = \\nabla\\varphi(w_0)` (eq. 33-34). First order (eq. 36-38,
:func:`symclosure.certify`) decides unless M is *undetermined*. Then, as in
Rimon and Burdick's second-order mobility analysis:

* the weights :math:`\\lambda \\ge 0`, :math:`\\lambda^T M = 0` (Gordan) are
  supported on the equality rows E, and every first-order free motion lies
  in :math:`\\ker M_E`, spanned by the columns of an exact basis Z;
* the second-order form is :math:`Q = \\sum_i \\lambda_i \\nabla^2\\varphi_i(w_0)`
  and the reduced form :math:`R = Z^T Q Z`.

Verdicts at order 2, each with an exact proof:

``form-closed``
    R is negative definite, proved by Sylvester's criterion: the leading
    principal minors :math:`D_k` of R satisfy :math:`(-1)^k D_k > 0`. Then
    :math:`w_0` is an isolated point of :math:`\\{w : \\varphi(w) \\ge 0\\}`: the
    second-order sufficient condition of nonlinear programming for a strict
    local minimum of the zero function under :math:`\\varphi \\ge 0` (every
    nonzero free motion v has :math:`v^T Q v < 0` with the multipliers
    :math:`\\lambda`), so no motion of the grasp respects every constraint.
    Negative definiteness on the whole span of the free cone is asked,
    which is sufficient (the free cone may be smaller than its span).
``not-form-closed``
    an exact escape: a path :math:`w(t) = w_0 + t v + \\tfrac{t^2}{2} a`
    along which every :math:`\\varphi_i(w(t))` has a positive first nonzero
    Taylor coefficient, or vanishes identically (proved by exact
    cancellation, :func:`symclosure.exact.sign.vanishes_identically`). Then
    :math:`\\varphi_i(w(t)) \\ge 0` for every small :math:`t > 0`: the grasp
    moves. A straight line (``a = 0``) is tried first; else ``a`` solves the
    linear system :math:`M_A a + (v^T \\nabla^2\\varphi_i v)_A > 0` on the rows
    A with :math:`M_i v = 0` (Rimon-Burdick's second-order escape).
``undetermined`` (at order 2)
    neither; the reason says why (R negative semidefinite but singular, so
    higher order is needed; weights not unique; a path whose Taylor
    coefficients all vanish up to the series order but that does not cancel
    exactly, so it is *not* claimed to vanish identically; ...).

Every sign is proved (:mod:`symclosure.exact.sign`): entries may be
rational or algebraic (``sqrt(3)/2``); no float decides.

>>> from symclosure.order2.constraints import system_from_text
>>> s = system_from_text(["x", "y"], ["y - x**2", "-y - x**2"], [0, 0])   # two parabolas touching at 0
>>> r = certify_second_order(s)
>>> r.verdict.value, r.order, r.certificate.reduced_form, r.certificate.minors
('form-closed', 2, ((-4,),), (-4,))
"""

from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction

import sympy

from symclosure import limits
from symclosure.core.certificate import Certification, Undecided, Verdict
from symclosure.core.dispatch import certify
from symclosure.order2.constraints import ConstraintSystem, as_expr, check_smooth, path_series
from symclosure.order2.systemfile import load_system
from symclosure.exact.parse import clip
from symclosure.exact.sign import SignUndecidable, sign, tidy, vanishes_identically
from symclosure.errors import InputError, LimitError

__all__ = [
    "Escape",
    "SecondOrderCertificate",
    "SecondOrderResult",
    "certify_second_order",
    "find_escape",
    "inertia",
    "leading_minors",
    "second_order_command",
    "second_order_summary",
    "system_at",
]

#: Taylor order up to which an escape path is expanded by default.
SERIES_ORDER = limits.SERIES_ORDER

_T = sympy.Symbol("t", real=True)


def _s(x) -> str:
    return sympy.sstr(x)


# -- exact linear algebra on small matrices of exact sympy numbers ------------------
def _rref(rows, ncols: int):
    """Reduced row echelon form with exact pivots: (rows, pivot columns)."""
    A = [[as_expr(x) for x in row] for row in rows]
    pivots = []
    r = 0
    for c in range(ncols):
        piv = next((i for i in range(r, len(A)) if sign(A[i][c]) != 0), None)
        if piv is None:
            continue
        A[r], A[piv] = A[piv], A[r]
        p = A[r][c]
        A[r] = [tidy(x / p) for x in A[r]]
        for i in range(len(A)):
            if i != r and sign(A[i][c]) != 0:
                f = A[i][c]
                A[i] = [tidy(a - f * b) for a, b in zip(A[i], A[r])]
        pivots.append(c)
        r += 1
        if r == len(A):
            break
    return A[:r], pivots


def _nullspace(rows, ncols: int) -> list[tuple]:
    """An exact basis of ``{x : A x = 0}``, each vector scaled to a clean form."""
    if not rows:
        return [tuple(sympy.Integer(int(i == j)) for j in range(ncols)) for i in range(ncols)]
    R, pivots = _rref(rows, ncols)
    basis = []
    for f in (j for j in range(ncols) if j not in pivots):
        v = [sympy.Integer(0)] * ncols
        v[f] = sympy.Integer(1)
        for i, p in enumerate(pivots):
            v[p] = tidy(-R[i][f])
        basis.append(_tidy(v))
    return basis


def _tidy(v) -> tuple:
    """A positive multiple of v with integer entries when v is rational (readable certificates)."""
    if all(as_expr(x).is_Rational for x in v):
        fr = [Fraction(int(as_expr(x).p), int(as_expr(x).q)) for x in v]
        from symclosure.exact.linalg import primitive

        return tuple(sympy.Integer(int(x)) for x in primitive(fr))
    return tuple(tidy(x) for x in v)


def _dot(a, b) -> sympy.Expr:
    return tidy(sum((as_expr(x) * as_expr(y) for x, y in zip(a, b)), sympy.Integer(0)))


def _matvec(M, v) -> tuple:
    return tuple(_dot(row, v) for row in M)


def _quad(H, u, v) -> sympy.Expr:
    return tidy(sum((as_expr(H[i, j]) * as_expr(u[i]) * as_expr(v[j]) for i in range(len(u)) for j in range(len(v))),
                      sympy.Integer(0)))


def leading_minors(R) -> tuple:
    """The leading principal minors :math:`D_1, \\dots, D_k` of a square matrix, exactly.

    >>> leading_minors(sympy.Matrix([[-2, 1], [1, -1]]))
    (-2, 1)
    """
    R = sympy.Matrix(R)
    return tuple(tidy(R[:k, :k].det(method="berkowitz")) for k in range(1, R.shape[0] + 1))


def inertia(R):
    """Exact inertia of a symmetric matrix by congruence: ``(n_plus, n_zero, n_minus, T, d)``.

    ``T^T R T = diag(d)``; column j of T is a direction with value ``d[j]``.

    >>> p, z, m, T, d = inertia(sympy.Matrix([[0, 1], [1, 0]]))
    >>> (p, z, m), [sympy.Matrix(T).col(j).T * sympy.Matrix([[0, 1], [1, 0]]) * sympy.Matrix(T).col(j) for j in range(2)]
    ((1, 0, 1), [Matrix([[2]]), Matrix([[-1/2]])])
    """
    A = sympy.Matrix(R).applyfunc(as_expr)
    k = A.shape[0]
    T = sympy.eye(k)
    for c in range(k):
        if sign(A[c, c]) == 0:
            j = next((j for j in range(c + 1, k) if sign(A[j, j]) != 0), None)
            if j is not None:  # swap c and j
                P = sympy.eye(k)
                P[c, c] = P[j, j] = 0
                P[c, j] = P[j, c] = 1
            else:
                j = next((j for j in range(c + 1, k) if sign(A[c, j]) != 0), None)
                if j is None:
                    continue  # row c is zero beyond the diagonal: a null direction
                P = sympy.eye(k)
                P[j, c] = 1  # column c <- column c + column j: A[c, c] becomes 2 A[c, j]
            A = (P.T * A * P).applyfunc(tidy)
            T = T * P
        p = A[c, c]
        E = sympy.eye(k)
        for j in range(c + 1, k):
            E[c, j] = -A[c, j] / p
        A = (E.T * A * E).applyfunc(tidy)
        T = (T * E).applyfunc(tidy)
    d = tuple(A[j, j] for j in range(k))
    signs = [sign(x) for x in d]
    return signs.count(1), signs.count(0), signs.count(-1), T, d


# -- results ----------------------------------------------------------------------------
@dataclass(frozen=True)
class Escape:
    """An exact escape path :math:`w(t) = w_0 + t v + \\tfrac{t^2}{2} a`, :math:`t \\ge 0`.

    Attributes
    ----------
    direction, acceleration : tuple
        v (a first-order free motion) and a (zero for a straight line).
    leading : tuple of (int or None, expr)
        Per constraint, the order k and the value of the first nonzero Taylor
        coefficient of :math:`\\varphi_i(w(t))` (positive), or ``(None, 0)`` when
        :math:`\\varphi_i(w(t))` vanishes identically.
    """

    direction: tuple
    acceleration: tuple
    leading: tuple

    @property
    def straight(self) -> bool:
        return all(as_expr(x) == 0 for x in self.acceleration)

    def to_json(self) -> dict:
        return {
            "direction": [_s(x) for x in self.direction],
            "acceleration": [_s(x) for x in self.acceleration],
            "leading": [
                {"order": k, "coefficient": _s(c), "identically_zero": k is None} for k, c in self.leading
            ],
        }


@dataclass(frozen=True)
class SecondOrderCertificate:
    """The exact data of an order-2 analysis (see the module docstring).

    Attributes
    ----------
    weights : tuple
        :math:`\\lambda` over every row (zero off the equality rows).
    weights_unique : bool
        Whether :math:`\\lambda` is unique up to a positive factor.
    basis : tuple of tuple
        The columns of Z, a basis of :math:`\\ker M_E` (first-order free motions span it).
    form : tuple of tuple
        :math:`Q = \\sum \\lambda_i \\nabla^2 \\varphi_i(w_0)`, ``g x g``.
    reduced_form : tuple of tuple
        :math:`R = Z^T Q Z`.
    minors, minor_signs : tuple
        Leading principal minors of R and their proved signs.
    inertia : (int, int, int)
        Numbers of positive, zero and negative squares of R.
    escape : Escape or None
    """

    weights: tuple
    weights_unique: bool
    basis: tuple
    form: tuple
    reduced_form: tuple
    minors: tuple
    minor_signs: tuple
    inertia: tuple
    escape: Escape | None = None

    def to_json(self) -> dict:
        return {
            "weights": [_s(x) for x in self.weights],
            "weights_unique": self.weights_unique,
            "basis": [[_s(x) for x in z] for z in self.basis],
            "form": [[_s(x) for x in row] for row in self.form],
            "reduced_form": [[_s(x) for x in row] for row in self.reduced_form],
            "minors": [_s(x) for x in self.minors],
            "minor_signs": list(self.minor_signs),
            "inertia": {"positive": self.inertia[0], "zero": self.inertia[1], "negative": self.inertia[2]},
            "escape": None if self.escape is None else self.escape.to_json(),
        }


@dataclass(frozen=True)
class SecondOrderResult:
    """The verdict of :func:`certify_second_order` and the order at which it was reached.

    Attributes
    ----------
    verdict : Verdict
    order : int
        1 when first order decides (eq. 36-37), else 2.
    first : Certification
        The first-order certification of M (checked by the core's checker).
    system : ConstraintSystem
    certificate : SecondOrderCertificate or None
        None when ``order == 1``.
    reason : str
        What the verdict rests on, in words.
    """

    verdict: Verdict
    order: int
    first: Certification
    system: ConstraintSystem
    certificate: SecondOrderCertificate | None = None
    reason: str = ""
    notes: tuple = field(default=())

    def to_json(self) -> dict:
        """The report as a JSON-ready dict; exact numbers are strings (sympy syntax)."""
        return {
            "verdict": self.verdict.value,
            "order": self.order,
            "reason": self.reason,
            "system": self.system.to_json(),
            "matrix": [[_s(x) for x in row] for row in self.first.matrix],
            "first_order": self.first.to_json(),
            "second_order": None if self.certificate is None else self.certificate.to_json(),
            "notes": list(self.notes),
        }

    def _repr_html_(self) -> str:
        """Jupyter: the exact verdict and its order as the headline, then M, lambda, Z, R and any escape path."""
        return _result_html(self)

    def _repr_latex_(self) -> str:
        """Jupyter and LaTeX front ends: the verdict, M and the reduced form R as display math."""
        return _result_latex(self)


# -- escapes ---------------------------------------------------------------------------
def _taylor(phi, system: ConstraintSystem, v, a, order: int) -> tuple[list, object]:
    """Taylor coefficients c_1..c_order of phi(w0 + t v + t^2/2 a), and a function giving the composed function.

    By power series (:func:`~symclosure.order2.constraints.path_series`); where those are not
    defined, by differentiating the composed function.
    """
    sub = {x: as_expr(x0) + _T * as_expr(vj) + _T**2 / 2 * as_expr(aj)
           for x, x0, vj, aj in zip(system.variables, system.at, v, a)}
    series = path_series(phi, system.variables, [as_expr(x) for x in system.at], [as_expr(x) for x in v],
                         [as_expr(x) for x in a], order)
    if series is not None:
        return [tidy(c) for c in series[1:]], lambda: phi.xreplace(sub)
    f = phi.xreplace(sub)
    coeffs, d, fact = [], f, 1
    for k in range(1, order + 1):
        d = sympy.diff(d, _T)
        fact *= k
        coeffs.append(tidy(d.xreplace({_T: 0}) / fact))
    return coeffs, lambda: f


def _path_leading(system: ConstraintSystem, v, a, order: int):
    """Per constraint (k, c_k) with c_k > 0 first nonzero, or (None, 0) when phi_i(w(t)) cancels
    exactly to 0; else the path fails: (None, why), with ``why`` set when it failed only because
    a vanishing up to ``order`` could not be proved identical (not claimed, see the module docstring)."""
    out = []
    for name, phi in zip(system.names, system.functions):
        coeffs, f = _taylor(phi, system, v, a, order)
        first = next(((k + 1, c) for k, c in enumerate(coeffs) if sign(c) != 0), None)
        if first is None:
            if not vanishes_identically(f()):
                path = f"w0 + t {_vec(v)}" + ("" if all(as_expr(x) == 0 for x in a) else f" + t^2/2 {_vec(a)}")
                return None, (f"along {path}, {name} has Taylor coefficients 0 up to order {order} but does not "
                              "cancel exactly to 0, so it is not claimed to vanish identically")
            out.append((None, sympy.Integer(0)))
        elif sign(first[1]) < 0:
            return None, None
        else:
            out.append(first)
    return tuple(out), None


def _curving(system: ConstraintSystem, M, hessians, v):
    """An acceleration a with M_i a + v^T H_i v > 0 on the rows where M_i v = 0, or None.

    The linear system is decided by :func:`symclosure.certify` on the homogenised
    rows ``[M_A | h_A]`` and ``[0 | 1]``: a strict motion (a', s) gives a = a'/s.
    """
    g = system.g
    A = [i for i in range(len(M)) if sign(_dot(M[i], v)) == 0]
    rows = [list(M[i]) + [_quad(hessians[i], v, v)] for i in A] + [[0] * g + [1]]
    try:
        r = certify(sympy.Matrix(rows))
    except InputError:
        return None
    if isinstance(r, Undecided) or r.verdict is not Verdict.NOT_FORM_CLOSED:
        return None
    w = r.certificate.motion
    if w is None or any(x is None for x in w):
        return None
    s = as_expr(w[-1])
    return tuple(tidy(as_expr(x) / s) for x in w[:-1])


def find_escape(system: ConstraintSystem, candidates, *, order: int = SERIES_ORDER, M=None, hessians=None,
                unproved=None):
    """The first candidate direction that gives an exact escape path, or None.

    Each candidate v (a first-order free motion) is tried as a straight line,
    then curved by the acceleration of Rimon and Burdick's second-order escape.
    When a list is given as ``unproved``, the paths rejected only because a
    vanishing constraint did not cancel exactly are described in it.
    """
    M = system.matrix() if M is None else M
    hessians = [system.hessian(i) for i in range(len(system.functions))] if hessians is None else hessians
    zero = tuple(sympy.Integer(0) for _ in range(system.g))
    unproved = [] if unproved is None else unproved
    for v in candidates:
        lead, why = _path_leading(system, v, zero, order)
        if lead is not None:
            return Escape(tuple(v), zero, lead)
        if why:
            unproved.append(why)
        a = _curving(system, M, hessians, v)
        if a is not None:
            lead, why = _path_leading(system, v, a, order)
            if lead is not None:
                return Escape(tuple(v), a, lead)
            if why:
                unproved.append(why)
    return None


# -- weights ---------------------------------------------------------------------------
def _weights(M, E, first: Certification):
    """Candidate weight vectors (over all rows) and whether lambda is unique up to scale."""
    n = len(M)
    ME = [M[i] for i in E]
    left = _nullspace([list(col) for col in zip(*ME)], len(E))  # mu_E^T M_E = 0
    full = lambda mu: tuple(tidy(mu[E.index(i)]) if i in E else sympy.Integer(0) for i in range(n))  # noqa: E731
    if len(left) == 1:
        mu = left[0]
        if sign(mu[0]) < 0:
            mu = tuple(-x for x in mu)
        return [full(_tidy(mu))], True
    cands = []
    if all(as_expr(x).is_Rational for m in left for x in m):
        from symclosure.core import cone

        rows = [[Fraction(int(m[k].p), int(m[k].q)) for m in left] for k in range(len(E))]
        _lin, rays = cone.cone_generators(rows, len(left))
        mus = [tuple(sum((c * as_expr(m[k]) for c, m in zip(map(as_expr, ray), left)), sympy.Integer(0))
                     for k in range(len(E))) for ray in rays]
        if len(mus) > 1:
            cands.append(tuple(sum(col, sympy.Integer(0)) for col in zip(*mus)))
        cands.extend(mus)
    w = first.certificate.weights
    if w is not None and all(x is not None for x in w):
        cands.insert(0, tuple(as_expr(w[i]) for i in E))
    return [full(_tidy(mu)) for mu in cands], False


def _in_cone(M, v) -> bool:
    return all(sign(x) >= 0 for x in _matvec(M, v))


def _candidates(M, first: Certification, Z, T, d):
    """Free motions to try as escape directions: the free cone's generators, then the
    directions of R's non-negative squares mapped back through Z."""
    out = []

    def add(v):
        v = tuple(tidy(as_expr(x)) for x in v)
        if all(sign(x) == 0 for x in v) or not _in_cone(M, v):
            return
        if v not in out:
            out.append(v)

    fc = first.free_cone
    if fc is not None:
        for line in fc.lineality:
            add(line)
            add(tuple(-x for x in line))
        for ray in fc.rays:
            add(ray)
    elif first.certificate.motion is not None and all(x is not None for x in first.certificate.motion):
        add(first.certificate.motion)
    k = len(Z)
    for j in range(k):
        if sign(d[j]) >= 0:
            col = [T[i, j] for i in range(k)]
            v = tuple(sum((as_expr(c) * as_expr(z[m]) for c, z in zip(col, Z)), sympy.Integer(0))
                      for m in range(len(Z[0])))
            add(v)
            add(tuple(-x for x in v))
    for z in Z:
        add(z)
        add(tuple(-x for x in z))
    return out


# -- the test --------------------------------------------------------------------------
def certify_second_order(system: ConstraintSystem, *, order: int = SERIES_ORDER, method: str = "auto"):
    """Decide form closure at order 1, else at order 2, with an exact certificate.

    Parameters
    ----------
    system : ConstraintSystem
        The constraint functions, active at ``system.at``.
    order : int
        Taylor order up to which escape paths are expanded (2 to
        :data:`symclosure.limits.MAX_SERIES_ORDER`).
    method : {"auto", "exact"}
        Passed to :func:`symclosure.certify` for the first-order analysis.

    Returns
    -------
    SecondOrderResult, or :class:`~symclosure.core.certificate.Undecided` when even
    the first-order verdict cannot be proved (transcendental M).

    Raises
    ------
    InputError
        When a constraint function is not proved smooth near :math:`w_0`
        (:func:`~symclosure.order2.constraints.check_smooth`): its derivatives would mean nothing.
    LimitError
        When ``order`` exceeds :data:`symclosure.limits.MAX_SERIES_ORDER`.
    """
    if isinstance(order, bool) or not isinstance(order, int) or order < 2:
        raise InputError(f"--series-order {clip(order)}: the escape expansion needs an integer order >= 2")
    if order > limits.MAX_SERIES_ORDER:
        raise LimitError(f"--series-order {order:,}: escape paths are expanded up to order "
                         f"{limits.MAX_SERIES_ORDER} at most (limit symclosure.limits.MAX_SERIES_ORDER)")
    check_smooth(system, system.name or "constraint system")
    M = system.matrix()
    first = certify(sympy.Matrix(M), columns=system.columns, rows=system.names, method=method)
    if isinstance(first, Undecided):
        return first
    if first.verdict is not Verdict.UNDETERMINED:
        return SecondOrderResult(first.verdict, 1, first, system,
                                 reason=f"first order decides (eq. {36 if first.verdict is Verdict.NOT_FORM_CLOSED else 37})")
    try:
        return _second_order(system, M, first, order)
    except SignUndecidable as exc:
        return SecondOrderResult(Verdict.UNDETERMINED, 2, first, system,
                                 reason=f"a sign could not be proved exactly: {exc}")


def _second_order(system, M, first, order):
    g = system.g
    E = list(first.equality_rows)
    Z = _nullspace([M[i] for i in E], g)
    hessians = [system.hessian(i) for i in range(len(M))]
    cands, unique = _weights(M, E, first)
    best = None
    for lam in cands:
        Q = sympy.zeros(g, g)
        for i, li in enumerate(lam):
            if as_expr(li) != 0:
                Q += as_expr(li) * hessians[i]
        Q = Q.applyfunc(tidy)
        Zm = sympy.Matrix([list(z) for z in Z]).T
        R = (Zm.T * Q * Zm).applyfunc(tidy)
        minors = leading_minors(R)
        signs = tuple(sign(x) for x in minors)
        nd = all(s == (-1) ** (k + 1) for k, s in enumerate(signs))
        data = (lam, Q, R, minors, signs)
        if best is None or nd:
            best = data
        if nd:
            break
    lam, Q, R, minors, signs = best
    p, z0, m, T, d = inertia(R)
    cert = dict(weights=lam, weights_unique=unique, basis=tuple(Z), form=tuple(map(tuple, Q.tolist())),
                reduced_form=tuple(map(tuple, R.tolist())), minors=minors, minor_signs=signs, inertia=(p, z0, m))
    k = len(Z)
    if m == k:
        return SecondOrderResult(
            Verdict.FORM_CLOSED, 2, first, system, SecondOrderCertificate(**cert),
            reason=f"the reduced second-order form Z^T (sum lambda_i Hess phi_i) Z is negative definite on the "
                   f"{k}-dimensional span of the free motions (Sylvester: leading minors alternate in sign)",
        )
    unproved: list[str] = []
    escape = find_escape(system, _candidates(M, first, Z, T, d), order=order, M=M, hessians=hessians,
                         unproved=unproved)
    if escape is not None:
        how = "a straight line" if escape.straight else "a parabola (second-order escape)"
        zeros = sum(1 for kk, _ in escape.leading if kk is None)
        return SecondOrderResult(
            Verdict.NOT_FORM_CLOSED, 2, first, system, SecondOrderCertificate(**cert, escape=escape),
            reason=f"exact escape along {how}: every constraint's first nonzero Taylor coefficient is positive"
                   + (f" ({zeros} vanish identically)" if zeros else ""),
        )
    if not unique:
        why = (f"the weights lambda are not unique ({len(cands)} candidates tested); none gives a negative "
               "definite reduced form, and no tested direction escapes")
    elif p > 0:
        why = ("the reduced form is positive along some direction of the span of the free motions, "
               "but no such direction inside the free cone gave an escape (the free cone is not a subspace)")
    else:
        why = (f"the reduced form is negative semidefinite with {z0} null direction(s): second order cannot "
               f"decide, and no null direction is an exact escape up to order {order}; higher order is needed")
    if unproved:
        why += "; " + unproved[0] + (f" ({len(unproved) - 1} more such path(s))" if len(unproved) > 1 else "")
    return SecondOrderResult(Verdict.UNDETERMINED, 2, first, system, SecondOrderCertificate(**cert), reason=why)


# -- reports and CLI -------------------------------------------------------------------
def _result_html(r: SecondOrderResult) -> str:
    import html

    from symclosure.core.display import VERDICT_MEANING, clip_text, matrix_html

    e = lambda x: html.escape(str(x), quote=True)  # noqa: E731
    v = r.verdict.value
    colour = {"form-closed": "#1a7f37", "not-form-closed": "#b42318"}.get(v, "#9a6700")
    s = r.system
    out = ['<div class="symclosure-result">',
           f'<p style="font-size:1.15em;margin:2px 0"><strong style="color:{colour}">{e(v)}</strong> '
           f"(order {r.order}, exact)</p>",
           f'<p style="margin:2px 0">{e(clip_text(r.reason, 2000))}</p>',
           f'<p style="margin:2px 0;color:#555">{e(s.name) + ": " if s.name else ""}w = ({e(", ".join(s.columns))}) '
           f"at w0 = {e(clip_text(_vec(s.at), 400))}; first order (eq. 36-38): {e(r.first.verdict.value)} — "
           f"{e(VERDICT_MEANING.get(r.first.verdict.value, ''))}</p>"]
    c = r.certificate
    out.append(matrix_html(r.first.matrix, s.columns, s.names, right=None if c is None else c.weights,
                           right_name="λ (weights)", mark_rows=r.first.equality_rows))
    if c is not None:
        items = [f"λ = {e(clip_text(_vec(c.weights), 400))} ≥ 0, λ<sup>T</sup> M = 0"
                 + ("" if c.weights_unique else " (weights not unique)")]
        items += [f"free-motion basis z = {e(clip_text(_vec(z), 400))}" for z in c.basis]
        items.append("reduced form R = Z<sup>T</sup> (Σ λ<sub>i</sub> ∇²φ<sub>i</sub>) Z:"
                     + matrix_html(c.reduced_form, [f"z_{j + 1}" for j in range(len(c.reduced_form))],
                                   [f"z_{j + 1}" for j in range(len(c.reduced_form))]))
        items.append(f"leading minors {e(clip_text(_vec(c.minors), 400))}, signs "
                     f"({', '.join(_SIGN[x] for x in c.minor_signs)}); inertia (+, 0, −) = {c.inertia}")
        if c.escape is not None:
            esc = c.escape
            path = f"w(t) = w0 + t {_vec(esc.direction)}" + ("" if esc.straight else f" + t²/2 {_vec(esc.acceleration)}")
            lead = ", ".join(f"{name}: " + ("≡ 0" if k is None else f"{_s(coef)} t^{k}")
                             for name, (k, coef) in zip(s.names, esc.leading))
            items.append(f"escape path {e(clip_text(path, 400))}, t ≥ 0; leading terms {e(clip_text(lead, 1000))}")
        out.append('<ul style="margin:2px 0">' + "".join(f"<li>{x}</li>" for x in items) + "</ul>")
    return "".join(out) + "</div>"


def _result_latex(r: SecondOrderResult) -> str:
    from symclosure.core.display import matrix_latex, tex_text

    parts = [tex_text(f"{r.verdict.value} (order {r.order}):") + r"\quad M = " + matrix_latex(r.first.matrix)]
    if r.certificate is not None:
        parts.append(r"R = Z^{T} Q Z = " + matrix_latex(r.certificate.reduced_form))
    return "$$" + r",\quad ".join(parts) + "$$"


def _vec(v) -> str:
    return "[" + ", ".join(_s(x) for x in v) + "]"


_SIGN = {1: "+", 0: "0", -1: "-"}


def second_order_summary(result: SecondOrderResult, title: str = "") -> str:
    """The readable report printed by ``symclosure certify FILE.toml`` for a constraint system."""
    s = result.system
    out = [title] if title else []
    out.append(f"verdict: {result.verdict.value} (order {result.order})")
    out.append(f"  {result.reason}")
    out.append(f"w = ({', '.join(s.columns)}) at w0 = {_vec(s.at)}; {len(s.functions)} unilateral constraints")
    out.append(f"first order (eq. 36-38): {result.first.verdict.value}")
    c = result.certificate
    if c is None:
        return "\n".join(out)
    eq = ", ".join(s.names[i] for i in result.first.equality_rows)
    out.append(f"  equality rows E: {eq}")
    out.append(f"second order{' (weights unique up to scale)' if c.weights_unique else ' (weights NOT unique)'}:")
    out.append(f"  lambda = {_vec(c.weights)}   >= 0, lambda^T M = 0")
    for z in c.basis:
        out.append(f"  free-motion basis z = {_vec(z)}")
    R = c.reduced_form
    if len(R) == 1:
        out.append(f"  reduced form R = Z^T Q Z = [{_s(R[0][0])}] (1 x 1)")
    else:
        out.append(f"  reduced form R = Z^T Q Z ({len(R)} x {len(R)}), by rows:")
        out += [f"    {_vec(row)}" for row in R]
    out.append(f"  leading minors {_vec(c.minors)}, signs ({', '.join(_SIGN[x] for x in c.minor_signs)}); "
               f"inertia (+, 0, -) = {c.inertia}")
    if c.escape is not None:
        e = c.escape
        out.append(f"  escape path w(t) = w0 + t {_vec(e.direction)}"
                   + ("" if e.straight else f" + t^2/2 {_vec(e.acceleration)}") + ", t >= 0:")
        for name, (k, coef) in zip(s.names, e.leading):
            out.append(f"    {name}: " + ("identically 0" if k is None else f"{_s(coef)} t^{k} + ..."))
    return "\n".join(out)


def system_at(path, assignments) -> ConstraintSystem:
    """Load a system file and move it to ``--at`` assignments (``["u_x=1/2", ...]``)."""
    from symclosure.model.modelfile import parse_assignments

    system = load_system(path)
    values = parse_assignments(assignments, f"{path}: --at")
    if not values:
        return system
    unknown = sorted(set(values) - set(system.columns))
    if unknown:
        raise InputError(f"{path}: --at: unknown variable {clip(unknown[0])}; expected one of "
                         f"{', '.join(system.columns)}")
    moved = system.moved([values.get(c, x) for c, x in zip(system.columns, system.at)], f"{path}: --at")
    from symclosure.order2.constraints import check_active

    check_active(moved, f"{path} --at")
    return moved


def second_order_command(args) -> int:
    """Run ``symclosure certify FILE.toml`` on a constraint system; exit status 0 whatever the verdict.

    ``args`` (from the CLI's ``certify`` parser) has ``file``, ``at`` (list of
    ``NAME=VALUE``), ``json``, ``order`` (the ``--series-order``), ``heuristic``
    and ``step``.
    """
    import json

    from symclosure.order2.constraints import positive_step

    step = args.step
    if step is not None:  # refused before any work, naming the file (the §V step applies with --heuristic only)
        if not getattr(args, "heuristic", False):
            raise InputError(f"{args.file}: --step is the step of the §V neighbour study: give it with --heuristic")
        step = positive_step(step, f"{args.file}: --step")
    system = system_at(args.file, args.at)
    result = certify_second_order(system, order=args.order)
    heuristic = None
    if getattr(args, "heuristic", False) and not isinstance(result, Undecided):
        from symclosure.order2.neighbours import neighbour_study

        heuristic = neighbour_study(system, step=step)
    if args.json:
        out = result.to_json()
        if heuristic is not None:
            from symclosure.order2.neighbours import disagreement, heuristic_verdict

            out["heuristic"] = heuristic.to_json()
            why = disagreement(heuristic, result)
            out["heuristic"]["agrees_with_exact"] = (None if heuristic_verdict(heuristic) is None
                                                     or result.verdict is Verdict.UNDETERMINED else why is None)
            out["heuristic"]["disagreement"] = why
        print(json.dumps(out, indent=2))
        return 0
    if isinstance(result, Undecided):
        from symclosure.report import undecided_summary

        print(undecided_summary(result, args.file))
        return 0
    title = f"{args.file}" + (f": {system.name}" if system.name else "")
    print(second_order_summary(result, title))
    if heuristic is not None:
        from symclosure.order2.neighbours import heuristic_summary

        print(heuristic_summary(heuristic, result))
    return 0
