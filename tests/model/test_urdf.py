"""URDF hands (issue 14 item 9): import-urdf gives the hand-written models' M and verdicts, exactly; bad URDF is refused."""

from pathlib import Path

import pytest
import sympy

from symclosure import certify
from symclosure.cli import main
from symclosure.errors import InputError, LimitError
from symclosure.model.fingers import rotation
from symclosure.model.modelfile import load, loads
from symclosure.model.urdf import import_urdf, model_toml, urdf_to_model

ROOT = Path(__file__).resolve().parents[2]
DATA = Path(__file__).resolve().parent / "data"
BARRETT_FLAGS = ("theta_1_3=wheel and worm drive:+1", "theta_2_3=wheel and worm drive:+1")


def _imported(name, mechanisms=()):
    text, model, notes = import_urdf(DATA / f"{name}.urdf", DATA / f"{name}_side.toml", mechanisms)
    return text, model, notes


@pytest.fixture(scope="module")
def barrett():
    return _imported("barrett_like", BARRETT_FLAGS)[1], load(ROOT / "derivations" / "barrett_like.toml")


@pytest.fixture(scope="module")
def robotiq():
    return _imported("robotiq_like")[1], load(ROOT / "derivations" / "robotiq_like.toml")


def _same_model(imported, written):
    a, b = imported.matrix, written.matrix
    assert a.columns == b.columns
    assert a.matrix.shape == b.matrix.shape
    assert (a.matrix - b.matrix).applyfunc(sympy.simplify) == sympy.zeros(*a.matrix.shape)  # symbolic M, exact
    Ma, Mb = a.at(imported.configuration), b.at(written.configuration)
    assert Ma == Mb  # M at the configuration, exactly
    assert str(a.hand_class) == str(b.hand_class)
    va = certify(Ma, columns=list(a.columns)).verdict
    vb = certify(Mb, columns=list(b.columns)).verdict
    assert va == vb
    return Ma, va


def test_barrett_like_urdf_gives_the_hand_written_model(barrett):
    M, verdict = _same_model(*barrett)
    assert M.shape == (13, 12)
    assert verdict.value == "not-form-closed"  # derivations/README.md


def test_robotiq_like_urdf_gives_the_hand_written_model(robotiq):
    M, verdict = _same_model(*robotiq)
    assert verdict.value == "not-form-closed"


def test_robotiq_like_verdict_by_an_independent_calculation(robotiq):
    """13 rows over g = 15 columns, of rank 13: M w = (1, ..., 1) is solvable, so w is strictly feasible (eq. 36)."""
    written = robotiq[1]
    M = sympy.Matrix(written.matrix.at(written.configuration))
    assert M.shape == (13, 15) and M.rank() == 13
    ones = sympy.ones(13, 1)
    w, params = M.gauss_jordan_solve(ones)
    w = w.subs({p: 0 for p in params})
    assert M * w == ones and any(x != 0 for x in w)
    assert 9 + 1 + 3 < 6 + 9 + 1  # eq. 54: n_u + n_c < n_p + d + 1, no first-order form-closure possible
    result = certify(M, columns=list(written.matrix.columns))
    assert result.verdict.value == "not-form-closed"
    assert all(v > 0 for v in M * sympy.Matrix(result.certificate.motion))


def test_cli_writes_a_model_that_loads_back(tmp_path, capsys):
    out = tmp_path / "barrett.toml"
    argv = ["import-urdf", str(DATA / "barrett_like.urdf"), "--side", str(DATA / "barrett_like_side.toml")]
    for m in BARRETT_FLAGS:
        argv += ["--mechanism", m]
    assert main(argv + ["-o", str(out)]) == 0
    assert "3 fingers, 6 joints, 7 contacts" in capsys.readouterr().out
    m = load(out)
    ref = load(ROOT / "derivations" / "barrett_like.toml")
    assert m.matrix.at(m.configuration) == ref.matrix.at(ref.configuration)
    assert len(m.grasp.hand.transmission.unidirectional) == 6
    text = out.read_text()
    assert 'rotation = { z = "tan_half:2", x = "90 deg" }' in text  # exact angles, as written by hand


def test_cli_notes_skipped_meshes(tmp_path, capsys):
    out = tmp_path / "r.toml"
    assert main(["import-urdf", str(DATA / "robotiq_like.urdf"), "--side", str(DATA / "robotiq_like_side.toml"),
                 "-o", str(out)]) == 0
    err = capsys.readouterr().err
    assert "link 'f1_proximal': collision 1: a mesh, skipped" in err
    assert "a mesh, skipped" in out.read_text()  # and in the file's header


def test_collisions_become_pads():
    _, model, _ = _imported("barrett_like", BARRETT_FLAGS)
    text = _imported("barrett_like", BARRETT_FLAGS)[0]
    assert 'pads = [{ name = "pad_1", phalanx = 2, kind = "flat", from = ["0", "0"], to = ["2", "0"] }]' in text
    assert 'center = ["7/4", "0"], radius = "1/4"' in text  # the sphere at 1.75 along the phalanx: exact
    assert [f.lengths for f in model.grasp.hand.fingers] == [(3, 2)] * 3  # the tip: the far end of the pads


# --------------------------------------------------------------------------- small URDFs written here

SIDE_JAWS = {"object": {"motions": ["u_x"]},
             "contacts": [{"name": "left", "finger": "f1", "phalanx": 1, "location": 0, "normal": [1, 0, 0]},
                          {"name": "right", "finger": "f2", "phalanx": 1, "location": 0, "normal": [-1, 0, 0]}],
             "configuration": {"u_x": 0, "x_1": -1, "x_2": 1}}


def _jaws(mimic='<mimic joint="x_1" multiplier="-1"/>', extra=""):
    return f"""<robot name="jaws">
  <link name="palm"/> <link name="jaw1"/> <link name="jaw2"/>
  <joint name="x_1" type="prismatic"><parent link="palm"/><child link="jaw1"/>
    <origin xyz="0 0 0"/><axis xyz="1 0 0"/></joint>
  <joint name="x_2" type="prismatic"><parent link="palm"/><child link="jaw2"/>
    <origin xyz="0 0 0"/><axis xyz="1 0 0"/>{mimic}</joint>{extra}
</robot>"""


