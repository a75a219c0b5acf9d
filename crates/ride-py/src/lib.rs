//! PyO3 bindings of ride-core: the private `tractor_ride._core` extension.
//!
//! Only conversions live here: parameter dicts to `Config`, numpy arrays to road tracks, results
//! to numpy arrays and dicts. Runs release the GIL; batches run in parallel on rayon's pool.
//! `CoreModel(params, switches, speed, model)` holds either assembly ("planar", the half model;
//! "spatial", docs/model.md sections 12-15); a spatial model's roads take the right wheels'
//! tracks as `front_right`, `rear_right` beside the left ones (`front`, `rear`).
//! Errors: configuration and equilibrium problems raise `ValueError(message)`; solver failures
//! raise `RuntimeError(message, time, quantity)`; the Python layer maps both to typed errors.

use std::collections::HashMap;

use numpy::{IntoPyArray, PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray1};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use ride_core::config::{Config, Readings, Switches};
use ride_core::model::{Model, ModelError, CHANNELS, NY, STATE_NAMES};
use ride_core::road::{RoadInput, Track, WheelTracks};
use ride_core::outputs::LEAN_CHANNELS;
use ride_core::control::{law_controller, laws::Law, laws::Signals, SensorSpec};
use ride_core::elements::valve::ProportionalValve;
use ride_core::simulate::{effective_h_max, run_controlled, run_from, run_many, Accuracy, ControlLog, ControlSpec, Levelling, RideModel, RunOptions, RunResult};
use ride_core::spatial::{self, SpatialModel, SpatialSwitches};
use ride_core::simulate::{AXLE_TOL_ARK4, AXLE_TOL_ARK4_METRICS, AXLE_TOL_DOPRI5, AXLE_TOL_DOPRI5_METRICS, RTOL_ARK4, RTOL_ARK4_METRICS, RTOL_DOPRI5, RTOL_DOPRI5_METRICS};
use ride_core::solver::{Method, SolveError};
use ride_core::strut;

fn solve_err(e: SolveError) -> PyErr {
    PyRuntimeError::new_err((e.message, e.time, e.quantity))
}

fn switches(d: &HashMap<String, bool>, spatial: bool) -> PyResult<(Switches, SpatialSwitches)> {
    let get = |k: &str| -> PyResult<bool> {
        d.get(k).copied().ok_or_else(|| PyValueError::new_err(format!("switch {k} is missing")))
    };
    for k in d.keys() {
        let planar = matches!(
            k.as_str(),
            "cabin_suspension" | "front_suspension" | "implement" | "damping" | "friction" | "orifice_losses" | "tyre_relaxation" | "lugre"
        );
        let spatial_only = matches!(k.as_str(), "seat_fore_aft" | "cross_connected" | "wheel_plane_contact");
        if !(planar || (spatial && spatial_only)) {
            return Err(PyValueError::new_err(format!("unknown switch {k}")));
        }
    }
    let sw = Switches {
        cabin_suspension: get("cabin_suspension")?,
        front_suspension: get("front_suspension")?,
        implement: get("implement")?,
        damping: get("damping")?,
        friction: get("friction")?,
        orifice_losses: get("orifice_losses")?,
        tyre_relaxation: get("tyre_relaxation")?,
        lugre: get("lugre")?,
    };
    let dflt = SpatialSwitches::default();
    let ssw = SpatialSwitches {
        seat_fore_aft: d.get("seat_fore_aft").copied().unwrap_or(dflt.seat_fore_aft),
        cross_connected: d.get("cross_connected").copied().unwrap_or(dflt.cross_connected),
        wheel_plane_contact: d.get("wheel_plane_contact").copied().unwrap_or(dflt.wheel_plane_contact),
    };
    Ok((sw, ssw))
}

fn track(dt: f64, z: &PyReadonlyArray1<f64>) -> PyResult<Track> {
    let v = z.as_slice()?.to_vec();
    if v.iter().any(|x| !x.is_finite()) {
        return Err(PyValueError::new_err("road elevations must be finite"));
    }
    Ok(Track::new(dt, v))
}

fn check_dt(dt: f64) -> PyResult<()> {
    if !(dt.is_finite() && dt > 0.0) {
        return Err(PyValueError::new_err(format!("road sample spacing {dt} s must be > 0")));
    }
    Ok(())
}

fn road(dt: f64, front: PyReadonlyArray1<f64>, rear: PyReadonlyArray1<f64>) -> PyResult<RoadInput> {
    check_dt(dt)?;
    Ok(RoadInput { front: track(dt, &front)?, rear: track(dt, &rear)? })
}

/// The four wheel tracks of the spatial model: the left wheels on `front` and `rear`, the right
/// ones on `front_right`, `rear_right` (the left ones when not given: a one-strip road).
fn wheel_tracks(dt: f64, front: PyReadonlyArray1<f64>, rear: PyReadonlyArray1<f64>, front_right: Option<PyReadonlyArray1<f64>>, rear_right: Option<PyReadonlyArray1<f64>>) -> PyResult<WheelTracks> {
    check_dt(dt)?;
    let (fl, rl) = (track(dt, &front)?, track(dt, &rear)?);
    let fr = match &front_right {
        Some(a) => track(dt, a)?,
        None => fl.clone(),
    };
    let rr = match &rear_right {
        Some(a) => track(dt, a)?,
        None => rl.clone(),
    };
    Ok(WheelTracks { tracks: [fl, fr, rl, rr] })
}

