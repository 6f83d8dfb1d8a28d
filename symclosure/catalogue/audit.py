"""The audit of a catalogue: eq. 54 for every hand and every object dimension d, and every claim checked.

:func:`audit_catalogue` applies the count rule (:mod:`symclosure.catalogue.rule`)
with the paper's :math:`n_c = n_p + 1` and, where the catalogue gives contact
counts, with its own :math:`n_c`; then it runs every claim's check
(:mod:`symclosure.catalogue.claims`).
"""

from __future__ import annotations

from dataclasses import dataclass

from symclosure.catalogue.claims import ClaimCheck, check_claim
from symclosure.catalogue.rule import MEETS, UNDECIDED, RuleCheck, rule_assumed, rule_given
from symclosure.catalogue.schema import Catalogue, Hand
from symclosure.errors import InputError

__all__ = ["MAX_OBJECT_DIMENSION", "CatalogueAudit", "HandAudit", "audit_catalogue", "expected_dimension"]

#: Largest object dimension d of eq. 54: the six motions of a rigid body (6 spatial, 3 planar, fewer when
#: only some object motions are studied: Fig. 3 has d = 1). The command line's ``--d`` has the same bound.
MAX_OBJECT_DIMENSION = 6


def expected_dimension(shown: str) -> str:
    """The one message for a d outside 1 to MAX_OBJECT_DIMENSION, after ``shown`` (the value as given).

    >>> expected_dimension("d = 7")
    'd = 7: expected an object dimension 1 to 6 (d of eq. 54: 6 spatial, 3 planar, fewer when only some object motions are studied)'
    """
    return (f"{shown}: expected an object dimension 1 to {MAX_OBJECT_DIMENSION} (d of eq. 54: 6 spatial, 3 planar, "
            "fewer when only some object motions are studied)")

@dataclass(frozen=True)
class HandAudit:
    """Eq. 54 for one hand: with n_c = n_p + 1 (``assumed``), and with the catalogue's
    n_c (``given``, ``None`` when the catalogue gives no contact counts), one check per d."""

    hand: Hand
    assumed: tuple[RuleCheck, ...]
    given: tuple[RuleCheck, ...] | None


