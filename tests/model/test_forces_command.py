"""``symclosure forces``: contact forces f = J^-T T^-T t and ejection from a model file (commands.py)."""

import argparse
from pathlib import Path

import pytest
import sympy

from symclosure.errors import InputError
from symclosure.cli.forces import add_arguments as add_forces_arguments
from symclosure.model.commands import forces_command, model_forces, parse_torques
from symclosure.model.forces import finger_forces, forces_report
from symclosure.model.fourbar import FourBarFinger, HalfTangent as H
from symclosure.model.tendon import PulleyFinger

ROOT = Path(__file__).resolve().parents[2]
SARAH = str(ROOT / "derivations" / "sarah_like.toml")
FIG4 = str(ROOT / "derivations" / "fig4.toml")
Q = sympy.Rational


def run(argv, capsys):
    """Through a sub-parser built exactly as the lead wires it in symclosure/cli.py."""
    parser = argparse.ArgumentParser(prog="symclosure")
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("forces", help="contact forces and ejection")
    add_forces_arguments(p)
    p.set_defaults(run=forces_command)
    args = parser.parse_args(["forces", *argv])
    assert args.run(args) == 0
    return capsys.readouterr().out


# --------------------------------------------------------------------------- independent checks


def _cs(a):
    return (a.cos, a.sin) if isinstance(a, H) else (sympy.cos(a), sympy.sin(a))


def contact_normal_velocities(lengths, locations, thetas, rates):
    """Not the library: v_i = y_i . d/dt (O_i + k_i e(Theta_i)) for relative joint angles (as in test_forces.py)."""
    n = len(lengths)
    angles = []
    c, s, w = sympy.Integer(1), sympy.Integer(0), sympy.Integer(0)
    for j in range(n):
        cj, sj = _cs(thetas[j])
        c, s = c * cj - s * sj, s * cj + c * sj
        w = w + rates[j]
        angles.append((c, s, w))
    v = []
    for i in range(n):
        vel = sympy.Matrix([0, 0])
        for p in range(i + 1):
            cp, sp, wp = angles[p]
            vel += (locations[i] if p == i else lengths[p]) * wp * sympy.Matrix([-sp, cp])
        ci, si, _ = angles[i]
        v.append(vel.dot(sympy.Matrix([-si, ci])))
    return v


def fourbar_actuator_rate(lengths, cranks, rockers, thetas, psis, rates):
    """Not the library: theta_a' of a four-bar finger (offsets 0) by differentiating |A_i - B_i|^2 along the motion.

    Geometry of Fig. 7a as in the module docstring of fourbar.py: O_{i+1} = O_i + l_i e(Theta_i),
    A_i = O_i + a_i e(psi_i), B_i = O_{i+1} + c_i e(psi_{i+1}) (e(Theta_n) for the last stage).
    The couplers are constant, so d/dt |A_i - B_i|^2 = 0 gives the crank rates psi_i'.
    """
    n = len(lengths)
    tt = sympy.symbols(f"t1:{n + 1}", real=True)
    pp = sympy.symbols(f"p1:{n}", real=True)
    e = lambda x: sympy.Matrix([sympy.cos(x), sympy.sin(x)])  # noqa: E731
    Theta = [sum(tt[: j + 1]) for j in range(n)]
    O = [sympy.zeros(2, 1)]
    for i in range(n - 1):
        O.append(O[-1] + lengths[i] * e(Theta[i]))
    F = []
    for i in range(n - 1):
        A = O[i] + cranks[i] * e(pp[i])
        B = O[i + 1] + rockers[i] * e(pp[i + 1] if i + 1 < n - 1 else Theta[n - 1])
        F.append((A - B).dot(A - B))
    sub = {}
    for x, a in list(zip(tt, thetas)) + list(zip(pp, psis)):
        c, s = _cs(a)
        sub[sympy.cos(x)], sub[sympy.sin(x)] = c, s
    Fp = sympy.Matrix(F).jacobian(pp).applyfunc(lambda z: sympy.expand_trig(z).xreplace(sub))
    Ft = sympy.Matrix(F).jacobian(tt).applyfunc(lambda z: sympy.expand_trig(z).xreplace(sub))
    psi_dot = Fp.LUsolve(-Ft * sympy.Matrix(rates))
    return sympy.simplify(psi_dot[0])


