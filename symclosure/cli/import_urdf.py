"""``symclosure import-urdf``: a hand model file (TOML) from a URDF, every number exact (docs/urdf.rst)."""

from __future__ import annotations

import sys

HELP = "write a hand model file (TOML) from a URDF hand, exactly (decimals read as fractions)"


def add_arguments(parser) -> None:
    """Arguments of ``symclosure import-urdf HAND.urdf [--side FILE.toml] [--mechanism ...] -o MODEL.toml``."""
    parser.add_argument("urdf", metavar="HAND.urdf", help="the hand's URDF file")
    parser.add_argument("--side", metavar="FILE.toml",
                        help="what a URDF cannot hold: [object], [[contacts]], [configuration], [transmission] "
                             "elements (unidirectional mechanisms, locked actuators, ...), palm, [[fingers]] names")
    parser.add_argument("--mechanism", action="append", default=[], metavar="NODE=KIND:DIRECTION",
                        help="a unidirectional mechanism at a joint or actuator, e.g. theta_1_1=worm:+1 "
                             "(eq. 4: DIRECTION +1 or -1); repeat for several")
    parser.add_argument("-o", "--output", required=True, metavar="MODEL.toml", help="the model file to write")


def run(args) -> int:
    from pathlib import Path

    from symclosure.errors import InputError
    from symclosure.files import write_outputs
    from symclosure.model.urdf import import_urdf

    for given in (args.urdf, args.side):
        if given is not None and Path(given).resolve() == Path(args.output).resolve():
            raise InputError(f"{args.output}: is an input of the command; expected a new model file (-o)")
    text, model, notes = import_urdf(args.urdf, args.side, args.mechanism, args.output)
    write_outputs({args.output: text})
    for n in notes:
        print(f"note: {n}", file=sys.stderr)
    gm = model.grasp.hand
    joints = sum(f.n for f in gm.fingers)
    print(f"{args.output}: {model.name}: {len(gm.fingers)} fingers, {joints} joints, "
          f"{len(model.grasp.contacts) + len(model.grasp.pairings)} contacts (from {args.urdf})")
    return 0
