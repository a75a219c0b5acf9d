"""Tests of tractor_ride.identify: parameter identification from rig tests (paper section 4).

Every record is synthesised from known parameters with an exact or independent solution:
the drop test from the closed-form free decay of the SDOF after contact, the stepped sine
from the exact steady state, the sweep by scipy.signal.lsim of the transfer function, the
longitudinal tyre by solve_ivp of eq. 29 with an analytic slip. Noise is white, Gaussian,
seeded, with RMS given as a fraction of the signal's peak (drop test) or RMS (others), and
sensor offsets are added. Values are those of the paper's Table 1.
"""

from __future__ import annotations

import dataclasses
import math
import tomllib

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import signal
from scipy.integrate import solve_ivp

import tractor_ride as tr
from tractor_ride import identify
from tractor_ride.errors import ParameterError, RecordError

G = 9.81
# Table 1: front tyre, rear tyre, cabin silent block; a quarter load for the tyres
TYRE_F = dict(k=357177.0, c=1789.2, m=1200.0)
TYRE_R = dict(k=359304.0, c=2516.8, m=1500.0)
SEAT = dict(k=60000.0, c=1473.0, m=75.0)          # seat stiffness assumed, m_d and c_d Table 1
MOUNT = dict(k=1012383.0, c=5093.0, m=375.0)       # k_cf, c_cf; the cabin mass on the rig


# ------------------------------------------------------------------------------ synthesis


def drop_record(k, c, m, fs=1000.0, dur=6.0, tc=0.3, h=0.05, noise=0.0, offset=0.4, seed=0):
    """Acceleration of a mass dropped from h onto a spring-damper: free fall, then free decay.

    Kinematic acceleration: -g in free fall; after contact at tc the exact damped solution
    about the static equilibrium, starting m g / k above it with the impact velocity.
    """
    t = np.arange(int(round(dur * fs))) / fs
    wn = math.sqrt(k / m)
    zeta = c / (2.0 * math.sqrt(k * m))
    r = zeta * wn
    wd = wn * math.sqrt(1.0 - zeta * zeta)
    y0, v0 = m * G / k, -math.sqrt(2.0 * G * h)
    tau = t - tc
    e = np.exp(-r * np.clip(tau, 0, None))
    b = (v0 + r * y0) / wd
    y = e * (y0 * np.cos(wd * tau) + b * np.sin(wd * tau))
    yd = e * ((-r * y0 + wd * b) * np.cos(wd * tau) - (r * b + wd * y0) * np.sin(wd * tau))
    a = np.where(tau >= 0, -(k * y + c * yd) / m, -G)
    peak = np.abs(a[tau >= 0]).max()
    rng = np.random.default_rng(seed)
    return a + offset + noise * peak * rng.standard_normal(t.size)


def stepped_records(k, c, m, freqs, fs=500.0, dur=8.0, amp=1.5, noise=0.0, seed=0):
    """Exact steady-state base and mass accelerations at each frequency, with offsets."""
    rng = np.random.default_rng(seed)
    base, mass = [], []
    for f in freqs:
        t = np.arange(int(round(dur * fs))) / fs
        h = identify.transmissibility(f, k, c, m)
        ph = rng.uniform(0, 2 * np.pi)
        b = amp * np.cos(2 * np.pi * f * t + ph)
        x = amp * abs(h) * np.cos(2 * np.pi * f * t + ph + np.angle(h))
        base.append(b + 0.2 + noise * np.std(b) * rng.standard_normal(t.size))
        mass.append(x - 0.1 + noise * np.std(x) * rng.standard_normal(t.size))
    return base, mass


def sweep_record(k, c, m, fs=500.0, dur=120.0, f0=1.0, f1=15.0, noise=0.0, seed=0):
    """Linear chirp base acceleration and the mass response by lsim (zero initial state)."""
    t = np.arange(int(round(dur * fs))) / fs
    b = 2.0 * signal.chirp(t, f0, dur, f1)
    _, x, _ = signal.lsim(signal.lti([c, k], [m, c, k]), b, t)
    rng = np.random.default_rng(seed)
    return (b + 0.3 + noise * np.std(b) * rng.standard_normal(t.size),
            x - 0.2 + noise * np.std(x) * rng.standard_normal(t.size))


