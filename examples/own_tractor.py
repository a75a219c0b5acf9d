"""
Set up your own tractor's parameters
====================================

Start from the CF700 set of the paper, change what differs on your tractor in a TOML file with
units, check the file, and compare the two machines on the same road.

Run it as ``python examples/own_tractor.py [OUT_DIR]``; it writes ``my_tractor.toml``,
``params_full.toml`` and ``comparison.csv`` to ``OUT_DIR`` (default ``out/own_tractor``).
The values of "my tractor" below are an illustration, not the data of a real machine.
"""

import contextlib
import sys
import textwrap
from pathlib import Path

import pandas as pd

import tractor_ride as tr
from tractor_ride.cli import main as tractor_ride_command

out = Path(sys.argv[1] if len(sys.argv) > 1 else "out/own_tractor")
out.mkdir(parents=True, exist_ok=True)

# %%
# Every parameter, with its unit and source
# -----------------------------------------
# ``tractor-ride params`` prints the whole set as commented TOML (``--out FILE`` writes it);
# :func:`~tractor_ride.params.dump_params` gives the same text in Python. Each entry names the
# paper's symbol, the SI unit and the source: ``Table 1``, ``derived`` or ``assumed`` with the
# reason. A copy of this file is the easiest template for your own.

full = tr.dump_params()
(out / "params_full.toml").write_text(full, encoding="utf-8")
print("\n".join(full.splitlines()[:10] + ["..."]))
spec = tr.params.SCHEMA["seat.stiffness"]
print("\n" + textwrap.fill(f"{spec.name}: {spec.default:g} {spec.unit} ({spec.source}): "
                           f"{spec.note}", 96, subsequent_indent="    "))

# %%
# Overrides in a TOML file
# ------------------------
# A parameter file holds only what differs from the defaults, grouped in ``[section]`` tables
# as in the full listing. Values are SI numbers or text with a unit (``"63 mm"``, ``"5.5 MPa"``,
# ``"0.7 L"``, ``"38 kN/m"``); an orifice *area* may be given as a diameter (``"2.0 mm"``).

toml_text = """\
# my tractor: a heavier front end, a larger strut, a softer seat (illustrative values)
[chassis]
mass = "3100 kg"
front_axle_distance = "1450 mm"

[axle]
mass = "180 kg"

[strut]
piston_diameter = "63 mm"
rod_diameter = "36 mm"
accumulator_a_volume = "0.7 L"
accumulator_b_volume = "0.7 L"
accumulator_a_precharge = "5.5 MPa"
accumulator_b_precharge = "5.5 MPa"
orifice_a_area = "2.0 mm"     # a diameter: the area is pi d^2 / 4
orifice_b_area = "2.0 mm"

[seat]
stiffness = "38 kN/m"
"""
path = out / "my_tractor.toml"
path.write_text(toml_text, encoding="utf-8")

mine = tr.load_params(path)
changed = mine.changed()
print(f"{len(mine)} parameters, {len(changed)} changed from the defaults (SI values):")
print(pd.DataFrame({"value": [f"{v:.6g}" for v in changed.values()],
                    "unit": [tr.params.SCHEMA[k].unit for k in changed]},
                   index=list(changed)).to_string())

# %%
# The same check from the command line, ``tractor-ride params --validate my_tractor.toml``,
# lists what the file changes against the defaults:

with contextlib.chdir(out):  # run from the file's folder, as you would
    tractor_ride_command(["params", "--validate", "my_tractor.toml"])

# %%
# What a mistake looks like
# -------------------------
# A bad file never yields a parameter set: :func:`~tractor_ride.params.load_params` raises
# :class:`~tractor_ride.errors.ParameterError` (or its subclass
# :class:`~tractor_ride.errors.UnitError`) naming the key, the value, the unit and what is
# allowed. A typing error in a name gets the closest names.

mistakes = {
    "a misspelt name": {"strut": {"piston_diam": "63 mm"}},
    "a wrong unit": {"strut": {"piston_diameter": "63 kg"}},
    "a value out of range": {"seat": {"stiffness": -38000}},
    "parameters that contradict each other": {"strut": {"rod_diameter": "70 mm"}},
}
for what, overrides in mistakes.items():
    try:
        tr.load_params(overrides)
    except tr.ParameterError as exc:  # one line; wrapped here to fit the page
        print(f"{what}:\n" + textwrap.fill(f"{type(exc).__name__}: {exc}", 96,
                                            initial_indent="  ", subsequent_indent="    "))

# %%
# A set-up that loads but cannot stand still is refused when a model is built, before any
# integration: here the precharge is above the pressure the static front load gives, so the
# accumulators would sit on their stops (:class:`~tractor_ride.errors.EquilibriumError`).

try:
    tr.build(mine.replace(**{"strut.accumulator_a_precharge": "12 MPa"}))
except tr.TractorRideError as exc:
    print(textwrap.fill(f"{type(exc).__name__}: {exc}", 96, subsequent_indent="    "))

# %%
# In Python, :meth:`~tractor_ride.params.Params.replace` derives a copy with some values
# changed (units allowed), and a mapping works as well as a file:

softer = mine.replace(**{"seat.stiffness": "30 kN/m"})
also = tr.load_params({"seat.stiffness": "30 kN/m"}, base=mine)
print(softer == also)

# %%
# The two machines side by side
# -----------------------------
# Natural frequencies of the linearised models first (:func:`~tractor_ride.linear.modes`),
# then a short run of each over the built-in track (10 s at 200 Hz to keep the example quick;
# drop ``duration`` and ``fs`` for the whole track at the default 500 Hz).

both = {"CF700": tr.modes(tr.default_params()).to_dataframe(),
        "my tractor": tr.modes(mine).to_dataframe()}
modes = pd.concat({name: m[["|lambda|/2pi [Hz]", "damping ratio", "dominant coordinate"]]
                   for name, m in both.items()}, axis=1)
modes.index = modes.index + 1
print(modes.round(3).to_string())

# %%
road = tr.road.track("synthetic-100m")
runs = {"CF700": tr.default_params(), "my tractor": mine}
table = pd.DataFrame({label: tr.simulate(p, road, speed=2.0, case="IV", valve9="closed",
                                         duration=10.0, fs=200.0).comfort()
                      for label, p in runs.items()})
table["change [%]"] = 100 * (table["my tractor"] / table["CF700"] - 1)
table.to_csv(out / "comparison.csv")
print(table.rename(index=tr.comfort.metric_label).to_string(float_format=lambda v: f"{v:.4g}"))