/// A road of either assembly.
enum Road {
    Planar(RoadInput),
    Spatial(WheelTracks),
}

fn state(y: &PyReadonlyArray1<f64>, ny: usize) -> PyResult<Vec<f64>> {
    let y = y.as_slice()?;
    if y.len() != ny {
        return Err(PyValueError::new_err(format!("state must have {ny} components, got {}", y.len())));
    }
    Ok(y.to_vec())
}

fn run_options(d: &HashMap<String, f64>, method: &str) -> PyResult<RunOptions> {
    let mut o = RunOptions::default();
    o.method = match method {
        "dopri5" => Method::Dopri5,
        "rk4" => Method::Rk4,
        "ark4" => Method::Ark4,
        "auto" => Method::Auto,
        m => return Err(PyValueError::new_err(format!("unknown method {m:?}; allowed 'auto', 'dopri5', 'ark4', 'rk4'"))),
    };
    for (k, v) in d {
        match k.as_str() {
            "rtol" => o.rtol = *v,
            "atol" => o.atol = *v,
            "h" => o.h = *v,
            "h_max" => o.h_max = *v,
            "max_steps" => o.max_steps = *v as usize,
            "fs" => o.fs = *v,
            "duration" => o.duration = *v,
            // 1: default tolerances chosen for run metrics, 0: for time histories
            "axle_tol_factor" => o.axle_tol_factor = *v,
            // the memory budget of the outputs [bytes] (tractor_ride.limits.OUTPUT_BUDGET)
            "max_output_bytes" => o.max_output_bytes = *v,
            "metrics_accuracy" => o.accuracy = if *v > 0.0 { Accuracy::Metrics } else { Accuracy::Histories },
            _ => return Err(PyValueError::new_err(format!("unknown solver option {k}"))),
        }
    }
    Ok(o)
}

/// A table of the core's defaults by accuracy and method, {"histories": {"dopri5": ..,
/// "ark4": ..}, "metrics": {..}}, from (dopri5, ark4) for histories and for metrics.
fn by_accuracy(py: Python<'_>, histories: (f64, f64), metrics: (f64, f64)) -> PyResult<Bound<'_, PyDict>> {
    let d = PyDict::new(py);
    for (acc, (dopri5, ark4)) in [("histories", histories), ("metrics", metrics)] {
        let m = PyDict::new(py);
        m.set_item("dopri5", dopri5)?;
        m.set_item("ark4", ark4)?;
        d.set_item(acc, m)?;
    }
    Ok(d)
}

/// `n` values of the model at time `t` [s] and state `y` over the road, filled by `f` (the common
/// part of `CoreModel.rhs`, `.switching` and `.outputs`); a model error becomes
/// RuntimeError(message, t, quantity).
fn evaluate_at<'py, F>(py: Python<'py>, t: f64, y: &PyReadonlyArray1<f64>, ny: usize, n: usize, f: F) -> PyResult<Bound<'py, PyArray1<f64>>>
where
    F: FnOnce(&[f64], &mut [f64]) -> Result<(), ModelError>,
{
    let y = state(y, ny)?;
    let mut out = vec![0.0; n];
    f(&y, &mut out).map_err(|e| PyRuntimeError::new_err((e.message, t, e.quantity)))?;
    Ok(out.into_pyarray(py))
}

/// What a run records: the channels by index into the assembly's channels (`nch` of them;
/// None: all) and whether the states.
fn recording(mut o: RunOptions, channels: Option<Vec<usize>>, states: bool, nch: usize) -> PyResult<RunOptions> {
    if let Some(c) = channels {
        if c.is_empty() {
            return Err(PyValueError::new_err("channels: an empty selection records nothing; None records all"));
        }
        if let Some(i) = c.iter().find(|i| **i >= nch) {
            return Err(PyValueError::new_err(format!("channel index {i} out of range (0..{nch})")));
        }
        o.channels = c;
    }
    o.states = states;
    Ok(o)
}

/// An assembly of either kind.
enum Core {
    Planar(Model),
    Spatial(SpatialModel),
}

/// The assembled model in its static equilibrium.
#[pyclass(frozen, module = "tractor_ride._core")]
struct CoreModel {
    core: Core,
}

impl CoreModel {
    fn road(&self, dt: f64, front: PyReadonlyArray1<f64>, rear: PyReadonlyArray1<f64>, front_right: Option<PyReadonlyArray1<f64>>, rear_right: Option<PyReadonlyArray1<f64>>) -> PyResult<Road> {
        match &self.core {
            Core::Planar(_) => {
                if front_right.is_some() || rear_right.is_some() {
                    return Err(PyValueError::new_err("the planar model has one track per axle: front_right and rear_right are for model='spatial'"));
                }
                Ok(Road::Planar(road(dt, front, rear)?))
            }
            Core::Spatial(_) => Ok(Road::Spatial(wheel_tracks(dt, front, rear, front_right, rear_right)?)),
        }
    }

    fn ny(&self) -> usize {
        match &self.core {
            Core::Planar(m) => m.ny(),
            Core::Spatial(m) => m.ny(),
        }
    }

