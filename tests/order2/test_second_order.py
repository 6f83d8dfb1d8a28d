"""The exact second-order test (issue 7, part 2-3, 5): curvature, verdicts, certificates, checker."""

import argparse
import json
from pathlib import Path

import pytest
import sympy

from symclosure import InputError, Verdict
from symclosure.order2.constraints import system_from_text
from symclosure.order2.systemfile import load_system, loads_system
from symclosure.order2.curvature import FLAT, PlanarContact, contact_gap, contact_row, gap_hessian, planar_body_system
from symclosure.exact.sign import SignUndecidable, is_zero, sign, vanishes_identically
from symclosure.order2.second_order import certify_second_order, inertia, leading_minors, second_order_command
from symclosure.cli.check import check_system as check_command
from symclosure.verify.order2 import _cancels, check_second_order_report

ROOT = Path(__file__).resolve().parents[2]
SECOND = ROOT / "derivations" / "second_order"
H = sympy.sqrt(3) / 2
HALF = sympy.Rational(1, 2)
# The three contacts of Fig. 2b / eq. 55: edge midpoints of an equilateral triangle of inradius 1.
POINTS = [((0, -1), (0, 1)), ((H, HALF), (-H, -HALF)), ((-H, HALF), (H, -HALF))]
EQ55 = ((0, 1, 0), (-H, -HALF, 0), (H, -HALF, 0))
X, Y, PSI = sympy.symbols("u_x u_y psi_z", real=True)


def body(object_radius, finger_radius=0):
    return planar_body_system(
        [PlanarContact(f"c{k + 1}", p, n, object_radius, finger_radius) for k, (p, n) in enumerate(POINTS)]
    )


def exact_equal(a, b):
    return is_zero(sympy.sympify(a) - sympy.sympify(b))


# -- exact signs ---------------------------------------------------------------------------
@pytest.mark.parametrize("text, expected", [
    ("0", 0), ("-7/2", -1), ("sqrt(2) - 1", 1), ("sqrt(3)/2 - cos(pi/6)", 0),
    ("sqrt(2) + sqrt(3) - sqrt(5 + 2*sqrt(6))", 0), ("1 - 10**(-30) - cos(10**(-20))", -1), ("sin(1/100)", 1),
])
def test_exact_sign(text, expected):
    assert sign(text) == expected


# -- zero claims: exact cancellation only, never sympy.simplify ----------------------------------
T = sympy.Symbol("t", real=True)
CANCELLATION_CASES = [  # (expression, 0 by exact cancellation?)
    ("0", True), ("sqrt(2)**2 - 2", True), ("(1 + sqrt(2))**2 - 3 - 2*sqrt(2)", True),
    ("sin(t)**2 + cos(t)**2 - 1", True), ("(sin(t) + cos(t))**2 - 1 - 2*sin(t)*cos(t)", True),
    ("(sqrt(t) + 1)*(sqrt(t) - 1) - t + 1", True), ("t/sqrt(t) - sqrt(t)", True),
    ("exp(t)*exp(-t) - 1", True), ("(t**2 - 1)/(t - 1) - t - 1", True),
    ("sin(1/7)**2 + cos(1/7)**2 - 1", True),
    # true identities that are not exact cancellations: never claimed
    ("sin(2*t) - 2*sin(t)*cos(t)", False), ("sqrt(sin(t)**2 + cos(t)**2) - 1", False),
    ("sqrt(2) + sqrt(3) - sqrt(5 + 2*sqrt(6))", False), ("sin(2) - 2*sin(1)*cos(1)", False),
    # not zero at all
    ("sin(t) - t", False), ("sqrt(t) - t", False), ("sin(t)**2 + cos(t)**2", False), ("pi - 3", False),
]


@pytest.mark.parametrize("text, zero", CANCELLATION_CASES)
def test_exact_cancellation_solver_and_checker_agree(text, zero):
    e = sympy.sympify(text, locals={"t": T})
    assert vanishes_identically(e) is zero
    assert _cancels(e) is zero  # the checker's own copy


def test_transcendental_zero_without_cancellation_is_undecidable():
    """sympy.simplify proves sin(2) = 2 sin(1) cos(1); the exact test does not claim it."""
    assert sympy.simplify(sympy.sympify("sin(2) - 2*sin(1)*cos(1)")) == 0
    with pytest.raises(SignUndecidable, match="cannot be shown to be 0"):
        sign("sin(2) - 2*sin(1)*cos(1)")
    assert sign("sin(1/100)**2 + cos(1/100)**2 - 1") == 0  # exact cancellation
    assert sign("sqrt(2) + sqrt(3) - sqrt(5 + 2*sqrt(6))") == 0  # algebraic: minimal polynomial z


