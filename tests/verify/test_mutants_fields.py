"""Tests that kill the mutants of symclosure/verify/fields.py, the check of a report's fields (issue 11).

Every field of a first-order report is checked or refused with one line; each test pins one rule
at its boundary (the last value accepted, the first refused) and the exact message.
docs/mutation.rst gives the kill rate and the equivalent mutants.
"""

from __future__ import annotations

from decimal import Decimal
from fractions import Fraction

import pytest

from symclosure.verify import fields
from symclosure.verify.fields import (MAX_PRECISION_BITS, check_fields, check_model, embedded_matrix,
                                      same_matrix)

M2 = [["1", "-1"], ["-1", "1"], ["0", "1"]]  # n = 3, g = 2
MODEL = {"name": "m", "sha256": "0" * 64, "configuration": {"x": "1/2"}}
BASE = {"verdict": "undetermined", "certificate": {"motion": ["1", "1"], "weights": ["1", "1", "0"]}}


def _check(**edits):
    return check_fields({**BASE, **edits}, 3, 2)


# -- keys, shape, order ------------------------------------------------------------------------------
def test_the_base_report_passes():
    assert _check() is None
    assert check_fields({}, 3, 2) is None


def test_an_unknown_key_is_named_with_the_keys_allowed():
    assert _check(bogus=1, zz=2) == (
        "the report has the unknown key 'bogus'; expected only M, certificate, columns, constraints, "
        "equality_rows, free_cone, g, method, model, notes, order, path, precision, rows, scaling, verdict")


@pytest.mark.parametrize("key, value, message", [
    ("g", 3, "report says g = 3; expected the integer 2 (the columns of M)"),
    ("g", True, "report says g = True; expected the integer 2 (the columns of M)"),
    ("g", 2.0, "report says g = 2.0; expected the integer 2 (the columns of M)"),
    ("constraints", 2, "report says constraints = 2; expected the integer 3 (the rows of M)"),
    ("constraints", "3", "report says constraints = '3'; expected the integer 3 (the rows of M)"),
    ("order", 2, "order is 2; a first-order report has order 1"),
    ("order", True, "order is True; a first-order report has order 1"),
    ("order", Decimal(1), "order is Decimal('1'); a first-order report has order 1"),
])
def test_shape_and_order(key, value, message):
    assert _check(**{key: value}) == message


def test_the_right_shape_and_order_pass():
    assert _check(g=2, constraints=3, order=1) is None


# -- names, free text ---------------------------------------------------------------------------------
@pytest.mark.parametrize("key, value, message", [
    ("columns", ["a"], "columns must be a list of 2 names"),
    ("columns", "ab", "columns must be a list of 2 names"),
    ("columns", ["a", 2], "columns must be a list of 2 names"),
    ("columns", ["a", "b" * 100_001], "columns must be a list of 2 names"),
    ("rows", ["a", "b"], "rows must be a list of 3 names"),
    ("rows", ["a", "b", None], "rows must be a list of 3 names"),
    ("method", 5, "method must be a string"),
    ("method", None, "method must be a string"),
    ("method", "m" * 100_001, "method must be a string"),
    ("notes", "a note", "notes must be a list of strings"),
    ("notes", ["a", 1], "notes must be a list of strings"),
    ("notes", ["n" * 100_001], "notes must be a list of strings"),
])
def test_names_and_text_refused(key, value, message):
    assert _check(**{key: value}) == message


def test_names_and_text_at_their_limit_pass():
    long = "x" * 100_000
    assert _check(columns=["a", long], rows=["r", "s", long], method=long, notes=[long, ""]) is None
    assert _check(columns=None, rows=None, notes=None) is None and _check(notes=[]) is None


@pytest.mark.parametrize("precision, ok", [
    (None, True), (1, True), (53, True), (MAX_PRECISION_BITS, True),
    (0, False), (-1, False), (MAX_PRECISION_BITS + 1, False), (True, False), (53.0, False), ("53", False),
])
def test_precision(precision, ok):
    assert MAX_PRECISION_BITS == 1 << 24
    problem = _check(precision=precision)
    if ok:
        assert problem is None
    else:
        assert problem == "precision must be null or a number of bits up to MAX_PRECISION_BITS = 16777216"


