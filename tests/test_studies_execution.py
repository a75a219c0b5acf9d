"""Execution: a local Dask cluster of worker processes gives the local numbers bit for bit, and
a study killed part-way (SIGKILL of a real subprocess) resumes without lost or duplicated runs."""

import os
import signal
import sqlite3
import subprocess
import sys
import textwrap
import time

import numpy as np
import pandas as pd
import pytest

import tractor_ride as tr
from tractor_ride import studies

ROAD = tr.road.iso8608("C", length=10, seed=1)
SHORT = dict(duration=3.0, fs=200.0)
P = tr.default_params()
VARY = {"strut.orifice_diameter": ["1.5 mm", "2.4 mm", "3.5 mm"],
        "strut.accumulator_precharge": ["5.5 MPa", "6.5 MPa", "40 MPa"]}  # 40 MPa fails


@pytest.mark.timeout(120)
def test_dask_cluster_of_processes_gives_the_local_numbers(tmp_path):
    distributed = pytest.importorskip("distributed")
    local = studies.sweep(P, ROAD, 1.21, vary=VARY, valve9=["closed", "open"], **SHORT)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  host="127.0.0.1", dashboard_address=None,
                                  silence_logs=50) as cluster:
        seen = []
        remote = studies.sweep(P, ROAD, 1.21, vary=VARY, valve9=["closed", "open"],
                               cluster=cluster.scheduler_address, chunk=3,
                               store=tmp_path / "d.sqlite", progress=lambda d, t: seen.append(d),
                               **SHORT)
        with distributed.Client(cluster) as client:  # a Client is accepted as well
            pids = set(client.run(os.getpid).values())
            again = studies.sweep(P, ROAD, 1.21, vary=VARY, valve9=["closed", "open"],
                                  cluster=client, chunk=4, **SHORT)
            assert client.status == "running"  # a given client is left open
    assert os.getpid() not in pids and len(pids) == 2
    cols = [c for c in local.table.columns if c not in ("seconds", "stored")]
    pd.testing.assert_frame_equal(local.table[cols], remote.table[cols])  # bit-identical
    pd.testing.assert_frame_equal(local.table[cols], again.table[cols])
    assert (local.table.status == "error").sum() == 6  # 3 diameters x 2 valve9 at 40 MPa
    assert seen[-1] == 18
    assert len(studies.Store(tmp_path / "d.sqlite")) == 18


SCRIPT = textwrap.dedent("""
    import sys, time
    import tractor_ride as tr
    from tractor_ride import studies
    road = tr.road.iso8608("C", length=10, seed=1)
    def slow(done, total):  # the driver is slow between commits: the kill lands mid-study
        time.sleep(0.25)
    studies.sweep(tr.default_params(), road, 1.21,
                  vary={"strut.orifice_diameter": [f"{d} mm" for d in (1.0, 1.5, 2.0, 2.4, 3.0, 3.5)],
                        "strut.accumulator_volume": ["0.4 L", "0.6 L", "0.8 L"]},
                  valve9=["closed", "open"], store=sys.argv[1], chunk=2, jobs=1,
                  progress=slow if sys.argv[2] == "slow" else None, duration=3.0, fs=200.0)
""")


@pytest.mark.timeout(120)
def test_killed_study_resumes_with_one_row_per_point(tmp_path):
    db = tmp_path / "kill.sqlite"
    script = tmp_path / "study.py"
    script.write_text(SCRIPT)
    env = {**os.environ, "MPLBACKEND": "Agg"}
    proc = subprocess.Popen([sys.executable, str(script), str(db), "slow"], env=env)
    deadline = time.monotonic() + 60
    n = 0
    while time.monotonic() < deadline:
        time.sleep(0.1)
        if db.exists():
            try:
                with sqlite3.connect(db, timeout=5) as con:
                    n = con.execute("SELECT COUNT(*) FROM runs").fetchone()[0]
            except sqlite3.OperationalError:
                continue
            if n >= 6:
                break
        assert proc.poll() is None, "study finished before it could be killed"
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    with sqlite3.connect(db) as con:
        before = dict(con.execute("SELECT hash, metrics FROM runs").fetchall())
    assert 6 <= len(before) < 36, len(before)
    # restart: only the missing points are computed
    out = subprocess.run([sys.executable, str(script), str(db), "fast"], env=env, timeout=90)
    assert out.returncode == 0
    with sqlite3.connect(db) as con:
        rows = con.execute("SELECT hash, metrics, status FROM runs").fetchall()
    assert len(rows) == 36 and len({r[0] for r in rows}) == 36
    assert all(r[2] == "ok" for r in rows)
    after = {h: m for h, m, _ in rows}
    assert all(after[h] == m for h, m in before.items())  # committed runs were not redone
    # and the store holds exactly the runs of a clean study
    clean = studies.sweep(P, ROAD, 1.21,
                          vary={"strut.orifice_diameter": [f"{d} mm" for d in (1.0, 1.5, 2.0, 2.4, 3.0, 3.5)],
                                "strut.accumulator_volume": ["0.4 L", "0.6 L", "0.8 L"]},
                          valve9=["closed", "open"], **SHORT)
    stored = studies.Store(db).load().set_index("hash")
    assert set(stored.index) == set(clean.table.hash)
    np.testing.assert_array_equal(stored.loc[clean.table.hash, "seat_wk_rms"].to_numpy(),
                                  clean.table.seat_wk_rms.to_numpy())


def test_the_local_executor_keeps_a_chunk_more_in_flight_than_the_cores_it_feeds():
    # so that the core's threads do not wait while every chunk is in its Python-side metrics,
    # and not more than three (each chunk in flight holds its runs' histories)
    from tractor_ride.studies.executor import LocalExecutor

    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    assert LocalExecutor().jobs == (2 if cores == 1 else 3)
    assert LocalExecutor(1).jobs == 1 and LocalExecutor(5).jobs == 5
    assert LocalExecutor().default_chunk(1000) == max(2 * cores, 8)
