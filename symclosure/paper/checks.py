r"""The checks of the paper audit: each computes one claim's status from symclosure's own results.

A check is a function ``(claim, context) -> (status, observed)``, registered
in :data:`CHECKS` under the name a claim gives in ``check``. ``status`` is
:data:`AGREES`, :data:`DISAGREES` (an erratum) or :data:`CANNOT` (cannot be
checked here, and ``observed`` says why). Every status is computed when the
check runs: by certifying a model (eq. 36-38), the exact order-2 test, the
comparisons of the printed matrices (:mod:`symclosure.latex.comparisons`), the
Table I audit (:mod:`symclosure.catalogue`), or by reading the seed text
(section headings, the reference list as printed). Nothing here knows a
claim's expected answer.
"""

from __future__ import annotations

import functools
import re
from fractions import Fraction
from pathlib import Path

from symclosure.errors import InputError

__all__ = ["AGREES", "CANNOT", "CHECKS", "DISAGREES", "STATUSES", "Context"]

#: the paper agrees with what symclosure computes.
AGREES = "agrees"
#: an erratum: the paper disagrees with what symclosure computes.
DISAGREES = "disagrees"
#: the claim cannot be checked here (the row says why).
CANNOT = "cannot be checked here"
#: Every status a claim can have.
STATUSES = (AGREES, DISAGREES, CANNOT)
ROOT = Path(__file__).resolve().parents[2]


class Context:
    """What the checks share: the repository root and the seed text (None when it is not found)."""

    def __init__(self, root: Path = ROOT, seed: str | None = None):
        self.root = Path(root)
        self.seed = seed

    def path(self, relative: str) -> Path:
        return self.root / relative


# --------------------------------------------------------------------------- shared computations (cached)


@functools.lru_cache(maxsize=None)
def _model(path: str):
    from symclosure.model.modelfile import load

    return load(path)


def _at(claim) -> tuple:
    return tuple(sorted((claim.get("at") or {}).items()))


@functools.lru_cache(maxsize=None)
def _certify_model(path: str, at: tuple = ()):
    from symclosure.core.dispatch import certify

    model = _model(path)
    gm = model.matrix
    M = gm.at(model.configuration_with(dict(at)))
    return M, certify(M, columns=list(gm.columns), rows=list(gm.rows))


@functools.lru_cache(maxsize=None)
def _certify_matrix(path: str):
    from symclosure.core.dispatch import certify
    from symclosure.core.matrixfile import read_matrix

    m = read_matrix(path)
    return m, certify(m.matrix, columns=m.columns, rows=m.rows)


@functools.lru_cache(maxsize=None)
def _order2(path: str):
    from symclosure.order2.second_order import certify_second_order
    from symclosure.order2.systemfile import load_system

    system = load_system(path)
    return system, certify_second_order(system)


def _vec(v) -> str:
    return "[" + ", ".join(str(x) for x in v) + "]"


def _verdict_of(result) -> str:
    from symclosure.core.certificate import Undecided

    return "undecided" if isinstance(result, Undecided) else result.verdict.value


# --------------------------------------------------------------------------- verdicts


