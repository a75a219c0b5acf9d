"""Model-level verification: energy conservation, static equilibrium, determinism, batches,
errors. References are conservation laws and closed forms, not the core's own numbers."""

import math

import numpy as np
import pytest

import tractor_ride as tr
from tractor_ride import _core
from tractor_ride.errors import EquilibriumError, ModelError, ParameterError, SolverError
from tractor_ride.model import STATE_NAMES, build
from tractor_ride.road import WheelInputs

CASES = ["I", "II", "III", "IV"]


def flat_inputs(duration, speed=2.0):
    n = int(duration / 0.01) + 4
    return WheelInputs(dt=0.01, front=np.zeros(n), rear=np.zeros(n), duration=duration, speed=speed)


def total_mass(params, case):
    sw = tr.switches_for(case)
    m = params["chassis.mass"] + params["axle.mass"] + params["cabin.mass"] + params["seat.driver_mass"]
    if sw["implement"]:
        m += params["implement.mass"] + params["hitch.lower_link_mass"] + params["hitch.upper_link_mass"]
    return m


@pytest.mark.parametrize("case", CASES)
def test_static_tyre_loads_carry_the_total_weight(case):
    p = tr.default_params()
    eq = build(p, case=case).equilibrium()
    weight = total_mass(p, case) * p["gravity.g"]
    assert eq["front_tyre_load"] + eq["rear_tyre_load"] == pytest.approx(weight, rel=1e-12)


def test_static_moment_balance_of_the_bare_tractor():
    # case II without implement: moments about the rear contact point by hand
    p = tr.default_params()
    eq = build(p, case="II").equilibrium()
    g = p["gravity.g"]
    lf, lr = p["chassis.front_axle_distance"], p["chassis.rear_axle_distance"]
    spacing = p["cabin.front_mount_x"] + p["cabin.rear_mount_x"]
    arm_f = spacing * p["cabin.front_mount_arm"] / (p["cabin.front_mount_arm"] + p["cabin.rear_mount_arm"])
    x_cab = p["cabin.front_mount_x"] - arm_f
    x_seat = x_cab - p["seat.position"]
    moment = (p["chassis.mass"] * lr + p["axle.mass"] * (lf + lr) + p["cabin.mass"] * (x_cab + lr)
              + p["seat.driver_mass"] * (x_seat + lr)) * g
    assert eq["front_tyre_load"] == pytest.approx(moment / (lf + lr), rel=1e-12)
    assert eq["seat_force"] == pytest.approx(p["seat.driver_mass"] * g, rel=1e-12)


def test_strut_static_state():
    p = tr.default_params()
    eq = build(p, case="IV").equilibrium()
    a_rod = math.pi * p["strut.rod_diameter"] ** 2 / 4
    assert eq["strut_pressure"] == pytest.approx(eq["strut_force"] / a_rod, rel=1e-12)
    # isothermal: p V = p0 V0
    assert eq["strut_pressure"] * eq["accumulator_a_volume"] == pytest.approx(
        p["strut.accumulator_a_precharge"] * p["strut.accumulator_a_volume"], rel=1e-12)
    assert eq["strut_force"] == pytest.approx(eq["front_tyre_load"] - p["axle.mass"] * p["gravity.g"], rel=1e-12)


