"""Tests of tractor_ride.spectra: Parseval, sines, one-third octaves, H1, records."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import signal

from tractor_ride import comfort, spectra as sp
from tractor_ride.errors import ParameterError, RecordError

FS = 100.0


def test_parseval_exact_for_boxcar_segments():
    # boxcar window, no overlap, segments tiling the record: sum(G) df is exactly the mean of
    # the segments' variances (each segment's mean removed by detrend="constant")
    rng = np.random.default_rng(0)
    x = 3.0 + rng.standard_normal(4096)
    p = sp.psd(x, FS, nperseg=512, window="boxcar", overlap=0.0)
    seg_var = np.mean([np.var(s) for s in x.reshape(8, 512)])
    assert p.rms() ** 2 == pytest.approx(seg_var, rel=1e-10)


def test_parseval_hann_welch_matches_variance():
    rng = np.random.default_rng(1)
    x = 0.7 * rng.standard_normal(200_000)
    p = sp.psd(x, FS, nperseg=1024)
    assert p.rms() == pytest.approx(np.std(x), rel=0.01)
    assert p.frequency[0] == 0.0 and p.frequency[-1] == pytest.approx(FS / 2)


def test_sine_power_and_units():
    a, n = 2.0, 1024
    f0 = 64 * FS / n  # on a bin
    t = np.arange(8 * n) / FS
    p = sp.psd(a * np.sin(2 * np.pi * f0 * t), FS, nperseg=n, unit="m/s^2")
    assert p.rms() == pytest.approx(a / math.sqrt(2), rel=1e-9)
    assert p.rms(f0 - 0.5, f0 + 0.5) == pytest.approx(a / math.sqrt(2), rel=1e-9)
    assert p.density_unit == "(m/s^2)^2/Hz"
    assert list(p.to_frame().columns) == ["frequency [Hz]", "psd [(m/s^2)^2/Hz]"]
    assert sp.dominant_frequency(a * np.sin(2 * np.pi * f0 * t), FS, (1, 20),
                                 nperseg=n) == pytest.approx(f0, abs=1e-9)


def test_psd_bad_arguments():
    with pytest.raises(ParameterError, match="nperseg = 5000"):
        sp.psd(np.zeros(100), FS, nperseg=5000)
    with pytest.raises(ParameterError, match="overlap"):
        sp.psd(np.zeros(100), FS, nperseg=50, overlap=1.0)
    with pytest.raises(ParameterError, match="window = 'nope'"):
        sp.psd(np.zeros(100), FS, nperseg=50, window="nope")


def test_third_octave_of_a_sine_and_weighting():
    a = 1.5
    t = np.arange(0, 120, 1 / FS)
    x = a * np.sin(2 * np.pi * 10.0 * t)
    b = sp.third_octave_rms(x, FS, fmin=1.0, fmax=40.0)
    i = int(np.flatnonzero(b.nominal == 10.0)[0])
    assert b.rms[i] == pytest.approx(a / math.sqrt(2), rel=0.01)
    assert np.all(np.delete(b.rms, [i - 1, i, i + 1]) < 1e-3 * b.rms[i])
    assert list(b.nominal[:4]) == [1.0, 1.25, 1.6, 2.0]
    assert np.allclose(b.upper / b.lower, 10 ** 0.1)
    bw = sp.third_octave_rms(x, FS, fmin=1.0, fmax=40.0, weighting="Wk")
    assert bw.rms[i] == pytest.approx(b.rms[i] * abs(comfort.weighting_response("Wk", 10.0)),
                                      rel=1e-9)


def test_third_octave_bands_sum_to_band_limited_power():
    rng = np.random.default_rng(3)
    x = rng.standard_normal(60_000)
    b = sp.third_octave_rms(x, FS, fmin=1.0, fmax=20.0)
    p = sp.psd(x, FS, nperseg=4096)
    want = math.sqrt(sp._band_power(p, b.lower[0], b.upper[-1]))
    assert math.sqrt(np.sum(b.rms ** 2)) == pytest.approx(want, rel=0.02)


def _resonator(f0=3.0, zeta=0.2, fs=FS):
    w = 2 * np.pi * f0
    return signal.bilinear([w * w], [1.0, 2 * zeta * w, w * w], fs)


def test_transmissibility_h1_of_a_known_filter():
    rng = np.random.default_rng(4)
    x = rng.standard_normal(120_000)
    b, a = _resonator()
    y = signal.lfilter(b, a, x)
    clean = sp.transmissibility(x, y, FS, nperseg=1024)
    _, h = signal.freqz(b, a, worN=clean.frequency, fs=FS)
    m = (clean.frequency > 0.5) & (clean.frequency < 15.0)
    assert np.max(np.abs(clean.magnitude[m] / np.abs(h[m]) - 1)) < 0.02
    assert np.max(np.abs(np.angle(clean.H[m] / h[m]))) < 0.02
    assert np.min(clean.coherence[m]) > 0.98  # < 1 only by segment-edge leakage
    # noise on the output: H1 stays unbiased where the signal dominates, coherence drops
    tr = sp.transmissibility(x, y + 0.1 * rng.standard_normal(x.size), FS, nperseg=1024)
    strong = m & (np.abs(h) > 0.5)
    assert np.max(np.abs(tr.magnitude[strong] / np.abs(h[strong]) - 1)) < 0.05
    assert np.median(tr.coherence[m]) < np.median(clean.coherence[m])
    # the resonance peak of |H| sits at f0 sqrt(1 - 2 zeta^2)
    fpk = sp._peak(tr.frequency, tr.magnitude, (1.0, 10.0))
    assert fpk == pytest.approx(3.0 * math.sqrt(1 - 2 * 0.2 ** 2), abs=0.1)


def test_dominant_frequency_of_noisy_sine():
    rng = np.random.default_rng(5)
    t = np.arange(0, 300, 1 / FS)
    x = np.sin(2 * np.pi * 3.33 * t) + 0.5 * rng.standard_normal(t.size)
    assert sp.dominant_frequency(x, FS, (1.0, 10.0)) == pytest.approx(3.33, abs=0.02)
    with pytest.raises(ParameterError, match="band"):
        sp.dominant_frequency(x, FS, (60.0, 70.0))


def test_compare_measured_and_simulated_on_one_grid():
    rng = np.random.default_rng(6)
    tm = np.arange(0, 120, 1 / 200.0)
    ts = np.arange(0, 120, 1 / 250.0)
    xm = np.sin(2 * np.pi * 2.5 * tm) + 0.2 * rng.standard_normal(tm.size)
    xs = 1.1 * (np.sin(2 * np.pi * 2.5 * ts) + 0.2 * rng.standard_normal(ts.size))
    r = sp.compare(tm, xm, ts, xs, weighting="Wk", unit="m/s^2")
    assert r.frequency[-1] <= 100.0 and r.frequency[1] == pytest.approx(0.1)
    assert r.summary["measured_peak_frequency"] == pytest.approx(2.5, abs=0.02)
    assert r.summary["simulated_peak_frequency"] == pytest.approx(2.5, abs=0.02)
    assert r.summary["rms_difference"] == pytest.approx(
        r.summary["simulated_rms"] - r.summary["measured_rms"])
    assert r.summary["rms_relative_difference"] == pytest.approx(0.1, abs=0.01)
    assert r.summary["measured_weighted_rms"] == pytest.approx(
        comfort.weighted_rms(xm, 200.0, "Wk"))
    k = int(np.argmin(np.abs(r.frequency - 2.5)))  # sine bin: power ratio 1.1^2
    assert r.simulated_psd[k] / r.measured_psd[k] == pytest.approx(1.21, rel=0.05)
    assert len(r.to_frame()) == r.frequency.size and "measured_rms" in r.to_series()
    with pytest.raises(ParameterError, match="uniformly"):
        sp.compare(np.r_[0, 1, 3, 4, 5.0], np.zeros(5), ts, xs)


def _write(tmp_path, text, name="rec.csv"):
    p = tmp_path / name
    p.write_text(text)
    return p


def test_load_record_converts_to_si(tmp_path):
    p = _write(tmp_path, "# rig test 3\n"
               "time [ms],seat_acc_z [m/s^2],floor [g],pitch [deg/s^2],load [kN],defl [mm]\n"
               "0,0.5,1,180,1.5,2\n10,-0.5,0.5,90,2,4\n20,0.25,0,0,0,0\n")
    t, ch, units = sp.load_record(p, with_units=True)
    assert np.allclose(t, [0, 0.01, 0.02])
    assert np.allclose(ch["seat_acc_z"], [0.5, -0.5, 0.25])
    assert np.allclose(ch["floor"], [9.80665, 4.903325, 0])
    assert np.allclose(ch["pitch"], [math.pi, math.pi / 2, 0])
    assert np.allclose(ch["load"], [1500, 2000, 0])
    assert np.allclose(ch["defl"], [0.002, 0.004, 0])
    assert units == {"seat_acc_z": "m/s^2", "floor": "m/s^2", "pitch": "rad/s^2",
                     "load": "N", "defl": "m"}
    t2, ch2 = sp.load_record(p)
    assert set(ch2) == set(ch)


@pytest.mark.parametrize("text, match", [
    ("time [s],a\n0,1\n1,2\n", r"line 1, column 2: header 'a' has no unit"),
    ("time [s],a [m/s^2]\n0,1\n1,x\n", r"line 3, column 2 \(a\): 'x' is not a number"),
    ("time [s],a [m/s^2]\n0,1\n0,2\n", r"line 3: time does not increase"),
    ("time [s],a [furlong]\n0,1\n1,2\n", r"unit \[furlong\] is not known"),
    ("time [s],a [m/s^2]\n0,1\n1,2,3\n", r"line 3: 3 fields, the header has 2"),
    ("a [m/s^2],time [s]\n0,1\n1,2\n", r"first column must be time"),
    ("time [s],a [m/s^2]\n0,nan\n1,2\n", r"line 2, column 2 \(a\): value 'nan' is not finite"),
])
def test_load_record_errors_name_file_and_line(tmp_path, text, match):
    p = _write(tmp_path, text)
    with pytest.raises(RecordError, match=match) as e:
        sp.load_record(p)
    assert str(p) in str(e.value)


def test_load_record_missing_file(tmp_path):
    with pytest.raises(RecordError, match="cannot be read"):
        sp.load_record(tmp_path / "none.csv")


def test_compare_takes_times_written_to_a_few_decimals():
    # a 256 Hz record with its time written to 6 decimals (steps 0.003906 and 0.003907 s) is
    # uniformly sampled; a record with one step 1 % long is not
    t = np.round(np.arange(2048) / 256.0, 6)
    x = np.sin(2 * np.pi * 3.0 * t)
    c = sp.compare(t, x, np.arange(2048) / 256.0, x)
    assert c.summary["rms_difference"] == pytest.approx(0.0, abs=1e-6)
    bad = t.copy()
    bad[1000:] += 0.01 / 256.0
    with pytest.raises(ParameterError, match="not uniformly sampled"):
        sp.compare(bad, x, t, x)
