"""The paper's §V method: study the neighbour configurations of an undetermined grasp.

§V ("Perspectives: introduction to higher order form-closure") proposes, for a
grasp that is undetermined at :math:`w_0` (eq. 38), to displace the
configuration by an infinitesimal permitted :math:`dw`, rebuild M at each
neighbour configuration "after having modified the normals to the contacts",
and conclude form closure "if for each neighbor configuration, the grasp tends
to return to its original configuration :math:`w_0`" (Figs. 12 and 13).

Here the displacement is exact: :math:`w_\\pm = w_0 \\pm \\varepsilon v` for
every free direction v of the first-order free cone (both senses along a
free line, one along a free ray), with a rational step
:math:`\\varepsilon` (default :data:`DEFAULT_STEP`). M at the neighbour is the
Jacobian of the constraint functions there, :math:`M_\\pm = \\nabla\\varphi(w_\\pm)`,
certified at first order by :func:`symclosure.certify`. The grasp *tends to
return* from :math:`w_0 + \\sigma\\varepsilon v` when the motion back,
:math:`-\\sigma v`, is permitted there (:math:`M_\\pm(-\\sigma v) \\ge 0`) and the
motion further away, :math:`\\sigma v`, is forbidden (some row of
:math:`M_\\pm \\sigma v` negative). Each sign is proved exactly.

This is the heuristic the paper says it is: "Rigorously, this method does not
constitute a formal proof of a higher order form-closure; rather it is a
representation which allows us to go deeper in the understanding of this
type of grasps" (§V). One finite step ε says nothing about smaller steps, and
the neighbour is usually not even a feasible configuration. For a proof, use
:func:`symclosure.order2.second_order.certify_second_order`.

The exact verdict is always the headline (:func:`heuristic_summary` takes it).
When the heuristic disagrees with it, :func:`disagreement` says why: each
neighbour records the constraint values :math:`\\varphi_i(w_\\pm)`, and a
straight-line neighbour with some :math:`\\varphi_i(w_\\pm) < 0` is not a
configuration the grasp can reach (a contact penetrates at second order), so
what M says there does not bear on :math:`w_0`.

>>> from symclosure.order2.systemfile import load_system
>>> h = neighbour_study(load_system("derivations/second_order/fig3d.toml"))
>>> [(n.sense, n.tends_to_return) for n in h.neighbours], h.conclusion
([(1, True), (-1, True)], 'tends to return from every neighbour: form-closed by the heuristic of §V (not a formal proof)')
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy

from symclosure.core.certificate import Undecided, Verdict
from symclosure.core.dispatch import certify
from symclosure.order2.constraints import ConstraintSystem, as_expr, check_smooth, positive_step
from symclosure.exact.sign import SignUndecidable, sign, tidy
from symclosure.errors import InputError

__all__ = [
    "DEFAULT_STEP",
    "DISCLAIMER",
    "HeuristicResult",
    "Neighbour",
    "disagreement",
    "free_directions",
    "heuristic_summary",
    "heuristic_verdict",
    "neighbour_study",
]

#: The default exact step of the neighbour study.
DEFAULT_STEP = sympy.Rational(1, 100)

#: The paper's own caveat (§V, last paragraph).
DISCLAIMER = ("Rigorously, this method does not constitute a formal proof of a higher order form-closure; "
              "rather it is a representation which allows us to go deeper in the understanding of this type "
              "of grasps. (Krut et al. 2010, §V)")


@dataclass(frozen=True)
class Neighbour:
    """One neighbour configuration :math:`w_0 + \\sigma \\varepsilon v` and what M says there.

    Attributes
    ----------
    direction : tuple
        The free direction v at :math:`w_0`.
    sense : int
        :math:`\\sigma = \\pm 1`.
    at : tuple
        The neighbour configuration (exact).
    matrix : tuple of tuple
        M at the neighbour (exact).
    verdict : str
        First-order verdict of that M (or ``"undecided"``).
    further, back : tuple
        :math:`M \\sigma v` and :math:`M (-\\sigma v)` (exact).
    further_forbidden, back_permitted : bool or None
        Proved signs (None when a sign could not be proved).
    values : tuple
        :math:`\\varphi_i` at the neighbour (exact).
    violated : tuple of str or None
        The constraints proved negative there (the neighbour is then not a
        feasible configuration); None when a sign could not be proved.
    """

    direction: tuple
    sense: int
    at: tuple
    matrix: tuple
    verdict: str
    further: tuple
    back: tuple
    further_forbidden: bool | None
    back_permitted: bool | None
    values: tuple = ()
    violated: tuple | None = ()

    @property
    def tends_to_return(self) -> bool | None:
        """The §V criterion: back permitted and further forbidden."""
        if self.further_forbidden is None or self.back_permitted is None:
            return None
        return self.further_forbidden and self.back_permitted

    def to_json(self) -> dict:
        s = sympy.sstr
        return {
            "direction": [s(x) for x in self.direction],
            "sense": self.sense,
            "at": [s(x) for x in self.at],
            "matrix": [[s(x) for x in row] for row in self.matrix],
            "first_order_verdict": self.verdict,
            "M_further": [s(x) for x in self.further],
            "M_back": [s(x) for x in self.back],
            "further_forbidden": self.further_forbidden,
            "back_permitted": self.back_permitted,
            "tends_to_return": self.tends_to_return,
            "values": [s(x) for x in self.values],
            "violated": None if self.violated is None else list(self.violated),
        }


@dataclass(frozen=True)
class HeuristicResult:
    """The neighbour study of §V: every neighbour, and the heuristic conclusion."""

    system: ConstraintSystem
    step: sympy.Rational
    first_verdict: str
    neighbours: tuple
    conclusion: str
    disclaimer: str = DISCLAIMER

    def to_json(self) -> dict:
        return {
            "method": "neighbour study of §V (heuristic, not a formal proof)",
            "step": sympy.sstr(self.step),
            "first_order_verdict": self.first_verdict,
            "neighbours": [n.to_json() for n in self.neighbours],
            "conclusion": self.conclusion,
            "disclaimer": self.disclaimer,
        }


def free_directions(first) -> list[tuple[tuple, int]]:
    """(v, sense) pairs to displace along: both senses of a free line, one of a free ray."""
    out = []
    fc = first.free_cone
    if fc is None:
        return out
    for line in fc.lineality:
        v = tuple(as_expr(x) for x in line)
        out += [(v, 1), (v, -1)]
    for ray in fc.rays:
        out.append((tuple(as_expr(x) for x in ray), 1))
    return out


def _signs(values):
    try:
        return [sign(x) for x in values]
    except SignUndecidable:
        return None


def neighbour_study(system: ConstraintSystem, step=None, directions=None) -> HeuristicResult:
    """Run the §V neighbour study at ``system.at`` (module docstring).

    Parameters
    ----------
    system : ConstraintSystem
    step : exact rational, optional
        ε; default ``system.step`` or :data:`DEFAULT_STEP` (1/100).
    directions : sequence of (v, sense), optional
        Override the free directions (default: :func:`free_directions`).
    """
    eps = step if step is not None else (system.step if system.step is not None else DEFAULT_STEP)
    eps = positive_step(eps, "--step")
    check_smooth(system, system.name or "constraint system")
    first = certify(sympy.Matrix(system.matrix()), columns=system.columns, rows=system.names)
    fv = "undecided" if isinstance(first, Undecided) else first.verdict.value
    if directions is None:
        if isinstance(first, Undecided) or first.verdict is not Verdict.UNDETERMINED:
            return HeuristicResult(system, eps, fv, (), f"first order is {fv}: no neighbour study is needed")
        directions = free_directions(first)
        if not directions:
            return HeuristicResult(system, eps, fv, (), "the free cone is not available on this path")
    out = []
    for v, sense in directions:
        at = tuple(tidy(as_expr(x0) + sense * eps * as_expr(vj)) for x0, vj in zip(system.at, v))
        Mn = system.matrix(at)
        try:
            r = certify(sympy.Matrix(Mn), columns=system.columns, rows=system.names)
            verdict = "undecided" if isinstance(r, Undecided) else r.verdict.value
        except InputError as exc:  # pragma: no cover - M at a neighbour is always exact here
            verdict = f"undecided ({exc})"
        further = tuple(tidy(sum((as_expr(a) * sense * as_expr(b) for a, b in zip(row, v)), sympy.Integer(0)))
                        for row in Mn)
        back = tuple(tidy(-x) for x in further)
        sf, sb = _signs(further), _signs(back)
        values = system.values(at)
        sv = _signs(values)
        violated = None if sv is None else tuple(name for name, x in zip(system.names, sv) if x < 0)
        out.append(Neighbour(tuple(v), sense, at, Mn, verdict, further, back,
                             None if sf is None else any(s < 0 for s in sf),
                             None if sb is None else all(s >= 0 for s in sb), values, violated))
    flags = [n.tends_to_return for n in out]
    if any(f is None for f in flags):
        conclusion = "some sign at a neighbour could not be proved: no conclusion"
    elif all(flags):
        conclusion = "tends to return from every neighbour: form-closed by the heuristic of §V (not a formal proof)"
    else:
        conclusion = ("does not tend to return from some neighbour: not form-closed by the heuristic of §V "
                      "(not a formal proof)")
    return HeuristicResult(system, eps, fv, tuple(out), conclusion)


def heuristic_verdict(h: HeuristicResult) -> str | None:
    """What the §V study would conclude: ``"form-closed"``, ``"not-form-closed"`` or None (no study, no conclusion)."""
    flags = [n.tends_to_return for n in h.neighbours]
    if not flags or any(f is None for f in flags):
        return None
    return "form-closed" if all(flags) else "not-form-closed"


def disagreement(h: HeuristicResult, exact) -> str | None:
    """Why the heuristic contradicts the exact verdict ``exact`` (a result with ``verdict``), or None if it does not.

    >>> from symclosure.order2.constraints import system_from_text
    >>> from symclosure.order2.second_order import certify_second_order
    >>> s = system_from_text(["x", "y"], ["y + x**2", "-y - 2*x**2"], [0, 0])  # flatter above, rounder below
    >>> h, r = neighbour_study(s), certify_second_order(s)
    >>> r.verdict.value, heuristic_verdict(h)
    ('form-closed', 'not-form-closed')
    >>> print(disagreement(h, r))
    the §V heuristic says not-form-closed, the exact test form-closed (order 2); the exact verdict stands. The heuristic's straight-line neighbours are themselves infeasible at second order: w0 + 1/100 (1, 0) violates phi_2 = -1/5000 < 0, w0 - 1/100 (1, 0) violates phi_2 = -1/5000 < 0; M at a configuration the grasp cannot reach does not bear on w0.
    """
    hv = heuristic_verdict(h)
    verdict = getattr(getattr(exact, "verdict", None), "value", None)
    if hv is None or verdict is None or hv == verdict or verdict == "undetermined":
        return None
    s = sympy.sstr
    head = (f"the §V heuristic says {hv}, the exact test {verdict} (order {getattr(exact, 'order', '?')}); "
            "the exact verdict stands.")
    bad = []
    for n in h.neighbours:
        if n.violated:
            i = h.system.names.index(n.violated[0])
            bad.append(f"w0 {'+' if n.sense > 0 else '-'} {s(h.step)} {_vec(n.direction)} violates "
                       f"{n.violated[0]} = {s(n.values[i])} < 0"
                       + (f" (and {len(n.violated) - 1} more)" if len(n.violated) > 1 else ""))
    if bad:
        return (f"{head} The heuristic's straight-line neighbours are themselves infeasible at second order: "
                + ", ".join(bad) + "; M at a configuration the grasp cannot reach does not bear on w0.")
    return (f"{head} Its neighbours are feasible, but one finite step ε = {s(h.step)} says nothing about smaller "
            "steps, and the tangent test at a neighbour is not a proof (§V).")


def _vec(v) -> str:
    return "(" + ", ".join(sympy.sstr(x) for x in v) + ")"


def _pattern(values) -> str:
    signs = _signs(values)
    if signs is None:
        return "[?]"
    return "[" + ", ".join({1: "+", 0: "0", -1: "-"}[x] for x in signs) + "]"


def heuristic_summary(h: HeuristicResult, exact=None) -> str:
    """A readable account of the neighbour study, under the exact verdict ``exact`` when given.

    The exact verdict is the headline; the heuristic comes second, labelled,
    with :func:`disagreement`'s reason when it contradicts the exact test.
    """
    s = sympy.sstr
    out = []
    if exact is not None and getattr(exact, "verdict", None) is not None:
        out.append(f"exact verdict: {exact.verdict.value} (order {exact.order}); the neighbour study below is "
                   "the paper's §V heuristic, not a proof")
    out.append(f"neighbour study (§V heuristic), step {s(h.step)}: {h.conclusion}")
    why = disagreement(h, exact) if exact is not None else None
    if why:
        out.append(f"  disagrees with the exact verdict: {why}")
    for n in h.neighbours:
        sgn = "+" if n.sense > 0 else "-"
        pattern = _pattern(n.further)
        feasible = ("" if n.violated is None or not n.violated
                    else f"; infeasible there ({', '.join(n.violated)} < 0)")
        out.append(f"  w0 {sgn} {s(h.step)} {_vec(n.direction)}: M there is {n.verdict} (order 1){feasible}; "
                   f"further ({sgn}v): signs of M w = {pattern} "
                   f"{'forbidden' if n.further_forbidden else 'permitted'}; back: "
                   f"{'permitted' if n.back_permitted else 'forbidden'} -> "
                   f"{'tends to return' if n.tends_to_return else 'does not tend to return'}")
    out.append(f"  note: {h.disclaimer}")
    return "\n".join(out)