    fn nch(&self) -> usize {
        match &self.core {
            Core::Planar(m) => m.channel_names().len(),
            Core::Spatial(m) => m.channel_names().len(),
        }
    }
}

fn result_dict<'py>(py: Python<'py>, r: RunResult, h_max: f64) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("time", r.time.into_pyarray(py))?;
    d.set_item("channels", r.channels.into_pyarray(py))?;
    d.set_item("channel_index", r.channel_index)?;
    d.set_item("states", r.states.into_pyarray(py))?;
    let s = PyDict::new(py);
    s.set_item("n_rhs", r.stats.n_rhs)?;
    s.set_item("n_steps", r.stats.n_steps)?;
    s.set_item("n_accepted", r.stats.n_accepted)?;
    s.set_item("n_rejected", r.stats.n_rejected)?;
    s.set_item("h_smallest", r.stats.h_smallest)?;
    s.set_item("h_largest", r.stats.h_largest)?;
    s.set_item("n_switches", r.stats.n_switches)?;
    s.set_item("lean_outputs", r.lean_outputs)?;
    s.set_item("h_max", h_max)?;
    s.set_item("method", r.options.method.name())?;
    s.set_item("rtol", r.options.rtol)?;
    s.set_item("atol", r.options.atol)?;
    s.set_item("axle_tol_factor", r.options.axle_tol_factor)?;
    d.set_item("stats", s)?;
    Ok(d)
}

/// The valves and the loop of a controlled run from the binding's dict (SI): `rate`,
/// `valve5_area_min`, `valve5_area_max`, `valve5_bandwidth`, `valve5_dead_time` and the same of
/// `valve7_`, `initial`.
fn control_spec(c: &HashMap<String, f64>) -> PyResult<ControlSpec> {
    let get = |k: &str| c.get(k).copied().ok_or_else(|| PyValueError::new_err(format!("control: missing {k}")));
    let valve = |v: &str| -> PyResult<ProportionalValve> {
        ProportionalValve::new(get(&format!("{v}_area_min"))?, get(&format!("{v}_area_max"))?, get(&format!("{v}_bandwidth"))?, get(&format!("{v}_dead_time"))?)
            .map_err(|e| PyValueError::new_err(format!("{v}: {}", e.0)))
    };
    let valves = if c.contains_key("valve5_area_min") { Some((valve("valve5")?, valve("valve7")?)) } else { None };
    let valve9 = if c.contains_key("valve9_area_min") { Some(valve("valve9")?) } else { None };
    Ok(ControlSpec { rate: get("rate")?, valves, valve9, initial: get("initial").unwrap_or(1.0) })
}

/// The levelling circuit from the binding's dict (SI): `flow`, `band`, `cutoff`, `relief`.
fn levelling(l: &HashMap<String, f64>) -> PyResult<Levelling> {
    let get = |k: &str| l.get(k).copied().ok_or_else(|| PyValueError::new_err(format!("levelling: missing {k}")));
    Ok(Levelling { flow: get("flow")?, band: get("band")?, cutoff: get("cutoff")?, relief: get("relief")? })
}

/// A built-in law from its name and gains (N s/m; `alpha` [-]; `on_off` 0 or 1; `command` [-]).
fn control_law(name: &str, g: &HashMap<String, f64>) -> PyResult<Law> {
    let get = |k: &str| g.get(k).copied().ok_or_else(|| PyValueError::new_err(format!("law {name}: missing {k}")));
    let on_off = g.get("on_off").copied().unwrap_or(0.0) != 0.0;
    Ok(match name {
        "passive" => Law::Passive { command: get("command")? },
        "skyhook" => Law::Skyhook { c_sky: get("gain")?, on_off },
        "groundhook" => Law::Groundhook { c_gnd: get("gain")?, on_off },
        "hybrid" => Law::Hybrid { c_h: get("gain")?, alpha: get("alpha")?, on_off },
        "add" => Law::Add,
        _ => return Err(PyValueError::new_err(format!("unknown control law {name:?}"))),
    })
}

fn log_dict<'py>(py: Python<'py>, d: &Bound<'py, PyDict>, log: ControlLog) -> PyResult<()> {
    d.set_item("control_time", log.time.into_pyarray(py))?;
    d.set_item("control_commands", log.commands.into_pyarray(py))?;
    d.set_item("control_positions", log.positions.into_pyarray(py))?;
    d.set_item("control_signals", log.signals.into_pyarray(py))?;
    d.set_item("control_pump", log.pump.into_pyarray(py))?;
    d.set_item("control_level", log.level.into_pyarray(py))?;
    Ok(())
}

