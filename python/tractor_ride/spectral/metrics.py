r"""Ride metrics from output PSDs on a frequency grid: RMS, ISO 2631-1 weighted RMS, SEAT, exposure.

A stationary response of one-sided PSD ``S(f)`` has the variance ``sigma^2 = int S(f) df``
(Parseval; Newland, "An Introduction to Random Vibrations, Spectral and Wavelet Analysis",
3rd ed., ch. 5), and its frequency-weighted RMS is ``a_w^2 = int |W(f)|^2 S(f) df`` with
``W`` the analogue weighting of ISO 2631-1:1997 Annex A (:func:`tractor_ride.comfort.weighting_response`,
the same transfer functions the time-domain :func:`tractor_ride.comfort.weight` applies). The
integrals are the quadrature of a :class:`~tractor_ride.spectral.grid.FrequencyGrid`.

:func:`spectral_metrics` gives the keys of :meth:`tractor_ride.response.Response.comfort` that a
spectrum defines, in the same units: of the planar metrics (:func:`tractor_ride.comfort.ride_summary`)
``<channel>_rms`` (the RMS about the mean: the road band holds no mean), ``seat_wk_rms`` (Wk on
``seat_acc_z``), ``seat`` (the SEAT factor, Wk seat over Wk ``cabin_floor_acc_z``, paper eq. 33),
``strut_deflection_rms``, ``cabin_acc_z_rms`` and ``implement_acc_z_rms``; of a spatial model also
those of :func:`tractor_ride.response.spatial_metrics`: the roll and lateral RMS, per seat axis
``seat_<ax>_aw`` (Wd on x and y, Wk on z) and ``seat_<ax>_seat``, ``seat_av``, ``seat_av_health``,
``a8_<ax>``, ``a8`` and ``daily_duration``. Not defined by a spectrum and left out: the VDV,
MTVV and crest factor of a time history (``seat_vdv``, ``seat_mtvv``, ``seat_crest_factor``,
``seat_<ax>_vdv``, ``vdv_day_<ax>``, ``vdv_day``).
"""

from __future__ import annotations

import math
from typing import Mapping

import numpy as np

from ..comfort import AXIS_FACTORS, AXIS_WEIGHTINGS, weighting_response
from ..errors import ParameterError
from ..plausibility import is_motionless
from ..response import SPATIAL_RMS_CHANNELS
from .grid import FrequencyGrid

__all__ = ["spectral_rms", "spectral_weighted_rms", "spectral_metrics", "TABLE2_CHANNELS"]

#: The channels whose RMS is a row of the paper's Table 2 (the keys of ride_summary).
TABLE2_CHANNELS = ("seat_acc_z", "chassis_acc_x", "chassis_acc_z", "chassis_acc_pitch",
                   "front_tyre_dynamic_load", "rear_tyre_dynamic_load")
_OPTIONAL = ("strut_deflection", "cabin_acc_z", "implement_acc_z")


def _check(psd, grid: FrequencyGrid) -> np.ndarray:
    s = np.asarray(psd, dtype=float)
    if not isinstance(grid, FrequencyGrid):
        raise ParameterError(f"grid = {type(grid).__name__}: expected a "
                             f"tractor_ride.spectral.FrequencyGrid")
    if s.shape[-1] != grid.frequency.size:
        raise ParameterError(f"psd: {s.shape[-1]} values along the last axis, the grid has "
                             f"{grid.frequency.size} frequencies")
    return s


def spectral_rms(psd, grid: FrequencyGrid) -> np.ndarray:
    """RMS of a stationary response from its one-sided PSD, ``sqrt(int S df)``.

    Parameters
    ----------
    psd : array_like
        PSD [unit^2/Hz] at the grid's frequencies (last axis).
    grid : FrequencyGrid
        The quadrature.

    Returns
    -------
    numpy.ndarray or float
        RMS [unit], one per leading index.

    References
    ----------
    Newland, "An Introduction to Random Vibrations, Spectral and Wavelet Analysis", 3rd ed.,
    Dover 2005, ch. 5 (the mean square as the integral of the spectral density).
    """
    s = _check(psd, grid)
    return np.sqrt(np.maximum(grid.integrate(s), 0.0))


