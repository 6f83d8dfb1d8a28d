"""The ``symclosure`` command line: one module per subcommand.

``symclosure certify FILE`` prints the verdict with its certificate;
``symclosure check CERT.json --matrix FILE`` re-verifies a saved certificate;
``symclosure derive MODEL.toml -o OUT.tex`` writes its LaTeX derivation;
``symclosure audit CATALOGUE`` audits a hand catalogue against eq. 54;
``show``, ``forces`` and ``plot`` read hand models and constraint systems.

``-v`` (``--verbose``, before or after the command) logs the steps of long
commands to standard error with timestamps, through the :mod:`logging`
loggers under ``symclosure`` (``-vv``: debug detail too); without it nothing
more is printed.

Exit status: 0 whatever the verdict, 1 when a saved certificate fails its
check, 2 for bad input (a one-line message, never a traceback), 70 for an
internal error, 74 when the output cannot be written, 130 on Ctrl-C, 141 when
the reader of the output goes away (SIGPIPE), 143 on SIGTERM. Building the parser imports no solver: each subcommand
imports what it needs when it runs.
"""

from __future__ import annotations

import argparse
import importlib
import logging
import os
import signal
import sys
import threading

from symclosure import __version__
from symclosure.errors import CertificateError, SymclosureError, WorkerLost

__all__ = ["COMMANDS", "LOG_FORMAT", "build_parser", "main"]

#: the subcommands, each a module with ``HELP``, ``add_arguments(parser)`` and ``run(args)``
COMMANDS = ("certify", "check", "plot", "derive", "show", "forces", "audit", "audit-paper", "import-urdf", "sweep", "boundaries")


#: Format of the ``-v`` log records on standard error.
LOG_FORMAT = "%(asctime)s %(name)s %(levelname)s: %(message)s"


class _StderrHandler(logging.StreamHandler):
    """A handler that writes to the current ``sys.stderr`` (callers and tests may replace it)."""

    @property
    def stream(self):
        return sys.stderr

    @stream.setter
    def stream(self, value):
        pass


def _configure_logging(verbosity: int):
    """Send the ``symclosure`` loggers' records to stderr: INFO for ``-v``, DEBUG for ``-vv``; returns the undo."""
    if not verbosity:
        return lambda: None
    logger = logging.getLogger("symclosure")
    handler = _StderrHandler()
    handler.setFormatter(logging.Formatter(LOG_FORMAT))
    old_level = logger.level
    logger.addHandler(handler)
    logger.setLevel(logging.INFO if verbosity == 1 else logging.DEBUG)

    def undo():
        logger.removeHandler(handler)
        logger.setLevel(old_level)

    return undo


def _add_verbose(parser, default) -> None:
    parser.add_argument("-v", "--verbose", action="count", default=default,
                        help="log the steps to standard error with timestamps (repeat for more detail)")


class _Parser(argparse.ArgumentParser):
    """argparse, with usage errors on one line (exit status 2)."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message} (see '{self.prog} --help')\n")


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of every subcommand."""
    parser = _Parser(
        prog="symclosure",
        description="Exact, certified form-closure of grasps (Krut et al., IEEE T-RO 2010).",
    )
    parser.add_argument("--version", action="version", version=f"symclosure {__version__}")
    _add_verbose(parser, 0)
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name in COMMANDS:
        module = importlib.import_module(f"symclosure.cli.{name.replace('-', '_')}")
        p = sub.add_parser(name, help=module.HELP, description=module.HELP)
        module.add_arguments(p)
        _add_verbose(p, argparse.SUPPRESS)  # also after the command: symclosure certify FILE -v
        p.set_defaults(run=module.run)
    return parser


def main(argv=None) -> int:
    """Run the command line; returns the exit status.

    Ctrl-C ends any command with one line and status 130, SIGTERM with status
    143 (128 + the signal's number); any child process is killed on the way out
    and no partial output file is left.
    """
    from symclosure.errors import Terminated

    def terminate(signum, frame):
        raise Terminated()

    handlers = {}
    if threading.current_thread() is threading.main_thread():
        # Installed explicitly: a shell that starts a background job leaves SIGINT ignored.
        handlers = {signal.SIGINT: signal.signal(signal.SIGINT, signal.default_int_handler),
                    signal.SIGTERM: signal.signal(signal.SIGTERM, terminate)}
    undo_logging = lambda: None  # noqa: E731
    try:
        args = build_parser().parse_args(argv)
        undo_logging = _configure_logging(getattr(args, "verbose", 0))
        logging.getLogger(__name__).info("symclosure %s %s", __version__, args.command)
        status = args.run(args)
        sys.stdout.flush()  # a full disk or closed pipe is reported here, not at interpreter exit
        return status
    except CertificateError as exc:
        print(f"symclosure: INTERNAL ERROR: {exc}", file=sys.stderr)
        return 70
    except WorkerLost as exc:  # not bad input: a worker process keeps dying (memory); --resume goes on
        print(f"symclosure: error: {exc}", file=sys.stderr)
        return 75
    except SymclosureError as exc:
        print(f"symclosure: error: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # output piped into e.g. `head`: stop quietly, as a process killed by SIGPIPE
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 128 + signal.SIGPIPE
    except ArithmeticError as exc:  # both exact solvers failed their checks: a bug, never a verdict
        print(f"symclosure: INTERNAL ERROR: {type(exc).__name__}: {exc}", file=sys.stderr)
        return 70
    except OSError as exc:  # the system refused a write (e.g. a full disk: /dev/full)
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        where = exc.filename or "the output"
        print(f"symclosure: error: cannot write {where} ({exc.strerror or exc})", file=sys.stderr)
        return 74
    except KeyboardInterrupt as exc:  # Ctrl-C, or SIGTERM as Terminated
        print("symclosure: interrupted", file=sys.stderr)
        return 128 + (signal.SIGTERM if isinstance(exc, Terminated) else signal.SIGINT)
    except Exception as exc:  # anything else is a bug: one line, the traceback only with -vv
        logging.getLogger(__name__).debug("traceback of the internal error", exc_info=True)
        text = " ".join(f"{type(exc).__name__}: {exc}".split())
        if len(text) > 300:
            text = text[:300] + f"... ({len(text):,} characters)"
        print(f"symclosure: INTERNAL ERROR: {text} (a bug: please report it; -vv shows the traceback)",
              file=sys.stderr)
        return 70
    finally:
        undo_logging()
        for signum, previous in handlers.items():
            signal.signal(signum, previous if previous is not None else signal.SIG_DFL)
