"""symclosure: exact, certified form-closure of grasps, underactuated hands included.

The layers, in the order data flows (docs/architecture.rst):

* :mod:`symclosure.exact` — exact parsing, FLINT linear algebra, Arb balls and
  the one sign/zero oracle;
* :mod:`symclosure.model` — hands and grasps: J, X, K, P, S and M (eq. 11-35);
* :mod:`symclosure.core` — first order: the verdict and its certificate (eq. 36-38);
* :mod:`symclosure.order2` — constraint functions and the exact second-order test;
* :mod:`symclosure.verify` — the independent verifier (shares no code with the rest);
* :mod:`symclosure.catalogue`, :mod:`symclosure.latex`, :mod:`symclosure.report`,
  :mod:`symclosure.plot` and :mod:`symclosure.cli` — what users read.

The names below are loaded on first use (PEP 562), so ``import symclosure``
is fast and ``symclosure --version`` imports no solver.

>>> from symclosure import certify
>>> certify([[1], [-1]], columns=["u_x"]).verdict.value   # Fig. 3a
'form-closed'
"""

from __future__ import annotations

from symclosure import _legacy
from symclosure._lazy import lazy_names

__version__ = "0.2.0"

#: public name -> the module that defines it
_HOMES = {
    "Certificate": "symclosure.core.certificate",
    "Certification": "symclosure.core.certificate",
    "FreeCone": "symclosure.core.certificate",
    "Undecided": "symclosure.core.certificate",
    "Verdict": "symclosure.core.certificate",
    "Terminated": "symclosure.errors",
    "certify": "symclosure.core.dispatch",
    "sweep": "symclosure.sweep",
    "CheckResult": "symclosure.verify.result",
    "check_report": "symclosure.verify.rational",
    "CertificateError": "symclosure.errors",
    "FloatInputError": "symclosure.errors",
    "InputError": "symclosure.errors",
    "LimitError": "symclosure.errors",
    "NotAlgebraicError": "symclosure.errors",
    "ShapeError": "symclosure.errors",
    "SignUndecidable": "symclosure.errors",
    "SymclosureError": "symclosure.errors",
    "UnsupportedEntryError": "symclosure.errors",
}

__all__ = sorted(_HOMES)

_legacy.install()


__getattr__, __dir__ = lazy_names(__name__, _HOMES, globals())
