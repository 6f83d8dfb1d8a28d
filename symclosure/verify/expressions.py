"""The verifier's bounded reader of exact expressions (sympy, its own whitelist and limits).

Every string in a report or input file is hostile. Before sympy evaluates
anything, the text is parsed unevaluated and refused when it is longer than
:data:`MAX_EXPRESSION_CHARS`, nests parentheses deeper than
:data:`MAX_NESTING`, holds an integer literal of more than
:data:`MAX_LITERAL_DIGITS` digits, raises to a power beyond :data:`MAX_POWER`
or makes a number of more than :data:`MAX_DIGITS` digits, takes a root of a
rational of more than :data:`MAX_ROOT_DIGITS` digits (sympy would factor it),
or takes a function of a rational multiple of pi whose denominator exceeds
:data:`MAX_PI_DENOMINATOR`. The evaluated value must be finite (no ``zoo``,
``oo`` or ``nan``) and hold no float.

>>> parse("sqrt(3)/2", {}, "M[0][0]")
sqrt(3)/2
>>> parse("10**10**10", {}, "weights[0]")
Traceback (most recent call last):
  ...
ValueError: weights[0]: '10**10**10' raises to a power beyond the verifier's limit MAX_POWER = 10000
>>> parse("1/0", {}, "weights[0]")
Traceback (most recent call last):
  ...
ValueError: weights[0]: '1/0' is not a finite number

:func:`degree_bound` bounds the degree of an algebraic number from its atoms,
so that nobody asks sympy for a minimal polynomial of huge degree.
"""

from __future__ import annotations

import itertools
import math
import re
from fractions import Fraction

import sympy
from sympy.parsing.sympy_parser import auto_number, convert_xor, parse_expr, rationalize

from symclosure.verify.inputs import echo

__all__ = ["MAX_ALGEBRAIC_DEGREE", "MAX_DIGITS", "MAX_EXPRESSION_CHARS", "MAX_LITERAL_DIGITS", "MAX_NESTING",
           "MAX_PI_DENOMINATOR", "MAX_POWER", "MAX_ROOT_DIGITS", "degree_bound", "parse"]

#: Longest expression read, in characters.
MAX_EXPRESSION_CHARS = 20_000
#: Deepest nesting of parentheses in an expression.
MAX_NESTING = 100
#: Most digits of one integer literal in an expression.
MAX_LITERAL_DIGITS = 1_000
#: Largest exponent of a power (``x**MAX_POWER``); a decimal exponent (``1e5``) too.
MAX_POWER = 10_000
#: Most digits of a number that a power of rationals may make (``10**4000`` has 4001; under Python's int/str limit).
MAX_DIGITS = 4_000
#: Most digits of the numerator or denominator of a rational under a root (``sqrt(10**4000 + 1)`` is refused).
MAX_ROOT_DIGITS = 300
#: Largest denominator q of an angle ``p*pi/q`` (``cos(2*pi/N)`` with a 59-digit N is refused: no factoring).
MAX_PI_DENOMINATOR = 10**7
#: Highest degree of an algebraic number whose minimal polynomial or separation bound the verifier computes.
MAX_ALGEBRAIC_DEGREE = 256

FUNCTIONS = {
    "pi": sympy.pi, "E": sympy.E, "sqrt": sympy.sqrt, "cbrt": sympy.cbrt, "root": sympy.root,
    "sin": sympy.sin, "cos": sympy.cos, "tan": sympy.tan, "cot": sympy.cot, "asin": sympy.asin,
    "acos": sympy.acos, "atan": sympy.atan, "atan2": sympy.atan2, "exp": sympy.exp, "log": sympy.log,
    "Rational": sympy.Rational, "Integer": sympy.Integer,
}
_TEXT = re.compile(r"[0-9A-Za-z_+\-*/^().,\s]*")
_IDENT = re.compile(r"[A-Za-z_][A-Za-z_0-9]*")
_DECIMAL_EXP = re.compile(r"(?:\d+(?:\.\d*)?|\.\d+)[eE]([+-]?\d+)")
_LITERAL = re.compile(r"\d+")


_Refused = ValueError  # every refusal is a plain ValueError with one line


def _rational(node):
    """The exact value of an unevaluated tree of integers, +, * and integer powers, or None."""
    if node.is_Integer or node.is_Rational:
        return Fraction(int(node.p), int(node.q))
    if node.is_Add or node.is_Mul:
        vals = [_rational(a) for a in node.args]
        if any(v is None for v in vals):
            return None
        return sum(vals, Fraction(0)) if node.is_Add else math.prod(vals, start=Fraction(1))
    if node.is_Pow:
        b, e = _rational(node.base), _rational(node.exp)
        if b is None or e is None or e.denominator != 1 or (b == 0 and e < 0):
            return None
        return b ** int(e)
    return None


