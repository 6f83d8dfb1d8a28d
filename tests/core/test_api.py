"""The Python-first API (issue 14, item 8): certify a grasp object, rationalise floats on request, display results."""

from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

from symclosure import FloatInputError, InputError, certify
from symclosure.core.certificate import Undecided, Verdict
from symclosure.model import Contact, Finger, Grasp, GraspedObject, Hand, Joint, Link, Member, Transmission
from symclosure.model import Unidirectional, constraint_matrix
from symclosure.model.modelfile import load
from symclosure.verify.rational import check_report

ROOT = Path(__file__).resolve().parents[2]


def fig3c_grasp(ratio=40) -> Grasp:
    """Fig. 3c built in Python: two prismatic jaws, a geared differential, a worm drive on each (eq. 39-41)."""
    jaws = (Finger("jaw1", (Joint("x_1", "prismatic"),), (0,)), Finger("jaw2", (Joint("x_2", "prismatic"),), (0,)))
    t = Transmission(
        members=(Member("m"), Member("s1", "member"), Member("s2", "member")),
        links=(Link("m", "s1", "-1/2", "differential"), Link("m", "s2", "1/2", "differential"),
               Link("s1", "x_1", ratio, "worm"), Link("s2", "x_2", ratio, "worm")),
        unidirectional=(Unidirectional("worm1", "x_1", 1), Unidirectional("worm2", "x_2", -1)))
    contacts = (Contact("c1", "jaw1", 1, 0, normal=(1, 0, 0)), Contact("c2", "jaw2", 1, 0, normal=(-1, 0, 0)))
    return Grasp(GraspedObject(("u_x",)), Hand(jaws, t), contacts, name="fig3c")


# -- certify(grasp, at=...) ----------------------------------------------------------------
def test_a_grasp_object_is_certified_with_its_own_names():
    r = certify(fig3c_grasp())
    assert r.verdict is Verdict.FORM_CLOSED
    assert r.matrix == tuple(tuple(Fraction(x) for x in row) for row in [[1, -1, 0], [-1, 0, 1], [0, 1, 0], [0, 0, -1]])
    assert r.columns == ("u_x", "x_1", "x_2")
    assert r.rows[0] == "contact c1 (jaw1, phalanx 1)" and r.rows[2] == "unidirectional worm1"
    assert r.rationalized is None and r.notes == ()
    same = certify([[1, -1, 0], [-1, 0, 1], [0, 1, 0], [0, 0, -1]])
    assert (same.verdict, same.certificate) == (r.verdict, r.certificate)


def test_a_grasp_matrix_is_derived_once_and_certified_at_many_configurations():
    gm = load(ROOT / "derivations" / "fig3d.toml").matrix
    centred = certify(gm, at={"u_x": 0, "x_1": -1, "x_2": 1})
    moved = certify(gm, at={"u_x": "1/2", "x_1": "-1/2", "x_2": "3/2"})
    assert centred.verdict is Verdict.UNDETERMINED and moved.verdict is Verdict.NOT_FORM_CLOSED


def test_a_model_starts_from_its_file_configuration_and_at_updates_it():
    model = load(ROOT / "derivations" / "fig3d.toml")
    assert certify(model).verdict is Verdict.UNDETERMINED  # eq. 47/56: undetermined at first order
    for at in ({"u_x": "1/2", "x_1": "-1/2", "x_2": "3/2"}, ["u_x=1/2,x_1=-1/2", "x_2=3/2"], "u_x=1/2,x_1=-1/2,x_2=3/2"):
        assert certify(model, at=at).verdict is Verdict.NOT_FORM_CLOSED
    with pytest.raises(InputError, match="left does not touch|gap|penetrates|contact left"):
        certify(model, at={"u_x": "1/2"})  # the jaws stay: the left contact is lost (checked exactly)


