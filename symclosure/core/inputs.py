"""What :func:`symclosure.certify` accepts besides an exact matrix: grasp objects and rationalised floats.

* A :class:`~symclosure.model.hand.Grasp`, a :class:`~symclosure.model.modelfile.Model`
  or a :class:`~symclosure.model.hand.GraspMatrix`: M (eq. 34) is derived by
  :mod:`symclosure.model` and evaluated exactly at the configuration ``at``
  (:func:`grasp_matrix`).
* Floats (Python or NumPy) only with an explicit ``rationalize``
  (:func:`rationalize_matrix`): ``"exact"`` takes the binary value of each
  float exactly (:meth:`fractions.Fraction.from_float`), an integer ``N`` the
  nearest fraction with denominator at most N
  (:meth:`fractions.Fraction.limit_denominator`). Either way the floats are
  replaced *before* anything is decided, and the answer says so in its
  ``rationalized`` attribute and its notes. Without ``rationalize`` a float is
  refused (:class:`~symclosure.errors.FloatInputError`).

>>> rationalize_matrix([[0.5, 1], [0.1, "1/3"]], "exact")[0][1][0]
Fraction(3602879701896397, 36028797018963968)
>>> rationalize_matrix([[0.1, 1]], 1000)
([[Fraction(1, 10), 1]], 'rationalize=1000: 1 float entry replaced by the nearest fraction with denominator <= 1000')
"""

from __future__ import annotations

import math
import numbers
from fractions import Fraction
from typing import Mapping

from symclosure.errors import FloatInputError, InputError

__all__ = ["grasp_matrix", "is_grasp", "rationalize_matrix", "rationalize_value"]


def _check_mode(rationalize) -> None:
    if rationalize == "exact" and isinstance(rationalize, str):
        return
    if isinstance(rationalize, numbers.Integral) and not isinstance(rationalize, bool) and rationalize >= 1:
        return
    raise InputError(f"rationalize={rationalize!r}: expected \"exact\" (the binary value of each float) or a "
                     f"maximum denominator, an integer >= 1 (Fraction.limit_denominator)")


def _sympy_float(x) -> bool:
    return type(x).__module__.startswith("sympy") and type(x).__name__ == "Float"


def _is_float(x) -> bool:
    if isinstance(x, float) or _sympy_float(x):
        return True
    dtype = getattr(x, "dtype", None)  # a NumPy scalar
    return dtype is not None and getattr(dtype, "kind", "") == "f" and getattr(x, "ndim", 1) == 0


def rationalize_value(x, rationalize, where: str = "value"):
    """One float as a Fraction, by the rule ``rationalize`` (other values are returned unchanged).

    >>> rationalize_value(0.25, "exact"), rationalize_value(2 / 3, 10), rationalize_value("1/3", 10)
    (Fraction(1, 4), Fraction(2, 3), '1/3')
    >>> rationalize_value(float("nan"), "exact", "row 0, column 1")
    Traceback (most recent call last):
      ...
    symclosure.errors.InputError: row 0, column 1: nan is not finite; expected a finite float to rationalise
    """
    if not _is_float(x):
        return x
    if _sympy_float(x):  # its own binary value, at its own precision
        if not x.is_finite:
            raise InputError(f"{where}: {x} is not finite; expected a finite float to rationalise")
        import sympy

        q = sympy.Rational(x)
        exact = Fraction(int(q.p), int(q.q))
    else:
        f = float(x)
        if not math.isfinite(f):
            raise InputError(f"{where}: {f!r} is not finite; expected a finite float to rationalise")
        exact = Fraction(f)
    return exact if rationalize == "exact" else exact.limit_denominator(int(rationalize))


def _describe(count: int, rationalize, what: tuple = ("float entry", "float entries")) -> str:
    entries = f"{count} {what[0] if count == 1 else what[1]}"
    if rationalize == "exact":
        return f"rationalize='exact': {entries} replaced by {'its' if count == 1 else 'their'} exact binary value"
    return f"rationalize={rationalize}: {entries} replaced by the nearest fraction with denominator <= {rationalize}"


