"""Catalogue audit (issue 6): Table I of Krut et al. 2010 and later hands against eq. 54."""

from __future__ import annotations

import argparse
import csv
import io
import json
import re
import shutil
import subprocess
import tomllib
from pathlib import Path

import pytest

from symclosure.cli import audit as audit_cli

from symclosure.catalogue import (
    CATALOGUE_DIR,
    FORMATS,
    audit_catalogue,
    audit_command,
    load_catalogue,
    loads_catalogue,
    render,
)
from symclosure.errors import InputError

TABLE_I = CATALOGUE_DIR / "krut2010_table1.toml"
OTHER = CATALOGUE_DIR / "other_hands.toml"
DOCS = Path(__file__).resolve().parents[2] / "docs"
CATALOGUES = sorted(CATALOGUE_DIR.glob("*.toml"))

# Table I as printed: name -> (No. of dof, act. for closure, act. for config.,
# non-backdriveable mechanisms column, reference).  Typed in again from the paper,
# independently of the data file, so that a transcription slip shows here.
PRINTED = {
    "Soft Gripper": (18, 2, 0, "∅", "[15]"),
    "Hand of the LMS": (9, 1, 0, "∅", "[16]"),
    "TU Delft Hand": (5, 1, 0, "∅", "[17]"),
    "Barrett Hand": (7, 3, 1, "6 wheels and worm drives", "[11]"),
    "TBM Prosthesis": (15, 1, 0, "∅", "[18]"),
    "Southampton Hand Prosthesis": (15, 4, 2, "6 wheels and worm drives", "[19]"),
    "Lopez Hand": (9, 1, 0, "9 bracing devices", "[20]"),
    "MARS": (12, 3, 3, "∅", "[1]"),
    "SARAH": (10, 1, 1, "3 wheels and worm drives", "[1]"),
    "Laval Univ. Pneumatic Hand": (10, 3, 1, "3 motorised anti-return valves", "[12]"),
    "RTR II": (9, 1, 1, "1 wheel and worm drive", "[13]"),
    "SPRING Hand": (8, 1, 0, "1 wheel and worm drive", "[21]"),
    "RTR IV": (14, 1, 0, "∅", "[22]"),
    "Nasser Prosthesis": (15, 1, 0, "4 wheels and worm drives", "[23]"),
    "Cyberhand": (16, 5, 1, "∅", "[24]"),
    "Laval Univ. Prosthesis": (17, 1, 0, "∅", "[14]"),
    "SDM Hand": (8, 1, 0, "∅", "[25]"),
    "iLimb": (11, 5, 1, "5 wheels and worm drives", "[26]"),
    "Southampton End Effector Hand": (8, 1, 0, "∅", "[27]"),
}

# The status of every claim of the text, checked against Table I.
CLAIM_STATUS = {
    "IV.B-hand-count": "agrees",
    "IV.B-table-reference": "disagrees",
    "IV.B-six-mechanisms": "disagrees",
    "IV.B-others-fail": "agrees",
    "IV.B-lopez-one-per-phalanx": "agrees",
    "III.B.2-lopez-anti-return": "agrees",
    "III.B.2-sarah-lead-screw": "disagrees",
    "III.B.2-finger-input": "disagrees",
    "III.B.2-references": "agrees",
    "III.B.2-prefer-non-backdrivable": "agrees",
    "II.A.1-examples": "agrees",
    "II.A.1-references": "disagrees",
    "II.A.1-rtr2-compliant": "agrees",
    "II.A.2-types-differ": "agrees",
    "II.A.2-self-locking": "agrees",
    "II.A.1-underactuated": "agrees",
}


@pytest.fixture(scope="module")
def table1():
    return load_catalogue(TABLE_I)


@pytest.fixture(scope="module")
def table1_audit(table1):
    return audit_catalogue(table1)


def _printed_count(cell: str) -> int:
    """The number of mechanisms a printed cell announces: "6 wheels ..." -> 6, "∅" -> 0."""
    return 0 if cell == "∅" else int(cell.split()[0])


# ---------------------------------------------------------------------------------------
# Table I: the data


def test_table1_has_the_19_rows_in_printed_order(table1):
    assert [h.name for h in table1.hands] == list(PRINTED)
    assert table1.table == "Table I"


