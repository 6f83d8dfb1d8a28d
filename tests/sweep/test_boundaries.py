"""Exact verdict boundaries (symclosure.sweep.boundaries; issue 13 item 4), against hand calculations."""

from fractions import Fraction as F

import pytest
import sympy

from symclosure import certify
from symclosure.errors import InputError, UnsupportedEntryError
from symclosure.sweep.boundaries import boundary_curves, matrix_boundaries, model_boundaries, parse_range

x, y, s = sympy.symbols("x y s", real=True)

# A square [-1, 1]^2 (planar motions u_x, u_y, psi_z) held by four locked jaws: left at (-1, 0) pushing +x,
# right at (1, -s) pushing -x (its first joint s slides it along the face), bottom at (0, -1) pushing +y,
# top at (1/2, 1) pushing -y.
SQUARE = """[model]
name = "A square held by four locked jaws; the right jaw offset by s along its face"

[object]
motions = "planar"

[[fingers]]
name = "left"
joints = [{ name = "x_1", kind = "prismatic" }]
lengths = [0]
base = { position = [-1, 0, 0] }

[[fingers]]
name = "right"
joints = [{ name = "s", kind = "prismatic", axis = "y" }, { name = "x_2", kind = "prismatic" }]
lengths = [0, 0]
base = { position = [1, 0, 0], rotation = { z = "180 deg" } }

[[fingers]]
name = "bottom"
joints = [{ name = "x_3", kind = "prismatic" }]
lengths = [0]
base = { position = [0, -1, 0], rotation = { z = "90 deg" } }

[[fingers]]
name = "top"
joints = [{ name = "x_4", kind = "prismatic" }]
lengths = [0]
base = { position = ["1/2", 1, 0], rotation = { z = "-90 deg" } }

[[contacts]]
name = "L"
finger = "left"
phalanx = 1
location = 0
normal = [1, 0, 0]

[[contacts]]
name = "R"
finger = "right"
phalanx = 2
location = 0
normal = [1, 0, 0]

[[contacts]]
name = "B"
finger = "bottom"
phalanx = 1
location = 0
normal = [1, 0, 0]

[[contacts]]
name = "T"
finger = "top"
phalanx = 1
location = 0
normal = [1, 0, 0]

[[transmission.actuators]]
name = "m_1"
control = "locked"
[[transmission.actuators]]
name = "m_s"
control = "locked"
[[transmission.actuators]]
name = "m_2"
control = "locked"
[[transmission.actuators]]
name = "m_3"
control = "locked"
[[transmission.actuators]]
name = "m_4"
control = "locked"

[[transmission.links]]
from = "m_1"
to = "x_1"
kind = "lead_screw"
ratio = 1
[[transmission.links]]
from = "m_s"
to = "s"
kind = "lead_screw"
ratio = 1
[[transmission.links]]
from = "m_2"
to = "x_2"
kind = "lead_screw"
ratio = 1
[[transmission.links]]
from = "m_3"
to = "x_3"
kind = "lead_screw"
ratio = 1
[[transmission.links]]
from = "m_4"
to = "x_4"
kind = "lead_screw"
ratio = 1

[configuration]
s = 0
x_1 = 0
x_2 = 0
x_3 = 0
x_4 = 0
"""


def _four_contacts(torque):
    """Wrenches (f_x, f_y, p x n) of four fixed contacts on a square, the second with the given torque.

    By hand: lambda^T W = 0 needs lambda_1 = lambda_2, lambda_3 = lambda_4 and
    torque * lambda_2 - lambda_4 = 0, so positive weights exist iff torque > 0 (then rank 3:
    form-closed); torque < 0: no nonzero weights, a strict motion (not form-closed); torque = 0:
    rows 1, 2 are equalities, the others are not (undetermined).
    """
    return sympy.Matrix([[1, 0, 0], [-1, 0, torque], [0, 1, 0], [0, -1, -1]])