def slip_signal(t):
    """A smooth test slip [-]: a step at 5 s on slow and fast sines."""
    return (0.05 + 0.03 * np.sin(2 * np.pi * 0.3 * t) + 0.02 * np.sin(2 * np.pi * 1.1 * t + 0.5)
            + 0.04 * np.tanh((t - 5.0) / 0.05) + 0.015 * np.sin(2 * np.pi * 2.7 * t + 1.0))


def longitudinal_record(C, sigma, v, fs=200.0, dur=20.0, noise=0.0, offset=500.0, seed=0):
    """Slip and force of eq. 29 integrated by solve_ivp (tight tolerances)."""
    t = np.arange(int(round(dur * fs)) + 1) / fs
    tau = sigma / v
    sol = solve_ivp(lambda tt, F: (C * slip_signal(tt) - F) / tau, (0.0, t[-1]), [0.0],
                    t_eval=t, rtol=1e-10, atol=1e-6, max_step=0.01)
    F = sol.y[0]
    s = slip_signal(t)
    rng = np.random.default_rng(seed)
    return (t, s + noise * np.std(s) * rng.standard_normal(t.size),
            F + offset + noise * np.std(F) * rng.standard_normal(t.size))


def rel(a, b):
    return abs(a / b - 1.0)


# ------------------------------------------------------------------------------ drop test


@pytest.mark.parametrize("case", [TYRE_F, TYRE_R], ids=["front", "rear"])
@pytest.mark.parametrize("noise", [0.01, 0.03, 0.05])
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_drop_test_recovers_tyre(case, noise, seed):
    x = drop_record(case["k"], case["c"], case["m"], noise=noise, seed=seed)
    r = identify.drop_test(x, 1000.0, case["m"])
    assert rel(r.fit.stiffness, case["k"]) < 0.02
    assert rel(r.fit.damping, case["c"]) < 0.02
    assert rel(r.log_decrement.stiffness, case["k"]) < 0.05
    assert rel(r.log_decrement.damping, case["c"]) < 0.05
    assert r.cycles.n_cycles >= 3
    assert r.stiffness == r.fit.stiffness and r.damping == r.fit.damping


def test_drop_test_noise_free_is_exact():
    """Without noise both paths reproduce eq. 28 to rounding: checks eq. 26-28 themselves."""
    x = drop_record(**TYRE_F, offset=0.0)
    r = identify.drop_test(x, 1000.0, TYRE_F["m"])
    for est in (r.fit, r.log_decrement):
        assert rel(est.stiffness, TYRE_F["k"]) < 1e-5
        assert rel(est.damping, TYRE_F["c"]) < 1e-4
    zeta = TYRE_F["c"] / (2 * math.sqrt(TYRE_F["k"] * TYRE_F["m"]))
    assert rel(r.log_decrement.damping_ratio, zeta) < 1e-4
    assert rel(r.log_decrement.log_decrement, 2 * math.pi * zeta / math.sqrt(1 - zeta ** 2)) \
        < 1e-4
    assert np.allclose(r.cycles.pair_decrements, r.log_decrement.log_decrement, rtol=1e-3)


def test_drop_test_cabin_mount_and_gravity_offset():
    """A silent block (xi = 0.13, 8 Hz) under the cabin mass, recorded as proper acceleration
    (+g offset at rest); heavily damped, so only about 3 cycles rise above the noise."""
    m = MOUNT["m"]
    x = drop_record(MOUNT["k"], MOUNT["c"], m, fs=2000.0, dur=2.0, tc=0.1, h=0.01,
                    offset=G, noise=0.01, seed=5)
    r = identify.drop_test(x, 2000.0, f"{m} kg")
    assert rel(r.fit.stiffness, MOUNT["k"]) < 0.02 and rel(r.fit.damping, MOUNT["c"]) < 0.02
    assert rel(r.log_decrement.stiffness, MOUNT["k"]) < 0.05
    assert rel(r.log_decrement.damping, MOUNT["c"]) < 0.05


