"""LaTeX: the paper's notation as a sympy printer, and derivation documents of hand models.

See :mod:`symclosure.latex.derivation`. Regenerate the checked-in derivations with
``python -m symclosure.latex --regenerate``.
"""

from symclosure.latex.derivation import *  # noqa: F403
from symclosure.latex.derivation import __all__  # noqa: F401
