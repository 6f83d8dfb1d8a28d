"""Names of a package loaded on first use (PEP 562), so that importing the package stays cheap."""

from __future__ import annotations

import importlib

__all__ = ["lazy_names"]


def lazy_names(package: str, homes: dict[str, str], namespace: dict):
    """``__getattr__`` and ``__dir__`` for ``package``, whose public names live in ``homes`` (name -> module)."""

    def __getattr__(name: str):
        home = homes.get(name)
        if home is None:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value = getattr(importlib.import_module(home), name)
        namespace[name] = value  # later look-ups skip this function
        return value

    def __dir__():
        return sorted(set(namespace) | set(homes))

    return __getattr__, __dir__