def _digits(q: Fraction) -> int:
    """The digits of the longer of the numerator and denominator of ``q``: exact below 14,000 bits
    (4,214 digits, under Python's int/str limit of 4,300), beyond that an overestimate (bits // 3)."""
    def count(n: int) -> int:
        return len(str(n)) if n.bit_length() < 14_000 else n.bit_length() // 3

    return max(count(abs(q.numerator)), count(q.denominator))


def _log10(x) -> float:
    """log10 |x| of a number (an estimate; it only decides what to refuse)."""
    try:
        v = abs(complex(sympy.N(x, 15)))
    except (TypeError, ValueError, OverflowError):
        return 0.0
    return math.log10(v) if v > 0 and math.isfinite(v) else (0.0 if v == 0 else math.inf)


def _clip_int(q) -> str:
    """An integer's text, or its digit count when it is long (never a whole huge integer in a message)."""
    t = str(q)
    return t if len(t) <= 20 else f"of {len(t)} digits"


def _screen(raw, text: str, what: str):
    for node in sympy.preorder_traversal(raw):
        if isinstance(node, sympy.Pow) and node.exp.is_number:
            if _log10(node.exp) > math.log10(MAX_POWER):
                raise _Refused(f"{what}: {echo(text)} raises to a power beyond the verifier's limit "
                               f"MAX_POWER = {MAX_POWER}")
            if node.base.is_number and abs(_log10(node.base)) * abs(float(sympy.N(node.exp, 15))) >= MAX_DIGITS:
                raise _Refused(f"{what}: {echo(text)} makes a number of more than MAX_DIGITS = {MAX_DIGITS} digits")
            ex = _rational(node.exp)
            if ex is not None and ex.denominator != 1:
                base = _rational(node.base)
                if base is not None and _digits(base) > MAX_ROOT_DIGITS:
                    raise _Refused(f"{what}: {echo(text)} takes a root of a number of more than "
                                   f"MAX_ROOT_DIGITS = {MAX_ROOT_DIGITS} digits")
        elif isinstance(node, sympy.Function) and node.args:
            c = _rational(node.args[0] / sympy.pi) if node.args[0].has(sympy.pi) else None
            if c is not None and c.denominator > MAX_PI_DENOMINATOR:
                raise _Refused(f"{what}: {echo(text)} holds an angle p*pi/q with q beyond the verifier's limit "
                               f"MAX_PI_DENOMINATOR = {MAX_PI_DENOMINATOR:,}")


