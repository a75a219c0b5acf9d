"""
Load a measured profile or a two-strip track from a CSV file
============================================================

Read road elevations measured on your own test track, in the units they were measured in,
check what was read, and drive the model over them.

Run it as ``python examples/load_track.py [OUT_DIR]``; it writes the two sample files it reads,
``my_track.csv`` and ``my_profile.csv``, and ``track_psd.png`` to ``OUT_DIR`` (default
``out/load_track``). The "measured" elevations are made here from a seeded ISO 8608 road so
that the example needs no data; with your own file, skip the first step.
"""

import contextlib
import sys
import textwrap
from pathlib import Path

import numpy as np

import tractor_ride as tr
from tractor_ride import plots

out = Path(sys.argv[1] if len(sys.argv) > 1 else "out/load_track")
out.mkdir(parents=True, exist_ok=True)

# %%
# The file format
# ---------------
# A plain-text table, comma-, semicolon-, tab- or whitespace-separated. Lines starting with
# ``#`` are comments. The first other line names every column *with its unit in brackets*;
# lengths may be in m, cm, mm, um or km, and each column is converted to metres as it is read.
# A two-strip track needs ``left`` and ``right`` columns; a single profile an ``elevation``
# (or ``z``, ``height``) column. The distance column may be left out when a comment
# ``# spacing = 50 mm`` gives a fixed spacing. The full list of accepted column names is in
# :mod:`tractor_ride.road.files`.
#
# Here are two such files: a 60 m track in millimetres, and a profile without a distance
# column.

left = tr.road.iso8608("C", length=60.0, dx=0.05, seed=11)
right = tr.road.iso8608("C", length=60.0, dx=0.05, seed=12)
x = left.distance
lines = ["# my test track (here: made from two ISO 8608 class C roads)",
         "distance [m], left [mm], right [mm]"]
lines += [f"{xi:.2f}, {zl * 1e3:.2f}, {zr * 1e3:.2f}"
          for xi, zl, zr in zip(x, left.elevation, right.elevation)]
(out / "my_track.csv").write_text("\n".join(lines) + "\n", encoding="utf-8")

lines = ["# a single profile on a fixed spacing", "# spacing = 50 mm", "height [cm]"]
lines += [f"{z * 100:.3f}" for z in left.elevation]
(out / "my_profile.csv").write_text("\n".join(lines) + "\n", encoding="utf-8")
print("\n".join((out / "my_track.csv").read_text().splitlines()[:4] + ["..."]))

# %%
# Reading
# -------
# :func:`~tractor_ride.road.load_track` returns a :class:`~tractor_ride.road.Track`, whose
# ``elevation`` is the mean of the two strips: the planar model has no roll, so it is driven
# by the heave part of the two wheel tracks. :func:`~tractor_ride.road.load_profile` returns a
# :class:`~tractor_ride.road.Profile`. Both record where the data came from in ``meta``.

track = tr.road.load_track(out / "my_track.csv", detrend="linear")
profile = tr.road.load_profile(out / "my_profile.csv")
print(f"{track.name}: {track.length:g} m, {track.distance.size} points, "
      f"spacing {track.spacing * 1e3:.0f} mm, RMS {track.rms * 1e3:.2f} mm")
print("units read:", ", ".join(f"{col} [{unit}]" for col, unit in track.meta["units"].items()))
print(f"{profile.name}: {profile.length:g} m, RMS {profile.rms * 1e3:.2f} mm")

# %%
# ``detrend="linear"`` removes a slope (a survey without a level reference); ``dx=`` resamples
# to a uniform spacing; ``min_length=`` refuses a file shorter than the run needs.
#
# What was read: the ISO 8608 class of the mean strip, fitted to its PSD in one-third-octave
# bands, and the figure the report draws.

fit = tr.road.estimate_iso8608(track)
print(f"Gd(n0) = {fit.gd_n0 * 1e6:.0f}e-6 m^3, waviness {fit.waviness:.2f}, "
      f"class {fit.road_class}")
for side in ("left", "right"):
    print(f"{side} strip: class {tr.road.estimate_iso8608(track.strip(side)).road_class}")
ax = plots.plot_profile_psd(track)
ax.figure.savefig(out / "track_psd.png")

# %%
# Two independent strips partly cancel in their mean, so the mean strip, which is what the
# planar model feels, is smoother than either strip and its class can come out lower.
#
# A bad file
# ----------
# Every problem raises :class:`~tractor_ride.errors.RoadError` naming the file, the line and
# what is wrong, for example a header without units or distances that do not increase:

bad = out / "bad_track.csv"
for text in ("distance, left, right\n0, 0, 0\n",
             "distance [m], left [mm], right [mm]\n0.0, 1, 2\n0.1, 1, 2\n0.1, 2, 3\n0.2, 1, 1\n"):
    bad.write_text(text, encoding="utf-8")
    try:
        with contextlib.chdir(out):  # the file as you would name it, from its folder
            tr.road.load_track("bad_track.csv")
    except tr.RoadError as exc:  # one line; wrapped here to fit the page
        print(textwrap.fill(f"RoadError: {exc}", 96, subsequent_indent="    "))
bad.unlink()

# %%
# Driving the model over it
# -------------------------
# A profile or a track is passed to :func:`~tractor_ride.model.simulate` as it is; the front
# wheel runs over it at the forward speed and the rear wheel follows a wheelbase later. By
# default the run lasts until the rear axle has left the profile. For more control,
# :func:`~tractor_ride.road.wheel_inputs` builds the wheel inputs explicitly, for instance
# with the tyre's contact length smoothing short wavelengths (enveloping) or with one strip
# only.

res = tr.simulate(None, track, speed=3.0, case="IV", valve9="closed", fs=200.0)
print(res)
for key, value in res.comfort().items():
    if key.startswith("seat"):
        print(f"{tr.comfort.metric_label(key):28s} {value:.3f}")

# %%
# The planar model is driven by the mean strip. The spatial model (``model="spatial"``) puts
# each strip under its own wheels, so the difference between them rolls the tractor; see
# :ref:`sphx_glr_howto_spatial_two_tracks.py` for its three-axis exposure.

both = tr.road.wheel_inputs(track, 3.0, 2.188, strip="both")
print(f"front wheels: left and right inputs differ by "
      f"{np.std(both.front_left - both.front_right) * 1e3:.1f} mm RMS")
spatial = tr.simulate(None, track, speed=3.0, case="IV", model="spatial", fs=200.0, duration=8.0)
print(f"spatial run: seat lateral RMS {np.std(spatial.channels['seat_acc_y']):.3f} m/s^2")

params = tr.default_params()
wheelbase = params["chassis.front_axle_distance"] + params["chassis.rear_axle_distance"]
wheels = tr.road.wheel_inputs(track, speed=3.0, wheelbase=wheelbase, contact_length=0.25)
smooth = tr.simulate(params, wheels, speed=3.0, case="IV", valve9="closed", fs=200.0)
print(f"seat Wk RMS: point contact {res.comfort()['seat_wk_rms']:.3f} m/s^2, "
      f"0.25 m contact {smooth.comfort()['seat_wk_rms']:.3f} m/s^2")

# %%
# A profile of your own can also be built in memory from arrays in metres,
# ``tr.Profile(distance=x, elevation=z)`` or ``tr.Track.from_strips(x, left, right)``, and
# written back with units by ``Profile.to_csv``.

print(np.allclose(tr.Track.from_strips(x, left.elevation, right.elevation).elevation,
                  tr.road.load_track(out / "my_track.csv").elevation, atol=1e-5))
