"""Every exception symclosure raises on purpose, in one place.

Each also subclasses the matching built-in, as python-control's ``exception.py``
does, so ``except ValueError`` keeps working for callers that do not know
symclosure's own classes:

================================  ==========================================
:class:`SymclosureError`          base class (``Exception``)
:class:`InputError`               unreadable input (``ValueError``)
:class:`ShapeError`               wrong shape (an :class:`InputError`)
:class:`LimitError`               a documented size limit exceeded (an :class:`InputError`)
:class:`UnsupportedEntryError`    an entry this path does not support (``NotImplementedError`` too)
:class:`FloatInputError`          a float where an exact number is needed (``TypeError``)
:class:`SignUndecidable`          a sign that could not be proved (``ArithmeticError``)
:class:`NotAlgebraicError`        a number that is not algebraic (``ArithmeticError``)
:class:`CertificateError`         a proof that fails its independent check (``AssertionError``)
:class:`WorkerLost`               a sweep's worker process died again and again (``RuntimeError``)
:class:`Terminated`               SIGTERM received (a ``KeyboardInterrupt``, not an ``Exception``)
================================  ==========================================

No class is named like one of sympy's (sympy has ``NotAlgebraic``).

>>> issubclass(UnsupportedEntryError, InputError), issubclass(UnsupportedEntryError, NotImplementedError)
(True, True)
"""

__all__ = [
    "CertificateError",
    "FloatInputError",
    "InputError",
    "LimitError",
    "NotAlgebraicError",
    "ShapeError",
    "SignUndecidable",
    "SymclosureError",
    "Terminated",
    "UnsupportedEntryError",
    "WorkerLost",
]


class SymclosureError(Exception):
    """Base class of every error symclosure raises on purpose."""


class InputError(SymclosureError, ValueError):
    """Input that cannot be read: the message names the place and what was expected."""


class ShapeError(InputError):
    """A matrix, vector or table with the wrong shape (ragged, empty, mismatched)."""


class LimitError(InputError):
    """Input over one of symclosure's documented limits (size, digits, degree, order).

    The message names the limit, the value found, and how to raise the limit
    where that is allowed.
    """


class UnsupportedEntryError(InputError, NotImplementedError):
    """An exact entry that this path cannot handle (for example an irrational one on the rational path)."""


class FloatInputError(SymclosureError, TypeError):
    """A Python or NumPy float was given where an exact number is required."""


class SignUndecidable(SymclosureError, ArithmeticError):
    """The sign of a (transcendental) number could not be proved."""


class NotAlgebraicError(SymclosureError, ArithmeticError):
    """A number that is not (provably) algebraic where an algebraic one is needed."""


class CertificateError(SymclosureError, AssertionError):
    """A certificate failed its independent exact check.

    Raised by :func:`symclosure.certify` only if symclosure itself is wrong:
    a verdict whose proof does not check is never reported.
    """


class WorkerLost(SymclosureError, RuntimeError):
    """A sweep's worker process died on the same points more than ``SWEEP_RETRIES`` times (out of memory?).

    Not bad input: the command line exits with status 75 (EX_TEMPFAIL); the finished
    chunks are kept, so ``--resume DIR`` goes on from them.
    """


class Terminated(KeyboardInterrupt):
    """SIGTERM arrived: the command line turns the signal into this exception.

    It is a :class:`KeyboardInterrupt` and deliberately not an :class:`Exception`
    (so not a :class:`SymclosureError` either): every ``finally`` that cleans up
    after Ctrl-C (child processes, partial output files) cleans up after SIGTERM
    too, and no ``except Exception`` can swallow it.
    """
