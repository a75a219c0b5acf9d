//! Profiling aid: `cargo run --release --example rhs_bench -- PARAMS FRONT REAR DT CASE [RTOL FS]`
//! (RTOL 0 or absent: the default solver of the model, as `tr.simulate` resolves it)
//! (params as `name value` lines, e.g. from `tr.default_params().items()`; road samples one per
//! line). Env: `LEAN=1`, `METRICS=1`, `AXLE=f` (below). Prints the time per run and per right-hand side evaluation; `REPS=n` repeats, `MICRO=1`
//! times the right-hand side alone. For perf and callgrind; the figures that count are printed by
//! benchmarks/simulate.py.
use std::collections::HashMap;
use std::time::Instant;

use ride_core::config::{Config, Switches};
use ride_core::model::Model;
use ride_core::road::{RoadInput, Track};
use ride_core::simulate::{run, RunOptions};

fn read_vec(path: &str) -> Vec<f64> {
    std::fs::read_to_string(path).unwrap().lines().filter_map(|l| l.trim().parse().ok()).collect()
}

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let params: HashMap<String, f64> = std::fs::read_to_string(&a[1])
        .unwrap()
        .lines()
        .filter_map(|l| {
            let mut it = l.split_whitespace();
            Some((it.next()?.to_string(), it.next()?.parse().ok()?))
        })
        .collect();
    let dt: f64 = a[4].parse().unwrap();
    let road = RoadInput { front: Track::new(dt, read_vec(&a[2])), rear: Track::new(dt, read_vec(&a[3])) };
    let sw = Switches::case(&a[5]).unwrap();
    let rtol: f64 = a.get(6).map(|s| s.parse().unwrap()).unwrap_or(0.0);
    let fs: f64 = a.get(7).map(|s| s.parse().unwrap()).unwrap_or(500.0);
    let model = Model::new(Config::new(&params, sw, 2.0).unwrap()).unwrap();
    if std::env::var("MICRO").is_ok() {
        micro(&model, &road);
        return;
    }
    // LEAN=1: the channels of the comfort metrics only, without the states (as a study records)
    let lean = std::env::var("LEAN").is_ok();
    // (tractor_ride.METRIC_CHANNELS)
    let metric = ["seat_acc_z", "cabin_floor_acc_z", "cabin_acc_z", "chassis_acc_x", "chassis_acc_z", "chassis_acc_pitch", "implement_acc_z", "front_tyre_dynamic_load", "rear_tyre_dynamic_load", "strut_deflection"];
    let index = |n: &str| ride_core::model::CHANNELS.iter().position(|c| *c == n).expect("channel");
    let channels = if lean { metric.iter().map(|n| index(n)).collect() } else { Vec::new() };
    // METRICS=1: the default tolerances for run metrics (with RTOL 0); AXLE=f: the axle-rate
    // tolerance factor (default: as resolved)
    let accuracy = if std::env::var("METRICS").is_ok() { ride_core::simulate::Accuracy::Metrics } else { ride_core::simulate::Accuracy::Histories };
    let axle_tol_factor = std::env::var("AXLE").ok().and_then(|s| s.parse().ok()).unwrap_or(0.0);
    let o = RunOptions { rtol, fs, duration: 50.0, channels, states: !lean, accuracy, axle_tol_factor, ..Default::default() };
    let n: usize = std::env::var("REPS").ok().and_then(|s| s.parse().ok()).unwrap_or(5);
    let t = Instant::now();
    let mut stats = None;
    for _ in 0..n {
        stats = Some(run(&model, &road, &o).unwrap().stats);
    }
    let el = t.elapsed().as_secs_f64() / n as f64;
    let s = stats.unwrap();
    println!("{:.2} ms per run, {} steps, {} rejected, {} rhs, {:.0} ns per rhs (incl. outputs)", el * 1e3, s.n_steps, s.n_rejected, s.n_rhs, el / s.n_rhs as f64 * 1e9);
}

/// `MICRO=1`: the right-hand side alone in a tight loop.
pub fn micro(model: &Model, road: &RoadInput) {
    let mut y = model.initial_state();
    for (i, v) in y.iter_mut().enumerate().take(16) {
        *v += 1e-3 * (i as f64 + 1.0).sin();
    }
    let n = 200_000;
    let t = Instant::now();
    let mut acc = 0.0;
    for k in 0..n {
        y[0] = k as f64 * 1e-9;
        let kin = model.kinematics(std::hint::black_box(&y)).unwrap();
        acc += std::hint::black_box(&kin).driver.r[1];
    }
    let tk = t.elapsed().as_secs_f64() / n as f64;
    let kin0 = model.kinematics(&y).unwrap();
    let t = Instant::now();
    for k in 0..n {
        let f = model.forces(0.5 + k as f64 * 1e-9, std::hint::black_box(&y), std::hint::black_box(&kin0), road);
        acc += std::hint::black_box(&f).strut.force;
    }
    println!("forces {:.0} ns", t.elapsed().as_secs_f64() / n as f64 * 1e9);
    let h = model.cfg.hitch;
    let t = Instant::now();
    for k in 0..n {
        let p = h.pose(std::hint::black_box(1e-3 + k as f64 * 1e-12)).unwrap();
        acc += std::hint::black_box(&p).implement.p[0];
    }
    println!("pose {:.0} ns", t.elapsed().as_secs_f64() / n as f64 * 1e9);
    let mut dy = [0.0; ride_core::model::NY];
    let t = Instant::now();
    for k in 0..n {
        y[0] = k as f64 * 1e-9;
        model.rhs(0.5, std::hint::black_box(&y), road, &mut dy).unwrap();
        std::hint::black_box(&mut dy);
        acc += dy[9];
    }
    let tr = t.elapsed().as_secs_f64() / n as f64;
    let mut out = [0.0; 32];
    let qdd = [0.1; 8];
    let t = Instant::now();
    for k in 0..n {
        y[0] = k as f64 * 1e-9;
        model.outputs_with(0.5, std::hint::black_box(&y), &qdd, road, None, &mut out).unwrap();
        std::hint::black_box(&mut out);
        acc += out[9];
    }
    println!("outputs_with {:.0} ns", t.elapsed().as_secs_f64() / n as f64 * 1e9);
    let t = Instant::now();
    for k in 0..n {
        y[0] = k as f64 * 1e-9;
        model.outputs_all(0.5, std::hint::black_box(&y), &qdd, road, None, &mut out).unwrap();
        std::hint::black_box(&mut out);
        acc += out[9];
    }
    println!("outputs_all {:.0} ns", t.elapsed().as_secs_f64() / n as f64 * 1e9);
    println!("kinematics {:.0} ns, full rhs {:.0} ns ({acc:.3e})", tk * 1e9, tr * 1e9);
}
