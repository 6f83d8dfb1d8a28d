"""``python -m symclosure.cli``."""

import sys

from symclosure.cli import main

sys.exit(main())
