"""Wheel inputs: the road elevation under the front and rear wheels at uniform times.

:func:`wheel_inputs` turns a :class:`~tractor_ride.road.Profile` (or one strip, or the mean of
a :class:`~tractor_ride.road.Track`) and a forward speed into the front- and rear-wheel
elevation time histories the model is driven with (paper eq. 1: the rear input is the front
input delayed by the wheelbase over the speed), interpolated by the cubic spline of
docs/model.md D17 and optionally averaged over the tyre contact length.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import RoadError
from .profile import Profile, Track

__all__ = ["WheelInputs", "TwoTrackWheelInputs", "wheel_inputs", "LEAD_IN", "LEAD_OUT", "MAX_INPUT_STEP"]

#: Default flat distance before the profile [m].
LEAD_IN = 2.0
#: Default flat distance after the profile [m].
LEAD_OUT = 2.0
#: Largest sample spacing of the default wheel inputs [s].
MAX_INPUT_STEP = 2e-3


@dataclass(frozen=True, eq=False)
class WheelInputs:
    """Road elevation under the front and rear wheels at uniform times.

    Attributes
    ----------
    dt : float
        Sample spacing [s]; sample k is at time ``k * dt``.
    front, rear : numpy.ndarray
        Road elevation under the front and rear wheel [m], relative to the start of the road.
        They cover at least ``[0, duration + 2 dt]``.
    duration : float
        Run duration [s].
    speed : float
        Forward speed [m/s].
    delay : float
        Rear-wheel delay ``wheelbase / speed`` [s] (paper eq. 1).
    meta : dict
        Profile name and source, lead-in and lead-out [m], contact length [m], strip.
    """

    dt: float
    front: np.ndarray
    rear: np.ndarray
    duration: float
    speed: float
    delay: float = float("nan")
    meta: dict = field(default_factory=dict, compare=False)

    @property
    def time(self) -> np.ndarray:
        """Sample times ``k * dt`` [s]."""
        return np.arange(self.front.size) * self.dt


@dataclass(frozen=True, eq=False)
class TwoTrackWheelInputs:
    """Road elevation under each of the four wheels at uniform times (the spatial model's input).

    Attributes
    ----------
    dt : float
        Sample spacing [s]; sample k is at time ``k * dt``.
    front_left, front_right, rear_left, rear_right : numpy.ndarray
        Road elevation under each wheel [m], relative to the start of the road (the left and
        right strips of a :class:`~tractor_ride.road.Track`; a single profile under both sides).
        They cover at least ``[0, duration + 2 dt]``.
    duration : float
        Run duration [s].
    speed : float
        Forward speed [m/s].
    delay : float
        Rear-wheel delay ``wheelbase / speed`` [s] (paper eq. 1), the same on both sides.
    meta : dict
        As :class:`WheelInputs`, with ``strip = "both"``.
    """

    dt: float
    front_left: np.ndarray
    front_right: np.ndarray
    rear_left: np.ndarray
    rear_right: np.ndarray
    duration: float
    speed: float
    delay: float = float("nan")
    meta: dict = field(default_factory=dict, compare=False)

    @property
    def time(self) -> np.ndarray:
        """Sample times ``k * dt`` [s]."""
        return np.arange(self.front_left.size) * self.dt

    @property
    def front(self) -> np.ndarray:
        """Mean of the front wheels' elevations [m] (the planar model's front input)."""
        return 0.5 * (self.front_left + self.front_right)

    @property
    def rear(self) -> np.ndarray:
        """Mean of the rear wheels' elevations [m] (the planar model's rear input)."""
        return 0.5 * (self.rear_left + self.rear_right)


def _positive(label, value, allow_zero=False):
    try:
        v = float(value) if not isinstance(value, (bool, str)) else float("nan")
    except (TypeError, ValueError):
        v = float("nan")
    if not np.isfinite(v) or v < 0 or (v == 0 and not allow_zero):
        raise RoadError(f"{label} = {value!r}: must be a finite "
                        f"{'non-negative' if allow_zero else 'positive'} number")
    return v


def _road_function(x, z, contact_length, interpolation="spline"):
    """Road elevation [m] at positions s [m] between the points (x, z), flat beyond the ends.

    ``"spline"``: the cubic spline through the points with zero slope at both ends, twice
    continuously differentiable, joining the flat lead-in and lead-out with a continuous slope;
    ``"linear"``: straight lines between the points. With a contact length c the moving average
    ``(1/c) int_{s-c/2}^{s+c/2} z(u) du`` of that road, evaluated exactly from its
    antiderivative.
    """
    if interpolation == "spline":
        # the clamped spline of the core (ride_core::profile_spline; the same spline as
        # scipy's CubicSpline(x, z, bc_type="clamped") to rounding, tests/test_road.py), which
        # spares a run the import of scipy.interpolate (about 1 s in a fresh process)
        from .. import _core

        xa, za = np.ascontiguousarray(x, dtype=float), np.ascontiguousarray(z, dtype=float)

        def spline(s, integral=False):
            return _core.profile_spline(xa, za, np.ascontiguousarray(s, dtype=float), integral)

        if contact_length is None:
            return spline

        def inside(s):
            return spline(s, True)
    else:
        if contact_length is None:
            return lambda s: np.interp(s, x, z)
        slope = np.diff(z) / np.diff(x)
        cum = np.concatenate(([0.0], np.cumsum(0.5 * (z[1:] + z[:-1]) * np.diff(x))))

        def inside(s):
            i = np.clip(np.searchsorted(x, s, side="right") - 1, 0, x.size - 2)
            u = np.clip(s, x[0], x[-1]) - x[i]
            return cum[i] + z[i] * u + 0.5 * slope[i] * u * u

    def antiderivative(s):
        return inside(s) + z[0] * np.minimum(s - x[0], 0.0) + z[-1] * np.maximum(s - x[-1], 0.0)

    half = 0.5 * contact_length
    return lambda s: (antiderivative(s + half) - antiderivative(s - half)) / contact_length


def wheel_inputs(profile: Profile, speed: float, wheelbase: float, *, duration=None,
                 lead_in: float = LEAD_IN, lead_out: float = LEAD_OUT, dt=None,
                 contact_length=None, strip: str = "mean",
                 interpolation: str = "spline") -> WheelInputs | TwoTrackWheelInputs:
    r"""Front and rear wheel elevations for a run over ``profile`` at ``speed``.

    The front wheel is at distance :math:`s_f(t) = v t - l_{in}` from the start of the profile
    and the rear wheel at :math:`s_r = s_f - l`, so the rear input is the front input delayed
    by :math:`\tau = l / v` (paper eq. 1, :math:`q_f(t) = q_r(t + \tau)`). Before the profile
    the road is flat at its first elevation (lead-in), after it flat at its last (lead-out);
    all elevations are relative to the first, so at ``t = 0`` both wheels stand on flat road
    at 0 and the run starts in the static equilibrium. Between points the road is the cubic
    spline through them (``interpolation``).

    Parameters
    ----------
    profile : Profile or Track
        For a :class:`Track` the pitch-plane model is driven by the mean of the two strips
        (``strip="mean"``): it has no roll, so it responds to the heave part of the two
        wheel tracks only. ``"left"`` or ``"right"`` drive it with one strip; ``"both"``
        gives each strip under its own wheels (:class:`TwoTrackWheelInputs`, the spatial
        model's input; a single :class:`Profile` then lies under both sides).
    speed : float or str
        Forward speed v [m/s] (or text such as ``"7 km/h"``), within
        :data:`tractor_ride.limits.SPEED_RANGE`.
    wheelbase : float
        Distance l between the axles [m], >= 0.
    duration : float or str, optional
        Run duration [s]; default ``(l_in + L + l + l_out) / v``, until the rear wheel has
        run ``lead_out`` beyond the end of the profile of length L.
    lead_in, lead_out : float
        Flat distance before and after the profile [m]. ``lead_in`` must be at least half the
        contact length.
    dt : float, optional
        Sample spacing [s]; default the profile's mean spacing over the speed, at most 2 ms.
    contact_length : float, optional
        Tyre contact-patch length c [m]. When given, the road under each wheel is the moving
        average of the elevation over c centred on the wheel (a fixed-footprint enveloping
        model: it removes wavelengths of the order of the footprint, a zero of its transfer
        function ``sin(pi n c) / (pi n c)`` at n = 1/c cycles/m); default none (point contact).
    strip : str
        ``"mean"``, ``"left"`` or ``"right"`` (a :class:`Track` only), or ``"both"``.
    interpolation : {"spline", "linear"}
        The road between the profile points. ``"spline"`` (default): the cubic spline through
        them with zero slope at the ends, so that the elevation, its slope and its curvature
        are continuous; the tyre damping force then has no jumps. ``"linear"``: straight
        lines, whose kinks at every point make the wheel velocity jump (the integrator has to
        resolve each, and they add content above the profile's sampling wavenumber);
        docs/model.md, D17.

    Returns
    -------
    WheelInputs or TwoTrackWheelInputs
        Samples at ``k * dt`` for k = 0 ... ceil(duration/dt) + 2; per wheel for
        ``strip="both"``.

    Raises
    ------
    RoadError
        On a negative length, a lead-in shorter than half the contact length, or a duration
        for which the front wheel would run past the end of the lead-out (the profile is
        shorter than the run needs).
    ParameterError
        On a speed or duration out of its range.
    """
    from .. import limits

    v = limits.speed(speed)
    wb = _positive("wheelbase [m]", wheelbase, allow_zero=True)
    l_in = _positive("lead_in [m]", lead_in, allow_zero=True)
    l_out = _positive("lead_out [m]", lead_out, allow_zero=True)
    c = None if contact_length is None else _positive("contact_length [m]", contact_length)
    if interpolation not in ("spline", "linear"):
        raise RoadError(f"interpolation = {interpolation!r}: allowed 'spline', 'linear'")
    if strip not in ("mean", "left", "right", "both"):
        raise RoadError(f"strip = {strip!r}: allowed 'mean', 'left', 'right', 'both'")
    strips = None
    if isinstance(profile, Track):
        if strip == "both":
            strips = (profile.strip("left"), profile.strip("right"))
        elif strip != "mean":
            profile = profile.strip(strip)
    elif strip in ("left", "right"):
        raise RoadError(f"strip = {strip!r}: profile {profile.name!r} has one strip; "
                        f"'left' and 'right' need a Track")
    if c is not None and l_in < 0.5 * c:
        raise RoadError(f"lead_in = {l_in} m is shorter than half the contact length "
                        f"{c} m; the run would not start on flat road")
    length = profile.length
    available = l_in + length + wb + l_out  # front-wheel travel until the end of the lead-out
    if duration is None:
        duration = available / v
    duration = limits.duration(duration)
    if v * duration > available * (1 + 1e-12):
        src = profile.meta.get("source")
        raise RoadError(
            f"profile {profile.name!r}{f' ({src})' if src else ''} is shorter than the run "
            f"needs: {duration:g} s at {v:g} m/s is {v * duration:g} m of travel, but lead-in "
            f"{l_in:g} m + profile {length:g} m + wheelbase {wb:g} m + lead-out {l_out:g} m "
            f"= {available:g} m; give a duration of at most {available / v:.4g} s or a longer "
            f"road{' (or a longer lead_out)' if l_out != LEAD_OUT else ''}"
        )  # lead_out named only to a caller who chose one: the runs and the CLI have none
    if dt is None:
        dt = min(profile.spacing / v, MAX_INPUT_STEP)
    dt = _positive("dt [s]", dt)
    t = np.arange(int(np.ceil(duration / dt * (1 - 1e-12))) + 3) * dt
    s_front = v * t - l_in
    meta = {"profile": profile.name, "source": profile.meta.get("source"), "lead_in": l_in,
            "lead_out": l_out, "wheelbase": wb, "contact_length": c, "strip": strip,
            "interpolation": interpolation}

    def under_wheels(p):
        # every strip relative to its own first elevation, so that all wheels start on flat
        # road at 0 (the run starts in the static equilibrium; the spline and the moving
        # average are linear in the elevations, so the mean of the strips' inputs is the
        # input of the mean strip)
        x = np.asarray(p.distance) - p.distance[0]
        z = np.asarray(p.elevation) - p.elevation[0]
        road = _road_function(x, z, c, interpolation)
        return road(s_front), road(s_front - wb)

    if strip != "both":
        front, rear = under_wheels(profile)
        return WheelInputs(dt=float(dt), front=front, rear=rear, duration=float(duration),
                           speed=v, delay=wb / v, meta=meta)
    left, right = strips if strips is not None else (profile, profile)
    (fl, rl), (fr, rr) = under_wheels(left), under_wheels(right)
    return TwoTrackWheelInputs(dt=float(dt), front_left=fl, front_right=fr, rear_left=rl,
                               rear_right=rr, duration=float(duration), speed=v,
                               delay=wb / v, meta=meta)
