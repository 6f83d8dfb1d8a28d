"""The paper audit (issue 16): one test per claim, asserting the status the checks compute.

EXPECTED is a reading of the paper (/tmp/r16/claims.toml's expected_status), written
here to compare with: the statuses themselves come from symclosure/paper/checks.py.
"""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import pytest

from symclosure.errors import InputError
from symclosure.paper import checks
from symclosure.paper.audit import SEED, load_claims, read_seed, run_audit, run_claim
from symclosure.paper.render import FORMATS, render

A, D, C = checks.AGREES, checks.DISAGREES, checks.CANNOT
EXPECTED = {
    "eq30-first-entry-fourbar": D, "eq31-fourbar-ratios": A, "eq32-tendon-ratios": A, "eq30-first-entry-tendon": D,
    "eq39-41": A, "eq47": A, "eq55": A, "eq55-kernel": A, "eq56": A, "eq56-centre-kernel": A,
    "tableII-a": A, "tableII-b": A, "tableII-c": A, "tableII-d-order": A, "fig3d-centred-first-order": A,
    "fig3d-off-centre": A, "fig3d-moves-right": C, "fig2b-order2": A, "fig2c-not": A, "fig2a-order1": C,
    "IVA-conv-fig3c": A, "IVA-conv-fig3d": A, "III.C-fig3b-same-matrix": A, "eq51-necessary": A,
    "eq54-rewrite": A, "eq54-design-rule": A, "conclusion-count-rule-nas": D, "tableI-eq54-per-hand": A,
    "cat-IV.B-hand-count": A, "cat-IV.B-table-reference": D, "cat-IV.B-six-mechanisms": D,
    "cat-IV.B-others-fail": A, "cat-IV.B-lopez-one-per-phalanx": A, "cat-III.B.2-lopez-anti-return": A,
    "cat-III.B.2-sarah-lead-screw": D, "cat-III.B.2-finger-input": D, "cat-III.B.2-references": A,
    "cat-III.B.2-prefer-non-backdrivable": A, "cat-II.A.1-examples": A, "cat-II.A.1-references": D,
    "cat-II.A.1-rtr2-compliant": A, "cat-II.A.2-types-differ": A, "cat-II.A.2-self-locking": A,
    "cat-II.A.1-underactuated": A, "V-majority": A, "conclusion-very-few": A, "xref-V-IIIB": D,
    "xref-V-IIIB3": A, "ref32-year": D, "ref32-author": D, "ref33-issue": C, "conv-eq45-substitutions": D,
    "V-w0-negative": D, "V-iii-necessary": A, "V-fig12-neighbours": A, "V-fig13-neighbours": A,
    "IIIB3-original-necessary": A,
}
CLAIMS = {c.id: c for c in load_claims()}
SEED_TEXT = read_seed()
DOCS = Path(__file__).resolve().parents[2] / "docs" / "paper_audit.rst"
#: The claims about the paper's text need the seed (../shared/seed/ beside the clone, as in CI);
#: a clone without it skips them, and says so, rather than failing.
needs_seed = pytest.mark.skipif(SEED_TEXT is None, reason=f"the seed text is not at {SEED}")


def _norm(s: str) -> str:
    return " ".join(s.split())


@pytest.fixture(scope="module")
def ctx():
    return checks.Context(seed=SEED_TEXT)


@pytest.fixture(scope="module")
def rows():
    return run_audit()


def test_every_claim_has_an_expected_status():
    assert set(CLAIMS) == set(EXPECTED)


@pytest.mark.parametrize("cid", sorted(EXPECTED))
def test_claim_status(cid, ctx):
    row = run_claim(CLAIMS[cid], ctx)
    if SEED_TEXT is None and row.status == C and EXPECTED[cid] != C:
        pytest.skip(f"{cid} reads the seed text, which is not at {SEED}")
    assert row.status == EXPECTED[cid], f"{cid}: computed {row.status}: {row.observed}"
    assert row.observed and row.quote, cid


@pytest.mark.skipif(SEED_TEXT is None, reason=f"the seed text is not at {SEED}")
@pytest.mark.parametrize("cid", sorted(c for c in EXPECTED if CLAIMS[c].quote))
def test_quote_is_verbatim(cid):
    assert _norm(CLAIMS[cid].quote) in _norm(SEED_TEXT), cid


