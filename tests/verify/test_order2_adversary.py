"""Four findings of the adversary against the order-2 verifier (issue 11), as small reproducers.

1. An empty basis Z (ker M_S = {0}) proves C = {0}: only "form-closed" may be claimed.
2. Escape-path Taylor coefficients come from truncated power series, not from K derivatives of the
   composed function; their work is bounded (MAX_SERIES_WORK, MAX_SERIES_NODES).
3. The number of variables and constraints of an order-2 report is bounded.
4. A zero test on an expression too large for the oracle is refused, not run for minutes.
No timing is asserted: each test asserts the verdict or the refusal message.
"""

import copy

import pytest
import sympy

from symclosure.verify import order2
from symclosure.verify.order2 import _Fail, _series, check_second_order_report


def _k0(verdict: str, g: int = 2) -> dict:
    X = [f"x{i}" for i in range(g)]
    cons = [{"name": f"c{i}", "phi": x} for i, x in enumerate(X)]
    cons.append({"name": "last", "phi": f"-({'+'.join(X)}) - ({'+'.join(x + '**2' for x in X)})"})
    return {"verdict": verdict, "order": 2, "system": {"variables": X, "at": ["0"] * g, "constraints": cons},
            "first_order": None,
            "second_order": {"weights": ["1"] * (g + 1), "basis": [], "reduced_form": [], "minors": [],
                             "minor_signs": [], "escape": None}}


# -- 1. an empty basis proves form-closure ---------------------------------------------------
def test_an_empty_basis_proves_form_closed():
    r = check_second_order_report(_k0("form-closed"), first_order=False)
    assert r.ok, r.problems
    assert any("ker M_S = {0}, so C = {v : M v >= 0} = {0}" in c for c in r.checked)


@pytest.mark.parametrize("verdict", ["undetermined", "not-form-closed"])
def test_an_empty_basis_refuses_any_other_verdict(verdict):
    report = _k0(verdict)
    if verdict == "not-form-closed":
        report["second_order"]["escape"] = {"direction": ["1", "0"], "acceleration": ["0", "0"],
                                            "leading": [{"order": 1}, {"identically_zero": True}, {"order": 1}]}
    r = check_second_order_report(report, first_order=False)
    assert not r.ok
    assert r.problems[0].startswith(f"the verdict is '{verdict}', but the basis is empty: ker M_S = {{0}}")


def test_an_empty_basis_with_an_escape_is_refused_as_form_closed():
    report = _k0("form-closed")
    report["second_order"]["escape"] = {"direction": ["1", "0"], "acceleration": ["0", "0"], "leading": []}
    r = check_second_order_report(report, first_order=False)
    assert r.problems == ("a form-closed report carries no escape path",)


# -- 2. Taylor coefficients by truncated power series ----------------------------------------
def _taylor(F: str, K: int, claimed: int | None = None) -> dict:
    return {"verdict": "not-form-closed", "order": 2,
            "system": {"variables": ["x", "y"], "at": ["0", "0"],
                       "constraints": [{"name": "a", "phi": "y"}, {"name": "b", "phi": f"-y + x**{K}*({F})"}]},
            "first_order": None,
            "second_order": {"weights": ["1", "1"], "basis": [["1", "0"]], "reduced_form": [["0"]],
                             "minors": ["0"], "minor_signs": [0],
                             "escape": {"direction": ["1", "0"], "acceleration": ["0", "0"],
                                        "leading": [{"identically_zero": True},
                                                    {"order": K if claimed is None else claimed}]}}}


@pytest.mark.parametrize("F", ["exp(sin(x)) + sqrt(2 + cos(x))", "sqrt(2+sin(x))/(3+atan(x))"])
def test_the_adversarys_escape_of_order_32_verifies(F):
    # 32 derivatives of the composed function took minutes; the series takes a fraction of a second
    r = check_second_order_report(_taylor(F, 32), first_order=False)
    assert r.ok, r.problems


def test_a_wrong_leading_order_is_still_refused():
    r = check_second_order_report(_taylor("exp(sin(x)) + sqrt(2 + cos(x))", 12, claimed=11), first_order=False)
    assert not r.ok and "leading Taylor coefficient 11 is 0, not positive" in r.problems[0]
    r = check_second_order_report(_taylor("1", 12, claimed=13), first_order=False)
    assert not r.ok and "Taylor coefficient 12 along the path is 1, not 0" in r.problems[0]


X, Y = sympy.symbols("x y", real=True)
T = sympy.Symbol("t")


@pytest.mark.parametrize("f", [
    sympy.exp(sympy.sin(X)) * sympy.sqrt(2 + sympy.cos(Y)),
    sympy.tan(X + 1) - sympy.log(2 + Y) ** 2,
    sympy.atan(X) + sympy.asin(X / 2) - sympy.acos(Y / 3),
    2**X + X**Y / (1 + X) ** sympy.Rational(3, 2),
])
def test_the_series_agrees_with_sympys_series(f):
    path = {X: [sympy.Rational(1, 3), 1, sympy.Rational(1, 2)], Y: [1, -2, 0]}
    got = _series(f, path, 3, "f")
    sub = {s: sum(c * T**m for m, c in enumerate(cs)) for s, cs in path.items()}
    ref = sympy.series(f.xreplace(sub), T, 0, 4).removeO()
    for m in range(4):
        assert abs(sympy.N(got[m] - ref.coeff(T, m), 40)) < 1e-30


