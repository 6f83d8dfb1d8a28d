"""The cone C = {w : M w >= 0} in exact rational arithmetic, through cdd.gmp.

These are the exact solvers that decide when a float proposal cannot be
verified (see :mod:`symclosure.core.rational`): implicit equalities, a motion that is
strict off those equalities, strictly positive weights on them, and the double
description of a (reduced) cone. An H-representation row ``[b, a_1, ..., a_g]``
of cddlib means ``b + a.x >= 0``; the cone ``M w >= 0`` is the rows ``[0, m_i]``.

Only :mod:`cdd.gmp` (GMP rationals) is used: no float enters.
"""

from __future__ import annotations

import contextlib
import faulthandler
import os
import pickle
import signal
import sys
import tempfile
from dataclasses import dataclass
from fractions import Fraction

import cdd.gmp as cdd

from symclosure.exact.linalg import primitive, rank

__all__ = [
    "check_split",
    "cone_generators",
    "implicit_equalities",
    "positive_weights",
    "split",
    "strict_motion",
]

Vector = tuple[Fraction, ...]
_CRASHED = 70  # a child's exit status when it could not even report an exception
_ORPHANED = 71  # a child's exit status when its parent was already gone


@dataclass(frozen=True)
class LPSolution:
    """What the callers use of an optimal exact LP: values are Fractions."""

    obj_value: Fraction
    primal_solution: tuple[Fraction, ...]
    dual_solution: tuple[tuple[int, Fraction], ...]


def _solve_here(array, lin_set, objective, maximize, solver) -> LPSolution:
    mat = cdd.matrix_from_array(
        array,
        lin_set=set(lin_set),
        rep_type=cdd.RepType.INEQUALITY,
        obj_type=cdd.LPObjType.MAX if maximize else cdd.LPObjType.MIN,
        obj_func=objective,
    )
    lp = cdd.linprog_from_matrix(mat)
    cdd.linprog_solve(lp, solver=solver)
    if lp.status != cdd.LPStatusType.OPTIMAL:
        raise ArithmeticError(f"exact LP did not reach an optimum: {lp.status!r}")  # a bug, never a verdict
    return LPSolution(lp.obj_value, tuple(lp.primal_solution), tuple(lp.dual_solution))


def _child_setup(parent: int, capture: int) -> None:
    """In the forked child: die with the parent, stay quiet, leave signals to the parent."""
    if sys.platform.startswith("linux"):
        import ctypes  # only in the child: the certify path does not pay for it

        try:  # prctl(PR_SET_PDEATHSIG, SIGKILL): the kernel kills us when the parent dies
            ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL, 0, 0, 0)
        except (OSError, AttributeError):  # pragma: no cover - no prctl: getppid below still guards
            pass
    if os.getppid() != parent:  # the parent died before prctl took effect
        os._exit(_ORPHANED)
    # Ctrl-C reaches the whole process group: the parent handles it (and kills us);
    # SIGTERM and a closed pipe end the child at once, with no Python traceback.
    with contextlib.suppress(ValueError):  # ValueError: not the main thread (then Python handles none)
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        signal.signal(signal.SIGTERM, signal.SIG_DFL)
        signal.signal(signal.SIGPIPE, signal.SIG_DFL)
    faulthandler.disable()
    # cddlib's messages ("max number ... of pivots", "floating-point arithmetics error")
    # and glibc's crash reports go to the capture file, never to the user's terminal.
    os.environ["LIBC_FATAL_STDERR_"] = "1"
    os.dup2(capture, 1)
    os.dup2(capture, 2)


