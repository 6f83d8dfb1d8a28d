"""The order-2 checker's ranks and minors without algebraic elimination (issue 11, item 1 of session 4).

``verify.order2`` used Gaussian elimination with algebraic pivots (divisions, growing ``expand``) for
rank Z, rank M_S and rank M_E, and sympy's Bareiss determinant for the reduced form's minors: a 6 x 6
basis of entries a + b sqrt(p) took 28 s, a 10 x 10 one over 120 s. Now a rank LOWER bound is one
minor proved nonzero by an Arb ball (floats only choose it), an exact rank adds the bordered minors
proved zero by the separation bound (one Schur complement), and a minor's value is proved by balls
and the separation bound. The remaining exact elimination is bounded (MAX_ELIMINATION_NODES).
No timing is asserted: each test asserts the verdict or the refusal message.
"""

import random

import pytest
import sympy
from flint import arb, fmpz_mat

from symclosure.verify import order2
from symclosure.verify.order2 import (_berkowitz, _det_sign, _Fail, _rank, _rank_at_least, _rank_exactly,
                                      check_second_order_report)

S = sympy.sympify
SQ = {p: sympy.sqrt(p) for p in (2, 3, 5)}


def _entry(rng):
    return S(rng.randint(-3, 3)) + rng.randint(0, 2) * SQ[rng.choice([2, 3, 5])]


def _ball_report(Z, reduced, minors, signs, verdict):
    """One constraint phi = -(x0**2 + ... ), weights [1]: M = 0, ker M_S = R^g, the form is -2 I."""
    g = len(Z[0])
    X = [f"x{i}" for i in range(g)]
    return {"verdict": verdict, "order": 2,
            "system": {"variables": X, "at": ["0"] * g,
                       "constraints": [{"name": "c", "phi": "-(" + " + ".join(x + "**2" for x in X) + ")"}]},
            "first_order": None,
            "second_order": {"weights": ["1"], "basis": [[str(x) for x in z] for z in Z],
                             "reduced_form": [[str(x) for x in row] for row in reduced],
                             "minors": [str(x) for x in minors], "minor_signs": signs, "escape": None}}


def _reduced(Z):
    Zs = sympy.Matrix(Z)
    return (-2 * Zs * Zs.T).applyfunc(sympy.expand).tolist()


@pytest.mark.parametrize("g", [6, 10])
def test_the_dense_algebraic_basis_of_the_reproducer_is_decided(g):
    # the reproducer of the brief: a g x g basis of random a + b sqrt(p); the claimed signs are wrong
    rng = random.Random(g)
    Z = [[_entry(rng) for _ in range(g)] for _ in range(g)]
    r = check_second_order_report(_ball_report(Z, _reduced(Z), ["0"] * g, [0] * g, "undetermined"),
                                  first_order=False)
    assert not r.ok
    assert r.problems[0] == f"leading principal minors have signs {[(-1) ** (m + 1) for m in range(g)]}, not {[0] * g}"
    assert any(f"basis Z spans ker M_S (dimension {g}: rank Z = {g}" in c for c in r.checked)


@pytest.mark.parametrize("g", [6, 10])
def test_an_honest_algebraic_basis_verifies_form_closed(g):
    # Z lower triangular (rows z_k), random below the diagonal: the m-th leading minor of -2 Z Z^T is
    # (-2)^m prod_{i < m} Z_ii^2, written unexpanded; every value is proved, not expanded by sympy.
    rng = random.Random(100 + g)
    Z = [[_entry(rng) if j < i else (S(1) + SQ[rng.choice([2, 3, 5])] if j == i else S(0)) for j in range(g)]
         for i in range(g)]
    minors = [sympy.Mul(S(-2) ** m, *[Z[i][i] ** 2 for i in range(m)], evaluate=False) for m in range(1, g + 1)]
    report = _ball_report(Z, _reduced(Z), minors, [(-1) ** m for m in range(1, g + 1)], "form-closed")
    r = check_second_order_report(report, first_order=False)
    assert r.ok, r.problems
    assert "form-closed at order 2: the reduced form is negative definite (Sylvester)" in r.checked
    # one minor's value off by 1: refused, naming it
    report["second_order"]["minors"][g - 1] += " + 1"
    r = check_second_order_report(report, first_order=False)
    assert not r.ok and r.problems[0].startswith(f"minor {g} is not ") and r.problems[0].endswith(
        "it is smaller (proved)"), r.problems


