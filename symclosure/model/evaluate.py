r"""Compile a symbolic matrix once into an exact evaluator over configurations.

Every angle :math:`a` of the configuration enters through :math:`\cos a` and
:math:`\sin a` only (sums are expanded once, at compile time), so the entries
become expressions in plain variables: the cosines and sines of the angles and
the other coordinates (prismatic joints, object position). They are printed
once into Python source whose numbers are exact:

* the *rational* evaluator runs on FLINT's ``fmpq`` (GMP rationals, about 7 times
  faster than :class:`fractions.Fraction`; the result is returned as Fractions); a
  square root is taken only if it is exact, any other function makes it give way to
* the *symbolic* evaluator, the same source run on sympy numbers (for
  irrational configurations such as 30 degrees); only this fallback calls
  sympy's simplification, entry by entry.

No float is ever involved and sympy never re-simplifies on the rational path.

>>> import sympy
>>> a, x = sympy.symbols("a x", real=True)
>>> ev = CompiledMatrix(sympy.Matrix([[sympy.cos(a) * x, sympy.sqrt(x)]]), angles=[a], others=[x])
>>> from symclosure.model.quantities import angle
>>> ev.rational({a: angle("tan_half:1/2"), x: 4})
((Fraction(12, 5), Fraction(2, 1)),)
>>> ev.exact({a: angle("30 deg"), x: 3})
Matrix([[3*sqrt(3)/2, sqrt(3)]])
"""

from __future__ import annotations

import math
from fractions import Fraction

import sympy
from flint import fmpq

from symclosure.exact.sign import tidy
from symclosure.errors import FloatInputError, InputError
from symclosure.model.quantities import Angle, cos_sin

__all__ = ["CompiledMatrix"]


class _Irrational(Exception):
    """The rational evaluator met a value that is not rational."""


class _NotCompilable(Exception):
    pass


_FUNCTIONS = {
    sympy.sin: "sin", sympy.cos: "cos", sympy.tan: "tan", sympy.atan: "atan", sympy.asin: "asin",
    sympy.acos: "acos", sympy.atan2: "atan2", sympy.exp: "exp", sympy.log: "log", sympy.Abs: "Abs",
}


def _rational_sqrt(x: fmpq) -> fmpq:
    if x < 0:
        raise _Irrational
    p, q = int(x.p), int(x.q)
    n, d = math.isqrt(p), math.isqrt(q)
    if n * n == p and d * d == q:
        return fmpq(n, d)
    raise _Irrational


def _rational_pow(b: fmpq, p: int, q: int) -> fmpq:
    if q == 1:
        return b**p
    if q == 2:
        return _rational_sqrt(b) ** p
    raise _Irrational


def _no_function(name, *args):
    raise _Irrational


_RATIONAL_NS = {"_Q": fmpq, "_pow": _rational_pow, "_fn": _no_function, "_pi": lambda: _raise()}


def _as_fraction(v) -> Fraction:
    """An entry of the rational evaluator (an fmpq, reduced) as a Fraction."""
    return Fraction(int(v.p), int(v.q)) if isinstance(v, fmpq) else Fraction(v)


def _raise():
    raise _Irrational


_SYMBOLIC_NS = {
    "_Q": sympy.Rational,
    "_pow": lambda b, p, q: sympy.Pow(b, sympy.Rational(p, q)),
    "_fn": lambda name, *args: getattr(sympy, name)(*args),
    "_pi": lambda: sympy.pi,
}


def _code(e, names) -> str:
    if e in names:
        return names[e]
    if e.is_Integer:
        return f"_Q({int(e)})"
    if e.is_Rational:
        return f"_Q({e.p}, {e.q})"
    if e is sympy.pi:
        return "_pi()"
    if e.is_Add:
        return "(" + " + ".join(_code(a, names) for a in e.args) + ")"
    if e.is_Mul:
        return "(" + " * ".join(_code(a, names) for a in e.args) + ")"
    if e.is_Pow:
        b, x = e.args
        if x.is_Integer:
            return f"({_code(b, names)})**({int(x)})"
        if x.is_Rational:
            return f"_pow({_code(b, names)}, {x.p}, {x.q})"
        raise _NotCompilable(e)
    if e.func in _FUNCTIONS:
        return f"_fn({_FUNCTIONS[e.func]!r}, " + ", ".join(_code(a, names) for a in e.args) + ")"
    raise _NotCompilable(e)


