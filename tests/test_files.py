"""symclosure.files: the one safe reader of input files and the all-or-none writer."""

import os

import pytest

from symclosure import limits
from symclosure.errors import InputError, LimitError
from symclosure.files import read_text, write_outputs


def test_a_regular_utf8_file_is_read(tmp_path):
    f = tmp_path / "m.json"
    f.write_text('{"M": [[1]]}', encoding="utf-8")
    assert read_text(f, "a matrix file") == '{"M": [[1]]}'


@pytest.mark.parametrize("target, kind", [("/dev/zero", "character device"), ("/dev/urandom", "character device")])
def test_devices_and_symlinks_to_them_are_refused(tmp_path, target, kind):
    link = tmp_path / "m.json"
    link.symlink_to(target)
    with pytest.raises(InputError, match=f"m.json: not a regular file \\(a {kind}\\); expected a matrix file"):
        read_text(link, "a matrix file")


def test_a_fifo_is_refused_without_waiting_for_a_writer(tmp_path):
    fifo = tmp_path / "m.json"
    os.mkfifo(fifo)
    with pytest.raises(InputError, match="not a regular file \\(a FIFO\\)"):
        read_text(fifo, "a matrix file")


def test_directories_missing_and_binary_files(tmp_path):
    with pytest.raises(InputError, match="is a directory; expected a model"):
        read_text(tmp_path, "a model")
    with pytest.raises(InputError, match="no such file; expected a model"):
        read_text(tmp_path / "nope.toml", "a model")
    b = tmp_path / "b.toml"
    b.write_bytes(b"\xff\xfe\x00")
    with pytest.raises(InputError, match="not a UTF-8 text file \\(byte 0\\)"):
        read_text(b, "a model")


def test_a_file_over_the_size_limit_is_refused_by_name(tmp_path):
    f = tmp_path / "big.csv"
    f.write_bytes(b"1," * 100)
    with pytest.raises(LimitError, match="larger than the input limit of 10 bytes"):
        read_text(f, "a matrix file", max_bytes=10)
    assert limits.MAX_INPUT_BYTES >= 1_000_000


def test_outputs_are_written_all_or_none(tmp_path, monkeypatch):
    a, b = tmp_path / "a.png", tmp_path / "b.pdf"
    assert write_outputs({a: b"png", b: "pdf"}) == [a, b]
    assert a.read_bytes() == b"png" and b.read_text() == "pdf"
    a.unlink(), b.unlink()

    real_replace = os.replace
    calls = []

    def failing_replace(src, dst):  # the second rename fails: the first output must not stay behind
        calls.append(dst)
        if len(calls) == 2:
            raise OSError(28, "No space left on device")
        real_replace(src, dst)

    monkeypatch.setattr(os, "replace", failing_replace)
    with pytest.raises(InputError, match="b.pdf: cannot write \\(No space left on device\\)"):
        write_outputs({a: b"png", b: b"pdf"})
    assert list(tmp_path.iterdir()) == []  # neither output, no temporary file


def test_a_write_error_names_the_file_and_leaves_nothing(tmp_path):
    a = tmp_path / "a.png"
    missing = tmp_path / "no" / "b.pdf"
    with pytest.raises(InputError, match="b.pdf: cannot write"):
        write_outputs({a: b"png", missing: b"pdf"})
    assert list(tmp_path.iterdir()) == []


def test_outputs_honour_the_umask(tmp_path):
    old = os.umask(0o022)
    try:
        (p,) = write_outputs({tmp_path / "d.tex": "x"})
    finally:
        os.umask(old)
    assert p.stat().st_mode & 0o777 == 0o644
