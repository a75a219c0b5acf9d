//! Location of the switches of a piecewise-smooth system.
//!
//! A system with switching functions g(t, y) ([`OdeSystem::n_switches`]) is smooth within each
//! regime (the signs of g) and may jump across a switch: a tyre landing, a stop engaging with
//! its damper term. An adaptive method that steps across a jump sees it only through its error
//! estimate, and where within the step the jump fell sets the error of everything after it.
//! Here instead (Hairer, Norsett & Wanner, "Solving Ordinary Differential Equations I", 2nd ed.,
//! section II.6, "Discontinuous equations"): every step is integrated with the regime held
//! ([`OdeSystem::hold`]), so the method sees a smooth right-hand side; after an accepted step
//! the switching functions are evaluated at its end, and where one changed sign its root is
//! found on the step's dense output (Illinois regula falsi, to [`T_TOL`]). The step is then
//! repeated up to the root, the regime switched there and the method restarted (f
//! re-evaluated in the new regime). Taking the state at the root from the dense output
//! instead saves the repeated step but was less accurate on the tractor model at every
//! tolerance (docs/model.md section 8). A switch found at the very start of a step (a regime that the state
//! leaves at once, e.g. a grazing contact) is switched without a step, at most [`MAX_FLIPS`]
//! times at one instant; after that the step is taken across it as a method without location
//! would (chatter).

use super::{OdeSystem, SolveError, Stats};

/// Time resolution of a located switch [s] (relative to max(1, |t|)).
pub const T_TOL: f64 = 1e-12;
/// Switches at the start of a step allowed at one instant before a step crosses them.
pub const MAX_FLIPS: usize = 4;
/// In a step cut to reach a switch, other switches found within this last fraction of it are
/// made at its end with that one (the dense outputs of the two steps place a root differently
/// by their interpolation errors; cutting again for each would not end).
pub const END_FRACTION: f64 = 0.01;

/// What to do with an accepted step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Verdict {
    /// Keep it; no switch of the force laws within it.
    Keep,
    /// Keep it and switch the regime at its end (then restart: f in the new regime).
    KeepAndSwitch,
    /// Discard it and take this step instead, up to the first switch (whose regime changes at
    /// the end of that step).
    Cut(f64),
    /// Discard it: the regime was switched at the start of the step (restart there with the
    /// same step).
    SwitchedAtStart,
    /// Discard it: switches at the start keep coming at this instant (chatter); the regime is
    /// released (the system evaluates each state in its own regime) for one step, taken again
    /// with the same size.
    Release,
}

/// The switching state of an integration.
pub(crate) struct Switching {
    n: usize,
    regime: u32,
    /// Switching functions at the start of the current step, at the end and at the middle of
    /// the candidate.
    g0: Vec<f64>,
    g1: Vec<f64>,
    gm: Vec<f64>,
    gt: Vec<f64>,
    yt: Vec<f64>,
    /// The switches the current step was cut to reach (made at its end when the step kept is
    /// the cut one) and the cut step; the step that was cut, to resume with.
    pending: Option<(u32, f64)>,
    resume: Option<f64>,
    /// Start-of-step switches at the current instant, and that instant.
    flips: usize,
    flip_t: f64,
    /// The current step runs without a held regime ([`Verdict::Release`]); the step kept
    /// after it must restart.
    released: bool,
    restart: bool,
    /// The regime the step ends in, once decided.
    next: u32,
}

fn regime_of(g: &[f64]) -> u32 {
    g.iter().enumerate().fold(0, |r, (i, v)| if *v > 0.0 { r | (1 << i) } else { r })
}

impl Switching {
    /// Evaluate the switching functions at (t0, y0) and hold their regime. A system without
    /// switching functions, or `locate` false, gives an inert state (nothing held).
    pub(crate) fn start<S: OdeSystem>(sys: &S, t0: f64, y0: &[f64], locate: bool) -> Result<Switching, SolveError> {
        let n = if locate { sys.n_switches() } else { 0 };
        assert!(n <= 32, "at most 32 switching functions");
        let mut s = Switching {
            n,
            regime: 0,
            g0: vec![0.0; n],
            g1: vec![0.0; n],
            gm: vec![0.0; n],
            gt: vec![0.0; n],
            yt: vec![0.0; if n > 0 { y0.len() } else { 0 }],
            pending: None,
            resume: None,
            flips: 0,
            flip_t: f64::NAN,
            released: false,
            restart: false,
            next: 0,
        };
        if n > 0 {
            sys.switches(t0, y0, &mut s.g0)?;
            s.regime = regime_of(&s.g0);
            s.next = s.regime;
            sys.hold(s.regime);
        }
        Ok(s)
    }

