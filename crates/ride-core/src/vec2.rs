//! Planar vectors in the (x forward, z up) plane and rotations by counter-clockwise angles.

pub type V2 = [f64; 2];

#[inline]
pub fn add(a: V2, b: V2) -> V2 {
    [a[0] + b[0], a[1] + b[1]]
}
#[inline]
pub fn sub(a: V2, b: V2) -> V2 {
    [a[0] - b[0], a[1] - b[1]]
}
#[inline]
pub fn scale(a: V2, s: f64) -> V2 {
    [a[0] * s, a[1] * s]
}
#[inline]
pub fn dot(a: V2, b: V2) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}
#[inline]
pub fn norm(a: V2) -> f64 {
    (a[0] * a[0] + a[1] * a[1]).sqrt()
}
/// Rotate by +90 degrees (counter-clockwise): (x, z) -> (-z, x).
#[inline]
pub fn perp(a: V2) -> V2 {
    [-a[1], a[0]]
}
/// Unit vector at counter-clockwise angle `t` from +x.
#[inline]
pub fn unit(t: f64) -> V2 {
    [t.cos(), t.sin()]
}
/// Rotate `p` counter-clockwise by angle `a`.
#[inline]
pub fn rot(a: f64, p: V2) -> V2 {
    let (s, c) = a.sin_cos();
    rot_cs((c, s), p)
}
/// Rotate `p` counter-clockwise by the angle whose (cos, sin) is `cs`.
#[inline(always)]
pub fn rot_cs(cs: (f64, f64), p: V2) -> V2 {
    let (c, s) = cs;
    [c * p[0] - s * p[1], s * p[0] + c * p[1]]
}
/// Angle of a vector, counter-clockwise from +x.
#[inline]
pub fn angle(a: V2) -> f64 {
    a[1].atan2(a[0])
}
