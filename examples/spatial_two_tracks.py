"""
Seat vibration in three axes on a two-strip track (the spatial model)
=====================================================================

Drive the spatial model, whose tractor rolls, over a track whose left and right wheel tracks
differ, and rate the driver's exposure on all three axes of the seat as ISO 2631-1 and
Directive 2002/44/EC do.

Run it as ``python examples/spatial_two_tracks.py [OUT_DIR]``; it writes ``exposure.csv``,
``three_axis.png`` and ``roll.png`` to ``OUT_DIR`` (default ``out/spatial_two_tracks``).
"""

import sys
from pathlib import Path

import numpy as np
import pandas as pd

import tractor_ride as tr
from tractor_ride import plots

out = Path(sys.argv[1] if len(sys.argv) > 1 else "out/spatial_two_tracks")
out.mkdir(parents=True, exist_ok=True)

# %%
# A two-strip road
# ----------------
# The planar model sees only the mean of the two wheel tracks; the spatial one puts each strip
# under its own wheels. :func:`~tractor_ride.road.iso8608_two_track` makes two ISO 8608 strips
# a track width apart whose left/right coherence is that of an isotropic surface: the long
# waves are common to both strips, the short ones are not. At a track width of 1.5 m the
# coherence is already below one half at a wavelength of 7.5 m (0.13 cycles/m):

road = tr.road.iso8608_two_track("D", length=60.0, seed=4, track_width=1.5)
n = np.array([0.05, 0.1, 0.2, 0.5])
print("coherence:", ", ".join(f"{c:.3f} at {f:g}" for f, c in
                              zip(n, tr.road.isotropic_coherence(n, 1.5))), "cycles/m")
print(f"strips' RMS {road.strip('left').rms * 1e3:.1f} and {road.strip('right').rms * 1e3:.1f} mm, "
      f"their half-difference {np.std(road.left - road.right) / 2 * 1e3:.1f} mm")

# %%
# A spatial run
# -------------
# ``model="spatial"`` chooses the full vehicle: chassis roll and lateral motion, a pendulum
# front axle on two hydropneumatic cylinders, four tyres, the cabin on four silent blocks and
# the seat in three directions (docs/model.md sections 12-15). Its channels are the planar ones
# (the same names, for the same quantities) plus the three axes of the seat and the cabin
# floor and the roll accelerations. The built-in stand-in tracks have two strips as well.

res = tr.simulate(None, road, speed=2.0, case="IV", model="spatial", fs=200.0)
planar = tr.simulate(None, road, speed=2.0, case="IV", fs=200.0)
print(res)
for name in ("seat_acc_x", "seat_acc_y", "seat_acc_z", "chassis_acc_roll"):
    print(f"{name:18s} RMS {np.std(res.channels[name]):.3f} {res.meta['units'][name]}")
print(f"planar model, seat_acc_z RMS {np.std(planar.channels['seat_acc_z']):.3f} m/s^2")

# %%
# The three-axis exposure
# -----------------------
# ISO 2631-1 weights the seat's fore-aft (x) and lateral (y) accelerations with Wd and the
# vertical (z) with Wk. For health each axis takes its factor k (1.4 for x and y, 1 for z), and
# Directive 2002/44/EC rates the daily exposure A(8) on the dominant axis; for comfort the
# vibration total value a_v adds the three axes. :func:`~tractor_ride.comfort.seat_exposure`
# does all of it for a daily exposure time you state (here 6 hours of this ride):

e = tr.comfort.seat_exposure(res.channels, res.fs, daily_duration=6 * 3600.0)
m = e.metrics
table = {ax: {"a_w [m/s^2]": m[f"seat_{ax}_aw"], "A(8) [m/s^2]": m[f"a8_{ax}"],
              "daily VDV [m/s^1.75]": m[f"vdv_day_{ax}"], "SEAT [-]": m[f"seat_{ax}_seat"]}
         for ax in "xyz"}
df = pd.DataFrame(table).T
df.to_csv(out / "exposure.csv")
print(df.round(3))
print(f"a_v = {m['seat_av']:.3f} m/s^2: {e.comfort_reaction} (ISO 2631-1 Annex C)")


def verdict(value, action, limit, unit):
    """Directive 2002/44/EC's word on a daily value: against its action and limit values."""
    where = ("above the limit value" if value >= limit else "above the action value"
             if value >= action else "below the action value")
    return f"{where} {limit if value >= limit else action:g} {unit}"


c = tr.comfort
print(f"A(8) = {m['a8']:.3f} m/s^2 on axis {e.dominant_axis_a8}: "
      f"{verdict(m['a8'], c.EAV_A8, c.ELV_A8, 'm/s^2')} (2002/44/EC)")
print(f"daily VDV = {m['vdv_day']:.2f} m/s^1.75 on axis {e.dominant_axis_vdv}: "
      f"{verdict(m['vdv_day'], c.EAV_VDV, c.ELV_VDV, 'm/s^1.75')} (2002/44/EC)")
names = {"a8_action": "A(8) action value", "a8_limit": "A(8) limit value",
         "vdv_action": "VDV action value", "vdv_limit": "VDV limit value"}
print("e.limits, reached:", ", ".join(f"{names.get(k, k)} {'yes' if v else 'no'}"
                                      for k, v in e.limits.items()))

# %%
# On this road the lateral and fore-aft exposures are as large as the vertical one: with its
# factor 1.4 a horizontal axis can set the daily exposure, which a planar model, with no roll,
# cannot show. ``res.comfort()`` holds the same figures beside the planar metrics.
#
# Figures
# -------
# The seat and the floor under it in three axes (:func:`~tractor_ride.plots.figure_three_axis`):

fig = plots.figure_three_axis(res)
fig.savefig(out / "three_axis.png")

# %%
# and the roll of chassis, axle and cabin (:func:`~tractor_ride.plots.figure_roll`):

fig = plots.figure_roll(res)
fig.savefig(out / "roll.png")
