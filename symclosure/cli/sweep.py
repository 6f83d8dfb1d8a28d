"""``symclosure sweep MODEL --vary NAME=A..B:N ...``: the exact verdict over a grid (docs/sweeps.rst)."""

from __future__ import annotations

import io
import os
import time
from pathlib import Path

from symclosure.cli.options import add_at
from symclosure.errors import InputError

HELP = "certify a hand model at every point of an exact grid of configurations and design parameters"

_TABLES = (".parquet", ".csv")
_PICTURES = (".png", ".pdf", ".svg")


def add_arguments(p) -> None:
    p.add_argument("file", help="a hand model (.toml)")
    p.add_argument("--vary", action="append", default=[], metavar="NAME=A..B:N", required=True,
                   help="a coordinate or [parameters] name and N exact points from A to B (repeat for a map); "
                        "angles: theta=0..90deg:19 or theta=tan_half:0..1:11")
    p.add_argument("--param", action="append", default=[], metavar="NAME=VALUE",
                   help="override a [parameters] value of the model (exact)")
    add_at(p, "the fixed coordinates (a value may use the varied names and parameters, e.g. x_1=u_x-width/2)",
           "x_1=-1/2")
    p.add_argument("--order", type=int, choices=(1, 2), default=2,
                   help="2 (default): order 2 where order 1 is undetermined; 1: first order only")
    p.add_argument("--workers", type=int, default=None, metavar="N",
                   help=f"local worker processes (default: the number of CPUs, {os.cpu_count() or 1} here)")
    p.add_argument("--dask", default=None, metavar="ADDRESS",
                   help="run on a Dask scheduler (tcp://host:8786) or a LocalCluster (local:N)")
    p.add_argument("-o", "--output", default=None, metavar="OUT.parquet|OUT.csv", help="write the table")
    p.add_argument("--reports", default=None, metavar="OUT.jsonl",
                   help="write every point's full report, one JSON object a line, in grid order")
    p.add_argument("--plot", default=None, metavar="OUT.png|OUT.pdf|OUT.svg",
                   help="draw the verdicts (a strip with the margin in 1-D, a map in 2-D)")
    p.add_argument("--resume", default=None, metavar="DIR",
                   help="keep the finished chunks in DIR; run again with it to skip the points already done")
    p.add_argument("--no-reverify", dest="reverify", action="store_false",
                   help="with --resume: trust the kept chunks' rows after checking their form and digests, "
                        "without deriving M again and re-running the verifier (faster; only for chunks you made)")
    p.add_argument("--no-margin", dest="margin", action="store_false",
                   help="skip the certified margin (it costs about 40 %% of a point on irrational M)")
    p.add_argument("--method", choices=("auto", "exact"), default="auto",
                   help="auto: a float LP proposes, exact code verifies (default); exact: cdd.gmp LPs only")


def _out(path, kinds, option) -> Path | None:
    if path is None:
        return None
    p = Path(path)
    if p.suffix.lower() not in kinds:
        raise InputError(f"{option} {path}: expected a file ending in {' or '.join(kinds)}")
    parent = p.parent if str(p.parent) else Path(".")
    if not parent.is_dir():
        raise InputError(f"{option} {path}: the directory {parent} does not exist")
    return p


def run(args) -> int:
    from symclosure.sweep.driver import plan, run_plan

    out = _out(args.output, _TABLES, "-o")
    pic = _out(args.plot, _PICTURES, "--plot")
    rep = _out(args.reports, (".jsonl",), "--reports")
    if args.dask is not None and args.workers is not None:
        raise InputError("--workers and --dask: give one (Dask's workers are set where its cluster starts)")
    workers = args.workers if args.workers is not None else (os.cpu_count() or 1)
    if not 1 <= workers <= 256:
        raise InputError(f"--workers {workers}: expected a whole number from 1 to 256")
    spec, _model = plan(args.file, args.vary, parameters=args.param, at=args.at, order=args.order, method=args.method,
                        margin=args.margin)
    if pic is not None and len(spec.grid.axes) > 2:
        raise InputError(f"--plot {args.plot}: a picture shows 1 or 2 varied names, this sweep has "
                         f"{len(spec.grid.axes)}")
    start = time.monotonic()
    if not args.reverify and args.resume is None:
        raise InputError("--no-reverify applies to the chunks kept by --resume DIR; give --resume")
    df = run_plan(spec, _model, workers=workers, dask=args.dask, resume=args.resume, reports=rep, progress=True,
                  reverify=args.reverify)
    seconds = time.monotonic() - start
    outputs = {}
    if out is not None:
        if out.suffix.lower() == ".csv":
            outputs[out] = df.to_csv(index=False)
        else:
            buf = io.BytesIO()
            df.to_parquet(buf, index=False)
            outputs[out] = buf.getvalue()
    if pic is not None:
        from symclosure.sweep.picture import draw

        outputs[pic] = draw(df, spec, fmt=pic.suffix.lower()[1:], model=_model)
    if outputs:
        from symclosure.files import write_outputs

        write_outputs(outputs)
    counts = df["status"].value_counts()
    from symclosure.sweep.point import STATUSES

    parts = [f"{int(counts[s])} {s}" for s in STATUSES if s in counts]
    print(f"{args.file}: {len(df)} points ({', '.join(a.spec for a in spec.grid.axes)}) in {seconds:.1f} s: "
          + ", ".join(parts))
    for p in [out, rep, pic]:
        if p is not None:
            print(f"wrote {p}")
    if out is None and rep is None and pic is None:
        cols = [a.name for a in spec.grid.axes] + ["status", "order", "margin"]
        print(df[cols].to_string(index=False, max_rows=40))
    return 0
