"""Controlled runs in studies (tr.control in simulate_many, sweep and optimise; docs/model.md
section 16): the law's gains as axes, each study run against the same run through tr.simulate,
the inputs hash, the store, and the refusals before any run."""

from __future__ import annotations

import pytest

import tractor_ride as tr
from tractor_ride import control, studies
from tractor_ride.errors import ParameterError
from tractor_ride.studies.executor import Settings
from tractor_ride.studies.keys import inputs_hash

ROAD = tr.road.iso8608("D", length=25.0, seed=2)
DUR = 6.0
METRICS = ("seat_wk_rms", "front_tyre_dynamic_load_rms", "strut_deflection_rms")


def _alone(law, **kw):
    """The run of a study point through tr.simulate, with a study's solver and channels."""
    res = tr.simulate(None, ROAD, 2.0, case="IV", duration=DUR, control=law,
                      solver=studies.study_solver(), channels=tr.metric_channels("IV"),
                      states=False, **kw)
    return res.comfort()


def test_a_sweep_of_the_gain_runs_each_point_as_tr_simulate_does():
    # reference: each point run alone through tr.simulate with the same law; the study goes
    # through the same core run, so the metrics agree to the last bits
    res = studies.sweep(None, ROAD, 2.0, {"control.gain": [0.0, "6 kN s/m"]},
                        control=control.Skyhook(), duration=DUR)
    assert list(res.table["control.gain"]) == [0.0, 6000.0]
    assert (res.table["status"] == "ok").all()
    for gain, (_, row) in zip((0.0, 6000.0), res.table.iterrows()):
        ref = _alone(control.Skyhook(gain))
        for m in METRICS:
            assert row[m] == pytest.approx(ref[m], rel=1e-12), (gain, m)
    # and the gain changes the ride: the stiffer skyhook moves the strut less
    assert res.table["strut_deflection_rms"].iloc[1] < res.table["strut_deflection_rms"].iloc[0]
    assert res.meta["control"]["law"] == "skyhook"


def test_a_levelled_study_with_a_lift_runs_each_point_with_both():
    lift = control.Lift(at=1.0, stroke="40 mm", duration=1.0)
    lev = control.Levelling("2 L/min")
    res = studies.sweep(None, ROAD, 2.0, {"strut.accumulator_volume": ["0.5 L"]},
                        levelling=lev, events=[lift], duration=DUR)
    ref = tr.simulate(None, ROAD, 2.0, case="IV", duration=DUR, levelling=lev, events=[lift],
                      solver=studies.study_solver(), channels=tr.metric_channels("IV"),
                      states=False).comfort()
    plain = studies.sweep(None, ROAD, 2.0, {"strut.accumulator_volume": ["0.5 L"]}, duration=DUR)
    row = res.table.iloc[0]
    for m in METRICS:
        assert row[m] == pytest.approx(ref[m], rel=1e-12), m
    assert row["seat_wk_rms"] != plain.table["seat_wk_rms"].iloc[0]


def test_the_control_keys_the_run_and_an_uncontrolled_key_is_unchanged():
    p = tr.default_params().to_dict()
    plain = inputs_hash(p, 2.0, "IV", "road", Settings())
    assert inputs_hash(p, 2.0, "IV", "road", Settings(control=None, events=None)) == plain
    sky = Settings(control=control.Skyhook())
    keys = {plain, inputs_hash(p, 2.0, "IV", "road", sky),
            inputs_hash(p, 2.0, "IV", "road", sky, (("gain", 3000.0),)),
            inputs_hash(p, 2.0, "IV", "road", sky, (("gain", 3000.5),)),
            inputs_hash(p, 2.0, "IV", "road", Settings(control=control.Groundhook())),
            inputs_hash(p, 2.0, "IV", "road", Settings(control=control.Control(control.Skyhook(), rate=200))),
            inputs_hash(p, 2.0, "IV", "road", Settings(levelling=control.Levelling())),
            inputs_hash(p, 2.0, "IV", "road", Settings(events=[control.Lift()]))}
    assert len(keys) == 8


def test_a_controlled_sweep_resumes_from_its_store(tmp_path):
    store = tmp_path / "s.sqlite"
    kw = dict(control=control.Groundhook(), duration=DUR, store=str(store))
    first = studies.sweep(None, ROAD, 2.0, {"control.gain": [1000.0, 2000.0]}, **kw)
    again = studies.sweep(None, ROAD, 2.0, {"control.gain": [1000.0, 2000.0, 3000.0]}, **kw)
    assert first.meta["runs"]["computed"] == 2
    assert again.meta["runs"]["stored"] == 2 and again.meta["runs"]["computed"] == 1
    assert list(again.table["seat_wk_rms"].iloc[:2]) == list(first.table["seat_wk_rms"])