def test_a_path_that_vanishes_without_cancelling_is_not_an_escape():
    """phi_2(x, 0) = sin(2x) - 2 sin(x) cos(x) is 0, but only a heuristic rewrite shows it: no claim."""
    s = system_from_text(["x", "y"], ["y", "-y + sin(2*x) - 2*sin(x)*cos(x)"], [0, 0])
    r = certify_second_order(s)
    assert (r.first.verdict, r.verdict, r.order) == (Verdict.UNDETERMINED, Verdict.UNDETERMINED, 2)
    assert r.certificate.escape is None
    assert "does not cancel exactly to 0, so it is not claimed to vanish identically" in r.reason
    assert "phi_2 has Taylor coefficients 0 up to order 4" in r.reason


def test_a_path_that_cancels_exactly_is_an_escape_and_a_wrong_claim_is_refused():
    s = system_from_text(["x", "y"], ["y", "-y + sin(x)**2 + cos(x)**2 - 1"], [0, 0])
    r = certify_second_order(s)
    assert (r.verdict, r.order) == (Verdict.NOT_FORM_CLOSED, 2)
    assert [k for k, _ in r.certificate.escape.leading] == [None, None]
    report = json.loads(json.dumps(r.to_json()))
    assert check_second_order_report(report, s.to_json()).ok
    # the same claim for sin(2x) - 2 sin(x) cos(x) (same M, same Hessians): refused by the checker
    report["system"]["constraints"][1]["phi"] = "-y + sin(2*x) - 2*sin(x)*cos(x)"
    result = check_second_order_report(report, first_order=False)
    assert not result.ok and "not identically 0 by exact cancellation" in result.problems[0], result.problems


# -- curvature: the gap functions and their closed-form Hessian ------------------------------
CURVATURE_CASES = [
    (FLAT, 0), (FLAT, 2), (1, 0), (2, 0), (HALF, 0), (-3, 0), (1, 1), (3, HALF), (HALF, -2), (-4, 1),
    (2, FLAT), (0, FLAT), (0, 3),
]


@pytest.mark.parametrize("ro, rf", CURVATURE_CASES)
@pytest.mark.parametrize("k", [0, 1, 2])
def test_gap_gradient_is_the_contact_row_and_hessian_is_the_closed_form(ro, rf, k):
    p, n = POINTS[k]
    c = PlanarContact("c", (p[0] + 1, p[1] - HALF), n, ro, rf)  # off the origin: p x n != 0
    phi = contact_gap(c, X, Y, PSI)
    at = {X: 0, Y: 0, PSI: 0}
    assert is_zero(phi.xreplace(at))
    grad = [sympy.diff(phi, v).xreplace(at) for v in (X, Y, PSI)]
    assert all(exact_equal(a, b) for a, b in zip(grad, contact_row(c)))
    hess = sympy.hessian(phi, (X, Y, PSI)).xreplace(at)
    closed = gap_hessian(c)
    assert all(exact_equal(hess[i, j], closed[i, j]) for i in range(3) for j in range(3))


def test_gap_hessian_symbolic_two_circles():
    """The closed form against the geometry with symbolic radii and a symbolic contact."""
    ro, rf, px, py = sympy.symbols("rho_o rho_f p_x p_y", positive=True)
    c = PlanarContact.__new__(PlanarContact)  # bypass the exact-number checks: symbolic data
    object.__setattr__(c, "point", (px, py))
    object.__setattr__(c, "normal", (0, 1))
    object.__setattr__(c, "object_radius", ro)
    object.__setattr__(c, "finger_radius", rf)
    object.__setattr__(c, "name", "c")
    p, n = sympy.Matrix([px, py]), sympy.Matrix([0, 1])
    co, cf = p + ro * n, p - rf * n
    R = sympy.Matrix([[sympy.cos(PSI), -sympy.sin(PSI)], [sympy.sin(PSI), sympy.cos(PSI)]])
    d = R * co + sympy.Matrix([X, Y]) - cf
    phi = sympy.sqrt(d.dot(d)) - (ro + rf)  # distance between centres minus radii
    hess = sympy.hessian(phi, (X, Y, PSI)).xreplace({X: 0, Y: 0, PSI: 0})
    assert all(vanishes_identically(x) for x in hess - gap_hessian(c))  # exact cancellation


