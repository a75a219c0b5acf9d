"""What the outputs cost in a spatial run: the bound on a lean output path (docs/model.md
section 15, "What a run records").

Times ``tr.simulate(model="spatial")`` of case IV on a class C two-strip track (100 m, seed 1) at
2 m/s over the whole track (53 s), the minimum over ``--repeat`` runs, with every channel and the states at 500 Hz,
with the metric channels only (what a study records) at 500 Hz and at 50 Hz. The difference
between 500 Hz and 50 Hz is what evaluating nine outputs in ten costs: the most a lean output
path could save.

Usage: python benchmarks/spatial_outputs.py [--repeat 5]
"""

from __future__ import annotations

import argparse
import os
import time


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--repeat", type=int, default=5, help="runs per figure (the minimum is shown)")
    args = ap.parse_args(argv)
    os.environ.setdefault("RAYON_NUM_THREADS", "1")
    import tractor_ride as tr
    from tractor_ride.model import metric_channels

    road = tr.road.iso8608_two_track("C", length=100.0, seed=1)
    chans = metric_channels("IV", model="spatial")
    runs = {
        "every channel and the states, 500 Hz": dict(fs=500.0),
        "metric channels, no states, 500 Hz": dict(fs=500.0, channels=chans, states=False),
        "metric channels, no states, 50 Hz": dict(fs=50.0, channels=chans, states=False),
    }
    tr.simulate(None, road, 2.0, model="spatial", duration=3.0, fs=500.0)  # imports, first-run cost
    best = {}
    for name, kw in runs.items():
        times = []
        for _ in range(args.repeat):
            t0 = time.perf_counter()
            tr.simulate(None, road, 2.0, model="spatial", **kw)
            times.append(time.perf_counter() - t0)
        best[name] = min(times)
        print(f"{name:40s} {best[name]:.3f} s")
    a, b = best["metric channels, no states, 500 Hz"], best["metric channels, no states, 50 Hz"]
    print(f"output share of a study's run at 500 Hz (bound on a lean path): {(a - b) / a:.1%}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
