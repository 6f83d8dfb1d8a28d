"""Exact numbers: parsing entries and matrices without ever going through a float.

"0.1" is 1/10, "-7/2" is -7/2, "1e-3" is 1/1000; a JSON number with a fraction
part arrives here as a :class:`decimal.Decimal` and is converted exactly. A
Python or NumPy float is refused (:class:`~symclosure.errors.FloatInputError`):
it has already lost the number the user meant.

Text that is not a rational literal is read with sympy, through a whitelist of
names, so "sqrt(3)/2" is recognised as an irrational number and "os.system" is
refused before anything is evaluated. By default an irrational entry raises
:class:`~symclosure.errors.UnsupportedEntryError` (the rational path);
:func:`parse_real` and :func:`exact_matrix` with ``irrational=True`` (or any
parse inside :func:`irrational_entries`) return it as an exact sympy
expression instead, after checking that it is a finite real number without
free symbols.

.. py:data:: ALLOWED_NAMES

   The function and constant names an exact expression may use (sympy objects,
   loaded on first use).
"""

from __future__ import annotations

import contextlib
import contextvars
import math
import numbers as _numbers
import re
import sys
from decimal import Decimal, InvalidOperation
from fractions import Fraction
from functools import lru_cache

from symclosure import limits
from symclosure.errors import FloatInputError, InputError, LimitError, ShapeError, UnsupportedEntryError

__all__ = [
    "ALLOWED_NAMES",
    "ExactMatrix",
    "clip",
    "exact_matrix",
    "exact_value",
    "irrational_entries",
    "is_rational_matrix",
    "parse_exact",
    "parse_expression",
    "parse_real",
]

#: A matrix of exact entries: rows of Fractions or exact sympy numbers.
ExactMatrix = tuple[tuple[Fraction, ...], ...]

# True inside ``irrational_entries()``: irrational entries are returned as sympy
# expressions instead of raising UnsupportedEntryError.
_IRRATIONAL = contextvars.ContextVar("symclosure_irrational_entries", default=False)


@contextlib.contextmanager
def irrational_entries():
    """Within this block, every exact parse accepts irrational real entries.

    Readers that go through :func:`parse_exact` (matrix files, for example)
    then return sympy expressions for entries such as ``"sqrt(3)/2"``; the
    rational entries stay :class:`~fractions.Fraction`.

    >>> with irrational_entries():
    ...     parse_exact("sqrt(3)/2")
    sqrt(3)/2
    >>> parse_exact("sqrt(3)/2")
    Traceback (most recent call last):
      ...
    symclosure.errors.UnsupportedEntryError: 'sqrt(3)/2' is irrational; ...
    """
    token = _IRRATIONAL.set(True)
    try:
        yield
    finally:
        _IRRATIONAL.reset(token)

# A decimal literal (optionally with exponent) or a quotient of two integers.
_DECIMAL = re.compile(r"[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?")
_QUOTIENT = re.compile(r"([+-]?\d+)\s*/\s*([+-]?\d+)")
#: Exponents beyond this are refused rather than expanded (:data:`symclosure.limits.MAX_EXPONENT`).
MAX_EXPONENT = limits.MAX_EXPONENT
_LOG10_2 = math.log10(2)


def clip(text, width: int = 80) -> str:
    """``repr(text)``, cut to about ``width`` characters with "..." (messages never echo a huge entry).

    >>> clip("1" * 200)
    "'11111111111111111111111111111111111111111111111111111111111111111111111111111...' (200 characters)"
    """
    text = str(text)
    if len(text) <= width:
        return repr(text)
    return repr(text[: width - 3] + "...") + f" ({len(text):,} characters)"


def _sympy():
    """sympy, imported on first need (plain rationals never load it)."""
    import sympy

    return sympy


def _is_sympy(value) -> bool:
    sp = sys.modules.get("sympy")  # not loaded: value cannot be a sympy object
    return sp is not None and isinstance(value, sp.Basic)