/// A controlled run of one assembly: a built-in law, or the Python callable `controller(t,
/// signals) -> commands` (signals an (n_circuits, 4) array v_body, v_axle, v_rel, a_body;
/// commands 2 n_circuits values in [0, 1]).
#[allow(clippy::too_many_arguments)]
fn controlled<'py, M: RideModel + Clone>(py: Python<'py>, m: &M, r: &M::Road, o: &RunOptions, spec: &ControlSpec, level: Option<Levelling>, law: Law, sensors: SensorSpec, controller: Option<Py<PyAny>>) -> PyResult<Bound<'py, PyDict>> {
    let level = level.as_ref();
    let (res, log) = match controller {
        None => {
            let (v5, v7) = spec.valves.unwrap_or((ProportionalValve { area_min: 1.0, area_max: 1.0, bandwidth: 1.0, dead_time: 0.0 }, ProportionalValve { area_min: 1.0, area_max: 1.0, bandwidth: 1.0, dead_time: 0.0 }));
            let ctl = law_controller(m, law, v5, v7, 1.0 / spec.rate, sensors, spec.initial);
            py.detach(|| run_controlled(m, r, o, spec, level, ctl)).map_err(solve_err)?
        }
        Some(cb) => {
            let nc = m.n_circuits();
            let ctl = |t: f64, sig: &[Signals], out: &mut [f64]| -> Result<(), SolveError> {
                let flat: Vec<f64> = sig.iter().flat_map(|s| [s.v_body, s.v_axle, s.v_rel, s.a_body]).collect();
                let arr = flat.into_pyarray(py).reshape([nc, 4]).map_err(|e| SolveError { message: e.to_string(), time: t, quantity: "control".into() })?;
                let got = cb.call1(py, (t, arr)).and_then(|v| v.extract::<Vec<f64>>(py)).map_err(|e| SolveError { message: format!("the controller failed: {e}"), time: t, quantity: "control".into() })?;
                if got.len() != out.len() {
                    let valves = if out.len() == 3 * nc { "5, 7 and 9" } else { "5 and 7" };
                    return Err(SolveError { message: format!("the controller returned {} commands, expected {} (valves {valves} of each of the {nc} circuits)", got.len(), out.len()), time: t, quantity: "control".into() });
                }
                out.copy_from_slice(&got);
                Ok(())
            };
            run_controlled(m, r, o, spec, level, ctl).map_err(solve_err)?
        }
    };
    let d = result_dict(py, res, effective_h_max(m, o))?;
    log_dict(py, &d, log)?;
    Ok(d)
}

/// A run with the valves held at the passive law's command, in one piece (no loop).
fn held<'py, M: RideModel>(py: Python<'py>, m: &M, r: &M::Road, o: &RunOptions, spec: &ControlSpec, law: Law) -> PyResult<Bound<'py, PyDict>> {
    let Law::Passive { command } = law else { return Err(PyValueError::new_err("fixed valves need the passive law")) };
    let (v5, v7) = spec.valves.ok_or_else(|| PyValueError::new_err("fixed valves need the valves"))?;
    let areas = vec![(v5.area(command), v7.area(command)); m.n_circuits().max(1)];
    let mv = m.with_valves(&areas).ok_or_else(|| PyValueError::new_err("a controlled run needs the front suspension (case IV) with its orifice losses on"))?;
    // a controlled valve 9 is held at the initial position with the passive law
    let mv = match spec.valve9 {
        Some(v9) => mv.with_valve9(&vec![v9.area(spec.initial); areas.len()]),
        None => mv,
    };
    let res = py.detach(|| run_from(&mv, r, o, &mv.initial_state())).map_err(solve_err)?;
    result_dict(py, res, effective_h_max(&mv, o))
}

#[pymethods]
impl CoreModel {
    /// `readings`: `reading.<name>` -> choice (docs/model.md section 11); missing ones keep the
    /// defaults.
    #[new]
    #[pyo3(signature = (params, switches_, speed, readings=None, model="planar"))]
    fn new(params: HashMap<String, f64>, switches_: HashMap<String, bool>, speed: f64, readings: Option<HashMap<String, String>>, model: &str) -> PyResult<Self> {
        let spatial = match model {
            "planar" => false,
            "spatial" => true,
            m => return Err(PyValueError::new_err(format!("model = {m:?}: allowed 'planar', 'spatial'"))),
        };
        let (sw, ssw) = switches(&switches_, spatial)?;
        let reading = Readings::from_names(&readings.unwrap_or_default()).map_err(|e| PyValueError::new_err(e.0))?;
        let core = if spatial {
            Core::Spatial(SpatialModel::build_with_readings(&params, sw, ssw, speed, reading).map_err(|e| PyValueError::new_err(e.0))?)
        } else {
            let cfg = Config::with_readings(&params, sw, speed, reading).map_err(|e| PyValueError::new_err(e.0))?;
            Core::Planar(Model::new(cfg).map_err(|e| PyValueError::new_err(e.0))?)
        };
        Ok(CoreModel { core })
    }