def rationalize_matrix(M, rationalize):
    """M with every float entry rationalised, and a note saying what was done (None if nothing was).

    ``rationalize=None`` returns M unchanged (floats are then refused by
    :func:`symclosure.exact.parse.exact_matrix`). Complex entries are refused.
    """
    if rationalize is None:
        return M, None
    _check_mode(rationalize)
    if hasattr(M, "ndim") and hasattr(M, "tolist"):  # a NumPy array
        kind = M.dtype.kind
        if kind == "c":
            raise FloatInputError(f"got a NumPy array of dtype {M.dtype}; complex entries cannot be rationalised")
        if M.ndim != 2:
            return M, None  # exact_matrix names the shape problem
        rows = M.tolist() if kind != "O" else [list(r) for r in M]
    elif isinstance(M, (list, tuple)):
        rows = M
    elif type(M).__module__.startswith("sympy") and hasattr(M, "tolist") and hasattr(M, "shape"):
        rows = M.tolist()  # a sympy Matrix: its Float entries
    else:
        return M, None  # something exact_matrix refuses by name
    count = 0
    out = []
    for i, row in enumerate(rows):
        if not isinstance(row, (list, tuple)):
            return M, None  # exact_matrix names it
        new = []
        for j, x in enumerate(row):
            y = rationalize_value(x, rationalize, f"row {i}, column {j}")
            count += y is not x
            new.append(y)
        out.append(new)
    return out, (_describe(count, rationalize) if count else None)


def is_grasp(obj) -> bool:
    """Whether ``obj`` is a grasp object of :mod:`symclosure.model` (Grasp, Model or GraspMatrix)."""
    if not type(obj).__module__.startswith("symclosure.model"):
        return False
    from symclosure.model.hand import Grasp, GraspMatrix
    from symclosure.model.modelfile import Model

    return isinstance(obj, (Grasp, GraspMatrix, Model))


def _assignments(at) -> dict:
    if at is None:
        return {}
    if isinstance(at, str):
        at = [at]
    if isinstance(at, Mapping):
        return {str(k): v for k, v in at.items()}
    if isinstance(at, (list, tuple)) and all(isinstance(x, str) for x in at):
        from symclosure.model.modelfile import parse_assignments

        return parse_assignments(at, "at")
    raise InputError(f"at={at!r}: expected a mapping of coordinate names to exact values "
                     "(e.g. {'x_1': '-1/2', 'theta_1': '30 deg'}) or strings such as 'x_1=-1/2'")


def grasp_matrix(obj, at=None, rationalize=None):
    """M of a grasp object at the configuration ``at``: (sympy matrix, columns, rows, name, note).

    For a :class:`~symclosure.model.modelfile.Model`, ``at`` updates the file's
    configuration; for a Grasp or GraspMatrix it is the whole configuration.
    A Grasp is derived on every call; derive it once with
    :func:`symclosure.model.constraint_matrix` and pass the GraspMatrix to
    certify many configurations.
    """
    from symclosure.model.hand import Grasp, constraint_matrix
    from symclosure.model.modelfile import Model

    values = _assignments(at)
    note = None
    if rationalize is not None:
        _check_mode(rationalize)
        count = 0
        for k, v in list(values.items()):
            values[k] = rationalize_value(v, rationalize, f"at[{k!r}]")
            count += values[k] is not v
        if count:
            note = _describe(count, rationalize, ("float configuration value", "float configuration values"))
    if isinstance(obj, Model):
        gm, name, configuration = obj.matrix, obj.name or obj.grasp.name, obj.configuration_with(values)
    elif isinstance(obj, Grasp):
        gm, name, configuration = constraint_matrix(obj), obj.name, values
    else:
        gm, name, configuration = obj, "", values
    M = gm.at(configuration)
    return M, tuple(gm.columns), tuple(gm.rows), name, note
