"""Quantities with units: text such as ``"1348 mm"``, ``"6 MPa"`` or ``"0.5 L"`` to SI values.

Each parameter has a *dimension* (``"length"``, ``"pressure"``, ...). A value is either a bare
number, taken as already in the SI unit of that dimension, or a string ``"<number> <unit>"``
whose unit must belong to the dimension. For the ``"area"`` dimension a length unit is read as
the diameter of a circular orifice or bore, ``A = pi d^2 / 4``; a negative diameter is refused
(its square would hide the sign). Ranges are checked by the callers
(:mod:`tractor_ride.params`, :mod:`tractor_ride.limits`).
"""

from __future__ import annotations

import math
import numbers
import re
from typing import Union

from .errors import UnitError

__all__ = ["DIMENSIONS", "SI_UNIT", "to_si", "parse_quantity", "format_quantity"]

Number = Union[int, float]

# factor to SI for every accepted spelling, per dimension
DIMENSIONS: dict[str, dict[str, float]] = {
    "dimensionless": {"": 1.0, "1": 1.0, "-": 1.0, "%": 0.01},
    "length": {"m": 1.0, "mm": 1e-3, "cm": 1e-2, "km": 1e3, "um": 1e-6},
    "area": {"m2": 1.0, "mm2": 1e-6, "cm2": 1e-4},
    "volume": {"m3": 1.0, "L": 1e-3, "l": 1e-3, "mL": 1e-6, "ml": 1e-6, "cm3": 1e-6,
               "dm3": 1e-3},
    "pressure": {"Pa": 1.0, "kPa": 1e3, "MPa": 1e6, "GPa": 1e9, "bar": 1e5},
    "mass": {"kg": 1.0, "g": 1e-3, "t": 1e3},
    "force": {"N": 1.0, "kN": 1e3},
    "stiffness": {"N/m": 1.0, "kN/m": 1e3, "N/mm": 1e3, "kN/mm": 1e6, "MN/m": 1e6},
    "damping": {"Ns/m": 1.0, "N*s/m": 1.0, "kNs/m": 1e3, "kN*s/m": 1e3},
    "inertia": {"kgm2": 1.0, "kg*m2": 1.0},
    "angle": {"rad": 1.0, "deg": math.pi / 180.0, "mrad": 1e-3},
    "velocity": {"m/s": 1.0, "mm/s": 1e-3, "km/h": 1.0 / 3.6, "cm/s": 1e-2},
    "acceleration": {"m/s2": 1.0, "mm/s2": 1e-3, "cm/s2": 1e-2},
    "time": {"s": 1.0, "ms": 1e-3, "min": 60.0, "h": 3600.0},
    "frequency": {"Hz": 1.0, "kHz": 1e3, "1/s": 1.0},
    "density": {"kg/m3": 1.0, "g/cm3": 1e3, "kg/l": 1e3, "kg/L": 1e3},
    "kinematic_viscosity": {"m2/s": 1.0, "mm2/s": 1e-6, "cSt": 1e-6},
    "flow": {"m3/s": 1.0, "L/min": 1e-3 / 60.0, "l/min": 1e-3 / 60.0, "L/s": 1e-3, "l/s": 1e-3},
}

SI_UNIT: dict[str, str] = {
    "dimensionless": "1", "length": "m", "area": "m^2", "volume": "m^3", "pressure": "Pa",
    "mass": "kg", "force": "N", "stiffness": "N/m", "damping": "N s/m", "inertia": "kg m^2",
    "angle": "rad", "velocity": "m/s", "acceleration": "m/s^2", "time": "s", "frequency": "Hz",
    "density": "kg/m^3", "kinematic_viscosity": "m^2/s", "flow": "m^3/s",
}

_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_QUANTITY = re.compile(rf"^\s*({_NUMBER})\s*(?:[x×]\s*10\^?({_NUMBER}))?\s*(.*?)\s*$")


def _normalise_unit(unit: str) -> str:
    """Fold the spellings of a unit: ``"N·s/m"``, ``"N s/m"`` -> ``"Ns/m"``; ``"m^2"`` -> ``"m2"``."""
    u = unit.strip()
    for a, b in (("²", "2"), ("³", "3"), ("^", ""), ("·", "*"), ("µ", "u"), ("μ", "u")):
        u = u.replace(a, b)
    u = re.sub(r"\s*\*\s*", "*", u)
    u = re.sub(r"\s*/\s*", "/", u)
    u = re.sub(r"\s+", "", u)
    return u


