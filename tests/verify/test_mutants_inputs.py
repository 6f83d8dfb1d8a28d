"""Tests that kill the mutants of symclosure/verify/inputs.py, the verifier's own readers (issue 11).

Every reader refuses hostile input in one line naming the file, the place and what was expected,
and reads what is valid exactly. Each limit is pinned at its boundary: the large limits through
``monkeypatch`` (the readers look them up at call time), so that no test builds a 10 MB file.
docs/mutation.rst gives the kill rate and the equivalent mutants.
"""

from __future__ import annotations

import csv
import json
import os
import sys
from decimal import Decimal

import pytest

from symclosure.verify import inputs
from symclosure.verify.inputs import (MAX_ECHO, MatrixText, PlanarBodyFile, SystemFile, echo, loads_json,
                                      parse_assignments, read_json, read_matrix, read_system)

SYSTEM = """[system]
variables = ["x", "y"]
[[constraint]]
name = "a"
phi = "y - x**2"
[[constraint]]
phi = "-y"
relative = true
[at]
x = 0
y = "0"
"""


def _refused(fn, *args, match):
    with pytest.raises(ValueError) as exc:
        fn(*args)
    message = str(exc.value)
    assert "\n" not in message, message
    assert match in message, message
    return message


def _file(tmp_path, name, content):
    p = tmp_path / name
    if isinstance(content, bytes):
        p.write_bytes(content)
    else:
        p.write_text(content)
    return p


# -- echo -------------------------------------------------------------------------------------------
def test_echo_cuts_long_inputs_and_never_prints_a_huge_integer():
    assert MAX_ECHO == 60
    assert echo("ab") == "'ab'"
    assert echo("x" * 58) == repr("x" * 58)  # 60 characters with the quotes: whole
    assert echo("x" * 59) == repr("x" * 59)[:60] + "... (61 characters)"
    assert echo(10**50) == str(10**50)  # 167 bits: printed
    assert echo(2**241) == "an integer of about 72 digits"
    assert echo(True) == "True" and echo(None) == "None"
    assert echo("abcdef", limit=3) == "'ab... (8 characters)"


def test_echo_of_an_object_too_large_to_print():
    class Huge:
        def __repr__(self):
            raise ValueError("Exceeds the limit (4300 digits) for integer string conversion")
    assert echo(Huge()) == "a Huge too large to print"


# -- reading files ----------------------------------------------------------------------------------
def test_files_that_are_not_regular_files_are_refused(tmp_path):
    _refused(read_json, tmp_path / "nope.json", "a JSON report", match="nope.json: no such file; expected a JSON report")
    _refused(read_json, tmp_path, "a JSON report", match=f"{tmp_path}: is a directory; expected a JSON report")
    fifo = tmp_path / "r.json"
    os.mkfifo(fifo)
    _refused(read_json, fifo, "a JSON report", match="r.json: not a regular file (a FIFO); expected a JSON report")
    _refused(read_json, "/dev/null", "a report", match="/dev/null: not a regular file (a character device)")


@pytest.mark.skipif(os.geteuid() == 0, reason="root reads files whatever their mode")
def test_an_unreadable_file_is_refused(tmp_path):
    f = _file(tmp_path, "r.json", "{}")
    f.chmod(0)
    _refused(read_json, f, "a report", match="r.json: cannot read (Permission denied); expected a report")


def test_the_file_size_limit_at_its_boundary(tmp_path, monkeypatch):
    monkeypatch.setattr(inputs, "MAX_FILE_BYTES", 10)
    assert read_json(_file(tmp_path, "a.json", "[1, 2, 33]"), "a report") == [1, 2, 33]  # 10 bytes
    _refused(read_json, _file(tmp_path, "b.json", "[1, 2, 333]"), "a report",
             match="b.json: larger than the verifier's limit MAX_FILE_BYTES = 10 bytes; expected a report")


def test_a_large_file_is_read_in_chunks(tmp_path):
    text = json.dumps(["x" * 1000] * 3000)  # 3 MB: more than one 1 MB chunk
    assert read_json(_file(tmp_path, "big.json", text), "a report") == ["x" * 1000] * 3000


def test_text_that_is_not_utf8_is_refused(tmp_path):
    _refused(read_json, _file(tmp_path, "r.json", b'["a", "\xff"]'), "a report",
             match="r.json: not a UTF-8 text file (byte 7); expected a report")


