"""The margin's shortcuts (issue 13, speed) change no answer: signs, the reused parsed M, the JSON written once."""

import json
from fractions import Fraction as F

import pytest
import sympy

from symclosure import certify
from symclosure.core import margin as mg
from symclosure.exact.sign import sign

S2, S3 = sympy.sqrt(2), sympy.sqrt(3)


@pytest.mark.parametrize("v", [
    S2 - 1, 1 - S2, sympy.Rational(-3, 7), sympy.Integer(0), sympy.Integer(5),
    S2 * S3 - sympy.sqrt(6),  # 0: no ball excludes it, so the oracle's exact zero test decides
    (S2 + 1) ** 2 - 3 - 2 * S2,  # 0 again, written otherwise
    sympy.sqrt(2 + S3) - (sympy.sqrt(6) + S2) / 2,  # a denested 0
    sympy.sqrt(10**12 + 1) - 10**6,  # positive, by 5e-7
    sympy.cos(sympy.pi / 7) - sympy.Rational(9, 10),
    F(-1, 3), 0, 7,
])
def test_signs_are_the_oracles(v):
    assert mg._sgn(v) == sign(v)


def test_the_certifications_parsed_matrix_is_reused_and_gives_the_same_margin():
    M = [[1, -1, 0], [-1, 0, 1], [0, S3 / 2, -S2 / 3]]  # irrational: the algebraic margin
    r = certify(M, columns=["u", "x1", "x2"])
    reused = mg.certified_margin(r.matrix, r)  # r.matrix is the parsed M: not parsed again
    fresh = mg.certified_margin(sympy.Matrix(M), r.verdict.value)
    assert reused.to_json() == fresh.to_json() and reused.value == fresh.value
    assert reused.value < 0 and "sqrt" in reused.to_json()["value"]


def test_to_json_is_written_once_and_each_call_gets_its_own_copy():
    m = mg.certified_margin([[1, -1, 0], [-1, 0, 1], [0, 1, 0], [0, 0, -1]], "form-closed")
    a = m.to_json()
    a["value"] = "tampered"
    a["matrix"][0][0] = "tampered"
    b = m.to_json()
    assert b["value"] == "1/4" and b["matrix"][0][0] == "1" and json.loads(json.dumps(b)) == b


def test_the_lp_in_flint_gives_the_fraction_solution():
    N = mg.normalised_rows([[F(2), F(-4), F(1, 3)], [F(-1), F(1, 7), F(0)], [F(0), F(3), F(-5)]])
    lp = mg.margin_problem(N, mg.MOTION)
    x, z, used = mg._solve(lp, "auto")
    assert all(type(v) is F for v in (*x, *z)) and mg._optimal(lp, x, z)
    x2, z2, _ = mg._solve(lp, "exact")  # cdd.gmp on Fractions: the same optimum
    assert x[-1] == x2[-1] and sum(b * v for b, v in zip(lp.rhs, z)) == sum(b * v for b, v in zip(lp.rhs, z2))
