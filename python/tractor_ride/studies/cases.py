"""The paper's four cases (Table 2) in one call, beside the paper's values.

Cases (section 5; :data:`tractor_ride.model.CASES`): I without cabin suspension, front-axle
suspension and implement; II with the cabin suspension; III with the cabin suspension and the
implement; IV with all three. :func:`cases` runs them over one road at one speed (in parallel:
the core releases the GIL) and tabulates the Table 2 metrics; :attr:`CasesResult.paper` is the
paper's Table 2 (``data/paper_table2.csv``, with its citation) and
:meth:`CasesResult.comparison` the relative differences ``(model - paper) / paper``.

The paper does not state the speed or road of Table 2 beyond section 5's 100 m standard test
track; the project's stand-in is ``tr.road.track("synthetic-100m")``, so the comparison is of
magnitudes and trends, not a reproduction of the paper's numbers.
"""

from __future__ import annotations

import math
import os
import time
import warnings
from concurrent.futures import ThreadPoolExecutor
from typing import Sequence

from .points import METRICS, _base_params, table_metrics

__all__ = ["TABLE2_COLUMNS", "CasesResult", "cases", "paper_table2"]

#: Columns of the paper's Table 2, in its order.
TABLE2_COLUMNS: tuple[str, ...] = (
    "seat_acc_z_rms", "chassis_acc_x_rms", "chassis_acc_z_rms", "chassis_acc_pitch_rms",
    "front_tyre_dynamic_load_rms", "rear_tyre_dynamic_load_rms", "seat",
)

_DATA = os.path.join(os.path.dirname(os.path.dirname(__file__)), "data", "paper_table2.csv")


def paper_table2():
    """The paper's Table 2 as a DataFrame indexed by case (I-IV), columns :data:`TABLE2_COLUMNS`
    [m/s^2, rad/s^2, N; SEAT as a ratio]. The citation is in the CSV's header comment."""
    import pandas as pd

    return pd.read_csv(_DATA, comment="#", index_col="case", dtype={"case": str})


class CasesResult:
    """Result of :func:`cases`.

    Attributes
    ----------
    table : pandas.DataFrame
        Indexed by case: the Table 2 columns, the further metrics of :data:`METRICS` the model
        has (:func:`~tractor_ride.studies.points.table_metrics`: the roll, lateral and
        three-axis ones only on the spatial model; ``strut_deflection_rms`` NaN without the
        strut), ``status``, ``error`` (empty for a case that ran), ``seconds``.
    paper : pandas.DataFrame
        The paper's Table 2 (:func:`paper_table2`).
    responses : dict of str to Response
        The runs by case (failed cases absent).
    meta : dict
        Speed, valve9, road name, duration, fs.
    """

    def __init__(self, table, paper, responses, meta):
        self.table = table
        self.paper = paper
        self.responses = responses
        self.meta = meta

    @property
    def failed(self) -> dict:
        """The cases that failed and their errors (empty when every case ran)."""
        bad = self.table[self.table["status"] != "ok"]
        return {case: str(err) for case, err in zip(bad.index, bad["error"])}

    def comparison(self):
        """Relative differences ``(model - paper) / paper`` [-] of the Table 2 columns, by case."""
        cases = [c for c in self.table.index if c in self.paper.index]
        model = self.table.loc[cases, list(TABLE2_COLUMNS)].astype(float)
        paper = self.paper.loc[cases, list(TABLE2_COLUMNS)].astype(float)
        return (model - paper) / paper

    def side_by_side(self):
        """Table 2 columns as ``<column>``, ``<column>:paper``, ``<column>:rel_diff``."""
        import pandas as pd

        rel = self.comparison()
        parts = {}
        for c in TABLE2_COLUMNS:
            parts[c] = self.table[c]
            parts[f"{c}:paper"] = self.paper[c].reindex(self.table.index)
            parts[f"{c}:rel_diff"] = rel[c].reindex(self.table.index)
        return pd.DataFrame(parts, index=self.table.index)

    def to_csv(self, path, paper: bool = True) -> None:
        """Write the table; with ``paper=True`` also the paper's values and the relative
        differences (``<column>:paper``, ``<column>:rel_diff``) beside it."""
        df = self.table
        if paper:
            extra = self.side_by_side().drop(columns=list(TABLE2_COLUMNS))
            df = df.join(extra)
        df.to_csv(path, index_label="case")

    def __repr__(self) -> str:
        return f"CasesResult(cases={list(self.table.index)}, speed={self.meta.get('speed')} m/s)"