@dataclass(frozen=True)
class CatalogueAudit:
    """The audit of a whole catalogue for the object dimensions ``ds``."""

    catalogue: Catalogue
    ds: tuple[int, ...]
    hands: tuple[HandAudit, ...]
    claims: tuple[ClaimCheck, ...]

    def names_with(self, d: int, status: str, *, given: bool = False) -> tuple[str, ...]:
        """Names of the hands whose eq. 54 check for ``d`` has ``status``."""
        out = []
        for audit in self.hands:
            checks = audit.given if given else audit.assumed
            if checks is not None and checks[self.ds.index(d)].status == status:
                out.append(audit.hand.name)
        return tuple(out)

    def summary(self) -> list[str]:
        """One sentence per d (and per contact count given), in plain text."""
        total = len(self.hands)
        lines = []
        for d in self.ds:
            for given in (False, True):
                if given and not any(a.given for a in self.hands):
                    continue
                meets = self.names_with(d, MEETS, given=given)
                how = "with the catalogue's n_c" if given else "with n_c = n_p + 1"
                base = sum(1 for a in self.hands if not given or a.given is not None)
                line = f"d = {d}, {how}: {len(meets)} of {base} hands meet eq. 54"
                line += f" ({', '.join(meets)})" if meets else ""
                why: dict[str, list[str]] = {}
                for a in self.hands:
                    checks = a.given if given else a.assumed
                    if checks is not None and checks[self.ds.index(d)].status == UNDECIDED:
                        why.setdefault(checks[self.ds.index(d)].reason, []).append(a.hand.name)
                if why:
                    count = sum(len(v) for v in why.values())
                    line += f"; cannot decide for {count}: "
                    line += "; ".join(f"{', '.join(names)} ({reason})" for reason, names in why.items())
                lines.append(line + ".")
        if total and not any(a.given for a in self.hands):
            lines.append("The catalogue gives no phalanx or palm-contact counts, "
                         "so eq. 54 is applied with n_c = n_p + 1 only.")
        return lines

    def to_json(self) -> dict:
        """Plain-data form of the audit (integers, strings, ``None``)."""
        cat = self.catalogue

        def rule(c: RuleCheck) -> dict:
            return {"d": c.d, "n_u": c.n_u, "n_c": c.n_c, "n_p": c.n_p,
                    "margin": c.margin, "status": c.status, "reason": c.reason}

        hands = []
        for a in self.hands:
            h = a.hand
            hands.append({
                "name": h.name,
                "n_p": h.n_p,
                "n_u": h.n_u,
                "actuators_closure": h.actuators_closure,
                "actuators_configuration": h.actuators_configuration,
                "actuators_total": h.actuators,
                "between_fingers": h.between_fingers,
                "between_phalanges": h.between_phalanges,
                "classes": None if h.classes() is None else list(h.classes()),
                "mechanisms": None if h.mechanisms is None else [
                    {"count": m.count, "type": m.type, "family": m.family} for m in h.mechanisms
                ],
                "mechanisms_as_printed": h.mechanisms_as_printed,
                "fingers": h.fingers,
                "phalanges": h.phalanges,
                "palm_contacts": h.palm_contacts,
                "reference": h.reference,
                "source": h.source,
                "evidence": dict(h.evidence),
                "notes": h.notes,
                "rule_assumed_contacts": [rule(c) for c in a.assumed],
                "rule_given_contacts": None if a.given is None else [rule(c) for c in a.given],
            })
        claims = [
            {"id": c.claim.id, "section": c.claim.section, "quote": c.claim.quote, "check": c.claim.check,
             "status": c.status, "finding": c.finding, "note": c.claim.note}
            for c in self.claims
        ]
        return {
            "catalogue": {"title": cat.title, "source": cat.source, "table": cat.table, "path": cat.path},
            "rule": "n_u + n_c >= n_p + d + 1 (Krut et al. 2010, eq. 54)",
            "d": list(self.ds),
            "hands": hands,
            "summary": self.summary(),
            "claims": claims,
        }


def audit_catalogue(catalogue: Catalogue, ds: tuple[int, ...] = (6, 3)) -> CatalogueAudit:
    """Apply eq. 54 to every hand for each ``d`` in ``ds`` and check every claim.

    >>> from symclosure.catalogue import CATALOGUE_DIR, load_catalogue
    >>> audit = audit_catalogue(load_catalogue(CATALOGUE_DIR / "krut2010_table1.toml"))
    >>> audit.names_with(6, "meets")
    ('Barrett Hand', 'Southampton Hand Prosthesis', 'Lopez Hand')

    Every d must be an integer from 1 to MAX_OBJECT_DIMENSION = 6, as on the command line (``--d``).
    """
    ds = tuple(ds)
    if not ds:
        raise InputError(expected_dimension("ds = ()") + "; give at least one")
    for d in ds:
        if isinstance(d, bool) or not isinstance(d, int) or not 1 <= d <= MAX_OBJECT_DIMENSION:
            shown = repr(d) if len(repr(d)) <= 20 else f"{repr(d)[:17]}... ({len(repr(d)):,} characters)"
            raise InputError(expected_dimension(f"d = {shown}"))
    hands = tuple(
        HandAudit(
            hand=h,
            assumed=tuple(rule_assumed(h, d) for d in ds),
            given=tuple(rule_given(h, d) for d in ds) if h.gives_contacts else None,
        )
        for h in catalogue.hands
    )
    claims = tuple(check_claim(c, catalogue) for c in catalogue.claims)
    return CatalogueAudit(catalogue=catalogue, ds=ds, hands=hands, claims=claims)
