"""--resume trusts no chunk file: every resumed row is checked against the plan and its re-verified report."""

import hashlib
import json
import shutil
from pathlib import Path

import pytest

import symclosure
from symclosure.cli import main
from symclosure.errors import InputError

DATA = Path(__file__).parent / "data"
ROOT = Path(__file__).resolve().parents[2]
FIG4 = ROOT / "derivations" / "fig4.toml"
FIG4_ARGS = ["sweep", str(FIG4), "--vary", "theta_2_1=tan_half:0..1:3", "--workers", "1", "--order", "1",
             "--no-margin"]
FIG3C = ROOT / "derivations" / "fig3c.toml"  # rational M, form-closed with margin 1/4 at every x_1
MODEL = DATA / "fig3d_width.toml"  # order 2 at u_x = 0
FOLLOW = ["x_1=u_x-width/2", "x_2=u_x+width/2"]


def _digest(report):
    text = json.dumps(report, sort_keys=True, separators=(",", ":"), ensure_ascii=True)
    return hashlib.sha256(text.encode("ascii")).hexdigest()


def _chunk(d, k):
    return d / f"chunk-{k:07d}.json", d / f"chunk-{k:07d}.jsonl"


def _edit(d, k, row=None, report=None, redigest=False):
    """Edit chunk k's single row and/or report; with ``redigest`` the digests are made to match again."""
    rp, lp = _chunk(d, k)
    rows = json.loads(rp.read_text())
    rec = json.loads(lp.read_text())
    if report:
        report(rec["report"])
    if row:
        row(rows[0])
    if redigest:
        rows[0]["digest"] = rec["digest"] = _digest(rec["report"])
    rp.write_text(json.dumps(rows))
    lp.write_text(json.dumps(rec, sort_keys=True, separators=(",", ":")) + "\n")


@pytest.fixture(scope="module")
def fig4_dir(tmp_path_factory):
    d = tmp_path_factory.mktemp("fig4") / "res"
    assert main([*FIG4_ARGS, "--resume", str(d)]) == 0
    return d


@pytest.fixture
def fig4(fig4_dir, tmp_path):
    d = tmp_path / "res"
    shutil.copytree(fig4_dir, d)
    return d


def _refused(d, capsys, *needles, extra=()):
    assert main([*FIG4_ARGS, "--resume", str(d), *extra]) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err and "INTERNAL ERROR" not in err and len(err.strip().splitlines()) == 1, err
    for n in needles:
        assert n in err, err
    return err


def test_an_untouched_directory_resumes_to_the_same_table(fig4, capsys):
    capsys.readouterr()
    assert main([*FIG4_ARGS, "--resume", str(fig4)]) == 0
    assert "3 not-form-closed" in capsys.readouterr().out


def test_a_forged_status_in_the_rows_is_refused(fig4, capsys):
    """The adversary's repro: not-form-closed rewritten as form-closed in chunk 1's rows."""
    _edit(fig4, 1, row=lambda r: r.update(status="form-closed"))
    err = _refused(fig4, capsys, "chunk-0000001.json: point 1:", "status", "delete chunk-0000001.json")
    assert "form-closed" in err


def test_a_forged_status_with_a_matching_report_and_digest_fails_the_verifier(fig4, capsys):
    """Row, report and digest all say form-closed: the certificate (a motion) cannot prove it."""
    def forge(rep):
        rep["status"] = "form-closed"
        rep["first_order"]["verdict"] = "form-closed"

    _edit(fig4, 1, row=lambda r: r.update(status="form-closed"), report=forge, redigest=True)
    _refused(fig4, capsys, "chunk-0000001.json: point 1:", "fails the independent verifier", "delete")


def test_a_report_that_is_not_the_rows_digest_is_refused(fig4, capsys):
    _edit(fig4, 2, report=lambda rep: rep.update(reason="edited"))
    _refused(fig4, capsys, "chunk-0000002.json: point 2:", "SHA-256 of its report is not the row's digest")


