"""The suspension seat and the seat bench (tr.seat.bench; elements/seat.rs, seat_bench.rs;
docs/model.md section 17). References: the one-degree-of-freedom closed form of the linear seat
on a moving base, the gas law's static position of a charged air spring, the tractor run's own
seat acceleration, and counts of the stop entries."""

from __future__ import annotations

import math

import numpy as np
import pytest

import tractor_ride as tr
from tractor_ride.errors import ParameterError

P = tr.default_params()
SUSPENSION = P.replace(**{"seat.model": "suspension"})


def _closed_form(f, k=P["seat.stiffness"], c=P["seat.damping"], m=P["seat.driver_mass"]):
    """|a_seat / a_table| of a mass on a spring-damper over a moving base."""
    w = 2 * np.pi * np.asarray(f)
    return np.sqrt((k * k + (c * w) ** 2) / ((k - m * w * w) ** 2 + (c * w) ** 2))


@pytest.mark.parametrize("f", [1.5, 4.0, 8.0])
def test_the_linear_seat_on_a_sine_table_is_the_one_degree_of_freedom_closed_form(f):
    fs = 500.0
    t = np.arange(0.0, 20.0, 1.0 / fs)
    res = tr.seat.bench(P, (t, np.sin(2 * np.pi * f * t)), fs=fs, rtol=1e-10)
    tail = res.time > 10.0  # the start's transient decayed (time constant 0.05 s)
    amp = np.max(np.abs(res.seat[tail]))
    assert amp == pytest.approx(float(_closed_form(f)), rel=2e-3)


def test_the_transmissibility_of_a_sweep_and_its_resonance_follow_the_closed_form():
    res = tr.seat.bench(P, ("sweep", 0.5, 10.0, 1.0), duration=120.0)
    f, h = res.transmissibility()
    band = (f > 0.8) & (f < 9.0)
    # measured 0.95 %: Welch's estimate of a sweep (its leakage), not the model
    assert np.max(np.abs(np.abs(h[band]) / _closed_form(f[band]) - 1)) < 0.02
    fine = np.linspace(0.5, 10.0, 20001)
    f_peak = fine[np.argmax(_closed_form(fine))]
    f_r, peak = res.resonance
    assert abs(f_r - f_peak) <= 0.1 and peak == pytest.approx(_closed_form(f_peak), rel=0.02)
    # the damping test against a limit the caller gives, either side of the peak
    assert res.damping_passes(1.02 * peak) and not res.damping_passes(0.98 * peak)
    with pytest.raises(ParameterError, match="transmissibility at resonance"):
        res.damping_passes(0.0)


@pytest.mark.parametrize("mass", [55.0, 75.0, 98.0])
def test_a_charged_seat_rests_where_the_gas_law_puts_it_and_a_levelled_one_at_mid_travel(mass):
    # closed form: (p_0 (V_0 / (V_0 - A x))^n - p_atm) A = m g, p_0 = p_atm + charge
    charged = SUSPENSION.replace(**{"seat.levelling": "charged", "seat.driver_mass": mass})
    a, v0, n = P["seat.air_spring_area"], P["seat.air_volume"], P["seat.air_polytropic_exponent"]
    p_atm, charge, g = 101_325.0, P["seat.air_charge"], P["gravity.g"]
    x = v0 / a * (1 - ((p_atm + charge) / (p_atm + mass * g / a)) ** (1 / n))
    t = np.arange(0.0, 2.0, 1 / 200.0)
    res = tr.seat.bench(charged, (t, np.zeros_like(t)))
    assert res.meta["static_compression"] == pytest.approx(x, abs=1e-10)
    # at rest it stays there: no motion, the force the driver's weight
    assert np.ptp(res.compression) < 1e-12 and np.max(np.abs(res.seat)) < 1e-9
    np.testing.assert_allclose(res.force, mass * g, rtol=1e-12)
    levelled = tr.seat.bench(SUSPENSION.replace(**{"seat.driver_mass": mass}), (t, np.zeros_like(t)))
    assert levelled.meta["static_compression"] == 0.0


