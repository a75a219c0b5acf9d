"""
Identify parameters from rig tests
==================================

The three rig tests of the paper's section 4, each turned into model parameters: a drop test
of the tyres (stiffness and damping from the free decay, eq. 26-28), base excitation of the
seat (stiffness and damping from the transmissibility, eq. 31) and a longitudinal tyre test
(slip stiffness and relaxation length, eq. 29-30). The results are written as a parameter
file for :func:`~tractor_ride.params.load_params`.

Run it as ``python examples/identify_rig.py [OUT_DIR]``; it writes ``drop.csv``,
``identified.toml`` and the three fit figures (``drop.png``, ``seat.png``, ``tyre.png``) to
``OUT_DIR`` (default ``out/identify_rig``).

**The records here are synthetic**: they are made in this script from known parameter
values (the CF700 set) plus seeded noise, so that the example needs no rig and shows how
close the identification comes to the values it started from. With real records, read the
CSV files your rig writes instead (:func:`~tractor_ride.identify.read_record`: a header of
``name [unit]`` cells, time first).
"""

import sys
from pathlib import Path

import numpy as np

import tractor_ride as tr
from tractor_ride import identify

out = Path(sys.argv[1] if len(sys.argv) > 1 else "out/identify_rig")
out.mkdir(parents=True, exist_ok=True)
rng = np.random.default_rng(2024)


def figure_of(drawn):
    """The figure of what a result's ``.plot()`` returned (an Axes or a Figure)."""
    return getattr(drawn, "figure", drawn)


true = tr.default_params()
G = 9.80665

# %%
# Drop test of the front tyres
# ----------------------------
# The front of the tractor, 1100 kg on the two front tyres, is lifted and dropped 40 mm; an
# accelerometer over the axle records the free fall, the impact and the decay. The synthetic
# record: free fall, then the exact free decay of a mass on the tyres' spring and damper about
# its static deflection, plus 2 % noise and an accelerometer offset. It is written in ``g``
# with time in milliseconds, as a logger might, to show that the units are converted on
# reading.

k, c, m = true["tyre_front.stiffness"], true["tyre_front.damping"], 1100.0
fs, t_contact, drop = 1000.0, 0.25, 0.04
t = np.arange(int(3.0 * fs)) / fs
wn, zeta = np.sqrt(k / m), c / (2 * np.sqrt(k * m))
wd, r = wn * np.sqrt(1 - zeta ** 2), zeta * wn
y0, v0 = m * G / k, -np.sqrt(2 * G * drop)   # above the static deflection, falling
tau = np.clip(t - t_contact, 0.0, None)
b = (v0 + r * y0) / wd
decay, cos, sin = np.exp(-r * tau), np.cos(wd * tau), np.sin(wd * tau)
y = decay * (y0 * cos + b * sin)
yd = decay * ((wd * b - r * y0) * cos - (r * b + wd * y0) * sin)
acc = np.where(t < t_contact, -G, -(k * y + c * yd) / m)
acc += 0.3 + 0.02 * np.abs(acc).max() * rng.standard_normal(t.size)

record = out / "drop.csv"
with open(record, "w", encoding="utf-8") as fh:
    fh.write("# synthetic drop test: front tyres, 1100 kg, 40 mm\ntime [ms],axle [g]\n")
    np.savetxt(fh, np.column_stack([t * 1e3, acc / G]), delimiter=",", fmt="%.6f")

dropped = identify.drop_test(record, mass="1100 kg", target="tyre_front")
print(f"stiffness {dropped.stiffness:9.0f} +- {dropped.stiffness_std:5.0f} N/m "
      f"  (made with {k:.0f})")
print(f"damping   {dropped.damping:9.1f} +- {dropped.damping_std:5.1f} N s/m (made with {c:.1f})")
print(f"the paper's log decrement: k = {dropped.log_decrement.stiffness:.0f} N/m, "
      f"c = {dropped.log_decrement.damping:.1f} N s/m")
figure_of(dropped.plot()).savefig(out / "drop.png")

