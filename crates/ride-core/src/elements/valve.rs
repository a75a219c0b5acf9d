//! A proportional valve: the flow area of an orifice that follows a command through the valve's
//! own dynamics (issue 22: valves 5, 7 and 9 of the paper's front axle under control).
//!
//! The command u in [0, 1] sets the area A = A_min + u (A_max - A_min) (a proportional valve's
//! spool position is linear in its current; the area in the spool position). The valve follows
//! the command it received a dead time T_d earlier through a first-order lag of bandwidth f_v,
//! `tau du_v/dt = u_c(t - T_d) - u_v` with `tau = 1 / (2 pi f_v)`, so that a held command c reached from u_v(t_0) gives the exact response
//! u_v(t) = c + (u_v(t_0) - c) exp(-(t - t_0)/tau) ([`ProportionalValve::respond`]). A control
//! law updates its command at a fixed rate and holds it in between (zero-order hold), so the
//! valve's position over a run is this exponential piece by piece. The element knows nothing of
//! the strut: the area goes to the orifice laws of `strut/orifice.rs`.

use std::f64::consts::PI;

/// A proportional valve: area range, bandwidth and dead time, in SI units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProportionalValve {
    /// Flow area at command 0 [m^2] (> 0: a proportional valve never closes fully).
    pub area_min: f64,
    /// Flow area at command 1 [m^2].
    pub area_max: f64,
    /// Bandwidth f_v [Hz]: the -3 dB frequency of the first-order lag (5-50 Hz typical).
    pub bandwidth: f64,
    /// Dead time T_d [s] between a command and the valve's response to it (>= 0).
    pub dead_time: f64,
}

/// Why a [`ProportionalValve`] cannot be built.
#[derive(Clone, Debug, PartialEq)]
pub struct ValveError(pub String);

impl ProportionalValve {
    /// The valve, or an error naming the first parameter out of range: 0 < A_min <= A_max, all
    /// finite, f_v > 0, T_d >= 0.
    pub fn new(area_min: f64, area_max: f64, bandwidth: f64, dead_time: f64) -> Result<Self, ValveError> {
        if !(area_min.is_finite() && area_min > 0.0) {
            return Err(ValveError(format!("area_min = {area_min} m^2: must be finite and > 0")));
        }
        if !(area_max.is_finite() && area_max >= area_min) {
            return Err(ValveError(format!("area_max = {area_max} m^2: must be finite and >= area_min = {area_min} m^2")));
        }
        if !(bandwidth.is_finite() && bandwidth > 0.0) {
            return Err(ValveError(format!("bandwidth = {bandwidth} Hz: must be finite and > 0")));
        }
        if !(dead_time.is_finite() && dead_time >= 0.0) {
            return Err(ValveError(format!("dead_time = {dead_time} s: must be finite and >= 0")));
        }
        Ok(ProportionalValve { area_min, area_max, bandwidth, dead_time })
    }

    /// Time constant tau = 1 / (2 pi f_v) [s] of the lag.
    #[inline]
    pub fn time_constant(&self) -> f64 {
        1.0 / (2.0 * PI * self.bandwidth)
    }

    /// A command clipped to [0, 1]; NaN becomes 0 (the valve's safe end, the smallest area:
    /// the stiffest damping), so no command leaves its limits.
    #[inline]
    pub fn clip(command: f64) -> f64 {
        if command.is_nan() {
            0.0
        } else {
            command.clamp(0.0, 1.0)
        }
    }

    /// Flow area [m^2] at the valve position u_v in [0, 1].
    #[inline]
    pub fn area(&self, position: f64) -> f64 {
        self.area_min + Self::clip(position) * (self.area_max - self.area_min)
    }

    /// The position [0, 1] whose area is `area` [m^2], clipped to the valve's range.
    #[inline]
    pub fn position_of(&self, area: f64) -> f64 {
        if self.area_max > self.area_min {
            Self::clip((area - self.area_min) / (self.area_max - self.area_min))
        } else {
            0.0
        }
    }

    /// The valve position after `dt` [s] >= 0 from `position` under the held command `command`
    /// (clipped): the exact solution of the first-order lag, c + (u_v - c) exp(-dt/tau).
    #[inline]
    pub fn respond(&self, position: f64, command: f64, dt: f64) -> f64 {
        let c = Self::clip(command);
        c + (position - c) * (-dt / self.time_constant()).exp()
    }

    /// The mean position over `dt` [s] > 0 from `position` under the held command `command`:
    /// (1/dt) int_0^dt u_v dt' = c + (u_v - c) tau (1 - exp(-dt/tau)) / dt (the area a piece of a
    /// run that holds the area constant over dt gives the orifice; `position` itself for dt =
    /// 0).
    #[inline]
    pub fn mean_position(&self, position: f64, command: f64, dt: f64) -> f64 {
        let c = Self::clip(command);
        if !(dt > 0.0) {
            return position;
        }
        let tau = self.time_constant();
        c + (position - c) * tau * (-(-dt / tau).exp_m1()) / dt
    }
}

