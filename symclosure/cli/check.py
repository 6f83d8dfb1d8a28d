"""``symclosure check REPORT.json [--matrix FILE | --system FILE | --model MODEL]``: re-verify a saved certificate.

The verdict is re-proved by :mod:`symclosure.verify`, which shares no code
with the solver, and every input (the report, the matrix file, the
constraint-system file) is read by the verifier's own readers
(:mod:`symclosure.verify.inputs`). A report of ``certify MODEL --json``
embeds M (and the model's name, sha256 and configuration): without
``--matrix`` it is checked against that M. Two exceptions, said in the
output: ``--model MODEL`` re-derives M (or, for an order-2 report, the
constraint functions) from the model with the derivation code
(:mod:`symclosure.model`), which the verifier does not have, and compares it
with the report's; a ``[planar_body]`` system file's functions come from the
derivation code (:mod:`symclosure.order2.curvature`).

Exit status: 0 verified, 1 the certificate fails (or the model's M is not
the report's), 2 unusable input (a wrong kind of report or file for the
option given, an unreadable file, a limit exceeded).
"""

from __future__ import annotations

import logging

from symclosure.errors import InputError, SymclosureError

_log = logging.getLogger(__name__)

HELP = ("re-verify a saved certificate (JSON from certify --json) with the independent verifier: against the M it "
        "embeds, a matrix file, a constraint system, or M re-derived from a hand model")


def add_arguments(p) -> None:
    p.add_argument("certificate", help="the JSON report written by 'symclosure certify --json'")
    p.add_argument("--matrix", help="the matrix file (.json or .csv) the certificate is about (default: the M "
                                    "embedded in the report)")
    p.add_argument("--system", help="for an order-2 report: the constraint-system file it is about")
    p.add_argument("--model", help="the hand model (.toml) the report was made from: also re-derives M (with the "
                                   "derivation code, not the independent verifier) and says whether it is the "
                                   "report's")


def _read(reader, *args):
    """Call one of the verifier's readers; its refusals (ValueError) become exit-2 input errors."""
    try:
        return reader(*args)
    except ValueError as exc:
        raise InputError(str(exc)) from None


_JSON_KINDS = ((bool, "a boolean"), (list, "an array"), (str, "a string"), (type(None), "null"))


def _read_report(where):
    """The report, read by the verifier's reader: a JSON object, else one exit-2 line naming the file."""
    from symclosure.verify.inputs import read_json

    report = _read(read_json, where, "a JSON report (from certify --json)")
    if not isinstance(report, dict):
        kind = next((name for t, name in _JSON_KINDS if isinstance(report, t)), "a number")
        raise InputError(f"{where}: expected a JSON object (a report from certify --json), got {kind}")
    return report


def _kind(report) -> str:
    """'order 2' for a report about a constraint system, 'order 1' for one about a matrix, '' otherwise."""
    if isinstance(report, dict) and ("system" in report or "second_order" in report):
        return "order 2"
    if isinstance(report, dict) and ("certificate" in report or "answer" in report):
        return "order 1"
    return ""


def run(args) -> int:
    where = args.certificate
    given = [f"--{k}" for k in ("matrix", "system", "model") if getattr(args, k, None) is not None]
    if len(given) > 1:
        raise InputError(f"{where}: give one of --matrix (a matrix file), --system (a constraint system) or --model "
                         f"(a hand model), not {' and '.join(given)}")
    if args.matrix is not None and str(args.matrix).lower().endswith(".toml"):
        raise InputError(f"{where}: --matrix {args.matrix}: a .toml file is a hand model or a constraint system, not a "
                         f"matrix file (.json or .csv); give --model {args.matrix} for a hand model (M is re-derived "
                         f"from it) or --system {args.matrix} for a constraint system")
    if args.system is not None:  # an order-2 report about a constraint system
        return check_system(args)
    _log.info("read report %s (the verifier's reader)", where)
    report = _read_report(where)
    if getattr(args, "model", None) is not None:
        return check_model(args, report)
    if _kind(report) == "order 2":
        if args.matrix is None:  # the functions written in the report (and its model block, if any)
            return check_system(args)
        raise InputError(f"{where}: an order-2 report (about a constraint system); --matrix expects a first-order "
                         "report about a matrix: give --system FILE.toml instead")
    if args.matrix is None:
        return _check_embedded(where, report)
    return _check_matrix_file(where, report, args.matrix)


