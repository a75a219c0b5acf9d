"""ISO 2631-5:2018 (multiple shocks): tractor_ride.comfort.shock.

References, each independent of the code under test:
* the standard's Annex D digital filter (Table D.1, fs = 256 Hz), a second realisation of the
  clause 5.2 transfer function, and the clause 5.2 tolerance on |H| (0.04 up to 40 Hz, 0.08 up
  to 80 Hz); the coefficients as printed, transcribed by the phonometry project
  (github.com/jmrplens/phonometry, tests/reference_data.py);
* the standard's Annex C worked example (five 40 m/s^2 response peaks a day, from age 20 for
  20 years of 120 days: D_z = 55.97 m/s^2, S_d = 1.62 MPa, R = 1.22, P = 37 % for the 82 kg
  man; S_d = 1.40 MPa, R = 0.97 for the 64 kg woman, NOTE 5) and its Table C.2, as quoted by
  phonometry (docs, tests/reference_data.py);
* closed forms: the response of the rational H(s) to a half-sine shock by partial fractions,
  a sine's steady peaks A |H(f)|, Formulae 3-5 by hand;
* phonometry 3.3.0 itself where it can be imported (``PYTHONPATH`` holding its wheel's
  contents; it is not installed here: it asks for Python >= 3.13), on records that start and
  end at rest (its transform is circular, ours is not).
"""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest
from scipy.signal import freqz

import tractor_ride as tr
from tractor_ride import comfort
from tractor_ride.comfort import shock as sh
from tractor_ride.errors import ParameterError

# ISO 2631-5:2018 Annex D, Table D.1: the 256 Hz digital filter of Formula 1.
ANNEX_D_FS = 256.0
ANNEX_D_B = [-0.000005710, 0.000020010, 0.001373900, 0.014541920, 0.025152310, -0.014242050,
             -0.044262840, -0.008888510, 0.017715720, 0.010216420, 0.002030740, 0.000055980]
ANNEX_D_A = [1.000000000, -3.323217600, 4.256126150, -1.980417270, -1.488735470, 3.329511290,
             -2.949072140, 1.653403410, -0.635677800, 0.167519420, -0.028076980, 0.002348730]


# -- clause 5.2: the transfer function ------------------------------------------------------------

def test_transfer_function_against_the_annex_d_filter():
    f = np.linspace(0.0, 80.0, 801)
    _, h = freqz(ANNEX_D_B, ANNEX_D_A, worN=2 * np.pi * f / ANNEX_D_FS)
    diff = np.abs(np.abs(sh.spinal_transfer(f)) - np.abs(h))
    # clause 5.2: |H| of a realisation within 0.04 up to 40 Hz and 0.08 up to 80 Hz
    assert diff[f <= 40.0].max() < 0.04 and diff.max() < 0.08
    # measured: the two printed forms agree far closer (0.0015 at 3-4 Hz)
    assert diff.max() < 0.002


def test_transfer_function_shape():
    assert sh.spinal_transfer(0.0) == 1.0
    f = np.linspace(0.1, 80.0, 79901)
    g = np.abs(sh.spinal_transfer(f))
    # the seated body's resonance: the largest gain near 5 Hz (the pole pair at 31 rad/s)
    assert 4.5 < f[np.argmax(g)] < 5.0 and 1.5 < g.max() < 1.7
    assert g[-1] < 0.01


def _poles():
    out = []
    for w, z in sh.SPINE_POLES:
        d = w * math.sqrt(1.0 - z * z)
        out += [complex(-z * w, d), complex(-z * w, -d)]
    return out