# -- the certificate ------------------------------------------------------------------------------------
def test_a_certificate_key_outside_the_four_is_named():
    cert = {**BASE["certificate"], "a_key": 1, "zeta": 2}
    assert _check(certificate=cert) == (
        "the certificate has the unknown key 'a_key'; expected only basis_rows, motion, pivot_columns, weights")


@pytest.mark.parametrize("verdict, key", [
    ("form-closed", "motion"), ("not-form-closed", "weights"), ("not-form-closed", "basis_rows"),
    ("not-form-closed", "pivot_columns"),
])
def test_a_certificate_entry_the_verdict_does_not_use_is_refused(verdict, key):
    report = {"verdict": verdict, "path": "algebraic", "certificate": {key: [0]}}
    assert check_fields(report, 3, 2) == f"a {verdict} certificate has no {key}"
    report["certificate"][key] = None  # null is the same as absent
    assert check_fields(report, 3, 2) is None


def test_what_a_verdict_uses_and_unknown_verdicts_pass_the_field_check():
    cert = {"motion": ["1"], "weights": ["1"], "basis_rows": [0], "pivot_columns": [0]}
    for verdict in ("undetermined", "bogus", ["form-closed"], None):  # a bad verdict is named by the checkers
        assert check_fields({"verdict": verdict, "path": "algebraic", "certificate": cert}, 3, 2) is None
    assert check_fields({"verdict": "form-closed", "certificate": {"weights": ["1"], "basis_rows": [0]}}, 3, 2) is None
    assert check_fields({"verdict": "not-form-closed", "certificate": {"motion": ["1"]}}, 3, 2) is None
    assert check_fields({"verdict": "form-closed", "certificate": "not an object"}, 3, 2) is None  # named later


def test_pivot_columns_belong_to_the_algebraic_path():
    cert = {"motion": ["1", "1"], "pivot_columns": [0]}
    assert _check(certificate=cert) == "pivot_columns belong to the algebraic path only"  # no path: rational
    assert _check(certificate=cert, path="rational") == "pivot_columns belong to the algebraic path only"
    assert _check(certificate=cert, path="algebraic") is None
    assert _check(certificate={"pivot_columns": None}) is None


# -- embedded M ------------------------------------------------------------------------------------------
def test_the_embedded_m_at_the_size_limits(monkeypatch):
    assert _check(M=M2) is None
    monkeypatch.setattr(fields, "MAX_MATRIX_ENTRIES", 6)
    assert _check(M=M2) is None
    assert check_fields({"M": [["1"] * 7]}, 1, 7) == (
        "the embedded M has 1 x 7 entries, beyond the verifier's limit MAX_MATRIX_ENTRIES")
    with pytest.raises(ValueError, match=r"^the embedded M has 2 x 4 entries, beyond"):
        embedded_matrix({"M": [["1"] * 4, ["1"]]})  # the width of row 0 when no shape is given
    monkeypatch.setattr(fields, "MAX_ENTRY_CHARS", 3)
    assert check_fields({"M": [["1/2", "-1/"]]}, 1, 2) is None
    assert check_fields({"M": [["1/2", "-1/2"]]}, 1, 2) == (
        "the embedded M's entry [0][1] is '-1/2'; expected an exact number as a string")


def test_embedded_rows_of_other_widths_and_shapes():
    assert _check(M=[["1", "2"], ["1"], ["0", "1"]]) == (
        "the embedded M's row 1 has 1 entries; expected 2 (the columns of the matrix checked)")
    assert _check(M=[["1", "2", "3"]] * 3) == (
        "the embedded M's row 0 has 3 entries; expected 2 (the columns of the matrix checked)")
    assert _check(M=[["1", "2"], [], ["0", "1"]]) == "the embedded M must be a non-empty list of non-empty rows"
    assert _check(M=[["1", "2"], "12", ["0", "1"]]) == "the embedded M must be a non-empty list of non-empty rows"
    assert _check(M=M2[:2]) == "the embedded M has 2 rows; expected 3 (the rows of the matrix checked)"
    with pytest.raises(ValueError, match=r"^the embedded M's row 1 has 1 entries; expected 2 "):
        embedded_matrix({"M": [["1", "2"], ["1"]]})
    with pytest.raises(ValueError, match="the report embeds no M"):
        embedded_matrix([["1"]])
    assert embedded_matrix({"M": [["1"], ["2"]]}) == [["1"], ["2"]]