def test_algebraic_boundaries_by_hand():
    b = matrix_boundaries(_four_contacts(s**2 - 2), s, -2, 2)
    r2 = sympy.sqrt(2)
    assert [(p.verdict, p.low, p.high, p.low_closed, p.high_closed) for p in b.pieces] == [
        ("form-closed", -2, -r2, True, False),
        ("undetermined", -r2, -r2, True, True),
        ("not-form-closed", -r2, r2, False, False),
        ("undetermined", r2, r2, True, True),
        ("form-closed", r2, 2, False, True),
    ]
    assert b.lines()[2] == "not-form-closed for s in (-sqrt(2), sqrt(2))"
    assert b.changes == (-r2, r2)
    assert [str(p.as_expr()) for p in b.polynomials] == ["s**2 - 2"]


def test_every_piece_holds_at_other_points():
    # An independent check: certify at points the study never used.
    b = matrix_boundaries(_four_contacts(s**2 - 2), s, -2, 2)
    for q in ("-2", "-3/2", "-141/100", "-1", "0", "7/5", "142/100", "19/10", "2"):
        q = sympy.Rational(q)
        piece = next(p for p in b.pieces if (p.low < q or (p.low_closed and p.low == q))
                     and (q < p.high or (p.high_closed and p.high == q)))
        assert certify(_four_contacts(q**2 - 2)).verdict.value == piece.verdict


def test_a_denominator_makes_a_point_undefined():
    b = matrix_boundaries(_four_contacts(1 / s), s, -1, 1)
    assert b.lines() == ["not-form-closed for s in [-1, 0)", "undefined for s = 0: a denominator of M vanishes",
                         "form-closed for s in (0, 1]"]


def test_a_denominator_at_an_end_of_the_range():
    b = matrix_boundaries(_four_contacts(1 / s), s, 0, 1)
    assert b.lines() == ["undefined for s = 0: an entry of M divides by zero", "form-closed for s in (0, 1]"]


def test_a_boundary_at_an_end_of_the_range():
    b = matrix_boundaries(_four_contacts(s), s, F(-1, 3), 0)
    assert b.lines() == ["not-form-closed for s in [-1/3, 0)", "undetermined for s = 0"]


def test_a_cubic_root_is_certified_in_its_number_field():
    # s^3 - s - 1 has one real root r (about 1.3247). At r the torque entry is exactly 0 once reduced
    # modulo the polynomial (the undetermined case of _four_contacts); r is written by radicals (Cardano).
    b = matrix_boundaries(_four_contacts(s**3 - s - 1), s, 0, 2)
    assert [p.verdict for p in b.pieces] == ["not-form-closed", "undetermined", "form-closed"]
    assert b.lines()[1] == "undetermined for s = CRootOf(x**3 - x - 1, 0)"


def test_a_root_that_cannot_be_certified_is_said_so():
    # s^5 - s - 1 is irreducible and not solvable by radicals: its real root (about 1.1673) is left undecided.
    b = matrix_boundaries(_four_contacts(s**5 - s - 1), s, 0, 2)
    assert [p.verdict for p in b.pieces] == ["not-form-closed", "cannot decide", "form-closed"]
    assert "could not be certified" in b.pieces[1].why and "\n" not in b.lines()[1]


def test_constant_matrix_is_one_piece():
    b = matrix_boundaries(sympy.Matrix([[1, -1, 0], [-1, 0, 1], [0, 1, 0], [0, 0, -1]]), s, 0, 1)  # eq. 41
    assert b.lines() == ["form-closed for s in [0, 1]"] and b.polynomials == ()


def test_model_boundary_by_hand(tmp_path):
    path = tmp_path / "square.toml"
    path.write_text(SQUARE)
    # Wrenches: left (1, 0, 0), right (-1, 0, -s), bottom (0, 1, 0), top (0, -1, -1/2). Weights need
    # lambda_L = lambda_R, lambda_B = lambda_T and -s lambda_R - lambda_T / 2 = 0: positive iff s < 0.
    # The locked actuators are equalities whatever s, so otherwise the grasp is undetermined.
    b = model_boundaries(str(path), "s", -1, 1)
    assert b.lines() == ["form-closed for s in [-1, 0)", "undetermined for s in [0, 1]"]
    assert [str(p.as_expr()) for p in b.polynomials] == ["s"]
    assert model_boundaries(str(path), "s", -1, 1, at=["x_2=0"]).lines() == b.lines()