def test_swelling_coefficients_are_refused_by_their_limit():
    f = sympy.exp(sympy.sin(X)) * sympy.sqrt(2 + sympy.cos(X))
    with pytest.raises(_Fail, match="beyond the verifier's limit MAX_SERIES_NODES = 200,000 expression nodes"):
        _series(f, {X: [1, 1, 0]}, 32, "f")


def test_a_large_function_at_a_high_order_is_refused_by_the_work_limit(monkeypatch):
    monkeypatch.setattr(order2, "MAX_SERIES_WORK", 1000)
    f = sum(sympy.sin(k * X) for k in range(1, 10))
    with pytest.raises(_Fail, match="MAX_SERIES_WORK = 1,000"):
        _series(f, {X: [0, 1]}, 32, "f")
    assert _series(f, {X: [0, 1]}, 3, "f")[1] == 45  # small enough: computed


# -- 3. bounded numbers of variables and constraints -----------------------------------------
def test_too_many_variables_are_refused_at_once():
    r = check_second_order_report(_k0("form-closed", g=order2.MAX_ORDER2_VARIABLES + 1), first_order=False)
    assert r.problems == (f"system.variables has {order2.MAX_ORDER2_VARIABLES + 1} variables, beyond the verifier's "
                          f"limit MAX_ORDER2_VARIABLES = {order2.MAX_ORDER2_VARIABLES}",)
    assert r.checked == ()


def test_too_many_constraints_are_refused_at_once():
    report = _k0("form-closed")
    extra = order2.MAX_ORDER2_CONSTRAINTS - 3
    report["system"]["constraints"] += [{"name": f"d{i}", "phi": "x0 - x0"} for i in range(extra)]
    report["second_order"]["weights"] += ["0"] * extra
    assert check_second_order_report(report, first_order=False).ok  # at the limit: decided
    report["system"]["constraints"].append({"name": "one_more", "phi": "x1 - x1"})
    report["second_order"]["weights"].append("0")
    r = check_second_order_report(report, first_order=False)
    assert r.problems == (f"system.constraints has {order2.MAX_ORDER2_CONSTRAINTS + 1} constraints, beyond the "
                          f"verifier's limit MAX_ORDER2_CONSTRAINTS = {order2.MAX_ORDER2_CONSTRAINTS}",)


def test_a_report_at_the_variable_limit_is_decided():
    r = check_second_order_report(_k0("undetermined", g=order2.MAX_ORDER2_VARIABLES), first_order=False)
    assert not r.ok and "the basis is empty: ker M_S = {0}" in r.problems[0]


# -- 4. a hidden zero inside a large expression: refused within the oracle's work limit ------
HIDDEN_ZERO = "cos(2*pi/7)+cos(4*pi/7)+cos(6*pi/7)+1/2"  # exactly 0
CABLE = ("5 - sqrt((9 - sqrt((x_1 + 5)**2 - (-(5 - x_2)**2/12 + (x_1 + 5)**2/12 + 3)**2))**2"
         " + (-(5 - x_2)**2/12 + (x_1 + 5)**2/12)**2)")  # fig. 3d's actuator, active at (0, 0, 0)


def test_a_hidden_zero_in_w0_is_refused_not_evaluated_for_minutes():
    # the adversary's fig3d report with system.at[1] a disguised 0: M's entries become 18,000-node
    # expressions whose equality with the reported ones the oracle cannot prove within MAX_BALL_WORK
    report = {"verdict": "form-closed", "order": 2,
              "system": {"variables": ["u_x", "x_1", "x_2"], "at": ["0", HIDDEN_ZERO, "0"],
                         "constraints": [{"name": "contact left", "phi": "u_x - x_1"},
                                         {"name": "contact right", "phi": "-u_x + x_2"},
                                         {"name": "unidirectional actuator", "phi": CABLE}]},
              "matrix": [["1", "-1", "0"], ["-1", "0", "1"], ["0", "5/8", "-5/8"]],
              "first_order": None, "second_order": {}}
    r = check_second_order_report(report, first_order=False)
    assert r.problems == ("matrix[2][1] is not proved equal to d phi_2 / d x_1 at w0 = an exact expression of "
                          f"more than {order2.MAX_INTERVAL_NODES:,} nodes",)
    report["system"]["at"][1] = "0"  # the same point, written plainly: the matrix is proved
    r = check_second_order_report(report, first_order=False)
    assert any(c == "matrix = the gradients of the functions at w0" for c in r.checked), r.problems


def test_the_oracle_stops_at_its_work_limit(monkeypatch):
    from symclosure.verify import irrational

    zero = sympy.chebyshevt(61, sympy.cos(sympy.pi / 61)) + 1  # exactly 0, degree 60: needs > 64 bits
    assert irrational._Oracle([]).sign(zero) == 0
    monkeypatch.setattr(irrational, "MAX_BALL_WORK", 200 * irrational._nodes([zero]))
    assert irrational._Oracle([]).sign(zero) is None  # not determined within the limit: never a guess
    assert irrational._Oracle([]).sign(zero + sympy.Rational(1, 10**5)) == 1  # a sign proved at 64 bits
    assert irrational._Oracle([]).sign_nonzero(zero) is None
    monkeypatch.setattr(order2, "MAX_INTERVAL_NODES", 10)
    with pytest.raises(_Fail, match="not proved nonzero .*MAX_BALL_WORK = .* node-bits; no intervals beyond "
                                    "MAX_INTERVAL_NODES = 10"):
        order2._strict(zero, "w")
