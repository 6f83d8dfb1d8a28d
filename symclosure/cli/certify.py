"""``symclosure certify FILE``: a matrix file, a hand model or a constraint system; the verdict and its proof."""

from __future__ import annotations

import hashlib
import json
import logging
from decimal import Decimal
from fractions import Fraction

from symclosure import limits
from symclosure.cli.options import add_at, add_json, add_param, add_place, parameters
from symclosure.errors import InputError
from symclosure.files import parse_toml, read_text

HELP = ("decide and prove form-closure, exactly: at first order (M w >= 0, eq. 36-38) for a matrix file or a hand "
        "model, going on to order 2 where first order is undetermined and the model gives shapes; at orders 1 and 2 "
        "for a constraint-system file")


def add_arguments(p) -> None:
    p.add_argument("file", help="a matrix file of M (.json or .csv; docs/formats.rst), a hand model (.toml with "
                               "[object], [[fingers]], [[contacts]]; docs/models.rst) or a constraint-system file "
                               "(.toml with [system]: constraint functions, docs/higher_order.rst)")
    add_at(p, "a hand model or a constraint system", "theta_1_1=30deg")
    add_json(p)
    add_place(p)
    add_param(p)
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
    """A TOML file with a ``[system]``, ``[planar_body]`` or ``[[constraint]]`` table (docs/higher_order.rst).

    Any one of them makes it a constraint system, so that a system file missing another is refused by the
    system loader, naming what is missing, rather than read as a hand model (``symclosure.plot`` does the same).
    """
    if not str(path).lower().endswith(".toml"):
        return False
    try:
        data = parse_toml(read_text(path, "a TOML file"), path)
    except InputError:
        return False  # the model loader reports the problem with its place
    return "system" in data or "planar_body" in data or "constraint" in data


_log = logging.getLogger(__name__)


def _exact_text(value) -> str:
    """A configuration value as exact text that the model reader reads back (``"30 deg"``, ``"-1/2"``)."""
    if isinstance(value, Decimal):
        value = Fraction(value)
    if isinstance(value, (int, Fraction, str)):
        return str(value)
    import sympy

    return sympy.sstr(value)


def load_model(path, at, assignments: dict | None = None, parameters: dict | None = None):
    """Read a hand model once and derive M: ``(model, configuration, sha256, M, columns, rows)``.

    ``configuration`` is the exact configuration used (the file's, updated by
    ``at``, the ``--at`` strings, or by ``assignments``, name -> text, e.g. a
    report's configuration); ``parameters`` override the file's ``[parameters]``
    (``--param``); ``sha256`` is the digest of the file's bytes.
    """
    from symclosure.model.modelfile import loads, parse_assignments

    _log.info("load model %s", path)
    text = read_text(path, "a TOML model file")
    digest = hashlib.sha256(text.encode("utf-8")).hexdigest()
    model = loads(text, str(path), parameters)
    given = parse_assignments(at, f"{path}: --at") if assignments is None else dict(assignments)
    configuration = {k: _exact_text(v) for k, v in model.configuration_with(given).items()}
    _log.info("derive M (eq. 34) of %s at %s", model.name,
              ", ".join(f"{k} = {v}" for k, v in configuration.items()) or "no coordinates")
    try:
        M = model.matrix.at(configuration)
    except InputError as exc:  # name the file in configuration errors
        if str(exc).startswith(str(path)):
            raise
        raise type(exc)(f"{path}: {exc}") from None
    _log.info("M is %d x %d", M.rows, M.cols)
    return model, configuration, digest, M, list(model.matrix.columns), list(model.matrix.rows)


def _file_entries(path, fallback):
    """The entries of a matrix file as the verifier reads them (its texts), or ``fallback`` if it refuses the file."""
    from symclosure.verify.inputs import read_matrix as read_matrix_text

    try:
        return [list(row) for row in read_matrix_text(path).rows]
    except ValueError:
        return fallback


def model_block(path, model, configuration: dict, digest: str, parameters: dict | None = None) -> dict:
    """The ``model`` block of a report: what M was derived from (with the ``--param`` overrides, if any).

    Checked by :func:`symclosure.verify.fields.check_model`.
    """
    block = {"name": model.name, "file": str(path), "sha256": digest, "configuration": dict(configuration)}
    if parameters:
        block["parameters"] = {k: _exact_text(v) for k, v in parameters.items()}
    return block


