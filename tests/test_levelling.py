"""Level control and the changes during a run (tr.control.Levelling, Lift, FrontLoad;
docs/model.md section 16): the pump's oil conserved in the circuit, the level restored with the
gas volume of the gas law, both assemblies, the relief, the lift stroke."""

from __future__ import annotations

import math

import numpy as np
import pytest

import tractor_ride as tr
from tractor_ride import control
from tractor_ride.errors import ModelError, ParameterError

FLAT = tr.road.flat(100.0)
LOAD = control.FrontLoad(at=5.0, force="3 kN", duration=1.0)
RUN = dict(case="IV", duration=30.0, fs=100.0)


@pytest.fixture(scope="module")
def levelled():
    return tr.simulate(None, FLAT, 2.0, levelling=control.Levelling(), events=[LOAD], **RUN)


def test_without_level_control_the_load_compresses_the_strut():
    res = tr.simulate(None, FLAT, 2.0, events=[LOAD], **RUN)
    s = res["strut_deflection"]
    # 3 kN more on the strut over its stiffness at rest: about 12 mm (the gas spring's rate
    # with valve 9 closed; docs/validation.md)
    assert 0.010 < s[-1] < 0.014
    assert res["strut_force"][-1] - res["strut_force"][0] == pytest.approx(3000.0, rel=0.02)


def test_the_pump_oil_stays_in_the_circuit(levelled):
    # reference: conservation of the oil on chamber 1's side, -A_1 ds - dV_A = the pumped volume
    p = levelled.meta["params"]
    a1 = math.pi * p["strut.piston_diameter"] ** 2 / 4
    ch, rec = levelled.channels, levelled.control
    pumped = float(np.sum(rec.pump["strut"]) / 100.0)  # the flow over each 10-ms period
    moved = -a1 * (ch["strut_deflection"][-1] - ch["strut_deflection"][0]) \
        - (ch["accumulator_a_volume"][-1] - ch["accumulator_a_volume"][0])
    assert pumped > 0 and moved == pytest.approx(pumped, rel=1e-6)


def test_the_level_is_restored_with_the_gas_volume_of_the_gas_law(levelled):
    p = levelled.meta["params"]
    ch, rec = levelled.channels, levelled.control
    # back within the dead band, the pump stopped for the last 15 s
    assert abs(ch["strut_deflection"][-1]) < 0.005
    assert np.all(rec.pump["strut"][rec.time > 15.0] == 0.0)
    # reference: at rest p_1 = p_A, so p_A A_1 - p_B A_2 = the strut's hydraulic force, and
    # the gas follows p V^n = p_0 V_0^n from the rest state
    d, dr = p["strut.piston_diameter"], p["strut.rod_diameter"]
    a1, a2 = math.pi * d ** 2 / 4, math.pi * (d ** 2 - dr ** 2) / 4
    p_a = (ch["strut_hydraulic_force"][-1] + ch["accumulator_b_pressure"][-1] * a2) / a1
    v_a = ch["accumulator_a_volume"][0] * (ch["accumulator_a_pressure"][0] / p_a) ** (1 / p["strut.polytropic_exponent"])
    assert ch["accumulator_a_volume"][-1] == pytest.approx(v_a, rel=1e-4)
    # the levelling time: the oil the gas law asks for at the level (the gas volume at the
    # load's pressure with p_B as at rest) over the pump's 1 L/min, and at most 0.3 s more for
    # the overshoot the 1-Hz sensor lets through (1.3 mm, 0.15 s)
    p_level = (ch["strut_hydraulic_force"][-1] + ch["accumulator_b_pressure"][0] * a2) / a1
    v_level = ch["accumulator_a_volume"][0] * (ch["accumulator_a_pressure"][0] / p_level) ** (1 / p["strut.polytropic_exponent"])
    need = (ch["accumulator_a_volume"][0] - v_level) / (1e-3 / 60)  # [s]
    on = rec.time[rec.pump["strut"] != 0]
    pumping = on[-1] - on[0] + 0.01
    assert need < pumping < need + 0.3, (need, pumping)
    assert 5.0 < on[0] < 6.0


