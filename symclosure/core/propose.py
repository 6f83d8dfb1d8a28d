"""Float proposals (scipy's HiGHS): a guess that exact code then verifies.

Nothing here decides anything. :func:`propose_split` guesses which rows of M
are equalities on the whole cone, a motion strict on the others and weights on
the equalities; :mod:`symclosure.core.rational` rebuilds an exact certificate from the
guess and checks it exactly, and falls back to the exact solver when it fails.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import linprog

__all__ = ["Proposal", "propose_split"]


@dataclass(frozen=True)
class Proposal:
    """A float guess: ``equalities`` (row indices), ``motion`` and ``weights`` (float arrays)."""

    equalities: frozenset[int]
    motion: np.ndarray
    weights: np.ndarray


def propose_split(A: np.ndarray) -> Proposal | None:
    """Solve ``max sum t`` s.t. ``A w >= t``, ``0 <= t <= 1`` (w free) with HiGHS.

    By the cone property the optimum has ``t_i = 1`` exactly off the implicit
    equalities E and ``t_i = 0`` on E; the LP dual gives weights ``y >= 0`` with
    ``y^T A = 0`` and ``y_i >= 1`` on E. Returns None if HiGHS fails.

    >>> p = propose_split(np.array([[1., -1, 0], [-1, 0, 1], [0, 1, -1]]))
    >>> sorted(p.equalities)
    [0, 1, 2]
    """
    n, g = A.shape
    # Variables x = (w, t); constraints -A w + t <= 0.
    c = np.concatenate([np.zeros(g), -np.ones(n)])
    A_ub = np.hstack([-A, np.eye(n)])
    bounds = [(None, None)] * g + [(0.0, 1.0)] * n
    res = linprog(c, A_ub=A_ub, b_ub=np.zeros(n), bounds=bounds, method="highs")
    if res.status != 0:
        return None
    w, t = res.x[:g], res.x[g:]
    weights = -np.asarray(res.ineqlin.marginals)  # HiGHS marginals are <= 0 for <= rows of a min
    equalities = frozenset(int(i) for i in np.flatnonzero(t < 0.5))
    return Proposal(equalities=equalities, motion=w, weights=weights)
