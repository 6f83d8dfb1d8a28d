"""``symclosure forces``: exact contact forces f = J^-T T^-T t of each driven finger, and ejection."""

from __future__ import annotations

from symclosure.cli.options import add_at, add_param, add_place, parameters

HELP = "exact contact forces f = J^-T T^-T t of each driven finger, and ejection"


def add_arguments(parser) -> None:
    """Arguments of ``symclosure forces``."""
    parser.add_argument("file", metavar="MODEL", help="a model file (.toml)")
    add_at(parser, example="theta_2_1=tan_half:1/3 or psi_1_1=30deg")
    parser.add_argument("--torques", action="append", default=[], metavar="FINGER=T_a,T_2,...",
                        help="input torques of a finger: the actuator torque T_a then the spring torques T_2..T_n "
                             "(closing sense positive; a spring that resists closing is negative), e.g. "
                             "f1=1,-1/10,-1/10; repeat per finger; default 1,0,...,0")
    parser.add_argument("--finger", metavar="NAME", default=None, help="analyse only this finger")
    add_place(parser)
    add_param(parser)


def run(args) -> int:
    if args.place:  # solve the named coordinates so that the contacts touch (model/place.py)
        from symclosure.model.place import place_assignments

        args.at = place_assignments(args.file, args.at, args.place, parameters(args, args.file))
    from symclosure.model.commands import forces_command

    return forces_command(args)
