"""The paper's §V neighbour study (issue 7, part 1): Figs. 12 and 13, reported as a heuristic."""

from pathlib import Path

import pytest
import sympy

from symclosure import InputError
from symclosure.order2.systemfile import load_system
from symclosure.exact.sign import is_zero, sign
from symclosure.order2.neighbours import DEFAULT_STEP, DISCLAIMER, heuristic_summary, neighbour_study

SECOND = Path(__file__).resolve().parents[2] / "derivations" / "second_order"


def study(name, **kw):
    return neighbour_study(load_system(SECOND / f"{name}.toml"), **kw)


def test_fig12_triangle_tends_to_return_after_either_rotation():
    """Fig. 12: after a positive rotation only negative rotation is permitted, and conversely."""
    h = study("fig2b")
    assert h.first_verdict == "undetermined" and h.step == DEFAULT_STEP
    assert [(n.direction, n.sense) for n in h.neighbours] == [((0, 0, 1), 1), ((0, 0, 1), -1)]
    for n in h.neighbours:
        assert n.at == (0, 0, n.sense * sympy.Rational(1, 100))
        assert all(sign(x) < 0 for x in n.further)  # every contact forbids going further
        assert all(sign(x) > 0 for x in n.back)  # and permits the way back
        assert n.tends_to_return
    assert h.conclusion.startswith("tends to return from every neighbour")


def test_neighbour_matrix_is_the_gradient_there_modified_normals():
    """'after having modified the normals to the contacts' (§V): the rows rotate with the object."""
    h = study("fig2b")
    n = h.neighbours[0]
    eps = sympy.Rational(1, 100)
    assert is_zero(n.matrix[0][0] - (-sympy.sin(eps)))  # proved (exact cancellation), not simplify
    assert is_zero(n.matrix[0][1] - sympy.cos(eps))


def test_fig13_fig3d_tends_to_return():
    h = study("fig3d")
    assert [(n.direction, n.sense) for n in h.neighbours] == [((1, 1, 1), 1), ((1, 1, 1), -1)]
    for n in h.neighbours:
        assert [sign(x) for x in n.further] == [0, 0, -1]  # the actuator forbids going further
        assert n.tends_to_return and n.verdict == "not-form-closed"
    assert "form-closed by the heuristic" in h.conclusion


@pytest.mark.parametrize("name", ["fig3b", "disc", "fig2c"])
def test_grasps_that_do_not_return(name):
    h = study(name)
    assert not all(n.tends_to_return for n in h.neighbours)
    assert "not form-closed by the heuristic" in h.conclusion


def test_fig3b_matrix_does_not_change():
    """§V: 'when the configuration of the grasp changes, the grasp matrix M remains unchanged'."""
    h = study("fig3b")
    for n in h.neighbours:
        assert n.matrix == ((1, -1, 0), (-1, 0, 1), (0, 1, -1))


def test_reported_as_a_heuristic():
    h = study("fig3d")
    assert "not a formal proof" in h.conclusion
    assert "does not constitute a formal proof" in DISCLAIMER and h.disclaimer == DISCLAIMER
    assert h.to_json()["method"].endswith("(heuristic, not a formal proof)")
    assert "not a formal proof" in heuristic_summary(h)


def test_step_is_configurable_and_exact():
    h = study("fig3d", step="1/10")
    assert h.step == sympy.Rational(1, 10)
    assert h.neighbours[0].at == (sympy.Rational(1, 10), sympy.Rational(-9, 10), sympy.Rational(11, 10))
    for bad in ("-1/10", "0", "sqrt(2)/100"):
        with pytest.raises(InputError, match="positive exact rational"):
            study("fig3d", step=bad)


def test_no_study_when_first_order_decides():
    s = load_system(SECOND / "fig3d.toml").moved(["1/2", "-1/2", "3/2"])
    h = neighbour_study(s)
    assert h.neighbours == () and "no neighbour study" in h.conclusion