def test_pitch_stiffness_has_the_tyre_forces_under_the_hubs():
    """docs/model.md section 2: the contact stays under the hub. The pitch stiffness of case I
    (rigid cabin and axle) by hand: for a vertical force F at chassis point p, K += F p_z +
    p_x dF/dphi; tyres at their hubs (p_z = r - h_b), the bodies' weights at their centres, the
    seat spring on the cabin floor. A contact fixed at the ground point below the hub at rest
    would give F_0 (-h_b) instead of F_0 (r - h_b): 21.7 kN m/rad less."""
    p = tr.default_params()
    lin = tr.linearise(p, case="I")
    m = build(p, case="I")
    eq = m.equilibrium()
    nq = sum(1 for s in lin.states if s in STATE_NAMES[:8])
    act = [STATE_NAMES.index(s) for s in lin.states[:nq]]
    mass = np.asarray(m.core.mass_matrix(m.core.initial_state()))[np.ix_(act, act)]
    k = -mass @ lin.A[nq:2 * nq, :nq]
    i = lin.states.index("chassis_pitch")
    g, hb = p["gravity.g"], p["chassis.cg_height"]
    rf, rr = p["tyre_front.radius"], p["tyre_rear.radius"]
    lf, lr = p["chassis.front_axle_distance"], p["chassis.rear_axle_distance"]
    spacing = p["cabin.front_mount_x"] + p["cabin.rear_mount_x"]
    arm_f = spacing * p["cabin.front_mount_arm"] / (p["cabin.front_mount_arm"] + p["cabin.rear_mount_arm"])
    x_seat = p["cabin.front_mount_x"] - arm_f - p["seat.position"]
    want = (p["tyre_front.stiffness"] * lf ** 2 + p["tyre_rear.stiffness"] * lr ** 2
            + eq["front_tyre_load"] * (rf - hb) + eq["rear_tyre_load"] * (rr - hb)
            - p["axle.mass"] * g * (rf - hb) - p["cabin.mass"] * g * p["cabin.cg_height"]
            + p["seat.stiffness"] * x_seat ** 2 - p["seat.driver_mass"] * g * p["cabin.mount_height"])
    assert k[i, i] == pytest.approx(want, rel=1e-8)
    shift = eq["front_tyre_load"] * rf + eq["rear_tyre_load"] * rr
    assert shift == pytest.approx(21.74e3, rel=1e-3)


@pytest.mark.parametrize("case", CASES)
@pytest.mark.parametrize("valve9", ["closed", "open"])
def test_equilibrium_stays_at_rest_on_a_flat_road(case, valve9):
    res = tr.simulate(None, flat_inputs(3.0), 2.0, case=case, valve9=valve9, duration=3.0, fs=100.0)
    acc = [c for c in res.channels if "_acc_" in c or c == "implement_x_acc"]
    assert len(acc) >= 7
    worst = max(float(np.max(np.abs(res.channels[c]))) for c in acc)
    assert worst < 1e-6
    assert np.max(np.abs(res["front_tyre_dynamic_load"])) < 1e-6


def energy_history(res, core):
    states = np.vstack([res.states[n] for n in STATE_NAMES])
    return np.array([core.energy(np.ascontiguousarray(states[:, k])) for k in range(states.shape[1])])


@pytest.mark.parametrize("case", ["II", "III", "IV"])
def test_energy_is_conserved_without_losses(case):
    lossless = dict(damping=False, friction=False, orifice_losses=False, tyre_relaxation=False)
    kick = {"chassis_vel_z": 0.08, "chassis_vel_pitch": 0.05, "cabin_vel_z": -0.05,
            "cabin_vel_pitch": 0.04, "driver_vel_z": 0.1, "axle_vel_z": 0.1, "lower_link_rate": 0.02,
            "chassis_vel_x": 0.05}
    sw = tr.switches_for(case, **lossless)
    kick = {k: v for k, v in kick.items()
            if not ((k.startswith("axle") and not sw["front_suspension"])
                    or (k.startswith("cabin") and not sw["cabin_suspension"])
                    or (k.startswith("lower_link") and not sw["implement"]))}
    solver = tr.SolverOptions(rtol=1e-11, atol=1e-14, h_max=0.01)
    res = tr.simulate(None, flat_inputs(10.0), 2.0, case=case, duration=10.0, fs=50.0,
                      solver=solver, initial_state=kick, **lossless)
    core = build(None, case=case, **lossless).core
    e = energy_history(res, core)
    assert e[0] > 1.0  # the kick put about a joule or more into the system
    assert np.max(np.abs(e - e[0])) / e[0] < 1e-6
    # and the motion is not trivial: the strut or the chassis really moved
    assert np.std(res["chassis_acc_z"]) > 0.01


@pytest.mark.parametrize("case", ["II", "IV"])
def test_energy_is_conserved_through_tyre_lift_off(case):
    """A kick that throws the front tyre off the ground (4-11 % of the run): the tyre's
    longitudinal element is cut off the ground, its input with its force (docs/model.md section
    3), so the conservative system keeps its energy through the flights."""
    lossless = dict(damping=False, friction=False, orifice_losses=False, tyre_relaxation=False)
    kick = {"chassis_vel_z": 0.5, "chassis_vel_pitch": 0.3, "chassis_vel_x": 0.3}
    solver = tr.SolverOptions(rtol=1e-11, atol=1e-14, h_max=0.01)
    res = tr.simulate(None, flat_inputs(5.0), 2.0, case=case, duration=5.0, fs=200.0,
                      solver=solver, initial_state=kick, **lossless)
    off = res["front_tyre_load"] <= 0.0
    assert 0.02 < off.mean() < 0.5
    assert np.all(res["front_tyre_longitudinal_force"][off] == 0.0)
    e = energy_history(res, build(None, case=case, **lossless).core)
    assert np.max(np.abs(e - e[0])) / e[0] < 1e-8