    /// "planar" or "spatial".
    #[getter]
    fn kind(&self) -> &'static str {
        match &self.core {
            Core::Planar(_) => "planar",
            Core::Spatial(_) => "spatial",
        }
    }

    /// The channel names of this model, in the order of `outputs` and of a run's indices.
    #[getter]
    fn channels(&self) -> Vec<&'static str> {
        match &self.core {
            Core::Planar(m) => m.channel_names().to_vec(),
            Core::Spatial(m) => m.channel_names().to_vec(),
        }
    }

    /// The state names of this model.
    #[getter]
    fn state_names(&self) -> Vec<&'static str> {
        match &self.core {
            Core::Planar(m) => m.state_names().to_vec(),
            Core::Spatial(m) => m.state_names().to_vec(),
        }
    }

    /// Static element forces [N] and strut state; the spatial model's also per wheel, per block
    /// and per cylinder (sums under the planar names).
    fn equilibrium<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        match &self.core {
            Core::Planar(m) => {
                let p = &m.pre;
                d.set_item("front_tyre_load", m.rest_loads[0])?;
                d.set_item("rear_tyre_load", m.rest_loads[1])?;
                d.set_item("cabin_front_mount_force", p.mount_front)?;
                d.set_item("cabin_rear_mount_force", p.mount_rear)?;
                d.set_item("seat_force", p.seat)?;
                d.set_item("strut_force", if m.cfg.sw.front_suspension { m.rest_strut[1] } else { 0.0 })?;
                d.set_item("lift_rod_force", p.lift)?;
                d.set_item("strut_deflection", m.rest_strut[0])?;
                d.set_item("bump_stop_force", m.rest_strut[2])?;
                d.set_item("design_strut_force", p.strut)?;
                let s = &m.strut_static;
                d.set_item("strut_pressure", s.pressure)?;
                d.set_item("accumulator_a_pressure", s.p_a)?;
                d.set_item("accumulator_b_pressure", s.p_b)?;
                d.set_item("accumulator_a_volume", s.v_a)?;
                d.set_item("accumulator_b_volume", s.v_b)?;
            }
            Core::Spatial(m) => {
                let p = &m.pre;
                d.set_item("front_tyre_load", p.tyre[0] + p.tyre[1])?;
                d.set_item("rear_tyre_load", p.tyre[2] + p.tyre[3])?;
                d.set_item("cabin_front_mount_force", p.mount[0] + p.mount[1])?;
                d.set_item("cabin_rear_mount_force", p.mount[2] + p.mount[3])?;
                d.set_item("seat_force", p.seat)?;
                d.set_item("strut_force", p.strut[0] + p.strut[1])?;
                d.set_item("lift_rod_force", p.lift)?;
                // the level reading: the rest is the design pose
                d.set_item("strut_deflection", 0.0)?;
                d.set_item("bump_stop_force", 0.0)?;
                d.set_item("design_strut_force", p.strut[0] + p.strut[1])?;
                let s = &m.strut_static;
                d.set_item("strut_pressure", s.pressure)?;
                d.set_item("accumulator_a_pressure", s.p_a)?;
                d.set_item("accumulator_b_pressure", s.p_b)?;
                // the planar strut's volumes: both cylinders' together
                d.set_item("accumulator_a_volume", 2.0 * s.v_a)?;
                d.set_item("accumulator_b_volume", 2.0 * s.v_b)?;
                for (i, w) in spatial::WHEELS.iter().enumerate() {
                    d.set_item(format!("{w}_tyre_load"), p.tyre[i])?;
                    d.set_item(format!("cabin_{w}_mount_force"), p.mount[i])?;
                }
                d.set_item("left_strut_force", p.strut[0])?;
                d.set_item("right_strut_force", p.strut[1])?;
            }
        }
        Ok(d)
    }

    fn initial_state<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        match &self.core {
            Core::Planar(m) => m.initial_state().to_vec().into_pyarray(py),
            Core::Spatial(m) => m.initial_state().to_vec().into_pyarray(py),
        }
    }

    /// dy/dt at (t, y) with the given road.
    #[pyo3(signature = (t, y, dt, front, rear, front_right=None, rear_right=None))]
    #[allow(clippy::too_many_arguments)]
    fn rhs<'py>(
        &self,
        py: Python<'py>,
        t: f64,
        y: PyReadonlyArray1<f64>,
        dt: f64,
        front: PyReadonlyArray1<f64>,
        rear: PyReadonlyArray1<f64>,
        front_right: Option<PyReadonlyArray1<f64>>,
        rear_right: Option<PyReadonlyArray1<f64>>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let road = self.road(dt, front, rear, front_right, rear_right)?;
        let ny = self.ny();
        evaluate_at(py, t, &y, ny, ny, |y, dy| match (&self.core, &road) {
            (Core::Planar(m), Road::Planar(r)) => m.derivatives(t, y, r, dy).map(|_| ()),
            (Core::Spatial(m), Road::Spatial(r)) => m.derivatives(t, y, r, dy).map(|_| ()),
            _ => unreachable!(),
        })
    }

    /// The switching functions at (t, y) (NSW values, regime bit i set where the i-th is
    /// positive).
    #[pyo3(signature = (t, y, dt, front, rear, front_right=None, rear_right=None))]
    #[allow(clippy::too_many_arguments)]
    fn switching<'py>(
        &self,
        py: Python<'py>,
        t: f64,
        y: PyReadonlyArray1<f64>,
        dt: f64,
        front: PyReadonlyArray1<f64>,
        rear: PyReadonlyArray1<f64>,
        front_right: Option<PyReadonlyArray1<f64>>,
        rear_right: Option<PyReadonlyArray1<f64>>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let road = self.road(dt, front, rear, front_right, rear_right)?;
        match (&self.core, &road) {
            (Core::Planar(m), Road::Planar(r)) => evaluate_at(py, t, &y, NY, ride_core::model::NSW, |y, g| m.switching(t, y, r, g)),
            (Core::Spatial(m), Road::Spatial(r)) => evaluate_at(py, t, &y, spatial::NY, spatial::NSW, |y, g| m.switching(t, y, r, g)),
            _ => unreachable!(),
        }
    }

    /// Output channels at (t, y) (the accelerations of the equations of motion).
    #[pyo3(signature = (t, y, dt, front, rear, front_right=None, rear_right=None))]
    #[allow(clippy::too_many_arguments)]
    fn outputs<'py>(
        &self,
        py: Python<'py>,
        t: f64,
        y: PyReadonlyArray1<f64>,
        dt: f64,
        front: PyReadonlyArray1<f64>,
        rear: PyReadonlyArray1<f64>,
        front_right: Option<PyReadonlyArray1<f64>>,
        rear_right: Option<PyReadonlyArray1<f64>>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let road = self.road(dt, front, rear, front_right, rear_right)?;
        let (ny, nch) = (self.ny(), self.nch());
        evaluate_at(py, t, &y, ny, nch, |y, out| match (&self.core, &road) {
            (Core::Planar(m), Road::Planar(r)) => m.outputs(t, y, r, out),
            (Core::Spatial(m), Road::Spatial(r)) => m.outputs_in(t, y, r, None, out),
            _ => unreachable!(),
        })
    }

    /// Total energy [J] relative to the static equilibrium (flat road).
    fn energy(&self, y: PyReadonlyArray1<f64>) -> PyResult<f64> {
        let y = state(&y, self.ny())?;
        match &self.core {
            Core::Planar(m) => m.energy(&y),
            Core::Spatial(m) => m.energy(&y),
        }
        .map_err(|e| PyRuntimeError::new_err((e.message, 0.0, e.quantity)))
    }

    /// Mass matrix at state y [kg, kg m, kg m^2] (unit diagonal on inactive coordinates):
    /// 8 x 8 (planar) or 16 x 16 (spatial).
    fn mass_matrix<'py>(&self, py: Python<'py>, y: PyReadonlyArray1<f64>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let y = state(&y, self.ny())?;
        let err = |e: ModelError| PyRuntimeError::new_err((e.message, 0.0, e.quantity));
        let (flat, n): (Vec<f64>, usize) = match &self.core {
            Core::Planar(m) => (m.mass_matrix(&y).map_err(err)?.iter().flat_map(|r| r.iter().copied()).collect(), ride_core::kinematics::NQ),
            Core::Spatial(m) => (m.mass_matrix(&y).map_err(err)?.iter().flat_map(|r| r.iter().copied()).collect(), spatial::kinematics::NQ),
        };
        flat.into_pyarray(py).reshape([n; 2])
    }

    /// Which of the states evolve in this configuration.
    fn live_states(&self) -> Vec<bool> {
        match &self.core {
            Core::Planar(m) => m.live_states().to_vec(),
            Core::Spatial(m) => m.live_states().to_vec(),
        }
    }

    /// This model with a change during its runs (docs/model.md section 16): `kind` "lift" (the
    /// lift rod's length at rest shortens by `size` [m]) or "front_load" (a vertical load of
    /// `size` [N] down on the chassis at the front axle), rising at a constant rate from
    /// `start` [s] over `duration` [s] (0: a step).
    fn with_event(&self, kind: &str, start: f64, duration: f64, size: f64) -> PyResult<CoreModel> {
        if !(start.is_finite() && start >= 0.0 && duration.is_finite() && duration >= 0.0 && size.is_finite()) {
            return Err(PyValueError::new_err(format!("{kind}: start {start} s and duration {duration} s must be finite and >= 0, size {size} finite")));
        }
        let ramp = ride_core::config::Ramp { start, duration, size };
        let set = |c: &mut Config| -> PyResult<()> {
            match kind {
                "lift" => c.lift_stroke = ramp,
                "front_load" => c.front_load = ramp,
                _ => return Err(PyValueError::new_err(format!("unknown event {kind:?}"))),
            }
            Ok(())
        };
        let core = match &self.core {
            Core::Planar(m) => {
                let mut m = m.clone();
                set(&mut m.cfg)?;
                Core::Planar(m)
            }
            Core::Spatial(m) => {
                let mut m = m.clone();
                set(&mut m.cfg.c)?;
                Core::Spatial(m)
            }
        };
        Ok(CoreModel { core })
    }

    /// Rate [1/s] of the oil transfer through valve 9 at rest (0 when closed).
    fn transfer_rate(&self) -> f64 {
        match &self.core {
            Core::Planar(m) => m.transfer_rate(),
            Core::Spatial(m) => m.transfer_rate(),
        }
    }

    /// Strut at compression s [m], rate sdot [m/s] and gas volumes [m^3] (the planar strut; of
    /// a spatial model, one cylinder: the planar strut at half scale).
    /// `z` is the LuGre bristle deflection [m]; None = its steady-sliding value at sdot.
    /// `c1`, `c2` are the cavity volumes of the chambers [m^3] (the regime of the state).
    #[pyo3(signature = (s, sdot, v_a, v_b, z=None, c1=0.0, c2=0.0))]
    #[allow(clippy::too_many_arguments)]
    fn strut<'py>(&self, py: Python<'py>, s: f64, sdot: f64, v_a: f64, v_b: f64, z: Option<f64>, c1: f64, c2: f64) -> PyResult<Bound<'py, PyDict>> {
        let p = match &self.core {
            Core::Planar(m) => &m.cfg.strut,
            Core::Spatial(m) => &m.cfg.strut,
        };
        let z = z.unwrap_or_else(|| strut::lugre_steady(p, sdot));
        let ch = strut::Chambers::of_state(c1, c2);
        let st = strut::evaluate_chambers(p, s, sdot, v_a, v_b, z, ch, strut::stop_at(p, s), strut::direction(sdot), false, None);
        let d = PyDict::new(py);
        for (k, v) in [
            ("p_a", st.p_a), ("p_b", st.p_b), ("p1", st.p1), ("p2", st.p2), ("q_a", st.q_a), ("q_b", st.q_b),
            ("q_9", st.q_9), ("hydraulic_force", st.f_hyd), ("friction_force", st.f_fric), ("stop_force", st.f_stop),
            ("force", st.force), ("bristle_rate", st.dz), ("cavity_1_rate", st.dc1), ("cavity_2_rate", st.dc2),
        ] {
            d.set_item(k, v)?;
        }
        let (g1, g2) = strut::chamber_switches_at(p, sdot, v_a, v_b, c1, c2);
        d.set_item("cavitating", (!(g1 > 0.0), !(g2 > 0.0)))?;
        d.set_item("chamber_switches", (g1, g2))?;
        Ok(d)
    }

    /// Simulate over the road (GIL released), from `y0` (default: the static equilibrium).
    #[pyo3(signature = (dt, front, rear, options, method, y0=None, channels=None, states=true, front_right=None, rear_right=None))]
    #[allow(clippy::too_many_arguments)]
    fn simulate<'py>(
        &self,
        py: Python<'py>,
        dt: f64,
        front: PyReadonlyArray1<f64>,
        rear: PyReadonlyArray1<f64>,
        options: HashMap<String, f64>,
        method: &str,
        y0: Option<PyReadonlyArray1<f64>>,
        channels: Option<Vec<usize>>,
        states: bool,
        front_right: Option<PyReadonlyArray1<f64>>,
        rear_right: Option<PyReadonlyArray1<f64>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let road = self.road(dt, front, rear, front_right, rear_right)?;
        let o = recording(run_options(&options, method)?, channels, states, self.nch())?;
        let y0 = y0.map(|a| a.as_slice().map(|s| s.to_vec())).transpose()?;
        match (&self.core, &road) {
            (Core::Planar(m), Road::Planar(r)) => {
                let y0 = y0.unwrap_or_else(|| m.initial_state().to_vec());
                let res = py.detach(|| run_from(m, r, &o, &y0)).map_err(solve_err)?;
                result_dict(py, res, effective_h_max(m, &o))
            }
            (Core::Spatial(m), Road::Spatial(r)) => {
                let y0 = y0.unwrap_or_else(|| m.initial_state().to_vec());
                let res = py.detach(|| run_from(m, r, &o, &y0)).map_err(solve_err)?;
                result_dict(py, res, effective_h_max(m, &o))
            }
            _ => unreachable!(),
        }
    }

    /// A controlled run (docs/model.md section 16): `control` the valves and the loop
    /// ([`control_spec`]), `law` a built-in law with its `gains`, or `controller` a Python
    /// callable; `sensor_cutoff` [Hz] (infinity: none), `sensor_delay` [periods] and `noise`
    /// (per update, circuit and signal) the sensors of a built-in law. `fixed`: the valves held
    /// at the passive command for the whole run, integrated in one piece (no loop). Returns the
    /// result dict with the control log.
    #[pyo3(signature = (dt, front, rear, options, method, control, law, gains, controller=None, sensor_cutoff=f64::INFINITY, sensor_delay=0, noise=None, fixed=false, levelling=None, channels=None, states=true, front_right=None, rear_right=None))]
    #[allow(clippy::too_many_arguments)]
    fn simulate_controlled<'py>(
        &self,
        py: Python<'py>,
        dt: f64,
        front: PyReadonlyArray1<f64>,
        rear: PyReadonlyArray1<f64>,
        options: HashMap<String, f64>,
        method: &str,
        control: HashMap<String, f64>,
        law: &str,
        gains: HashMap<String, f64>,
        controller: Option<Py<PyAny>>,
        sensor_cutoff: f64,
        sensor_delay: usize,
        noise: Option<PyReadonlyArray1<f64>>,
        fixed: bool,
        levelling: Option<HashMap<String, f64>>,
        channels: Option<Vec<usize>>,
        states: bool,
        front_right: Option<PyReadonlyArray1<f64>>,
        rear_right: Option<PyReadonlyArray1<f64>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let road = self.road(dt, front, rear, front_right, rear_right)?;
        let o = recording(run_options(&options, method)?, channels, states, self.nch())?;
        let spec = control_spec(&control)?;
        let level = levelling.as_ref().map(self::levelling).transpose()?;
        let law = control_law(law, &gains)?;
        let sensors = SensorSpec { cutoff: sensor_cutoff, delay: sensor_delay, noise: noise.map(|a| a.as_slice().map(|s| s.to_vec())).transpose()?.unwrap_or_default() };
        match (&self.core, &road) {
            (Core::Planar(m), Road::Planar(r)) if fixed => held(py, m, r, &o, &spec, law),
            (Core::Spatial(m), Road::Spatial(r)) if fixed => held(py, m, r, &o, &spec, law),
            (Core::Planar(m), Road::Planar(r)) => controlled(py, m, r, &o, &spec, level, law, sensors, controller),
            (Core::Spatial(m), Road::Spatial(r)) => controlled(py, m, r, &o, &spec, level, law, sensors, controller),
            _ => unreachable!(),
        }
    }
}

