"""``symclosure certify FILE``: a matrix file, a hand model or a constraint system; the verdict and its proof."""

from __future__ import annotations

import json
import tomllib

from symclosure import limits
from symclosure.cli.options import add_at, add_json
from symclosure.errors import InputError
from symclosure.files import read_text

HELP = "decide and prove form-closure: of M w >= 0 (a matrix or a hand model), or of constraint functions (order 2)"


def add_arguments(p) -> None:
    p.add_argument("file", help="a matrix file (.json or .csv), a hand model (.toml) or a constraint system (.toml)")
    add_at(p, "a hand model or a constraint system", "theta_1_1=30deg")
    add_json(p)
    p.add_argument(
        "--method", choices=("auto", "exact"), default="auto",
        help="auto: a float LP proposes, exact code verifies (default); exact: cdd.gmp LPs only",
    )
    p.add_argument("--heuristic", action="store_true",
                   help="constraint systems: also run the paper's neighbour study (§V; a heuristic, not a proof)")
    p.add_argument("--step", default=None, help="step of the neighbour study (exact, default 1/100)")
    p.add_argument("--series-order", type=int, default=limits.SERIES_ORDER,
                   help=f"constraint systems: Taylor order of escape paths (default {limits.SERIES_ORDER})")


def is_constraint_system(path: str) -> bool:
    """A TOML file with a [system] table: constraint functions or a planar body (docs/higher_order.rst)."""
    if not str(path).lower().endswith(".toml"):
        return False
    try:
        data = tomllib.loads(read_text(path, "a TOML file"))
    except (InputError, tomllib.TOMLDecodeError):
        return False  # the model loader reports the problem with its place
    return "system" in data


def run(args) -> int:
    if is_constraint_system(args.file):  # constraint functions: order 1, then order 2
        from symclosure.order2.second_order import second_order_command

        args.order = args.series_order
        return second_order_command(args)
    if args.heuristic or args.step is not None:
        raise InputError(f"{args.file}: --heuristic and --step apply to constraint-system files (docs/higher_order.rst)")
    from symclosure.core.dispatch import certify
    from symclosure.core.matrixfile import MatrixInput, read_matrix

    if str(args.file).lower().endswith(".toml"):  # a hand model: derive M at the configuration
        from symclosure.model.commands import load_grasp_matrix

        M, columns, rows = load_grasp_matrix(args.file, args.at)
        src = MatrixInput(matrix=M, columns=tuple(columns), rows=tuple(rows))
    else:
        if args.at:
            raise InputError(f"{args.file}: --at applies to hand models (.toml), not to matrix files")
        src = read_matrix(args.file)
    try:
        result = certify(src.matrix, columns=src.columns, rows=src.rows, method=args.method)
    except InputError as exc:  # name the file in what certify refuses (limits, unsupported entries)
        if str(exc).startswith(str(args.file)):
            raise
        raise type(exc)(f"{args.file}: {exc}") from None
    if str(args.file).lower().endswith(".toml") and result.decided and result.verdict.value == "undetermined":
        from symclosure.model.modelfile import load, parse_assignments

        model = load(args.file)
        if model.grasp.pairings and not model.grasp.contacts:  # shapes give the constraint functions: order 2
            from symclosure.order2.from_model import system_from_model
            from symclosure.order2.second_order import certify_second_order, second_order_summary

            system = system_from_model(model, parse_assignments(args.at, f"{args.file}: --at"))
            second = certify_second_order(system, order=args.series_order)
            if args.json:
                print(json.dumps(second.to_json(), indent=2))
            else:
                title = f"{args.file}: {model.name} (order 2 from the model's shapes; variables are displacements)"
                from symclosure.core.certificate import Undecided
                from symclosure.report import undecided_summary

                print(undecided_summary(second, title) if isinstance(second, Undecided)
                      else second_order_summary(second, title))
            return 0
    if args.json:
        print(json.dumps(result.to_json(), indent=2))
    else:
        from symclosure.report import summary, undecided_summary

        title = f"{args.file}" + (f": {src.title}" if src.title else "")
        print(summary(result, title) if result.decided else undecided_summary(result, title))
    return 0
