"""SEAT of the seats on the ISO 5007 bench and in the tractor, rigid driver and seated human.

Prints, for the paper's linear seat and the example suspension seat, each with the rigid driver
(the paper's) and with the seated human (``seat.human = "one_dof"``): SEAT on the ISO 5007
inputs ag1-ag3 (60 s, seed 1; the buffer strikes counted) and on the CF700's cabin floor (case
IV, ISO 8608 class D, 100 m, seed 1, 2 m/s; from the tractor run itself, and from the bench
driven by that run's seat base, which must agree to 1e-3); then SEAT on each input over seeds
1-5 (the records are random: a seat that reaches its buffers on one record may not on the
next). The figures of docs/validation.md, "Suspension seat and seat bench", and of issue 25's
closing note.

Usage: python benchmarks/seat.py
"""

from __future__ import annotations

import sys
import warnings


def main() -> int:
    import tractor_ride as tr

    warnings.simplefilter("ignore", tr.PlausibilityWarning)
    base = tr.default_params()
    road = tr.road.iso8608("D", length=100.0, seed=1)
    seats = {"the paper's (linear, 4 Hz)": base,
             "the suspension seat (1.4 Hz, assumed values)": base.replace(**{"seat.model": "suspension"})}
    print("| seat | driver | SEAT on ag1 [-] | SEAT on ag2 [-] | SEAT on ag3 [-] | "
          "SEAT on the CF700, case IV, 2 m/s [-] | the bench on that floor [-] |")
    print("|---|---|---|---|---|---|---|")
    for name, p in seats.items():
        for driver in ("rigid", "one_dof"):
            q = p.replace(**{"seat.human": driver})
            cells = []
            for cls in ("ag1", "ag2", "ag3"):
                b = tr.seat.bench(q, cls, duration=60.0, seed=1)
                hits = f" ({b.impacts} buffer strike{'s' if b.impacts > 1 else ''})" if b.impacts else ""
                cells.append(f"{b.seat_factor:.3f}{hits}")
            run = tr.simulate(q, road, 2.0, case="IV")
            on_floor = tr.seat.bench(None, run)
            cells += [f"{run.comfort()['seat']:.3f}", f"{on_floor.seat_factor:.3f}"]
            who = "rigid" if driver == "rigid" else "seated human"
            print(f"| {name} | {who} | " + " | ".join(cells) + " |")
    # the bench's records are random: SEAT over seeds 1-5 (60 s), the buffer strikes in brackets
    print("\n| seat | driver | input | SEAT over seeds 1-5 (buffer strikes) [-] |")
    print("|---|---|---|---|")
    for name, p in seats.items():
        for driver in ("rigid", "one_dof"):
            q = p.replace(**{"seat.human": driver})
            for cls in ("ag1", "ag2", "ag3"):
                runs = [tr.seat.bench(q, cls, duration=60.0, seed=s) for s in range(1, 6)]
                cells = ", ".join(f"{b.seat_factor:.3f}" + (f" ({b.impacts})" if b.impacts else "")
                                  for b in runs)
                who = "rigid" if driver == "rigid" else "seated human"
                print(f"| {name} | {who} | {cls} | {cells} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
