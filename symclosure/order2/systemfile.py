"""Constraint-system files: a grasp's constraint functions read from TOML (format: docs/higher_order.rst).

Two forms: generic constraint functions, and a planar body held by fixed
fingers (built by :mod:`symclosure.order2.curvature`).
"""

from __future__ import annotations

import decimal

from symclosure.errors import InputError
from symclosure.files import parse_toml, read_text
from symclosure.order2.constraints import ConstraintSystem, check_table, system_from_text, unique_names
from symclosure.order2.curvature import planar_body_from_table

__all__ = ["load_system", "loads_system"]


_TOP = {"system", "definitions", "constraint", "at", "heuristic", "planar_body"}


def loads_system(text: str, path: str = "<string>") -> ConstraintSystem:
    """Read a constraint system from TOML text (format: ``docs/higher_order.rst``).

    Two forms: generic constraint functions (``[system]`` with ``variables``,
    ``[[constraint]]`` with ``name`` and ``phi``, ``[at]``), or a planar rigid
    body held by fixed fingers (``[planar_body]`` with ``[[planar_body.contact]]``
    tables giving ``point``, ``normal``, ``object_radius`` and ``finger_radius``;
    see :func:`symclosure.curvature.planar_body_system`).

    >>> s = loads_system('''
    ... [system]
    ... variables = ["u_x", "x_1", "x_2"]
    ... [[constraint]]
    ... name = "left"
    ... phi = "u_x - 1 - x_1"
    ... [at]
    ... u_x = 0
    ... x_1 = -1
    ... x_2 = 1
    ... ''')
    >>> s.names, s.matrix()
    (('left',), ((1, -1, 0),))
    >>> loads_system('[system]\\nvariables = ["x"]\\n[[constraint]]\\nphi = "x"\\n[at]\\n', "f.toml")
    Traceback (most recent call last):
      ...
    symclosure.errors.InputError: f.toml: at: missing value for x
    """
    data = parse_toml(text, path, parse_float=decimal.Decimal)  # not TOML, too deep, a 5,000-digit integer: one line
    check_table(data, path, _TOP)
    heuristic = check_table(data.get("heuristic", {}), f"{path}: heuristic", {"step"})
    step = heuristic.get("step")
    if "planar_body" in data:
        if "constraint" in data or "definitions" in data:
            raise InputError(f"{path}: a [planar_body] file takes no [[constraint]] or [definitions]")
        meta = check_table(data.get("system", {}), f"{path}: system", {"name", "source"})
        return planar_body_from_table(data["planar_body"], path, name=str(meta.get("name", "")),
                                      source=str(meta.get("source", "")), at=data.get("at"), step=step)
    if "system" not in data:
        raise InputError(f"{path}: no [system] table; expected [system] with variables = [...] beside the "
                         f"[[constraint]] tables (docs/higher_order.rst)")
    meta = check_table(data["system"], f"{path}: system", {"name", "source", "variables", "notes"}, {"variables"})
    variables = meta["variables"]
    if not isinstance(variables, list) or not variables:
        raise InputError(f"{path}: system.variables: expected a non-empty array of names")
    unique_names(variables, f"{path}: system.variables", "variable")
    defs = check_table(data.get("definitions", {}), f"{path}: definitions", set(data.get("definitions", {})))
    items = data.get("constraint")
    if not isinstance(items, list) or not items:
        raise InputError(f"{path}: constraint: expected one or more [[constraint]] tables with name and phi")
    names, phis, relative = [], [], []
    for i, c in enumerate(items):
        c = check_table(c, f"{path}: constraint[{i}]", {"name", "phi", "note", "relative"}, {"phi"})
        names.append(str(c.get("name", f"phi_{i + 1}")))
        phis.append(c["phi"])
        rel = c.get("relative", False)
        if not isinstance(rel, bool):
            raise InputError(f"{path}: constraint[{i}].relative: expected true or false, got {rel!r}")
        relative.append(rel)
    at = check_table(data.get("at", {}), f"{path}: at", set(map(str, variables)))
    for v in variables:
        if v not in at:
            raise InputError(f"{path}: at: missing value for {v}")
    system = system_from_text(variables, phis, [at[v] for v in variables], names,
                              name=str(meta.get("name", "")), source=str(meta.get("source", "")),
                              definitions=list(defs.items()), where=path, step=step, relative=relative)
    notes = meta.get("notes", [])
    if notes:
        system = ConstraintSystem(system.variables, system.constraints, system.at, system.names, system.name,
                                  system.source, tuple(map(str, notes)), system.step, system.relative)
    return system


def load_system(path) -> ConstraintSystem:
    """Read a constraint-system TOML file (errors name the file and the key)."""
    return loads_system(read_text(path, "a TOML constraint file"), str(path))