def test_the_longitudinal_tyre_force_vanishes_off_the_ground():
    """ISO 8608 class F at 3 m/s: the front tyre leaves the ground for about 15 % of the run;
    there its longitudinal force is zero, on the ground it is not."""
    road = tr.road.iso8608("F", length=40.0, seed=3)
    res = tr.simulate(None, road, 3.0, case="IV")
    for wheel in ("front", "rear"):
        off = res[f"{wheel}_tyre_load"] <= 0.0
        fx = res[f"{wheel}_tyre_longitudinal_force"]
        assert np.all(fx[off] == 0.0)
        assert np.count_nonzero(fx[~off]) >= np.count_nonzero(~off) - 1  # e = 0 at the start
    assert res["front_tyre_load"].size * 0.05 < np.count_nonzero(res["front_tyre_load"] <= 0.0)


def test_a_run_holds_the_chambers_at_the_cavitation_pressure():
    """docs/model.md section 4, "Cavitation": with valve 9 open and 1-mm orifices on a class-F
    road at 3 m/s the front tyre leaves the ground and the falling axle extends the strut until
    its force vanishes, which with one pressure in both chambers means p -> 0: the chambers
    cavitate (the laws alone gave -0.76 MPa). The pressures stay at or above p_v, the cavities
    open and close, and the oil is conserved up to the residual of each closing."""
    p = tr.default_params().replace(**{"strut.orifice_a_area": "1 mm", "strut.orifice_b_area": "1 mm"})
    res = tr.simulate(p, tr.road.iso8608("F", length=40.0, seed=3), 3.0, case="IV", valve9="open")
    pv = p["strut.cavitation_pressure"]
    c1, c2 = res.states["chamber_1_cavity_volume"], res.states["chamber_2_cavity_volume"]
    assert res["chamber_1_pressure"].min() >= pv and res["chamber_2_pressure"].min() >= pv
    assert np.mean(c1 > 1e-8) > 0.01 and np.mean(res["chamber_1_pressure"] == pv) > 0.01
    closings = np.count_nonzero(np.diff((c1 > 1e-8).astype(int)) == -1) + np.count_nonzero(np.diff((c2 > 1e-8).astype(int)) == -1)
    assert closings >= 2
    a1, a2 = math.pi * 0.05 ** 2 / 4, math.pi * (0.05 ** 2 - 0.032 ** 2) / 4
    oil = (res.states["accumulator_a_volume"] + res.states["accumulator_b_volume"] + (a1 - a2) * res["strut_deflection"]
           + c1 + c2)
    assert np.ptp(oil) < 1.1e-8 * closings + 2e-8


def test_losses_dissipate_energy():
    kick = {"chassis_vel_z": 0.08, "axle_vel_z": 0.1}
    res = tr.simulate(None, flat_inputs(3.0), 2.0, case="IV", duration=3.0, fs=50.0, initial_state=kick)
    e = energy_history(res, build(None, case="IV").core)
    assert np.all(np.diff(e) <= 1e-9 * e[0])
    assert e[-1] < 0.1 * e[0]


def test_runs_are_bit_identical_and_batches_match_single_runs():
    road = tr.road.iso8608("C", length=12.0, seed=3)
    p = tr.default_params()
    p2 = p.replace(**{"strut.orifice_a_area": "2 mm", "strut.orifice_b_area": "2 mm"})
    a = tr.simulate(p, road, 2.0, duration=4.0, fs=200.0)
    b = tr.simulate(p, road, 2.0, duration=4.0, fs=200.0)
    many = tr.simulate_many([p, p2, p], road, 2.0, duration=4.0, fs=200.0)
    single2 = tr.simulate(p2, road, 2.0, duration=4.0, fs=200.0)
    for name in a.channels:
        assert np.array_equal(a[name], b[name])
        assert np.array_equal(a[name], many[0][name])
        assert np.array_equal(a[name], many[2][name])
        assert np.array_equal(single2[name], many[1][name])
    assert not np.array_equal(a["seat_acc_z"], many[1]["seat_acc_z"])