    pub(crate) fn active(&self) -> bool {
        self.n > 0
    }

    /// Whether the next step is one cut to reach a switch (which must keep its size: the end
    /// of the integration does not stretch it).
    pub(crate) fn cut_pending(&self) -> bool {
        self.pending.is_some()
    }

    fn on(&self, i: usize) -> bool {
        self.regime & (1 << i) != 0
    }

    /// Check the accepted step from (t, y) of size h ending at y1, whose dense output
    /// `interp(theta, out)` gives the state at t + theta h. The switching functions are
    /// evaluated at the end and the middle of the step (a function that leaves its side and
    /// returns within half a step is found by the middle); the switches found are taken in
    /// time order, and the first that changes the force laws ([`OdeSystem::effective`]) is
    /// located; the others before it are made with it, a switch that changes no law (a clip
    /// crossing while the tyre is off the ground) is made without a cut.
    pub(crate) fn check<S: OdeSystem, I: FnMut(f64, &mut [f64])>(
        &mut self,
        sys: &S,
        t: f64,
        h: f64,
        y1: &[f64],
        mut interp: I,
        stats: &mut Stats,
    ) -> Result<Verdict, SolveError> {
        if self.n == 0 {
            return Ok(Verdict::Keep);
        }
        sys.switches(t + h, y1, &mut self.g1)?;
        if self.released {
            // the step ran in the regime of each state: hold the regime of its end
            self.released = false;
            self.restart = true;
            self.pending = None;
            self.resume = None;
            self.next = regime_of(&self.g1);
            return Ok(Verdict::KeepAndSwitch);
        }
        let tol = T_TOL * t.abs().max(1.0);
        interp(0.5, &mut self.yt);
        let yt = std::mem::take(&mut self.yt);
        let mid = sys.switches(t + 0.5 * h, &yt, &mut self.gm);
        self.yt = yt;
        mid?;
        // a step cut to reach switches makes them at its end
        let forced = match self.pending.take() {
            Some((bits, cut)) if cut == h => bits,
            _ => 0,
        };
        self.resume = self.resume.filter(|_| forced != 0);
        // the other switches within the step, in time order: (theta, index)
        let mut found: Vec<(f64, usize)> = Vec::new();
        for i in 0..self.n {
            if forced & (1 << i) != 0 {
                continue;
            }
            let (mid_off, end_off) = ((self.gm[i] > 0.0) != self.on(i), (self.g1[i] > 0.0) != self.on(i));
            let th = if mid_off {
                let fa = if (self.g0[i] > 0.0) == self.on(i) { self.g0[i] } else { 0.0 };
                self.locate(sys, t, h, i, (0.0, fa), (0.5, self.gm[i]), &mut interp)?
            } else if end_off {
                self.locate(sys, t, h, i, (0.5, self.gm[i]), (1.0, self.g1[i]), &mut interp)?
            } else {
                continue;
            };
            found.push((th, i));
        }
        found.sort_by(|a, b| a.0.total_cmp(&b.0));
        // the first switch that changes a force law, and every switch up to it
        let mut r = self.regime;
        let mut bits = 0u32;
        let mut first: Option<f64> = None;
        for &(th, i) in &found {
            if let Some(f) = first {
                if (th - f) * h > tol {
                    break;
                }
            }
            let r2 = r ^ (1 << i);
            if first.is_none() && sys.effective(r2) != sys.effective(r) {
                first = Some(th);
            }
            r = r2;
            bits |= 1 << i;
        }
        let Some(first) = first else {
            // no law changes within the step: make the switches at its end
            let all = found.iter().fold(0u32, |b, (_, i)| b | (1 << i));
            self.next = self.regime ^ forced ^ all;
            return Ok(if self.next != self.regime { Verdict::KeepAndSwitch } else { Verdict::Keep });
        };
        if first * h <= tol {
            // the state leaves the regime at once: switch at the start, unless that keeps
            // happening at this instant (then release the regime for a step)
            if self.flip_t != t {
                self.flip_t = t;
                self.flips = 0;
            }
            self.resume = None;
            if self.flips >= MAX_FLIPS {
                self.released = true;
                sys.release();
                return Ok(Verdict::Release);
            }
            self.flips += 1;
            stats.n_switches += (sys.effective(self.regime) ^ sys.effective(self.regime ^ bits)).count_ones() as usize;
            self.regime ^= bits;
            self.next = self.regime;
            sys.hold(self.regime);
            return Ok(Verdict::SwitchedAtStart);
        }
        let at_end = if forced != 0 { (1.0 - END_FRACTION) * h } else { h - tol };
        if first * h >= at_end {
            let all = found.iter().fold(0u32, |b, (_, i)| b | (1 << i));
            self.next = self.regime ^ forced ^ all;
            return Ok(Verdict::KeepAndSwitch);
        }
        // repeat the step up to the first switch of a law (landing just past it, on the new
        // side), making the switches before it with it
        self.pending = Some((bits, first * h));
        self.resume = Some(h);
        Ok(Verdict::Cut(first * h))
    }

