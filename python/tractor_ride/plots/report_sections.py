"""Sections of the report beyond the four-case study: the three-axis exposure of a spatial
run and the ledger of the paper's findings (:mod:`tractor_ride.plots.report` assembles them)."""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from .report import Report

__all__ = ["three_axis_tables", "ledger_section"]


def three_axis_tables(res, daily_duration: float = 8 * 3600.0):
    """The three-axis exposure of a spatial run as tables: per axis (x, y, z) the weighted RMS
    a_w (Wd on x and y, Wk on z) [m/s^2], the health factor k [-], k a_w and A(8) [m/s^2], VDV
    and the daily VDV [m/s^1.75] and SEAT [-]; and the totals (the vector sums, the dominant
    axis' A(8) and daily VDV, the ISO 2631-1 comfort reaction, the 2002/44/EC values reached).

    Parameters
    ----------
    res : tractor_ride.Response
        A spatial run: the readings of accelerometers on the seat pad and the cabin floor
        (``seat_pad_acc_x/y/z``, ``cabin_floor_sensor_acc_x/y/z``, as ``Response.comfort()``
        takes them), or the inertial ``seat_acc_x/y/z``, ``cabin_floor_acc_x/y/z`` of a run
        that did not record those.
    daily_duration : float
        Daily exposure time the run stands for [s].

    Returns
    -------
    (pandas.DataFrame, pandas.DataFrame)
        Per axis, and the totals.
    """
    import pandas as pd

    from ..comfort import AXIS_FACTORS, AXIS_WEIGHTINGS, seat_exposure

    pad = all(f"seat_pad_acc_{ax}" in res.channels for ax in "xyz")
    e = seat_exposure(res.channels, res.fs, daily_duration=daily_duration,
                      seat="seat_pad" if pad else "seat",
                      floor="cabin_floor_sensor" if pad else "cabin_floor")
    m = e.metrics
    k = AXIS_FACTORS["health", "seat"]
    rows = []
    for ax in ("x", "y", "z"):
        rows.append({"axis": ax, "weighting": AXIS_WEIGHTINGS[ax], "a_w [m/s^2]": m[f"seat_{ax}_aw"],
                     "k [-]": k[ax], "k a_w [m/s^2]": k[ax] * m[f"seat_{ax}_aw"],
                     "A(8) [m/s^2]": m[f"a8_{ax}"], "VDV [m/s^1.75]": m[f"seat_{ax}_vdv"],
                     "daily VDV [m/s^1.75]": m[f"vdv_day_{ax}"],
                     "SEAT [-]": m.get(f"seat_{ax}_seat", float("nan"))})
    per_axis = pd.DataFrame(rows).set_index("axis")
    totals = {"a_v comfort (k = 1) [m/s^2]": m["seat_av"],
              "a_v health (k = 1.4, 1.4, 1) [m/s^2]": m["seat_av_health"],
              "A(8), dominant axis [m/s^2]": m["a8"], "dominant axis (A(8))": e.dominant_axis_a8,
              "daily VDV, dominant axis [m/s^1.75]": m["vdv_day"], "dominant axis (VDV)": e.dominant_axis_vdv,
              "daily exposure time [h]": m["daily_duration"] / 3600.0,
              "comfort reaction (ISO 2631-1 C.2.3)": e.comfort_reaction,
              **{f"2002/44/EC {key.replace('_', ' ')} reached": bool(v) for key, v in e.limits.items()}}
    return per_axis, pd.DataFrame({"value": [str(v) if isinstance(v, (str, bool)) else v for v in totals.values()]},
                                  index=pd.Index(list(totals), name="quantity"))


