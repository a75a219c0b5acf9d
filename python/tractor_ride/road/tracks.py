"""The built-in stand-in test tracks and a flat road.

:data:`TRACKS` describes each stand-in (a seeded synthetic two-strip track of documented
roughness and length, shipped as a CSV in ``data/tracks``); :func:`track` reads one,
:func:`synthetic_track` regenerates it from its seeds, :func:`flat` is a flat road. Measured
tracks are read by :func:`tractor_ride.road.load_track` (:mod:`tractor_ride.road.files`).

The spatial-frequency band of a stand-in is an input as it is of
:func:`~tractor_ride.road.iso8608`: ``track(name, n_max=...)`` regenerates the track from its
seeds with that band (the harmonic method draws one phase per harmonic in ascending order, so
a wider band keeps every wave of the narrower one and adds shorter ones). The physical limit of
the band is the tyre's enveloping: a tyre rides over a wave shorter than its contact patch,
roughly a moving average over the contact length ``L`` whose response vanishes at ``1 / L``
(:func:`contact_length`, :func:`enveloping_cutoff`; about 0.36 m and 2.8 cycles/m for the CF700
front tyre at its static load, 0.63 m and 1.6 cycles/m for the rear). The default band,
0.011-2.83 cycles/m, is ISO 8608's.
"""

from __future__ import annotations

import math
import os

import numpy as np

from ..errors import RoadError
from .files import load_track
from .iso8608 import iso8608
from .profile import Profile, Track

__all__ = ["TRACKS", "TRACK_DIR", "ISO_BAND", "track", "synthetic_track", "flat",
           "contact_length", "enveloping_cutoff"]

#: ISO 8608's spatial-frequency band [cycles/m], the band of the shipped stand-in files.
ISO_BAND = (0.011, 2.83)

TRACK_DIR = os.path.join(os.path.dirname(os.path.dirname(__file__)), "data", "tracks")

#: Built-in stand-in tracks. Each is a two-strip track whose mean strip (the half model's
#: input) is an ISO 8608 harmonic profile ``mean`` and whose half-difference
#: ``(left - right) / 2`` (the roll input) is an independent one ``roll``; so
#: ``left = mean + roll`` and ``right = mean - roll``, each strip with Gd(n0) the sum of the two.
#: All at dx = 0.05 m, w = 2, band 0.011-2.83 cycles/m (as far as the length allows). The
#: class names the generating Gd(n0); the ISO 8608 fit of one realisation scatters about it,
#: widely for 35 m (only wavelengths below about 2 m are fitted; the fit of this seed says F).
TRACKS = {
    "synthetic-100m": {
        "description": "100 m two-strip track; mean strip ISO 8608 class D "
                       "(Gd(n0) = 1024e-6 m^3, seed 1), half-difference class C "
                       "(256e-6 m^3, seed 2)",
        "file": "synthetic-100m.csv", "length": 100.0,
        "mean": {"road_class": "D", "seed": 1}, "roll": {"road_class": "C", "seed": 2},
    },
    "synthetic-35m": {
        "description": "35 m two-strip rough track; mean strip ISO 8608 class E "
                       "(Gd(n0) = 4096e-6 m^3, seed 3), half-difference class D "
                       "(1024e-6 m^3, seed 4)",
        "file": "synthetic-35m.csv", "length": 35.0,
        "mean": {"road_class": "E", "seed": 3}, "roll": {"road_class": "D", "seed": 4},
    },
}



def _load_specs() -> None:
    """Tracks described by a spec file ``data/tracks/<name>.json`` beside their CSV (written by
    the calibration, ``tractor_ride.studies.reproduce.calibrate.write_track``)."""
    import glob
    import json

    for path in sorted(glob.glob(os.path.join(TRACK_DIR, "*.json"))):
        with open(path, encoding="utf-8") as fh:
            spec = json.load(fh)
        spec["band"] = tuple(spec.get("band", ISO_BAND))
        TRACKS.setdefault(os.path.splitext(os.path.basename(path))[0], spec)


_load_specs()


def _track_spec(name):
    if name not in TRACKS:
        import difflib

        close = difflib.get_close_matches(str(name), list(TRACKS), n=1, cutoff=0.6)
        hint = f"did you mean {close[0]!r}? " if close else ""
        raise RoadError(f"track {name!r} is not built in; {hint}available: {', '.join(TRACKS)} "
                        f"(read your own ordinates with load_track or load_file)")
    return TRACKS[name]


def named_road(road):
    """A road given by the name of a built-in track (:data:`TRACKS`) as that track; any
    other value unchanged (the runs check it).

    Parameters
    ----------
    road : str, Profile, Track or WheelInputs
        ``"synthetic-100m"`` and the other names of :data:`TRACKS`, or a road object.

    Returns
    -------
    Profile, Track or WheelInputs

    Raises
    ------
    RoadError
        For text that is not the name of a built-in track, naming the built-in ones.
    """
    from ..units import scalar

    road = scalar(road)
    return track(road.strip()) if isinstance(road, str) else road


