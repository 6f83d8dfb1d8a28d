r"""The derivation document of a hand model: from the model file to the equations of the paper.

:func:`derivation_document` writes the model's parameters, the finger
Jacobians :math:`J_k` (eq. 12-14), the transmission ratios :math:`X_{n,k}`
(eq. 31/32) and :math:`\mathbf K` (eq. 26-30), :math:`\mathbf P`,
:math:`\mathbf S` and the palm rows (eq. 18, 23, 35), :math:`\mathbf M`
(eq. 34), and the verdict with its certificate, each equation tagged with the
paper's number where it has one; then the paper's printed forms that the
model reproduces (:mod:`symclosure.latex.comparisons`, read from
``derivations/paper_comparisons.toml``) with remarks computed by comparing
them. :func:`write_derivation` (``symclosure derive``) writes it all or none
through :func:`symclosure.files.write_outputs`.

The text is deterministic (no dates, no absolute paths), so the derivations
checked in under ``derivations/`` are regenerated and compared by the tests::

    python -m symclosure.latex --regenerate
"""

from __future__ import annotations

import argparse
import re
import sys
import tomllib
from fractions import Fraction
from pathlib import Path

import sympy

from symclosure.errors import InputError, UnsupportedEntryError
from symclosure.files import read_text, write_outputs
from symclosure.latex import comparisons, layout
from symclosure.latex.printer import latex, velocity

__all__ = [
    "DERIVATIONS",
    "derivation_document",
    "paper_outcomes",
    "derive_command",
    "main",
    "regenerate",
    "write_derivation",
]

#: The repository's ``derivations/`` directory (the model files and their checked-in .tex).
DERIVATIONS = comparisons.DERIVATIONS

# --------------------------------------------------------------------------- text helpers

_TEXT_ESCAPES = {"\\": r"\textbackslash{}", "&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#", "_": r"\_",
                 "{": r"\{", "}": r"\}", "~": r"\textasciitilde{}", "^": r"\textasciicircum{}"}
_UNICODE = {"§": r"\S{}", "–": "--", "—": "---", "’": "'", "‘": "`", "é": r"\'e", "è": r"\`e",
            "ë": r"\"e", "×": r"$\times$", "≥": r"$\geq$", "≤": r"$\leq$", "θ": r"$\theta$", "ψ": r"$\psi$", "°": r"$^\circ$"}


def _text(s) -> str:
    """Escape text for LaTeX (outside math)."""
    out = "".join(_TEXT_ESCAPES.get(c, c) for c in str(s))
    for a, b in _UNICODE.items():
        out = out.replace(a, b)
    return "".join(c if ord(c) < 128 else "?" for c in out)


def _tt(s) -> str:
    return r"\texttt{" + _text(s) + "}"


def _num(x) -> sympy.Expr:
    """A certificate entry as a sympy number (None: solved from the basis)."""
    if isinstance(x, Fraction):
        return sympy.Rational(x.numerator, x.denominator)
    return sympy.sympify(x)


def _vector(v) -> sympy.Matrix:
    return sympy.Matrix([[_num(x)] for x in v])


_LONG = 1400  # LaTeX characters of a matrix shown whole; longer ones get auxiliary names (cse)


def _display(expr):
    """A shorter, equal form of a symbolic entry for display (trigsimp; the exact values never use it)."""
    if isinstance(expr, sympy.Expr) and expr.has(sympy.sin, sympy.cos) and sympy.count_ops(expr) < 400:
        return sympy.trigsimp(expr)
    return expr


# --------------------------------------------------------------------------- the document


class _Doc:
    """Collects the document; in a fragment only equations (and comments) are kept."""

    def __init__(self, fragment: bool):
        self.fragment = fragment
        self.parts: list[str] = []

    def text(self, s: str) -> None:
        if not self.fragment:
            self.parts.append(s)

    def label(self, s: str) -> None:
        """A short heading of what follows: text in a document, a comment in a fragment."""
        if self.fragment:
            self.comment(re.sub(r"\\[a-zA-Z]+\{([^{}]*)\}", r"\1", s).replace("$", ""))
        else:
            self.parts.append(s)

    def comment(self, s: str) -> None:
        self.parts.append("\n".join("% " + line if line else "%" for line in s.splitlines()))

    def section(self, title: str) -> None:
        if self.fragment:
            self.comment(f"--- {title}")
        else:
            self.parts.append(r"\section{" + title + "}")

    def remark(self, s: str) -> None:
        """A remark: a paragraph in the document, a comment in a fragment."""
        if self.fragment:
            self.comment("Remark: " + re.sub(r"\\[a-zA-Z]+\{([^{}]*)\}", r"\1", s).replace("$", ""))
        else:
            self.parts.append(r"\begin{remark}" + s + r"\end{remark}")

    def eq(self, body: str, tag: str | None = None, small: bool = False) -> None:
        if tag:
            s = "\\begin{equation}\n" + body + "\n\\tag{" + tag + "}\n\\end{equation}"
        else:
            s = "\\begin{equation*}\n" + body + "\n\\end{equation*}"
        if small and not self.fragment:
            s = "{\\footnotesize\n" + s + "\n}"
        self.parts.append(s)

    def align(self, lines: list[str]) -> None:
        if lines:
            self.parts.append("\\begin{align*}\n" + " \\\\\n".join(lines) + "\n\\end{align*}")

    def matrix(self, lhs: str, M, tag: str | None = None, simplify: bool = True) -> None:
        """``lhs = M``; long symbolic matrices are shown with auxiliary names from cse."""
        M = sympy.Matrix(M)
        if M.rows == 0:
            self.text(f"$ {lhs}$ has no rows.")
            if self.fragment:
                self.comment(f"{lhs}: no rows")
            return
        if simplify and M.free_symbols:
            M = M.applyfunc(_display)
        small = M.cols > 8
        temps = []
        if len(latex(M)) > _LONG and M.free_symbols:
            aux = sympy.numbered_symbols("xi_", start=1, real=True)
            temps, (M,) = sympy.cse([M], symbols=aux, optimizations=None)
            temps, M = _inline_trivial(temps, M)
        # entries too wide for the line are named xi_k, and their definitions broken over lines (issue 14)
        M, temps = layout.fit_matrix(M, temps, layout.LINE, _SMALL if small and not self.fragment else 1.0, lhs)
        self.eq(f"{lhs} = {latex(M)}", tag, small)
        if temps:
            self.label("where")
            self.align(_aux_lines(temps))


_SMALL = 9 / 11  # \footnotesize in an 11 pt document


