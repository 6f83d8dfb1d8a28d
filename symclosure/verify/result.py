"""The outcome of an independent check: :class:`CheckResult`."""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["CheckResult"]


@dataclass(frozen=True)
class CheckResult:
    """Outcome of a check: ``ok``, the ``problems`` found, and what was ``checked``."""

    ok: bool
    problems: tuple[str, ...]
    checked: tuple[str, ...]
