"""Whole-body vibration metrics: ISO 2631-1 / ISO 8041-1 weightings, RMS, VDV, MTVV, SEAT, A(8).

Frequency weightings
--------------------
Every weighting is the analogue transfer function of ISO 2631-1:1997 Annex A (Table A.2) and
ISO 8041-1 (Table of weighting parameters), product of

* band limiting, 2nd-order Butterworth high-pass at ``f1`` and low-pass at ``f2`` (Q = 1/sqrt2),
  ``Hh = s^2 / (s^2 + w1 s/Q1 + w1^2)``, ``Hl = w2^2 / (s^2 + w2 s/Q2 + w2^2)``;
* acceleration-velocity transition ``Ht = (1 + s/w3) / (1 + s/(Q4 w4) + s^2/w4^2)``;
* upward step ``Hs = (s^2 + w5 s/Q5 + w5^2) / (s^2 + w6 s/Q6 + w6^2)`` (gain (f5/f6)^2 at low
  and 1 at high frequency);
* gain ``K``.

The constants are those of ISO 8041-1 (reproduced as "Table 3.1 Parameters and transfer
functions of the frequency weightings (source: ISO 8041)" in the Larson Davis HVM200 Reference
Manual, and in the SV SLA-PA201 manual, Appendix 3 Table 1); Wb is BS 6841:1987 / ISO 2631-4
with the exact Q1 = 1/sqrt2 of ISO 8041 (ISO 2631-4 Table A.1 rounds it to 0.71).
An absent element (infinite frequency in the tables) is left out.

Digital realisation
-------------------
:func:`weight` removes the mean (every weighting has zero gain at 0 Hz). By default
(``method="fft"``) it multiplies the spectrum of the zero-padded record by the analogue response
at each FFT frequency: the magnitude and phase are the analogue weighting's (measured within
0.1 % on sines up to fs/5), the cost one FFT pair, about 4x less than the filter below on an
88-s record at 500 Hz; the padding (by default 60 s, or longer where the weighting's slowest
pole needs it to decay by e^-36: 101 s for Wf; :func:`impulse_decay_time`) outlasts the impulse
response, so that the convolution does not wrap round: a padding five times as long changes the
weighted RMS and VDV by less than 1e-6 and no sample by more than 1e-5 of the peak
(tests/test_comfort.py; the spectrum is cut at fs/2, which leaves the realisation a slowly
decaying tail: 3e-6 of the peak for Wk at 500 Hz with 60 s, 1.7e-5 with 20 s). ``method="bilinear"`` is the causal recursive realisation:
it up-samples the signal by ``oversample`` (8) with a polyphase anti-imaging filter (:func:`scipy.signal.resample_poly`),
filters it with the bilinear transform of the analogue zeros and poles at the raised rate
(second-order sections, :func:`scipy.signal.sosfilt`) and decimates back. With 8x over-sampling
the bilinear frequency warping at fs/5 is 0.2 % per unit of log-log slope of the weighting, so
no pre-warping is needed; the measured magnitude error is below 2 % from 0.1 Hz to fs/5
(tests/test_comfort.py). The filter is causal at the raised rate; the resampling filters are
linear-phase and delay-compensated.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import Mapping, Sequence

import numpy as np
from scipy import signal as _sig

from .errors import ParameterError

__all__ = [
    "WEIGHTINGS", "weighting_response", "impulse_decay_time", "default_pad", "weight", "rms", "weighted_rms", "running_rms", "mtvv",
    "vdv", "crest_factor", "evdv", "BasicMethodCheck", "basic_method_check", "AXIS_FACTORS",
    "vector_sum", "daily_exposure_a8", "vdv_exposure", "exposure_limits", "EAV_A8", "ELV_A8",
    "EAV_VDV", "ELV_VDV", "COMFORT_BANDS", "comfort_band", "seat", "ride_summary",
]

_INF = math.inf
_Q1 = 1.0 / math.sqrt(2.0)

#: Weighting parameters (f1, f2, f3, f4, Q4, f5, Q5, f6, Q6, K); frequencies [Hz].
#: Source: ISO 8041-1 weighting-parameter table (= ISO 2631-1:1997 Table A.2; Wb: BS 6841:1987,
#: ISO 2631-4:2001 Table A.1). ``inf`` marks an element that is absent.
WEIGHTINGS: dict[str, tuple[float, ...]] = {
    #       f1    f2     f3    f4    Q4    f5      Q5    f6     Q6    K
    "Wk": (0.4, 100.0, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91, 1.0),
    "Wd": (0.4, 100.0, 2.0, 2.0, 0.63, _INF, 1.0, _INF, 1.0, 1.0),
    "Wf": (0.08, 0.63, _INF, 0.25, 0.86, 0.0625, 0.80, 0.10, 0.80, 1.0),
    "Wc": (0.4, 100.0, 8.0, 8.0, 0.63, _INF, 1.0, _INF, 1.0, 1.0),
    "We": (0.4, 100.0, 1.0, 1.0, 0.63, _INF, 1.0, _INF, 1.0, 1.0),
    "Wj": (0.4, 100.0, _INF, _INF, 1.0, 3.75, 0.91, 5.32, 0.91, 1.0),
    "Wb": (0.4, 100.0, 16.0, 16.0, 0.55, 2.5, 0.90, 4.0, 0.95, 1.024),
}


def _check_name(name: str) -> tuple[float, ...]:
    if name not in WEIGHTINGS:
        raise ParameterError(
            f"name = {name!r}: unknown frequency weighting; allowed: {', '.join(WEIGHTINGS)}")
    return WEIGHTINGS[name]


def _sections(name: str) -> list[tuple[np.ndarray, np.ndarray]]:
    """Analogue sections (numerator, denominator) as polynomials in s [rad/s]."""
    f1, f2, f3, f4, q4, f5, q5, f6, q6, _ = _check_name(name)
    w = [2.0 * math.pi * f if math.isfinite(f) else _INF for f in (f1, f2, f3, f4, f5, f6)]
    w1, w2, w3, w4, w5, w6 = w
    out = [(np.array([1.0, 0.0, 0.0]), np.array([1.0, w1 / _Q1, w1 * w1])),
           (np.array([w2 * w2]), np.array([1.0, w2 / _Q1, w2 * w2]))]
    if math.isfinite(w4):
        num = np.array([1.0 / w3, 1.0]) if math.isfinite(w3) else np.array([1.0])
        out.append((num, np.array([1.0 / (w4 * w4), 1.0 / (q4 * w4), 1.0])))
    if math.isfinite(w5):
        out.append((np.array([1.0, w5 / q5, w5 * w5]), np.array([1.0, w6 / q6, w6 * w6])))
    return out


def _as_signal(x, name: str = "signal", min_size: int = 2) -> np.ndarray:
    """A 1-D finite float array of at least ``min_size`` samples, or a ParameterError naming it."""
    a = np.asarray(x, dtype=float)
    if a.ndim != 1 or a.size < min_size:
        raise ParameterError(f"{name}: expected a 1-D array of at least {min_size} samples, "
                             f"got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        i = int(np.flatnonzero(~np.isfinite(a))[0])
        raise ParameterError(f"{name}: sample {i} is {a[i]}; all samples must be finite")
    return a


def _check_positive(value, name: str, unit: str) -> float:
    v = float(value)
    if not (math.isfinite(v) and v > 0.0):
        raise ParameterError(f"{name} = {value!r} [{unit}]: must be finite and > 0")
    return v


def weighting_response(name: str, f) -> np.ndarray:
    """Complex analogue frequency response of a weighting.

    Parameters
    ----------
    name : str
        ``"Wk"``, ``"Wd"``, ``"Wf"``, ``"Wc"``, ``"We"``, ``"Wj"`` (ISO 2631-1 / ISO 8041-1) or
        ``"Wb"`` (BS 6841).
    f : array_like
        Frequencies [Hz], >= 0.

    Returns
    -------
    numpy.ndarray
        ``H(j 2 pi f)`` [-], the product of band limiting, a-v transition, upward step and gain
        K (ISO 2631-1:1997 Annex A, eq. A.1-A.5; ISO 8041-1 clause 5.6).
    """
    fa = np.asarray(f, dtype=float)
    if not np.all(np.isfinite(fa)) or np.any(fa < 0):
        raise ParameterError(f"f = {f!r} [Hz]: frequencies must be finite and >= 0")
    k = _check_name(name)[-1]
    s = 2j * np.pi * fa
    h = np.full(s.shape, k, dtype=complex)
    for num, den in _sections(name):
        h = h * np.polyval(num, s) / np.polyval(den, s)
    return h


@functools.lru_cache(maxsize=8)
def _response_on_fft_grid(name: str, n: int, fs: float) -> np.ndarray:
    """:func:`weighting_response` at the ``n``-point real-FFT frequencies of rate ``fs``, kept
    for the next signal of the same length (the runs of a study share it); read-only."""
    h = weighting_response(name, np.fft.rfftfreq(n, 1.0 / fs))
    h.flags.writeable = False
    return h


def _digital_sos(name: str, fs_int: float) -> np.ndarray:
    zeros, poles, gain = [], [], WEIGHTINGS[name][-1]
    for num, den in _sections(name):
        zeros.extend(np.roots(num))
        poles.extend(np.roots(den))
        gain *= num[np.flatnonzero(num)[0]] / den[0]
    z, p, k = _sig.bilinear_zpk(np.array(zeros), np.array(poles), gain, fs_int)
    return _sig.zpk2sos(z, p, k)


@functools.lru_cache(maxsize=None)
def impulse_decay_time(name: str = "Wk", decades: float = 36.0 / math.log(10.0)) -> float:
    """Time [s] in which the impulse response of a weighting falls by ``decades`` powers of ten
    (default 15.6, i.e. e^-36: below double precision), from its slowest pole p: ``ln(10)
    decades / min |Re p|``. The default zero padding of :func:`weight` (``"fft"``)."""
    _check_name(name)
    rates = [-np.roots(den).real.max() for _, den in _sections(name)]
    return float(math.log(10.0) * decades / min(rates))


def default_pad(name: str = "Wk") -> float:
    """Default zero padding [s] of :func:`weight`: the longer of 60 s and
    :func:`impulse_decay_time`."""
    return max(60.0, impulse_decay_time(name))


def weight(signal, fs: float, name: str = "Wk", *, method: str = "fft", oversample: int = 8,
           pad: float | None = None) -> np.ndarray:
    """Frequency-weighted time history (digital realisation of :func:`weighting_response`).

    Parameters
    ----------
    signal : array_like
        Time history sampled at ``fs`` [unit of the input, e.g. m/s^2].
    fs : float
        Sampling rate [Hz].
    name : str
        Weighting name (see :data:`WEIGHTINGS`).
    method : {"fft", "bilinear"}
        ``"fft"`` (default, for recorded histories): the spectrum of the zero-padded signal times
        the analogue response ``H(j 2 pi f)`` at each FFT frequency, so the magnitude and phase
        are those of the analogue weighting at every frequency up to fs/2. ``"bilinear"``: the
        recursive filter (bilinear transform at ``oversample`` times the rate), causal, for
        streaming use.
    oversample : int
        Internal over-sampling factor [-] of the bilinear filter (>= 1; default 8).
    pad : float, optional
        Zeros appended before the FFT [s] (``"fft"``), longer than the weighting's impulse
        response so that the convolution does not wrap; default the longer of 60 s and
        :func:`impulse_decay_time` (60 s for Wk and Wd, 101 s for Wf).

    Returns
    -------
    numpy.ndarray
        Weighted signal [same unit], same length. The magnitude stays within 2 % of the analogue
        response from 0.1 Hz to fs/5 for both methods (see the module notes). The mean is
        removed first (zero DC gain); the high-pass start-up transient lasts a few seconds (tens
        for Wf).
    """
    x = _as_signal(signal)
    fs = _check_positive(fs, "fs", "Hz")
    _check_name(name)
    x = x - x.mean()
    if method == "fft":
        pad = default_pad(name) if pad is None else _check_positive(pad, "pad", "s")
        from scipy import fft as _fft

        n = _fft.next_fast_len(x.size + int(math.ceil(pad * fs)), real=True)
        y = _fft.irfft(_fft.rfft(x, n) * _response_on_fft_grid(name, n, fs), n)
        return np.ascontiguousarray(y[: x.size])
    if method != "bilinear":
        raise ParameterError(f"method = {method!r}: allowed 'fft', 'bilinear'")
    if isinstance(oversample, bool) or int(oversample) != oversample or oversample < 1:
        raise ParameterError(f"oversample = {oversample!r}: must be an integer >= 1")
    r = int(oversample)
    xi = _sig.resample_poly(x, r, 1) if r > 1 else x
    yi = _sig.sosfilt(_digital_sos(name, fs * r), xi)
    y = _sig.resample_poly(yi, 1, r) if r > 1 else yi
    return np.ascontiguousarray(y[: x.size])


def _weighted(signal, fs, name):
    return _as_signal(signal) if name is None else weight(signal, fs, name)


def rms(x, *, about_mean: bool = False) -> float:
    """Root mean square, ISO 2631-1 clause 6.1 (paper eq. 32): ``[1/T int a^2 dt]^(1/2)``.

    Parameters
    ----------
    x : array_like
        Samples [any unit].
    about_mean : bool
        Subtract the mean first (standard deviation) [-].

    Returns
    -------
    float
        RMS [unit of x].
    """
    return _rms(_as_signal(x, "x"), about_mean)


def _rms(a: np.ndarray, about_mean: bool = False) -> float:
    """:func:`rms` of a checked 1-D float array."""
    if about_mean:
        a = a - a.mean()
    # (an elementwise sum, not np.dot: BLAS would start its threads for it, beside the core's)
    return float(math.sqrt(np.sum(a * a) / a.size))


def weighted_rms(signal, fs: float, name: str = "Wk") -> float:
    """Frequency-weighted RMS acceleration a_w, ISO 2631-1 clause 6.1 (paper eq. 32).

    Parameters
    ----------
    signal : array_like
        Unweighted acceleration [m/s^2] (or [rad/s^2] with ``"We"``) sampled at ``fs``.
    fs : float
        Sampling rate [Hz].
    name : str or None
        Weighting; ``None`` if the signal is already weighted.

    Returns
    -------
    float
        a_w [m/s^2].
    """
    return rms(_weighted(signal, fs, name))


def running_rms(signal, fs: float, name: str | None = None, *, tau: float = 1.0,
                method: str = "linear") -> np.ndarray:
    """Running RMS, ISO 2631-1 clause 6.3.1 (linear and exponential).

    Parameters
    ----------
    signal : array_like
        Acceleration [m/s^2] sampled at ``fs``; weighted first when ``name`` is given.
    fs : float
        Sampling rate [Hz].
    name : str or None
        Weighting to apply first, or ``None`` for an already weighted signal.
    tau : float
        Integration time [s] (1 s recommended by ISO 2631-1).
    method : {"linear", "exponential"}
        ``linear``: ``[1/tau int_{t0-tau}^{t0} a^2 dt]^(1/2)``; ``exponential``:
        ``[1/tau int_{-inf}^{t0} a^2 exp((t - t0)/tau) dt]^(1/2)``.

    Returns
    -------
    numpy.ndarray
        a_w(t0) [m/s^2] at every sample; the signal is taken as zero before its start.
    """
    a = _weighted(signal, fs, name)
    fs = _check_positive(fs, "fs", "Hz")
    tau = _check_positive(tau, "tau", "s")
    sq = a * a
    if method == "linear":
        n = max(1, int(round(tau * fs)))
        c = np.concatenate(([0.0], np.cumsum(sq)))
        idx = np.arange(1, sq.size + 1)
        ms = (c[idx] - c[np.maximum(idx - n, 0)]) / n
    elif method == "exponential":
        alpha = math.exp(-1.0 / (fs * tau))
        ms = _sig.lfilter([1.0 - alpha], [1.0, -alpha], sq)
    else:
        raise ParameterError(f"method = {method!r}: allowed 'linear' or 'exponential'")
    return np.sqrt(np.maximum(ms, 0.0))


def mtvv(signal, fs: float, name: str | None = "Wk", *, tau: float = 1.0,
         method: str = "linear") -> float:
    """Maximum transient vibration value, ISO 2631-1 clause 6.3.1: max of running RMS.

    Parameters are those of :func:`running_rms`. Returns MTVV [m/s^2].
    """
    return float(np.max(running_rms(signal, fs, name, tau=tau, method=method)))


def vdv(signal, fs: float, name: str | None = "Wk") -> float:
    """Fourth-power vibration dose value, ISO 2631-1 clause 6.3.2: ``[int a_w^4 dt]^(1/4)``.

    Parameters
    ----------
    signal : array_like
        Acceleration [m/s^2] sampled at ``fs``.
    fs : float
        Sampling rate [Hz].
    name : str or None
        Weighting, or ``None`` for an already weighted signal.

    Returns
    -------
    float
        VDV [m/s^1.75].
    """
    a = _weighted(signal, fs, name)
    fs = _check_positive(fs, "fs", "Hz")
    a2 = a * a
    return float((np.sum(a2 * a2) / fs) ** 0.25)


def crest_factor(signal, fs: float, name: str | None = "Wk") -> float:
    """Crest factor: peak over RMS of the weighted signal, ISO 2631-1 clause 6.2.1.

    Returns the ratio [-]; raises :class:`ParameterError` for an all-zero signal.
    """
    a = _weighted(signal, fs, name)
    r = rms(a)
    if r == 0.0:
        raise ParameterError("signal: RMS is zero, the crest factor is undefined")
    return float(np.max(np.abs(a)) / r)


def evdv(aw: float, duration: float) -> float:
    """Estimated vibration dose value, ISO 2631-1:1997 Annex B: ``1.4 a_w T^(1/4)``.

    Parameters
    ----------
    aw : float
        Weighted RMS acceleration [m/s^2].
    duration : float
        Duration T [s].

    Returns
    -------
    float
        eVDV [m/s^1.75].
    """
    return 1.4 * float(aw) * _check_positive(duration, "duration", "s") ** 0.25


@dataclass(frozen=True)
class BasicMethodCheck:
    """Ratios of ISO 2631-1 clause 6.2.1 / 6.3.3 that tell whether the basic (RMS) method suffices.

    Attributes: ``crest_factor`` [-] (limit 9), ``mtvv_ratio`` = MTVV/a_w [-] (limit 1.5),
    ``vdv_ratio`` = VDV/(a_w T^(1/4)) [-] (limit 1.75) and ``sufficient`` (all within).
    """

    crest_factor: float
    mtvv_ratio: float
    vdv_ratio: float

    @property
    def sufficient(self) -> bool:
        return self.crest_factor <= 9.0 and self.mtvv_ratio <= 1.5 and self.vdv_ratio <= 1.75


def basic_method_check(signal, fs: float, name: str | None = "Wk") -> BasicMethodCheck:
    """Evaluate the ISO 2631-1 criteria (crest factor > 9, MTVV/a_w > 1.5, VDV/(a_w T^1/4) > 1.75).

    Parameters are those of :func:`vdv`; returns a :class:`BasicMethodCheck`.
    """
    a = _weighted(signal, fs, name)
    aw = rms(a)
    if aw == 0.0:
        raise ParameterError("signal: weighted RMS is zero, the ratios are undefined")
    t = a.size / _check_positive(fs, "fs", "Hz")
    return BasicMethodCheck(crest_factor(a, fs, None), mtvv(a, fs, None) / aw,
                            vdv(a, fs, None) / (aw * t ** 0.25))


#: Axis multiplying factors k, ISO 2631-1 clause 7.2.3 (health) and 8.2.2 / 8.2.3 (comfort).
AXIS_FACTORS: dict[tuple[str, str], dict[str, float]] = {
    ("health", "seat"): {"x": 1.4, "y": 1.4, "z": 1.0},
    ("comfort", "seat"): {"x": 1.0, "y": 1.0, "z": 1.0, "rx": 0.63, "ry": 0.4, "rz": 0.2},
    ("comfort", "seat_back"): {"x": 0.8, "y": 0.5, "z": 0.4},
    ("comfort", "feet"): {"x": 0.25, "y": 0.25, "z": 0.4},
    ("comfort", "standing"): {"x": 1.0, "y": 1.0, "z": 1.0},
}


def vector_sum(values: Mapping[str, float] | Sequence[float],
               factors: Mapping[str, float] | Sequence[float] | None = None) -> float:
    """Vibration total value, ISO 2631-1 clause 6.5: ``sqrt(sum (k_i a_wi)^2)``.

    Parameters
    ----------
    values : mapping or sequence of float
        Weighted RMS per axis [m/s^2], e.g. ``{"x": .., "y": .., "z": ..}``.
    factors : mapping or sequence of float, optional
        Multiplying factors k [-] per axis (e.g. ``AXIS_FACTORS["comfort", "seat"]``); 1 if None.

    Returns
    -------
    float
        a_v [m/s^2].
    """
    if isinstance(values, Mapping):
        keys = list(values)
        v = np.array([float(values[k]) for k in keys])
        if factors is None:
            k = np.ones_like(v)
        elif isinstance(factors, Mapping):
            missing = [key for key in keys if key not in factors]
            if missing:
                raise ParameterError(f"factors: no factor for axis {missing[0]!r}; "
                                     f"given: {', '.join(factors)}")
            k = np.array([float(factors[key]) for key in keys])
        else:
            k = np.asarray(factors, dtype=float)
    else:
        v = np.asarray(values, dtype=float)
        k = np.ones_like(v) if factors is None else np.asarray(factors, dtype=float)
    if k.shape != v.shape or not np.all(np.isfinite(v)) or not np.all(np.isfinite(k)):
        raise ParameterError(f"values {values!r} and factors {factors!r}: need finite numbers, "
                             "one factor per axis")
    return float(np.sqrt(np.sum((k * v) ** 2)))


#: Directive 2002/44/EC, Article 3: daily exposure action / limit values.
EAV_A8, ELV_A8 = 0.5, 1.15     # A(8) [m/s^2]
EAV_VDV, ELV_VDV = 9.1, 21.0   # VDV [m/s^1.75]


def daily_exposure_a8(aw, duration, *, reference: float = 8 * 3600.0) -> float:
    """Daily exposure A(8), Directive 2002/44/EC Annex, part B, point 1.

    ``A(8) = sqrt(sum_i a_wi^2 T_i / T0)``, T0 = 8 h. For the Directive ``aw`` is the highest of
    1.4 a_wx, 1.4 a_wy and a_wz (see :data:`AXIS_FACTORS`).

    Parameters
    ----------
    aw : float or array_like
        Weighted RMS acceleration of each exposure [m/s^2].
    duration : float or array_like
        Duration of each exposure [s], same shape as ``aw``.
    reference : float
        Reference duration T0 [s] (8 h).

    Returns
    -------
    float
        A(8) [m/s^2].
    """
    a = np.atleast_1d(np.asarray(aw, dtype=float))
    t = np.atleast_1d(np.asarray(duration, dtype=float))
    if a.shape != t.shape or not np.all(np.isfinite(a)) or np.any(a < 0) \
            or not np.all(np.isfinite(t)) or np.any(t < 0):
        raise ParameterError(f"aw = {aw!r} [m/s^2], duration = {duration!r} [s]: need "
                             "finite values >= 0 of the same shape")
    t0 = _check_positive(reference, "reference", "s")
    return float(np.sqrt(np.sum(a * a * t) / t0))


def vdv_exposure(vdv_values, measured_duration, exposure_duration) -> float:
    """Daily VDV exposure, ISO 2631-1 clause 6.3.2 / Directive 2002/44/EC Annex B.

    Each measured VDV_i is scaled to its exposure by ``(T_exp/T_meas)^(1/4)`` and the periods are
    combined as ``(sum VDV_i^4)^(1/4)``.

    Parameters
    ----------
    vdv_values : float or array_like
        Measured VDV of each period [m/s^1.75].
    measured_duration : float or array_like
        Duration of each measurement [s].
    exposure_duration : float or array_like
        Daily exposure duration of each period [s].

    Returns
    -------
    float
        VDV of the day [m/s^1.75].
    """
    v, tm, te = (np.atleast_1d(np.asarray(a, dtype=float))
                 for a in (vdv_values, measured_duration, exposure_duration))
    if not (v.shape == tm.shape == te.shape) or not np.all(np.isfinite(v) & (v >= 0)) \
            or not np.all(np.isfinite(tm) & (tm > 0)) or not np.all(np.isfinite(te) & (te >= 0)):
        raise ParameterError(f"vdv = {vdv_values!r} [m/s^1.75], measured_duration = "
                             f"{measured_duration!r} [s], exposure_duration = "
                             f"{exposure_duration!r} [s]: need finite values of one shape, "
                             "durations > 0")
    return float(np.sum(v ** 4 * te / tm) ** 0.25)


def exposure_limits(a8: float | None = None, vdv_day: float | None = None) -> dict[str, bool]:
    """Compare a daily exposure with Directive 2002/44/EC Article 3 action and limit values.

    Parameters
    ----------
    a8 : float, optional
        A(8) [m/s^2] (action 0.5, limit 1.15).
    vdv_day : float, optional
        Daily VDV [m/s^1.75] (action 9.1, limit 21).

    Returns
    -------
    dict
        ``{"a8_action": bool, "a8_limit": bool, "vdv_action": .., "vdv_limit": ..}`` for the
        values given (True = reached or exceeded).
    """
    out: dict[str, bool] = {}
    if a8 is not None:
        out["a8_action"], out["a8_limit"] = float(a8) >= EAV_A8, float(a8) >= ELV_A8
    if vdv_day is not None:
        out["vdv_action"] = float(vdv_day) >= EAV_VDV
        out["vdv_limit"] = float(vdv_day) >= ELV_VDV
    return out


#: ISO 2631-1 Annex C.2.3: reactions to a_v [m/s^2] in public transport; bands overlap.
COMFORT_BANDS: tuple[tuple[float, float, str], ...] = (
    (0.0, 0.315, "not uncomfortable"),
    (0.315, 0.63, "a little uncomfortable"),
    (0.5, 1.0, "fairly uncomfortable"),
    (0.8, 1.6, "uncomfortable"),
    (1.25, 2.5, "very uncomfortable"),
    (2.0, _INF, "extremely uncomfortable"),
)


def comfort_band(aw: float) -> str:
    """Likely comfort reaction, ISO 2631-1 Annex C.2.3.

    Parameters
    ----------
    aw : float
        Weighted RMS or vibration total value [m/s^2].

    Returns
    -------
    str
        The reaction of the band(s) [lower, upper) holding ``aw``; where two bands of the
        standard overlap both are given, joined by ``" / "``.
    """
    a = float(aw)
    if not (math.isfinite(a) and a >= 0):
        raise ParameterError(f"aw = {aw!r} [m/s^2]: must be finite and >= 0")
    return " / ".join(label for lo, hi, label in COMFORT_BANDS if lo <= a < hi)


def seat(seat_acc, floor_acc, fs: float, name: str = "Wk", method: str = "rms") -> float:
    """Seat effective amplitude transmissibility, paper eq. 33 (as a ratio, x100 for %).

    Parameters
    ----------
    seat_acc, floor_acc : array_like
        Vertical acceleration on the seat surface and on the floor under it [m/s^2], at ``fs``.
    fs : float
        Sampling rate [Hz].
    name : str
        Weighting applied to both (Wk, or Wb as in BS 6841).
    method : {"rms", "vdv"}
        Ratio of weighted RMS (eq. 33) or of VDV (Griffin's VDV form).

    Returns
    -------
    float
        SEAT [-]; 1 means the seat neither isolates nor amplifies.
    """
    if method not in ("rms", "vdv"):
        raise ParameterError(f"method = {method!r}: allowed 'rms' or 'vdv'")
    metric = weighted_rms if method == "rms" else vdv
    den = metric(floor_acc, fs, name)
    if den == 0.0:
        raise ParameterError("floor_acc: weighted value is zero, SEAT is undefined")
    return metric(seat_acc, fs, name) / den


_TABLE2 = ("seat_acc_z", "chassis_acc_x", "chassis_acc_z", "chassis_acc_pitch",
           "front_tyre_dynamic_load", "rear_tyre_dynamic_load")


def ride_summary(channels: Mapping[str, np.ndarray], fs: float) -> dict[str, float]:
    """One row of the paper's Table 2 kind, plus the ISO 2631-1 seat metrics.

    Parameters
    ----------
    channels : mapping of str to array_like
        SI channels sampled at ``fs``: ``seat_acc_z`` [m/s^2], ``cabin_floor_acc_z`` [m/s^2],
        ``chassis_acc_x``, ``chassis_acc_z`` [m/s^2], ``chassis_acc_pitch`` [rad/s^2],
        ``front_tyre_dynamic_load``, ``rear_tyre_dynamic_load`` [N], optional
        ``strut_deflection`` [m].
    fs : float
        Sampling rate [Hz].

    Returns
    -------
    dict of str to float
        ``<channel>_rms``: unweighted RMS about the mean (paper eq. 32 on the raw channel, as in
        Table 2); ``seat``: Wk SEAT seat/floor [-] (eq. 33); ``seat_wk_rms`` [m/s^2],
        ``seat_vdv`` [m/s^1.75], ``seat_mtvv`` [m/s^2], ``seat_crest_factor`` [-];
        ``strut_deflection_rms`` [m], ``cabin_acc_z_rms``, ``implement_acc_z_rms`` [m/s^2] only
        when those channels are present.
    """
    required = _TABLE2 + ("cabin_floor_acc_z",)
    missing = [c for c in required if c not in channels]
    if missing:
        raise ParameterError(f"channels: missing {', '.join(missing)}; required: "
                             f"{', '.join(required)}")
    out = {f"{c}_rms": _rms(_as_signal(channels[c], c), about_mean=True) for c in _TABLE2}
    seat_w = weight(_as_signal(channels["seat_acc_z"], "seat_acc_z"), fs, "Wk")
    floor_w = weight(_as_signal(channels["cabin_floor_acc_z"], "cabin_floor_acc_z"), fs, "Wk")
    floor_rms = _rms(floor_w)
    if floor_rms == 0.0:
        raise ParameterError("cabin_floor_acc_z: weighted RMS is zero, SEAT is undefined")
    out["seat_wk_rms"] = _rms(seat_w)
    out["seat"] = out["seat_wk_rms"] / floor_rms
    out["seat_vdv"] = vdv(seat_w, fs, None)
    out["seat_mtvv"] = mtvv(seat_w, fs, None)
    out["seat_crest_factor"] = crest_factor(seat_w, fs, None)
    # optional channels (Figure 12 also shows the cabin and the implement)
    for name in ("strut_deflection", "cabin_acc_z", "implement_acc_z"):
        if name in channels:
            out[f"{name}_rms"] = _rms(_as_signal(channels[name], name), about_mean=True)
    return out
