"""A hand-model or system TOML file that tomllib cannot turn into data is one line, exit 2 (adversarial finding F8).

tomllib raises ValueError for an integer beyond Python's int/str limit and RecursionError for deep nesting,
not TOMLDecodeError: every reader goes through :func:`symclosure.files.parse_toml`.
"""

import pytest

from symclosure.cli import main
from symclosure.errors import InputError
from symclosure.files import parse_toml, read_toml_tables

HOSTILE = {
    "bigint.toml": ("n = " + "9" * 5000 + "\n", "not readable TOML (an integer of more than 4,300 digits)"),
    "deeparr.toml": ("a = " + "[" * 3000 + "]" * 3000 + "\n", "TOML nested too deeply"),
    "deeptab.toml": ("a = " + "{b = " * 1000 + "1" + "}" * 1000 + "\n", "TOML nested too deeply"),
}


@pytest.mark.parametrize("name", sorted(HOSTILE))
def test_parse_toml_refuses_in_one_line(name):
    text, needle = HOSTILE[name]
    with pytest.raises(InputError) as info:
        parse_toml(text, name)
    assert str(info.value) == f"{name}: {needle}"


def test_parse_toml_keeps_the_options_and_the_decode_message():
    import decimal

    assert parse_toml("x = 0.1", "f.toml", parse_float=decimal.Decimal) == {"x": decimal.Decimal("0.1")}
    with pytest.raises(InputError, match=r"^f\.toml: not valid TOML \(Expected '=' after a key"):
        parse_toml("x", "f.toml")


def test_read_toml_tables_refuses_a_huge_integer(tmp_path):
    p = tmp_path / "claims.toml"
    p.write_text("[[claim]]\nn = " + "9" * 5000 + "\n")
    with pytest.raises(InputError, match=r"claims\.toml: not readable TOML \(an integer of more than"):
        read_toml_tables(p, "claim")


@pytest.mark.parametrize("name", sorted(HOSTILE))
@pytest.mark.parametrize("command", [["show"], ["certify"], ["certify", "--place", "u_x"], ["forces"],
                                     ["boundaries", "--vary", "x=0..1"], ["sweep", "--vary", "x=0..1:2"]])
def test_every_model_command_refuses_in_one_line(tmp_path, capsys, name, command):
    text, needle = HOSTILE[name]
    p = tmp_path / name
    p.write_text(text)
    args = [command[0], str(p), *command[1:]]
    assert main(args) == 2
    err = capsys.readouterr().err.strip()
    assert err.splitlines() == [f"symclosure: error: {p}: {needle}"], err


def test_check_model_refuses_in_one_line(tmp_path, capsys):
    text, needle = HOSTILE["bigint.toml"]
    (tmp_path / "m.toml").write_text(text)
    report = tmp_path / "r.json"
    report.write_text('{"verdict": "form-closed", "g": 1, "constraints": 2, "M": [["1"], ["-1"]], '
                      '"certificate": {"weights": ["1", "1"], "basis_rows": [0], "motion": null}}')
    assert main(["check", str(report), "--model", str(tmp_path / "m.toml")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and f"{tmp_path / 'm.toml'}: {needle}" in err, err