def virtual_work_gap(forces, torques, omega, v):
    return sympy.simplify(sum(a * b for a, b in zip(torques, omega)) - sum(a * b for a, b in zip(forces, v)))


SARAH_AT = [sympy.pi / 2, H(Q(1, 2)), H(Q(1, 4))], [H(2), H(-3)]  # the file's [configuration]
SARAH_K = (2, 1, Q(1, 2))
SARAH_L = (3, Q(3, 2), 1)


def sarah_direct(torques, thetas=SARAH_AT[0], psis=SARAH_AT[1]):
    """finger_forces called directly on a FourBarFinger designed from the file's comments."""
    at_design = {"theta_1": SARAH_AT[0][0], "theta_2": SARAH_AT[0][1], "theta_3": SARAH_AT[0][2],
                 "psi_1": SARAH_AT[1][0], "psi_2": SARAH_AT[1][1]}
    f = FourBarFinger.design(SARAH_L, cranks=(1, Q(1, 2)), rockers=(1, Q(1, 2)), offsets=(0, 0), at=at_design)
    at = {"theta_1": thetas[0], "theta_2": thetas[1], "theta_3": thetas[2], "psi_1": psis[0], "psi_2": psis[1]}
    return finger_forces(f, SARAH_K, at, torques)


# --------------------------------------------------------------------------- four-bar: sarah_like.toml


@pytest.mark.parametrize("torques", [(1, 0, 0), (1, Q(-1, 10), Q(-1, 10)), (1, Q(-3, 2), -1), (Q(5, 2), Q(1, 3), Q(-2, 7))])
def test_sarah_forces_equal_finger_forces_and_virtual_work(torques):
    text = "f1=" + ",".join(str(t) for t in torques)
    (r,) = model_forces(SARAH, torques=[text], finger="f1")
    direct = sarah_direct(torques)
    assert r.result == direct
    assert r.locations == SARAH_K and r.torques == tuple(sympy.sympify(t) for t in torques)
    for rates in ((1, 0, 0), (Q(1, 2), Q(-1, 3), Q(2, 7)), (0, 1, -1)):
        rates = tuple(sympy.sympify(x) for x in rates)
        omega = [fourbar_actuator_rate(SARAH_L, (1, Q(1, 2)), (1, Q(1, 2)), *SARAH_AT, rates), *rates[1:]]
        v = contact_normal_velocities(SARAH_L, SARAH_K, SARAH_AT[0], rates)
        assert virtual_work_gap(r.result.forces, r.result.torques, omega, v) == 0


def test_sarah_ejection_and_non_ejection_are_reported(capsys):
    out = run([SARAH, "--finger", "f1", "--torques", "f1=1,-1/10,-1/10"], capsys)
    r = sarah_direct((1, Q(-1, 10), Q(-1, 10)))
    assert r.ejected == (2,) and r.forces[1] == Q(-22875, 12988)
    assert "\n".join("  " + line for line in forces_report(r).splitlines()) in out
    assert "phalanx 2: f_2 = -22875/12988  negative: ejection" in out
    assert out.rstrip().endswith("summary: ejection at f1 phalanx 2")
    assert "finger f1 (four-bar drive from a_1):" in out
    assert "t = (T_a, T_2, T_3) = (1, -1/10, -1/10)" in out

    out = run([SARAH, "--finger", "f1", "--torques", "f1=1,-3/2,-1"], capsys)
    r = sarah_direct((1, Q(-3, 2), -1))
    assert r.stable and all(s == 1 for s in r.signs)
    assert r.forces == (Q(16221, 64940), Q(1573, 12988), Q(27, 382))
    assert "\n".join("  " + line for line in forces_report(r).splitlines()) in out
    assert out.rstrip().endswith("summary: no ejection")


def test_sarah_every_finger_and_default_torques(capsys):
    out = run([SARAH, "--torques", "f2=1,-3/2,-1"], capsys)
    for f in ("f1", "f2", "f3"):
        assert f"finger {f} (four-bar drive from a_{f[1]}):" in out
    assert out.count("(default: unit actuator torque, no springs)") == 2
    assert out.rstrip().endswith("summary: ejection at f1 phalanx 2, f3 phalanx 2")
    results = model_forces(SARAH, torques=["f2=1,-3/2,-1"])
    assert [r.default_torques for r in results] == [True, False, True]
    assert results[0].result == results[2].result == sarah_direct((1, 0, 0))
    assert results[1].result == sarah_direct((1, Q(-3, 2), -1))