@pytest.mark.parametrize("ro, rf, message", [
    (FLAT, FLAT, "line contact"), (0, 0, "no contact normal"), (HALF, -HALF, "interpenetrate"),
    (FLAT, -1, "concave finger"), (-1, FLAT, "concave object"), (-1, -2, "two concave surfaces"),
])
def test_impossible_contacts_are_refused(ro, rf, message):
    with pytest.raises(InputError, match=message):
        PlanarContact("c", (0, -1), (0, 1), ro, rf)


def test_non_unit_normal_is_refused():
    with pytest.raises(InputError, match="not a unit vector"):
        PlanarContact("c", (0, -1), ("0.9", "0.1"))


# -- the verdicts of issue 7, part 3 ---------------------------------------------------------
def test_triangle_at_edge_midpoints_is_form_closed_at_order_2():
    r = certify_second_order(body(FLAT))
    assert r.system.matrix() == EQ55
    assert (r.first.verdict, r.verdict, r.order) == (Verdict.UNDETERMINED, Verdict.FORM_CLOSED, 2)
    c = r.certificate
    assert c.weights == (1, 1, 1) and c.weights_unique
    assert c.basis == ((0, 0, 1),)
    assert c.reduced_form == ((-3,),) and c.minor_signs == (-1,)


def test_disc_at_the_same_points_is_not_form_closed():
    r = certify_second_order(body(1))
    assert r.system.matrix() == EQ55
    assert (r.verdict, r.order) == (Verdict.NOT_FORM_CLOSED, 2)
    assert r.certificate.reduced_form == ((0,),)
    e = r.certificate.escape
    assert e.straight and e.direction in ((0, 0, 1), (0, 0, -1))
    assert all(k is None for k, _ in e.leading)  # every gap is constant along the rotation


@pytest.mark.parametrize("rho", [HALF, sympy.Rational(9, 10), sympy.Rational(99, 100), 1,
                                 sympy.Rational(101, 100), sympy.Rational(11, 10), 2, 7, -3, FLAT])
def test_curvature_threshold(rho):
    """Same contacts, curvature radius rho at each: reduced form -3 (rho - 1)/rho; threshold rho = 1."""
    r = certify_second_order(body(rho))
    predicted = -3 if rho is FLAT else -3 * (rho - 1) / rho
    assert exact_equal(r.certificate.reduced_form[0][0], predicted)
    if rho is FLAT or rho > 1 or rho < 0:
        assert r.verdict is Verdict.FORM_CLOSED
    else:  # rho < 1: every gap grows as t^2 along the rotation; rho = 1, the disc: identically 0
        assert r.verdict is Verdict.NOT_FORM_CLOSED
        assert r.certificate.escape is not None


def test_fig2b_versus_fig2c_identical_to_first_order():
    b = certify_second_order(load_system(SECOND / "fig2b.toml"))
    c = certify_second_order(load_system(SECOND / "fig2c.toml"))
    assert b.system.matrix() == c.system.matrix() == EQ55  # identical to first order (eq. 55)
    assert b.first.verdict is c.first.verdict is Verdict.UNDETERMINED
    assert (b.verdict, b.order) == (Verdict.FORM_CLOSED, 2)
    assert (c.verdict, c.order) == (Verdict.NOT_FORM_CLOSED, 2)
    assert [k for k, _ in c.certificate.escape.leading] == [2, 2, 2]
    assert all(v == HALF for _, v in c.certificate.escape.leading)


def test_fig3b_free_line_is_an_exact_escape():
    r = certify_second_order(load_system(SECOND / "fig3b.toml"))
    assert r.system.matrix() == ((1, -1, 0), (-1, 0, 1), (0, 1, -1))  # eq. 47
    assert (r.verdict, r.order) == (Verdict.NOT_FORM_CLOSED, 2)
    e = r.certificate.escape
    assert e.straight and all(k is None for k, _ in e.leading)


def _fig3d_angles(x_1, x_2):
    x_1, x_2 = sympy.sympify(x_1), sympy.sympify(x_2)
    l1, l2 = 6 + x_1, 6 - x_2
    ax = (l1**2 - l2**2) / 12
    ay = 4 - sympy.sqrt(l1**2 - (ax + 3) ** 2)
    l0 = sympy.sqrt(ax**2 + (ay + 5) ** 2)
    return (ax / l0, (ay + 5) / l0), ((ax + 3) / l1, (4 - ay) / l1), ((3 - ax) / l2, (4 - ay) / l2)