def verdict(claim, ctx):
    """The verdict of a model, matrix or constraint system against the verdict the paper states (``paper``)."""
    stated = claim["paper"]
    if "system" in claim:
        path = ctx.path(claim["system"])
        _, result = _order2(str(path))
        got, order = result.verdict.value, result.order
        observed = f"{claim['system']}: {got} (order {order})"
        want_order = claim.get("order")
        ok = got == stated and (want_order is None or order == want_order)
        return (AGREES if ok else DISAGREES), observed
    if "matrix" in claim:
        _, result = _certify_matrix(str(ctx.path(claim["matrix"])))
        name = claim["matrix"]
    else:
        name = claim["model"]
        path = ctx.path(name)
        if not path.is_file():
            return CANNOT, f"no model of this figure: {name} does not exist (the figure's geometry is not in the text)"
        _, result = _certify_model(str(path), _at(claim))
    got = _verdict_of(result)
    where = name + ("" if not claim.get("at") else " at " + ", ".join(f"{k}={v}" for k, v in claim["at"].items()))
    observed = f"{where}: {got} (order 1)"
    if got == "undecided":
        return CANNOT, observed + f": {result.reason}"
    ok = got == stated
    if got != "not-form-closed" and result.certificate.motion is not None and got == "undetermined":
        observed += f", motion {_vec(result.certificate.motion)}"
    if got == "not-form-closed":
        observed += f", strict motion {_vec(result.certificate.motion)}"
    if got == "form-closed":
        observed += f", weights {_vec(result.certificate.weights)} > 0, basis rows {list(result.certificate.basis_rows)}"
    if "free_line" in claim:
        want = tuple(Fraction(x) for x in claim["free_line"])
        cone = result.free_cone
        lines = [] if cone is None else [tuple(Fraction(x) for x in v) for v in cone.lineality]
        ok = ok and cone is not None and len(lines) == 1 and not cone.rays and _parallel(lines[0], want)
        observed += f"; free cone: lines {[_vec(v) for v in lines]}, rays {len(cone.rays) if cone else '?'}"
    return (AGREES if ok else DISAGREES), observed


def _parallel(a, b) -> bool:
    j = next((i for i, x in enumerate(b) if x != 0), None)
    if j is None or a[j] == 0:
        return False
    f = a[j] / b[j]
    return all(x == f * y for x, y in zip(a, b))


def motion_direction(claim, ctx):
    """The sense of the object's motion off centre (Fig. 3d): computed, but the side drawn is in the figure only."""
    path = str(ctx.path(claim["model"]))
    coord = claim["coordinate"]
    model = _model(path)
    j = list(model.matrix.columns).index(coord)
    parts, toward_centre = [], True
    for u in claim["positions"]:
        at = {coord: u}
        # the model's jaws follow the object: x_1 = u - 1, x_2 = u + 1 (derivations/fig3d.toml)
        at.update({"x_1": str(Fraction(u) - 1), "x_2": str(Fraction(u) + 1)})
        _, result = _certify_model(path, tuple(sorted(at.items())))
        if _verdict_of(result) != "not-form-closed":
            return CANNOT, f"at {coord} = {u} the grasp is {_verdict_of(result)}: no strict motion to read"
        speed = Fraction(result.certificate.motion[j])
        toward_centre &= (speed * Fraction(u)) < 0
        parts.append(f"at {coord} = {u}: strict motion {coord}' = {speed}")
    sense = "towards the centre" if toward_centre else "not always towards the centre"
    return CANNOT, ("; ".join(parts) + f" ({sense}); which side Fig. 3d draws the object on is not in the text, so "
                    f"'{claim['stated']}' cannot be checked")


def paper_equation(claim, ctx):
    """A printed matrix reproduced by a model (derivations/paper_comparisons.toml), compared exactly."""
    from symclosure.latex.document import paper_outcomes

    path = ctx.path(claim["model"])
    found = [(c, o, t) for c, o, t in paper_outcomes(str(path), claim.get("at")) if c.equation == claim["equation"]]
    if not found:
        return CANNOT, f"{claim['model']} has no comparison with eq. {claim['equation']}"
    comp, outcome, text = found[0]
    plain = re.sub(r"\$|\\boldsymbol|\\", "", text)
    status = {True: AGREES, False: DISAGREES, None: CANNOT}[outcome]
    return status, f"{claim['model']} vs eq. {comp.equation} ({comp.how}): {plain}"


# --------------------------------------------------------------------------- transmissions (eq. 30-32)


