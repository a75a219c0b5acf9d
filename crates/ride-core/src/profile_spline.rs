//! The road between the points of a measured or generated profile: the cubic spline through
//! them with zero slope at both ends (clamped), and its antiderivative for the tyre's
//! moving-average contact (docs/model.md section 7 and D17).
//!
//! The Python layer (`tractor_ride.road.wheels`) samples it under the wheels at uniform times;
//! the samples then go to [`crate::road::Track`]. The points need not be uniformly spaced.

/// A clamped cubic spline through (x_i, z_i), x strictly increasing, with S'(x_0) = S'(x_n) = 0.
#[derive(Clone, Debug)]
pub struct ClampedSpline {
    x: Vec<f64>,
    /// Per interval i: S = c0 + c1 t + c2 t^2 + c3 t^3 in t = s - x_i.
    coef: Vec<[f64; 4]>,
    /// Antiderivative at x_i (0 at x_0).
    cum: Vec<f64>,
    /// The last point's elevation, returned as given at and beyond x_n (the last cubic's value
    /// at its end differs from it by round-off).
    z_end: f64,
}

impl ClampedSpline {
    /// The spline through the points; `None` with fewer than 2 points, lengths that differ or
    /// x not strictly increasing.
    ///
    /// The second derivatives M_i solve the tridiagonal system
    /// h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (d_i - d_{i-1}) with the
    /// slopes d_i = (z_{i+1} - z_i)/h_i of the chords and, for the zero end slopes,
    /// 2 h_0 M_0 + h_0 M_1 = 6 d_0 and h_{n-2} M_{n-2} + 2 h_{n-2} M_{n-1} = -6 d_{n-2}
    /// (de Boor, "A Practical Guide to Splines", chapter IV); the system is diagonally
    /// dominant and solved by the Thomas algorithm.
    pub fn new(x: &[f64], z: &[f64]) -> Option<ClampedSpline> {
        let n = x.len();
        if n < 2 || z.len() != n || x.windows(2).any(|w| !(w[1] > w[0])) {
            return None;
        }
        let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
        let d: Vec<f64> = (0..n - 1).map(|i| (z[i + 1] - z[i]) / h[i]).collect();
        // rows: a_i M_{i-1} + b_i M_i + c_i M_{i+1} = r_i
        let mut a = vec![0.0; n];
        let mut b = vec![0.0; n];
        let mut c = vec![0.0; n];
        let mut r = vec![0.0; n];
        b[0] = 2.0 * h[0];
        c[0] = h[0];
        r[0] = 6.0 * d[0];
        for i in 1..n - 1 {
            a[i] = h[i - 1];
            b[i] = 2.0 * (h[i - 1] + h[i]);
            c[i] = h[i];
            r[i] = 6.0 * (d[i] - d[i - 1]);
        }
        a[n - 1] = h[n - 2];
        b[n - 1] = 2.0 * h[n - 2];
        r[n - 1] = -6.0 * d[n - 2];
        // forward sweep, back substitution
        for i in 1..n {
            let w = a[i] / b[i - 1];
            b[i] -= w * c[i - 1];
            r[i] -= w * r[i - 1];
        }
        let mut m = vec![0.0; n];
        m[n - 1] = r[n - 1] / b[n - 1];
        for i in (0..n - 1).rev() {
            m[i] = (r[i] - c[i] * m[i + 1]) / b[i];
        }
        let mut coef = Vec::with_capacity(n - 1);
        let mut cum = Vec::with_capacity(n);
        cum.push(0.0);
        for i in 0..n - 1 {
            let hi = h[i];
            let c1 = d[i] - hi * (2.0 * m[i] + m[i + 1]) / 6.0;
            let c2 = 0.5 * m[i];
            let c3 = (m[i + 1] - m[i]) / (6.0 * hi);
            coef.push([z[i], c1, c2, c3]);
            let area = hi * (z[i] + hi * (c1 / 2.0 + hi * (c2 / 3.0 + hi * c3 / 4.0)));
            cum.push(cum[i] + area);
        }
        Some(ClampedSpline { x: x.to_vec(), coef, cum, z_end: z[n - 1] })
    }

    /// The interval of s (clamped to the ends) and t = s - x_i.
    #[inline]
    fn locate(&self, s: f64) -> (usize, f64) {
        let n = self.x.len();
        let s = s.clamp(self.x[0], self.x[n - 1]);
        let i = self.x.partition_point(|xi| *xi <= s).saturating_sub(1).min(n - 2);
        (i, s - self.x[i])
    }

    /// Elevation [m] at s [m]; at and beyond the ends exactly the end elevation (the road is
    /// flat there).
    #[inline]
    pub fn eval(&self, s: f64) -> f64 {
        let n = self.x.len();
        if s >= self.x[n - 1] {
            return self.z_end;
        }
        let (i, t) = self.locate(s);
        let [c0, c1, c2, c3] = self.coef[i];
        c0 + t * (c1 + t * (c2 + t * c3))
    }

    /// Integral [m^2] of the spline from x_0 to s, s clamped to [x_0, x_n] (the antiderivative
    /// that is 0 at x_0; beyond the ends the caller adds the flat road's part).
    #[inline]
    pub fn integral(&self, s: f64) -> f64 {
        let n = self.x.len();
        if s >= self.x[n - 1] {
            return self.cum[n - 1];
        }
        let (i, t) = self.locate(s);
        let [c0, c1, c2, c3] = self.coef[i];
        self.cum[i] + t * (c0 + t * (c1 / 2.0 + t * (c2 / 3.0 + t * c3 / 4.0)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cubic_with_zero_end_slopes_is_reproduced_exactly() {
        // z = 3 s^2 - 2 s^3 on [0, 1] has zero slope at both ends: the clamped spline through
        // any points of it is the cubic itself, and its integral s^3 - s^4 / 2
        let x = [0.0, 0.13, 0.4, 0.41, 0.77, 1.0];
        let z: Vec<f64> = x.iter().map(|s| 3.0 * s * s - 2.0 * s * s * s).collect();
        let sp = ClampedSpline::new(&x, &z).unwrap();
        for k in 0..=100 {
            let s = k as f64 / 100.0;
            assert!((sp.eval(s) - (3.0 * s * s - 2.0 * s * s * s)).abs() < 1e-14, "{s}");
            assert!((sp.integral(s) - (s * s * s - s * s * s * s / 2.0)).abs() < 1e-14, "{s}");
        }
        assert_eq!(sp.eval(-1.0), 0.0);
        assert_eq!(sp.eval(1.0), z[5]);
        assert_eq!(sp.eval(2.0), z[5]);
        assert_eq!(sp.integral(3.0), sp.integral(1.0));
    }

    #[test]
    fn bad_points_are_refused() {
        assert!(ClampedSpline::new(&[0.0], &[1.0]).is_none());
        assert!(ClampedSpline::new(&[0.0, 0.0], &[1.0, 2.0]).is_none());
        assert!(ClampedSpline::new(&[0.0, 1.0], &[1.0]).is_none());
        let two = ClampedSpline::new(&[0.0, 2.0], &[0.0, 1.0]).unwrap();
        assert!((two.eval(1.0) - 0.5).abs() < 1e-15); // the smooth step 3u^2 - 2u^3 at u = 1/2
    }
}
