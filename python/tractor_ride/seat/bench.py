"""The seat bench: the seat and its driver alone on a vibration table, as seats are tested in the
laboratory (ISO 10326-1; ISO 5007 for agricultural tractors), driven by a standard's test input,
a sine sweep, a floor acceleration of one's own, or the seat base's motion in a tractor run.

:func:`bench` runs it in the core (``crates/ride-core/src/seat_bench.rs``; the seat's law of
``elements/seat.rs``, the same the tractor runs use: docs/model.md section 17) and returns a
:class:`BenchResult`: the SEAT factor, the seat's frequency-weighted acceleration and the
pass or fail against a limit, the transmissibility, its resonance and peak, and the end-stop
impacts::

    res = tr.seat.bench(params, "ag1", duration="60 s", seed=1)
    res.seat_factor, res.resonance, res.impacts, res.passes()
"""

from __future__ import annotations

import math

from dataclasses import dataclass, field

import numpy as np

from ..errors import ModelError, ParameterError
from ..limits import quantity
from ..units import to_si

__all__ = ["BenchResult", "bench", "rank", "EEC_78_764_LIMIT"]

#: The pass limit of Directive 78/764/EEC on the seat's frequency-weighted acceleration
#: [m/s^2] (its Annex: 1.25 m/s^2 on the bench's reference input).
EEC_78_764_LIMIT = 1.25


