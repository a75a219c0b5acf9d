"""Road profiles: elevation against distance, for one strip or for a two-strip track.

:class:`Profile` is the elevation of one wheel track [m] against distance along it [m]; it knows
its length, spacing, RMS elevation and displacement power spectral density (PSD) in spatial
frequency [cycles/m] and exports itself to CSV; :func:`tractor_ride.plots.plot_profile` and
:func:`~tractor_ride.plots.plot_profile_psd` draw it (the road layer knows nothing of plotting,
which reads the road's ISO 8608 classes).

:class:`Track` is a :class:`Profile` whose elevation is the mean of a left and a right strip
(the input of the half, i.e. pitch-plane, model; see :func:`tractor_ride.road.wheel_inputs`),
and which keeps the two strips.

The public entry point is :mod:`tractor_ride.road`, which re-exports both classes.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import os

import numpy as np

from ..errors import RoadError

__all__ = ["Profile", "Track", "profile_psd"]

#: relative tolerance within which a profile's spacing counts as uniform [-]
UNIFORM_RTOL = 1e-6
#: Fewest points of a segment of a profile's PSD (Welch's method, :func:`profile_psd`).
_PSD_MIN_POINTS = 8


def _frozen_copy(values) -> np.ndarray:
    """A read-only float64 copy of ``values``; an array that is already read-only, float64 and
    owns its memory (as the file readers and :meth:`Track.from_strips` make them) is taken as
    it is, without a copy (a 10-million-point road is 80 MB a column)."""
    a = values if isinstance(values, np.ndarray) else None
    if a is None or a.dtype != np.float64 or a.flags.writeable or a.base is not None \
            or not a.flags.c_contiguous:
        a = np.array(values, dtype=float)
        a.setflags(write=False)
    return a


def _check_array(name, label, values, n=None):
    a = np.asarray(values, dtype=float)
    if a.ndim != 1 or (n is not None and a.shape != (n,)):
        raise RoadError(f"profile {name!r}: {label} must be a 1-D array of {n} values, "
                        f"got shape {a.shape}")
    return a


@dataclass(frozen=True, eq=False)
class Profile:
    """Road elevation against distance.

    Parameters
    ----------
    distance : array_like
        Strictly increasing distances along the track [m].
    elevation : array_like
        Elevation at those distances [m]. Between points a run follows the cubic spline through
        them (docs/model.md, D17); :meth:`elevation_at` and :meth:`resample` interpolate linearly.
    name : str
        A label for tables and figures.
    meta : dict
        Provenance: generator and its arguments, source file, units read, ... (not compared).

    Raises
    ------
    RoadError
        If the arrays differ in shape, hold fewer than 2 points or a non-finite value, or the
        distances do not increase strictly.
    """

    distance: np.ndarray
    elevation: np.ndarray
    name: str = "profile"
    meta: dict = field(default_factory=dict, compare=False)

    def __post_init__(self):
        x = _frozen_copy(self.distance)
        z = _frozen_copy(self.elevation)
        if x.ndim != 1 or z.ndim != 1 or x.shape != z.shape:
            raise RoadError(
                f"profile {self.name!r}: distance and elevation must be 1-D arrays of one "
                f"length, got shapes {x.shape} and {z.shape}"
            )
        if x.size < 2:
            raise RoadError(f"profile {self.name!r}: needs at least 2 points, got {x.size}")
        if not (np.all(np.isfinite(x)) and np.all(np.isfinite(z))):
            bad = int(np.flatnonzero(~(np.isfinite(x) & np.isfinite(z)))[0])
            raise RoadError(f"profile {self.name!r}: non-finite value at point {bad}")
        falls = x[1:] <= x[:-1]
        if np.any(falls):
            bad = int(np.flatnonzero(falls)[0]) + 1
            raise RoadError(
                f"profile {self.name!r}: distance must be strictly increasing; point {bad} "
                f"({x[bad]} m) does not exceed point {bad - 1} ({x[bad - 1]} m)"
            )
        object.__setattr__(self, "distance", x)
        object.__setattr__(self, "elevation", z)

    # -- geometry ------------------------------------------------------------------------
    @property
    def length(self) -> float:
        """Track length, last minus first distance [m]."""
        return float(self.distance[-1] - self.distance[0])

    @property
    def spacing(self) -> float:
        """Mean distance between points [m] (the spacing itself when it is uniform)."""
        return self.length / (self.distance.size - 1)

    @property
    def is_uniform(self) -> bool:
        """True when all point spacings equal :attr:`spacing` within 1e-6 relative."""
        d = np.diff(self.distance)
        return bool(np.all(np.abs(d - self.spacing) <= UNIFORM_RTOL * self.spacing))

    @property
    def rms(self) -> float:
        r"""RMS elevation about the mean [m].

        :math:`\sqrt{\overline{(z - \bar z)^2}}` over the points of the profile resampled to a
        uniform spacing (the points themselves when the spacing is uniform already).
        """
        z = self._uniform_elevation()
        return float(np.sqrt(np.mean((z - z.mean()) ** 2)))

    def elevation_at(self, s) -> np.ndarray:
        """Elevation [m] at distances ``s`` [m] from the start of the profile (linear)."""
        s = np.asarray(s, dtype=float)
        return np.interp(s + self.distance[0], self.distance, self.elevation)

    def _uniform_elevation(self) -> np.ndarray:
        if self.is_uniform:
            return np.asarray(self.elevation)
        return self.resample(self.spacing).elevation

    # -- transformations -----------------------------------------------------------------
    def _replace(self, distance, elevation, **meta):
        return Profile(distance, elevation, name=self.name, meta={**self.meta, **meta})

    def resample(self, dx: float) -> "Profile":
        """The profile at a uniform spacing by linear interpolation.

        Parameters
        ----------
        dx : float
            New spacing [m], > 0. The last point is at the largest multiple of ``dx`` not
            beyond the end. Linear interpolation does not low-pass the profile: when ``dx``
            is coarser than the measured spacing, wavelengths shorter than ``2 dx`` alias.

        Returns
        -------
        Profile
        """
        dx = float(dx)
        if not (np.isfinite(dx) and dx > 0):
            raise RoadError(f"profile {self.name!r}: resampling spacing dx = {dx!r} m must "
                            f"be a finite positive number")
        from .. import limits

        n = np.floor(self.length / dx * (1 + 1e-12)) + 1
        limits.check_budget(limits.array_bytes(n, 4), f"profile {self.name!r} resampled to "
                            f"dx = {dx:g} m ({n:.4g} points)", "a larger dx")
        n = int(n)
        if n < 2:
            raise RoadError(f"profile {self.name!r}: spacing dx = {dx} m exceeds the "
                            f"profile length {self.length} m")
        s = np.arange(n) * dx
        return self._replace(s + self.distance[0], self.elevation_at(s), resampled_dx=dx)

    def detrend(self, kind: str = "linear") -> "Profile":
        """The profile less its mean (``"mean"``) or least-squares line (``"linear"``) [m]."""
        z = np.asarray(self.elevation)
        if kind in ("mean", "constant"):
            z = z - z.mean()
        elif kind == "linear":
            coef = np.polyfit(self.distance - self.distance[0], z, 1)
            z = z - np.polyval(coef, self.distance - self.distance[0])
        else:
            raise RoadError(f"detrend = {kind!r}: expected 'mean' or 'linear'")
        return self._replace(self.distance, z, detrended=kind)

    # -- spectra, output -----------------------------------------------------------------
    def psd(self, segment_length: float | None = None, detrend: str = "linear"):
        """One-sided displacement PSD ``Gd(n)`` against spatial frequency ``n``.

        See :func:`profile_psd` for the estimator (Welch, Hann window).

        Returns
        -------
        n : numpy.ndarray
            Spatial frequency [cycles/m].
        gd : numpy.ndarray
            Displacement PSD [m^3] (= m^2 / (cycles/m)).
        """
        return profile_psd(self, segment_length=segment_length, detrend=detrend)

    def to_csv(self, path, unit: str = "m") -> None:
        """Write the profile as CSV that :func:`tractor_ride.road.load_profile` reads back.

        Parameters
        ----------
        path : str or path-like
        unit : str
            Length unit of the elevation column, ``"m"`` or ``"mm"`` (distance is in m).
            Values are written with 17 significant digits, so a round trip in ``"m"`` is exact.
        """
        write_table(path, self, {"elevation": np.asarray(self.elevation)}, unit)


@dataclass(frozen=True, eq=False)
class Track(Profile):
    """A two-strip track: left and right wheel-track elevations at common distances.

    Its :attr:`elevation` is the mean of the strips, ``(left + right) / 2`` [m]: the input of
    the pitch-plane (half) model, which cannot roll, so it sees the mean of the two wheel
    tracks (the heave part of the excitation; the roll part ``(left - right) / 2`` is lost).
    Build it with :meth:`from_strips`.

    Attributes
    ----------
    left, right : numpy.ndarray
        Elevation of the left and right strip [m].
    """

    left: np.ndarray = None
    right: np.ndarray = None

    def __post_init__(self):
        n = np.asarray(self.distance).shape[0] if np.ndim(self.distance) == 1 else None
        if self.left is None or self.right is None:
            raise RoadError(f"track {self.name!r}: needs left and right strips; build it "
                            f"with Track.from_strips(distance, left, right)")
        left = _check_array(self.name, "left strip", self.left, n)
        right = _check_array(self.name, "right strip", self.right, n)
        if not (np.all(np.isfinite(left)) and np.all(np.isfinite(right))):
            bad = int(np.flatnonzero(~(np.isfinite(left) & np.isfinite(right)))[0])
            raise RoadError(f"track {self.name!r}: non-finite strip value at point {bad}")
        z = np.asarray(self.elevation, dtype=float)
        if z.shape != left.shape:
            raise RoadError(f"track {self.name!r}: elevation must be the mean of the strips; "
                            f"build it with Track.from_strips(distance, left, right)")
        for i in range(0, z.size, 1 << 20):  # in blocks: no temporaries of the whole length
            sl = slice(i, i + (1 << 20))
            if not np.allclose(z[sl], 0.5 * (left[sl] + right[sl]), rtol=0, atol=1e-12):
                raise RoadError(f"track {self.name!r}: elevation must be the mean of the "
                                f"strips; build it with Track.from_strips(distance, left, right)")
        super().__post_init__()
        object.__setattr__(self, "left", _frozen_copy(left))
        object.__setattr__(self, "right", _frozen_copy(right))

    @classmethod
    def from_strips(cls, distance, left, right, name: str = "track", meta=None) -> "Track":
        """A track from its strips [m] at common distances [m]."""
        left = _frozen_copy(left)
        right = _frozen_copy(right)
        if left.shape != right.shape:
            raise RoadError(f"track {name!r}: left and right strips differ in shape, "
                            f"{left.shape} and {right.shape}")
        mean = left + right
        mean *= 0.5
        mean.setflags(write=False)
        return cls(distance, mean, name=name, meta=dict(meta or {}), left=left, right=right)

    def strip(self, which: str = "mean") -> Profile:
        """One strip as a plain :class:`Profile`: ``"left"``, ``"right"`` or ``"mean"``."""
        values = {"left": self.left, "right": self.right, "mean": self.elevation}
        if which not in values:
            raise RoadError(f"strip = {which!r}: expected 'left', 'right' or 'mean'")
        return Profile(self.distance, values[which], name=f"{self.name} ({which})",
                       meta={**self.meta, "strip": which})

    def _replace(self, distance, elevation, **meta):
        # transformations of a track act on the mean strip and return a plain profile
        return self.strip("mean")._replace(distance, elevation, **meta)

    def to_csv(self, path, unit: str = "m") -> None:
        """Write the track as CSV (distance, left, right) that
        :func:`tractor_ride.road.load_track` reads back; see :meth:`Profile.to_csv`."""
        write_table(path, self, {"left": self.left, "right": self.right}, unit)


def write_table(path, profile: Profile, columns: dict, unit: str = "m") -> None:
    """Write distance [m] and ``columns`` (name -> elevation [m]) in ``unit`` as CSV.

    Values carry 17 significant digits, so a round trip in metres is exact.
    """
    factor = {"m": 1.0, "mm": 1e3}.get(unit)
    if factor is None:
        raise RoadError(f"unit = {unit!r}: expected 'm' or 'mm'")
    header = ",".join(["distance [m]"] + [f"{k} [{unit}]" for k in columns])
    data = np.column_stack([profile.distance] + [np.asarray(v) * factor for v in columns.values()])
    comments = [f"# tractor-ride {type(profile).__name__.lower()}: {profile.name}"]
    for key in ("generator", "description", "method", "road_class", "gd_n0", "waviness", "seed",
                "track_width", "coherence", "source"):
        if key in profile.meta:
            comments.append(f"# {key} = {profile.meta[key]}")
    with open(os.fspath(path), "w", encoding="utf-8", newline="\n") as fh:
        fh.write("\n".join(comments) + "\n" + header + "\n")
        np.savetxt(fh, data, fmt="%.17g", delimiter=",")


def profile_psd(profile: Profile, segment_length: float | None = None,
                detrend: str = "linear"):
    """One-sided displacement PSD of a profile in spatial frequency (Welch's method).

    The profile (resampled to its mean spacing if not uniform) is cut into segments of
    ``segment_length`` overlapping by half, each detrended and Hann-windowed; the averaged
    periodograms are scaled so that the integral of ``Gd`` over ``n`` equals the elevation
    variance (the one-sided displacement PSD of ISO 8608).

    Parameters
    ----------
    profile : Profile
    segment_length : float, optional
        Segment length [m]; default half the profile length, at most 1000 m. The
        frequency resolution is ``1 / segment_length`` [cycles/m].
    detrend : str
        ``"linear"`` or ``"constant"``: what is removed from each segment.

    Returns
    -------
    n : numpy.ndarray
        Spatial frequency [cycles/m], from 0 to the Nyquist frequency ``1 / (2 dx)``.
    gd : numpy.ndarray
        Displacement PSD Gd(n) [m^3].
    """
    from scipy.signal import welch

    dx = profile.spacing
    z = profile._uniform_elevation()
    if z.size < _PSD_MIN_POINTS:
        raise RoadError(
            f"profile {profile.name!r} has {z.size} points ({profile.length:g} m at "
            f"{dx:g} m spacing): a PSD needs at least {_PSD_MIN_POINTS} points per segment; "
            f"give a longer or more finely sampled profile")
    default = segment_length is None
    if default:
        segment_length = min(profile.length / 2.0, 1000.0)
    nperseg = int(round(segment_length / dx))
    if not _PSD_MIN_POINTS <= nperseg <= z.size:
        what = (f"the default segment_length (half the profile, {segment_length:g} m)"
                if default else f"segment_length = {segment_length:g} m")
        raise RoadError(
            f"profile {profile.name!r}: {what} is {nperseg} points at {dx:g} m spacing; "
            f"allowed {_PSD_MIN_POINTS} to {z.size} points ({_PSD_MIN_POINTS * dx:g} m to "
            f"{z.size * dx:g} m)")
    n, gd = welch(z, fs=1.0 / dx, window="hann", nperseg=nperseg, noverlap=nperseg // 2,
                  detrend=detrend, scaling="density")
    return n, gd
