"""The import paths of symclosure 0.1, kept working for one release (see CHANGELOG.md).

``import symclosure.closure`` and the like still work: each old module name
is an alias of the module that now holds its contents, and importing it
warns with a :class:`DeprecationWarning` naming the new home.
"""

from __future__ import annotations

import importlib
import importlib.util
import sys
import types
import warnings

#: old module -> new home(s); names are looked up in the homes in order
ALIASES = {
    "symclosure.exceptions": ("symclosure.errors",),
    "symclosure.numbers": ("symclosure.exact.parse",),
    "symclosure.linalg": ("symclosure.exact.linalg",),
    "symclosure.interval": ("symclosure.exact.interval",),
    "symclosure.exact_sign": ("symclosure.exact.sign",),
    "symclosure.certificate": ("symclosure.core.certificate",),
    "symclosure.cone": ("symclosure.core.cone",),
    "symclosure.propose": ("symclosure.core.propose",),
    "symclosure.closure": ("symclosure.core.dispatch", "symclosure.core.rational"),
    "symclosure.algebraic": ("symclosure.core.algebraic",),
    "symclosure.matrixfile": ("symclosure.core.matrixfile",),
    "symclosure.checker": ("symclosure.verify.rational", "symclosure.verify.result"),
    "symclosure.irrational_checker": ("symclosure.verify.irrational",),
    "symclosure.second_order_checker": ("symclosure.verify.order2",),
    "symclosure.constraints": ("symclosure.order2.constraints", "symclosure.order2.systemfile"),
    "symclosure.curvature": ("symclosure.order2.curvature",),
    "symclosure.second_order": ("symclosure.order2.second_order",),
    "symclosure.higher_order": ("symclosure.order2.neighbours",),
}


class _Alias(types.ModuleType):
    """A stand-in module whose attributes are those of its new homes."""

    def __init__(self, name: str, homes: tuple[str, ...]):
        super().__init__(name, f"Deprecated alias of {', '.join(homes)}.")
        self.__homes = homes

    def __getattr__(self, attr: str):
        if attr.startswith("__"):
            raise AttributeError(attr)
        for home in self.__homes:
            module = importlib.import_module(home)
            if hasattr(module, attr):
                return getattr(module, attr)
        raise AttributeError(f"module {self.__name__!r} has no attribute {attr!r}")


class _Finder:
    """A meta-path finder and loader of the aliases (the protocol, without importlib.abc's cost)."""

    def find_spec(self, fullname, path=None, target=None):
        if fullname not in ALIASES:
            return None
        return importlib.util.spec_from_loader(fullname, self)

    def create_module(self, spec):
        homes = ALIASES[spec.name]
        warnings.warn(f"{spec.name} is deprecated; import from {' / '.join(homes)} instead",
                      DeprecationWarning, stacklevel=2)
        return _Alias(spec.name, homes)

    def exec_module(self, module):
        pass


def install() -> None:
    """Put the alias finder on :data:`sys.meta_path` (once)."""
    if not any(isinstance(f, _Finder) for f in sys.meta_path):
        sys.meta_path.append(_Finder())