def test_the_spatial_model_levels_both_cylinders():
    two = tr.road.iso8608_two_track("A", length=100.0, seed=1)
    res = tr.simulate(None, two, 2.0, model="spatial", levelling=control.Levelling(), events=[LOAD], **RUN)
    rec = res.control
    left, right = (float(np.sum(rec.pump[c]) / 100.0) for c in ("left", "right"))
    planar = float(np.sum(tr.simulate(None, FLAT, 2.0, levelling=control.Levelling(), events=[LOAD], **RUN).control.pump["strut"]) / 100.0)
    # one pump for the axle: each cylinder's circuit takes about half the planar strut's oil
    assert left + right == pytest.approx(planar, rel=0.1)
    assert left == pytest.approx(right, rel=0.1)
    assert abs(rec.level["left"][-1]) < 0.005 and abs(rec.level["right"][-1]) < 0.005


def test_the_relief_stops_the_pump():
    low = control.Levelling(relief="12 MPa")  # below the pressure the load needs (13.3 MPa)
    res = tr.simulate(None, FLAT, 2.0, levelling=low, events=[LOAD], **RUN)
    q = res.control.pump["strut"]
    assert np.any(res.control.level["strut"] > 0.005)  # it was asked to level ...
    assert np.all(q <= 0.0) and res["strut_deflection"][-1] > 0.010  # ... and pumped nothing in


def test_a_lift_stroke_raises_the_links_and_keeps_the_rod_load():
    lift = control.Lift(at=5.0, stroke="50 mm", duration=2.0)
    res = tr.simulate(None, FLAT, 2.0, events=[lift], **RUN)
    psi = res.states["lower_link_angle"]
    assert psi[0] == 0.0 and psi[-1] < -0.1  # the links rotate (raised)
    # the rod carries the same static load before and after
    assert res["lift_rod_force"][-1] == pytest.approx(res["lift_rod_force"][0], rel=1e-3)
    # with level control both assemblies run the lift
    for model, road in (("planar", FLAT), ("spatial", tr.road.iso8608_two_track("A", length=100.0, seed=1))):
        r = tr.simulate(None, road, 2.0, model=model, levelling=control.Levelling(),
                        events=[lift], **RUN)
        assert r.meta["events"][0]["Lift"]["stroke"] == 0.05
        assert set(r.control.pump) == ({"strut"} if model == "planar" else {"left", "right"})


def test_levelling_and_events_are_refused_where_they_cannot_act():
    with pytest.raises(ModelError, match="no strut to level"):
        tr.simulate(None, FLAT, 2.0, case="II", duration=3.0, levelling=control.Levelling())
    with pytest.raises(ModelError, match="needs the implement"):
        tr.simulate(None, FLAT, 2.0, case="II", duration=3.0, events=[control.Lift()])
    with pytest.raises(ModelError, match="front suspension"):
        tr.simulate(None, FLAT, 2.0, case="III", duration=3.0, events=[control.FrontLoad()])
    with pytest.raises(ModelError, match="one of each"):
        tr.simulate(None, FLAT, 2.0, duration=3.0, events=[control.Lift(), control.Lift()])
    with pytest.raises(ParameterError, match="flow"):
        control.Levelling(flow=0)
    with pytest.raises(ParameterError, match="stroke"):
        control.Lift(stroke="1 m")
    assert control.Levelling(flow="6 L/min").flow == pytest.approx(1e-4)
    with pytest.raises(ParameterError, match="rate"):
        control.Levelling(rate="20 kHz")
    # a change after the run's end changes nothing: it warns
    with pytest.warns(tr.PlausibilityWarning, match="after the run's end"):
        tr.simulate(None, FLAT, 2.0, duration=3.0, fs=200.0, events=[control.FrontLoad(at=10.0)])


@pytest.mark.parametrize("flow, missing", [("0.5 L/min", 2e-5), ("0.5 L/min", -1.5e-5), ("1 L/min", 3e-5)])
def test_an_unlevelled_start_is_levelled_with_the_oil_it_lacks(flow, missing):
    # the run starts at the design pose with `missing` m^3 of oil less than the levelled fill
    # in accumulator A's circuit (its gas that much larger; negative: too much oil). The pump
    # restores the fill: its net volume is the deficit plus the oil of the strut's final
    # offset from its level, A_1 s_end (closed form of the oil balance with the pressures back
    # at rest; it leaves out the rod side's small change of pressure: measured 0.3 %, 6 % and
    # 1.5 % of the deficit for the three cases)
    res = tr.simulate(None, tr.road.iso8608("A", length=60, seed=1), 2.0, case="IV", duration=20.0,
                      levelling=control.Levelling(flow, dead_band="5 mm"),
                      initial_state={"accumulator_a_volume": missing})
    rec = res.control
    net = float(np.sum(rec.pump["strut"] * np.diff(np.append(rec.time, 20.0))))
    s_end = float(res["strut_deflection"][res.time > 16.0].mean())
    a1 = math.pi * 0.05 ** 2 / 4
    assert abs(net - (missing - a1 * s_end)) < 0.1 * abs(missing)
    assert abs(s_end) < 5e-3  # back inside the dead band
    assert np.all(rec.pump["strut"][rec.time > 10.0] == 0.0)  # and the pump has stopped


