"""First order: the verdict on ``M w >= 0`` and its certificate (eq. 36-38).

* :mod:`.certificate` — the verdict and certificate data, and their JSON form;
* :mod:`.cone` — cdd.gmp: exact LPs and double description;
* :mod:`.propose` — HiGHS: float proposals, never a verdict;
* :mod:`.rational` — the rational path; :mod:`.algebraic` — irrational M;
* :mod:`.matrixfile` — matrices from JSON and CSV files;
* :mod:`.dispatch` — :func:`certify`, the one entry point.
"""
