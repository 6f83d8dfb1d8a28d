"""The derivation's order-2 section (issue 12) and long entries broken to fit the page (issue 14)."""

from __future__ import annotations

import re
import shutil
import subprocess

import pytest
import sympy

from symclosure.latex import layout
from symclosure.latex.document import DERIVATIONS, derivation_document
from symclosure.latex.printer import latex
from symclosure.model.modelfile import load
from symclosure.order2.from_model import system_from_model
from symclosure.order2.second_order import certify_second_order

#: Overfull boxes up to this many pt are TeX's rounding of a justified line, not an entry off the page.
OVERFULL_PT = 2.0


def _order2_verdict(name: str) -> str:
    """The order-2 verdict of ``certify derivations/NAME.toml``, computed by the order-2 API (not by latex/)."""
    m = load(DERIVATIONS / f"{name}.toml")
    return certify_second_order(system_from_model(m, m.configuration)).verdict.value


def overfull(log: str) -> list[str]:
    """The log's overfull boxes wider than OVERFULL_PT."""
    return [m.group(0) for m in re.finditer(r"Overfull \\hbox \((\d+(?:\.\d+)?)pt too wide\)[^\n]*", log)
            if float(m.group(1)) > OVERFULL_PT]


def compile_text(tmp_path, name: str, text: str) -> str:
    exe = shutil.which("pdflatex")
    if exe is None:
        pytest.fail("pdflatex is missing: install texlive-latex-base and texlive-latex-recommended")
    (tmp_path / f"{name}.tex").write_text(text, encoding="utf-8")
    done = subprocess.run([exe, "-halt-on-error", "-interaction=nonstopmode", "-no-shell-escape", f"{name}.tex"],
                          cwd=tmp_path, capture_output=True, text=True, timeout=120, stdin=subprocess.DEVNULL)
    assert done.returncode == 0, done.stdout[-2000:]
    return (tmp_path / f"{name}.log").read_text(encoding="utf-8", errors="replace")


@pytest.mark.slow
@pytest.mark.parametrize("name", ["fig3d", "fig2b_geometry"])
def test_order2_section_states_certifys_verdict_and_compiles_within_the_page(tmp_path, name):
    text = derivation_document(DERIVATIONS / f"{name}.toml")
    assert text.count("\\section{Second order (beyond eq. 38)}") == 1
    assert "\\textbf{undetermined} at first order" in text
    expected = _order2_verdict(name)
    assert f"% order-2 verdict: {expected}\n" in text
    assert f"\\textbf{{{expected}}} at order 2" in text
    section = text[text.index("\\section{Second order"):]
    for tag in ("O2.1", "38", "O2.2", "O2.3", "O2.4", "O2.5"):
        assert "\\tag{" + tag + "}" in section, tag
    assert "\\varphi_{1}(w) &= " in section and "% order 2 re-checked by the verifier: accepted" in section
    log = compile_text(tmp_path, name, text)
    assert overfull(log) == [], overfull(log)


def test_fig3d_order2_numbers_are_the_certificates():
    text = derivation_document(DERIVATIONS / "fig3d.toml")
    section = text[text.index("\\section{Second order"):]
    m = load(DERIVATIONS / "fig3d.toml")
    system = system_from_model(m, m.configuration)
    cert = certify_second_order(system).certificate
    assert "\\lambda^T = " + latex(sympy.Matrix([list(cert.weights)])) in section  # [5, 5, 8]
    assert "\\boldsymbol{R} = \\boldsymbol{Z}^T\\boldsymbol{Q}\\boldsymbol{Z} = \\begin{bmatrix}-8\\end{bmatrix}" in section
    assert "D_{1} = -8 < 0" in section
    # the Hessian of the cable's constraint, exactly as the system gives it
    assert "\\nabla^2\\varphi_{3}(0) = " + latex(sympy.Matrix(system.hessian(2))) in section