def synthetic_track(name: str, *, n_min: float | None = None, n_max: float | None = None,
                    gd_n0: float | None = None, waviness: float | None = None,
                    seed: int | None = None) -> Track:
    """Generate the built-in stand-in track ``name`` of :data:`TRACKS` from its seeds.

    :func:`track` reads the same track from the CSV shipped in ``data/tracks`` (written by
    ``data/tracks/make_tracks.py`` with this function), which is bit-identical on every
    machine; this function reproduces it to rounding.

    Parameters
    ----------
    name : str
        A track of :data:`TRACKS`.
    n_min, n_max : float, optional
        Spatial-frequency band of both strips [cycles/m] (default the track's own, ISO 8608's
        0.011-2.83 for the stand-ins; ``n_max`` at most 10 at the 0.05 m spacing).
    gd_n0, waviness, seed : optional
        The mean strip's roughness Gd(n0) [m^3], waviness [-] and seed in place of the track's
        (the half model sees the mean strip only; the roll strip keeps its own).

    Returns
    -------
    Track
    """
    spec = _track_spec(name)
    lo, hi = spec.get("band", ISO_BAND)
    band = {"n_min": lo if n_min is None else float(n_min),
            "n_max": hi if n_max is None else float(n_max)}
    common = dict(length=spec["length"], dx=0.05, method="harmonic", **band)
    mean_spec = dict(spec["mean"])
    if gd_n0 is not None:
        mean_spec.pop("road_class", None)
        mean_spec["gd_n0"] = float(gd_n0)
    if waviness is not None:
        mean_spec["waviness"] = float(waviness)
    if seed is not None:
        mean_spec["seed"] = int(seed)
    mean = iso8608(**common, **mean_spec)
    roll = iso8608(**common, **spec["roll"])
    z, d = np.asarray(mean.elevation), np.asarray(roll.elevation)
    changed = {k: v for k, v in (("gd_n0", gd_n0), ("waviness", waviness), ("seed", seed))
               if v is not None}
    label = name if not changed and (lo, hi) == (band["n_min"], band["n_max"]) else \
        f"{name} ({', '.join(f'{k}={v:g}' for k, v in {**changed, **band}.items())})"
    meta = {"generator": "synthetic_track", "description": spec["description"],
            "mean": mean.meta, "roll": roll.meta, "band": (band["n_min"], band["n_max"])}
    if spec.get("provenance"):
        meta["source"] = spec["provenance"]
    return Track.from_strips(mean.distance, z + d, z - d, name=label, meta=meta)


def track(name: str = "synthetic-100m", *, n_min: float | None = None,
          n_max: float | None = None) -> Track:
    """A built-in stand-in test track (see :data:`TRACKS`), read from ``data/tracks``.

    Parameters
    ----------
    name : str
        ``"synthetic-100m"`` (100 m, mean strip ISO 8608 class D), ``"synthetic-35m"``
        (35 m, mean strip class E) or ``"synthetic-100m-table2-fit"`` (the road fitted to the
        paper's Table 2, with its provenance; docs/validation.md).
    n_min, n_max : float, optional
        Spatial-frequency band [cycles/m]. Default (None) the track's own band, read from the
        shipped file; another band regenerates the track from its seeds
        (:func:`synthetic_track`), keeping its longer waves. The physical upper limit is the
        tyre's enveloping, about ``1 / contact length`` (:func:`enveloping_cutoff`).

    Returns
    -------
    Track
    """
    spec = _track_spec(name)
    lo, hi = spec.get("band", ISO_BAND)
    if (n_min is not None and float(n_min) != lo) or (n_max is not None and float(n_max) != hi):
        return synthetic_track(name, n_min=n_min, n_max=n_max)
    t = load_track(os.path.join(TRACK_DIR, spec["file"]), name=name)
    meta = {**t.meta, "description": spec["description"], "band": (lo, hi)}
    if spec.get("provenance"):
        meta["provenance"] = spec["provenance"]
    return Track.from_strips(t.distance, t.left, t.right, name=name, meta=meta)


def contact_length(radius: float, deflection: float) -> float:
    """Length of a tyre's contact patch [m]: the chord ``2 sqrt(2 r delta - delta^2)`` of a
    wheel of radius ``r`` [m] pressed ``delta`` [m] into a flat road."""
    r, dlt = float(radius), float(deflection)
    if not (r > 0 and 0 <= dlt < r):
        raise RoadError(f"contact_length: radius = {radius!r} m and deflection = "
                        f"{deflection!r} m need 0 <= deflection < radius")
    return 2.0 * math.sqrt(2.0 * r * dlt - dlt * dlt)


def enveloping_cutoff(radius: float, static_load: float, stiffness: float) -> float:
    """Spatial frequency [cycles/m] above which a tyre envelops the road: ``1 / L``, with L the
    :func:`contact_length` at the static deflection ``load / stiffness`` [N, N/m]; a moving
    average over L, which the enveloping resembles, has its first zero there."""
    return 1.0 / contact_length(radius, float(static_load) / float(stiffness))


def flat(length: float = 100.0) -> Profile:
    """A flat road of the given length [m]."""
    return Profile(np.array([0.0, float(length)]), np.zeros(2), name="flat")