def run(args) -> int:
    params = parameters(args, args.file)
    if params and not str(args.file).lower().endswith(".toml"):
        raise InputError(f"{args.file}: --param applies to hand models (.toml) with a [parameters] table")
    if args.place:  # hand models: solve the named coordinates so that the contacts touch (model/place.py)
        from symclosure.model.place import place_assignments

        args.at = place_assignments(args.file, args.at, args.place, params)
    if is_constraint_system(args.file):
        if params:
            raise InputError(f"{args.file}: --param applies to hand models with a [parameters] table, not to "
                             f"constraint systems")  # constraint functions: order 1, then order 2
        from symclosure.order2.second_order import second_order_command

        args.order = args.series_order
        _log.info("constraint system %s: order 1 from the gradients at w0, then order 2", args.file)
        return second_order_command(args)
    if args.heuristic or args.step is not None:
        raise InputError(f"{args.file}: --heuristic and --step apply to constraint-system files (docs/higher_order.rst)")
    from symclosure.core.dispatch import certify
    from symclosure.core.matrixfile import MatrixInput, read_matrix

    from symclosure.core.certificate import format_number
    from symclosure.report import configuration_line, matrix_lines, summary, undecided_summary

    model = None
    if str(args.file).lower().endswith(".toml"):  # a hand model: derive M at the configuration
        model, configuration, digest, M, columns, rows = load_model(args.file, args.at, parameters=params)
        src = MatrixInput(matrix=M, columns=tuple(columns), rows=tuple(rows), title=model.name)
    else:
        if args.at:
            raise InputError(f"{args.file}: --at applies to hand models (.toml), not to matrix files")
        _log.info("read matrix file %s", args.file)
        src = read_matrix(args.file)
    try:
        result = certify(src.matrix, columns=src.columns, rows=src.rows, method=args.method)
    except InputError as exc:  # name the file in what certify refuses (limits, unsupported entries)
        if str(exc).startswith(str(args.file)):
            raise
        raise type(exc)(f"{args.file}: {exc}") from None
    header = []
    if model is not None:
        header.append(configuration_line(configuration))
    if result.decided:
        entries = [[format_number(x) for x in row] for row in result.matrix]
        header += matrix_lines(entries, result.columns, result.rows)
        if model is None:  # a matrix file: embed its own entries, as the verifier reads them (check --matrix compares)
            entries = _file_entries(args.file, entries)
    if model is not None and result.decided and result.verdict.value == "undetermined":
        from symclosure.order2.from_model import has_constraint_functions

        if has_constraint_functions(model):  # shapes give the constraint functions: order 2
            from symclosure.order2.from_model import system_from_model
            from symclosure.order2.second_order import certify_second_order, second_order_summary

            _log.info("first order is undetermined: order 2 from the model's shapes")
            system = system_from_model(model, configuration)
            second = certify_second_order(system, order=args.series_order)
            _log.info("order 2: %s", getattr(getattr(second, "verdict", None), "value", "undecided"))
            if args.json:
                print(json.dumps({**second.to_json(), "model": model_block(args.file, model, configuration, digest, params)},
                                 indent=2))
            else:
                title = "\n".join([f"{args.file}: {model.name} (order 2 from the model's shapes; variables are "
                                    "displacements)", *header])
                from symclosure.core.certificate import Undecided

                print(undecided_summary(second, title) if isinstance(second, Undecided)
                      else second_order_summary(second, title))
            return 0
    if args.json:
        out = result.to_json()
        if not result.decided:  # undecided: still say which M (and model) it is about
            entries = ([[format_number(x) for x in row] for row in src.matrix.tolist()] if model is not None
                       else _file_entries(args.file, None))
        if entries is not None:
            out["M"] = entries
        if model is not None:
            out["model"] = model_block(args.file, model, configuration, digest, params)
        print(json.dumps(out, indent=2))
    else:
        title = f"{args.file}" + (f": {src.title}" if src.title else "")
        if model is not None and not result.decided:
            title += "\n" + configuration_line(configuration)
        print(summary(result, title, header) if result.decided else undecided_summary(result, title))
    return 0
