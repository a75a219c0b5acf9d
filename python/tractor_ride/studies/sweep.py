"""Parameter sweeps: cartesian products or explicit lists of points over any parameter.

A *point* names values of parameters by their dotted names (``"strut.accumulator_a_volume"``,
values as SI numbers or text with units), of the *linked* names of :data:`LINKED` (one value
applied to several parameters, e.g. the paper's orifice diameter of valves 6 and 8), of
``"a+b"`` (the same value to each of the dotted names ``a`` and ``b``), and of three study
variables:

* ``"speed"`` - forward speed [m/s];
* ``"case"`` - case I-IV of the paper;
* ``"valve9"`` - valve-9 opening: ``"closed"``, ``"open"`` (5 mm), a diameter [m] or text.

Each point is resolved to a complete SI parameter set and hashed (:func:`inputs_hash`) with
everything else that fixes the run (speed, case, road, duration, sample rate, solver); the
hash is the key of the run in a :class:`~tractor_ride.studies.store.Store`, so a study run
again computes only what is missing. A point that fails (a value out of range, a set-up
without static equilibrium, a solver failure) is recorded with its error and the study goes on.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import math
import pickle
from dataclasses import asdict, dataclass
from typing import Any, Callable, Mapping, Sequence

import numpy as np

from ..errors import ParameterError
from ..params import SCHEMA, Params, default_params, load_params
from ..units import to_si
from .executor import Settings, Task, chunked, get_executor
from .store import Store, package_version

__all__ = ["LINKED", "Linked", "METRICS", "SweepResult", "sweep", "points", "inputs_hash",
           "road_hash", "resolve", "run_points", "valve9_area", "valve9_diameter"]

#: Metric columns of a study table (``Response.comfort()``): the Table 2 columns first.
METRICS: tuple[str, ...] = (
    "seat_acc_z_rms", "chassis_acc_x_rms", "chassis_acc_z_rms", "chassis_acc_pitch_rms",
    "front_tyre_dynamic_load_rms", "rear_tyre_dynamic_load_rms", "seat", "seat_wk_rms",
    "seat_vdv", "seat_mtvv", "seat_crest_factor", "strut_deflection_rms", "cabin_acc_z_rms",
    "implement_acc_z_rms",
)
# (``strut_deflection_rms`` only with the strut (case IV), ``implement_acc_z_rms`` only with the
# implement (III, IV): NaN in a table otherwise. Figure 12 shows the cabin and the implement.)

STUDY_VARIABLES = ("speed", "case", "valve9")


@dataclass(frozen=True)
class Linked:
    """A study name that sets several parameters at once.

    Attributes
    ----------
    targets : tuple of str
        Dotted parameter names set by it.
    dimension : str
        Dimension of the value given (``"length"``, ``"pressure"``, ...).
    diameter : bool
        The value is an orifice diameter d [m]; the targets (areas) get ``pi d^2 / 4``.
    doc : str
    """

    targets: tuple[str, ...]
    dimension: str
    diameter: bool = False
    doc: str = ""


#: Linked parameters (study names -> parameters). Values: SI numbers or text with units.
LINKED: Mapping[str, Linked] = {
    "strut.orifice_diameter": Linked(
        ("strut.orifice_a_area", "strut.orifice_b_area"), "length", True,
        "orifice diameter of throttle valves 6 and 8 [m] (paper section 5.3): both flow areas "
        "A_5+A_6 and A_7+A_8 = pi d^2/4"),
    "strut.accumulator_volume": Linked(
        ("strut.accumulator_a_volume", "strut.accumulator_b_volume"), "volume", False,
        "initial nitrogen volume of accumulators A and B [m^3] (section 5.1)"),
    "strut.accumulator_precharge": Linked(
        ("strut.accumulator_a_precharge", "strut.accumulator_b_precharge"), "pressure", False,
        "nitrogen precharge pressure of accumulators A and B [Pa] (section 5.2)"),
    "strut.valve9_diameter": Linked(
        ("strut.valve9_area",), "length", True,
        "valve-9 orifice diameter [m]; 0 = closed, 5 mm = fully open (section 5)"),
}


def _targets(name: str) -> tuple[str, ...]:
    if name in LINKED:
        return LINKED[name].targets
    return tuple(name.split("+"))


def check_name(name: str) -> None:
    """Raise ParameterError unless ``name`` can be varied."""
    if name in STUDY_VARIABLES or name in LINKED or name in SCHEMA:
        return
    if "+" in name and all(n in SCHEMA for n in name.split("+")):
        return
    import difflib

    known = list(SCHEMA) + list(LINKED) + list(STUDY_VARIABLES)
    bad = [n for n in name.split("+") if n not in SCHEMA] if "+" in name else [name]
    close = difflib.get_close_matches(bad[0], known, n=3, cutoff=0.6)
    hint = f"; did you mean {', '.join(close)}?" if close else ""
    raise ParameterError(
        f"cannot vary {name!r}: {bad[0]!r} is not a parameter{hint} (allowed: dotted parameter "
        f"names, 'a+b' of two of them, linked names {', '.join(LINKED)}, or "
        f"{', '.join(STUDY_VARIABLES)})")


def si_value(name: str, value) -> float:
    """SI value of a varied name (a linked diameter stays a diameter [m])."""
    if name == "speed":
        return to_si(value, "velocity", "speed")
    if name in LINKED:
        return to_si(value, LINKED[name].dimension, name)
    first = _targets(name)[0]
    return to_si(value, SCHEMA[first].dimension, name)


def valve9_area(valve9) -> float | None:
    """Valve-9 flow area [m^2] of ``"closed"``, ``"open"`` (5 mm), a diameter [m] or text."""
    from ..model import VALVE9_PRESETS

    if valve9 is None:
        return None
    if isinstance(valve9, str):
        if valve9.lower() in VALVE9_PRESETS:
            return float(VALVE9_PRESETS[valve9.lower()])
        return to_si(valve9, "area", "valve9")  # "3 mm" is a diameter, "7 mm2" an area
    d = float(valve9)
    if not (math.isfinite(d) and 0 <= d <= 0.05):
        raise ParameterError(f"valve9 = {valve9!r}: a diameter in [0, 0.05] m, 'closed' or 'open'")
    return math.pi * d * d / 4.0


def valve9_diameter(valve9) -> float:
    """Equivalent valve-9 diameter [m] (NaN for None: as in the parameters)."""
    a = valve9_area(valve9)
    return math.nan if a is None else math.sqrt(4.0 * a / math.pi)


def resolve(base: Params, point: Mapping[str, Any]) -> tuple[Params, float, str]:
    """The parameter set, speed [m/s] and case of a point (may raise ParameterError)."""
    changes: dict[str, Any] = {}
    for name, value in point.items():
        if name in STUDY_VARIABLES:
            continue
        if name in LINKED:
            spec = LINKED[name]
            v = to_si(value, spec.dimension, name)
            if spec.diameter:
                if not (math.isfinite(v) and v >= 0):
                    raise ParameterError(f"{name} = {value!r}: a diameter must be >= 0 m")
                v = math.pi * v * v / 4.0
            for t in spec.targets:
                changes[t] = v
        else:
            for t in _targets(name):
                changes[t] = value
    area = valve9_area(point.get("valve9"))
    if area is not None:
        if "strut.valve9_area" in changes:
            raise ParameterError("valve 9 is given twice: as 'valve9' and as a parameter")
        changes["strut.valve9_area"] = area
    params = base.replace(**changes) if changes else base
    speed = to_si(point["speed"], "velocity", "speed")
    return params, speed, str(point.get("case", "IV")).upper()


def road_hash(road) -> str:
    """SHA-256 of a road's ordinates (Profile: distance, elevation; WheelInputs: dt, front, rear)."""
    h = hashlib.sha256(type(road).__name__.encode())
    if hasattr(road, "front") and hasattr(road, "rear"):
        h.update(repr(float(road.dt)).encode())
        arrays = (road.front, road.rear)
    elif hasattr(road, "distance") and hasattr(road, "elevation"):
        arrays = (road.distance, road.elevation)
    else:
        return hashlib.sha256(pickle.dumps(road)).hexdigest()
    for a in arrays:
        h.update(np.ascontiguousarray(a, dtype=np.float64).tobytes())
    return h.hexdigest()