HAND_WRITTEN_JAWS = """
[object]
motions = ["u_x"]
[[fingers]]
name = "f1"
joints = [{ name = "x_1", kind = "prismatic" }]
lengths = [0]
[[fingers]]
name = "f2"
joints = [{ name = "x_2", kind = "prismatic" }]
lengths = [0]
[[contacts]]
finger = "f1"
phalanx = 1
location = 0
normal = [1, 0, 0]
[[contacts]]
finger = "f2"
phalanx = 1
location = 0
normal = [-1, 0, 0]
[[transmission.members]]
name = "gears"
control = "locked"
[[transmission.links]]
from = "gears"
to = "x_2"
ratio = 1
[[transmission.links]]
from = "gears"
to = "x_1"
ratio = 1
[[transmission.unidirectional]]
at = "x_1"
kind = "wheel and worm drive"
direction = 1
[configuration]
u_x = 0
x_1 = -1
x_2 = 1
"""


def _load(data):
    return loads(model_toml(data), "imported.toml")


def test_mimic_joint_is_a_locked_coupling():
    """x_2 = -x_1 (a parallel gripper's gears): the equality x_2' + x_1' = 0 as two opposite rows of M."""
    data, notes = urdf_to_model(_jaws(), "jaws.urdf", SIDE_JAWS, ["x_1=wheel and worm drive:+1"])
    assert data["transmission"]["members"] == [{"name": "mimic_x_2", "control": "locked"}]
    assert data["transmission"]["links"][1] == {"from": "mimic_x_2", "to": "x_1", "kind": "ratio", "ratio": "1"}
    a, b = _load(data), loads(HAND_WRITTEN_JAWS, "jaws.toml")
    Ma, Mb = a.matrix.at(a.configuration), b.matrix.at(b.configuration)
    assert Ma == Mb
    assert sorted(map(tuple, Ma.tolist())) == sorted([(1, -1, 0), (-1, 0, 1), (0, 1, 1), (0, -1, -1), (0, 1, 0)])
    assert certify(Ma).verdict == certify(Mb).verdict
    assert certify(Ma).verdict.value == "form-closed"  # the coupled jaws with one worm hold the object


def test_mimic_multiplier_and_offset_are_exact():
    data, notes = urdf_to_model(_jaws('<mimic joint="x_1" multiplier="-0.3" offset="0.1"/>'), "jaws.urdf",
                                {**SIDE_JAWS, "configuration": {"x_1": -1, "x_2": "2/5"}})
    assert data["transmission"]["links"][1]["ratio"] == "3/10"
    assert any("mimic offset 1/10" in n for n in notes)


def test_configuration_against_the_mimic_is_refused():
    with pytest.raises(InputError, match=r"side\.toml: configuration: x_2 = 1/2 but the URDF's mimic needs "
                                         r"x_2 = -1\*x_1 \+ 0 = 1$"):
        urdf_to_model(_jaws(), "jaws.urdf", {**SIDE_JAWS, "configuration": {"x_1": -1, "x_2": "1/2"}},
                      side_path="side.toml")


def _finger(joint2='<origin xyz="2 0 0"/><axis xyz="0 0 1"/>', first='<origin xyz="0.1 0 0" rpy="0 0 0"/>',
            collisions="", types=("revolute", "revolute"), more=""):
    return f"""<robot name="one">
  <link name="palm"/> <link name="p1"/> <link name="p2">{collisions}</link>
  <joint name="a" type="{types[0]}"><parent link="palm"/><child link="p1"/>{first}<axis xyz="0 0 1"/></joint>
  <joint name="b" type="{types[1]}"><parent link="p1"/><child link="p2"/>{joint2}</joint>{more}
</robot>"""


SIDE_ONE = {"object": {"motions": "planar"},
            "contacts": [{"finger": "f1", "phalanx": 1, "location": 1}, {"finger": "f1", "phalanx": 2, "location": 0}]}


def test_decimals_are_exact_never_floats():
    data, _ = urdf_to_model(_finger(first='<origin xyz="0.1 -1.5e-3 0"/>'), "one.urdf", SIDE_ONE)
    f = data["fingers"][0]
    assert f["base"]["position"] == ["1/10", "-3/2000", "0"]
    assert f["lengths"][0] == "2"


def test_rpy_angles_are_exact_radians():
    """rpy = 0 0 0.5 is the angle 1/2 rad exactly: the base rotation is R_z(1/2), transcendental, never rounded."""
    data, _ = urdf_to_model(_finger(first='<origin xyz="0 0 0" rpy="0 0 0.5"/>'), "one.urdf", SIDE_ONE)
    m = _load(data)
    R = m.grasp.hand.fingers[0].base_rotation
    assert (R - rotation(z=sympy.Rational(1, 2))).applyfunc(sympy.simplify) == sympy.zeros(3, 3)


def test_pads_from_sphere_cylinder_and_box():
    coll = """
    <collision name="ball"><origin xyz="0.5 0.25 0"/><geometry><sphere radius="0.25"/></geometry></collision>
    <collision name="disc"><origin xyz="1 0 0"/><geometry><cylinder radius="0.5" length="0.2"/></geometry></collision>
    <collision name="slab"><origin xyz="0.75 -0.1 0"/><geometry><box size="1.5 0.2 0.3"/></geometry></collision>"""
    data, _ = urdf_to_model(_finger(collisions=coll), "one.urdf", SIDE_ONE)
    pads = data["fingers"][0]["pads"]
    assert pads == [
        {"name": "ball", "phalanx": 2, "kind": "rounded", "center": ["1/2", "1/4"], "radius": "1/4"},
        {"name": "disc", "phalanx": 2, "kind": "rounded", "center": ["1", "0"], "radius": "1/2"},
        {"name": "slab", "phalanx": 2, "kind": "flat", "from": ["0", "0"], "to": ["3/2", "0"]},
    ]
    assert data["fingers"][0]["lengths"] == ["2", "3/2"]  # the tip: the far end of the pads
    _load(data)  # a valid model file


def test_side_file_names_fingers_and_tips():
    side = {**SIDE_ONE, "fingers": [{"joint": "a", "name": "index", "tip": "5/2"}],
            "contacts": [{"finger": "index", "phalanx": 2, "location": 2}]}
    data, _ = urdf_to_model(_finger(), "one.urdf", side)
    assert data["fingers"][0]["name"] == "index" and data["fingers"][0]["lengths"] == ["2", "5/2"]