def _sine_onset_response(t, omega):
    """Response of H to sin(omega t) u(t): residues of H(s) omega / (s^2 + omega^2)."""
    poles = _poles()
    w1, z1 = sh.SPINE_ZERO
    gain = np.prod([w * w for w, _ in sh.SPINE_POLES]) / w1 ** 2  # H = gain N(s) / prod(s - p)
    tt = np.maximum(t, 0.0)
    y = np.zeros(t.shape, dtype=complex)
    for i, p in enumerate(poles):
        others = np.prod([p - q for j, q in enumerate(poles) if j != i])
        y += (gain * (p * p + 2 * z1 * w1 * p + w1 * w1) / others * omega / (p * p + omega ** 2)
              * np.exp(p * tt))
    hj = sh.spinal_transfer(omega / (2 * math.pi))  # the residues at s = +-j omega
    y += hj * np.exp(1j * omega * tt) / 2j - np.conj(hj) * np.exp(-1j * omega * tt) / 2j
    return np.where(t >= 0.0, y.real, 0.0)


def _half_sine(fs, amplitude=20.0, width=0.05, at=1.0, duration=6.0):
    t = np.arange(0.0, duration, 1.0 / fs)
    a = np.where((t >= at) & (t <= at + width), amplitude * np.sin(np.pi * (t - at) / width), 0.0)
    omega = math.pi / width
    exact = amplitude * (_sine_onset_response(t - at, omega)
                         + _sine_onset_response(t - at - width, omega))
    return a, exact


def test_a_half_sine_shock_against_the_analytic_response():
    errors = {}
    for fs in (1000.0, 2000.0):
        a, exact = _half_sine(fs)
        resp = sh.spinal_response(a, fs, remove_mean=False)
        errors[fs] = np.max(np.abs(resp - exact)) / np.max(exact)
    # measured 3.7e-4 and 9.3e-5 of the peak; the error is the sampling of the shock's kinks
    # (second order: halving the step quarters it), not the filter
    assert errors[2000.0] < 1.5e-4
    assert 3.5 < errors[1000.0] / errors[2000.0] < 4.5
    a, exact = _half_sine(2000.0)
    peaks = sh.response_peaks(sh.spinal_response(a, 2000.0, remove_mean=False))
    # the shock and its decaying rebounds: 19.06, 1.405, 0.364, 0.0945 m/s^2
    assert peaks[:4] == pytest.approx(sh.response_peaks(exact)[:4], rel=2e-4)


def test_a_sines_peaks_are_its_amplitude_times_the_gain():
    fs, amp = 2000.0, 3.0
    for f in (2.0, 5.0, 10.0):
        t = np.arange(0.0, 20.0, 1.0 / fs)
        peaks = sh.response_peaks(sh.spinal_response(amp * np.sin(2 * np.pi * f * t), fs))
        steady = peaks[int(2 * f):-int(2 * f)]  # away from the start and end transients
        assert steady == pytest.approx(amp * abs(sh.spinal_transfer(f)), rel=1e-4)
        # one peak a cycle, the start and end transients included
        assert abs(peaks.size - 20 * f) <= 1


# -- clause 5.3: peaks, dose, daily dose ---------------------------------------------------------

def test_peaks_are_the_maxima_between_zero_crossings():
    r = np.array([0.5, 2.0, 1.0, -1.0, -3.0, 0.0, 4.0, 5.0, -2.0, 1.5])
    assert sh.response_peaks(r).tolist() == [2.0, 5.0, 1.5]
    assert sh.response_peaks(-np.abs(r)).size == 0
    assert sh.response_peaks(np.zeros(10)).size == 0


def test_dose_formula_3_by_hand():
    p = [3.0, 1.0, 2.5]
    assert sh.acceleration_dose(p) == pytest.approx(1.07 * (3 ** 6 + 1 + 2.5 ** 6) ** (1 / 6),
                                                    rel=1e-14)
    assert sh.acceleration_dose([]) == 0.0
    assert sh.acceleration_dose([1e-80, 2e-80]) == pytest.approx(1.07 * 2e-80 * (1 + 2 ** -6)
                                                                 ** (1 / 6), rel=1e-12)
    with pytest.raises(ParameterError, match="peaks"):
        sh.acceleration_dose([1.0, -1.0])