def _drive_rows(path: str):
    """For each drive of the model: (finger, derived row c, eq. 31/32 ratios X) at its configuration."""
    from symclosure.model import fourbar, tendon

    model = _model(path)
    vals = model.matrix.values(model.configuration)
    out = []
    for d in model.grasp.hand.transmission.drives:
        finger = next(f for f in model.grasp.hand.fingers if f.name == d.finger)
        if d.kind == "tendon":
            out.append((finger.name, tendon.actuation_row(d.model), tendon.eq32_ratios(d.model.radii)))
            continue
        at = fourbar.drive_values(d, finger, vals)
        c = fourbar.actuation_row(d.model, at)
        h = fourbar.h_distances(d.model, at)
        out.append((finger.name, c, fourbar.ratios_from_h(h, d.model.lengths)))
    return out


def eq30_first_entry(claim, ctx):
    """Eq. 30's first entry 2 - X_1 against the row derived from the four-bar geometry."""
    from symclosure.latex.comparisons import same

    rows = _drive_rows(str(ctx.path(claim["model"])))
    decided = [(name, c[0], 2 - X[0], same(c[0], 2 - X[0])) for name, c, X in rows]
    if any(s is None for *_, s in decided):
        return CANNOT, "the exact comparison could not be decided"
    text = "; ".join(f"{n}: derived {a}, printed 2 - X_1 = {b}" for n, a, b, _ in decided)
    return (DISAGREES if any(s is False for *_, s in decided) else AGREES), text


def eq30_first_entry_tendon(claim, ctx):
    """Eq. 30's first entry for a pulley/tendon finger with symbolic radii (eq. 32): derived minus printed."""
    import sympy

    from symclosure.exact.sign import vanishes_identically
    from symclosure.model import tendon

    r = sympy.symbols(f"r_1:{2 * claim['stages'] + 1}", positive=True)
    c = tendon.actuation_row(tendon.PulleyFinger(r))
    X = tendon.eq32_ratios(r)
    printed = 2 - X[0]
    gap = sympy.radsimp(printed - c[0])
    constant = vanishes_identically(gap - 2)
    text = f"derived first entry {c[0]} = -X_1; printed 2 - X_1 = {printed}; printed - derived = {gap}"
    return (DISAGREES if constant or not vanishes_identically(gap) else AGREES), text


def eq31_32_ratios(claim, ctx):
    """Entries 2..n of the derived K row against eq. 31 (four-bar) or eq. 32 (tendon): c_n = -X_n."""
    from symclosure.latex.comparisons import all_same

    rows = _drive_rows(str(ctx.path(claim["model"])))
    outcome = all_same((c[n], -X[n]) for _, c, X in rows for n in range(1, len(X)))
    text = "; ".join(f"{n}: derived {list(c)}, -X = {[-x for x in X]}" for n, c, X in rows)
    return {True: AGREES, False: DISAGREES, None: CANNOT}[outcome], text


def eq45_conventions(claim, ctx):
    """Item 5: the model's sign conventions for eq. 44-45, and the verdict at the centre under the others."""
    from symclosure.core.dispatch import certify

    path = str(ctx.path(claim["model"]))
    M, result = _certify_model(path, ())
    got = _verdict_of(result)
    model = _model(path)
    cols = list(model.matrix.columns)
    i1, i2 = cols.index("x_1"), cols.index("x_2")
    last = M.rows - 1
    changed = []
    for label, flips in (("l_2' = +x_2'", (i2,)), ("l_1' = -x_1'", (i1,)), ("l_1' = -x_1', l_2' = +x_2'", (i1, i2)),
                         ("q_m = -l_0", tuple(range(M.cols)))):
        A = M.copy()
        for j in flips:
            A[last, j] = -A[last, j]
        other = _verdict_of(certify(A))
        if other != got:
            changed.append(f"{label}: {other}")
    conventions = "l_1 = 6 + x_1 (l_1' = x_1'), l_2 = 6 - x_2 (l_2' = -x_2'), q_m = l_0, actuator direction -1"
    text = f"the model's conventions: {conventions}; centred verdict {got}; other readings: " + (
        "; ".join(changed) if changed else "none changes it")
    return (DISAGREES if changed else AGREES), text + " (the text leaves the choice implicit)"


