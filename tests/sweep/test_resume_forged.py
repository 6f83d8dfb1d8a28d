"""A resumed order-2 verdict is tied to the model at the point: its functions re-derived, its M the verified M.

Fig. 3d (box of width 2) at u_x = 0 is form-closed at order 2 (Table II). A forger who keeps the genuine
first-order part and writes a self-consistent order-2 report about another system (adversarial finding F2)
must be refused, naming the chunk file.
"""

import copy
import hashlib
import json
import shutil
from pathlib import Path

import pytest

import symclosure
from symclosure.cli import main
from symclosure.errors import InputError
from symclosure.order2.second_order import certify_second_order
from symclosure.order2.systemfile import loads_system
from symclosure.verify.order2 import check_second_order_report

MODEL = Path(__file__).parent / "data" / "fig3d_width.toml"
AXES = ["u_x=-1/10..1/10:3"]
FOLLOW = ["x_1=u_x-width/2", "x_2=u_x+width/2"]

# same variables, constraint names, w0 and M as the model's system at u_x = 0; another actuator function,
# for which an escape along (1, 1, 1) exists: a genuine, self-consistent not-form-closed order-2 report
FORGED_SYSTEM = """
[system]
name = "forged"
variables = ["u_x", "x_1", "x_2"]
[[constraint]]
name = "contact left"
phi = "u_x - x_1"
[[constraint]]
name = "contact right"
phi = "-u_x + x_2"
[[constraint]]
name = "unidirectional actuator"
phi = "5/8*x_1 - 5/8*x_2 + u_x**2"
[at]
u_x = "0"
x_1 = "0"
x_2 = "0"
"""

# the adversary's forgery (/tmp/adv4/forge_sweep.py): an order-2 report about phi = x**2 alone
UNRELATED = {"verdict": "not-form-closed", "order": 2,
             "system": {"variables": ["x"], "at": ["0"], "constraints": [{"name": "c", "phi": "x**2"}]},
             "first_order": None,
             "second_order": {"weights": ["1"], "basis": [["1"]], "reduced_form": [["2"]], "minors": ["2"],
                              "minor_signs": [1],
                              "escape": {"direction": ["1"], "acceleration": ["0"],
                                         "leading": [{"order": 2, "coefficient": "1"}]}}}


def _sweep(d):
    return symclosure.sweep(MODEL, AXES, at=FOLLOW, resume=d, margin=False)


@pytest.fixture(scope="module")
def genuine(tmp_path_factory):
    d = tmp_path_factory.mktemp("fig3d") / "res"
    df = _sweep(d)
    assert df["order"].tolist() == [1, 2, 1]
    assert df["status"].tolist() == ["not-form-closed", "form-closed", "not-form-closed"]
    return d


@pytest.fixture
def sweep_dir(genuine, tmp_path):
    d = tmp_path / "res"
    shutil.copytree(genuine, d)
    return d


def _forge(d, second_order):
    """Replace point 1's second-order report with ``second_order(genuine)``; row, status and digest made to match."""
    rp, lp = d / "chunk-0000001.json", d / "chunk-0000001.jsonl"
    rows, rec = json.loads(rp.read_text()), json.loads(lp.read_text())
    rep = rec["report"]
    rep["second_order"] = second = second_order(copy.deepcopy(rep["second_order"]))
    rep["status"], rep["reason"] = second["verdict"], "forged"
    text = json.dumps(rep, sort_keys=True, separators=(",", ":"), ensure_ascii=True)
    rec["digest"] = hashlib.sha256(text.encode("ascii")).hexdigest()
    rows[0].update(status=second["verdict"], reason="forged", digest=rec["digest"])
    rp.write_text(json.dumps(rows))
    lp.write_text(json.dumps(rec) + "\n")


def _refused(d, *needles):
    with pytest.raises(InputError) as info:
        _sweep(d)
    msg = str(info.value)
    assert msg.startswith(f"{d / 'chunk-0000001.json'}: point 1: ") and "\n" not in msg, msg
    for n in needles:
        assert n in msg, msg
    return msg