# -- JSON ---------------------------------------------------------------------------------------------
def test_json_depth_at_its_boundary_and_brackets_in_strings():
    assert inputs.MAX_JSON_DEPTH == 64
    assert loads_json("[" * 64 + "]" * 64, "r.json", "a report") is not None
    _refused(loads_json, "[" * 65 + "]" * 65, "r.json", "a report",
             match="r.json: JSON nested 65 deep, beyond the verifier's limit MAX_JSON_DEPTH = 64; expected a report")
    _refused(loads_json, '{"a": ' * 65 + "1" + "}" * 65, "r.json", "a report", match="nested 65 deep")
    inside = "[" * 500 + '"{' * 100 + "\\"  # brackets, quotes and backslashes inside strings do not count
    assert loads_json(json.dumps({"s": inside}), "r.json", "a report") == {"s": inside}
    assert loads_json("[]", "r.json", "a report") == [] and loads_json("7", "r.json", "a report") == 7


def test_json_numbers_are_exact_and_bounded(monkeypatch):
    assert loads_json("[0.1, -3, 12345678901234567890123]", "r", "x") == [
        Decimal("0.1"), -3, 12345678901234567890123]
    big = "9" * 5000  # beyond Python's 4300-digit str limit, within the verifier's
    before = sys.get_int_max_str_digits()
    assert loads_json(f"[{big}, -{big}]", "r", "x") == [10**5000 - 1, 1 - 10**5000]
    assert sys.get_int_max_str_digits() == before  # the limit is restored
    monkeypatch.setattr(inputs, "MAX_INT_DIGITS", 5)
    assert loads_json("[12345, -12345]", "r", "x") == [12345, -12345]
    _refused(loads_json, "[123456]", "r.json", "a report",
             match="r.json: an integer of 6 digits, beyond the verifier's limit MAX_INT_DIGITS = 5; expected a report")
    _refused(loads_json, "[-123456]", "r.json", "a report", match="an integer of 6 digits")


@pytest.mark.parametrize("text, message", [
    ("[NaN]", "r.json: NaN is not an exact number; expected a report"),
    ("[Infinity]", "r.json: Infinity is not an exact number; expected a report"),
    ("[-Infinity]", "r.json: -Infinity is not an exact number; expected a report"),
    ('{"a": 1, "a": 2}', "r.json: the key 'a' appears twice in one object; expected a report"),
    ("{", "r.json: not valid JSON (line 1, column 2: Expecting property name enclosed in double quotes); "
          "expected a report"),
    ('[1,\n 2,]', "r.json: not valid JSON (line 2, column 4: "),
])
def test_json_refusals(text, message):
    _refused(loads_json, text, "r.json", "a report", match=message)


def test_distinct_keys_are_kept():
    assert loads_json('{"a": 1, "b": {"a": 2}}', "r", "x") == {"a": 1, "b": {"a": 2}}


# -- matrix files -------------------------------------------------------------------------------------
def test_a_json_matrix_with_its_names(tmp_path):
    f = _file(tmp_path, "m.JSON", json.dumps({"M": [[1, "-1/2", 0.25], ["sqrt(2)", 0, " 3 "]],
                                             "columns": ["a", "b", "c"], "rows": ["r", "s"],
                                             "title": "t", "source": "s"}))
    assert read_matrix(f) == MatrixText((("1", "-1/2", "1/4"), ("sqrt(2)", "0", "3")), ("a", "b", "c"), ("r", "s"))
    g = _file(tmp_path, "n.json", '{"M": [[1]]}')
    assert read_matrix(g) == MatrixText((("1",),), None, None)