def test_simulate_many_takes_one_control_per_set():
    sets = [tr.default_params(), tr.default_params().replace(**{"seat.driver_mass": 80.0})]
    laws = [control.Skyhook(2000.0), control.Passive(0.3)]
    runs = tr.simulate_many(sets, ROAD, 2.0, case="IV", duration=DUR, control=laws,
                            solver=studies.study_solver())
    for p, law, res in zip(sets, laws, runs):
        ref = tr.simulate(p, ROAD, 2.0, case="IV", duration=DUR, control=law,
                          solver=studies.study_solver())
        assert res.comfort()["seat_wk_rms"] == pytest.approx(ref.comfort()["seat_wk_rms"], rel=1e-12)
        assert res.meta["control"]["law"] == law.name
    with pytest.raises(ParameterError, match="one per set"):
        tr.simulate_many(sets, ROAD, 2.0, duration=DUR, control=laws[:1])
    bad = tr.simulate_many(sets, ROAD, 2.0, case="III", duration=DUR, control=laws[0], errors="return")
    assert all("front suspension" in str(b) for b in bad)


def test_an_optimisation_searches_the_gain():
    res = studies.optimise(None, ROAD, 2.0, variables={"control.gain": (0.0, 8000.0)},
                           pop_size=4, generations=2, duration=DUR, control=control.Skyhook())
    assert len(res.history) == 8 and (res.history["status"] == "ok").all()
    assert res.history["control.gain"].between(0.0, 8000.0).all()
    best = res.table.sort_values("seat_wk_rms").iloc[0]
    ref = _alone(control.Skyhook(float(best["control.gain"])))
    assert best["seat_wk_rms"] == pytest.approx(ref["seat_wk_rms"], rel=1e-12)


@pytest.mark.parametrize("kw, match", [
    (dict(vary={"control.alpha": [0.2]}, control=control.Skyhook()), "skyhook has no alpha"),
    (dict(vary={"control.gain": [1e3]}), "the study has no control"),
    (dict(vary={"control.gain": [1e3]}, control=control.Skyhook(), case="III"), "front suspension"),
    (dict(vary={"seat.driver_mass": [80.0]}, control=lambda t, s: [1.0, 1.0]), "built-in law"),
    (dict(vary={"seat.driver_mass": [80.0]}, events=[control.Lift()], case="II"), "implement"),
    (dict(vary={"control.gain": ["3 mm"]}, control=control.Skyhook()), "control.gain"),
])
def test_a_controlled_study_is_refused_before_any_run(kw, match, tmp_path):
    store = tmp_path / "never.sqlite"
    with pytest.raises(ParameterError, match=match):
        studies.sweep(None, ROAD, 2.0, kw.pop("vary"), duration=DUR, store=str(store), **kw)
    assert not store.exists() or len(studies.Store(str(store))) == 0


def test_simulate_many_runs_a_controller_of_ones_own_one_run_at_a_time():
    # a stateful controller shared by every set: its runs must not interleave (each resets it)
    class LowPass:
        def reset(self):
            self.t, self.u = -1.0, 1.0

        def step(self, t, signals):
            assert t > self.t  # time never goes back within a run
            self.t = t
            self.u += 0.2 * ((0.3 if signals[0, 2] > 0 else 1.0) - self.u)
            return [self.u, self.u]

    law = control.Control(LowPass(), rate=200.0)
    runs = tr.simulate_many([None] * 4, ROAD, 2.0, case="IV", duration=DUR, control=law)
    values = [r.comfort()["seat_wk_rms"] for r in runs]
    assert len(set(values)) == 1


def test_the_reports_control_section_compares_one_set_up_against_its_passive_axle():
    # runs of another model, road or speed, or a first run that is not the passive axle, are
    # refused (the section labelled whatever came first as the passive axle)
    from tractor_ride.plots.report import Report
    from tractor_ride.plots.report_sections import control_section

    road = tr.road.iso8608("D", length=30.0, seed=3)
    run = dict(case="IV", duration=3.0, fs=200.0)
    passive = tr.simulate(None, road, 2.0, control=control.Passive(1.0), **run)
    sky = tr.simulate(None, road, 2.0, control=control.Skyhook("8 kN s/m"), **run)
    fast = tr.simulate(None, road, 3.0, control=control.Skyhook("8 kN s/m"), **run)
    with pytest.raises(ParameterError, match="compare runs of one set-up"):
        control_section(Report("x"), {"passive": passive, "skyhook": fast})
    with pytest.raises(ParameterError, match="the passive axle"):
        control_section(Report("x"), {"skyhook": sky, "passive": passive})
    control_section(Report("x"), {"passive": passive, "skyhook": sky})