def test_result_object():
    road = tr.road.iso8608("C", length=8.0, seed=1)
    res = tr.simulate(None, road, 2.0, duration=2.0, fs=100.0)
    assert res.time[0] == 0.0 and res.time[-1] == pytest.approx(2.0)
    assert np.allclose(np.diff(res.time), 0.01)
    df = res.to_dataframe()
    assert list(df.columns) == list(res.channels)
    assert res.meta["case"] == "IV" and res.meta["solver"]["n_accepted"] > 0
    for required in ["seat_acc_z", "cabin_floor_acc_z", "cabin_acc_z", "cabin_acc_pitch", "chassis_acc_x",
                     "chassis_acc_z", "chassis_acc_pitch", "implement_acc_z", "implement_acc_pitch",
                     "front_tyre_dynamic_load", "rear_tyre_dynamic_load", "strut_deflection", "strut_force",
                     "accumulator_a_pressure", "accumulator_b_pressure", "accumulator_a_volume",
                     "accumulator_b_volume"]:
        assert required in res.channels and np.all(np.isfinite(res[required]))
        assert res.meta["units"][required]
    with pytest.raises(ModelError, match="available"):
        res.channel("no_such_channel")
    # case I has neither strut nor implement channels
    res1 = tr.simulate(None, road, 2.0, case="I", duration=2.5, fs=100.0)
    assert "strut_force" not in res1.channels and "implement_acc_z" not in res1.channels


def test_fixed_step_rk4_agrees_with_the_adaptive_method():
    road = tr.road.iso8608("C", length=10.0, seed=2)
    a = tr.simulate(None, road, 2.0, duration=4.0, fs=200.0)
    b = tr.simulate(None, road, 2.0, duration=4.0, fs=200.0, solver=tr.SolverOptions(method="rk4", h=2.5e-4))
    for name in ["seat_acc_z", "chassis_acc_z", "front_tyre_dynamic_load", "strut_deflection"]:
        ra = np.sqrt(np.mean(a[name] ** 2))
        assert np.sqrt(np.mean(b[name] ** 2)) == pytest.approx(ra, rel=1e-3)
        assert np.max(np.abs(a[name] - b[name])) < 0.01 * ra


def test_valve9_presets_and_text():
    m_closed = build(None, valve9="closed")
    m_open = build(None, valve9="open")
    m_text = build(None, valve9="5 mm")
    assert m_closed.params["strut.valve9_area"] == 0.0
    assert m_open.params["strut.valve9_area"] == pytest.approx(math.pi * 0.005 ** 2 / 4)
    assert m_text.params["strut.valve9_area"] == pytest.approx(m_open.params["strut.valve9_area"])
    with pytest.raises(ParameterError, match="valve9"):
        build(None, valve9="half")


def test_refuses_precharge_above_the_static_pressure():
    p = tr.default_params().replace(**{"strut.accumulator_a_precharge": "15 MPa"})
    with pytest.raises(EquilibriumError, match="accumulator_a_precharge.*precharge"):
        build(p, case="IV")
    # the same set-up without the front suspension is fine
    build(p, case="III")


def test_refuses_a_strut_that_cannot_carry_its_load_within_travel():
    p = tr.default_params().replace(**{"strut.accumulator_a_volume": "0.12 L", "strut.accumulator_b_volume": "0.12 L"})
    with pytest.raises(EquilibriumError, match="travel"):
        build(p, case="IV")


def test_refuses_a_tractor_that_tips():
    p = tr.default_params().replace(**{"implement.mass": 6000.0})
    with pytest.raises(EquilibriumError, match="front tyre"):
        build(p, case="III")


def test_solver_failures_raise_with_time_and_quantity():
    road = tr.road.iso8608("C", length=10.0, seed=2)
    with pytest.raises(SolverError) as info:
        tr.simulate(None, road, 2.0, duration=2.0, solver=tr.SolverOptions(max_steps=50))
    assert info.value.quantity == "steps" and 0 < info.value.time < 2.0
    # a state outside the accumulator (more gas than its precharge volume) is refused by name
    with pytest.raises(SolverError) as info:
        tr.simulate(None, flat_inputs(1.0), 2.0, duration=1.0, initial_state={"accumulator_a_volume": 3e-4})
    assert info.value.quantity == "accumulator_a_volume"
    assert "emptied" in str(info.value)


