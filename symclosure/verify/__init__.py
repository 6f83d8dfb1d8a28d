"""The independent verifier: re-checks every verdict from its certificate alone.

It shares no code with the rest of symclosure: it imports only the standard
library and, for irrational matrices and order 2, sympy, python-flint and
mpmath (``tests/test_architecture.py`` enforces this). Its modules:

* :mod:`.rational` — first-order reports on rational M (fractions only);
* :mod:`.irrational` — first-order reports on irrational M (Arb balls, exact zero tests);
* :mod:`.order2` — second-order reports;
* :mod:`.fields` — every field of a first-order report checked or refused;
* :mod:`.inputs` — its own readers of reports, matrix files and constraint-system files;
* :mod:`.expressions` — its own bounded reader of exact expressions;
* :mod:`.result` — :class:`CheckResult`.

What it trusts, what it does not, and its limits: ``docs/threat_model.rst``.

Names are loaded on first use, so checking a rational report imports no sympy.
"""

from __future__ import annotations

import importlib

_HOMES = {
    "CheckResult": "symclosure.verify.result",
    "check_report": "symclosure.verify.rational",
    "check_irrational_report": "symclosure.verify.irrational",
    "check_second_order_report": "symclosure.verify.order2",
}

__all__ = sorted(_HOMES)


def __getattr__(name: str):
    home = _HOMES.get(name)
    if home is None:
        raise AttributeError(f"module 'symclosure.verify' has no attribute {name!r}")
    return getattr(importlib.import_module(home), name)
