"""``symclosure show``: print a hand model's derived P, J, S, K, palm rows and M."""

from __future__ import annotations

from symclosure.cli.options import add_param, add_place, parameters

HELP = "print a hand model's derived P, J, S, K, palm rows and M"


def add_arguments(parser) -> None:
    """Arguments of ``symclosure show``."""
    parser.add_argument("file", help="a model file (.toml)")
    parser.add_argument("--at", action="append", default=[], metavar="NAME=VALUE",
                        help="configuration coordinate, e.g. theta_1_1=30deg, x_1=-1/2, theta_2=tan_half:1/3 "
                             "(repeat or separate by commas); defaults to the file's [configuration]")
    add_place(parser)
    add_param(parser)
    parser.add_argument("--symbolic", action="store_true", help="print only the symbolic matrices")


def run(args) -> int:
    if args.place:  # solve the named coordinates so that the contacts touch (model/place.py)
        from symclosure.model.place import place_assignments

        args.at = place_assignments(args.file, args.at, args.place, parameters(args, args.file))
    from symclosure.model.commands import show_command

    return show_command(args)