def _aux_lines(temps) -> list[str]:
    """The ``align*`` lines defining the auxiliary names; a long definition is broken (and may name more parts)."""
    temps = list(temps)
    out, i = [], 0
    while i < len(temps):
        t, e = temps[i]
        out += layout.lines(latex(t), e, t, temps=temps)
        i += 1
    return out


def _inline_trivial(temps, reduced):
    """Put back the auxiliary names that stand for trivial expressions (-x, x + y), and renumber."""
    keep, back = [], {}
    for t, e in temps:
        e = e.xreplace(back)
        if sympy.count_ops(e) <= 1 and not e.has(sympy.Function):
            back[t] = e
        else:
            keep.append((t, e))
    rename = {t: sympy.Symbol(f"xi_{i}", real=True) for i, (t, _) in enumerate(keep, 1)}
    keep = [(rename[t], e.xreplace(rename)) for t, e in keep]
    return keep, reduced.xreplace(back).xreplace(rename)


def _w_row(columns) -> str:
    return latex(sympy.Matrix([[velocity(c) for c in columns]])) + "^T"


def _w_vector(columns) -> str:
    return latex(sympy.Matrix([[velocity(c)] for c in columns]))


def _describe(v, columns) -> str:
    """A free direction in words and dotted names (LaTeX math), like report.describe_direction."""
    nonzero = [(c, _num(x)) for c, x in zip(columns, v) if x != 0]
    zero = [c for c, x in zip(columns, v) if x == 0]
    dots = {c: latex(velocity(c)) for c in columns}
    if len(nonzero) == 1:
        text = dots[nonzero[0][0]] + r"\ \text{free}"
    elif len({x for _, x in nonzero}) == 1:
        text = " = ".join(dots[c] for c, _ in nonzero)
    else:
        text = " : ".join(dots[c] for c, _ in nonzero) + " = " + " : ".join(latex(x) for _, x in nonzero)
    if zero:
        text += r",\quad " + " = ".join(dots[c] for c in zero) + " = 0"
    return text


def _definitions(model) -> list[tuple[str, sympy.Expr]]:
    """The ``[definitions]`` of the model file, for display (the model substitutes them)."""
    from symclosure.exact.parse import parse_expression
    from symclosure.model.objects import pose_symbols

    path = Path(model.path) if model.path else None
    if path is None or not path.is_file():
        return []
    try:
        data = tomllib.loads(read_text(path, "a model file (.toml)"))
    except (InputError, tomllib.TOMLDecodeError):
        return []
    defs = data.get("definitions", {})
    symbols = dict(pose_symbols())
    gm = model.matrix
    symbols.update({str(s): s for s in gm.angles + gm.coordinates})
    symbols.update({j: sympy.Symbol(j, real=True) for j in model.grasp.hand.joints})
    out = []
    for name, text in defs.items():
        try:
            e = parse_expression(str(text), f"definitions.{name}", dict(symbols))
        except InputError:
            continue
        symbols[name] = sympy.Symbol(name, real=True)
        out.append((name, e))
    return out


def _configuration_values(model, configuration) -> dict:
    """Exact values of the configuration (symbol -> expression or Angle), errors naming the file."""
    gm = model.matrix
    try:
        return gm.values(configuration)
    except InputError as exc:
        raise InputError(f"{_where(model)}: {exc}") from None


def _where(model) -> str:
    return str(model.path) if model.path else model.name


def _value_latex(v) -> str:
    from symclosure.model.quantities import Angle

    if isinstance(v, Angle):
        return (f"2\\arctan {latex(v.tan_half)}" + r"\quad(\cos = " + latex(v.cos) + r",\ \sin = "
                + latex(v.sin) + ")")
    return latex(v)


def _substitute(X: sympy.Matrix, vals: dict) -> sympy.Matrix:
    """X at the configuration, exactly (angles through their cosines and sines)."""
    from symclosure.model.quantities import Angle

    trig, plain = {}, {}
    angles = []
    for s, v in vals.items():
        if isinstance(v, Angle):
            trig[sympy.cos(s)], trig[sympy.sin(s)] = v.cos, v.sin
            angles.append(s)
        else:
            plain[s] = v

    def one(e):
        if angles and e.has(*angles):
            e = sympy.expand_trig(e).xreplace(trig)
        e = e.xreplace(plain)
        return e if e.is_Rational else sympy.radsimp(sympy.simplify(e))

    return sympy.Matrix(X).applyfunc(one)


def _check_real(model, M: sympy.Matrix, gm) -> None:
    for i in range(M.rows):
        for j in range(M.cols):
            v = M[i, j]
            if v.has(sympy.zoo, sympy.nan, sympy.oo, -sympy.oo):
                raise InputError(f"{_where(model)}: configuration: singular, M[{i}, {j}] ({gm.rows[i]}, column "
                                 f"{gm.columns[j]}) is infinite there")
            if v.is_real is not True:
                raise InputError(f"{_where(model)}: configuration: outside the model's domain, M[{i}, {j}] "
                                 f"({gm.rows[i]}, column {gm.columns[j]}) = {sympy.sstr(v)} is not real; expected "
                                 f"a configuration where the model's geometry exists")


def _matrix_at(model, configuration) -> sympy.Matrix:
    gm = model.matrix
    try:
        M = gm.at(configuration)
    except InputError as exc:
        msg = str(exc)
        raise InputError(msg if msg.startswith(_where(model)) else f"{_where(model)}: {msg}") from None
    _check_real(model, M, gm)
    return M


def _finger_blocks(grasp):
    """(finger, phalanx row range, joint column range) of each finger in P and J."""
    r = c = 0
    for f in grasp.hand.fingers:
        yield f, range(r, r + f.n), range(c, c + f.n)
        r += f.n
        c += f.n


