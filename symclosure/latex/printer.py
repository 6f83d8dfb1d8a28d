r"""The paper's notation as a sympy LaTeX printer.

:class:`SymclosureLatexPrinter` is a subclass of sympy's
:class:`~sympy.printing.latex.LatexPrinter` whose notation reads like Krut et
al. (2010): ``theta_1_2`` is :math:`\theta_{1,2}`, joint velocities are dotted
(:math:`\dot\theta_{1,2}`, :math:`\dot u_x`), matrices are ``bmatrix``
environments and matrix symbols are bold. Its one public function is :func:`latex`.

Examples
--------
>>> import sympy
>>> theta = sympy.Symbol("theta_2_1", real=True)
>>> latex(3 * sympy.cos(theta) + 1)
'3 \\cos{\\left(\\theta_{2,1} \\right)} + 1'
>>> latex(sympy.Matrix([[1, sympy.Rational(-1, 2)]]))
'\\begin{bmatrix}1 & - \\frac{1}{2}\\end{bmatrix}'
>>> latex(velocity("u_x")), latex(velocity("theta_1_1"))
('\\dot{u}_{x}', '\\dot{\\theta}_{1,1}')
"""

from __future__ import annotations

import sympy
from sympy.core.function import AppliedUndef
from sympy.printing.latex import LatexPrinter, translate

__all__ = ["TIME", "SymclosureLatexPrinter", "latex", "velocity"]

#: Time, the variable of the dotted velocities.
TIME = sympy.Symbol("t", real=True)


# --------------------------------------------------------------------------- the printer


def _part(text: str) -> str:
    """One piece of a name: Greek letters by name, several letters upright."""
    t = translate(text)
    if t == text and len(text) > 1 and not text.isdigit():
        return r"\mathrm{" + text.replace("_", r"\_") + "}"
    return t


def _name(name: str) -> str:
    r"""``theta_1_2`` -> ``\theta_{1,2}``; ``u_x`` -> ``u_{x}``; ``k_1_f1`` -> ``k_{1,\mathrm{f1}}``."""
    base, *subs = name.split("_")
    if not base or any(not s for s in subs):
        return r"\mathrm{" + name.replace("_", r"\_") + "}"
    out = _part(base)
    if subs:
        out += "_{" + ",".join(_part(s) for s in subs) + "}"
    return out


def _dotted(name: str, order: int) -> str:
    accent = {1: r"\dot", 2: r"\ddot"}[order]
    base, *subs = name.split("_")
    if not base or any(not s for s in subs):
        return accent + "{" + _name(name) + "}"
    out = accent + "{" + _part(base) + "}"
    if subs:
        out += "_{" + ",".join(_part(s) for s in subs) + "}"
    return out


class SymclosureLatexPrinter(LatexPrinter):
    r"""sympy's LaTeX printer with the notation of Krut et al. (2010).

    * symbols: ``theta_1_2`` as :math:`\theta_{1,2}` (the parts of a name
      after the first are the subscripts, separated by commas), unless
      ``symbol_names`` says otherwise;
    * velocities: the time derivative of an undefined function of
      :data:`TIME` (see :func:`velocity`) is dotted, :math:`\dot\theta_{1,2}`;
    * matrices: ``bmatrix`` (an ``array`` past amsmath's 10 columns), matrix
      symbols in bold (:math:`\boldsymbol M`).
    """

    def _print_Symbol(self, expr, style="plain"):
        names = self._settings["symbol_names"]
        if expr in names:
            return names[expr]
        return _name(expr.name)

    def _print_Derivative(self, expr):
        f = expr.expr
        if isinstance(f, AppliedUndef) and f.args == (TIME,) and len(expr.variable_count) == 1:
            var, order = expr.variable_count[0]
            if var == TIME and order in (1, 2):
                return _dotted(f.func.__name__, order)
        return super()._print_Derivative(expr)

    def _print_Function(self, expr, exp=None):
        if isinstance(expr, AppliedUndef) and expr.args == (TIME,):
            out = _name(expr.func.__name__)
            return out if exp is None else f"{out}^{{{exp}}}"
        return super()._print_Function(expr, exp)

    def _print_MatrixBase(self, expr):
        if expr.rows == 0 or expr.cols == 0:
            return r"\boldsymbol{0}_{" + f"{expr.rows}\\times {expr.cols}" + "}"
        body = r" \\ ".join(" & ".join(self._print(expr[i, j]) for j in range(expr.cols)) for i in range(expr.rows))
        if expr.cols <= 10:  # amsmath's MaxMatrixCols
            return r"\begin{bmatrix}" + body + r"\end{bmatrix}"
        return r"\left[\begin{array}{" + "c" * expr.cols + "}" + body + r"\end{array}\right]"

    _print_Matrix = _print_MatrixBase
    _print_MutableDenseMatrix = _print_MatrixBase
    _print_ImmutableMatrix = _print_MatrixBase
    _print_ImmutableDenseMatrix = _print_MatrixBase

    def _print_MatrixSymbol(self, expr, style="plain"):
        return r"\boldsymbol{" + _name(expr.name) + "}"


def latex(expr, symbol_names=None, **settings) -> str:
    r"""LaTeX of a sympy expression or matrix in the notation of the paper.

    Parameters
    ----------
    expr : sympy expression, matrix or number
    symbol_names : dict, optional
        Symbol -> LaTeX, overriding the default naming (``theta_1_2`` ->
        :math:`\theta_{1,2}`).
    **settings
        Further settings of sympy's :class:`~sympy.printing.latex.LatexPrinter`.

    Examples
    --------
    >>> import sympy
    >>> latex(sympy.Symbol("psi_z") + sympy.sqrt(3) / 2)
    '\\psi_{z} + \\frac{\\sqrt{3}}{2}'
    >>> latex(sympy.MatrixSymbol("M", 3, 3))
    '\\boldsymbol{M}'
    >>> x = sympy.Symbol("x")
    >>> latex(x**2, symbol_names={x: r"\xi"})
    '\\xi^{2}'
    """
    if symbol_names:
        settings["symbol_names"] = dict(symbol_names)
    return SymclosureLatexPrinter(settings).doprint(sympy.sympify(expr) if not isinstance(expr, sympy.Basic)
                                                    and not isinstance(expr, sympy.MatrixBase) else expr)


def velocity(name: str) -> sympy.Derivative:
    r"""The velocity of a coordinate, printed dotted by :func:`latex`: ``u_x`` -> :math:`\dot u_x`.

    >>> velocity("x_1")
    Derivative(x_1(t), t)
    """
    return sympy.Derivative(sympy.Function(name)(TIME), TIME)