@pytest.mark.parametrize("name", list(PRINTED))
def test_table1_row_matches_the_printed_table(table1, name):
    hand = table1.hand(name)
    dof, closure, config, printed, ref = PRINTED[name]
    got = (hand.dof, hand.actuators_closure, hand.actuators_configuration, hand.mechanisms_as_printed, hand.reference)
    assert got == (dof, closure, config, printed, ref), f"{name}: transcription differs from Table I"
    assert hand.n_u == _printed_count(printed), f"{name}: n_u {hand.n_u} but the table prints {printed!r}"
    assert hand.source.startswith("Krut et al. 2010, Table I, row "), f"{name}: source {hand.source!r}"
    assert hand.reference_text, f"{name}: no reference text from the paper's reference list"


# ---------------------------------------------------------------------------------------
# Every entry of every catalogue is audited.


def _entries():
    for path in CATALOGUES:
        for hand in load_catalogue(path).hands:
            yield pytest.param(path, hand.name, id=f"{path.stem}:{hand.name}")


@pytest.mark.parametrize(("path", "name"), list(_entries()))
def test_every_entry_is_audited(path, name):
    audit = audit_catalogue(load_catalogue(path), ds=(6, 3))
    (entry,) = [a for a in audit.hands if a.hand.name == name]
    hand = entry.hand
    for check in entry.assumed:
        if hand.n_u is None:
            assert (check.status, check.margin) == ("cannot decide", None), f"{path.name}: {name}: {check}"
            assert "n_u" in check.reason, f"{path.name}: {name}: the reason must say what is unknown"
        else:
            # eq. 54 with n_c = n_p + 1 is n_u >= d; the margin is n_u - d.
            assert check.margin == hand.n_u - check.d, f"{path.name}: {name}, d = {check.d}: margin {check.margin}"
            want = "meets" if hand.n_u >= check.d else "fails"
            assert check.status == want, f"{path.name}: {name}, d = {check.d}: {check.status}, expected {want}"
    if entry.given is not None:
        for check in entry.given:
            known = None not in (hand.n_u, hand.dof, hand.phalanges, hand.palm_contacts)
            assert (check.margin is not None) == known, f"{path.name}: {name}: {check}"
            if known:
                margin = hand.n_u + hand.phalanges + hand.palm_contacts - (hand.dof + check.d + 1)
                assert check.margin == margin, f"{path.name}: {name}, d = {check.d}, n_c given: {check}"


# Expected margins for Table I (n_c = n_p + 1): n_u - 6 and n_u - 3, with n_u from PRINTED.
def test_table1_results_exactly(table1_audit):
    got = {a.hand.name: tuple((c.margin, c.status) for c in a.assumed) for a in table1_audit.hands}
    want = {}
    for name, (_, _, _, printed, _) in PRINTED.items():
        n_u = _printed_count(printed)
        want[name] = tuple((n_u - d, "meets" if n_u >= d else "fails") for d in (6, 3))
    assert got == want
    assert table1_audit.names_with(6, "meets") == ("Barrett Hand", "Southampton Hand Prosthesis", "Lopez Hand")
    assert table1_audit.names_with(3, "meets") == (
        "Barrett Hand", "Southampton Hand Prosthesis", "Lopez Hand", "SARAH",
        "Laval Univ. Pneumatic Hand", "Nasser Prosthesis", "iLimb",
    )
    assert all(a.given is None for a in table1_audit.hands)  # Table I gives no contact counts
    assert table1_audit.summary()[0] == (
        "d = 6, with n_c = n_p + 1: 3 of 19 hands meet eq. 54 "
        "(Barrett Hand, Southampton Hand Prosthesis, Lopez Hand)."
    )


def test_table1_classes_read_from_the_columns(table1):
    classes = {h.name: h.classes() for h in table1.hands}
    assert classes["Barrett Hand"] == ("self-locking",)
    assert classes["Lopez Hand"] == ("self-locking", "differential")
    assert classes["TBM Prosthesis"] == ("compliant", "differential")
    assert classes["Cyberhand"] == ("differential",)
    assert {h.name for h in table1.hands if "self-locking" in h.classes()} == {
        "Barrett Hand", "Lopez Hand", "SARAH", "Nasser Prosthesis"}
    families = {h.name: h.mechanism_families() for h in table1.hands if h.n_u}
    assert families["Lopez Hand"] == {"anti-return"}
    assert families["Laval Univ. Pneumatic Hand"] == {"anti-return"}
    assert families["SARAH"] == {"non-backdrivable"}


# ---------------------------------------------------------------------------------------
# The paper's claims


