"""
Search strut designs in the frequency domain, confirm the best in the time domain
=================================================================================

A design search needs many evaluations. The spectral path (:func:`tractor_ride.ride_spectrum`)
gives the ride metrics of one set-up on a random road from the road's PSD in milliseconds,
with the strut's orifices and seal friction replaced by their equivalent (statistical)
linearisation under the response they see (docs/model.md section 18); the time domain
(:func:`tractor_ride.simulate`) stays the reference. Here: the Pareto front of seat comfort
(the ISO 2631-1 Wk-weighted seat RMS) against road holding (the front tyres' dynamic load RMS)
over the accumulators' gas volume, precharge and the orifice diameter of valves 6 and 8, valve 9
closed and open, on an ISO 8608 class C road at 2 m/s; then the designs of the front confirmed
by time-domain runs.

Run it as ``python examples/spectral_pareto.py [OUT_DIR] [POINTS]``; it writes
``pareto_front.csv`` and ``pareto.png`` to ``OUT_DIR`` (default ``out/spectral_pareto``).
``POINTS`` (or the environment variable ``TRACTOR_RIDE_PARETO_POINTS``) sets the size of the
search, 2 000 by default so that the example runs in the test suite; a search of 100 000
(``python examples/spectral_pareto.py out 100000``: 101 306 points, 37 per variable) took
223 s of spectral evaluations (2.21 ms per point, two worker processes, part of the time
beside another benchmark) and 3 min 45 s in all on the project's 2-core machine.
"""

import os
import sys
import time
import warnings
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

import tractor_ride as tr
from tractor_ride.studies.spectral_study import confirm_road

out = Path(sys.argv[1] if len(sys.argv) > 1 else "out/spectral_pareto")
out.mkdir(parents=True, exist_ok=True)
size = int(sys.argv[2] if len(sys.argv) > 2 else os.environ.get("TRACTOR_RIDE_PARETO_POINTS",
                                                                   2000))

# %%
# The search
# ----------
# A product grid of the three strut variables, valve 9 closed and open: ``k^3 x 2`` points
# about ``size``. ``method="spectral"`` evaluates each point with ``ride_spectrum`` in worker
# processes (each iteration started from its neighbour's fixed point); the table has the
# metrics of ``Response.comfort()`` that a spectrum defines, ``valid``, the spectral
# result's own flag (False where a stop strike or a tyre lift-off is more likely than 1 % or
# the seal's presliding, which the equivalent law leaves out, is significant), and
# ``tyre_loads_valid``, the tyre loads' own, stricter flag (also False where the seal's
# friction is of the size of the tyre's dynamic load). The time domain is then the answer; an
# objective being a tyre load, the front is drawn from the points whose tyre flag is clear.

k = max(2, round((size / 2) ** (1 / 3)))
vary = {"strut.accumulator_volume": [f"{v:.4f} L" for v in np.linspace(0.3, 1.0, k)],
        "strut.accumulator_precharge": [f"{p:.4f} MPa" for p in np.linspace(5.0, 7.0, k)],
        "strut.orifice_diameter": [f"{d:.4f} mm" for d in np.linspace(1.0, 4.0, k)]}
t0 = time.perf_counter()
with warnings.catch_warnings():
    warnings.simplefilter("ignore")  # the plausibility notes of the grid's corners
    search = tr.studies.sweep(None, "C", 2.0, vary=vary, valve9=["closed", "open"],
                              method="spectral")
seconds = time.perf_counter() - t0
table = search.ok
print(f"{len(search)} spectral evaluations in {seconds:.1f} s "
      f"({1e3 * seconds / len(search):.2f} ms each), {int(table['valid'].sum())} with the "
      f"flag clear, {int(table['tyre_loads_valid'].sum())} with the tyre loads' flag clear")

# %%
# The front
# ---------
# The non-dominated points of the two objectives (both minimised): sorted by the seat's,
# a point is on the front when its tyre load is below that of every point before it.

objectives = ["seat_wk_rms", "front_tyre_dynamic_load_rms"]
clear = table[table["tyre_loads_valid"].astype(bool)].sort_values(objectives)
tyre = clear["front_tyre_dynamic_load_rms"].to_numpy()
on_front = tyre < np.minimum.accumulate(np.concatenate(([np.inf], tyre[:-1])))
front = clear[on_front].reset_index(drop=True)
print(f"{len(front)} designs on the front")

# %%
# Confirmed in the time domain
# ----------------------------
# Five designs spread along the front run in the time domain on a class C road
# (:func:`~tractor_ride.studies.spectral_study.confirm_road`: an ISO
# 8608 profile of the class, seed 0, 120 s at 2 m/s). The spectral metrics are expectations
# over every road of the class; one road of 120 s scatters about them by about 1-2 %
# (validation.md, "Spectral ride metrics": the spectral seat Wk RMS within 2.1 % of long
# time-domain runs wherever the flag is clear, the front tyre load within 2.4 % wherever its
# own flag is).

pick = np.unique(np.round(np.linspace(0, len(front) - 1, min(5, len(front)))).astype(int))
chosen = front.iloc[pick]
road = confirm_road("C", 2.0, 120.0)
points = [{"strut.accumulator_volume": r["strut.accumulator_volume"],
           "strut.accumulator_precharge": r["strut.accumulator_precharge"],
           "strut.orifice_diameter": r["strut.orifice_diameter"], "valve9": r["valve9"]}
          for _, r in chosen.iterrows()]
timed = tr.studies.sweep(None, road, 2.0, vary=points, mode="list", duration=120.0)
front["confirmed"] = False
for m in objectives:
    front[f"{m}_time"] = np.nan
for i, (_, row) in zip(pick, timed.table.iterrows()):
    front.loc[i, "confirmed"] = row["status"] == "ok"
    for m in objectives:
        front.loc[i, f"{m}_time"] = row[m]
shown = front[front["confirmed"]][["strut.accumulator_volume", "strut.accumulator_precharge",
                                   "strut.orifice_diameter", "valve9", *objectives,
                                   *(f"{m}_time" for m in objectives)]]
print(shown.to_string(float_format=lambda v: f"{v:.4g}"))
front.to_csv(out / "pareto_front.csv", index=False)

# %%
# The figure: every design whose tyre flag is clear, the front, and the confirming runs.

fig, ax = plt.subplots(figsize=(7, 4.5))
ax.scatter(clear["seat_wk_rms"], clear["front_tyre_dynamic_load_rms"], s=2, c="0.75",
           label=f"{len(clear)} designs (tyre flag clear)", rasterized=True)
ax.plot(front["seat_wk_rms"], front["front_tyre_dynamic_load_rms"], "-", color="C0",
        label="Pareto front (spectral)")
conf = front[front["confirmed"]]
ax.plot(conf["seat_wk_rms_time"], conf["front_tyre_dynamic_load_rms_time"], "o", mfc="none",
        color="C3", label="confirmed (time domain, 120 s)")
ax.set_xlabel(tr.comfort.metric_label("seat_wk_rms"))
ax.set_ylabel(tr.comfort.metric_label("front_tyre_dynamic_load_rms"))
ax.set_title("Strut designs on ISO 8608 class C at 2 m/s")
ax.legend(loc="upper right", fontsize=8)
fig.tight_layout()
fig.savefig(out / "pareto.png", dpi=120)
