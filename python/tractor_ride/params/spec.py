"""The schema entry of one parameter (:class:`Spec`): name, symbol, default, unit, source, note
and allowed range or choices."""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..units import SI_UNIT

__all__ = ["Spec", "INF"]

INF = math.inf


@dataclass(frozen=True)
class Spec:
    """Schema entry of one parameter.

    Attributes
    ----------
    name : str
        Dotted name, ``section.key``.
    symbol : str
        Symbol in the paper (or in docs/model.md when the paper has none).
    default : float
        Default SI value.
    dimension : str
        Dimension, see :data:`tractor_ride.units.DIMENSIONS`.
    source : str
        ``"Table 1"``, ``"derived"``, ``"assumed"`` or a standard.
    note : str
        Meaning and, for assumed values, the reason.
    low, high : float
        Allowed closed range [SI].
    low_open : bool
        If True, the lower bound itself is excluded (a strictly positive quantity).
    choices : tuple of str
        For a choice-valued parameter (a reading of a garbled part of the paper, docs/model.md
        section 11): the allowed values; ``default`` is then one of them and ``dimension`` is
        ``"choice"``.
    plausible : tuple of float or None
        The plausible band (low, high) [SI] of :mod:`tractor_ride.params.bands`: a value
        outside it warns (``low``/``high`` are the physical range, beyond which a value is
        refused).
    band_reason : str
        What the plausible band covers.
    """

    name: str
    symbol: str
    default: float
    dimension: str
    source: str
    note: str
    low: float = 0.0
    high: float = INF
    low_open: bool = True
    choices: tuple = ()
    plausible: tuple | None = None
    band_reason: str = ""

    @property
    def unit(self) -> str:
        """SI unit of the parameter ("" for a choice)."""
        return "" if self.choices else SI_UNIT[self.dimension]

    @property
    def is_choice(self) -> bool:
        """Whether the parameter takes one of the named ``choices`` (a reading, docs/model.md
        section 11) rather than a number."""
        return bool(self.choices)

    def allowed(self) -> str:
        """Human-readable allowed range (or the choices)."""
        if self.choices:
            return "one of " + ", ".join(repr(c) for c in self.choices)
        lo = "(" if self.low_open else "["
        hi = f"{self.high:g}" if math.isfinite(self.high) else "inf"
        return f"{lo}{self.low:g}, {hi}] {self.unit}"

    def plausible_text(self) -> str:
        """The plausible band as text (``"0.3-4 m"``), or ``""`` without one."""
        if not self.plausible:
            return ""
        return f"{self.plausible[0]:g}-{self.plausible[1]:g} {self.unit}"


def _s(name, symbol, default, dimension, source, note, low=0.0, high=INF, low_open=True):
    return Spec(name, symbol, float(default), dimension, source, note, low, high, low_open)


def _c(name, symbol, default, choices, source, note):
    """A choice-valued parameter: one of ``choices`` (strings), ``default`` first."""
    assert default in choices
    return Spec(name, symbol, default, "choice", source, note, choices=tuple(choices))