def _eq56_row(x_1, x_2):
    (s0, c0), (s1, c1), (s2, c2) = _fig3d_angles(x_1, x_2)
    sin12 = s1 * c2 + c1 * s2
    return (0, (s2 * c0 - c2 * s0) / sin12, -(s1 * c0 + c1 * s0) / sin12)


def _positive_multiple(row, ref):
    j = next(j for j, x in enumerate(ref) if not is_zero(x))
    f = sympy.sympify(row[j]) / sympy.sympify(ref[j])
    return sign(f) > 0 and all(is_zero(a - f * b) for a, b in zip(row, ref))


def test_fig3d_actuator_row_is_eq47_centred_and_eq56_off_centre():
    s = load_system(SECOND / "fig3d.toml")
    M = s.matrix()
    assert M[:2] == ((1, -1, 0), (-1, 0, 1))
    assert _positive_multiple(M[2], (0, 1, -1))  # eq. 47
    assert _positive_multiple(M[2], _eq56_row(-1, 1))  # eq. 56 at the centre
    for x_1 in (sympy.Rational(-1, 2), sympy.Rational(-3, 2), sympy.Rational(-4, 5)):
        off = s.moved([x_1 + 1, x_1, x_1 + 2])  # object shifted: jaws follow it
        Mo = off.matrix()
        assert _positive_multiple(Mo[2], _eq56_row(x_1, x_1 + 2))


def test_fig3d_agrees_with_the_model_file():
    """derivations/fig3d.toml (symclosure.model) and the constraint functions give the same M."""
    from symclosure.model.modelfile import load

    model = load(ROOT / "derivations" / "fig3d.toml")
    s = load_system(SECOND / "fig3d.toml")
    for at in ({"u_x": "0", "x_1": "-1", "x_2": "1"}, {"u_x": "1/2", "x_1": "-1/2", "x_2": "3/2"}):
        Mm = model.matrix.at(at)
        Ms = s.moved([at["u_x"], at["x_1"], at["x_2"]]).matrix()
        assert model.matrix.columns == s.columns
        for i in range(3):
            assert _positive_multiple(Ms[i], list(Mm.row(i)))


def test_fig3d_centred_is_form_closed_at_order_2_and_off_centre_not():
    s = load_system(SECOND / "fig3d.toml")
    r = certify_second_order(s)
    assert (r.first.verdict, r.verdict, r.order) == (Verdict.UNDETERMINED, Verdict.FORM_CLOSED, 2)
    assert r.certificate.weights == (5, 5, 8) and r.certificate.basis == ((1, 1, 1),)
    assert r.certificate.reduced_form == ((-8,),)  # l_0 = 5 + t^2/2 along u_x = x_1 = x_2
    off = certify_second_order(s.moved(["1/2", "-1/2", "3/2"]))
    assert (off.verdict, off.order) == (Verdict.NOT_FORM_CLOSED, 1)


# -- escapes, inertia, non-unique weights ------------------------------------------------------
def test_parabolic_escape_when_no_straight_line_escapes():
    # y >= x^2 and y <= 2 x^2: the line y = 0 leaves the first; the parabola y = 3/2 x^2 stays inside
    s = system_from_text(["x", "y"], ["y - x**2", "2*x**2 - y"], [0, 0])
    r = certify_second_order(s)
    assert (r.verdict, r.order) == (Verdict.NOT_FORM_CLOSED, 2)
    e = r.certificate.escape
    assert not e.straight and e.direction in ((1, 0), (-1, 0))
    assert 2 < e.acceleration[1] < 4 and all(k == 2 and v > 0 for k, v in e.leading)


def test_non_unique_weights_are_searched():
    s = system_from_text(["x", "y"], ["y - x**2", "-y - x**2", "3*x**2 - y"], [0, 0])
    r = certify_second_order(s)
    assert not r.certificate.weights_unique
    assert (r.verdict, r.order) == (Verdict.FORM_CLOSED, 2)
    lam = r.certificate.weights
    assert lam[0] == lam[1] + lam[2] and lam[2] == 0  # the extreme weight (1, 1, 0) gives -4


def test_semidefinite_form_without_escape_is_undetermined_at_order_2():
    # y >= x^4 and y <= -x^4 ... only 0 is feasible, but second order sees 0: higher order needed
    s = system_from_text(["x", "y"], ["y - x**4", "-y - x**4"], [0, 0])
    r = certify_second_order(s)
    assert (r.verdict, r.order) == (Verdict.UNDETERMINED, 2)
    assert "higher order" in r.reason and r.certificate.inertia == (0, 1, 0)