def _refused(text, match, side=SIDE_ONE, exc=InputError, **kw):
    with pytest.raises(exc) as info:
        urdf_to_model(text, "hand.urdf", side, **kw)
    msg = str(info.value)
    assert "\n" not in msg and (msg.startswith("hand.urdf") or msg.startswith("side")), msg
    assert match in msg, msg


@pytest.mark.parametrize("text, match", [
    ("<robot><link name='palm'/>", "hand.urdf: not valid XML"),
    ("<hand/>", "hand.urdf: the root element is <hand>; expected <robot>"),
    ('<!DOCTYPE r [<!ENTITY x "y">]><robot/>', "hand.urdf: has a DOCTYPE"),
    (_finger().replace('<child link="p2"/>', '<child link="p9"/>'),
     "hand.urdf: joint 'b': child link 'p9' is not a <link> of the file"),
    (_finger().replace('<parent link="p1"/>', ""), "hand.urdf: joint 'b': missing <parent link=\"...\"/>"),
    (_finger(types=("floating", "revolute")), "joint 'a': type 'floating' is not supported"),
    (_finger(types=("revolute", "planar")), "joint 'b': type 'planar' is not supported"),
    (_finger(more='<joint name="c" type="fixed"><parent link="palm"/><child link="p2"/></joint>'),
     "link 'p2' is the child of joints 'b' and 'c': a closed loop, which URDF cannot hold"),
    (_finger(more='<joint name="c" type="revolute"><parent link="p2"/><child link="palm"/></joint>'),
     "every link is the child of a joint: the joints form a cycle"),
    (_finger(more='<link name="q1"/><link name="q2"/><joint name="c" type="fixed"><parent link="q1"/>'
                  '<child link="q2"/></joint><joint name="d" type="fixed"><parent link="q2"/><child link="q1"/></joint>'),
     "links 'q1', 'q2' form a cycle of joints"),
    (_finger(more='<link name="stray"/>'), "several root links ('palm', 'stray')"),
    (_finger('<origin xyz="2 0 0"/><axis xyz="0 1 1"/>'), "joint 'b': axis (0, sqrt(2)/2, sqrt(2)/2) is not parallel"),
    (_finger('<origin xyz="2 0 0"/><axis xyz="0 0 -1"/>'), "joint 'b': axis (0, 0, -1) is opposite"),
    (_finger('<origin xyz="2 0.5 0"/><axis xyz="0 0 1"/>',
             first='<origin xyz="0 0 0"/>', more='<link name="p3"/><joint name="c" type="revolute"><parent link="p2"/>'
             '<child link="p3"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/></joint>'),
     "joint 'c': origin (3, 1/2, 0) is not on the finger's line"),
    (_finger('<origin xyz="2 0 0"/><axis xyz="0 0 0"/>'), "joint 'b': axis 0 0 0; expected a nonzero direction"),
    (_finger('<origin xyz="2 0 zero"/><axis xyz="0 0 1"/>'), "joint 'b': origin: xyz: 'zero' is not a decimal number"),
    (_finger('<origin xyz="1/2 0 0"/><axis xyz="0 0 1"/>'), "joint 'b': origin: xyz: '1/2' is not a decimal number"),
    (_finger('<origin xyz="2 0"/><axis xyz="0 0 1"/>'), "joint 'b': origin: xyz='2 0'; expected three decimal numbers"),
    (_finger('<origin xyz="2 0 0"/><axis xyz="0 0 1"/><mimic joint="zz"/>'),
     "joint 'b': mimics 'zz', which is not a <joint> of the file"),
    (_finger(more='<link name="p3"/><joint name="c" type="revolute"><parent link="p1"/><child link="p3"/>'
                  '<origin xyz="1 0 0"/><axis xyz="0 0 1"/></joint>'),
     "link 'p1' carries moving joints 'b', 'c': a finger is a serial chain"),
    (_finger(collisions='<collision><origin xyz="3 0 0"/><geometry><sphere radius="1"/></geometry></collision>',
             more='<link name="p3"/><joint name="c" type="revolute"><parent link="p2"/><child link="p3"/>'
                  '<origin xyz="1 0 0"/><axis xyz="0 0 1"/></joint>'),
     "collision 'p2_1' on phalanx 2 of finger f1: x = 3 is outside the phalanx (0 <= x <= 1)"),
    (_finger(collisions='<collision><origin xyz="1 0 0" rpy="0 0 0.5"/><geometry><box size="1 1 1"/></geometry>'
                        '</collision>'),
     "link 'p2': collision 1: a box whose edges are not along the phalanx's axes"),
    (_finger(collisions='<collision><origin xyz="1 0 0.5"/><geometry><sphere radius="1"/></geometry></collision>'),
     "link 'p2': collision 1: its centre is 1/2 off the finger's plane"),
    (_finger(collisions='<collision><geometry><sphere radius="-1"/></geometry></collision>'),
     "link 'p2': collision 1: sphere radius -1; expected positive sizes"),
    (_finger(more='<transmission name="t"><actuator name="m"/><actuator name="n"/><joint name="a"/></transmission>'),
     "transmission 't': 2 named actuators"),
    (_finger(more='<transmission name="t"><actuator name="m"/><joint name="q"/></transmission>'),
     "transmission 't': joint 'q' is not a moving <joint> of the file"),
    (_finger().replace('name="a"', 'name="u_x"'), "joint 'u_x': the name is a coordinate of the model"),
    (_finger().replace('name="a"', 'name="pi"'), "joint 'pi': the name is a coordinate of the model"),
    (_finger().replace('name="a"', 'name="joint-1"'), "joint 'joint-1': the name is a coordinate of the model"),
])
def test_bad_urdf_is_refused_in_one_line(text, match):
    _refused(text, match)


def test_exponents_are_bounded():
    _refused(_finger('<origin xyz="2e40000 0 0"/><axis xyz="0 0 1"/>'), "limit symclosure.limits.MAX_EXPONENT",
             exc=LimitError)
    _refused(_finger('<origin xyz="2e-99999999999999999999 0 0"/><axis xyz="0 0 1"/>'),
             "limit symclosure.limits.MAX_EXPONENT", exc=LimitError)


def test_palm_moved_by_a_joint_is_refused():
    _refused(_finger(), "the palm 'p1' is moved by joint 'a'", side={**SIDE_ONE, "palm": "p1"})


