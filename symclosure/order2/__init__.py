"""Beyond first order (§V): constraint functions, contact curvature, the exact second-order test.

* :mod:`.constraints` — a grasp as its unilateral constraint functions;
* :mod:`.curvature` — contact gap functions from curvature radii;
* :mod:`.systemfile` — constraint-system TOML files;
* :mod:`.second_order` — the exact second-order test and its certificate;
* :mod:`.neighbours` — the paper's §V neighbour study (a heuristic, not a proof).
"""
