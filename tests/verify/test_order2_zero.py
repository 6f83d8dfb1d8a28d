"""The order-2 verifier's exact zero test (issue 11) and its model block (issue 14).

_sign used sympy.minimal_polynomial up to degree 256, which runs for minutes on a Chebyshev identity of
degree 60 (T_61(cos(pi/61)) = -1; more than 200 s measured): it now uses the separation bound of the
verifier's own oracle (verify/irrational.py). Numbers it cannot prove 0 and whose intervals straddle 0
are still refused.
"""

import copy
import json
import subprocess
import sys
from pathlib import Path

import pytest
import sympy

from symclosure.verify.expressions import MAX_ALGEBRAIC_DEGREE
from symclosure.verify.order2 import _Fail, _separated, _sign, check_second_order_report

ROOT = Path(__file__).resolve().parents[2]
C = sympy.cos(sympy.pi / 61)
CHEBYSHEV_ZERO = sympy.chebyshevt(61, C) + 1  # T_61(cos(pi/61)) = cos(pi) = -1: degree 60, one atom
CHEBYSHEV_TEXT = sympy.sstr(CHEBYSHEV_ZERO)
DOUBLE_ANGLE = "(cos(2*pi/61) - 2*cos(pi/61)**2 + 1)"  # 0, degree 60 (two atoms)
MODEL = {"name": "two parabolas", "file": "parabolas.toml", "sha256": "ab" * 32, "configuration": {"x": "0"}}


def _report(weights=("1", "1")):
    return {"verdict": "form-closed", "order": 2,
            "system": {"variables": ["x", "y"], "at": ["0", "0"],
                       "constraints": [{"name": "a", "phi": "y - x**2"}, {"name": "b", "phi": "-y - x**2"}]},
            "first_order": None,
            "second_order": {"weights": list(weights), "basis": [["1", "0"]], "reduced_form": [["-4"]],
                             "minors": ["-4"], "minor_signs": [-1], "escape": None}}


def test_a_cyclotomic_identity_of_degree_60_is_proved_zero():
    assert CHEBYSHEV_ZERO != 0  # sympy does not see it
    assert _sign(CHEBYSHEV_ZERO, "w") == 0
    s, D = _separated(CHEBYSHEV_ZERO)
    assert s == 0 and D == 60
    assert _sign(CHEBYSHEV_ZERO + sympy.Rational(1, 10**40), "w") == 1
    assert _sign(CHEBYSHEV_ZERO - sympy.Rational(1, 10**40), "w") == -1


@pytest.mark.parametrize("text, degree", [
    ("cos(2*pi/61) - 2*cos(pi/61)**2 + 1", 60),
    ("cos(2*pi/241) - 2*cos(pi/241)**2 + 1", 240),  # near the limit MAX_ALGEBRAIC_DEGREE = 256
    ("sin(2*pi/97) - 2*sin(pi/97)*cos(pi/97)", 96),
    ("sqrt(2)*cos(pi/61) - sqrt(2)*(2*cos(pi/122)**2 - 1)", 120),
])
def test_identities_up_to_the_degree_limit_are_zero(text, degree):
    e = sympy.sympify(text)
    s, D = _separated(e)
    assert D <= MAX_ALGEBRAIC_DEGREE and D <= degree * 2
    assert s == 0 and _sign(e, "w") == 0
    assert _sign(e + sympy.Rational(1, 10**40), "w") == 1


def test_a_weighted_column_that_is_a_degree_60_zero_verifies():
    report = _report(["1", f"1 + ({CHEBYSHEV_TEXT})"])  # the second weight is exactly 1
    r = check_second_order_report(report, first_order=False)
    assert r.ok, r.problems
    report = _report(["1", f"1 + {DOUBLE_ANGLE}"])
    assert check_second_order_report(report, first_order=False).ok


def test_a_forged_near_zero_weight_is_refused():
    # 10^-40 away from the weight that makes weights^T M = 0: proved nonzero, so refused
    report = _report(["1", f"1 + ({CHEBYSHEV_TEXT}) + 10**-40"])
    r = check_second_order_report(report, first_order=False)
    assert not r.ok and "weights^T M is not zero" in r.problems[0]


