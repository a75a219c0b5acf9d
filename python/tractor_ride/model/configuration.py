"""What a run is of: the models, the cases I-IV as switches, valve 9 and the channels' names.

:func:`switches_for` turns a case (and single switches) into the switches of one model;
:func:`valve9_area` reads a valve-9 opening. The channels a run records are in
:mod:`tractor_ride.model.channels`.
"""

from __future__ import annotations

import math
import os
from typing import Mapping


from .. import _core
from ..errors import ModelError, ParameterError, UnitError
from ..params import Params, default_params, load_params
from ..units import scalar, to_si


CHANNELS: tuple[str, ...] = tuple(_core.CHANNELS)
STATE_NAMES: tuple[str, ...] = tuple(_core.STATE_NAMES)
#: The spatial model's channels: the planar ones first, the same quantities (summed or averaged
#: over the sides), then the three axes, roll, lateral and the per-side values (docs/model.md
#: section 15).
SPATIAL_CHANNELS: tuple[str, ...] = tuple(_core.SPATIAL_CHANNELS)
SPATIAL_STATE_NAMES: tuple[str, ...] = tuple(_core.SPATIAL_STATE_NAMES)

#: The assemblies: the planar half model and the spatial model.
MODELS: tuple[str, ...] = ("planar", "spatial")
#: Switches of the spatial model only, with their defaults.
SPATIAL_SWITCHES: Mapping[str, bool] = {"seat_fore_aft": True, "cross_connected": False,
                                        "wheel_plane_contact": False}

CASES: Mapping[str, dict[str, bool]] = {
    "I": {"cabin_suspension": False, "front_suspension": False, "implement": False},
    "II": {"cabin_suspension": True, "front_suspension": False, "implement": False},
    "III": {"cabin_suspension": True, "front_suspension": False, "implement": True},
    "IV": {"cabin_suspension": True, "front_suspension": True, "implement": True},
}

#: Valve 9 presets of section 5: closed (0 mm) and fully open (5 mm diameter).
VALVE9_PRESETS: Mapping[str, float] = {"closed": 0.0, "open": math.pi * 0.005**2 / 4.0}
#: Largest valve-9 diameter accepted [m] (ten times the paper's fully open valve).
VALVE9_MAX_DIAMETER = 0.05
_VALVE9_ALLOWED = ("allowed 'closed', 'open', a diameter in [0, 0.05] m or text such as "
                   "'3 mm' (a diameter) or '7 mm^2' (an area)")

_LOSS_SWITCHES = ("damping", "friction", "orifice_losses", "tyre_relaxation", "lugre")


def _model_kind(model) -> str:
    key = model.lower() if isinstance(model, str) else model
    if key not in MODELS:
        raise ModelError(f"model = {model!r}: allowed {', '.join(map(repr, MODELS))}")
    return key


def case_name(case) -> str:
    """The canonical name of a case: ``"iv"``, ``" IV "`` -> ``"IV"``; None -> ``"IV"``.

    Parameters
    ----------
    case : {"I", "II", "III", "IV"} or None
        A case of the paper's section 5, in any letter case; None is case IV.

    Returns
    -------
    str
        ``"I"``, ``"II"``, ``"III"`` or ``"IV"``: the name every result, table and store key
        records.

    Raises
    ------
    ModelError
        For anything else, naming the value and the cases allowed.
    """
    case = scalar(case)
    key = "IV" if case is None else (case.strip().upper() if isinstance(case, str) else None)
    if key not in CASES:
        raise ModelError(f"case = {case!r}: allowed 'I', 'II', 'III', 'IV' (any letter case)")
    return key


def switches_for(case: str | None = "IV", *, model: str = "planar", **overrides: bool) -> dict[str, bool]:
    """The switches of a case, with single switches overridden.

    Parameters
    ----------
    case : {"I", "II", "III", "IV"} or None
        Case of the paper's section 5, in any letter case (:func:`case_name`); None starts from
        case IV.
    model : {"planar", "spatial"}
        The assembly; the spatial model has two more switches (below).
    **overrides : bool
        ``cabin_suspension``, ``front_suspension``, ``implement``; ``lugre`` (LuGre seal
        friction, default; False = tanh-regularised Stribeck law); and for verification
        ``damping``, ``friction``, ``orifice_losses``, ``tyre_relaxation`` (default True).
        Spatial model only: ``seat_fore_aft`` (the driver's fore-aft compliance on the seat,
        default True; False guides the driver fore-aft by the seat base as the planar model
        does), ``cross_connected`` (each cylinder's piston chamber joined by valve 9 to the
        other's rod chamber, a roll-stiffening link; default False) and ``wheel_plane_contact``
        (each tyre touches the ground at the lowest point of its wheel's plane, r sin(theta)
        aside of the hub when its carrier rolls by theta, and carries its vertical load there;
        default False: r below the hub in world axes, the load on the hub's vertical;
        docs/model.md section 13).
    """
    kind = _model_kind(model)
    sw = dict(CASES[case_name(case)])
    sw.update({k: True for k in _LOSS_SWITCHES})
    if kind == "spatial":
        sw.update(SPATIAL_SWITCHES)
    for k, v in overrides.items():
        if k not in sw:
            extra = (f" ({', '.join(SPATIAL_SWITCHES)} need model='spatial')"
                     if k in SPATIAL_SWITCHES else "")
            if k in ("control", "levelling", "events"):
                extra = (f" ({k} is a keyword of tr.simulate and the time-domain studies: a "
                         f"controlled or levelled strut has no equivalent linearisation, so the "
                         f"frequency domain does not take it)")
            raise ModelError(f"unknown switch {k!r}; allowed {', '.join(sw)}{extra}")
        v = scalar(v)
        if not isinstance(v, bool):
            raise ModelError(f"switch {k} = {v!r}: must be True or False")
        sw[k] = bool(v)
    return sw