def _solver_key(solver) -> dict:
    """What of the solver options fixes a run: the options as given and, for a tolerance left
    to the default, the default tolerances it stands for (so that retuning them recomputes);
    ``accuracy`` only where it chooses them (rtol None, an adaptive method), so that a run with
    explicit tolerances keeps its hash."""
    from .. import _core

    key = asdict(solver)
    accuracy = key.pop("accuracy")
    # a factor given is an option; left to the default it is keyed with the default tolerances
    # only, so that a study with tolerances given keeps the hash it had before the factor
    factor = key.pop("axle_tol_factor")
    if factor is not None:
        key["axle_tol_factor"] = factor
    if key["rtol"] is None and key["method"] != "rk4":
        key["accuracy"] = accuracy
        key["default_rtol"] = dict(_core.RTOL_DEFAULTS[accuracy])
        if factor is None:
            key["default_axle_tol_factor"] = dict(_core.AXLE_TOL_DEFAULTS[accuracy])
    return key


def _settings_key(settings: Settings) -> dict:
    return {"duration": None if settings.duration is None else float(settings.duration),
            "fs": float(settings.fs), "solver": _solver_key(settings.solver_options()),
            "switches": dict(sorted(settings.switches.items()))}


def inputs_hash(params: Mapping[str, float], speed: float, case: str, road_key: str,
                settings: Settings) -> str:
    """SHA-256 of everything that fixes a run: SI parameters, speed, case, road, settings.

    Floats enter by their exact ``repr``; equal inputs written differently ("2.4 mm" or
    4.5239e-6 m^2) hash equal. The package version is stored beside a run, not hashed.
    """
    key = {"params": {k: float(v) for k, v in sorted(params.items())}, "speed": float(speed),
           "case": case, "road": road_key, **_settings_key(settings)}
    return hashlib.sha256(json.dumps(key, sort_keys=True).encode()).hexdigest()