def test_table1_claim_statuses(table1_audit):
    assert {c.claim.id: c.status for c in table1_audit.claims} == CLAIM_STATUS


def test_claim_only_4_hands_is_3(table1_audit):
    (check,) = [c for c in table1_audit.claims if c.claim.id == "IV.B-six-mechanisms"]
    assert "only 4 integrate at least six unidirectional mechanisms" in check.claim.quote
    assert check.finding == (
        "3 hands have n_u >= 6 (eq. 54 with n_c = n_p + 1): Barrett Hand, Southampton Hand "
        "Prosthesis, Lopez Hand; the 3 hands the text names are exactly these; the text says 4, "
        "the table implies 3; the text names 3 hands after announcing 4"
    )


def test_claims_table_ii_mars_tbm_sarah(table1_audit):
    findings = {c.claim.id: c.finding for c in table1_audit.claims}
    assert findings["IV.B-table-reference"] == "the text says Table II, but the hands are listed in Table I"
    assert "no unidirectional mechanism (∅) for MARS, TBM Prosthesis" in findings["III.B.2-finger-input"]
    assert findings["III.B.2-sarah-lead-screw"].endswith("the count 3 agrees; the text says lead screw")
    assert findings["II.A.1-references"].startswith(
        "the text cites SARAH as [12], the table gives [1]; [12] is the reference of Laval Univ. Pneumatic Hand")
    assert findings["III.B.2-prefer-non-backdrivable"].startswith("7 hands use non-backdrivable")


# ---------------------------------------------------------------------------------------
# The rule on the grippers of Fig. 3, with their real contact counts (Table II).

FIG3 = """
[catalogue]
title = "Fig. 3 grippers"
source = "Krut et al. 2010, Fig. 3 and Table II"
[[hand]]
name = "{name}"
dof = 2
actuators_closure = 1
actuators_configuration = 0
between_fingers = "differential"
between_phalanges = "∅"
mechanisms = {mechanisms}
phalanges = 2
palm_contacts = 0
source = "Krut et al. 2010, Fig. 3"
"""


@pytest.mark.parametrize(
    ("name", "mechanisms", "status", "margin"),
    [
        # (b) pulley/tendon differential, no unidirectional mechanism: not form-closed.
        ("3.b", "[]", "fails", -2),
        # (c) two wheel and worm drives: 1st-order form-closed (eq. 41).
        ("3.c", '[{ count = 2, type = "worm drive" }]', "meets", 0),
        # (d) unidirectional actuator: 2nd order only (eq. 47), so 1st order must fail.
        ("3.d", '[{ count = 1, type = "ratchet" }]', "fails", -1),
    ],
)
def test_rule_with_given_contacts_agrees_with_table_ii(name, mechanisms, status, margin):
    cat = loads_catalogue(FIG3.format(name=name, mechanisms=mechanisms), format="toml")
    (entry,) = audit_catalogue(cat, ds=(1,)).hands
    (check,) = entry.given
    assert (check.n_c, check.status, check.margin) == (2, status, margin), name


# ---------------------------------------------------------------------------------------
# Unknowns

UNKNOWN = """
[catalogue]
title = "t"
source = "s"
[[hand]]
name = "H"
dof = "unknown"
actuators_closure = 1
actuators_configuration = "unknown"
between_fingers = "unknown"
between_phalanges = "compliant flexure joints"
mechanisms = {mechanisms}
fingers = 4
source = "somewhere"
"""


def test_unknown_n_u_cannot_decide():
    cat = loads_catalogue(UNKNOWN.format(mechanisms='"unknown"'), format="toml")
    (entry,) = audit_catalogue(cat, ds=(6,)).hands
    (check,) = entry.assumed
    assert (check.status, check.margin, check.n_u) == ("cannot decide", None, None)
    assert check.reason == "the number of unidirectional mechanisms n_u is not known; with n_c = n_p + 1 eq. 54 needs n_u >= 6"
    (given,) = entry.given
    assert given.status == "cannot decide"
    assert given.reason == "n_u, n_p, phalanges, palm_contacts not known"
    assert cat.hands[0].classes() is None


def test_unknown_dof_still_decides_with_n_c_equal_n_p_plus_1():
    cat = loads_catalogue(UNKNOWN.format(mechanisms="[]"), format="toml")
    (check,) = audit_catalogue(cat, ds=(6,)).hands[0].assumed
    assert (check.status, check.margin, check.n_c) == ("fails", -6, None)
    assert check.reason == "n_p unknown, but with n_c = n_p + 1 eq. 54 is n_u >= d: 0 < 6"