def _spatial_section(rep, res, daily_duration=8 * 3600.0):
    """The report's section of a spatial run: the three-axis exposure, the seat and floor in
    three axes, their PSDs and the roll accelerations."""
    from . import spatial

    m = res.meta
    rep.section("Spatial model: seat vibration in three axes",
                f"Case {m.get('case')} on the spatial model (roll, four wheels on the two strips of "
                f"`{m.get('road')}`, pendulum front axle on two cylinders, cabin on four blocks, seat in "
                f"three directions; docs/model.md sections 12-15) at {m.get('speed')} m/s for "
                f"{res.time[-1]:.0f} s. The exposure is taken from what accelerometers on the seat "
                f"pad and the cabin floor read (docs/model.md section 15). ISO 2631-1 weights "
                f"the seat's x and y by Wd and z by Wk; "
                f"for health each axis takes its factor k and Directive 2002/44/EC the dominant "
                f"axis (a daily exposure of {daily_duration / 3600.0:g} h to this run's vibration).")
    per_axis, totals = three_axis_tables(res, daily_duration)
    rep.table(per_axis, caption="Three-axis exposure on the seat, per axis")
    rep.table(totals, caption="Vector sums, daily exposure and limit values")
    rep.figure(spatial.figure_three_axis(res), "Seat and cabin floor in x, y and z")
    rep.figure(spatial.figure_three_axis_psd(res), "PSD of the seat and the cabin floor in three axes")
    rep.figure(spatial.figure_roll(res), "Roll accelerations of chassis, front axle and cabin")


#: The metrics of the controlled section: name, label.
CONTROL_METRICS = (("seat_wk_rms", "seat a_w (Wk) [m/s^2]"),
                   ("strut_deflection_rms", "strut deflection RMS [mm]"),
                   ("front_tyre_dynamic_load_rms", "front dyn. tyre load RMS [N]"),
                   ("chassis_acc_pitch_rms", "chassis pitch acc. RMS [rad/s^2]"))


def control_table(runs):
    """The controlled runs' metrics against the first run (the passive axle) [SI; the strut in
    mm], and each one's change from it [%]: a row per run."""
    import pandas as pd

    names = list(runs)
    comfort = {n: runs[n].comfort() for n in names}
    ref = comfort[names[0]]
    rows = {}
    for n in names:
        row = {}
        for key, label in CONTROL_METRICS:
            scale = 1e3 if key == "strut_deflection_rms" else 1.0
            row[label] = scale * comfort[n][key]
            row[f"{label.split(' [')[0]} against {names[0]} [%]"] = 100 * (comfort[n][key] / ref[key] - 1)
        rows[n] = row
    return pd.DataFrame.from_dict(rows, orient="index").rename_axis("run")


def control_section(rep, runs) -> None:
    """The report's section of controlled runs (``runs``: label -> Response of case IV on the
    same road, the first the passive axle): their metrics against the passive axle's, and the
    valve commands and strut travel over time."""
    import matplotlib.pyplot as plt

    from ..errors import ParameterError

    first = next(iter(runs.values())).meta
    # one comparison: the same assembly, road and speed, the first run the passive axle
    for name, res in runs.items():
        m = res.meta
        if (m.get("model"), m.get("road"), m.get("speed")) != (first.get("model"), first.get("road"), first.get("speed")):
            raise ParameterError(f"controlled runs: {name!r} is of model {m.get('model')!r} on "
                                 f"{m.get('road')!r} at {m.get('speed')} m/s, the first of "
                                 f"{first.get('model')!r} on {first.get('road')!r} at "
                                 f"{first.get('speed')} m/s: compare runs of one set-up")
    if (first.get("control") or {}).get("law") != "passive":
        raise ParameterError("controlled runs: the first is the passive axle they are compared "
                             "with (tr.control.Passive); it is "
                             f"{(first.get('control') or {}).get('law', 'uncontrolled')!r}")
    described = []
    for name, res in runs.items():
        c = res.meta.get("control") or {}
        gains = ", ".join(f"{k} {v:g}" for k, v in (c.get("gains") or {}).items() if k != "on_off")
        described.append(f"{name}: {c.get('law', 'none')}{f' ({gains})' if gains else ''} at "
                         f"{c.get('rate', 0):g} Hz")
    rep.section("Controlled front axle",
                f"Case IV with proportional valves 5 and 7 in series with the throttles, set by a "
                f"law (docs/model.md section 16), on `{first.get('road')}` at "
                f"{first.get('speed')} m/s; the first row is the passive axle (the valves held "
                f"fully open) the others are compared with. " + "; ".join(described) + ".")
    rep.table(control_table(runs), caption="Controlled against passive")
    fig, axes = plt.subplots(2, 1, figsize=(8, 4.6), sharex=True)
    for name, res in runs.items():
        t = res.time
        axes[0].plot(t, res["strut_deflection"] * 1e3, lw=0.8, label=name)
        rec = res.control
        # the planar strut's valve 5, or the spatial model's left cylinder's
        key = next((k for k in ("valve5", "valve5_left") if rec is not None and k in rec.commands), None)
        if key is not None:
            axes[1].step(rec.time, rec.commands[key], where="post", lw=0.6, label=name)
    axes[0].set_ylabel("strut compression [mm]")
    axes[1].set_ylabel("valve 5 command [-]")
    axes[1].set_xlabel("time [s]")
    for ax in axes:
        ax.set_xlim(0, min(10.0, float(t[-1])))
        if ax.get_legend_handles_labels()[0]:  # (valves held in one piece record no commands)
            ax.legend(fontsize=7)
    fig.tight_layout()
    rep.figure(fig, "Strut travel and the valve commands (the first 10 s)")


