"""``symclosure boundaries``: the exact verdict of a hand model over a range of one coordinate (docs/margins.rst)."""

from __future__ import annotations

from symclosure.cli.options import add_at, add_json

HELP = "the certified verdict over a range of one coordinate, on exact intervals with algebraic endpoints"


def add_arguments(parser) -> None:
    """Arguments of ``symclosure boundaries``."""
    parser.add_argument("file", metavar="MODEL", help="a model file (.toml)")
    parser.add_argument("--vary", required=True, metavar="NAME=A..B",
                        help="the configuration coordinate and its exact range, e.g. x_1=-1/2..1; an angle by its half-angle "
                             "tangent, e.g. theta_1_1=tan_half:0..tan_half:1")
    add_at(parser, what="the other coordinates", example="x_2=1")
    add_json(parser)


def run(args) -> int:
    import json

    from symclosure.sweep.boundaries import model_boundaries, parse_range

    name, low, high, tan_half = parse_range(args.vary)
    b = model_boundaries(args.file, name, low, high, at=args.at, tan_half=tan_half)
    if args.json:
        print(json.dumps({"model": args.file, **b.to_json()}))
        return 0
    print(f"{args.file}: first-order verdict for {b.name} in [{low}, {high}], exactly")
    for line in b.lines():
        print("  " + line)
    if b.polynomials:
        print("  (candidate boundaries: roots of " + ", ".join(str(p.as_expr()) for p in b.polynomials) + ")")
    return 0
