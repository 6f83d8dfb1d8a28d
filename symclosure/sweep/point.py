r"""One grid point of a sweep: the verdict, as ``symclosure certify MODEL --at`` gives it, and its digest.

At each point the model's loops are solved and its contacts checked
(:meth:`symclosure.model.hand.GraspMatrix.at`); a point where they fail is
``infeasible``, with the reason. Otherwise the first-order verdict is decided
(eq. 36-38, :func:`symclosure.core.dispatch.certify`), then, where it is
undetermined and the model's contacts are given by shapes, the second-order one
(:func:`symclosure.order2.from_model.system_from_model`), unless ``order == 1``.
The margin is :func:`symclosure.core.margin.certified_margin` where that module
exists (None otherwise). The point's full report is a JSON object (the model's file name,
name and SHA-256, the point, the parameters and coordinates in force, the status,
the first-order report with the M it is about, the second-order report and the
margin); its ``digest`` is the
SHA-256 of its canonical text (sorted keys, no spaces), so two sweeps agree on a
point exactly when their digests do.

Statuses: ``form-closed``, ``not-form-closed``, ``undetermined`` (the verdicts),
``undecided`` (not exact enough to decide: never a verdict), ``infeasible``.
"""

from __future__ import annotations

import hashlib
import json
import re
from dataclasses import dataclass, field
from fractions import Fraction

from symclosure.errors import InputError, LimitError, SymclosureError
from symclosure.sweep.grid import Grid

__all__ = ["STATUSES", "SweepSpec", "digest", "evaluate_point", "model_for", "point_matrix", "remember_model"]

#: every status a point can have, in the order of the pictures' legends
STATUSES = ("form-closed", "undetermined", "not-form-closed", "undecided", "infeasible")


@dataclass(frozen=True)
class SweepSpec:
    """Everything a worker needs (small and picklable: the model travels as its text)."""

    text: str
    path: str
    grid: Grid
    parameters: dict = field(default_factory=dict)  # --param NAME=VALUE (text)
    at: dict = field(default_factory=dict)  # --at NAME=VALUE (text; may use the varied names)
    order: int = 2
    method: str = "auto"
    series_order: int = 4
    margin: bool = True  # the certified margin at each point (about 40 % of a point's time on irrational M)

    @property
    def model_sha256(self) -> str:
        return hashlib.sha256(self.text.encode("utf-8")).hexdigest()

    def to_json(self) -> dict:
        """What identifies the sweep (a resumed sweep must match it exactly)."""
        return {"model": self.path, "model_sha256": self.model_sha256, "grid": self.grid.to_json(),
                "parameters": dict(sorted(self.parameters.items())), "at": dict(sorted(self.at.items())),
                "order": self.order, "method": self.method, "series_order": self.series_order, "margin": self.margin}


_MODELS: dict = {}  # per process: (model sha256, parameters) -> Model, the last few


def _key(spec: SweepSpec, parameters: dict) -> tuple:
    return spec.model_sha256, spec.path, tuple(sorted(parameters.items()))


def remember_model(spec: SweepSpec, parameters: dict, model) -> None:
    """Keep a model already derived (by the process that plans the sweep) for :func:`model_for`."""
    _MODELS.setdefault(_key(spec, parameters), model)


def model_for(spec: SweepSpec, parameters: dict):
    """The model with these parameters, derived once per process (the last 4 are kept)."""
    from symclosure.model.modelfile import loads

    key = _key(spec, parameters)
    model = _MODELS.get(key)
    if model is None:
        model = loads(spec.text, spec.path, parameters or None)
        model.matrix  # derive M now: every point with these parameters shares it
        if len(_MODELS) >= 4:
            _MODELS.pop(next(iter(_MODELS)))
        _MODELS[key] = model
    return model


def digest(report: dict) -> str:
    """SHA-256 of the canonical JSON text of a report.

    >>> digest({"b": 1, "a": "x"}) == digest({"a": "x", "b": 1})
    True
    """
    text = json.dumps(report, sort_keys=True, separators=(",", ":"), ensure_ascii=True)
    return hashlib.sha256(text.encode("ascii")).hexdigest()


def _resolve(text: str, values: dict, where: str) -> str:
    """An ``--at`` value that names varied axes or parameters, with their exact values put in."""
    names = [n for n in values if re.search(rf"\b{re.escape(n)}\b", text)]
    if not names:
        return text
    import sympy

    from symclosure.model.quantities import exact_expr

    syms = {n: sympy.Symbol(n, real=True) for n in names}
    e = exact_expr(text, where, syms).xreplace({syms[n]: sympy.sympify(values[n]) for n in names})
    return sympy.sstr(e)


def _margin(result):
    """The certified margin (issue 13, item 3; docs/margins.rst) of a first-order result; given the
    whole result, an undetermined margin reuses its checked motion instead of certifying again."""
    from symclosure.core.margin import certified_margin

    return certified_margin(result.matrix, result)


