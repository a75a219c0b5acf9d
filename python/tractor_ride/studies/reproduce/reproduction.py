"""The reproduction of the paper: the ledger under every reading, the best combination and the
robustness shares, as one result object.

:func:`reproduce` runs the ledger's studies (:mod:`.ledger`) under the default reading, each
reading alone and every combination of the available readings (:mod:`.readings`; one batch,
cached in the store), picks the combination under which the most rows hold, optionally samples
the unpublished inputs (:mod:`.robustness`) and returns a :class:`ReproduceResult`.
"""

from __future__ import annotations

import math
import os
import time
from pathlib import Path
from typing import Callable, Mapping

from .findings import FINDINGS
from .judging import FAILS, HOLDS, NOT_JUDGEABLE, NOT_JUDGED, judge, table2_comparison, verdicts
from .ledger import TABLE2_SPEED, evaluate
from .readings import READINGS, Reading, available, combinations, single_readings

__all__ = ["ReproduceResult", "reproduce", "attach_robustness", "count_results"]


def count_results(results) -> dict:
    """``{"holds", "does not hold", "not judged", "not judgeable"}`` counts of a result column."""
    vals = list(results)
    return {k: sum(1 for v in vals if v == k) for k in (HOLDS, FAILS, NOT_JUDGED, NOT_JUDGEABLE)}


class ReproduceResult:
    """Result of :func:`reproduce`.

    Attributes
    ----------
    table : pandas.DataFrame
        The ledger, indexed by row id: ``section``, ``statement``, ``quantity``,
        ``condition``, ``rule``, ``model`` (the numbers under the default reading),
        ``statistic``, ``result`` ("holds", "does not hold", "not judgeable", "not judged"),
        ``reason``, ``refers_to``, ``contradicts``, ``paper_self`` (the rule on the paper's
        own Table 2), ``best`` (the result under the best combination of readings),
        ``reproduced_by`` (readings alone under which a row that does not hold by default
        holds), ``robust_share`` and ``robust_n`` (share of the robustness samples in which it
        holds, and how many were judged; NaN without sampling).
    table2 : pandas.DataFrame
        Table 2's 28 numbers beside the model's (default reading): ``case``, ``metric``,
        ``paper``, ``model``, ``ratio``, ``log10_ratio``; ``table2_all`` has every reading.
    readings : pandas.DataFrame
        Rows x readings (the default, each reading alone, the best combination): the result.
    summary : pandas.DataFrame
        Per reading evaluated (every combination): rows held, not held, not judged, the median
        ``|log10(model/paper)|`` over Table 2, ``best`` flag.
    robustness : RobustnessResult or None
    data : dict of str to LedgerData
        The model's numbers by reading.
    meta : dict
    params : Params
        The parameter set the ledger ran on (before the readings).
    """

    def __init__(self, table, table2, table2_all, readings, summary, robustness, data, meta,
                 params=None):
        self.params = params
        self.table = table
        self.table2 = table2
        self.table2_all = table2_all
        self.readings = readings
        self.summary = summary
        self.robustness = robustness
        self.data = data
        self.meta = meta

    @property
    def best(self) -> str:
        """Name of the combination of readings under which the most rows hold."""
        return self.meta["best"]

    def counts(self, column: str = "result"):
        """Rows by section and result (a column of :attr:`table`, default ``"result"``)."""
        import pandas as pd

        t = self.table
        order = list(dict.fromkeys(t["section"]))
        return pd.crosstab(t["section"], t[column]).reindex(
            index=order, columns=[HOLDS, FAILS, NOT_JUDGED, NOT_JUDGEABLE], fill_value=0)

    def _tables(self) -> dict:
        out = {"ledger": self.table.reset_index(), "table2": self.table2,
               "table2_readings": self.table2_all, "readings": self.readings.reset_index(),
               "summary": self.summary}
        if self.robustness is not None:
            out["robustness_samples"] = self.robustness.samples
        return out

    def to_csv(self, folder) -> list[Path]:
        """Write every table as ``<name>.csv`` in ``folder`` (created); returns the files."""
        d = Path(folder)
        d.mkdir(parents=True, exist_ok=True)
        files = []
        for name, df in self._tables().items():
            files.append(d / f"{name}.csv")
            df.to_csv(files[-1], index=False)
        return files

    def to_parquet(self, folder) -> list[Path]:
        """Write every table as ``<name>.parquet`` in ``folder`` (needs pyarrow)."""
        from ..store import _parquet_safe

        d = Path(folder)
        d.mkdir(parents=True, exist_ok=True)
        files = []
        for name, df in self._tables().items():
            files.append(d / f"{name}.parquet")
            frame = _parquet_safe(df)
            frame.columns = [str(c) for c in frame.columns]
            frame.to_parquet(files[-1], index=False)
        return files

    def to_markdown(self, **kw) -> str:
        """The ledger as Markdown (:func:`~.markdown.ledger_markdown`)."""
        from .markdown import ledger_markdown

        return ledger_markdown(self, **kw)

    def plot(self, ax=None):
        """Rows held by section and reading (hands off to :mod:`tractor_ride.plots`)."""
        from ...plots.reproduce import plot_ledger

        return plot_ledger(self, ax=ax)

    def __repr__(self) -> str:
        c = count_results(self.table["result"])
        return (f"ReproduceResult({len(self.table)} rows: {c[HOLDS]} hold, {c[FAILS]} do not, "
                f"{c[NOT_JUDGEABLE]} not judgeable; best readings {self.best!r})")