def test_unknown_case_and_switch():
    with pytest.raises(ModelError, match="case"):
        tr.switches_for("V")
    with pytest.raises(ModelError, match="unknown switch"):
        tr.switches_for("IV", cabin=True)
    with pytest.raises(ModelError, match="initial_state"):
        tr.simulate(None, flat_inputs(1.0), 2.0, duration=1.0, initial_state={"nope": 1.0})


def test_the_axle_rate_tolerance_factor_goes_with_the_default_tolerances():
    # docs/model.md section 8, "The axle rate": a factor on the axle rate's tolerance with the
    # default tolerances (per method and accuracy), 1 with tolerances given unless set
    road = tr.road.iso8608("D", length=14.0, seed=4)
    kw = dict(duration=5.0, fs=50.0, channels=["seat_acc_z"], states=False)
    run = lambda **o: tr.simulate(None, road, 2.0, **kw, **o).meta["solver"]  # noqa: E731
    assert _core.AXLE_TOL_DEFAULTS == {"histories": {"dopri5": 10.0, "ark4": 1.0},
                                       "metrics": {"dopri5": 1.0, "ark4": 10.0}}
    assert run(valve9="closed")["axle_tol_factor"] == 10.0
    assert run(valve9="open")["axle_tol_factor"] == 1.0
    assert run(valve9="closed", solver=tr.SolverOptions(accuracy="metrics"))["axle_tol_factor"] == 1.0
    assert run(valve9="open", solver=tr.SolverOptions(accuracy="metrics"))["axle_tol_factor"] == 10.0
    assert run(valve9="closed", solver=tr.SolverOptions(rtol=1e-5))["axle_tol_factor"] == 1.0
    # the factor loosens the axle rate only: fewer steps than with the same tolerances at 1, more
    # than with every tolerance ten times looser
    s10 = run(valve9="closed")
    s1 = run(valve9="closed", solver=tr.SolverOptions(rtol=1e-5, axle_tol_factor=1.0))
    loose = run(valve9="closed", solver=tr.SolverOptions(rtol=1e-4, axle_tol_factor=1.0))
    assert s10["rtol"] == s1["rtol"] == 1e-5
    assert loose["n_steps"] < s10["n_steps"] < s1["n_steps"]
    # the front axle is rigid in cases I-III: no factor applies, and none is reported
    assert run(case="III")["axle_tol_factor"] == 1.0
    assert run(case="III", solver=tr.SolverOptions(axle_tol_factor=5.0))["axle_tol_factor"] == 1.0
    for bad in (0.0, -1.0, float("nan"), 1e7, "3"):
        with pytest.raises(ParameterError, match="axle_tol_factor"):
            tr.SolverOptions(axle_tol_factor=bad)


def test_core_exposes_its_names():
    assert tuple(_core.STATE_NAMES) == STATE_NAMES
    assert len(set(_core.CHANNELS)) == len(_core.CHANNELS)


def test_valve9_open_caps_the_explicit_step_at_the_transfer_stability_limit():
    from tractor_ride.model import transfer_rate

    road = tr.road.iso8608("C", length=6.0, seed=4)
    explicit = tr.SolverOptions(method="dopri5")
    closed = tr.simulate(None, road, 2.0, valve9="closed", duration=2.5, fs=50.0)
    opened = tr.simulate(None, road, 2.0, valve9="open", duration=2.5, fs=50.0, solver=explicit)
    imex = tr.simulate(None, road, 2.0, valve9="open", duration=2.5, fs=50.0)
    # the default picks the explicit method with valve 9 closed and the IMEX one when open,
    # which treats the transfer implicitly and needs no cap
    assert closed.meta["solver"]["method"] == "dopri5" and closed.meta["solver"]["rtol"] == 1e-5
    assert imex.meta["solver"]["method"] == "ark4" and imex.meta["solver"]["rtol"] == 7e-7
    assert imex.meta["solver"]["h_max"] == tr.SolverOptions().h_max
    assert imex.meta["solver"]["n_steps"] < opened.meta["solver"]["n_steps"]
    assert transfer_rate(build(None, valve9="closed")) == 0.0
    lam = transfer_rate(build(None, valve9="open"))
    assert 1000 < lam < 2500  # docs/model.md section 8: about 1600 1/s
    assert closed.meta["solver"]["h_max"] == tr.SolverOptions().h_max
    assert opened.meta["solver"]["h_max"] == pytest.approx(2.0 / lam, rel=1e-12)
    assert opened.meta["solver"]["h_largest"] <= opened.meta["solver"]["h_max"]
