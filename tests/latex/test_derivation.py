"""LaTeX derivations (issue 5): the printer, the documents, their compilation, staleness and the paper's forms."""

import argparse
import shutil
import subprocess
from pathlib import Path

import pytest
import sympy

from symclosure.latex import comparisons
from symclosure.latex.printer import TIME
from symclosure.latex import document as lx
from symclosure.cli import derive as derive_cli
from symclosure.errors import InputError
from symclosure.latex import SymclosureLatexPrinter, derivation_document, latex, velocity, write_derivation
from symclosure.model import fourbar, tendon
from symclosure.model.modelfile import load
from tests.latex.test_order2_section import overfull

DERIVATIONS = Path(__file__).resolve().parents[2] / "derivations"
#: Fig. 3d with its contacts placed by hand (the model before contacts came from geometry): the cable's
#: singular and out-of-domain configurations, which geometric contacts cannot even reach.
EXPLICIT_FIG3D = Path(__file__).resolve().parent / "data" / "fig3d_explicit_contacts.toml"
MODELS = sorted(p.stem for p in DERIVATIONS.glob("*.toml") if p.name != comparisons.COMPARISONS_FILE.name)
FAST = ["fig2b", "fig3c", "fig3d", "fig4"]  # fragments compiled (every full document is compiled below)

# The paper's printed matrices, typed from the paper.
EQ41 = sympy.Matrix([[1, -1, 0], [-1, 0, 1], [0, 1, 0], [0, 0, -1]])
EQ47 = sympy.Matrix([[1, -1, 0], [-1, 0, 1], [0, 1, -1]])
R3 = sympy.sqrt(3)
EQ55 = sympy.Matrix([[0, 1, 0], [-R3 / 2, -sympy.Rational(1, 2), 0], [R3 / 2, -sympy.Rational(1, 2), 0]])
T0, T1, T2 = sympy.symbols("theta_0 theta_1 theta_2", real=True)
EQ56 = sympy.Matrix([[1, -1, 0], [-1, 0, 1],
                     [0, sympy.sin(T2 - T0) / sympy.sin(T1 + T2), -sympy.sin(T1 + T0) / sympy.sin(T1 + T2)]])

DEBIAN = "texlive-latex-base texlive-latex-recommended"


def model(name):
    return load(DERIVATIONS / f"{name}.toml")


def pdflatex(tmp_path: Path, name: str, text: str, extra: dict | None = None) -> subprocess.CompletedProcess:
    exe = shutil.which("pdflatex")
    if exe is None:
        pytest.fail(f"pdflatex is missing: install the Debian packages {DEBIAN} (scripts/setup.sh does)")
    (tmp_path / f"{name}.tex").write_text(text, encoding="utf-8")
    for fname, body in (extra or {}).items():
        (tmp_path / fname).write_text(body, encoding="utf-8")
    done = subprocess.run([exe, "-halt-on-error", "-interaction=nonstopmode", "-no-shell-escape", f"{name}.tex"],
                          cwd=tmp_path, capture_output=True, text=True, timeout=120, stdin=subprocess.DEVNULL)
    return done


def _errors(done) -> str:
    return "\n".join(line for line in done.stdout.splitlines() if line.startswith("!")) or done.stdout[-2000:]


# --------------------------------------------------------------------------- the printer


def test_symbol_names_read_like_the_paper():
    assert latex(sympy.Symbol("theta_1_2")) == r"\theta_{1,2}"
    assert latex(sympy.Symbol("u_x")) == r"u_{x}"
    assert latex(sympy.Symbol("psi_z")) == r"\psi_{z}"
    assert latex(sympy.Symbol("k_1_f1")) == r"k_{1,\mathrm{f1}}"
    assert latex(sympy.Symbol("jaw")) == r"\mathrm{jaw}"


def test_velocities_are_dotted():
    assert latex(velocity("theta_2_1")) == r"\dot{\theta}_{2,1}"
    assert latex(velocity("u_x")) == r"\dot{u}_{x}"
    assert latex(sympy.Derivative(sympy.Function("x_1")(TIME), (TIME, 2))) == r"\ddot{x}_{1}"
    assert latex(sympy.Function("x_1")(TIME)) == r"x_{1}"


def test_matrices_are_bmatrix_and_bold():
    assert latex(sympy.Matrix([[1, 0], [0, -1]])) == r"\begin{bmatrix}1 & 0 \\ 0 & -1\end{bmatrix}"
    assert latex(sympy.ImmutableMatrix([[sympy.Rational(5, 8)]])) == r"\begin{bmatrix}\frac{5}{8}\end{bmatrix}"
    wide = latex(sympy.ones(1, 12))
    assert wide.startswith(r"\left[\begin{array}{cccccccccccc}") and wide.endswith(r"\end{array}\right]")
    assert latex(sympy.MatrixSymbol("K", 3, 9)) == r"\boldsymbol{K}"