def test_at_is_refused_for_a_matrix_and_when_malformed():
    with pytest.raises(InputError, match="at= applies to a grasp object"):
        certify([[1], [-1]], at={"x": 1})
    with pytest.raises(InputError, match="expected a mapping of coordinate names"):
        certify(fig3c_grasp(), at=42)
    with pytest.raises(InputError, match="expected name=value"):
        certify(fig3c_grasp(), at=["x_1"])
    with pytest.raises(InputError, match="unknown coordinate 'banana'"):
        certify(load(ROOT / "derivations" / "fig3d.toml").matrix, at={"banana": 1})


# -- floats: refused, or rationalised on request and said so -------------------------------
def test_floats_are_refused_without_rationalize_and_the_error_says_how():
    for M in (np.array([[0.5, -1.0], [-0.5, 1.0]]), [[0.5, -1], [-0.5, 1]], [[np.float32(0.5), 1]]):
        with pytest.raises(FloatInputError, match='rationalize="exact"'):
            certify(M)
    with pytest.raises(FloatInputError, match="rationalize="):
        certify(load(ROOT / "derivations" / "fig3d.toml"), at={"u_x": 0.5, "x_1": -0.5, "x_2": 1.5})


def test_rationalize_exact_takes_the_binary_value_and_the_report_says_so():
    third = 0.1 * 3  # 0.30000000000000004: its binary value is not 3/10
    M = np.array([[1.0, -third], [-1.0, 0.3]])
    r = certify(M, rationalize="exact")
    assert r.matrix[0][1] == -Fraction(third) and r.matrix[1][1] == Fraction(0.3)
    assert Fraction(third) != Fraction(3, 10)
    # the binary values differ by 2^-54: a strictly feasible motion exists, so not form-closed (eq. 36)
    assert r.verdict is Verdict.NOT_FORM_CLOSED
    assert r.rationalized == "rationalize='exact': 4 float entries replaced by their exact binary value"
    report = r.to_json()
    assert report["notes"] == [r.rationalized]
    assert check_report([[str(x) for x in row] for row in r.matrix], report).ok  # the verifier accepts the note


def test_rationalize_n_takes_the_nearest_fraction_of_bounded_denominator():
    third = 0.1 * 3
    r = certify([[1, -third], [-1, 0.3]], rationalize=10)
    assert r.matrix == ((Fraction(1), Fraction(-3, 10)), (Fraction(-1), Fraction(3, 10)))
    assert r.verdict is Verdict.UNDETERMINED  # now the two rows are opposite: m_1 w = 0 on all of C
    assert "2 float entries replaced by the nearest fraction with denominator <= 10" in r.rationalized
    assert r.notes == (r.rationalized,)
    exact = certify([[1, "-3/10"], [-1, "3/10"]], rationalize=10)  # nothing to rationalise: no note
    assert exact.rationalized is None and "notes" not in exact.to_json()


def test_rationalized_configuration_values():
    model = load(ROOT / "derivations" / "fig3d.toml")
    r = certify(model, at={"u_x": 0.5, "x_1": -0.5, "x_2": 1.5}, rationalize="exact")
    assert r.verdict is Verdict.NOT_FORM_CLOSED
    assert r.rationalized == "rationalize='exact': 3 float configuration values replaced by their exact binary value"


@pytest.mark.parametrize("bad", [True, 0, -3, "nearest", 1.5, "EXACT"])
def test_bad_rationalize_values_are_refused(bad):
    with pytest.raises(InputError, match="expected \"exact\""):
        certify([[0.5]], rationalize=bad)


@pytest.mark.parametrize("value", [float("nan"), float("inf"), -float("inf")])
def test_non_finite_floats_are_refused_even_with_rationalize(value):
    with pytest.raises(InputError, match=r"row 0, column 1: .* is not finite"):
        certify([[1, value]], rationalize="exact")


def test_complex_arrays_are_refused():
    with pytest.raises(FloatInputError, match="complex"):
        certify(np.array([[1 + 1j]]), rationalize="exact")