def _readings_list(readings, table, params) -> tuple[list, list, dict]:
    """(readings to run, the single ones among them, unavailable choices)."""
    from ...errors import ParameterError

    tbl = table if table is not None else READINGS
    skipped = available(tbl, params)[1]
    if isinstance(readings, str):
        if readings == "default":
            return [Reading("default")], [Reading("default")], skipped
        singles = single_readings(tbl, params)
        if readings == "single":
            return singles, singles, skipped
        if readings == "all":
            combos = combinations(tbl, params)
            names = {r.name for r in combos}
            run = combos + [r for r in singles if r.name not in names]
            return run, singles, skipped
        raise ParameterError(f"readings = {readings!r}: allowed 'default', 'single', 'all' or a "
                             "list of Reading")
    lst = list(readings)
    if not lst or lst[0].name != "default":
        lst = [Reading("default")] + [r for r in lst if r.name != "default"]
    return lst, lst, skipped


def reproduce(params=None, road=None, *, readings="all", table: Mapping | None = None,
              robustness: int = 0, method: str = "lhs", seed: int = 1, ranges=None,
              grid="ledger", table2_speed: float = TABLE2_SPEED, store=None, cluster=None,
              jobs=None, workers=None, progress: Callable | None = None, duration=None,
              fs: float = 500.0) -> ReproduceResult:
    """The ledger of the paper's findings, under every reading, with robustness shares.

    Parameters
    ----------
    params : Params, mapping, path or None
        Parameter set (None: the CF700 defaults; ``tr.load_params("cf700-table2-fit")`` the
        calibrated set).
    road : Profile or str, optional
        Road of every run, or the name of a built-in track (default ``"synthetic-100m"``).
    readings : {"all", "single", "default"} or sequence of Reading
        ``"all"``: the default, each reading alone and every combination of the available
        readings (the best combination searched among them); ``"single"``: the default and
        each reading alone; ``"default"``: only the model's readings; or a list.
    table : mapping, optional
        A readings table of the shape of :data:`~.readings.READINGS` (default that one).
    robustness : int
        Number of samples of the unpublished inputs (0: none); ``method``, ``seed`` and
        ``ranges`` as for :func:`~.robustness.sample`.
    grid : {"ledger", "preset"} or mapping
        Grids of the sweeps (:data:`~.ledger.GRIDS`).
    table2_speed : float
        Forward speed of Table 2 [m/s] (not stated by the paper).
    store : str or path, optional
        SQLite store of the runs (resumable; robustness needs a path).
    cluster, jobs, workers, progress, duration, fs
        As for :func:`~tractor_ride.studies.sweep`; ``workers`` robustness points in flight;
        ``progress(done, total)`` counts the runs of the ledger, then the robustness points.

    Returns
    -------
    ReproduceResult
    """
    import pandas as pd

    from ...model import _check_road
    from ...road import track
    from ..points import _base_params
    from ..store import package_version

    t0 = time.perf_counter()
    base = _base_params(params)
    road = _check_road(road if road is not None else track("synthetic-100m"))
    run, singles, skipped = _readings_list(readings, table, base)
    data = evaluate(base, road, run, grid=grid, table2_speed=table2_speed, store=store,
                    cluster=cluster, jobs=jobs, progress=progress, duration=duration, fs=fs)
    t_ledger = time.perf_counter() - t0
    res = {r.name: verdicts(data[r.name]) for r in run}
    t2 = {r.name: table2_comparison(data[r.name]) for r in run}
    rows = []
    for r in run:
        c = count_results(v[0] for v in res[r.name].values())
        lg = t2[r.name]["log10_ratio"].abs()
        rows.append({"reading": r.name, "overrides": len(r.overrides), **c,
                     "median_abs_log10": float(lg.median()) if lg.notna().any() else math.nan,
                     "failed_runs": len(data[r.name].errors)})
    summary = pd.DataFrame(rows)
    ranked = summary.sort_values([HOLDS, "overrides", "median_abs_log10"],
                                 ascending=[False, True, True], kind="stable")
    best = str(ranked.iloc[0]["reading"])
    summary["best"] = summary["reading"] == best
    ledger = judge(data["default"], table2_speed=table2_speed, grid=grid)
    ids = list(ledger.index)
    cols = [r.name for r in singles] + ([best] if best not in {r.name for r in singles} else [])
    matrix = pd.DataFrame({name: [res[name][i][0] for i in ids] for name in cols}, index=ids)
    matrix.index.name = "id"
    ledger["best"] = [res[best][i][0] for i in ids]
    rep = []
    for i in ids:
        if res["default"][i][0] == HOLDS:
            rep.append("")
            continue
        rep.append(", ".join(r.name for r in singles[1:] if res[r.name][i][0] == HOLDS))
    ledger["reproduced_by"] = rep
    ledger["robust_share"] = math.nan
    ledger["robust_n"] = 0
    table2_all = pd.concat([t2[r.name].assign(reading=r.name) for r in run], ignore_index=True)
    meta = {"best": best, "readings_run": [r.name for r in run],
            "readings_single": [r.name for r in singles], "unavailable": skipped,
            "road": getattr(road, "name", None), "grid": grid if isinstance(grid, str) else
            "custom", "table2_speed": table2_speed, "robustness": int(robustness),
            "method": method, "seed": seed, "params_changed": base.changed(),
            "version": package_version(), "seconds_ledger": t_ledger,
            "seconds_total": time.perf_counter() - t0,
            "store": os.fspath(store) if isinstance(store, (str, os.PathLike)) else None,
            "duration": duration, "fs": fs, "findings": len(FINDINGS), "grid_spec": grid}
    out = ReproduceResult(ledger, t2["default"], table2_all, matrix, summary, None, data, meta,
                          params=base)
    if robustness:
        attach_robustness(out, int(robustness), ranges=ranges, method=method, seed=seed,
                          store=store, workers=workers, progress=progress)
        out.meta["seconds_total"] = time.perf_counter() - t0
    return out


def attach_robustness(result: ReproduceResult, n: int, *, ranges=None, method: str = "lhs",
                      seed: int = 1, store=None, workers=None, progress: Callable | None = None):
    """Sample the unpublished inputs for a ledger (:func:`~.robustness.robustness`, on the
    ledger's parameters, grid and run settings) and fill its ``robust_share`` and
    ``robust_n`` columns; returns the :class:`~.robustness.RobustnessResult`."""
    from .ranges import RANGES
    from .robustness import robustness as _robust

    m = result.meta
    rob = _robust(result.params, int(n), ranges=ranges or RANGES,
                  method=method, seed=seed, grid=m["grid_spec"], store=store, workers=workers,
                  progress=progress, duration=m["duration"], fs=m["fs"])
    ids = list(result.table.index)
    result.table["robust_share"] = rob.share.reindex(ids).to_numpy()
    result.table["robust_n"] = rob.judged.reindex(ids).fillna(0).astype(int).to_numpy()
    result.robustness = rob
    result.meta.update(robustness=int(n), method=method, seed=seed)
    return rob