def _check_matrix_file(where, report, path) -> int:
    from symclosure.verify.fields import same_matrix
    from symclosure.verify.inputs import read_matrix
    from symclosure.verify.rational import check_report

    _log.info("read matrix file %s and verify (symclosure.verify)", path)
    src = _read(read_matrix, path)
    result = check_report([list(row) for row in src.rows], report)
    problems = list(result.problems)
    differ = None
    if result.ok:
        for key, names in (("columns", src.column_names), ("rows", src.row_names)):
            if names is not None and isinstance(report.get(key), list) and list(names) != report[key]:
                problems.append(f"the report's {key} names differ from those of {path}")
        if "M" in report:  # shape and entries already checked by verify.fields
            differ = same_matrix(report["M"], [list(row) for row in src.rows])
    if not problems:
        print(f"{where}: certificate verified against {path}: {report.get('verdict')}")
        if differ:  # the certificate holds for the file's M; the report says it was made for another text of M
            m = report.get("model")
            of = f" (the M of model {_clip(m.get('name'), 60)!r}, sha256 {m.get('sha256')})" if isinstance(m, dict) \
                else ""
            print(f"  WARNING: the report's claim, its embedded M{of}, is NOT what was verified: that M is not (or not "
                  f"provably) the matrix of {path} ({differ}); verified: the certificate for the M of {path}")
        else:
            _print_unchecked_model(report)
        for line in result.checked:
            print(f"  checked: {line}")
        return 0
    print(f"{where}: certificate FAILS against {path}: {'; '.join(problems)}")
    return 1


def _model_line(report) -> str | None:
    """The report's model block in one line (already checked by verify.fields.check_model), or None."""
    m = report.get("model") if isinstance(report, dict) else None
    if not isinstance(m, dict):
        return None
    conf = m.get("configuration") or {}
    at = _at(conf) if isinstance(conf, dict) else "?"
    return (f"  model: {_clip(m.get('name'), 60)} ({_clip(m.get('file', 'file not named'), 60)}, sha256 "
            f"{m.get('sha256')}) at {at}")


def _check_embedded(where, report) -> int:
    """``check REPORT``: the certificate against the M the report embeds (verifier only)."""
    from symclosure.verify.fields import embedded_matrix
    from symclosure.verify.rational import check_report

    if not isinstance(report, dict) or "M" not in report:
        raise InputError(f"{where}: the report embeds no M (it was made before reports embedded M); give the matrix "
                         "file (--matrix FILE), the hand model (--model FILE.toml) or, for an order-2 report, the "
                         "constraint system (--system FILE)")
    try:
        M = embedded_matrix(report)
    except ValueError as exc:
        print(f"{where}: certificate FAILS: {exc}")
        return 1
    _log.info("verify the certificate against the embedded M (symclosure.verify)")
    result = check_report(M, report)
    if not result.ok:
        print(f"{where}: certificate FAILS against the M embedded in the report: {'; '.join(result.problems)}")
        return 1
    print(f"{where}: certificate verified against the M embedded in the report: {report.get('verdict')}")
    _print_unchecked_model(report)
    for item in result.checked:
        print(f"  checked: {item}")
    return 0


def _print_unchecked_model(report) -> None:
    """The model a report names, and that its M being that model's is not checked without --model."""
    line = _model_line(report)
    if line:
        print(line)
        print("  note: that this M is the model's is not checked here: give --model FILE.toml (it re-derives M "
              "with the derivation code)")


def _clip(text, width: int = 80) -> str:
    """``text`` cut to about ``width`` characters: a message never echoes a huge value."""
    text = str(text)
    return text if len(text) <= width else f"{text[:width]}... ({len(text):,} characters)"


