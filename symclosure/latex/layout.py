r"""Long displayed entries broken to fit the text block: widths estimated from the LaTeX, sums split at top-level +.

:func:`width` estimates, in TeX points at 11 pt, how wide sympy's LaTeX of an
expression or matrix is set in a display (a conservative estimate, calibrated on
pdflatex; fractions and scripts shrink as TeX's math styles do). :func:`fit_matrix`
names the widest entries :math:`\xi_k` until a matrix fits, and :func:`lines`
writes a definition :math:`\xi_k = \dots` over several lines of an ``align*``,
breaking a sum at its top-level + and naming a fraction's numerator or
denominator, a factor or a root's radicand when a single term is still too wide.
Naming only replaces a subexpression by a symbol defined exactly below it: no
entry is simplified or rounded.

>>> import sympy
>>> x = sympy.Symbol("x")
>>> width("x + 1") < width(r"\frac{x + 1 + x + 1 + x + 1}{2}") < width("x + 1 + x + 1 + x + 1 + x")
True
>>> len(lines(r"\xi_{1}", sum(x**k for k in range(60)), sympy.Symbol("xi_1"))) > 1
True
"""

from __future__ import annotations

import re

import sympy

from symclosure.latex.printer import SymclosureLatexPrinter, latex

__all__ = ["TEXT_WIDTH", "fit_matrix", "lines", "width"]

#: The text block of the documents, in pt: A4 with 2 cm margins (595.3 - 2 x 56.9).
TEXT_WIDTH = 481.0
#: What a displayed line may use (a tag and its separation take the rest; the estimate's margin).
LINE = 390.0

_EM = 11.0
_GLYPH = 5.6  # a letter or digit of cmmi/cmr at 11 pt (an average, a little generous)
_BIN = 8.6 + 2 * 2.45  # + and - with \medmuskip
_REL = 8.6 + 2 * 3.06  # = with \thickmuskip
_SIZES = {"\\sin": 3, "\\cos": 3, "\\tan": 3, "\\log": 3, "\\exp": 3, "\\sinh": 4, "\\cosh": 4, "\\operatorname": 0}
_WIDE = {"\\quad": _EM, "\\qquad": 2 * _EM, "\\,": 1.8, "\\;": 3.1, "\\:": 2.4, "\\ ": 3.7, "\\!": -1.8,
         "\\cdot": 8.0, "\\times": _BIN, "\\geq": _REL, "\\leq": _REL, "\\neq": _REL, "\\infty": 11.0,
         "\\pi": 6.3, "\\sum": 16.0, "\\nabla": 9.2, "\\partial": 6.0, "\\to": _REL, "\\mapsto": _REL,
         "\\ldots": 14.7, "\\dots": 14.7, "\\cdots": 14.7, "\\mid": 6.0, "\\equiv": _REL}
_ARG1 = {"\\dot", "\\ddot", "\\hat", "\\tilde", "\\bar", "\\boldsymbol", "\\mathbf", "\\mathit", "\\overline",
         "\\mathrm", "\\text", "\\textrm", "\\mathsf", "\\operatorname"}
_TOKEN = re.compile(r"\\[a-zA-Z]+|\\.|[{}^_&]|[^\\{}^_&]")


def _tokens(s: str) -> list[str]:
    return _TOKEN.findall(s)


def _group(toks: list[str], i: int) -> tuple[list[str], int]:
    """The tokens of the group (or single token) at ``i``, and the index after it."""
    while i < len(toks) and toks[i] == " ":
        i += 1
    if i >= len(toks):
        return [], i
    if toks[i] != "{":
        return [toks[i]], i + 1
    depth, j = 0, i
    while j < len(toks):
        if toks[j] == "{":
            depth += 1
        elif toks[j] == "}":
            depth -= 1
            if depth == 0:
                return toks[i + 1:j], j + 1
        j += 1
    return toks[i + 1:], len(toks)


def _env(toks: list[str], i: int, name: str) -> tuple[list[str], int]:
    """The body of ``\\begin{name}...\\end{name}`` starting after the ``\\begin{name}`` tokens at ``i``."""
    depth, j = 1, i
    while j < len(toks):
        if toks[j] in ("\\begin", "\\end"):
            g, k = _group(toks, j + 1)
            if "".join(g) == name:
                depth += 1 if toks[j] == "\\begin" else -1
                if depth == 0:
                    return toks[i:j], k
        j += 1
    return toks[i:], len(toks)