def test_a_forged_embedded_matrix_is_refused(fig4, capsys):
    """Row 0 of M is orthogonal to the motion: the certificate still holds for the forged M, which is not the model's."""
    def forge(rep):
        rep["first_order"]["M"][0][0] = "12345"

    _edit(fig4, 0, report=forge, redigest=True)
    _refused(fig4, capsys, "chunk-0000000.json: point 0: the M its report embeds is not the model's M at this point",
             "entry [0][0] differs: '12345' against '1'")


@pytest.mark.parametrize("key, value, needle", [
    ("order", "x", "order 'x' is not 1, 2 or null"),
    ("order", True, "order True"),
    ("order", None, "a verdict has an order"),
    ("status", "closed", "status 'closed' is not one of"),
    ("theta_2_1", "1/3", "the plan's point 1 has theta_2_1 = 1/2"),
    ("theta_2_1_float", "0.5", "theta_2_1_float is '0.5'"),
    ("theta_2_1_float", 0.25, "expected 0.5"),
    ("reason", 7, "reason 7 is not text"),
    ("margin", "1/2", "margin_float None does not go with margin '1/2'"),
    ("digest", "abc", "digest 'abc' is not a SHA-256"),
    ("index", "1", "not the rows of chunk 1 (points 1 to 1)"),
    ("extra", 1, "expected the columns"),
])
def test_every_column_is_checked(fig4, capsys, key, value, needle):
    _edit(fig4, 1, row=lambda r: r.update({key: value}))
    _refused(fig4, capsys, "chunk-0000001.json", needle, "delete chunk-0000001.json")


def test_a_report_about_another_point_is_refused(fig4, capsys):
    _edit(fig4, 1, report=lambda rep: rep.update(point={"theta_2_1": "tan_half:1/3"}), redigest=True)
    _refused(fig4, capsys, "point 1: its report is about another point")


def test_a_missing_reports_file_is_named_with_what_to_do(fig4, capsys):
    """Finding 11: the missing file is the chunk's .jsonl, not the --reports output."""
    _chunk(fig4, 1)[1].unlink()
    out = fig4.parent / "out.jsonl"
    err = _refused(fig4, capsys, "its reports file chunk-0000001.jsonl is missing", "delete chunk-0000001.json",
                   extra=["--reports", str(out)])
    assert str(out) not in err and not out.exists()


def test_a_truncated_reports_file_is_refused(fig4, capsys):
    _chunk(fig4, 2)[1].write_text("")
    _refused(fig4, capsys, "chunk-0000002.jsonl: 0 reports for the 1 rows of chunk-0000002.json")


def test_a_deleted_chunk_is_recomputed(fig4, capsys):
    for p in _chunk(fig4, 1):
        p.unlink()
    capsys.readouterr()
    assert main([*FIG4_ARGS, "--resume", str(fig4)]) == 0
    assert "3 not-form-closed" in capsys.readouterr().out and _chunk(fig4, 1)[1].exists()


def test_a_forged_margin_is_refused(tmp_path):
    """fig3c: form-closed, margin 1/4; a margin of 1/2 (row, report and digest) fails check_margin."""
    symclosure.sweep(FIG3C, ["x_1=-1..1:3"], resume=tmp_path)

    def forge(rep):
        rep["margin"]["value"] = "1/2"

    _edit(tmp_path, 0, row=lambda r: r.update(margin="1/2", margin_float=0.5), report=forge, redigest=True)
    with pytest.raises(InputError, match=r"chunk-0000000\.json: point 0: its margin fails the independent verifier"):
        symclosure.sweep(FIG3C, ["x_1=-1..1:3"], resume=tmp_path)