def spectral_weighted_rms(psd, grid: FrequencyGrid, name: str = "Wk") -> np.ndarray:
    """ISO 2631-1 frequency-weighted RMS from a PSD, ``sqrt(int |W(f)|^2 S(f) df)``.

    Parameters
    ----------
    psd : array_like
        Acceleration PSD [(m/s^2)^2/Hz] at the grid's frequencies (last axis).
    grid : FrequencyGrid
        The quadrature.
    name : str
        The weighting (:data:`tractor_ride.comfort.WEIGHTINGS`: Wk, Wd, ...).

    Returns
    -------
    numpy.ndarray or float
        a_w [m/s^2].

    References
    ----------
    ISO 2631-1:1997 clause 6.4 and Annex A (the weightings' transfer functions); ISO 8041-1.
    """
    s = _check(psd, grid)
    return np.sqrt(np.maximum(grid.integrate(s * _weight_power(name, grid)), 0.0))


def _weight_power(name: str, grid: FrequencyGrid, cache: dict | None = None) -> np.ndarray:
    """``|W(f)|^2`` of a weighting at the grid's frequencies [-] (kept in ``cache``)."""
    if cache is not None and name in cache:
        return cache[name]
    h = weighting_response(name, grid.frequency)
    power = h.real ** 2 + h.imag ** 2
    if cache is not None:
        cache[name] = power
    return power


def _weighted(psd, grid: FrequencyGrid, name: str, cache: dict) -> float:
    """:func:`spectral_weighted_rms` of one checked PSD, the weighting kept in ``cache``."""
    power = np.asarray(psd) * _weight_power(name, grid, cache)
    return math.sqrt(max(float(np.dot(grid.weight, power)), 0.0))


def spectral_metrics(psd: Mapping[str, np.ndarray], grid: FrequencyGrid, *,
                     model: str = "planar", daily_duration: float = 8 * 3600.0) -> dict:
    """The metrics of ``Response.comfort()`` that a spectrum defines (module notes).

    Parameters
    ----------
    psd : mapping of str to numpy.ndarray
        Output PSDs by channel name [SI unit^2/Hz] on the grid: at least ``seat_acc_z``,
        ``cabin_floor_acc_z`` and the other channels of :data:`TABLE2_CHANNELS`; a spatial
        model's also ``seat_pad_acc_x/y/z`` and ``cabin_floor_sensor_acc_x/y/z`` (or the
        inertial ``seat_acc_x/y/z`` and ``cabin_floor_acc_x/y/z``) and those of
        :data:`tractor_ride.response.SPATIAL_RMS_CHANNELS`.
    grid : FrequencyGrid
        The quadrature.
    model : {"planar", "spatial"}
        Which metrics: the spatial ones add the roll, lateral and three-axis metrics.
    daily_duration : float
        Daily exposure duration T [s] of ``a8`` (spatial).

    Returns
    -------
    dict of str to float
        ``<channel>_rms`` [m/s^2, rad/s^2, N, m], ``seat_wk_rms`` [m/s^2], ``seat`` [-]; a
        spatial model's also ``seat_<ax>_aw`` [m/s^2], ``seat_<ax>_seat`` [-] (NaN for an axis
        without motion), ``seat_av``, ``seat_av_health``, ``a8_<ax>``, ``a8`` [m/s^2] and
        ``daily_duration`` [s].

    Raises
    ------
    ParameterError
        For a channel missing or a floor without weighted motion (SEAT undefined).

    References
    ----------
    Paper eq. 32-33 (RMS, SEAT); ISO 2631-1:1997 clauses 6.4-6.5, 7.2.3, 8.2.3 (weightings,
    axis factors, vector sum); Directive 2002/44/EC Annex B (A(8) of the dominant axis).
    """
    required = TABLE2_CHANNELS + ("cabin_floor_acc_z",)
    missing = [c for c in required if c not in psd]
    if missing:
        raise ParameterError(f"psd: missing {', '.join(missing)}; required: {', '.join(required)}")
    if not isinstance(grid, FrequencyGrid):
        raise ParameterError(f"grid = {type(grid).__name__}: expected a "
                             f"tractor_ride.spectral.FrequencyGrid")
    cache: dict = {}
    rms = lambda c: float(spectral_rms(psd[c], grid))  # noqa: E731
    wrms = lambda c, name: _weighted(_check(psd[c], grid), grid, name, cache)  # noqa: E731
    out = {f"{c}_rms": rms(c) for c in TABLE2_CHANNELS}
    floor = wrms("cabin_floor_acc_z", "Wk")
    if floor == 0.0:
        raise ParameterError("cabin_floor_acc_z: weighted RMS is zero, SEAT is undefined")
    out["seat_wk_rms"] = wrms("seat_acc_z", "Wk")
    out["seat"] = out["seat_wk_rms"] / floor
    for c in _OPTIONAL:
        if c in psd:
            out[f"{c}_rms"] = rms(c)
    if model == "spatial":
        out.update(_spatial(psd, rms, wrms, daily_duration))
    elif model != "planar":
        raise ParameterError(f"model = {model!r}: allowed 'planar', 'spatial'")
    return out


