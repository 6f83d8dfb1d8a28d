"""symclosure.sweep: verdicts per point, digests, workers, resume, a dying worker, Dask (issue 13, items 1, 2, 5)."""

import hashlib
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

import symclosure
from symclosure.errors import InputError

DATA = Path(__file__).parent / "data"
MODEL = DATA / "fig3d_width.toml"
ROOT = Path(__file__).resolve().parents[2]
FOLLOW = ["x_1=u_x-width/2", "x_2=u_x+width/2"]  # the jaws follow the box
AXIS = "u_x=-1/10..1/10:5"


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The 5-point sweep in this process (1 worker), with its reports."""
    reports = tmp_path_factory.mktemp("ref") / "r.jsonl"
    df = symclosure.sweep(MODEL, [AXIS], at=FOLLOW, workers=1, reports=reports)
    return df, reports.read_text().splitlines()


def test_verdicts_order_two_and_digests(reference):
    df, lines = reference
    assert list(df["u_x"]) == ["-1/10", "-1/20", "0", "1/20", "1/10"]
    assert list(df["status"]) == ["not-form-closed"] * 2 + ["form-closed"] + ["not-form-closed"] * 2
    assert list(df["order"]) == [1, 1, 2, 1, 1]  # eq. 47: undetermined at order 1, form-closed at order 2 (§V)
    assert df.loc[2, "margin"] == "0" and df.loc[2, "path"] == "rational"
    assert df.loc[0, "path"] == "algebraic"
    for row in df.itertuples():  # the signed margin (when the margin module gives one): < 0 exactly when not closed
        if not pd.isna(row.margin):
            assert (row.margin_float < 0) == (row.status == "not-form-closed"), row
    assert len(lines) == 5
    for row, line in zip(df.itertuples(), lines):
        rec = json.loads(line)
        text = json.dumps(rec["report"], sort_keys=True, separators=(",", ":"), ensure_ascii=True)
        assert rec["index"] == row.index and rec["digest"] == row.digest == hashlib.sha256(text.encode()).hexdigest()
        assert rec["report"]["status"] == row.status
    centre = json.loads(lines[2])["report"]
    assert centre["first_order"]["verdict"] == "undetermined" and centre["second_order"]["verdict"] == "form-closed"
    assert centre["at"] == {"u_x": "0", "x_1": "-1", "x_2": "1"}
    assert centre["model"] == {"file": "fig3d_width.toml", "name": "Fig. 3d with a box of width 'width'",
                               "sha256": hashlib.sha256(MODEL.read_bytes()).hexdigest()}


def test_unreachable_points_are_infeasible_with_the_reason():
    df = symclosure.sweep(MODEL, ["u_x=-1/10..1/10:3"], order=1)  # the jaws stay at -1 and 1
    assert list(df["status"]) == ["infeasible", "undetermined", "infeasible"]
    assert df.loc[0, "reason"] == "contact left penetrates the object at this configuration: gap = -1/10 (~-0.1); " \
                                  "expected exactly 0"
    assert "does not touch" in df.loc[2, "reason"] and pd.isna(df.loc[0, "order"])


def test_a_parameter_axis_rederives_the_model():
    df = symclosure.sweep(MODEL, ["width=2..3:2", "u_x=0..1/10:2"], at=FOLLOW, order=1)
    assert list(df["width"]) == ["2", "2", "3", "3"] and list(df["u_x"]) == ["0", "1/10", "0", "1/10"]
    assert list(df["status"]) == ["undetermined", "not-form-closed", "undetermined", "not-form-closed"]
    assert df.loc[0, "digest"] != df.loc[2, "digest"]  # another box: another report


def test_two_workers_give_the_identical_table(reference):
    df2 = symclosure.sweep(MODEL, [AXIS], at=FOLLOW, workers=2)
    pd.testing.assert_frame_equal(df2, reference[0])


def test_the_package_and_the_facade_are_the_same_function():
    import symclosure.sweep as package
    from symclosure.sweep import grid

    assert symclosure.sweep is package and callable(package) and package.grid is grid
    assert list(symclosure.sweep(ROOT / "derivations" / "fig3c.toml", ["x_1=0..1:2"])["status"]) == ["form-closed"] * 2


@pytest.mark.parametrize("kw, message", [
    ({"grid": ["v=0..1:2"]}, "fig3d_width.toml: --vary v=0..1:2: 'v' is neither a coordinate nor a parameter of "
                             "the model; expected one of psi_x, psi_y, psi_z, x_1, x_2, u_x, u_y, u_z, width"),
    ({"grid": [AXIS], "parameters": {"depth": "1"}}, "--param depth: unknown parameter; the model's parameters are "
                                                     "width"),
    ({"grid": [AXIS], "at": ["u_x=0"]}, "u_x is also fixed by --at"),
    ({"grid": [AXIS], "at": ["q=0"]}, "--at q: unknown coordinate"),
    ({"grid": [AXIS], "at": ["x_1=u_x-"]}, "--at x_1: "),
    ({"grid": [AXIS], "at": ["x_1=30 degs"]}, "--at x_1: "),
    ({"grid": ["u_x=0..1deg:2"]}, "u_x is not an angle; its bounds take no unit"),
    ({"grid": [AXIS], "order": 3}, "--order 3: expected 1 or 2"),
    ({"grid": [AXIS], "workers": 0}, "--workers 0: expected a whole number from 1 to 256"),
])
def test_bad_sweeps_are_refused_before_any_work(kw, message):
    with pytest.raises(InputError) as e:
        symclosure.sweep(MODEL, **kw)
    assert message in str(e.value) and "\n" not in str(e.value)


def test_an_angle_axis_needs_its_unit():
    with pytest.raises(InputError, match=r"theta_1_1 is an angle; give the unit, e.g. theta_1_1=0..1deg:2 or "
                                         r"theta_1_1=tan_half:0..1:2"):
        symclosure.sweep(ROOT / "derivations" / "sarah_like.toml", ["theta_1_1=0..1:2"])


def test_a_resume_directory_of_another_sweep_is_refused(tmp_path):
    symclosure.sweep(MODEL, ["u_x=0..1/10:2"], order=1, resume=tmp_path)
    with pytest.raises(InputError, match=r"--resume .*: the directory holds another sweep \(its grid differs"):
        symclosure.sweep(MODEL, ["u_x=0..1/10:3"], order=1, resume=tmp_path)


def test_a_worker_that_dies_is_replaced_and_its_points_rerun(reference, tmp_path, monkeypatch):
    import symclosure.sweep.point as point

    marker = tmp_path / "died"
    real = point.evaluate_point

    def dying(spec, i):
        if i == 1 and not marker.exists():
            marker.write_text("x")
            os._exit(1)  # the worker process dies mid-chunk
        return real(spec, i)

    monkeypatch.setattr(point, "evaluate_point", dying)  # inherited by the forked workers
    df = symclosure.sweep(MODEL, [AXIS], at=FOLLOW, workers=2)
    assert marker.exists()
    pd.testing.assert_frame_equal(df, reference[0])


def test_a_worker_that_always_dies_is_worker_lost_and_keeps_the_chunks(tmp_path, monkeypatch):
    """Point 1 kills its worker every time: WorkerLost after SWEEP_RETRIES, exit 75 on the command line.

    Only chunks running beside it are counted (at most one other, with 2 workers); the queued ones are not."""
    import symclosure.sweep.point as point
    from symclosure.cli import main
    from symclosure.errors import WorkerLost

    real = point.evaluate_point

    def dying(spec, i):
        if i == 1:
            os._exit(1)
        return real(spec, i)

    monkeypatch.setattr(point, "evaluate_point", dying)  # inherited by the forked workers
    with pytest.raises(WorkerLost, match=r"sweep: a worker died 4 times while running points (\d\.\.\d, )?1\.\.1(, \d\.\.\d)? "
                                         r"\(out of memory\?\); the finished chunks are kept") as e:
        symclosure.sweep(MODEL, [AXIS], at=FOLLOW, workers=2, resume=tmp_path / "a")
    assert "\n" not in str(e.value)
    assert main(["sweep", str(MODEL), "--vary", AXIS, "--at", FOLLOW[0], "--at", FOLLOW[1], "--workers", "2",
                 "--resume", str(tmp_path / "b")]) == 75


def _cli(*args):
    return [sys.executable, "-c", "import sys; from symclosure.cli import main; sys.exit(main(sys.argv[1:]))", *args]


def test_a_killed_sweep_resumes_and_keeps_its_chunks(reference, tmp_path):
    d = tmp_path / "chunks"
    out = tmp_path / "t.parquet"
    args = _cli("sweep", str(MODEL), "--vary", AXIS, "--at", FOLLOW[0], "--at", FOLLOW[1], "--workers", "1",
                "--resume", str(d), "-o", str(out))
    proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    deadline = time.monotonic() + 300
    while time.monotonic() < deadline and len(list(d.glob("chunk-*.json"))) < 2 and proc.poll() is None:
        time.sleep(0.05)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    kept = {p.name: p.stat().st_ino for p in d.glob("chunk-*.json")}
    assert len(kept) >= 2 and not out.exists()
    r = subprocess.run(args, capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    assert {p.name: p.stat().st_ino for p in d.glob("chunk-*.json") if p.name in kept} == kept  # not rewritten
    assert "5 points" in r.stdout
    pd.testing.assert_frame_equal(pd.read_parquet(out), reference[0].reset_index(drop=True), check_dtype=False)


def test_dask_local_cluster_with_two_workers(reference):
    pytest.importorskip("distributed")
    df = symclosure.sweep(MODEL, [AXIS], at=FOLLOW, dask="local:2")
    pd.testing.assert_frame_equal(df, reference[0])


def test_an_unreachable_dask_scheduler_is_one_line():
    t = time.monotonic()
    with pytest.raises(InputError, match=r"--dask tcp://127.0.0.1:9: cannot reach a Dask scheduler within 5 s"):
        symclosure.sweep(MODEL, [AXIS], at=FOLLOW, dask="tcp://127.0.0.1:9")
    assert time.monotonic() - t < 120  # generous: the machine is shared; the timeout itself is 5 s


def test_dask_reruns_the_chunks_of_a_worker_that_dies(reference, tmp_path):
    distributed = pytest.importorskip("distributed")
    import threading

    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0")
    client = distributed.Client(cluster)
    killed = []

    def kill_one_worker():
        deadline = time.monotonic() + 300
        while time.monotonic() < deadline and not list(tmp_path.glob("chunk-*.json")):
            time.sleep(0.05)
        victim = sorted(client.scheduler_info()["workers"])[0]
        try:
            client.run(os._exit, 1, workers=[victim])  # the worker process dies; its nanny starts another
        except Exception:  # the connection to the dead worker breaks: that is the point
            pass
        killed.append(victim)

    t = threading.Thread(target=kill_one_worker)
    t.start()
    try:
        df = symclosure.sweep(MODEL, [AXIS], at=FOLLOW, dask=client, resume=tmp_path)
    finally:
        t.join()
        client.close()
        cluster.close()
    assert killed
    pd.testing.assert_frame_equal(df, reference[0])


def test_ctrl_c_stops_the_workers_and_keeps_the_chunks(tmp_path):
    d = tmp_path / "chunks"
    args = _cli("sweep", str(MODEL), "--vary", "u_x=-1/10..1/10:40", "--at", FOLLOW[0], "--at", FOLLOW[1],
                "--workers", "2", "--resume", str(d))
    proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True)
    deadline = time.monotonic() + 300
    while time.monotonic() < deadline and not list(d.glob("chunk-*.json")) and proc.poll() is None:
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGINT)  # as a terminal's Ctrl-C: the whole process group
    _out, err = proc.communicate(timeout=120)
    assert proc.returncode == 130 and err.decode().strip().splitlines()[-1] == "symclosure: interrupted"
    time.sleep(1)
    with pytest.raises(ProcessLookupError):  # no worker left behind
        os.killpg(proc.pid, 0)
    assert list(d.glob("chunk-*.json"))