@pytest.mark.parametrize("data, message", [
    ([[1]], "expected a JSON object with key 'M', got list"),
    ({"M": [[1]], "junk": 1}, "unknown key 'junk'; expected M, columns, rows, source, title"),
    ({"rows": ["r"]}, "missing key 'M' (the constraint matrix, a list of rows)"),
    ({"M": [[1]], "title": 5}, "'title' must be a string"),
    ({"M": [[1]], "source": None}, "'source' must be a string"),
    ({"M": []}, "'M' must be a non-empty list of rows"),
    ({"M": "1"}, "'M' must be a non-empty list of rows"),
    ({"M": [1]}, "row 0 is not a non-empty list of entries"),
    ({"M": [[1], []]}, "row 1 is not a non-empty list of entries"),
    ({"M": [[1, 2], [3]]}, "row 1 has 1 entries; expected 2 like row 0"),
    ({"M": [[True]]}, "row 0, column 0: got True; expected a number or an exact string"),
    ({"M": [[1, None]]}, "row 0, column 1: got None; expected a number or an exact string"),
    ({"M": [[1, [2]]]}, "row 0, column 1: got [2]; expected a number or an exact string"),
    ({"M": [["  "]]}, "row 0, column 0: an empty entry; expected an exact number"),
    ({"M": [[1, 2]], "columns": ["a"]}, "'columns' has 1 names for 2 columns of M"),
    ({"M": [[1, 2]], "columns": "ab"}, "'columns' must be a list of non-empty strings"),
    ({"M": [[1, 2]], "columns": ["a", " "]}, "'columns' must be a list of non-empty strings"),
    ({"M": [[1, 2]], "columns": ["a", 2]}, "'columns' must be a list of non-empty strings"),
    ({"M": [[1, 2]], "columns": ["a", "a"]}, "'columns'[1]: 'a' is given twice; names must be unique"),
    ({"M": [[1], [2]], "rows": ["r"]}, "'rows' has 1 names for 2 rows of M"),
    ({"M": [[1], [2], [3]], "rows": ["r", "s", "r"]}, "'rows'[2]: 'r' is given twice; names must be unique"),
])
def test_json_matrix_refusals(tmp_path, data, message):
    f = _file(tmp_path, "m.json", json.dumps(data))
    _refused(read_matrix, f, match=f"{f}: {message}")


def test_decimal_entries_are_exact_and_bounded(tmp_path, monkeypatch):
    f = _file(tmp_path, "m.json", '{"M": [[1e400, -2.50, 1E-3]]}')
    assert read_matrix(f).rows == (("1" + "0" * 400, "-5/2", "1/1000"),)
    monkeypatch.setattr(inputs, "MAX_INT_DIGITS", 400)
    assert read_matrix(f).rows[0][0] == "1" + "0" * 400  # an exponent of exactly 400
    g = _file(tmp_path, "g.json", '{"M": [[1e401]]}')
    _refused(read_matrix, g, match="row 0, column 0: Decimal('1E+401') is not a finite exact number of reasonable size")
    h = _file(tmp_path, "h.json", '{"M": [[1e-401]]}')
    _refused(read_matrix, h, match="is not a finite exact number of reasonable size")


def test_the_entry_length_limit_at_its_boundary(tmp_path, monkeypatch):
    monkeypatch.setattr(inputs, "MAX_ENTRY_CHARS", 5)
    f = _file(tmp_path, "m.json", '{"M": [["1/234", 12345, " 1/23 "]]}')
    assert read_matrix(f).rows == (("1/234", "12345", "1/23"),)
    g = _file(tmp_path, "g.json", '{"M": [["1/2345"]]}')
    _refused(read_matrix, g, match="row 0, column 0: an entry of 6 characters, beyond the verifier's limit "
                                   "MAX_ENTRY_CHARS = 5")
    h = _file(tmp_path, "h.json", '{"M": [[123456]]}')
    _refused(read_matrix, h, match="an entry of 6 characters")


def test_the_matrix_size_limit_at_its_boundary(tmp_path, monkeypatch):
    monkeypatch.setattr(inputs, "MAX_MATRIX_ENTRIES", 6)
    assert len(read_matrix(_file(tmp_path, "a.json", json.dumps({"M": [[1, 2, 3]] * 2}))).rows) == 2
    _refused(read_matrix, _file(tmp_path, "b.json", json.dumps({"M": [[1, 2, 3, 4]] * 2})),
             match="b.json: 2 x 4 entries, beyond the verifier's limit MAX_MATRIX_ENTRIES = 6")
    assert len(read_matrix(_file(tmp_path, "c.csv", "1,2,3\n4,5,6\n")).rows) == 2
    _refused(read_matrix, _file(tmp_path, "d.csv", "1,2,3\n4,5,6\n7,8,9\n"),
             match="d.csv: 3 x 3 entries, beyond the verifier's limit MAX_MATRIX_ENTRIES = 6")