def test_side_file_errors():
    _refused(_finger(), "side.toml: unknown key 'joints'", side={**SIDE_ONE, "joints": []}, side_path="side.toml")
    _refused(_finger(), "hand.urdf: a model needs the grasp's [object] and [[contacts]]", side={})
    _refused(_finger(), "side.toml: fingers: joint 'b' does not start a finger; the fingers start at 'a'", side_path="side.toml",
             side={**SIDE_ONE, "fingers": [{"joint": "b", "name": "x"}]})
    _refused(_finger(), "side.toml: fingers[0]: expected { joint", side_path="side.toml",
             side={**SIDE_ONE, "fingers": [{"name": "x"}]})


@pytest.mark.parametrize("argv, match", [
    (["--mechanism", "a=worm"], "--mechanism 'a=worm': expected NODE=KIND:DIRECTION"),
    (["--mechanism", "nowhere=worm:+1"], "nowhere"),
    ([], "a model needs the grasp's [object] and [[contacts]]"),
])
def test_cli_bad_input_exits_2_with_one_line(tmp_path, capsys, argv, match):
    urdf = tmp_path / "one.urdf"
    urdf.write_text(_finger())
    side = tmp_path / "side.toml"
    side.write_text('[object]\nmotions = "planar"\n[[contacts]]\nfinger = "f1"\nphalanx = 1\nlocation = 1\n')
    out = tmp_path / "out.toml"
    args = ["import-urdf", str(urdf), "-o", str(out)] + ([] if not argv else ["--side", str(side)]) + argv
    assert main(args) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and match in err, err
    assert not out.exists()


def test_cli_refuses_a_missing_file(tmp_path, capsys):
    assert main(["import-urdf", str(tmp_path / "none.urdf"), "-o", str(tmp_path / "o.toml")]) == 2
    assert "none.urdf: no such file; expected a URDF file" in capsys.readouterr().err


# --------------------------------------------------------------------------- the mapping against URDF's own kinematics

_S = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1), (2, 0, 0), (1, 2, 2), (2, 1, 2), (3, 0, 0), ("1/2", 0, 0),
      (0, 0, 7), (2, 2, 1), (0, 3, 0)]  # 1 + |s|^2 = 2^a 5^b: the Cayley rotation has decimal entries


def _cayley(s):
    s = [sympy.Rational(str(x)) for x in s]
    S = sympy.Matrix([[0, -s[2], s[1]], [s[2], 0, -s[0]], [-s[1], s[0], 0]])
    return (sympy.eye(3) - S) * (sympy.eye(3) + S).inv()


def _dec(x) -> str:
    d = sympy.Rational(x)
    text = str(sympy.Float(d, 40)).rstrip("0").rstrip(".")
    assert sympy.Rational(text) == d, (x, text)  # an exact decimal
    return text