def _run_isolated(fn, *args) -> tuple[str, object]:
    """``fn(*args)`` in a forked child: ``("ok", value)``, ``("error", message)`` if it
    raised, or ``("crashed", what happened)`` if the child died.

    cddlib 0.94m's dual simplex can crash the process (a segmentation fault,
    seen on a 3 x 3 integer system with 16-digit entries), and a long exact LP
    in C cannot be interrupted: in a child, a crash never takes the caller down,
    and Ctrl-C (or SIGTERM, as :class:`~symclosure.errors.Terminated`) reaches
    the caller at once. The child is killed on every way out of this function
    and dies by itself if the caller does (``PR_SET_PDEATHSIG``); its output is
    captured, never shown. Without ``fork`` (Windows), ``fn`` runs here.
    """
    if not hasattr(os, "fork"):  # pragma: no cover - Windows
        try:
            return "ok", fn(*args)
        except Exception as exc:  # noqa: BLE001 - reported like the child's
            return "error", f"{type(exc).__name__}: {exc}"
    parent = os.getpid()
    with tempfile.TemporaryFile() as capture:
        read, write = os.pipe()
        pid = os.fork()
        if pid == 0:  # the child: never returns into the caller's code
            code = _CRASHED
            try:
                os.close(read)
                _child_setup(parent, capture.fileno())
                try:
                    payload = pickle.dumps(("ok", fn(*args)))
                except Exception as exc:  # noqa: BLE001 - reported to the parent
                    payload = pickle.dumps(("error", f"{type(exc).__name__}: {exc}"))
                view = memoryview(payload)
                while view:
                    view = view[os.write(write, view):]
                code = 0
            finally:
                os._exit(code)
        reaped = False
        try:
            os.close(write)
            chunks = []
            while chunk := os.read(read, 1 << 16):  # Ctrl-C interrupts this read at once
                chunks.append(chunk)
            _, status = os.waitpid(pid, 0)
            reaped = True
        finally:
            os.close(read)
            if not reaped:  # interrupted, terminated, or any other way out: no child outlives us
                with contextlib.suppress(ProcessLookupError):
                    os.kill(pid, signal.SIGKILL)
                with contextlib.suppress(ChildProcessError):
                    os.waitpid(pid, 0)
        data = b"".join(chunks)
        if not os.WIFEXITED(status) or os.WEXITSTATUS(status) != 0 or not data:
            capture.seek(0)
            said = capture.read(4000).decode("utf-8", "replace").strip()
            return "crashed", f"the child process {_how(status)}" + (f"; it said: {said}" if said else "")
    return pickle.loads(data)


def _how(status: int) -> str:
    if os.WIFSIGNALED(status):
        return f"was killed by signal {os.WTERMSIG(status)}"
    return f"exited with status {os.WEXITSTATUS(status)}"


def _solve(array, lin_set=(), objective=None, maximize=True, accept=None):
    """Solve an exact LP with cddlib, isolated in a child process, and return ``accept(solution)``.

    cddlib is a proposer too: ``accept`` turns its solution into what the caller
    uses and checks that exactly, returning None when it does not hold. The dual
    simplex goes first; if it crashes or its answer fails the check, the
    criss-cross method (slower) is tried. If both fail, ArithmeticError: a
    bug, never a verdict.
    """
    args = (array, lin_set, objective, maximize)
    said = []
    for solver in (cdd.LPSolverType.DUAL_SIMPLEX, cdd.LPSolverType.CRISS_CROSS):
        kind, value = _run_isolated(_solve_here, *args, solver)
        if kind == "ok":
            result = value if accept is None else accept(value)
            if result is not None:
                return result
            value = "its answer failed the exact check"
        said.append(f"{solver.name.lower().replace('_', ' ')}: {value}")
    raise ArithmeticError("cddlib's exact LP failed with both solvers (" + "; ".join(said) + ")")


def _products(rows, v) -> list[Fraction]:
    return [sum((a * b for a, b in zip(r, v)), Fraction(0)) for r in rows]


def _left_zero(rows, g: int, lam) -> bool:
    """``lambda^T M = 0``, exactly."""
    return all(sum((x * r[j] for x, r in zip(lam, rows) if x), Fraction(0)) == 0 for j in range(g))