@dataclass(frozen=True)
class BenchResult:
    """A bench run.

    Attributes
    ----------
    time : numpy.ndarray
        Time [s].
    table : numpy.ndarray
        The table's (the seat base's) vertical acceleration [m/s^2].
    seat : numpy.ndarray
        The vertical acceleration on the seat [m/s^2]: the rigid driver's, or with a seated
        human the seat top's, where the seat pad's accelerometer is (ISO 10326-1).
    compression, force : numpy.ndarray
        The seat's compression from mid-travel [m] (positive: the base rises against the
        driver) and its force [N].
    fs : float
        Sample rate [Hz].
    travel : tuple of float
        The seat's free travel in compression and extension [m] (infinite for the linear seat).
    bodies : dict of str to numpy.ndarray
        With a seated human: each body's vertical acceleration [m/s^2] by its name (empty
        with the rigid driver).
    meta : dict
        The input, the seat's law, the driver's mass (or the human's), the solver's steps.
    """

    time: np.ndarray
    table: np.ndarray
    seat: np.ndarray
    compression: np.ndarray
    force: np.ndarray
    fs: float
    travel: tuple
    meta: dict = field(default_factory=dict)
    bodies: dict = field(default_factory=dict)

    @property
    def seat_wk_rms(self) -> float:
        """The seat's Wk-weighted RMS acceleration a_w [m/s^2] (ISO 2631-1)."""
        from ..comfort.metrics import weighted_rms

        return weighted_rms(self.seat, self.fs, "Wk")

    @property
    def table_wk_rms(self) -> float:
        """The table's Wk-weighted RMS acceleration [m/s^2]."""
        from ..comfort.metrics import weighted_rms

        return weighted_rms(self.table, self.fs, "Wk")

    @property
    def seat_factor(self) -> float:
        """SEAT = weighted RMS on the seat over weighted RMS on the table [-] (ISO 10326-1,
        Wk)."""
        return self.seat_wk_rms / self.table_wk_rms

    @property
    def impacts(self) -> int:
        """Entries onto the end-stop buffers (either end) [-]."""
        x = self.compression
        on = (x > self.travel[0]) | (x < -self.travel[1])
        return int(np.count_nonzero(on[1:] & ~on[:-1]) + int(on[0]))

    def transmissibility(self, nperseg: int | None = None):
        """The transmissibility from the table to the seat, H1 = S_ts / S_tt (cross and auto
        spectra by Welch's method, Hann windows, half overlap), where the table's PSD is at
        least 1e-3 of its peak: frequencies [Hz] and the complex transmissibility [-].
        ``nperseg`` defaults to 20 s of record (0.05 Hz), or the whole record when shorter."""
        from scipy import signal

        n = len(self.table)
        seg = int(nperseg) if nperseg is not None else min(n, int(round(20.0 * self.fs)))
        f, s_tt = signal.welch(self.table, self.fs, nperseg=seg)
        _, s_ts = signal.csd(self.table, self.seat, self.fs, nperseg=seg)
        # only where the table moves: outside its band the ratio is of round-off (a narrow
        # input such as ag1, 3-3.5 Hz, says nothing of the seat at 1 Hz)
        keep = s_tt > 1e-3 * s_tt.max()
        return f[keep], s_ts[keep] / s_tt[keep]

    @property
    def resonance(self) -> tuple[float, float]:
        """The transmissibility's peak between 0.5 and 10 Hz where the table moves: its
        frequency [Hz] and modulus [-] (ISO 10326-1's resonance of the seat; a narrow-band
        input bounds it to its band, a sine sweep finds the seat's own)."""
        from scipy import signal

        f, h = self.transmissibility()
        band = (f >= 0.5) & (f <= 10.0)
        if not band.any():
            raise ParameterError("the table's input has no content between 0.5 and 10 Hz: no "
                                 "resonance to find (use a sine sweep or a random input)")
        i = int(np.argmax(np.abs(h[band])))
        f_peak, h_peak = float(f[band][i]), float(np.abs(h[band][i]))
        # the seat follows the table linearly there (coherence 1 for the linear seat on every
        # input and for the suspension seat on a sweep), or the peak is no resonance: the
        # suspension seat on ag1-ag3, its resonance (1.0 Hz on a sweep) below their band, gave
        # peaks at 1.45-2.1 Hz of coherence 0.58-0.96 that moved with fs
        n = len(self.table)
        seg = min(n, int(round(20.0 * self.fs)))
        fc, coh = signal.coherence(self.table, self.seat, self.fs, nperseg=seg)
        c = float(coh[np.argmin(np.abs(fc - f_peak))])
        if c < RESONANCE_COHERENCE:
            from ..plausibility import warn

            warn(f"the transmissibility's peak at {f_peak:.3g} Hz ({h_peak:.3g}) has a coherence "
                 f"of {c:.2f}: the seat does not follow the table linearly there (buffer "
                 f"strikes, or the seat's resonance outside the input's band), so it is not the "
                 f"seat's resonance; a sine sweep finds that", stacklevel=3)
        return f_peak, h_peak

    def passes(self, limit: float = EEC_78_764_LIMIT) -> bool:
        """Whether the seat's weighted acceleration is at most ``limit`` [m/s^2] (default the
        1.25 m/s^2 of Directive 78/764/EEC)."""
        return self.seat_wk_rms <= float(limit)

    def damping_passes(self, limit: float) -> bool:
        """The damping test at the seat's resonance (ISO 10326-1; ISO 5007's and ISO 7096's
        damping tests): whether the transmissibility's peak (:attr:`resonance`, on a sine
        sweep's bench) is at most ``limit`` [-]. The limit is the caller's: the value ISO 5007
        sets could not be read from a source available to the project, so none is assumed.

        Parameters
        ----------
        limit : float
            Largest transmissibility at resonance allowed [-], > 0.
        """
        value = float(limit)
        if not (math.isfinite(value) and value > 0):
            raise ParameterError(f"limit = {limit!r}: the largest transmissibility at "
                                 f"resonance [-], finite and > 0")
        return self.resonance[1] <= value

    def summary(self) -> dict:
        """The bench's figures: SEAT, the weighted accelerations, the resonance, the impacts."""
        f_r, peak = self.resonance
        return {"seat_factor": self.seat_factor, "seat_wk_rms": self.seat_wk_rms,
                "table_wk_rms": self.table_wk_rms, "resonance_frequency": f_r,
                "resonance_transmissibility": peak, "impacts": self.impacts,
                "passes_78_764_eec": self.passes()}


