"""
Read the HTML report
====================

``tractor-ride report`` (and ``tractor-ride demo``, which the README's ``make demo`` runs)
writes one self-contained HTML file: every table and figure is inside it, so it can be mailed
or archived with a study. This guide builds a small report from Python, lists its sections and
shows what each one holds, drawing the same figures here.

Run it as ``python examples/read_report.py [OUT_DIR]``; it writes ``report.html`` and
``sections.txt`` to ``OUT_DIR`` (default ``out/read_report``). The runs are cut to 6 s at
200 Hz to keep the example quick; the command line runs the whole track at 500 Hz unless told
otherwise.
"""

import html as html_text
import re
import sys
import textwrap
from pathlib import Path

import tractor_ride as tr
from tractor_ride import plots, studies

out = Path(sys.argv[1] if len(sys.argv) > 1 else "out/read_report")
out.mkdir(parents=True, exist_ok=True)

# %%
# Making a report
# ---------------
# From a terminal::
#
#     tractor-ride report --out out/report                    # cases I-IV at 2 m/s, closed valve 9
#     tractor-ride report --params my.toml --speed 3 --valve9 open --out out/report
#     tractor-ride report --sweep out/fig13/figure13.csv --out out/report   # with a sweep
#
# In Python, :func:`tr.report.build_report <tractor_ride.plots.report.build_report>` takes the
# results to show; each one given adds its section.

params = tr.default_params()
road = tr.road.track("synthetic-100m")
run = dict(duration=6.0, fs=200.0)

cases = studies.cases(params, road, 2.0, valve9="closed", **run)
modes = tr.modes(params, case="IV", valve9="closed")
sweep = studies.sweep(params, road, 1.21, vary={"strut.orifice_diameter": ["1.5 mm", "3 mm"]},
                      **run)
spatial = tr.simulate(params, road, speed=2.0, case="IV", valve9="closed", model="spatial", **run)
path = tr.report.build_report(
    out / "report.html", params=params, cases=cases, road=road, modes=modes,
    sweeps={"orifice": sweep}, spatial=spatial,
    inputs={"road": road.name, "speed [m/s]": 2.0, "valve 9": "closed", "duration [s]": 6.0})
print(f"{path.name}: {path.stat().st_size / 1e6:.1f} MB")

# %%
# Its sections, as listed at the top of the report, and the captions of its tables and figures:

html = path.read_text(encoding="utf-8")
lines = []
for part in re.split(r"<h2 id='s\d+'>", html)[1:]:
    title = html_text.unescape(part[:part.index("</h2>")])
    captions = [html_text.unescape(c) for c in
                re.findall(r"<(?:figcaption|caption)>(.*?)</(?:figcaption|caption)>", part)]
    lines.append(title)
    lines += [textwrap.fill(c, 92, initial_indent="    ", subsequent_indent="      ")
              for c in captions]
(out / "sections.txt").write_text("\n".join(lines) + "\n", encoding="utf-8")
print("\n".join(lines))

# %%
# What each section shows
# -----------------------
# **Inputs.** What the report was made from: road, speed, valve 9, duration, and the
# parameter file (``default CF700 set`` when none was given).
#
# **Cases I-IV (Table 2).** The four configurations of the paper's section 5: (I) neither
# cabin nor front-axle suspension and no implement, (II) cabin suspension, (III) cabin
# suspension and implement, (IV) all three. First the model's Table 2 columns, the RMS of the
# seat acceleration, the chassis longitudinal, vertical and pitch accelerations [m/s^2,
# rad/s^2], the front and rear dynamic tyre loads [N] and SEAT [-]; then the paper's Table 2,
# the relative difference (model - paper) / paper, and the further metrics (Wk-weighted seat
# RMS, VDV, MTVV, crest factor, strut deflection RMS [m]) with each run's status. The paper's
# test track is not published and the built-in track is a stand-in, so the comparison is one of
# magnitudes and of the trends between cases, not of numbers (:doc:`/validation`).
#
# **Comfort and daily exposure.** For each case the driver's seat on the vertical axis: the
# Wk-weighted RMS a_w and the reaction ISO 2631-1 Annex C.2.3 gives it, the crest factor, the
# VDV of the run, and the daily exposure A(8) and VDV of the day for the daily exposure time
# (``--hours``, default 8 h) with the verdict of Directive 2002/44/EC (below the action
# value, above it, above the limit value).
#
# **Loads, tyre lift-off and strut travel.** Per case the static axle loads [kN], the RMS of
# the dynamic loads [kN] and as a share of the static load, and the time each tyre carried no
# load [s]; for case IV the largest compression and extension of the front-axle strut against
# its free travel to each stop [mm], the share of the travel used and the stop strikes.
#
# **Time histories and spectra.** The Table 2 columns as bars, model against paper, then
# Figure 10, the time histories of seat, cabin, chassis and implement for case IV, and
# Figure 11, the PSDs of those accelerations for all four cases on log axes:

plots.plot_cases(cases)

# %%
plots.figure10(cases.responses["IV"])

# %%
plots.figure11(cases.responses, log=True)

# %%
# **Solver and accuracy.** Per case the integration method, its tolerances, the largest
# step, the steps accepted and rejected, the right-hand-side evaluations, the switches of the
# force laws located (a tyre landing or lifting off, the strut reaching a stop or reversing)
# and the wall time, with what the default tolerances cost in accuracy (:doc:`/model`,
# section 8).
#
# **Spatial model: seat vibration in three axes** (with a spatial run, ``spatial=``; the
# demo has one). The three-axis exposure of the seat per axis (weighting, a_w, factor k,
# A(8), VDV, SEAT) and its vector sums against the limit values, then the seat and cabin
# floor in x, y and z, their PSDs and the roll accelerations
# (:doc:`/howto/spatial_two_tracks` goes through them). The first of those figures:

plots.figure_three_axis(spatial)

# %%
# **Road.** Length, elevation RMS and the ISO 8608 fit (roughness Gd(n0) at 0.1 cycles/m,
# waviness, class) of the road, its elevation against distance and its PSD drawn over the ISO
# 8608 class bands A-H:

plots.plot_profile(road)

# %%
plots.plot_profile_psd(road)

# %%
# **Modes of the linearised model.** Natural frequencies [Hz] and damping ratios [-] of the
# model linearised about its static equilibrium (:func:`~tractor_ride.linear.modes`), with the
# coordinate each mode moves most, and the mode shapes. The modes in which the driver moves
# most (``driver_z``) are those the seat metrics feel; the Wk weighting is largest between
# about 4 and 12 Hz:

table = modes.to_dataframe().round(3).rename(columns={"damping ratio": "damping ratio [-]"})
table.index = range(1, len(table) + 1)  # mode 1, 2, ...
print(table.to_string())
plots.plot_modes(modes)

# %%
# **Sweep <name>** (one section per sweep given, from ``--sweep FILE``: a sweep's CSV, Parquet
# table or SQLite store). The eight panels of the paper's Figures 13-15 against the varied
# parameter, valve 9 closed against open (Figure 12 for a sweep over speed), and the table of
# the points:

plots.figure_sweep(sweep)

# %%
# **Optimisation: Pareto front** (with ``--pareto FILE``): the front of
# ``tractor-ride optimise`` and its table.
#
# **Parameters used.** Every parameter with its symbol, SI value, unit and source; the rows
# changed from the default CF700 set are marked, so a report states exactly which machine it
# describes.
#
# **Validation.** The project's ``docs/validation.md`` (:doc:`/validation`) as it stood when the
# report was made: what was checked, against what, with what result. Where the package is
# installed without its source tree, the report says so instead.