def _setup(spec: SweepSpec, i: int, report: dict) -> tuple:
    """The model, the coordinates in force, the grasp matrix and M at point ``i`` (``report`` filled in)."""
    grid = spec.grid
    texts, values = grid.texts(i), grid.point(i)
    params = {**spec.parameters, **{n: texts[n] for n in grid.parameters if n in texts}}
    model = model_for(spec, params)
    report["model"]["name"] = model.name
    known = {**model.parameters, **{n: v for n, v in values.items() if n not in grid.parameters}}
    assignments = {n: _resolve(v, known, f"--at {n}") for n, v in spec.at.items()}
    assignments.update({n: t for n, t in texts.items() if n not in grid.parameters})
    report["at"] = dict(sorted(assignments.items()))
    gm = model.matrix
    conf = model.configuration_with(assignments)
    # Rational M as rows of Fractions (certify reads them without a sympy round trip); else the exact sympy
    # Matrix. Where M comes from the gap functions (gm.direct), GraspMatrix.at is the one route.
    if getattr(gm, "direct", False):
        M = gm.at(conf)
        if all(x.is_Rational for x in M):
            M = tuple(tuple(Fraction(int(x.p), int(x.q)) for x in M.row(i)) for i in range(M.rows))
        return model, assignments, gm, M
    M = gm.rational_at(conf)  # it has checked the loops and the contacts, which do not depend on M being rational
    return model, assignments, gm, (M if M is not None else gm.evaluator.exact(gm.values(conf)))


def _texts(M) -> list[list[str]]:
    """M's entries as the report writes them (a Fraction and the equal sympy Rational print alike)."""
    from symclosure.core.certificate import format_number

    return [[format_number(x) for x in row] for row in (M.tolist() if hasattr(M, "tolist") else M)]


def point_matrix(spec: SweepSpec, i: int) -> list[list[str]]:
    """M at point ``i`` as the report embeds it (exact texts), derived again; InputError if it has none there.

    What a resumed sweep compares a report's embedded M with (:func:`symclosure.sweep.store.check_row`).
    """
    _, _, _, M = _setup(spec, i, {"model": {}})
    return _texts(M)


def evaluate_point(spec: SweepSpec, i: int) -> tuple[dict, dict]:
    """The table row and the full report of point ``i`` of ``spec.grid``."""
    grid = spec.grid
    texts, values = grid.texts(i), grid.point(i)
    params = {**spec.parameters, **{n: texts[n] for n in grid.parameters if n in texts}}
    report = {"model": {"file": spec.path.replace("\\", "/").rsplit("/", 1)[-1], "sha256": spec.model_sha256},
              "point": texts, "parameters": dict(sorted(params.items())), "at": {},
              "status": None, "order": None, "path": None, "reason": "", "first_order": None,
              "second_order": None, "margin": None}
    margin = None
    try:
        model, assignments, gm, M = _setup(spec, i, report)
    except LimitError as exc:
        report.update(status="undecided", reason=str(exc))
    except InputError as exc:  # the loops do not close, a contact does not touch, M is singular there
        report.update(status="infeasible", reason=str(exc))
    else:
        report.update(_decide(spec, model, M, gm, assignments))
        margin = report.pop("_margin", None)
    row = {"index": i}
    for a in grid.axes:
        row[a.name] = str(values[a.name])
        row[f"{a.name}_float"] = float(values[a.name])
    mval = None if margin is None else getattr(margin, "value", None)
    row.update(status=report["status"], order=report["order"], path=report["path"],
               margin=None if mval is None else report["margin"]["value"], margin_float=_approx(mval),
               reason=report["reason"], digest=digest(report))
    return row, report


def _approx(v):
    """A float of an exact margin, for plots only (never for a decision)."""
    if v is None:
        return None
    try:
        return float(v)
    except TypeError:
        import sympy

        return float(sympy.N(v, 17))


def _decide(spec: SweepSpec, model, M, gm, assignments) -> dict:
    from symclosure.core.dispatch import certify

    out = {}
    try:
        result = certify(M, columns=gm.columns, rows=gm.rows, method=spec.method)
    except InputError as exc:  # an entry certify cannot read at this precision, a limit
        return {"status": "undecided", "reason": str(exc)}
    except (ArithmeticError, SymclosureError) as exc:
        if isinstance(exc, AssertionError):  # a certificate that fails its own check: a bug, never a verdict
            raise
        return {"status": "undecided", "reason": f"{type(exc).__name__}: {exc}"}
    # M embedded (as ``certify --json`` does): the evidence a resumed sweep re-checks with symclosure.verify
    first = result.to_json()
    out["first_order"] = {**first, "M": first.get("M") or _texts(M)}  # to_json embeds M itself: no second pass
    out["path"] = getattr(result, "path", None)
    if not result.decided:
        return {**out, "status": "undecided", "reason": result.reason}
    verdict = result.verdict.value
    out.update(status=verdict, order=1)
    try:
        m = _margin(result) if spec.margin else None
    except InputError as exc:  # irrational M: no exact margin LP over its field (docs/margins.rst)
        out["margin"] = {"value": None, "reason": str(exc)}
    else:
        if m is not None:
            out["margin"] = m.to_json()
            out["_margin"] = m
    if verdict != "undetermined" or spec.order == 1:
        return out
    from symclosure.order2.from_model import has_constraint_functions

    if not has_constraint_functions(model):
        out["reason"] = "order 2 needs the contacts given by shapes (pads and features); this model places them by hand"
        return out
    from symclosure.core.certificate import Undecided
    from symclosure.order2.from_model import system_from_model
    from symclosure.order2.second_order import certify_second_order

    try:
        second = certify_second_order(system_from_model(model, assignments), order=spec.series_order,
                                      method=spec.method)
    except InputError as exc:
        out["reason"] = f"order 2 not available: {exc}"
        return out
    except (ArithmeticError, SymclosureError) as exc:
        if isinstance(exc, AssertionError):
            raise
        out["reason"] = f"order 2: {type(exc).__name__}: {exc}"
        return out
    out["second_order"] = second.to_json()
    if isinstance(second, Undecided):
        out["reason"] = f"order 2 undecided: {second.reason}"
        return out
    out.update(status=second.verdict.value, order=second.order, reason=second.reason)
    return out