def _parameters(doc: _Doc, model, vals) -> None:
    g = model.grasp
    doc.section("The model")
    if model.source:
        doc.text("Source: " + _text(model.source) + ".")
    doc.text("Object motions studied: $" + ", ".join(latex(velocity(m)) for m in g.object.motions)
             + f"$ ($d = {g.object.d}$). Hand class (\\S II.A.2): {_text(g.hand.hand_class)}.")
    rows = []
    for k, f in enumerate(g.hand.fingers, 1):
        joints = ", ".join(f"${latex(j.symbol)}$ ({j.kind[0]})" for j in f.joints)
        lengths = ", ".join(f"${latex(x)}$" for x in f.lengths)
        base = "$" + latex(sympy.Matrix([list(f.base_position)])) + "$"
        rot = "" if f.base_rotation == sympy.eye(3) else "$" + latex(f.base_rotation) + "$"
        rows.append(f"{k} & {_tt(f.name)} & {joints} & {lengths} & {base} & {rot}")
    doc.text("\\paragraph{Fingers} joints revolute (r) about $z$ or prismatic (p); lengths $l_{i,k}$; base "
             "position and rotation in the palm frame.\n\n\\begin{center}\\small\n\\begin{tabular}{rllllc}\n"
             "\\toprule\n$k$ & finger & joints & $l_{i,k}$ & base & rotation \\\\\n\\midrule\n"
             + " \\\\\n".join(rows) + " \\\\\n\\bottomrule\n\\end{tabular}\n\\end{center}")
    rows = []
    for c in g.contacts:
        if c.on_palm:
            rows.append(f"{_tt(c.name)} & palm & $p_p = {latex(sympy.Matrix([list(c.point)]))}$ & "
                        f"${latex(sympy.Matrix([list(c.normal)]))}$ (palm frame)")
        else:
            where = f"$k = {latex(c.location)}$" + (f", offset ${latex(c.offset)}$" if c.offset != 0 else "")
            normal = "$y$ (phalanx normal)" if c.normal is None else \
                f"${latex(sympy.Matrix([list(c.normal)]))}$ (phalanx frame)"
            rows.append(f"{_tt(c.name)} & {_tt(c.finger)}, phalanx {c.phalanx} & {where} & {normal}")
    rows += _pairing_rows(g, vals)
    if g.object.shape is not None:
        doc.text("\\paragraph{Object} " + _shape_latex(g.object.shape) + " (object frame = palm frame at the zero "
                 "pose). Each contact below is a pad touching a feature of it; its row of $\\boldsymbol{M}$ is the "
                 "gradient of the exact gap $\\varphi_i(w)$ of the two shapes (eq. 6, 11, 34), and the gap is "
                 "proved to be exactly 0 at the configuration.")
    doc.text("\\paragraph{Contacts} frictionless, normals towards the object (eq. 10, 35).\n\n"
             "\\begin{center}\\small\n\\begin{tabular}{l" + _RAGGED.format("0.3") + _RAGGED.format("0.22") + "l}\n"
             "\\toprule\ncontact & on & place & normal \\\\\n"
             "\\midrule\n" + " \\\\\n".join(rows) + " \\\\\n\\bottomrule\n\\end{tabular}\n\\end{center}")
    t = g.hand.transmission
    defs = _definitions(model)
    defs_sub = {}
    for n, e in defs:  # each definition in the coordinates alone, as the model substituted it
        defs_sub[sympy.Symbol(n, real=True)] = e.xreplace(defs_sub)
    items = []
    for m in t.members:
        pos = ""
        if m.position is not None:
            named = [n for n, e in defs if e.xreplace(defs_sub) == m.position] if defs else []
            pos = f", position ${latex(sympy.Symbol(named[-1], real=True)) if named else latex(m.position)}$"
        items.append(f"\\item {m.kind} {_tt(m.name)} ({m.control}{pos})")
    for L in t.links:
        ratio = "" if L.ratio is None else f", ratio ${latex(L.ratio)}$"
        items.append(f"\\item {_text(L.kind.replace('_', ' '))} {_tt(L.source)} $\\to$ {_tt(L.target)}{ratio}: "
                     f"$\\dot q_{{\\mathrm{{{_text(L.source)}}}}} \\mathrel{{+}}= \\rho\\,"
                     f"\\dot q_{{\\mathrm{{{_text(L.target)}}}}}$")
    for d in t.drives:
        items.append(f"\\item {_text(d.kind.replace('_', '-'))} drive {_tt(d.source)} $\\to$ finger {_tt(d.finger)}"
                     + _drive_parameters(d))
    for u in t.unidirectional:
        rel = f" relative to {_tt(u.relative_to)}" if u.relative_to else ""
        items.append(f"\\item unidirectional {_tt(u.name)} ({_text(u.kind)}) at {_tt(u.at)}{rel}, "
                     f"$\\delta = {u.direction}$")
    if items:
        doc.text("\\paragraph{Transmission} (eq. 1-4, 24-25)\n\\begin{itemize}\n" + "\n".join(items)
                 + "\n\\end{itemize}")
    if defs:
        doc.label("\\paragraph{Definitions} (substituted everywhere)")
        doc.align([f"{latex(sympy.Symbol(n, real=True))} &= {latex(e)}" for n, e in defs])
    if model.configuration or vals:
        given = model.configuration
        lines = [f"{latex(s)} &= {_value_latex(v)}" for s, v in vals.items() if str(s) in given]
        doc.label("\\paragraph{Configuration} (exact; coordinates that M does not depend on are omitted)")
        doc.align(lines)


def _vector_latex(v) -> str:
    return latex(sympy.Matrix([list(v)]))


def _shape_latex(shape) -> str:
    """The object's shape and its exact dimensions (``box``: size, centre ...)."""
    import dataclasses

    parts = []
    for f in dataclasses.fields(shape):
        v = getattr(shape, f.name)
        if f.name == "name" or callable(v) or isinstance(v, (list, dict)):
            continue
        if isinstance(v, tuple) and any(x is None for x in v):  # an arc polygon's straight edges
            text = "$(" + ", ".join("\\infty" if x is None else latex(x) for x in v) + ")$"
        elif isinstance(v, tuple) and v and isinstance(v[0], tuple):
            text = ", ".join(f"${_vector_latex(x)}$" for x in v)
        elif isinstance(v, tuple):
            text = f"${_vector_latex(v)}$"
        elif isinstance(v, sympy.Basic):
            text = f"${latex(v)}$"
        else:
            continue
        parts.append(f"{_text(f.name.replace('_', ' '))} {text}")
    kind = re.sub(r"(?<=[a-z])(?=[A-Z])", " ", type(shape).__name__).lower()  # ArcPolygon: "arc polygon"
    return f"{_text(kind)}: " + "; ".join(parts)


def _pad_latex(pad) -> str:
    """A pad in its phalanx frame (or the palm's plane), in words and exact numbers."""
    from symclosure.model import shapes

    if isinstance(pad, shapes.FlatPad):
        return f"flat pad {_tt(pad.name)} from ${_vector_latex(pad.start[:2])}$ to ${_vector_latex(pad.end[:2])}$"
    if isinstance(pad, shapes.PointTip):
        return f"point tip {_tt(pad.name)} at ${_vector_latex(pad.point[:2])}$"
    if isinstance(pad, shapes.RoundedPad):
        return f"rounded pad {_tt(pad.name)}, centre ${_vector_latex(pad.center[:2])}$, radius ${latex(pad.radius)}$"
    return f"palm plane through ${_vector_latex(pad.point)}$"  # PalmPad


