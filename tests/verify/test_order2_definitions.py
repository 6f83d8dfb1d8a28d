"""The verifier's system-file reader bounds [definitions] substituted into one another (adversarial finding F3).

A chain d_k = d_{k-1}*d_{k-1} + d_{k-1} doubles the tree at each step: a 1 kB file made the substitution
(and sympy.sstr of it) run for minutes. The nodes are counted before substituting, each definition once.
"""

import subprocess
import sys

import pytest

from symclosure.verify.inputs import SystemFile
from symclosure.verify.order2 import MAX_SUBSTITUTED_NODES, system_functions


def _chain(k):
    definitions = [("d0", "x + 1")] + [(f"d{i}", f"d{i - 1}*d{i - 1} + d{i - 1}") for i in range(1, k + 1)]
    return SystemFile(("x", "y"), ("a", "b"), (f"y + d{k}", "-y"), (False, False), tuple(definitions),
                      ("-1", "0"), "chain.toml")


def test_a_short_chain_is_substituted():
    out = system_functions(_chain(3))
    assert out["variables"] == ["x", "y"] and out["at"] == ["-1", "0"]
    phi = out["constraints"][0]["phi"]
    assert "d" not in phi and phi.startswith("x + y + (x + 1)**2 + ")
    assert out["constraints"][1] == {"name": "b", "phi": "-y"}


@pytest.mark.parametrize("k", [16, 40, 400])
def test_a_long_chain_is_refused_naming_the_definition_and_the_limit(k):
    with pytest.raises(ValueError) as info:
        system_functions(_chain(k))
    msg = str(info.value)
    assert msg.startswith("chain.toml: definitions.d"), msg
    assert f"MAX_SUBSTITUTED_NODES = {MAX_SUBSTITUTED_NODES:,}" in msg and "\n" not in msg


def test_a_constraint_using_a_definition_many_times_is_refused():
    d = " + ".join(f"x**{i}" for i in range(1, 301))  # about 900 nodes, used 60 times: over 40,000
    s = SystemFile(("x",), ("a",), (" + ".join(f"d**{i}" for i in range(1, 61)),), (False,), (("d", d),), ("0",),
                   "f.toml")
    with pytest.raises(ValueError, match=r"^f\.toml: constraint a: with its definitions substituted it has more "
                                         r"than MAX_SUBSTITUTED_NODES"):
        system_functions(s)


def test_check_system_on_the_command_line_is_one_line_exit_2(tmp_path):
    lines = ["[system]", 'variables = ["x", "y"]', "[definitions]", 'd0 = "x + 1"']
    lines += [f'd{i} = "d{i - 1}*d{i - 1} + d{i - 1}"' for i in range(1, 41)]
    lines += ["[[constraint]]", 'name = "a"', 'phi = "y + d40"', "[[constraint]]", 'name = "b"', 'phi = "-y"',
              "[at]", 'x = "-1"', 'y = "0"']
    (tmp_path / "chain.toml").write_text("\n".join(lines) + "\n")
    report = ('{"verdict": "form-closed", "order": 2, "system": {"variables": ["x", "y"], "at": ["-1", "0"], '
              '"constraints": [{"name": "a", "phi": "y"}, {"name": "b", "phi": "-y"}]}, "first_order": null, '
              '"second_order": {}}')
    (tmp_path / "r.json").write_text(report)
    p = subprocess.run([sys.executable, "-m", "symclosure.cli", "check", str(tmp_path / "r.json"), "--system",
                        str(tmp_path / "chain.toml")], stdin=subprocess.DEVNULL, capture_output=True, text=True,
                       timeout=120)
    assert p.returncode == 2, (p.stdout, p.stderr)
    err = p.stderr.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in err, err
    assert "chain.toml: definitions.d" in err and "MAX_SUBSTITUTED_NODES" in err, err
