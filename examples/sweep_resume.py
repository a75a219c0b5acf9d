"""
Run and resume a parameter sweep, locally and on a Dask cluster
===============================================================

A sweep runs one simulation per point of a grid of parameter values and keeps the metrics of
each run. With a ``store`` (one SQLite file) every finished run is committed as it finishes,
so a sweep that was stopped, or run again with more points, computes only what is missing;
with ``cluster=`` the same sweep runs on a Dask cluster.

Run it as ``python examples/sweep_resume.py [OUT_DIR]``; it writes ``sweep.sqlite`` and
``sweep.csv`` to ``OUT_DIR`` (default ``out/sweep_resume``). The runs are cut to 8 s at
200 Hz so that the example takes seconds; a study of the paper runs the whole track
(``tr.studies.preset("figure13")``, ``tractor-ride sweep --preset figure13``).
"""

import sys
from pathlib import Path

import tractor_ride as tr
from tractor_ride import plots
from tractor_ride.progress import ProgressBar

out = Path(sys.argv[1] if len(sys.argv) > 1 else "out/sweep_resume")
out.mkdir(parents=True, exist_ok=True)
store = out / "sweep.sqlite"
store.unlink(missing_ok=True)  # start afresh each time the example runs

# %%
# A sweep on this machine
# -----------------------
# ``vary`` maps parameter names to lists of values (SI numbers or text with units). Linked
# names set several parameters from one value: ``strut.orifice_diameter`` sets the orifice
# areas of valves 6 and 8 from one diameter (:data:`~tractor_ride.studies.LINKED`). The points
# are the product of the lists and of the valve-9 settings: here 3 x 2 = 6 runs. The runs of a
# sweep record only the channels of their metrics and use the tolerances chosen for metrics
# (:func:`~tractor_ride.studies.study_solver`).

road = tr.road.track("synthetic-100m")
study = dict(params=None, road=road, speed=1.21, case="IV",
             vary={"strut.orifice_diameter": ["1.5 mm", "2.4 mm", "3.5 mm"]},
             valve9=["closed", "open"], duration=8.0, fs=200.0, store=store)

first = tr.studies.sweep(**study, progress=ProgressBar("sweep", stream=sys.stdout))
print(first)
cols = ["strut.orifice_diameter", "valve9", "seat_wk_rms", "front_tyre_dynamic_load_rms",
        "status", "stored"]
shown = first.table[cols].assign(**{"strut.orifice_diameter":  # [m] in the table
                                    1e3 * first.table["strut.orifice_diameter"]})
shown.columns = ["orifice diameter [mm]", "valve 9", tr.comfort.metric_label("seat_wk_rms"),
                 tr.comfort.metric_label("front_tyre_dynamic_load_rms"), "status", "stored"]
print(shown.round(3).to_string())

# %%
# The table names its columns by key (``strut.orifice_diameter`` in m, the metrics as in
# :meth:`~tractor_ride.response.Response.comfort`); printed here with their labels and units
# (:func:`~tractor_ride.comfort.metric_label`). ``stored`` is False for every row: each run was computed in this call. A failed point (a
# value out of range, a set-up without static equilibrium, a solver failure) would be a row
# with ``status == "error"`` and its message in ``error``; the sweep goes on.
#
# Resuming
# --------
# The key of a run in the store is the hash of everything that fixes it: the complete
# parameter set, speed, case, road, duration, sample rate and solver options
# (:func:`~tractor_ride.studies.inputs_hash`). The same sweep again finds every run in the
# store and computes nothing:

again = tr.studies.sweep(**study)
print(f"{int((~again.table['stored']).sum())} runs computed, "
      f"{int(again.table['stored'].sum())} taken from the store")
assert again.table["stored"].all()
assert again.table["seat_wk_rms"].equals(first.table["seat_wk_rms"])

# %%
# A sweep that was killed half way resumes the same way: what was committed is kept. A point
# added to the grid computes only the new runs (two here, the new diameter with valve 9 closed
# and open):

study["vary"] = {"strut.orifice_diameter": ["1.5 mm", "2.4 mm", "3.5 mm", "4 mm"]}
more = tr.studies.sweep(**study)
print(f"{int((~more.table['stored']).sum())} runs computed, "
      f"{int(more.table['stored'].sum())} taken from the store")

# %%
# On a Dask cluster
# -----------------
# ``cluster=`` takes the address of a Dask scheduler (``"tcp://host:8786"``) or a
# ``distributed.Client``; the chunks of runs are sent to its workers, which need
# ``tractor_ride`` installed. The results are the same bit for bit (the core is deterministic
# and a run does not depend on where it ran), so runs computed on the cluster and runs
# computed locally share one store.
#
# Here a small cluster on this machine stands in for a real one: two workers in this process,
# listening on the loopback address only.

from distributed import LocalCluster

with LocalCluster(n_workers=2, threads_per_worker=1, processes=False, protocol="tcp://",
                  host="127.0.0.1", dashboard_address="127.0.0.1:0") as cluster:
    print(f"scheduler on {cluster.scheduler_address.rsplit(':', 1)[0]}, "
          f"{len(cluster.workers)} workers")
    study["vary"] = {"strut.orifice_diameter": ["1.5 mm", "2.4 mm", "3.5 mm", "4 mm", "1 mm"]}
    on_dask = tr.studies.sweep(**study, cluster=cluster.scheduler_address)
    print(f"on the cluster: {int((~on_dask.table['stored']).sum())} runs computed, "
          f"{int(on_dask.table['stored'].sum())} taken from the store")
    resumed = tr.studies.sweep(**study, cluster=cluster.scheduler_address)
    print(f"again: {int((~resumed.table['stored']).sum())} runs computed")
    assert resumed.table["stored"].all()

# %%
# From a terminal the same study is
# ``tractor-ride sweep --vary strut.orifice_diameter=1mm,1.5mm,2.4mm,3.5mm,4mm
# --valve9 closed,open --speed 1.21 --duration 8 --fs 200 --out out/sweep``
# (add ``--cluster tcp://host:8786``); it keeps its store in the ``--out`` folder and resumes
# from it.
#
# The results
# -----------
# :attr:`~tractor_ride.studies.SweepResult.table` is a pandas DataFrame, one row per point;
# the store itself can be read back at any time, also while a sweep is running, with
# :meth:`tr.studies.Store(path).load() <tractor_ride.studies.Store.load>`.

resumed.to_csv(out / "sweep.csv")
with tr.studies.Store(store) as st:
    print(f"{len(st)} runs in {store.name}")
ax = plots.figure_sweep(resumed)

# %%
# A note on the numbers: the runs here are 8 s long, too short for converged metrics, and the
# paper's study runs the whole track. With valve 9 closed the seat acceleration has a minimum
# at an intermediate orifice; with it open smaller orifices ride better
# (:doc:`/validation`).