def test_the_genuine_directory_resumes_with_its_order_two_verdict(genuine, sweep_dir):
    df = _sweep(sweep_dir)
    assert df["status"].tolist()[1] == "form-closed" and df["order"].tolist()[1] == 2


def test_point_system_is_the_system_the_genuine_report_is_about(genuine):
    from symclosure.sweep.driver import plan
    from symclosure.sweep.store import point_system

    second = json.loads((genuine / "chunk-0000001.jsonl").read_text())["report"]["second_order"]
    spec, _ = plan(MODEL, AXES, at=FOLLOW, margin=False)
    system = point_system(spec, 1)
    assert system["variables"] == second["system"]["variables"] == ["u_x", "x_1", "x_2"]
    assert system["at"] == ["0", "0", "0"]
    assert [c["name"] for c in system["constraints"]] == [c["name"] for c in second["system"]["constraints"]]
    assert check_second_order_report(second, system).ok
    other = point_system(spec, 0)  # u_x = -1/10: the same functions of the displacements, another model point
    assert [c["name"] for c in other["constraints"]] == [c["name"] for c in system["constraints"]]


def test_the_adversarys_unrelated_report_is_refused(sweep_dir):
    """F2's reproducer: a report about phi = x**2 (no matrix, no first order) was accepted; now refused."""
    _forge(sweep_dir, lambda _: copy.deepcopy(UNRELATED))
    _refused(sweep_dir, "no matrix")


def test_a_self_consistent_report_about_another_system_with_the_same_m_is_refused(sweep_dir):
    """Same M, first-order part and names, another actuator function: the verifier alone accepts it."""
    forged = certify_second_order(loads_system(FORGED_SYSTEM, "forged.toml")).to_json()
    assert forged["verdict"] == "not-form-closed" and forged["order"] == 2
    assert check_second_order_report(forged).ok  # self-consistent: only the model can expose it
    _forge(sweep_dir, lambda _: forged)
    _refused(sweep_dir, "against the model's constraint functions", "differs from the given system",
             "unidirectional actuator")


def test_an_order_two_matrix_that_is_not_the_first_order_m_is_refused(sweep_dir):
    def edit(second):
        second["matrix"][2][1] = "5/7"
        return second

    _forge(sweep_dir, edit)
    _refused(sweep_dir, "second-order report's matrix is not the verified first-order M", "entry [2][1]")


def test_an_order_two_report_without_its_first_order_certificate_is_refused(sweep_dir):
    def edit(second):
        second["first_order"] = None
        return second

    _forge(sweep_dir, edit)
    _refused(sweep_dir, "no undetermined first-order certificate")


def test_an_order_two_first_order_m_that_is_not_the_verified_m_is_refused(sweep_dir):
    def edit(second):
        second["first_order"]["M"][0][0] = "2"
        return second

    _forge(sweep_dir, edit)
    _refused(sweep_dir, "second-order report's first-order M is not the verified first-order M", "entry [0][0]")


def test_on_the_command_line_the_forgery_is_one_line_and_exit_2(sweep_dir, tmp_path, capsys):
    _forge(sweep_dir, lambda _: copy.deepcopy(UNRELATED))
    args = ["sweep", str(MODEL), "--vary", AXES[0], "--at", ",".join(FOLLOW), "--workers", "1", "--no-margin",
            "--resume", str(sweep_dir), "-o", str(tmp_path / "t.csv")]
    capsys.readouterr()
    assert main(args) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in err, err
    assert "chunk-0000001.json: point 1:" in err and "delete chunk-0000001.json" in err, err
    assert not (tmp_path / "t.csv").exists()


# -- rows that claim no verdict, or no order-2 verdict, carry no certificate: the point is evaluated again --
def _forge_report(d, k, edit):
    rp, lp = d / f"chunk-{k:07d}.json", d / f"chunk-{k:07d}.jsonl"
    rows, rec = json.loads(rp.read_text()), json.loads(lp.read_text())
    edit(rec["report"])
    rep = rec["report"]
    text = json.dumps(rep, sort_keys=True, separators=(",", ":"), ensure_ascii=True)
    rec["digest"] = hashlib.sha256(text.encode("ascii")).hexdigest()
    rows[0].update({key: rep[key] for key in ("status", "order", "path", "reason")}, digest=rec["digest"])
    rp.write_text(json.dumps(rows))
    lp.write_text(json.dumps(rec) + "\n")


