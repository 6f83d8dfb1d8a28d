"""LaTeX: the paper's notation as a sympy printer, and derivation documents of hand models.

:mod:`~symclosure.latex.printer` (:func:`latex`, :class:`SymclosureLatexPrinter`),
:mod:`~symclosure.latex.document` (:func:`derivation_document`, :func:`write_derivation`,
:func:`regenerate`) and :mod:`~symclosure.latex.comparisons` (which model reproduces which
printed equation, read from ``derivations/paper_comparisons.toml``). Regenerate the
checked-in derivations with ``python -m symclosure.latex --regenerate``.
"""

from symclosure.latex.document import (
    DERIVATIONS,
    derivation_document,
    derive_command,
    paper_outcomes,
    regenerate,
    write_derivation,
)
from symclosure.latex.printer import TIME, SymclosureLatexPrinter, latex, velocity

__all__ = [
    "DERIVATIONS",
    "TIME",
    "SymclosureLatexPrinter",
    "derivation_document",
    "derive_command",
    "latex",
    "paper_outcomes",
    "regenerate",
    "velocity",
    "write_derivation",
]