def test_a_big_json_integer_entry_is_kept_whole(tmp_path):
    big = "7" * 5000
    f = _file(tmp_path, "m.json", '{"M": [[' + big + "]]}")
    before = sys.get_int_max_str_digits()
    assert read_matrix(f).rows == ((big,),)
    assert sys.get_int_max_str_digits() == before


def test_a_csv_matrix_with_comments_blank_lines_and_a_header(tmp_path):
    text = "# a comment\n a , b\n\n1, -1/2\n , \n  # another\nsqrt(2),0\n"
    m = read_matrix(_file(tmp_path, "m.csv", text))
    assert m == MatrixText((("1", "-1/2"), ("sqrt(2)", "0")), ("a", "b"), None)
    assert read_matrix(_file(tmp_path, "n.CSV", "1,2\n")) == MatrixText((("1", "2"),), None, None)


@pytest.mark.parametrize("first", ["pi,E", "x,1", "1,2"])
def test_a_first_row_of_constants_or_numbers_is_a_row_not_a_header(tmp_path, first):
    m = read_matrix(_file(tmp_path, "m.csv", first + "\n3,4\n"))
    assert m.column_names is None and m.rows[0] == tuple(first.split(","))


def test_a_header_of_unicode_names(tmp_path):
    m = read_matrix(_file(tmp_path, "m.csv", "θ_1,x'.2\n1,2\n"))
    assert m.column_names == ("θ_1", "x'.2")


@pytest.mark.parametrize("text, message", [
    ("# only a comment\n\n", "no matrix rows found; expected one row of M per line"),
    ("a,b\n", "a header line but no matrix rows"),
    ("1,2\n3\n", "line 2: 1 entries; expected 2 like the first row"),
    ("a,b\n1,2\n\n3,4,5\n", "line 4: 3 entries; expected 2 like the first row"),
    ("1,2\n3,\n", "line 2 (row 1), column 1: an empty entry; expected an exact number"),
    ("a,a\n1,2\n", "'columns'[1]: 'a' is given twice; names must be unique"),
])
def test_csv_matrix_refusals(tmp_path, text, message):
    f = _file(tmp_path, "m.csv", text)
    _refused(read_matrix, f, match=f"{f}: {message}")


def test_a_csv_field_beyond_the_entry_limit_is_refused_and_the_csv_limit_restored(tmp_path):
    before = csv.field_size_limit()
    f = _file(tmp_path, "m.csv", "1,2\n3," + "4" * (inputs.MAX_ENTRY_CHARS + 10) + "\n")
    _refused(read_matrix, f, match=f"{f}: line 2: not valid CSV (field larger than field limit")
    assert csv.field_size_limit() == before
    g = _file(tmp_path, "g.csv", "1," + "2" * inputs.MAX_ENTRY_CHARS + "\n")  # exactly the limit: read
    assert len(read_matrix(g).rows[0][1]) == inputs.MAX_ENTRY_CHARS
    assert csv.field_size_limit() == before


@pytest.mark.parametrize("name, text, message", [
    ("m.txt", "1", "unknown file type '.txt'; expected a .json or .csv matrix file"),
    ("m", "1", "unknown file type '(none)'; expected a .json or .csv matrix file"),
    ("m.json", " \n", "the file is empty; expected a matrix"),
    ("m.csv", "", "the file is empty; expected a matrix"),
])
def test_matrix_files_of_no_matrix(tmp_path, name, text, message):
    f = _file(tmp_path, name, text)
    _refused(read_matrix, f, match=f"{f}: {message}")


# -- constraint-system files ------------------------------------------------------------------------------
def test_a_system_file_is_read_as_text(tmp_path):
    f = _file(tmp_path, "s.toml", SYSTEM.replace("[[constraint]]\nname", "[definitions]\nr = \"x + 1\"\n"
                                                 "[[constraint]]\nname", 1))
    s = read_system(f)
    assert s == SystemFile(("x", "y"), ("a", "phi_2"), ("y - x**2", "-y"), (False, True), (("r", "x + 1"),),
                           ("0", "0"), str(f))
    assert read_system(_file(tmp_path, "b.toml", "[[planar_body.contact]]\nname = 'c'\n")) == PlanarBodyFile(
        str(tmp_path / "b.toml"))


