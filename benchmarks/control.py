"""What control costs and what it buys: the cost of a controlled run against the passive run,
and the seat, strut and tyre figures of skyhook and groundhook gains against the passive axle
(issue 22; docs/model.md section 16).

Cost: case IV over a class D road (100 m, seed 1) at 2 m/s on one core, the minimum of
``--repeat`` runs: the valves held (one piece, the passive run), a built-in skyhook at 200, 500
and 1000 Hz, and a Python controller holding a command at 200 Hz.

Gains: case IV over ISO 8608 classes C and D (200 m, seed 1) at 2 and 4 m/s; the passive axle
(the valves held fully open, 20 mm^2, in series with the 2.4-mm throttles: today's strut with
the valve's small resistance), then skyhook and groundhook at gains of 2-128 kN s/m (500 Hz,
20-Hz valves, 30-Hz sensors): the seat Wk RMS, the strut deflection RMS and the front dynamic
tyre load RMS, each against the passive axle's.

Usage: python benchmarks/control.py [--repeat 5] [--no-gains]
"""

from __future__ import annotations

import argparse
import os
import time


def _best(f, repeat):
    out, best = None, float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = f()
        best = min(best, time.perf_counter() - t0)
    return best, out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--repeat", type=int, default=5, help="runs per cost figure (the minimum)")
    ap.add_argument("--no-gains", dest="gains", action="store_false", help="only the cost")
    args = ap.parse_args(argv)
    os.environ.setdefault("RAYON_NUM_THREADS", "1")
    import warnings

    import tractor_ride as tr
    from tractor_ride import control

    warnings.simplefilter("ignore", tr.PlausibilityWarning)
    road = tr.road.iso8608("D", length=100.0, seed=1)
    chans = tr.metric_channels("IV")
    run = dict(case="IV", channels=chans, states=False)
    tr.simulate(None, road, 2.0, duration=3.0, **run)  # imports, first-run cost
    t_pass, r = _best(lambda: tr.simulate(None, road, 2.0, control=control.Passive(1.0), **run), args.repeat)
    print(f"{'passive (valves held, one piece)':44s} {t_pass * 1e3:7.1f} ms  {r.meta['solver']['n_steps']:6d} steps")
    for rate in (200.0, 500.0, 1000.0):
        ctl = control.Control(control.Skyhook(4000.0), rate=rate)
        t, r = _best(lambda: tr.simulate(None, road, 2.0, control=ctl, **run), args.repeat)
        print(f"{f'skyhook at {rate:g} Hz':44s} {t * 1e3:7.1f} ms  {r.meta['solver']['n_steps']:6d} steps"
              f"  x{t / t_pass:.2f} the passive run")
    py = control.Control(lambda t, s: [1.0, 1.0], rate=200.0)
    t, r = _best(lambda: tr.simulate(None, road, 2.0, control=py, **run), args.repeat)
    print(f"{'Python controller at 200 Hz':44s} {t * 1e3:7.1f} ms  {r.meta['solver']['n_steps']:6d} steps"
          f"  x{t / t_pass:.2f} the passive run")
    if not args.gains:
        return 0
    print("\nclass speed  law         gain [kN s/m]  seat Wk RMS  strut defl. RMS  front dyn. load RMS (against passive)")
    for cls in ("C", "D"):
        rd = tr.road.iso8608(cls, length=200.0, seed=1)
        for v in (2.0, 4.0):
            ref = tr.simulate(None, rd, v, control=control.Passive(1.0), **run).comfort()
            base = tr.simulate(None, rd, v, **run).comfort()
            print(f"{cls:5s} {v:3.0f}    passive     -              {ref['seat_wk_rms']:.4f}       "
                  f"{ref['strut_deflection_rms'] * 1e3:.2f} mm          {ref['front_tyre_dynamic_load_rms']:.0f} N"
                  f"   (today's strut: {base['seat_wk_rms']:.4f}, {base['strut_deflection_rms'] * 1e3:.2f} mm, "
                  f"{base['front_tyre_dynamic_load_rms']:.0f} N)")
            for name, law in (("skyhook", control.Skyhook), ("groundhook", control.Groundhook)):
                rows = []
                for g in (2.0, 4.0, 8.0, 16.0, 32.0, 64.0, 128.0):
                    m = tr.simulate(None, rd, v, control=law(gain=g * 1e3), **run).comfort()
                    rows.append((m["seat_wk_rms"] / ref["seat_wk_rms"] - 1, g, m))
                for d, g, m in rows:
                    print(f"{cls:5s} {v:3.0f}    {name:11s} {g:5g}          {d:+7.1%}      "
                          f"{m['strut_deflection_rms'] / ref['strut_deflection_rms'] - 1:+7.1%}          "
                          f"{m['front_tyre_dynamic_load_rms'] / ref['front_tyre_dynamic_load_rms'] - 1:+7.1%}")
                d, g, m = min(rows, key=lambda r: r[0])
                print(f"      best {name} gain {g:g} kN s/m: seat Wk RMS {d:+.1%}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