def test_sarah_other_configurations_that_close_the_loops():
    # the other assembly of stage 1 (crank at 90 deg also closes loop 1: |A_1 B_1|^2 = 65/25)
    (r,) = model_forces(SARAH, at=["psi_1_1=tan_half:1"], finger="f1")
    assert r.result == sarah_direct((1, 0, 0), psis=(H(1), H(-3)))
    assert r.result.ejected == (1, 3)
    rates = (Q(1, 2), Q(-1, 3), Q(2, 7))
    omega = [fourbar_actuator_rate(SARAH_L, (1, Q(1, 2)), (1, Q(1, 2)), SARAH_AT[0], (H(1), H(-3)), rates), *rates[1:]]
    v = contact_normal_velocities(SARAH_L, SARAH_K, SARAH_AT[0], rates)
    assert virtual_work_gap(r.result.forces, r.result.torques, omega, v) == 0
    # the whole finger turned rigidly about joint 1 by 2 atan(1/3): theta_1, psi_1, psi_2 (absolute) all turn
    (r2,) = model_forces(SARAH, at=["theta_1_1=tan_half:2,psi_1_1=tan_half:7,psi_2_1=tan_half:-4/3"], finger="f1")
    assert r2.result == sarah_direct((1, 0, 0))


def test_sarah_irrational_configuration_is_exact():
    # turned rigidly by 30 deg: cos and sin of the cranks are irrational; signs decided exactly
    at = ["theta_1_1=120deg", "psi_1_1=2*atan(2)+pi/6", "psi_2_1=2*atan(-3)+pi/6"]
    (r,) = model_forces(SARAH, at=at, finger="f1", torques=["f1=1,-1/10,-1/10"])
    assert r.result.forces == sarah_direct((1, Q(-1, 10), Q(-1, 10))).forces and r.result.ejected == (2,)


# --------------------------------------------------------------------------- tendon: fig4.toml

FIG4_L, FIG4_K = (3, 2), (2, 1)


def fig4_direct(torques, theta2):
    return finger_forces(PulleyFinger((1, 1, 2, 1)), FIG4_K, {"theta_1": sympy.pi / 2, "theta_2": theta2}, torques,
                         lengths=FIG4_L)


@pytest.mark.parametrize("theta2, text", [(H(Q(1, 2)), None), (H(Q(1, 3)), "tan_half:1/3"), (sympy.pi / 6, "30deg"),
                                          (sympy.pi / 4, "pi/4")])
@pytest.mark.parametrize("torques", [(1, 0), (1, Q(-1, 4)), (1, Q(-1, 7)), (Q(3, 2), Q(1, 5))])
def test_fig4_tendon_forces_equal_finger_forces_and_virtual_work(theta2, text, torques):
    at = [f"theta_2_1={text}"] if text else []
    (r,) = model_forces(FIG4, at=at, torques=["f1=" + ",".join(map(str, torques))], finger="f1")
    assert r.result == fig4_direct(torques, theta2)
    for rates in ((1, 0), (Q(2, 3), Q(-5, 4))):
        rates = tuple(sympy.sympify(x) for x in rates)
        # eq. 32 with r = (1, 1, 2, 1): theta_a' = (r_2/r_1) theta_1' + (r_2 r_4)/(r_1 r_3) theta_2'
        omega = [rates[0] + rates[1] / 2, rates[1]]
        v = contact_normal_velocities(FIG4_L, FIG4_K, (sympy.pi / 2, theta2), rates)
        assert virtual_work_gap(r.result.forces, r.result.torques, omega, v) == 0