def test_drop_test_ignores_a_hang_at_rest_before_the_free_fall():
    """The tyre hangs at rest (proper acceleration +g) for 0.3 s, falls 8 cm (0.13 s, 0) and
    rings down: the release is not the impact (it was taken for it, and the damping came out
    35 % low, 43 of its own standard deviations; the docs say the free fall is ignored)."""
    k, c, m, fs = TYRE_R["k"], 8000.0, TYRE_R["m"], 500.0
    h = 0.08
    tc = 0.3 + math.sqrt(2.0 * h / G)
    x = drop_record(k, c, m, fs=fs, dur=6.0, tc=tc, h=h, offset=G, noise=0.01, seed=0)
    t = np.arange(x.size) / fs
    x[t < 0.3] = G + 0.01 * np.abs(x - G).max() * np.random.default_rng(1).standard_normal(int(np.sum(t < 0.3)))
    r = identify.drop_test(x, fs, f"{m} kg")
    # (the impact index is where the signal has risen half way: within a quarter period)
    assert tc <= r.meta["impact_index"] / fs < tc + 0.1
    assert rel(r.fit.stiffness, k) < 0.01 and rel(r.fit.damping, c) < 0.01
    assert rel(r.log_decrement.damping, c) < 0.02


def test_drop_test_uncertainty_is_honest():
    """Over 20 seeds the reported standard uncertainty matches the observed scatter."""
    errs, stds = [], []
    for seed in range(20):
        x = drop_record(**TYRE_F, noise=0.03, seed=100 + seed)
        r = identify.drop_test(x, 1000.0, TYRE_F["m"])
        errs.append([r.fit.damping - TYRE_F["c"], r.log_decrement.damping - TYRE_F["c"]])
        stds.append([r.fit.damping_std, r.log_decrement.damping_std])
    z = np.array(errs) / np.array(stds)
    rms_z = np.sqrt(np.mean(z ** 2, axis=0))
    assert np.all(rms_z > 0.4) and np.all(rms_z < 2.5), rms_z


@settings(max_examples=20, deadline=None, derandomize=True)
@given(k=st.floats(3e4, 1.5e6), zeta=st.floats(0.02, 0.25), m=st.floats(50.0, 2000.0))
def test_drop_test_property_noise_free(k, zeta, m):
    c = 2 * zeta * math.sqrt(k * m)
    fn = math.sqrt(k / m) / (2 * math.pi)
    fs = 200.0 * fn
    x = drop_record(k, c, m, fs=fs, dur=0.2 / fn + 12.0 / fn, tc=0.2 / fn, offset=-0.3)
    r = identify.drop_test(x, fs, m)
    assert rel(r.fit.stiffness, k) < 1e-4 and rel(r.fit.damping, c) < 1e-3
    assert rel(r.log_decrement.stiffness, k) < 1e-3 and rel(r.log_decrement.damping, c) < 1e-2


def test_drop_test_from_csv_with_units(tmp_path):
    """Time in ms and acceleration in g read from a CSV give the array result."""
    fs = 1000.0
    x = drop_record(**TYRE_F, noise=0.02, seed=3)
    path = tmp_path / "drop.csv"
    lines = ["# tyre drop test, front", "time [ms],acc [g]"]
    lines += [f"{1000 * i / fs:.3f},{v / 9.80665:.8g}" for i, v in enumerate(x)]
    path.write_text("\n".join(lines) + "\n")
    r_file = identify.drop_test(str(path), mass=TYRE_F["m"], target="tyre_front")
    r_arr = identify.drop_test(x, fs, TYRE_F["m"])
    assert r_file.fs == pytest.approx(fs, rel=1e-9)
    assert r_file.stiffness == pytest.approx(r_arr.stiffness, rel=1e-6)
    assert r_file.damping == pytest.approx(r_arr.damping, rel=1e-5)
    assert r_file.to_params() == {"tyre_front": {"stiffness": r_file.stiffness,
                                                 "damping": r_file.damping}}


