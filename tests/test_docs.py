"""The documentation builds without a warning (its examples run as doctests via --doctest-glob)."""

import subprocess
import sys

from tests.conftest import ROOT


def test_sphinx_builds_the_docs_without_warnings(tmp_path):
    done = subprocess.run(
        [sys.executable, "-m", "sphinx", "-W", "--keep-going", "-q", "-b", "html", str(ROOT / "docs"), str(tmp_path)],
        capture_output=True, text=True,
    )
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "tutorial.html").exists()