def test_two_dimensional_free_space_sylvester():
    s = system_from_text(["x", "y", "z"], ["z - x**2 - x*y - y**2", "-z - x**2 + x*y/2"], [0, 0, 0])
    r = certify_second_order(s)
    assert r.certificate.reduced_form == ((-4, -sympy.Rational(1, 2)), (-sympy.Rational(1, 2), -2))
    assert r.certificate.minors == (-4, sympy.Rational(31, 4)) and r.verdict is Verdict.FORM_CLOSED


def test_leading_minors_and_inertia():
    R = sympy.Matrix([[1, 2, 0], [2, 1, 0], [0, 0, 0]])
    assert leading_minors(R) == (1, -3, 0)
    p, z, m, T, d = inertia(R)
    assert (p, z, m) == (1, 1, 1)
    assert (T.T * R * T).applyfunc(sympy.expand) == sympy.diag(*d)


def test_first_order_verdicts_are_kept_at_order_1():
    s = system_from_text(["u_x", "x_1", "x_2"], ["u_x - 1 - x_1", "x_2 - u_x - 1", "x_1 + 1", "1 - x_2"],
                         [0, -1, 1])  # Fig. 3c, eq. 41
    r = certify_second_order(s)
    assert (r.verdict, r.order, r.certificate) == (Verdict.FORM_CLOSED, 1, None)


# -- the file format ----------------------------------------------------------------------------
BASE = """
[system]
variables = ["x", "y"]
[[constraint]]
name = "a"
phi = "{phi}"
[at]
x = 0
y = {y}
"""


@pytest.mark.parametrize("phi, y, message", [
    ("y - x**2", "1", "not 0; every constraint must be active"),
    ("y - z", "0", "unknown name 'z'"),
    ("y - 0.5*x", "0", None),
    ("y - x**2", "0.1", "not 0"),
])
def test_system_file_errors_name_the_place(phi, y, message):
    text = BASE.format(phi=phi, y=y)
    if message is None:
        assert loads_system(text, "f.toml").matrix() == ((-sympy.Rational(1, 2), 1),)
        return
    with pytest.raises(InputError, match=message) as exc:
        loads_system(text, "f.toml")
    assert "f.toml" in str(exc.value)


@pytest.mark.parametrize("text, message", [
    ("[system]\nvariables = []\n", "system.variables"),
    ("[system]\nvariables = [\"x\"]\n[at]\nx = 0\n", "constraint"),
    ("[systm]\n", "unknown key 'systm'"),
    ("[system]\nvariables = [\"x\"]\n[[constraint]]\nphi = \"x\"\nrelative = 1\n[at]\nx = 0\n", "relative"),
    ("[[planar_body.contact]]\npoint = [0]\nnormal = [0, 1]\n", "point"),
    ("[[planar_body.contact]]\npoint = [0, -1]\nnormal = [0, 2]\n", "unit vector"),
    ("not toml [", "not valid TOML"),
])
def test_malformed_files(text, message):
    with pytest.raises(InputError, match=message):
        loads_system(text, "bad.toml")


def test_float_in_api_is_refused():
    from symclosure import FloatInputError

    with pytest.raises(FloatInputError):
        system_from_text(["x"], ["x"], [0.0])


# -- JSON and the independent checker ---------------------------------------------------------
@pytest.mark.parametrize("name", ["fig2b", "fig2c", "disc", "fig3b", "fig3d"])
def test_every_report_passes_the_independent_checker(name):
    s = load_system(SECOND / f"{name}.toml")
    report = json.loads(json.dumps(certify_second_order(s).to_json()))
    result = check_second_order_report(report, s.to_json())
    assert result.ok, result.problems
    assert any("first-order certificate" in line for line in result.checked)


def _report(name):
    return json.loads(json.dumps(certify_second_order(load_system(SECOND / f"{name}.toml")).to_json()))


@pytest.mark.parametrize("name, path, value, problem", [
    ("fig2b", ("second_order", "reduced_form"), [["-2"]], "reduced_form"),
    ("fig2b", ("second_order", "minor_signs"), [1], "signs"),
    ("fig2b", ("second_order", "weights"), ["1", "1", "2"], "weights^T M"),
    ("fig2b", ("second_order", "basis"), [["0", "1", "1"]], "kernel"),
    ("fig2b", ("second_order", "basis"), [], "basis has 0 vectors"),
    ("fig2c", ("second_order", "escape", "leading", 0, "order"), 1, "leading Taylor coefficient 1"),
    ("fig2c", ("second_order", "escape", "direction"), ["0", "0", "0"], "direction is zero"),
    ("fig3b", ("second_order", "escape", "direction"), ["1", "1", "0"], "not identically 0"),
    ("fig3d", ("system", "at", 0), "1/2", "not active"),
    ("fig3d", ("verdict",), "not-form-closed", "escape"),
])
def test_checker_rejects_tampered_reports(name, path, value, problem):
    report = _report(name)
    node = report
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value
    result = check_second_order_report(report, first_order=False)
    assert not result.ok and problem in result.problems[0], result.problems