@pytest.mark.slow
def test_fig3b_escape_is_printed_with_its_leading_terms():
    text = derivation_document(DERIVATIONS / "fig3b.toml")
    assert "% order-2 verdict: not-form-closed" in text and _order2_verdict("fig3b") == "not-form-closed"
    section = text[text.index("\\section{Second order"):]
    assert "\\tag{O2.6}" in section and "w(t) = t\\,\\begin{bmatrix}1 & 1 & 1\\end{bmatrix}^T" in section
    assert section.count("&\\equiv 0") == 4  # every constraint vanishes identically along the line


@pytest.mark.parametrize("name", ["fig3c", "fig4"])
def test_no_order2_section_when_first_order_decides(name):
    text = derivation_document(DERIVATIONS / f"{name}.toml")
    assert "Second order" not in text and "order-2 verdict" not in text


def test_contacts_placed_by_hand_stop_at_first_order():
    text = derivation_document(DERIVATIONS / "fig2b.toml")  # undetermined, but no shapes: certify stops too
    assert "\\textbf{undetermined} at first order" in text
    assert "\\section{Second order" not in text and "% order 2: not available (contacts placed by hand)" in text


def test_fragment_keeps_the_order2_equations_and_verdict():
    frag = derivation_document(DERIVATIONS / "fig3d.toml", fragment=True)
    assert "% --- Second order (beyond eq. 38)" in frag and "\\tag{O2.4}" in frag
    assert "% order-2 verdict: form-closed" in frag and "\\section" not in frag


# --------------------------------------------------------------------------- layout (issue 14)


def test_width_grows_with_the_text_and_shrinks_in_fractions_and_scripts():
    assert layout.width("x") < layout.width("x + y") < layout.width("x + y + z")
    assert layout.width(r"\frac{x + y}{2}") < layout.width("x + y + 2")
    assert layout.width("x^{a + b + c}") < layout.width("x a + b + c")
    assert layout.width(r"\begin{bmatrix}1 & 2\end{bmatrix}") < layout.width(r"\begin{bmatrix}1 & 2 & 3\end{bmatrix}")
    assert layout.width("x + y", scale=0.5) == pytest.approx(layout.width("x + y") / 2)


def _back(M, temps):
    """Substitute the auxiliary names back (definitions may use later names: repeat until none is left)."""
    names = dict(temps)
    for _ in range(len(temps) + 1):
        M = M.xreplace(names)
    assert not (M.free_symbols & set(names)), "a name is left"
    return M


def test_fit_matrix_names_wide_entries_exactly():
    x, y = sympy.symbols("x y", real=True)
    wide = sum((x + k) ** 2 * sympy.sqrt(y + k) / (k + 1) for k in range(12))
    M = sympy.Matrix([[wide, 1], [x, wide + y]])
    fitted, temps = layout.fit_matrix(M, [], layout.LINE, lhs="M")
    assert temps and layout.width("M = " + latex(fitted)) <= layout.LINE
    assert (_back(fitted, temps) - M).expand() == sympy.zeros(2, 2)
    small = sympy.Matrix([[x, 1]])
    assert layout.fit_matrix(small, [], layout.LINE, lhs="M") == (small, [])


def test_lines_break_a_long_sum_at_its_terms_within_the_limit():
    x = sympy.Symbol("x", real=True)
    e = sum(sympy.sqrt(3) * x**k / (k + 2) for k in range(40))
    out = layout.lines(r"\xi_{1}", e, sympy.Symbol("xi_1"))
    assert len(out) > 2 and out[0].startswith(r"\xi_{1} &= ")
    assert all(line.startswith("&\\qquad + ") or line.startswith("&\\qquad - ") for line in out[1:])
    assert all(layout.width(line) <= layout.LINE for line in out)


def test_lines_name_the_parts_of_a_wide_fraction():
    x, y = sympy.symbols("x y", real=True)
    num = sum(x**k for k in range(30))
    den = sympy.sqrt(sum(y**k for k in range(30)))
    temps: list = []
    out = layout.lines(r"J", num / den, temps=temps)
    assert out == [r"J &= " + latex(temps[0][0] / sympy.sqrt(temps[1][0]))]
    assert {e for _, e in temps} == {num, den**2}
    assert (_back(sympy.Matrix([temps[0][0] / sympy.sqrt(temps[1][0])]), temps)[0] - num / den).expand() == 0