def test_drop_test_deterministic_and_readonly():
    x = drop_record(**TYRE_F, noise=0.03, seed=7)
    keep = x.copy()
    r1 = identify.drop_test(x, 1000.0, TYRE_F["m"])
    r2 = identify.drop_test(x, 1000.0, TYRE_F["m"])
    assert r1.fit == r2.fit and r1.log_decrement == r2.log_decrement
    assert np.array_equal(x, keep) and x.flags.writeable
    with pytest.raises(dataclasses.FrozenInstanceError):
        r1.mass = 1.0
    with pytest.raises(ValueError):
        r1.acc[0] = 0.0


# ------------------------------------------------------------------------------ base excitation

BAND_FREQS = np.arange(3.0, 9.01, 0.5)


@pytest.mark.parametrize("case", [SEAT, dict(SEAT, k=40000.0), dict(SEAT, k=80000.0), MOUNT],
                         ids=["seat60k", "seat40k", "seat80k", "mount"])
@pytest.mark.parametrize("noise", [0.01, 0.05])
def test_base_excitation_stepped(case, noise):
    base, mass = stepped_records(case["k"], case["c"], case["m"], BAND_FREQS, noise=noise,
                                 seed=11)
    r = identify.base_excitation(base, mass, 500.0, case["m"], band=(4, 8), target="seat")
    assert r.kind == "stepped"
    assert np.array_equal(r.in_band, (r.frequency > 3.9) & (r.frequency < 8.1))
    assert rel(r.stiffness, case["k"]) < 0.03 and rel(r.damping, case["c"]) < 0.03
    kf, cf = r.stiffness_f[r.in_band], r.damping_f[r.in_band]
    if noise <= 0.01:
        # every frequency of the band, not only the mean
        assert np.all(np.abs(kf / case["k"] - 1) < 0.03)
        assert np.all(np.abs(cf / case["c"] - 1) < 0.03)
    # at 5 % noise the damping of the stiff mount far below resonance (4 Hz, alpha ~ 1.3,
    # phase ~ 5 deg) is poorly conditioned; there each value must lie within 4 of its
    # reported standard uncertainties instead
    assert np.all(np.abs(kf - case["k"]) < 4 * r.stiffness_f_std[r.in_band])
    assert np.all(np.abs(cf - case["c"]) < 4 * r.damping_f_std[r.in_band])
    assert np.all(r.phase > 0)   # the mass lags the base
    assert r.to_params() == {"seat": {"stiffness": r.stiffness, "damping": r.damping}}


def test_eq31_inverts_transmissibility_phase_is_lag():
    """Eq. 31 with phi = -arg H (lag) is the exact inverse; with a lead c flips sign."""
    f = np.linspace(0.5, 30.0, 60)
    for p in (SEAT, MOUNT):
        h = identify.transmissibility(f, p["k"], p["c"], p["m"])
        k, c = identify.eq31(np.abs(h), -np.angle(h), 2 * np.pi * f, p["m"])
        assert np.allclose(k, p["k"], rtol=1e-9) and np.allclose(c, p["c"], rtol=1e-9)
        _, c_lead = identify.eq31(np.abs(h), np.angle(h), 2 * np.pi * f, p["m"])
        assert np.allclose(c_lead, -p["c"], rtol=1e-9)


