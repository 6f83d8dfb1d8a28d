"""The names of ``symclosure.latex.derivation`` (0.2), kept for one release: the module was split.

The printer is :mod:`symclosure.latex.printer`, the document
:mod:`symclosure.latex.document`, the paper comparisons
:mod:`symclosure.latex.comparisons`; import from :mod:`symclosure.latex`.
"""

from symclosure.latex.document import (
    DERIVATIONS,
    derivation_document,
    derive_command,
    main,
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
    "main",
    "regenerate",
    "velocity",
    "write_derivation",
]