@pytest.mark.parametrize("model", ["planar", "spatial"])
@pytest.mark.parametrize("seat", ["linear", "suspension"])
def test_the_bench_on_a_runs_seat_base_gives_the_runs_seat_acceleration(model, seat):
    # the floor prescribed from the run's output: the bench's driver moves as the run's
    road = tr.road.iso8608("D", length=40.0, seed=1) if model == "planar" else \
        tr.road.iso8608_two_track("D", length=40.0, seed=1)
    prm = P if seat == "linear" else SUSPENSION
    run = tr.simulate(prm, road, 2.0, case="IV", model=model, solver=tr.SolverOptions(rtol=1e-9))
    res = tr.seat.bench(None, run, rtol=1e-10)
    ref = run["seat_acc_z"]
    # measured 4e-7 (linear) and 1.4e-4-4.2e-4 (suspension: the buffers' and the friction's
    # kinks met by each integrator's own steps)
    assert np.max(np.abs(res.seat - ref)) < 1e-3 * np.sqrt(np.mean(ref ** 2))
    assert res.seat_factor == pytest.approx(run.comfort()["seat"], rel=1e-3)


def test_the_suspension_seat_in_the_tractor_lowers_the_seat_vibration():
    # the choice of seat shows in the whole run's ISO 2631-1 exposure
    road = tr.road.iso8608("D", length=60.0, seed=1)
    lin = tr.simulate(P, road, 2.0, case="IV").comfort()
    sus = tr.simulate(SUSPENSION, road, 2.0, case="IV").comfort()
    assert sus["seat_wk_rms"] < 0.8 * lin["seat_wk_rms"]
    assert sus["seat"] < 1.0 < lin["seat"]


def test_a_record_sampled_faster_than_the_bench_folds_nothing_into_its_band():
    # reference: the same record without its 150-Hz content. Resampled from 1 kHz to the
    # bench's 200 Hz a 150-Hz component would fold to 50 Hz (inside Wk's band: SEAT 0.732, the
    # table Wk doubled, before the anti-alias low-pass); low-passed first it is gone
    t = np.arange(0.0, 30.0, 1e-3)
    slow = 0.5 * np.sin(2 * np.pi * 3.0 * t)
    res = tr.seat.bench(P, (t, slow + 3.0 * np.sin(2 * np.pi * 150.0 * t)))
    ref = tr.seat.bench(P, (t, slow))
    assert res.meta["table"]["anti_alias_cutoff"] == pytest.approx(80.0)
    assert res.seat_factor == pytest.approx(ref.seat_factor, rel=1e-3)
    assert res.seat_wk_rms == pytest.approx(ref.seat_wk_rms, rel=1e-3)
    # a record at the bench's own rate is not filtered
    t2 = np.arange(0.0, 30.0, 1 / 200.0)
    own = tr.seat.bench(P, (t2, 0.5 * np.sin(2 * np.pi * 3.0 * t2)))
    assert "anti_alias_cutoff" not in own.meta["table"]


def test_a_peak_where_the_seat_does_not_follow_the_table_is_no_resonance():
    # the suspension seat's resonance (1.0 Hz on a sine sweep) lies below ag2's band: its
    # transmissibility's peak there (1.4-1.6 Hz, moving with fs) has a coherence of 0.58-0.91
    # and warns; the linear seat on ag2 (coherence 1) and the sweep do not
    import warnings

    with pytest.warns(tr.PlausibilityWarning, match="not the seat's resonance"):
        tr.seat.bench(SUSPENSION, "ag2", duration=30.0, seed=1).resonance
    with warnings.catch_warnings():
        warnings.simplefilter("error", tr.PlausibilityWarning)
        f, _ = tr.seat.bench(P, "ag2", duration=30.0, seed=1).resonance
        f_sweep, _ = tr.seat.bench(SUSPENSION, ("sweep", 0.5, 10.0, 1.0), duration=120.0).resonance
    assert f == pytest.approx(3.6, abs=0.1) and f_sweep == pytest.approx(1.0, abs=0.1)