def _terms(e, cap: int) -> int:
    """An upper bound (capped at ``cap + 1``) on the number of terms of ``sympy.expand(e)``."""
    from math import comb

    if e.is_Add:
        return min(cap + 1, sum(_terms(a, cap) for a in e.args))
    if e.is_Mul:
        n = 1
        for a in e.args:
            n = min(cap + 1, n * _terms(a, cap))
        return n
    if e.is_Pow and e.exp.is_Integer and e.exp > 0:
        k = _terms(e.base, cap)
        return cap + 1 if k > cap else min(cap + 1, comb(int(e.exp) + k - 1, k - 1))
    if e.args:  # a function or a root: expand also works inside it
        return min(cap + 1, 1 + sum(_terms(a, cap) for a in e.args))
    return 1


def _compare(a: str, b: str, what: str) -> str | None:
    """None when two exact entries are proved equal, else why not ("differs", or "not provably equal ...").

    Bounded at every step (derivation side: :mod:`symclosure.exact`, :mod:`symclosure.core.algebraic`):
    equal texts or rationals; an Arb ball of the difference that excludes 0
    (precision up to ``symclosure.exact.interval.MAX_PRECISION``) proves them
    different; for algebraic entries a ball narrower than the separation bound
    ``1 / (N U^(D-1))`` of the difference proves it 0 (at most
    ``symclosure.core.algebraic.MAX_ZERO_TEST_BITS`` bits); otherwise the sign
    oracle's exact cancellation, only when the expanded difference has at most
    ``symclosure.limits.MAX_OPERATORS`` terms. Anything else is "not provably equal".

    >>> _compare("sqrt(3)/2", "sqrt(3)/2", "e") is None, _compare("-1 - 3*sqrt(3)/2", "-(2 + 3*sqrt(3))/2", "e")
    (True, None)
    >>> _compare("sqrt(2)", "1.4142135623730951", "e")
    'differs (proved by ball arithmetic)'
    """
    from flint import arb

    from symclosure import limits
    from symclosure.core.algebraic import MAX_ZERO_TEST_BITS, bound, field_degree
    from symclosure.errors import NotAlgebraicError
    from symclosure.exact import interval
    from symclosure.exact.parse import parse_expression
    from symclosure.exact.sign import sign
    from symclosure.verify.fields import same_matrix

    if same_matrix([[a]], [[b]]) is None:
        return None
    try:
        d = parse_expression(a, what) - parse_expression(b, what)
    except (SymclosureError, ValueError, TypeError) as exc:
        return f"not provably equal ({_clip(exc, 120)})"
    if d == 0:
        return None
    if d.is_Rational:
        return "differs"
    top = interval.MAX_PRECISION
    bits, algebraic = None, False
    try:
        D = field_degree([d])
        b_ = bound(d, D)
        algebraic = True
        with interval.working_precision(64):
            u = b_.house if b_.house > 1 else arb(1)
            bits = int(((arb(b_.den).log() + (D - 1) * u.log()) / arb(2).log()).upper().ceil().unique_fmpz()) + 1
        if bits > MAX_ZERO_TEST_BITS:
            bits = None
        else:
            top = max(top, 2 * bits + 128)
    except (NotAlgebraicError, SymclosureError, ValueError, ZeroDivisionError):
        bits = None
    for prec in interval.precisions(top):
        try:
            x = interval.enclose(d, prec)
        except (SymclosureError, ValueError, ZeroDivisionError):
            break
        if not x.is_finite():
            continue
        if x > 0 or x < 0:
            return "differs (proved by ball arithmetic)"
        if bits is not None:
            with interval.working_precision(prec):
                if x.abs_upper() < arb(2) ** (-bits):
                    return None  # |d| below the separation bound of a nonzero algebraic number: d = 0
    if not algebraic and _terms(d, limits.MAX_OPERATORS) <= limits.MAX_OPERATORS:
        try:
            return None if sign(d, what) == 0 else "differs"
        except (SymclosureError, ValueError) as exc:
            return f"not provably equal ({_clip(exc, 120)})"
    why = (f"its exact zero test needs more than symclosure.core.algebraic.MAX_ZERO_TEST_BITS = "
           f"{MAX_ZERO_TEST_BITS} bits" if algebraic and bits is None else
           f"no ball up to {top} bits separates them, and the expanded difference would exceed "
           f"symclosure.limits.MAX_OPERATORS = {limits.MAX_OPERATORS} terms")
    return f"not provably equal ({why})"