def test_base_excitation_stepped_with_frequencies_and_files(tmp_path):
    freqs = [4.0, 5.0, 6.0, 7.0, 8.0]
    base, mass = stepped_records(**MOUNT, freqs=freqs, noise=0.03, seed=4)
    paths = []
    for i, (b, m) in enumerate(zip(base, mass)):
        p = tmp_path / f"step{i}.csv"
        rows = ["time [s],base [m/s^2],mass [m/s^2]"]
        rows += [f"{j / 500.0:.4f},{bv:.9g},{mv:.9g}" for j, (bv, mv) in enumerate(zip(b, m))]
        p.write_text("\n".join(rows))
        paths.append(p)
    r = identify.base_excitation(paths, mass=MOUNT["m"], frequencies=freqs,
                                 target="cabin.front_mount")
    assert np.allclose(r.frequency, freqs)
    assert rel(r.stiffness, MOUNT["k"]) < 0.03 and rel(r.damping, MOUNT["c"]) < 0.03
    frag = r.to_params()
    assert frag == {"cabin": {"front_mount_stiffness": r.stiffness,
                              "front_mount_damping": r.damping}}
    with pytest.raises(RecordError, match="frequencies gives"):
        identify.base_excitation(base, mass, 500.0, MOUNT["m"], frequencies=[4, 5, 6, 7, 9])


@pytest.mark.parametrize("case", [SEAT, MOUNT], ids=["seat", "mount"])
@pytest.mark.parametrize("noise", [0.01, 0.03])
def test_base_excitation_sweep(case, noise):
    b, x = sweep_record(case["k"], case["c"], case["m"], noise=noise, seed=21)
    r = identify.base_excitation(b, x, 500.0, case["m"])
    assert r.kind == "sweep"
    assert r.in_band.sum() >= 10
    assert rel(r.stiffness, case["k"]) < 0.03 and rel(r.damping, case["c"]) < 0.03
    assert np.all(np.abs(r.stiffness_f[r.in_band] / case["k"] - 1) < 0.03)
    df = r.to_frame()
    assert list(df.columns)[:2] == ["frequency [Hz]", "alpha [-]"] and len(df) == r.frequency.size


# ------------------------------------------------------------------------------ longitudinal


@pytest.mark.parametrize("noise", [0.01, 0.03, 0.05])
@pytest.mark.parametrize("C,sigma,v", [(1.2e5, 0.45, 2.0), (2.0e5, 0.3, 1.21)])
def test_longitudinal_tyre(noise, C, sigma, v):
    t, s, F = longitudinal_record(C, sigma, v, noise=noise, seed=31)
    r = identify.longitudinal_tyre(t, s, F, v, target="tyre_rear")
    assert rel(r.slip_stiffness, C) < 0.03 and rel(r.relaxation_length, sigma) < 0.03
    assert rel(r.longitudinal_stiffness, C / sigma) < 0.05      # eq. 30
    assert rel(r.longitudinal_damping, C / v) < 0.03
    assert r.at_speed(2 * v)[1] == pytest.approx(r.slip_stiffness / (2 * v))
    assert r.to_params() == {"tyre_rear": {"slip_stiffness": r.slip_stiffness,
                                           "relaxation_length": r.relaxation_length}}


def test_longitudinal_tyre_from_csv(tmp_path):
    t, s, F = longitudinal_record(1.2e5, 0.45, 2.0, noise=0.02, seed=2)
    p = tmp_path / "long.csv"
    rows = ["time [s],slip [%],force [kN]"]
    rows += [f"{a:.4f},{100 * b:.9g},{c / 1000:.9g}" for a, b, c in zip(t, s, F)]
    p.write_text("\n".join(rows))
    r = identify.longitudinal_tyre(p, speed="7.2 km/h")
    assert r.speed == pytest.approx(2.0)
    assert rel(r.slip_stiffness, 1.2e5) < 0.03 and rel(r.relaxation_length, 0.45) < 0.03


# ------------------------------------------------------------------------------ bad records


