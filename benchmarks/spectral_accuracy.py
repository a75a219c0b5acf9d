"""Accuracy map of the spectral ride metrics (``tr.spectral.ride_spectrum``, the equivalent
linearisation) against long time-domain runs.

For every point of the map: the spectral seat Wk RMS, chassis pitch RMS, front dynamic tyre
load RMS and strut deflection RMS (case IV) against the mean over ``--seeds`` ISO 8608 roads (the project's generator,
``tr.road.iso8608``, 0.05 m spacing) of ``tr.simulate`` with the default switches (LuGre seal
friction, quadratic orifices, stops, unilateral tyres), each over ``--duration`` seconds of its
stationary part (both axles on the road and 15 s settled; the Wk weighting applied to the whole
record first). Printed per point: the error of each metric in per cent, the time domain's
standard error of the mean in per cent (its own scatter), the validity flag and what raised
it (the largest probability of a stop strike or a tyre lift-off, the presliding index).

The subset (about 4 minutes on 2 cores; the time domain dominates):

* case IV, valve 9 closed and open, ISO 8608 classes A-E at 1, 2, 4 and 6 m/s (40 points);
* cases I-III, classes C and E at 2 and 4 m/s (12 points; no strut: the tyres and the
  geometry are the nonlinearities left);
* the corners of the Figure 13-15 ranges one at a time (accumulator volume 0.3 and 1 L,
  precharge 5 and 7 MPa, orifices of valves 6 and 8 1 and 4 mm; the others at the paper's
  conditions), valve 9 closed and open, class C and E at 1.21 m/s (24 points).

Usage: python benchmarks/spectral_accuracy.py [--seeds 6] [--duration 240] [--jobs 2] [--quick]
(``--quick``: a dozen points, as tests/test_spectral_equivalent.py checks). The closing
summary gives, over the points whose flag is clear, the largest |error| of the seat Wk RMS and
of the others, and over the flagged ones the same (the flag's check); and the largest front
tyre error where the tyre loads' own flag (``tyre_loads_valid``) is clear and where it is
raised.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time
import warnings
from concurrent.futures import ThreadPoolExecutor

import numpy as np

SEAL = "lugre"  # the seal's equivalent (--seal)
METRICS = ("seat_wk_rms", "chassis_acc_pitch_rms", "front_tyre_dynamic_load_rms",
           "strut_deflection_rms")
SHORT = {"seat_wk_rms": "seat Wk", "chassis_acc_pitch_rms": "pitch",
         "front_tyre_dynamic_load_rms": "front tyre", "strut_deflection_rms": "strut deflection"}


def corner_params(base, name: str, value: str):
    """The paper's conditions (6 MPa, 0.5 L, 2.4 mm) with one Figure 13-15 variable at a value."""
    cond = {"volume": "0.5 L", "precharge": "6 MPa", "orifice": "2.4 mm"}
    cond[name] = value
    vol, pre, d = cond["volume"], cond["precharge"], cond["orifice"]  # an area as a diameter
    return base.replace(**{"strut.accumulator_a_volume": vol, "strut.accumulator_b_volume": vol,
                           "strut.accumulator_a_precharge": pre,
                           "strut.accumulator_b_precharge": pre,
                           "strut.orifice_a_area": d, "strut.orifice_b_area": d})