    /// After a kept step: the regime it ends in becomes current (held, when it changed) and
    /// the switching functions at its end those of the next step's start. Returns whether the
    /// method must restart (f at the end re-evaluated: a force law changed, or the step ran
    /// without a held regime) and, after a step cut to reach a switch, the step that was cut
    /// (which the error test had accepted), to resume with instead of growing the step back
    /// from the cut one.
    pub(crate) fn advance<S: OdeSystem>(&mut self, sys: &S, stats: &mut Stats) -> (bool, Option<f64>) {
        if self.n == 0 {
            return (false, None);
        }
        std::mem::swap(&mut self.g0, &mut self.g1);
        let law = (sys.effective(self.next) ^ sys.effective(self.regime)).count_ones() as usize;
        stats.n_switches += law;
        let restart = law > 0 || std::mem::take(&mut self.restart);
        if self.next != self.regime || restart {
            self.regime = self.next;
            sys.hold(self.regime);
        }
        (restart, self.resume.take())
    }

    /// The first theta in (a, b] of the step at which switching function i has left the side
    /// of the current regime, given its values `fa` at a (on the regime's side, or 0: at
    /// theta = 0 the sign is taken as the regime's, as a switch just made may leave g_i a
    /// rounding error on the other side) and `fb` at b (off it); Illinois regula falsi on the
    /// dense output.
    #[allow(clippy::too_many_arguments)]
    fn locate<S: OdeSystem, I: FnMut(f64, &mut [f64])>(&mut self, sys: &S, t: f64, h: f64, i: usize, (a0, fa0): (f64, f64), (b0, fb0): (f64, f64), interp: &mut I) -> Result<f64, SolveError> {
        let on = self.on(i);
        let side = |v: f64| (v > 0.0) == on;
        let (mut a, mut fa) = (a0, fa0);
        let (mut b, mut fb) = (b0, fb0);
        let tol = T_TOL * t.abs().max(1.0) / h.abs().max(f64::MIN_POSITIVE);
        let mut last_side = 0i8;
        for _ in 0..200 {
            if b - a <= tol {
                break;
            }
            let mut m = if fb != fa { a - fa * (b - a) / (fb - fa) } else { 0.5 * (a + b) };
            if !(m > a && m < b) {
                m = 0.5 * (a + b);
            }
            interp(m, &mut self.yt);
            sys.switches(t + m * h, &self.yt, &mut self.gt)?;
            let fm = self.gt[i];
            if side(fm) {
                a = m;
                fa = fm;
                if last_side == 1 {
                    fb *= 0.5; // Illinois: halve the retained end's value
                }
                last_side = 1;
            } else {
                b = m;
                fb = fm;
                if last_side == -1 {
                    fa *= 0.5;
                }
                last_side = -1;
            }
        }
        Ok(b)
    }
}
