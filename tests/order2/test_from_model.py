"""Order 2 from a hand model (issue 12, item 4): the generated functions equal the hand-written ones."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
import sympy

from symclosure import certify
from symclosure.errors import InputError
from symclosure.model.modelfile import load
from symclosure.order2.from_model import system_from_model
from symclosure.order2.second_order import certify_second_order
from symclosure.order2.systemfile import load_system

ROOT = Path(__file__).resolve().parents[2]
DER = ROOT / "derivations"


def _same(a, b) -> bool:
    """a == b as functions: exact cancellation after expansion (no float)."""
    d = sympy.simplify(sympy.expand(a - b))
    return d == 0


def test_fig3d_generated_functions_equal_the_hand_written_file():
    gen = system_from_model(load(DER / "fig3d.toml"))
    hand = load_system(DER / "second_order" / "fig3d.toml")
    assert gen.columns == hand.columns
    # the model's variables are displacements from w0 = (0, -1, 1): substitute w = w0 + delta in the file's
    shift = {v: v + x for v, x in zip(hand.variables, hand.at)}
    by_name = dict(zip(gen.names, gen.functions))
    for name, phi in zip(hand.names, hand.functions):
        mine = by_name[f"contact {name}" if name != "actuator" else "unidirectional actuator"]
        assert _same(mine, phi.xreplace(shift)), name


def test_fig3d_one_model_is_form_closed_at_order_2_with_lambda_5_5_8():
    m = load(DER / "fig3d.toml")
    M = m.matrix.at(m.configuration)
    # independent: lambda^T M = 0 with M = [[1,-1,0],[-1,0,1],[0,5/8,-5/8]] gives lambda_1 = lambda_2 = 5/8 lambda_3
    lam = sympy.Matrix([[5, 5, 8]])
    assert lam * M == sympy.zeros(1, 3)
    r = certify_second_order(system_from_model(m))
    assert (r.verdict.value, r.order) == ("form-closed", 2)
    w = r.certificate.weights
    assert all(sympy.sympify(w[i]) * 5 == sympy.sympify(w[0]) * lam[i] for i in range(3))


def test_fig3d_off_centre_with_the_jaws_following_is_not_form_closed_at_order_1():
    m = load(DER / "fig3d.toml")
    M = m.matrix.at(m.configuration_with({"u_x": "1/2", "x_1": "-1/2", "x_2": "3/2"}))
    assert certify(M).verdict.value == "not-form-closed"


def test_certify_model_goes_on_to_order_2_by_itself():
    r = subprocess.run([sys.executable, "-m", "symclosure.cli", "certify", str(DER / "fig3d.toml")],
                       capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    assert "verdict: form-closed (order 2)" in r.stdout and "lambda = [5, 5, 8]" in r.stdout


def test_hand_placed_contacts_are_refused_for_order_2():
    with pytest.raises(InputError, match="placed by hand"):
        system_from_model(load(DER / "fig3c.toml"))  # contacts placed by hand (fig3b now has shapes)