def test_a_weight_whose_zero_is_not_provable_is_refused_cannot_prove():
    # transcendental: log(6) - log(2) - log(3) is 0, but neither a bound nor a cancellation proves it
    r = check_second_order_report(_report(["1", "1 + log(6) - log(2) - log(3)"]), first_order=False)
    assert not r.ok and "could not be proved (transcendental" in r.problems[0]
    # algebraic, but a separation bound beyond LIMIT_BITS: a zero times a huge power is not proved 0
    c = "cos(2*pi/101)"
    hidden = f"((sqrt(3) + {c})**2 - (3 + 2*sqrt(3)*{c} + {c}**2))*(sqrt(3) + {c})**3000"
    r = check_second_order_report(_report(["1", f"1 + {hidden}"]), first_order=False)
    assert not r.ok and "could not be proved (algebraic of degree up to" in r.problems[0]
    with pytest.raises(_Fail, match="not proved 0"):
        _sign(sympy.sympify(hidden), "w")


def test_beyond_the_degree_limit_a_zero_is_refused_and_named():
    e = sympy.sympify("cos(2*pi/1009) - 2*cos(pi/1009)**2 + 1")
    with pytest.raises(_Fail, match=r"beyond MAX_ALGEBRAIC_DEGREE = 256"):
        _sign(e, "w")
    assert _sign(sympy.sympify("cos(2*pi/1000003) + 5"), "w") == 1  # a ball still decides, at once


# -- issue 14: the model block of certify MODEL --json, accepted when the verifier is called directly ----------
def test_a_model_block_is_checked_and_accepted():
    report = _report()
    report["model"] = copy.deepcopy(MODEL)
    r = check_second_order_report(report, first_order=False)
    assert r.ok, r.problems
    assert any("model block well formed" in line for line in r.checked)


@pytest.mark.parametrize("change, message", [
    (lambda m: m.update(sha256="00"), "model.sha256 must be 64 lowercase hexadecimal digits"),
    (lambda m: m.pop("configuration"), "model has no configuration"),
    (lambda m: m.update(colour="red"), "model has the unknown key 'colour'"),
    (lambda m: m["configuration"].update(x=0.5), "model.configuration.x must be an exact value"),
])
def test_a_malformed_model_block_is_refused(change, message):
    report = _report()
    report["model"] = copy.deepcopy(MODEL)
    change(report["model"])
    r = check_second_order_report(report, first_order=False)
    assert not r.ok and r.problems[0].startswith(message), r.problems
    report["model"] = "fig2b"
    assert check_second_order_report(report, first_order=False).problems[0].startswith("model must be an object")


def test_the_verifier_checks_a_certify_model_report_directly(tmp_path):
    out = subprocess.run([sys.executable, "-m", "symclosure.cli", "certify", "derivations/fig2b_geometry.toml", "--json"],
                         cwd=ROOT, capture_output=True, text=True, stdin=subprocess.DEVNULL, timeout=600)
    assert out.returncode == 0, out.stderr
    report = json.loads(out.stdout)
    assert report["order"] == 2 and "model" in report
    r = check_second_order_report(report)
    assert r.ok, r.problems
    report["model"]["sha256"] = report["model"]["sha256"].upper()
    assert not check_second_order_report(report).ok


def test_expansions_are_bounded():
    from symclosure.verify.order2 import MAX_EXPANSION_TERMS, _cancels, _expand

    c = sympy.cos(2 * sympy.pi / 101)
    big = (sympy.sqrt(3) + c) ** 3000  # 3,001 terms, minutes for sympy.expand
    assert _expand(big) is big
    assert _expand((sympy.sqrt(3) + c) ** 2) == 3 + 2 * sympy.sqrt(3) * c + c**2
    assert MAX_EXPANSION_TERMS < 3001
    ys = sympy.symbols("y:30", real=True)
    fractions = sympy.Add(*[1 / (y + 1) for y in ys])  # together: 30 * 2^29 terms in the numerator
    assert _cancels(fractions - fractions.func(*fractions.args[1:]) - fractions.args[0]) is True  # 0 at once
    assert _cancels(fractions + 1) is False  # not proved, and at once


def test_height_bounds_stay_bounded_and_a_large_square_root_keeps_a_degree():
    from symclosure.verify.irrational import _Oracle

    a = sympy.cos(sympy.pi / 61) + 3
    e = (a**-10000 + 1) ** -10000 - 1  # exact height integers would have about 10^12 bits
    assert _separated(e) == (-1, 60)  # the sign by balls; no exact height bound was built
    # sqrt of an 21-digit number: its cyclotomic bound passes MAX_PI_DENOMINATOR, the quadratic one holds
    assert _Oracle._field_degree([sympy.sqrt(10**20 + 1) + sympy.cos(sympy.pi / 7)]) == 12
    zero = sympy.sqrt(10**20 + 1) * sympy.cos(sympy.pi / 7) - sympy.sqrt(10**20 + 1) * (2 * sympy.cos(sympy.pi / 14) ** 2 - 1)
    assert _sign(zero, "w") == 0