def test_the_embedded_m_compared_with_the_matrix_checked():
    assert check_fields({"M": M2}, 3, 2, matrix=[[1, -1], [Fraction(-2, 2), "1"], ("0", "1")]) is None
    assert check_fields({"M": M2}, 3, 2, matrix=[["1", "-1"], ["-1", "1"], ["0", "2"]]) == (
        "the embedded M is not the matrix checked (entry [2][1] differs: '1' against '2')")


# -- the model block -------------------------------------------------------------------------------------
def test_a_model_block_with_its_m():
    assert _check(M=M2, model=MODEL) is None
    assert _check(M=M2, model={**MODEL, "sha256": "g" * 64}) == (
        "model.sha256 must be 64 lowercase hexadecimal digits (the sha256 of the model file)")
    assert _check(model=MODEL) == "a report with a model block must embed the M derived from it"


@pytest.mark.parametrize("model, message", [
    ({**MODEL, "owner": 1, "zz": 2}, "model has the unknown key 'owner'; expected only configuration, file, name, "
                                     "parameters, sha256"),
    ({"configuration": {}}, "model has no name; expected name, sha256 and configuration"),
    ({"name": "m", "configuration": {}}, "model has no sha256; expected name, sha256 and configuration"),
    ({"name": "m", "sha256": "0" * 64}, "model has no configuration; expected name, sha256 and configuration"),
    ({**MODEL, "name": "n" * 100_001}, "model.name must be a string of at most 100,000 characters"),
    ({**MODEL, "file": 3}, "model.file must be a string of at most 100,000 characters"),
    ({**MODEL, "sha256": 7}, "model.sha256 must be 64 lowercase hexadecimal digits (the sha256 of the model file)"),
    ({**MODEL, "sha256": "0" * 63}, "model.sha256 must be 64 lowercase hexadecimal digits"),
    ({**MODEL, "parameters": []}, "model.parameters must be an object of at most 10,000 parameters"),
    ({**MODEL, "parameters": {"L": 2}}, 'model.parameters.L must be an exact value as a non-empty string (e.g. "3/2")'),
    ({**MODEL, "configuration": {"x": " "}},
     'model.configuration.x must be an exact value as a non-empty string (e.g. "1/2", "30deg")'),
    ({**MODEL, "configuration": {"1x": "0"}},
     "model.configuration has the key '1x'; expected a coordinate name (letters, digits, _)"),
    ({**MODEL, "configuration": {"x" * 201: "0"}}, "model.configuration has the key 'xxxxxxxx"),
])
def test_model_refusals(model, message):
    problem = check_model(model)
    assert problem is not None and problem.startswith(message), problem


def test_model_blocks_at_their_limits(monkeypatch):
    assert check_model({**MODEL, "name": "n" * 100_000, "file": "f" * 100_000}) is None
    assert check_model({**MODEL, "configuration": {"x" * 200: "0", "_y2": "30deg"}, "parameters": {"L": "3/2"}}) is None
    assert check_model({**MODEL, "configuration": {}}) is None
    monkeypatch.setattr(fields, "MAX_CONFIGURATION_ENTRIES", 2)
    assert check_model({**MODEL, "configuration": {"a": "1", "b": "2"}}) is None
    assert check_model({**MODEL, "configuration": {"a": "1", "b": "2", "c": "3"}}) == (
        "model.configuration must be an object of at most 2 coordinates")
    monkeypatch.setattr(fields, "MAX_ENTRY_CHARS", 3)
    assert check_model({**MODEL, "configuration": {"a": "1/2"}}) is None
    assert check_model({**MODEL, "configuration": {"a": "1/20"}}).startswith("model.configuration.a must be")


# -- free cone and scaling ------------------------------------------------------------------------------
def test_a_free_cone_only_on_an_undetermined_report():
    assert _check(free_cone={"lineality": [], "rays": []}) is None
    assert _check(free_cone={"rays": []}) is None
    assert _check(free_cone=None) is None
    assert _check(verdict="form-closed", certificate={}, free_cone={}) == (
        "a form-closed report has no free cone (C = {0} or C has interior points)")
    assert check_fields({"free_cone": {}}, 3, 2) == "a None report has no free cone (C = {0} or C has interior points)"
    for cone in ([], {"lineality": [], "rays": [], "extra": 1}):
        assert _check(free_cone=cone) == "free_cone must be an object with only 'lineality' and 'rays'"


