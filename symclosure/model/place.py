r"""Place mode: solve for the object pose, or chosen coordinates, so that the named contacts touch (issue 12, item 2).

A geometric contact (:mod:`symclosure.model.geometry`) has an exact gap
function :math:`\varphi_i(w)`. Check mode proves :math:`\varphi_i(w_0) = 0`
at the configuration given; *place* mode instead solves

.. math::

   \varphi_i(w_0) = 0 \quad\text{for every contact whose gap depends on the unknowns}

for the unknowns (object pose coordinates such as ``u_x``, or any joint),
exactly: sympy proposes the roots (radicals, or rationals where the equations
allow), each root is then proved to close every one of those gaps, with the
contact on its feature and its pad (:func:`symclosure.exact.sign.sign`), and
the configuration goes on to the usual checks and certification. An angle
unknown :math:`x` is solved through :math:`t = \tan(x/2)` (cosine and sine
rational in :math:`t`), and :math:`x = \pi` is tried on its own.

When several roots remain, the one nearest to the configuration's value of the
unknowns (the file's ``[configuration]``, or ``--at``) is chosen, so the file
chooses the branch; a tie, a continuum of roots or no root at all is refused
with one line.

>>> from pathlib import Path
>>> from symclosure.model.modelfile import load
>>> fig3d = load(str(Path(__file__).parents[2] / "derivations" / "fig3d.toml"))
>>> p = place(fig3d, ["x_1", "x_2"], {"u_x": "1/2"})   # the jaws close on the moved box
>>> p.values, p.contacts
({'x_1': -1/2, 'x_2': 3/2}, ('left', 'right'))
>>> place(fig3d, ["u_x"], {"x_1": "-1/2", "x_2": "1"})
Traceback (most recent call last):
  ...
symclosure.errors.InputError: ...: --place u_x: no value of u_x closes contacts left, right (the gap equations have no real solution)
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy

from symclosure.errors import InputError
from symclosure.exact.sign import sign, tidy
from symclosure.model.geometry import substitute_values
from symclosure.model.quantities import Angle

__all__ = ["Placement", "place", "place_assignments"]

#: ``--place pose``: the studied object motions.
POSE = "pose"


@dataclass(frozen=True)
class Placement:
    """The solved unknowns of :func:`place`.

    Attributes
    ----------
    values : dict
        Unknown name -> exact value (a sympy number, or an :class:`Angle` with a rational half-tangent).
    contacts : tuple of str
        The contacts whose gaps were solved for (and proved closed).
    assignments : dict
        The configuration assignments given, updated with :attr:`values` as exact text.
    roots : int
        How many roots closed the contacts (the nearest was chosen when more than one).
    """

    values: dict
    contacts: tuple
    assignments: dict
    roots: int = 1

    def text(self) -> str:
        """One line: the placed values (for a note on standard error)."""
        parts = ", ".join(f"{k} = {_value_text(v)}" for k, v in self.values.items())
        more = f"; the nearest of {self.roots} roots to the configuration" if self.roots > 1 else ""
        return f"placed {parts} (closes contacts {', '.join(self.contacts)}{more})"


def _value_text(v) -> str:
    if isinstance(v, Angle):
        return f"tan_half:{v.tan_half}"
    return sympy.sstr(v)


def _unknowns(gm, model, names, pre: str) -> list:
    out = []
    solved = {c for d in model.grasp.hand.transmission.drives if d.assembly for c in d.coordinates.values()}
    for item in names:
        for name in (n.strip() for n in str(item).split(",")):
            if not name:
                continue
            if name == POSE:
                from symclosure.model.objects import pose_symbols

                syms = [pose_symbols()[m] for m in model.grasp.object.motions]
            else:
                if name in solved:
                    raise InputError(f"{pre}--place {name}: a crank angle is solved from the joints (loop closure); "
                                     f"place a joint or the object pose instead")
                try:
                    syms = [gm.symbol(name)]
                except InputError as exc:
                    raise InputError(f"{pre}--place {name}: {str(exc).removeprefix('configuration: ')}"
                                     f" (or 'pose' for the object's studied motions)") from None
            for s in syms:
                if s in out:
                    raise InputError(f"{pre}--place: {s} is named twice")
                out.append(s)
    if not out:
        raise InputError(f"{pre}--place: expected coordinate names, e.g. --place u_x or --place pose")
    return out


def _candidates(eqs, unknowns, angles, pre: str, what: str) -> list[dict]:
    """Real roots proposed by sympy (radicals), as dicts unknown -> value; angles through t = tan(x/2)."""
    ts = {s: sympy.Symbol(f"_t_{s}", real=True) for s in unknowns if s in angles}
    half = {}
    for s, t in ts.items():
        half[sympy.cos(s)] = (1 - t**2) / (1 + t**2)
        half[sympy.sin(s)] = 2 * t / (1 + t**2)
    system = [sympy.numer(sympy.together(e.xreplace(half))) for e in eqs] if half else list(eqs)
    for e in system:
        if any(s in e.free_symbols for s in ts):
            raise InputError(f"{pre}--place {what}: a gap depends on an angle other than through its cosine and sine")
    solve_for = [ts.get(s, s) for s in unknowns]
    out = []
    # x = pi has no half-tangent: try each angle's pi on its own (with the other unknowns still free)
    for s in ts:
        at_pi = [e.xreplace({sympy.cos(s): -1, sympy.sin(s): 0}) for e in eqs]
        rest = [u for u in unknowns if u != s]
        out += [{**r, s: sympy.pi} for r in _solve(at_pi, rest, ts, pre, what)]
    for r in _solve(system, unknowns, ts, pre, what, solve_for):
        out.append({s: (_angle_from_tan_half(r[s]) if s in ts else r[s]) for s in unknowns})
    return out


def _without_radicals(e, unknowns: set, most: int = 4):
    """A polynomial multiple of ``e`` without square roots of the unknowns: ``a + b sqrt(c)`` becomes
    ``a^2 - b^2 c``. Its roots include every root of ``e`` (the extra ones are refused by the exact check)."""
    e = sympy.numer(sympy.together(e))
    for _ in range(most):
        rads = sorted((p for p in e.atoms(sympy.Pow) if p.exp == sympy.Rational(1, 2) and p.base.free_symbols & unknowns),
                      key=sympy.default_sort_key)
        if not rads:
            break
        r = rads[0]
        e = sympy.expand(e)
        b = e.coeff(r)
        a = sympy.expand(e - b * r)
        e = sympy.numer(sympy.together(sympy.expand(a**2 - b**2 * r.base)))
    return e


def _angle_from_tan_half(t):
    return Angle.from_tan_half(t) if t.is_Rational else 2 * sympy.atan(t)


def _solve(system, unknowns, ts, pre: str, what: str, solve_for=None) -> list[dict]:
    solve_for = [ts.get(s, s) for s in unknowns] if solve_for is None else solve_for
    system = [e for e in system if e != 0]
    if not solve_for:
        return [{}] if all(sign(e, f"{pre}--place {what}: a gap") == 0 for e in system) else []
    if not system:
        raise InputError(f"{pre}--place {what}: no gap depends on the unknowns at x = pi")
    system = [_without_radicals(e, set(solve_for)) for e in system]
    try:
        roots = sympy.solve(system, solve_for, dict=True)
    except (NotImplementedError, ValueError) as exc:
        raise InputError(f"{pre}--place {what}: sympy cannot solve the gap equations exactly ({exc})") from None
    out = []
    for r in roots:
        free = [str(u) for u in solve_for if u not in r] or [str(u) for u in solve_for if r[u].free_symbols]
        if free:
            raise InputError(f"{pre}--place {what}: a continuum of placements closes the contacts "
                             f"({', '.join(free).replace('_t_', '')} free); place fewer coordinates")
        vals = {}
        real = True
        for u in solve_for:
            v = r[u]
            if v.has(sympy.I):
                v = tidy(sympy.expand_complex(v))
                im = sympy.im(v)
                if sign(im, f"{pre}--place {what}: the imaginary part of a root") != 0:
                    real = False
                    break
                v = tidy(sympy.re(v))
            vals[u] = v
        if real:
            out.append({s: vals[ts.get(s, s)] for s in unknowns})
    return out


def place(model, unknowns, assignments: dict | None = None) -> Placement:
    r"""Solve for ``unknowns`` so that every geometric contact depending on them touches (module docstring).

    Parameters
    ----------
    model : symclosure.model.modelfile.Model
        A model with contacts given by geometry ([[contacts]] naming a pad and a feature).
    unknowns : sequence of str
        Configuration coordinates (``"u_x"``, ``"x_1"``, ``"theta_1_2"``) or ``"pose"``, the
        object's studied motions; comma-separated names are split.
    assignments : dict, optional
        Configuration assignments (name -> value text) on top of the file's; the
        unknowns' values there (or the file's) choose among several roots.

    Raises
    ------
    symclosure.errors.InputError
        A model without geometric contacts, an unknown name, no gap that depends
        on the unknowns, no root, a continuum of roots, or two roots equally near.
    """
    from symclosure.model.geometry import displacement_symbols

    pre = f"{model.path}: " if model.path else ""
    grasp, gm = model.grasp, model.matrix
    if not grasp.pairings:
        raise InputError(f"{pre}--place needs contacts given by geometry (an [object] shape and pads; "
                         f"docs/geometry.rst); this model places its contacts by hand")
    syms = _unknowns(gm, model, unknowns, pre)
    what = ", ".join(map(str, syms))
    assignments = dict(assignments or {})
    start = gm.values(model.configuration_with(assignments))
    angles = set(gm.angles)
    zero = {d: 0 for d in displacement_symbols(grasp.object.motions).values()}
    eqs, names = [], []
    for c in grasp.pairings:
        cf = grasp.contact_functions[c.name]
        phi = substitute_values(cf.phi.xreplace(zero), start, set(syms))
        if phi.free_symbols & set(syms):
            eqs.append(phi)
            names.append(c.name)
    if not eqs:
        raise InputError(f"{pre}--place {what}: no contact gap depends on {what}; expected a coordinate that moves "
                         f"a contact ({', '.join(c.name for c in grasp.pairings)})")
    idle = [str(s) for s in syms if not any(s in e.free_symbols for e in eqs)]
    if idle:
        raise InputError(f"{pre}--place {what}: no contact gap depends on {', '.join(idle)}, so it cannot be "
                         f"placed; place fewer coordinates")
    roots = []
    for r in _candidates(eqs, syms, angles, pre, what):
        vals = {**start, **r}
        if _closes(grasp, names, vals, zero, pre):
            roots.append(r)
    contacts = ", ".join(names)
    if not roots:
        raise InputError(f"{pre}--place {what}: no value of {what} closes contacts {contacts} "
                         f"(the gap equations have no real solution)")
    chosen = _nearest(roots, syms, start, pre, what, contacts)
    values = {str(s): chosen[s] for s in syms}
    for k, v in values.items():
        text = _value_text(v)
        if "," in text or "RootOf" in text:
            raise InputError(f"{pre}--place {what}: {k} is a root ({text}) that has no expression in radicals, which "
                             f"a configuration needs")
        assignments[k] = text
    return Placement(values, tuple(names), assignments, len(roots))


def _closes(grasp, names, vals, zero, pre: str) -> bool:
    """Every solved contact proved to touch (gap 0) on its feature and pad at ``vals``."""
    for name in names:
        cf = grasp.contact_functions[name]
        where = f"{pre}--place: contact {name}"
        for text, e in cf.equalities:
            if sign(tidy(substitute_values(e.xreplace(zero), vals, set())), f"{where}: {text}") != 0:
                return False
        for text, e in cf.inequalities:
            if sign(tidy(substitute_values(e.xreplace(zero), vals, set())), f"{where}: {text}") < 0:
                return False
    return True


def _number(v):
    return v.expr if isinstance(v, Angle) else v


def _nearest(roots, syms, start, pre: str, what: str, contacts: str) -> dict:
    if len(roots) == 1:
        return roots[0]
    dist = [sum((_number(r[s]) - _number(start[s])) ** 2 for s in syms) for r in roots]
    order = sorted(range(len(roots)), key=lambda i: float(sympy.N(dist[i], 30)))  # the float order proposes

    def closer(i, j) -> int:  # the exact comparison decides
        return sign(dist[i] - dist[j], f"{pre}--place {what}: the distance of two roots")

    best = order[0]
    for i in order[1:]:
        if closer(i, best) < 0:
            best = i
    tie = next((i for i in order if i != best and closer(i, best) == 0), None)
    if tie is not None:
        shown = "; ".join(", ".join(f"{s} = {_value_text(roots[i][s])}" for s in syms) for i in (best, tie))
        raise InputError(f"{pre}--place {what}: several placements close contacts {contacts} ({shown}), equally near "
                         f"the configuration; give the value nearest the one wanted with --at")
    return roots[best]


def place_assignments(path: str, at, place_names, parameters: dict | None = None) -> list[str]:
    """``--at`` items with the ``--place`` unknowns solved (the CLI's entry point); a note goes to standard error.

    Returns ``at`` unchanged when ``place_names`` is empty; ``parameters`` override the
    file's ``[parameters]`` (``--param``).
    """
    if not place_names:
        return list(at or [])
    import sys

    from symclosure.model.modelfile import load, parse_assignments

    from symclosure.files import parse_toml, read_text

    wrong = f"{path}: --place applies to hand models (.toml) with contacts given by geometry"
    if not str(path).lower().endswith(".toml"):
        raise InputError(wrong)
    try:
        system = "system" in parse_toml(read_text(path, "a model file"), path)
    except InputError:
        system = False  # the model loader reports the problem with its place
    if system:
        raise InputError(wrong + ", not to constraint systems")
    model = load(path, parameters)
    p = place(model, place_names, parse_assignments(at, f"{path}: --at"))
    print(f"{path}: {p.text()}", file=sys.stderr)
    return [f"{k}={v}" for k, v in p.assignments.items()]