def test_fig4_ejection_verge_and_stable(capsys):
    out = run([FIG4, "--finger", "f1"], capsys)  # default t = (1, 0): the proximal phalanx would pull
    assert "phalanx 1: f_1 = -1/5  negative: ejection" in out and out.rstrip().endswith("summary: ejection at f1 phalanx 1")
    assert "t = (T_a, T_2) = (1, 0)  (default: unit actuator torque, no springs)" in out
    out = run([FIG4, "--finger", "f1", "--torques", "f1=1,-1/7"], capsys)  # f_1 = 0 exactly
    assert "phalanx 1: f_1 = 0  zero: on the verge of ejection" in out and out.rstrip().endswith("summary: no ejection")
    out = run([FIG4, "--finger", "f1", "--torques", "f1=1,-1/4"], capsys)
    assert "phalanx 1: f_1 = 3/20\n" in out and "phalanx 2: f_2 = 1/4\n" in out and out.rstrip().endswith("summary: no ejection")
    assert fig4_direct((1, Q(-1, 4)), H(Q(1, 2))).forces == (Q(3, 20), Q(1, 4))


def test_fig4_irrational_output(capsys):
    out = run([FIG4, "--at", "theta_2_1=30deg", "--torques", "f1=1,0", "--torques", "f2=1,-1/4"], capsys)
    r = fig4_direct((1, 0), sympy.pi / 6)
    assert r.forces == (Q(1, 4) - 3 * sympy.sqrt(3) / 8, Q(1, 2)) and r.ejected == (1,)
    assert "phalanx 1: f_1 = 1/4 - 3*sqrt(3)/8  negative: ejection" in out
    assert "at theta_1_1=90 deg, theta_2_1=30deg" in out
    assert out.rstrip().endswith("summary: ejection at f1 phalanx 1")


# --------------------------------------------------------------------------- other model files


def variant(tmp_path, old, new, name="hand.toml"):
    text = Path(FIG4).read_text(encoding="utf-8")
    assert old in text
    p = tmp_path / name
    p.write_text(text.replace(old, new), encoding="utf-8")
    return str(p)


def test_finger_without_a_drive_gets_a_clear_line(tmp_path, capsys):
    p = variant(tmp_path, '''members = [{ name = "a_1" }, { name = "a_2" }]
tendon = [
    { from = "a_1", finger = "f1", radii = [1, 1, 2, 1] },
    { from = "a_2", finger = "f2", radii = [1, 1, 2, 1] },
]''', '''members = [{ name = "a_1" }]
tendon = [
    { from = "a_1", finger = "f1", radii = [1, 1, 2, 1] },
]''')
    text = Path(p).read_text().replace('    { name = "input f2", kind = "non-backdrivable", at = "a_2", direction = 1 },\n', "")
    Path(p).write_text(text)
    out = run([p], capsys)
    assert "finger f2: no underactuated drive: forces not defined by f = J^-T T^-T t" in out
    assert "finger f1 (tendon drive from a_1):" in out
    out = run([p, "--finger", "f2"], capsys)
    assert "finger f2: no underactuated drive" in out and "summary" not in out and "f_1 =" not in out
    with pytest.raises(InputError, match=r"hand\.toml: --torques f2: finger f2 has no four-bar or tendon drive"):
        model_forces(p, torques=["f2=1,0"])


def test_normal_along_the_phalanx_normal_and_offsets(tmp_path):
    p = variant(tmp_path, 'phalanx = 1\nlocation = 2\n', 'phalanx = 1\nlocation = 2\nnormal = [0, 2, 0]\noffset = "1/3"\n')
    assert model_forces(p, finger="f1")[0].result == model_forces(FIG4, finger="f1")[0].result


# --------------------------------------------------------------------------- bad input