def _as_list(v) -> list:
    if isinstance(v, (str, bytes)) or not isinstance(v, (Sequence, np.ndarray)):
        return [v]
    return list(v)


def points(vary: Mapping[str, Sequence] | Sequence[Mapping], *, mode: str = "product",
           speed=2.0, case="IV", valve9=("closed", "open")) -> list[dict]:
    """The points of a sweep, each a dict with the varied names, ``speed``, ``case``, ``valve9``.

    ``mode="product"``: the cartesian product of the value lists (and of ``case`` and
    ``valve9`` when those are lists; order: case, valve9, then the vary names as given, the
    last varying fastest). ``mode="list"``: ``vary`` is a mapping of equal-length lists (point
    i takes the i-th value of each) or a list of point mappings; each point is then combined
    with every case and valve9 given (unless it names them itself).
    """
    if mode not in ("product", "list"):
        raise ParameterError(f"mode = {mode!r}: allowed 'product', 'list'")
    if isinstance(vary, Mapping):
        names = list(vary)
        for n in names:
            check_name(n)
        lists = [_as_list(vary[n]) for n in names]
        if mode == "product":
            base = [dict(zip(names, combo)) for combo in itertools.product(*lists)]
        else:
            lengths = {len(v) for v in lists}
            if len(lengths) > 1:
                raise ParameterError("mode='list': all vary lists must have the same length, got "
                                     + ", ".join(f"{n}: {len(v)}" for n, v in zip(names, lists)))
            base = [dict(zip(names, vals)) for vals in zip(*lists)]
    else:
        if mode != "list":
            raise ParameterError("a list of points needs mode='list'")
        base = [dict(p) for p in vary]
        for p in base:
            for n in p:
                check_name(n)
    outer = []
    for c in _as_list(case):
        for v in _as_list(valve9):
            outer.append({"case": c, "valve9": v})
    out = []
    for o in outer:
        for p in base:
            pt = {"speed": speed, **o, **p}  # a point's own speed/case/valve9 win
            out.append(pt)
    # deduplicate (e.g. case/valve9 named in the points themselves) keeping order
    seen, unique = set(), []
    for p in out:
        key = json.dumps(p, sort_keys=True, default=str)
        if key not in seen:
            seen.add(key)
            unique.append(p)
    return unique


def _base_params(params) -> Params:
    if params is None:
        return default_params()
    return params if isinstance(params, Params) else load_params(params)


def _point_row(point: Mapping[str, Any]) -> dict:
    """A point in SI for the table (varied values as numbers; valve9 as given + diameter)."""
    row = {}
    for n, v in point.items():
        if n in ("case", "valve9"):
            row[n] = v
            continue
        try:
            row[n] = si_value(n, v)
        except ParameterError:
            row[n] = v
    try:
        row["valve9_diameter"] = valve9_diameter(point.get("valve9"))
    except (ParameterError, ValueError, TypeError):
        row["valve9_diameter"] = math.nan
    return row