def test_bad_drop_records():
    fs, m = 1000.0, TYRE_F["m"]
    x = drop_record(**TYRE_F, noise=0.01)
    with pytest.raises(RecordError, match="too short"):
        identify.drop_test(x[:40], fs, m)
    y = x.copy()
    y[1234] = np.nan
    with pytest.raises(RecordError, match=r"sample 1234 .*non-finite"):
        identify.drop_test(y, fs, m)
    lim = 0.7 * np.abs(x).max()
    with pytest.raises(RecordError, match="clipped"):
        identify.drop_test(np.clip(x, -lim, lim), fs, m)
    t = np.arange(6000) / fs
    rng = np.random.default_rng(0)
    sine = 10 * np.cos(2 * np.pi * 2.7 * t) + 0.05 * rng.standard_normal(t.size)
    with pytest.raises(RecordError, match="no decay"):
        identify.drop_test(sine, fs, m)
    with pytest.raises(RecordError, match="no decay"):
        identify.drop_test(rng.standard_normal(t.size), fs, m)
    with pytest.raises(ParameterError, match="mass"):
        identify.drop_test(x, fs, None)
    with pytest.raises(ParameterError, match="mass"):
        identify.drop_test(x, fs, -3.0)
    with pytest.raises(RecordError, match="fs"):
        identify.drop_test(x, None, m)


def test_bad_csv_records(tmp_path):
    def write(name, text):
        p = tmp_path / name
        p.write_text(text)
        return p

    good = "time [s],acc [m/s^2]\n" + "".join(f"{i / 1000:.3f},{math.sin(i / 9):.6f}\n"
                                              for i in range(200))
    lines = good.splitlines()
    bad_nan = write("nan.csv", "\n".join(lines[:50] + ["0.049,nan"] + lines[51:]))
    with pytest.raises(RecordError, match=r"nan\.csv:line 51: .*non-finite"):
        identify.drop_test(bad_nan, mass=1000)
    bad_fields = write("fields.csv", "\n".join(lines[:20] + ["0.019,1.0,2.0"] + lines[21:]))
    with pytest.raises(RecordError, match=r"fields\.csv:line 21: 3 fields.*mismatched"):
        identify.drop_test(bad_fields, mass=1000)
    bad_text = write("text.csv", "\n".join(lines[:10] + ["0.009,abc"] + lines[11:]))
    with pytest.raises(RecordError, match=r"text\.csv:line 11: .*'abc' is not a number"):
        identify.read_record(bad_text)
    no_unit = write("nounit.csv", "time [s],acc\n0,1\n0.001,2\n")
    with pytest.raises(RecordError, match=r"nounit\.csv:line 1: column 'acc' has no unit"):
        identify.read_record(no_unit)
    wrong_unit = write("unit.csv", "time [s],acc [N]\n0,1\n0.001,2\n")
    with pytest.raises(RecordError, match=r"unit\.csv:line 1: .*acceleration"):
        identify.read_record(wrong_unit, dimensions={"acc": "acceleration"})
    back = write("back.csv", "\n".join(lines[:30] + ["0.010,0.5"] + lines[31:]))
    with pytest.raises(RecordError, match=r"back\.csv:line 31: .*strictly increasing"):
        identify.read_record(back)
    with pytest.raises(RecordError, match="cannot read"):
        identify.read_record(tmp_path / "missing.csv")


def test_bad_base_excitation_records():
    base, mass = stepped_records(**SEAT, freqs=[4.0, 6.0, 8.0], noise=0.01)
    with pytest.raises(RecordError, match="mismatched lengths"):
        identify.base_excitation(base[0], mass[0][:-5], 500.0, SEAT["m"])
    with pytest.raises(RecordError, match="mismatched lengths"):
        identify.base_excitation(base, mass[:2], 500.0, SEAT["m"])
    lo_b, lo_m = stepped_records(**SEAT, freqs=[1.0, 2.0, 10.0], noise=0.01)
    with pytest.raises(RecordError, match="outside the band"):
        identify.base_excitation(lo_b, lo_m, 500.0, SEAT["m"], band=(4, 8))
    b, x = sweep_record(**SEAT, f0=10.0, f1=20.0, dur=60.0, noise=0.01)
    with pytest.raises(RecordError, match="outside the band"):
        identify.base_excitation(b, x, 500.0, SEAT["m"], mode="sweep")
    short_b, short_m = stepped_records(**SEAT, freqs=[4.0], dur=0.5)
    with pytest.raises(RecordError, match="too short"):
        identify.base_excitation(short_b, short_m, 500.0, SEAT["m"])
    clipped = [np.clip(base[0], -1.0, 1.0)] + base[1:]
    with pytest.raises(RecordError, match="clipped"):
        identify.base_excitation(clipped, mass, 500.0, SEAT["m"])
    nonfinite = [base[0].copy()] + base[1:]
    nonfinite[0][77] = np.inf
    with pytest.raises(RecordError, match="record 0: sample 77 .*non-finite"):
        identify.base_excitation(nonfinite, mass, 500.0, SEAT["m"])
    with pytest.raises(ParameterError, match="band"):
        identify.base_excitation(base, mass, 500.0, SEAT["m"], band=(8, 4))


