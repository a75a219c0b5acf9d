"""Whole-body vibration metrics of one signal: RMS, running RMS, MTVV, VDV, crest factor, SEAT.

ISO 2631-1:1997 clauses 6.1-6.3 and the paper's eq. 32-33; :func:`ride_summary` gives one row of
the paper's Table 2 kind (with the ISO 2631-5:2018 shock metrics of
:mod:`tractor_ride.comfort.shock`). The weightings are in
:mod:`tractor_ride.comfort.weighting`; the exposure values (vector sum, A(8), VDV dose, the
2002/44/EC action and limit values, ISO 2631-1 Annex C comfort bands) in
:mod:`tractor_ride.comfort.exposure`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Mapping

import numpy as np

from ..errors import ParameterError
from ._signal import _as_signal, _check_positive
from .labels import METRIC_UNITS  # noqa: F401 (the units by key, here since they were)
from .shock import shock_exposure
from .weighting import weight

__all__ = ["rms", "weighted_rms", "running_rms", "mtvv", "vdv", "crest_factor", "evdv",
           "BasicMethodCheck", "basic_method_check", "seat", "ride_summary", "METRIC_UNITS"]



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
    from scipy import signal as _sig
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
    n_seat, n_floor = np.size(seat_acc), np.size(floor_acc)
    if n_seat != n_floor:
        raise ParameterError(f"seat_acc has {n_seat} samples and floor_acc {n_floor}: SEAT "
                             f"compares the two over one period, so give records of one length")
    metric = weighted_rms if method == "rms" else vdv
    den = metric(floor_acc, fs, name)
    if den == 0.0:
        raise ParameterError("floor_acc: weighted value is zero, SEAT is undefined")
    return metric(seat_acc, fs, name) / den


_TABLE2 = ("seat_acc_z", "chassis_acc_x", "chassis_acc_z", "chassis_acc_pitch",
           "front_tyre_dynamic_load", "rear_tyre_dynamic_load")


def ride_summary(channels: Mapping[str, np.ndarray], fs: float, *,
                 daily_duration: float = 8 * 3600.0) -> dict[str, float]:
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
    daily_duration : float
        Daily exposure to this vibration [s], for the daily compressive stress of ISO 2631-5.

    Returns
    -------
    dict of str to float
        ``<channel>_rms``: unweighted RMS about the mean (paper eq. 32 on the raw channel, as in
        Table 2); ``seat``: Wk SEAT seat/floor [-] (eq. 33); ``seat_wk_rms`` [m/s^2],
        ``seat_vdv`` [m/s^1.75], ``seat_mtvv`` [m/s^2], ``seat_crest_factor`` [-]; of ISO
        2631-5:2018 on the unweighted ``seat_acc_z`` (:func:`~tractor_ride.comfort.shock_exposure`
        with its defaults): ``seat_shock_dz``, the acceleration dose of the run [m/s^2],
        ``seat_shock_dose``, the daily compressive stress S_d [Pa], ``seat_shock_risk``, the
        probability of a lumbar injury [-];
        ``strut_deflection_rms`` [m], ``cabin_acc_z_rms``, ``implement_acc_z_rms`` [m/s^2] only
        when those channels are present.
    """
    required = _TABLE2 + ("cabin_floor_acc_z",)
    missing = [c for c in required if c not in channels]
    if missing:
        raise ParameterError(f"channels: missing {', '.join(missing)}; required: "
                             f"{', '.join(required)}")
    out = {f"{c}_rms": _rms(_as_signal(channels[c], c), about_mean=True) for c in _TABLE2}
    seat_raw = _as_signal(channels["seat_acc_z"], "seat_acc_z")
    seat_w = weight(seat_raw, fs, "Wk")
    floor_w = weight(_as_signal(channels["cabin_floor_acc_z"], "cabin_floor_acc_z"), fs, "Wk")
    floor_rms = _rms(floor_w)
    if floor_rms == 0.0:
        raise ParameterError("cabin_floor_acc_z: weighted RMS is zero, SEAT is undefined")
    out["seat_wk_rms"] = _rms(seat_w)
    out["seat"] = out["seat_wk_rms"] / floor_rms
    out["seat_vdv"] = vdv(seat_w, fs, None)
    out["seat_mtvv"] = mtvv(seat_w, fs, None)
    out["seat_crest_factor"] = crest_factor(seat_w, fs, None)
    out.update(shock_exposure(seat_raw, fs, daily_duration=daily_duration).metrics)
    # optional channels (Figure 12 also shows the cabin and the implement)
    for name in ("strut_deflection", "cabin_acc_z", "implement_acc_z"):
        if name in channels:
            out[f"{name}_rms"] = _rms(_as_signal(channels[name], name), about_mean=True)
    return out
