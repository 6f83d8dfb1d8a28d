"""Values at w0 are bounded before they are evaluated (adversarial finding F12).

y*(((x + 1)**2 + 1)**2 ... + 1), K squarings, is about 0.6 * 2**K bits at x = 0: with K = 26 (a 0.3 kB report)
the verifier evaluated a 40-million-bit integer for minutes. MAX_DIGITS bounds the numbers made at w0.
"""

import pytest

from symclosure.verify.expressions import MAX_DIGITS
from symclosure.verify.order2 import check_second_order_report


def _tower(k):
    t = "x + 1"
    for _ in range(k):
        t = f"({t})**2 + 1"
    return t


def _report(k):
    return {"verdict": "not-form-closed", "order": 2,
            "system": {"variables": ["x", "y"], "at": ["0", "0"],
                       "constraints": [{"name": "a", "phi": f"y*({_tower(k)})"}, {"name": "b", "phi": "-y"}]},
            "first_order": None,
            "second_order": {"weights": ["1", "1"], "basis": [["1", "0"]], "reduced_form": [["0"]],
                             "minors": ["0"], "minor_signs": [0], "escape": None}}


@pytest.mark.parametrize("k", [26, 60])
def test_a_squaring_tower_is_refused_before_it_is_evaluated(k):
    r = check_second_order_report(_report(k), first_order=False)
    assert not r.ok
    assert r.problems[0].startswith(f"phi a: evaluated at w0 it could make a number of more than the verifier's "
                                    f"limit MAX_DIGITS = {MAX_DIGITS:,} digits"), r.problems


def test_a_low_tower_is_evaluated():
    r = check_second_order_report(_report(6), first_order=False)  # a_6 has about 40 bits: checked, then refused
    assert not r.ok and "MAX_DIGITS" not in r.problems[0], r.problems
    assert any(c.startswith("every constraint function is analytic at w0") for c in r.checked)
