"""Write docs/api.rst: every public module of symclosure, grouped by layer.

Run it when a module is added or its ``__all__`` changes:
``.venv/bin/python scripts/gen_api.py``. ``tests/test_docs.py`` fails when the page
misses a public name.
"""
import importlib
import pathlib
import pkgutil

import symclosure

root = pathlib.Path(__file__).resolve().parent.parent / "symclosure"
sections = [
    ("The facade", ["symclosure"]),
    ("Exact numbers (symclosure.exact)", "exact"),
    ("Hand and grasp models (symclosure.model)", "model"),
    ("First order (symclosure.core)", "core"),
    ("Beyond first order (symclosure.order2)", "order2"),
    ("Design sweeps (symclosure.sweep)", "sweep"),
    ("The independent verifier (symclosure.verify)", "verify"),
    ("Catalogues (symclosure.catalogue)", "catalogue"),
    ("LaTeX (symclosure.latex)", "latex"),
    ("The paper audit (symclosure.paper)", "paper"),
    ("Reports, pictures, files, limits and errors", ["symclosure.report", "symclosure.plot", "symclosure.files",
                                                    "symclosure.limits", "symclosure.errors"]),
    ("Command line (symclosure.cli)", "cli"),
]


def main():
    modules = {}
    for info in pkgutil.walk_packages(symclosure.__path__, "symclosure."):
        if not any(p.startswith("_") for p in info.name.split(".")):
            modules[info.name] = importlib.import_module(info.name)

    def own_names(name):
        """Names of __all__ defined here, not re-exported from a submodule."""
        mod = importlib.import_module(name)
        out = []
        for n in getattr(mod, "__all__", ()):
            obj = getattr(mod, n)
            elsewhere = any(other != name and other.startswith(name + ".") and getattr(m, n, None) is obj
                            for other, m in modules.items())
            if not elsewhere:
                out.append(n)
        return out

    out = ["API reference", "=============", "",
           "Every public name of every module, grouped by layer (see :doc:`architecture`).",
           "``tests/test_docs.py`` checks that no name in a module's ``__all__`` is missing here.", ""]
    for title, what in sections:
        if isinstance(what, str):
            d = root / what
            if not d.exists():
                continue
            mods = [f"symclosure.{what}"] + sorted(
                f"symclosure.{what}.{p.stem}" for p in d.glob("*.py") if not p.stem.startswith("_"))
        else:
            mods = what
        out += [title, "-" * len(title), ""]
        for m in mods:
            is_pkg = (root.parent / m.replace(".", "/") / "__init__.py").exists()
            names = own_names(m) if is_pkg else None
            if m == "symclosure":
                names = []  # the facade's names are documented at their homes
            out.append(f".. automodule:: {m}")
            if names is None:
                out += ["   :members:", "   :undoc-members:"]
            elif names:
                out += [f"   :members: {', '.join(names)}", "   :undoc-members:"]
            out.append("")
    (root.parent / "docs" / "api.rst").write_text("\n".join(out))


if __name__ == "__main__":
    main()