@pytest.mark.parametrize("old, new, message", [
    ("[system]", "[system]\nbogus = 1", "system: unknown key 'bogus'; expected name, notes, source, variables"),
    ('variables = ["x", "y"]', "", "system: missing key 'variables'"),
    ('variables = ["x", "y"]', "variables = []", "system.variables: expected a non-empty array of names"),
    ('variables = ["x", "y"]', 'variables = "xy"', "system.variables: expected a non-empty array of names"),
    ('variables = ["x", "y"]', 'variables = ["x", "1y"]', "system.variables[1] = '1y': expected a name"),
    ('variables = ["x", "y"]', 'variables = ["x", "_y"]', "system.variables[1] = '_y': expected a name"),
    ('variables = ["x", "y"]', 'variables = ["x", 2]', "system.variables[1] = 2: expected a name"),
    ('variables = ["x", "y"]', 'variables = ["x", "y", "x"]',
     "system.variables[2]: 'x' is given twice; variable names must be unique"),
    ('name = "a"', 'name = "phi_2"', "constraint[1].name: 'phi_2' is given twice; constraint names must be unique"),
    ('phi = "y - x**2"', "phi = true", "constraint[0].phi: got True; expected an exact number or an expression"),
    ('phi = "y - x**2"', 'phi = ""', "constraint[0].phi: an empty entry; expected an exact number"),
    ('phi = "y - x**2"', 'phi = "y"\nbogus = 1', "constraint[0]: unknown key 'bogus'; expected name, note, phi, relative"),
    ('phi = "y - x**2"', 'note = "n"', "constraint[0]: missing key 'phi'"),
    ("relative = true", 'relative = "yes"', "constraint[1].relative: expected true or false, got 'yes'"),
    ("y = \"0\"", "", "at: missing value for y"),
    ("y = \"0\"", 'y = "0"\nz = 1', "at: unknown key 'z'; expected x, y"),
    ("y = \"0\"", "y = inf", "at.y: Decimal('Infinity') is not a finite exact number of reasonable size"),
    ("y = \"0\"", "y = [1]", "at.y: got [1]; expected an exact number or an expression as a string"),
    ("[at]", "[at.q]", "at: unknown key 'q'; expected x, y"),
])
def test_system_file_refusals(tmp_path, old, new, message):
    assert old in SYSTEM
    f = _file(tmp_path, "s.toml", SYSTEM.replace(old, new, 1))
    _refused(read_system, f, match=f"{f}: {message}")


@pytest.mark.parametrize("text, message", [
    ("[system\n", "not valid TOML (Expected ']' at the end of a table declaration"),
    ("a = " + "[" * 1000 + "]" * 1000 + "\n", "TOML nested too deeply"),
    ("a = " + "9" * 5000 + "\n", "not readable TOML ('Exceeds the limit (4300 digits)"),
    ("bogus = 1\n", "unknown key 'bogus'; expected at, constraint, definitions, heuristic, planar_body, system"),
    ("[definitions]\nr = 1\n", "system: expected a table"),
    (SYSTEM + "[[constraint]]\n", "constraint[2]: missing key 'phi'"),
    (SYSTEM.replace("[[constraint]]", "[[constraintx]]"), "unknown key 'constraintx'"),
    ('[system]\nvariables = ["x"]\n[at]\nx = 0\n', "constraint: expected one or more [[constraint]] tables"),
    ('[system]\nvariables = ["x"]\nconstraint = 5\n', "system: unknown key 'constraint'"),
    ('[system]\nvariables = ["x"]\ndefinitions = 5\n', "system: unknown key 'definitions'"),
    ('definitions = 5\n[system]\nvariables = ["x"]\n', 'definitions: expected a table of name = "expression"'),
    ('[definitions]\nx = "1"\n' + SYSTEM, "definitions.'x': expected a new name (not a variable)"),
    ('[definitions]\n_r = "1"\n' + SYSTEM, "definitions.'_r': expected a new name (not a variable)"),
    ('[definitions]\n"1r" = "1"\n' + SYSTEM, "definitions.'1r': expected a new name (not a variable)"),
    ('[definitions]\nr = true\n' + SYSTEM, "definitions.r: got True; expected an exact number or an expression"),
    ("constraint = 5\n" + SYSTEM.replace("[[constraint]]\nname = \"a\"\nphi = \"y - x**2\"\n[[constraint]]\n"
                                         "phi = \"-y\"\nrelative = true\n", ""),
     "constraint: expected one or more [[constraint]] tables with name and phi"),
])
def test_system_file_refusals_of_the_whole_file(tmp_path, text, message):
    f = _file(tmp_path, "s.toml", text)
    _refused(read_system, f, match=f"{f}: {message}")