def _spatial(psd, rms, wrms, daily_duration) -> dict:
    """The roll, lateral and three-axis metrics of a spatial model (as
    :func:`tractor_ride.response.spatial_metrics` and :func:`tractor_ride.comfort.seat_exposure`)."""
    from ..comfort._signal import _check_positive

    t_day = _check_positive(daily_duration, "daily_duration", "s")
    out = {f"{c}_rms": rms(c) for c in SPATIAL_RMS_CHANNELS if c in psd}
    ref = max([*out.values(), rms("seat_acc_z")])
    out = {k: (0.0 if is_motionless(v, ref) else v) for k, v in out.items()}
    pad = all(f"seat_pad_acc_{ax}" in psd for ax in "xyz")
    seat, floor = ("seat_pad", "cabin_floor_sensor") if pad else ("seat", "cabin_floor")
    names = [f"{seat}_acc_{ax}" for ax in "xyz"]
    missing = [n for n in names if n not in psd]
    if missing:
        raise ParameterError(f"psd: missing {', '.join(missing)}; the three-axis metrics need "
                             f"{', '.join(names)} (a spatial model)")
    aw, fw = {}, {}
    for ax in "xyz":
        wname = AXIS_WEIGHTINGS[ax]
        aw[ax] = wrms(f"{seat}_acc_{ax}", wname)
        if f"{floor}_acc_{ax}" in psd:
            fw[ax] = wrms(f"{floor}_acc_{ax}", wname)
    health = AXIS_FACTORS["health", "seat"]
    m = {"daily_duration": t_day}
    seat_ref, floor_ref = max(aw.values()), max(fw.values(), default=0.0)
    for ax in "xyz":
        if is_motionless(aw[ax], seat_ref):
            aw[ax] = 0.0
        m[f"seat_{ax}_aw"] = aw[ax]
        if ax in fw:
            still = is_motionless(fw[ax], floor_ref) or aw[ax] == 0.0
            m[f"seat_{ax}_seat"] = math.nan if still else aw[ax] / fw[ax]
    m["seat_av"] = math.sqrt(sum(aw[ax] ** 2 for ax in "xyz"))
    m["seat_av_health"] = math.sqrt(sum((health[ax] * aw[ax]) ** 2 for ax in "xyz"))
    for ax in "xyz":
        m[f"a8_{ax}"] = health[ax] * aw[ax] * math.sqrt(t_day / (8 * 3600.0))
    m["a8"] = max(m[f"a8_{ax}"] for ax in "xyz")
    out.update(m)
    return out
