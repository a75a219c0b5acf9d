//! The control loop of a run (docs/model.md section 16): valves 5 and 7 (and 9) set by a
//! controller at a fixed rate, and the levelling pump, on top of the run in pieces of
//! [`crate::simulate`] (one piece per control update).

use super::laws::Signals;
use super::sensor::Sensor;
use crate::assembly::RideModel;
use crate::elements::gas_switch::GasSwitch;
use crate::elements::strut::gas_pressure;
use crate::elements::valve::{DeadTime, ProportionalValve};
use crate::simulate::{resolve, run_pieces, Assembly, RunOptions, RunResult};
use crate::solver::SolveError;

/// The valves and the loop of a controlled run (docs/model.md section 16): proportional valves
/// 5 and 7 in every circuit ([`RideModel::n_circuits`]), updated `rate` times a second.
#[derive(Clone, Copy, Debug)]
pub struct ControlSpec {
    /// Control updates per second [Hz]; the command is held between updates.
    pub rate: f64,
    /// Valve 5 (chamber 1 - accumulator A, in series with throttle 6) and valve 7
    /// (accumulator B - chamber 2, in series with throttle 8); areas of the planar strut. None:
    /// no controlled valves (a run with level control only).
    pub valves: Option<(ProportionalValve, ProportionalValve)>,
    /// Valve 9 (chamber 1 - chamber 2) as a proportional valve of its own, in place of the
    /// parameters' valve 9 (needs `valves`); None: the parameters' valve 9.
    pub valve9: Option<ProportionalValve>,
    /// Valve position (and the command before the first update) at the start [0, 1].
    pub initial: f64,
    /// Valve 10 and its extra accumulator C (needs `valves`): one more command per circuit,
    /// open at 0.5 or more, closed below, reaching the valve after its switching time; None:
    /// no valve 10 (the paper's, closed).
    pub valve10: Option<GasSwitch>,
    /// Valve 10 open at the start (accumulator C charged to accumulator A's pressure at rest
    /// either way).
    pub open10: bool,
}

/// A levelling circuit (docs/model.md section 16): a pump that delivers oil into chamber 1 of
/// every circuit, or drains it to the tank, to bring the strut back to its level (its
/// compression at the design pose, 0) after a load change.
#[derive(Clone, Copy, Debug)]
pub struct Levelling {
    /// Pump flow [m^3/s] of the axle, shared by its circuits (a spatial cylinder's circuit
    /// gets half).
    pub flow: f64,
    /// Dead band [m]: the pump starts when the sensed compression leaves +-band, and stops when
    /// it crosses the level.
    pub band: f64,
    /// Cut-off [Hz] of the first-order low-pass on the strut's compression (infinity: none).
    pub cutoff: f64,
    /// Relief pressure [Pa]: no oil is pumped in while accumulator A is at or above it.
    pub relief: f64,
}

/// What the controller did: per update, its time [s], the commands it issued and the valve
/// positions at the update, each row 2 or, with valve 9, 3 values per circuit (valve 5, valve 7
/// (, valve 9) of circuit 0, then circuit 1; empty without valves), update-major.
#[derive(Clone, Debug, Default)]
pub struct ControlLog {
    pub time: Vec<f64>,
    pub commands: Vec<f64>,
    pub positions: Vec<f64>,
    /// The sensor signals the controller got, per update and circuit: v_body, v_axle, v_rel,
    /// a_body.
    pub signals: Vec<f64>,
    /// The levelling pump's flow [m^3/s] and the sensed compression [m] per update and circuit
    /// (empty without level control).
    pub pump: Vec<f64>,
    pub level: Vec<f64>,
}

