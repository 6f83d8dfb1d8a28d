"""Options shared by several subcommands, defined once."""

from __future__ import annotations

__all__ = ["add_at", "add_json", "add_param", "add_place", "parameters"]


def add_at(parser, what: str = "a hand model", example: str = "theta_1_1=30deg, x_1=-1/2") -> None:
    """``--at NAME=VALUE`` (repeatable, or comma-separated): the configuration studied."""
    parser.add_argument("--at", action="append", default=[], metavar="NAME=VALUE",
                        help=f"for {what}: a configuration coordinate, e.g. {example} (repeat or separate by "
                             "commas); defaults to the file's configuration")


def add_json(parser) -> None:
    """``--json``: one JSON object on standard output instead of the summary."""
    parser.add_argument("--json", action="store_true", help="print one JSON object instead of the summary")


def add_place(parser) -> None:
    """``--place NAME[,NAME]``: solve these coordinates so that the geometric contacts touch (docs/geometry.rst)."""
    parser.add_argument("--place", action="append", default=[], metavar="NAME",
                        help="hand models with contacts given by geometry: solve for these coordinates (e.g. u_x, "
                             "x_1, or pose: the object's studied motions) so that the contacts depending on them "
                             "touch, exactly; several roots: the nearest to the configuration")


def add_param(parser) -> None:
    """``--param NAME=VALUE`` (repeatable, or comma-separated): override a ``[parameters]`` value of the model."""
    parser.add_argument("--param", action="append", default=[], metavar="NAME=VALUE",
                        help="hand models: override a [parameters] value of the file, exactly (e.g. width=3/2; "
                             "repeat or separate by commas); the report records it")


def parameters(args, path) -> dict | None:
    """The ``--param`` overrides of ``args`` (:func:`symclosure.model.modelfile.parse_parameters`).

    >>> from argparse import Namespace
    >>> parameters(Namespace(param=["w=3/2,r=1"]), "hand.toml"), parameters(Namespace(param=[]), "hand.toml")
    ({'w': '3/2', 'r': '1'}, None)
    """
    if not getattr(args, "param", None):  # the model reader is loaded only when there is something to read
        return None
    from symclosure.model.modelfile import parse_parameters

    return parse_parameters(args.param, path)
