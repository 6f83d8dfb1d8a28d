"""A free cone whose lineality does not span ker M is refused (adversarial finding F13, issue 11).

The rank proof of the irrational checker takes a float pivot search to choose a (g - k)-minor of M
and proves it nonzero exactly. When the float matrix has rank below g - k the search returns a
smaller minor; proving *that* nonzero proves nothing about rank M >= g - k.
"""

import copy
import json
from pathlib import Path

import pytest

from symclosure.verify.irrational import check_irrational_report

DATA = Path(__file__).parent / "data"


def _report(name):
    return json.loads((DATA / name).read_text())


@pytest.mark.parametrize("name", ["eq55_irrational.report.json"])
def test_genuine_free_cone_verifies(name):
    r = _report(name)
    assert check_irrational_report(r["M"], r).ok


@pytest.mark.parametrize("rays", [[], [["0", "0", "1"], ["0", "0", "-1"]]])
def test_empty_lineality_on_a_line_of_motions_is_refused(rays):
    # eq. 55 (entries in sqrt(3)), scaled to rational: ker M is the line psi_z (M's third column is 0), so C's lineality is that line.
    r = copy.deepcopy(_report("eq55_irrational.report.json"))
    r["free_cone"] = {"lineality": [], "rays": rays}
    res = check_irrational_report(r["M"], r)
    assert not res.ok
    assert "rank M = g - (number of lineality vectors) is not proved" in res.problems[0]


def test_algebraic_path_eq47_without_lineality_is_refused():
    # eq. 47 on the algebraic path: M = [[1,-1,0],[-1,0,1],[0,1,-1]] has rank 2, ker M = span (1, 1, 1).
    M = [["1", "-1", "0"], ["-1", "0", "1"], ["0", "1", "-1"]]
    r = {"verdict": "undetermined", "order": 1, "g": 3, "constraints": 3, "columns": ["u_x", "x_1", "x_2"],
         "rows": ["a", "b", "c"], "certificate": {"motion": ["1", "1", "1"], "weights": ["1", "1", "1"],
                                                  "basis_rows": None},
         "equality_rows": [0, 1, 2], "path": "algebraic", "free_cone": {"lineality": [["1", "1", "1"]], "rays": []}}
    assert check_irrational_report(M, r).ok
    r["free_cone"] = {"lineality": [], "rays": []}
    res = check_irrational_report(M, r)
    assert not res.ok and "not proved" in res.problems[0]
