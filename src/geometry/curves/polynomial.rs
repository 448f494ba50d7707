//! [`PolynomialCurve`]: `P(mu) = a_0 + a_1 mu + ... + a_(N-1) mu^(N-1)` with
//! vector coefficients (lecture 12), and the two ways the notes build one:
//! the quadratic through three points and the cubic spline patch from end
//! points and gradients.

use super::affine::{mul, narrow, param, scale_int, wide};
use super::curve::Curve;
use crate::math::{DVec3, Fx, Fx64, Vec3};

/// A polynomial curve with `N` vector coefficients in 32.32, evaluated by
/// Horner's rule.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct PolynomialCurve<const N: usize> {
    /// `a_0 ..= a_(N-1)`: `P(mu) = sum a_k mu^k`.
    pub coefficients: [DVec3; N],
}

/// A parametric quadratic `a_2 mu^2 + a_1 mu + a_0`.
pub type Quadratic = PolynomialCurve<3>;

/// A cubic spline patch `a_3 mu^3 + a_2 mu^2 + a_1 mu + a_0`.
pub type Cubic = PolynomialCurve<4>;

/// Lecture 12's inverse matrix: `(a_0, a_1, a_2, a_3) = M (P_i, P'_i,
/// P_(i+1), P'_(i+1))`, the same for every patch and any dimension.
pub const CUBIC_PATCH_MATRIX: [[i64; 4]; 4] = [[1, 0, 0, 0], [0, 1, 0, 0], [-3, -2, 3, -1], [2, 1, -2, 1]];

impl<const N: usize> PolynomialCurve<N> {
    /// A curve from its coefficients.
    #[must_use]
    pub const fn new(coefficients: [DVec3; N]) -> Self {
        Self { coefficients }
    }

    /// `P(mu)` in 32.32 (Horner's rule, one rounding per step).
    #[must_use]
    pub fn point_wide(&self, mu: Fx64) -> DVec3 {
        let mut acc = DVec3::ZERO;
        for a in self.coefficients.iter().rev() {
            acc = DVec3::new(mul(acc.x, mu), mul(acc.y, mu), mul(acc.z, mu)) + *a;
        }
        acc
    }

    /// `P'(mu) = sum k a_k mu^(k-1)` in 32.32.
    #[must_use]
    pub fn tangent_wide(&self, mu: Fx64) -> DVec3 {
        let mut acc = DVec3::ZERO;
        for (k, a) in self.coefficients.iter().enumerate().skip(1).rev() {
            acc = DVec3::new(mul(acc.x, mu), mul(acc.y, mu), mul(acc.z, mu)) + scale_int(*a, k as i64);
        }
        acc
    }
}

impl<const N: usize> Curve for PolynomialCurve<N> {
    fn point(&self, mu: Fx) -> Vec3 {
        narrow(self.point_wide(param(mu)))
    }

    fn tangent(&self, mu: Fx) -> Vec3 {
        narrow(self.tangent_wide(param(mu)))
    }
}

impl Quadratic {
    /// The parametric quadratic through `p0` at `mu = 0`, `p1` at
    /// `mu = 1/2` and `p2` at `mu = 1` (lecture 12): from `P_0 = a_0`,
    /// `P_2 = a_2 + a_1 + a_0` and `P_1 = a_2/4 + a_1/2 + a_0`,
    /// `a_1 = -3 P_0 + 4 P_1 - P_2` and `a_2 = 2 P_0 - 4 P_1 + 2 P_2` (exact).
    #[must_use]
    pub fn through(p0: Vec3, p1: Vec3, p2: Vec3) -> Self {
        let (p0, p1, p2) = (wide(p0), wide(p1), wide(p2));
        Self::new([
            p0,
            scale_int(p0, -3) + scale_int(p1, 4) - p2,
            scale_int(p0, 2) - scale_int(p1, 4) + scale_int(p2, 2),
        ])
    }
}

impl Cubic {
    /// The cubic spline patch from `p0` to `p1` with gradients `d0` and
    /// `d1` there (lecture 12): the coefficients are
    /// [`CUBIC_PATCH_MATRIX`] times `(P_i, P'_i, P_(i+1), P'_(i+1))`, exact.
    #[must_use]
    pub fn hermite(p0: Vec3, d0: Vec3, p1: Vec3, d1: Vec3) -> Self {
        let g = [wide(p0), wide(d0), wide(p1), wide(d1)];
        let row = |r: &[i64; 4]| r.iter().zip(g.iter()).fold(DVec3::ZERO, |acc, (&m, &v)| acc + scale_int(v, m));
        Self::new(CUBIC_PATCH_MATRIX.map(|r| row(&r)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f32, y: f32, z: f32) -> Vec3 {
        Vec3::from_f32(x, y, z)
    }

    #[test]
    fn quadratic_passes_through_its_three_points() {
        let (a, b, c) = (v(0.0, 0.0, 0.0), v(2.0, 3.0, 1.0), v(5.0, -1.0, 2.0));
        let q = Quadratic::through(a, b, c);
        assert_eq!(q.point(Fx::ZERO), a);
        assert_eq!(q.point(Fx::from_num(0.5)), b);
        assert_eq!(q.point(Fx::ONE), c);
    }

    #[test]
    fn the_notes_boundary_curve() {
        // Lecture 13: P(mu, 0) from P(0,0) = (9,4,12), dP/dmu = (1,0,1.5),
        // P(1,0) = (10,4,13), dP/dmu = (1,0,-1).
        let c = Cubic::hermite(v(9.0, 4.0, 12.0), v(1.0, 0.0, 1.5), v(10.0, 4.0, 13.0), v(1.0, 0.0, -1.0));
        let a = c.coefficients.map(DVec3::to_vec3);
        assert_eq!(a[0], v(9.0, 4.0, 12.0));
        assert_eq!(a[1], v(1.0, 0.0, 1.5));
        assert_eq!(a[2], v(0.0, 0.0, 1.0));
        // The notes print a_3 = (0, 0, 0.5), an arithmetic slip: with their
        // own a_0..a_2, P(1, 0) = (10, 4, 13) needs a_3 = (0, 0, -1.5).
        assert_eq!(a[3], v(0.0, 0.0, -1.5));
        assert_eq!(c.point(Fx::ONE), v(10.0, 4.0, 13.0));
        assert_eq!(c.tangent(Fx::ZERO), v(1.0, 0.0, 1.5));
        assert_eq!(c.tangent(Fx::ONE), v(1.0, 0.0, -1.0));
    }
}