# -- Jupyter display --------------------------------------------------------------------------
def test_html_shows_the_verdict_m_and_the_certificate():
    r = certify(fig3c_grasp())
    html = r._repr_html_()
    assert html.index("form-closed") < html.index("<table")  # the verdict is the headline
    assert "contact c1 (jaw1, phalanx 1)" in html and "u_x" in html
    assert "λ (weights)" in html and "weights λ = (1, 1, 1, 1)" in html and "basis rows 0, 1, 2" in html
    assert html.count("<tr>") == 1 + 4  # the header and the four rows of M


def test_html_of_an_undetermined_grasp_marks_the_equality_rows_and_the_free_cone():
    html = certify([[1, -1, 0], [-1, 0, 1], [0, 1, -1]], columns=["u_x", "x_1", "x_2"])._repr_html_()
    assert "undetermined" in html and "eq. 38" in html
    assert html.count(" †</th>") == 3 and "free cone C: line (1, 1, 1)" in html
    assert "ẇ (motion)" in html


def test_html_escapes_every_name():
    r = certify([[1], [-1]], columns=["<script>alert(1)</script>"], rows=['a "b" & c', "<b>"])
    html = r._repr_html_()
    assert "<script>" not in html and "&lt;script&gt;" in html
    assert "&quot;b&quot; &amp; c" in html and "&lt;b&gt;" in html


def test_latex_escapes_names_and_uses_exact_entries():
    r = certify([["1/2", -1], ["-1/2", 1]], columns=["u_x", "x_1"])
    tex = r._repr_latex_()
    assert tex.startswith("$$") and tex.endswith("$$")
    assert r"\frac{1}{2}" in tex and r"\begin{bmatrix}" in tex and r"\text{undetermined (order 1):}" in tex
    from symclosure.core.display import tex_text

    assert tex_text("50% of $x_1 & {y}^~\\") == r"\text{50\% of \$x\_1 \& \{y\}\^{}\~{}\textbackslash{}}"


def test_huge_entries_and_matrices_are_shortened_not_printed_whole():
    from symclosure.core.display import MAX_ROWS, entry_text

    big = Fraction(10**5000 + 1, 3)
    assert entry_text(big) == "(about 5,000-digit / 1-digit fraction)"
    M = [[1, -1]] + [[-1, 1]] * (MAX_ROWS + 5)
    html = certify(M)._repr_html_()
    assert f"… {len(M) - MAX_ROWS} more rows" in html
    assert r"\vdots" in certify(M)._repr_latex_()


def test_undecided_is_shown_as_no_verdict():
    u = Undecided(reason="a <reason>", needs="exact input", precision=4096, matrix=((Fraction(1),),),
                  columns=("x",), rows=("c",))
    html = u._repr_html_()
    assert "undecided</strong> (no verdict)" in html and "a &lt;reason&gt;" in html
    assert "form-closed" not in html
    assert r"\text{undecided (no verdict): a <reason>}" in u._repr_latex_()


def test_rationalised_input_is_shown_in_the_display():
    r = certify([[0.5, -1], [-0.5, 1]], rationalize="exact")
    assert "note: rationalize=&#x27;exact&#x27;: 2 float entries" in r._repr_html_()


def test_the_derived_matrix_of_a_grasp_equals_the_builder_s_matrix():
    grasp = fig3c_grasp(ratio=7)
    gm = constraint_matrix(grasp)
    r = certify(grasp)
    assert [[Fraction(int(x)) for x in gm.matrix.row(i)] for i in range(gm.matrix.rows)] == [list(x) for x in r.matrix]


def test_sympy_floats_are_rationalised_at_their_own_precision():
    import sympy

    tenth = sympy.Float("0.1", 50)  # 50 digits: its binary value is not the double's
    M = sympy.Matrix([[1, -tenth], [-1, tenth]])
    with pytest.raises(FloatInputError, match="rationalize="):
        certify(M)
    r = certify(M, rationalize="exact")
    assert r.matrix[0][1] == -Fraction(int(sympy.Rational(tenth).p), int(sympy.Rational(tenth).q))
    assert r.matrix[0][1] != -Fraction(0.1) and r.verdict is Verdict.UNDETERMINED
    assert certify(M, rationalize=100).matrix[0][1] == Fraction(-1, 10)
    assert "2 float entries" in r.rationalized