def test_symbol_names_override_and_printer_class():
    x = sympy.Symbol("x")
    assert latex(x + 1, symbol_names={x: r"\chi"}) == r"\chi + 1"
    from sympy.printing.latex import LatexPrinter

    assert issubclass(SymclosureLatexPrinter, LatexPrinter)
    assert latex(sympy.pi / 2) == r"\frac{\pi}{2}"


# --------------------------------------------------------------------------- documents: stale, compile


@pytest.mark.slow
@pytest.mark.parametrize("name", MODELS)
def test_checked_in_derivation_is_not_stale(name):
    tex = DERIVATIONS / f"{name}.tex"
    assert tex.is_file(), f"{tex.name} is missing: run  python -m symclosure.latex --regenerate"
    fresh = derivation_document(DERIVATIONS / f"{name}.toml")
    assert tex.read_text(encoding="utf-8") == fresh, (
        f"derivations/{name}.tex is stale: run  python -m symclosure.latex --regenerate")


@pytest.mark.slow
@pytest.mark.parametrize("name", MODELS)
def test_checked_in_derivation_compiles(tmp_path, name):
    text = (DERIVATIONS / f"{name}.tex").read_text(encoding="utf-8")
    done = pdflatex(tmp_path, name, text)
    assert done.returncode == 0, f"pdflatex failed on derivations/{name}.tex:\n{_errors(done)}"
    assert (tmp_path / f"{name}.pdf").stat().st_size > 0
    wide = overfull((tmp_path / f"{name}.log").read_text(encoding="utf-8", errors="replace"))
    assert wide == [], f"derivations/{name}.tex has lines wider than the text block: {wide}"


@pytest.mark.parametrize("name", FAST)
def test_fragment_inputs_into_a_minimal_document(tmp_path, name):
    frag = derivation_document(DERIVATIONS / f"{name}.toml", fragment=True)
    assert r"\documentclass" not in frag and r"\begin{document}" not in frag and r"\section" not in frag
    main = ("\\documentclass{article}\n\\usepackage{amsmath}\n\\begin{document}\n"
            "\\input{derivation}\n\\end{document}\n")
    done = pdflatex(tmp_path, "paper", main, {"derivation.tex": frag})
    assert done.returncode == 0, f"pdflatex failed on the fragment of {name}:\n{_errors(done)}"


def test_documents_are_deterministic_and_carry_no_absolute_path():
    a = derivation_document(DERIVATIONS / "fig3d.toml")
    b = derivation_document(str(DERIVATIONS / "fig3d.toml"))
    assert a == b
    assert str(DERIVATIONS) not in a and "/work" not in a


def test_equations_carry_the_papers_numbers():
    text = derivation_document(DERIVATIONS / "fig4.toml")
    for tag in ("12", "18", "23", "26", "32", "34", "35", "36"):
        assert "\\tag{" + tag + "}" in text, tag
    text = derivation_document(DERIVATIONS / "fig3d.toml")
    for tag in ("11", "26", "34", "38", "47", "56"):
        assert "\\tag{" + tag + "}" in text, tag


def test_undetermined_document_shows_the_free_motion():
    text = derivation_document(DERIVATIONS / "fig3d.toml")
    assert r"\dot{u}_{x} = \dot{x}_{1} = \dot{x}_{2}" in text
    assert r"\textbf{undetermined}" in text
    assert r"\textbf{form-closed}" in derivation_document(DERIVATIONS / "fig3c.toml")


def test_at_overrides_the_configuration():
    text = derivation_document(DERIVATIONS / "fig3d.toml", {"u_x": "1/2", "x_1": "-1/2", "x_2": "3/2"})
    assert r"x_{1} &= - \frac{1}{2}" in text
    assert "\\sqrt{" in text.split("At the configuration:")[1]  # eq. 56 off centre: irrational entries


# --------------------------------------------------------------------------- the paper's printed forms (item 5)


def test_eq41_fig3c_symbolic_and_at_the_configuration():
    m = model("fig3c")
    assert m.matrix.matrix == EQ41  # the rendered symbolic M
    assert m.matrix.at(m.configuration) == EQ41
    assert "is eq. 41 exactly" in derivation_document(DERIVATIONS / "fig3c.toml")


def test_eq47_fig3d_centred_up_to_a_positive_row_factor():
    m = model("fig3d")
    M = m.matrix.at(m.configuration)
    assert M[:2, :] == EQ47[:2, :]
    assert M.row(2) == sympy.Rational(5, 8) * EQ47.row(2)  # 1/(2 cos theta_1), cos theta_1 = 4/5
    text = derivation_document(DERIVATIONS / "fig3d.toml")
    assert "eq. 47 with its third row scaled by" in text and r"\frac{5}{8} > 0" in text


