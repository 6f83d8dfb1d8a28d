"""Gradients and Hessians at w0 by truncated Taylor series where sympy.diff would swell (adversarial finding F11).

phi = y*(x+1)*(x+2)*...*(x+N): the gradient has N terms of N factors, its derivative N^2 terms: the verifier
took minutes on a 0.6 kB report. Along w0 + t s (s symbolic) the t and t^2 coefficients are grad . s and
s^T H s / 2, computed by the module's own series arithmetic, without a derivative.
"""

import copy
import math

import pytest
import sympy

from symclosure.order2.second_order import certify_second_order
from symclosure.order2.systemfile import loads_system
from symclosure.verify.order2 import _jets, _swells, check_second_order_report

x, y, z = sympy.symbols("x y z", real=True)


def _product(n):
    return "y*" + "*".join(f"(x + {k})" for k in range(1, n + 1))


@pytest.mark.parametrize("phi, w0", [
    (5 - sympy.sqrt((9 - sympy.sqrt((x + 5)**2 - (-(5 - y)**2 / 12 + (x + 5)**2 / 12 + 3)**2))**2
                    + (-(5 - y)**2 / 12 + (x + 5)**2 / 12)**2) + z * y, (-1, 1, 0)),  # Fig. 3d's actuator
    (sympy.exp(sympy.sin(x * y)) * sympy.log(2 + z) + sympy.atan(x + z**2), (0, 1, 0)),
    (x * y, (0, 0, 0)),
    (y, (3, 0, 0)),
])
def test_jets_are_the_gradient_and_the_hessian(phi, w0):
    at = dict(zip((x, y, z), w0))
    grad, H = _jets(phi, [x, y, z], list(map(sympy.Integer, w0)), "phi")
    assert [sympy.simplify(a - sympy.diff(phi, v).subs(at)) for a, v in zip(grad, (x, y, z))] == [0, 0, 0]
    assert sympy.simplify(H - sympy.hessian(phi, (x, y, z)).subs(at)) == sympy.zeros(3, 3)


def test_only_swelling_functions_take_the_series_path():
    assert not _swells(x * y + sympy.sqrt(1 + x**2))
    assert _swells(sympy.sympify(_product(60), locals={"x": x, "y": y}))


@pytest.fixture(scope="module")
def prod60():
    text = f'[system]\nvariables = ["x", "y"]\n[[constraint]]\nname = "a"\nphi = "{_product(60)}"\n' \
           '[[constraint]]\nname = "b"\nphi = "-y"\n[at]\nx = "0"\ny = "0"\n'
    report = certify_second_order(loads_system(text, "prod60.toml")).to_json()
    assert (report["verdict"], report["order"]) == ("not-form-closed", 2)
    return report


def test_the_genuine_product_report_verifies(prod60):
    r = check_second_order_report(copy.deepcopy(prod60))
    assert r.ok, r.problems
    assert "matrix = the gradients of the functions at w0" in r.checked


def test_a_wrong_gradient_of_the_product_is_refused(prod60):
    report = copy.deepcopy(prod60)
    assert report["matrix"][0] == ["0", str(math.factorial(60))]
    report["matrix"][0][1] = str(math.factorial(60) + 1)
    r = check_second_order_report(report)
    assert not r.ok and r.problems[0].startswith("matrix[0][1] is not proved equal to d phi_0 / d y at w0"), r.problems


def test_a_wrong_form_of_the_product_is_refused(prod60):
    report = copy.deepcopy(prod60)
    if "form" not in report["second_order"]:
        pytest.skip("the solver writes no form")
    report["second_order"]["form"][0][1] = "1"
    r = check_second_order_report(report)
    assert not r.ok and r.problems[0].startswith("form[0][1] is not (sum weights Hess phi)[0][1]"), r.problems
