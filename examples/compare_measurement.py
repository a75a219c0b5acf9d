"""
Compare a simulation with a measurement
=======================================

Read a measured acceleration record (CSV with units), run the model under the same
conditions, and set the two side by side: PSDs on one frequency grid, RMS, Wk-weighted RMS
and peak frequencies, as in the paper's comparison of Figures 10-12.

Run it as ``python examples/compare_measurement.py [OUT_DIR]``; it writes the sample record
``measured.csv``, ``comparison.csv`` and ``seat_psd.png`` to ``OUT_DIR`` (default
``out/compare_measurement``).

**The "measurement" here is synthetic**: a run of the model with a different seat (softer
and more damped than the CF700 default), sampled at 256 Hz, with sensor noise and an
offset added, written as a logger would write it (accelerations in g). It stands in for a
record of your own so that the example runs anywhere.
"""

import sys
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

import tractor_ride as tr

out = Path(sys.argv[1] if len(sys.argv) > 1 else "out/compare_measurement")
out.mkdir(parents=True, exist_ok=True)
road = tr.road.track("synthetic-100m")
G = 9.80665

# %%
# The measured record
# -------------------
# A CSV file whose header names every column with its unit; the first column is time. Units
# are converted to SI on reading (``g``, ``mm/s^2``, ``ms`` and the units of
# :mod:`tractor_ride.units` are known). Here it is made first (see above).

real_seat = tr.default_params().replace(**{"seat.stiffness": "40 kN/m",
                                           "seat.damping": "1900 N s/m"})
truth = tr.simulate(real_seat, road, speed=2.0, case="IV", valve9="closed", duration=30.0,
                    fs=256.0, channels=["seat_acc_z", "cabin_floor_acc_z"], states=False)
rng = np.random.default_rng(7)
noisy = {name: truth[name] + 0.05 * rng.standard_normal(truth.time.size) + 0.02
         for name in ("seat_acc_z", "cabin_floor_acc_z")}
with open(out / "measured.csv", "w", encoding="utf-8") as fh:
    fh.write("# synthetic record: seat and cabin floor, 2 m/s on synthetic-100m\n")
    fh.write("time [s],seat_acc_z [g],cabin_floor_acc_z [g]\n")
    np.savetxt(fh, np.column_stack([truth.time, noisy["seat_acc_z"] / G,
                                    noisy["cabin_floor_acc_z"] / G]),
               delimiter=",", fmt=["%.8f", "%.7g", "%.7g"])

time, measured, units = tr.spectra.load_record(out / "measured.csv", with_units=True)
print(f"{time.size} samples at {1 / (time[1] - time[0]):g} Hz; channels, converted to SI: "
      + ", ".join(f"{name} [{unit}]" for name, unit in units.items()))

# %%
# The run under the same conditions
# ---------------------------------
# Same road, speed, configuration and duration; the default CF700 seat. The output rate need
# not match the record's: :func:`~tractor_ride.comfort.records.compare` estimates each PSD at
# its own rate and interpolates the simulated one onto the measured grid.

res = tr.simulate(None, road, speed=2.0, case="IV", valve9="closed", duration=30.0, fs=200.0)

seat = tr.spectra.compare(time, measured["seat_acc_z"], res.time, res["seat_acc_z"],
                          segment=10.0, weighting="Wk", unit="m/s^2")
floor = tr.spectra.compare(time, measured["cabin_floor_acc_z"], res.time,
                           res["cabin_floor_acc_z"], segment=10.0, weighting="Wk",
                           unit="m/s^2")
table = pd.DataFrame({"seat": seat.to_series(), "cabin floor": floor.to_series()})
table.index = table.index.map({  # the summary's keys, with what they are and their units
    "measured_rms": "RMS, measured [m/s^2]",
    "simulated_rms": "RMS, simulated [m/s^2]",
    "rms_difference": "RMS difference, simulated - measured [m/s^2]",
    "rms_relative_difference": "RMS difference / measured RMS [-]",
    "measured_peak_frequency": "PSD peak, measured [Hz]",
    "simulated_peak_frequency": "PSD peak, simulated [Hz]",
    "measured_weighted_rms": "Wk-weighted RMS, measured [m/s^2]",
    "simulated_weighted_rms": "Wk-weighted RMS, simulated [m/s^2]"})
table.to_csv(out / "comparison.csv")
print(table.round(3).to_string())

# %%
# The RMS values are about the mean, so the sensor offset does not count; the peak
# frequencies are those of the largest PSD value within ``band`` (0.5-20 Hz by default), here
# the 2 Hz of the chassis on its tyres in both. The cabin floor agrees: the tractor below the
# seat is the same. The seat does not, and the PSDs say where: the ratio of simulated to
# measured power in frequency bands,

bands = [(0.5, 2.5), (2.5, 6.0), (6.0, 20.0)]
for lo, hi in bands:
    k = (seat.frequency >= lo) & (seat.frequency < hi)
    ratio = seat.simulated_psd[k].sum() / seat.measured_psd[k].sum()
    print(f"{lo:4.1f}-{hi:4.1f} Hz: simulated / measured power {ratio:.2f}")

# %%
# Below 2.5 Hz the two agree. Around the seat's resonance (the CF700 seat with its driver is
# tuned to 4 Hz) the model's seat passes more: the measured seat is softer and better damped.
# Above 6 Hz the record holds mostly the noise of its sensor. The seat transmissibility SEAT
# (eq. 33) of each says the same in one number (:func:`~tractor_ride.comfort.seat`):

fs_m = 1 / (time[1] - time[0])
seat_measured = tr.comfort.seat(measured["seat_acc_z"], measured["cabin_floor_acc_z"], fs_m)
print(f"SEAT measured {seat_measured:.3f}, simulated {res.comfort()['seat']:.3f}")

# %%
# The spectra
# -----------

fig, ax = plt.subplots(layout="constrained")
ax.semilogy(seat.frequency, seat.measured_psd, label="measured", color="0.3")
ax.semilogy(seat.frequency, seat.simulated_psd, label="model, CF700 seat", color="C3")
ax.set(xlim=(0, 20), xlabel="frequency [Hz]",
       ylabel="PSD of the seat acceleration [(m/s^2)^2/Hz]")
ax.legend()
fig.savefig(out / "seat_psd.png")

# %%
# Closing the gap
# ---------------
# With the seat parameters identified on a rig (:doc:`identify_rig`) the model follows the
# measurement; here we simply use the values the record was made with. What remains is the
# noise of the record and the random error of the spectral estimate.

fitted = tr.simulate(real_seat, road, speed=2.0, case="IV", valve9="closed", duration=30.0,
                     fs=200.0)
again = tr.spectra.compare(time, measured["seat_acc_z"], fitted.time, fitted["seat_acc_z"],
                           weighting="Wk", unit="m/s^2")
print(f"seat RMS difference: CF700 seat {100 * seat.summary['rms_relative_difference']:+.1f} %,"
      f" fitted seat {100 * again.summary['rms_relative_difference']:+.1f} %")
ax.semilogy(again.frequency, again.simulated_psd, label="model, fitted seat", color="C0",
            ls="--")
ax.legend()
fig