def test_model_refusals(tmp_path):
    path = tmp_path / "square.toml"
    path.write_text(SQUARE)
    with pytest.raises(InputError, match="--vary q: not a coordinate of the model; expected one of"):
        model_boundaries(str(path), "q", 0, 1)
    with pytest.raises(InputError, match="psi_z is an angle; give its range as half-angle tangents"):
        model_boundaries(str(path), "psi_z", 0, 1)
    with pytest.raises(InputError, match="tan_half: bounds are for angles"):
        model_boundaries(str(path), "s", 0, 1, tan_half=True)


def test_refusals_in_one_line():
    with pytest.raises(UnsupportedEntryError, match=r"M\[1, 2\] = sqrt\(s\) is not a rational function of s"):
        matrix_boundaries(_four_contacts(sympy.sqrt(s)), s, 0, 1)
    with pytest.raises(InputError, match="empty or reversed"):
        matrix_boundaries(_four_contacts(s), s, 1, 1)
    with pytest.raises(InputError, match="M depends on y besides s"):
        matrix_boundaries(_four_contacts(s + y), s, 0, 1)
    for text, says in (("s=1..0", "empty or reversed"), ("s=0:1", "expected NAME=A..B"),
                       ("s=0..1e-3.5", "upper bound"), ("=0..1", "expected NAME=A..B")):
        with pytest.raises(InputError, match=says):
            parse_range(text)
    assert parse_range("s = -1/2 .. 0.25") == ("s", F(-1, 2), F(1, 4), False)
    with pytest.raises(InputError, match="both bounds"):
        parse_range("t=tan_half:0..1")


def test_boundary_curves_in_two_dimensions():
    # Torque y - x^2 on the second contact, -1/(x - 1) on the fourth: the curves y = x^2 and x = 1.
    M = sympy.Matrix([[1, 0, 0], [-1, 0, y - x**2], [0, 1, 0], [0, -1, -1 / (x - 1)]])
    assert [str(p.as_expr()) for p in boundary_curves(M, x, y)] == ["x - 1", "x**2 - y"]
    # Off the curves the verdict is constant on each region: sample both sides of y = x^2 (x < 1).
    def verdict(a, b):
        return certify(M.xreplace({x: a, y: b})).verdict.value
    assert verdict(0, 1) == verdict(F(1, 2), 1) == "not-form-closed"  # y > x^2 and x < 1: torque ratio < 0
    assert verdict(0, -1) == "form-closed"


def test_command_line(tmp_path, capsys):
    from symclosure.cli import main

    path = tmp_path / "square.toml"
    path.write_text(SQUARE)
    assert main(["boundaries", str(path), "--vary", "s=-1..1"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[1:3] == ["  form-closed for s in [-1, 0)", "  undetermined for s in [0, 1]"]
    assert main(["boundaries", str(path), "--vary", "s=-1/2..1/2", "--json"]) == 0
    import json

    data = json.loads(capsys.readouterr().out)
    assert [p["verdict"] for p in data["pieces"]] == ["form-closed", "undetermined"] and data["polynomials"] == ["s"]


@pytest.mark.parametrize("vary, says", [
    ("s=1..-1", "empty or reversed"),
    ("q=0..1", "not a coordinate of the model"),
    ("s=0..1e-3.5", "upper bound"),
    ("psi_z=0..1", "is an angle"),
])
def test_command_line_bad_input_is_one_line_and_status_2(tmp_path, capsys, vary, says):
    from symclosure.cli import main

    path = tmp_path / "square.toml"
    path.write_text(SQUARE)
    assert main(["boundaries", str(path), "--vary", vary]) == 2
    err = capsys.readouterr().err
    assert says in err and err.count("\n") == 1


def test_an_angle_through_its_half_tangent():
    # Fig. 4 (revolute fingers): M is rational in t = tan(theta_1_1 / 2). Independent check: certify the
    # model itself (symclosure certify MODEL --at theta_1_1=tan_half:q) at points the study did not use.
    from pathlib import Path

    from symclosure.model.modelfile import load

    model = load(str(Path(__file__).parents[2] / "derivations" / "fig4.toml"))
    b = model_boundaries(model, "theta_1_1", -1, 1, tan_half=True)
    assert b.name == "tan(theta_1_1/2)" and b.lines()[0].startswith(b.pieces[0].verdict + " for tan(theta_1_1/2) in [-1")
    cfg = model.configuration_with({})
    for q in ("-9/10", "-1/3", "1/5", "1/4", "3/10", "2/3", "1"):
        q = sympy.Rational(q)
        piece = next(p for p in b.pieces if (p.low < q or (p.low_closed and p.low == q))
                     and (q < p.high or (p.high_closed and p.high == q)))
        M = model.matrix.at({**cfg, "theta_1_1": f"tan_half:{q}"})
        assert certify(M).verdict.value == piece.verdict


def _piece_at(b, q):
    return next(p for p in b.pieces if (p.low < q or (p.low_closed and p.low == q))
                and (q < p.high or (p.high_closed and p.high == q)))


from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.integers(-3, 3), min_size=2, max_size=4), st.lists(st.integers(-3, 3), min_size=1, max_size=3),
       st.lists(st.fractions(min_value=-2, max_value=2, max_denominator=7), min_size=3, max_size=6))