def test_unknown_mechanism_count_of_known_type():
    text = UNKNOWN.format(mechanisms='[{ count = "unknown", type = "worm drive" }]')
    hand = loads_catalogue(text, format="toml").hands[0]
    assert (hand.n_u, hand.mechanism_families()) == (None, {"non-backdrivable"})


def test_json_catalogue_with_null_is_the_same_audit():
    data = tomllib.loads(TABLE_I.read_text(encoding="utf-8"))
    data["hand"][0]["dof"] = None
    cat = loads_catalogue(json.dumps(data), format="json", path="table1.json")
    assert cat.hands[0].dof is None
    assert cat.hands[1:] == load_catalogue(TABLE_I).hands[1:]


# ---------------------------------------------------------------------------------------
# Malformed catalogues get errors naming the file, the entry and the field.

GOOD_HAND = {
    "name": "A", "dof": 2, "actuators_closure": 1, "actuators_configuration": 0,
    "between_fingers": "∅", "between_phalanges": "differential", "mechanisms": [], "source": "s",
}


def _load(hands, claims=(), meta=None, path="bad.json"):
    data = {"catalogue": meta or {"title": "t", "source": "s"}, "hand": list(hands)}
    if claims:
        data["claim"] = list(claims)
    return loads_catalogue(json.dumps(data), format="json", path=path)


def _with(**changes):
    hand = dict(GOOD_HAND, **changes)
    return {k: v for k, v in hand.items() if v is not ...}


@pytest.mark.parametrize(
    ("hand", "message"),
    [
        (_with(dof=...), "bad.json: hand #1 ('A'), field 'dof': expected this field (it is required; write \"unknown\" if the source does not say)"),
        (_with(mechanisms=...), "bad.json: hand #1 ('A'), field 'mechanisms': expected this field"),
        (_with(source=...), "bad.json: hand #1 ('A'), field 'source': expected this field (it is required)"),
        (_with(dof=-1), "bad.json: hand #1 ('A'), field 'dof': expected an integer >= 0 or \"unknown\", got int -1"),
        (_with(dof=7.0), "bad.json: hand #1 ('A'), field 'dof': expected an integer >= 0 or \"unknown\", got the number 7.0"),
        (_with(dof=True), "field 'dof': expected an integer >= 0 or \"unknown\", got bool True"),
        (_with(dof="seven"), "field 'dof': expected an integer >= 0 or \"unknown\", got str 'seven'"),
        (_with(mechanisms=[{"count": 2, "type": "magic clutch"}]),
         "bad.json: hand #1 ('A'), field 'mechanisms[1].type': expected a known mechanism type (one of ["),
        (_with(mechanisms=[{"count": 0, "type": "ratchet"}]),
         "bad.json: hand #1 ('A'), mechanisms[1], field 'count': expected an integer >= 1 or \"unknown\", got int 0"),
        (_with(mechanisms=[{"count": 2}]), "field 'mechanisms[1]': expected a table with exactly the keys 'count' and 'type'"),
        (_with(mechanisms=6), "field 'mechanisms': expected an array of {count, type} tables, [] or \"unknown\", got int 6"),
        (_with(between_fingers="magnetic"), "field 'between_fingers': expected \"∅\", \"unknown\" or a text starting with one of"),
        (_with(dofs=3), "bad.json: hand #1 ('A'), field 'dofs': expected a known field"),
        (_with(name=""), "bad.json: hand #1, field 'name': expected a non-empty string, got str ''"),
        (_with(evidence={"dof": ""}), "field 'evidence.dof': expected a non-empty string"),
        (_with(evidence={"colour": "red"}), "field 'evidence.colour': expected a quote for a known field"),
    ],
)
def test_malformed_hand(hand, message):
    with pytest.raises(InputError) as err:
        _load([hand])
    assert message in str(err.value)


def test_duplicate_names():
    with pytest.raises(InputError) as err:
        _load([GOOD_HAND, dict(GOOD_HAND, name="B"), dict(GOOD_HAND, name="a")])
    assert str(err.value) == "bad.json: hand #3 ('a'), field 'name': duplicate name, already used by hand #1"