def _load_model_at(where, path, block):
    """The model at the report's configuration and parameters; a refusal names the report as well as the model."""
    from symclosure.cli.certify import load_model

    conf = block["configuration"] if block is not None else {}
    params = block.get("parameters") if block is not None else None
    try:
        return load_model(path, [], conf, params)
    except InputError as exc:
        raise type(exc)(f"{where}: re-deriving M from {path} at the report's configuration: {exc}") from None


def check_model(args, report) -> int:
    """``check REPORT --model MODEL``: the certificate by the verifier, then M re-derived and compared.

    The report's certificate is checked against the M it embeds; M is
    re-derived from the model at the report's configuration with the
    derivation code and must equal it. A report without an embedded M (an
    older one) is checked against M derived at the model's own configuration.
    """
    from symclosure.core.certificate import format_number
    from symclosure.verify.fields import check_model as check_model_block
    from symclosure.verify.rational import check_report

    where, path = args.certificate, args.model
    if not str(path).lower().endswith(".toml"):
        raise InputError(f"{where}: --model {path}: expected a hand model (.toml); for a matrix file give --matrix "
                         f"{path}")
    if _kind(report) == "order 2":
        return _check_model_system(args, report)
    block = report.get("model") if isinstance(report, dict) else None
    if block is not None:
        problem = check_model_block(block)
        if problem:
            print(f"{where}: certificate FAILS: {problem}")
            return 1
    embedded = isinstance(report, dict) and "M" in report
    _log.info("re-derive M from %s (derivation code, symclosure.model)", path)
    model, conf_used, digest, M, columns, rows = _load_model_at(where, path, block)
    derived = [[format_number(M[i, j]) for j in range(M.cols)] for i in range(M.rows)]
    at = _at(conf_used)
    _log.info("verify the certificate (symclosure.verify)")
    result = check_report(report["M"] if embedded else derived, report)
    against = "the M embedded in the report" if embedded else f"M derived from {path} at its [configuration] ({at})"
    if not result.ok:
        print(f"{where}: certificate FAILS against {against}: {'; '.join(result.problems)}")
        return 1
    print(f"{where}: certificate verified against {against}: {report.get('verdict')}")
    for item in result.checked:
        print(f"  checked: {item}")
    failures = []
    if embedded:
        rows_e = report["M"]
        differ = None
        if len(rows_e) != len(derived) or any(len(a) != len(b) for a, b in zip(rows_e, derived)):
            differ = f"{len(derived)} x {M.cols} against the report's {len(rows_e)} x {len(rows_e[0])}"
        else:
            for i, (ra, rb) in enumerate(zip(rows_e, derived)):
                for j, (a, b) in enumerate(zip(ra, rb)):
                    why = _compare(a, b, f"M[{i}][{j}]")
                    if why is not None:
                        differ = (f"entry [{i}][{j}] is {_clip(rb[j], 60)} in the model, {_clip(ra[j], 60)} in the "
                                  f"report" + ("" if why == "differs" else f": {why}"))
                        break
                if differ:
                    break
        if differ:
            print(f"  M re-derived from {path} at {at}: NOT the report's M ({differ})")
            failures.append("its M differs")
        else:
            print(f"  M re-derived from {path} at {at}: equal to the report's M")
    else:
        print(f"  note: the report embeds no M or configuration (made before they were embedded): M was derived "
              f"from {path} at its [configuration]")
    for key, names in (("columns", columns), ("rows", rows)):
        theirs = report.get(key) if isinstance(report, dict) else None
        if theirs is not None and list(theirs) != list(names):
            k = next((k for k, (x, y) in enumerate(zip(theirs, names)) if x != y), min(len(theirs), len(names)))
            mine = _clip(names[k], 60) if k < len(names) else "(none)"
            yours = _clip(theirs[k], 60) if k < len(theirs) else "(none)"
            print(f"  {key} of M re-derived from {path}: NOT the report's ({key[:-1]} {k} is {mine!r} in the model, "
                  f"{yours!r} in the report)")
            failures.append(f"its {key[:-1]} names differ")
    print("  note: M comes from the model through symclosure's derivation code (symclosure.model), not from the "
          "independent verifier")
    if block is not None:
        _provenance(path, block, digest, model.name)
    if failures:
        print(f"{where}: FAILS: the report is not about {path} at {at} ({', '.join(failures)})")
        return 1
    return 0