@lru_cache(maxsize=1)
def _allowed_names() -> dict:
    sympy = _sympy()
    return {
        "pi": sympy.pi,
        "E": sympy.E,
        "sqrt": sympy.sqrt,
        "cbrt": sympy.cbrt,
        "root": sympy.root,
        "sin": sympy.sin,
        "cos": sympy.cos,
        "tan": sympy.tan,
        "cot": sympy.cot,
        "asin": sympy.asin,
        "acos": sympy.acos,
        "atan": sympy.atan,
        "atan2": sympy.atan2,
        "exp": sympy.exp,
        "log": sympy.log,
        "Rational": sympy.Rational,
        "Integer": sympy.Integer,
        "Float": sympy.Float,  # needed by auto_number; rationalize removes every Float
    }


def __getattr__(name):  # PEP 562: ALLOWED_NAMES loads sympy only when asked for
    if name == "ALLOWED_NAMES":
        return dict(_allowed_names())
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


_IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z_0-9]*")
_ALLOWED_CHARS = re.compile(r"[0-9A-Za-z_+\-*/^().,\s]*")
_INTEGER_RUN = re.compile(r"\d+")
_OPERATOR = re.compile(r"\*\*|[-+*/^]")


def _at(where: str) -> str:
    return f"{where}: " if where else ""


def _limit(where: str, text: str, what: str, name: str) -> LimitError:
    value = getattr(limits, name)
    return LimitError(f"{_at(where)}{clip(text)} {what} (limit symclosure.limits.{name} = {value:,})")


def _check_size(text: str, where: str) -> None:
    """Refuse, before parsing, text whose parse or value would be huge (limits.py names each bound)."""
    if len(text) > limits.MAX_ENTRY_CHARS:
        raise _limit(where, text, f"is {len(text):,} characters long", "MAX_ENTRY_CHARS")
    longest = max((len(m) for m in _INTEGER_RUN.findall(text)), default=0)
    if longest > limits.MAX_DIGITS:
        raise _limit(where, text, f"has an integer of {longest:,} digits", "MAX_DIGITS")
    depth = deepest = run = 0
    for ch in text:
        if ch == "(":
            depth += 1
        elif ch == ")":
            depth -= 1
        if ch in "+-":
            run += 1
        elif not ch.isspace():
            run = 0
        deepest = max(deepest, depth, run)
    if deepest > limits.MAX_NESTING:
        raise _limit(where, text, f"is nested {deepest:,} deep (parentheses or signs)", "MAX_NESTING")
    operators = len(_OPERATOR.findall(text))
    if operators > limits.MAX_OPERATORS:
        raise _limit(where, text, f"has {operators:,} operators", "MAX_OPERATORS")


def _digits(n: int) -> int:
    return int(abs(n).bit_length() * _LOG10_2) + 1


def _check_power(node, text: str, where: str) -> None:
    """A power whose exponent or result is too large is refused before it is evaluated."""
    sympy = _sympy()
    size = sympy.N(abs(node.exp), 5)
    if not size.is_number or size.is_real is False:
        return
    if size > MAX_EXPONENT:
        raise LimitError(f"{_at(where)}{clip(text)} raises to a power beyond {MAX_EXPONENT} "
                         "(limit symclosure.limits.MAX_EXPONENT)")
    if node.base.is_number and node.exp.is_number:
        base = sympy.N(abs(node.base), 5)
        if base.is_real and base > 0:
            digits = float(size) * abs(float(sympy.log(base, 10)))
            if digits > limits.MAX_DIGITS:
                raise LimitError(f"{_at(where)}{clip(text)} raises to a power beyond the digit limit: about "
                                 f"{int(digits):,} digits (limit symclosure.limits.MAX_DIGITS = {limits.MAX_DIGITS:,})")


def _check_result(expr, text: str, where: str) -> None:
    sympy = _sympy()
    for r in expr.atoms(sympy.Rational):
        if max(_digits(int(r.p)), _digits(int(r.q))) > limits.MAX_DIGITS + 1:
            raise _limit(where, text, "evaluates to a number with too many digits", "MAX_DIGITS")
    for node in expr.atoms(sympy.Pow):  # sqrt(sqrt(...)) evaluates to one root of index 2**depth
        if node.exp.is_Rational and int(node.exp.q) > limits.MAX_ALGEBRAIC_DEGREE:
            q = str(node.exp.q)
            raise _limit(where, text, f"takes a root of index {q if len(q) <= 20 else f'of {len(q)} digits'}",
                         "MAX_ALGEBRAIC_DEGREE")


