"""Design sweeps (issue 13): the exact verdict of a hand model over a grid of configurations and parameters.

* :mod:`symclosure.sweep.grid` — ``--vary NAME=A..B:N`` into exact rational grids;
* :mod:`symclosure.sweep.point` — one point: loops, contacts, verdict (order 1, then 2), margin, digest;
* :mod:`symclosure.sweep.runner` — a local process pool or a Dask cluster, chunk by chunk;
* :mod:`symclosure.sweep.store` — atomic chunk files, so a sweep resumes;
* :mod:`symclosure.sweep.driver` — :func:`sweep`, which returns a pandas DataFrame;
* :mod:`symclosure.sweep.picture` — the 1-D strip and the 2-D verdict map.

The package is itself callable: ``symclosure.sweep(model, grid)`` calls
:func:`symclosure.sweep.driver.sweep`, and ``symclosure.sweep`` stays this package
however it was reached first (``import symclosure.sweep`` or the facade), so
``symclosure.sweep.grid`` and the call both work (docs/sweeps.rst).
"""

from __future__ import annotations

import sys
import types

from symclosure.sweep import driver
from symclosure.sweep.driver import plan, run_plan
from symclosure.sweep.grid import Axis, Grid, parse_vary

__all__ = ["Axis", "Grid", "parse_vary", "plan", "run_plan"]


class _CallablePackage(types.ModuleType):
    """``symclosure.sweep(...)`` calls :func:`symclosure.sweep.driver.sweep` (package and function share the name)."""

    def __call__(self, *args, **kwargs):
        return driver.sweep(*args, **kwargs)


sys.modules[__name__].__class__ = _CallablePackage
#: this package, callable (what ``symclosure.sweep`` resolves to through the facade)
sweep = sys.modules[__name__]
