"""
Control the front axle: a skyhook gain against the passive axle, and level control
===================================================================================

Put proportional valves 5 and 7 in series with the strut's throttles, set them with a skyhook
law, and choose its gain by what it does to the driver's seat, the strut's travel and the
front tyre's load; then keep the axle at its level after a load with a levelling pump
(docs/model.md section 16).

Run it as ``python examples/control_front_axle.py [OUT_DIR]``; it writes ``skyhook_gains.csv``,
``skyhook_gains.png`` and ``levelling.png`` to ``OUT_DIR`` (default ``out/control_front_axle``).
"""

import sys
from pathlib import Path

import matplotlib.pyplot as plt
import pandas as pd

import tractor_ride as tr
from tractor_ride import control

out = Path(sys.argv[1] if len(sys.argv) > 1 else "out/control_front_axle")
out.mkdir(parents=True, exist_ok=True)

# %%
# The valves and the law
# ----------------------
# A :class:`~tractor_ride.control.Valve` spans a flow area range (here the default 1-20 mm^2)
# and follows its command through a first-order lag; a
# :class:`~tractor_ride.control.Control` sets both valves from a law at a fixed rate. Held
# fully open (:class:`~tractor_ride.control.Passive` with command 1) the valves add little to
# the throttles: that is the passive axle the laws are compared with.

valve = control.Valve(area_min="1 mm^2", area_max="20 mm^2", bandwidth="20 Hz")
passive = control.Control(control.Passive(1.0), valve5=valve, valve7=valve)


def skyhook(gain):
    return control.Control(control.Skyhook(gain=gain), valve5=valve, valve7=valve, rate="500 Hz")


# %%
# Skyhook gains on two roads at two speeds
# ----------------------------------------
# Case IV over 100 m of ISO 8608 classes C and D at 2 and 4 m/s; each metric against the
# passive axle's on the same road:

rows = []
for cls in ("C", "D"):
    road = tr.road.iso8608(cls, length=100.0, seed=1)
    for speed in (2.0, 4.0):
        ref = tr.simulate(None, road, speed, case="IV", control=passive).comfort()
        for gain in (2e3, 8e3, 16e3, 32e3, 64e3):
            m = tr.simulate(None, road, speed, case="IV", control=skyhook(gain)).comfort()
            rows.append({"road": f"class {cls}", "speed [m/s]": speed, "gain [kN s/m]": gain / 1e3,
                         "seat a_w (Wk) [%]": 100 * (m["seat_wk_rms"] / ref["seat_wk_rms"] - 1),
                         "strut deflection RMS [%]": 100 * (m["strut_deflection_rms"] / ref["strut_deflection_rms"] - 1),
                         "front dyn. tyre load RMS [%]": 100 * (m["front_tyre_dynamic_load_rms"] / ref["front_tyre_dynamic_load_rms"] - 1)})
table = pd.DataFrame(rows)
table.to_csv(out / "skyhook_gains.csv", index=False)
print(table.round(1).to_string(index=False))

# %%
# The seat gains a few per cent with the gain, the strut strokes much less, and beyond about
# 16 kN s/m the front tyre's load grows: the trade-off of comfort against road holding. The
# seat's gain saturates where the law's demand reaches what the valves can give.

fig, axes = plt.subplots(1, 3, figsize=(11, 3.4), sharex=True)
for (road, speed), g in table.groupby(["road", "speed [m/s]"]):
    for ax, col in zip(axes, table.columns[3:]):
        ax.plot(g["gain [kN s/m]"], g[col], marker="o", label=f"{road}, {speed:g} m/s")
        ax.set_title(col.replace(" [%]", ""), fontsize=9)
for ax in axes:
    ax.set_xscale("log")
    ax.set_xlabel("skyhook gain [kN s/m]")
    ax.axhline(0.0, color="0.6", lw=0.8)
axes[0].set_ylabel("against the passive axle [%]")
axes[0].legend(fontsize=7)
fig.tight_layout()
fig.savefig(out / "skyhook_gains.png")

# %%
# Level control after a load
# --------------------------
# A :class:`~tractor_ride.control.FrontLoad` of 3 kN set on the chassis at the front axle at
# t = 5 s (a front loader's load) compresses the strut by about 12 mm. With a
# :class:`~tractor_ride.control.Levelling` circuit a pump brings the strut back to its level:

flat = tr.road.flat(60.0)
load = control.FrontLoad(at="5 s", force="3 kN", duration="1 s")
free = tr.simulate(None, flat, 2.0, case="IV", duration=20.0, events=[load])
levelled = tr.simulate(None, flat, 2.0, case="IV", duration=20.0, events=[load],
                       levelling=control.Levelling(flow="1 L/min"))
rec = levelled.control
on = rec.time[rec.pump["strut"] != 0]
print(f"without level control the strut ends {free['strut_deflection'][-1] * 1e3:.1f} mm "
      f"compressed; the pump runs from {on[0]:.2f} s to {on[-1]:.2f} s and leaves it at "
      f"{levelled['strut_deflection'][-1] * 1e3:.1f} mm, accumulator A at "
      f"{levelled['accumulator_a_pressure'][-1] / 1e6:.2f} MPa")

fig, axes = plt.subplots(3, 1, figsize=(7, 6), sharex=True)
axes[0].plot(free.time, free["strut_deflection"] * 1e3, label="no level control")
axes[0].plot(levelled.time, levelled["strut_deflection"] * 1e3, label="level control")
axes[0].set_ylabel("strut compression [mm]")
axes[0].legend(fontsize=8)
axes[1].step(rec.time, rec.pump["strut"] * 6e4, where="post")
axes[1].set_ylabel("pump flow [L/min]")
axes[2].plot(levelled.time, levelled["accumulator_a_pressure"] / 1e6)
axes[2].set_ylabel("accumulator A [MPa]")
axes[2].set_xlabel("time [s]")
fig.tight_layout()
fig.savefig(out / "levelling.png")