def parse_expression(text: str, where: str = "", symbols: dict | None = None):
    """Parse ``text`` as an exact sympy expression, allowing only known names.

    Decimal literals become exact rationals; ``^`` means power. Text over one
    of the limits of :mod:`symclosure.limits` (length, nesting, operators,
    digits, exponents) is refused with a :class:`~symclosure.errors.LimitError`
    (or :class:`~symclosure.errors.InputError`) that names the limit.

    Parameters
    ----------
    text : str
        For example ``"sqrt(3)/2"``, ``"cos(pi/6)"``, ``"2**(1/3)"``.
    where : str
        The place of the text, for error messages ("file.json: row 2, column 3").
    symbols : dict, optional
        Extra names (symbols of a model) that the text may use.

    >>> parse_expression("0.1 + sqrt(3)/2")
    1/10 + sqrt(3)/2
    >>> parse_expression("__import__('os')")
    Traceback (most recent call last):
      ...
    symclosure.errors.InputError: "__import__('os')" is not an exact number: ...
    >>> parse_expression("-" * 2000 + "1", "w")
    Traceback (most recent call last):
      ...
    symclosure.errors.LimitError: w: '-----...' (2,001 characters) is nested 2,000 deep (parentheses or signs) (limit symclosure.limits.MAX_NESTING = 100)
    """
    if not isinstance(text, str):
        raise InputError(f"{_at(where)}expected an expression as text, got {type(text).__name__}")
    if not text.strip():
        raise InputError(f"{_at(where)}empty expression; expected an exact number or expression such as 'x_2 - u_x - 1'")
    _check_size(text, where)
    if not _ALLOWED_CHARS.fullmatch(text) or "__" in text:
        raise InputError(
            f"{_at(where)}{clip(text)} is not an exact number: expected an integer, a fraction such as "
            f"'-7/2', a decimal such as '0.125', or an expression such as 'sqrt(3)/2'"
        )
    sympy = _sympy()
    from tokenize import TokenError

    from sympy.parsing.sympy_parser import auto_number, convert_xor, parse_expr, rationalize

    allowed = dict(_allowed_names())
    if symbols:
        allowed.update(symbols)
    for name in _IDENTIFIER.findall(re.sub(r"\d+(?:\.\d*)?[eE][+-]?\d+", "0", text)):
        if name not in allowed:
            known = ", ".join(sorted(k for k in allowed if k not in {"Float", "Integer", "Rational"}))
            raise InputError(f"{_at(where)}unknown name {name!r} in {clip(text)}; known names: {known}")
    for exponent in re.findall(r"(?:\d+(?:\.\d*)?|\.\d+)[eE]([+-]?\d+)", text):
        if abs(int(exponent)) > MAX_EXPONENT:
            raise InputError(f"{_at(where)}{clip(text)} has an exponent beyond {MAX_EXPONENT}; write it another way "
                             "(limit symclosure.limits.MAX_EXPONENT)")
        if abs(int(exponent)) > limits.MAX_DIGITS:
            raise _limit(where, text, f"has a decimal exponent of {abs(int(exponent)):,}", "MAX_DIGITS")
    kwargs = dict(local_dict=allowed, global_dict={"__builtins__": {}},
                  transformations=(auto_number, convert_xor, rationalize))
    try:
        # Look at the unevaluated tree first: a power such as 10**10**10 is refused
        # before anything tries to expand it.
        unevaluated = dict(kwargs, global_dict={"__builtins__": {}, "Add": sympy.Add, "Mul": sympy.Mul, "Pow": sympy.Pow})
        for node in sympy.preorder_traversal(parse_expr(text, evaluate=False, **unevaluated)):
            if isinstance(node, sympy.Pow) and node.exp.is_number:
                _check_power(node, text, where)
        expr = parse_expr(text, evaluate=True, **kwargs)
    except InputError:
        raise
    except (RecursionError, MemoryError):
        raise _limit(where, text, "is too deeply nested to read", "MAX_NESTING") from None
    except (SyntaxError, TypeError, ValueError, ZeroDivisionError, AttributeError, IndexError, TokenError) as exc:
        raise InputError(f"{_at(where)}cannot read {clip(text)} as an exact number ({clip(exc, 120)[1:-1]})") from None
    if not isinstance(expr, sympy.Expr):
        raise InputError(f"{_at(where)}{clip(text)} is not a number")
    _check_result(expr, text, where)
    return expr


