"""Parameter fragments: identified values as dotted parameter names and their TOML text.

:data:`TARGETS` maps an identification target (``"seat"``, ``"tyre_front"``, ...) to its keys
in the parameter set; :func:`params_toml` merges fragments into TOML that
:func:`tractor_ride.load_params` reads as overrides.
"""

from __future__ import annotations

import math
from typing import Mapping

from ..errors import ParameterError

__all__ = ["TARGETS", "TYRE_TARGETS", "params_toml", "check_target"]

#: Identification targets -> (TOML section, stiffness key, damping key) of the parameter set.
TARGETS: dict[str, tuple[str, str, str]] = {
    "tyre_front": ("tyre_front", "stiffness", "damping"),
    "tyre_rear": ("tyre_rear", "stiffness", "damping"),
    "seat": ("seat", "stiffness", "damping"),
    "cabin.front_mount": ("cabin", "front_mount_stiffness", "front_mount_damping"),
    "cabin.rear_mount": ("cabin", "rear_mount_stiffness", "rear_mount_damping"),
}

#: Longitudinal tyre targets -> TOML section.
TYRE_TARGETS = ("tyre_front", "tyre_rear")


def check_target(target, longitudinal: bool = False):
    """A target given to an identification, checked before the record is read or fitted.

    Parameters
    ----------
    target : str or None
        None (no default target), one of :data:`TARGETS` or, for the longitudinal tyre test,
        of :data:`TYRE_TARGETS`.
    longitudinal : bool
        Whether the test is the longitudinal tyre test.

    Returns
    -------
    str or None

    Raises
    ------
    ParameterError
        For any other target, naming the allowed ones.
    """
    allowed = TYRE_TARGETS if longitudinal else tuple(TARGETS)
    if target is None or (isinstance(target, str) and target in allowed):
        return target
    what = "the longitudinal tyre parameters belong to one of" if longitudinal else \
        "not a known target; allowed"
    raise ParameterError(f"target {target!r}: {what} {', '.join(map(repr, allowed))}")




def _nest(values: Mapping[str, float]) -> dict:
    """``{"a.b": 1.0}`` -> ``{"a": {"b": 1.0}}``."""
    out: dict = {}
    for dotted, v in values.items():
        parts = dotted.split(".")
        if len(parts) < 2 or not all(parts):
            raise ParameterError(
                f"parameter name {dotted!r}: expected a dotted name such as 'seat.stiffness'")
        node = out
        for p in parts[:-1]:
            node = node.setdefault(p, {})
            if not isinstance(node, dict):
                raise ParameterError(f"parameter name {dotted!r} clashes with another name")
        node[parts[-1]] = float(v)
    return out


def stiffness_damping_params(k: float, c: float, prefix: str | None, stiffness_key: str | None,
                             damping_key: str | None) -> dict:
    """Nested parameter fragment ``{section: {stiffness_key: k, damping_key: c}}``.

    Parameters
    ----------
    k, c : float
        Stiffness [N/m] and damping [N s/m]; both must be finite and positive.
    prefix : str or None
        One of :data:`TARGETS`.
    stiffness_key, damping_key : str or None
        Full dotted names instead (for example ``"cabin.front_mount_stiffness"``); they take
        precedence over ``prefix``.

    Returns
    -------
    dict
        For example ``{"seat": {"stiffness": k, "damping": c}}``.
    """
    if stiffness_key is None or damping_key is None:
        if prefix is None:
            raise ParameterError(
                "name the target of the identified parameters: prefix/target one of "
                f"{', '.join(repr(t) for t in TARGETS)}, or stiffness_key and damping_key")
        if prefix not in TARGETS:
            raise ParameterError(
                f"target {prefix!r}: not a known target; allowed "
                f"{', '.join(repr(t) for t in TARGETS)}, or give stiffness_key and "
                f"damping_key as dotted parameter names")
        sec, ks, kd = TARGETS[prefix]
        stiffness_key = stiffness_key or f"{sec}.{ks}"
        damping_key = damping_key or f"{sec}.{kd}"
    for key, v, what, unit in ((stiffness_key, k, "stiffness", "N/m"),
                               (damping_key, c, "damping", "N s/m")):
        if not (math.isfinite(v) and v > 0):
            raise ParameterError(
                f"{key} = {v!r} {unit}: the identified {what} is not a finite positive value; "
                f"the record does not determine it, it cannot be used as a parameter")
    return _nest({stiffness_key: k, damping_key: c})


def _merge(into: dict, frag: Mapping, path: str = "") -> None:
    for key, v in frag.items():
        here = f"{path}.{key}" if path else key
        if isinstance(v, Mapping):
            node = into.setdefault(key, {})
            if not isinstance(node, dict):
                raise ParameterError(f"parameter {here!r} given both as a value and a table")
            _merge(node, v, here)
        else:
            if key in into:
                raise ParameterError(f"parameter {here!r} given twice when merging fragments")
            into[key] = float(v)


def params_toml(*fragments) -> str:
    """TOML text of one or more parameter fragments, merged.

    Parameters
    ----------
    *fragments : dict or result
        Nested dicts as returned by ``to_params`` (or results, whose ``to_params()`` is used
        with their preset target). A parameter given twice is an error.

    Returns
    -------
    str
        TOML text (written with ``tomli_w``) that ``tractor_ride.load_params`` reads as
        overrides of the default parameter set; values in SI units.
    """
    import tomli_w

    merged: dict = {}
    for frag in fragments:
        if hasattr(frag, "to_params"):
            frag = frag.to_params()
        _merge(merged, frag)
    return tomli_w.dumps(merged)