def _at(conf: dict) -> str:
    """A configuration in one line, each value clipped."""
    return ", ".join(f"{_clip(k, 40)} = {_clip(v)}" for k, v in conf.items()) or "no coordinates"


def _provenance(path, block: dict, digest: str, name: str, verified: str = "M re-derived from") -> None:
    """The model file's digest and name against the report's claim: a WARNING when they are not the report's."""
    if block.get("parameters"):
        print(f"  parameters (--param, from the report): {_at(block['parameters'])}")
    if block["sha256"] == digest and block["name"] == name:
        print(f"  model file: sha256 {digest}, as in the report")
        return
    claim = (f"model {_clip(block['name'], 60)!r} ({_clip(block.get('file', 'file not named'), 60)}, sha256 "
             f"{block['sha256']})")
    what = []
    if block["sha256"] != digest:
        what.append(f"{path} is not the file the report was made from (sha256 {digest})")
    if block["name"] != name:
        what.append(f"the model is named {_clip(name, 60)!r}")
    print(f"  WARNING: the report claims {claim}; that claim is NOT what was verified: {'; '.join(what)}. Verified: "
          f"the certificate for {verified} {path}")


def _check_model_system(args, report) -> int:
    """``check ORDER2-REPORT --model MODEL``: the functions re-derived from the model's shapes, then the verifier."""
    from symclosure.order2.from_model import system_from_model
    from symclosure.verify.fields import check_model as check_model_block
    from symclosure.verify.order2 import check_second_order_report

    where, path = args.certificate, args.model
    block = report.get("model")
    if block is not None:
        problem = check_model_block(block)
        if problem:
            print(f"{where}: certificate FAILS: {problem}")
            return 1
    model, conf_used, digest, _, _, _ = _load_model_at(where, path, block)
    _log.info("re-derive the constraint functions from %s (derivation code, symclosure.order2.from_model)", path)
    system = system_from_model(model, conf_used)
    rest = {k: v for k, v in report.items() if k != "model"}
    result = check_second_order_report(rest, system.to_json())
    at = _at(conf_used)
    if not result.ok:
        print(f"{where}: certificate FAILS against the constraint functions of {path} at {at}: "
              f"{'; '.join(result.problems)}")
        return 1
    print(f"{where}: order-{report.get('order')} certificate verified: {report.get('verdict')}, against the "
          f"constraint functions re-derived from {path} at {at}")
    for item in result.checked:
        print(f"  checked: {item}")
    print("  note: the constraint functions come from the model through symclosure's derivation code "
          "(symclosure.order2.from_model), not from the independent verifier")
    if block is not None:
        _provenance(path, block, digest, model.name, "the constraint functions re-derived from")
    return 0


def _where(columns, values) -> str:
    return f"w0 = ({', '.join(columns)}) = ({', '.join(map(str, values))})"