def test_checker_rejects_a_report_about_another_system():
    report = _report("fig2b")
    other = load_system(SECOND / "fig2c.toml").to_json()
    assert "differs" in check_second_order_report(report, other).problems[0]


# -- malformed reports: a failed check naming the field, never an exception --------------------
@pytest.mark.parametrize("path, value, problem", [
    (("system",), [], "'system'"),
    (("system",), "fig2b", "'system'"),
    (("system", "variables"), "u_x", "system.variables is missing or not a list"),
    (("system", "variables"), [], "system.variables is empty"),
    (("system", "variables", 0), 7, "system.variables[0] = 7"),
    (("system", "variables", 0), "sqrt", "system.variables[0] = 'sqrt'"),
    (("system", "variables", 1), "u_x", "repeated name"),
    (("system", "constraints"), {}, "system.constraints is missing or not a list"),
    (("system", "constraints", 0), "u_y", "system.constraints[0] is not an object"),
    (("system", "constraints", 0, "phi"), 3, "system.constraints[0].phi"),
    (("system", "constraints", 0, "phi"), "__import__('os')", "not an exact expression"),
    (("system", "constraints", 0, "phi"), "9**9**9**9", "raises to a power beyond"),
    (("system", "at"), None, "system.at is missing"),
    (("system", "at"), ["0", "0"], "system.at has 2 entries; expected 3"),
    (("system", "at", 0), [1], "system.at[0]"),
    (("system", "at", 0), "u_x", "unknown name 'u_x'"),
    (("first_order",), [], "first_order is not an object"),
    (("order",), "2", "order is '2'"),
    (("order",), True, "order is True"),
    (("order",), 1, "order 1 but the first-order verdict is 'undetermined'"),
    (("verdict",), None, "unknown verdict None"),
    (("second_order",), [], "'second_order' certificate"),
    (("second_order", "weights"), {"a": 1}, "weights is missing or not a list"),
    (("second_order", "weights", 0), None, "weights[0]"),
    (("second_order", "basis", 0), "001", "basis[0] is missing or not a list"),
    (("second_order", "reduced_form", 0), 5, "reduced_form[0] is missing or not a list"),
    (("second_order", "minor_signs"), None, "minor_signs is missing or not a list"),
    (("second_order", "minors"), [None], "minors[0]"),
])
def test_malformed_reports_fail_with_a_named_problem(path, value, problem):
    report = _report("fig2b")
    node = report
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value
    result = check_second_order_report(report)
    assert not result.ok and problem in result.problems[0], result.problems


@pytest.mark.parametrize("path, value, problem", [
    (("second_order", "escape"), [], "needs an 'escape' path"),
    (("second_order", "escape", "direction"), "001", "escape.direction is missing or not a list"),
    (("second_order", "escape", "leading"), [1, 2, 3], "escape.leading[0] is not an object"),
    (("second_order", "escape", "leading", 0, "order"), "2", "order must be a positive integer"),
    (("second_order", "escape", "leading", 0, "identically_zero"), "yes", "true or false"),
])
def test_malformed_escapes_fail_with_a_named_problem(path, value, problem):
    report = _report("fig2c")
    node = report
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value
    result = check_second_order_report(report, first_order=False)
    assert not result.ok and problem in result.problems[0], result.problems


def _paths(node, prefix=()):
    yield prefix
    if isinstance(node, dict):
        for k, v in node.items():
            yield from _paths(v, (*prefix, k))
    elif isinstance(node, list):
        for k, v in enumerate(node):
            yield from _paths(v, (*prefix, k))


