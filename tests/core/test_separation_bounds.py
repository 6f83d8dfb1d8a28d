"""Separation bounds too large for any zero test are refused, never handed to GMP (which aborts).

A 12 x 3 matrix at the real root of 12 x^3 - 10 x^2 - 3 x + 15, written by radicals (found by a
boundary study of random linear matrices), once killed the process with "gmp: overflow in mpz
type" while bounding the entries' separation: the norm bound of a cube root's inverse was
converted to an integer of astronomically many digits.
"""

import json
import pathlib
import subprocess
import sys

import sympy
from flint import arb

from symclosure.core import algebraic
from symclosure.errors import NotAlgebraicError

DATA = pathlib.Path(__file__).parent / "data" / "cubic_root_12x3.json"

_CERTIFY = """
import json, sys, sympy
from symclosure import certify
rows = json.load(open(sys.argv[1]))["M"]
print(certify(sympy.Matrix([[sympy.sympify(x) for x in row] for row in rows])).verdict.value)
"""


def test_a_huge_separation_bound_is_refused_as_not_algebraic():
    try:
        algebraic._int_up(arb(2) ** (algebraic._HUGE_BITS + 1))
    except NotAlgebraicError as exc:
        assert "separation bound above 2^" in str(exc)
    else:
        raise AssertionError("a bound past the limit was converted")
    assert algebraic._int_up(arb(5) / 2) == 3


def test_the_cubic_root_matrix_is_decided_in_a_process_that_survives():
    # In a child: before the fix the whole interpreter died with SIGSEGV.
    out = subprocess.run([sys.executable, "-c", _CERTIFY, str(DATA)], capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stderr[-500:]
    verdict = out.stdout.strip()
    assert verdict in ("form-closed", "not-form-closed", "undetermined")
    # Independently of the certifier: the rounded matrix has positive weights on its rows summing to ~0
    # only if form-closed; check the verdict against a float LP hint, used here as a test oracle only.
    rows = json.loads(DATA.read_text())["M"]
    A = [[float(sympy.sympify(x)) for x in row] for row in rows]
    from scipy.optimize import linprog

    res = linprog([0.0] * len(A), A_eq=list(map(list, zip(*A))), b_eq=[0.0] * 3, bounds=[(1, None)] * len(A),
                  method="highs")
    assert (verdict == "form-closed") == (res.status == 0)