@pytest.mark.parametrize(
    ("claim", "message"),
    [
        ({"id": "c", "section": "1", "quote": "q", "check": "vibes"}, "bad.json: claim #1 ('c'), field 'check': expected one of ["),
        ({"id": "c", "section": "1", "quote": "q", "check": "hand_count"},
         "bad.json: claim #1 ('c'), field 'stated_count': expected this parameter (check 'hand_count' needs it)"),
        ({"id": "c", "section": "1", "quote": "q", "check": "has_mechanisms", "hands": ["Z"]},
         "bad.json: claim #1 ('c'), field 'hands': expected the name of a hand of this catalogue, got str 'Z'"),
        ({"id": "c", "section": "1", "quote": "q", "check": "hand_count", "stated_count": 1, "extra": 2},
         "field 'extra': expected a parameter of check 'hand_count'"),
        ({"id": "c", "quote": "q", "check": "hand_count", "stated_count": 1}, "field 'section': expected this field"),
    ],
)
def test_malformed_claim(claim, message):
    with pytest.raises(InputError) as err:
        _load([GOOD_HAND], [claim])
    assert message in str(err.value)


def test_malformed_files(tmp_path):
    with pytest.raises(InputError, match=r"nothing\.toml: no such file; expected a TOML or JSON catalogue"):
        load_catalogue(tmp_path / "nothing.toml")
    bad = tmp_path / "cat.yaml"
    bad.write_text("x")
    with pytest.raises(InputError, match=r"cat\.yaml: a catalogue must be a \.toml or \.json file"):
        load_catalogue(bad)
    bad = tmp_path / "cat.toml"
    bad.write_text("[catalogue\n")
    with pytest.raises(InputError, match=r"cat\.toml: not valid TOML"):
        load_catalogue(bad)
    with pytest.raises(InputError, match=r"\[catalogue\], field 'source': expected this field"):
        _load([], meta={"title": "t"})
    with pytest.raises(InputError, match="NaN is not a count"):
        loads_catalogue('{"catalogue": {"title": "t", "source": "s"}, "hand": [{"dof": NaN}]}', format="json")
    with pytest.raises(InputError, match="top level: expected only the keys"):
        loads_catalogue('{"catalogue": {"title": "t", "source": "s"}, "hands": []}', format="json")


# ---------------------------------------------------------------------------------------
# Reports and the command line


def _run(capsys, *argv):
    parser = argparse.ArgumentParser(prog="symclosure audit")
    audit_cli.add_arguments(parser)
    status = audit_command(parser.parse_args(list(argv)))
    out = capsys.readouterr().out
    assert status == 0
    return out


def test_command_table(capsys):
    out = _run(capsys, str(TABLE_I))
    assert "Southampton Hand Prosthesis" in out and "meets (+3)" in out
    assert "d = 6, with n_c = n_p + 1: 3 of 19 hands meet eq. 54" in out
    assert "IV.B-six-mechanisms" in out and "disagrees" in out


def test_command_markdown(capsys):
    out = _run(capsys, str(TABLE_I), "--d", "6", "--format", "markdown")
    lines = out.splitlines()
    header = next(line for line in lines if line.startswith("| Hand |"))
    assert header == "| Hand | n_p | n_u | Unidirectional mechanisms | Class (II.A.2) | eq. 54, d = 6, n_c = n_p + 1 |"
    assert "| Lopez Hand | 9 | 9 | bracing (9) | self-locking, differential | meets (+3) |" in lines
    assert "- **IV.B-table-reference** (§IV.B): **disagrees**." in lines


def test_command_csv(capsys):
    out = _run(capsys, str(TABLE_I), "--format", "csv")
    rows = list(csv.DictReader(io.StringIO(out)))
    assert [r["hand"] for r in rows] == list(PRINTED)
    assert {r["hand"] for r in rows if r["verdict_d6"] == "meets"} == {"Barrett Hand", "Southampton Hand Prosthesis", "Lopez Hand"}
    assert [int(r["margin_d3"]) for r in rows] == [_printed_count(p[3]) - 3 for p in PRINTED.values()]


def test_command_json(capsys):
    data = json.loads(_run(capsys, str(TABLE_I), "--format", "json", "--d", "3"))
    assert data["d"] == [3]
    assert [h["rule_assumed_contacts"][0]["margin"] for h in data["hands"]] == [
        _printed_count(p[3]) - 3 for p in PRINTED.values()]
    assert {c["id"]: c["status"] for c in data["claims"]} == CLAIM_STATUS


