"""[parameters] in hand models (issue 13, item 1): usable in every expression, overridable, unknown names refused."""

from pathlib import Path

import pytest
import sympy

from symclosure.errors import InputError
from symclosure.model.modelfile import load, loads

DATA = Path(__file__).parent / "data"
ROOT = Path(__file__).resolve().parents[2]

JAW = """
[parameters]
k = "1/2"
L = 3
[object]
motions = ["u_x"]
[[fingers]]
name = "j"
joints = [{name = "x_1", kind = "prismatic"}]
lengths = ["L"]
[[contacts]]
finger = "j"
phalanx = 1
location = "k"
normal = ["k", 0, 0]
"""


def test_parameters_are_read_exactly_and_used_in_expressions():
    m = loads(JAW, "jaw.toml")
    assert m.parameters == {"k": sympy.Rational(1, 2), "L": 3}
    assert m.grasp.hand.fingers[0].lengths == (3,)
    assert m.grasp.contacts[0].location == sympy.Rational(1, 2)
    assert m.matrix.matrix.tolist() == [[sympy.Rational(1, 2), -sympy.Rational(1, 2)]]


def test_override_changes_the_model():
    m = loads(JAW, "jaw.toml", parameters={"k": "sqrt(2)"})
    assert m.parameters["k"] == sympy.sqrt(2)
    assert m.matrix.matrix.tolist() == [[sympy.sqrt(2), -sympy.sqrt(2)]]


@pytest.mark.parametrize("over, message", [
    ({"r": "1"}, "jaw.toml: --param r: unknown parameter; the model's parameters are k, L"),
    ({"k": "x_1"}, "jaw.toml: --param k: unknown name 'x_1'"),
    ({"k": "1e-3.5"}, "jaw.toml: --param k: cannot read '1e-3.5' as an exact number"),
    ({"k": "sqrt(-1)"}, "jaw.toml: --param k: "),
])
def test_bad_overrides_are_one_line(over, message):
    with pytest.raises(InputError) as e:
        loads(JAW, "jaw.toml", parameters=over)
    assert str(e.value).startswith(message) and "\n" not in str(e.value)


@pytest.mark.parametrize("table, message", [
    ('u_x = 1', "jaw.toml: parameters.u_x: 'u_x' is an object pose coordinate"),
    ('sqrt = 1', "jaw.toml: parameters.sqrt: 'sqrt' is not a usable name"),
    ('k = 0.5e0\nw = true', "jaw.toml: parameters.w: expected an exact value"),
    ('k = "1/2"\nx_1 = 2', "jaw.toml: fingers[0].joints[0].name: 'x_1' is already a joint, an object pose"),
])
def test_bad_parameter_tables(table, message):
    text = JAW.replace('[parameters]\nk = "1/2"\nL = 3', "[parameters]\n" + table + '\nL = 3')
    if "k =" not in table:
        text = text.replace('"k"', '"1/2"')
    with pytest.raises(InputError) as e:
        loads(text, "jaw.toml")
    assert str(e.value).startswith(message), str(e.value)


def test_a_model_without_parameters_refuses_every_override():
    with pytest.raises(InputError, match=r"--param w: unknown parameter; the model's parameters are \(none"):
        load(ROOT / "derivations" / "fig3c.toml", {"w": "1"})


def test_parameters_reach_shapes_and_the_configuration():
    m = load(DATA / "fig3d_width.toml")
    assert m.configuration["x_1"] == "-1" and m.configuration["x_2"] == "1"
    ref = load(ROOT / "derivations" / "fig3d.toml")
    assert m.matrix.at(m.configuration_with({})) == ref.matrix.at(ref.configuration_with({}))
    wide = load(DATA / "fig3d_width.toml", {"width": "5/2"})
    assert wide.configuration["x_1"] == "-5/4"
    wide.matrix.at(wide.configuration_with({}))  # the jaws touch the wider box: no error
    with pytest.raises(InputError, match="contact left penetrates the object"):
        wide.matrix.at(wide.configuration_with({"x_1": "-1", "x_2": "1"}))
