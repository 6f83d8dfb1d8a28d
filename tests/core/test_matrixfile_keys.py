"""A matrix JSON file that gives a key twice is refused, not read as its last value (adversarial finding F6)."""

import pytest

from symclosure.cli import main
from symclosure.core.matrixfile import read_matrix
from symclosure.errors import InputError


def test_a_repeated_key_is_refused_in_one_line(tmp_path, capsys):
    p = tmp_path / "dup.json"
    p.write_text('{"M": [[1]], "M": [[1, 0], [-1, 0]]}')
    with pytest.raises(InputError, match=r'dup\.json: the key "M" appears twice in one object$'):
        read_matrix(p)
    assert main(["certify", str(p)]) == 2
    err = capsys.readouterr().err.strip()
    assert err == f'symclosure: error: {p}: the key "M" appears twice in one object', err


def test_distinct_keys_still_load(tmp_path):
    p = tmp_path / "ok.json"
    p.write_text('{"M": [[1, 0], [-1, 0]], "columns": ["a", "b"]}')
    m = read_matrix(p)
    assert m.columns == ("a", "b") and len(m.matrix) == 2
