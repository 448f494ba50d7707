//! [`Plane`]: the plane `F(x, y, z) = A x + B y + C z + D = 0` of a face
//! (lecture 3), kept exactly in integers so every side test is exact.

use crate::geometry::normals::{cross_exact, unit_of};
use crate::math::fixed_point::round_shift_i128;
use crate::math::wide::div_shift_round;
use crate::math::wide::isqrt_u128;
use crate::math::{Fx, Vec3};
use core::cmp::Ordering;

/// A plane `n . p + d = 0`, with `n = (A, B, C)` in units of `2^-32` and
/// `d` in units of `2^-48`, so that `F(p) = n . p + d` of any 16.16 point is
/// an exact integer in units of `2^-48` ([`Plane::value`]).
///
/// Lecture 3: `F(p)` is zero on the plane and its sign tells the side; it
/// is the signed distance when `(A, B, C)` is a unit vector
/// ([`Plane::distance`] divides by `|n|`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Plane {
    n: [i128; 3],
    d: i128,
}

impl Plane {
    /// The plane `a x + b y + c z + d = 0` (e.g. the notes' `3x + 5y + 7z + 1`).
    #[must_use]
    pub fn from_coefficients(a: Fx, b: Fx, c: Fx, d: Fx) -> Self {
        let w = |v: Fx| (v.to_bits() as i128) << 16;
        Self { n: [w(a), w(b), w(c)], d: (d.to_bits() as i128) << 32 }
    }

    /// The plane through `a`, `b`, `c` with normal `(b - a) x (c - a)`
    /// (lecture 3: "the cross product of two edge vectors"): for a face
    /// counter-clockwise seen from outside, `F > 0` outside. A degenerate
    /// triangle gives the zero plane (`F = 0` everywhere).
    #[must_use]
    pub fn through(a: Vec3, b: Vec3, c: Vec3) -> Self {
        let n = cross_exact(a, b, c);
        let mut p = Self { n, d: 0 };
        p.d = -p.dot_normal(a);
        p
    }

    /// The same plane with the sides swapped (`-F`).
    #[must_use]
    pub fn flipped(self) -> Self {
        Self { n: self.n.map(|c| -c), d: -self.d }
    }

    /// Whether the normal is zero (a degenerate plane).
    #[must_use]
    pub fn is_degenerate(&self) -> bool {
        self.n == [0; 3]
    }

    /// `n . p` in units of `2^-48`, exact.
    fn dot_normal(&self, p: Vec3) -> i128 {
        self.n[0] * p.x.to_bits() as i128 + self.n[1] * p.y.to_bits() as i128 + self.n[2] * p.z.to_bits() as i128
    }

    /// `F(p) = n . p + d` exactly, in units of `2^-48`.
    #[must_use]
    pub fn value(&self, p: Vec3) -> i128 {
        self.dot_normal(p) + self.d
    }

    /// The sign of `F(p)`: which side of the plane `p` is on
    /// (`Equal` on the plane).
    #[must_use]
    pub fn side(&self, p: Vec3) -> Ordering {
        self.value(p).cmp(&0)
    }

    /// The unit normal `(A, B, C) / sqrt(A^2 + B^2 + C^2)` (lecture 3), or
    /// `None` for a degenerate plane.
    #[must_use]
    pub fn unit_normal(&self) -> Option<Vec3> {
        unit_of(self.n)
    }

    /// The exact normal components `(A, B, C)` in units of `2^-32`.
    #[must_use]
    pub fn normal_exact(&self) -> [i128; 3] {
        self.n
    }

    /// The signed point-to-plane distance `F(p) / |n|` (lecture 3: the
    /// distance once `(A, B, C)` is normalised), rounded and saturated; zero
    /// for a degenerate plane.
    #[must_use]
    pub fn distance(&self, p: Vec3) -> Fx {
        let m = self.n.iter().map(|c| c.unsigned_abs()).max().unwrap_or(0);
        if m == 0 {
            return Fx::ZERO;
        }
        // Scale n down so its squared length fits a u128; |n| = |n'| 2^s.
        let s = (128 - m.leading_zeros()).saturating_sub(62);
        let np = self.n.map(|c| (c >> s).unsigned_abs());
        let len = isqrt_u128(np.iter().fold(0u128, |a, c| a.saturating_add(c * c))) as i128;
        // F has 48 fractional bits and |n'| 2^s has 32: the quotient has 16.
        let q = div_shift_round(self.value(p), len.max(1), 0).unwrap_or(0);
        let q = round_shift_i128(q, s);
        Fx::from_bits(q.clamp(i32::MIN as i128, i32::MAX as i128) as i32)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distances_and_sides() {
        // z = 2 with the normal up: F = z - 2.
        let p = Plane::from_coefficients(Fx::ZERO, Fx::ZERO, Fx::ONE, Fx::from_num(-2));
        assert_eq!(p.distance(Vec3::from_f32(5.0, -3.0, 3.5)), Fx::from_num(1.5));
        assert_eq!(p.side(Vec3::from_f32(0.0, 0.0, 2.0)), Ordering::Equal);
        let q = Plane::through(Vec3::ZERO, Vec3::X, Vec3::Y);
        assert_eq!(q.unit_normal(), Some(Vec3::Z));
        assert_eq!(q.distance(Vec3::from_f32(0.3, 0.7, -4.0)), Fx::from_num(-4));
        assert_eq!(q.flipped().side(Vec3::Z), Ordering::Less);
        // A scaled normal gives the same distance: 3x + 4y = 10 at (2, 1, 0) is 0.
        let r = Plane::from_coefficients(Fx::from_num(3), Fx::from_num(4), Fx::ZERO, Fx::from_num(-10));
        assert_eq!(r.distance(Vec3::from_f32(2.0, 1.0, 9.0)), Fx::ZERO);
        assert_eq!(r.distance(Vec3::from_f32(5.0, 5.0, 0.0)), Fx::from_num(5)); // (15 + 20 - 10) / 5
        assert!(Plane::through(Vec3::ZERO, Vec3::X, Vec3::X).is_degenerate());
    }
}