def check_system(args) -> int:
    """Run ``symclosure check REPORT.json --system FILE.toml``: exit 0 when verified, 1 when it fails.

    ``args`` has ``certificate`` (the report) and ``system`` (the constraint
    file, or None: then only the functions written in the report are used),
    and optionally ``at`` (``NAME=VALUE`` strings, as for ``certify --at``).

    The configuration checked is always printed. A report made with
    ``certify FILE --at ...`` is about another configuration than the file's
    ``[at]``: without ``--at`` it is checked at the report's configuration,
    and the output says that it is not the file's ``[at]``; with ``--at`` the
    report must be about exactly that configuration.
    """
    from symclosure.verify.inputs import PlanarBodyFile, parse_assignments, read_system
    from symclosure.verify.order2 import check_second_order_report, system_functions

    where = args.certificate
    report = _read_report(where)
    if _kind(report) == "order 1":
        raise InputError(f"{where}: a first-order report (about a matrix); --system expects an order-2 report "
                         "about a constraint system: give --matrix FILE instead")
    model_line = None
    if isinstance(report, dict) and "model" in report:  # made from a hand model: its block, checked here
        from symclosure.verify.fields import check_model as check_model_block

        problem = check_model_block(report["model"])
        if problem:
            print(f"{where}: certificate FAILS: {problem}")
            return 1
        model_line = _model_line(report)
        report = {k: v for k, v in report.items() if k != "model"}
    rep_sys = report.get("system") if isinstance(report, dict) else None
    rep_at = rep_sys.get("at") if isinstance(rep_sys, dict) else None
    system, note = None, "no --system given: only the functions written in the report"
    columns = rep_sys.get("variables") if isinstance(rep_sys, dict) else None
    shown = rep_at
    derivation = None
    if args.system:
        assignments = getattr(args, "at", None) or []
        sf = _read(read_system, args.system)
        if isinstance(sf, PlanarBodyFile):
            system, note = _planar_body(args.system, assignments, rep_at)
            derivation = (f"{args.system} is a [planar_body] file: its constraint functions come from the derivation "
                          "code (symclosure.order2.curvature), not from the independent verifier")
        elif assignments:
            values = _read(parse_assignments, assignments, sf.variables)
            system = _read(system_functions, sf, [values.get(v, x) for v, x in zip(sf.variables, sf.at)])
            note = f"the --at configuration of {args.system}"
        else:
            system = _read(system_functions, sf)
            note = f"the [at] of {args.system}"
            file_at = system["at"]
            if isinstance(rep_at, list) and len(rep_at) == len(file_at) and rep_at != file_at:
                try:  # a report made with certify --at: check it at its own configuration
                    moved = system_functions(sf, rep_at)
                except ValueError as exc:
                    print(f"{where}: certificate FAILS: system.at is not a configuration ({exc})")
                    return 1
                if moved["at"] != file_at:
                    note = (f"NOT the [at] of {args.system}, which is ({', '.join(file_at)}): the report was made "
                            f"with --at")
                    system = moved
        columns, shown = system["variables"], system["at"]
    result = check_second_order_report(report, system)
    if result.ok:
        print(f"{where}: order-{report.get('order')} certificate verified: {report.get('verdict')} "
              f"at {_where(columns, shown)}")
        print(f"  configuration: {note}")
        if model_line:
            print(model_line)
            print("  note: that these functions are the model's is not checked here: give --model FILE.toml (it "
                  "re-derives them with the derivation code)")
        if derivation:
            print(f"  note: {derivation}")
        for line in result.checked:
            print(f"  checked: {line}")
        return 0
    print(f"{where}: certificate FAILS: {'; '.join(result.problems)}")
    if isinstance(columns, list) and isinstance(shown, list):
        print(f"  configuration: {_where(map(str, columns), shown)} ({note})")
    if derivation:
        print(f"  note: {derivation}")
    return 1


def _planar_body(path, assignments, rep_at):
    """The functions of a [planar_body] file, built by the derivation code (the verifier has no curvature)."""
    import sympy

    from symclosure.order2.second_order import system_at
    from symclosure.order2.systemfile import load_system

    if assignments:
        return system_at(path, assignments).to_json(), f"the --at configuration of {path}"
    s = load_system(path)
    file_at = [sympy.sstr(x) for x in s.at]
    if isinstance(rep_at, list) and len(rep_at) == s.g and rep_at != file_at:
        try:
            return s.moved(rep_at).to_json(), (f"NOT the [at] of {path}, which is ({', '.join(file_at)}): the report "
                                               "was made with --at")
        except InputError:
            pass  # not a configuration: the checker says what is wrong with it
    return s.to_json(), f"the [at] of {path}"
