"""Plausibility of a road profile: a roughness or a slope that no road has.

:func:`check_plausible` applies the rules "road roughness" and "road slope" of
:data:`tractor_ride.plausibility.RULES` to a :class:`~tractor_ride.road.Profile` (each strip of a
:class:`~tractor_ride.road.Track`): its ISO 8608 roughness Gd(n0) fitted by
:func:`~tractor_ride.road.estimate_iso8608` must not exceed the upper limit of class H, and no
slope between two of its points may exceed :data:`~tractor_ride.plausibility.ROAD_SLOPE_MAX`.
A profile in mm read as metres fails both (its roughness is 10^6 and its slopes 10^3 times the
road's); the message says so when the profile scaled by 1/1000 would pass. The runs apply it
before any work (:func:`tractor_ride.simulate` and the studies), ``tractor-ride road inspect``
reports it.
"""

from __future__ import annotations

import weakref

import numpy as np

from ..errors import RoadError
from ..plausibility import ROAD_GD_MAX, ROAD_SLOPE_MAX
from .iso8608 import estimate_iso8608
from .profile import Profile, Track

__all__ = ["RoadFigures", "road_figures", "check_plausible"]

# figures of the profiles checked, kept as long as the profile lives (a study checks one road
# for every run)
_SEEN: "weakref.WeakKeyDictionary[Profile, RoadFigures]" = weakref.WeakKeyDictionary()


class RoadFigures:
    """The figures a plausibility check judges, of one strip.

    Attributes
    ----------
    name : str
        The profile's (and strip's) name.
    max_slope : float
        Largest ``|dz/dx|`` between neighbouring points [-].
    gd_n0 : float or None
        ISO 8608 roughness Gd(n0) fitted to the profile [m^3]; None when the profile is too short
        or too coarse for a fit (fewer than 3 one-third-octave bands).
    """

    __slots__ = ("name", "max_slope", "gd_n0")

    def __init__(self, name: str, max_slope: float, gd_n0: float | None):
        self.name, self.max_slope, self.gd_n0 = name, max_slope, gd_n0

    def problems(self, scale: float = 1.0) -> list[str]:
        """What is implausible of the strip with its elevations times ``scale`` [-]."""
        out = []
        if self.gd_n0 is not None and self.gd_n0 * scale ** 2 > ROAD_GD_MAX:
            out.append(f"its ISO 8608 roughness Gd(n0) = {self.gd_n0 * scale ** 2:.3g} m^3 is beyond "
                       f"class H and the class after it (at most {ROAD_GD_MAX:.3g} m^3)")
        if self.max_slope * scale > ROAD_SLOPE_MAX:
            out.append(f"its steepest slope {self.max_slope * scale:.3g} (rise over run) is beyond "
                       f"{ROAD_SLOPE_MAX:g}, which no tyre follows")
        return out


def _figures(profile: Profile, name: str) -> RoadFigures:
    x, z = np.asarray(profile.distance), np.asarray(profile.elevation)
    slope = float(np.max(np.abs(np.diff(z) / np.diff(x)))) if x.size > 1 else 0.0
    try:
        gd = float(estimate_iso8608(profile).gd_n0) if profile.length > 0 else None
    except RoadError:
        gd = None
    return RoadFigures(name, slope, gd)


def road_figures(road: Profile) -> list[RoadFigures]:
    """The figures of each strip of a road: the two strips of a Track, else the profile.

    Parameters
    ----------
    road : Profile or Track

    Returns
    -------
    list of RoadFigures
    """
    cached = _SEEN.get(road)
    if cached is not None:
        return cached
    if isinstance(road, Track):
        out = [_figures(road.strip(side), f"{road.name!r} ({side} strip)") for side in ("left", "right")]
    else:
        out = [_figures(road, repr(road.name))]
    _SEEN[road] = out
    return out


def check_plausible(road: Profile) -> None:
    """Refuse a road whose roughness or slope is beyond any road.

    Parameters
    ----------
    road : Profile or Track
        Elevation [m] against distance [m].

    Raises
    ------
    RoadError
        Naming the strip and the figure beyond its limit, and asking whether the unit was mm
        when the profile scaled by 1/1000 would pass.
    """
    for fig in road_figures(road):
        problems = fig.problems()
        if not problems:
            continue
        hint = ""
        if not fig.problems(1e-3):
            hint = ("; is the unit mm? (a file's elevation column takes the unit of its header, "
                    "e.g. 'elevation [mm]'; a Profile takes metres)")
        raise RoadError(f"road {fig.name}: {' and '.join(problems)}: no road is like this{hint}")