def check_split(rows, g: int, E, weights, motion) -> bool:
    """Exactly: the weights prove every row of E an implicit equality and the motion proves no other is.

    ``weights`` >= 0 with support E and ``lambda^T M = 0`` (None iff E is
    empty); ``motion`` with ``M_E w = 0`` and ``M_i w > 0`` off E (None iff E
    is every row). These two facts determine E (eq. 36-38).

    >>> check_split([[1, -1, 0], [-1, 0, 1], [0, 1, -1], [1, 0, 0]], 3, {0, 1, 2}, (1, 1, 1, 0), (1, 1, 1))
    True
    >>> check_split([[1, 0], [0, 1]], 2, set(), None, (1, -1))
    False
    """
    n = len(rows)
    if (weights is None) != (not E) or (motion is None) != (len(E) == n):
        return False
    if weights is not None:
        if len(weights) != n or any(x < 0 for x in weights) or {i for i, x in enumerate(weights) if x} != set(E):
            return False
        if not _left_zero(rows, g, weights):
            return False
    if motion is not None:
        if len(motion) != g:
            return False
        values = _products(rows, motion)
        if any(v != 0 if i in E else v <= 0 for i, v in enumerate(values)):
            return False
    return True


def split(rows, g: int) -> tuple[frozenset[int], Vector | None, Vector | None]:
    """The implicit equalities E, with weights and a motion that prove them: one exact LP.

    ``max sum t`` subject to ``m_i w >= t_i`` and ``0 <= t_i <= 1`` (w free).
    Because C is a cone, every optimum has ``t_i = 1`` off E and ``t_i = 0``
    on E, so the optimal ``w`` is strict off E; and every optimal dual has
    ``y_i >= 1`` on E and 0 elsewhere: ``y^T M = 0`` with support E.
    cddlib's answer is only a proposal: it is returned after :func:`check_split`
    has proved it exactly.

    Returns ``(E, weights, motion)``: weights None when E is empty, motion
    None when E is every row; both primitive integer vectors.

    >>> E, lam, w = split([[1, -1, 0], [-1, 0, 1], [0, 1, -1], [1, 0, 0]], 3)
    >>> sorted(E), lam, w
    ([0, 1, 2], (Fraction(1, 1), Fraction(1, 1), Fraction(1, 1), Fraction(0, 1)), (Fraction(1, 1), Fraction(1, 1), Fraction(1, 1)))
    """
    n = len(rows)
    array = []
    for i, r in enumerate(rows):  # m_i w - t_i >= 0
        array.append([0, *r, *(-int(k == i) for k in range(n))])
    for i in range(n):  # 1 - t_i >= 0 and t_i >= 0
        array.append([1, *([0] * g), *(-int(k == i) for k in range(n))])
        array.append([0, *([0] * g), *(int(k == i) for k in range(n))])

    def accept(lp):
        x = lp.primal_solution
        E = frozenset(i for i in range(n) if x[g + i] == 0)
        motion = primitive(x[:g]) if len(E) < n else None
        weights = None
        if E:
            y = dict((i, v) for i, v in lp.dual_solution if i < n)
            weights = primitive([y.get(i, Fraction(0)) for i in range(n)]) if y else None
            if weights is None or {i for i, v in enumerate(weights) if v > 0} != E:  # a degenerate dual
                try:
                    weights = positive_weights(rows, g, E)
                except ArithmeticError:  # E itself is wrong: try the other solver
                    return None
        return (E, weights, motion) if check_split(rows, g, E, weights, motion) else None

    return _solve(array, objective=[0] * (g + 1) + [1] * n, accept=accept)


def implicit_equalities(rows, g: int) -> frozenset[int]:
    """Rows that vanish on all of ``{w : M w >= 0}``, proved: the E of :func:`split`.

    cddlib's own ``implicit_linearity_rows`` is not used: it has returned wrong
    rows on near-degenerate systems. Here E comes with weights and a motion
    that :func:`check_split` has verified exactly.

    >>> sorted(implicit_equalities([[1, -1, 0], [-1, 0, 1], [0, 1, -1]], 3))
    [0, 1, 2]
    >>> sorted(implicit_equalities([[1, 0], [0, 1]], 2))
    []
    """
    return split(rows, g)[0]