def test_pieces_agree_with_certify_anywhere(top, right, points):
    # Random polynomial torques on two contacts of the square: every piece's verdict holds wherever we look.
    t_right = sum(c * s**k for k, c in enumerate(top))
    t_top = sum(c * s**k for k, c in enumerate(right))
    M = sympy.Matrix([[1, 0, 0], [-1, 0, t_right], [0, 1, 0], [0, -1, t_top]])
    b = matrix_boundaries(M, s, -2, 2)
    assert all(p.verdict != "cannot decide" or p.is_point for p in b.pieces)
    for q in points:
        q = sympy.Rational(q.numerator, q.denominator)
        piece = _piece_at(b, q)
        if piece.verdict in ("cannot decide",):
            continue
        assert certify(M.xreplace({s: q})).verdict.value == piece.verdict


def test_feasibility_is_bounded_exactly_too():
    # Fig. 3d with the jaws at x_1 = -1, x_2 = 1 and the box 2 wide: the left contact's gap is u_x (by hand:
    # the box's left face is at u_x - 1, the jaw at -1), so only u_x = 0 is a grasp (eq. 47/56: undetermined).
    from pathlib import Path

    b = model_boundaries(str(Path(__file__).parents[2] / "derivations" / "fig3d.toml"), "u_x", F(-1, 2), F(1, 2))
    assert [(p.verdict, p.low, p.high, p.low_closed, p.high_closed) for p in b.pieces] == [
        ("infeasible", F(-1, 2), 0, True, False), ("undetermined", 0, 0, True, True),
        ("infeasible", 0, F(1, 2), False, True)]
    assert "penetrates" in b.pieces[0].why and "does not touch" in b.pieces[2].why


def test_model_boundary_curves(tmp_path):
    from symclosure.sweep.boundaries import model_boundary_curves

    path = tmp_path / "square.toml"
    path.write_text(SQUARE)
    # M depends on s only (the right jaw's torque -s): the one curve is s = 0, whatever x_2.
    assert [str(p.as_expr()) for p in model_boundary_curves(str(path), "s", "x_2")] == ["s"]
    with pytest.raises(InputError, match="psi_z: not a length or position coordinate"):
        model_boundary_curves(str(path), "s", "psi_z")