def test_bad_longitudinal_records():
    t, s, F = longitudinal_record(1.2e5, 0.45, 2.0, noise=0.01)
    with pytest.raises(RecordError, match="does not vary"):
        identify.longitudinal_tyre(t, np.full_like(s, 0.05), F, 2.0)
    with pytest.raises(RecordError, match="mismatched lengths"):
        identify.longitudinal_tyre(t, s, F[:-1], 2.0)
    with pytest.raises(RecordError, match="too short"):
        identify.longitudinal_tyre(t[:10], s[:10], F[:10], 2.0)
    with pytest.raises(ParameterError, match="speed"):
        identify.longitudinal_tyre(t, s, F, 0.0)
    F2 = F.copy()
    F2[500] = np.nan
    with pytest.raises(RecordError, match="sample 500 .*non-finite"):
        identify.longitudinal_tyre(t, s, F2, 2.0)


# ------------------------------------------------------------------------------ parameters


def test_parameter_fragments_and_toml(tmp_path):
    drop = identify.drop_test(drop_record(**TYRE_F, noise=0.01), 1000.0, TYRE_F["m"])
    seat_b, seat_m = stepped_records(**SEAT, freqs=[4, 5, 6, 7, 8], noise=0.01)
    seat = identify.base_excitation(seat_b, seat_m, 500.0, SEAT["m"], target="seat")
    t, s, F = longitudinal_record(1.2e5, 0.45, 2.0, noise=0.01)
    lon = identify.longitudinal_tyre(t, s, F, 2.0)
    # names and SI values exactly as the parameter schema spells them
    assert drop.to_params("tyre_front") == {"tyre_front": {"stiffness": drop.fit.stiffness,
                                                           "damping": drop.fit.damping}}
    ld = drop.to_params("tyre_rear", method="log_decrement")
    assert ld["tyre_rear"]["damping"] == drop.log_decrement.damping
    assert seat.to_params("cabin.rear_mount") == {
        "cabin": {"rear_mount_stiffness": seat.stiffness, "rear_mount_damping": seat.damping}}
    custom = seat.to_params(stiffness_key="cabin.front_mount_stiffness",
                            damping_key="cabin.front_mount_damping")
    assert set(custom["cabin"]) == {"front_mount_stiffness", "front_mount_damping"}
    with pytest.raises(ParameterError, match="not a known target"):
        drop.to_params("tyre_middle")
    with pytest.raises(ParameterError, match="name the target"):
        drop.to_params()
    with pytest.raises(ParameterError, match="tyre_front"):
        lon.to_params("seat")
    text = identify.params_toml(drop.to_params("tyre_front"), seat,
                                lon.to_params("tyre_front"))
    back = tomllib.loads(text)
    assert back == {"tyre_front": {"stiffness": drop.stiffness, "damping": drop.damping,
                                   "slip_stiffness": lon.slip_stiffness,
                                   "relaxation_length": lon.relaxation_length},
                    "seat": {"stiffness": seat.stiffness, "damping": seat.damping}}
    assert tomllib.loads(drop.to_toml("tyre_front")) == drop.to_params("tyre_front")
    with pytest.raises(ParameterError, match="given twice"):
        identify.params_toml(drop.to_params("seat"), seat)


