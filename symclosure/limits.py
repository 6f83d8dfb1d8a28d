"""symclosure's documented defaults and limits, in one place (docs/limits.rst).

This module imports nothing, so the command line can show the defaults in
its help without loading a solver. The independent verifier keeps its own
limits (:mod:`symclosure.verify`), by design.
"""

from fractions import Fraction

__all__ = ["MAX_COLUMNS", "MAX_INPUT_BYTES", "MAX_ROWS", "PLOT_STEP", "SERIES_ORDER"]

#: Default Taylor order of the escape paths tried at order 2 (``--series-order``).
SERIES_ORDER = 4

#: Default step of the neighbour configurations drawn by ``symclosure plot`` (``--step``).
PLOT_STEP = Fraction(1, 5)

#: Largest input file read (matrix, model, constraint system, catalogue, report), in bytes.
MAX_INPUT_BYTES = 10_000_000

#: Largest matrix file accepted: columns (g, grasp motion components) and rows (constraints).
#: The exact core is measured up to 200 x 300 (benchmarks/); these bounds refuse, before any work,
#: inputs whose exact certificates could not be built in reasonable time and memory.
MAX_COLUMNS = 1_000
MAX_ROWS = 5_000
