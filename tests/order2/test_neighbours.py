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