def test_daily_dose_formulae_4_and_5_by_hand():
    assert sh.daily_dose(10.0, 50.0, 8 * 3600.0) == pytest.approx(10.0 * (576.0) ** (1 / 6),
                                                                  rel=1e-14)
    assert sh.daily_dose(10.0, 60.0) == pytest.approx(10.0 * 480.0 ** (1 / 6), rel=1e-14)
    two = sh.daily_dose([10.0, 4.0], [50.0, 20.0], [3600.0, 7200.0])
    assert two == pytest.approx((1e6 * 72.0 + 4.0 ** 6 * 360.0) ** (1 / 6), rel=1e-14)
    with pytest.raises(ParameterError, match="measured"):
        sh.daily_dose(10.0, 0.0)
    with pytest.raises(ParameterError, match="one value per condition"):
        sh.daily_dose([1.0, 2.0], [1.0, 2.0, 3.0])


def _shocks(count, fs=500.0, gap=3.0, amplitude=15.0, width=0.08):
    """``count`` identical half-sine shocks, ``gap`` s apart, with ``gap`` s at rest around."""
    n = int(round((gap * (count + 1)) * fs))
    t = np.arange(n) / fs
    a = np.zeros(n)
    for k in range(1, count + 1):
        on = (t >= k * gap) & (t <= k * gap + width)
        a[on] = amplitude * np.sin(np.pi * (t[on] - k * gap) / width)
    return a


def test_doubling_identical_shocks_raises_the_dose_by_two_to_the_sixth_root():
    fs = 500.0
    one, two = (sh.acceleration_dose(sh.response_peaks(sh.spinal_response(_shocks(k), fs,
                                                                          remove_mean=False)))
                for k in (1, 2))
    assert two / one == pytest.approx(2.0 ** (1 / 6), rel=1e-9)
    # the same shocks in a record twice as long: the daily dose (Formula 4) does not change
    e1 = sh.shock_exposure(_shocks(1), fs, remove_mean=False)
    e2 = sh.shock_exposure(_shocks(3), fs, remove_mean=False)  # 3 shocks in 12 s, 1 in 6 s
    assert e2.duration == pytest.approx(2 * e1.duration)
    assert e2.daily_dose / e1.daily_dose == pytest.approx((3 / 2) ** (1 / 6), rel=1e-9)


def test_sign_convention_upward_shocks_count():
    fs = 500.0
    up = sh.shock_exposure(_shocks(1), fs, remove_mean=False)
    down = sh.shock_exposure(-_shocks(1), fs, remove_mean=False)
    resp = sh.spinal_response(_shocks(1), fs, remove_mean=False)
    assert up.peaks.max() == pytest.approx(resp.max(), rel=1e-12)
    # a downward shock counts only its rebound: the positive peaks of -A_z
    assert down.peaks.max() == pytest.approx(-resp.min(), rel=1e-12)
    assert down.dose < 0.5 * up.dose


def test_the_mean_is_removed_and_time_shifts_do_not_matter():
    fs = 500.0
    a = _shocks(2)
    base = sh.shock_exposure(a, fs)
    assert sh.shock_exposure(a + 9.81, fs).dose == pytest.approx(base.dose, rel=1e-10)
    assert sh.shock_exposure(np.roll(a, 250), fs).dose == pytest.approx(base.dose, rel=1e-10)


# -- Annex C: the worked example and Table C.2 -----------------------------------------------------

def test_annex_c_worked_example_man():
    dz = sh.acceleration_dose([40.0] * 5)
    assert round(dz, 2) == 55.97
    sd = sh.compressive_stress(dz)                           # the day's dose is the measured one
    assert round(sd / 1e6, 2) == 1.62                        # [Pa]: the standard's MPa
    r = sh.stress_variable(sd, start_age=20, years=20, days_per_year=120)
    assert round(r, 2) == 1.22
    assert round(sh.injury_probability(r), 2) == 0.37


def test_annex_c_worked_example_woman():
    sd = sh.compressive_stress(sh.acceleration_dose([40.0] * 5), sex="female")
    assert round(sd / 1e6, 2) == 1.40
    r = sh.stress_variable(sd, sex="female", start_age=20, years=20, days_per_year=120)
    # NOTE 5 prints R = 0.97; its own inputs give 0.962 (phonometry's errata note: the last
    # printed digit; the man's example reproduces exactly): we measure 0.0079 below the print
    assert r == pytest.approx(0.97, abs=0.01)


