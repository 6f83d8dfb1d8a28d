"""The claim checks: what a paper's sentence about its catalogue says, tested on the catalogue.

Each check of :data:`symclosure.catalogue.schema.CLAIM_CHECKS` is a function
``(claim, catalogue) -> (status, finding)`` with status agrees / disagrees /
cannot decide; :func:`check_claim` runs the one a claim names.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from symclosure.catalogue.rule import AGREES, DISAGREES, MEETS, UNDECIDED, rule_assumed
from symclosure.catalogue.schema import _NONE, CLAIM_CHECKS, MECHANISM_TYPES, Catalogue, Claim, _class_of

__all__ = ["ClaimCheck", "check_claim"]

@dataclass(frozen=True)
class ClaimCheck:
    """A claim, its status against the catalogue (agrees / disagrees / cannot decide),
    and what the catalogue implies (``finding``)."""

    claim: Claim
    status: str
    finding: str



def _names(names: Any) -> str:
    names = list(names)
    return ", ".join(names) if names else "none"


def _verdict(finding: str, bad: list[str], bad_label: str, unknown: list[str],
             unknown_label: str = "unknown for") -> tuple[str, str]:
    """Disagrees when some hand contradicts the claim (``bad``), else cannot decide when some
    hand's column is unknown, else agrees; the finding names the hands of each list.

    >>> _verdict("1 of 2 hands", ["A"], "not underactuated:", ["B"])
    ('disagrees', '1 of 2 hands; not underactuated: A')
    >>> _verdict("1 of 2 hands", [], "not underactuated:", ["B"])
    ('cannot decide', '1 of 2 hands; unknown for B')
    >>> _verdict("2 of 2 hands", [], "not underactuated:", [])
    ('agrees', '2 of 2 hands')
    """
    if bad:
        return DISAGREES, f"{finding}; {bad_label} {_names(bad)}"
    if unknown:
        return UNDECIDED, f"{finding}; {unknown_label} {_names(unknown)}"
    return AGREES, finding




def check_claim(claim: Claim, cat: Catalogue) -> ClaimCheck:
    """Run the check a claim names; its status and what the catalogue implies."""
    status, finding = _CHECKERS[claim.check](claim, cat)
    return ClaimCheck(claim=claim, status=status, finding=finding)


def _hand_count(claim: Claim, cat: Catalogue) -> tuple[str, str]:
    n, stated = len(cat.hands), claim.param("stated_count")
    return (AGREES if n == stated else DISAGREES), f"the catalogue lists {n} hands; the text says {stated}"


def _table_reference(claim: Claim, cat: Catalogue) -> tuple[str, str]:
    stated = claim.param("stated_table")
    if cat.table is None:
        return UNDECIDED, "the catalogue does not say which table it is"
    if stated == cat.table:
        return AGREES, f"the hands are listed in {cat.table}"
    return DISAGREES, f"the text says {stated}, but the hands are listed in {cat.table}"


def _meeting(cat: Catalogue, d: int) -> tuple[list[str], list[str]]:
    meets, unknown = [], []
    for h in cat.hands:
        check = rule_assumed(h, d)
        if check.status == MEETS:
            meets.append(h.name)
        elif check.status == UNDECIDED:
            unknown.append(h.name)
    return meets, unknown


def _hands_meeting_rule(claim: Claim, cat: Catalogue) -> tuple[str, str]:
    d = claim.param("d")
    meets, unknown = _meeting(cat, d)
    parts = [f"{len(meets)} hands have n_u >= {d} (eq. 54 with n_c = n_p + 1): {_names(meets)}"]
    if unknown:
        parts.append(f"n_u unknown for {_names(unknown)}")
    wrong = []
    stated_count = claim.param("stated_count")
    if stated_count is not None and stated_count != len(meets):
        wrong.append(f"the text says {stated_count}, the table implies {len(meets)}")
    stated = claim.param("stated_hands")
    if stated is not None:
        if set(stated) != set(meets):
            wrong.append(f"the text names {_names(stated)}")
        else:
            parts.append(f"the {len(stated)} hands the text names are exactly these")
        if stated_count is not None and len(stated) != stated_count:
            wrong.append(f"the text names {len(stated)} hands after announcing {stated_count}")
    if wrong:
        return DISAGREES, "; ".join(parts + wrong)
    return (UNDECIDED if unknown else AGREES), "; ".join(parts)


def _others_fail_rule(claim: Claim, cat: Catalogue) -> tuple[str, str]:
    d, excepted = claim.param("d"), set(claim.param("except_hands"))
    others = [h for h in cat.hands if h.name not in excepted]
    meets = [h.name for h in others if rule_assumed(h, d).status == MEETS]
    unknown = [h.name for h in others if rule_assumed(h, d).status == UNDECIDED]
    fails = len(others) - len(meets) - len(unknown)
    finding = f"{fails} of the {len(others)} other hands have n_u < {d}"
    return _verdict(finding, meets, "these meet eq. 54:", unknown, "n_u unknown for")


def _mechanism_per_dof(claim: Claim, cat: Catalogue) -> tuple[str, str]:
    h = cat.hand(claim.param("hand"))
    kind = claim.param("stated_kind")
    if h.n_u is None or h.n_p is None:
        return UNDECIDED, f"{h.name}: n_u = {h.n_u}, n_p = {h.n_p} (unknown)"
    finding = f"{h.name}: n_u = {h.n_u} ({h.describe_mechanisms()}), n_p = {h.n_p}"
    wrong = h.n_u != h.n_p
    if kind is not None:
        families = h.mechanism_families()
        if families is None:
            return UNDECIDED, finding + "; mechanism type unknown"
        finding += f"; family: {_names(sorted(families))}"
        wrong = wrong or families != {kind}
    return (DISAGREES if wrong else AGREES), finding


def _mechanism_type(claim: Claim, cat: Catalogue) -> tuple[str, str]:
    h = cat.hand(claim.param("hand"))
    stated, count = claim.param("stated_type"), claim.param("stated_count")
    if h.mechanisms is None:
        return UNDECIDED, f"{h.name}: mechanisms unknown"
    printed = f" (printed: \"{h.mechanisms_as_printed}\")" if h.mechanisms_as_printed else ""
    finding = f"{h.name}: the table gives {h.describe_mechanisms()}{printed}"
    types = {m.type for m in h.mechanisms}
    wrong = []
    if types != {stated}:
        wrong.append(f"the text says {stated}")
    if count is not None and h.n_u != count:
        wrong.append(f"the text says {count} mechanisms, the table {h.n_u}")
    elif count is not None:
        finding += f"; the count {count} agrees"
    return (DISAGREES if wrong else AGREES), "; ".join([finding] + wrong)


def _has_mechanisms(claim: Claim, cat: Catalogue) -> tuple[str, str]:
    hands = [cat.hand(n) for n in claim.param("hands")]
    without = [h.name for h in hands if h.n_u == 0]
    unknown = [h.name for h in hands if h.n_u is None]
    listing = "; ".join(f"{h.name}: {h.describe_mechanisms()}" for h in hands)
    if without:
        return DISAGREES, f"Table entries: {listing}; no unidirectional mechanism (∅) for {_names(without)}"
    if unknown:
        return UNDECIDED, f"{listing}; unknown for {_names(unknown)}"
    return AGREES, f"every hand named has at least one: {listing}"


def _hand_references(claim: Claim, cat: Catalogue) -> tuple[str, str]:
    wrong, right = [], []
    for name, stated in claim.param("stated_references"):
        actual = cat.hand(name).reference
        if actual == stated:
            right.append(f"{name} {stated}")
        else:
            owners = [h.name for h in cat.hands if h.reference == stated]
            owner = f"; {stated} is the reference of {_names(owners)}" if owners else ""
            wrong.append(f"the text cites {name} as {stated}, the table gives {actual}{owner}")
    if wrong:
        return DISAGREES, "; ".join(wrong + ([f"agree: {_names(right)}"] if right else []))
    return AGREES, f"agree: {_names(right)}"


def _families(cat: Catalogue) -> tuple[list[str], list[str], list[str]]:
    nb, ar, unknown = [], [], []
    for h in cat.hands:
        fam = h.mechanism_families()
        if fam is None:
            unknown.append(h.name)
            continue
        if "non-backdrivable" in fam:
            nb.append(h.name)
        if "anti-return" in fam:
            ar.append(h.name)
    return nb, ar, unknown


def _prefer_non_backdrivable(claim: Claim, cat: Catalogue) -> tuple[str, str]:
    nb, ar, unknown = _families(cat)
    finding = (f"{len(nb)} hands use non-backdrivable mechanisms ({_names(nb)}); "
               f"{len(ar)} use anti-return mechanisms ({_names(ar)})")
    if unknown:
        return UNDECIDED, finding + f"; unknown for {_names(unknown)}"
    return (AGREES if len(nb) > len(ar) else DISAGREES), finding


def _underactuation_class(claim: Claim, cat: Catalogue) -> tuple[str, str]:
    h = cat.hand(claim.param("hand"))
    column, cls = claim.param("column"), claim.param("class")
    text = getattr(h, column)
    if text is None:
        return UNDECIDED, f"{h.name}: {column} unknown"
    actual = _class_of(text)
    finding = f"{h.name}, {column.replace('_', ' ')}: \"{text}\""
    return (AGREES if actual == cls else DISAGREES), finding


def _types_often_differ(claim: Claim, cat: Catalogue) -> tuple[str, str]:
    differ, same, unknown = [], [], []
    for h in cat.hands:
        if h.between_fingers is None or h.between_phalanges is None:
            unknown.append(h.name)
        elif _class_of(h.between_fingers) != _class_of(h.between_phalanges):
            differ.append(h.name)
        else:
            same.append(h.name)
    finding = (f"{len(differ)} of {len(cat.hands)} hands have different classes between "
               f"fingers and between phalanges; the same class: {_names(same)}")
    if unknown:
        return UNDECIDED, finding + f"; unknown for {_names(unknown)}"
    return (AGREES if 2 * len(differ) > len(cat.hands) else DISAGREES), finding


def _self_locking_has_mechanisms(claim: Claim, cat: Catalogue) -> tuple[str, str]:
    locking = [h for h in cat.hands if h.classes() is not None and "self-locking" in h.classes()]
    without = [h.name for h in locking if h.n_u == 0]
    unknown = [h.name for h in locking if h.n_u is None]
    described = (f"{h.name} ({h.describe_mechanisms()})" for h in locking)
    finding = "hands classed self-locking: " + _names(described)
    others = [h.name for h in cat.hands if h not in locking and h.classes() is not None and (h.n_u or 0) > 0]
    if others:
        finding += f"; with unidirectional mechanisms but no self-locking column: {_names(others)}"
    return _verdict(finding, without, "no mechanism (∅) for", unknown)


def _all_underactuated(claim: Claim, cat: Catalogue) -> tuple[str, str]:
    bad, unknown = [], []
    for h in cat.hands:
        if h.dof is None or h.actuators is None:
            unknown.append(h.name)
        elif h.actuators >= h.dof:
            bad.append(f"{h.name} ({h.actuators} actuators, {h.dof} dof)")
    known = len(cat.hands) - len(unknown)
    finding = f"{known - len(bad)} of {known} hands with known counts have fewer actuators than dof"
    return _verdict(finding, bad, "not underactuated:", unknown)


_CHECKERS = {
    "all_underactuated": _all_underactuated,
    "hand_count": _hand_count,
    "hand_references": _hand_references,
    "hands_meeting_rule": _hands_meeting_rule,
    "has_mechanisms": _has_mechanisms,
    "mechanism_per_dof": _mechanism_per_dof,
    "mechanism_type": _mechanism_type,
    "others_fail_rule": _others_fail_rule,
    "prefer_non_backdrivable": _prefer_non_backdrivable,
    "self_locking_has_mechanisms": _self_locking_has_mechanisms,
    "table_reference": _table_reference,
    "types_often_differ": _types_often_differ,
    "underactuation_class": _underactuation_class,
}
assert set(_CHECKERS) == set(CLAIM_CHECKS)