def _table_from_run(res):
    """The seat base's displacement and velocity over a tractor run (from its states, through
    the run's own model), and its acceleration (the velocity differentiated)."""
    from .. import _core
    from ..model import build

    if res.states is None or not len(res.states):
        raise ParameterError("bench: the run has no states (states=False); run it with states "
                             "to drive the bench with its seat base")
    meta = res.meta
    built = build(meta.get("params"), model=meta.get("model", "planar"), case=meta["case"],
                  speed=meta["speed"], **meta.get("switches", {}))
    y = np.vstack([res.states[n] for n in built.state_names])
    z, zd = _core.seat_base_motion(built.core, np.ascontiguousarray(y))
    fs = float(meta["fs"])
    return np.asarray(res.time), np.asarray(z), np.asarray(zd), np.gradient(np.asarray(zd), 1.0 / fs), fs


#: Coherence between table and seat [-] below which :attr:`BenchResult.resonance` warns that
#: its peak is no resonance.
RESONANCE_COHERENCE = 0.99

#: Cut-off of the low-pass a record sampled above the bench's rate passes before it is
#: resampled, over the bench's Nyquist frequency [-] (:func:`_anti_alias`).
ANTI_ALIAS_FRACTION = 0.8


def _anti_alias(acc, rate, fs):
    """``acc`` [m/s^2] sampled at ``rate`` [Hz] through an eighth-order Butterworth low-pass at
    :data:`ANTI_ALIAS_FRACTION` of the Nyquist frequency of ``fs`` [Hz] < ``rate``, forward and
    backward (no phase; scipy.signal.sosfiltfilt), so that resampling it to ``fs`` folds no
    content above fs/2 into the band; returns it and the cut-off [Hz]. At fs = 200 Hz the
    cut-off is 80 Hz, the top of the Wk band (ISO 2631-1 Table 1), and content at 150 Hz is
    attenuated by 87 dB."""
    from scipy.signal import butter, sosfiltfilt

    cutoff = ANTI_ALIAS_FRACTION * fs / 2.0
    sos = butter(8, cutoff, fs=rate, output="sos")
    return sosfiltfilt(sos, acc), cutoff