# --------------------------------------------------------------------------- count rules (eq. 50-54)


def count_necessary(claim, ctx):
    """Eq. 51: every form-closed model has n_k >= g + 1 (and one form-closed model meets it tightly)."""
    bad, tight, lines = [], [], []
    for name in claim["models"]:
        gm = _model(str(ctx.path(name))).matrix
        _, result = _certify_model(str(ctx.path(name)), ())
        v = _verdict_of(result)
        lines.append(f"{Path(name).stem}: n_k = {gm.n_k}, g + 1 = {gm.g + 1}, {v}")
        if v == "form-closed" and gm.n_k < gm.g + 1:
            bad.append(name)
        if v == "form-closed" and gm.n_k == gm.g + 1:
            tight.append(Path(name).stem)
    text = "; ".join(lines) + (f"; tight: {', '.join(tight)}" if tight else "")
    return (DISAGREES if bad else AGREES), text


def count_sufficient(claim, ctx):
    """The conclusion's 'necessary and sufficient': a model that meets the count and is not form-closed refutes it."""
    path = str(ctx.path(claim["model"]))
    gm = _model(path).matrix
    M, result = _certify_model(path, ())
    v = _verdict_of(result)
    text = f"{claim['model']}: n_k = {gm.n_k} >= g + 1 = {gm.g + 1}: {gm.n_k >= gm.g + 1}; verdict {v}"
    if v == "not-form-closed":
        text += f", strict motion {_vec(result.certificate.motion)}"
    if gm.n_k >= gm.g + 1 and v == "not-form-closed":
        return DISAGREES, text + ": the count is met and the grasp is not form-closed, so eq. 51/54 is only necessary"
    return CANNOT, text + ": this model does not decide sufficiency"


def eq54_rewrite(claim, ctx):
    """Eq. 52-53 substituted in eq. 51 give eq. 54 (symbolic identity)."""
    import sympy

    n_u, n_c, n_p, d = sympy.symbols("n_u n_c n_p d", integer=True)
    n_k, g = n_u + n_c, n_p + d  # eq. 52, 53
    diff = sympy.expand((n_k - (g + 1)) - ((n_u + n_c) - (n_p + d + 1)))
    return (AGREES if diff == 0 else DISAGREES), f"(n_k - (g + 1)) - (n_u + n_c - (n_p + d + 1)) = {diff}"


def eq54_design_rule(claim, ctx):
    """Eq. 54 with n_c = n_p + 1 reduces to n_u >= d."""
    import sympy

    n_u, n_p, d = sympy.symbols("n_u n_p d", integer=True)
    lhs = sympy.expand((n_u + (n_p + 1)) - (n_p + d + 1))
    return (AGREES if lhs == n_u - d else DISAGREES), f"n_u + (n_p + 1) - (n_p + d + 1) = {lhs}"


# --------------------------------------------------------------------------- Table I (the catalogue audit)


@functools.lru_cache(maxsize=None)
def _table1(root: str):
    from symclosure.catalogue import audit_catalogue, load_catalogue

    return audit_catalogue(load_catalogue(Path(root) / "catalogue" / "krut2010_table1.toml"), ds=(6, 3))


def catalogue_claim(claim, ctx):
    """A claim of the text about Table I, checked by the catalogue audit (catalogue/krut2010_table1.toml)."""
    audit = _table1(str(ctx.root))
    found = [c for c in audit.claims if c.claim.id == claim["claim"]]
    if not found:
        raise InputError(f"claim {claim['id']!r}: no claim {claim['claim']!r} in catalogue/krut2010_table1.toml")
    c = found[0]
    status = {"agrees": AGREES, "disagrees": DISAGREES}.get(c.status, CANNOT)
    return status, c.finding


