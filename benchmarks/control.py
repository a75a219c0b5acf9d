"""What control costs and what it buys: the cost of a controlled run against the passive run,
and the seat, strut and tyre figures of skyhook and groundhook gains against the passive axle
(issue 22; docs/model.md section 16).

Cost: case IV over a class D road (100 m, seed 1) at 2 m/s on one core, the minimum of
``--repeat`` runs: the valves held (one piece, the passive run), a built-in skyhook at 200, 500
and 1000 Hz, and a Python controller holding a command at 200 Hz. Where the cost goes
(benchmarks/README.md, "Controlled runs"): the valves' areas change at nearly every update, so
that each control period is at least one step of its own and one restart (seven evaluations of
the right-hand side), against the passive run's 174 steps a second; one integrator goes on
across the periods (its step-size control carried over, the steps landing on each update, no
restart where the valves did not change), which leaves that floor, about 1.34x the passive
run's evaluations at 200 Hz, 3.3x at 500 Hz and 6.7x at 1 kHz, plus the steps the axle's
transient after a change of the valves needs. ``--dump DIR`` writes the inputs of these runs
for the core alone (``crates/ride-core/examples/control_bench.rs``: its instructions under
valgrind, its steps against the axle's fastest mode).

Gains: case IV over ISO 8608 classes C and D (200 m, seed 1) at 2 and 4 m/s; the passive axle
(the valves held fully open, 20 mm^2, in series with the 2.4-mm throttles: today's strut with
the valve's small resistance), then skyhook and groundhook at gains of 2-128 kN s/m (500 Hz,
20-Hz valves, 30-Hz sensors): the seat Wk RMS, the strut deflection RMS and the front dynamic
tyre load RMS, each against the passive axle's.

Evaluations (``--evaluations``): a skyhook and a command held through the loop against the
passive run, by control rate (50 Hz to 1 kHz) and by road (ISO 8608 classes C-E at 2 and
4 m/s): the figures of benchmarks/README.md, "Controlled runs", that do not depend on the host.

Usage: python benchmarks/control.py [--repeat 5] [--no-gains] [--dump DIR] [--evaluations]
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


def _dump(out, road, chans):
    """The planar case-IV model at 2 m/s and the road of the cost runs as the core gets them,
    for ``examples/control_bench.rs``: ``params.txt``, ``switches.txt``, ``readings.txt``
    (``name value`` lines), ``front.txt``, ``rear.txt`` (the wheel inputs) and ``run.txt``."""
    from pathlib import Path

    from tractor_ride import control
    from tractor_ride.model.assembly import build
    from tractor_ride.model.channels import _selection
    from tractor_ride.model.run import _road_arrays, _road_inputs

    built = build(None, case="IV", speed=2.0)
    inputs = _road_inputs(road, built.speed, built.params, None)
    a = _road_arrays(inputs, "planar")
    d = Path(out)
    d.mkdir(parents=True, exist_ok=True)
    lines = lambda m: "".join(f"{k} {v!r}\n" if not isinstance(v, str) else f"{k} {v}\n" for k, v in m.items())  # noqa: E731
    (d / "params.txt").write_text(lines({k: float(v) for k, v in built.params.numbers().items()}))
    (d / "switches.txt").write_text(lines({k: int(bool(v)) for k, v in built.switches.items()}))
    (d / "readings.txt").write_text(lines(dict(built.params.choices())))
    (d / "front.txt").write_text("\n".join(repr(float(x)) for x in a["front"]))
    (d / "rear.txt").write_text("\n".join(repr(float(x)) for x in a["rear"]))
    sel = _selection(chans, built.switches, "planar")
    (d / "run.txt").write_text(f"speed {built.speed!r}\ndt {a['dt']!r}\nduration {inputs.duration!r}\nfs 500.0\n"
                               f"cutoff {float(control.Sensors().cutoff)!r}\nchannels {','.join(map(str, sel))}\n")
    print(f"wrote {d}: cargo run --release --example control_bench -- {d} skyhook 200")


def _evaluations(tr, control, run):
    """The evaluations of f of a skyhook of 4 kN s/m and of a command held through the loop
    (a controller of one's own returning 1) against the passive run's: by control rate on class
    D at 2 m/s, and by road (classes C-E at 2 and 4 m/s) at 200 and 500 Hz; 100 m, seed 1.
    Evaluations do not depend on the host."""

    def evals(road, v, ctl):
        return tr.simulate(None, road, v, control=ctl, **run).meta["solver"]["n_rhs"]

    road = tr.road.iso8608("D", length=100.0, seed=1)
    n0 = evals(road, 2.0, control.Passive(1.0))
    print(f"class D at 2 m/s: the passive run {n0} evaluations")
    print("rate [Hz]  skyhook          held command     skyhook / held")
    for rate in (50.0, 100.0, 150.0, 200.0, 500.0, 1000.0):
        sky = evals(road, 2.0, control.Control(control.Skyhook(4000.0), rate=rate))
        held = evals(road, 2.0, control.Control(lambda t, s: [1.0, 1.0], rate=rate))
        print(f"{rate:9g}  {sky:7d} x{sky / n0:.3f}  {held:7d} x{held / n0:.3f}  x{sky / held:.3f}")
    print("\nroad  speed  passive: evaluations, steps a second  skyhook 200 Hz  500 Hz")
    for cls in ("C", "D", "E"):
        rd = tr.road.iso8608(cls, length=100.0, seed=1)
        for v in (2.0, 4.0):
            p = tr.simulate(None, rd, v, control=control.Passive(1.0), **run)
            n, steps = p.meta["solver"]["n_rhs"], p.meta["solver"]["n_steps"] / p.meta["duration"]
            r = [evals(rd, v, control.Control(control.Skyhook(4000.0), rate=f)) / n for f in (200.0, 500.0)]
            print(f"{cls:4s}  {v:3g} m/s  {n:7d}, {steps:4.0f}                      x{r[0]:.2f}           x{r[1]:.2f}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--repeat", type=int, default=5, help="runs per cost figure (the minimum)")
    ap.add_argument("--no-gains", dest="gains", action="store_false", help="only the cost")
    ap.add_argument("--dump", metavar="DIR", help="write the cost runs' inputs for examples/control_bench.rs and stop")
    ap.add_argument("--evaluations", action="store_true",
                    help="the evaluations of f by control rate and by road (no timing) and stop")
    args = ap.parse_args(argv)
    os.environ.setdefault("RAYON_NUM_THREADS", "1")
    import warnings

    import tractor_ride as tr
    from tractor_ride import control

    warnings.simplefilter("ignore", tr.PlausibilityWarning)
    road = tr.road.iso8608("D", length=100.0, seed=1)
    chans = tr.metric_channels("IV")
    run = dict(case="IV", channels=chans, states=False)
    if args.dump:
        _dump(args.dump, road, chans)
        return 0
    if args.evaluations:
        _evaluations(tr, control, run)
        return 0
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
