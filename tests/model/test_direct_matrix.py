"""M at one configuration straight from the gap functions (issue 12, speed): the same rows as the compiled M.

Where every phalanx contact is given by geometry, ``GraspMatrix.at`` takes each contact's row
from the exact gradient of its gap function at the configuration, without deriving M
symbolically. The reference here is independent of that route: the symbolic M of eq. 34
(``sympy.diff`` of the gap functions, compiled, :mod:`symclosure.model.evaluate`), and for the
SARAH-like hand the M of its twin model whose contacts are placed by hand.
"""

from fractions import Fraction
from pathlib import Path

import pytest
import sympy

from symclosure.errors import InputError
from symclosure.model.modelfile import load

ROOT = Path(__file__).resolve().parents[2]
CASES = [
    ("fig3d", {}),
    ("fig3d", {"u_x": "1/2", "x_1": "-1/2", "x_2": "3/2"}),  # off centre: irrational entries (eq. 56)
    ("fig3b", {}),
    ("fig2b_geometry", {}),  # sqrt(3)/2 in P (eq. 55)
    ("fig2c_geometry", {}),
    ("fig4_disc", {}),
    ("fig4_disc", {"theta_2_1": "tan_half:1/4", "theta_2_2": "tan_half:1/4"}),
]


def _model(name):
    return load(ROOT / "derivations" / f"{name}.toml")


@pytest.mark.parametrize("name, at", CASES, ids=[f"{n}{'-moved' if a else ''}" for n, a in CASES])
def test_the_direct_rows_are_the_compiled_rows(name, at):
    direct, compiled = _model(name).matrix, _model(name).matrix
    conf = _model(name).configuration_with(at)
    compiled.evaluator  # noqa: B018 - compiled: the reference route
    try:
        expected = (None, compiled.at(conf))
    except InputError as exc:  # a configuration where the contacts do not touch: both refuse it, alike
        expected = (str(exc), None)
    assert direct.direct and not compiled.direct
    if expected[0] is not None:
        with pytest.raises(InputError) as e:
            direct.at(conf)
        assert str(e.value) == expected[0]
        return
    M = direct.at(conf)
    assert "_blocks" not in direct.__dict__  # no symbolic derivation on this route
    assert (direct.rows, direct.columns) == (compiled.rows, compiled.columns)
    assert M.shape == expected[1].shape
    for a, b in zip(M, expected[1]):
        assert sympy.srepr(a) == sympy.srepr(b)  # the same exact texts, so the same report


def test_moved_jaws_keep_touching_and_a_jaw_that_left_is_refused():
    m = _model("fig3d")
    gm = m.matrix
    M = gm.at(m.configuration_with({"u_x": "1/2", "x_1": "-1/2", "x_2": "3/2"}))
    assert M.shape == (3, 3) and gm.direct
    with pytest.raises(InputError, match=r"contact \S+ does not touch at this configuration: gap = 1/100"):
        gm.at(m.configuration_with({"u_x": "1/2", "x_1": "-1/2", "x_2": "151/100"}))


def test_rational_at_gives_fractions_on_the_direct_route():
    m = _model("fig4_disc")
    q = m.matrix.rational_at(m.configuration)
    assert m.matrix.direct
    ref = _model("fig4_disc").matrix
    ref.evaluator  # noqa: B018 - compiled: the reference route
    assert q == ref.rational_at(m.configuration)
    assert all(isinstance(x, Fraction) for row in q for x in row)
    irrational = _model("fig2b_geometry")
    assert irrational.matrix.rational_at(irrational.configuration) is None  # sqrt(3)/2: not rational


def test_the_same_configuration_is_remembered_but_never_shared():
    m = _model("fig2c_geometry")
    conf = {k: str(v) for k, v in m.configuration_with({}).items()}
    A = m.matrix.at(conf)
    A[0, 0] = 12345  # the caller's copy
    B = m.matrix.at(conf)
    assert B[0, 0] != 12345 and B == _model("fig2c_geometry").matrix.at(conf)


def test_a_missing_joint_value_is_named():
    m = _model("fig4_disc")
    conf = dict(m.configuration)
    del conf["theta_2_1"]
    with pytest.raises(InputError, match="configuration: no value for theta_2_1"):
        m.matrix.at(conf)


def test_the_geometric_sarah_like_hand_has_the_matrix_of_its_hand_placed_twin():
    """benchmarks/models/sarah_geometry.toml: the pads tangent to the sphere where sarah_like.toml puts its contacts."""
    geo = load(ROOT / "benchmarks" / "models" / "sarah_geometry.toml")
    twin = load(ROOT / "derivations" / "sarah_like.toml")
    M = geo.matrix.at(geo.configuration_with({}))
    assert geo.matrix.direct
    assert M == twin.matrix.at(twin.configuration_with({}))
    assert geo.matrix.rows == twin.matrix.rows and geo.matrix.columns == twin.matrix.columns