def test_end_stop_impacts_are_counted():
    # a 10-Hz table of +-80 mm under a 1.4-Hz seat: the driver barely moves, so the seat
    # strikes both buffers (free travel 50 mm) on every cycle: two entries a cycle
    fs, f, amp = 500.0, 10.0, 0.08
    t = np.arange(0.0, 3.0, 1 / fs)
    acc = -amp * (2 * np.pi * f) ** 2 * np.sin(2 * np.pi * f * t)
    res = tr.seat.bench(SUSPENSION, (t, acc), fs=fs)
    x = res.compression
    on = (x > 0.05) | (x < -0.05)
    assert res.impacts == int(np.count_nonzero(on[1:] & ~on[:-1]))  # the count is of entries
    assert abs(res.impacts - 2 * f * 3.0) <= 4
    quiet = tr.seat.bench(SUSPENSION, "ag3", duration=60.0, seed=2)
    wide = tr.seat.bench(SUSPENSION.replace(**{"seat.compression_travel": 0.15,
                                               "seat.extension_travel": 0.15}), "ag3", duration=60.0, seed=2)
    assert wide.impacts == 0 and wide.impacts <= quiet.impacts


def test_the_table_is_the_standards_input_and_the_verdict_its_limit():
    res = tr.seat.bench(P, "ag1", duration=60.0, seed=1)
    t, acc = tr.seat.table_input("ag1", duration=60.0, fs=200.0, seed=1)
    np.testing.assert_allclose(res.table, acc - acc.mean(), atol=1e-12)
    assert res.passes(limit=10.0) and not res.passes(limit=0.1)
    assert res.passes() == (res.seat_wk_rms <= tr.seat.EEC_78_764_LIMIT)


def test_the_bench_refuses_what_it_cannot_run():
    with pytest.raises(ParameterError, match="allowed ag1"):
        tr.seat.bench(P, "ag9")
    with pytest.raises(ParameterError, match="uniform"):
        tr.seat.bench(P, (np.array([0.0, 1.0, 1.5, 3.0, 4, 5, 6, 7]), np.zeros(8)))
    with pytest.raises(ParameterError, match="states"):
        tr.seat.bench(None, tr.simulate(None, tr.road.iso8608("C", length=10, seed=1), 2.0,
                                        duration=3.0, states=False))
    with pytest.raises(ParameterError, match="179 Hz"):
        tr.seat.bench(P, "ag1", fs=100.0)
    assert math.isinf(tr.seat.bench(P, "ag3", duration=20.0).travel[0])


@pytest.mark.parametrize("f", [2.0, 4.5, 8.0])
def test_a_seated_human_on_the_linear_seat_follows_its_apparent_mass(f):
    # reference: the human model's own closed form (tr.seat.apparent_mass, a second
    # implementation): the seat top moves as (k + j w c) / (k + j w c - w^2 M(f)) times the table,
    # M the complex apparent mass; the body as the model's transmissibility times that
    body = tr.seat.one_dof("fairley_griffin_1989", "75 kg", moving_fraction=0.8)
    k, c = P["seat.stiffness"], P["seat.damping"]
    w = 2 * np.pi * f
    m = complex(tr.seat.apparent_mass(body, [f])[0])
    top = (k + 1j * w * c) / (k + 1j * w * c - w * w * m)
    fs = 500.0
    t = np.arange(0.0, 20.0, 1.0 / fs)
    res = tr.seat.bench(P, (t, np.sin(w * t)), fs=fs, rtol=1e-10, human=body)
    tail = res.time > 10.0
    assert np.max(np.abs(res.seat[tail])) == pytest.approx(abs(top), rel=2e-3)
    body_t = complex(np.asarray(tr.seat.transmissibility(body, [f])).ravel()[0])
    assert np.max(np.abs(res.bodies["body"][tail])) == pytest.approx(abs(top * body_t), rel=2e-3)
    assert res.meta["driver_mass"] == pytest.approx(75.0)