def test_a_dependent_basis_is_refused_not_eliminated():
    rng = random.Random(7)
    Z = [[_entry(rng) for _ in range(8)] for _ in range(8)]
    Z[7] = [a + SQ[2] * b for a, b in zip(Z[0], Z[1])]  # rank 7
    r = check_second_order_report(_ball_report(Z, _reduced(Z), ["0"] * 8, [0] * 8, "undetermined"),
                                  first_order=False)
    assert not r.ok
    assert r.problems[0].startswith("basis: its 8 vectors are not proved independent (cannot prove rank Z >= 8: ")
    assert "MAX_ELIMINATION_NODES = 2,000" in r.problems[0] or r.problems[0].endswith("it is 7)"), r.problems


def _line(weights, unique, phis=("y - x**2", "-y", "y"), basis=(("1", "0"),), reduced="-2"):
    """Variables x, y; the gradients of the constraints are multiples of one row: ker M_S is one line,
    on which the first constraint's -x**2 makes the reduced form negative: form-closed at order 2."""
    return {"verdict": "form-closed", "order": 2,
            "system": {"variables": ["x", "y"], "at": ["0", "0"],
                       "constraints": [{"name": f"c{i}", "phi": p} for i, p in enumerate(phis)]},
            "first_order": {"verdict": "undetermined", "equality_rows": list(range(len(phis)))},
            "second_order": {"weights": list(weights), "weights_unique": unique, "basis": [list(b) for b in basis],
                             "reduced_form": [[reduced]], "minors": [reduced], "minor_signs": [-1], "escape": None}}


def test_a_missing_kernel_vector_is_refused():
    # both constraints (+-x*y) have gradient 0 at w0: M_S = 0, so ker M_S = R^2, not the one vector given
    report = _line(["1", "1"], None, phis=("x*y - x**2", "-x*y"))
    del report["second_order"]["weights_unique"]
    r = check_second_order_report(report, first_order=False)
    assert not r.ok
    assert r.problems[0].startswith("basis has 1 vectors, but ker M_S is not proved to have dimension <= 1 "
                                    "(cannot prove rank M_S >= 1: "), r.problems


@pytest.mark.parametrize("phis, weights, basis, reduced", [
    (("y - x**2", "-y", "y"), ["1", "1", "0"], ("1", "0"), "-2"),
    # algebraic rows of rank 1: the bordered 2 x 2 minors are zeros proved by the separation bound
    (("x + sqrt(2)*y - x**2", "-(sqrt(2)*x + 2*y)", "sqrt(3)*x + sqrt(6)*y"), ["sqrt(2)", "1", "0"],
     ("sqrt(2)", "-1"), "-4*sqrt(2)"),
])
def test_weights_unique_false_is_proved_by_the_exact_rank(phis, weights, basis, reduced):
    r = check_second_order_report(_line(weights, False, phis, (basis,), reduced), first_order=False)
    assert r.ok, r.problems
    assert "weights_unique = false: the left kernel of M_E has dimension 2" in r.checked
    r = check_second_order_report(_line(weights, True, phis, (basis,), reduced), first_order=False)
    assert not r.ok
    assert r.problems[0].startswith("weights_unique is true, but {mu : mu^T M_E = 0} is not proved to have "
                                    "dimension <= 1 (cannot prove rank M_E >= 2: "), r.problems


def test_weights_unique_true_is_proved_by_a_minor_and_the_weights():
    r = check_second_order_report(_line(["1", "1"], True, ("y - x**2", "-y")), first_order=False)
    assert r.ok, r.problems
    assert "weights_unique = true: the left kernel of M_E has dimension 1" in r.checked
    r = check_second_order_report(_line(["1", "1"], False, ("y - x**2", "-y")), first_order=False)
    assert r.problems == ("weights_unique is false, but {mu : mu^T M_E = 0} has dimension 1",)


# -- the helpers -------------------------------------------------------------------------------------------
@pytest.mark.parametrize("n", range(1, 9))
def test_berkowitz_is_the_exact_determinant_of_integer_matrices(n):
    rng = random.Random(n)
    for singular in (False, True):
        A = [[rng.randint(-5, 5) for _ in range(n)] for _ in range(n)]
        if singular and n > 1:
            A[-1] = [x - 2 * y for x, y in zip(A[0], A[1 % n])]
        d = _berkowitz([[arb(x) for x in row] for row in A])
        assert d.rad() == 0 and d.contains(arb(int(fmpz_mat(A).det())))  # an exact ball: the determinant