def test_an_order_two_verdict_rewritten_as_undetermined_at_order_one_is_refused(sweep_dir):
    """Adversarial finding F4: in an --order 2 sweep, 'undetermined, order 1' where order 2 decides."""
    _forge_report(sweep_dir, 1, lambda rep: rep.update(second_order=None, status="undetermined", order=1, reason=""))
    _refused(sweep_dir, "it says undetermined at order 1 (no order-2 verdict), which has no certificate, and the "
                        "point evaluated again is form-closed at order 2")


def test_a_verdict_rewritten_as_infeasible_is_refused(sweep_dir):
    """Adversarial finding F4b: 'infeasible' (no M at the point) is a claim about the model, checked again."""
    _forge_report(sweep_dir, 1, lambda rep: rep.update(first_order=None, second_order=None, status="infeasible",
                                                        order=None, path=None,
                                                        reason="the contacts do not touch the object here"))
    _refused(sweep_dir, "it says infeasible, which has no certificate, and the point evaluated again is "
                        "form-closed at order 2")


def test_genuine_rows_without_a_verdict_resume(tmp_path):
    """The jaws left at -1 and 1: u_x = -/+1/10 are infeasible, u_x = 0 form-closed at order 2."""
    df = symclosure.sweep(MODEL, AXES, resume=tmp_path, margin=False)
    assert df["status"].tolist() == ["infeasible", "form-closed", "infeasible"]
    again = symclosure.sweep(MODEL, AXES, resume=tmp_path, margin=False)
    assert list(again["digest"]) == list(df["digest"])
    _forge_report(tmp_path, 0, lambda rep: rep.update(status="undecided", reason="forged"))
    with pytest.raises(InputError, match=r"chunk-0000000\.json: point 0: it says undecided, which has no "
                                         r"certificate, and the point evaluated again is infeasible"):
        symclosure.sweep(MODEL, AXES, resume=tmp_path, margin=False)


def test_a_genuine_undetermined_at_order_one_in_an_order_two_sweep_resumes(tmp_path):
    """Fig. 2b places its contacts by hand: no order 2 there, so undetermined at order 1 stands."""
    fig2b = Path(__file__).resolve().parents[2] / "derivations" / "fig2b.toml"
    df = symclosure.sweep(fig2b, ["x_1=0..1:2"], resume=tmp_path, margin=False)
    assert df["status"].tolist() == ["undetermined"] * 2 and df["order"].tolist() == [1, 1]
    assert df.loc[0, "reason"].startswith("order 2 needs the contacts given by shapes")
    again = symclosure.sweep(fig2b, ["x_1=0..1:2"], resume=tmp_path, margin=False)
    assert list(again["digest"]) == list(df["digest"])


def test_a_margin_float_that_is_not_the_float_of_the_margin_is_refused(tmp_path):
    """Adversarial finding F14: the float column (the table's, the --plot strip's) is checked like the coordinates'."""
    fig3c = Path(__file__).resolve().parents[2] / "derivations" / "fig3c.toml"  # form-closed, margin 1/4
    df = symclosure.sweep(fig3c, ["x_1=-1..1:3"], resume=tmp_path)
    assert list(df["margin"]) == ["1/4"] * 3 and list(df["margin_float"]) == [0.25] * 3
    rp = tmp_path / "chunk-0000002.json"
    rows = json.loads(rp.read_text())
    rows[0]["margin_float"] = 0.3
    rp.write_text(json.dumps(rows))
    for reverify in (True, False):
        with pytest.raises(InputError, match=r"chunk-0000002\.json: point 2: margin_float 0\.3 is not the float of "
                                             r"margin '1/4'"):
            symclosure.sweep(fig3c, ["x_1=-1..1:3"], resume=tmp_path, reverify=reverify)