def valve9_area(valve9) -> float | None:
    """Valve-9 flow area [m^2] from a preset name, a diameter [m] or text with a unit.

    Parameters
    ----------
    valve9 : {"closed", "open"}, float, str or None
        ``"closed"`` (0), ``"open"`` (5 mm, section 5), a diameter [m] in [0, 0.05], text with a
        length unit (a diameter, ``"3 mm"``) or an area unit (``"7 mm^2"``); a numpy scalar or
        0-d array of one of them; None: keep the parameters' ``strut.valve9_area`` (returns
        None).

    Raises
    ------
    ParameterError
        For a negative, non-finite or too large opening, a unit that is neither a length nor an
        area, or a value of another type; naming the value and what is allowed.
    """
    valve9 = scalar(valve9)
    if valve9 is None:
        return None
    a_max = math.pi * VALVE9_MAX_DIAMETER ** 2 / 4.0
    if isinstance(valve9, str):
        key = valve9.strip().lower()
        if key in VALVE9_PRESETS:
            return VALVE9_PRESETS[key]
        try:
            area = to_si(valve9, "area", "valve9")
        except UnitError as exc:
            raise UnitError(f"{exc}; {_VALVE9_ALLOWED}") from None
        if not (math.isfinite(area) and 0.0 <= area <= a_max):
            raise ParameterError(f"valve9 = {valve9!r} ({area:g} m^2): {_VALVE9_ALLOWED} "
                                 f"(an area up to {a_max:.4g} m^2)")
        return area
    if isinstance(valve9, bool) or not isinstance(valve9, (int, float)):
        raise ParameterError(f"valve9 = {valve9!r}: {_VALVE9_ALLOWED}")
    d = float(valve9)
    if not (math.isfinite(d) and 0 <= d <= VALVE9_MAX_DIAMETER):
        raise ParameterError(f"valve9 = {valve9!r} m: {_VALVE9_ALLOWED}")
    return math.pi * d * d / 4.0


_valve9_area = valve9_area


def _params(params) -> Params:
    if params is None:
        return default_params()
    if isinstance(params, Params):
        return params
    if not isinstance(params, (str, os.PathLike, Mapping)):
        raise ParameterError(f"params = {type(params).__name__}: expected a Params, a mapping, "
                             f"a TOML file or None (the CF700 set)")
    return load_params(params)


def delay_base(params=None) -> float:
    """The base [m] of the rear wheel's road delay ``tau = base / v`` (paper eq. 1).

    Parameters
    ----------
    params : Params, mapping, path or None
        Parameter set (default the CF700 defaults); its ``reading.delay_base`` chooses the
        base (docs/model.md section 11.7).

    Returns
    -------
    float
        ``"wheelbase"`` (default): ``chassis.front_axle_distance + chassis.rear_axle_distance``
        (2.188 m), eq. 1's words; ``"mounts"``: ``cabin.front_mount_x + cabin.rear_mount_x``
        (l_bf + l_br = 1.2 m), eq. 1's symbols with Table 1's values. The rear wheel's input is
        the front one's delayed by ``base / v``; the axles stay where their distances put them.

    References
    ----------
    Paper eq. 1 and Table 1.
    """
    p = _params(params)
    if p["reading.delay_base"] == "mounts":
        return p["cabin.front_mount_x"] + p["cabin.rear_mount_x"]
    return p["chassis.front_axle_distance"] + p["chassis.rear_axle_distance"]


#: The cabin's masses left out under ``reading.case1_cabin = "removed"`` where the cabin
#: suspension is off (its mass, pitch inertia and the spatial model's roll and yaw inertias).
_CABIN_REMOVED: tuple[str, ...] = ("cabin.mass", "cabin.pitch_inertia", "cabin.roll_inertia",
                                  "cabin.yaw_inertia")


def _core_numbers(p: Params, switches: Mapping[str, bool]) -> dict[str, float]:
    """The numbers the core's model takes: ``p.numbers()`` with the readings applied before the
    core (:data:`~tractor_ride.params.PYTHON_READINGS`): under ``reading.case1_cabin =
    "removed"`` and with the cabin suspension off, the cabin's masses of
    :data:`_CABIN_REMOVED` are 0 (a cabin fixed rigidly to the chassis adds its mass to the
    chassis', so without it the seat stands on a massless floor). The delay base enters the
    wheel inputs instead (:func:`delay_base`)."""
    numbers = p.numbers()
    if p["reading.case1_cabin"] == "removed" and not switches.get("cabin_suspension", True):
        numbers.update({k: 0.0 for k in _CABIN_REMOVED})
    return numbers
