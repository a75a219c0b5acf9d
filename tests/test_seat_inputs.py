"""Tests of tractor_ride.seat.inputs: the seat-test table inputs meet their targets.

References:
* The class definitions (filters, RMS, band) of the HVLab HRV Toolbox, hvtestsignal.m issue 2.1,
  and its target PSD levels, hvtestspectrum.m issue 1.1 (ISVR, University of Southampton); the
  values ag1-ag3 and em1 quoted again in issue 25 are checked against INPUTS below as a second
  transcription.
* The band RMS is checked with a second implementation: the record's spectrum (one FFT) times
  the squared modulus of the analogue 8-pole Butterworth band, summed (Parseval), against the
  module's causal digital filters.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import signal

from tractor_ride.errors import ParameterError
from tractor_ride.seat import inputs as si

NAMES = list(si.INPUTS)


def _fft_band_rms(acc: np.ndarray, fs: float, band: tuple[float, float]) -> float:
    """Band RMS from the spectrum: analogue |H|^2 of the 8-pole Butterworth band (second
    implementation of band_rms)."""
    x = acc - acc.mean()
    spec = np.fft.rfft(x)
    f = np.fft.rfftfreq(x.size, 1.0 / fs)
    with np.errstate(divide="ignore"):
        h2 = 1.0 / (1.0 + (band[0] / f) ** 16) / (1.0 + (f / band[1]) ** 16)
    h2[0] = 0.0
    weight = np.full(f.size, 2.0)
    weight[0] = 1.0
    if x.size % 2 == 0:
        weight[-1] = 1.0
    return math.sqrt(float(np.sum(weight * h2 * np.abs(spec) ** 2)) / x.size ** 2)


def test_the_issue_s_numbers_are_the_table_s():
    # issue 25 quotes the HVLab toolbox for ag1-ag3 and em1
    expect = {"ag1": (8, 3.0, 8, 3.5, 2.26), "ag2": (8, 2.1, 8, 2.6, 1.94),
              "ag3": (8, 1.95, 8, 2.45, 1.74), "em1": (4, 1.5, 4, 2.5, 1.71)}
    for name, (nh, fh, nl, fl, rms) in expect.items():
        s = si.INPUTS[name]
        assert (s.highpass_order, s.highpass_corner, s.lowpass_order, s.lowpass_corner,
                s.rms) == (nh, fh, nl, fl, rms)
        assert s.band == (0.89, 11.22)
    assert len(NAMES) == 16 and all(s.source.startswith("HVLab") for s in si.INPUTS.values())


@pytest.mark.parametrize("seed", [0, 7])
@pytest.mark.parametrize("name", NAMES)
def test_band_rms_within_two_percent_of_the_target(name, seed):
    spec = si.INPUTS[name]
    t, acc = si.table_input(name, duration=120.0, fs=200.0, seed=seed)
    assert t.size == acc.size == 24000 and t[1] == pytest.approx(1.0 / 200.0)
    assert si.band_rms(acc, 200.0, spec.band) == pytest.approx(spec.rms, rel=1e-12)
    # the second implementation: within the 2 % of ISO 10326-1's tolerance the issue asks
    assert _fft_band_rms(acc, 200.0, spec.band) == pytest.approx(spec.rms, rel=0.02)


@pytest.mark.parametrize("name", NAMES)
def test_target_psd_level_agrees_with_the_target_rms(name):
    """hvtestspectrum.m's PSD level against hvtestsignal.m's RMS: the toolbox's two files
    agree within 0.5 %, except em7 (documented in INPUTS['em7'].note: 2.26, not 2.36 m/s^2)."""
    spec = si.INPUTS[name]
    f = np.linspace(0.0, 60.0, 600_001)
    with np.errstate(divide="ignore"):
        band = 1.0 / (1.0 + (spec.band[0] / f) ** 16) / (1.0 + (f / spec.band[1]) ** 16)
    band[0] = 0.0
    rms = math.sqrt(np.trapezoid(si.target_psd(name, f) * band, f))
    if name == "em7":
        assert spec.note and rms == pytest.approx(2.255, abs=0.005)
        assert 0.04 < 1.0 - rms / spec.rms < 0.05
    else:
        assert not spec.note
        assert rms == pytest.approx(spec.rms, rel=0.005)


def _crossings(f, psd, level):
    """Lowest and highest frequency where ``psd`` is at or above ``level`` (interpolated)."""
    above = np.flatnonzero(psd >= level)
    i, j = above[0], above[-1]
    lo = np.interp(level, [psd[i - 1], psd[i]], [f[i - 1], f[i]])
    hi = np.interp(level, [psd[j + 1], psd[j]], [f[j + 1], f[j]])
    return lo, hi


@pytest.mark.parametrize("name", NAMES)
def test_spectrum_has_the_shape_of_the_filters(name):
    """Welch PSD of a 1-h record at 100 samples/s against the design PSD |Hh Hl|^2 scaled
    to the same band RMS: the -3 dB points (half the design's peak) within 4 % or 0.05 Hz, the
    level at each corner (where the design holds that filter's own -3 dB) and across the pass
    band (design above 30 % of its peak) within 1 dB."""
    spec = si.INPUTS[name]
    fs = 100.0
    _, acc = si.table_input(name, duration=3600.0, fs=fs, seed=3)
    f, pxx = signal.welch(acc, fs, nperseg=4096)
    design = si.target_psd(name, f)
    with np.errstate(divide="ignore"):
        band = 1.0 / (1.0 + (spec.band[0] / f) ** 16) / (1.0 + (f / spec.band[1]) ** 16)
    band[0] = 0.0
    design *= spec.rms ** 2 / np.trapezoid(design * band, f)
    smooth = np.convolve(pxx, np.ones(7) / 7.0, mode="same")
    lo, hi = _crossings(f, smooth, 0.5 * design.max())
    dlo, dhi = _crossings(f, design, 0.5 * design.max())
    assert lo == pytest.approx(dlo, rel=0.04, abs=0.05)
    assert hi == pytest.approx(dhi, rel=0.04, abs=0.05)
    for fc in (spec.highpass_corner, spec.lowpass_corner):
        k = int(np.argmin(np.abs(f - fc)))
        assert abs(10.0 * np.log10(smooth[k] / design[k])) < 1.0, fc
    passband = design > 0.3 * design.max()
    assert np.all(np.abs(10.0 * np.log10(smooth[passband] / design[passband])) < 1.0)


def test_the_toolbox_s_digital_filters_fall_below_the_analogue_shape():
    """Why the spectrum is shaped in the frequency domain (inputs module docstring): em9's
    bilinear 4-pole high-pass and 2-pole low-pass give at 14 Hz 78 % of the analogue PSD at
    100 samples/s and 94 % at 200 samples/s."""
    spec = si.INPUTS["em9"]
    for fs, ratio in ((100.0, 0.78), (200.0, 0.94)):
        hp = signal.butter(spec.highpass_order, spec.highpass_corner, "highpass", fs=fs,
                           output="sos")
        lp = signal.butter(spec.lowpass_order, spec.lowpass_corner, "lowpass", fs=fs,
                           output="sos")
        h = signal.sosfreqz(hp, worN=[14.0], fs=fs)[1] * signal.sosfreqz(lp, worN=[14.0], fs=fs)[1]
        digital = spec.psd_level * abs(h[0]) ** 2
        assert digital / si.target_psd("em9", 14.0) == pytest.approx(ratio, abs=0.01)


def test_the_same_seed_gives_the_same_record_and_another_seed_another():
    a = si.table_input("ag2", 30.0, 200.0, seed=11)
    b = si.table_input("ag2", 30.0, 200.0, seed=11)
    c = si.table_input("ag2", 30.0, 200.0, seed=12)
    assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])
    assert not np.allclose(a[1], c[1])


def test_units_text_and_case_are_read():
    t1, a1 = si.table_input("AG1", "1 min", "0.2 kHz", 4, "500 ms")
    t2, a2 = si.table_input("ag1", 60.0, 200.0, 4, 0.5)
    assert np.array_equal(a1, a2) and np.array_equal(t1, t2)


def test_an_unknown_class_is_refused_with_the_valid_ones():
    with pytest.raises(ParameterError) as err:
        si.table_input("ag4")
    message = str(err.value)
    assert "'ag4'" in message and all(name in message for name in NAMES)
    with pytest.raises(ParameterError):
        si.target_psd("EM10", [1.0])


@pytest.mark.parametrize("kwargs, text", [
    ({"fs": 50.0}, "100"), ({"duration": 0.8}, "taper"), ({"seed": -1}, "seed"),
    ({"duration": "3 kg"}, "duration"), ({"taper": -0.1}, "taper"),
    ({"duration": 0.005, "taper": 0.0}, "2 samples")])
def test_bad_arguments_are_refused(kwargs, text):
    with pytest.raises(ParameterError, match=text):
        si.table_input("em1", **kwargs)


def test_taper_starts_and_ends_the_record_at_zero():
    _, acc = si.table_input("it1", 20.0, 200.0, seed=1, taper=1.0)
    assert acc[0] == 0.0 and acc[-1] == 0.0
    _, raw = si.table_input("it1", 20.0, 200.0, seed=1, taper=0.0)
    assert raw[0] != 0.0


def test_table_motion_integrates_to_zero_mean_velocity_and_displacement():
    fs = 200.0
    t, z, v, a = si.table_motion("em1", 120.0, fs, seed=2)
    _, acc = si.table_input("em1", 120.0, fs, seed=2)
    assert np.allclose(a, acc - acc.mean(), atol=1e-14)
    assert abs(z.mean()) < 1e-12 and abs(v.mean()) < 1e-12
    # central differences: the derivative of z is v and of v is a (to the differences'
    # truncation, (omega dt)^2 / 6 = 0.2 % at 3 Hz)
    for x, dx in ((z, v), (v, a)):
        err = np.gradient(x, 1.0 / fs)[1:-1] - dx[1:-1]
        assert np.sqrt(np.mean(err ** 2)) < 0.01 * np.sqrt(np.mean(dx ** 2))


def test_table_motion_has_no_drift_from_its_tapers():
    # reference: the untapered record, integrated the same way. The tapers' leakage into the
    # lowest bins, integrated twice, was a drift of 29-58 mm RMS (71-146 mm peak) on ag2
    # against the untapered record's 9.0-9.4 mm; without the content below a quarter of the
    # band's lower edge the two agree within 2 %
    for seed in (1, 2, 3):
        _, z, _, a = si.table_motion("ag2", 60.0, 200.0, seed=seed)
        _, raw = si.table_input("ag2", 60.0, 200.0, seed=seed, taper=0.0)
        z0 = si.integrate_acceleration(raw, 200.0)[0]
        assert np.std(z) == pytest.approx(np.std(z0), rel=0.02), seed
        assert np.max(np.abs(z)) < 0.04
        _, acc = si.table_input("ag2", 60.0, 200.0, seed=seed)
        assert np.allclose(a, acc - acc.mean(), atol=1e-14)  # the acceleration is the input's


def test_sine_sweep_frequency_follows_the_log_law():
    f0, f1, duration, fs = 0.5, 20.0, 120.0, 400.0
    t, acc = si.sine_sweep(f0, f1, duration, "1.5 m/s2", fs)
    assert t[0] == 0.0 and t[-1] == pytest.approx(duration) and acc[0] == 0.0
    assert np.max(np.abs(acc)) == pytest.approx(1.5, rel=1e-4)
    # upward zero crossings, interpolated: one period between neighbours
    k = np.flatnonzero((acc[:-1] < 0) & (acc[1:] >= 0))
    tz = t[k] - acc[k] * (t[k + 1] - t[k]) / (acc[k + 1] - acc[k])
    mid = 0.5 * (tz[1:] + tz[:-1])
    f_est = 1.0 / np.diff(tz)
    assert np.allclose(f_est, si.sweep_frequency(mid, f0, f1, duration), rtol=0.01)
    # cycles: f0 T (r - 1) / ln r for r = f1 / f0
    cycles = f0 * duration * (f1 / f0 - 1.0) / math.log(f1 / f0)
    assert abs(k.size - cycles) <= 1.0


def test_sine_sweep_goes_down_too_and_refuses_bad_arguments():
    t, acc = si.sine_sweep(10.0, 1.0, 30.0, 1.0, 200.0)
    assert si.sweep_frequency(t[-1], 10.0, 1.0, 30.0) == pytest.approx(1.0)
    with pytest.raises(ParameterError, match="different"):
        si.sine_sweep(2.0, 2.0, 10.0, 1.0, 100.0)
    with pytest.raises(ParameterError, match="fs"):
        si.sine_sweep(1.0, 60.0, 10.0, 1.0, 100.0)
    with pytest.raises(ParameterError, match="amplitude"):
        si.sine_sweep(1.0, 10.0, 10.0, 0.0, 100.0)
