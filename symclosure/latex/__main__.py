"""``python -m symclosure.latex --regenerate``: rewrite the checked-in derivations (``--check``: compare only)."""

import sys

from symclosure.latex.document import main

sys.exit(main())
