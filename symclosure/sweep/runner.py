"""Runners: the chunks of a sweep on a local process pool or a Dask cluster, in any order.

Each chunk is a range of grid indices evaluated by :func:`run_chunk` in a
worker; the result comes back to this process, which writes it atomically
(:class:`~symclosure.sweep.store.ChunkStore`) and keeps only the table rows.
Results do not depend on the workers or their order: a point's row and report
are functions of the point alone, and the table is sorted by grid index.

* local (default): :class:`concurrent.futures.ProcessPoolExecutor`; a worker
  that dies breaks the pool, which is started again and the unfinished chunks
  re-run (each at most :data:`~symclosure.limits.SWEEP_RETRIES` times);
* ``dask="tcp://host:8786"``: a :class:`distributed.Client` on that scheduler;
  Dask re-runs the tasks of a worker that dies (``retries``);
* ``dask="local:N"``: a :class:`distributed.LocalCluster` of N one-thread workers.
"""

from __future__ import annotations

import json
import multiprocessing
import os
import re
import signal
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool

from symclosure.errors import InputError, WorkerLost
from symclosure.limits import DASK_CONNECT_TIMEOUT as CONNECT_TIMEOUT
from symclosure.limits import SWEEP_RETRIES as RETRIES

__all__ = ["connect_dask", "run_chunk", "run_chunks"]



def run_chunk(spec, k: int, points: range) -> tuple[int, list, str]:
    """Evaluate the points of chunk ``k``: its rows and its reports (JSON lines)."""
    from symclosure.sweep.point import evaluate_point

    rows, lines = [], []
    for i in points:
        row, report = evaluate_point(spec, i)
        rows.append(row)
        lines.append(json.dumps({"index": i, "digest": row["digest"], "report": report}, sort_keys=True,
                                separators=(",", ":"), ensure_ascii=True) + "\n")
    return k, rows, "".join(lines)


def _worker_init() -> None:
    """In a pool worker: Ctrl-C is the parent's to handle (it stops the workers); SIGTERM ends quietly."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)


def _context():
    try:  # fork: the workers inherit the derived model (no import, no derivation)
        return multiprocessing.get_context("fork")
    except ValueError:  # pragma: no cover - not POSIX
        return multiprocessing.get_context("spawn")


def run_chunks(spec, store, todo: list[int], *, workers: int = 1, dask=None, on_done=None) -> None:
    """Run the chunks ``todo`` and write each to ``store`` as it finishes (``on_done(points)`` after each)."""
    if dask is not None:
        return _run_dask(spec, store, todo, dask, on_done)
    if workers <= 1:
        for k in todo:
            _, rows, reports = run_chunk(spec, k, store.chunk_range(k))
            store.write(k, rows, reports)
            if on_done:
                on_done(len(rows))
        return None
    tries = {k: 0 for k in todo}
    left = list(todo)
    while left:
        pool = ProcessPoolExecutor(max_workers=workers, mp_context=_context(), initializer=_worker_init)
        queue, inflight, broken = list(left), {}, set()  # at most `workers` in flight: those are the ones running
        try:
            while queue or inflight:
                while queue and len(inflight) < workers:
                    k = queue.pop(0)
                    inflight[pool.submit(run_chunk, spec, k, store.chunk_range(k))] = k
                finished, _ = wait(inflight, return_when=FIRST_COMPLETED)
                for f in finished:
                    k = inflight.pop(f)
                    try:
                        _, rows, reports = f.result()
                    except BrokenProcessPool:
                        broken.add(k)
                        continue
                    store.write(k, rows, reports)
                    left.remove(k)
                    if on_done:
                        on_done(len(rows))
                if broken:
                    break
        except BrokenProcessPool:  # the pool broke between two submissions
            pass
        except BaseException:  # Ctrl-C, SIGTERM, an error: stop the workers now, keep the written chunks
            for proc in list((getattr(pool, "_processes", None) or {}).values()):  # the stdlib keeps no public list
                proc.terminate()
            pool.shutdown(wait=False, cancel_futures=True)
            raise
        broken.update(inflight.values())  # a worker died: the chunks running beside it died with the pool
        pool.shutdown(wait=True, cancel_futures=True)
        for k in broken:  # only the chunks that were running: the pool cannot tell which one killed it
            tries[k] += 1
        lost = sorted(k for k in broken if tries[k] > RETRIES)
        if lost:
            where = ", ".join(f"{store.chunk_range(k).start}..{store.chunk_range(k).stop - 1}" for k in lost)
            raise WorkerLost(f"sweep: a worker died {RETRIES + 1} times while running points {where} (out of "
                             f"memory?); the finished chunks are kept")
    return None


_LOCAL = re.compile(r"^local:(\d+)$")


def connect_dask(address: str):
    """A :class:`distributed.Client` for ``--dask`` (an address, or ``local:N``); one line if unreachable."""
    try:
        from distributed import Client, LocalCluster
    except ImportError:  # pragma: no cover - a core dependency
        raise InputError("--dask: dask.distributed is not installed (pip install 'dask[distributed]')") from None
    m = _LOCAL.match(address.strip())
    if m:
        n = int(m.group(1))
        if not 1 <= n <= (os.cpu_count() or 1) * 8:
            raise InputError(f"--dask {address}: expected local:N with 1 <= N <= {(os.cpu_count() or 1) * 8}")
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=":0",
                               silence_logs=50)
        return Client(cluster), cluster
    if address.startswith("local"):
        raise InputError(f"--dask {address}: expected local:N (N workers) or a scheduler address such as "
                         f"tcp://127.0.0.1:8786")
    try:
        client = Client(address, timeout=f"{CONNECT_TIMEOUT}s")
    except (OSError, TimeoutError, ValueError) as exc:
        raise InputError(f"--dask {address}: cannot reach a Dask scheduler within {CONNECT_TIMEOUT} s "
                         f"({type(exc).__name__}); start one with 'dask scheduler' and 'dask worker ADDRESS'") from None
    return client, None


def _run_dask(spec, store, todo, client, on_done) -> None:
    from distributed import KilledWorker, as_completed

    futures = [client.submit(run_chunk, spec, k, store.chunk_range(k), pure=False, retries=RETRIES) for k in todo]
    try:
        for f in as_completed(futures):
            try:
                k, rows, reports = f.result()
            except KilledWorker as exc:  # the scheduler gave up after its allowed failures
                raise WorkerLost(f"sweep: Dask workers died running {exc.task!r} (out of memory?); the finished "
                                 f"chunks are kept") from None
            store.write(k, rows, reports)
            f.release()
            if on_done:
                on_done(len(rows))
    finally:
        for f in futures:
            f.cancel()
