"""symclosure's documented defaults and limits, in one place (docs/limits.rst).

This module imports nothing, so the command line can show the defaults in
its help without loading a solver. The independent verifier keeps its own
limits (:mod:`symclosure.verify`), by design.
"""

from fractions import Fraction

__all__ = [
    "DASK_CONNECT_TIMEOUT",
    "MAX_ALGEBRAIC_DEGREE",
    "MAX_BOUNDARY_DEGREE",
    "MAX_COLUMNS",
    "MAX_DIGITS",
    "MAX_ENTRY_CHARS",
    "MAX_EXPONENT",
    "MAX_INPUT_BYTES",
    "MAX_MINORS",
    "MAX_NESTING",
    "MAX_OPERATORS",
    "MAX_PI_DENOMINATOR",
    "MAX_ROWS",
    "MAX_SERIES_ORDER",
    "MAX_STEP_DIGITS",
    "MAX_SUBSTITUTED_NODES",
    "MAX_SWEEP_POINTS",
    "PLOT_STEP",
    "SERIES_ORDER",
    "SWEEP_RETRIES",
]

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
#: Largest number of rows (constraints) of a matrix file.
MAX_ROWS = 5_000

# -- exact numbers (symclosure.exact.parse, symclosure.exact.sign) ------------------------

#: Longest text of one exact entry or expression (a matrix entry, a weight, a constraint phi), in characters.
MAX_ENTRY_CHARS = 10_000

#: Deepest nesting in one expression: parentheses, and runs of signs such as ``--1``.
MAX_NESTING = 100

#: Most operators (``+ - * / ** ^``) in one expression.
MAX_OPERATORS = 1_000

#: Most expression nodes of one expression of a model or constraint-system file with its
#: ``[definitions]`` substituted (counted before substituting, each definition once): a chain
#: ``d_k = d_{k-1}*d_{k-1} + d_{k-1}`` doubles at each line, and 20 lines of 1 kB ran for minutes.
MAX_SUBSTITUTED_NODES = 40_000

#: Most decimal digits of an integer in an entry: written out, as the numerator or denominator of
#: a decimal (``1e-30`` has 31), or produced by an integer power such as ``10**500``.
#: Python itself refuses more than 4,300 digits; exact roots of larger integers take minutes.
MAX_DIGITS = 1_000

#: Largest exponent in a decimal (``1e-3``) or in a power (``x**12``); a larger one is refused
#: before anything expands it.
MAX_EXPONENT = 10_000

#: Largest degree bound of an algebraic number on which the sign oracle runs its exact zero tests
#: (cyclotomic reduction, Liouville separation bound); ``cos(2*pi/n)`` has degree up to n/2, ``sqrt``
#: doubles it. Above it, only Arb balls and exact cancellation decide, else the sign is undecidable
#: (never a guess).
MAX_ALGEBRAIC_DEGREE = 200

# -- order 2 (symclosure.order2) -----------------------------------------------------------

#: Highest Taylor order of the escape paths at order 2 (``--series-order``).
MAX_SERIES_ORDER = 32

#: Most digits of the numerator or denominator of the neighbour-study step (``--step``).
MAX_STEP_DIGITS = 30

#: Largest denominator q of an angle p*pi/q in a matrix entry (``cos(2*pi/7)``). The independent
#: verifier refuses larger ones (its own MAX_PI_DENOMINATOR), so certify refuses them first.
MAX_PI_DENOMINATOR = 10**7

#: Most points in one sweep (the product of the axes' N); a sweep is also refused when its
#: table would not fit in half the free memory.
MAX_SWEEP_POINTS = 100_000_000

#: Seconds to reach a Dask scheduler before ``sweep --dask ADDRESS`` is refused.
DASK_CONNECT_TIMEOUT = 5

#: Times a sweep chunk is re-run after its worker died.
SWEEP_RETRIES = 3

#: Most r x r minors of M(x) computed for one boundary study (r the generic rank of M).
MAX_MINORS = 5_000

#: Highest degree of a minor (or denominator) whose real roots a boundary study isolates
#: (a Chebyshev minor of degree 61, 60 real roots in [-1, 1], takes about 3.5 s of CPU; 101: 11 s, 151: 37 s).
MAX_BOUNDARY_DEGREE = 64