def _exact_simplify(v: sympy.Expr) -> sympy.Expr:
    if v.atoms(sympy.Float):  # exact inputs only: a float here would be a bug, never a guess
        raise FloatInputError(f"a float {v} reached the exact evaluator of M; give exact values")
    return tidy(v)  # the one exact simplification (symclosure.exact.sign): value-preserving rewrites only


def _fraction(v) -> Fraction:
    if isinstance(v, Fraction):
        return v
    if isinstance(v, int) and not isinstance(v, bool):
        return Fraction(v)
    v = sympy.sympify(v)
    if not v.is_Rational:
        raise _Irrational
    return Fraction(int(v.p), int(v.q))


def _fmpq(v) -> fmpq:
    f = _fraction(v)
    return fmpq(f.numerator, f.denominator)


def _value_text(v) -> str:
    """A configuration value as the user can read it (an angle by its value, or its half-angle tangent)."""
    if isinstance(v, Angle):
        return f"tan_half:{v.tan_half}"
    if hasattr(v, "cs"):  # a solved angle: its cosine and sine
        return f"(cos, sin) = ({v.cs[0]}, {v.cs[1]})"
    return "?" if v is None else sympy.sstr(getattr(v, "expr", v))


class CompiledMatrix:
    """A symbolic matrix compiled into exact evaluators (see the module docstring).

    Parameters
    ----------
    matrix : sympy.Matrix
    angles : sequence of sympy.Symbol
        Symbols that are angles: they enter through cos and sin.
    others : sequence of sympy.Symbol
        The other configuration symbols.
    """

    def __init__(self, matrix, angles=(), others=(), rows=None, columns=None):
        matrix = sympy.Matrix(matrix)
        self.shape = matrix.shape
        self.rows, self.columns = rows, columns  # optional names, for the entry named in a singular configuration
        self._entries = list(matrix)
        self.angles = tuple(angles)
        self.others = tuple(others)
        rep = {}
        names = {}
        args = []
        for i, a in enumerate(self.angles):
            c, s = sympy.Symbol(f"_c{i}"), sympy.Symbol(f"_s{i}")
            rep[sympy.cos(a)], rep[sympy.sin(a)] = c, s
            names[c], names[s] = f"c{i}", f"s{i}"
            args += [f"c{i}", f"s{i}"]
        for i, x in enumerate(self.others):
            names[x] = f"v{i}"
            args.append(f"v{i}")
        known = set(self.angles) | set(self.others)
        unknown = matrix.free_symbols - known
        if unknown:
            raise InputError(f"model: the matrix depends on {', '.join(sorted(map(str, unknown)))}, "
                             f"which are not configuration coordinates")
        self.used = frozenset(matrix.free_symbols)
        flat = []
        for e in matrix:
            if e.has(*self.angles):
                e = sympy.expand_trig(e).xreplace(rep)
            if e.has(*self.angles):
                raise InputError(f"model: the entry {e} uses an angle outside cos and sin")
            flat.append(e)
        # common subexpressions once, so that each configuration costs one pass
        temps, reduced = sympy.cse(flat, symbols=sympy.numbered_symbols("_t"), order="none")
        lines = []
        try:
            for t, e in temps:
                names[t] = str(t)
                lines.append(f"    {t} = {_code(e, names)}")
            entries = [_code(e, names) for e in reduced]
        except _NotCompilable as exc:
            raise InputError(f"model: cannot compile the entry {exc} exactly") from None
        self._flat, self._names, self._args = flat, dict(names), args
        rows, cols = self.shape
        body = ", ".join("(" + "".join(entries[r * cols + c] + ", " for c in range(cols)) + ")" for r in range(rows))
        lines.append(f"    return ({body}{',' if rows == 1 else ''})")
        self.source = f"def _matrix({', '.join(args)}):\n" + "\n".join(lines) + "\n"
        self._rational = self._build(_RATIONAL_NS)
        self._symbolic = self._build(_SYMBOLIC_NS)

    def _build(self, ns):
        scope = dict(ns)
        exec(compile(self.source, "<symclosure compiled matrix>", "exec"), scope)  # our own generated source
        return scope["_matrix"]

    def _arguments(self, values, rational: bool):
        if rational:
            return self._rational_arguments(values)
        out = []
        for a in self.angles:
            if a not in values:
                raise InputError(f"configuration: no value for {a}")
            v = values[a]
            c, s = v.cs if hasattr(v, "cs") else cos_sin(v)  # a solved angle carries its cos and sin
            out += [c, s]
        for x in self.others:
            if x not in values:
                raise InputError(f"configuration: no value for {x}")
            out.append(values[x] if not isinstance(values[x], Angle) else values[x].expr)
        if rational:
            conv = []
            for v in out:
                v = sympy.sympify(v)
                if not v.is_Rational:
                    raise _Irrational
                conv.append(Fraction(int(v.p), int(v.q)))
            return conv
        return [sympy.sympify(v) for v in out]

    def _rational_arguments(self, values):
        out = []
        for a in self.angles:
            if a not in values:
                raise InputError(f"configuration: no value for {a}")
            v = values[a]
            if isinstance(v, Angle):  # rational cos and sin straight from t = tan(x/2)
                t = fmpq(int(v.tan_half.p), int(v.tan_half.q))
                d = 1 + t * t
                out += [(1 - t * t) / d, 2 * t / d]
            elif hasattr(v, "cs"):  # a solved angle (symclosure.model.loops.SolvedAngle)
                out += [_fmpq(v.cs[0]), _fmpq(v.cs[1])]
            else:
                out += [_fmpq(sympy.cos(v)), _fmpq(sympy.sin(v))]
        for x in self.others:
            if x not in values:
                raise InputError(f"configuration: no value for {x}")
            out.append(_fmpq(values[x]))
        return out

    def _entry_name(self, k: int) -> str:
        i, j = divmod(k, self.shape[1])
        text = f"entry [{i}][{j}]"
        names = [n[x] for n, x in ((self.rows, i), (self.columns, j)) if n is not None and x < len(n)]
        return text + (f" ({', '.join(map(str, names))})" if names else "")

    def _singular(self, values, rational: bool, what: str = "divides by zero") -> InputError:
        """The error of a singular configuration: the first entry that divides by zero, and the coordinates it uses.

        Run only on the error path: each entry is evaluated on its own (no shared subexpressions).
        """
        ns = _RATIONAL_NS if rational else _SYMBOLIC_NS
        try:
            args = self._arguments(values, rational=rational)
        except (_Irrational, ZeroDivisionError):
            args = None
        found = None
        for k, e in enumerate(self._flat if args is not None else ()):
            fn = eval(f"lambda {', '.join(self._args)}: {_code(e, self._names)}", dict(ns))  # our own generated code
            try:
                v = fn(*args)
            except ZeroDivisionError:
                found = k
                break
            except _Irrational:
                continue
            if not rational and sympy.sympify(v).has(sympy.zoo, sympy.nan, sympy.oo):
                found = k
                break
        if found is None:
            return InputError(f"configuration: singular, an entry of the matrix {what} there")
        entry = self._entries[found]
        used = sorted(entry.free_symbols, key=str)
        coords = ", ".join(f"{x} = {_value_text(values.get(x))}" for x in used)
        text = sympy.sstr(entry)
        text = text if len(text) <= 120 else text[:120] + "..."
        return InputError(f"configuration: singular, {self._entry_name(found)} of the matrix, {text}, {what} at "
                          f"{coords or 'this configuration'}")

    def rational(self, values) -> tuple[tuple[Fraction, ...], ...] | None:
        """The matrix as rows of Fractions, or None if the configuration makes it irrational.

        ``values`` maps every symbol to an exact value (an :class:`Angle` or an
        expression for the angles).
        """
        q = self._rational_rows(values)
        return None if q is None else tuple(tuple(_as_fraction(v) for v in row) for row in q)

    def _rational_rows(self, values):
        """The rational evaluator's rows (fmpq), or None if irrational; a singular configuration raises."""
        try:
            return self._rational(*self._arguments(values, rational=True))
        except _Irrational:
            return None
        except ZeroDivisionError:
            raise self._singular(values, rational=True) from None

    def exact(self, values) -> sympy.Matrix:
        """The matrix as a sympy Matrix of exact numbers (rational or not)."""
        q = self._rational_rows(values)
        if q is not None:
            return sympy.Matrix([[sympy.Rational(int(x.p), int(x.q)) for x in row] for row in q])
        try:
            out = self._symbolic(*self._arguments(values, rational=False))
        except ZeroDivisionError:
            raise self._singular(values, rational=False) from None
        M = sympy.Matrix([list(r) for r in out]) if out else sympy.zeros(*self.shape)
        for v in M:
            if v.has(sympy.zoo, sympy.nan, sympy.oo):
                raise self._singular(values, rational=False, what="is infinite or undefined")
        return M.applyfunc(_exact_simplify)
