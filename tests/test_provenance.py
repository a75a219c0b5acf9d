"""Provenance: ``res.meta`` records what produced a run; every ``--out`` holds a manifest that
loads again and one copy of each table in the chosen format, named per command so that
commands share a folder."""

from __future__ import annotations

import hashlib
import tomllib

import numpy as np
import pandas as pd
import pytest

import tractor_ride as tr
from tractor_ride import cli, provenance
from tractor_ride.errors import ParameterError

SHORT = ["--road", "iso8608:C:10:1", "--duration", "3", "--fs", "200"]  # both axles on the road, fs above Wk's 179 Hz


def run(capsys, *argv):
    code = cli.main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def test_simulate_records_its_inputs_in_meta(tmp_path):
    road = tr.road.iso8608("D", length=12.0, seed=4)
    road.to_csv(tmp_path / "road.csv")
    road = tr.road.load_profile(tmp_path / "road.csv")
    p = tr.default_params().replace(**{"strut.accumulator_a_volume": "0.6 L"})
    res = tr.simulate(p, road, "7.2 km/h", case="IV", valve9="3 mm", duration=2.5, fs=100.0)
    m = res.meta
    assert m["params"] == p.replace(**{"strut.valve9_area": "3 mm"})  # valve 9 in the set
    assert m["speed"] == pytest.approx(2.0) and m["case"] == "IV"
    assert m["valve9"] == "3 mm" and m["valve9_area"] == pytest.approx(np.pi * 0.003 ** 2 / 4)
    assert m["fs"] == 100.0 and m["duration"] == pytest.approx(2.5)
    assert m["version"].startswith(tr.__version__) and m["created"].endswith("Z")
    assert m["solver"]["method"] in ("dopri5", "ark4") and m["solver"]["rtol"] > 0
    info = m["road_info"]
    assert info["source"] == str(tmp_path / "road.csv") and info["points"] == road.distance.size
    # the road's hash, recomputed independently from its ordinates
    h = hashlib.sha256(b"Profile")
    for a in (road.distance, road.elevation):
        h.update(np.ascontiguousarray(a, dtype=np.float64).tobytes())
    assert info["sha256"] == h.hexdigest()
    inputs = provenance.run_inputs(m)
    assert inputs["valve9"] == "3 mm" and inputs["solver"]["used"]["method"] == m["solver"]["method"]


def test_every_out_holds_a_manifest_that_loads_and_one_table_format(capsys, tmp_path):
    pfile = tmp_path / "p.toml"
    pfile.write_text('[strut]\naccumulator_a_volume = "0.7 L"\n')
    out = tmp_path / "shared"
    commands = [
        ["simulate", *SHORT, "--params", pfile, "--valve9", "3 mm", "--no-figures"],
        ["cases", *SHORT, "--cases", "II,IV", "--no-figures"],
        ["sweep", *SHORT, "--vary", "strut.accumulator_volume=0.4L,0.6L", "--valve9", "closed",
         "--no-figures"],
        ["modes"], ["road", "generate", "--length", "20 m", "--no-figures"],
        ["identify", "drop", "sample", "--no-figures"], ["params", "--params", pfile],
    ]
    for argv in commands:
        code, _, err = run(capsys, *argv, "--out", out)
        assert code == 0, (argv, err)
    names = sorted(f.name for f in out.iterdir() if not f.name.startswith("."))
    # one manifest per command; each table once (CSV, the default); nothing overwritten
    for stem in ("simulate", "cases", "sweep", "modes", "road_generate", "identify_drop", "params"):
        assert f"{stem}_manifest.toml" in names, names
    assert not [n for n in names if n.endswith(".parquet")]
    assert [n for n in names if n.endswith(".sqlite")] == ["sweep.sqlite"]
    tables = [n for n in names if n.endswith(".csv")]
    assert set(tables) == {"simulate_response.csv", "simulate_metrics.csv", "cases.csv",
                           "cases_comparison.csv", "sweep.csv", "modes.csv",
                           "road_generate_summary.csv", "road_generate.csv", "identify_drop.csv"}
    manifest = tomllib.loads((out / "simulate_manifest.toml").read_text())["manifest"]
    inputs = manifest["inputs"]
    assert manifest["command"] == "simulate" and manifest["version"].startswith(tr.__version__)
    assert manifest["argv"][0] == "simulate" and manifest["created"].endswith("Z")
    assert inputs["valve9"] == "3 mm" and inputs["case"] == "IV" and inputs["speed"] == 2.0
    assert inputs["fs"] == 200.0 and inputs["duration"] == 3.0
    assert len(inputs["road"]["sha256"]) == 64 and inputs["road"]["generator"]["road_class"] == "C"
    assert inputs["solver"]["used"]["rtol"] > 0
    assert set(manifest["files"]) == {"simulate_response.csv", "simulate_metrics.csv"}
    # the manifest is a parameter file of the run's parameters (valve 9 included)
    loaded = tr.load_params(out / "simulate_manifest.toml")
    expected = tr.load_params(pfile).replace(**{"strut.valve9_area": "3 mm"})
    assert loaded == expected
    both = provenance.load_manifest(out / "simulate_manifest.toml")
    assert both["params"] == expected and both["manifest"]["command"] == "simulate"
    # the identify manifest names the record and says it is the synthetic sample
    ident = tomllib.loads((out / "identify_drop_manifest.toml").read_text())["manifest"]["inputs"]
    assert ident["synthetic_sample"] is True and ident["mass"] == "1500 kg"
    assert ident["records"][0]["path"].endswith("drop-tyre-synthetic.csv")


def test_format_parquet_writes_parquet_only(capsys, tmp_path):
    code, _, err = run(capsys, "simulate", *SHORT, "--format", "parquet", "--no-figures", "--out",
                       tmp_path)
    assert code == 0, err
    assert sorted(p.name for p in tmp_path.glob("simulate_*")) == [
        "simulate_manifest.toml", "simulate_metrics.parquet", "simulate_response.parquet"]
    df = pd.read_parquet(tmp_path / "simulate_response.parquet")
    assert len(df) == 601  # 3 s at 200 Hz
    code, _, err = run(capsys, "simulate", *SHORT, "--format", "xlsx", "--out", tmp_path)
    assert code == 2 and "--format" in err


def test_a_manifest_that_is_not_one(tmp_path):
    f = tmp_path / "m.toml"
    f.write_text("[strut]\naccumulator_a_volume = 0.0005\n")
    with pytest.raises(ParameterError, match="no \\[manifest\\] table"):
        provenance.load_manifest(f)
    f.write_bytes(b"\xff\xfe not toml")
    with pytest.raises(ParameterError, match=str(f)):
        provenance.load_manifest(f)


def test_a_tracks_strips_and_wheel_inputs_duration_key_its_runs():
    # two tracks of one mean strip (a mirrored track; one without roll) were one road to the
    # store, so a spatial sweep reused the other track's roll; wheel inputs of another
    # duration too
    import dataclasses

    from tractor_ride.provenance import road_sha256
    from tractor_ride.road import Track

    tt = tr.road.iso8608_two_track("C", length=20.0, seed=1)
    flat_roll = Track.from_strips(tt.distance, tt.elevation, tt.elevation)
    mirrored = Track.from_strips(tt.distance, tt.right, tt.left)
    assert len({road_sha256(r) for r in (tt, flat_roll, mirrored)}) == 3
    wi = tr.road.wheel_inputs(tr.road.iso8608("C", length=20.0, seed=1), 2.0, wheelbase=2.5)
    assert road_sha256(wi) != road_sha256(dataclasses.replace(wi, duration=wi.duration / 2))