def _from_sympy(expr, text: str | None, where: str):
    # text None: a sympy value given directly; it is printed only for a message (printing is slow)
    sympy = _sympy()

    def shown() -> str:
        return clip(text if text is not None else sympy.sstr(expr, order="none"))

    if expr.has(sympy.zoo, sympy.oo, -sympy.oo, sympy.nan):
        raise InputError(f"{_at(where)}{shown()} is not finite")
    if expr.free_symbols:
        names = ", ".join(sorted(map(str, expr.free_symbols)))
        raise InputError(f"{_at(where)}{shown()} has free symbols ({names}); expected a number")
    if isinstance(expr, sympy.Rational):
        return Fraction(int(expr.p), int(expr.q))
    if expr.has(sympy.Float):
        raise FloatInputError(f"{_at(where)}{shown()} holds a sympy Float; use sympy.Rational instead")
    if expr.is_real is False:
        raise InputError(f"{_at(where)}{shown()} is not a real number")
    if _IRRATIONAL.get():
        if expr.is_real is not True or expr.is_finite is False:
            raise InputError(
                f"{_at(where)}{shown()} cannot be shown to be a finite real number; "
                "give the entry in a form whose value is evidently real"
            )
        return expr
    raise UnsupportedEntryError(
        f"{_at(where)}{shown()} is irrational; irrational entries are not supported yet on the "
        f"rational path: give an exact rational (for example a scaled row or column)"
    )


def _from_decimal(d: Decimal, text: str, where: str) -> Fraction:
    if not d.is_finite():
        raise InputError(f"{_at(where)}{clip(text)} is not finite; expected an exact finite number")
    exponent = d.as_tuple().exponent
    if abs(exponent) > MAX_EXPONENT or d.adjusted() > MAX_EXPONENT:
        raise InputError(f"{_at(where)}{clip(text)} has an exponent beyond {MAX_EXPONENT}; write it as an integer "
                         "or fraction (limit symclosure.limits.MAX_EXPONENT)")
    digits = len(d.as_tuple().digits) + abs(exponent)
    if digits > limits.MAX_DIGITS:
        raise _limit(where, text, f"has about {digits:,} digits as a fraction", "MAX_DIGITS")
    return Fraction(d)


def _integer_text(text: str, where: str) -> int:
    if len(text.lstrip("+-")) > limits.MAX_DIGITS:
        raise _limit(where, text, f"has {len(text.lstrip('+-')):,} digits", "MAX_DIGITS")
    return int(text)


