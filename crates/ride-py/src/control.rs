//! The controlled runs of the binding (`CoreModel.simulate_controlled`, docs/model.md
//! section 16): the valves, the law and the levelling circuit from the dicts of the Python
//! layer, a run with a built-in law or a Python controller, and its control log.

use std::collections::HashMap;

use numpy::{IntoPyArray, PyArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use ride_core::control::{law_controller, laws::Law, laws::Signals, run_controlled, ControlLog, ControlSpec, Levelling, SensorSpec};
use ride_core::elements::gas_switch::GasSwitch;
use ride_core::elements::strut::gas_pressure;
use ride_core::elements::valve::ProportionalValve;
use ride_core::simulate::{effective_h_max, run_from, RideModel, RunOptions};
use ride_core::solver::SolveError;

use super::{result_dict, solve_err};

/// The valves and the loop of a controlled run from the binding's dict (SI): `rate`,
/// `valve5_area_min`, `valve5_area_max`, `valve5_bandwidth`, `valve5_dead_time` and the same of
/// `valve7_`, `initial`.
pub(crate) fn control_spec(c: &HashMap<String, f64>) -> PyResult<ControlSpec> {
    let get = |k: &str| c.get(k).copied().ok_or_else(|| PyValueError::new_err(format!("control: missing {k}")));
    let valve = |v: &str| -> PyResult<ProportionalValve> {
        ProportionalValve::new(get(&format!("{v}_area_min"))?, get(&format!("{v}_area_max"))?, get(&format!("{v}_bandwidth"))?, get(&format!("{v}_dead_time"))?)
            .map_err(|e| PyValueError::new_err(format!("{v}: {}", e.0)))
    };
    let valves = if c.contains_key("valve5_area_min") { Some((valve("valve5")?, valve("valve7")?)) } else { None };
    let valve9 = if c.contains_key("valve9_area_min") { Some(valve("valve9")?) } else { None };
    let valve10 = match c.get("valve10_volume") {
        Some(v) => Some(GasSwitch::new(*v, get("valve10_precharge")?, get("valve10_switch_time")?, get("p_a0")?).map_err(|e| PyValueError::new_err(format!("valve10: {}", e.0)))?),
        None => None,
    };
    let open10 = c.get("valve10_open").copied().unwrap_or(0.0) != 0.0;
    Ok(ControlSpec { rate: get("rate")?, valves, valve9, initial: get("initial").unwrap_or(1.0), valve10, open10 })
}

/// The levelling circuit from the binding's dict (SI): `flow`, `band`, `cutoff`, `relief`.
pub(crate) fn levelling(l: &HashMap<String, f64>) -> PyResult<Levelling> {
    let get = |k: &str| l.get(k).copied().ok_or_else(|| PyValueError::new_err(format!("levelling: missing {k}")));
    Ok(Levelling { flow: get("flow")?, band: get("band")?, cutoff: get("cutoff")?, relief: get("relief")? })
}

/// A built-in law from its name and gains (N s/m; `alpha` [-]; `on_off` 0 or 1; `command` [-]).
pub(crate) fn control_law(name: &str, g: &HashMap<String, f64>) -> PyResult<Law> {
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
pub(crate) fn controlled<'py, M: RideModel + Clone>(py: Python<'py>, m: &M, r: &M::Road, o: &RunOptions, spec: &ControlSpec, level: Option<Levelling>, law: Law, sensors: SensorSpec, controller: Option<Py<PyAny>>, y0: Option<&[f64]>) -> PyResult<Bound<'py, PyDict>> {
    let level = level.as_ref();
    let mut clipped: Option<[f64; 4]> = None;
    let (res, log) = match controller {
        None => {
            let (v5, v7) = spec.valves.unwrap_or((ProportionalValve { area_min: 1.0, area_max: 1.0, bandwidth: 1.0, dead_time: 0.0 }, ProportionalValve { area_min: 1.0, area_max: 1.0, bandwidth: 1.0, dead_time: 0.0 }));
            // the laws hold a controlled valve 9 at the initial command, valve 10 as it starts
            let mut hold = Vec::new();
            if spec.valve9.is_some() {
                hold.push(spec.initial);
            }
            if spec.valve10.is_some() {
                hold.push(if spec.open10 { 1.0 } else { 0.0 });
            }
            let ctl = law_controller(m, law, v5, v7, 1.0 / spec.rate, sensors, hold);
            py.detach(|| run_controlled(m, r, o, spec, level, y0, ctl)).map_err(solve_err)?
        }
        Some(cb) => {
            let nc = m.n_circuits();
            // the commands outside [0, 1] the valves clip: how many of how many, and the
            // lowest and highest (the plausibility rule "controller commands")
            let mut outside = (0usize, 0usize, f64::INFINITY, f64::NEG_INFINITY);
            let ctl = |t: f64, sig: &[Signals], out: &mut [f64]| -> Result<(), SolveError> {
                let flat: Vec<f64> = sig.iter().flat_map(|s| [s.v_body, s.v_axle, s.v_rel, s.a_body]).collect();
                let arr = flat.into_pyarray(py).reshape([nc, 4]).map_err(|e| SolveError { message: e.to_string(), time: t, quantity: "control".into() })?;
                let got = cb.call1(py, (t, arr)).and_then(|v| v.extract::<Vec<f64>>(py)).map_err(|e| SolveError { message: format!("the controller failed: {e}"), time: t, quantity: "control".into() })?;
                if got.len() != out.len() {
                    let valves = match (spec.valve9.is_some(), spec.valve10.is_some()) {
                        (true, true) => "5, 7, 9 and 10",
                        (true, false) => "5, 7 and 9",
                        (false, true) => "5, 7 and 10",
                        _ => "5 and 7",
                    };
                    return Err(SolveError { message: format!("the controller returned {} commands, expected {} (valves {valves} of each of the {nc} circuits)", got.len(), out.len()), time: t, quantity: "control".into() });
                }
                if got.iter().any(|c| !c.is_finite()) {
                    return Err(SolveError { message: format!("the controller failed: it returned a non-finite command {got:?}"), time: t, quantity: "control".into() });
                }
                for c in &got {
                    outside.1 += 1;
                    outside.2 = outside.2.min(*c);
                    outside.3 = outside.3.max(*c);
                    if !(0.0..=1.0).contains(c) {
                        outside.0 += 1;
                    }
                }
                out.copy_from_slice(&got);
                Ok(())
            };
            let ran = run_controlled(m, r, o, spec, level, y0, ctl).map_err(solve_err)?;
            clipped = Some([outside.0 as f64, outside.1 as f64, outside.2, outside.3]);
            ran
        }
    };
    let d = result_dict(py, res, effective_h_max(m, o))?;
    log_dict(py, &d, log)?;
    if let Some(c) = clipped {
        d.set_item("control_outside", c.to_vec())?;
    }
    Ok(d)
}