/// Simulate many models (all of one kind) over one road in parallel (GIL released). Returns,
/// per model, either a result dict or a tuple (message, time, quantity) of its solver error.
#[pyfunction]
#[pyo3(signature = (models, dt, front, rear, options, method, channels=None, states=true, front_right=None, rear_right=None))]
#[allow(clippy::too_many_arguments)]
fn simulate_many<'py>(
    py: Python<'py>,
    models: Vec<PyRef<'py, CoreModel>>,
    dt: f64,
    front: PyReadonlyArray1<f64>,
    rear: PyReadonlyArray1<f64>,
    options: HashMap<String, f64>,
    method: &str,
    channels: Option<Vec<usize>>,
    states: bool,
    front_right: Option<PyReadonlyArray1<f64>>,
    rear_right: Option<PyReadonlyArray1<f64>>,
) -> PyResult<Vec<Py<PyAny>>> {
    let Some(first) = models.first() else { return Ok(Vec::new()) };
    if models.iter().any(|m| m.kind() != first.kind()) {
        return Err(PyValueError::new_err("simulate_many: the models must all be of one kind (planar or spatial)"));
    }
    let road = first.road(dt, front, rear, front_right, rear_right)?;
    let o = recording(run_options(&options, method)?, channels, states, first.nch())?;
    fn collect<'py, M: RideModel>(py: Python<'py>, owned: Vec<&M>, road: &M::Road, o: &RunOptions) -> PyResult<Vec<Py<PyAny>>> {
        let results = py.detach(|| run_many(&owned, road, o));
        let mut out = Vec::with_capacity(results.len());
        for (m, res) in owned.iter().zip(results) {
            match res {
                Ok(rr) => out.push(result_dict(py, rr, effective_h_max(*m, o))?.into_any().unbind()),
                Err(e) => out.push((e.message, e.time, e.quantity).into_pyobject(py)?.into_any().unbind()),
            }
        }
        Ok(out)
    }
    match road {
        Road::Planar(r) => {
            let owned: Vec<&Model> = models.iter().map(|m| match &m.core { Core::Planar(x) => x, _ => unreachable!() }).collect();
            collect(py, owned, &r, &o)
        }
        Road::Spatial(r) => {
            let owned: Vec<&SpatialModel> = models.iter().map(|m| match &m.core { Core::Spatial(x) => x, _ => unreachable!() }).collect();
            collect(py, owned, &r, &o)
        }
    }
}

