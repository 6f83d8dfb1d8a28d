"""The independent checker of order-2 reports (:mod:`symclosure.order2.second_order`).

It shares no code with the solver (nor with :mod:`symclosure.exact.sign`).
From the report alone (the constraint functions are written into it as text)
it re-derives, with sympy, the gradients M and the Hessians at :math:`w_0`,
and re-proves every claim with its own exact sign test: a zero is proved by
the minimal polynomial of an algebraic number (``z``) or by exact
cancellation (:func:`_cancels`: polynomial arithmetic over the
non-polynomial sub-expressions and their true relations, never
``sympy.simplify``); a sign by mpmath interval arithmetic at increasing
precision. Claims:

* every :math:`\\varphi_i(w_0) = 0`;
* the first-order part, by the core's independent checkers
  (:mod:`symclosure.verify.rational`, :mod:`symclosure.verify.irrational`);
* order 2: :math:`\\lambda \\ge 0`, :math:`\\lambda \\ne 0`, :math:`\\lambda^T M = 0`;
  the basis Z satisfies :math:`M_S Z = 0` on the support S of
  :math:`\\lambda` and has ``g - rank M_S`` independent columns (so it spans
  :math:`\\ker M_S`, which holds every first-order free motion); the reduced
  form :math:`Z^T (\\sum \\lambda_i \\nabla^2\\varphi_i) Z` and its leading
  principal minors are as reported, with the reported signs;
* ``form-closed``: the signs alternate, :math:`(-1)^k D_k > 0` (negative definite);
* ``not-form-closed``: along the escape path
  :math:`w_0 + t v + \\tfrac{t^2}{2} a` (v nonzero), every constraint's Taylor
  coefficients below the reported order vanish and the reported one is
  positive, or the composed function cancels exactly to 0 (``identically_zero``;
  a function that is 0 but does not cancel exactly is refused).

Every malformed field makes the check fail with a problem naming it (never
an exception). On the command line: ``symclosure check REPORT.json --system
FILE.toml`` (:mod:`symclosure.cli.check`).

>>> report = {"verdict": "form-closed", "order": 2,
...   "system": {"variables": ["x", "y"], "at": ["0", "0"],
...              "constraints": [{"name": "a", "phi": "y - x**2"}, {"name": "b", "phi": "-y - x**2"}]},
...   "first_order": None,
...   "second_order": {"weights": ["1", "1"], "basis": [["1", "0"]], "reduced_form": [["-4"]],
...                    "minors": ["-4"], "minor_signs": [-1], "escape": None}}
>>> r = check_second_order_report(report, first_order=False)
>>> r.ok, r.problems
(True, ())
>>> report["second_order"]["weights"] = ["1", "2"]
>>> check_second_order_report(report, first_order=False).problems[0]
'weights^T M is not zero (column y: -1)'
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import mpmath
import sympy
from sympy.parsing.sympy_parser import (
    auto_number,
    convert_xor,
    parse_expr,
    rationalize,
)
from sympy.polys.polyerrors import NotAlgebraic, PolynomialError

__all__ = ["SecondOrderCheck", "check_second_order_report"]


@dataclass(frozen=True)
class SecondOrderCheck:
    """Outcome: ``ok``, the ``problems`` found and the claims ``checked``."""

    ok: bool
    problems: tuple[str, ...]
    checked: tuple[str, ...]


class _Fail(Exception):
    pass


_FUNCS = {"sqrt": sympy.sqrt, "sin": sympy.sin, "cos": sympy.cos, "tan": sympy.tan, "exp": sympy.exp,
          "log": sympy.log, "atan": sympy.atan, "asin": sympy.asin, "acos": sympy.acos, "pi": sympy.pi,
          "E": sympy.E, "Rational": sympy.Rational, "Integer": sympy.Integer, "Float": sympy.Float}
_CHARS = re.compile(r"[0-9A-Za-z_+\-*/^().,\s]*")
_MAX_POWER = 10_000  # exponents beyond this are refused, never expanded


def _parse(text, names: dict, what: str) -> sympy.Expr:
    if not isinstance(text, str) or not _CHARS.fullmatch(text) or "__" in text:
        raise _Fail(f"{what}: {text!r} is not an exact expression")
    for ident in re.findall(r"[A-Za-z_][A-Za-z_0-9]*", text):
        if ident not in names and ident not in _FUNCS:
            raise _Fail(f"{what}: unknown name {ident!r}")
    for exponent in re.findall(r"(?:\d+(?:\.\d*)?|\.\d+)[eE]([+-]?\d+)", text):
        if abs(int(exponent)) > _MAX_POWER:
            raise _Fail(f"{what}: {text!r} has a decimal exponent beyond {_MAX_POWER}")
    options = dict(transformations=(auto_number, convert_xor, rationalize))
    try:
        # A power such as 9**9**9**9 is refused before anything tries to expand it.
        raw = parse_expr(text, local_dict={**_FUNCS, **names}, evaluate=False, **options,
                         global_dict={"__builtins__": {}, "Add": sympy.Add, "Mul": sympy.Mul, "Pow": sympy.Pow})
        for node in sympy.preorder_traversal(raw):
            if isinstance(node, sympy.Pow) and node.exp.is_number and sympy.N(abs(node.exp), 5) > _MAX_POWER:
                raise _Fail(f"{what}: {text!r} raises to a power beyond {_MAX_POWER}")
        e = parse_expr(text, local_dict={**_FUNCS, **names}, global_dict={"__builtins__": {}},
                       evaluate=True, **options)
    except _Fail:
        raise
    except Exception as exc:  # noqa: BLE001 - any parse failure is a problem of the report
        raise _Fail(f"{what}: cannot read {text!r} ({exc})") from None
    if e.has(sympy.Float):
        raise _Fail(f"{what}: {text!r} holds a float")
    return e


# -- an exact sign, independent of symclosure.exact.sign ---------------------------------
def _iv(e):
    """An mpmath interval that contains the real number e."""
    iv = mpmath.iv
    if e.is_Integer:
        return iv.mpf(int(e))
    if e.is_Rational:
        return iv.mpf(int(e.p)) / iv.mpf(int(e.q))
    if e is sympy.pi:
        return iv.pi
    if e is sympy.E:
        return iv.e
    if e.is_Add:
        out = iv.mpf(0)
        for a in e.args:
            out += _iv(a)
        return out
    if e.is_Mul:
        out = iv.mpf(1)
        for a in e.args:
            out *= _iv(a)
        return out
    if e.is_Pow:
        b, x = e.args
        bi = _iv(b)
        if x.is_Integer:
            n = int(x)
            return bi**n if n >= 0 else 1 / bi ** (-n)
        if x == sympy.Rational(1, 2):
            return iv.sqrt(bi)
        if x == sympy.Rational(-1, 2):
            return 1 / iv.sqrt(bi)
        return iv.exp(_iv(x) * iv.log(bi))
    fns = {sympy.sin: iv.sin, sympy.cos: iv.cos, sympy.tan: iv.tan, sympy.exp: iv.exp, sympy.log: iv.log,
           sympy.atan: iv.atan}
    if type(e) in fns:
        return fns[type(e)](_iv(e.args[0]))
    raise _Fail(f"cannot enclose {e} in an interval")


def _cancels(e) -> bool:
    """Whether e is 0 by exact cancellation (False: not proved).

    Each sub-expression that is not a sum, a product or an integer power
    becomes a fresh symbol; the numerator of the resulting rational function
    is reduced modulo the true relations among those symbols (``r**q = A**p``
    for ``r = A**(p/q)``, ``p > 0``; ``s**2 + c**2 = 1`` for ``sin(u)``,
    ``cos(u)``). Their leading terms (lex, outer symbols first) are powers
    of distinct symbols, so they form a Groebner basis and remainder 0
    proves ideal membership: e = 0 wherever it is defined.

    >>> t = sympy.Symbol("t")
    >>> _cancels(sympy.cos(t)**2 + sympy.sin(t)**2 - 1), _cancels(sympy.sin(t) - t)
    (True, False)
    """
    e = sympy.sympify(e)
    if e == 0:
        return True
    table: dict = {}
    order: list = []
    rels: list = []

    def walk(x):
        if x.is_Rational or x.is_Symbol:
            return x
        if x.is_Add:
            return sympy.Add(*map(walk, x.args))
        if x.is_Mul:
            return sympy.Mul(*map(walk, x.args))
        if x.is_Pow and x.exp.is_Integer:
            return walk(x.base) ** x.exp
        if x.is_Pow and x.exp.is_Rational and x.exp < 0:
            return 1 / walk(sympy.Pow(x.base, -x.exp))
        if x not in table:
            args = [walk(a) for a in x.args]
            y = sympy.Dummy("y")
            table[x] = y
            order.append(y)
            if x.is_Pow and x.exp.is_Rational:
                rels.append(y ** x.exp.q - args[0] ** x.exp.p)
            elif isinstance(x, (sympy.sin, sympy.cos)):
                other = (sympy.cos if isinstance(x, sympy.sin) else sympy.sin)(x.args[0])
                if other in table:
                    rels.append(y**2 + table[other] ** 2 - 1)
        return table[x]

    num = sympy.expand(sympy.numer(sympy.together(walk(e))))
    if num == 0:
        return True
    if not rels:
        return False
    gens = order[::-1] + sorted(e.free_symbols, key=str)
    try:
        return sympy.expand(sympy.reduced(num, rels, *gens, order="lex")[1]) == 0
    except PolynomialError:  # pragma: no cover - a polynomial in gens by construction
        return False


def _sign(e, what: str) -> int:
    e = sympy.sympify(e)
    if e.free_symbols:
        raise _Fail(f"{what}: {e} is not a number")
    if e.is_Rational:
        return 1 if e > 0 else (-1 if e < 0 else 0)
    try:
        if sympy.minimal_polynomial(e, sympy.Symbol("z")) == sympy.Symbol("z"):
            return 0
        algebraic = True
    except (NotAlgebraic, NotImplementedError, PolynomialError):
        algebraic = False
        if _cancels(e):
            return 0
    for dps in (30, 60, 120, 240, 480, 960):
        with mpmath.workdps(dps):
            try:
                x = _iv(e)
            except (ValueError, ZeroDivisionError, TypeError, OverflowError):
                continue
            if x.a > 0:
                return 1
            if x.b < 0:
                return -1
    raise _Fail(f"{what}: the sign of {e} could not be proved"
                + ("" if algebraic else " (transcendental, not shown to be 0)"))


def _zero(e, what: str) -> bool:
    return _sign(e, what) == 0


def _rank(rows, what: str) -> int:
    A = [list(r) for r in rows]
    if not A:
        return 0
    r, ncols = 0, len(A[0])
    for c in range(ncols):
        piv = next((i for i in range(r, len(A)) if not _zero(A[i][c], what)), None)
        if piv is None:
            continue
        A[r], A[piv] = A[piv], A[r]
        for i in range(r + 1, len(A)):
            f = A[i][c] / A[r][c]
            A[i] = [sympy.expand(a - f * b) for a, b in zip(A[i], A[r])]
        r += 1
    return r


def _list(obj, what, length=None):
    if not isinstance(obj, list):
        raise _Fail(f"{what} is missing or not a list")
    if length is not None and len(obj) != length:
        raise _Fail(f"{what} has {len(obj)} entries; expected {length}")
    return obj


def _check(report: dict, first_order: bool, checked: list):
    if not isinstance(report, dict):
        raise _Fail("the report is not a JSON object")
    sysj = report.get("system")
    if not isinstance(sysj, dict):
        raise _Fail("the report's 'system' (the constraint functions) is missing or not an object")
    names = _list(sysj.get("variables"), "system.variables")
    if not names:
        raise _Fail("system.variables is empty")
    for j, v in enumerate(names):
        if not isinstance(v, str) or not v.isidentifier() or v in _FUNCS or v.startswith("_"):
            raise _Fail(f"system.variables[{j}] = {v!r} is not a variable name")
    if len(set(names)) != len(names):
        raise _Fail("system.variables has a repeated name")
    syms = {v: sympy.Symbol(v, real=True) for v in names}
    X = [syms[v] for v in names]
    g = len(X)
    cons = _list(sysj.get("constraints"), "system.constraints")
    if not cons:
        raise _Fail("system.constraints is empty")
    for i, c in enumerate(cons):
        if not isinstance(c, dict):
            raise _Fail(f"system.constraints[{i}] is not an object with 'name' and 'phi'")
    rows = [str(c.get("name", i)) for i, c in enumerate(cons)]
    phis = [_parse(c.get("phi"), syms, f"system.constraints[{i}].phi") for i, c in enumerate(cons)]
    w0 = [_parse(str(x), {}, f"system.at[{j}]") for j, x in enumerate(_list(sysj.get("at"), "system.at", g))]
    at = dict(zip(X, w0))
    n = len(phis)
    for name, phi in zip(rows, phis):
        if not _zero(phi.xreplace(at), f"phi {name} at w0"):
            raise _Fail(f"constraint {name} is not active at w0 (phi(w0) = {phi.xreplace(at)})")
    checked.append(f"every constraint is active at w0 ({n} constraints, g = {g})")
    grads = [[sympy.diff(phi, x) for x in X] for phi in phis]
    M = [[sympy.expand(d.xreplace(at)) for d in row] for row in grads]
    H = [sympy.Matrix(g, g, lambda a, b: sympy.diff(grads[i][a], X[b]).xreplace(at)) for i in range(n)]

    fo = report.get("first_order")
    if fo is not None and not isinstance(fo, dict):
        raise _Fail("first_order is not an object (the first-order certificate)")
    if first_order and fo is not None:
        _first(M, fo, checked)

    order = report.get("order")
    verdict = report.get("verdict")
    if verdict not in ("form-closed", "not-form-closed", "undetermined"):
        raise _Fail(f"unknown verdict {verdict!r}; expected form-closed, not-form-closed or undetermined")
    if type(order) is not int or order not in (1, 2):
        raise _Fail(f"order is {order!r}; expected 1 or 2")
    if order == 1:
        if fo is None or fo.get("verdict") != verdict:
            got = None if fo is None else fo.get("verdict")
            raise _Fail(f"order 1 but the first-order verdict is {got!r}, not {verdict!r}")
        return
    if fo is not None and fo.get("verdict") != "undetermined":
        raise _Fail(f"order 2 is reached only when first order is undetermined, not {fo.get('verdict')!r}")
    so = report.get("second_order")
    if not isinstance(so, dict):
        raise _Fail("order 2 without a 'second_order' certificate")
    lam = [_parse(str(x), {}, f"weights[{i}]") for i, x in enumerate(_list(so.get("weights"), "weights", n))]
    signs = [_sign(x, f"weights[{i}]") for i, x in enumerate(lam)]
    if any(s < 0 for s in signs) or not any(s > 0 for s in signs):
        raise _Fail("weights must be >= 0 and not all zero")
    for j in range(g):
        s = sympy.expand(sum(lam[i] * M[i][j] for i in range(n)))
        if not _zero(s, f"(weights^T M)[{names[j]}]"):
            raise _Fail(f"weights^T M is not zero (column {names[j]}: {s})")
    checked.append("weights >= 0, nonzero, weights^T M = 0: no strict first-order motion (Gordan)")
    S = [i for i in range(n) if signs[i] > 0]
    Z = [[_parse(str(x), {}, f"basis[{k}][{j}]") for j, x in enumerate(_list(z, f"basis[{k}]", g))]
         for k, z in enumerate(_list(so.get("basis"), "basis"))]
    for k, z in enumerate(Z):
        for i in S:
            if not _zero(sympy.expand(sum(M[i][j] * z[j] for j in range(g))), f"M z[{k}]"):
                raise _Fail(f"basis vector {k} is not in the kernel of the weighted rows (row {rows[i]})")
    r = _rank([M[i] for i in S], "rank M_S")
    if len(Z) != g - r or _rank(Z, "rank Z") != len(Z):
        raise _Fail(f"basis has {len(Z)} vectors (rank {_rank(Z, 'rank Z')}); ker M_S has dimension {g - r}")
    checked.append(f"basis Z spans ker M_S (dimension {g - r}), which holds every first-order free motion")
    Q = sympy.zeros(g, g)
    for i in S:
        Q += lam[i] * H[i]
    Zm = sympy.Matrix(Z).T if Z else sympy.zeros(g, 0)
    R = (Zm.T * Q * Zm).applyfunc(sympy.expand)
    k = len(Z)
    rep = _list(so.get("reduced_form"), "reduced_form", k)
    for a in range(k):
        row = _list(rep[a], f"reduced_form[{a}]", k)
        for b in range(k):
            if not _zero(R[a, b] - _parse(str(row[b]), {}, f"reduced_form[{a}][{b}]"), f"reduced_form[{a}][{b}]"):
                raise _Fail(f"reduced_form[{a}][{b}] is not Z^T (sum weights Hess phi) Z = {R[a, b]}")
    minors = [R[:m, :m].det() for m in range(1, k + 1)]
    claimed = _list(so.get("minor_signs"), "minor_signs", k)
    got = [_sign(x, f"minor {m + 1}") for m, x in enumerate(minors)]
    if list(claimed) != got:
        raise _Fail(f"leading principal minors have signs {got}, not {list(claimed)}")
    for m, x in enumerate(_list(so.get("minors"), "minors", k)):
        if not _zero(minors[m] - _parse(str(x), {}, f"minors[{m}]"), f"minors[{m}]"):
            raise _Fail(f"minor {m + 1} is {minors[m]}, not {x}")
    checked.append(f"reduced form and its leading principal minors recomputed (signs {got})")
    if verdict == "form-closed":
        if k == 0 or any(s != (-1) ** (m + 1) for m, s in enumerate(got)):
            raise _Fail("form-closed needs a negative definite reduced form: (-1)^k D_k > 0 for every k")
        checked.append("form-closed at order 2: the reduced form is negative definite (Sylvester)")
    elif verdict == "not-form-closed":
        _escape(so.get("escape"), phis, X, w0, rows, checked)


def _escape(esc, phis, X, w0, rows, checked):
    if not isinstance(esc, dict):
        raise _Fail("not-form-closed at order 2 needs an 'escape' path")
    g = len(X)
    v = [_parse(str(x), {}, f"escape.direction[{j}]") for j, x in enumerate(_list(esc.get("direction"), "escape.direction", g))]
    a = [_parse(str(x), {}, f"escape.acceleration[{j}]")
         for j, x in enumerate(_list(esc.get("acceleration"), "escape.acceleration", g))]
    if all(_zero(x, "direction") for x in v):
        raise _Fail("the escape direction is zero")
    lead = _list(esc.get("leading"), "escape.leading", len(phis))
    t = sympy.Symbol("t", real=True)
    sub = {x: x0 + t * vj + t**2 / 2 * aj for x, x0, vj, aj in zip(X, w0, v, a)}
    for i, (phi, claim) in enumerate(zip(phis, lead)):
        f = phi.xreplace(sub)
        if not isinstance(claim, dict):
            raise _Fail(f"escape.leading[{i}] is not an object")
        zero = claim.get("identically_zero", False)
        if not isinstance(zero, bool):
            raise _Fail(f"escape.leading[{i}].identically_zero must be true or false, not {zero!r}")
        if zero:
            if not _cancels(f):
                raise _Fail(f"{rows[i]}: phi along the path is not identically 0 by exact cancellation ({f})")
            continue
        k = claim.get("order")
        if not isinstance(k, int) or isinstance(k, bool) or k < 1:
            raise _Fail(f"escape.leading[{i}].order must be a positive integer")
        d, fact = f, 1
        for m in range(1, k + 1):
            d = sympy.diff(d, t)
            fact *= m
            c = d.xreplace({t: 0}) / fact
            s = _sign(c, f"{rows[i]}: Taylor coefficient {m}")
            if m < k and s != 0:
                raise _Fail(f"{rows[i]}: Taylor coefficient {m} along the path is {c}, not 0")
            if m == k and s <= 0:
                raise _Fail(f"{rows[i]}: leading Taylor coefficient {m} is {c}, not positive")
    checked.append("escape path: every phi_i(w(t)) has a positive leading Taylor coefficient or is identically 0")


def _first(M, fo, checked):
    from symclosure.verify.rational import check_report  # the core's independent first-order checkers

    strings = [[sympy.sstr(x) for x in row] for row in M]
    if all(x.is_Rational for row in M for x in row):
        res = check_report(strings, fo)
    else:
        from symclosure.verify.irrational import check_irrational_report

        res = check_irrational_report(strings, fo)
    if not res.ok:
        raise _Fail("first-order certificate: " + "; ".join(res.problems))
    checked.append(f"first-order certificate ({fo.get('verdict')}) verified on M recomputed from the functions")


def check_second_order_report(report: dict, system_text=None, *, first_order: bool = True) -> SecondOrderCheck:
    """Re-verify a report of :func:`symclosure.order2.second_order.certify_second_order` (its ``to_json()``).

    Parameters
    ----------
    report : dict
        The JSON report (exact numbers as strings).
    system_text : dict, optional
        The ``to_json()`` of the constraint system the report should be about
        (e.g. re-read from its file); the functions and w0 must match.
    first_order : bool
        Also re-verify the first-order certificate (default).
    """
    checked: list[str] = []
    try:
        if system_text is not None:
            got = report.get("system") if isinstance(report, dict) else None
            if not isinstance(got, dict):
                raise _Fail("the report's 'system' is missing or not an object")
            for key in ("variables", "constraints", "at"):
                if got.get(key) != system_text.get(key):
                    raise _Fail(f"the report's system.{key} differs from the given system")
            checked.append("the report is about the given constraint system")
        _check(report, first_order, checked)
    except _Fail as exc:
        return SecondOrderCheck(False, (str(exc),), tuple(checked))
    except RecursionError:
        return SecondOrderCheck(False, ("the report holds an expression too deeply nested to check",), tuple(checked))
    except Exception as exc:  # noqa: BLE001 - a malformed report fails its check, never a traceback
        stage = checked[-1] if checked else "the start"
        return SecondOrderCheck(False, (f"malformed report: {type(exc).__name__}: {exc} (after {stage})",),
                                tuple(checked))
    return SecondOrderCheck(True, (), tuple(checked))
