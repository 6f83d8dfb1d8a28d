"""``symclosure show``: print a hand model's derived P, J, S, K, palm rows and M."""

from __future__ import annotations

HELP = "print a hand model's derived P, J, S, K, palm rows and M"


def add_arguments(parser) -> None:
    """Arguments of ``symclosure show``."""
    parser.add_argument("file", help="a model file (.toml)")
    parser.add_argument("--at", action="append", default=[], metavar="NAME=VALUE",
                        help="configuration coordinate, e.g. theta_1_1=30deg, x_1=-1/2, theta_2=tan_half:1/3 "
                             "(repeat or separate by commas); defaults to the file's [configuration]")
    parser.add_argument("--symbolic", action="store_true", help="print only the symbolic matrices")


def run(args) -> int:
    from symclosure.model.commands import show_command

    return show_command(args)
