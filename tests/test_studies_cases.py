"""Cases I-IV beside the paper's Table 2, and the presets of Figures 12-15."""

import math

import numpy as np
import pandas as pd
import pytest

import tractor_ride as tr
from tractor_ride import studies
from tractor_ride.studies.points import SPATIAL_ONLY_METRICS

ROAD = tr.road.iso8608("C", length=10, seed=1)
SHORT = dict(duration=3.0, fs=200.0)


@pytest.fixture(scope="module")
def res():
    return studies.cases(tr.default_params(), ROAD, 1.21, **SHORT)


def test_cases_table_has_the_paper_columns_and_four_rows(res):
    assert list(res.table.index) == ["I", "II", "III", "IV"]
    for c in studies.TABLE2_COLUMNS:
        assert c in res.table.columns
    assert list(res.paper.columns) == list(studies.TABLE2_COLUMNS)
    assert (res.table["status"] == "ok").all()
    assert np.isfinite(res.table[list(studies.TABLE2_COLUMNS)].to_numpy()).all()
    # the strut exists only in case IV
    assert math.isnan(res.table.loc["I", "strut_deflection_rms"])
    assert res.table.loc["IV", "strut_deflection_rms"] > 0
    assert set(res.responses) == {"I", "II", "III", "IV"}


def test_a_table_has_only_the_metrics_its_model_has(res):
    # the planar table: no column that only the spatial model fills, none empty in all cases
    metrics = [c for c in res.table.columns if c in studies.METRICS]
    assert not set(metrics) & set(SPATIAL_ONLY_METRICS)
    assert not res.table[metrics].isna().all().any()
    # the spatial table has them, finite
    road = tr.road.iso8608_two_track("C", length=10, seed=1)
    sp = studies.cases(tr.default_params(), road, 2.0, cases=["IV"], model="Spatial", **SHORT)
    extra = list(SPATIAL_ONLY_METRICS)
    assert np.isfinite(sp.table.loc["IV", extra].to_numpy(dtype=float)).all()


def test_cases_rows_are_the_single_runs(res):
    # each row is exactly the comfort summary of the run of that case (no mixing of cases)
    for case in ("I", "IV"):
        direct = tr.simulate(tr.default_params(), ROAD, 1.21, case=case, valve9="closed",
                             **SHORT).comfort()
        for k, v in direct.items():
            assert res.table.loc[case, k] == v


def test_paper_table2_values_as_printed():
    t = studies.paper_table2()
    assert t.shape == (4, 7)
    assert t.loc["I", "seat_acc_z_rms"] == 2.3942
    assert t.loc["III", "chassis_acc_x_rms"] == 1.40231
    assert t.loc["III", "front_tyre_dynamic_load_rms"] == 12080
    assert t.loc["IV", "seat"] == 1.851
    with open(studies.cases.__globals__["_DATA"]) as f:
        head = f.read(400)
    assert head.startswith("# Table 2") and "Front Axle Hydropneumatic Suspension" in head


def test_comparison_is_the_relative_difference(res):
    rel = res.comparison()
    assert rel.shape == (4, 7)
    m, p = res.table.loc["II", "rear_tyre_dynamic_load_rms"], res.paper.loc["II", "rear_tyre_dynamic_load_rms"]
    assert rel.loc["II", "rear_tyre_dynamic_load_rms"] == pytest.approx((m - p) / p, rel=1e-12)


def test_cases_to_csv_round_trip(res, tmp_path):
    path = tmp_path / "cases.csv"
    res.to_csv(path)
    back = pd.read_csv(path, index_col="case")
    assert list(back.index) == ["I", "II", "III", "IV"]
    np.testing.assert_allclose(back["seat_wk_rms"], res.table["seat_wk_rms"], rtol=1e-12)
    np.testing.assert_allclose(back["seat:paper"], res.paper["seat"])
    assert "seat:rel_diff" in back


def test_failing_case_is_recorded_not_raised():
    p = tr.default_params().replace(**{"strut.accumulator_a_precharge": "20 MPa"})
    r = studies.cases(p, ROAD, 1.21, **SHORT)
    assert r.table.loc["IV", "status"] == "error"
    assert "EquilibriumError" in r.table.loc["IV", "error"]
    assert (r.table.loc[["I", "II", "III"], "status"] == "ok").all()  # no strut there


@pytest.mark.parametrize("name, varied", [("figure12", "speed"),
                                           ("figure13", "strut.accumulator_volume"),
                                           ("figure14", "strut.accumulator_precharge"),
                                           ("figure15", "strut.orifice_diameter")])
def test_presets_reproduce_the_paper_conditions(name, varied):
    kw = studies.preset(name)
    assert set(kw) == {"params", "road", "speed", "vary", "case", "valve9", "study"}
    assert list(kw["vary"]) == [varied]
    assert kw["case"] == "IV" and kw["valve9"] == ["closed", "open"]
    assert kw["road"].name == "synthetic-100m" and kw["road"].length == pytest.approx(100.0)
    p = kw["params"]
    d24 = math.pi * 0.0024 ** 2 / 4
    if varied != "speed":
        assert kw["speed"] == 1.21
    if varied != "strut.accumulator_precharge":
        assert p["strut.accumulator_a_precharge"] == p["strut.accumulator_b_precharge"] == 6e6
    if varied != "strut.accumulator_volume":
        assert p["strut.accumulator_a_volume"] == p["strut.accumulator_b_volume"] == pytest.approx(0.5e-3)
    if varied != "strut.orifice_diameter":
        assert p["strut.orifice_a_area"] == p["strut.orifice_b_area"] == pytest.approx(d24, rel=1e-12)
    # the values the paper's text names are on the axis
    from tractor_ride.studies.points import si_value

    si = [si_value(varied, v) for v in kw["vary"][varied]]
    named = {"speed": [1.21, 2.0], "strut.accumulator_volume": [0.7e-3, 0.5e-3],
             "strut.accumulator_precharge": [5.8e6, 6.2e6, 6.5e6],
             "strut.orifice_diameter": [1e-3, 2e-3, 2.4e-3]}[varied]
    for v in named:
        assert min(abs(s - v) for s in si) < 1e-9 * max(1.0, v)


def test_preset_runs_as_sweep_kwargs():
    kw = studies.preset("figure15")
    kw["vary"] = {"strut.orifice_diameter": kw["vary"]["strut.orifice_diameter"][:2]}
    kw["road"] = ROAD
    res = studies.sweep(**kw, **SHORT)
    assert len(res.table) == 4 and (res.table.status == "ok").all()
    assert list(res.table.valve9) == ["closed", "closed", "open", "open"]
    assert list(res.table["strut.orifice_diameter"]) == pytest.approx([1e-3, 1.2e-3] * 2)


def test_unknown_preset():
    with pytest.raises(tr.errors.ParameterError, match="figure13"):
        studies.preset("figure99")


def test_a_reading_varies_by_its_choice_names():
    """A reading (a choice-valued parameter) is varied by the names of its choices: the value
    on the axis is the name, and a name the schema does not list is refused."""
    from tractor_ride.errors import ParameterError
    from tractor_ride.studies.points import si_value

    assert si_value("reading.orifice", "paper") == "paper"
    assert si_value("reading.strut_static", "rod_precharge") == "rod_precharge"
    with pytest.raises(ParameterError):
        si_value("reading.orifice", "printed")