def catalogue_quote(ctx, claim_id: str) -> str:
    """The quote of a claim of catalogue/krut2010_table1.toml."""
    return next(c.claim.quote for c in _table1(str(ctx.root)).claims if c.claim.id == claim_id)


def catalogue_summary(claim, ctx):
    """Eq. 54 applied to every hand of Table I."""
    audit = _table1(str(ctx.root))
    undecided = [a.hand.name for a in audit.hands if a.assumed[audit.ds.index(claim["d"])].status == "cannot decide"]
    return (CANNOT if undecided else AGREES), " ".join(audit.summary()[:2])


def catalogue_share(claim, ctx):
    """A share of Table I's hands ('the majority', 'very few') against the audit; the threshold is a parameter."""
    audit = _table1(str(ctx.root))
    names = audit.names_with(claim["d"], claim["status"])
    share = Fraction(len(names), len(audit.hands))
    if "more_than" in claim:
        ok, rule = share > Fraction(claim["more_than"]), f"> {claim['more_than']}"
    else:
        ok, rule = share <= Fraction(claim["at_most"]), f"<= {claim['at_most']}"
    return (AGREES if ok else DISAGREES), (f"{len(names)} of {len(audit.hands)} hands {claim['status']} eq. 54 at "
                                          f"d = {claim['d']} ({share} {rule}: {ok})")


# --------------------------------------------------------------------------- the text as printed


_ROMAN = ["I", "II", "III", "IV", "V", "VI", "VII", "VIII"]


def _sections(seed: str) -> list[tuple[str, int]]:
    """(section label such as 'IV.B.2', first line) of every heading, in order; false headings skipped."""
    out, top, sub, lines = [], 0, "", seed.splitlines()
    for i, line in enumerate(lines):
        m = re.match(r"^([IVX]+)\. [A-Z][A-Z]", line)
        if m and top < len(_ROMAN) and m.group(1) == _ROMAN[top]:
            top += 1
            sub = ""
            out.append((_ROMAN[top - 1], i))
            continue
        m = re.match(r"^([A-C])\. [A-Z]", line)
        if m and top:
            sub = m.group(1)
            out.append((f"{_ROMAN[top - 1]}.{sub}", i))
            continue
        m = re.match(r"^([1-9])\. [A-Z]", line)
        if m and top and sub:
            out.append((f"{_ROMAN[top - 1]}.{sub}.{m.group(1)}", i))
    return out


def section_reference(claim, ctx):
    """A cross-reference 'section X' against the section where its referent (an equation tag) is printed."""
    if ctx.seed is None:
        return CANNOT, "the seed text was not found"
    lines = ctx.seed.splitlines()
    tag = re.escape(claim["about"])
    at = next((i for i, line in enumerate(lines) if re.search(r"\\quad " + tag, line)), None)
    if at is None:
        return CANNOT, f"equation {claim['about']} not found in the text"
    found = [label for label, start in _sections(ctx.seed) if start <= at][-1]
    cited = claim["cited"]
    ok = found == cited or found.startswith(cited + ".")
    return (AGREES if ok else DISAGREES), f"eq. {claim['about']} is printed in section {found}; the text cites {cited}"


def _reference(seed: str, n: int) -> str | None:
    m = re.search(rf"^- \[{n}\] (.*)$", seed, re.M)
    return m.group(1) if m else None


def reference_field(claim, ctx):
    """A field of reference [n] as printed against a recorded fact (``record``, with its ``source``)."""
    if ctx.seed is None:
        return CANNOT, "the seed text was not found"
    entry = _reference(ctx.seed, claim["number"])
    if entry is None:
        return CANNOT, f"reference [{claim['number']}] not found in the reference list"
    if "record" not in claim:
        return CANNOT, f"printed: [{claim['number']}] {entry}; no recorded fact to compare {claim['field']} with"
    if claim["field"] == "year":
        years = re.findall(r"\b(1[5-9]\d\d|20\d\d)\b", entry)
        printed = years[-1] if years else None
    else:
        printed = re.split(r"[,“\"]", entry)[0].split()[-1]
    ok = printed == claim["record"]
    return (AGREES if ok else DISAGREES), (f"printed {claim['field']}: {printed}; recorded: {claim['record']} "
                                          f"({claim['source']}); bibliographic")


