"""Tests of the studies' spectral method (``sweep(..., method="spectral")``, ``optimise``).

References: each point's own ``tr.spectral.ride_spectrum`` (the study must give what a single
evaluation gives), the time-domain sweep of the same points on the same road (the confirming
runs must be exactly those), and the serial evaluation (the worker processes must not change
a number).
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

import tractor_ride as tr
from tractor_ride.errors import ParameterError
from tractor_ride.spectral import ride_spectrum
from tractor_ride.studies.spectral_study import run_spectral
from tractor_ride.studies.spectral_study import confirm_road

VARY = {"strut.orifice_diameter": ["1.5 mm", "3 mm"], "strut.accumulator_volume": ["0.3 L", "0.8 L"]}
KEYS = ("seat_wk_rms", "chassis_acc_pitch_rms", "front_tyre_dynamic_load_rms")


def test_spectral_sweep_rows_are_the_points_own_spectra():
    res = tr.studies.sweep(None, "C", 2.0, vary=VARY, valve9=["closed", "open"],
                           method="spectral")
    assert len(res) == 8 and (res.table["status"] == "ok").all()
    assert res.meta["method"] == "spectral" and "seat_vdv" not in res.table
    for _, row in res.table.iterrows():
        p = tr.default_params().replace(**{
            "strut.orifice_a_area": math.pi * row["strut.orifice_diameter"] ** 2 / 4,
            "strut.orifice_b_area": math.pi * row["strut.orifice_diameter"] ** 2 / 4,
            "strut.accumulator_a_volume": row["strut.accumulator_volume"],
            "strut.accumulator_b_volume": row["strut.accumulator_volume"]})
        s = ride_spectrum(p, "C", 2.0, valve9=row["valve9"])
        # the study starts each iteration from its neighbour's fixed point: the same fixed
        # point to the tolerance (1e-4 on the coefficients; the metrics far closer)
        for k in KEYS:
            assert row[k] == pytest.approx(s.metrics[k], rel=1e-4), k
        assert bool(row["valid"]) == s.valid


def test_confirmed_points_are_the_time_domain_runs_of_those_points():
    res = tr.studies.sweep(None, "C", 2.0, vary=VARY, method="spectral", confirm=2,
                           duration=20.0)
    conf = res.table[res.table["confirmed"]]
    assert len(conf) == 2
    # the two smallest seat Wk RMS of the flag-clear points
    ok = res.table[res.table["valid"]]
    assert set(conf.index) == set(ok.nsmallest(2, "seat_wk_rms").index)
    road = confirm_road("C", 2.0, 20.0)
    vary = [{"strut.orifice_diameter": r["strut.orifice_diameter"],
             "strut.accumulator_volume": r["strut.accumulator_volume"]} for _, r in conf.iterrows()]
    timed = tr.studies.sweep(None, road, 2.0, vary=vary, mode="list", duration=20.0)
    for (_, a), (_, b) in zip(conf.iterrows(), timed.table.iterrows()):
        for k in KEYS:
            assert a[f"{k}_time"] == b[k], k  # the same runs, bit for bit
        # and the spectral values near them (a 20-s run: a loose, not an accuracy, check)
        assert a["seat_wk_rms"] == pytest.approx(a["seat_wk_rms_time"], rel=0.15)


def test_worker_processes_give_the_serial_numbers():
    base = tr.default_params()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        items = [(base.replace(**{"strut.accumulator_a_volume": v,
                                  "strut.accumulator_b_volume": v}).to_dict(), 2.0, "IV")
                 for v in np.linspace(3e-4, 1e-3, 6)]
    spec = tr.spectral.road_spectrum("D")
    one = run_spectral(items, spec, jobs=1, chunk=2)
    two = run_spectral(items, spec, jobs=2, chunk=2)
    # the same chunks, the same warm starts, the same iterations: the same numbers but for
    # rounding (the workers' BLAS runs single-threaded, this process's may not; the iteration
    # carries the last bits' difference to about 2e-9, far inside its tolerance of 1e-4)
    for a, b in zip(one, two):
        assert a["iterations"] == b["iterations"]
        for k, v in a["metrics"].items():
            assert b["metrics"][k] == pytest.approx(v, rel=1e-7), k


def test_spectral_optimise_front_and_its_confirmation():
    res = tr.studies.optimise(None, "C", 2.0, pop_size=8, generations=2, method="spectral",
                              confirm=2, duration=20.0)
    assert res.meta["method"] == "spectral" and len(res.history) == 16
    assert {"valid", "p_max", "presliding"} <= set(res.history)
    conf = res.table[res.table["confirmed"]]
    assert len(conf) == 2
    assert np.all(np.isfinite(conf["seat_wk_rms_time"]))
    # the front is non-dominated in the spectral objectives
    f = res.table[["seat_wk_rms", "front_tyre_dynamic_load_rms"]].to_numpy()
    for i in range(len(f)):
        assert not np.any(np.all(f <= f[i], axis=1) & np.any(f < f[i], axis=1))


def test_a_tyre_load_is_judged_by_its_own_flag_in_the_ranking_and_the_front():
    # on class B at 1 m/s the open valve 9's seal sticks and its spectral front tyre loads come
    # out 18-21 % low with tyre_loads_valid raised (valid clear): ranked by the tyre load the
    # confirming runs are the points whose tyre flag is clear, and an optimisation of the tyre
    # load keeps the flagged designs out of its front (before: 14 of 14 front designs flagged,
    # their tyre loads 5-21 % below the time domain's)
    vary = {"strut.orifice_diameter": ["1.5 mm", "2.4 mm", "3.5 mm"]}
    res = tr.studies.sweep(None, "B", 1.0, vary=vary, valve9=["closed", "open"],
                           method="spectral", confirm=2, rank="front_tyre_dynamic_load_rms",
                           duration=20.0)
    t = res.table
    assert (~t["tyre_loads_valid"]).sum() >= 2 and t["valid"].all()
    assert t.loc[~t["tyre_loads_valid"], "front_tyre_dynamic_load_rms"].min() < \
        t.loc[t["tyre_loads_valid"], "front_tyre_dynamic_load_rms"].min()  # the flagged rank first
    assert t.loc[t["confirmed"], "tyre_loads_valid"].all() and t["confirmed"].sum() == 2
    opt = tr.studies.optimise(None, "B", 1.0, pop_size=12, generations=3, method="spectral")
    assert (~opt.history["tyre_loads_valid"]).any()
    assert len(opt.table) and opt.table["tyre_loads_valid"].all()


def test_spectral_method_refusals():
    with pytest.raises(ParameterError, match="method = 'fast'"):
        tr.studies.sweep(None, "C", 2.0, vary=VARY, method="fast")
    with pytest.raises(ParameterError, match="store"):
        tr.studies.sweep(None, "C", 2.0, vary=VARY, method="spectral", store="x.sqlite")
    with pytest.raises(ParameterError, match="rank"):
        tr.studies.sweep(None, "C", 2.0, vary=VARY, method="spectral", confirm=1, rank="nope")
    with pytest.raises(ParameterError, match="method"):
        tr.studies.optimise(None, "C", 2.0, method="fast")
    with pytest.raises(ParameterError, match="confirm = 2"):
        tr.studies.sweep(None, "synthetic-100m", 2.0, vary=VARY, confirm=2)
    # a value out of range is refused before any point, as with the time domain
    with pytest.raises(ParameterError, match="point 2 of 2"):
        tr.studies.sweep(None, "C", 2.0, vary={"strut.accumulator_volume": ["0.5 L", "-1 L"]},
                         method="spectral")


def test_a_failing_point_is_recorded_and_the_others_run():
    # one point's error (here a set-up without a static equilibrium: the strut's gas far too
    # soft) is its record's, not the chunk's
    from tractor_ride.spectral.roads import _for_model
    from tractor_ride.studies.spectral_study import spectral_chunk

    good = dict(tr.default_params())
    bad = dict(good, **{"strut.accumulator_a_precharge": 1e5, "strut.accumulator_b_precharge": 1e5})
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", tr.PlausibilityWarning)  # the soft gas, on purpose
        recs = spectral_chunk([(good, 2.0, "IV"), (bad, 2.0, "IV"), (good, 3.0, "IV")],
                              _for_model("C", "planar"), "planar", {})
    assert [r["status"] for r in recs] == ["ok", "error", "ok"]
    assert recs[1]["error"].split(":")[0].endswith("Error") and recs[1]["metrics"] == {}
