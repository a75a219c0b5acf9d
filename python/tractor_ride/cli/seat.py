"""The ``tractor-ride seat`` command: the seat bench (docs/model.md section 17)."""

from __future__ import annotations

from .common import _format, _manifest, _out, _params, _print_table, _save_figure, _say, _value, _write_table


def _table_arg(args):
    """The bench's table of ``--input``: a laboratory input's name, ``sweep:F0:F1:AMP``, or a
    record CSV (``time [s]`` and one acceleration column, or ``--channel``)."""
    from pathlib import Path

    from ..comfort.records import load_record
    from ..errors import ParameterError, UsageError
    from ..seat import INPUTS

    spec = args.input or "ag1"
    if spec in INPUTS:
        return spec
    if spec.startswith("sweep:"):
        parts = spec.split(":")[1:]
        if len(parts) != 3:
            raise UsageError(f"--input {spec!r}: write sweep:F0:F1:AMPLITUDE ('sweep:0.5:10:1')")
        return ("sweep", _value(parts[0]), _value(parts[1]), _value(parts[2]))
    if Path(spec).is_file():
        from ..model.channels import UNITS

        # a table of tractor-ride simulate names its channels without their units
        t, channels = load_record(spec, known_units=UNITS)
        name = args.channel or (next(iter(channels)) if len(channels) == 1 else None)
        if name is None or name not in channels:
            raise ParameterError(f"--input {spec}: give --channel, one of {', '.join(channels)}")
        return (t, channels[name])
    raise ParameterError(f"--input {spec!r}: a laboratory input ({', '.join(INPUTS)}), "
                         f"sweep:F0:F1:AMPLITUDE, or a record file (CSV, 'time [s]' and an "
                         f"acceleration in m/s^2)")


def cmd_seat(args) -> int:
    import numpy as np
    import pandas as pd

    import tractor_ride as tr
    from ..errors import UsageError

    out, fmt = _out(args, "seat"), _format(args)
    params = _params(args)
    if args.suspension:
        params = params.replace(**{"seat.model": "suspension"})
    human = None
    if args.human:
        if args.human not in tr.seat.MODELS:
            raise UsageError(f"--human {args.human!r}: allowed {', '.join(tr.seat.MODELS)}")
        fraction = _value(args.moving_fraction) if args.moving_fraction else None
        human = tr.seat.one_dof(args.human, params["seat.driver_mass"], moving_fraction=fraction)
    elif args.moving_fraction:
        raise UsageError("--moving-fraction needs --human MODEL")
    res = tr.seat.bench(params, _table_arg(args), duration=_value(args.duration or "60 s"),
                        fs=_value(args.fs or "200 Hz"), seed=args.seed or 0, human=human,
                        seat_mass=_value(args.seat_mass) if args.seat_mass else 0.0)
    limit = _value(args.limit) if args.limit else tr.seat.EEC_78_764_LIMIT
    s = res.summary()
    summary = pd.DataFrame({"value": [s["seat_factor"], s["seat_wk_rms"], s["table_wk_rms"],
                                      s["resonance_frequency"], s["resonance_transmissibility"],
                                      s["impacts"], limit, "pass" if res.passes(limit) else "fail"]},
                           index=pd.Index(["SEAT [-]", "seat a_w (Wk) [m/s^2]", "table a_w (Wk) [m/s^2]",
                                           "resonance [Hz]", "transmissibility at resonance [-]",
                                           "end-stop impacts [-]", "limit [m/s^2]", "verdict"],
                                          name="quantity"))
    _print_table(args, summary, f"seat bench: {res.meta['seat_model']} seat, "
                                f"{res.meta['driver_mass']:g} kg, input {args.input or 'ag1'}:")
    series = pd.DataFrame({"table acc [m/s^2]": res.table, "seat acc [m/s^2]": res.seat,
                           "compression [m]": res.compression, "force [N]": res.force,
                           **{f"{k} acc [m/s^2]": v for k, v in res.bodies.items()}},
                          index=pd.Index(res.time, name="time [s]"))
    f, h = res.transmissibility()
    trans = pd.DataFrame({"|T| [-]": np.abs(h), "phase [deg]": np.degrees(np.angle(h))},
                         index=pd.Index(f, name="frequency [Hz]"))
    files = [_write_table(summary, out, "seat_summary", fmt), _write_table(series, out, "seat_bench", fmt),
             _write_table(trans, out, "seat_transmissibility", fmt)]
    if args.figures:
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(1, 2, figsize=(10, 3.6))
        ax[0].plot(res.time, res.table, lw=0.5, label="table")
        ax[0].plot(res.time, res.seat, lw=0.5, label="seat")
        ax[0].set_xlabel("time [s]")
        ax[0].set_ylabel("acceleration [m/s^2]")
        ax[0].legend(fontsize=8)
        ax[1].plot(f, np.abs(h))
        ax[1].set_xscale("log")
        ax[1].set_xlabel("frequency [Hz]")
        ax[1].set_ylabel("transmissibility |T| [-]")
        fig.tight_layout()
        files.append(_save_figure(args, fig, out / "seat_bench.png"))
    inputs = {"input": args.input or "ag1", **{k: v for k, v in res.meta.items() if k != "table"},
              "table": {k: v for k, v in res.meta["table"].items()}, "limit": limit}
    _manifest(args, out, "seat", inputs, params, files)
    _say(args, f"results: {out}")
    return 0