def parse_exact(value, where: str = "") -> Fraction:
    """Read one exact rational entry.

    Integers, fractions and decimals are read without loading sympy; only an
    entry that needs it (``"sqrt(3)/2"``, a sympy object) does.

    Parameters
    ----------
    value : int, Fraction, Decimal, str or sympy Rational
        Strings may be integers (``"3"``), quotients (``"-7/2"``), decimals
        (``"0.125"``, ``"1e-3"``) or sympy expressions with a rational value.
    where : str
        Where the value comes from, used in error messages.

    Returns
    -------
    Fraction

    >>> parse_exact("0.1"), parse_exact("-7/2"), parse_exact("1e-3"), parse_exact(10**40)
    (Fraction(1, 10), Fraction(-7, 2), Fraction(1, 1000), Fraction(10000000000000000000000000000000000000000, 1))
    >>> parse_exact(0.1, "row 0, column 1")
    Traceback (most recent call last):
      ...
    symclosure.errors.FloatInputError: row 0, column 1: got the float 0.1; floats are not exact. Pass the string '0.1' or Fraction(1, 10) instead
    """
    if isinstance(value, bool):
        raise InputError(f"{_at(where)}got the boolean {value!r}; expected an exact number")
    if isinstance(value, Fraction):
        return value
    if isinstance(value, _numbers.Integral):
        return Fraction(int(value))
    if isinstance(value, float) or (hasattr(value, "dtype") and getattr(value.dtype, "kind", "") in "fc"):
        exact = Fraction(str(value)) if value == value and abs(float(value)) != float("inf") else None
        hint = f" Pass the string '{value}' or Fraction({exact.numerator}, {exact.denominator}) instead" if exact is not None else ""
        raise FloatInputError(f"{_at(where)}got the float {value!r}; floats are not exact.{hint}")
    if isinstance(value, Decimal):
        return _from_decimal(value, str(value), where)
    if _is_sympy(value):
        sympy = _sympy()
        if isinstance(value, sympy.Float):
            raise FloatInputError(f"{_at(where)}got the sympy Float {value}; floats are not exact, use sympy.Rational instead")
        return _from_sympy(value, None, where)
    if isinstance(value, str):
        text = value.strip()
        if not text:
            raise InputError(f"{_at(where)}empty entry; expected an exact number")
        if len(text) > limits.MAX_ENTRY_CHARS:
            raise _limit(where, text, f"is {len(text):,} characters long", "MAX_ENTRY_CHARS")
        if _DECIMAL.fullmatch(text):
            if "." not in text and "e" not in text.lower():
                return Fraction(_integer_text(text, where))
            try:
                return _from_decimal(Decimal(text), text, where)
            except InvalidOperation:  # pragma: no cover - the regex admits only valid decimals
                raise InputError(f"{_at(where)}cannot read {clip(text)} as a decimal") from None
        m = _QUOTIENT.fullmatch(text)
        if m:
            num, den = _integer_text(m.group(1), where), _integer_text(m.group(2), where)
            if den == 0:
                raise InputError(f"{_at(where)}{clip(text)} divides by zero")
            return Fraction(num, den)
        if text.lower().lstrip("+-") in {"nan", "inf", "infinity"}:
            raise InputError(f"{_at(where)}{clip(text)} is not finite; expected an exact finite number")
        return _from_sympy(parse_expression(text, where), text, where)
    raise InputError(
        f"{_at(where)}got {clip(value)} of type {type(value).__name__}; expected an int, a Fraction or an exact string"
    )


def parse_real(value, where: str = ""):
    """Read one exact real entry: a Fraction if rational, else a sympy expression.

    >>> parse_real("-7/2"), parse_real("cos(pi/6)"), parse_real("sin(154*pi/180)")
    (Fraction(-7, 2), sqrt(3)/2, sin(13*pi/90))
    >>> parse_real("sqrt(-2)", "row 1, column 2")
    Traceback (most recent call last):
      ...
    symclosure.errors.InputError: row 1, column 2: 'sqrt(-2)' is not a real number
    """
    with irrational_entries():
        return parse_exact(value, where)


def exact_value(value, where: str = "", *, symbols=None, symbolic: bool = False):
    """THE reader of one exact value as a sympy expression (Rational, algebraic or transcendental, never a Float).

    Every exact-value reader of symclosure (``order2.constraints.exact_value``,
    ``model.fourbar.exact_value``, ``model.quantities.exact_expr``, the sign
    oracle) is this function. Without free symbols the value must be a finite
    real number (:func:`parse_real`); with ``symbolic=True`` (or ``symbols``, the
    names a text may use) an expression in symbols is accepted, still without
    floats, infinities or ``nan``.

    >>> exact_value("0.1"), exact_value("sqrt(3)/2"), exact_value(Fraction(-7, 2))
    (1/10, sqrt(3)/2, -7/2)
    >>> exact_value(0.5, "at.x")
    Traceback (most recent call last):
      ...
    symclosure.errors.FloatInputError: at.x: got the float 0.5; floats are not exact. Pass the string '0.5' or Fraction(1, 2) instead
    """
    if isinstance(value, str) and symbols:
        text = value.strip()
        if not text:
            raise InputError(f"{_at(where)}empty text; expected an exact number or expression")
        expr = parse_expression(text, where, dict(symbols))
        return _checked(expr, text, where, True)
    if _is_sympy(value):
        sympy = _sympy()
        if not isinstance(value, sympy.Expr):
            raise InputError(f"{_at(where)}{clip(value)} is not a number or an expression")
        if value.has(sympy.Float):
            raise FloatInputError(f"{_at(where)}{clip(value)} contains a sympy Float; use sympy.Rational instead")
        if value.is_Rational:
            return value
        return _checked(value, None, where, symbolic or bool(symbols))
    x = parse_real(value, where)
    if isinstance(x, Fraction):
        sympy = _sympy()
        return sympy.Integer(x.numerator) if x.denominator == 1 else sympy.Rational(x.numerator, x.denominator)
    return x


