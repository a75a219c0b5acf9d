"""A new user's first minutes: the package and its help answer well under a second,
``python -m tractor_ride`` works, ``make demo`` says what it is doing, the README says how long
the first run takes and how to reach the command, and each identify method has a synthetic
record to try, marked synthetic."""

from __future__ import annotations

import re
import subprocess
import sys
import time
from pathlib import Path

import pytest

import tractor_ride as tr
from tractor_ride import cli
from tractor_ride.errors import ParameterError

ROOT = Path(__file__).resolve().parents[1]


def _best(cmd, repeat=3):
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=60)
        best = min(best, time.perf_counter() - t0)
        assert r.returncode == 0, r.stderr[-1000:]
    return best, r


def test_import_and_help_load_no_heavy_layer():
    # what keeps them fast (the times are measured by benchmarks/startup.py)
    _, r = _best([sys.executable, "-m", "tractor_ride", "--help"], repeat=1)
    assert "simulate" in r.stdout
    # importing the package imports none of its heavy layers
    code = ("import sys, tractor_ride; heavy = [m for m in ('numpy', 'pandas', 'matplotlib', "
            "'scipy', 'tractor_ride._core') if m in sys.modules]; print(heavy)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True).stdout
    assert out.strip() == "[]", out


def test_python_m_tractor_ride_is_the_command(tmp_path):
    r = subprocess.run([sys.executable, "-m", "tractor_ride", "--version"], capture_output=True,
                       text=True, timeout=60)
    assert r.returncode == 0 and r.stdout.strip() == f"tractor-ride {tr.__version__}"
    # in a folder of its own: the command makes its output folder (out/simulate) first
    r = subprocess.run([sys.executable, "-m", "tractor_ride", "simulate", "--speed", "-3",
                        "--road", "nowhere"], capture_output=True, text=True, timeout=60,
                       cwd=tmp_path)
    assert r.returncode == 1 and "Traceback" not in r.stderr and "nowhere" in r.stderr


def test_make_demo_prints_a_line_per_stage_and_the_readme_says_how_long():
    make = (ROOT / "Makefile").read_text()
    stages = re.findall(r'@echo "\[(\d)/4\] (\w[^:]*):', make)
    assert [s for s, _ in stages] == ["1", "2", "3", "4"]
    assert [name for _, name in stages] == ["environment", "dependencies", "Rust core", "study"]
    # cargo's own progress is shown: maturin is not run quietly, pip is (its stage line says)
    assert "maturin develop --release\n" in make and "--quiet" not in make.split("[3/4]")[1].split("demo:")[0]
    readme = (ROOT / "README.md").read_text()
    assert re.search(r"first `make demo` takes [0-9.-]+ minutes", readme) and ".venv/bin/tractor-ride" in readme
    assert "source .venv/bin/activate" in readme and "python -m tractor_ride" in readme


@pytest.mark.parametrize("test,call,truth", [
    ("drop", lambda p: tr.identify.drop_test(p, mass="1500 kg"),
     {"stiffness": 357177.0, "damping": 1789.2}),
    ("base", lambda p: tr.identify.base_excitation(p, mass="75 kg"),
     {"stiffness": 47400.0, "damping": 1473.0}),
    ("longitudinal", lambda p: tr.identify.longitudinal_tyre(p, speed="2 m/s"),
     {"slip_stiffness": 60000.0, "relaxation_length": 0.30}),
])
def test_each_identify_method_has_a_synthetic_sample(test, call, truth, tmp_path):
    path = tr.identify.sample_record(test)
    head = path.read_text().splitlines()[0]
    assert head.startswith("# SYNTHETIC record: not measured")
    assert tr.identify.SAMPLES[test]["truth"] == truth
    res = call(path)
    for k, v in truth.items():  # the reference: the parameters the record was computed from
        assert getattr(res, k) == pytest.approx(v, rel=0.01), k
    # the CLI uses the sample's mass / speed unless given, and its help shows the samples
    assert cli.main(["identify", test, "sample", "--quiet", "--no-figures", "--out",
                     str(tmp_path)]) == 0


def test_identify_help_and_errors_of_the_samples(capsys):
    assert cli.main(["identify", "--help"]) == 0
    out = capsys.readouterr().out
    assert "tractor-ride identify drop sample" in out and "synthetic" in out
    assert "log_decrement" in out and "paper" in out  # offered and accepted
    with pytest.raises(ParameterError, match="sample record 'walk'"):
        tr.identify.sample_record("walk")
    # options of another test do not apply: exit 2, named
    for argv, flag in ((["identify", "drop", "sample", "--test-speed", "2"], "--test-speed"),
                       (["identify", "longitudinal", "sample", "--mass", "5"], "--mass"),
                       (["identify", "base", "sample", "--method", "fit"], "--method"),
                       (["identify", "drop", "sample", "sample"], "further records")):
        assert cli.main(argv) == 2
        err = capsys.readouterr().err
        assert flag in err and "does not apply" in err and "Traceback" not in err