# -- --at assignments ---------------------------------------------------------------------------------------
def test_assignments_are_parsed_and_kept_as_text():
    assert parse_assignments(["x=1/2, y = 0", "z=sqrt(2)"], ["x", "y", "z"]) == {"x": "1/2", "y": "0", "z": "sqrt(2)"}
    assert parse_assignments(None, ["x"]) == {} and parse_assignments([" , "], ["x"]) == {}
    assert parse_assignments(["x=a=b"], ["x"]) == {"x": "a=b"}


@pytest.mark.parametrize("items, message", [
    (["x"], "--at 'x': expected name=value, e.g. x_1=1/2"),
    (["x="], "--at 'x=': expected name=value"),
    (["=1"], "--at '=1': expected name=value"),
    (["1x=1"], "--at '1x=1': expected name=value"),
    (["q=1"], "--at: unknown variable 'q'; expected one of x, y"),
    (["x=1", "x=2"], "--at: x is given twice"),
])
def test_assignment_refusals(items, message):
    _refused(parse_assignments, items, ["x", "y"], match=message)


def test_assignment_refusals_name_the_place():
    _refused(parse_assignments, ["q=1"], ["x"], "f.toml: --at", match="f.toml: --at: unknown variable 'q'")
    _refused(parse_assignments, ["x=" + "1" * 200_000], ["x"], match="--at x: an entry of 200,000 characters")


# -- survivors of the first mutmut run (docs/mutation.rst) ------------------------------------------------
def test_echo_prints_an_integer_of_exactly_four_times_the_limit_in_bits():
    # x_echo__mutmut_4 (>= 4 * limit): 2**239 has 240 bits, so it is printed (cut), not summarised
    assert echo(2**239) == repr(2**239)[:60] + "... (72 characters)"
    assert echo(2**240) == "an integer of about 72 digits"


def test_the_default_descriptions_name_what_was_expected(tmp_path):
    # x_read_json__mutmut_1..6, 14; x_read_matrix__mutmut_18, 21, 22; x_read_system__mutmut_5, 8..10
    missing = tmp_path / "r.json"
    _refused(read_json, missing, match=f"{missing}: no such file; expected a JSON report")
    bad = _file(tmp_path, "b.json", "[1,")
    _refused(read_json, bad, match=f"{bad}: not valid JSON (line 1, column 4: Expecting value); expected a JSON report")
    _refused(read_json, bad, "a thing", match=f"{bad}: not valid JSON (line 1, column 4: Expecting value); expected a thing")
    m = _file(tmp_path, "m.json", b'{"M": [["\xff"]]}')
    _refused(read_matrix, m, match=f"{m}: not a UTF-8 text file (byte 9); expected a matrix file")
    s = _file(tmp_path, "s.toml", b"a = '\xff'")
    _refused(read_system, s, match=f"{s}: not a UTF-8 text file (byte 5); expected a TOML constraint-system file")


def test_invalid_json_in_a_matrix_file_names_the_file_and_a_matrix_file(tmp_path):
    # x__matrix_json__mutmut_3, 4, 8, 9
    f = _file(tmp_path, "m.json", '{"M": [[1]]')
    _refused(read_matrix, f, match=f"{f}: not valid JSON (line 1, column 12: Expecting ',' delimiter); "
                                   "expected a matrix file")


def test_the_file_is_opened_without_blocking_and_closed_on_exec(tmp_path, monkeypatch):
    # x__read_bytes__mutmut_10, 16, 17 (no O_CLOEXEC: the descriptor would leak into a subprocess)
    seen = []
    real = os.open

    def spy(path, flags, *args):
        seen.append(flags)
        return real(path, flags, *args)

    monkeypatch.setattr(os, "open", spy)
    assert read_json(_file(tmp_path, "r.json", "[1]")) == [1]
    assert seen and seen[0] & os.O_NONBLOCK and seen[0] & os.O_CLOEXEC and not seen[0] & (os.O_WRONLY | os.O_RDWR)