def test_scaling_only_on_the_scaled_path_and_of_the_right_shape():
    good = {"rows": ["1", "2", "3"], "columns": ["1", "1"]}
    assert _check(path="scaled-to-rational", scaling=good) is None
    assert _check(scaling=good) == "scaling belongs to the scaled-to-rational path only"
    assert _check(path="algebraic", scaling=good) == "scaling belongs to the scaled-to-rational path only"
    message = "scaling must be an object with 'rows' (3 entries) and 'columns' (2 entries)"
    for bad in (["1"], {**good, "extra": 1}, {"rows": good["rows"]}, {**good, "rows": "123"},
                {**good, "rows": ["1", "2"]}, {**good, "columns": ("1", "1")}, {**good, "columns": ["1"]}):
        assert _check(path="scaled-to-rational", scaling=bad) == message, bad


# -- same_matrix and its rationals ---------------------------------------------------------------------------
@pytest.mark.parametrize("a, b", [
    ("1/2", "2/4"), (" 1 / 2 ", "1/2"), ("+3", "3"), ("-0", "0"), ("6/3", "2"), (2, "2"), (Fraction(1, 2), "2/4"),
    (Fraction(3), 3), ("sqrt(2)", " sqrt( 2)"), ("-1/2", "-2/4"),
])
def test_equal_entries(a, b):
    assert same_matrix([[a]], [[b]]) is None
    assert same_matrix([[b]], [[a]]) is None


@pytest.mark.parametrize("a, b", [
    ("1/2", "1/3"), ("1/0", "2/0"), ("0/0", "0"), (True, "1"), (True, 1), (1.0, "1"), ("1.0", "1"), ("1/2", "-1/2"),
    ("2**1", "2"), ("sqrt(4)", "2"),
])
def test_unequal_entries(a, b):
    assert same_matrix([[a]], [[b]]) is not None
    assert same_matrix([[b]], [[a]]) is not None


def test_same_matrix_messages():
    assert same_matrix([["1", "2"]], [["1"]]) == "row 0 has 2 entries against 1"
    assert same_matrix([["1"], ["2", "3"]], [["1"], ["2"]]) == "row 1 has 2 entries against 1"
    assert same_matrix([["1"]], [["1"], ["2"]]) == "1 rows against 2"
    long = "7" * 50
    assert same_matrix([["1", long]], [["1", "8"]]) == (
        f"entry [0][1] differs: {repr(long)[:40]}... (52 characters) against '8'")


def test_a_long_rational_is_compared_by_value_up_to_the_entry_limit(monkeypatch):
    big = "1" + "0" * 5000
    assert same_matrix([[big + "/" + big]], [["1"]]) is None
    monkeypatch.setattr(fields, "MAX_ENTRY_CHARS", 5)
    assert same_matrix([["10/20"]], [["1/2"]]) is None
    assert same_matrix([["10/200"]], [["1/20"]]) is not None  # 6 characters: not read as a number


def test_a_model_block_that_is_not_an_object():
    for model in (["gripper"], "gripper", None):
        assert check_model(model) == "model must be an object with name, sha256 and configuration"


def test_both_sides_of_a_difference_are_cut_at_40_characters_and_spaced_rationals_compared_by_value():
    # x_same_matrix__mutmut_21, 22, 26, 27 (echo's default 60, or 41); x__rational__mutmut_9
    a, b = "7" * 39, "8" * 39  # 41 characters with the quotes: one too many
    assert same_matrix([[a]], [[b]]) == (
        f"entry [0][0] differs: {repr(a)[:40]}... (41 characters) against {repr(b)[:40]}... (41 characters)")
    assert same_matrix([["7" * 38]], [["8" * 38]]) == f"entry [0][0] differs: {repr('7' * 38)} against {repr('8' * 38)}"
    assert same_matrix([["1 / 2"]], [["2/4"]]) is None and same_matrix([["- 1/ 2"]], [["-2/4"]]) is None
