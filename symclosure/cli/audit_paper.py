"""``symclosure audit-paper``: every checkable claim of the seed paper, with a status computed by the tool."""

from __future__ import annotations

from symclosure.paper.render import FORMATS

HELP = "audit the claims of Krut et al. (2010): quote, place, what symclosure computes, computed status"


def add_arguments(parser) -> None:
    """``[--format table|markdown|latex|rst] [--only ID] [--seed FILE]``."""
    parser.add_argument("--format", choices=FORMATS, default="table", help="report format (default: table)")
    parser.add_argument("--only", action="append", metavar="ID", help="only the claim ID (repeat for several)")
    parser.add_argument("--seed", metavar="FILE", default=None,
                        help="the paper as text (default: ../shared/seed/krut2010-form-closure-underactuated-hands.txt)")


def run(args) -> int:
    import sys

    from symclosure.paper.audit import run_audit
    from symclosure.paper.render import render

    sys.stdout.write(render(run_audit(seed=args.seed, only=args.only), args.format))
    return 0
