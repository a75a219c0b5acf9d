"""The assembled model: the Rust core's model of one parameter set, configuration and speed,
its static equilibrium solved (:func:`build`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Mapping

import numpy as np

from .. import _core, limits
from ..errors import EquilibriumError, ModelError
from ..params import Params
from ..units import scalar
from .configuration import (CHANNELS, SPATIAL_CHANNELS, SPATIAL_STATE_NAMES, STATE_NAMES,
                            _core_numbers, _model_kind, _params, switches_for, valve9_area)


@dataclass(frozen=True)
class Assembled:
    """A model in its static equilibrium, ready to run."""

    params: Params
    switches: dict
    speed: float
    core: object
    model: str = "planar"

    def equilibrium(self) -> dict[str, float]:
        """Static element forces [N], strut pressure [Pa] and gas volumes [m^3] (the spatial
        model's also per wheel, block and cylinder; the planar names hold the sums)."""
        return dict(self.core.equilibrium())

    @property
    def channels(self) -> tuple[str, ...]:
        """All channels of the assembly (:data:`CHANNELS` or :data:`SPATIAL_CHANNELS`)."""
        return SPATIAL_CHANNELS if self.model == "spatial" else CHANNELS

    @property
    def state_names(self) -> tuple[str, ...]:
        """The state names of the assembly."""
        return SPATIAL_STATE_NAMES if self.model == "spatial" else STATE_NAMES


def build(params=None, *, model="planar", case="IV", valve9=None, speed=2.0, **switches) -> Assembled:
    """Assemble the model and solve its static equilibrium.

    Parameters
    ----------
    params : Params, mapping, path or None
        Parameter set (default: :func:`~tractor_ride.params.default_params`).
    model : {"planar", "spatial"}
        The assembly: the planar half model (default) or the spatial model (docs/model.md
        sections 12-15).
    case : str
        Case I-IV of the paper (section 5).
    valve9 : {"closed", "open"}, float or str, optional
        Valve-9 opening: a preset, a diameter [m], or text ("3 mm"); None keeps
        ``strut.valve9_area`` of ``params``.
    speed : float or str
        Forward speed [m/s] or text such as ``"7 km/h"`` (enters the longitudinal tyre model,
        eq. 30), within :data:`tractor_ride.limits.SPEED_RANGE`.

    Raises
    ------
    ParameterError
        For a speed, valve-9 opening or parameter out of its range.
    EquilibriumError
        If the set-up cannot carry its static load (strut travel, precharge, a tyre unloaded:
        on the spatial model the message names the wheel, e.g. ``rear_left_tyre_load``).
    """
    kind = _model_kind(model)
    speed = limits.speed(speed)
    area = valve9_area(valve9)
    sw = switches_for(case, model=kind, **switches)
    p = _params(params)
    if area is not None:
        p = p.replace(**{"strut.valve9_area": area})
    try:
        core = _core.CoreModel(_core_numbers(p, sw), sw, speed, p.choices(), kind)
    except ValueError as exc:
        msg = str(exc)
        if msg.startswith("static equilibrium"):
            raise EquilibriumError(msg) from None
        raise ModelError(msg) from None
    return Assembled(p, sw, speed, core, kind)


def transfer_rate(model: Assembled) -> float:
    """Rate [1/s] of the oil transfer between the accumulators through valve 9 at rest.

    With valve 9 open and the strut at rest, a pressure difference p_A - p_B relaxes through
    the series of orifices 5+6, 9 and 7+8, linear below the laminar transition:
    ``lambda = n p_s (1/V_A + 1/V_B) / (R_A q_tA + R_B q_tB + R_9 q_t9)`` (docs/model.md,
    section 8). It is 0 when valve 9 is closed or the front suspension is off. With valve 9
    open the default solver treats the transfer implicitly (``"ark4"``); the explicit
    ``"dopri5"`` has its largest step capped at 2 / lambda (``res.meta["solver"]["h_max"]``).
    """
    return float(model.core.transfer_rate())


def _initial_state(model: Assembled, offsets) -> np.ndarray | None:
    """The static equilibrium plus offsets given by state name (see STATE_NAMES, or
    SPATIAL_STATE_NAMES for the spatial model)."""
    if offsets is None:
        return None
    if not isinstance(offsets, Mapping):
        raise ModelError(f"initial_state = {offsets!r}: expected a mapping of state name to offset")
    names = model.state_names
    y = np.array(model.core.initial_state(), dtype=float)
    for name, value in dict(offsets).items():
        value = scalar(value)
        if name not in names:
            raise ModelError(f"initial_state: unknown state {name!r}; allowed {', '.join(names)}")
        v = float(value) if isinstance(value, (int, float, np.number)) and not isinstance(value, bool) \
            else math.nan
        if isinstance(value, str):
            raise ModelError(f"initial_state: {name} = {value!r}: give the offset as a number in "
                             f"the state's SI unit (m, rad, m/s, rad/s, m^3, as "
                             f"tr.model.STATE_NAMES describes); text with a unit is not read here")
        if not math.isfinite(v):
            raise ModelError(f"initial_state: {name} = {value!r} must be finite")
        y[names.index(name)] += v
    return y
