"""``symclosure derive``: write the LaTeX derivation of a hand model (J, X, K, P, S, M, verdict)."""

from __future__ import annotations

from symclosure.cli.options import add_at, add_param

HELP = "write the LaTeX derivation of a hand model (J, X, K, P, S, M, verdict)"


def add_arguments(parser) -> None:
    """Arguments of ``symclosure derive MODEL.toml [--at ...] -o OUT.tex [--fragment]``."""
    parser.add_argument("model", metavar="MODEL", help="a model file (.toml)")
    add_at(parser)
    add_param(parser)
    parser.add_argument("-o", "--output", required=True, metavar="OUT.tex", help="the LaTeX file to write")
    parser.add_argument("--fragment", action="store_true",
                        help="write only the equations (amsmath), for \\input into a paper")


def run(args) -> int:
    from symclosure.latex.document import derive_command

    return derive_command(args)