def test_a_forged_order_two_verdict_is_refused(tmp_path):
    """Fig. 3d at u_x = 0: form-closed at order 2; the second-order certificate cannot prove not-form-closed."""
    df = symclosure.sweep(MODEL, ["u_x=-1/10..1/10:3"], at=FOLLOW, resume=tmp_path, margin=False)
    assert df["order"].tolist() == [1, 2, 1]
    again = symclosure.sweep(MODEL, ["u_x=-1/10..1/10:3"], at=FOLLOW, resume=tmp_path, margin=False)
    assert list(again["digest"]) == list(df["digest"])

    def forge(rep):
        rep["status"] = rep["second_order"]["verdict"] = "not-form-closed"

    _edit(tmp_path, 1, row=lambda r: r.update(status="not-form-closed"), report=forge, redigest=True)
    with pytest.raises(InputError, match=r"chunk-0000001\.json: point 1: its second-order certificate fails"):
        symclosure.sweep(MODEL, ["u_x=-1/10..1/10:3"], at=FOLLOW, resume=tmp_path, margin=False)


def test_hostile_chunk_contents_are_one_line(fig4_dir, fig4, capsys):
    rp, lp = _chunk(fig4, 1)
    rp.write_text("[" * 100_000 + "]" * 100_000)
    _refused(fig4, capsys, "chunk-0000001.json: not a sweep chunk (invalid JSON)", "delete chunk-0000001.json")
    shutil.copy(_chunk(fig4, 0)[0], rp)  # the rows of another chunk
    _refused(fig4, capsys, "chunk-0000001.json: not the rows of chunk 1")
    shutil.copy(_chunk(fig4_dir, 1)[0], rp)
    lp.write_bytes(b"\xff\xfe")
    _refused(fig4, capsys, "chunk-0000001.jsonl")
    rp.unlink()
    capsys.readouterr()
    assert main([*FIG4_ARGS, "--resume", str(fig4)]) == 0  # the rows deleted: chunk 1 recomputed, its .jsonl rewritten
    assert json.loads(lp.read_text())["index"] == 1


def test_reverify_false_keeps_the_other_checks_but_trusts_the_certificate(tmp_path):
    """fig3c: a margin forged consistently passes without re-verification, a forged status never does."""
    symclosure.sweep(FIG3C, ["x_1=-1..1:3"], resume=tmp_path)

    def forge(rep):
        rep["margin"]["value"] = "1/2"

    _edit(tmp_path, 0, row=lambda r: r.update(margin="1/2", margin_float=0.5), report=forge, redigest=True)
    df = symclosure.sweep(FIG3C, ["x_1=-1..1:3"], resume=tmp_path, reverify=False)
    assert list(df["margin"]) == ["1/2", "1/4", "1/4"]  # trusted as written, as documented
    _edit(tmp_path, 1, row=lambda r: r.update(status="not-form-closed"))
    with pytest.raises(InputError, match=r"chunk-0000001\.json: point 1: the row's status"):
        symclosure.sweep(FIG3C, ["x_1=-1..1:3"], resume=tmp_path, reverify=False)


def test_no_reverify_on_the_command_line(tmp_path, capsys):
    """--no-reverify is reverify=False (the consistently forged margin is kept); it needs --resume."""
    args = ["sweep", str(FIG3C), "--vary", "x_1=-1..1:3", "--workers", "1", "-o", str(tmp_path / "t.csv")]
    assert main([*args, "--resume", str(tmp_path / "d")]) == 0

    def forge(rep):
        rep["margin"]["value"] = "1/2"

    _edit(tmp_path / "d", 0, row=lambda r: r.update(margin="1/2", margin_float=0.5), report=forge, redigest=True)
    capsys.readouterr()
    assert main([*args, "--resume", str(tmp_path / "d")]) == 2  # re-verified: the forged margin is refused
    assert "chunk-0000000" in capsys.readouterr().err
    assert main([*args, "--resume", str(tmp_path / "d"), "--no-reverify"]) == 0
    assert (tmp_path / "t.csv").read_text().splitlines()[1].split(",").count("1/2") == 1
    assert main([*args, "--no-reverify"]) == 2
    assert "--no-reverify applies to the chunks kept by --resume DIR" in capsys.readouterr().err
