"""Order 2 on hostile input: non-smooth constraints, huge orders and steps, empty functions (issue 11)."""

import pytest
import sympy

from symclosure import limits
from symclosure.cli import main
from symclosure.errors import InputError, LimitError
from symclosure.order2.constraints import ConstraintSystem, check_smooth, positive_step, system_from_text
from symclosure.order2.neighbours import neighbour_study
from symclosure.order2.second_order import certify_second_order
from symclosure.order2.systemfile import loads_system

x, y = sympy.symbols("x y", real=True)


def _system(*phis, at=(0, 0)):
    return ConstraintSystem((x, y), tuple(phis), tuple(sympy.Integer(v) for v in at))


def test_the_abs_counterexample_is_no_longer_form_closed():
    # issue 11 item 2: (t, 0) is feasible for every t > 0, yet Abs'(0) = 0 made it "form-closed (order 2)"
    s = system_from_text(["x", "y"], ["y - x**2 + 2*x*sqrt(x**2)", "-y"], [0, 0])
    with pytest.raises(InputError, match=r"Abs\(x\) is not smooth at w0 \(its argument x is 0 there\)"):
        certify_second_order(s)
    with pytest.raises(InputError, match="not smooth"):
        neighbour_study(s)


@pytest.mark.parametrize("phi, why", [
    (sympy.sign(x) + y, "argument x is 0"),
    (sympy.Heaviside(x) - y, "argument x is 0"),
    (sympy.DiracDelta(x) + y, "DiracDelta is not a smooth function"),
    (sympy.Piecewise((x, x > 0), (-x, True)) + y, "Piecewise is not a smooth function"),
    (sympy.Max(x, -x) + y, "two of its arguments are equal"),
    (sympy.Min(x, 0) + y, "two of its arguments are equal"),
    (sympy.floor(x) + y, "may be an integer"),
    (sympy.ceiling(x + sympy.Rational(1, 2)) - 1 + y, None),  # locally constant at 0: smooth
    (sympy.log(1 + x) + y, None),
    (sympy.log(x**2 + y**2 + 1) + y, None),
    (sympy.cbrt(x) + y, "base x is 0"),
    (x**sympy.Rational(5, 2) + y, "base x is 0"),
    (sympy.sqrt(x**2 + 1) - 1 + y, None),
    (sympy.Abs(x - 1) - 1 + y, None),  # Abs away from its kink is analytic
    (sympy.atan2(y, x + 1), None),
    (sympy.atan2(y, x) , "branch cut"),
    (sympy.tan(x) + y, None),
    (sympy.cot(x + 1) - sympy.cot(1) + y, None),
    (sympy.asin(x) + y, None),
    (sympy.Function("f")(x) + y, "is not a smooth function"),
])
def test_smoothness_at_w0_is_proved_or_refused(phi, why):
    s = _system(phi, -y)
    if why is None:
        check_smooth(s)
    else:
        with pytest.raises(InputError, match=why):
            check_smooth(s, "f.toml")


def test_a_pole_at_w0_is_refused():
    with pytest.raises(InputError, match="divides by"):
        check_smooth(_system(y + x**3 * sympy.sin(1 / x), -y))  # C^2 at 0 only after extension: refused
    check_smooth(_system(y + x / (1 + x), -y))


def test_series_order_is_bounded():
    s = system_from_text(["x", "y"], ["y - x**2", "-y - x**2"], [0, 0])
    with pytest.raises(LimitError, match="symclosure.limits.MAX_SERIES_ORDER"):
        certify_second_order(s, order=100_000)
    for bad in (1, True, "4"):
        with pytest.raises(InputError, match="integer order >= 2"):
            certify_second_order(s, order=bad)
    assert certify_second_order(s, order=limits.MAX_SERIES_ORDER).verdict.value == "form-closed"


def test_step_is_bounded():
    with pytest.raises(LimitError, match="MAX_DIGITS"):
        positive_step("1e-9999", "--step")
    with pytest.raises(LimitError, match="MAX_STEP_DIGITS"):
        positive_step("1/" + "7" * 40, "--step")
    assert positive_step("1/" + "7" * 30, "--step") == sympy.Rational(1, int("7" * 30))


def test_empty_phi_is_one_line():
    with pytest.raises(InputError, match=r"f.toml: constraint\[0\].phi: empty expression"):
        loads_system('[system]\nvariables = ["x"]\n[[constraint]]\nphi = ""\n[at]\nx = 0\n', "f.toml")


def _write(tmp_path, phi0="y - x**2", phi1="-y - x**2"):
    f = tmp_path / "s.toml"
    f.write_text(f'[system]\nvariables = ["x", "y"]\n[[constraint]]\nphi = "{phi0}"\n'
                 f'[[constraint]]\nphi = "{phi1}"\n[at]\nx = 0\ny = 0\n')
    return str(f)


@pytest.mark.parametrize("extra, needle", [
    (["--series-order", "100000"], "MAX_SERIES_ORDER"),
    (["--heuristic", "--step", "1e-9999"], "MAX_DIGITS"),
    (["--heuristic", "--step", "1/" + "3" * 50], "MAX_STEP_DIGITS"),
])
def test_cli_refuses_huge_orders_and_steps_in_one_line(tmp_path, capsys, extra, needle):
    assert main(["certify", _write(tmp_path)] + extra) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and needle in err and "Traceback" not in err, err


def test_cli_refuses_the_abs_counterexample(tmp_path, capsys):
    assert main(["certify", _write(tmp_path, "y - x**2 + 2*x*sqrt(x**2)", "-y")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "not smooth at w0" in err, err


@pytest.mark.parametrize("phi, needle", [
    ("-" * 2000 + "y", "MAX_NESTING"),
    ("+".join(["y"] * 2000), "MAX_OPERATORS"),
    ("y*" + "9" * 5000, "MAX_DIGITS"),
    ("y*sin(10**5000)", "MAX_DIGITS"),
])
def test_hostile_constraint_text_is_refused(tmp_path, capsys, phi, needle):
    assert main(["certify", _write(tmp_path, phi)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and needle in err and len(err) < 400, err