def bench(params=None, table="ag1", *, duration=60.0, fs=200.0, seed: int = 0, rtol: float = 1e-8,
          damping: bool = True, human=None, seat_mass=0.0) -> BenchResult:
    """Run the seat and its driver on a vibration table.

    Parameters
    ----------
    params : Params, mapping, path or None
        The seat (``seat.model``, the suspension seat's ``seat.*``; the paper's linear seat by
        default) and its driver (``seat.driver_mass``, ``gravity.g``).
    table : str, tuple, Response
        What the table does: the name of a laboratory input of
        :data:`~tractor_ride.seat.inputs.INPUTS` (``"ag1"``-``"ag3"`` of ISO 5007, ``"em1"``-
        ``"em9"``, ``"it1"``-``"it4"``; seeded), ``("sweep", f0, f1, amplitude)`` a logarithmic
        sine sweep from f0 to f1 [Hz] of acceleration amplitude [m/s^2]
        (:func:`~tractor_ride.seat.inputs.sine_sweep`), ``(t, acc)`` a floor acceleration of
        one's own (time [s] uniform, acceleration [m/s^2]; resampled to ``fs``, through an
        anti-alias low-pass at 0.8 times fs/2 where sampled faster), or a
        :class:`~tractor_ride.response.Response` of a tractor run with its states: the motion
        of its seat base on the cabin floor (the run's own parameters unless ``params``).
    duration, fs, seed
        Of a named input or a sweep: record length [s], sample rate [Hz] (at least the 179 Hz
        the weighting needs), seed.
    rtol : float
        Relative tolerance of the integration.
    damping : bool
        The seat's damper, friction and buffer damping on (False: off, for checks).
    human : tractor_ride.seat.LumpedHuman, optional
        A seated human in place of the rigid driver (its supported mass then replaces
        ``seat.driver_mass``): its rigid mass on the seat top, its bodies on their springs
        (:mod:`~tractor_ride.seat.human`). Default: the parameters' own
        (:func:`~tractor_ride.seat.human.from_params`, with ``seat.human = "one_dof"``), else
        the rigid driver.
    seat_mass : float or str
        The seat's own suspended mass on its top [kg] (default 0: the paper's seat has none),
        with a human moving with its rigid part.

    Returns
    -------
    BenchResult
    """
    from .. import _core
    from ..comfort.weighting import check_rate
    from ..model import switches_for
    from ..params import Params, default_params, load_params
    from ..response import Response
    from .inputs import INPUTS, integrate_acceleration, sine_sweep, table_motion

    given = params
    if isinstance(table, Response):
        run_params = table.meta.get("params")
        p = (params if isinstance(params, Params) else load_params(params)) if params is not None \
            else Params(run_params) if run_params is not None else default_params()
        t, z, zd, a, fs_ = _table_from_run(table)
        what = {"kind": "tractor run", "case": table.meta.get("case"), "speed": table.meta.get("speed"),
                "road": table.meta.get("road")}
    else:
        p = default_params() if given is None else given if isinstance(given, Params) else load_params(given)
        fs_ = check_rate(to_si(fs, "frequency", "fs"), "Wk", "fs")
        if isinstance(table, str):
            if table not in INPUTS:
                raise ParameterError(f"table = {table!r}: allowed {', '.join(INPUTS)}, ('sweep', f0, "
                                     f"f1, amplitude), (t, acc) or a tractor run")
            t, z, zd, a = table_motion(table, duration, fs_, seed)
            what = {"kind": "laboratory input", "name": table, "seed": seed}
        elif isinstance(table, tuple) and len(table) == 4 and table[0] == "sweep":
            f0, f1, amp = (quantity(table[1], "frequency", "f0"), quantity(table[2], "frequency", "f1"),
                           quantity(table[3], "acceleration", "amplitude"))
            dur = quantity(duration, "time", "duration")
            t, a = sine_sweep(f0, f1, dur, amp, fs_)
            z, zd, a = integrate_acceleration(a, fs_)
            what = {"kind": "sine sweep", "f0": f0, "f1": f1, "amplitude": amp, "duration": dur}
        elif isinstance(table, tuple) and len(table) == 2:
            t_in, a_in = (np.asarray(v, dtype=float) for v in table)
            if t_in.ndim != 1 or t_in.shape != a_in.shape or t_in.size < 8:
                raise ParameterError("table = (t, acc): two 1-D arrays of the same length, 8 "
                                     "samples or more")
            step = np.diff(t_in)
            if not (np.all(step > 0) and np.ptp(step) <= 1e-6 * step.mean()):
                raise ParameterError("table = (t, acc): the time must rise at a uniform interval")
            rate = float(1.0 / step.mean())
            what = {"kind": "floor acceleration", "rate_given": rate}
            if rate > fs_ * (1.0 + 1e-9):
                a_in, what["anti_alias_cutoff"] = _anti_alias(a_in, rate, fs_)
            t = np.arange(0.0, t_in[-1] - t_in[0] + 0.5 / fs_, 1.0 / fs_)
            z, zd, a = integrate_acceleration(np.interp(t, t_in - t_in[0], a_in), fs_)
        else:
            raise ParameterError(f"table = {table!r}: a laboratory input's name ({', '.join(INPUTS)}), "
                                 f"('sweep', f0, f1, amplitude), (t, acc) or a tractor run")
    sw = switches_for("IV", damping=bool(damping))
    numbers, choices = p.numbers(), p.choices()
    core_human, names = None, []
    m_top = quantity(seat_mass, "mass", "seat_mass", low_open=False)
    if human is None and p["seat.human"] == "one_dof":  # the parameters' seated human
        from .human import from_params

        human = from_params(p)
    if human is not None:
        from .human import LumpedHuman

        if not isinstance(human, LumpedHuman):
            raise ParameterError(f"human = {human!r}: a tr.seat.LumpedHuman (tr.seat.one_dof(...))")
        names = [b.name for b in human.bodies]
        index = {"seat": 0, **{n: i + 1 for i, n in enumerate(names)}}
        m0 = human.rigid_mass + m_top
        if not m0 > 0:
            raise ParameterError("human: the seat top carries no mass (the model's rigid_mass and "
                                 "seat_mass are 0); give seat_mass, the seat's suspended mass")
        core_human = (m0, [(b.mass, b.stiffness, b.damping, index[b.support]) for b in human.bodies])
    elif m_top > 0:
        numbers = {**numbers, "seat.driver_mass": numbers["seat.driver_mass"] + m_top}
    try:
        raw = _core.seat_bench(numbers, choices, sw, 1.0 / fs_, np.ascontiguousarray(z, dtype=float),
                               np.ascontiguousarray(zd, dtype=float), fs_, rtol, core_human)
    except ValueError as exc:  # the core's refusal of a configuration, as tr.model.build's
        raise ModelError(str(exc)) from None
    n = min(len(raw["time"]), len(a))
    suspension = p["seat.model"] == "suspension"
    travel = (p["seat.compression_travel"], p["seat.extension_travel"]) if suspension else (np.inf, np.inf)
    acc_bodies = np.asarray(raw["bodies"]).reshape(-1, len(names)) if names else None
    bodies = {nm: acc_bodies[:n, i] for i, nm in enumerate(names)} if names else {}
    carried = human.supported_mass + m_top if human is not None else p["seat.driver_mass"] + m_top
    meta = {"table": what, "seat_model": p["seat.model"], "driver_mass": carried,
            "human": None if human is None else human.name, "seat_mass": m_top,
            "static_compression": float(raw["static_compression"]), "n_steps": int(raw["n_steps"]),
            "rtol": rtol}
    return BenchResult(time=np.asarray(raw["time"])[:n], table=np.asarray(a)[:n],
                       seat=np.asarray(raw["acceleration"])[:n], compression=np.asarray(raw["compression"])[:n],
                       force=np.asarray(raw["force"])[:n], fs=fs_, travel=travel, meta=meta,
                       bodies=bodies)