# %%
# The default estimate (``method="fit"``) fits a damped sine to the whole decay; the paper's
# logarithmic decrement from the peaks is kept beside it. From a terminal:
# ``tractor-ride identify drop drop.csv --mass 1100 --target tyre_front``.
#
# Base excitation of the seat
# ---------------------------
# The seat with a 75 kg mass on it stands on a shaker; the base and the mass accelerations are
# recorded at one frequency after another (stepped sine). Synthetic: the exact steady state of
# the seat's spring and damper at each frequency, with 2 % noise on both channels. The paper
# averages eq. 31 over 4-8 Hz; steps outside the band are kept in the table but not averaged
# (``in_band``). One row per step: the transmissibility (amplitude ratio ``alpha`` and phase),
# the coherence of the two channels and the stiffness and damping that step gives.

k_s, c_s, m_s = true["seat.stiffness"], true["seat.damping"], 75.0
fs_s = 500.0
freqs = [3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 10.0]
base_records, mass_records = [], []
for f in freqs:
    ts = np.arange(int(6.0 * fs_s)) / fs_s
    h = identify.transmissibility(f, k_s, c_s, m_s)
    phase = rng.uniform(0, 2 * np.pi)
    base = 2.0 * np.cos(2 * np.pi * f * ts + phase)
    mass = 2.0 * abs(h) * np.cos(2 * np.pi * f * ts + phase + np.angle(h))
    base_records.append(base + 0.02 * base.std() * rng.standard_normal(ts.size))
    mass_records.append(mass + 0.02 * mass.std() * rng.standard_normal(ts.size))

seat = identify.base_excitation(base_records, mass_records, fs=fs_s, mass="75 kg",
                                band=(4, 8), target="seat")
steps = seat.to_frame().round(3).set_index("frequency [Hz]")  # and the std of each column
print(steps[["alpha [-]", "phase [rad]", "coherence [-]", "stiffness [N/m]",
             "damping [N s/m]", "in_band"]].to_string())
print(f"seat: k = {seat.stiffness:.0f} +- {seat.stiffness_std:.2g} N/m (made with {k_s:.0f}), "
      f"c = {seat.damping:.1f} +- {seat.damping_std:.2g} N s/m (made with {c_s:.0f})")
figure_of(seat.plot()).savefig(out / "seat.png")

# %%
# Longitudinal tyre test
# ----------------------
# The tyre runs at a constant 2 m/s while the slip is stepped; the longitudinal force follows
# each step with the relaxation time ``sigma / v`` (eq. 29). Synthetic: the exact response of
# eq. 29 to the slip steps (:func:`~tractor_ride.identify.relaxation_response`), with 2 %
# noise and a force offset.

speed, fs_l = 2.0, 200.0
C, sigma = true["tyre_front.slip_stiffness"], true["tyre_front.relaxation_length"]
tl = np.arange(int(20.0 * fs_l)) / fs_l
slip = np.repeat(rng.uniform(-0.05, 0.05, 20), int(fs_l))[: tl.size]
force = identify.relaxation_response(slip, 1 / fs_l, C, sigma / speed)
force += 150.0 + 0.02 * force.std() * rng.standard_normal(tl.size)

tyre = identify.longitudinal_tyre(tl, slip, force, speed="2 m/s", target="tyre_front")
print(f"slip stiffness {tyre.slip_stiffness:.0f} +- {tyre.slip_stiffness_std:.0f} N "
      f"(made with {C:.0f}), relaxation length {tyre.relaxation_length:.4f} +- "
      f"{tyre.relaxation_length_std:.2g} m (made with {sigma})")
print(f"eq. 30 at 2 m/s: k_x = {tyre.longitudinal_stiffness:.0f} N/m, "
      f"c_x = {tyre.longitudinal_damping:.0f} N s/m")
figure_of(tyre.plot()).savefig(out / "tyre.png")

# %%
# Into a parameter file
# ---------------------
# Each result gives its parameters as a fragment (``to_params()``, SI values under the
# project's dotted names); :func:`~tractor_ride.identify.params_toml` merges fragments into
# one TOML text that :func:`~tractor_ride.params.load_params` reads as overrides of the
# defaults.

text = identify.params_toml(dropped, seat, tyre)
(out / "identified.toml").write_text(text, encoding="utf-8")
print(text)
identified = tr.load_params(out / "identified.toml")
for name, value in identified.changed().items():
    print(f"{name:32s} {value:12.6g}  (default {true[name]:.6g})")