def _pairing_rows(grasp, vals) -> list[str]:
    """Table rows of the geometric contacts: the pad, the feature, and the contact point and unit normal at the configuration."""
    from symclosure.exact.sign import tidy
    from symclosure.model.geometry import displacement_symbols

    zero = {d: 0 for d in displacement_symbols(grasp.object.motions).values()}
    rows = []
    for c in grasp.pairings:
        cf = grasp.contact_functions[c.name]
        p = _substitute(sympy.Matrix(cf.point).xreplace(zero), vals)
        n = _substitute(sympy.Matrix(cf.normal).xreplace(zero), vals)
        n = (n / sympy.sqrt(n.dot(n))).applyfunc(tidy)
        on = "palm" if c.on_palm else f"{_tt(c.finger)}, phalanx {c.phalanx}"
        rows.append(f"{_tt(c.name)} & {on}: {_pad_latex(c.pad)} & {_text(c.feature)} at ${_vector_latex(p)}$ & "
                    f"${_vector_latex(n)}$ (palm frame)")
    return rows


def _drive_parameters(d) -> str:
    m = d.model
    if d.kind == "tendon":
        return ": radii " + ", ".join(f"$r_{{{i + 1}}} = {latex(r)}$" for i, r in enumerate(m.radii))
    parts = []
    for i, st in enumerate(m.stages, 1):
        off = st.offset.angle if hasattr(st.offset, "angle") else st.offset
        parts.append(f"stage {i}: $a_{{{i}}} = {latex(st.crank)}$, $b_{{{i}}} = {latex(st.coupler)}$, "
                     f"$c_{{{i}}} = {latex(st.rocker)}$, $\\epsilon_{{{i}}} = {latex(off)}$")
    crank = ", ".join(f"${latex(sympy.Symbol(v, real=True))}$" for v in d.coordinates.values())
    return f" (cranks {crank}): " + "; ".join(parts)


def _jacobians(doc: _Doc, model, vals) -> None:
    g, gm = model.grasp, model.matrix
    doc.section("Finger Jacobians (eq. 11-16)")
    doc.text("Row $i$ of $\\boldsymbol{J}_k$ is the velocity of phalanx $i$ at its contact along the contact "
             "normal, $v^{y,p}_k = \\boldsymbol{J}_k\\dot\\theta_k$ (eq. 11), derived from the forward kinematics; "
             "for revolute fingers with contacts along the phalanx normals it is eq. 12-14. Phalanges without a "
             "contact keep a symbolic $k_{i,k}$ (removed by $\\boldsymbol{S}$).")
    for k, (f, rr, cc) in enumerate(_finger_blocks(g), 1):
        Jk = gm.J.extract(list(rr), list(cc))
        doc.text(f"Finger {k} ({_tt(f.name)}), $\\dot\\theta_{{{k}}} = {_w_row([j.name for j in f.joints])}$:")
        doc.matrix(f"\\boldsymbol{{J}}_{{{k}}}", Jk, "12" if all(j.kind == "revolute" for j in f.joints) else "11")
        if Jk.free_symbols:
            doc.matrix(f"\\boldsymbol{{J}}_{{{k}}}\\big|_{{\\text{{conf.}}}}", _substitute(Jk, vals), None)


def _transmission(doc: _Doc, model, vals, remarks: list) -> None:
    g, gm = model.grasp, model.matrix
    doc.section("Transmission and unidirectional constraints (eq. 26-32)")
    for d in g.hand.transmission.drives:
        _drive(doc, model, d, vals, remarks)
    doc.text("Each unidirectional mechanism gives the row $\\delta$ times the velocity row of the member it "
             "sits on, composed along the transmission graph to the joints (eq. 24-27): "
             "$\\dot q_u = \\boldsymbol{K}\\dot\\theta \\geq 0$ (eq. 26).")
    if gm.K.rows:
        doc.matrix("\\boldsymbol{K}", gm.K, "26")
    else:
        doc.text("There is no unidirectional mechanism: $\\boldsymbol{K}$ has no rows.")
        doc.comment("K has no rows")
    if gm.L.rows:
        doc.text("Position-controlled (locked) actuators are equalities $r\\dot\\theta = 0$, entered as the two "
                 "opposite rows $r$ and $-r$:")
        doc.matrix("\\boldsymbol{L}", gm.L, None)


def _ratios_remark(c, X, undecided: str, equal: str, different: str) -> str:
    """The remark on a drive's derived row c against the printed ratios X (eq. 31 or 32: X_n = -c_n), decided exactly."""
    same = comparisons.all_same((-x, y) for x, y in zip(c, X)) if len(c) == len(X) else False
    return undecided if same is None else (equal if same else different)


