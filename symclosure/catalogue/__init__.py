"""Published hand catalogues as data, audited against the count rule (eq. 54).

See :mod:`symclosure.catalogue.audit` for the schema, the audit, the claim
checks and the renderers.
"""

from symclosure.catalogue.audit import *  # noqa: F403
from symclosure.catalogue.audit import __all__  # noqa: F401
