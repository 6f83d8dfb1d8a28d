"""Constraint-system files: [definitions] chained into one another are bounded before they are substituted, and
TOML that tomllib cannot turn into data is one line (adversarial findings F3, F8)."""

import pytest

from symclosure import limits
from symclosure.cli import main
from symclosure.errors import LimitError
from symclosure.order2.constraints import system_from_text


def _chain(k):
    return [("d0", "x + 1")] + [(f"d{i}", f"d{i - 1}*d{i - 1} + d{i - 1}") for i in range(1, k + 1)]


def test_a_short_chain_is_substituted():
    s = system_from_text(["x", "y"], [f"y + d3", "-y", "-x - 1"], ["-1", "0"], definitions=_chain(3))
    assert not any(str(f).count("d") for f in s.functions)


@pytest.mark.parametrize("k", [20, 400])
def test_a_long_chain_is_refused_naming_the_limit(k):
    with pytest.raises(LimitError) as info:
        system_from_text(["x", "y"], [f"y + d{k}", "-y"], ["-1", "0"], definitions=_chain(k), where="chain.toml")
    msg = str(info.value)
    assert msg.startswith("chain.toml: definitions.d") and "\n" not in msg, msg
    assert f"symclosure.limits.MAX_SUBSTITUTED_NODES = {limits.MAX_SUBSTITUTED_NODES:,}" in msg


def test_certify_refuses_the_chain_in_one_line(tmp_path, capsys):
    lines = ["[system]", 'variables = ["x", "y"]', "[definitions]"] + [f'{n} = "{t}"' for n, t in _chain(40)]
    lines += ["[[constraint]]", 'name = "a"', 'phi = "y + d40"', "[[constraint]]", 'name = "b"', 'phi = "-y"',
              "[at]", 'x = "-1"', 'y = "0"']
    p = tmp_path / "chain.toml"
    p.write_text("\n".join(lines) + "\n")
    assert main(["certify", str(p)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and f"{p}" in err and "MAX_SUBSTITUTED_NODES" in err, err


@pytest.mark.parametrize("command", [["certify"], ["plot", "-o", "out.png"]])
def test_a_system_file_with_a_huge_integer_is_one_line(tmp_path, capsys, command):
    p = tmp_path / "big.toml"
    p.write_text('[system]\nvariables = ["x"]\nn = ' + "9" * 5000 + "\n")
    args = [command[0], str(p), *[str(tmp_path / a) if a.endswith(".png") else a for a in command[1:]]]
    assert main(args) == 2
    err = capsys.readouterr().err.strip()
    assert err == f"symclosure: error: {p}: not readable TOML (an integer of more than 4,300 digits)", err