def run_points(params, road, pts: Sequence[Mapping[str, Any]], *, settings: Settings,
               store=None, cluster=None, jobs=None, progress: Callable | None = None,
               chunk: int | None = None, study: str | None = None,
               retry_failed: bool = False) -> list[dict]:
    """Run points (resolving, hashing, skipping stored ones); one record per point, in order.

    A record: ``{"point": SI row, "hash", "status", "error", "metrics", "seconds", "stored"}``
    where ``stored`` is True for a run taken from the store.
    """
    base = _base_params(params)
    rkey = road_hash(road)
    own_store = isinstance(store, (str, bytes)) or hasattr(store, "__fspath__")
    st = Store(store) if own_store else store
    try:
        tasks: dict[str, Task] = {}
        hashes: list[str] = []
        rows: list[dict] = []
        failed_setup: dict[str, dict] = {}
        for p in pts:
            row = _point_row(p)
            rows.append(row)
            try:
                prm, spd, cs = resolve(base, p)
                h = inputs_hash(prm.to_dict(), spd, cs, rkey, settings)
                if h not in tasks:
                    tasks[h] = Task(h, prm.to_dict(), spd, cs)
            except Exception as exc:  # the point cannot even be set up: a recorded failure
                h = hashlib.sha256(json.dumps(
                    {"unresolved": p, "base": base.to_dict(), "road": rkey,
                     **_settings_key(settings)}, sort_keys=True, default=str).encode()).hexdigest()
                failed_setup[h] = {"hash": h, "status": "error", "metrics": {}, "seconds": 0.0,
                                   "error": f"{type(exc).__name__}: {exc}", "params": {}}
            hashes.append(h)
        row_of = {h: r for h, r in zip(hashes, rows)}
        total = len(row_of)
        results: dict[str, dict] = {}
        if st is not None:
            for h, rec in st.get(list(row_of)).items():
                if rec["status"] == "ok" or not retry_failed:
                    results[h] = {**rec, "stored": True}
        new_fail = [r for h, r in failed_setup.items() if h not in results]
        for r in new_fail:
            r["point"] = row_of[r["hash"]]
            results[r["hash"]] = {**r, "stored": False}
        if st is not None and new_fail:
            st.add(new_fail, study=study)
        done = len(results)
        if progress is not None:
            progress(done, total)
        todo = [t for h, t in tasks.items() if h not in results]
        if todo:
            ex = get_executor(cluster, jobs)
            try:
                size = chunk or ex.default_chunk(len(todo))
                for ch, recs in ex.run(chunked(todo, size), road, settings):
                    commit = []
                    for t, rec in zip(ch, recs):
                        rec = {**rec, "point": row_of[t.hash], "params": t.params}
                        results[t.hash] = {**rec, "stored": False}
                        if not rec.pop("transient", False):
                            commit.append(rec)
                    if st is not None and commit:
                        st.add(commit, study=study)
                    done += len(ch)
                    if progress is not None:
                        progress(done, total)
            finally:
                ex.close()
        return [{**results[h], "point": row} for h, row in zip(hashes, rows)]
    finally:
        if own_store:
            st.close()


class SweepResult:
    """Result of :func:`sweep`.

    Attributes
    ----------
    table : pandas.DataFrame
        One row per point: the varied values [SI; a linked diameter in m], ``speed`` [m/s],
        ``valve9`` (as given) and ``valve9_diameter`` [m], ``case``, the metrics [SI],
        ``status`` ("ok"/"error"), ``error``, ``seconds`` [s], ``hash``, ``stored`` (True when
        taken from the store rather than computed in this call).
    meta : dict
        Study settings: varied names, base parameters, road, duration, fs, version.
    """

    def __init__(self, table, meta: dict):
        self.table = table
        self.meta = meta

    @property
    def failed(self):
        """Rows of the points that failed, with their error."""
        return self.table[self.table["status"] != "ok"]

    @property
    def ok(self):
        """Rows of the points that succeeded."""
        return self.table[self.table["status"] == "ok"]

    def to_csv(self, path) -> None:
        """Write :attr:`table` as CSV."""
        self.table.to_csv(path, index=False)

    def to_parquet(self, path) -> None:
        """Write :attr:`table` as Parquet (mixed valve9 values written as text)."""
        from .store import _parquet_safe

        _parquet_safe(self.table).to_parquet(path, index=False)

    def __len__(self) -> int:
        return len(self.table)

    def __repr__(self) -> str:
        return f"SweepResult({len(self.table)} points, {len(self.failed)} failed)"


def _table(records: Sequence[Mapping], varied: Sequence[str], metrics: Sequence[str]):
    import pandas as pd

    cols = list(dict.fromkeys([*varied, "speed", "valve9", "valve9_diameter", "case"]))
    rows = []
    for rec in records:
        row = {c: rec["point"].get(c) for c in cols}
        m = rec.get("metrics") or {}
        row.update({k: float(m.get(k, math.nan)) for k in metrics})
        row.update(status=rec["status"], error=rec.get("error", "") or "",
                   seconds=float(rec.get("seconds", math.nan)), hash=rec["hash"],
                   stored=bool(rec.get("stored", False)))
        rows.append(row)
    return pd.DataFrame(rows, columns=cols + list(metrics) + ["status", "error", "seconds",
                                                               "hash", "stored"])


