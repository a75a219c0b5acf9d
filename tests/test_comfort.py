"""Tests of tractor_ride.comfort against the standards' tables and closed forms.

References (see the headers of the files in tests/data/):
* tests/data/iso2631_1_weighting_factors.csv: ISO 2631-1:1997 Tables 3 and 4, weighting factors
  at the nominal one-third-octave frequencies, 3 significant figures.
* tests/data/iso8041_reference_values.csv: values at the 100 rad/s reference frequency.
"""

from __future__ import annotations

import csv
import math
from decimal import Decimal
from pathlib import Path

import numpy as np
import pytest

from tractor_ride import comfort as c
from tractor_ride.errors import ParameterError

DATA = Path(__file__).parent / "data"


def _rows(name):
    with open(DATA / name, newline="") as fh:
        return list(csv.DictReader(line for line in fh if not line.startswith("#")))


def _half_unit(text: str) -> float:
    """Half a unit of the last printed digit of a tabulated value (its rounding bound)."""
    return 0.5 * 10.0 ** Decimal(text).as_tuple().exponent


TABLE = _rows("iso2631_1_weighting_factors.csv")


@pytest.mark.parametrize("row", [r for r in TABLE if r["status"] == "ok"],
                         ids=lambda r: f"{r['weighting']}@{r['frequency_hz']}")
def test_analogue_matches_iso2631_table(row):
    # The table prints 3 significant figures (2 for the smallest entries). Criteria:
    # * 3-figure entries: within 0.5 % (the tolerance; half a unit of the last digit is
    #   0.05-0.5 % for them);
    # * every entry: within one unit of the last printed digit. Pure rounding would give half a
    #   unit; two entries (Wk 1.25 Hz: 0.55 units, Wk 16 Hz: 0.70 units, i.e. 0.11 % and 0.09 %)
    #   exceed it, which points to rounding in the standard's own computation, not to a wrong
    #   formula. For the 2-figure entries (0.64, 0.31, 0.25, 0.097) one unit is 1-3 %, and 0.5 %
    #   cannot be asked of a value printed to 2 figures.
    f = float(row["frequency_hz"])
    got = 1000.0 * abs(c.weighting_response(row["weighting"], f))
    table = float(row["factor_x1000"])
    assert abs(got - table) <= 2 * _half_unit(row["factor_x1000"]) * (1 + 1e-9), (got, table)
    if len(Decimal(row["factor_x1000"]).as_tuple().digits) >= 3:  # significant figures
        assert abs(got / table - 1) <= 0.005, (got, table)


def test_table_covers_all_iso_weightings_and_range():
    names = {r["weighting"] for r in TABLE}
    assert names == {"Wk", "Wd", "Wf", "Wc", "We", "Wj"}
    wk = [float(r["frequency_hz"]) for r in TABLE if r["weighting"] == "Wk"]
    assert min(wk) == 0.1 and max(wk) == 400.0 and len(wk) == 37


def test_flagged_table_entries():
    rows = {(r["weighting"], r["frequency_hz"]): r for r in TABLE if r["status"] != "ok"}
    assert set(rows) == {("Wd", "10"), ("Wj", "4")}
    # Wd and We differ only in f3 = f4 (2 Hz vs 1 Hz): in the a-v region Wd(10 Hz) = We(5 Hz),
    # and Table 4 gives We(5 Hz) = 202, so the formula, not the transcribed 212, is right.
    we5 = next(float(r["factor_x1000"]) for r in TABLE
               if r["weighting"] == "We" and r["frequency_hz"] == "5")
    assert abs(1000 * abs(c.weighting_response("Wd", 10.0)) - we5) <= 0.5
    for (name, f), r in rows.items():
        assert abs(1000 * abs(c.weighting_response(name, float(f))) / float(r["factor_x1000"])
                   - 1) > 0.04


@pytest.mark.parametrize("row", _rows("iso8041_reference_values.csv"),
                         ids=lambda r: r["weighting"])
def test_reference_frequency_values(row):
    got = abs(c.weighting_response(row["weighting"], float(row["frequency_hz"])))
    assert abs(got - float(row["value"])) <= _half_unit(row["value"]) * (1 + 1e-9)


