"""
Test a seat on the bench and choose one for this tractor
=========================================================

Run the ISO 5007 bench for the paper's seat and a suspension seat, read a transmissibility
plot, and rank candidate seats on the tractor's own cabin floor motion over an ISO 8608
class C road at 3 m/s (docs/model.md section 17).

Run it as ``python examples/seat_bench.py [OUT_DIR]``; it writes ``iso5007.csv``,
``transmissibility.png`` and ``candidates.csv`` to ``OUT_DIR`` (default ``out/seat_bench``).
"""

import sys
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

import tractor_ride as tr

out = Path(sys.argv[1] if len(sys.argv) > 1 else "out/seat_bench")
out.mkdir(parents=True, exist_ok=True)

# %%
# Two seats
# ---------
# The paper's seat is a linear spring and damper (4 Hz with its 75-kg driver); the suspension
# seat (``seat.model = "suspension"``) has an air spring levelled to its driver (1.4 Hz), a
# compression and rebound damper, the friction of its mechanism and buffers at the ends of its
# 100-mm stroke. Its parameters are assumed typical values (docs/model.md section 17).

paper = tr.default_params()
suspension = paper.replace(**{"seat.model": "suspension"})

# %%
# The ISO 5007 bench
# ------------------
# ISO 5007 tests a tractor seat on a table moving as one of three band-limited random inputs,
# chosen by the tractor's mass (ag1 up to 3 600 kg, ag2 3 600-6 500 kg, ag3 above), and judges
# it by SEAT, the seat's weighted acceleration over the table's. Directive 78/764/EEC also set
# a limit of 1.25 m/s^2 on the seat's weighted acceleration.

rows = []
for name, prm in (("paper (linear)", paper), ("suspension", suspension)):
    for cls in ("ag1", "ag2", "ag3"):
        res = tr.seat.bench(prm, cls, duration=60.0, seed=1)
        rows.append({"seat": name, "input": cls, "SEAT [-]": res.seat_factor,
                     "seat a_w [m/s^2]": res.seat_wk_rms, "end-stop impacts": res.impacts,
                     "78/764/EEC": "pass" if res.passes() else "fail"})
iso = pd.DataFrame(rows)
iso.to_csv(out / "iso5007.csv", index=False)
print(iso.round(3).to_string(index=False))

# %%
# The suspension seat isolates the 3-3.5 Hz of ag1 (SEAT about 0.5). On ag2, whose 2.1-2.6 Hz
# move the table by centimetres, it uses its whole travel: on this record (seed 1) it strikes
# its buffers 8 times and its SEAT exceeds 1 (1.70); on seeds 2-5 it strikes them at most
# twice and its SEAT is 0.77-0.79 (benchmarks/seat.py). A seat that close to its buffers is
# judged on several records; an engineer would stiffen its damping or lengthen its stroke.

# %%
# Reading a transmissibility plot
# -------------------------------
# A logarithmic sine sweep from 0.5 to 10 Hz shows each seat's transmissibility: above 1 the
# seat amplifies, below it isolates. The paper's seat resonates at 3.5 Hz (1.69) and isolates
# above 5.7 Hz; the suspension seat resonates at 1.0 Hz (1.22) and isolates above 1.9 Hz. A
# seated human (Fairley and Griffin's one-degree-of-freedom model, 5 Hz, with 80 % of the mass
# on its spring: that share is assumed) moves the paper's seat's resonance to 2.75 Hz (1.53)
# and its isolation down to 3.9 Hz.

fig, ax = plt.subplots(figsize=(6.5, 3.8))
body = tr.seat.one_dof("fairley_griffin_1989", "75 kg", moving_fraction=0.8)
for name, prm, human in (("paper, rigid driver", paper, None), ("paper, seated human", paper, body),
                         ("suspension, rigid driver", suspension, None)):
    res = tr.seat.bench(prm, ("sweep", 0.5, 10.0, 1.0), duration=120.0, human=human)
    f, h = res.transmissibility()
    f_r, peak = res.resonance
    ax.plot(f, np.abs(h), label=f"{name}: {peak:.2f} at {f_r:.2f} Hz")
ax.axhline(1.0, color="0.6", lw=0.8)
ax.set_xscale("log")
ax.set_xlabel("frequency [Hz]")
ax.set_ylabel("transmissibility |a_seat / a_table| [-]")
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(out / "transmissibility.png")

# %%
# Choosing a seat for this tractor
# --------------------------------
# The bench driven by the tractor's own cabin floor gives each candidate's seat acceleration on
# that tractor: a case-IV run of the CF700 over class C at 3 m/s, its seat base's motion taken
# from the run, and the candidates (the paper's seat, the suspension seat, and the suspension
# seat with more damping or a softer spring) each on it.

road = tr.road.iso8608("C", length=120.0, seed=3)
run = tr.simulate(paper, road, 3.0, case="IV")
candidates = {
    "paper (linear)": paper,
    "suspension": suspension,
    "suspension, damping x1.5": suspension.replace(**{"seat.compression_damping": 600.0,
                                                      "seat.rebound_damping": 900.0}),
    "suspension, 2 L of air": suspension.replace(**{"seat.air_volume": "2 L"}),
}
rows = []
for name, prm in candidates.items():
    res = tr.seat.bench(prm, run)
    rows.append({"seat": name, "seat a_w [m/s^2]": res.seat_wk_rms, "SEAT [-]": res.seat_factor,
                 "end-stop impacts": res.impacts})
ranking = pd.DataFrame(rows).sort_values("seat a_w [m/s^2]").reset_index(drop=True)
ranking.to_csv(out / "candidates.csv", index=False)
print(ranking.round(3).to_string(index=False))