@pytest.mark.parametrize("name, under", [
    ("fig3b", ()),
    ("fig2c", ("second_order", "escape")),  # curved gaps (slower Taylor expansions): the escape only
])
@pytest.mark.slow
def test_any_field_of_any_type_never_raises(name, under):
    """Every field outside the first-order part (the core's checker) replaced by JSON values of each type."""
    base = _report(name)
    values = ([], {}, None, 5, "x", True, [[]])
    paths = [p for p in _paths(base) if p and p[0] != "first_order" and p[:len(under)] == under]
    for path in paths:
        for value in values:
            report = json.loads(json.dumps(base))
            node = report
            for key in path[:-1]:
                node = node[key]
            node[path[-1]] = value
            result = check_second_order_report(report, first_order=False)  # never raises
            assert result.ok or result.problems, path
            if path[0] in ("system", "order", "verdict") and path[-1] != "name":
                assert not result.ok, (path, value)
    for bad in ([], "report", None, 3):
        assert not check_second_order_report(bad).ok
        assert not check_second_order_report(bad, load_system(SECOND / f"{name}.toml").to_json()).ok


# -- the command-line functions (wired by symclosure/cli.py: certify FILE.toml, check R.json --system FILE) --
def _certify_args(file, *, at=(), json_=False, order=4, heuristic=False, step=None):
    return argparse.Namespace(file=str(file), at=list(at), json=json_, order=order, heuristic=heuristic, step=step)


def _check_args(certificate, system=None, at=None):
    ns = argparse.Namespace(certificate=str(certificate), system=None if system is None else str(system), matrix=None)
    if at is not None:
        ns.at = list(at)
    return ns


def test_certify_command_text_and_json(capsys, tmp_path):
    assert second_order_command(_certify_args(SECOND / "fig3d.toml", heuristic=True)) == 0
    out = capsys.readouterr().out
    assert "verdict: form-closed (order 2)" in out and "not a formal proof" in out
    assert second_order_command(_certify_args(SECOND / "fig3d.toml", json_=True)) == 0
    text = capsys.readouterr().out
    report = json.loads(text)
    assert report["order"] == 2 and report["verdict"] == "form-closed"
    cert = tmp_path / "fig3d.json"
    cert.write_text(text)
    assert check_command(_check_args(cert, SECOND / "fig3d.toml")) == 0
    out = capsys.readouterr().out
    assert "verified: form-closed at w0 = (u_x, x_1, x_2) = (0, -1, 1)" in out
    assert f"configuration: the [at] of {SECOND / 'fig3d.toml'}" in out
    report["second_order"]["reduced_form"] = [["8"]]
    cert.write_text(json.dumps(report))
    assert check_command(_check_args(cert)) == 1
    assert "certificate FAILS" in capsys.readouterr().out


def test_certify_at_off_centre(capsys):
    argv = _certify_args(SECOND / "fig3d.toml", at=["u_x=1/2,x_1=-1/2,x_2=3/2"])
    assert second_order_command(argv) == 0
    assert "verdict: not-form-closed (order 1)" in capsys.readouterr().out


@pytest.mark.parametrize("at, message", [
    (["u_x=1/2"], "not 0"),
    (["q=1"], "unknown variable 'q'"),
])
def test_certify_bad_at(at, message):
    with pytest.raises(InputError, match=message):
        second_order_command(_certify_args(SECOND / "fig3d.toml", at=at))


def test_check_says_which_configuration_it_checked(capsys, tmp_path):
    """A report made with --at is checked at its own w0, and the output says it is not the file's [at]."""
    fig3d = SECOND / "fig3d.toml"
    at = "u_x=1/2,x_1=-1/2,x_2=3/2"
    assert second_order_command(_certify_args(fig3d, at=[at], json_=True)) == 0
    cert = tmp_path / "off.json"
    cert.write_text(capsys.readouterr().out)
    assert check_command(_check_args(cert, fig3d)) == 0
    out = capsys.readouterr().out
    assert "verified: not-form-closed at w0 = (u_x, x_1, x_2) = (1/2, -1/2, 3/2)" in out
    assert f"configuration: NOT the [at] of {fig3d}, which is (0, -1, 1): the report was made with --at" in out
    # with --at the report must be about exactly that configuration
    assert check_command(_check_args(cert, fig3d, at=[at])) == 0
    assert "configuration: the --at configuration" in capsys.readouterr().out
    assert check_command(_check_args(cert, fig3d, at=["u_x=-1/2,x_1=-3/2,x_2=1/2"])) == 1
    assert "system.at differs" in capsys.readouterr().out
    # a report whose w0 is not a configuration at all
    report = json.loads(cert.read_text())
    report["system"]["at"] = ["1/2", "pi/0", "x"]
    cert.write_text(json.dumps(report))
    assert check_command(_check_args(cert, fig3d)) == 1
    assert "system.at is not a configuration" in capsys.readouterr().out