def test_wb_is_close_to_wk_in_the_4_8_hz_band():
    # BS 6841 Wb and ISO 2631-1 Wk are meant for the same axis; they agree within 10 % at 4-8 Hz.
    f = np.array([4.0, 5.0, 6.3, 8.0])
    ratio = np.abs(c.weighting_response("Wb", f)) / np.abs(c.weighting_response("Wk", f))
    assert np.all(np.abs(ratio - 1) < 0.1)


def _amplitude(y, t, f):
    """Least-squares amplitude of a sine of frequency f in y(t)."""
    m = np.column_stack([np.sin(2 * np.pi * f * t), np.cos(2 * np.pi * f * t)])
    coef, *_ = np.linalg.lstsq(m, y, rcond=None)
    return math.hypot(*coef)


WORST_DIGITAL = {}


@pytest.mark.parametrize("method", ["fft", "bilinear"])
@pytest.mark.parametrize("fs", [200.0, 400.0])
@pytest.mark.parametrize("name", list(c.WEIGHTINGS))
def test_digital_filter_sines_within_2_percent(name, fs, method):
    freqs = 10.0 ** (np.arange(-10, 27) / 10.0)
    freqs = freqs[freqs <= fs / 5 * (1 + 1e-9)]
    worst = 0.0
    for f in freqs:
        settle = 60.0 if name == "Wf" else 20.0
        t = np.arange(0.0, settle + max(10.0, 10.0 / f), 1 / fs)
        y = c.weight(np.sin(2 * np.pi * f * t), fs, name, method=method)
        m = t >= settle
        want = abs(c.weighting_response(name, f))
        err = abs(_amplitude(y[m], t[m], f) / want - 1)
        worst = max(worst, err)
    WORST_DIGITAL[(name, fs, method)] = worst
    assert worst <= 0.02
    if method == "fft":  # the spectrum is weighted by the analogue response itself
        assert worst < 1e-3


