"""``symclosure audit``: audit a catalogue of hands against the count rule (eq. 54)."""

from __future__ import annotations

import argparse
import re

from symclosure.catalogue.render import FORMATS

HELP = "audit a catalogue of hands against the count rule (eq. 54)"

#: d of eq. 54 is the dimension of the object's configuration space: at most the six motions of a rigid
#: body (6 spatial, 3 planar, fewer when only some object motions are studied: Fig. 3 has d = 1).
MAX_D = 6


def _expected(shown: str) -> str:
    return (f"{shown}: expected an object dimension 1 to {MAX_D} (d of eq. 54: 6 spatial, 3 planar, fewer when only "
            "some object motions are studied)")


def object_dimension(text: str) -> int:
    """Read ``--d``: an integer of at most 20 digits (:func:`run` then refuses one outside 1 to :data:`MAX_D`).

    >>> object_dimension("3")
    3
    >>> object_dimension("9" * 5000)
    Traceback (most recent call last):
      ...
    argparse.ArgumentTypeError: '99999999999999999...' (5,000 characters): expected an object dimension 1 to 6 (d of eq. 54: 6 spatial, 3 planar, fewer when only some object motions are studied)
    """
    t = str(text).strip()
    if re.fullmatch(r"[+-]?[0-9]{1,20}", t):
        return int(t)
    shown = repr(t) if len(t) <= 20 else repr(t[:17] + "...") + f" ({len(t):,} characters)"
    raise argparse.ArgumentTypeError(_expected(shown))


def add_arguments(parser) -> None:
    """Add ``CATALOGUE``, ``--d`` and ``--format`` to the ``audit`` subcommand."""
    parser.add_argument("catalogue", metavar="CATALOGUE",
                        help="catalogue file (.toml or .json), e.g. catalogue/krut2010_table1.toml")
    parser.add_argument("--d", type=object_dimension, action="append", metavar="D", dest="d",
                        help="object dimension d of eq. 54, 1 to 6: 6 (spatial), 3 (planar), fewer when only "
                             "some object motions are studied; repeat for several (default: 6 and 3)")
    parser.add_argument("--format", choices=FORMATS, default="table", help="report format (default: table)")


def run(args) -> int:
    """Refuse a d that no object has (one line naming --d), then audit."""
    from symclosure.errors import InputError

    bad = [d for d in args.d or () if not isinstance(d, int) or not 1 <= d <= MAX_D]
    if bad:  # (argparse of Python 3.11 gives [] for --d=--, without calling object_dimension)
        raise InputError(f"--d {_expected(str(bad[0]) if isinstance(bad[0], int) else repr(''))}")
    from symclosure.catalogue.render import audit_command

    return audit_command(args)