def test_a_relief_below_the_rest_pressure_is_refused_and_the_rate_recorded_is_the_loops():
    # a relief at or below accumulator A's 11.7 MPa at rest: the pump could never deliver (the
    # strut stayed 12 mm down after a 3-kN load, without a word)
    with pytest.raises(ParameterError, match="at or below accumulator A's pressure at rest"):
        tr.simulate(None, FLAT, 2.0, levelling=control.Levelling(relief="5 MPa"), **RUN)
    # an unlevelled start in text with a unit: refused with the reason (it said "must be finite")
    with pytest.raises(ModelError, match="SI unit"):
        tr.simulate(None, FLAT, 2.0, levelling=control.Levelling(),
                    initial_state={"accumulator_a_volume": "0.05 L"}, **RUN)
    # with a controller the pump updates at the controller's rate, and meta says so
    res = tr.simulate(None, FLAT, 2.0, case="IV", duration=3.0, levelling=control.Levelling(),
                      control=control.Control(control.Passive(1.0), rate="1 Hz"))
    assert res.meta["levelling"]["rate"] == 1.0 and np.all(np.diff(res.control.time) == 1.0)


def test_a_levelling_loop_that_hunts_warns():
    # rule "levelling hunts": 10 L/min after a 3-kN load on class A cycles the strut about its
    # level (the pump on at 69 % of the updates, 51 reversals, strut deflection RMS 9.7 mm);
    # the default 1 L/min levels the same load in 7 % of them without a reversal (2.0 mm)
    import warnings

    road = tr.road.iso8608("A", length=100.0, seed=1)
    with pytest.warns(tr.PlausibilityWarning, match="the loop hunts") as got:
        fast = tr.simulate(None, road, 2.0, duration=30.0, levelling=control.Levelling("10 L/min"),
                           events=[LOAD])
    q = fast.control.pump["strut"]
    sign = np.sign(q[q != 0])
    assert f"reversed {int(np.count_nonzero(sign[1:] != sign[:-1]))} times" in str(got[0].message)
    with warnings.catch_warnings():
        warnings.simplefilter("error", tr.PlausibilityWarning)
        slow = tr.simulate(None, road, 2.0, duration=30.0, levelling=control.Levelling(), events=[LOAD])
    assert np.std(fast["strut_deflection"]) > 3 * np.std(slow["strut_deflection"])


def test_a_lift_beyond_the_linkages_reach_warns():
    # rule "lift stroke": 300 mm stretch the rod to 42 times its static force (the links do
    # not rise that far); 150 mm end 4 % above it (with a peak of twice it while lifting)
    flat = tr.road.flat(40.0)
    with pytest.warns(tr.PlausibilityWarning, match="beyond what the linkage can reach"):
        tr.simulate(None, flat, 2.0, case="IV", duration=12.0,
                    events=[control.Lift(at=5.0, stroke="300 mm", duration=2.0)])
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error", tr.PlausibilityWarning)
        r = tr.simulate(None, flat, 2.0, case="IV", duration=12.0,
                        events=[control.Lift(at=5.0, stroke="150 mm", duration=2.0)])
    assert r["lift_rod_force"][-1] < 1.1 * r["lift_rod_force"][0]
    # a step of 50 mm (duration 0) peaks at 40 times from its speed, not its stroke: the
    # message says so (it advised a shorter stroke); over 0.5 s the same stroke does not warn
    with pytest.warns(tr.PlausibilityWarning, match="the lift is fast"):
        tr.simulate(None, flat, 2.0, case="IV", duration=12.0,
                    events=[control.Lift(at=5.0, stroke="50 mm", duration=0.0)])
    with warnings.catch_warnings():
        warnings.simplefilter("error", tr.PlausibilityWarning)
        tr.simulate(None, flat, 2.0, case="IV", duration=12.0,
                    events=[control.Lift(at=5.0, stroke="50 mm", duration=0.5)])