def map_points(quick: bool = False) -> list[dict]:
    """The points of the map: label, params changes, case, class, speed, valve 9."""
    pts = []
    if quick:
        for cls, v, v9 in [("A", 2.0, "closed"), ("C", 2.0, "closed"), ("C", 2.0, "open"),
                           ("D", 4.0, "closed"), ("D", 4.0, "open"), ("E", 1.0, "closed"),
                           ("E", 6.0, "open"), ("B", 1.0, "open")]:
            pts.append(dict(label="IV", corner=None, case="IV", cls=cls, speed=v, valve9=v9))
        for c in ("I", "III"):
            pts.append(dict(label=c, corner=None, case=c, cls="D", speed=4.0, valve9="closed"))
        pts.append(dict(label="V 0.3 L", corner=("volume", "0.3 L"), case="IV", cls="C",
                        speed=1.21, valve9="open"))
        pts.append(dict(label="d 1 mm", corner=("orifice", "1 mm"), case="IV", cls="E",
                        speed=1.21, valve9="closed"))
        return pts
    for v9 in ("closed", "open"):
        for cls in "ABCDE":
            for v in (1.0, 2.0, 4.0, 6.0):
                pts.append(dict(label="IV", corner=None, case="IV", cls=cls, speed=v, valve9=v9))
    for c in ("I", "II", "III"):
        for cls in "CE":
            for v in (2.0, 4.0):
                pts.append(dict(label=c, corner=None, case=c, cls=cls, speed=v, valve9="closed"))
    corners = [("volume", "0.3 L"), ("volume", "1 L"), ("precharge", "5 MPa"),
               ("precharge", "7 MPa"), ("orifice", "1 mm"), ("orifice", "4 mm")]
    for name, value in corners:
        for v9 in ("closed", "open"):
            for cls in "CE":
                pts.append(dict(label=f"{name} {value}", corner=(name, value), case="IV",
                                cls=cls, speed=1.21, valve9=v9))
    return pts


def time_domain_run(params, pt, seed: int, duration: float) -> dict:
    """One seed's metrics over the stationary part of a run."""
    import tractor_ride as tr
    from tractor_ride import comfort

    v = pt["speed"]
    wb = params["chassis.front_axle_distance"] + params["chassis.rear_axle_distance"]
    settle = (2.0 + wb) / v + 15.0
    length = math.ceil(v * (settle + duration) + 2.0)
    road = tr.road.iso8608(pt["cls"], length=length, dx=0.05, seed=seed)
    strut = pt["case"] == "IV"  # (cases I-III have no strut)
    chans = ["seat_acc_z", "chassis_acc_pitch", "front_tyre_dynamic_load"] + (
        ["strut_deflection"] if strut else [])
    res = tr.simulate(params, road, v, case=pt["case"], valve9=pt["valve9"], channels=chans,
                      states=False)
    sel = (res.time >= settle) & (res.time < (2.0 + length) / v)
    seat = comfort.weight(res["seat_acc_z"], res.fs, "Wk")[sel]
    return {"seat_wk_rms": math.sqrt(float(np.mean(seat ** 2))),
            "chassis_acc_pitch_rms": float(np.std(res["chassis_acc_pitch"][sel])),
            "front_tyre_dynamic_load_rms": float(np.std(res["front_tyre_dynamic_load"][sel])),
            "strut_deflection_rms": (float(np.std(res["strut_deflection"][sel])) if strut
                                     else math.nan)}


def evaluate(pts, seeds: int, duration: float, jobs: int) -> list[dict]:
    """Spectral and time-domain metrics of every point (the runs in ``jobs`` threads: the core
    releases the GIL)."""
    import tractor_ride as tr
    from tractor_ride.spectral import ride_spectrum

    base = tr.default_params()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        sets = [corner_params(base, *p["corner"]) if p["corner"] else base for p in pts]
    tasks = [(i, s) for i in range(len(pts)) for s in range(seeds)]
    with ThreadPoolExecutor(jobs) as pool:
        runs = list(pool.map(lambda t: time_domain_run(sets[t[0]], pts[t[0]], t[1], duration),
                             tasks))
    out = []
    for i, pt in enumerate(pts):
        mine = [r for (j, _), r in zip(tasks, runs) if j == i]
        t0 = time.perf_counter()
        s = ride_spectrum(sets[i], pt["cls"], pt["speed"], case=pt["case"], valve9=pt["valve9"],
                          seal=SEAL)
        dt = time.perf_counter() - t0
        row = dict(pt, spectral_time=dt, valid=s.valid, tyres_valid=s.tyre_loads_valid)
        eq = s.equivalent
        row["p_max"] = max(eq.probabilities.values()) if eq.probabilities else 0.0
        row["presliding"] = eq.presliding
        row["friction_ratio"] = eq.friction_ratio
        row["iterations"] = eq.iterations
        row["gas"] = eq.gas_stiffness_ratio
        for m in METRICS:
            x = np.array([r[m] for r in mine])
            row[m] = s.metrics.get(m, math.nan) / x.mean() - 1.0
            row[f"{m}_se"] = x.std(ddof=1) / math.sqrt(len(x)) / x.mean()
        out.append(row)
    return out