def _rodrigues(a, c, s):
    K = sympy.Matrix([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return sympy.eye(3) + s * K + (1 - c) * K * K


@pytest.mark.parametrize("seed", range(6))
def test_imported_finger_moves_as_the_urdf_says(seed):
    """An independent forward kinematics of the URDF (Rodrigues' formula, joint by joint) gives the imported
    finger's phalanx frames exactly, at random configurations with rational cosines (eq. 11: the same points)."""
    import random

    rng = random.Random(seed)
    R0 = _cayley(rng.choice(_S))
    x, z = R0[:, 0], R0[:, 2]
    n = rng.randint(1, 4)
    kinds = ["revolute"] + [rng.choice(["revolute", "revolute", "prismatic"]) for _ in range(n - 1)]
    lengths = [sympy.Rational(rng.randint(1, 8), rng.choice([1, 2, 4, 5])) for _ in range(n)]
    base = [sympy.Rational(rng.randint(-9, 9), rng.choice([1, 2, 10])) for _ in range(3)]
    links = "".join(f'<link name="l{i}"/>' for i in range(n + 1))
    joints = []
    for i in range(n):
        xyz = base if i == 0 else [lengths[i - 1] * e for e in x]
        axis = z if kinds[i] == "revolute" else x
        joints.append(f'<joint name="q_{i + 1}" type="{kinds[i]}"><parent link="l{i}"/><child link="l{i + 1}"/>'
                      f'<origin xyz="{" ".join(map(_dec, xyz))}" rpy="0 0 0"/>'
                      f'<axis xyz="{" ".join(map(_dec, axis))}"/></joint>')
    tip = rng.choice([True, False])  # a fingertip link gives the last length (and the direction of one joint)
    last = (f'<link name="tip"/><joint name="t" type="fixed"><parent link="l{n}"/><child link="tip"/>'
            f'<origin xyz="{" ".join(_dec(lengths[-1] * e) for e in x)}"/></joint>')
    if n == 1:
        tip = True
    text = f'<robot name="r">{links}{"".join(joints)}{last}</robot>'
    side = {"object": {"motions": "spatial"}, "contacts": [{"finger": "f1", "phalanx": 1, "location": 0}],
            "fingers": [{"joint": "q_1"} if tip else {"joint": "q_1", "tip": str(lengths[-1])}]}
    data, _ = urdf_to_model(text, "random.urdf", side)
    finger = _load(data).grasp.hand.fingers[0]
    assert finger.lengths == tuple(lengths)
    from symclosure.model.fingers import phalanx_frames

    frames = phalanx_frames(finger)
    for trial in range(2):
        values, R, o = {}, sympy.eye(3), sympy.zeros(3, 1)
        for i in range(n):
            q = sympy.Symbol(f"q_{i + 1}", real=True)
            o = o + R * sympy.Matrix(base if i == 0 else [lengths[i - 1] * e for e in x])
            if kinds[i] == "revolute":
                t = sympy.Rational(rng.randint(-5, 5), rng.randint(1, 5))
                c, s = (1 - t**2) / (1 + t**2), 2 * t / (1 + t**2)
                values.update({sympy.cos(q): c, sympy.sin(q): s})
                R = R * _rodrigues(z, c, s)
            else:
                d = sympy.Rational(rng.randint(-5, 5), rng.randint(1, 3))
                values[q] = d
                o = o + R * (d * x)
            Rm, om = frames[i]
            assert sympy.expand(om.xreplace(values)) == o  # the joint's position
            assert sympy.expand(Rm.xreplace(values)) == R * R0  # the phalanx frame: the link's rotation, then the base's


def test_a_link_off_the_line_is_no_fingertip():
    more = '<link name="tip"/><joint name="t" type="fixed"><parent link="p2"/><child link="tip"/>' \
           '<origin xyz="1 1 0"/></joint>'
    coll = '<collision><origin xyz="0.5 0 0"/><geometry><sphere radius="0.25"/></geometry></collision>'
    data, notes = urdf_to_model(_finger(more=more, collisions=coll), "one.urdf", SIDE_ONE)
    assert data["fingers"][0]["lengths"] == ["2", "3/4"]  # from the pad
    assert notes == ["one.urdf: link 'tip', fixed to the last phalanx of finger f1, is not on its line from 'b' "
                     "(at (31/10, 1, 0)): not taken as the fingertip"]


def test_tip_link_gives_the_last_length():
    more = '<link name="tip"/><joint name="t" type="fixed"><parent link="p2"/><child link="tip"/>' \
           '<origin xyz="0.75 0 0"/></joint>'
    data, _ = urdf_to_model(_finger(more=more), "one.urdf", SIDE_ONE)
    assert data["fingers"][0]["lengths"] == ["2", "3/4"]


def test_yourdfpy_disagreeing_or_failing_is_refused(monkeypatch):
    import yourdfpy

    real = yourdfpy.URDF.load

    def other(*args, **kwargs):
        u = real(*args, **kwargs)
        u.robot.joints[0].parent = "p2"
        return u

    monkeypatch.setattr(yourdfpy.URDF, "load", staticmethod(other))
    _refused(_finger(), "hand.urdf: yourdfpy reads another structure than symclosure")

    def fail(*args, **kwargs):
        raise KeyError("name")

    monkeypatch.setattr(yourdfpy.URDF, "load", staticmethod(fail))
    _refused(_finger(), "hand.urdf: yourdfpy cannot read it (KeyError: 'name')")


def test_yourdfpy_reads_numbers_it_cannot_parse_as_an_error():
    _refused(_finger(more='<link name="w"><inertial><mass value="heavy"/></inertial></link>'
                          '<joint name="c" type="fixed"><parent link="p2"/><child link="w"/></joint>'),
             "hand.urdf: yourdfpy cannot read it (ValueError")


def test_written_toml_reads_back_the_same_values():
    """Names with quotes, backslashes, newlines and non-ASCII survive; numbers stay exact strings."""
    import decimal
    import tomllib

    data = {"model": {"name": 'a "quoted"\\ name\nwith ünïcode\t\x01'},
            "object": {"motions": ["u_x"], "shape": {"kind": "box", "size": [decimal.Decimal("0.1"), 2]}},
            "contacts": [{"finger": "f1", "point": [sympy.Rational(1, 3), True]}]}
    back = tomllib.loads(model_toml(data, "header line\nsecond", ["a note", "a file\nname\r\x7f"]))
    assert back["model"] == data["model"]
    assert back["object"]["shape"]["size"] == ["0.1", 2]
    assert back["contacts"] == [{"finger": "f1", "point": ["1/3", True]}]


FIG3D_URDF = """<robot name="fig3d_jaws">
  <link name="palm"/>
  <link name="jaw1"><collision name="tip1"><geometry><sphere radius="0.5"/></geometry></collision></link>
  <link name="jaw2"><collision name="tip2"><geometry><sphere radius="0.5"/></geometry></collision></link>
  <joint name="x_1" type="prismatic"><parent link="palm"/><child link="jaw1"/>
    <origin xyz="-0.5 0 0"/><axis xyz="1 0 0"/><limit lower="-2" upper="0" effort="1" velocity="1"/></joint>
  <joint name="x_2" type="prismatic"><parent link="palm"/><child link="jaw2"/>
    <origin xyz="0.5 0 0"/><axis xyz="1 0 0"/><limit lower="0" upper="2" effort="1" velocity="1"/></joint>
</robot>"""


def test_geometric_grasp_from_urdf_pads_goes_to_order_2(tmp_path, capsys):
    """Fig. 3d's jaws with rounded tips (URDF spheres) on its box: contacts by pad and feature, the cable from
    the side file; the imported model and the same model written by hand give the same report (order 2)."""
    import json
    import tomllib

    fig3d = tomllib.loads((ROOT / "derivations" / "fig3d.toml").read_text())
    side = {k: v for k, v in fig3d.items() if k != "fingers"}
    side["fingers"] = [{"joint": "x_1", "name": "jaw1"}, {"joint": "x_2", "name": "jaw2"}]
    (tmp_path / "side.toml").write_text(model_toml(side))
    (tmp_path / "jaws.urdf").write_text(FIG3D_URDF)
    by_hand = dict(fig3d)
    by_hand["fingers"] = [
        {"name": f"jaw{i}", "joints": [{"name": f"x_{i}", "kind": "prismatic"}], "lengths": [0],
         "base": {"position": [s, 0, 0]}, "pads": [{"name": f"tip{i}", "phalanx": 1, "kind": "rounded",
                                                    "center": [0, 0], "radius": "1/2"}]}
        for i, s in ((1, "-1/2"), (2, "1/2"))]
    (tmp_path / "by_hand.toml").write_text(model_toml(by_hand))
    assert main(["import-urdf", str(tmp_path / "jaws.urdf"), "--side", str(tmp_path / "side.toml"),
                 "-o", str(tmp_path / "imported.toml")]) == 0
    reports = []
    for name in ("imported", "by_hand"):
        capsys.readouterr()
        assert main(["certify", str(tmp_path / f"{name}.toml"), "--json"]) == 0
        reports.append(json.loads(capsys.readouterr().out))
    a, b = reports
    assert a["matrix"] == b["matrix"] and a["verdict"] == b["verdict"] and a["order"] == b["order"] == 2
    assert a["second_order"] == b["second_order"]
    ref = load(ROOT / "derivations" / "fig3d.toml")  # point tips: the same M at first order (eq. 56)
    imported = load(tmp_path / "imported.toml")
    assert imported.matrix.at(imported.configuration) == ref.matrix.at(ref.configuration)


@pytest.mark.slow
def test_three_rpy_angles_are_kept_exactly():
    """rpy = 0.3 0.7 1.1 is R_z(11/10) R_y(7/10) R_x(3/10), written back as those radians; |R d| = |d| exactly."""
    data, _ = urdf_to_model(_finger(first='<origin xyz="0.1 0 0" rpy="0.3 0.7 1.1"/>'), "one.urdf", SIDE_ONE)
    f = data["fingers"][0]
    assert f["base"]["rotation"] == {"z": "11/10", "y": "7/10", "x": "3/10"}
    assert f["lengths"] == ["2", "0"]


def test_an_approximate_pi_is_not_pi():
    """rpy = 3.14159265358979 is not pi: the flipped axis is not parallel, and the importer says so."""
    _refused(_finger('<origin xyz="2 0 0" rpy="3.14159265358979 0 0"/><axis xyz="0 0 -1"/>'),
             "joint 'b': axis (0, sin(314159265358979/100000000000000), -cos(314159265358979/100000000000000)) "
             "is not parallel")


def test_mutated_urdfs_give_one_line_errors_or_a_model():
    """Random cuts, insertions and swaps in a valid URDF: an InputError on one line, or a model; nothing else."""
    import random

    base = _finger(collisions='<collision name="ball"><origin xyz="0.5 0.25 0"/><geometry><sphere radius="0.25"/>'
                              '</geometry></collision><collision name="slab"><origin xyz="0.75 -0.1 0"/><geometry>'
                              '<box size="1.5 0.2 0.3"/></geometry></collision>',
                   more='<transmission name="t"><actuator name="m"><mechanicalReduction>2</mechanicalReduction>'
                        '</actuator><joint name="a"/><joint name="b"><mechanicalReduction>0.5</mechanicalReduction>'
                        '</joint></transmission><link name="tip"/><joint name="tj" type="fixed"><parent link="p2"/>'
                        '<child link="tip"/><origin xyz="1.5 0 0"/></joint>')
    tokens = ['"', "<", ">", "/", " ", "0", "1", "-", ".", "e", "x", "joint", "link", 'name="a"', 'type="fixed"',
              'mimic joint="a"', "axis", 'rpy="0 0 1"', "&amp;", "\x00", "\u00e9"]
    rng = random.Random(14)
    refused = 0
    for _ in range(60):
        s = list(base)
        for _ in range(rng.randint(1, 4)):
            i = rng.randrange(len(s))
            op = rng.random()
            if op < 0.4:
                del s[i:i + rng.randint(1, 8)]
            elif op < 0.8:
                s[i:i] = list(rng.choice(tokens))
            else:
                j = rng.randrange(len(s))
                s[i], s[j] = s[j], s[i]
        try:
            urdf_to_model("".join(s), "f.urdf", SIDE_ONE)
        except InputError as exc:
            refused += 1
            assert "\n" not in str(exc) and str(exc).startswith("f.urdf: "), str(exc)
    assert refused > 10  # most mutations break the file


def _spread(mimic=""):
    """A Barrett-like finger with its spread joint s (axis z) before the flexion joints (axis -y)."""
    return f"""<robot name="spread">
  <link name="palm"/> <link name="knuckle"/> <link name="p1"/> <link name="p2"/>
  <joint name="s" type="revolute"><parent link="palm"/><child link="knuckle"/><origin xyz="2 0 0"/>
    <axis xyz="0 0 1"/></joint>
  <joint name="a" type="revolute"><parent link="knuckle"/><child link="p1"/><origin xyz="0.5 0 0"/>
    <axis xyz="0 -1 0"/></joint>
  <joint name="b" type="revolute"><parent link="p1"/><child link="p2"/><origin xyz="3 0 0"/>
    <axis xyz="0 -1 0"/></joint>
  <link name="q1"/>
  <joint name="s2" type="revolute"><parent link="palm"/><child link="q1"/><origin xyz="-2 0 0"/>
    <axis xyz="0 0 1"/>{mimic}</joint>
  <joint name="c" type="prismatic"><parent link="q1"/><child link="q2"/><axis xyz="1 0 0"/></joint>
  <link name="q2"/>
</robot>"""


def test_a_spread_joint_is_refused_unless_held():
    _refused(_spread(), "joint 'a': axis (0, -1, 0) is not parallel to the finger's first axis (0, 0, 1)")


def test_held_joints_are_rigid_at_their_exact_value():
    """hold = { s = "tan_half:1/2" }: the spread turns the finger's plane by that angle; s is no coordinate of M."""
    side = {**SIDE_ONE, "hold": {"s": "tan_half:1/2", "s2": "90 deg"}}
    data, _ = urdf_to_model(_spread(), "spread.urdf", side)
    f1, f2 = data["fingers"]
    assert f1["joints"] == ["a", "b"] and f1["lengths"] == ["3", "0"]
    assert f1["base"]["position"] == ["23/10", "2/5", "0"]  # (2, 0, 0) + R_z(s) (1/2, 0, 0), cos s = 3/5
    assert f1["base"]["rotation"] == {"z": "tan_half:1/2", "x": "90 deg"}
    assert f2["joints"] == [{"name": "c", "kind": "prismatic", "axis": "x"}]
    assert f2["base"]["position"] == ["-2", "0", "0"]
    R = rotation(**{k: v for k, v in f2["base"]["rotation"].items()})
    assert list(R[:, 0]) == [0, 1, 0]  # the slide turned by 90 degrees about z


def test_held_mimic_pairs_must_agree():
    mimic = '<mimic joint="s" multiplier="-1"/>'
    data, _ = urdf_to_model(_spread(mimic), "spread.urdf", {**SIDE_ONE, "hold": {"s": "30 deg", "s2": "-30 deg"}})
    assert "transmission" not in data  # both held: no coupling is left
    _refused(_spread(mimic), "side.toml: hold: s2 = 30 deg but the URDF's mimic needs s2 = -1*s + 0 = -pi/6",
             side={**SIDE_ONE, "hold": {"s": "30 deg", "s2": "30 deg"}}, side_path="side.toml")
    _refused(_spread(mimic), "side.toml: hold: joint 's2' mimics 's'; hold both or neither",
             side={**SIDE_ONE, "hold": {"s": "30 deg"}}, side_path="side.toml")
    _refused(_spread(), "side.toml: hold.zz: not a moving <joint> of hand.urdf",
             side={**SIDE_ONE, "hold": {"zz": "0"}}, side_path="side.toml")


def test_a_moving_joint_off_the_palm_is_refused():
    more = '<link name="arm"/><link name="arm2"/><joint name="elbow" type="revolute"><parent link="arm"/>' \
           '<child link="arm2"/><axis xyz="0 0 1"/></joint>'
    _refused(_finger(more=more), "joint 'elbow' is not on a finger of the palm 'palm'",
             side={**SIDE_ONE, "palm": "palm"})


def test_cli_refuses_to_overwrite_its_input(tmp_path, capsys):
    side = tmp_path / "side.toml"
    side.write_text((DATA / "robotiq_like_side.toml").read_text())
    assert main(["import-urdf", str(DATA / "robotiq_like.urdf"), "--side", str(side), "-o", str(side)]) == 2
    assert "is an input of the command" in capsys.readouterr().err
    assert side.read_text() == (DATA / "robotiq_like_side.toml").read_text()


def test_continuous_is_revolute_and_prismatic_slides_along_y():
    text = _finger('<origin xyz="2 0 0"/><axis xyz="0 1 0"/>', types=("continuous", "prismatic"))
    data, _ = urdf_to_model(text, "one.urdf", SIDE_ONE)
    assert data["fingers"][0]["joints"] == ["a", {"name": "b", "kind": "prismatic", "axis": "y"}]
    _refused(_finger('<origin xyz="2 0 0"/><axis xyz="0 -1 0"/>', types=("revolute", "prismatic")),
             "joint 'b': slides along (0, -1, 0); a prismatic joint of finger f1 slides along its +x (1, 0, 0) or +y")


def test_transmission_reductions_multiply_and_side_actuators_replace():
    more = ('<transmission name="t1"><mechanicalReduction>2</mechanicalReduction><actuator name="m">'
            '<mechanicalReduction>3</mechanicalReduction></actuator><joint name="a">'
            '<mechanicalReduction>0.5</mechanicalReduction></joint></transmission>'
            '<transmission name="t2"><actuator name="m"/><joint name="b"/></transmission>')
    side = {**SIDE_ONE, "transmission": {"actuators": [{"name": "m", "control": "locked"}]}}
    data, _ = urdf_to_model(_finger(more=more), "one.urdf", side, ["b=ratchet:-1"])
    tr = data["transmission"]
    assert tr["actuators"] == [{"name": "m", "control": "locked"}]  # the side file's, once
    assert tr["links"] == [{"from": "m", "to": "a", "kind": "ratio", "ratio": "3"},
                           {"from": "m", "to": "b", "kind": "ratio", "ratio": "1"}]
    assert tr["unidirectional"] == [{"name": "ratchet at b", "at": "b", "kind": "ratchet", "direction": -1}]
    m = _load(data)
    K, L = m.matrix.K, m.matrix.L
    assert K.tolist() == [[0, -1]] and L.tolist() == [[3, 1], [-3, -1]]  # the locked actuator: 3 a' + b' = 0


def test_side_file_angles_declare_what_a_decimal_rpy_means():
    """rpy = "1.5708 0 0" is 3927/2500 rad, not pi/2; the side file may declare it 90 degrees, and the note says so."""
    text = _finger(first='<origin xyz="0 0 0" rpy="1.5708 0 0"/>')
    data, notes = urdf_to_model(text, "one.urdf", SIDE_ONE)
    assert data["fingers"][0]["base"]["rotation"] == {"x": "3927/2500"}  # exact, transcendental cosine
    side = {**SIDE_ONE, "angles": {"1.5708": "90 deg", "0.7854": "tan_half:1/2"}}
    data, notes = urdf_to_model(text, "one.urdf", side, side_path="side.toml")
    assert data["fingers"][0]["base"]["rotation"] == {"x": "90 deg"}
    assert data["fingers"][0]["base"]["position"] == ["0", "0", "0"]
    assert notes == ["one.urdf: rpy 1.5708 read as the exact angle 90 deg (the side file's angles)",
                     "side.toml: angles: '0.7854' does not occur in an rpy of one.urdf; unused"]
    _refused(text, "side.toml: angles.pi: the key is the decimal text", side={**SIDE_ONE, "angles": {"pi": "90 deg"}},
             side_path="side.toml")
    _refused(text, "side.toml: angles.\"1.5708\": expected an exact angle",
             side={**SIDE_ONE, "angles": {"1.5708": 90}}, side_path="side.toml")


def test_ros_style_barrett_like_urdf_with_declared_angles_gives_the_hand_written_model():
    """rpy = "1.5708 0 2.2143" with axes along z: the side file's angles make it R_z(2 atan 2) R_x(90 deg) exactly."""
    text, model, notes = import_urdf(DATA / "barrett_like_ros.urdf", DATA / "barrett_like_ros_side.toml",
                                     BARRETT_FLAGS)
    M, verdict = _same_model(model, load(ROOT / "derivations" / "barrett_like.toml"))
    assert verdict.value == "not-form-closed"
    assert sum("read as the exact angle" in n for n in notes) == 3
    assert sum("a mesh, skipped" in n for n in notes) == 6  # the phalanges' meshes; the palm's is a palm collision
    assert 'rotation = { z = "tan_half:2", x = "90 deg" }' in text


def test_steps_are_logged(caplog):
    import logging

    with caplog.at_level(logging.INFO, logger="symclosure.model.urdf"):
        urdf_to_model(_finger(), "one.urdf", SIDE_ONE)
    steps = [r.getMessage() for r in caplog.records if r.name == "symclosure.model.urdf"]
    assert steps == ["one.urdf: reading links, joints, collisions and transmissions, numbers exact",
                     "one.urdf: reading the structure with yourdfpy", "one.urdf: finger f1 from joint a"]


def test_the_object_shape_from_a_urdf_link(tmp_path, capsys):
    """[object] link = "cube": the cube's collision box, fixed to the palm, is the object's shape (Fig. 3d's box)."""
    import tomllib

    fig3d = tomllib.loads((ROOT / "derivations" / "fig3d.toml").read_text())
    side = {k: v for k, v in fig3d.items() if k != "fingers"}
    side["object"] = {"motions": ["u_x"], "link": "cube"}
    side["fingers"] = [{"joint": "x_1", "name": "jaw1"}, {"joint": "x_2", "name": "jaw2"}]
    cube = ('<link name="cube"><collision><origin xyz="0 0 0.5"/><geometry><box size="2 2 1"/></geometry>'
            '</collision></link><joint name="hold" type="fixed"><parent link="palm"/><child link="cube"/>'
            '<origin xyz="0 0 -0.5"/></joint>')
    text = FIG3D_URDF.replace("</robot>", cube + "</robot>")
    data, notes = urdf_to_model(text, "jaws.urdf", side)
    assert data["object"] == {"motions": ["u_x"], "shape": {"kind": "box", "size": ["2", "2", "1"],
                                                            "center": ["0", "0", "0"]}}
    assert not notes  # the cube's collision is the object, not a palm collision
    m = _load(data)
    ref = load(ROOT / "derivations" / "fig3d.toml")
    assert m.matrix.at(m.configuration) == ref.matrix.at(ref.configuration)
    _refused(text, "side.toml: object.link: 'nothing' is not a <link>", side={**side, "object": {
        "motions": ["u_x"], "link": "nothing"}}, side_path="side.toml")
    _refused(text.replace('<box size="2 2 1"/>', '<mesh filename="c.stl"/>'),
             "side.toml: object.link: link 'cube' has 1 collision(s); expected one box", side=side, side_path="side.toml")
    _refused(text.replace('<origin xyz="0 0 0.5"/>', '<origin xyz="0 0 0.5" rpy="0 0 0.5"/>'),
             "link 'cube': collision 1: the object's box is axis-aligned", side=side)


@pytest.mark.parametrize("text, match", [
    (_finger().replace('<child link="p2"/>', '<child link="p9"/>'), "joint 'b': child link 'p9' is not a <link>"),
    (_finger(more='<joint name="c" type="revolute"><parent link="p2"/><child link="palm"/></joint>'),
     "the joints form a cycle (p1 -> p2 -> palm -> p1)"),
    (_finger(types=("floating", "revolute")), "joint 'a': type 'floating' is not supported"),
    (_finger(types=("revolute", "planar")), "joint 'b': type 'planar' is not supported"),
    (_finger(more='<joint name="c" type="fixed"><parent link="palm"/><child link="p2"/></joint>'),
     "link 'p2' is the child of joints 'b' and 'c': a closed loop"),
])
def test_cli_bad_urdf_exits_2_naming_the_file_and_the_element(tmp_path, capsys, text, match):
    urdf = tmp_path / "hand.urdf"
    urdf.write_text(text)
    side = tmp_path / "side.toml"
    side.write_text('[object]\nmotions = "planar"\n[[contacts]]\nfinger = "f1"\nphalanx = 1\nlocation = 1\n')
    assert main(["import-urdf", str(urdf), "--side", str(side), "-o", str(tmp_path / "out.toml")]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"symclosure: error: {urdf}: ") and err.count("\n") == 1 and match in err, err
    assert not (tmp_path / "out.toml").exists()


def test_the_docs_example_side_file_is_valid():
    """docs/urdf.rst's example side file is TOML with only side-file keys, accepted by the reader of side files."""
    import tomllib

    from symclosure.model.urdf import SIDE_KEYS

    block = (ROOT / "docs" / "urdf.rst").read_text().split(".. code-block:: toml")[1].split("The keys:")[0]
    side = tomllib.loads("\n".join(line[3:] for line in block.splitlines()))
    assert set(side) <= set(SIDE_KEYS) and {"palm", "angles", "hold", "fingers", "object", "contacts"} <= set(side)
    text = _spread().replace('name="s"', 'name="spread_1"').replace('name="a"', 'name="theta_1_1"')
    text = text.replace('<origin xyz="0.5 0 0"/>', '<origin xyz="0.5 0 0" rpy="1.5708 0 0"/>')
    text = text.replace('<axis xyz="0 -1 0"/>', '<axis xyz="0 0 1"/>')  # the flexion axes along z of rolled frames
    side["hold"]["s2"] = "0"
    side["contacts"][0]["location"] = 0
    data, notes = urdf_to_model(text, "hand.urdf", side, ["a_1=wheel and worm drive:+1"])
    assert data["fingers"][0]["name"] == "thumb" and data["fingers"][0]["base"]["rotation"] == {"x": "90 deg"}


@pytest.mark.parametrize("first, joint2, collisions, place", [
    ('<origin xyz="1e-9999 0 0"/>', '<origin xyz="2 0 0"/><axis xyz="0 0 1"/>', "", "joint 'a': origin: xyz"),
    ("", '<origin xyz="2 1e-5000 0"/><axis xyz="0 0 1"/>', "", "joint 'b': origin: xyz"),
    ("", '<origin xyz="2 0 0" rpy="0 0 1e-1000"/><axis xyz="0 0 1"/>', "", "joint 'b': origin: rpy"),
    ("", '<origin xyz="2 0 0"/><axis xyz="0 0 1"/>',
     '<collision><geometry><sphere radius="1e-5000"/></geometry></collision>', "link 'p2': collision 1: sphere radius"),
])
def test_decimal_digits_are_bounded_by_the_exact_reader(first, joint2, collisions, place):
    """1e-9999 is within MAX_EXPONENT but is 1/10^9999: the exact reader's MAX_DIGITS refuses it (it used to crash
    writing the model: Python's 4,300-digit limit)."""
    text = _finger(joint2, first=first or '<origin xyz="0 0 0"/>', collisions=collisions)
    _refused(text, f"hand.urdf: {place}: ", exc=LimitError)
    _refused(text, "digits as a fraction (limit symclosure.limits.MAX_DIGITS = 1,000)", exc=LimitError)


def test_a_tiny_decimal_is_one_line_from_the_command(tmp_path, capsys):
    urdf = tmp_path / "tiny.urdf"
    urdf.write_text(_finger(first='<origin xyz="1e-9999 0 0"/>'))
    assert main(["import-urdf", str(urdf), "-o", str(tmp_path / "out.toml")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "INTERNAL ERROR" not in err, err
    assert f"{urdf}: joint 'a': origin: xyz: '1e-9999' has about 10,000 digits as a fraction" in err
    assert "symclosure.limits.MAX_DIGITS" in err


def test_huge_values_are_clipped_in_messages(tmp_path, capsys):
    """rpy = 1e400 is exact (10^400 rad), but a message echoing sin(10^400) must not print its 401 digits."""
    text = _finger('<origin xyz="2 0 0" rpy="1e400 0 0"/><axis xyz="0 0 1"/>')
    with pytest.raises(InputError) as info:
        urdf_to_model(text, "hand.urdf", SIDE_ONE)
    msg = str(info.value)
    assert "joint 'b': axis (0, " in msg and "is not parallel to the finger's first axis" in msg, msg
    assert "0" * 100 not in msg and "characters)" in msg and len(msg) < 400, msg
    urdf = tmp_path / "big.urdf"
    urdf.write_text(text)
    assert main(["import-urdf", str(urdf), "-o", str(tmp_path / "out.toml")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "RuntimeWarning" not in err and len(err) < 450, err
