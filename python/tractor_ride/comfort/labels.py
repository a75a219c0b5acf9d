"""The name a reader sees and the SI unit of every metric of a run, in one place.

:data:`METRICS` maps each metric key of :meth:`tractor_ride.Response.comfort` (the planar ones
of :func:`~tractor_ride.comfort.ride_summary`, and of a spatial run the roll, lateral and
three-axis ones of :func:`~tractor_ride.comfort.seat_exposure`) to its display label and unit.
The HTML report, the command line's tables and the how-to guides take their headers from here
(:func:`metric_label`); the keys themselves stay what code and stored tables use.
:data:`METRIC_UNITS` is the unit alone, by key.
"""

from __future__ import annotations

from typing import NamedTuple

__all__ = ["METRICS", "METRIC_UNITS", "MetricLabel", "metric_label"]


class MetricLabel(NamedTuple):
    """A metric's display label and SI unit (``"-"`` for a ratio)."""

    label: str
    unit: str


def _three_axis() -> dict[str, MetricLabel]:
    w = {"x": "Wd", "y": "Wd", "z": "Wk"}
    out = {}
    for ax in "xyz":
        out[f"seat_{ax}_aw"] = MetricLabel(f"seat a_w,{ax} ({w[ax]})", "m/s^2")
        out[f"seat_{ax}_vdv"] = MetricLabel(f"seat VDV {ax} ({w[ax]})", "m/s^1.75")
        out[f"seat_{ax}_seat"] = MetricLabel(f"SEAT {ax} ({w[ax]})", "-")
        k = "1.4" if ax in "xy" else "1"
        out[f"a8_{ax}"] = MetricLabel(f"A(8) {ax} (k = {k})", "m/s^2")
        out[f"vdv_day_{ax}"] = MetricLabel(f"daily VDV {ax} (k = {k})", "m/s^1.75")
    return out


#: Display label and SI unit of each metric key.
METRICS: dict[str, MetricLabel] = {
    # the paper's Table 2 (unweighted RMS about the mean) and SEAT
    "seat_acc_z_rms": MetricLabel("seat z RMS", "m/s^2"),
    "chassis_acc_x_rms": MetricLabel("chassis x RMS", "m/s^2"),
    "chassis_acc_z_rms": MetricLabel("chassis z RMS", "m/s^2"),
    "chassis_acc_pitch_rms": MetricLabel("chassis pitch RMS", "rad/s^2"),
    "front_tyre_dynamic_load_rms": MetricLabel("front tyre dyn. load RMS", "N"),
    "rear_tyre_dynamic_load_rms": MetricLabel("rear tyre dyn. load RMS", "N"),
    "seat": MetricLabel("SEAT (Wk)", "-"),
    # ISO 2631-1 on the seat's vertical axis
    "seat_wk_rms": MetricLabel("seat a_w (Wk)", "m/s^2"),
    "seat_vdv": MetricLabel("seat VDV (Wk)", "m/s^1.75"),
    "seat_mtvv": MetricLabel("seat MTVV (Wk)", "m/s^2"),
    "seat_crest_factor": MetricLabel("seat crest factor (Wk)", "-"),
    "strut_deflection_rms": MetricLabel("strut deflection RMS", "m"),
    "cabin_acc_z_rms": MetricLabel("cabin z RMS", "m/s^2"),
    "implement_acc_z_rms": MetricLabel("implement z RMS", "m/s^2"),
    # the spatial model: lateral and roll motion, unweighted RMS about the mean
    "seat_acc_x_rms": MetricLabel("seat x RMS", "m/s^2"),
    "seat_acc_y_rms": MetricLabel("seat y RMS", "m/s^2"),
    "chassis_acc_y_rms": MetricLabel("chassis y RMS", "m/s^2"),
    "chassis_acc_roll_rms": MetricLabel("chassis roll RMS", "rad/s^2"),
    "cabin_acc_roll_rms": MetricLabel("cabin roll RMS", "rad/s^2"),
    "axle_acc_roll_rms": MetricLabel("front axle roll RMS", "rad/s^2"),
    # the three-axis exposure (ISO 2631-1, Directive 2002/44/EC)
    "daily_duration": MetricLabel("daily exposure time", "s"),
    **_three_axis(),
    "seat_av": MetricLabel("seat a_v, comfort (k = 1)", "m/s^2"),
    "seat_av_health": MetricLabel("seat a_v, health (k = 1.4, 1.4, 1)", "m/s^2"),
    "a8": MetricLabel("A(8), dominant axis", "m/s^2"),
    "vdv_day": MetricLabel("daily VDV, dominant axis", "m/s^1.75"),
}

#: SI unit of each metric key (for table headers and the ``unit`` column of metrics tables).
METRIC_UNITS: dict[str, str] = {k: v.unit for k, v in METRICS.items()}


def metric_label(key: str, unit: bool = True) -> str:
    """The header of a metric: its label and, with ``unit``, its unit in brackets.

    Parameters
    ----------
    key : str
        A metric key of :meth:`tractor_ride.Response.comfort` (``"seat_wk_rms"``).
    unit : bool
        Append `` [unit]``.

    Returns
    -------
    str
        ``"seat a_w (Wk) [m/s^2]"``; a key not in :data:`METRICS` comes back as it is.

    Examples
    --------
    >>> metric_label("seat_acc_y_rms")
    'seat y RMS [m/s^2]'
    >>> metric_label("a8", unit=False)
    'A(8), dominant axis'
    """
    m = METRICS.get(str(key))
    if m is None:
        return str(key)
    return f"{m.label} [{m.unit}]" if unit else m.label