/// A run whose valves 5 and 7 a controller sets and whose level a levelling circuit keeps, or
/// either: at every update t_k = k / rate the assembly's strut signals at the state
/// ([`RideModel::strut_signals`]; the body acceleration the backward difference of the body
/// velocity over the period, 0 at the first update) go to `controller`, which writes one command
/// per valve (clipped to [0, 1]); each command reaches its valve after the valve's dead time
/// (whole periods, [`DeadTime`]) and the valve follows it through its lag
/// ([`ProportionalValve::respond`]). The levelling pump's flow for the period follows from the
/// sensed compression ([`Levelling`]). Over each period the run integrates the assembly with
/// each valve's area at its mean position over the period
/// ([`ProportionalValve::mean_position`]) and the pump's flow.
///
/// The run starts from `y0` (None: the model's state at rest, [`RideModel::initial_state`]).
pub fn run_controlled<M, C>(model: &M, road: &M::Road, o: &RunOptions, spec: &ControlSpec, level: Option<&Levelling>, y0: Option<&[f64]>, mut controller: C) -> Result<(RunResult, ControlLog), SolveError>
where
    M: RideModel + Clone,
    C: FnMut(f64, &[Signals], &mut [f64]) -> Result<(), SolveError>,
{
    let o = &resolve(model, o);
    let nc = model.n_circuits();
    let err = |message: String, quantity: &str| SolveError { message, time: 0.0, quantity: quantity.into() };
    if nc == 0 {
        return Err(err("a controlled run needs the front suspension (case IV or front_suspension on): there is no valve to control and no strut to level".into(), "control"));
    }
    if let Some((v5, v7)) = spec.valves {
        if model.with_valves(&vec![(v5.area_max, v7.area_max); nc]).is_none() {
            return Err(err("a controlled run needs the orifice losses on (the valves are orifices)".into(), "control"));
        }
    }
    if !(spec.rate.is_finite() && spec.rate > 0.0) {
        return Err(err(format!("control rate {} Hz must be finite and > 0", spec.rate), "control.rate"));
    }
    if let Some(l) = level {
        if !(l.flow.is_finite() && l.flow > 0.0 && l.band.is_finite() && l.band >= 0.0 && l.relief > 0.0 && l.cutoff > 0.0) {
            return Err(err(format!("levelling: flow {} m^3/s must be > 0, band {} m >= 0, relief {} Pa and cut-off {} Hz > 0", l.flow, l.band, l.relief, l.cutoff), "levelling"));
        }
    }
    let h = 1.0 / spec.rate;
    let rest = model.initial_state();
    let y0_given: &[f64] = y0.unwrap_or(&rest);
    if (spec.valve9.is_some() || spec.valve10.is_some()) && spec.valves.is_none() {
        return Err(err("a controlled valve 9 or 10 needs the controlled valves 5 and 7".into(), "control"));
    }
    // the proportional valves of a circuit, in the order of the commands: 5, 7 (, 9); valve
    // 10's command comes last
    let valves: Option<Vec<ProportionalValve>> = spec.valves.map(|(a, b)| match spec.valve9 {
        Some(v9) => vec![a, b, v9],
        None => vec![a, b],
    });
    let npv = valves.as_ref().map_or(0, |v| v.len());
    let per = npv + usize::from(spec.valve10.is_some());
    let nv = per * nc;
    let init = ProportionalValve::clip(spec.initial);
    let init10 = if spec.open10 { 1.0 } else { 0.0 };
    let start = |i: usize| if i % per == npv { init10 } else { init };
    let mut pos: Vec<f64> = (0..nv).map(start).collect();
    // a command delayed beyond the run's last update never arrives: the line need not be
    // longer (a dead time of 1e8 s would otherwise ask for a queue of 5e10 commands)
    let n_updates = (o.duration / h).ceil().min(1e9) as usize + 2;
    let mut lines: Vec<DeadTime> = match &valves {
        Some(v) => (0..nv)
            .map(|i| {
                let delay = if i % per < npv { v[i % per].dead_time } else { spec.valve10.map_or(0.0, |c| c.switch_time) };
                DeadTime::new(DeadTime::periods(delay, h).min(n_updates), start(i))
            })
            .collect(),
        None => Vec::new(),
    };
    // valve 10: whether it is open, and accumulator C's gas volume while it is closed (charged
    // to accumulator A's pressure at the start)
    let mut open10 = vec![false; nc];
    let mut v_c = vec![0.0; nc];
    if let Some(c) = spec.valve10 {
        let y_rest = y0_given;
        for (j, v) in v_c.iter_mut().enumerate() {
            let (k, iva) = model.circuit_gas(j);
            let p = model.circuit_params(j);
            *v = c.scaled(k).volume_at(gas_pressure(p.p_a0, p.v_a0, p.n, y_rest[iva]), p.n);
        }
    }
    let mut sig = vec![Signals::default(); nc];
    let mut levels = vec![(0.0, 0.0); nc];
    let mut level_sensors: Vec<Sensor> = (0..nc).map(|_| Sensor::new(level.map_or(f64::INFINITY, |l| l.cutoff), h, 0)).collect();
    let mut pumping = vec![0i8; nc];
    let mut flows = vec![0.0; nc];
    let mut v_prev: Option<Vec<f64>> = None;
    let mut cmd = vec![init; nv];
    let mut log = ControlLog::default();
    if y0_given.len() != rest.len() {
        return Err(err(format!("initial state of {} values, expected {}", y0_given.len(), rest.len()), "initial_state"));
    }
    // what set the previous period's assembly: the valves' areas, valve 9's, valve 10's state
    // (as 0 or 1) and the pump's flows, per circuit; a period that sets them all to the same
    // values has the same right-hand side
    let mut set_prev: Vec<f64> = Vec::new();
    let mut set: Vec<f64> = Vec::with_capacity(4 * nc);
    let mut areas = vec![(0.0, 0.0); nc];
    let mut areas9 = vec![0.0; nc];
    let res = run_pieces(model, road, o, y0_given, |k, t, y, own| {
        let t_k = k as f64 * h;
        let end = (k + 1) as f64 * h;
        log.time.push(t_k);
        set.clear();
        if let Some(v) = &valves {
            model.strut_signals(y, &mut sig);
            for (j, s) in sig.iter_mut().enumerate() {
                s.a_body = v_prev.as_ref().map_or(0.0, |vp| (s.v_body - vp[j]) / h);
            }
            v_prev = Some(sig.iter().map(|s| s.v_body).collect());
            controller(t, &sig, &mut cmd)?;
            log.positions.extend_from_slice(&pos);
            for s in &sig {
                log.signals.extend_from_slice(&[s.v_body, s.v_axle, s.v_rel, s.a_body]);
            }
            let dt = end.min(o.duration.max(t_k)) - t_k;
            for i in 0..nv {
                cmd[i] = ProportionalValve::clip(cmd[i]);
                log.commands.push(cmd[i]);
                let c = lines[i].push(cmd[i]);
                let j = i / per;
                if i % per == npv {
                    // valve 10: the gas of accumulator C joins A's state, or leaves it
                    let sw = spec.valve10.expect("valve 10 has a command only when given");
                    let want = c >= 0.5;
                    if want != open10[j] {
                        let (k, iva) = model.circuit_gas(j);
                        let p = model.circuit_params(j);
                        let cs = sw.scaled(k);
                        if want {
                            y[iva] = cs.open(y[iva], v_c[j], p.p_a0, p.v_a0, p.n).0;
                        } else {
                            let (va, vc) = cs.split(y[iva], p.p_a0, p.v_a0, p.n);
                            y[iva] = va;
                            v_c[j] = vc;
                        }
                        open10[j] = want;
                    }
                    pos[i] = if want { 1.0 } else { 0.0 };
                    continue;
                }
                let vi = &v[i % per];
                let mean = vi.area(vi.mean_position(pos[i], c, dt));
                match i % per {
                    0 => areas[j].0 = mean,
                    1 => areas[j].1 = mean,
                    _ => areas9[j] = mean,
                }
                pos[i] = vi.respond(pos[i], c, h);
            }
            for j in 0..nc {
                set.extend_from_slice(&[areas[j].0, areas[j].1]);
                if npv == 3 {
                    set.push(areas9[j]);
                }
                if spec.valve10.is_some() {
                    set.push(if open10[j] { 1.0 } else { 0.0 });
                }
            }
        }
        let n_valves = set.len();
        // the period's assembly, set (in place) only where the valves changed: a period whose
        // valves are the previous one's has the previous assembly's (but for the pump's flow,
        // which neither the levels nor the valves depend on)
        let same_valves = k > 0 && set_prev.len() >= n_valves && set_prev[..n_valves].iter().zip(&set).all(|(a, b)| a.to_bits() == b.to_bits());
        if valves.is_some() && !same_valves {
            let mv = own.get_or_insert_with(|| model.clone());
            mv.set_valves(model, &areas);
            if npv == 3 {
                mv.set_valve9(&areas9);
            }
            if let Some(sw) = spec.valve10 {
                mv.set_valve10(&sw, &open10);
            }
        }
        if let Some(l) = level {
            // (the period's assembly: with valve 10 open A's gas holds C's)
            own.as_ref().unwrap_or(model).strut_levels(y, &mut levels);
            for j in 0..nc {
                let (s, p_a) = levels[j];
                let sensed = level_sensors[j].read(s, 0.0);
                pumping[j] = match pumping[j] {
                    0 if sensed > l.band => 1,
                    0 if sensed < -l.band => -1,
                    1 if sensed <= 0.0 => 0,
                    -1 if sensed >= 0.0 => 0,
                    d => d,
                };
                // one pump for the axle: each of the circuits gets its share
                let q = l.flow / nc as f64;
                flows[j] = match pumping[j] {
                    1 if p_a < l.relief => q,
                    -1 => -q,
                    _ => 0.0,
                };
                log.pump.push(flows[j]);
                log.level.push(sensed);
            }
            set.extend_from_slice(&flows);
        }
        let same = same_valves && set_prev.len() == set.len() && set_prev[n_valves..].iter().zip(&set[n_valves..]).all(|(a, b)| a.to_bits() == b.to_bits());
        std::mem::swap(&mut set_prev, &mut set);
        if same {
            return Ok(Some((Assembly::Same, end)));
        }
        if level.is_some() {
            own.get_or_insert_with(|| model.clone()).set_pump(&flows);
        }
        Ok(Some((Assembly::Changed, end)))
    })?;
    Ok((res, log))
}