def test_eq47_fig3b_same_cone_remark():
    text = derivation_document(DERIVATIONS / "fig3b.toml")
    assert "is the same as eq. 47's and so is the verdict (undetermined)" in text


def _fig3d_radicals():
    """fig3d.toml's geometry with its two square roots as symbols S and L_0 (and their squares)."""
    x1, x2 = sympy.symbols("x_1 x_2", real=True)
    S, L0 = sympy.symbols("S L_0", positive=True)
    l1, l2 = 6 + x1, 6 - x2
    ax = (l1**2 - l2**2) / 12
    RS = sympy.expand(l1**2 - (ax + 3) ** 2)  # S = sqrt(RS): the knot's depth below the pulleys
    ay = 4 - S
    RL = sympy.expand(ax**2 + (ay + 5) ** 2)  # L_0 = sqrt(RL) = |A O_0|
    sines = {sympy.sin(T1): (ax + 3) / l1, sympy.cos(T1): (4 - ay) / l1,
             sympy.sin(T2): (3 - ax) / l2, sympy.cos(T2): (4 - ay) / l2,
             sympy.sin(T0): ax / L0, sympy.cos(T0): (ay + 5) / L0}
    return S, L0, RS, RL, sines


def test_eq56_symbolic_in_the_cable_angles():
    """The derived row of K equals eq. 56's third row, symbolically in x_1, x_2 (both radicals eliminated)."""
    S, L0, RS, RL, sines = _fig3d_radicals()

    def radicals(p):
        k = p.exp * 2
        if sympy.expand(p.base - RS) == 0:
            return S**k
        if sympy.expand(p.base - RL) == 0:
            return L0**k
        raise AssertionError(f"unexpected radical {p}")

    K = model("fig3d").matrix.K  # the rendered symbolic K (eq. 26)
    derived = [e.replace(lambda a: a.is_Pow and a.exp.is_Rational and a.exp.q == 2, radicals) for e in K.row(0)]
    printed = [sympy.expand_trig(e).xreplace(sines) for e in EQ56.row(2)[1:]]
    for a, b in zip(derived, printed):
        num = sympy.expand(sympy.numer(sympy.together(a - b)))
        r = sympy.rem(num, S**2 - RS, S)
        r = sympy.rem(sympy.expand(r), L0**2 - RL, L0)
        r = sympy.rem(sympy.expand(r), S**2 - RS, S)
        assert sympy.expand(r) == 0
    # and the form the document prints is eq. 56 as typed here
    assert (comparisons.printed_matrix(comparisons.comparisons_for("fig3d.toml")[0], display=True).doit() - EQ56).applyfunc(sympy.simplify) == sympy.zeros(3, 3)
    text = derivation_document(DERIVATIONS / "fig3d.toml")
    assert "exactly eq. 56's third row" in text and "needs a convention" in text


def test_eq55_fig2b_three_concurrent_contacts():
    m = model("fig2b")
    assert m.matrix.P == EQ55  # symbolic P, the rendered one
    M = m.matrix.at(m.configuration)
    assert M[:3, :3] == EQ55
    text = derivation_document(DERIVATIONS / "fig2b.toml")
    assert "eq. 55 exactly" in text and r"\frac{\sqrt{3}}{2}" in text
    assert r"\dot{\psi}_{z}\ \text{free}" in text


def _finger_columns(m, finger):
    joints = [j.name for j in next(f for f in m.grasp.hand.fingers if f.name == finger).joints]
    return [m.matrix.columns.index(j) - m.grasp.object.d for j in joints]


def test_eq32_tendon_ratios_and_eq30_first_entry_fig4():
    m = model("fig4")
    drive = m.grasp.hand.transmission.drives[0]
    r = drive.model.radii
    X = [-sympy.prod(r[2 * i + 1] / r[2 * i] for i in range(n)) for n in (1, 2)]  # eq. 32, typed
    c = tendon.actuation_row(drive.model)
    assert [-x for x in c] == X
    K = m.matrix.K
    row = K.row(0).extract([0], _finger_columns(m, drive.finger))
    assert list(row) == [-x for x in X]  # [-X_1, -X_2]
    assert row[0] != 2 - X[0]  # eq. 30's printed first entry
    text = derivation_document(DERIVATIONS / "fig4.toml")
    assert "equal eq. 32 as printed" in text and "Eq. 30 prints" in text