@pytest.mark.parametrize("name", ["Wk", "Wd", "Wf", "Wb"])
def test_default_padding_outlasts_the_impulse_response(name):
    # the slowest pole decays by e^-36 within impulse_decay_time; the default padding is the
    # longer of that and 60 s (101 s for Wf, whose high-pass is at 0.08 Hz)
    fs = 500.0
    slowest = min(-np.roots(den).real.max() for _, den in c._sections(name))
    assert c.impulse_decay_time(name) == pytest.approx(36.0 / slowest)
    pad = c.default_pad(name)
    assert pad == max(60.0, 36.0 / slowest)
    assert (pad > 100.0) == (name == "Wf")
    # the weighted record then hardly depends on it: against a padding five times as long, the
    # weighted RMS and VDV agree to 1e-6 and each sample to 1e-5 of the peak (the spectrum is
    # cut at fs/2, which leaves the FFT realisation a slowly decaying tail; measured 3e-6 for
    # Wk), on a record that ends in a step (the longest tail) and on noise
    rng = np.random.default_rng(5)
    n = int(30 * fs)
    step = np.r_[np.zeros(n // 2), np.ones(n - n // 2)]
    for x in (step, rng.standard_normal(n)):
        y = c.weight(x, fs, name)
        y_long = c.weight(x, fs, name, pad=5 * pad)
        assert np.max(np.abs(y - y_long)) < 1e-5 * np.max(np.abs(y_long))
        assert c.rms(y) == pytest.approx(c.rms(y_long), rel=1e-6)
        assert c.vdv(y, fs, None) == pytest.approx(c.vdv(y_long, fs, None), rel=1e-6)
    # while a padding much shorter than the impulse response wraps the step's tail round
    y_long = c.weight(step, fs, name, pad=5 * pad)
    y_short = c.weight(step, fs, name, pad=0.05 * c.impulse_decay_time(name))
    assert np.max(np.abs(y_short - y_long)) > 1e-3 * np.max(np.abs(y_long))


def test_unknown_weighting_name():
    with pytest.raises(ParameterError, match="name = 'Wz'.*allowed: Wk"):
        c.weighting_response("Wz", 1.0)
    with pytest.raises(ParameterError, match="fs"):
        c.weight(np.ones(10), -1.0, "Wk")
    with pytest.raises(ParameterError, match="method"):
        c.weight(np.ones(10), 200.0, "Wk", method="iir")
    with pytest.raises(ParameterError, match="finite"):
        c.weighted_rms(np.array([0.0, np.nan, 1.0]), 200.0)


# ---- closed forms on unweighted (name=None) signals --------------------------------------

FS = 200.0


def _sine(a=2.0, f=4.0, T=20.0, fs=FS):
    t = np.arange(0.0, T, 1 / fs)
    return t, a * np.cos(2 * np.pi * f * t)  # cos: the peak falls on a sample


def test_rms_vdv_crest_of_a_sine():
    a, T = 2.0, 20.0
    _, x = _sine(a, T=T)
    assert c.rms(x) == pytest.approx(a / math.sqrt(2), rel=1e-9)
    assert c.vdv(x, FS, None) == pytest.approx(a * (3 * T / 8) ** 0.25, rel=1e-9)
    assert c.crest_factor(x, FS, None) == pytest.approx(math.sqrt(2), rel=1e-9)


def test_weighted_rms_of_a_sine_is_the_response_times_rms():
    t, x = _sine(1.0, f=5.0, T=40.0)
    aw = c.weighted_rms(x, FS, "Wk")
    # includes the ~2 s start-up transient of the 0.4 Hz high-pass; allow its share
    assert aw == pytest.approx(abs(c.weighting_response("Wk", 5.0)) / math.sqrt(2), rel=0.01)


def test_running_rms_of_a_burst_and_mtvv():
    fs, a, f = 100.0, 3.0, 5.0
    t = np.arange(0.0, 10.0, 1 / fs)
    x = np.where((t >= 4.0) & (t < 6.0), a * np.sin(2 * np.pi * f * t), 0.0)
    lin = c.running_rms(x, fs, tau=1.0)
    # fully inside the burst the 1 s window holds 5 whole periods: a/sqrt2
    i = int(round(5.5 * fs))
    assert lin[i] == pytest.approx(a / math.sqrt(2), rel=1e-9)
    assert lin[int(round(3.9 * fs))] == 0.0
    assert lin[int(round(7.5 * fs))] == 0.0
    assert c.mtvv(x, fs, None) == pytest.approx(a / math.sqrt(2), rel=1e-6)
    # exponential, tau = 1 s: after 2 s of burst the mean square is (1 - e^-2) a^2/2
    ex = c.running_rms(x, fs, tau=1.0, method="exponential")
    j = int(round(6.0 * fs)) - 1
    assert ex[j] == pytest.approx(a / math.sqrt(2) * math.sqrt(1 - math.exp(-2.0)), rel=0.01)


def test_basic_method_check_flags_shocks():
    fs = 100.0
    _, x = _sine(1.0, T=60.0, fs=fs)
    ok = c.basic_method_check(x, fs, None)
    assert ok.sufficient and ok.crest_factor == pytest.approx(math.sqrt(2), rel=1e-9)
    assert ok.vdv_ratio == pytest.approx((3 / 8) ** 0.25 * math.sqrt(2), rel=1e-6)
    shock = np.zeros(6000)
    shock[3000] = 50.0
    bad = c.basic_method_check(shock + 0.01 * x, fs, None)
    assert not bad.sufficient and bad.crest_factor > 9 and bad.mtvv_ratio > 1.5
    assert bad.vdv_ratio > 1.75


def test_evdv_closed_form():
    assert c.evdv(0.5, 16.0) == pytest.approx(1.4 * 0.5 * 2.0)


def test_vector_sum_and_axis_factors():
    k = c.AXIS_FACTORS["health", "seat"]
    assert c.vector_sum({"x": 0.3, "y": 0.4, "z": 1.0}, k) == pytest.approx(
        math.sqrt((1.4 * 0.3) ** 2 + (1.4 * 0.4) ** 2 + 1.0))
    assert c.vector_sum([3.0, 4.0]) == pytest.approx(5.0)
    with pytest.raises(ParameterError, match="axis 'rz'"):
        c.vector_sum({"rz": 1.0}, k)


def test_a8_and_vdv_exposure():
    # 1 m/s^2 for 2 h -> A(8) = sqrt(2/8) = 0.5 m/s^2: exactly the action value
    assert c.daily_exposure_a8(1.0, 2 * 3600.0) == pytest.approx(0.5)
    two = c.daily_exposure_a8([1.0, 0.5], [3600.0, 4 * 3600.0])
    assert two == pytest.approx(math.sqrt((1.0 * 1 + 0.25 * 4) / 8))
    lim = c.exposure_limits(a8=0.5, vdv_day=20.0)
    assert lim == {"a8_action": True, "a8_limit": False, "vdv_action": True, "vdv_limit": False}
    # a 1 h measurement of VDV 10 scaled to 16 h: 10 * 16^(1/4) = 20
    assert c.vdv_exposure(10.0, 3600.0, 16 * 3600.0) == pytest.approx(20.0)
    assert c.vdv_exposure([3.0, 4.0], [1.0, 1.0], [1.0, 1.0]) == pytest.approx((81 + 256) ** 0.25)
    with pytest.raises(ParameterError):
        c.daily_exposure_a8([1.0, 2.0], [1.0])


def test_comfort_bands():
    assert c.comfort_band(0.2) == "not uncomfortable"
    assert c.comfort_band(0.4) == "a little uncomfortable"
    assert c.comfort_band(0.55) == "a little uncomfortable / fairly uncomfortable"
    assert c.comfort_band(1.0) == "uncomfortable"
    assert c.comfort_band(3.0) == "extremely uncomfortable"
    with pytest.raises(ParameterError):
        c.comfort_band(-1.0)


def test_seat_of_identical_signals_is_one_and_scales():
    rng = np.random.default_rng(1)
    x = rng.standard_normal(4000)
    assert c.seat(x, x, FS) == pytest.approx(1.0, rel=1e-12)
    assert c.seat(x, x, FS, method="vdv") == pytest.approx(1.0, rel=1e-12)
    assert c.seat(1.5 * x, x, FS, name="Wb") == pytest.approx(1.5, rel=1e-9)
    with pytest.raises(ParameterError, match="method"):
        c.seat(x, x, FS, method="peak")


def _channels(n=3000, with_strut=True):
    rng = np.random.default_rng(7)
    ch = {k: rng.standard_normal(n) for k in (
        "seat_acc_z", "cabin_floor_acc_z", "chassis_acc_x", "chassis_acc_z",
        "chassis_acc_pitch", "front_tyre_dynamic_load", "rear_tyre_dynamic_load",
        "strut_deflection")}
    ch["front_tyre_dynamic_load"] = 4000.0 * ch["front_tyre_dynamic_load"] + 1e4
    if not with_strut:
        del ch["strut_deflection"]
    return ch


def test_ride_summary_keys_and_values():
    ch = _channels()
    s = c.ride_summary(ch, FS)
    assert set(s) == {"seat_acc_z_rms", "chassis_acc_x_rms", "chassis_acc_z_rms",
                      "chassis_acc_pitch_rms", "front_tyre_dynamic_load_rms",
                      "rear_tyre_dynamic_load_rms", "seat", "seat_wk_rms", "seat_vdv",
                      "seat_mtvv", "seat_crest_factor", "seat_shock_dz", "seat_shock_dose",
                      "seat_shock_risk", "strut_deflection_rms"}
    assert s["front_tyre_dynamic_load_rms"] == pytest.approx(np.std(ch["front_tyre_dynamic_load"]))
    assert s["seat_wk_rms"] == pytest.approx(c.weighted_rms(ch["seat_acc_z"], FS, "Wk"))
    assert s["seat"] == pytest.approx(c.seat(ch["seat_acc_z"], ch["cabin_floor_acc_z"], FS))
    assert all(math.isfinite(v) for v in s.values())
    assert "strut_deflection_rms" not in c.ride_summary(_channels(with_strut=False), FS)
    ch.pop("cabin_floor_acc_z")
    with pytest.raises(ParameterError, match="cabin_floor_acc_z"):
        c.ride_summary(ch, FS)


def test_records_of_different_lengths_are_refused():
    # SEAT over a seat and a floor record of different lengths, and a three-axis exposure
    # whose axes differ, gave numbers (the daily VDV took the duration of the last axis only)
    fs = 200.0
    t = np.arange(0.0, 10.0, 1 / fs)
    a = np.sin(2 * np.pi * 4.0 * t)
    with pytest.raises(ParameterError, match="one length"):
        c.seat(a, a[: a.size // 2], fs)
    ch = {"seat_acc_x": a[:1000], "seat_acc_y": a, "seat_acc_z": a}
    with pytest.raises(ParameterError, match="one length"):
        c.seat_exposure(ch, fs)
