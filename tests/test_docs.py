"""The documentation builds without a warning, and its API page covers every public name.

(The .rst examples run as doctests through --doctest-glob.)"""

import importlib
import pkgutil
import posixpath
import subprocess
import sys

import pytest

import symclosure
from tests.conftest import ROOT


@pytest.fixture(scope="module")
def built_docs(tmp_path_factory):
    out = tmp_path_factory.mktemp("html")
    done = subprocess.run(
        [sys.executable, "-m", "sphinx", "-W", "--keep-going", "-q", "-b", "html", str(ROOT / "docs"), str(out)],
        capture_output=True, text=True,
    )
    assert done.returncode == 0, done.stderr
    return out


@pytest.mark.slow
def test_sphinx_builds_the_docs_without_warnings(built_docs):
    assert (built_docs / "tutorial.html").exists()
    assert (built_docs / "architecture.html").exists()


def _modules():
    out = {}
    for info in pkgutil.walk_packages(symclosure.__path__, "symclosure."):
        if not any(part.startswith("_") for part in info.name.split(".")):
            out[info.name] = importlib.import_module(info.name)
    return out


@pytest.mark.slow
def test_the_api_page_covers_every_public_name(built_docs):
    """Every name in every public module's ``__all__`` is documented, there or where the same object lives."""
    from sphinx.util.inventory import InventoryFile

    with open(built_docs / "objects.inv", "rb") as fh:
        inventory = InventoryFile.load(fh, "", posixpath.join)
    documented = set()
    for kind in ("py:function", "py:class", "py:data", "py:exception", "py:attribute", "py:module"):
        documented |= set(inventory.get(kind, {}))
    modules = _modules()
    missing = []
    for name, module in modules.items():
        for attr in getattr(module, "__all__", ()):
            obj = getattr(module, attr)
            homes = [name] + [other for other, m in modules.items() if getattr(m, attr, None) is obj]
            if not any(f"{home}.{attr}" in documented for home in homes):
                missing.append(f"{name}.{attr}")
    assert not missing, f"public names missing from docs/api.rst: {missing}"