def _drive(doc: _Doc, model, d, vals, remarks: list) -> None:
    finger = next(f for f in model.grasp.hand.fingers if f.name == d.finger)
    k = [f.name for f in model.grasp.hand.fingers].index(d.finger) + 1
    joint_row = sympy.Matrix([[velocity(j.name) for j in finger.joints]]).T
    bar = f"\\dot\\theta_{{a,{k}}}"
    if d.kind == "tendon":
        from symclosure.model import tendon

        c = tendon.actuation_row(d.model)
        X32 = tendon.eq32_ratios(d.model.radii)
        doc.text(f"Finger {k} ({_tt(finger.name)}) is driven through pulleys and cables (Fig. 7b). Differentiating "
                 f"the constant cable lengths gives the row $c$ with ${bar} = c\\,\\dot\\theta_{{{k}}}$, and "
                 f"$X_{{n,{k}}} = -c_n$:")
        doc.eq(f"{bar} = {latex(c)}{latex(joint_row)}", None)
        doc.eq(", ".join(f"X_{{{n},{k}}} = -\\prod_{{i=1}}^{{{n}}} \\frac{{r_{{2i,{k}}}}}{{r_{{2i-1,{k}}}}} = "
                         f"{latex(x)}" for n, x in enumerate(X32, 1)), "32")
        derived = f"Finger {k}: the ratios derived from the cable lengths"
        remarks.append(_ratios_remark(
            c, X32, f"Finger {k}: whether the ratios derived from the cable lengths equal eq. 32 as printed could "
                    "not be decided exactly.",
            f"{derived} equal eq. 32 as printed ($X_{{1,{k}}} = {latex(X32[0])}$ included).",
            f"{derived} differ from eq. 32 as printed."))
    else:
        from symclosure.model import fourbar

        at = fourbar.drive_values(d, finger, vals)
        c = fourbar.actuation_row(d.model, at)
        doc.text(f"Finger {k} ({_tt(finger.name)}) is driven through {d.model.n - 1} four-bar stages (Fig. 7a). "
                 f"Implicit differentiation of the loop closures gives, at the configuration, the row $c$ with "
                 f"${bar} = c\\,\\dot\\theta_{{{k}}}$ ($\\dot\\theta_{{a,{k}}}$: the actuation bar against the "
                 f"palm, relative joint angles, eq. 29):")
        doc.eq(f"{bar} = {latex(c)}{latex(joint_row)}", None)
        try:
            h = fourbar.h_distances(d.model, at)
        except InputError:
            h = None
        if h is not None:
            X31 = fourbar.ratios_from_h(h, d.model.lengths)
            doc.eq(", ".join(f"h_{{{i},{k}}} = {latex(x)}" for i, x in enumerate(h, 2)), None)
            doc.eq(", ".join(f"X_{{{n},{k}}} = -\\prod_{{i=2}}^{{{n}}} \\frac{{h_{{i,{k}}}}}{{h_{{i,{k}}} + "
                             f"l_{{i-1,{k}}}}} = {latex(x)}" for n, x in enumerate(X31, 1)), "31")
            measured = f"Finger {k}: with $h_{{i,{k}}}$ measured from the geometry, eq. 31"
            ratios = f"the derived ratios $X_{{n,{k}}} = -c_n$, the empty product $X_{{1,{k}}} = -1$ included."
            remarks.append(_ratios_remark(
                c, X31, f"Finger {k}: whether eq. 31, with $h_{{i,{k}}}$ measured from the geometry, gives the "
                        "derived ratios could not be decided exactly.",
                f"{measured} gives {ratios}", f"{measured} does not give {ratios}"))
    printed = sympy.Matrix([[2 - (-c[0])] + [c[j] for j in range(1, c.cols)]])
    if comparisons.same(printed[0], c[0]) is False:  # 2 - X_1 vs -X_1: they differ by 2, always
        remarks.append(
            f"Eq. 30 prints the row of finger {k} as $[2 - X_{{1,{k}}}, -X_{{2,{k}}}, \\dots]$; with the $X$ of "
            f"eq. 31/32 that is ${latex(printed)}$, but the derived row is ${latex(c)} = [-X_{{1,{k}}}, "
            f"-X_{{2,{k}}}, \\dots]$. The first entry $2 - X_{{1,{k}}}$ is right only if $X_{{1,{k}}}$ is read as "
            f"the entry $T_{{11}} = 1$ of the transmission matrix of [36] (then $2 - 1 = 1$); with eq. 31/32's own "
            f"$X_{{1,{k}}}$ it is wrong (see derivations/sarah\\_row.md). symclosure always uses the derived row.")


def _contacts(doc: _Doc, model, vals) -> None:
    gm = model.matrix
    doc.section("Contact rows, selection and palm (eq. 17-23, 35)")
    doc.text("One row $\\hat n_i^T = [n_i^T, (p_i\\times n_i)^T]$ per phalanx (eq. 6), restricted to the studied "
             "motions $\\dot u = " + _w_row(model.grasp.object.motions) + "$:")
    doc.matrix("\\boldsymbol{P} = \\boldsymbol{N}^T\\boldsymbol{G}^T", gm.P, "18")
    if gm.P.free_symbols:
        doc.matrix("\\boldsymbol{P}\\big|_{\\text{conf.}}", _substitute(gm.P, vals), None)
    doc.matrix("\\boldsymbol{S}", gm.S, "23")
    if gm.palm.rows:
        doc.matrix("\\hat{\\boldsymbol{n}}_p^T", gm.palm, "35")
    else:
        doc.text("No contact with the palm: $\\hat{\\boldsymbol{n}}_p$ has no rows (eq. 35).")


def _constraint_matrix(doc: _Doc, model, M) -> None:
    gm = model.matrix
    doc.section("The matrix M of all unilateral constraints (eq. 33-34)")
    blocks = ["\\boldsymbol{S}\\boldsymbol{P} & -\\boldsymbol{S}\\boldsymbol{J}"]
    if gm.K.rows:
        blocks.append("\\boldsymbol{0} & \\boldsymbol{K}")
    if gm.L.rows:
        blocks.append("\\boldsymbol{0} & \\boldsymbol{L}")
    if gm.palm.rows:
        blocks.append("\\hat{\\boldsymbol{n}}_p^T & \\boldsymbol{0}")
    doc.eq("\\dot q_c = \\boldsymbol{M}\\dot w, \\qquad \\boldsymbol{M} = \\begin{bmatrix}" + " \\\\ ".join(blocks)
           + "\\end{bmatrix},\\qquad \\dot w = " + _w_vector(gm.columns), "34")
    doc.text(f"$g = {gm.g}$ grasp motion components and $n_k = {gm.n_k}$ unilateral constraints"
             + (" ($n_k < g + 1$: never first-order form-closed, eq. 51)." if gm.n_k < gm.g + 1 else "."))
    if gm.matrix.free_symbols and len(latex(gm.matrix)) <= _LONG:
        doc.matrix("\\boldsymbol{M}", gm.matrix, None)
    doc.label("At the configuration:")
    doc.matrix("\\boldsymbol{M}", M, "34", simplify=False)
    rows = " \\\\\n".join(f"{i + 1} & {_text(r)}" for i, r in enumerate(gm.rows))
    doc.text("\\begin{center}\\small\n\\begin{tabular}{rl}\n\\toprule\nrow & constraint \\\\\n\\midrule\n" + rows
             + " \\\\\n\\bottomrule\n\\end{tabular}\n\\end{center}")