def test_a_human_needs_mass_on_the_seat_top():
    body = tr.seat.one_dof("fairley_griffin_1989", "75 kg", moving_fraction=1.0)
    t = np.arange(0.0, 2.0, 1 / 200.0)
    with pytest.raises(ParameterError, match="seat_mass"):
        tr.seat.bench(P, (t, np.zeros_like(t)), human=body)
    res = tr.seat.bench(SUSPENSION, (t, np.zeros_like(t)), human=body, seat_mass="15 kg")
    assert res.meta["driver_mass"] == pytest.approx(90.0) and np.max(np.abs(res.seat)) < 1e-9


def test_candidate_seats_are_ranked_on_a_tractors_floor():
    run = tr.simulate(P, tr.road.iso8608("C", length=40.0, seed=3), 3.0, case="IV")
    cands = {"paper": P, "suspension": SUSPENSION,
             "suspension, stiff": SUSPENSION.replace(**{"seat.air_volume": "0.5 L"})}
    table = tr.seat.rank(cands, run)
    alone = {n: tr.seat.bench(p, run).seat_wk_rms for n, p in cands.items()}
    assert list(table.index) == sorted(alone, key=alone.get)
    for n, v in alone.items():
        assert table.loc[n, "seat a_w (Wk) [m/s^2]"] == pytest.approx(v, rel=1e-12)
    with pytest.raises(ParameterError, match="no candidates"):
        tr.seat.rank({}, run)


def test_a_damper_table_sampled_from_the_bilinear_law_is_that_law():
    # the default table is the bilinear law read at 0.05-1 m/s (the knee at 0.2 m/s one of
    # them, the law linear beyond): the same force to 1e-12 (the Rust test), so the same seat
    # to the integrator's resolution of the friction's and the buffers' kinks (measured
    # 3.6e-5 of the RMS at rtol 1e-10: the last bits of the force move the adaptive steps; the
    # bench on a run is held to 1e-3 likewise)
    table = SUSPENSION.replace(**{"seat.damper_law": "table"})
    a = tr.seat.bench(SUSPENSION, "ag2", duration=20.0, rtol=1e-10)
    b = tr.seat.bench(table, "ag2", duration=20.0, rtol=1e-10)
    ref = np.sqrt(np.mean(a.seat ** 2))
    assert np.max(np.abs(a.seat - b.seat)) < 1e-3 * ref
    assert b.seat_factor == pytest.approx(a.seat_factor, rel=1e-6)
    # a softer table is another seat; a table whose force falls is refused, naming it
    soft = table.replace(**{f"seat.damper_table_{d}_{i}": f"{0.5 * table[f'seat.damper_table_{d}_{i}']} N"
                            for d in ("compression", "rebound") for i in range(1, 6)})
    c = tr.seat.bench(soft, "ag2", duration=20.0)
    assert abs(c.seat_factor / a.seat_factor - 1) > 0.01
    with pytest.raises(ParameterError, match="damper table in rebound"):
        table.replace(**{"seat.damper_table_rebound_4": "10 N"})
    # the bilinear seat's study key is the one it had before the table
    from tractor_ride.studies.executor import Settings
    from tractor_ride.studies.keys import inputs_hash

    k = inputs_hash(SUSPENSION, 2.0, "IV", "r", Settings())
    other = SUSPENSION.replace(**{"seat.damper_table_compression_1": "99 N"})
    assert inputs_hash(other, 2.0, "IV", "r", Settings()) == k
    assert inputs_hash(table, 2.0, "IV", "r", Settings()) != k