def test_one_exact_number_helper():
    """The neighbour study and the order-2 test share constraints.as_expr (no private copies)."""
    from symclosure.order2 import constraints, neighbours, second_order

    assert neighbours.as_expr is second_order.as_expr is constraints.as_expr


# -- issue 14, item 6: the exact verdict is the headline; a disagreement says why -------------
ROUNDER_BELOW = (["x", "y"], ["y + x**2", "-y - 2*x**2"], [0, 0])  # -x^2 <= y <= -2 x^2: only w0


def test_the_heuristic_can_contradict_the_exact_verdict_and_says_why():
    from symclosure.order2.constraints import system_from_text
    from symclosure.order2.neighbours import disagreement, heuristic_verdict
    from symclosure.order2.second_order import certify_second_order

    s = system_from_text(*ROUNDER_BELOW)
    h, exact = neighbour_study(s), certify_second_order(s)
    assert exact.verdict.value == "form-closed" and exact.order == 2
    assert heuristic_verdict(h) == "not-form-closed"
    for n in h.neighbours:  # the straight-line neighbours penetrate: phi_2 = -2 eps^2 < 0
        assert n.violated == ("phi_2",) and n.values == (sympy.Rational(1, 10000), sympy.Rational(-2, 10000))
        assert not n.back_permitted  # phi_1's normal has turned: the way back looks forbidden
    why = disagreement(h, exact)
    assert why.startswith("the §V heuristic says not-form-closed, the exact test form-closed (order 2); "
                          "the exact verdict stands.")
    assert "neighbours are themselves infeasible at second order" in why and "phi_2 = -1/5000 < 0" in why
    text = heuristic_summary(h, exact)
    assert text.splitlines()[0] == ("exact verdict: form-closed (order 2); the neighbour study below is the "
                                    "paper's §V heuristic, not a proof")
    assert "disagrees with the exact verdict: " + why in text
    assert "infeasible there (phi_2 < 0)" in text


def test_no_disagreement_is_invented():
    from symclosure.order2.neighbours import disagreement, heuristic_verdict
    from symclosure.order2.second_order import certify_second_order

    for name in ("fig2b", "fig3d", "fig3b", "disc"):
        s = load_system(SECOND / f"{name}.toml")
        h, exact = neighbour_study(s), certify_second_order(s)
        assert heuristic_verdict(h) == exact.verdict.value, name  # the paper's own examples agree
        assert disagreement(h, exact) is None
        assert "disagrees" not in heuristic_summary(h, exact)


def test_the_summary_prints_vectors_not_python_reprs():
    text = heuristic_summary(study("fig3d"))
    assert "w0 + 1/100 (1, 1, 1):" in text and "['" not in text and "[1, 1, 1]" not in text


def test_second_order_command_headlines_the_exact_verdict_and_reports_the_disagreement(tmp_path, capsys):
    import argparse
    import json

    from symclosure.order2.second_order import second_order_command

    f = tmp_path / "rounder.toml"
    f.write_text('[system]\nvariables = ["x", "y"]\n[at]\nx = 0\ny = 0\n'
                 '[[constraint]]\nname = "above"\nphi = "y + x**2"\n'
                 '[[constraint]]\nname = "below"\nphi = "-y - 2*x**2"\n', encoding="utf-8")
    args = argparse.Namespace(file=str(f), at=[], json=False, order=4, heuristic=True, step=None)
    assert second_order_command(args) == 0
    out = capsys.readouterr().out
    lines = out.splitlines()
    assert lines[1] == "verdict: form-closed (order 2)"  # the exact verdict comes first
    assert out.index("verdict: form-closed (order 2)") < out.index("neighbour study")
    assert "disagrees with the exact verdict" in out and "below = -1/5000 < 0" in out
    args.json = True
    assert second_order_command(args) == 0
    h = json.loads(capsys.readouterr().out)["heuristic"]
    assert h["agrees_with_exact"] is False and "infeasible at second order" in h["disagreement"]
    assert h["neighbours"][0]["violated"] == ["below"] and h["neighbours"][0]["values"] == ["1/10000", "-1/5000"]
