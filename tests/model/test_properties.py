"""Hypothesis properties over random small models (item 7 of issue 4)."""

from fractions import Fraction

import sympy
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from symclosure import certify
from symclosure.model import (
    Contact,
    Finger,
    Grasp,
    GraspedObject,
    Hand,
    Link,
    Member,
    Transmission,
    Unidirectional,
    constraint_matrix,
)
from symclosure.model.quantities import Angle

rationals = st.fractions(min_value=Fraction(1, 4), max_value=3, max_denominator=4)
tans = st.fractions(min_value=Fraction(-2), max_value=2, max_denominator=3)


@st.composite
def grasps(draw):
    """A random planar hand: 1-2 fingers of 1-3 revolute phalanges, contacts, unidirectional elements."""
    nf = draw(st.integers(1, 2))
    fingers, contacts, members, links, unis, conf = [], [], [], [], [], {}
    for k in range(nf):
        n = draw(st.integers(1, 3))
        f = Finger.planar_revolute(f"f{k}", [draw(rationals) for _ in range(n)],
                                   base_position=(draw(tans), draw(tans), 0))
        fingers.append(f)
        for i, j in enumerate(f.joints):
            conf[j.name] = Angle.from_tan_half(draw(tans))
            if draw(st.booleans()):
                k_i = f.lengths[i] * draw(st.fractions(min_value=0, max_value=1, max_denominator=4))  # 0 <= k <= l
                contacts.append(Contact(f"c{k}{i}", f.name, i + 1, k_i,
                                        normal=(draw(tans), draw(st.sampled_from([1, -1])), 0)))
        if draw(st.booleans()):  # a differential finger input with a unidirectional mechanism (eq. 27)
            a = f"a{k}"
            members.append(Member(a, "member"))
            for j in f.joints:
                links.append(Link(a, j.name, draw(rationals), "tendon"))
            unis.append(Unidirectional(f"u{a}", a, draw(st.sampled_from([1, -1]))))
        for j in f.joints:  # unidirectional elements behind single phalanges
            if draw(st.integers(0, 3)) == 0:
                unis.append(Unidirectional(f"u{j.name}", j.name, draw(st.sampled_from([1, -1]))))
    if not contacts or draw(st.booleans()):
        contacts.append(Contact("palm", point=(draw(tans), 0, 0), normal=(draw(tans), 1, 0)))
    motions = draw(st.sampled_from([("u_x",), ("u_x", "u_y"), ("u_x", "u_y", "psi_z")]))
    return fingers, contacts, members, links, unis, conf, motions


def _build(fingers, contacts, members, links, unis, motions):
    t = Transmission(tuple(members), tuple(links), (), tuple(unis))
    return Grasp(GraspedObject(motions), Hand(tuple(fingers), t), tuple(contacts))


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(grasps())
def test_too_few_constraints_is_never_form_closed(data):
    """Eq. 51: n_k < g + 1 implies not form-closed, for every model."""
    fingers, contacts, members, links, unis, conf, motions = data
    gm = constraint_matrix(_build(fingers, contacts, members, links, unis, motions))
    M = gm.rational_at(conf)
    assert M is not None
    verdict = certify(M).verdict.value
    if gm.n_k < gm.g + 1:
        assert verdict != "form-closed"


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(grasps(), st.data())
def test_removing_a_unidirectional_mechanism_never_creates_form_closure(data, pick):
    fingers, contacts, members, links, unis, conf, motions = data
    if not unis:
        unis = [Unidirectional("u_extra", fingers[0].joints[0].name, 1)]
    full = constraint_matrix(_build(fingers, contacts, members, links, unis, motions))
    i = pick.draw(st.integers(0, len(unis) - 1))
    fewer = constraint_matrix(_build(fingers, contacts, members, links, unis[:i] + unis[i + 1:], motions))
    before = certify(full.rational_at(conf)).verdict.value
    after = certify(fewer.rational_at(conf)).verdict.value
    if before != "form-closed":
        assert after != "form-closed"
    assert fewer.n_k == full.n_k - 1


def test_a_form_closed_random_like_model_exists():
    """The properties above are not vacuous: the generator's shapes can be form-closed (Fig. 3c-like)."""
    from symclosure.model import Joint
    jaws = [Finger("j1", (Joint("x_1", "prismatic"),), (0,)), Finger("j2", (Joint("x_2", "prismatic"),), (0,))]
    cs = [Contact("a", "j1", 1, 0, normal=(1, 0, 0)), Contact("b", "j2", 1, 0, normal=(-1, 0, 0))]
    unis = [Unidirectional("w1", "x_1", 1), Unidirectional("w2", "x_2", -1)]
    g = _build(jaws, cs, [], [], unis, ("u_x",))
    assert certify(constraint_matrix(g).rational_at({})).verdict.value == "form-closed"
    g = _build(jaws, cs, [], [], unis[:1], ("u_x",))
    assert certify(constraint_matrix(g).rational_at({})).verdict.value != "form-closed"