@pytest.mark.slow
def test_eq31_four_bar_ratios_and_eq30_first_entry_sarah():
    m = model("sarah_like")
    vals = m.matrix.values(m.configuration)
    drive = m.grasp.hand.transmission.drives[0]
    finger = next(f for f in m.grasp.hand.fingers if f.name == drive.finger)
    at = fourbar.drive_values(drive, finger, vals)
    h = fourbar.h_distances(drive.model, at)
    l = drive.model.lengths
    X = [sympy.Integer(-1)] + [-sympy.prod(h[i - 2] / (h[i - 2] + l[i - 2]) for i in range(2, n + 1))
                               for n in (2, 3)]  # eq. 31, typed
    X = [sympy.nsimplify(x) for x in X]
    M = m.matrix.at(m.configuration)
    krow = m.matrix.rows.index("unidirectional lead screw 1")
    cols = [m.grasp.object.d + j for j in _finger_columns(m, drive.finger)]
    row = [M[krow, j] for j in cols]
    assert row == [-x for x in X]  # K = [-X_1, -X_2, -X_3] (derived), X_1 = -1
    assert row[0] == 1 and 2 - X[0] == 3  # eq. 30 as printed gives 3
    assert "Eq. 30 prints the row of finger 1" in derivation_document(DERIVATIONS / "sarah_like.toml")


# --------------------------------------------------------------------------- bad input (item 6)


def test_a_model_that_does_not_load(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[object]\nmotions = \"planer\"\n", encoding="utf-8")
    out = tmp_path / "out.tex"
    with pytest.raises(InputError, match="bad.toml"):
        write_derivation(out, bad)
    with pytest.raises(InputError, match="no such file"):
        write_derivation(out, tmp_path / "missing.toml")
    assert not out.exists() and list(tmp_path.iterdir()) == [bad]


def test_configuration_outside_the_domain_leaves_the_old_file(tmp_path):
    out = tmp_path / "fig3d.tex"
    out.write_text("old", encoding="utf-8")
    with pytest.raises(InputError, match=r"fig3d_explicit_contacts.toml: configuration: outside the model's domain, M\[2, 1\]"):
        write_derivation(out, EXPLICIT_FIG3D, {"x_1": "-1", "x_2": "-6"})
    assert out.read_text(encoding="utf-8") == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fig3d.tex"]  # no temporary file left


def test_singular_configuration(tmp_path):
    out = tmp_path / "s.tex"
    with pytest.raises(InputError, match="fig3d_explicit_contacts.toml: configuration: singular"):
        write_derivation(out, EXPLICIT_FIG3D, {"x_1": "-9", "x_2": "9"})
    assert not out.exists()


def test_unknown_coordinate_and_missing_directory(tmp_path):
    with pytest.raises(InputError, match="unknown coordinate 'theta_9'"):
        derivation_document(DERIVATIONS / "fig3c.toml", {"theta_9": "1"})
    with pytest.raises(InputError, match="does not exist"):
        write_derivation(tmp_path / "no" / "x.tex", DERIVATIONS / "fig3c.toml")


def _parser():
    p = argparse.ArgumentParser()
    derive_cli.add_arguments(p)
    return p


def test_derive_command_writes_the_document_and_the_fragment(tmp_path, capsys):
    out = tmp_path / "fig3c.tex"
    args = _parser().parse_args([str(DERIVATIONS / "fig3c.toml"), "-o", str(out)])
    assert lx.derive_command(args) == 0
    assert out.read_text(encoding="utf-8") == (DERIVATIONS / "fig3c.tex").read_text(encoding="utf-8")
    frag = tmp_path / "frag.tex"
    args = _parser().parse_args([str(DERIVATIONS / "fig3d.toml"), "--at", "x_1=-1,x_2=1", "--fragment", "-o",
                                 str(frag)])
    assert lx.derive_command(args) == 0
    assert frag.read_text(encoding="utf-8").startswith("% Derivation of fig3d.toml")
    assert "wrote" in capsys.readouterr().out


def test_derive_command_bad_at(tmp_path):
    args = _parser().parse_args([str(DERIVATIONS / "fig3c.toml"), "--at", "x_1", "-o", str(tmp_path / "o.tex")])
    with pytest.raises(InputError, match="expected name=value"):
        lx.derive_command(args)
    assert not (tmp_path / "o.tex").exists()


def test_output_is_required():
    with pytest.raises(SystemExit):
        _parser().parse_args([str(DERIVATIONS / "fig3c.toml")])


def test_a_transcendental_configuration_is_derived_without_comparing_to_the_paper(tmp_path):
    # Exact comparison with eq. 56 needs algebraic values; the document says so instead of hanging.
    from symclosure.cli import main

    out = tmp_path / "fig3d_cos1.tex"
    assert main(["derive", str(DERIVATIONS / "fig3d.toml"), "--at", "u_x=cos(1)-1,x_1=cos(1)-2,x_2=cos(1)", "-o",
                 str(out)]) == 0
    assert "not compared with eq. 56" in out.read_text(encoding="utf-8")