/// A run with the valves held at the passive law's command, in one piece (no loop).
pub(crate) fn held<'py, M: RideModel>(py: Python<'py>, m: &M, r: &M::Road, o: &RunOptions, spec: &ControlSpec, law: Law, y0: Option<&[f64]>) -> PyResult<Bound<'py, PyDict>> {
    let Law::Passive { command } = law else { return Err(PyValueError::new_err("fixed valves need the passive law")) };
    let (v5, v7) = spec.valves.ok_or_else(|| PyValueError::new_err("fixed valves need the valves"))?;
    let areas = vec![(v5.area(command), v7.area(command)); m.n_circuits().max(1)];
    let mv = m.with_valves(&areas).ok_or_else(|| PyValueError::new_err("a controlled run needs the front suspension (case IV) with its orifice losses on"))?;
    // a controlled valve 9 is held at the initial position with the passive law
    let mv = match spec.valve9 {
        Some(v9) => mv.with_valve9(&vec![v9.area(spec.initial); areas.len()]),
        None => mv,
    };
    let rest = mv.initial_state();
    let mut y0 = y0.unwrap_or(&rest).to_vec();
    if y0.len() != rest.len() {
        return Err(PyValueError::new_err(format!("initial state of {} values, expected {}", y0.len(), rest.len())));
    }
    // valve 10 held open: accumulator C's gas, charged to A's pressure, joins A's from the start
    let mv = match spec.valve10 {
        Some(c) if spec.open10 => {
            for j in 0..areas.len() {
                let (k, iva) = mv.circuit_gas(j);
                let p = mv.circuit_params(j);
                y0[iva] += c.scaled(k).volume_at(gas_pressure(p.p_a0, p.v_a0, p.n, y0[iva]), p.n);
            }
            mv.with_valve10(&c, &vec![true; areas.len()])
        }
        _ => mv,
    };
    let res = py.detach(|| run_from(&mv, r, o, &y0)).map_err(solve_err)?;
    result_dict(py, res, effective_h_max(&mv, o))
}