/// Commands through a valve's dead time: a command issued at a control update reaches the valve
/// `delay` updates later (the dead time over the control period, rounded to the nearest whole
/// number of periods: [`DeadTime::periods`]); before the first command arrives the valve holds
/// its initial command.
#[derive(Clone, Debug)]
pub struct DeadTime {
    queue: std::collections::VecDeque<f64>,
    delay: usize,
}

impl DeadTime {
    /// The number of control periods `period` [s] > 0 closest to the dead time `dead_time` [s].
    pub fn periods(dead_time: f64, period: f64) -> usize {
        (dead_time / period).round().max(0.0) as usize
    }

    /// A line of `delay` periods holding `initial` (the command before the run).
    pub fn new(delay: usize, initial: f64) -> Self {
        DeadTime { queue: std::iter::repeat(initial).take(delay).collect(), delay }
    }

    /// Issue `command` at this update; returns the command that reaches the valve now.
    pub fn push(&mut self, command: f64) -> f64 {
        if self.delay == 0 {
            return command;
        }
        self.queue.push_back(command);
        self.queue.pop_front().unwrap_or(command)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn valve() -> ProportionalValve {
        ProportionalValve::new(1e-6, 9e-6, 20.0, 0.0).unwrap()
    }

    #[test]
    fn the_step_response_is_the_first_order_lag() {
        // reference: the lag's closed form, 1 - exp(-t/tau), and its -3 dB point: at one time
        // constant the step has risen by 1 - 1/e
        let v = valve();
        let tau = 1.0 / (2.0 * PI * 20.0);
        assert!((v.time_constant() - tau).abs() < 1e-18);
        assert!((v.respond(0.0, 1.0, tau) - (1.0 - (-1.0f64).exp())).abs() < 1e-15);
        // the exact response composes: two half steps are one step
        let half = v.respond(v.respond(0.2, 0.9, 0.004), 0.9, 0.004);
        assert!((half - v.respond(0.2, 0.9, 0.008)).abs() < 1e-15);
        // and against a fine explicit integration of tau u' = c - u (Euler, 1e6 steps)
        let (mut u, n, t) = (0.1, 1_000_000, 0.03);
        let h = t / n as f64;
        for _ in 0..n {
            u += h * (0.7 - u) / tau;
        }
        assert!((u - v.respond(0.1, 0.7, t)).abs() < 1e-6);
    }

    #[test]
    fn the_mean_position_is_the_integral_of_the_response() {
        let v = valve();
        let (u0, c, dt) = (0.9, 0.1, 0.006);
        // trapezoidal quadrature of the exact response, 20 000 intervals
        let n = 20_000;
        let mut s = 0.5 * (v.respond(u0, c, 0.0) + v.respond(u0, c, dt));
        for i in 1..n {
            s += v.respond(u0, c, dt * i as f64 / n as f64);
        }
        let mean = s / n as f64;
        assert!((mean - v.mean_position(u0, c, dt)).abs() < 1e-9);
        assert_eq!(v.mean_position(u0, c, 0.0), u0);
    }

    #[test]
    fn commands_and_areas_stay_in_their_limits() {
        let v = valve();
        for c in [-3.0, -0.0, 0.5, 1.0, 7.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let u = v.respond(0.5, c, 0.01);
            assert!((0.0..=1.0).contains(&u), "{c}: {u}");
            let a = v.area(u);
            assert!(a >= v.area_min && a <= v.area_max, "{c}: {a}");
        }
        assert_eq!(v.area(0.0), 1e-6);
        assert_eq!(v.area(1.0), 9e-6);
        assert!((v.position_of(5e-6) - 0.5).abs() < 1e-15);
        assert_eq!(v.position_of(1.0), 1.0);
    }

    #[test]
    fn bad_parameters_are_refused_by_name() {
        assert!(ProportionalValve::new(0.0, 1e-6, 20.0, 0.0).unwrap_err().0.contains("area_min"));
        assert!(ProportionalValve::new(2e-6, 1e-6, 20.0, 0.0).unwrap_err().0.contains("area_max"));
        assert!(ProportionalValve::new(1e-6, 2e-6, 0.0, 0.0).unwrap_err().0.contains("bandwidth"));
        assert!(ProportionalValve::new(1e-6, 2e-6, 5.0, -1e-3).unwrap_err().0.contains("dead_time"));
    }

    #[test]
    fn the_dead_time_delays_by_whole_periods() {
        assert_eq!(DeadTime::periods(0.012, 0.005), 2);
        assert_eq!(DeadTime::periods(0.0, 0.005), 0);
        let mut d = DeadTime::new(2, 0.3);
        let out: Vec<f64> = [1.0, 2.0, 3.0, 4.0].iter().map(|c| d.push(*c)).collect();
        assert_eq!(out, vec![0.3, 0.3, 1.0, 2.0]);
        let mut none = DeadTime::new(0, 0.3);
        assert_eq!(none.push(0.8), 0.8);
    }
}