def _verdict(doc: _Doc, model, M):
    """The verdict section; returns the certification (None when there is no verdict)."""
    from symclosure.core.certificate import Undecided, Verdict
    from symclosure.core.dispatch import certify

    gm = model.matrix
    doc.section("Verdict (eq. 36-38)")
    try:
        result = certify(M, columns=list(gm.columns), rows=list(gm.rows))
    except UnsupportedEntryError as exc:
        doc.text("$\\boldsymbol{M}$ has irrational entries at this configuration; the verdict needs the irrational "
                 "path of the certification, which refused it: " + _text(exc) + ".")
        doc.comment("verdict: needs the irrational path (" + str(exc) + ")")
        return None
    if isinstance(result, Undecided):
        doc.text("Undecided (not a verdict): " + _text(result.reason) + "; would decide: " + _text(result.needs) + ".")
        doc.comment("undecided: " + result.reason)
        return None
    cert = result.certificate
    path = "" if result.path == "rational" else f" on the {_text(result.path)} path"
    doc.text(f"\\textbf{{{result.verdict.value}}} at first order, decided exactly{path} and verified by the "
             "independent exact checker.")
    doc.comment(f"verdict: {result.verdict.value}")
    if result.verdict is Verdict.NOT_FORM_CLOSED:
        doc.text("A grasp motion satisfies every constraint strictly (eq. 36):")
        v = _vector(cert.motion)
        Mv = (M * v).applyfunc(sympy.radsimp)
        doc.eq(f"\\begin{{gathered}}\\dot w^T = {latex(v.T)}, \\\\ (\\boldsymbol{{M}}\\dot w)^T = {latex(Mv.T)} > 0"
               "\\end{gathered}", "36", small=M.cols > 8)
    elif result.verdict is Verdict.FORM_CLOSED:
        basis = ", ".join(str(i + 1) for i in cert.basis_rows)
        doc.text(f"Weights $\\lambda > 0$ with $\\lambda^T\\boldsymbol{{M}} = 0$, and rows {basis} of "
                 "$\\boldsymbol{M}$ are nonsingular (rank $g$): $C = \\{0\\}$ (eq. 37).")
        doc.eq(f"\\lambda^T = {latex(_vector(cert.weights).T)}", "37", small=len(cert.weights) > 8)
    else:
        doc.text("No grasp motion is strict in every row (weights $\\lambda \\geq 0$, $\\lambda \\neq 0$, "
                 "$\\lambda^T\\boldsymbol{M} = 0$, Gordan) but the cone $C = \\{\\dot w : \\boldsymbol{M}\\dot w "
                 "\\geq 0\\}$ is not $\\{0\\}$ (eq. 38): first order cannot decide, a higher-order analysis is needed.")
        weights = [("\\text{solved}" if x is None else latex(_num(x))) for x in cert.weights]
        doc.eq("\\lambda^T = \\begin{bmatrix}" + " & ".join(weights) + "\\end{bmatrix}", "38",
               small=len(weights) > 8)
        eq_rows = ", ".join(str(i + 1) for i in result.equality_rows)
        doc.text(f"Rows {eq_rows} vanish on every free motion. The free motions:")
        cone = result.free_cone
        if cone is None:
            doc.text("(the free cone is not computed on this path)")
        else:
            lines = []
            for v in cone.lineality:
                lines.append(f"\\dot w &= t\\,{latex(_vector(v).T)}^T,\\ t\\ \\text{{real}}: &&"
                             f"{_describe(v, gm.columns)}")
            for v in cone.rays:
                lines.append(f"\\dot w &= t\\,{latex(_vector(v).T)}^T,\\ t \\geq 0: &&{_describe(v, gm.columns)}")
            doc.align(lines)
            if doc.fragment:
                for v in cone.lineality:
                    doc.comment("free line: " + ", ".join(map(str, v)))
    return result


def _sign_word(x: int) -> str:
    return {1: "> 0", 0: "= 0", -1: "< 0"}[x]