def _split(toks: list[str], sep: str) -> list[list[str]]:
    """Split at top-level ``sep`` (``&`` or ``\\\\``), outside braces and inner environments."""
    out, cur, depth, env = [], [], 0, 0
    for t in toks:
        if t == "{":
            depth += 1
        elif t == "}":
            depth -= 1
        elif t == "\\begin":
            env += 1
        elif t == "\\end":
            env -= 1
        if t == sep and depth == 0 and env == 0:
            out.append(cur)
            cur = []
        else:
            cur.append(t)
    out.append(cur)
    return out


def _matrix(body: list[str], scale: float, outer: bool) -> float:
    rows = [_split(r, "&") for r in _split(body, "\\\\")]
    cols = max(len(r) for r in rows)
    # entries are in text style: a fraction inside shrinks once more
    widths = [max((_w(r[j], scale, 1) if j < len(r) else 0.0) for r in rows) for j in range(cols)]
    return sum(widths) + (cols - 1 + (2 if outer else 0)) * 10.0 * scale + 2 * 4.5 * scale


def _w(toks: list[str], scale: float, style: int = 0) -> float:
    """Width of tokens at a size (1, 0.7, 0.5); style 0 display, 1 text (fractions go one size down)."""
    total, i = 0.0, 0
    down = max(scale * 0.7, 0.5) if style else scale  # numerators and denominators
    while i < len(toks):
        t = toks[i]
        if t in (" ", "}", "{"):
            if t == "{":
                g, i = _group(toks, i)
                total += _w(g, scale, style)
                continue
            i += 1
            continue
        if t in ("^", "_"):
            g, i = _group(toks, i + 1)
            total += _w(g, max(scale * 0.7, 0.5), 1) + 0.5
            continue
        if t == "\\frac":
            a, i = _group(toks, i + 1)
            b, i = _group(toks, i)
            total += max(_w(a, down, 1), _w(b, down, 1)) + 2.4 * scale
            continue
        if t == "\\sqrt":
            g, i = _group(toks, i + 1)
            total += _w(g, scale, style) + 9.0 * scale
            continue
        if t in ("\\left", "\\right", "\\big", "\\Big", "\\bigg"):
            i += 1
            if i < len(toks) and toks[i] not in (".", "\\."):
                total += 6.0 * scale
            i += 1
            continue
        if t == "\\begin":
            g, i = _group(toks, i + 1)
            name = "".join(g)
            if name in ("array", "tabular"):
                _, i = _group(toks, i)  # the column specification
            body, i = _env(toks, i, name)
            if name.endswith("matrix") or name in ("array", "gathered", "aligned", "split", "cases"):
                if name in ("gathered", "aligned", "split"):
                    total += max(_w(r, scale, style) for r in _split(body, "\\\\"))
                else:
                    total += _matrix(body, scale, name == "array")
            else:
                total += _w(body, scale, style)
            continue
        if t in _ARG1:
            g, i = _group(toks, i + 1)
            text = t in ("\\mathrm", "\\text", "\\textrm", "\\operatorname")
            total += (len("".join(g)) * _GLYPH * scale * 0.95 if text
                      else _w(g, scale, style) * (1.35 if t in ("\\boldsymbol", "\\mathbf") else 1))
            continue
        if t in _SIZES:
            total += _SIZES[t] * _GLYPH * scale + 1.8 * scale
        elif t in _WIDE:
            total += _WIDE[t] * scale
        elif t.startswith("\\") and len(t) > 2:
            total += 6.3 * scale  # a Greek letter or a symbol
        elif t in "+-":
            total += _BIN * scale
        elif t in "=<>":
            total += _REL * scale
        elif t in ",;":
            total += 4.8 * scale
        elif t in "()[]|":
            total += 4.3 * scale
        elif t == "&":
            total += 10.0 * scale
        elif t.startswith("\\"):
            total += 3.0 * scale  # \, \{ and such
        else:
            total += _GLYPH * scale
        i += 1
    return total


def width(s: str, scale: float = 1.0) -> float:
    """Estimated width in pt of math LaTeX ``s`` set in a display at 11 pt (times ``scale``, e.g. footnotesize)."""
    return _w(_tokens(s), scale)


# --------------------------------------------------------------------------- naming and breaking


def _atomic(e) -> bool:
    return not isinstance(e, sympy.Basic) or e.is_Atom or (isinstance(e, sympy.Mul) and len(e.args) == 2
                                                             and e.args[0] == -1 and e.args[1].is_Atom)


def _terms(e) -> list:
    """The terms of a sum in the order sympy's LaTeX printer writes them."""
    return list(SymclosureLatexPrinter()._as_ordered_terms(e))


def _namer(taken):
    """The next free auxiliary name ``xi_k`` (k past the names in ``taken``)."""
    used = {int(s.name[3:]) for s in taken if re.fullmatch(r"xi_\d+", s.name)}
    k = max(used, default=0)

    def new():
        nonlocal k
        k += 1
        return sympy.Symbol(f"xi_{k}", real=True)

    return new