def test_table_c2_from_the_weibull_law():
    for sex, levels in sh.RISK_LEVELS.items():
        alpha, beta = sh.WEIBULL[sex]
        for p, printed in zip((0.1, 0.5, 0.9), levels):
            r = alpha * (-math.log(1.0 - p)) ** (1.0 / beta)    # C.5 inverted
            assert round(r, 2) == printed
            assert sh.injury_probability(r, sex=sex) == pytest.approx(p, rel=1e-12)


def test_stress_variable_formula_c3_by_hand():
    sd, b, n, days = 0.8, 30.0, 5, 200.0                     # in MPa, as the standard writes
    su = [6.75 - 0.052 * (b + i) for i in range(n)]
    expected = sum((sd * days ** (1 / 6) / (s - 0.029 * 9.81)) ** 6 for s in su) ** (1 / 6)
    sd *= 1e6                                                # [Pa]
    assert sh.stress_variable(sd, start_age=b, years=n, days_per_year=days) == pytest.approx(
        expected, rel=1e-13)
    # a daily stress twice as large doubles R; R grows with the years as the spine weakens
    assert sh.stress_variable(2 * sd, start_age=b, years=n, days_per_year=days) == \
        pytest.approx(2 * expected, rel=1e-13)


# -- the record's chain and the run's metrics ------------------------------------------------------

def test_shock_exposure_chains_the_formulae():
    fs = 500.0
    a = _shocks(2)
    a = a + 0.3 * np.sin(2 * np.pi * 3.0 * np.arange(a.size) / fs)
    e = sh.shock_exposure(a, fs, daily_duration=4 * 3600.0, sex="female", start_age=25,
                          years=30, days_per_year=200)
    assert e.dose == sh.acceleration_dose(e.peaks) and e.duration == a.size / fs == 9.0
    assert e.daily_dose == pytest.approx(e.dose * (4 * 3600.0 / 9.0) ** (1 / 6), rel=1e-14)
    assert e.stress == pytest.approx(0.025e6 * e.daily_dose, rel=1e-14)
    assert e.r == sh.stress_variable(e.stress, sex="female", start_age=25, years=30,
                                     days_per_year=200)
    assert e.probability == sh.injury_probability(e.r, sex="female")
    assert e.peak == pytest.approx(np.max(np.abs(a - a.mean())))
    assert set(e.metrics) == {"seat_shock_dz", "seat_shock_dose", "seat_shock_risk"}


def test_inputs_are_checked():
    a = _shocks(1)
    with pytest.raises(ParameterError, match="fs = 100 Hz is too low .* 160 Hz"):
        sh.shock_exposure(a, 100.0)
    bad = a.copy()
    bad[3] = np.nan
    with pytest.raises(ParameterError, match="sample 3"):
        sh.spinal_response(bad, 500.0)
    with pytest.raises(ParameterError, match="sex"):
        sh.injury_probability(1.0, sex="m")
    with pytest.raises(ParameterError, match="years"):
        sh.stress_variable(1.0, years=2.5)
    with pytest.raises(ParameterError, match="static stress"):
        sh.stress_variable(1.0, start_age=100, years=30)
    with pytest.raises(ParameterError, match="daily_duration"):
        sh.shock_exposure(a, 500.0, daily_duration=0.0)


@pytest.fixture(scope="module")
def run():
    return tr.simulate(None, "synthetic-100m", 2.0, case="IV", duration=20.0, states=False)


