"""``symclosure forces``: exact contact forces f = J^-T T^-T t of each driven finger, and ejection."""

from __future__ import annotations

HELP = "exact contact forces f = J^-T T^-T t of each driven finger, and ejection"


def add_arguments(parser) -> None:
    """Arguments of ``symclosure forces``."""
    parser.add_argument("file", metavar="MODEL", help="a model file (.toml)")
    parser.add_argument("--at", action="append", default=[], metavar="NAME=VALUE",
                        help="configuration coordinate, e.g. theta_2_1=tan_half:1/3 or psi_1_1=30deg (repeat or "
                             "separate by commas); defaults to the file's [configuration]")
    parser.add_argument("--torques", action="append", default=[], metavar="FINGER=T_a,T_2,...",
                        help="input torques of a finger: the actuator torque T_a then the spring torques T_2..T_n "
                             "(closing sense positive; a spring that resists closing is negative), e.g. "
                             "f1=1,-1/10,-1/10; repeat per finger; default 1,0,...,0")
    parser.add_argument("--finger", metavar="NAME", default=None, help="analyse only this finger")


def run(args) -> int:
    from symclosure.model.commands import forces_command

    return forces_command(args)
