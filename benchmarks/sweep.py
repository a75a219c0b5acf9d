"""Benchmark: runs per second of a sweep of case IV over the 100 m track at 1.21 m/s.

The sweep is the issue's benchmark (issue 6): N points (default 1000) of case IV over the
built-in ``synthetic-100m`` stand-in track at 1.21 m/s, fs = 500 Hz, the whole track (about
88 s simulated per run), the strut parameters drawn from the ranges of the paper's Figures
13-15 (orifice diameter of valves 6/8 1-4 mm, nitrogen volume 0.3-1 L, precharge 5-7 MPa;
seeded), valve 9 alternately closed and open. Every run includes its metrics
(``Response.comfort()``), as a study computes them.

Scaling from 1 to 2 workers:

* local (default): each measurement in a fresh subprocess confined to w logical CPUs
  (``os.sched_setaffinity``, the first w this process may use; they may be hyper-threads of one
  core; the core's thread pool ``RAYON_NUM_THREADS=w``), with the local executor's default
  chunks in flight, so that every thread of the study, the core's and the Python-side
  metrics', shares those w CPUs; where the affinity cannot be set (not Linux) only the core's
  pool is capped and the figure says so;
* ``--dask``: a ``distributed.LocalCluster`` of w single-threaded worker processes on loopback
  (``RAYON_NUM_THREADS=1`` in each).

Usage::

    .venv/bin/python benchmarks/sweep.py               # 1000 points (a few minutes)
    .venv/bin/python benchmarks/sweep.py --points 100  # quicker
    .venv/bin/python benchmarks/sweep.py --points 100 --dask

Target (issue 6): at least 30 runs/s on 2 cores.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time


def study_points(n: int):
    import numpy as np

    rng = np.random.default_rng(0)
    return {
        "strut.orifice_diameter": list(rng.uniform(1e-3, 4e-3, n)),
        "strut.accumulator_volume": list(rng.uniform(0.3e-3, 1.0e-3, n)),
        "strut.accumulator_precharge": list(rng.uniform(5e6, 7e6, n)),
        "valve9": ["closed" if i % 2 == 0 else "open" for i in range(n)],
    }


def measure(n: int, jobs: int, cluster=None, fs: float = 500.0) -> dict:
    import tractor_ride as tr
    from tractor_ride import studies

    road = tr.road.track("synthetic-100m")
    t0, c0 = time.perf_counter(), time.process_time()
    res = studies.sweep(tr.default_params(), road, 1.21, vary=study_points(n), mode="list",
                        case="IV", jobs=jobs, cluster=cluster, fs=fs)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    t = res.table
    return {"points": n, "wall": wall, "runs_per_s": n / wall, "failed": int((t.status != "ok").sum()),
            "median_run_s": float(t.seconds.median()), "cpu": cpu}


def _child(args) -> None:
    print(json.dumps(measure(args.points, None, fs=args.fs)))


def local(n: int, workers: int, fs: float) -> dict:
    env = {**os.environ, "RAYON_NUM_THREADS": str(workers), "MPLBACKEND": "Agg"}
    cmd = [sys.executable, __file__, "--child", "--points", str(n), "--fs", str(fs)]
    if hasattr(os, "sched_getaffinity"):
        cpus = sorted(os.sched_getaffinity(0))[:workers]
        if len(cpus) < workers:
            raise SystemExit(f"{workers} workers asked, this process may use {len(cpus)} CPUs")
        cmd += ["--cpus", ",".join(map(str, cpus))]
    out = subprocess.run(cmd, env=env, check=True, capture_output=True, text=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def dask(n: int, workers: int, fs: float) -> dict:
    from distributed import LocalCluster

    os.environ["RAYON_NUM_THREADS"] = "1"  # inherited by the worker processes
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None, silence_logs=50) as cluster:
        measure(min(n, 4), 1, cluster=cluster.scheduler_address, fs=fs)  # warm the workers
        return measure(n, 1, cluster=cluster.scheduler_address, fs=fs)


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--points", type=int, default=1000, help="points of the sweep (default 1000)")
    ap.add_argument("--dask", action="store_true", help="1 vs 2 Dask worker processes")
    ap.add_argument("--fs", type=float, default=500.0, help="output sample rate [Hz]")
    ap.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    ap.add_argument("--cpus", default="", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.child:
        if args.cpus:  # before the core starts its threads
            os.sched_setaffinity(0, {int(c) for c in args.cpus.split(",")})
        return _child(args)
    run = dask if args.dask else local
    confined = hasattr(os, "sched_setaffinity")
    kind = "Dask worker processes" if args.dask else (
        "local (process confined to w CPUs)" if confined else "local (RAYON_NUM_THREADS = w only)")
    print(f"sweep benchmark: {args.points} points, case IV, synthetic-100m, 1.21 m/s, "
          f"fs {args.fs:g} Hz; {kind}; {os.cpu_count()} cores")
    results = {}
    for w in (1, 2):
        r = run(args.points, w, args.fs)
        results[w] = r
        busy = "" if args.dask else (f", {r['cpu']:.1f} s CPU = {r['cpu'] / r['wall']:.2f} cores busy, "
                                     f"{r['points'] / r['cpu']:.2f} runs per CPU-second")
        print(f"  {w} worker(s): {r['runs_per_s']:7.2f} runs/s  ({r['wall']:.1f} s wall{busy}, "
              f"median {r['median_run_s']:.3f} s/run, {r['failed']} failed)")
    s = results[2]["runs_per_s"] / results[1]["runs_per_s"]
    print(f"  scaling 1 -> 2 workers: x{s:.2f} (parallel efficiency {s / 2:.0%})")
    target = 30.0
    verdict = "meets" if results[2]["runs_per_s"] >= target else "below"
    print(f"  target >= {target:g} runs/s on 2 workers: {verdict}")
    try:
        print(f"  load average at the end: {os.getloadavg()[0]:.2f} (other processes share the cores "
              "when it exceeds the workers)")
    except OSError:
        pass


if __name__ == "__main__":
    main()