def cases(params, road, speed, *, valve9="closed", cases: Sequence[str] = ("I", "II", "III", "IV"),
          duration=None, fs: float = 500.0, solver=None, model: str = "planar") -> CasesResult:
    """Run the paper's cases I-IV and tabulate Table 2 beside the paper's values.

    Every input is checked before any run (:func:`tractor_ride.simulate`'s checks, for all
    cases at once).

    Parameters
    ----------
    params : Params, mapping, path or None
        Parameter set (None: CF700 defaults).
    road : Profile, WheelInputs or str
        Road, e.g. ``tr.road.track("synthetic-100m")``, or the name of a built-in track.
    speed : float or str
        Forward speed [m/s] (or text such as ``"7 km/h"``), within
        :data:`tractor_ride.limits.SPEED_RANGE`.
    valve9 : str or float
        Valve-9 opening for case IV ("closed" as in Table 2, "open", a diameter [m]).
    cases : sequence of str
        Which cases, each once.
    duration, fs, solver, model
        As for :func:`tractor_ride.simulate` (``model="spatial"``: the four cases on the
        spatial model, the table with its roll, lateral and three-axis metrics besides).

    Returns
    -------
    CasesResult
        A case that fails in its run (no static equilibrium, a solver failure) is kept as a
        row with ``status="error"`` and its error (:attr:`CasesResult.failed`).

    Raises
    ------
    ParameterError, ModelError
        Before any run, for an input out of its range or an unknown or repeated case.
    StudyError
        When every case failed (the message names each case and its error).
    """
    import pandas as pd

    from .. import limits
    from ..comfort.weighting import check_rate
    from ..errors import ModelError, PlausibilityWarning, StudyError, TractorRideError
    from ..model import _check_road, _check_size, _check_solver, _columns, simulate, valve9_area

    if isinstance(cases, str) or not isinstance(cases, Sequence) or not cases:
        raise ModelError(f"cases = {cases!r}: expected a list of cases such as ['I', 'IV']")
    names = []
    for c in cases:
        if not isinstance(c, str):
            raise ModelError(f"case = {c!r}: allowed 'I', 'II', 'III', 'IV'")
        key = c.strip().upper()
        if key not in ("I", "II", "III", "IV"):
            raise ModelError(f"case = {c!r}: allowed 'I', 'II', 'III', 'IV'")
        if key in names:
            raise ModelError(f"cases: case {key} is given twice")
        names.append(key)
    speed = limits.speed(speed)
    fs = check_rate(limits.rate(fs, "fs"), "Wk", "fs")  # the table holds weighted metrics
    duration = limits.duration(duration)
    valve9_area(valve9)
    solver = _check_solver(solver)
    road = _check_road(road)
    p = _base_params(params)
    from ..model.checks import check_inputs
    from ..model.configuration import _model_kind
    from ..model import delay_base
    from ..road import wheel_inputs

    kind = _model_kind(model)
    # (the spatial model's outputs are larger: sized as such)
    _check_size(road, speed, p, duration, fs, _columns(None, True, kind), runs=len(names), model=kind)
    # the checks that do not depend on the case, once before the runs (a too-long duration,
    # a run that never reaches the road): one error, not one per case
    with warnings.catch_warnings():  # its warnings come with each run
        warnings.simplefilter("ignore", PlausibilityWarning)
        check_inputs(road, speed, duration, delay_base(p), fs, kind, stacklevel=3)
    if not hasattr(road, "front"):  # a profile or track, not ready wheel inputs
        wheel_inputs(road, speed, delay_base(p), duration=duration, dt=1.0 / fs)

    def run(case):
        t0 = time.perf_counter()
        try:
            res = simulate(p, road, speed, case=case, valve9=valve9, duration=duration, fs=fs,
                           solver=solver, model=model)
            return case, res, res.comfort(), "", time.perf_counter() - t0
        except TractorRideError as exc:  # recorded, the other cases go on
            return case, None, {}, f"{type(exc).__name__}: {exc}", time.perf_counter() - t0

    with ThreadPoolExecutor(max_workers=min(4, max(1, len(names)))) as pool:
        out = list(pool.map(run, names))
    rows, responses = [], {}
    for case, res, met, err, sec in out:
        extra = {k: float(v) for k, v in met.items() if k not in METRICS}
        row = {"case": case, **{m: float(met.get(m, math.nan)) for m in table_metrics(model)},
               **extra}
        row.update(status="ok" if res is not None else "error", error=err, seconds=sec)
        rows.append(row)
        if res is not None:
            responses[case] = res
    if not responses:
        failed = {case: err for case, _, _, err, _ in out}
        raise StudyError("every case failed: " + "; ".join(f"case {c}: {e}" for c, e in failed.items()),
                         failed)
    table = pd.DataFrame(rows).set_index("case")
    meta = {"speed": speed, "valve9": valve9, "road": getattr(road, "name", None),
            "duration": duration, "fs": fs, "params": p, "model": model,
            "runs": {c: r.meta for c, r in responses.items()}}
    return CasesResult(table, paper_table2(), responses, meta)
