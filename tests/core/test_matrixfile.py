"""Matrix files and API input: exact reading, and a clear error for every bad input."""

from decimal import Decimal
from fractions import Fraction as F

import numpy as np
import pytest
import sympy

from symclosure import FloatInputError, InputError, ShapeError, UnsupportedEntryError, certify
from symclosure.core.matrixfile import read_matrix
from symclosure.exact.parse import parse_exact


def _write(tmp_path, name, text):
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


@pytest.mark.parametrize(
    "text, value",
    [("3", F(3)), ("-7/2", F(-7, 2)), ("0.125", F(1, 8)), ("1e-3", F(1, 1000)), (" +2 / -4 ", F(-1, 2)),
     ("0.1", F(1, 10)), ("2**-3", F(1, 8)), ("1/3 + 1/6", F(1, 2)), (".5", F(1, 2)), ("1E+2", F(100))],
)
def test_exact_strings(text, value):
    assert parse_exact(text) == value


def test_decimal_and_sympy_values_are_exact():
    assert parse_exact(Decimal("0.1")) == F(1, 10)
    assert parse_exact(sympy.Rational(-7, 2)) == F(-7, 2)
    assert parse_exact(np.int64(5)) == F(5)


@pytest.mark.parametrize("value", [0.1, np.float64(0.25), sympy.Float(0.5)])
def test_floats_are_refused_with_the_exact_alternative(value):
    with pytest.raises(FloatInputError, match="float"):
        parse_exact(value)


def test_float_message_names_the_alternative():
    with pytest.raises(FloatInputError, match=r"Pass the string '0.1' or Fraction\(1, 10\)"):
        certify([[0.1, 1]])


def test_float_numpy_array_is_refused():
    with pytest.raises(FloatInputError, match="dtype float64"):
        certify(np.array([[1.0, 0.0]]))


@pytest.mark.parametrize(
    "text, message",
    [("abc", "unknown name 'abc'"), ("nan", "not finite"), ("inf", "not finite"), ("-Infinity", "not finite"),
     ("1/0", "divides by zero"), ("", "empty entry"), ("x+1", "unknown name 'x'"), ("1e99999", "exponent beyond"),
     ("sqrt(-1)", "not a real number"), ("os.system('ls')", "is not an exact number"), ("(1", "cannot read"),
     ("10**10**10", "raises to a power beyond"), ("2**100000", "raises to a power beyond"),
     ("3*1e99999", "exponent beyond"), ("5!", "is not an exact number")],
)
def test_bad_strings(text, message):
    with pytest.raises(InputError, match=message):
        parse_exact(text, "row 0, column 0")


def test_irrational_entry_is_refused_by_the_rational_parser_naming_row_and_column():
    with pytest.raises(UnsupportedEntryError, match=r"row 1, column 2: 'sqrt\(3\)/2' is irrational"):
        parse_exact("sqrt(3)/2", "row 1, column 2")
    # certify takes it on the irrational paths (docs/irrational.rst).
    assert certify([[1, 0, 0], [0, 1, "sqrt(3)/2"]]).verdict.value == "not-form-closed"


@pytest.mark.parametrize(
    "M, error, message",
    [([], ShapeError, "no rows"), ([[]], ShapeError, "row 0 is empty"), ([[1, 2], [3]], ShapeError, "row 1 has 1"),
     ([[True]], InputError, "boolean"), ([[None]], InputError, "NoneType"), ("M", InputError, "expected a matrix"),
     ([1, 2], ShapeError, "row 0 is 1")],
)
def test_bad_matrices(M, error, message):
    with pytest.raises(error, match=message):
        certify(M)


def test_bad_names():
    with pytest.raises(ShapeError, match="2 column names given for 3 columns"):
        certify([[1, 0, 0]], columns=["a", "b"])
    with pytest.raises(InputError, match="'a' is given twice"):
        certify([[1, 0]], columns=["a", "a"])