def test_the_runs_comfort_has_the_shock_metrics(run):
    c = run.comfort()
    e = comfort.shock_exposure(run.channels["seat_acc_z"], run.fs)
    assert {k: c[k] for k in e.metrics} == e.metrics
    assert c["seat_shock_dz"] > 0 and 0 < c["seat_shock_risk"] < 1
    # the daily exposure scales the day's stress by Formula 4 and nothing else
    c2 = run.comfort(daily_duration=2 * 3600.0)
    assert c2["seat_shock_dz"] == c["seat_shock_dz"]
    assert c2["seat_shock_dose"] == pytest.approx(c["seat_shock_dose"] * 0.25 ** (1 / 6),
                                                  rel=1e-13)
    for key in e.metrics:
        assert comfort.metric_label(key).endswith(("[m/s^2]", "[Pa]", "[-]"))


def test_the_reports_exposure_table_shows_the_shock_dose(run):
    import pandas as pd

    from tractor_ride.plots.report_tables import exposure_table

    cases = SimpleNamespace(responses={"IV": run},
                            table=pd.DataFrame([run.comfort()], index=["IV"]))
    row = exposure_table(cases, 2 * 3600.0).loc["IV"]
    c = run.comfort()
    assert row["ISO 2631-5 dose D_z of the run [m/s^2]"] == c["seat_shock_dz"]
    assert row["ISO 2631-5 compressive stress S_d of the day [MPa]"] == pytest.approx(
        c["seat_shock_dose"] / 1e6 * (2 / 8) ** (1 / 6), rel=1e-12)


# -- phonometry as a second implementation ---------------------------------------------------------

def _at_rest_around(a, fs, pad=5.0):
    """The record with ``pad`` s at rest before and after: the response decays by
    exp(-0.21 x 31 rad/s x 5 s) = 6e-15 there, so a circular transform equals a linear one."""
    z = np.zeros(int(pad * fs))
    return np.concatenate((z, a - a.mean(), z))


def test_agrees_with_phonometry(run):
    ph = pytest.importorskip("phonometry.vibration.multiple_shock_vibration")
    fs = run.fs
    records = {"shocks": (_at_rest_around(_shocks(3), 500.0), 500.0),
               "CF700 case IV at 2 m/s": (_at_rest_around(run.channels["seat_acc_z"], fs), fs)}
    for name, (a, rate) in records.items():
        mine = sh.spinal_response(a, rate, remove_mean=False)
        theirs = ph.spinal_response(a, rate)
        scale = np.max(np.abs(mine))
        assert np.max(np.abs(mine - theirs)) < 1e-9 * scale, name
        big = lambda p: p[p > 1e-6 * scale]  # noqa: E731 (their peaks include round-off ones)
        # the peaks to the responses' own agreement (absolute, as the round-off is)
        assert np.allclose(big(sh.response_peaks(mine)), big(ph.response_peaks(theirs)),
                           rtol=0, atol=1e-9 * scale), name
        e = sh.shock_exposure(a, rate, remove_mean=False)
        ref = ph.multiple_shock_assessment(a, rate, start_age=20, years=20, days_per_year=120,
                                           exposure_time=8 * 3600.0,
                                           measurement_time=a.size / rate)
        for ours, reference in ((e.dose, ref.acceleration_dose), (e.daily_dose, ref.daily_dose),
                                (e.stress / 1e6, ref.compression_dose), (e.r, ref.risk),
                                (e.probability, ref.probability)):
            assert ours == pytest.approx(reference, rel=1e-9), name


def test_a_rate_and_a_daily_duration_may_be_given_with_their_units():
    # the README: "text with a unit is accepted wherever a number is"; the same numbers as SI
    # floats, and a wrong dimension refused with the unit's name
    fs = 500.0
    t = np.arange(0.0, 10.0, 1 / fs)
    acc = 2.0 * np.sin(2 * np.pi * 4.0 * t)
    ref = tr.comfort.shock_exposure(acc, fs, daily_duration=4 * 3600.0).metrics
    assert tr.comfort.shock_exposure(acc, "0.5 kHz", daily_duration="4 h").metrics == ref
    with pytest.raises(ParameterError, match="not a unit of time"):
        tr.comfort.shock_exposure(acc, fs, daily_duration="4 m")
    with pytest.raises(ParameterError, match="expected a number"):
        tr.comfort.shock_exposure(acc, None)

