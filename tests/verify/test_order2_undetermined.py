"""An order-2 "undetermined" needs C != {0} proved at first order (eq. 38): a verified first-order certificate.

ker M_S != {0} does not prove it: the rows outside the support S of the weights can still cut
C = {v : M v >= 0} down to {0} (eq. 37), a grasp form-closed at first order already (adversarial finding F1).
"""

import copy
import json
import subprocess
import sys

import pytest

from symclosure.order2.second_order import certify_second_order
from symclosure.order2.systemfile import loads_system
from symclosure.verify.order2 import check_second_order_report

MISSING = ("an undetermined report needs its first-order certificate (first_order is null): only a verified "
           "nonzero motion v with M v >= 0 proves C != {0} (eq. 38)")

BOX = """
[system]
name = "box"
variables = ["x", "y"]
[[constraint]]
name = "a"
phi = "x"
[[constraint]]
name = "b"
phi = "-x"
[[constraint]]
name = "c"
phi = "y"
[[constraint]]
name = "d"
phi = "-y"
[at]
x = "0"
y = "0"
"""

# the adversary's report (/tmp/adv4/o2_undet_fc.json): weights on a, b only, ker M_S = span (0, 1), reduced
# form [[0]]; but c and d make C = {0}: form-closed at first order
BOX_UNDETERMINED = {
    "verdict": "undetermined", "order": 2,
    "system": {"variables": ["x", "y"], "at": ["0", "0"],
               "constraints": [{"name": "a", "phi": "x"}, {"name": "b", "phi": "-x"},
                               {"name": "c", "phi": "y"}, {"name": "d", "phi": "-y"}]},
    "first_order": None,
    "second_order": {"weights": ["1", "1", "0", "0"], "basis": [["0", "1"]], "reduced_form": [["0"]],
                     "minors": ["0"], "minor_signs": [0], "escape": None}}

# y >= x**4 and y <= -x**4: C = span (1, 0) != {0}; the reduced form is 0, no escape: undetermined at order 2
QUARTIC = """
[system]
name = "quartic"
variables = ["x", "y"]
[[constraint]]
name = "above"
phi = "y - x**4"
[[constraint]]
name = "below"
phi = "-y - x**4"
[at]
x = "0"
y = "0"
"""


@pytest.fixture(scope="module")
def quartic():
    report = certify_second_order(loads_system(QUARTIC, "quartic.toml")).to_json()
    assert (report["verdict"], report["order"]) == ("undetermined", 2)
    assert report["first_order"]["verdict"] == "undetermined"
    return report


@pytest.mark.parametrize("first_order", [True, False])
def test_the_adversarys_box_report_is_refused(first_order):
    r = check_second_order_report(copy.deepcopy(BOX_UNDETERMINED), first_order=first_order)
    assert not r.ok and r.problems == (MISSING,)
    # the order-2 evidence itself checks: only the proof of C != {0} is missing
    assert any(c.startswith("basis Z spans ker M_S (dimension 1") for c in r.checked)


def test_the_box_is_form_closed_at_first_order_and_its_report_says_so():
    report = certify_second_order(loads_system(BOX, "box.toml")).to_json()
    assert (report["verdict"], report["order"]) == ("form-closed", 1)
    assert check_second_order_report(report).ok


def test_a_genuine_undetermined_report_verifies(quartic):
    r = check_second_order_report(copy.deepcopy(quartic))
    assert r.ok, r.problems
    assert any(c.startswith("undetermined at order 2: C != {0} by the first-order motion") for c in r.checked)
    assert any(c.startswith("first-order certificate (undetermined) verified") for c in r.checked)


@pytest.mark.parametrize("first_order", [True, False])
def test_a_genuine_undetermined_report_without_its_first_order_is_refused(quartic, first_order):
    report = copy.deepcopy(quartic)
    report["first_order"] = None
    del report["second_order"]["weights_unique"]  # it needs the first-order equality rows
    r = check_second_order_report(report, first_order=first_order)
    assert not r.ok and r.problems == (MISSING,)


def test_first_order_false_still_verifies_the_motion_of_an_undetermined_report(quartic):
    """first_order=False skips the first-order check, except where undetermined rests on it."""
    report = copy.deepcopy(quartic)
    assert check_second_order_report(report, first_order=False).ok
    report["first_order"]["certificate"]["motion"] = ["0", "0"]
    r = check_second_order_report(report, first_order=False)
    assert not r.ok and r.problems[0].startswith("first-order certificate: "), r.problems
    assert "motion must be nonzero" in r.problems[0]


def test_form_closed_and_not_form_closed_still_stand_on_their_order_two_evidence():
    """first_order null: form-closed (negative definite) and not-form-closed (an escape) are unchanged."""
    fc = {"verdict": "form-closed", "order": 2,
          "system": {"variables": ["x", "y"], "at": ["0", "0"],
                     "constraints": [{"name": "a", "phi": "y - x**2"}, {"name": "b", "phi": "-y - x**2"}]},
          "first_order": None,
          "second_order": {"weights": ["1", "1"], "basis": [["1", "0"]], "reduced_form": [["-4"]],
                           "minors": ["-4"], "minor_signs": [-1], "escape": None}}
    assert check_second_order_report(fc, first_order=False).ok
    text = QUARTIC.replace('phi = "y - x**4"', 'phi = "y - x**2"').replace('phi = "-y - x**4"', 'phi = "-y + 2*x**2"')
    # y >= x**2 and y <= 2 x**2: an escape along y = 3 x**2 / 2
    nfc = certify_second_order(loads_system(text, "q.toml")).to_json()
    assert (nfc["verdict"], nfc["order"]) == ("not-form-closed", 2)
    nfc["first_order"] = None
    nfc["second_order"].pop("weights_unique", None)
    assert check_second_order_report(nfc, first_order=False).ok


def test_check_on_the_command_line_refuses_it_in_one_line(tmp_path):
    (tmp_path / "r.json").write_text(json.dumps(BOX_UNDETERMINED))
    (tmp_path / "box.toml").write_text(BOX)
    for extra in ([], ["--system", str(tmp_path / "box.toml")]):
        p = subprocess.run([sys.executable, "-m", "symclosure.cli", "check", str(tmp_path / "r.json"), *extra],
                           stdin=subprocess.DEVNULL, capture_output=True, text=True, timeout=120)
        assert p.returncode == 1, (p.stdout, p.stderr)
        assert "Traceback" not in p.stderr
        assert p.stdout.splitlines()[0] == f"{tmp_path / 'r.json'}: certificate FAILS: {MISSING}", p.stdout