# --------------------------------------------------------------------------- §III-§V statements


def w0_signs(claim, ctx):
    """§V's w_0: the undetermined certificates' M w_0 >= 0 with some zero; 'the others are negative' describes none."""
    lines, negative = [], False
    for name in claim["models"]:
        M, result = _certify_model(str(ctx.path(name)), ())
        if _verdict_of(result) != "undetermined":
            return CANNOT, f"{name} is {_verdict_of(result)}, not an undetermined example"
        import sympy

        Mw = M * sympy.Matrix([sympy.Rational(str(x)) for x in result.certificate.motion])
        negative |= any(x < 0 for x in Mw)
        lines.append(f"{Path(name).stem}: M w0 = {_vec(list(Mw))}")
    text = "; ".join(lines) + "; a component < 0 would violate that constraint (eq. 38: M w >= 0)"
    stated_negative = claim["stated"] == "negative"
    return (DISAGREES if stated_negative and not negative else AGREES), text


def order2_needs_undetermined(claim, ctx):
    """Proposition (iii) is necessary for higher-order closure: each order-2 form-closed system is undetermined at order 1."""
    lines, ok = [], True
    for name in claim["systems"]:
        _, result = _order2(str(ctx.path(name)))
        first = result.first.verdict.value
        lines.append(f"{Path(name).stem}: order 1 {first}, then {result.verdict.value} (order {result.order})")
        if result.verdict.value == "form-closed" and result.order == 2 and first != "undetermined":
            ok = False
    return (AGREES if ok else DISAGREES), "; ".join(lines)


def neighbours(claim, ctx):
    """The §V neighbour study (a heuristic) and the exact order-2 test on the same system."""
    from symclosure.order2.neighbours import neighbour_study

    system, result = _order2(str(ctx.path(claim["system"])))
    study = neighbour_study(system)
    back = [n.tends_to_return for n in study.neighbours]
    text = (f"neighbours tend to return: {back}; exact order 2: {result.verdict.value} (order {result.order}); "
            "the neighbour study is a heuristic")
    if None in back:
        return CANNOT, text
    ok = all(back) and result.verdict.value == "form-closed"
    return (AGREES if ok else DISAGREES), text


def classical_necessary(claim, ctx):
    """Eq. 8 is necessary for eq. 37: where M is form-closed, P alone (theta' = 0) is form-closed."""
    from symclosure.core.dispatch import certify

    lines, ok = [], True
    for name in claim["models"]:
        model = _model(str(ctx.path(name)))
        M, result = _certify_model(str(ctx.path(name)), ())
        d = model.grasp.object.d
        n_c = sum(1 for r in model.matrix.rows if r.startswith("contact"))
        P = M[:n_c, :d] if n_c else M[:, :d]
        classical = _verdict_of(certify(P))
        extended = _verdict_of(result)
        lines.append(f"{Path(name).stem}: M {extended}, P {classical}")
        if extended == "form-closed" and classical != "form-closed":
            ok = False
    return (AGREES if ok else DISAGREES), "; ".join(lines)


#: check name -> function (claim, context) -> (status, observed)
CHECKS = {f.__name__: f for f in (
    catalogue_claim, catalogue_share, catalogue_summary, classical_necessary, count_necessary, count_sufficient,
    eq30_first_entry, eq30_first_entry_tendon, eq31_32_ratios, eq45_conventions, eq54_design_rule, eq54_rewrite,
    motion_direction, neighbours, order2_needs_undetermined, paper_equation, reference_field, section_reference,
    verdict, w0_signs,
)}