def _check_metrics(metrics) -> list[str]:
    if metrics is None:
        return list(METRICS)
    metrics = _as_list(metrics)
    bad = [m for m in metrics if m not in METRICS]
    if bad:
        raise ParameterError(f"metrics: unknown {', '.join(map(repr, bad))}; allowed "
                             f"{', '.join(METRICS)}")
    return list(metrics)


def sweep(params, road, speed=2.0, vary=None, *, mode: str = "product", case="IV",
          valve9=("closed", "open"), metrics=None, store=None, cluster=None, jobs=None,
          progress: Callable[[int, int], None] | None = None, duration=None, fs: float = 500.0,
          solver=None, chunk: int | None = None, study: str | None = None,
          retry_failed: bool = False, **switches) -> SweepResult:
    """Sweep parameters over a road; in parallel locally or on a Dask cluster; resumable.

    Parameters
    ----------
    params : Params, mapping, path or None
        Base parameter set (None: the CF700 defaults).
    road : Profile or WheelInputs
        Road for every run (e.g. ``tr.road.track("synthetic-100m")``).
    speed : float or str
        Forward speed [m/s] of every point (unless ``"speed"`` is varied).
    vary : mapping of name to list, or list of point mappings
        Values per name: dotted parameter names, ``"a+b"``, linked names of :data:`LINKED`
        (``"strut.orifice_diameter"``, ``"strut.accumulator_volume"``,
        ``"strut.accumulator_precharge"``, ``"strut.valve9_diameter"``), ``"speed"``,
        ``"case"``, ``"valve9"``. Values are SI numbers or text with units ("2.4 mm").
    mode : {"product", "list"}
        Cartesian product of the lists, or the points in order (see :func:`points`).
    case : str or list of str
        Case(s) I-IV.
    valve9 : str, float, list or None
        Valve-9 opening(s): "closed", "open", a diameter [m] or text; None keeps
        ``strut.valve9_area`` of ``params``. A ``"valve9"`` vary name takes its place.
    metrics : list of str, optional
        Metric columns of the table (default all of :data:`METRICS`; all are always stored).
    store : str, path or Store, optional
        SQLite store: finished runs are committed as they finish; runs already in it (same
        inputs hash) are not recomputed.
    cluster : str or distributed.Client, optional
        Dask scheduler address ``"tcp://host:port"`` or a client; default: local threads.
    jobs : int, optional
        Local executor: chunks in flight (default 3, 2 on one core); each chunk runs in parallel
        in the core.
    progress : callable(done, total), optional
        Called with the number of distinct runs finished (stored ones included) and in all.
    duration, fs, **switches
        As for :func:`tractor_ride.simulate`.
    solver : SolverOptions, optional
        Default :func:`study_solver`: the tolerances chosen for run metrics. Every run records
        the channels of its metrics (:func:`tractor_ride.metric_channels`), without states.
    chunk : int, optional
        Runs per batch (default by executor and size); the unit of commit.
    study : str, optional
        Label stored with the runs.
    retry_failed : bool
        Recompute stored failures (deterministic failures are otherwise kept).

    Returns
    -------
    SweepResult
    """
    if vary is None:
        vary = {}
    mets = _check_metrics(metrics)
    pts = points(vary, mode=mode, speed=speed, case=case,
                 valve9=None if (isinstance(vary, Mapping) and "valve9" in vary) else valve9)
    if isinstance(vary, Mapping):
        varied = [n for n in vary if n not in ("speed", "case", "valve9")]
    else:
        varied = list(dict.fromkeys(n for p in vary for n in p if n not in STUDY_VARIABLES))
    settings = Settings(duration=duration, fs=fs, solver=solver, switches=dict(switches))
    recs = run_points(params, road, pts, settings=settings, store=store, cluster=cluster,
                      jobs=jobs, progress=progress, chunk=chunk, study=study,
                      retry_failed=retry_failed)
    if metrics is None:  # metrics the comfort module adds later are kept as well
        extra = {k for r in recs for k in (r.get("metrics") or {}) if k not in METRICS}
        mets = mets + sorted(extra)
    base = _base_params(params)
    meta = {"varied": varied, "params": base, "road": getattr(road, "name", None),
            "road_hash": road_hash(road), "duration": duration, "fs": fs, "case": case,
            "valve9": valve9, "speed": speed, "mode": mode, "version": package_version(),
            "study": study}
    return SweepResult(_table(recs, varied, mets), meta)
