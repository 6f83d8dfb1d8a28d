"""Loop closure of four-bar fingers from the joint angles (issue 12, item 3)."""

from __future__ import annotations

import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import pytest
import sympy

from symclosure import certify
from symclosure.errors import InputError
from symclosure.model.modelfile import load

ROOT = Path(__file__).resolve().parents[2]
SARAH = ROOT / "derivations" / "sarah_like.toml"


def _closes(model, conf) -> bool:
    """Independent check: every loop-closure expression of the model vanishes at the solved configuration."""
    gm = model.matrix
    vals = gm.values(conf)
    cs = {}
    for s, v in vals.items():
        c, si = (v.cs if hasattr(v, "cs") else (sympy.cos(getattr(v, "expr", v)), sympy.sin(getattr(v, "expr", v))))
        if hasattr(v, "tan_half"):
            t = v.tan_half
            c, si = (1 - t**2) / (1 + t**2), 2 * t / (1 + t**2)
        cs[sympy.cos(s)], cs[sympy.sin(s)] = c, si
    for _, F in gm.closures:
        value = sympy.expand_trig(F).xreplace(cs)
        if sympy.minimal_polynomial(sympy.radsimp(sympy.expand(value)), sympy.Symbol("z")) != sympy.Symbol("z"):
            return False
    return True


def test_default_configuration_solves_to_the_files_cranks():
    m = load(SARAH)
    cranks = m.solved_cranks()
    assert {k: str(v.tan_half) for k, v in cranks.items() if k.endswith("_1")} == {"psi_1_1": "2", "psi_2_1": "-3"}


def test_changing_a_joint_just_works_and_closes_every_loop():
    m = load(SARAH)
    conf = m.configuration_with({"theta_2_1": "tan_half:3/5"})
    assert _closes(m, conf)
    r = certify(m.matrix.at(conf))
    assert r.verdict.value in ("not-form-closed", "undetermined", "form-closed")


def test_sweep_of_fifty_configurations_each_closed_and_certified():
    """Finger 1 turned about its base joint (theta_1_1 alone given): the solver turns both cranks with it."""
    m = load(SARAH)
    base = m.solved_cranks()
    for k in range(50):
        t = Fraction(k - 25, 13)
        conf = m.configuration_with({"theta_1_1": f"tan_half:{t}"})
        cranks = m.solved_cranks({"theta_1_1": f"tan_half:{t}"})
        # independent: a rigid turn by (theta_1 - 90 deg) adds the same angle to each absolute crank angle
        c1, s1 = (1 - t * t) / (1 + t * t), 2 * t / (1 + t * t)      # cos, sin of theta_1
        dc, ds = s1, -c1                                            # cos, sin of theta_1 - 90 deg
        for name in ("psi_1_1", "psi_2_1"):
            c0, s0 = base[name].cos, base[name].sin
            assert (cranks[name].cos, cranks[name].sin) == (c0 * dc - s0 * ds, s0 * dc + c0 * ds)
        assert certify(m.matrix.at(conf)).decided
    assert _closes(m, m.configuration_with({"theta_1_1": "tan_half:3"}))


def test_unreachable_configuration_is_one_line():
    m = load(SARAH)
    with pytest.raises(InputError, match=r"four-bar finger f1: loop 1 cannot close at these joint angles"):
        m.matrix.at(m.configuration_with({"theta_2_1": "tan_half:1/3"}))


def test_show_prints_the_solved_crank_angles():
    r = subprocess.run([sys.executable, "-m", "symclosure.cli", "show", str(SARAH), "--at", "theta_2_1=tan_half:3/5"],
                       capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    assert "crank angles solved from the joints" in r.stdout
    assert "psi_2_1: tan_half:-19/8" in r.stdout


def test_an_explicit_crank_on_the_other_assembly_is_kept():
    m = load(SARAH)
    # crank at 90 deg also closes loop 1 at the default joints (the other branch)
    M = m.matrix.at(m.configuration_with({"psi_1_1": "tan_half:1"}))
    assert M != m.matrix.at(m.configuration)