@pytest.mark.parametrize("kwargs, message", [
    (dict(finger="f9"), r"sarah_like\.toml: --finger 'f9': unknown finger; expected one of f1, f2, f3"),
    (dict(torques=["f9=1,0,0"]), r"sarah_like\.toml: --torques f9: unknown finger; expected one of f1, f2, f3"),
    (dict(torques=["f1=1,0"]), r"sarah_like\.toml: --torques f1: 2 torques; finger f1 has 3 phalanges, expected 3: T_a, T_2, T_3"),
    (dict(torques=["f1=1,0,0,0"]), r"--torques f1: 4 torques; .* expected 3"),
    (dict(torques=["f1=1,0,abc"]), r"sarah_like\.toml: --torques f1\[2\]: unknown name 'abc'"),
    (dict(torques=["f1=1,,0"]), r"sarah_like\.toml: --torques f1\[1\]: empty entry; expected an exact number"),
    (dict(torques=["f1=1,0,sqrt(-1)"]), r"--torques f1\[2\]: 'sqrt\(-1\)' is not a real number"),
    (dict(torques=["f1"]), r"sarah_like\.toml: --torques 'f1': expected FINGER=T_a,T_2,...,T_n"),
    (dict(torques=["f1=1,0,0", "f1=1,0,0"]), r"--torques: finger f1 is given twice"),
    (dict(torques=["f2=1,0,0"], finger="f1"), r"--torques f2: finger f2 is not analysed \(--finger f1\)"),
    (dict(at=["theta_2_1=abc"]), r"sarah_like\.toml: --at theta_2_1: unknown name 'abc'.*angles are written"),
    (dict(at=["theta_9=1"]), r"sarah_like\.toml: --at theta_9: unknown coordinate; expected one of psi_1_1, "),
    (dict(at=["theta_2_1"]), r"sarah_like\.toml: --at 'theta_2_1': expected name=value"),
    (dict(at=["psi_1_1=tan_half:3"], finger="f1"),
     r"sarah_like\.toml: finger f1 \(four-bar drive\): configuration: loop 1 does not close .*psi_1_1, psi_2_1 are "
     r"configuration coordinates"),
    (dict(at=["theta_2_1=tan_half:1/3"], finger="f1"),
     r"sarah_like\.toml: four-bar finger f1: loop 1 cannot close at these joint angles: \|O_1B_1\| = sqrt\(4930\)/25 is "
     r"out of reach"),
])
def test_bad_input_sarah(kwargs, message):
    with pytest.raises(InputError, match=message):
        model_forces(SARAH, **kwargs)


def test_bad_input_files(tmp_path):
    with pytest.raises(InputError, match=r"nofile\.toml: no such file; expected a TOML model file"):
        model_forces(str(tmp_path / "nofile.toml"))
    p = variant(tmp_path, '''[[contacts]]
name = "f1 distal"
finger = "f1"
phalanx = 2
location = 1
''', "")
    with pytest.raises(InputError, match=r"hand\.toml: contacts: finger f1 has no contact on phalanx 2; the forces "
                                         r"f = J\^-T T\^-T t need a contact on every phalanx \(J square\)"):
        model_forces(p)
    model_forces(p, finger="f2")  # the other finger is fully in contact
    p = variant(tmp_path, 'phalanx = 1\nlocation = 2\n', 'phalanx = 1\nlocation = 2\nnormal = [1, 0, 0]\n', "n.toml")
    with pytest.raises(InputError, match=r"n\.toml: contact f1 proximal: normal \[1, 0, 0\]; the force analysis takes "
                                         r"contacts along the phalanx normal"):
        model_forces(p)
    p = variant(tmp_path, 'phalanx = 1\nlocation = 2\n', 'phalanx = 1\nlocation = 0\n', "k0.toml")
    with pytest.raises(InputError, match=r"k0\.toml: finger f1 \(tendon drive\): contact_forces: J is singular"):
        model_forces(p, finger="f1")
    p = variant(tmp_path, 'theta_1_1 = "90 deg"\n', "", "noconf.toml")
    with pytest.raises(InputError, match=r"noconf\.toml: configuration: no value for theta_1_1 \(finger f1\); give "
                                         r"--at theta_1_1=\.\.\. or set it in \[configuration\]"):
        model_forces(p)
    assert model_forces(p, at=["theta_1_1=90deg"])[0].result == model_forces(FIG4)[0].result
    p = variant(tmp_path, 'joints = ["theta_1_1", "theta_2_1"]',
                'joints = [{ name = "theta_1_1", kind = "prismatic" }, "theta_2_1"]', "prism.toml")
    with pytest.raises(InputError, match=r"prism\.toml: fingers: finger f1 has prismatic joints \(theta_1_1\)"):
        model_forces(p, finger="f1")


def test_bad_configuration_value_in_the_file_names_the_key(tmp_path):
    p = variant(tmp_path, 'theta_2_1 = "tan_half:1/2"', 'theta_2_1 = "half a turn"')
    with pytest.raises(InputError, match=r"hand\.toml: configuration\.theta_2_1: "):
        model_forces(p, finger="f1")


def test_parse_torques_exact():
    assert parse_torques(["f1=0.1, -7/2", "f2=sqrt(2)/2"]) == {"f1": (Q(1, 10), Q(-7, 2)), "f2": (sympy.sqrt(2) / 2,)}
    assert parse_torques([]) == {}
