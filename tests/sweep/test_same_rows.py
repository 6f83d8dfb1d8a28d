"""The sweep's speed work changes no result (issue 13, speed): every row, digest included, equals the row
recorded before it.

``data/golden/rows.json`` was written with ``python tests/sweep/test_same_rows.py --write`` by the
code of commit 231de2b with the three files of the speed work (sweep/point.py, model/evaluate.py,
core/margin.py) as they were at 505df06, on the model files copied beside it (copies, so that an
edit of ``derivations/`` does not move the digests, which include each file's SHA-256). A
row's digest is the SHA-256 of the point's full report (M's exact texts, both certificates, the
margin with its primal and dual): equal digests mean equal reports. Covered: irrational M on the
algebraic path with margins (Fig. 3d, jaws following the box, Fig. 4 at 60 deg), order 2 where
order 1 is undetermined, infeasible points, four-bar loops with rational M (SARAH-like), a design
parameter axis (width), rational form-closed margins (Fig. 3c).

If a deliberate change of the reports (a method label, a new field) makes this fail, re-record the
rows with ``--write`` and say so in the commit.
"""

import json
import sys
from pathlib import Path

import pytest

GOLDEN = Path(__file__).parent / "data" / "golden"
CASES = {
    "fig3d": ("fig3d.toml", ["u_x=-1/2..1/2:5"], ["x_1=u_x-1", "x_2=u_x+1"]),
    "fig3d_fixed": ("fig3d.toml", ["u_x=-1/10..1/10:3"], []),
    "sarah": ("sarah_like.toml", ["theta_1_1=tan_half:4/5..6/5:2"], []),
    "fig3c": ("fig3c.toml", ["x_1=-1..1:3"], []),
    "width": ("fig3d_width.toml", ["width=2..3:2", "u_x=0..1/10:2"], ["x_1=u_x-1", "x_2=u_x+1"]),
    "fig4": ("fig4.toml", ["theta_1_1=60deg..90deg:2"], []),
}


def _rows(case: str) -> list[dict]:
    from symclosure.sweep.driver import plan
    from symclosure.sweep.point import evaluate_point

    name, axes, at = CASES[case]
    spec, _ = plan(str(GOLDEN / name), axes, at=at)
    return [evaluate_point(spec, i)[0] for i in range(len(spec.grid))]


@pytest.mark.parametrize("case", sorted(CASES))
def test_rows_equal_the_rows_recorded_before_the_speed_work(case):
    recorded = json.loads((GOLDEN / "rows.json").read_text(encoding="utf-8"))[case]
    rows = _rows(case)
    assert len(rows) == len(recorded) > 0
    assert {r["status"] for r in recorded} - {"infeasible"}  # at least one verdict per case
    for now, before in zip(rows, recorded):
        changed = {k: (before.get(k), now.get(k)) for k in set(now) | set(before) if now.get(k) != before.get(k)}
        assert not changed, f"{case}, point {before['index']}: {changed}"


def test_the_cases_cover_what_the_docstring_says():
    recorded = json.loads((GOLDEN / "rows.json").read_text(encoding="utf-8"))
    rows = [r for c in recorded.values() for r in c]
    assert {r["path"] for r in rows} >= {"algebraic", "rational"}
    assert {r["status"] for r in rows} >= {"form-closed", "not-form-closed", "infeasible"}
    assert any(r["order"] == 2 for r in rows) and any(r["margin"] and "sqrt" in r["margin"] for r in rows)


if __name__ == "__main__" and sys.argv[1:] == ["--write"]:
    out = {case: _rows(case) for case in sorted(CASES)}
    (GOLDEN / "rows.json").write_text(json.dumps(out, sort_keys=True, indent=1) + "\n", encoding="utf-8")
