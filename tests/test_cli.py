"""The ``tractor-ride`` command: every subcommand end to end on small inputs, and bad input.

Runs in-process through ``cli.main([...])`` (fast) and once through the installed console
script (subprocess). Short roads and runs: a 10 m ISO 8608 road, 2 s at 200 Hz.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import tractor_ride as tr
from tractor_ride import cli, studies

ROAD = "iso8608:C:10:1"
SHORT = ["--road", ROAD, "--duration", "2", "--fs", "200"]


def run(capsys, *argv):
    """Run the command in-process; returns (exit code, stdout, stderr)."""
    code = cli.main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def assert_one_line_error(code, err, *, expected_code=1, contains=None):
    assert code == expected_code, err
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) == 1, f"expected one line on stderr, got:\n{err}"
    assert lines[0].startswith("tractor-ride"), lines[0]
    assert "error:" in lines[0]
    assert "Traceback" not in err
    if contains:
        assert contains.lower() in lines[0].lower(), lines[0]


# ---------------------------------------------------------------------------------------------
# help

SUBCOMMANDS = ["simulate", "cases", "sweep", "optimise", "identify", "modes", "road", "params",
               "report", "demo"]


@pytest.mark.parametrize("sub", SUBCOMMANDS)
def test_help_of_every_subcommand(capsys, sub):
    code, out, _ = run(capsys, sub, "--help")
    assert code == 0
    assert out.startswith(f"usage: tractor-ride {sub}")


def test_top_level_help_lists_all_subcommands(capsys):
    code, out, _ = run(capsys, "--help")
    assert code == 0
    for sub in SUBCOMMANDS:
        assert sub in out


def test_no_subcommand_is_a_usage_error(capsys):
    code, _, err = run(capsys)
    assert code == 2
    assert "usage" in err


#: The options each command offers, and some it must not (they would be ignored).
OFFERED = {
    "simulate": ("--params", "--road", "--speed", "--case", "--valve9", "--duration", "--fs",
                 "--out", "--format", "--no-figures"),
    "cases": ("--params", "--road", "--speed", "--valve9", "--duration", "--fs", "--cases"),
    "sweep": ("--params", "--road", "--speed", "--case", "--valve9", "--cluster", "--jobs",
              "--retry-failed", "--format"),
    "optimise": ("--params", "--road", "--speed", "--cluster", "--jobs", "--retry-failed"),
    "modes": ("--params", "--speed", "--case", "--valve9", "--out"),
    "report": ("--params", "--road", "--speed", "--valve9", "--hours", "--validation"),
    "demo": ("--duration", "--fs", "--out"),
    "identify": ("--mass", "--test-speed", "--band", "--method", "--out", "--format"),
}
NOT_OFFERED = {
    "cases": ("--case", "--cluster"), "modes": ("--road", "--duration", "--fs"),
    "report": ("--case", "--no-figures"), "demo": ("--case", "--road", "--speed", "--params"),
    "identify": ("--params", "--road"), "params": ("--no-figures", "--format", "--road"),
    "road": ("--params", "--speed"),
}


def test_each_command_offers_the_options_that_apply(capsys):
    for sub, opts in OFFERED.items():
        _, out, _ = run(capsys, sub, "--help")
        for opt in opts:
            assert opt in out, (sub, opt)
    for sub, opts in NOT_OFFERED.items():
        _, out, _ = run(capsys, sub, "--help")
        for opt in opts:
            assert f"{opt} " not in out and f"{opt}\n" not in out, (sub, opt)


def test_help_states_each_default_once(capsys):
    # the help used to print "(default 2) (default: None)": each default is stated once now
    for sub in SUBCOMMANDS:
        _, out, _ = run(capsys, sub, "--help")
        assert "(default:" not in out and "None" not in out, sub


# ---------------------------------------------------------------------------------------------
# subcommands end to end


def test_simulate(capsys, tmp_path):
    code, out, err = run(capsys, "simulate", *SHORT, "--case", "III", "--out", tmp_path)
    assert code == 0, err
    assert "seat_acc_z_rms" in out and "case III" in out and "m/s^2" in out
    df = pd.read_csv(tmp_path / "simulate_response.csv")
    assert len(df) == 401 and "seat_acc_z" in df.columns
    metrics = pd.read_csv(tmp_path / "simulate_metrics.csv", index_col=0)
    assert metrics.loc["seat", "value"] > 0 and metrics.loc["seat_vdv", "unit"] == "m/s^1.75"
    # one copy of each table, in one format: no Parquet or SQLite copies beside the CSV
    assert not list(tmp_path.glob("*.parquet")) and not list(tmp_path.glob("*.sqlite"))
    assert (tmp_path / "simulate_figure10.png").stat().st_size > 10_000
    assert (tmp_path / "simulate_figure11.png").is_file()
    manifest = tomllib.loads((tmp_path / "simulate_manifest.toml").read_text())["manifest"]
    assert manifest["command"] == "simulate" and manifest["inputs"]["case"] == "III"
    assert "simulate_response.csv" in manifest["files"]


def test_simulate_valve9_and_params_file(capsys, tmp_path):
    pfile = tmp_path / "p.toml"
    pfile.write_text('[strut]\naccumulator_a_volume = "0.7 L"\n')
    code, _, err = run(capsys, "simulate", *SHORT, "--valve9", "3 mm", "--params", pfile,
                       "--out", tmp_path / "o", "--no-figures")
    assert code == 0, err
    assert not (tmp_path / "o" / "figure10.png").exists()


def test_cases(capsys, tmp_path):
    code, out, err = run(capsys, "cases", *SHORT, "--cases", "I,IV", "--out", tmp_path,
                         "--no-figures")
    assert code == 0, err
    assert "model" in out and "paper" in out and "SEAT" in out
    table = pd.read_csv(tmp_path / "cases.csv", index_col=0)
    assert list(table.index) == ["I", "IV"]
    assert (table["status"] == "ok").all()
    assert (tmp_path / "cases_comparison.csv").is_file()
    assert tr.load_params(tmp_path / "cases_manifest.toml") == tr.default_params()


def test_sweep_vary_writes_its_table_and_store_and_resumes(capsys, tmp_path):
    args = ["sweep", *SHORT, "--vary", "strut.accumulator_volume=0.3L,0.7L",
            "--valve9", "closed,open", "--out", tmp_path, "--format", "parquet"]
    code, out, err = run(capsys, *args)
    assert code == 0, err
    assert "4 points" in out
    assert "4/4" in err  # the progress bar, on stderr
    table = pd.read_parquet(tmp_path / "sweep.parquet")
    assert len(table) == 4 and set(table["valve9"]) == {"closed", "open"}
    assert (table["status"] == "ok").all()
    assert not (tmp_path / "sweep.csv").exists()
    assert len(studies.Store(tmp_path / "sweep.sqlite").load()) == 4
    assert (tmp_path / "sweep.png").is_file()
    code, _, err = run(capsys, *args, "--no-figures")  # again: all from the store, and said so
    assert code == 0, err
    assert "resuming: 4 of 4 runs already in" in err
    assert pd.read_parquet(tmp_path / "sweep.parquet")["stored"].all()


def test_sweep_linspace_and_product(capsys, tmp_path):
    # 3 s: at 1 m/s a 2-s run would not leave the 2-m lead-in (refused, test_plausibility.py)
    code, out, err = run(capsys, "sweep", *SHORT, "--vary", "speed=1:2:3", "--valve9", "closed",
                         "--out", tmp_path, "--no-figures", "--jobs", "1", "--duration", "3")
    assert code == 0, err
    assert sorted(pd.read_csv(tmp_path / "sweep.csv")["speed"]) == [1.0, 1.5, 2.0]


def test_sweep_preset(capsys, tmp_path):
    code, out, err = run(capsys, "sweep", "--preset", "figure15", *SHORT, "--out", tmp_path)
    assert code == 0, err
    table = pd.read_csv(tmp_path / "sweep.csv")
    assert "strut.orifice_diameter" in table.columns
    assert set(table["valve9"]) == {"closed", "open"}
    assert len(table) == 2 * 16
    assert (tmp_path / "sweep.png").stat().st_size > 10_000


def test_optimise(capsys, tmp_path):
    code, out, err = run(capsys, "optimise", *SHORT, "--vary", "strut.accumulator_volume=0.3L:0.8L",
                         "--vary", "strut.orifice_diameter=1mm:3mm", "--population", "4",
                         "--generations", "2", "--out", tmp_path)
    assert code == 0, err
    assert "Pareto front" in out
    front = pd.read_csv(tmp_path / "optimise_pareto.csv")
    assert len(front) >= 1 and "seat_wk_rms" in front.columns
    assert len(pd.read_csv(tmp_path / "optimise_history.csv")) == 8
    assert (tmp_path / "optimise.sqlite").is_file() and (tmp_path / "optimise_pareto.png").is_file()


def _drop_record(path, k=2.0e5, c=800.0, m=500.0, fs=500.0):
    wn = np.sqrt(k / m)
    zeta = c / (2 * np.sqrt(k * m))
    wd = wn * np.sqrt(1 - zeta ** 2)
    t = np.arange(0, 3.0, 1 / fs)
    acc = np.where(t < 0.2, 0.0, 0.0)
    tt = t - 0.2
    decay = -20.0 * np.exp(-zeta * wn * tt) * np.cos(wd * tt)
    acc = np.where(t >= 0.2, decay, 0.0) + np.random.default_rng(0).normal(0, 0.01, t.size)
    pd.DataFrame({"time [s]": t, "acc [m/s^2]": acc}).to_csv(path, index=False)
    return k, c


def test_identify_drop_writes_toml_for_params(capsys, tmp_path):
    rec = tmp_path / "drop.csv"
    k, c = _drop_record(rec)
    code, out, err = run(capsys, "identify", "drop", rec, "--mass", "500 kg", "--target",
                         "tyre_front", "--out", tmp_path / "o")
    assert code == 0, err
    assert "stiffness" in out
    toml = tomllib.loads((tmp_path / "o" / "identify_drop.toml").read_text())
    assert toml["tyre_front"]["stiffness"] == pytest.approx(k, rel=0.05)
    p = tr.load_params(tmp_path / "o" / "identify_drop.toml")
    assert p["tyre_front.damping"] == pytest.approx(c, rel=0.2)


def test_identify_base_and_longitudinal(capsys, tmp_path):
    fs, m, k, c = 500.0, 80.0, 4.0e4, 600.0
    records = []
    rng = np.random.default_rng(1)
    for i, f in enumerate([4.1, 5.07, 6.13, 7.03, 7.9]):
        w = 2 * np.pi * f
        h = (k + 1j * w * c) / (k - m * w ** 2 + 1j * w * c)
        t = np.arange(0, 4.0, 1 / fs)
        base = np.sin(w * t + 0.3) + rng.normal(0, 1e-3, t.size)
        mass = np.abs(h) * np.sin(w * t + 0.3 + np.angle(h)) + rng.normal(0, 1e-3, t.size)
        path = tmp_path / f"step{i}.csv"
        pd.DataFrame({"time [s]": t, "base [m/s^2]": base, "mass [m/s^2]": mass}).to_csv(
            path, index=False)
        records.append(path)
    code, out, err = run(capsys, "identify", "base", *records, "--mass", m, "--target", "seat",
                         "--out", tmp_path / "b", "--no-figures")
    assert code == 0, err
    toml = tomllib.loads((tmp_path / "b" / "identify_base.toml").read_text())
    assert toml["seat"]["stiffness"] == pytest.approx(k, rel=0.02)

    v, C, sigma = 2.0, 6.0e4, 0.3
    t = np.arange(0, 5.0, 1 / 200.0)
    slip = 0.02 * np.sin(2 * np.pi * 0.8 * t) + 0.01 * np.sin(2 * np.pi * 3.1 * t)
    tau = sigma / v
    force = np.zeros_like(t)
    for i in range(1, t.size):
        dt = t[i] - t[i - 1]
        force[i] = force[i - 1] + dt / tau * (C * slip[i] - force[i - 1])
    path = tmp_path / "long.csv"
    pd.DataFrame({"time [s]": t, "slip [-]": slip, "force [N]": force}).to_csv(path, index=False)
    code, out, err = run(capsys, "identify", "longitudinal", path, "--test-speed", v, "--out",
                         tmp_path / "l", "--no-figures")
    assert code == 0, err
    assert "relaxation length" in out
    table = pd.read_csv(tmp_path / "l" / "identify_longitudinal.csv", index_col=0)
    assert table.loc["slip stiffness [N]", "value"] == pytest.approx(C, rel=0.05)


def test_modes(capsys, tmp_path):
    code, out, err = run(capsys, "modes", "--case", "IV", "--out", tmp_path)
    assert code == 0, err
    assert "|lambda|/2pi [Hz]" in out and "undamped (K, M) [Hz]" in out
    df = pd.read_csv(tmp_path / "modes.csv", index_col=0)
    assert tomllib.loads((tmp_path / "modes_manifest.toml").read_text())["manifest"]["inputs"]["case"] == "IV"
    assert len(df) >= 5 and (df["|lambda|/2pi [Hz]"] > 0).all() and (df["undamped (K, M) [Hz]"] > 0).all()
    assert (df["Im(lambda)/2pi [Hz]"] <= df["|lambda|/2pi [Hz]"]).all()
    assert (tmp_path / "modes.png").is_file()


def test_road_generate_inspect_estimate(capsys, tmp_path):
    code, out, err = run(capsys, "road", "generate", "--class", "D", "--length", "50 m",
                         "--seed", "3", "--out", tmp_path)
    assert code == 0, err
    assert "ISO 8608 class" in out
    prof = tr.road.load_profile(tmp_path / "road_generate.csv")
    assert prof.length == pytest.approx(50.0)
    code, out, err = run(capsys, "road", "inspect", tmp_path / "road_generate.csv", "--out",
                         tmp_path)  # the same folder: the files of each action apart
    assert code == 0, err
    assert (tmp_path / "road_inspect.png").is_file() and (tmp_path / "road_inspect_psd.png").is_file()
    assert (tmp_path / "road_generate.png").is_file()
    # the road may also come after an option (argparse leaves it over: the command takes it)
    code, out, err = run(capsys, "road", "inspect", "--out", tmp_path / "i", "--no-figures",
                         "synthetic-35m")
    assert code == 0, err
    assert (tmp_path / "i" / "road_inspect_summary.csv").is_file()
    # a two-strip ISO 8608 road: both strips in the file
    code, out, err = run(capsys, "road", "generate", "--class", "C", "--length", "40",
                         "--track-width", "1500 mm", "--out", tmp_path / "t", "--no-figures")
    assert code == 0, err
    two = tr.road.load_track(tmp_path / "t" / "road_generate.csv")
    head = (tmp_path / "t" / "road_generate.csv").read_text().splitlines()[:12]
    assert "# track_width = 1.5" in head and "# coherence = isotropic" in head
    assert not np.allclose(two.left, two.right)
    code, out, err = run(capsys, "road", "estimate", "synthetic-100m", "--out", tmp_path / "e")
    assert code == 0, err
    assert "left, right" in out
    fit = pd.read_csv(tmp_path / "e" / "road_estimate_summary.csv", index_col=0)
    assert fit.loc["ISO 8608 class", "value"] in list("ABCDEFGH")
    # a generated road is a valid --road for a run
    code, _, err = run(capsys, "simulate", "--road", tmp_path / "road_generate.csv", "--duration",
                       "1", "--fs", "100", "--out", tmp_path / "s", "--no-figures")
    assert code == 0, err


def test_params_dump_is_the_full_commented_set(capsys, tmp_path):
    code, out, err = run(capsys, "params")
    assert code == 0, err
    assert out.lstrip().startswith("#")
    data = tomllib.loads(out)
    flat = {f"{s}.{k}" for s, d in data.items() for k in d}
    assert flat == set(tr.params.SCHEMA)
    code, out, _ = run(capsys, "params", "--out", tmp_path)
    assert code == 0 and (tmp_path / "params.toml").is_file()
    assert tr.load_params(tmp_path / "params.toml") == tr.default_params()


def test_params_validate(capsys, tmp_path):
    good = tmp_path / "good.toml"
    good.write_text('[strut]\naccumulator_a_precharge = "5 MPa"\n')
    code, out, err = run(capsys, "params", "--validate", good)
    assert code == 0, err
    assert "valid" in out and "1 changed" in out and "strut.accumulator_a_precharge" in out


def test_report_with_sweep(capsys, tmp_path):
    code, _, err = run(capsys, "sweep", *SHORT, "--vary", "strut.accumulator_volume=0.3L,0.7L",
                       "--out", tmp_path / "sw", "--no-figures")
    assert code == 0, err
    code, out, err = run(capsys, "report", *SHORT, "--sweep", tmp_path / "sw" / "sweep.csv",
                         "--sweep", tmp_path / "sw" / "sweep.sqlite", "--out", tmp_path / "r")
    assert code == 0, err
    report = tmp_path / "r" / "report.html"
    assert f"report: {report.resolve()}" in out
    text = report.read_text()
    assert text.count("data:image/png;base64,") == 8  # Table 2, Fig. 10, 11, road x2, modes, 2 sweeps
    assert "Sweep sweep" in text


def test_demo_prints_table_and_report_path(capsys, tmp_path, monkeypatch):
    # the demo's own settings (2 m/s, synthetic-100m, all four cases), shortened for the test
    code, out, err = run(capsys, "demo", "--duration", "3", "--fs", "200", "--out", tmp_path)
    assert code == 0, err
    assert "synthetic-100m" in out and "2 m/s" in out
    for case in ("I", "II", "III", "IV"):
        assert f" {case} " in out
    assert f"report: {(tmp_path / 'demo_report.html').resolve()}" in out
    assert (tmp_path / "demo_report_cases.csv").is_file()
    assert (tmp_path / "demo_report_manifest.toml").is_file()


# ---------------------------------------------------------------------------------------------
# bad input: one line, non-zero


BAD = [
    (["simulate", "--road", "no-such-road"], 1, "no-such-road"),
    (["simulate", "--road", "iso8608:Z:10"], 1, None),
    (["simulate", "--params", "missing.toml", *SHORT], 1, "missing.toml"),
    (["simulate", "--valve9", "3 parsecs", *SHORT], 1, "valve"),
    (["simulate", "--speed", "-1", *SHORT], 1, "speed"),
    (["simulate", "--speed", "fast", *SHORT], 1, "speed"),
    (["simulate", "--case", "V"], 2, "case"),
    (["no-such-command"], 2, "no-such-command"),
    (["sweep", *SHORT], 1, "nothing to vary"),
    (["sweep", "--vary", "strut.accumulator_volume", *SHORT], 1, "--vary"),
    (["sweep", "--vary", "no.such_parameter=1,2", *SHORT], 1, "no.such_parameter"),
    (["sweep", "--preset", "figure99"], 2, "figure99"),
    (["optimise", "--vary", "strut.accumulator_volume=0.3L", *SHORT], 1, "--vary"),
    (["optimise", "--objectives", "comfort", *SHORT], 1, "objectives"),
    (["identify", "drop", "missing.csv", "--mass", "500"], 1, "missing.csv"),
    (["road", "inspect"], 2, "road inspect"),
    (["road", "generate", "--class", "Q"], 1, None),
    (["params", "--validate", "missing.toml"], 1, "missing.toml"),
    (["report", "--sweep", "missing.csv", *SHORT], 1, "missing.csv"),
]


@pytest.mark.parametrize("argv,expected,contains", BAD, ids=[" ".join(b[0][:3]) for b in BAD])
def test_bad_input_gives_one_line_error(capsys, tmp_path, monkeypatch, argv, expected, contains):
    monkeypatch.chdir(tmp_path)
    code, _, err = run(capsys, *argv, *(["--out", tmp_path / "o"] if expected == 1 and
                                        argv[0] not in ("params",) else []))
    assert_one_line_error(code, err, expected_code=expected, contains=contains)


def test_bad_parameter_file_names_the_key(capsys, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[strut]\naccumulator_a_volum = 0.5\n")
    code, _, err = run(capsys, "params", "--validate", bad)
    assert_one_line_error(code, err, contains="accumulator_a_volum")
    bad.write_text('[strut]\naccumulator_a_volume = "-1 L"\n')
    code, _, err = run(capsys, "simulate", "--params", bad, *SHORT, "--out", tmp_path / "o")
    assert_one_line_error(code, err, contains="accumulator_a_volume")


# ---------------------------------------------------------------------------------------------
# the installed console script


def _console_script():
    exe = Path(sys.executable).with_name("tractor-ride")
    return str(exe) if exe.exists() else shutil.which("tractor-ride")


def test_console_script(tmp_path):
    exe = _console_script()
    assert exe, "the tractor-ride console script is not installed (pip install -e .)"
    env = {**os.environ, "MPLBACKEND": "Agg"}
    ok = subprocess.run([exe, "simulate", *SHORT, "--out", str(tmp_path), "--no-figures"],
                        capture_output=True, text=True, env=env, timeout=120)
    assert ok.returncode == 0, ok.stderr
    assert "seat_acc_z_rms" in ok.stdout and (tmp_path / "simulate_response.csv").is_file()
    bad = subprocess.run([exe, "simulate", "--road", "nowhere.csv"], capture_output=True,
                         text=True, env=env, timeout=120, cwd=tmp_path)
    assert bad.returncode == 1
    assert_one_line_error(bad.returncode, bad.stderr, contains="nowhere.csv")


# ---------------------------------------------------------------------------------------------
# the progress bar


class _Stream:
    def __init__(self, tty):
        self.tty, self.text = tty, ""

    def isatty(self):
        return self.tty

    def write(self, s):
        self.text += s

    def flush(self):
        pass


def test_progress_bar_on_a_terminal_redraws_in_place():
    from tractor_ride.progress import ProgressBar

    s = _Stream(tty=True)
    bar = ProgressBar("sweep", stream=s, width=10)
    for i in range(5):
        bar(i, 4)
    assert s.text.count("\r") == 5 and s.text.endswith("\n")
    assert "sweep [##########] 4/4 100%" in s.text


def test_progress_bar_in_a_log_is_short_and_quiet_is_silent():
    from tractor_ride.progress import ProgressBar

    s = _Stream(tty=False)
    bar = ProgressBar("x", stream=s)
    for i in range(101):
        bar(i, 100)
    lines = s.text.splitlines()
    assert len(lines) == 11 and lines[-1].startswith("x [") and "100/100" in lines[-1]
    q = _Stream(tty=True)
    bar = ProgressBar("x", stream=q, enabled=False)
    bar(1, 2)
    bar.close()
    assert q.text == ""