def ledger_section(rep: Report, result, *, calibrated=None, figures: bool = True) -> None:
    """Add the section "The paper's findings" of a reproduction ledger to a report.

    Parameters
    ----------
    rep : Report
    result : tractor_ride.studies.reproduce.ReproduceResult
        The ledger (default readings, readings and robustness shares when run).
    calibrated : ReproduceResult, optional
        The ledger of the calibrated set, shown beside it.
    figures : bool
        Draw the counts by section and Table 2's log ratios.
    """
    import pandas as pd

    from . import reproduce as rplots

    t = result.table
    m = result.meta
    c = t["result"].value_counts()
    rep.section("The paper's findings",
                f"Every finding of the paper's section 5 and conclusion, judged on the model "
                f"({len(t)} rows): {c.get('holds', 0)} hold, {c.get('does not hold', 0)} do "
                f"not, {c.get('not judgeable', 0)} cannot be judged (agreement with "
                f"measurements the paper does not publish). Road `{m['road']}`, Table 2 at "
                f"{m['table2_speed']:g} m/s; best combination of readings `{result.best}`. "
                "The rules and their thresholds are in docs/validation.md.")
    counts = result.counts()
    if calibrated is not None:
        counts["holds (calibrated set)"] = calibrated.counts()["holds"]
    rep.table(counts, caption="Rows by section and result (default readings)")
    if figures:
        rep.figure(rplots.plot_ledger(result), "Findings held by section")
        rep.figure(rplots.plot_table2_ratios(result.table2),
                   "Table 2: log10(model / paper) of the 28 numbers")
    rep.heading("Table 2 beside the paper")
    rep.table(result.table2, index=False,
              caption="The paper's 28 numbers, the model's, their ratio and log10 ratio")
    rep.heading("Readings")
    rep.table(result.summary, index=False, caption="Rows held under each reading evaluated")
    if m.get("unavailable"):
        rep.text("Not available in this build (not run): "
                 + ", ".join(f"`{k}`" for k in m["unavailable"]) + ".")
    rep.heading("The ledger")
    cols = ["section", "statement", "quantity", "condition", "rule", "model", "result",
            "paper_self", "best", "reproduced_by", "robust_share"]
    led = t[[k for k in cols if k in t.columns]].copy()
    if calibrated is not None:
        led["calibrated"] = calibrated.table["result"]
    rep.table(pd.DataFrame(led), caption="One row per finding (all columns in ledger.csv)")
