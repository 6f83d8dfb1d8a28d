"""The count rule of eq. 54 for one hand: :math:`n_u + n_c \\geq n_p + d + 1`.

Section IV.B of Krut et al. (2010) turns the necessary condition of eq. 51,
:math:`n_k \\geq g + 1`, into a design rule with :math:`n_k = n_u + n_c` (eq. 52)
and :math:`g = n_p + d` (eq. 53).  With one contact per phalanx plus the palm
(:math:`n_c = n_p + 1`) it reads :math:`n_u \\geq d`.  The rule is *necessary*
only: a hand that fails it can never produce a 1st-order form-closed grasp.
"""

from __future__ import annotations

from dataclasses import dataclass

from symclosure.catalogue.schema import Hand

__all__ = ["AGREES", "DISAGREES", "FAILS", "MEETS", "RuleCheck", "UNDECIDED", "rule_assumed", "rule_given"]

#: eq. 54 holds for the hand.
MEETS = "meets"
#: eq. 54 fails for the hand.
FAILS = "fails"
#: the source does not give the counts eq. 54 needs.
UNDECIDED = "cannot decide"
#: a claim about the table agrees with it.
AGREES = "agrees"
#: a claim about the table contradicts it.
DISAGREES = "disagrees"


@dataclass(frozen=True)
class RuleCheck:
    """Eq. 54 for one hand and one ``d``: ``status`` is meets / fails / cannot decide.

    ``margin`` is :math:`n_u + n_c - (n_p + d + 1)`; ``reason`` says why.
    """

    d: int
    n_u: int | None
    n_c: int | None
    n_p: int | None
    margin: int | None
    status: str
    reason: str


def rule_assumed(hand: Hand, d: int) -> RuleCheck:
    """Eq. 54 with the paper's n_c = n_p + 1: it reduces to n_u >= d (section IV.B)."""
    n_u, n_p = hand.n_u, hand.n_p
    n_c = None if n_p is None else n_p + 1
    if n_u is None:
        why = "the number of unidirectional mechanisms n_u is not known"
        reason = f"{why}; with n_c = n_p + 1 eq. 54 needs n_u >= {d}"
        return RuleCheck(d, None, n_c, n_p, None, UNDECIDED, reason)
    margin = n_u - d
    status = MEETS if margin >= 0 else FAILS
    sign = ">=" if margin >= 0 else "<"
    if n_p is None:
        reason = f"n_p unknown, but with n_c = n_p + 1 eq. 54 is n_u >= d: {n_u} {sign} {d}"
    else:
        reason = (f"n_u + n_c = {n_u} + {n_c} = {n_u + n_c} {sign} "
                  f"n_p + d + 1 = {n_p} + {d} + 1 = {n_p + d + 1}")
    return RuleCheck(d, n_u, n_c, n_p, margin, status, reason)


def rule_given(hand: Hand, d: int) -> RuleCheck:
    """Eq. 54 with the catalogue's own n_c = phalanges + palm contacts."""
    n_c = None
    if hand.phalanges is not None and hand.palm_contacts is not None:
        n_c = hand.phalanges + hand.palm_contacts
    values = {"n_u": hand.n_u, "n_p": hand.n_p,
              "phalanges": hand.phalanges, "palm_contacts": hand.palm_contacts}
    missing = [k for k, v in values.items() if v is None]
    if missing:
        why = f"{', '.join(missing)} not known"
        return RuleCheck(d, hand.n_u, n_c, hand.n_p, None, UNDECIDED, why)
    lhs, rhs = hand.n_u + n_c, hand.n_p + d + 1
    sign = ">=" if lhs >= rhs else "<"
    reason = f"n_u + n_c = {hand.n_u} + {n_c} = {lhs} {sign} n_p + d + 1 = {hand.n_p} + {d} + 1 = {rhs}"
    return RuleCheck(d, hand.n_u, n_c, hand.n_p, lhs - rhs, MEETS if lhs >= rhs else FAILS, reason)
