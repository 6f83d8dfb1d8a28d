"""``symclosure check REPORT.json --matrix FILE | --system FILE``: re-verify a saved certificate.

The verdict is re-proved by :mod:`symclosure.verify`, which shares no code
with the solver, and every input (the report, the matrix file, the
constraint-system file) is read by the verifier's own readers
(:mod:`symclosure.verify.inputs`). One exception, said in the output: a
``[planar_body]`` system file's functions come from the derivation code
(:mod:`symclosure.order2.curvature`), which the verifier does not have.

Exit status: 0 verified, 1 the certificate fails, 2 unusable input (a wrong
kind of report for the option given, an unreadable file, a limit exceeded).
"""

from __future__ import annotations

from symclosure.errors import InputError

HELP = "re-verify a saved certificate (JSON from certify --json)"


def add_arguments(p) -> None:
    p.add_argument("certificate", help="the JSON report written by 'symclosure certify --json'")
    p.add_argument("--matrix", help="the matrix file the certificate is about")
    p.add_argument("--system", help="for an order-2 report: the constraint-system file it is about")


def _read(reader, *args):
    """Call one of the verifier's readers; its refusals (ValueError) become exit-2 input errors."""
    try:
        return reader(*args)
    except ValueError as exc:
        raise InputError(str(exc)) from None


def _kind(report) -> str:
    """'order 2' for a report about a constraint system, 'order 1' for one about a matrix, '' otherwise."""
    if isinstance(report, dict) and ("system" in report or "second_order" in report):
        return "order 2"
    if isinstance(report, dict) and ("certificate" in report or "answer" in report):
        return "order 1"
    return ""


def run(args) -> int:
    where = args.certificate
    if args.system is not None and args.matrix is not None:
        raise InputError(f"{where}: give either --matrix (a first-order report) or --system (an order-2 report), not both")
    if args.system is not None:  # an order-2 report about a constraint system
        return check_system(args)
    if args.matrix is None:
        raise InputError(f"{where}: give the matrix file (--matrix FILE) or the constraint system (--system FILE)")
    from symclosure.verify.inputs import read_json, read_matrix
    from symclosure.verify.rational import check_report

    report = _read(read_json, where, "a JSON report (from certify --json)")
    if _kind(report) == "order 2":
        raise InputError(f"{where}: an order-2 report (about a constraint system); --matrix expects a first-order "
                         "report about a matrix: give --system FILE.toml instead")
    src = _read(read_matrix, args.matrix)
    result = check_report([list(row) for row in src.rows], report)
    problems = list(result.problems)
    if result.ok:
        for key, names in (("columns", src.column_names), ("rows", src.row_names)):
            if names is not None and isinstance(report.get(key), list) and list(names) != report[key]:
                problems.append(f"the report's {key} names differ from those of {args.matrix}")
    if not problems:
        print(f"{where}: certificate verified against {args.matrix}: {report.get('verdict')}")
        for line in result.checked:
            print(f"  checked: {line}")
        return 0
    print(f"{where}: certificate FAILS against {args.matrix}: {'; '.join(problems)}")
    return 1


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
    from symclosure.verify.inputs import PlanarBodyFile, parse_assignments, read_json, read_system
    from symclosure.verify.order2 import check_second_order_report, system_functions

    where = args.certificate
    report = _read(read_json, where, "a JSON report (from certify --json)")
    if _kind(report) == "order 1":
        raise InputError(f"{where}: a first-order report (about a matrix); --system expects an order-2 report "
                         "about a constraint system: give --matrix FILE instead")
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