def table(rows) -> str:
    """The map as a Markdown table (errors and standard errors in per cent)."""
    head = ("| set-up | class | v [m/s] | valve 9 | seat Wk [%] | pitch [%] | front tyre [%] | "
            "strut deflection [%] | P max [-] | presliding [-] | valid | friction ratio [-] | "
            "tyres valid |")
    lines = [head, "|" + "---|" * 13]
    for r in rows:
        cells = [f"{100 * r[m]:+.1f} ({100 * r[m + '_se']:.1f})" if math.isfinite(r[m]) else "-"
                 for m in METRICS]
        lines.append(f"| {r['label']} | {r['cls']} | {r['speed']:g} | {r['valve9']} | "
                     + " | ".join(cells)
                     + f" | {r['p_max']:.1e} | {r['presliding']:.3f} | "
                       f"{'yes' if r['valid'] else '**no**'} | {r['friction_ratio']:.2f} | "
                       f"{'yes' if r['tyres_valid'] else '**no**'} |")
    return "\n".join(lines)


def summary(rows) -> str:
    lines = []
    for flag in (True, False):
        sel = [r for r in rows if r["valid"] == flag]
        if not sel:
            continue
        worst = {m: max((abs(r[m]) for r in sel if math.isfinite(r[m])), default=math.nan)
                 for m in METRICS}
        lines.append(f"flag {'clear' if flag else 'raised'} ({len(sel)} points): largest |error| "
                     + ", ".join(f"{SHORT[m]} {100 * worst[m]:.1f} %" for m in METRICS))
        seat = sorted(sel, key=lambda r: -abs(r["seat_wk_rms"]))[:3]
        lines.append("  worst seat points: " + "; ".join(
            f"{r['label']} {r['cls']} {r['speed']:g} m/s {r['valve9']}: "
            f"{100 * r['seat_wk_rms']:+.1f} %" for r in seat))
    tyre = "front_tyre_dynamic_load_rms"
    for flag in (True, False):
        sel = [r for r in rows if r["tyres_valid"] == flag]
        if sel:
            worst = max(sel, key=lambda r: abs(r[tyre]))
            lines.append(f"tyre-load flag {'clear' if flag else 'raised'} ({len(sel)} points): "
                         f"largest |front tyre error| {100 * abs(worst[tyre]):.1f} % "
                         f"({worst['label']} {worst['cls']} {worst['speed']:g} m/s "
                         f"{worst['valve9']})")
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=6)
    ap.add_argument("--duration", type=float, default=240.0)
    ap.add_argument("--jobs", type=int, default=min(2, os.cpu_count() or 1))
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--seal", choices=("lugre", "steady"), default="lugre")
    args = ap.parse_args(argv)
    global SEAL
    SEAL = args.seal
    t0 = time.perf_counter()
    rows = evaluate(map_points(args.quick), args.seeds, args.duration, args.jobs)
    print(table(rows))
    print()
    print(summary(rows))
    gas = [r["gas"] for r in rows]
    print(f"gas springs' E[k(s)]/k(0): {min(gas):.4f}-{max(gas):.4f}")
    it = [r["iterations"] for r in rows]
    print(f"equivalent linearisation: {min(it)}-{max(it)} iterations; spectral evaluation "
          f"{1e3 * np.median([r['spectral_time'] for r in rows]):.1f} ms median")
    print(f"{len(rows)} points x {args.seeds} seeds x {args.duration:g} s: "
          f"{time.perf_counter() - t0:.0f} s wall on {args.jobs} threads")
    return 0


if __name__ == "__main__":
    sys.exit(main())
