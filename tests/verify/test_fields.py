"""verify/fields.py: the embedded M and the model block of a report are checked or refused (issue 14, item 1)."""

from fractions import Fraction

import pytest

from symclosure.verify.fields import check_fields, check_model, embedded_matrix, same_matrix
from symclosure.verify.rational import check_report

GOOD_MODEL = {"name": "gripper", "file": "g.toml", "sha256": "a" * 64, "configuration": {"x_1": "-1/2",
                                                                                         "theta": "30deg"}}
EQ41 = [["1", "-1", "0"], ["-1", "0", "1"], ["0", "1", "0"], ["0", "0", "-1"]]
REPORT = {"verdict": "form-closed", "order": 1, "g": 3, "constraints": 4,
          "certificate": {"motion": None, "weights": ["1", "1", "1", "1"], "basis_rows": [0, 1, 2]},
          "equality_rows": [0, 1, 2, 3], "free_cone": None, "path": "rational", "M": EQ41, "model": GOOD_MODEL}


def test_a_good_model_block_passes():
    assert check_model(GOOD_MODEL) is None
    assert check_model({k: v for k, v in GOOD_MODEL.items() if k != "file"}) is None  # file is optional
    assert check_fields(REPORT, 4, 3) is None
    assert check_report(EQ41, REPORT).ok


@pytest.mark.parametrize("edit, message", [
    ({"name": 3}, "model.name must be a string"),
    ({"file": ["g.toml"]}, "model.file must be a string"),
    ({"sha256": "A" * 64}, "model.sha256 must be 64 lowercase hexadecimal digits"),
    ({"sha256": "a" * 65}, "model.sha256 must be 64 lowercase hexadecimal digits"),
    ({"configuration": [["x_1", "0"]]}, "model.configuration must be an object"),
    ({"configuration": {"x_1": ""}}, "model.configuration.x_1 must be an exact value"),
    ({"configuration": {"x 1": "0"}}, "model.configuration has the key 'x 1'"),
    ({"configuration": {"x_1": "9" * 100_001}}, "model.configuration.x_1 must be an exact value"),
    ({"owner": "me"}, "model has the unknown key 'owner'"),
])
def test_bad_model_blocks_are_refused(edit, message):
    problem = check_model({**GOOD_MODEL, **edit})
    assert problem is not None and message in problem
    assert message in check_report(EQ41, {**REPORT, "model": {**GOOD_MODEL, **edit}}).problems[0]


def test_model_block_must_be_an_object_with_every_required_key():
    assert "must be an object" in check_model(["gripper"])
    for key in ("name", "sha256", "configuration"):
        assert f"model has no {key}" in check_model({k: v for k, v in GOOD_MODEL.items() if k != key})


def test_a_model_block_without_embedded_m_is_refused():
    report = {k: v for k, v in REPORT.items() if k != "M"}
    assert check_fields(report, 4, 3) == "a report with a model block must embed the M derived from it"


@pytest.mark.parametrize("M, message", [
    ("1 -1 0", "the embedded M must be a non-empty list of non-empty rows"),
    ([], "the embedded M must be a non-empty list of non-empty rows"),
    (EQ41[:3], "the embedded M has 3 rows; expected 4"),
    ([row[:2] for row in EQ41], "the embedded M's row 0 has 2 entries; expected 3"),
    ([[1, -1, 0]] + EQ41[1:], "the embedded M's entry [0][0] is 1; expected an exact number as a string"),
    ([["1", "-1", " "]] + EQ41[1:], "the embedded M's entry [0][2] is ' '"),
])
def test_bad_embedded_m_is_refused(M, message):
    problem = check_fields({**REPORT, "M": M}, 4, 3)
    assert problem is not None and message in problem


def test_embedded_m_must_equal_the_matrix_checked_when_given():
    assert check_fields(REPORT, 4, 3, matrix=EQ41) is None
    exact = [[Fraction(x) for x in row] for row in EQ41]
    assert check_fields(REPORT, 4, 3, matrix=exact) is None  # Fractions compare by value
    other = [row[:] for row in EQ41]
    other[2][0] = "5"
    assert check_fields(REPORT, 4, 3, matrix=other) == (
        "the embedded M is not the matrix checked (entry [2][0] differs: '0' against '5')")


def test_same_matrix_is_exact_and_never_assumes_irrational_equality():
    assert same_matrix([["2/4", "-0"]], [["1/2", "0"]]) is None
    assert same_matrix([["1/0"]], [["1/0"]]) is None  # identical text: the checkers refuse 1/0 themselves
    assert same_matrix([["1/0"]], [["2/0"]]) is not None  # no value: not proved equal
    assert same_matrix([["sqrt(3)/2"]], [["sqrt( 3 )/2"]]) is None
    assert same_matrix([["sqrt(3)/2"]], [["3**(1/2)/2"]]) is not None  # equal, but not proved so here
    assert same_matrix([["1"], ["2"]], [["1"]]) == "2 rows against 1"
    big = "1" + "0" * 5000
    assert same_matrix([[big + "/" + big]], [["1"]]) is None  # beyond Python's int/str default limit


def test_embedded_matrix_reads_or_refuses():
    assert embedded_matrix(REPORT) == EQ41
    with pytest.raises(ValueError, match="the report embeds no M"):
        embedded_matrix({"verdict": "form-closed"})
    with pytest.raises(ValueError, match="non-empty list"):
        embedded_matrix({"M": [[]]})
