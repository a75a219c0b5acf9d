"""Tests of tractor_ride.spectral: the random response of the linear model to a road.

References, each independent of the code under test: the dense solve per frequency of
``LinearModel.frequency_response`` (the output PSD is |H|^2 times the road's); the closed-form
variance of a base-excited oscillator under white base velocity (a hand-built model); the grid
doubled; and the time domain itself (``tr.simulate`` with the losses that make the model
nonlinear switched off), over an exact period of a periodic road (deterministic) and over
several seeds of long ISO 8608 roads (within their scatter).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import tractor_ride as tr
from tractor_ride import comfort
from tractor_ride.errors import ModelError, ParameterError, RoadError
from tractor_ride.linear import LinearModel
from tractor_ride.spectral import (RideSpectrum, RoadSpectrum, frequency_grid, output_psd,
                                   ride_spectrum, road_spectrum, spectral_rms, strip_responses)

#: The losses whose laws are nonlinear (the strut's quadratic orifices and its seal friction);
#: with them off, and on a road smooth enough that no tyre lifts off and no stop is reached,
#: the model is linear up to its small geometric and gas-spring terms.
LINEAR = dict(case="IV", friction=False, orifice_losses=False)


def _wheelbase(params) -> float:
    return params["chassis.front_axle_distance"] + params["chassis.rear_axle_distance"]


# -- (a) the output PSD is |H|^2 times the road's PSD ------------------------------------------

@pytest.mark.parametrize("speed, valve9", [(2.0, "closed"), (6.0, "open")])
def test_planar_psd_is_the_squared_frequency_response_times_the_road_psd(speed, valve9):
    lin = tr.linearise(None, case="IV", valve9=valve9, speed=speed)
    road = road_spectrum("C")
    lo, hi = road.temporal_band(speed)
    f = frequency_grid(lo, hi, np.linalg.eigvals(lin.A), delay=lin.delay).frequency
    psd = output_psd(lin, road, speed, f)
    # reference: S_z(f) = Gd(f/v)/v of ISO 8608 (tr.road.iso8608_psd), times |H|^2 of the dense
    # solve per frequency (LinearModel.frequency_response)
    s_z = tr.road.iso8608_psd(f / speed, tr.road.CLASSES["C"]) / speed
    ref = np.array([np.abs(lin.frequency_response(f, c)) ** 2 * s_z for c in lin.outputs])
    np.testing.assert_allclose(psd, ref, rtol=1e-9, atol=0)
    h = strip_responses(lin, f)[0]
    for i, c in enumerate(lin.outputs):
        np.testing.assert_allclose(h[i], lin.frequency_response(f, c), rtol=1e-9, atol=0)


def test_spatial_psd_with_the_tracks_coherence():
    speed = 3.0
    lin = tr.linearise(None, model="spatial", case="IV", speed=speed)
    road = road_spectrum("B", coherence="isotropic", track_width=1.5)
    lo, hi = road.temporal_band(speed)
    f = frequency_grid(lo, hi, np.linalg.eigvals(lin.A), delay=lin.delay).frequency
    psd = output_psd(lin, road, speed, f)
    # reference: S_z [|H_L|^2 + |H_R|^2 + 2 rho Re(H_L H_R*)] written with the responses to
    # identical strips (right = 1: H_L + H_R) and anti-phase strips (right = -1: H_L - H_R),
    # S_z [(1 + rho)/2 |H_+|^2 + (1 - rho)/2 |H_-|^2], and the coherence of the time-domain
    # two-track roads (tr.road.isotropic_coherence, Dodds and Robson 1973)
    n = f / speed
    s_z = tr.road.iso8608_psd(n, tr.road.CLASSES["B"]) / speed
    rho = tr.road.isotropic_coherence(n, 1.5, 2.0)
    for i, c in enumerate(lin.outputs):
        hp = lin.frequency_response(f, c, right=1.0)
        hm = lin.frequency_response(f, c, right=-1.0)
        ref = s_z * (0.5 * (1 + rho) * np.abs(hp) ** 2 + 0.5 * (1 - rho) * np.abs(hm) ** 2)
        np.testing.assert_allclose(psd[i], ref, rtol=1e-9, atol=0, err_msg=c)
    # the sides: the left strip alone is right = 0 of the frequency response
    h = strip_responses(lin, f)
    i = lin.outputs.index("chassis_acc_roll")
    np.testing.assert_allclose(h[0, i], lin.frequency_response(f, "chassis_acc_roll", right=0.0),
                               rtol=1e-9)
    np.testing.assert_allclose(h[0, i] + h[1, i],
                               lin.frequency_response(f, "chassis_acc_roll", right=1.0),
                               rtol=1e-7, atol=1e-12 * np.abs(h[0, i]).max())


def test_the_planar_model_on_two_tracks_sees_their_mean():
    # the planar model runs on the mean of two strips (tr.road.wheel_inputs): its PSD is
    # Gd (1 + rho)/2, so every output PSD is (1 + rho)/2 of the one-strip one
    # (about rest: the equivalent linearisation depends on the road, tests/test_spectral_equivalent.py)
    one = ride_spectrum(None, road_spectrum("C"), 2.0, method="rest")
    two = ride_spectrum(None, road_spectrum("C", coherence="isotropic"), 2.0, method="rest")
    rho = tr.road.isotropic_coherence(one.frequency / 2.0, 1.5)
    np.testing.assert_allclose(two["seat_acc_z"], 0.5 * (1 + rho) * one["seat_acc_z"], rtol=1e-12)
    assert two.metrics["seat_wk_rms"] < one.metrics["seat_wk_rms"]


# -- (b) a closed form: the base-excited oscillator --------------------------------------------

def _oscillator(fn: float, zeta: float) -> LinearModel:
    """m xdd = -k (x - z) - c (xd - zd) on the front wheel's input (the rear's unused): states
    (x, xd); outputs the absolute velocity xd and the relative displacement x - z."""
    wn = 2 * math.pi * fn
    k, c = wn * wn, 2 * zeta * wn  # per unit mass
    a = np.array([[0.0, 1.0], [-k, -c]])
    b = np.array([[0.0, 0.0, 0.0, 0.0], [k, c, 0.0, 0.0]])
    cm = np.array([[0.0, 1.0], [1.0, 0.0]])
    d = np.array([[0.0, 0.0, 0.0, 0.0], [-1.0, 0.0, 0.0, 0.0]])
    return LinearModel(a, b, cm, d, ["x", "xd"], ["velocity", "relative"], 0.7, "planar")


@pytest.mark.parametrize("fn, zeta", [(1.5, 0.1), (4.0, 0.02), (0.8, 0.5)])
def test_base_excited_oscillator_under_white_base_velocity(fn, zeta):
    # an ISO 8608 road of waviness 2 has a white elevation-rate PSD at any speed:
    # G_v = (2 pi f)^2 Gd(f/v)/v = 4 pi^2 Gd(n0) n0^2 v [m^2/s^2/Hz]. For a one-sided white
    # G_v the closed forms (the integral I_2 = pi (A0 B1^2 + A2 B0^2)/(A0 A1 A2) of
    # H = (B0 + jw B1)/(A0 + jw A1 - w^2 A2), the standard table of mean-square integrals,
    # e.g. Newland, "An Introduction to Random Vibrations...", 3rd ed.; Crandall and Mark,
    # "Random Vibration in Mechanical Systems", 1963) give sigma^2 = G_v I_2 / (4 pi):
    #   absolute velocity:      G_v wn (1 + 4 zeta^2) / (8 zeta)
    #   relative displacement:  G_v / (8 zeta wn)
    speed, gd0 = 2.0, 1e-4
    wn = 2 * math.pi * fn
    g_v = 4 * math.pi ** 2 * gd0 * 0.1 ** 2 * speed
    want = {"velocity": math.sqrt(g_v * wn * (1 + 4 * zeta ** 2) / (8 * zeta)),
            "relative": math.sqrt(g_v / (8 * zeta * wn))}
    lin = _oscillator(fn, zeta)
    road = road_spectrum(gd_n0=gd0, n_min=1e-7, n_max=1e5)  # the band: as good as 0 to infinity
    lo, hi = road.temporal_band(speed)
    grid = frequency_grid(lo, hi, np.linalg.eigvals(lin.A), delay=lin.delay)
    rms = spectral_rms(output_psd(lin, road, speed, grid.frequency), grid)
    for i, name in enumerate(lin.outputs):
        assert rms[i] == pytest.approx(want[name], rel=1e-4), name
    # the same through the public entry, the hand-built model passed in
    s = ride_spectrum(None, road, speed, linear_model=_with_metric_channels(lin))
    assert s.rms["velocity"] == pytest.approx(want["velocity"], rel=1e-4)


def _with_metric_channels(lin: LinearModel) -> LinearModel:
    """The oscillator with the channels the metrics read (copies of its velocity row)."""
    names = ["seat_acc_z", "cabin_floor_acc_z", "chassis_acc_x", "chassis_acc_z",
             "chassis_acc_pitch", "front_tyre_dynamic_load", "rear_tyre_dynamic_load"]
    c = np.vstack([lin.C] + [lin.C[:1]] * len(names))
    d = np.vstack([lin.D] + [lin.D[:1]] * len(names))
    return LinearModel(lin.A, lin.B, c, d, lin.states, lin.outputs + names, lin.delay, "planar")


# -- (c) the grid converges ---------------------------------------------------------------------

@pytest.mark.parametrize("kw", [dict(case="IV", speed=2.0), dict(case="IV", speed=5.0, valve9="open"),
                                dict(case="I", speed=1.0), dict(case="IV", speed=3.0, model="spatial")])
def test_metrics_converge_as_the_grid_doubles(kw):
    kw = dict(kw)
    speed = kw.pop("speed")
    kw.setdefault("method", "rest")  # the grid alone (the equivalent one: test_spectral_equivalent)
    base = ride_spectrum(None, "C", speed, **kw)
    double = ride_spectrum(None, "C", speed, resolution=2, **kw)
    fine = ride_spectrum(None, "C", speed, resolution=4, order=10, **kw)
    assert double.frequency.size == 2 * base.frequency.size
    for key, value in fine.metrics.items():
        if not (math.isfinite(value) and value != 0.0):
            continue
        assert base.metrics[key] == pytest.approx(double.metrics[key], rel=1e-6), key
        assert base.metrics[key] == pytest.approx(value, rel=1e-6), key


def test_grid_refines_at_lightly_damped_modes():
    lam = np.array([-0.01 + 2 * math.pi * 2.0j, -0.01 - 2 * math.pi * 2.0j])
    g = frequency_grid(0.1, 10.0, lam)
    near = np.abs(g.edges - 2.0) < 0.01
    assert near.sum() >= 3  # the peak and its half-width either side (0.0016 Hz)
    # the rule integrates the resonance 1/((f - fc)^2 + h^2) exactly enough: pi/h
    h = 0.01 / (2 * math.pi)
    val = g.integrate(1.0 / ((g.frequency - 2.0) ** 2 + h ** 2))
    assert val == pytest.approx((math.atan(8.0 / h) + math.atan(1.9 / h)) / h, rel=1e-5)
    with pytest.raises(ParameterError, match="f_max"):
        frequency_grid(1.0, 0.5)
    with pytest.raises(ParameterError, match="order"):
        frequency_grid(0.1, 1.0, order=0)


# -- (d) the linear limit against the time domain ----------------------------------------------

def _periodic(profile: tr.Profile, periods: int) -> tr.Profile:
    """A generated (periodic) profile repeated: the wheels see a periodic road."""
    z = profile.elevation[:-1]
    zz = np.append(np.tile(z, periods), z[0])
    return tr.Profile(np.arange(zz.size) * profile.spacing, zz, name=f"{profile.name} x{periods}")


@pytest.mark.parametrize("human", ["rigid", "one_dof"])
def test_linear_limit_over_an_exact_period_of_a_periodic_road(human):
    # a harmonic ISO 8608 road repeated: after one period of settling, the steady response
    # over exactly one period has the mean square sum_k V_k |H(f_k)|^2 whatever the phases;
    # the spectral integral equals that sum to about 3e-6 at this length. Measured (case IV,
    # losses off, class A, 2 m/s): every channel below within 2.4e-4 of the spectral value
    # (within 5e-5 on the road scaled by 1/4: what is left is the model's small nonlinearity,
    # geometry and gas springs, and the solver's tolerance); the same with the seated human
    # (seat.human = "one_dof", a linear element more)
    p = tr.default_params().replace(**{"seat.human": human})
    v, length = 2.0, 300.0
    road = _periodic(tr.road.iso8608("A", length=length, dx=0.05, seed=0), 2)
    chans = ["seat_acc_z", "cabin_floor_acc_z", "chassis_acc_pitch", "chassis_acc_x",
             "front_tyre_dynamic_load", "rear_tyre_dynamic_load", "strut_deflection"]
    res = tr.simulate(p, road, v, channels=chans, states=False, **LINEAR)
    # one period: the front wheel from the second period's start to the road's end (the rear
    # wheel a wheelbase behind, on the road for a period less a wheelbase: settled)
    start = (2.0 + length) / v
    sel = (res.time >= start) & (res.time < start + length / v)
    assert sel.sum() == round(length / v * res.fs)
    s = ride_spectrum(p, "A", v, **LINEAR)
    seat_w = comfort.weight(res["seat_acc_z"], res.fs, "Wk")[sel]
    assert math.sqrt(np.mean(seat_w ** 2)) == pytest.approx(s.metrics["seat_wk_rms"], rel=1e-3)
    for c in chans:
        assert np.std(res[c][sel]) == pytest.approx(s.rms[c], rel=1e-3), c


def test_linear_limit_of_the_spatial_model_over_a_periodic_two_track_road():
    # the same on two strips: the steady mean square over one period is
    # sum_k |H_L(f_k) c_L,k + H_R(f_k) c_R,k|^2 / 2 with c the strips' Fourier coefficients
    # (the realised left-right phases), H_L and H_R the left and right wheels' responses.
    # Measured: every channel below within 3.3e-4.
    p = tr.default_params()
    v, length = 2.0, 200.0
    t = tr.road.iso8608_two_track("A", length=length, dx=0.05, seed=1)
    left, right = (np.append(np.tile(s[:-1], 2), s[0]) for s in (t.left, t.right))
    road = tr.Track.from_strips(np.arange(left.size) * t.spacing, left, right, name="tiled")
    chans = ["seat_acc_z", "chassis_acc_roll", "chassis_acc_pitch", "seat_acc_y",
             "front_tyre_dynamic_load", "rear_left_tyre_dynamic_load"]
    res = tr.simulate(p, road, v, channels=chans, states=False, model="spatial", **LINEAR)
    start = (2.0 + length) / v
    sel = (res.time >= start) & (res.time < start + length / v)
    n = t.left.size - 1
    cl, cr = (np.fft.rfft(s[:-1]) * 2 / n for s in (t.left, t.right))
    k = np.flatnonzero(np.abs(cl) > 1e-15)
    k = k[(k > 0) & (k < n // 2)]
    lin = tr.linearise(p, model="spatial", speed=v, **LINEAR)
    h = strip_responses(lin, k / length * v)
    for c in chans:
        i = lin.outputs.index(c)
        want = math.sqrt(np.sum(np.abs(h[0, i] * cl[k] + h[1, i] * cr[k]) ** 2) / 2)
        assert np.std(res[c][sel]) == pytest.approx(want, rel=1e-3), c


def test_linear_limit_within_the_scatter_of_seeds():
    # eight 1200-m class-A roads (harmonic, the project's generator) at 2 m/s, case IV with the
    # losses off; the time-domain metrics over the stationary part of each run (both axles on
    # the road, 15 s settled; the weighting applied to the whole record first). Measured: the
    # spectral seat Wk RMS, chassis pitch RMS and dynamic tyre-load RMS within one standard
    # error of the seeds' mean (standard errors 0.08-0.23 %, per-seed scatter 0.2-0.6 %).
    p = tr.default_params()
    v, length, seeds = 2.0, 1200.0, 8
    chans = ["seat_acc_z", "chassis_acc_pitch", "front_tyre_dynamic_load",
             "rear_tyre_dynamic_load"]
    got = {k: [] for k in ("seat_wk_rms", "chassis_acc_pitch_rms",
                           "front_tyre_dynamic_load_rms", "rear_tyre_dynamic_load_rms")}
    for seed in range(seeds):
        road = tr.road.iso8608("A", length=length, dx=0.05, seed=seed)
        res = tr.simulate(p, road, v, channels=chans, states=False, **LINEAR)
        sel = (res.time >= (2.0 + _wheelbase(p)) / v + 15.0) & (res.time < (2.0 + length) / v)
        got["seat_wk_rms"].append(math.sqrt(np.mean(comfort.weight(res["seat_acc_z"], res.fs,
                                                                   "Wk")[sel] ** 2)))
        for c in chans[1:]:
            got[f"{c}_rms"].append(float(np.std(res[c][sel])))
    s = ride_spectrum(p, "A", v, **LINEAR)
    for key, values in got.items():
        x = np.asarray(values)
        se = x.std(ddof=1) / math.sqrt(seeds)
        assert abs(s.metrics[key] - x.mean()) <= 3 * se, (key, s.metrics[key], x.mean(), se)
        assert se < 0.01 * x.mean()  # the check is sharp: the seeds agree to 1 %


# -- the result, the roads, the errors -----------------------------------------------------------

def test_result_has_the_comfort_keys_and_views():
    s = ride_spectrum(None, "C", 2.0, case="IV", method="rest")
    assert isinstance(s, RideSpectrum)
    res = tr.simulate(None, "synthetic-100m", 2.0, case="IV", duration=5.0, states=False)
    timed = res.comfort()
    time_only = {"seat_vdv", "seat_mtvv", "seat_crest_factor", "seat_shock_dz", "seat_shock_dose",
                 "seat_shock_risk"}
    assert set(s.metrics) == set(timed) - time_only
    assert s.comfort() == s.metrics and s.comfort() is not s.metrics
    df = s.to_dataframe()
    assert df.shape == (s.frequency.size, len(s.psd) + 1)
    assert df.index.name == "frequency [Hz]"
    assert s.rms["seat_acc_z"] == pytest.approx(s.metrics["seat_acc_z_rms"], rel=1e-12)
    assert s.metrics["seat"] == pytest.approx(
        s.metrics["seat_wk_rms"] / float(np.sqrt(np.sum(
            s.weight * s["cabin_floor_acc_z"]
            * np.abs(comfort.weighting_response("Wk", s.frequency)) ** 2))), rel=1e-12)
    with pytest.raises(ValueError):
        s.psd["seat_acc_z"][0] = 1.0
    with pytest.raises(ModelError, match="not in this spectrum"):
        s["nope"]
    assert s.meta["linearisation"] == "rest" and s.meta["band"] == pytest.approx((0.022, 5.66))
    assert s.equivalent is None and s.valid
    assert ride_spectrum(None, "C", 2.0, case="IV").meta["linearisation"] == "equivalent"
    assert "RideSpectrum(case='IV'" in repr(s)


def test_spatial_result_has_the_three_axis_keys():
    s = ride_spectrum(None, "C", 2.0, model="spatial")
    res = tr.simulate(None, tr.road.iso8608_two_track("C", length=20.0), 2.0, model="spatial",
                      duration=5.0, states=False)
    timed = {k for k in res.comfort() if "vdv" not in k and "shock" not in k
             and k not in ("seat_mtvv", "seat_crest_factor")}
    assert set(s.metrics) == timed
    assert s.metrics["seat_y_aw"] > 0  # two tracks: the seat moves laterally
    one = ride_spectrum(None, road_spectrum("C"), 2.0, model="spatial")  # one strip: no roll
    assert one.metrics["seat_y_aw"] == 0.0 and math.isnan(one.metrics["seat_y_seat"])
    assert one.metrics["seat_z_aw"] > s.metrics["seat_z_aw"]


def test_a_given_linear_model_is_taken_as_it_is():
    lin = tr.linearise(None, case="IV", speed=3.0)
    a = ride_spectrum(None, "D", 3.0, case="IV", method="rest")
    b = ride_spectrum(None, "D", 3.0, linear_model=lin)
    assert b.meta["linearisation"] == "given"
    assert b.metrics == pytest.approx(a.metrics, rel=1e-12)
    with pytest.raises(ModelError, match="spatial"):
        ride_spectrum(None, "D", 3.0, model="spatial", linear_model=lin)
    unstable = LinearModel(np.array([[0.1, 1.0], [-10.0, 0.1]]), np.ones((2, 4)), np.eye(2),
                           np.zeros((2, 4)), ["a", "b"], ["a", "b"], 1.0)
    with pytest.raises(ModelError, match="unstable"):
        ride_spectrum(None, "D", 3.0, linear_model=unstable)
    undamped = LinearModel(np.array([[0.0, 1.0], [-100.0, 0.0]]), np.ones((2, 4)), np.eye(2),
                           np.zeros((2, 4)), ["a", "b"], ["a", "b"], 1.0)
    with pytest.raises(ModelError, match="undamped mode at 1.592 Hz"):
        ride_spectrum(None, "D", 3.0, linear_model=undamped)


def test_road_spectra_of_generated_and_measured_roads():
    # a generated profile or track stands for its target: roughness, waviness, realised band
    # and coherence from its meta
    p = tr.road.iso8608("D", length=200.0, seed=4, n_max=2.0)
    spec = road_spectrum(p)
    assert spec.gd_n0 == tr.road.CLASSES["D"] and spec.band == p.meta["band"]
    assert spec.variance() == pytest.approx(p.meta["variance"], rel=1e-12)
    t = tr.road.iso8608_two_track("C", length=100.0, track_width=1.8, coherence=0.4)
    st = road_spectrum(t)
    assert st.coherence == 0.4 and st.track_width == 1.8
    assert ride_spectrum(None, t, 2.0, model="spatial").metrics == pytest.approx(
        ride_spectrum(None, road_spectrum("C", coherence=0.4, n_min=t.meta["band"][0],
                                          n_max=t.meta["band"][1]), 2.0,
                      model="spatial").metrics, rel=1e-12)
    # a measured profile (the generated one without its meta): its Welch PSD, near the target
    long = tr.road.iso8608("C", length=4000.0, dx=0.1, seed=2)
    measured = tr.Profile(long.distance, long.elevation, name="measured")
    ms = road_spectrum(measured, segment_length=200.0)
    assert ms.table is not None and ms.band[0] >= 8.0 / 200.0
    n = np.geomspace(0.1, 2.0, 20)
    ratio = ms.psd(n) / tr.road.iso8608_psd(n, tr.road.CLASSES["C"])
    assert np.median(ratio) == pytest.approx(1.0, abs=0.1)
    # an ISO 8608 fit
    fit = tr.road.estimate_iso8608(long)
    assert road_spectrum(fit).gd_n0 == fit.gd_n0
    # a class letter: one strip under the planar model, two isotropic ones under the spatial
    assert ride_spectrum(None, "C", 2.0).meta["road"].coherence is None
    assert ride_spectrum(None, "C", 2.0, model="spatial").meta["road"].coherence == "isotropic"


def test_bad_inputs_name_what_is_allowed():
    with pytest.raises(RoadError, match="road = 'Z'"):
        ride_spectrum(None, "Z", 2.0)
    with pytest.raises(RoadError, match="coherence = 1.5"):
        road_spectrum("C", coherence=1.5)
    with pytest.raises(RoadError, match="n_max"):
        road_spectrum("C", n_min=2.0, n_max=1.0)
    with pytest.raises(ModelError, match="model = 'half'"):
        ride_spectrum(None, "C", 2.0, model="half")
    with pytest.raises(ParameterError, match="speed"):
        ride_spectrum(None, "C", -1.0)
    with pytest.raises(ParameterError, match="resolution"):
        ride_spectrum(None, "C", 2.0, resolution=0)
    with pytest.raises(ModelError, match="LinearModel"):
        ride_spectrum(None, "C", 2.0, linear_model="lin")
    with pytest.raises(ParameterError, match="frequencies"):
        strip_responses(tr.linearise(None, case="I"), [0.0, 1.0])


def test_every_public_name_is_importable():
    import tractor_ride.spectral as sp

    for name in sp.__all__:
        assert getattr(sp, name) is not None, name
    assert isinstance(road_spectrum("A"), RoadSpectrum)


def test_the_suspension_seat_is_refused_in_the_frequency_domain():
    # its friction, damper and buffers are not linearised (measured +8 % on the seat Wk RMS on
    # class D at 2 m/s under a clear flag before it was refused)
    from tractor_ride.errors import ModelError

    seat = tr.default_params().replace(**{"seat.model": "suspension"})
    with pytest.raises(ModelError, match="suspension seat"):
        tr.ride_spectrum(seat, "C", 2.0)


def test_a_short_measured_profile_warns_that_its_spectrum_leaves_the_body_modes_out():
    # rule "measured road spectrum band": synthetic-35m's Welch estimate starts at 0.457
    # cycles/m, 0.91 Hz at 2 m/s (the seat Wk RMS 10 % and the pitch 17 % off the time domain's
    # with the validity flag clear); synthetic-100m's at 0.16 cycles/m, 0.32 Hz, does not warn
    import warnings

    with pytest.warns(tr.PlausibilityWarning, match="0.914 Hz at 2 m/s"):
        tr.ride_spectrum(None, tr.road.track("synthetic-35m"), 2.0)
    with warnings.catch_warnings():
        warnings.simplefilter("error", tr.PlausibilityWarning)
        tr.ride_spectrum(None, tr.road.track("synthetic-100m"), 2.0)