def test_command_reads_a_json_catalogue(capsys, tmp_path):
    path = tmp_path / "other.json"
    path.write_text(json.dumps(tomllib.loads(OTHER.read_text(encoding="utf-8"))), encoding="utf-8")
    data = json.loads(_run(capsys, str(path), "--format", "json", "--d", "6"))
    laval = data["hands"][-1]
    assert (laval["n_p"], laval["n_u"], laval["phalanges"]) == (10, None, 9)
    assert laval["rule_given_contacts"][0]["reason"] == "n_u, palm_contacts not known"
    assert "fingers" in laval["evidence"]


def test_command_bad_input(tmp_path):
    parser = argparse.ArgumentParser()
    audit_cli.add_arguments(parser)
    with pytest.raises(InputError, match="--d 0: expected an object dimension 1 to 6"):
        audit_command(parser.parse_args([str(TABLE_I), "--d", "0"]))
    with pytest.raises(InputError, match="missing.toml: no such file; expected a TOML or JSON catalogue"):
        audit_command(parser.parse_args([str(tmp_path / "missing.toml")]))


def test_every_format_renders_every_catalogue():
    for path in CATALOGUES:
        audit = audit_catalogue(load_catalogue(path))
        for fmt in FORMATS:
            assert render(audit, fmt).strip(), f"{path.name}: empty {fmt} report"
    with pytest.raises(InputError, match="unknown report format 'html'"):
        render(audit, "html")


LATEX_PACKAGES = "texlive-latex-base texlive-latex-recommended"


@pytest.mark.parametrize("path", CATALOGUES, ids=[p.stem for p in CATALOGUES])
def test_latex_table_compiles(capsys, tmp_path, path):
    pdflatex = shutil.which("pdflatex")
    assert pdflatex, (
        "pdflatex is needed to check the LaTeX report; on Debian: "
        f"apt-get install -y --no-install-recommends {LATEX_PACKAGES}"
    )
    (tmp_path / "table.tex").write_text(_run(capsys, str(path), "--format", "latex"), encoding="utf-8")
    (tmp_path / "doc.tex").write_text(
        "\\documentclass{article}\n\\usepackage[T1]{fontenc}\n\\usepackage{booktabs}\n"
        "\\usepackage[a4paper,margin=2cm]{geometry}\n"
        "\\begin{document}\n\\input{table}\n\\end{document}\n"
    )
    run = subprocess.run([pdflatex, "-interaction=nonstopmode", "-halt-on-error", "doc.tex"],
                         cwd=tmp_path, capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stdout[-3000:]
    assert (tmp_path / "doc.pdf").stat().st_size > 0
    log = (tmp_path / "doc.log").read_text(errors="replace")
    assert "Overfull \\hbox" not in log, re.findall(r"Overfull \\hbox.*", log)


# ---------------------------------------------------------------------------------------
# Docs: generated tables do not drift.


def test_docs_table1_audit_csv_is_up_to_date():
    path = DOCS / "catalogue_table1_audit.csv"
    want = render(audit_catalogue(load_catalogue(TABLE_I)), "csv")
    assert path.read_text(encoding="utf-8") == want, (
        f"{path} is out of date; regenerate it with\n"
        "  symclosure audit catalogue/krut2010_table1.toml --format csv > docs/catalogue_table1_audit.csv"
    )


def test_docs_other_hands_audit_csv_is_up_to_date():
    path = DOCS / "catalogue_other_hands_audit.csv"
    want = render(audit_catalogue(load_catalogue(OTHER)), "csv")
    assert path.read_text(encoding="utf-8") == want, (
        f"{path} is out of date; regenerate it with\n"
        "  symclosure audit catalogue/other_hands.toml --format csv > docs/catalogue_other_hands_audit.csv"
    )


# ---------------------------------------------------------------------------------------
# The second catalogue: every known figure is sourced.

SOURCED_FIELDS = ("dof", "actuators_closure", "actuators_configuration", "actuators_total", "fingers", "phalanges",
                  "palm_contacts", "between_fingers", "between_phalanges", "mechanisms")


@pytest.mark.parametrize("name", [h.name for h in load_catalogue(OTHER).hands])
def test_other_hands_every_figure_has_evidence(name):
    hand = load_catalogue(OTHER).hand(name)
    evidence = dict(hand.evidence)
    for field in SOURCED_FIELDS:
        value = getattr(hand, field)
        if value is not None:  # a zero (or mechanisms = [], "none") is a figure too
            assert field in evidence, f"{name}: {field} = {value!r} has no quoted evidence"
    assert re.search(r"https?://", hand.source), f"{name}: the source must give the address it was read at"
