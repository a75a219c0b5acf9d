"""What a run records: channel selection, the core's lean outputs, the states on or off."""

import math

import numpy as np
import pytest

import tractor_ride as tr
from tractor_ride.errors import ModelError

# a rough road at a brisk speed: tyre lift-off and strut stops occur within the run
ROAD = tr.road.iso8608("F", length=30.0, seed=3)
# the channels the core computes from its lean outputs (crates/ride-core/src/outputs.rs)
LEAN = ("seat_acc_z", "cabin_floor_acc_z", "cabin_acc_z", "cabin_acc_pitch", "chassis_acc_x",
        "chassis_acc_z", "chassis_acc_pitch", "implement_acc_z", "implement_acc_pitch",
        "front_tyre_load", "rear_tyre_load", "front_tyre_dynamic_load", "rear_tyre_dynamic_load",
        "front_tyre_longitudinal_force", "rear_tyre_longitudinal_force", "strut_deflection",
        "strut_velocity", "accumulator_a_volume", "accumulator_b_volume", "implement_x_acc")


@pytest.mark.parametrize("case,valve9", [("I", "closed"), ("II", "closed"), ("III", "closed"),
                                         ("IV", "closed"), ("IV", "open")])
def test_lean_outputs_are_the_full_outputs(case, valve9):
    full = tr.simulate(None, ROAD, 3.0, case=case, valve9=valve9, duration=6.0)
    wanted = [c for c in LEAN if c in full.channels]
    lean = tr.simulate(None, ROAD, 3.0, case=case, valve9=valve9, duration=6.0, channels=wanted,
                       states=False)
    assert list(lean.channels) == wanted
    assert lean.meta["solver"]["n_steps"] == full.meta["solver"]["n_steps"]
    for name in wanted:
        scale = math.sqrt(np.mean(full[name] ** 2)) or 1.0
        np.testing.assert_allclose(lean[name], full[name], rtol=0, atol=1e-12 * scale, err_msg=name)
    if case == "IV":  # the run left the smooth regime: a tyre off the ground, a stop touched
        assert lean.meta["solver"]["n_switches"] > 0


def test_a_selection_with_other_channels_takes_the_full_outputs_in_its_order():
    full = tr.simulate(None, ROAD, 3.0, duration=3.0)
    names = ["strut_force", "seat_acc_z", "lift_rod_force"]
    sel = tr.simulate(None, ROAD, 3.0, duration=3.0, channels=names)
    assert list(sel.channels) == names
    for name in names:
        np.testing.assert_array_equal(sel[name], full[name])
    assert set(sel.states) == set(tr.model.STATE_NAMES)
    np.testing.assert_array_equal(sel.states["axle_z"], full.states["axle_z"])
    assert list(tr.simulate(None, ROAD, 3.0, duration=1.0, channels="seat_acc_z").channels) == ["seat_acc_z"]


def test_metric_channels_are_lean_and_give_the_same_metrics():
    assert set(tr.METRIC_CHANNELS) <= set(LEAN)
    full = tr.simulate(None, ROAD, 3.0, duration=6.0)
    lean = tr.simulate(None, ROAD, 3.0, duration=6.0, channels=tr.METRIC_CHANNELS, states=False)
    assert lean.comfort() == full.comfort()


def test_states_off_and_selection_errors():
    res = tr.simulate(None, ROAD, 3.0, duration=1.0, channels=["seat_acc_z"], states=False)
    assert res.states == {}
    with pytest.raises(ModelError, match="axle_z"):
        res.channel("axle_z")
    with pytest.raises(ModelError, match="unknown 'seat_acc'"):
        tr.simulate(None, ROAD, 3.0, duration=1.0, channels=["seat_acc"])
    with pytest.raises(ModelError, match="strut_force not recorded in this configuration"):
        tr.simulate(None, ROAD, 3.0, case="I", duration=1.0, channels=["seat_acc_z", "strut_force"])
    with pytest.raises(ModelError, match="empty selection"):
        tr.simulate(None, ROAD, 3.0, duration=1.0, channels=[])
    assert tr.channels_of("I") == [c for c in tr.CHANNELS if c in tr.simulate(None, ROAD, 3.0, case="I", duration=0.5).channels]


def test_simulate_many_records_the_selection():
    p = tr.default_params()
    runs = tr.simulate_many([p, p.replace(**{"seat.stiffness": 40e3})], ROAD, 3.0, duration=2.0,
                            channels=tr.METRIC_CHANNELS, states=False)
    single = tr.simulate(p, ROAD, 3.0, duration=2.0)
    assert all(list(r.channels) == list(tr.METRIC_CHANNELS) and r.states == {} for r in runs)
    np.testing.assert_array_equal(runs[0]["seat_acc_z"], single["seat_acc_z"])
    assert not np.array_equal(runs[1]["seat_acc_z"], single["seat_acc_z"])
