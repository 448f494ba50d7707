//! [`CubicSpline`]: a smooth curve through a sequence of points, one cubic
//! patch per gap, gradients from central differences (lecture 12: "setting
//! the gradients by the central difference `(P_(i+1) - P_(i-1)) / 2` is
//! effective").

use super::affine::{narrow, param, wide};
use super::polynomial::Cubic;
use crate::math::{Fx, Vec3};

/// The gradient at a point of a sequence from its neighbours:
/// `(next - prev) / 2` (lecture 12's central difference) where both exist,
/// `next - here` or `here - prev` at an end, zero for a lone point. Exact in
/// 32.32, rounded once to 16.16.
#[must_use]
pub fn central_difference(prev: Option<Vec3>, here: Vec3, next: Option<Vec3>) -> Vec3 {
    let d = match (prev, next) {
        (Some(p), Some(n)) => super::affine::scale(wide(n) - wide(p), crate::math::Fx64::from_bits(1 << 31)),
        (None, Some(n)) => wide(n) - wide(here),
        (Some(p), None) => wide(here) - wide(p),
        (None, None) => crate::math::DVec3::ZERO,
    };
    narrow(d)
}

/// An interpolating spline through `points` (at least two): patch `i` runs
/// from `P_i` (`mu = 0`) to `P_(i+1)` (`mu = 1`).
///
/// Gradients: `P'_i = (P_(i+1) - P_(i-1)) / 2` inside; at the two ends,
/// where the notes give no rule, the one-sided differences
/// `P'_0 = P_1 - P_0` and `P'_n = P_n - P_(n-1)`. Neighbouring patches share
/// the end point and the gradient there, so the joins are C1.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CubicSpline<'a> {
    points: &'a [Vec3],
}

impl<'a> CubicSpline<'a> {
    /// The spline through `points`, or `None` for fewer than two.
    #[must_use]
    pub fn new(points: &'a [Vec3]) -> Option<Self> {
        (points.len() >= 2).then_some(Self { points })
    }

    /// Number of patches (`points - 1`).
    #[must_use]
    pub fn patch_count(&self) -> usize {
        self.points.len() - 1
    }

    /// The gradient at point `i` (see the type's docs).
    #[must_use]
    pub fn gradient(&self, i: usize) -> Vec3 {
        let i = i.min(self.points.len() - 1);
        let prev = i.checked_sub(1).and_then(|k| self.points.get(k)).copied();
        central_difference(prev, self.points[i], self.points.get(i + 1).copied())
    }

    /// Patch `i` as a cubic (`None` past the last patch).
    #[must_use]
    pub fn patch(&self, i: usize) -> Option<Cubic> {
        let (a, b) = (*self.points.get(i)?, *self.points.get(i + 1)?);
        Some(Cubic::hermite(a, self.gradient(i), b, self.gradient(i + 1)))
    }

    /// The point at global parameter `t` in `[0, patch_count]`: patch
    /// `floor(t)` at `mu = frac(t)` (clamped to the ends).
    #[must_use]
    pub fn point_at(&self, t: Fx) -> Vec3 {
        let n = self.patch_count();
        let whole = t.to_bits().max(0) >> 16;
        let (i, mu) = if whole as usize >= n {
            (n - 1, Fx::ONE)
        } else {
            (whole as usize, Fx::from_bits(t.to_bits().max(0) & 0xffff))
        };
        self.patch(i).map_or(Vec3::ZERO, |c| narrow(c.point_wide(param(mu))))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::curves::Curve;

    #[test]
    fn passes_through_its_points_with_central_difference_slopes() {
        let pts = [
            Vec3::from_f32(0.0, 0.0, 0.0),
            Vec3::from_f32(1.0, 2.0, 0.0),
            Vec3::from_f32(3.0, 3.0, 1.0),
            Vec3::from_f32(4.0, 0.5, 2.0),
        ];
        let s = CubicSpline::new(&pts).unwrap();
        assert_eq!(s.patch_count(), 3);
        assert_eq!(s.gradient(1), Vec3::from_f32(1.5, 1.5, 0.5)); // (P2 - P0) / 2
        assert_eq!(s.gradient(2), Vec3::from_f32(1.5, -0.75, 1.0)); // (P3 - P1) / 2
        for i in 0..3 {
            let c = s.patch(i).unwrap();
            assert_eq!(c.point(Fx::ZERO), pts[i]);
            assert_eq!(c.point(Fx::ONE), pts[i + 1]);
            assert_eq!(c.tangent(Fx::ZERO), s.gradient(i));
            assert_eq!(c.tangent(Fx::ONE), s.gradient(i + 1));
        }
        assert_eq!(s.point_at(Fx::from_num(2)), pts[2]);
        assert_eq!(s.point_at(Fx::from_num(7)), pts[3]);
        assert!(CubicSpline::new(&pts[..1]).is_none());
    }
}