def test_det_sign_proves_zero_of_a_singular_algebraic_matrix_and_signs():
    rng = random.Random(3)
    A = [[_entry(rng) for _ in range(6)] for _ in range(5)]
    A.append([a * SQ[3] - b for a, b in zip(A[0], A[2])])  # singular; Arb's own det is Hadamard-wide here
    assert _det_sign(A) == 0
    A[5][0] += S(1) / 10**30
    assert _det_sign(A) in (1, -1)
    assert _det_sign([[SQ[2]]], SQ[2]) == 0 and _det_sign([[SQ[2]]], S(7) / 5) == 1
    # a transcendental zero is not proved by balls (no separation bound): None, never a guess
    one = sympy.sin(1) ** 2 + sympy.cos(1) ** 2
    assert _det_sign([[one, S(1)], [S(1), S(1)]]) is None


def test_rank_bounds():
    two = [[S(1), SQ[2]], [SQ[2], S(2)], [SQ[3], sympy.sqrt(6)]]
    assert _rank_exactly(two, "A") == 1
    _rank_at_least(two, 1, "A")
    with pytest.raises(_Fail, match=r"^cannot prove A >= 2: it is 1$"):
        _rank_at_least(two, 2, "A")
    with pytest.raises(_Fail, match=r"^cannot prove A >= 3: the matrix is 3 x 2$"):
        _rank_at_least(two, 3, "A")
    rng = random.Random(11)
    A = [[_entry(rng) for _ in range(9)] for _ in range(6)]
    A += [[a + SQ[5] * b for a, b in zip(A[k], A[k + 1])] for k in range(3)]  # 9 x 9 of rank 6
    assert _rank_exactly(A, "A") == 6
    # transcendental rows: no separation bound, so the bounded exact elimination decides
    s1, c1 = sympy.sin(1), sympy.cos(1)
    assert _rank_exactly([[s1, c1], [2 * s1, 2 * c1]], "A") == 1
    assert _rank_exactly([[s1, c1], [c1, s1]], "A") == 2


def test_the_exact_elimination_is_bounded(monkeypatch):
    rng = random.Random(5)
    Z = [[_entry(rng) for _ in range(6)] for _ in range(6)]
    with pytest.raises(_Fail, match=r"^rank Z: the exact elimination passes MAX_ELIMINATION_NODES = 2,000 "
                                    r"expression nodes; the rank is not proved$"):
        _rank(Z, "rank Z")
    monkeypatch.setattr(order2, "MAX_ELIMINATION_NODES", 10**9)
    assert _rank([[S(1), SQ[2]], [SQ[2], S(2)]], "A") == 1


def test_a_transcendental_zero_minor_falls_back_to_the_exact_determinant_within_its_limit():
    zero = sympy.sin(1) ** 2 + sympy.cos(1) ** 2 - 1
    assert order2._minor([[zero]], 1, 0) == 0  # sympy's determinant and exact cancellation
    big = [[zero if i == j else S(0) for j in range(5)] for i in range(5)]
    with pytest.raises(_Fail, match=r"^minor 5: .* beyond MAX_EXACT_MINOR = 4$"):
        order2._minor(big, 5, 0)


def test_inertia_by_jacobi_and_by_descartes():
    checked = []
    order2._inertia({"positive": 1, "zero": 0, "negative": 2}, [[S(-1), 0, 0], [0, S(2), 0], [0, 0, S(-3)]],
                    [-1, -1, 1], checked)
    assert checked[-1].endswith("(Jacobi)")
    order2._inertia({"positive": 1, "zero": 1, "negative": 0}, [[S(0), 0], [0, S(2)]], [0, 0], checked)
    assert checked[-1] == "inertia of the reduced form: 1 positive, 1 zero, 0 negative (Descartes)"
    with pytest.raises(_Fail, match="but the reduced form has 1 positive, 0 zero and 2 negative"):
        order2._inertia({"positive": 0, "zero": 0, "negative": 3}, [[S(-1), 0, 0], [0, S(2), 0], [0, 0, S(-3)]],
                        [-1, -1, 1], [])