@pytest.mark.parametrize("error, message", [
    (IsADirectoryError(21, "Is a directory"), "r.json: is a directory; expected a report"),
    (PermissionError(13, "Permission denied"), "r.json: cannot read (Permission denied); expected a report"),
    (OSError("no errno"), "r.json: cannot read (no errno); expected a report"),
])
def test_errors_opening_a_file_are_one_line(tmp_path, monkeypatch, error, message):
    # x__read_bytes__mutmut_20, 21, 22 (root, running the tests, may open any file: the error is simulated)
    def refuse(*args):
        raise error

    monkeypatch.setattr(os, "open", refuse)
    _refused(read_json, tmp_path / "r.json", "a report", match=message)


def test_an_error_while_reading_is_one_line_and_the_file_is_closed(tmp_path, monkeypatch):
    closed = []
    real_close = os.close

    def fail(fd, n):
        raise OSError(5, "Input/output error")

    monkeypatch.setattr(os, "read", fail)
    monkeypatch.setattr(os, "close", lambda fd: closed.append(fd) or real_close(fd))
    _refused(read_json, _file(tmp_path, "r.json", "[1]"), "a report",
             match="r.json: cannot read (Input/output error); expected a report")
    assert len(closed) == 1


def test_a_file_of_an_unlisted_kind_is_named_as_not_regular(tmp_path, monkeypatch):
    # x__read_bytes__mutmut_31, 33, 35, 36: a kind outside _KINDS (a symbolic link cannot reach fstat; simulated)
    import stat

    real = os.fstat
    monkeypatch.setattr(os, "fstat", lambda fd: os.stat_result((stat.S_IFLNK | 0o644,) + tuple(real(fd))[1:]))
    _refused(read_json, _file(tmp_path, "r.json", "[1]"), "a report",
             match="r.json: not a regular file (not a regular file); expected a report")


def test_a_file_one_byte_over_the_limit_is_refused_when_the_limit_is_a_whole_chunk(tmp_path, monkeypatch):
    # x__read_bytes__mutmut_39 (while size < MAX_FILE_BYTES): with the limit at one 1 MiB chunk, a file of
    # one byte more would be read as its first MiB only and accepted, truncated
    monkeypatch.setattr(inputs, "MAX_FILE_BYTES", 1 << 20)
    body = "[" + " " * ((1 << 20) - 2) + "]"
    assert read_json(_file(tmp_path, "a.json", body), "a report") == []  # exactly the limit
    _refused(read_json, _file(tmp_path, "b.json", body + " "), "a report",
             match="b.json: larger than the verifier's limit MAX_FILE_BYTES = 1,048,576 bytes")


def test_json_nested_beyond_the_parser_is_refused_in_one_line(monkeypatch):
    # x_loads_json__mutmut_17: with MAX_JSON_DEPTH lifted, the parser's own recursion limit is the last guard
    monkeypatch.setattr(inputs, "MAX_JSON_DEPTH", 10**7)
    _refused(loads_json, "[" * 200_000 + "]" * 200_000, "r.json", "a report",
             match="r.json: JSON nested too deeply; expected a report")


def test_the_csv_field_limit_leaves_room_for_one_space_each_side(tmp_path, monkeypatch):
    # x__matrix_csv__mutmut_8 (MAX_ENTRY_CHARS + 3)
    monkeypatch.setattr(inputs, "MAX_ENTRY_CHARS", 5)
    assert read_matrix(_file(tmp_path, "a.csv", "1, 12345 \n")).rows == (("1", "12345"),)
    _refused(read_matrix, _file(tmp_path, "b.csv", "1,1234567\n"), match="column 1: an entry of 7 characters")
    _refused(read_matrix, _file(tmp_path, "c.csv", "1,12345678\n"),
             match="line 1: not valid CSV (field larger than field limit (7); the verifier's limit MAX_ENTRY_CHARS = 5)")


def test_a_system_file_without_at_names_the_first_missing_value(tmp_path):
    # x_read_system__mutmut_178, 180 (no [at] table read as None: 'expected a table')
    f = _file(tmp_path, "s.toml", SYSTEM.split("[at]")[0])
    _refused(read_system, f, match=f"{f}: at: missing value for x")


def test_an_empty_assignment_between_two_is_skipped_not_the_end():
    # x_parse_assignments__mutmut_10 (break)
    assert parse_assignments(["x=1, ,y=2", "z=3"], ["x", "y", "z"]) == {"x": "1", "y": "2", "z": "3"}
    assert parse_assignments(["x=1,", "y=2"], ["x", "y"]) == {"x": "1", "y": "2"}
