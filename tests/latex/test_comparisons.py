"""The paper comparisons as data (derivations/paper_comparisons.toml) and their three-valued exact decisions."""

import os
import stat

import pytest
import sympy

from symclosure.errors import InputError, SignUndecidable
from symclosure.latex import comparisons, derivation_document, write_derivation
from symclosure.latex.comparisons import COMPARISONS_FILE, DERIVATIONS, all_same, row_factor, same

UNDECIDABLE = sympy.sympify("sin(2) - 2*sin(1)*cos(1)")  # 0, but not by a cancellation the oracle knows


def test_every_comparison_names_a_model_and_a_kind():
    comps = comparisons.load_comparisons()
    assert [(c.model, c.equation, c.how) for c in comps] == [
        ("fig3c.toml", "41", "exact"), ("fig3b.toml", "47", "same-cone"), ("fig3d.toml", "56", "named-angles"),
        ("fig3d.toml", "47", "row-factor"), ("fig2b.toml", "55", "exact")]
    for c in comps:
        assert (DERIVATIONS / c.model).is_file(), c.model
        assert c.text("agrees") and c.text("undecided"), c.model


def test_the_printed_matrices_are_the_papers():
    by = {(c.model, c.equation): comparisons.printed_matrix(c) for c in comparisons.load_comparisons()}
    assert by[("fig3c.toml", "41")] == sympy.Matrix([[1, -1, 0], [-1, 0, 1], [0, 1, 0], [0, 0, -1]])
    assert by[("fig3b.toml", "47")] == by[("fig3d.toml", "47")] == sympy.Matrix([[1, -1, 0], [-1, 0, 1], [0, 1, -1]])
    h = sympy.Rational(1, 2)
    assert by[("fig2b.toml", "55")] == sympy.Matrix([[0, 1, 0], [-sympy.sqrt(3) * h, -h, 0], [sympy.sqrt(3) * h, -h, 0]])


def test_same_is_three_valued():
    assert same(sympy.sqrt(2) ** 2, 2) is True
    assert same(sympy.sqrt(3) / 2, sympy.cos(sympy.pi / 6)) is True
    assert same(sympy.sqrt(2), sympy.Rational(1414, 1000)) is False
    assert same(UNDECIDABLE, 0) is None  # SignUndecidable: "cannot say", never "different"
    x = sympy.Symbol("x", real=True)
    assert same(sympy.sin(x) ** 2 + sympy.cos(x) ** 2, 1) is True
    assert same(x / (x + 1), 1) is False
    assert all_same([(1, 1), (UNDECIDABLE, 0)]) is None
    assert all_same([(1, 2), (UNDECIDABLE, 0)]) is False


def test_row_factor():
    a = sympy.Matrix([[0, sympy.Rational(5, 8), -sympy.Rational(5, 8)]])
    b = sympy.Matrix([[0, 1, -1]])
    assert row_factor(a, b) == (sympy.Rational(5, 8), True)
    assert row_factor(-a, b) == (None, False)
    assert row_factor(sympy.Matrix([[0, 1, 1]]), b) == (None, False)


def test_an_undecidable_comparison_says_so(monkeypatch):
    def undecidable(x, where=""):
        raise SignUndecidable(f"{x}: cannot say")

    monkeypatch.setattr(comparisons, "sign", undecidable)
    text = derivation_document(DERIVATIONS / "fig3c.toml")
    assert "Whether the derived $\\boldsymbol{M}$ is eq. 41 could not be decided exactly." in text
    assert "is not eq. 41" not in text


def test_a_malformed_comparisons_file_is_one_line(tmp_path):
    bad = tmp_path / "c.toml"
    bad.write_text('[[comparison]]\nmodel = "m.toml"\nequation = "1"\nsymbol = "M"\nhow = "close enough"\n'
                   'agrees = "a"\nundecided = "u"\nmatrix = [["1"]]\n')
    with pytest.raises(InputError, match=r"c\.toml: comparison #1, field 'how': expected one of \['exact'"):
        comparisons.load_comparisons(bad)
    bad.write_text('[[comparison]]\nmodel = "m.toml"\nequation = "1"\nsymbol = "M"\nhow = "exact"\n'
                   'agrees = "a"\nundecided = "u"\nmatrix = [["__import__(1)"]]\n')
    with pytest.raises(InputError, match=r"c\.toml: comparison #1: eq\. 1, entry \(1, 1\)"):
        comparisons.load_comparisons(bad)
    bad.write_text("x = 1\n")
    with pytest.raises(InputError, match=r"c\.toml: expected only \[\[comparison\]\] tables"):
        comparisons.load_comparisons(bad)
    assert COMPARISONS_FILE.name == "paper_comparisons.toml"


def test_write_derivation_honours_the_umask(tmp_path):
    old = os.umask(0o022)
    try:
        out = write_derivation(tmp_path / "d.tex", DERIVATIONS / "fig3c.toml", fragment=True)
    finally:
        os.umask(old)
    assert stat.S_IMODE(out.stat().st_mode) == 0o644
    assert not [p for p in tmp_path.iterdir() if p.name != "d.tex"]  # no temporary file left