@needs_seed
def test_the_six_numbered_claims_of_issue_16_are_errata_computed_from_their_sources(ctx):
    observed = {cid: run_claim(CLAIMS[cid], ctx).observed for cid in
                ("V-w0-negative", "xref-V-IIIB", "conclusion-count-rule-nas", "ref32-year",
                 "conv-eq45-substitutions", "eq30-first-entry-tendon")}
    assert "M w0 = [0, 0, 0]" in observed["V-w0-negative"]
    assert "section IV.B; the text cites III.B" in observed["xref-V-IIIB"]
    assert "n_k = 13 >= g + 1 = 13: True; verdict not-form-closed" in observed["conclusion-count-rule-nas"]
    assert "printed year: 1976; recorded: 1876" in observed["ref32-year"]
    assert "l_2' = +x_2': not-form-closed" in observed["conv-eq45-substitutions"]
    assert "printed - derived = 2" in observed["eq30-first-entry-tendon"]


@needs_seed
def test_a_status_follows_the_data_not_a_string(ctx):
    """Change the recorded year or the cited section and the computed status changes with it."""
    c = CLAIMS["ref32-year"]
    moved = type(c)(**{**c.__dict__, "params": tuple((k, "1976" if k == "record" else v) for k, v in c.params)})
    assert run_claim(moved, ctx).status == A
    x = CLAIMS["xref-V-IIIB"]
    fixed = type(x)(**{**x.__dict__, "params": tuple((k, "IV.B" if k == "cited" else v) for k, v in x.params)})
    assert run_claim(fixed, ctx).status == A


def test_without_the_seed_the_text_claims_cannot_be_checked():
    bare = checks.Context(seed=None)
    assert run_claim(CLAIMS["xref-V-IIIB"], bare).status == C
    assert run_claim(CLAIMS["ref32-year"], bare).status == C


def test_bad_claims_file_is_one_line(tmp_path):
    bad = tmp_path / "claims.toml"
    bad.write_text('[[claim]]\nid = "x"\nwhere = "w"\nquote = "q"\ncomputes = "c"\ncommand = "c"\ncheck = "vibes"\n')
    with pytest.raises(InputError, match=r"claims\.toml: claim #1 \('x'\), field 'check': expected one of \["):
        load_claims(bad)
    with pytest.raises(InputError, match="--only: no claim 'nope'"):
        run_audit(only=["nope"])


@needs_seed
def test_docs_paper_audit_is_in_sync(rows):
    assert DOCS.read_text(encoding="utf-8") == render(rows, "rst"), (
        "docs/paper_audit.rst is stale: symclosure audit-paper --format rst > docs/paper_audit.rst")


@pytest.mark.parametrize("fmt", FORMATS)
def test_every_format_has_every_row(rows, fmt):
    text = render(rows, fmt)
    for r in rows:
        assert r.claim.id.replace("_", "\\_") in text or r.claim.id in text, (fmt, r.claim.id)


def test_latex_report_compiles(rows, tmp_path):
    exe = shutil.which("pdflatex")
    assert exe, "pdflatex is needed to check the LaTeX report (Debian: texlive-latex-extra)"
    doc = ("\\documentclass{article}\n\\usepackage[a4paper,margin=1.5cm,landscape]{geometry}\n"
           "\\usepackage{booktabs,longtable}\n\\begin{document}\n" + render(rows, "latex") + "\\end{document}\n")
    (tmp_path / "audit.tex").write_text(doc, encoding="utf-8")
    done = subprocess.run([exe, "-halt-on-error", "-interaction=nonstopmode", "-no-shell-escape", "audit.tex"],
                          cwd=tmp_path, capture_output=True, text=True, timeout=300)
    errors = "\n".join(line for line in done.stdout.splitlines() if line.startswith("!"))
    assert done.returncode == 0 and (tmp_path / "audit.pdf").is_file(), errors or done.stdout[-2000:]
    assert not re.search(r"Overfull \\hbox \((\d{3,})", done.stdout), "a cell overflows by 100pt or more"


def test_the_command_line(capsys):
    from symclosure.cli import main

    assert main(["audit-paper", "--only", "eq54-rewrite", "--format", "markdown"]) == 0
    out = capsys.readouterr().out
    assert "| eq54-rewrite |" in out and "**agrees**" in out
