"""
First run: one simulation and what its numbers mean
===================================================

One run of case IV (cabin suspension, front-axle suspension and implement) over the built-in
100 m track at 2 m/s, its comfort and load metrics, and the paper's Figures 10 and 11.

Run it as ``python examples/quickstart.py [OUT_DIR]``; it writes ``figure10.png``,
``figure11.png`` and ``response.csv`` to ``OUT_DIR`` (default ``out/quickstart``) in a few
seconds. The run is cut to 10 s at a 200 Hz output rate so that the example is quick; the
figures quoted below for the whole track come from the same call without ``duration`` and
``fs`` (see :doc:`/getting_started`).
"""

import sys
from pathlib import Path

import tractor_ride as tr
from tractor_ride import plots

out = Path(sys.argv[1] if len(sys.argv) > 1 else "out/quickstart")
out.mkdir(parents=True, exist_ok=True)

# %%
# The inputs: parameters, road, speed, configuration
# --------------------------------------------------
# :func:`~tractor_ride.params.default_params` is the CF700 tractor of the paper (Table 1 plus
# documented assumptions; ``tractor-ride params`` lists every value with its unit and source).
# ``synthetic-100m`` is a seeded stand-in for the paper's 100 m test track, whose ordinates are
# not published: two strips, their mean of ISO 8608 class D.

params = tr.default_params()
road = tr.road.track("synthetic-100m")
print(f"{road.name}: {road.length:g} m, elevation RMS {road.rms * 1e3:.1f} mm")

res = tr.simulate(params, road, speed=2.0, case="IV", valve9="closed", duration=10.0, fs=200.0)
print(res)

# %%
# The result
# ----------
# A :class:`~tractor_ride.response.Response` holds named channels in SI units on a uniform time
# base, the states and the metadata (parameters, case, road, speed, static equilibrium, solver
# statistics). Pitch is positive nose-down; tyre and element loads are totals, the ``*_dynamic_*``
# loads are total minus static.

i = int(5.0 * res.fs)  # the samples from t = 5 s (the run starts at rest: the first are 0)
print(f"seat acceleration from t = {res.time[i]:g} s, every {1e3 / res.fs:g} ms [m/s^2]:",
      ", ".join(f"{v:.3f}" for v in res.channels["seat_acc_z"][i:i + 4]))
print("units:", ", ".join(f"{k} {res.meta['units'][k]}" for k in (
    "seat_acc_z", "chassis_acc_pitch", "front_tyre_dynamic_load", "strut_deflection")))
s = res.meta["solver"]
print(f"solver: {s['method']}, rtol {s['rtol']:g}, {s['n_steps']} steps, "
      f"{s['wall_time'] * 1e3:.0f} ms")

# %%
# The metrics
# -----------
# :meth:`~tractor_ride.response.Response.comfort` gives one row of the paper's Table 2 kind:
#
# * ``<channel>_rms``: unweighted RMS about the mean (paper eq. 32) of the seat, chassis
#   longitudinal, vertical and pitch accelerations [m/s^2, rad/s^2] and of the front and rear
#   **dynamic tyre loads** [N], the tyre load minus its static value (a measure of how much the
#   tyre's grip and the soil loading vary);
# * ``seat_wk_rms`` [m/s^2], ``seat_vdv`` [m/s^1.75], ``seat_mtvv`` [m/s^2] and
#   ``seat_crest_factor`` [-]: ISO 2631-1 values of the seat acceleration weighted with
#   **Wk** (vertical, seated person);
# * ``seat``: **SEAT**, the Wk-weighted RMS on the seat over that on the cabin floor under it
#   (eq. 33); above 1 the seat amplifies the floor vibration, below 1 it isolates.
#
# Each key has a label and a unit for tables (:data:`tractor_ride.comfort.METRICS`), the
# ones the report and the command line show:

for name, value in res.comfort().items():
    label, unit = tr.comfort.METRICS[name]
    print(f"{name:28s} {value:10.4g} {unit:9s} {label}")

# %%
# The figures
# -----------
# Figure 10 (time histories of seat, cabin, chassis and implement) and Figure 11 (their PSDs).

fig10 = plots.figure10(res)
fig10.savefig(out / "figure10.png")

# %%
fig11 = plots.figure11(res)
fig11.savefig(out / "figure11.png")

# %%
# Every channel as a table, for pandas or a spreadsheet:

res.to_dataframe().to_csv(out / "response.csv")
print("written to OUT_DIR:", ", ".join(sorted(f.name for f in out.iterdir())))
