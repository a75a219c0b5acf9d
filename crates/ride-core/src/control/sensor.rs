//! A sensor as the controller sees it: the model signal through a first-order low-pass of
//! cut-off f_c, sampled at the control rate, delayed by whole control periods, plus noise (the
//! noise samples come from the caller, seeded, so that a run is deterministic).
//!
//! The low-pass is discretised exactly for a signal that steps to each new sample at the
//! previous sampling instant and holds it over the period h: y_k = y_{k-1} + (1 - exp(-2 pi
//! f_c h)) (x_k - y_{k-1}), so that the samples of a step are those of the continuous filter's
//! step response.

use std::collections::VecDeque;
use std::f64::consts::PI;

/// One sensor channel: low-pass, delay, noise.
#[derive(Clone, Debug)]
pub struct Sensor {
    /// Weight of a new sample: 1 - exp(-2 pi f_c h); 1 without a filter (f_c = inf).
    alpha: f64,
    state: Option<f64>,
    line: VecDeque<f64>,
    delay: usize,
}

impl Sensor {
    /// A sensor of low-pass cut-off `cutoff` [Hz] (`f64::INFINITY`: none) read every `period`
    /// [s], delayed by `delay` periods. Its filter starts at the first sample (no start-up
    /// transient from zero).
    pub fn new(cutoff: f64, period: f64, delay: usize) -> Sensor {
        let alpha = if cutoff.is_finite() { -(-2.0 * PI * cutoff * period).exp_m1() } else { 1.0 };
        Sensor { alpha, state: None, line: VecDeque::with_capacity(delay + 1), delay }
    }

    /// Take the signal `x` and the noise sample `noise` of this update; returns what the
    /// controller reads now (the filtered signal of `delay` updates ago, plus this update's
    /// noise; the first sample while the line fills).
    pub fn read(&mut self, x: f64, noise: f64) -> f64 {
        let y = match self.state {
            None => x,
            Some(y) => y + self.alpha * (x - y),
        };
        self.state = Some(y);
        self.line.push_back(y);
        let out = if self.line.len() > self.delay { self.line.pop_front().unwrap_or(y) } else { *self.line.front().unwrap_or(&y) };
        out + noise
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_filter_follows_the_continuous_step_response_at_the_samples() {
        // reference: the first-order low-pass's step response 1 - exp(-2 pi f_c t)
        let (fc, h) = (10.0, 1e-3);
        let mut s = Sensor::new(fc, h, 0);
        assert_eq!(s.read(0.0, 0.0), 0.0);
        for k in 1..=50 {
            let y = s.read(1.0, 0.0);
            let t = k as f64 * h;
            assert!((y - (1.0 - (-2.0 * PI * fc * t).exp())).abs() < 1e-12, "{k}");
        }
    }

    #[test]
    fn the_delay_is_whole_periods_and_noise_is_added() {
        let mut s = Sensor::new(f64::INFINITY, 1e-3, 2);
        let out: Vec<f64> = [1.0, 2.0, 3.0, 4.0].iter().map(|x| s.read(*x, 0.0)).collect();
        assert_eq!(out, vec![1.0, 1.0, 1.0, 2.0]);
        let mut n = Sensor::new(f64::INFINITY, 1e-3, 0);
        assert_eq!(n.read(2.0, 0.25), 2.25);
    }
}