@pytest.mark.parametrize("system", [[], "fig3d", None, {"at": 3}])
def test_check_command_malformed_system_field_fails_cleanly(capsys, tmp_path, system):
    report = _report("fig3d")
    report["system"] = system
    cert = tmp_path / "bad.json"
    cert.write_text(json.dumps(report))
    assert check_command(_check_args(cert, SECOND / "fig3d.toml")) == 1
    assert "certificate FAILS: the report's" in capsys.readouterr().out


def test_check_command_through_the_cli(capsys, tmp_path):
    from symclosure.cli import main

    report = _report("fig3d")
    report["system"] = []
    cert = tmp_path / "bad.json"
    cert.write_text(json.dumps(report))
    assert main(["check", str(cert), "--system", str(SECOND / "fig3d.toml")]) == 1
    captured = capsys.readouterr()
    assert "certificate FAILS" in captured.out and "Traceback" not in captured.err


@pytest.mark.parametrize("content, message", [
    (b"\xff\xfe\x00binary", "not a UTF-8 text file"),
    (b"{not json", "not valid JSON"),
    (None, "is a directory"),
])
def test_check_command_unreadable_report_is_an_input_error(tmp_path, content, message):
    cert = tmp_path / "r.json"
    if content is None:
        cert.mkdir()
    else:
        cert.write_bytes(content)
    with pytest.raises(InputError, match=message) as exc:
        check_command(_check_args(cert, SECOND / "fig3d.toml"))
    assert str(cert) in str(exc.value)


def test_missing_file_is_an_input_error():
    with pytest.raises(InputError, match="no such file"):
        load_system(SECOND / "no-such-file.toml")


def test_non_utf8_and_directory_system_files_are_input_errors(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_bytes(b"[system]\nname = \"\xff\xfe\"\n")
    with pytest.raises(InputError, match="not a UTF-8 text file") as exc:
        load_system(bad)
    assert str(bad) in str(exc.value)
    with pytest.raises(InputError, match="is a directory"):
        load_system(tmp_path)


# -- issue 14, items 3 and 8: readable summaries and Jupyter display of order-2 results ---------
def test_the_summary_prints_the_reduced_form_by_rows_not_as_a_python_list():
    from symclosure.order2.second_order import second_order_summary

    one = second_order_summary(certify_second_order(load_system(SECOND / "fig2b.toml")))
    assert "reduced form R = Z^T Q Z = [-3] (1 x 1)" in one and "leading minors [-3], signs (-)" in one
    s = system_from_text(["x", "y", "z"], ["z - x**2 - y**2", "-z - x**2 - 2*y**2"], [0, 0, 0])
    two = second_order_summary(certify_second_order(s))
    assert "reduced form R = Z^T Q Z (2 x 2), by rows:\n    [-4, 0]\n    [0, -6]" in two
    assert "signs (-, +)" in two
    for text in (one, two):
        assert "['" not in text and "[[" not in text


def test_order2_html_headlines_the_exact_verdict_and_shows_the_proof():
    r = certify_second_order(system_from_text(["x", "y"], ["y + x**2", "-y - 2*x**2"], [0, 0]))
    html = r._repr_html_()
    assert html.index("form-closed</strong> (order 2, exact)") < html.index("<table")
    assert "first order (eq. 36-38): undetermined" in html and "λ = [1, 1]" in html
    assert "free-motion basis z = [1, 0]" in html and ">-2</td>" in html  # R = [-2]
    tex = r._repr_latex_()
    assert r"\text{form-closed (order 2):}" in tex and r"R = Z^{T} Q Z = \begin{bmatrix}-2\end{bmatrix}" in tex


def test_order2_html_shows_an_escape_path_and_escapes_names():
    s = system_from_text(["x", "y"], ["y", "x**2 - y"], [0, 0], names=["<floor>", "roof & wall"])
    r = certify_second_order(s)
    assert r.verdict is Verdict.NOT_FORM_CLOSED
    html = r._repr_html_()
    assert "escape path w(t) = w0 + t" in html and "<floor>" not in html and "&lt;floor&gt;" in html
    assert "roof &amp; wall" in html


def test_order2_html_when_first_order_decides():
    r = certify_second_order(system_from_text(["x"], ["x", "-x + x**2"], [0]))
    assert r.order == 1 and r.certificate is None
    html = r._repr_html_()
    assert f"{r.verdict.value}</strong> (order 1, exact)" in html and "first order decides" in html
    assert "R = Z" not in r._repr_latex_()
