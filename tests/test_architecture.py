"""The layout's rules, enforced: no import cycles, no private imports across packages,
one home for exceptions, an independent verifier, and a command line that starts light."""

from __future__ import annotations

import ast
import json
import subprocess
import sys
from pathlib import Path

import networkx as nx
import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "symclosure"
VERIFY_MAY_IMPORT = {"sympy", "flint", "mpmath"}


def _module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _imports(path: Path):
    """(imported module, imported names, line) for every import in the file, relative ones resolved."""
    name = _module_name(path)
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield alias.name, (), node.lineno
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                module = ".".join(base + ([node.module] if node.module else []))
            else:
                module = node.module
            yield module, tuple(a.name for a in node.names), node.lineno


MODULES = {_module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


def _target(module: str, names: tuple) -> list[str]:
    """The symclosure modules an import statement loads."""
    out = []
    if module in MODULES:
        out.append(module)
    for n in names:  # `from symclosure.core import cone` imports the module symclosure.core.cone
        if f"{module}.{n}" in MODULES:
            out.append(f"{module}.{n}")
    return out


def test_the_import_graph_is_acyclic():
    graph = nx.DiGraph()
    for name, path in MODULES.items():
        graph.add_node(name)
        for module, names, _ in _imports(path):
            for target in _target(module, names):
                if target != name and not name.startswith(target + ".") and target != "symclosure":
                    graph.add_edge(name, target)
    cycles = list(nx.simple_cycles(graph))
    assert not cycles, f"import cycles: {cycles[:5]}"


def _package_of(module: str) -> str:
    parts = module.split(".")
    return ".".join(parts[:2]) if len(parts) > 2 or (len(parts) == 2 and module in MODULES
                                                       and MODULES[module].name == "__init__.py") else "symclosure"


def test_no_private_names_are_imported_across_packages():
    bad = []
    for name, path in MODULES.items():
        for module, names, line in _imports(path):
            if not module or not module.startswith("symclosure") or module == "symclosure._legacy":
                continue
            for n in names:
                if n.startswith("_") and not n.startswith("__") and _package_of(module) != _package_of(name):
                    bad.append(f"{path.relative_to(PACKAGE.parent)}:{line}: {n} from {module}")
    assert not bad, "private imports across packages:\n" + "\n".join(bad)


def test_every_public_exception_lives_in_errors():
    bad = []
    for name, path in MODULES.items():
        if name == "symclosure.errors":
            continue
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ClassDef) and not node.name.startswith("_"):
                bases = {ast.unparse(b) for b in node.bases}
                if any(b.endswith(("Error", "Exception", "Undecidable")) for b in bases):
                    bad.append(f"{path.relative_to(PACKAGE.parent)}: class {node.name}")
    assert not bad, "exceptions outside symclosure/errors.py: " + ", ".join(bad)


def test_no_module_shadows_the_standard_library():
    clash = sorted(p.stem for p in PACKAGE.rglob("*.py") if p.stem in sys.stdlib_module_names)
    assert not clash, f"modules named like standard-library ones: {clash}"


def test_the_verifier_imports_nothing_else_of_symclosure():
    bad = []
    for name, path in MODULES.items():
        if not name.startswith("symclosure.verify"):
            continue
        for module, _names, line in _imports(path):
            top = module.split(".")[0]
            if module.startswith("symclosure.verify") or top in sys.stdlib_module_names or top in VERIFY_MAY_IMPORT:
                continue
            if module == "__future__":
                continue
            bad.append(f"{path.relative_to(PACKAGE.parent)}:{line}: import {module}")
    assert not bad, "the verifier imports from outside verify/ and its allowed libraries:\n" + "\n".join(bad)


def _fresh_modules(code: str) -> list[str]:
    done = subprocess.run([sys.executable, "-c", code + "\nimport sys, json; print(json.dumps(sorted(sys.modules)))"],
                          capture_output=True, text=True, check=True)
    return json.loads(done.stdout.splitlines()[-1])


@pytest.mark.parametrize("what", ["symclosure.verify", "symclosure.verify.rational", "symclosure.verify.irrational",
                                  "symclosure.verify.order2"])
def test_importing_the_verifier_loads_no_solver(what):
    loaded = _fresh_modules(f"import {what}")
    ours = [m for m in loaded if m.startswith("symclosure") and not m.startswith("symclosure.verify")]
    assert set(ours) <= {"symclosure", "symclosure._legacy", "symclosure._lazy"}, ours  # the facade only
    heavy = [m for m in loaded if m.split(".")[0] in {"cdd", "scipy", "numpy", "networkx", "matplotlib"}]
    assert not heavy, heavy


def test_the_rational_verifier_needs_no_sympy():
    loaded = _fresh_modules("import symclosure.verify.rational")
    assert not [m for m in loaded if m.split(".")[0] in {"sympy", "flint", "mpmath"}]


def test_the_command_line_parser_loads_no_solver():
    """``symclosure --version`` and ``--help`` build the parser only: no sympy, numpy, scipy, cdd or matplotlib."""
    loaded = _fresh_modules("from symclosure.cli import build_parser\nbuild_parser()")
    heavy = sorted({m.split(".")[0] for m in loaded} & {"sympy", "numpy", "scipy", "cdd", "matplotlib", "networkx",
                                                          "flint"})
    assert not heavy, heavy


def test_the_old_import_paths_still_work_and_warn():
    code = ("import warnings\nwarnings.simplefilter('always')\n"
            "with warnings.catch_warnings(record=True) as w:\n"
            "    from symclosure.closure import certify, rational_pieces\n"
            "    from symclosure.checker import check_report, CheckResult\n"
            "    import symclosure.exceptions as e\n"
            "print(certify([[1], [-1]]).verdict.value, e.InputError.__module__, len(w))")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert done.stdout.split() == ["form-closed", "symclosure.errors", "3"]
