"""The channels a run records: those of a configuration, the metric channels, their units.

:func:`channels_of` lists every channel of a configuration, :func:`metric_channels` those
:meth:`tractor_ride.response.Response.comfort` needs (what a study records).
"""

from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from ..errors import ModelError
from .configuration import (CHANNELS, SPATIAL_CHANNELS, SPATIAL_STATE_NAMES, STATE_NAMES,
                            _model_kind, switches_for)


_STRUT_CHANNELS = {
    "strut_deflection", "strut_velocity", "strut_force", "strut_hydraulic_force", "strut_friction_force",
    "accumulator_a_pressure", "accumulator_b_pressure", "accumulator_a_volume", "accumulator_b_volume",
    "chamber_1_pressure", "chamber_2_pressure", "valve9_flow",
}
_IMPLEMENT_CHANNELS = {"implement_acc_z", "implement_acc_pitch", "implement_x_acc", "lift_rod_force",
                       "implement_acc_y", "implement_sway", "implement_sway_force"}
_CABIN_CHANNELS = {"cabin_front_mount_force", "cabin_rear_mount_force", "cabin_lateral_mount_force"}
_SPATIAL_STRUT_CHANNELS = {"left_strut_deflection", "right_strut_deflection", "left_strut_force",
                           "right_strut_force"}

UNITS: Mapping[str, str] = {
    **{c: "m/s^2" for c in SPATIAL_CHANNELS
       if c.endswith(("_acc_z", "_acc_x", "_acc_y")) or c == "implement_x_acc"},
    **{c: "rad/s^2" for c in SPATIAL_CHANNELS if c.endswith(("_acc_pitch", "_acc_roll"))},
    **{c: "N" for c in SPATIAL_CHANNELS if c.endswith("_load") or c.endswith("_force")},
    "strut_deflection": "m", "strut_velocity": "m/s", "accumulator_a_pressure": "Pa",
    "accumulator_b_pressure": "Pa", "chamber_1_pressure": "Pa", "chamber_2_pressure": "Pa",
    "accumulator_a_volume": "m^3", "accumulator_b_volume": "m^3", "valve9_flow": "m^3/s",
    "left_strut_deflection": "m", "right_strut_deflection": "m", "implement_sway": "m",
}


def _columns(sel, states: bool, model: str = "planar") -> int:
    """Arrays a run returns per sample: time, the channels recorded and the states."""
    every, names = (SPATIAL_CHANNELS, SPATIAL_STATE_NAMES) if model == "spatial" else (CHANNELS, STATE_NAMES)
    return 1 + (len(every) if sel is None else len(sel)) + (len(names) if states else 0)


def metric_channels(case: str | None = "IV", *, model: str = "planar", **switches: bool) -> list[str]:
    """The channels of :data:`METRIC_CHANNELS` (:data:`SPATIAL_METRIC_CHANNELS` for the
    spatial model) a configuration records (case and switches as in :func:`switches_for`):
    what ``Response.comfort()`` needs there (the strut and implement channels are optional to
    it)."""
    kind = _model_kind(model)
    present = set(channels_of(case, model=kind, **switches))
    wanted = SPATIAL_METRIC_CHANNELS if kind == "spatial" else METRIC_CHANNELS
    return [c for c in wanted if c in present]


def channels_of(case: str | None = "IV", *, model: str = "planar", **switches: bool) -> list[str]:
    """The channels a run of a configuration records (those of switched-off elements dropped).

    Parameters
    ----------
    case : {"I", "II", "III", "IV"} or None
        Case (section 5), single switches overridden by keyword as in :func:`switches_for`.
    model : {"planar", "spatial"}
        The assembly.
    """
    kind = _model_kind(model)
    return _channels_for(switches_for(case, model=kind, **switches), kind)


def _channels_for(sw: Mapping[str, bool], model: str = "planar") -> list[str]:
    skip = set()
    if not sw["front_suspension"]:
        skip |= _STRUT_CHANNELS | _SPATIAL_STRUT_CHANNELS
    if not sw["implement"]:
        skip |= _IMPLEMENT_CHANNELS
    if not sw["cabin_suspension"]:
        skip |= _CABIN_CHANNELS
    if model == "spatial":
        if not sw.get("seat_fore_aft", True):
            skip.add("seat_longitudinal_force")
        return [c for c in SPATIAL_CHANNELS if c not in skip]
    return [c for c in CHANNELS if c not in skip]


#: Channels of the comfort and load metrics (``Response.comfort()``, tractor_ride.comfort.ride_summary)
#: of case IV: what a study records (:func:`metric_channels` for another configuration). All of
#: them come from the core's lean outputs (docs/model.md section 8).
METRIC_CHANNELS: tuple[str, ...] = (
    "seat_acc_z", "cabin_floor_acc_z", "cabin_acc_z", "chassis_acc_x", "chassis_acc_z", "chassis_acc_pitch",
    "implement_acc_z", "front_tyre_dynamic_load", "rear_tyre_dynamic_load", "strut_deflection",
)

#: The same for the spatial model: the planar metrics' channels, the seat's three axes (inertial),
#: the seat pad's and the cabin floor sensor's three axes (``tr.comfort.seat_exposure``: what
#: accelerometers turning with the cabin read, docs/model.md section 15) and the roll and lateral
#: accelerations.
SPATIAL_METRIC_CHANNELS: tuple[str, ...] = METRIC_CHANNELS + (
    "seat_acc_x", "seat_acc_y", "seat_pad_acc_x", "seat_pad_acc_y", "seat_pad_acc_z",
    "cabin_floor_sensor_acc_x", "cabin_floor_sensor_acc_y", "cabin_floor_sensor_acc_z",
    "chassis_acc_y", "chassis_acc_roll", "cabin_acc_roll", "axle_acc_roll",
)


def _selection(channels, sw: Mapping[str, bool], model: str = "planar") -> list[int] | None:
    """Indices into the assembly's channels of the channels asked for (None: all of the
    configuration)."""
    if channels is None:
        return None
    if not isinstance(channels, (str, Sequence, np.ndarray)) or \
            not all(isinstance(c, str) for c in ([channels] if isinstance(channels, str) else channels)):
        raise ModelError(f"channels = {channels!r}: expected channel names (see CHANNELS) or None")
    names = [channels] if isinstance(channels, str) else list(channels)
    if not names:
        raise ModelError("channels: an empty selection records nothing; None records all")
    every = SPATIAL_CHANNELS if model == "spatial" else CHANNELS
    unknown = [c for c in names if c not in every]
    if unknown:
        hint = (" (the spatial model's channels need model='spatial')"
                if model == "planar" and all(c in SPATIAL_CHANNELS for c in unknown) else "")
        raise ModelError(f"channels: unknown {', '.join(map(repr, unknown))}{hint}; allowed: {', '.join(every)}")
    present = _channels_for(sw, model)
    absent = [c for c in names if c not in present]
    if absent:
        raise ModelError(f"channels: {', '.join(absent)} not recorded in this configuration (the element "
                         f"is switched off); available: {', '.join(present)}")
    return [every.index(c) for c in dict.fromkeys(names)]