def fit_matrix(M, temps, limit: float, scale: float = 1.0, lhs: str = ""):
    """Name the widest entries of M (not already a name) until ``lhs = M`` fits in ``limit`` pt.

    ``temps`` are the auxiliary names already used, ``[(xi, expr)]``; returns the
    new matrix and the extended list. A matrix whose entries are all atoms is
    returned as it is (it cannot be narrowed by names).
    """
    M = sympy.Matrix(M)
    temps = list(temps)
    new = _namer([t for t, _ in temps] + list(M.free_symbols))
    cache: dict = {}

    def w(e):
        if e not in cache:
            cache[e] = width(latex(e), scale)
        return cache[e]

    for _ in range(M.rows * M.cols):
        if width(lhs + " = " + latex(M), scale) <= limit:
            break
        candidates = [(w(M[i, j]), i, j) for i in range(M.rows) for j in range(M.cols) if not _atomic(M[i, j])]
        if not candidates:
            break
        _, i, j = max(candidates)
        e, t = M[i, j], new()
        temps.append((t, e))
        M = M.xreplace({e: t}) if not e.is_Number else M.applyfunc(lambda x: t if x == e else x)
    return M, temps


def _named(x, new, temps):
    """A name for ``x``; a power keeps its exponent (``sqrt`` of a name, a name squared)."""
    if x.is_Pow and x.exp.is_Rational and not _atomic(x.base):
        return _named(x.base, new, temps) ** x.exp
    t = new()
    temps.append((t, x))
    return t


def _part(e, new, temps, limit):
    """``e`` with its widest proper part replaced by a name (appended to ``temps``); None when none is left."""
    if e.is_Pow and e.exp.is_Rational and not _atomic(e.base):
        return _named(e.base, new, temps) ** e.exp
    if isinstance(e, sympy.Mul):
        n, d = sympy.fraction(e)
        if not d.is_Number:
            wide = [x for x in (n, d) if not _atomic(x) and not x.is_Number and width(latex(x)) > limit / 2]
            if wide:
                rep = {x: _named(x, new, temps) for x in wide}
                return rep.get(n, n) / rep.get(d, d)
        factors = [f for f in e.args if not _atomic(f) and not f.is_Number]
        if factors:
            f = max(factors, key=lambda x: width(latex(x)))
            return e.xreplace({f: _named(f, new, temps)})
    if isinstance(e, sympy.Function) and e.args and not all(_atomic(a) for a in e.args):
        a = max((a for a in e.args if not _atomic(a)), key=lambda x: width(latex(x)))
        return e.xreplace({a: _named(a, new, temps)})
    return None


def lines(lhs: str, e, name=None, limit: float = LINE, temps=None) -> list[str]:
    r"""``lhs &= e`` as ``align*`` lines, each estimated at most ``limit`` pt wide.

    A sum is split at its top-level + (continued after ``\qquad``); a term still
    too wide, or a wide non-sum, gets a part named :math:`\xi_k` (a numerator,
    denominator, factor, radicand or argument), whose definition is appended to
    ``temps`` (when given) or written after ``e``'s lines. ``name`` (a sympy
    Symbol) is the name ``lhs`` prints, kept out of the new names.
    """
    own = temps is None
    temps = [] if own else temps
    taken = [t for t, _ in temps] + list(e.free_symbols if isinstance(e, sympy.Basic) else []) + (
        [name] if name is not None else [])
    new = _namer(taken)
    out = _lines(lhs, e, new, temps, limit)
    if own:
        i = 0
        while i < len(temps):  # definitions may add further names: a worklist
            t, d = temps[i]
            out += _lines(latex(t), d, new, temps, limit)
            i += 1
    return out


def _lines(lhs: str, e, new, temps, limit) -> list[str]:
    head = lhs + " &= "
    for _ in range(200):  # each round names one part; the bound stops pathological input
        s = latex(e)
        if width(head + s) <= limit or _atomic(e):
            return [head + s]
        if isinstance(e, sympy.Add):
            break
        smaller = _part(e, new, temps, limit)
        if smaller is None:
            return [head + s]
        e = smaller
    else:
        return [head + latex(e)]
    out, cur = [], head
    for k, term in enumerate(_terms(e)):
        while width(latex(term)) > limit - 40 and not _atomic(term):
            smaller = _part(term, new, temps, limit - 40)
            if smaller is None:
                break
            term = smaller
        s = latex(term)
        piece = s if k == 0 else (" - " + s[1:].lstrip() if s.startswith("-") else " + " + s)
        if k and width(cur + piece) > limit:
            out.append(cur)
            cur = "&\\qquad" + piece
        else:
            cur += piece
    out.append(cur)
    return out
