"""Model input is never accepted silently (issue 14, item 4): unknown unidirectional kinds are refused with the
allowed kinds listed; a singular configuration names the entry that divides by zero and the coordinates."""

from pathlib import Path

import pytest
import sympy

from symclosure.cli import main
from symclosure.errors import InputError
from symclosure.model.evaluate import CompiledMatrix
from symclosure.model.quantities import angle
from symclosure.model.transmission import UNIDIRECTIONAL_KINDS, Transmission, Unidirectional, is_unidirectional_kind

FIG3C = (Path(__file__).parents[2] / "derivations" / "fig3c.toml").read_text()


def _model(tmp_path, text, name="hand.toml"):
    p = tmp_path / name
    p.write_text(text)
    return str(p)


def test_unknown_unidirectional_kind_is_refused_with_the_allowed_kinds(tmp_path, capsys):
    path = _model(tmp_path, FIG3C.replace('kind = "wheel and worm drive"', 'kind = "banana"', 1))
    assert main(["certify", path]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err
    assert f"{path}: transmission.unidirectional[0] (worm drive 1): kind 'banana' is not a known unidirectional " \
           "mechanism; expected one of unidirectional, " in err
    for kind in ("wheel and worm drive", "ratchet", "one-way clutch", "lead screw", "brake"):
        assert kind in err


@pytest.mark.parametrize("kind", ["wheel and worm drive", "lead screw and nut", "unidirectional actuator", "worm",
                                  "non-backdrivable", "ratchet", "one-way clutch", "lead screw", "brake",
                                  "Wheel and  Worm drive", "pawl_and_ratchet"])
def test_real_mechanisms_are_accepted(kind):
    assert is_unidirectional_kind(kind)
    Transmission(unidirectional=(Unidirectional("u", "x_1", 1, kind=kind),))


def test_the_python_api_refuses_an_unknown_kind_too():
    with pytest.raises(InputError, match=r"kind 'bananas' is not a known unidirectional mechanism"):
        Transmission(unidirectional=(Unidirectional("u", "x_1", 1, kind="bananas"),))
    assert not is_unidirectional_kind(None) and not is_unidirectional_kind("")


def test_every_shipped_model_uses_a_known_kind():
    import tomllib

    root = Path(__file__).parents[2]
    seen = set()
    for f in sorted(root.glob("derivations/**/*.toml")):
        data = tomllib.loads(f.read_text())
        for u in data.get("transmission", {}).get("unidirectional", []):
            seen.add(u.get("kind", "unidirectional"))
            assert is_unidirectional_kind(u.get("kind", "unidirectional")), f
    assert {"wheel and worm drive", "lead screw and nut", "unidirectional actuator"} <= seen
    assert len(set(UNIDIRECTIONAL_KINDS)) == len(UNIDIRECTIONAL_KINDS)


def test_singular_configuration_names_the_entry_and_the_coordinates(tmp_path, capsys):
    path = _model(tmp_path, FIG3C.replace("normal = [1, 0, 0]", 'normal = ["1/(x_1 + 2)", 0, 0]', 1))
    assert main(["certify", path, "--at", "x_1=-2"]) == 2
    err = capsys.readouterr().err
    assert err == (f"symclosure: error: {path}: configuration: singular, entry [0][0] (contact left (jaw1, phalanx 1), "
                   "u_x) of the matrix, 1/(x_1 + 2), divides by zero at x_1 = -2\n")
    assert main(["certify", path, "--at", "x_1=-1"]) == 0  # elsewhere it is fine
    capsys.readouterr()


def test_compiled_matrix_names_the_entry_with_row_and_column_names():
    a, x = sympy.symbols("a x", real=True)
    ev = CompiledMatrix(sympy.Matrix([[x, 1 / (x - 1)], [1 / sympy.cos(a), 2]]), angles=[a], others=[x],
                        rows=["r0", "r1"], columns=["u", "v"])
    with pytest.raises(InputError) as e:
        ev.exact({a: angle("0 deg"), x: 1})
    assert str(e.value) == ("configuration: singular, entry [0][1] (r0, v) of the matrix, 1/(x - 1), divides by zero "
                            "at x = 1")
    with pytest.raises(InputError) as e:
        ev.exact({a: angle("tan_half:1"), x: 2})  # 90 degrees: cos a = 0
    assert str(e.value) == ("configuration: singular, entry [1][0] (r1, u) of the matrix, 1/cos(a), divides by zero "
                            "at a = tan_half:1")
    with pytest.raises(InputError, match=r"entry \[1\]\[0\] \(r1, u\) of the matrix, 1/cos\(a\), .* at a = pi/2"):
        ev.exact({a: angle("90 deg"), x: 2})
    assert ev.exact({a: angle("60 deg"), x: 2}) == sympy.Matrix([[2, 1], [2, 2]])


def test_docs_list_every_unidirectional_kind():
    text = " ".join((Path(__file__).parents[2] / "docs" / "models.rst").read_text().split())
    missing = [k for k in UNIDIRECTIONAL_KINDS if f"``{k}``" not in text]
    assert not missing, f"docs/models.rst does not list {missing}"
