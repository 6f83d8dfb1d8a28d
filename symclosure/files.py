"""Reading input files and writing outputs safely: the one place symclosure touches the file system.

Every input file is hostile until read: :func:`read_text` refuses what is not
a regular file (a FIFO, a device such as ``/dev/zero`` or a symlink to one,
a directory), files over :data:`symclosure.limits.MAX_INPUT_BYTES`, and text
that is not UTF-8, each with one line naming the file and what was expected.
:func:`write_outputs` writes several outputs all or none.

>>> read_text("/dev/zero", "a matrix file")
Traceback (most recent call last):
  ...
symclosure.errors.InputError: /dev/zero: not a regular file (a character device); expected a matrix file
"""

from __future__ import annotations

import contextlib
import os
import stat
import tempfile
import tomllib
from pathlib import Path

from symclosure import limits
from symclosure.errors import InputError, LimitError

__all__ = ["parse_toml", "read_text", "read_toml_tables", "write_outputs"]

_KINDS = {stat.S_IFIFO: "a FIFO", stat.S_IFCHR: "a character device", stat.S_IFBLK: "a block device",
          stat.S_IFSOCK: "a socket", stat.S_IFDIR: "a directory"}


def read_text(path, what: str, max_bytes: int | None = None) -> str:
    """The UTF-8 text of the regular file ``path``; ``what`` names what was expected in errors."""
    where = str(path)
    limit = limits.MAX_INPUT_BYTES if max_bytes is None else max_bytes
    try:
        # O_NONBLOCK: opening a FIFO must not wait for a writer; fstat then refuses it.
        fd = os.open(where, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
    except FileNotFoundError:
        raise InputError(f"{where}: no such file; expected {what}") from None
    except IsADirectoryError:
        raise InputError(f"{where}: is a directory; expected {what}") from None
    except OSError as exc:
        raise InputError(f"{where}: cannot read ({exc.strerror or exc}); expected {what}") from None
    mode = os.fstat(fd).st_mode
    if not stat.S_ISREG(mode):
        os.close(fd)
        kind = _KINDS.get(stat.S_IFMT(mode), "not a regular file")
        if stat.S_ISDIR(mode):
            raise InputError(f"{where}: is a directory; expected {what}")
        raise InputError(f"{where}: not a regular file ({kind}); expected {what}")
    with os.fdopen(fd, "rb") as fh:
        data = fh.read(limit + 1)
    if len(data) > limit:
        raise LimitError(f"{where}: larger than the input limit of {limit:,} bytes "
                         f"(symclosure.limits.MAX_INPUT_BYTES); expected {what}")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise InputError(f"{where}: not a UTF-8 text file (byte {exc.start}); expected {what}") from None


def parse_toml(text: str, where, **options) -> dict:
    """``tomllib.loads(text, **options)``, or one InputError line naming ``where``.

    Refused: text that is not TOML, TOML nested too deeply for Python's parser
    (a RecursionError), and an integer beyond Python's int/str conversion limit
    (a ValueError): never a traceback.

    >>> parse_toml("n = " + "9" * 5000, "big.toml")
    Traceback (most recent call last):
      ...
    symclosure.errors.InputError: big.toml: not readable TOML (an integer of more than 4,300 digits)
    >>> parse_toml("a = " + "[" * 3000 + "]" * 3000, "deep.toml")
    Traceback (most recent call last):
      ...
    symclosure.errors.InputError: deep.toml: TOML nested too deeply
    """
    import sys

    try:
        return tomllib.loads(text, **options)
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"{where}: not valid TOML ({exc})") from None
    except RecursionError:
        raise InputError(f"{where}: TOML nested too deeply") from None
    except ValueError as exc:  # an integer of too many digits (Python's int/str limit); a hook's refusal
        text = str(exc)
        if "integer string conversion" in text:
            text = f"an integer of more than {sys.get_int_max_str_digits():,} digits"
        raise InputError(f"{where}: not readable TOML ({text[:200]})") from None


def read_toml_tables(path, key: str) -> list:
    """The ``[[key]]`` tables of a TOML file that holds nothing else (claims, paper comparisons).

    Errors are one line naming the file: unreadable, not TOML, or other content than ``[[key]]`` tables.
    """
    data = parse_toml(read_text(path, f"a TOML file of [[{key}]] tables"), path)
    tables = data.get(key)
    if not isinstance(tables, list) or set(data) != {key}:
        raise InputError(f"{path}: expected only [[{key}]] tables")
    return tables


def write_outputs(outputs: dict) -> list[Path]:
    """Write ``{path: bytes or str}`` all or none: each goes to a temporary file beside it, then all are renamed.

    If any write fails, no output is left behind (earlier ones are removed) and
    an :class:`InputError` names the file.
    """
    done: list[tuple[Path, str]] = []
    renamed: list[Path] = []
    try:
        for path, content in outputs.items():
            path = Path(path)
            data = content.encode("utf-8") if isinstance(content, str) else content
            try:
                fd, tmp = tempfile.mkstemp(dir=path.parent if str(path.parent) else ".", prefix=f".{path.name}.",
                                           suffix=".part")
            except OSError as exc:
                raise InputError(f"{path}: cannot write ({exc.strerror or exc})") from None
            done.append((path, tmp))
            try:
                with os.fdopen(fd, "wb") as fh:
                    fh.write(data)
                umask = os.umask(0)
                os.umask(umask)
                os.chmod(tmp, 0o666 & ~umask)
            except OSError as exc:
                raise InputError(f"{path}: cannot write ({exc.strerror or exc})") from None
        for path, tmp in done:
            try:
                os.replace(tmp, path)
            except OSError as exc:
                raise InputError(f"{path}: cannot write ({exc.strerror or exc})") from None
            renamed.append(path)
        return [p for p, _ in done]
    except BaseException:
        for path in renamed:  # a rename failed part-way: take back the outputs already in place
            with contextlib.suppress(OSError):
                os.unlink(path)
        for _path, tmp in done:
            with contextlib.suppress(OSError):
                os.unlink(tmp)
        raise
