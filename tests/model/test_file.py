"""Model files: exact parsing, configurations, and errors that name the file, the key and what was expected."""

import pytest
import sympy

from symclosure.errors import InputError
from symclosure.model.modelfile import load, loads, parse_assignments
from symclosure.model.quantities import Angle, angle

JAW = '''
[object]
motions = ["u_x"]
[[fingers]]
name = "jaw1"
joints = [{name = "x_1", kind = "prismatic"}]
lengths = [0]
[[contacts]]
finger = "jaw1"
phalanx = 1
location = 0
normal = [1, 0, 0]
'''


def test_numbers_are_exact():
    m = loads(JAW.replace("normal = [1, 0, 0]", 'normal = [0.1, "1/3", 0]'), "j.toml")
    assert m.matrix.matrix == sympy.Matrix([[sympy.Rational(1, 10), -sympy.Rational(1, 10)]])


@pytest.mark.parametrize("text, value", [
    ("30 deg", sympy.pi / 6), ("30deg", sympy.pi / 6), ("-90 deg", -sympy.pi / 2), ("pi/6", sympy.pi / 6),
    ("pi/6 rad", sympy.pi / 6), ("0", 0), ("0.5 deg", sympy.pi / 360),
])
def test_angles(text, value):
    assert angle(text) == value


def test_tan_half_angles_are_rational():
    a = angle("tan_half:1/3")
    assert isinstance(a, Angle)
    assert (a.cos, a.sin) == (sympy.Rational(4, 5), sympy.Rational(3, 5))
    with pytest.raises(InputError, match="rational tangent"):
        angle("tan_half:sqrt(2)")


def test_no_arbitrary_evaluation():
    bad = JAW.replace("location = 0", 'location = "__import__(\'os\').system(\'true\')"')
    with pytest.raises(InputError, match="j.toml: contacts\\[0\\].location"):
        loads(bad, "j.toml")
    with pytest.raises(InputError, match="unknown name 'open'"):
        loads(JAW.replace("location = 0", 'location = "open(1)"'), "j.toml")


@pytest.mark.parametrize("edit, message", [
    (("motions = [\"u_x\"]", "motions = \"planer\""), "j.toml: object.motions: 'planer'; expected \"planar\""),
    (("lengths = [0]", "lengths = [0, 1]"), "j.toml: fingers\\[0\\]: .*2 lengths for 1 joints"),
    (("lengths = [0]", "lenghts = [0]"), "j.toml: fingers\\[0\\]: unknown key 'lenghts'"),
    (("phalanx = 1", "phalanx = 2"), "j.toml: .*finger jaw1 has 1 phalanges, not 2"),
    (("phalanx = 1", "phalanx = \"1\""), "j.toml: contacts\\[0\\].phalanx: expected the phalanx number"),
    (("normal = [1, 0, 0]", "normal = [1, 0]"), "j.toml: contacts\\[0\\].normal: expected 3 entries, got 2"),
    (("normal = [1, 0, 0]", "normal = [0, 0, 0]"), "j.toml: contacts\\[0\\]: .*normal \\[0, 0, 0\\] is zero"),
    (("finger = \"jaw1\"", "finger = \"jaw9\""), "j.toml: contacts\\[0\\].finger: 'jaw9'; expected one of 'jaw1'"),
    (("kind = \"prismatic\"", "kind = \"slider\""), "j.toml: fingers\\[0\\].joints\\[0\\].kind: 'slider'; expected one of"),
    (("location = 0", "location = true"), "j.toml: contacts\\[0\\].location: expected an exact number"),
    (("[object]", "[objet]"), "j.toml: top level: unknown key 'objet'"),
])
def test_errors_name_file_key_and_expectation(edit, message):
    with pytest.raises(InputError, match=message):
        loads(JAW.replace(*edit), "j.toml")


def test_transmission_errors():
    base = JAW + '\n[[transmission.actuators]]\nname = "m"\n'
    with pytest.raises(InputError, match="j.toml: .*transmission member m: drives nothing"):
        loads(base, "j.toml")
    with pytest.raises(InputError, match="'x_9' is not a joint or a declared member"):
        loads(base + '[[transmission.links]]\nfrom = "m"\nto = "x_9"\nratio = 1\n', "j.toml")
    with pytest.raises(InputError, match="j.toml: transmission.links\\[0\\]: missing key 'ratio'"):
        loads(base + '[[transmission.links]]\nfrom = "m"\nto = "x_1"\nkind = "gear"\n', "j.toml")
    with pytest.raises(InputError, match="transmission.unidirectional\\[0\\].direction: 2; expected 1 or -1"):
        loads(base + '[[transmission.links]]\nfrom = "m"\nto = "x_1"\nratio = 1\n'
              '[[transmission.unidirectional]]\nat = "m"\ndirection = 2\n', "j.toml")


def test_invalid_toml_and_missing_file(tmp_path):
    with pytest.raises(InputError, match="j.toml: not valid TOML"):
        loads("[object", "j.toml")
    with pytest.raises(InputError, match="no such file"):
        load(tmp_path / "nope.toml")


def test_configuration_errors():
    m = loads(JAW, "j.toml")
    with pytest.raises(InputError, match="unknown coordinate 'x_3'"):
        m.matrix.at({"x_3": 1})
    with pytest.raises(InputError, match="no value for x_1"):
        loads(JAW.replace("normal = [1, 0, 0]", 'normal = ["x_1", 1, 0]'), "j.toml").matrix.at({})
    with pytest.raises(InputError, match="unknown name .u_y."):
        loads(JAW.replace("normal = [1, 0, 0]", 'normal = ["x_1", 1, 0]'), "j.toml").matrix.at({"x_1": "u_y"})


def test_assignments():
    assert parse_assignments(["theta_1_1=30deg,theta_2_1=tan_half:1/3", "x_1=-1/2"]) == {
        "theta_1_1": "30deg", "theta_2_1": "tan_half:1/3", "x_1": "-1/2"}
    with pytest.raises(InputError, match="--at: x is given twice"):
        parse_assignments(["x=1", "x=2"])
    with pytest.raises(InputError, match="expected name=value"):
        parse_assignments(["=1"])


def test_definitions_are_substituted():
    text = JAW.replace("[[fingers]]", '[definitions]\na = "2 * x_1"\nb = "a + 1"\n[[fingers]]', 1)
    text = text.replace("normal = [1, 0, 0]", 'normal = ["b", 0, 0]')
    m = loads(text, "j.toml")
    x_1 = sympy.Symbol("x_1", real=True)
    assert m.matrix.matrix == sympy.Matrix([[2 * x_1 + 1, -(2 * x_1 + 1)]])
    assert m.matrix.at({"x_1": "1/2"}) == sympy.Matrix([[2, -2]])