def rank(candidates, table, *, limit: float = EEC_78_764_LIMIT, **kwargs):
    """Rank candidate seats on one table motion, best (lowest weighted seat acceleration) first:
    the study of issue 25 that chooses a seat for a tractor on its own floor motion.

    Parameters
    ----------
    candidates : mapping of str to Params (or mappings, paths)
        Each candidate's parameter set by name (its seat: ``seat.model`` and ``seat.*``).
    table : str, tuple or Response
        As for :func:`bench`: a laboratory input, a sweep, a floor record or a tractor run (its
        seat base: every candidate on the same tractor's floor).
    limit : float
        The pass limit on the seat's weighted acceleration [m/s^2] (78/764/EEC's 1.25).
    **kwargs
        Of :func:`bench` (``duration``, ``fs``, ``seed``, ``human``, ...).

    Returns
    -------
    pandas.DataFrame
        A row per candidate: the seat's weighted acceleration [m/s^2], SEAT [-], the end-stop
        impacts and the verdict, sorted by the weighted acceleration.
    """
    import pandas as pd

    if not candidates:
        raise ParameterError("rank: no candidates")
    rows = []
    for name, prm in dict(candidates).items():
        res = bench(prm, table, **kwargs)
        rows.append({"seat": name, "seat a_w (Wk) [m/s^2]": res.seat_wk_rms, "SEAT [-]": res.seat_factor,
                     "end-stop impacts [-]": res.impacts, "passes": res.passes(limit)})
    out = pd.DataFrame(rows).sort_values("seat a_w (Wk) [m/s^2]", kind="stable").set_index("seat")
    return out