def test_json_reads_numbers_exactly(tmp_path):
    p = _write(tmp_path, "m.json", '{"M": [[0.1, "1/3"], [1e-3, 10000000000000000000000000000001]], "columns": ["a", "b"]}')
    src = read_matrix(p)
    assert src.matrix == ((F(1, 10), F(1, 3)), (F(1, 1000), F(10**31 + 1)))
    assert src.columns == ("a", "b")


def test_json_huge_integer(tmp_path):
    p = _write(tmp_path, "big.json", '{"M": [[1%s], [-1]]}' % ("0" * 400))
    src = read_matrix(p)
    assert src.matrix[0][0] == 10**400
    assert certify(src.matrix).verdict.value == "form-closed"


@pytest.mark.parametrize(
    "name, text, message",
    [
        ("empty.json", "", "the file is empty"),
        ("ws.json", "  \n", "the file is empty"),
        ("bad.json", "{", "not valid JSON"),
        ("list.json", "[[1]]", "expected a JSON object with key 'M'"),
        ("nokey.json", '{"N": [[1]]}', "unknown key 'N'"),
        ("noM.json", '{"title": "x"}', "missing key 'M'"),
        ("empty_m.json", '{"M": []}', "no rows"),
        ("empty_row.json", '{"M": [[]]}', "row 0 is empty"),
        ("ragged.json", '{"M": [[1, 2], [3]]}', "row 1 has 1 entries"),
        ("nonnum.json", '{"M": [[1, "a"]]}', r"row 0, column 1: unknown name 'a'"),
        ("nan.json", '{"M": [[NaN]]}', "NaN is not an exact number"),
        ("inf.json", '{"M": [[1, Infinity]]}', "Infinity is not an exact number"),
        ("null.json", '{"M": [[1, null]]}', r"row 0, column 1: got null"),
        ("cplx.json", '{"M": [[1, "sqrt(-3)/2"]]}', r"row 0, column 1: 'sqrt\(-3\)/2' is not a real number"),
        ("free.json", '{"M": [[1, "t/2"]]}', r"row 0, column 1: unknown name 't'"),
        ("cols.json", '{"M": [[1, 2]], "columns": ["a"]}', "'columns' has 1 names but there are 2"),
        ("dup.json", '{"M": [[1, 2]], "rows": ["r"], "columns": ["a", "a"]}', "names 'a' twice"),
        ("m.txt", "1,2", "unknown file type '.txt'"),
        ("empty.csv", "# only a comment\n", "no matrix rows"),
        ("ragged.csv", "1,2\n3\n", "line 2: 1 entries; expected 2"),
        ("nonnum.csv", "1,2\n3,abc\n", r"line 2 \(row 1\), column 1: unknown name 'abc'"),
        ("nan.csv", "1,nan\n", "not finite"),
        ("header_only.csv", "a,b\n", "a header line but no matrix rows"),
    ],
)
def test_bad_files_name_the_file_and_place(tmp_path, name, text, message):
    p = _write(tmp_path, name, text)
    with pytest.raises(InputError, match=message) as info:
        read_matrix(p)
    assert str(p) in str(info.value)


def test_irrational_entries_are_read_exactly(tmp_path):
    import sympy

    src = read_matrix(_write(tmp_path, "irr.json", '{"M": [[1, "sqrt(3)/2"], ["cos(pi/3)", 0]]}'))
    assert src.matrix == ((F(1), sympy.sqrt(3) / 2), (F(1, 2), F(0)))
    src = read_matrix(_write(tmp_path, "irr.csv", "1,sqrt(3)/2\n"))
    assert src.matrix == ((F(1), sympy.sqrt(3) / 2),)


def test_missing_file(tmp_path):
    with pytest.raises(InputError, match="no such file"):
        read_matrix(tmp_path / "absent.json")


def test_csv_with_header_and_comments(tmp_path):
    p = _write(tmp_path, "m.csv", "# eq. 47\nu_x, x_1, x_2\n1,-1,0\n-1,0,1\n0,1,-1\n")
    src = read_matrix(p)
    assert src.columns == ("u_x", "x_1", "x_2")
    assert certify(src.matrix, columns=src.columns).free_cone.lineality == ((F(1), F(1), F(1)),)
