"""``symclosure plot``: the exact verdict, the grasp, and for g <= 3 the forbidden half-spaces and permitted cones (Figs. 8-13)."""

from __future__ import annotations

from symclosure.cli.options import add_param, add_place, parameters
from symclosure.limits import PLOT_STEP

HELP = "pictures under the exact verdict: the hand and the object (models), the cones of M for g <= 3 (Figs. 8-13)"


def add_arguments(parser) -> None:
    """Arguments of ``symclosure plot FILE [--at NAME=VALUE ...] -o OUT.png [-o OUT.pdf]``."""
    parser.add_argument("file", help="a constraint-system file (docs/higher_order.rst) or a model file")
    parser.add_argument("--at", action="append", default=[], metavar="NAME=VALUE",
                        help="configuration to draw (exact values, e.g. u_x=1/2)")
    add_place(parser)
    add_param(parser)
    parser.add_argument("-o", "--output", action="append", required=True, metavar="FILE",
                        help="output file, .png or .pdf (repeat for both)")
    parser.add_argument("--no-neighbours", action="store_true", help="draw w0 only, not the §V neighbours")
    parser.add_argument("--step", default=PLOT_STEP, help="step of the neighbour configurations (default 1/5)")


def run(args) -> int:
    if args.place:  # solve the named coordinates so that the contacts touch (model/place.py)
        from symclosure.model.place import place_assignments

        args.at = place_assignments(args.file, args.at, args.place, parameters(args, args.file))
    from symclosure.plot import plot_command

    return plot_command(args)
