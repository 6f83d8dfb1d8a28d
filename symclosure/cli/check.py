"""``symclosure check REPORT.json --matrix FILE | --system FILE``: re-verify a saved certificate.

The verdict is re-proved by :mod:`symclosure.verify`, which shares no code
with the solver.
"""

from __future__ import annotations


from symclosure.errors import InputError

HELP = "re-verify a saved certificate (JSON from certify --json)"


def add_arguments(p) -> None:
    p.add_argument("certificate", help="the JSON report written by 'symclosure certify --json'")
    p.add_argument("--matrix", help="the matrix file the certificate is about")
    p.add_argument("--system", help="for an order-2 report: the constraint-system file it is about")


def run(args) -> int:
    where = args.certificate
    if args.system is not None and args.matrix is not None:
        raise InputError(f"{where}: give either --matrix (a first-order report) or --system (an order-2 report), not both")
    if args.system is not None:  # an order-2 report about a constraint system
        return check_system(args)
    if args.matrix is None:
        raise InputError(f"{where}: give the matrix file (--matrix FILE) or the constraint system (--system FILE)")
    from symclosure.core.certificate import format_number, read_report
    from symclosure.core.matrixfile import read_matrix
    from symclosure.verify.rational import check_report

    report = read_report(where)
    src = read_matrix(args.matrix)
    result = check_report([[format_number(x) for x in row] for row in src.matrix], report)
    if result.ok:
        print(f"{where}: certificate verified against {args.matrix}: {report.get('verdict')}")
        for line in result.checked:
            print(f"  checked: {line}")
        return 0
    print(f"{where}: certificate FAILS against {args.matrix}: {'; '.join(result.problems)}")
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
    import sympy

    from symclosure.core.certificate import read_report
    from symclosure.order2.systemfile import load_system
    from symclosure.verify.order2 import check_second_order_report

    where = args.certificate
    report = read_report(where)
    rep_sys = report.get("system") if isinstance(report, dict) else None
    rep_at = rep_sys.get("at") if isinstance(rep_sys, dict) else None
    system, note = None, "no --system given: only the functions written in the report"
    columns = rep_sys.get("variables") if isinstance(rep_sys, dict) else None
    shown = rep_at
    if args.system:
        assignments = getattr(args, "at", None) or []
        if assignments:
            from symclosure.order2.second_order import system_at

            s = system_at(args.system, assignments)
            note = f"the --at configuration of {args.system}"
        else:
            s = load_system(args.system)
            note = f"the [at] of {args.system}"
            file_at = [sympy.sstr(x) for x in s.at]
            if isinstance(rep_at, list) and len(rep_at) == s.g and rep_at != file_at:
                try:  # a report made with certify --at: check it at its own configuration
                    moved = s.moved(rep_at)
                except InputError as exc:
                    print(f"{where}: certificate FAILS: system.at is not a configuration ({exc})")
                    return 1
                note = (f"NOT the [at] of {args.system}, which is ({', '.join(file_at)}): the report was made "
                        f"with --at")
                s = moved
        system = s.to_json()
        columns, shown = system["variables"], system["at"]
    result = check_second_order_report(report, system)
    if result.ok:
        print(f"{where}: order-{report.get('order')} certificate verified: {report.get('verdict')} "
              f"at {_where(columns, shown)}")
        print(f"  configuration: {note}")
        for line in result.checked:
            print(f"  checked: {line}")
        return 0
    print(f"{where}: certificate FAILS: {'; '.join(result.problems)}")
    if isinstance(columns, list) and isinstance(shown, list):
        print(f"  configuration: {_where(map(str, columns), shown)} ({note})")
    return 1