/// The clamped cubic spline through a profile's points (x [m] strictly increasing, z [m]) at the
/// distances s [m] (clamped to the ends), or with `integral` its antiderivative from x[0]
/// [m^2] (`ride_core::profile_spline`; GIL released).
#[pyfunction]
#[pyo3(signature = (x, z, s, integral=false))]
fn profile_spline<'py>(py: Python<'py>, x: PyReadonlyArray1<f64>, z: PyReadonlyArray1<f64>, s: PyReadonlyArray1<f64>, integral: bool) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let (x, z, s) = (x.as_slice()?, z.as_slice()?, s.as_slice()?);
    let out = py.detach(|| {
        let sp = ride_core::profile_spline::ClampedSpline::new(x, z)?;
        Some(if integral { s.iter().map(|v| sp.integral(*v)).collect::<Vec<_>>() } else { s.iter().map(|v| sp.eval(*v)).collect() })
    });
    match out {
        Some(v) => Ok(v.into_pyarray(py)),
        None => Err(PyValueError::new_err("profile_spline: x and z must be of one length, at least 2 points, x strictly increasing")),
    }
}

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", ride_core::VERSION)?;
    m.add("CHANNELS", CHANNELS.to_vec())?;
    m.add("LEAN_CHANNELS", LEAN_CHANNELS.iter().map(|i| CHANNELS[*i]).collect::<Vec<_>>())?;
    // the default relative tolerances, and the axle-rate tolerance factors that go with them
    m.add("RTOL_DEFAULTS", by_accuracy(m.py(), (RTOL_DOPRI5, RTOL_ARK4), (RTOL_DOPRI5_METRICS, RTOL_ARK4_METRICS))?)?;
    m.add("AXLE_TOL_DEFAULTS", by_accuracy(m.py(), (AXLE_TOL_DOPRI5, AXLE_TOL_ARK4), (AXLE_TOL_DOPRI5_METRICS, AXLE_TOL_ARK4_METRICS))?)?;
    m.add("STATE_NAMES", STATE_NAMES.to_vec())?;
    m.add("SPATIAL_CHANNELS", spatial::CHANNELS.to_vec())?;
    m.add("SPATIAL_STATE_NAMES", spatial::STATE_NAMES.to_vec())?;
    m.add_class::<CoreModel>()?;
    m.add_function(wrap_pyfunction!(simulate_many, m)?)?;
    m.add_function(wrap_pyfunction!(profile_spline, m)?)?;
    Ok(())
}