def strict_motion(rows, g: int, equalities=frozenset()) -> Vector:
    """A motion with ``m_i w = 0`` on ``equalities`` and ``m_i w > 0`` elsewhere, checked exactly.

    Solves ``max t`` subject to those equalities, ``m_i w >= t`` on the other
    rows, ``t <= 1`` and ``|w_j| <= 1``. ``equalities`` must be the implicit
    equalities; then the optimum is positive. Returns a primitive integer vector.

    >>> strict_motion([[1, -1], [0, 1]], 2)
    (Fraction(2, 1), Fraction(1, 1))
    """
    array, lin = [], []
    for i, r in enumerate(rows):
        if i in equalities:
            lin.append(len(array))
            array.append([0, *r, 0])
        else:
            array.append([0, *r, -1])  # m_i w - t >= 0
    array.append([1] + [0] * g + [-1])  # t <= 1
    for j in range(g):
        e = [0] * g
        e[j] = 1
        array.append([1, *[-x for x in e], 0])  # 1 - w_j >= 0
        array.append([1, *e, 0])  # 1 + w_j >= 0

    def accept(lp):
        if not lp.obj_value > 0:
            raise ArithmeticError("no strict motion: the given equalities are not the implicit ones")
        w = primitive(lp.primal_solution[:g])
        values = _products(rows, w)
        return w if all(v == 0 if i in equalities else v > 0 for i, v in enumerate(values)) else None

    return _solve(array, lin, objective=[0] * (g + 1) + [1], accept=accept)


def positive_weights(rows, g: int, support) -> Vector:
    """Weights ``lambda_i >= 1`` on ``support`` (0 elsewhere) with ``lambda^T M = 0``, checked exactly.

    Such weights exist exactly when every row of ``support`` is an implicit
    equality; returned as a primitive integer vector over all rows.

    >>> positive_weights([[1], [-1], [3]], 1, [0, 1])
    (Fraction(1, 1), Fraction(1, 1), Fraction(0, 1))
    """
    support = sorted(support)
    k = len(support)
    array, lin = [], []
    for j in range(g):  # sum_i lambda_i m_ij = 0
        lin.append(len(array))
        array.append([0, *[rows[i][j] for i in support]])
    for a in range(k):  # lambda_a - 1 >= 0
        e = [0] * k
        e[a] = 1
        array.append([-1, *e])

    def accept(lp):
        lam = dict(zip(support, lp.primal_solution))
        weights = primitive([lam.get(i, Fraction(0)) for i in range(len(rows))])
        ok = all((x > 0) == (i in lam) for i, x in enumerate(weights)) and _left_zero(rows, g, weights)
        return weights if ok else None

    return _solve(array, lin, objective=[0] + [1] * k, maximize=False, accept=accept)


def _generators_here(rows):
    mat = cdd.matrix_from_array([[0, *r] for r in rows], rep_type=cdd.RepType.INEQUALITY)
    gen = cdd.copy_generators(cdd.polyhedron_from_matrix(mat))
    return [tuple(row) for row in gen.array], set(gen.lin_set)


def cone_generators(rows, g: int) -> tuple[list[Vector], list[Vector]]:
    """Double description of ``{c : R c >= 0}``: (lineality basis, extreme rays).

    Meant for the reduced free cone of an undetermined grasp only; on a
    full-dimensional cone with many rows, the number of rays explodes.
    cddlib runs in a child process; each vector it returns is checked exactly
    (lineality: ``R l = 0``, independent; ray: ``R r >= 0`` with tight rows of
    rank ``g - dim L - 1``, so extreme). That the list is complete rests on cddlib.

    >>> cone_generators([[1, 0], [0, 1]], 2)
    ([], [(Fraction(1, 1), Fraction(0, 1)), (Fraction(0, 1), Fraction(1, 1))])
    """
    kind, value = _run_isolated(_generators_here, [list(r) for r in rows])
    if kind != "ok":
        raise ArithmeticError(f"cddlib's double description failed: {value}")
    array, lin_set = value
    lineality, rays = [], []
    for i, row in enumerate(array):
        if row[0] != 0:  # the vertex at the origin
            continue
        (lineality if i in lin_set else rays).append(primitive(row[1:]))
    if any(any(_products(rows, v)) for v in lineality) or rank(lineality, g) != len(lineality):
        raise ArithmeticError("cddlib's lineality vectors are not independent vectors of the lineality space")
    for r in rays:
        values = _products(rows, r)
        tight = [row for row, v in zip(rows, values) if v == 0]
        if not any(r) or any(v < 0 for v in values) or rank(tight, g) != g - len(lineality) - 1:
            raise ArithmeticError("cddlib returned a vector that is not an extreme ray of the cone")
    return lineality, sorted(rays, reverse=True)