def test_conditions_are_decided_exactly_at_irrational_roots():
    # A gap s^2 - 2 that must be 0: only s = sqrt(2) is feasible, where the torque sqrt(2) > 0 closes the grasp.
    def touching(v):
        if v**2 - 2 != 0:
            raise InputError("gap is not 0")
        return _four_contacts(s).xreplace({s: v})
    b = matrix_boundaries(_four_contacts(s), s, 0, 2, evaluate=touching, conditions=[(s**2 - 2, "eq", "gap")])
    assert [(p.verdict, p.low, p.high) for p in b.pieces] == [
        ("infeasible", 0, sympy.sqrt(2)), ("form-closed", sympy.sqrt(2), sympy.sqrt(2)), ("infeasible", sympy.sqrt(2), 2)]
    # A side condition s^2 - 2 >= 0: feasible from sqrt(2) on.
    def evaluate(v):
        if v**2 - 2 < 0:
            raise InputError("side fails")
        return _four_contacts(s).xreplace({s: v})
    b = matrix_boundaries(_four_contacts(s), s, 0, 2, evaluate=evaluate, conditions=[(s**2 - 2, "ge", "side")])
    assert b.lines()[0].startswith("infeasible for s in [0, sqrt(2))") and b.lines()[1] == "form-closed for s in [sqrt(2), 2]"


def test_a_removable_singularity_is_a_boundary_not_a_whole_interval():
    # (s^2 - s)/s cancels to s - 1, but M as written divides by zero at s = 0: s = 0 alone is undefined.
    # By hand (torque s - 1 off s = 0): negative on [-1, 1) except 0, not form-closed; 0 at s = 1, undetermined.
    M = _four_contacts((s**2 - s) / s)
    b = matrix_boundaries(M, s, -1, 1)
    assert b.lines() == ["not-form-closed for s in [-1, 0)", "undefined for s = 0: a denominator of M vanishes",
                         "not-form-closed for s in (0, 1)", "undetermined for s = 1"]
    for q in (F(-1, 2), F(1, 2)):  # independent check at points the study did not use
        assert certify(M.xreplace({s: sympy.Rational(q.numerator, q.denominator)})).verdict.value == "not-form-closed"
    # A nested written denominator, 1/(1 + 1/s): undefined at s = 0 and s = -1 although it cancels to s/(s + 1).
    b = matrix_boundaries(_four_contacts(1 / (1 + 1 / s)), s, -2, 1)
    assert [(p.verdict, p.low) for p in b.pieces if p.is_point] == [("undefined", -1), ("undefined", 0)]
    x2 = sympy.Symbol("y", real=True)
    assert [str(p.as_expr()) for p in boundary_curves(_four_contacts((s**2 - s * x2) / s), s, x2)] == ["s", "s - y"]


def test_a_minor_beyond_the_degree_limit_is_refused_naming_the_limit():
    from symclosure.errors import LimitError
    from symclosure.limits import MAX_BOUNDARY_DEGREE

    n = MAX_BOUNDARY_DEGREE + 1
    with pytest.raises(LimitError, match=f"degree {n} .*symclosure.limits.MAX_BOUNDARY_DEGREE = {MAX_BOUNDARY_DEGREE}"):
        matrix_boundaries(_four_contacts(s**n - 2), s, -2, 2)


def test_roots_beyond_radicals_are_undecided_without_trying_certify(monkeypatch):
    # T_13(s) = s * (an irreducible of degree 12): 13 simple roots in (-1, 1), the torque changing sign at each.
    # The 12 irrational ones are CRootOf, which the exact path cannot enclose: "cannot decide" at once, never a
    # certify call on a matrix holding a CRootOf (at degree 61 those calls took over a minute, all failing).
    from symclosure.core import dispatch

    real = dispatch.certify
    def no_crootof(A, *args, **kwargs):
        assert not sympy.Matrix(A).has(sympy.CRootOf)
        return real(A, *args, **kwargs)
    monkeypatch.setattr(dispatch, "certify", no_crootof)
    b = matrix_boundaries(_four_contacts(sympy.chebyshevt(13, s)), s, -1, 1)
    points = [p for p in b.pieces if p.is_point and p.low not in (-1, 1)]
    assert len(points) == 13 and [p.verdict for p in points].count("cannot decide") == 12
    assert all("degree 12" in p.why and "could not be certified" in p.why for p in points if p.verdict == "cannot decide")
    opens = [p.verdict for p in b.pieces if not p.is_point]
    assert opens == ["not-form-closed", "form-closed"] * 7  # T_13 < 0 just right of -1 (odd degree), then alternating
