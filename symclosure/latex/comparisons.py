r"""The paper's printed forms that a model reproduces, as data, and the exact comparisons behind the remarks.

``derivations/paper_comparisons.toml`` lists, for each model file, which
printed equation of Krut et al. (2010) it reproduces and how: ``exact``
(entry by entry), ``same-cone`` (same verdict and free cone
:math:`\{\dot w : \mathbf M \dot w \geq 0\}`), ``named-angles`` (a matrix
symbolic in named angles, such as eq. 56 in :math:`\theta_0, \theta_1,
\theta_2`, compared once the angles are read from the model's geometry) and
``row-factor`` (equal up to a positive factor of the last row, which changes
no verdict). :func:`compare` runs a model's comparisons and returns the
printed forms and the remarks; a remark's wording follows the computed
outcome, and when the exact zero test cannot decide
(:class:`~symclosure.errors.SignUndecidable`), the remark says so.

Every zero and sign here is decided by :mod:`symclosure.exact.sign`:

>>> same(sympy.sqrt(2) ** 2, 2), same(sympy.sqrt(2), 1)
(True, False)
>>> [c.equation for c in comparisons_for("fig3d.toml")]
['56', '47']
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path

import sympy
from sympy.parsing.sympy_parser import parse_expr

from symclosure.errors import InputError, SignUndecidable
from symclosure.exact.parse import ALLOWED_NAMES, parse_expression
from symclosure.exact.sign import sign, vanishes_identically
from symclosure.files import read_toml_tables
from symclosure.latex.printer import latex

__all__ = [
    "COMPARISONS_FILE",
    "Comparison",
    "DERIVATIONS",
    "HOW",
    "all_same",
    "compare",
    "comparisons_for",
    "load_comparisons",
    "outcomes",
    "printed_matrix",
    "row_factor",
    "same",
]

#: The repository's ``derivations/`` directory.
DERIVATIONS = Path(__file__).resolve().parents[2] / "derivations"
#: The data file: which model reproduces which printed equation, and how.
COMPARISONS_FILE = DERIVATIONS / "paper_comparisons.toml"
#: The kinds of comparison.
HOW = ("exact", "same-cone", "named-angles", "row-factor")
_TEXTS = ("agrees", "agrees_up_to_factor", "disagrees", "undecided", "transcendental", "convention",
          "free_line_text", "note")
_FIELDS = {"model", "equation", "symbol", "how", "at", "matrix", "angles", "optional", "block", "free_line",
           *_TEXTS}


@dataclass(frozen=True)
class Comparison:
    """One row of the data file: ``model`` reproduces eq. ``equation`` of the paper, compared ``how``."""

    model: str
    equation: str
    symbol: str
    how: str
    matrix: tuple[tuple[str, ...], ...]
    texts: tuple[tuple[str, str], ...]
    at: str = "configuration"
    angles: tuple[tuple[str, str], ...] = ()
    optional: bool = False
    free_line: str | None = None

    def text(self, key: str) -> str:
        """The remark text ``key`` ('' when the file has none)."""
        return dict(self.texts).get(key, "")


def load_comparisons(path=None) -> tuple[Comparison, ...]:
    """Read and validate the comparisons file (default :data:`COMPARISONS_FILE`)."""
    path = Path(path) if path is not None else COMPARISONS_FILE
    rows = read_toml_tables(path, "comparison")
    out = []
    for i, raw in enumerate(rows, 1):
        out.append(_comparison(raw, f"{path}: comparison #{i}"))
    return tuple(out)


def _comparison(raw, where: str) -> Comparison:
    if not isinstance(raw, dict):
        raise InputError(f"{where}: expected a table")
    unknown = sorted(set(raw) - _FIELDS)
    if unknown:
        raise InputError(f"{where}: unknown field {unknown[0]!r}; expected one of {sorted(_FIELDS)}")
    for key in ("model", "equation", "symbol", "how", "agrees", "undecided"):
        if not isinstance(raw.get(key), str):
            raise InputError(f"{where}, field {key!r}: expected a string")
    if raw["how"] not in HOW:
        raise InputError(f"{where}, field 'how': expected one of {list(HOW)}, got {raw['how']!r}")
    matrix = raw.get("matrix")
    if (not isinstance(matrix, list) or not matrix or not all(isinstance(r, list) for r in matrix)
            or len({len(r) for r in matrix}) != 1 or not all(isinstance(x, str) for r in matrix for x in r)):
        raise InputError(f"{where}, field 'matrix': expected rows of equal length of exact entries as strings")
    angles = raw.get("angles", {})
    if not isinstance(angles, dict) or not all(isinstance(v, str) for v in angles.values()):
        raise InputError(f"{where}, field 'angles': expected a table of 'sin(theta_i)' = expression")
    if raw["how"] == "named-angles" and not angles:
        raise InputError(f"{where}, field 'angles': a named-angles comparison needs the angles' sines and cosines")
    texts = tuple((k, raw[k]) for k in _TEXTS if k in raw)
    if not all(isinstance(v, str) for _, v in texts):
        raise InputError(f"{where}: every remark text must be a string")
    comp = Comparison(model=raw["model"], equation=raw["equation"], symbol=raw["symbol"], how=raw["how"],
                      matrix=tuple(tuple(r) for r in matrix), texts=texts, at=raw.get("at", "configuration"),
                      angles=tuple(angles.items()), optional=bool(raw.get("optional", False)),
                      free_line=raw.get("free_line"))
    printed_matrix(comp, where)  # every entry parses
    return comp


def comparisons_for(model_file: str, path=None) -> tuple[Comparison, ...]:
    """The comparisons of one model file name (``"fig3d.toml"``), in file order."""
    return tuple(c for c in load_comparisons(path) if c.model == model_file)


def _angle_symbols() -> dict:
    return {f"theta_{i}": sympy.Symbol(f"theta_{i}", real=True) for i in range(10)}


def printed_matrix(comp: Comparison, where: str = "", display: bool = False) -> sympy.Matrix:
    """The printed matrix; ``display``: unevaluated, so that it prints as the paper prints it."""
    names = _angle_symbols()
    rows = []
    for i, row in enumerate(comp.matrix):
        out = []
        for j, text in enumerate(row):
            e = parse_expression(text, f"{where or comp.model}: eq. {comp.equation}, entry ({i + 1}, {j + 1})", names)
            if display and e.free_symbols:
                # the text passed parse_expression's whitelist; read it again without evaluation
                e = parse_expr(text, local_dict={**ALLOWED_NAMES, **names}, evaluate=False,
                               global_dict={"__builtins__": {}, "Add": sympy.Add, "Mul": sympy.Mul,
                                            "Pow": sympy.Pow, "Integer": sympy.Integer})
            out.append(e)
        rows.append(out)
    return sympy.Matrix(rows)


# --------------------------------------------------------------------------- exact comparisons


def same(a, b) -> bool | None:
    """``a == b`` exactly: True, False, or None when it cannot be decided.

    A number is compared by the sign of ``a - b`` (:func:`symclosure.exact.sign.sign`;
    :class:`SignUndecidable` gives None, never "different"). With free symbols,
    an exact cancellation proves equality, and a nonzero rational function
    proves a difference; anything else is None.
    """
    d = sympy.radsimp(sympy.sympify(a) - sympy.sympify(b))
    if not d.free_symbols:
        try:
            return sign(d) == 0
        except SignUndecidable:
            return None
    if vanishes_identically(d):
        return True
    numerator = sympy.expand(sympy.fraction(sympy.together(d))[0])
    if numerator != 0 and numerator.is_polynomial(*d.free_symbols) and not numerator.has(sympy.Function):
        return False  # a nonzero polynomial numerator: not identically zero
    return None


def _all(values) -> bool | None:
    """Three-valued 'and': False wins, then None."""
    values = list(values)
    if any(v is False for v in values):
        return False
    return None if any(v is None for v in values) else True


def all_same(pairs) -> bool | None:
    """:func:`same` for every pair ``(a, b)``: True, False (some pair differs) or None (undecided)."""
    return _all(same(a, b) for a, b in pairs)


def row_factor(a: sympy.Matrix, b: sympy.Matrix):
    """``(f, outcome)``: outcome True when a = f b with f > 0 (rows), False when not, None when undecided."""
    try:
        j = next((j for j in range(b.cols) if sign(b[0, j]) != 0), None)
        if j is None:
            return None, _all(same(x, 0) for x in a)  # b = 0: a positive multiple only if a = 0
        f = sympy.radsimp(a[0, j] / b[0, j])
        if sign(f) <= 0:
            return None, False
    except SignUndecidable:
        return None, None
    outcome = _all(same(a[0, i], f * b[0, i]) for i in range(b.cols))
    return (f if outcome else None), outcome


def _matrices_same(A: sympy.Matrix, B: sympy.Matrix) -> bool | None:
    if A.shape != B.shape:
        return False
    return _all(same(A[i, j], B[i, j]) for i in range(A.rows) for j in range(A.cols))


def _num(x) -> sympy.Expr:
    return sympy.Rational(x.numerator, x.denominator) if isinstance(x, Fraction) else sympy.sympify(x)


def _span(cone):
    return sympy.Matrix([[_num(x) for x in v] for v in cone.lineality]).rref()[0] if cone.lineality else None


# --------------------------------------------------------------------------- the comparisons


_KEY = {True: "agrees", False: "disagrees", None: "undecided"}


def _algebraic(vals: dict) -> bool:
    return all(sympy.sympify(v).is_algebraic for v in vals.values())


def _form(comp: Comparison) -> tuple[str, str]:
    M = printed_matrix(comp, display=True)
    body = latex(M, order="none") if M.free_symbols else latex(M)
    return f"\\boldsymbol{{{comp.symbol}}}_{{\\text{{paper}}}} = " + body, comp.equation


def _say(comp: Comparison, key: str, factor=None) -> str:
    text = comp.text(key).replace("<convention>", comp.text("convention"))
    return text.replace("<factor>", latex(factor)) if factor is not None else text


def _exact(comp, model, M, result):
    printed = printed_matrix(comp)
    if comp.at == "symbolic":
        derived = model.matrix.matrix
    else:
        d = model.grasp.object.d if comp.symbol == "P" else M.cols
        derived = M[: printed.rows, :d]
    outcome = _matrices_same(derived, printed)
    text = _say(comp, _KEY[outcome])
    if comp.free_line and result is not None and result.free_cone is not None:
        line = tuple(Fraction(int(c == comp.free_line)) for c in model.matrix.columns)
        if result.free_cone.lineality == (line,) and result.free_cone.rays == ():
            text += comp.text("free_line_text")
    return outcome, text + comp.text("note")


def _same_cone(comp, model, M, result):
    from symclosure.core.dispatch import certify

    paper = certify(printed_matrix(comp))
    if result is None or result.free_cone is None:
        return None, _say(comp, "undecided")
    same_cone = (result.verdict == paper.verdict and _span(result.free_cone) == _span(paper.free_cone)
                 and result.free_cone.rays == paper.free_cone.rays == ())
    return same_cone, _say(comp, _KEY[same_cone]).replace("<verdict>", paper.verdict.value)


def _named_angles(comp, at: dict, M):
    names = {n: sympy.Symbol(n, real=True) for n in at}
    values = {names[n]: v for n, v in at.items()}
    theta = _angle_symbols()
    trig = {}
    for key, text in comp.angles:
        k = parse_expression(key, f"{comp.model}: angles", theta)
        trig[k] = sympy.radsimp(parse_expression(text, f"{comp.model}: angles.{key}", names).xreplace(values))
    printed = printed_matrix(comp).applyfunc(lambda e: sympy.expand_trig(sympy.expand(e)).xreplace(trig))
    last = printed.rows - 1
    f, factor_ok = row_factor(M.row(last), printed.row(last))
    rest = _all(same(M[i, j], printed[i, j]) for i in range(last) for j in range(printed.cols))
    outcome = _all([rest, factor_ok])
    if outcome is not True:
        return outcome, _say(comp, _KEY[outcome])
    return True, (_say(comp, "agrees") if same(f, 1) else _say(comp, "agrees_up_to_factor", f))


def _row_factor(comp, M):
    printed = printed_matrix(comp)
    last = printed.rows - 1
    if M.shape != printed.shape:
        return False, ""
    f, factor_ok = row_factor(M.row(last), printed.row(last))
    rest = _all(same(M[i, j], printed[i, j]) for i in range(last) for j in range(printed.cols))
    outcome = _all([rest, factor_ok])
    return outcome, _say(comp, _KEY[outcome], f)


def outcomes(model, M, vals: dict, result, definitions_at) -> list:
    """``[(comparison, outcome, remark)]`` for ``model`` at the configuration ``vals``.

    ``outcome`` is True (reproduced, as the comparison's ``how`` says), False
    (not) or None (the exact test could not decide, or the configuration is
    transcendental). ``M`` is the derived matrix there, ``result`` its
    certification (None when undecided) and ``definitions_at()`` the model's
    ``[definitions]`` at the configuration (called only when needed).
    """
    stem = Path(model.path).name if model.path else ""
    out: list = []
    algebraic = None
    for comp in comparisons_for(stem):
        if comp.at != "symbolic":
            algebraic = _algebraic(vals) if algebraic is None else algebraic
            if not algebraic:  # exact comparison needs algebraic values; say so, never guess
                out.append((comp, None, _say(comp, "transcendental") or _say(comp, "undecided")))
                continue
        if comp.how == "exact":
            outcome, text = _exact(comp, model, M, result)
        elif comp.how == "same-cone":
            outcome, text = _same_cone(comp, model, M, result)
        elif comp.how == "named-angles":
            try:
                outcome, text = _named_angles(comp, definitions_at(), M)
            except InputError:  # the model lacks a definition the angles need
                outcome, text = None, _say(comp, "undecided")
        else:
            outcome, text = _row_factor(comp, M)
        out.append((comp, outcome, text))
    return out


def compare(model, M, vals: dict, result, definitions_at) -> tuple[list, list]:
    """The printed forms ``[(latex, tag)]`` and remarks of ``model`` (see :func:`outcomes`).

    An ``optional`` comparison is shown only when it agrees or cannot be decided.
    """
    forms: list = []
    remarks: list = []
    for comp, outcome, text in outcomes(model, M, vals, result, definitions_at):
        if comp.optional and outcome is False:
            continue
        if comp.optional and outcome is None and not _algebraic(vals):
            continue
        forms.append(_form(comp))
        remarks.append(text)
    return forms, remarks