def _checked(expr, text, where: str, symbolic: bool):
    sympy = _sympy()
    if expr.free_symbols:
        if not symbolic:
            return _from_sympy(expr, text, where)  # raises: free symbols where a number is expected
        if expr.has(sympy.zoo, sympy.oo, -sympy.oo, sympy.nan):
            raise InputError(f"{_at(where)}{clip(text if text is not None else expr)} is not finite")
        return expr
    with irrational_entries():
        x = _from_sympy(expr, text, where)
    return sympy.Rational(x.numerator, x.denominator) if isinstance(x, Fraction) else x


def is_rational_matrix(M) -> bool:
    """True when every entry of a parsed matrix is a :class:`~fractions.Fraction`.

    >>> is_rational_matrix(exact_matrix([[1, "sqrt(2)"]], irrational=True))
    False
    """
    return all(isinstance(x, Fraction) for row in M for x in row)


def exact_matrix(M, where: str = "", *, irrational: bool = False) -> ExactMatrix:
    """Convert a matrix to a tuple of rows of Fractions, checking its shape.

    Accepts a list (or tuple) of rows, a sympy Matrix with rational entries, or
    a NumPy array of integers or of Python objects (Fractions, exact strings).
    With ``irrational=True`` (or inside :func:`irrational_entries`) irrational
    real entries are accepted and kept as sympy expressions.

    >>> exact_matrix([[1, "-1/2"], ["0.25", 0]])
    ((Fraction(1, 1), Fraction(-1, 2)), (Fraction(1, 4), Fraction(0, 1)))
    >>> exact_matrix([[1, 2], [3]])
    Traceback (most recent call last):
      ...
    symclosure.errors.ShapeError: row 1 has 1 entries; expected 2 like row 0
    """
    if irrational:
        with irrational_entries():
            return exact_matrix(M, where)
    prefix = _at(where)
    sp = sys.modules.get("sympy")  # not loaded: M cannot be a sympy Matrix
    if sp is not None and isinstance(M, sp.MatrixBase):
        rows = M.tolist()
    elif hasattr(M, "tolist") and hasattr(M, "ndim"):
        if M.dtype.kind in "fc":
            raise FloatInputError(
                f"{prefix}got a NumPy array of dtype {M.dtype}; floats are not exact. "
                "Use an object array of Fractions or exact strings, or an integer array"
            )
        if M.ndim != 2:
            raise ShapeError(f"{prefix}expected a 2-dimensional matrix, got {M.ndim} dimensions")
        rows = M.tolist() if M.dtype.kind != "O" else [list(r) for r in M]
    elif isinstance(M, (list, tuple)):
        rows = M
    else:
        raise InputError(f"{prefix}expected a matrix (list of rows), got {type(M).__name__}")
    if len(rows) == 0:
        raise ShapeError(f"{prefix}the matrix has no rows; expected at least one constraint")
    out = []
    width = None
    for i, row in enumerate(rows):
        if not isinstance(row, (list, tuple)):
            raise ShapeError(f"{prefix}row {i} is {row!r}, not a list of entries")
        if width is None:
            width = len(row)
            if width == 0:
                raise ShapeError(f"{prefix}row 0 is empty; expected at least one column")
        elif len(row) != width:
            raise ShapeError(f"{prefix}row {i} has {len(row)} entries; expected {width} like row 0")
        out.append(tuple(parse_exact(x, f"{prefix}row {i}, column {j}") for j, x in enumerate(row)))
    return tuple(out)