@pytest.mark.skipif(not hasattr(tr, "load_params"), reason="tr.load_params not available yet")
def test_fragment_accepted_by_load_params(tmp_path):
    drop = identify.drop_test(drop_record(**TYRE_F, noise=0.01), 1000.0, TYRE_F["m"])
    seat_b, seat_m = stepped_records(**SEAT, freqs=[4, 5, 6, 7, 8], noise=0.01)
    seat = identify.base_excitation(seat_b, seat_m, 500.0, SEAT["m"], target="seat")
    p = tmp_path / "identified.toml"
    t, s, F = longitudinal_record(1.2e5, 0.45, 2.0, noise=0.01)
    lon = identify.longitudinal_tyre(t, s, F, 2.0)
    mount_b, mount_m = stepped_records(**MOUNT, freqs=[4, 5, 6, 7, 8], noise=0.01)
    mount = identify.base_excitation(mount_b, mount_m, 500.0, MOUNT["m"])
    p.write_text(identify.params_toml(drop.to_params("tyre_front"), seat,
                                      lon.to_params("tyre_front"),
                                      mount.to_params("cabin.front_mount"),
                                      mount.to_params("cabin.rear_mount")))
    params = tr.load_params(p)
    expect = {"tyre_front.stiffness": drop.stiffness, "tyre_front.damping": drop.damping,
              "tyre_front.slip_stiffness": lon.slip_stiffness,
              "tyre_front.relaxation_length": lon.relaxation_length,
              "seat.stiffness": seat.stiffness, "seat.damping": seat.damping,
              "cabin.front_mount_stiffness": mount.stiffness,
              "cabin.front_mount_damping": mount.damping,
              "cabin.rear_mount_stiffness": mount.stiffness,
              "cabin.rear_mount_damping": mount.damping}
    for key, value in expect.items():
        assert params[key] == pytest.approx(value, rel=1e-12), key


def test_plots_return_matplotlib_objects():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    drop = identify.drop_test(drop_record(**TYRE_F, noise=0.02), 1000.0, TYRE_F["m"])
    ax = drop.plot()
    assert isinstance(ax, matplotlib.axes.Axes) and len(ax.lines) == 3
    b, m = stepped_records(**SEAT, freqs=[4, 5, 6, 7, 8], noise=0.01)
    fig = identify.base_excitation(b, m, 500.0, SEAT["m"]).plot()
    assert isinstance(fig, matplotlib.figure.Figure) and len(fig.axes) == 2
    t, s, F = longitudinal_record(1.2e5, 0.45, 2.0, noise=0.01)
    ax = identify.longitudinal_tyre(t, s, F, 2.0).plot()
    assert isinstance(ax, matplotlib.axes.Axes)
    fitted = ax.lines[1].get_ydata()
    assert np.sqrt(np.mean((fitted - F) ** 2)) < 0.05 * np.std(F)
    plt.close("all")


def test_records_with_semicolons_tabs_and_mm_per_s2_are_read_alike(tmp_path):
    # a data logger's export: semicolon or tab separated, accelerations in mm/s^2 or cm/s^2;
    # both readers (the rig's and the comfort records') read it the same, to SI
    from tractor_ride.comfort.records import load_record

    rows = [(0.0, 100.0), (0.01, 200.0), (0.02, 300.0)]
    for sep, unit, f in ((";", "mm/s^2", 1e-3), ("\t", "cm/s^2", 1e-2)):
        p = tmp_path / f"r{len(sep)}{unit[0]}.csv"
        p.write_text(f"time [s]{sep}acc [{unit}]\n" + "".join(f"{t}{sep}{a}\n" for t, a in rows))
        expected = np.array([a for _, a in rows]) * f
        np.testing.assert_allclose(identify.read_record(p).channels["acc"], expected)
        np.testing.assert_allclose(load_record(p)[1]["acc"], expected)