def _second_order(doc: _Doc, model, configuration, result) -> None:
    r"""The order-2 section of an undetermined grasp: :math:`\varphi_i(w)`, :math:`\lambda`, Z, the Hessians, Q, R, the verdict.

    The constraint functions are those ``symclosure certify`` uses
    (:func:`symclosure.order2.from_model.system_from_model`), decided by
    :func:`symclosure.order2.second_order.certify_second_order` and re-checked by
    :func:`symclosure.verify.order2.check_second_order_report`.
    """
    from symclosure.core.certificate import Undecided, Verdict
    from symclosure.order2.from_model import has_constraint_functions, system_from_model
    from symclosure.order2.second_order import certify_second_order

    if result is None or result.verdict is not Verdict.UNDETERMINED:
        return
    if not has_constraint_functions(model):
        doc.text("Order 2 needs the constraint functions $\\varphi_i(w)$, which come from the shapes of the object "
                 "and the pads; contacts placed by hand (a location and a normal) give only $\\boldsymbol{M}$, so "
                 "\\texttt{symclosure certify} stops at first order for this model too.")
        doc.comment("order 2: not available (contacts placed by hand)")
        return
    doc.section("Second order (beyond eq. 38)")
    try:
        system = system_from_model(model, configuration)
        second = certify_second_order(system)
    except InputError as exc:
        doc.text("Order 2 from this model is not available: " + _text(exc) + ".")
        doc.comment("order 2: not available (" + str(exc) + ")")
        return
    if isinstance(second, Undecided):  # pragma: no cover - first order was decided above
        doc.text("Order 2: undecided (not a verdict): " + _text(second.reason) + ".")
        doc.comment("order-2 verdict: undecided")
        return
    cert = second.certificate
    w = sympy.Matrix([[sympy.Symbol(c, real=True)] for c in system.columns])
    doc.text("First order is undetermined, so \\texttt{symclosure certify} goes on to order 2 "
             "(docs/higher\\_order.rst) with the constraint functions the model generates: the exact gap of each "
             "contact between the shapes, and for a unidirectional or locked member the change of its position "
             "(eq. 4, 24-27). The variables are displacements from the configuration, $w_0 = 0$ (the object "
             "rotated about the palm origin, then translated; each joint from its value), and the gradients at "
             "$w_0$ are the rows of $\\boldsymbol{M}$ (eq. 34). The equations tagged O2 go beyond the paper, "
             "whose \\S{}V studies neighbour configurations instead (not a proof).")
    doc.eq(f"\\varphi_i(w) \\geq 0,\\quad \\varphi_i(0) = 0,\\quad \\nabla\\varphi_i(0) = \\boldsymbol{{M}}_i,\\qquad "
           f"w = {latex(w.T)}^T", "O2.1")
    doc.text("In the order of the rows of $\\boldsymbol{M}$: " + "; ".join(
        f"$\\varphi_{{{i}}}$ {_text(n)}" for i, n in enumerate(system.names, 1)) + ".")
    phis, temps = [], []
    for i, phi in enumerate(system.functions, 1):
        phis += layout.lines(f"\\varphi_{{{i}}}(w)", phi, temps=temps)
    doc.align(phis)
    if temps:
        doc.label("where")
        doc.align(_aux_lines(temps))
    lam = [_num(x) for x in cert.weights]
    E = list(second.first.equality_rows)
    doc.text("Weights $\\lambda \\geq 0$ with $\\lambda^T\\boldsymbol{M} = 0$ (eq. 38), supported on the rows "
             f"$E = \\{{{', '.join(str(i + 1) for i in E)}\\}}$ that vanish on every free motion"
             + (", unique up to a positive factor:" if cert.weights_unique else
                " (not unique; the ones below decide):"))
    doc.eq("\\lambda^T = " + latex(sympy.Matrix([lam])), "38", small=len(lam) > 8)
    Z = sympy.Matrix([[_num(x) for x in z] for z in cert.basis]).T
    doc.text("The columns of $\\boldsymbol{Z}$ are a basis of $\\ker\\boldsymbol{M}_E$, which holds every "
             "first-order free motion:")
    doc.matrix("\\boldsymbol{Z}", Z, "O2.2", simplify=False)
    used, zero = [], []
    for i, li in enumerate(lam):
        if li == 0:
            continue
        H = sympy.Matrix(system.hessian(i))
        (zero if H.is_zero_matrix else used).append((i, H))
    linear = ", ".join("$\\varphi_{" + str(i + 1) + "}$" for i, _ in zero)
    doc.text("The Hessians at $w_0$ of the constraints with $\\lambda_i \\neq 0$"
             + (f" (those of {linear} vanish: linear in $w$)" if zero else "") + ":")
    for i, H in used:
        doc.matrix(f"\\nabla^2\\varphi_{{{i + 1}}}(0)", H, None, simplify=False)
    Q = sympy.Matrix([[_num(x) for x in row] for row in cert.form])
    R = sympy.Matrix([[_num(x) for x in row] for row in cert.reduced_form])
    doc.matrix("\\boldsymbol{Q} = \\sum_i \\lambda_i \\nabla^2\\varphi_i(0)", Q, "O2.3", simplify=False)
    doc.matrix("\\boldsymbol{R} = \\boldsymbol{Z}^T\\boldsymbol{Q}\\boldsymbol{Z}", R, "O2.4", simplify=False)
    minors = ",\\quad ".join(f"D_{{{k}}} = {latex(_num(m))} {_sign_word(sg)}"
                             for k, (m, sg) in enumerate(zip(cert.minors, cert.minor_signs), 1))
    p, z0, m = cert.inertia
    doc.text("Its leading principal minors, each sign proved exactly, and its inertia "
             f"({p} positive, {z0} zero, {m} negative squares):")
    doc.eq(minors, "O2.5")
    verdict = second.verdict
    doc.comment(f"order-2 verdict: {verdict.value}")
    if verdict is Verdict.FORM_CLOSED:
        doc.text(f"\\textbf{{form-closed}} at order 2: $\\boldsymbol{{R}}$ is negative definite (Sylvester: "
                 f"$(-1)^k D_k > 0$), so every nonzero free motion $v$ has $v^T\\boldsymbol{{Q}}v < 0$ with the "
                 f"multipliers $\\lambda$, and $w_0$ is an isolated point of $\\{{w : \\varphi(w) \\geq 0\\}}$: no "
                 f"motion of the grasp respects every constraint.")
    elif verdict is Verdict.NOT_FORM_CLOSED and cert.escape is not None:
        esc = cert.escape
        v = sympy.Matrix([_num(x) for x in esc.direction])
        a = sympy.Matrix([_num(x) for x in esc.acceleration])
        t = sympy.Symbol("t", real=True)
        path = f"w(t) = t\\,{latex(v.T)}^T" + ("" if esc.straight else f" + \\frac{{t^2}}{{2}}\\,{latex(a.T)}^T")
        doc.text("\\textbf{not-form-closed} at order 2: along the path below, $t \\geq 0$, every $\\varphi_i(w(t))$ "
                 "has a positive first nonzero Taylor coefficient or vanishes identically (proved by exact "
                 "cancellation), so it stays $\\geq 0$ for small $t > 0$: the grasp moves.")
        doc.eq(path + ",\\quad t \\geq 0", "O2.6")
        leads = []
        for i, (k, c) in enumerate(esc.leading, 1):
            if k is None:
                leads.append(f"\\varphi_{{{i}}}(w(t)) &\\equiv 0")
            else:
                term = latex(_num(c) * t ** k)
                leads.append(f"\\varphi_{{{i}}}(w(t)) &= {term} + O(t^{{{k + 1}}})")
        doc.align(leads)
    else:
        doc.text(f"\\textbf{{{verdict.value}}} at order 2: " + _text(second.reason) + ".")
    _second_order_check(doc, second, system)


def _second_order_check(doc: _Doc, second, system) -> None:
    """Say whether the independent verifier re-derives the order-2 certificate from the functions."""
    from symclosure.verify.order2 import check_second_order_report

    check = check_second_order_report(second.to_json(), system.to_json())
    if check.ok:
        doc.text("The independent verifier (\\texttt{symclosure.verify.order2}) re-derives the Hessians, "
                 "$\\boldsymbol{R}$, its minors and their signs from the functions and accepts this certificate.")
    else:
        doc.text("The independent verifier did not accept this certificate: "
                 + _text("; ".join(map(str, check.problems))[:400]) + ".")
    doc.comment(f"order 2 re-checked by the verifier: {'accepted' if check.ok else 'refused'}")


def _definitions_at(model, vals) -> dict:
    """The model's ``[definitions]`` evaluated at the configuration (name -> exact value)."""
    at: dict = {}
    for name, e in _definitions(model):
        at[name] = sympy.radsimp(e.xreplace(_plain(vals)).xreplace(_at_symbols(at)))
    return at


def _at_symbols(at: dict) -> dict:
    return {sympy.Symbol(n, real=True): v for n, v in at.items()}


def _plain(vals: dict) -> dict:
    from symclosure.model.quantities import Angle

    return {s: (v.expr if isinstance(v, Angle) else v) for s, v in vals.items()}


# --------------------------------------------------------------------------- assembling


#: A table column of this fraction of the text width, set ragged right (long pads and features wrap).
_RAGGED = ">{{\\raggedright\\arraybackslash}}p{{{}\\textwidth}}"

_PREAMBLE = r"""\documentclass[11pt]{article}
\usepackage[a4paper,margin=2cm]{geometry}
\usepackage{amsmath,amssymb,amsthm,array,booktabs}
\sloppy
\setcounter{MaxMatrixCols}{20}
\allowdisplaybreaks
\newtheorem*{remark}{Remark}
\setlength{\parindent}{0pt}
\setlength{\parskip}{4pt}
\begin{document}
"""


