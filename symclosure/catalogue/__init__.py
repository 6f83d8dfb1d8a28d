"""Published hand catalogues as data, audited against the count rule (eq. 54).

Section IV.B of Krut et al. (2010) turns the necessary condition of eq. 51,
:math:`n_k \\geq g + 1`, into a design rule for underactuated hands:

.. math:: n_u + n_c \\geq n_p + d + 1 \\qquad (54)

with :math:`n_u` unidirectional mechanisms, :math:`n_c` contacts, :math:`n_p` hand dof
and :math:`d` object dof.  With one contact per phalanx plus the palm
(:math:`n_c = n_p + 1`) it reads :math:`n_u \\geq d`.  The rule is *necessary*: a hand
that meets it may still fail to form-close a given object, a hand that fails it can
never produce a 1st-order form-closed grasp.

One concept per module:

* :mod:`~symclosure.catalogue.schema`: the frozen records (:class:`Hand`,
  :class:`Claim`, :class:`Catalogue`), the loader and its validation;
* :mod:`~symclosure.catalogue.rule`: eq. 54 for one hand and one d;
* :mod:`~symclosure.catalogue.claims`: the checks of the paper's claims about its table;
* :mod:`~symclosure.catalogue.audit`: :func:`audit_catalogue`, the whole audit;
* :mod:`~symclosure.catalogue.render`: the five report formats (standard library only).

Only integers enter; what a source does not say is ``None`` ("unknown") and the
audit says what it cannot decide and why.

>>> from symclosure.catalogue import audit_catalogue, loads_catalogue
>>> cat = loads_catalogue('''
... [catalogue]
... title = "Example"
... source = "made up for this example"
... [[hand]]
... name = "Gripper 3.c"
... dof = 2
... actuators_closure = 1
... actuators_configuration = 0
... between_fingers = "differential geared"
... between_phalanges = "∅"
... mechanisms = [{ count = 2, type = "worm drive" }]
... source = "Krut et al. 2010, Fig. 3.c"
... ''', format="toml")
>>> audit = audit_catalogue(cat, ds=(1,))
>>> check = audit.hands[0].assumed[0]
>>> check.status, check.margin
('meets', 1)
"""

from symclosure._lazy import lazy_names

# render is light and named like its module: bound eagerly, so the function, not the module, is
# what `symclosure.catalogue.render` means.
from symclosure.catalogue.render import FORMATS, audit_command, render  # noqa: E402

_HOMES = {
    "CatalogueAudit": "symclosure.catalogue.audit", "HandAudit": "symclosure.catalogue.audit",
    "audit_catalogue": "symclosure.catalogue.audit", "ClaimCheck": "symclosure.catalogue.claims",
    "RuleCheck": "symclosure.catalogue.rule",
    **dict.fromkeys(["CATALOGUE_DIR", "CLAIM_CHECKS", "MECHANISM_TYPES", "UNDERACTUATION_CLASSES", "Catalogue",
                     "Claim", "Hand", "Mechanism", "load_catalogue", "loads_catalogue"], "symclosure.catalogue.schema"),
}

__all__ = [
    "CATALOGUE_DIR",
    "CLAIM_CHECKS",
    "Catalogue",
    "CatalogueAudit",
    "Claim",
    "ClaimCheck",
    "FORMATS",
    "Hand",
    "HandAudit",
    "MECHANISM_TYPES",
    "Mechanism",
    "RuleCheck",
    "UNDERACTUATION_CLASSES",
    "audit_catalogue",
    "audit_command",
    "load_catalogue",
    "loads_catalogue",
    "render",
]

__getattr__, __dir__ = lazy_names(__name__, _HOMES, globals())
