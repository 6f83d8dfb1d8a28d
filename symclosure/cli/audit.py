"""``symclosure audit``: audit a catalogue of hands against the count rule (eq. 54)."""

from __future__ import annotations

from symclosure.catalogue.render import FORMATS

HELP = "audit a catalogue of hands against the count rule (eq. 54)"


def add_arguments(parser) -> None:
    """Add ``CATALOGUE``, ``--d`` and ``--format`` to the ``audit`` subcommand."""
    parser.add_argument("catalogue", metavar="CATALOGUE",
                        help="catalogue file (.toml or .json), e.g. catalogue/krut2010_table1.toml")
    parser.add_argument("--d", type=int, action="append", metavar="D", dest="d",
                        help="object dimension: 6 (spatial) or 3 (planar); "
                             "repeat for several (default: 6 and 3)")
    parser.add_argument("--format", choices=FORMATS, default="table", help="report format (default: table)")


def run(args) -> int:
    from symclosure.catalogue.render import audit_command

    return audit_command(args)