def _load(model):
    from symclosure.model.modelfile import Model, load

    if isinstance(model, Model):
        return model
    return load(model)


def derivation_document(model, configuration=None, fragment: bool = False) -> str:
    r"""The LaTeX derivation of a model at a configuration.

    Parameters
    ----------
    model : Model or path
        A model (:func:`symclosure.model.modelfile.load`) or the path of a model file.
    configuration : mapping, optional
        Coordinate name -> exact value (``"30 deg"``, ``"1/2"``); the model's
        ``[configuration]`` updated by it. Default: the model's configuration.
    fragment : bool
        Only the equations (amsmath), for ``\input`` into a paper.

    Returns
    -------
    str
        A standalone document (``article``, amsmath, amsthm, booktabs,
        geometry) or a fragment.

    Raises
    ------
    InputError
        A model that does not load, a configuration outside the model's domain
        or a singular configuration (the message names the file and the place).

    Examples
    --------
    >>> text = derivation_document(str(DERIVATIONS / "fig3c.toml"), fragment=True)
    >>> "\\tag{41}" in text and "\\tag{34}" in text
    True
    """
    model = _load(model)
    configuration = model.configuration_with(dict(configuration or {}))
    vals = _configuration_values(model, configuration)
    M = _matrix_at(model, configuration)
    doc = _Doc(fragment)
    source = Path(model.path).name if model.path else "model"
    remarks: list[str] = []
    doc.comment(f"Derivation of {source} generated by symclosure (symclosure derive {source}); do not edit.")
    if not fragment:
        doc.parts.append(_PREAMBLE.rstrip("\n"))
        doc.parts.append("\\section*{" + _text(model.name) + "}\nDerivation generated by symclosure from "
                         + _tt(source) + " following Krut et al., IEEE T-RO 26(5), 2010; equation numbers in "
                         "parentheses are the paper's.")
    _parameters(doc, model, vals)
    _jacobians(doc, model, vals)
    _transmission(doc, model, vals, remarks)
    _contacts(doc, model, vals)
    _constraint_matrix(doc, model, M)
    result = _verdict(doc, model, M)
    _second_order(doc, model, configuration, result)
    forms, found = comparisons.compare(model, M, vals, result, lambda: _definitions_at(model, vals))
    remarks += found
    notes = list(model.matrix.notes)
    if forms or remarks or notes:
        doc.section("The paper's printed forms, and remarks")
        for body, tag in forms:
            doc.eq(body, tag)
        for r in remarks:
            doc.remark(r)
        for n in notes:
            doc.remark(_text(n))
    if not fragment:
        doc.parts.append("\\end{document}")
    return "\n\n".join(doc.parts) + "\n"


def paper_outcomes(model, configuration=None) -> list:
    """The paper comparisons of a model at a configuration: ``[(comparison, outcome, remark)]``.

    ``outcome`` is True, False or None (could not be decided); see
    :func:`symclosure.latex.comparisons.outcomes`.
    """
    from symclosure.core.certificate import Undecided
    from symclosure.core.dispatch import certify

    model = _load(model)
    configuration = model.configuration_with(dict(configuration or {}))
    vals = _configuration_values(model, configuration)
    M = _matrix_at(model, configuration)
    gm = model.matrix
    try:
        result = certify(M, columns=list(gm.columns), rows=list(gm.rows))
    except UnsupportedEntryError:
        result = None
    if isinstance(result, Undecided):
        result = None
    return comparisons.outcomes(model, M, vals, result, lambda: _definitions_at(model, vals))


def write_derivation(path, model, configuration=None, fragment: bool = False) -> Path:
    """Write :func:`derivation_document` to ``path`` atomically (a failure leaves no file behind).

    The document is built in memory first, then written by
    :func:`symclosure.files.write_outputs` (a temporary file beside it, moved
    into place; permissions from the umask), so a failure never leaves a
    half-written file (and keeps an older one).
    """
    out = Path(path)
    if out.suffix.lower() != ".tex":
        raise InputError(f"{path}: the derivation is LaTeX; expected an output file ending in .tex")
    if out.is_dir():
        raise InputError(f"{path}: is a directory; expected the .tex file to write")
    parent = out.parent
    if not parent.is_dir():
        raise InputError(f"{path}: cannot write the derivation, the directory {parent} does not exist")
    text = derivation_document(model, configuration, fragment)
    write_outputs({out: text})
    return out


def derive_command(args) -> int:
    """``symclosure derive``: write the derivation; InputError for bad input (the CLI prints it)."""
    from symclosure.model.modelfile import load, parse_assignments, parse_parameters

    model = load(args.model, parse_parameters(getattr(args, "param", None), args.model))
    at = parse_assignments(args.at, f"{args.model}: --at")
    write_derivation(args.output, model, at, args.fragment)
    print(f"wrote {args.output}")
    return 0


def regenerate(directory=None, check: bool = False) -> list[Path]:
    """Regenerate ``DIR/*.tex`` from ``DIR/*.toml`` (default: the repository's ``derivations/``).

    Returns the files written (those that were stale or missing); with
    ``check``, writes nothing and returns the stale or missing files.
    """
    directory = Path(directory) if directory is not None else DERIVATIONS
    stale, outputs = [], {}
    for toml in sorted(directory.glob("*.toml")):
        if toml.name == comparisons.COMPARISONS_FILE.name:  # data about the models, not a model
            continue
        tex = toml.with_suffix(".tex")
        text = derivation_document(toml)
        if tex.is_file() and read_text(tex, "a derivation (.tex)") == text:
            continue
        stale.append(tex)
        outputs[tex] = text
    if not check:
        write_outputs(outputs)
    return stale


def main(argv=None) -> int:
    """``python -m symclosure.latex --regenerate | --check [--directory DIR]``; returns the exit status."""
    p = argparse.ArgumentParser(prog="python -m symclosure.latex",
                                description="Regenerate (or check) derivations/*.tex from derivations/*.toml.")
    p.add_argument("--regenerate", action="store_true", help="write the stale .tex files")
    p.add_argument("--check", action="store_true", help="exit 1 if a .tex file is stale")
    p.add_argument("--directory", default=None, help="default: the repository's derivations/")
    args = p.parse_args(argv)
    if not (args.regenerate or args.check):
        p.error("give --regenerate or --check")
    try:
        files = regenerate(args.directory, check=args.check)
    except InputError as exc:
        print(f"symclosure: error: {exc}", file=sys.stderr)
        return 2
    for f in files:
        print(("stale: " if args.check else "wrote ") + str(f))
    return 1 if args.check and files else 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