def parse(text, names: dict, what: str, functions: dict | None = None) -> sympy.Expr:
    """The exact sympy expression of ``text`` over the symbols ``names``; ValueError naming ``what``."""
    funcs = FUNCTIONS if functions is None else functions
    if isinstance(text, bool) or not isinstance(text, (str, int)):
        raise _Refused(f"{what}: {echo(text)} is not an exact number or expression (a string)")
    if isinstance(text, int):
        if text.bit_length() > 3.33 * MAX_LITERAL_DIGITS:
            raise _Refused(f"{what}: an integer of more than MAX_LITERAL_DIGITS = {MAX_LITERAL_DIGITS} digits")
        text = str(text)
    if len(text) > MAX_EXPRESSION_CHARS:
        raise _Refused(f"{what}: an expression of {len(text):,} characters, beyond the verifier's limit "
                       f"MAX_EXPRESSION_CHARS = {MAX_EXPRESSION_CHARS:,}")
    if not text.strip() or not _TEXT.fullmatch(text) or "__" in text:
        raise _Refused(f"{what}: {echo(text)} is not an exact expression")
    depth = max(itertools.accumulate((1 if c == "(" else -1) for c in text if c in "()"), default=0)
    if depth > MAX_NESTING or re.search(r"[+\-*/^\s]{%d}" % MAX_NESTING, text):
        raise _Refused(f"{what}: {echo(text)} nests deeper than the verifier's limit MAX_NESTING = {MAX_NESTING}")
    longest = max((len(m) for m in _LITERAL.findall(text)), default=0)
    if longest > MAX_LITERAL_DIGITS:
        raise _Refused(f"{what}: an integer literal of {longest:,} digits, beyond the verifier's limit "
                       f"MAX_LITERAL_DIGITS = {MAX_LITERAL_DIGITS:,}")
    for exponent in _DECIMAL_EXP.findall(text):
        if abs(int(exponent)) > MAX_LITERAL_DIGITS:
            raise _Refused(f"{what}: {echo(text)} has a decimal exponent beyond the verifier's limit "
                           f"MAX_LITERAL_DIGITS = {MAX_LITERAL_DIGITS}")
    for ident in _IDENT.findall(_DECIMAL_EXP.sub("0", text)):
        if ident not in names and ident not in funcs:
            raise _Refused(f"{what}: unknown name {echo(ident)} in {echo(text)}")
    local = {**funcs, **names}
    options = dict(transformations=(auto_number, convert_xor, rationalize))
    try:
        raw = parse_expr(text, local_dict=local, evaluate=False, **options,
                         global_dict={"__builtins__": {}, "Add": sympy.Add, "Mul": sympy.Mul, "Pow": sympy.Pow,
                                      "Integer": sympy.Integer, "Rational": sympy.Rational,
                                      "Symbol": sympy.Symbol})
        if not isinstance(raw, sympy.Basic):
            raise _Refused(f"{what}: {echo(text)} is not an expression")
        _screen(raw, text, what)
        # the transformations write Integer(...) and Rational(...): present whatever ``functions`` holds
        e = parse_expr(text, local_dict=local, evaluate=True, **options,
                       global_dict={"__builtins__": {}, "Integer": sympy.Integer, "Rational": sympy.Rational})
    except _Refused:
        raise
    except (RecursionError, MemoryError):
        raise _Refused(f"{what}: {echo(text)} is too long or too deeply nested to read") from None
    except Exception as exc:  # noqa: BLE001 - any failure to read is a problem of the input
        raise _Refused(f"{what}: cannot read {echo(text)} ({echo(str(exc))})") from None
    if not isinstance(e, sympy.Expr):
        raise _Refused(f"{what}: {echo(text)} is not a number or expression")
    for node in e.atoms(sympy.Pow):  # sqrt(sqrt(...)) is one root of index 2**depth once evaluated
        if node.exp.is_Rational and int(node.exp.q) > MAX_ALGEBRAIC_DEGREE:
            raise _Refused(f"{what}: {echo(text)} takes a root of index {_clip_int(node.exp.q)}, beyond the "
                           f"verifier's limit MAX_ALGEBRAIC_DEGREE = {MAX_ALGEBRAIC_DEGREE}")
    for atom in e.atoms(sympy.Rational):
        if _digits(Fraction(int(atom.p), int(atom.q))) > MAX_DIGITS:
            raise _Refused(f"{what}: {echo(text)} makes a number of more than MAX_DIGITS = {MAX_DIGITS} digits")
    if e.has(sympy.zoo, sympy.oo, -sympy.oo, sympy.nan) or e.has(sympy.Float):
        raise _Refused(f"{what}: {echo(text)} is not a finite number" if not e.has(sympy.Float)
                       else f"{what}: {echo(text)} holds a float")
    return e


def degree_bound(e) -> int | None:
    """An upper bound on the degree of the algebraic number ``e``, or None (not evidently algebraic).

    ``e`` lies in the field made by adjoining its distinct atoms, inner ones
    first: a root ``b**(p/q)`` adds a factor q at most, ``cos(p*pi/q)`` and
    ``sin(p*pi/q)`` lie in the real subfield of the 4q-th roots of unity
    (degree phi(4q)/2), ``tan`` and ``cot`` in that field (phi(4q)).

    >>> degree_bound(sympy.sqrt(2) + sympy.cos(sympy.pi / 7)), degree_bound(sympy.cos(1))
    (12, None)
    >>> degree_bound(sympy.sqrt(35) - 1 / sympy.sqrt(3 - sympy.sqrt(35) / 4))
    4
    """
    atoms, stack = set(), [e]
    while stack:
        node = stack.pop()
        if node.is_Rational:
            continue
        if node.is_Add or node.is_Mul or (node.is_Pow and node.exp.is_Rational):
            if node.is_Pow and not node.exp.is_Integer:
                atoms.add(node)
            stack.extend(node.args)
            continue
        if not isinstance(node, (sympy.sin, sympy.cos, sympy.tan, sympy.cot)):
            return None
        c = node.args[0] / sympy.pi
        if not c.is_Rational or int(c.q) > MAX_PI_DENOMINATOR:
            return None
        atoms.add(node)
    d = 1
    for node in atoms:
        if node.is_Pow:
            d *= int(node.exp.q)
        else:
            phi = int(sympy.totient(4 * int((node.args[0] / sympy.pi).q)))
            d *= max(1, phi // 2 if isinstance(node, (sympy.sin, sympy.cos)) else phi)
    return d
