"""Three-axis seat vibration: ISO 2631-1 per-axis metrics, vector sum, A(8) and VDV exposure.

ISO 2631-1:1997 rates a seated person's exposure on the three translational axes of the seat
surface: x (fore-aft) and y (lateral) weighted by Wd, z (vertical) by Wk (clause 6.4, Table 1).
For health (clause 7.2.3 and Annex B) each axis is multiplied by its factor k (1.4 for x and y,
1 for z) and the highest of ``k a_w`` is assessed; for comfort (clause 8.2.3) the vibration total
value ``a_v = sqrt(sum (k a_w)^2)`` with k = 1 on the seat. Directive 2002/44/EC (Annex B)
takes the daily exposure A(8) and the daily VDV from the dominant axis (the highest of
``1.4 a_wx``, ``1.4 a_wy``, ``a_wz``) and compares them with its action and limit values
(:mod:`tractor_ride.comfort.exposure`). :func:`seat_exposure` does all of it for one run.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Mapping

import numpy as np

from ..errors import ParameterError
from ..plausibility import is_motionless
from ._signal import _as_signal, _check_positive
from .exposure import AXIS_FACTORS, comfort_band, exposure_limits
from .metrics import _rms, vdv
from .weighting import weight

__all__ = ["AXIS_WEIGHTINGS", "SeatExposure", "seat_exposure"]

#: Frequency weighting of each seat axis, ISO 2631-1:1997 Table 1 (seated, health and comfort).
AXIS_WEIGHTINGS: Mapping[str, str] = {"x": "Wd", "y": "Wd", "z": "Wk"}
_AXES = ("x", "y", "z")


@dataclass(frozen=True)
class SeatExposure:
    """The three-axis exposure of a run on the seat (:func:`seat_exposure`).

    Attributes
    ----------
    metrics : dict of str to float
        Per axis ``ax`` in x, y, z: ``seat_<ax>_aw`` weighted RMS [m/s^2],
        ``seat_<ax>_vdv`` [m/s^1.75], ``seat_<ax>_seat`` SEAT seat/floor [-] (when the floor
        channel is given; NaN, undefined, for an axis without motion); an axis whose
        weighted RMS is round-off beside the largest axis (:func:`tractor_ride.plausibility.is_motionless`:
        a spatial run on a one-strip road) has ``aw`` and ``vdv`` 0; ``seat_av`` the comfort vibration total value (k = 1) [m/s^2],
        ``seat_av_health`` the vector sum with the health factors [m/s^2], ``a8_<ax>``
        ``k a_w sqrt(T/8 h)`` [m/s^2], ``a8`` the dominant axis' A(8) [m/s^2], ``vdv_day_<ax>``
        ``k VDV (T/T_run)^(1/4)`` [m/s^1.75], ``vdv_day`` the dominant axis' daily VDV
        [m/s^1.75], ``daily_duration`` T [s].
    dominant_axis_a8, dominant_axis_vdv : str
        The axis ("x", "y" or "z") that sets ``a8`` and ``vdv_day``.
    comfort_reaction : str
        ISO 2631-1 Annex C.2.3 reaction to ``seat_av``.
    limits : dict of str to bool
        Directive 2002/44/EC: ``a8_action``, ``a8_limit``, ``vdv_action``, ``vdv_limit``
        (True = reached or exceeded).
    """

    metrics: dict = field(default_factory=dict)
    dominant_axis_a8: str = "z"
    dominant_axis_vdv: str = "z"
    comfort_reaction: str = ""
    limits: dict = field(default_factory=dict)

    def to_dict(self) -> dict:
        """The metrics with the dominant axes, the reaction and the limits, flat."""
        return {**self.metrics, "dominant_axis_a8": self.dominant_axis_a8,
                "dominant_axis_vdv": self.dominant_axis_vdv,
                "comfort_reaction": self.comfort_reaction, **self.limits}


def seat_exposure(channels: Mapping[str, np.ndarray], fs: float, *,
                  daily_duration: float = 8 * 3600.0, seat: str = "seat",
                  floor: str = "cabin_floor") -> SeatExposure:
    """ISO 2631-1 three-axis seat metrics and the 2002/44/EC daily exposure of one run.

    Parameters
    ----------
    channels : mapping of str to array_like
        Unweighted accelerations [m/s^2] sampled at ``fs``: ``<seat>_acc_x``, ``<seat>_acc_y``,
        ``<seat>_acc_z`` (required) and ``<floor>_acc_x/y/z`` (optional; for SEAT per axis).
    fs : float
        Sampling rate [Hz].
    daily_duration : float
        Daily exposure duration T [s] the run stands for (default 8 h); the run's own duration
        is its number of samples over ``fs``.
    seat, floor : str
        Channel name prefixes of the seat surface and of the floor under it.

    Returns
    -------
    SeatExposure

    References
    ----------
    ISO 2631-1:1997, clauses 6.4-6.5 (weightings, vector sum), 7.2.3 (axis factors for
    health), 8.2.3 (comfort), Annex B (VDV and eVDV), Annex C.2.3 (comfort reactions);
    Directive 2002/44/EC, Article 3 and Annex B (A(8) and VDV from the dominant axis).
    """
    fs = _check_positive(fs, "fs", "Hz")
    t_day = _check_positive(daily_duration, "daily_duration", "s")
    names = {ax: f"{seat}_acc_{ax}" for ax in _AXES}
    missing = [n for n in names.values() if n not in channels]
    if missing:
        raise ParameterError(f"channels: missing {', '.join(missing)}; the three-axis "
                             f"exposure needs {', '.join(names.values())} (a spatial run)")
    health = AXIS_FACTORS["health", "seat"]
    m: dict[str, float] = {"daily_duration": t_day}
    aw, vd, fw = {}, {}, {}
    n_samples = None
    for ax in _AXES:
        a = _as_signal(channels[names[ax]], names[ax])
        if n_samples is not None and a.size != n_samples:
            raise ParameterError(f"channels: {names[ax]} has {a.size} samples, the axis before "
                                 f"it {n_samples}: the three axes are one exposure, so give "
                                 f"records of one length")
        n_samples = a.size
        w = weight(a, fs, AXIS_WEIGHTINGS[ax])
        aw[ax] = _rms(w)
        vd[ax] = vdv(w, fs, None)
        fname = f"{floor}_acc_{ax}"
        if fname in channels:
            fw[ax] = _rms(weight(_as_signal(channels[fname], fname), fs, AXIS_WEIGHTINGS[ax]))
    # an axis without motion (round-off: a spatial run on one strip) counts 0, and its SEAT, a
    # ratio of two round-off values, is undefined (rule "no motion", tractor_ride.plausibility)
    seat_ref = max(aw.values())
    floor_ref = max(fw.values(), default=0.0)
    for ax in _AXES:
        if is_motionless(aw[ax], seat_ref):
            aw[ax], vd[ax] = 0.0, 0.0
        m[f"seat_{ax}_aw"] = aw[ax]
        m[f"seat_{ax}_vdv"] = vd[ax]
        if ax in fw:
            still = is_motionless(fw[ax], floor_ref) or aw[ax] == 0.0
            m[f"seat_{ax}_seat"] = math.nan if still else aw[ax] / fw[ax]
    t_run = n_samples / fs
    m["seat_av"] = float(math.sqrt(sum(aw[ax] ** 2 for ax in _AXES)))
    m["seat_av_health"] = float(math.sqrt(sum((health[ax] * aw[ax]) ** 2 for ax in _AXES)))
    for ax in _AXES:
        m[f"a8_{ax}"] = health[ax] * aw[ax] * math.sqrt(t_day / (8 * 3600.0))
        m[f"vdv_day_{ax}"] = health[ax] * vd[ax] * (t_day / t_run) ** 0.25
    dom_a8 = max(_AXES, key=lambda ax: m[f"a8_{ax}"])
    dom_vdv = max(_AXES, key=lambda ax: m[f"vdv_day_{ax}"])
    m["a8"] = m[f"a8_{dom_a8}"]
    m["vdv_day"] = m[f"vdv_day_{dom_vdv}"]
    return SeatExposure(metrics=m, dominant_axis_a8=dom_a8, dominant_axis_vdv=dom_vdv,
                        comfort_reaction=comfort_band(m["seat_av"]),
                        limits=exposure_limits(a8=m["a8"], vdv_day=m["vdv_day"]))