def _lookup(dimension: str, unit: str) -> float | None:
    """SI factor of ``unit`` within ``dimension``, or None when it is not one of its units."""
    u = _normalise_unit(unit).replace("*", "")
    for key, factor in DIMENSIONS[dimension].items():
        if u == key.replace("*", ""):
            return factor
    return None


def parse_quantity(text: str, dimension: str, name: str = "value") -> float:
    """Read ``"<number> <unit>"`` as an SI value of the given dimension.

    Parameters
    ----------
    text : str
        The quantity, for example ``"1348 mm"``, ``"6 MPa"``, ``"4.52e-6 m^2"``, ``"2.4 mm"``.
    dimension : str
        One of :data:`DIMENSIONS`. For ``"area"`` a length unit means a circular diameter.
    name : str
        Parameter name used in error messages.

    Returns
    -------
    float
        The value in the SI unit of the dimension (see :data:`SI_UNIT`).

    Raises
    ------
    UnitError
        If the text is not a number with a unit of that dimension.
    """
    if dimension not in DIMENSIONS:
        raise UnitError(f"{name}: unknown dimension {dimension!r}")
    m = _QUANTITY.match(text)
    if not m:
        raise UnitError(
            f"{name} = {text!r}: not a number with a unit; expected for example "
            f"'1.5 {SI_UNIT[dimension]}'"
        )
    value = float(m.group(1))
    if m.group(2) is not None:
        value *= 10.0 ** float(m.group(2))
    unit = m.group(3)
    factor = _lookup(dimension, unit)
    if factor is not None:
        return value * factor
    if dimension == "area":
        lf = _lookup("length", unit)
        if lf is not None:
            d = value * lf
            if not d >= 0:
                raise UnitError(
                    f"{name} = {text!r}: a diameter must be >= 0 (a length unit gives the "
                    f"diameter of a circular area)")
            return math.pi * d * d / 4.0
    allowed = ", ".join(repr(k) for k in DIMENSIONS[dimension] if k)
    extra = " or a diameter in a length unit ('2.4 mm')" if dimension == "area" else ""
    raise UnitError(
        f"{name} = {text!r}: unit {unit!r} is not a unit of {dimension} "
        f"[{SI_UNIT[dimension]}]; allowed: {allowed}{extra}"
    )


def scalar(value):
    """A numpy scalar or a 0-d array as the Python scalar it holds; any other value unchanged.

    ``np.float32(2.0)`` and ``np.array(2.0)`` -> ``2.0``, ``np.array("3 mm")`` -> ``"3 mm"``,
    ``np.bool_(True)`` -> ``True`` (which the number checks then refuse, as they refuse
    ``True``). Every input that takes a number reads it through this function, so that a
    value taken out of an array is accepted wherever the number itself is.

    Parameters
    ----------
    value : object
        Any value.

    Returns
    -------
    object
        ``value.item()`` for a numpy scalar or a 0-d array, else ``value``.
    """
    if getattr(value, "shape", None) == () and hasattr(value, "item") and \
            type(value).__module__ == "numpy":
        return value.item()
    return value


def to_si(value: Number | str, dimension: str, name: str = "value") -> float:
    """Convert a bare number (already SI) or a text quantity to an SI float.

    Parameters
    ----------
    value : float or str
        A number in the SI unit of ``dimension``, or text with a unit; a numpy scalar or a
        0-d array is read as the value it holds (:func:`scalar`).
    dimension : str
        Dimension of the quantity (see :data:`DIMENSIONS`).
    name : str
        Parameter name for error messages.

    Returns
    -------
    float
        SI value. Finiteness and range are not checked here.
    """
    value = scalar(value)
    if isinstance(value, bool):
        raise UnitError(f"{name} = {value!r}: a boolean is not a {dimension} value")
    if isinstance(value, numbers.Real):
        return float(value)
    if isinstance(value, str):
        return parse_quantity(value, dimension, name)
    raise UnitError(
        f"{name} = {value!r}: expected a number [{SI_UNIT.get(dimension, '?')}] "
        f"or text with a unit, got {type(value).__name__}"
    )


def format_quantity(value: float, dimension: str) -> str:
    """Format an SI value with its SI unit, for messages and dumped TOML files."""
    return f"{value:.6g} {SI_UNIT[dimension]}"
