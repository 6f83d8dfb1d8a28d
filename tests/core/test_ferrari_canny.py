"""The exact Ferrari-Canny epsilon (symclosure.core.ferrari_canny) against hand calculations and qhull."""

from fractions import Fraction as F

import numpy as np
import pytest
import sympy
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from scipy.spatial import ConvexHull

from symclosure.core.ferrari_canny import contact_wrenches, ferrari_canny
from symclosure.errors import InputError, UnsupportedEntryError


def test_octahedron_by_hand():
    # Wrenches +-e_1, +-e_2, +-e_3: the facet x + y + z <= 1 is at distance 1/sqrt(3).
    W = [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]]
    e = ferrari_canny(W)
    assert e.value == sympy.sqrt(3) / 3 and e.squared == F(1, 3) and e.interior and e.facets == 8
    c, h = e.facet
    assert all(abs(x) == 1 for x in c) and h == 1 and len(e.facet_wrenches) == 3


def test_fig3c_fixed_contacts():
    # Eq. 41 with the fingers locked: the object (d = 1) is pushed by +1 and -1: epsilon = 1.
    W = contact_wrenches([[1, -1, 0], [-1, 0, 1], [0, 1, 0], [0, 0, -1]], 1)
    assert W == ((F(1),), (F(-1),))
    assert ferrari_canny(W).value == 1


def test_square_object_four_contacts_by_hand():
    # A unit square [-1, 1]^2 held at the midpoints of its sides by inward normals: wrenches
    # (f_x, f_y, p x n) = (1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0): no torque, so the hull
    # is flat in the torque direction and the origin is not interior.
    e = ferrari_canny([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0]])
    assert e.value == 0 and not e.interior and "dimension 2 < d = 3" in e.why
    # Contacts moved off the midpoints add torque: w1 = (1, 0, 1/2), w2 = (-1, 0, 1/2), w3 = (0, 1, -1/2),
    # w4 = (0, -1, -1/2). The origin is their centroid, so interior. The facet through w1, w2, w3 has the normal
    # (w2 - w1) x (w3 - w1) = (0, -2, -2), i.e. y + z <= 1/2 (w4 gives -3/2): distance (1/2) / sqrt(2).
    # The other three facets (-y + z, x - z, -x - z <= 1/2) are at the same distance, by symmetry.
    W = [[1, 0, F(1, 2)], [-1, 0, F(1, 2)], [0, 1, F(-1, 2)], [0, -1, F(-1, 2)]]
    e = ferrari_canny(W)
    assert e.value == sympy.sqrt(2) / 4 and e.facets == 4 and e.interior
    c, h = e.facet
    assert sum(x * x for x in c) == 2 and h == F(1, 2) and len(e.facet_wrenches) == 3


def test_origin_outside():
    e = ferrari_canny([[1, 0], [0, 1], [1, 1]])
    assert e.value == 0 and not e.interior and "outside" in e.why


def test_origin_on_a_facet():
    e = ferrari_canny([[1, 0], [-1, 0], [0, 1]])
    assert e.value == 0 and "on the facet" in e.why


def test_refusals():
    with pytest.raises(UnsupportedEntryError, match="Ferrari-Canny epsilon not computed for irrational"):
        ferrari_canny([["sqrt(2)", 0], [-1, 0]])
    with pytest.raises(InputError, match="d = 4"):
        contact_wrenches([[1, 0, 0]], 4)
    with pytest.raises(InputError, match="no contact row"):
        contact_wrenches([[0, 1], [0, -1]], 1)


def _qhull_epsilon(W):
    hull = ConvexHull(np.array([[float(x) for x in w] for w in W]))
    return float(np.min(-hull.equations[:, -1]))  # unit normals, n.x + offset <= 0 inside


@st.composite
def planar_grasps(draw):
    """Contacts on the square [-1, 1]^2 with inward unit normals: planar wrenches (f_x, f_y, p x n)."""
    k = draw(st.integers(4, 8))
    W = []
    for _ in range(k):
        side = draw(st.integers(0, 3))
        s = F(draw(st.integers(-4, 4)), 4)
        p, n = [((-1, s), (1, 0)), ((1, s), (-1, 0)), ((s, -1), (0, 1)), ((s, 1), (0, -1))][side]
        W.append((F(n[0]), F(n[1]), F(p[0] * n[1] - p[1] * n[0])))
    return W


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(planar_grasps())
def test_agrees_with_qhull(W):
    e = ferrari_canny(W)
    if e.facets == 0:  # flat hull: qhull refuses it; the exact rank says why
        assert np.linalg.matrix_rank(np.array([[1.0, *map(float, w)] for w in W])) < 4
        return
    q = _qhull_epsilon(W)
    if e.interior:
        assert abs(float(e.value) - q) < 1e-9
    else:
        assert q < 1e-9 and e.value == 0


def test_random_six_dimensional_wrenches_agree_with_qhull():
    rng = np.random.default_rng(3)
    W = [[F(int(x), 3) for x in row] for row in rng.integers(-6, 7, size=(14, 6))]
    e = ferrari_canny(W)
    assert e.interior and abs(float(e.value) - _qhull_epsilon(W)) < 1e-9
