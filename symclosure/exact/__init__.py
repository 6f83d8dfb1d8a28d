"""Exact numbers: the one reader of exact values, FLINT linear algebra, Arb balls, and the one sign/zero oracle.

* :mod:`.parse` — exact values from text and Python objects (never a float);
* :mod:`.linalg` — rank, kernels and solves over Q (FLINT);
* :mod:`.interval` — Arb balls of exact expressions;
* :mod:`.sign` — the proved sign of an exact real number: every sign and zero
  decision of symclosure outside the verifier goes through it.
"""
